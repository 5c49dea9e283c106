//! `GET /v1/rule-sets`: the load-case generators and their parameters.

use serde::Serialize;
use utoipa::ToSchema;

/// One parameter of a rule set.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RuleParameterOutput {
    /// Its name in the load case (or `ship.<name>` for a ship particular).
    pub name: String,
    /// Whether it must be given.
    pub required: bool,
    /// Its default, in words; null when required.
    pub default: Option<String>,
    /// What it is, with its unit.
    pub description: String,
}

/// A load-case generator.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RuleSetOutput {
    /// The load case `type` that selects it.
    #[serde(rename = "type")]
    pub type_name: String,
    /// The standard.
    pub standard: String,
    /// How the implementation was established and checked.
    pub provenance: String,
    /// How its results are labelled.
    pub label_format: String,
    /// Its parameters.
    pub parameters: Vec<RuleParameterOutput>,
    /// The names of the cases it generates.
    pub cases: Vec<String>,
}

/// The response of `GET /v1/rule-sets`.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct RuleSetsResponse {
    /// The generators.
    pub rule_sets: Vec<RuleSetOutput>,
}
