//! Rejections: a catalogue of invalid requests, each answered with a problem document whose
//! `errors` point at exactly the offending fields; and the transport-level failures (400, 404,
//! 405, 413, 415).
//!
//! Every expected pointer is the one the contract names: the field whose value (or name) is
//! wrong, or the list or object whose content is wrong as a whole. Pointers are compared as
//! sets: the contract does not order them.

use axum::http::{StatusCode, header};
use serde_json::{Value, json};

use crate::helpers::*;

const ANALYSES: &str = "/v1/analyses";
const ACCELERATIONS: &str = "/v1/accelerations";

// ----------------------------------------------------------------------------------------------
// Editing bodies
// ----------------------------------------------------------------------------------------------

/// `body` with a JSON array appended at `pointer`.
fn push(mut body: Value, pointer: &str, value: Value) -> Value {
    body.pointer_mut(pointer)
        .and_then(Value::as_array_mut)
        .unwrap_or_else(|| panic!("no array at `{pointer}`"))
        .push(value);
    body
}

// ----------------------------------------------------------------------------------------------
// Valid bases
// ----------------------------------------------------------------------------------------------

/// The 10 t box of `one_box` in one still-water instant.
fn boxed() -> Value {
    one_box(json!([{"id": "still-water", "type": "instant"}]))
}

/// A 2 × 2 × 2 m box part of `mass_t` centred at height `z`.
fn part(mass_t: f64, z: f64) -> Value {
    json!({"mass_t": mass_t, "center_m": {"x": 0.0, "y": 0.0, "z": z},
           "length_m": 2.0, "breadth_m": 2.0, "height_m": 2.0})
}

/// `boxed` with its cargo a transformer-like composite: 8 t on a 2 t base.
fn composite() -> Value {
    set(
        boxed(),
        "/cargo/0/geometry",
        json!({"type": "composite", "parts": [part(2.0, 1.0), part(8.0, 3.0)]}),
    )
}

/// `boxed` with its cargo two 5 t mass points standing on a 2 × 2 m footprint.
fn points() -> Value {
    let geometry = json!({"type": "points", "points": [
        {"mass_t": 5.0, "position_m": {"x": -0.5, "y": 0.0, "z": 1.0}},
        {"mass_t": 5.0, "position_m": {"x": 0.5, "y": 0.0, "z": 1.0}}
    ]});
    let footprint = json!({"center_m": {"x": 0.0, "y": 0.0, "z": 0.0},
                           "length_m": 2.0, "breadth_m": 2.0});
    set(
        set(boxed(), "/cargo/0/geometry", geometry),
        "/cargo/0/footprint",
        footprint,
    )
}

/// The paper's ship with the given load cases and the box of `one_box`.
fn paper_ship(load_cases: Value) -> Value {
    set(
        one_box(load_cases),
        "/ship",
        paper_example()["ship"].clone(),
    )
}

/// `cargo` cargo items (copies of the box, ids `c0`, `c1`, …) in `instants` instants.
fn many(cargo: usize, instants: usize) -> Value {
    let item = boxed()["cargo"][0].clone();
    let cargo: Vec<Value> = (0..cargo)
        .map(|index| set(item.clone(), "/id", json!(format!("c{index}"))))
        .collect();
    let load_cases: Vec<Value> = (0..instants)
        .map(|index| json!({"id": format!("i{index}"), "type": "instant"}))
        .collect();
    set(
        set(boxed(), "/cargo", Value::Array(cargo)),
        "/load_cases",
        Value::Array(load_cases),
    )
}

/// `boxed` with `raos` for its ship.
fn with_raos(raos: Value) -> Value {
    set(boxed(), "/ship/raos", raos)
}

/// `boxed` with `case` for its only load case.
fn with_case(case: Value) -> Value {
    set(boxed(), "/load_cases/0", case)
}

// ----------------------------------------------------------------------------------------------
// The catalogue
// ----------------------------------------------------------------------------------------------

fn analysis_cases() -> Vec<Case> {
    let case = |name, body, pointers| Case {
        name,
        body,
        pointers,
    };
    vec![
        // Shape: names, types, tags.
        case(
            "typo mass_kg instead of mass_t",
            set(
                remove(boxed(), "/cargo/0/geometry/mass_t"),
                "/cargo/0/geometry/mass_kg",
                json!(10.0),
            ),
            // Both at once: the unknown name, and the field it was meant to be.
            &["/cargo/0/geometry/mass_kg", "/cargo/0/geometry/mass_t"],
        ),
        case(
            "unknown field next to the ship's particulars",
            set(boxed(), "/ship/lenght_pp_m", json!(386.0)),
            &["/ship/lenght_pp_m"],
        ),
        case(
            "unknown top-level member",
            set(boxed(), "/optoins", json!({})),
            &["/optoins"],
        ),
        case(
            "string mass in a box",
            set(boxed(), "/cargo/0/geometry/mass_t", json!("heavy")),
            &["/cargo/0/geometry/mass_t"],
        ),
        case(
            "string mass deep in the second composite part",
            set(
                composite(),
                "/cargo/0/geometry/parts/1/mass_t",
                json!("heavy"),
            ),
            &["/cargo/0/geometry/parts/1/mass_t"],
        ),
        case(
            "string coordinate in a composite part's centre",
            set(
                composite(),
                "/cargo/0/geometry/parts/0/center_m/y",
                json!("0"),
            ),
            &["/cargo/0/geometry/parts/0/center_m/y"],
        ),
        // serde's derive would also read a struct from an array of its field values in order;
        // the contract admits objects only (found by schemathesis: `pulls_toward: [null, null]`).
        case(
            "a centre given as an array of its components",
            set(
                boxed(),
                "/cargo/0/geometry/center_m",
                json!([0.0, 0.0, 1.0]),
            ),
            &["/cargo/0/geometry/center_m"],
        ),
        case(
            "the ship given as an empty array",
            set(boxed(), "/ship", json!([])),
            &["/ship"],
        ),
        case(
            "a geometry given as a tagged array",
            set(boxed(), "/cargo/0/geometry", json!(["box", 10.0])),
            &["/cargo/0/geometry"],
        ),
        case(
            "a load case given as an empty array",
            set(boxed(), "/load_cases/0", json!([])),
            &["/load_cases/0"],
        ),
        case(
            "a load case given as a tagged array",
            set(
                boxed(),
                "/load_cases/0",
                json!(["nd", "noble_denton", "small_vessel"]),
            ),
            &["/load_cases/0"],
        ),
        case(
            "unknown geometry type",
            set(boxed(), "/cargo/0/geometry/type", json!("sphere")),
            &["/cargo/0/geometry/type"],
        ),
        case(
            "missing geometry",
            remove(boxed(), "/cargo/0/geometry"),
            &["/cargo/0/geometry"],
        ),
        case(
            "unknown load-case type",
            set(boxed(), "/load_cases/0/type", json!("wave")),
            &["/load_cases/0/type"],
        ),
        case(
            "missing load-case type",
            remove(boxed(), "/load_cases/0/type"),
            &["/load_cases/0/type"],
        ),
        case(
            "missing load-case id",
            remove(boxed(), "/load_cases/0/id"),
            &["/load_cases/0/id"],
        ),
        case(
            "string roll in an instant",
            set(boxed(), "/load_cases/0/roll_deg", json!("20")),
            &["/load_cases/0/roll_deg"],
        ),
        case(
            "unknown axis in a motion case's factors",
            set(paper_example(), "/load_cases/0/factors/w", json!({})),
            &["/load_cases/0/factors/w"],
        ),
        case(
            "negative grid count",
            set(
                boxed(),
                "/cargo/0/grid",
                json!({"nx": -1, "ny": 1, "nz": 1}),
            ),
            &["/cargo/0/grid/nx"],
        ),
        case(
            "cargo that is not a list",
            set(boxed(), "/cargo", json!({})),
            &["/cargo"],
        ),
        case("body that is not an object", json!([]), &[""]),
        // Masses and dimensions.
        case(
            "mass 0",
            set(boxed(), "/cargo/0/geometry/mass_t", json!(0.0)),
            &["/cargo/0/geometry/mass_t"],
        ),
        case(
            "negative mass",
            set(boxed(), "/cargo/0/geometry/mass_t", json!(-10.0)),
            &["/cargo/0/geometry/mass_t"],
        ),
        case(
            "mass 0 of a mass point",
            set(points(), "/cargo/0/geometry/points/1/mass_t", json!(0.0)),
            &["/cargo/0/geometry/points/1/mass_t"],
        ),
        case(
            "negative length",
            set(boxed(), "/cargo/0/geometry/length_m", json!(-2.0)),
            &["/cargo/0/geometry/length_m"],
        ),
        case(
            "zero height",
            set(boxed(), "/cargo/0/geometry/height_m", json!(0.0)),
            &["/cargo/0/geometry/height_m"],
        ),
        case(
            "zero breadth of a composite part",
            set(
                composite(),
                "/cargo/0/geometry/parts/1/breadth_m",
                json!(0.0),
            ),
            &["/cargo/0/geometry/parts/1/breadth_m"],
        ),
        case(
            "composite without parts",
            set(composite(), "/cargo/0/geometry/parts", json!([])),
            &["/cargo/0/geometry/parts"],
        ),
        case(
            "points geometry without points",
            set(points(), "/cargo/0/geometry/points", json!([])),
            &["/cargo/0/geometry/points"],
        ),
        case(
            "zero ship breadth",
            set(boxed(), "/ship/breadth_m", json!(0.0)),
            &["/ship/breadth_m"],
        ),
        // Coordinates.
        case(
            "box centre at x = 1e5 m",
            set(boxed(), "/cargo/0/geometry/center_m/x", json!(1.0e5)),
            &["/cargo/0/geometry/center_m/x"],
        ),
        case(
            "motion reference at z = -1e5 m",
            set(
                boxed(),
                "/ship/motion_reference_m",
                json!({"x": 0.0, "y": 0.0, "z": -1.0e5}),
            ),
            &["/ship/motion_reference_m/z"],
        ),
        // Friction.
        case(
            "friction 1.6",
            set(boxed(), "/cargo/0/friction_coefficient", json!(1.6)),
            &["/cargo/0/friction_coefficient"],
        ),
        case(
            "friction -0.1",
            set(boxed(), "/cargo/0/friction_coefficient", json!(-0.1)),
            &["/cargo/0/friction_coefficient"],
        ),
        // Instants.
        case(
            "instant roll 90°",
            set(boxed(), "/load_cases/0/roll_deg", json!(90.0)),
            &["/load_cases/0/roll_deg"],
        ),
        case(
            "instant pitch -95°",
            set(boxed(), "/load_cases/0/pitch_deg", json!(-95.0)),
            &["/load_cases/0/pitch_deg"],
        ),
        case(
            "instant surge acceleration 2000 m/s²",
            set(
                boxed(),
                "/load_cases/0/acceleration",
                json!({"surge_m_s2": 2000.0}),
            ),
            &["/load_cases/0/acceleration/surge_m_s2"],
        ),
        case(
            "instant yaw rate 11 rad/s",
            set(
                boxed(),
                "/load_cases/0/angular_velocity",
                json!({"yaw_rad_s": 11.0}),
            ),
            &["/load_cases/0/angular_velocity/yaw_rad_s"],
        ),
        // Grids and mass points.
        case(
            "grid nx = 0",
            set(boxed(), "/cargo/0/grid", json!({"nx": 0, "ny": 2, "nz": 2})),
            &["/cargo/0/grid/nx"],
        ),
        case(
            "grid 0 × 0 × 0",
            set(boxed(), "/cargo/0/grid", json!({"nx": 0, "ny": 0, "nz": 0})),
            &["/cargo/0/grid/nx", "/cargo/0/grid/ny", "/cargo/0/grid/nz"],
        ),
        case(
            "grid nz above 1 000 000",
            set(
                boxed(),
                "/cargo/0/grid",
                json!({"nx": 1, "ny": 1, "nz": 1_000_001}),
            ),
            &["/cargo/0/grid/nz"],
        ),
        case(
            "include_mass_points with a continuum box",
            set(boxed(), "/options", json!({"include_mass_points": true})),
            &["/cargo/0/grid"],
        ),
        case(
            "grid on a points geometry",
            set(
                points(),
                "/cargo/0/grid",
                json!({"nx": 2, "ny": 2, "nz": 2}),
            ),
            &["/cargo/0/grid"],
        ),
        case(
            "points geometry without footprint",
            remove(points(), "/cargo/0/footprint"),
            &["/cargo/0/footprint"],
        ),
        case(
            "footprint of zero length",
            set(points(), "/cargo/0/footprint/length_m", json!(0.0)),
            &["/cargo/0/footprint/length_m"],
        ),
        case(
            "footprint centre at z = 1e5 m",
            set(points(), "/cargo/0/footprint/center_m/z", json!(1.0e5)),
            &["/cargo/0/footprint/center_m/z"],
        ),
        case(
            "4 000 000 mass points (cap 2 000 000)",
            set(
                boxed(),
                "/cargo/0/grid",
                json!({"nx": 2000, "ny": 1000, "nz": 2}),
            ),
            &["/cargo"],
        ),
        case(
            // 10¹⁸ points from a few bytes: rejected from the counts, before any is built.
            "a grid of 10^6 cells per axis",
            set(
                boxed(),
                "/cargo/0/grid",
                json!({"nx": 1_000_000, "ny": 1_000_000, "nz": 1_000_000}),
            ),
            &["/cargo"],
        ),
        case(
            // Smaller than 1 mm: m/(L·B) would overflow to infinity.
            "box length of 1e-200 m",
            set(boxed(), "/cargo/0/geometry/length_m", json!(1.0e-200)),
            &["/cargo/0/geometry/length_m"],
        ),
        case(
            // C_yG·Φ = 4·27.502° = 110°: the weight would point up.
            "gravity factor that turns gravity past 90°",
            set(
                paper_example(),
                "/load_cases/1/factors/y/gravity",
                json!(4.0),
            ),
            &["/load_cases/1/factors/y/gravity"],
        ),
        case(
            // 100 × 100 × 30 = 300 000 points × 1 field > 200 000 rows.
            "per-point rows over the cap",
            set(
                set(
                    boxed(),
                    "/cargo/0/grid",
                    json!({"nx": 100, "ny": 100, "nz": 30}),
                ),
                "/options",
                json!({"include_mass_points": true}),
            ),
            &["/options/include_mass_points"],
        ),
        case(
            // 1000 × 1000 × 2 = 2 000 000 points (at the cap) × 251 fields = 5.02e8 > 5e8 units.
            "work units over the cap",
            (0..250).fold(
                set(
                    boxed(),
                    "/cargo/0/grid",
                    json!({"nx": 1000, "ny": 1000, "nz": 2}),
                ),
                |body, index| {
                    push(
                        body,
                        "/load_cases",
                        json!({"id": format!("heel-{index}"), "type": "instant"}),
                    )
                },
            ),
            &["/cargo"],
        ),
        // Ids and labels.
        case(
            "duplicate cargo ids",
            set(paper_example(), "/cargo/1/id", json!("position-1")),
            &["/cargo/1/id"],
        ),
        case(
            "empty cargo id",
            set(boxed(), "/cargo/0/id", json!("")),
            &["/cargo/0/id"],
        ),
        case(
            "blank cargo id",
            set(boxed(), "/cargo/0/id", json!("   ")),
            &["/cargo/0/id"],
        ),
        case(
            "cargo id of 257 characters",
            set(boxed(), "/cargo/0/id", json!("c".repeat(257))),
            &["/cargo/0/id"],
        ),
        case(
            "duplicate instant ids",
            push(
                boxed(),
                "/load_cases",
                json!({"id": "still-water", "type": "instant", "roll_deg": 10.0}),
            ),
            &["/load_cases/1/id"],
        ),
        case(
            "duplicate motion-case ids",
            set(
                paper_example(),
                "/load_cases/1/id",
                json!("head-sea-vertical"),
            ),
            &["/load_cases/1/id"],
        ),
        case(
            "empty load-case id",
            set(boxed(), "/load_cases/0/id", json!("")),
            &["/load_cases/0/id"],
        ),
        case(
            "instant A_1 after motion case A",
            paper_ship(json!([
                {"id": "A", "type": "motion_case", "factors": {"z": {"heave": 1.0}}},
                {"id": "A_1", "type": "instant"}
            ])),
            &["/load_cases/1/id"],
        ),
        case(
            "motion case B after instant B_2",
            paper_ship(json!([
                {"id": "B_2", "type": "instant"},
                {"id": "B", "type": "motion_case", "factors": {"z": {"heave": 1.0}}}
            ])),
            &["/load_cases/1/id"],
        ),
        // Lists.
        case(
            "empty cargo list",
            set(boxed(), "/cargo", json!([])),
            &["/cargo"],
        ),
        case(
            "empty load-case list",
            set(boxed(), "/load_cases", json!([])),
            &["/load_cases"],
        ),
        // Motion cases and statistics.
        case(
            "motion case without ship.motion_statistics",
            push(
                boxed(),
                "/load_cases",
                json!({"id": "heave", "type": "motion_case", "factors": {"z": {"heave": 1.0}}}),
            ),
            &["/load_cases/1"],
        ),
        case(
            "combination factor 11",
            set(
                paper_example(),
                "/load_cases/0/factors/x/surge",
                json!(11.0),
            ),
            &["/load_cases/0/factors/x/surge"],
        ),
        case(
            "combination factor -10.5",
            set(
                paper_example(),
                "/load_cases/1/factors/y/gravity",
                json!(-10.5),
            ),
            &["/load_cases/1/factors/y/gravity"],
        ),
        case(
            "negative roll amplitude",
            set(
                paper_example(),
                "/ship/motion_statistics/amplitudes/roll_deg",
                json!(-27.5),
            ),
            &["/ship/motion_statistics/amplitudes/roll_deg"],
        ),
        case(
            "pitch amplitude 90°",
            set(
                paper_example(),
                "/ship/motion_statistics/amplitudes/pitch_deg",
                json!(90.0),
            ),
            &["/ship/motion_statistics/amplitudes/pitch_deg"],
        ),
        case(
            "negative heave acceleration amplitude",
            set(
                paper_example(),
                "/ship/motion_statistics/accelerations/heave_m_s2",
                json!(-3.33),
            ),
            &["/ship/motion_statistics/accelerations/heave_m_s2"],
        ),
        case(
            "motion statistics without roll amplitude",
            remove(
                paper_example(),
                "/ship/motion_statistics/amplitudes/roll_deg",
            ),
            &["/ship/motion_statistics/amplitudes/roll_deg"],
        ),
        // Options.
        case(
            "gravity 0",
            set(boxed(), "/options", json!({"gravity_m_s2": 0.0})),
            &["/options/gravity_m_s2"],
        ),
        case(
            "gravity 101 m/s²",
            set(boxed(), "/options", json!({"gravity_m_s2": 101.0})),
            &["/options/gravity_m_s2"],
        ),
        // Several at once.
        case(
            "four value errors in one body",
            set(
                set(
                    set(
                        set(paper_example(), "/cargo/2/geometry/mass_t", json!(0.0)),
                        "/cargo/5/friction_coefficient",
                        json!(2.0),
                    ),
                    "/load_cases/2/roll_deg",
                    json!(90.0),
                ),
                "/options/gravity_m_s2",
                json!(0.0),
            ),
            &[
                "/cargo/2/geometry/mass_t",
                "/cargo/5/friction_coefficient",
                "/load_cases/2/roll_deg",
                "/options/gravity_m_s2",
            ],
        ),
        case(
            "the same error in three cargo items",
            set(
                set(
                    set(paper_example(), "/cargo/0/geometry/height_m", json!(0.0)),
                    "/cargo/4/geometry/height_m",
                    json!(0.0),
                ),
                "/cargo/8/geometry/height_m",
                json!(0.0),
            ),
            &[
                "/cargo/0/geometry/height_m",
                "/cargo/4/geometry/height_m",
                "/cargo/8/geometry/height_m",
            ],
        ),
        // CSS Annex 13 positions beyond the ship: L = 134 m, aft perpendicular at 0, so
        // x/L = x/134; the bounds are −0.05 (x = −6.7 m) and 1.05 (x = 140.7 m).
        case(
            "CSS box at x/L = 1.055 (x = 141.37 m), beyond the bow",
            css_box(141.37),
            &["/cargo/0/geometry/center_m/x"],
        ),
        case(
            "CSS box at x/L = −0.055 (x = −7.37 m), beyond the stern",
            css_box(-7.37),
            &["/cargo/0/geometry/center_m/x"],
        ),
        case(
            "CSS composite at x/L = 1.3 (both parts at x = 174.2 m)",
            set(
                set(
                    example("css-annex13.json"),
                    "/cargo/0/geometry/parts/0/center_m/x",
                    json!(174.2),
                ),
                "/cargo/0/geometry/parts/1/center_m/x",
                json!(174.2),
            ),
            &["/cargo/0/geometry"],
        ),
        // Securing devices.
        case(
            "a tipping lever without a transverse pull",
            set(
                example("css-annex13.json"),
                "/cargo/0/securing/devices/2/angles/pulls_toward/transverse",
                Value::Null,
            ),
            &["/cargo/0/securing/devices/2/angles/tipping_lever_m"],
        ),
        case(
            "a deck point 1 mm above the cargo point",
            set(
                example("css-annex13.json"),
                "/cargo/0/securing/devices/0/deck_point_m/z",
                json!(10.501),
            ),
            &["/cargo/0/securing/devices/0/deck_point_m"],
        ),
        // The spectral method's parts (docs/spectral-method.md §12): their shape, read inside
        // the unions that hold them.
        case(
            "an RAO table without heading_zero",
            with_raos(remove(rao_table(), "/heading_zero")),
            &["/ship/raos/heading_zero"],
        ),
        case(
            "an unknown phase_sense word",
            with_raos(set(rao_table(), "/phase_sense", json!("ahead"))),
            &["/ship/raos/phase_sense"],
        ),
        case(
            "an RAO table in feet",
            with_raos(set(rao_table(), "/length_unit", json!("ft"))),
            &["/ship/raos/length_unit"],
        ),
        case(
            "an RAO amplitude given as text",
            with_raos(set(
                rao_table(),
                "/values/roll/amplitude/2/4",
                json!("large"),
            )),
            &["/ship/raos/values/roll/amplitude/2/4"],
        ),
        case(
            "an unknown RAO source",
            with_raos(set(closed_form_raos(), "/source", json!("strip_theory"))),
            &["/ship/raos/source"],
        ),
        case(
            "closed-form RAOs with a table's cross_checks",
            with_raos(set(closed_form_raos(), "/cross_checks", json!("warn"))),
            &["/ship/raos/cross_checks"],
        ),
        case(
            "a Pierson–Moskowitz spectrum with a gamma, in a sea state",
            with_case(set(
                sea_state_case("storm"),
                "/spectrum",
                json!({"type": "pierson_moskowitz", "gamma": 3}),
            )),
            &["/load_cases/0/spectrum/gamma"],
        ),
        case(
            "a sea state without its spectrum",
            with_case(remove(sea_state_case("storm"), "/spectrum")),
            &["/load_cases/0/spectrum"],
        ),
        case(
            "a regular wave without amplitude_m",
            with_case(remove(regular_wave_case("swell"), "/amplitude_m")),
            &["/load_cases/0/amplitude_m"],
        ),
        case(
            "a cos_n spreading without n, in a spectral climate",
            with_case(set(
                spectral_case("na"),
                "/wave_climate/spreading",
                json!({"type": "cos_n"}),
            )),
            &["/load_cases/0/wave_climate/spreading/n"],
        ),
        case(
            "an unknown spreading type",
            with_case(set(
                sea_state_case("storm"),
                "/spreading",
                json!({"type": "cos_squared"}),
            )),
            &["/load_cases/0/spreading/type"],
        ),
        // Read, but answered by other endpoints until part 2 (docs/spectral-method.md §12.3).
        case(
            "a spectral case beside an instant",
            push(boxed(), "/load_cases", spectral_case("na")),
            &["/load_cases/1/type"],
        ),
        case(
            "a sea state and a regular wave",
            set(
                boxed(),
                "/load_cases",
                json!([sea_state_case("storm"), regular_wave_case("swell")]),
            ),
            &["/load_cases/0/type", "/load_cases/1/type"],
        ),
        // Work caps.
        case(
            "400 cargo × 251 instants = 100 400 evaluations (cap 100 000)",
            many(400, 251),
            &["/load_cases"],
        ),
    ]
}

fn acceleration_cases() -> Vec<Case> {
    let base = || example("accelerations.json");
    vec![
        Case {
            name: "duplicate point id",
            body: set(base(), "/points/1/id", json!("bow-starboard-deck")),
            pointers: &["/points/1/id"],
        },
        Case {
            name: "empty points list",
            body: set(base(), "/points", json!([])),
            pointers: &["/points"],
        },
        Case {
            name: "empty point id",
            body: set(base(), "/points/0/id", json!("")),
            pointers: &["/points/0/id"],
        },
        Case {
            name: "point at y = 1e5 m",
            body: set(base(), "/points/1/position_m/y", json!(1.0e5)),
            pointers: &["/points/1/position_m/y"],
        },
        Case {
            name: "typo in a point",
            body: set(
                remove(base(), "/points/0/position_m"),
                "/points/0/position",
                json!({"x": 0.0, "y": 0.0, "z": 0.0}),
            ),
            pointers: &["/points/0/position", "/points/0/position_m"],
        },
        Case {
            name: "motion case without ship.motion_statistics",
            body: remove(base(), "/ship/motion_statistics"),
            pointers: &["/load_cases/0"],
        },
        Case {
            name: "empty load-case list",
            body: set(base(), "/load_cases", json!([])),
            pointers: &["/load_cases"],
        },
        Case {
            name: "gravity 0",
            body: set(base(), "/options/gravity_m_s2", json!(0.0)),
            pointers: &["/options/gravity_m_s2"],
        },
        Case {
            name: "a regular wave without ship.raos",
            body: push(base(), "/load_cases", regular_wave_case("swell")),
            pointers: &["/ship/raos"],
        },
        Case {
            name: "a sea state without its speed",
            body: push(
                base(),
                "/load_cases",
                remove(sea_state_case("storm"), "/speed_knots"),
            ),
            pointers: &["/load_cases/2/speed_knots"],
        },
    ]
}

#[tokio::test]
async fn the_spectral_kinds_are_refused_saying_where_they_are_answered() {
    // Trend probabilities, design waves and the phase sweep on cargo items are part 2 of the
    // spectral method: analyses send the client to the endpoints that answer them.
    let kinds = json!([
        spectral_case("na"),
        sea_state_case("storm"),
        regular_wave_case("swell")
    ]);
    let message = "spectral, sea_state and regular_wave cases are answered by \
        POST /v1/accelerations and POST /v1/motion-statistics";
    let body = set(
        set(boxed(), "/ship/raos", closed_form_raos()),
        "/load_cases",
        kinds,
    );
    let answer = post_json(ANALYSES, &body).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    let expected: Vec<(String, String)> = (0..3)
        .map(|index| (format!("/load_cases/{index}/type"), message.to_owned()))
        .collect();
    assert_eq!(sorted_errors(&answer), expected);
}

#[tokio::test]
async fn every_invalid_request_is_a_422_pointing_at_its_fields() {
    let catalogue = [
        (ANALYSES, analysis_cases()),
        (ACCELERATIONS, acceleration_cases()),
    ];
    let mut failures = Vec::new();
    let mut count = 0;
    for (path, cases) in &catalogue {
        for case in cases {
            count += 1;
            if let Some(failure) = misanswered(path, case).await {
                failures.push(failure);
            }
        }
    }
    assert!(count >= 30, "only {count} cases");
    assert!(
        failures.is_empty(),
        "{} of {count} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[tokio::test]
async fn the_bases_of_the_catalogue_are_valid() {
    for (path, name, body) in [
        (ANALYSES, "boxed", boxed()),
        (ANALYSES, "composite", composite()),
        (ANALYSES, "points", points()),
        (
            ANALYSES,
            "paper ship",
            paper_ship(json!([
                {"id": "A", "type": "motion_case", "factors": {"z": {"heave": 1.0}}},
                {"id": "A_3", "type": "instant"}
            ])),
        ),
        (ANALYSES, "paper example", paper_example()),
        // Just inside the bounds of CSS Annex 13's positions: x/L = 140.03/134 = 1.045 and
        // −6.03/134 = −0.045.
        (ANALYSES, "CSS box at x/L = 1.045", css_box(140.03)),
        (ANALYSES, "CSS box at x/L = −0.045", css_box(-6.03)),
        (ANALYSES, "40 cargo × 25 instants", many(40, 25)),
        (
            ACCELERATIONS,
            "accelerations example",
            example("accelerations.json"),
        ),
    ] {
        let answer = post_json(path, &body).await;
        assert_eq!(answer.status, StatusCode::OK, "{name}: {}", answer.body);
    }
}

// ----------------------------------------------------------------------------------------------
// Transport-level failures
// ----------------------------------------------------------------------------------------------

/// Asserts that `answer` is a problem document of `status` and returns its `detail`.
fn problem_detail(answer: &Answer, status: StatusCode) -> String {
    assert_eq!(answer.status, status, "{}", answer.body);
    assert_eq!(answer.content_type, PROBLEM_JSON);
    assert_eq!(
        answer.body["status"],
        json!(status.as_u16()),
        "{}",
        answer.body
    );
    assert!(answer.body["type"].is_string(), "{}", answer.body);
    assert!(answer.body["title"].is_string(), "{}", answer.body);
    answer.body["detail"]
        .as_str()
        .unwrap_or_else(|| panic!("no detail in {}", answer.body))
        .to_owned()
}

#[tokio::test]
async fn malformed_json_is_a_400_with_line_and_column() {
    let answer = post_raw(ANALYSES, Some("application/json"), r#"{"ship": {,}"#).await;
    let detail = problem_detail(&answer, StatusCode::BAD_REQUEST);
    assert!(
        detail.contains("line 1") && detail.contains("column 11"),
        "{detail}"
    );
    assert!(answer.pointers().is_empty(), "{}", answer.body);
}

#[tokio::test]
async fn malformed_json_on_a_later_line_names_that_line() {
    let body = "{\n  \"ship\": {},\n  \"cargo\": [1 2]\n}";
    let answer = post_raw(ACCELERATIONS, Some("application/json"), body).await;
    let detail = problem_detail(&answer, StatusCode::BAD_REQUEST);
    assert!(
        detail.contains("line 3") && detail.contains("column 15"),
        "{detail}"
    );
}

#[tokio::test]
async fn a_body_without_content_type_is_a_415() {
    let body = serde_json::to_vec(&boxed()).unwrap();
    let answer = post_raw(ANALYSES, None, body).await;
    problem_detail(&answer, StatusCode::UNSUPPORTED_MEDIA_TYPE);
}

#[tokio::test]
async fn a_text_plain_body_is_a_415() {
    let body = serde_json::to_vec(&boxed()).unwrap();
    let answer = post_raw(ANALYSES, Some("text/plain"), body).await;
    let detail = problem_detail(&answer, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    assert!(detail.contains("text/plain"), "{detail}");
}

#[tokio::test]
async fn a_body_over_16_mib_is_a_413() {
    let body = vec![b' '; 17 * 1024 * 1024];
    let answer = post_raw(ANALYSES, Some("application/json"), body).await;
    let detail = problem_detail(&answer, StatusCode::PAYLOAD_TOO_LARGE);
    assert!(detail.contains(&(16 * 1024 * 1024).to_string()), "{detail}");
}

#[tokio::test]
async fn a_declared_content_length_over_the_limit_is_a_413_before_the_body_is_read() {
    let request = axum::http::Request::post(ANALYSES)
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::CONTENT_LENGTH, 17 * 1024 * 1024)
        .body(axum::body::Body::from(vec![b' '; 17 * 1024 * 1024]))
        .unwrap();
    let answer = crate::helpers::send_to(crate::helpers::app(), request).await;
    problem_detail(&answer, StatusCode::PAYLOAD_TOO_LARGE);
}

#[tokio::test]
async fn every_duplicate_id_names_the_first_one() {
    let body = (0..2).fold(boxed(), |body, _| {
        push(
            body,
            "/load_cases",
            json!({"id": "still-water", "type": "instant"}),
        )
    });
    let answer = post_json(ANALYSES, &body).await;
    let messages: Vec<&str> = answer.body["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|error| error["message"].as_str().unwrap())
        .collect();
    assert_eq!(
        messages,
        [
            "duplicates the id of /load_cases/0/id",
            "duplicates the id of /load_cases/0/id"
        ]
    );
}

#[tokio::test]
async fn an_unknown_path_is_a_404() {
    let answer = get("/v1/nothing-here").await;
    problem_detail(&answer, StatusCode::NOT_FOUND);
    let answer = post_json("/v2/analyses", &boxed()).await;
    problem_detail(&answer, StatusCode::NOT_FOUND);
}

#[tokio::test]
async fn get_on_analyses_is_a_405_naming_post() {
    let answer = get(ANALYSES).await;
    problem_detail(&answer, StatusCode::METHOD_NOT_ALLOWED);
    let allow = answer
        .headers
        .get(header::ALLOW)
        .map(|value| value.to_str().unwrap().to_owned())
        .unwrap_or_default();
    assert!(allow.contains("POST"), "Allow: `{allow}`");
}

/// The (pointer, message) pairs of a problem document, sorted.
fn sorted_errors(answer: &Answer) -> Vec<(String, String)> {
    let mut errors: Vec<(String, String)> = answer.body["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|error| {
            (
                error["pointer"].as_str().unwrap().to_owned(),
                error["message"].as_str().unwrap().to_owned(),
            )
        })
        .collect();
    errors.sort();
    errors
}

#[tokio::test]
async fn an_empty_request_names_every_missing_field_at_once_in_plain_words() {
    // `{}` lacks the three required fields of POST /v1/analyses; a text where a number belongs
    // says "must be a number", not serde's "invalid type: string, expected f64".
    let answer = post_json("/v1/analyses", &json!({})).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    let errors = sorted_errors(&answer);
    let required = |pointer: &str| (pointer.to_owned(), "is required".to_owned());
    assert_eq!(
        errors,
        [
            required("/cargo"),
            required("/load_cases"),
            required("/ship")
        ]
    );
    let mut request = paper_example();
    request["cargo"][0]["geometry"]["mass_t"] = json!("heavy");
    request["ship"]["length_pp_m"] = json!(true);
    let answer = post_json("/v1/analyses", &request).await;
    let errors = sorted_errors(&answer);
    assert_eq!(
        errors,
        [
            (
                "/cargo/0/geometry/mass_t".to_owned(),
                "must be a number".to_owned()
            ),
            (
                "/ship/length_pp_m".to_owned(),
                "must be a number or null".to_owned()
            ),
        ]
    );
}

#[tokio::test]
async fn a_huge_error_list_stays_a_small_422_with_its_request_id() {
    // 10 000 items with a negative mass, length and friction: 30 000 field errors of ~70
    // bytes, over 2 MB of problem, which the request-id layer (1 MiB buffer) turned into a
    // bare 500. The first 100 are listed and the other 29 900 counted.
    let mut request = paper_example();
    let mut item = request["cargo"][0].clone();
    item["geometry"]["mass_t"] = json!(-1.0);
    item["geometry"]["length_m"] = json!(-1.0);
    item["friction_coefficient"] = json!(-1.0);
    request["cargo"] = copies(&item, 10_000);
    request["load_cases"] = json!([{"id": "still", "type": "instant"}]);
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    let errors = answer.body["errors"].as_array().unwrap();
    assert_eq!(errors.len(), 100);
    assert!(
        errors[0]["pointer"]
            .as_str()
            .unwrap()
            .starts_with("/cargo/0/")
    );
    assert_eq!(answer.body["omitted_errors"], 29_900);
    assert!(answer.body["request_id"].is_string(), "{}", answer.body);
}

/// A body that sends one byte of `{` every `every`, for ever: each chunk comes well within
/// any per-chunk timeout, the whole never.
struct TrickledBody {
    ticks: tokio::time::Interval,
}

impl axum::body::HttpBody for TrickledBody {
    type Data = axum::body::Bytes;
    type Error = std::convert::Infallible;

    fn poll_frame(
        mut self: std::pin::Pin<&mut Self>,
        context: &mut std::task::Context<'_>,
    ) -> std::task::Poll<Option<Result<http_body::Frame<Self::Data>, Self::Error>>> {
        self.ticks.poll_tick(context).map(|_| {
            Some(Ok(http_body::Frame::data(axum::body::Bytes::from_static(
                b" ",
            ))))
        })
    }
}

#[tokio::test]
async fn a_trickled_body_is_cut_off_with_408_at_the_request_timeout() {
    // A byte every 50 ms against a 300 ms time limit: the limit used to restart with every
    // chunk, so the body was never cut; now the whole body must arrive within it.
    let config = seafast::api::ApiConfig {
        request_timeout: std::time::Duration::from_millis(300),
        ..seafast::api::ApiConfig::default()
    };
    let body = TrickledBody {
        ticks: tokio::time::interval(std::time::Duration::from_millis(50)),
    };
    let request = axum::http::Request::post("/v1/analyses")
        .header(header::CONTENT_TYPE, "application/json")
        .body(axum::body::Body::new(body))
        .unwrap();
    // Bounded here, so that a server that never cuts the body fails the test, not hangs it.
    let answer = tokio::time::timeout(
        std::time::Duration::from_secs(5),
        send_to(seafast::api::router(&config), request),
    )
    .await
    .expect("the trickled body was not cut off within 5 s");
    assert_eq!(
        answer.status,
        StatusCode::REQUEST_TIMEOUT,
        "{}",
        answer.body
    );
    assert_eq!(answer.body["type"], "urn:seafast:problem:body-timed-out");
}

#[tokio::test]
async fn ten_thousand_rule_cases_are_refused_before_any_work() {
    // The amplification attack: 1 cargo item × 10 000 dnv_rules cases of 22 fields each is
    // 220 000 results (~715 MB of answer), past the 100 000 evaluations allowed. It was counted
    // as 10 000 and answered.
    let mut request = paper_example();
    request["cargo"] = json!([request["cargo"][0].clone()]);
    request["load_cases"] = (0..10_000)
        .map(|index| json!({"type": "dnv_rules", "id": format!("d{index}")}))
        .collect();
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    let cap = answer.body["errors"]
        .as_array()
        .unwrap()
        .iter()
        .find(|error| error["pointer"] == "/load_cases")
        .unwrap_or_else(|| panic!("{}", answer.body));
    assert!(
        cap["message"]
            .as_str()
            .unwrap()
            .starts_with("1 cargo items × 220000 results each"),
        "{cap}"
    );
}

/// POSTs `body` to /v1/analyses as JSON with these extra headers.
async fn post_with(headers: &[(&str, &str)], body: Vec<u8>) -> Answer {
    let mut request = axum::http::Request::post("/v1/analyses");
    for (name, value) in headers {
        request = request.header(*name, *value);
    }
    send_to(app(), request.body(axum::body::Body::from(body)).unwrap()).await
}

#[tokio::test]
async fn a_gzipped_body_is_decoded_and_other_codings_are_a_415() {
    use std::io::Write as _;
    // The paper example gzipped: the same 45 results as sent plain. It used to be a 400
    // "malformed JSON" (the compressed bytes were parsed as JSON).
    let plain = serde_json::to_vec(&paper_example()).unwrap();
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    encoder.write_all(&plain).unwrap();
    let gzipped = encoder.finish().unwrap();
    let json = ("content-type", "application/json");
    let answer = post_with(&[json, ("content-encoding", "gzip")], gzipped).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    assert_eq!(answer.body["results"].as_array().unwrap().len(), 45);
    // An unknown coding used to be ignored and the bytes parsed.
    let answer = post_with(&[json, ("content-encoding", "zstd")], plain.clone()).await;
    assert_eq!(answer.status, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    assert_eq!(
        answer.body["type"],
        "urn:seafast:problem:unsupported-content-encoding"
    );
}

#[tokio::test]
async fn a_gzip_bomb_stops_at_the_body_limit() {
    use std::io::Write as _;
    // 20 MiB of spaces compress to ~20 kB; decoded they pass the 16 MiB limit, which counts
    // the decoded bytes: a 413, not 20 MiB read into memory.
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(&vec![b' '; 20 * 1024 * 1024]).unwrap();
    let bomb = encoder.finish().unwrap();
    assert!(bomb.len() < 100_000);
    let answer = post_with(
        &[
            ("content-type", "application/json"),
            ("content-encoding", "gzip"),
        ],
        bomb,
    )
    .await;
    assert_eq!(
        answer.status,
        StatusCode::PAYLOAD_TOO_LARGE,
        "{}",
        answer.body
    );
}

#[tokio::test]
async fn a_body_declared_in_another_charset_is_a_415() {
    let plain = serde_json::to_vec(&paper_example()).unwrap();
    let answer = post_with(
        &[("content-type", "application/json; charset=iso-8859-1")],
        plain.clone(),
    )
    .await;
    assert_eq!(answer.status, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    let answer = post_with(
        &[("content-type", "application/json; charset=\"UTF-8\"")],
        plain,
    )
    .await;
    assert_eq!(answer.status, StatusCode::OK);
}

#[tokio::test]
async fn an_overlong_target_or_oversized_head_is_a_problem_not_an_empty_answer() {
    // hyper answers its own limits (a 64 KiB head, a 65 534-byte target) with empty bodies;
    // below them the service refuses with problems: a target over 8 KiB is a 414, header
    // fields over 32 KiB in all a 431. Just under either limit the request is answered.
    let path = |length: usize| format!("/healthz?{}", "q".repeat(length - "/healthz?".len()));
    let answer = get(&path(8 * 1024 + 1)).await;
    assert_eq!(answer.status, StatusCode::URI_TOO_LONG);
    assert_eq!(answer.body["type"], "urn:seafast:problem:uri-too-long");
    assert_eq!(get(&path(8 * 1024)).await.status, StatusCode::OK);

    // One field of 40 000 bytes: over 32 KiB with its name and separators.
    let request = |value_length: usize| {
        axum::http::Request::get("/healthz")
            .header("x-padding", "p".repeat(value_length))
            .body(axum::body::Body::empty())
            .unwrap()
    };
    let answer = send_to(app(), request(40_000)).await;
    assert_eq!(answer.status, StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE);
    assert_eq!(answer.content_type, "application/problem+json");
    assert_eq!(answer.body["type"], "urn:seafast:problem:headers-too-large");
    assert!(answer.body["request_id"].is_string(), "{}", answer.body);
    assert_eq!(send_to(app(), request(20_000)).await.status, StatusCode::OK);
}

#[tokio::test]
async fn a_decimal_below_double_precision_is_explained_not_called_zero() {
    // `0.` with 10 000 zeros and a 1 is greater than 0, yet reads as 0 in double precision
    // (the smallest positive double is about 4.9e-324): the 422 used to say only "must be
    // greater than 0", which the client's body contradicts.
    let text = serde_json::to_string(&paper_example()).unwrap();
    let tiny = format!("0.{}1", "0".repeat(10_000));
    let first_mass = text.find("\"mass_t\":").unwrap() + "\"mass_t\":".len();
    let end = first_mass + text[first_mass..].find([',', '}']).unwrap();
    let body = format!("{}{tiny}{}", &text[..first_mass], &text[end..]);
    let answer = post_raw(ANALYSES, Some("application/json"), body).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    let message = answer.body["errors"][0]["message"].as_str().unwrap();
    assert_eq!(
        answer.body["errors"][0]["pointer"],
        "/cargo/0/geometry/mass_t"
    );
    assert!(message.contains("reads as 0"), "{message}");
}
