//! Validating constructors: wire types in, engine types out, every error collected with the
//! JSON pointer of its field ("parse, don't validate": the engine never sees a bad value).

use std::collections::HashMap;

use crate::engine::analysis::{LabelledField, LoadCase, LoadCaseSource, expand};
use crate::engine::cargo::Cargo;
use crate::engine::distribution::{MassDistribution, MassPoint, UniformBox};
use crate::engine::footprint::Footprint;
use crate::engine::instant::RigidBodyState;
use crate::engine::motion_case::{
    CombinationFactors, LongitudinalFactors, MotionStatistics, TransverseFactors, VerticalFactors,
};
use crate::engine::quantities::{
    self, AngularAcceleration, AngularVelocity, CombinationFactor, Coordinate, Dimension,
    FrictionCoefficient, Gravity, GridCounts, InvalidQuantity, LinearAcceleration, Mass, TiltAngle,
};
use crate::engine::{ShipPoint, ShipVector};

use super::error::{ApiError, Errors, Pointer};
use super::wire::{
    AccelerationRequest, AnalysisRequest, BoxInput, CargoInput, Coordinates, FootprintInput,
    GeometryInput, LoadCaseInput, MotionStatisticsInput, ShipInput,
};

/// Longest accepted id, in characters.
const MAX_ID_CHARS: usize = 256;

/// How many mass points a continuum box part counts for in the work budget: integrating a
/// part that the lift-off plane crosses costs about as much as summing this many points
/// (measured: 19 µs against 7.8 ns per point, `cargo bench --bench engine -- lift-off`).
pub const CONTINUUM_PART_WORK: u64 = 2_500;

/// Caps on the work one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Most mass points over all cargo items of one request.
    pub max_mass_points: u64,
    /// Most per-point result rows (mass points × load-case extremes) of one request.
    pub max_mass_point_rows: u64,
    /// Most cargo items × load cases (or points × load cases) of one request.
    pub max_evaluations: u64,
    /// Most work units of one request: Σ over cargo items of (mass points, or
    /// [`CONTINUUM_PART_WORK`] per continuum box part) × load-case extremes. It bounds the
    /// worst case, where mass lifts off in every case and each point is summed.
    pub max_work_units: u64,
}

impl Default for Limits {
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
pub struct Motions {
    /// The ship's motion reference point, in m.
    pub motion_reference: ShipPoint,
    /// Load cases, in request order.
    pub load_cases: Vec<LoadCase>,
    /// Gravity.
    pub gravity: Gravity,
}

impl Motions {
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
pub struct Analysis {
    /// Cargo ids, in request order.
    pub cargo_ids: Vec<String>,
    /// Cargo items, in request order.
    pub cargo: Vec<Cargo>,
    /// Load cases and what they need.
    pub motions: Motions,
    /// Whether to return per-point loads.
    pub include_mass_points: bool,
}

/// A validated acceleration request.
#[derive(Debug)]
pub struct Accelerations {
    /// Point ids and positions, in request order.
    pub points: Vec<(String, ShipPoint)>,
    /// Load cases and what they need.
    pub motions: Motions,
}

/// Validates an analysis request against `limits`.
pub fn analysis(request: &AnalysisRequest, limits: &Limits) -> Result<Analysis, ApiError> {
    let mut errors = Errors::default();
    let root = Pointer::root();
    let motions = motions(
        &mut errors,
        &request.ship,
        &request.load_cases,
        request.options.gravity_m_s2,
    );
    let include_mass_points = request.options.include_mass_points;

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
    let work = request
        .cargo
        .iter()
        .map(|item| match requested_mass_points(item) {
            0 => continuum_parts(item).saturating_mul(CONTINUUM_PART_WORK),
            points => points,
        })
        .fold(0, u64::saturating_add)
        .saturating_mul(fields);
    // One complaint about size is enough: the work follows from the mass points.
    if within_caps && work > limits.max_work_units {
        within_caps = false;
        errors.push(
            &cargo_pointer,
            format!(
                "needs up to {work} work units (mass points, or {CONTINUUM_PART_WORK} per continuum box, × load-case extremes); at most {} are allowed",
                limits.max_work_units
            ),
        );
    }
    let cargo: Vec<Option<Cargo>> = if within_caps {
        request
            .cargo
            .iter()
            .enumerate()
            .map(|(index, item)| {
                cargo_item(
                    &mut errors,
                    &cargo_pointer.index(index),
                    item,
                    include_mass_points,
                )
            })
            .collect()
    } else {
        vec![None]
    };

    let valid = (|| {
        Some(Analysis {
            cargo_ids: request.cargo.iter().map(|item| item.id.clone()).collect(),
            cargo: cargo.into_iter().collect::<Option<Vec<_>>>()?,
            motions: motions?,
            include_mass_points,
        })
    })();
    errors.finish(valid)
}

/// Validates an acceleration request against `limits`.
pub fn accelerations(
    request: &AccelerationRequest,
    limits: &Limits,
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

/// The ship, load cases and gravity, validated together (motion cases need the ship's
/// statistics).
fn motions(
    errors: &mut Errors,
    ship_input: &ShipInput,
    cases: &[LoadCaseInput],
    gravity_m_s2: f64,
) -> Option<Motions> {
    let root = Pointer::root();
    let (motion_reference, statistics) = ship(errors, &root.key("ship"), ship_input);
    let load_cases = load_cases(errors, &root.key("load_cases"), cases, &statistics);
    let gravity = errors.check(
        &root.key("options").key("gravity_m_s2"),
        Gravity::new(gravity_m_s2),
    );
    Some(Motions {
        motion_reference: motion_reference?,
        load_cases: load_cases?,
        gravity: gravity?,
    })
}

/// Whether `items` × `cases` stays within the evaluation cap; records an error if not.
fn within_evaluation_cap(
    errors: &mut Errors,
    (items, noun): (usize, &str),
    cases: usize,
    limits: &Limits,
) -> bool {
    let evaluations = items as u64 * cases as u64;
    let within = evaluations <= limits.max_evaluations;
    if !within {
        errors.push(
            &Pointer::root().key("load_cases"),
            format!(
                "{items} {noun} × {cases} load cases = {evaluations} evaluations; at most {} are allowed",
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
        })
        .sum()
}

fn non_empty<T>(errors: &mut Errors, pointer: &Pointer, items: &[T]) {
    if items.is_empty() {
        errors.push(pointer, "must not be empty");
    }
}

fn unique_ids<'a>(errors: &mut Errors, pointer: &Pointer, ids: impl Iterator<Item = &'a str>) {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (index, id) in ids.enumerate() {
        let id_pointer = pointer.index(index).key("id");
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
                    pointer.index(first).key("id").as_str()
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
    statistics: &Statistics,
) -> Option<Vec<LoadCase>> {
    non_empty(errors, pointer, cases);
    unique_ids(errors, pointer, cases.iter().map(LoadCaseInput::id));
    unique_labels(errors, pointer, cases);
    let converted: Vec<Option<LoadCase>> = cases
        .iter()
        .enumerate()
        .map(|(index, case)| load_case(errors, &pointer.index(index), case, statistics))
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
            LoadCaseInput::Instant(_) => vec![case.id().to_owned()],
        };
        for label in own {
            match labels.get(&label) {
                Some(&first) if first != index && cases[first].id() != case.id() => errors.push(
                    &pointer.index(index).key("id"),
                    format!(
                        "its result label `{label}` is also a label of {}",
                        pointer.index(first).as_str()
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
    statistics: &Statistics,
) -> Option<LoadCase> {
    let source = match case {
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
                Statistics::Absent => {
                    errors.push(pointer, "a motion case needs ship.motion_statistics, which the request does not give");
                    None
                }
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

fn cargo_item(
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
