//! `POST /v1/accelerations`: points in, the specific force at each out.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{
    Coordinates, LoadCaseInput, ShipInput, ShipRaosOutput, SpectralCaseOutput, SpectralPointOutput,
    SpectralWarningOutput,
};

from_objects_only!(FieldPointInput, AccelerationOptions, AccelerationRequest);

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
    /// Whether `ship_raos.canonical` echoes the table after its conversion to the canonical
    /// conventions (default false; docs/spectral-method.md §12.4).
    pub echo_canonical_raos: bool,
}

impl Default for AccelerationOptions {
    fn default() -> Self {
        Self {
            gravity_m_s2: 9.81,
            echo_canonical_raos: false,
        }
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

/// The specific force at one point in one load case.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct FieldPointOutput {
    /// The point's id.
    pub point_id: String,
    /// The load case's id.
    pub load_case_id: String,
    /// 1 or 2 for a motion case's extremes; null otherwise.
    #[schema(required = true)]
    pub extreme: Option<u8>,
    /// Names the result: `<id>_1` and `<id>_2` for a motion case's two extremes (`_1` the
    /// combination factors as given, `_2` every dynamic term and both angles reversed, as the
    /// paper's MC1_1, MC1_2), `<id>:<case>` for a case a rule generates (`roll+heave+`,
    /// `dnv:r1_c1_port`, …), `<id>` for an instant or a css_annex13 case.
    pub label: String,
    /// Specific force (gravity minus acceleration), in m/s².
    pub specific_force_m_s2: Coordinates,
    /// Its gravity part in ship axes, in m/s²; the dynamic part is the difference.
    pub gravity_m_s2: Coordinates,
}

/// The response of `POST /v1/accelerations`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct AccelerationResponse {
    /// One per point × load case × extreme, point-major, in request order (spectral-kind
    /// cases have no field and no row here).
    pub results: Vec<FieldPointOutput>,
    /// The statistics of the dynamic specific force per point × spectral-kind case
    /// (`spectral`, `sea_state`, `regular_wave`), point-major, in request order; absent
    /// without such a case (docs/spectral-method.md §12.3).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[schema(nullable = false)]
    pub spectral: Vec<SpectralPointOutput>,
    /// Each spectral-kind case as resolved; absent without one.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[schema(nullable = false)]
    pub spectral_cases: Vec<SpectralCaseOutput>,
    /// The ship's RAOs as used, with the table's checks and coverage; absent without a
    /// spectral-kind case.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub ship_raos: Option<ShipRaosOutput>,
    /// Warnings of the spectral method (closed-form RAOs, table coverage, large roll);
    /// absent without a spectral-kind case.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[schema(nullable = false)]
    pub warnings: Vec<SpectralWarningOutput>,
}
