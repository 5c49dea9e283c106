//! `POST /v1/analyses`: the request, and the results, trends, CSS numbers and summary of the
//! answer.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{
    CargoInput, Coordinates, FieldDescriptionOutput, LoadCaseInput, SecuringCheckOutput,
    SecuringChecksOutput, SecuringOutput, ShipInput,
};

from_objects_only!(AnalysisOptions, AnalysisRequest);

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

// The same fields as `GoverningCheckOutput`, kept apart because one type would change the
// OpenAPI document: the schemas differ in name and in what `occurs` says (a trend occurs, a check
// fails), and this one is inlined in `TrendTable_GoverningOutput` where the other is a component.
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

impl<T> TrendTable<T> {
    /// A table with one entry per trend kind.
    pub fn from_fn(mut entry: impl FnMut(seafast_engine::direct::trends::TrendKind) -> T) -> Self {
        use seafast_engine::cargo::footprint::TippingEdge;
        use seafast_engine::direct::trends::TrendKind;
        Self {
            slide_longitudinal: entry(TrendKind::SlideLongitudinal),
            slide_transverse: entry(TrendKind::SlideTransverse),
            slide_horizontal: entry(TrendKind::SlideHorizontal),
            lift: entry(TrendKind::Lift),
            tip_port: entry(TrendKind::Tip(TippingEdge::Port)),
            tip_starboard: entry(TrendKind::Tip(TippingEdge::Starboard)),
            tip_forward: entry(TrendKind::Tip(TippingEdge::Forward)),
            tip_aft: entry(TrendKind::Tip(TippingEdge::Aft)),
            twist: entry(TrendKind::Twist),
        }
    }
}
