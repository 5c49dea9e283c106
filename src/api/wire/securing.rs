//! Securing devices in, securing checks and their breakdowns out (direct and CSS alike).

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{Coordinates, TrendUnit};

from_objects_only!(
    SecuringInput,
    DeviceInput,
    DeviceAnglesInput,
    PullsTowardInput,
);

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

// Not built on `TrendOutput`: a check has no direction, its capacity counts the devices (and
// says so), and a flattened `TrendOutput` would be an `allOf` in the OpenAPI document.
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
    use seafast_engine::cargo::footprint::TippingEdge;
    use seafast_engine::securing::balance::Check;
    match check {
        Check::SlidePort => "slide_port",
        Check::SlideStarboard => "slide_starboard",
        Check::SlideForward => "slide_forward",
        Check::SlideAft => "slide_aft",
        Check::Tip(TippingEdge::Port) => "tip_port",
        Check::Tip(TippingEdge::Starboard) => "tip_starboard",
        Check::Tip(TippingEdge::Forward) => "tip_forward",
        Check::Tip(TippingEdge::Aft) => "tip_aft",
        Check::RuleOfThumbPort => "rule_of_thumb_port",
        Check::RuleOfThumbStarboard => "rule_of_thumb_starboard",
    }
}

impl<T> SecuringChecksOutput<T> {
    /// The slot of one check.
    pub fn slot(&mut self, check: seafast_engine::securing::balance::Check) -> &mut Option<T> {
        use seafast_engine::cargo::footprint::TippingEdge;
        use seafast_engine::securing::balance::Check;
        match check {
            Check::SlidePort => &mut self.slide_port,
            Check::SlideStarboard => &mut self.slide_starboard,
            Check::SlideForward => &mut self.slide_forward,
            Check::SlideAft => &mut self.slide_aft,
            Check::Tip(TippingEdge::Port) => &mut self.tip_port,
            Check::Tip(TippingEdge::Starboard) => &mut self.tip_starboard,
            Check::Tip(TippingEdge::Forward) => &mut self.tip_forward,
            Check::Tip(TippingEdge::Aft) => &mut self.tip_aft,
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
