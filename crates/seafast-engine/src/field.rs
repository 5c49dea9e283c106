//! The affine specific-force field of one load case (`docs/model.md` §3).
//!
//! The specific force `f(r)` is the force per unit mass the cargo must be held against, in
//! ship axes: gravity minus the point's acceleration (d'Alembert). Every load-case source
//! reduces to
//!
//! ```text
//! f(r) = f0 + J·(r − R),   f0 = gravity + inertial_at_reference
//! ```
//!
//! The gravity part is kept apart so that callers can report it (`/v1/accelerations`).

use crate::quantities::{Gravity, TiltAngle};
use crate::{ShipMatrix, ShipPoint, ShipVector};

/// An affine specific-force field `f(r) = gravity + inertial_at_reference + J·(r − R)`, in m/s².
#[derive(Debug, Clone, PartialEq)]
pub struct SpecificForceField {
    reference: ShipPoint,
    gravity: ShipVector,
    inertial_at_reference: ShipVector,
    gradient: ShipMatrix,
}

impl SpecificForceField {
    /// A field from its reference point `R` (m), its uniform gravity part (m/s²), its inertial
    /// part at `R` (m/s², minus the acceleration of `R`) and its gradient `J` (1/s²).
    pub fn new(
        reference: ShipPoint,
        gravity: ShipVector,
        inertial_at_reference: ShipVector,
        gradient: ShipMatrix,
    ) -> Self {
        Self {
            reference,
            gravity,
            inertial_at_reference,
            gradient,
        }
    }

    /// The specific force at `point`, in m/s².
    pub fn at(&self, point: &ShipPoint) -> ShipVector {
        self.offset() + self.gradient * (point - self.reference)
    }

    /// `f0`, the specific force at the reference point, in m/s².
    pub fn offset(&self) -> ShipVector {
        self.gravity + self.inertial_at_reference
    }

    /// The uniform gravity part, in ship axes, in m/s².
    pub fn gravity(&self) -> ShipVector {
        self.gravity
    }

    /// The gradient `J = ∂f/∂r`, in 1/s².
    pub fn gradient(&self) -> &ShipMatrix {
        &self.gradient
    }

    /// The reference point `R` the field is written about, in m.
    pub fn reference(&self) -> ShipPoint {
        self.reference
    }
}

/// Gravity in ship axes for a roll φ and pitch θ (yaw does not matter), in m/s²:
/// `g · (sin θ, −cos θ · sin φ, −cos θ · cos φ)` (`docs/model.md` §2).
pub fn gravity_in_ship_axes(gravity: Gravity, roll: TiltAngle, pitch: TiltAngle) -> ShipVector {
    let (sin_roll, cos_roll) = roll.radians().sin_cos();
    let (sin_pitch, cos_pitch) = pitch.radians().sin_cos();
    gravity.get() * ShipVector::new(sin_pitch, -cos_pitch * sin_roll, -cos_pitch * cos_roll)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn level_ship_gravity_points_down() {
        let g = gravity_in_ship_axes(
            Gravity::STANDARD,
            TiltAngle::default(),
            TiltAngle::default(),
        );
        assert_relative_eq!(g, ShipVector::new(0.0, 0.0, -9.81));
    }

    #[test]
    fn starboard_down_roll_pulls_to_starboard_and_bow_down_pitch_pulls_forward() {
        // Roll +30° (starboard down): g_y = −g·sin 30° = −4.905 (toward starboard, −y).
        let roll = TiltAngle::from_degrees(30.0).unwrap();
        let g = gravity_in_ship_axes(Gravity::STANDARD, roll, TiltAngle::default());
        assert_relative_eq!(g.y, -4.905, epsilon = 1e-12);
        assert_relative_eq!(g.z, -9.81 * 3f64.sqrt() / 2.0, epsilon = 1e-12);
        // Pitch +30° (bow down): g_x = +g·sin 30° = 4.905 (forward).
        let g = gravity_in_ship_axes(Gravity::STANDARD, TiltAngle::default(), roll);
        assert_relative_eq!(g.x, 4.905, epsilon = 1e-12);
    }

    #[test]
    fn field_is_affine_about_its_reference() {
        // f(r) = (0,0,−9.81) + (1,0,0) + J·(r − (1,2,3)), J = [[0,0,2],[0,0,0],[0,0,0]]:
        // at r = (1,2,5): f_x = 1 + 2·2 = 5.
        let mut gradient = ShipMatrix::zeros();
        gradient[(0, 2)] = 2.0;
        let field = SpecificForceField::new(
            ShipPoint::new(1.0, 2.0, 3.0),
            ShipVector::new(0.0, 0.0, -9.81),
            ShipVector::new(1.0, 0.0, 0.0),
            gradient,
        );
        assert_relative_eq!(
            field.at(&ShipPoint::new(1.0, 2.0, 5.0)),
            ShipVector::new(5.0, 0.0, -9.81)
        );
    }
}
