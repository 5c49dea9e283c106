//! `POST /v1/limits`: the inverse questions of a CSS Annex 13 assessment.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{CargoInput, CssCaseInput, DeviceInput, ShipInput, TrendName};

from_objects_only!(LimitsOptions, LimitsRequest);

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
    #[schema(required = true)]
    pub max_significant_wave_height_m: Option<f64>,
    /// Every balance passes with f_R = 1 (any sea).
    pub passes_in_any_sea: bool,
    /// Some balance fails even as Hs → 0 (or one that does not depend on the sea fails).
    pub fails_in_calm_water: bool,
    /// The check that fails first beyond the limit (or in calm water); null when it passes in any sea.
    #[schema(required = true)]
    pub governing_check: Option<TrendName>,
    /// The smallest number of `added_device` copies per side (n pulling toward port and n
    /// toward starboard, 2n added in all; with a lengthwise pull ⌈n/2⌉ of each side's pull
    /// its way and ⌊n/2⌋ the other) that makes every balance pass at the assessment's wave
    /// height; null without `added_device` or when `max_devices_per_side` do not suffice.
    #[schema(required = true)]
    pub devices_per_side: Option<u32>,
}

/// The response of `POST /v1/limits`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct LimitsResponse {
    /// One per cargo item, in request order.
    pub results: Vec<CargoLimitsOutput>,
}
