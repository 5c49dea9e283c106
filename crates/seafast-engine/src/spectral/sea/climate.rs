//! A wave climate: sea-state classes with probabilities, a spectrum, spreading on a heading
//! step, main headings with probabilities and a speed (`docs/spectral-method.md` §4.3, §8,
//! §12.2 `wave_climate`), resolved into the cells of the long-term sums.
//!
//! ```text
//! p_s = occurrences_s / Σ occurrences          (classes with no occurrence are left out)
//! cell c = (sea state s, main heading k),  p_c = p_s·p_k
//! ```
//!
//! Cells are ordered sea-state major: c = s·K + k over the main headings of non-zero
//! probability. The distinct spectral shapes at Hs = 1 (§13) are one per period for
//! Pierson–Moskowitz and a fixed γ, and one per period and γ for γ `"dnv"` (whose γ depends
//! on Hs, so most cells have their own); each sea state names its shape.

use std::collections::HashMap;
use std::fmt;

use crate::quantities::{FieldErrors, InvalidQuantity};
use crate::spectral::sea::encounter::knots_to_metres_per_second;
use crate::spectral::sea::spectrum::{
    SpectralShape, Spectrum, SpectrumError, WavePeriod, check_period, check_significant_wave_height,
};
use crate::spectral::sea::spreading::{ANGLE_TOLERANCE_DEG, Spreading, SpreadingFunction};

/// Largest accepted speed, in knots.
pub const MAX_SPEED_KNOTS: f64 = 40.0;
/// How far the main-heading probabilities may sum from 1.
pub const HEADING_PROBABILITY_TOLERANCE: f64 = 1.0e-6;

/// Which period a scatter diagram's columns give.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PeriodParameter {
    /// The zero up-crossing period Tz (`tz`).
    ZeroUpcrossing,
    /// The spectral peak period Tp (`tp`).
    Peak,
}

impl PeriodParameter {
    /// Its name on the wire (`tz`, `tp`).
    pub const fn name(self) -> &'static str {
        match self {
            PeriodParameter::ZeroUpcrossing => "tz",
            PeriodParameter::Peak => "tp",
        }
    }

    /// A period of `seconds` of this kind.
    pub fn period(self, seconds: f64) -> WavePeriod {
        match self {
            PeriodParameter::ZeroUpcrossing => WavePeriod::ZeroUpcrossing(seconds),
            PeriodParameter::Peak => WavePeriod::Peak(seconds),
        }
    }
}

/// A scatter diagram as given.
#[derive(Debug, Clone, PartialEq)]
pub struct ScatterDiagram {
    /// What the period classes are.
    pub period_parameter: PeriodParameter,
    /// The Hs class mid-values, in m: positive, strictly increasing.
    pub significant_wave_heights_m: Vec<f64>,
    /// The period class mid-values, in s: positive, strictly increasing.
    pub periods_s: Vec<f64>,
    /// Occurrences `[Hs class][period class]`, each finite and ≥ 0, with a positive total
    /// (any unit: only their ratios count).
    pub occurrences: Vec<Vec<f64>>,
}

/// The main headings as given.
#[derive(Debug, Clone, PartialEq)]
pub enum MainHeadings {
    /// n equally likely headings 0°, 360°/n, …; n must divide 360°/Δ.
    EquallySpaced(usize),
    /// Headings with their probabilities, which must sum to 1 (±10⁻⁶).
    Explicit(Vec<MainHeadingInput>),
}

/// One explicitly given main heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainHeadingInput {
    /// The canonical heading β (waves travel to), in degrees: in [0, 360), a multiple of Δ.
    pub heading_deg: f64,
    /// Its probability, in [0, 1].
    pub probability: f64,
}

/// A wave climate as given, in engine units (the preset of [`iacs`](super::iacs) is one).
#[derive(Debug, Clone, PartialEq)]
pub struct WaveClimateInput {
    /// The sea-state classes.
    pub scatter: ScatterDiagram,
    /// The spectrum of every sea state.
    pub spectrum: Spectrum,
    /// The spreading function.
    pub spreading: SpreadingFunction,
    /// The spreading and heading step Δ, in degrees (1 … 30, dividing 360).
    pub spreading_step_deg: f64,
    /// The main headings.
    pub main_headings: MainHeadings,
    /// The ship's speed, in knots (0 … 40).
    pub speed_knots: f64,
}

/// The input of a wave climate a rejection is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WaveClimateField {
    /// `hs_m` as a whole (empty).
    SignificantWaveHeights,
    /// `hs_m[index]`.
    SignificantWaveHeight {
        /// Its position.
        index: usize,
    },
    /// `period_s` as a whole (empty).
    Periods,
    /// `period_s[index]`.
    Period {
        /// Its position.
        index: usize,
    },
    /// `occurrences` as a whole (row count, total).
    Occurrences,
    /// `occurrences[row]` (its length).
    OccurrenceRow {
        /// The Hs class.
        row: usize,
    },
    /// `occurrences[row][column]`.
    Occurrence {
        /// The Hs class.
        row: usize,
        /// The period class.
        column: usize,
    },
    /// `spectrum` (γ `"dnv"` with a Tz scatter).
    Spectrum,
    /// `spreading_step_deg`.
    SpreadingStep,
    /// `main_headings` as a whole (count, probability sum).
    MainHeadings,
    /// `main_headings[index].heading_deg`.
    MainHeading {
        /// Its position.
        index: usize,
    },
    /// `main_headings[index].probability`.
    MainHeadingProbability {
        /// Its position.
        index: usize,
    },
    /// `speed_knots`.
    SpeedKnots,
}

impl fmt::Display for WaveClimateField {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            WaveClimateField::SignificantWaveHeights => formatter.write_str("hs_m"),
            WaveClimateField::SignificantWaveHeight { index } => write!(formatter, "hs_m[{index}]"),
            WaveClimateField::Periods => formatter.write_str("period_s"),
            WaveClimateField::Period { index } => write!(formatter, "period_s[{index}]"),
            WaveClimateField::Occurrences => formatter.write_str("occurrences"),
            WaveClimateField::OccurrenceRow { row } => write!(formatter, "occurrences[{row}]"),
            WaveClimateField::Occurrence { row, column } => {
                write!(formatter, "occurrences[{row}][{column}]")
            }
            WaveClimateField::Spectrum => formatter.write_str("spectrum"),
            WaveClimateField::SpreadingStep => formatter.write_str("spreading_step_deg"),
            WaveClimateField::MainHeadings => formatter.write_str("main_headings"),
            WaveClimateField::MainHeading { index } => {
                write!(formatter, "main_headings[{index}].heading_deg")
            }
            WaveClimateField::MainHeadingProbability { index } => {
                write!(formatter, "main_headings[{index}].probability")
            }
            WaveClimateField::SpeedKnots => formatter.write_str("speed_knots"),
        }
    }
}

/// A sea-state class with a non-zero occurrence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaStateClass {
    /// Hs (class mid-value), in m.
    pub significant_wave_height_m: f64,
    /// The period (class mid-value) as given, in s, of the climate's period parameter.
    pub period_s: f64,
    /// p_s = occurrences/total.
    pub probability: f64,
    /// Its shape in [`WaveClimate::shapes`].
    pub shape_index: usize,
}

/// A main heading with its probability.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainHeading {
    /// β_k, in degrees, in [0, 360).
    pub heading_deg: f64,
    /// Its index among the absolute headings (multiples of Δ).
    pub absolute_heading_index: usize,
    /// p_k, renormalised so that the headings sum to 1 exactly.
    pub probability: f64,
}

/// A cell of the long-term sums: one sea state under one main heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClimateCell {
    /// p_c = p_s·p_k.
    pub probability: f64,
    /// Its sea state in [`WaveClimate::sea_states`].
    pub sea_state: usize,
    /// Its main heading in [`WaveClimate::main_headings`].
    pub main_heading: usize,
    /// Hs of the sea state, in m (its spectrum is Hs² times the shape's).
    pub significant_wave_height_m: f64,
    /// The sea state's shape in [`WaveClimate::shapes`].
    pub shape_index: usize,
    /// The main heading's index among the absolute headings.
    pub absolute_heading_index: usize,
}

/// A validated wave climate, resolved into sea states, shapes and cells.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveClimate {
    period_parameter: PeriodParameter,
    spectrum: Spectrum,
    spreading: Spreading,
    main_headings: Vec<MainHeading>,
    speed_knots: f64,
    sea_states: Vec<SeaStateClass>,
    shapes: Vec<SpectralShape>,
    cells: Vec<ClimateCell>,
    cell_probabilities: Vec<f64>,
}

impl WaveClimate {
    /// Validates `input` and resolves it; every rejected input is reported.
    pub fn new(input: WaveClimateInput) -> Result<Self, FieldErrors<WaveClimateField>> {
        let mut errors = FieldErrors::default();
        let heights = check_bins(
            &mut errors,
            &input.scatter.significant_wave_heights_m,
            WaveClimateField::SignificantWaveHeights,
            |index| WaveClimateField::SignificantWaveHeight { index },
            |value| check_significant_wave_height(value).map_err(problem),
        );
        let periods = check_bins(
            &mut errors,
            &input.scatter.periods_s,
            WaveClimateField::Periods,
            |index| WaveClimateField::Period { index },
            |value| check_period(value).map_err(problem),
        );
        let occurrences = check_occurrences(
            &mut errors,
            &input.scatter.occurrences,
            input.scatter.significant_wave_heights_m.len(),
            input.scatter.periods_s.len(),
        );
        let period_parameter = input.scatter.period_parameter;
        if input.spectrum.shape_depends_on_height()
            && period_parameter == PeriodParameter::ZeroUpcrossing
        {
            errors.push(
                WaveClimateField::Spectrum,
                InvalidQuantity::new(
                    "gamma \"dnv\" needs peak periods: give the scatter with period_parameter tp",
                ),
            );
        }
        let spreading = errors.check(
            WaveClimateField::SpreadingStep,
            Spreading::new(input.spreading, input.spreading_step_deg).map_err(problem),
        );
        let main_headings = spreading.as_ref().and_then(|spreading| {
            resolve_main_headings(&mut errors, &input.main_headings, spreading)
        });
        let speed_knots =
            errors.check(WaveClimateField::SpeedKnots, check_speed(input.speed_knots));
        let (
            Some(heights),
            Some(periods),
            Some(occurrences),
            Some(spreading),
            Some(main_headings),
            Some(speed_knots),
        ) = (
            heights,
            periods,
            occurrences,
            spreading,
            main_headings,
            speed_knots,
        )
        else {
            return Err(errors);
        };
        if !errors.is_empty() {
            return Err(errors);
        }
        // Every input is valid here, so no shape can fail; were one to, it is the spectrum's.
        let (sea_states, shapes) = match resolve_sea_states(
            &input.spectrum,
            period_parameter,
            heights,
            periods,
            &occurrences,
        ) {
            Ok(resolved) => resolved,
            Err(error) => {
                errors.push(WaveClimateField::Spectrum, problem(error));
                return Err(errors);
            }
        };
        let cells = cells(&sea_states, &main_headings);
        let cell_probabilities = cells.iter().map(|cell| cell.probability).collect();
        Ok(Self {
            period_parameter,
            spectrum: input.spectrum,
            spreading,
            main_headings,
            speed_knots,
            sea_states,
            shapes,
            cells,
            cell_probabilities,
        })
    }

    /// What the sea states' periods are.
    pub fn period_parameter(&self) -> PeriodParameter {
        self.period_parameter
    }

    /// The spectrum.
    pub fn spectrum(&self) -> &Spectrum {
        &self.spectrum
    }

    /// The spreading discretised on the heading step.
    pub fn spreading(&self) -> &Spreading {
        &self.spreading
    }

    /// The main headings, in the order given (also those of probability 0, which have no cells).
    pub fn main_headings(&self) -> &[MainHeading] {
        &self.main_headings
    }

    /// The speed, in knots.
    pub fn speed_knots(&self) -> f64 {
        self.speed_knots
    }

    /// The speed U, in m/s.
    pub fn speed_m_s(&self) -> f64 {
        knots_to_metres_per_second(self.speed_knots)
    }

    /// The sea states with a non-zero occurrence, Hs class major, in the scatter's order.
    pub fn sea_states(&self) -> &[SeaStateClass] {
        &self.sea_states
    }

    /// The distinct spectral shapes at Hs = 1 m.
    pub fn shapes(&self) -> &[SpectralShape] {
        &self.shapes
    }

    /// The cells, sea-state major.
    pub fn cells(&self) -> &[ClimateCell] {
        &self.cells
    }

    /// The cells' probabilities p_c, in the order of [`WaveClimate::cells`]; they sum to 1.
    pub fn cell_probabilities(&self) -> &[f64] {
        &self.cell_probabilities
    }
}

fn problem(error: impl fmt::Display) -> InvalidQuantity {
    InvalidQuantity::new(error.to_string())
}

fn check_speed(speed_knots: f64) -> Result<f64, InvalidQuantity> {
    if speed_knots.is_finite() && (0.0..=MAX_SPEED_KNOTS).contains(&speed_knots) {
        Ok(speed_knots)
    } else {
        Err(InvalidQuantity::new(format!(
            "must be between 0 and {MAX_SPEED_KNOTS} knots"
        )))
    }
}

/// Every sea state under every main heading of non-zero probability, sea-state major.
fn cells(sea_states: &[SeaStateClass], main_headings: &[MainHeading]) -> Vec<ClimateCell> {
    sea_states
        .iter()
        .enumerate()
        .flat_map(|(s, sea_state)| {
            main_headings
                .iter()
                .enumerate()
                .filter(|(_, heading)| heading.probability > 0.0)
                .map(move |(k, heading)| ClimateCell {
                    probability: sea_state.probability * heading.probability,
                    sea_state: s,
                    main_heading: k,
                    significant_wave_height_m: sea_state.significant_wave_height_m,
                    shape_index: sea_state.shape_index,
                    absolute_heading_index: heading.absolute_heading_index,
                })
        })
        .collect()
}

/// Every bin valid by `check` and strictly above the one before; `None` once any is rejected.
fn check_bins<'a>(
    errors: &mut FieldErrors<WaveClimateField>,
    bins: &'a [f64],
    whole: WaveClimateField,
    field: impl Fn(usize) -> WaveClimateField,
    check: impl Fn(f64) -> Result<f64, InvalidQuantity>,
) -> Option<&'a [f64]> {
    if bins.is_empty() {
        errors.push(whole, InvalidQuantity::new("must not be empty"));
        return None;
    }
    let mut valid = true;
    for (index, &value) in bins.iter().enumerate() {
        if errors.check(field(index), check(value)).is_none() {
            valid = false;
        } else if index > 0 && value <= bins[index - 1] {
            errors.push(
                field(index),
                InvalidQuantity::new("must be greater than the class before it"),
            );
            valid = false;
        }
    }
    valid.then_some(bins)
}

/// The occurrences as probabilities, `[Hs class][period class]`.
fn check_occurrences(
    errors: &mut FieldErrors<WaveClimateField>,
    occurrences: &[Vec<f64>],
    rows: usize,
    columns: usize,
) -> Option<Vec<Vec<f64>>> {
    if occurrences.len() != rows {
        errors.push(
            WaveClimateField::Occurrences,
            InvalidQuantity::new(format!(
                "must have one row per Hs class ({rows}), not {}",
                occurrences.len()
            )),
        );
        return None;
    }
    let mut valid = true;
    for (row, values) in occurrences.iter().enumerate() {
        if values.len() != columns {
            errors.push(
                WaveClimateField::OccurrenceRow { row },
                InvalidQuantity::new(format!(
                    "must have one value per period class ({columns}), not {}",
                    values.len()
                )),
            );
            valid = false;
            continue;
        }
        for (column, &value) in values.iter().enumerate() {
            if !(value.is_finite() && value >= 0.0) {
                errors.push(
                    WaveClimateField::Occurrence { row, column },
                    InvalidQuantity::new("must be a finite number greater than or equal to 0"),
                );
                valid = false;
            }
        }
    }
    if !valid {
        return None;
    }
    let total: f64 = occurrences.iter().flatten().sum();
    if !(total > 0.0 && total.is_finite()) {
        errors.push(
            WaveClimateField::Occurrences,
            InvalidQuantity::new("must have a finite, positive total"),
        );
        return None;
    }
    Some(
        occurrences
            .iter()
            .map(|row| row.iter().map(|value| value / total).collect())
            .collect(),
    )
}

/// The main headings on the step's grid with probabilities summing to 1; `None` once any
/// input is rejected.
fn resolve_main_headings(
    errors: &mut FieldErrors<WaveClimateField>,
    headings: &MainHeadings,
    spreading: &Spreading,
) -> Option<Vec<MainHeading>> {
    let count = spreading.heading_count();
    match headings {
        MainHeadings::EquallySpaced(n) => {
            if *n == 0 || !count.is_multiple_of(*n) {
                errors.push(
                    WaveClimateField::MainHeadings,
                    InvalidQuantity::new(format!(
                        "the number of equally spaced headings must divide the {count} headings \
                         of the spreading step"
                    )),
                );
                return None;
            }
            let stride = count / n;
            Some(
                (0..*n)
                    .map(|k| MainHeading {
                        heading_deg: 360.0 * k as f64 / *n as f64,
                        absolute_heading_index: k * stride,
                        probability: 1.0 / *n as f64,
                    })
                    .collect(),
            )
        }
        MainHeadings::Explicit(list) => {
            if list.is_empty() {
                errors.push(
                    WaveClimateField::MainHeadings,
                    InvalidQuantity::new("must not be empty"),
                );
                return None;
            }
            let mut valid = true;
            let mut seen: HashMap<usize, usize> = HashMap::new();
            let mut resolved = Vec::with_capacity(list.len());
            for (index, heading) in list.iter().enumerate() {
                let on_grid = heading_index(heading.heading_deg, spreading);
                match on_grid {
                    Err(message) => {
                        errors.push(WaveClimateField::MainHeading { index }, message);
                        valid = false;
                    }
                    Ok(absolute) => {
                        if let Some(first) = seen.insert(absolute, index) {
                            errors.push(
                                WaveClimateField::MainHeading { index },
                                InvalidQuantity::new(format!("repeats main heading {first}")),
                            );
                            valid = false;
                        }
                        resolved.push(MainHeading {
                            heading_deg: heading.heading_deg,
                            absolute_heading_index: absolute,
                            probability: heading.probability,
                        });
                    }
                }
                if !(heading.probability.is_finite() && (0.0..=1.0).contains(&heading.probability))
                {
                    errors.push(
                        WaveClimateField::MainHeadingProbability { index },
                        InvalidQuantity::new("must be between 0 and 1"),
                    );
                    valid = false;
                }
            }
            if !valid {
                return None;
            }
            let sum: f64 = resolved.iter().map(|heading| heading.probability).sum();
            if (sum - 1.0).abs() > HEADING_PROBABILITY_TOLERANCE {
                errors.push(
                    WaveClimateField::MainHeadings,
                    InvalidQuantity::new(format!(
                        "the probabilities must sum to 1 (±{HEADING_PROBABILITY_TOLERANCE}), not {sum}"
                    )),
                );
                return None;
            }
            for heading in &mut resolved {
                heading.probability /= sum;
            }
            Some(resolved)
        }
    }
}

/// The absolute index of a heading in [0, 360) that is a multiple of the step.
fn heading_index(heading_deg: f64, spreading: &Spreading) -> Result<usize, InvalidQuantity> {
    if !(heading_deg.is_finite() && (0.0..360.0).contains(&heading_deg)) {
        return Err(InvalidQuantity::new(
            "must be a number of degrees in [0, 360)",
        ));
    }
    let steps = (heading_deg / spreading.step_deg()).round();
    if (steps * spreading.step_deg() - heading_deg).abs() > ANGLE_TOLERANCE_DEG {
        return Err(InvalidQuantity::new(format!(
            "must be a multiple of the spreading step of {} degrees",
            spreading.step_deg()
        )));
    }
    // A heading a rounding below 360° is 0°.
    Ok(steps as usize % spreading.heading_count())
}

/// The non-empty sea states and their distinct shapes.
fn resolve_sea_states(
    spectrum: &Spectrum,
    period_parameter: PeriodParameter,
    heights: &[f64],
    periods: &[f64],
    probabilities: &[Vec<f64>],
) -> Result<(Vec<SeaStateClass>, Vec<SpectralShape>), SpectrumError> {
    let mut sea_states = Vec::new();
    let mut shapes = Vec::new();
    // (period class, γ bits) → shape: one shape per period unless γ depends on Hs.
    let mut shape_of: HashMap<(usize, u64), usize> = HashMap::new();
    for (row, &height) in heights.iter().enumerate() {
        for (column, &period_s) in periods.iter().enumerate() {
            let probability = probabilities[row][column];
            if probability <= 0.0 {
                continue;
            }
            let shape = SpectralShape::new(spectrum, period_parameter.period(period_s), height)?;
            let key = (column, shape.gamma().to_bits());
            let shape_index = *shape_of.entry(key).or_insert_with(|| {
                shapes.push(shape);
                shapes.len() - 1
            });
            sea_states.push(SeaStateClass {
                significant_wave_height_m: height,
                period_s,
                probability,
                shape_index,
            });
        }
    }
    Ok((sea_states, shapes))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::sea::spectrum::{
        JonswapGamma, JonswapNormalisation, dnv_peak_enhancement,
    };
    use approx::assert_relative_eq;

    fn small_input() -> WaveClimateInput {
        WaveClimateInput {
            scatter: ScatterDiagram {
                period_parameter: PeriodParameter::Peak,
                significant_wave_heights_m: vec![1.0, 4.0, 9.0],
                periods_s: vec![6.0, 10.0],
                occurrences: vec![vec![3.0, 1.0], vec![0.0, 4.0], vec![1.0, 1.0]],
            },
            spectrum: Spectrum::pierson_moskowitz(),
            spreading: SpreadingFunction::cos_squared(),
            spreading_step_deg: 15.0,
            main_headings: MainHeadings::Explicit(vec![
                MainHeadingInput {
                    heading_deg: 0.0,
                    probability: 0.25,
                },
                MainHeadingInput {
                    heading_deg: 90.0,
                    probability: 0.0,
                },
                MainHeadingInput {
                    heading_deg: 180.0,
                    probability: 0.75,
                },
            ]),
            speed_knots: 10.0,
        }
    }

    fn fields(input: WaveClimateInput) -> Vec<WaveClimateField> {
        WaveClimate::new(input)
            .unwrap_err()
            .iter()
            .map(|(field, _)| *field)
            .collect()
    }

    #[test]
    fn classes_become_sea_states_shapes_and_cells() {
        // 5 non-empty classes of a total 10: p = 0.3, 0.1, 0.4, 0.1, 0.1; 2 headings of
        // non-zero probability → 10 cells, p_c = p_s·p_k; the 90° heading has no cells.
        let climate = WaveClimate::new(small_input()).unwrap();
        let probabilities: Vec<f64> = climate
            .sea_states()
            .iter()
            .map(|sea| sea.probability)
            .collect();
        assert_eq!(probabilities, [0.3, 0.1, 0.4, 0.1, 0.1]);
        assert_eq!(climate.cells().len(), 10);
        assert_relative_eq!(
            climate.cell_probabilities().iter().sum::<f64>(),
            1.0,
            max_relative = 1e-15
        );
        let cell = climate.cells()[5];
        // Cell 5 = sea state 2 (Hs 4, Tp 10) under main heading 2 (180°, absolute index 12).
        assert_eq!(
            (
                cell.sea_state,
                cell.main_heading,
                cell.absolute_heading_index
            ),
            (2, 2, 12)
        );
        assert_relative_eq!(cell.probability, 0.4 * 0.75, max_relative = 1e-15);
        assert_eq!(cell.significant_wave_height_m, 4.0);
        // Pierson–Moskowitz: one shape per period, shared by all heights.
        assert_eq!(climate.shapes().len(), 2);
        let shape_of_period: Vec<usize> = climate
            .sea_states()
            .iter()
            .map(|sea| sea.shape_index)
            .collect();
        assert_eq!(shape_of_period, [0, 1, 1, 0, 1]);
        assert_relative_eq!(
            climate.shapes()[1].peak_period_s(),
            10.0,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            climate.speed_m_s(),
            10.0 * 1852.0 / 3600.0,
            max_relative = 1e-15
        );
        assert_eq!(climate.spreading().heading_count(), 24);
    }

    #[test]
    fn dnv_gamma_gives_a_shape_per_period_and_gamma() {
        // γ "dnv": Tp/√Hs = 6, 10 (Hs 1) → γ 1, 1; 3, 5 (Hs 4) → only Tp 10: 5 → γ 1;
        // Hs 9: 2 → γ 5, 3.33 → γ 5. Distinct (period, γ): (6, 1), (10, 1), (6, 5), (10, 5).
        let mut input = small_input();
        input.spectrum = Spectrum::jonswap(JonswapGamma::Dnv, JonswapNormalisation::Exact).unwrap();
        let climate = WaveClimate::new(input).unwrap();
        let gammas: Vec<f64> = climate
            .sea_states()
            .iter()
            .map(|sea| climate.shapes()[sea.shape_index].gamma())
            .collect();
        let expected: Vec<f64> = climate
            .sea_states()
            .iter()
            .map(|sea| dnv_peak_enhancement(sea.period_s, sea.significant_wave_height_m))
            .collect();
        assert_eq!(gammas, expected);
        assert_eq!(expected, [1.0, 1.0, 1.0, 5.0, 5.0]);
        assert_eq!(climate.shapes().len(), 4);
        // With a Tz scatter the rule has no Tp: refused at the spectrum.
        let mut input = small_input();
        input.spectrum = Spectrum::jonswap(JonswapGamma::Dnv, JonswapNormalisation::Dnv).unwrap();
        input.scatter.period_parameter = PeriodParameter::ZeroUpcrossing;
        assert_eq!(fields(input), [WaveClimateField::Spectrum]);
    }

    #[test]
    fn equally_spaced_headings_must_divide_the_step_grid() {
        // Δ = 15°: 24 headings; 8 divides 24 (0°, 45°, …), 5 does not.
        let mut input = small_input();
        input.main_headings = MainHeadings::EquallySpaced(8);
        let climate = WaveClimate::new(input).unwrap();
        let headings: Vec<(f64, usize)> = climate
            .main_headings()
            .iter()
            .map(|heading| (heading.heading_deg, heading.absolute_heading_index))
            .collect();
        assert_eq!(headings[1], (45.0, 3));
        assert_eq!(headings[7], (315.0, 21));
        assert!(
            climate
                .main_headings()
                .iter()
                .all(|heading| heading.probability == 0.125)
        );
        for n in [0, 5] {
            let mut input = small_input();
            input.main_headings = MainHeadings::EquallySpaced(n);
            assert_eq!(fields(input), [WaveClimateField::MainHeadings]);
        }
    }

    #[test]
    fn explicit_headings_are_checked_and_renormalised() {
        let heading = |heading_deg, probability| MainHeadingInput {
            heading_deg,
            probability,
        };
        // Within 10⁻⁶ of 1: accepted and scaled to sum to 1 exactly.
        let mut input = small_input();
        input.main_headings =
            MainHeadings::Explicit(vec![heading(30.0, 0.5), heading(345.0, 0.5000009)]);
        let climate = WaveClimate::new(input).unwrap();
        assert_relative_eq!(
            climate
                .main_headings()
                .iter()
                .map(|h| h.probability)
                .sum::<f64>(),
            1.0,
            max_relative = 1e-15
        );
        assert_eq!(climate.main_headings()[1].absolute_heading_index, 23);
        // Off the grid, out of range, repeated, bad probability, bad sum.
        let mut input = small_input();
        input.main_headings = MainHeadings::Explicit(vec![
            heading(20.0, 0.2),
            heading(360.0, 0.2),
            heading(30.0, 0.2),
            heading(30.0, 1.5),
        ]);
        assert_eq!(
            fields(input),
            [
                WaveClimateField::MainHeading { index: 0 },
                WaveClimateField::MainHeading { index: 1 },
                WaveClimateField::MainHeading { index: 3 },
                WaveClimateField::MainHeadingProbability { index: 3 },
            ]
        );
        let mut input = small_input();
        input.main_headings = MainHeadings::Explicit(vec![heading(0.0, 0.5), heading(15.0, 0.49)]);
        assert_eq!(fields(input), [WaveClimateField::MainHeadings]);
    }

    #[test]
    fn every_rejected_input_is_reported_at_once() {
        let mut input = small_input();
        input.scatter.significant_wave_heights_m = vec![1.0, 1.0, f64::NAN];
        input.scatter.periods_s = vec![0.0, 10.0];
        input.scatter.occurrences = vec![vec![3.0, -1.0], vec![0.0], vec![1.0, f64::INFINITY]];
        input.spreading_step_deg = 7.0;
        input.speed_knots = 41.0;
        assert_eq!(
            fields(input),
            [
                WaveClimateField::SignificantWaveHeight { index: 1 },
                WaveClimateField::SignificantWaveHeight { index: 2 },
                WaveClimateField::Period { index: 0 },
                WaveClimateField::Occurrence { row: 0, column: 1 },
                WaveClimateField::OccurrenceRow { row: 1 },
                WaveClimateField::Occurrence { row: 2, column: 1 },
                WaveClimateField::SpreadingStep,
                WaveClimateField::SpeedKnots,
            ]
        );
        let mut input = small_input();
        input.scatter.occurrences = vec![vec![0.0, 0.0]; 3];
        assert_eq!(fields(input), [WaveClimateField::Occurrences]);
        let mut input = small_input();
        input.scatter.occurrences.pop();
        input.scatter.periods_s.clear();
        assert_eq!(
            fields(input),
            [WaveClimateField::Periods, WaveClimateField::Occurrences]
        );
    }
}
