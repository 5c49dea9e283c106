//! Cargo items: mass distribution, footprint, stowage and exposed areas (their devices are
//! [`super::securing`]'s), and the CSS rule that a cargo item lies on the ship.

use seafast_engine::cargo::distribution::{MassDistribution, MassPoint, UniformBox};
use seafast_engine::cargo::footprint::Footprint;
use seafast_engine::cargo::{Cargo, Stowage};
use seafast_engine::css::accelerations::{self, ExposedAreas, StowageLevel};
use seafast_engine::quantities::{
    self, Coordinate, Dimension, FrictionCoefficient, GridCounts, Mass,
};

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{
    AnalysisRequest, BoxInput, CargoInput, ExposedAreasInput, FootprintInput, GeometryInput,
};

use super::securing;
use super::{coordinates, non_empty};

/// What the rest of a request asks of each cargo item.
pub(super) struct CargoNeeds {
    pub(super) include_mass_points: bool,
    /// Some load case is a CSS Annex 13 assessment: a stowage level is required.
    pub(super) stowage: bool,
    /// CS = MSL / safety factor on direct loads.
    pub(super) safety_factor: Option<f64>,
}

pub(super) fn cargo_item(
    errors: &mut Errors,
    pointer: &Pointer,
    item: &CargoInput,
    needs: &CargoNeeds,
) -> Option<Cargo> {
    let cargo = bare_cargo(errors, pointer, item, needs.include_mass_points);
    let stowage = match (item.stowage_level, needs.stowage) {
        (None, true) => errors.reject(
            &pointer.key("stowage_level"),
            "is required by css_annex13 load cases",
        ),
        (None, false) => None,
        (Some(level), _) => Some(level.into()),
    };
    let areas = item
        .exposed_areas_m2
        .as_ref()
        .map(|areas| exposed_areas(errors, &pointer.key("exposed_areas_m2"), areas));
    // Points have no extent to expose: the bounding box would silently give no wind.
    if matches!(item.geometry, GeometryInput::Points(_))
        && stowage.is_some_and(StowageLevel::is_on_deck)
        && item.exposed_areas_m2.is_none()
    {
        errors.push(
            &pointer.key("exposed_areas_m2"),
            "is required for a points geometry on deck (wind and sloshing act on its areas)",
        );
    }
    if let Some(securing) = &item.securing
        && !securing::within_device_cap(errors, &pointer.key("securing"), securing)
    {
        return None;
    }
    let cargo = cargo?;
    let cargo = match stowage {
        Some(level) => {
            let exposed_areas = match areas {
                Some(given) => given?,
                None => {
                    let (low, high) = cargo.distribution().bounds();
                    let size = high - low;
                    ExposedAreas::of_bounding_box(level, size.x, size.y, size.z)
                }
            };
            cargo.with_stowage(Stowage {
                level,
                exposed_areas,
            })
        }
        None => cargo,
    };
    match &item.securing {
        None => Some(cargo),
        Some(securing) => {
            let securing = securing::securing(
                errors,
                &pointer.key("securing"),
                securing,
                cargo.footprint(),
                needs.safety_factor,
            )?;
            Some(cargo.with_securing(securing))
        }
    }
}

fn bare_cargo(
    errors: &mut Errors,
    pointer: &Pointer,
    item: &CargoInput,
    include_mass_points: bool,
) -> Option<Cargo> {
    let friction = errors.check(
        &pointer.key("friction_coefficient"),
        FrictionCoefficient::new(item.friction_coefficient),
    );
    let grid_pointer = pointer.key("grid");
    let grid =
        item.grid
            .as_ref()
            .and_then(|grid| match GridCounts::new(grid.nx, grid.ny, grid.nz) {
                Ok(counts) => Some(counts),
                Err(axis_errors) => {
                    for (name, error) in ["nx", "ny", "nz"].iter().zip(axis_errors) {
                        if let Some(error) = error {
                            errors.push(&grid_pointer.key(name), error.message());
                        }
                    }
                    None
                }
            });
    let geometry = pointer.key("geometry");
    let boxes = |errors: &mut Errors,
                 parts: &[BoxInput],
                 parts_pointer: &Pointer|
     -> Option<Vec<UniformBox>> {
        let converted: Vec<Option<UniformBox>> = parts
            .iter()
            .enumerate()
            .map(|(index, part)| box_part(errors, &parts_pointer.index(index), part))
            .collect();
        converted.into_iter().collect()
    };
    let parts = match &item.geometry {
        GeometryInput::Box(part) => Some(box_part(errors, &geometry, part).map(|part| vec![part])),
        GeometryInput::Composite(composite) => {
            let parts_pointer = geometry.key("parts");
            non_empty(errors, &parts_pointer, &composite.parts);
            Some(boxes(errors, &composite.parts, &parts_pointer))
        }
        GeometryInput::Points(_) => None,
    };
    let distribution = match (&item.geometry, parts) {
        (GeometryInput::Points(points), _) => {
            if item.grid.is_some() {
                errors.push(
                    &grid_pointer,
                    "applies to box and composite geometries only",
                );
            }
            let points_pointer = geometry.key("points");
            let converted: Vec<Option<MassPoint>> = points
                .points
                .iter()
                .enumerate()
                .map(|(index, point)| {
                    let point_pointer = points_pointer.index(index);
                    let mass = errors.check(&point_pointer.key("mass_t"), Mass::new(point.mass_t));
                    let position =
                        coordinates(errors, &point_pointer.key("position_m"), &point.position_m);
                    Some(MassPoint::new(mass?, position?))
                })
                .collect();
            converted
                .into_iter()
                .collect::<Option<Vec<_>>>()
                .and_then(|points| errors.check(&points_pointer, MassDistribution::points(points)))
        }
        (_, Some(Some(parts))) if !parts.is_empty() => match (grid, &item.grid) {
            (Some(grid), _) => errors.check(&geometry, MassDistribution::grid(parts, grid)),
            (None, None) => {
                if include_mass_points {
                    errors.push(
                        &grid_pointer,
                        "is required when options.include_mass_points is true",
                    );
                }
                errors.check(&geometry, MassDistribution::continuum(parts))
            }
            (None, Some(_)) => None,
        },
        _ => None,
    };
    let footprint = item
        .footprint
        .as_ref()
        .map(|given| footprint(errors, &pointer.key("footprint"), given));
    let footprint = match footprint {
        Some(None) => return None,
        Some(Some(footprint)) => Some(footprint),
        None => None,
    };
    errors.check(
        &pointer.key("footprint"),
        Cargo::new(distribution?, footprint, friction?),
    )
}

fn box_part(errors: &mut Errors, pointer: &Pointer, part: &BoxInput) -> Option<UniformBox> {
    let mass = errors.check(&pointer.key("mass_t"), Mass::new(part.mass_t));
    let center = coordinates(errors, &pointer.key("center_m"), &part.center_m);
    let length = errors.check(&pointer.key("length_m"), Dimension::new(part.length_m));
    let breadth = errors.check(&pointer.key("breadth_m"), Dimension::new(part.breadth_m));
    let height = errors.check(&pointer.key("height_m"), Dimension::new(part.height_m));
    Some(UniformBox::new(mass?, center?, length?, breadth?, height?))
}

fn footprint(
    errors: &mut Errors,
    pointer: &Pointer,
    footprint: &FootprintInput,
) -> Option<Footprint> {
    let center = coordinates(errors, &pointer.key("center_m"), &footprint.center_m);
    let length = errors.check(&pointer.key("length_m"), Dimension::new(footprint.length_m));
    let breadth = errors.check(
        &pointer.key("breadth_m"),
        Dimension::new(footprint.breadth_m),
    );
    Some(Footprint::new(center?, length?, breadth?))
}

fn exposed_areas(
    errors: &mut Errors,
    pointer: &Pointer,
    areas: &ExposedAreasInput,
) -> Option<ExposedAreas> {
    let [wind_side, wind_end, sloshing_side, sloshing_end] = [
        ("wind_side", areas.wind_side),
        ("wind_end", areas.wind_end),
        ("sloshing_side", areas.sloshing_side),
        ("sloshing_end", areas.sloshing_end),
    ]
    .map(|(name, value)| {
        errors.check(
            &pointer.key(name),
            quantities::non_negative(value, quantities::MAX_DIMENSION_M.powi(2)),
        )
    });
    Some(ExposedAreas {
        wind_side: wind_side?,
        wind_end: wind_end?,
        sloshing_side: sloshing_side?,
        sloshing_end: sloshing_end?,
    })
}

/// Rejects a cargo item whose centre of gravity lies beyond the ship for CSS Annex 13
/// (`docs/css-annex13.md` §2): x/L outside −0.05 … 1.05, at the box's `center_m/x`, else at
/// the geometry as a whole. Checked only once `ship.length_pp_m` and `aft_perpendicular_x_m`
/// are each valid; their own errors are reported at `/ship`.
pub(super) fn css_positions(
    errors: &mut Errors,
    cargo_pointer: &Pointer,
    request: &AnalysisRequest,
    cargo: &[Option<Cargo>],
) {
    let ship = &request.ship;
    let (Some(length_pp), Some(aft)) = (ship.length_pp_m, ship.aft_perpendicular_x_m) else {
        return;
    };
    if !(accelerations::MIN_LENGTH_PP_M..=accelerations::MAX_LENGTH_PP_M).contains(&length_pp)
        || Coordinate::new(aft).is_err()
    {
        return;
    }
    for (index, (input, item)) in request.cargo.iter().zip(cargo).enumerate() {
        let Some(item) = item else { continue };
        let x = item.moments().center_of_gravity.x;
        let fraction = accelerations::position_fraction(x, aft, length_pp);
        if let Err(problem) = accelerations::on_the_ship(fraction) {
            let item_pointer = cargo_pointer.index(index);
            let geometry = item_pointer.key("geometry");
            match input.geometry {
                GeometryInput::Box(_) => {
                    errors.push(&geometry.key("center_m").key("x"), problem.message())
                }
                _ => errors.push(&geometry, problem.message()),
            }
        }
    }
}
