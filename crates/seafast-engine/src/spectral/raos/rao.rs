//! The canonical six-degree-of-freedom RAO of the ship at its motion reference point `R`
//! (docs/spectral-method.md §2.1), the raft RAO (S2), and [`ShipRaos`], through which the rest
//! of the engine asks for the RAO at a wave frequency and heading whatever its source.
//!
//! ```text
//! H = (H1 … H6) = (surge, sway, heave, roll, pitch, yaw) of R, per unit wave amplitude
//! x(t) = Re{H·a·e^{+iω_e t}},  arg H = lead over the wave crest passing R
//! H_raft(ω, β) = (−i cos β, −i sin β, 1, −i k sin β, +i k cos β, 0),  k = ω²/g         (S2)
//! mirror about the centre line: H_j(360° − β) = σ_j·H_j(β),  σ = (+1, −1, +1, −1, +1, −1)
//! ```

use std::fmt;
use std::ops::{Add, Index, IndexMut, Mul, Sub};

use nalgebra::{Complex, Vector3};

use crate::ShipVector;
use crate::quantities::Gravity;
use crate::spectral::raos::closed_form::ClosedFormRaos;
use crate::spectral::raos::interpolation::FrequencyBand;
use crate::spectral::raos::table::CanonicalTable;
use crate::spectral::sea::encounter::{heading_cos_sin, wave_number};

/// One of the six rigid-body degrees of freedom of the ship, in the order of the RAO vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Dof {
    /// Translation along x, positive forward (m/m).
    Surge,
    /// Translation along y, positive to port (m/m).
    Sway,
    /// Translation along z, positive up (m/m).
    Heave,
    /// Rotation about x, positive starboard down (rad/m).
    Roll,
    /// Rotation about y, positive bow down (rad/m).
    Pitch,
    /// Rotation about z, positive bow to port (rad/m).
    Yaw,
}

impl Dof {
    /// The six, in the order of the RAO vector (H1 … H6).
    pub const ALL: [Dof; 6] = [
        Dof::Surge,
        Dof::Sway,
        Dof::Heave,
        Dof::Roll,
        Dof::Pitch,
        Dof::Yaw,
    ];

    /// The position in the RAO vector, 0 (surge) … 5 (yaw).
    pub fn index(self) -> usize {
        self as usize
    }

    /// Whether this is a rotation (roll, pitch, yaw: rad/m) rather than a translation (m/m).
    pub fn is_rotation(self) -> bool {
        matches!(self, Dof::Roll | Dof::Pitch | Dof::Yaw)
    }

    /// The mirror sign σ_j of `H_j(360° − β) = σ_j·H_j(β)`: −1 for sway, roll and yaw, which
    /// change sign when port and starboard are exchanged, +1 for the others.
    pub fn mirror_sign(self) -> f64 {
        match self {
            Dof::Sway | Dof::Roll | Dof::Yaw => -1.0,
            Dof::Surge | Dof::Heave | Dof::Pitch => 1.0,
        }
    }

    /// The name of docs/spectral-method.md (and of `ship.raos.values`): `surge` … `yaw`.
    pub fn name(self) -> &'static str {
        match self {
            Dof::Surge => "surge",
            Dof::Sway => "sway",
            Dof::Heave => "heave",
            Dof::Roll => "roll",
            Dof::Pitch => "pitch",
            Dof::Yaw => "yaw",
        }
    }
}

impl fmt::Display for Dof {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(self.name())
    }
}

/// The canonical RAO at one wave frequency and heading: six complex values per unit wave
/// amplitude, translations in m/m and rotations in rad/m, phases leading the crest at `R`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rao([Complex<f64>; 6]);

impl Rao {
    /// No motion at all.
    pub const ZERO: Rao = Rao([Complex::new(0.0, 0.0); 6]);

    /// The RAO with `values` in the order of [`Dof::ALL`].
    pub fn new(values: [Complex<f64>; 6]) -> Self {
        Self(values)
    }

    /// The RAO from its translations (H1, H2, H3) in m/m and rotations (H4, H5, H6) in rad/m.
    pub fn from_parts(translation: Vector3<Complex<f64>>, rotation: Vector3<Complex<f64>>) -> Self {
        Self(std::array::from_fn(|j| {
            if j < 3 {
                translation[j]
            } else {
                rotation[j - 3]
            }
        }))
    }

    /// The value of one degree of freedom (m/m or rad/m).
    pub fn get(&self, dof: Dof) -> Complex<f64> {
        self.0[dof.index()]
    }

    /// The six values in the order of [`Dof::ALL`].
    pub fn values(&self) -> &[Complex<f64>; 6] {
        &self.0
    }

    /// `H_t = (H1, H2, H3)`, in m/m.
    pub fn translation(&self) -> Vector3<Complex<f64>> {
        Vector3::new(self.0[0], self.0[1], self.0[2])
    }

    /// `H_r = (H4, H5, H6)`, in rad/m.
    pub fn rotation(&self) -> Vector3<Complex<f64>> {
        Vector3::new(self.0[3], self.0[4], self.0[5])
    }

    /// The translation RAO of the ship-fixed point at `offset_m` (m) from the point this RAO is
    /// of, small rotations: `H_t + H_r × ρ` (S17), in m/m. The phase reference is unchanged.
    pub fn translation_at(&self, offset_m: &ShipVector) -> Vector3<Complex<f64>> {
        let offset = offset_m.map(|component| Complex::new(component, 0.0));
        self.translation() + self.rotation().cross(&offset)
    }

    /// The RAO of the mirror-image ship motion, `σ_j·H_j` (docs/spectral-method.md §2.2): the
    /// value at heading 360° − β of a ship symmetric about its centre line, from the one at β.
    pub fn mirrored(&self) -> Rao {
        let mut mirrored = *self;
        for dof in Dof::ALL {
            mirrored[dof] *= dof.mirror_sign();
        }
        mirrored
    }
}

impl Index<Dof> for Rao {
    type Output = Complex<f64>;

    fn index(&self, dof: Dof) -> &Complex<f64> {
        &self.0[dof.index()]
    }
}

impl IndexMut<Dof> for Rao {
    fn index_mut(&mut self, dof: Dof) -> &mut Complex<f64> {
        &mut self.0[dof.index()]
    }
}

impl Add for Rao {
    type Output = Rao;

    fn add(self, other: Rao) -> Rao {
        Rao(std::array::from_fn(|j| self.0[j] + other.0[j]))
    }
}

impl Sub for Rao {
    type Output = Rao;

    fn sub(self, other: Rao) -> Rao {
        Rao(std::array::from_fn(|j| self.0[j] - other.0[j]))
    }
}

impl Mul<f64> for Rao {
    type Output = Rao;

    fn mul(self, factor: f64) -> Rao {
        Rao(self.0.map(|value| value * factor))
    }
}

impl Mul<Complex<f64>> for Rao {
    type Output = Rao;

    fn mul(self, factor: Complex<f64>) -> Rao {
        Rao(self.0.map(|value| value * factor))
    }
}

/// The raft RAO (S2), the exact long-wave limit of any floating body: a body that follows the
/// surface of a wave of frequency `omega_rad_s` (rad/s) travelling to `heading_deg` (deg, the
/// canonical heading of docs/spectral-method.md §2.1) under gravity `gravity`, at the point
/// where the crest is measured.
pub fn raft(omega_rad_s: f64, heading_deg: f64, gravity: Gravity) -> Rao {
    let k = wave_number(omega_rad_s, gravity);
    let (cos, sin) = heading_cos_sin(heading_deg);
    let i = Complex::i();
    Rao([
        -i * cos,
        -i * sin,
        Complex::new(1.0, 0.0),
        -i * (k * sin),
        i * (k * cos),
        Complex::new(0.0, 0.0),
    ])
}

/// The ship's RAOs, from whichever source the request gives: the one place the rest of the
/// engine asks for "the RAO at (ω, β)".
#[derive(Debug, Clone, PartialEq)]
pub enum ShipRaos {
    /// A supplier's table in canonical form, interpolated complex-linearly with its
    /// outside-range policy (docs/spectral-method.md §2.3 steps 7–8). It holds at its own speed.
    Table(CanonicalTable),
    /// The closed-form estimate of §3, evaluated at the speed asked for.
    ClosedForm(ClosedFormRaos),
}

impl ShipRaos {
    /// The canonical RAO at wave frequency `omega_rad_s` (rad/s) and heading `heading_deg`
    /// (deg), for a ship at `speed_m_s` (m/s). A table holds at its own speed and ignores
    /// `speed_m_s`: the caller refuses a case whose speed differs from the table's (§12.2).
    pub fn rao(&self, omega_rad_s: f64, heading_deg: f64, speed_m_s: f64) -> Rao {
        match self {
            ShipRaos::Table(table) => table.rao(omega_rad_s, heading_deg),
            ShipRaos::ClosedForm(raos) => raos.rao(omega_rad_s, heading_deg, speed_m_s),
        }
    }

    /// The band `[ω₁, ω_n]` of a table, against which the caller measures the energy outside
    /// (`outside_range: reject`, `ship_raos.coverage`); `None` for the closed form, which
    /// covers every frequency.
    pub fn table_band(&self) -> Option<FrequencyBand> {
        match self {
            ShipRaos::Table(table) => Some(table.band()),
            ShipRaos::ClosedForm(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn assert_rao_eq(actual: Rao, expected: Rao, tolerance: f64) {
        for dof in Dof::ALL {
            assert_abs_diff_eq!(actual[dof].re, expected[dof].re, epsilon = tolerance);
            assert_abs_diff_eq!(actual[dof].im, expected[dof].im, epsilon = tolerance);
        }
    }

    #[test]
    fn degrees_of_freedom_have_their_order_kind_and_mirror_sign() {
        let indices: Vec<usize> = Dof::ALL.iter().map(|dof| dof.index()).collect();
        assert_eq!(indices, [0, 1, 2, 3, 4, 5]);
        let signs: Vec<f64> = Dof::ALL.iter().map(|dof| dof.mirror_sign()).collect();
        assert_eq!(signs, [1.0, -1.0, 1.0, -1.0, 1.0, -1.0]);
        let rotations: Vec<bool> = Dof::ALL.iter().map(|dof| dof.is_rotation()).collect();
        assert_eq!(rotations, [false, false, false, true, true, true]);
        assert_eq!(Dof::Pitch.to_string(), "pitch");
    }

    #[test]
    fn raft_of_head_and_beam_seas_follows_the_surface() {
        // ω = 0.5 rad/s: k = 0.25/9.81 = 0.0254842. Head seas (β = 180°, cos −1, sin 0):
        // (i, 0, 1, 0, −ik, 0); waves travelling to port (β = 90°): (0, −i, 1, −ik, 0, 0).
        let k = 0.25 / 9.81;
        let i = Complex::i();
        let zero = Complex::new(0.0, 0.0);
        let one = Complex::new(1.0, 0.0);
        assert_rao_eq(
            raft(0.5, 180.0, Gravity::STANDARD),
            Rao::new([i, zero, one, zero, -i * k, zero]),
            0.0,
        );
        assert_rao_eq(
            raft(0.5, 90.0, Gravity::STANDARD),
            Rao::new([zero, -i, one, -i * k, zero, zero]),
            0.0,
        );
        // −270° is the same heading as 90°.
        assert_eq!(
            raft(0.5, -270.0, Gravity::STANDARD),
            raft(0.5, 90.0, Gravity::STANDARD)
        );
    }

    #[test]
    fn raft_obeys_the_mirror_rule() {
        for heading in [0.0, 17.5, 45.0, 90.0, 135.0, 180.0, 222.0] {
            let mirrored = raft(0.7, 360.0 - heading, Gravity::STANDARD);
            assert_rao_eq(
                mirrored,
                raft(0.7, heading, Gravity::STANDARD).mirrored(),
                1e-15,
            );
        }
    }

    #[test]
    fn translation_at_an_offset_adds_the_rotation_cross_the_lever() {
        // H_r = (0, 0.01, 0) (pitch, bow down), ρ = (0, 0, 10): H_r × ρ = (0.01·10, 0, 0) —
        // a point 10 m above R surges forward when the bow goes down.
        let mut rao = Rao::ZERO;
        rao[Dof::Pitch] = Complex::new(0.01, 0.0);
        rao[Dof::Heave] = Complex::new(0.0, 1.0);
        let at = rao.translation_at(&ShipVector::new(0.0, 0.0, 10.0));
        assert_abs_diff_eq!(at.x.re, 0.1, epsilon = 1e-15);
        assert_eq!(at.y, Complex::new(0.0, 0.0));
        assert_eq!(at.z, Complex::new(0.0, 1.0));
        // Roll 0.02 (starboard down) at ρ = (0, 5, 0): H_r × ρ = (0, 0, 0.02·5) — the port
        // side rises.
        let mut roll = Rao::ZERO;
        roll[Dof::Roll] = Complex::new(0.02, 0.0);
        let at = roll.translation_at(&ShipVector::new(0.0, 5.0, 0.0));
        assert_abs_diff_eq!(at.z.re, 0.1, epsilon = 1e-15);
    }
}
