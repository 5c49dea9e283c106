//! The spectral method's targets (`docs/spectral-method.md` §13), engine time without JSON:
//!
//! - `cargo bench -p seafast-engine --bench spectral -- motion-statistics`: the twelve
//!   long-term motion statistics of the paper's ship (closed-form RAOs) against the full IACS
//!   Rec. 34 climate (2 364 cells), grid and moment matrices included, no cache: < 50 ms;
//! - `cargo bench -p seafast-engine --bench spectral -- point-statistics-10k`: the long-term
//!   design values of f_x, f_y, f_z at 10 000 points against the same climate: < 1 s.
//!
//! The figures are recorded in `docs/performance.md`.

use criterion::{Criterion, criterion_group, criterion_main};
use seafast_engine::ShipVector;
use seafast_engine::fixtures::paper_ship_raos;
use seafast_engine::quantities::Gravity;
use seafast_engine::spectral::climate_case::ClimateCase;
use seafast_engine::spectral::response::point::specific_force;
use seafast_engine::spectral::sea::climate::WaveClimate;
use seafast_engine::spectral::sea::iacs;
use seafast_engine::spectral::statistics::long_term::Weighting;
use seafast_engine::spectral::statistics::long_term_response::Exceedance;

fn north_atlantic() -> WaveClimate {
    WaveClimate::new(iacs::preset()).expect("the preset is valid")
}

fn spectral(criterion: &mut Criterion) {
    let raos = paper_ship_raos();
    let exceedance = Exceedance::PerCycle(1e-8);
    let mut group = criterion.benchmark_group("spectral");
    group.sample_size(10);
    group.bench_function("motion-statistics", |bench| {
        bench.iter(|| {
            let case = ClimateCase::new(north_atlantic(), &raos, Gravity::STANDARD).unwrap();
            case.motion_statistics(Weighting::Cycles, exceedance)
                .unwrap()
        });
    });
    // 10 000 points on a 100 × 100 grid over the deck, 5–30 m above the reference point.
    let points: Vec<ShipVector> = (0..10_000)
        .map(|index| {
            let (i, j) = (f64::from(index / 100), f64::from(index % 100));
            ShipVector::new(-190.0 + 3.8 * i, -29.0 + 0.58 * j, 5.0 + 0.25 * (i % 100.0))
        })
        .collect();
    group.bench_function("point-statistics-10k", |bench| {
        bench.iter(|| {
            let case = ClimateCase::new(north_atlantic(), &raos, Gravity::STANDARD).unwrap();
            let mut solver = case.solver(Weighting::Cycles, exceedance);
            let mut largest: f64 = 0.0;
            for point in &points {
                for component in specific_force(*point, Gravity::STANDARD) {
                    largest = largest.max(solver.solve(&component).unwrap().design_value);
                }
            }
            largest
        });
    });
    group.finish();
}

criterion_group!(benches, spectral);
criterion_main!(benches);
