//! The `seafast` binary: `analyze` exit statuses and output, `openapi`.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn seafast(arguments: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_seafast"))
        .args(arguments)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(input) = stdin {
        child.stdin.take().unwrap().write_all(input).unwrap();
    }
    drop(child.stdin.take());
    child.wait_with_output().unwrap()
}

const PAPER: &str = "openapi/examples/paper-21000teu.json";

/// A 1 × 1 × 1 m box of `mass_t` on a level ship at rest.
fn crate_at_rest(mass_t: f64) -> Vec<u8> {
    serde_json::to_vec(
        &serde_json::json!({"ship": {}, "cargo": [{"id": "c", "friction_coefficient": 0.3,
        "geometry": {"type": "box", "mass_t": mass_t, "center_m": {"x": 0, "y": 0, "z": 0.5},
                     "length_m": 1, "breadth_m": 1, "height_m": 1}}],
        "load_cases": [{"id": "still", "type": "instant"}]}),
    )
    .unwrap()
}

#[test]
fn analyze_prints_the_response_of_the_api() {
    let output = seafast(&["analyze", PAPER], None);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let response: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    // 9 positions × 5 fields.
    assert_eq!(response["results"].as_array().unwrap().len(), 45);
}

#[test]
fn fail_on_trend_exits_1_when_a_trend_occurs() {
    // The bow positions slide in the head-sea case (utilisation 1.108, see the API tests).
    let output = seafast(&["analyze", "--fail-on-trend", PAPER], None);
    assert_eq!(output.status.code(), Some(1));
    assert!(!output.stdout.is_empty());
}

#[test]
fn fail_on_trend_exits_0_when_nothing_occurs_and_reads_standard_input() {
    let output = seafast(
        &["analyze", "--fail-on-trend", "-"],
        Some(&crate_at_rest(1.0)),
    );
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn invalid_input_exits_2_with_the_problem_on_standard_error() {
    let output = seafast(&["analyze", "-"], Some(&crate_at_rest(0.0)));
    assert_eq!(output.status.code(), Some(2));
    assert!(output.stdout.is_empty());
    let problem: serde_json::Value = serde_json::from_slice(&output.stderr).unwrap();
    assert_eq!(problem["status"], 422);
    assert_eq!(problem["errors"][0]["pointer"], "/cargo/0/geometry/mass_t");
    let missing = seafast(&["analyze", "no-such-file.json"], None);
    assert_eq!(missing.status.code(), Some(2));
}

#[test]
fn openapi_prints_the_committed_document() {
    let output = seafast(&["openapi"], None);
    assert_eq!(output.status.code(), Some(0));
    let committed = std::fs::read(format!(
        "{}/openapi/openapi.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    assert_eq!(output.stdout, committed);
}
