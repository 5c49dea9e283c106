//! Property tests of securing: a device never lowers a capacity, and a symmetric arrangement
//! on a centred cargo gives equal port and starboard results, by both methods.

use proptest::prelude::*;
use seafast_engine::ShipPoint;
use seafast_engine::cargo::Cargo;
use seafast_engine::cargo::Stowage;
use seafast_engine::cargo::distribution::MassDistribution;
use seafast_engine::cargo::footprint::TippingEdge;
use seafast_engine::css::accelerations::{
    CssShip, ExposedAreas, Rounding, StowageLevel, css_accelerations,
};
use seafast_engine::css::balances::{CssMethod, CssOptions, css_balances};
use seafast_engine::css::limits::{WAVE_HEIGHT_TOLERANCE_M, WaveHeightLimit, wave_height_limit};
use seafast_engine::direct::loads::CargoLoads;
use seafast_engine::fixtures::block;
use seafast_engine::load_case::CssCase;
use seafast_engine::quantities::{FrictionCoefficient, Gravity, TiltAngle};
use seafast_engine::securing::balance::{Balance, Check};
use seafast_engine::securing::device::{
    Device, DeviceAngles, DeviceGeometry, Longitudinal, Transverse,
};
use seafast_engine::securing::direct::direct_balances;
use seafast_engine::sources::instant::RigidBodyState;

/// A 30 t box of 6 × 3 × 2.5 m centred on the centre line, on deck at z_b = 0.
fn centred_cargo(mu: f64) -> Cargo {
    Cargo::new(
        MassDistribution::continuum(vec![block(30.0, [60.0, 0.0, 1.25], [6.0, 3.0, 2.5])]).unwrap(),
        None,
        FrictionCoefficient::new(mu).unwrap(),
    )
    .unwrap()
}

/// A device from a point on the cargo to a deck point below it.
fn device(cargo: &Cargo, msl: f64, from: [f64; 3], to: [f64; 3]) -> Device {
    Device::new(
        msl,
        DeviceGeometry::Points {
            cargo_point: ShipPoint::from(from),
            deck_point: ShipPoint::from(to),
        },
        cargo.footprint(),
    )
    .unwrap()
}

fn all_balances(cargo: &Cargo, devices: &[Device], heel: f64) -> Vec<Balance> {
    let ship = CssShip::new(150.0, 25.0, 16.0, 2.0).unwrap();
    let css = css_accelerations(
        &ship,
        StowageLevel::OnDeckHigh,
        0.4,
        30.0,
        &ExposedAreas::of_bounding_box(StowageLevel::OnDeckHigh, 6.0, 3.0, 2.5),
        Some(8.0),
        Rounding::Exact,
    );
    let field = RigidBodyState {
        roll: TiltAngle::from_degrees(heel).unwrap(),
        ..RigidBodyState::default()
    }
    .field(ShipPoint::origin(), Gravity::STANDARD);
    let loads = CargoLoads::new(cargo, &field);
    let mut balances = Vec::new();
    for method in [CssMethod::BalanceOfForces, CssMethod::Alternative] {
        let options = CssOptions {
            method,
            vertical_factor: 0.8,
            short_voyage: true,
        };
        balances.extend(css_balances(
            cargo,
            devices,
            &css,
            &options,
            Gravity::STANDARD,
        ));
    }
    balances.extend(direct_balances(cargo, devices, &loads, 1.5));
    balances
}

/// A device attached on the cargo's surface and anchored on deck beyond its footprint.
fn arb_device() -> impl Strategy<Value = (f64, [f64; 3], [f64; 3])> {
    (
        10.0..300.0f64,
        (57.0..63.0f64, -1.5..1.5f64, 0.5..2.5f64),
        (50.0..70.0f64, -8.0..8.0f64, -0.5..0.2f64),
    )
        .prop_map(|(msl, (x, y, z), (dx, dy, dz))| (msl, [x, y, z], [dx, dy, dz]))
}

/// A device as a surveyor reads it off a drawing.
fn arb_device_by_angles() -> impl Strategy<Value = DeviceAngles> {
    (
        0.0..=90.0f64,
        0.0..=90.0f64,
        prop::option::of(prop::bool::ANY),
        prop::option::of(prop::bool::ANY),
        prop::option::of(0.0..3.0f64),
    )
        .prop_map(
            |(vertical_deg, horizontal_deg, transverse, longitudinal, lever)| DeviceAngles {
                vertical_deg,
                horizontal_deg,
                pulls_transverse: transverse.map(|port| {
                    if port {
                        Transverse::Port
                    } else {
                        Transverse::Starboard
                    }
                }),
                pulls_longitudinal: longitudinal.map(|forward| {
                    if forward {
                        Longitudinal::Forward
                    } else {
                        Longitudinal::Aft
                    }
                }),
                // A lever is about the side edge opposite the transverse pull.
                tipping_lever_m: lever.filter(|_| transverse.is_some()),
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn adding_a_device_never_lowers_a_capacity_nor_raises_a_utilization(
        mu in 0.0..1.0f64,
        heel in -30.0..30.0f64,
        existing in prop::collection::vec(arb_device(), 0..4),
        added_by_points in prop::option::of(arb_device()),
        added_by_angles in arb_device_by_angles(),
    ) {
        let cargo = centred_cargo(mu);
        let before: Vec<Device> = existing.iter().map(|(msl, from, to)| device(&cargo, *msl, *from, *to)).collect();
        let mut after = before.clone();
        after.push(match added_by_points {
            Some((msl, from, to)) => device(&cargo, msl, from, to),
            None => Device::new(120.0, DeviceGeometry::Angles(added_by_angles), cargo.footprint()).unwrap(),
        });
        for (a, b) in all_balances(&cargo, &before, heel).iter().zip(&all_balances(&cargo, &after, heel)) {
            prop_assert_eq!(a.check, b.check);
            prop_assert!(b.capacity() >= a.capacity() - 1e-9, "{:?}: {} → {}", a.check, a.capacity(), b.capacity());
            prop_assert_eq!(a.demand, b.demand);
            if let (Some(x), Some(y)) = (a.trend().utilization(), b.trend().utilization()) {
                prop_assert!(y.abs() <= x.abs() + 1e-12, "{:?}: utilisation {} → {}", a.check, x, y);
            }
        }
    }

    #[test]
    fn adding_a_device_never_lowers_the_wave_height_limit(
        mu in 0.1..0.6f64,
        existing in prop::collection::vec(arb_device(), 2..6),
        added in arb_device(),
    ) {
        let cargo = centred_cargo(mu).with_stowage(Stowage {
            level: StowageLevel::OnDeckHigh,
            exposed_areas: ExposedAreas::of_bounding_box(StowageLevel::OnDeckHigh, 6.0, 3.0, 2.5),
        });
        let case = CssCase {
            ship: CssShip::new(150.0, 25.0, 16.0, 2.0).unwrap(),
            aft_perpendicular_x: 0.0,
            options: CssOptions { method: CssMethod::Alternative, vertical_factor: 1.0, short_voyage: false },
            significant_wave_height: None,
            rounding: Rounding::Exact,
        };
        let before: Vec<Device> = existing.iter().map(|(msl, from, to)| device(&cargo, *msl, *from, *to)).collect();
        let mut after = before.clone();
        after.push(device(&cargo, added.0, added.1, added.2));
        // Unlimited > any finite limit > never.
        let rank = |limit: WaveHeightLimit| match limit {
            WaveHeightLimit::Never { .. } => -1.0,
            WaveHeightLimit::UpTo { significant_wave_height, .. } => significant_wave_height,
            WaveHeightLimit::Unlimited => f64::INFINITY,
        };
        let a = rank(wave_height_limit(&cargo, &before, &case, Gravity::STANDARD).unwrap());
        let b = rank(wave_height_limit(&cargo, &after, &case, Gravity::STANDARD).unwrap());
        prop_assert!(b >= a - 2.0 * WAVE_HEIGHT_TOLERANCE_M, "{a} → {b}");
    }

    #[test]
    fn symmetric_arrangement_on_a_centred_cargo_gives_equal_sides(
        mu in 0.0..1.0f64,
        specs in prop::collection::vec(arb_device(), 1..4),
    ) {
        // Each device and its mirror image y → −y; no heel, so the direct loads are symmetric too.
        let cargo = centred_cargo(mu);
        let devices: Vec<Device> = specs
            .iter()
            .flat_map(|(msl, from, to)| {
                let mirror = |p: &[f64; 3]| [p[0], -p[1], p[2]];
                [device(&cargo, *msl, *from, *to), device(&cargo, *msl, mirror(from), mirror(to))]
            })
            .collect();
        let balances = all_balances(&cargo, &devices, 0.0);
        let capacity = |check: Check, group: usize| {
            balances.iter().filter(|balance| balance.check == check).nth(group).map(Balance::capacity)
        };
        for group in 0..3 {
            for (port, starboard) in [
                (Check::SlidePort, Check::SlideStarboard),
                (Check::Tip(TippingEdge::Port), Check::Tip(TippingEdge::Starboard)),
                (Check::RuleOfThumbPort, Check::RuleOfThumbStarboard),
            ] {
                if let (Some(a), Some(b)) = (capacity(port, group), capacity(starboard, group)) {
                    prop_assert!((a - b).abs() <= 1e-9 * (1.0 + a.abs()), "{port:?} {a} vs {b}");
                }
            }
        }
    }
}
