//! Load cases in (motion cases, instants, CSS Annex 13, the rule generators, and the kinds of
//! the spectral method, whose parts are in [`super::spectral`]), and the description of each
//! field they produce out.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{Coordinates, RegularWaveCaseInput, SeaStateCaseInput, SpectralCaseInput};

from_objects_only!(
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
    // An internally tagged union would take `["box", …]`, the tag first.
    LoadCaseInput,
);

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
    /// The spectral method's long term (docs/spectral-method.md §8, §12.2): the ship's RAOs
    /// (`ship.raos`) in a wave climate; gives statistics, not a field of its own.
    Spectral(SpectralCaseInput),
    /// One sea state of the spectral method (§7, §12.2): short-term statistics of the
    /// responses to it; gives statistics, not a field of its own.
    SeaState(SeaStateCaseInput),
    /// A regular wave of the spectral method (§10.3, §12.2): the amplitude and phase of each
    /// response to it.
    RegularWave(RegularWaveCaseInput),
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
            LoadCaseInput::Spectral(case) => &case.id,
            LoadCaseInput::SeaState(case) => &case.id,
            LoadCaseInput::RegularWave(case) => &case.id,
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
