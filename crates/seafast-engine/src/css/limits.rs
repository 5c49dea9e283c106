//! Inverse questions of a CSS Annex 13 assessment: how rough a sea an arrangement passes, and
//! how many more identical devices it needs (`docs/css-annex13.md` §5).
//!
//! Every corrected acceleration of the Code scales with the weather factor
//! `f_R = 1 − (Hs − 13)²/240`, which grows with the significant wave height Hs up to 13 m;
//! the demands grow with it and the longitudinal capacity (μ·(m·g − f_z·F_z)) shrinks, so
//! "every balance passes" holds for all Hs below a limit. The limit is found by bisection on
//! the assessment itself, with the case's rounding, to [`WAVE_HEIGHT_TOLERANCE_M`].

use crate::cargo::Cargo;
use crate::cargo::footprint::Footprint;
use crate::css::accelerations::WEATHER_FACTOR_WAVE_HEIGHT_M;
use crate::css::assessment::assess_one;
use crate::load_case::CssCase;
use crate::quantities::Gravity;
use crate::securing::balance::Check;
use crate::securing::device::{
    Device, DeviceAngles, DeviceError, DeviceGeometry, Longitudinal, Transverse,
};

/// Accuracy of the wave-height limit, in m.
pub const WAVE_HEIGHT_TOLERANCE_M: f64 = 1e-4;

/// The largest significant wave height an arrangement passes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WaveHeightLimit {
    /// It passes whatever the sea (f_R = 1).
    Unlimited,
    /// It passes up to this Hs, in m; beyond, `governing` fails first.
    UpTo {
        /// The limit, in m (within [`WAVE_HEIGHT_TOLERANCE_M`] below the exact one).
        significant_wave_height: f64,
        /// The check that fails just beyond it.
        governing: Check,
    },
    /// It fails even in calm water (Hs → 0), at `governing`; or a check that does not depend
    /// on the sea (the rule of thumb) fails.
    Never {
        /// A failing check.
        governing: Check,
    },
}

/// The first failing check of `cargo` with `devices` at wave height `height` (m), if any.
fn failing(
    cargo: &Cargo,
    devices: &[Device],
    case: &CssCase,
    height: Option<f64>,
    gravity: Gravity,
) -> Option<Check> {
    let case = CssCase {
        significant_wave_height: height,
        ..case.clone()
    };
    let (_, balances) = assess_one(cargo, devices, &case, gravity)?;
    balances
        .iter()
        .find(|balance| balance.trend().occurs())
        .map(|balance| balance.check)
}

/// The largest significant wave height for which every CSS balance of `cargo` with `devices`
/// passes (`None` when the cargo has no stowage level).
pub fn wave_height_limit(
    cargo: &Cargo,
    devices: &[Device],
    case: &CssCase,
    gravity: Gravity,
) -> Option<WaveHeightLimit> {
    cargo.stowage()?;
    if failing(cargo, devices, case, None, gravity).is_none() {
        return Some(WaveHeightLimit::Unlimited);
    }
    // A tiny Hs rather than 0: f_R is smallest there.
    let calm = WAVE_HEIGHT_TOLERANCE_M;
    if let Some(governing) = failing(cargo, devices, case, Some(calm), gravity) {
        return Some(WaveHeightLimit::Never { governing });
    }
    let (mut passing, mut failing_at) = (calm, WEATHER_FACTOR_WAVE_HEIGHT_M);
    while failing_at - passing > WAVE_HEIGHT_TOLERANCE_M {
        let middle = (passing + failing_at) / 2.0;
        if failing(cargo, devices, case, Some(middle), gravity).is_some() {
            failing_at = middle;
        } else {
            passing = middle;
        }
    }
    let governing = failing(cargo, devices, case, Some(failing_at), gravity)
        .or_else(|| failing(cargo, devices, case, None, gravity))?;
    Some(WaveHeightLimit::UpTo {
        significant_wave_height: passing,
        governing,
    })
}

/// An identical device added to each side: its MSL (kN) and its angles. `n` per side means
/// `n` copies pulling toward port and `n` toward starboard, `2n` in all. A template with a
/// lengthwise pull alternates its way on each side, starting with its own: the first copy on
/// a side pulls the template's way, the second the other way, and so on, so `n` per side is
/// ⌈n/2⌉ the template's way and ⌊n/2⌋ the other, and each copy added holds one more slide.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviceTemplate {
    /// MSL, in kN.
    pub msl: f64,
    /// Its angles; `pulls_transverse` is replaced by each side's and `pulls_longitudinal`,
    /// when given, alternates as described on the type.
    pub angles: DeviceAngles,
}

impl DeviceTemplate {
    /// `count` devices per side (`2·count` in all), mirrored as described on the type.
    fn mirrored(&self, count: u32, footprint: &Footprint) -> Result<Vec<Device>, DeviceError> {
        let opposite = |way: Longitudinal| match way {
            Longitudinal::Forward => Longitudinal::Aft,
            Longitudinal::Aft => Longitudinal::Forward,
        };
        let mut devices = Vec::new();
        for index in 0..count {
            let way = self
                .angles
                .pulls_longitudinal
                .map(|way| if index % 2 == 0 { way } else { opposite(way) });
            for side in [Transverse::Port, Transverse::Starboard] {
                let angles = DeviceAngles {
                    pulls_transverse: Some(side),
                    pulls_longitudinal: way,
                    ..self.angles
                };
                devices.push(Device::new(
                    self.msl,
                    DeviceGeometry::Angles(angles),
                    footprint,
                )?);
            }
        }
        Ok(devices)
    }
}

/// The smallest number of `template` devices per side (pulling toward each side, mirrored as
/// [`DeviceTemplate`] says), added to `devices`, for which every CSS balance passes at the
/// case's wave height; `None` when `most` per side do not suffice (or the cargo has no stowage
/// level). The devices of `n + 1` per side are those of `n` and two more; a device never lowers
/// a capacity and leaves the demands as they are, so passing is monotone in the count: a
/// binary search finds it.
pub fn devices_per_side(
    cargo: &Cargo,
    devices: &[Device],
    template: &DeviceTemplate,
    case: &CssCase,
    gravity: Gravity,
    most: u32,
) -> Result<Option<u32>, DeviceError> {
    cargo.stowage().map_or(Ok(None), |_| {
        let passes = |count: u32| -> Result<bool, DeviceError> {
            let mut all = devices.to_vec();
            all.extend(template.mirrored(count, cargo.footprint())?);
            Ok(failing(cargo, &all, case, case.significant_wave_height, gravity).is_none())
        };
        if !passes(most)? {
            return Ok(None);
        }
        // The answer lies in [lower, upper], and `upper` passes.
        let (mut lower, mut upper) = (0, most);
        while lower < upper {
            let middle = lower + (upper - lower) / 2;
            if passes(middle)? {
                upper = middle;
            } else {
                lower = middle + 1;
            }
        }
        Ok(Some(upper))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cargo::Stowage;
    use crate::css::accelerations::{CssShip, ExposedAreas, Rounding, StowageLevel};
    use crate::css::balances::{CssMethod, CssOptions};
    use crate::securing::balance;

    /// The 20 t crate of the balances tests (4 × 2 × 2 m, deck low, x/L = 0.8, μ = 0.3) on the
    /// TDC Code ship (134 m, 14.5 kn, B/GM 13.3).
    fn crate_on_deck() -> Cargo {
        balance::tests::crate_on_deck().with_stowage(Stowage {
            level: StowageLevel::OnDeckLow,
            exposed_areas: ExposedAreas::of_bounding_box(StowageLevel::OnDeckLow, 4.0, 2.0, 2.0),
        })
    }

    fn case(rounding: Rounding, height: Option<f64>) -> CssCase {
        CssCase {
            ship: CssShip::new(134.0, 20.0, 14.5, 1.5).unwrap(),
            aft_perpendicular_x: 0.0,
            options: CssOptions {
                method: CssMethod::BalanceOfForces,
                vertical_factor: 1.0,
                short_voyage: false,
            },
            significant_wave_height: height,
            rounding,
        }
    }

    fn side_lashings(cargo: &Cargo, per_side: u32) -> Vec<Device> {
        let template = DeviceTemplate {
            msl: 100.0,
            angles: DeviceAngles {
                vertical_deg: 45.0,
                horizontal_deg: 0.0,
                pulls_transverse: None,
                pulls_longitudinal: None,
                tipping_lever_m: Some(2.0 * 2f64.sqrt()),
            },
        };
        template.mirrored(per_side, cargo.footprint()).unwrap()
    }

    #[test]
    fn wave_height_limit_solves_the_longitudinal_balance() {
        // Two 100 kN side lashings per side (α = 45°) satisfy the rule of thumb (200 ≥ 196.2 kN)
        // and the transverse balances at f_R = 1; nothing holds lengthwise. With the exact
        // factors k = 0.345·14.5/√134 + (58.62·134 − 1034.5)/134² = 0.8120:
        // F_x = 20·2.9·k·f_R + 8 kN, capacity 0.3·(196.2 − 20·7.6·k·f_R) kN ⇒
        // f_R ≤ (58.86 − 8)/(20·2.9·k + 0.3·20·7.6·k) = 0.604590 ⇒
        // Hs = 13 − √(240·(1 − 0.604590)) = 3.258414 m.
        let cargo = crate_on_deck();
        let devices = side_lashings(&cargo, 2);
        let limit = wave_height_limit(
            &cargo,
            &devices,
            &case(Rounding::Exact, None),
            Gravity::STANDARD,
        )
        .unwrap();
        match limit {
            WaveHeightLimit::UpTo {
                significant_wave_height,
                governing,
            } => {
                assert!(
                    (significant_wave_height - 3.258_414).abs() < 2.0 * WAVE_HEIGHT_TOLERANCE_M,
                    "{significant_wave_height}"
                );
                assert!(matches!(governing, Check::SlideForward | Check::SlideAft));
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn too_little_msl_per_side_never_passes() {
        // One lashing per side: 100 kN of MSL < m·g = 196.2 kN, whatever the sea.
        let cargo = crate_on_deck();
        let limit = wave_height_limit(
            &cargo,
            &side_lashings(&cargo, 1),
            &case(Rounding::Table, None),
            Gravity::STANDARD,
        );
        assert_eq!(
            limit,
            Some(WaveHeightLimit::Never {
                governing: Check::RuleOfThumbPort
            })
        );
    }

    /// A 50 kN template at α = 30°, β = 45°, pulling forward, with a 1.5 m lever.
    fn corner_template() -> DeviceTemplate {
        DeviceTemplate {
            msl: 50.0,
            angles: DeviceAngles {
                vertical_deg: 30.0,
                horizontal_deg: 45.0,
                pulls_transverse: None,
                pulls_longitudinal: Some(Longitudinal::Forward),
                tipping_lever_m: Some(1.5),
            },
        }
    }

    #[test]
    fn a_lengthwise_template_alternates_its_way_on_each_side() {
        // 3 per side of a template pulling forward: on each side forward, aft, forward, so
        // 2 forward and 1 aft per side, 6 devices in all.
        let devices = corner_template()
            .mirrored(3, crate_on_deck().footprint())
            .unwrap();
        let count = |side, way| {
            devices
                .iter()
                .filter(|d| d.pulls_transverse() == Some(side))
                .filter(|d| d.pulls_longitudinal() == Some(way))
                .count()
        };
        assert_eq!(devices.len(), 6);
        for side in [Transverse::Port, Transverse::Starboard] {
            assert_eq!(count(side, Longitudinal::Forward), 2);
            assert_eq!(count(side, Longitudinal::Aft), 1);
        }
    }

    #[test]
    fn devices_per_side_counts_each_device_pulling_toward_a_side() {
        // A 50 kN template at α = 30°, β = 45°, pulling lengthwise, by the alternative method:
        // CS = 50/1.35 = 37.037 kN; against a slide f = 0.3·sin 30° + cos 30°·cos 45° =
        // 0.762372 (the same lengthwise, sin 45° = cos 45°) ⇒ 28.236 kN per device; pulling
        // with the slide it counts nothing. n per side: n pull toward each side, ⌈n/2⌉ of them
        // forward and ⌊n/2⌋ aft on each side.
        // Rule of thumb: 50·n ≥ 196.2 kN ⇒ n ≥ 3.92: 4 per side (3 give 150 < 196.2).
        // At n = 4: transverse 58.86 + 4·28.236 = 171.80 ≥ 121.3 kN; lengthwise 2 per side pull
        // each way, 4 in all: 21.924 + 4·28.236 = 134.87 ≥ 54.98 kN; tipping needs no device
        // (b·W = 196.2 ≥ F_y·a = 121.3 kN·m). So 4 per side, 8 devices.
        let cargo = crate_on_deck();
        let template = corner_template();
        let alternative = CssCase {
            options: CssOptions {
                method: CssMethod::Alternative,
                ..case(Rounding::Table, None).options
            },
            ..case(Rounding::Table, None)
        };
        let count =
            devices_per_side(&cargo, &[], &template, &alternative, Gravity::STANDARD, 50).unwrap();
        assert_eq!(count, Some(4));
        // No more than `most` are tried.
        let few =
            devices_per_side(&cargo, &[], &template, &alternative, Gravity::STANDARD, 3).unwrap();
        assert_eq!(few, None);
    }
}
