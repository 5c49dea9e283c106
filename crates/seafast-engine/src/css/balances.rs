//! The CSS Code Annex 13 assessment of a securing arrangement (`docs/css-annex13.md` §4):
//! the balances of forces and moments by the balance-of-forces or the alternative method, and
//! the rule of thumb.
//!
//! ```text
//! balance of forces: CS = MSL/1.5, f = μ·sin α + cos α, k = 0.9
//!   transverse:   F_y ≤ μ·m·g + Σ CS·f;   F_y·a ≤ b·m·g + 0.9·Σ CS·c
//!   longitudinal: F_x ≤ μ·(m·g − f_z·F_z) + Σ CS·f
//! alternative method: CS = MSL/1.35, f_y = μ·sin α + cos α·cos β, f_x = μ·sin α + cos α·sin β;
//!   every capacity × 1.15 for short voyages (Appendix 4)
//! rule of thumb: Σ MSL of the devices on a side (α ≤ 60°) ≥ m·g
//! ```

use crate::cargo::Cargo;
use crate::cargo::footprint::TippingEdge;
use crate::css::accelerations::CssAccelerations;
use crate::quantities::Gravity;
use crate::securing::balance::{Balance, Check, Efficiency, Slide, slides, sliding, tipping};
use crate::securing::device::Device;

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
    let efficiency = match options.method {
        CssMethod::BalanceOfForces => Efficiency::BalanceOfForces,
        CssMethod::Alternative => Efficiency::Resolved,
    };
    // A vertical acceleration beyond g leaves no normal force, not a negative one.
    let longitudinal_friction = mu * (weight - options.vertical_factor * forces.z).max(0.0);
    let height = cog.z - footprint.contact_z();
    // The Code's forces are magnitudes: both ways along an axis have the same demand.
    let mut balances = slides(
        |slide| {
            if slide.is_transverse() {
                forces.y
            } else {
                forces.x
            }
        },
        |slide| {
            if slide.is_transverse() {
                mu * weight
            } else {
                longitudinal_friction
            }
        },
        devices,
        strength,
        efficiency,
        mu,
    );
    balances.extend([
        tipping(
            Check::Tip(TippingEdge::Port),
            forces.y * height,
            (footprint.port_edge_y() - cog.y) * weight,
            devices,
            strength,
            TippingEdge::Port,
            0.9,
        ),
        tipping(
            Check::Tip(TippingEdge::Starboard),
            forces.y * height,
            (cog.y - footprint.starboard_edge_y()) * weight,
            devices,
            strength,
            TippingEdge::Starboard,
            0.9,
        ),
    ]);
    for balance in &mut balances {
        balance.capacity_factor = capacity_factor;
    }
    for (check, slide) in [
        (Check::RuleOfThumbPort, Slide::Port),
        (Check::RuleOfThumbStarboard, Slide::Starboard),
    ] {
        let counted = |device: &Device| {
            (slide.pulled_against_by(device) && device.vertical_angle() <= RULE_OF_THUMB_STEEPEST)
                .then_some(1.0)
        };
        let mut balance = sliding(check, weight, 0.0, devices, Device::msl, counted);
        balance.friction = None;
        balances.push(balance);
    }
    balances
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use crate::css::accelerations::{
        CssShip, ExposedAreas, Rounding, StowageLevel, css_accelerations,
    };
    use crate::securing::balance::tests::{
        assert_slack_and_held, crate_on_deck, credited, find, side_lashing, steep,
    };
    use crate::securing::device::{DeviceAngles, DeviceGeometry, Longitudinal, Transverse};
    use approx::assert_relative_eq;

    /// The same lashing as a surveyor reads it: α = 45°, β = 0, and the lever arm about the
    /// far edge: r − e = (0, 2, 2), u = (0, ∓0.7071, −0.7071) ⇒ |(r − e) × u|_x = 2√2 m.
    fn side_lashing_by_angles(cargo: &Cargo, pulls: Transverse) -> Device {
        Device::new(
            100.0,
            DeviceGeometry::Angles(DeviceAngles {
                vertical_deg: 45.0,
                horizontal_deg: 0.0,
                pulls_transverse: Some(pulls),
                pulls_longitudinal: None,
                tipping_lever_m: Some(2.0 * 2f64.sqrt()),
            }),
            cargo.footprint(),
        )
        .unwrap()
    }

    /// L = 134 m, B = 20 m, 14.5 kn, GM = 1.5 m (B/GM = 13.3 ≥ 13): the TDC Code ship.
    fn css_forces() -> CssAccelerations {
        let ship = CssShip::new(134.0, 20.0, 14.5, 1.5).unwrap();
        css_accelerations(
            &ship,
            StowageLevel::OnDeckLow,
            0.8,
            20.0,
            &ExposedAreas::of_bounding_box(StowageLevel::OnDeckLow, 4.0, 2.0, 2.0),
            None,
            Rounding::Table,
        )
    }

    fn options(method: CssMethod) -> CssOptions {
        CssOptions {
            method,
            vertical_factor: 1.0,
            short_voyage: false,
        }
    }

    #[test]
    fn balance_of_forces_worked_by_hand() {
        // a_y = 6.5·0.81·1.00 = 5.265 m/s² (deck low, 0.8L, Table 3 at 134 m/14.5 kn = 0.81);
        // wind_y = L·H = 8 kN, sloshing_y = L·min(H, 2) = 8 kN ⇒ F_y = 20·5.265 + 16 = 121.3 kN.
        // Slide to port: μ·m·g = 0.3·196.2 = 58.86 kN, plus the starboard lashing:
        // CS = 100/1.5 = 66.667 kN, f = 0.3·sin 45° + cos 45° = 0.919239 ⇒ 61.283 kN;
        // capacity 120.143 kN < 121.3 kN: it slides (utilisation 1.00963).
        let cargo = crate_on_deck();
        let devices = vec![side_lashing(&cargo, 1.0), side_lashing(&cargo, -1.0)];
        let css = css_forces();
        assert_relative_eq!(css.external_forces.y, 121.3, epsilon = 1e-9);
        let balances = css_balances(
            &cargo,
            &devices,
            &css,
            &options(CssMethod::BalanceOfForces),
            Gravity::STANDARD,
        );
        let port = find(&balances, Check::SlidePort);
        assert_eq!(port.devices.len(), 1);
        assert_eq!(
            port.devices[0].device, 1,
            "only the lashing pulling to starboard holds"
        );
        assert_relative_eq!(
            port.capacity(),
            58.86 + 100.0 / 1.5 * 0.919_238_815_5,
            epsilon = 1e-6
        );
        assert!(port.trend().occurs());
        // Tip over the port edge: a = 1 m, b = 1 m: demand 121.3 kN·m;
        // capacity 1·196.2 + 0.9·66.667·2.828427 = 196.2 + 169.706 = 365.906 kN·m.
        let tip = find(&balances, Check::Tip(TippingEdge::Port));
        assert_relative_eq!(tip.demand, 121.3, epsilon = 1e-9);
        assert_relative_eq!(
            tip.capacity(),
            196.2 + 0.9 * 100.0 / 1.5 * 2.0 * 2f64.sqrt(),
            epsilon = 1e-6
        );
        // Longitudinal: a_x = 2.9·0.81 = 2.349, F_x = 46.98 + wind 4 + sloshing 4 = 54.98 kN;
        // a_z = 7.6·0.81 = 6.156, F_z = 123.12 kN; no device pulls lengthwise:
        // capacity 0.3·(196.2 − 1.0·123.12) = 21.924 kN.
        let forward = find(&balances, Check::SlideForward);
        assert_relative_eq!(forward.demand, 54.98, epsilon = 1e-9);
        assert_relative_eq!(forward.capacity(), 21.924, epsilon = 1e-9);
        // Rule of thumb: 100 kN of MSL against m·g = 196.2 kN per side: fails.
        let rule = find(&balances, Check::RuleOfThumbPort);
        assert_relative_eq!(rule.demand, 196.2, epsilon = 1e-9);
        assert_relative_eq!(rule.capacity(), 100.0);
    }

    #[test]
    fn alternative_method_and_short_voyage() {
        // CS = 100/1.35 = 74.074 kN, f_y = 0.3·sin 45° + cos 45°·cos 0° = 0.919239 ⇒ 68.092 kN;
        // capacity (58.86 + 68.092) = 126.952 kN; a short voyage multiplies it by 1.15 = 145.995.
        let cargo = crate_on_deck();
        let devices = vec![side_lashing(&cargo, -1.0)];
        let css = css_forces();
        let long = css_balances(
            &cargo,
            &devices,
            &css,
            &options(CssMethod::Alternative),
            Gravity::STANDARD,
        );
        let expected = 58.86 + 100.0 / 1.35 * 0.919_238_815_5;
        assert_relative_eq!(
            find(&long, Check::SlidePort).capacity(),
            expected,
            epsilon = 1e-6
        );
        let short = CssOptions {
            short_voyage: true,
            ..options(CssMethod::Alternative)
        };
        let short = css_balances(&cargo, &devices, &css, &short, Gravity::STANDARD);
        assert_relative_eq!(
            find(&short, Check::SlidePort).capacity(),
            1.15 * expected,
            epsilon = 1e-6
        );
    }

    #[test]
    fn both_geometry_forms_give_the_same_balances() {
        let cargo = crate_on_deck();
        let css = css_forces();
        let by_points = vec![side_lashing(&cargo, 1.0), side_lashing(&cargo, -1.0)];
        let by_angles = vec![
            side_lashing_by_angles(&cargo, Transverse::Port),
            side_lashing_by_angles(&cargo, Transverse::Starboard),
        ];
        for method in [CssMethod::BalanceOfForces, CssMethod::Alternative] {
            let a = css_balances(
                &cargo,
                &by_points,
                &css,
                &options(method),
                Gravity::STANDARD,
            );
            let b = css_balances(
                &cargo,
                &by_angles,
                &css,
                &options(method),
                Gravity::STANDARD,
            );
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(x.check, y.check);
                assert_relative_eq!(x.capacity(), y.capacity(), epsilon = 1e-9);
            }
        }
    }

    #[test]
    fn a_device_pulling_with_the_slide_is_credited_nothing() {
        // Alternative method, μ = 0.3, CS = 100/1.35 = 74.0741 kN; sin 80° = 0.984808,
        // cos 80° = 0.173648, so μ·sin α = 0.295442.
        // A port lashing at α = 80°, β = 0: against the starboard slide
        // f_y = 0.295442 + 0.173648 = 0.469091 ⇒ 74.0741·0.469091 = 34.7474 kN. With the port
        // slide μ·sin α − cos α = 0.121794 > 0 would add 9.0218 kN: it goes slack, 0.
        // Lengthwise it has no component (β = 0): f_x = μ·sin α = 0.295442 ⇒ 21.8846 kN each way.
        let cargo = crate_on_deck();
        let css = css_forces();
        let alternative = options(CssMethod::Alternative);
        let balances = css_balances(
            &cargo,
            &[steep(80.0, 0.0, None)],
            &css,
            &alternative,
            Gravity::STANDARD,
        );
        assert_slack_and_held(&balances, 34.7474);
        for check in [Check::SlideForward, Check::SlideAft] {
            assert_relative_eq!(credited(&balances, check), 21.8846, epsilon = 1e-4);
        }
        // Diagonal, α = 80°, β = 45°, pulling port and aft: cos α·cos 45° = cos α·sin 45° =
        // 0.122788; against a slide f = 0.295442 + 0.122788 = 0.418230 ⇒ 30.9800 kN (starboard
        // and forward); with one (port, aft) 0.172654 ⇒ 12.7892 kN would be credited: 0.
        let balances = css_balances(
            &cargo,
            &[steep(80.0, 45.0, Some(Longitudinal::Aft))],
            &css,
            &alternative,
            Gravity::STANDARD,
        );
        for check in [Check::SlideStarboard, Check::SlideForward] {
            assert_relative_eq!(credited(&balances, check), 30.9800, epsilon = 1e-4);
        }
        for check in [Check::SlidePort, Check::SlideAft] {
            assert!(find(&balances, check).devices.is_empty(), "{check:?}");
        }
    }

    #[test]
    fn a_vertical_device_adds_its_friction_to_every_slide_by_both_methods() {
        // A 100 kN vertical device (α = 90°): Table 6 and Table 7 give f = μ·sin 90° + cos 90°
        // = μ = 0.3 whatever β. Balance of forces: CS = 100/1.5 = 66.6667 kN ⇒ 20 kN;
        // alternative method: CS = 100/1.35 = 74.0741 kN ⇒ 22.2222 kN; in each of the four
        // slides (it pulls with none of them, and presses the cargo down against all).
        // By points: (107.2, 0, 12) → (107.2, 0, 10); by angles, 90° said to pull port with
        // β = 30°: the direction of a device without a horizontal pull changes nothing.
        let cargo = crate_on_deck();
        let css = css_forces();
        let by_points = Device::new(
            100.0,
            DeviceGeometry::Points {
                cargo_point: ShipPoint::new(107.2, 0.0, 12.0),
                deck_point: ShipPoint::new(107.2, 0.0, 10.0),
            },
            cargo.footprint(),
        )
        .unwrap();
        let by_angles = steep(90.0, 30.0, None);
        for device in [by_points, by_angles] {
            for (method, expected) in [
                (CssMethod::BalanceOfForces, 20.0),
                (CssMethod::Alternative, 22.2222),
            ] {
                let balances = css_balances(
                    &cargo,
                    std::slice::from_ref(&device),
                    &css,
                    &options(method),
                    Gravity::STANDARD,
                );
                for (_, check) in Slide::ALL {
                    assert_relative_eq!(credited(&balances, check), expected, epsilon = 1e-4);
                }
            }
        }
    }
}
