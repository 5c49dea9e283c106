//! A cargo item as the engine sees it: its mass distribution, its footprint and the friction
//! of its contact, with the per-cargo precomputations every load case reuses.

use super::css_accelerations::{ExposedAreas, StowageLevel};
use super::distribution::{MassDistribution, MassMoments};
use super::footprint::Footprint;
use super::quantities::{FrictionCoefficient, InvalidQuantity};
use super::securing::Device;
use super::twist::TwistFriction;

/// Where a cargo item is stowed, for the CSS Annex 13 assessment.
#[derive(Debug, Clone, PartialEq)]
pub struct Stowage {
    /// Its stowage level.
    pub level: StowageLevel,
    /// Its areas exposed to wind and sloshing, in m².
    pub exposed_areas: ExposedAreas,
}

/// A cargo item's securing devices and the safety factor of their checks on direct loads.
#[derive(Debug, Clone, PartialEq)]
pub struct Securing {
    /// The devices, in request order.
    pub devices: Vec<Device>,
    /// CS = MSL / safety factor on direct loads (≥ 1).
    pub safety_factor: f64,
}

/// A validated cargo item, ready to be evaluated in any number of load cases.
#[derive(Debug, Clone, PartialEq)]
pub struct Cargo {
    distribution: MassDistribution,
    footprint: Footprint,
    friction: FrictionCoefficient,
    moments: MassMoments,
    twist: TwistFriction,
    stowage: Option<Stowage>,
    securing: Option<Securing>,
}

impl Cargo {
    /// A cargo item on `footprint`; without one, the bottom face of its lowest box is used.
    /// Explicit mass points have no bottom face, so they need a footprint.
    pub fn new(
        distribution: MassDistribution,
        footprint: Option<Footprint>,
        friction: FrictionCoefficient,
    ) -> Result<Self, InvalidQuantity> {
        let footprint = match footprint {
            Some(footprint) => footprint,
            None => distribution
                .parts()
                .iter()
                .min_by(|a, b| a.bottom_z().total_cmp(&b.bottom_z()))
                .map(Footprint::bottom_of)
                .ok_or_else(|| InvalidQuantity::new("is required for a points geometry"))?,
        };
        let moments = distribution.moments();
        let twist = TwistFriction::new(&distribution, &footprint);
        Ok(Self {
            distribution,
            footprint,
            friction,
            moments,
            twist,
            stowage: None,
            securing: None,
        })
    }

    /// The same cargo item, stowed as given.
    pub fn with_stowage(self, stowage: Stowage) -> Self {
        Self {
            stowage: Some(stowage),
            ..self
        }
    }

    /// The same cargo item, secured by `securing` (its devices are validated against this
    /// cargo's footprint).
    pub fn with_securing(self, securing: Securing) -> Self {
        Self {
            securing: Some(securing),
            ..self
        }
    }

    /// Where it is stowed, when given.
    pub fn stowage(&self) -> Option<&Stowage> {
        self.stowage.as_ref()
    }

    /// Its securing arrangement, when given.
    pub fn securing(&self) -> Option<&Securing> {
        self.securing.as_ref()
    }

    /// Its mass distribution.
    pub fn distribution(&self) -> &MassDistribution {
        &self.distribution
    }

    /// The rectangle it stands on.
    pub fn footprint(&self) -> &Footprint {
        &self.footprint
    }

    /// The friction coefficient of its contact.
    pub fn friction(&self) -> FrictionCoefficient {
        self.friction
    }

    /// Its mass moments.
    pub fn moments(&self) -> &MassMoments {
        &self.moments
    }

    /// Its twist-friction precomputation.
    pub fn twist(&self) -> &TwistFriction {
        &self.twist
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::ShipPoint;
    use crate::engine::distribution::MassPoint;
    use crate::engine::distribution::tests::block;
    use crate::engine::quantities::Mass;

    #[test]
    fn composite_stands_on_its_lowest_part() {
        // A 100 t transformer (z 1.5…4.5) on a 20 t steel base (z 0…0.5): footprint at z = 0
        // with the base's plan 8 × 3 m.
        let distribution = MassDistribution::continuum(vec![
            block(100.0, [0.0, 0.0, 3.0], [6.0, 2.5, 3.0]),
            block(20.0, [0.0, 0.0, 0.25], [8.0, 3.0, 0.5]),
        ])
        .unwrap();
        let friction = FrictionCoefficient::new(0.3).unwrap();
        let cargo = Cargo::new(distribution, None, friction).unwrap();
        assert_eq!(cargo.footprint().contact_z(), 0.0);
        assert_eq!(cargo.footprint().length(), 8.0);
        assert_eq!(cargo.footprint().breadth(), 3.0);
    }

    #[test]
    fn points_need_a_footprint() {
        let distribution = MassDistribution::points(vec![MassPoint::new(
            Mass::new(1.0).unwrap(),
            ShipPoint::origin(),
        )])
        .unwrap();
        let friction = FrictionCoefficient::new(0.3).unwrap();
        let error = Cargo::new(distribution, None, friction).unwrap_err();
        assert_eq!(error.message(), "is required for a points geometry");
    }
}
