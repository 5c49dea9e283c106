//! Twist friction capacity (`docs/model.md` §5, [P14]):
//!
//! ```text
//! M_f = μ · Σ max(−F_zi, 0) · √((x_i − x_c)² + (y_i − y_c)²)
//! ```
//!
//! each point's share of the normal force acting at its horizontal distance `d` from the
//! footprint centre `c`. While no mass lifts (f_z ≤ 0 on the whole distribution, which for a
//! linear f_z is decided at the corners of its support boxes), the sum is linear in the field:
//!
//! ```text
//! Σ m·(−f_z)·d = −[f_z(c′)·D0 + J_zx·Du + J_zy·Dv + J_zz·Dζ]
//! D0 = Σ m·d,  Du = Σ m·u·d,  Dv = Σ m·v·d,  Dζ = Σ m·ζ·d,   (u, v, ζ) = r − c′
//! ```
//!
//! with `c′ = (x_c, y_c, z_b)` and the distance moments `D` computed once per cargo. For a
//! continuum box they follow from the corner-anchored closed forms
//!
//! ```text
//! A(X, Y) = ∫0^X ∫0^Y d       = [2XY·d + X³·ln((Y + d)/X) + Y³·ln((X + d)/Y)] / 6
//! B(X, Y) = ∫0^X ∫0^Y x·d     = [Y(2Y² + 5X²)·d/8 + 3X⁴·ln((Y + d)/X)/8 − Y⁴/4] / 3
//! ```
//!
//! (d = √(X² + Y²)) by inclusion–exclusion over the four corners of the part's plan.
//!
//! Where some mass lifts, mass points are summed exactly; a continuum part is integrated
//! over its height in closed form and over its plan by quadtree: cells where the clipped
//! integrand is linear use the closed forms, cells crossing a lift-off line are split down to
//! [`MAX_DEPTH`] and then use 3×3 Gauss–Legendre. The tests hold this to 1e-4 relative.

use super::distribution::{DistributionKind, MassDistribution, MassPoint, SupportBox, UniformBox};
use super::field::SpecificForceField;
use super::footprint::Footprint;
use super::{ShipPoint, ShipVector};

/// Deepest quadtree level of the lift-off integration (cells of 1/64 of the plan's side).
pub(crate) const MAX_DEPTH: u32 = 6;
/// Shallowest level at which a smooth cell may be integrated by quadrature.
const MIN_QUADRATURE_DEPTH: u32 = 3;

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

    fn corners(&self) -> [(f64, f64); 4] {
        let [u1, u2] = self.u;
        let [v1, v2] = self.v;
        [(u1, v1), (u2, v1), (u1, v2), (u2, v2)]
    }

    fn contains_origin(&self) -> bool {
        self.u[0] <= 0.0 && self.u[1] >= 0.0 && self.v[0] <= 0.0 && self.v[1] >= 0.0
    }

    fn quarters(&self) -> [PlanCell; 4] {
        let um = (self.u[0] + self.u[1]) / 2.0;
        let vm = (self.v[0] + self.v[1]) / 2.0;
        [
            PlanCell {
                u: [self.u[0], um],
                v: [self.v[0], vm],
            },
            PlanCell {
                u: [um, self.u[1]],
                v: [self.v[0], vm],
            },
            PlanCell {
                u: [self.u[0], um],
                v: [vm, self.v[1]],
            },
            PlanCell {
                u: [um, self.u[1]],
                v: [vm, self.v[1]],
            },
        ]
    }

    /// 3×3 Gauss–Legendre quadrature of `integrand` over the cell.
    fn quadrature(&self, integrand: impl Fn(f64, f64) -> f64) -> f64 {
        const NODES: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
        const WEIGHTS: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        let (uc, uh) = ((self.u[0] + self.u[1]) / 2.0, (self.u[1] - self.u[0]) / 2.0);
        let (vc, vh) = ((self.v[0] + self.v[1]) / 2.0, (self.v[1] - self.v[0]) / 2.0);
        let mut sum = 0.0;
        for (nu, wu) in NODES.iter().zip(WEIGHTS) {
            for (nv, wv) in NODES.iter().zip(WEIGHTS) {
                sum += wu * wv * integrand(uc + nu * uh, vc + nv * vh);
            }
        }
        sum * uh * vh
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

    /// The smallest f_z over a support box.
    fn minimum_over(&self, support: &SupportBox, footprint_center: ShipPoint) -> f64 {
        -support.maximum_of_linear(
            -self.at(&(support.center - footprint_center)),
            &-self.gradient,
        )
    }
}

/// A continuum box part on which some mass lifts, integrated by quadtree.
struct LiftedBox<'a> {
    vertical: &'a VerticalField,
    density_per_volume: f64,
    heights: [f64; 2],
}

impl LiftedBox<'_> {
    /// The compressive specific force `−f_z` at the bottom and top of the column at (u, v).
    fn column_ends(&self, u: f64, v: f64) -> [f64; 2] {
        self.heights
            .map(|height| -self.vertical.at(&ShipVector::new(u, v, height)))
    }

    /// `∫ max(−f_z, 0) dζ` over the column's height, in m²/s².
    fn column_integral(&self, u: f64, v: f64) -> f64 {
        let [bottom, top] = self.column_ends(u, v);
        let height = self.heights[1] - self.heights[0];
        if bottom >= 0.0 && top >= 0.0 {
            height * (bottom + top) / 2.0
        } else if bottom <= 0.0 && top <= 0.0 {
            0.0
        } else {
            // Only a triangle of the linear profile is in compression.
            let peak = bottom.max(top);
            height * peak * peak / (2.0 * (bottom - top).abs())
        }
    }

    fn integrate(&self, cell: PlanCell, depth: u32) -> f64 {
        const BOTTOM: usize = 0;
        const TOP: usize = 1;
        let ends = cell.corners().map(|(u, v)| self.column_ends(u, v));
        let all = |end: usize, test: fn(f64) -> bool| ends.iter().all(|pair| test(pair[end]));
        let compressed = |value: f64| value >= 0.0;
        let lifted = |value: f64| value <= 0.0;
        if all(BOTTOM, compressed) && all(TOP, compressed) {
            // The column integral is linear in (u, v): exact.
            let height = self.heights[1] - self.heights[0];
            let middle = (self.heights[0] + self.heights[1]) / 2.0;
            let [area, u_moment, v_moment] = cell.distance_integrals();
            let at_middle = self.vertical.at(&ShipVector::new(0.0, 0.0, middle));
            return -self.density_per_volume
                * height
                * (at_middle * area
                    + self.vertical.gradient.x * u_moment
                    + self.vertical.gradient.y * v_moment);
        }
        if all(BOTTOM, lifted) && all(TOP, lifted) {
            return 0.0;
        }
        let smooth = (all(BOTTOM, compressed) || all(BOTTOM, lifted))
            && (all(TOP, compressed) || all(TOP, lifted));
        let needs_split = !smooth || cell.contains_origin() || depth < MIN_QUADRATURE_DEPTH;
        if needs_split && depth < MAX_DEPTH {
            cell.quarters()
                .iter()
                .map(|quarter| self.integrate(*quarter, depth + 1))
                .sum()
        } else {
            self.density_per_volume
                * cell.quadrature(|u, v| self.column_integral(u, v) * u.hypot(v))
        }
    }
}

/// A portion of a distribution with its own support box: a box part, or all explicit points.
#[derive(Debug, Clone, PartialEq)]
struct Portion {
    moments: DistanceMoments,
    support: SupportBox,
}

/// How a portion stands in a field.
enum Contact {
    /// No mass of it lifts: its distance moments give the exact value.
    Compressed,
    /// All of it lifts: it carries no normal force.
    Lifted,
    /// The lift-off plane crosses it.
    Partial,
}

/// What a cargo item needs, computed once, to give its twist friction capacity in any field.
#[derive(Debug, Clone, PartialEq)]
pub struct TwistFriction {
    footprint_center: ShipPoint,
    portions: Vec<Portion>,
}

impl TwistFriction {
    /// Prepares the distance moments of `distribution` about the centre of `footprint`.
    pub fn new(distribution: &MassDistribution, footprint: &Footprint) -> Self {
        let footprint_center = footprint.center();
        let sum_over = |points: &mut dyn Iterator<Item = MassPoint>| {
            points
                .map(|point| {
                    DistanceMoments::of_point(point.mass(), point.position() - footprint_center)
                })
                .fold(DistanceMoments::default(), DistanceMoments::add)
        };
        let moments: Vec<DistanceMoments> = match distribution.kind() {
            DistributionKind::Continuum(parts) => parts
                .iter()
                .map(|part| DistanceMoments::of_continuum_box(part, footprint_center))
                .collect(),
            DistributionKind::Grid(parts, grid) => parts
                .iter()
                .map(|part| sum_over(&mut part.cell_centres(*grid)))
                .collect(),
            DistributionKind::Points(points) => vec![sum_over(&mut points.iter().copied())],
        };
        let portions = moments
            .into_iter()
            .zip(distribution.support())
            .map(|(moments, support)| Portion { moments, support })
            .collect();
        Self {
            footprint_center,
            portions,
        }
    }

    /// `Σ max(−F_zi, 0)·d_i`, the normal force weighted by its distance from the footprint
    /// centre, in kN·m; the twist friction capacity is μ times this. Exact in O(1) per portion
    /// while nothing lifts; a portion crossed by the lift-off plane costs a quadtree (continuum)
    /// or a sum over its points.
    pub fn normal_force_moment(
        &self,
        distribution: &MassDistribution,
        field: &SpecificForceField,
    ) -> f64 {
        let vertical = VerticalField::new(field, self.footprint_center);
        self.portions
            .iter()
            .enumerate()
            .map(
                |(index, portion)| match self.contact(&vertical, &portion.support) {
                    Contact::Compressed => portion.moments.compressed(&vertical),
                    Contact::Lifted => 0.0,
                    Contact::Partial => self.partially_lifted(distribution, index, &vertical),
                },
            )
            .sum()
    }

    fn contact(&self, vertical: &VerticalField, support: &SupportBox) -> Contact {
        if vertical.maximum_over(support, self.footprint_center) <= 0.0 {
            Contact::Compressed
        } else if vertical.minimum_over(support, self.footprint_center) >= 0.0 {
            Contact::Lifted
        } else {
            Contact::Partial
        }
    }

    fn partially_lifted(
        &self,
        distribution: &MassDistribution,
        index: usize,
        vertical: &VerticalField,
    ) -> f64 {
        let clipped_sum = |points: &mut dyn Iterator<Item = MassPoint>| -> f64 {
            points
                .map(|point| {
                    let offset = point.position() - self.footprint_center;
                    point.mass() * (-vertical.at(&offset)).max(0.0) * offset.x.hypot(offset.y)
                })
                .sum()
        };
        match distribution.kind() {
            DistributionKind::Continuum(parts) => self.lifted_box(&parts[index], vertical),
            DistributionKind::Grid(parts, grid) => {
                clipped_sum(&mut parts[index].cell_centres(*grid))
            }
            DistributionKind::Points(points) => clipped_sum(&mut points.iter().copied()),
        }
    }

    fn lifted_box(&self, part: &UniformBox, vertical: &VerticalField) -> f64 {
        let offset = part.center() - self.footprint_center;
        let half = part.extents() / 2.0;
        let lifted = LiftedBox {
            vertical,
            density_per_volume: part.mass() / part.extents().product(),
            heights: [offset.z - half.z, offset.z + half.z],
        };
        let plan = PlanCell {
            u: [offset.x - half.x, offset.x + half.x],
            v: [offset.y - half.y, offset.y + half.y],
        };
        lifted.integrate(plan, 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::distribution::tests::block;
    use crate::engine::quantities::GridCounts;
    use crate::engine::{ShipMatrix, ShipVector};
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
        // 300 t on its own 86 × 22.5 m footprint at f_z = −9.81: Σ N·d = 300·9.81·r̄.
        let part = block(300.0, [0.0, 0.0, 2.0], [86.0, 22.5, 4.0]);
        let footprint = Footprint::bottom_of(&part);
        let distribution = MassDistribution::continuum(vec![part]).unwrap();
        let twist = TwistFriction::new(&distribution, &footprint);
        let field = uniform_field(ShipVector::new(0.0, 0.0, -9.81), ShipMatrix::zeros());
        let mean = mean_distance(86.0, 22.5);
        assert_relative_eq!(
            twist.normal_force_moment(&distribution, &field),
            300.0 * 9.81 * mean,
            max_relative = 1e-12
        );
    }

    /// Exact sum over a fine grid (one layer: the fields of these tests do not vary with height
    /// in the lifted part), the reference for lifted continuum parts.
    fn fine_grid_reference(
        part: &UniformBox,
        footprint: &Footprint,
        field: &SpecificForceField,
    ) -> f64 {
        let distribution =
            MassDistribution::grid(vec![part.clone()], GridCounts::new(1000, 1000, 1).unwrap())
                .unwrap();
        TwistFriction::new(&distribution, footprint).normal_force_moment(&distribution, field)
    }

    #[test]
    fn partial_lift_off_in_plan_converges_to_the_fine_grid() {
        // f_z = −9.81 + 1.2·(y − y_c) + 0.05·(x − x_c): f_z = 0 on the line
        // y = (9.81 − 0.05·x)/1.2, i.e. y = 8.175 at x = 0, inside the 22.5 m breadth, so a
        // strip along the port edge lifts.
        let part = block(300.0, [0.0, 0.0, 2.0], [86.0, 22.5, 4.0]);
        let footprint = Footprint::bottom_of(&part);
        let mut gradient = ShipMatrix::zeros();
        gradient[(2, 1)] = 1.2;
        gradient[(2, 0)] = 0.05;
        let field = uniform_field(ShipVector::new(0.0, 0.0, -9.81), gradient);
        let distribution = MassDistribution::continuum(vec![part.clone()]).unwrap();
        let continuum = TwistFriction::new(&distribution, &footprint)
            .normal_force_moment(&distribution, &field);
        let reference = fine_grid_reference(&part, &footprint, &field);
        assert_relative_eq!(continuum, reference, max_relative = 1e-4);
        // And it is less than the unclipped (linear) value, which counts the lifted strip as
        // negative normal force.
        let linear = TwistFriction::new(&distribution, &footprint).portions[0]
            .moments
            .compressed(&VerticalField::new(&field, footprint.center()));
        assert!(continuum > linear);
    }

    #[test]
    fn lift_off_over_the_height_has_a_closed_form_check() {
        // f_z = −2 + 1·ζ on a 4 m high box: the lower half (ζ < 2) is in compression with
        // ∫0^2 (2 − ζ) dζ = 2 per unit density, the upper half lifts. The column integral is
        // the same everywhere in plan, so Σ N·d = ρ·2·∫∫ d = (M/(L·B·H))·2·r̄·L·B = M·r̄/2.
        let part = block(300.0, [0.0, 0.0, 2.0], [86.0, 22.5, 4.0]);
        let footprint = Footprint::bottom_of(&part);
        let mut gradient = ShipMatrix::zeros();
        gradient[(2, 2)] = 1.0;
        let field = uniform_field(ShipVector::new(0.0, 0.0, -2.0), gradient);
        let distribution = MassDistribution::continuum(vec![part]).unwrap();
        let value = TwistFriction::new(&distribution, &footprint)
            .normal_force_moment(&distribution, &field);
        assert_relative_eq!(
            value,
            300.0 * mean_distance(86.0, 22.5) / 2.0,
            max_relative = 1e-4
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
            assert_eq!(twist.normal_force_moment(&distribution, &field), 0.0);
        }
    }
}
