//! Caps on the work of one request, counted from the request before any work is done.

use seafast_engine::securing::elastic::{DEFAULT_BED_CELLS, MAX_BED_CELLS};

use seafast_engine::spectral::raos::table::MAX_HEADINGS;
use seafast_engine::spectral::sea::iacs;

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{
    AnalysisRequest, CargoInput, GeometryInput, JonswapGammaInput, LoadCaseInput,
    MainHeadingsInput, MotionStatisticsRequest, RaosInput, ResultsDetail, SecuringModelInput,
    SpectrumInput, WaveClimateInput,
};

use super::load_case::generated_names;
use super::spectral::is_spectral_kind;

/// How many mass points a continuum box part counts for in the work budget. Set when a part
/// that the lift-off plane crossed was integrated by quadtree (19 µs, 2 500 points at 7.8 ns);
/// the contact pressure now costs a few µs per cargo × case, so the budget is a conservative
/// bound (`docs/decisions.md`, "Caps").
pub const CONTINUUM_PART_WORK: u64 = 2_500;

/// How many mass points one securing device counts for in each result: its share of the
/// checks and of their breakdowns in the response.
pub const DEVICE_WORK: u64 = 100;

/// How many work units one element (device, support point, stopper) counts for in each
/// elastic solution: one per direct result, four per CSS result, and the rest stage once per
/// item (`docs/elastic-securing.md` §2.6).
pub const ELASTIC_ELEMENT_WORK: u64 = 250;

/// At most this many bytes one elastic solution adds to a result row besides its element rows.
pub const ELASTIC_SOLUTION_BYTES: u64 = 4_000;
/// At most this many bytes one element adds to each elastic solution (its row of devices,
/// supports or stoppers), and to the item's summary (its envelope and arrangement rows).
pub const ELASTIC_ELEMENT_ROW_BYTES: u64 = 1_000;

/// At most this many bytes make one result row of `/v1/analyses` without devices (the paper's
/// rows are 1.86 kB; ids and labels of up to 64 characters add the rest).
pub const RESULT_ROW_BYTES: u64 = 2_500;
/// At most this many bytes one securing device adds to each result row: its contribution in
/// every check (0.85 kB measured on the lashed transformer).
pub const DEVICE_ROW_BYTES: u64 = 1_200;
/// At most this many bytes make one field description (1.4 kB for a DNV case).
pub const FIELD_DESCRIPTION_BYTES: u64 = 2_000;
/// At most this many bytes make one cargo item's summary (2.8 kB for the lashed transformer).
pub const SUMMARY_ITEM_BYTES: u64 = 4_000;
/// At most this many bytes make one per-point row, or one `/v1/accelerations` row (209 and
/// 250 bytes measured).
pub const POINT_ROW_BYTES: u64 = 400;
/// At most this many bytes make one row of `spectral` on `/v1/accelerations` (a point × a
/// spectral-kind case): 3.3 kB measured for a long-term row with 5 contributions per
/// component and ids of 64 characters (the test below), about twice that.
pub const SPECTRAL_POINT_ROW_BYTES: u64 = 6_500;
/// At most this many bytes make one entry of `spectral_cases` besides its main headings: the
/// resolved climate, grid and level, and the twelve motion statistics with 5 contributions
/// each (about 10 kB), with its warnings, about twice that.
pub const SPECTRAL_CASE_BYTES: u64 = 24_000;
/// At most this many bytes one main heading adds to a case's resolved climate (45 measured).
pub const MAIN_HEADING_ROW_BYTES: u64 = 100;
/// At most this many bytes make `ship_raos` besides its checks and canonical table: the
/// conventions or the closed form's inputs, and the texts.
pub const SHIP_RAOS_BYTES: u64 = 8_000;
/// At most this many bytes one canonical heading adds to `ship_raos`: its long-wave items (5
/// DOFs) and mirror items (6 DOFs), about 250 bytes each, and a warning of about 600 bytes for
/// each that fails under `cross_checks: warn`.
pub const RAO_HEADING_BYTES: u64 = 10_000;
/// At most this many bytes one number of the canonical table adds to `ship_raos.canonical`.
pub const CANONICAL_NUMBER_BYTES: u64 = 25;
/// At most this many bytes make the answer of `/v1/motion-statistics` besides its case's
/// main headings and `ship_raos`: the twelve statistics twice over, with their details.
pub const MOTION_STATISTICS_ANSWER_BYTES: u64 = 32_000;
/// The responses of one point on `/v1/accelerations`: f_x, f_y and f_z.
pub const POINT_RESPONSES: u64 = 3;
/// The responses of `/v1/motion-statistics`: six motions and six accelerations.
pub const MOTION_STATISTICS_RESPONSES: u64 = 12;
/// The most main headings a climate can have: one per degree, the smallest step.
const MAX_MAIN_HEADINGS: u64 = 360;
/// The most cells (sea states × main headings) of one climate: its moment matrices take 672
/// bytes a cell (34 MB at the cap), held while the case is computed, whatever the responses.
pub const MAX_CLIMATE_CELLS: u64 = 50_000;
/// The most period classes of one scatter: each is a spectral shape (one per class and γ
/// under the DNV rule), whose moments are summed at every heading and grid frequency.
pub const MAX_PERIOD_CLASSES: u64 = 200;

/// Caps on the work one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RequestCaps {
    /// Most mass points over all cargo items of one request.
    pub max_mass_points: u64,
    /// Most per-point result rows (mass points × load-case extremes) of one request.
    pub max_mass_point_rows: u64,
    /// Most results of one request: cargo items × the fields their load cases generate (a
    /// motion case 2, an instant or a CSS case 1, a DNV case up to 22), or points × fields.
    pub max_evaluations: u64,
    /// Most work units of one request: Σ over cargo items of (mass points, or
    /// [`CONTINUUM_PART_WORK`] per continuum box part) × load-case extremes: a conservative
    /// bound on the work of the calculation (`docs/decisions.md`, "Caps").
    pub max_work_units: u64,
    /// Most bytes of one answer, estimated from the request before any work.
    pub max_answer_bytes: u64,
    /// Most cell responses of one request: Σ over its long-term cases of the climate's cells
    /// (sea states × main headings) × the responses evaluated in each (3 per point on
    /// `/v1/accelerations`, 12 on `/v1/motion-statistics`), counted from the request
    /// (docs/spectral-method.md §12.4, "Caps").
    pub max_spectral_cell_responses: u64,
}

impl Default for RequestCaps {
    fn default() -> Self {
        Self {
            max_mass_points: 2_000_000,
            max_mass_point_rows: 200_000,
            max_evaluations: 100_000,
            max_work_units: 500_000_000,
            max_answer_bytes: 64 * 1024 * 1024,
            max_spectral_cell_responses: 1_000_000_000,
        }
    }
}

/// The bound on the bytes of the answer to an analysis request if it stays within `limits`;
/// else `None`, with an error recorded for each cap it passes (one about size at most: the
/// work follows from the mass points).
pub(super) fn analysis_answer_bound(
    errors: &mut Errors,
    request: &AnalysisRequest,
    limits: &RequestCaps,
) -> Option<u64> {
    let root = Pointer::root();
    let cargo_pointer = root.key("cargo");
    let fields = field_count(&request.load_cases);
    let css_cases = request
        .load_cases
        .iter()
        .filter(|case| matches!(case, LoadCaseInput::CssAnnex13(_)))
        .count() as u64;
    // A result per cargo item and field (a DNV case is 22 of them), or per CSS case.
    let results_per_item = fields.saturating_add(css_cases);
    let mut within_caps = within_evaluation_cap(
        errors,
        (request.cargo.len(), "cargo items"),
        (results_per_item, RESULTS_EACH),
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
    // Every elastic solution weighs every element; the rest stage is solved once per item.
    let elastic_work = request
        .cargo
        .iter()
        .map(elastic_elements)
        .fold(0, u64::saturating_add)
        .saturating_mul(
            fields
                .saturating_add(css_cases.saturating_mul(4))
                .saturating_add(1),
        )
        .saturating_mul(ELASTIC_ELEMENT_WORK);
    let work = request
        .cargo
        .iter()
        .map(|item| match requested_mass_points(item) {
            0 => continuum_parts(item).saturating_mul(CONTINUUM_PART_WORK),
            points => points,
        })
        .fold(0, u64::saturating_add)
        .saturating_mul(fields)
        .saturating_add(device_work)
        .saturating_add(elastic_work);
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
    if !within_caps {
        return None;
    }
    let bound = analysis_answer_bytes(request, fields, results_per_item, mass_points);
    within_answer_cap(errors, bound, limits).then_some(bound)
}

/// An upper bound on the bytes of the answer to `request`, from its counts alone.
fn analysis_answer_bytes(
    request: &AnalysisRequest,
    fields: u64,
    results_per_item: u64,
    mass_points: u64,
) -> u64 {
    let items = request.cargo.len() as u64;
    // An elastic item's summary lists every element once more, with its arrangement.
    let elastic_summaries = request
        .cargo
        .iter()
        .map(elastic_block_bytes)
        .fold(0, u64::saturating_add);
    let mut bytes = fields
        .saturating_mul(FIELD_DESCRIPTION_BYTES)
        .saturating_add(items.saturating_mul(SUMMARY_ITEM_BYTES))
        .saturating_add(elastic_summaries);
    if request.options.results == ResultsDetail::Full {
        let rows: u64 = request
            .cargo
            .iter()
            .map(|item| {
                let devices = item
                    .securing
                    .as_ref()
                    .map_or(0, |securing| securing.devices.len() as u64);
                let elastic_solutions = elastic_block_bytes(item);
                results_per_item.saturating_mul(
                    RESULT_ROW_BYTES
                        .saturating_add(devices.saturating_mul(DEVICE_ROW_BYTES))
                        // A CSS row has four solutions, a direct one one: four bound both.
                        .saturating_add(elastic_solutions.saturating_mul(4)),
                )
            })
            .fold(0, u64::saturating_add);
        bytes = bytes.saturating_add(rows);
        if request.options.include_mass_points {
            bytes = bytes.saturating_add(
                mass_points
                    .saturating_mul(fields)
                    .saturating_mul(POINT_ROW_BYTES),
            );
        }
    }
    bytes
}

/// An upper bound on the bytes of a `/v1/accelerations` answer: one row per point and field,
/// and with spectral-kind cases one row per point and such case, an entry of
/// `spectral_cases` per case and the ship's `ship_raos` (with its canonical table when
/// `echo_canonical`).
pub(super) fn acceleration_answer_bytes(
    points: usize,
    load_cases: &[LoadCaseInput],
    raos: Option<&RaosInput>,
    echo_canonical: bool,
) -> u64 {
    let points = points as u64;
    let fields = points
        .saturating_mul(field_count(load_cases))
        .saturating_mul(POINT_ROW_BYTES);
    let spectral_cases = spectral_case_count(load_cases);
    if spectral_cases == 0 {
        return fields;
    }
    let cases = load_cases
        .iter()
        .filter(|case| is_spectral_kind(case))
        .map(|case| {
            let headings = match case {
                LoadCaseInput::Spectral(case) => main_heading_count(&case.wave_climate),
                _ => 0,
            };
            SPECTRAL_CASE_BYTES.saturating_add(headings.saturating_mul(MAIN_HEADING_ROW_BYTES))
        })
        .fold(0, u64::saturating_add);
    fields
        .saturating_add(
            points
                .saturating_mul(spectral_cases)
                .saturating_mul(SPECTRAL_POINT_ROW_BYTES),
        )
        .saturating_add(cases)
        .saturating_add(raos.map_or(0, |raos| ship_raos_bytes(raos, echo_canonical)))
}

/// An upper bound on the bytes of a `/v1/motion-statistics` answer.
pub(super) fn motion_statistics_answer_bytes(request: &MotionStatisticsRequest) -> u64 {
    MOTION_STATISTICS_ANSWER_BYTES
        .saturating_add(
            main_heading_count(&request.wave_climate).saturating_mul(MAIN_HEADING_ROW_BYTES),
        )
        .saturating_add(request.ship.raos.as_ref().map_or(0, |raos| {
            ship_raos_bytes(raos, request.options.echo_canonical_raos)
        }))
}

/// An upper bound on the bytes of `ship_raos`, with the canonical table when `echo_canonical`:
/// a half table is mirrored to at most twice its headings.
fn ship_raos_bytes(raos: &RaosInput, echo_canonical: bool) -> u64 {
    let RaosInput::Table(table) = raos else {
        return SHIP_RAOS_BYTES;
    };
    let headings = (table.headings.len().min(MAX_HEADINGS) as u64).saturating_mul(2);
    let canonical = if echo_canonical {
        // Each table point: 6 DOFs × re and im.
        headings
            .saturating_mul(table.frequencies.len() as u64)
            .saturating_mul(12)
            .saturating_add(table.frequencies.len() as u64)
            .saturating_mul(CANONICAL_NUMBER_BYTES)
    } else {
        0
    };
    SHIP_RAOS_BYTES
        .saturating_add(headings.saturating_mul(RAO_HEADING_BYTES))
        .saturating_add(canonical)
}

/// Whether an answer of `bytes` stays within the answer cap; records an error if not.
pub(super) fn within_answer_cap(errors: &mut Errors, bytes: u64, limits: &RequestCaps) -> bool {
    within_answer_cap_at(
        errors,
        &Pointer::root().key("load_cases"),
        (bytes, "results × their size"),
        "ask for options.results \"summary\", or split the request",
        limits,
    )
}

/// Whether an answer of `bytes` (made of `what`) stays within the answer cap; records an error
/// at `pointer` with `advice` if not.
pub(super) fn within_answer_cap_at(
    errors: &mut Errors,
    pointer: &Pointer,
    (bytes, what): (u64, &str),
    advice: &str,
    limits: &RequestCaps,
) -> bool {
    within_limit(errors, pointer, (bytes, limits.max_answer_bytes), |cap| {
        format!(
            "the answer would be up to {bytes} bytes ({what}, counted from the request); at \
                 most {cap} are allowed: {advice}"
        )
    })
}

/// The spectral-kind cases of a request: each is one evaluation per point on
/// `/v1/accelerations`.
pub(super) fn spectral_case_count(load_cases: &[LoadCaseInput]) -> u64 {
    load_cases
        .iter()
        .filter(|case| is_spectral_kind(case))
        .count() as u64
}

/// The cells of a climate as the request gives them, before any is built: the sea states
/// with an occurrence (the preset's 197, or the scatter's non-zero entries) × the main
/// headings (the preset's 12, or as given, at most 360). A climate with both a preset and a
/// scatter counts its scatter.
pub(super) fn climate_cells(climate: &WaveClimateInput) -> u64 {
    let sea_states = match &climate.scatter {
        Some(scatter) => scatter
            .occurrences
            .iter()
            .flatten()
            .filter(|&&occurrence| occurrence != 0.0)
            .count(),
        None => iacs::OCCURRENCES
            .iter()
            .flatten()
            .filter(|&&occurrence| occurrence > 0.0)
            .count(),
    };
    (sea_states as u64).saturating_mul(main_heading_count(climate))
}

/// The main headings of a climate as the request gives them (the preset's 12 by default), at
/// most 360.
fn main_heading_count(climate: &WaveClimateInput) -> u64 {
    let count = match &climate.main_headings {
        Some(MainHeadingsInput::EquallySpaced(spaced)) => u64::from(spaced.equally_spaced),
        Some(MainHeadingsInput::List(list)) => list.len() as u64,
        None => iacs::MAIN_HEADING_COUNT as u64,
    };
    count.min(MAX_MAIN_HEADINGS)
}

/// Whether one climate stays within the size its computation is bounded by: cells and period
/// classes (the DNV γ rule makes a shape per class and γ, so there its sea states count);
/// records an error at `pointer` (the `wave_climate`) if not.
pub(super) fn within_climate_size(
    errors: &mut Errors,
    pointer: &Pointer,
    climate: &WaveClimateInput,
) -> bool {
    let cells = climate_cells(climate);
    let shapes = climate.scatter.as_ref().map_or(0, |scatter| {
        let dnv_gamma = matches!(
            &climate.spectrum,
            Some(SpectrumInput::Jonswap(jonswap)) if matches!(jonswap.gamma, JonswapGammaInput::Rule(_))
        );
        if dnv_gamma {
            scatter.occurrences.iter().flatten().filter(|&&count| count != 0.0).count() as u64
        } else {
            scatter.period_s.len() as u64
        }
    });
    let cells_fit = within_limit(errors, pointer, (cells, MAX_CLIMATE_CELLS), |cap| {
        format!("{cells} cells (sea states × main headings); at most {cap} in one climate")
    });
    cells_fit
        && within_limit(
            errors,
            &pointer.key("scatter"),
            (shapes, MAX_PERIOD_CLASSES),
            |cap| {
                format!(
                    "{shapes} spectral shapes (period classes, or sea states with γ \"dnv\"); \
                     at most {cap} in one climate"
                )
            },
        )
}

/// The cells over the long-term cases of a request.
pub(super) fn long_term_cells(load_cases: &[LoadCaseInput]) -> u64 {
    load_cases
        .iter()
        .map(|case| match case {
            LoadCaseInput::Spectral(case) => climate_cells(&case.wave_climate),
            _ => 0,
        })
        .fold(0, u64::saturating_add)
}

/// Whether `cells` × `responses` stays within the cap on cell responses; records an error at
/// `pointer` if not, naming the responses as `noun`.
pub(super) fn within_spectral_cell_cap(
    errors: &mut Errors,
    pointer: &Pointer,
    cells: u64,
    (responses, noun): (u64, &str),
    limits: &RequestCaps,
) -> bool {
    let cell_responses = cells.saturating_mul(responses);
    within_limit(
        errors,
        pointer,
        (cell_responses, limits.max_spectral_cell_responses),
        |cap| {
            format!(
                "{cells} cells (sea states × main headings) × {responses} responses ({noun}) = \
                 {cell_responses} cell responses; at most {cap} are allowed"
            )
        },
    )
}

/// Whether `count` stays within `cap`; records `message(cap)` at `pointer` if not.
fn within_limit(
    errors: &mut Errors,
    pointer: &Pointer,
    (count, cap): (u64, u64),
    message: impl FnOnce(u64) -> String,
) -> bool {
    let within = count <= cap;
    if !within {
        errors.push(pointer, message(cap));
    }
    within
}

/// The noun of a count of results per item: each field of the load cases is one.
pub(super) const RESULTS_EACH: &str = "results each (fields of the load cases)";

/// Whether `items` × `per_item` stays within the evaluation cap; records an error if not.
pub(super) fn within_evaluation_cap(
    errors: &mut Errors,
    (items, noun): (usize, &str),
    per_item: (u64, &str),
    limits: &RequestCaps,
) -> bool {
    within_cap(
        errors,
        &Pointer::root().key("load_cases"),
        (items as u64, noun),
        per_item,
        limits,
    )
}

/// Whether `items` × `per_item` stays within the evaluation cap; records an error at
/// `pointer` if not.
fn within_cap(
    errors: &mut Errors,
    pointer: &Pointer,
    (items, noun): (u64, &str),
    (per_item, per_item_noun): (u64, &str),
    limits: &RequestCaps,
) -> bool {
    let evaluations = items.saturating_mul(per_item);
    within_limit(
        errors,
        pointer,
        (evaluations, limits.max_evaluations),
        |cap| {
            format!(
                "{items} {noun} × {per_item} {per_item_noun} = {evaluations} evaluations; at most {cap} are allowed"
            )
        },
    )
}

/// The box parts of a cargo item (0 for points).
fn continuum_parts(item: &CargoInput) -> u64 {
    match &item.geometry {
        GeometryInput::Points(_) => 0,
        GeometryInput::Box(_) => 1,
        GeometryInput::Composite(composite) => composite.parts.len() as u64,
    }
}

/// At most this many bytes make one elastic solution of a cargo item, or its elastic summary;
/// 0 without elastic securing.
fn elastic_block_bytes(item: &CargoInput) -> u64 {
    match elastic_elements(item) {
        0 => 0,
        elements => ELASTIC_SOLUTION_BYTES
            .saturating_add(elements.saturating_mul(ELASTIC_ELEMENT_ROW_BYTES)),
    }
}

/// The elements of a cargo item's elastic solution: devices, support points (a bed's are
/// 4 per cell, cells² of them) and stoppers; 0 without elastic securing.
fn elastic_elements(item: &CargoInput) -> u64 {
    let Some(securing) = item
        .securing
        .as_ref()
        .filter(|securing| securing.model == SecuringModelInput::Elastic)
    else {
        return 0;
    };
    let supports = match &securing.supports {
        Some(supports) => supports.len() as u64,
        // Bounded here by the bed's own cap of cells a side, whatever was asked; 2 × 2 Gauss
        // points a cell.
        None => {
            let cells = securing
                .bed
                .as_ref()
                .and_then(|bed| bed.cells)
                .unwrap_or(DEFAULT_BED_CELLS)
                .min(MAX_BED_CELLS);
            4 * u64::from(cells) * u64::from(cells)
        }
    };
    (securing.devices.len() as u64)
        .saturating_add(supports)
        .saturating_add(securing.stoppers.as_ref().map_or(0, Vec::len) as u64)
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

pub(super) fn field_count(load_cases: &[LoadCaseInput]) -> u64 {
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
            // Statistics, not fields: no endpoint evaluates a field of theirs yet (their
            // instants, and their own caps, come with docs/spectral-method.md part 2).
            LoadCaseInput::Spectral(_)
            | LoadCaseInput::SeaState(_)
            | LoadCaseInput::RegularWave(_) => 0,
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::super::testing::{error, rao_table, run, spectral_kinds, wire};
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
        let (bound, errors) = run(|errors| analysis_answer_bound(errors, request, caps));
        assert!(bound.is_none());
        errors
    }

    /// Whether `caps` let a request through without a word.
    fn passes(request: &AnalysisRequest, caps: &RequestCaps) -> bool {
        let (bound, errors) = run(|errors| analysis_answer_bound(errors, request, caps));
        bound.is_some() && errors.is_empty()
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
    fn the_spectral_kinds_count_no_field() {
        // Refused on POST /v1/analyses until the spectral calculation is wired in there: beside
        // one instant they add nothing to count, so one item passes a cap of one evaluation,
        // and even a cap of none with them alone.
        let spectral = spectral_kinds();
        let cases: Vec<LoadCaseInput> = wire(spectral.clone());
        assert_eq!(field_count(&cases), 0);
        assert_eq!(spectral_case_count(&cases), 3);
        let mut with_instant = spectral.as_array().unwrap().clone();
        with_instant.push(json!({"type": "instant", "id": "still"}));
        let one_evaluation = RequestCaps {
            max_evaluations: 1,
            ..RequestCaps::default()
        };
        let beside_an_instant = request(vec![box_cargo("a", None)], json!(with_instant));
        assert!(passes(&beside_an_instant, &one_evaluation));
        let none = RequestCaps {
            max_evaluations: 0,
            max_work_units: 0,
            ..RequestCaps::default()
        };
        assert!(passes(
            &request(vec![box_cargo("a", None)], spectral),
            &none
        ));
    }

    #[test]
    fn spectral_rows_cases_and_raos_bound_an_acceleration_answer() {
        let cases: Vec<LoadCaseInput> = wire(spectral_kinds());
        // 1 000 points × 3 spectral cases × 6 500 B + 3 cases × 24 000 B + the preset's 12
        // main headings × 100 B = 19 500 000 + 72 000 + 1 200.
        assert_eq!(
            acceleration_answer_bytes(1_000, &cases, None, false),
            19_573_200
        );
        // The closed form adds its ship_raos, 8 000 B; a table of 3 headings mirrored to at
        // most 6 adds 8 000 + 6 × 10 000 B, and no canonical table on this endpoint.
        let closed_form: RaosInput =
            wire(json!({"source": "closed_form", "roll_damping_ratio": 0.1}));
        assert_eq!(
            acceleration_answer_bytes(1_000, &cases, Some(&closed_form), false),
            19_581_200
        );
        let table: RaosInput = wire(rao_table());
        assert_eq!(
            acceleration_answer_bytes(1_000, &cases, Some(&table), false),
            19_641_200
        );
        // Without a spectral kind the bound is the fields' alone, RAOs or not.
        let instant: Vec<LoadCaseInput> = wire(json!([{"type": "instant", "id": "still"}]));
        assert_eq!(
            acceleration_answer_bytes(1_000, &instant, Some(&table), false),
            400_000
        );
    }

    #[test]
    fn the_canonical_table_counts_on_motion_statistics() {
        // A table of 3 headings × 5 frequencies echoed: at most 6 headings × 5 frequencies ×
        // 12 numbers + 5 frequencies = 365 numbers × 25 B = 9 125 B, beside 8 000 + 60 000 B
        // of ship_raos and 32 000 + 12 × 100 B of the rest.
        let mut body = json!({"ship": {"length_pp_m": 100.0,
            "raos": rao_table()},
            "wave_climate": {"preset": "iacs_rec34_north_atlantic"}});
        let bytes = |body: &serde_json::Value| {
            motion_statistics_answer_bytes(&wire::<MotionStatisticsRequest>(body.clone()))
        };
        assert_eq!(bytes(&body), 101_200);
        body["options"] = json!({"echo_canonical_raos": true});
        assert_eq!(bytes(&body), 110_325);
    }

    #[test]
    fn a_spectral_row_is_bounded_by_about_twice_its_size() {
        use crate::api::wire::{
            ContributionOutput, LongTermStatisticsOutput, PeriodParameterInput,
            SpectralComponentOutput, SpectralKindOutput, SpectralPointOutput,
            SpectralSpecificForceOutput, WeightingInput,
        };
        // A long-term row with ids of 64 characters, full-precision numbers and the 5
        // contributions of every component: the largest row of the three kinds.
        let number = -0.123_456_789_012_345_67;
        let contribution = ContributionOutput {
            hs_m: 10.5,
            period_s: 11.5,
            period_parameter: PeriodParameterInput::Tz,
            main_heading_deg: 330.0,
            share: number,
        };
        let component = || SpectralComponentOutput {
            long_term: Some(LongTermStatisticsOutput {
                design_value_m_s2: number,
                exceedance_probability_per_cycle: Some(1e-8),
                return_period_years: None,
                equivalent_exceedance_probability_per_cycle: None,
                weighting: WeightingInput::Cycles,
                cycles_per_year: 4_567_890.123_456_789,
                mean_zero_upcrossing_period_s: Some(number),
                contributions: vec![contribution.clone(); 5],
                definition: "Q(x) = Σ p_c ν_c exp(−x²/(2 m0_c)) / Σ p_c ν_c over the climate's \
                             cells (cycle-weighted Rayleigh mixture, docs/spectral-method.md (S22))"
                    .to_owned(),
            }),
            short_term: None,
            regular_wave: None,
        };
        let row = SpectralPointOutput {
            point_id: "p".repeat(64),
            load_case_id: "c".repeat(64),
            kind: SpectralKindOutput::Spectral,
            specific_force: SpectralSpecificForceOutput {
                x: component(),
                y: component(),
                z: component(),
            },
        };
        let size = serde_json::to_vec(&row).unwrap().len() as f64;
        let bound = SPECTRAL_POINT_ROW_BYTES as f64;
        assert!(
            (1.8 * size..=2.5 * size).contains(&bound),
            "a row is {size} B; the bound {bound} B should be about twice that"
        );
    }

    #[test]
    fn climate_cells_are_counted_from_the_request() {
        let cells = |climate: serde_json::Value| climate_cells(&wire(climate));
        // The IACS table's 197 non-empty sea states × 12 headings (T17).
        assert_eq!(cells(json!({"preset": "iacs_rec34_north_atlantic"})), 2_364);
        assert_eq!(
            cells(json!({"preset": "iacs_rec34_north_atlantic",
                "main_headings": {"equally_spaced": 4}})),
            788
        );
        // A scatter's non-zero entries × the headings listed; a count of headings beyond one
        // per degree is counted as 360 (it is refused by the climate's own checks).
        let scatter = json!({"period_parameter": "tz", "hs_m": [1.0, 2.0],
            "period_s": [5.0, 7.0, 9.0], "occurrences": [[1.0, 0.0, 2.0], [0.0, 3.0, 4.0]]});
        assert_eq!(
            cells(json!({"scatter": scatter, "main_headings": [
                {"heading_deg": 0.0, "probability": 0.5},
                {"heading_deg": 180.0, "probability": 0.5}]})),
            8
        );
        assert_eq!(
            cells(json!({"preset": "iacs_rec34_north_atlantic",
                "main_headings": {"equally_spaced": 4_000_000_000_u32}})),
            197 * 360
        );
        let cases: Vec<LoadCaseInput> = wire(spectral_kinds());
        assert_eq!(long_term_cells(&cases), 2_364);
    }

    #[test]
    fn the_cell_responses_are_capped() {
        let caps = RequestCaps {
            max_spectral_cell_responses: 7_091,
            ..RequestCaps::default()
        };
        let root = Pointer::root();
        let pointer = root.key("load_cases");
        let (within, errors) = run(|errors| {
            within_spectral_cell_cap(
                errors,
                &pointer,
                2_364,
                (3, "1 points × 3 components"),
                &caps,
            )
        });
        assert!(!within);
        assert_eq!(
            errors,
            [error(
                "/load_cases",
                "2364 cells (sea states × main headings) × 3 responses (1 points × 3 \
                 components) = 7092 cell responses; at most 7091 are allowed"
            )]
        );
        let (within, errors) = run(|errors| {
            within_spectral_cell_cap(
                errors,
                &pointer,
                2_364,
                (3, "1 points × 3 components"),
                &RequestCaps::default(),
            )
        });
        assert!(within && errors.is_empty());
    }

    #[test]
    fn a_rule_case_counts_every_field_it_generates() {
        // One dnv_rules case with all 22 cases is 22 results per item, not 1: the amplification
        // that made a 339 kB request a 715 MB answer.
        let request = request(
            vec![box_cargo("a", None)],
            json!([{"type": "dnv_rules", "id": "all"}]),
        );
        let caps = RequestCaps {
            max_evaluations: 21,
            ..RequestCaps::default()
        };
        assert_eq!(
            rejected(&request, &caps),
            [error(
                "/load_cases",
                "1 cargo items × 22 results each (fields of the load cases) = 22 evaluations; at most 21 are allowed"
            )]
        );
    }

    #[test]
    fn an_answer_too_large_is_refused_before_any_work_and_summary_fits() {
        // 20 items × 1 000 instants: 20 000 results. Bound: 1 000 field descriptions × 2 000 B
        // + 20 summaries × 4 000 B + 20 000 rows × 2 500 B = 2 000 000 + 80 000 + 50 000 000
        // = 52 080 000 bytes; with a cap of 50 MB it is refused. With results "summary" the rows
        // go: 2 080 000 bytes, which passes.
        let cases: Vec<serde_json::Value> = (0..1_000)
            .map(|index| json!({"type": "instant", "id": format!("i{index}")}))
            .collect();
        let cargo: Vec<serde_json::Value> = (0..20)
            .map(|index| box_cargo(&format!("c{index}"), None))
            .collect();
        let mut body = json!({"ship": {}, "cargo": cargo, "load_cases": cases});
        let caps = RequestCaps {
            max_answer_bytes: 50_000_000,
            ..RequestCaps::default()
        };
        let full: AnalysisRequest = wire(body.clone());
        let errors = rejected(&full, &caps);
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, "/load_cases");
        assert!(
            errors[0]
                .1
                .starts_with("the answer would be up to 52080000 bytes")
                && errors[0].1.contains("options.results \"summary\""),
            "{}",
            errors[0].1
        );
        body["options"] = json!({"results": "summary"});
        assert!(passes(&wire(body), &caps));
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
                "2 cargo items × 1 results each (fields of the load cases) = 2 evaluations; at most 1 are allowed"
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

    #[test]
    fn each_elastic_element_counts_in_every_solution_and_at_rest() {
        // 2 devices, 4 supports and 1 stopper are 7 elements, in 2 instants: 2 direct
        // solutions and the rest stage, 3 × 7 × 250 = 5 250; with the box (2 × 2 500) and
        // the devices' rigid checks (2 × 2 × 100 = 400), 10 650 work units.
        let mut cargo = box_cargo("a", None);
        let support = |id: &str| {
            json!({"id": id, "point_m": {"x": 0, "y": 0, "z": 0},
            "normal_stiffness_kn_per_mm": 100})
        };
        cargo["securing"] = json!({"model": "elastic",
            "devices": [{"id": "l1"}, {"id": "l2"}],
            "supports": [support("s1"), support("s2"), support("s3"), support("s4")],
            "stoppers": [{"id": "stop", "point_m": {"x": 0, "y": 0, "z": 0},
                "blocks": "port", "stiffness_kn_per_mm": 100, "capacity_kn": 100}]});
        let two_instants = json!([{"type": "instant", "id": "a"}, {"type": "instant", "id": "b"}]);
        let request = request(vec![cargo.clone()], two_instants.clone());
        let caps = |max_work_units| RequestCaps {
            max_work_units,
            ..RequestCaps::default()
        };
        assert!(!rejected(&request, &caps(10_649)).is_empty());
        assert!(passes(&request, &caps(10_650)));
        // A bed instead of the supports: 3 × 3 cells of 4 Gauss points are 36 supports, so
        // 39 elements: 3 × 39 × 250 = 29 250, plus 5 400.
        cargo["securing"]["supports"] = serde_json::Value::Null;
        cargo["securing"]["bed"] = json!({"cells": 3});
        let request = wire::<AnalysisRequest>(json!({"ship": {}, "cargo": [cargo],
            "load_cases": two_instants}));
        assert!(!rejected(&request, &caps(34_649)).is_empty());
        assert!(passes(&request, &caps(34_650)));
    }
}
