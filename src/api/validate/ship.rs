//! The ship: its motion reference point and statistics, and the particulars the CSS and DNV
//! load cases need.

use seafast_engine::ShipPoint;
use seafast_engine::css::accelerations::{CssShip, CssShipField};
use seafast_engine::quantities::{
    self, AngularAcceleration, Coordinate, Dimension, InvalidQuantity, LinearAcceleration,
    TiltAngle,
};
use seafast_engine::sources::motion_case::MotionStatistics;
use seafast_engine::sources::rules::RuleFrame;
use seafast_engine::sources::rules::dnv::{self, DnvParticulars, DnvShip, DnvShipField};

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{LoadCaseInput, MotionStatisticsInput, ShipInput};

use super::coordinates;

/// What the ship gives the load cases.
pub(super) struct ShipContext {
    pub(super) statistics: Statistics,
    /// The motion reference point (the default rotation centre of the Noble Denton cases).
    pub(super) motion_reference: Option<ShipPoint>,
    /// The DNV particulars and the rule frame, when a DNV case needs them and they are valid.
    pub(super) dnv: Option<(DnvShip, RuleFrame)>,
    /// The CSS particulars and the aft perpendicular's x, when a CSS case needs them and they
    /// are valid.
    pub(super) css: Option<(CssShip, f64)>,
}

/// The ship, validated once for all load cases: the particulars of the CSS and DNV cases only
/// when such a case is asked for (a missing one is an error only then).
pub(super) fn context(
    errors: &mut Errors,
    pointer: &Pointer,
    ship_input: &ShipInput,
    cases: &[LoadCaseInput],
) -> ShipContext {
    let (motion_reference, statistics) = ship(errors, pointer, ship_input);
    let css = cases
        .iter()
        .any(|case| matches!(case, LoadCaseInput::CssAnnex13(_)))
        .then(|| css_particulars(errors, pointer, ship_input));
    let dnv = cases
        .iter()
        .any(|case| matches!(case, LoadCaseInput::DnvRules(_)))
        .then(|| dnv_particulars(errors, pointer, ship_input));
    ShipContext {
        statistics,
        motion_reference,
        dnv: dnv.flatten(),
        css: css.flatten(),
    }
}

/// What the request says of the ship's motion statistics.
pub(super) enum Statistics {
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
    let gm = dnv::rule_gm(breadth, given_gm.flatten());
    let built = DnvShip::new(&DnvParticulars {
        rule_length_m: length,
        breadth_m: breadth,
        depth_m: depth,
        block_coefficient: block,
        scantling_draught_m: ship.scantling_draught_m.unwrap_or(draught),
        draught_m: draught,
        roll_radius_of_gyration_m: dnv::rule_roll_radius_of_gyration(
            breadth,
            ship.roll_radius_of_gyration_m,
        ),
        gm_m: gm,
        bilge_keels: ship.bilge_keels.unwrap_or(true),
    });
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

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::super::testing::{error, run, wire};
    use super::*;

    /// A 100 m × 20 m ship with every particular the rules need.
    fn particulars() -> serde_json::Value {
        json!({"length_pp_m": 100.0, "breadth_m": 20.0, "depth_m": 10.0, "draught_m": 6.0,
            "block_coefficient": 0.7, "speed_knots": 12.0, "gm_m": 2.0,
            "aft_perpendicular_x_m": -5.0})
    }

    #[test]
    fn an_empty_ship_is_at_the_origin_without_statistics() {
        let ship_input: ShipInput = wire(json!({}));
        let root = Pointer::root();
        let pointer = root.key("ship");
        let ((reference, statistics), errors) = run(|errors| ship(errors, &pointer, &ship_input));
        assert_eq!(reference, Some(ShipPoint::origin()));
        assert!(matches!(statistics, Statistics::Absent));
        assert!(errors.is_empty());
    }

    #[test]
    fn given_particulars_are_checked_even_when_no_case_needs_them() {
        let ship_input: ShipInput = wire(json!({"breadth_m": -1.0, "speed_knots": 200.0,
            "motion_reference_m": {"x": 0.0, "y": 0.0, "z": 2.0e4}}));
        let root = Pointer::root();
        let pointer = root.key("ship");
        let ((reference, _), errors) = run(|errors| ship(errors, &pointer, &ship_input));
        assert_eq!(reference, None);
        assert_eq!(
            errors,
            [
                error("/ship/breadth_m", "must be greater than 0"),
                error("/ship/speed_knots", "must be between 0 and 100"),
                error(
                    "/ship/motion_reference_m/z",
                    "must be between -10000 and 10000"
                ),
            ]
        );
    }

    #[test]
    fn motion_amplitudes_are_non_negative_tilts() {
        let statistics: MotionStatisticsInput = wire(json!({
            "amplitudes": {"roll_deg": -5.0, "pitch_deg": 95.0},
            "accelerations": {"surge_m_s2": 1.0, "sway_m_s2": 1.0, "heave_m_s2": -1.0,
                "roll_rad_s2": 0.1, "pitch_rad_s2": 0.1, "yaw_rad_s2": 0.0},
        }));
        let root = Pointer::root();
        let ship_pointer = root.key("ship");
        let pointer = ship_pointer.key("motion_statistics");
        let (valid, errors) = run(|errors| motion_statistics(errors, &pointer, &statistics));
        assert!(valid.is_none());
        let amplitude_message = "must not be negative (an amplitude; the factors carry the sign)";
        assert_eq!(
            errors,
            [
                error(
                    "/ship/motion_statistics/amplitudes/roll_deg",
                    amplitude_message
                ),
                error(
                    "/ship/motion_statistics/amplitudes/pitch_deg",
                    "must be greater than -90 and less than 90 (degrees)"
                ),
                error(
                    "/ship/motion_statistics/accelerations/heave_m_s2",
                    amplitude_message
                ),
            ]
        );
    }

    #[test]
    fn valid_motion_statistics_pass() {
        let statistics: MotionStatisticsInput = wire(json!({
            "amplitudes": {"roll_deg": 20.0, "pitch_deg": 5.0},
            "accelerations": {"surge_m_s2": 1.0, "sway_m_s2": 2.0, "heave_m_s2": 3.0,
                "roll_rad_s2": 0.1, "pitch_rad_s2": 0.2, "yaw_rad_s2": 0.0},
        }));
        let root = Pointer::root();
        let ship_pointer = root.key("ship");
        let pointer = ship_pointer.key("motion_statistics");
        let (valid, errors) = run(|errors| motion_statistics(errors, &pointer, &statistics));
        assert!(errors.is_empty());
        let valid = valid.expect("valid statistics");
        assert_eq!(valid.roll_amplitude.radians(), 20.0_f64.to_radians());
        assert_eq!(valid.heave_acceleration.get(), 3.0);
    }

    #[test]
    fn css_cases_require_five_particulars() {
        let ship_input: ShipInput = wire(json!({}));
        let root = Pointer::root();
        let pointer = root.key("ship");
        let (css, errors) = run(|errors| css_particulars(errors, &pointer, &ship_input));
        assert!(css.is_none());
        let required = "is required by css_annex13 load cases";
        assert_eq!(
            errors,
            [
                error("/ship/length_pp_m", required),
                error("/ship/breadth_m", required),
                error("/ship/speed_knots", required),
                error("/ship/gm_m", required),
                error("/ship/aft_perpendicular_x_m", required),
            ]
        );
        let ship_input: ShipInput = wire(particulars());
        let (css, errors) = run(|errors| css_particulars(errors, &pointer, &ship_input));
        assert!(errors.is_empty());
        let (css_ship, aft) = css.expect("valid particulars");
        assert_eq!(css_ship, CssShip::new(100.0, 20.0, 12.0, 2.0).unwrap());
        assert_eq!(aft, -5.0);
    }

    #[test]
    fn dnv_cases_require_six_particulars() {
        let ship_input: ShipInput = wire(json!({}));
        let root = Pointer::root();
        let pointer = root.key("ship");
        let (dnv, errors) = run(|errors| dnv_particulars(errors, &pointer, &ship_input));
        assert!(dnv.is_none());
        let required = "is required by dnv_rules load cases";
        assert_eq!(
            errors,
            [
                error("/ship/length_pp_m", required),
                error("/ship/breadth_m", required),
                error("/ship/depth_m", required),
                error("/ship/block_coefficient", required),
                error("/ship/draught_m", required),
                error("/ship/aft_perpendicular_x_m", required),
            ]
        );
    }

    #[test]
    fn dnv_defaults_follow_the_rule() {
        let root = Pointer::root();
        let pointer = root.key("ship");
        let mut given = particulars();
        given.as_object_mut().unwrap().remove("gm_m");
        let ship_input: ShipInput = wire(given);
        let (dnv, errors) = run(|errors| dnv_particulars(errors, &pointer, &ship_input));
        assert!(errors.is_empty());
        let (dnv_ship, frame) = dnv.expect("valid particulars");
        // B = 20 m: k_r = 0.39·B = 7.8 m, GM = 0.07·B = 1.4 m; T_SC = T = 6 m; bilge keels.
        let defaults = DnvParticulars {
            rule_length_m: 100.0,
            breadth_m: 20.0,
            depth_m: 10.0,
            block_coefficient: 0.7,
            scantling_draught_m: 6.0,
            draught_m: 6.0,
            roll_radius_of_gyration_m: 0.39 * 20.0,
            gm_m: 0.07 * 20.0,
            bilge_keels: true,
        };
        let expected = DnvShip::new(&defaults);
        assert_eq!(dnv_ship, expected.unwrap());
        assert_eq!(
            frame,
            RuleFrame {
                aft_perpendicular_x: -5.0,
                centerline_y: 0.0,
                baseline_z: 0.0,
            }
        );
        // A given GM below 0.05·B = 1 m is raised to it.
        let mut given = particulars();
        given["gm_m"] = json!(0.5);
        let ship_input: ShipInput = wire(given);
        let (dnv, _) = run(|errors| dnv_particulars(errors, &pointer, &ship_input));
        let expected = DnvShip::new(&DnvParticulars {
            gm_m: 1.0,
            ..defaults
        });
        assert_eq!(dnv.map(|(ship, _)| ship), Some(expected.unwrap()));
    }

    #[test]
    fn dnv_errors_point_at_the_field_given() {
        let root = Pointer::root();
        let pointer = root.key("ship");
        let mut given = particulars();
        given["rule_length_m"] = json!(5.0);
        given["gm_m"] = json!(-1.0);
        let ship_input: ShipInput = wire(given);
        let (dnv, errors) = run(|errors| dnv_particulars(errors, &pointer, &ship_input));
        assert!(dnv.is_none());
        // The rule length is `rule_length_m` when given (else `length_pp_m`); a negative GM is
        // rejected before the rule's floor could hide it.
        assert_eq!(
            errors,
            [
                error("/ship/gm_m", "must be greater than 0"),
                error("/ship/rule_length_m", "must be at least 10"),
            ]
        );
    }
}
