//! Load-case source: an instantaneous rigid-body state of the ship (`docs/model.md` §3.1).
//!
//! ```text
//! a(r) = a_R + α × ρ + ω × (ω × ρ),   ρ = r − R
//! f(r) = g_ship(φ, θ) − a(r)   ⇒   f0 = g_ship − a_R,   J = −[α]× − ([ω]×)²
//! ```

use crate::field::{SpecificForceField, gravity_in_ship_axes};
use crate::quantities::{Gravity, TiltAngle};
use crate::{ShipPoint, ShipVector};

/// The ship's attitude and motion at one instant.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RigidBodyState {
    /// Roll φ (positive starboard down).
    pub roll: TiltAngle,
    /// Pitch θ (positive bow down).
    pub pitch: TiltAngle,
    /// Acceleration of the motion reference point (surge, sway, heave), in m/s².
    pub linear_acceleration: ShipVector,
    /// Angular acceleration (roll, pitch, yaw), in rad/s².
    pub angular_acceleration: ShipVector,
    /// Angular velocity (roll, pitch, yaw), in rad/s.
    pub angular_velocity: ShipVector,
}

impl RigidBodyState {
    /// The specific-force field of this state about the motion reference point `reference`.
    pub fn field(&self, reference: ShipPoint, gravity: Gravity) -> SpecificForceField {
        let spin = self.angular_velocity.cross_matrix();
        SpecificForceField::new(
            reference,
            gravity_in_ship_axes(gravity, self.roll, self.pitch),
            -self.linear_acceleration,
            -self.angular_acceleration.cross_matrix() - spin * spin,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn field_matches_the_rigid_body_acceleration_at_a_point() {
        // R = 0, a_R = (0.5, 0, 1), α = (0.1, 0, 0), ω = (0, 0, 0.2), ρ = (10, 4, 3), level ship.
        // α × ρ = (0.1,0,0) × (10,4,3) = (0·3 − 0·4, 0·10 − 0.1·3, 0.1·4 − 0·10) = (0, −0.3, 0.4)
        // ω × ρ = (0,0,0.2) × (10,4,3) = (0·3 − 0.2·4, 0.2·10 − 0·3, 0) = (−0.8, 2, 0)
        // ω × (ω × ρ) = (0,0,0.2) × (−0.8,2,0) = (0 − 0.2·2, 0.2·(−0.8) − 0, 0) = (−0.4, −0.16, 0)
        // a = (0.5 − 0.4, −0.3 − 0.16, 1 + 0.4) = (0.1, −0.46, 1.4)
        // f = (0, 0, −9.81) − a = (−0.1, 0.46, −11.21)
        let state = RigidBodyState {
            linear_acceleration: ShipVector::new(0.5, 0.0, 1.0),
            angular_acceleration: ShipVector::new(0.1, 0.0, 0.0),
            angular_velocity: ShipVector::new(0.0, 0.0, 0.2),
            ..RigidBodyState::default()
        };
        let field = state.field(ShipPoint::origin(), Gravity::STANDARD);
        assert_relative_eq!(
            field.at(&ShipPoint::new(10.0, 4.0, 3.0)),
            ShipVector::new(-0.1, 0.46, -11.21),
            epsilon = 1e-12
        );
        assert_relative_eq!(field.gravity(), ShipVector::new(0.0, 0.0, -9.81));
    }

    #[test]
    fn reference_point_shifts_the_lever_arms() {
        // Pitch acceleration 0.03 rad/s² about R = (100, 0, 0); a point at R has no pitch
        // acceleration, a point 10 m above R has a_x = α_y·ρ_z = 0.3 ⇒ f_x = −0.3.
        let state = RigidBodyState {
            angular_acceleration: ShipVector::new(0.0, 0.03, 0.0),
            ..RigidBodyState::default()
        };
        let field = state.field(ShipPoint::new(100.0, 0.0, 0.0), Gravity::STANDARD);
        assert_relative_eq!(field.at(&ShipPoint::new(100.0, 0.0, 0.0)).x, 0.0);
        assert_relative_eq!(
            field.at(&ShipPoint::new(100.0, 0.0, 10.0)).x,
            -0.3,
            epsilon = 1e-12
        );
    }
}
