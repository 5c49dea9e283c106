//! A supplier's RAO table with its declared conventions, converted to the canonical table at
//! the ship's motion reference point `R` (docs/spectral-method.md §2.3 steps 1–5, in order):
//!
//! ```text
//! 1. ω from the frequency axis, ascending; β = (β₀ + s·h_deg) mod 360°
//! 2. per table point and DOF: h from amplitude/phase or re/im; trough h ← −h; per height
//!    h ← 2h; rotations in deg ×π/180; per slope h ← k·h; positive directions h ← ±h;
//!    kind h ← h/(iω_e) or −h/ω_e², ω_e = ω − k·U·cos β at the table's speed
//! 3. phase origin P → table reference point R_t:  h ← h·e^{−ik(q_x cos β + q_y sin β)}, q = P − R_t
//! 4. a half table mirrored, H_j(360° − β) = σ_j·H_j(β), R_t on the centre line (±1 mm)
//! 5. to R: H_t ← H_t + H_r × (R − R_t), then the phase origin R_t → R (step 3, q = R_t − R)
//! ```
//!
//! Every problem of the table is collected before it is refused, each with the field, DOF,
//! heading index and frequency index (in the table's own order) it is about.

use nalgebra::Complex;

use crate::quantities::{
    Gravity, InvalidQuantity, MAX_COORDINATE_M, bounded, non_negative, positive,
};
use crate::spectral::raos::conventions::{
    CrossChecks, HeadingsProvided, MIN_ENCOUNTER_FREQUENCY_RAD_S, OutsideRange, TableConventions,
    ValueFormat,
};
use crate::spectral::raos::rao::{Dof, Rao};
pub use crate::spectral::raos::table_error::{TableError, TableField, ValueComponent};
use crate::spectral::sea::encounter::{
    METRES_PER_SECOND_PER_KNOT, encounter_frequency, heading_cos_sin, wave_number,
};
use crate::{ShipPoint, ShipVector};

/// The fewest frequencies a table may have.
pub const MIN_FREQUENCIES: usize = 5;
/// The most frequencies a table may have.
pub const MAX_FREQUENCIES: usize = 500;
/// The most headings a table may have (0° … 360° every 5°, or a half every 2.5°).
pub const MAX_HEADINGS: usize = 73;
/// The largest gap between consecutive headings around the circle, after mirroring, in deg.
pub const MAX_HEADING_GAP_DEG: f64 = 30.0;
/// The highest table speed, in kn.
pub const MAX_SPEED_KNOTS: f64 = 40.0;
/// How far `heading_of_beam_sea_from_starboard` may map from 90°, in deg; also how far a half
/// table's heading may lie outside its half (it is then moved onto the end).
pub const HEADING_TOLERANCE_DEG: f64 = 0.01;
/// How far a half table's reference point may lie off the centre line, in m.
pub const CENTRE_LINE_TOLERANCE_M: f64 = 0.001;
/// The tolerance of the mirror check and of a repeated heading, per unit of the DOF's
/// largest |H_j| over the table.
pub const MIRROR_TOLERANCE: f64 = 0.05;
/// Sanity limit of a tabulated heading's magnitude, in deg (two turns either way).
pub const MAX_ABS_HEADING_DEG: f64 = 720.0;
/// Sanity limit of a tabulated frequency once in rad/s (a period of 0.063 s).
pub const MAX_FREQUENCY_RAD_S: f64 = 100.0;
/// Sanity limit of a tabulated amplitude, real or imaginary part, in the table's units.
pub const MAX_TABULATED_MAGNITUDE: f64 = 1.0e6;
/// Two canonical headings closer than this (deg) are the same heading (0° and 360°; a
/// heading and the mirror found for it).
pub(crate) const SAME_HEADING_DEG: f64 = 1.0e-6;
/// Canonical headings are rounded to 1/this of a degree, so that a heading in rad echoes as
/// 30° rather than 29.999999999999996° and its mirror is found.
const HEADING_STEPS_PER_DEG: f64 = 1.0e9;

/// The two arrays of one DOF as tabulated, each `[heading][frequency]` in the table's order.
#[derive(Debug, Clone, PartialEq)]
pub enum TabulatedDof {
    /// Amplitudes (≥ 0) and phases (in the table's phase unit and sense).
    AmplitudePhase {
        /// `[heading][frequency]` amplitudes.
        amplitude: Vec<Vec<f64>>,
        /// `[heading][frequency]` phases.
        phase: Vec<Vec<f64>>,
    },
    /// Real and imaginary parts (in the table's time dependence).
    RealImaginary {
        /// `[heading][frequency]` real parts.
        re: Vec<Vec<f64>>,
        /// `[heading][frequency]` imaginary parts.
        im: Vec<Vec<f64>>,
    },
}

impl TabulatedDof {
    /// The two arrays with the component each holds.
    fn arrays(&self) -> [(ValueComponent, &Vec<Vec<f64>>); 2] {
        match self {
            TabulatedDof::AmplitudePhase { amplitude, phase } => [
                (ValueComponent::Amplitude, amplitude),
                (ValueComponent::Phase, phase),
            ],
            TabulatedDof::RealImaginary { re, im } => {
                [(ValueComponent::Real, re), (ValueComponent::Imaginary, im)]
            }
        }
    }

    /// The two numbers at one table point (indices already checked against the shape).
    fn pair(&self, heading: usize, frequency: usize) -> (f64, f64) {
        let [(_, first), (_, second)] = self.arrays();
        (first[heading][frequency], second[heading][frequency])
    }

    fn matches(&self, format: ValueFormat) -> bool {
        matches!(
            (self, format),
            (
                TabulatedDof::AmplitudePhase { .. },
                ValueFormat::AmplitudePhase { .. }
            ) | (
                TabulatedDof::RealImaginary { .. },
                ValueFormat::RealImaginary { .. }
            )
        )
    }
}

/// A supplier's RAO table as given (`ship.raos` with `source: table`).
#[derive(Debug, Clone, PartialEq)]
pub struct SupplierTable {
    /// Every declared convention.
    pub conventions: TableConventions,
    /// The table's heading of waves from the starboard beam, in its heading unit (must map
    /// to 90°).
    pub heading_of_beam_sea_from_starboard: f64,
    /// The frequency axis, in the unit of `conventions.frequency_axis`, strictly monotone.
    pub frequencies: Vec<f64>,
    /// The headings, in the table's heading unit and sense.
    pub headings: Vec<f64>,
    /// Per DOF in the order of [`Dof::ALL`], the values `[heading][frequency]`.
    pub values: [TabulatedDof; 6],
    /// The point R_t the motions are of, in ship axes (m).
    pub motion_reference_point_m: ShipPoint,
    /// The point whose wave crest the phases refer to, in ship axes (m; z ignored).
    pub phase_origin_m: ShipPoint,
    /// The ship's speed the table holds at, in kn (0 … 40).
    pub speed_knots: f64,
}

/// The canonical RAO table at the ship's motion reference point `R`: frequencies in rad/s
/// ascending, headings in deg canonical around the full circle ascending, a [`Rao`] per
/// heading and frequency after steps 1–5 (the echo of docs/spectral-method.md §12.4), with
/// the table's outside-range policy, speed and cross-check setting.
#[derive(Debug, Clone, PartialEq)]
pub struct CanonicalTable {
    frequencies_rad_s: Vec<f64>,
    headings_deg: Vec<f64>,
    /// Heading-major: `values[heading · frequencies + frequency]`.
    values: Vec<Rao>,
    /// The table after step 4 at its own reference point, kept for the mirror check when the
    /// table is a full circle with its reference point on the centre line.
    mirror_checked_values: Option<Vec<Rao>>,
    headings_provided: HeadingsProvided,
    speed_knots: f64,
    outside_range: OutsideRange,
    cross_checks: CrossChecks,
    gravity: Gravity,
}

/// One canonical heading of the table being converted, with its values in ascending ω.
struct Column {
    heading_deg: f64,
    /// The heading's index in the supplier's table (a mirrored heading has its source's).
    index: usize,
    values: Vec<Rao>,
}

/// What the conversion needs of a table whose every field has been checked.
struct CheckedTable {
    speed_knots: f64,
    reference: ShipPoint,
    phase_origin: ShipPoint,
    /// (supplier index, ω in rad/s) in ascending ω.
    frequencies: Vec<(usize, f64)>,
    /// The canonical heading of each supplier heading, in the supplier's order.
    headings: Vec<f64>,
}

impl CheckedTable {
    /// Every check of the table's own fields, all problems collected.
    fn new(
        table: &SupplierTable,
        centerline_y_m: f64,
        gravity: Gravity,
    ) -> Result<Self, Vec<TableError>> {
        let mut errors = Vec::new();
        let speed_knots = check_field(
            &mut errors,
            TableField::SpeedKnots,
            non_negative(table.speed_knots, MAX_SPEED_KNOTS),
        );
        let reference = check_point(
            &mut errors,
            TableField::MotionReferencePoint,
            table.motion_reference_point_m,
        );
        let phase_origin = check_point(&mut errors, TableField::PhaseOrigin, table.phase_origin_m);
        check_beam_sea(&mut errors, table);
        let frequencies = frequency_order(&mut errors, table);
        let headings = canonical_headings(&mut errors, table);
        let off_centre_line =
            (table.motion_reference_point_m.y - centerline_y_m).abs() > CENTRE_LINE_TOLERANCE_M;
        if is_half(&table.conventions) && off_centre_line {
            errors.push(TableError::ReferencePointOffCentreLine {
                y_m: table.motion_reference_point_m.y,
                centerline_y_m,
            });
        }
        check_values(&mut errors, table);
        if let (Some(speed_knots), Some(frequencies), Some(headings)) =
            (speed_knots, &frequencies, &headings)
        {
            check_encounter_frequencies(
                &mut errors,
                table,
                frequencies,
                headings,
                speed_knots,
                gravity,
            );
        }
        match (speed_knots, reference, phase_origin, frequencies, headings) {
            (
                Some(speed_knots),
                Some(reference),
                Some(phase_origin),
                Some(frequencies),
                Some(headings),
            ) if errors.is_empty() => Ok(Self {
                speed_knots,
                reference,
                phase_origin,
                frequencies,
                headings,
            }),
            _ => Err(errors),
        }
    }

    /// Steps 2 and 3: per supplier heading, the canonical values at the table's reference
    /// point with the phase origin there, in ascending canonical heading.
    fn columns(&self, table: &SupplierTable, gravity: Gravity) -> Vec<Column> {
        let origin_offset = self.phase_origin - self.reference;
        let mut columns: Vec<Column> = self
            .headings
            .iter()
            .enumerate()
            .map(|(index, &heading_deg)| Column {
                heading_deg,
                index,
                values: self
                    .frequencies
                    .iter()
                    .map(|&(frequency, omega)| {
                        let point = TablePoint {
                            heading: index,
                            frequency,
                            omega,
                            heading_deg,
                        };
                        point.canonical(table, self.speed_knots, gravity)
                            * phase_shift(omega, heading_deg, &origin_offset, gravity)
                    })
                    .collect(),
            })
            .collect();
        columns.sort_by(|a, b| a.heading_deg.total_cmp(&b.heading_deg));
        columns
    }
}

fn is_half(conventions: &TableConventions) -> bool {
    conventions.headings_provided != HeadingsProvided::FullCircle
}

impl CanonicalTable {
    /// Converts `table` to canonical at the ship's motion reference point
    /// `motion_reference_m` (m), with the ship's centre line at `centerline_y_m` (m) and
    /// gravity `gravity`; every problem of the table, or the canonical table.
    pub fn new(
        table: &SupplierTable,
        motion_reference_m: ShipPoint,
        centerline_y_m: f64,
        gravity: Gravity,
    ) -> Result<Self, Vec<TableError>> {
        let conventions = &table.conventions;
        let checked = CheckedTable::new(table, centerline_y_m, gravity)?;
        let mut errors = Vec::new();
        let columns = merge_repeated_headings(&mut errors, checked.columns(table, gravity));
        if !errors.is_empty() {
            return Err(errors);
        }
        // Step 4.
        let half = is_half(conventions);
        let columns = if half { mirror_half(columns) } else { columns };
        let reference = checked.reference;
        let on_centre_line = (reference.y - centerline_y_m).abs() <= CENTRE_LINE_TOLERANCE_M;
        let mirror_checked_values = (!half && on_centre_line).then(|| {
            columns
                .iter()
                .flat_map(|column| &column.values)
                .copied()
                .collect()
        });
        // Step 5.
        let lever = motion_reference_m - reference;
        let shift_origin = reference - motion_reference_m;
        let omegas: Vec<f64> = checked
            .frequencies
            .iter()
            .map(|&(_, omega)| omega)
            .collect();
        let values = columns.iter().flat_map(|column| {
            column.values.iter().zip(&omegas).map(move |(rao, &omega)| {
                Rao::from_parts(rao.translation_at(&lever), rao.rotation())
                    * phase_shift(omega, column.heading_deg, &shift_origin, gravity)
            })
        });
        Ok(Self {
            values: values.collect(),
            headings_deg: columns.iter().map(|column| column.heading_deg).collect(),
            frequencies_rad_s: omegas,
            mirror_checked_values,
            headings_provided: conventions.headings_provided,
            speed_knots: checked.speed_knots,
            outside_range: conventions.outside_range,
            cross_checks: conventions.cross_checks,
            gravity,
        })
    }

    /// The table frequencies ω, in rad/s, ascending.
    pub fn frequencies_rad_s(&self) -> &[f64] {
        &self.frequencies_rad_s
    }

    /// The canonical headings β, in deg, ascending in [0°, 360°), around the full circle.
    pub fn headings_deg(&self) -> &[f64] {
        &self.headings_deg
    }

    /// The RAOs of one heading (by its index in [`Self::headings_deg`]) at the table
    /// frequencies in ascending order; `None` beyond the last heading.
    pub fn heading_values(&self, heading_index: usize) -> Option<&[Rao]> {
        self.values
            .chunks(self.frequencies_rad_s.len())
            .nth(heading_index)
    }

    /// The canonical values of one DOF, `[heading][frequency]` in the order of
    /// [`Self::headings_deg`] and [`Self::frequencies_rad_s`] (m/m or rad/m), for the echo.
    pub fn dof_values(&self, dof: Dof) -> Vec<Vec<Complex<f64>>> {
        self.values
            .chunks(self.frequencies_rad_s.len())
            .map(|row| row.iter().map(|rao| rao[dof]).collect())
            .collect()
    }

    /// The RAO at table point (heading index, frequency index), both in range.
    pub(super) fn at_point(&self, heading_index: usize, frequency_index: usize) -> Rao {
        self.values[heading_index * self.frequencies_rad_s.len() + frequency_index]
    }

    /// The table after step 4 at its own reference point, heading-major like the canonical
    /// values, when the mirror check applies (a full circle with its reference point on the
    /// centre line).
    pub(super) fn mirror_checked_values(&self) -> Option<&[Rao]> {
        self.mirror_checked_values.as_deref()
    }

    /// Which headings the supplier gave.
    pub fn headings_provided(&self) -> HeadingsProvided {
        self.headings_provided
    }

    /// The speed the table holds at, in kn.
    pub fn speed_knots(&self) -> f64 {
        self.speed_knots
    }

    /// The speed the table holds at, in m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_knots * METRES_PER_SECOND_PER_KNOT
    }

    /// The RAO outside the table's band.
    pub fn outside_range(&self) -> OutsideRange {
        self.outside_range
    }

    /// What a failed cross-check does.
    pub fn cross_checks(&self) -> CrossChecks {
        self.cross_checks
    }

    /// The gravity the table was converted with (k = ω²/g), in m/s².
    pub fn gravity(&self) -> Gravity {
        self.gravity
    }
}

fn check_field(
    errors: &mut Vec<TableError>,
    field: TableField,
    result: Result<f64, InvalidQuantity>,
) -> Option<f64> {
    result
        .map_err(|problem| errors.push(TableError::Field { field, problem }))
        .ok()
}

/// The point, when each coordinate is finite and within the sanity limit.
fn check_point(
    errors: &mut Vec<TableError>,
    field: TableField,
    point: ShipPoint,
) -> Option<ShipPoint> {
    let problem = point
        .iter()
        .find_map(|&coordinate| bounded(coordinate, MAX_COORDINATE_M).err());
    match problem {
        Some(problem) => {
            errors.push(TableError::Field { field, problem });
            None
        }
        None => Some(point),
    }
}

/// A tabulated heading in deg of the table's unit, within the sanity limit.
fn heading_value(conventions: &TableConventions, value: f64) -> Result<f64, InvalidQuantity> {
    let degrees = conventions.heading_unit.to_degrees(value);
    if !value.is_finite() {
        Err(InvalidQuantity::new("must be a finite number"))
    } else if degrees.abs() > MAX_ABS_HEADING_DEG {
        Err(InvalidQuantity::new(format!(
            "must be between -{MAX_ABS_HEADING_DEG} and {MAX_ABS_HEADING_DEG} degrees"
        )))
    } else {
        Ok(value)
    }
}

/// The canonical heading of a valid tabulated heading, rounded to 10⁻⁹°.
fn canonical_heading(conventions: &TableConventions, value: f64) -> f64 {
    let heading = conventions.canonical_heading_deg(value);
    let rounded = (heading * HEADING_STEPS_PER_DEG).round() / HEADING_STEPS_PER_DEG;
    if rounded >= 360.0 { 0.0 } else { rounded }
}

/// The distance between two headings around the circle, in deg (0 … 180).
fn circular_distance_deg(a: f64, b: f64) -> f64 {
    let difference = (a - b).rem_euclid(360.0);
    difference.min(360.0 - difference)
}

fn check_beam_sea(errors: &mut Vec<TableError>, table: &SupplierTable) {
    let field = TableField::HeadingOfBeamSeaFromStarboard;
    let Some(value) = check_field(
        errors,
        field,
        heading_value(&table.conventions, table.heading_of_beam_sea_from_starboard),
    ) else {
        return;
    };
    let maps_to_deg = table.conventions.canonical_heading_deg(value);
    if circular_distance_deg(maps_to_deg, 90.0) > HEADING_TOLERANCE_DEG {
        errors.push(TableError::BeamSeaHeading { maps_to_deg });
    }
}

/// Step 1 for the frequencies: (supplier index, ω in rad/s) in ascending ω, when the axis is
/// valid.
fn frequency_order(
    errors: &mut Vec<TableError>,
    table: &SupplierTable,
) -> Option<Vec<(usize, f64)>> {
    let values = &table.frequencies;
    let before = errors.len();
    if !(MIN_FREQUENCIES..=MAX_FREQUENCIES).contains(&values.len()) {
        errors.push(TableError::FrequencyCount {
            count: values.len(),
        });
    }
    let axis = table.conventions.frequency_axis;
    let mut order = Vec::with_capacity(values.len());
    for (index, &value) in values.iter().enumerate() {
        let omega = positive(value, f64::MIN_POSITIVE, f64::MAX).and_then(|value| {
            let omega = axis.to_rad_s(value);
            if omega > MAX_FREQUENCY_RAD_S {
                Err(InvalidQuantity::new(format!(
                    "must be a wave frequency of at most {MAX_FREQUENCY_RAD_S} rad/s"
                )))
            } else {
                Ok(omega)
            }
        });
        match omega {
            Ok(omega) => order.push((index, omega)),
            Err(problem) => errors.push(TableError::Frequency { index, problem }),
        }
    }
    if errors.len() > before {
        return None;
    }
    let ascending = values.len() < 2 || values[1] > values[0];
    for index in 1..values.len() {
        let step = values[index] - values[index - 1];
        if !(if ascending { step > 0.0 } else { step < 0.0 }) {
            errors.push(TableError::FrequenciesNotMonotone { index });
        }
    }
    if errors.len() > before {
        return None;
    }
    order.sort_by(|a, b| a.1.total_cmp(&b.1));
    Some(order)
}

/// Step 1 for the headings: the canonical heading of each supplier heading (in its order), a
/// half table's near ends moved onto its ends, when every heading is valid, inside its half
/// and the gaps after mirroring are at most 30°.
fn canonical_headings(errors: &mut Vec<TableError>, table: &SupplierTable) -> Option<Vec<f64>> {
    let conventions = &table.conventions;
    let before = errors.len();
    if table.headings.is_empty() || table.headings.len() > MAX_HEADINGS {
        errors.push(TableError::HeadingCount {
            count: table.headings.len(),
        });
    }
    let mut headings = Vec::with_capacity(table.headings.len());
    for (index, &value) in table.headings.iter().enumerate() {
        match heading_value(conventions, value) {
            Ok(value) => headings.push(canonical_heading(conventions, value)),
            Err(problem) => errors.push(TableError::Heading { index, problem }),
        }
    }
    if errors.len() > before {
        return None;
    }
    let half_middle = match conventions.headings_provided {
        HeadingsProvided::FullCircle => None,
        HeadingsProvided::StarboardHalf => Some(90.0),
        HeadingsProvided::PortHalf => Some(270.0),
    };
    if let Some(middle) = half_middle {
        for (index, heading) in headings.iter_mut().enumerate() {
            if circular_distance_deg(*heading, middle) > 90.0 + HEADING_TOLERANCE_DEG {
                errors.push(TableError::HeadingOutsideHalf {
                    index,
                    maps_to_deg: *heading,
                });
            } else if circular_distance_deg(*heading, 0.0) <= HEADING_TOLERANCE_DEG {
                *heading = 0.0;
            } else if circular_distance_deg(*heading, 180.0) <= HEADING_TOLERANCE_DEG {
                *heading = 180.0;
            }
        }
        for end_deg in [0.0, 180.0] {
            if !headings.contains(&end_deg) {
                errors.push(TableError::HalfTableEndMissing { end_deg });
            }
        }
    }
    if errors.len() > before {
        return None;
    }
    let mut circle: Vec<f64> = headings.clone();
    if half_middle.is_some() {
        circle.extend(headings.iter().map(|&heading| mirror_heading(heading)));
    }
    circle.sort_by(f64::total_cmp);
    for (position, &from_deg) in circle.iter().enumerate() {
        let to_deg = circle[(position + 1) % circle.len()];
        let gap = (to_deg - from_deg).rem_euclid(360.0);
        // A single heading leaves the whole circle as its gap.
        let gap = if circle.len() == 1 { 360.0 } else { gap };
        if gap > MAX_HEADING_GAP_DEG {
            errors.push(TableError::HeadingGap { from_deg, to_deg });
        }
    }
    (errors.len() == before).then_some(headings)
}

/// The canonical heading 360° − β, in [0°, 360°).
fn mirror_heading(heading_deg: f64) -> f64 {
    if heading_deg == 0.0 {
        0.0
    } else {
        360.0 - heading_deg
    }
}

/// Checks every DOF's arrays: the declared format, one row per heading and one value per
/// frequency, finite values within the sanity limit, amplitudes ≥ 0.
fn check_values(errors: &mut Vec<TableError>, table: &SupplierTable) {
    let rows = table.headings.len();
    let columns = table.frequencies.len();
    for dof in Dof::ALL {
        let tabulated = &table.values[dof.index()];
        if !tabulated.matches(table.conventions.value_format) {
            errors.push(TableError::ValueFormatMismatch { dof });
            continue;
        }
        for (component, array) in tabulated.arrays() {
            if array.len() != rows {
                errors.push(TableError::HeadingRows {
                    dof,
                    component,
                    count: array.len(),
                    expected: rows,
                });
                continue;
            }
            for (heading, row) in array.iter().enumerate() {
                if row.len() != columns {
                    errors.push(TableError::FrequencyColumns {
                        dof,
                        component,
                        heading,
                        count: row.len(),
                        expected: columns,
                    });
                    continue;
                }
                for (frequency, &value) in row.iter().enumerate() {
                    if let Some(problem) = value_problem(component, value) {
                        errors.push(TableError::Value {
                            dof,
                            component,
                            heading,
                            frequency,
                            problem,
                        });
                    }
                }
            }
        }
    }
}

fn value_problem(component: ValueComponent, value: f64) -> Option<InvalidQuantity> {
    if !value.is_finite() {
        Some(InvalidQuantity::new("must be a finite number"))
    } else if component == ValueComponent::Amplitude && value < 0.0 {
        Some(InvalidQuantity::new("must not be negative"))
    } else if component != ValueComponent::Phase && value.abs() > MAX_TABULATED_MAGNITUDE {
        Some(InvalidQuantity::new(format!(
            "must be at most {MAX_TABULATED_MAGNITUDE} in magnitude"
        )))
    } else {
        None
    }
}

/// A velocity or acceleration table needs |ω_e| ≥ 0.05 rad/s at every point.
fn check_encounter_frequencies(
    errors: &mut Vec<TableError>,
    table: &SupplierTable,
    frequencies: &[(usize, f64)],
    headings: &[f64],
    speed_knots: f64,
    gravity: Gravity,
) {
    if !table.conventions.kind.divides_by_encounter_frequency() {
        return;
    }
    let speed = speed_knots * METRES_PER_SECOND_PER_KNOT;
    for (heading, &heading_deg) in headings.iter().enumerate() {
        for &(frequency, omega) in frequencies {
            let encounter = encounter_frequency(omega, heading_deg, speed, gravity);
            if encounter.abs() < MIN_ENCOUNTER_FREQUENCY_RAD_S {
                errors.push(TableError::EncounterFrequency {
                    heading,
                    frequency,
                    encounter_frequency_rad_s: encounter,
                });
            }
        }
    }
}

/// One point of a supplier's table: its indices there and its ω and canonical β.
struct TablePoint {
    heading: usize,
    frequency: usize,
    omega: f64,
    heading_deg: f64,
}

impl TablePoint {
    /// Step 2: the canonical displacement RAO at this point of `table` (shape checked), its
    /// phase still relative to the crest at the supplier's phase origin.
    fn canonical(&self, table: &SupplierTable, speed_knots: f64, gravity: Gravity) -> Rao {
        let conventions = &table.conventions;
        let k = wave_number(self.omega, gravity);
        let speed = speed_knots * METRES_PER_SECOND_PER_KNOT;
        let encounter = encounter_frequency(self.omega, self.heading_deg, speed, gravity);
        let mut rao = Rao::ZERO;
        for dof in Dof::ALL {
            let (first, second) = table.values[dof.index()].pair(self.heading, self.frequency);
            let (factor, per_slope) = conventions.value_factor(dof);
            let factor = if per_slope { factor * k } else { factor };
            let value = conventions.value_format.complex_value(first, second) * factor;
            rao[dof] = conventions.kind.to_displacement(value, encounter);
        }
        rao
    }
}

/// The factor `e^{−ik(q_x cos β + q_y sin β)}` that refers a value relative to the crest at a
/// point q (m) from the new phase origin to the crest at that origin (q.z ignored).
pub(super) fn phase_shift(
    omega: f64,
    heading_deg: f64,
    offset_m: &ShipVector,
    gravity: Gravity,
) -> Complex<f64> {
    let (cos, sin) = heading_cos_sin(heading_deg);
    let k = wave_number(omega, gravity);
    Complex::from_polar(1.0, -k * (offset_m.x * cos + offset_m.y * sin))
}

/// The largest |H_j| over the whole table, per DOF.
pub(super) fn largest_magnitudes<'a>(values: impl Iterator<Item = &'a Rao>) -> [f64; 6] {
    let mut largest = [0.0_f64; 6];
    for rao in values {
        for dof in Dof::ALL {
            largest[dof.index()] = largest[dof.index()].max(rao[dof].norm());
        }
    }
    largest
}

/// The largest |a_j − b_j| of `dof` over two value sets of one heading (ascending ω), with
/// the index of the frequency where it is reached (the first of equals).
pub(super) fn largest_deviation(first: &[Rao], second: &[Rao], dof: Dof) -> (usize, f64) {
    first
        .iter()
        .zip(second)
        .map(|(a, b)| (a[dof] - b[dof]).norm())
        .enumerate()
        .fold((0, 0.0), |worst, (index, deviation)| {
            if deviation > worst.1 {
                (index, deviation)
            } else {
                worst
            }
        })
}

/// Repeated canonical headings (0° and 360°, say) kept once, when their values agree.
fn merge_repeated_headings(errors: &mut Vec<TableError>, columns: Vec<Column>) -> Vec<Column> {
    let largest = largest_magnitudes(columns.iter().flat_map(|column| &column.values));
    let mut merged: Vec<Column> = Vec::with_capacity(columns.len());
    for column in columns {
        let first = merged.iter().find(|kept| {
            circular_distance_deg(kept.heading_deg, column.heading_deg) < SAME_HEADING_DEG
        });
        match first {
            Some(first) => {
                for dof in Dof::ALL {
                    let (_, deviation) = largest_deviation(&first.values, &column.values, dof);
                    if deviation > MIRROR_TOLERANCE * largest[dof.index()] {
                        errors.push(TableError::ConflictingRepeatedHeading {
                            index: column.index,
                            first_index: first.index,
                            dof,
                        });
                    }
                }
            }
            None => merged.push(column),
        }
    }
    merged
}

/// Step 4: a half table completed by its mirror image, ascending in heading.
fn mirror_half(columns: Vec<Column>) -> Vec<Column> {
    let mirrored: Vec<Column> = columns
        .iter()
        .filter(|column| column.heading_deg != 0.0 && column.heading_deg != 180.0)
        .map(|column| Column {
            heading_deg: mirror_heading(column.heading_deg),
            index: column.index,
            values: column.values.iter().map(Rao::mirrored).collect(),
        })
        .collect();
    let mut all = columns;
    all.extend(mirrored);
    all.sort_by(|a, b| a.heading_deg.total_cmp(&b.heading_deg));
    all
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::conventions::{
        AngleUnit, FrequencyAxis, HeadingRotation, HeadingZero, HeavePositive, MotionKind, Per,
        PhaseReferenceEvent, PhaseSense, PitchPositive, PositiveDirections, RollPositive,
        RotationPer, SurgePositive, SwayPositive, TimeDependence, YawPositive,
    };
    use crate::spectral::raos::fixtures::{
        TableLayout, encode_table, largest_deviation_from_raft, raft_table,
    };
    use approx::assert_abs_diff_eq;
    use proptest::prelude::*;

    const FREQUENCIES: [f64; 5] = [0.2, 0.4, 0.5, 0.8, 1.2];

    fn canonical() -> TableConventions {
        TableConventions::canonical(OutsideRange::Zero, CrossChecks::Enforce)
    }

    fn every_30_deg() -> Vec<f64> {
        (0..12).map(|step| 30.0 * f64::from(step)).collect()
    }

    fn layout(headings_deg: Vec<f64>) -> TableLayout {
        TableLayout {
            frequencies_rad_s: FREQUENCIES.to_vec(),
            headings_deg,
            table_reference_m: ShipPoint::origin(),
            phase_origin_m: ShipPoint::origin(),
            speed_knots: 0.0,
        }
    }

    /// `canonical` written in `conventions` on [`FREQUENCIES`] and `headings_deg`, all
    /// points at the origin, at rest.
    fn encoded(
        conventions: TableConventions,
        headings_deg: Vec<f64>,
        canonical: impl Fn(usize, usize) -> Rao,
    ) -> SupplierTable {
        encode_table(
            conventions,
            &layout(headings_deg),
            ShipPoint::origin(),
            Gravity::STANDARD,
            canonical,
        )
    }

    /// The raft table in `conventions` on [`FREQUENCIES`] and `headings_deg`, at rest.
    fn raft_at_rest(conventions: TableConventions, headings_deg: &[f64]) -> SupplierTable {
        raft_table(
            conventions,
            &FREQUENCIES,
            headings_deg,
            0.0,
            Gravity::STANDARD,
        )
    }

    /// A canonical-convention table whose every point holds `rao`.
    fn uniform_table(rao: Rao) -> SupplierTable {
        encoded(canonical(), every_30_deg(), |_, _| rao)
    }

    fn convert(table: &SupplierTable) -> Result<CanonicalTable, Vec<TableError>> {
        CanonicalTable::new(table, ShipPoint::origin(), 0.0, Gravity::STANDARD)
    }

    /// Every problem of a table that must be refused.
    fn problems(table: &SupplierTable) -> Vec<TableError> {
        convert(table).unwrap_err()
    }

    fn assert_complex_eq(actual: Complex<f64>, expected: Complex<f64>, tolerance: f64) {
        assert_abs_diff_eq!(actual.re, expected.re, epsilon = tolerance);
        assert_abs_diff_eq!(actual.im, expected.im, epsilon = tolerance);
    }

    fn heave_only(value: Complex<f64>) -> Rao {
        let mut rao = Rao::ZERO;
        rao[Dof::Heave] = value;
        rao
    }

    fn real_arrays(rows: usize, columns: usize, value: f64) -> Vec<Vec<f64>> {
        vec![vec![value; columns]; rows]
    }

    #[test]
    fn a_canonical_table_at_the_reference_point_is_taken_as_it_stands() {
        // Canonical conventions, R_t = R = phase origin: every step is the identity.
        let value = Rao::new(std::array::from_fn(|j| Complex::new(j as f64, -0.5)));
        let table = convert(&uniform_table(value)).unwrap();
        assert_eq!(table.frequencies_rad_s(), FREQUENCIES);
        assert_eq!(table.headings_deg(), every_30_deg().as_slice());
        assert_eq!(table.heading_values(3).unwrap()[2], value);
        assert_eq!(table.dof_values(Dof::Roll)[11][4], Complex::new(3.0, -0.5));
        assert!(table.heading_values(12).is_none());
        assert!(table.mirror_checked_values().is_some());
    }

    #[test]
    fn phase_origin_shift_of_t8() {
        // T8: heave 1 relative to the crest at q = (60, 15) m from the reference point,
        // β = 135°, k = 0.002 (ω = √(0.002·9.81)): H3 = e^{−ik(q_x cos β + q_y sin β)} =
        // e^{−0.002i·(−42.4264 + 10.6066)} = e^{0.0636396i} = 0.997976 + 0.063597i.
        let omega = (0.002_f64 * 9.81).sqrt();
        let mut supplier = encode_table(
            canonical(),
            &TableLayout {
                frequencies_rad_s: vec![0.1, omega, 0.3, 0.4, 0.5],
                headings_deg: (0..24).map(|step| 15.0 * f64::from(step)).collect(),
                ..layout(Vec::new())
            },
            ShipPoint::origin(),
            Gravity::STANDARD,
            |_, _| heave_only(Complex::new(1.0, 0.0)),
        );
        supplier.phase_origin_m = ShipPoint::new(60.0, 15.0, -3.0);
        let table = convert(&supplier).unwrap();
        let heading = table
            .headings_deg()
            .iter()
            .position(|&h| h == 135.0)
            .unwrap();
        let heave = table.heading_values(heading).unwrap()[1][Dof::Heave];
        assert_complex_eq(heave, Complex::new(0.997976, 0.063597), 5e-7);
    }

    #[test]
    fn translations_move_to_the_motion_reference_point_rigidly() {
        // Table at R_t = origin with heave 1 and pitch 0.01 (bow down); R = (20, 0, 10).
        // H_t + H_r × (R − R_t): surge 0 + H5·Δz = 0.1, heave 1 − H5·Δx = 0.8; then the
        // phase origin R_t → R, q = R_t − R = (−20, 0): factor e^{−ik(−20 cos β)}, which in
        // head seas (cos β = −1) at ω = 0.5 (k = 0.25/9.81) is e^{−20ik}.
        let mut value = heave_only(Complex::new(1.0, 0.0));
        value[Dof::Pitch] = Complex::new(0.01, 0.0);
        let table = CanonicalTable::new(
            &uniform_table(value),
            ShipPoint::new(20.0, 0.0, 10.0),
            0.0,
            Gravity::STANDARD,
        )
        .unwrap();
        let head = table.heading_values(6).unwrap()[2];
        let factor = Complex::from_polar(1.0, -20.0 * 0.25 / 9.81);
        assert_complex_eq(head[Dof::Surge], factor * 0.1, 1e-15);
        assert_complex_eq(head[Dof::Heave], factor * 0.8, 1e-15);
        assert_complex_eq(head[Dof::Pitch], factor * 0.01, 1e-15);
        assert_eq!(head[Dof::Sway], Complex::new(0.0, 0.0));
    }

    #[test]
    fn flipped_directions_trough_and_slope_convert_back_to_canonical() {
        // T7: sway, heave, pitch and yaw positive the other way, phases from the trough,
        // rotations per wave slope. Written out and read back: the canonical value (1e−12).
        let conventions = TableConventions {
            phase_reference_event: PhaseReferenceEvent::Trough,
            rotation_per: RotationPer::WaveSlope,
            positive_directions: PositiveDirections {
                sway: SwayPositive::Starboard,
                heave: HeavePositive::Down,
                pitch: PitchPositive::BowUp,
                yaw: YawPositive::BowToStarboard,
                ..PositiveDirections::CANONICAL
            },
            ..canonical()
        };
        let value = Rao::new([
            Complex::new(0.3, -0.2),
            Complex::new(-0.1, 0.4),
            Complex::new(0.6, 0.2),
            Complex::new(0.02, 0.01),
            Complex::new(0.0, 0.01),
            Complex::new(-0.003, 0.002),
        ]);
        let supplier = encoded(conventions, every_30_deg(), |_, _| value);
        // By hand at ω = 0.5 (k = 0.25/9.81 = 0.0254842): heave is flipped twice (down,
        // trough), so the table holds 0.6 + 0.2i itself; pitch twice too (bow up, trough) and
        // per slope, 0.01i/k = 0.392400i; surge once (trough), −0.3 + 0.2i.
        let TabulatedDof::RealImaginary { re, im } = &supplier.values[Dof::Heave.index()] else {
            panic!("real and imaginary parts expected")
        };
        assert_eq!((re[0][2], im[0][2]), (0.6, 0.2));
        let TabulatedDof::RealImaginary { im, .. } = &supplier.values[Dof::Pitch.index()] else {
            panic!("real and imaginary parts expected")
        };
        assert_abs_diff_eq!(im[0][2], 0.392400, epsilon = 5e-7);
        let TabulatedDof::RealImaginary { re, .. } = &supplier.values[Dof::Surge.index()] else {
            panic!("real and imaginary parts expected")
        };
        assert_abs_diff_eq!(re[0][2], -0.3, epsilon = 1e-15);
        let table = convert(&supplier).unwrap();
        for rao in table.heading_values(4).unwrap() {
            for dof in Dof::ALL {
                assert_complex_eq(rao[dof], value[dof], 1e-12);
            }
        }
    }

    #[test]
    fn a_starboard_half_is_mirrored_to_port_with_the_signs_of_sway_roll_and_yaw() {
        // Headings 0 … 180 from head seas clockwise (a from-angle table: 0 head, 90 from
        // starboard, 180 following), i.e. canonical β = 180 − h ∈ [0, 180]: the port half
        // 210 … 330 is σ_j·H_j(360° − β).
        let conventions = TableConventions {
            heading_zero: HeadingZero::HeadSeas,
            heading_positive_rotation: HeadingRotation::ClockwiseFromAbove,
            headings_provided: HeadingsProvided::StarboardHalf,
            ..canonical()
        };
        let value = Rao::new(std::array::from_fn(|j| Complex::new(1.0 + j as f64, 0.5)));
        let supplier = encoded(
            conventions,
            (0..7).map(|step| 30.0 * f64::from(step)).collect(),
            |_, _| value,
        );
        assert_eq!(supplier.headings[0], 180.0);
        assert_eq!(supplier.heading_of_beam_sea_from_starboard, 90.0);
        let table = convert(&supplier).unwrap();
        assert_eq!(table.headings_deg(), every_30_deg().as_slice());
        let port = table.heading_values(10).unwrap()[0];
        assert_eq!(port[Dof::Surge], value[Dof::Surge]);
        assert_eq!(port[Dof::Sway], -value[Dof::Sway]);
        assert_eq!(port[Dof::Roll], -value[Dof::Roll]);
        assert_eq!(port[Dof::Pitch], value[Dof::Pitch]);
        assert_eq!(port[Dof::Yaw], -value[Dof::Yaw]);
        assert_eq!(table.heading_values(6).unwrap()[0], value);
        assert!(table.mirror_checked_values().is_none());
    }

    #[test]
    fn a_period_axis_is_sorted_into_ascending_frequency() {
        // Periods 2π/ω written in descending order; frequency 0 of the supplier (the longest
        // period, 2π/0.2 s) holds heave 5, so after sorting the first ω = 0.2 holds it.
        let conventions = TableConventions {
            frequency_axis: FrequencyAxis::WavePeriodS,
            ..canonical()
        };
        let supplier = encoded(conventions, every_30_deg(), |_, frequency| {
            heave_only(Complex::new(5.0 - frequency as f64, 0.0))
        });
        let mut reversed = supplier.clone();
        reversed.frequencies.reverse();
        for dof in Dof::ALL {
            if let TabulatedDof::RealImaginary { re, im } = &mut reversed.values[dof.index()] {
                re.iter_mut()
                    .chain(im.iter_mut())
                    .for_each(|row| row.reverse());
            }
        }
        for table in [supplier, reversed] {
            let table = convert(&table).unwrap();
            let frequencies = table.frequencies_rad_s();
            for (expected, actual) in FREQUENCIES.iter().zip(frequencies) {
                assert_abs_diff_eq!(*actual, *expected, epsilon = 1e-15);
            }
            assert_eq!(table.dof_values(Dof::Heave)[0][0], Complex::new(5.0, 0.0));
            assert_eq!(table.dof_values(Dof::Heave)[0][4], Complex::new(1.0, 0.0));
        }
    }

    #[test]
    fn every_problem_of_a_table_is_reported_at_once() {
        // A speed of 50 kn, the beam heading at 100°, four frequencies, a negative surge
        // amplitude and a NaN roll phase, a reference point off the centre line of a half
        // table: each reported, none hiding another.
        let mut supplier = raft_table(
            TableConventions {
                value_format: ValueFormat::AmplitudePhase {
                    phase_sense: PhaseSense::Lead,
                    phase_unit: AngleUnit::Deg,
                },
                headings_provided: HeadingsProvided::StarboardHalf,
                ..canonical()
            },
            &FREQUENCIES[..4],
            &every_30_deg(),
            0.0,
            Gravity::STANDARD,
        );
        supplier.speed_knots = 50.0;
        supplier.heading_of_beam_sea_from_starboard = 100.0;
        supplier.motion_reference_point_m.y = 0.5;
        if let TabulatedDof::AmplitudePhase { amplitude, .. } = &mut supplier.values[0] {
            amplitude[1][2] = -0.1;
        }
        if let TabulatedDof::AmplitudePhase { phase, .. } = &mut supplier.values[3] {
            phase[2][0] = f64::NAN;
        }
        let errors = problems(&supplier);
        assert_eq!(errors.len(), 6, "{errors:?}");
        assert!(matches!(
            errors[0],
            TableError::Field {
                field: TableField::SpeedKnots,
                ..
            }
        ));
        assert!(
            matches!(errors[1], TableError::BeamSeaHeading { maps_to_deg } if maps_to_deg == 100.0)
        );
        assert_eq!(errors[2], TableError::FrequencyCount { count: 4 });
        assert_eq!(
            errors[3],
            TableError::ReferencePointOffCentreLine {
                y_m: 0.5,
                centerline_y_m: 0.0
            }
        );
        assert!(matches!(
            errors[4],
            TableError::Value {
                dof: Dof::Surge,
                component: ValueComponent::Amplitude,
                heading: 1,
                frequency: 2,
                ..
            }
        ));
        assert!(matches!(
            errors[5],
            TableError::Value {
                dof: Dof::Roll,
                component: ValueComponent::Phase,
                heading: 2,
                frequency: 0,
                ..
            }
        ));
        assert!(
            errors[4]
                .to_string()
                .contains("surge amplitude [1][2] must not be negative")
        );
    }

    #[test]
    fn frequencies_must_be_positive_and_strictly_monotone() {
        let mut supplier = uniform_table(Rao::ZERO);
        supplier.frequencies = vec![0.2, 0.4, 0.4, 0.3, 0.9];
        assert_eq!(
            problems(&supplier),
            [
                TableError::FrequenciesNotMonotone { index: 2 },
                TableError::FrequenciesNotMonotone { index: 3 }
            ]
        );
        supplier.frequencies = vec![0.2, 0.0, f64::INFINITY, 0.8, 1.2];
        let errors = problems(&supplier);
        assert!(matches!(errors[0], TableError::Frequency { index: 1, .. }));
        assert!(matches!(errors[1], TableError::Frequency { index: 2, .. }));
        // A period of 0.01 s is 628 rad/s, beyond the sanity limit.
        supplier.conventions.frequency_axis = FrequencyAxis::WavePeriodS;
        supplier.frequencies = vec![10.0, 8.0, 6.0, 4.0, 0.01];
        let errors = problems(&supplier);
        assert!(matches!(
            errors[..],
            [TableError::Frequency { index: 4, .. }]
        ));
        // 501 frequencies (shapes then disagree too).
        supplier.frequencies = (1..=501).map(f64::from).collect();
        assert!(problems(&supplier).contains(&TableError::FrequencyCount { count: 501 }));
    }

    #[test]
    fn headings_need_gaps_of_at_most_30_degrees_around_the_circle() {
        // 0 … 300 every 30°: the gap 300° → 360° is 60°.
        let mut supplier = uniform_table(Rao::ZERO);
        supplier.headings[11] = 300.0;
        assert_eq!(
            problems(&supplier),
            [TableError::HeadingGap {
                from_deg: 300.0,
                to_deg: 0.0
            }]
        );
        supplier.headings[11] = f64::NAN;
        assert!(matches!(
            problems(&supplier)[..],
            [TableError::Heading { index: 11, .. }]
        ));
        supplier.headings = Vec::new();
        assert!(problems(&supplier).contains(&TableError::HeadingCount { count: 0 }));
    }

    #[test]
    fn half_tables_stay_in_their_half_and_have_both_ends() {
        let conventions = TableConventions {
            headings_provided: HeadingsProvided::PortHalf,
            ..canonical()
        };
        // Port half 180 … 330 without 0 (= 360): that end is missing; the gap 330° → 30° is
        // 60° after mirroring.
        let supplier = raft_at_rest(conventions, &every_30_deg()[6..]);
        assert_eq!(
            problems(&supplier),
            [TableError::HalfTableEndMissing { end_deg: 0.0 }]
        );
        // A heading of 90° is outside the port half; one 0.005° past 180° is on the end.
        let mut supplier = raft_at_rest(conventions, &every_30_deg());
        assert_eq!(
            supplier.headings,
            [0.0, 180.0, 210.0, 240.0, 270.0, 300.0, 330.0]
        );
        supplier.headings[2] = 90.0;
        assert!(matches!(
            problems(&supplier)[0],
            TableError::HeadingOutsideHalf { index: 2, maps_to_deg } if maps_to_deg == 90.0
        ));
        supplier.headings[2] = 210.0;
        supplier.headings[1] = 179.995;
        assert_eq!(convert(&supplier).unwrap().headings_deg()[6], 180.0);
    }

    #[test]
    fn arrays_must_match_the_format_and_the_shape() {
        let mut supplier = uniform_table(Rao::ZERO);
        supplier.values[1] = TabulatedDof::AmplitudePhase {
            amplitude: real_arrays(12, 5, 0.0),
            phase: real_arrays(12, 5, 0.0),
        };
        supplier.values[2] = TabulatedDof::RealImaginary {
            re: real_arrays(11, 5, 0.0),
            im: real_arrays(12, 5, 0.0),
        };
        if let TabulatedDof::RealImaginary { im, .. } = &mut supplier.values[5] {
            im[7].push(0.0);
        }
        if let TabulatedDof::RealImaginary { re, .. } = &mut supplier.values[4] {
            re[0][0] = 2.0e6;
        }
        let errors = problems(&supplier);
        assert_eq!(errors.len(), 4, "{errors:?}");
        assert_eq!(
            errors[0],
            TableError::ValueFormatMismatch { dof: Dof::Sway }
        );
        assert_eq!(
            errors[1],
            TableError::HeadingRows {
                dof: Dof::Heave,
                component: ValueComponent::Real,
                count: 11,
                expected: 12
            }
        );
        assert!(matches!(
            errors[2],
            TableError::Value {
                dof: Dof::Pitch,
                heading: 0,
                frequency: 0,
                ..
            }
        ));
        assert_eq!(
            errors[3],
            TableError::FrequencyColumns {
                dof: Dof::Yaw,
                component: ValueComponent::Imaginary,
                heading: 7,
                count: 6,
                expected: 5
            }
        );
    }

    #[test]
    fn velocity_tables_need_an_encounter_frequency_away_from_zero() {
        // 20 kn = 10.2889 m/s in following seas: ω_e = ω − ω²U/g is 0 at ω = g/U = 0.953457
        // rad/s. A table point there is refused for a velocity table, with its indices.
        let omega_zero = 9.81 / (20.0 * METRES_PER_SECOND_PER_KNOT);
        let supplier = encode_table(
            TableConventions {
                kind: MotionKind::Velocity,
                ..canonical()
            },
            &TableLayout {
                frequencies_rad_s: vec![0.2, 0.4, omega_zero, 1.5, 2.0],
                speed_knots: 20.0,
                ..layout(every_30_deg())
            },
            ShipPoint::origin(),
            Gravity::STANDARD,
            |_, _| Rao::ZERO,
        );
        let errors = problems(&supplier);
        assert!(matches!(
            errors[..],
            [TableError::EncounterFrequency { heading: 0, frequency: 2, encounter_frequency_rad_s }]
                if encounter_frequency_rad_s.abs() < 1e-12
        ));
    }

    #[test]
    fn a_repeated_heading_is_kept_once_when_its_values_agree() {
        // Heading 360 repeats 0: accepted when equal, refused when surge differs by 10 % of
        // its largest value.
        let mut supplier = uniform_table(heave_only(Complex::new(1.0, 0.0)));
        supplier.headings.push(360.0);
        for dof in Dof::ALL {
            if let TabulatedDof::RealImaginary { re, im } = &mut supplier.values[dof.index()] {
                re.push(re[0].clone());
                im.push(im[0].clone());
            }
        }
        assert_eq!(convert(&supplier).unwrap().headings_deg().len(), 12);
        if let TabulatedDof::RealImaginary { re, .. } = &mut supplier.values[Dof::Heave.index()] {
            re[12][3] = 1.1;
        }
        assert_eq!(
            problems(&supplier),
            [TableError::ConflictingRepeatedHeading {
                index: 12,
                first_index: 0,
                dof: Dof::Heave
            }]
        );
    }

    /// Every convention of §2.2 that changes a value, from indices.
    #[allow(clippy::too_many_arguments)]
    fn conventions_from(
        zero: usize,
        rotation: usize,
        heading_unit: usize,
        provided: usize,
        format: usize,
        trough: bool,
        flips: u8,
        units: (usize, usize, usize),
        axis: usize,
        kind: usize,
    ) -> TableConventions {
        use HeadingZero::*;
        let angle = |index: usize| [AngleUnit::Deg, AngleUnit::Rad][index];
        let value_format = match format {
            0..4 => ValueFormat::AmplitudePhase {
                phase_sense: [PhaseSense::Lead, PhaseSense::Lag][format % 2],
                phase_unit: angle(format / 2),
            },
            _ => ValueFormat::RealImaginary {
                time_dependence: [
                    TimeDependence::ExpPlusIOmegaT,
                    TimeDependence::ExpMinusIOmegaT,
                ][format % 2],
            },
        };
        let flipped = |bit: u8| usize::from(flips & (1 << bit) != 0);
        TableConventions {
            heading_zero: [FollowingSeas, HeadSeas, FromStarboard, FromPort][zero],
            heading_positive_rotation: [
                HeadingRotation::CounterclockwiseFromAbove,
                HeadingRotation::ClockwiseFromAbove,
            ][rotation],
            heading_unit: angle(heading_unit),
            headings_provided: [
                HeadingsProvided::FullCircle,
                HeadingsProvided::StarboardHalf,
                HeadingsProvided::PortHalf,
            ][provided],
            value_format,
            phase_reference_event: [PhaseReferenceEvent::Crest, PhaseReferenceEvent::Trough]
                [usize::from(trough)],
            positive_directions: PositiveDirections {
                surge: [SurgePositive::Forward, SurgePositive::Aft][flipped(0)],
                sway: [SwayPositive::Port, SwayPositive::Starboard][flipped(1)],
                heave: [HeavePositive::Up, HeavePositive::Down][flipped(2)],
                roll: [RollPositive::StarboardDown, RollPositive::PortDown][flipped(3)],
                pitch: [PitchPositive::BowDown, PitchPositive::BowUp][flipped(4)],
                yaw: [YawPositive::BowToPort, YawPositive::BowToStarboard][flipped(5)],
            },
            rotation_unit: angle(units.0),
            rotation_per: [RotationPer::WaveAmplitude, RotationPer::WaveSlope][units.1],
            per: [Per::WaveAmplitude, Per::WaveHeight][units.2],
            frequency_axis: [
                FrequencyAxis::WaveFrequencyRadS,
                FrequencyAxis::WaveFrequencyHz,
                FrequencyAxis::WavePeriodS,
            ][axis],
            kind: [
                MotionKind::Displacement,
                MotionKind::Velocity,
                MotionKind::Acceleration,
            ][kind],
            ..canonical()
        }
    }

    proptest! {
        // 64 cases keep the test near 0.15 s in a debug build; each exercises every DOF and
        // every point under one draw of the declared conventions.
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn random_tables_survive_a_round_trip_through_random_conventions(
            zero in 0usize..4, rotation in 0usize..2, heading_unit in 0usize..2,
            provided in 0usize..3, format in 0usize..6, trough in any::<bool>(), flips in 0u8..64,
            units in (0usize..2, 0usize..2, 0usize..2), axis in 0usize..3, kind in 0usize..3,
            steps in prop::collection::vec(0.05..0.3f64, 6),
            numbers in prop::collection::vec(-1.0..1.0f64, 12 * 6 * 12),
            points in prop::collection::vec(-50.0..50.0f64, 9),
            speed_knots in 0.0..5.0f64,
            offset in 0usize..12,
        ) {
            // A canonical table at R (12 headings × 6 frequencies, random values), written in
            // random conventions from a random reference point and phase origin, read back
            // (1e−10 relative). A half table's reference point is on the centre line (y = 2)
            // and equal to R, and its canonical table mirror-symmetric: H(β) = σ·H(360° − β).
            let conventions = conventions_from(
                zero, rotation, heading_unit, provided, format, trough, flips, units, axis, kind,
            );
            let half = provided != 0;
            let frequencies: Vec<f64> = steps
                .iter()
                .scan(0.1, |omega, step| { *omega += step; Some(*omega) })
                .collect();
            let point = |index: usize| ShipPoint::new(points[index], points[index + 1], points[index + 2]);
            let centerline_y = 2.0;
            let (reference, motion_reference) = if half {
                let on_line = ShipPoint::new(points[0], centerline_y, points[2]);
                (on_line, on_line)
            } else {
                (point(0), point(6))
            };
            let random = |heading: usize, frequency: usize| {
                Rao::new(std::array::from_fn(|dof| {
                    let at = ((heading * 6 + frequency) * 6 + dof) * 2;
                    Complex::new(numbers[at], numbers[at + 1])
                }))
            };
            let expected = |heading: usize, frequency: usize| {
                if half && heading > 6 { random(12 - heading, frequency).mirrored() } else { random(heading, frequency) }
            };
            let in_half = |heading: usize| match provided {
                1 => heading <= 6,
                2 => heading == 0 || heading >= 6,
                _ => true,
            };
            let tabulated: Vec<usize> = (0..12).map(|step| (step + offset) % 12).filter(|&h| in_half(h)).collect();
            let supplier = encode_table(
                conventions,
                &TableLayout {
                    frequencies_rad_s: frequencies.clone(),
                    headings_deg: tabulated.iter().map(|&h| 30.0 * h as f64).collect(),
                    table_reference_m: reference,
                    phase_origin_m: point(3),
                    speed_knots,
                },
                motion_reference,
                Gravity::STANDARD,
                |heading, frequency| expected(tabulated[heading], frequency),
            );
            let table = CanonicalTable::new(&supplier, motion_reference, centerline_y, Gravity::STANDARD)
                .map_err(|errors| TestCaseError::fail(format!("{errors:?}")))?;
            prop_assert_eq!(table.headings_deg().len(), 12);
            for heading in 0..12 {
                prop_assert!((table.headings_deg()[heading] - 30.0 * heading as f64).abs() < 1e-9);
                for (frequency, actual) in table.heading_values(heading).unwrap().iter().enumerate() {
                    let wanted = expected(heading, frequency);
                    for dof in Dof::ALL {
                        let error = (actual[dof] - wanted[dof]).norm();
                        prop_assert!(error <= 1e-10 * wanted[dof].norm().max(1.0),
                            "{:?} at {}°, ω {}: {} vs {}", dof, 30 * heading, frequencies[frequency], actual[dof], wanted[dof]);
                    }
                }
            }
        }
    }

    #[test]
    fn the_raft_table_fixture_converts_to_the_raft() {
        // Whatever the declared conventions, the fixture's table reads back as (S2).
        let conventions = conventions_from(1, 1, 1, 1, 1, true, 0b10_1010, (0, 1, 1), 2, 2);
        let supplier = raft_table(
            conventions,
            &FREQUENCIES,
            &every_30_deg(),
            3.0,
            Gravity::STANDARD,
        );
        let table = convert(&supplier).unwrap();
        assert!(largest_deviation_from_raft(&table) < 1e-13);
    }
}
