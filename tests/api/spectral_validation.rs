//! The 422s of the spectral method on `POST /v1/accelerations` (docs/spectral-method.md §2.2–§2.4,
//! §3, §4, §8, §12.1, §12.2, §12.4): every problem of the RAOs, the wave climate and the three
//! spectral kinds of load case, each at its own pointer, all collected in one answer.
//!
//! Only refusals are asserted: a valid request's answer belongs to the calculation. Where a
//! test contrasts a refused table with a good one, it asserts of the good one only that no
//! error points into `ship.raos`, whatever the status.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use serde_json::{Value, json};

use seafast::api::validate::RequestCaps;
use seafast::api::{ApiConfig, router};

use crate::helpers::*;

const ACCELERATIONS: &str = "/v1/accelerations";

/// The frequencies of the tables written here, ω in rad/s: the lowest, 0.2 rad/s, is a wave
/// of 1 541 m, longer than 4 L for the ship of 100 m, so the long-wave check applies
/// (k₁·L = 0.04/9.81·100 = 0.41 ≤ π/2).
const FREQUENCIES: [f64; 5] = [0.2, 0.3, 0.4, 0.5, 0.6];

/// A request for one point on a ship of 100 m with every particular of the closed form, the
/// given `raos` (none when null) and `load_cases`.
fn request(raos: Value, load_cases: Value) -> Value {
    let mut ship = json!({"length_pp_m": 100.0, "breadth_m": 20.0, "draught_m": 6.0,
        "block_coefficient": 0.7, "gm_m": 2.0});
    if !raos.is_null() {
        ship["raos"] = raos;
    }
    json!({"ship": ship,
        "points": [{"id": "hatch", "position_m": {"x": 10.0, "y": 5.0, "z": 8.0}}],
        "load_cases": load_cases})
}

/// The closed form with the North Atlantic preset: valid as far as the RAOs go.
fn closed_form_with(load_cases: Value) -> Value {
    request(closed_form_raos(), load_cases)
}

/// The raft RAO (S2) at canonical heading `beta_deg` and ω, with a yaw of `yaw` (real, rad/m)
/// since the raft's is 0: (re, im) per DOF, lead over the crest, time dependence e^{+iωt}.
fn raft(beta_deg: f64, omega: f64, yaw: f64) -> [(f64, f64); 6] {
    let k = omega * omega / 9.81;
    let (sin, cos) = beta_deg.to_radians().sin_cos();
    [
        (0.0, -cos),
        (0.0, -sin),
        (1.0, 0.0),
        (0.0, -k * sin),
        (0.0, k * cos),
        (yaw, 0.0),
    ]
}

/// A table of the raft RAO in canonical headings (following seas 0, counter-clockwise,
/// degrees) at 5 kn, written as a supplier using lagging phases would write it (the fixture's
/// `lag` and `deg`): amplitude |H| and phase −arg H in degrees. The yaw at each heading is `yaw(β)`. It passes both cross-checks when
/// its yaw obeys the mirror rule (yaw(360° − β) = −yaw(β)).
fn raft_table(headings_deg: &[f64], headings_provided: &str, yaw: impl Fn(f64) -> f64) -> Value {
    let dofs = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
    let mut values = serde_json::Map::new();
    for (index, dof) in dofs.iter().enumerate() {
        let (amplitude, phase): (Vec<Vec<f64>>, Vec<Vec<f64>>) = headings_deg
            .iter()
            .map(|&beta| {
                FREQUENCIES
                    .iter()
                    .map(|&omega| {
                        let (re, im) = raft(beta, omega, yaw(beta))[index];
                        (re.hypot(im), -im.atan2(re).to_degrees())
                    })
                    .unzip()
            })
            .unzip();
        values.insert(
            (*dof).to_owned(),
            json!({"amplitude": amplitude, "phase": phase}),
        );
    }
    // The fixture's conventions, turned canonical in headings and radians for rotations.
    let mut table = rao_table();
    for (key, value) in [
        ("heading_zero", json!("following_seas")),
        (
            "heading_positive_rotation",
            json!("counterclockwise_from_above"),
        ),
        ("headings_provided", json!(headings_provided)),
        ("rotation_unit", json!("rad")),
        ("frequencies", json!(FREQUENCIES)),
        ("headings", json!(headings_deg)),
        ("values", Value::Object(values)),
    ] {
        table[key] = value;
    }
    table
}

/// Every 30° around the circle.
fn full_circle() -> Vec<f64> {
    (0..12).map(|step| f64::from(step) * 30.0).collect()
}

/// The raft table around the full circle with a yaw obeying the mirror rule: it passes both
/// cross-checks.
fn good_table() -> Value {
    raft_table(&full_circle(), "full_circle", |beta: f64| {
        0.001 * beta.to_radians().sin()
    })
}

/// One field error of a problem document.
#[derive(serde::Deserialize)]
struct FieldError {
    pointer: String,
    message: String,
}

/// The errors of an answer as (pointer, message), in the answer's order.
fn errors_of(answer: &Answer) -> Vec<(String, String)> {
    let errors: Vec<FieldError> =
        serde_json::from_value(answer.body["errors"].clone()).unwrap_or_default();
    errors
        .into_iter()
        .map(|error| (error.pointer, error.message))
        .collect()
}

/// What is wrong with the answer to `body`, if anything: it must be a 422 whose errors point
/// at exactly `expected` (as a set: a pointer may carry several errors).
async fn misanswered(name: &str, body: &Value, expected: &[&str]) -> Option<String> {
    let answer = post_json(ACCELERATIONS, body).await;
    let mut actual = answer.pointers();
    actual.sort_unstable();
    actual.dedup();
    let mut expected: Vec<String> = expected
        .iter()
        .map(|pointer| (*pointer).to_owned())
        .collect();
    expected.sort_unstable();
    expected.dedup();
    let wrong_status = answer.status != StatusCode::UNPROCESSABLE_ENTITY;
    (wrong_status || actual != expected).then(|| {
        let messages: Vec<String> = errors_of(&answer)
            .iter()
            .map(|(pointer, message)| format!("{pointer} {message}"))
            .collect();
        format!(
            "`{name}`: status {}, pointers {actual:?} (expected {expected:?}); errors: [{}]",
            answer.status,
            messages.join("; ")
        )
    })
}

/// Every one of `cases` (name, body, pointers) is a 422 at exactly its pointers.
async fn assert_refused(cases: Vec<(String, Value, Vec<String>)>) {
    let mut failures = Vec::new();
    for (name, body, pointers) in &cases {
        let pointers: Vec<&str> = pointers.iter().map(String::as_str).collect();
        failures.extend(misanswered(name, body, &pointers).await);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// One case of [`assert_refused`].
fn case(name: &str, body: Value, pointers: &[&str]) -> (String, Value, Vec<String>) {
    (
        name.to_owned(),
        body,
        pointers
            .iter()
            .map(|pointer| (*pointer).to_owned())
            .collect(),
    )
}

/// The answer to `body`: a 422, whose errors are returned.
async fn refused(body: &Value) -> Vec<(String, String)> {
    let answer = post_json(ACCELERATIONS, body).await;
    assert_eq!(
        answer.status,
        StatusCode::UNPROCESSABLE_ENTITY,
        "{}",
        answer.body
    );
    errors_of(&answer)
}

/// The one message at `pointer` among `errors`.
fn message_at<'a>(errors: &'a [(String, String)], pointer: &str) -> &'a str {
    let at: Vec<&str> = errors
        .iter()
        .filter(|(at, _)| at == pointer)
        .map(|(_, message)| message.as_str())
        .collect();
    assert_eq!(at.len(), 1, "errors at {pointer}: {errors:?}");
    at[0]
}

#[tokio::test]
async fn every_convention_of_a_table_is_required_and_in_its_vocabulary() {
    // §2.2: no convention has a default, and each has a closed vocabulary. A missing field or
    // an unknown word is a 422 at its own pointer (and nowhere else: the body is refused as it
    // is read).
    let table = good_table();
    let with_table = |table: Value| request(table, json!([spectral_case("na")]));
    let words = [
        "heading_zero",
        "heading_positive_rotation",
        "heading_unit",
        "headings_provided",
        "value_format",
        "phase_sense",
        "phase_unit",
        "phase_reference_event",
        "rotation_unit",
        "rotation_per",
        "per",
        "length_unit",
        "frequency_axis",
        "kind",
        "frame",
        "outside_range",
        "cross_checks",
        "positive_directions/surge",
        "positive_directions/sway",
        "positive_directions/heave",
        "positive_directions/roll",
        "positive_directions/pitch",
        "positive_directions/yaw",
    ];
    let numbers_and_points = [
        "heading_of_beam_sea_from_starboard",
        "motion_reference_point_m",
        "phase_origin_m",
        "speed_knots",
        "positive_directions",
        "frequencies",
        "headings",
        "values",
    ];
    let mut cases = Vec::new();
    for field in words {
        let pointer = format!("/ship/raos/{field}");
        cases.push(case(
            &format!("`{field}` as an unknown word"),
            with_table(set(table.clone(), &format!("/{field}"), json!("feet"))),
            &[&pointer],
        ));
        // The phase fields depend on value_format (and cross_checks has its default): each
        // is required where it applies, by the value checks.
        if field != "cross_checks" {
            cases.push(case(
                &format!("`{field}` missing"),
                with_table(remove(table.clone(), &format!("/{field}"))),
                &[&pointer],
            ));
        }
    }
    for field in numbers_and_points {
        let pointer = format!("/ship/raos/{field}");
        cases.push(case(
            &format!("`{field}` missing"),
            with_table(remove(table.clone(), &format!("/{field}"))),
            &[&pointer],
        ));
    }
    assert!(cases.len() >= 50, "{}", cases.len());
    assert_refused(cases).await;
}

#[tokio::test]
async fn the_phase_fields_follow_the_value_format() {
    // amplitude_phase needs phase_sense and phase_unit and refuses time_dependence.
    let table = good_table();
    let with_table = |table: Value| request(table, json!([spectral_case("na")]));
    let errors = refused(&with_table(set(
        remove(table.clone(), "/phase_unit"),
        "/time_dependence",
        json!("exp_minus_i_omega_t"),
    )))
    .await;
    assert_eq!(
        errors,
        [
            (
                "/ship/raos/phase_unit".to_owned(),
                "is required with value_format amplitude_phase (deg or rad)".to_owned()
            ),
            (
                "/ship/raos/time_dependence".to_owned(),
                "does not apply with value_format amplitude_phase: give phase_sense and \
                 phase_unit"
                    .to_owned()
            ),
        ]
    );
    // real_imaginary needs time_dependence, refuses the phase fields, and reads re and im:
    // every DOF's amplitude and phase are refused and its re and im missing.
    let real = set(table, "/value_format", json!("real_imaginary"));
    let mut expected = vec![
        "/ship/raos/time_dependence".to_owned(),
        "/ship/raos/phase_sense".to_owned(),
        "/ship/raos/phase_unit".to_owned(),
    ];
    for dof in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
        for array in ["amplitude", "phase", "re", "im"] {
            expected.push(format!("/ship/raos/values/{dof}/{array}"));
        }
    }
    let pointers: Vec<String> = refused(&with_table(real))
        .await
        .into_iter()
        .map(|(pointer, _)| pointer)
        .collect();
    let sorted = |mut list: Vec<String>| {
        list.sort();
        list
    };
    assert_eq!(sorted(pointers), sorted(expected));
}

#[tokio::test]
async fn a_lag_table_read_as_lead_fails_the_long_wave_check() {
    // T6: read as `lead`, a table written with lagging phases has every raft phase of ±90°
    // reversed: r = H*/H = −1 for surge, sway, roll and pitch (heave, real, still passes), at
    // every heading where they are significant. The mirror rule still holds (σ is real).
    let cases = json!([spectral_case("na")]);
    let as_lead = request(
        set(good_table(), "/phase_sense", json!("lead")),
        cases.clone(),
    );
    let errors = refused(&as_lead).await;
    let mut pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
    pointers.sort_unstable();
    pointers.dedup();
    assert_eq!(
        pointers,
        [
            "/ship/raos/values/pitch",
            "/ship/raos/values/roll",
            "/ship/raos/values/surge",
            "/ship/raos/values/sway",
        ]
    );
    // Head seas (180°): surge and pitch fail, each message naming the DOF's heading, the
    // frequency and the ratio −1.
    let pitch: Vec<&str> = errors
        .iter()
        .filter(|(pointer, _)| pointer == "/ship/raos/values/pitch")
        .map(|(_, message)| message.as_str())
        .collect();
    assert!(
        pitch.iter().any(|message| message.contains("heading 180°")
            && message.contains("frequency 0.2 rad/s")
            && message.contains("-1.000 + 0.000i")),
        "{pitch:?}"
    );
    // 12 headings: surge and pitch where |cos β| ≥ 0.5 (0, 30, 60, 120, 150, 180, 210, 240,
    // 300, 330: 10), sway and roll where |sin β| ≥ 0.5 (30 … 150 and 210 … 330: 10).
    for dof in ["surge", "pitch", "sway", "roll"] {
        let count = errors
            .iter()
            .filter(|(pointer, _)| pointer == &format!("/ship/raos/values/{dof}"))
            .count();
        assert_eq!(count, 10, "{dof}");
    }
    assert!(!errors.iter().any(|(pointer, _)| pointer.ends_with("heave")));
    // Read as written, nothing in the RAOs is refused, whatever the calculation answers.
    let as_written = post_json(ACCELERATIONS, &request(good_table(), cases)).await;
    assert!(
        !as_written
            .pointers()
            .iter()
            .any(|pointer| pointer.starts_with("/ship/raos")),
        "{}",
        as_written.body
    );
}

#[tokio::test]
async fn a_half_table_mirrored_without_the_sign_change_fails_the_mirror_check() {
    // The port half written as a copy of the starboard half: yaw keeps its sign where it must
    // change it. The long-wave check does not look at yaw (its raft value is 0), so only the
    // mirror check catches it: |H(360° − β) − σ·H(β)| = 2·0.001·|sin β| against the largest
    // |H_yaw| of 0.001.
    let copied = raft_table(&full_circle(), "full_circle", |beta: f64| {
        0.001 * beta.to_radians().sin().abs()
    });
    let errors = refused(&request(copied, json!([spectral_case("na")]))).await;
    let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
    // Headings 30, 60, 90, 120, 150 have their mirrors at 330 … 210.
    assert_eq!(pointers, ["/ship/raos/values/yaw"; 5]);
    assert!(
        errors[0].1.contains("mirror check") && errors[0].1.contains("sway, roll and yaw"),
        "{}",
        errors[0].1
    );
}

#[tokio::test]
async fn the_heading_echo_and_half_tables_are_checked() {
    let cases = json!([spectral_case("na")]);
    let starboard: Vec<f64> = (0..7).map(|step| f64::from(step) * 30.0).collect();
    let half = || {
        raft_table(&starboard, "starboard_half", |beta: f64| {
            0.001 * beta.to_radians().sin()
        })
    };
    let without_180 = raft_table(&starboard[..6], "starboard_half", |_| 0.0);
    let mut into_port = starboard.clone();
    into_port[3] = 270.0;
    let port_heading = raft_table(&into_port, "starboard_half", |_| 0.0);
    assert_refused(vec![
        // Following seas, counter-clockwise: waves from starboard travel to port, 90°; 270°
        // is from port.
        case(
            "beam seas from starboard given as 270°",
            request(
                set(
                    good_table(),
                    "/heading_of_beam_sea_from_starboard",
                    json!(270.0),
                ),
                cases.clone(),
            ),
            &["/ship/raos/heading_of_beam_sea_from_starboard"],
        ),
        case(
            "a starboard half without 180°",
            request(without_180, cases.clone()),
            &["/ship/raos/headings"],
        ),
        case(
            "a starboard half with a heading of 270°",
            request(port_heading, cases.clone()),
            &["/ship/raos/headings/3"],
        ),
        case(
            "a half table off the centre line",
            request(
                set(half(), "/motion_reference_point_m/y", json!(1.0)),
                cases.clone(),
            ),
            &["/ship/raos/motion_reference_point_m"],
        ),
        case(
            "a full circle every 45°",
            request(
                raft_table(
                    &(0..8)
                        .map(|step| f64::from(step) * 45.0)
                        .collect::<Vec<_>>(),
                    "full_circle",
                    |_| 0.0,
                ),
                cases.clone(),
            ),
            &["/ship/raos/headings"],
        ),
    ])
    .await;
    // A half table needs both ends: the message names the missing one.
    let errors = refused(&request(
        raft_table(&starboard[1..], "starboard_half", |_| 0.0),
        cases,
    ))
    .await;
    assert!(
        errors
            .iter()
            .any(|(pointer, message)| pointer == "/ship/raos/headings"
                && message.contains("maps to 0°")),
        "{errors:?}"
    );
}

#[tokio::test]
async fn shape_errors_point_deep_into_the_table() {
    let cases = json!([spectral_case("na")]);
    let table = good_table;
    let short_rows = {
        let mut short = table();
        short["frequencies"] = json!([0.2, 0.3, 0.4, 0.5]);
        for dof in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
            for array in ["amplitude", "phase"] {
                for row in short["values"][dof][array].as_array_mut().unwrap() {
                    row.as_array_mut().unwrap().pop();
                }
            }
        }
        short
    };
    let extra_row = {
        let mut extra = table();
        let rows = extra["values"]["pitch"]["amplitude"]
            .as_array_mut()
            .unwrap();
        rows.push(rows[0].clone());
        extra
    };
    let short_row = {
        let mut short = table();
        short["values"]["heave"]["phase"][2]
            .as_array_mut()
            .unwrap()
            .pop();
        short
    };
    assert_refused(vec![
        case(
            "a negative roll amplitude",
            request(
                set(table(), "/values/roll/amplitude/3/4", json!(-1.0)),
                cases.clone(),
            ),
            &["/ship/raos/values/roll/amplitude/3/4"],
        ),
        case(
            "a heave phase row one value short",
            request(short_row, cases.clone()),
            &["/ship/raos/values/heave/phase/2"],
        ),
        case(
            "a pitch amplitude row too many",
            request(extra_row, cases.clone()),
            &["/ship/raos/values/pitch/amplitude"],
        ),
        case(
            "four frequencies",
            request(short_rows, cases.clone()),
            &["/ship/raos/frequencies"],
        ),
        case(
            "a repeated frequency",
            request(set(table(), "/frequencies/2", json!(0.3)), cases.clone()),
            &["/ship/raos/frequencies/2"],
        ),
        case(
            "a negative frequency",
            request(set(table(), "/frequencies/0", json!(-0.2)), cases.clone()),
            &["/ship/raos/frequencies/0"],
        ),
        case(
            "a heading of 1000°",
            request(set(table(), "/headings/4", json!(1000.0)), cases.clone()),
            &["/ship/raos/headings/4"],
        ),
        case(
            "a table speed of 45 kn",
            request(set(table(), "/speed_knots", json!(45.0)), cases.clone()),
            &["/ship/raos/speed_knots"],
        ),
        case(
            "a phase origin 20 km away",
            request(
                set(table(), "/phase_origin_m/x", json!(2.0e4)),
                cases.clone(),
            ),
            &["/ship/raos/phase_origin_m/x"],
        ),
        // At 20 kn in following seas, ω_e = ω − ω²U/g is 0.0034 rad/s at ω = 0.95 rad/s: a
        // velocity there cannot be divided by iω_e.
        case(
            "a velocity table through zero encounter frequency",
            request(
                set(
                    set(
                        set(table(), "/kind", json!("velocity")),
                        "/speed_knots",
                        json!(20.0),
                    ),
                    "/frequencies",
                    json!([0.2, 0.4, 0.6, 0.8, 0.95]),
                ),
                json!([set(
                    spectral_case("na"),
                    "/wave_climate/speed_knots",
                    json!(20.0)
                )]),
            ),
            &["/ship/raos/kind"],
        ),
    ])
    .await;
}

#[tokio::test]
async fn the_ship_gives_what_the_raos_need() {
    let spectral = json!([spectral_case("na")]);
    let bare = |raos: Value| {
        json!({"ship": {"raos": raos},
            "points": [{"id": "hatch", "position_m": {"x": 0.0, "y": 0.0, "z": 0.0}}],
            "load_cases": spectral.clone()})
    };
    assert_refused(vec![
        case(
            "a spectral kind without ship.raos",
            request(
                Value::Null,
                json!([spectral_case("na"), sea_state_case("storm")]),
            ),
            &["/ship/raos"],
        ),
        case(
            "a table without the ship's length",
            bare(good_table()),
            &["/ship/length_pp_m"],
        ),
        case(
            "the closed form without particulars or GM",
            bare(closed_form_raos()),
            &[
                "/ship/length_pp_m",
                "/ship/breadth_m",
                "/ship/draught_m",
                "/ship/block_coefficient",
                "/ship/raos/roll_period_s",
            ],
        ),
        case(
            "the closed form of a ship 600 m long, deeper than broad",
            set(
                set(
                    closed_form_with(spectral.clone()),
                    "/ship/length_pp_m",
                    json!(600.0),
                ),
                "/ship/draught_m",
                json!(25.0),
            ),
            &["/ship/length_pp_m", "/ship/draught_m"],
        ),
        case(
            "a roll damping ratio of 0.6 and a roll period of 70 s",
            request(
                json!({"source": "closed_form", "roll_damping_ratio": 0.6, "roll_period_s": 70}),
                spectral.clone(),
            ),
            &["/ship/raos/roll_damping_ratio", "/ship/raos/roll_period_s"],
        ),
    ])
    .await;
    let errors = refused(&bare(closed_form_raos())).await;
    assert!(
        message_at(&errors, "/ship/raos/roll_period_s").contains("ship.gm_m"),
        "{errors:?}"
    );
}

#[tokio::test]
async fn climate_errors_point_into_the_climate() {
    let climate = |climate: Value| {
        closed_form_with(json!([{"id": "lt", "type": "spectral", "wave_climate": climate}]))
    };
    let preset = || json!({"preset": "iacs_rec34_north_atlantic"});
    let scatter = || {
        json!({"scatter": {"period_parameter": "tz", "hs_m": [1.0, 3.0, 5.0],
                "period_s": [5.0, 7.0, 9.0, 11.0],
                "occurrences": [[1.0, 2.0, 1.0, 0.0], [0.0, 3.0, 4.0, 1.0], [0.0, 1.0, 2.0, 1.0]]},
            "spectrum": {"type": "pierson_moskowitz"}, "spreading": {"type": "cos_n", "n": 2},
            "main_headings": {"equally_spaced": 4}, "speed_knots": 10.0})
    };
    let jonswap_dnv = json!({"type": "jonswap", "gamma": "dnv", "normalisation": "dnv"});
    let p = |rest: &str| format!("/load_cases/0/wave_climate{rest}");
    let owned = [
        p(""),
        p("/water_depth_m"),
        p("/scatter/occurrences/2/3"),
        p("/scatter/hs_m/1"),
        p("/scatter/occurrences"),
        p("/main_headings/1/probability"),
        p("/main_headings"),
        p("/main_headings/0/heading_deg"),
        p("/spectrum/gamma"),
        p("/spreading/n"),
        p("/spreading/s"),
        p("/spreading_step_deg"),
        p("/speed_knots"),
        p("/spectrum"),
        p("/spreading"),
    ];
    let [
        whole,
        depth,
        occurrence,
        height,
        occurrences,
        probability,
        headings,
        heading,
        gamma,
        n,
        s,
        step,
        speed,
        spectrum,
        spreading,
    ] = owned.each_ref().map(String::as_str);
    assert_refused(vec![
        case(
            "a water depth",
            climate(set(preset(), "/water_depth_m", json!(50.0))),
            &[depth],
        ),
        case(
            "a preset and a scatter",
            climate(set(
                scatter(),
                "/preset",
                json!("iacs_rec34_north_atlantic"),
            )),
            &[whole],
        ),
        case(
            "neither preset nor scatter",
            climate(json!({"speed_knots": 5.0})),
            &[whole],
        ),
        case(
            "a negative occurrence",
            climate(set(scatter(), "/scatter/occurrences/2/3", json!(-1.0))),
            &[occurrence],
        ),
        case(
            "Hs classes not increasing, and a row too few",
            climate(set(
                set(scatter(), "/scatter/hs_m/1", json!(0.5)),
                "/scatter/occurrences",
                json!([[1.0, 2.0, 1.0, 0.0], [0.0, 3.0, 4.0, 1.0]]),
            )),
            &[height, occurrences],
        ),
        case(
            "main headings of probabilities 0.5 and 1.5",
            climate(set(
                preset(),
                "/main_headings",
                json!([{"heading_deg": 0.0, "probability": 0.5},
                       {"heading_deg": 180.0, "probability": 1.5}]),
            )),
            &[probability],
        ),
        case(
            "main headings summing to 1.1",
            climate(set(
                preset(),
                "/main_headings",
                json!([{"heading_deg": 0.0, "probability": 0.5},
                       {"heading_deg": 90.0, "probability": 0.6}]),
            )),
            &[headings],
        ),
        case(
            "a main heading off the 10° step",
            climate(set(
                preset(),
                "/main_headings",
                json!([{"heading_deg": 15.0, "probability": 1.0}]),
            )),
            &[heading],
        ),
        case(
            "7 equally spaced headings on a 10° step",
            climate(set(
                preset(),
                "/main_headings",
                json!({"equally_spaced": 7}),
            )),
            &[headings],
        ),
        case(
            "gamma dnv with the preset's Tz",
            climate(set(preset(), "/spectrum", jonswap_dnv.clone())),
            &[gamma],
        ),
        case(
            "gamma dnv with a Tz scatter",
            climate(set(scatter(), "/spectrum", jonswap_dnv)),
            &[gamma],
        ),
        case(
            "gamma 12",
            climate(set(
                preset(),
                "/spectrum",
                json!({"type": "jonswap", "gamma": 12, "normalisation": "exact"}),
            )),
            &[gamma],
        ),
        case(
            "cos_n with n = 60",
            climate(set(
                preset(),
                "/spreading",
                json!({"type": "cos_n", "n": 60}),
            )),
            &[n],
        ),
        case(
            "cos_2s with s = 0.5",
            climate(set(
                preset(),
                "/spreading",
                json!({"type": "cos_2s", "s": 0.5}),
            )),
            &[s],
        ),
        case(
            "a spreading step of 7°",
            climate(set(preset(), "/spreading_step_deg", json!(7.0))),
            &[step],
        ),
        case(
            "a speed of 41 kn",
            climate(set(preset(), "/speed_knots", json!(41.0))),
            &[speed],
        ),
        case(
            "a scatter without its spectrum, spreading, headings and speed",
            climate(json!({"scatter": scatter()["scatter"]})),
            &[spectrum, spreading, headings, speed],
        ),
    ])
    .await;
    let errors = refused(&climate(set(preset(), "/water_depth_m", json!(50.0)))).await;
    assert_eq!(
        message_at(&errors, depth),
        "finite water depth is not supported: give none (deep water)"
    );
}

#[tokio::test]
async fn every_case_sails_at_the_tables_speed() {
    // The table holds at 5 kn (warn: only the speeds are asserted).
    let table = || set(good_table(), "/cross_checks", json!("warn"));
    let at_22 = set(table(), "/speed_knots", json!(22.0));
    let cases = json!([
        set(
            spectral_case("lt"),
            "/wave_climate/speed_knots",
            json!(12.0)
        ),
        set(sea_state_case("storm"), "/speed_knots", json!(7.0)),
        set(regular_wave_case("swell"), "/speed_knots", json!(0.0)),
        spectral_case("default"),
    ]);
    let errors = refused(&request(table(), cases.clone())).await;
    let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
    assert_eq!(
        pointers,
        [
            "/load_cases/0/wave_climate/speed_knots",
            "/load_cases/1/speed_knots",
            "/load_cases/2/speed_knots",
        ]
    );
    assert_eq!(
        errors[0].1,
        "is 12 kn, but the RAO table holds at 5 kn (ship.raos.speed_knots): a case using a \
         table must sail at the table's speed"
    );
    // The preset's 5 kn against a table at 22 kn: at the climate, naming both.
    let errors = refused(&request(at_22, json!([spectral_case("default")]))).await;
    let message = message_at(&errors, "/load_cases/0/wave_climate");
    assert!(
        message.contains("5 kn") && message.contains("22 kn"),
        "{message}"
    );
}

#[tokio::test]
async fn a_level_is_a_probability_or_a_return_period_counted_in_cycles() {
    let long_term = |fields: Value| {
        let mut case = spectral_case("lt");
        for (key, value) in fields.as_object().unwrap() {
            case[key] = value.clone();
        }
        closed_form_with(json!([case]))
    };
    assert_refused(vec![
        case(
            "q and a return period",
            long_term(json!({"exceedance_probability_per_cycle": 1e-8,
                "return_period_years": 20})),
            &["/load_cases/0/return_period_years"],
        ),
        case(
            "a return period with time weighting",
            long_term(json!({"return_period_years": 20, "weighting": "time"})),
            &["/load_cases/0/return_period_years"],
        ),
        case(
            "q of 0.5",
            long_term(json!({"exceedance_probability_per_cycle": 0.5})),
            &["/load_cases/0/exceedance_probability_per_cycle"],
        ),
        case(
            "a return period of 20 000 years",
            long_term(json!({"return_period_years": 20000})),
            &["/load_cases/0/return_period_years"],
        ),
    ])
    .await;
    let errors = refused(&long_term(
        json!({"return_period_years": 20, "weighting": "time"}),
    ))
    .await;
    assert!(
        message_at(&errors, "/load_cases/0/return_period_years").contains("weighting cycles"),
        "{errors:?}"
    );
}

#[tokio::test]
async fn the_fields_of_cargo_items_are_refused_here() {
    // Outputs other than motion_statistics, trends, the design life and the direction and
    // phase steps apply to cargo items, which POST /v1/accelerations has none of.
    let body = closed_form_with(json!([
        set(
            set(
                set(
                    spectral_case("lt"),
                    "/outputs",
                    json!([
                        "motion_statistics",
                        "trend_probabilities",
                        "motion_statistics"
                    ]),
                ),
                "/trends",
                json!(["slide_port"]),
            ),
            "/design_life_years",
            json!(25),
        ),
        set(
            sea_state_case("storm"),
            "/horizontal_direction_step_deg",
            json!(15),
        ),
        set(regular_wave_case("swell"), "/phase_step_deg", json!(10)),
        set(spectral_case("none"), "/outputs", json!([])),
    ]));
    let errors = refused(&body).await;
    let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
    assert_eq!(
        pointers,
        [
            "/load_cases/0/design_life_years",
            "/load_cases/0/trends",
            "/load_cases/0/outputs/1",
            "/load_cases/0/outputs/2",
            "/load_cases/1/horizontal_direction_step_deg",
            "/load_cases/2/phase_step_deg",
            "/load_cases/3/outputs",
        ]
    );
    for pointer in [
        "/load_cases/0/trends",
        "/load_cases/1/horizontal_direction_step_deg",
        "/load_cases/2/phase_step_deg",
    ] {
        assert_eq!(
            message_at(&errors, pointer),
            "applies to cargo items in POST /v1/analyses"
        );
    }
    assert_eq!(
        message_at(&errors, "/load_cases/0/outputs/2"),
        "`motion_statistics` is asked for twice"
    );
}

#[tokio::test]
async fn sea_states_and_regular_waves_keep_their_ranges() {
    let with = |case: Value| closed_form_with(json!([case]));
    assert_refused(vec![
        case(
            "both periods",
            with(set(sea_state_case("s"), "/peak_period_s", json!(12.0))),
            &["/load_cases/0/peak_period_s"],
        ),
        case(
            "no period",
            with(remove(sea_state_case("s"), "/zero_upcrossing_period_s")),
            &["/load_cases/0"],
        ),
        case(
            "Hs 31 m, a heading of 360°, 2000 h",
            with(set(
                set(
                    set(
                        sea_state_case("s"),
                        "/significant_wave_height_m",
                        json!(31.0),
                    ),
                    "/heading_deg",
                    json!(360.0),
                ),
                "/duration_h",
                json!(2000.0),
            )),
            &[
                "/load_cases/0/significant_wave_height_m",
                "/load_cases/0/heading_deg",
                "/load_cases/0/duration_h",
            ],
        ),
        case(
            "gamma dnv with a Tz",
            with(set(
                sea_state_case("s"),
                "/spectrum",
                json!({"type": "jonswap", "gamma": "dnv", "normalisation": "exact"}),
            )),
            &["/load_cases/0/spectrum/gamma"],
        ),
        case(
            "a spreading step of 25°",
            with(set(sea_state_case("s"), "/spreading_step_deg", json!(25.0))),
            &["/load_cases/0/spreading_step_deg"],
        ),
        case(
            "a wave of period 0.5 s and amplitude 0, at 50 kn",
            with(set(
                set(
                    set(regular_wave_case("w"), "/period_s", json!(0.5)),
                    "/amplitude_m",
                    json!(0.0),
                ),
                "/speed_knots",
                json!(50.0),
            )),
            &[
                "/load_cases/0/amplitude_m",
                "/load_cases/0/period_s",
                "/load_cases/0/speed_knots",
            ],
        ),
    ])
    .await;
    // T = 4 s: λ = g·T²/(2π) = 24.98 m; a = 2 m gives 2a/λ = 0.1601, steeper than 1/7.
    let steep = with(set(regular_wave_case("w"), "/period_s", json!(4.0)));
    let errors = refused(&steep).await;
    let message = message_at(&errors, "/load_cases/0");
    assert!(
        message.contains("0.1601") && message.contains("1/7"),
        "{message}"
    );
}

/// The answer of a router with `limits` to `body`.
async fn post_with(limits: RequestCaps, body: &Value) -> Answer {
    let app = router(&ApiConfig {
        limits,
        ..ApiConfig::default()
    });
    let request = Request::post(ACCELERATIONS)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(serde_json::to_vec(body).unwrap()))
        .unwrap();
    send_to(app, request).await
}

#[tokio::test]
async fn the_cell_responses_and_the_evaluations_are_capped_before_any_work() {
    // The preset: 197 sea states × 12 headings = 2 364 cells, × 3 components of one point =
    // 7 092 cell responses.
    let body = closed_form_with(json!([spectral_case("na")]));
    let answer = post_with(
        RequestCaps {
            max_spectral_cell_responses: 7_091,
            ..RequestCaps::default()
        },
        &body,
    )
    .await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(
        errors_of(&answer),
        [(
            "/load_cases".to_owned(),
            "2364 cells (sea states × main headings) × 3 responses (1 points × 3 \
             specific-force components) = 7092 cell responses; at most 7091 are allowed"
                .to_owned()
        )]
    );
    // Each spectral-kind case is one evaluation per point.
    let three = closed_form_with(json!([
        spectral_case("na"),
        sea_state_case("storm"),
        regular_wave_case("swell")
    ]));
    let answer = post_with(
        RequestCaps {
            max_evaluations: 2,
            ..RequestCaps::default()
        },
        &three,
    )
    .await;
    assert_eq!(
        errors_of(&answer),
        [(
            "/load_cases".to_owned(),
            "1 points × 3 results each (fields and spectral cases of the load cases) = 3 \
             evaluations; at most 2 are allowed"
                .to_owned()
        )]
    );
}

#[tokio::test]
async fn a_climate_is_bounded_in_cells_and_shapes_whatever_the_caps() {
    // The memory of a case is its cells' moment matrices (672 B each) and its time the shapes
    // summed at every heading: a scatter of 15 × 10 classes at 360 main headings (1° steps)
    // is 150 × 360 = 54 000 cells, more than 50 000; one of 201 period classes is 201 shapes,
    // more than 200. Both are refused before anything is built, at the climate.
    let scatter = |heights: usize, periods: usize| {
        json!({"period_parameter": "tz",
            "hs_m": (1..=heights).map(|h| h as f64).collect::<Vec<_>>(),
            "period_s": (1..=periods).map(|t| 3.0 + 0.05 * t as f64).collect::<Vec<_>>(),
            "occurrences": vec![vec![1.0; periods]; heights]})
    };
    let climate = |scatter: Value, headings: u32| {
        json!({"id": "big", "type": "spectral", "wave_climate": {"scatter": scatter,
            "spectrum": {"type": "pierson_moskowitz"}, "spreading": {"type": "none"},
            "spreading_step_deg": 1.0, "main_headings": {"equally_spaced": headings},
            "speed_knots": 5.0}})
    };
    let many_cells = closed_form_with(json!([climate(scatter(15, 10), 360)]));
    let errors = refused(&many_cells).await;
    assert_eq!(
        message_at(&errors, "/load_cases/0/wave_climate"),
        "54000 cells (sea states × main headings); at most 50000 in one climate"
    );
    let many_shapes = closed_form_with(json!([climate(scatter(1, 201), 4)]));
    let errors = refused(&many_shapes).await;
    assert_eq!(
        message_at(&errors, "/load_cases/0/wave_climate/scatter"),
        "201 spectral shapes (period classes, or sea states with γ \"dnv\"); at most 200 in \
         one climate"
    );
}

#[tokio::test]
async fn every_problem_is_reported_in_one_answer() {
    // A table read as lead, a climate with a water depth, a sea state with both periods and a
    // regular wave at the wrong speed: all in one problem document.
    let body = request(
        set(good_table(), "/phase_sense", json!("lead")),
        json!([
            set(
                spectral_case("lt"),
                "/wave_climate/water_depth_m",
                json!(30.0)
            ),
            set(sea_state_case("storm"), "/peak_period_s", json!(12.0)),
            set(regular_wave_case("swell"), "/speed_knots", json!(6.0)),
        ]),
    );
    let pointers = refused(&body).await;
    for expected in [
        "/ship/raos/values/pitch",
        "/load_cases/0/wave_climate/water_depth_m",
        "/load_cases/1/peak_period_s",
        "/load_cases/2/speed_knots",
    ] {
        assert!(
            pointers.iter().any(|(pointer, _)| pointer == expected),
            "{expected}: {pointers:?}"
        );
    }
}
