//! The securing balance shared by the CSS Code Annex 13 method (`crate::css::balances`) and the
//! checks on the direct method's loads (`super::direct`): sliding and tipping capacities with
//! the contribution of each securing device (`docs/css-annex13.md` §4).
//!
//! ```text
//! sliding:  demand ≤ friction + Σ CS_i·f_i        (devices that do not pull with the slide)
//! tipping:  demand ≤ weight moment + k·Σ CS_i·c_i  (devices that hold that edge down)
//! CSS balance of forces: CS = MSL/1.5, f = μ·sin α + cos α, k = 0.9
//!   transverse:   F_y ≤ μ·m·g + Σ CS·f;   F_y·a ≤ b·m·g + 0.9·Σ CS·c
//!   longitudinal: F_x ≤ μ·(m·g − f_z·F_z) + Σ CS·f
//! CSS alternative method: CS = MSL/1.35, f_y = μ·sin α + cos α·cos β, f_x = μ·sin α + cos α·sin β;
//!   every capacity × 1.15 for short voyages (Appendix 4)
//! rule of thumb: Σ MSL of the devices on a side (α ≤ 60°) ≥ m·g
//! direct method: CS = MSL / safety factor, f_y and f_x as in the alternative method, k = 1;
//!   friction μ·N and restoring moments from the direct loads
//! ```

use crate::ShipVector;
use crate::cargo::footprint::TippingEdge;
use crate::direct::trends::{Trend, TrendUnit};
use crate::securing::device::{Device, Longitudinal, Transverse};

/// The checks of a securing arrangement, in report order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Check {
    /// Sliding toward port, held by devices that pull toward starboard.
    SlidePort,
    /// Sliding toward starboard, held by devices that pull toward port.
    SlideStarboard,
    /// Sliding forward, held by devices that pull aft.
    SlideForward,
    /// Sliding aft, held by devices that pull forward.
    SlideAft,
    /// Tipping over an edge of the footprint.
    Tip(TippingEdge),
    /// The rule of thumb against moving toward port.
    RuleOfThumbPort,
    /// The rule of thumb against moving toward starboard.
    RuleOfThumbStarboard,
}

impl Check {
    /// Its place in report order (slides, tips in the order of [`TippingEdge::ALL`], rules of
    /// thumb).
    pub fn index(self) -> usize {
        match self {
            Check::SlidePort => 0,
            Check::SlideStarboard => 1,
            Check::SlideForward => 2,
            Check::SlideAft => 3,
            Check::Tip(edge) => 4 + edge.index(),
            Check::RuleOfThumbPort => 8,
            Check::RuleOfThumbStarboard => 9,
        }
    }

    /// The unit of its demand and capacity: tipping checks balance moments, the others forces.
    pub fn unit(self) -> TrendUnit {
        match self {
            Check::Tip(_) => TrendUnit::KilonewtonMetre,
            Check::SlidePort
            | Check::SlideStarboard
            | Check::SlideForward
            | Check::SlideAft
            | Check::RuleOfThumbPort
            | Check::RuleOfThumbStarboard => TrendUnit::Kilonewton,
        }
    }
}

/// One device's share of a capacity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviceContribution {
    /// Index of the device in the cargo's list.
    pub device: usize,
    /// Its calculated strength CS (or its MSL for the rule of thumb), in kN.
    pub calculated_strength: f64,
    /// Its efficiency f for a sliding check, dimensionless.
    pub efficiency: Option<f64>,
    /// Its lever arm c about the edge for a tipping check, in m.
    pub lever: Option<f64>,
    /// What it adds to the capacity, in kN or kN·m.
    pub contribution: f64,
}

/// A balance: demand against friction, weight and devices.
#[derive(Debug, Clone, PartialEq)]
pub struct Balance {
    /// The check it is.
    pub check: Check,
    /// What the load asks, in kN or kN·m.
    pub demand: f64,
    /// The friction part of the capacity, in kN (sliding checks).
    pub friction: Option<f64>,
    /// The weight part of the capacity: the restoring moment of the weight, in kN·m (tipping
    /// checks).
    pub weight: Option<f64>,
    /// Each counted device's share.
    pub devices: Vec<DeviceContribution>,
    /// Multiplies the capacity (1.15 for short voyages by the alternative method, else 1).
    pub capacity_factor: f64,
}

impl Balance {
    /// friction + weight + Σ contributions, times the capacity factor, in kN or kN·m.
    pub fn capacity(&self) -> f64 {
        let devices: f64 = self.devices.iter().map(|device| device.contribution).sum();
        (self.friction.unwrap_or(0.0) + self.weight.unwrap_or(0.0) + devices) * self.capacity_factor
    }

    /// The balance in the trend shape.
    pub fn trend(&self) -> Trend {
        Trend::new(self.demand, self.capacity())
    }
}

/// Which devices count for a sliding check and with which efficiency.
pub(crate) fn sliding(
    check: Check,
    demand: f64,
    friction: f64,
    devices: &[Device],
    strength: impl Fn(&Device) -> f64,
    resists: impl Fn(&Device) -> Option<f64>,
) -> Balance {
    let devices = devices
        .iter()
        .enumerate()
        .filter_map(|(index, device)| {
            let efficiency = resists(device)?;
            let calculated_strength = strength(device);
            Some(DeviceContribution {
                device: index,
                calculated_strength,
                efficiency: Some(efficiency),
                lever: None,
                contribution: calculated_strength * efficiency,
            })
        })
        .collect();
    Balance {
        check,
        demand,
        friction: Some(friction),
        weight: None,
        devices,
        capacity_factor: 1.0,
    }
}

pub(crate) fn tipping(
    check: Check,
    demand: f64,
    weight_moment: f64,
    devices: &[Device],
    strength: impl Fn(&Device) -> f64,
    edge: TippingEdge,
    device_factor: f64,
) -> Balance {
    let devices = devices
        .iter()
        .enumerate()
        .filter_map(|(index, device)| {
            let lever = device.tipping_lever(edge)?;
            let calculated_strength = strength(device);
            Some(DeviceContribution {
                device: index,
                calculated_strength,
                efficiency: None,
                lever: Some(lever),
                contribution: device_factor * calculated_strength * lever,
            })
        })
        .collect();
    Balance {
        check,
        demand,
        friction: None,
        weight: Some(weight_moment),
        devices,
        capacity_factor: 1.0,
    }
}

/// A direction of sliding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Slide {
    Port,
    Starboard,
    Forward,
    Aft,
}

impl Slide {
    pub(crate) const ALL: [(Slide, Check); 4] = [
        (Slide::Port, Check::SlidePort),
        (Slide::Starboard, Check::SlideStarboard),
        (Slide::Forward, Check::SlideForward),
        (Slide::Aft, Check::SlideAft),
    ];

    pub(crate) fn is_transverse(self) -> bool {
        matches!(self, Slide::Port | Slide::Starboard)
    }

    /// The unit vector the cargo moves along, in ship axes.
    fn direction(self) -> ShipVector {
        match self {
            Slide::Port => ShipVector::y(),
            Slide::Starboard => -ShipVector::y(),
            Slide::Forward => ShipVector::x(),
            Slide::Aft => -ShipVector::x(),
        }
    }

    /// Whether `device` is said to pull against this slide (the direction it pulls toward
    /// along this slide's axis is the opposite one).
    pub(crate) fn pulled_against_by(self, device: &Device) -> bool {
        match self {
            Slide::Port => device.pulls_transverse() == Some(Transverse::Starboard),
            Slide::Starboard => device.pulls_transverse() == Some(Transverse::Port),
            Slide::Forward => device.pulls_longitudinal() == Some(Longitudinal::Aft),
            Slide::Aft => device.pulls_longitudinal() == Some(Longitudinal::Forward),
        }
    }
}

/// How a device's efficiency against a slide is reckoned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Efficiency {
    /// Table 6, `f = μ·sin α + cos α`, for the devices that pull against the slide and mainly
    /// along its axis (β ≤ 45° for a transverse slide, β > 45° for a longitudinal one), so
    /// that each device counts in one direction and a slight skew changes nothing. A device
    /// without a horizontal pull (α = 90°) has no such axis and holds by friction whichever
    /// way the cargo slides: `f = μ·sin α`, Table 6's value at 90° (μ), in all four slides, as
    /// Table 7 gives it in the alternative method.
    BalanceOfForces,
    /// Resolved along the slide's axis (Table 7 and the direct method):
    /// `f = μ·sin α + cos α·(cos β | sin β)` for a device pulling against the slide, `μ·sin α`
    /// for one without a component along the slide's axis, and nothing for a device whose
    /// horizontal pull has a component along the slide direction (the Code counts only the
    /// devices that pull against it: `docs/css-annex13.md` §4.4).
    Resolved,
}

impl Efficiency {
    /// The efficiency of `device` against `slide`, or `None` when it does not count.
    pub(crate) fn of(self, device: &Device, slide: Slide, mu: f64) -> Option<f64> {
        match self {
            Efficiency::BalanceOfForces => {
                let pull = device.unit_pull();
                if pull.x == 0.0 && pull.y == 0.0 {
                    let friction = mu * -pull.z;
                    return (friction > 0.0).then_some(friction);
                }
                let beta = device.horizontal_angle();
                let along_axis = if slide.is_transverse() {
                    beta <= std::f64::consts::FRAC_PI_4
                } else {
                    beta > std::f64::consts::FRAC_PI_4
                };
                (along_axis && slide.pulled_against_by(device))
                    .then(|| device.efficiency_balance(mu))
            }
            Efficiency::Resolved => {
                let pull = device.unit_pull();
                // u·e > 0: the horizontal pull has a component along the slide; the device
                // goes slack as the cargo moves toward it and is credited nothing.
                let with_slide = pull.dot(&slide.direction());
                if with_slide > 0.0 {
                    return None;
                }
                // μ·sin α + cos α·(cos β | sin β), or μ·sin α alone without a component along
                // the slide's axis.
                let efficiency = mu * -pull.z - with_slide;
                (efficiency > 0.0).then_some(efficiency)
            }
        }
    }
}

/// The four sliding balances: demand per direction, friction per axis.
pub(crate) fn slides(
    demand: impl Fn(Slide) -> f64,
    friction: impl Fn(Slide) -> f64,
    devices: &[Device],
    strength: impl Fn(&Device) -> f64 + Copy,
    efficiency: Efficiency,
    mu: f64,
) -> Vec<Balance> {
    Slide::ALL
        .iter()
        .map(|&(slide, check)| {
            sliding(
                check,
                demand(slide),
                friction(slide),
                devices,
                strength,
                |device| efficiency.of(device, slide, mu),
            )
        })
        .collect()
}

#[cfg(test)]
pub(crate) mod tests {
    //! Test fixtures of the securing balances, shared by the CSS and the direct checks.

    use super::*;
    use crate::ShipPoint;
    use crate::cargo::Cargo;
    use crate::cargo::distribution::MassDistribution;
    use crate::fixtures::block;
    use crate::quantities::FrictionCoefficient;
    use crate::securing::device::{DeviceAngles, DeviceGeometry};
    use approx::assert_relative_eq;

    /// A 20 t crate of 4 × 2 × 2 m on deck low, CoG 1 m above the deck (z_b = 10) at
    /// x = 107.2 m = 0.8·134 m from the aft perpendicular, μ = 0.3.
    pub(crate) fn crate_on_deck() -> Cargo {
        Cargo::new(
            MassDistribution::continuum(vec![block(20.0, [107.2, 0.0, 11.0], [4.0, 2.0, 2.0])])
                .unwrap(),
            None,
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap()
    }

    /// A 100 kN lashing from (107.2, ±1, 12) on the crate's side to (107.2, ±3, 10) on deck:
    /// d = (0, ±2, −2), α = 45°, β = 0, pulling to port (+) or starboard (−).
    pub(crate) fn side_lashing(cargo: &Cargo, side: f64) -> Device {
        Device::new(
            100.0,
            DeviceGeometry::Points {
                cargo_point: ShipPoint::new(107.2, side, 12.0),
                deck_point: ShipPoint::new(107.2, 3.0 * side, 10.0),
            },
            cargo.footprint(),
        )
        .unwrap()
    }

    pub(crate) fn find(balances: &[Balance], check: Check) -> &Balance {
        balances
            .iter()
            .find(|balance| balance.check == check)
            .unwrap()
    }

    /// A 100 kN device given by its angles, without a lever.
    pub(crate) fn steep(
        vertical_deg: f64,
        horizontal_deg: f64,
        way: Option<Longitudinal>,
    ) -> Device {
        Device::new(
            100.0,
            DeviceGeometry::Angles(DeviceAngles {
                vertical_deg,
                horizontal_deg,
                pulls_transverse: Some(Transverse::Port),
                pulls_longitudinal: way,
                tipping_lever_m: None,
            }),
            crate_on_deck().footprint(),
        )
        .unwrap()
    }

    /// The summed device contributions of `check`, in kN.
    pub(crate) fn credited(balances: &[Balance], check: Check) -> f64 {
        find(balances, check)
            .devices
            .iter()
            .map(|device| device.contribution)
            .sum()
    }

    /// The port lashing of [`steep`] adds nothing to `slide_port` (its capacity is the crate's
    /// friction, 0.3·196.2 = 58.86 kN) and `starboard_credit` (kN) to `slide_starboard`.
    pub(crate) fn assert_slack_and_held(balances: &[Balance], starboard_credit: f64) {
        let port = find(balances, Check::SlidePort);
        assert!(port.devices.is_empty(), "{:?}", port.devices);
        assert_relative_eq!(port.capacity(), 58.86, epsilon = 1e-9);
        assert_relative_eq!(
            credited(balances, Check::SlideStarboard),
            starboard_credit,
            epsilon = 1e-4
        );
    }
}
