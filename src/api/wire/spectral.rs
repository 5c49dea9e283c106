//! The spectral method in (`docs/spectral-method.md` §12): the ship's RAOs (`ship.raos`, §2,
//! §3, §12.1), the wave climate (§4, §8.1, §12.2), the load-case kinds `spectral`, `sea_state`
//! and `regular_wave` (§12.2), and the body of `POST /v1/motion-statistics` (§11, §12.3).
//!
//! Every convention of an RAO table is a required field with a closed vocabulary (§2.2): an
//! unknown word is refused as it is read, with serde's "unknown variant" message, which the
//! parse layer reports as a 422 at the field's pointer. What one field requires of another
//! (`phase_sense` with `amplitude_phase`, one of `preset` or `scatter`, …) is left to the value
//! checks, so those fields are optional here and each problem gets its own pointer there.
//!
//! Units follow the house rule, in the field's name (`speed_knots`, `heading_deg`), except
//! where the spec lets the request declare them (`frequencies` in `frequency_axis`, `headings`
//! in `heading_unit`).

use std::fmt;

use serde::de::value::{MapAccessDeserializer, SeqAccessDeserializer};
use serde::de::{self, MapAccess, SeqAccess, Unexpected, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use utoipa::ToSchema;

use super::{Coordinates, ShipInput};

from_objects_only!(
    RaoTableInput,
    ClosedFormRaosInput,
    PositiveDirectionsInput,
    RaoValuesInput,
    RaoDegreeOfFreedomValuesInput,
    WaveClimateInput,
    ScatterInput,
    PiersonMoskowitzInput,
    JonswapInput,
    NoSpreadingInput,
    CosNSpreadingInput,
    Cos2sSpreadingInput,
    EquallySpacedHeadingsInput,
    MainHeadingInput,
    SpectralCaseInput,
    SeaStateCaseInput,
    RegularWaveCaseInput,
    MotionStatisticsOptions,
    MotionStatisticsRequest,
    // An internally tagged union would take `["table", …]`, the tag first.
    RaosInput,
    SpectrumInput,
    SpreadingInput,
);

// §2.2 and §3: `ship.raos`.

/// The ship's six RAOs at its motion reference point (`docs/spectral-method.md` §2, §3):
/// a supplier's table with every convention declared, or the closed-form estimate.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self", tag = "source", rename_all = "snake_case")]
pub enum RaosInput {
    /// A table from a seakeeping code, its conventions declared field by field (§2.2).
    /// Boxed: it is some 30 times the size of the closed form.
    Table(Box<RaoTableInput>),
    /// The closed-form estimate from the main particulars (§3): for preliminary planning, not
    /// a seakeeping calculation.
    ClosedForm(ClosedFormRaosInput),
}

/// An RAO table (§2.2): the supplier's values and every convention needed to read them. No
/// convention has a default.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct RaoTableInput {
    /// What a failed long-wave or mirror check does (§2.4): a 422 (`enforce`, default) or a
    /// warning `cross_check_failed` (`warn`).
    #[serde(default)]
    pub cross_checks: CrossChecksInput,
    /// The direction the table's heading 0 stands for.
    pub heading_zero: HeadingZeroInput,
    /// The sense in which the table's headings grow, seen from above.
    pub heading_positive_rotation: HeadingRotationInput,
    /// The unit of `headings` and `heading_of_beam_sea_from_starboard`.
    pub heading_unit: AngleUnitInput,
    /// The table's heading of waves from the starboard beam, in `heading_unit`: must map to
    /// 90° (±0.01°), whatever `cross_checks` says.
    pub heading_of_beam_sea_from_starboard: f64,
    /// Which headings the table covers; a half is mirrored to the full circle.
    pub headings_provided: HeadingsProvidedInput,
    /// How each value is given: `{amplitude, phase}` or `{re, im}` per degree of freedom.
    pub value_format: RaoValueFormatInput,
    /// Whether a phase is a lead or a lag; required with `amplitude_phase`, refused with
    /// `real_imaginary`.
    #[serde(default)]
    pub phase_sense: Option<PhaseSenseInput>,
    /// The unit of the phases; required with `amplitude_phase`, refused with `real_imaginary`.
    #[serde(default)]
    pub phase_unit: Option<AngleUnitInput>,
    /// The time dependence of the complex values; required with `real_imaginary`, refused
    /// with `amplitude_phase`.
    #[serde(default)]
    pub time_dependence: Option<TimeDependenceInput>,
    /// The wave event phases are measured from, at `phase_origin_m`.
    pub phase_reference_event: PhaseReferenceEventInput,
    /// The point whose motions the table gives, in the request's frame, in m.
    pub motion_reference_point_m: Coordinates,
    /// Where the wave event of `phase_reference_event` passes, in the request's frame, in m
    /// (z ignored).
    pub phase_origin_m: Coordinates,
    /// The positive sense of each degree of freedom in the table.
    pub positive_directions: PositiveDirectionsInput,
    /// The unit of the rotations (roll, pitch, yaw).
    pub rotation_unit: AngleUnitInput,
    /// What the rotations are per: the wave amplitude, or its maximum slope k·a.
    pub rotation_per: RotationPerInput,
    /// What the values are per: the wave amplitude or the wave height.
    pub per: RaoPerInput,
    /// The unit of lengths in the table: `m` only.
    pub length_unit: LengthUnitInput,
    /// What `frequencies` are: wave frequencies in rad/s or Hz, or wave periods in s.
    pub frequency_axis: FrequencyAxisInput,
    /// The ship's speed the table was computed at, in knots (0–40); every case using the
    /// table must sail at it.
    pub speed_knots: f64,
    /// Whether the values are of displacement, velocity or acceleration.
    pub kind: RaoKindInput,
    /// The frame the motions are relative to: `translating_equilibrium` only.
    pub frame: RaoFrameInput,
    /// The RAOs outside the table's frequency band (§2.3 step 7).
    pub outside_range: OutsideRangeInput,
    /// The table's frequencies (5–500), in the unit of `frequency_axis`, strictly monotone and
    /// positive.
    pub frequencies: Vec<f64>,
    /// The table's headings (at most 73), in `heading_unit`, in the table's own zero and sense.
    pub headings: Vec<f64>,
    /// The values, per degree of freedom, each array `[heading][frequency]` in the order of
    /// `headings` and `frequencies`.
    pub values: RaoValuesInput,
}

/// The closed-form RAOs (§3), from `ship.length_pp_m`, `breadth_m`, `draught_m` and
/// `block_coefficient`; evaluated at each case's speed.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct ClosedFormRaosInput {
    /// Natural roll period T_n, in s (3–60); default 2.3·π·k_r/√(g·GM) from `ship.gm_m` and
    /// `ship.roll_radius_of_gyration_m`.
    #[serde(default)]
    pub roll_period_s: Option<f64>,
    /// Roll damping ratio ζ, dimensionless (0.02–0.5); no default, since it governs beam-sea
    /// roll.
    pub roll_damping_ratio: f64,
}

/// What a failed cross-check does (§2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum CrossChecksInput {
    /// A failed long-wave or mirror check is a 422 listing each failure.
    #[default]
    Enforce,
    /// Each failure is a warning `cross_check_failed`; the table is used as declared.
    Warn,
}

/// The direction heading 0 of a table stands for (§2.2): β₀ of β = (β₀ + s·h) mod 360°.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum HeadingZeroInput {
    /// Waves travelling forward (β₀ = 0°).
    FollowingSeas,
    /// Waves coming from ahead (β₀ = 180°).
    HeadSeas,
    /// Waves coming from starboard, travelling to port (β₀ = 90°).
    FromStarboard,
    /// Waves coming from port, travelling to starboard (β₀ = 270°).
    FromPort,
}

/// The sense in which a table's headings grow, seen from above (§2.2): s of
/// β = (β₀ + s·h) mod 360°.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum HeadingRotationInput {
    /// s = +1, the canonical sense.
    CounterclockwiseFromAbove,
    /// s = −1.
    ClockwiseFromAbove,
}

/// An angle unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AngleUnitInput {
    /// Degrees.
    Deg,
    /// Radians.
    Rad,
}

/// The headings a table covers (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum HeadingsProvidedInput {
    /// The whole circle; the mirror check applies.
    FullCircle,
    /// β ∈ [0°, 180°], both ends present; mirrored to the port half.
    StarboardHalf,
    /// β ∈ [180°, 360°], both ends present; mirrored to the starboard half.
    PortHalf,
}

/// How a table's complex values are written (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RaoValueFormatInput {
    /// `{amplitude, phase}` arrays, with `phase_sense` and `phase_unit`.
    AmplitudePhase,
    /// `{re, im}` arrays, with `time_dependence`.
    RealImaginary,
}

/// Whether a tabulated phase is a lead or a lag (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PhaseSenseInput {
    /// h = A·e^{+iφ}: the argument of an e^{+iωt} phasor.
    Lead,
    /// h = A·e^{−iφ}: the argument of an e^{−iωt} phasor.
    Lag,
}

/// The time dependence of a table's complex values (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TimeDependenceInput {
    /// x(t) = Re{X·e^{+iωt}}: h = X.
    ExpPlusIOmegaT,
    /// x(t) = Re{X·e^{−iωt}}: h = X*.
    ExpMinusIOmegaT,
}

/// The wave event phases are measured from (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PhaseReferenceEventInput {
    /// The crest, canonical.
    Crest,
    /// The trough: h ← −h.
    Trough,
}

/// The positive sense of each degree of freedom in a table (§2.2); a non-canonical sense
/// changes the sign of that degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct PositiveDirectionsInput {
    /// Positive surge.
    pub surge: PositiveSurgeInput,
    /// Positive sway.
    pub sway: PositiveSwayInput,
    /// Positive heave.
    pub heave: PositiveHeaveInput,
    /// Positive roll.
    pub roll: PositiveRollInput,
    /// Positive pitch.
    pub pitch: PositivePitchInput,
    /// Positive yaw.
    pub yaw: PositiveYawInput,
}

// `remote = "Self"` makes the derived writer inherent too; this is the trait's face of it,
// which the echo of the conventions in `ship_raos` needs.
impl Serialize for PositiveDirectionsInput {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        PositiveDirectionsInput::serialize(self, serializer)
    }
}

/// Positive surge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PositiveSurgeInput {
    /// Toward +x, canonical.
    Forward,
    /// Toward −x.
    Aft,
}

/// Positive sway.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PositiveSwayInput {
    /// Toward +y, canonical.
    Port,
    /// Toward −y.
    Starboard,
}

/// Positive heave.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PositiveHeaveInput {
    /// Toward +z, canonical.
    Up,
    /// Toward −z.
    Down,
}

/// Positive roll.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PositiveRollInput {
    /// Starboard side down (about +x), canonical.
    StarboardDown,
    /// Port side down.
    PortDown,
}

/// Positive pitch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PositivePitchInput {
    /// Bow down (about +y), canonical.
    BowDown,
    /// Bow up.
    BowUp,
}

/// Positive yaw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PositiveYawInput {
    /// Bow to port (about +z), canonical.
    BowToPort,
    /// Bow to starboard.
    BowToStarboard,
}

/// What a table's rotations are per (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RotationPerInput {
    /// Per unit wave amplitude (or height, by `per`).
    WaveAmplitude,
    /// Per unit maximum wave slope k·a: h ← k·h.
    WaveSlope,
}

/// What a table's values are per (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RaoPerInput {
    /// Per unit wave amplitude, canonical (also double amplitudes per unit wave height).
    WaveAmplitude,
    /// Per unit wave height: h ← 2h (rotations too, unless per wave slope).
    WaveHeight,
}

/// The unit of lengths in a table (§2.2): metres only, so any other word is refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LengthUnitInput {
    /// Metres.
    M,
}

/// What a table's frequency axis holds (§2.2). No encounter-frequency axis: such a table
/// cannot be inverted in following seas.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum FrequencyAxisInput {
    /// Wave angular frequency ω, in rad/s.
    WaveFrequencyRadS,
    /// Wave frequency, in Hz: ω = 2π·v.
    WaveFrequencyHz,
    /// Wave period, in s: ω = 2π/v.
    WavePeriodS,
}

/// What a table's values are of (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RaoKindInput {
    /// Displacement, canonical.
    Displacement,
    /// Velocity: h ← h/(iω_e).
    Velocity,
    /// Acceleration: h ← −h/ω_e².
    Acceleration,
}

/// The frame a table's motions are relative to (§2.2): the steadily translating equilibrium
/// frame only.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RaoFrameInput {
    /// Moves with the ship's mean speed and heading, does not oscillate.
    TranslatingEquilibrium,
}

/// The RAOs outside a table's frequency band [ω₁, ω_n] (§2.3 step 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum OutsideRangeInput {
    /// H = 0.
    Zero,
    /// Below ω₁ a blend tending to the raft RAO; above ω_n, 0.
    Raft,
    /// A 422 when a sea state puts more than 0.1 % of its m0 outside the band.
    Reject,
}

/// A table's values for each of the six degrees of freedom, all required.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct RaoValuesInput {
    /// Surge, in m per unit of `per`.
    pub surge: RaoDegreeOfFreedomValuesInput,
    /// Sway, in m per unit of `per`.
    pub sway: RaoDegreeOfFreedomValuesInput,
    /// Heave, in m per unit of `per`.
    pub heave: RaoDegreeOfFreedomValuesInput,
    /// Roll, in `rotation_unit` per unit of `rotation_per`.
    pub roll: RaoDegreeOfFreedomValuesInput,
    /// Pitch, in `rotation_unit` per unit of `rotation_per`.
    pub pitch: RaoDegreeOfFreedomValuesInput,
    /// Yaw, in `rotation_unit` per unit of `rotation_per`.
    pub yaw: RaoDegreeOfFreedomValuesInput,
}

/// One degree of freedom's values, each array `[heading][frequency]`: `amplitude` and `phase`
/// with `value_format: amplitude_phase`, `re` and `im` with `real_imaginary`. All four are
/// read, so that the value checks can say which one is missing or does not belong.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct RaoDegreeOfFreedomValuesInput {
    /// Amplitudes (≥ 0), in the degree of freedom's unit.
    #[serde(default)]
    pub amplitude: Option<Vec<Vec<f64>>>,
    /// Phases, in `phase_unit`, a lead or a lag by `phase_sense`.
    #[serde(default)]
    pub phase: Option<Vec<Vec<f64>>>,
    /// Real parts, in the degree of freedom's unit.
    #[serde(default)]
    pub re: Option<Vec<Vec<f64>>>,
    /// Imaginary parts, in the degree of freedom's unit.
    #[serde(default)]
    pub im: Option<Vec<Vec<f64>>>,
}

// §4, §8.1 and §12.2: the wave climate.

/// A long-term wave climate (§4, §8, §12.2): sea states with probabilities, spectrum,
/// spreading, main headings with probabilities, speed. Exactly one of `preset` or `scatter`;
/// with a `scatter`, `spectrum`, `spreading`, `main_headings` and `speed_knots` are required,
/// with a preset each one given overrides the preset's.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct WaveClimateInput {
    /// A published climate, with its spectrum, spreading, headings and speed (§8.1).
    #[serde(default)]
    pub preset: Option<WaveClimatePresetInput>,
    /// A scatter diagram of one's own.
    #[serde(default)]
    pub scatter: Option<ScatterInput>,
    /// The wave spectrum of every sea state.
    #[serde(default)]
    pub spectrum: Option<SpectrumInput>,
    /// The directional spreading around each main heading.
    #[serde(default)]
    pub spreading: Option<SpreadingInput>,
    /// The step of the spreading's discretisation, in degrees (1–30, divides 360 and every
    /// main heading); default 10.
    #[serde(default)]
    pub spreading_step_deg: Option<f64>,
    /// The main headings and their probabilities.
    #[serde(default)]
    pub main_headings: Option<MainHeadingsInput>,
    /// The ship's speed in this climate, in knots (0–40).
    #[serde(default)]
    pub speed_knots: Option<f64>,
    /// Reserved: finite water depth is not supported, so any value is refused.
    #[serde(default)]
    pub water_depth_m: Option<f64>,
}

/// A published wave climate (§8.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum WaveClimatePresetInput {
    /// IACS Recommendation No. 34 (Rev. 1), North Atlantic: Pierson–Moskowitz in (Hs, Tz),
    /// cos² spreading at 10°, 12 equally likely main headings, 5 kn.
    #[serde(rename = "iacs_rec34_north_atlantic")]
    IacsRec34NorthAtlantic,
}

/// Which period a scatter diagram's columns are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PeriodParameterInput {
    /// The zero up-crossing period Tz.
    Tz,
    /// The spectral peak period Tp.
    Tp,
}

/// A scatter diagram: occurrences per (Hs, period) class, each class at its mid-values.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct ScatterInput {
    /// Which period `period_s` holds.
    pub period_parameter: PeriodParameterInput,
    /// The significant wave heights of the rows, in m, positive and strictly increasing.
    pub hs_m: Vec<f64>,
    /// The periods of the columns, in s, positive and strictly increasing.
    pub period_s: Vec<f64>,
    /// Occurrences, one row per `hs_m`, one column per `period_s` (≥ 0, total > 0); the
    /// probabilities are occurrences / total.
    pub occurrences: Vec<Vec<f64>>,
}

/// A wave spectrum (§4.1), one-sided in ω.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self", tag = "type", rename_all = "snake_case")]
pub enum SpectrumInput {
    /// Pierson–Moskowitz (S11), the two-parameter form of IACS Rec. 34.
    PiersonMoskowitz(PiersonMoskowitzInput),
    /// JONSWAP after DNV-RP-C205 §3.5.5 (S12).
    Jonswap(JonswapInput),
}

/// The Pierson–Moskowitz spectrum has no parameter but the sea state's.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct PiersonMoskowitzInput {}

/// The parameters of a JONSWAP spectrum.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct JonswapInput {
    /// The peak enhancement factor γ: a number (1–10) or `"dnv"` (from Tp/√Hs; needs Tp).
    pub gamma: JonswapGammaInput,
    /// How the spectrum is scaled to the sea state's Hs.
    pub normalisation: JonswapNormalisationInput,
}

/// A JONSWAP peak enhancement factor γ: a number, or the DNV rule.
#[derive(Debug, Clone, Copy, PartialEq, ToSchema)]
#[serde(untagged)]
pub enum JonswapGammaInput {
    /// γ itself, dimensionless (1–10).
    Value(f64),
    /// γ by a rule, per sea state.
    Rule(GammaRuleInput),
}

/// A rule giving γ per sea state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum GammaRuleInput {
    /// DNV-RP-C205: 5 when Tp/√Hs ≤ 3.6, exp(5.75 − 1.15·Tp/√Hs) up to 5, then 1.
    Dnv,
}

// A number or one word: serde's untagged reading would only say that nothing matched.
impl<'de> Deserialize<'de> for JonswapGammaInput {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct GammaVisitor;

        impl Visitor<'_> for GammaVisitor {
            type Value = JonswapGammaInput;

            fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
                formatter.write_str("a number or \"dnv\"")
            }

            fn visit_f64<E: de::Error>(self, value: f64) -> Result<Self::Value, E> {
                Ok(JonswapGammaInput::Value(value))
            }

            // JSON integers arrive as integers; γ is read as the number they are.
            fn visit_u64<E: de::Error>(self, value: u64) -> Result<Self::Value, E> {
                Ok(JonswapGammaInput::Value(value as f64))
            }

            fn visit_i64<E: de::Error>(self, value: i64) -> Result<Self::Value, E> {
                Ok(JonswapGammaInput::Value(value as f64))
            }

            fn visit_str<E: de::Error>(self, value: &str) -> Result<Self::Value, E> {
                match value {
                    "dnv" => Ok(JonswapGammaInput::Rule(GammaRuleInput::Dnv)),
                    other => Err(E::invalid_value(Unexpected::Str(other), &self)),
                }
            }
        }

        deserializer.deserialize_any(GammaVisitor)
    }
}

/// How a JONSWAP spectrum is scaled (§4.1); no default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum JonswapNormalisationInput {
    /// A = 1 − 0.287·ln γ (DNV-RP-C205): m0 within about 2 % of Hs²/16.
    Dnv,
    /// A such that m0 = Hs²/16 exactly.
    Exact,
}

/// Directional spreading around a main heading (§4.2).
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self", tag = "type", rename_all = "snake_case")]
pub enum SpreadingInput {
    /// Long-crested: every wave on the main heading.
    None(NoSpreadingInput),
    /// cosⁿθ over the half circle (S13); n = 2 is the cos² of IACS and LR.
    CosN(CosNSpreadingInput),
    /// cos^{2s}(θ/2) over the full circle (S14); s = 1 is not cos².
    #[serde(rename = "cos_2s")]
    Cos2s(Cos2sSpreadingInput),
}

/// Long-crested seas have no spreading parameter.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct NoSpreadingInput {}

/// The parameter of cosⁿ spreading.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CosNSpreadingInput {
    /// The exponent n, dimensionless (1–50).
    pub n: f64,
}

/// The parameter of cos-2s spreading.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct Cos2sSpreadingInput {
    /// The exponent s, dimensionless (1–100).
    pub s: f64,
}

/// The main headings of a climate and their probabilities (§4.3): equally spaced and equally
/// likely, or listed.
#[derive(Debug, Clone, ToSchema)]
#[serde(untagged)]
pub enum MainHeadingsInput {
    /// `{"equally_spaced": n}`: headings 0, 360/n, … each of probability 1/n.
    EquallySpaced(EquallySpacedHeadingsInput),
    /// `[{"heading_deg", "probability"}, …]`, the probabilities summing to 1.
    List(Vec<MainHeadingInput>),
}

// An object or a list, told apart by the JSON itself, so that an error inside either is
// reported at its own field rather than as "no variant matched".
impl<'de> Deserialize<'de> for MainHeadingsInput {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct MainHeadingsVisitor;

        impl<'de> Visitor<'de> for MainHeadingsVisitor {
            type Value = MainHeadingsInput;

            fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
                formatter.write_str("an object {\"equally_spaced\": n} or a list of headings")
            }

            fn visit_map<A: MapAccess<'de>>(self, fields: A) -> Result<Self::Value, A::Error> {
                EquallySpacedHeadingsInput::deserialize(MapAccessDeserializer::new(fields))
                    .map(MainHeadingsInput::EquallySpaced)
            }

            fn visit_seq<A: SeqAccess<'de>>(self, items: A) -> Result<Self::Value, A::Error> {
                Vec::deserialize(SeqAccessDeserializer::new(items)).map(MainHeadingsInput::List)
            }
        }

        deserializer.deserialize_any(MainHeadingsVisitor)
    }
}

/// Equally spaced, equally likely main headings.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct EquallySpacedHeadingsInput {
    /// Their number n, dividing 360 / `spreading_step_deg`.
    pub equally_spaced: u32,
}

/// A main heading and its probability.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MainHeadingInput {
    /// The heading β the waves travel to, in degrees, counter-clockwise from +x ([0, 360),
    /// 180 head seas), a multiple of `spreading_step_deg`.
    pub heading_deg: f64,
    /// Its probability (the list sums to 1 ± 10⁻⁶).
    pub probability: f64,
}

// §8 and §12.2: the load-case kinds.

/// How the long-term exceedance of a cycle amplitude is averaged over the cells (§8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum WeightingInput {
    /// Per response cycle: each cell weighted by its probability × up-crossing rate (S22).
    #[default]
    Cycles,
    /// Per unit time: each cell weighted by its probability; not with a return period.
    Time,
}

/// One of the outputs a `spectral` case can produce (§9, §10, §11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SpectralOutputInput {
    /// The long-term probability of every directional trend of every cargo item (§9).
    TrendProbabilities,
    /// The equivalent design wave of every directional trend, as two instants (§10.1).
    DesignWaves,
    /// The concurrent specific force at each item's centre of gravity (§10.2).
    ConcurrentValues,
    /// The twelve long-term motion statistics at the motion reference point (§11).
    MotionStatistics,
}

/// A directional motion trend (§9.1): one sense of one model trend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum DirectionalTrendInput {
    /// Sliding toward +x.
    SlideForward,
    /// Sliding toward −x.
    SlideAft,
    /// Sliding toward +y.
    SlidePort,
    /// Sliding toward −y.
    SlideStarboard,
    /// Lifting off the deck.
    Lift,
    /// Tipping over the port edge.
    TipPort,
    /// Tipping over the starboard edge.
    TipStarboard,
    /// Tipping over the forward edge.
    TipForward,
    /// Tipping over the aft edge.
    TipAft,
    /// Twisting counter-clockwise seen from above.
    TwistCounterclockwise,
    /// Twisting clockwise seen from above.
    TwistClockwise,
}

/// A long-term spectral case (§8, §9, §12.2): the ship's RAOs in a wave climate.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct SpectralCaseInput {
    /// Unique, non-empty id; its instants are labelled `<id>:edw:<trend>_1` etc.
    #[schema(min_length = 1)]
    pub id: String,
    /// The wave climate.
    pub wave_climate: WaveClimateInput,
    /// The design probability q per response cycle (10⁻¹²–0.1); default 10⁻⁸; not with
    /// `return_period_years`.
    #[serde(default)]
    pub exceedance_probability_per_cycle: Option<f64>,
    /// The return period T_R of the design values, in years (0.01–10 000); not with
    /// `exceedance_probability_per_cycle`, nor with `weighting: time`.
    #[serde(default)]
    pub return_period_years: Option<f64>,
    /// `cycles` (default) or `time`.
    #[serde(default)]
    pub weighting: WeightingInput,
    /// The design life the expected occurrences are counted over, in years (1–100); default
    /// 20.
    #[serde(default)]
    pub design_life_years: Option<f64>,
    /// What to produce, non-empty and unique; default `["trend_probabilities"]`; only
    /// `motion_statistics` on `POST /v1/accelerations`.
    #[serde(default)]
    #[schema(min_items = 1)]
    pub outputs: Option<Vec<SpectralOutputInput>>,
    /// The directional trends to assess; default all eleven.
    #[serde(default)]
    pub trends: Option<Vec<DirectionalTrendInput>>,
    /// The step of the directions of horizontal sliding, in degrees (divides 90); default 45.
    #[serde(default)]
    pub horizontal_direction_step_deg: Option<f64>,
}

/// A short-term case (§7, §12.2): one sea state, one main heading, one speed.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct SeaStateCaseInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Significant wave height Hs, in m (0 < Hs ≤ 30).
    pub significant_wave_height_m: f64,
    /// Spectral peak period Tp, in s (1–30); or `zero_upcrossing_period_s`.
    #[serde(default)]
    pub peak_period_s: Option<f64>,
    /// Zero up-crossing period Tz of the waves, in s (1–30); or `peak_period_s`.
    #[serde(default)]
    pub zero_upcrossing_period_s: Option<f64>,
    /// The wave spectrum.
    pub spectrum: SpectrumInput,
    /// The main heading β the waves travel to, in degrees, counter-clockwise from +x
    /// ([0, 360), 180 head seas).
    pub heading_deg: f64,
    /// The directional spreading around it; default long-crested (`none`).
    #[serde(default)]
    pub spreading: Option<SpreadingInput>,
    /// The step of the spreading's discretisation, in degrees (1–30, divides 360); default
    /// 10.
    #[serde(default)]
    pub spreading_step_deg: Option<f64>,
    /// The duration of the sea state, in h (0.1–1000); default 3.
    #[serde(default)]
    pub duration_h: Option<f64>,
    /// The ship's speed, in knots (0–40).
    pub speed_knots: f64,
    /// The directional trends to assess; default all eleven.
    #[serde(default)]
    pub trends: Option<Vec<DirectionalTrendInput>>,
    /// The step of the directions of horizontal sliding, in degrees (divides 90); default 45.
    #[serde(default)]
    pub horizontal_direction_step_deg: Option<f64>,
}

/// A regular wave swept through its phases (§10.3, §12.2).
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct RegularWaveCaseInput {
    /// Unique, non-empty id; its instants are labelled `<id>:phase:<trend>`.
    #[schema(min_length = 1)]
    pub id: String,
    /// The wave amplitude a, in m (0 < a ≤ 30); steeper than 1/7 (2a/λ) is refused.
    pub amplitude_m: f64,
    /// The wave period 2π/ω, in s (1–60), in earth-fixed time.
    pub period_s: f64,
    /// The heading β the wave travels to, in degrees, counter-clockwise from +x ([0, 360),
    /// 180 head seas).
    pub heading_deg: f64,
    /// The ship's speed, in knots (0–40).
    pub speed_knots: f64,
    /// The step of the phase sweep, in degrees (0.5–30, divides 360); default 5.
    #[serde(default)]
    pub phase_step_deg: Option<f64>,
    /// The directional trends to assess; default all eleven.
    #[serde(default)]
    pub trends: Option<Vec<DirectionalTrendInput>>,
}

// §11 and §12.3: `POST /v1/motion-statistics`.

/// Options of `POST /v1/motion-statistics`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields, default)]
pub struct MotionStatisticsOptions {
    /// Gravity, in m/s² (default 9.81).
    pub gravity_m_s2: f64,
    /// Return the canonical RAO table in `ship_raos.canonical` (default false).
    pub echo_canonical_raos: bool,
}

impl Default for MotionStatisticsOptions {
    fn default() -> Self {
        Self {
            gravity_m_s2: 9.81,
            echo_canonical_raos: false,
        }
    }
}

/// The body of `POST /v1/motion-statistics`: the twelve long-term motion statistics of a ship
/// in a wave climate (§11), in the shape of `ship.motion_statistics`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MotionStatisticsRequest {
    /// The ship, with its `raos`.
    pub ship: ShipInput,
    /// The wave climate.
    pub wave_climate: WaveClimateInput,
    /// The design probability q per response cycle (10⁻¹²–0.1); default 10⁻⁸; not with
    /// `return_period_years`.
    #[serde(default)]
    pub exceedance_probability_per_cycle: Option<f64>,
    /// The return period T_R of the statistics, in years (0.01–10 000); not with
    /// `exceedance_probability_per_cycle`, nor with `weighting: time`.
    #[serde(default)]
    pub return_period_years: Option<f64>,
    /// `cycles` (default) or `time`.
    #[serde(default)]
    pub weighting: WeightingInput,
    /// Options.
    #[serde(default)]
    pub options: MotionStatisticsOptions,
}

#[cfg(test)]
pub(in crate::api::wire) mod tests {
    use serde::de::DeserializeOwned;
    use serde_json::{Value, json};

    use super::*;

    /// Reads `value` as `T`, tracking the path as the parse layer does; the error is the
    /// JSON pointer of the failure and serde's message.
    fn read<T: DeserializeOwned>(value: &Value) -> Result<T, (String, String)> {
        serde_path_to_error::deserialize(value).map_err(|error| {
            let pointer: String = error
                .path()
                .iter()
                .filter_map(|segment| match segment {
                    serde_path_to_error::Segment::Seq { index } => Some(format!("/{index}")),
                    serde_path_to_error::Segment::Map { key } => Some(format!("/{key}")),
                    _ => None,
                })
                .collect();
            (pointer, error.inner().to_string())
        })
    }

    /// Asserts that each word reads as its variant and writes back as itself, that an unknown
    /// word is refused with serde's "unknown variant" message, and that the message lists
    /// exactly as many words as are given here, so that a variant added without its word in
    /// this test fails it.
    macro_rules! assert_vocabulary {
        ($type:ty { $($word:literal => $variant:expr),+ $(,)? }) => {{
            let words = [$($word),+];
            $(
                let variant: $type = serde_json::from_value(json!($word)).unwrap();
                assert_eq!(variant, $variant, "{}", $word);
                assert_eq!(serde_json::to_value(variant).unwrap(), json!($word));
            )+
            let error = serde_json::from_value::<$type>(json!("feet")).unwrap_err().to_string();
            assert!(error.starts_with("unknown variant `feet`, expected"), "{error}");
            let expected = error.split_once("expected").unwrap().1;
            for word in words {
                assert!(expected.contains(&format!("`{word}`")), "{word}: {error}");
            }
            assert_eq!(expected.matches('`').count(), 2 * words.len(), "{error}");
        }};
    }

    #[test]
    fn every_convention_word_of_the_spec_reads_and_no_other() {
        // The vocabulary of docs/spectral-method.md §2.2, word by word.
        assert_vocabulary!(CrossChecksInput {
            "enforce" => CrossChecksInput::Enforce,
            "warn" => CrossChecksInput::Warn,
        });
        assert_vocabulary!(HeadingZeroInput {
            "following_seas" => HeadingZeroInput::FollowingSeas,
            "head_seas" => HeadingZeroInput::HeadSeas,
            "from_starboard" => HeadingZeroInput::FromStarboard,
            "from_port" => HeadingZeroInput::FromPort,
        });
        assert_vocabulary!(HeadingRotationInput {
            "counterclockwise_from_above" => HeadingRotationInput::CounterclockwiseFromAbove,
            "clockwise_from_above" => HeadingRotationInput::ClockwiseFromAbove,
        });
        assert_vocabulary!(AngleUnitInput {
            "deg" => AngleUnitInput::Deg,
            "rad" => AngleUnitInput::Rad,
        });
        assert_vocabulary!(HeadingsProvidedInput {
            "full_circle" => HeadingsProvidedInput::FullCircle,
            "starboard_half" => HeadingsProvidedInput::StarboardHalf,
            "port_half" => HeadingsProvidedInput::PortHalf,
        });
        assert_vocabulary!(RaoValueFormatInput {
            "amplitude_phase" => RaoValueFormatInput::AmplitudePhase,
            "real_imaginary" => RaoValueFormatInput::RealImaginary,
        });
        assert_vocabulary!(PhaseSenseInput {
            "lead" => PhaseSenseInput::Lead,
            "lag" => PhaseSenseInput::Lag,
        });
        assert_vocabulary!(TimeDependenceInput {
            "exp_plus_i_omega_t" => TimeDependenceInput::ExpPlusIOmegaT,
            "exp_minus_i_omega_t" => TimeDependenceInput::ExpMinusIOmegaT,
        });
        assert_vocabulary!(PhaseReferenceEventInput {
            "crest" => PhaseReferenceEventInput::Crest,
            "trough" => PhaseReferenceEventInput::Trough,
        });
        assert_vocabulary!(PositiveSurgeInput {
            "forward" => PositiveSurgeInput::Forward,
            "aft" => PositiveSurgeInput::Aft,
        });
        assert_vocabulary!(PositiveSwayInput {
            "port" => PositiveSwayInput::Port,
            "starboard" => PositiveSwayInput::Starboard,
        });
        assert_vocabulary!(PositiveHeaveInput {
            "up" => PositiveHeaveInput::Up,
            "down" => PositiveHeaveInput::Down,
        });
        assert_vocabulary!(PositiveRollInput {
            "starboard_down" => PositiveRollInput::StarboardDown,
            "port_down" => PositiveRollInput::PortDown,
        });
        assert_vocabulary!(PositivePitchInput {
            "bow_down" => PositivePitchInput::BowDown,
            "bow_up" => PositivePitchInput::BowUp,
        });
        assert_vocabulary!(PositiveYawInput {
            "bow_to_port" => PositiveYawInput::BowToPort,
            "bow_to_starboard" => PositiveYawInput::BowToStarboard,
        });
        assert_vocabulary!(RotationPerInput {
            "wave_amplitude" => RotationPerInput::WaveAmplitude,
            "wave_slope" => RotationPerInput::WaveSlope,
        });
        assert_vocabulary!(RaoPerInput {
            "wave_amplitude" => RaoPerInput::WaveAmplitude,
            "wave_height" => RaoPerInput::WaveHeight,
        });
        assert_vocabulary!(LengthUnitInput { "m" => LengthUnitInput::M });
        assert_vocabulary!(FrequencyAxisInput {
            "wave_frequency_rad_s" => FrequencyAxisInput::WaveFrequencyRadS,
            "wave_frequency_hz" => FrequencyAxisInput::WaveFrequencyHz,
            "wave_period_s" => FrequencyAxisInput::WavePeriodS,
        });
        assert_vocabulary!(RaoKindInput {
            "displacement" => RaoKindInput::Displacement,
            "velocity" => RaoKindInput::Velocity,
            "acceleration" => RaoKindInput::Acceleration,
        });
        assert_vocabulary!(RaoFrameInput {
            "translating_equilibrium" => RaoFrameInput::TranslatingEquilibrium,
        });
        assert_vocabulary!(OutsideRangeInput {
            "zero" => OutsideRangeInput::Zero,
            "raft" => OutsideRangeInput::Raft,
            "reject" => OutsideRangeInput::Reject,
        });
    }

    #[test]
    fn every_climate_and_case_word_of_the_spec_reads_and_no_other() {
        // The vocabulary of docs/spectral-method.md §4, §8.1, §9.1 and §12.2.
        assert_vocabulary!(WaveClimatePresetInput {
            "iacs_rec34_north_atlantic" => WaveClimatePresetInput::IacsRec34NorthAtlantic,
        });
        assert_vocabulary!(PeriodParameterInput {
            "tz" => PeriodParameterInput::Tz,
            "tp" => PeriodParameterInput::Tp,
        });
        assert_vocabulary!(GammaRuleInput { "dnv" => GammaRuleInput::Dnv });
        assert_vocabulary!(JonswapNormalisationInput {
            "dnv" => JonswapNormalisationInput::Dnv,
            "exact" => JonswapNormalisationInput::Exact,
        });
        assert_vocabulary!(WeightingInput {
            "cycles" => WeightingInput::Cycles,
            "time" => WeightingInput::Time,
        });
        assert_vocabulary!(SpectralOutputInput {
            "trend_probabilities" => SpectralOutputInput::TrendProbabilities,
            "design_waves" => SpectralOutputInput::DesignWaves,
            "concurrent_values" => SpectralOutputInput::ConcurrentValues,
            "motion_statistics" => SpectralOutputInput::MotionStatistics,
        });
        assert_vocabulary!(DirectionalTrendInput {
            "slide_forward" => DirectionalTrendInput::SlideForward,
            "slide_aft" => DirectionalTrendInput::SlideAft,
            "slide_port" => DirectionalTrendInput::SlidePort,
            "slide_starboard" => DirectionalTrendInput::SlideStarboard,
            "lift" => DirectionalTrendInput::Lift,
            "tip_port" => DirectionalTrendInput::TipPort,
            "tip_starboard" => DirectionalTrendInput::TipStarboard,
            "tip_forward" => DirectionalTrendInput::TipForward,
            "tip_aft" => DirectionalTrendInput::TipAft,
            "twist_counterclockwise" => DirectionalTrendInput::TwistCounterclockwise,
            "twist_clockwise" => DirectionalTrendInput::TwistClockwise,
        });
    }

    /// `[heading][frequency]` arrays of 3 headings × 5 frequencies, all `value`.
    fn grid(value: f64) -> Value {
        json!(vec![vec![value; 5]; 3])
    }

    /// The values of all six degrees of freedom, each `{first, second}` (`amplitude` and
    /// `phase`, or `re` and `im`).
    fn six_values(first: &str, second: &str) -> Value {
        let one = json!({first: grid(1.0), second: grid(0.0)});
        json!({"surge": one, "sway": one, "heave": one, "roll": one, "pitch": one, "yaw": one})
    }

    /// A table shaped like the example of docs/spectral-method.md §12.2: a from-angle table,
    /// 0 = head seas, 90 = from starboard, the starboard half, amplitude and phase.
    pub(in crate::api::wire) fn table_json() -> Value {
        json!({
            "source": "table", "speed_knots": 22.0, "heading_zero": "head_seas",
            "heading_positive_rotation": "clockwise_from_above", "heading_unit": "deg",
            "heading_of_beam_sea_from_starboard": 90.0, "headings_provided": "starboard_half",
            "value_format": "amplitude_phase", "phase_sense": "lag", "phase_unit": "deg",
            "phase_reference_event": "crest",
            "motion_reference_point_m": {"x": 0.0, "y": 0.0, "z": 0.0},
            "phase_origin_m": {"x": 0.0, "y": 0.0, "z": 0.0},
            "positive_directions": {"surge": "forward", "sway": "port", "heave": "up",
                "roll": "starboard_down", "pitch": "bow_down", "yaw": "bow_to_port"},
            "rotation_unit": "deg", "rotation_per": "wave_amplitude", "per": "wave_amplitude",
            "length_unit": "m", "frequency_axis": "wave_frequency_rad_s", "kind": "displacement",
            "frame": "translating_equilibrium", "outside_range": "raft",
            "frequencies": [0.2, 0.4, 0.6, 0.8, 1.0], "headings": [0.0, 90.0, 180.0],
            "values": six_values("amplitude", "phase"),
        })
    }

    /// `value` without its `source`, as the table variant reads it once the tag is taken.
    fn without_source(mut value: Value) -> Value {
        value.as_object_mut().unwrap().remove("source");
        value
    }

    #[test]
    fn a_table_like_the_spec_example_reads_with_every_convention() {
        let RaosInput::Table(table) = read::<RaosInput>(&table_json()).unwrap() else {
            panic!("a table");
        };
        assert_eq!(table.cross_checks, CrossChecksInput::Enforce, "the default");
        assert_eq!(table.heading_zero, HeadingZeroInput::HeadSeas);
        assert_eq!(
            table.heading_positive_rotation,
            HeadingRotationInput::ClockwiseFromAbove
        );
        assert_eq!(
            table.headings_provided,
            HeadingsProvidedInput::StarboardHalf
        );
        assert_eq!(table.phase_sense, Some(PhaseSenseInput::Lag));
        assert_eq!(table.phase_unit, Some(AngleUnitInput::Deg));
        assert_eq!(table.time_dependence, None);
        assert_eq!(
            table.positive_directions.roll,
            PositiveRollInput::StarboardDown
        );
        assert_eq!(table.outside_range, OutsideRangeInput::Raft);
        assert_eq!(table.speed_knots, 22.0);
        assert_eq!(table.frequencies, [0.2, 0.4, 0.6, 0.8, 1.0]);
        assert_eq!(table.headings, [0.0, 90.0, 180.0]);
        let pitch = &table.values.pitch;
        assert_eq!(
            pitch.amplitude.as_ref().unwrap().len(),
            3,
            "one row per heading"
        );
        assert_eq!(
            pitch.phase.as_ref().unwrap()[2].len(),
            5,
            "one column per frequency"
        );
        assert!(pitch.re.is_none() && pitch.im.is_none());
    }

    #[test]
    fn real_and_imaginary_values_read_with_their_time_dependence() {
        let mut table = table_json();
        let fields = table.as_object_mut().unwrap();
        fields.remove("phase_sense");
        fields.remove("phase_unit");
        fields.insert("value_format".into(), json!("real_imaginary"));
        fields.insert("time_dependence".into(), json!("exp_minus_i_omega_t"));
        fields.insert("cross_checks".into(), json!("warn"));
        fields.insert("values".into(), six_values("re", "im"));
        let RaosInput::Table(table) = read::<RaosInput>(&table).unwrap() else {
            panic!("a table");
        };
        assert_eq!(table.value_format, RaoValueFormatInput::RealImaginary);
        assert_eq!(
            table.time_dependence,
            Some(TimeDependenceInput::ExpMinusIOmegaT)
        );
        assert_eq!(table.cross_checks, CrossChecksInput::Warn);
        assert_eq!(table.values.yaw.re.as_ref().unwrap()[1][4], 1.0);
        assert!(table.values.yaw.amplitude.is_none());
    }

    #[test]
    fn a_closed_form_like_the_spec_example_reads() {
        let raos =
            json!({"source": "closed_form", "roll_period_s": 20.0, "roll_damping_ratio": 0.08});
        let RaosInput::ClosedForm(closed_form) = read::<RaosInput>(&raos).unwrap() else {
            panic!("a closed form");
        };
        assert_eq!(closed_form.roll_period_s, Some(20.0));
        assert_eq!(closed_form.roll_damping_ratio, 0.08);
        // The roll period is optional (it then comes from GM), the damping ratio is not.
        let without_period = json!({"source": "closed_form", "roll_damping_ratio": 0.1});
        let RaosInput::ClosedForm(closed_form) = read::<RaosInput>(&without_period).unwrap() else {
            panic!("a closed form");
        };
        assert_eq!(closed_form.roll_period_s, None);
        let (_, message) =
            read::<RaosInput>(&json!({"source": "closed_form", "roll_period_s": 12})).unwrap_err();
        assert_eq!(message, "missing field `roll_damping_ratio`");
        // The cross-checks are a table's: the closed form passes them by construction.
        let (_, message) = read::<RaosInput>(&json!({"source": "closed_form",
            "roll_damping_ratio": 0.1, "cross_checks": "warn"}))
        .unwrap_err();
        assert!(
            message.starts_with("unknown field `cross_checks`"),
            "{message}"
        );
    }

    #[test]
    fn the_rao_union_is_documented_as_tagged_by_source() {
        // Each member of the schema's oneOf is a table or a closed form with a one-word
        // `source`: the boxed table is documented as the table itself.
        let schema = serde_json::to_value(<RaosInput as utoipa::PartialSchema>::schema()).unwrap();
        let members: Vec<(String, String)> = schema["oneOf"]
            .as_array()
            .unwrap()
            .iter()
            .map(|member| {
                let parts = &member["allOf"];
                (
                    parts[0]["$ref"].as_str().unwrap().to_owned(),
                    parts[1]["properties"]["source"]["enum"][0]
                        .as_str()
                        .unwrap()
                        .to_owned(),
                )
            })
            .collect();
        assert_eq!(
            members,
            [
                (
                    "#/components/schemas/RaoTableInput".to_owned(),
                    "table".to_owned()
                ),
                (
                    "#/components/schemas/ClosedFormRaosInput".to_owned(),
                    "closed_form".to_owned()
                )
            ]
        );
    }

    #[test]
    fn a_missing_or_unknown_source_is_refused() {
        let (_, message) = read::<RaosInput>(&without_source(table_json())).unwrap_err();
        assert_eq!(message, "missing field `source`");
        let (_, message) =
            read::<RaosInput>(&json!({"source": "strip_theory", "roll_damping_ratio": 0.1}))
                .unwrap_err();
        assert!(
            message
                .starts_with("unknown variant `strip_theory`, expected `table` or `closed_form`"),
            "{message}"
        );
    }

    #[test]
    fn a_table_error_is_located_at_its_field() {
        // Read as the table variant alone, as the parse layer does inside a tagged union.
        let table = without_source(table_json());
        let with = |pointer: &str, value: Value| {
            let mut changed = table.clone();
            *changed.pointer_mut(pointer).unwrap() = value;
            read::<RaoTableInput>(&changed).unwrap_err()
        };
        let (pointer, message) = with("/heading_zero", json!("bow_seas"));
        assert_eq!(pointer, "/heading_zero");
        assert!(
            message.starts_with("unknown variant `bow_seas`"),
            "{message}"
        );
        let (pointer, message) = with("/length_unit", json!("ft"));
        assert_eq!(pointer, "/length_unit");
        assert_eq!(message, "unknown variant `ft`, expected `m`");
        let (pointer, message) = with("/positive_directions/yaw", json!("bow_to_stbd"));
        assert_eq!(pointer, "/positive_directions/yaw");
        assert!(
            message.starts_with("unknown variant `bow_to_stbd`"),
            "{message}"
        );
        let (pointer, _) = with("/values/roll/amplitude/2/4", json!("large"));
        assert_eq!(pointer, "/values/roll/amplitude/2/4");
        // A flat list where rows per heading are expected.
        let (pointer, _) = with("/values/heave/phase", json!([0.0, 0.0, 0.0]));
        assert_eq!(pointer, "/values/heave/phase/0");
    }

    #[test]
    fn every_convention_of_a_table_is_required() {
        // No convention has a default (§2.2); only cross_checks does, and the three whose
        // presence depends on value_format are left to the value checks.
        let optional = [
            "source",
            "cross_checks",
            "phase_sense",
            "phase_unit",
            "time_dependence",
        ];
        let table = table_json();
        for field in table.as_object().unwrap().keys() {
            let mut without = without_source(table.clone());
            let present = without.as_object_mut().unwrap().remove(field).is_some();
            let outcome = read::<RaoTableInput>(&without);
            if optional.contains(&field.as_str()) {
                assert!(outcome.is_ok(), "{field}: {outcome:?}");
            } else {
                assert!(present);
                let (_, message) = outcome.unwrap_err();
                assert_eq!(message, format!("missing field `{field}`"));
            }
        }
        // Each of the six degrees of freedom, and each of the six positive directions.
        for degree_of_freedom in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
            for object in ["/values", "/positive_directions"] {
                let mut without = without_source(table.clone());
                let fields = without
                    .pointer_mut(object)
                    .unwrap()
                    .as_object_mut()
                    .unwrap();
                fields.remove(degree_of_freedom);
                let (pointer, message) = read::<RaoTableInput>(&without).unwrap_err();
                assert_eq!(pointer, object);
                assert_eq!(message, format!("missing field `{degree_of_freedom}`"));
            }
        }
    }

    #[test]
    fn unknown_keys_and_arrays_for_objects_are_refused() {
        let mut table = without_source(table_json());
        table["values"]["surge"]["magnitude"] = grid(1.0);
        let (pointer, message) = read::<RaoTableInput>(&table).unwrap_err();
        assert_eq!(pointer, "/values/surge/magnitude");
        assert!(
            message.starts_with("unknown field `magnitude`"),
            "{message}"
        );
        // serde's derive would read a struct from the list of its values in order.
        let listed = json!([
            "forward",
            "port",
            "up",
            "starboard_down",
            "bow_down",
            "bow_to_port"
        ]);
        assert!(read::<PositiveDirectionsInput>(&listed).is_err());
        assert!(read::<ScatterInput>(&json!(["tz", [1.0], [5.0], [[1.0]]])).is_err());
    }

    #[test]
    fn the_preset_climate_of_the_spec_example_reads_with_its_override() {
        let climate = json!({"preset": "iacs_rec34_north_atlantic", "speed_knots": 22.0});
        let climate = read::<WaveClimateInput>(&climate).unwrap();
        assert_eq!(
            climate.preset,
            Some(WaveClimatePresetInput::IacsRec34NorthAtlantic)
        );
        assert_eq!(climate.speed_knots, Some(22.0));
        assert!(climate.scatter.is_none() && climate.spectrum.is_none());
        assert!(climate.spreading.is_none() && climate.main_headings.is_none());
        assert!(climate.spreading_step_deg.is_none() && climate.water_depth_m.is_none());
    }

    #[test]
    fn a_scatter_climate_reads_with_every_part() {
        let climate = json!({
            "scatter": {"period_parameter": "tp", "hs_m": [1.0, 3.0], "period_s": [6.0, 8.0, 10.0],
                "occurrences": [[1.0, 2.0, 0.0], [0.5, 4.0, 1.0]]},
            "spectrum": {"type": "jonswap", "gamma": 3.3, "normalisation": "exact"},
            "spreading": {"type": "cos_2s", "s": 15},
            "spreading_step_deg": 15.0,
            "main_headings": [{"heading_deg": 0.0, "probability": 0.25},
                              {"heading_deg": 180.0, "probability": 0.75}],
            "speed_knots": 12.0,
            // Read, so that the value checks can refuse it at its pointer.
            "water_depth_m": 50.0,
        });
        let climate = read::<WaveClimateInput>(&climate).unwrap();
        let scatter = climate.scatter.unwrap();
        assert_eq!(scatter.period_parameter, PeriodParameterInput::Tp);
        assert_eq!(scatter.occurrences[1], [0.5, 4.0, 1.0]);
        let Some(SpectrumInput::Jonswap(jonswap)) = climate.spectrum else {
            panic!("JONSWAP");
        };
        assert_eq!(jonswap.gamma, JonswapGammaInput::Value(3.3));
        assert_eq!(jonswap.normalisation, JonswapNormalisationInput::Exact);
        let Some(SpreadingInput::Cos2s(spreading)) = climate.spreading else {
            panic!("cos-2s");
        };
        assert_eq!(spreading.s, 15.0);
        let Some(MainHeadingsInput::List(headings)) = climate.main_headings else {
            panic!("a list");
        };
        assert_eq!(headings[1].heading_deg, 180.0);
        assert_eq!(headings[1].probability, 0.75);
        assert_eq!(climate.water_depth_m, Some(50.0));
    }

    #[test]
    fn gamma_is_a_number_or_the_dnv_rule() {
        let gamma = |value: Value| read::<JonswapGammaInput>(&value);
        assert_eq!(gamma(json!(3)).unwrap(), JonswapGammaInput::Value(3.0));
        assert_eq!(gamma(json!(3.3)).unwrap(), JonswapGammaInput::Value(3.3));
        assert_eq!(
            gamma(json!("dnv")).unwrap(),
            JonswapGammaInput::Rule(GammaRuleInput::Dnv)
        );
        let (_, message) = gamma(json!("DNV")).unwrap_err();
        assert_eq!(
            message,
            "invalid value: string \"DNV\", expected a number or \"dnv\""
        );
        let (_, message) = gamma(json!(true)).unwrap_err();
        assert_eq!(
            message,
            "invalid type: boolean `true`, expected a number or \"dnv\""
        );
    }

    #[test]
    fn spectra_and_spreadings_read_by_type_and_refuse_stray_parameters() {
        let spectrum = read::<SpectrumInput>(&json!({"type": "pierson_moskowitz"})).unwrap();
        assert!(matches!(spectrum, SpectrumInput::PiersonMoskowitz(_)));
        // A unit variant would take any field silently; the empty struct refuses them.
        let stray = json!({"type": "pierson_moskowitz", "gamma": 3.3});
        let (_, message) = read::<SpectrumInput>(&stray).unwrap_err();
        assert!(message.starts_with("unknown field `gamma`"), "{message}");
        let (_, message) =
            read::<SpectrumInput>(&json!({"type": "jonswap", "gamma": "dnv"})).unwrap_err();
        assert_eq!(message, "missing field `normalisation`");
        let none = read::<SpreadingInput>(&json!({"type": "none"})).unwrap();
        assert!(matches!(none, SpreadingInput::None(_)));
        let stray = json!({"type": "none", "n": 2});
        assert!(read::<SpreadingInput>(&stray).is_err());
        let SpreadingInput::CosN(cos_n) = read(&json!({"type": "cos_n", "n": 2})).unwrap() else {
            panic!("cosⁿ");
        };
        assert_eq!(cos_n.n, 2.0);
        // cos_2s is spelled with its underscore, as the spec writes it.
        assert!(read::<SpreadingInput>(&json!({"type": "cos2s", "s": 1})).is_err());
    }

    #[test]
    fn main_headings_are_equally_spaced_or_listed_and_errors_point_inside() {
        let MainHeadingsInput::EquallySpaced(spaced) =
            read(&json!({"equally_spaced": 12})).unwrap()
        else {
            panic!("equally spaced");
        };
        assert_eq!(spaced.equally_spaced, 12);
        let listed = json!([{"heading_deg": 90, "probability": 1}]);
        let MainHeadingsInput::List(headings) = read(&listed).unwrap() else {
            panic!("a list");
        };
        assert_eq!(headings.len(), 1);
        let bad = json!([{"heading_deg": 90, "probability": 0.5},
                         {"heading_deg": 270, "probability": "half"}]);
        let (pointer, _) = read::<MainHeadingsInput>(&bad).unwrap_err();
        assert_eq!(pointer, "/1/probability");
        let (pointer, message) =
            read::<MainHeadingsInput>(&json!({"equally_spaced": 12, "offset_deg": 15}))
                .unwrap_err();
        assert_eq!(pointer, "/offset_deg");
        assert!(
            message.starts_with("unknown field `offset_deg`"),
            "{message}"
        );
        let (_, message) = read::<MainHeadingsInput>(&json!(12)).unwrap_err();
        assert!(message.starts_with("invalid type: integer `12`, expected an object"));
    }

    /// A load case buffers its fields before reading them (an internally tagged union), as
    /// `load_cases/N` does: the hand-written readers must work on that buffer too.
    #[derive(Debug, Deserialize)]
    #[serde(tag = "type", rename_all = "snake_case")]
    enum Buffered {
        Spectral(SpectralCaseInput),
    }

    #[test]
    fn the_spectral_case_of_the_spec_example_reads_inside_a_tagged_union() {
        let case = json!({"id": "na", "type": "spectral",
            "wave_climate": {"preset": "iacs_rec34_north_atlantic", "speed_knots": 22.0,
                "spectrum": {"type": "jonswap", "gamma": 2, "normalisation": "dnv"},
                "main_headings": {"equally_spaced": 4}},
            "exceedance_probability_per_cycle": 1e-8, "weighting": "cycles",
            "outputs": ["trend_probabilities", "design_waves", "concurrent_values"]});
        let Buffered::Spectral(case) = serde_json::from_value(case).unwrap();
        assert_eq!(case.id, "na");
        assert_eq!(case.exceedance_probability_per_cycle, Some(1e-8));
        assert_eq!(case.return_period_years, None);
        assert_eq!(case.weighting, WeightingInput::Cycles);
        assert_eq!(
            case.outputs.unwrap(),
            [
                SpectralOutputInput::TrendProbabilities,
                SpectralOutputInput::DesignWaves,
                SpectralOutputInput::ConcurrentValues
            ]
        );
        let Some(SpectrumInput::Jonswap(jonswap)) = case.wave_climate.spectrum else {
            panic!("JONSWAP");
        };
        assert_eq!(jonswap.gamma, JonswapGammaInput::Value(2.0));
        assert!(matches!(
            case.wave_climate.main_headings,
            Some(MainHeadingsInput::EquallySpaced(
                EquallySpacedHeadingsInput { equally_spaced: 4 }
            ))
        ));
    }

    #[test]
    fn a_spectral_case_has_its_defaults_absent_and_refuses_unknown_outputs() {
        let minimal = json!({"id": "lt", "wave_climate": {"preset": "iacs_rec34_north_atlantic"}});
        let case = read::<SpectralCaseInput>(&minimal).unwrap();
        assert_eq!(case.weighting, WeightingInput::Cycles);
        assert!(case.exceedance_probability_per_cycle.is_none());
        assert!(case.design_life_years.is_none() && case.outputs.is_none());
        assert!(case.trends.is_none() && case.horizontal_direction_step_deg.is_none());
        let mut with_return_period = minimal.clone();
        with_return_period["return_period_years"] = json!(25);
        with_return_period["weighting"] = json!("time");
        with_return_period["trends"] = json!(["slide_port", "tip_starboard"]);
        let case = read::<SpectralCaseInput>(&with_return_period).unwrap();
        assert_eq!(case.return_period_years, Some(25.0));
        assert_eq!(case.weighting, WeightingInput::Time);
        assert_eq!(
            case.trends.unwrap(),
            [
                DirectionalTrendInput::SlidePort,
                DirectionalTrendInput::TipStarboard
            ]
        );
        let mut unknown = minimal;
        unknown["outputs"] = json!(["trend_probabilities", "edw"]);
        let (pointer, message) = read::<SpectralCaseInput>(&unknown).unwrap_err();
        assert_eq!(pointer, "/outputs/1");
        assert!(message.starts_with("unknown variant `edw`"), "{message}");
    }

    #[test]
    fn a_sea_state_case_reads_with_its_defaults_absent() {
        let case = json!({"id": "storm", "significant_wave_height_m": 9.5,
            "zero_upcrossing_period_s": 10.5, "spectrum": {"type": "pierson_moskowitz"},
            "heading_deg": 135.0, "speed_knots": 5.0});
        let case = read::<SeaStateCaseInput>(&case).unwrap();
        assert_eq!(case.significant_wave_height_m, 9.5);
        assert_eq!(case.zero_upcrossing_period_s, Some(10.5));
        assert_eq!(case.peak_period_s, None);
        assert_eq!(case.heading_deg, 135.0);
        assert!(case.spreading.is_none() && case.spreading_step_deg.is_none());
        assert!(case.duration_h.is_none() && case.trends.is_none());
        // The spectrum and the speed are required (§12.2).
        let (_, message) = read::<SeaStateCaseInput>(&json!({"id": "s",
            "significant_wave_height_m": 2, "peak_period_s": 8, "heading_deg": 0,
            "speed_knots": 0}))
        .unwrap_err();
        assert_eq!(message, "missing field `spectrum`");
    }

    #[test]
    fn the_regular_wave_case_of_the_spec_example_reads() {
        let case = json!({"id": "rw", "amplitude_m": 4.0, "period_s": 14.0,
            "heading_deg": 90.0, "speed_knots": 5.0});
        let case = read::<RegularWaveCaseInput>(&case).unwrap();
        assert_eq!(case.id, "rw");
        assert_eq!(case.amplitude_m, 4.0);
        assert_eq!(case.period_s, 14.0);
        assert_eq!(case.heading_deg, 90.0);
        assert_eq!(case.speed_knots, 5.0);
        assert_eq!(case.phase_step_deg, None);
        let (_, message) = read::<RegularWaveCaseInput>(&json!({"id": "rw", "amplitude_m": 4,
            "period_s": 14, "heading_deg": 90}))
        .unwrap_err();
        assert_eq!(message, "missing field `speed_knots`");
    }

    #[test]
    fn a_motion_statistics_request_reads_with_default_options() {
        let body = json!({"ship": {"length_pp_m": 386.0},
            "wave_climate": {"preset": "iacs_rec34_north_atlantic"},
            "return_period_years": 20});
        let request = read::<MotionStatisticsRequest>(&body).unwrap();
        assert_eq!(request.ship.length_pp_m, Some(386.0));
        assert_eq!(request.return_period_years, Some(20.0));
        assert_eq!(request.weighting, WeightingInput::Cycles);
        assert_eq!(request.options.gravity_m_s2, 9.81);
        assert!(!request.options.echo_canonical_raos);
        let mut echoed = body;
        echoed["options"] = json!({"echo_canonical_raos": true});
        let request = read::<MotionStatisticsRequest>(&echoed).unwrap();
        assert!(request.options.echo_canonical_raos);
        assert_eq!(
            request.options.gravity_m_s2, 9.81,
            "the other option keeps its default"
        );
        let (_, message) = read::<MotionStatisticsRequest>(&json!({"ship": {}})).unwrap_err();
        assert_eq!(message, "missing field `wave_climate`");
    }
}
