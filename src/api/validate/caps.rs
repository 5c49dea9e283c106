//! Caps on the work of one request, counted from the request before any work is done.

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{AnalysisRequest, CargoInput, GeometryInput, LoadCaseInput};

use super::load_case::generated_names;

/// How many mass points a continuum box part counts for in the work budget. Set when a part
/// that the lift-off plane crossed was integrated by quadtree (19 µs, 2 500 points at 7.8 ns);
/// the contact pressure now costs a few µs per cargo × case, so the budget is a conservative
/// bound (`docs/decisions.md`, "Caps").
pub const CONTINUUM_PART_WORK: u64 = 2_500;

/// How many mass points one securing device counts for in each result: its share of the
/// checks and of their breakdowns in the response.
pub const DEVICE_WORK: u64 = 100;

/// Caps on the work one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RequestCaps {
    /// Most mass points over all cargo items of one request.
    pub max_mass_points: u64,
    /// Most per-point result rows (mass points × load-case extremes) of one request.
    pub max_mass_point_rows: u64,
    /// Most cargo items × load cases (or points × load cases) of one request.
    pub max_evaluations: u64,
    /// Most work units of one request: Σ over cargo items of (mass points, or
    /// [`CONTINUUM_PART_WORK`] per continuum box part) × load-case extremes: a conservative
    /// bound on the work of the calculation (`docs/decisions.md`, "Caps").
    pub max_work_units: u64,
}

impl Default for RequestCaps {
    fn default() -> Self {
        Self {
            max_mass_points: 2_000_000,
            max_mass_point_rows: 200_000,
            max_evaluations: 100_000,
            max_work_units: 500_000_000,
        }
    }
}

/// Whether an analysis request stays within `limits`; records an error for each cap it passes
/// (one about size at most: the work follows from the mass points).
pub(super) fn analysis_within_caps(
    errors: &mut Errors,
    request: &AnalysisRequest,
    limits: &RequestCaps,
) -> bool {
    let root = Pointer::root();
    let cargo_pointer = root.key("cargo");
    let mut within_caps = within_evaluation_cap(
        errors,
        (request.cargo.len(), "cargo items"),
        request.load_cases.len(),
        limits,
    );
    // Counted from the request, before any point is built: a few bytes can ask for 10¹⁸.
    let mass_points = request
        .cargo
        .iter()
        .map(requested_mass_points)
        .fold(0, u64::saturating_add);
    if mass_points > limits.max_mass_points {
        within_caps = false;
        errors.push(
            &cargo_pointer,
            format!(
                "the cargo has {mass_points} mass points; at most {} are allowed",
                limits.max_mass_points
            ),
        );
    }
    let fields = field_count(&request.load_cases);
    if request.options.include_mass_points {
        let rows = mass_points.saturating_mul(fields);
        if rows > limits.max_mass_point_rows {
            within_caps = false;
            errors.push(
                &root.key("options").key("include_mass_points"),
                format!(
                    "would return {rows} per-point rows (mass points × load-case extremes); at most {} are allowed",
                    limits.max_mass_point_rows
                ),
            );
        }
    }
    let css_cases = request
        .load_cases
        .iter()
        .filter(|case| matches!(case, LoadCaseInput::CssAnnex13(_)))
        .count() as u64;
    // Each device is weighed, and reported, in every check of every result.
    let device_work = request
        .cargo
        .iter()
        .map(|item| {
            item.securing
                .as_ref()
                .map_or(0, |securing| securing.devices.len() as u64)
        })
        .fold(0, u64::saturating_add)
        .saturating_mul(fields.saturating_add(css_cases))
        .saturating_mul(DEVICE_WORK);
    let work = request
        .cargo
        .iter()
        .map(|item| match requested_mass_points(item) {
            0 => continuum_parts(item).saturating_mul(CONTINUUM_PART_WORK),
            points => points,
        })
        .fold(0, u64::saturating_add)
        .saturating_mul(fields)
        .saturating_add(device_work);
    // One complaint about size is enough: the work follows from the mass points.
    if within_caps && work > limits.max_work_units {
        within_caps = false;
        errors.push(
            &cargo_pointer,
            format!(
                "needs up to {work} work units ((mass points, or {CONTINUUM_PART_WORK} per continuum box) × load-case extremes, plus {DEVICE_WORK} per device per result); at most {} are allowed",
                limits.max_work_units
            ),
        );
    }
    within_caps
}

/// Whether `items` × `cases` stays within the evaluation cap; records an error if not.
pub(super) fn within_evaluation_cap(
    errors: &mut Errors,
    (items, noun): (usize, &str),
    cases: usize,
    limits: &RequestCaps,
) -> bool {
    within_cap(
        errors,
        &Pointer::root().key("load_cases"),
        (items, noun),
        (cases, "load cases"),
        limits,
    )
}

/// Whether `items` × `per_item` stays within the evaluation cap; records an error at
/// `pointer` if not.
fn within_cap(
    errors: &mut Errors,
    pointer: &Pointer,
    (items, noun): (usize, &str),
    (per_item, per_item_noun): (usize, &str),
    limits: &RequestCaps,
) -> bool {
    let evaluations = items as u64 * per_item as u64;
    let within = evaluations <= limits.max_evaluations;
    if !within {
        errors.push(
            pointer,
            format!(
                "{items} {noun} × {per_item} {per_item_noun} = {evaluations} evaluations; at most {} are allowed",
                limits.max_evaluations
            ),
        );
    }
    within
}

/// The box parts of a cargo item (0 for points).
fn continuum_parts(item: &CargoInput) -> u64 {
    match &item.geometry {
        GeometryInput::Points(_) => 0,
        GeometryInput::Box(_) => 1,
        GeometryInput::Composite(composite) => composite.parts.len() as u64,
    }
}

/// The mass points a cargo item asks for (0 for a continuum), saturating.
fn requested_mass_points(item: &CargoInput) -> u64 {
    if let GeometryInput::Points(points) = &item.geometry {
        return points.points.len() as u64;
    }
    let parts = continuum_parts(item);
    item.grid.as_ref().map_or(0, |grid| {
        [grid.nx, grid.ny, grid.nz]
            .into_iter()
            .map(u64::from)
            .fold(parts, u64::saturating_mul)
    })
}

fn field_count(load_cases: &[LoadCaseInput]) -> u64 {
    load_cases
        .iter()
        .map(|case| match case {
            LoadCaseInput::MotionCase(_) => 2,
            LoadCaseInput::Instant(_) => 1,
            // Assessed on the cargo's centre of gravity: no mass point is evaluated.
            LoadCaseInput::CssAnnex13(_) => 0,
            LoadCaseInput::NobleDenton(_) | LoadCaseInput::DnvRules(_) => {
                generated_names(case).len() as u64
            }
        })
        .sum()
}
