//! Motion trends (`docs/model.md` §6): each a demand against a capacity.
//!
//! | trend | demand | capacity |
//! |---|---|---|
//! | slide_longitudinal [P15] | abs(F_x) | μ·N |
//! | slide_transverse [P16] | abs(F_y) | μ·N |
//! | slide_horizontal | √(F_x² + F_y²) | μ·N |
//! | lift [P17] | F_z + M·g | M·g |
//! | tip_port … tip_aft [P18–P21] | overturning moment about the edge | restoring moment |
//! | twist [P22–P24] | abs(M_z) | M_f |
//!
//! `utilization = demand / capacity` (none when capacity ≤ 0), `occurs = demand > capacity`.

use crate::cargo::footprint::TippingEdge;
use crate::direct::loads::{CargoLoads, EdgeMoments};
use crate::quantities::Gravity;

/// Which way a cargo item would move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Toward +x.
    Forward,
    /// Toward −x.
    Aft,
    /// Toward +y.
    Port,
    /// Toward −y.
    Starboard,
    /// Rotation about +z (counterclockwise seen from above).
    Counterclockwise,
    /// Rotation about −z.
    Clockwise,
}

/// The unit of a trend's demand and capacity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrendUnit {
    /// Forces, kN.
    Kilonewton,
    /// Moments, kN·m.
    KilonewtonMetre,
}

/// One motion trend: a demand against a capacity, in the unit of its kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trend {
    /// What the load asks of the contact (or of the weight), in kN or kN·m.
    pub demand: f64,
    /// What the contact (or the weight) can give, in kN or kN·m.
    pub capacity: f64,
    /// Which way it would move, for the slides along an axis and twist.
    pub direction: Option<Direction>,
}

impl Trend {
    /// A trend of `demand` against `capacity`, without a direction.
    pub fn new(demand: f64, capacity: f64) -> Self {
        // Adding +0.0 turns a −0.0 (a reversed zero) into +0.0, so reports show no "-0".
        Self {
            demand: demand + 0.0,
            capacity: capacity + 0.0,
            direction: None,
        }
    }

    fn toward(self, direction: Direction) -> Self {
        Self {
            direction: Some(direction),
            ..self
        }
    }

    fn tipping(edge: EdgeMoments) -> Self {
        Self::new(edge.overturning, edge.restoring)
    }

    /// `demand / capacity`, or `None` when the capacity is not positive.
    pub fn utilization(&self) -> Option<f64> {
        (self.capacity > 0.0)
            .then(|| self.demand / self.capacity)
            // A capacity so small that the ratio overflows has no meaningful utilisation.
            .filter(|utilization| utilization.is_finite())
    }

    /// Whether the demand exceeds the capacity.
    pub fn occurs(&self) -> bool {
        self.demand > self.capacity
    }

    /// How severe the trend is, for ranking.
    pub fn severity(&self) -> Severity {
        match self.utilization() {
            None if self.occurs() => Severity::Unbounded,
            None => Severity::Unmeasured,
            Some(utilization) => Severity::Utilized(utilization),
        }
    }

    /// Whether `self` is strictly more severe than `other` (see [`Severity`]).
    pub fn more_severe_than(&self, other: &Trend) -> bool {
        self.severity() > other.severity()
    }
}

/// The severity of a trend, in increasing order: variants compare by declaration order first.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
pub enum Severity {
    /// Neither occurs nor has a utilisation (no demand and no capacity).
    Unmeasured,
    /// Has a utilisation (demand / capacity).
    Utilized(f64),
    /// Occurs with no capacity at all to compare with.
    Unbounded,
}

/// The kinds of motion trend, in report order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TrendKind {
    /// Sliding along x.
    SlideLongitudinal,
    /// Sliding along y.
    SlideTransverse,
    /// Sliding in the deck plane, friction isotropic.
    SlideHorizontal,
    /// Lifting off the deck ("jump").
    Lift,
    /// Tipping over an edge of the footprint.
    Tip(TippingEdge),
    /// Twisting about the vertical.
    Twist,
}

impl TrendKind {
    /// Every kind, in report order.
    pub const ALL: [TrendKind; 9] = [
        TrendKind::SlideLongitudinal,
        TrendKind::SlideTransverse,
        TrendKind::SlideHorizontal,
        TrendKind::Lift,
        TrendKind::Tip(TippingEdge::Port),
        TrendKind::Tip(TippingEdge::Starboard),
        TrendKind::Tip(TippingEdge::Forward),
        TrendKind::Tip(TippingEdge::Aft),
        TrendKind::Twist,
    ];

    /// Its place in [`TrendKind::ALL`].
    pub fn index(self) -> usize {
        match self {
            TrendKind::SlideLongitudinal => 0,
            TrendKind::SlideTransverse => 1,
            TrendKind::SlideHorizontal => 2,
            TrendKind::Lift => 3,
            TrendKind::Tip(edge) => 4 + edge.index(),
            TrendKind::Twist => 8,
        }
    }

    /// The unit of its demand and capacity.
    pub fn unit(self) -> TrendUnit {
        match self {
            TrendKind::SlideLongitudinal
            | TrendKind::SlideTransverse
            | TrendKind::SlideHorizontal
            | TrendKind::Lift => TrendUnit::Kilonewton,
            TrendKind::Tip(_) | TrendKind::Twist => TrendUnit::KilonewtonMetre,
        }
    }
}

/// Every motion trend of one cargo item in one load case.
#[derive(Debug, Clone, PartialEq)]
pub struct Trends([Trend; 9]);

impl Trends {
    /// Evaluates every trend from the loads; `gravity` gives the weight `M·g` of the lift check.
    pub fn evaluate(loads: &CargoLoads, gravity: Gravity) -> Self {
        let force = loads.force;
        let friction = loads.friction_capacity;
        let weight = loads.mass * gravity.get();
        // Written out in the order of `TrendKind::ALL` rather than mapped over it: the mapped
        // closure was not inlined and cost 300 instructions per evaluation (callgrind).
        let tip = |edge| Trend::tipping(loads.tip(edge));
        Self([
            Trend::new(force.x.abs(), friction).toward(if force.x > 0.0 {
                Direction::Forward
            } else {
                Direction::Aft
            }),
            Trend::new(force.y.abs(), friction).toward(if force.y > 0.0 {
                Direction::Port
            } else {
                Direction::Starboard
            }),
            Trend::new(force.x.hypot(force.y), friction),
            Trend::new(force.z + weight, weight),
            tip(TippingEdge::Port),
            tip(TippingEdge::Starboard),
            tip(TippingEdge::Forward),
            tip(TippingEdge::Aft),
            Trend::new(loads.twist_moment.abs(), loads.twist_friction_capacity).toward(
                if loads.twist_moment > 0.0 {
                    Direction::Counterclockwise
                } else {
                    Direction::Clockwise
                },
            ),
        ])
    }

    /// The trend of one kind.
    pub fn get(&self, kind: TrendKind) -> &Trend {
        &self.0[kind.index()]
    }

    /// Each kind with its trend, in report order.
    pub fn iter(&self) -> impl Iterator<Item = (TrendKind, &Trend)> {
        TrendKind::ALL.into_iter().zip(self.0.iter())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cargo::Cargo;
    use crate::cargo::distribution::{MassDistribution, UniformBox};
    use crate::direct::twist::TwistFrictionBasis;
    use crate::fixtures::block;
    use crate::quantities::{FrictionCoefficient, GridCounts, TiltAngle};
    use crate::sources::instant::RigidBodyState;
    use crate::{ShipPoint, ShipVector};
    use approx::assert_relative_eq;

    fn cargo_of(part: UniformBox, mu: f64) -> Cargo {
        Cargo::new(
            MassDistribution::continuum(vec![part]).unwrap(),
            None,
            FrictionCoefficient::new(mu).unwrap(),
        )
        .unwrap()
    }

    fn trends_at(cargo: &Cargo, state: RigidBodyState) -> Trends {
        let field = state.field(ShipPoint::origin(), Gravity::STANDARD);
        Trends::evaluate(&CargoLoads::new(cargo, &field), Gravity::STANDARD)
    }

    fn heeled(degrees: f64) -> RigidBodyState {
        RigidBodyState {
            roll: TiltAngle::from_degrees(degrees).unwrap(),
            ..RigidBodyState::default()
        }
    }

    #[test]
    fn nothing_occurs_on_a_level_ship_at_rest() {
        let cargo = cargo_of(block(300.0, [0.0, 0.0, 35.5], [86.0, 22.5, 4.0]), 0.3);
        let trends = trends_at(&cargo, RigidBodyState::default());
        for (kind, trend) in trends.iter() {
            assert!(
                trend.demand.abs() < 1e-9,
                "{kind:?} demand {}",
                trend.demand
            );
            assert!(!trend.occurs(), "{kind:?}");
        }
        // Lift: demand 0, capacity M·g = 2943 kN ⇒ utilisation 0.
        assert_relative_eq!(trends.get(TrendKind::Lift).capacity, 2943.0, epsilon = 1e-9);
    }

    #[test]
    fn static_heel_slides_exactly_beyond_the_friction_angle() {
        // Model §7: slides when tan φ > μ. μ = 0.3 ⇒ φ* = atan 0.3 = 16.699°.
        // Utilisation = |F_y|/(μ·N) = tan φ / μ.
        let cargo = cargo_of(block(10.0, [0.0, 0.0, 1.0], [4.0, 4.0, 2.0]), 0.3);
        let below = trends_at(&cargo, heeled(16.6));
        let above = trends_at(&cargo, heeled(16.8));
        assert!(!below.get(TrendKind::SlideTransverse).occurs());
        assert!(above.get(TrendKind::SlideTransverse).occurs());
        assert_relative_eq!(
            below.get(TrendKind::SlideTransverse).utilization().unwrap(),
            16.6f64.to_radians().tan() / 0.3,
            max_relative = 1e-12
        );
        // Positive roll (starboard down) pushes toward starboard.
        assert_eq!(
            above.get(TrendKind::SlideTransverse).direction,
            Some(Direction::Starboard)
        );
    }

    #[test]
    fn static_heel_tips_to_starboard_exactly_beyond_the_geometric_angle() {
        // Model §7: tips to starboard when tan φ > (b/2)/h. A 2 m wide, 6 m high box with its
        // CoG h = 3 m above the footprint: φ* = atan(1/3) = 18.435°. μ = 1.5 keeps it from
        // sliding first. Holds for the continuum and for a grid (the tipping sums are linear).
        for distribution in [
            MassDistribution::continuum(vec![block(10.0, [0.0, 5.0, 3.0], [2.0, 2.0, 6.0])])
                .unwrap(),
            MassDistribution::grid(
                vec![block(10.0, [0.0, 5.0, 3.0], [2.0, 2.0, 6.0])],
                GridCounts::new(3, 3, 3).unwrap(),
            )
            .unwrap(),
        ] {
            let cargo =
                Cargo::new(distribution, None, FrictionCoefficient::new(1.5).unwrap()).unwrap();
            let below = trends_at(&cargo, heeled(18.4));
            let above = trends_at(&cargo, heeled(18.5));
            assert!(!below.get(TrendKind::Tip(TippingEdge::Starboard)).occurs());
            assert!(above.get(TrendKind::Tip(TippingEdge::Starboard)).occurs());
            assert!(!above.get(TrendKind::Tip(TippingEdge::Port)).occurs());
            // Utilisation tan φ·h/(b/2) = 3·tan φ.
            assert_relative_eq!(
                below
                    .get(TrendKind::Tip(TippingEdge::Starboard))
                    .utilization()
                    .unwrap(),
                3.0 * 18.4f64.to_radians().tan(),
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn lift_occurs_exactly_when_the_vertical_force_points_up() {
        // Heave acceleration a_z = −12 m/s² (ship falling faster than g): f_z = −9.81 + 12 > 0.
        let cargo = cargo_of(block(5.0, [0.0, 0.0, 0.5], [1.0, 1.0, 1.0]), 0.3);
        let falling = |heave| RigidBodyState {
            linear_acceleration: ShipVector::new(0.0, 0.0, heave),
            ..RigidBodyState::default()
        };
        let lifting = trends_at(&cargo, falling(-12.0));
        let lift = lifting.get(TrendKind::Lift);
        // Demand = F_z + M·g = 5·2.19 + 49.05 = 60, capacity 49.05.
        assert_relative_eq!(lift.demand, 60.0, epsilon = 1e-9);
        assert!(lift.occurs());
        assert!(
            !trends_at(&cargo, falling(-9.0))
                .get(TrendKind::Lift)
                .occurs()
        );
        // With no normal force there is no friction: slides have capacity 0, utilisation none,
        // and do not occur while there is no horizontal force.
        let slide = lifting.get(TrendKind::SlideLongitudinal);
        assert_eq!(slide.capacity, 0.0);
        assert_eq!(slide.utilization(), None);
        assert!(!slide.occurs());
    }

    /// r̄ of an a × a square about its centre: a·(√2 + ln(1 + √2))/6 (`docs/model.md` §5).
    fn square_mean_distance(a: f64) -> f64 {
        a * (2f64.sqrt() + (1.0 + 2f64.sqrt()).ln()) / 6.0
    }

    #[test]
    fn a_pedestal_twists_where_the_whole_plan_would_not() {
        // 500 t, 3 × 3 × 3 m on a 0.2 × 0.2 m pedestal, μ = 0.3, yaw acceleration 0.5 rad/s²
        // about its centre of gravity. f = −α × ρ = (α·y, −α·x, 0), so the twist demand is
        // |Σ m·(f_y·x − f_x·y)| = α·Σ m(x² + y²) = 0.5·500·(9 + 9)/12 = 375 kN·m, with no
        // overturning moment (the box is symmetric). The centre of pressure is the pedestal's
        // centre: full contact, capacity μ·N·r̄ = 0.3·4905·0.2·(√2 + ln(1 + √2))/6 = 112.60 kN·m
        // (the 3 × 3 plan's r̄ gave 1689), so it twists. Both as a box on a given footprint
        // and as a composite with a 1 t pedestal (demand 0.5·(499·18 + 1·0.08)/12 = 374.25).
        let yawing = RigidBodyState {
            angular_acceleration: ShipVector::new(0.0, 0.0, 0.5),
            ..RigidBodyState::default()
        };
        let dimension = |value| crate::quantities::Dimension::new(value).unwrap();
        let pedestal = crate::cargo::footprint::Footprint::new(
            ShipPoint::new(0.0, 0.0, -0.2),
            dimension(0.2),
            dimension(0.2),
        );
        let on_footprint = Cargo::new(
            MassDistribution::continuum(vec![block(500.0, [0.0, 0.0, 1.5], [3.0, 3.0, 3.0])])
                .unwrap(),
            Some(pedestal),
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap();
        let composite = Cargo::new(
            MassDistribution::continuum(vec![
                block(499.0, [0.0, 0.0, 1.5], [3.0, 3.0, 3.0]),
                block(1.0, [0.0, 0.0, -0.1], [0.2, 0.2, 0.2]),
            ])
            .unwrap(),
            None,
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap();
        let capacity = 0.3 * 4905.0 * square_mean_distance(0.2);
        assert_relative_eq!(capacity, 112.60, epsilon = 0.01);
        for (cargo, demand) in [(on_footprint, 375.0), (composite, 374.253_333)] {
            let field = yawing.field(cargo.moments().center_of_gravity, Gravity::STANDARD);
            let loads = CargoLoads::new(&cargo, &field);
            assert_eq!(
                loads.twist_friction_basis,
                TwistFrictionBasis::ContactPressure
            );
            let twist = Trends::evaluate(&loads, Gravity::STANDARD);
            let twist = twist.get(TrendKind::Twist);
            assert_relative_eq!(twist.demand, demand, epsilon = 1e-6);
            assert_relative_eq!(twist.capacity, capacity, max_relative = 1e-12);
            assert!(twist.occurs());
        }
    }

    #[test]
    fn a_cargo_lifting_off_entirely_has_no_twist_friction() {
        // Heave −12 m/s² (f_z = +2.19 everywhere) with a yaw acceleration of 0.1 rad/s²: no
        // normal force, so capacity 0 and the twist demand 0.1·10·(16 + 4)/12 = 1.667 kN·m
        // (a 10 t box 4 × 2 m) occurs; lift occurs too.
        let cargo = cargo_of(block(10.0, [0.0, 0.0, 0.5], [4.0, 2.0, 1.0]), 0.3);
        let trends = trends_at(
            &cargo,
            RigidBodyState {
                linear_acceleration: ShipVector::new(0.0, 0.0, -12.0),
                angular_acceleration: ShipVector::new(0.0, 0.0, 0.1),
                ..RigidBodyState::default()
            },
        );
        let twist = trends.get(TrendKind::Twist);
        assert_eq!(twist.capacity, 0.0);
        assert_relative_eq!(twist.demand, 0.1 * 10.0 * 20.0 / 12.0, epsilon = 1e-9);
        assert!(twist.occurs() && trends.get(TrendKind::Lift).occurs());
    }

    #[test]
    fn kinds_index_their_own_position_in_all() {
        for (index, kind) in TrendKind::ALL.iter().enumerate() {
            assert_eq!(kind.index(), index);
        }
    }

    #[test]
    fn severity_ranks_capacity_free_occurrence_first() {
        let none_occurring = Trend::new(1.0, 0.0);
        let high = Trend::new(3.0, 2.0);
        let low = Trend::new(1.0, 2.0);
        let empty = Trend::new(0.0, 0.0);
        assert!(none_occurring.more_severe_than(&high));
        assert!(high.more_severe_than(&low));
        assert!(low.more_severe_than(&empty));
        assert!(!low.more_severe_than(&low));
    }
}
