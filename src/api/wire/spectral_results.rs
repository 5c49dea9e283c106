//! The spectral method out (`docs/spectral-method.md` §12.3, §12.4): `ship_raos`, the
//! resolved `spectral_cases`, the statistics of a point's specific force on
//! `POST /v1/accelerations`, the `warnings`, and the answer of `POST /v1/motion-statistics`.
//!
//! A part that only some kinds or sources have is a nullable field, always present, rather
//! than an untagged union: `type` (or `source`) says which parts are filled, and generated
//! clients get one plain class per part. Nothing is rounded.

use serde::Serialize;
use utoipa::ToSchema;

use super::{
    AngleUnitInput, Coordinates, CrossChecksInput, FrequencyAxisInput, HeadingRotationInput,
    HeadingZeroInput, HeadingsProvidedInput, JonswapNormalisationInput, LengthUnitInput,
    OutsideRangeInput, PeriodParameterInput, PhaseReferenceEventInput, PhaseSenseInput,
    PositiveDirectionsInput, RaoFrameInput, RaoKindInput, RaoPerInput, RaoTableInput,
    RaoValueFormatInput, RotationPerInput, SourceOutput, TimeDependenceInput,
    WaveClimatePresetInput, WeightingInput,
};

// §12.3 and §12.4: `ship_raos`.

/// Where a ship's RAOs come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RaoSourceOutput {
    /// A supplier's table (§2).
    Table,
    /// The closed-form estimate (§3).
    ClosedForm,
}

/// Where the closed form's natural roll period comes from (§3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RollPeriodOriginOutput {
    /// `ship.raos.roll_period_s`, given.
    Request,
    /// T_n = 2.3·π·k_r/√(g·GM) from `ship.gm_m` and the roll radius of gyration k_r.
    GmFormula,
}

/// The ship's RAOs as used (§12.3, §12.4): where they come from, what was declared, how they
/// passed the cross-checks and how well the table covers the sea states.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct ShipRaosOutput {
    /// A table or the closed form.
    pub source: RaoSourceOutput,
    /// The standard or method, e.g. that the closed form is an estimate for preliminary
    /// planning, not a seakeeping calculation.
    pub standard: String,
    /// How the implementation was established and checked.
    pub provenance: String,
    /// The table's speed, in knots; null for the closed form, evaluated at each case's speed.
    #[schema(required = true)]
    pub speed_knots: Option<f64>,
    /// R, the point the canonical RAOs refer to (`ship.motion_reference_m`), in m.
    pub reference_m: Coordinates,
    /// The closed form's inputs as used; null for a table.
    #[schema(required = true)]
    pub closed_form: Option<ClosedFormRaosOutput>,
    /// The table's declared conventions, echoed; null for the closed form.
    #[schema(required = true)]
    pub conventions: Option<RaoConventionsOutput>,
    /// The long-wave and mirror checks of a table (§2.4), whatever `cross_checks` says; null
    /// for the closed form, which passes them by construction.
    #[schema(required = true)]
    pub checks: Option<RaoChecksOutput>,
    /// How much wave energy falls outside the table's frequencies; null for the closed form.
    #[schema(required = true)]
    pub coverage: Option<RaoCoverageOutput>,
    /// The canonical table, with `options.echo_canonical_raos: true` and a table; else null.
    #[schema(required = true)]
    pub canonical: Option<CanonicalRaosOutput>,
}

/// The closed form's inputs as used (§3).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct ClosedFormRaosOutput {
    /// L, in m.
    pub length_pp_m: f64,
    /// B, in m.
    pub breadth_m: f64,
    /// T, in m.
    pub draught_m: f64,
    /// C_B, dimensionless.
    pub block_coefficient: f64,
    /// The natural roll period T_n used, in s.
    pub roll_period_s: f64,
    /// Where T_n comes from.
    pub roll_period_origin: RollPeriodOriginOutput,
    /// GM, in m, when T_n comes from it; else null.
    #[schema(required = true)]
    pub gm_m: Option<f64>,
    /// k_r, in m, when T_n comes from GM; else null.
    #[schema(required = true)]
    pub roll_radius_of_gyration_m: Option<f64>,
    /// The roll damping ratio ζ, dimensionless.
    pub roll_damping_ratio: f64,
}

/// An RAO table's declared conventions (§2.2), as given.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RaoConventionsOutput {
    /// `enforce` or `warn`.
    pub cross_checks: CrossChecksInput,
    /// The direction of the table's heading 0.
    pub heading_zero: HeadingZeroInput,
    /// The sense of the table's headings.
    pub heading_positive_rotation: HeadingRotationInput,
    /// The unit of the table's headings.
    pub heading_unit: AngleUnitInput,
    /// The table's heading of waves from the starboard beam, in `heading_unit`.
    pub heading_of_beam_sea_from_starboard: f64,
    /// The headings covered.
    pub headings_provided: HeadingsProvidedInput,
    /// `amplitude_phase` or `real_imaginary`.
    pub value_format: RaoValueFormatInput,
    /// Lead or lag (amplitude_phase); else null.
    #[schema(required = true)]
    pub phase_sense: Option<PhaseSenseInput>,
    /// The unit of the phases (amplitude_phase); else null.
    #[schema(required = true)]
    pub phase_unit: Option<AngleUnitInput>,
    /// The time dependence (real_imaginary); else null.
    #[schema(required = true)]
    pub time_dependence: Option<TimeDependenceInput>,
    /// `crest` or `trough`.
    pub phase_reference_event: PhaseReferenceEventInput,
    /// The table's reference point R_t, in m.
    pub motion_reference_point_m: Coordinates,
    /// The table's phase origin, in m.
    pub phase_origin_m: Coordinates,
    /// The positive sense of each degree of freedom.
    pub positive_directions: PositiveDirectionsInput,
    /// The unit of the rotations.
    pub rotation_unit: AngleUnitInput,
    /// Per wave amplitude or per wave slope.
    pub rotation_per: RotationPerInput,
    /// Per wave amplitude or per wave height.
    pub per: RaoPerInput,
    /// `m`.
    pub length_unit: LengthUnitInput,
    /// What the frequencies are.
    pub frequency_axis: FrequencyAxisInput,
    /// Displacement, velocity or acceleration.
    pub kind: RaoKindInput,
    /// `translating_equilibrium`.
    pub frame: RaoFrameInput,
    /// The RAOs outside the table's band.
    pub outside_range: OutsideRangeInput,
}

impl From<&RaoTableInput> for RaoConventionsOutput {
    fn from(table: &RaoTableInput) -> Self {
        Self {
            cross_checks: table.cross_checks,
            heading_zero: table.heading_zero,
            heading_positive_rotation: table.heading_positive_rotation,
            heading_unit: table.heading_unit,
            heading_of_beam_sea_from_starboard: table.heading_of_beam_sea_from_starboard,
            headings_provided: table.headings_provided,
            value_format: table.value_format,
            phase_sense: table.phase_sense,
            phase_unit: table.phase_unit,
            time_dependence: table.time_dependence,
            phase_reference_event: table.phase_reference_event,
            motion_reference_point_m: table.motion_reference_point_m,
            phase_origin_m: table.phase_origin_m,
            positive_directions: table.positive_directions,
            rotation_unit: table.rotation_unit,
            rotation_per: table.rotation_per,
            per: table.per,
            length_unit: table.length_unit,
            frequency_axis: table.frequency_axis,
            kind: table.kind,
            frame: table.frame,
            outside_range: table.outside_range,
        }
    }
}

/// One of the six degrees of freedom of the ship at R.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum DegreeOfFreedomOutput {
    /// Along +x.
    Surge,
    /// Along +y.
    Sway,
    /// Along +z.
    Heave,
    /// About +x.
    Roll,
    /// About +y.
    Pitch,
    /// About +z.
    Yaw,
}

/// The outcome of a cross-check as a whole (§2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RaoCheckStatusOutput {
    /// Every item passes.
    Passed,
    /// Some item fails: a 422 with `cross_checks: enforce`, warnings `cross_check_failed`
    /// with `warn`.
    Failed,
    /// Not made: the long-wave check when the table's longest wave is shorter than 4 L, the
    /// mirror check for a half table or a reference point off the centre line.
    NotApplicable,
}

/// The cross-checks of a table (§2.4).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RaoChecksOutput {
    /// The long-wave check against the raft RAO (S2) at the lowest table frequency.
    pub long_wave: LongWaveCheckOutput,
    /// The mirror check of a full-circle table.
    pub mirror: MirrorCheckOutput,
}

/// The long-wave check (§2.4): at ω₁, each degree of freedom with a significant raft value
/// against it.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct LongWaveCheckOutput {
    /// Passed, failed, or not applicable (k₁·L > π/2).
    pub status: RaoCheckStatusOutput,
    /// ω₁, the lowest table frequency, in rad/s.
    pub frequency_rad_s: f64,
    /// k₁·L = ω₁²·L/g, dimensionless: the check applies when it is at most π/2.
    pub wave_number_times_length: f64,
    /// One per table heading and checked degree of freedom (heave always; surge and pitch
    /// where |cos β| ≥ 0.5; sway and roll where |sin β| ≥ 0.5); empty when not applicable.
    pub items: Vec<LongWaveCheckItemOutput>,
}

/// One degree of freedom at one heading of the long-wave check.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct LongWaveCheckItemOutput {
    /// The degree of freedom.
    pub degree_of_freedom: DegreeOfFreedomOutput,
    /// The canonical heading β, in degrees.
    pub heading_deg: f64,
    /// Re r, r = H_j(ω₁, β)/H_raft,j(ω₁, β), dimensionless: must be positive.
    pub ratio_re: f64,
    /// Im r, dimensionless.
    pub ratio_im: f64,
    /// |r|, dimensionless: must be in [`min_magnitude`, `max_magnitude`].
    pub ratio_magnitude: f64,
    /// 0.5 (surge, sway, heave) or 0.2 (roll, pitch).
    pub min_magnitude: f64,
    /// 1.5 (surge, sway, heave) or 5 (roll, pitch).
    pub max_magnitude: f64,
    /// Whether Re r > 0 and |r| is within the bounds.
    pub passed: bool,
}

/// The mirror check (§2.4): H_j(ω, 360° − β) against σ_j·H_j(ω, β), σ = (+1, −1, +1, −1, +1,
/// −1).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MirrorCheckOutput {
    /// Passed, failed, or not applicable (half table, reference point off the centre line).
    pub status: RaoCheckStatusOutput,
    /// One per degree of freedom and table heading whose mirror is tabulated; empty when not
    /// applicable.
    pub items: Vec<MirrorCheckItemOutput>,
}

/// One degree of freedom at one pair of mirror headings, at its worst frequency.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MirrorCheckItemOutput {
    /// The degree of freedom.
    pub degree_of_freedom: DegreeOfFreedomOutput,
    /// The canonical heading β, in degrees.
    pub heading_deg: f64,
    /// Its mirror 360° − β, in degrees.
    pub mirror_heading_deg: f64,
    /// The frequency of the largest difference, in rad/s.
    pub frequency_rad_s: f64,
    /// |H_j(ω, 360° − β) − σ_j·H_j(ω, β)| / max|H_j| there, dimensionless: must be at most
    /// 0.05.
    pub relative_difference: f64,
    /// Whether it is at most 0.05 at every frequency.
    pub passed: bool,
}

/// How much of the sea states' energy falls outside a table's frequencies (§2.3 step 7).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RaoCoverageOutput {
    /// ω₁, the lowest table frequency, in rad/s.
    pub min_frequency_rad_s: f64,
    /// ω_n, the highest table frequency, in rad/s.
    pub max_frequency_rad_s: f64,
    /// The largest fraction of a sea state's m0 outside [ω₁, ω_n], over every sea state used;
    /// above 0.001 a warning `energy_outside_table` is given.
    pub max_energy_outside_fraction: f64,
    /// What the RAOs are out there, as declared.
    pub outside_range: OutsideRangeInput,
}

/// The canonical table (§12.4): after §2.3 steps 1–5, at R, full circle.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CanonicalRaosOutput {
    /// The table's frequencies as ω, ascending, in rad/s.
    pub frequencies_rad_s: Vec<f64>,
    /// The canonical headings β, in degrees, ascending in [0, 360).
    pub headings_deg: Vec<f64>,
    /// The six RAOs, each `[heading][frequency]` in the order above.
    pub values: CanonicalRaoValuesOutput,
}

/// The six canonical RAOs, per unit wave amplitude, time dependence e^{+iω_e t}, lead over
/// the crest at R.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct CanonicalRaoValuesOutput {
    /// H1, in m/m.
    pub surge: ComplexTableOutput,
    /// H2, in m/m.
    pub sway: ComplexTableOutput,
    /// H3, in m/m.
    pub heave: ComplexTableOutput,
    /// H4, in rad/m.
    pub roll: ComplexTableOutput,
    /// H5, in rad/m.
    pub pitch: ComplexTableOutput,
    /// H6, in rad/m.
    pub yaw: ComplexTableOutput,
}

/// A complex table `[heading][frequency]`, by its real and imaginary parts.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct ComplexTableOutput {
    /// Real parts.
    pub re: Vec<Vec<f64>>,
    /// Imaginary parts.
    pub im: Vec<Vec<f64>>,
}

// §12.3: `spectral_cases`.

/// The kind of a spectral load case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SpectralKindOutput {
    /// Long term (§8).
    Spectral,
    /// Short term (§7).
    SeaState,
    /// A regular wave (§10.3).
    RegularWave,
}

/// Where a case's speed comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SpeedOriginOutput {
    /// The case's (or its climate's) `speed_knots`.
    Request,
    /// The preset's speed.
    Preset,
}

/// A wave spectrum's form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SpectrumTypeOutput {
    /// Pierson–Moskowitz (S11).
    PiersonMoskowitz,
    /// JONSWAP (S12).
    Jonswap,
}

/// Where a JONSWAP γ comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum GammaOriginOutput {
    /// The number given.
    Request,
    /// The DNV rule, per sea state from Tp/√Hs.
    Dnv,
}

/// A spectrum as used.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SpectrumOutput {
    /// Its form.
    #[serde(rename = "type")]
    pub kind: SpectrumTypeOutput,
    /// Where γ comes from (JONSWAP); else null.
    #[schema(required = true)]
    pub gamma_origin: Option<GammaOriginOutput>,
    /// The smallest γ used over the sea states, dimensionless (JONSWAP); else null.
    #[schema(required = true)]
    pub min_gamma: Option<f64>,
    /// The largest γ used over the sea states, dimensionless (equal to `min_gamma` for a
    /// given number); else null.
    #[schema(required = true)]
    pub max_gamma: Option<f64>,
    /// The scaling (JONSWAP); else null.
    #[schema(required = true)]
    pub normalisation: Option<JonswapNormalisationInput>,
}

/// A directional spreading's form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
pub enum SpreadingTypeOutput {
    /// Long-crested.
    #[serde(rename = "none")]
    None,
    /// cosⁿθ (S13).
    #[serde(rename = "cos_n")]
    CosN,
    /// cos^{2s}(θ/2) (S14).
    #[serde(rename = "cos_2s")]
    Cos2s,
}

/// A directional spreading as used.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SpreadingOutput {
    /// Its form.
    #[serde(rename = "type")]
    pub kind: SpreadingTypeOutput,
    /// The exponent n (cos_n); else null.
    #[schema(required = true)]
    pub n: Option<f64>,
    /// The exponent s (cos_2s); else null.
    #[schema(required = true)]
    pub s: Option<f64>,
}

/// A climate value a preset can supply (§8.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ClimateValueOutput {
    /// `spectrum`.
    Spectrum,
    /// `spreading`.
    Spreading,
    /// `spreading_step_deg`.
    SpreadingStepDeg,
    /// `main_headings`.
    MainHeadings,
    /// `speed_knots`.
    SpeedKnots,
}

/// A main heading as used.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MainHeadingOutput {
    /// β, in degrees.
    pub heading_deg: f64,
    /// Its probability p_k.
    pub probability: f64,
}

/// A wave climate as used (§4, §8.1).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct ResolvedClimateOutput {
    /// The preset; null for a scatter diagram.
    #[schema(required = true)]
    pub preset: Option<WaveClimatePresetInput>,
    /// The period of the sea states: Tz or Tp.
    pub period_parameter: PeriodParameterInput,
    /// The spectrum.
    pub spectrum: SpectrumOutput,
    /// The spreading.
    pub spreading: SpreadingOutput,
    /// The step of the spreading's discretisation, in degrees.
    pub spreading_step_deg: f64,
    /// The main headings with their probabilities.
    pub main_headings: Vec<MainHeadingOutput>,
    /// The sea states of non-zero probability.
    pub sea_state_count: usize,
    /// The cells: sea states of non-zero probability × main headings.
    pub cell_count: usize,
    /// The values that came from the preset rather than the request (empty for a scatter).
    pub from_preset: Vec<ClimateValueOutput>,
}

/// The calculation's frequency grid (§4.4).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct FrequencyGridOutput {
    /// ω_a, in rad/s.
    pub min_rad_s: f64,
    /// ω_b, in rad/s.
    pub max_rad_s: f64,
    /// The number of nodes.
    pub count: usize,
    /// The largest fraction of a sea state's m0 outside the grid (at most 0.001).
    pub max_energy_outside_fraction: f64,
}

/// The long-term exceedance level asked for (§8).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct ExceedanceOutput {
    /// q per cycle (default 10⁻⁸); null with a return period.
    #[schema(required = true)]
    pub exceedance_probability_per_cycle: Option<f64>,
    /// T_R, in years; null with a probability.
    #[schema(required = true)]
    pub return_period_years: Option<f64>,
    /// `cycles` or `time`.
    pub weighting: WeightingInput,
    /// The design life, in years; null on `POST /v1/motion-statistics`, which has none.
    #[schema(required = true)]
    pub design_life_years: Option<f64>,
}

/// A sea state as used (§7).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SeaStateOutput {
    /// Hs, in m.
    pub significant_wave_height_m: f64,
    /// The main heading β, in degrees.
    pub heading_deg: f64,
    /// The spectrum.
    pub spectrum: SpectrumOutput,
    /// The spreading.
    pub spreading: SpreadingOutput,
    /// The step of the spreading's discretisation, in degrees.
    pub spreading_step_deg: f64,
    /// The duration D, in h.
    pub duration_h: f64,
    /// m0 of the discretised wave spectrum, in m².
    pub m0_m2: f64,
    /// Tz = 2π√(m0/m2) of the discretised wave spectrum, in s.
    pub zero_upcrossing_period_s: f64,
    /// Tp of the discretised wave spectrum, in s.
    pub peak_period_s: f64,
}

/// A regular wave as used (§10.3).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RegularWaveOutput {
    /// a, in m.
    pub amplitude_m: f64,
    /// The wave period 2π/ω, in s.
    pub period_s: f64,
    /// β, in degrees.
    pub heading_deg: f64,
    /// ω, in rad/s.
    pub wave_frequency_rad_s: f64,
    /// λ = 2πg/ω², in m.
    pub wavelength_m: f64,
    /// 2a/λ, dimensionless.
    pub steepness: f64,
    /// ω_e = ω − ω²·U·cos β/g (S16), in rad/s; negative when the ship overtakes the wave.
    pub encounter_frequency_rad_s: f64,
    /// 2π/|ω_e|, in s; null when ω_e = 0.
    #[schema(required = true)]
    pub encounter_period_s: Option<f64>,
}

/// A spectral-kind case as resolved (§12.3 `spectral_cases`): `climate`, `frequency_grid`
/// and `exceedance` for `spectral`, `frequency_grid` and `sea_state` for `sea_state`,
/// `regular_wave` for `regular_wave`; the others null.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SpectralCaseOutput {
    /// The case's id; null on `POST /v1/motion-statistics`, whose body has no case.
    #[schema(required = true)]
    pub load_case_id: Option<String>,
    /// Its kind.
    #[serde(rename = "type")]
    pub kind: SpectralKindOutput,
    /// The ship's speed, in knots.
    pub speed_knots: f64,
    /// Where it comes from.
    pub speed_origin: SpeedOriginOutput,
    /// The wave climate (spectral); else null.
    #[schema(required = true)]
    pub climate: Option<ResolvedClimateOutput>,
    /// The frequency grid (spectral, sea_state); else null.
    #[schema(required = true)]
    pub frequency_grid: Option<FrequencyGridOutput>,
    /// The exceedance level (spectral); else null.
    #[schema(required = true)]
    pub exceedance: Option<ExceedanceOutput>,
    /// The sea state (sea_state); else null.
    #[schema(required = true)]
    pub sea_state: Option<SeaStateOutput>,
    /// The wave (regular_wave); else null.
    #[schema(required = true)]
    pub regular_wave: Option<RegularWaveOutput>,
    /// The twelve long-term motion statistics, when `outputs` asks for them; else null (and
    /// on `POST /v1/motion-statistics`, which gives them beside the case).
    #[schema(required = true)]
    pub motion_statistics: Option<MotionStatisticsOutput>,
    /// Their periods and contributions, with `motion_statistics`; else null.
    #[schema(required = true)]
    pub motion_statistics_details: Option<MotionStatisticsDetailsOutput>,
}

// §12.3: the statistics of a point's specific force on `POST /v1/accelerations`.

/// The statistics of the dynamic specific force at one point in one spectral-kind case.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SpectralPointOutput {
    /// The point's id.
    pub point_id: String,
    /// The load case's id.
    pub load_case_id: String,
    /// Its kind, which says which statistics each component has.
    #[serde(rename = "type")]
    pub kind: SpectralKindOutput,
    /// The dynamic part of the specific force f − (0, 0, −g) (S19), component by component.
    pub specific_force: SpectralSpecificForceOutput,
}

/// The statistics of each component of the dynamic specific force.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SpectralSpecificForceOutput {
    /// f_x, forward.
    pub x: SpectralComponentOutput,
    /// f_y, to port.
    pub y: SpectralComponentOutput,
    /// f_z, up.
    pub z: SpectralComponentOutput,
}

/// The statistics of one component: exactly one part is non-null, by the case's `type`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct SpectralComponentOutput {
    /// Long term (spectral); else null.
    #[schema(required = true)]
    pub long_term: Option<LongTermStatisticsOutput>,
    /// Short term (sea_state); else null.
    #[schema(required = true)]
    pub short_term: Option<ShortTermStatisticsOutput>,
    /// Amplitude and phase (regular_wave); else null.
    #[schema(required = true)]
    pub regular_wave: Option<RegularWaveResponseOutput>,
}

/// The long-term statistics of a specific-force component (§8).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct LongTermStatisticsOutput {
    /// x_q, the cycle amplitude exceeded with the case's probability (Q(x_q) = q) or once in
    /// its return period (n(x)·T_R = 1), in m/s².
    pub design_value_m_s2: f64,
    /// q, the case's probability per cycle; null with a return period.
    #[schema(required = true)]
    pub exceedance_probability_per_cycle: Option<f64>,
    /// T_R, in years; null with a probability.
    #[schema(required = true)]
    pub return_period_years: Option<f64>,
    /// 1/(T_R·n(0)), the probability per cycle of this response equivalent to the return
    /// period; null with a probability.
    #[schema(required = true)]
    pub equivalent_exceedance_probability_per_cycle: Option<f64>,
    /// `cycles` or `time`.
    pub weighting: WeightingInput,
    /// n(0), the response's expected cycles per year (S23).
    pub cycles_per_year: f64,
    /// Σ p_c / Σ p_c ν_c, in s (encounter time); null when no cell has a response.
    #[schema(required = true)]
    pub mean_zero_upcrossing_period_s: Option<f64>,
    /// The five cells contributing most to the exceedances of the design value, largest
    /// first.
    pub contributions: Vec<ContributionOutput>,
    /// What Q, the probability per cycle, means, in words and symbols (S22).
    pub definition: String,
}

/// A cell's share of the expected exceedances of a level (§8).
#[derive(Debug, Clone, Serialize, ToSchema)]
#[schema(example = json!({"hs_m": 9.5, "period_s": 11.5, "period_parameter": "tz",
    "main_heading_deg": 90.0, "share": 0.083}))]
pub struct ContributionOutput {
    /// The sea state's Hs, in m.
    pub hs_m: f64,
    /// The sea state's period, in s: Tz or Tp by `period_parameter`.
    pub period_s: f64,
    /// Which period `period_s` is.
    pub period_parameter: PeriodParameterInput,
    /// The cell's main heading β, in degrees.
    pub main_heading_deg: f64,
    /// p_c ν_c e^{−x²/(2m0_c)} / Σ (…), dimensionless.
    pub share: f64,
}

/// The short-term statistics of a specific-force component (§7), in encounter time.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct ShortTermStatisticsOutput {
    /// √m0, in m/s².
    pub standard_deviation_m_s2: f64,
    /// 2√m0, in m/s² (the significant double amplitude 4√m0 is not reported).
    pub significant_amplitude_m_s2: f64,
    /// Tz = 2π√(m0/m2), in s; null when m0 or m2 is 0.
    #[schema(required = true)]
    pub zero_upcrossing_period_s: Option<f64>,
    /// The duration D, in h.
    pub duration_h: f64,
    /// N = D/Tz (0 without a period).
    pub cycles_in_duration: f64,
    /// √(2m0·ln N), the mode of the maximum in D, in m/s²; null when N ≤ 1.
    #[schema(required = true)]
    pub most_probable_maximum_m_s2: Option<f64>,
    /// √m0·(√(2 ln N) + 0.5772/√(2 ln N)), in m/s²; null when N ≤ 1.
    #[schema(required = true)]
    pub expected_maximum_m_s2: Option<f64>,
    /// The zeroth spectral moment m0, in (m/s²)².
    pub m0_m2_s4: f64,
    /// The second spectral moment m2 (S21), in (m/s²)²/s².
    pub m2_m2_s6: f64,
}

/// A specific-force component in a regular wave (§10.3).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RegularWaveResponseOutput {
    /// a·|F|, its amplitude, in m/s².
    pub amplitude_m_s2: f64,
    /// arg F, its lead over the wave crest at R, in degrees.
    pub phase_deg: f64,
}

// §12.3: `warnings`.

/// What a spectral warning is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SpectralWarningCodeOutput {
    /// The closed-form RAOs are used: an estimate for preliminary planning (§3).
    ClosedFormRaos,
    /// A cross-check failed with `cross_checks: warn` (§2.4).
    CrossCheckFailed,
    /// The table's longest wave is shorter than 4 L: add longer waves (§2.4).
    LongWaveCheckNotApplicable,
    /// More than 0.1 % of a sea state's m0 lies outside the table's frequencies (§2.3).
    EnergyOutsideTable,
    /// A design wave is steeper than 1/10 (§10.1).
    SteepDesignWave,
    /// A design wave is steeper than 1/7 and would break (§10.1).
    BreakingDesignWave,
    /// A long-term roll exceeds 0.3 rad: the small-angle gravity term is unconservative for
    /// sliding (§15).
    LargeRoll,
}

/// A warning of the spectral method: the answer stands, but read it with this in mind.
#[derive(Debug, Clone, Serialize, ToSchema)]
#[schema(example = json!({"code": "closed_form_raos",
    "message": "the closed-form RAOs are an estimate for preliminary planning",
    "pointer": "/ship/raos"}))]
pub struct SpectralWarningOutput {
    /// What it is about.
    pub code: SpectralWarningCodeOutput,
    /// What it means and what to do, in words.
    pub message: String,
    /// The JSON pointer of the request field it concerns.
    pub pointer: String,
}

// §11 and §12.3: `POST /v1/motion-statistics`.

/// The twelve long-term motion statistics (§11) in the shape of `ship.motion_statistics`, so
/// that they can be pasted into a request unchanged.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MotionStatisticsOutput {
    /// Single amplitudes of motion.
    pub amplitudes: MotionAmplitudesOutput,
    /// Single amplitudes of acceleration.
    pub accelerations: MotionAccelerationsOutput,
}

/// Long-term single amplitudes of motion at R.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MotionAmplitudesOutput {
    /// Surge, in m.
    pub surge_m: f64,
    /// Sway, in m.
    pub sway_m: f64,
    /// Heave, in m.
    pub heave_m: f64,
    /// Roll Φ, in degrees.
    pub roll_deg: f64,
    /// Pitch Θ, in degrees.
    pub pitch_deg: f64,
    /// Yaw, in degrees.
    pub yaw_deg: f64,
}

/// Long-term single amplitudes of acceleration at R: of −ω_e²·H_j.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MotionAccelerationsOutput {
    /// A_surge, in m/s².
    pub surge_m_s2: f64,
    /// A_sway, in m/s².
    pub sway_m_s2: f64,
    /// A_heave, in m/s².
    pub heave_m_s2: f64,
    /// A_roll, in rad/s².
    pub roll_rad_s2: f64,
    /// A_pitch, in rad/s².
    pub pitch_rad_s2: f64,
    /// A_yaw, in rad/s².
    pub yaw_rad_s2: f64,
}

/// The unit of a motion statistic, as in its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
pub enum MotionQuantityUnitOutput {
    /// Metres.
    #[serde(rename = "m")]
    Metre,
    /// Degrees.
    #[serde(rename = "deg")]
    Degree,
    /// Metres per second squared.
    #[serde(rename = "m/s²")]
    MetrePerSecondSquared,
    /// Radians per second squared.
    #[serde(rename = "rad/s²")]
    RadianPerSecondSquared,
}

/// One motion statistic with what it comes from.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MotionStatisticsDetail {
    /// The design value, as in `motion_statistics`, in `unit`.
    pub value: f64,
    /// Its unit.
    pub unit: MotionQuantityUnitOutput,
    /// 1/(T_R·n(0)) of this response, with a return period; else null.
    #[schema(required = true)]
    pub equivalent_exceedance_probability_per_cycle: Option<f64>,
    /// Σ p_c / Σ p_c ν_c, in s (encounter time); null when no cell has a response.
    #[schema(required = true)]
    pub mean_zero_upcrossing_period_s: Option<f64>,
    /// The five cells contributing most to its exceedances, largest first.
    pub contributions: Vec<ContributionOutput>,
}

/// Each of the twelve motion statistics with what it comes from, by its name in
/// `motion_statistics`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MotionStatisticsDetailsOutput {
    /// `amplitudes.surge_m`.
    pub surge_m: MotionStatisticsDetail,
    /// `amplitudes.sway_m`.
    pub sway_m: MotionStatisticsDetail,
    /// `amplitudes.heave_m`.
    pub heave_m: MotionStatisticsDetail,
    /// `amplitudes.roll_deg`.
    pub roll_deg: MotionStatisticsDetail,
    /// `amplitudes.pitch_deg`.
    pub pitch_deg: MotionStatisticsDetail,
    /// `amplitudes.yaw_deg`.
    pub yaw_deg: MotionStatisticsDetail,
    /// `accelerations.surge_m_s2`.
    pub surge_m_s2: MotionStatisticsDetail,
    /// `accelerations.sway_m_s2`.
    pub sway_m_s2: MotionStatisticsDetail,
    /// `accelerations.heave_m_s2`.
    pub heave_m_s2: MotionStatisticsDetail,
    /// `accelerations.roll_rad_s2`.
    pub roll_rad_s2: MotionStatisticsDetail,
    /// `accelerations.pitch_rad_s2`.
    pub pitch_rad_s2: MotionStatisticsDetail,
    /// `accelerations.yaw_rad_s2`.
    pub yaw_rad_s2: MotionStatisticsDetail,
}

/// The answer of `POST /v1/motion-statistics` (§11, §12.3).
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct MotionStatisticsResponse {
    /// The twelve statistics, ready for `ship.motion_statistics`.
    pub motion_statistics: MotionStatisticsOutput,
    /// Each statistic's period and contributions.
    pub details: MotionStatisticsDetailsOutput,
    /// R, the point they refer to, in m.
    pub reference_m: Coordinates,
    /// The climate, grid and exceedance level as used.
    pub spectral_case: SpectralCaseOutput,
    /// The RAOs as used.
    pub ship_raos: ShipRaosOutput,
    /// The standard or method the numbers come from.
    pub source: SourceOutput,
    /// The warnings.
    pub warnings: Vec<SpectralWarningOutput>,
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    use serde_json::{Value, json};

    use super::*;
    use crate::api::wire::spectral::tests::table_json;
    use crate::api::wire::{MotionStatisticsInput, RaosInput, SpreadingInput};

    /// Asserts that `value` writes exactly the fields its schema lists, every one of them
    /// required (a null is written, not left out), and returns what it wrote.
    fn written_as_documented<T: Serialize + utoipa::PartialSchema>(value: &T) -> Value {
        let written = serde_json::to_value(value).unwrap();
        let schema = serde_json::to_value(T::schema()).unwrap();
        let keys = |object: &Value| -> BTreeSet<String> {
            object.as_object().unwrap().keys().cloned().collect()
        };
        let documented = keys(&schema["properties"]);
        assert_eq!(keys(&written), documented);
        let required: BTreeSet<String> = schema["required"]
            .as_array()
            .unwrap()
            .iter()
            .map(|name| name.as_str().unwrap().to_owned())
            .collect();
        assert_eq!(required, documented, "every field is always written");
        written
    }

    fn motion_statistics() -> MotionStatisticsOutput {
        MotionStatisticsOutput {
            amplitudes: MotionAmplitudesOutput {
                surge_m: 1.5,
                sway_m: 2.5,
                heave_m: 4.5,
                roll_deg: 22.0,
                pitch_deg: 6.0,
                yaw_deg: 3.0,
            },
            accelerations: MotionAccelerationsOutput {
                surge_m_s2: 0.8,
                sway_m_s2: 1.6,
                heave_m_s2: 2.9,
                roll_rad_s2: 0.12,
                pitch_rad_s2: 0.04,
                yaw_rad_s2: 0.02,
            },
        }
    }

    fn contribution() -> ContributionOutput {
        ContributionOutput {
            hs_m: 9.5,
            period_s: 11.5,
            period_parameter: PeriodParameterInput::Tz,
            main_heading_deg: 90.0,
            share: 0.083,
        }
    }

    fn detail(value: f64, unit: MotionQuantityUnitOutput) -> MotionStatisticsDetail {
        MotionStatisticsDetail {
            value,
            unit,
            equivalent_exceedance_probability_per_cycle: None,
            mean_zero_upcrossing_period_s: Some(9.0),
            contributions: vec![contribution()],
        }
    }

    fn details() -> MotionStatisticsDetailsOutput {
        use MotionQuantityUnitOutput::{
            Degree, Metre, MetrePerSecondSquared, RadianPerSecondSquared,
        };
        MotionStatisticsDetailsOutput {
            surge_m: detail(1.5, Metre),
            sway_m: detail(2.5, Metre),
            heave_m: detail(4.5, Metre),
            roll_deg: detail(22.0, Degree),
            pitch_deg: detail(6.0, Degree),
            yaw_deg: detail(3.0, Degree),
            surge_m_s2: detail(0.8, MetrePerSecondSquared),
            sway_m_s2: detail(1.6, MetrePerSecondSquared),
            heave_m_s2: detail(2.9, MetrePerSecondSquared),
            roll_rad_s2: detail(0.12, RadianPerSecondSquared),
            pitch_rad_s2: detail(0.04, RadianPerSecondSquared),
            yaw_rad_s2: detail(0.02, RadianPerSecondSquared),
        }
    }

    fn origin() -> Coordinates {
        Coordinates {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        }
    }

    fn pierson_moskowitz() -> SpectrumOutput {
        SpectrumOutput {
            kind: SpectrumTypeOutput::PiersonMoskowitz,
            gamma_origin: None,
            min_gamma: None,
            max_gamma: None,
            normalisation: None,
        }
    }

    fn cos_squared() -> SpreadingOutput {
        SpreadingOutput {
            kind: SpreadingTypeOutput::CosN,
            n: Some(2.0),
            s: None,
        }
    }

    fn grid() -> FrequencyGridOutput {
        FrequencyGridOutput {
            min_rad_s: 0.15,
            max_rad_s: 9.1,
            count: 1590,
            max_energy_outside_fraction: 0.0005,
        }
    }

    /// A long-term case on the preset, overridden to 22 kn as in the spec's example.
    fn long_term_case() -> SpectralCaseOutput {
        SpectralCaseOutput {
            load_case_id: Some("na".to_owned()),
            kind: SpectralKindOutput::Spectral,
            speed_knots: 22.0,
            speed_origin: SpeedOriginOutput::Request,
            climate: Some(ResolvedClimateOutput {
                preset: Some(WaveClimatePresetInput::IacsRec34NorthAtlantic),
                period_parameter: PeriodParameterInput::Tz,
                spectrum: pierson_moskowitz(),
                spreading: cos_squared(),
                spreading_step_deg: 10.0,
                main_headings: vec![MainHeadingOutput {
                    heading_deg: 0.0,
                    probability: 1.0 / 12.0,
                }],
                sea_state_count: 197,
                cell_count: 2364,
                from_preset: vec![
                    ClimateValueOutput::Spectrum,
                    ClimateValueOutput::Spreading,
                    ClimateValueOutput::SpreadingStepDeg,
                    ClimateValueOutput::MainHeadings,
                ],
            }),
            frequency_grid: Some(grid()),
            exceedance: Some(ExceedanceOutput {
                exceedance_probability_per_cycle: Some(1e-8),
                return_period_years: None,
                weighting: WeightingInput::Cycles,
                design_life_years: Some(20.0),
            }),
            sea_state: None,
            regular_wave: None,
            motion_statistics: Some(motion_statistics()),
            motion_statistics_details: Some(details()),
        }
    }

    fn closed_form_raos() -> ShipRaosOutput {
        ShipRaosOutput {
            source: RaoSourceOutput::ClosedForm,
            standard: "closed-form estimate".to_owned(),
            provenance: "Jensen, Mansour & Olsen (2004)".to_owned(),
            speed_knots: None,
            reference_m: origin(),
            closed_form: Some(ClosedFormRaosOutput {
                length_pp_m: 386.0,
                breadth_m: 58.6,
                draught_m: 16.1,
                block_coefficient: 0.65,
                roll_period_s: 20.0,
                roll_period_origin: RollPeriodOriginOutput::Request,
                gm_m: None,
                roll_radius_of_gyration_m: None,
                roll_damping_ratio: 0.08,
            }),
            conventions: None,
            checks: None,
            coverage: None,
            canonical: None,
        }
    }

    #[test]
    fn the_motion_statistics_paste_into_a_ship_unchanged() {
        // §11: the answer's object has exactly the shape of ship.motion_statistics.
        let written = written_as_documented(&motion_statistics());
        written_as_documented(&motion_statistics().amplitudes);
        written_as_documented(&motion_statistics().accelerations);
        let pasted: MotionStatisticsInput = serde_json::from_value(written).unwrap();
        assert_eq!(pasted.amplitudes.surge_m, Some(1.5));
        assert_eq!(pasted.amplitudes.sway_m, Some(2.5));
        assert_eq!(pasted.amplitudes.heave_m, Some(4.5));
        assert_eq!(pasted.amplitudes.roll_deg, 22.0);
        assert_eq!(pasted.amplitudes.pitch_deg, 6.0);
        assert_eq!(pasted.amplitudes.yaw_deg, Some(3.0));
        assert_eq!(pasted.accelerations.surge_m_s2, 0.8);
        assert_eq!(pasted.accelerations.sway_m_s2, 1.6);
        assert_eq!(pasted.accelerations.heave_m_s2, 2.9);
        assert_eq!(pasted.accelerations.roll_rad_s2, 0.12);
        assert_eq!(pasted.accelerations.pitch_rad_s2, 0.04);
        assert_eq!(pasted.accelerations.yaw_rad_s2, 0.02);
    }

    #[test]
    fn the_details_are_keyed_by_the_names_of_the_motion_statistics() {
        let statistics = serde_json::to_value(motion_statistics()).unwrap();
        let names: BTreeSet<String> = ["amplitudes", "accelerations"]
            .iter()
            .flat_map(|part| statistics[part].as_object().unwrap().keys().cloned())
            .collect();
        assert_eq!(names.len(), 12);
        let details = written_as_documented(&details());
        let keys: BTreeSet<String> = details.as_object().unwrap().keys().cloned().collect();
        assert_eq!(keys, names);
        let roll = written_as_documented(&detail(22.0, MotionQuantityUnitOutput::Degree));
        assert_eq!(roll["unit"], "deg");
        assert_eq!(details["roll_rad_s2"]["unit"], "rad/s²");
        assert_eq!(details["heave_m_s2"]["unit"], "m/s²");
        assert_eq!(details["sway_m"]["unit"], "m");
        written_as_documented(&contribution());
    }

    #[test]
    fn the_motion_statistics_answer_has_the_parts_of_the_spec() {
        let response = MotionStatisticsResponse {
            motion_statistics: motion_statistics(),
            details: details(),
            reference_m: origin(),
            spectral_case: SpectralCaseOutput {
                load_case_id: None,
                motion_statistics: None,
                motion_statistics_details: None,
                ..long_term_case()
            },
            ship_raos: closed_form_raos(),
            source: SourceOutput {
                standard: "Spectral direct method".to_owned(),
                provenance: "docs/spectral-method.md §11".to_owned(),
            },
            warnings: vec![SpectralWarningOutput {
                code: SpectralWarningCodeOutput::ClosedFormRaos,
                message: "an estimate".to_owned(),
                pointer: "/ship/raos".to_owned(),
            }],
        };
        let written = written_as_documented(&response);
        // §12.3: {motion_statistics, details, reference_m, spectral_case, ship_raos, source,
        // warnings}.
        assert_eq!(written["spectral_case"]["load_case_id"], Value::Null);
        assert_eq!(written["warnings"][0]["code"], "closed_form_raos");
        assert_eq!(written["warnings"][0]["pointer"], "/ship/raos");
        written_as_documented(&response.warnings[0]);
    }

    #[test]
    fn a_long_term_case_writes_its_climate_grid_and_exceedance() {
        let case = long_term_case();
        let written = written_as_documented(&case);
        assert_eq!(written["type"], "spectral");
        assert_eq!(written["speed_origin"], "request");
        assert_eq!(written["sea_state"], Value::Null);
        let climate = written_as_documented(case.climate.as_ref().unwrap());
        assert_eq!(climate["preset"], "iacs_rec34_north_atlantic");
        assert_eq!(
            climate["from_preset"],
            json!([
                "spectrum",
                "spreading",
                "spreading_step_deg",
                "main_headings"
            ])
        );
        assert_eq!(
            written_as_documented(&cos_squared()),
            json!({"type": "cos_n", "n": 2.0, "s": null})
        );
        assert_eq!(
            written_as_documented(&pierson_moskowitz())["type"],
            "pierson_moskowitz"
        );
        // §4.4: frequency_grid {min_rad_s, max_rad_s, count, max_energy_outside_fraction}.
        written_as_documented(&grid());
        written_as_documented(case.exceedance.as_ref().unwrap());
        written_as_documented(&case.climate.as_ref().unwrap().main_headings[0]);
    }

    #[test]
    fn a_sea_state_and_a_regular_wave_write_their_own_parts() {
        let sea_state = SeaStateOutput {
            significant_wave_height_m: 9.5,
            heading_deg: 135.0,
            spectrum: SpectrumOutput {
                kind: SpectrumTypeOutput::Jonswap,
                gamma_origin: Some(GammaOriginOutput::Dnv),
                min_gamma: Some(1.932342),
                max_gamma: Some(1.932342),
                normalisation: Some(JonswapNormalisationInput::Exact),
            },
            spreading: SpreadingOutput {
                kind: SpreadingTypeOutput::Cos2s,
                n: None,
                s: Some(15.0),
            },
            spreading_step_deg: 10.0,
            duration_h: 3.0,
            m0_m2: 5.640625,
            zero_upcrossing_period_s: 10.5,
            peak_period_s: 14.78,
        };
        let written = written_as_documented(&sea_state);
        assert_eq!(written["spectrum"]["gamma_origin"], "dnv");
        assert_eq!(written["spreading"]["type"], "cos_2s");
        let wave = RegularWaveOutput {
            amplitude_m: 4.0,
            period_s: 14.0,
            heading_deg: 90.0,
            wave_frequency_rad_s: 0.448799,
            wavelength_m: 306.0,
            steepness: 0.026,
            encounter_frequency_rad_s: 0.448799,
            encounter_period_s: Some(14.0),
        };
        written_as_documented(&wave);
        let case = SpectralCaseOutput {
            kind: SpectralKindOutput::RegularWave,
            speed_knots: 5.0,
            climate: None,
            frequency_grid: None,
            exceedance: None,
            regular_wave: Some(wave),
            motion_statistics: None,
            motion_statistics_details: None,
            ..long_term_case()
        };
        assert_eq!(written_as_documented(&case)["type"], "regular_wave");
    }

    /// A component with only `part` filled.
    fn component(
        long_term: Option<LongTermStatisticsOutput>,
        short_term: Option<ShortTermStatisticsOutput>,
        regular_wave: Option<RegularWaveResponseOutput>,
    ) -> SpectralComponentOutput {
        SpectralComponentOutput {
            long_term,
            short_term,
            regular_wave,
        }
    }

    #[test]
    fn a_point_writes_one_statistics_shape_per_component() {
        let long_term = LongTermStatisticsOutput {
            design_value_m_s2: 4.2,
            exceedance_probability_per_cycle: None,
            return_period_years: Some(25.0),
            equivalent_exceedance_probability_per_cycle: Some(6.3e-9),
            weighting: WeightingInput::Cycles,
            cycles_per_year: 3.2e6,
            mean_zero_upcrossing_period_s: Some(9.8),
            contributions: vec![contribution()],
            definition: "Q(x) = Σ p_c ν_c exp(−x²/2m0_c) / Σ p_c ν_c".to_owned(),
        };
        // §14 T15: m0 = 1, Tz = 10 s, 3 h: N = 1080, MPM = 3.737570, expected max 3.892006.
        let short_term = ShortTermStatisticsOutput {
            standard_deviation_m_s2: 1.0,
            significant_amplitude_m_s2: 2.0,
            zero_upcrossing_period_s: Some(10.0),
            duration_h: 3.0,
            cycles_in_duration: 1080.0,
            most_probable_maximum_m_s2: Some(3.737570),
            expected_maximum_m_s2: Some(3.892006),
            m0_m2_s4: 1.0,
            m2_m2_s6: 0.394784,
        };
        let regular_wave = RegularWaveResponseOutput {
            amplitude_m_s2: 0.17310,
            phase_deg: 180.0,
        };
        written_as_documented(&long_term);
        written_as_documented(&short_term);
        written_as_documented(&regular_wave);
        let point = SpectralPointOutput {
            point_id: "p1".to_owned(),
            load_case_id: "na".to_owned(),
            kind: SpectralKindOutput::Spectral,
            specific_force: SpectralSpecificForceOutput {
                x: component(Some(long_term.clone()), None, None),
                y: component(None, Some(short_term), None),
                z: component(None, None, Some(regular_wave)),
            },
        };
        let written = written_as_documented(&point);
        written_as_documented(&point.specific_force);
        let x = written_as_documented(&point.specific_force.x);
        assert_eq!(x["short_term"], Value::Null);
        assert_eq!(x["regular_wave"], Value::Null);
        assert_eq!(x["long_term"]["design_value_m_s2"], 4.2);
        assert_eq!(x["long_term"]["contributions"][0]["period_parameter"], "tz");
        assert_eq!(
            written["specific_force"]["y"]["short_term"]["cycles_in_duration"],
            1080.0
        );
        assert_eq!(
            written["specific_force"]["z"]["regular_wave"]["phase_deg"],
            180.0
        );
    }

    #[test]
    fn the_conventions_echo_every_declared_field_as_given() {
        let table = table_json();
        let Ok(RaosInput::Table(read)) = serde_json::from_value(table.clone()) else {
            panic!("a table");
        };
        let echo = written_as_documented(&RaoConventionsOutput::from(&*read));
        for (field, value) in echo.as_object().unwrap() {
            let expected = match field.as_str() {
                // The default, and the fields that do not belong to amplitude_phase.
                "cross_checks" => json!("enforce"),
                "time_dependence" => Value::Null,
                _ => table[field].clone(),
            };
            assert_eq!(*value, expected, "{field}");
        }
        // Every §2.2 field of the table but its data is echoed.
        let data = ["source", "speed_knots", "frequencies", "headings", "values"];
        for field in table.as_object().unwrap().keys() {
            assert_eq!(
                echo.get(field).is_some(),
                !data.contains(&field.as_str()),
                "{field}"
            );
        }
    }

    #[test]
    fn a_table_writes_its_checks_coverage_and_canonical_values() {
        let table = ComplexTableOutput {
            re: vec![vec![1.0, 0.9]],
            im: vec![vec![0.0, -0.1]],
        };
        let raos = ShipRaosOutput {
            source: RaoSourceOutput::Table,
            speed_knots: Some(22.0),
            closed_form: None,
            conventions: None,
            checks: Some(RaoChecksOutput {
                long_wave: LongWaveCheckOutput {
                    status: RaoCheckStatusOutput::Passed,
                    frequency_rad_s: 0.2,
                    wave_number_times_length: 1.574,
                    items: vec![LongWaveCheckItemOutput {
                        degree_of_freedom: DegreeOfFreedomOutput::Heave,
                        heading_deg: 180.0,
                        ratio_re: 0.98,
                        ratio_im: 0.01,
                        ratio_magnitude: 0.98005,
                        min_magnitude: 0.5,
                        max_magnitude: 1.5,
                        passed: true,
                    }],
                },
                mirror: MirrorCheckOutput {
                    status: RaoCheckStatusOutput::NotApplicable,
                    items: vec![MirrorCheckItemOutput {
                        degree_of_freedom: DegreeOfFreedomOutput::Roll,
                        heading_deg: 90.0,
                        mirror_heading_deg: 270.0,
                        frequency_rad_s: 0.6,
                        relative_difference: 0.01,
                        passed: true,
                    }],
                },
            }),
            coverage: Some(RaoCoverageOutput {
                min_frequency_rad_s: 0.2,
                max_frequency_rad_s: 1.0,
                max_energy_outside_fraction: 0.004,
                outside_range: OutsideRangeInput::Raft,
            }),
            canonical: Some(CanonicalRaosOutput {
                frequencies_rad_s: vec![0.2, 0.4],
                headings_deg: vec![0.0],
                values: CanonicalRaoValuesOutput {
                    surge: table.clone(),
                    sway: table.clone(),
                    heave: table.clone(),
                    roll: table.clone(),
                    pitch: table.clone(),
                    yaw: table,
                },
            }),
            ..closed_form_raos()
        };
        let written = written_as_documented(&raos);
        assert_eq!(written["source"], "table");
        let checks = raos.checks.as_ref().unwrap();
        written_as_documented(checks);
        written_as_documented(&checks.long_wave);
        written_as_documented(&checks.long_wave.items[0]);
        written_as_documented(&checks.mirror);
        written_as_documented(&checks.mirror.items[0]);
        assert_eq!(written["checks"]["mirror"]["status"], "not_applicable");
        assert_eq!(
            written["checks"]["long_wave"]["items"][0]["degree_of_freedom"],
            "heave"
        );
        written_as_documented(raos.coverage.as_ref().unwrap());
        let canonical = raos.canonical.as_ref().unwrap();
        written_as_documented(canonical);
        written_as_documented(&canonical.values);
        assert_eq!(
            written_as_documented(&canonical.values.heave),
            json!({"re": [[1.0, 0.9]], "im": [[0.0, -0.1]]})
        );
        let closed_form = closed_form_raos();
        assert_eq!(written_as_documented(&closed_form)["source"], "closed_form");
        written_as_documented(closed_form.closed_form.as_ref().unwrap());
    }

    #[test]
    fn every_warning_code_of_the_spec_is_written_as_the_spec_spells_it() {
        use SpectralWarningCodeOutput::*;
        let codes = [
            (ClosedFormRaos, "closed_form_raos"),
            (CrossCheckFailed, "cross_check_failed"),
            (LongWaveCheckNotApplicable, "long_wave_check_not_applicable"),
            (EnergyOutsideTable, "energy_outside_table"),
            (SteepDesignWave, "steep_design_wave"),
            (BreakingDesignWave, "breaking_design_wave"),
            (LargeRoll, "large_roll"),
        ];
        for (code, word) in codes {
            assert_eq!(serde_json::to_value(code).unwrap(), word);
        }
        // The schema lists exactly these seven.
        let schema =
            serde_json::to_value(<SpectralWarningCodeOutput as utoipa::PartialSchema>::schema())
                .unwrap();
        let listed: BTreeSet<&str> = schema["enum"]
            .as_array()
            .unwrap()
            .iter()
            .map(|word| word.as_str().unwrap())
            .collect();
        assert_eq!(listed, codes.iter().map(|(_, word)| *word).collect());
    }

    #[test]
    fn the_spreading_words_out_are_the_words_in() {
        // An echo must be pasteable as an input: the same three tags.
        for (kind, word) in [
            (SpreadingTypeOutput::None, "none"),
            (SpreadingTypeOutput::CosN, "cos_n"),
            (SpreadingTypeOutput::Cos2s, "cos_2s"),
        ] {
            assert_eq!(serde_json::to_value(kind).unwrap(), word);
            let parameter = match kind {
                SpreadingTypeOutput::None => json!({"type": word}),
                SpreadingTypeOutput::CosN => json!({"type": word, "n": 2}),
                SpreadingTypeOutput::Cos2s => json!({"type": word, "s": 2}),
            };
            assert!(
                serde_json::from_value::<SpreadingInput>(parameter).is_ok(),
                "{word}"
            );
        }
    }
}
