//! The OpenAPI 3.1 document, generated from the handlers and wire types, with the request
//! examples of `openapi/examples/` attached.

use std::sync::LazyLock;

use serde_json::Value;
use utoipa::OpenApi;

use super::error::{FieldError, Problem};
use super::validate::RequestCaps;
use super::{Calculation, accelerations, analyses, limits, motion_statistics};

#[derive(OpenApi)]
#[openapi(
    info(
        title = "Seafast",
        description = "Direct calculation of the inertial forces, moments and motion trends \
            (sliding, tipping, lifting, twisting) of heavy cargo on ships, after Han et al. (2024). \
            Ship axes: x forward, y to port, z up; units in every field name. \
            Every error is an RFC 9457 problem document (application/problem+json); besides the \
            statuses listed per operation, any path answers 404 when it does not exist, 405 for \
            a method it does not take, and 403 to a browser's CORS preflight from an origin the \
            server does not allow (the detail says how to allow it).",
        license(name = "MIT OR Apache-2.0", identifier = "MIT OR Apache-2.0")
    ),
    components(schemas(Problem, FieldError)),
    tags(
        (name = "analysis", description = "Calculations"),
        (name = "service", description = "Health and API description")
    )
)]
struct ApiDoc;

/// The documented paths, as routed.
pub(super) fn base_paths() -> Vec<String> {
    let (_, api) = super::documented_routes().split_for_parts();
    api.paths.paths.keys().cloned().collect()
}

/// The document's info, shared schemas and tags; the paths come from the routes.
pub(super) fn base() -> utoipa::openapi::OpenApi {
    ApiDoc::openapi()
}

/// The paper's worked case (Han et al. 2024): nine deck positions of a 300 t cargo item on a
/// 21000 TEU ship, two motion cases and still water.
pub const PAPER_EXAMPLE: &str = include_str!("../../openapi/examples/paper-21000teu.json");
/// A CSS Annex 13 assessment of a lashed transformer, side by side with a direct heel case.
pub const CSS_EXAMPLE: &str = include_str!("../../openapi/examples/css-annex13.json");
/// Noble Denton default criteria for a transformer on a small cargo barge.
pub const NOBLE_DENTON_EXAMPLE: &str = include_str!("../../openapi/examples/noble-denton.json");
/// DNV-RU-SHIP dynamic load cases for a reactor on a bulk carrier's hatch.
pub const DNV_EXAMPLE: &str = include_str!("../../openapi/examples/dnv-rules.json");
/// Elastic load sharing: a transformer on timber with chains and web lashings mixed.
pub const ELASTIC_EXAMPLE: &str = include_str!("../../openapi/examples/elastic-securing.json");
/// The inverse questions for a heavier transformer: wave-height limit and chains per side.
pub const LIMITS_EXAMPLE: &str = include_str!("../../openapi/examples/limits.json");
/// A small `/v1/accelerations` request.
pub const ACCELERATIONS_EXAMPLE: &str = include_str!("../../openapi/examples/accelerations.json");
/// The spectral kinds at two deck points: North Atlantic long term, a 3-hour storm, a swell.
pub const SPECTRAL_ACCELERATIONS_EXAMPLE: &str =
    include_str!("../../openapi/examples/spectral-accelerations.json");
/// The 21 000 TEU ship's motion statistics from closed-form RAOs in the IACS North Atlantic.
pub const MOTION_STATISTICS_EXAMPLE: &str =
    include_str!("../../openapi/examples/motion-statistics.json");
/// A 100 m ship's motion statistics from a small supplier RAO table.
pub const MOTION_STATISTICS_TABLE_EXAMPLE: &str =
    include_str!("../../openapi/examples/motion-statistics-table.json");

/// An example request: its name, a one-line summary and its JSON text.
type NamedExample = (&'static str, &'static str, &'static str);

/// Tagged unions are generated as `allOf [variant, {tag}]`, but each variant forbids other
/// properties (`deny_unknown_fields`), which makes the pair unsatisfiable in JSON Schema: no
/// object could carry the tag. Each member is merged into one object schema instead, named as
/// a component of its own, and the union gets a `discriminator` on its tag: `type` for most,
/// `source` for `RaosInput`.
fn merge_tagged_unions(document: &mut Value) {
    let Some(schemas) = document.pointer("/components/schemas").cloned() else {
        return;
    };
    let Some(Value::Object(components)) = document.pointer_mut("/components/schemas") else {
        return;
    };
    let mut variants = Vec::new();
    for (union_name, schema) in components.iter_mut() {
        let mut mapping = serde_json::Map::new();
        let mut union_tag = None;
        let Some(Value::Array(members)) = schema.get_mut("oneOf") else {
            continue;
        };
        for member in members.iter_mut() {
            let Some([variant, tag]) = member
                .get("allOf")
                .and_then(Value::as_array)
                .map(Vec::as_slice)
                .and_then(|parts| <&[Value; 2]>::try_from(parts).ok())
                .cloned()
            else {
                continue;
            };
            let Some(name) = variant
                .get("$ref")
                .and_then(Value::as_str)
                .and_then(|reference| reference.strip_prefix("#/components/schemas/"))
            else {
                continue;
            };
            let Some((tag_name, tag_value)) = tag_of_member(&tag) else {
                continue;
            };
            let Some(mut merged) = schemas.get(name).cloned() else {
                continue;
            };
            // A variant without fields (`PiersonMoskowitzInput {}`) has no `properties` to
            // add the tag to.
            if let (Some(variant), Some(Value::Object(tag_properties))) =
                (merged.as_object_mut(), tag.get("properties"))
                && let Value::Object(properties) = variant
                    .entry("properties")
                    .or_insert_with(|| Value::Object(serde_json::Map::new()))
            {
                properties.extend(tag_properties.clone());
            }
            let required = merged
                .get("required")
                .and_then(Value::as_array)
                .cloned()
                .unwrap_or_default()
                .into_iter()
                .chain(
                    tag.get("required")
                        .and_then(Value::as_array)
                        .cloned()
                        .unwrap_or_default(),
                )
                .collect::<Vec<_>>();
            merged["required"] = Value::Array(required);
            if let Some(description) = member.get("description").cloned() {
                merged["description"] = description;
            }
            union_tag = Some(tag_name);
            let member_name = variant_schema_name(union_name, &tag_value);
            mapping.insert(
                tag_value,
                Value::String(format!("#/components/schemas/{member_name}")),
            );
            *member = serde_json::json!({"$ref": format!("#/components/schemas/{member_name}")});
            variants.push((member_name, merged));
        }
        if let Some(tag_name) = union_tag {
            schema["discriminator"] =
                serde_json::json!({"propertyName": tag_name, "mapping": mapping});
        }
    }
    components.extend(variants);
}

/// The name and value of the tag a union member's `{tag}` schema fixes: its one property, with
/// one value (`{"properties": {"source": {"enum": ["table"]}}}` gives `source` and `table`).
fn tag_of_member(tag: &Value) -> Option<(String, String)> {
    let properties = tag.get("properties")?.as_object()?;
    let [(name, schema)] = <[_; 1]>::try_from(properties.iter().collect::<Vec<_>>()).ok()?;
    match schema.get("enum")?.as_array()?.as_slice() {
        [value] => Some((name.clone(), value.as_str()?.to_owned())),
        _ => None,
    }
}

/// The component name of a tagged union's member: its tag in PascalCase, then the union's name
/// without `Input` (`motion_case` of `LoadCaseInput` is `MotionCaseLoadCase`), so that a
/// generator names the class after what it is rather than its position in the union.
fn variant_schema_name(union_name: &str, tag: &str) -> String {
    let pascal: String = tag
        .split('_')
        .map(|word| {
            let mut letters = word.chars();
            letters
                .next()
                .map(|first| first.to_uppercase().chain(letters).collect::<String>())
                .unwrap_or_default()
        })
        .collect();
    format!("{pascal}{}", union_name.trim_end_matches("Input"))
}

/// utoipa writes the description of an optional `$ref` field inside its `oneOf`, beside the
/// `$ref`, where generators drop it (siblings of `$ref` are ignored by most tools); it is moved
/// up to the property, where every reader looks.
fn hoist_nullable_reference_descriptions(value: &mut Value) {
    match value {
        Value::Object(object) => {
            let hoisted = object
                .get_mut("oneOf")
                .and_then(Value::as_array_mut)
                .and_then(|members| {
                    members.iter_mut().find_map(|member| {
                        let member = member.as_object_mut()?;
                        if member.contains_key("$ref") {
                            member.remove("description")
                        } else {
                            None
                        }
                    })
                });
            if let Some(description) = hoisted {
                object.entry("description").or_insert(description);
            }
            object
                .values_mut()
                .for_each(hoist_nullable_reference_descriptions);
        }
        Value::Array(items) => items
            .iter_mut()
            .for_each(hoist_nullable_reference_descriptions),
        _ => {}
    }
}

/// The OpenAPI document as JSON.
pub fn document() -> Value {
    let (_, api) = super::documented_routes().split_for_parts();
    let mut document = serde_json::to_value(api).unwrap_or(Value::Null);
    merge_tagged_unions(&mut document);
    hoist_nullable_reference_descriptions(&mut document);
    let examples: [(&str, &[NamedExample]); 4] = [
        (
            "/v1/analyses",
            &[
                (
                    "paper",
                    "Han et al. (2024): 21000 TEU ship, nine deck positions",
                    PAPER_EXAMPLE,
                ),
                (
                    "secured_transformer",
                    "CSS Annex 13 with lashings, and a direct heel case",
                    CSS_EXAMPLE,
                ),
                (
                    "transformer_elastic",
                    "What each chain and web lashing carries: elastic load sharing on timber",
                    ELASTIC_EXAMPLE,
                ),
            ],
        ),
        (
            "/v1/limits",
            &[(
                "chains",
                "How many chains per side a 60 t transformer needs",
                LIMITS_EXAMPLE,
            )],
        ),
        (
            "/v1/accelerations",
            &[
                (
                    "points",
                    "Two deck points in a motion case and a heel",
                    ACCELERATIONS_EXAMPLE,
                ),
                (
                    "spectral",
                    "Two deck points: North Atlantic long term, a 3-hour storm, a swell",
                    SPECTRAL_ACCELERATIONS_EXAMPLE,
                ),
            ],
        ),
        (
            "/v1/motion-statistics",
            &[
                (
                    "paper_ship_closed_form",
                    "The 21000 TEU ship from closed-form RAOs, IACS North Atlantic",
                    MOTION_STATISTICS_EXAMPLE,
                ),
                (
                    "supplier_table",
                    "A 100 m ship from a supplier's RAO table at 12 kn",
                    MOTION_STATISTICS_TABLE_EXAMPLE,
                ),
            ],
        ),
    ];
    for (path, named) in examples {
        let content = format!(
            "/paths/{}/post/requestBody/content/application~1json",
            path.replace('/', "~1")
        );
        let values: serde_json::Map<String, Value> = named
            .iter()
            .filter_map(|(name, summary, text)| {
                let value = serde_json::from_str::<Value>(text).ok()?;
                Some((
                    (*name).to_owned(),
                    serde_json::json!({"summary": summary, "value": value}),
                ))
            })
            .collect();
        if let Some(Value::Object(media)) = document.pointer_mut(&content) {
            media.insert("examples".to_owned(), Value::Object(values));
        }
        let answers: serde_json::Map<String, Value> = named
            .iter()
            .filter_map(|(name, summary, text)| {
                Some((
                    (*name).to_owned(),
                    serde_json::json!({"summary": summary, "value": answer(path, text)?}),
                ))
            })
            .collect();
        let answer_content = format!(
            "/paths/{}/post/responses/200/content/application~1json",
            path.replace('/', "~1")
        );
        if let Some(Value::Object(media)) = document.pointer_mut(&answer_content) {
            media.insert("examples".to_owned(), Value::Object(answers));
        }
    }
    document
}

/// The service's own answer to an example request, so that the document's response examples
/// are real answers and the drift test of the committed document fails when they change.
fn answer(path: &str, request: &str) -> Option<Value> {
    let caps = RequestCaps::default();
    let calculation = Calculation::standalone(&caps);
    let body = request.as_bytes();
    match path {
        "/v1/analyses" => {
            serde_json::to_value(analyses::run(body, &calculation).ok()?.response).ok()
        }
        "/v1/accelerations" => {
            serde_json::to_value(accelerations::run(body, &calculation).ok()?).ok()
        }
        "/v1/limits" => serde_json::to_value(limits::run(body, &calculation).ok()?).ok(),
        "/v1/motion-statistics" => {
            serde_json::to_value(motion_statistics::run(body, &calculation).ok()?).ok()
        }
        _ => None,
    }
}

/// The document, built once for the process: served at `/openapi.json`, read by the shape
/// check and the tests. Building it runs the engine on every example.
pub fn shared() -> &'static Value {
    static DOCUMENT: LazyLock<Value> = LazyLock::new(document);
    &DOCUMENT
}

/// The document as the text committed at `openapi/openapi.json`.
pub fn document_text() -> String {
    let mut text = serde_json::to_string_pretty(&document()).unwrap_or_default();
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::*;

    #[test]
    fn a_union_is_merged_on_its_own_tag_and_an_empty_member_gets_its_tag() {
        // As utoipa writes `#[serde(tag = "source")] enum ThingInput { Full(Full), Empty(Empty) }`
        // with `Empty {}` a struct without fields.
        let tagged = |value: &str| {
            json!({"type": "object", "required": ["source"],
                "properties": {"source": {"type": "string", "enum": [value]}}})
        };
        let mut document = json!({"components": {"schemas": {
            "ThingInput": {"oneOf": [
                {"allOf": [{"$ref": "#/components/schemas/Full"}, tagged("full")],
                 "description": "A full thing."},
                {"allOf": [{"$ref": "#/components/schemas/Empty"}, tagged("empty")]},
            ]},
            "Full": {"type": "object", "additionalProperties": false, "required": ["size_m"],
                "properties": {"size_m": {"type": "number"}}},
            "Empty": {"type": "object", "additionalProperties": false},
        }}});
        merge_tagged_unions(&mut document);
        let schemas = &document["components"]["schemas"];
        assert_eq!(
            schemas["ThingInput"],
            json!({
                "oneOf": [{"$ref": "#/components/schemas/FullThing"},
                          {"$ref": "#/components/schemas/EmptyThing"}],
                "discriminator": {"propertyName": "source", "mapping": {
                    "full": "#/components/schemas/FullThing",
                    "empty": "#/components/schemas/EmptyThing"}},
            })
        );
        assert_eq!(
            schemas["FullThing"],
            json!({"type": "object", "additionalProperties": false,
                "required": ["size_m", "source"], "description": "A full thing.",
                "properties": {"size_m": {"type": "number"},
                    "source": {"type": "string", "enum": ["full"]}}})
        );
        assert_eq!(
            schemas["EmptyThing"],
            json!({"type": "object", "additionalProperties": false, "required": ["source"],
                "properties": {"source": {"type": "string", "enum": ["empty"]}}})
        );
    }

    #[test]
    fn a_member_tag_is_one_property_with_one_value() {
        let tag = |properties: Value| tag_of_member(&json!({"properties": properties}));
        assert_eq!(
            tag(json!({"type": {"enum": ["box"]}})),
            Some(("type".to_owned(), "box".to_owned()))
        );
        assert_eq!(tag(json!({"type": {"enum": ["box", "points"]}})), None);
        assert_eq!(
            tag(json!({"type": {"enum": ["box"]}, "source": {"enum": ["table"]}})),
            None
        );
        assert_eq!(tag(json!({"type": {"type": "string"}})), None);
    }
}
