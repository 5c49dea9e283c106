//! Twist friction capacity (`docs/model.md` §5, §7.2–7.3): μ times the normal force weighted by its
//! distance from the twist axis, the vertical through the footprint centre `c`. Friction acts
//! only where the cargo touches the deck, so which normal force counts depends on the contact:
//!
//! - **Mass points** [P14], where the footprint is the cargo's whole bottom face (a box on its
//!   own bottom, or a composite whose lowest parts fill the footprint and whose parts all stand
//!   within it) and no mass lifts (f_z ≤ 0 on the whole distribution, decided at the corners of
//!   its support boxes): each point presses on the deck right under it, so
//!
//!   ```text
//!   M_f = μ · Σ max(−F_zi, 0) · √((x_i − x_c)² + (y_i − y_c)²)
//!   ```
//!
//!   and, linear in the field while nothing lifts,
//!
//!   ```text
//!   Σ m·(−f_z)·d = −[f_z(c′)·D0 + J_zx·Du + J_zy·Dv + J_zz·Dζ]
//!   D0 = Σ m·d,  Du = Σ m·u·d,  Dv = Σ m·v·d,  Dζ = Σ m·ζ·d,   (u, v, ζ) = r − c′
//!   ```
//!
//!   with `c′ = (x_c, y_c, z_b)` and the distance moments `D` computed once per cargo. For a
//!   continuum box they follow from the corner-anchored closed forms
//!
//!   ```text
//!   A(X, Y) = ∫0^X ∫0^Y d       = [2XY·d + X³·ln((Y + d)/X) + Y³·ln((X + d)/Y)] / 6
//!   B(X, Y) = ∫0^X ∫0^Y x·d     = [Y(2Y² + 5X²)·d/8 + 3X⁴·ln((Y + d)/X)/8 − Y⁴/4] / 3
//!   ```
//!
//!   (d = √(X² + Y²)) by inclusion–exclusion over the four corners of the part's plan.
//! - **Contact pressure** otherwise (a footprint smaller than or different from the plan, an
//!   explicit points geometry, a composite on skids or legs, any mass lifting): `N` spread over
//!   the footprint as the linear no-tension pressure that balances it and its moments
//!   ([`crate::direct::contact_pressure`]), `M_f = μ·∫ p·r dA`. With no normal force there is no
//!   friction.
//!
//! Either way `M_f ≤ μ·N·d_max`, `d_max` the largest distance from `c` to a footprint point.

use crate::cargo::distribution::{
    DistributionKind, MassDistribution, MassPoint, SupportBox, UniformBox,
};
use crate::cargo::footprint::Footprint;
use crate::direct::contact_pressure::ContactRectangle;
use crate::field::SpecificForceField;
use crate::{ShipPoint, ShipVector};

/// `∫0^X ∫0^Y √(x² + y²) dy dx` for X, Y ≥ 0, in m³.
fn corner_distance_integral(x: f64, y: f64) -> f64 {
    if x <= 0.0 || y <= 0.0 {
        return 0.0;
    }
    let d = x.hypot(y);
    (2.0 * x * y * d + x.powi(3) * ((y + d) / x).ln() + y.powi(3) * ((x + d) / y).ln()) / 6.0
}

/// `∫0^X ∫0^Y x·√(x² + y²) dy dx` for X, Y ≥ 0, in m⁴.
fn corner_lever_distance_integral(x: f64, y: f64) -> f64 {
    if x <= 0.0 || y <= 0.0 {
        return 0.0;
    }
    let d = x.hypot(y);
    (y * (2.0 * y * y + 5.0 * x * x) * d / 8.0 + 3.0 * x.powi(4) * ((y + d) / x).ln() / 8.0
        - y.powi(4) / 4.0)
        / 3.0
}

/// An axis-aligned rectangle in plan, in coordinates `(u, v)` relative to the footprint centre.
#[derive(Debug, Clone, Copy)]
struct PlanCell {
    u: [f64; 2],
    v: [f64; 2],
}

impl PlanCell {
    /// `[∫∫ d, ∫∫ u·d, ∫∫ v·d]` over the cell, exact.
    fn distance_integrals(&self) -> [f64; 3] {
        // ∫0^u∫0^v of an integrand even in both is sgn(u)·sgn(v)·(its value on |u|, |v|);
        // of u·d (odd in u) it is sgn(v)·(its value on |u|, |v|).
        let anchored = |u: f64, v: f64| {
            let (su, sv) = (u.signum(), v.signum());
            let (au, av) = (u.abs(), v.abs());
            [
                su * sv * corner_distance_integral(au, av),
                sv * corner_lever_distance_integral(au, av),
                su * corner_lever_distance_integral(av, au),
            ]
        };
        let [u1, u2] = self.u;
        let [v1, v2] = self.v;
        let corners = [
            (anchored(u2, v2), 1.0),
            (anchored(u1, v2), -1.0),
            (anchored(u2, v1), -1.0),
            (anchored(u1, v1), 1.0),
        ];
        let mut total = [0.0; 3];
        for (values, sign) in corners {
            for (sum, value) in total.iter_mut().zip(values) {
                *sum += sign * value;
            }
        }
        total
    }
}

/// The distance moments `D0, Du, Dv, Dζ` of a mass about the footprint centre `c′`,
/// in t·m, t·m², t·m², t·m².
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct DistanceMoments {
    mass_distance: f64,
    u_distance: f64,
    v_distance: f64,
    height_distance: f64,
}

impl DistanceMoments {
    fn of_point(mass: f64, offset: ShipVector) -> Self {
        let distance = offset.x.hypot(offset.y);
        let mass_distance = mass * distance;
        Self {
            mass_distance,
            u_distance: mass_distance * offset.x,
            v_distance: mass_distance * offset.y,
            height_distance: mass_distance * offset.z,
        }
    }

    fn of_continuum_box(part: &UniformBox, footprint_center: ShipPoint) -> Self {
        let offset = part.center() - footprint_center;
        let extents = part.extents();
        let plan = PlanCell {
            u: [offset.x - extents.x / 2.0, offset.x + extents.x / 2.0],
            v: [offset.y - extents.y / 2.0, offset.y + extents.y / 2.0],
        };
        let density_per_area = part.mass() / (extents.x * extents.y);
        let [area, u_moment, v_moment] = plan.distance_integrals();
        let mass_distance = density_per_area * area;
        Self {
            mass_distance,
            u_distance: density_per_area * u_moment,
            v_distance: density_per_area * v_moment,
            // A uniform column's mean height is its centre's.
            height_distance: mass_distance * offset.z,
        }
    }

    fn add(self, other: Self) -> Self {
        Self {
            mass_distance: self.mass_distance + other.mass_distance,
            u_distance: self.u_distance + other.u_distance,
            v_distance: self.v_distance + other.v_distance,
            height_distance: self.height_distance + other.height_distance,
        }
    }

    /// `Σ m·(−f_z)·d` for a field with no lift-off on this mass, in kN·m.
    fn compressed(&self, vertical: &VerticalField) -> f64 {
        -(vertical.at_center * self.mass_distance
            + vertical.gradient.x * self.u_distance
            + vertical.gradient.y * self.v_distance
            + vertical.gradient.z * self.height_distance)
    }
}

/// The vertical specific force `f_z = at_center + gradient·(r − c′)`, in m/s².
struct VerticalField {
    at_center: f64,
    gradient: ShipVector,
}

impl VerticalField {
    fn new(field: &SpecificForceField, footprint_center: ShipPoint) -> Self {
        Self {
            at_center: field.at(&footprint_center).z,
            gradient: field.gradient().row(2).transpose(),
        }
    }

    fn at(&self, offset: &ShipVector) -> f64 {
        self.at_center + self.gradient.dot(offset)
    }

    /// The largest f_z over a support box.
    fn maximum_over(&self, support: &SupportBox, footprint_center: ShipPoint) -> f64 {
        support.maximum_of_linear(
            self.at(&(support.center - footprint_center)),
            &self.gradient,
        )
    }
}

/// A portion of a distribution with its own support box: a box part, or all explicit points.
#[derive(Debug, Clone, PartialEq)]
struct Portion {
    moments: DistanceMoments,
    support: SupportBox,
}

/// Which normal force the twist friction capacity was integrated from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TwistFrictionBasis {
    /// Each mass point's own normal force at its distance [P14].
    MassPoints,
    /// The no-tension contact pressure over the footprint.
    ContactPressure,
}

/// What a cargo item needs, computed once, to give its twist friction capacity in any field.
#[derive(Debug, Clone, PartialEq)]
pub struct TwistFriction {
    footprint_center: ShipPoint,
    contact: ContactRectangle,
    /// The distance moments of each portion, when the footprint is the whole bottom face.
    mass_points: Option<Vec<Portion>>,
}

impl TwistFriction {
    /// Prepares the twist friction of `distribution` on `footprint`.
    pub fn new(distribution: &MassDistribution, footprint: &Footprint) -> Self {
        let center = footprint.center();
        let sum_over = |points: &mut dyn Iterator<Item = MassPoint>| {
            points
                .map(|point| DistanceMoments::of_point(point.mass(), point.position() - center))
                .fold(DistanceMoments::default(), DistanceMoments::add)
        };
        let moments: Option<Vec<DistanceMoments>> = match distribution.kind() {
            // Explicit points have no bottom face.
            DistributionKind::Points(_) => None,
            _ if !footprint.is_whole_bottom_face_of(distribution.parts()) => None,
            DistributionKind::Continuum(parts) => Some(
                parts
                    .iter()
                    .map(|part| DistanceMoments::of_continuum_box(part, center))
                    .collect(),
            ),
            DistributionKind::Grid(parts, grid) => Some(
                parts
                    .iter()
                    .map(|part| sum_over(&mut part.cell_centres(*grid)))
                    .collect(),
            ),
        };
        let mass_points = moments.map(|moments| {
            moments
                .into_iter()
                .zip(distribution.support())
                .map(|(moments, support)| Portion { moments, support })
                .collect()
        });
        Self {
            footprint_center: center,
            contact: ContactRectangle::new(footprint.length(), footprint.breadth()),
            mass_points,
        }
    }

    /// The normal force weighted by its distance from the footprint centre, in kN·m (the twist
    /// friction capacity is μ times it), and the basis it was taken on. `normal_force` (kN)
    /// is N and `center_of_pressure` (m, from the footprint centre along x and y) where the
    /// deck's reaction must act to balance the loads; both come from the tipping statics.
    pub fn normal_force_moment(
        &self,
        field: &SpecificForceField,
        normal_force: f64,
        center_of_pressure: (f64, f64),
    ) -> (f64, TwistFrictionBasis) {
        if let Some(portions) = &self.mass_points {
            let center = self.footprint_center;
            let vertical = VerticalField::new(field, center);
            let pressed = portions
                .iter()
                .all(|portion| vertical.maximum_over(&portion.support, center) <= 0.0);
            if pressed {
                let sum = portions
                    .iter()
                    .map(|portion| portion.moments.compressed(&vertical))
                    .sum();
                return (sum, TwistFrictionBasis::MassPoints);
            }
        }
        (
            self.contact
                .distance_moment(normal_force, center_of_pressure),
            TwistFrictionBasis::ContactPressure,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::block;
    use crate::quantities::GridCounts;
    use crate::{ShipMatrix, ShipVector};
    use approx::assert_relative_eq;

    /// Model §5: mean distance from its centre of an a × b rectangle,
    /// r̄ = [2pqd + p³ ln((q+d)/p) + q³ ln((p+d)/q)]·2/(3ab), p = a/2, q = b/2, d = √(p²+q²).
    fn mean_distance(a: f64, b: f64) -> f64 {
        let (p, q) = (a / 2.0, b / 2.0);
        let d = p.hypot(q);
        (2.0 * p * q * d + p.powi(3) * ((q + d) / p).ln() + q.powi(3) * ((p + d) / q).ln()) * 2.0
            / (3.0 * a * b)
    }

    /// Midpoint-rule reference for ∫∫ g over [u1,u2]×[v1,v2] with n×n cells.
    fn midpoint(cell: PlanCell, n: usize, g: impl Fn(f64, f64) -> f64) -> f64 {
        let du = (cell.u[1] - cell.u[0]) / n as f64;
        let dv = (cell.v[1] - cell.v[0]) / n as f64;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let u = cell.u[0] + (i as f64 + 0.5) * du;
                let v = cell.v[0] + (j as f64 + 0.5) * dv;
                sum += g(u, v);
            }
        }
        sum * du * dv
    }

    #[test]
    fn corner_integrals_match_their_defining_integrals() {
        // A(3, 2) and B(3, 2) against a 2000×2000 midpoint sum of the integrands.
        let cell = PlanCell {
            u: [0.0, 3.0],
            v: [0.0, 2.0],
        };
        let a = midpoint(cell, 2000, |u, v| u.hypot(v));
        let b = midpoint(cell, 2000, |u, v| u * u.hypot(v));
        assert_relative_eq!(corner_distance_integral(3.0, 2.0), a, max_relative = 1e-6);
        assert_relative_eq!(
            corner_lever_distance_integral(3.0, 2.0),
            b,
            max_relative = 1e-6
        );
    }

    #[test]
    fn centred_rectangle_mean_distance_is_the_closed_form_of_the_model() {
        // Model §5: r̄ = [2pqd + p³ ln((q+d)/p) + q³ ln((p+d)/q)]·2/(3ab), p = a/2, q = b/2.
        // For a = 86, b = 22.5: p = 43, q = 11.25, d = 44.4473.
        let (a, b) = (86.0_f64, 22.5_f64);
        let mean = mean_distance(a, b);
        let cell = PlanCell {
            u: [-a / 2.0, a / 2.0],
            v: [-b / 2.0, b / 2.0],
        };
        let [area, u_moment, v_moment] = cell.distance_integrals();
        assert_relative_eq!(area / (a * b), mean, max_relative = 1e-13);
        // By symmetry the first moments vanish.
        assert!(u_moment.abs() < 1e-9 && v_moment.abs() < 1e-9);
        // By hand: d = 44.44730, 2pqd = 43 002.763, p³·ln((q+d)/p) = 79 507·0.2587316 = 20 570.970,
        // q³·ln((p+d)/q) = 1 423.828·2.0506682 = 2 919.799; sum·2/(3·86·22.5) = 22.90906 m.
        assert_relative_eq!(mean, 22.90906, epsilon = 1e-5);
    }

    #[test]
    fn off_centre_rectangles_by_inclusion_exclusion() {
        // A rectangle that straddles one axis and one that lies beside both.
        for cell in [
            PlanCell {
                u: [-1.0, 4.0],
                v: [0.5, 2.5],
            },
            PlanCell {
                u: [-6.0, -2.0],
                v: [-3.0, 1.0],
            },
        ] {
            let [area, u_moment, v_moment] = cell.distance_integrals();
            assert_relative_eq!(
                area,
                midpoint(cell, 2000, |u, v| u.hypot(v)),
                max_relative = 1e-6
            );
            assert_relative_eq!(
                u_moment,
                midpoint(cell, 2000, |u, v| u * u.hypot(v)),
                max_relative = 1e-6
            );
            assert_relative_eq!(
                v_moment,
                midpoint(cell, 2000, |u, v| v * u.hypot(v)),
                max_relative = 1e-6
            );
        }
    }

    fn uniform_field(f: ShipVector, gradient: ShipMatrix) -> SpecificForceField {
        SpecificForceField::new(ShipPoint::origin(), ShipVector::zeros(), f, gradient)
    }

    #[test]
    fn uniform_weight_on_a_centred_box_acts_at_the_mean_distance() {
        // 300 t on its own 86 × 22.5 m footprint at f_z = −9.81: Σ N·d = 300·9.81·r̄, by the
        // mass points (the footprint is the whole bottom face and nothing lifts).
        let part = block(300.0, [0.0, 0.0, 2.0], [86.0, 22.5, 4.0]);
        let footprint = Footprint::bottom_of(&part);
        let distribution = MassDistribution::continuum(vec![part]).unwrap();
        let twist = TwistFriction::new(&distribution, &footprint);
        let field = uniform_field(ShipVector::new(0.0, 0.0, -9.81), ShipMatrix::zeros());
        let (moment, basis) = twist.normal_force_moment(&field, 2943.0, (0.0, 0.0));
        assert_eq!(basis, TwistFrictionBasis::MassPoints);
        assert_relative_eq!(
            moment,
            300.0 * 9.81 * mean_distance(86.0, 22.5),
            max_relative = 1e-12
        );
    }

    #[test]
    fn lifting_mass_or_a_partial_contact_switches_to_the_contact_pressure() {
        // The same box with f_z = −9.81 + 5·(y − y_c): at the port edge (y = 11.25) f_z > 0,
        // so mass lifts and the contact pressure is used, whatever N and e the statics give.
        let part = block(300.0, [0.0, 0.0, 2.0], [86.0, 22.5, 4.0]);
        let footprint = Footprint::bottom_of(&part);
        let distribution = MassDistribution::continuum(vec![part.clone()]).unwrap();
        let mut gradient = ShipMatrix::zeros();
        gradient[(2, 1)] = 5.0;
        let field = uniform_field(ShipVector::new(0.0, 0.0, -9.81), gradient);
        let twist = TwistFriction::new(&distribution, &footprint);
        let (moment, basis) = twist.normal_force_moment(&field, 2943.0, (0.0, 0.0));
        assert_eq!(basis, TwistFrictionBasis::ContactPressure);
        // With e = 0, full contact: N·r̄.
        assert_relative_eq!(
            moment,
            2943.0 * mean_distance(86.0, 22.5),
            max_relative = 1e-12
        );
        // A footprint smaller than the bottom face never uses the mass points, even at rest.
        let dimension = |value| crate::quantities::Dimension::new(value).unwrap();
        let pad = Footprint::new(
            ShipPoint::new(0.0, 0.0, 0.0),
            dimension(2.0),
            dimension(2.0),
        );
        let at_rest = uniform_field(ShipVector::new(0.0, 0.0, -9.81), ShipMatrix::zeros());
        let (moment, basis) = TwistFriction::new(&distribution, &pad).normal_force_moment(
            &at_rest,
            2943.0,
            (0.0, 0.0),
        );
        assert_eq!(basis, TwistFrictionBasis::ContactPressure);
        assert_relative_eq!(
            moment,
            2943.0 * mean_distance(2.0, 2.0),
            max_relative = 1e-12
        );
    }

    #[test]
    fn fully_lifted_cargo_has_no_twist_friction() {
        let part = block(10.0, [0.0, 0.0, 1.0], [2.0, 2.0, 2.0]);
        let footprint = Footprint::bottom_of(&part);
        let field = uniform_field(ShipVector::new(0.0, 0.0, 3.0), ShipMatrix::zeros());
        for distribution in [
            MassDistribution::continuum(vec![part.clone()]).unwrap(),
            MassDistribution::grid(vec![part.clone()], GridCounts::new(4, 4, 4).unwrap()).unwrap(),
        ] {
            let twist = TwistFriction::new(&distribution, &footprint);
            assert_eq!(
                twist.normal_force_moment(&field, 0.0, (0.0, 0.0)),
                (0.0, TwistFrictionBasis::ContactPressure)
            );
        }
    }
}
