//! A cargo item: its mass distribution, footprint, grid, stowage and exposed areas.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::{Coordinates, SecuringInput};

from_objects_only!(
    CargoInput,
    ExposedAreasInput,
    BoxInput,
    CompositeInput,
    PointsInput,
    MassPointInput,
    FootprintInput,
    GridInput,
    // An internally tagged union would take `["box", …]`, the tag first.
    GeometryInput,
);

/// A cargo item.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CargoInput {
    /// Unique, non-empty id.
    #[schema(min_length = 1)]
    pub id: String,
    /// Friction coefficient μ of the contact, 0 ≤ μ ≤ 1.5 (Han et al. use 0.3).
    pub friction_coefficient: f64,
    /// Its mass distribution.
    pub geometry: GeometryInput,
    /// The rectangle it stands on; default the rectangle spanning the bottoms of every box at
    /// the lowest level (within 1 mm); required for points.
    #[serde(default)]
    pub footprint: Option<FootprintInput>,
    /// Split each box into a grid of mass points; absent: exact continuum integration.
    #[serde(default)]
    pub grid: Option<GridInput>,
    /// Where it is stowed; required by CSS Annex 13 load cases.
    #[serde(default)]
    pub stowage_level: Option<StowageLevelInput>,
    /// Areas exposed to wind and sea sloshing (CSS Annex 13); default from the bounding box
    /// on deck (sloshing up to 2 m above its base), none below deck.
    #[serde(default)]
    pub exposed_areas_m2: Option<ExposedAreasInput>,
    /// Its securing devices.
    #[serde(default)]
    pub securing: Option<SecuringInput>,
}

/// Stowage level (CSS Annex 13, Table 2 rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StowageLevelInput {
    /// On deck, high.
    OnDeckHigh,
    /// On deck, low.
    OnDeckLow,
    /// Tween deck.
    TweenDeck,
    /// Lower hold.
    LowerHold,
}

/// Areas exposed to wind and sea sloshing, in m².
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct ExposedAreasInput {
    /// Side area (length × height) exposed to wind: gives F_wind,y, in m².
    pub wind_side: f64,
    /// End area (breadth × height) exposed to wind: gives F_wind,x, in m².
    pub wind_end: f64,
    /// Side area exposed to sloshing (up to 2 m above the deck): gives F_sloshing,y, in m².
    pub sloshing_side: f64,
    /// End area exposed to sloshing: gives F_sloshing,x, in m².
    pub sloshing_end: f64,
}

/// A mass distribution.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self", tag = "type", rename_all = "snake_case")]
pub enum GeometryInput {
    /// One uniform box.
    Box(BoxInput),
    /// Several uniform boxes (e.g. a transformer on a steel base).
    Composite(CompositeInput),
    /// Explicit mass points.
    Points(PointsInput),
}

/// A uniform box with edges parallel to the ship axes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct BoxInput {
    /// Mass, in t (greater than 0).
    pub mass_t: f64,
    /// Centre, which is its centre of gravity, in m.
    pub center_m: Coordinates,
    /// Length along x, in m.
    pub length_m: f64,
    /// Breadth along y, in m.
    pub breadth_m: f64,
    /// Height along z, in m.
    pub height_m: f64,
}

/// Several uniform boxes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct CompositeInput {
    /// The boxes (at least one).
    #[schema(min_items = 1)]
    pub parts: Vec<BoxInput>,
}

/// Explicit mass points.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct PointsInput {
    /// The points (at least one).
    #[schema(min_items = 1)]
    pub points: Vec<MassPointInput>,
}

/// A point mass.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct MassPointInput {
    /// Mass, in t (greater than 0).
    pub mass_t: f64,
    /// Position, in m.
    pub position_m: Coordinates,
}

/// The contact rectangle, edges parallel to the ship axes.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct FootprintInput {
    /// Its centre; z is the height of the contact plane, in m.
    pub center_m: Coordinates,
    /// Length along x, in m.
    pub length_m: f64,
    /// Breadth along y, in m.
    pub breadth_m: f64,
}

/// Cell counts of a mass-point grid, applied to each box.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct GridInput {
    /// Cells along x (at least 1).
    pub nx: u32,
    /// Cells along y (at least 1).
    pub ny: u32,
    /// Cells along z (at least 1).
    pub nz: u32,
}
