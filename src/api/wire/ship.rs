//! The ship: its particulars and its long-term motion statistics.

use serde::Deserialize;
use utoipa::ToSchema;

use super::{Coordinates, RaosInput};

from_objects_only!(
    ShipInput,
    MotionStatisticsInput,
    MotionAmplitudesInput,
    MotionAccelerationsInput,
);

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
    /// The ship's six RAOs at its motion reference point (docs/spectral-method.md §12.1): a
    /// supplier's table with every convention declared (`source: table`, §2.2), or the
    /// closed-form estimate from the main particulars (`source: closed_form`, §3). Required by
    /// the `spectral`, `sea_state` and `regular_wave` load cases; requires `length_pp_m`, and
    /// the closed form also `breadth_m`, `draught_m` and `block_coefficient`.
    #[serde(default)]
    pub raos: Option<RaosInput>,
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
