//! The rule method's external forces: IMO CSS Code Annex 13 (as replaced by MSC.1/Circ.1623,
//! 2020), section 1 (`docs/css-annex13.md` §2, its worked checks in §6.1).
//!
//! For one cargo item of mass `m` (t) whose centre of gravity is at `x/L` from the aft
//! perpendicular:
//!
//! ```text
//! a_x = a_x,basic(level)      · k_Lv            · f_R
//! a_y = a_y,basic(level, x/L) · k_Lv · k_B/GM   · f_R
//! a_z = a_z,basic(x/L)        · k_Lv            · f_R
//!
//! k_Lv  = 0.345·v/√L + (58.62·L − 1034.5)/L²   (v in kn, L in m; Table 3)
//! f_R   = 1 − (Hs − 13)²/240 for Hs < 13 m, else 1
//!
//! F_x = m·a_x + F_wind,x + F_sloshing,x        F_wind = 1 kN/m² · wind area
//! F_y = m·a_y + F_wind,y + F_sloshing,y        F_sloshing = 1 kN/m² · area up to 2 m above deck
//! F_z = m·a_z
//! ```
//!
//! The basic accelerations (Table 2) and the B/GM factor (Table 4) are interpolated linearly;
//! wind and sloshing act only on cargo on deck (x from the end areas, y from the side areas).
//! With [`Rounding::Table`] `k_Lv` and `f_R` are rounded to two decimals as in the Code's worked
//! examples; with [`Rounding::Exact`] the formulas are used unrounded.
//!
//! Every acceleration and force here is a magnitude (the Code's values act in either direction
//! along their axis), not a signed vector in ship axes. `a_y` already contains the gravity
//! component from roll; `a_z` is dynamic only (the weight `m·g` is added in the balances).
//!
//! Provenance, as `docs/css-annex13.md` §6 marks it: **[E]** reproduced by a worked example of the Code or of the
//! TDC Code; **[T]** transcribed from the Code as commonly reproduced, not yet pinned by an
//! example (check it against your copy of the Code).

use crate::ShipVector;
use crate::quantities::{FieldErrors, InvalidQuantity, MAX_DIMENSION_M, MIN_DIMENSION_M, positive};

/// Smallest length between perpendiculars the Code's formula is used for, in m.
pub const MIN_LENGTH_PP_M: f64 = 50.0;
/// Largest length between perpendiculars the Code's formula is used for, in m.
pub const MAX_LENGTH_PP_M: f64 = 300.0;
/// Largest accepted service speed, in kn (a sanity limit).
pub const MAX_SPEED_KNOTS: f64 = 40.0;
/// Smallest B/GM of Table 4, dimensionless; the Code's extension below it is not available.
pub const MIN_B_OVER_GM: f64 = 7.0;
/// Lowest position x/L accepted: 5 % of L abaft the aft perpendicular (a stern overhang).
/// Below it the centre of gravity lies beyond the ship and no column of Table 2 applies.
pub const MIN_POSITION_FRACTION: f64 = -0.05;
/// Highest position x/L accepted: 5 % of L before the forward perpendicular (a bow overhang).
pub const MAX_POSITION_FRACTION: f64 = 1.05;
/// Wind pressure on the exposed area of cargo on deck, in kN/m² [E].
pub const WIND_PRESSURE_KN_M2: f64 = 1.0;
/// Sea-sloshing pressure on the exposed area of cargo on deck, in kN/m² [E].
pub const SLOSHING_PRESSURE_KN_M2: f64 = 1.0;
/// Height above the deck up to which the sloshing area counts, in m [E].
pub const SLOSHING_HEIGHT_M: f64 = 2.0;
/// Significant wave height from which the weather factor is 1, in m [E].
pub const WEATHER_FACTOR_WAVE_HEIGHT_M: f64 = 13.0;

/// Where the cargo is stowed (the rows of Table 2 and Table 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StowageLevel {
    /// On deck, high (e.g. on top of other cargo or hatch covers).
    OnDeckHigh,
    /// On deck, low (directly on the weather deck).
    OnDeckLow,
    /// In a 'tween deck.
    TweenDeck,
    /// In the lower hold.
    LowerHold,
}

impl StowageLevel {
    /// Whether the cargo is on deck, hence exposed to wind and sea sloshing.
    pub fn is_on_deck(self) -> bool {
        matches!(self, StowageLevel::OnDeckHigh | StowageLevel::OnDeckLow)
    }
}

/// Whether factors are taken as the Code's two-decimal table values or from the unrounded
/// formula.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Rounding {
    /// The length/speed factor and the weather factor rounded to two decimals, as the Code's
    /// tables and worked examples print them.
    #[default]
    Table,
    /// The unrounded formulas.
    Exact,
}

/// Which ship particular an error is about (so the API can point at the field).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CssShipField {
    /// The length between perpendiculars.
    LengthPp,
    /// The moulded breadth.
    Breadth,
    /// The service speed.
    SpeedKnots,
    /// The metacentric height; also carries the B/GM < 7 error.
    Gm,
}

/// `value` (below `limit`) rounded to two decimals, or to as many more as it takes to read
/// below `limit`: 20.97/3 = 6.989999… reads "6.99" (truncating read "6.98"), 6.999 reads
/// "6.999", never "7.00".
fn below_limit_shown(value: f64, limit: f64) -> String {
    let mut decimals = 2;
    loop {
        let shown = format!("{value:.decimals$}");
        if decimals >= 15 || shown.parse::<f64>().is_ok_and(|read| read < limit) {
            return shown;
        }
        decimals += 1;
    }
}

/// The ship particulars the Code needs, validated: 50 ≤ L_pp ≤ 300 m, 0 < v ≤ 40 kn, B > 0 m,
/// GM > 0 m and B/GM ≥ 7 (Table 4's lower limit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CssShip {
    length_pp: f64,
    breadth: f64,
    speed_knots: f64,
    gm: f64,
}

impl CssShip {
    /// Accepts the length between perpendiculars (m), the breadth (m), the service speed (kn)
    /// and the metacentric height GM (m). Every bad particular is reported, each with its field;
    /// B/GM < 7 is reported on [`CssShipField::Gm`] (and only when B and GM are each valid).
    pub fn new(
        length_pp_m: f64,
        breadth_m: f64,
        speed_knots: f64,
        gm_m: f64,
    ) -> Result<Self, FieldErrors<CssShipField>> {
        let mut errors = FieldErrors::default();
        let length_pp = errors.check(
            CssShipField::LengthPp,
            positive(length_pp_m, MIN_LENGTH_PP_M, MAX_LENGTH_PP_M),
        );
        let breadth = errors.check(
            CssShipField::Breadth,
            positive(breadth_m, MIN_DIMENSION_M, MAX_DIMENSION_M),
        );
        let speed = errors.check(
            CssShipField::SpeedKnots,
            positive(speed_knots, f64::MIN_POSITIVE, MAX_SPEED_KNOTS),
        );
        let gm = errors.check(
            CssShipField::Gm,
            positive(gm_m, MIN_DIMENSION_M, MAX_DIMENSION_M),
        );
        if let (Some(breadth), Some(gm)) = (breadth, gm) {
            let ratio = breadth / gm;
            if ratio < MIN_B_OVER_GM {
                let shown = below_limit_shown(ratio, MIN_B_OVER_GM);
                errors.push(
                    CssShipField::Gm,
                    InvalidQuantity::new(format!(
                        "must give B/GM of at least {MIN_B_OVER_GM} (the lower limit of the \
                         CSS Code's Table 4); B/GM is {shown}"
                    )),
                );
            }
        }
        match (length_pp, breadth, speed, gm) {
            (Some(length_pp), Some(breadth), Some(speed_knots), Some(gm)) if errors.is_empty() => {
                Ok(Self {
                    length_pp,
                    breadth,
                    speed_knots,
                    gm,
                })
            }
            _ => Err(errors),
        }
    }

    /// The length between perpendiculars L, in m.
    pub fn length_pp(&self) -> f64 {
        self.length_pp
    }

    /// The breadth B, in m.
    pub fn breadth(&self) -> f64 {
        self.breadth
    }

    /// The service speed v, in kn.
    pub fn speed_knots(&self) -> f64 {
        self.speed_knots
    }

    /// The metacentric height GM, in m.
    pub fn gm(&self) -> f64 {
        self.gm
    }

    /// B/GM, dimensionless (at least 7).
    pub fn b_over_gm(&self) -> f64 {
        self.breadth / self.gm
    }
}

/// Areas of a cargo item exposed to wind and to sea sloshing, in m² (each ≥ 0, finite; the
/// caller validates). "Side" areas face the ship's side and give the transverse (y) forces;
/// "end" areas face forward or aft and give the longitudinal (x) forces.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExposedAreas {
    /// Area exposed to wind from the side, in m².
    pub wind_side: f64,
    /// Area exposed to wind from ahead or astern, in m².
    pub wind_end: f64,
    /// Area exposed to sloshing from the side (up to 2 m above the deck), in m².
    pub sloshing_side: f64,
    /// Area exposed to sloshing from ahead or astern (up to 2 m above the deck), in m².
    pub sloshing_end: f64,
}

impl ExposedAreas {
    /// The default for a cargo whose bounding box is `length` × `breadth` × `height` (m, along
    /// x, y, z) at `level`: on deck, wind side = L·H, wind end = B·H, sloshing side = L·min(H, 2),
    /// sloshing end = B·min(H, 2); below deck all zero.
    pub fn of_bounding_box(level: StowageLevel, length: f64, breadth: f64, height: f64) -> Self {
        if !level.is_on_deck() {
            return Self::default();
        }
        let sloshing_height = height.min(SLOSHING_HEIGHT_M);
        Self {
            wind_side: length * height,
            wind_end: breadth * height,
            sloshing_side: length * sloshing_height,
            sloshing_end: breadth * sloshing_height,
        }
    }
}

/// The Code's numbers for one cargo item, line by line, as its worked examples print them.
#[derive(Debug, Clone, PartialEq)]
pub struct CssAccelerations {
    /// The position x/L of the centre of gravity from the aft perpendicular, as given.
    pub position_fraction: f64,
    /// Whether x/L is below 0.1 or above 0.9, so that Table 2's end column was used.
    pub outside_table: bool,
    /// Table 2: the basic (a_x, a_y, a_z), in m/s².
    pub basic: ShipVector,
    /// Table 3: the length and speed factor k_Lv, dimensionless.
    pub length_speed_factor: f64,
    /// Table 4: the B/GM factor (on a_y only), dimensionless.
    pub b_over_gm_factor: f64,
    /// The weather factor f_R, dimensionless.
    pub weather_factor: f64,
    /// The corrected (a_x, a_y, a_z), in m/s².
    pub accelerations: ShipVector,
    /// The wind forces (x, y), in kN; zero below deck.
    pub wind: (f64, f64),
    /// The sea-sloshing forces (x, y), in kN; zero below deck.
    pub sloshing: (f64, f64),
    /// The external forces (F_x, F_y, F_z), in kN, with F_z = m·a_z.
    pub external_forces: ShipVector,
}

/// The position x/L of a centre of gravity at `x_m` (m) on a ship whose aft perpendicular is at
/// `aft_perpendicular_x_m` (m) and whose length between perpendiculars is `length_pp_m` (m).
pub fn position_fraction(x_m: f64, aft_perpendicular_x_m: f64, length_pp_m: f64) -> f64 {
    (x_m - aft_perpendicular_x_m) / length_pp_m
}

/// Accepts a position x/L on the ship: within [`MIN_POSITION_FRACTION`] …
/// [`MAX_POSITION_FRACTION`]. Between Table 2's end columns (0.1, 0.9) and these bounds the end
/// column is used and the result says `outside_table`; beyond them the cargo is not on the ship.
pub fn on_the_ship(position_fraction: f64) -> Result<f64, InvalidQuantity> {
    if (MIN_POSITION_FRACTION..=MAX_POSITION_FRACTION).contains(&position_fraction) {
        Ok(position_fraction)
    } else {
        Err(InvalidQuantity::new(format!(
            "puts the centre of gravity at x/L = {position_fraction:.3} from the aft \
             perpendicular, beyond the ship: CSS Annex 13 needs {MIN_POSITION_FRACTION} ≤ x/L ≤ \
             {MAX_POSITION_FRACTION} (x/L = (x − ship.aft_perpendicular_x_m) / ship.length_pp_m)"
        )))
    }
}

/// Computes section 1 for a cargo of `mass_t` (t) at `position_fraction` (x/L from the aft
/// perpendicular) stowed at `level` on `ship`, with the exposed `areas` (used only on deck) and
/// the significant wave height Hs (m) the voyage is planned for (`None`: f_R = 1).
///
/// Preconditions (the caller validates): `position_fraction`, `mass_t` and Hs finite, `mass_t` > 0,
/// Hs ≥ 0, areas ≥ 0.
pub fn css_accelerations(
    ship: &CssShip,
    level: StowageLevel,
    position_fraction: f64,
    mass_t: f64,
    areas: &ExposedAreas,
    significant_wave_height_m: Option<f64>,
    rounding: Rounding,
) -> CssAccelerations {
    let (basic, outside_table) = basic_accelerations(level, position_fraction);
    let length_speed = length_speed_factor(ship.length_pp(), ship.speed_knots(), rounding);
    let b_over_gm = b_over_gm_factor(level, ship.b_over_gm());
    let weather = weather_factor(significant_wave_height_m, rounding);
    let accelerations = ShipVector::new(
        basic.x * length_speed,
        basic.y * length_speed * b_over_gm,
        basic.z * length_speed,
    ) * weather;
    let (wind, sloshing) = if level.is_on_deck() {
        (
            (
                WIND_PRESSURE_KN_M2 * areas.wind_end,
                WIND_PRESSURE_KN_M2 * areas.wind_side,
            ),
            (
                SLOSHING_PRESSURE_KN_M2 * areas.sloshing_end,
                SLOSHING_PRESSURE_KN_M2 * areas.sloshing_side,
            ),
        )
    } else {
        ((0.0, 0.0), (0.0, 0.0))
    };
    let external_forces = ShipVector::new(
        mass_t * accelerations.x + wind.0 + sloshing.0,
        mass_t * accelerations.y + wind.1 + sloshing.1,
        mass_t * accelerations.z,
    );
    CssAccelerations {
        position_fraction,
        outside_table,
        basic,
        length_speed_factor: length_speed,
        b_over_gm_factor: b_over_gm,
        weather_factor: weather,
        accelerations,
        wind,
        sloshing,
        external_forces,
    }
}

/// Table 2's columns: positions x/L of the centre of gravity from the aft perpendicular.
const POSITION_COLUMNS: [f64; 9] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];

/// Table 2, a_y on deck high, m/s² [T].
const TRANSVERSE_ON_DECK_HIGH: [f64; 9] = [7.1, 6.9, 6.8, 6.7, 6.7, 6.8, 6.9, 7.1, 7.4];
/// Table 2, a_y on deck low, m/s² [T]; 6.3 at 0.7L [E], 6.5 at 0.1L / 0.8L [E] (TDC Code).
const TRANSVERSE_ON_DECK_LOW: [f64; 9] = [6.5, 6.3, 6.1, 6.1, 6.1, 6.1, 6.3, 6.5, 6.7];
/// Table 2, a_y in a 'tween deck, m/s² [T]; 5.6 at 0.7L [E].
const TRANSVERSE_TWEEN_DECK: [f64; 9] = [5.9, 5.6, 5.5, 5.4, 5.4, 5.5, 5.6, 5.9, 6.2];
/// Table 2, a_y in the lower hold, m/s² [T].
const TRANSVERSE_LOWER_HOLD: [f64; 9] = [5.5, 5.3, 5.1, 5.0, 5.0, 5.1, 5.3, 5.5, 5.9];
/// Table 2, a_z at every level, m/s² [T]; 6.2 at 0.7L [E].
const VERTICAL_ALL_LEVELS: [f64; 9] = [7.6, 6.2, 5.0, 4.3, 4.3, 5.0, 6.2, 7.6, 9.2];

/// Table 4's columns: B/GM.
const B_OVER_GM_COLUMNS: [f64; 7] = [7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0];
/// Table 4, on deck high [T].
const B_OVER_GM_ON_DECK_HIGH: [f64; 7] = [1.56, 1.40, 1.27, 1.19, 1.11, 1.05, 1.00];
/// Table 4, on deck low [T].
const B_OVER_GM_ON_DECK_LOW: [f64; 7] = [1.42, 1.30, 1.21, 1.14, 1.09, 1.04, 1.00];
/// Table 4, 'tween deck [T].
const B_OVER_GM_TWEEN_DECK: [f64; 7] = [1.26, 1.19, 1.14, 1.09, 1.06, 1.03, 1.00];
/// Table 4, lower hold [T].
const B_OVER_GM_LOWER_HOLD: [f64; 7] = [1.15, 1.12, 1.09, 1.06, 1.04, 1.02, 1.00];

/// The basic accelerations (a_x, a_y, a_z) of Table 2, in m/s² (L = 100 m, 15 kn, B/GM ≥ 13,
/// 25-day unrestricted voyage, all seasons), at `position_fraction` = x/L from the aft
/// perpendicular, and whether x/L lies outside 0.1–0.9.
///
/// a_x depends on the level only: 3.8 (deck high), 2.9 (deck low), 2.0 ('tween deck),
/// 1.5 (lower hold) [T]. a_y and a_z are interpolated linearly between the columns 0.1L … 0.9L;
/// before 0.1L and beyond 0.9L the end column is used and `true` is returned. The table is
/// transcribed [T]; its on-deck-low, 'tween-deck and a_z values at 0.7L are [E].
pub fn basic_accelerations(level: StowageLevel, position_fraction: f64) -> (ShipVector, bool) {
    let (longitudinal, transverse_row) = match level {
        StowageLevel::OnDeckHigh => (3.8, &TRANSVERSE_ON_DECK_HIGH),
        StowageLevel::OnDeckLow => (2.9, &TRANSVERSE_ON_DECK_LOW),
        StowageLevel::TweenDeck => (2.0, &TRANSVERSE_TWEEN_DECK),
        StowageLevel::LowerHold => (1.5, &TRANSVERSE_LOWER_HOLD),
    };
    let (transverse, outside) = interpolate(&POSITION_COLUMNS, transverse_row, position_fraction);
    let (vertical, _) = interpolate(&POSITION_COLUMNS, &VERTICAL_ALL_LEVELS, position_fraction);
    (ShipVector::new(longitudinal, transverse, vertical), outside)
}

/// The length and speed factor of Table 3, `0.345·v/√L + (58.62·L − 1034.5)/L²`
/// (v = `speed_knots` in kn, L = `length_pp_m` in m, 50 ≤ L ≤ 300 as [`CssShip`] guarantees),
/// dimensionless; rounded to two decimals with [`Rounding::Table`]. The formula is [E] at
/// (120 m, 15 kn), (101 m, 13 kn), (134 m, 14.5 kn) and (160 m, 18 kn).
pub fn length_speed_factor(length_pp_m: f64, speed_knots: f64, rounding: Rounding) -> f64 {
    let length = length_pp_m;
    let exact = 0.345 * speed_knots / length.sqrt() + (58.62 * length - 1034.5) / (length * length);
    rounded(exact, rounding)
}

/// The B/GM factor of Table 4 (it multiplies a_y only), dimensionless, interpolated linearly
/// between the columns B/GM = 7 … 13 and 1.0 from 13 on [T]. The caller guarantees B/GM ≥ 7
/// (as [`CssShip`] does); below it the value at 7 is returned.
pub fn b_over_gm_factor(level: StowageLevel, b_over_gm: f64) -> f64 {
    let row = match level {
        StowageLevel::OnDeckHigh => &B_OVER_GM_ON_DECK_HIGH,
        StowageLevel::OnDeckLow => &B_OVER_GM_ON_DECK_LOW,
        StowageLevel::TweenDeck => &B_OVER_GM_TWEEN_DECK,
        StowageLevel::LowerHold => &B_OVER_GM_LOWER_HOLD,
    };
    interpolate(&B_OVER_GM_COLUMNS, row, b_over_gm).0
}

/// The weather factor of the 2020 amendment, `f_R = 1 − (Hs − 13)²/240` for the significant
/// wave height Hs (m, finite and ≥ 0) the voyage is planned for, 1 for Hs ≥ 13 m or without an
/// Hs; dimensionless, rounded to two decimals with [`Rounding::Table`] [E].
pub fn weather_factor(significant_wave_height_m: Option<f64>, rounding: Rounding) -> f64 {
    match significant_wave_height_m {
        Some(height) if height < WEATHER_FACTOR_WAVE_HEIGHT_M => {
            let shortfall = height - WEATHER_FACTOR_WAVE_HEIGHT_M;
            rounded(1.0 - shortfall * shortfall / 240.0, rounding)
        }
        _ => 1.0,
    }
}

/// `value` rounded to two decimals for [`Rounding::Table`], unchanged for [`Rounding::Exact`].
fn rounded(value: f64, rounding: Rounding) -> f64 {
    match rounding {
        Rounding::Table => (value * 100.0).round() / 100.0,
        Rounding::Exact => value,
    }
}

/// Piecewise-linear interpolation of `values` tabulated at the increasing `columns` (at least
/// two), evaluated at `at`; before the first and beyond the last column the end value is
/// returned with `true` ("outside the table"). At a column the tabulated value is returned
/// exactly. A NaN `at` gives NaN.
fn interpolate(columns: &[f64], values: &[f64], at: f64) -> (f64, bool) {
    debug_assert!(columns.len() == values.len() && columns.len() >= 2);
    let (first, last) = (columns[0], columns[columns.len() - 1]);
    if at < first {
        return (values[0], true);
    }
    if at > last {
        return (values[values.len() - 1], true);
    }
    columns
        .windows(2)
        .zip(values.windows(2))
        .find(|(span, _)| at <= span[1])
        .map(|(span, pair)| {
            let t = (at - span[0]) / (span[1] - span[0]);
            (pair[0] * (1.0 - t) + pair[1] * t, false)
        })
        .unwrap_or((f64::NAN, false))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn ship(length: f64, breadth: f64, speed: f64, gm: f64) -> CssShip {
        CssShip::new(length, breadth, speed, gm).unwrap()
    }

    /// Table 3 as printed (`docs/css-annex13.md` §2.2): lengths in m, speeds in kn, one row per
    /// speed.
    const TABLE_3_LENGTHS: [f64; 11] = [
        50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 120.0, 140.0, 160.0, 180.0, 200.0,
    ];
    const TABLE_3_SPEEDS: [f64; 6] = [9.0, 12.0, 15.0, 18.0, 21.0, 24.0];
    #[rustfmt::skip]
    const TABLE_3: [[f64; 11]; 6] = [
        // 50    60    70    80    90   100   120   140   160   180   200 m
        [1.20, 1.09, 1.00, 0.92, 0.85, 0.79, 0.70, 0.63, 0.57, 0.53, 0.49], //  9 kn
        [1.34, 1.22, 1.12, 1.03, 0.96, 0.90, 0.79, 0.72, 0.65, 0.60, 0.56], // 12 kn
        [1.49, 1.36, 1.24, 1.15, 1.07, 1.00, 0.89, 0.80, 0.73, 0.68, 0.63], // 15 kn
        [1.64, 1.49, 1.37, 1.27, 1.18, 1.10, 0.98, 0.89, 0.82, 0.76, 0.71], // 18 kn
        [1.78, 1.62, 1.49, 1.38, 1.29, 1.21, 1.08, 0.98, 0.90, 0.83, 0.78], // 21 kn
        [1.93, 1.76, 1.62, 1.50, 1.40, 1.31, 1.17, 1.07, 0.98, 0.91, 0.85], // 24 kn
    ];

    #[test]
    fn table_3_formula_reproduces_every_tabulated_cell() {
        // Every cell within ±0.01 (plus float slack). All but one match exactly; the exception is
        // (160 m, 15 kn): 0.345·15/√160 = 5.175/12.649111 = 0.409120 and
        // (58.62·160 − 1034.5)/160² = 8344.7/25600 = 0.325965, sum 0.735085 → 0.74, where the
        // table prints 0.73.
        let mut mismatches = Vec::new();
        for (speed, row) in TABLE_3_SPEEDS.into_iter().zip(TABLE_3) {
            for (length, tabulated) in TABLE_3_LENGTHS.into_iter().zip(row) {
                let factor = length_speed_factor(length, speed, Rounding::Table);
                assert!(
                    (factor - tabulated).abs() <= 0.01 + 1e-9,
                    "({length} m, {speed} kn): {factor} vs table {tabulated}"
                );
                if (factor - tabulated).abs() > 1e-9 {
                    mismatches.push((length, speed));
                }
            }
        }
        assert_eq!(mismatches, vec![(160.0, 15.0)]);
        assert_relative_eq!(
            length_speed_factor(160.0, 15.0, Rounding::Exact),
            0.735085,
            epsilon = 1e-6
        );
    }

    #[test]
    fn length_speed_factor_matches_the_worked_examples() {
        // (101 m, 13 kn): 4.485/10.049876 = 0.446274; (5920.62 − 1034.5)/10201 = 0.478984;
        //   sum 0.925259 → 0.93.
        // (134 m, 14.5 kn): 5.0025/11.575837 = 0.432150; (7855.08 − 1034.5)/17956 = 0.379850;
        //   sum 0.812000 → 0.81.
        // (120 m, 15 kn): 5.175/10.954451 = 0.4724107; (7034.4 − 1034.5)/14400 = 0.4166597;
        //   sum 0.8890704 → 0.89.
        // (160 m, 18 kn): 6.21/12.649111 = 0.490944; 8344.7/25600 = 0.325965;
        //   sum 0.816908 → 0.82.
        let cases = [
            (101.0, 13.0, 0.93, 0.925259),
            (134.0, 14.5, 0.81, 0.812000),
            (120.0, 15.0, 0.89, 0.889070),
            (160.0, 18.0, 0.82, 0.816908),
        ];
        for (length, speed, table, exact) in cases {
            assert_relative_eq!(
                length_speed_factor(length, speed, Rounding::Table),
                table,
                epsilon = 1e-12
            );
            assert_relative_eq!(
                length_speed_factor(length, speed, Rounding::Exact),
                exact,
                epsilon = 1e-6
            );
        }
    }

    #[test]
    fn deck_low_transverse_acceleration_of_the_tdc_example() {
        // Deck low, basic a_y = 6.5 at x/L = 0.1 and 0.8; (134 m, 14.5 kn) → 0.81;
        // B = 26 m, GM = 2 m → B/GM = 13 → factor 1.00; no Hs → f_R = 1.
        // a_y = 6.5·0.81·1.00·1 = 5.265 ≈ 5.3 m/s².
        let ship = ship(134.0, 26.0, 14.5, 2.0);
        for position in [0.1, 0.8] {
            let result = css_accelerations(
                &ship,
                StowageLevel::OnDeckLow,
                position,
                10.0,
                &ExposedAreas::default(),
                None,
                Rounding::Table,
            );
            assert_eq!(result.basic.y, 6.5);
            assert_eq!(result.b_over_gm_factor, 1.0);
            assert_relative_eq!(result.accelerations.y, 5.265, epsilon = 1e-12);
            assert!(!result.outside_table);
        }
    }

    #[test]
    fn weather_factor_of_the_worked_example() {
        // Hs 5.5 m: (5.5 − 13)² = 56.25, 56.25/240 = 0.234375, f_R = 0.765625 → 0.77.
        assert_relative_eq!(
            weather_factor(Some(5.5), Rounding::Exact),
            0.765625,
            epsilon = 1e-15
        );
        assert_relative_eq!(
            weather_factor(Some(5.5), Rounding::Table),
            0.77,
            epsilon = 1e-15
        );
        // Hs ≥ 13 m or no Hs: 1.
        assert_eq!(weather_factor(Some(13.0), Rounding::Exact), 1.0);
        assert_eq!(weather_factor(Some(16.0), Rounding::Table), 1.0);
        assert_eq!(weather_factor(None, Rounding::Exact), 1.0);
    }

    #[test]
    fn tdc_code_example_with_the_weather_factor() {
        // Deck low at x/L = 0.8 (basic a_y 6.5), (101 m, 13 kn) → 0.93, B/GM = 26/2 = 13 → 1.00,
        // Hs 5.5 m → 0.77: a_y = 6.5·0.93·1.00·0.77 = 6.045·0.77 = 4.65465 ≈ 4.65 (≈ 4.6).
        let result = css_accelerations(
            &ship(101.0, 26.0, 13.0, 2.0),
            StowageLevel::OnDeckLow,
            0.8,
            1.0,
            &ExposedAreas::default(),
            Some(5.5),
            Rounding::Table,
        );
        assert_relative_eq!(result.length_speed_factor, 0.93, epsilon = 1e-12);
        assert_relative_eq!(result.weather_factor, 0.77, epsilon = 1e-12);
        assert_relative_eq!(result.accelerations.y, 4.65465, epsilon = 1e-12);
    }

    #[test]
    fn table_2_interpolates_between_columns_and_holds_the_end_columns() {
        // Deck high at x/L = 0.75: a_y = (6.9 + 7.1)/2 = 7.0, a_z = (6.2 + 7.6)/2 = 6.9, a_x 3.8.
        let (basic, outside) = basic_accelerations(StowageLevel::OnDeckHigh, 0.75);
        assert_relative_eq!(basic, ShipVector::new(3.8, 7.0, 6.9), epsilon = 1e-12);
        assert!(!outside);
        // x/L = 0.05 uses the 0.1 column (a_y 7.1, a_z 7.6) and is outside the table.
        let (basic, outside) = basic_accelerations(StowageLevel::OnDeckHigh, 0.05);
        assert_eq!(basic, ShipVector::new(3.8, 7.1, 7.6));
        assert!(outside);
        // x/L = 0.95 uses the 0.9 column of the lower hold (a_y 5.9, a_z 9.2; a_x 1.5).
        let (basic, outside) = basic_accelerations(StowageLevel::LowerHold, 0.95);
        assert_eq!(basic, ShipVector::new(1.5, 5.9, 9.2));
        assert!(outside);
        // At a column the tabulated value, exactly: 'tween deck at 0.7L, a_y 5.6, a_z 6.2.
        let (basic, outside) = basic_accelerations(StowageLevel::TweenDeck, 0.7);
        assert_eq!(basic, ShipVector::new(2.0, 5.6, 6.2));
        assert!(!outside);
        // The ends themselves are inside the table.
        assert!(!basic_accelerations(StowageLevel::OnDeckLow, 0.1).1);
        assert!(!basic_accelerations(StowageLevel::OnDeckLow, 0.9).1);
    }

    #[test]
    fn positions_beyond_five_percent_of_the_length_off_either_end_are_not_on_the_ship() {
        // L = 134 m, aft perpendicular at x = −2 m: x = 174.2 m gives (174.2 + 2)/134 = 1.3149…,
        // x = −9 m gives (−9 + 2)/134 = −0.0522…, both beyond the ship; the bounds −0.05 and
        // 1.05 themselves are on it, 1e-4 past them is not.
        let at = |x| position_fraction(x, -2.0, 134.0);
        assert_relative_eq!(at(174.2), 176.2 / 134.0, epsilon = 1e-15);
        let message = on_the_ship(at(174.2)).unwrap_err();
        assert!(message.message().contains("x/L = 1.315"), "{message:?}");
        assert!(on_the_ship(at(-9.0)).is_err());
        assert!(on_the_ship(1.0501).is_err());
        assert!(on_the_ship(-0.0501).is_err());
        assert!(on_the_ship(f64::NAN).is_err());
        for inside in [-0.05, 1.05, 0.0, 0.95, 1.0] {
            assert_eq!(on_the_ship(inside), Ok(inside));
        }
    }

    #[test]
    fn the_outside_flag_reaches_the_result() {
        let result = css_accelerations(
            &ship(100.0, 26.0, 15.0, 2.0),
            StowageLevel::OnDeckHigh,
            0.05,
            1.0,
            &ExposedAreas::default(),
            None,
            Rounding::Table,
        );
        assert!(result.outside_table);
        assert_eq!(result.position_fraction, 0.05);
        assert_eq!(result.basic.y, 7.1);
    }

    #[test]
    fn table_4_interpolates_and_is_one_from_thirteen() {
        // Deck high at B/GM = 7.5: (1.56 + 1.40)/2 = 1.48.
        assert_relative_eq!(
            b_over_gm_factor(StowageLevel::OnDeckHigh, 7.5),
            1.48,
            epsilon = 1e-12
        );
        // Lower hold at B/GM = 10.25: 1.06 + 0.25·(1.04 − 1.06) = 1.055.
        assert_relative_eq!(
            b_over_gm_factor(StowageLevel::LowerHold, 10.25),
            1.055,
            epsilon = 1e-12
        );
        assert_eq!(b_over_gm_factor(StowageLevel::TweenDeck, 13.0), 1.0);
        assert_eq!(b_over_gm_factor(StowageLevel::OnDeckLow, 25.0), 1.0);
        assert_eq!(b_over_gm_factor(StowageLevel::OnDeckLow, 7.0), 1.42);
    }

    #[test]
    fn ship_rejects_lengths_outside_fifty_to_three_hundred_metres() {
        for length in [49.0, 301.0] {
            let errors = CssShip::new(length, 20.0, 15.0, 2.0).unwrap_err();
            assert_eq!(errors.len(), 1);
            assert_eq!(errors[0].0, CssShipField::LengthPp);
        }
        assert!(CssShip::new(50.0, 20.0, 15.0, 2.0).is_ok());
        assert!(CssShip::new(300.0, 20.0, 15.0, 2.0).is_ok());
    }

    #[test]
    fn ship_rejects_a_non_positive_gm_and_a_b_over_gm_below_seven() {
        for gm in [0.0, -1.0] {
            let errors = CssShip::new(100.0, 20.0, 15.0, gm).unwrap_err();
            assert_eq!(errors.len(), 1);
            assert_eq!(errors[0].0, CssShipField::Gm);
            assert_eq!(errors[0].1.message(), "must be greater than 0");
        }
        // B = 13.8 m, GM = 2 m: B/GM = 6.9 < 7.
        let errors = CssShip::new(100.0, 13.8, 15.0, 2.0).unwrap_err();
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, CssShipField::Gm);
        let message = errors[0].1.message();
        assert!(message.contains("at least 7"), "{message}");
        assert!(message.contains("6.90"), "{message}");
        // B = 20.97 m, GM = 3 m: B/GM = 6.99, held as 6.98999…; rounded to two decimals it
        // reads 6.99 (truncated it read 6.98).
        let errors = CssShip::new(100.0, 20.97, 15.0, 3.0).unwrap_err();
        assert!(
            errors[0].1.message().ends_with("B/GM is 6.99"),
            "{:?}",
            errors[0].1
        );
        // B = 20.997 m, GM = 3 m: B/GM = 6.999 rounds to 7.00 at two decimals, which would
        // read as accepted; three decimals keep it below 7.
        let errors = CssShip::new(100.0, 20.997, 15.0, 3.0).unwrap_err();
        assert!(
            errors[0].1.message().ends_with("B/GM is 6.999"),
            "{:?}",
            errors[0].1
        );
        // B = 14 m, GM = 2 m: B/GM = 7 exactly is accepted.
        assert_eq!(ship(100.0, 14.0, 15.0, 2.0).b_over_gm(), 7.0);
    }

    #[test]
    fn ship_reports_every_bad_particular_at_once() {
        let errors = CssShip::new(20.0, -3.0, 0.0, f64::NAN).unwrap_err();
        let fields: Vec<_> = errors.iter().map(|(field, _)| *field).collect();
        assert_eq!(
            fields,
            vec![
                CssShipField::LengthPp,
                CssShipField::Breadth,
                CssShipField::SpeedKnots,
                CssShipField::Gm
            ]
        );
        assert_eq!(errors[0].1.message(), "must be at least 50");
        assert_eq!(errors[3].1.message(), "must be a finite number");
        assert!(CssShip::new(100.0, 20.0, 41.0, 2.0).is_err());
    }

    #[test]
    fn ship_keeps_its_particulars() {
        let ship = ship(140.0, 20.0, 15.0, 2.0);
        assert_eq!(
            (
                ship.length_pp(),
                ship.breadth(),
                ship.speed_knots(),
                ship.gm()
            ),
            (140.0, 20.0, 15.0, 2.0)
        );
        assert_eq!(ship.b_over_gm(), 10.0);
    }

    #[test]
    fn bounding_box_areas_on_and_below_deck() {
        // 10 × 4 × 1.5 m on deck high: wind side 10·1.5 = 15, wind end 4·1.5 = 6; H < 2 so the
        // sloshing areas equal the wind areas.
        let areas = ExposedAreas::of_bounding_box(StowageLevel::OnDeckHigh, 10.0, 4.0, 1.5);
        assert_eq!(
            areas,
            ExposedAreas {
                wind_side: 15.0,
                wind_end: 6.0,
                sloshing_side: 15.0,
                sloshing_end: 6.0
            }
        );
        assert_eq!(
            ExposedAreas::of_bounding_box(StowageLevel::LowerHold, 10.0, 4.0, 3.0),
            ExposedAreas::default()
        );
        assert!(StowageLevel::OnDeckLow.is_on_deck());
        assert!(!StowageLevel::TweenDeck.is_on_deck());
    }

    #[test]
    fn full_example_on_deck_low() {
        // 50 t on deck low at x/L = 0.45; L = 140 m, 15 kn, B = 20 m, GM = 2 m; box 10 × 4 × 3 m;
        // no Hs; Table rounding.
        // Table 2, deck low: a_x = 2.9; a_y between 0.4L (6.1) and 0.5L (6.1) = 6.1;
        //   a_z between 4.3 and 4.3 = 4.3.
        // Table 3: 0.345·15/√140 = 5.175/11.832160 = 0.437367;
        //   (58.62·140 − 1034.5)/140² = 7172.3/19600 = 0.365934; sum 0.803301 → 0.80.
        // Table 4: B/GM = 20/2 = 10 → deck low 1.14. f_R = 1 (no Hs).
        // a_x = 2.9·0.80 = 2.32; a_y = 6.1·0.80·1.14 = 4.88·1.14 = 5.5632; a_z = 4.3·0.80 = 3.44.
        // Areas: wind side 10·3 = 30, wind end 4·3 = 12, sloshing side 10·min(3, 2) = 20,
        //   sloshing end 4·2 = 8 → wind (12, 30) kN, sloshing (8, 20) kN.
        // F_x = 50·2.32 + 12 + 8 = 116 + 20 = 136 kN;
        // F_y = 50·5.5632 + 30 + 20 = 278.16 + 50 = 328.16 kN;
        // F_z = 50·3.44 = 172 kN.
        let level = StowageLevel::OnDeckLow;
        let result = css_accelerations(
            &ship(140.0, 20.0, 15.0, 2.0),
            level,
            0.45,
            50.0,
            &ExposedAreas::of_bounding_box(level, 10.0, 4.0, 3.0),
            None,
            Rounding::default(),
        );
        assert_eq!(result.position_fraction, 0.45);
        assert!(!result.outside_table);
        assert_relative_eq!(
            result.basic,
            ShipVector::new(2.9, 6.1, 4.3),
            epsilon = 1e-12
        );
        assert_relative_eq!(result.length_speed_factor, 0.80, epsilon = 1e-12);
        assert_relative_eq!(result.b_over_gm_factor, 1.14, epsilon = 1e-12);
        assert_eq!(result.weather_factor, 1.0);
        assert_relative_eq!(
            result.accelerations,
            ShipVector::new(2.32, 5.5632, 3.44),
            epsilon = 1e-12
        );
        assert_eq!(result.wind, (12.0, 30.0));
        assert_eq!(result.sloshing, (8.0, 20.0));
        assert_relative_eq!(
            result.external_forces,
            ShipVector::new(136.0, 328.16, 172.0),
            epsilon = 1e-10
        );
    }

    #[test]
    fn full_example_below_deck_with_weather_and_exact_factors() {
        // 20 t in a 'tween deck at x/L = 0.95 (outside: the 0.9 column); L = 101 m, 13 kn,
        // B = 15 m, GM = 2 m; Hs 5.5 m; Exact rounding; areas given but ignored below deck.
        // Table 2, 'tween deck at 0.9L: a_x 2.0, a_y 6.2, a_z 9.2.
        // Table 3 exact: k = 0.345·13/√101 + (58.62·101 − 1034.5)/101² = 0.925259.
        // Table 4: B/GM = 7.5 → (1.26 + 1.19)/2 = 1.225. f_R = 0.765625.
        // a_x = 2.0·k·0.765625 = 1.416802; a_y = 6.2·k·1.225·0.765625 = 5.380306;
        // a_z = 9.2·k·0.765625 = 6.517290.
        // F = 20·a (no wind, no sloshing) = (28.336044, 107.606129, 130.345804) kN.
        let k = 0.345 * 13.0 / 101f64.sqrt() + 4886.12 / 10201.0;
        assert_relative_eq!(k, 0.925259, epsilon = 1e-6);
        let expected = ShipVector::new(2.0 * k, 6.2 * k * 1.225, 9.2 * k) * 0.765625;
        assert_relative_eq!(
            expected,
            ShipVector::new(1.416802, 5.380306, 6.517290),
            epsilon = 1e-6
        );
        let areas = ExposedAreas {
            wind_side: 30.0,
            wind_end: 12.0,
            sloshing_side: 20.0,
            sloshing_end: 8.0,
        };
        let result = css_accelerations(
            &ship(101.0, 15.0, 13.0, 2.0),
            StowageLevel::TweenDeck,
            0.95,
            20.0,
            &areas,
            Some(5.5),
            Rounding::Exact,
        );
        assert!(result.outside_table);
        assert_eq!(result.basic, ShipVector::new(2.0, 6.2, 9.2));
        assert_relative_eq!(result.length_speed_factor, k, epsilon = 1e-12);
        assert_relative_eq!(result.b_over_gm_factor, 1.225, epsilon = 1e-12);
        assert_relative_eq!(result.weather_factor, 0.765625, epsilon = 1e-15);
        assert_relative_eq!(result.accelerations, expected, epsilon = 1e-12);
        assert_eq!(result.wind, (0.0, 0.0));
        assert_eq!(result.sloshing, (0.0, 0.0));
        assert_relative_eq!(result.external_forces, expected * 20.0, epsilon = 1e-10);
        assert_relative_eq!(
            result.external_forces,
            ShipVector::new(28.336044, 107.606129, 130.345804),
            epsilon = 1e-5
        );
    }

    #[test]
    fn annex_13_appendix_1_example_1_forces() {
        // The Code's own worked example (Annex 13, Appendix 1, example 1, as reproduced in a
        // public copy; to be confirmed against the Code): 62 t, 6 × 4 × 4 m, deck low at 0.7L,
        // L = 120 m, B = 20 m, GM = 1.4 m (B/GM 14.3 ≥ 13), 15 kn: the Code prints
        // F_x = 184, F_y = 384, F_z = 342 kN. By hand: Table 3 at (120 m, 15 kn) = 0.89;
        // F_x = 62·2.9·0.89 + wind 4·4 + sloshing 4·2 = 160.022 + 24 = 184.022;
        // F_y = 62·6.3·0.89·1.00 + 6·4 + 6·2 = 347.63 + 36 = 383.63; F_z = 62·6.2·0.89 = 342.12.
        let level = StowageLevel::OnDeckLow;
        let css = css_accelerations(
            &ship(120.0, 20.0, 15.0, 1.4),
            level,
            0.7,
            62.0,
            &ExposedAreas::of_bounding_box(level, 6.0, 4.0, 4.0),
            None,
            Rounding::Table,
        );
        assert_relative_eq!(
            css.external_forces,
            ShipVector::new(184.022, 383.634, 342.116),
            epsilon = 1e-3
        );
        // Printed to the kN: (184, 384, 342).
        assert_eq!(
            css.external_forces.map(f64::round),
            ShipVector::new(184.0, 384.0, 342.0)
        );
    }
}
