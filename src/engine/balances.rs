//! Securing balances: sliding and tipping capacities with the contribution of each securing
//! device, by the IMO CSS Code Annex 13 (`docs/css-annex13.md`) and on the direct method's
//! loads (`docs/model.md` §5–6).
//!
//! ```text
//! sliding:  demand ≤ friction + Σ CS_i·f_i        (devices that pull against the slide)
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

use super::cargo::Cargo;
use super::css_accelerations::CssAccelerations;
use super::loads::CargoLoads;
use super::quantities::Gravity;
use super::securing::{Device, Longitudinal, TippingEdge, Transverse};
use super::trends::Trend;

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
    /// Tipping over the port edge.
    TipPort,
    /// Tipping over the starboard edge.
    TipStarboard,
    /// Tipping over the forward edge.
    TipForward,
    /// Tipping over the aft edge.
    TipAft,
    /// The rule of thumb against moving toward port.
    RuleOfThumbPort,
    /// The rule of thumb against moving toward starboard.
    RuleOfThumbStarboard,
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
    /// The weight part of the capacity, in kN·m (tipping checks) or kN (rule of thumb demand).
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
fn sliding(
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

fn tipping(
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

/// The device efficiency of one sliding direction: `None` when the device does not pull
/// against a slide toward `side` / `way`.
fn against_transverse(device: &Device, slide_toward: Transverse) -> bool {
    matches!(
        (device.pulls_transverse(), slide_toward),
        (Some(Transverse::Starboard), Transverse::Port)
            | (Some(Transverse::Port), Transverse::Starboard)
    )
}

fn against_longitudinal(device: &Device, slide_toward: Longitudinal) -> bool {
    matches!(
        (device.pulls_longitudinal(), slide_toward),
        (Some(Longitudinal::Aft), Longitudinal::Forward)
            | (Some(Longitudinal::Forward), Longitudinal::Aft)
    )
}

/// The method of a CSS Annex 13 assessment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CssMethod {
    /// Annex 13 §7.2: CS = MSL/1.5, Table 6 efficiencies.
    BalanceOfForces,
    /// Annex 13 §7.3: CS = MSL/1.35, Table 7 efficiencies.
    Alternative,
}

/// Options of a CSS Annex 13 assessment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CssOptions {
    /// The method.
    pub method: CssMethod,
    /// f_z of the longitudinal balance, dimensionless (1.0 conservative; the 2020 example uses 0.8).
    pub vertical_factor: f64,
    /// Voyage of at most 72 h: capacities × 1.15 by the alternative method (Appendix 4).
    pub short_voyage: bool,
}

/// Steepest device counted by the rule of thumb, in rad (60°).
const RULE_OF_THUMB_STEEPEST: f64 = std::f64::consts::FRAC_PI_3;

/// The CSS Annex 13 balances of a cargo item with its devices.
pub fn css_balances(
    cargo: &Cargo,
    devices: &[Device],
    css: &CssAccelerations,
    options: &CssOptions,
    gravity: Gravity,
) -> Vec<Balance> {
    let moments = cargo.moments();
    let footprint = cargo.footprint();
    let (mass, g, mu) = (moments.mass, gravity.get(), cargo.friction().get());
    let weight = mass * g;
    let cog = moments.center_of_gravity;
    let forces = css.external_forces;
    let (divisor, capacity_factor) = match options.method {
        CssMethod::BalanceOfForces => (1.5, 1.0),
        CssMethod::Alternative => (1.35, if options.short_voyage { 1.15 } else { 1.0 }),
    };
    let strength = |device: &Device| device.msl() / divisor;
    let transverse_efficiency = |device: &Device| match options.method {
        CssMethod::BalanceOfForces => device.efficiency_balance(mu),
        CssMethod::Alternative => device.efficiency_transverse(mu),
    };
    let longitudinal_efficiency = |device: &Device| match options.method {
        CssMethod::BalanceOfForces => device.efficiency_balance(mu),
        CssMethod::Alternative => device.efficiency_longitudinal(mu),
    };
    let transverse_friction = mu * weight;
    let longitudinal_friction = mu * (weight - options.vertical_factor * forces.z);
    let height = cog.z - footprint.contact_z();
    let mut balances = vec![
        sliding(
            Check::SlidePort,
            forces.y,
            transverse_friction,
            devices,
            strength,
            |device| {
                against_transverse(device, Transverse::Port).then(|| transverse_efficiency(device))
            },
        ),
        sliding(
            Check::SlideStarboard,
            forces.y,
            transverse_friction,
            devices,
            strength,
            |device| {
                against_transverse(device, Transverse::Starboard)
                    .then(|| transverse_efficiency(device))
            },
        ),
        sliding(
            Check::SlideForward,
            forces.x,
            longitudinal_friction,
            devices,
            strength,
            |device| {
                against_longitudinal(device, Longitudinal::Forward)
                    .then(|| longitudinal_efficiency(device))
            },
        ),
        sliding(
            Check::SlideAft,
            forces.x,
            longitudinal_friction,
            devices,
            strength,
            |device| {
                against_longitudinal(device, Longitudinal::Aft)
                    .then(|| longitudinal_efficiency(device))
            },
        ),
        tipping(
            Check::TipPort,
            forces.y * height,
            (footprint.port_edge_y() - cog.y) * weight,
            devices,
            strength,
            TippingEdge::Port,
            0.9,
        ),
        tipping(
            Check::TipStarboard,
            forces.y * height,
            (cog.y - footprint.starboard_edge_y()) * weight,
            devices,
            strength,
            TippingEdge::Starboard,
            0.9,
        ),
    ];
    for balance in &mut balances {
        balance.capacity_factor = capacity_factor;
    }
    for (check, slide_toward) in [
        (Check::RuleOfThumbPort, Transverse::Port),
        (Check::RuleOfThumbStarboard, Transverse::Starboard),
    ] {
        let counted = |device: &Device| {
            (against_transverse(device, slide_toward)
                && device.vertical_angle() <= RULE_OF_THUMB_STEEPEST)
                .then_some(1.0)
        };
        let mut balance = sliding(check, weight, 0.0, devices, Device::msl, counted);
        balance.friction = None;
        balances.push(balance);
    }
    balances
}

/// The securing checks of a cargo item on the direct method's loads.
pub fn direct_balances(
    cargo: &Cargo,
    devices: &[Device],
    loads: &CargoLoads,
    safety_factor: f64,
) -> Vec<Balance> {
    let mu = cargo.friction().get();
    let strength = |device: &Device| device.msl() / safety_factor;
    let force = loads.force;
    let friction = loads.friction_capacity;
    let transverse = |slide_toward| {
        move |device: &Device| {
            against_transverse(device, slide_toward).then(|| device.efficiency_transverse(mu))
        }
    };
    let longitudinal = |slide_toward| {
        move |device: &Device| {
            against_longitudinal(device, slide_toward).then(|| device.efficiency_longitudinal(mu))
        }
    };
    let edge = |check, moments: super::loads::EdgeMoments, edge| {
        tipping(
            check,
            moments.overturning,
            moments.restoring,
            devices,
            strength,
            edge,
            1.0,
        )
    };
    vec![
        sliding(
            Check::SlidePort,
            force.y,
            friction,
            devices,
            strength,
            transverse(Transverse::Port),
        ),
        sliding(
            Check::SlideStarboard,
            -force.y,
            friction,
            devices,
            strength,
            transverse(Transverse::Starboard),
        ),
        sliding(
            Check::SlideForward,
            force.x,
            friction,
            devices,
            strength,
            longitudinal(Longitudinal::Forward),
        ),
        sliding(
            Check::SlideAft,
            -force.x,
            friction,
            devices,
            strength,
            longitudinal(Longitudinal::Aft),
        ),
        edge(Check::TipPort, loads.tip_port, TippingEdge::Port),
        edge(
            Check::TipStarboard,
            loads.tip_starboard,
            TippingEdge::Starboard,
        ),
        edge(Check::TipForward, loads.tip_forward, TippingEdge::Forward),
        edge(Check::TipAft, loads.tip_aft, TippingEdge::Aft),
    ]
}
