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

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::super::testing::{error, run, wire};
    use super::*;

    /// A 10 t box, 2 m each way.
    fn box_part() -> serde_json::Value {
        json!({"mass_t": 10.0, "center_m": {"x": 0.0, "y": 0.0, "z": 1.0},
            "length_m": 2.0, "breadth_m": 2.0, "height_m": 2.0})
    }

    /// A cargo item of one box, on a grid if `grid` is given.
    fn box_cargo(id: &str, grid: Option<[u32; 3]>) -> serde_json::Value {
        let mut geometry = box_part();
        geometry["type"] = json!("box");
        let mut cargo = json!({"id": id, "friction_coefficient": 0.3, "geometry": geometry});
        if let Some([nx, ny, nz]) = grid {
            cargo["grid"] = json!({"nx": nx, "ny": ny, "nz": nz});
        }
        cargo
    }

    fn request(cargo: Vec<serde_json::Value>, load_cases: serde_json::Value) -> AnalysisRequest {
        wire(json!({"ship": {}, "cargo": cargo, "load_cases": load_cases}))
    }

    fn still_water() -> serde_json::Value {
        json!([{"type": "instant", "id": "still"}])
    }

    /// The errors of a request that `caps` reject (and that they do reject it).
    fn rejected(request: &AnalysisRequest, caps: &RequestCaps) -> Vec<(String, String)> {
        let (within, errors) = run(|errors| analysis_within_caps(errors, request, caps));
        assert!(!within);
        errors
    }

    /// Whether `caps` let a request through without a word.
    fn passes(request: &AnalysisRequest, caps: &RequestCaps) -> bool {
        let (within, errors) = run(|errors| analysis_within_caps(errors, request, caps));
        within && errors.is_empty()
    }

    #[test]
    fn mass_points_are_counted_from_the_request() {
        let item = |json| wire::<CargoInput>(json);
        // A grid puts nx·ny·nz points in each box; a continuum has none; points are counted.
        assert_eq!(
            requested_mass_points(&item(box_cargo("a", Some([2, 3, 4])))),
            24
        );
        assert_eq!(requested_mass_points(&item(box_cargo("a", None))), 0);
        assert_eq!(continuum_parts(&item(box_cargo("a", None))), 1);
        let composite = item(json!({
            "id": "c", "friction_coefficient": 0.3, "grid": {"nx": 10, "ny": 10, "nz": 10},
            "geometry": {"type": "composite", "parts": [box_part(), box_part()]},
        }));
        assert_eq!(continuum_parts(&composite), 2);
        assert_eq!(requested_mass_points(&composite), 2_000);
        let points = item(json!({
            "id": "p", "friction_coefficient": 0.3,
            "geometry": {"type": "points", "points": [
                {"mass_t": 1.0, "position_m": {"x": 0.0, "y": 0.0, "z": 0.0}},
                {"mass_t": 1.0, "position_m": {"x": 1.0, "y": 0.0, "z": 0.0}}]},
        }));
        assert_eq!(continuum_parts(&points), 0);
        assert_eq!(requested_mass_points(&points), 2);
        // A few bytes can ask for 10¹⁸ points: counted exactly.
        let huge = item(box_cargo("a", Some([1_000_000, 1_000_000, 1_000_000])));
        assert_eq!(requested_mass_points(&huge), 1_000_000_000_000_000_000);
        // (2³² − 1)³ ≈ 7.9·10²⁸ > u64::MAX ≈ 1.8·10¹⁹: saturates instead of overflowing (a plain
        // product would panic in this debug build).
        let overflowing = item(box_cargo("a", Some([u32::MAX; 3])));
        assert_eq!(requested_mass_points(&overflowing), u64::MAX);
    }

    #[test]
    fn each_load_case_counts_its_extremes() {
        let cases: Vec<LoadCaseInput> = wire(json!([
            {"type": "motion_case", "id": "m"},
            {"type": "instant", "id": "i"},
            {"type": "css_annex13", "id": "c"},
            {"type": "noble_denton", "id": "n", "vessel_class": "small_cargo_barge"},
            {"type": "dnv_rules", "id": "d", "cases": ["HSM-1", "BSR-1P"]},
            {"type": "dnv_rules", "id": "all"},
        ]));
        // 2 + 1 + 0 (CSS: no mass point is evaluated) + 8 + 2 + 22.
        assert_eq!(field_count(&cases), 35);
    }

    #[test]
    fn a_request_within_the_caps_passes() {
        let request = request(vec![box_cargo("a", Some([2, 2, 2]))], still_water());
        assert!(passes(&request, &RequestCaps::default()));
    }

    #[test]
    fn too_many_evaluations_point_at_the_load_cases() {
        let request = request(
            vec![box_cargo("a", None), box_cargo("b", None)],
            still_water(),
        );
        let caps = RequestCaps {
            max_evaluations: 1,
            ..RequestCaps::default()
        };
        let errors = rejected(&request, &caps);
        assert_eq!(
            errors,
            [error(
                "/load_cases",
                "2 cargo items × 1 load cases = 2 evaluations; at most 1 are allowed"
            )]
        );
    }

    #[test]
    fn too_many_mass_points_point_at_the_cargo_and_silence_the_work_cap() {
        let request = request(vec![box_cargo("a", Some([3, 3, 3]))], still_water());
        let caps = RequestCaps {
            max_mass_points: 10,
            max_work_units: 1,
            ..RequestCaps::default()
        };
        let errors = rejected(&request, &caps);
        assert_eq!(
            errors,
            [error(
                "/cargo",
                "the cargo has 27 mass points; at most 10 are allowed"
            )]
        );
    }

    #[test]
    fn per_point_rows_are_capped_only_when_asked_for() {
        let mut request = request(
            vec![box_cargo("a", Some([3, 3, 3]))],
            json!([{"type": "motion_case", "id": "m"}]),
        );
        let caps = RequestCaps {
            max_mass_point_rows: 50,
            ..RequestCaps::default()
        };
        assert!(passes(&request, &caps));
        request.options.include_mass_points = true;
        let errors = rejected(&request, &caps);
        // 27 points × 2 extremes.
        assert_eq!(
            errors,
            [error(
                "/options/include_mass_points",
                "would return 54 per-point rows (mass points × load-case extremes); at most 50 are allowed"
            )]
        );
    }

    #[test]
    fn a_continuum_box_and_each_device_count_as_work() {
        let mut cargo = box_cargo("a", None);
        cargo["securing"] = json!({"devices": [{"id": "l1"}, {"id": "l2"}]});
        let request = request(vec![cargo], still_water());
        // 2 500 for the box + 2 devices × 100, in one result.
        let caps = RequestCaps {
            max_work_units: 2_699,
            ..RequestCaps::default()
        };
        let errors = rejected(&request, &caps);
        assert_eq!(
            errors,
            [error(
                "/cargo",
                "needs up to 2700 work units ((mass points, or 2500 per continuum box) × load-case extremes, plus 100 per device per result); at most 2699 are allowed"
            )]
        );
        let caps = RequestCaps {
            max_work_units: 2_700,
            ..RequestCaps::default()
        };
        assert!(passes(&request, &caps));
    }
}
