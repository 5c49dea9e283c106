//! The CSS Code Annex 13 assessment of each cargo item in each CSS load case
//! (`docs/css-annex13.md`): its accelerations and forces, then its balances.

use crate::cargo::Cargo;
use crate::css::accelerations::{CssAccelerations, css_accelerations, position_fraction};
use crate::css::balances::css_balances;
use crate::load_case::{CssCase, LoadCase, LoadCaseSource};
use crate::quantities::Gravity;
use crate::securing::balance::Balance;
use crate::securing::device::Device;

/// The CSS Annex 13 assessment of one cargo item in one CSS load case.
#[derive(Debug, Clone, PartialEq)]
pub struct CssResult {
    /// Index of the cargo item.
    pub cargo: usize,
    /// Index of the load case.
    pub load_case: usize,
    /// The Code's accelerations and forces, line by line.
    pub accelerations: CssAccelerations,
    /// Its balances.
    pub balances: Vec<Balance>,
}

/// Assesses every stowed cargo item in every CSS Annex 13 load case, cargo-major.
pub fn assess_css(cargo: &[Cargo], load_cases: &[LoadCase], gravity: Gravity) -> Vec<CssResult> {
    let mut results = Vec::new();
    for (cargo_index, item) in cargo.iter().enumerate() {
        for (case_index, case) in load_cases.iter().enumerate() {
            let LoadCaseSource::CssAnnex13(css) = &case.source else {
                continue;
            };
            let devices = item
                .securing()
                .map_or(&[][..], |securing| &securing.devices);
            if let Some((accelerations, balances)) = assess_one(item, devices, css, gravity) {
                results.push(CssResult {
                    cargo: cargo_index,
                    load_case: case_index,
                    accelerations,
                    balances,
                });
            }
        }
    }
    results
}

/// The CSS Annex 13 assessment of one cargo item with `devices`; `None` when it has no
/// stowage level.
pub fn assess_one(
    item: &Cargo,
    devices: &[Device],
    css: &CssCase,
    gravity: Gravity,
) -> Option<(CssAccelerations, Vec<Balance>)> {
    let stowage = item.stowage()?;
    let moments = item.moments();
    let position_fraction = position_fraction(
        moments.center_of_gravity.x,
        css.aft_perpendicular_x,
        css.ship.length_pp(),
    );
    let accelerations = css_accelerations(
        &css.ship,
        stowage.level,
        position_fraction,
        moments.mass,
        &stowage.exposed_areas,
        css.significant_wave_height,
        css.rounding,
    );
    let balances = css_balances(item, devices, &accelerations, &css.options, gravity);
    Some((accelerations, balances))
}
