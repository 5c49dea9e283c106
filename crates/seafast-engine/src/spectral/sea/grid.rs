//! The calculation's frequency grid, chosen from the sea states used and the RAO table's
//! frequencies (`docs/spectral-method.md` §4.4):
//!
//! ```text
//! ω_a = min ω_lo rounded down to 0.01 rad/s,  ω_b = max ω_hi rounded up to 0.1 rad/s,
//!       both clipped to [0.02, 30] rad/s
//! nodes every 0.002 rad/s on [ω_a, min(2, ω_b)], every 0.01 rad/s on [2, ω_b],
//!       plus every table frequency inside [ω_a, ω_b];  trapezoid weights w_ω
//! every sea state keeps ≥ 99.9 % of its m0 on [ω_a, ω_b]
//! ```
//!
//! The nodes are integer multiples of 0.001 rad/s divided once, so no step accumulates
//! rounding, and the regular nodes land on ω_a, 2 and ω_b exactly. A table frequency within
//! 10⁻⁹ rad/s of a regular node is that node (it would only add an interval of zero width).
//!
//! The energy a sea state loses is that of its continuous spectrum outside [ω_a, ω_b]
//! ([`SpectralShape::energy_fraction_outside`]); the trapezoid sum over the grid agrees with it
//! to a few 10⁻⁶ of m0 (the 0.01 rad/s step above 2 rad/s dominates for short seas), far inside
//! the 0.1 % allowed.

use std::fmt;

use crate::spectral::sea::spectrum::SpectralShape;

/// The lowest frequency the grid may reach, in rad/s.
pub const GRID_LOWEST_FREQUENCY_RAD_S: f64 = 0.02;
/// The highest frequency the grid may reach, in rad/s.
pub const GRID_HIGHEST_FREQUENCY_RAD_S: f64 = 30.0;
/// The largest fraction of a sea state's m0 that may lie outside the grid (0.1 %).
pub const MAX_ENERGY_OUTSIDE_FRACTION: f64 = 1.0e-3;

/// Grid frequencies in units of 0.001 rad/s.
const UNITS_PER_RAD_S: f64 = 1000.0;
/// 0.002 rad/s.
const FINE_STEP_UNITS: i64 = 2;
/// 0.01 rad/s.
const COARSE_STEP_UNITS: i64 = 10;
/// 2 rad/s.
const FINE_STEP_END_UNITS: i64 = 2000;
/// A table frequency this close to another grid frequency (rad/s) is not added.
const COINCIDENCE_RAD_S: f64 = 1.0e-9;

/// Why no grid could be chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GridError {
    /// No sea state was given.
    NoSeaStates,
    /// A table frequency is not finite.
    TableFrequency {
        /// Its position in the list given.
        index: usize,
    },
    /// Clipping the grid to [0.02, 30] rad/s leaves more than 0.1 % of a sea state's m0
    /// outside it.
    EnergyOutside {
        /// The shape (in the order given) losing the most.
        shape_index: usize,
        /// The fraction of its m0 outside the grid.
        fraction: f64,
        /// The grid's lowest frequency ω_a, in rad/s.
        lowest_rad_s: f64,
        /// The grid's highest frequency ω_b, in rad/s.
        highest_rad_s: f64,
    },
}

impl fmt::Display for GridError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            GridError::NoSeaStates => formatter.write_str("no sea state to choose a grid for"),
            GridError::TableFrequency { index } => {
                write!(formatter, "table frequency {index} must be a finite number")
            }
            GridError::EnergyOutside {
                fraction,
                lowest_rad_s,
                highest_rad_s,
                ..
            } => write!(
                formatter,
                "a sea state has {:.3} % of its energy outside the frequency grid \
                 [{lowest_rad_s}, {highest_rad_s}] rad/s, more than the 0.1 % allowed \
                 (its period is too short or too long for the grid's limits of \
                 {GRID_LOWEST_FREQUENCY_RAD_S} to {GRID_HIGHEST_FREQUENCY_RAD_S} rad/s)",
                fraction * 100.0
            ),
        }
    }
}

impl std::error::Error for GridError {}

/// The reported summary of a grid (`frequency_grid` of §4.4 step 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyGridReport {
    /// ω_a, in rad/s.
    pub min_rad_s: f64,
    /// ω_b, in rad/s.
    pub max_rad_s: f64,
    /// The number of frequencies.
    pub count: usize,
    /// The largest fraction of any sea state's m0 outside [ω_a, ω_b].
    pub max_energy_outside_fraction: f64,
}

/// The frequencies ω (rad/s, strictly increasing) and trapezoid weights w_ω (rad/s) of a
/// calculation.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyGrid {
    frequencies: Vec<f64>,
    weights: Vec<f64>,
    max_energy_outside_fraction: f64,
}

impl FrequencyGrid {
    /// The grid for the sea states of `shapes` (each a spectrum at Hs = 1; the height does not
    /// change a fraction of m0) and the RAO table's `table_frequencies_rad_s` (any order; empty
    /// for the closed form).
    pub fn new(
        shapes: &[SpectralShape],
        table_frequencies_rad_s: &[f64],
    ) -> Result<Self, GridError> {
        if shapes.is_empty() {
            return Err(GridError::NoSeaStates);
        }
        if let Some(index) = table_frequencies_rad_s
            .iter()
            .position(|value| !value.is_finite())
        {
            return Err(GridError::TableFrequency { index });
        }
        let (lowest, highest) = shapes.iter().map(SpectralShape::energy_bounds).fold(
            (f64::INFINITY, f64::NEG_INFINITY),
            |(lowest, highest), bounds| {
                (
                    lowest.min(bounds.lower_rad_s),
                    highest.max(bounds.upper_rad_s),
                )
            },
        );
        // Clipping first keeps the casts in range; ω_a in 0.01 rad/s, ω_b in 0.1 rad/s.
        let start = (lowest * 100.0).clamp(2.0, 3000.0).floor() as i64 * 10;
        let end = (highest * 10.0).clamp(0.2, 300.0).ceil() as i64 * 100;
        let (lowest_rad_s, highest_rad_s) = (to_rad_s(start), to_rad_s(end));
        let (shape_index, fraction) = shapes
            .iter()
            .map(|shape| shape.energy_fraction_outside(lowest_rad_s, highest_rad_s))
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |worst, (index, fraction)| {
                if fraction > worst.1 {
                    (index, fraction)
                } else {
                    worst
                }
            });
        if fraction.is_nan() || fraction > MAX_ENERGY_OUTSIDE_FRACTION || end <= start {
            return Err(GridError::EnergyOutside {
                shape_index,
                fraction,
                lowest_rad_s,
                highest_rad_s,
            });
        }
        let frequencies = merge(
            &regular_nodes(start, end),
            table_frequencies_rad_s,
            lowest_rad_s,
            highest_rad_s,
        );
        let weights = trapezoid_weights(&frequencies);
        Ok(Self {
            frequencies,
            weights,
            max_energy_outside_fraction: fraction,
        })
    }

    /// The frequencies ω, in rad/s, strictly increasing.
    pub fn frequencies_rad_s(&self) -> &[f64] {
        &self.frequencies
    }

    /// The trapezoid weights w_ω, in rad/s, one per frequency.
    pub fn weights_rad_s(&self) -> &[f64] {
        &self.weights
    }

    /// The number of frequencies (at least 2).
    pub fn len(&self) -> usize {
        self.frequencies.len()
    }

    /// Always false: a grid has at least two frequencies.
    pub fn is_empty(&self) -> bool {
        self.frequencies.is_empty()
    }

    /// The summary reported as `frequency_grid`.
    pub fn report(&self) -> FrequencyGridReport {
        FrequencyGridReport {
            min_rad_s: self.frequencies[0],
            max_rad_s: self.frequencies[self.frequencies.len() - 1],
            count: self.frequencies.len(),
            max_energy_outside_fraction: self.max_energy_outside_fraction,
        }
    }

    /// `shape`'s density at Hs = 1 m at every grid frequency, in m²·s/rad per m² of Hs².
    pub fn unit_height_densities(&self, shape: &SpectralShape) -> Vec<f64> {
        self.frequencies
            .iter()
            .map(|&omega| shape.density_at_unit_height(omega))
            .collect()
    }
}

fn to_rad_s(units: i64) -> f64 {
    units as f64 / UNITS_PER_RAD_S
}

/// Every 0.002 rad/s from `start` to min(2, `end`), then every 0.01 rad/s to `end` (units of
/// 0.001 rad/s; `start` is a multiple of 10 and `end` of 100, so both steps land on them).
fn regular_nodes(start: i64, end: i64) -> Vec<f64> {
    let fine_end = end.min(FINE_STEP_END_UNITS);
    let fine = (start <= fine_end).then(|| {
        (0..=(fine_end - start) / FINE_STEP_UNITS).map(move |i| start + i * FINE_STEP_UNITS)
    });
    // 2 rad/s is already a fine node when the fine part reaches it.
    let coarse_start = if start < FINE_STEP_END_UNITS {
        FINE_STEP_END_UNITS + COARSE_STEP_UNITS
    } else {
        start
    };
    let coarse = (coarse_start..=end).step_by(COARSE_STEP_UNITS as usize);
    fine.into_iter()
        .flatten()
        .chain(coarse)
        .map(to_rad_s)
        .collect()
}

/// The regular nodes with the table frequencies inside [lowest, highest] added, ascending; a
/// table frequency within 10⁻⁹ rad/s of a kept frequency is dropped (a regular node wins).
fn merge(regular: &[f64], table: &[f64], lowest: f64, highest: f64) -> Vec<f64> {
    let mut tagged: Vec<(f64, bool)> = regular
        .iter()
        .map(|&omega| (omega, true))
        .chain(
            table
                .iter()
                .filter(|&&omega| (lowest..=highest).contains(&omega))
                .map(|&omega| (omega, false)),
        )
        .collect();
    tagged.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, bool)> = Vec::with_capacity(tagged.len());
    for (omega, is_regular) in tagged {
        match merged.last_mut() {
            Some(last) if omega - last.0 <= COINCIDENCE_RAD_S => {
                if is_regular && !last.1 {
                    *last = (omega, true);
                }
            }
            _ => merged.push((omega, is_regular)),
        }
    }
    merged.into_iter().map(|(omega, _)| omega).collect()
}

/// w_0 = (ω_1 − ω_0)/2, w_i = (ω_{i+1} − ω_{i−1})/2, w_n = (ω_n − ω_{n−1})/2.
fn trapezoid_weights(frequencies: &[f64]) -> Vec<f64> {
    let last = frequencies.len() - 1;
    (0..=last)
        .map(|i| {
            let before = frequencies[i.saturating_sub(1)];
            let after = frequencies[(i + 1).min(last)];
            (after - before) / 2.0
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::sea::spectrum::{
        JonswapGamma, JonswapNormalisation, Spectrum, WavePeriod,
    };
    use approx::{assert_abs_diff_eq, assert_relative_eq};

    fn pierson_moskowitz(zero_upcrossing_period_s: f64) -> SpectralShape {
        SpectralShape::new(
            &Spectrum::pierson_moskowitz(),
            WavePeriod::ZeroUpcrossing(zero_upcrossing_period_s),
            1.0,
        )
        .unwrap()
    }

    #[test]
    fn one_sea_state_gets_rounded_bounds_and_two_steps() {
        // PM Tz 9.5: b = (2π/9.5)⁴/π = 0.060908; ω_lo = (b/ln 2000)^{1/4} = 0.29919 → ω_a = 0.29;
        // ω_hi = (b/−ln 0.9995)^{1/4} = 3.32200 → ω_b = 3.4. Nodes: (2 − 0.29)/0.002 + 1 = 856
        // fine, (3.4 − 2)/0.01 = 140 coarse → 996.
        let grid = FrequencyGrid::new(&[pierson_moskowitz(9.5)], &[]).unwrap();
        let report = grid.report();
        assert_eq!(report.min_rad_s, 0.29);
        assert_eq!(report.max_rad_s, 3.4);
        assert_eq!(report.count, 996);
        let omega = grid.frequencies_rad_s();
        assert_eq!(omega[855], 2.0);
        assert_abs_diff_eq!(omega[1] - omega[0], 0.002, epsilon = 1e-15);
        assert_abs_diff_eq!(omega[856] - omega[855], 0.01, epsilon = 1e-15);
        // Outside: e^{−b/0.29⁴} + 1 − e^{−b/3.4⁴} = 6.3767·10⁻⁴.
        assert_abs_diff_eq!(
            report.max_energy_outside_fraction,
            6.3767e-4,
            epsilon = 1e-8
        );
        // Trapezoid weights sum to ω_b − ω_a.
        assert_relative_eq!(
            grid.weights_rad_s().iter().sum::<f64>(),
            3.4 - 0.29,
            max_relative = 1e-13
        );
    }

    #[test]
    fn the_grid_holds_the_band_energy_of_every_sea_state() {
        // Σ w_ω·S(ω) on the grid equals the continuous m0 inside [ω_a, ω_b] to 10⁻⁵ (PM Tz 4.5
        // is off by 2.6·10⁻⁶, the trapezoid error of the 0.01 step above 2 rad/s, checked against
        // a grid 20 times finer): the check on the band is the check on the grid.
        let spectrum =
            Spectrum::jonswap(JonswapGamma::Value(7.0), JonswapNormalisation::Exact).unwrap();
        let shapes = [
            pierson_moskowitz(4.5),
            pierson_moskowitz(17.5),
            SpectralShape::new(&spectrum, WavePeriod::Peak(16.0), 1.0).unwrap(),
        ];
        let grid = FrequencyGrid::new(&shapes, &[]).unwrap();
        let report = grid.report();
        // The lowest ω_lo comes from the longest period and the highest ω_hi from the shortest.
        assert_eq!(
            report.max_rad_s,
            (shapes[0].energy_bounds().upper_rad_s * 10.0).ceil() / 10.0
        );
        for shape in &shapes {
            let on_grid: f64 = grid
                .unit_height_densities(shape)
                .iter()
                .zip(grid.weights_rad_s())
                .map(|(density, weight)| density * weight)
                .sum();
            let band = shape.zero_order_moment_at_unit_height()
                * (1.0 - shape.energy_fraction_outside(report.min_rad_s, report.max_rad_s));
            assert_relative_eq!(on_grid, band, max_relative = 1e-5);
            assert!(shape.energy_fraction_outside(report.min_rad_s, report.max_rad_s) <= 1e-3);
        }
    }

    #[test]
    fn table_frequencies_inside_are_added_once() {
        // ω_a = 0.29, ω_b = 3.4: 0.1 and 4 lie outside; 0.5 and 0.5 + 10⁻¹³ coincide with the
        // node 0.5; 0.5011 and 2.345 are new; 2.345 twice is added once → 996 + 2.
        let table = [4.0, 0.5011, 0.5, 0.1, 0.5 + 1e-13, 2.345, 2.345];
        let grid = FrequencyGrid::new(&[pierson_moskowitz(9.5)], &table).unwrap();
        let omega = grid.frequencies_rad_s();
        assert_eq!(omega.len(), 998);
        assert!(omega.windows(2).all(|pair| pair[1] > pair[0]));
        assert!(omega.contains(&0.5011) && omega.contains(&2.345) && omega.contains(&0.5));
        // The weights stay the trapezoid rule of the merged nodes.
        let i = omega.iter().position(|&w| w == 0.5011).unwrap();
        assert_relative_eq!(
            grid.weights_rad_s()[i],
            (0.502 - 0.5) / 2.0,
            max_relative = 1e-12
        );
        assert_eq!(
            FrequencyGrid::new(&[pierson_moskowitz(9.5)], &[0.3, f64::NAN]),
            Err(GridError::TableFrequency { index: 1 })
        );
    }

    #[test]
    fn short_seas_use_the_coarse_step_only() {
        // PM Tz 1.5: ω_lo = 1.8949 → ω_a = 1.89, below 2: fine nodes 1.89 … 2, coarse beyond.
        // PM Tz 1.2: ω_lo = 2.3686 → ω_a = 2.36 ≥ 2: every node 0.01 apart.
        let grid = FrequencyGrid::new(&[pierson_moskowitz(1.2)], &[]).unwrap();
        let omega = grid.frequencies_rad_s();
        assert_eq!(omega[0], 2.36);
        assert!(
            omega
                .windows(2)
                .all(|pair| (pair[1] - pair[0] - 0.01).abs() < 1e-12)
        );
        let grid = FrequencyGrid::new(&[pierson_moskowitz(1.5)], &[]).unwrap();
        let omega = grid.frequencies_rad_s();
        assert_eq!((omega[0], omega[55], omega[56]), (1.89, 2.0, 2.01));
    }

    #[test]
    fn a_clip_losing_more_than_a_thousandth_is_refused() {
        // PM Tz 1.0: ω_lo = 2.8423 → 2.84, ω_hi = 31.56 → clipped to 30: outside
        // e^{−b/2.84⁴} + 1 − e^{−b/30⁴} = 4.88·10⁻⁴ + 6.12·10⁻⁴ = 1.0999·10⁻³ > 10⁻³
        // (b = (2π)⁴/π = 496.1). Beside it Tz 0.95 (b = 609.1) loses 0.86·10⁻⁴ + 7.52·10⁻⁴ on
        // [2.84, 30], less: the refusal names the second. Tz 1.05 alone loses 0.966·10⁻³.
        match FrequencyGrid::new(&[pierson_moskowitz(0.95), pierson_moskowitz(1.0)], &[]) {
            Err(GridError::EnergyOutside {
                shape_index,
                fraction,
                highest_rad_s,
                ..
            }) => {
                assert_eq!(shape_index, 1);
                assert_abs_diff_eq!(fraction, 1.0999e-3, epsilon = 1e-7);
                assert_eq!(highest_rad_s, 30.0);
            }
            other => panic!(
                "expected a refusal, got {:?}",
                other.map(|grid| grid.report())
            ),
        }
        let grid = FrequencyGrid::new(&[pierson_moskowitz(1.05)], &[]).unwrap();
        assert_abs_diff_eq!(
            grid.report().max_energy_outside_fraction,
            9.6576e-4,
            epsilon = 1e-7
        );
        // Tz 150 s: ω_lo = 0.0189 → 0.01 → clipped to 0.02, losing 2.3·10⁻³.
        assert!(matches!(
            FrequencyGrid::new(&[pierson_moskowitz(150.0)], &[]),
            Err(GridError::EnergyOutside { .. })
        ));
        // Far outside the grid: no band at all, refused rather than built empty.
        assert!(matches!(
            FrequencyGrid::new(&[pierson_moskowitz(0.1)], &[]),
            Err(GridError::EnergyOutside { .. })
        ));
        assert_eq!(FrequencyGrid::new(&[], &[]), Err(GridError::NoSeaStates));
    }
}
