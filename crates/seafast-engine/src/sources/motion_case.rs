//! Load-case source: a motion case, i.e. combination factors on the ship's long-term motion
//! statistics (Han et al. 2024 [P5, P6]; `docs/model.md` §3.2). With `(x, y, z) = r − R`:
//!
//! ```text
//! θe = C_xG·Θ        φe = C_yG·Φ
//! f_x = C_xS·A_surge + C_xP·A_pitch·z − C_xY·A_yaw·y − g·sin θe
//! f_y = C_yS·A_sway  − C_yR·A_roll·z  + C_yY·A_yaw·x + g·sin φe
//! f_z = C_zH·A_heave + C_zR·A_roll·y  − C_zP·A_pitch·x − g·cos φe·cos θe
//! ```
//!
//! Extreme 2 reverses every dynamic term and both angles θe, φe. Each component has its own
//! factor, so this is built as its own affine field, not as a rigid-body state.

use crate::field::SpecificForceField;
use crate::quantities::{
    AngularAcceleration, CombinationFactor, Gravity, LinearAcceleration, TiltAngle,
};
use crate::{ShipMatrix, ShipPoint, ShipVector};

/// Single amplitudes of the ship's long-term motion statistics that a motion case combines.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MotionStatistics {
    /// Roll amplitude Φ.
    pub roll_amplitude: TiltAngle,
    /// Pitch amplitude Θ.
    pub pitch_amplitude: TiltAngle,
    /// Surge acceleration amplitude A_surge, in m/s².
    pub surge_acceleration: LinearAcceleration,
    /// Sway acceleration amplitude A_sway, in m/s².
    pub sway_acceleration: LinearAcceleration,
    /// Heave acceleration amplitude A_heave, in m/s².
    pub heave_acceleration: LinearAcceleration,
    /// Roll acceleration amplitude A_roll, in rad/s².
    pub roll_acceleration: AngularAcceleration,
    /// Pitch acceleration amplitude A_pitch, in rad/s².
    pub pitch_acceleration: AngularAcceleration,
    /// Yaw acceleration amplitude A_yaw, in rad/s².
    pub yaw_acceleration: AngularAcceleration,
}

/// The combination factors of the longitudinal specific force `f_x`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LongitudinalFactors {
    /// C_xS, on the surge acceleration.
    pub surge: CombinationFactor,
    /// C_xP, on the pitch acceleration.
    pub pitch: CombinationFactor,
    /// C_xY, on the yaw acceleration.
    pub yaw: CombinationFactor,
    /// C_xG, on the pitch amplitude in the gravity term.
    pub gravity: CombinationFactor,
}

/// The combination factors of the transverse specific force `f_y`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TransverseFactors {
    /// C_yS, on the sway acceleration.
    pub sway: CombinationFactor,
    /// C_yR, on the roll acceleration.
    pub roll: CombinationFactor,
    /// C_yY, on the yaw acceleration.
    pub yaw: CombinationFactor,
    /// C_yG, on the roll amplitude in the gravity term.
    pub gravity: CombinationFactor,
}

/// The combination factors of the vertical specific force `f_z`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VerticalFactors {
    /// C_zH, on the heave acceleration.
    pub heave: CombinationFactor,
    /// C_zR, on the roll acceleration.
    pub roll: CombinationFactor,
    /// C_zP, on the pitch acceleration.
    pub pitch: CombinationFactor,
}

/// The gravity angles θe = C_xG·Θ and φe = C_yG·Φ of a motion case stay strictly within this,
/// in degrees: beyond it the weight would point up.
pub const MAX_GRAVITY_ANGLE_DEG: f64 = 90.0;

/// The angle of the gravity vector that a gravity factor gives on an amplitude, in degrees:
/// `Ok` within ±[`MAX_GRAVITY_ANGLE_DEG`], else `Err` with the angle.
pub fn gravity_angle_deg(factor: CombinationFactor, amplitude: TiltAngle) -> Result<f64, f64> {
    let angle = (factor.get() * amplitude.radians()).to_degrees();
    if angle.abs() < MAX_GRAVITY_ANGLE_DEG {
        Ok(angle)
    } else {
        Err(angle)
    }
}

/// A motion case: one set of combination factors (e.g. MC1 … MC6 of Lloyd's Register).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CombinationFactors {
    /// Factors of `f_x`.
    pub longitudinal: LongitudinalFactors,
    /// Factors of `f_y`.
    pub transverse: TransverseFactors,
    /// Factors of `f_z`.
    pub vertical: VerticalFactors,
}

/// Which of the two extremes of a motion case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Extreme {
    /// The factors as given (the paper's `MC1_1`).
    First,
    /// Every dynamic term and both gravity angles reversed (`MC1_2`).
    Second,
}

impl Extreme {
    /// Both extremes, in label order.
    pub const BOTH: [Extreme; 2] = [Extreme::First, Extreme::Second];

    /// 1 or 2, as in the labels `<id>_1`, `<id>_2`.
    pub fn number(self) -> u8 {
        match self {
            Extreme::First => 1,
            Extreme::Second => 2,
        }
    }
}

impl CombinationFactors {
    /// The specific-force field of one extreme of this motion case, about the motion reference
    /// point `reference`.
    pub fn field(
        &self,
        statistics: &MotionStatistics,
        extreme: Extreme,
        reference: ShipPoint,
        gravity: Gravity,
    ) -> SpecificForceField {
        let (x, y, z) = (&self.longitudinal, &self.transverse, &self.vertical);
        let s = statistics;
        let g = gravity.get();
        let pitch_angle = x.gravity.get() * s.pitch_amplitude.radians();
        let roll_angle = y.gravity.get() * s.roll_amplitude.radians();
        let sign = match extreme {
            Extreme::First => 1.0,
            Extreme::Second => -1.0,
        };
        let gravity_part = ShipVector::new(
            -sign * g * pitch_angle.sin(),
            sign * g * roll_angle.sin(),
            -g * roll_angle.cos() * pitch_angle.cos(),
        );
        let inertial = ShipVector::new(
            x.surge.get() * s.surge_acceleration.get(),
            y.sway.get() * s.sway_acceleration.get(),
            z.heave.get() * s.heave_acceleration.get(),
        );
        let (roll, pitch, yaw) = (
            s.roll_acceleration.get(),
            s.pitch_acceleration.get(),
            s.yaw_acceleration.get(),
        );
        #[rustfmt::skip]
        let gradient = ShipMatrix::new(
            0.0,                        -x.yaw.get() * yaw,        x.pitch.get() * pitch,
            y.yaw.get() * yaw,          0.0,                       -y.roll.get() * roll,
            -z.pitch.get() * pitch,     z.roll.get() * roll,       0.0,
        );
        SpecificForceField::new(reference, gravity_part, sign * inertial, sign * gradient)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    // The paper's 21000 TEU statistics (Table 2): Φ = 27.502°, Θ = 6.8755°, A_surge 0.59,
    // A_sway 1.65, A_heave 3.33 m/s², A_roll 0.05, A_pitch 0.03, A_yaw 0.01 rad/s².
    use crate::fixtures::paper_statistics;
    use approx::assert_relative_eq;

    fn factor(value: f64) -> CombinationFactor {
        CombinationFactor::new(value).unwrap()
    }

    /// The README's MC1 factors, with yaw (0.4) and roll (0.2) terms added so that every entry
    /// of the gradient is exercised.
    fn mc1() -> CombinationFactors {
        CombinationFactors {
            longitudinal: LongitudinalFactors {
                surge: factor(1.0),
                pitch: factor(-1.0),
                yaw: factor(0.4),
                gravity: factor(0.7),
            },
            transverse: TransverseFactors {
                yaw: factor(0.4),
                ..TransverseFactors::default()
            },
            vertical: VerticalFactors {
                heave: factor(0.9),
                roll: factor(0.2),
                pitch: factor(-1.0),
            },
        }
    }

    #[test]
    fn gravity_angles_stay_within_a_right_angle() {
        // 0.5 × 27.502° = 13.751°; 3.3 × 27.502° = 90.757° would tip the weight upward.
        let roll = TiltAngle::from_degrees(27.502).unwrap();
        let angle = gravity_angle_deg(CombinationFactor::new(0.5).unwrap(), roll).unwrap();
        assert!((angle - 13.751).abs() < 1e-9);
        let beyond = gravity_angle_deg(CombinationFactor::new(3.3).unwrap(), roll).unwrap_err();
        assert!((beyond - 90.7566).abs() < 1e-9);
    }

    #[test]
    fn first_extreme_follows_the_paper_formulas_term_by_term() {
        // Point ρ = (128, −19.5, 35.5) from R = 0, g = 9.81, MC1:
        // θe = 0.7·6.8755° = 4.81285° → sin = 0.0839013, cos = 0.9964741; φe = 0.
        // f_x = 1·0.59 + (−1)·0.03·35.5 − 0.4·0.01·(−19.5) − 9.81·0.0839013
        //     = 0.59 − 1.065 + 0.078 − 0.8230720 = −1.2200720
        // f_y = 0 − 0 + 0.4·0.01·128 + 0 = 0.512
        // f_z = 0.9·3.33 + 0.2·0.05·(−19.5) − (−1)·0.03·128 − 9.81·0.9964741
        //     = 2.997 − 0.195 + 3.84 − 9.7754106 = −3.1334106
        let theta: f64 = (0.7 * 6.8755f64).to_radians();
        let expected_x = 0.59 - 1.065 + 0.078 - 9.81 * theta.sin();
        let expected_z = 2.997 - 0.195 + 3.84 - 9.81 * theta.cos();
        assert_relative_eq!(expected_x, -1.2200720, epsilon = 1e-6);
        assert_relative_eq!(expected_z, -3.1334106, epsilon = 1e-6);
        let field = mc1().field(
            &paper_statistics(),
            Extreme::First,
            ShipPoint::origin(),
            Gravity::STANDARD,
        );
        let f = field.at(&ShipPoint::new(128.0, -19.5, 35.5));
        assert_relative_eq!(
            f,
            ShipVector::new(expected_x, 0.512, expected_z),
            epsilon = 1e-12
        );
    }

    #[test]
    fn second_extreme_reverses_horizontal_entirely_and_only_the_vertical_dynamic_part() {
        let statistics = paper_statistics();
        let point = ShipPoint::new(-40.0, 12.0, 30.0);
        let at = |extreme| {
            mc1()
                .field(&statistics, extreme, ShipPoint::origin(), Gravity::STANDARD)
                .at(&point)
        };
        let (first, second) = (at(Extreme::First), at(Extreme::Second));
        let theta: f64 = (0.7 * 6.8755f64).to_radians();
        let static_z = -9.81 * theta.cos();
        assert_relative_eq!(second.x, -first.x, epsilon = 1e-12);
        assert_relative_eq!(second.y, -first.y, epsilon = 1e-12);
        assert_relative_eq!(second.z - static_z, -(first.z - static_z), epsilon = 1e-12);
    }

    #[test]
    fn gradient_entries_are_those_of_the_model() {
        // J_xz = C_xP·A_pitch = −0.03, J_xy = −C_xY·A_yaw = −0.004, J_yz = −C_yR·A_roll = 0,
        // J_yx = C_yY·A_yaw = 0.004, J_zy = C_zR·A_roll = 0.01, J_zx = −C_zP·A_pitch = 0.03.
        let field = mc1().field(
            &paper_statistics(),
            Extreme::First,
            ShipPoint::origin(),
            Gravity::STANDARD,
        );
        let j = field.gradient();
        assert_relative_eq!(j[(0, 2)], -0.03);
        assert_relative_eq!(j[(0, 1)], -0.004);
        assert_relative_eq!(j[(1, 2)], 0.0);
        assert_relative_eq!(j[(1, 0)], 0.004);
        assert_relative_eq!(j[(2, 1)], 0.01);
        assert_relative_eq!(j[(2, 0)], 0.03);
        assert_eq!(j.diagonal(), ShipVector::zeros());
    }

    #[test]
    fn beam_sea_gravity_factor_pushes_to_port_on_the_first_extreme() {
        // C_yG = 1, Φ = 27.502°: f_y = +g·sin Φ = 9.81·0.4617796 = 4.530058 (port).
        let factors = CombinationFactors {
            transverse: TransverseFactors {
                gravity: factor(1.0),
                ..TransverseFactors::default()
            },
            ..CombinationFactors::default()
        };
        let field = factors.field(
            &paper_statistics(),
            Extreme::First,
            ShipPoint::origin(),
            Gravity::STANDARD,
        );
        assert_relative_eq!(field.gravity().y, 4.530058, epsilon = 1e-6);
    }
}
