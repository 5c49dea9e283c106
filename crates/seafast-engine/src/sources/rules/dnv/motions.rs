//! The DNV ship motions (Sec.3) from the particulars: the formulas of the module docs of
//! [`super`].

use super::ship::{DnvShip, ServiceRestriction};
use crate::quantities::Gravity;
use std::f64::consts::PI;

/// Largest pitch amplitude θ, in degrees.
pub const MAX_PITCH_DEG: f64 = 20.0;

/// The rule's ship motions (Sec.3) with every intermediate value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DnvMotions {
    /// The acceleration parameter a0, dimensionless.
    pub a0: f64,
    /// The roll axis height above the baseline R, in m.
    pub roll_axis_height_m: f64,
    /// The roll period T_φ, in s.
    pub roll_period_s: f64,
    /// The roll amplitude φ (with f_p), in degrees. Not limited: negative when T_φ > 40 s.
    pub roll_deg: f64,
    /// The pitch period T_θ, in s.
    pub pitch_period_s: f64,
    /// The pitch amplitude θ (with f_p, at most 20°), in degrees.
    pub pitch_deg: f64,
    /// The speed v of the heave and pitch speed factors, in kn.
    pub speed_knots: f64,
    /// The length factor c of heave and pitch, dimensionless.
    pub c: f64,
    /// The heave speed factor s_h, dimensionless.
    pub heave_speed_factor: f64,
    /// The pitch speed factor s_p, dimensionless.
    pub pitch_speed_factor: f64,
    /// The draught factor f_T = T_LC/T_SC limited to 0.5 … 1.0, dimensionless.
    pub draught_factor: f64,
    /// The probability factor f_p = f_ps·f_r (scenario factor × service restriction factor),
    /// dimensionless.
    pub probability_factor: f64,
    /// The surge acceleration a_surge, in m/s².
    pub surge_m_s2: f64,
    /// The sway acceleration a_sway, in m/s².
    pub sway_m_s2: f64,
    /// The heave acceleration a_heave, in m/s².
    pub heave_m_s2: f64,
    /// The roll acceleration a_roll, in rad/s².
    pub roll_rad_s2: f64,
    /// The pitch acceleration a_pitch, in rad/s².
    pub pitch_rad_s2: f64,
}

/// The ship motions of `ship` under a service restriction and a load scenario factor f_ps
/// (1.0 for extreme sea loads; finite and greater than 0, validated by the caller), for
/// gravity g in m/s².
pub fn motions(
    ship: &DnvShip,
    restriction: ServiceRestriction,
    scenario_factor: f64,
    gravity: Gravity,
) -> DnvMotions {
    let g = gravity.get();
    let length = ship.rule_length;
    let f_p = scenario_factor * restriction.factor();
    let f_t = ship.draught_factor();
    let sqrt_gl = (g * length).sqrt();

    let a0 = (1.58 - 0.47 * ship.block_coefficient)
        * (2.4 / length.sqrt() + 34.0 / length - 600.0 / length.powi(2));
    let roll_axis_height = (ship.depth / 4.0 + ship.draught / 2.0).min(ship.depth / 2.0);

    let roll_period = 2.3 * PI * ship.roll_radius_of_gyration / (g * ship.gm).sqrt();
    // φ₁, the roll amplitude with f_p = 1, in degrees.
    let roll_unit = 9000.0 * (1.4 - 0.035 * roll_period) * ship.bilge_keel_factor()
        / ((1.15 * ship.breadth + 55.0) * PI);
    let roll = f_p * roll_unit;

    let pitch_period = (2.0 * PI * 0.6 * (1.0 + f_t) * length / g).sqrt();
    // θ before its limit, without f_p.
    let pitch_basic = 920.0 * length.powf(-0.84) * (1.0 + (2.57 / sqrt_gl).powf(1.2));
    let pitch = (f_p * pitch_basic).min(MAX_PITCH_DEG);
    let pitch_unit = pitch_basic.min(MAX_PITCH_DEG);

    let (speed, c, heave_speed_factor, pitch_speed_factor) = if length < 100.0 {
        let speed = 0.0;
        (
            speed,
            0.8 * (0.72 + 2.0 * length / 700.0),
            1.0 + 0.03 * speed,
            1.0 + 0.05 * speed,
        )
    } else if length < 150.0 {
        let speed = 0.1 * length - 10.0;
        let taper = 3.0 - length / 50.0;
        (
            speed,
            0.4 + length / 250.0,
            1.0 + 0.03 * speed * taper,
            1.0 + 0.05 * speed * taper,
        )
    } else {
        (5.0, 1.0, 1.0, 1.0)
    };

    let scale = f_p * a0 * g;
    DnvMotions {
        a0,
        roll_axis_height_m: roll_axis_height,
        roll_period_s: roll_period,
        roll_deg: roll,
        pitch_period_s: pitch_period,
        pitch_deg: pitch,
        speed_knots: speed,
        c,
        heave_speed_factor,
        pitch_speed_factor,
        draught_factor: f_t,
        probability_factor: f_p,
        surge_m_s2: 0.2 * (1.6 + 1.5 / sqrt_gl) * scale,
        sway_m_s2: 0.3 * (2.25 - 20.0 / sqrt_gl) * scale,
        heave_m_s2: c * heave_speed_factor * (1.15 - 6.5 / sqrt_gl) * scale,
        roll_rad_s2: f_p * roll_unit.to_radians() * (2.0 * PI / roll_period).powi(2),
        pitch_rad_s2: c
            * pitch_speed_factor
            * f_p
            * (1.75 - 22.0 / sqrt_gl)
            * pitch_unit.to_radians()
            * (2.0 * PI / pitch_period).powi(2),
    }
}
