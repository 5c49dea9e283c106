//! The ship's motions as responses (`docs/spectral-method.md` §11): the twelve long-term
//! values of the paper's Table 2 at the motion reference point, each a separate response.
//!
//! A displacement is `H_j` itself (`a = e_j`, `b = 0` in (S20)); an acceleration is
//! `−ω_e²·H_j` (`a = 0`, `b = −e_j`). Each reaches its design value in its own worst cell at its
//! own phase, which is why motion cases combine them with factors.

use crate::spectral::raos::rao::Dof;
use crate::spectral::statistics::moments::ResponseCoefficients;

/// One of the twelve motion statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionQuantity {
    /// The displacement of a degree of freedom, in m (surge, sway, heave) or rad.
    Displacement(Dof),
    /// The acceleration of a degree of freedom, in m/s² or rad/s².
    Acceleration(Dof),
}

impl MotionQuantity {
    /// The twelve, displacements first, each in the order surge, sway, heave, roll, pitch, yaw.
    pub const ALL: [MotionQuantity; 12] = {
        let mut all = [MotionQuantity::Displacement(Dof::Surge); 12];
        let mut index = 0;
        while index < 6 {
            all[index] = MotionQuantity::Displacement(Dof::ALL[index]);
            all[index + 6] = MotionQuantity::Acceleration(Dof::ALL[index]);
            index += 1;
        }
        all
    };

    /// Its coefficients in the ship's six RAOs (S20).
    pub fn coefficients(self) -> ResponseCoefficients {
        let unit = |dof: Dof, value: f64| {
            let mut vector = [0.0; 6];
            vector[dof.index()] = value;
            vector
        };
        match self {
            MotionQuantity::Displacement(dof) => ResponseCoefficients {
                direct: unit(dof, 1.0),
                inertial: [0.0; 6],
            },
            MotionQuantity::Acceleration(dof) => ResponseCoefficients {
                direct: [0.0; 6],
                inertial: unit(dof, -1.0),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::Rao;
    use nalgebra::Complex;

    #[test]
    fn a_displacement_is_its_rao_and_an_acceleration_minus_omega_squared_times_it() {
        // Roll H4 = 0.02 − 0.01i rad/m at ω_e = 0.5: the roll response is H4 itself, the roll
        // acceleration −0.25·H4 = −0.005 + 0.0025i rad/s² per m.
        let mut raos = Rao::ZERO;
        raos[Dof::Roll] = Complex::new(0.02, -0.01);
        let roll = MotionQuantity::Displacement(Dof::Roll).coefficients();
        let roll_acceleration = MotionQuantity::Acceleration(Dof::Roll).coefficients();
        assert_eq!(roll.rao(&raos, 0.5), Complex::new(0.02, -0.01));
        assert_eq!(
            roll_acceleration.rao(&raos, 0.5),
            Complex::new(-0.005, 0.0025)
        );
        assert_eq!(
            MotionQuantity::ALL[3],
            MotionQuantity::Displacement(Dof::Roll)
        );
        assert_eq!(
            MotionQuantity::ALL[11],
            MotionQuantity::Acceleration(Dof::Yaw)
        );
    }
}
