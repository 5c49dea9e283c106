//! Every shape error of a request at once, in plain words.
//!
//! serde stops at the first field it cannot read and says so in its own words (`missing field
//! `ship``, `invalid type: string, expected f64`). A body it rejects is therefore checked again
//! against the request's schema in the OpenAPI document, which lists every missing, unknown and
//! mistyped field, each at its JSON pointer, in the words a person uses (`is required`, `must
//! be a number`). Only a rejected body pays for this; a valid one never reaches it.
//!
//! The document writes a tagged union (`geometry`, `load_cases/N`, `ship/raos`) as a `oneOf`,
//! which a validator can only reject as a whole ("not valid under any of the schemas"). For
//! this check each union becomes one `if <tag> = value then member` per member, so the errors
//! inside the member its tag (`type`, or `source` for `ship.raos`) names are reported field by
//! field.

use std::collections::HashMap;
use std::sync::{Arc, LazyLock, Mutex};

use jsonschema::error::{TypeKind, ValidationErrorKind};
use jsonschema::{JsonType, Validator};
use serde_json::{Value, json};

use super::error::{FieldError, push_key};

/// The shape errors of `tree` against the document's component schema `schema` (empty when it
/// conforms, or when the schema cannot be compiled), in document order.
pub fn errors(schema: &str, tree: &Value) -> Vec<FieldError> {
    // Compiled once per schema; the lock is held only to find it, not while validating.
    static VALIDATORS: LazyLock<Mutex<HashMap<String, Option<Arc<Validator>>>>> =
        LazyLock::new(Mutex::default);
    let validator = VALIDATORS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
        .entry(schema.to_owned())
        .or_insert_with(|| compile(schema).map(Arc::new))
        .clone();
    let Some(validator) = validator else {
        return Vec::new();
    };
    validator.iter_errors(tree).flat_map(field_errors).collect()
}

/// The validator of one component schema, with the document's unions made checkable.
fn compile(schema: &str) -> Option<Validator> {
    let mut components = super::openapi::shared()["components"].clone();
    let schemas = components["schemas"].clone();
    tagged_unions_as_conditions(&mut components, &schemas);
    let root = json!({
        "$ref": format!("#/components/schemas/{schema}"),
        "components": components,
    });
    jsonschema::validator_for(&root).ok()
}

/// Rewrites every `oneOf` whose members each fix its tag (the `discriminator`'s property, else
/// `type`) to one value into an enum of that tag and one `if`/`then` per member, and every
/// nullable reference (`oneOf` of a schema and `null`) into "if not null, then the schema".
fn tagged_unions_as_conditions(value: &mut Value, schemas: &Value) {
    if let Value::Object(object) = value {
        let tag_name = object
            .get("discriminator")
            .and_then(|discriminator| discriminator.get("propertyName"))
            .and_then(Value::as_str)
            .unwrap_or("type")
            .to_owned();
        if let Some(schema) = nullable_schema(object.get("oneOf")) {
            let condition = json!({"if": {"not": {"type": "null"}}, "then": schema});
            object.remove("oneOf");
            object.insert("allOf".to_owned(), json!([condition]));
        } else if let Some(Value::Array(members)) = object.get("oneOf")
            && let Some(tags) = members
                .iter()
                .map(|member| tag_of(member, &tag_name, schemas))
                .collect::<Option<Vec<_>>>()
        {
            let conditions: Vec<Value> = members
                .iter()
                .zip(&tags)
                .map(|(member, tag)| {
                    json!({
                        "if": {
                            "type": "object",
                            "properties": {&tag_name: {"const": tag}},
                            "required": [&tag_name],
                        },
                        "then": member,
                    })
                })
                .collect();
            object.remove("oneOf");
            object.insert("type".to_owned(), json!("object"));
            object.insert("required".to_owned(), json!([&tag_name]));
            object.insert(
                "properties".to_owned(),
                json!({&tag_name: {"type": "string", "enum": tags}}),
            );
            object.insert("allOf".to_owned(), Value::Array(conditions));
            object.remove("discriminator");
        }
        object
            .values_mut()
            .for_each(|child| tagged_unions_as_conditions(child, schemas));
    } else if let Value::Array(items) = value {
        items
            .iter_mut()
            .for_each(|child| tagged_unions_as_conditions(child, schemas));
    }
}

/// `X` of a `oneOf` of `X` and `{"type": "null"}`, in either order.
fn nullable_schema(one_of: Option<&Value>) -> Option<Value> {
    let null = json!({"type": "null"});
    match one_of?.as_array()?.as_slice() {
        [first, second] if *second == null => Some(first.clone()),
        [first, second] if *first == null => Some(second.clone()),
        _ => None,
    }
}

/// The one value a union member's `tag_name` property may take; a member given as a `$ref`
/// is looked up among the component `schemas`.
fn tag_of(member: &Value, tag_name: &str, schemas: &Value) -> Option<Value> {
    let member = match member.get("$ref").and_then(Value::as_str) {
        Some(reference) => schemas.get(reference.strip_prefix("#/components/schemas/")?)?,
        None => member,
    };
    match member
        .get("properties")?
        .get(tag_name)?
        .get("enum")?
        .as_array()?
        .as_slice()
    {
        [tag] => Some(tag.clone()),
        _ => None,
    }
}

/// One validation error as field errors: one per missing or unknown field, at that field.
fn field_errors(error: jsonschema::ValidationError<'_>) -> Vec<FieldError> {
    let at = error.instance_path.as_str().to_owned();
    let at_key = |key: &str| {
        let mut pointer = at.clone();
        push_key(&mut pointer, key);
        pointer
    };
    let one = |message: String| {
        vec![FieldError {
            pointer: at.clone(),
            message,
        }]
    };
    match &error.kind {
        ValidationErrorKind::Required { property } => vec![FieldError {
            pointer: at_key(property.as_str().unwrap_or_default()),
            message: "is required".to_owned(),
        }],
        ValidationErrorKind::AdditionalProperties { unexpected } => unexpected
            .iter()
            .map(|key| FieldError {
                pointer: at_key(key),
                message: "is not a field of this object".to_owned(),
            })
            .collect(),
        ValidationErrorKind::Type { kind } => one(format!("must be {}", type_words(kind))),
        ValidationErrorKind::Enum { options } => one(format!("must be one of {}", list(options))),
        ValidationErrorKind::Constant { expected_value } => {
            one(format!("must be {expected_value}"))
        }
        ValidationErrorKind::Minimum { limit } => one(format!("must be at least {limit}")),
        ValidationErrorKind::Maximum { limit } => one(format!("must be at most {limit}")),
        ValidationErrorKind::ExclusiveMinimum { limit } => {
            one(format!("must be greater than {limit}"))
        }
        ValidationErrorKind::ExclusiveMaximum { limit } => {
            one(format!("must be less than {limit}"))
        }
        // The words of the value checks (`validate`), which say the same of an empty list.
        ValidationErrorKind::MinItems { limit: 1 } => one("must not be empty".to_owned()),
        ValidationErrorKind::MinItems { limit } => one(format!("must have at least {limit} items")),
        ValidationErrorKind::MaxItems { limit } => one(format!("must have at most {limit} items")),
        // A condition's failure is reported by the errors inside its `then`.
        ValidationErrorKind::FalseSchema => Vec::new(),
        _ => one(error.to_string()),
    }
}

/// "a number", "a string or null", …
fn type_words(kind: &TypeKind) -> String {
    let word = |json_type: JsonType| match json_type {
        JsonType::Array => "a list",
        JsonType::Boolean => "true or false",
        JsonType::Integer => "a whole number",
        JsonType::Null => "null",
        JsonType::Number => "a number",
        JsonType::Object => "an object",
        JsonType::String => "a string",
    };
    match kind {
        TypeKind::Single(json_type) => word(*json_type).to_owned(),
        // Null last: "a number or null" for an optional number.
        TypeKind::Multiple(types) => {
            let mut words: Vec<&str> = types
                .iter()
                .filter(|json_type| *json_type != JsonType::Null)
                .map(word)
                .collect();
            if types.contains(JsonType::Null) {
                words.push("null");
            }
            words.join(" or ")
        }
    }
}

/// `["a", "b"]` as "`a`, `b`".
fn list(options: &Value) -> String {
    options
        .as_array()
        .into_iter()
        .flatten()
        .map(|option| match option.as_str() {
            Some(text) => format!("`{text}`"),
            None => option.to_string(),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pointers_and_messages(schema: &str, tree: Value) -> Vec<(String, String)> {
        errors(schema, &tree)
            .into_iter()
            .map(|error| (error.pointer, error.message))
            .collect()
    }

    #[test]
    fn an_empty_request_names_every_required_field() {
        // AnalysisRequest requires ship, cargo and load_cases; options has a default.
        let mut found = pointers_and_messages("AnalysisRequest", json!({}));
        found.sort();
        assert_eq!(
            found,
            [
                ("/cargo".to_owned(), "is required".to_owned()),
                ("/load_cases".to_owned(), "is required".to_owned()),
                ("/ship".to_owned(), "is required".to_owned()),
            ]
        );
    }

    #[test]
    fn errors_inside_a_union_member_are_reported_field_by_field() {
        // A box without breadth_m, with a text mass and an unknown key: three errors at three
        // pointers, where a plain oneOf says only that no member matches.
        let geometry = json!({"type": "box", "mass_t": "heavy", "center_m": {"x": 0, "y": 0, "z": 1},
            "length_m": 2, "height_m": 2, "colour": "red"});
        let mut found = pointers_and_messages("GeometryInput", geometry);
        found.sort();
        assert_eq!(
            found,
            [
                ("/breadth_m".to_owned(), "is required".to_owned()),
                (
                    "/colour".to_owned(),
                    "is not a field of this object".to_owned()
                ),
                ("/mass_t".to_owned(), "must be a number".to_owned()),
            ]
        );
    }

    #[test]
    fn an_unknown_tag_lists_the_known_ones() {
        let found = pointers_and_messages("GeometryInput", json!({"type": "sphere"}));
        assert_eq!(
            found,
            [(
                "/type".to_owned(),
                "must be one of `box`, `composite`, `points`".to_owned()
            )]
        );
    }

    #[test]
    fn a_union_tagged_by_source_is_checked_member_by_member() {
        // ship.raos names its member by `source`: the closed form's errors are reported at
        // their fields, and an unknown source lists the known ones at the source.
        let closed_form = json!({"source": "closed_form", "roll_period_s": "long",
            "cross_checks": "warn"});
        let mut found = pointers_and_messages("RaosInput", closed_form);
        found.sort();
        assert_eq!(
            found,
            [
                (
                    "/cross_checks".to_owned(),
                    "is not a field of this object".to_owned()
                ),
                ("/roll_damping_ratio".to_owned(), "is required".to_owned()),
                (
                    "/roll_period_s".to_owned(),
                    "must be a number or null".to_owned()
                ),
            ]
        );
        assert_eq!(
            pointers_and_messages("RaosInput", json!({"source": "strip_theory"})),
            [(
                "/source".to_owned(),
                "must be one of `table`, `closed_form`".to_owned()
            )]
        );
        assert_eq!(
            pointers_and_messages("RaosInput", json!({"roll_damping_ratio": 0.1})),
            [("/source".to_owned(), "is required".to_owned())]
        );
    }

    #[test]
    fn a_member_without_fields_takes_its_tag_and_nothing_else() {
        assert!(errors("SpectrumInput", &json!({"type": "pierson_moskowitz"})).is_empty());
        assert_eq!(
            pointers_and_messages(
                "SpectrumInput",
                json!({"type": "pierson_moskowitz", "gamma": 3})
            ),
            [(
                "/gamma".to_owned(),
                "is not a field of this object".to_owned()
            )]
        );
        assert!(errors("SpreadingInput", &json!({"type": "none"})).is_empty());
    }

    #[test]
    fn a_conforming_value_has_no_errors() {
        assert!(errors("Coordinates", &json!({"x": 1, "y": 2.5, "z": -3})).is_empty());
        assert!(errors("NoSuchSchema", &json!({})).is_empty());
    }
}
