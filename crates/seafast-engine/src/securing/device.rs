//! Securing devices of the IMO CSS Code Annex 13 (`docs/css-annex13.md` §3, §4):
//! their maximum securing load, their angles, the directions they resist and their lever arms
//! about the tipping edges, and their efficiencies in the balances.
//!
//! ```text
//! MSL = fraction(kind) · breaking strength                     (Table 1)
//!
//! points form, d = deck point − cargo point, u = d/|d|:
//!   α = atan2(−d_z, √(d_x² + d_y²))      vertical angle to the deck plane, 0 … 90°, > 0 pulling down
//!   β = atan2(|d_x|, |d_y|)              horizontal angle from the transverse direction
//!   pulls toward port if d_y > 0, starboard if d_y < 0; forward if d_x > 0, aft if d_x < 0
//!   lever about an edge line through e with axis a:  c = s · ((r − e) × u) · a
//!
//! f   = μ·sin α + cos α                                        (Table 6, balance of forces)
//! f_y = μ·sin α + cos α·cos β                                  (Table 7, alternative method)
//! f_x = μ·sin α + cos α·sin β                                  (Table 7, alternative method)
//! ```
//!
//! `r` is the cargo point. The tipping edges are the footprint's (`docs/model.md` §6): the port
//! edge `y = y_port, z = z_b` and the starboard edge `y = y_stbd` run along x, the forward edge
//! `x = x_fwd` and the aft edge `x = x_aft` along y. `s = ±1` is the edge's restoring sense,
//! the sign the weight of a cargo standing inside its footprint gives its moment about that edge
//! (see [`TippingEdge::restoring_sense`]): +x for port, −x for starboard, −y for forward, +y for
//! aft. So `CS·c` is the device's moment about the edge, positive when it holds the cargo down
//! like its weight does; a device whose `c` is not positive does not count against that tip.
//!
//! The calculated strength `CS = MSL/1.5` (balance of forces) or `MSL/1.35` (alternative method)
//! and the balances themselves belong to the callers; this module gives them `MSL`, `f`, `f_y`,
//! `f_x` and `c`. Frame: ship axes, x forward, y to port, z up; lengths in m, forces in kN,
//! angles in rad inside the engine (degrees on a drawing, hence in [`DeviceAngles`]).

use std::fmt;

use crate::cargo::footprint::{Footprint, TippingEdge};
use crate::quantities::{
    InvalidQuantity, MAX_COORDINATE_M, MAX_DIMENSION_M, bounded, non_negative, positive,
};
use crate::{ShipPoint, ShipVector};

/// Smallest accepted maximum securing load or breaking strength, in kN (1 N).
pub const MIN_SECURING_LOAD_KN: f64 = 1.0e-3;
/// Largest accepted maximum securing load or breaking strength, in kN (about 10 000 t).
pub const MAX_SECURING_LOAD_KN: f64 = 1.0e5;
/// Shortest accepted device given by its points, in m (the engine's smallest dimension, 1 mm).
pub const MIN_DEVICE_LENGTH_M: f64 = 1.0e-3;

/// Why a lever without a transverse pull is rejected: it would name no edge.
const LEVER_NEEDS_A_SIDE: &str = "needs a transverse pull (pulls_toward.transverse): it is the \
                                  lever about the side edge opposite that pull";

/// Relative tolerance, against the device length `|d|` (or the distance from the cargo point to
/// the edge for a lever), below which a component of the points form counts as zero.
const RELATIVE_TOLERANCE: f64 = 1.0e-9;

/// Device types of Table 1 and the fraction of breaking strength that is their MSL.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DeviceKind {
    /// Shackles, rings, deck eyes and turnbuckles of mild steel: MSL = 50 % of breaking strength.
    ShacklesRingsDeckEyesTurnbuckles,
    /// Fibre rope: 33 %.
    FibreRope,
    /// Web lashing: 50 %.
    WebLashing,
    /// Wire rope, single use: 80 %.
    WireRopeSingleUse,
    /// Wire rope, re-useable: 30 %.
    WireRopeReusable,
    /// Steel band, single use: 70 %.
    SteelBandSingleUse,
    /// Chains: 50 %.
    Chains,
}

impl DeviceKind {
    /// Every kind, in the order of Table 1.
    pub const ALL: [DeviceKind; 7] = [
        DeviceKind::ShacklesRingsDeckEyesTurnbuckles,
        DeviceKind::FibreRope,
        DeviceKind::WebLashing,
        DeviceKind::WireRopeSingleUse,
        DeviceKind::WireRopeReusable,
        DeviceKind::SteelBandSingleUse,
        DeviceKind::Chains,
    ];

    /// MSL / breaking strength, dimensionless (Table 1).
    pub const fn msl_fraction(self) -> f64 {
        match self {
            DeviceKind::ShacklesRingsDeckEyesTurnbuckles => 0.50,
            DeviceKind::FibreRope => 0.33,
            DeviceKind::WebLashing => 0.50,
            DeviceKind::WireRopeSingleUse => 0.80,
            DeviceKind::WireRopeReusable => 0.30,
            DeviceKind::SteelBandSingleUse => 0.70,
            DeviceKind::Chains => 0.50,
        }
    }
}

/// Transverse side a device pulls the cargo toward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Transverse {
    /// Toward +y.
    Port,
    /// Toward −y.
    Starboard,
}

/// Longitudinal direction a device pulls the cargo toward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Longitudinal {
    /// Toward +x.
    Forward,
    /// Toward −x.
    Aft,
}

/// A device's geometry as a surveyor reads it off a drawing.
///
/// The directions are taken as given: a side left `None` means the device has no component
/// that way and is not counted against sliding or tipping that way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviceAngles {
    /// Vertical angle α to the deck plane, positive pulling the cargo down, in degrees,
    /// 0 ≤ α ≤ 90.
    pub vertical_deg: f64,
    /// Horizontal angle β of the horizontal projection from the transverse direction, in
    /// degrees, 0 ≤ β ≤ 90.
    pub horizontal_deg: f64,
    /// The side the device pulls the cargo toward, if it has a transverse component.
    pub pulls_transverse: Option<Transverse>,
    /// The direction the device pulls the cargo toward, if it has a longitudinal component.
    pub pulls_longitudinal: Option<Longitudinal>,
    /// Lever arm about the side edge opposite `pulls_transverse` (the edge the device holds
    /// down), in m (≥ 0, ≤ 1000); `None` when the device is not counted against tipping.
    /// Rejected without a `pulls_transverse`: it would name no edge.
    pub tipping_lever_m: Option<f64>,
}

/// How a device is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DeviceGeometry {
    /// Its two ends, in ship axes, in m: the device pulls the cargo from `cargo_point` toward
    /// `deck_point`.
    Points {
        /// Where the device is attached to the cargo.
        cargo_point: ShipPoint,
        /// Where the device is attached to the ship: on deck, or on a bulkhead or a stanchion
        /// (not above the cargo point).
        deck_point: ShipPoint,
    },
    /// Its angles, directions and lever as read off a drawing.
    Angles(DeviceAngles),
}

/// The field of a device a rejection is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DeviceField {
    /// The maximum securing load given directly.
    Msl,
    /// The breaking strength given with a Table 1 kind.
    BreakingStrength,
    /// The cargo point of the points form.
    CargoPoint,
    /// The deck point of the points form (also where a zero-length or upward device is reported).
    DeckPoint,
    /// The vertical angle of the angles form.
    VerticalAngle,
    /// The horizontal angle of the angles form.
    HorizontalAngle,
    /// The tipping lever of the angles form.
    TippingLever,
}

impl fmt::Display for DeviceField {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(match self {
            DeviceField::Msl => "maximum securing load",
            DeviceField::BreakingStrength => "breaking strength",
            DeviceField::CargoPoint => "cargo point",
            DeviceField::DeckPoint => "deck point",
            DeviceField::VerticalAngle => "vertical angle",
            DeviceField::HorizontalAngle => "horizontal angle",
            DeviceField::TippingLever => "tipping lever",
        })
    }
}

/// Why a device was rejected, with the field it is about.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DeviceError {
    /// The offending field.
    pub field: DeviceField,
    /// What is wrong with it, phrased to follow the field's name.
    pub problem: InvalidQuantity,
}

impl DeviceError {
    fn new(field: DeviceField, problem: InvalidQuantity) -> Self {
        Self { field, problem }
    }
}

impl fmt::Display for DeviceError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{} {}", self.field, self.problem)
    }
}

impl std::error::Error for DeviceError {}

/// A validated securing device: MSL (kN) and what its geometry implies.
#[derive(Debug, Clone, PartialEq)]
pub struct Device {
    msl: f64,
    vertical_angle: f64,
    horizontal_angle: f64,
    pulls_transverse: Option<Transverse>,
    pulls_longitudinal: Option<Longitudinal>,
    /// Per [`TippingEdge::index`]: the lever arm, in m, where the device resists that tip.
    levers: [Option<f64>; 4],
}

impl Device {
    /// A device of maximum securing load `msl_kn` (kN, [`MIN_SECURING_LOAD_KN`] …
    /// [`MAX_SECURING_LOAD_KN`]) standing on a cargo with `footprint` (used by the points form
    /// for the lever arms only).
    ///
    /// Points form: the coordinates must be finite and within ±10 000 m, the points at least
    /// [`MIN_DEVICE_LENGTH_M`] apart ("the cargo point and the deck point coincide") and the
    /// deck point not above the cargo point. Both forms take `0 ≤ α ≤ 90°`: a level device
    /// (α = 0, a horizontal lashing to a bulkhead; a height difference within 1e-9 of the
    /// length counts as level) and a vertical one (α = 90°, no horizontal pull) are accepted,
    /// a device pulling up (α < 0) is rejected.
    ///
    /// Angles form: `0 ≤ vertical_deg ≤ 90` (at α = 90° it has no horizontal pull, whatever
    /// its directions), `0 ≤ horizontal_deg ≤ 90`, and `0 ≤ tipping_lever_m ≤ 1000` when given,
    /// with a transverse pull (the lever is about the side edge opposite it).
    pub fn new(
        msl_kn: f64,
        geometry: DeviceGeometry,
        footprint: &Footprint,
    ) -> Result<Self, DeviceError> {
        let msl = positive(msl_kn, MIN_SECURING_LOAD_KN, MAX_SECURING_LOAD_KN)
            .map_err(|problem| DeviceError::new(DeviceField::Msl, problem))?;
        Self::with_msl(msl, geometry, footprint)
    }

    /// A device from its breaking strength (kN, [`MIN_SECURING_LOAD_KN`] …
    /// [`MAX_SECURING_LOAD_KN`]) and its Table 1 kind: MSL = fraction × breaking strength.
    /// The geometry is checked as in [`Device::new`].
    pub fn from_breaking_strength(
        breaking_strength_kn: f64,
        kind: DeviceKind,
        geometry: DeviceGeometry,
        footprint: &Footprint,
    ) -> Result<Self, DeviceError> {
        let breaking_strength = positive(
            breaking_strength_kn,
            MIN_SECURING_LOAD_KN,
            MAX_SECURING_LOAD_KN,
        )
        .map_err(|problem| DeviceError::new(DeviceField::BreakingStrength, problem))?;
        Self::with_msl(kind.msl_fraction() * breaking_strength, geometry, footprint)
    }

    fn with_msl(
        msl: f64,
        geometry: DeviceGeometry,
        footprint: &Footprint,
    ) -> Result<Self, DeviceError> {
        match geometry {
            DeviceGeometry::Points {
                cargo_point,
                deck_point,
            } => Self::from_points(msl, cargo_point, deck_point, footprint),
            DeviceGeometry::Angles(angles) => Self::from_angles(msl, &angles),
        }
    }

    fn from_points(
        msl: f64,
        cargo_point: ShipPoint,
        deck_point: ShipPoint,
        footprint: &Footprint,
    ) -> Result<Self, DeviceError> {
        check_point(&cargo_point).map_err(|p| DeviceError::new(DeviceField::CargoPoint, p))?;
        check_point(&deck_point).map_err(|p| DeviceError::new(DeviceField::DeckPoint, p))?;
        let pull: ShipVector = deck_point - cargo_point;
        let length = pull.norm();
        if length < MIN_DEVICE_LENGTH_M {
            return Err(DeviceError::new(
                DeviceField::DeckPoint,
                InvalidQuantity::new("the cargo point and the deck point coincide"),
            ));
        }
        // Components within the tolerance are rounding noise: a vertical device has β = 0 and
        // no direction, a level one α = 0, rather than whatever the noise says.
        let tolerance = RELATIVE_TOLERANCE * length;
        let snap = |component: f64| {
            if component.abs() <= tolerance {
                0.0
            } else {
                component
            }
        };
        let down = snap(-pull.z);
        if down < 0.0 {
            return Err(DeviceError::new(
                DeviceField::DeckPoint,
                InvalidQuantity::new(
                    "must not be above the cargo point \
                     (the tables cover devices pulling level or down, 0° ≤ α ≤ 90°)",
                ),
            ));
        }
        let (dx, dy) = (snap(pull.x), snap(pull.y));
        let pulls_transverse = match dy {
            dy if dy > 0.0 => Some(Transverse::Port),
            dy if dy < 0.0 => Some(Transverse::Starboard),
            _ => None,
        };
        let pulls_longitudinal = match dx {
            dx if dx > 0.0 => Some(Longitudinal::Forward),
            dx if dx < 0.0 => Some(Longitudinal::Aft),
            _ => None,
        };
        let unit = pull / length;
        let levers = TippingEdge::ALL.map(|edge| {
            let offset = cargo_point - edge.foot(footprint, &cargo_point);
            let lever = offset.cross(&unit).dot(&edge.restoring_sense());
            (lever > RELATIVE_TOLERANCE * offset.norm()).then_some(lever)
        });
        Ok(Self {
            msl,
            vertical_angle: down.atan2(dx.hypot(dy)),
            horizontal_angle: dx.abs().atan2(dy.abs()),
            pulls_transverse,
            pulls_longitudinal,
            levers,
        })
    }

    fn from_angles(msl: f64, angles: &DeviceAngles) -> Result<Self, DeviceError> {
        let vertical = right_angle(angles.vertical_deg)
            .map_err(|p| DeviceError::new(DeviceField::VerticalAngle, p))?;
        let horizontal = right_angle(angles.horizontal_deg)
            .map_err(|p| DeviceError::new(DeviceField::HorizontalAngle, p))?;
        let lever = angles
            .tipping_lever_m
            .map(|lever| non_negative(lever, MAX_DIMENSION_M))
            .transpose()
            .map_err(|p| DeviceError::new(DeviceField::TippingLever, p))?;
        if lever.is_some() && angles.pulls_transverse.is_none() {
            return Err(DeviceError::new(
                DeviceField::TippingLever,
                InvalidQuantity::new(LEVER_NEEDS_A_SIDE),
            ));
        }
        // A pull toward one side holds the cargo against tipping over the opposite edge. The
        // drawing's lever is about a side edge (the Code checks transverse tipping only), so it
        // is not reused for the forward and aft edges.
        let resists = |edge: TippingEdge| match edge {
            TippingEdge::Port => angles.pulls_transverse == Some(Transverse::Starboard),
            TippingEdge::Starboard => angles.pulls_transverse == Some(Transverse::Port),
            TippingEdge::Forward | TippingEdge::Aft => false,
        };
        let levers = TippingEdge::ALL.map(|edge| lever.filter(|_| resists(edge)));
        Ok(Self {
            msl,
            vertical_angle: vertical.to_radians(),
            horizontal_angle: horizontal.to_radians(),
            pulls_transverse: angles.pulls_transverse,
            pulls_longitudinal: angles.pulls_longitudinal,
            levers,
        })
    }

    /// The maximum securing load MSL, in kN.
    pub fn msl(&self) -> f64 {
        self.msl
    }

    /// The vertical angle α to the deck plane, positive pulling down, in rad (0 … π/2).
    pub fn vertical_angle(&self) -> f64 {
        self.vertical_angle
    }

    /// The horizontal angle β from the transverse direction, in rad (0 … π/2).
    pub fn horizontal_angle(&self) -> f64 {
        self.horizontal_angle
    }

    /// The side the device pulls the cargo toward, if any.
    pub fn pulls_transverse(&self) -> Option<Transverse> {
        self.pulls_transverse
    }

    /// The longitudinal direction the device pulls the cargo toward, if any.
    pub fn pulls_longitudinal(&self) -> Option<Longitudinal> {
        self.pulls_longitudinal
    }

    /// Lever arm (m) of the device's pull about a tipping edge, positive when it resists
    /// tipping over that edge; `None` when the device does not count against that tip.
    /// `CS · lever` is its restoring moment about the edge, in kN·m.
    pub fn tipping_lever(&self, edge: TippingEdge) -> Option<f64> {
        self.levers[edge.index()]
    }

    /// The unit vector of the device's pull on the cargo, in ship axes, dimensionless:
    /// `(±cos α·sin β, ±cos α·cos β, −sin α)`, + toward forward and port. A horizontal
    /// component is zero along an axis the device does not pull along, and where it is within
    /// 1e-9 (rounding noise, such as cos 90°); so a device without a horizontal pull
    /// (α = 90°, or no direction given) has `(0, 0, −sin α)`.
    pub fn unit_pull(&self) -> ShipVector {
        let (sin_alpha, cos_alpha) = self.vertical_angle.sin_cos();
        let (sin_beta, cos_beta) = self.horizontal_angle.sin_cos();
        let component = |sign: Option<f64>, share: f64| {
            let value = sign.unwrap_or(0.0) * cos_alpha * share;
            if value.abs() <= RELATIVE_TOLERANCE {
                0.0
            } else {
                value
            }
        };
        let forward = self.pulls_longitudinal.map(|way| match way {
            Longitudinal::Forward => 1.0,
            Longitudinal::Aft => -1.0,
        });
        let port = self.pulls_transverse.map(|side| match side {
            Transverse::Port => 1.0,
            Transverse::Starboard => -1.0,
        });
        ShipVector::new(
            component(forward, sin_beta),
            component(port, cos_beta),
            -sin_alpha,
        )
    }

    /// Balance-of-forces efficiency (Table 6), dimensionless: `f = μ·sin α + cos α`, with
    /// `friction` the friction coefficient μ of the cargo's contact.
    pub fn efficiency_balance(&self, friction: f64) -> f64 {
        friction * self.vertical_angle.sin() + self.vertical_angle.cos()
    }

    /// Alternative-method transverse efficiency (Table 7), dimensionless:
    /// `f_y = μ·sin α + cos α·cos β`.
    pub fn efficiency_transverse(&self, friction: f64) -> f64 {
        friction * self.vertical_angle.sin()
            + self.vertical_angle.cos() * self.horizontal_angle.cos()
    }

    /// Alternative-method longitudinal efficiency (Table 7), dimensionless:
    /// `f_x = μ·sin α + cos α·sin β`.
    pub fn efficiency_longitudinal(&self, friction: f64) -> f64 {
        friction * self.vertical_angle.sin()
            + self.vertical_angle.cos() * self.horizontal_angle.sin()
    }
}

/// Checks that every coordinate of `point` is finite and within the sanity limit.
fn check_point(point: &ShipPoint) -> Result<(), InvalidQuantity> {
    for (axis, value) in [("x", point.x), ("y", point.y), ("z", point.z)] {
        bounded(value, MAX_COORDINATE_M)
            .map_err(|problem| InvalidQuantity::new(format!("{axis} {problem}")))?;
    }
    Ok(())
}

/// Checks that `degrees` lies in `[0, 90]`.
fn right_angle(degrees: f64) -> Result<f64, InvalidQuantity> {
    if !degrees.is_finite() {
        Err(InvalidQuantity::new("must be a finite number"))
    } else if !(0.0..=90.0).contains(&degrees) {
        Err(InvalidQuantity::new("must be between 0 and 90 (degrees)"))
    } else {
        Ok(degrees)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quantities::Dimension;
    use approx::assert_relative_eq;

    /// A footprint `length` × `breadth` centred on (0, 0) with its contact plane at z = 0.
    fn footprint(length: f64, breadth: f64) -> Footprint {
        Footprint::new(
            ShipPoint::origin(),
            Dimension::new(length).unwrap(),
            Dimension::new(breadth).unwrap(),
        )
    }

    fn points(cargo: [f64; 3], deck: [f64; 3]) -> DeviceGeometry {
        DeviceGeometry::Points {
            cargo_point: ShipPoint::from(cargo),
            deck_point: ShipPoint::from(deck),
        }
    }

    fn angles(
        vertical_deg: f64,
        horizontal_deg: f64,
        pulls_transverse: Option<Transverse>,
        pulls_longitudinal: Option<Longitudinal>,
        tipping_lever_m: Option<f64>,
    ) -> DeviceGeometry {
        DeviceGeometry::Angles(DeviceAngles {
            vertical_deg,
            horizontal_deg,
            pulls_transverse,
            pulls_longitudinal,
            tipping_lever_m,
        })
    }

    /// A 100 kN device at `vertical_deg`, `horizontal_deg`, pulling toward starboard.
    fn angled(vertical_deg: f64, horizontal_deg: f64) -> Device {
        Device::new(
            100.0,
            angles(
                vertical_deg,
                horizontal_deg,
                Some(Transverse::Starboard),
                None,
                None,
            ),
            &footprint(4.0, 4.0),
        )
        .unwrap()
    }

    #[test]
    fn table_1_fractions() {
        // docs/css-annex13.md §3.1: 50 %, 33 %, 50 %, 80 %, 30 %, 70 %, 50 % in the order of
        // Table 1.
        let fractions = DeviceKind::ALL.map(DeviceKind::msl_fraction);
        assert_eq!(fractions, [0.50, 0.33, 0.50, 0.80, 0.30, 0.70, 0.50]);
        for (i, a) in DeviceKind::ALL.iter().enumerate() {
            for b in &DeviceKind::ALL[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }

    #[test]
    fn msl_from_breaking_strength() {
        // MSL = fraction × breaking strength: wire rope single use 100 kN → 0.80 × 100 = 80 kN;
        // fibre rope 100 kN → 33 kN; chains 250 kN → 125 kN; re-useable wire 50 kN → 15 kN.
        let geometry = angles(40.0, 0.0, Some(Transverse::Port), None, None);
        let base = footprint(4.0, 4.0);
        for (strength, kind, msl) in [
            (100.0, DeviceKind::WireRopeSingleUse, 80.0),
            (100.0, DeviceKind::FibreRope, 33.0),
            (250.0, DeviceKind::Chains, 125.0),
            (50.0, DeviceKind::WireRopeReusable, 15.0),
        ] {
            let device = Device::from_breaking_strength(strength, kind, geometry, &base).unwrap();
            assert_relative_eq!(device.msl(), msl, max_relative = 1e-12);
        }
        assert_eq!(Device::new(80.0, geometry, &base).unwrap().msl(), 80.0);
    }

    #[test]
    fn table_6_at_the_worked_checks() {
        // The worked checks of docs/css-annex13.md §6.1, μ = 0.3:
        // α = 40°: sin 40° = 0.6428, cos 40° = 0.7660 → 0.3·0.6428 + 0.7660 = 0.9589 ≈ 0.96.
        // α = 10°: sin 10° = 0.1736, cos 10° = 0.9848 → 0.3·0.1736 + 0.9848 = 1.0369 ≈ 1.04.
        assert_relative_eq!(
            angled(40.0, 0.0).efficiency_balance(0.3),
            0.9589,
            epsilon = 1e-4
        );
        assert_relative_eq!(
            angled(40.0, 0.0).efficiency_balance(0.3),
            0.96,
            epsilon = 0.005
        );
        assert_relative_eq!(
            angled(10.0, 0.0).efficiency_balance(0.3),
            1.0369,
            epsilon = 1e-4
        );
        assert_relative_eq!(
            angled(10.0, 0.0).efficiency_balance(0.3),
            1.04,
            epsilon = 0.005
        );
    }

    #[test]
    fn table_6_cells() {
        // f = μ·sin α + cos α, sin 30° = 0.5, cos 30° = 0.8660, sin 60° = 0.8660, cos 60° = 0.5:
        //   α = 0°:  f = 1 whatever μ                                         → 1.00
        //   α = 30°: μ = 0.1: 0.05 + 0.8660 = 0.9160 → 0.92
        //            μ = 0.3: 0.15 + 0.8660 = 1.0160 → 1.02
        //            μ = 0.4: 0.20 + 0.8660 = 1.0660 → 1.07
        //   α = 60°: μ = 0.1: 0.0866 + 0.5 = 0.5866 → 0.59
        //            μ = 0.3: 0.2598 + 0.5 = 0.7598 → 0.76
        //            μ = 0.4: 0.3464 + 0.5 = 0.8464 → 0.85
        let cells = [
            (0.0, [1.00, 1.00, 1.00]),
            (30.0, [0.92, 1.02, 1.07]),
            (60.0, [0.59, 0.76, 0.85]),
        ];
        for (alpha, row) in cells {
            let device = angled(alpha, 0.0);
            for (mu, expected) in [0.1, 0.3, 0.4].into_iter().zip(row) {
                assert_relative_eq!(device.efficiency_balance(mu), expected, epsilon = 0.005);
            }
        }
    }

    #[test]
    fn table_7_at_thirty_degrees() {
        // α = 30°, β = 30°, μ = 0.3: μ·sin α = 0.15, cos α = 0.8660, cos β = 0.8660, sin β = 0.5.
        // f_y = 0.15 + 0.8660·0.8660 = 0.15 + 0.75 = 0.90 (cos² 30° = 3/4 exactly).
        // f_x = 0.15 + 0.8660·0.5 = 0.15 + 0.4330 = 0.5830 ≈ 0.58.
        let device = angled(30.0, 30.0);
        assert_relative_eq!(device.efficiency_transverse(0.3), 0.90, epsilon = 1e-12);
        assert_relative_eq!(device.efficiency_longitudinal(0.3), 0.5830, epsilon = 1e-4);
        // β = 0: f_y is Table 6's f and f_x is the friction term alone, 0.15.
        let transverse = angled(30.0, 0.0);
        assert_relative_eq!(
            transverse.efficiency_transverse(0.3),
            transverse.efficiency_balance(0.3),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            transverse.efficiency_longitudinal(0.3),
            0.15,
            epsilon = 1e-12
        );
    }

    #[test]
    fn table_7_is_symmetric_at_forty_five_degrees() {
        // β = 45°: cos β = sin β, so f_x = f_y and f_x + f_y = 2μ·sin α + √2·cos α.
        // α = 30°, μ = 0.3: 2·0.15 + 1.41421·0.86603 = 0.3 + 1.22474 = 1.52474; each 0.76237.
        let device = angled(30.0, 45.0);
        let (fy, fx) = (
            device.efficiency_transverse(0.3),
            device.efficiency_longitudinal(0.3),
        );
        assert_relative_eq!(fx, fy, epsilon = 1e-12);
        assert_relative_eq!(fx + fy, 1.52474, epsilon = 1e-5);
        assert_relative_eq!(fy, 0.76237, epsilon = 1e-5);
    }

    #[test]
    fn transverse_device_by_points_and_by_angles_agree() {
        // Footprint 6 m long, 4 m wide, centred on y = 0, z_b = 0: y_port = 2, y_stbd = −2,
        // x_fwd = 3, x_aft = −3. Cargo point (0, 2, 3), deck point (0, 6, 0):
        // d = (0, 4, −3), |d| = 5, u = (0, 0.8, −0.6).
        // α = atan2(3, 4) = atan(3/4) = 36.8699°, β = atan2(0, 4) = 0, pulls port, no
        // longitudinal pull.
        // Starboard edge (y = −2): r − e = (0, 4, 3); ((r − e) × u)_x = 4·(−0.6) − 3·0.8 = −4.8,
        // restoring sense −x → lever 4.8 m.
        // Port edge (y = 2): r − e = (0, 0, 3); ((r − e) × u)_x = 0·(−0.6) − 3·0.8 = −2.4, sense
        // +x → −2.4 m: does not resist.
        // μ = 0.3, sin α = 0.6, cos α = 0.8: f = 0.18 + 0.8 = 0.98, f_y = 0.98, f_x = 0.18.
        let base = footprint(6.0, 4.0);
        let by_points = Device::new(50.0, points([0.0, 2.0, 3.0], [0.0, 6.0, 0.0]), &base).unwrap();
        let alpha_deg = 0.75_f64.atan().to_degrees();
        assert_relative_eq!(alpha_deg, 36.8699, epsilon = 1e-4);
        let by_angles = Device::new(
            50.0,
            angles(alpha_deg, 0.0, Some(Transverse::Port), None, Some(4.8)),
            &base,
        )
        .unwrap();
        for device in [&by_points, &by_angles] {
            assert_relative_eq!(device.vertical_angle(), 0.75_f64.atan(), epsilon = 1e-12);
            assert_relative_eq!(device.horizontal_angle(), 0.0, epsilon = 1e-12);
            assert_eq!(device.pulls_transverse(), Some(Transverse::Port));
            assert_eq!(device.pulls_longitudinal(), None);
            assert_relative_eq!(device.efficiency_balance(0.3), 0.98, epsilon = 1e-12);
            assert_relative_eq!(device.efficiency_transverse(0.3), 0.98, epsilon = 1e-12);
            assert_relative_eq!(device.efficiency_longitudinal(0.3), 0.18, epsilon = 1e-12);
            assert_relative_eq!(
                device.tipping_lever(TippingEdge::Starboard).unwrap(),
                4.8,
                epsilon = 1e-12
            );
            assert_eq!(device.tipping_lever(TippingEdge::Port), None);
        }
        // The points form also sees the downward pull holding the cargo against tipping over
        // the forward and aft edges, which the angles form cannot express:
        // forward edge (x = 3): r − e = (−3, 0, 3); ((r − e) × u)_y = 3·0 − (−3)·(−0.6) = −1.8,
        // sense −y → lever 1.8 m; aft edge (x = −3): r − e = (3, 0, 3); 0 − 3·(−0.6) = 1.8,
        // sense +y → 1.8 m.
        for edge in [TippingEdge::Forward, TippingEdge::Aft] {
            assert_relative_eq!(by_points.tipping_lever(edge).unwrap(), 1.8, epsilon = 1e-12);
            assert_eq!(by_angles.tipping_lever(edge), None);
        }
    }

    #[test]
    fn oblique_device_by_points_and_by_angles_agree() {
        // Footprint 4 × 4 m centred on the origin, z_b = 0: y_port = 2, y_stbd = −2, x_fwd = 2,
        // x_aft = −2. Cargo point (1, −1, 2), deck point (4, −5, −3): d = (3, −4, −5),
        // |d| = √50 = 7.0711, u = (3, −4, −5)/√50.
        // α = atan2(5, √(9 + 16) = 5) = 45°, β = atan2(3, 4) = 36.8699°; pulls starboard and
        // forward.
        // Port (y = 2): r − e = (0, −3, 2); ((r − e) × d)_x = (−3)(−5) − 2·(−4) = 23,
        //   sense +x → 23/√50 = 3.2527 m.
        // Starboard (y = −2): r − e = (0, 1, 2); 1·(−5) − 2·(−4) = 3, sense −x → −0.4243: none.
        // Aft (x = −2): r − e = (3, 0, 2); ((r − e) × d)_y = 2·3 − 3·(−5) = 21,
        //   sense +y → 21/√50 = 2.9698 m.
        // Forward (x = 2): r − e = (−1, 0, 2); 2·3 − (−1)(−5) = 1, sense −y → −0.1414: none.
        // μ = 0.3, sin α = cos α = 0.70711, cos β = 0.8, sin β = 0.6:
        // f = 0.21213 + 0.70711 = 0.91924; f_y = 0.21213 + 0.56569 = 0.77782;
        // f_x = 0.21213 + 0.42426 = 0.63640.
        let base = footprint(4.0, 4.0);
        let by_points =
            Device::new(50.0, points([1.0, -1.0, 2.0], [4.0, -5.0, -3.0]), &base).unwrap();
        let port_lever = 23.0 / 50.0_f64.sqrt();
        assert_relative_eq!(port_lever, 3.2527, epsilon = 1e-4);
        let by_angles = Device::new(
            50.0,
            angles(
                45.0,
                0.75_f64.atan().to_degrees(),
                Some(Transverse::Starboard),
                Some(Longitudinal::Forward),
                Some(port_lever),
            ),
            &base,
        )
        .unwrap();
        for device in [&by_points, &by_angles] {
            assert_relative_eq!(
                device.vertical_angle(),
                std::f64::consts::FRAC_PI_4,
                epsilon = 1e-12
            );
            assert_relative_eq!(device.horizontal_angle(), 0.75_f64.atan(), epsilon = 1e-12);
            assert_eq!(device.pulls_transverse(), Some(Transverse::Starboard));
            assert_eq!(device.pulls_longitudinal(), Some(Longitudinal::Forward));
            assert_relative_eq!(device.efficiency_balance(0.3), 0.91924, epsilon = 1e-5);
            assert_relative_eq!(device.efficiency_transverse(0.3), 0.77782, epsilon = 1e-5);
            assert_relative_eq!(device.efficiency_longitudinal(0.3), 0.63640, epsilon = 1e-5);
            // u = (3, −4, −5)/√50 = (0.424264, −0.565685, −0.707107) = (0.6, −0.8, −1)/√2.
            let u = device.unit_pull() * 2f64.sqrt();
            assert_relative_eq!(u.x, 0.6, epsilon = 1e-12);
            assert_relative_eq!(u.y, -0.8, epsilon = 1e-12);
            assert_relative_eq!(u.z, -1.0, epsilon = 1e-12);
            assert_relative_eq!(
                device.tipping_lever(TippingEdge::Port).unwrap(),
                port_lever,
                epsilon = 1e-12
            );
            assert_eq!(device.tipping_lever(TippingEdge::Starboard), None);
            assert_eq!(device.tipping_lever(TippingEdge::Forward), None);
        }
        // The points form also knows its lever about the aft edge; the drawing's lever is about
        // the side edge only, so the angles form does not count against the end edges.
        assert_relative_eq!(
            by_points.tipping_lever(TippingEdge::Aft).unwrap(),
            21.0 / 50.0_f64.sqrt(),
            epsilon = 1e-12
        );
        assert_eq!(by_angles.tipping_lever(TippingEdge::Aft), None);
    }

    #[test]
    fn angles_form_resists_the_edges_opposite_its_pulls() {
        // Pulling toward port (and aft) resists tipping over the starboard edge; the drawing's
        // lever is about that side edge, not the forward one.
        let device = Device::new(
            10.0,
            angles(
                20.0,
                60.0,
                Some(Transverse::Port),
                Some(Longitudinal::Aft),
                Some(2.5),
            ),
            &footprint(4.0, 4.0),
        )
        .unwrap();
        let levers = TippingEdge::ALL.map(|edge| device.tipping_lever(edge));
        assert_eq!(levers, [None, Some(2.5), None, None]);
        // Without a lever the device does not count against any tip.
        let unlevered = angled(20.0, 60.0);
        assert!(
            TippingEdge::ALL
                .iter()
                .all(|&e| unlevered.tipping_lever(e).is_none())
        );
    }

    #[test]
    fn a_level_device_is_accepted_in_both_forms() {
        // A horizontal lashing to a bulkhead: cargo point (0, 2, 3), fixed point (0, 6, 3):
        // d = (0, 4, 0), u = (0, 1, 0), α = atan2(0, 4) = 0, β = 0, pulls port.
        // f = μ·0 + 1 = 1 = f_y, f_x = 0 + 1·sin 0 = 0 (Table 6 at α = 0: 1.00 whatever μ).
        // Starboard edge (y = −2): r − e = (0, 4, 3); ((r − e) × u)_x = 4·0 − 3·1 = −3, sense −x
        // → 3 m (the pull at 3 m above the deck holds the cargo against tipping to starboard);
        // port edge (y = 2): r − e = (0, 0, 3) → −3·(+1) = −3 m, does not resist; forward and
        // aft edges: ((r − e) × u)_y = (r − e)_z·u_x − (r − e)_x·u_z = 0, not counted.
        let base = footprint(6.0, 4.0);
        let by_points = Device::new(50.0, points([0.0, 2.0, 3.0], [0.0, 6.0, 3.0]), &base).unwrap();
        let by_angles = Device::new(
            50.0,
            angles(0.0, 0.0, Some(Transverse::Port), None, Some(3.0)),
            &base,
        )
        .unwrap();
        for device in [&by_points, &by_angles] {
            assert!(device.vertical_angle() == 0.0 && device.vertical_angle().is_sign_positive());
            assert_eq!(device.horizontal_angle(), 0.0);
            assert_eq!(device.pulls_transverse(), Some(Transverse::Port));
            assert_eq!(device.pulls_longitudinal(), None);
            assert_relative_eq!(device.efficiency_balance(0.3), 1.0, epsilon = 1e-12);
            assert_relative_eq!(device.efficiency_transverse(0.3), 1.0, epsilon = 1e-12);
            assert_relative_eq!(device.efficiency_longitudinal(0.3), 0.0, epsilon = 1e-12);
            assert_eq!(device.unit_pull(), ShipVector::new(0.0, 1.0, 0.0));
            assert_relative_eq!(
                device.tipping_lever(TippingEdge::Starboard).unwrap(),
                3.0,
                epsilon = 1e-12
            );
            for edge in [TippingEdge::Port, TippingEdge::Forward, TippingEdge::Aft] {
                assert_eq!(device.tipping_lever(edge), None, "{edge:?}");
            }
        }
        // Height noise within 1e-9·|d| (4e-9 m here) is level, not a rejection.
        let noisy = Device::new(50.0, points([0.0, 2.0, 3.0], [0.0, 6.0, 3.0 + 1e-9]), &base);
        assert_eq!(noisy.unwrap().vertical_angle(), 0.0);
    }

    #[test]
    fn vertical_device_has_no_direction_and_only_adds_friction() {
        // Cargo point (0, 0, 3), deck point (0, 0, 0): d = (0, 0, −3), α = 90°, β = 0, no
        // horizontal pull. f = μ·1 + 0 = μ = 0.3 in every table.
        // Port edge (y = 2): r − e = (0, −2, 3); ((r − e) × u)_x = (−2)(−1) − 3·0 = 2, sense +x
        // → 2 m, and by symmetry 2 m about every edge of the 4 × 4 m footprint.
        let device = Device::new(
            10.0,
            points([0.0, 0.0, 3.0], [0.0, 0.0, 0.0]),
            &footprint(4.0, 4.0),
        )
        .unwrap();
        assert_relative_eq!(
            device.vertical_angle(),
            std::f64::consts::FRAC_PI_2,
            epsilon = 1e-12
        );
        assert_eq!(device.horizontal_angle(), 0.0);
        assert_eq!(device.pulls_transverse(), None);
        assert_eq!(device.pulls_longitudinal(), None);
        assert_relative_eq!(device.efficiency_balance(0.3), 0.3, epsilon = 1e-12);
        assert_relative_eq!(device.efficiency_transverse(0.3), 0.3, epsilon = 1e-12);
        assert_relative_eq!(device.efficiency_longitudinal(0.3), 0.3, epsilon = 1e-12);
        assert_eq!(device.unit_pull(), ShipVector::new(0.0, 0.0, -1.0));
        for edge in TippingEdge::ALL {
            assert_relative_eq!(device.tipping_lever(edge).unwrap(), 2.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn rejections_name_the_field() {
        let base = footprint(4.0, 4.0);
        let good = points([0.0, 2.0, 3.0], [0.0, 6.0, 0.0]);
        let reject =
            |msl: f64, geometry: DeviceGeometry| Device::new(msl, geometry, &base).unwrap_err();
        let coincide = reject(10.0, points([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]));
        assert_eq!(coincide.field, DeviceField::DeckPoint);
        assert_eq!(
            coincide.problem.message(),
            "the cargo point and the deck point coincide"
        );
        let below = "must not be above the cargo point \
                     (the tables cover devices pulling level or down, 0° ≤ α ≤ 90°)";
        for deck in [[0.0, 6.0, 3.0 + 1e-6], [0.0, 6.0, 4.0], [0.0, 2.0, 5.0]] {
            let error = reject(10.0, points([0.0, 2.0, 3.0], deck));
            assert_eq!(error.field, DeviceField::DeckPoint);
            assert_eq!(error.problem.message(), below);
        }
        for msl in [0.0, -1.0, f64::NAN, 2.0e5] {
            assert_eq!(reject(msl, good).field, DeviceField::Msl);
        }
        assert_eq!(
            reject(0.0, good).problem.message(),
            "must be greater than 0"
        );
        let strength =
            Device::from_breaking_strength(0.0, DeviceKind::Chains, good, &base).unwrap_err();
        assert_eq!(strength.field, DeviceField::BreakingStrength);
        let wide = reject(10.0, angles(30.0, 95.0, Some(Transverse::Port), None, None));
        assert_eq!(wide.field, DeviceField::HorizontalAngle);
        assert_eq!(wide.problem.message(), "must be between 0 and 90 (degrees)");
        for alpha in [-5.0, 95.0, f64::INFINITY] {
            let steep = reject(10.0, angles(alpha, 0.0, None, None, None));
            assert_eq!(steep.field, DeviceField::VerticalAngle);
        }
        let lever = reject(10.0, angles(30.0, 0.0, None, None, Some(-1.0)));
        assert_eq!(lever.field, DeviceField::TippingLever);
        // A lever names the side edge opposite the transverse pull: without one, no edge.
        for longitudinal in [None, Some(Longitudinal::Forward)] {
            let sideless = reject(10.0, angles(30.0, 0.0, None, longitudinal, Some(1.0)));
            assert_eq!(sideless.field, DeviceField::TippingLever);
            assert_eq!(sideless.problem.message(), LEVER_NEEDS_A_SIDE);
        }
        let far = reject(10.0, points([f64::NAN, 2.0, 3.0], [0.0, 6.0, 0.0]));
        assert_eq!(far.field, DeviceField::CargoPoint);
        assert_eq!(far.problem.message(), "x must be a finite number");
        assert_eq!(far.to_string(), "cargo point x must be a finite number");
        // The angle limits themselves are accepted.
        let side = Some(Transverse::Port);
        assert!(Device::new(10.0, angles(0.0, 0.0, side, None, Some(0.0)), &base).is_ok());
        assert!(Device::new(10.0, angles(90.0, 90.0, None, None, None), &base).is_ok());
    }
}
