//! Cargo items: mass distribution, footprint, stowage and exposed areas (their devices are
//! [`super::securing`]'s), and the CSS rule that a cargo item lies on the ship.

use seafast_engine::cargo::Cargo;
use seafast_engine::cargo::distribution::{MassDistribution, MassPoint, UniformBox};
use seafast_engine::cargo::footprint::Footprint;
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
            let given = match areas {
                Some(given) => Some(given?),
                None => None,
            };
            cargo.stowed_at(level, given)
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

#[cfg(test)]
mod tests {
    use serde_json::{Value, json};

    use seafast_engine::ShipPoint;

    use super::super::testing::{error, run, wire};
    use super::*;

    /// A 10 t box, `length` × 2 m × 3 m, centred at x = `x`, standing on the deck at z = 0.
    fn box_cargo(x: f64, length: f64) -> Value {
        json!({"id": "a", "friction_coefficient": 0.3,
            "geometry": {"type": "box", "mass_t": 10.0, "center_m": {"x": x, "y": 0.0, "z": 1.5},
                "length_m": length, "breadth_m": 2.0, "height_m": 3.0}})
    }

    fn points_cargo() -> Value {
        json!({"id": "p", "friction_coefficient": 0.3,
            "footprint": {"center_m": {"x": 0.0, "y": 0.0, "z": 0.0}, "length_m": 1.0, "breadth_m": 1.0},
            "geometry": {"type": "points", "points": [
                {"mass_t": 1.0, "position_m": {"x": 0.0, "y": 0.0, "z": 0.5}}]}})
    }

    fn direct_only() -> CargoNeeds {
        CargoNeeds {
            include_mass_points: false,
            stowage: false,
            safety_factor: Some(1.5),
        }
    }

    /// The cargo item validated as `/cargo/0`.
    fn validate(item: Value, needs: &CargoNeeds) -> (Option<Cargo>, Vec<(String, String)>) {
        let item: CargoInput = wire(item);
        run(|errors| {
            let root = Pointer::root();
            let cargo = root.key("cargo");
            cargo_item(errors, &cargo.index(0), &item, needs)
        })
    }

    #[test]
    fn a_box_stands_on_its_bottom_face() {
        let (cargo, errors) = validate(box_cargo(0.0, 4.0), &direct_only());
        assert_eq!(errors, []);
        let cargo = cargo.expect("a valid box");
        assert_eq!(cargo.moments().mass, 10.0);
        assert_eq!(
            cargo.moments().center_of_gravity,
            ShipPoint::new(0.0, 0.0, 1.5)
        );
        // No footprint given: the bottom of the box, 4 m × 2 m at z = 0.
        assert_eq!(cargo.footprint().length(), 4.0);
        assert_eq!(cargo.footprint().breadth(), 2.0);
        assert_eq!(cargo.footprint().contact_z(), 0.0);
        assert!(cargo.stowage().is_none());
        assert!(cargo.securing().is_none());
    }

    #[test]
    fn each_bad_value_is_reported_at_its_field() {
        let mut item = box_cargo(0.0, 4.0);
        item["friction_coefficient"] = json!(2.0);
        item["geometry"]["mass_t"] = json!(0.0);
        item["geometry"]["height_m"] = json!(-1.0);
        let (cargo, errors) = validate(item, &direct_only());
        assert!(cargo.is_none());
        assert_eq!(
            errors,
            [
                error("/cargo/0/friction_coefficient", "must be between 0 and 1.5"),
                error("/cargo/0/geometry/mass_t", "must be greater than 0"),
                error("/cargo/0/geometry/height_m", "must be greater than 0"),
            ]
        );
    }

    #[test]
    fn a_composite_needs_parts() {
        let item = json!({"id": "c", "friction_coefficient": 0.3,
            "geometry": {"type": "composite", "parts": []}});
        let (cargo, errors) = validate(item, &direct_only());
        assert!(cargo.is_none());
        assert_eq!(
            errors,
            [error("/cargo/0/geometry/parts", "must not be empty")]
        );
    }

    #[test]
    fn a_grid_is_for_boxes_and_needed_for_mass_points() {
        let mut item = points_cargo();
        item["grid"] = json!({"nx": 2, "ny": 2, "nz": 2});
        let (_, errors) = validate(item, &direct_only());
        assert_eq!(
            errors,
            [error(
                "/cargo/0/grid",
                "applies to box and composite geometries only"
            )]
        );
        let needs = CargoNeeds {
            include_mass_points: true,
            ..direct_only()
        };
        let (_, errors) = validate(box_cargo(0.0, 4.0), &needs);
        assert_eq!(
            errors,
            [error(
                "/cargo/0/grid",
                "is required when options.include_mass_points is true"
            )]
        );
    }

    #[test]
    fn css_cases_need_a_stowage_level_and_areas_for_points_on_deck() {
        let css = CargoNeeds {
            stowage: true,
            ..direct_only()
        };
        // The item is still built, unstowed; the recorded error alone rejects the request.
        let (_, errors) = validate(box_cargo(0.0, 4.0), &css);
        assert_eq!(
            errors,
            [error(
                "/cargo/0/stowage_level",
                "is required by css_annex13 load cases"
            )]
        );
        let mut item = points_cargo();
        item["stowage_level"] = json!("on_deck_high");
        let (_, errors) = validate(item, &css);
        assert_eq!(
            errors,
            [error(
                "/cargo/0/exposed_areas_m2",
                "is required for a points geometry on deck (wind and sloshing act on its areas)"
            )]
        );
        // Below deck nothing is exposed, so points need no areas there.
        let mut item = points_cargo();
        item["stowage_level"] = json!("lower_hold");
        assert_eq!(validate(item, &css).1, []);
    }

    #[test]
    fn exposed_areas_default_to_the_bounding_box_on_deck() {
        let mut item = box_cargo(0.0, 4.0);
        item["stowage_level"] = json!("on_deck_low");
        let (cargo, errors) = validate(item, &direct_only());
        assert_eq!(errors, []);
        let cargo = cargo.expect("a valid box");
        let stowage = cargo.stowage().expect("stowed");
        // 4 m × 2 m × 3 m: wind on 4·3 and 2·3 m², sloshing up to 2 m: 4·2 and 2·2 m².
        assert_eq!(
            stowage.exposed_areas,
            ExposedAreas {
                wind_side: 12.0,
                wind_end: 6.0,
                sloshing_side: 8.0,
                sloshing_end: 4.0,
            }
        );
        let mut item = box_cargo(0.0, 4.0);
        item["stowage_level"] = json!("on_deck_low");
        item["exposed_areas_m2"] = json!({"wind_side": -1.0, "wind_end": 1.0,
            "sloshing_side": 1.0, "sloshing_end": 1.0});
        let (_, errors) = validate(item, &direct_only());
        assert_eq!(
            errors,
            [error(
                "/cargo/0/exposed_areas_m2/wind_side",
                "must be between 0 and 1000000"
            )]
        );
    }

    #[test]
    fn a_css_cargo_item_must_lie_on_the_ship() {
        // L = 100 m from x = 0: a centre at x = 110 m is at x/L = 1.1, beyond 1.05.
        let request: AnalysisRequest = wire(json!({
            "ship": {"length_pp_m": 100.0, "aft_perpendicular_x_m": 0.0},
            "cargo": [box_cargo(50.0, 4.0), box_cargo(110.0, 4.0)],
            "load_cases": [{"type": "css_annex13", "id": "c"}],
        }));
        let (cargo, _) = run(|errors| {
            let root = Pointer::root();
            let pointer = root.key("cargo");
            request
                .cargo
                .iter()
                .enumerate()
                .map(|(index, item)| {
                    cargo_item(errors, &pointer.index(index), item, &direct_only())
                })
                .collect::<Vec<_>>()
        });
        let root = Pointer::root();
        let (_, errors) = run(|errors| css_positions(errors, &root.key("cargo"), &request, &cargo));
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, "/cargo/1/geometry/center_m/x");
        assert!(
            errors[0]
                .1
                .starts_with("puts the centre of gravity at x/L = 1.100 ")
        );
    }
}
