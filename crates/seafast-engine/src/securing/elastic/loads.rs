//! The loads an elastic solution is solved for (`docs/elastic-securing.md` §4.5): the
//! resultant F (weight included) and the moment M about G of a direct result, or the four
//! loads of a CSS Annex 13 result.
//!
//! ```text
//! port       F = (0, +F_y, −W)              M = r_w × (0, +w_y, 0) + r_s × (0, +s_y, 0)
//! starboard  F = (0, −F_y, −W)              M = r_w × (0, −w_y, 0) + r_s × (0, −s_y, 0)
//! forward    F = (+F_x, 0, −W + f_z·F_z)    M = r_w × (+w_x, 0, 0) + r_s × (+s_x, 0, 0)
//! aft        F = (−F_x, 0, −W + f_z·F_z)    M = r_w × (−w_x, 0, 0) + r_s × (−s_x, 0, 0)
//! r_w = wind centroid − G, r_s = sloshing centroid − G (each G by default: M = 0)
//! ```

use crate::{ShipPoint, ShipVector};

/// One load: the resultant force F (kN, weight included) and the moment M about G (kN·m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElasticLoad {
    /// F, in kN.
    pub force: ShipVector,
    /// M about the centre of gravity, in kN·m.
    pub moment: ShipVector,
}

/// The name of a solution (§7.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SolutionName {
    /// The one solution of a direct result.
    Direct,
    /// CSS: the transverse load to port.
    Port,
    /// CSS: the transverse load to starboard.
    Starboard,
    /// CSS: the longitudinal load forward.
    Forward,
    /// CSS: the longitudinal load aft.
    Aft,
}

impl SolutionName {
    /// Its name on the wire (`direct`, `port`, …).
    pub const fn name(self) -> &'static str {
        match self {
            SolutionName::Direct => "direct",
            SolutionName::Port => "port",
            SolutionName::Starboard => "starboard",
            SolutionName::Forward => "forward",
            SolutionName::Aft => "aft",
        }
    }
}

/// What the four CSS Annex 13 loads are built from, in kN and m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CssLoadInputs {
    /// The external forces (F_x, F_y, F_z) of the Annex 13 result, in kN.
    pub external_forces: ShipVector,
    /// The weight W = m·g, in kN.
    pub weight_kn: f64,
    /// The wind forces (w_x, w_y), in kN.
    pub wind_kn: (f64, f64),
    /// The sloshing forces (s_x, s_y), in kN.
    pub sloshing_kn: (f64, f64),
    /// The case's vertical factor f_z, dimensionless.
    pub vertical_factor: f64,
    /// The centre of gravity G, in m.
    pub center_of_gravity: ShipPoint,
    /// Where the wind acts, in m; `None`: G.
    pub wind_centroid: Option<ShipPoint>,
    /// Where the sloshing acts, in m; `None`: G.
    pub sloshing_centroid: Option<ShipPoint>,
}

/// The four loads of a CSS Annex 13 result, named `port`, `starboard`, `forward`, `aft`.
pub fn css_loads(inputs: &CssLoadInputs) -> [(SolutionName, ElasticLoad); 4] {
    let cog = inputs.center_of_gravity;
    let lever = |centroid: Option<ShipPoint>| centroid.map_or_else(ShipVector::zeros, |c| c - cog);
    let (wind_lever, sloshing_lever) =
        (lever(inputs.wind_centroid), lever(inputs.sloshing_centroid));
    let forces = inputs.external_forces;
    let weight = inputs.weight_kn;
    // The longitudinal loads keep the Code's reduced weight; a net upward F_z is not clamped.
    let longitudinal_z = -weight + inputs.vertical_factor * forces.z;
    let (wind, sloshing) = (inputs.wind_kn, inputs.sloshing_kn);
    let load = |sign: f64, transverse: bool| {
        let pick = |(x, y): (f64, f64)| {
            if transverse {
                ShipVector::new(0.0, sign * y, 0.0)
            } else {
                ShipVector::new(sign * x, 0.0, 0.0)
            }
        };
        let force = if transverse {
            ShipVector::new(0.0, sign * forces.y, -weight)
        } else {
            ShipVector::new(sign * forces.x, 0.0, longitudinal_z)
        };
        ElasticLoad {
            force,
            moment: wind_lever.cross(&pick(wind)) + sloshing_lever.cross(&pick(sloshing)),
        }
    };
    [
        (SolutionName::Port, load(1.0, true)),
        (SolutionName::Starboard, load(-1.0, true)),
        (SolutionName::Forward, load(1.0, false)),
        (SolutionName::Aft, load(-1.0, false)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn tv1f_css_loads_of_the_example() {
        // The example `css` case of 20 t: F_y = 20·4.05405 + 8 + 8 = 97.081 kN,
        // F_x = 20·1.80873 + 4 + 4 = 44.1746 kN, F_z = 20·4.74012 = 94.8024 kN, W = 196.2 kN,
        // f_z = 1: port F = (0, 97.081, −196.2), forward F = (44.1746, 0, −196.2 + 94.8024)
        // = (44.1746, 0, −101.3976); centroids at G: M = 0.
        let inputs = crate::fixtures::tv1f_css_load_inputs(ShipPoint::new(10.0, 0.0, 3.0));
        let loads = css_loads(&inputs);
        let names: Vec<&str> = loads.iter().map(|(name, _)| name.name()).collect();
        assert_eq!(names, ["port", "starboard", "forward", "aft"]);
        let expected = [
            (0.0, 97.081, -196.2),
            (0.0, -97.081, -196.2),
            (44.1746, 0.0, -101.3976),
            (-44.1746, 0.0, -101.3976),
        ];
        for ((_, load), (x, y, z)) in loads.iter().zip(expected) {
            assert_relative_eq!(load.force, ShipVector::new(x, y, z), epsilon = 1e-9);
        }
        for (_, load) in loads {
            assert_eq!(load.moment, ShipVector::zeros());
        }
    }

    #[test]
    fn wind_and_sloshing_act_at_their_centroids() {
        // Wind centroid 1 m above G, sloshing centroid 1 m below: port M = (0, 0, 1) × (0, 8, 0)
        // + (0, 0, −1) × (0, 5, 0) = (−8, 0, 0) + (5, 0, 0) = (−3, 0, 0) kN·m;
        // forward M = (0, 0, 1) × (6, 0, 0) + (0, 0, −1) × (2, 0, 0) = (0, 6, 0) + (0, −2, 0).
        let inputs = CssLoadInputs {
            external_forces: ShipVector::new(50.0, 100.0, 80.0),
            weight_kn: 200.0,
            wind_kn: (6.0, 8.0),
            sloshing_kn: (2.0, 5.0),
            vertical_factor: 0.8,
            center_of_gravity: ShipPoint::new(0.0, 0.0, 2.0),
            wind_centroid: Some(ShipPoint::new(0.0, 0.0, 3.0)),
            sloshing_centroid: Some(ShipPoint::new(0.0, 0.0, 1.0)),
        };
        let loads = css_loads(&inputs);
        assert_relative_eq!(
            loads[0].1.moment,
            ShipVector::new(-3.0, 0.0, 0.0),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            loads[1].1.moment,
            ShipVector::new(3.0, 0.0, 0.0),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            loads[2].1.moment,
            ShipVector::new(0.0, 4.0, 0.0),
            epsilon = 1e-12
        );
        // f_z = 0.8: F_z of the longitudinal loads = −200 + 0.8·80 = −136 kN.
        assert_relative_eq!(loads[3].1.force.z, -136.0, epsilon = 1e-12);
    }
}
