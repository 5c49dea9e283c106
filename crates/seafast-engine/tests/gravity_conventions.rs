//! The worked example of docs/model.md §3.3: the static part of each load-case source at roll
//! φ = 20° and pitch θ = 10°, g = 9.81 m/s², against the numbers derived there by hand.
//!
//! sin 20° = 0.3420201, cos 20° = 0.9396926, sin 10° = 0.1736482, cos 10° = 0.9848078.

use approx::assert_relative_eq;
use seafast_engine::fixtures::DNV_TEST_VECTOR_SHIP;
use seafast_engine::quantities::{CombinationFactor, Gravity, TiltAngle};
use seafast_engine::sources::instant::RigidBodyState;
use seafast_engine::sources::motion_case::{
    CombinationFactors, Extreme, LongitudinalFactors, MotionStatistics, TransverseFactors,
};
use seafast_engine::sources::rules::RuleFrame;
use seafast_engine::sources::rules::dnv::{self, DnvCase, DnvMotions, DnvShip};
use seafast_engine::sources::rules::noble_denton::{self, Criteria, HeaveDirection};
use seafast_engine::{ShipPoint, ShipVector};

const G: Gravity = Gravity::STANDARD;

fn degrees(value: f64) -> TiltAngle {
    TiltAngle::from_degrees(value).unwrap()
}

#[test]
fn an_instant_pushes_to_starboard_and_forward_with_magnitude_g() {
    // g·(sin θ, −cos θ·sin φ, −cos θ·cos φ) = (9.81·0.1736482, −9.81·0.9848078·0.3420201,
    // −9.81·0.9848078·0.9396926) = (1.703489, −3.304244, −9.078337), |·| = 9.81.
    let state = RigidBodyState {
        roll: degrees(20.0),
        pitch: degrees(10.0),
        ..RigidBodyState::default()
    };
    let gravity = state.field(ShipPoint::origin(), G).gravity();
    let expected = ShipVector::new(1.703489, -3.304244, -9.078337);
    assert_relative_eq!(gravity, expected, epsilon = 1e-6);
    assert_relative_eq!(gravity.norm(), 9.81, epsilon = 1e-12);
}

#[test]
fn a_motion_case_pushes_to_port_and_aft_and_is_longer_than_g() {
    // Φ = 20°, Θ = 10°, C_yG = C_xG = 1, every other factor 0, extreme 1:
    // (−g·sin θe, g·sin φe, −g·cos φe·cos θe) = (−1.703489, 3.355218, −9.078337);
    // |·| = g·√(1 + sin²θe·sin²φe) = 9.81·√(1 + 0.0301537·0.1169778) = 9.81·√1.0035273
    // = 9.827286.
    let statistics = MotionStatistics {
        roll_amplitude: degrees(20.0),
        pitch_amplitude: degrees(10.0),
        ..MotionStatistics::default()
    };
    let one = CombinationFactor::new(1.0).unwrap();
    let factors = CombinationFactors {
        longitudinal: LongitudinalFactors {
            gravity: one,
            ..LongitudinalFactors::default()
        },
        transverse: TransverseFactors {
            gravity: one,
            ..TransverseFactors::default()
        },
        ..CombinationFactors::default()
    };
    let field = factors.field(&statistics, Extreme::First, ShipPoint::origin(), G);
    let expected = ShipVector::new(-1.703489, 3.355218, -9.078337);
    assert_relative_eq!(field.gravity(), expected, epsilon = 1e-6);
    assert_relative_eq!(field.offset(), expected, epsilon = 1e-6);
    assert_relative_eq!(field.gravity().norm(), 9.827286, epsilon = 1e-6);
}

#[test]
fn noble_denton_roll_is_the_instants_gravity() {
    // roll+ with Φ = 20° and no heave, at the rotation centre: g·(0, −sin φ, −cos φ)
    // = (0, −3.355218, −9.218385), |·| = 9.81.
    let criteria = Criteria::new(20.0, 10.0, 10.0, 10.0, 0.0).unwrap();
    let center = ShipPoint::new(5.0, 1.0, 2.0);
    let cases = noble_denton::cases(&criteria, center, HeaveDirection::EarthVertical, G);
    let roll = cases
        .iter()
        .find(|case| case.name == "roll+heave+")
        .unwrap();
    let expected = ShipVector::new(0.0, -3.355218, -9.218385);
    assert_relative_eq!(roll.field.at(&center), expected, epsilon = 1e-6);
    assert_relative_eq!(roll.field.gravity().norm(), 9.81, epsilon = 1e-12);
}

#[test]
fn dnv_keeps_minus_g_on_z_and_is_longer_than_g() {
    // BSR-1P: f_β = 0.8, C_YG = −1, C_XG = 0, at a rule roll φ = 20° (pitch 10°, unused):
    // (f_β·C_XG·g·sin θ, −f_β·C_YG·g·sin φ, −g) = (0, 0.8·9.81·0.3420201, −9.81)
    // = (0, 2.684174, −9.81) toward port; |·| = √(2.684174² + 9.81²) = √103.440890 = 10.170589.
    let ship = DnvShip::new(&DNV_TEST_VECTOR_SHIP).unwrap();
    let motions = DnvMotions {
        a0: 0.0,
        roll_axis_height_m: 11.55,
        roll_period_s: 16.0,
        roll_deg: 20.0,
        pitch_period_s: 11.0,
        pitch_deg: 10.0,
        speed_knots: 5.0,
        c: 1.0,
        heave_speed_factor: 1.0,
        pitch_speed_factor: 1.0,
        draught_factor: 1.0,
        probability_factor: 1.0,
        surge_m_s2: 0.0,
        sway_m_s2: 0.0,
        heave_m_s2: 0.0,
        roll_rad_s2: 0.0,
        pitch_rad_s2: 0.0,
    };
    let frame = RuleFrame {
        aft_perpendicular_x: 0.0,
        centerline_y: 0.0,
        baseline_z: 0.0,
    };
    let case = dnv::case(
        &ship,
        &motions,
        DnvCase::from_name("BSR-1P").unwrap(),
        &frame,
        G,
    );
    let expected = ShipVector::new(0.0, 2.684174, -9.81);
    assert_relative_eq!(case.field.gravity(), expected, epsilon = 1e-6);
    assert_relative_eq!(case.field.gravity().norm(), 10.170589, epsilon = 1e-6);
}
