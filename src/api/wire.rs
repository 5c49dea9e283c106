//! Wire types: the JSON contract of the API, with a unit in every field name.
//!
//! Request types reject unknown fields, so a typo such as `mass_kg` is an error rather than a
//! silently ignored field; they are turned into engine types only by [`super::validate`].

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// A point or vector in ship axes: x forward, y to port, z up. The unit is in the name of
/// the field that holds it (`center_m`, `force_kn`, …).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Coordinates {
    /// Forward component.
    pub x: f64,
    /// Port component.
    pub y: f64,
    /// Upward component.
    pub z: f64,
}

// ----------------------------------------------------------------------------------------------
// Requests
// ----------------------------------------------------------------------------------------------

/// The ship: its particulars and the motions the load cases refer to.
#[derive(Debug, Clone, Deserialize, ToSchema)]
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
#[serde(deny_unknown_fields)]
pub struct CargoInput {
    /// Unique, non-empty id.
    pub id: String,
    /// Friction coefficient μ of the contact, 0 ≤ μ ≤ 1.5 (Han et al. use 0.3).
    pub friction_coefficient: f64,
    /// Its mass distribution.
    pub geometry: GeometryInput,
    /// The rectangle it stands on; default the bottom face of its (lowest) box; required for
    /// points.
    #[serde(default)]
    pub footprint: Option<FootprintInput>,
    /// Split each box into a grid of mass points; absent: exact continuum integration.
    #[serde(default)]
    pub grid: Option<GridInput>,
}

/// A mass distribution.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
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
#[serde(deny_unknown_fields)]
pub struct CompositeInput {
    /// The boxes (at least one).
    pub parts: Vec<BoxInput>,
}

/// Explicit mass points.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PointsInput {
    /// The points (at least one).
    pub points: Vec<MassPointInput>,
}

/// A point mass.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MassPointInput {
    /// Mass, in t (greater than 0).
    pub mass_t: f64,
    /// Position, in m.
    pub position_m: Coordinates,
}

/// The contact rectangle, edges parallel to the ship axes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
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
#[serde(tag = "type", rename_all = "snake_case")]
pub enum LoadCaseInput {
    /// Combination factors on the ship's motion statistics; gives two extremes.
    MotionCase(MotionCaseInput),
    /// A rigid-body state at one instant; gives one result.
    Instant(InstantInput),
}

impl LoadCaseInput {
    /// Its id.
    pub fn id(&self) -> &str {
        match self {
            LoadCaseInput::MotionCase(case) => &case.id,
            LoadCaseInput::Instant(case) => &case.id,
        }
    }
}

/// A motion case (Han et al. [P5, P6]); factors not given are 0.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MotionCaseInput {
    /// Unique, non-empty id.
    pub id: String,
    /// Combination factors per specific-force component.
    #[serde(default)]
    pub factors: CombinationFactorsInput,
}

/// Combination factors per specific-force component; dimensionless.
#[derive(Debug, Clone, Default, Deserialize, ToSchema)]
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
#[serde(deny_unknown_fields)]
pub struct InstantInput {
    /// Unique, non-empty id.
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
#[serde(deny_unknown_fields, default)]
pub struct AnalysisOptions {
    /// Gravity, in m/s² (default 9.81).
    pub gravity_m_s2: f64,
    /// Return every mass point's load (needs a grid or a points geometry).
    pub include_mass_points: bool,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            gravity_m_s2: 9.81,
            include_mass_points: false,
        }
    }
}

/// The body of `POST /v1/analyses` and of `seafast analyze`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AnalysisRequest {
    /// The ship.
    pub ship: ShipInput,
    /// The cargo items (at least one).
    pub cargo: Vec<CargoInput>,
    /// The load cases (at least one).
    pub load_cases: Vec<LoadCaseInput>,
    /// Options.
    #[serde(default)]
    pub options: AnalysisOptions,
}

/// A point at which to evaluate the specific force.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct FieldPointInput {
    /// Unique, non-empty id.
    pub id: String,
    /// Its position, in m.
    pub position_m: Coordinates,
}

/// Options of `POST /v1/accelerations`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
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
#[serde(deny_unknown_fields)]
pub struct AccelerationRequest {
    /// The ship.
    pub ship: ShipInput,
    /// The points (at least one).
    pub points: Vec<FieldPointInput>,
    /// The load cases (at least one).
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

/// One cargo item in one load case (one extreme of a motion case).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CargoResultOutput {
    /// The cargo item's id.
    pub cargo_id: String,
    /// The load case's id.
    pub load_case_id: String,
    /// 1 or 2 for a motion case's extremes; null for an instant.
    pub extreme: Option<u8>,
    /// `<id>_1`, `<id>_2` for motion cases, `<id>` for instants.
    pub label: String,
    /// Mass, in t.
    pub mass_t: f64,
    /// Centre of gravity, in m.
    pub center_of_gravity_m: Coordinates,
    /// Specific force at the centre of gravity, in m/s².
    pub specific_force_at_cog_m_s2: Coordinates,
    /// Resultant force, in kN.
    pub force_kn: Coordinates,
    /// Moment about the centre of gravity, in kN·m.
    pub moment_about_cog_knm: Coordinates,
    /// Normal force on the footprint max(−F_z, 0), in kN.
    pub normal_force_kn: f64,
    /// μ·N, in kN.
    pub friction_capacity_kn: f64,
    /// Moment about the vertical through the footprint centre, counterclockwise positive, in kN·m.
    pub twist_moment_knm: f64,
    /// μ·Σ max(−F_zi, 0)·d_i, in kN·m.
    pub twist_friction_capacity_knm: f64,
    /// Every motion trend.
    pub trends: TrendTable<TrendOutput>,
    /// Per-point loads when `options.include_mass_points` is true; else null.
    pub mass_points: Option<Vec<MassPointOutput>>,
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
    /// utilisation ranks highest).
    pub governing: TrendTable<GoverningOutput>,
}

/// The response of `POST /v1/analyses`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct AnalysisResponse {
    /// One per cargo × load case × extreme, cargo-major, in request order.
    pub results: Vec<CargoResultOutput>,
    /// One per cargo item.
    pub summary: Vec<CargoSummaryOutput>,
}

/// The specific force at one point in one load case.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct FieldPointOutput {
    /// The point's id.
    pub point_id: String,
    /// The load case's id.
    pub load_case_id: String,
    /// 1 or 2 for a motion case's extremes; null for an instant.
    pub extreme: Option<u8>,
    /// `<id>_1`, `<id>_2` for motion cases, `<id>` for instants.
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

/// The response of `GET /healthz`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct Health {
    /// `ok` while the service serves.
    pub status: String,
    /// The service's version.
    pub version: String,
}

// ----------------------------------------------------------------------------------------------
// From engine values
// ----------------------------------------------------------------------------------------------

impl From<crate::engine::ShipVector> for Coordinates {
    fn from(vector: crate::engine::ShipVector) -> Self {
        Self {
            x: vector.x,
            y: vector.y,
            z: vector.z,
        }
    }
}

impl From<crate::engine::ShipPoint> for Coordinates {
    fn from(point: crate::engine::ShipPoint) -> Self {
        point.coords.into()
    }
}

impl<T> TrendTable<T> {
    /// A table with one entry per trend kind.
    pub fn from_fn(mut entry: impl FnMut(crate::engine::trends::TrendKind) -> T) -> Self {
        use crate::engine::trends::TrendKind;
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
