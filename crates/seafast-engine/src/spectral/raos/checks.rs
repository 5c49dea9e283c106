//! The cross-checks of a converted table (docs/spectral-method.md §2.4), which catch a wrongly
//! declared convention from the physics every ship obeys:
//!
//! ```text
//! long wave (k₁·L ≤ π/2, at ω₁):  r = H_j(ω₁, β)/H_raft,j(ω₁, β),
//!     heave always, surge and pitch where |cos β| ≥ 0.5, sway and roll where |sin β| ≥ 0.5;
//!     pass: Re r > 0 and |r| ∈ [0.5, 1.5] (translations) or [0.2, 5] (rotations)
//! mirror (full circle, R_t on the centre line, at R_t after step 4):
//!     |H_j(ω, 360° − β) − σ_j·H_j(ω, β)| ≤ 0.05·max|H_j|  at every frequency
//! ```
//!
//! The long-wave check catches lead/lag and time-convention errors (surge, sway, roll and
//! pitch have raft phases ±90°), heading zero and sense errors, positive directions, a trough
//! reference (heave r ≈ −1), amplitude for height (×2), degrees for radians (×57) and slope
//! normalisation (×1/k). The mirror check catches a half table mirrored without the sign
//! change of sway, roll and yaw. The caller enforces or warns (`cross_checks`).

use std::f64::consts::FRAC_PI_2;

use nalgebra::Complex;

use crate::quantities::Dimension;
use crate::spectral::raos::conventions::HeadingsProvided;
use crate::spectral::raos::rao::{Dof, Rao, raft};
use crate::spectral::raos::table::{
    CanonicalTable, MIRROR_TOLERANCE, SAME_HEADING_DEG, largest_deviation, largest_magnitudes,
};
use crate::spectral::sea::encounter::{heading_cos_sin, wave_number};

/// The largest k₁·L at which the long-wave check applies (λ₁ ≥ 4L).
pub const MAX_LONG_WAVE_NUMBER_TIMES_LENGTH: f64 = FRAC_PI_2;
/// The smallest |cos β| (surge, pitch) or |sin β| (sway, roll) at which the raft value is
/// significant enough to check.
pub const SIGNIFICANT_RAFT_COMPONENT: f64 = 0.5;
/// The band of |r| a translation passes in.
pub const TRANSLATION_RATIO_BAND: (f64, f64) = (0.5, 1.5);
/// The band of |r| a rotation passes in.
pub const ROTATION_RATIO_BAND: (f64, f64) = (0.2, 5.0);

/// The band |r| must lie in for `dof`: [`ROTATION_RATIO_BAND`] for roll, pitch and yaw,
/// [`TRANSLATION_RATIO_BAND`] for surge, sway and heave.
pub fn ratio_band(dof: Dof) -> (f64, f64) {
    if dof.is_rotation() {
        ROTATION_RATIO_BAND
    } else {
        TRANSLATION_RATIO_BAND
    }
}
/// Slack on the 0.5 of "|cos β| ≥ 0.5", so that 60° and 120° (cos = ±0.5 to rounding) are
/// treated alike.
const SIGNIFICANCE_SLACK: f64 = 1.0e-9;

/// One long-wave comparison: a DOF at a table heading at ω₁.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LongWaveCheck {
    /// The DOF.
    pub dof: Dof,
    /// The canonical heading, in deg.
    pub heading_deg: f64,
    /// ω₁, in rad/s.
    pub frequency_rad_s: f64,
    /// r = H_j/H_raft,j, dimensionless.
    pub ratio: Complex<f64>,
    /// Re r > 0 and |r| inside the DOF's band.
    pub passed: bool,
}

/// The long-wave check of a table.
#[derive(Debug, Clone, PartialEq)]
pub enum LongWaveOutcome {
    /// The lowest table frequency is too high for the raft limit (k₁·L > π/2): warning
    /// `long_wave_check_not_applicable`, add longer waves to the table.
    NotApplicable {
        /// k₁·L, dimensionless.
        wave_number_times_length: f64,
    },
    /// Every comparison made, heading by heading in ascending order, DOFs in order.
    Checked(Vec<LongWaveCheck>),
}

/// One mirror comparison: a DOF at a pair of mirror headings (a heading of 0° or 180° is its
/// own mirror), at the frequency where the deviation is largest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorCheck {
    /// The DOF.
    pub dof: Dof,
    /// The heading in [0°, 180°], in deg.
    pub heading_deg: f64,
    /// Its mirror 360° − β (0° for 0°), in deg.
    pub mirror_heading_deg: f64,
    /// The frequency of the largest deviation, in rad/s.
    pub frequency_rad_s: f64,
    /// max over ω of |H_j(360° − β) − σ_j·H_j(β)| per unit of max|H_j| over the table.
    pub ratio: f64,
    /// The deviation is at most 0.05·max|H_j|.
    pub passed: bool,
}

/// Why a table gets no mirror check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MirrorNotApplicable {
    /// A half table is mirrored by the service and obeys the rule by construction.
    HalfTable,
    /// The table's reference point is off the centre line, where the rule does not hold.
    ReferencePointOffCentreLine,
}

/// The mirror check of a table.
#[derive(Debug, Clone, PartialEq)]
pub enum MirrorOutcome {
    /// No check, and why.
    NotApplicable(MirrorNotApplicable),
    /// Every comparison made, by heading pair in ascending order, DOFs in order.
    Checked(Vec<MirrorCheck>),
}

/// Both cross-checks of a table (`ship_raos.checks`).
#[derive(Debug, Clone, PartialEq)]
pub struct CrossCheckReport {
    /// The long-wave check.
    pub long_wave: LongWaveOutcome,
    /// The mirror check.
    pub mirror: MirrorOutcome,
}

impl CrossCheckReport {
    /// Both checks of `table` for a ship of length between perpendiculars `length_pp`.
    pub fn new(table: &CanonicalTable, length_pp: Dimension) -> Self {
        Self {
            long_wave: long_wave_check(table, length_pp),
            mirror: mirror_check(table),
        }
    }

    /// The failed long-wave comparisons.
    pub fn long_wave_failures(&self) -> impl Iterator<Item = &LongWaveCheck> {
        let checks = match &self.long_wave {
            LongWaveOutcome::Checked(checks) => checks.as_slice(),
            LongWaveOutcome::NotApplicable { .. } => &[],
        };
        checks.iter().filter(|check| !check.passed)
    }

    /// The failed mirror comparisons.
    pub fn mirror_failures(&self) -> impl Iterator<Item = &MirrorCheck> {
        let checks = match &self.mirror {
            MirrorOutcome::Checked(checks) => checks.as_slice(),
            MirrorOutcome::NotApplicable(_) => &[],
        };
        checks.iter().filter(|check| !check.passed)
    }

    /// Whether every check made passed.
    pub fn passed(&self) -> bool {
        self.long_wave_failures().next().is_none() && self.mirror_failures().next().is_none()
    }
}

/// The long-wave check of the canonical table at R for a ship of length `length_pp`.
pub fn long_wave_check(table: &CanonicalTable, length_pp: Dimension) -> LongWaveOutcome {
    let gravity = table.gravity();
    let lowest = table.band().lowest_rad_s;
    let wave_number_times_length = wave_number(lowest, gravity) * length_pp.get();
    if wave_number_times_length > MAX_LONG_WAVE_NUMBER_TIMES_LENGTH {
        return LongWaveOutcome::NotApplicable {
            wave_number_times_length,
        };
    }
    let mut checks = Vec::new();
    for (heading_index, &heading_deg) in table.headings_deg().iter().enumerate() {
        let value = table.at_point(heading_index, 0);
        let expected = raft(lowest, heading_deg, gravity);
        for dof in significant_raft_dofs(heading_deg) {
            let ratio = value[dof] / expected[dof];
            let (low, high) = ratio_band(dof);
            checks.push(LongWaveCheck {
                dof,
                heading_deg,
                frequency_rad_s: lowest,
                ratio,
                passed: ratio.re > 0.0 && (low..=high).contains(&ratio.norm()),
            });
        }
    }
    LongWaveOutcome::Checked(checks)
}

/// The DOFs whose raft value at `heading_deg` is significant: heave always, surge and pitch
/// where |cos β| ≥ 0.5, sway and roll where |sin β| ≥ 0.5; yaw never (its raft value is 0).
fn significant_raft_dofs(heading_deg: f64) -> impl Iterator<Item = Dof> {
    let (cos, sin) = heading_cos_sin(heading_deg);
    let significant =
        |component: f64| component.abs() >= SIGNIFICANT_RAFT_COMPONENT - SIGNIFICANCE_SLACK;
    Dof::ALL.into_iter().filter(move |dof| match dof {
        Dof::Heave => true,
        Dof::Surge | Dof::Pitch => significant(cos),
        Dof::Sway | Dof::Roll => significant(sin),
        Dof::Yaw => false,
    })
}

/// The mirror check of the table as it stood after step 4, at its own reference point.
pub fn mirror_check(table: &CanonicalTable) -> MirrorOutcome {
    let Some(values) = table.mirror_checked_values() else {
        return MirrorOutcome::NotApplicable(
            if table.headings_provided() == HeadingsProvided::FullCircle {
                MirrorNotApplicable::ReferencePointOffCentreLine
            } else {
                MirrorNotApplicable::HalfTable
            },
        );
    };
    let frequencies = table.frequencies_rad_s();
    let headings = table.headings_deg();
    let columns: Vec<&[Rao]> = values.chunks(frequencies.len()).collect();
    let largest = largest_magnitudes(values.iter());
    let mut checks = Vec::new();
    for (index, &heading_deg) in headings.iter().enumerate() {
        if heading_deg > 180.0 {
            continue;
        }
        let mirror_heading_deg = if heading_deg == 0.0 {
            0.0
        } else {
            360.0 - heading_deg
        };
        let Some(mirror_index) = headings
            .iter()
            .position(|&other| (other - mirror_heading_deg).abs() < SAME_HEADING_DEG)
        else {
            continue;
        };
        let mirrored: Vec<Rao> = columns[index].iter().map(Rao::mirrored).collect();
        for dof in Dof::ALL {
            let (frequency, deviation) = largest_deviation(columns[mirror_index], &mirrored, dof);
            let scale = largest[dof.index()];
            checks.push(MirrorCheck {
                dof,
                heading_deg,
                mirror_heading_deg,
                frequency_rad_s: frequencies[frequency],
                ratio: if scale > 0.0 { deviation / scale } else { 0.0 },
                passed: deviation <= MIRROR_TOLERANCE * scale,
            });
        }
    }
    MirrorOutcome::Checked(checks)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use crate::quantities::Gravity;
    use crate::spectral::raos::conventions::{
        AngleUnit, CrossChecks, HeadingRotation, HeadingZero, HeadingsProvided, HeavePositive,
        OutsideRange, Per, PhaseReferenceEvent, PhaseSense, PositiveDirections, RotationPer,
        TableConventions, ValueFormat,
    };
    use crate::spectral::raos::fixtures::{
        largest_deviation_from_raft, raft_table, tabulated_heading,
    };
    use crate::spectral::raos::table::{SupplierTable, TabulatedDof};
    use approx::assert_abs_diff_eq;

    /// ω₁ = 0.2 rad/s: k₁ = 0.04/9.81 = 0.00407747, k₁·L = 0.408 for L = 100 m (≤ π/2).
    const FREQUENCIES: [f64; 5] = [0.2, 0.4, 0.5, 0.8, 1.2];

    fn length() -> Dimension {
        Dimension::new(100.0).unwrap()
    }

    fn every_30_deg() -> Vec<f64> {
        (0..12).map(|step| 30.0 * f64::from(step)).collect()
    }

    /// The raft table in the canonical conventions, every 30°.
    fn canonical_raft_table() -> SupplierTable {
        raft_table(
            TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce),
            &FREQUENCIES,
            &every_30_deg(),
            0.0,
            Gravity::STANDARD,
        )
    }

    fn convert(supplier: &SupplierTable) -> CanonicalTable {
        CanonicalTable::new(supplier, ShipPoint::origin(), 0.0, Gravity::STANDARD).unwrap()
    }

    /// A from-angle supplier: zero head seas, clockwise, amplitude and lag phase in deg,
    /// rotations in deg per unit amplitude.
    fn supplier_conventions() -> TableConventions {
        TableConventions {
            heading_zero: HeadingZero::HeadSeas,
            heading_positive_rotation: HeadingRotation::ClockwiseFromAbove,
            value_format: ValueFormat::AmplitudePhase {
                phase_sense: PhaseSense::Lag,
                phase_unit: AngleUnit::Deg,
            },
            rotation_unit: AngleUnit::Deg,
            ..TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce)
        }
    }

    /// The checks of the raft table written in `written` but declared as `written` changed by
    /// `misdeclare` (the beam-sea echo restated in the declared conventions, as a supplier
    /// who believes them would).
    fn misread(
        written: TableConventions,
        misdeclare: impl FnOnce(&mut TableConventions),
    ) -> CrossCheckReport {
        let mut supplier = raft_table(
            written,
            &FREQUENCIES,
            &every_30_deg(),
            0.0,
            Gravity::STANDARD,
        );
        misdeclare(&mut supplier.conventions);
        supplier.heading_of_beam_sea_from_starboard =
            tabulated_heading(&supplier.conventions, 90.0);
        CrossCheckReport::new(&convert(&supplier), length())
    }

    /// The ratio of the long-wave check of `dof` at `heading_deg`, which must have failed.
    fn failed_ratio(report: &CrossCheckReport, dof: Dof, heading_deg: f64) -> Complex<f64> {
        report
            .long_wave_failures()
            .find(|check| check.dof == dof && check.heading_deg == heading_deg)
            .unwrap_or_else(|| panic!("{dof} at {heading_deg}° passed"))
            .ratio
    }

    fn assert_ratio(ratio: Complex<f64>, re: f64, im: f64) {
        assert_abs_diff_eq!(ratio.re, re, epsilon = 1e-9);
        assert_abs_diff_eq!(ratio.im, im, epsilon = 1e-9);
    }

    /// T6: the long-wave table of a lag-phase supplier with rotations per wave slope, zero
    /// following, counter-clockwise, amplitudes |cos β|, |sin β| or 1 in deg.
    fn long_wave_table() -> SupplierTable {
        // The phases of T6, lag, in deg: surge +90 where cos β > 0 (astern) and −90 where
        // cos β < 0 (ahead); pitch the other way; sway and roll +90 where sin β > 0 (from
        // starboard) and −90 where sin β < 0 (from port); heave 0.
        let headings = every_30_deg();
        let side = |component: f64| component.signum() * 90.0 * f64::from(component.abs() > 1e-12);
        let row = |value: &dyn Fn(f64) -> f64| -> Vec<Vec<f64>> {
            headings
                .iter()
                .map(|&heading| vec![value(heading.to_radians()); 5])
                .collect()
        };
        let amplitude_phase = |amplitude: &dyn Fn(f64) -> f64, phase: &dyn Fn(f64) -> f64| {
            TabulatedDof::AmplitudePhase {
                amplitude: row(amplitude),
                phase: row(phase),
            }
        };
        SupplierTable {
            conventions: TableConventions {
                value_format: ValueFormat::AmplitudePhase {
                    phase_sense: PhaseSense::Lag,
                    phase_unit: AngleUnit::Deg,
                },
                rotation_per: RotationPer::WaveSlope,
                ..TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce)
            },
            heading_of_beam_sea_from_starboard: 90.0,
            frequencies: FREQUENCIES.to_vec(),
            headings: headings.clone(),
            values: [
                amplitude_phase(&|b| b.cos().abs(), &|b| side(b.cos())),
                amplitude_phase(&|b| b.sin().abs(), &|b| side(b.sin())),
                amplitude_phase(&|_| 1.0, &|_| 0.0),
                amplitude_phase(&|b| b.sin().abs(), &|b| side(b.sin())),
                amplitude_phase(&|b| b.cos().abs(), &|b| -side(b.cos())),
                amplitude_phase(&|_| 0.0, &|_| 0.0),
            ],
            motion_reference_point_m: ShipPoint::origin(),
            phase_origin_m: ShipPoint::origin(),
            speed_knots: 0.0,
        }
    }

    #[test]
    fn the_long_wave_table_of_t6_is_the_raft_and_read_as_lead_fails_on_pitch() {
        let supplier = long_wave_table();
        let table = convert(&supplier);
        assert!(largest_deviation_from_raft(&table) < 1e-15);
        let report = CrossCheckReport::new(&table, length());
        assert!(report.passed());
        // Heave at every heading; surge and pitch at all but 90° and 270° (60°, 120°, 240°
        // and 300° with |cos β| = 0.5 to rounding); sway and roll at all but 0° and 180°:
        // 12 + 2·10 + 2·10 = 52 checks.
        let LongWaveOutcome::Checked(checks) = &report.long_wave else {
            panic!("the long-wave check applies at k₁·L = 0.408")
        };
        assert_eq!(checks.len(), 52);
        // Read as lead, head-sea pitch is +ik instead of −ik: r = −1.
        let mut as_lead = supplier;
        as_lead.conventions.value_format = ValueFormat::AmplitudePhase {
            phase_sense: PhaseSense::Lead,
            phase_unit: AngleUnit::Deg,
        };
        let report = CrossCheckReport::new(&convert(&as_lead), length());
        assert_ratio(failed_ratio(&report, Dof::Pitch, 180.0), -1.0, 0.0);
    }

    #[test]
    fn a_lag_table_read_as_lead_is_caught() {
        // Conjugated: surge in following seas +i instead of −i, r = −1.
        assert!(misread(supplier_conventions(), |_| {}).passed());
        let report = misread(supplier_conventions(), |declared| {
            declared.value_format = ValueFormat::AmplitudePhase {
                phase_sense: PhaseSense::Lead,
                phase_unit: AngleUnit::Deg,
            }
        });
        assert_ratio(failed_ratio(&report, Dof::Surge, 0.0), -1.0, 0.0);
    }

    #[test]
    fn a_wrong_heading_zero_is_caught() {
        // Zero head seas declared as following: every heading is read 180° off, so surge
        // and pitch change sign, r = −1.
        let report = misread(supplier_conventions(), |declared| {
            declared.heading_zero = HeadingZero::FollowingSeas
        });
        assert_ratio(failed_ratio(&report, Dof::Surge, 30.0), -1.0, 0.0);
        assert_ratio(failed_ratio(&report, Dof::Pitch, 150.0), -1.0, 0.0);
    }

    #[test]
    fn a_wrong_heading_sense_is_caught() {
        // Clockwise declared counter-clockwise: h = 180° − β is read as 180° + h = 360° − β,
        // so sway and roll change sign, r = −1; surge and pitch are unaffected.
        let report = misread(supplier_conventions(), |declared| {
            declared.heading_positive_rotation = HeadingRotation::CounterclockwiseFromAbove;
        });
        assert_ratio(failed_ratio(&report, Dof::Sway, 90.0), -1.0, 0.0);
        assert_ratio(failed_ratio(&report, Dof::Roll, 240.0), -1.0, 0.0);
        assert!(
            report
                .long_wave_failures()
                .all(|check| matches!(check.dof, Dof::Sway | Dof::Roll))
        );
    }

    #[test]
    fn a_wrong_positive_direction_is_caught() {
        // Heave written positive down, declared up: r = −1 at every heading.
        let written = TableConventions {
            positive_directions: PositiveDirections {
                heave: HeavePositive::Down,
                ..PositiveDirections::CANONICAL
            },
            ..supplier_conventions()
        };
        let report = misread(written, |declared| {
            declared.positive_directions = PositiveDirections::CANONICAL
        });
        assert_eq!(report.long_wave_failures().count(), 12);
        assert_ratio(failed_ratio(&report, Dof::Heave, 270.0), -1.0, 0.0);
    }

    #[test]
    fn a_trough_reference_declared_as_crest_is_caught() {
        // Every value the other sign: heave r = −1 (and the others too).
        let written = TableConventions {
            phase_reference_event: PhaseReferenceEvent::Trough,
            ..supplier_conventions()
        };
        let report = misread(written, |declared| {
            declared.phase_reference_event = PhaseReferenceEvent::Crest
        });
        assert_ratio(failed_ratio(&report, Dof::Heave, 0.0), -1.0, 0.0);
    }

    #[test]
    fn an_amplitude_table_declared_per_wave_height_is_caught() {
        // Declared per height, every value is doubled: heave r = 2 > 1.5. (The converse, a
        // per-height table declared per amplitude, gives r = 0.5, the edge of the band,
        // which passes: the check catches amplitude/height only where it doubles.)
        let report = misread(supplier_conventions(), |declared| {
            declared.per = Per::WaveHeight
        });
        assert_ratio(failed_ratio(&report, Dof::Heave, 90.0), 2.0, 0.0);
        let written_per_height = TableConventions {
            per: Per::WaveHeight,
            ..supplier_conventions()
        };
        let converse = misread(written_per_height, |declared| {
            declared.per = Per::WaveAmplitude
        });
        assert!(converse.passed());
    }

    #[test]
    fn degrees_declared_as_radians_are_caught() {
        // Rotations in deg read as rad: ×180/π = 57.3 > 5.
        let report = misread(supplier_conventions(), |declared| {
            declared.rotation_unit = AngleUnit::Rad
        });
        assert_ratio(
            failed_ratio(&report, Dof::Roll, 90.0),
            180.0 / std::f64::consts::PI,
            0.0,
        );
        assert_ratio(
            failed_ratio(&report, Dof::Pitch, 0.0),
            180.0 / std::f64::consts::PI,
            0.0,
        );
    }

    #[test]
    fn rotations_per_amplitude_declared_per_slope_are_caught() {
        // Read per slope, every rotation is multiplied by k₁ = 0.04/9.81: |r| = 0.00408 < 0.2.
        let report = misread(supplier_conventions(), |declared| {
            declared.rotation_per = RotationPer::WaveSlope
        });
        assert_ratio(failed_ratio(&report, Dof::Roll, 270.0), 0.04 / 9.81, 0.0);
    }

    #[test]
    fn the_long_wave_check_needs_waves_four_ship_lengths_long() {
        // L = 400 m, ω₁ = 0.2: k₁·L = 0.04/9.81·400 = 1.63 > π/2.
        let table = convert(&raft_table(
            supplier_conventions(),
            &FREQUENCIES,
            &every_30_deg(),
            0.0,
            Gravity::STANDARD,
        ));
        let outcome = long_wave_check(&table, Dimension::new(400.0).unwrap());
        let LongWaveOutcome::NotApplicable {
            wave_number_times_length,
        } = outcome
        else {
            panic!("not applicable expected")
        };
        assert_abs_diff_eq!(
            wave_number_times_length,
            0.04 / 9.81 * 400.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn a_half_table_mirrored_without_sign_changes_is_caught() {
        // A full-circle raft table whose port half was copied from the starboard half with
        // sway, roll and yaw unchanged: at (90°, 270°) sway is −i at both, the deviation
        // |−i − (−1)(−i)| = 2 per unit of max|H2| = 1.
        let mut supplier = canonical_raft_table();
        assert!(CrossCheckReport::new(&convert(&supplier), length()).passed());
        for dof in [Dof::Sway, Dof::Roll, Dof::Yaw] {
            if let TabulatedDof::RealImaginary { re, im } = &mut supplier.values[dof.index()] {
                for port in 7..12 {
                    re[port] = re[12 - port].clone();
                    im[port] = im[12 - port].clone();
                }
            }
        }
        let report = CrossCheckReport::new(&convert(&supplier), length());
        let failures: Vec<&MirrorCheck> = report.mirror_failures().collect();
        assert_eq!(
            failures.len(),
            10,
            "sway and roll at the 5 pairs 30/330 … 150/210"
        );
        let beam = failures
            .iter()
            .find(|check| check.dof == Dof::Sway && check.heading_deg == 90.0)
            .unwrap();
        assert_eq!(beam.mirror_heading_deg, 270.0);
        assert_abs_diff_eq!(beam.ratio, 2.0, epsilon = 1e-12);
    }

    #[test]
    fn the_mirror_check_allows_five_percent_of_the_largest_value() {
        // Port-beam sway scaled by 1.04: deviation 0.04 of max|H2| = 1.04 → 0.0385 passes;
        // by 1.12: 0.12/1.12 = 0.107 fails.
        let scaled = |factor: f64| {
            let mut supplier = canonical_raft_table();
            if let TabulatedDof::RealImaginary { im, .. } = &mut supplier.values[1] {
                im[9].iter_mut().for_each(|value| *value *= factor);
            }
            mirror_check(&convert(&supplier))
        };
        let MirrorOutcome::Checked(checks) = scaled(1.04) else {
            panic!("a full circle on the centre line is checked")
        };
        assert!(checks.iter().all(|check| check.passed));
        let sway = checks
            .iter()
            .find(|check| check.dof == Dof::Sway && check.heading_deg == 90.0)
            .unwrap();
        assert_abs_diff_eq!(sway.ratio, 0.04 / 1.04, epsilon = 1e-12);
        let MirrorOutcome::Checked(checks) = scaled(1.12) else {
            panic!("a full circle on the centre line is checked")
        };
        assert_eq!(checks.iter().filter(|check| !check.passed).count(), 1);
    }

    #[test]
    fn the_mirror_check_skips_half_tables_and_off_centre_references() {
        let half = raft_table(
            TableConventions {
                headings_provided: HeadingsProvided::StarboardHalf,
                ..supplier_conventions()
            },
            &FREQUENCIES,
            &every_30_deg(),
            0.0,
            Gravity::STANDARD,
        );
        assert_eq!(
            mirror_check(&convert(&half)),
            MirrorOutcome::NotApplicable(MirrorNotApplicable::HalfTable)
        );
        let mut off_centre = raft_table(
            supplier_conventions(),
            &FREQUENCIES,
            &every_30_deg(),
            0.0,
            Gravity::STANDARD,
        );
        off_centre.motion_reference_point_m.y = 0.01;
        off_centre.phase_origin_m.y = 0.01;
        assert_eq!(
            mirror_check(&convert(&off_centre)),
            MirrorOutcome::NotApplicable(MirrorNotApplicable::ReferencePointOffCentreLine)
        );
    }
}
