//! From request bytes to wire types, with every failure located by a JSON pointer.
//!
//! A valid body is read straight into the wire types. A failing one is read again, first into a
//! JSON tree (a syntax error is a 400 with its line and column), then into the wire types with
//! `serde_path_to_error` tracking the path (a wrong shape is a 422 at that path). serde buffers
//! internally tagged unions (`geometry`, `load_cases/N`, `ship/raos`, a spectrum, a spreading)
//! and loses the path inside them, so an error there is located again by deserializing the
//! tagged object's variant on its own.

use serde::de::DeserializeOwned;
use serde_json::Value;
use utoipa::ToSchema;

use super::error::{ApiError, FieldError, push_key};
use super::shape;
use super::wire::{
    BoxInput, ClosedFormRaosInput, CompositeInput, Cos2sSpreadingInput, CosNSpreadingInput,
    CssCaseInput, DnvRulesInput, InstantInput, JonswapInput, MotionCaseInput, NoSpreadingInput,
    NobleDentonInput, PiersonMoskowitzInput, PointsInput, RaoTableInput, RegularWaveCaseInput,
    SeaStateCaseInput, SpectralCaseInput,
};

/// Parses a request body into `T`, whose schema in the OpenAPI document lists every shape
/// error of a rejected body at once ([`shape`]).
pub fn parse<T: DeserializeOwned + ToSchema>(body: &[u8]) -> Result<T, ApiError> {
    // The common case, a valid body, is read in one pass; only a failure is read again, into
    // a tree, to say exactly where it is.
    if let Ok(value) = serde_json::from_slice(body) {
        return Ok(value);
    }
    if body.len() > MAX_TREE_BODY_BYTES {
        return Err(streamed_error::<T>(body));
    }
    let tree: Value = serde_json::from_slice(body).map_err(|error| ApiError::MalformedJson {
        message: strip_position(&error),
        line: error.line(),
        column: error.column(),
    })?;
    let shape_errors = shape::errors(&T::name(), &tree);
    if !shape_errors.is_empty() {
        return Err(ApiError::InvalidRequest(shape_errors));
    }
    // The schema is looser than serde somewhere: say what serde says, where it says it.
    deserialize(&tree).map_err(|error| ApiError::InvalidRequest(vec![error]))
}

/// `error` with the errors of zero values explained where the body wrote a number that only
/// reads as 0: a decimal too small for double precision (`0.` and 10 000 zeros and a `1`)
/// becomes 0 as it is read, and "must be greater than 0" alone would contradict what the
/// client sent. Only a rejected request is looked at again, and only one whose body holds
/// such a number at all (one pass over its bytes) and is at most [`MAX_TREE_BODY_BYTES`]:
/// each explained error reads the body again down to its pointer.
pub fn explain_underflow(body: &[u8], error: ApiError) -> ApiError {
    let ApiError::InvalidRequest(mut errors) = error else {
        return error;
    };
    if body.len() > MAX_TREE_BODY_BYTES || !holds_a_number_read_as_zero(body) {
        return ApiError::InvalidRequest(errors);
    }
    for field in errors.iter_mut().take(super::error::MAX_LISTED_ERRORS) {
        if !field.message.starts_with("must be greater than 0") {
            continue;
        }
        let Some(literal) = raw_text_at(body, &field.pointer) else {
            continue;
        };
        if reads_as_zero_but_is_not(literal) {
            let shown: String = literal.chars().take(12).collect();
            field.message = format!(
                "{}: the body's {shown}… ({} characters) is smaller than double precision \
                 holds (about 4.9e-324) and reads as 0",
                field.message,
                literal.len()
            );
        }
    }
    ApiError::InvalidRequest(errors)
}

/// The text of the value at `pointer` in `body`, as written.
fn raw_text_at<'a>(body: &'a [u8], pointer: &str) -> Option<&'a str> {
    use serde_json::value::RawValue;
    let mut raw: &RawValue = serde_json::from_slice(body).ok()?;
    for segment in pointer.split('/').skip(1) {
        let key = segment.replace("~1", "/").replace("~0", "~");
        raw = match key.parse::<usize>() {
            Ok(index) if raw.get().starts_with('[') => {
                let items: Vec<&RawValue> = serde_json::from_str(raw.get()).ok()?;
                *items.get(index)?
            }
            _ => {
                let members: std::collections::HashMap<String, &RawValue> =
                    serde_json::from_str(raw.get()).ok()?;
                *members.get(&key)?
            }
        };
    }
    Some(raw.get())
}

/// Whether any number literal of a JSON text reads as 0 without being 0 (strings skipped).
fn holds_a_number_read_as_zero(body: &[u8]) -> bool {
    let mut index = 0;
    let mut in_string = false;
    while index < body.len() {
        let byte = body[index];
        if in_string {
            match byte {
                b'\\' => index += 1,
                b'"' => in_string = false,
                _ => {}
            }
            index += 1;
        } else if byte == b'"' {
            in_string = true;
            index += 1;
        } else if byte == b'-' || byte.is_ascii_digit() {
            let start = index;
            while index < body.len()
                && matches!(body[index], b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')
            {
                index += 1;
            }
            let literal = std::str::from_utf8(&body[start..index]).unwrap_or_default();
            if reads_as_zero_but_is_not(literal) {
                return true;
            }
        } else {
            index += 1;
        }
    }
    false
}

/// Whether a JSON number literal has a nonzero digit before its exponent and yet reads as 0.
fn reads_as_zero_but_is_not(literal: &str) -> bool {
    let mantissa = literal.split(['e', 'E']).next().unwrap_or_default();
    mantissa.bytes().any(|byte| (b'1'..=b'9').contains(&byte))
        && literal.parse::<f64>().is_ok_and(|value| value == 0.0)
}

/// The largest rejected body read into a JSON tree to find all its errors, in bytes. A tree
/// takes about 17 times its text (a 16 MB invalid body built 280 MB; four at once 1.08 GB),
/// so a larger body is read again as a stream instead, for its first error only.
pub const MAX_TREE_BODY_BYTES: usize = 1024 * 1024;

/// The first error of a rejected body, located while streaming it: no tree is built.
fn streamed_error<T: DeserializeOwned>(body: &[u8]) -> ApiError {
    let mut stream = serde_json::Deserializer::from_slice(body);
    let Err(error) = serde_path_to_error::deserialize::<_, T>(&mut stream) else {
        // The fast path failed and this one did not: nothing to report but that.
        return ApiError::UnreadableBody("the body could not be read twice alike".to_owned());
    };
    let inner = error.inner();
    match inner.classify() {
        serde_json::error::Category::Syntax | serde_json::error::Category::Eof => {
            ApiError::MalformedJson {
                message: strip_position(inner),
                line: inner.line(),
                column: inner.column(),
            }
        }
        _ => ApiError::InvalidRequest(vec![located(
            pointer_of(error.path()),
            strip_position(inner),
        )]),
    }
}

/// serde_json appends " at line L column C" to its messages; the problem states them apart.
fn strip_position(error: &serde_json::Error) -> String {
    let text = error.to_string();
    match text.rfind(" at line ") {
        Some(index) => text[..index].to_owned(),
        None => text,
    }
}

fn deserialize<T: DeserializeOwned>(tree: &Value) -> Result<T, FieldError> {
    serde_path_to_error::deserialize(tree).map_err(|error| {
        let pointer = pointer_of(error.path());
        let message = error.inner().to_string();
        relocate_in_union(tree, &pointer).unwrap_or_else(|| located(pointer, message))
    })
}

/// The JSON pointer text of a serde path.
fn pointer_of(path: &serde_path_to_error::Path) -> String {
    let mut pointer = String::new();
    for segment in path.iter() {
        match segment {
            serde_path_to_error::Segment::Seq { index } => {
                pointer.push('/');
                pointer.push_str(&index.to_string());
            }
            serde_path_to_error::Segment::Map { key } => push_key(&mut pointer, key),
            serde_path_to_error::Segment::Enum { .. } | serde_path_to_error::Segment::Unknown => {}
        }
    }
    pointer
}

/// An error at `pointer`; "unknown field `f`" and "missing field `f`" are moved onto `f`
/// itself, since serde reports them at the enclosing object.
fn located(mut pointer: String, message: String) -> FieldError {
    let named = ["unknown field `", "missing field `"]
        .iter()
        .find_map(|prefix| message.strip_prefix(prefix))
        .and_then(|rest| rest.split('`').next());
    if let Some(field) = named {
        let mut member = String::new();
        push_key(&mut member, field);
        if !pointer.ends_with(&member) {
            pointer.push_str(&member);
        }
    }
    FieldError {
        pointer,
        message: plain_words(&message),
    }
}

/// serde's message in the words of the schema check (`shape`): "is required", "must be a
/// number", "must be one of …"; a message it has no rule for is kept.
fn plain_words(message: &str) -> String {
    if message.starts_with("missing field `") {
        return "is required".to_owned();
    }
    if message.starts_with("unknown field `") {
        return "is not a field of this object".to_owned();
    }
    if let Some(rest) = message.strip_prefix("unknown variant `")
        && let Some((_, expected)) = rest.split_once("expected one of ")
    {
        return format!("must be one of {expected}");
    }
    if message.starts_with("invalid type: ") || message.starts_with("invalid value: ") {
        let expected = message.rsplit(", expected ").next().unwrap_or_default();
        let words = match expected {
            "f64" | "f32" | "a number" => "a number",
            "u8" | "u16" | "u32" | "u64" | "usize" | "i64" => "a whole number",
            "a string" => "a string",
            "a boolean" => "true or false",
            "a sequence" => "a list",
            _ if expected.starts_with("struct ") || expected.starts_with("a map") => "an object",
            _ => return message.to_owned(),
        };
        return format!("must be {words}");
    }
    message.to_owned()
}

/// Locates an error inside a tagged union at `pointer` by deserializing its variant alone.
///
/// A union inside a union's variant (the spectrum of a `load_cases/N` of type `sea_state`) is
/// met while that variant is read alone, so `pointer` is then relative to the variant
/// (`/spectrum`): the spectrum and spreading unions are recognised by their field's name, which
/// no other field of the contract has, wherever they are.
fn relocate_in_union(tree: &Value, pointer: &str) -> Option<FieldError> {
    let segments: Vec<&str> = pointer.split('/').skip(1).collect();
    let tag_name = match segments.as_slice() {
        ["ship", "raos"] => "source",
        _ => "type",
    };
    let object = tree.pointer(pointer)?.as_object()?;
    let tag = object.get(tag_name)?.as_str()?;
    let mut untagged = object.clone();
    untagged.remove(tag_name);
    let variant = Value::Object(untagged);
    let inner = match (segments.as_slice(), tag) {
        (["cargo", _, "geometry"], "box") => deserialize::<BoxInput>(&variant).err(),
        (["cargo", _, "geometry"], "composite") => deserialize::<CompositeInput>(&variant).err(),
        (["cargo", _, "geometry"], "points") => deserialize::<PointsInput>(&variant).err(),
        (["load_cases", _], "motion_case") => deserialize::<MotionCaseInput>(&variant).err(),
        (["load_cases", _], "instant") => deserialize::<InstantInput>(&variant).err(),
        (["load_cases", _], "css_annex13") => deserialize::<CssCaseInput>(&variant).err(),
        (["load_cases", _], "noble_denton") => deserialize::<NobleDentonInput>(&variant).err(),
        (["load_cases", _], "dnv_rules") => deserialize::<DnvRulesInput>(&variant).err(),
        (["load_cases", _], "spectral") => deserialize::<SpectralCaseInput>(&variant).err(),
        (["load_cases", _], "sea_state") => deserialize::<SeaStateCaseInput>(&variant).err(),
        (["load_cases", _], "regular_wave") => deserialize::<RegularWaveCaseInput>(&variant).err(),
        (["ship", "raos"], "table") => deserialize::<RaoTableInput>(&variant).err(),
        (["ship", "raos"], "closed_form") => deserialize::<ClosedFormRaosInput>(&variant).err(),
        ([.., "spectrum"], "pierson_moskowitz") => {
            deserialize::<PiersonMoskowitzInput>(&variant).err()
        }
        ([.., "spectrum"], "jonswap") => deserialize::<JonswapInput>(&variant).err(),
        ([.., "spreading"], "none") => deserialize::<NoSpreadingInput>(&variant).err(),
        ([.., "spreading"], "cos_n") => deserialize::<CosNSpreadingInput>(&variant).err(),
        ([.., "spreading"], "cos_2s") => deserialize::<Cos2sSpreadingInput>(&variant).err(),
        _ => None,
    }?;
    Some(FieldError {
        pointer: format!("{pointer}{}", inner.pointer),
        message: inner.message,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_number_below_double_precision_is_told_apart_from_a_written_zero() {
        use super::{explain_underflow, holds_a_number_read_as_zero, reads_as_zero_but_is_not};
        use crate::api::error::{ApiError, FieldError};
        let tiny = format!("0.{}1", "0".repeat(10_000));
        assert!(reads_as_zero_but_is_not(&tiny));
        assert!(reads_as_zero_but_is_not("1e-400"));
        assert!(!reads_as_zero_but_is_not("0"));
        assert!(!reads_as_zero_but_is_not("-0.0e5"));
        assert!(!reads_as_zero_but_is_not("1e-300"));
        let body = format!(r#"{{"cargo": [{{"mass_t": 0}}, {{"mass_t": {tiny}}}]}}"#);
        assert!(holds_a_number_read_as_zero(body.as_bytes()));
        // Inside a string, with an escaped quote before it, it is text, not a number.
        assert!(!holds_a_number_read_as_zero(
            br#"{"id": "a\" 1e-400", "mass_t": 0}"#
        ));
        let zero = |index: usize| FieldError {
            pointer: format!("/cargo/{index}/mass_t"),
            message: "must be greater than 0".to_owned(),
        };
        let ApiError::InvalidRequest(explained) = explain_underflow(
            body.as_bytes(),
            ApiError::InvalidRequest(vec![zero(0), zero(1)]),
        ) else {
            panic!("still an invalid request");
        };
        // The written 0 keeps its message; the tiny decimal says why it is 0.
        assert_eq!(explained[0].message, "must be greater than 0");
        assert!(
            explained[1].message.starts_with(
                "must be greater than 0: the body's 0.0000000000… (10003 characters) is smaller"
            ),
            "{}",
            explained[1].message
        );
    }

    use serde_json::json;

    use super::*;
    use crate::api::wire::AnalysisRequest;

    fn error_of(body: &str) -> ApiError {
        parse::<AnalysisRequest>(body.as_bytes()).unwrap_err()
    }

    /// The error of serde's own reading, which answers when the schema check finds nothing
    /// (see [`shape`]); these tests pin where it points.
    fn only_field_error(body: &str) -> FieldError {
        let tree: Value = serde_json::from_str(body).unwrap();
        deserialize::<AnalysisRequest>(&tree).unwrap_err()
    }

    const SHIP: &str = r#""ship": {}, "load_cases": [{"id": "a", "type": "instant"}]"#;

    #[test]
    fn syntax_errors_give_line_and_column() {
        match error_of("{\n  \"ship\": {,\n}") {
            ApiError::MalformedJson { line, column, .. } => assert_eq!((line, column), (2, 12)),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_typo_inside_a_box_points_at_the_typo() {
        let body = format!(
            r#"{{{SHIP}, "cargo": [{{"id": "c", "friction_coefficient": 0.3, "geometry": {{"type": "box",
            "mass_kg": 1, "center_m": {{"x": 0, "y": 0, "z": 0}}, "length_m": 1, "breadth_m": 1, "height_m": 1}}}}]}}"#
        );
        let error = only_field_error(&body);
        assert_eq!(error.pointer, "/cargo/0/geometry/mass_kg");
        assert_eq!(error.message, "is not a field of this object");
    }

    #[test]
    fn a_wrong_type_deep_in_a_composite_points_at_the_value() {
        let body = format!(
            r#"{{{SHIP}, "cargo": [{{"id": "c", "friction_coefficient": 0.3, "geometry": {{"type": "composite",
            "parts": [{{"mass_t": "heavy", "center_m": {{"x": 0, "y": 0, "z": 0}}, "length_m": 1, "breadth_m": 1, "height_m": 1}}]}}}}]}}"#
        );
        assert_eq!(
            only_field_error(&body).pointer,
            "/cargo/0/geometry/parts/0/mass_t"
        );
    }

    #[test]
    fn missing_and_unknown_fields_outside_unions() {
        let error = only_field_error(r#"{"ship": {}, "load_cases": []}"#);
        assert_eq!(error.pointer, "/cargo");
        let error =
            only_field_error(r#"{"ship": {"lenght_pp_m": 3}, "cargo": [], "load_cases": []}"#);
        assert_eq!(error.pointer, "/ship/lenght_pp_m");
    }

    #[test]
    fn unknown_fields_with_pointer_characters_are_escaped_once() {
        // RFC 6901: "a/b~c" is written "a~1b~0c".
        let error = only_field_error(r#"{"ship": {"a/b~c": 1}, "cargo": [], "load_cases": []}"#);
        assert_eq!(error.pointer, "/ship/a~1b~0c");
    }

    #[test]
    fn unknown_union_tags_point_at_the_tag() {
        let error = only_field_error(
            r#"{"ship": {}, "cargo": [], "load_cases": [{"id": "a", "type": "wave"}]}"#,
        );
        assert!(
            error.pointer.starts_with("/load_cases/0"),
            "{}",
            error.pointer
        );
        assert!(
            error.message.starts_with("must be one of `motion_case`"),
            "{}",
            error.message
        );
    }

    #[test]
    fn a_large_rejected_body_is_located_without_a_tree() {
        // 8 000 items (over 1 MiB): the streamed reading names the first bad field, outside the
        // unions exactly as the tree would.
        let item = |index: usize, friction: &str| {
            format!(
                r#"{{"id": "c{index}", "friction_coefficient": {friction}, "geometry": {{"type": "box",
                "mass_t": 1, "center_m": {{"x": 0, "y": 0, "z": 0.5}}, "length_m": 1, "breadth_m": 1, "height_m": 1}}}}"#
            )
        };
        let mut items: Vec<String> = (0..8_000).map(|index| item(index, "0.3")).collect();
        items[4_321] = item(4_321, "\"high\"");
        let body = format!(r#"{{{SHIP}, "cargo": [{}]}}"#, items.join(","));
        assert!(body.len() > MAX_TREE_BODY_BYTES);
        match error_of(&body) {
            ApiError::InvalidRequest(errors) => {
                assert_eq!(errors.len(), 1);
                assert_eq!(errors[0].pointer, "/cargo/4321/friction_coefficient");
                // In the schema check's words, not serde's "invalid type: string, expected f64".
                assert_eq!(errors[0].message, "must be a number");
            }
            other => panic!("{other:?}"),
        }
        // A syntax error in a large body keeps its line and column.
        let broken = format!("{}\n,", " ".repeat(MAX_TREE_BODY_BYTES + 1));
        match error_of(&broken) {
            ApiError::MalformedJson { line, column, .. } => assert_eq!((line, column), (2, 1)),
            other => panic!("{other:?}"),
        }
    }

    /// An analysis of one box with `ship` and `load_cases`, as text.
    fn analysis(ship: Value, load_cases: Value) -> String {
        json!({
            "ship": ship, "load_cases": load_cases,
            "cargo": [{"id": "c", "friction_coefficient": 0.3, "geometry": {"type": "box",
                "mass_t": 1, "center_m": {"x": 0, "y": 0, "z": 0.5}, "length_m": 1,
                "breadth_m": 1, "height_m": 1}}],
        })
        .to_string()
    }

    /// A ship with `raos`, in still water.
    fn with_raos(raos: Value) -> String {
        analysis(
            json!({"length_pp_m": 120.0, "raos": raos}),
            json!([{"id": "still", "type": "instant"}]),
        )
    }

    /// A ship without RAOs, with one load case.
    fn with_case(case: Value) -> String {
        analysis(json!({}), json!([case]))
    }

    /// The RAO table the HTTP tests read (every convention of §2.2 declared), its `fields`
    /// replaced or, when null, removed.
    fn table(fields: Value) -> Value {
        let mut table: Value =
            serde_json::from_str(include_str!("../../tests/fixtures/rao-table.json")).unwrap();
        for (field, value) in fields.as_object().unwrap() {
            if value.is_null() {
                table.as_object_mut().unwrap().remove(field);
            } else {
                table[field] = value.clone();
            }
        }
        table
    }

    /// Asserts that both readings of a rejected `body` point at `pointer` alone: serde's own,
    /// relocated inside the unions, and the schema check that answers first.
    fn both_readings_point_at(body: &str, pointer: &str) -> (String, String) {
        let serde_error = only_field_error(body);
        assert_eq!(
            serde_error.pointer, pointer,
            "serde: {}",
            serde_error.message
        );
        let ApiError::InvalidRequest(errors) = error_of(body) else {
            panic!("a 422");
        };
        let pointers: Vec<&str> = errors.iter().map(|error| error.pointer.as_str()).collect();
        assert_eq!(pointers, [pointer], "{errors:?}");
        (serde_error.message, errors[0].message.clone())
    }

    /// Asserts that both readings of a rejected `body` say `message` at `pointer` alone.
    fn both_readings_say(body: &str, pointer: &str, message: &str) {
        let (serde_message, schema_message) = both_readings_point_at(body, pointer);
        assert_eq!(serde_message, message, "serde");
        assert_eq!(schema_message, message, "schema check");
    }

    #[test]
    fn valid_rao_tables_closed_forms_and_spectral_kinds_read() {
        assert!(parse::<AnalysisRequest>(with_raos(table(json!({}))).as_bytes()).is_ok());
        let closed_form = json!({"source": "closed_form", "roll_damping_ratio": 0.1});
        assert!(parse::<AnalysisRequest>(with_raos(closed_form).as_bytes()).is_ok());
        let cases = json!([
            {"id": "na", "type": "spectral", "wave_climate": {"preset": "iacs_rec34_north_atlantic",
                "spectrum": {"type": "jonswap", "gamma": "dnv", "normalisation": "dnv"},
                "spreading": {"type": "cos_2s", "s": 4}}},
            {"id": "storm", "type": "sea_state", "significant_wave_height_m": 8.0,
                "peak_period_s": 12.0, "spectrum": {"type": "pierson_moskowitz"},
                "spreading": {"type": "none"}, "heading_deg": 150.0, "speed_knots": 5.0},
            {"id": "swell", "type": "regular_wave", "amplitude_m": 2.0, "period_s": 12.0,
                "heading_deg": 90.0, "speed_knots": 5.0},
        ]);
        let request = parse::<AnalysisRequest>(analysis(json!({}), cases).as_bytes());
        assert!(request.is_ok(), "{request:?}");
    }

    #[test]
    fn a_table_without_a_convention_points_at_it() {
        let body = with_raos(table(json!({"heading_zero": null})));
        both_readings_say(&body, "/ship/raos/heading_zero", "is required");
    }

    #[test]
    fn an_unknown_convention_word_points_at_its_field() {
        let body = with_raos(table(json!({"phase_sense": "ahead"})));
        let (serde_message, schema_message) =
            both_readings_point_at(&body, "/ship/raos/phase_sense");
        // serde lists two words as "`lead` or `lag`", the schema check as a list.
        assert!(
            serde_message.starts_with("unknown variant `ahead`"),
            "{serde_message}"
        );
        assert_eq!(schema_message, "must be one of `lead`, `lag`");
        // Deep inside the table, and in the closed form, too.
        let mut deep = table(json!({}));
        deep["values"]["surge"]["amplitude"] = json!([["1"]]);
        both_readings_point_at(&with_raos(deep), "/ship/raos/values/surge/amplitude/0/0");
        let closed_form = json!({"source": "closed_form", "roll_damping_ratio": 0.1,
            "cross_checks": "warn"});
        both_readings_point_at(&with_raos(closed_form), "/ship/raos/cross_checks");
    }

    #[test]
    fn an_unknown_rao_source_points_at_the_source() {
        let body = with_raos(json!({"source": "strip_theory"}));
        let (serde_message, schema_message) = both_readings_point_at(&body, "/ship/raos/source");
        assert!(
            serde_message.starts_with("unknown variant `strip_theory`"),
            "{serde_message}"
        );
        assert_eq!(schema_message, "must be one of `table`, `closed_form`");
    }

    #[test]
    fn a_stray_spectrum_parameter_points_at_it_in_a_sea_state() {
        let body = with_case(json!({"id": "s", "type": "sea_state",
            "significant_wave_height_m": 4.0, "peak_period_s": 9.0,
            "spectrum": {"type": "pierson_moskowitz", "gamma": 3}, "heading_deg": 180.0,
            "speed_knots": 10.0}));
        both_readings_say(
            &body,
            "/load_cases/0/spectrum/gamma",
            "is not a field of this object",
        );
    }

    #[test]
    fn errors_in_a_climate_point_into_its_spectrum_and_spreading() {
        let case = |climate: Value| {
            with_case(json!({"id": "lt", "type": "spectral", "wave_climate": climate}))
        };
        let body = case(json!({"preset": "iacs_rec34_north_atlantic",
            "spreading": {"type": "cos_n"}}));
        both_readings_point_at(&body, "/load_cases/0/wave_climate/spreading/n");
        let body = case(json!({"preset": "iacs_rec34_north_atlantic",
            "spectrum": {"type": "jonswap", "gamma": 3.3, "normalisation": "rough"}}));
        both_readings_point_at(&body, "/load_cases/0/wave_climate/spectrum/normalisation");
        let body = case(json!({"preset": "iacs_rec34_north_atlantic",
            "spreading": {"type": "cos_2s", "s": "wide"}}));
        both_readings_point_at(&body, "/load_cases/0/wave_climate/spreading/s");
        let body = case(json!({"preset": "iacs_rec34_north_atlantic",
            "spreading": {"type": "none", "n": 2}}));
        both_readings_point_at(&body, "/load_cases/0/wave_climate/spreading/n");
    }

    #[test]
    fn a_regular_wave_without_its_amplitude_points_at_it() {
        let body = with_case(json!({"id": "rw", "type": "regular_wave",
            "period_s": 12.0, "heading_deg": 90.0, "speed_knots": 5.0}));
        both_readings_say(&body, "/load_cases/0/amplitude_m", "is required");
    }
}
