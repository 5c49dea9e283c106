//! The declared conventions of a supplier's RAO table (docs/spectral-method.md §2.2), each a
//! closed vocabulary with no default, and what each means for the conversion to canonical:
//!
//! ```text
//! heading      β = (β₀ + s·h_deg) mod 360°,  β₀ = 0, 180, 90, 270 (following, head, from
//!              starboard, from port),  s = +1 counter-clockwise, −1 clockwise from above
//! value        h = A·e^{+iφ} (lead), A·e^{−iφ} (lag);  h = X (e^{+iωt}), X* (e^{−iωt})
//! trough       h ← −h
//! per          wave height: h ← 2h (translations; rotations too unless per wave slope)
//! rotations    deg: h ← h·π/180;  per wave slope k·a: h ← k·h
//! positive     a non-canonical direction: h ← −h
//! kind         velocity: h ← h/(iω_e);  acceleration: h ← −h/ω_e²
//! frequency    ω = v, 2π·v, 2π/v (rad/s, Hz, period in s)
//! ```

use std::f64::consts::TAU;

use nalgebra::Complex;

use crate::spectral::raos::rao::Dof;

/// Where a table's heading 0 points (`heading_zero`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeadingZero {
    /// 0 = following seas (waves travel forward): canonical β₀ = 0°.
    FollowingSeas,
    /// 0 = head seas (waves come from ahead): β₀ = 180°.
    HeadSeas,
    /// 0 = waves from the starboard beam (travelling to port): β₀ = 90°.
    FromStarboard,
    /// 0 = waves from the port beam (travelling to starboard): β₀ = 270°.
    FromPort,
}

impl HeadingZero {
    /// The canonical heading β₀ of the table's zero, in deg.
    pub fn canonical_deg(self) -> f64 {
        match self {
            HeadingZero::FollowingSeas => 0.0,
            HeadingZero::HeadSeas => 180.0,
            HeadingZero::FromStarboard => 90.0,
            HeadingZero::FromPort => 270.0,
        }
    }
}

/// The sense in which a table's headings increase (`heading_positive_rotation`). A "from"
/// angle and a "to" angle rotate together, so one rule serves both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeadingRotation {
    /// Counter-clockwise seen from above, as the canonical heading: s = +1.
    CounterclockwiseFromAbove,
    /// Clockwise seen from above: s = −1.
    ClockwiseFromAbove,
}

impl HeadingRotation {
    /// The sense s, ±1.
    pub fn sign(self) -> f64 {
        match self {
            HeadingRotation::CounterclockwiseFromAbove => 1.0,
            HeadingRotation::ClockwiseFromAbove => -1.0,
        }
    }
}

/// The unit of an angle (`heading_unit`, `phase_unit`, `rotation_unit`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AngleUnit {
    /// Degrees.
    Deg,
    /// Radians.
    Rad,
}

impl AngleUnit {
    /// `value` in this unit, in rad.
    pub fn to_radians(self, value: f64) -> f64 {
        match self {
            AngleUnit::Deg => value.to_radians(),
            AngleUnit::Rad => value,
        }
    }

    /// `value` in this unit, in deg.
    pub fn to_degrees(self, value: f64) -> f64 {
        match self {
            AngleUnit::Deg => value,
            AngleUnit::Rad => value.to_degrees(),
        }
    }
}

/// Which headings a table covers (`headings_provided`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeadingsProvided {
    /// Every heading it needs around the circle; checked for the mirror rule.
    FullCircle,
    /// β ∈ [0°, 180°] (waves travelling to port), both ends present; mirrored to port.
    StarboardHalf,
    /// β ∈ [180°, 360°] (waves travelling to starboard), both ends present; mirrored.
    PortHalf,
}

/// How a phase is read (`phase_sense`, amplitude and phase tables only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PhaseSense {
    /// The phase leads the crest, the argument of an `e^{+iωt}` phasor: `h = A·e^{+iφ}`.
    Lead,
    /// The phase lags the crest, the argument of an `e^{−iωt}` phasor: `h = A·e^{−iφ}`.
    Lag,
}

/// The time dependence of a table's complex values (`time_dependence`, real and imaginary
/// tables only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TimeDependence {
    /// `x(t) = Re{X·e^{+iωt}}`, the canonical sense: `h = X`.
    ExpPlusIOmegaT,
    /// `x(t) = Re{X·e^{−iωt}}` (WAMIT, Capytaine): `h = X*`.
    ExpMinusIOmegaT,
}

/// How a table writes its values (`value_format`), with the conventions that only that
/// format has: a phase's sense and unit, or a complex value's time dependence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ValueFormat {
    /// Per DOF `{amplitude, phase}` arrays.
    AmplitudePhase {
        /// How the phase is read.
        phase_sense: PhaseSense,
        /// The unit of the phase.
        phase_unit: AngleUnit,
    },
    /// Per DOF `{re, im}` arrays.
    RealImaginary {
        /// The phasor's time dependence.
        time_dependence: TimeDependence,
    },
}

impl ValueFormat {
    /// The complex value `h` in the canonical time sense from the two tabulated numbers:
    /// amplitude and phase, or real and imaginary parts.
    pub fn complex_value(self, first: f64, second: f64) -> Complex<f64> {
        match self {
            ValueFormat::AmplitudePhase {
                phase_sense,
                phase_unit,
            } => {
                let phase = phase_unit.to_radians(second);
                match phase_sense {
                    PhaseSense::Lead => Complex::from_polar(first, phase),
                    PhaseSense::Lag => Complex::from_polar(first, -phase),
                }
            }
            ValueFormat::RealImaginary { time_dependence } => {
                let value = Complex::new(first, second);
                match time_dependence {
                    TimeDependence::ExpPlusIOmegaT => value,
                    TimeDependence::ExpMinusIOmegaT => value.conj(),
                }
            }
        }
    }
}

/// The wave event the phases are measured from (`phase_reference_event`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PhaseReferenceEvent {
    /// The crest passing the phase origin, as canonical.
    Crest,
    /// The trough: the values are of the opposite sign, `h ← −h`.
    Trough,
}

impl PhaseReferenceEvent {
    /// The factor that refers a value to the crest, ±1.
    pub fn sign(self) -> f64 {
        match self {
            PhaseReferenceEvent::Crest => 1.0,
            PhaseReferenceEvent::Trough => -1.0,
        }
    }
}

/// The positive surge of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SurgePositive {
    /// Forward (canonical).
    Forward,
    /// Aft.
    Aft,
}

/// The positive sway of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SwayPositive {
    /// To port (canonical).
    Port,
    /// To starboard.
    Starboard,
}

/// The positive heave of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeavePositive {
    /// Up (canonical).
    Up,
    /// Down.
    Down,
}

/// The positive roll of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RollPositive {
    /// Starboard side down (canonical, right-handed about +x).
    StarboardDown,
    /// Port side down.
    PortDown,
}

/// The positive pitch of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PitchPositive {
    /// Bow down (canonical, right-handed about +y).
    BowDown,
    /// Bow up.
    BowUp,
}

/// The positive yaw of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum YawPositive {
    /// Bow to port (canonical, right-handed about +z).
    BowToPort,
    /// Bow to starboard.
    BowToStarboard,
}

/// The positive direction of each of the six motions of a table (`positive_directions`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PositiveDirections {
    /// Positive surge.
    pub surge: SurgePositive,
    /// Positive sway.
    pub sway: SwayPositive,
    /// Positive heave.
    pub heave: HeavePositive,
    /// Positive roll.
    pub roll: RollPositive,
    /// Positive pitch.
    pub pitch: PitchPositive,
    /// Positive yaw.
    pub yaw: YawPositive,
}

impl PositiveDirections {
    /// The canonical directions of docs/spectral-method.md §2.1.
    pub const CANONICAL: PositiveDirections = PositiveDirections {
        surge: SurgePositive::Forward,
        sway: SwayPositive::Port,
        heave: HeavePositive::Up,
        roll: RollPositive::StarboardDown,
        pitch: PitchPositive::BowDown,
        yaw: YawPositive::BowToPort,
    };

    /// Whether the table's positive direction of `dof` is the canonical one.
    pub fn is_canonical(&self, dof: Dof) -> bool {
        match dof {
            Dof::Surge => self.surge == SurgePositive::Forward,
            Dof::Sway => self.sway == SwayPositive::Port,
            Dof::Heave => self.heave == HeavePositive::Up,
            Dof::Roll => self.roll == RollPositive::StarboardDown,
            Dof::Pitch => self.pitch == PitchPositive::BowDown,
            Dof::Yaw => self.yaw == YawPositive::BowToPort,
        }
    }

    /// The factor that turns the table's `dof` into the canonical one, ±1.
    pub fn sign(&self, dof: Dof) -> f64 {
        if self.is_canonical(dof) { 1.0 } else { -1.0 }
    }
}

/// What a table's rotations are per (`rotation_per`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RotationPer {
    /// Per unit wave amplitude, as canonical (rad/m once in rad).
    WaveAmplitude,
    /// Per unit maximum wave slope k·a: `h ← k·h`.
    WaveSlope,
}

/// What a table's values are per (`per`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Per {
    /// Per unit wave amplitude, as canonical (also a table of double amplitudes per unit
    /// wave height).
    WaveAmplitude,
    /// Per unit wave height (twice the amplitude): `h ← 2h`, rotations included unless they
    /// are per wave slope.
    WaveHeight,
}

impl Per {
    /// The factor that refers a tabulated value of `dof` to a unit wave amplitude, given what
    /// the table's rotations are per.
    pub fn factor(self, dof: Dof, rotation_per: RotationPer) -> f64 {
        match self {
            Per::WaveAmplitude => 1.0,
            Per::WaveHeight if dof.is_rotation() && rotation_per == RotationPer::WaveSlope => 1.0,
            Per::WaveHeight => 2.0,
        }
    }
}

/// The unit of a table's lengths (`length_unit`): metres is the only one there is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LengthUnit {
    /// Metres.
    M,
}

/// What a table's frequency axis holds (`frequency_axis`). There is none for encounter
/// frequency: such a table cannot be inverted in following seas (§5) and is refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FrequencyAxis {
    /// Wave (earth-fixed) angular frequency, in rad/s.
    WaveFrequencyRadS,
    /// Wave frequency, in Hz.
    WaveFrequencyHz,
    /// Wave period, in s.
    WavePeriodS,
}

impl FrequencyAxis {
    /// The wave angular frequency ω, in rad/s, of an axis value `value`.
    pub fn to_rad_s(self, value: f64) -> f64 {
        match self {
            FrequencyAxis::WaveFrequencyRadS => value,
            FrequencyAxis::WaveFrequencyHz => TAU * value,
            FrequencyAxis::WavePeriodS => TAU / value,
        }
    }
}

/// Which motion a table's values are of (`kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MotionKind {
    /// Displacements (m, rad), as canonical.
    Displacement,
    /// Velocities: `h ← h/(iω_e)`.
    Velocity,
    /// Accelerations: `h ← −h/ω_e²`.
    Acceleration,
}

impl MotionKind {
    /// The displacement RAO of a tabulated value `value` of this kind, at encounter frequency
    /// `encounter_rad_s` (rad/s, at the table's speed; velocity and acceleration need
    /// |ω_e| ≥ [`MIN_ENCOUNTER_FREQUENCY_RAD_S`], which the table checks first).
    pub fn to_displacement(self, value: Complex<f64>, encounter_rad_s: f64) -> Complex<f64> {
        match self {
            MotionKind::Displacement => value,
            MotionKind::Velocity => value / Complex::new(0.0, encounter_rad_s),
            MotionKind::Acceleration => -value / (encounter_rad_s * encounter_rad_s),
        }
    }

    /// Whether the conversion divides by the encounter frequency.
    pub fn divides_by_encounter_frequency(self) -> bool {
        !matches!(self, MotionKind::Displacement)
    }
}

/// The smallest |ω_e| (rad/s) at which a velocity or acceleration table may be tabulated:
/// below it the division by ω_e amplifies the table's rounding without bound.
pub const MIN_ENCOUNTER_FREQUENCY_RAD_S: f64 = 0.05;

/// The frame a table's motions are in (`frame`): the only one accepted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Frame {
    /// Relative to the steadily translating equilibrium frame, as canonical.
    TranslatingEquilibrium,
}

/// What the RAO is outside the table's band `[ω₁, ω_n]` (`outside_range`, §2.3 step 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OutsideRange {
    /// H = 0 outside the band.
    Zero,
    /// Below ω₁ the raft RAO blended into the table, `H_raft(ω) + (ω/ω₁)²·(H(ω₁) −
    /// H_raft(ω₁))`; above ω_n, 0.
    Raft,
    /// The caller refuses a sea state that puts more than 0.1 % of its m0 outside the band;
    /// what little remains there is taken as 0.
    Reject,
}

/// What a failed long-wave or mirror check does (`cross_checks`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CrossChecks {
    /// A failed check refuses the table (422), listing each failure.
    #[default]
    Enforce,
    /// A failed check is a warning `cross_check_failed`.
    Warn,
}

/// Every declared convention of a supplier's table (docs/spectral-method.md §2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TableConventions {
    /// Where heading 0 points.
    pub heading_zero: HeadingZero,
    /// The sense in which headings increase.
    pub heading_positive_rotation: HeadingRotation,
    /// The unit of the headings (and of `heading_of_beam_sea_from_starboard`).
    pub heading_unit: AngleUnit,
    /// Which headings the table covers.
    pub headings_provided: HeadingsProvided,
    /// Amplitude and phase (with phase sense and unit) or real and imaginary parts (with the
    /// time dependence).
    pub value_format: ValueFormat,
    /// The wave event phases are measured from.
    pub phase_reference_event: PhaseReferenceEvent,
    /// The positive direction of each motion.
    pub positive_directions: PositiveDirections,
    /// The unit of the rotations.
    pub rotation_unit: AngleUnit,
    /// What rotations are per.
    pub rotation_per: RotationPer,
    /// What values are per.
    pub per: Per,
    /// The unit of lengths.
    pub length_unit: LengthUnit,
    /// What the frequency axis holds.
    pub frequency_axis: FrequencyAxis,
    /// Which motion the values are of.
    pub kind: MotionKind,
    /// The frame the motions are in.
    pub frame: Frame,
    /// The RAO outside the table's band.
    pub outside_range: OutsideRange,
    /// What a failed cross-check does.
    pub cross_checks: CrossChecks,
}

impl TableConventions {
    /// The canonical conventions themselves: a table declared so is taken as it stands
    /// (headings from following seas counter-clockwise in deg, full circle, real and
    /// imaginary parts of `e^{+iωt}` phasors of displacements per unit amplitude relative to
    /// the crest, rotations in rad, frequencies in rad/s), with `outside_range` and
    /// `cross_checks` as given.
    pub fn canonical(outside_range: OutsideRange, cross_checks: CrossChecks) -> Self {
        Self {
            heading_zero: HeadingZero::FollowingSeas,
            heading_positive_rotation: HeadingRotation::CounterclockwiseFromAbove,
            heading_unit: AngleUnit::Deg,
            headings_provided: HeadingsProvided::FullCircle,
            value_format: ValueFormat::RealImaginary {
                time_dependence: TimeDependence::ExpPlusIOmegaT,
            },
            phase_reference_event: PhaseReferenceEvent::Crest,
            positive_directions: PositiveDirections::CANONICAL,
            rotation_unit: AngleUnit::Rad,
            rotation_per: RotationPer::WaveAmplitude,
            per: Per::WaveAmplitude,
            length_unit: LengthUnit::M,
            frequency_axis: FrequencyAxis::WaveFrequencyRadS,
            kind: MotionKind::Displacement,
            frame: Frame::TranslatingEquilibrium,
            outside_range,
            cross_checks,
        }
    }

    /// The canonical heading β in [0°, 360°) of a tabulated heading `value` (in the table's
    /// heading unit): `(β₀ + s·h_deg) mod 360°`.
    pub fn canonical_heading_deg(&self, value: f64) -> f64 {
        let heading = self.heading_zero.canonical_deg()
            + self.heading_positive_rotation.sign() * self.heading_unit.to_degrees(value);
        let reduced = heading.rem_euclid(360.0);
        // rem_euclid of a tiny negative angle rounds to 360 itself.
        if reduced >= 360.0 { 0.0 } else { reduced }
    }

    /// The real factor of every conversion of a tabulated value of `dof` that does not depend
    /// on the wave (trough, per, rotation unit, positive direction), and whether the wave
    /// number k must multiply it too (rotations per wave slope).
    pub fn value_factor(&self, dof: Dof) -> (f64, bool) {
        let mut factor = self.phase_reference_event.sign()
            * self.per.factor(dof, self.rotation_per)
            * self.positive_directions.sign(dof);
        let mut per_slope = false;
        if dof.is_rotation() {
            factor = self.rotation_unit.to_radians(factor);
            per_slope = self.rotation_per == RotationPer::WaveSlope;
        }
        (factor, per_slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn with_headings(zero: HeadingZero, rotation: HeadingRotation) -> TableConventions {
        TableConventions {
            heading_zero: zero,
            heading_positive_rotation: rotation,
            ..TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce)
        }
    }

    #[test]
    fn heading_maps_of_t5() {
        // T5: (zero, sense, value → β): head, ccw, 0 → 180; head, cw, 90 → 90 (180 − 90);
        // following, cw, 90 → 270 (0 − 90 mod 360); from_starboard, ccw, 90 → 180 (90 + 90).
        use HeadingRotation::{ClockwiseFromAbove as Cw, CounterclockwiseFromAbove as Ccw};
        use HeadingZero::{FollowingSeas, FromStarboard, HeadSeas};
        let cases = [
            (HeadSeas, Ccw, 0.0, 180.0),
            (HeadSeas, Cw, 90.0, 90.0),
            (FollowingSeas, Cw, 90.0, 270.0),
            (FromStarboard, Ccw, 90.0, 180.0),
        ];
        for (zero, rotation, value, expected) in cases {
            assert_eq!(
                with_headings(zero, rotation).canonical_heading_deg(value),
                expected
            );
        }
        // From port, clockwise, in rad: 270 − 90 = 180.
        let radians = TableConventions {
            heading_unit: AngleUnit::Rad,
            ..with_headings(HeadingZero::FromPort, Cw)
        };
        assert_abs_diff_eq!(
            radians.canonical_heading_deg(std::f64::consts::FRAC_PI_2),
            180.0,
            epsilon = 1e-12
        );
        // A heading just below 0 wraps to just below 360, and −1e−20 to 0, never to 360.
        let canonical = TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce);
        assert_abs_diff_eq!(canonical.canonical_heading_deg(-10.0), 350.0);
        assert_eq!(canonical.canonical_heading_deg(-1e-20), 0.0);
    }

    #[test]
    fn frequency_axes_give_angular_frequency() {
        // 0.1 Hz = 0.2π rad/s; a 10 s period = 0.2π rad/s.
        assert_eq!(FrequencyAxis::WaveFrequencyRadS.to_rad_s(0.7), 0.7);
        assert_abs_diff_eq!(
            FrequencyAxis::WaveFrequencyHz.to_rad_s(0.1),
            0.2 * std::f64::consts::PI,
            epsilon = 1e-15
        );
        assert_abs_diff_eq!(
            FrequencyAxis::WavePeriodS.to_rad_s(10.0),
            0.2 * std::f64::consts::PI,
            epsilon = 1e-15
        );
    }

    #[test]
    fn time_conventions_of_t7() {
        // T7: an e^{−iωt} value X gives X*, as does amplitude |X| and phase arg X read as lag;
        // an e^{+iωt} value gives X, as does the lead reading.
        let x = Complex::new(0.3, 0.4);
        let minus = ValueFormat::RealImaginary {
            time_dependence: TimeDependence::ExpMinusIOmegaT,
        };
        let plus = ValueFormat::RealImaginary {
            time_dependence: TimeDependence::ExpPlusIOmegaT,
        };
        let polar = |phase_sense| ValueFormat::AmplitudePhase {
            phase_sense,
            phase_unit: AngleUnit::Rad,
        };
        assert_eq!(minus.complex_value(0.3, 0.4), Complex::new(0.3, -0.4));
        assert_eq!(plus.complex_value(0.3, 0.4), x);
        let lag = polar(PhaseSense::Lag).complex_value(x.norm(), x.arg());
        let lead = polar(PhaseSense::Lead).complex_value(x.norm(), x.arg());
        assert_abs_diff_eq!(lag.re, 0.3, epsilon = 1e-15);
        assert_abs_diff_eq!(lag.im, -0.4, epsilon = 1e-15);
        assert_abs_diff_eq!(lead.im, 0.4, epsilon = 1e-15);
        // 90° lead in degrees: amplitude 2 → 2i.
        let degrees = ValueFormat::AmplitudePhase {
            phase_sense: PhaseSense::Lead,
            phase_unit: AngleUnit::Deg,
        };
        let value = degrees.complex_value(2.0, 90.0);
        assert_abs_diff_eq!(value.re, 0.0, epsilon = 1e-15);
        assert_abs_diff_eq!(value.im, 2.0, epsilon = 1e-15);
    }

    #[test]
    fn value_factors_combine_trough_height_units_and_directions() {
        // Trough, per height, rotations in deg per wave slope, heave down:
        // heave −1·2·−1 = 2; roll −1·1 (per slope: no ×2)·π/180 with k; surge −1·2 = −2.
        let conventions = TableConventions {
            phase_reference_event: PhaseReferenceEvent::Trough,
            per: Per::WaveHeight,
            rotation_unit: AngleUnit::Deg,
            rotation_per: RotationPer::WaveSlope,
            positive_directions: PositiveDirections {
                heave: HeavePositive::Down,
                ..PositiveDirections::CANONICAL
            },
            ..TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce)
        };
        assert_eq!(conventions.value_factor(Dof::Heave), (2.0, false));
        assert_eq!(conventions.value_factor(Dof::Surge), (-2.0, false));
        let (roll, per_slope) = conventions.value_factor(Dof::Roll);
        assert_abs_diff_eq!(roll, -std::f64::consts::PI / 180.0, epsilon = 1e-17);
        assert!(per_slope);
        // Per height with rotations per amplitude: rotations ×2 too.
        let per_height = TableConventions {
            per: Per::WaveHeight,
            ..TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce)
        };
        assert_eq!(per_height.value_factor(Dof::Pitch), (2.0, false));
    }

    #[test]
    fn kinds_divide_by_the_encounter_frequency() {
        // Velocity iω_e·H with H = 0.5, ω_e = 0.8 → 0.4i back to 0.5; acceleration
        // −ω_e²·H = −0.32 back to 0.5.
        let velocity = MotionKind::Velocity.to_displacement(Complex::new(0.0, 0.4), 0.8);
        assert_abs_diff_eq!(velocity.re, 0.5, epsilon = 1e-15);
        assert_abs_diff_eq!(velocity.im, 0.0, epsilon = 1e-15);
        let acceleration = MotionKind::Acceleration.to_displacement(Complex::new(-0.32, 0.0), 0.8);
        assert_abs_diff_eq!(acceleration.re, 0.5, epsilon = 1e-15);
        assert!(!MotionKind::Displacement.divides_by_encounter_frequency());
    }
}
