//! Every problem a supplier's RAO table can have (docs/spectral-method.md §2.2, §2.3 and the
//! 422 rules of §12.4), each variant saying which field, DOF, heading index and frequency
//! index (in the table's own order) it is about, so that the API can point at it
//! (`/ship/raos/values/roll/amplitude/3/5`, `/ship/raos/headings/2`, …).

use std::fmt;

use crate::quantities::InvalidQuantity;
use crate::spectral::raos::conventions::MIN_ENCOUNTER_FREQUENCY_RAD_S;
use crate::spectral::raos::rao::Dof;
use crate::spectral::raos::table::{
    MAX_FREQUENCIES, MAX_HEADING_GAP_DEG, MAX_HEADINGS, MIN_FREQUENCIES,
};

/// A scalar field of a table that is not an array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TableField {
    /// `speed_knots`.
    SpeedKnots,
    /// `heading_of_beam_sea_from_starboard`.
    HeadingOfBeamSeaFromStarboard,
    /// `motion_reference_point_m`.
    MotionReferencePoint,
    /// `phase_origin_m`.
    PhaseOrigin,
}

impl fmt::Display for TableField {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(match self {
            TableField::SpeedKnots => "speed",
            TableField::HeadingOfBeamSeaFromStarboard => "heading of beam seas from starboard",
            TableField::MotionReferencePoint => "motion reference point",
            TableField::PhaseOrigin => "phase origin",
        })
    }
}

/// Which of a DOF's two arrays a value is in (`amplitude`, `phase`, `re`, `im`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ValueComponent {
    /// `amplitude`.
    Amplitude,
    /// `phase`.
    Phase,
    /// `re`.
    Real,
    /// `im`.
    Imaginary,
}

impl ValueComponent {
    /// The array's name in `ship.raos.values.<dof>`.
    pub fn name(self) -> &'static str {
        match self {
            ValueComponent::Amplitude => "amplitude",
            ValueComponent::Phase => "phase",
            ValueComponent::Real => "re",
            ValueComponent::Imaginary => "im",
        }
    }
}

/// One problem of a supplier's table. Heading and frequency indices are in the table's own
/// order (its `headings` and `frequencies` arrays).
#[derive(Debug, Clone, PartialEq)]
pub enum TableError {
    /// A scalar field is not finite or out of its range.
    Field {
        /// The field.
        field: TableField,
        /// What is wrong with it.
        problem: InvalidQuantity,
    },
    /// `heading_of_beam_sea_from_starboard` does not map to 90° ± 0.01°.
    BeamSeaHeading {
        /// The canonical heading it maps to, in deg.
        maps_to_deg: f64,
    },
    /// Fewer than 5 or more than 500 frequencies.
    FrequencyCount {
        /// How many there are.
        count: usize,
    },
    /// A frequency is not finite, not positive, or beyond the sanity limit.
    Frequency {
        /// Its index.
        index: usize,
        /// What is wrong with it.
        problem: InvalidQuantity,
    },
    /// The frequency axis is not strictly monotone at this index (it repeats or turns back
    /// from the direction of the first two).
    FrequenciesNotMonotone {
        /// The first index of the offending pair's second member.
        index: usize,
    },
    /// No heading, or more than 73.
    HeadingCount {
        /// How many there are.
        count: usize,
    },
    /// A heading is not finite or beyond the sanity limit.
    Heading {
        /// Its index.
        index: usize,
        /// What is wrong with it.
        problem: InvalidQuantity,
    },
    /// A half table's heading lies outside its half.
    HeadingOutsideHalf {
        /// Its index.
        index: usize,
        /// The canonical heading it maps to, in deg.
        maps_to_deg: f64,
    },
    /// A half table lacks one of its ends (0° or 180°).
    HalfTableEndMissing {
        /// The missing canonical heading, 0 or 180 deg.
        end_deg: f64,
    },
    /// Two consecutive headings around the circle (after mirroring) are more than 30° apart.
    HeadingGap {
        /// The canonical heading before the gap, in deg.
        from_deg: f64,
        /// The canonical heading after the gap, in deg.
        to_deg: f64,
    },
    /// A heading repeats an earlier one (0° and 360°, say) with different values of `dof`.
    ConflictingRepeatedHeading {
        /// The later heading's index.
        index: usize,
        /// The earlier heading's index.
        first_index: usize,
        /// The DOF whose values differ by more than 5 % of its largest |H|.
        dof: Dof,
    },
    /// A half table's reference point is off the centre line, so it cannot be mirrored.
    ReferencePointOffCentreLine {
        /// The reference point's y, in m.
        y_m: f64,
        /// The centre line's y, in m.
        centerline_y_m: f64,
    },
    /// A DOF's arrays are not those of the declared `value_format`.
    ValueFormatMismatch {
        /// The DOF.
        dof: Dof,
    },
    /// A DOF's array does not have one row per heading.
    HeadingRows {
        /// The DOF.
        dof: Dof,
        /// The array.
        component: ValueComponent,
        /// How many rows it has.
        count: usize,
        /// How many headings there are.
        expected: usize,
    },
    /// A row of a DOF's array does not have one value per frequency.
    FrequencyColumns {
        /// The DOF.
        dof: Dof,
        /// The array.
        component: ValueComponent,
        /// The row (heading index).
        heading: usize,
        /// How many values it has.
        count: usize,
        /// How many frequencies there are.
        expected: usize,
    },
    /// A tabulated value is not finite, beyond the sanity limit, or a negative amplitude.
    Value {
        /// The DOF.
        dof: Dof,
        /// The array.
        component: ValueComponent,
        /// The heading index.
        heading: usize,
        /// The frequency index.
        frequency: usize,
        /// What is wrong with it.
        problem: InvalidQuantity,
    },
    /// A velocity or acceleration table has a point with |ω_e| < 0.05 rad/s (`kind`).
    EncounterFrequency {
        /// The heading index.
        heading: usize,
        /// The frequency index.
        frequency: usize,
        /// ω_e there at the table's speed, in rad/s.
        encounter_frequency_rad_s: f64,
    },
}

impl fmt::Display for TableError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableError::Field { field, problem } => write!(formatter, "{field} {problem}"),
            TableError::BeamSeaHeading { maps_to_deg } => write!(
                formatter,
                "the heading of beam seas from starboard maps to {maps_to_deg}°, not 90° \
                 (check heading_zero and heading_positive_rotation)"
            ),
            TableError::FrequencyCount { count } => write!(
                formatter,
                "a table needs {MIN_FREQUENCIES} to {MAX_FREQUENCIES} frequencies, not {count}"
            ),
            TableError::Frequency { index, problem } => {
                write!(formatter, "frequency {index} {problem}")
            }
            TableError::FrequenciesNotMonotone { index } => write!(
                formatter,
                "frequencies must be strictly monotone: frequency {index} repeats or turns back"
            ),
            TableError::HeadingCount { count } => write!(
                formatter,
                "a table needs 1 to {MAX_HEADINGS} headings, not {count}"
            ),
            TableError::Heading { index, problem } => {
                write!(formatter, "heading {index} {problem}")
            }
            TableError::HeadingOutsideHalf { index, maps_to_deg } => write!(
                formatter,
                "heading {index} maps to {maps_to_deg}°, outside the declared half"
            ),
            TableError::HalfTableEndMissing { end_deg } => write!(
                formatter,
                "a half table needs both ends; the heading that maps to {end_deg}° is missing"
            ),
            TableError::HeadingGap { from_deg, to_deg } => write!(
                formatter,
                "headings {from_deg}° and {to_deg}° are more than {MAX_HEADING_GAP_DEG}° apart \
                 (after mirroring)"
            ),
            TableError::ConflictingRepeatedHeading {
                index,
                first_index,
                dof,
            } => write!(
                formatter,
                "heading {index} is heading {first_index} again with different {dof} values"
            ),
            TableError::ReferencePointOffCentreLine {
                y_m,
                centerline_y_m,
            } => write!(
                formatter,
                "a half table's motion reference point must be on the centre line \
                 y = {centerline_y_m} m (±1 mm), not at y = {y_m} m"
            ),
            TableError::ValueFormatMismatch { dof } => write!(
                formatter,
                "the {dof} values must be the arrays of the declared value_format"
            ),
            TableError::HeadingRows {
                dof,
                component,
                count,
                expected,
            } => write!(
                formatter,
                "{dof} {} must have one row per heading ({expected}), not {count}",
                component.name()
            ),
            TableError::FrequencyColumns {
                dof,
                component,
                heading,
                count,
                expected,
            } => write!(
                formatter,
                "{dof} {} row {heading} must have one value per frequency ({expected}), \
                 not {count}",
                component.name()
            ),
            TableError::Value {
                dof,
                component,
                heading,
                frequency,
                problem,
            } => write!(
                formatter,
                "{dof} {} [{heading}][{frequency}] {problem}",
                component.name()
            ),
            TableError::EncounterFrequency {
                heading,
                frequency,
                encounter_frequency_rad_s,
            } => write!(
                formatter,
                "a velocity or acceleration table needs |encounter frequency| ≥ \
                 {MIN_ENCOUNTER_FREQUENCY_RAD_S} rad/s; at heading {heading}, frequency \
                 {frequency} it is {encounter_frequency_rad_s} rad/s"
            ),
        }
    }
}

impl std::error::Error for TableError {}
