//! Loads on a cargo item in one field (`docs/model.md` §5, computed as in §7.1), from its mass
//! moments.
//!
//! With `F_i = m_i·f(r_i)`, `f(r) = f(G) + J·(r − G)` and `S = Σ m·ρρᵀ` (ρ = r − G), every sum
//! the model needs is exact in closed form:
//!
//! ```text
//! F = Σ F_i = M·f(G)                                  [P9]
//! Σ F_a·(r_b − c) = M·f_a(G)·(G_b − c) + (J·S)_ab     (lever moments)
//! M_G,i = ε_ijk·(J·S)_kj                              (moment about G)
//! ```
//!
//! so one cargo × load case costs the same whatever its number of mass points. Only the twist
//! friction capacity, which clips lifted mass, needs more when some mass lifts (see
//! [`crate::direct::twist`]).

use crate::cargo::Cargo;
use crate::cargo::footprint::TippingEdge;
use crate::direct::twist::TwistFrictionBasis;
use crate::field::SpecificForceField;
use crate::{ShipMatrix, ShipPoint, ShipVector};

/// Axis indices of ship axes.
const X: usize = 0;
const Y: usize = 1;
const Z: usize = 2;

/// The overturning and restoring moments about one tipping edge, in kN·m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeMoments {
    /// Moment of the horizontal forces about the edge that tips the cargo over it.
    pub overturning: f64,
    /// Moment of the vertical forces about the edge that holds the cargo down.
    pub restoring: f64,
}

/// The loads on one cargo item in one field.
#[derive(Debug, Clone, PartialEq)]
pub struct CargoLoads {
    /// Total mass, in t.
    pub mass: f64,
    /// Centre of gravity, in m.
    pub center_of_gravity: ShipPoint,
    /// Specific force at the centre of gravity, in m/s².
    pub specific_force_at_cog: ShipVector,
    /// Resultant force `F = Σ F_i`, in kN.
    pub force: ShipVector,
    /// Moment of the forces about the centre of gravity, in kN·m.
    pub moment_about_cog: ShipVector,
    /// Normal force on the footprint `N = max(−F_z, 0)`, in kN.
    pub normal_force: f64,
    /// Sliding friction capacity `μ·N`, in kN.
    pub friction_capacity: f64,
    /// Twist moment about the vertical through the footprint centre, in kN·m
    /// (positive counterclockwise seen from above).
    pub twist_moment: f64,
    /// Where the deck's normal force must act to balance the loads, relative to the footprint
    /// centre along x and y, in m (`None` without a normal force). Outside the footprint the
    /// cargo item tips.
    pub center_of_pressure: Option<(f64, f64)>,
    /// Twist friction capacity: μ times the normal force weighted by its distance from the
    /// twist axis, in kN·m.
    pub twist_friction_capacity: f64,
    /// Which normal force the twist friction capacity was integrated from.
    pub twist_friction_basis: TwistFrictionBasis,
    /// About each edge, in the order of [`TippingEdge::ALL`]; read with [`CargoLoads::tip`].
    tip: [EdgeMoments; 4],
}

/// The first moments of force of a mass distribution in an affine field.
struct ForceMoments {
    mass: f64,
    center_of_gravity: ShipPoint,
    specific_force_at_cog: ShipVector,
    /// `J·S = Σ F·ρᵀ`: the first moments of force about the centre of gravity (entry (a, b)
    /// is `Σ F_a·ρ_b`), in kN·m.
    moments_about_cog: ShipMatrix,
}

impl ForceMoments {
    /// `Σ F_a·(r_b − about)`, in kN·m.
    fn lever(&self, force_axis: usize, lever_axis: usize, about: f64) -> f64 {
        self.mass
            * self.specific_force_at_cog[force_axis]
            * (self.center_of_gravity[lever_axis] - about)
            + self.moments_about_cog[(force_axis, lever_axis)]
    }
}

impl CargoLoads {
    /// Integrates `field` over `cargo`.
    pub fn new(cargo: &Cargo, field: &SpecificForceField) -> Self {
        let moments = cargo.moments();
        let footprint = cargo.footprint();
        let specific_force_at_cog = field.at(&moments.center_of_gravity);
        let sums = ForceMoments {
            mass: moments.mass,
            center_of_gravity: moments.center_of_gravity,
            specific_force_at_cog,
            moments_about_cog: field.gradient() * moments.central_second_moment,
        };
        let force = specific_force_at_cog * moments.mass;
        let q = &sums.moments_about_cog;
        let moment_about_cog = ShipVector::new(
            q[(Z, Y)] - q[(Y, Z)],
            q[(X, Z)] - q[(Z, X)],
            q[(Y, X)] - q[(X, Y)],
        );
        let center = footprint.center();
        let base = footprint.contact_z();
        let mu = cargo.friction().get();
        let normal_force = (-force.z).max(0.0);
        // Across the edge's axis a: overturning Σ F_a·(z − z_b), restoring Σ F_z·(r_a − edge).
        let tip = TippingEdge::ALL.map(|edge| {
            let (axis, sign, coordinate) = edge.lever_axis(footprint);
            EdgeMoments {
                overturning: sign * sums.lever(axis, Z, base),
                restoring: sign * sums.lever(Z, axis, coordinate),
            }
        });
        let (tip_port, tip_forward) = (
            tip[TippingEdge::Port.index()],
            tip[TippingEdge::Forward.index()],
        );
        // Moment balance about the port and forward edges: N at distance (restoring −
        // overturning)/N inside each edge holds the cargo.
        let center_of_pressure = (normal_force > 0.0).then(|| {
            let inside = |edge: EdgeMoments| (edge.restoring - edge.overturning) / normal_force;
            (
                footprint.length() / 2.0 - inside(tip_forward),
                footprint.breadth() / 2.0 - inside(tip_port),
            )
        });
        let (weighted_normal_force, twist_friction_basis) = cargo.twist().normal_force_moment(
            field,
            normal_force,
            center_of_pressure.unwrap_or_default(),
        );
        Self {
            mass: moments.mass,
            center_of_gravity: moments.center_of_gravity,
            specific_force_at_cog,
            force,
            moment_about_cog,
            normal_force,
            friction_capacity: mu * normal_force,
            twist_moment: sums.lever(Y, X, center.x) - sums.lever(X, Y, center.y),
            center_of_pressure,
            twist_friction_capacity: mu * weighted_normal_force,
            twist_friction_basis,
            tip,
        }
    }

    /// The overturning and restoring moments about `edge`, in kN·m.
    pub fn tip(&self, edge: TippingEdge) -> EdgeMoments {
        self.tip[edge.index()]
    }
}

/// The load on one mass point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassPointLoad {
    /// Its position, in m.
    pub position: ShipPoint,
    /// Its mass, in t.
    pub mass: f64,
    /// The specific force at it, in m/s².
    pub specific_force: ShipVector,
    /// `m·f`, in kN.
    pub force: ShipVector,
}

/// The load on every mass point of `cargo`, or `None` for a continuum.
pub fn mass_point_loads(cargo: &Cargo, field: &SpecificForceField) -> Option<Vec<MassPointLoad>> {
    let points = cargo.distribution().mass_points()?;
    Some(
        points
            .map(|point| {
                let specific_force = field.at(&point.position());
                MassPointLoad {
                    position: point.position(),
                    mass: point.mass(),
                    specific_force,
                    force: specific_force * point.mass(),
                }
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cargo::distribution::MassDistribution;
    use crate::direct::twist::TwistFrictionBasis;
    use crate::fixtures::block;
    use crate::quantities::{FrictionCoefficient, Gravity, GridCounts, TiltAngle};
    use crate::sources::instant::RigidBodyState;
    use approx::assert_relative_eq;

    fn paper_cargo(
        distribution: fn(Vec<crate::cargo::distribution::UniformBox>) -> MassDistribution,
    ) -> Cargo {
        Cargo::new(
            distribution(vec![block(300.0, [128.0, -19.5, 35.5], [86.0, 22.5, 4.0])]),
            None,
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap()
    }

    fn continuum(parts: Vec<crate::cargo::distribution::UniformBox>) -> MassDistribution {
        MassDistribution::continuum(parts).unwrap()
    }

    fn gridded(parts: Vec<crate::cargo::distribution::UniformBox>) -> MassDistribution {
        MassDistribution::grid(parts, GridCounts::new(20, 6, 2).unwrap()).unwrap()
    }

    /// A general rigid-body state with every term non-zero, about R = (10, −3, 5).
    fn lively_field() -> SpecificForceField {
        RigidBodyState {
            roll: TiltAngle::from_degrees(12.0).unwrap(),
            pitch: TiltAngle::from_degrees(-4.0).unwrap(),
            linear_acceleration: ShipVector::new(0.4, -1.1, 2.3),
            angular_acceleration: ShipVector::new(0.05, -0.03, 0.01),
            angular_velocity: ShipVector::new(0.1, 0.04, -0.02),
        }
        .field(ShipPoint::new(10.0, -3.0, 5.0), Gravity::STANDARD)
    }

    #[test]
    fn level_ship_at_rest_carries_only_the_weight() {
        // F = (0, 0, −300·9.81) = (0, 0, −2943) kN, N = 2943, μN = 882.9; no moments.
        let cargo = paper_cargo(continuum);
        let field = RigidBodyState::default().field(ShipPoint::origin(), Gravity::STANDARD);
        let loads = CargoLoads::new(&cargo, &field);
        assert_relative_eq!(
            loads.force,
            ShipVector::new(0.0, 0.0, -2943.0),
            epsilon = 1e-9
        );
        assert_relative_eq!(loads.normal_force, 2943.0, epsilon = 1e-9);
        assert_relative_eq!(loads.friction_capacity, 882.9, epsilon = 1e-9);
        assert_relative_eq!(loads.moment_about_cog, ShipVector::zeros(), epsilon = 1e-9);
        assert_relative_eq!(loads.twist_moment, 0.0, epsilon = 1e-9);
        // Restoring about the port edge: weight 2943 kN at 11.25 m from it = 33 108.75 kN·m.
        assert_relative_eq!(
            loads.tip(TippingEdge::Port).restoring,
            33_108.75,
            epsilon = 1e-6
        );
        assert_relative_eq!(
            loads.tip(TippingEdge::Port).overturning,
            0.0,
            epsilon = 1e-9
        );
        // Forward edge: 43 m lever → 126 549 kN·m.
        assert_relative_eq!(
            loads.tip(TippingEdge::Forward).restoring,
            126_549.0,
            epsilon = 1e-6
        );
    }

    #[test]
    fn partial_lift_off_spreads_n_as_the_triangular_footing() {
        // A 100 t box 20 × 4 × 2 m on its bottom face, μ = 0.3, in f = (0, 0, −9.81 + 5·y):
        // the port edge (y = 2) has f_z = +0.19, so mass lifts and the contact pressure
        // applies. No horizontal force, so no overturning moment; N = 981 kN and the restoring
        // moment about the port edge is Σ F_z·(y − 2) = M·(19.62 + 5·B²/12) = 2628.67 kN·m,
        // so the reaction acts 2.67958 m inside it: e_v = 2 − 2.67958 = −0.67958 m, beyond the
        // kern (B/6 = 0.667). Contact: w = 3·(2 − 0.67958) = 3.96125 m from the starboard edge,
        // p(v) = 2N/(w·L)·(1 − (v + 2)/w), uniform along x. Capacity μ·∫∫ p·r, by a midpoint
        // sum; it stays within μ·N·d_max = 0.3·981·√104 = 3001.3 kN·m.
        let cargo = Cargo::new(
            continuum(vec![block(100.0, [0.0, 0.0, 1.0], [20.0, 4.0, 2.0])]),
            None,
            FrictionCoefficient::new(0.3).unwrap(),
        )
        .unwrap();
        let mut gradient = ShipMatrix::zeros();
        gradient[(2, 1)] = 5.0;
        let field = SpecificForceField::new(
            ShipPoint::origin(),
            ShipVector::zeros(),
            ShipVector::new(0.0, 0.0, -9.81),
            gradient,
        );
        let loads = CargoLoads::new(&cargo, &field);
        assert_eq!(
            loads.twist_friction_basis,
            TwistFrictionBasis::ContactPressure
        );
        let (e_u, e_v) = loads.center_of_pressure.unwrap();
        assert_relative_eq!(e_u, 0.0, epsilon = 1e-12);
        assert_relative_eq!(e_v, -5.0 * 16.0 / (12.0 * 9.81), max_relative = 1e-12);
        let width = 3.0 * (2.0 + e_v);
        let n = 2000;
        let (du, dv) = (20.0 / n as f64, 4.0 / n as f64);
        let mut reference = 0.0;
        for i in 0..n {
            for j in 0..n {
                let (u, v) = (-10.0 + (i as f64 + 0.5) * du, -2.0 + (j as f64 + 0.5) * dv);
                let pressure = (2.0 * 981.0 / (width * 20.0) * (1.0 - (v + 2.0) / width)).max(0.0);
                reference += pressure * u.hypot(v) * du * dv;
            }
        }
        assert_relative_eq!(
            loads.twist_friction_capacity,
            0.3 * reference,
            max_relative = 1e-5
        );
        assert!(loads.twist_friction_capacity < 0.3 * 981.0 * 104f64.sqrt());
    }

    #[test]
    fn closed_form_sums_equal_the_explicit_sums_over_the_grid_points() {
        // The defining sums of model §5–6 evaluated point by point must equal the moment
        // formulas, for a field with every gradient term present.
        let cargo = paper_cargo(gridded);
        let field = lively_field();
        let loads = CargoLoads::new(&cargo, &field);
        let points = mass_point_loads(&cargo, &field).unwrap();
        assert_eq!(points.len(), 240);
        let footprint = cargo.footprint();
        let (c, zb) = (footprint.center(), footprint.contact_z());
        let mut force = ShipVector::zeros();
        let mut moment = ShipVector::zeros();
        let mut twist = 0.0;
        // Per edge [port, starboard, forward, aft]: (overturning, restoring) by model §6.
        let mut edges = [(0.0, 0.0); 4];
        for point in &points {
            let (r, f) = (point.position, point.force);
            force += f;
            moment += (r - loads.center_of_gravity).cross(&f);
            twist += f.y * (r.x - c.x) - f.x * (r.y - c.y);
            let sums = [
                (f.y * (r.z - zb), f.z * (r.y - footprint.port_edge_y())),
                (
                    -f.y * (r.z - zb),
                    -f.z * (r.y - footprint.starboard_edge_y()),
                ),
                (f.x * (r.z - zb), f.z * (r.x - footprint.forward_edge_x())),
                (-f.x * (r.z - zb), -f.z * (r.x - footprint.aft_edge_x())),
            ];
            for (edge, (overturning, restoring)) in edges.iter_mut().zip(sums) {
                edge.0 += overturning;
                edge.1 += restoring;
            }
        }
        assert_relative_eq!(loads.force, force, max_relative = 1e-10);
        assert_relative_eq!(
            loads.moment_about_cog,
            moment,
            epsilon = 1e-6,
            max_relative = 1e-9
        );
        assert_relative_eq!(
            loads.twist_moment,
            twist,
            epsilon = 1e-6,
            max_relative = 1e-9
        );
        let computed = TippingEdge::ALL.map(|edge| loads.tip(edge));
        for (edge, (overturning, restoring)) in computed.iter().zip(edges) {
            assert_relative_eq!(edge.overturning, overturning, max_relative = 1e-9);
            assert_relative_eq!(edge.restoring, restoring, max_relative = 1e-9);
        }
    }

    #[test]
    fn resultant_depends_only_on_the_field_at_the_centre_of_gravity() {
        // Model §7: F = M·f(r_G), for the continuum and for any grid.
        let field = lively_field();
        for cargo in [paper_cargo(continuum), paper_cargo(gridded)] {
            let loads = CargoLoads::new(&cargo, &field);
            assert_relative_eq!(
                loads.force,
                field.at(&ShipPoint::new(128.0, -19.5, 35.5)) * 300.0,
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn continuum_and_grid_converge_and_agree_on_forces_at_any_grid() {
        // The grid's second moments differ from the continuum's by the factors (1 − 1/n²), so
        // the moment differences shrink as 1/n²: doubling n divides them by about 4.
        let field = lively_field();
        let exact = CargoLoads::new(&paper_cargo(continuum), &field);
        let difference = |n: u32| {
            let cargo = Cargo::new(
                MassDistribution::grid(
                    vec![block(300.0, [128.0, -19.5, 35.5], [86.0, 22.5, 4.0])],
                    GridCounts::new(n, n, n).unwrap(),
                )
                .unwrap(),
                None,
                FrictionCoefficient::new(0.3).unwrap(),
            )
            .unwrap();
            let loads = CargoLoads::new(&cargo, &field);
            assert_relative_eq!(loads.force, exact.force, max_relative = 1e-12);
            (loads.moment_about_cog - exact.moment_about_cog).norm()
                + (loads.twist_friction_capacity - exact.twist_friction_capacity).abs()
        };
        let (coarse, fine, finer) = (difference(4), difference(8), difference(16));
        assert!(
            fine < coarse / 3.0 && finer < fine / 3.0,
            "{coarse} {fine} {finer}"
        );
    }
}
