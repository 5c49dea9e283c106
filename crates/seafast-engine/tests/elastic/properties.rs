//! The verification conditions V1 (with V3), V2, V4, V5 and V8 of §9.3 on random arrangements: a box on
//! four corner supports and up to four more, up to six devices pulling outboard and down,
//! up to two stoppers at its sides, under a load of a few tenths of its weight.

use proptest::prelude::*;
use seafast_engine::quantities::FrictionCoefficient;
use seafast_engine::securing::elastic::{
    DeviceStiffness, ElasticArrangement, ElasticDevice, ElasticDeviceInput, ElasticLoad,
    ElasticOptions, EscapeMode, Settled, Solution, Status, Stopper, StopperCapacity,
    StopperDirection, StopperInput, Support, SupportInput,
};
use seafast_engine::{ShipPoint, ShipVector};

use crate::helpers::*;

/// A device in plain numbers: along x (fraction), port side, height (fraction), outboard and
/// along reach (m), k in kN/mm, MSL in kN, T0/MSL, slack in mm (used when T0 = 0).
type DeviceCase = (f64, bool, f64, f64, f64, f64, f64, f64, f64);

/// A random arrangement in plain numbers; `mirror` and `stiffness` transform it.
#[derive(Debug, Clone)]
struct Case {
    mass: f64,
    extents: [f64; 3],
    offset: (f64, f64),
    mu: f64,
    /// (x, y) as fractions of the footprint (−0.5 … 0.5), k_n, k_t in kN/mm, gap in mm.
    supports: Vec<(f64, f64, f64, f64, f64)>,
    devices: Vec<DeviceCase>,
    /// Along x (fraction), port side, k in kN/mm, gap in mm.
    stoppers: Vec<(f64, bool, f64, f64)>,
    /// F/W along x, y, z and M/(W·1 m) about x, y, z.
    load: [f64; 6],
    /// Whether y is mirrored.
    mirrored: bool,
    /// Every stiffness × this.
    stiffness: f64,
}

impl Case {
    fn sign(&self) -> f64 {
        if self.mirrored { -1.0 } else { 1.0 }
    }

    fn arrangement(&self) -> ElasticArrangement {
        let [length, breadth, height] = self.extents;
        let s = self.sign();
        let (x_c, y_c) = (self.offset.0, s * self.offset.1);
        let cargo = cargo(self.mass, [x_c, y_c, height / 2.0], self.extents, self.mu);
        let corners = [(0.45, 0.45), (0.45, -0.45), (-0.45, 0.45), (-0.45, -0.45)];
        let supports: Vec<Support> = corners
            .iter()
            .map(|&(fx, fy)| (fx, fy, 500.0, 100.0, 0.0))
            .chain(self.supports.iter().copied())
            .enumerate()
            .map(|(index, (fx, fy, k_n, k_t, gap))| {
                Support::new(SupportInput {
                    id: format!("S{index}"),
                    point: ShipPoint::new(x_c + fx * length, y_c + s * fy * breadth, 0.0),
                    normal_stiffness_kn_per_m: kn_per_mm(k_n * self.stiffness),
                    tangential_stiffness_kn_per_m: Some(kn_per_mm(k_t * self.stiffness)),
                    friction: FrictionCoefficient::new(self.mu).unwrap(),
                    area_m2: Some(0.1),
                    gap_m: mm(gap),
                })
                .unwrap()
            })
            .collect();
        let devices: Vec<ElasticDevice> = self
            .devices
            .iter()
            .enumerate()
            .map(
                |(index, &(fx, port, fz, out, along, k, msl, share, slack))| {
                    let side = if port { 1.0 } else { -1.0 };
                    let from = ShipPoint::new(
                        x_c + fx * length,
                        y_c + s * side * breadth / 2.0,
                        fz * height,
                    );
                    let to = ShipPoint::new(from.x + along, from.y + s * side * out, 0.0);
                    ElasticDevice::new(ElasticDeviceInput {
                        id: format!("D{index}"),
                        msl_kn: msl,
                        cargo_point: from,
                        deck_point: to,
                        stiffness: DeviceStiffness::Direct {
                            kn_per_m: kn_per_mm(k * self.stiffness),
                        },
                        fitting_stiffness_kn_per_m: None,
                        pretension_kn: share * msl,
                        slack_m: if share == 0.0 { mm(slack) } else { 0.0 },
                    })
                    .unwrap()
                },
            )
            .collect();
        let stoppers: Vec<Stopper> = self
            .stoppers
            .iter()
            .enumerate()
            .map(|(index, &(fx, port, k, gap))| {
                let side = if port { 1.0 } else { -1.0 };
                Stopper::new(StopperInput {
                    id: format!("P{index}"),
                    point: ShipPoint::new(x_c + fx * length, y_c + s * side * breadth / 2.0, 0.0),
                    direction: StopperDirection::Push(ShipVector::new(0.0, -s * side, 0.0)),
                    stiffness_kn_per_m: kn_per_mm(k * self.stiffness),
                    gap_m: mm(gap),
                    capacity: StopperCapacity::Kilonewtons(1000.0),
                })
                .unwrap()
            })
            .collect();
        arrange(
            &cargo,
            devices,
            supports,
            stoppers,
            ElasticOptions::default(),
        )
    }

    fn load(&self, weight: f64) -> ElasticLoad {
        let [fx, fy, fz, mx, my, mz] = self.load.map(|value| value * weight);
        let s = self.sign();
        ElasticLoad {
            force: ShipVector::new(fx, s * fy, -weight + fz),
            moment: ShipVector::new(s * mx, my, s * mz),
        }
    }

    fn solve(&self) -> (ElasticArrangement, Solution, Solution) {
        let arrangement = self.arrangement();
        let settled = Settled::new(&arrangement);
        let weight = arrangement.weight();
        let loaded = settled.solve(&self.load(weight));
        let at_rest = settled.solve(&ElasticLoad {
            force: ShipVector::new(0.0, 0.0, -weight),
            moment: ShipVector::zeros(),
        });
        (arrangement, loaded, at_rest)
    }
}

/// A random case.
fn any_case() -> impl Strategy<Value = Case> {
    let clearance = 0.0..3.0f64;
    let supports = prop::collection::vec(
        (
            -0.5..0.5f64,
            -0.5..0.5f64,
            100.0..2000.0f64,
            20.0..500.0f64,
            clearance.clone(),
        ),
        0..=4,
    );
    let devices = prop::collection::vec(
        (
            -0.5..0.5f64,
            any::<bool>(),
            0.2..1.0f64,
            0.5..3.0f64,
            -1.5..1.5f64,
            1.0..10.0f64,
            50.0..200.0f64,
            prop_oneof![Just(0.0), 0.0..0.3f64],
            clearance.clone(),
        ),
        0..=6,
    );
    let stoppers = prop::collection::vec(
        (-0.5..0.5f64, any::<bool>(), 50.0..500.0f64, clearance),
        0..=2,
    );
    let load = (
        -0.3..0.3f64,
        -0.3..0.3f64,
        -0.3..0.3f64,
        -0.2..0.2f64,
        -0.2..0.2f64,
        -0.2..0.2f64,
    );
    (
        10.0..200.0f64,
        (2.0..8.0f64, 2.0..5.0f64, 1.0..4.0f64),
        (-1.0..1.0f64, -1.0..1.0f64),
        prop_oneof![Just(0.0), 0.1..0.6f64],
        supports,
        devices,
        stoppers,
        load,
    )
        .prop_map(
            |(
                mass,
                (l, b, h),
                offset,
                mu,
                supports,
                devices,
                stoppers,
                (fx, fy, fz, mx, my, mz),
            )| {
                Case {
                    mass,
                    extents: [l, b, h],
                    offset,
                    mu,
                    supports,
                    devices,
                    stoppers,
                    load: [fx, fy, fz, mx, my, mz],
                    mirrored: false,
                    stiffness: 1.0,
                }
            },
        )
}

/// The case with every gap and slack 0.
fn without_clearances(mut case: Case) -> Case {
    for support in &mut case.supports {
        support.4 = 0.0;
    }
    for device in &mut case.devices {
        device.8 = 0.0;
    }
    for stopper in &mut case.stoppers {
        stopper.3 = 0.0;
    }
    case
}

fn mirrored_mode(mode: EscapeMode) -> EscapeMode {
    match mode {
        EscapeMode::SlidePort => EscapeMode::SlideStarboard,
        EscapeMode::SlideStarboard => EscapeMode::SlidePort,
        EscapeMode::TipPort => EscapeMode::TipStarboard,
        EscapeMode::TipStarboard => EscapeMode::TipPort,
        other => other,
    }
}

/// Every reported force of `a` equals `b`'s within 10⁻⁶·F_s, friction with y × `y_sign`.
fn assert_same_forces(a: &Solution, b: &Solution, y_sign: f64) {
    let tolerance = 1e-6 * a.diagnostics.load_scale;
    for (x, y) in a.devices.iter().zip(&b.devices) {
        assert_close(x.tension, y.tension, tolerance);
    }
    for (x, y) in a.supports.iter().zip(&b.supports) {
        assert_close(x.normal_force, y.normal_force, tolerance);
        assert_close(x.friction_force.x, y.friction_force.x, tolerance);
        assert_close(x.friction_force.y, y_sign * y.friction_force.y, tolerance);
    }
    for (x, y) in a.stoppers.iter().zip(&b.stoppers) {
        assert_close(x.force, y.force, tolerance);
    }
}

#[track_caller]
fn assert_close(a: f64, b: f64, tolerance: f64) {
    assert!((a - b).abs() <= tolerance, "{a} ≠ {b} (± {tolerance})");
}

/// Held and `excessive_displacement` solutions are converged equilibria: V1 and V2 apply.
fn in_equilibrium(solution: &Solution) -> bool {
    solution.status == Status::Held
        || solution.reason == Some(seafast_engine::securing::elastic::Reason::ExcessiveDisplacement)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn v1_reported_q_satisfies_equilibrium_with_the_exact_laws(case in any_case()) {
        let (arrangement, loaded, at_rest) = case.solve();
        for solution in [&loaded, &at_rest] {
            if in_equilibrium(solution) {
                let recomputed = recompute(&arrangement, solution);
                let scale = solution.diagnostics.load_scale;
                let residual = scaled_residual(&recomputed, solution.diagnostics.length_scale);
                prop_assert!(residual <= 1e-6 * scale, "residual {residual}, F_s {scale}");
            }
            // V3: a mechanism of the load stage carries a valid certificate, or is a converged
            // equilibrium of the regularised laws (§6.1 takes either): a near-mechanism whose
            // elements are barely stiff along the escape engages them by more than 10⁻⁶.
            if let (Status::NotHeld, Some(escape)) = (solution.status, &solution.escape) {
                let regularized = regularized_residual(&arrangement, solution);
                let converged = regularized <= 1e-6 * solution.diagnostics.load_scale;
                prop_assert!(
                    converged || certificate_holds(&arrangement, solution, escape),
                    "{:?}, residual {}", escape, regularized
                );
            }
        }
    }

    #[test]
    fn v2_reported_forces_and_flags_are_the_laws_at_the_reported_q(case in any_case()) {
        let (arrangement, loaded, at_rest) = case.solve();
        for solution in [&loaded, &at_rest] {
            if !in_equilibrium(solution) {
                continue;
            }
            let recomputed = recompute(&arrangement, solution);
            let tolerance = 1e-6 * solution.diagnostics.load_scale;
            for (state, tension) in solution.devices.iter().zip(&recomputed.tensions) {
                assert_close(state.tension, *tension, tolerance);
                // A slack device carries exactly nothing, not a rounding residue.
                prop_assert_eq!(state.slack, state.tension == 0.0);
            }
            let supports = solution.supports.iter().zip(&recomputed.normals).zip(&recomputed.frictions);
            for ((state, normal), friction) in supports {
                assert_close(state.normal_force, *normal, tolerance);
                prop_assert!((state.friction_force - friction).norm() <= tolerance);
                prop_assert_eq!(state.lifted, state.normal_force == 0.0);
                if state.lifted {
                    prop_assert_eq!(state.friction_force, ShipVector::zeros());
                    prop_assert!(!state.slipping);
                }
                // Slipping is the Coulomb limit |f| = μN; sticking stays below it.
                if let Some(used) = state.friction_utilization {
                    if state.slipping {
                        assert_close(used, 1.0, 1e-9);
                    } else {
                        prop_assert!(used <= 1.0 + 1e-9, "sticking at {used} of μN");
                    }
                }
            }
            for (state, force) in solution.stoppers.iter().zip(&recomputed.stoppers) {
                assert_close(state.force, *force, tolerance);
                prop_assert_eq!(state.engaged, state.force > 0.0);
            }
        }
    }

    #[test]
    fn v4_mirroring_y_mirrors_the_solution(case in any_case()) {
        let (_, loaded, at_rest) = case.solve();
        let mirror = Case { mirrored: true, ..case };
        let (_, mirrored_loaded, mirrored_at_rest) = mirror.solve();
        for (a, b) in [(&loaded, &mirrored_loaded), (&at_rest, &mirrored_at_rest)] {
            prop_assert_eq!(a.status, b.status);
            prop_assert_eq!(a.reason, b.reason);
            prop_assert_eq!(a.escape.map(|e| e.mode), b.escape.map(|e| mirrored_mode(e.mode)));
            if a.status == Status::Held {
                assert_same_forces(a, b, -1.0);
            }
        }
    }

    #[test]
    fn v5_the_rest_load_gives_the_rest_state(case in any_case()) {
        // With friction at rest, an unbalanced pretension is held (μ = 0 would be a mechanism).
        let case = Case { mu: case.mu.max(0.2), ..case };
        let arrangement = case.arrangement();
        let settled = Settled::new(&arrangement);
        let rest = settled.rest().unwrap();
        prop_assume!(rest.status == Status::Held);
        let solution = settled.solve(&ElasticLoad {
            force: ShipVector::new(0.0, 0.0, -arrangement.weight()),
            moment: ShipVector::zeros(),
        });
        prop_assert_eq!(solution.status, Status::Held);
        let (q, q0) = (solution.diagnostics.q, solution.diagnostics.q_rest);
        let length = solution.diagnostics.length_scale;
        let size = q0.translation.amax().max(length * q0.rotation.amax());
        let change = (q.translation - q0.translation)
            .amax()
            .max(length * (q.rotation - q0.rotation).amax());
        prop_assert!(change <= 1e-6 * size, "moved {change} m from a rest of {size} m");
        let tolerance = 1e-6 * solution.diagnostics.load_scale;
        for state in &solution.devices {
            assert_close(state.tension, state.pretension, tolerance);
        }
        for (state, rest) in solution.supports.iter().zip(&rest.supports) {
            assert_close(state.normal_force, rest.normal_force, tolerance);
            prop_assert!((state.friction_force - rest.friction_force).norm() <= tolerance);
        }
    }

    #[test]
    fn v8_ten_times_stiffer_moves_a_tenth_as_far(case in any_case()) {
        // A direction restrained by nothing (μ = 0) has its q set by rounding over ε, not by
        // the elements: friction restrains every direction at rest and, held, under load.
        let case = without_clearances(Case { mu: case.mu.max(0.1), ..case });
        let (_, loaded, _) = case.solve();
        let stiff = Case { stiffness: 10.0, ..case };
        let (_, stiff_loaded, _) = stiff.solve();
        let held = |solution: &Solution| {
            solution.status == Status::Held && solution.diagnostics.unrestrained.is_empty()
        };
        prop_assume!(held(&loaded) && held(&stiff_loaded));
        assert_same_forces(&loaded, &stiff_loaded, 1.0);
        let (d, stiff_d) = (loaded.diagnostics, stiff_loaded.diagnostics);
        let length = d.length_scale;
        let vector = |q: seafast_engine::securing::elastic::Displacement| {
            [q.translation, q.rotation * length]
        };
        let moved = |dg: &seafast_engine::securing::elastic::Diagnostics| {
            [dg.q.translation - dg.q_rest.translation, (dg.q.rotation - dg.q_rest.rotation) * length]
        };
        for (a, b) in [(vector(d.q_rest), vector(stiff_d.q_rest)), (moved(&d), moved(&stiff_d))] {
            let size = a[0].amax().max(a[1].amax());
            for (x, y) in a.iter().zip(&b) {
                prop_assert!((x - y * 10.0).amax() <= 1e-6 * size, "{x} vs 10 × {y}");
            }
        }
    }
}
