//! Load-case source: DNV-RU-SHIP Pt.3 Ch.4, the ship motions of Sec.3 and the dynamic load
//! cases of Sec.2 (`docs/rule-motions.md` §2).
//!
//! Inputs are the rule length `L`, breadth `B`, depth `D`, block coefficient `C_B`, scantling
//! draught `T_SC` and draught of the loading condition `T_LC` (m), the roll radius of gyration
//! `k_r` and `GM` (m), bilge keels (`f_BK` = 1.0 with, 1.2 without), the load scenario factor
//! `f_ps` and the service restriction factor `f_r`. With `f_T = T_LC/T_SC` limited to
//! 0.5 … 1.0, `f_p = f_ps·f_r` and `√(gL)` written out, the motions are (angles in degrees):
//!
//! ```text
//! a0 = (1.58 − 0.47·C_B)·(2.4/√L + 34/L − 600/L²)
//! R  = min(D/4 + T_LC/2, D/2)                                    roll axis height, m
//! T_φ = 2.3·π·k_r/√(g·GM)
//! φ   = 9000·(1.4 − 0.035·T_φ)·f_p·f_BK/((1.15·B + 55)·π)          roll, deg
//! T_θ = √(2π·0.6·(1 + f_T)·L/g)
//! θ   = min(920·f_p·L^−0.84·(1 + (2.57/√(gL))^1.2), 20)             pitch, deg
//! v   = 0 (L < 100);  0.1·L − 10 (100 ≤ L < 150);  5 (L ≥ 150)     kn
//! c   = 0.8·(0.72 + 2L/700) (L < 100);  0.4 + L/250 (100 ≤ L < 150);  1 (L ≥ 150)
//! s_h = 1 + 0.03·v (L < 100);  1 + 0.03·v·(3 − L/50) (100 ≤ L < 150);  1 (L ≥ 150)
//! s_p = s_h with 0.05 for 0.03
//! a_surge = 0.2·(1.6 + 1.5/√(gL))·f_p·a0·g
//! a_sway  = 0.3·(2.25 − 20/√(gL))·f_p·a0·g
//! a_heave = c·s_h·(1.15 − 6.5/√(gL))·f_p·a0·g
//! a_roll  = f_p·φ₁·(π/180)·(2π/T_φ)²                      φ₁ = φ with f_p = 1
//! a_pitch = c·s_p·f_p·(1.75 − 22/√(gL))·θ₁·(π/180)·(2π/T_θ)²   θ₁ = θ with f_p = 1
//! ```
//!
//! Letters as in `docs/model.md`: φ is the roll and θ the pitch (the rule text writes them the
//! other way round, θ for roll and φ for pitch). For load case `k`, with its combination factors `C_..` (a function of
//! `f = f_T` and `L₁ = min(L, 250)`, see [`DnvCase::factors`]) and `f_β` = 0.8 for BSR and
//! BSP, 1.0 otherwise, a point at rule coordinates `(x, y, z)` (x from the aft end of L, y from
//! the centre line, + port, z from the baseline) accelerates by
//!
//! ```text
//! a_X = f_β·[ −C_XG·g·sin θ + C_XS·a_surge + C_XP·a_pitch·(z − R) ]
//! a_Y = f_β·[  C_YG·g·sin φ + C_YS·a_sway  − C_YR·a_roll·(z − R) ]
//! a_Z = f_β·[  C_ZH·a_heave + C_ZR·a_roll·y − C_ZP·a_pitch·(x − 0.45·L) ]
//! f   = −(a_X, a_Y, g + a_Z)
//! ```
//!
//! The specific force is therefore affine about the reference point `R_ref = (0.45·L, 0, R)`:
//!
//! ```text
//! f(r) = gravity + inertial + J·(r − R_ref)
//! gravity  = ( f_β·C_XG·g·sin θ,  −f_β·C_YG·g·sin φ,  −g )
//! inertial = −f_β·( C_XS·a_surge,  C_YS·a_sway,  C_ZH·a_heave )
//! J_xz = −f_β·C_XP·a_pitch      (from −a_X's  −f_β·C_XP·a_pitch·(z − R))
//! J_yz =  f_β·C_YR·a_roll       (from −a_Y's  +f_β·C_YR·a_roll·(z − R))
//! J_zy = −f_β·C_ZR·a_roll       (from −a_Z's  −f_β·C_ZR·a_roll·y)
//! J_zx =  f_β·C_ZP·a_pitch      (from −a_Z's  +f_β·C_ZP·a_pitch·(x − 0.45·L))
//! ```
//!
//! and every other entry of `J` is 0. The rules' frame differs from the request's by a
//! translation only ([`RuleFrame`]), so `J` is the same in both and only `R_ref` moves.
//! The gravity part keeps `−g` on z (no cos φ·cos θ): the rule's simplification.
//!
//! Signs check against rigid-body kinematics: a roll acceleration α about +x (starboard down)
//! accelerates a point by `(0, −α·z, α·y)`, i.e. `α = C_YR·a_roll = C_ZR·a_roll`; a pitch
//! acceleration α about +y (bow down) by `(α·z, 0, −α·x)`, i.e. `α = C_XP·a_pitch = C_ZP·a_pitch`.
//! In BSR-1P, `C_YG = −1` gives `f_y = +f_β·g·sin φ` (port down) and `C_YR = C_ZR = 1` a
//! restoring starboard-down acceleration; in HSA-1, `C_XG > 0` gives bow down and
//! `C_XP = C_ZP = −1` a restoring bow-up acceleration.
//!
//! A "-2" case reverses every factor of its "-1" case, so `a₂ = −a₁` at every point and
//! `f₁(r) + f₂(r) = (0, 0, −2g)`. An "S" case reverses C_YS, C_YR, C_YG and C_ZR of its "P"
//! case, so `a_Y` changes sign and `a_Z(x, −y, z)` of S equals `a_Z(x, y, z)` of P:
//! `f_S(x, −y, z) = (f_Px, −f_Py, f_Pz)(x, y, z)`.
//!
//! Provenance, as `docs/rule-motions.md` §4 marks it: **\[I\]** the formulas as implemented by several
//! independent public programs that agree with each other (the rule text itself was not
//! available); **\[C\]** the test vector, computed from those formulas. Check against your copy
//! of the rules.

mod cases;
mod motions;
mod ship;

pub use cases::{DnvCase, DnvFamily, DnvSide, LoadCombinationFactors, MAX_FACTOR_LENGTH_M};
pub use motions::{DnvMotions, MAX_PITCH_DEG, motions};
pub use ship::{
    DnvParticulars, DnvShip, DnvShipField, GM_PER_BREADTH, MAX_BLOCK_COEFFICIENT,
    MAX_RULE_LENGTH_M, MIN_BLOCK_COEFFICIENT, MIN_GM_PER_BREADTH, MIN_RULE_LENGTH_M,
    ROLL_RADIUS_PER_BREADTH, ServiceRestriction, rule_gm, rule_roll_radius_of_gyration,
};

use super::{GeneratedCase, Provenance, RuleFrame};
use crate::field::SpecificForceField;
use crate::quantities::Gravity;
use crate::{ShipMatrix, ShipVector};

/// Where every DNV load case comes from.
pub const PROVENANCE: Provenance = Provenance {
    standard: "DNV-RU-SHIP Pt.3 Ch.4",
    provenance: "Ship motions (Sec.3) and dynamic load cases with their load combination \
                 factors (Sec.2) as implemented by several independent public programs that \
                 agree with each other [I]; the rule text itself was not available. Checked \
                 against a test vector computed from those formulas [C] (L 170.4 m, B 30.2 m, \
                 C_B 0.83: a0 0.431603, theta 25.9567 deg, phi 12.7284 deg). Check against \
                 your copy of the rules.",
};
/// Fraction of L from the aft end at which the pitch axis lies (x of the reference point).
pub const PITCH_AXIS_FRACTION_OF_LENGTH: f64 = 0.45;

/// One load case's specific-force field in the request's frame (`frame` places the rule
/// coordinates), for gravity g in m/s², with its parameters: the motions, `f_beta` and the
/// case's nine factors.
pub fn case(
    ship: &DnvShip,
    motions: &DnvMotions,
    case: DnvCase,
    frame: &RuleFrame,
    gravity: Gravity,
) -> GeneratedCase {
    let g = gravity.get();
    let m = motions;
    let k = case.factors(m.draught_factor, ship.rule_length);
    let f_beta = case.f_beta();
    let gravity_part = ShipVector::new(
        f_beta * k.c_xg * g * m.pitch_deg.to_radians().sin(),
        -f_beta * k.c_yg * g * m.roll_deg.to_radians().sin(),
        -g,
    );
    let inertial = -f_beta
        * ShipVector::new(
            k.c_xs * m.surge_m_s2,
            k.c_ys * m.sway_m_s2,
            k.c_zh * m.heave_m_s2,
        );
    let (roll, pitch) = (m.roll_rad_s2, m.pitch_rad_s2);
    #[rustfmt::skip]
    let gradient = f_beta * ShipMatrix::new(
        0.0,              0.0,               -k.c_xp * pitch,
        0.0,              0.0,               k.c_yr * roll,
        k.c_zp * pitch,   -k.c_zr * roll,    0.0,
    );
    let reference = frame.to_request(
        PITCH_AXIS_FRACTION_OF_LENGTH * ship.rule_length,
        0.0,
        m.roll_axis_height_m,
    );
    let mut parameters = vec![
        ("a0", m.a0),
        ("roll_axis_height_m", m.roll_axis_height_m),
        ("roll_period_s", m.roll_period_s),
        ("roll_deg", m.roll_deg),
        ("pitch_period_s", m.pitch_period_s),
        ("pitch_deg", m.pitch_deg),
        ("surge_m_s2", m.surge_m_s2),
        ("sway_m_s2", m.sway_m_s2),
        ("heave_m_s2", m.heave_m_s2),
        ("roll_rad_s2", m.roll_rad_s2),
        ("pitch_rad_s2", m.pitch_rad_s2),
        ("speed_knots", m.speed_knots),
        ("c", m.c),
        ("heave_speed_factor", m.heave_speed_factor),
        ("pitch_speed_factor", m.pitch_speed_factor),
        ("draught_factor", m.draught_factor),
        ("probability_factor", m.probability_factor),
        ("roll_radius_of_gyration_m", ship.roll_radius_of_gyration),
        ("gm_m", ship.gm),
        ("f_beta", f_beta),
    ];
    parameters.extend(k.named());
    GeneratedCase {
        name: case.name(),
        field: SpecificForceField::new(reference, gravity_part, inertial, gradient),
        parameters,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    /// `actual` equals a value derived by hand to 7 significant digits.
    #[test]
    fn the_rules_default_roll_radius_and_gm_from_the_breadth() {
        // B = 20 m: k_r = 0.39·20 = 7.8 m, GM = 0.07·20 = 1.4 m; a given GM of 0.6 m is raised
        // to the floor 0.05·20 = 1.0 m, one of 2.5 m is kept.
        assert_eq!(rule_roll_radius_of_gyration(20.0, None), 0.39 * 20.0);
        assert_eq!(rule_roll_radius_of_gyration(20.0, Some(6.0)), 6.0);
        assert_eq!(rule_gm(20.0, None), 0.07 * 20.0);
        assert_eq!(rule_gm(20.0, Some(0.6)), 0.05 * 20.0);
        assert_eq!(rule_gm(20.0, Some(2.5)), 2.5);
    }

    fn case_named(name: &str) -> DnvCase {
        DnvCase::from_name(name).unwrap()
    }

    fn by_hand(actual: f64, expected: f64) {
        assert_relative_eq!(actual, expected, max_relative = 1e-6);
    }

    const ORIGIN_FRAME: RuleFrame = RuleFrame {
        aft_perpendicular_x: 0.0,
        centerline_y: 0.0,
        baseline_z: 0.0,
    };

    /// The test vector ship of `docs/rule-motions.md` §4: L 170.4, B 30.2, D 28.8, C_B 0.83, T_SC = T_LC = 8.7,
    /// k_r = 0.35·30.2 = 10.57, GM = 0.07·30.2 = 2.114, bilge keels.
    fn test_vector_ship() -> DnvShip {
        DnvShip::new(&crate::fixtures::DNV_TEST_VECTOR_SHIP).unwrap()
    }
    /// Ship A (L < 100 m): L 80, B 14, D 8, C_B 0.70, T_SC 6, T_LC 5, k_r = 0.39·14 = 5.46,
    /// GM = 0.07·14 = 0.98, no bilge keels.
    fn ship_a() -> DnvShip {
        DnvShip::new(&DnvParticulars {
            rule_length_m: 80.0,
            breadth_m: 14.0,
            depth_m: 8.0,
            block_coefficient: 0.7,
            scantling_draught_m: 6.0,
            draught_m: 5.0,
            roll_radius_of_gyration_m: 5.46,
            gm_m: 0.98,
            bilge_keels: false,
        })
        .unwrap()
    }

    /// Ship B (100 ≤ L < 150 m): L 120, B 20, D 12, C_B 0.75, T_SC = T_LC = 8, k_r = 0.39·20 =
    /// 7.8, GM = 0.07·20 = 1.4, bilge keels.
    const SHIP_B: DnvParticulars = DnvParticulars {
        rule_length_m: 120.0,
        breadth_m: 20.0,
        depth_m: 12.0,
        block_coefficient: 0.75,
        scantling_draught_m: 8.0,
        draught_m: 8.0,
        roll_radius_of_gyration_m: 7.8,
        gm_m: 1.4,
        bilge_keels: true,
    };

    fn ship_b() -> DnvShip {
        DnvShip::new(&SHIP_B).unwrap()
    }

    /// Ship C (L ≥ 150 m): L 200, B 32, D 18, C_B 0.80, T_SC 12, T_LC 5, k_r = 0.39·32 = 12.48,
    /// GM = 0.07·32 = 2.24, bilge keels.
    fn ship_c() -> DnvShip {
        DnvShip::new(&DnvParticulars {
            rule_length_m: 200.0,
            breadth_m: 32.0,
            depth_m: 18.0,
            block_coefficient: 0.8,
            scantling_draught_m: 12.0,
            draught_m: 5.0,
            roll_radius_of_gyration_m: 12.48,
            gm_m: 2.24,
            bilge_keels: true,
        })
        .unwrap()
    }

    fn parameter(case: &GeneratedCase, name: &str) -> f64 {
        case.parameters
            .iter()
            .find(|(key, _)| *key == name)
            .unwrap_or_else(|| panic!("no parameter {name}"))
            .1
    }

    #[test]
    fn the_dnv_test_vector_is_reproduced() {
        // Values of the test vector [C] (docs/rule-motions.md §4); f_T = 8.7/8.7 = 1, f_p = 1.
        let m = motions(
            &test_vector_ship(),
            ServiceRestriction::R0,
            1.0,
            Gravity::STANDARD,
        );
        let close = |actual: f64, expected: f64| {
            assert_relative_eq!(actual, expected, max_relative = 1e-4);
        };
        close(m.a0, 0.431603);
        close(m.roll_axis_height_m, 11.55);
        close(m.speed_knots, 5.0);
        close(m.roll_period_s, 16.7713);
        close(m.roll_deg, 25.9567);
        close(m.pitch_period_s, 11.4441);
        close(m.pitch_deg, 12.7284);
        close(m.surge_m_s2, 1.385955);
        close(m.sway_m_s2, 2.236618);
        close(m.heave_m_s2, 4.196001);
        close(m.roll_rad_s2, 0.063585);
        close(m.pitch_rad_s2, 0.081156);
        assert_eq!(m.draught_factor, 1.0);
        assert_eq!(m.c, 1.0);
    }

    #[test]
    fn the_dnv_test_vector_hsa1_point_is_reproduced() {
        // HSA-1 at (113.6, 0, 0): a = (0.1338, 0, 4.6747), f = (−0.1338, 0, −14.4847) [C].
        // The test vector prints f_x to four digits only (−0.1338 is 2e-4 relative from the value), so
        // f_x is checked to its printed half-unit and to the value derived here:
        // f = 1: C_XS = 0.2, C_XP = −1, C_XG = 0.4 + 0.1 = 0.5, C_ZH = 0.4, C_ZP = −1; f_β = 1.
        // a_X = −0.5·9.81·sin 12.72839° + 0.2·1.385955 + (−1)·0.08115587·(0 − 11.55)
        //     = −0.5·9.81·0.2203296 + 0.2771911 + 0.9373503 = −1.0807165 + 1.2145414 = 0.1338249.
        // a_Z = 0.4·4.196001 − (−1)·0.08115587·(113.6 − 0.45·170.4)
        //     = 1.6784005 + 0.08115587·36.92 = 1.6784005 + 2.9962749 = 4.6746754.
        // f = (−0.1338249, 0, −(9.81 + 4.6746754)) = (−0.1338249, 0, −14.4846754).
        let ship = test_vector_ship();
        let m = motions(&ship, ServiceRestriction::R0, 1.0, Gravity::STANDARD);
        let generated = case(
            &ship,
            &m,
            case_named("HSA-1"),
            &ORIGIN_FRAME,
            Gravity::STANDARD,
        );
        assert_eq!(generated.name, "HSA-1");
        let f = generated.field.at(&ShipPoint::new(113.6, 0.0, 0.0));
        assert_relative_eq!(f.x, -0.1338, epsilon = 0.5e-4);
        assert_relative_eq!(f.x, -0.1338249, max_relative = 1e-6);
        assert_eq!(f.y, 0.0);
        assert_relative_eq!(f.z, -14.4847, max_relative = 1e-4);
        assert_relative_eq!(f.z, -14.4846754, max_relative = 1e-6);
    }

    #[test]
    fn ship_below_100_m_by_hand() {
        // Ship A, R1: f_p = 1.0·0.9 = 0.9, f_BK = 1.2 (no bilge keels), g = 9.81.
        // f_T = 5/6 = 0.8333333.
        // a0 = (1.58 − 0.47·0.7)·(2.4/√80 + 34/80 − 600/80²)
        //    = 1.251·(0.2683282 + 0.425 − 0.09375) = 1.251·0.5995782 = 0.7500723.
        // R = min(8/4 + 5/2, 8/2) = min(4.5, 4) = 4 m (the D/2 limit).
        // T_φ = 2.3π·5.46/√(9.81·0.98) = 39.45212/3.100613 = 12.72398 s.
        // φ = 9000·(1.4 − 0.035·12.72398)·0.9·1.2/((1.15·14 + 55)·π)
        //   = 9000·0.9546609·1.08/(71.1·π) = 9279.304/223.3672 = 41.54282°.
        // √(gL) = √784.8 = 28.01428; 80^−0.84 = 0.02520022; (2.57/28.01428)^1.2 = 0.05689372.
        // θ₁ = min(920·0.02520022·1.05689372, 20) = min(24.50324, 20) = 20°;
        // θ = min(0.9·24.50324, 20) = min(22.05292, 20) = 20°.
        // T_θ = √(2π·0.6·(1 + 0.8333333)·80/9.81) = √56.36293 = 7.507525 s.
        // v = 0 kn; c = 0.8·(0.72 + 2·80/700) = 0.8·0.9485714 = 0.7588571; s_h = s_p = 1.
        // f_p·a0·g = 0.9·0.7500723·9.81 = 6.622388.
        // a_heave = 0.7588571·1·(1.15 − 6.5/28.01428)·6.622388 = 0.7588571·0.9179755·6.622388
        //         = 4.613237 m/s².
        // a_pitch = 0.7588571·1·0.9·(1.75 − 22/28.01428)·(20·π/180)·(2π/7.507525)²
        //         = 0.7588571·0.9·0.9646863·0.3490659·0.7004324 = 0.1610877 rad/s².
        let m = motions(&ship_a(), ServiceRestriction::R1, 1.0, Gravity::STANDARD);
        by_hand(m.draught_factor, 0.8333333);
        by_hand(m.a0, 0.7500723);
        by_hand(m.roll_axis_height_m, 4.0);
        by_hand(m.roll_period_s, 12.72398);
        by_hand(m.roll_deg, 41.54282);
        by_hand(m.pitch_deg, 20.0);
        by_hand(m.pitch_period_s, 7.507525);
        assert_eq!(m.speed_knots, 0.0);
        by_hand(m.c, 0.7588571);
        assert_eq!(m.heave_speed_factor, 1.0);
        by_hand(m.heave_m_s2, 4.613237);
        by_hand(m.pitch_rad_s2, 0.1610877);
    }

    #[test]
    fn ship_between_100_and_150_m_by_hand() {
        // Ship B, R2: f_p = 1.0·0.8 = 0.8, f_BK = 1.0, g = 9.81. f_T = 8/8 = 1.
        // a0 = (1.58 − 0.47·0.75)·(2.4/√120 + 34/120 − 600/120²)
        //    = 1.2275·(0.2190890 + 0.2833333 − 0.0416667) = 1.2275·0.4607557 = 0.5655776.
        // R = min(12/4 + 8/2, 12/2) = min(7, 6) = 6 m.
        // T_φ = 2.3π·7.8/√(9.81·1.4) = 56.36017/3.705941 = 15.20806 s.
        // φ = 9000·(1.4 − 0.035·15.20806)·0.8·1.0/((1.15·20 + 55)·π)
        //   = 9000·0.8677179·0.8/(78·π) = 6247.569/245.0442 = 25.49568°.
        // √(gL) = √1177.2 = 34.31035; 120^−0.84 = 0.01792618; (2.57/34.31035)^1.2 = 0.04460768.
        // θ₁ = 920·0.01792618·1.04460768 = 17.22776°; θ = 0.8·17.22776 = 13.78221°.
        // T_θ = √(2π·0.6·2·120/9.81) = √92.23024 = 9.603658 s.
        // v = 0.1·120 − 10 = 2 kn; c = 0.4 + 120/250 = 0.88;
        // s_h = 1 + 0.03·2·(3 − 120/50) = 1 + 0.06·0.6 = 1.036; s_p = 1 + 0.1·0.6 = 1.06.
        // f_p·a0·g = 0.8·0.5655776·9.81 = 4.438653.
        // a_heave = 0.88·1.036·(1.15 − 6.5/34.31035)·4.438653 = 0.88·1.036·0.9605528·4.438653
        //         = 3.887003 m/s².
        // a_pitch = 0.88·1.06·0.8·(1.75 − 22/34.31035)·(17.22776·π/180)·(2π/9.603658)²
        //         = 0.88·1.06·0.8·1.108794·0.3006811·0.4280420 = 0.1064932 rad/s².
        let m = motions(&ship_b(), ServiceRestriction::R2, 1.0, Gravity::STANDARD);
        assert_eq!(m.draught_factor, 1.0);
        by_hand(m.a0, 0.5655776);
        by_hand(m.roll_axis_height_m, 6.0);
        by_hand(m.roll_period_s, 15.20806);
        by_hand(m.roll_deg, 25.49568);
        by_hand(m.pitch_deg, 13.78221);
        by_hand(m.pitch_period_s, 9.603658);
        by_hand(m.speed_knots, 2.0);
        by_hand(m.c, 0.88);
        by_hand(m.heave_speed_factor, 1.036);
        by_hand(m.pitch_speed_factor, 1.06);
        by_hand(m.heave_m_s2, 3.887003);
        by_hand(m.pitch_rad_s2, 0.1064932);
    }

    #[test]
    fn ship_of_150_m_and_over_by_hand() {
        // Ship C, R0: f_p = 1, f_BK = 1.0, g = 9.81.
        // f_T = 5/12 = 0.4166667, limited to 0.5.
        // a0 = (1.58 − 0.47·0.8)·(2.4/√200 + 34/200 − 600/200²)
        //    = 1.204·(0.1697056 + 0.17 − 0.015) = 1.204·0.3247056 = 0.3909456.
        // R = min(18/4 + 5/2, 18/2) = min(7, 9) = 7 m.
        // T_φ = 2.3π·12.48/√(9.81·2.24) = 90.17628/4.687686 = 19.23684 s.
        // φ = 9000·(1.4 − 0.035·19.23684)·1·1/((1.15·32 + 55)·π)
        //   = 9000·0.7267105/(91.8·π) = 6540.395/288.3982 = 22.67835°.
        // √(gL) = √1962 = 44.29447; 200^−0.84 = 0.01167172; (2.57/44.29447)^1.2 = 0.03283223.
        // θ = 920·0.01167172·1.03283223 = 11.09053°.
        // T_θ = √(2π·0.6·(1 + 0.5)·200/9.81) = √115.2878 = 10.73722 s.
        // v = 5 kn; c = 1; s_h = 1.
        // a_sway = 0.3·(2.25 − 20/44.29447)·1·0.3909456·9.81 = 0.3·1.798476·3.835176
        //        = 2.069242 m/s².
        // a_roll = 1·22.67835·(π/180)·(2π/19.23684)² = 0.3958118·0.1066823 = 0.04222610 rad/s².
        let m = motions(&ship_c(), ServiceRestriction::R0, 1.0, Gravity::STANDARD);
        assert_eq!(m.draught_factor, 0.5);
        by_hand(m.a0, 0.3909456);
        by_hand(m.roll_axis_height_m, 7.0);
        by_hand(m.roll_period_s, 19.23684);
        by_hand(m.roll_deg, 22.67835);
        by_hand(m.pitch_deg, 11.09053);
        by_hand(m.pitch_period_s, 10.73722);
        assert_eq!(m.speed_knots, 5.0);
        assert_eq!(m.c, 1.0);
        assert_eq!(m.heave_speed_factor, 1.0);
        by_hand(m.sway_m_s2, 2.069242);
        by_hand(m.roll_rad_s2, 0.04222610);
    }

    #[test]
    fn beam_sea_roll_case_by_hand_in_a_shifted_frame() {
        // Ship C (motions above), BSR-1P: f = f_T = 0.5, so C_YS = 0.2 − 0.2·0.5 = 0.1,
        // C_YR = 1, C_YG = −1, C_ZH = 0.7 − 0.4·0.5 = 0.5, C_ZR = 1, the rest 0; f_β = 0.8.
        // Rule point (150, 12, 20), R = 7: z − R = 13, y = 12.
        // sin φ = sin 22.67835° = 0.3855574, g·sin φ = 3.782318.
        // a_X = 0.
        // a_Y = 0.8·[−3.782318 + 0.1·2.069242 − 1·0.04222610·13]
        //     = 0.8·[−3.782318 + 0.2069242 − 0.5489393] = 0.8·(−4.124333) = −3.299466.
        // a_Z = 0.8·[0.5·3.847659 + 0.04222610·12] = 0.8·(1.923829 + 0.5067132)
        //     = 0.8·2.430543 = 1.944434.
        // f = (0, 3.299466, −(9.81 + 1.944434)) = (0, 3.299466, −11.754434).
        // Frame: aft perpendicular at x = −100, centre line at y = 0.5, baseline at z = −2, so
        // the point is (50, 12.5, 18) in the request's frame and R_ref = (90 − 100, 0.5, 5).
        let ship = ship_c();
        let m = motions(&ship, ServiceRestriction::R0, 1.0, Gravity::STANDARD);
        let frame = RuleFrame {
            aft_perpendicular_x: -100.0,
            centerline_y: 0.5,
            baseline_z: -2.0,
        };
        let generated = case(&ship, &m, case_named("BSR-1P"), &frame, Gravity::STANDARD);
        let f = generated.field.at(&ShipPoint::new(50.0, 12.5, 18.0));
        assert_relative_eq!(f.x, 0.0, epsilon = 1e-12);
        assert_relative_eq!(f.y, 3.299466, max_relative = 1e-6);
        assert_relative_eq!(f.z, -11.754434, max_relative = 1e-6);
        assert_relative_eq!(
            generated.field.offset(),
            generated.field.at(&ShipPoint::new(-10.0, 0.5, 5.0)),
            epsilon = 1e-12
        );
        assert_eq!(parameter(&generated, "f_beta"), 0.8);
        assert_relative_eq!(parameter(&generated, "C_YS"), 0.1, epsilon = 1e-15);
        assert_relative_eq!(parameter(&generated, "C_ZH"), 0.5, epsilon = 1e-15);
    }

    #[test]
    fn field_parts_follow_the_derived_entries() {
        // OSA-1P of the test vector ship: f = 1, so C_XS = −0.45, C_XP = 0.5, C_XG = −0.8,
        // C_YS = −0.3, C_YR = 0.1, C_YG = −0.1, C_ZH = −0.2, C_ZR = 0.1, C_ZP = 1; f_β = 1.
        // gravity  = (−0.8·g·sin θ, 0.1·g·sin φ, −g);
        // inertial = (0.45·a_surge, 0.3·a_sway, 0.2·a_heave);
        // J_xz = −0.5·a_pitch, J_yz = 0.1·a_roll, J_zy = −0.1·a_roll, J_zx = a_pitch;
        // reference (0.45·170.4, 0, 11.55) = (76.68, 0, 11.55).
        let ship = test_vector_ship();
        let m = motions(&ship, ServiceRestriction::R0, 1.0, Gravity::STANDARD);
        let field = case(
            &ship,
            &m,
            case_named("OSA-1P"),
            &ORIGIN_FRAME,
            Gravity::STANDARD,
        )
        .field;
        let g = 9.81;
        assert_relative_eq!(
            field.gravity(),
            ShipVector::new(
                -0.8 * g * m.pitch_deg.to_radians().sin(),
                0.1 * g * m.roll_deg.to_radians().sin(),
                -g
            ),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            field.offset() - field.gravity(),
            ShipVector::new(0.45 * m.surge_m_s2, 0.3 * m.sway_m_s2, 0.2 * m.heave_m_s2),
            epsilon = 1e-12
        );
        let j = field.gradient();
        assert_relative_eq!(j[(0, 2)], -0.5 * m.pitch_rad_s2, epsilon = 1e-12);
        assert_relative_eq!(j[(1, 2)], 0.1 * m.roll_rad_s2, epsilon = 1e-12);
        assert_relative_eq!(j[(2, 1)], -0.1 * m.roll_rad_s2, epsilon = 1e-12);
        assert_relative_eq!(j[(2, 0)], m.pitch_rad_s2, epsilon = 1e-12);
        for (row, column) in [(0, 0), (0, 1), (1, 0), (1, 1), (2, 2)] {
            assert_eq!(j[(row, column)], 0.0);
        }
        // f at the reference point is f0: the field is about (76.68, 0, 11.55).
        assert_relative_eq!(
            field.at(&ShipPoint::new(76.68, 0.0, 11.55)),
            field.offset(),
            epsilon = 1e-12
        );
    }

    #[test]
    fn parameters_are_the_motions_f_beta_and_the_nine_factors() {
        // HSM-1 of the test vector ship: f = 1, L₁ = min(170.4, 250) = 170.4, so
        // C_XS = 0.6 − 0.2 = 0.4, C_XP = −0.15 − 170.4/300 = −0.718, C_XG = 0.6,
        // C_ZH = 0.5 − 0.15 = 0.35, C_ZP = −0.7, the rest 0.
        let ship = test_vector_ship();
        let m = motions(&ship, ServiceRestriction::R0, 1.0, Gravity::STANDARD);
        let generated = case(
            &ship,
            &m,
            case_named("HSM-1"),
            &ORIGIN_FRAME,
            Gravity::STANDARD,
        );
        let names: Vec<_> = generated.parameters.iter().map(|(name, _)| *name).collect();
        assert_eq!(
            names,
            [
                "a0",
                "roll_axis_height_m",
                "roll_period_s",
                "roll_deg",
                "pitch_period_s",
                "pitch_deg",
                "surge_m_s2",
                "sway_m_s2",
                "heave_m_s2",
                "roll_rad_s2",
                "pitch_rad_s2",
                "speed_knots",
                "c",
                "heave_speed_factor",
                "pitch_speed_factor",
                "draught_factor",
                "probability_factor",
                "roll_radius_of_gyration_m",
                "gm_m",
                "f_beta",
                "C_XS",
                "C_XP",
                "C_XG",
                "C_YS",
                "C_YR",
                "C_YG",
                "C_ZH",
                "C_ZR",
                "C_ZP",
            ]
        );
        assert_eq!(parameter(&generated, "a0"), m.a0);
        assert_eq!(parameter(&generated, "f_beta"), 1.0);
        // R0, f_ps = 1: f_p = 1·1.0 = 1. With R2 (f_r = 0.8) and f_ps = 0.5: f_p = 0.4.
        assert_eq!(parameter(&generated, "probability_factor"), 1.0);
        let m = motions(&ship, ServiceRestriction::R2, 0.5, Gravity::STANDARD);
        let generated = case(
            &ship,
            &m,
            case_named("HSM-1"),
            &ORIGIN_FRAME,
            Gravity::STANDARD,
        );
        assert_relative_eq!(
            parameter(&generated, "probability_factor"),
            0.4,
            epsilon = 1e-15
        );
        assert_relative_eq!(parameter(&generated, "C_XS"), 0.4, epsilon = 1e-15);
        assert_relative_eq!(parameter(&generated, "C_XP"), -0.718, epsilon = 1e-15);
        assert_relative_eq!(parameter(&generated, "C_ZH"), 0.35, epsilon = 1e-15);
        // L₁ stops at 250: for L = 300, C_XP = −0.15 − 250/300 = −0.9833333.
        assert_relative_eq!(
            case_named("HSM-1").factors(1.0, 300.0).c_xp,
            -0.15 - 250.0 / 300.0,
            epsilon = 1e-15
        );
    }

    #[test]
    fn scenario_and_restriction_factors_multiply() {
        // f_p = f_ps·f_r: R4 (0.6) with f_ps 1 equals R0 with f_ps 0.6.
        let ship = ship_b();
        let restricted = motions(&ship, ServiceRestriction::R4, 1.0, Gravity::STANDARD);
        let scenario = motions(&ship, ServiceRestriction::R0, 0.6, Gravity::STANDARD);
        assert_relative_eq!(restricted.roll_deg, scenario.roll_deg, max_relative = 1e-12);
        assert_relative_eq!(
            restricted.heave_m_s2,
            scenario.heave_m_s2,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            restricted.pitch_rad_s2,
            scenario.pitch_rad_s2,
            max_relative = 1e-12
        );
        let factors: Vec<_> = ServiceRestriction::ALL
            .map(ServiceRestriction::factor)
            .into();
        assert_eq!(factors, [1.0, 0.9, 0.8, 0.7, 0.6, 0.5]);
        for restriction in ServiceRestriction::ALL {
            assert_eq!(
                ServiceRestriction::from_name(restriction.name()),
                Some(restriction)
            );
        }
        assert_eq!(ServiceRestriction::Re.name(), "RE");
    }

    #[test]
    fn draught_factor_is_limited_to_a_half_and_one() {
        // T_LC/T_SC = 12/8 = 1.5 → 1; 3/8 = 0.375 → 0.5; 6/8 = 0.75 stays.
        let with_draught = |draught| {
            DnvShip::new(&DnvParticulars {
                draught_m: draught,
                ..SHIP_B
            })
            .unwrap()
            .draught_factor()
        };
        assert_eq!(with_draught(12.0), 1.0);
        assert_eq!(with_draught(3.0), 0.5);
        assert_eq!(with_draught(6.0), 0.75);
    }

    #[test]
    fn ship_particulars_are_validated_all_at_once() {
        let bad_cb = |cb| {
            DnvShip::new(&DnvParticulars {
                block_coefficient: cb,
                ..SHIP_B
            })
            .unwrap_err()
        };
        let errors = bad_cb(0.2);
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, DnvShipField::BlockCoefficient);
        assert_eq!(errors[0].1.message(), "must be at least 0.3");
        assert_eq!(bad_cb(1.1)[0].1.message(), "must be at most 1");
        assert!(
            DnvShip::new(&DnvParticulars {
                block_coefficient: 1.0,
                ..SHIP_B
            })
            .is_ok()
        );
        for gm in [0.0, -1.0, f64::NAN] {
            let errors = DnvShip::new(&DnvParticulars { gm_m: gm, ..SHIP_B }).unwrap_err();
            assert_eq!(errors.len(), 1);
            assert_eq!(errors[0].0, DnvShipField::Gm);
        }
        let errors = DnvShip::new(&DnvParticulars {
            rule_length_m: 5.0,
            breadth_m: 0.0,
            depth_m: -1.0,
            block_coefficient: 0.75,
            scantling_draught_m: 0.0,
            draught_m: f64::INFINITY,
            roll_radius_of_gyration_m: -2.0,
            gm_m: 0.0,
            bilge_keels: false,
        })
        .unwrap_err();
        let fields: Vec<_> = errors.iter().map(|(field, _)| *field).collect();
        assert_eq!(
            fields,
            [
                DnvShipField::RuleLength,
                DnvShipField::Breadth,
                DnvShipField::Depth,
                DnvShipField::ScantlingDraught,
                DnvShipField::Draught,
                DnvShipField::RollRadiusOfGyration,
                DnvShipField::Gm,
            ]
        );
        assert_eq!(errors[0].1.message(), "must be at least 10");
        assert!(
            DnvShip::new(&DnvParticulars {
                rule_length_m: 600.0,
                ..SHIP_B
            })
            .is_err()
        );
    }

    #[test]
    fn names_round_trip_and_unknown_names_are_rejected() {
        let names: Vec<_> = DnvCase::ALL.map(DnvCase::name).into();
        for case in DnvCase::ALL {
            assert_eq!(DnvCase::from_name(&case.name()), Some(case));
        }
        let mut unique = names.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), 22);
        assert_eq!(names[0], "HSM-1");
        assert_eq!(names[6], "BSR-1P");
        assert_eq!(names[21], "OSA-2S");
        assert_eq!(DnvCase::from_name("HSX-1"), None);
        assert_eq!(DnvCase::from_name(""), None);
        assert_eq!(DnvCase::from_name("hsa-1"), None);
    }

    #[test]
    fn f_beta_is_reduced_for_beam_seas_only() {
        for case in DnvCase::ALL {
            let expected = if case.name().starts_with("BS") {
                0.8
            } else {
                1.0
            };
            assert_eq!(case.f_beta(), expected, "{}", case.name());
        }
    }

    /// The "-1" and "-2", and the "P" and "S" partners of each case.
    fn partner(case: DnvCase, change: fn(&str) -> String) -> DnvCase {
        DnvCase::from_name(&change(&case.name())).unwrap()
    }

    fn second_of(name: &str) -> String {
        name.replace("-1", "-2")
    }

    fn starboard_of(name: &str) -> String {
        format!("{}S", name.strip_suffix('P').unwrap())
    }

    /// The cases whose name satisfies `keep`, e.g. every "-1" case.
    fn cases_where(keep: fn(&str) -> bool) -> Vec<DnvCase> {
        DnvCase::ALL
            .into_iter()
            .filter(|case| keep(&case.name()))
            .collect()
    }

    proptest! {
        #[test]
        fn second_extreme_reverses_every_acceleration(
            x in -50.0..250.0f64,
            y in -25.0..25.0f64,
            z in -5.0..40.0f64,
            index in 0usize..22,
            band in 0usize..4,
        ) {
            // a₂ = −a₁ at every point, so f₁ + f₂ = −(a₁ + g·e_z) − (−a₁ + g·e_z) = (0, 0, −2g).
            let ship = [test_vector_ship(), ship_a(), ship_b(), ship_c()][band];
            let m = motions(&ship, ServiceRestriction::R1, 1.0, Gravity::STANDARD);
            let frame = RuleFrame { aft_perpendicular_x: -20.0, centerline_y: 1.5, baseline_z: 3.0 };
            let firsts = cases_where(|name| name.contains("-1"));
            let first = firsts[index % firsts.len()];
            let second = partner(first, second_of);
            let point = ShipPoint::new(x, y, z);
            let f1 = case(&ship, &m, first, &frame, Gravity::STANDARD).field.at(&point);
            let f2 = case(&ship, &m, second, &frame, Gravity::STANDARD).field.at(&point);
            let sum = f1 + f2;
            prop_assert!((sum.x).abs() < 1e-12);
            prop_assert!((sum.y).abs() < 1e-12);
            prop_assert!((sum.z + 2.0 * 9.81).abs() < 1e-12);
        }

        #[test]
        fn starboard_case_mirrors_its_port_case(
            x in -50.0..250.0f64,
            y in -25.0..25.0f64,
            z in -5.0..40.0f64,
            index in 0usize..22,
            band in 0usize..4,
        ) {
            // f_S(x, −y, z) = (f_Px, −f_Py, f_Pz)(x, y, z), y about the centre line (here at
            // request y = 1.5, so the mirror of y is 2·1.5 − y).
            let ship = [test_vector_ship(), ship_a(), ship_b(), ship_c()][band];
            let m = motions(&ship, ServiceRestriction::R0, 1.0, Gravity::STANDARD);
            let frame = RuleFrame { aft_perpendicular_x: -20.0, centerline_y: 1.5, baseline_z: 3.0 };
            let ports = cases_where(|name| name.ends_with('P'));
            let port = ports[index % ports.len()];
            let starboard = partner(port, starboard_of);
            let f_p = case(&ship, &m, port, &frame, Gravity::STANDARD)
                .field
                .at(&ShipPoint::new(x, y, z));
            let f_s = case(&ship, &m, starboard, &frame, Gravity::STANDARD)
                .field
                .at(&ShipPoint::new(x, 3.0 - y, z));
            prop_assert!((f_s.x - f_p.x).abs() < 1e-12);
            prop_assert!((f_s.y + f_p.y).abs() < 1e-12);
            prop_assert!((f_s.z - f_p.z).abs() < 1e-12);
        }
    }
}
