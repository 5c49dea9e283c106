//! Securing checks on the direct method's loads (`docs/css-annex13.md` §8): the balances of
//! [`super::balance`] with CS = MSL / safety factor, the alternative method's resolved
//! efficiencies, the full lever (k = 1), and the friction μ·N and restoring moments of the
//! direct loads.

use crate::cargo::Cargo;
use crate::cargo::footprint::TippingEdge;
use crate::direct::loads::CargoLoads;
use crate::securing::balance::{Balance, Check, Efficiency, Slide, slides, tipping};
use crate::securing::device::Device;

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
    let mut balances = slides(
        |slide| match slide {
            Slide::Port => force.y,
            Slide::Starboard => -force.y,
            Slide::Forward => force.x,
            Slide::Aft => -force.x,
        },
        |_| loads.friction_capacity,
        devices,
        strength,
        Efficiency::Resolved,
        mu,
    );
    balances.extend(TippingEdge::ALL.map(|edge| {
        let moments = loads.tip(edge);
        tipping(
            Check::Tip(edge),
            moments.overturning,
            moments.restoring,
            devices,
            strength,
            edge,
            1.0,
        )
    }));
    balances
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use crate::direct::loads::CargoLoads;
    use crate::quantities::{Gravity, TiltAngle};
    use crate::securing::balance::tests::{
        assert_slack_and_held, crate_on_deck, find, side_lashing, steep,
    };
    use crate::sources::instant::RigidBodyState;
    use approx::assert_relative_eq;

    #[test]
    fn direct_checks_credit_nothing_from_a_device_pulling_with_the_slide() {
        // Upright ship at rest: F = (0, 0, −196.2), N = 196.2 kN, μ·N = 58.86 kN on each axis.
        // CS = 100/1.5 = 66.6667 kN. The port lashing at 80°: slide_starboard
        // 66.6667·0.469091 = 31.2727 kN; slide_port 66.6667·0.121794 = 8.1196 kN would be
        // credited while it goes slack: 0.
        let cargo = crate_on_deck();
        let field = RigidBodyState::default().field(ShipPoint::origin(), Gravity::STANDARD);
        let loads = CargoLoads::new(&cargo, &field);
        let balances = direct_balances(&cargo, &[steep(80.0, 0.0, None)], &loads, 1.5);
        assert_slack_and_held(&balances, 31.2727);
    }

    #[test]
    fn direct_securing_on_a_static_heel() {
        // Heel 20° (starboard down): F_y = −196.2·sin 20° = −67.104 kN (toward starboard),
        // N = 196.2·cos 20° = 184.368 kN, μ·N = 55.310 kN. The port-pulling lashing holds the
        // starboard slide: CS = 66.667 kN × f_y 0.919239 = 61.283 kN ⇒ capacity 116.593 kN.
        let cargo = crate_on_deck();
        let devices = vec![side_lashing(&cargo, 1.0)];
        let field = RigidBodyState {
            roll: TiltAngle::from_degrees(20.0).unwrap(),
            ..RigidBodyState::default()
        }
        .field(ShipPoint::origin(), Gravity::STANDARD);
        let loads = CargoLoads::new(&cargo, &field);
        let balances = direct_balances(&cargo, &devices, &loads, 1.5);
        let starboard = find(&balances, Check::SlideStarboard);
        assert_relative_eq!(
            starboard.demand,
            196.2 * 20f64.to_radians().sin(),
            epsilon = 1e-9
        );
        assert_relative_eq!(
            starboard.capacity(),
            0.3 * 196.2 * 20f64.to_radians().cos() + 100.0 / 1.5 * 0.919_238_815_5,
            epsilon = 1e-6
        );
        // Tip over the starboard edge: overturning 67.104·1 m, restoring N·1 m = 184.368 plus
        // the lashing's CS·c = 66.667·2.828427 = 188.562 kN·m.
        let tip = find(&balances, Check::Tip(TippingEdge::Starboard));
        assert_relative_eq!(
            tip.capacity(),
            196.2 * 20f64.to_radians().cos() + 100.0 / 1.5 * 2.0 * 2f64.sqrt(),
            epsilon = 1e-6
        );
        assert!(find(&balances, Check::SlidePort).devices.is_empty());
    }
}
