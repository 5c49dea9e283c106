//! Property tests of the engine's physics: mirror symmetry, exactness of the moment sums
//! against explicit point sums, the tipping and sliding thresholds of model §7, and the
//! convergence of mass-point grids to the continuum.

use proptest::prelude::*;
use seafast_engine::cargo::Cargo;
use seafast_engine::cargo::distribution::MassDistribution;
use seafast_engine::cargo::footprint::TippingEdge;
use seafast_engine::direct::loads::{CargoLoads, mass_point_loads};
use seafast_engine::direct::trends::{TrendKind, Trends};
use seafast_engine::direct::twist::TwistFrictionBasis;
use seafast_engine::field::SpecificForceField;
use seafast_engine::fixtures::{block, paper_statistics};
use seafast_engine::quantities::{
    CombinationFactor, FrictionCoefficient, Gravity, GridCounts, TiltAngle,
};
use seafast_engine::sources::instant::RigidBodyState;
use seafast_engine::sources::motion_case::{
    CombinationFactors, Extreme, LongitudinalFactors, TransverseFactors, VerticalFactors,
};
use seafast_engine::{ShipMatrix, ShipPoint, ShipVector};

fn cargo(distribution: MassDistribution, mu: f64) -> Cargo {
    Cargo::new(distribution, None, FrictionCoefficient::new(mu).unwrap()).unwrap()
}

fn trends(cargo: &Cargo, field: &SpecificForceField) -> (CargoLoads, Trends) {
    let loads = CargoLoads::new(cargo, field);
    let trends = Trends::evaluate(&loads, Gravity::STANDARD);
    (loads, trends)
}

fn instant(
    roll: f64,
    pitch: f64,
    linear: [f64; 3],
    angular: [f64; 3],
    rates: [f64; 3],
) -> RigidBodyState {
    RigidBodyState {
        roll: TiltAngle::from_degrees(roll).unwrap(),
        pitch: TiltAngle::from_degrees(pitch).unwrap(),
        linear_acceleration: ShipVector::from(linear),
        angular_acceleration: ShipVector::from(angular),
        angular_velocity: ShipVector::from(rates),
    }
}

/// The mirror image y → −y of a rigid-body state: polar vectors keep x and z and reverse y;
/// angular quantities (pseudo-vectors) reverse x and z and keep y.
fn mirrored(state: &RigidBodyState) -> RigidBodyState {
    let polar = |v: ShipVector| ShipVector::new(v.x, -v.y, v.z);
    let axial = |v: ShipVector| ShipVector::new(-v.x, v.y, -v.z);
    RigidBodyState {
        roll: TiltAngle::from_degrees(-state.roll.radians().to_degrees()).unwrap(),
        pitch: state.pitch,
        linear_acceleration: polar(state.linear_acceleration),
        angular_acceleration: axial(state.angular_acceleration),
        angular_velocity: axial(state.angular_velocity),
    }
}

/// Checks that `(a, b)` are mirror images: port ↔ starboard, F_y and M_z reversed.
fn assert_mirrored(
    a: &(CargoLoads, Trends),
    b: &(CargoLoads, Trends),
) -> Result<(), TestCaseError> {
    let tolerance = |x: f64| 1e-9 * (1.0 + x.abs());
    let close = |x: f64, y: f64| (x - y).abs() <= tolerance(x).max(tolerance(y));
    prop_assert!(
        close(a.0.force.x, b.0.force.x)
            && close(a.0.force.y, -b.0.force.y)
            && close(a.0.force.z, b.0.force.z)
    );
    prop_assert!(close(a.0.twist_moment, -b.0.twist_moment));
    prop_assert!(close(
        a.0.twist_friction_capacity,
        b.0.twist_friction_capacity
    ));
    for (left, right) in [
        (
            TrendKind::Tip(TippingEdge::Port),
            TrendKind::Tip(TippingEdge::Starboard),
        ),
        (
            TrendKind::Tip(TippingEdge::Starboard),
            TrendKind::Tip(TippingEdge::Port),
        ),
        (
            TrendKind::Tip(TippingEdge::Forward),
            TrendKind::Tip(TippingEdge::Forward),
        ),
        (TrendKind::SlideTransverse, TrendKind::SlideTransverse),
        (TrendKind::Lift, TrendKind::Lift),
    ] {
        let (x, y) = (a.1.get(left), b.1.get(right));
        prop_assert!(
            close(x.demand, y.demand),
            "{left:?} demand {} vs {}",
            x.demand,
            y.demand
        );
        prop_assert!(
            close(x.capacity, y.capacity),
            "{left:?} capacity {} vs {}",
            x.capacity,
            y.capacity
        );
        prop_assert_eq!(x.occurs(), y.occurs());
    }
    Ok(())
}

fn factor(value: f64) -> CombinationFactor {
    CombinationFactor::new(value).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn mirroring_position_and_motions_mirrors_port_and_starboard(
        x in -150.0..150.0f64, y in -25.0..25.0f64, z in 0.0..40.0f64,
        length in 1.0..40.0f64, breadth in 1.0..20.0f64, height in 0.5..10.0f64,
        roll in -40.0..40.0f64, pitch in -10.0..10.0f64,
        linear in prop::array::uniform3(-3.0..3.0f64),
        angular in prop::array::uniform3(-0.1..0.1f64),
        rates in prop::array::uniform3(-0.1..0.1f64),
        grid in prop::option::of((1u32..5, 1u32..5, 1u32..4)),
    ) {
        let distribution = |y: f64| {
            let part = block(50.0, [x, y, z + height / 2.0], [length, breadth, height]);
            match grid {
                None => MassDistribution::continuum(vec![part]).unwrap(),
                Some((nx, ny, nz)) => MassDistribution::grid(vec![part], GridCounts::new(nx, ny, nz).unwrap()).unwrap(),
            }
        };
        let state = instant(roll, pitch, linear, angular, rates);
        let reference = ShipPoint::new(5.0, 0.0, 10.0);
        let original = trends(&cargo(distribution(y), 0.3), &state.field(reference, Gravity::STANDARD));
        let image = trends(&cargo(distribution(-y), 0.3), &mirrored(&state).field(reference, Gravity::STANDARD));
        assert_mirrored(&original, &image)?;
    }

    #[test]
    fn mirroring_a_motion_case_reverses_its_roll_sway_and_yaw_factors(
        y in -25.0..25.0f64,
        factors in prop::array::uniform11(-1.0..1.0f64),
        extreme in prop::bool::ANY,
    ) {
        let [xs, xp, xy, xg, ys, yr, yy, yg, zh, zr, zp] = factors;
        let case = |sign: f64| CombinationFactors {
            longitudinal: LongitudinalFactors { surge: factor(xs), pitch: factor(xp), yaw: factor(sign * xy), gravity: factor(xg) },
            transverse: TransverseFactors { sway: factor(sign * ys), roll: factor(sign * yr), yaw: factor(sign * yy), gravity: factor(sign * yg) },
            vertical: VerticalFactors { heave: factor(zh), roll: factor(sign * zr), pitch: factor(zp) },
        };
        let statistics = paper_statistics();
        let extreme = if extreme { Extreme::First } else { Extreme::Second };
        let at = |y: f64, sign: f64| {
            let item = cargo(MassDistribution::continuum(vec![block(300.0, [128.0, y, 35.5], [86.0, 22.5, 4.0])]).unwrap(), 0.3);
            trends(&item, &case(sign).field(&statistics, extreme, ShipPoint::origin(), Gravity::STANDARD))
        };
        assert_mirrored(&at(y, 1.0), &at(-y, -1.0))?;
    }

    #[test]
    fn closed_form_sums_equal_explicit_point_sums_in_any_affine_field(
        f0 in prop::array::uniform3(-12.0..12.0f64),
        gradient in prop::array::uniform9(-0.2..0.2f64),
        center in prop::array::uniform3(-50.0..50.0f64),
        extents in prop::array::uniform3(0.5..12.0f64),
        counts in (1u32..6, 1u32..6, 1u32..6),
    ) {
        let field = SpecificForceField::new(
            ShipPoint::new(3.0, -2.0, 1.0),
            ShipVector::zeros(),
            ShipVector::from(f0),
            ShipMatrix::from_row_slice(&gradient),
        );
        let item = cargo(
            MassDistribution::grid(vec![block(40.0, center, extents)], GridCounts::new(counts.0, counts.1, counts.2).unwrap()).unwrap(),
            0.4,
        );
        let loads = CargoLoads::new(&item, &field);
        let points = mass_point_loads(&item, &field).unwrap();
        let footprint = item.footprint();
        let c = footprint.center();
        let force: ShipVector = points.iter().map(|point| point.force).sum();
        let moment: ShipVector = points.iter().map(|point| (point.position - loads.center_of_gravity).cross(&point.force)).sum();
        let twist: f64 = points.iter().map(|point| point.force.y * (point.position.x - c.x) - point.force.x * (point.position.y - c.y)).sum();
        // Model §6, per edge [port, starboard, forward, aft]: (overturning, restoring).
        let edge_sums = |point: &seafast_engine::direct::loads::MassPointLoad| {
            let (r, f) = (point.position, point.force);
            [
                (f.y * (r.z - c.z), f.z * (r.y - footprint.port_edge_y())),
                (-f.y * (r.z - c.z), -f.z * (r.y - footprint.starboard_edge_y())),
                (f.x * (r.z - c.z), f.z * (r.x - footprint.forward_edge_x())),
                (-f.x * (r.z - c.z), -f.z * (r.x - footprint.aft_edge_x())),
            ]
        };
        let edges = points.iter().map(edge_sums).fold([(0.0, 0.0); 4], |mut total, sums| {
            for (edge, (overturning, restoring)) in total.iter_mut().zip(sums) {
                edge.0 += overturning;
                edge.1 += restoring;
            }
            total
        });
        let twist_capacity: f64 = 0.4 * points
            .iter()
            .map(|point| (-point.force.z).max(0.0) * (point.position.x - c.x).hypot(point.position.y - c.y))
            .sum::<f64>();
        let scale = 40.0 * 20.0 * 100.0;
        prop_assert!((loads.force - force).norm() <= 1e-9 * scale);
        prop_assert!((loads.moment_about_cog - moment).norm() <= 1e-9 * scale);
        prop_assert!((loads.twist_moment - twist).abs() <= 1e-9 * scale);
        let computed = TippingEdge::ALL.map(|edge| loads.tip(edge));
        for (edge, (overturning, restoring)) in computed.iter().zip(edges) {
            prop_assert!((edge.overturning - overturning).abs() <= 1e-9 * scale);
            prop_assert!((edge.restoring - restoring).abs() <= 1e-9 * scale);
        }
        // A box on its own bottom face uses the mass-point sum exactly while no point lifts;
        // once one does, the contact pressure over the footprint (tests/contact_properties.rs).
        let pressed = points.iter().all(|point| point.force.z <= 0.0);
        prop_assert_eq!(loads.twist_friction_basis == TwistFrictionBasis::MassPoints, pressed);
        if pressed {
            prop_assert!((loads.twist_friction_capacity - twist_capacity).abs() <= 1e-9 * scale,
                "{} vs {}", loads.twist_friction_capacity, twist_capacity);
        }
    }

    #[test]
    fn static_heel_tips_exactly_past_the_geometric_angle(
        breadth in 0.5..10.0f64, height in 0.5..20.0f64, offset in -0.99..0.99f64,
    ) {
        // Model §7: a box of breadth b with its CoG h above the footprint tips to starboard
        // exactly when tan φ > (b/2)/h. μ = 1.5 keeps it from sliding when it tips first.
        let h = height / 2.0;
        let threshold = (breadth / 2.0 / h).atan().to_degrees();
        let roll = threshold * (1.0 + 0.01 * offset.signum() * offset.abs().max(0.05));
        prop_assume!(roll.abs() < 89.0);
        let item = cargo(MassDistribution::continuum(vec![block(20.0, [0.0, 0.0, h], [3.0, breadth, height])]).unwrap(), 1.5);
        let field = instant(roll, 0.0, [0.0; 3], [0.0; 3], [0.0; 3]).field(ShipPoint::origin(), Gravity::STANDARD);
        let (_, result) = trends(&item, &field);
        prop_assert_eq!(result.get(TrendKind::Tip(TippingEdge::Starboard)).occurs(), roll > threshold);
    }

    #[test]
    fn static_heel_slides_exactly_past_the_friction_angle(mu in 0.05..1.2f64, offset in -0.99..0.99f64) {
        let threshold = mu.atan().to_degrees();
        let roll = threshold * (1.0 + 0.01 * offset.signum() * offset.abs().max(0.05));
        let item = cargo(MassDistribution::continuum(vec![block(20.0, [0.0, 0.0, 0.5], [3.0, 3.0, 1.0])]).unwrap(), mu);
        let field = instant(roll, 0.0, [0.0; 3], [0.0; 3], [0.0; 3]).field(ShipPoint::origin(), Gravity::STANDARD);
        let (_, result) = trends(&item, &field);
        prop_assert_eq!(result.get(TrendKind::SlideTransverse).occurs(), roll > threshold);
        prop_assert_eq!(result.get(TrendKind::SlideHorizontal).occurs(), roll > threshold);
    }
}

#[test]
fn grid_twist_capacity_converges_to_the_continuum() {
    // With no lift-off the grid's twist capacity is a midpoint sum of the continuum integral:
    // second order, so its error shrinks toward fourfold each time the grid is doubled (a
    // little less on coarse grids, where the distance's cone at the footprint centre is felt).
    let field = instant(8.0, 3.0, [0.3, -0.5, 1.0], [0.02, -0.01, 0.005], [0.0; 3])
        .field(ShipPoint::origin(), Gravity::STANDARD);
    let part = || block(300.0, [128.0, -19.5, 35.5], [86.0, 22.5, 4.0]);
    let exact = CargoLoads::new(
        &cargo(MassDistribution::continuum(vec![part()]).unwrap(), 0.3),
        &field,
    )
    .twist_friction_capacity;
    let errors: Vec<f64> = [4, 8, 16, 32]
        .iter()
        .map(|&n| {
            let item = cargo(
                MassDistribution::grid(vec![part()], GridCounts::new(n, n, 2).unwrap()).unwrap(),
                0.3,
            );
            (CargoLoads::new(&item, &field).twist_friction_capacity - exact).abs() / exact
        })
        .collect();
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0] / 2.5, "{errors:?}");
    }
    assert!(errors[3] < 1e-3, "{errors:?}");
}
