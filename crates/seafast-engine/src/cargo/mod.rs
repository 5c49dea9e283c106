//! A cargo item as the engine sees it: its mass distribution, its footprint and the friction
//! of its contact, with the per-cargo precomputations every load case reuses
//! (`docs/model.md` §4).
//!
//! - [`distribution`]: its mass, as uniform boxes (continuum or grid) or explicit points;
//! - [`footprint`]: the rectangle it stands on and its tipping edges;
//! - [`plan_coverage`]: whether the bottoms of its lowest parts fill that rectangle.

pub mod distribution;
pub mod footprint;
pub mod plan_coverage;

use crate::cargo::distribution::{MassDistribution, MassMoments};
use crate::cargo::footprint::Footprint;
use crate::css::accelerations::{ExposedAreas, StowageLevel};
use crate::direct::twist::TwistFriction;
use crate::quantities::{FrictionCoefficient, InvalidQuantity};
use crate::securing::device::Device;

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
    /// A cargo item on `footprint`; without one, on the bounding rectangle of the bottoms of its
    /// parts at the lowest level ([`Footprint::under`]). Explicit mass points have no bottom
    /// face, so they need a footprint.
    pub fn new(
        distribution: MassDistribution,
        footprint: Option<Footprint>,
        friction: FrictionCoefficient,
    ) -> Result<Self, InvalidQuantity> {
        let footprint = match footprint {
            Some(footprint) => footprint,
            None => Footprint::under(distribution.parts())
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

    /// The same cargo item stowed at `level`, exposed to wind and sloshing by `exposed_areas`
    /// or, without them, by the faces of the box that bounds its parts or points
    /// (`docs/decisions.md`, "Default exposed areas").
    pub fn stowed_at(self, level: StowageLevel, exposed_areas: Option<ExposedAreas>) -> Self {
        let exposed_areas = exposed_areas.unwrap_or_else(|| {
            let (low, high) = self.distribution.bounds();
            let size = high - low;
            ExposedAreas::of_bounding_box(level, size.x, size.y, size.z)
        });
        self.with_stowage(Stowage {
            level,
            exposed_areas,
        })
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
    use crate::ShipPoint;
    use crate::cargo::distribution::MassPoint;
    use crate::cargo::footprint::TippingEdge;
    use crate::direct::loads::CargoLoads;
    use crate::fixtures::block;
    use crate::quantities::{Gravity, Mass};
    use crate::sources::instant::RigidBodyState;
    use approx::assert_relative_eq;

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
    fn skids_stand_on_the_rectangle_that_spans_both() {
        // Two 5 t skids 10 × 0.5 × 0.5 m at y = ±2 under a 190 t box 10 × 4.5 × 4 m: the skids'
        // bottoms span y = −2.25 … 2.25, so the footprint is 10 × 4.5 m centred on (0, 0, 0).
        // At rest the 200 t weight (1962 kN) acts at y = 0, 2.25 m inside each side edge:
        // restoring moment 1962 × 2.25 = 4414.5 kN·m about each. (The first skid alone gave a
        // starboard edge at y = 1.75 and a restoring moment of −1962 × 1.75 = −3433.5 kN·m.)
        let cargo = Cargo::new(
            MassDistribution::continuum(vec![
                block(5.0, [0.0, 2.0, 0.25], [10.0, 0.5, 0.5]),
                block(5.0, [0.0, -2.0, 0.25], [10.0, 0.5, 0.5]),
                block(190.0, [0.0, 0.0, 2.5], [10.0, 4.5, 4.0]),
            ])
            .unwrap(),
            None,
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap();
        assert_eq!(cargo.footprint().center(), ShipPoint::new(0.0, 0.0, 0.0));
        assert_eq!(cargo.footprint().length(), 10.0);
        assert_eq!(cargo.footprint().breadth(), 4.5);
        let at_rest = RigidBodyState::default().field(ShipPoint::origin(), Gravity::STANDARD);
        let loads = CargoLoads::new(&cargo, &at_rest);
        for edge in [TippingEdge::Port, TippingEdge::Starboard] {
            assert_relative_eq!(loads.tip(edge).restoring, 4414.5, epsilon = 1e-9);
        }
    }

    #[test]
    fn only_the_parts_at_the_lowest_level_define_the_footprint() {
        // A 50 t hull 20 × 5 × 3 m (bottom z = 1) on a 10 t keel box 10 × 1 × 1 m (bottom z = 0)
        // and a 1 t leg 1 × 1 × 1.0005 m at x = 8 whose bottom is 0.5 mm above the keel's:
        // within 1 mm, so it counts; a second leg at x = −8, 20 mm up, does not (nor does the
        // hull). Footprint: the keel's x −5 … 5 and the low leg's x 7.5 … 8.5 give x −5 … 8.5
        // (length 13.5, centre 1.75); y −0.5 … 0.5 (breadth 1); contact plane z = 0.
        let cargo = Cargo::new(
            MassDistribution::continuum(vec![
                block(50.0, [0.0, 0.0, 2.5], [20.0, 5.0, 3.0]),
                block(10.0, [0.0, 0.0, 0.5], [10.0, 1.0, 1.0]),
                block(1.0, [8.0, 0.0, 0.0005 + 0.50025], [1.0, 1.0, 1.0005]),
                block(1.0, [-8.0, 0.0, 0.02 + 0.49], [1.0, 1.0, 0.98]),
            ])
            .unwrap(),
            None,
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap();
        let footprint = cargo.footprint();
        assert_eq!(footprint.contact_z(), 0.0);
        assert_relative_eq!(footprint.center().x, 1.75, epsilon = 1e-12);
        assert_relative_eq!(footprint.length(), 13.5, epsilon = 1e-12);
        assert_relative_eq!(footprint.breadth(), 1.0, epsilon = 1e-12);
    }

    #[test]
    fn without_given_areas_a_stowed_item_exposes_its_bounding_box() {
        // The 120 t transformer of `composite_stands_on_its_lowest_part` spans 8 × 3 × 4.5 m
        // (base 8 × 3 × 0.5, body up to z = 4.5) on deck: the same areas as a 8 × 3 × 4.5 m
        // box; given areas are kept as they are.
        let distribution = MassDistribution::continuum(vec![
            block(100.0, [0.0, 0.0, 3.0], [6.0, 2.5, 3.0]),
            block(20.0, [0.0, 0.0, 0.25], [8.0, 3.0, 0.5]),
        ])
        .unwrap();
        let friction = FrictionCoefficient::new(0.3).unwrap();
        let level = StowageLevel::OnDeckLow;
        let cargo = Cargo::new(distribution, None, friction).unwrap();
        let stowed = cargo.clone().stowed_at(level, None);
        assert_eq!(
            stowed.stowage().unwrap().exposed_areas,
            ExposedAreas::of_bounding_box(level, 8.0, 3.0, 4.5)
        );
        let given = ExposedAreas::of_bounding_box(level, 1.0, 1.0, 1.0);
        let kept = cargo.stowed_at(level, Some(given));
        assert_eq!(kept.stowage().unwrap().exposed_areas, given);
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
