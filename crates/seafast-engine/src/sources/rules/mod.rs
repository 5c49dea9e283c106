//! Load-case sources from standards: design motions computed from a ship's particulars,
//! each turned into labelled affine fields (`docs/rule-motions.md`). Adding a standard means
//! one file here, one `RuleCase` variant in the analysis, and its wire type with its
//! validation in the API; everything downstream of the fields is unchanged.

pub mod dnv;
pub mod noble_denton;

use crate::ShipPoint;
use crate::field::SpecificForceField;

/// Where a standard's numbers come from, for every case it generates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Provenance {
    /// The standard, e.g. `DNV-RU-SHIP Pt.3 Ch.4`.
    pub standard: &'static str,
    /// How the implementation was established and checked.
    pub provenance: &'static str,
}

/// One load case a standard generates.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedCase {
    /// The case's name within the standard (e.g. `roll+heave+`, `HSA-1`).
    pub name: String,
    /// Its specific-force field, in the request's frame.
    pub field: SpecificForceField,
    /// The rule's intermediate values, each named with its unit (e.g. `a0`, `roll_period_s`).
    pub parameters: Vec<(&'static str, f64)>,
}

/// The rules' coordinates placed in the request's frame: rule x runs from the aft
/// perpendicular (aft end of L), y from the centre line (+ port), z from the baseline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RuleFrame {
    /// x of the aft perpendicular in the request's frame, in m.
    pub aft_perpendicular_x: f64,
    /// y of the centre line in the request's frame, in m.
    pub centerline_y: f64,
    /// z of the baseline in the request's frame, in m.
    pub baseline_z: f64,
}

impl RuleFrame {
    /// The request-frame position of a point given in rule coordinates, in m.
    pub fn to_request(&self, x: f64, y: f64, z: f64) -> ShipPoint {
        ShipPoint::new(
            x + self.aft_perpendicular_x,
            y + self.centerline_y,
            z + self.baseline_z,
        )
    }
}
