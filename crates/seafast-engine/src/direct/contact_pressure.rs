//! The contact pressure under a footprint (`docs/model.md` §5): the linear, no-tension pressure
//! `p(u, v) = max(0, a + b·u + c·v)` on the footprint rectangle that carries the normal force
//! `N` with its centre of pressure at `e = (e_u, e_v)`, in coordinates `(u, v)` from the
//! footprint centre. It is the statics of the tipping checks spread over the contact area, and
//! with partial uplift the classic eccentric-footing solution.
//!
//! - **Full contact** where `|e_u|/L + |e_v|/B ≤ 1/6` (the kern):
//!   `p = N/(L·B)·(1 + 12·e_u·u/L² + 12·e_v·v/B²)`.
//! - **Partial contact** otherwise: `(a, b, c)` minimises the convex
//!   `Φ = ½∫ max(0, a + b·u + c·v)² dA − N·(a + b·e_u + c·e_v)`, whose gradient is the
//!   unbalance of force and moments and whose Hessian is the area-moment matrix of the contact
//!   polygon (the boundary terms vanish where p = 0). Newton's step is "the linear pressure over
//!   the present contact polygon that balances the loads", damped to keep Φ decreasing; each
//!   polygon is the rectangle clipped by the line p = 0, so every integral is exact.
//! - **Line or point contact** where `e` lies on the rectangle's boundary, or beyond it (the
//!   item tips; `e` is then taken at the nearest boundary point): the limit of the above, a
//!   linear line load along that edge (the one-dimensional kern rule, `|e|` ≤ a sixth of the
//!   edge), or all of `N` at a corner.
//!
//! The twist friction capacity needs `∫ p·r dA` (`r = √(u² + v²)`), integrated over the
//! contact polygon in [`super::contact_polygon`]. Over a polygon it is the sum, over the triangles that fan from the footprint centre to each edge, of a closed form:
//! for an edge on the line at distance `h` from the centre, with unit normal `n̂` and tangent
//! `t̂`, at tangential coordinate `τ` and `ρ = √(h² + τ²)`,
//!
//! ```text
//! G(τ) = a/6·(h·ρ·τ + h³·asinh(τ/h)) + b′/8·(h²·ρ·τ + h⁴·asinh(τ/h)) + c′·h·ρ³/12,
//! b′ = (b, c)·n̂,  c′ = (b, c)·t̂
//! ```
//!
//! (polar coordinates about the centre: `∫ sec³ψ dψ` and `∫ sin ψ·sec⁴ψ dψ`).

use super::contact_polygon::{ConvexPolygon, Frame, PlanPoint};
use nalgebra::Vector3;

/// How close to the footprint's boundary, as a fraction of its half extents, a centre of
/// pressure is taken to lie on it. Nearer than this the contact polygon is a sliver whose
/// area-moment matrix cannot be inverted to working precision; the line-contact limit differs
/// from it by this fraction.
const BOUNDARY_FRACTION: f64 = 1e-6;

/// The force and moment unbalance, relative to N, at which the partial-contact solution
/// stops.
const UNBALANCE_TOLERANCE: f64 = 1e-12;

/// Most Newton steps of the partial-contact solution. From the full-contact start the contact
/// shrinks by a factor of about 2.4 a step, so a centre of pressure within 2e-6 of a corner
/// takes about 50 (tested); most take fewer than 20, and none of 80 000 random ones took more
/// than 60.
const MAX_STEPS: usize = 100;

/// The linear, no-tension contact pressure under a footprint.
#[derive(Debug, Clone, PartialEq)]
pub enum ContactPressure {
    /// `p = a + b·u + c·v` (kN/m², kN/m³, kN/m³) over `contact`, zero elsewhere.
    Area {
        /// `(a, b, c)`.
        plane: Vector3<f64>,
        /// Where p > 0: the footprint, or its part on one side of the line p = 0.
        contact: ConvexPolygon,
    },
    /// A line or point load along an edge: the limit on the footprint's boundary.
    Line(LineLoad),
}

/// A line load along an edge at signed perpendicular distance `offset` (m) from the centre,
/// `q = q0 + q1·s` (kN/m, kN/m²) for `s` from `along[0]` to `along[1]`, the coordinate along
/// the edge; a point load is a line of zero length.
#[derive(Debug, Clone, PartialEq)]
pub struct LineLoad {
    /// Whether the edge runs along u (a port or starboard edge) rather than along v.
    along_u: bool,
    /// Signed perpendicular distance of the edge from the footprint centre, in m.
    offset: f64,
    /// The loaded stretch of the edge, in m along it.
    along: [f64; 2],
    /// `(q0, q1)`; for a point load, `q0` is the force in kN.
    load: [f64; 2],
}

impl LineLoad {
    /// `[∫q, ∫q·u, ∫q·v]`, in kN and kN·m.
    fn resultant(&self) -> Vector3<f64> {
        let [q0, q1] = self.load;
        let [s0, s1] = self.along;
        let (force, moment) = if s0 == s1 {
            (q0, q0 * s0)
        } else {
            let span = |f: fn(f64) -> f64| f(s1) - f(s0);
            (
                q0 * span(|s| s) + q1 * span(|s| s * s / 2.0),
                q0 * span(|s| s * s / 2.0) + q1 * span(|s| s.powi(3) / 3.0),
            )
        };
        if self.along_u {
            Vector3::new(force, moment, force * self.offset)
        } else {
            Vector3::new(force, force * self.offset, moment)
        }
    }

    /// `∫ q·ρ ds`, in kN·m.
    fn distance_moment(&self) -> f64 {
        let [q0, q1] = self.load;
        let [s0, s1] = self.along;
        let h = self.offset.abs();
        if s0 == s1 {
            return q0 * s0.hypot(h);
        }
        // ∫ ρ ds = (s·ρ + h²·asinh(s/h))/2,  ∫ s·ρ ds = ρ³/3,  ρ = √(s² + h²), each taken as a
        // difference over [s0, s1] written without subtracting close numbers: a short, steep
        // load far from the centre (a triangle microns wide at the end of a 45 m edge) has
        // q0, q1 ~ 10⁸ and ρ³ ~ 10⁴, whose antiderivatives cancel to all but a few digits.
        let (rho0, rho1) = (s0.hypot(h), s1.hypot(h));
        let span = s1 - s0;
        // ρ1 − ρ0 = (s1² − s0²)/(ρ1 + ρ0).
        let rho_step = span * (s1 + s0) / (rho1 + rho0);
        let asinh_step = if h > 0.0 {
            asinh_difference(s1 / h, s0 / h)
        } else {
            0.0
        };
        // s1·ρ1 − s0·ρ0 = span·ρ1 + s0·(ρ1 − ρ0).
        let distance = (span * rho1 + s0 * rho_step + h * h * asinh_step) / 2.0;
        // ρ1³ − ρ0³ = (ρ1 − ρ0)·(ρ1² + ρ1·ρ0 + ρ0²).
        let first_moment = rho_step * (rho1 * rho1 + rho1 * rho0 + rho0 * rho0) / 3.0;
        q0 * distance + q1 * first_moment
    }
}

/// `asinh(a) − asinh(b)`, accurate when `a` and `b` are close: it is `asinh(a·√(1 + b²) −
/// b·√(1 + a²))` (`sinh(x − y) = sinh x·cosh y − cosh x·sinh y`), and for `a`, `b` of one sign
/// that argument is `(a² − b²)/(a·√(1 + b²) + b·√(1 + a²))`.
fn asinh_difference(a: f64, b: f64) -> f64 {
    let (root_a, root_b) = (a.hypot(1.0), b.hypot(1.0));
    let argument = if a * b > 0.0 {
        (a - b) * (a + b) / (a * root_b + b * root_a)
    } else {
        a * root_b - b * root_a
    };
    argument.asinh()
}

impl ContactPressure {
    /// The pressure on a `length × breadth` rectangle (m) centred on the origin that carries
    /// `normal_force` (kN) with its centre of pressure at `center_of_pressure` (m, from the
    /// rectangle's centre); `None` without a positive normal force.
    pub fn balancing(
        length: f64,
        breadth: f64,
        normal_force: f64,
        center_of_pressure: (f64, f64),
    ) -> Option<Self> {
        if normal_force <= 0.0 {
            return None;
        }
        let half = PlanPoint::new(length / 2.0, breadth / 2.0);
        let inner = half * (1.0 - BOUNDARY_FRACTION);
        let e = PlanPoint::new(center_of_pressure.0, center_of_pressure.1);
        let clamped = PlanPoint::new(e.x.clamp(-half.x, half.x), e.y.clamp(-half.y, half.y));
        if clamped.x.abs() > inner.x || clamped.y.abs() > inner.y {
            return Some(Self::on_boundary(half, normal_force, clamped));
        }
        let rectangle = ConvexPolygon::rectangle(half);
        let area = length * breadth;
        let full = Vector3::new(
            normal_force / area,
            12.0 * normal_force * clamped.x / (area * length * length),
            12.0 * normal_force * clamped.y / (area * breadth * breadth),
        );
        if within_kern(length, breadth, (clamped.x, clamped.y)) {
            return Some(Self::Area {
                plane: full,
                contact: rectangle,
            });
        }
        let balance = Vector3::new(1.0, clamped.x, clamped.y) * normal_force;
        let (plane, contact) = partial_contact(&rectangle, full, &balance);
        Some(Self::Area { plane, contact })
    }

    /// The line or point contact of a centre of pressure on the boundary.
    fn on_boundary(half: PlanPoint, normal_force: f64, e: PlanPoint) -> Self {
        let at_x_edge = e.x.abs() >= half.x * (1.0 - BOUNDARY_FRACTION);
        let at_y_edge = e.y.abs() >= half.y * (1.0 - BOUNDARY_FRACTION);
        if at_x_edge && at_y_edge {
            return Self::Line(LineLoad {
                along_u: true,
                offset: e.y.signum() * half.y,
                along: [e.x.signum() * half.x; 2],
                load: [normal_force, 0.0],
            });
        }
        // Along the edge the centre of pressure lies on: its position and half length, and
        // the edge's distance from the centre.
        let (position, half_edge, offset) = if at_y_edge {
            (e.x, half.x, e.y.signum() * half.y)
        } else {
            (e.y, half.y, e.x.signum() * half.x)
        };
        let along_u = at_y_edge;
        let edge = 2.0 * half_edge;
        if position.abs() <= edge / 6.0 {
            Self::Line(LineLoad {
                along_u,
                offset,
                along: [-half_edge, half_edge],
                load: [
                    normal_force / edge,
                    12.0 * normal_force * position / edge.powi(3),
                ],
            })
        } else {
            // A triangle from the near end over w = 3·(half − |e|): peak 2N/w.
            let end = position.signum() * half_edge;
            let width = 3.0 * (half_edge - position.abs());
            let slope = 2.0 * normal_force / (width * width) * position.signum();
            let start = end - position.signum() * width;
            Self::Line(LineLoad {
                along_u,
                offset,
                along: if start < end {
                    [start, end]
                } else {
                    [end, start]
                },
                load: [-slope * start, slope],
            })
        }
    }

    /// `[∫p, ∫p·u, ∫p·v]`: the normal force (kN) and its moments about the centre's axes
    /// (kN·m).
    pub fn resultant(&self) -> Vector3<f64> {
        match self {
            Self::Area { plane, contact } => {
                // In a frame on the contact, then back: see [`Frame`].
                let frame = Frame::around(contact);
                frame
                    .balance_to_global(&(frame.area_moments(contact) * frame.plane_to_local(plane)))
            }
            Self::Line(line) => line.resultant(),
        }
    }

    /// `∫ p·r dA`: the normal force weighted by its distance from the footprint centre, in
    /// kN·m; μ times it is the twist friction capacity.
    pub fn distance_moment(&self) -> f64 {
        match self {
            Self::Area { plane, contact } => contact.distance_moment(plane),
            Self::Line(line) => line.distance_moment(),
        }
    }
}

/// Whether a centre of pressure `e` (m from the centre) lies in the kern of a `length × breadth`
/// rectangle, `|e_u|/L + |e_v|/B ≤ 1/6`, where the whole rectangle stays in contact.
fn within_kern(length: f64, breadth: f64, e: (f64, f64)) -> bool {
    e.0.abs() / length + e.1.abs() / breadth <= 1.0 / 6.0
}

/// A footprint rectangle ready to carry normal forces: its extents and its mean distance `r̄`
/// from its centre, computed once, so that full contact costs one product.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactRectangle {
    length: f64,
    breadth: f64,
    mean_distance: f64,
}

impl ContactRectangle {
    /// A `length × breadth` rectangle (m).
    pub fn new(length: f64, breadth: f64) -> Self {
        let rectangle = ConvexPolygon::rectangle(PlanPoint::new(length / 2.0, breadth / 2.0));
        let area_distance = rectangle.distance_moment_by_fan(&Vector3::new(1.0, 0.0, 0.0));
        Self {
            length,
            breadth,
            mean_distance: area_distance / (length * breadth),
        }
    }

    /// `∫ p·r dA` (kN·m) of the no-tension pressure that carries `normal_force` (kN) at
    /// `center_of_pressure` (m from the centre): `N·r̄` inside the kern (the linear terms
    /// integrate to zero against the even `r`), else [`ContactPressure::balancing`]; 0 without
    /// a normal force.
    pub fn distance_moment(&self, normal_force: f64, center_of_pressure: (f64, f64)) -> f64 {
        if normal_force <= 0.0 {
            0.0
        } else if within_kern(self.length, self.breadth, center_of_pressure) {
            normal_force * self.mean_distance
        } else {
            ContactPressure::balancing(self.length, self.breadth, normal_force, center_of_pressure)
                .map_or(0.0, |pressure| pressure.distance_moment())
        }
    }
}

/// Newton's method on Φ from the full-contact plane `start`: the plane and its contact polygon.
/// `balance` is `N·(1, e_u, e_v)`.
fn partial_contact(
    rectangle: &ConvexPolygon,
    start: Vector3<f64>,
    balance: &Vector3<f64>,
) -> (Vector3<f64>, ConvexPolygon) {
    let mut plane = start;
    let mut contact = rectangle.clipped(&plane);
    for _ in 0..MAX_STEPS {
        // Moments about a far origin lose their digits when the contact shrinks toward an edge
        // or a corner, so each step works in a frame fitted to the contact.
        let frame = Frame::around(&contact);
        let local_balance = frame.balance_to_local(balance);
        let evaluate = |plane: &Vector3<f64>| {
            let local = frame.plane_to_local(plane);
            let moments = frame.area_moments(&rectangle.clipped(plane));
            let potential = 0.5 * local.dot(&(moments * local)) - local.dot(&local_balance);
            (potential, (moments * local - local_balance).norm())
        };
        let (value, unbalance) = evaluate(&plane);
        if unbalance <= UNBALANCE_TOLERANCE * balance.x {
            break;
        }
        let Some(target) = frame
            .area_moments(&contact)
            .cholesky()
            .map(|factor| frame.plane_to_global(&factor.solve(&local_balance)))
        else {
            break;
        };
        // The full step when it lowers the unbalance or Φ: near the solution Φ changes by the
        // square of the unbalance, below its rounding, and would stall the search. Otherwise
        // halve it until Φ decreases.
        let step = target - plane;
        let mut fraction = 1.0;
        let next = loop {
            let candidate = plane + step * fraction;
            let (candidate_value, candidate_unbalance) = evaluate(&candidate);
            if candidate_value <= value || (fraction == 1.0 && candidate_unbalance < unbalance) {
                break Some(candidate);
            }
            fraction /= 2.0;
            if fraction < 1e-12 {
                break None;
            }
        };
        let Some(next) = next else {
            break;
        };
        plane = next;
        contact = rectangle.clipped(&plane);
    }
    (plane, contact)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Midpoint-rule reference for ∫∫ g over the L × B rectangle centred on the origin.
    fn midpoint(length: f64, breadth: f64, n: usize, g: impl Fn(f64, f64) -> f64) -> f64 {
        let (du, dv) = (length / n as f64, breadth / n as f64);
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let u = -length / 2.0 + (i as f64 + 0.5) * du;
                let v = -breadth / 2.0 + (j as f64 + 0.5) * dv;
                sum += g(u, v);
            }
        }
        sum * du * dv
    }

    #[test]
    fn asinh_differences_keep_their_digits() {
        // asinh(2) − asinh(1) = ln(2 + √5) − ln(1 + √2) = 1.4436355 − 0.8813736 = 0.5622619.
        assert_relative_eq!(asinh_difference(2.0, 1.0), 0.562_261_9, max_relative = 1e-7);
        // Opposite signs: asinh(1) − asinh(−1) = 2·0.8813736.
        assert_relative_eq!(
            asinh_difference(1.0, -1.0),
            1.762_747_2,
            max_relative = 1e-7
        );
        // Close arguments: asinh(a + d) − asinh(a) = d/√(1 + a²) to first order; at a = 500,
        // d = 10⁻⁹ that is 10⁻⁹/500.001 = 1.999996·10⁻¹², where the plain difference of two
        // values near 6.9 keeps only about four digits.
        assert_relative_eq!(
            asinh_difference(500.0 + 1e-9, 500.0),
            1e-9 / 500.0f64.hypot(1.0),
            max_relative = 1e-6
        );
    }

    #[test]
    fn a_steep_triangle_at_the_end_of_a_long_edge_keeps_its_distance_moment() {
        // The property test's case: a 44.6 × 0.077 m footprint with the centre of pressure
        // 6·10⁻⁸ of the half length inside the aft edge and at 0.999 of the half breadth to
        // starboard. The load is a triangle 1.2·10⁻⁴ m wide on the aft edge. ρ is convex, so
        // (Jensen) N·ρ(e) ≤ ∫q·ρ ≤ N·d_max, and ρ changes by ~10⁻⁷ m over the triangle:
        // ∫q·ρ = N·ρ(e) to 10⁻¹². The antiderivatives of the closed form are ~10¹¹ here.
        let length = 10f64.powf(1.649_375_287_511_852_6);
        let breadth = 10f64.powf(-1.113_032_855_831_125);
        let inside = 1.0 - 10f64.powf(-7.208_748_305_514_86);
        let e = (
            -length / 2.0 * inside,
            -breadth / 2.0 * 0.998_989_914_177_406_2,
        );
        let pressure = ContactPressure::balancing(length, breadth, 1.0, e).unwrap();
        let moment = pressure.distance_moment();
        let d_max = (length / 2.0).hypot(breadth / 2.0);
        let at_e = (length / 2.0).hypot(e.1);
        assert!(moment <= d_max, "{moment} > {d_max}");
        assert_relative_eq!(moment, at_e, max_relative = 1e-10);
    }

    /// r̄ of an a × b rectangle about its centre (`docs/model.md` §5).
    fn mean_distance(a: f64, b: f64) -> f64 {
        let (p, q) = (a / 2.0, b / 2.0);
        let d = p.hypot(q);
        (2.0 * p * q * d + p.powi(3) * ((q + d) / p).ln() + q.powi(3) * ((p + d) / q).ln()) * 2.0
            / (3.0 * a * b)
    }

    #[test]
    fn full_contact_acts_at_the_mean_distance_of_the_footprint() {
        // Inside the kern the linear terms integrate to zero against the even r, so
        // ∫p·r = N·r̄. A 0.2 m square: r̄ = 0.2·(√2 + ln(1 + √2))/6 = 0.0765196 m; N = 4905 kN
        // (500 t) ⇒ 375.33 kN·m, and μ = 0.3 gives 112.6 kN·m.
        for e in [(0.0, 0.0), (0.01, -0.01), (0.0333, 0.0)] {
            let pressure = ContactPressure::balancing(0.2, 0.2, 4905.0, e).unwrap();
            assert_relative_eq!(
                pressure.distance_moment(),
                4905.0 * 0.2 * (2f64.sqrt() + (1.0 + 2f64.sqrt()).ln()) / 6.0,
                max_relative = 1e-12
            );
            assert_relative_eq!(0.3 * pressure.distance_moment(), 112.6, epsilon = 0.05);
        }
        // The same closed form as the model's r̄, on a 86 × 22.5 m footprint.
        let pressure = ContactPressure::balancing(86.0, 22.5, 1.0, (0.0, 0.0)).unwrap();
        assert_relative_eq!(
            pressure.distance_moment(),
            mean_distance(86.0, 22.5),
            max_relative = 1e-12
        );
    }

    #[test]
    fn polygon_distance_moment_matches_a_fine_sum_for_a_sloped_pressure() {
        // p = 3 + 0.5·u − 0.8·v on a 6 × 4 rectangle cut by the line p = 0 (v > 3.75 + 0.625u
        // lifts): the closed form against a 2000 × 2000 midpoint sum.
        let plane = Vector3::new(3.0, 0.5, -0.8);
        let contact = ConvexPolygon::rectangle(PlanPoint::new(3.0, 2.0)).clipped(&plane);
        assert_eq!(contact.vertices().len(), 5);
        let pressure = |u: f64, v: f64| (plane.x + plane.y * u + plane.z * v).max(0.0);
        assert_relative_eq!(
            contact.distance_moment(&plane),
            midpoint(6.0, 4.0, 2000, |u, v| pressure(u, v) * u.hypot(v)),
            max_relative = 1e-6
        );
        assert_relative_eq!(
            (contact.area_moments() * plane)[1],
            midpoint(6.0, 4.0, 2000, |u, v| pressure(u, v) * u),
            max_relative = 1e-6
        );
    }

    #[test]
    fn uniaxial_eccentricity_beyond_the_kern_gives_the_triangular_footing() {
        // L × B = 4 × 20 m (u along 4), N = 1000 kN at e_u = 1.2 > L/6 = 0.667: contact over
        // w = 3·(2 − 1.2) = 2.4 m from the u = 2 edge, p falling linearly from 2N/(w·B)
        // = 41.667 kN/m² to 0 at u = −0.4.
        let pressure = ContactPressure::balancing(4.0, 20.0, 1000.0, (1.2, 0.0)).unwrap();
        let resultant = pressure.resultant();
        assert_relative_eq!(resultant, Vector3::new(1000.0, 1200.0, 0.0), epsilon = 1e-6);
        let ContactPressure::Area { plane, .. } = &pressure else {
            panic!("area contact expected");
        };
        // p = 41.667·(u + 0.4)/2.4 ⇒ a = 6.9444, b = 17.3611, c = 0.
        assert_relative_eq!(
            *plane,
            Vector3::new(6.944_444, 17.361_111, 0.0),
            epsilon = 1e-5
        );
        let triangle = |u: f64, v: f64| (41.666_666_67 * (u + 0.4) / 2.4).max(0.0) * u.hypot(v);
        assert_relative_eq!(
            pressure.distance_moment(),
            midpoint(4.0, 20.0, 2000, triangle),
            max_relative = 1e-5
        );
    }

    #[test]
    fn biaxial_partial_contact_balances_the_loads() {
        // Centres of pressure between the kern and a corner: the resultant must reproduce N and
        // N·e, and ∫p·r stays within N·d_max.
        let near_corner = (2.0 * (1.0 - 2e-6), 10.0 * (1.0 - 2e-6));
        for e in [(1.0, 2.0), (1.5, 5.0), (1.9, 9.5), near_corner, (-1.7, 3.0)] {
            let pressure = ContactPressure::balancing(4.0, 20.0, 1000.0, e).unwrap();
            assert_relative_eq!(
                pressure.resultant(),
                Vector3::new(1000.0, 1000.0 * e.0, 1000.0 * e.1),
                max_relative = 1e-9,
                epsilon = 1e-6
            );
            let moment = pressure.distance_moment();
            assert!(
                moment > 0.0 && moment <= 1000.0 * 2f64.hypot(10.0),
                "{e:?} {moment}"
            );
        }
    }

    #[test]
    fn boundary_limits_are_a_line_or_a_corner() {
        // N at a corner of the 4 × 20 m footprint: all of it at d_max = √(2² + 10²) = 10.198 m.
        let corner = ContactPressure::balancing(4.0, 20.0, 1000.0, (2.0, 10.0)).unwrap();
        assert_relative_eq!(corner.distance_moment(), 1000.0 * 2f64.hypot(10.0));
        let near = ContactPressure::balancing(4.0, 20.0, 1000.0, (1.999_996, 9.999_98)).unwrap();
        assert_relative_eq!(
            near.distance_moment(),
            1000.0 * 2f64.hypot(10.0),
            max_relative = 1e-5
        );
        // Beyond the port edge in the middle: a uniform line load N/L along v = 10 over
        // u = −2 … 2: (1/L)·∫ ρ du with ρ = √(u² + 100) and ∫ ρ du = [u·ρ + 100·asinh(u/10)]/2,
        // odd, so (1/4)·(2·√104 + 100·asinh 0.2) = (20.396 + 19.869)/4 = 10.066 m.
        let edge = ContactPressure::balancing(4.0, 20.0, 1000.0, (0.0, 12.0)).unwrap();
        let mean = (2.0 * 104f64.sqrt() + 100.0 * 0.2f64.asinh()) / 4.0;
        assert_relative_eq!(edge.distance_moment(), 1000.0 * mean, max_relative = 1e-12);
        assert_relative_eq!(mean, 10.066, epsilon = 1e-3);
        // And the area solution just inside the edge tends to it.
        let inside = ContactPressure::balancing(4.0, 20.0, 1000.0, (0.0, 9.9999)).unwrap();
        assert_relative_eq!(inside.distance_moment(), 1000.0 * mean, max_relative = 1e-4);
        // On the edge beyond its kern: a triangle from the corner end. e = 1.5 on the 4 m
        // edge: w = 3·(2 − 1.5) = 1.5, resultant N at u = 1.5.
        let triangle = ContactPressure::balancing(4.0, 20.0, 1000.0, (1.5, 10.0)).unwrap();
        let resultant = triangle.resultant();
        assert_relative_eq!(resultant[0], 1000.0, max_relative = 1e-12);
        assert_relative_eq!(resultant[1], 1500.0, max_relative = 1e-12);
    }

    /// `∫ p·r` of a uniaxial footing on `length × breadth` with its centre of pressure at
    /// `(e, 0)`, `e` beyond the kern: p(u) = 2N/(w·B)·(u − u0)/w on u0 … length/2, w = 3·(length/2
    /// − e), u0 = length/2 − w. Across: ∫ √(u² + v²) dv = [v·ρ + u²·asinh(v/u)]/2 exactly; along:
    /// 64-point Gauss–Legendre (composite over 16 panels of 4) on u0 … length/2.
    fn uniaxial_footing(length: f64, breadth: f64, normal_force: f64, e: f64) -> f64 {
        const NODES: [(f64, f64); 4] = [
            (0.069_431_844_202_973_7, 0.173_927_422_568_726_9),
            (0.330_009_478_207_571_9, 0.326_072_577_431_273_1),
            (0.669_990_521_792_428_1, 0.326_072_577_431_273_1),
            (0.930_568_155_797_026_3, 0.173_927_422_568_726_9),
        ];
        let width = 3.0 * (length / 2.0 - e);
        let start = length / 2.0 - width;
        let half_breadth = breadth / 2.0;
        let mut sum = 0.0;
        for panel in 0..16 {
            let low = start + width * panel as f64 / 16.0;
            for (node, weight) in NODES {
                let u = low + width / 16.0 * node;
                let pressure = 2.0 * normal_force / (width * breadth) * (u - start) / width;
                let rho = half_breadth.hypot(u);
                let across = half_breadth * rho + u * u * (half_breadth / u.abs()).asinh();
                sum += weight * width / 16.0 * pressure * across;
            }
        }
        sum
    }

    #[test]
    fn slivers_along_an_edge_keep_their_digits() {
        // Centres of pressure at half-length × (1 − δ) on footprints of aspect ratio up to
        // 10 000, for δ from 10⁻¹ down to just above the snap to a line load: within 1e-8 of the
        // footing's exact integral, and never above N·d_max.
        for (length, breadth) in [
            (4.0, 20.0),
            (0.5, 10.0),
            (0.3, 20.0),
            (0.2, 12.0),
            (0.01, 100.0),
        ] {
            let d_max = (length / 2.0_f64).hypot(breadth / 2.0);
            for delta in [1e-1, 1e-2, 5e-5, 7e-6, 1.05e-6] {
                let e = length / 2.0 * (1.0 - delta);
                let pressure = ContactPressure::balancing(length, breadth, 1.0, (e, 0.0)).unwrap();
                let moment = pressure.distance_moment();
                assert_relative_eq!(
                    moment,
                    uniaxial_footing(length, breadth, 1.0, e),
                    max_relative = 1e-8
                );
                assert!(
                    moment <= d_max,
                    "{length} × {breadth}, δ = {delta}: {moment} > {d_max}"
                );
            }
        }
    }

    #[test]
    fn a_prepared_rectangle_gives_the_same_moments() {
        // In the kern N·r̄ (r̄ of 4 × 20 by the model's closed form); beyond it the uniaxial
        // footing's integral (e = 1.2 > L/6 on the 4 m side; its contact crosses u = 0, where
        // the reference's panels meet the kink of u²·asinh(B/2|u|), so 1e-7); nothing
        // without N.
        let prepared = ContactRectangle::new(4.0, 20.0);
        assert_relative_eq!(
            prepared.distance_moment(1000.0, (0.3, 1.0)),
            1000.0 * mean_distance(4.0, 20.0),
            max_relative = 1e-12
        );
        assert_relative_eq!(
            prepared.distance_moment(1000.0, (1.2, 0.0)),
            uniaxial_footing(4.0, 20.0, 1000.0, 1.2),
            max_relative = 1e-7
        );
        assert_eq!(prepared.distance_moment(0.0, (0.0, 0.0)), 0.0);
    }

    #[test]
    fn no_normal_force_no_pressure() {
        assert_eq!(ContactPressure::balancing(1.0, 1.0, 0.0, (0.0, 0.0)), None);
    }
}
