//! Supplier tables for tests (feature `fixtures`): canonical RAOs written out in any declared
//! convention, by the inverse of each step of docs/spectral-method.md §2.3, and the raft table
//! (the exact long-wave RAO on a small grid) that passes the cross-checks by construction.

use nalgebra::Complex;

use crate::quantities::Gravity;
use crate::spectral::raos::conventions::{
    AngleUnit, FrequencyAxis, HeadingsProvided, MotionKind, PhaseSense, TableConventions,
    TimeDependence, ValueFormat,
};
use crate::spectral::raos::rao::{Dof, Rao, raft};
use crate::spectral::raos::table::{CanonicalTable, SupplierTable, TabulatedDof, phase_shift};
use crate::spectral::sea::encounter::{
    METRES_PER_SECOND_PER_KNOT, encounter_frequency, wave_number,
};
use crate::{ShipPoint, ShipVector};

/// Where and at which points a table to be written is tabulated.
#[derive(Debug, Clone, PartialEq)]
pub struct TableLayout {
    /// The frequencies, ω in rad/s (written in the table's axis, in this order).
    pub frequencies_rad_s: Vec<f64>,
    /// The canonical headings, in deg (written in the table's convention, in this order).
    pub headings_deg: Vec<f64>,
    /// The table's reference point R_t, in m.
    pub table_reference_m: ShipPoint,
    /// The table's phase origin, in m.
    pub phase_origin_m: ShipPoint,
    /// The table's speed, in kn.
    pub speed_knots: f64,
}

/// The table a supplier using `conventions` would write for the canonical RAOs at the ship's
/// motion reference point `motion_reference_m`, `canonical(heading index, frequency index)`
/// on `layout`'s points: [`crate::spectral::raos::CanonicalTable::new`] with the same
/// reference point and gravity gives them back.
pub fn encode_table(
    conventions: TableConventions,
    layout: &TableLayout,
    motion_reference_m: ShipPoint,
    gravity: Gravity,
    canonical: impl Fn(usize, usize) -> Rao,
) -> SupplierTable {
    let reference = layout.table_reference_m;
    let lever: ShipVector = motion_reference_m - reference;
    let speed = layout.speed_knots * METRES_PER_SECOND_PER_KNOT;
    // Per heading and frequency, the six tabulated pairs.
    let points: Vec<Vec<[(f64, f64); 6]>> = layout
        .headings_deg
        .iter()
        .enumerate()
        .map(|(heading, &heading_deg)| {
            layout
                .frequencies_rad_s
                .iter()
                .enumerate()
                .map(|(frequency, &omega)| {
                    // Step 5 backwards, then step 3 backwards.
                    let at_origin = canonical(heading, frequency)
                        * phase_shift(omega, heading_deg, &lever, gravity);
                    let at_reference =
                        Rao::from_parts(at_origin.translation_at(&-lever), at_origin.rotation());
                    let tabulated = at_reference
                        * phase_shift(
                            omega,
                            heading_deg,
                            &(reference - layout.phase_origin_m),
                            gravity,
                        );
                    let k = wave_number(omega, gravity);
                    let encounter = encounter_frequency(omega, heading_deg, speed, gravity);
                    Dof::ALL
                        .map(|dof| encode_value(&conventions, dof, tabulated[dof], k, encounter))
                })
                .collect()
        })
        .collect();
    let array = |dof: Dof, second: bool| -> Vec<Vec<f64>> {
        points
            .iter()
            .map(|row| {
                row.iter()
                    .map(|pairs| {
                        let (first_value, second_value) = pairs[dof.index()];
                        if second { second_value } else { first_value }
                    })
                    .collect()
            })
            .collect()
    };
    let values = Dof::ALL.map(|dof| match conventions.value_format {
        ValueFormat::AmplitudePhase { .. } => TabulatedDof::AmplitudePhase {
            amplitude: array(dof, false),
            phase: array(dof, true),
        },
        ValueFormat::RealImaginary { .. } => TabulatedDof::RealImaginary {
            re: array(dof, false),
            im: array(dof, true),
        },
    });
    SupplierTable {
        conventions,
        heading_of_beam_sea_from_starboard: tabulated_heading(&conventions, 90.0),
        frequencies: layout
            .frequencies_rad_s
            .iter()
            .map(|&omega| axis_value(conventions.frequency_axis, omega))
            .collect(),
        headings: layout
            .headings_deg
            .iter()
            .map(|&heading| tabulated_heading(&conventions, heading))
            .collect(),
        values,
        motion_reference_point_m: reference,
        phase_origin_m: layout.phase_origin_m,
        speed_knots: layout.speed_knots,
    }
}

/// The raft table (S2) written in `conventions` on `frequencies_rad_s` (rad/s) and those of
/// the canonical `headings_deg` (deg) that lie in the declared half, reference point and
/// phase origin at the origin: converted with the motion reference point at the origin and
/// the centre line at y = 0, it is exactly the raft RAO.
pub fn raft_table(
    conventions: TableConventions,
    frequencies_rad_s: &[f64],
    headings_deg: &[f64],
    speed_knots: f64,
    gravity: Gravity,
) -> SupplierTable {
    let in_half = |heading: f64| match conventions.headings_provided {
        HeadingsProvided::FullCircle => true,
        HeadingsProvided::StarboardHalf => (0.0..=180.0).contains(&heading),
        HeadingsProvided::PortHalf => heading == 0.0 || heading >= 180.0,
    };
    let layout = TableLayout {
        frequencies_rad_s: frequencies_rad_s.to_vec(),
        headings_deg: headings_deg
            .iter()
            .copied()
            .filter(|&heading| in_half(heading))
            .collect(),
        table_reference_m: ShipPoint::origin(),
        phase_origin_m: ShipPoint::origin(),
        speed_knots,
    };
    let canonical = |heading: usize, frequency: usize| {
        raft(
            layout.frequencies_rad_s[frequency],
            layout.headings_deg[heading],
            gravity,
        )
    };
    encode_table(
        conventions,
        &layout,
        ShipPoint::origin(),
        gravity,
        canonical,
    )
}

/// The largest |H_j − H_raft,j| (m/m or rad/m) over every point and DOF of a converted
/// table: 0 to rounding for a table that is the raft RAO at the motion reference point.
pub fn largest_deviation_from_raft(table: &CanonicalTable) -> f64 {
    let gravity = table.gravity();
    let frequencies = table.frequencies_rad_s();
    let mut largest = 0.0_f64;
    for (heading, &heading_deg) in table.headings_deg().iter().enumerate() {
        let values = table.heading_values(heading).unwrap_or_default();
        for (rao, &omega) in values.iter().zip(frequencies) {
            let expected = raft(omega, heading_deg, gravity);
            for dof in Dof::ALL {
                largest = largest.max((rao[dof] - expected[dof]).norm());
            }
        }
    }
    largest
}

/// The value a table in `conventions` gives the canonical heading `heading_deg` (deg), in
/// its heading unit, in [0, 360°) of that unit.
pub fn tabulated_heading(conventions: &TableConventions, heading_deg: f64) -> f64 {
    let degrees = (conventions.heading_positive_rotation.sign()
        * (heading_deg - conventions.heading_zero.canonical_deg()))
    .rem_euclid(360.0);
    match conventions.heading_unit {
        AngleUnit::Deg => degrees,
        AngleUnit::Rad => degrees.to_radians(),
    }
}

/// The axis value of ω (rad/s).
fn axis_value(axis: FrequencyAxis, omega: f64) -> f64 {
    match axis {
        FrequencyAxis::WaveFrequencyRadS => omega,
        FrequencyAxis::WaveFrequencyHz => omega / std::f64::consts::TAU,
        FrequencyAxis::WavePeriodS => std::f64::consts::TAU / omega,
    }
}

/// An angle of `radians` (rad) in `unit`.
fn from_radians(unit: AngleUnit, radians: f64) -> f64 {
    match unit {
        AngleUnit::Deg => radians.to_degrees(),
        AngleUnit::Rad => radians,
    }
}

/// Step 2 backwards at one point: the two tabulated numbers of the canonical displacement
/// `value` of `dof` at wave number `k` (rad/m) and encounter frequency `encounter` (rad/s).
fn encode_value(
    conventions: &TableConventions,
    dof: Dof,
    value: Complex<f64>,
    k: f64,
    encounter: f64,
) -> (f64, f64) {
    let of_kind = match conventions.kind {
        MotionKind::Displacement => value,
        MotionKind::Velocity => value * Complex::new(0.0, encounter),
        MotionKind::Acceleration => -value * (encounter * encounter),
    };
    let (factor, per_slope) = conventions.value_factor(dof);
    let factor = if per_slope { factor * k } else { factor };
    let tabulated = of_kind / factor;
    match conventions.value_format {
        ValueFormat::AmplitudePhase {
            phase_sense,
            phase_unit,
        } => {
            let phase = match phase_sense {
                PhaseSense::Lead => tabulated.arg(),
                PhaseSense::Lag => -tabulated.arg(),
            };
            (tabulated.norm(), from_radians(phase_unit, phase))
        }
        ValueFormat::RealImaginary { time_dependence } => match time_dependence {
            TimeDependence::ExpPlusIOmegaT => (tabulated.re, tabulated.im),
            TimeDependence::ExpMinusIOmegaT => (tabulated.re, -tabulated.im),
        },
    }
}
