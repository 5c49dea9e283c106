//! Validated physical quantities: the only way to obtain one is a constructor that checks its
//! limits, so the rest of the engine never sees a non-finite, negative or absurd value.
//!
//! The bounds are sanity limits, far beyond any ship or cargo, that keep every product of the
//! engine finite (`docs/decisions.md`, "Sanity limits").

use std::fmt;

/// Why a value was rejected; the message is phrased to follow the field's name
/// ("must be greater than 0").
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InvalidQuantity(String);

impl InvalidQuantity {
    /// A rejection with the given message.
    pub fn new(message: impl Into<String>) -> Self {
        Self(message.into())
    }

    /// The message, to be shown next to the offending field.
    pub fn message(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for InvalidQuantity {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.0)
    }
}

impl std::error::Error for InvalidQuantity {}

/// Every rejected value of a constructor that takes several, each with the field `F` it
/// belongs to, in the order they were checked: the one shape of field-tagged engine errors.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldErrors<F>(Vec<(F, InvalidQuantity)>);

impl<F> Default for FieldErrors<F> {
    fn default() -> Self {
        Self(Vec::new())
    }
}

impl<F> FieldErrors<F> {
    /// The value of `result`, or `None` once its error is recorded against `field`.
    pub fn check<T>(&mut self, field: F, result: Result<T, InvalidQuantity>) -> Option<T> {
        result.map_err(|error| self.0.push((field, error))).ok()
    }

    /// Records `error` against `field`.
    pub fn push(&mut self, field: F, error: InvalidQuantity) {
        self.0.push((field, error));
    }

    /// `Ok(value)` when nothing was rejected, else every error.
    pub fn or_value<T>(self, value: impl FnOnce() -> T) -> Result<T, Self> {
        if self.0.is_empty() {
            Ok(value())
        } else {
            Err(self)
        }
    }
}

impl<F> std::ops::Deref for FieldErrors<F> {
    type Target = [(F, InvalidQuantity)];

    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl<F> IntoIterator for FieldErrors<F> {
    type Item = (F, InvalidQuantity);
    type IntoIter = std::vec::IntoIter<(F, InvalidQuantity)>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.into_iter()
    }
}

/// Smallest accepted mass of one cargo item, box part or mass point, in t (1 kg).
pub const MIN_MASS_T: f64 = 1.0e-3;
/// Smallest accepted dimension, in m (1 mm).
pub const MIN_DIMENSION_M: f64 = 1.0e-3;
/// Largest accepted mass of one cargo item or mass point, in t.
pub const MAX_MASS_T: f64 = 1.0e6;
/// Largest accepted dimension (length, breadth, height), in m.
pub const MAX_DIMENSION_M: f64 = 1.0e3;
/// Largest accepted absolute coordinate, in m.
pub const MAX_COORDINATE_M: f64 = 1.0e4;
/// Largest accepted absolute linear acceleration, in m/s².
pub const MAX_LINEAR_ACCELERATION_M_S2: f64 = 1.0e3;
/// Largest accepted absolute angular acceleration, in rad/s².
pub const MAX_ANGULAR_ACCELERATION_RAD_S2: f64 = 1.0e2;
/// Largest accepted absolute angular velocity, in rad/s.
pub const MAX_ANGULAR_VELOCITY_RAD_S: f64 = 1.0e1;
/// Largest accepted absolute combination factor of a motion case.
pub const MAX_COMBINATION_FACTOR: f64 = 10.0;
/// Largest accepted friction coefficient (steel on rubber is about 1).
pub const MAX_FRICTION_COEFFICIENT: f64 = 1.5;
/// Smallest accepted gravity, in m/s² (the Moon's is 1.62).
pub const MIN_GRAVITY_M_S2: f64 = 0.1;
/// Largest accepted gravity, in m/s².
pub const MAX_GRAVITY_M_S2: f64 = 100.0;
/// Largest accepted number of cells along one axis of a mass-point grid.
pub const MAX_GRID_CELLS_PER_AXIS: u32 = 1_000_000;

/// Checks that `value` lies in `[-limit, limit]`.
pub fn bounded(value: f64, limit: f64) -> Result<f64, InvalidQuantity> {
    if !value.is_finite() {
        Err(InvalidQuantity::new("must be a finite number"))
    } else if value.abs() > limit {
        Err(InvalidQuantity::new(format!(
            "must be between {} and {limit}",
            -limit
        )))
    } else {
        Ok(value)
    }
}

/// Checks that `value` lies in `[minimum, limit]` with `minimum > 0`.
pub fn positive(value: f64, minimum: f64, limit: f64) -> Result<f64, InvalidQuantity> {
    if !value.is_finite() {
        Err(InvalidQuantity::new("must be a finite number"))
    } else if value <= 0.0 {
        Err(InvalidQuantity::new("must be greater than 0"))
    } else if value < minimum {
        Err(InvalidQuantity::new(format!("must be at least {minimum}")))
    } else if value > limit {
        Err(InvalidQuantity::new(format!("must be at most {limit}")))
    } else {
        Ok(value)
    }
}

/// Checks that `value` lies in `[0, limit]`.
pub fn non_negative(value: f64, limit: f64) -> Result<f64, InvalidQuantity> {
    if !value.is_finite() {
        Err(InvalidQuantity::new("must be a finite number"))
    } else if !(0.0..=limit).contains(&value) {
        Err(InvalidQuantity::new(format!(
            "must be between 0 and {limit}"
        )))
    } else {
        Ok(value)
    }
}

macro_rules! positive_quantity {
    ($(#[$doc:meta])* $name:ident, $minimum:expr, $limit:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
        pub struct $name(f64);

        impl $name {
            /// Accepts a finite value between the sanity limits (both greater than 0).
            pub fn new(value: f64) -> Result<Self, InvalidQuantity> {
                positive(value, $minimum, $limit).map(Self)
            }

            /// The value in its unit.
            pub fn get(self) -> f64 {
                self.0
            }
        }
    };
}

positive_quantity!(
    /// A mass, in t (greater than 0).
    Mass,
    MIN_MASS_T,
    MAX_MASS_T
);
positive_quantity!(
    /// A length, breadth or height, in m (greater than 0).
    Dimension,
    MIN_DIMENSION_M,
    MAX_DIMENSION_M
);
positive_quantity!(
    /// The magnitude of gravity, in m/s² (greater than 0).
    Gravity,
    MIN_GRAVITY_M_S2,
    MAX_GRAVITY_M_S2
);

impl Gravity {
    /// 9.81 m/s², the value of the IMO CSS Code and of Han et al. (2024).
    pub const STANDARD: Gravity = Gravity(9.81);
}

macro_rules! bounded_quantity {
    ($(#[$doc:meta])* $name:ident, $limit:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
        pub struct $name(f64);

        impl $name {
            /// Accepts a finite value whose magnitude does not exceed the sanity limit.
            pub fn new(value: f64) -> Result<Self, InvalidQuantity> {
                bounded(value, $limit).map(Self)
            }

            /// The value in its unit.
            pub fn get(self) -> f64 {
                self.0
            }
        }
    };
}

bounded_quantity!(
    /// One coordinate of a position in ship axes, in m.
    Coordinate,
    MAX_COORDINATE_M
);
bounded_quantity!(
    /// A linear acceleration component, in m/s².
    LinearAcceleration,
    MAX_LINEAR_ACCELERATION_M_S2
);
bounded_quantity!(
    /// An angular acceleration component, in rad/s².
    AngularAcceleration,
    MAX_ANGULAR_ACCELERATION_RAD_S2
);
bounded_quantity!(
    /// An angular velocity component, in rad/s.
    AngularVelocity,
    MAX_ANGULAR_VELOCITY_RAD_S
);
bounded_quantity!(
    /// A combination factor of a motion case, dimensionless.
    CombinationFactor,
    MAX_COMBINATION_FACTOR
);

/// A friction coefficient μ between cargo and its support, dimensionless, 0 ≤ μ ≤ 1.5.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
pub struct FrictionCoefficient(f64);

impl FrictionCoefficient {
    /// Accepts 0 ≤ μ ≤ [`MAX_FRICTION_COEFFICIENT`].
    pub fn new(value: f64) -> Result<Self, InvalidQuantity> {
        non_negative(value, MAX_FRICTION_COEFFICIENT).map(Self)
    }

    /// μ.
    pub fn get(self) -> f64 {
        self.0
    }
}

/// A heel (roll) or trim (pitch) angle, strictly between −90° and 90°, held in rad.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct TiltAngle(f64);

impl TiltAngle {
    /// Accepts an angle in degrees with |angle| < 90°.
    pub fn from_degrees(degrees: f64) -> Result<Self, InvalidQuantity> {
        if !degrees.is_finite() {
            Err(InvalidQuantity::new("must be a finite number"))
        } else if degrees.abs() >= 90.0 {
            Err(InvalidQuantity::new(
                "must be greater than -90 and less than 90 (degrees)",
            ))
        } else {
            Ok(Self(degrees.to_radians()))
        }
    }

    /// The angle in rad.
    pub fn radians(self) -> f64 {
        self.0
    }
}

/// The cell counts of a mass-point grid along x, y and z (each at least 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GridCounts {
    along_x: u32,
    along_y: u32,
    along_z: u32,
}

impl GridCounts {
    /// Accepts counts of at least 1 along each axis; errors are reported per axis (x, y, z).
    pub fn new(
        along_x: u32,
        along_y: u32,
        along_z: u32,
    ) -> Result<Self, [Option<InvalidQuantity>; 3]> {
        let check = |count: u32| {
            if count == 0 {
                Some(InvalidQuantity::new("must be at least 1"))
            } else if count > MAX_GRID_CELLS_PER_AXIS {
                Some(InvalidQuantity::new(format!(
                    "must be at most {MAX_GRID_CELLS_PER_AXIS}"
                )))
            } else {
                None
            }
        };
        let errors = [check(along_x), check(along_y), check(along_z)];
        if errors.iter().all(Option::is_none) {
            Ok(Self {
                along_x,
                along_y,
                along_z,
            })
        } else {
            Err(errors)
        }
    }

    /// The counts along x, y and z.
    pub fn counts(self) -> [u32; 3] {
        [self.along_x, self.along_y, self.along_z]
    }

    /// The number of cells (mass points) of one box, nx·ny·nz.
    pub fn cell_count(self) -> u64 {
        u64::from(self.along_x) * u64::from(self.along_y) * u64::from(self.along_z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_errors_keep_every_rejection_in_order() {
        // Two of three values rejected: both recorded against their fields, in order, and no
        // value built; with none rejected the value is built.
        let mut errors = FieldErrors::default();
        assert_eq!(
            errors.check("mass", Mass::new(2.0).map(Mass::get)),
            Some(2.0)
        );
        assert_eq!(
            errors.check("length", Dimension::new(0.0).map(Dimension::get)),
            None
        );
        assert_eq!(
            errors.check("breadth", Dimension::new(-1.0).map(Dimension::get)),
            None
        );
        let rejected = errors.or_value(|| 1).unwrap_err();
        let fields: Vec<&str> = rejected.iter().map(|(field, _)| *field).collect();
        assert_eq!(fields, ["length", "breadth"]);
        assert_eq!(FieldErrors::<&str>::default().or_value(|| 1), Ok(1));
    }

    #[test]
    fn positive_quantities_reject_zero_negative_and_excess() {
        assert_eq!(
            Mass::new(0.0).unwrap_err().message(),
            "must be greater than 0"
        );
        assert!(Mass::new(-1.0).is_err());
        assert!(Mass::new(f64::NAN).is_err());
        assert!(Mass::new(2.0e6).is_err());
        assert_eq!(Mass::new(300.0).unwrap().get(), 300.0);
        assert!(Dimension::new(1e-3).is_ok());
        assert_eq!(
            Dimension::new(1e-200).unwrap_err().message(),
            "must be at least 0.001"
        );
        assert!(Gravity::new(0.0).is_err());
    }

    #[test]
    fn friction_accepts_zero_to_one_and_a_half() {
        assert!(FrictionCoefficient::new(0.0).is_ok());
        assert!(FrictionCoefficient::new(1.5).is_ok());
        assert!(FrictionCoefficient::new(1.5001).is_err());
        assert!(FrictionCoefficient::new(-0.01).is_err());
    }

    #[test]
    fn tilt_angles_stay_inside_a_right_angle() {
        assert!(TiltAngle::from_degrees(90.0).is_err());
        assert!(TiltAngle::from_degrees(-90.0).is_err());
        // 30° = π/6 rad.
        let angle = TiltAngle::from_degrees(30.0).unwrap();
        assert!((angle.radians() - std::f64::consts::FRAC_PI_6).abs() < 1e-15);
    }

    #[test]
    fn grid_counts_report_every_bad_axis() {
        let errors = GridCounts::new(0, 3, 0).unwrap_err();
        assert!(errors[0].is_some() && errors[1].is_none() && errors[2].is_some());
        assert_eq!(GridCounts::new(20, 6, 2).unwrap().cell_count(), 240);
    }
}
