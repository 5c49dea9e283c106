//! Load-case source: the GL Noble Denton 0030/ND default motion criteria for marine
//! transportations, carried into DNV-ST-N001 (`docs/rule-motions.md` §1).
//!
//! A vessel class gives single amplitudes of roll Φ and pitch Θ, full-cycle periods T_r, T_p
//! (10 s) and a heave fraction h₀ of g (0.2); a caller may override each. At the extreme of a
//! harmonic motion the angular velocity is zero and the angular acceleration is restoring.
//! Roll and pitch are each combined with heave, never with each other, giving 8 cases. With
//! `ρ = r − c` from the rotation centre `c` (letters as in `docs/model.md`: φ is roll, θ is
//! pitch):
//!
//! ```text
//! roll  φ = ±Φ:  φ̈ = −(2π/T_r)²·φ
//!       f(r) = g·(0, −sin φ, −cos φ) − h·g·u − φ̈·(0, −ρ_z, ρ_y)
//! pitch θ = ±Θ:  θ̈ = −(2π/T_p)²·θ
//!       f(r) = g·(sin θ, 0, −cos θ) − h·g·u − θ̈·(ρ_z, 0, −ρ_x)
//! h = ±h₀;  u = (0, sin φ, cos φ) resp. (−sin θ, 0, cos θ)   (heave along the earth vertical)
//!           u = (0, 0, 1)                                     (heave along the ship's z axis)
//! ```
//!
//! Each case is the affine field `f(r) = gravity + inertial + J·(r − c)` with
//!
//! ```text
//! gravity  = g·(0, −sin φ, −cos φ)  resp.  g·(sin θ, 0, −cos θ)   (gravity in ship axes)
//! inertial = −h·g·u
//! roll:  J_yz = φ̈,  J_zy = −φ̈        pitch:  J_xz = −θ̈,  J_zx = θ̈      (all other entries 0)
//! ```
//!
//! i.e. `J = −[α]×` with `α = (φ̈, 0, 0)` resp. `(0, θ̈, 0)`, the rigid-body gradient of
//! `instant` at zero angular velocity. With heave along the earth vertical, `u = −gravity/g`,
//! so at `c` the specific force is `(1 + h)` times gravity.

use std::f64::consts::PI;

use super::{GeneratedCase, Provenance};
use crate::field::gravity_in_ship_axes;
use crate::quantities::{FieldErrors, Gravity, InvalidQuantity, TiltAngle, non_negative, positive};
use crate::sources::instant::RigidBodyState;
use crate::{ShipPoint, ShipVector};

/// Amplitudes must be less than this, in degrees.
pub const MAX_AMPLITUDE_DEG: f64 = 90.0;
/// Shortest accepted full-cycle period, in s. With an amplitude below 90° it keeps the angular
/// acceleration below `4π²·π/2 = 2π³ ≈ 62.0 rad/s²`, inside the engine's sanity limit.
pub const MIN_PERIOD_S: f64 = 1.0;
/// Longest accepted full-cycle period, in s.
pub const MAX_PERIOD_S: f64 = 100.0;
/// Largest accepted heave, as a fraction of g.
pub const MAX_HEAVE_G: f64 = 1.0;

/// Where the numbers of every generated case come from.
pub const PROVENANCE: Provenance = Provenance {
    standard: "GL Noble Denton 0030/ND (DNV-ST-N001)",
    provenance: "Default motion criteria (vessel-class amplitudes, 10 s periods, heave 0.2 g) \
        and the load-case formulas [I]: as implemented by several independent public programs \
        that agree with each other; the rule text itself was not available. Test vector [S]: \
        the small cargo barge at the rotation centre (pitch+ and roll+ with heave+ and heave-) \
        as printed by a source, reproduced by the unit tests.",
};

/// The names of the 8 generated cases, in the order [`cases`] returns them.
pub const CASE_NAMES: [&str; 8] = [
    "roll+heave+",
    "roll+heave-",
    "roll-heave+",
    "roll-heave-",
    "pitch+heave+",
    "pitch+heave-",
    "pitch-heave+",
    "pitch-heave-",
];

/// Vessel classes of the default criteria.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VesselClass {
    /// Cargo barge with L < 76 m and B < 23 m: roll 25°, pitch 15°.
    SmallCargoBarge,
    /// Cargo barge with L ≥ 76 m and B ≥ 23 m (also medium vessels): roll 20°, pitch 12.5°.
    LargeCargoBarge,
    /// Vessel with L < 76 m and B < 23 m: roll 30°, pitch 15°.
    SmallVessel,
    /// Vessel with LOA > 140 m and B > 30 m: roll 20°, pitch 10°.
    LargeVessel,
}

impl VesselClass {
    /// Every class, in the order of the table.
    pub const ALL: [VesselClass; 4] = [
        VesselClass::SmallCargoBarge,
        VesselClass::LargeCargoBarge,
        VesselClass::SmallVessel,
        VesselClass::LargeVessel,
    ];
}

/// Heave direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HeaveDirection {
    /// The earth vertical: heave scales the whole gravity vector.
    #[default]
    EarthVertical,
    /// The ship's z axis.
    ShipZ,
}

/// Motion criteria: single amplitudes (deg), full-cycle periods (s), heave as a fraction of g.
/// Built only by [`Criteria::of_class`] or [`Criteria::new`], so every value is within its bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Criteria {
    roll_deg: f64,
    pitch_deg: f64,
    roll_period_s: f64,
    pitch_period_s: f64,
    heave_g: f64,
}

/// A field of [`Criteria`], to say which override was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CriteriaField {
    /// [`Criteria::roll_deg`].
    RollDeg,
    /// [`Criteria::pitch_deg`].
    PitchDeg,
    /// [`Criteria::roll_period_s`].
    RollPeriodS,
    /// [`Criteria::pitch_period_s`].
    PitchPeriodS,
    /// [`Criteria::heave_g`].
    HeaveG,
}

/// The full-cycle period of every class, in s.
const DEFAULT_PERIOD_S: f64 = 10.0;
/// The heave of every class, as a fraction of g.
const DEFAULT_HEAVE_G: f64 = 0.2;

impl Criteria {
    /// The class defaults (table of §1; periods 10 s, heave 0.2 g).
    pub fn of_class(class: VesselClass) -> Self {
        let (roll_deg, pitch_deg) = match class {
            VesselClass::SmallCargoBarge => (25.0, 15.0),
            VesselClass::LargeCargoBarge => (20.0, 12.5),
            VesselClass::SmallVessel => (30.0, 15.0),
            VesselClass::LargeVessel => (20.0, 10.0),
        };
        Self {
            roll_deg,
            pitch_deg,
            roll_period_s: DEFAULT_PERIOD_S,
            pitch_period_s: DEFAULT_PERIOD_S,
            heave_g: DEFAULT_HEAVE_G,
        }
    }

    /// Validates overrides: 0 ≤ roll, pitch < 90 deg; 1 ≤ periods ≤ 100 s; 0 ≤ heave_g ≤ 1.
    /// Every rejected field is reported, in the order of the arguments.
    pub fn new(
        roll_deg: f64,
        pitch_deg: f64,
        roll_period_s: f64,
        pitch_period_s: f64,
        heave_g: f64,
    ) -> Result<Self, FieldErrors<CriteriaField>> {
        let period = |value| positive(value, MIN_PERIOD_S, MAX_PERIOD_S);
        let checks = [
            (CriteriaField::RollDeg, amplitude(roll_deg)),
            (CriteriaField::PitchDeg, amplitude(pitch_deg)),
            (CriteriaField::RollPeriodS, period(roll_period_s)),
            (CriteriaField::PitchPeriodS, period(pitch_period_s)),
            (CriteriaField::HeaveG, non_negative(heave_g, MAX_HEAVE_G)),
        ];
        let mut errors = FieldErrors::default();
        for (field, check) in checks {
            errors.check(field, check);
        }
        errors.or_value(|| Self {
            roll_deg,
            pitch_deg,
            roll_period_s,
            pitch_period_s,
            heave_g,
        })
    }

    /// Roll single amplitude Φ, in degrees (0 ≤ Φ < 90).
    pub fn roll_deg(&self) -> f64 {
        self.roll_deg
    }

    /// Pitch single amplitude Θ, in degrees (0 ≤ Θ < 90).
    pub fn pitch_deg(&self) -> f64 {
        self.pitch_deg
    }

    /// Roll full-cycle period T_r, in s.
    pub fn roll_period_s(&self) -> f64 {
        self.roll_period_s
    }

    /// Pitch full-cycle period T_p, in s.
    pub fn pitch_period_s(&self) -> f64 {
        self.pitch_period_s
    }

    /// Heave single amplitude h₀, as a fraction of g (0 ≤ h₀ ≤ 1).
    pub fn heave_g(&self) -> f64 {
        self.heave_g
    }
}

/// Checks a single amplitude in degrees: finite, 0 ≤ value < [`MAX_AMPLITUDE_DEG`].
fn amplitude(degrees: f64) -> Result<f64, InvalidQuantity> {
    if !degrees.is_finite() {
        Err(InvalidQuantity::new("must be a finite number"))
    } else if !(0.0..MAX_AMPLITUDE_DEG).contains(&degrees) {
        Err(InvalidQuantity::new(format!(
            "must be at least 0 and less than {MAX_AMPLITUDE_DEG} (degrees)"
        )))
    } else {
        Ok(degrees)
    }
}

/// The rotation a case combines with heave.
#[derive(Debug, Clone, Copy)]
enum Rotation {
    Roll,
    Pitch,
}

/// The 8 cases, in this order and with these names: "roll+heave+", "roll+heave-",
/// "roll-heave+", "roll-heave-", "pitch+heave+", "pitch+heave-", "pitch-heave+",
/// "pitch-heave-" ([`CASE_NAMES`]). Each field has `rotation_center` (m) as its reference;
/// its parameters are the signed angle (`roll_deg` or `pitch_deg`, in degrees), `period_s`,
/// `angular_acceleration_rad_s2` and the signed heave `heave_g` (fraction of g).
pub fn cases(
    criteria: &Criteria,
    rotation_center: ShipPoint,
    heave: HeaveDirection,
    gravity: Gravity,
) -> Vec<GeneratedCase> {
    let mut generated = Vec::with_capacity(CASE_NAMES.len());
    for rotation in [Rotation::Roll, Rotation::Pitch] {
        for angle_sign in [1.0, -1.0] {
            for heave_sign in [1.0, -1.0] {
                generated.push(case(
                    criteria,
                    rotation,
                    angle_sign,
                    heave_sign,
                    rotation_center,
                    heave,
                    gravity,
                ));
            }
        }
    }
    generated
}

/// One case: `rotation` at `angle_sign` times its amplitude, with heave `heave_sign·h₀`.
fn case(
    criteria: &Criteria,
    rotation: Rotation,
    angle_sign: f64,
    heave_sign: f64,
    rotation_center: ShipPoint,
    heave: HeaveDirection,
    gravity: Gravity,
) -> GeneratedCase {
    let (rotation_name, angle_name, amplitude_deg, period_s) = match rotation {
        Rotation::Roll => (
            "roll",
            "roll_deg",
            criteria.roll_deg,
            criteria.roll_period_s,
        ),
        Rotation::Pitch => (
            "pitch",
            "pitch_deg",
            criteria.pitch_deg,
            criteria.pitch_period_s,
        ),
    };
    let angle_deg = angle_sign * amplitude_deg;
    let angle = TiltAngle::from_degrees(angle_deg)
        .expect("Criteria holds every amplitude below 90°, so its signed angle is a tilt");
    let angular_acceleration = -(2.0 * PI / period_s).powi(2) * angle.radians();
    let h = heave_sign * criteria.heave_g;
    let level = TiltAngle::default();
    let (roll, pitch, angular) = match rotation {
        Rotation::Roll => (
            angle,
            level,
            ShipVector::new(angular_acceleration, 0.0, 0.0),
        ),
        Rotation::Pitch => (
            level,
            angle,
            ShipVector::new(0.0, angular_acceleration, 0.0),
        ),
    };
    let heave_unit = match heave {
        // The earth's upward vertical in ship axes, u = −gravity/g.
        HeaveDirection::EarthVertical => {
            -gravity_in_ship_axes(gravity, roll, pitch) / gravity.get()
        }
        HeaveDirection::ShipZ => ShipVector::z(),
    };
    // At the extreme of a harmonic motion the ship is at rest: the instant's rigid-body
    // field with zero angular velocity and the heave as the reference point's acceleration.
    let state = RigidBodyState {
        roll,
        pitch,
        linear_acceleration: h * gravity.get() * heave_unit,
        angular_acceleration: angular,
        angular_velocity: ShipVector::zeros(),
    };
    let sign_char = |sign: f64| if sign > 0.0 { '+' } else { '-' };
    GeneratedCase {
        name: format!(
            "{rotation_name}{}heave{}",
            sign_char(angle_sign),
            sign_char(heave_sign)
        ),
        field: state.field(rotation_center, gravity),
        parameters: vec![
            (angle_name, angle_deg),
            ("period_s", period_s),
            ("angular_acceleration_rad_s2", angular_acceleration),
            ("heave_g", h),
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipMatrix;
    use approx::assert_relative_eq;

    /// The small cargo barge's 8 cases about `c`, heave along the earth vertical, g = 9.81.
    fn barge_cases(center: ShipPoint, heave: HeaveDirection) -> Vec<GeneratedCase> {
        cases(
            &Criteria::of_class(VesselClass::SmallCargoBarge),
            center,
            heave,
            Gravity::STANDARD,
        )
    }

    fn named<'a>(generated: &'a [GeneratedCase], name: &str) -> &'a GeneratedCase {
        generated.iter().find(|case| case.name == name).unwrap()
    }

    #[test]
    fn of_class_gives_the_table_values_which_pass_validation() {
        // (class, roll, pitch) from the table; every class: periods 10 s, heave 0.2 g.
        let table = [
            (VesselClass::SmallCargoBarge, 25.0, 15.0),
            (VesselClass::LargeCargoBarge, 20.0, 12.5),
            (VesselClass::SmallVessel, 30.0, 15.0),
            (VesselClass::LargeVessel, 20.0, 10.0),
        ];
        assert_eq!(table.map(|row| row.0), VesselClass::ALL);
        for (class, roll, pitch) in table {
            let expected = Criteria {
                roll_deg: roll,
                pitch_deg: pitch,
                roll_period_s: 10.0,
                pitch_period_s: 10.0,
                heave_g: 0.2,
            };
            assert_eq!(Criteria::of_class(class), expected);
            assert_eq!(Criteria::new(roll, pitch, 10.0, 10.0, 0.2), Ok(expected));
        }
    }

    #[test]
    fn criteria_accept_their_limits() {
        // Amplitudes 0 and just under 90°, periods 1 s and 100 s, heave 0 and 1.
        assert!(Criteria::new(0.0, 89.999, 1.0, 100.0, 0.0).is_ok());
        assert!(Criteria::new(89.999, 0.0, 100.0, 1.0, 1.0).is_ok());
    }

    #[test]
    fn criteria_reject_out_of_range_values_with_their_field() {
        let only = |result: Result<Criteria, FieldErrors<CriteriaField>>| {
            let errors = result.unwrap_err();
            assert_eq!(errors.len(), 1, "{errors:?}");
            (errors[0].0, errors[0].1.message().to_owned())
        };
        let angle_message = "must be at least 0 and less than 90 (degrees)".to_owned();
        assert_eq!(
            only(Criteria::new(-1.0, 15.0, 10.0, 10.0, 0.2)),
            (CriteriaField::RollDeg, angle_message.clone())
        );
        assert_eq!(
            only(Criteria::new(25.0, 90.0, 10.0, 10.0, 0.2)),
            (CriteriaField::PitchDeg, angle_message)
        );
        assert_eq!(
            only(Criteria::new(25.0, 15.0, 0.0, 10.0, 0.2)),
            (
                CriteriaField::RollPeriodS,
                "must be greater than 0".to_owned()
            )
        );
        assert_eq!(
            only(Criteria::new(25.0, 15.0, 0.5, 10.0, 0.2)),
            (CriteriaField::RollPeriodS, "must be at least 1".to_owned())
        );
        assert_eq!(
            only(Criteria::new(25.0, 15.0, 10.0, 100.5, 0.2)),
            (
                CriteriaField::PitchPeriodS,
                "must be at most 100".to_owned()
            )
        );
        assert_eq!(
            only(Criteria::new(25.0, 15.0, 10.0, 10.0, 1.5)),
            (CriteriaField::HeaveG, "must be between 0 and 1".to_owned())
        );
        assert_eq!(
            only(Criteria::new(25.0, 15.0, 10.0, 10.0, -0.1)).0,
            CriteriaField::HeaveG
        );
        // Every bad field is reported, in argument order.
        let errors = Criteria::new(f64::NAN, f64::INFINITY, -1.0, f64::NAN, 2.0).unwrap_err();
        let fields: Vec<_> = errors.iter().map(|(field, _)| *field).collect();
        assert_eq!(
            fields,
            [
                CriteriaField::RollDeg,
                CriteriaField::PitchDeg,
                CriteriaField::RollPeriodS,
                CriteriaField::PitchPeriodS,
                CriteriaField::HeaveG,
            ]
        );
        assert_eq!(errors[0].1.message(), "must be a finite number");
    }

    #[test]
    fn cases_come_in_order_with_signed_parameters() {
        // Small cargo barge, roll cases: φ̈ = −(2π/10)²·φ = −0.3947842·φ;
        // φ = +25° = 0.4363323 rad → φ̈ = −0.1722571 rad/s².
        // Pitch−: θ = −15° = −0.2617994 rad → θ̈ = +0.3947842·0.2617994 = 0.1033543 rad/s².
        let generated = barge_cases(ShipPoint::origin(), HeaveDirection::default());
        let names: Vec<_> = generated.iter().map(|case| case.name.as_str()).collect();
        assert_eq!(names, CASE_NAMES);
        let roll = &generated[1]; // roll+heave-
        assert_eq!(roll.parameters[0], ("roll_deg", 25.0));
        assert_eq!(roll.parameters[1], ("period_s", 10.0));
        assert_eq!(roll.parameters[2].0, "angular_acceleration_rad_s2");
        assert_relative_eq!(roll.parameters[2].1, -0.1722571, epsilon = 1e-7);
        assert_eq!(roll.parameters[3], ("heave_g", -0.2));
        let pitch = &generated[6]; // pitch-heave+
        assert_eq!(pitch.parameters[0], ("pitch_deg", -15.0));
        assert_relative_eq!(pitch.parameters[2].1, 0.1033543, epsilon = 1e-7);
        assert_eq!(pitch.parameters[3], ("heave_g", 0.2));
        assert_eq!(PROVENANCE.standard, "GL Noble Denton 0030/ND (DNV-ST-N001)");
    }

    #[test]
    fn small_cargo_barge_reproduces_the_printed_test_vector_at_the_rotation_center() {
        // At ρ = 0 with heave along the earth vertical, f/g = (1 + h)·gravity/g:
        // sin 15° = 0.2588190, cos 15° = 0.9659258; sin 25° = 0.4226183, cos 25° = 0.9063078.
        // pitch+ heave+: 1.2·(0.2588190, 0, −0.9659258) = (0.3105829, 0, −1.1591110)
        // pitch+ heave−: 0.8·(0.2588190, 0, −0.9659258) = (0.2070552, 0, −0.7727407)
        // roll+  heave+: 1.2·(0, −0.4226183, −0.9063078) = (0, −0.5071419, −1.0875693)
        // roll+  heave−: 0.8·(0, −0.4226183, −0.9063078) = (0, −0.3380946, −0.7250462)
        // [S] printed (0.3106, 0, −1.1591), (0.2071, 0, −0.7727), (0, −0.5071, −1.0876),
        // (0, −0.3381, −0.7250): each within half a unit of the 4th decimal (5e-5).
        let center = ShipPoint::new(30.0, 0.0, 4.0);
        let generated = barge_cases(center, HeaveDirection::EarthVertical);
        let vectors = [
            (
                "pitch+heave+",
                [0.3105829, 0.0, -1.1591110],
                [0.3106, 0.0, -1.1591],
            ),
            (
                "pitch+heave-",
                [0.2070552, 0.0, -0.7727407],
                [0.2071, 0.0, -0.7727],
            ),
            (
                "roll+heave+",
                [0.0, -0.5071419, -1.0875693],
                [0.0, -0.5071, -1.0876],
            ),
            (
                "roll+heave-",
                [0.0, -0.3380946, -0.7250462],
                [0.0, -0.3381, -0.7250],
            ),
        ];
        for (name, hand, printed) in vectors {
            let f_over_g = named(&generated, name).field.at(&center) / 9.81;
            assert_relative_eq!(f_over_g, ShipVector::from(hand), max_relative = 1e-6);
            assert_relative_eq!(f_over_g, ShipVector::from(printed), epsilon = 5e-5);
        }
    }

    #[test]
    fn away_from_the_center_the_angular_acceleration_adds_lever_arm_terms() {
        // ρ = (10, 5, 8) m from c = (20, −3, 2), small cargo barge, g = 9.81.
        // roll+ heave+: φ = 25°, φ̈ = −0.3947842·0.4363323 = −0.1722571 rad/s², h = 0.2:
        //   f_y = −1.2·9.81·0.4226183 + φ̈·ρ_z = −4.9750622 − 1.3780567 = −6.3531189
        //   f_z = −1.2·9.81·0.9063078 − φ̈·ρ_y = −10.6690553 + 0.8612855 = −9.8077698
        // pitch− heave−: θ = −15°, θ̈ = +0.3947842·0.2617994 = 0.1033543 rad/s², h = −0.2:
        //   f_x = 0.8·9.81·(−0.2588190) − θ̈·ρ_z = −2.0312119 − 0.8268340 = −2.8580459
        //   f_z = −0.8·9.81·0.9659258 + θ̈·ρ_x = −7.5805859 + 1.0335426 = −6.5470433
        let center = ShipPoint::new(20.0, -3.0, 2.0);
        let point = center + ShipVector::new(10.0, 5.0, 8.0);
        let generated = barge_cases(center, HeaveDirection::EarthVertical);
        assert_relative_eq!(
            named(&generated, "roll+heave+").field.at(&point),
            ShipVector::new(0.0, -6.3531189, -9.8077698),
            epsilon = 1e-7
        );
        assert_relative_eq!(
            named(&generated, "pitch-heave-").field.at(&point),
            ShipVector::new(-2.8580459, 0.0, -6.5470433),
            epsilon = 1e-7
        );
    }

    #[test]
    fn the_split_keeps_gravity_apart_and_the_gradient_is_the_angular_acceleration() {
        // gravity() is gravity in ship axes at the case's attitude (roll φ, pitch θ, as in
        // field.rs); roll: J_yz = φ̈, J_zy = −φ̈; pitch: J_xz = −θ̈, J_zx = θ̈; all else 0.
        let generated = barge_cases(ShipPoint::origin(), HeaveDirection::EarthVertical);
        let angle = |degrees| TiltAngle::from_degrees(degrees).unwrap();
        let level = TiltAngle::default();
        let roll = named(&generated, "roll-heave+");
        assert_relative_eq!(
            roll.field.gravity(),
            gravity_in_ship_axes(Gravity::STANDARD, angle(-25.0), level),
            epsilon = 1e-12
        );
        let theta_dd = roll.parameters[2].1;
        let mut expected = ShipMatrix::zeros();
        expected[(1, 2)] = theta_dd;
        expected[(2, 1)] = -theta_dd;
        assert_eq!(*roll.field.gradient(), expected);
        let pitch = named(&generated, "pitch+heave-");
        assert_relative_eq!(
            pitch.field.gravity(),
            gravity_in_ship_axes(Gravity::STANDARD, level, angle(15.0)),
            epsilon = 1e-12
        );
        let phi_dd = pitch.parameters[2].1;
        let mut expected = ShipMatrix::zeros();
        expected[(0, 2)] = -phi_dd;
        expected[(2, 0)] = phi_dd;
        assert_eq!(*pitch.field.gradient(), expected);
        // The inertial part at c is the heave: f0 − gravity = −h·g·u = 0.2·gravity here.
        assert_relative_eq!(
            pitch.field.offset() - pitch.field.gravity(),
            -0.2 * pitch.field.gravity(),
            epsilon = 1e-12
        );
    }

    #[test]
    fn zero_amplitudes_reduce_every_case_to_gravity_everywhere() {
        // Φ = Θ = 0 ⇒ φ̈ = θ̈ = 0, J = 0; h = 0 ⇒ no inertial part: f = (0, 0, −g) at every r.
        let criteria = Criteria::new(0.0, 0.0, 10.0, 7.0, 0.0).unwrap();
        let points = [
            ShipPoint::origin(),
            ShipPoint::new(120.0, -15.0, 30.0),
            ShipPoint::new(-40.0, 22.0, -5.0),
        ];
        for g in [9.81, 1.62] {
            let gravity = Gravity::new(g).unwrap();
            for heave in [HeaveDirection::EarthVertical, HeaveDirection::ShipZ] {
                let generated = cases(&criteria, ShipPoint::new(50.0, 0.0, 8.0), heave, gravity);
                assert_eq!(generated.len(), 8);
                for case in &generated {
                    for point in &points {
                        assert_relative_eq!(case.field.at(point), ShipVector::new(0.0, 0.0, -g));
                    }
                }
            }
        }
    }

    #[test]
    fn heave_along_ship_z_differs_from_the_earth_vertical_by_the_heave_direction() {
        // roll+ heave+, φ = 25°, h = 0.2, g = 9.81: only the inertial part −h·g·u changes.
        // earth vertical: −0.2·9.81·(0, sin 25°, cos 25°) = (0, −0.8291770, −1.7781759)
        // ship z:         −0.2·9.81·(0, 0, 1)               = (0, 0, −1.962)
        // difference ship z − earth = (0, 0.8291770, −0.1838241) at every point.
        let center = ShipPoint::new(10.0, 0.0, 5.0);
        let point = ShipPoint::new(-20.0, 7.0, 12.0);
        let earth = barge_cases(center, HeaveDirection::EarthVertical).remove(0);
        let ship_z = barge_cases(center, HeaveDirection::ShipZ).remove(0);
        assert_eq!(earth.name, "roll+heave+");
        assert_eq!(ship_z.name, "roll+heave+");
        assert_relative_eq!(
            earth.field.offset() - earth.field.gravity(),
            ShipVector::new(0.0, -0.8291770, -1.7781759),
            epsilon = 1e-7
        );
        assert_relative_eq!(
            ship_z.field.offset() - ship_z.field.gravity(),
            ShipVector::new(0.0, 0.0, -1.962),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            ship_z.field.at(&point) - earth.field.at(&point),
            ShipVector::new(0.0, 0.8291770, -0.1838241),
            epsilon = 1e-7
        );
        assert_eq!(ship_z.field.gravity(), earth.field.gravity());
        assert_eq!(ship_z.field.gradient(), earth.field.gradient());
    }

    #[test]
    fn negative_roll_mirrors_positive_roll_about_the_center_plane() {
        // roll− at ρ = (x, −y, z) is roll+ at (x, y, z) with f_y reversed: sin, φ̈ and the
        // lever arm ρ_y all change sign, cos does not.
        let center = ShipPoint::new(0.0, 1.0, 3.0);
        let generated = barge_cases(center, HeaveDirection::EarthVertical);
        let rho = ShipVector::new(12.0, 6.0, -4.0);
        let mirrored = ShipVector::new(rho.x, -rho.y, rho.z);
        let plus = named(&generated, "roll+heave-").field.at(&(center + rho));
        let minus = named(&generated, "roll-heave-")
            .field
            .at(&(center + mirrored));
        assert_relative_eq!(
            minus,
            ShipVector::new(plus.x, -plus.y, plus.z),
            epsilon = 1e-12
        );
    }
}
