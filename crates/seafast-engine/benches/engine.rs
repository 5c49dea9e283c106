//! Engine throughput: cargo × load-case evaluations per second.
//!
//! `cargo bench --bench engine`; the closing figures are recorded in `docs/performance.md`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use seafast_engine::cargo::Cargo;
use seafast_engine::cargo::distribution::{MassDistribution, UniformBox};
use seafast_engine::direct::analysis::analyse;
use seafast_engine::fixtures::{block, paper_statistics};
use seafast_engine::load_case::{LabelledField, LoadCase, LoadCaseSource, expand};
use seafast_engine::quantities::{CombinationFactor, FrictionCoefficient, Gravity, GridCounts};
use seafast_engine::sources::instant::RigidBodyState;
use seafast_engine::sources::motion_case::{
    CombinationFactors, LongitudinalFactors, TransverseFactors, VerticalFactors,
};
use seafast_engine::{ShipPoint, ShipVector};

fn paper_box() -> UniformBox {
    block(300.0, [128.0, -19.5, 35.5], [86.0, 22.5, 4.0])
}

/// Six motion cases on the paper's statistics, two extremes each: 12 fields.
fn twelve_fields() -> Vec<LabelledField> {
    let statistics = paper_statistics();
    let factor = |value| CombinationFactor::new(value).unwrap();
    let cases: Vec<LoadCase> = (0..6)
        .map(|index| {
            let weight = 0.2 + 0.15 * f64::from(index);
            LoadCase {
                id: format!("MC{}", index + 1),
                source: LoadCaseSource::MotionCase {
                    factors: CombinationFactors {
                        longitudinal: LongitudinalFactors {
                            surge: factor(weight),
                            pitch: factor(-1.0),
                            yaw: factor(0.4),
                            gravity: factor(weight),
                        },
                        transverse: TransverseFactors {
                            sway: factor(1.0 - weight),
                            roll: factor(weight),
                            yaw: factor(0.4),
                            gravity: factor(1.0 - weight),
                        },
                        vertical: VerticalFactors {
                            heave: factor(weight),
                            roll: factor(0.3),
                            pitch: factor(-1.0),
                        },
                    },
                    statistics: statistics.clone(),
                },
            }
        })
        .collect();
    expand(&cases, ShipPoint::origin(), Gravity::STANDARD)
}

/// Twelve instants in which the lift-off plane crosses the paper's bow cargo
/// (f_z = −0.81 − α_x·y at heave −9 m/s², y from −30.75 to −8.25 m): mass lifts, so the twist
/// friction comes from the no-tension contact pressure, solved by Newton's method.
fn twelve_lifting_fields() -> Vec<LabelledField> {
    let cases: Vec<LoadCase> = (0..12)
        .map(|index| LoadCase {
            id: format!("lift-{index}"),
            source: LoadCaseSource::Instant(RigidBodyState {
                linear_acceleration: ShipVector::new(0.0, 0.0, -9.0),
                angular_acceleration: ShipVector::new(0.04 + 0.002 * f64::from(index), 0.0, 0.0),
                ..RigidBodyState::default()
            }),
        })
        .collect();
    expand(&cases, ShipPoint::origin(), Gravity::STANDARD)
}

fn cargo(distribution: MassDistribution) -> Cargo {
    Cargo::new(distribution, None, FrictionCoefficient::new(0.3).unwrap()).unwrap()
}

fn benchmarks(criterion: &mut Criterion) {
    let fields = twelve_fields();
    let mut group = criterion.benchmark_group("evaluations");

    let continuum = vec![cargo(
        MassDistribution::continuum(vec![paper_box()]).unwrap(),
    )];
    // The paper's cargo on two skids along its sides: the skids leave the footprint's middle
    // open, so every field takes the contact pressure.
    let on_skids = vec![cargo(
        MassDistribution::continuum(vec![
            block(5.0, [128.0, -9.0, 33.75], [86.0, 1.0, 0.5]),
            block(5.0, [128.0, -30.0, 33.75], [86.0, 1.0, 0.5]),
            block(290.0, [128.0, -19.5, 36.0], [86.0, 22.5, 4.0]),
        ])
        .unwrap(),
    )];
    // 50 × 40 × 5 = 10 000 mass points.
    let grid = GridCounts::new(50, 40, 5).unwrap();
    let gridded = vec![cargo(
        MassDistribution::grid(vec![paper_box()], grid).unwrap(),
    )];
    group.throughput(Throughput::Elements(fields.len() as u64));
    for (name, cargo, include_mass_points) in [
        (
            "1 cargo x 12 fields (6 motion cases x 2 extremes), aggregates only",
            &continuum,
            false,
        ),
        (
            "1 cargo of 10 000 mass points x 12 fields, aggregates only",
            &gridded,
            false,
        ),
        (
            "1 cargo on two skids x 12 fields (contact pressure), aggregates only",
            &on_skids,
            false,
        ),
        (
            "1 cargo of 10 000 mass points x 12 fields, per-point output",
            &gridded,
            true,
        ),
    ] {
        group.bench_function(name, |bench| {
            bench.iter(|| {
                analyse(
                    std::hint::black_box(cargo),
                    &fields,
                    Gravity::STANDARD,
                    include_mass_points,
                    &|| false,
                )
            })
        });
    }
    let lifting = twelve_lifting_fields();
    for (name, cargo) in [
        ("1 cargo x 12 fields with partial lift-off", &continuum),
        (
            "1 cargo of 10 000 mass points x 12 fields with partial lift-off",
            &gridded,
        ),
    ] {
        group.bench_function(name, |bench| {
            bench.iter(|| {
                analyse(
                    std::hint::black_box(cargo),
                    &lifting,
                    Gravity::STANDARD,
                    false,
                    &|| false,
                )
            })
        });
    }
    group.finish();
}

criterion_group!(engine, benchmarks);
criterion_main!(engine);
