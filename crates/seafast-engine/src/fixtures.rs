//! Fixtures shared by the engine's unit tests, its property tests and benchmarks, and the
//! service's tests (feature `fixtures`).

use crate::ShipPoint;
use crate::cargo::distribution::UniformBox;
use crate::quantities::{AngularAcceleration, Dimension, LinearAcceleration, Mass, TiltAngle};
use crate::sources::motion_case::MotionStatistics;

/// A uniform box of `mass` t centred on `center` with `extents` (length, breadth, height) in m.
pub fn block(mass: f64, center: [f64; 3], extents: [f64; 3]) -> UniformBox {
    let dimension = |value| Dimension::new(value).unwrap();
    UniformBox::new(
        Mass::new(mass).unwrap(),
        ShipPoint::from(center),
        dimension(extents[0]),
        dimension(extents[1]),
        dimension(extents[2]),
    )
}

/// The 21000 TEU ship's long-term statistics (Han et al. 2024, Table 2).
pub fn paper_statistics() -> MotionStatistics {
    MotionStatistics {
        roll_amplitude: TiltAngle::from_degrees(27.502).unwrap(),
        pitch_amplitude: TiltAngle::from_degrees(6.8755).unwrap(),
        surge_acceleration: LinearAcceleration::new(0.59).unwrap(),
        sway_acceleration: LinearAcceleration::new(1.65).unwrap(),
        heave_acceleration: LinearAcceleration::new(3.33).unwrap(),
        roll_acceleration: AngularAcceleration::new(0.05).unwrap(),
        pitch_acceleration: AngularAcceleration::new(0.03).unwrap(),
        yaw_acceleration: AngularAcceleration::new(0.01).unwrap(),
    }
}

/// A load case `id` of a steady heel of `degrees` (positive: starboard down), no motion.
pub fn heel(id: &str, degrees: f64) -> crate::load_case::LoadCase {
    crate::load_case::LoadCase {
        id: id.to_owned(),
        source: crate::load_case::LoadCaseSource::Instant(
            crate::sources::instant::RigidBodyState {
                roll: TiltAngle::from_degrees(degrees).unwrap(),
                ..crate::sources::instant::RigidBodyState::default()
            },
        ),
    }
}

/// The DNV test vector ship of `docs/rule-motions.md` §4: L 170.4, B 30.2, D 28.8, C_B 0.83,
/// T_SC = T_LC = 8.7, k_r = 0.35·30.2 = 10.57, GM = 0.07·30.2 = 2.114, bilge keels.
pub const DNV_TEST_VECTOR_SHIP: crate::sources::rules::dnv::DnvParticulars =
    crate::sources::rules::dnv::DnvParticulars {
        rule_length_m: 170.4,
        breadth_m: 30.2,
        depth_m: 28.8,
        block_coefficient: 0.83,
        scantling_draught_m: 8.7,
        draught_m: 8.7,
        roll_radius_of_gyration_m: 0.35 * 30.2,
        gm_m: 0.07 * 30.2,
        bilge_keels: true,
    };

/// Closed-form RAOs (`docs/spectral-method.md` §3) of the paper's 21 000 TEU ship: 386 × 58.6 ×
/// 16.1 m, C_B 0.65, a natural roll period of 20 s and a roll damping ratio of 0.08.
pub fn paper_ship_raos() -> crate::spectral::raos::rao::ShipRaos {
    use crate::spectral::raos::closed_form::{
        ClosedFormParticulars, ClosedFormRaos, RollPeriodInput,
    };
    let particulars = ClosedFormParticulars {
        length_pp_m: 386.0,
        breadth_m: 58.6,
        draught_m: 16.1,
        block_coefficient: 0.65,
        roll_period: RollPeriodInput::Given {
            roll_period_s: 20.0,
        },
        roll_damping_ratio: 0.08,
    };
    let raos = ClosedFormRaos::new(&particulars, crate::quantities::Gravity::STANDARD)
        .expect("the paper's ship is within the closed form's ranges");
    crate::spectral::raos::rao::ShipRaos::ClosedForm(raos)
}

/// The CSS Annex 13 loads' inputs of docs/elastic-securing.md §9.2 TV1(f): the example `css`
/// case for a 20 t item with its centre of gravity at `center_of_gravity` (m): external forces
/// F_x = 20·1.80873 + 4 + 4, F_y = 20·4.05405 + 8 + 8, F_z = 20·4.74012 kN (wind and sloshing
/// 4 kN along, 8 kN across), W = 196.2 kN, f_z = 1, every force at G.
pub fn tv1f_css_load_inputs(
    center_of_gravity: ShipPoint,
) -> crate::securing::elastic::CssLoadInputs {
    crate::securing::elastic::CssLoadInputs {
        external_forces: crate::ShipVector::new(
            20.0 * 1.80873 + 8.0,
            20.0 * 4.05405 + 16.0,
            20.0 * 4.74012,
        ),
        weight_kn: 196.2,
        wind_kn: (4.0, 8.0),
        sloshing_kn: (4.0, 8.0),
        vertical_factor: 1.0,
        center_of_gravity,
        wind_centroid: None,
        sloshing_centroid: None,
    }
}
