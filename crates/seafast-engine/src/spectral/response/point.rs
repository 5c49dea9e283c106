//! The dynamic specific force at a ship-fixed point as a response of the ship's six RAOs
//! (`docs/spectral-method.md` §6, (S17)–(S18)).
//!
//! With ρ = r − R and small rotations, the point moves by `H_P = H_t + H_r × ρ` (S17), and the
//! dynamic specific force per metre of wave amplitude is
//!
//! ```text
//! F_P(ρ) = g·(H5, −H4, 0) + ω_e²·H_P(ρ)                                              (S18)
//! ```
//!
//! `g·(H5, −H4, 0)` is the first-order part of gravity in ship axes: bow-down pitch gives +x,
//! starboard-down roll gives −y. In the coefficients of (S20) each component is
//! `Σ_j (a_j + ω_e²·b_j)·H_j`:
//!
//! ```text
//! f_x: a = g·e5,    b = e1 + ρ_z·e5 − ρ_y·e6
//! f_y: a = −g·e4,   b = e2 − ρ_z·e4 + ρ_x·e6
//! f_z: a = 0,       b = e3 + ρ_y·e4 − ρ_x·e5
//! ```

use crate::ShipVector;
use crate::quantities::Gravity;
use crate::spectral::statistics::moments::ResponseCoefficients;

/// The coefficients of the dynamic specific force components `f_x, f_y, f_z` (m/s² per m of
/// wave amplitude) at a point `offset` = r − R (m) from the motion reference point.
pub fn specific_force(offset: ShipVector, gravity: Gravity) -> [ResponseCoefficients; 3] {
    let (g, [x, y, z]) = (gravity.get(), [offset.x, offset.y, offset.z]);
    [
        ResponseCoefficients {
            direct: [0.0, 0.0, 0.0, 0.0, g, 0.0],
            inertial: [1.0, 0.0, 0.0, 0.0, z, -y],
        },
        ResponseCoefficients {
            direct: [0.0, 0.0, 0.0, -g, 0.0, 0.0],
            inertial: [0.0, 1.0, 0.0, -z, 0.0, x],
        },
        ResponseCoefficients {
            direct: [0.0; 6],
            inertial: [0.0, 0.0, 1.0, y, -x, 0.0],
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::{Dof, Rao, raft};
    use approx::assert_abs_diff_eq;
    use nalgebra::Complex;

    fn gravity() -> Gravity {
        Gravity::new(9.81).unwrap()
    }

    fn only(dof: Dof, value: Complex<f64>) -> Rao {
        let mut raos = Rao::ZERO;
        raos[dof] = value;
        raos
    }

    fn force(offset: ShipVector, raos: &Rao, encounter: f64) -> [Complex<f64>; 3] {
        specific_force(offset, gravity()).map(|component| component.rao(raos, encounter))
    }

    #[test]
    fn a_raft_feels_only_the_vertical_acceleration_of_the_surface() {
        // §14 T9: the raft RAO (S2) at U = 0, ρ = 0, any β: F = g·(H5, −H4, 0) + ω²·(H1, H2, H3)
        // with H1 = −i cos β, H5 = +ik cos β, k = ω²/g gives F_x = i·ω² cos β − i·ω² cos β = 0,
        // likewise F_y = 0, and F_z = ω²: the free surface is an isobar. With the sign of the
        // roll-gravity term flipped (+g·H4), |f_y| = 2gk|sin β|: at k = 10⁻⁵ (ω² = 9.81·10⁻⁵),
        // β = 90°, 2·9.81·10⁻⁵ = 1.962·10⁻⁴.
        for heading in [0.0, 30.0, 90.0, 135.0, 200.0, 300.0] {
            let omega = 0.7;
            let rao = raft(omega, heading, gravity());
            let [x, y, z] = force(ShipVector::zeros(), &rao, omega);
            assert_abs_diff_eq!(x.norm(), 0.0, epsilon = 1e-15);
            assert_abs_diff_eq!(y.norm(), 0.0, epsilon = 1e-15);
            assert_abs_diff_eq!(
                (z - Complex::new(omega * omega, 0.0)).norm(),
                0.0,
                epsilon = 1e-15
            );
        }
        let omega = (9.81e-5_f64).sqrt();
        let rao = raft(omega, 90.0, gravity());
        let flipped = ResponseCoefficients {
            direct: [0.0, 0.0, 0.0, 9.81, 0.0, 0.0],
            inertial: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        };
        assert_abs_diff_eq!(flipped.rao(&rao, omega).norm(), 1.962e-4, epsilon = 1e-12);
    }

    #[test]
    fn pure_roll_gives_gravity_plus_the_lever_arm() {
        // §14 T10: H4 = 0.01 rad/m, ω = 0.5 rad/s, U = 0, a point 30 m above R:
        // f_y = −g·H4 − ω²·H4·ρ_z = −0.01·(9.81 + 0.25·30) = −0.17310 m/s² per m, the Noble
        // Denton roll-plus-lever form; f_x = 0 and f_z = ω²·H4·ρ_y = 0 on the centre line.
        let [x, y, z] = force(
            ShipVector::new(0.0, 0.0, 30.0),
            &only(Dof::Roll, Complex::new(0.01, 0.0)),
            0.5,
        );
        assert_abs_diff_eq!(y.re, -0.17310, epsilon = 1e-12);
        assert_eq!([x.norm(), y.im, z.norm()], [0.0; 3]);
    }

    #[test]
    fn pure_heave_is_uniform_and_any_rao_differs_by_the_rotation_lever() {
        // §14 T11: H3 = 0.8 gives F = (0, 0, ω_e²·0.8) at every point; for any H,
        // F(p2) − F(p1) = ω_e²·H_r × (p2 − p1). With ω_e = 0.7: 0.49·0.8 = 0.392.
        let encounter = 0.7;
        let heave = only(Dof::Heave, Complex::new(0.8, 0.0));
        for point in [ShipVector::zeros(), ShipVector::new(40.0, -12.0, 25.0)] {
            let [x, y, z] = force(point, &heave, encounter);
            assert_eq!([x.norm(), y.norm(), z.im], [0.0; 3]);
            assert_abs_diff_eq!(z.re, 0.392, epsilon = 1e-15);
        }
        let raos = Rao::new(
            [
                (0.3, -0.1),
                (0.2, 0.4),
                (-0.5, 0.1),
                (0.01, -0.02),
                (0.003, 0.004),
                (-0.002, 0.001),
            ]
            .map(|(re, im)| Complex::new(re, im)),
        );
        let (p1, p2) = (
            ShipVector::new(-10.0, 5.0, 3.0),
            ShipVector::new(30.0, -8.0, 20.0),
        );
        let (f1, f2) = (force(p1, &raos, encounter), force(p2, &raos, encounter));
        let lever = p2 - p1;
        let rotation = [raos[Dof::Roll], raos[Dof::Pitch], raos[Dof::Yaw]];
        // H_r × d, written out: (H5·d_z − H6·d_y, H6·d_x − H4·d_z, H4·d_y − H5·d_x).
        let cross = [
            rotation[1] * lever.z - rotation[2] * lever.y,
            rotation[2] * lever.x - rotation[0] * lever.z,
            rotation[0] * lever.y - rotation[1] * lever.x,
        ];
        for axis in 0..3 {
            let difference = f2[axis] - f1[axis] - cross[axis] * (encounter * encounter);
            assert_abs_diff_eq!(difference.norm(), 0.0, epsilon = 1e-14);
        }
    }
}
