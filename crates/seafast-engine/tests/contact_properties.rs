//! Property tests of where a cargo item touches the deck, over random geometries: boxes,
//! composites on skids, legs or keels (parts at several levels), and explicit points.
//!
//! - At rest on a level ship nothing occurs and every tipping capacity is positive
//!   (`docs/model.md` §7), whatever the composite: the default footprint spans every part at
//!   the lowest level, and the centre of gravity lies above it.
//! - The twist friction capacity never exceeds μ·N·d_max, `d_max` the largest distance from
//!   the twist axis to a footprint point: friction acts only on the footprint, where the
//!   contact force totals N (`docs/model.md` §5).

use proptest::prelude::*;
use seafast_engine::cargo::Cargo;
use seafast_engine::cargo::distribution::{MassDistribution, MassPoint, UniformBox};
use seafast_engine::cargo::footprint::Footprint;
use seafast_engine::cargo::footprint::TippingEdge;
use seafast_engine::direct::contact_pressure::ContactPressure;
use seafast_engine::direct::loads::CargoLoads;
use seafast_engine::direct::trends::{TrendKind, Trends};
use seafast_engine::field::SpecificForceField;
use seafast_engine::fixtures::block;
use seafast_engine::quantities::{Dimension, FrictionCoefficient, Gravity, GridCounts, Mass};
use seafast_engine::sources::instant::RigidBodyState;
use seafast_engine::{ShipMatrix, ShipPoint, ShipVector};

/// A cargo item of a random kind, with its friction coefficient.
#[derive(Debug, Clone)]
enum Geometry {
    /// Box parts; the default footprint.
    Parts(Vec<UniformBox>, Option<(u32, u32, u32)>),
    /// Explicit points on a given footprint.
    Points(Vec<MassPoint>, Footprint),
}

impl Geometry {
    fn cargo(&self, mu: f64) -> Cargo {
        let friction = FrictionCoefficient::new(mu).unwrap();
        match self {
            Geometry::Parts(parts, grid) => {
                let distribution = match grid {
                    None => MassDistribution::continuum(parts.clone()),
                    Some((nx, ny, nz)) => MassDistribution::grid(
                        parts.clone(),
                        GridCounts::new(*nx, *ny, *nz).unwrap(),
                    ),
                };
                Cargo::new(distribution.unwrap(), None, friction).unwrap()
            }
            Geometry::Points(points, footprint) => Cargo::new(
                MassDistribution::points(points.clone()).unwrap(),
                Some(footprint.clone()),
                friction,
            )
            .unwrap(),
        }
    }
}

/// Plan rectangle `[x0, x1] × [y0, y1]` of box parts.
fn plan_of(parts: &[UniformBox]) -> ([f64; 2], [f64; 2]) {
    parts.iter().fold(
        (
            [f64::INFINITY, f64::NEG_INFINITY],
            [f64::INFINITY, f64::NEG_INFINITY],
        ),
        |(x, y), part| {
            let (c, e) = (part.center(), part.extents() / 2.0);
            (
                [x[0].min(c.x - e.x), x[1].max(c.x + e.x)],
                [y[0].min(c.y - e.y), y[1].max(c.y + e.y)],
            )
        },
    )
}

/// A composite: 1–5 supports (skids, legs, a keel) whose bottoms lie within 0.9 mm of z = 0,
/// 0–2 raised supports 5 mm to 0.5 m up, and 1–3 bodies above, all centred (in plan) inside
/// the rectangle the lowest supports span, so that the centre of gravity lies above it. The
/// bodies may overhang it.
fn composite() -> impl Strategy<Value = Geometry> {
    let support = (
        1.0..400.0f64,
        -10.0..10.0f64,
        -10.0..10.0f64,
        0.1..12.0f64,
        0.1..6.0f64,
        0.1..1.5f64,
        0.0..0.0009f64,
    );
    let inner = (
        1.0..800.0f64,
        0.02..0.98f64,
        0.02..0.98f64,
        0.5..30.0f64,
        0.5..15.0f64,
        0.2..6.0f64,
    );
    (
        prop::collection::vec(support, 1..6),
        prop::collection::vec((inner.clone(), 0.005..0.5f64), 0..3),
        prop::collection::vec(inner, 1..4),
        prop::option::of((1u32..4, 1u32..4, 1u32..3)),
    )
        .prop_map(|(supports, raised, bodies, grid)| {
            let lowest: Vec<UniformBox> = supports
                .iter()
                .map(|&(mass, x, y, length, breadth, height, lift)| {
                    block(mass, [x, y, lift + height / 2.0], [length, breadth, height])
                })
                .collect();
            let ([x0, x1], [y0, y1]) = plan_of(&lowest);
            let top = lowest
                .iter()
                .map(|part| part.center().z + part.extents().z / 2.0)
                .fold(0.0, f64::max);
            let inside = |fx: f64, fy: f64| (x0 + fx * (x1 - x0), y0 + fy * (y1 - y0));
            let mut parts = lowest.clone();
            for ((mass, fx, fy, length, breadth, height), up) in raised {
                let (x, y) = inside(fx, fy);
                parts.push(block(
                    mass,
                    [x, y, up + height / 2.0],
                    [length, breadth, height],
                ));
            }
            for (mass, fx, fy, length, breadth, height) in bodies {
                let (x, y) = inside(fx, fy);
                parts.push(block(
                    mass,
                    [x, y, top + height / 2.0],
                    [length, breadth, height],
                ));
            }
            Geometry::Parts(parts, grid)
        })
}

/// A single box, as a continuum or a grid.
fn single_box() -> impl Strategy<Value = Geometry> {
    (
        1.0..1000.0f64,
        prop::array::uniform3(-50.0..50.0f64),
        prop::array::uniform3(0.1..40.0f64),
        prop::option::of((1u32..5, 1u32..5, 1u32..4)),
    )
        .prop_map(|(mass, center, extents, grid)| {
            Geometry::Parts(vec![block(mass, center, extents)], grid)
        })
}

/// 1–30 explicit points on the plan rectangle that spans them, grown by 0.05–2 m, with the
/// contact plane at or below the lowest point.
fn points() -> impl Strategy<Value = Geometry> {
    (
        prop::collection::vec(
            (0.1..100.0f64, prop::array::uniform3(-20.0..20.0f64)),
            1..31,
        ),
        0.05..2.0f64,
        0.0..1.0f64,
    )
        .prop_map(|(points, margin, below)| {
            let points: Vec<MassPoint> = points
                .into_iter()
                .map(|(mass, at)| MassPoint::new(Mass::new(mass).unwrap(), ShipPoint::from(at)))
                .collect();
            let low = points
                .iter()
                .map(|point| point.position())
                .reduce(|a, b| a.inf(&b))
                .unwrap();
            let high = points
                .iter()
                .map(|point| point.position())
                .reduce(|a, b| a.sup(&b))
                .unwrap();
            let dimension = |value: f64| Dimension::new(value + 2.0 * margin).unwrap();
            let footprint = Footprint::new(
                ShipPoint::new(
                    (low.x + high.x) / 2.0,
                    (low.y + high.y) / 2.0,
                    low.z - below,
                ),
                dimension(high.x - low.x),
                dimension(high.y - low.y),
            );
            Geometry::Points(points, footprint)
        })
}

fn any_geometry() -> impl Strategy<Value = Geometry> {
    prop_oneof![single_box(), composite(), points()]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn nothing_occurs_at_rest_on_a_level_ship(geometry in any_geometry(), mu in 0.0..1.5f64) {
        let cargo = geometry.cargo(mu);
        let field = RigidBodyState::default().field(ShipPoint::origin(), Gravity::STANDARD);
        let trends = Trends::evaluate(&CargoLoads::new(&cargo, &field), Gravity::STANDARD);
        for (kind, trend) in trends.iter() {
            prop_assert!(!trend.occurs(), "{:?} occurs: {:?}", kind, trend);
        }
        for kind in [TrendKind::Tip(TippingEdge::Port), TrendKind::Tip(TippingEdge::Starboard), TrendKind::Tip(TippingEdge::Forward), TrendKind::Tip(TippingEdge::Aft)] {
            let capacity = trends.get(kind).capacity;
            prop_assert!(capacity > 0.0, "{:?} capacity {}", kind, capacity);
        }
    }

    #[test]
    fn twist_friction_never_exceeds_mu_n_d_max(
        geometry in any_geometry(),
        mu in 0.0..1.5f64,
        f0 in prop::array::uniform3(-15.0..15.0f64),
        gradient in prop::array::uniform9(-1.0..1.0f64),
    ) {
        let cargo = geometry.cargo(mu);
        let field = SpecificForceField::new(
            cargo.moments().center_of_gravity,
            ShipVector::zeros(),
            ShipVector::from(f0),
            ShipMatrix::from_row_slice(&gradient),
        );
        let loads = CargoLoads::new(&cargo, &field);
        let footprint = cargo.footprint();
        let d_max = (footprint.length() / 2.0).hypot(footprint.breadth() / 2.0);
        let bound = mu * loads.normal_force * d_max;
        prop_assert!(loads.twist_friction_capacity >= 0.0);
        prop_assert!(
            loads.twist_friction_capacity <= bound * (1.0 + 1e-9) + 1e-9,
            "{} > μ·N·d_max = {} ({:?})", loads.twist_friction_capacity, bound, loads.twist_friction_basis
        );
    }

    #[test]
    fn contact_pressure_near_edges_and_corners_balances_and_stays_bounded(
        length_exponent in -2.0..2.0f64,
        breadth_exponent in -2.0..2.0f64,
        delta_exponent in -9.0..-0.5f64,
        along in -1.0..1.0f64,
        corner in prop::bool::ANY,
        signs in (prop::bool::ANY, prop::bool::ANY),
    ) {
        // A centre of pressure a fraction δ (10⁻⁹ … 0.3) of the half extents inside an edge,
        // or inside both at a corner, on footprints from 0.01 to 100 m a side: the pressure
        // must carry N at e (to the 10⁻⁶ of the half extents within which e is taken on the
        // boundary), and ∫p·r stay within 0 … N·d_max.
        let (length, breadth) = (10f64.powf(length_exponent), 10f64.powf(breadth_exponent));
        let inside = 1.0 - 10f64.powf(delta_exponent);
        let sign = |positive: bool| if positive { 1.0 } else { -1.0 };
        let e = (
            sign(signs.0) * length / 2.0 * inside,
            sign(signs.1) * breadth / 2.0 * if corner { inside } else { along.abs() },
        );
        let pressure = ContactPressure::balancing(length, breadth, 1.0, e).unwrap();
        let resultant = pressure.resultant();
        let scale = length.max(breadth);
        prop_assert!((resultant.x - 1.0).abs() <= 1e-8, "{:?}", resultant);
        let snap = |half: f64| 1e-6 * half + 1e-8 * scale;
        prop_assert!((resultant.y - e.0).abs() <= snap(length / 2.0), "{:?} vs {:?}", resultant, e);
        prop_assert!((resultant.z - e.1).abs() <= snap(breadth / 2.0), "{:?} vs {:?}", resultant, e);
        let d_max = (length / 2.0).hypot(breadth / 2.0);
        let moment = pressure.distance_moment();
        prop_assert!(moment >= 0.0 && moment <= d_max * (1.0 + 1e-9), "{} vs N·d_max {}", moment, d_max);
    }
}
