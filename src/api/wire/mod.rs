//! Wire types: the JSON contract of the API, with a unit in every field name.
//!
//! Request types reject unknown fields, so a typo such as `mass_kg` is an error rather than a
//! silently ignored field; they are turned into engine types only by [`super::validate`].

use std::fmt;
use std::marker::PhantomData;

use serde::de::value::MapAccessDeserializer;
use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use utoipa::ToSchema;

/// A request type (struct or tagged union) read from a JSON object only.
///
/// serde's derive also reads a struct from an array of its field values in order
/// (`"center_m": [0, 0, 1]`), which the contract does not admit and the OpenAPI document does
/// not describe. Each request struct therefore derives its field reading with
/// `#[serde(remote = "Self")]` (an inherent `deserialize`), and [`from_objects_only!`] gives it
/// a `Deserialize` that asks for a map and hands that map to the derived reader.
trait FromFields<'de>: Sized {
    /// Reads the struct's fields from `fields`, a deserializer over one JSON object.
    fn from_fields<D: Deserializer<'de>>(fields: D) -> Result<Self, D::Error>;
}

/// Accepts a JSON object, and nothing else, for `T`.
struct ObjectVisitor<T>(PhantomData<T>);

impl<'de, T: FromFields<'de>> Visitor<'de> for ObjectVisitor<T> {
    type Value = T;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("an object")
    }

    fn visit_map<A: MapAccess<'de>>(self, fields: A) -> Result<T, A::Error> {
        T::from_fields(MapAccessDeserializer::new(fields))
    }
}

macro_rules! from_objects_only {
    ($($wire:ident),+ $(,)?) => {$(
        impl<'de> FromFields<'de> for $wire {
            fn from_fields<D: Deserializer<'de>>(fields: D) -> Result<Self, D::Error> {
                $wire::deserialize(fields)
            }
        }

        impl<'de> Deserialize<'de> for $wire {
            fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                deserializer.deserialize_map(ObjectVisitor::<$wire>(PhantomData))
            }
        }
    )+};
}

from_objects_only!(
    Coordinates,
    ShipInput,
    MotionStatisticsInput,
    MotionAmplitudesInput,
    MotionAccelerationsInput,
    CargoInput,
    ExposedAreasInput,
    SecuringInput,
    DeviceInput,
    DeviceAnglesInput,
    PullsTowardInput,
    BoxInput,
    CompositeInput,
    PointsInput,
    MassPointInput,
    FootprintInput,
    GridInput,
    NobleDentonInput,
    DnvRulesInput,
    CssCaseInput,
    MotionCaseInput,
    CombinationFactorsInput,
    LongitudinalFactorsInput,
    TransverseFactorsInput,
    VerticalFactorsInput,
    InstantInput,
    InstantAccelerationInput,
    AngularVelocityInput,
    AnalysisOptions,
    AnalysisRequest,
    FieldPointInput,
    AccelerationOptions,
    AccelerationRequest,
    LimitsOptions,
    LimitsRequest,
    // Internally tagged unions would take `["box", …]`, the tag first.
    GeometryInput,
    LoadCaseInput,
);

/// A point or vector in ship axes: x forward, y to port, z up. The unit is in the name of
/// the field that holds it (`center_m`, `force_kn`, …).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct Coordinates {
    /// Forward component.
    pub x: f64,
    /// Port component.
    pub y: f64,
    /// Upward component.
    pub z: f64,
}

// `remote = "Self"` makes the derived writer inherent too; this is the trait's face of it.
impl Serialize for Coordinates {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        Coordinates::serialize(self, serializer)
    }
}

// ----------------------------------------------------------------------------------------------
// Requests
// ----------------------------------------------------------------------------------------------

/// The ship: its particulars and the motions the load cases refer to.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct ShipInput {
    /// A name for reports.
    #[serde(default)]
    pub name: Option<String>,
    /// Length between perpendiculars, in m.
    #[serde(default)]
    pub length_pp_m: Option<f64>,
    /// Moulded breadth, in m.
    #[serde(default)]
    pub breadth_m: Option<f64>,
    /// Moulded depth, in m.
    #[serde(default)]
    pub depth_m: Option<f64>,
    /// Draught, in m.
    #[serde(default)]
    pub draught_m: Option<f64>,
    /// Service speed, in knots.
    #[serde(default)]
    pub speed_knots: Option<f64>,
    /// Metacentric height GM, in m (CSS Annex 13: B/GM factor).
    #[serde(default)]
    pub gm_m: Option<f64>,
    /// x of the aft perpendicular in the request's frame, in m (CSS Annex 13: the cargo's
    /// position is (x_cog − aft_perpendicular_x_m) / length_pp_m).
    #[serde(default)]
    pub aft_perpendicular_x_m: Option<f64>,
    /// Rule length L for the rule generators, in m (default `length_pp_m`).
    #[serde(default)]
    pub rule_length_m: Option<f64>,
    /// Block coefficient C_B (0.3–1.0; DNV generator).
    #[serde(default)]
    pub block_coefficient: Option<f64>,
    /// Scantling draught T_SC, in m (default `draught_m`; DNV generator).
    #[serde(default)]
    pub scantling_draught_m: Option<f64>,
    /// Roll radius of gyration k_r, in m (default 0.39 × breadth; DNV generator).
    #[serde(default)]
    pub roll_radius_of_gyration_m: Option<f64>,
    /// Whether the ship has bilge keels (default true; DNV generator).
    #[serde(default)]
    pub bilge_keels: Option<bool>,
    /// z of the baseline in the request's frame, in m (default 0; rule generators).
    #[serde(default)]
    pub baseline_z_m: Option<f64>,
    /// y of the centre line in the request's frame, in m (default 0; rule generators).
    #[serde(default)]
    pub centerline_y_m: Option<f64>,
    /// The point the ship's motions refer to (its centre of gravity in Han et al.), in m;
    /// default the origin of the request's frame.
    #[serde(default)]
    pub motion_reference_m: Option<Coordinates>,
    /// Long-term single amplitudes of motion and acceleration; required by motion cases.
    #[serde(default)]
    pub motion_statistics: Option<MotionStatisticsInput>,
}

/// The ship's long-term (e.g. 10⁻⁸ exceedance) motion statistics.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MotionStatisticsInput {
    /// Single amplitudes of motion.
    pub amplitudes: MotionAmplitudesInput,
    /// Single amplitudes of acceleration.
    pub accelerations: MotionAccelerationsInput,
}

/// Single amplitudes of motion. Only roll and pitch enter the motion-case formulas; the others
/// are accepted for completeness of the ship's record.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MotionAmplitudesInput {
    /// Surge amplitude, in m.
    #[serde(default)]
    pub surge_m: Option<f64>,
    /// Sway amplitude, in m.
    #[serde(default)]
    pub sway_m: Option<f64>,
    /// Heave amplitude, in m.
    #[serde(default)]
    pub heave_m: Option<f64>,
    /// Roll amplitude Φ, in degrees (|Φ| < 90).
    pub roll_deg: f64,
    /// Pitch amplitude Θ, in degrees (|Θ| < 90).
    pub pitch_deg: f64,
    /// Yaw amplitude, in degrees.
    #[serde(default)]
    pub yaw_deg: Option<f64>,
}

/// Single amplitudes of acceleration.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MotionAccelerationsInput {
    /// Surge acceleration A_surge, in m/s².
    pub surge_m_s2: f64,
    /// Sway acceleration A_sway, in m/s².
    pub sway_m_s2: f64,
    /// Heave acceleration A_heave, in m/s².
    pub heave_m_s2: f64,
    /// Roll acceleration A_roll, in rad/s².
    pub roll_rad_s2: f64,
    /// Pitch acceleration A_pitch, in rad/s².
    pub pitch_rad_s2: f64,
    /// Yaw acceleration A_yaw, in rad/s².
    pub yaw_rad_s2: f64,
}

/// A cargo item.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CargoInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Friction coefficient μ of the contact, 0 ≤ μ ≤ 1.5 (Han et al. use 0.3).
    pub friction_coefficient: f64,
    /// Its mass distribution.
    pub geometry: GeometryInput,
    /// The rectangle it stands on; default the rectangle spanning the bottoms of every box at
    /// the lowest level (within 1 mm); required for points.
    #[serde(default)]
    pub footprint: Option<FootprintInput>,
    /// Split each box into a grid of mass points; absent: exact continuum integration.
    #[serde(default)]
    pub grid: Option<GridInput>,
    /// Where it is stowed; required by CSS Annex 13 load cases.
    #[serde(default)]
    pub stowage_level: Option<StowageLevelInput>,
    /// Areas exposed to wind and sea sloshing (CSS Annex 13); default from the bounding box
    /// on deck (sloshing up to 2 m above its base), none below deck.
    #[serde(default)]
    pub exposed_areas_m2: Option<ExposedAreasInput>,
    /// Its securing devices.
    #[serde(default)]
    pub securing: Option<SecuringInput>,
}

/// Stowage level (CSS Annex 13, Table 2 rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StowageLevelInput {
    /// On deck, high.
    OnDeckHigh,
    /// On deck, low.
    OnDeckLow,
    /// Tween deck.
    TweenDeck,
    /// Lower hold.
    LowerHold,
}

/// Areas exposed to wind and sea sloshing, in m².
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct ExposedAreasInput {
    /// Side area (length × height) exposed to wind: gives F_wind,y, in m².
    pub wind_side: f64,
    /// End area (breadth × height) exposed to wind: gives F_wind,x, in m².
    pub wind_end: f64,
    /// Side area exposed to sloshing (up to 2 m above the deck): gives F_sloshing,y, in m².
    pub sloshing_side: f64,
    /// End area exposed to sloshing: gives F_sloshing,x, in m².
    pub sloshing_end: f64,
}

/// A cargo item's securing arrangement.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct SecuringInput {
    /// The devices (lashings, chocks' lashings, chains, …).
    pub devices: Vec<DeviceInput>,
}

/// A securing device: its strength (`msl_kn`, or `breaking_strength_kn` with `kind`) and its
/// geometry (`cargo_point_m` with `deck_point_m`, or `angles`).
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct DeviceInput {
    /// Unique, non-empty id within the cargo item.
    pub id: String,
    /// Maximum securing load MSL, in kN.
    #[serde(default)]
    pub msl_kn: Option<f64>,
    /// Breaking strength, in kN (with `kind`: MSL by Table 1).
    #[serde(default)]
    pub breaking_strength_kn: Option<f64>,
    /// Device type of Table 1 (with `breaking_strength_kn`).
    #[serde(default)]
    pub kind: Option<DeviceKindInput>,
    /// Where the device is attached to the cargo, in m (with `deck_point_m`).
    #[serde(default)]
    pub cargo_point_m: Option<Coordinates>,
    /// Where the device is attached to the ship (on deck, or on a bulkhead for a level
    /// lashing; not above the cargo point), in m; the device pulls the cargo toward it.
    #[serde(default)]
    pub deck_point_m: Option<Coordinates>,
    /// The device's angles as read off a drawing (instead of the two points).
    #[serde(default)]
    pub angles: Option<DeviceAnglesInput>,
}

/// Device types of CSS Annex 13 Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum DeviceKindInput {
    /// Shackles, rings, deck eyes, turnbuckles of mild steel: 50 % of breaking strength.
    ShacklesRingsDeckEyesTurnbuckles,
    /// Fibre rope: 33 %.
    FibreRope,
    /// Web lashing: 50 %.
    WebLashing,
    /// Wire rope, single use: 80 %.
    WireRopeSingleUse,
    /// Wire rope, re-useable: 30 %.
    WireRopeReusable,
    /// Steel band, single use: 70 %.
    SteelBandSingleUse,
    /// Chains: 50 %.
    Chains,
}

/// A device's angles.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct DeviceAnglesInput {
    /// Vertical angle α to the deck plane, in degrees (0–90): 0 level, positive pulling down.
    pub vertical_deg: f64,
    /// Horizontal angle β from the transverse direction, in degrees (0–90).
    pub horizontal_deg: f64,
    /// Which way it pulls the cargo.
    pub pulls_toward: PullsTowardInput,
    /// Lever arm about the side edge opposite `pulls_toward.transverse` (the edge it holds
    /// down), in m; null: not counted against tipping. Needs `pulls_toward.transverse` (422
    /// here without it), except on `added_device`, which is mirrored to both sides.
    #[serde(default)]
    pub tipping_lever_m: Option<f64>,
}

/// Which way a device pulls the cargo; null where it has no component that way.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct PullsTowardInput {
    /// `port` or `starboard`.
    #[serde(default)]
    pub transverse: Option<TransverseSideInput>,
    /// `forward` or `aft`.
    #[serde(default)]
    pub longitudinal: Option<LongitudinalWayInput>,
}

/// A transverse side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TransverseSideInput {
    /// +y.
    Port,
    /// −y.
    Starboard,
}

/// A longitudinal way.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LongitudinalWayInput {
    /// +x.
    Forward,
    /// −x.
    Aft,
}

/// A mass distribution.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self", tag = "type", rename_all = "snake_case")]
pub enum GeometryInput {
    /// One uniform box.
    Box(BoxInput),
    /// Several uniform boxes (e.g. a transformer on a steel base).
    Composite(CompositeInput),
    /// Explicit mass points.
    Points(PointsInput),
}

/// A uniform box with edges parallel to the ship axes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct BoxInput {
    /// Mass, in t (greater than 0).
    pub mass_t: f64,
    /// Centre, which is its centre of gravity, in m.
    pub center_m: Coordinates,
    /// Length along x, in m.
    pub length_m: f64,
    /// Breadth along y, in m.
    pub breadth_m: f64,
    /// Height along z, in m.
    pub height_m: f64,
}

/// Several uniform boxes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CompositeInput {
    /// The boxes (at least one).
    #[schema(min_items = 1)]
    pub parts: Vec<BoxInput>,
}

/// Explicit mass points.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct PointsInput {
    /// The points (at least one).
    #[schema(min_items = 1)]
    pub points: Vec<MassPointInput>,
}

/// A point mass.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MassPointInput {
    /// Mass, in t (greater than 0).
    pub mass_t: f64,
    /// Position, in m.
    pub position_m: Coordinates,
}

/// The contact rectangle, edges parallel to the ship axes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct FootprintInput {
    /// Its centre; z is the height of the contact plane, in m.
    pub center_m: Coordinates,
    /// Length along x, in m.
    pub length_m: f64,
    /// Breadth along y, in m.
    pub breadth_m: f64,
}

/// Cell counts of a mass-point grid, applied to each box.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct GridInput {
    /// Cells along x (at least 1).
    pub nx: u32,
    /// Cells along y (at least 1).
    pub ny: u32,
    /// Cells along z (at least 1).
    pub nz: u32,
}

/// A load case.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self", tag = "type", rename_all = "snake_case")]
pub enum LoadCaseInput {
    /// Combination factors on the ship's motion statistics; gives two extremes.
    MotionCase(MotionCaseInput),
    /// A rigid-body state at one instant; gives one result.
    Instant(InstantInput),
    /// The IMO CSS Code Annex 13 assessment; gives one result per cargo item.
    CssAnnex13(CssCaseInput),
    /// GL Noble Denton 0030/ND default motion criteria: 8 generated cases.
    NobleDenton(NobleDentonInput),
    /// DNV-RU-SHIP Pt.3 Ch.4 dynamic load cases: up to 22 generated cases.
    DnvRules(DnvRulesInput),
}

/// Vessel classes of the Noble Denton default criteria.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum VesselClassInput {
    /// L < 76 m, B < 23 m: roll 25°, pitch 15°.
    SmallCargoBarge,
    /// L ≥ 76 m, B ≥ 23 m (also medium vessels): roll 20°, pitch 12.5°.
    LargeCargoBarge,
    /// L < 76 m, B < 23 m: roll 30°, pitch 15°.
    SmallVessel,
    /// LOA > 140 m, B > 30 m: roll 20°, pitch 10°.
    LargeVessel,
}

/// Direction of the heave acceleration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum HeaveDirectionInput {
    /// The earth vertical (heave scales the whole gravity vector).
    #[default]
    EarthVertical,
    /// The ship's z axis.
    ShipZ,
}

/// Noble Denton 0030/ND default motion criteria, with optional site-specific overrides.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct NobleDentonInput {
    #[schema(min_length = 1)]
    /// Unique, non-empty id; cases are labelled `<id>:roll+heave+` etc.
    pub id: String,
    /// The vessel class whose defaults apply.
    pub vessel_class: VesselClassInput,
    /// Centre of roll and pitch, in m (default the ship's motion reference point).
    #[serde(default)]
    pub rotation_center_m: Option<Coordinates>,
    /// Direction of heave (default the earth vertical).
    #[serde(default)]
    pub heave_direction: HeaveDirectionInput,
    /// Roll single amplitude, in degrees (overrides the class).
    #[serde(default)]
    pub roll_deg: Option<f64>,
    /// Pitch single amplitude, in degrees (overrides the class).
    #[serde(default)]
    pub pitch_deg: Option<f64>,
    /// Roll full-cycle period, in s (default 10).
    #[serde(default)]
    pub roll_period_s: Option<f64>,
    /// Pitch full-cycle period, in s (default 10).
    #[serde(default)]
    pub pitch_period_s: Option<f64>,
    /// Heave as a fraction of g (default 0.2).
    #[serde(default)]
    pub heave_g: Option<f64>,
}

/// Service restriction notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
pub enum ServiceRestrictionInput {
    /// Unrestricted: f_r = 1.0.
    #[default]
    R0,
    /// f_r = 0.9.
    R1,
    /// f_r = 0.8.
    R2,
    /// f_r = 0.7.
    R3,
    /// f_r = 0.6.
    R4,
    /// Enclosed waters: f_r = 0.5.
    RE,
}

/// DNV-RU-SHIP Pt.3 Ch.4 dynamic load cases from the ship's particulars.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct DnvRulesInput {
    #[schema(min_length = 1)]
    /// Unique, non-empty id; cases are labelled `<id>:HSA-1` etc.
    pub id: String,
    /// The cases to generate (default all 22): HSM-1/2, HSA-1/2, FSM-1/2, and BSR, BSP, OST,
    /// OSA each 1P, 2P, 1S, 2S.
    #[serde(default)]
    pub cases: Option<Vec<String>>,
    /// Service restriction (default R0).
    #[serde(default)]
    pub service_restriction: ServiceRestrictionInput,
    /// Load scenario factor f_ps (default 1.0, extreme sea loads).
    #[serde(default = "default_scenario_factor")]
    pub scenario_factor: f64,
}

fn default_scenario_factor() -> f64 {
    1.0
}

/// Method of a CSS Annex 13 assessment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum CssMethodInput {
    /// §7.2: CS = MSL/1.5, Table 6.
    #[default]
    BalanceOfForces,
    /// §7.3: CS = MSL/1.35, Table 7.
    Alternative,
}

/// Whether the Code's factors are rounded to two decimals as in its tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RoundingInput {
    /// Two decimals, as the Code's examples.
    #[default]
    Table,
    /// The unrounded formulas.
    Exact,
}

/// A CSS Annex 13 assessment (needs ship.gm_m, length_pp_m, breadth_m, speed_knots,
/// aft_perpendicular_x_m and each cargo item's stowage_level).
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CssCaseInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Balance of forces (default) or the alternative method.
    #[serde(default)]
    pub method: CssMethodInput,
    /// Significant wave height the voyage is planned for, in m; null: no reduction (f_R = 1).
    #[serde(default)]
    pub significant_wave_height_m: Option<f64>,
    /// A voyage of at most 72 h: capacities × 1.15 by the alternative method (Appendix 4).
    #[serde(default)]
    pub short_voyage: bool,
    /// f_z of the longitudinal balance (0–1; default 1.0).
    #[serde(default = "default_vertical_factor")]
    pub vertical_factor: f64,
    /// Table (default) or exact factors.
    #[serde(default)]
    pub rounding: RoundingInput,
}

fn default_vertical_factor() -> f64 {
    1.0
}

impl LoadCaseInput {
    /// Its id.
    pub fn id(&self) -> &str {
        match self {
            LoadCaseInput::MotionCase(case) => &case.id,
            LoadCaseInput::Instant(case) => &case.id,
            LoadCaseInput::CssAnnex13(case) => &case.id,
            LoadCaseInput::NobleDenton(case) => &case.id,
            LoadCaseInput::DnvRules(case) => &case.id,
        }
    }
}

/// A motion case (Han et al. [P5, P6]); factors not given are 0.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MotionCaseInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Combination factors per specific-force component.
    #[serde(default)]
    pub factors: CombinationFactorsInput,
}

/// Combination factors per specific-force component; dimensionless.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CombinationFactorsInput {
    /// Factors of f_x.
    #[serde(default)]
    pub x: LongitudinalFactorsInput,
    /// Factors of f_y.
    #[serde(default)]
    pub y: TransverseFactorsInput,
    /// Factors of f_z.
    #[serde(default)]
    pub z: VerticalFactorsInput,
}

/// Factors of f_x.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct LongitudinalFactorsInput {
    /// C_xS on the surge acceleration.
    pub surge: f64,
    /// C_xP on the pitch acceleration.
    pub pitch: f64,
    /// C_xY on the yaw acceleration.
    pub yaw: f64,
    /// C_xG on the pitch amplitude in the gravity term.
    pub gravity: f64,
}

/// Factors of f_y.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct TransverseFactorsInput {
    /// C_yS on the sway acceleration.
    pub sway: f64,
    /// C_yR on the roll acceleration.
    pub roll: f64,
    /// C_yY on the yaw acceleration.
    pub yaw: f64,
    /// C_yG on the roll amplitude in the gravity term.
    pub gravity: f64,
}

/// Factors of f_z.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct VerticalFactorsInput {
    /// C_zH on the heave acceleration.
    pub heave: f64,
    /// C_zR on the roll acceleration.
    pub roll: f64,
    /// C_zP on the pitch acceleration.
    pub pitch: f64,
}

/// A rigid-body state of the ship at one instant, about its motion reference point; fields
/// not given are 0.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct InstantInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Roll, in degrees, positive starboard down (|roll| < 90).
    #[serde(default)]
    pub roll_deg: f64,
    /// Pitch, in degrees, positive bow down (|pitch| < 90).
    #[serde(default)]
    pub pitch_deg: f64,
    /// Accelerations of the motion reference point and of the hull.
    #[serde(default)]
    pub acceleration: InstantAccelerationInput,
    /// Angular velocity (adds the centripetal term).
    #[serde(default)]
    pub angular_velocity: AngularVelocityInput,
}

/// Linear and angular accelerations at one instant.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct InstantAccelerationInput {
    /// Surge acceleration (+x), in m/s².
    pub surge_m_s2: f64,
    /// Sway acceleration (+y, to port), in m/s².
    pub sway_m_s2: f64,
    /// Heave acceleration (+z, up), in m/s².
    pub heave_m_s2: f64,
    /// Roll acceleration (about +x), in rad/s².
    pub roll_rad_s2: f64,
    /// Pitch acceleration (about +y), in rad/s².
    pub pitch_rad_s2: f64,
    /// Yaw acceleration (about +z), in rad/s².
    pub yaw_rad_s2: f64,
}

/// Angular velocity at one instant.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct AngularVelocityInput {
    /// Roll rate (about +x), in rad/s.
    pub roll_rad_s: f64,
    /// Pitch rate (about +y), in rad/s.
    pub pitch_rad_s: f64,
    /// Yaw rate (about +z), in rad/s.
    pub yaw_rad_s: f64,
}

/// Calculation options.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct AnalysisOptions {
    /// Gravity, in m/s² (default 9.81).
    pub gravity_m_s2: f64,
    /// Return every mass point's load (needs a grid or a points geometry).
    pub include_mass_points: bool,
    /// Safety factor of the securing checks on direct loads: CS = MSL / safety_factor (≥ 1).
    pub safety_factor: f64,
    /// `full` (default): every result; `summary`: only the per-cargo summary and the load
    /// cases, for large batches.
    pub results: ResultsDetail,
}

/// How much of an analysis to return.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ResultsDetail {
    /// Every result and the summary.
    #[default]
    Full,
    /// The summary only (`results` is empty).
    Summary,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            gravity_m_s2: 9.81,
            include_mass_points: false,
            safety_factor: 1.5,
            results: ResultsDetail::Full,
        }
    }
}

/// The body of `POST /v1/analyses` and of `seafast analyze`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct AnalysisRequest {
    /// The ship.
    pub ship: ShipInput,
    /// The cargo items (at least one).
    #[schema(min_items = 1)]
    pub cargo: Vec<CargoInput>,
    /// The load cases (at least one).
    #[schema(min_items = 1)]
    pub load_cases: Vec<LoadCaseInput>,
    /// Options.
    #[serde(default)]
    pub options: AnalysisOptions,
}

/// A point at which to evaluate the specific force.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct FieldPointInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Its position, in m.
    pub position_m: Coordinates,
}

/// Options of `POST /v1/accelerations`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct AccelerationOptions {
    /// Gravity, in m/s² (default 9.81).
    pub gravity_m_s2: f64,
}

impl Default for AccelerationOptions {
    fn default() -> Self {
        Self { gravity_m_s2: 9.81 }
    }
}

/// The body of `POST /v1/accelerations`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct AccelerationRequest {
    /// The ship.
    pub ship: ShipInput,
    /// The points (at least one).
    #[schema(min_items = 1)]
    pub points: Vec<FieldPointInput>,
    /// The load cases (at least one).
    #[schema(min_items = 1)]
    pub load_cases: Vec<LoadCaseInput>,
    /// Options.
    #[serde(default)]
    pub options: AccelerationOptions,
}

// ----------------------------------------------------------------------------------------------
// Responses
// ----------------------------------------------------------------------------------------------

/// The unit of a trend's demand and capacity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
pub enum TrendUnit {
    /// Force.
    #[serde(rename = "kN")]
    Kilonewton,
    /// Moment.
    #[serde(rename = "kN·m")]
    KilonewtonMetre,
}

/// Which normal force the twist friction capacity was integrated from (`docs/model.md` §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TwistFrictionBasisOutput {
    /// Each mass point's own normal force at its distance from the twist axis [P14]: the
    /// footprint is the cargo's whole bottom face and no mass lifts.
    MassPoints,
    /// The linear no-tension contact pressure over the footprint that balances N and its
    /// moments: a footprint smaller than or different from the plan, points, skids or legs,
    /// or mass lifting.
    ContactPressure,
}

/// Which way a cargo item would move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TrendDirection {
    /// Toward +x.
    Forward,
    /// Toward −x.
    Aft,
    /// Toward +y.
    Port,
    /// Toward −y.
    Starboard,
    /// About +z, seen from above.
    Counterclockwise,
    /// About −z, seen from above.
    Clockwise,
}

/// One motion trend: demand against capacity.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct TrendOutput {
    /// Whether demand exceeds capacity.
    pub occurs: bool,
    /// Which way it would move: for slide_longitudinal, slide_transverse and twist; else null.
    pub direction: Option<TrendDirection>,
    /// What the load asks, in `unit`.
    pub demand: f64,
    /// What friction or weight can give, in `unit`.
    pub capacity: f64,
    /// demand / capacity; null when capacity ≤ 0.
    pub utilization: Option<f64>,
    /// `kN` or `kN·m`.
    pub unit: TrendUnit,
}

/// One entry per motion trend.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct TrendTable<T> {
    /// Sliding along x [P15].
    pub slide_longitudinal: T,
    /// Sliding along y [P16].
    pub slide_transverse: T,
    /// Sliding in the deck plane (isotropic friction).
    pub slide_horizontal: T,
    /// Lifting off the deck [P17].
    pub lift: T,
    /// Tipping over the port edge [P18].
    pub tip_port: T,
    /// Tipping over the starboard edge [P19].
    pub tip_starboard: T,
    /// Tipping over the forward edge [P20].
    pub tip_forward: T,
    /// Tipping over the aft edge [P21].
    pub tip_aft: T,
    /// Twisting about the vertical [P22–P24].
    pub twist: T,
}

/// The load on one mass point.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MassPointOutput {
    /// Position, in m.
    pub position_m: Coordinates,
    /// Mass, in t.
    pub mass_t: f64,
    /// Specific force, in m/s².
    pub specific_force_m_s2: Coordinates,
    /// Force m·f, in kN.
    pub force_kn: Coordinates,
}

/// One cargo item in one load case (one extreme of a motion case). A CSS Annex 13 case fills
/// `css_annex13` and omits the direct method's fields.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CargoResultOutput {
    /// The cargo item's id.
    pub cargo_id: String,
    /// The load case's id.
    pub load_case_id: String,
    /// 1 or 2 for a motion case's extremes; null otherwise.
    pub extreme: Option<u8>,
    /// `<id>_1`, `<id>_2` for motion cases, `<id>:<case>` for generated cases, `<id>` otherwise.
    pub label: String,
    /// Mass, in t.
    pub mass_t: f64,
    /// Centre of gravity, in m.
    pub center_of_gravity_m: Coordinates,
    /// Specific force at the centre of gravity, in m/s² (direct method; absent for CSS cases).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub specific_force_at_cog_m_s2: Option<Coordinates>,
    /// Resultant force, in kN (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub force_kn: Option<Coordinates>,
    /// Moment about the centre of gravity, in kN·m (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub moment_about_cog_knm: Option<Coordinates>,
    /// Normal force on the footprint max(−F_z, 0), in kN (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub normal_force_kn: Option<f64>,
    /// μ·N, in kN (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub friction_capacity_kn: Option<f64>,
    /// Moment about the vertical through the footprint centre, counterclockwise positive, in
    /// kN·m (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_moment_knm: Option<f64>,
    /// μ times the normal force weighted by its distance from the twist axis, in kN·m (direct
    /// method): where the cargo touches the deck, never more than μ·N·d_max.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_friction_capacity_knm: Option<f64>,
    /// Which normal force the twist friction capacity was integrated from (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_friction_basis: Option<TwistFrictionBasisOutput>,
    /// Every motion trend (direct method).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trends: Option<TrendTable<TrendOutput>>,
    /// Per-point loads when `options.include_mass_points` is true; else null.
    pub mass_points: Option<Vec<MassPointOutput>>,
    // Boxed, like `securing`: a result carries at most one of the two, and inline they
    // tripled the size of every result held while the answer is written.
    /// The CSS Annex 13 numbers and balances, for a css_annex13 case; else absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub css_annex13: Option<Box<CssAnnex13Output>>,
    /// Securing checks on the direct loads, when the cargo item has devices; else absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub securing: Option<Box<SecuringOutput>>,
}

/// One device's share of a securing capacity.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct DeviceContributionOutput {
    /// The device's id.
    pub id: String,
    /// Its calculated strength CS (MSL for the rule of thumb), in kN.
    pub cs_kn: f64,
    /// Its efficiency f (sliding checks); null for tipping checks.
    pub efficiency: Option<f64>,
    /// Its lever arm about the tipping edge, in m (tipping checks); null for sliding checks.
    pub lever_m: Option<f64>,
    /// What it adds to the capacity, in the check's unit.
    pub contribution: f64,
}

/// What a securing capacity is made of.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct BreakdownOutput {
    /// Friction part (sliding checks), in kN.
    pub friction: Option<f64>,
    /// Weight part (tipping checks: the restoring moment, in kN·m).
    pub weight: Option<f64>,
    /// Each counted device.
    pub devices: Vec<DeviceContributionOutput>,
    /// The factor on the whole capacity (1.15 for short voyages by the alternative method).
    pub capacity_factor: f64,
}

/// One securing check: the trend shape plus its breakdown.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SecuringCheckOutput {
    /// Whether demand exceeds capacity.
    pub occurs: bool,
    /// What the load asks, in `unit`.
    pub demand: f64,
    /// What friction, weight and devices can give, in `unit`.
    pub capacity: f64,
    /// demand / capacity; null when capacity ≤ 0.
    pub utilization: Option<f64>,
    /// `kN` or `kN·m`.
    pub unit: TrendUnit,
    /// What the capacity is made of.
    pub breakdown: BreakdownOutput,
}

/// Securing checks by name; a check that does not apply is absent.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SecuringChecksOutput<T> {
    /// Sliding toward port (held by devices pulling to starboard).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slide_port: Option<T>,
    /// Sliding toward starboard.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slide_starboard: Option<T>,
    /// Sliding forward.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slide_forward: Option<T>,
    /// Sliding aft.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slide_aft: Option<T>,
    /// Tipping over the port edge.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_port: Option<T>,
    /// Tipping over the starboard edge.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_starboard: Option<T>,
    /// Tipping over the forward edge (direct method only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_forward: Option<T>,
    /// Tipping over the aft edge (direct method only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_aft: Option<T>,
    /// Rule of thumb against moving to port (CSS only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rule_of_thumb_port: Option<T>,
    /// Rule of thumb against moving to starboard (CSS only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rule_of_thumb_starboard: Option<T>,
}

impl<T> Default for SecuringChecksOutput<T> {
    fn default() -> Self {
        Self {
            slide_port: None,
            slide_starboard: None,
            slide_forward: None,
            slide_aft: None,
            tip_port: None,
            tip_starboard: None,
            tip_forward: None,
            tip_aft: None,
            rule_of_thumb_port: None,
            rule_of_thumb_starboard: None,
        }
    }
}

/// The JSON name of a securing check.
pub fn check_name(check: seafast_engine::securing::balance::Check) -> &'static str {
    use seafast_engine::securing::balance::Check;
    match check {
        Check::SlidePort => "slide_port",
        Check::SlideStarboard => "slide_starboard",
        Check::SlideForward => "slide_forward",
        Check::SlideAft => "slide_aft",
        Check::TipPort => "tip_port",
        Check::TipStarboard => "tip_starboard",
        Check::TipForward => "tip_forward",
        Check::TipAft => "tip_aft",
        Check::RuleOfThumbPort => "rule_of_thumb_port",
        Check::RuleOfThumbStarboard => "rule_of_thumb_starboard",
    }
}

impl<T> SecuringChecksOutput<T> {
    /// The slot of one check.
    pub fn slot(&mut self, check: seafast_engine::securing::balance::Check) -> &mut Option<T> {
        use seafast_engine::securing::balance::Check;
        match check {
            Check::SlidePort => &mut self.slide_port,
            Check::SlideStarboard => &mut self.slide_starboard,
            Check::SlideForward => &mut self.slide_forward,
            Check::SlideAft => &mut self.slide_aft,
            Check::TipPort => &mut self.tip_port,
            Check::TipStarboard => &mut self.tip_starboard,
            Check::TipForward => &mut self.tip_forward,
            Check::TipAft => &mut self.tip_aft,
            Check::RuleOfThumbPort => &mut self.rule_of_thumb_port,
            Check::RuleOfThumbStarboard => &mut self.rule_of_thumb_starboard,
        }
    }
}

/// The securing checks of a cargo item on one direct result.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SecuringOutput {
    /// CS = MSL / safety_factor.
    pub safety_factor: f64,
    /// The checks.
    pub checks: SecuringChecksOutput<SecuringCheckOutput>,
}

/// A horizontal vector, in the unit of the field that holds it.
#[derive(Debug, Clone, Copy, Serialize, ToSchema)]
pub struct Horizontal {
    /// Longitudinal component.
    pub x: f64,
    /// Transverse component.
    pub y: f64,
}

/// The Code's factors.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CssFactorsOutput {
    /// Table 3, on a_x, a_y, a_z.
    pub length_speed: f64,
    /// Table 4, on a_y.
    pub b_over_gm: f64,
    /// f_R, the weather factor.
    pub weather: f64,
}

/// The CSS Annex 13 numbers of one cargo item, line by line.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CssAnnex13Output {
    /// The cargo's longitudinal position x/L from the aft perpendicular, within −0.05 … 1.05
    /// (a centre of gravity beyond is rejected: it is not on the ship).
    pub position_fraction: f64,
    /// Whether x/L lies outside 0.1–0.9 (the end column of Table 2 is used).
    pub outside_table: bool,
    /// Table 2: basic accelerations, in m/s².
    pub basic_accelerations_m_s2: Coordinates,
    /// Tables 3 and 4 and the weather factor.
    pub factors: CssFactorsOutput,
    /// Corrected accelerations, in m/s² (a_z dynamic only).
    pub accelerations_m_s2: Coordinates,
    /// Wind forces, in kN.
    pub wind_kn: Horizontal,
    /// Sea-sloshing forces, in kN.
    pub sloshing_kn: Horizontal,
    /// F_x, F_y, F_z, in kN.
    pub external_forces_kn: Coordinates,
    /// The balances.
    pub checks: SecuringChecksOutput<SecuringCheckOutput>,
}

/// The governing result of a securing check by one method.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct GoverningCheckOutput {
    /// The label of the governing result.
    pub label: String,
    /// Its utilisation (null when its capacity ≤ 0).
    pub utilization: Option<f64>,
    /// Whether the check fails there.
    pub occurs: bool,
}

/// A securing check by the CSS method and by the direct method, side by side.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CheckComparisonOutput {
    /// By the CSS Annex 13 method (null without a css_annex13 load case).
    pub css: Option<GoverningCheckOutput>,
    /// By the direct method (null without devices or direct load cases).
    pub direct: Option<GoverningCheckOutput>,
}

/// The governing result of one trend.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct GoverningOutput {
    /// The label of the governing result.
    pub label: String,
    /// Its utilisation (null when its capacity ≤ 0).
    pub utilization: Option<f64>,
    /// Whether the trend occurs there.
    pub occurs: bool,
}

/// The governing case of each trend for one cargo item.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CargoSummaryOutput {
    /// The cargo item's id.
    pub cargo_id: String,
    /// Whether any trend occurs in any load case.
    pub any_occurs: bool,
    /// The result with the highest utilisation per trend (an occurring trend with null
    /// utilisation ranks highest), over the direct load cases; null with only CSS cases.
    pub governing: Option<TrendTable<GoverningOutput>>,
    /// Each securing check by the CSS method and by the direct method, side by side; null
    /// when neither applies.
    pub securing: Option<SecuringChecksOutput<CheckComparisonOutput>>,
}

/// The response of `POST /v1/analyses`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct AnalysisResponse {
    /// Every field the load cases produced (CSS cases have none), in request order.
    pub load_cases: Vec<FieldDescriptionOutput>,
    /// One per cargo × load case × extreme, cargo-major, in request order.
    pub results: Vec<CargoResultOutput>,
    /// One per cargo item.
    pub summary: Vec<CargoSummaryOutput>,
}

/// Where a field comes from.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SourceOutput {
    /// The standard or method, e.g. `DNV-RU-SHIP Pt.3 Ch.4`.
    pub standard: String,
    /// How the implementation was established and checked.
    pub provenance: String,
}

/// An affine specific-force field f(r) = f0 + J·(r − R).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct FieldOutput {
    /// R, in m.
    pub reference_m: Coordinates,
    /// f0, the specific force at R, in m/s².
    pub f0_m_s2: Coordinates,
    /// J by rows (∂f_x/∂(x, y, z), ∂f_y/…, ∂f_z/…), in 1/s².
    pub gradient_per_s2: [[f64; 3]; 3],
}

/// One field a request produced: where it comes from and the field itself.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct FieldDescriptionOutput {
    /// Its label in `results`.
    pub label: String,
    /// The load case it comes from.
    pub load_case_id: String,
    /// The standard or method it comes from.
    pub source: SourceOutput,
    /// The rule's intermediate values, by name with unit (empty for instants and motion cases).
    /// A `dnv_rules` case gives `a0`, `roll_axis_height_m`, `roll_period_s`, `roll_deg`,
    /// `pitch_period_s`, `pitch_deg`, `surge_m_s2`, `sway_m_s2`, `heave_m_s2`, `roll_rad_s2`,
    /// `pitch_rad_s2`, `speed_knots` (v), `c`, `heave_speed_factor` (s_h),
    /// `pitch_speed_factor` (s_p), `draught_factor` (f_T), `probability_factor`
    /// (f_p = f_ps·f_r), `roll_radius_of_gyration_m` (k_r) and `gm_m` (both as used),
    /// `f_beta` and its nine factors `C_XS` … `C_ZP`; a `noble_denton` case gives its signed
    /// `roll_deg` or `pitch_deg`, `period_s`, `angular_acceleration_rad_s2` and `heave_g`.
    pub parameters: std::collections::BTreeMap<String, f64>,
    /// The field, so that anyone can evaluate it at any point.
    pub field: FieldOutput,
}

/// The specific force at one point in one load case.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct FieldPointOutput {
    /// The point's id.
    pub point_id: String,
    /// The load case's id.
    pub load_case_id: String,
    /// 1 or 2 for a motion case's extremes; null otherwise.
    pub extreme: Option<u8>,
    /// `<id>_1`, `<id>_2` for motion cases, `<id>:<case>` for generated cases, `<id>` otherwise.
    pub label: String,
    /// Specific force (gravity minus acceleration), in m/s².
    pub specific_force_m_s2: Coordinates,
    /// Its gravity part in ship axes, in m/s²; the dynamic part is the difference.
    pub gravity_m_s2: Coordinates,
}

/// The response of `POST /v1/accelerations`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct AccelerationResponse {
    /// One per point × load case × extreme, point-major, in request order.
    pub results: Vec<FieldPointOutput>,
}

/// Options of `POST /v1/limits`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct LimitsOptions {
    /// Gravity, in m/s² (default 9.81).
    pub gravity_m_s2: f64,
    /// Most added devices per side to try (default 50, at most 500).
    pub max_devices_per_side: u32,
}

impl Default for LimitsOptions {
    fn default() -> Self {
        Self {
            gravity_m_s2: 9.81,
            max_devices_per_side: 50,
        }
    }
}

/// The body of `POST /v1/limits`: the inverse questions of a CSS Annex 13 assessment.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct LimitsRequest {
    /// The ship (with the particulars of a css_annex13 case).
    pub ship: ShipInput,
    /// The cargo items (at least one), each with its stowage level and present devices.
    #[schema(min_items = 1)]
    pub cargo: Vec<CargoInput>,
    /// The assessment (a css_annex13 load case without `type`).
    pub assessment: CssCaseInput,
    /// A device to add in identical copies, given by `angles`: each count adds one copy
    /// pulling toward port and one toward starboard (its `pulls_toward.transverse` is
    /// ignored); with a lengthwise pull, the copies on each side alternate between its
    /// `pulls_toward.longitudinal` and the opposite way, starting with its own.
    #[serde(default)]
    pub added_device: Option<DeviceInput>,
    /// Options.
    #[serde(default)]
    pub options: LimitsOptions,
}

/// The answers for one cargo item.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CargoLimitsOutput {
    /// The cargo item's id.
    pub cargo_id: String,
    /// The largest significant wave height for which every balance passes, in m (within
    /// 1e-4 m); null when it passes in any sea or fails even in calm water.
    pub max_significant_wave_height_m: Option<f64>,
    /// Every balance passes with f_R = 1 (any sea).
    pub passes_in_any_sea: bool,
    /// Some balance fails even as Hs → 0 (or one that does not depend on the sea fails).
    pub fails_in_calm_water: bool,
    /// The check that fails first beyond the limit (or in calm water); null when it passes in any sea.
    pub governing_check: Option<String>,
    /// The smallest number of `added_device` copies per side (n pulling toward port and n
    /// toward starboard, 2n added in all; with a lengthwise pull ⌈n/2⌉ of each side's pull
    /// its way and ⌊n/2⌋ the other) that makes every balance pass at the assessment's wave
    /// height; null without `added_device` or when `max_devices_per_side` do not suffice.
    pub devices_per_side: Option<u32>,
}

/// The response of `POST /v1/limits`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct LimitsResponse {
    /// One per cargo item, in request order.
    pub results: Vec<CargoLimitsOutput>,
}

/// One parameter of a rule set.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RuleParameterOutput {
    /// Its name in the load case (or `ship.<name>` for a ship particular).
    pub name: String,
    /// Whether it must be given.
    pub required: bool,
    /// Its default, in words; null when required.
    pub default: Option<String>,
    /// What it is, with its unit.
    pub description: String,
}

/// A load-case generator.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RuleSetOutput {
    /// The load case `type` that selects it.
    #[serde(rename = "type")]
    pub type_name: String,
    /// The standard.
    pub standard: String,
    /// How the implementation was established and checked.
    pub provenance: String,
    /// How its results are labelled.
    pub label_format: String,
    /// Its parameters.
    pub parameters: Vec<RuleParameterOutput>,
    /// The names of the cases it generates.
    pub cases: Vec<String>,
}

/// The response of `GET /v1/rule-sets`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RuleSetsResponse {
    /// The generators.
    pub rule_sets: Vec<RuleSetOutput>,
}

/// The response of `GET /healthz`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct Health {
    /// `ok` while the service serves.
    pub status: String,
    /// The service's version.
    pub version: String,
    /// Calculations running now.
    pub in_flight: usize,
    /// Requests waiting for a calculation place now.
    pub queued: usize,
    /// The limits in force.
    pub limits: HealthLimits,
}

/// The limits a service runs with.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct HealthLimits {
    /// Largest request body, in bytes.
    pub body_limit_bytes: usize,
    /// Most calculations at once.
    pub max_in_flight: usize,
    /// Most requests waiting.
    pub max_queue: usize,
    /// Time limit of a request, in s.
    pub request_timeout_s: f64,
    /// Most mass points per request.
    pub max_mass_points: u64,
    /// Most per-point rows per request.
    pub max_mass_point_rows: u64,
    /// Most cargo × load cases per request.
    pub max_evaluations: u64,
    /// Most work units per request.
    pub max_work_units: u64,
}

// ----------------------------------------------------------------------------------------------
// From engine values
// ----------------------------------------------------------------------------------------------

impl From<seafast_engine::ShipVector> for Coordinates {
    fn from(vector: seafast_engine::ShipVector) -> Self {
        Self {
            x: vector.x,
            y: vector.y,
            z: vector.z,
        }
    }
}

impl From<seafast_engine::ShipPoint> for Coordinates {
    fn from(point: seafast_engine::ShipPoint) -> Self {
        point.coords.into()
    }
}

impl<T> TrendTable<T> {
    /// A table with one entry per trend kind.
    pub fn from_fn(mut entry: impl FnMut(seafast_engine::direct::trends::TrendKind) -> T) -> Self {
        use seafast_engine::direct::trends::TrendKind;
        Self {
            slide_longitudinal: entry(TrendKind::SlideLongitudinal),
            slide_transverse: entry(TrendKind::SlideTransverse),
            slide_horizontal: entry(TrendKind::SlideHorizontal),
            lift: entry(TrendKind::Lift),
            tip_port: entry(TrendKind::TipPort),
            tip_starboard: entry(TrendKind::TipStarboard),
            tip_forward: entry(TrendKind::TipForward),
            tip_aft: entry(TrendKind::TipAft),
            twist: entry(TrendKind::Twist),
        }
    }
}
