//! The spectral method in (`docs/spectral-method.md` §2–§4, §8, §12.1, §12.2, §12.4):
//! `ship.raos` into the engine's [`ShipRaos`] with its echo and warnings, a `wave_climate` into
//! a [`WaveClimate`], the exceedance level of a long-term value, and the load-case kinds
//! `spectral`, `sea_state` and `regular_wave` as `POST /v1/accelerations` answers them.
//!
//! The engine checks what it owns (a table's shape, its headings and the physics of §2.3; a
//! climate's scatter, step and headings, §4.3); each of its errors is reported here at the
//! pointer of the field it names, in the engine's words. What depends on two fields at once
//! (exactly one of …, a case's speed against the table's), on the endpoint (the fields that
//! only cargo items use) or on the wire's own ranges (§12.2) is checked here. An engine error at
//! a field that already has one is not repeated: a value refused here, or by the ship's general
//! checks, needs no second message.

use seafast_engine::ShipPoint;
use seafast_engine::quantities::{
    Coordinate, Dimension, Gravity, InvalidQuantity, non_negative, positive,
};
use seafast_engine::spectral::raos::checks::{
    CrossCheckReport, LongWaveCheck, LongWaveOutcome, MirrorCheck, MirrorOutcome, ratio_band,
};
use seafast_engine::spectral::raos::closed_form::{
    ClosedFormField, ClosedFormParticulars, ClosedFormRaos, DEFAULT_ROLL_RADIUS_PER_BREADTH,
    RollPeriodInput, RollPeriodOrigin,
};
use seafast_engine::spectral::raos::conventions::{
    AngleUnit, CrossChecks, Frame, FrequencyAxis, HeadingRotation, HeadingZero, HeadingsProvided,
    HeavePositive, LengthUnit, MotionKind, OutsideRange, Per, PhaseReferenceEvent, PhaseSense,
    PitchPositive, PositiveDirections, RollPositive, RotationPer, SurgePositive, SwayPositive,
    TableConventions, TimeDependence, ValueFormat, YawPositive,
};
use seafast_engine::spectral::raos::rao::{Dof, ShipRaos};
use seafast_engine::spectral::raos::table::{
    CanonicalTable, MAX_SPEED_KNOTS, MIRROR_TOLERANCE, SupplierTable, TableError, TableField,
    TabulatedDof,
};
use seafast_engine::spectral::regular_wave::RegularWave;
use seafast_engine::spectral::sea::climate::{
    MainHeadingInput as EngineMainHeading, MainHeadings, PeriodParameter, ScatterDiagram,
    WaveClimate, WaveClimateField, WaveClimateInput as EngineClimateInput,
};
use seafast_engine::spectral::sea::encounter::{knots_to_metres_per_second, wave_number};
use seafast_engine::spectral::sea::iacs;
use seafast_engine::spectral::sea::spectrum::{
    JonswapGamma, JonswapNormalisation, MIN_SIGNIFICANT_WAVE_HEIGHT_M, SeaState, Spectrum,
    SpectrumError, WavePeriod,
};
use seafast_engine::spectral::sea::spreading::{Spreading, SpreadingError, SpreadingFunction};
use seafast_engine::spectral::sea_state_case::SeaStateExposure;
use seafast_engine::spectral::statistics::long_term::Weighting;
use seafast_engine::spectral::statistics::long_term_response::Exceedance;

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{
    AngleUnitInput, CrossChecksInput, PhaseSenseInput, RaoCheckStatusOutput, TimeDependenceInput,
};
use crate::api::wire::{
    CanonicalRaoValuesOutput, CanonicalRaosOutput, ClimateValueOutput, ClosedFormRaosInput,
    ClosedFormRaosOutput, ComplexTableOutput, Coordinates, DegreeOfFreedomOutput, ExceedanceOutput,
    GammaOriginOutput, JonswapGammaInput, JonswapNormalisationInput, LoadCaseInput,
    LongWaveCheckItemOutput, LongWaveCheckOutput, MainHeadingOutput, MainHeadingsInput,
    MirrorCheckItemOutput, MirrorCheckOutput, PeriodParameterInput, RaoChecksOutput,
    RaoConventionsOutput, RaoDegreeOfFreedomValuesInput, RaoSourceOutput, RaoTableInput,
    RaoValueFormatInput, RaosInput, RegularWaveCaseInput, ResolvedClimateOutput,
    RollPeriodOriginOutput, ScatterInput, SeaStateCaseInput, SeaStateOutput, ShipInput,
    ShipRaosOutput, SpectralCaseInput, SpectralOutputInput, SpectralWarningCodeOutput,
    SpectralWarningOutput, SpectrumInput, SpectrumOutput, SpectrumTypeOutput, SpeedOriginOutput,
    SpreadingInput, SpreadingOutput, SpreadingTypeOutput, WaveClimateInput, WaveClimatePresetInput,
    WeightingInput,
};

use super::coordinates;

/// The message at a field of a spectral-kind case that only the cargo items of
/// `POST /v1/analyses` use (the integrator's decision for part 1 of the spectral method).
pub(super) const ANALYSES_ONLY: &str = "applies to cargo items in POST /v1/analyses";

/// The design probability per cycle when none is given (§8).
pub const DEFAULT_EXCEEDANCE_PROBABILITY: f64 = 1.0e-8;
/// The smallest design probability per cycle accepted (§12.2).
pub const MIN_EXCEEDANCE_PROBABILITY: f64 = 1.0e-12;
/// The largest design probability per cycle accepted (§12.2).
pub const MAX_EXCEEDANCE_PROBABILITY: f64 = 0.1;
/// The shortest return period accepted, in years (§12.2).
pub const MIN_RETURN_PERIOD_YEARS: f64 = 0.01;
/// The longest return period accepted, in years (§12.2).
pub const MAX_RETURN_PERIOD_YEARS: f64 = 10_000.0;
/// The spreading step when none is given, in degrees (§12.2).
pub const DEFAULT_SPREADING_STEP_DEG: f64 = 10.0;
/// The highest significant wave height of a `sea_state` case, in m (§12.2).
pub const MAX_SEA_STATE_HEIGHT_M: f64 = 30.0;
/// The shortest period of a `sea_state` case, in s (§12.2).
pub const MIN_SEA_STATE_PERIOD_S: f64 = 1.0;
/// The longest period of a `sea_state` case, in s (§12.2).
pub const MAX_SEA_STATE_PERIOD_S: f64 = 30.0;
/// The duration of a `sea_state` case when none is given, in h (§12.2).
pub const DEFAULT_DURATION_H: f64 = 3.0;
/// The shortest duration of a `sea_state` case, in h (§12.2).
pub const MIN_DURATION_H: f64 = 0.1;
/// The longest duration of a `sea_state` case, in h (§12.2).
pub const MAX_DURATION_H: f64 = 1000.0;
/// The highest amplitude of a `regular_wave` case, in m (§12.2).
pub const MAX_WAVE_AMPLITUDE_M: f64 = 30.0;
/// The shortest period of a `regular_wave` case, in s (§12.2).
pub const MIN_WAVE_PERIOD_S: f64 = 1.0;
/// The longest period of a `regular_wave` case, in s (§12.2).
pub const MAX_WAVE_PERIOD_S: f64 = 60.0;
/// Two speeds closer than this are the same, in kn: the table's and a case's are both typed.
const SAME_SPEED_KNOTS: f64 = 1.0e-9;
/// Seconds per hour.
const SECONDS_PER_HOUR: f64 = 3600.0;

/// What the echo says of the closed form (`ship_raos.standard`).
const CLOSED_FORM_STANDARD: &str = "Closed-form RAOs after Jensen, Mansour & Olsen (2004) \
     (docs/spectral-method.md §3): an estimate for preliminary planning, not a seakeeping \
     calculation";
/// How the closed form was established and checked (`ship_raos.provenance`).
const CLOSED_FORM_PROVENANCE: &str = "Implemented from docs/spectral-method.md (S3)–(S10); \
     checked against its test vectors T13 and T13b (the raft limit and the mirror rule)";
/// What the echo says of a table (`ship_raos.standard`).
const TABLE_STANDARD: &str = "RAO table supplied with the request, converted to the canonical \
     conventions by docs/spectral-method.md §2.3 steps 1–5";
/// How a table's reading is checked (`ship_raos.provenance`).
const TABLE_PROVENANCE: &str = "The supplier's values as declared; the conversion follows the \
     test vectors T5–T8 of docs/spectral-method.md, and the long-wave and mirror checks of §2.4 \
     are given in checks";

/// The ship's RAOs, validated (`/ship/raos`).
#[derive(Debug, Clone)]
pub struct ValidRaos {
    /// The canonical RAOs the engine evaluates.
    pub raos: ShipRaos,
    /// The echo of §12.3/§12.4 with `coverage: None` (filled per case by the caller) and
    /// `canonical` filled when asked.
    pub echo: ShipRaosOutput,
    /// Warnings of the RAOs themselves: `closed_form_raos` (always for the closed form),
    /// `cross_check_failed` (each failure under `cross_checks: warn`),
    /// `long_wave_check_not_applicable`; pointer `/ship/raos`.
    pub warnings: Vec<SpectralWarningOutput>,
}

/// A validated wave climate (preset with overrides, or a scatter) at its pointer.
#[derive(Debug, Clone)]
pub struct ValidClimate {
    /// The resolved climate.
    pub climate: WaveClimate,
    /// Its echo (`spectral_cases[].climate`).
    pub echo: ResolvedClimateOutput,
    /// The ship's speed in it, in knots.
    pub speed_knots: f64,
    /// Where the speed comes from.
    pub speed_origin: SpeedOriginOutput,
}

/// q or a return period, the weighting and the design life (§8, §12.2).
#[derive(Debug, Clone)]
pub struct ValidExceedance {
    /// The level asked for.
    pub exceedance: Exceedance,
    /// How the cells are weighted.
    pub weighting: Weighting,
    /// Its echo (`spectral_cases[].exceedance`).
    pub echo: ExceedanceOutput,
}

/// One validated spectral-kind case.
#[derive(Debug, Clone)]
pub enum SpectralCase {
    /// A long-term `spectral` case.
    LongTerm {
        /// The case's id.
        id: String,
        /// Its wave climate.
        climate: ValidClimate,
        /// Its exceedance level.
        exceedance: ValidExceedance,
        /// Whether `outputs` asks for the twelve motion statistics.
        motion_statistics: bool,
    },
    /// A short-term `sea_state` case.
    SeaState {
        /// The case's id.
        id: String,
        /// The sea state, its heading, spreading, speed and duration.
        exposure: SeaStateExposure,
        /// The ship's speed, in knots.
        speed_knots: f64,
        /// Its echo, with m0, Tz and Tp of the continuous spectrum (the caller may replace
        /// them by those of the discretised one).
        echo: SeaStateOutput,
    },
    /// A `regular_wave` case.
    RegularWave {
        /// The case's id.
        id: String,
        /// The wave and the ship's speed through it.
        wave: RegularWave,
        /// The ship's speed, in knots.
        speed_knots: f64,
    },
}

/// Whether a load case is one of the spectral kinds.
pub(super) fn is_spectral_kind(case: &LoadCaseInput) -> bool {
    matches!(
        case,
        LoadCaseInput::Spectral(_) | LoadCaseInput::SeaState(_) | LoadCaseInput::RegularWave(_)
    )
}

/// The table's speed as given, in kn, when the ship has a table whose speed is in range: what
/// every case's speed is compared with (an out-of-range table speed is refused at the table).
pub(super) fn table_speed_knots(ship: &ShipInput) -> Option<f64> {
    match &ship.raos {
        Some(RaosInput::Table(table))
            if table.speed_knots.is_finite()
                && (0.0..=MAX_SPEED_KNOTS).contains(&table.speed_knots) =>
        {
            Some(table.speed_knots)
        }
        _ => None,
    }
}

// §2, §3 and §12.1: the ship's RAOs.

/// `ship.raos` converted to canonical, with its echo and warnings; `None` when absent (the
/// caller says whether it is required) or refused (every problem recorded). `gravity` is the
/// request's (k = ω²/g); the canonical table is echoed when `echo_canonical`.
pub fn ship_raos(
    errors: &mut Errors,
    ship: &ShipInput,
    gravity: Gravity,
    echo_canonical: bool,
) -> Option<ValidRaos> {
    let raos = ship.raos.as_ref()?;
    let root = Pointer::root();
    let ship_pointer = root.key("ship");
    if ship.length_pp_m.is_none() {
        errors.push(
            &ship_pointer.key("length_pp_m"),
            "is required with ship.raos (the long-wave check and the closed form use it)",
        );
    }
    let reference = motion_reference(ship);
    match raos {
        RaosInput::Table(table) => {
            table_raos(errors, ship, table, reference, gravity, echo_canonical)
        }
        RaosInput::ClosedForm(closed_form) => {
            closed_form_raos(errors, ship, closed_form, reference, gravity)
        }
    }
}

/// The ship's motion reference point R, or `None` when it is refused (reported by the ship's
/// general checks).
fn motion_reference(ship: &ShipInput) -> Option<ShipPoint> {
    let Some(given) = &ship.motion_reference_m else {
        return Some(ShipPoint::origin());
    };
    let [x, y, z] = [given.x, given.y, given.z].map(|value| Coordinate::new(value).ok());
    Some(ShipPoint::new(x?.get(), y?.get(), z?.get()))
}

/// The closed form of §3 from the ship's particulars.
fn closed_form_raos(
    errors: &mut Errors,
    ship: &ShipInput,
    input: &ClosedFormRaosInput,
    reference: Option<ShipPoint>,
    gravity: Gravity,
) -> Option<ValidRaos> {
    let root = Pointer::root();
    let ship_pointer = root.key("ship");
    let raos_pointer = ship_pointer.key("raos");
    // A missing particular is reported as such and given to the engine as NaN, so that its
    // other inputs are still checked (its "must be a finite number" is not repeated).
    let mut required = |name: &str, value: Option<f64>| {
        if value.is_none() {
            errors.push(
                &ship_pointer.key(name),
                "is required with closed-form RAOs (ship.raos.source closed_form)",
            );
        }
        value.unwrap_or(f64::NAN)
    };
    let breadth_m = required("breadth_m", ship.breadth_m);
    let draught_m = required("draught_m", ship.draught_m);
    let block_coefficient = required("block_coefficient", ship.block_coefficient);
    let roll_period = match (input.roll_period_s, ship.gm_m) {
        (Some(roll_period_s), _) => RollPeriodInput::Given { roll_period_s },
        (None, Some(gm_m)) => RollPeriodInput::FromStability {
            gm_m,
            roll_radius_of_gyration_m: ship.roll_radius_of_gyration_m,
        },
        (None, None) => {
            errors.push(
                &raos_pointer.key("roll_period_s"),
                "is required when ship.gm_m is not given: give roll_period_s (3–60 s), or \
                 ship.gm_m for T_n = 2.3·π·k_r/√(g·GM)",
            );
            RollPeriodInput::Given {
                roll_period_s: f64::NAN,
            }
        }
    };
    let particulars = ClosedFormParticulars {
        length_pp_m: ship.length_pp_m.unwrap_or(f64::NAN),
        breadth_m,
        draught_m,
        block_coefficient,
        roll_period,
        roll_damping_ratio: input.roll_damping_ratio,
    };
    let closed_form = match ClosedFormRaos::new(&particulars, gravity) {
        Ok(closed_form) => closed_form,
        Err(problems) => {
            for (field, problem) in problems {
                let (in_raos, key) = closed_form_key(field);
                let parent = if in_raos {
                    &raos_pointer
                } else {
                    &ship_pointer
                };
                errors.push_unless_reported(&parent.key(key), problem.message());
            }
            return None;
        }
    };
    let from_gm = closed_form.roll_period_origin() != RollPeriodOrigin::Given;
    let echo = ShipRaosOutput {
        source: RaoSourceOutput::ClosedForm,
        standard: CLOSED_FORM_STANDARD.to_owned(),
        provenance: CLOSED_FORM_PROVENANCE.to_owned(),
        speed_knots: None,
        reference_m: reference?.into(),
        closed_form: Some(ClosedFormRaosOutput {
            length_pp_m: particulars.length_pp_m,
            breadth_m,
            draught_m,
            block_coefficient,
            roll_period_s: closed_form.roll_period_s(),
            roll_period_origin: if from_gm {
                RollPeriodOriginOutput::GmFormula
            } else {
                RollPeriodOriginOutput::Request
            },
            gm_m: if from_gm { ship.gm_m } else { None },
            roll_radius_of_gyration_m: from_gm.then(|| {
                ship.roll_radius_of_gyration_m
                    .unwrap_or(DEFAULT_ROLL_RADIUS_PER_BREADTH * breadth_m)
            }),
            roll_damping_ratio: input.roll_damping_ratio,
        }),
        conventions: None,
        checks: None,
        coverage: None,
        canonical: None,
    };
    Some(ValidRaos {
        raos: ShipRaos::ClosedForm(closed_form),
        echo,
        warnings: vec![warning(
            SpectralWarningCodeOutput::ClosedFormRaos,
            "the closed-form RAOs are an estimate for preliminary planning, not a seakeeping \
             calculation: for a decision, supply the ship's RAO table from a seakeeping code \
             (ship.raos.source table)"
                .to_owned(),
        )],
    })
}

/// Where an input of the closed form is: in `ship.raos` (true) or in `ship`, and its key.
fn closed_form_key(field: ClosedFormField) -> (bool, &'static str) {
    match field {
        ClosedFormField::LengthPp => (false, "length_pp_m"),
        ClosedFormField::Breadth => (false, "breadth_m"),
        ClosedFormField::Draught => (false, "draught_m"),
        ClosedFormField::BlockCoefficient => (false, "block_coefficient"),
        ClosedFormField::RollPeriod => (true, "roll_period_s"),
        ClosedFormField::Gm => (false, "gm_m"),
        ClosedFormField::RollRadiusOfGyration => (false, "roll_radius_of_gyration_m"),
        ClosedFormField::RollDampingRatio => (true, "roll_damping_ratio"),
    }
}

/// A warning about the RAOs, at `/ship/raos`.
fn warning(code: SpectralWarningCodeOutput, message: String) -> SpectralWarningOutput {
    SpectralWarningOutput {
        code,
        message,
        pointer: "/ship/raos".to_owned(),
    }
}

/// One wire enum to the engine's of the same variants.
macro_rules! same_variants {
    ($value:expr, $from:ident => $to:ident { $($variant:ident),+ $(,)? }) => {
        match $value {
            $($from::$variant => $to::$variant,)+
        }
    };
}

/// A supplier's table (§2.2, §2.3), converted and cross-checked (§2.4).
fn table_raos(
    errors: &mut Errors,
    ship: &ShipInput,
    table: &RaoTableInput,
    reference: Option<ShipPoint>,
    gravity: Gravity,
    echo_canonical: bool,
) -> Option<ValidRaos> {
    let root = Pointer::root();
    let ship_pointer = root.key("ship");
    let pointer = ship_pointer.key("raos");
    // The table is converted even after a problem found here, with a stand-in for what was
    // refused, so that the engine's own checks are reported too; it is then discarded.
    let mut valid = true;
    let value_format = value_format(errors, &pointer, table, &mut valid);
    let values_pointer = pointer.key("values");
    let given = &table.values;
    let values = [
        &given.surge,
        &given.sway,
        &given.heave,
        &given.roll,
        &given.pitch,
        &given.yaw,
    ];
    let values = Dof::ALL.map(|dof| {
        tabulated(
            errors,
            &values_pointer.key(dof.name()),
            values[dof.index()],
            table.value_format,
            &mut valid,
        )
    });
    let mut point = |key: &str, given: &Coordinates| {
        coordinates(errors, &pointer.key(key), given).unwrap_or_else(|| {
            valid = false;
            ShipPoint::origin()
        })
    };
    let motion_reference_point_m =
        point("motion_reference_point_m", &table.motion_reference_point_m);
    let phase_origin_m = point("phase_origin_m", &table.phase_origin_m);
    let centerline_y_m = centerline_y(errors, &ship_pointer, ship).unwrap_or_else(|| {
        valid = false;
        0.0
    });
    let supplier = SupplierTable {
        conventions: conventions(table, value_format),
        heading_of_beam_sea_from_starboard: table.heading_of_beam_sea_from_starboard,
        frequencies: table.frequencies.clone(),
        headings: table.headings.clone(),
        values,
        motion_reference_point_m,
        phase_origin_m,
        speed_knots: table.speed_knots,
    };
    let canonical = CanonicalTable::new(
        &supplier,
        reference.unwrap_or_else(ShipPoint::origin),
        centerline_y_m,
        gravity,
    );
    let canonical = match canonical {
        Ok(canonical) => canonical,
        Err(problems) => {
            for problem in &problems {
                table_error(errors, &pointer, problem);
            }
            return None;
        }
    };
    // The ship's reference point and length are refused where they are given.
    let length = Dimension::new(ship.length_pp_m?).ok()?;
    let reference = reference?;
    if !valid {
        return None;
    }
    let report = CrossCheckReport::new(&canonical, length);
    let mut warnings = Vec::new();
    if let LongWaveOutcome::NotApplicable {
        wave_number_times_length,
    } = report.long_wave
    {
        warnings.push(warning(
            SpectralWarningCodeOutput::LongWaveCheckNotApplicable,
            format!(
                "the table's lowest frequency {} rad/s gives k₁·L = {wave_number_times_length:.3}, \
                 more than π/2 (its longest wave is shorter than 4 L): the long-wave check \
                 (docs/spectral-method.md §2.4) was not made; add longer waves to the table",
                canonical.band().lowest_rad_s
            ),
        ));
    }
    let failures = report
        .long_wave_failures()
        .map(|check| (check.dof, long_wave_failure(check)))
        .chain(
            report
                .mirror_failures()
                .map(|check| (check.dof, mirror_failure(check))),
        );
    match table.cross_checks {
        CrossChecksInput::Enforce => {
            let mut passed = true;
            for (dof, message) in failures {
                passed = false;
                errors.push(&values_pointer.key(dof.name()), message);
            }
            passed.then_some(())?;
        }
        CrossChecksInput::Warn => {
            warnings.extend(failures.map(|(dof, message)| {
                warning(
                    SpectralWarningCodeOutput::CrossCheckFailed,
                    format!("{dof} {message}"),
                )
            }));
        }
    }
    let echo = ShipRaosOutput {
        source: RaoSourceOutput::Table,
        standard: TABLE_STANDARD.to_owned(),
        provenance: TABLE_PROVENANCE.to_owned(),
        speed_knots: Some(canonical.speed_knots()),
        reference_m: reference.into(),
        closed_form: None,
        conventions: Some(RaoConventionsOutput::from(table)),
        checks: Some(checks_output(&report, &canonical, length, gravity)),
        coverage: None,
        canonical: echo_canonical.then(|| canonical_output(&canonical)),
    };
    Some(ValidRaos {
        raos: ShipRaos::Table(canonical),
        echo,
        warnings,
    })
}

/// The ship's centre line y, in m (default 0): refused here unless the ship's general checks
/// already refused it.
fn centerline_y(errors: &mut Errors, ship_pointer: &Pointer, ship: &ShipInput) -> Option<f64> {
    let value = ship.centerline_y_m.unwrap_or(0.0);
    match Coordinate::new(value) {
        Ok(coordinate) => Some(coordinate.get()),
        Err(problem) => {
            errors.push_unless_reported(&ship_pointer.key("centerline_y_m"), problem.message());
            None
        }
    }
}

/// The declared value format with its phase convention: exactly one of `phase_sense` +
/// `phase_unit` (amplitude_phase) or `time_dependence` (real_imaginary). A stand-in when one
/// is missing (and `valid` cleared).
fn value_format(
    errors: &mut Errors,
    pointer: &Pointer,
    table: &RaoTableInput,
    valid: &mut bool,
) -> ValueFormat {
    match table.value_format {
        RaoValueFormatInput::AmplitudePhase => {
            let format = "amplitude_phase";
            let mut presence = Presence {
                errors,
                pointer,
                format,
                valid,
            };
            presence.required("phase_sense", table.phase_sense.is_some(), "lead or lag");
            presence.required("phase_unit", table.phase_unit.is_some(), "deg or rad");
            presence.refused(
                "time_dependence",
                table.time_dependence.is_some(),
                "phase_sense and phase_unit",
            );
            ValueFormat::AmplitudePhase {
                phase_sense: table.phase_sense.map_or(
                    PhaseSense::Lead,
                    |sense| same_variants!(sense, PhaseSenseInput => PhaseSense { Lead, Lag }),
                ),
                phase_unit: table.phase_unit.map_or(AngleUnit::Deg, angle_unit),
            }
        }
        RaoValueFormatInput::RealImaginary => {
            let mut presence = Presence {
                errors,
                pointer,
                format: "real_imaginary",
                valid,
            };
            presence.required(
                "time_dependence",
                table.time_dependence.is_some(),
                "exp_plus_i_omega_t or exp_minus_i_omega_t",
            );
            presence.refused(
                "phase_sense",
                table.phase_sense.is_some(),
                "time_dependence",
            );
            presence.refused("phase_unit", table.phase_unit.is_some(), "time_dependence");
            ValueFormat::RealImaginary {
                time_dependence: table.time_dependence.map_or(
                    TimeDependence::ExpPlusIOmegaT,
                    |time| {
                        same_variants!(time, TimeDependenceInput => TimeDependence {
                            ExpPlusIOmegaT, ExpMinusIOmegaT
                        })
                    },
                ),
            }
        }
    }
}

/// Records whether the fields that depend on `value_format` are given as `format` needs.
struct Presence<'a, 'p> {
    errors: &'a mut Errors,
    pointer: &'a Pointer<'p>,
    format: &'static str,
    valid: &'a mut bool,
}

impl Presence<'_, '_> {
    /// `key` must be given (one of `words`).
    fn required(&mut self, key: &str, given: bool, words: &str) {
        if !given {
            *self.valid = false;
            self.errors.push(
                &self.pointer.key(key),
                format!("is required with value_format {} ({words})", self.format),
            );
        }
    }

    /// `key` must not be given (`instead` is).
    fn refused(&mut self, key: &str, given: bool, instead: &str) {
        if given {
            *self.valid = false;
            self.errors.push(
                &self.pointer.key(key),
                format!(
                    "does not apply with value_format {}: give {instead}",
                    self.format
                ),
            );
        }
    }
}

fn angle_unit(unit: AngleUnitInput) -> AngleUnit {
    same_variants!(unit, AngleUnitInput => AngleUnit { Deg, Rad })
}

/// One DOF's two arrays as the declared format reads them; an array that is missing is
/// reported and given to the engine empty (its row-count message is then not repeated).
fn tabulated(
    errors: &mut Errors,
    pointer: &Pointer,
    values: &RaoDegreeOfFreedomValuesInput,
    format: RaoValueFormatInput,
    valid: &mut bool,
) -> TabulatedDof {
    let (format_name, used, unused) = match format {
        RaoValueFormatInput::AmplitudePhase => (
            "amplitude_phase",
            [("amplitude", &values.amplitude), ("phase", &values.phase)],
            [("re", &values.re), ("im", &values.im)],
        ),
        RaoValueFormatInput::RealImaginary => (
            "real_imaginary",
            [("re", &values.re), ("im", &values.im)],
            [("amplitude", &values.amplitude), ("phase", &values.phase)],
        ),
    };
    for (key, array) in unused {
        if array.is_some() {
            *valid = false;
            errors.push(
                &pointer.key(key),
                format!(
                    "does not apply with value_format {format_name}: give {} and {}",
                    used[0].0, used[1].0
                ),
            );
        }
    }
    let [first, second] = used.map(|(key, array)| {
        array.clone().unwrap_or_else(|| {
            *valid = false;
            errors.push(
                &pointer.key(key),
                format!("is required with value_format {format_name}"),
            );
            Vec::new()
        })
    });
    match format {
        RaoValueFormatInput::AmplitudePhase => TabulatedDof::AmplitudePhase {
            amplitude: first,
            phase: second,
        },
        RaoValueFormatInput::RealImaginary => TabulatedDof::RealImaginary {
            re: first,
            im: second,
        },
    }
}

/// The declared conventions in the engine's terms.
fn conventions(table: &RaoTableInput, value_format: ValueFormat) -> TableConventions {
    use crate::api::wire::{
        FrequencyAxisInput, HeadingRotationInput, HeadingZeroInput, HeadingsProvidedInput,
        LengthUnitInput, OutsideRangeInput, PhaseReferenceEventInput, PositiveHeaveInput,
        PositivePitchInput, PositiveRollInput, PositiveSurgeInput, PositiveSwayInput,
        PositiveYawInput, RaoFrameInput, RaoKindInput, RaoPerInput, RotationPerInput,
    };
    let positive = &table.positive_directions;
    TableConventions {
        heading_zero: same_variants!(table.heading_zero, HeadingZeroInput => HeadingZero {
            FollowingSeas, HeadSeas, FromStarboard, FromPort
        }),
        heading_positive_rotation: same_variants!(
            table.heading_positive_rotation,
            HeadingRotationInput => HeadingRotation {
                CounterclockwiseFromAbove, ClockwiseFromAbove
            }
        ),
        heading_unit: angle_unit(table.heading_unit),
        headings_provided: same_variants!(
            table.headings_provided,
            HeadingsProvidedInput => HeadingsProvided { FullCircle, StarboardHalf, PortHalf }
        ),
        value_format,
        phase_reference_event: same_variants!(
            table.phase_reference_event,
            PhaseReferenceEventInput => PhaseReferenceEvent { Crest, Trough }
        ),
        positive_directions: PositiveDirections {
            surge: same_variants!(positive.surge, PositiveSurgeInput => SurgePositive {
                Forward, Aft
            }),
            sway: same_variants!(positive.sway, PositiveSwayInput => SwayPositive {
                Port, Starboard
            }),
            heave: same_variants!(positive.heave, PositiveHeaveInput => HeavePositive {
                Up, Down
            }),
            roll: same_variants!(positive.roll, PositiveRollInput => RollPositive {
                StarboardDown, PortDown
            }),
            pitch: same_variants!(positive.pitch, PositivePitchInput => PitchPositive {
                BowDown, BowUp
            }),
            yaw: same_variants!(positive.yaw, PositiveYawInput => YawPositive {
                BowToPort, BowToStarboard
            }),
        },
        rotation_unit: angle_unit(table.rotation_unit),
        rotation_per: same_variants!(table.rotation_per, RotationPerInput => RotationPer {
            WaveAmplitude, WaveSlope
        }),
        per: same_variants!(table.per, RaoPerInput => Per { WaveAmplitude, WaveHeight }),
        length_unit: same_variants!(table.length_unit, LengthUnitInput => LengthUnit { M }),
        frequency_axis: same_variants!(table.frequency_axis, FrequencyAxisInput => FrequencyAxis {
            WaveFrequencyRadS, WaveFrequencyHz, WavePeriodS
        }),
        kind: same_variants!(table.kind, RaoKindInput => MotionKind {
            Displacement, Velocity, Acceleration
        }),
        frame: same_variants!(table.frame, RaoFrameInput => Frame { TranslatingEquilibrium }),
        outside_range: same_variants!(table.outside_range, OutsideRangeInput => OutsideRange {
            Zero, Raft, Reject
        }),
        cross_checks: same_variants!(table.cross_checks, CrossChecksInput => CrossChecks {
            Enforce, Warn
        }),
    }
}

/// A problem of the table at the pointer of what it is about (`/ship/raos/…`).
fn table_error(errors: &mut Errors, raos: &Pointer, error: &TableError) {
    let message = match error {
        TableError::Field { problem, .. }
        | TableError::Frequency { problem, .. }
        | TableError::Heading { problem, .. }
        | TableError::Value { problem, .. } => problem.message().to_owned(),
        other => other.to_string(),
    };
    match *error {
        TableError::Field { field, .. } => {
            let key = match field {
                TableField::SpeedKnots => "speed_knots",
                TableField::HeadingOfBeamSeaFromStarboard => "heading_of_beam_sea_from_starboard",
                TableField::MotionReferencePoint => "motion_reference_point_m",
                TableField::PhaseOrigin => "phase_origin_m",
            };
            errors.push_unless_reported(&raos.key(key), message);
        }
        TableError::BeamSeaHeading { .. } => {
            errors.push_unless_reported(&raos.key("heading_of_beam_sea_from_starboard"), message)
        }
        TableError::FrequencyCount { .. } => {
            errors.push_unless_reported(&raos.key("frequencies"), message)
        }
        TableError::Frequency { index, .. } | TableError::FrequenciesNotMonotone { index } => {
            errors.push_unless_reported(&raos.key("frequencies").index(index), message)
        }
        TableError::HeadingCount { .. }
        | TableError::HalfTableEndMissing { .. }
        | TableError::HeadingGap { .. } => {
            errors.push_unless_reported(&raos.key("headings"), message)
        }
        TableError::Heading { index, .. }
        | TableError::HeadingOutsideHalf { index, .. }
        | TableError::ConflictingRepeatedHeading { index, .. } => {
            errors.push_unless_reported(&raos.key("headings").index(index), message)
        }
        TableError::ReferencePointOffCentreLine { .. } => {
            errors.push_unless_reported(&raos.key("motion_reference_point_m"), message)
        }
        TableError::ValueFormatMismatch { dof } => {
            errors.push_unless_reported(&raos.key("values").key(dof.name()), message)
        }
        TableError::HeadingRows { dof, component, .. } => errors.push_unless_reported(
            &raos.key("values").key(dof.name()).key(component.name()),
            message,
        ),
        TableError::FrequencyColumns {
            dof,
            component,
            heading,
            ..
        } => errors.push_unless_reported(
            &raos
                .key("values")
                .key(dof.name())
                .key(component.name())
                .index(heading),
            message,
        ),
        TableError::Value {
            dof,
            component,
            heading,
            frequency,
            ..
        } => errors.push_unless_reported(
            &raos
                .key("values")
                .key(dof.name())
                .key(component.name())
                .index(heading)
                .index(frequency),
            message,
        ),
        TableError::EncounterFrequency { .. } => {
            errors.push_unless_reported(&raos.key("kind"), message)
        }
    }
}

/// A complex number as `a + bi`, three decimals (a part that rounds to zero is written 0).
fn complex_text(re: f64, im: f64) -> String {
    let rounded = |part: f64| if part.abs() < 5.0e-4 { 0.0 } else { part };
    let (re, im) = (rounded(re), rounded(im));
    let sign = if im < 0.0 { '-' } else { '+' };
    format!("{re:.3} {sign} {:.3}i", im.abs())
}

/// What a failed long-wave comparison says, at `/ship/raos/values/<dof>`.
fn long_wave_failure(check: &LongWaveCheck) -> String {
    let (low, high) = ratio_band(check.dof);
    format!(
        "fails the long-wave check (docs/spectral-method.md §2.4) at heading {}° (canonical: \
         the direction the waves travel to) and frequency {} rad/s: the ratio to the raft RAO \
         is {} (|r| = {:.3}); it must have a positive real part and |r| between {low} and \
         {high}. Check phase_sense or time_dependence, heading_zero, \
         heading_positive_rotation, positive_directions, phase_reference_event, per, \
         rotation_unit and rotation_per",
        check.heading_deg,
        check.frequency_rad_s,
        complex_text(check.ratio.re, check.ratio.im),
        check.ratio.norm()
    )
}

/// What a failed mirror comparison says, at `/ship/raos/values/<dof>`.
fn mirror_failure(check: &MirrorCheck) -> String {
    format!(
        "fails the mirror check (docs/spectral-method.md §2.4) between headings {}° and {}° \
         (canonical) at frequency {} rad/s: |H({}°) − σ·H({}°)| is {:.3} of the largest \
         |H| (σ = {}, at most {MIRROR_TOLERANCE}). Was a half table mirrored without the sign change of \
         sway, roll and yaw?",
        check.heading_deg,
        check.mirror_heading_deg,
        check.frequency_rad_s,
        check.mirror_heading_deg,
        check.heading_deg,
        check.ratio,
        check.dof.mirror_sign()
    )
}

/// The band of |r| a DOF passes the long-wave check in.
fn degree_of_freedom(dof: Dof) -> DegreeOfFreedomOutput {
    same_variants!(dof, Dof => DegreeOfFreedomOutput { Surge, Sway, Heave, Roll, Pitch, Yaw })
}

/// The cross-checks as echoed (`ship_raos.checks`).
fn checks_output(
    report: &CrossCheckReport,
    table: &CanonicalTable,
    length: Dimension,
    gravity: Gravity,
) -> RaoChecksOutput {
    let lowest = table.band().lowest_rad_s;
    let long_wave = match &report.long_wave {
        LongWaveOutcome::NotApplicable {
            wave_number_times_length,
        } => LongWaveCheckOutput {
            status: RaoCheckStatusOutput::NotApplicable,
            frequency_rad_s: lowest,
            wave_number_times_length: *wave_number_times_length,
            items: Vec::new(),
        },
        LongWaveOutcome::Checked(checks) => LongWaveCheckOutput {
            status: status(checks.iter().all(|check| check.passed)),
            frequency_rad_s: lowest,
            wave_number_times_length: wave_number(lowest, gravity) * length.get(),
            items: checks
                .iter()
                .map(|check| {
                    let (min_magnitude, max_magnitude) = ratio_band(check.dof);
                    LongWaveCheckItemOutput {
                        degree_of_freedom: degree_of_freedom(check.dof),
                        heading_deg: check.heading_deg,
                        ratio_re: check.ratio.re,
                        ratio_im: check.ratio.im,
                        ratio_magnitude: check.ratio.norm(),
                        min_magnitude,
                        max_magnitude,
                        passed: check.passed,
                    }
                })
                .collect(),
        },
    };
    let mirror = match &report.mirror {
        MirrorOutcome::NotApplicable(_) => MirrorCheckOutput {
            status: RaoCheckStatusOutput::NotApplicable,
            items: Vec::new(),
        },
        MirrorOutcome::Checked(checks) => MirrorCheckOutput {
            status: status(checks.iter().all(|check| check.passed)),
            items: checks
                .iter()
                .map(|check| MirrorCheckItemOutput {
                    degree_of_freedom: degree_of_freedom(check.dof),
                    heading_deg: check.heading_deg,
                    mirror_heading_deg: check.mirror_heading_deg,
                    frequency_rad_s: check.frequency_rad_s,
                    relative_difference: check.ratio,
                    passed: check.passed,
                })
                .collect(),
        },
    };
    RaoChecksOutput { long_wave, mirror }
}

fn status(passed: bool) -> RaoCheckStatusOutput {
    if passed {
        RaoCheckStatusOutput::Passed
    } else {
        RaoCheckStatusOutput::Failed
    }
}

/// The canonical table as echoed (§12.4).
fn canonical_output(table: &CanonicalTable) -> CanonicalRaosOutput {
    let dof = |dof: Dof| {
        let values = table.dof_values(dof);
        ComplexTableOutput {
            re: values
                .iter()
                .map(|row| row.iter().map(|value| value.re).collect())
                .collect(),
            im: values
                .iter()
                .map(|row| row.iter().map(|value| value.im).collect())
                .collect(),
        }
    };
    CanonicalRaosOutput {
        frequencies_rad_s: table.frequencies_rad_s().to_vec(),
        headings_deg: table.headings_deg().to_vec(),
        values: CanonicalRaoValuesOutput {
            surge: dof(Dof::Surge),
            sway: dof(Dof::Sway),
            heave: dof(Dof::Heave),
            roll: dof(Dof::Roll),
            pitch: dof(Dof::Pitch),
            yaw: dof(Dof::Yaw),
        },
    }
}

// §4, §8.1 and §12.2: the wave climate.

/// A validated wave climate at `pointer`: the preset with the overrides given (the echo says
/// which values came from the preset), or a scatter with everything it needs. The speed must
/// equal `table_speed_knots` when the RAOs are a table.
pub fn wave_climate(
    errors: &mut Errors,
    pointer: &Pointer,
    input: &WaveClimateInput,
    table_speed_knots: Option<f64>,
) -> Option<ValidClimate> {
    let mut valid = true;
    if input.water_depth_m.is_some() {
        valid = false;
        errors.push(
            &pointer.key("water_depth_m"),
            "finite water depth is not supported: give none (deep water)",
        );
    }
    // Which of preset or scatter the climate is; `None` when it gives both or neither.
    let source = match (input.preset, input.scatter.as_ref()) {
        (Some(_), Some(_)) => {
            errors.push(pointer, "give either preset or scatter, not both");
            None
        }
        (None, None) => {
            errors.push(
                pointer,
                "needs a preset (iacs_rec34_north_atlantic) or a scatter",
            );
            None
        }
        (preset, scatter) => Some((preset, scatter)),
    };
    let is_preset = source.map(|(preset, _)| preset.is_some());
    let defaults = iacs::preset();
    let mut from_preset = Vec::new();
    // A part that is missing or refused is given to the engine as a stand-in that it accepts,
    // so that the rest is still checked; the climate is then discarded.
    let mut part = |errors: &mut Errors, key: &str, value: ClimateValueOutput| -> bool {
        match is_preset {
            Some(true) => from_preset.push(value),
            Some(false) => errors.push(&pointer.key(key), "is required with a scatter"),
            None => {}
        }
        is_preset == Some(true)
    };
    let spectrum = match &input.spectrum {
        Some(given) => spectrum(errors, &pointer.key("spectrum"), given),
        None => part(errors, "spectrum", ClimateValueOutput::Spectrum).then_some(defaults.spectrum),
    };
    let spreading = match &input.spreading {
        Some(given) => spreading_function(errors, &pointer.key("spreading"), given),
        None => {
            part(errors, "spreading", ClimateValueOutput::Spreading).then_some(defaults.spreading)
        }
    };
    let spreading_step_deg = match input.spreading_step_deg {
        Some(step) => step,
        None if is_preset == Some(true) => {
            part(
                errors,
                "spreading_step_deg",
                ClimateValueOutput::SpreadingStepDeg,
            );
            defaults.spreading_step_deg
        }
        None => DEFAULT_SPREADING_STEP_DEG,
    };
    let main_headings = match &input.main_headings {
        Some(MainHeadingsInput::EquallySpaced(spaced)) => Some(MainHeadings::EquallySpaced(
            usize::try_from(spaced.equally_spaced).unwrap_or(usize::MAX),
        )),
        Some(MainHeadingsInput::List(list)) => Some(MainHeadings::Explicit(
            list.iter()
                .map(|heading| EngineMainHeading {
                    heading_deg: heading.heading_deg,
                    probability: heading.probability,
                })
                .collect(),
        )),
        None => part(errors, "main_headings", ClimateValueOutput::MainHeadings)
            .then(|| defaults.main_headings.clone()),
    };
    let (speed_knots, speed_origin) = match input.speed_knots {
        Some(speed) => (Some(speed), SpeedOriginOutput::Request),
        None => (
            part(errors, "speed_knots", ClimateValueOutput::SpeedKnots)
                .then_some(defaults.speed_knots),
            SpeedOriginOutput::Preset,
        ),
    };
    let (preset, scatter) = source?;
    if let (Some(speed), Some(table)) = (speed_knots, table_speed_knots)
        && speed.is_finite()
        && (0.0..=MAX_SPEED_KNOTS).contains(&speed)
        && (speed - table).abs() > SAME_SPEED_KNOTS
    {
        valid = false;
        match speed_origin {
            SpeedOriginOutput::Request => {
                errors.push(&pointer.key("speed_knots"), speed_mismatch(speed, table))
            }
            SpeedOriginOutput::Preset => errors.push(
                pointer,
                format!(
                    "sails at the preset's {speed} kn, but the RAO table holds at {table} kn \
                     (ship.raos.speed_knots): give wave_climate.speed_knots {table}, or a table \
                     at {speed} kn"
                ),
            ),
        }
    }
    let engine_input = EngineClimateInput {
        scatter: scatter.map_or_else(|| defaults.scatter.clone(), scatter_diagram),
        spectrum: spectrum.unwrap_or_else(|| {
            valid = false;
            Spectrum::pierson_moskowitz()
        }),
        spreading: spreading.unwrap_or_else(|| {
            valid = false;
            SpreadingFunction::none()
        }),
        spreading_step_deg,
        main_headings: main_headings.unwrap_or_else(|| {
            valid = false;
            MainHeadings::EquallySpaced(1)
        }),
        speed_knots: speed_knots.unwrap_or_else(|| {
            valid = false;
            0.0
        }),
    };
    let climate = match WaveClimate::new(engine_input) {
        Ok(climate) => climate,
        Err(problems) => {
            for (field, problem) in problems {
                climate_error(errors, pointer, field, problem, preset.is_some());
            }
            return None;
        }
    };
    if !valid {
        return None;
    }
    let echo = climate_echo(&climate, preset, from_preset);
    Some(ValidClimate {
        speed_knots: climate.speed_knots(),
        climate,
        echo,
        speed_origin,
    })
}

/// What a case's speed against a table's says, at the speed's pointer.
fn speed_mismatch(speed: f64, table: f64) -> String {
    format!(
        "is {speed} kn, but the RAO table holds at {table} kn (ship.raos.speed_knots): a case \
         using a table must sail at the table's speed"
    )
}

fn scatter_diagram(scatter: &ScatterInput) -> ScatterDiagram {
    ScatterDiagram {
        period_parameter: period_parameter(scatter.period_parameter),
        significant_wave_heights_m: scatter.hs_m.clone(),
        periods_s: scatter.period_s.clone(),
        occurrences: scatter.occurrences.clone(),
    }
}

fn period_parameter(parameter: PeriodParameterInput) -> PeriodParameter {
    match parameter {
        PeriodParameterInput::Tz => PeriodParameter::ZeroUpcrossing,
        PeriodParameterInput::Tp => PeriodParameter::Peak,
    }
}

/// A problem of the climate at the pointer of what it is about (`…/wave_climate/…`).
fn climate_error(
    errors: &mut Errors,
    climate: &Pointer,
    field: WaveClimateField,
    problem: InvalidQuantity,
    is_preset: bool,
) {
    let scatter = climate.key("scatter");
    let headings = climate.key("main_headings");
    let message = problem.message().to_owned();
    match field {
        WaveClimateField::SignificantWaveHeights => {
            errors.push_unless_reported(&scatter.key("hs_m"), message)
        }
        WaveClimateField::SignificantWaveHeight { index } => {
            errors.push_unless_reported(&scatter.key("hs_m").index(index), message)
        }
        WaveClimateField::Periods => errors.push_unless_reported(&scatter.key("period_s"), message),
        WaveClimateField::Period { index } => {
            errors.push_unless_reported(&scatter.key("period_s").index(index), message)
        }
        WaveClimateField::Occurrences => {
            errors.push_unless_reported(&scatter.key("occurrences"), message)
        }
        WaveClimateField::OccurrenceRow { row } => {
            errors.push_unless_reported(&scatter.key("occurrences").index(row), message)
        }
        WaveClimateField::Occurrence { row, column } => errors.push_unless_reported(
            &scatter.key("occurrences").index(row).index(column),
            message,
        ),
        // Only γ "dnv" with zero up-crossing periods is refused at the spectrum.
        WaveClimateField::Spectrum => {
            let message = if is_preset {
                "gamma \"dnv\" needs peak periods (Tp), and the preset's sea states are given \
                 by Tz: give gamma a number"
                    .to_owned()
            } else {
                message
            };
            errors.push_unless_reported(&climate.key("spectrum").key("gamma"), message)
        }
        WaveClimateField::SpreadingStep => {
            errors.push_unless_reported(&climate.key("spreading_step_deg"), message)
        }
        WaveClimateField::MainHeadings => errors.push_unless_reported(&headings, message),
        WaveClimateField::MainHeading { index } => {
            errors.push_unless_reported(&headings.index(index).key("heading_deg"), message)
        }
        WaveClimateField::MainHeadingProbability { index } => {
            errors.push_unless_reported(&headings.index(index).key("probability"), message)
        }
        WaveClimateField::SpeedKnots => {
            errors.push_unless_reported(&climate.key("speed_knots"), message)
        }
    }
}

/// A spectrum as given, γ checked (§4.1).
fn spectrum(errors: &mut Errors, pointer: &Pointer, input: &SpectrumInput) -> Option<Spectrum> {
    match input {
        SpectrumInput::PiersonMoskowitz(_) => Some(Spectrum::pierson_moskowitz()),
        SpectrumInput::Jonswap(jonswap) => {
            let gamma = match jonswap.gamma {
                JonswapGammaInput::Value(value) => JonswapGamma::Value(value),
                JonswapGammaInput::Rule(_) => JonswapGamma::Dnv,
            };
            let normalisation = match jonswap.normalisation {
                JonswapNormalisationInput::Dnv => JonswapNormalisation::Dnv,
                JonswapNormalisationInput::Exact => JonswapNormalisation::Exact,
            };
            errors.check(
                &pointer.key("gamma"),
                Spectrum::jonswap(gamma, normalisation),
            )
        }
    }
}

/// A spreading function as given, its exponent checked (§4.2).
fn spreading_function(
    errors: &mut Errors,
    pointer: &Pointer,
    input: &SpreadingInput,
) -> Option<SpreadingFunction> {
    match input {
        SpreadingInput::None(_) => Some(SpreadingFunction::none()),
        SpreadingInput::CosN(cos_n) => errors.check(
            &pointer.key("n"),
            SpreadingFunction::cos_n(cos_n.n).map_err(spreading_message),
        ),
        SpreadingInput::Cos2s(cos_2s) => errors.check(
            &pointer.key("s"),
            SpreadingFunction::cos_2s(cos_2s.s).map_err(spreading_message),
        ),
    }
}

/// A spreading error as the field it points at reads it.
fn spreading_message(error: SpreadingError) -> String {
    match error {
        SpreadingError::Exponent {
            minimum, maximum, ..
        } => format!("must be a number between {minimum} and {maximum}"),
        SpreadingError::Step { .. } => error.to_string(),
    }
}

/// The spectrum as used, with the γ of its shapes (JONSWAP).
fn spectrum_echo(spectrum: &Spectrum, gammas: impl Iterator<Item = f64>) -> SpectrumOutput {
    let (min_gamma, max_gamma) = gammas
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), gamma| {
            (low.min(gamma), high.max(gamma))
        });
    match spectrum.gamma() {
        None => SpectrumOutput {
            kind: SpectrumTypeOutput::PiersonMoskowitz,
            gamma_origin: None,
            min_gamma: None,
            max_gamma: None,
            normalisation: None,
        },
        Some(gamma) => SpectrumOutput {
            kind: SpectrumTypeOutput::Jonswap,
            gamma_origin: Some(match gamma {
                JonswapGamma::Value(_) => GammaOriginOutput::Request,
                JonswapGamma::Dnv => GammaOriginOutput::Dnv,
            }),
            min_gamma: min_gamma.is_finite().then_some(min_gamma),
            max_gamma: max_gamma.is_finite().then_some(max_gamma),
            normalisation: spectrum
                .normalisation()
                .map(|normalisation| match normalisation {
                    JonswapNormalisation::Dnv => JonswapNormalisationInput::Dnv,
                    JonswapNormalisation::Exact => JonswapNormalisationInput::Exact,
                }),
        },
    }
}

/// The spreading function as used.
fn spreading_echo(function: SpreadingFunction) -> SpreadingOutput {
    let exponent = function.exponent();
    match function.name() {
        "cos_n" => SpreadingOutput {
            kind: SpreadingTypeOutput::CosN,
            n: exponent,
            s: None,
        },
        "cos_2s" => SpreadingOutput {
            kind: SpreadingTypeOutput::Cos2s,
            n: None,
            s: exponent,
        },
        _ => SpreadingOutput {
            kind: SpreadingTypeOutput::None,
            n: None,
            s: None,
        },
    }
}

/// The climate as used (`spectral_cases[].climate`).
fn climate_echo(
    climate: &WaveClimate,
    preset: Option<WaveClimatePresetInput>,
    from_preset: Vec<ClimateValueOutput>,
) -> ResolvedClimateOutput {
    ResolvedClimateOutput {
        preset,
        period_parameter: match climate.period_parameter() {
            PeriodParameter::ZeroUpcrossing => PeriodParameterInput::Tz,
            PeriodParameter::Peak => PeriodParameterInput::Tp,
        },
        spectrum: spectrum_echo(
            climate.spectrum(),
            climate.shapes().iter().map(|shape| shape.gamma()),
        ),
        spreading: spreading_echo(climate.spreading().function()),
        spreading_step_deg: climate.spreading().step_deg(),
        main_headings: climate
            .main_headings()
            .iter()
            .map(|heading| MainHeadingOutput {
                heading_deg: heading.heading_deg,
                probability: heading.probability,
            })
            .collect(),
        sea_state_count: climate.sea_states().len(),
        cell_count: climate.cells().len(),
        from_preset,
    }
}

// §8 and §12.2: the exceedance level.

/// The exceedance level of a long-term value at `pointer` (a load case, or the body of
/// `POST /v1/motion-statistics`): q (default 10⁻⁸) or a return period, not both, and a
/// return period only with cycle weighting. The design life is echoed as none: only the
/// cargo items of `POST /v1/analyses` use it.
pub fn exceedance(
    errors: &mut Errors,
    pointer: &Pointer,
    probability: Option<f64>,
    return_period_years: Option<f64>,
    weighting: WeightingInput,
) -> Option<ValidExceedance> {
    let probability = probability
        .map(|q| {
            errors.check(
                &pointer.key("exceedance_probability_per_cycle"),
                within(
                    q,
                    MIN_EXCEEDANCE_PROBABILITY,
                    MAX_EXCEEDANCE_PROBABILITY,
                    "(a probability per response cycle)",
                ),
            )
        })
        .map_or(Some(None), |q| q.map(Some));
    let return_pointer = pointer.key("return_period_years");
    let return_period = return_period_years
        .map(|years| {
            errors.check(
                &return_pointer,
                within(
                    years,
                    MIN_RETURN_PERIOD_YEARS,
                    MAX_RETURN_PERIOD_YEARS,
                    "years",
                ),
            )
        })
        .map_or(Some(None), |years| years.map(Some));
    let mut valid = true;
    if return_period_years.is_some() {
        if probability != Some(None) {
            valid = false;
            errors.push(
                &return_pointer,
                "cannot be given with exceedance_probability_per_cycle: give one of them",
            );
        }
        if weighting == WeightingInput::Time {
            valid = false;
            errors.push(
                &return_pointer,
                "needs weighting cycles: a return period counts response cycles (give \
                 exceedance_probability_per_cycle with weighting time)",
            );
        }
    }
    let (probability, return_period) = (probability?, return_period?);
    valid.then_some(())?;
    let (exceedance, echo_probability) = match return_period {
        Some(years) => (Exceedance::ReturnPeriodYears(years), None),
        None => {
            let q = probability.unwrap_or(DEFAULT_EXCEEDANCE_PROBABILITY);
            (Exceedance::PerCycle(q), Some(q))
        }
    };
    Some(ValidExceedance {
        exceedance,
        weighting: match weighting {
            WeightingInput::Cycles => Weighting::Cycles,
            WeightingInput::Time => Weighting::Time,
        },
        echo: ExceedanceOutput {
            exceedance_probability_per_cycle: echo_probability,
            return_period_years: return_period,
            weighting,
            design_life_years: None,
        },
    })
}

/// `value` if finite and in [`minimum`, `maximum`], else a message naming both and `unit`.
fn within(value: f64, minimum: f64, maximum: f64, unit: &str) -> Result<f64, InvalidQuantity> {
    if value.is_finite() && (minimum..=maximum).contains(&value) {
        Ok(value)
    } else {
        Err(InvalidQuantity::new(format!(
            "must be between {minimum:e} and {maximum} {unit}"
        )))
    }
}

// §12.2: the load-case kinds, as `POST /v1/accelerations` answers them.

/// The spectral-kind cases among `cases` (at `pointer`, the load cases), in request order;
/// `None` when any is refused. `gravity` is `None` when the request's gravity is refused (a
/// regular wave's steepness needs it).
pub(super) fn spectral_cases(
    errors: &mut Errors,
    pointer: &Pointer,
    cases: &[LoadCaseInput],
    table_speed_knots: Option<f64>,
    gravity: Option<Gravity>,
) -> Option<Vec<(usize, SpectralCase)>> {
    let validated: Vec<Option<(usize, SpectralCase)>> = cases
        .iter()
        .enumerate()
        .filter(|(_, case)| is_spectral_kind(case))
        .map(|(index, case)| {
            let pointer = pointer.index(index);
            let case = match case {
                LoadCaseInput::Spectral(case) => {
                    long_term_case(errors, &pointer, case, table_speed_knots)
                }
                LoadCaseInput::SeaState(case) => {
                    sea_state_case(errors, &pointer, case, table_speed_knots)
                }
                LoadCaseInput::RegularWave(case) => {
                    regular_wave_case(errors, &pointer, case, table_speed_knots, gravity)
                }
                _ => None,
            };
            case.map(|case| (index, case))
        })
        .collect();
    validated.into_iter().collect()
}

/// Records [`ANALYSES_ONLY`] at each of `fields` (key, given) that is given.
fn analyses_only(errors: &mut Errors, pointer: &Pointer, fields: &[(&str, bool)]) {
    for &(key, given) in fields {
        if given {
            errors.push(&pointer.key(key), ANALYSES_ONLY);
        }
    }
}

/// A long-term `spectral` case.
fn long_term_case(
    errors: &mut Errors,
    pointer: &Pointer,
    case: &SpectralCaseInput,
    table_speed_knots: Option<f64>,
) -> Option<SpectralCase> {
    analyses_only(
        errors,
        pointer,
        &[
            ("design_life_years", case.design_life_years.is_some()),
            ("trends", case.trends.is_some()),
            (
                "horizontal_direction_step_deg",
                case.horizontal_direction_step_deg.is_some(),
            ),
        ],
    );
    let motion_statistics = outputs(errors, &pointer.key("outputs"), case.outputs.as_deref());
    let climate = wave_climate(
        errors,
        &pointer.key("wave_climate"),
        &case.wave_climate,
        table_speed_knots,
    );
    let exceedance = exceedance(
        errors,
        pointer,
        case.exceedance_probability_per_cycle,
        case.return_period_years,
        case.weighting,
    );
    Some(SpectralCase::LongTerm {
        id: case.id.clone(),
        climate: climate?,
        exceedance: exceedance?,
        motion_statistics: motion_statistics?,
    })
}

/// Whether `outputs` asks for the motion statistics, the only output of a long-term case on
/// `POST /v1/accelerations` (none by default).
fn outputs(
    errors: &mut Errors,
    pointer: &Pointer,
    outputs: Option<&[SpectralOutputInput]>,
) -> Option<bool> {
    let Some(outputs) = outputs else {
        return Some(false);
    };
    if outputs.is_empty() {
        return errors.reject(
            pointer,
            "must not be empty (leave it out for no outputs on POST /v1/accelerations)",
        );
    }
    let mut valid = true;
    let mut seen = false;
    for (index, output) in outputs.iter().enumerate() {
        let name = match output {
            SpectralOutputInput::MotionStatistics if seen => {
                valid = false;
                errors.push(
                    &pointer.index(index),
                    "`motion_statistics` is asked for twice",
                );
                continue;
            }
            SpectralOutputInput::MotionStatistics => {
                seen = true;
                continue;
            }
            SpectralOutputInput::TrendProbabilities => "trend_probabilities",
            SpectralOutputInput::DesignWaves => "design_waves",
            SpectralOutputInput::ConcurrentValues => "concurrent_values",
        };
        valid = false;
        errors.push(
            &pointer.index(index),
            format!(
                "`{name}` {ANALYSES_ONLY}; POST /v1/accelerations gives only motion_statistics"
            ),
        );
    }
    valid.then_some(seen)
}

/// A heading β in degrees, in [0, 360).
fn heading(value: f64) -> Result<f64, InvalidQuantity> {
    if value.is_finite() && (0.0..360.0).contains(&value) {
        Ok(value)
    } else {
        Err(InvalidQuantity::new(
            "must be a number of degrees in [0, 360)",
        ))
    }
}

/// A case's speed at `pointer`, in range and equal to the table's.
fn case_speed(
    errors: &mut Errors,
    pointer: &Pointer,
    speed_knots: f64,
    table_speed_knots: Option<f64>,
) -> Option<f64> {
    let speed = errors.check(pointer, non_negative(speed_knots, MAX_SPEED_KNOTS))?;
    match table_speed_knots {
        Some(table) if (speed - table).abs() > SAME_SPEED_KNOTS => {
            errors.reject(pointer, speed_mismatch(speed, table))
        }
        _ => Some(speed),
    }
}

/// A short-term `sea_state` case.
fn sea_state_case(
    errors: &mut Errors,
    pointer: &Pointer,
    case: &SeaStateCaseInput,
    table_speed_knots: Option<f64>,
) -> Option<SpectralCase> {
    analyses_only(
        errors,
        pointer,
        &[
            ("trends", case.trends.is_some()),
            (
                "horizontal_direction_step_deg",
                case.horizontal_direction_step_deg.is_some(),
            ),
        ],
    );
    let height_pointer = pointer.key("significant_wave_height_m");
    let height = errors.check(
        &height_pointer,
        positive(
            case.significant_wave_height_m,
            MIN_SIGNIFICANT_WAVE_HEIGHT_M,
            MAX_SEA_STATE_HEIGHT_M,
        ),
    );
    let period = match (case.peak_period_s, case.zero_upcrossing_period_s) {
        (Some(_), Some(_)) => errors.reject(
            &pointer.key("peak_period_s"),
            "cannot be given with zero_upcrossing_period_s: give one period",
        ),
        (None, None) => errors.reject(pointer, "needs peak_period_s or zero_upcrossing_period_s"),
        (Some(seconds), None) => errors
            .check(&pointer.key("peak_period_s"), sea_state_period(seconds))
            .map(|seconds| ("peak_period_s", WavePeriod::Peak(seconds))),
        (None, Some(seconds)) => errors
            .check(
                &pointer.key("zero_upcrossing_period_s"),
                sea_state_period(seconds),
            )
            .map(|seconds| {
                (
                    "zero_upcrossing_period_s",
                    WavePeriod::ZeroUpcrossing(seconds),
                )
            }),
    };
    let spectrum_pointer = pointer.key("spectrum");
    let spectrum = spectrum(errors, &spectrum_pointer, &case.spectrum);
    let heading_deg = errors.check(&pointer.key("heading_deg"), heading(case.heading_deg));
    let function = match &case.spreading {
        Some(given) => spreading_function(errors, &pointer.key("spreading"), given),
        None => Some(SpreadingFunction::none()),
    };
    // The step is checked even when the function is refused.
    let spreading = errors.check(
        &pointer.key("spreading_step_deg"),
        Spreading::new(
            function.unwrap_or_else(SpreadingFunction::none),
            case.spreading_step_deg
                .unwrap_or(DEFAULT_SPREADING_STEP_DEG),
        )
        .map_err(spreading_message),
    );
    let duration_h = errors.check(
        &pointer.key("duration_h"),
        positive(
            case.duration_h.unwrap_or(DEFAULT_DURATION_H),
            MIN_DURATION_H,
            MAX_DURATION_H,
        ),
    );
    let speed_knots = case_speed(
        errors,
        &pointer.key("speed_knots"),
        case.speed_knots,
        table_speed_knots,
    );
    let (Some(height), Some((period_key, period)), Some(spectrum)) = (height, period, spectrum)
    else {
        return None;
    };
    let sea_state = match SeaState::new(&spectrum, height, period) {
        Ok(sea_state) => sea_state,
        Err(error) => {
            let (pointer, message) = match error {
                SpectrumError::DnvGammaNeedsPeakPeriod => (
                    spectrum_pointer.key("gamma"),
                    "gamma \"dnv\" needs the peak period: give peak_period_s instead of \
                     zero_upcrossing_period_s, or gamma a number"
                        .to_owned(),
                ),
                SpectrumError::SignificantWaveHeight { .. } => (height_pointer, error.to_string()),
                SpectrumError::Period { .. } => (pointer.key(period_key), error.to_string()),
                SpectrumError::PeakEnhancement { .. } => {
                    (spectrum_pointer.key("gamma"), error.to_string())
                }
            };
            return errors.reject(&pointer, message);
        }
    };
    let (function, spreading, duration_h, speed_knots, heading_deg) = (
        function?,
        spreading?,
        duration_h?,
        speed_knots?,
        heading_deg?,
    );
    let shape = sea_state.shape();
    let echo = SeaStateOutput {
        significant_wave_height_m: height,
        heading_deg,
        spectrum: spectrum_echo(&spectrum, std::iter::once(shape.gamma())),
        spreading: spreading_echo(function),
        spreading_step_deg: spreading.step_deg(),
        duration_h,
        m0_m2: sea_state.zero_order_moment(),
        zero_upcrossing_period_s: shape.zero_upcrossing_period_s(),
        peak_period_s: shape.peak_period_s(),
    };
    Some(SpectralCase::SeaState {
        id: case.id.clone(),
        exposure: SeaStateExposure {
            sea_state,
            heading_deg,
            spreading,
            speed_m_s: knots_to_metres_per_second(speed_knots),
            duration_s: duration_h * SECONDS_PER_HOUR,
        },
        speed_knots,
        echo,
    })
}

/// A sea state's period, in s (1–30).
fn sea_state_period(seconds: f64) -> Result<f64, InvalidQuantity> {
    positive(seconds, MIN_SEA_STATE_PERIOD_S, MAX_SEA_STATE_PERIOD_S)
}

/// A `regular_wave` case; steeper than 1/7 is refused at the case.
fn regular_wave_case(
    errors: &mut Errors,
    pointer: &Pointer,
    case: &RegularWaveCaseInput,
    table_speed_knots: Option<f64>,
    gravity: Option<Gravity>,
) -> Option<SpectralCase> {
    analyses_only(
        errors,
        pointer,
        &[
            ("phase_step_deg", case.phase_step_deg.is_some()),
            ("trends", case.trends.is_some()),
        ],
    );
    let amplitude = errors.check(
        &pointer.key("amplitude_m"),
        positive(case.amplitude_m, f64::MIN_POSITIVE, MAX_WAVE_AMPLITUDE_M),
    );
    let period = errors.check(
        &pointer.key("period_s"),
        positive(case.period_s, MIN_WAVE_PERIOD_S, MAX_WAVE_PERIOD_S),
    );
    let heading_deg = errors.check(&pointer.key("heading_deg"), heading(case.heading_deg));
    let speed_knots = case_speed(
        errors,
        &pointer.key("speed_knots"),
        case.speed_knots,
        table_speed_knots,
    );
    let (amplitude, period, heading_deg, speed_knots, gravity) =
        (amplitude?, period?, heading_deg?, speed_knots?, gravity?);
    let wave = errors.check(
        pointer,
        RegularWave::new(
            amplitude,
            period,
            heading_deg,
            knots_to_metres_per_second(speed_knots),
            gravity,
        ),
    )?;
    Some(SpectralCase::RegularWave {
        id: case.id.clone(),
        wave,
        speed_knots,
    })
}

#[cfg(test)]
mod tests {
    use serde_json::{Value, json};

    use super::super::testing::{error, run, wire};
    use super::*;

    /// A ship with the closed form's particulars and `raos`.
    fn closed_form_ship(raos: Value) -> ShipInput {
        wire(
            json!({"length_pp_m": 100.0, "breadth_m": 20.0, "draught_m": 6.0,
            "block_coefficient": 0.7, "raos": raos}),
        )
    }

    #[test]
    fn the_closed_form_names_each_missing_particular_and_the_roll_period() {
        let ship: ShipInput =
            wire(json!({"raos": {"source": "closed_form", "roll_damping_ratio": 0.7}}));
        let (raos, errors) = run(|errors| ship_raos(errors, &ship, Gravity::STANDARD, false));
        assert!(raos.is_none());
        let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
        // Each missing particular once (the engine's "must be a finite number" for the NaN
        // stand-in is not repeated), and the damping ratio's own range.
        assert_eq!(
            pointers,
            [
                "/ship/length_pp_m",
                "/ship/breadth_m",
                "/ship/draught_m",
                "/ship/block_coefficient",
                "/ship/raos/roll_period_s",
                "/ship/raos/roll_damping_ratio",
            ]
        );
        assert_eq!(
            errors[5],
            error("/ship/raos/roll_damping_ratio", "must be at most 0.5")
        );
        assert!(errors[4].1.contains("ship.gm_m"), "{}", errors[4].1);
    }

    #[test]
    fn the_closed_form_echoes_its_roll_period_from_gm_and_warns() {
        // T_n = 2.3·π·k_r/√(g·GM) with k_r = 0.39·B = 7.8 m, GM = 2 m:
        // 2.3·π·7.8/√(19.62) = 56.360/4.4294 = 12.724 s.
        let mut ship =
            closed_form_ship(json!({"source": "closed_form", "roll_damping_ratio": 0.1}));
        ship.gm_m = Some(2.0);
        let (raos, errors) = run(|errors| ship_raos(errors, &ship, Gravity::STANDARD, false));
        assert_eq!(errors, []);
        let raos = raos.expect("valid closed form");
        let closed_form = raos.echo.closed_form.expect("the closed form's echo");
        approx::assert_relative_eq!(closed_form.roll_period_s, 12.724, max_relative = 1e-4);
        assert_eq!(
            closed_form.roll_period_origin,
            RollPeriodOriginOutput::GmFormula
        );
        approx::assert_relative_eq!(
            closed_form.roll_radius_of_gyration_m.expect("from GM"),
            7.8,
            max_relative = 1e-12
        );
        assert_eq!(raos.warnings.len(), 1);
        assert_eq!(
            raos.warnings[0].code,
            SpectralWarningCodeOutput::ClosedFormRaos
        );
        assert_eq!(raos.warnings[0].pointer, "/ship/raos");
    }

    /// The raft RAO (S2) around the full circle every 30°, written canonically as real and
    /// imaginary parts with `time_dependence`, at 5 kn: it passes both cross-checks read as
    /// `exp_plus_i_omega_t`, and fails the long-wave check read as `exp_minus_i_omega_t`.
    fn raft_table(time_dependence: &str) -> Value {
        let frequencies = [0.2, 0.3, 0.4, 0.5, 0.6];
        let headings: Vec<f64> = (0..12).map(|step| f64::from(step) * 30.0).collect();
        let mut values = serde_json::Map::new();
        for dof in Dof::ALL {
            let parts = |imaginary: bool| -> Vec<Vec<f64>> {
                headings
                    .iter()
                    .map(|&beta| {
                        frequencies
                            .iter()
                            .map(|&omega| {
                                let value = seafast_engine::spectral::raos::rao::raft(
                                    omega,
                                    beta,
                                    Gravity::STANDARD,
                                )[dof];
                                if imaginary { value.im } else { value.re }
                            })
                            .collect()
                    })
                    .collect()
            };
            values.insert(
                dof.name().to_owned(),
                json!({"re": parts(false), "im": parts(true)}),
            );
        }
        let mut table = super::super::testing::rao_table();
        let fields = table.as_object_mut().unwrap();
        for key in ["phase_sense", "phase_unit"] {
            fields.remove(key);
        }
        for (key, value) in [
            ("value_format", json!("real_imaginary")),
            ("time_dependence", json!(time_dependence)),
            ("heading_zero", json!("following_seas")),
            (
                "heading_positive_rotation",
                json!("counterclockwise_from_above"),
            ),
            ("headings_provided", json!("full_circle")),
            ("rotation_unit", json!("rad")),
            ("frequencies", json!(frequencies)),
            ("headings", json!(headings)),
            ("values", Value::Object(values)),
        ] {
            fields.insert(key.to_owned(), value);
        }
        table
    }

    /// A ship of 100 m with `raos`.
    fn table_ship(raos: Value) -> ShipInput {
        wire(json!({"length_pp_m": 100.0, "raos": raos}))
    }

    #[test]
    fn a_raft_table_passes_both_checks_and_echoes_its_canonical_form() {
        let ship = table_ship(raft_table("exp_plus_i_omega_t"));
        let (raos, errors) = run(|errors| ship_raos(errors, &ship, Gravity::STANDARD, true));
        assert_eq!(errors, []);
        let raos = raos.expect("a valid table");
        assert!(raos.warnings.is_empty());
        let echo = &raos.echo;
        assert_eq!(echo.source, RaoSourceOutput::Table);
        assert_eq!(echo.speed_knots, Some(5.0));
        let checks = echo.checks.as_ref().expect("a table's checks");
        assert_eq!(checks.long_wave.status, RaoCheckStatusOutput::Passed);
        // k₁·L = 0.2²/9.81 · 100 = 0.40775.
        approx::assert_relative_eq!(
            checks.long_wave.wave_number_times_length,
            0.04 / 9.81 * 100.0,
            max_relative = 1e-12
        );
        // Heave at every heading, surge and pitch at 10, sway and roll at 10: 52 items.
        assert_eq!(checks.long_wave.items.len(), 52);
        assert_eq!(checks.mirror.status, RaoCheckStatusOutput::Passed);
        let canonical = echo.canonical.as_ref().expect("asked for");
        assert_eq!(canonical.headings_deg.len(), 12);
        assert_eq!(canonical.frequencies_rad_s, [0.2, 0.3, 0.4, 0.5, 0.6]);
        // Head seas (β = 180°, the 7th heading), ω = 0.2: surge H1 = −i·cos β = +i.
        approx::assert_abs_diff_eq!(canonical.values.surge.im[6][0], 1.0, epsilon = 1e-12);
        assert!(echo.coverage.is_none());
    }

    #[test]
    fn a_conjugated_table_fails_the_long_wave_check_or_warns() {
        // Read as exp_minus_i_omega_t, H = X*: surge, sway, roll and pitch (raft phases ±90°)
        // give r = −1; heave (real) passes.
        let ship = table_ship(raft_table("exp_minus_i_omega_t"));
        let (raos, errors) = run(|errors| ship_raos(errors, &ship, Gravity::STANDARD, false));
        assert!(raos.is_none());
        assert_eq!(errors.len(), 40);
        assert!(errors.iter().all(|(pointer, _)| {
            ["surge", "sway", "roll", "pitch"]
                .iter()
                .any(|dof| pointer == &format!("/ship/raos/values/{dof}"))
        }));
        let mut warned = raft_table("exp_minus_i_omega_t");
        warned["cross_checks"] = json!("warn");
        let ship = table_ship(warned);
        let (raos, errors) = run(|errors| ship_raos(errors, &ship, Gravity::STANDARD, false));
        assert_eq!(errors, []);
        let raos = raos.expect("used as declared");
        assert_eq!(raos.warnings.len(), 40);
        assert!(raos.warnings.iter().all(|warning| {
            warning.code == SpectralWarningCodeOutput::CrossCheckFailed
                && warning.pointer == "/ship/raos"
        }));
        assert!(
            raos.warnings[0]
                .message
                .starts_with("surge fails the long-wave check"),
            "{}",
            raos.warnings[0].message
        );
    }

    #[test]
    fn a_table_whose_longest_wave_is_short_warns_that_it_is_not_checked() {
        // L = 500 m: k₁·L = 0.04/9.81·500 = 2.04 > π/2.
        let mut ship = table_ship(raft_table("exp_plus_i_omega_t"));
        ship.length_pp_m = Some(500.0);
        let (raos, errors) = run(|errors| ship_raos(errors, &ship, Gravity::STANDARD, false));
        assert_eq!(errors, []);
        let raos = raos.expect("a valid table");
        assert_eq!(raos.warnings.len(), 1);
        assert_eq!(
            raos.warnings[0].code,
            SpectralWarningCodeOutput::LongWaveCheckNotApplicable
        );
        let checks = raos.echo.checks.expect("a table's checks");
        assert_eq!(checks.long_wave.status, RaoCheckStatusOutput::NotApplicable);
        assert!(checks.long_wave.items.is_empty());
    }

    fn climate(json: Value) -> WaveClimateInput {
        wire(json)
    }

    #[test]
    fn the_preset_says_what_came_from_it() {
        let input = climate(
            json!({"preset": "iacs_rec34_north_atlantic", "speed_knots": 12.0,
            "main_headings": {"equally_spaced": 4}}),
        );
        let root = Pointer::root();
        let pointer = root.key("wave_climate");
        let (valid, errors) = run(|errors| wave_climate(errors, &pointer, &input, None));
        assert_eq!(errors, []);
        let valid = valid.expect("a valid climate");
        assert_eq!(
            valid.echo.from_preset,
            [
                ClimateValueOutput::Spectrum,
                ClimateValueOutput::Spreading,
                ClimateValueOutput::SpreadingStepDeg
            ]
        );
        assert_eq!(valid.speed_origin, SpeedOriginOutput::Request);
        assert_eq!(valid.speed_knots, 12.0);
        // 197 non-empty sea states of the IACS table × 4 headings.
        assert_eq!(valid.echo.sea_state_count, 197);
        assert_eq!(valid.echo.cell_count, 788);
        assert_eq!(valid.echo.main_headings.len(), 4);
    }

    #[test]
    fn a_scatter_needs_its_parts_and_points_inside_them() {
        let input = climate(json!({
            "scatter": {"period_parameter": "tz", "hs_m": [1.0, 1.0],
                "period_s": [5.0, 7.0, 9.0], "occurrences": [[1.0, 2.0, -3.0], [1.0]]},
            "water_depth_m": 40.0}));
        let root = Pointer::root();
        let pointer = root.key("wave_climate");
        let (valid, errors) = run(|errors| wave_climate(errors, &pointer, &input, None));
        assert!(valid.is_none());
        let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
        assert_eq!(
            pointers,
            [
                "/wave_climate/water_depth_m",
                "/wave_climate/spectrum",
                "/wave_climate/spreading",
                "/wave_climate/main_headings",
                "/wave_climate/speed_knots",
                "/wave_climate/scatter/hs_m/1",
                "/wave_climate/scatter/occurrences/0/2",
                "/wave_climate/scatter/occurrences/1",
            ]
        );
        assert_eq!(
            errors[0].1,
            "finite water depth is not supported: give none (deep water)"
        );
    }

    #[test]
    fn the_preset_speed_against_a_table_is_refused_at_the_climate() {
        let input = climate(json!({"preset": "iacs_rec34_north_atlantic"}));
        let root = Pointer::root();
        let pointer = root.key("wave_climate");
        let (valid, errors) = run(|errors| wave_climate(errors, &pointer, &input, Some(22.0)));
        assert!(valid.is_none());
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, "/wave_climate");
        assert!(
            errors[0].1.contains("5 kn") && errors[0].1.contains("22 kn"),
            "{}",
            errors[0].1
        );
    }

    #[test]
    fn a_return_period_is_alone_and_counts_cycles() {
        let root = Pointer::root();
        let (valid, errors) =
            run(|errors| exceedance(errors, &root, Some(1e-8), Some(20.0), WeightingInput::Time));
        assert!(valid.is_none());
        let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
        assert_eq!(pointers, ["/return_period_years", "/return_period_years"]);
        let (valid, errors) =
            run(|errors| exceedance(errors, &root, Some(0.5), None, WeightingInput::Cycles));
        assert!(valid.is_none());
        assert_eq!(
            errors,
            [error(
                "/exceedance_probability_per_cycle",
                "must be between 1e-12 and 0.1 (a probability per response cycle)"
            )]
        );
        let (valid, errors) =
            run(|errors| exceedance(errors, &root, None, None, WeightingInput::Cycles));
        assert_eq!(errors, []);
        let valid = valid.expect("the default level");
        assert_eq!(valid.exceedance, Exceedance::PerCycle(1e-8));
        assert_eq!(valid.echo.exceedance_probability_per_cycle, Some(1e-8));
    }

    #[test]
    fn a_regular_wave_steeper_than_a_seventh_is_refused_at_the_case() {
        // T = 4 s: λ = g·T²/(2π) = 9.81·16/6.2832 = 24.98 m; a = 2 m gives 2a/λ = 0.160 > 1/7.
        let case: RegularWaveCaseInput = wire(json!({"id": "steep", "amplitude_m": 2.0,
            "period_s": 4.0, "heading_deg": 90.0, "speed_knots": 0.0}));
        let root = Pointer::root();
        let cases = root.key("load_cases");
        let pointer = cases.index(0);
        let (valid, errors) =
            run(|errors| regular_wave_case(errors, &pointer, &case, None, Some(Gravity::STANDARD)));
        assert!(valid.is_none());
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, "/load_cases/0");
        assert!(errors[0].1.contains("0.1601"), "{}", errors[0].1);
    }

    #[test]
    fn only_motion_statistics_is_an_output_on_accelerations() {
        let root = Pointer::root();
        let pointer = root.key("outputs");
        let asked = [
            SpectralOutputInput::MotionStatistics,
            SpectralOutputInput::DesignWaves,
            SpectralOutputInput::MotionStatistics,
        ];
        let (valid, errors) = run(|errors| outputs(errors, &pointer, Some(&asked)));
        assert_eq!(valid, None);
        assert_eq!(
            errors,
            [
                error(
                    "/outputs/1",
                    "`design_waves` applies to cargo items in POST /v1/analyses; \
                     POST /v1/accelerations gives only motion_statistics"
                ),
                error("/outputs/2", "`motion_statistics` is asked for twice"),
            ]
        );
        let (valid, errors) = run(|errors| outputs(errors, &pointer, None));
        assert_eq!((valid, errors), (Some(false), vec![]));
    }
}
