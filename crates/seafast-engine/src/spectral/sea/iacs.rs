//! The IACS Recommendation No. 34 (Rev. 1) "Standard wave data" North Atlantic scatter diagram
//! and the preset `iacs_rec34_north_atlantic` built on it (`docs/spectral-method.md` §8.1).
//!
//! Occurrences per 100 000 sea states, rows the Hs class mid-values (m), columns the Tz class
//! mid-values (s), as printed in IACS Rec. 34 (also DNV-RP-C205, Table C-2). The transcription
//! is checked by its published marginals in the tests; it must also be checked against the
//! published document before release. The preset: Pierson–Moskowitz in (Hs, Tz) (S11), cos_n
//! spreading with n = 2 on a 10° step, 12 equally likely main headings 0°, 30°, …, 330°, 5 kn
//! (Lloyd's Register's speed in high seas), deep water.

use crate::spectral::sea::climate::{
    MainHeadings, PeriodParameter, ScatterDiagram, WaveClimateInput,
};
use crate::spectral::sea::spectrum::Spectrum;
use crate::spectral::sea::spreading::SpreadingFunction;

/// The preset's name on the wire.
pub const PRESET_NAME: &str = "iacs_rec34_north_atlantic";

/// The Hs class mid-values, in m.
pub const SIGNIFICANT_WAVE_HEIGHTS_M: [f64; 17] = [
    0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 13.5, 14.5, 15.5, 16.5,
];

/// The Tz class mid-values, in s.
pub const ZERO_UPCROSSING_PERIODS_S: [f64; 18] = [
    1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 13.5, 14.5, 15.5, 16.5, 17.5,
    18.5,
];

/// Occurrences per 100 000 sea states, `[Hs class][Tz class]`, as printed.
#[rustfmt::skip]
pub const OCCURRENCES: [[f64; 18]; 17] = [
    //  1.5,    2.5,    3.5,    4.5,    5.5,    6.5,    7.5,    8.5,    9.5,   10.5,   11.5,   12.5,   13.5,   14.5,   15.5,   16.5,   17.5,   18.5   Tz (s) / Hs (m)
    [   0.0,    0.0,    1.3,  133.7,  865.6, 1186.0,  634.2,  186.3,   36.9,    5.6,    0.7,    0.1,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0], // 0.5
    [   0.0,    0.0,    0.0,   29.3,  986.0, 4976.0, 7738.0, 5569.7, 2375.7,  703.5,  160.7,   30.5,    5.1,    0.8,    0.1,    0.0,    0.0,    0.0], // 1.5
    [   0.0,    0.0,    0.0,    2.2,  197.5, 2158.8, 6230.0, 7449.5, 4860.4, 2066.0,  644.5,  160.2,   33.7,    6.3,    1.1,    0.2,    0.0,    0.0], // 2.5
    [   0.0,    0.0,    0.0,    0.2,   34.9,  695.5, 3226.5, 5675.0, 5099.1, 2838.0, 1114.1,  337.7,   84.3,   18.2,    3.5,    0.6,    0.1,    0.0], // 3.5
    [   0.0,    0.0,    0.0,    0.0,    6.0,  196.1, 1354.3, 3288.5, 3857.5, 2685.5, 1275.2,  455.1,  130.9,   31.9,    6.9,    1.3,    0.2,    0.0], // 4.5
    [   0.0,    0.0,    0.0,    0.0,    1.0,   51.0,  498.4, 1602.9, 2372.7, 2008.3, 1126.0,  463.6,  150.9,   41.0,    9.7,    2.1,    0.4,    0.1], // 5.5
    [   0.0,    0.0,    0.0,    0.0,    0.2,   12.6,  167.0,  690.3, 1257.9, 1268.6,  825.9,  386.8,  140.8,   42.2,   10.9,    2.5,    0.5,    0.1], // 6.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    3.0,   52.1,  270.1,  594.4,  703.2,  524.9,  276.7,  111.7,   36.7,   10.2,    2.5,    0.6,    0.1], // 7.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.7,   15.4,   97.9,  255.9,  350.6,  296.9,  174.6,   77.6,   27.7,    8.4,    2.2,    0.5,    0.1], // 8.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.2,    4.3,   33.2,  101.9,  159.9,  152.2,   99.2,   48.3,   18.7,    6.1,    1.7,    0.4,    0.1], // 9.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    1.2,   10.7,   37.9,   67.5,   71.7,   51.5,   27.3,   11.4,    4.0,    1.2,    0.3,    0.1], // 10.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.3,    3.3,   13.3,   26.6,   31.4,   24.7,   14.2,    6.4,    2.4,    0.7,    0.2,    0.1], // 11.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.1,    1.0,    4.4,    9.9,   12.8,   11.0,    6.8,    3.3,    1.3,    0.4,    0.1,    0.0], // 12.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.3,    1.4,    3.5,    5.0,    4.6,    3.1,    1.6,    0.7,    0.2,    0.1,    0.0], // 13.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.1,    0.4,    1.2,    1.8,    1.8,    1.3,    0.7,    0.3,    0.1,    0.0,    0.0], // 14.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.1,    0.4,    0.6,    0.7,    0.5,    0.3,    0.1,    0.1,    0.0,    0.0], // 15.5
    [   0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.1,    0.2,    0.2,    0.2,    0.1,    0.1,    0.0,    0.0,    0.0], // 16.5
];

/// The preset's spreading step, in degrees.
pub const SPREADING_STEP_DEG: f64 = 10.0;
/// The preset's number of equally likely main headings.
pub const MAIN_HEADING_COUNT: usize = 12;
/// The preset's speed, in knots.
pub const SPEED_KNOTS: f64 = 5.0;

/// The North Atlantic scatter diagram, in (Hs, Tz).
pub fn scatter_diagram() -> ScatterDiagram {
    ScatterDiagram {
        period_parameter: PeriodParameter::ZeroUpcrossing,
        significant_wave_heights_m: SIGNIFICANT_WAVE_HEIGHTS_M.to_vec(),
        periods_s: ZERO_UPCROSSING_PERIODS_S.to_vec(),
        occurrences: OCCURRENCES.iter().map(|row| row.to_vec()).collect(),
    }
}

/// The whole preset as a climate input; a request overrides any of its fields before the
/// climate is built.
pub fn preset() -> WaveClimateInput {
    WaveClimateInput {
        scatter: scatter_diagram(),
        spectrum: Spectrum::pierson_moskowitz(),
        spreading: SpreadingFunction::cos_squared(),
        spreading_step_deg: SPREADING_STEP_DEG,
        main_headings: MainHeadings::EquallySpaced(MAIN_HEADING_COUNT),
        speed_knots: SPEED_KNOTS,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::sea::climate::WaveClimate;

    /// The published marginals: the `sum` column (per Hs class) and row (per Tz class).
    const ROW_SUMS: [f64; 17] = [
        3050.0, 22575.0, 23810.0, 19128.0, 13289.0, 8328.0, 4806.0, 2586.0, 1309.0, 626.0, 285.0,
        124.0, 51.0, 21.0, 8.0, 3.0, 1.0,
    ];
    const COLUMN_SUMS: [f64; 18] = [
        0.0, 0.0, 1.0, 165.0, 2091.0, 9280.0, 19922.0, 24879.0, 20870.0, 12898.0, 6245.0, 2479.0,
        837.0, 247.0, 66.0, 16.0, 3.0, 1.0,
    ];

    #[test]
    fn t17_the_table_adds_up_to_its_published_marginals() {
        // T17: the total is exactly 100 000.0 — counted in tenths, as printed, so that no
        // rounding of the decimal sum can hide a typo.
        let tenths: i64 = OCCURRENCES
            .iter()
            .flatten()
            .map(|&value| (value * 10.0).round() as i64)
            .sum();
        assert_eq!(tenths, 1_000_000);
        // Every row and column sum rounds to its published marginal (|difference| ≤ 0.5).
        for (row, expected) in OCCURRENCES.iter().zip(ROW_SUMS) {
            let sum: f64 = row.iter().sum();
            assert!(
                (sum - expected).abs() <= 0.5 + 1e-9,
                "row {sum} vs {expected}"
            );
        }
        for (column, expected) in COLUMN_SUMS.iter().enumerate() {
            let sum: f64 = OCCURRENCES.iter().map(|row| row[column]).sum();
            assert!(
                (sum - expected).abs() <= 0.5 + 1e-9,
                "column {sum} vs {expected}"
            );
        }
        assert_eq!(ROW_SUMS.iter().sum::<f64>(), 100_000.0);
        assert_eq!(COLUMN_SUMS.iter().sum::<f64>(), 100_000.0);
        // 197 of the 306 cells are non-empty.
        let non_empty = OCCURRENCES
            .iter()
            .flatten()
            .filter(|&&value| value > 0.0)
            .count();
        assert_eq!((non_empty, 17 * 18), (197, 306));
    }

    #[test]
    fn the_preset_resolves_to_the_documented_climate() {
        // §8.1 and §13: 197 sea states, 16 shapes (the Tz columns 1.5 and 2.5 are empty),
        // 12 main headings of 1/12, cos² on 10° (17 offsets with weight), 197·12 = 2 364 cells.
        let climate = WaveClimate::new(preset()).unwrap();
        assert_eq!(climate.sea_states().len(), 197);
        assert_eq!(climate.shapes().len(), 16);
        assert_eq!(climate.main_headings().len(), 12);
        assert_eq!(climate.cells().len(), 2364);
        assert_eq!(
            climate.spreading().function(),
            SpreadingFunction::cos_n(2.0).unwrap()
        );
        assert_eq!(climate.spreading().offset_steps().len(), 17);
        assert_eq!(climate.speed_knots(), 5.0);
        assert_eq!(climate.spectrum().name(), "pierson_moskowitz");
        let heading_30 = &climate.main_headings()[1];
        assert_eq!(
            (heading_30.heading_deg, heading_30.absolute_heading_index),
            (30.0, 3)
        );
        // The most frequent sea state, Hs 1.5 m, Tz 7.5 s: 7 738.0/100 000.
        let most = climate
            .sea_states()
            .iter()
            .max_by(|a, b| a.probability.total_cmp(&b.probability))
            .unwrap();
        assert_eq!((most.significant_wave_height_m, most.period_s), (1.5, 7.5));
        assert!((most.probability - 0.07738).abs() < 1e-15);
    }
}
