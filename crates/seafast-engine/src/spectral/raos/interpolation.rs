//! The canonical table between and outside its points (docs/spectral-method.md §2.3 steps 7
//! and 8): complex-linear in ω between neighbouring table frequencies, then complex-linear in
//! β between the two neighbouring table headings on the circle; outside `[ω₁, ω_n]`
//!
//! ```text
//! zero    H = 0
//! raft    below ω₁: H = H_raft(ω) + (ω/ω₁)²·(H(ω₁) − H_raft(ω₁));  above ω_n: H = 0
//! reject  the caller refuses a sea state with more than 0.1 % of its m0 outside; the rest 0
//! ```

use crate::spectral::raos::conventions::OutsideRange;
use crate::spectral::raos::rao::{Rao, raft};
use crate::spectral::raos::table::CanonicalTable;

/// The band `[ω₁, ω_n]` of a table's frequencies, in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyBand {
    /// ω₁, the lowest table frequency, in rad/s.
    pub lowest_rad_s: f64,
    /// ω_n, the highest table frequency, in rad/s.
    pub highest_rad_s: f64,
}

impl FrequencyBand {
    /// Whether `omega_rad_s` (rad/s) lies in the band, ends included.
    pub fn contains(&self, omega_rad_s: f64) -> bool {
        (self.lowest_rad_s..=self.highest_rad_s).contains(&omega_rad_s)
    }
}

/// Two neighbouring table indices and the weight of the second, in [0, 1].
#[derive(Debug, Clone, Copy)]
struct Bracket {
    lower: usize,
    upper: usize,
    weight: f64,
}

impl CanonicalTable {
    /// The band `[ω₁, ω_n]` of the table, in rad/s.
    pub fn band(&self) -> FrequencyBand {
        let frequencies = self.frequencies_rad_s();
        FrequencyBand {
            lowest_rad_s: frequencies[0],
            highest_rad_s: frequencies[frequencies.len() - 1],
        }
    }

    /// The canonical RAO at wave frequency `omega_rad_s` (rad/s) and heading `heading_deg`
    /// (deg, any angle), interpolated inside the band and by the table's outside-range
    /// policy outside it.
    pub fn rao(&self, omega_rad_s: f64, heading_deg: f64) -> Rao {
        let band = self.band();
        // NaN falls below the band rather than into an index.
        if omega_rad_s.is_nan() || omega_rad_s < band.lowest_rad_s {
            match self.outside_range() {
                OutsideRange::Zero | OutsideRange::Reject => Rao::ZERO,
                OutsideRange::Raft => {
                    let gravity = self.gravity();
                    let lowest = band.lowest_rad_s;
                    let scale = (omega_rad_s / lowest).powi(2);
                    raft(omega_rad_s, heading_deg, gravity)
                        + (self.interpolate(0, heading_deg) - raft(lowest, heading_deg, gravity))
                            * scale
                }
            }
        } else if omega_rad_s > band.highest_rad_s {
            Rao::ZERO
        } else {
            let bracket = frequency_bracket(self.frequencies_rad_s(), omega_rad_s);
            self.interpolate(bracket.lower, heading_deg) * (1.0 - bracket.weight)
                + self.interpolate(bracket.upper, heading_deg) * bracket.weight
        }
    }

    /// The RAO at table frequency `frequency_index`, interpolated in heading on the circle.
    fn interpolate(&self, frequency_index: usize, heading_deg: f64) -> Rao {
        let bracket = heading_bracket(self.headings_deg(), heading_deg);
        self.at_point(bracket.lower, frequency_index) * (1.0 - bracket.weight)
            + self.at_point(bracket.upper, frequency_index) * bracket.weight
    }
}

/// The neighbours of ω (inside the band) among ascending frequencies.
fn frequency_bracket(frequencies: &[f64], omega: f64) -> Bracket {
    let last = frequencies.len() - 1;
    let upper = frequencies
        .partition_point(|&frequency| frequency <= omega)
        .clamp(1, last);
    let lower = upper - 1;
    let weight = (omega - frequencies[lower]) / (frequencies[upper] - frequencies[lower]);
    Bracket {
        lower,
        upper,
        weight: weight.clamp(0.0, 1.0),
    }
}

/// The neighbours of β among ascending headings in [0°, 360°), around the circle: past the
/// last heading the next one is the first plus 360°.
fn heading_bracket(headings: &[f64], heading_deg: f64) -> Bracket {
    let count = headings.len();
    let heading = heading_deg.rem_euclid(360.0);
    let after = headings.partition_point(|&tabulated| tabulated <= heading);
    let (lower, lower_deg) = match after {
        0 => (count - 1, headings[count - 1] - 360.0),
        _ => (after - 1, headings[after - 1]),
    };
    let (upper, upper_deg) = match after {
        _ if after == count => (0, headings[0] + 360.0),
        _ => (after, headings[after]),
    };
    let span = upper_deg - lower_deg;
    let weight = if span > 0.0 {
        (heading - lower_deg) / span
    } else {
        0.0
    };
    Bracket {
        lower,
        upper,
        weight,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use crate::quantities::Gravity;
    use crate::spectral::raos::closed_form::{
        ClosedFormParticulars, ClosedFormRaos, RollPeriodInput,
    };
    use crate::spectral::raos::conventions::{CrossChecks, TableConventions};
    use crate::spectral::raos::fixtures::{TableLayout, encode_table};
    use crate::spectral::raos::rao::{Dof, ShipRaos};
    use approx::assert_abs_diff_eq;
    use nalgebra::Complex;

    const FREQUENCIES: [f64; 5] = [0.2, 0.4, 0.5, 0.8, 1.2];

    /// A canonical table every 30° whose heave at (heading index h, frequency index f) is
    /// f + h·i, so that interpolated values can be read off by hand.
    fn indexed_table(outside_range: OutsideRange) -> CanonicalTable {
        let supplier = encode_table(
            TableConventions::canonical(outside_range, CrossChecks::Enforce),
            &TableLayout {
                frequencies_rad_s: FREQUENCIES.to_vec(),
                headings_deg: (0..12).map(|step| 30.0 * f64::from(step)).collect(),
                table_reference_m: ShipPoint::origin(),
                phase_origin_m: ShipPoint::origin(),
                speed_knots: 0.0,
            },
            ShipPoint::origin(),
            Gravity::STANDARD,
            |heading, frequency| {
                let mut rao = Rao::ZERO;
                rao[Dof::Heave] = Complex::new(frequency as f64, heading as f64);
                rao
            },
        );
        CanonicalTable::new(&supplier, ShipPoint::origin(), 0.0, Gravity::STANDARD).unwrap()
    }

    fn heave(table: &CanonicalTable, omega: f64, heading_deg: f64) -> Complex<f64> {
        table.rao(omega, heading_deg)[Dof::Heave]
    }

    #[test]
    fn table_points_are_reproduced_and_between_them_the_rao_is_linear() {
        let table = indexed_table(OutsideRange::Zero);
        assert_eq!(heave(&table, 0.5, 60.0), Complex::new(2.0, 2.0));
        assert_eq!(heave(&table, 1.2, 330.0), Complex::new(4.0, 11.0));
        // ω = 0.45 halfway between 0.4 (f = 1) and 0.5 (f = 2); β = 45° halfway between
        // 30° (h = 1) and 60° (h = 2): 1.5 + 1.5i. ω = 0.3 halfway between 0.2 (f = 0) and
        // 0.4 (f = 1), β = 40° a third of the way from 30° to 60°: 0.5 + (1 + 1/3)i.
        let middle = heave(&table, 0.45, 45.0);
        assert_abs_diff_eq!(middle.re, 1.5, epsilon = 1e-12);
        assert_abs_diff_eq!(middle.im, 1.5, epsilon = 1e-12);
        let third = heave(&table, 0.3, 40.0);
        assert_abs_diff_eq!(third.re, 0.5, epsilon = 1e-12);
        assert_abs_diff_eq!(third.im, 4.0 / 3.0, epsilon = 1e-12);
    }

    #[test]
    fn headings_interpolate_across_north() {
        // 345° (and −15°) is halfway between 330° (h = 11) and 360° = 0° (h = 0): 5.5i.
        let table = indexed_table(OutsideRange::Zero);
        for heading in [345.0, -15.0, 705.0] {
            let value = heave(&table, 0.2, heading);
            assert_abs_diff_eq!(value.im, 5.5, epsilon = 1e-12);
        }
        // Just below 360° is next to 0° itself.
        assert_abs_diff_eq!(heave(&table, 0.2, -1e-13).im, 0.0, epsilon = 1e-9);
    }

    #[test]
    fn outside_the_band_zero_and_reject_give_nothing() {
        for policy in [OutsideRange::Zero, OutsideRange::Reject] {
            let table = indexed_table(policy);
            assert_eq!(table.rao(0.1, 30.0), Rao::ZERO);
            assert_eq!(table.rao(1.3, 30.0), Rao::ZERO);
            assert_eq!(table.rao(0.0, 30.0), Rao::ZERO);
        }
        let band = indexed_table(OutsideRange::Zero).band();
        assert_eq!(
            band,
            FrequencyBand {
                lowest_rad_s: 0.2,
                highest_rad_s: 1.2
            }
        );
        assert!(band.contains(0.2) && band.contains(1.2) && !band.contains(1.2000001));
    }

    #[test]
    fn below_the_band_the_raft_policy_blends_into_the_table() {
        // H = H_raft(ω) + (ω/ω₁)²·(H(ω₁) − H_raft(ω₁)): at ω₁ the table itself, at ω = 0.1
        // (a quarter of the difference) raft(0.1) + ¼·(table(0.2) − raft(0.2)), at 0 the
        // raft; above ω_n nothing.
        let table = indexed_table(OutsideRange::Raft);
        let gravity = Gravity::STANDARD;
        assert_eq!(heave(&table, 0.2, 90.0), Complex::new(0.0, 3.0));
        let at_lowest = table.rao(0.2, 90.0);
        let expected = raft(0.1, 90.0, gravity) + (at_lowest - raft(0.2, 90.0, gravity)) * 0.25;
        let actual = table.rao(0.1, 90.0);
        for dof in Dof::ALL {
            assert_abs_diff_eq!(actual[dof].re, expected[dof].re, epsilon = 1e-15);
            assert_abs_diff_eq!(actual[dof].im, expected[dof].im, epsilon = 1e-15);
        }
        // Heave: raft 1, table 3i at ω₁: 1 + ¼·(3i − 1) = 0.75 + 0.75i.
        assert_abs_diff_eq!(actual[Dof::Heave].re, 0.75, epsilon = 1e-15);
        assert_abs_diff_eq!(actual[Dof::Heave].im, 0.75, epsilon = 1e-15);
        assert_eq!(table.rao(0.0, 90.0), raft(0.0, 90.0, gravity));
        assert_eq!(table.rao(2.0, 90.0), Rao::ZERO);
    }

    #[test]
    fn non_finite_queries_do_not_panic() {
        for policy in [OutsideRange::Zero, OutsideRange::Raft] {
            let table = indexed_table(policy);
            let _ = table.rao(f64::NAN, 30.0);
            let _ = table.rao(0.5, f64::NAN);
            let _ = table.rao(f64::INFINITY, f64::NEG_INFINITY);
        }
    }

    #[test]
    fn ship_raos_ask_whichever_source_there_is() {
        let table = indexed_table(OutsideRange::Zero);
        let from_table = ShipRaos::Table(table.clone());
        assert_eq!(from_table.rao(0.45, 45.0, 99.0), table.rao(0.45, 45.0));
        assert_eq!(from_table.table_band(), Some(table.band()));
        let closed_form = ClosedFormRaos::new(
            &ClosedFormParticulars {
                length_pp_m: 100.0,
                breadth_m: 20.0,
                draught_m: 6.0,
                block_coefficient: 0.7,
                roll_period: RollPeriodInput::Given {
                    roll_period_s: 12.0,
                },
                roll_damping_ratio: 0.1,
            },
            Gravity::STANDARD,
        )
        .unwrap();
        let from_closed_form = ShipRaos::ClosedForm(closed_form);
        assert_eq!(
            from_closed_form.rao(0.6, 150.0, 5.0),
            closed_form.rao(0.6, 150.0, 5.0)
        );
        assert_ne!(
            from_closed_form.rao(0.6, 150.0, 5.0),
            from_closed_form.rao(0.6, 150.0, 0.0)
        );
        assert_eq!(from_closed_form.table_band(), None);
    }
}
