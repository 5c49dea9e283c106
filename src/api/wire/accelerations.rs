//! `POST /v1/accelerations`: points in, the specific force at each out.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{Coordinates, LoadCaseInput, ShipInput};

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
    /// One per point × load case × extreme, point-major, in request order.
    pub results: Vec<FieldPointOutput>,
}
