//! Validating constructors: wire types in, engine types out, every error collected with the
//! JSON pointer of its field ("parse, don't validate": the engine never sees a bad value).

use std::collections::HashMap;

use seafast_engine::cargo::distribution::{MassDistribution, MassPoint, UniformBox};
use seafast_engine::cargo::footprint::Footprint;
use seafast_engine::cargo::{Cargo, Securing, Stowage};
use seafast_engine::css::accelerations::{self, CssShip, CssShipField, ExposedAreas, StowageLevel};
use seafast_engine::css::balances::CssOptions;
use seafast_engine::css::limits::DeviceTemplate;
use seafast_engine::load_case::{
    CssCase, LabelledField, LoadCase, LoadCaseSource, RuleCase, expand,
};
use seafast_engine::quantities::{
    self, AngularAcceleration, AngularVelocity, CombinationFactor, Coordinate, Dimension,
    FrictionCoefficient, Gravity, GridCounts, InvalidQuantity, LinearAcceleration, Mass, TiltAngle,
};
use seafast_engine::securing::device::{
    Device, DeviceAngles, DeviceField, DeviceGeometry, DeviceKind, Longitudinal, Transverse,
};
use seafast_engine::sources::instant::RigidBodyState;
use seafast_engine::sources::motion_case::{
    CombinationFactors, LongitudinalFactors, MotionStatistics, TransverseFactors, VerticalFactors,
};
use seafast_engine::sources::rules::dnv::{self, DnvShip, DnvShipField};
use seafast_engine::sources::rules::{RuleFrame, noble_denton};
use seafast_engine::{ShipPoint, ShipVector};

use super::error::{ApiError, Errors, Pointer};
use super::wire::{
    AccelerationRequest, AnalysisOptions, AnalysisRequest, BoxInput, CargoInput, Coordinates,
    CssMethodInput, DeviceAnglesInput, DeviceInput, ExposedAreasInput, FootprintInput,
    GeometryInput, LimitsRequest, LoadCaseInput, MotionStatisticsInput, ResultsDetail, ShipInput,
    TransverseSideInput,
};

/// Most securing devices of one cargo item.
const MAX_DEVICES_PER_CARGO: usize = 200;

/// Longest accepted id, in characters.
const MAX_ID_CHARS: usize = 256;

/// How many mass points a continuum box part counts for in the work budget. Set when a part
/// that the lift-off plane crossed was integrated by quadtree (19 µs, 2 500 points at 7.8 ns);
/// the contact pressure now costs a few µs per cargo × case, so the budget is a conservative
/// bound (`docs/decisions.md`, "Caps").
pub const CONTINUUM_PART_WORK: u64 = 2_500;

/// How many mass points one securing device counts for in each result: its share of the
/// checks and of their breakdowns in the response.
pub const DEVICE_WORK: u64 = 100;

/// Caps on the work one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RequestCaps {
    /// Most mass points over all cargo items of one request.
    pub max_mass_points: u64,
    /// Most per-point result rows (mass points × load-case extremes) of one request.
    pub max_mass_point_rows: u64,
    /// Most cargo items × load cases (or points × load cases) of one request.
    pub max_evaluations: u64,
    /// Most work units of one request: Σ over cargo items of (mass points, or
    /// [`CONTINUUM_PART_WORK`] per continuum box part) × load-case extremes: a conservative
    /// bound on the work of the calculation (`docs/decisions.md`, "Caps").
    pub max_work_units: u64,
}

impl Default for RequestCaps {
    fn default() -> Self {
        Self {
            max_mass_points: 2_000_000,
            max_mass_point_rows: 200_000,
            max_evaluations: 100_000,
            max_work_units: 500_000_000,
        }
    }
}

/// The validated load cases of a request, with what they need from the ship and options.
#[derive(Debug)]
pub struct LoadCaseSet {
    /// The ship's motion reference point, in m.
    pub motion_reference: ShipPoint,
    /// Load cases, in request order.
    pub load_cases: Vec<LoadCase>,
    /// Gravity.
    pub gravity: Gravity,
}

impl LoadCaseSet {
    /// The fields the load cases produce, labelled, in request order.
    pub fn fields(&self) -> Vec<LabelledField> {
        expand(&self.load_cases, self.motion_reference, self.gravity)
    }

    /// The id of the load case a field comes from.
    pub fn load_case_id(&self, field: &LabelledField) -> &str {
        &self.load_cases[field.load_case].id
    }
}

/// A validated analysis request.
#[derive(Debug)]
pub struct ValidAnalysis {
    /// Cargo ids, in request order.
    pub cargo_ids: Vec<String>,
    /// Cargo items, in request order.
    pub cargo: Vec<Cargo>,
    /// The ids of each cargo item's securing devices, in request order.
    pub device_ids: Vec<Vec<String>>,
    /// Load cases and what they need.
    pub motions: LoadCaseSet,
    /// Whether to return per-point loads.
    pub include_mass_points: bool,
    /// Whether to return every result (else only the summary).
    pub full_results: bool,
}

/// A validated acceleration request.
#[derive(Debug)]
pub struct Accelerations {
    /// Point ids and positions, in request order.
    pub points: Vec<(String, ShipPoint)>,
    /// Load cases and what they need.
    pub motions: LoadCaseSet,
}

/// Validates an analysis request against `limits`.
pub fn analysis(
    request: &AnalysisRequest,
    limits: &RequestCaps,
) -> Result<ValidAnalysis, ApiError> {
    let mut errors = Errors::default();
    let root = Pointer::root();
    let motions = motions(
        &mut errors,
        &request.ship,
        &request.load_cases,
        request.options.gravity_m_s2,
    );
    let include_mass_points = request.options.include_mass_points;
    let safety_factor = errors.check(
        &root.key("options").key("safety_factor"),
        quantities::bounded(request.options.safety_factor, 10.0).and_then(|factor| {
            if factor < 1.0 {
                Err(InvalidQuantity::new("must be at least 1"))
            } else {
                Ok(factor)
            }
        }),
    );
    let needs = CargoNeeds {
        include_mass_points,
        stowage: request
            .load_cases
            .iter()
            .any(|case| matches!(case, LoadCaseInput::CssAnnex13(_))),
        safety_factor,
    };

    let cargo_pointer = root.key("cargo");
    non_empty(&mut errors, &cargo_pointer, &request.cargo);
    unique_ids(
        &mut errors,
        &cargo_pointer,
        request.cargo.iter().map(|item| item.id.as_str()),
    );
    let mut within_caps = within_evaluation_cap(
        &mut errors,
        (request.cargo.len(), "cargo items"),
        request.load_cases.len(),
        limits,
    );
    // Counted from the request, before any point is built: a few bytes can ask for 10¹⁸.
    let mass_points = request
        .cargo
        .iter()
        .map(requested_mass_points)
        .fold(0, u64::saturating_add);
    if mass_points > limits.max_mass_points {
        within_caps = false;
        errors.push(
            &cargo_pointer,
            format!(
                "the cargo has {mass_points} mass points; at most {} are allowed",
                limits.max_mass_points
            ),
        );
    }
    let fields = field_count(&request.load_cases);
    if include_mass_points {
        let rows = mass_points.saturating_mul(fields);
        if rows > limits.max_mass_point_rows {
            within_caps = false;
            errors.push(
                &root.key("options").key("include_mass_points"),
                format!(
                    "would return {rows} per-point rows (mass points × load-case extremes); at most {} are allowed",
                    limits.max_mass_point_rows
                ),
            );
        }
    }
    let css_cases = request
        .load_cases
        .iter()
        .filter(|case| matches!(case, LoadCaseInput::CssAnnex13(_)))
        .count() as u64;
    // Each device is weighed, and reported, in every check of every result.
    let device_work = request
        .cargo
        .iter()
        .map(|item| {
            item.securing
                .as_ref()
                .map_or(0, |securing| securing.devices.len() as u64)
        })
        .fold(0, u64::saturating_add)
        .saturating_mul(fields.saturating_add(css_cases))
        .saturating_mul(DEVICE_WORK);
    let work = request
        .cargo
        .iter()
        .map(|item| match requested_mass_points(item) {
            0 => continuum_parts(item).saturating_mul(CONTINUUM_PART_WORK),
            points => points,
        })
        .fold(0, u64::saturating_add)
        .saturating_mul(fields)
        .saturating_add(device_work);
    // One complaint about size is enough: the work follows from the mass points.
    if within_caps && work > limits.max_work_units {
        within_caps = false;
        errors.push(
            &cargo_pointer,
            format!(
                "needs up to {work} work units ((mass points, or {CONTINUUM_PART_WORK} per continuum box) × load-case extremes, plus {DEVICE_WORK} per device per result); at most {} are allowed",
                limits.max_work_units
            ),
        );
    }
    let cargo: Vec<Option<Cargo>> = if within_caps {
        request
            .cargo
            .iter()
            .enumerate()
            .map(|(index, item)| cargo_item(&mut errors, &cargo_pointer.index(index), item, &needs))
            .collect()
    } else {
        vec![None]
    };
    if needs.stowage {
        css_positions(&mut errors, &cargo_pointer, request, &cargo);
    }

    let valid = (|| {
        Some(ValidAnalysis {
            cargo_ids: request.cargo.iter().map(|item| item.id.clone()).collect(),
            device_ids: request
                .cargo
                .iter()
                .map(|item| {
                    item.securing
                        .iter()
                        .flat_map(|securing| &securing.devices)
                        .map(|device| device.id.clone())
                        .collect()
                })
                .collect(),
            cargo: cargo.into_iter().collect::<Option<Vec<_>>>()?,
            motions: motions?,
            include_mass_points,
            full_results: request.options.results == ResultsDetail::Full,
        })
    })();
    errors.finish(valid)
}

/// Validates an acceleration request against `limits`.
pub fn accelerations(
    request: &AccelerationRequest,
    limits: &RequestCaps,
) -> Result<Accelerations, ApiError> {
    let mut errors = Errors::default();
    let root = Pointer::root();
    let motions = motions(
        &mut errors,
        &request.ship,
        &request.load_cases,
        request.options.gravity_m_s2,
    );
    let points_pointer = root.key("points");
    non_empty(&mut errors, &points_pointer, &request.points);
    unique_ids(
        &mut errors,
        &points_pointer,
        request.points.iter().map(|point| point.id.as_str()),
    );
    let points: Vec<Option<(String, ShipPoint)>> = request
        .points
        .iter()
        .enumerate()
        .map(|(index, point)| {
            let position = coordinates(
                &mut errors,
                &points_pointer.index(index).key("position_m"),
                &point.position_m,
            );
            position.map(|position| (point.id.clone(), position))
        })
        .collect();
    within_evaluation_cap(
        &mut errors,
        (request.points.len(), "points"),
        request.load_cases.len(),
        limits,
    );
    let valid = (|| {
        Some(Accelerations {
            points: points.into_iter().collect::<Option<Vec<_>>>()?,
            motions: motions?,
        })
    })();
    errors.finish(valid)
}

/// A validated `POST /v1/limits` request.
#[derive(Debug)]
pub struct LimitsQuestion {
    /// The cargo items and the assessment as a one-case analysis.
    pub analysis: ValidAnalysis,
    /// The device to add, if any.
    pub added_device: Option<DeviceTemplate>,
    /// Most added devices per side to try.
    pub max_devices_per_side: u32,
}

/// Most added devices per side a limits request may ask to try.
const MAX_DEVICES_PER_SIDE: u32 = 500;

/// Validates a limits request: the assessment is checked as the only load case of an analysis
/// (its errors point at `/assessment`), the added device as a device given by angles.
pub fn limits(request: &LimitsRequest, limits: &RequestCaps) -> Result<LimitsQuestion, ApiError> {
    let as_analysis = AnalysisRequest {
        ship: request.ship.clone(),
        cargo: request.cargo.clone(),
        load_cases: vec![LoadCaseInput::CssAnnex13(request.assessment.clone())],
        options: AnalysisOptions {
            gravity_m_s2: request.options.gravity_m_s2,
            ..AnalysisOptions::default()
        },
    };
    let mut errors = Errors::default();
    let root = Pointer::root();
    let analysis = match analysis(&as_analysis, limits) {
        Ok(valid) => Some(valid),
        Err(ApiError::InvalidRequest(found)) => {
            for error in found {
                let pointer = match error.pointer.strip_prefix("/load_cases/0") {
                    Some(rest) => format!("/assessment{rest}"),
                    None => error.pointer,
                };
                errors.push_raw(pointer, error.message);
            }
            None
        }
        Err(other) => return Err(other),
    };
    let max_devices_per_side = request.options.max_devices_per_side;
    if max_devices_per_side > MAX_DEVICES_PER_SIDE {
        errors.push(
            &root.key("options").key("max_devices_per_side"),
            format!("must be at most {MAX_DEVICES_PER_SIDE}"),
        );
    }
    let added_pointer = root.key("added_device");
    if let Some(device) = &request.added_device
        && device.angles.is_none()
    {
        errors.push(
            &added_pointer.key("angles"),
            "is required: an added device is given by its angles",
        );
    }
    let added_device = match (&request.added_device, &analysis) {
        (Some(device), Some(valid)) => {
            within_evaluation_cap(
                &mut errors,
                (request.cargo.len(), "cargo items"),
                max_devices_per_side as usize,
                limits,
            );
            device_template(&mut errors, &added_pointer, device, valid)
        }
        _ => None,
    };
    let question = match (analysis, &request.added_device, added_device) {
        (Some(analysis), None, _) => Some((analysis, None)),
        (Some(analysis), Some(_), Some(template)) => Some((analysis, Some(template))),
        _ => None,
    };
    errors.finish(question.map(|(analysis, added_device)| LimitsQuestion {
        analysis,
        added_device,
        max_devices_per_side,
    }))
}

fn device_template(
    errors: &mut Errors,
    pointer: &Pointer,
    device: &DeviceInput,
    valid: &ValidAnalysis,
) -> Option<DeviceTemplate> {
    // Without angles the error is already recorded.
    let angles = device.angles.as_ref()?;
    let footprint = valid.cargo.first()?.footprint();
    // The template is mirrored to both sides, so its own side does not matter: it is checked
    // as pulling to one of them (its lever is about the edge opposite each copy's side).
    let mut sided = device.clone();
    if let Some(angles) = &mut sided.angles {
        angles.pulls_toward.transverse = Some(TransverseSideInput::Port);
    }
    let checked = securing_device(errors, pointer, &sided, footprint)?;
    Some(DeviceTemplate {
        msl: checked.msl(),
        angles: DeviceAngles {
            pulls_transverse: None,
            ..device_angles(angles)
        },
    })
}

/// A device's angles as the engine takes them.
fn device_angles(angles: &DeviceAnglesInput) -> DeviceAngles {
    DeviceAngles {
        vertical_deg: angles.vertical_deg,
        horizontal_deg: angles.horizontal_deg,
        pulls_transverse: angles.pulls_toward.transverse.map(Transverse::from),
        pulls_longitudinal: angles.pulls_toward.longitudinal.map(Longitudinal::from),
        tipping_lever_m: angles.tipping_lever_m,
    }
}

/// The ship, load cases and gravity, validated together (motion cases need the ship's
/// statistics).
fn motions(
    errors: &mut Errors,
    ship_input: &ShipInput,
    cases: &[LoadCaseInput],
    gravity_m_s2: f64,
) -> Option<LoadCaseSet> {
    let root = Pointer::root();
    let (motion_reference, statistics) = ship(errors, &root.key("ship"), ship_input);
    let css = cases
        .iter()
        .any(|case| matches!(case, LoadCaseInput::CssAnnex13(_)))
        .then(|| css_particulars(errors, &root.key("ship"), ship_input));
    let dnv = cases
        .iter()
        .any(|case| matches!(case, LoadCaseInput::DnvRules(_)))
        .then(|| dnv_particulars(errors, &root.key("ship"), ship_input));
    let context = ShipContext {
        statistics,
        motion_reference,
        dnv: dnv.flatten(),
        css: css.flatten(),
    };
    let load_cases = load_cases(errors, &root.key("load_cases"), cases, &context);
    let gravity = errors.check(
        &root.key("options").key("gravity_m_s2"),
        Gravity::new(gravity_m_s2),
    );
    Some(LoadCaseSet {
        motion_reference: motion_reference?,
        load_cases: load_cases?,
        gravity: gravity?,
    })
}

/// What the ship gives the load cases.
struct ShipContext {
    statistics: Statistics,
    /// The motion reference point (the default rotation centre of the Noble Denton cases).
    motion_reference: Option<ShipPoint>,
    /// The DNV particulars and the rule frame, when a DNV case needs them and they are valid.
    dnv: Option<(DnvShip, RuleFrame)>,
    /// The CSS particulars and the aft perpendicular's x, when a CSS case needs them and they
    /// are valid.
    css: Option<(CssShip, f64)>,
}

/// A check that records "is required by `<kind>` load cases" at `pointer/<name>` for a
/// particular that is missing, and passes the value on.
fn required_by<'a>(
    errors: &'a mut Errors,
    pointer: &'a Pointer,
    kind: &'a str,
) -> impl FnMut(&str, Option<f64>) -> Option<f64> + 'a {
    move |name, value| {
        if value.is_none() {
            errors.push(
                &pointer.key(name),
                format!("is required by {kind} load cases"),
            );
        }
        value
    }
}

/// The particulars the DNV generator needs, with the rule's defaults, and the rule frame.
fn dnv_particulars(
    errors: &mut Errors,
    pointer: &Pointer,
    ship: &ShipInput,
) -> Option<(DnvShip, RuleFrame)> {
    let mut required = required_by(errors, pointer, "dnv_rules");
    let length = match ship.rule_length_m {
        Some(length) => Some(length),
        None => required("length_pp_m", ship.length_pp_m),
    };
    let breadth = required("breadth_m", ship.breadth_m);
    let depth = required("depth_m", ship.depth_m);
    let block = required("block_coefficient", ship.block_coefficient);
    let draught = required("draught_m", ship.draught_m);
    let aft = required("aft_perpendicular_x_m", ship.aft_perpendicular_x_m);
    drop(required);
    let frame_coordinate = |errors: &mut Errors, name: &str, value: f64| {
        errors
            .check(&pointer.key(name), Coordinate::new(value))
            .map(Coordinate::get)
    };
    let aft = aft.and_then(|aft| frame_coordinate(errors, "aft_perpendicular_x_m", aft));
    let centerline = frame_coordinate(errors, "centerline_y_m", ship.centerline_y_m.unwrap_or(0.0));
    let baseline = frame_coordinate(errors, "baseline_z_m", ship.baseline_z_m.unwrap_or(0.0));
    // A given GM must be positive before the rule's floor of 0.05·B may raise it.
    let given_gm = match ship.gm_m {
        Some(gm) if !errors.has(&pointer.key("gm_m")) => errors
            .check(&pointer.key("gm_m"), Dimension::new(gm))
            .map(|gm| Some(gm.get())),
        Some(_) => None,
        None => Some(None),
    };
    let (length, breadth, depth, block, draught) = (length?, breadth?, depth?, block?, draught?);
    // The rule's defaults: k_r = 0.39·B, GM = 0.07·B, and GM not below 0.05·B.
    let gm = given_gm
        .flatten()
        .unwrap_or(0.07 * breadth)
        .max(0.05 * breadth);
    let built = DnvShip::new(
        length,
        breadth,
        depth,
        block,
        ship.scantling_draught_m.unwrap_or(draught),
        draught,
        ship.roll_radius_of_gyration_m.unwrap_or(0.39 * breadth),
        gm,
        ship.bilge_keels.unwrap_or(true),
    );
    match built {
        // A rejected GM was replaced above only so that every other error is found too.
        Ok(_) if given_gm.is_none() => None,
        Ok(dnv_ship) => Some((
            dnv_ship,
            RuleFrame {
                aft_perpendicular_x: aft?,
                centerline_y: centerline?,
                baseline_z: baseline?,
            },
        )),
        Err(problems) => {
            for (field, problem) in problems {
                let name = match field {
                    DnvShipField::RuleLength if ship.rule_length_m.is_some() => "rule_length_m",
                    DnvShipField::RuleLength => "length_pp_m",
                    DnvShipField::Breadth => "breadth_m",
                    DnvShipField::Depth => "depth_m",
                    DnvShipField::BlockCoefficient => "block_coefficient",
                    DnvShipField::ScantlingDraught if ship.scantling_draught_m.is_some() => {
                        "scantling_draught_m"
                    }
                    DnvShipField::ScantlingDraught | DnvShipField::Draught => "draught_m",
                    DnvShipField::RollRadiusOfGyration => "roll_radius_of_gyration_m",
                    DnvShipField::Gm => "gm_m",
                };
                errors.push_unless_reported(&pointer.key(name), problem.message());
            }
            None
        }
    }
}

/// The particulars a CSS Annex 13 assessment needs, each required.
fn css_particulars(
    errors: &mut Errors,
    pointer: &Pointer,
    ship: &ShipInput,
) -> Option<(CssShip, f64)> {
    let mut required = required_by(errors, pointer, "css_annex13");
    let length = required("length_pp_m", ship.length_pp_m);
    let breadth = required("breadth_m", ship.breadth_m);
    let speed = required("speed_knots", ship.speed_knots);
    let gm = required("gm_m", ship.gm_m);
    let aft = required("aft_perpendicular_x_m", ship.aft_perpendicular_x_m);
    drop(required);
    let aft = aft
        .and_then(|aft| errors.check(&pointer.key("aft_perpendicular_x_m"), Coordinate::new(aft)));
    match CssShip::new(length?, breadth?, speed?, gm?) {
        Ok(css) => Some((css, aft?.get())),
        Err(problems) => {
            for (field, problem) in problems {
                let name = match field {
                    CssShipField::LengthPp => "length_pp_m",
                    CssShipField::Breadth => "breadth_m",
                    CssShipField::SpeedKnots => "speed_knots",
                    CssShipField::Gm => "gm_m",
                };
                errors.push_unless_reported(&pointer.key(name), problem.message());
            }
            None
        }
    }
}

/// Rejects a cargo item whose centre of gravity lies beyond the ship for CSS Annex 13
/// (`docs/css-annex13.md` §2): x/L outside −0.05 … 1.05, at the box's `center_m/x`, else at
/// the geometry as a whole. Checked only once `ship.length_pp_m` and `aft_perpendicular_x_m`
/// are each valid; their own errors are reported at `/ship`.
fn css_positions(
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

/// Whether `items` × `cases` stays within the evaluation cap; records an error if not.
fn within_evaluation_cap(
    errors: &mut Errors,
    (items, noun): (usize, &str),
    cases: usize,
    limits: &RequestCaps,
) -> bool {
    within_cap(
        errors,
        &Pointer::root().key("load_cases"),
        (items, noun),
        (cases, "load cases"),
        limits,
    )
}

/// Whether `items` × `per_item` stays within the evaluation cap; records an error at
/// `pointer` if not.
fn within_cap(
    errors: &mut Errors,
    pointer: &Pointer,
    (items, noun): (usize, &str),
    (per_item, per_item_noun): (usize, &str),
    limits: &RequestCaps,
) -> bool {
    let evaluations = items as u64 * per_item as u64;
    let within = evaluations <= limits.max_evaluations;
    if !within {
        errors.push(
            pointer,
            format!(
                "{items} {noun} × {per_item} {per_item_noun} = {evaluations} evaluations; at most {} are allowed",
                limits.max_evaluations
            ),
        );
    }
    within
}

/// The box parts of a cargo item (0 for points).
fn continuum_parts(item: &CargoInput) -> u64 {
    match &item.geometry {
        GeometryInput::Points(_) => 0,
        GeometryInput::Box(_) => 1,
        GeometryInput::Composite(composite) => composite.parts.len() as u64,
    }
}

/// The mass points a cargo item asks for (0 for a continuum), saturating.
fn requested_mass_points(item: &CargoInput) -> u64 {
    if let GeometryInput::Points(points) = &item.geometry {
        return points.points.len() as u64;
    }
    let parts = continuum_parts(item);
    item.grid.as_ref().map_or(0, |grid| {
        [grid.nx, grid.ny, grid.nz]
            .into_iter()
            .map(u64::from)
            .fold(parts, u64::saturating_mul)
    })
}

fn field_count(load_cases: &[LoadCaseInput]) -> u64 {
    load_cases
        .iter()
        .map(|case| match case {
            LoadCaseInput::MotionCase(_) => 2,
            LoadCaseInput::Instant(_) => 1,
            // Assessed on the cargo's centre of gravity: no mass point is evaluated.
            LoadCaseInput::CssAnnex13(_) => 0,
            LoadCaseInput::NobleDenton(_) | LoadCaseInput::DnvRules(_) => {
                generated_names(case).len() as u64
            }
        })
        .sum()
}

/// The names of the cases a generator load case asks for (unknown DNV names are kept, to be
/// reported by the validation of the case).
fn generated_names(case: &LoadCaseInput) -> Vec<String> {
    match case {
        LoadCaseInput::NobleDenton(_) => noble_denton::CASE_NAMES
            .iter()
            .map(|name| (*name).to_owned())
            .collect(),
        LoadCaseInput::DnvRules(dnv_case) => match &dnv_case.cases {
            Some(names) => names.clone(),
            None => dnv::DnvCase::ALL
                .iter()
                .map(|case| case.name().to_owned())
                .collect(),
        },
        _ => Vec::new(),
    }
}

fn non_empty<T>(errors: &mut Errors, pointer: &Pointer, items: &[T]) {
    if items.is_empty() {
        errors.push(pointer, "must not be empty");
    }
}

fn unique_ids<'a>(errors: &mut Errors, pointer: &Pointer, ids: impl Iterator<Item = &'a str>) {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (index, id) in ids.enumerate() {
        let item_pointer = pointer.index(index);
        let id_pointer = item_pointer.key("id");
        if id.trim().is_empty() {
            errors.push(&id_pointer, "must not be empty");
        } else if id.chars().count() > MAX_ID_CHARS {
            errors.push(
                &id_pointer,
                format!("must be at most {MAX_ID_CHARS} characters"),
            );
        } else if let Some(&first) = seen.get(id) {
            errors.push(
                &id_pointer,
                format!(
                    "duplicates the id of {}",
                    pointer.index(first).key("id").render()
                ),
            );
        } else {
            seen.insert(id, index);
        }
    }
}

fn coordinates(errors: &mut Errors, pointer: &Pointer, value: &Coordinates) -> Option<ShipPoint> {
    vector(
        errors,
        pointer,
        [("x", value.x), ("y", value.y), ("z", value.z)],
        |component| Coordinate::new(component).map(Coordinate::get),
    )
    .map(ShipPoint::from)
}

/// What the request says of the ship's motion statistics.
enum Statistics {
    /// Not given: motion cases cannot be evaluated.
    Absent,
    /// Given with errors, already reported.
    Invalid,
    /// Given and valid.
    Valid(MotionStatistics),
}

fn ship(
    errors: &mut Errors,
    pointer: &Pointer,
    ship: &ShipInput,
) -> (Option<ShipPoint>, Statistics) {
    for (name, value) in [
        ("length_pp_m", ship.length_pp_m),
        ("breadth_m", ship.breadth_m),
        ("depth_m", ship.depth_m),
        ("draught_m", ship.draught_m),
    ] {
        if let Some(value) = value {
            errors.check(&pointer.key(name), Dimension::new(value));
        }
    }
    if let Some(speed) = ship.speed_knots {
        errors.check(
            &pointer.key("speed_knots"),
            quantities::non_negative(speed, 100.0),
        );
    }
    let reference = match &ship.motion_reference_m {
        Some(reference) => coordinates(errors, &pointer.key("motion_reference_m"), reference),
        None => Some(ShipPoint::origin()),
    };
    let statistics = match &ship.motion_statistics {
        None => Statistics::Absent,
        Some(given) => match motion_statistics(errors, &pointer.key("motion_statistics"), given) {
            Some(valid) => Statistics::Valid(valid),
            None => Statistics::Invalid,
        },
    };
    (reference, statistics)
}

/// Accepts a non-negative amplitude: the motion case's factors carry the sign.
fn amplitude(value: f64) -> Result<f64, InvalidQuantity> {
    if value < 0.0 {
        Err(InvalidQuantity::new(
            "must not be negative (an amplitude; the factors carry the sign)",
        ))
    } else {
        Ok(value)
    }
}

fn motion_statistics(
    errors: &mut Errors,
    pointer: &Pointer,
    statistics: &MotionStatisticsInput,
) -> Option<MotionStatistics> {
    let amplitudes = pointer.key("amplitudes");
    let given = &statistics.amplitudes;
    for (name, value) in [
        ("surge_m", given.surge_m),
        ("sway_m", given.sway_m),
        ("heave_m", given.heave_m),
    ] {
        if let Some(value) = value {
            errors.check(
                &amplitudes.key(name),
                quantities::non_negative(value, quantities::MAX_COORDINATE_M),
            );
        }
    }
    if let Some(yaw) = given.yaw_deg {
        errors.check(
            &amplitudes.key("yaw_deg"),
            quantities::non_negative(yaw, 180.0),
        );
    }
    let roll = errors.check(
        &amplitudes.key("roll_deg"),
        amplitude(given.roll_deg).and_then(TiltAngle::from_degrees),
    );
    let pitch = errors.check(
        &amplitudes.key("pitch_deg"),
        amplitude(given.pitch_deg).and_then(TiltAngle::from_degrees),
    );
    let accelerations = pointer.key("accelerations");
    let a = &statistics.accelerations;
    let mut linear = |name: &str, value: f64| {
        errors.check(
            &accelerations.key(name),
            amplitude(value).and_then(LinearAcceleration::new),
        )
    };
    let surge = linear("surge_m_s2", a.surge_m_s2);
    let sway = linear("sway_m_s2", a.sway_m_s2);
    let heave = linear("heave_m_s2", a.heave_m_s2);
    let mut angular = |name: &str, value: f64| {
        errors.check(
            &accelerations.key(name),
            amplitude(value).and_then(AngularAcceleration::new),
        )
    };
    let roll_acceleration = angular("roll_rad_s2", a.roll_rad_s2);
    let pitch_acceleration = angular("pitch_rad_s2", a.pitch_rad_s2);
    let yaw_acceleration = angular("yaw_rad_s2", a.yaw_rad_s2);
    Some(MotionStatistics {
        roll_amplitude: roll?,
        pitch_amplitude: pitch?,
        surge_acceleration: surge?,
        sway_acceleration: sway?,
        heave_acceleration: heave?,
        roll_acceleration: roll_acceleration?,
        pitch_acceleration: pitch_acceleration?,
        yaw_acceleration: yaw_acceleration?,
    })
}

fn load_cases(
    errors: &mut Errors,
    pointer: &Pointer,
    cases: &[LoadCaseInput],
    context: &ShipContext,
) -> Option<Vec<LoadCase>> {
    non_empty(errors, pointer, cases);
    unique_ids(errors, pointer, cases.iter().map(LoadCaseInput::id));
    unique_labels(errors, pointer, cases);
    let converted: Vec<Option<LoadCase>> = cases
        .iter()
        .enumerate()
        .map(|(index, case)| load_case(errors, &pointer.index(index), case, context))
        .collect();
    converted.into_iter().collect()
}

/// Result labels (`<id>`, `<id>_1`, `<id>_2`) must identify one result each.
fn unique_labels(errors: &mut Errors, pointer: &Pointer, cases: &[LoadCaseInput]) {
    let mut labels: HashMap<String, usize> = HashMap::new();
    for (index, case) in cases.iter().enumerate() {
        let own: Vec<String> = match case {
            LoadCaseInput::MotionCase(_) => {
                vec![format!("{}_1", case.id()), format!("{}_2", case.id())]
            }
            LoadCaseInput::Instant(_) | LoadCaseInput::CssAnnex13(_) => vec![case.id().to_owned()],
            LoadCaseInput::NobleDenton(_) | LoadCaseInput::DnvRules(_) => generated_names(case)
                .iter()
                .map(|name| format!("{}:{name}", case.id()))
                .collect(),
        };
        for label in own {
            match labels.get(&label) {
                Some(&first) if first != index && cases[first].id() != case.id() => errors.push(
                    &pointer.index(index).key("id"),
                    format!(
                        "its result label `{label}` is also a label of {}",
                        pointer.index(first).render()
                    ),
                ),
                _ => {
                    labels.entry(label).or_insert(index);
                }
            }
        }
    }
}

fn load_case(
    errors: &mut Errors,
    pointer: &Pointer,
    case: &LoadCaseInput,
    context: &ShipContext,
) -> Option<LoadCase> {
    let statistics = &context.statistics;
    let source = match case {
        LoadCaseInput::NobleDenton(nd) => {
            let defaults = noble_denton::Criteria::of_class(nd.vessel_class.into());
            let criteria = noble_denton::Criteria::new(
                nd.roll_deg.unwrap_or(defaults.roll_deg),
                nd.pitch_deg.unwrap_or(defaults.pitch_deg),
                nd.roll_period_s.unwrap_or(defaults.roll_period_s),
                nd.pitch_period_s.unwrap_or(defaults.pitch_period_s),
                nd.heave_g.unwrap_or(defaults.heave_g),
            )
            .map_err(|problems| {
                for (field, problem) in problems {
                    errors.push(&pointer.key(field.name()), problem.message());
                }
            })
            .ok();
            let rotation_center = match &nd.rotation_center_m {
                Some(center) => coordinates(errors, &pointer.key("rotation_center_m"), center),
                None => context.motion_reference,
            };
            Some(LoadCaseSource::Rule(RuleCase::NobleDenton {
                criteria: criteria?,
                rotation_center: rotation_center?,
                heave: nd.heave_direction.into(),
            }))
        }
        LoadCaseInput::DnvRules(dnv_case) => {
            let names_pointer = pointer.key("cases");
            let mut cases = Vec::new();
            let mut valid = true;
            for (index, name) in generated_names(case).iter().enumerate() {
                match dnv::DnvCase::from_name(name) {
                    Some(found) if cases.contains(&found) => {
                        valid = false;
                        errors.push(
                            &names_pointer.index(index),
                            format!("`{name}` is asked for twice"),
                        );
                    }
                    Some(found) => cases.push(found),
                    None => {
                        valid = false;
                        errors.push(
                            &names_pointer.index(index),
                            format!(
                                "unknown case `{name}`; expected one of {}",
                                dnv::DnvCase::ALL.map(dnv::DnvCase::name).join(", ")
                            ),
                        );
                    }
                }
            }
            if dnv_case.cases.as_ref().is_some_and(Vec::is_empty) {
                valid = false;
                errors.push(
                    &names_pointer,
                    "must not be empty (leave it out for all 22 cases)",
                );
            }
            let scenario_factor = errors.check(
                &pointer.key("scenario_factor"),
                quantities::positive(dnv_case.scenario_factor, 0.01, 2.0),
            );
            // The particulars' errors are reported at /ship by dnv_particulars.
            let (ship, frame) = context.dnv?;
            valid.then_some(())?;
            Some(LoadCaseSource::Rule(RuleCase::Dnv {
                ship,
                restriction: dnv_case.service_restriction.into(),
                scenario_factor: scenario_factor?,
                cases,
                frame,
            }))
        }
        LoadCaseInput::CssAnnex13(css) => {
            let vertical_factor = errors.check(
                &pointer.key("vertical_factor"),
                quantities::non_negative(css.vertical_factor, 1.0),
            );
            if css.short_voyage && css.method == CssMethodInput::BalanceOfForces {
                errors.push(
                    &pointer.key("short_voyage"),
                    "applies to the alternative method only (Appendix 4's factor 1.15)",
                );
            }
            let significant_wave_height = css
                .significant_wave_height_m
                .map(|height| {
                    errors.check(
                        &pointer.key("significant_wave_height_m"),
                        quantities::positive(height, 0.01, 30.0),
                    )
                })
                .map_or(Some(None), |height| height.map(Some));
            // The particulars' errors are reported at /ship by css_particulars.
            let (ship, aft_perpendicular_x) = context.css?;
            Some(LoadCaseSource::CssAnnex13(CssCase {
                ship,
                aft_perpendicular_x,
                options: CssOptions {
                    method: css.method.into(),
                    vertical_factor: vertical_factor?,
                    short_voyage: css.short_voyage,
                },
                significant_wave_height: significant_wave_height?,
                rounding: css.rounding.into(),
            }))
        }
        LoadCaseInput::Instant(instant) => {
            let roll = errors.check(
                &pointer.key("roll_deg"),
                TiltAngle::from_degrees(instant.roll_deg),
            );
            let pitch = errors.check(
                &pointer.key("pitch_deg"),
                TiltAngle::from_degrees(instant.pitch_deg),
            );
            let acceleration = pointer.key("acceleration");
            let given = &instant.acceleration;
            let linear_acceleration = vector(
                errors,
                &acceleration,
                [
                    ("surge_m_s2", given.surge_m_s2),
                    ("sway_m_s2", given.sway_m_s2),
                    ("heave_m_s2", given.heave_m_s2),
                ],
                |value| LinearAcceleration::new(value).map(LinearAcceleration::get),
            );
            let angular_acceleration = vector(
                errors,
                &acceleration,
                [
                    ("roll_rad_s2", given.roll_rad_s2),
                    ("pitch_rad_s2", given.pitch_rad_s2),
                    ("yaw_rad_s2", given.yaw_rad_s2),
                ],
                |value| AngularAcceleration::new(value).map(AngularAcceleration::get),
            );
            let rates = &instant.angular_velocity;
            let angular_velocity = vector(
                errors,
                &pointer.key("angular_velocity"),
                [
                    ("roll_rad_s", rates.roll_rad_s),
                    ("pitch_rad_s", rates.pitch_rad_s),
                    ("yaw_rad_s", rates.yaw_rad_s),
                ],
                |value| AngularVelocity::new(value).map(AngularVelocity::get),
            );
            Some(LoadCaseSource::Instant(RigidBodyState {
                roll: roll?,
                pitch: pitch?,
                linear_acceleration: linear_acceleration?,
                angular_acceleration: angular_acceleration?,
                angular_velocity: angular_velocity?,
            }))
        }
        LoadCaseInput::MotionCase(motion_case) => {
            let factors = pointer.key("factors");
            let f = &motion_case.factors;
            let mut factor = |axis: &str, name: &str, value: f64| {
                errors.check(&factors.key(axis).key(name), CombinationFactor::new(value))
            };
            let longitudinal = (
                factor("x", "surge", f.x.surge),
                factor("x", "pitch", f.x.pitch),
                factor("x", "yaw", f.x.yaw),
                factor("x", "gravity", f.x.gravity),
            );
            let transverse = (
                factor("y", "sway", f.y.sway),
                factor("y", "roll", f.y.roll),
                factor("y", "yaw", f.y.yaw),
                factor("y", "gravity", f.y.gravity),
            );
            let vertical = (
                factor("z", "heave", f.z.heave),
                factor("z", "roll", f.z.roll),
                factor("z", "pitch", f.z.pitch),
            );
            let statistics = match statistics {
                Statistics::Valid(statistics) => Some(statistics.clone()),
                Statistics::Invalid => None,
                Statistics::Absent => errors.reject(
                    pointer,
                    "a motion case needs ship.motion_statistics, which the request does not give",
                ),
            };
            if let Some(statistics) = &statistics {
                // θe = C_xG·Θ and φe = C_yG·Φ are angles of the gravity vector; past 90° the
                // weight would point up.
                for (axis, factor, amplitude) in [
                    ("x", longitudinal.3, statistics.pitch_amplitude),
                    ("y", transverse.3, statistics.roll_amplitude),
                ] {
                    let Some(factor) = factor else { continue };
                    let angle = (factor.get() * amplitude.radians()).to_degrees();
                    if angle.abs() >= 90.0 {
                        errors.push(
                            &factors.key(axis).key("gravity"),
                            format!(
                                "gives a gravity angle of {angle:.1}°; it must stay within ±90°"
                            ),
                        );
                    }
                }
            }
            Some(LoadCaseSource::MotionCase {
                factors: CombinationFactors {
                    longitudinal: LongitudinalFactors {
                        surge: longitudinal.0?,
                        pitch: longitudinal.1?,
                        yaw: longitudinal.2?,
                        gravity: longitudinal.3?,
                    },
                    transverse: TransverseFactors {
                        sway: transverse.0?,
                        roll: transverse.1?,
                        yaw: transverse.2?,
                        gravity: transverse.3?,
                    },
                    vertical: VerticalFactors {
                        heave: vertical.0?,
                        roll: vertical.1?,
                        pitch: vertical.2?,
                    },
                },
                statistics: statistics?,
            })
        }
    }?;
    Some(LoadCase {
        id: case.id().to_owned(),
        source,
    })
}

/// Three components of `object`, each validated by `parse`, as one vector.
fn vector(
    errors: &mut Errors,
    object: &Pointer,
    components: [(&str, f64); 3],
    parse: impl Fn(f64) -> Result<f64, InvalidQuantity>,
) -> Option<ShipVector> {
    let [x, y, z] = components.map(|(name, value)| errors.check(&object.key(name), parse(value)));
    Some(ShipVector::new(x?, y?, z?))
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

/// What the rest of a request asks of each cargo item.
struct CargoNeeds {
    include_mass_points: bool,
    /// Some load case is a CSS Annex 13 assessment: a stowage level is required.
    stowage: bool,
    /// CS = MSL / safety factor on direct loads.
    safety_factor: Option<f64>,
}

fn cargo_item(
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
        && securing.devices.len() > MAX_DEVICES_PER_CARGO
    {
        errors.push(
            &pointer.key("securing").key("devices"),
            format!("must hold at most {MAX_DEVICES_PER_CARGO} devices"),
        );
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
            let securing_pointer = pointer.key("securing");
            let devices_pointer = securing_pointer.key("devices");
            unique_ids(
                errors,
                &devices_pointer,
                securing.devices.iter().map(|device| device.id.as_str()),
            );
            let devices: Vec<Option<Device>> = securing
                .devices
                .iter()
                .enumerate()
                .map(|(index, device)| {
                    securing_device(
                        errors,
                        &devices_pointer.index(index),
                        device,
                        cargo.footprint(),
                    )
                })
                .collect();
            let devices = devices.into_iter().collect::<Option<Vec<_>>>()?;
            Some(cargo.with_securing(Securing {
                devices,
                safety_factor: needs.safety_factor?,
            }))
        }
    }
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

fn securing_device(
    errors: &mut Errors,
    pointer: &Pointer,
    device: &DeviceInput,
    footprint: &Footprint,
) -> Option<Device> {
    let geometry = match (&device.cargo_point_m, &device.deck_point_m, &device.angles) {
        (Some(cargo_point), Some(deck_point), None) => {
            let cargo_point = coordinates(errors, &pointer.key("cargo_point_m"), cargo_point);
            let deck_point = coordinates(errors, &pointer.key("deck_point_m"), deck_point);
            Some(DeviceGeometry::Points {
                cargo_point: cargo_point?,
                deck_point: deck_point?,
            })
        }
        (None, None, Some(angles)) => Some(DeviceGeometry::Angles(device_angles(angles))),
        (None, None, None) => errors.reject(
            pointer,
            "needs its geometry: cargo_point_m with deck_point_m, or angles",
        ),
        (Some(_), None, None) => errors.reject(
            &pointer.key("deck_point_m"),
            "is required with cargo_point_m",
        ),
        (None, Some(_), None) => errors.reject(
            &pointer.key("cargo_point_m"),
            "is required with deck_point_m",
        ),
        (_, _, Some(_)) => errors.reject(
            &pointer.key("angles"),
            "give either angles or cargo_point_m with deck_point_m, not both",
        ),
    };
    let strength = match (device.msl_kn, device.breaking_strength_kn, device.kind) {
        (Some(msl), None, None) => Some(Strength::Msl(msl)),
        (None, Some(breaking), Some(kind)) => Some(Strength::Breaking(breaking, kind.into())),
        (None, Some(_), None) => errors.reject(
            &pointer.key("kind"),
            "is required with breaking_strength_kn",
        ),
        (None, None, Some(_)) => errors.reject(
            &pointer.key("breaking_strength_kn"),
            "is required with kind",
        ),
        (None, None, None) => errors.reject(
            pointer,
            "needs its strength: msl_kn, or breaking_strength_kn with kind",
        ),
        (Some(_), _, _) => errors.reject(
            &pointer.key("msl_kn"),
            "give either msl_kn or breaking_strength_kn with kind, not both",
        ),
    };
    let built = match (strength?, geometry?) {
        (Strength::Msl(msl), geometry) => Device::new(msl, geometry, footprint),
        (Strength::Breaking(breaking, kind), geometry) => {
            Device::from_breaking_strength(breaking, kind, geometry, footprint)
        }
    };
    built
        .map_err(|error| {
            let angles = pointer.key("angles");
            let field = match error.field {
                DeviceField::Msl => pointer.key("msl_kn"),
                DeviceField::BreakingStrength => pointer.key("breaking_strength_kn"),
                DeviceField::CargoPoint => pointer.key("cargo_point_m"),
                DeviceField::DeckPoint => pointer.key("deck_point_m"),
                DeviceField::VerticalAngle => angles.key("vertical_deg"),
                DeviceField::HorizontalAngle => angles.key("horizontal_deg"),
                DeviceField::TippingLever => angles.key("tipping_lever_m"),
            };
            errors.push(&field, error.problem.message());
        })
        .ok()
}

/// How a device's strength is given.
enum Strength {
    Msl(f64),
    Breaking(f64, DeviceKind),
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
