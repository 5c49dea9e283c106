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
//! The twist friction capacity needs `∫ p·r dA` (`r = √(u² + v²)`). Over a polygon it is the
//! sum, over the triangles that fan from the footprint centre to each edge, of a closed form:
//! for an edge on the line at distance `h` from the centre, with unit normal `n̂` and tangent
//! `t̂`, at tangential coordinate `τ` and `ρ = √(h² + τ²)`,
//!
//! ```text
//! G(τ) = a/6·(h·ρ·τ + h³·asinh(τ/h)) + b′/8·(h²·ρ·τ + h⁴·asinh(τ/h)) + c′·h·ρ³/12,
//! b′ = (b, c)·n̂,  c′ = (b, c)·t̂
//! ```
//!
//! (polar coordinates about the centre: `∫ sec³ψ dψ` and `∫ sin ψ·sec⁴ψ dψ`).

use nalgebra::{Matrix3, Vector2, Vector3};

/// How close to the footprint's boundary, as a fraction of its half extents, a centre of
/// pressure is taken to lie on it. Nearer than this the contact polygon is a sliver whose
/// area-moment matrix cannot be inverted to working precision; the line-contact limit differs
/// from it by this fraction.
const BOUNDARY_FRACTION: f64 = 1e-6;

/// Most Newton steps of the partial-contact solution. From the full-contact start the contact
/// shrinks by a factor of about 2.4 a step, so a centre of pressure within 2e-6 of a corner
/// takes about 50 (tested); elsewhere fewer than 20.
const MAX_STEPS: usize = 100;

/// Below this ratio of a contact polygon's size to its distance from the footprint centre, the
/// closed form of `∫ p·r` loses its digits to cancellation (a contact shrunk into a corner)
/// and quadrature takes over: `r` is smooth there, and a 6 × 6 Gauss rule leaves an error of
/// about this ratio to the twelfth power.
const SMALL_CONTACT_RATIO: f64 = 0.05;

/// Gauss–Legendre nodes and weights on [0, 1], six points.
const GAUSS_NODES: [(f64, f64); 6] = [
    (0.033_765_242_898_423_99, 0.085_662_246_189_585_17),
    (0.169_395_306_766_867_74, 0.180_380_786_524_069_3),
    (0.380_690_406_958_401_5, 0.233_956_967_286_345_53),
    (0.619_309_593_041_598_5, 0.233_956_967_286_345_53),
    (0.830_604_693_233_132_3, 0.180_380_786_524_069_3),
    (0.966_234_757_101_576, 0.085_662_246_189_585_17),
];

/// A point in plan, relative to the footprint centre, in m.
type PlanPoint = Vector2<f64>;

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
        // ∫ ρ ds = (s·ρ + h²·asinh(s/h))/2,  ∫ s·ρ ds = ρ³/3,  ρ = √(s² + h²).
        let antiderivative = |s: f64| {
            let rho = s.hypot(h);
            let asinh = if h > 0.0 { (s / h).asinh() } else { 0.0 };
            q0 * (s * rho + h * h * asinh) / 2.0 + q1 * rho.powi(3) / 3.0
        };
        antiderivative(s1) - antiderivative(s0)
    }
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
        if clamped.x.abs() / length + clamped.y.abs() / breadth <= 1.0 / 6.0 {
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
                let local = frame.area_moments(contact) * frame.plane_to_local(plane);
                Vector3::new(
                    local.x,
                    local.y * frame.scale + local.x * frame.origin.x,
                    local.z * frame.scale + local.x * frame.origin.y,
                )
            }
            Self::Line(line) => line.resultant(),
        }
    }

    /// `∫ p·r dA`: the normal force weighted by its distance from the footprint centre, in
    /// kN·m; μ times it is the twist friction capacity.
    pub fn distance_moment(&self) -> f64 {
        match self {
            Self::Area { plane, contact } => {
                let frame = Frame::around(contact);
                if frame.scale < SMALL_CONTACT_RATIO * frame.origin.norm() {
                    frame.distance_moment_by_quadrature(contact, plane)
                } else {
                    contact.distance_moment(plane)
                }
            }
            Self::Line(line) => line.distance_moment(),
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
        // Moments about a far origin lose their digits when the contact shrinks toward a
        // corner, so each step works in a frame centred on and scaled to the contact.
        let frame = Frame::around(&contact);
        let potential = |plane: &Vector3<f64>| {
            let local = frame.plane_to_local(plane);
            let moments = frame.area_moments(&rectangle.clipped(plane));
            0.5 * local.dot(&(moments * local)) - local.dot(&frame.balance_to_local(balance))
        };
        let moments = frame.area_moments(&contact);
        let Some(target) = moments
            .cholesky()
            .map(|factor| frame.plane_to_global(&factor.solve(&frame.balance_to_local(balance))))
        else {
            break;
        };
        let value = potential(&plane);
        let step = target - plane;
        let mut fraction = 1.0;
        let next = loop {
            let candidate = plane + step * fraction;
            if potential(&candidate) <= value {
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
        let converged = (next - plane).norm() <= 1e-13 * next.norm();
        plane = next;
        contact = rectangle.clipped(&plane);
        if converged {
            break;
        }
    }
    (plane, contact)
}

/// Plan coordinates shifted to `origin` and divided by `scale`, in which a small contact
/// polygon's area moments are well conditioned.
struct Frame {
    origin: PlanPoint,
    scale: f64,
}

impl Frame {
    fn around(polygon: &ConvexPolygon) -> Self {
        let vertices = polygon.vertices();
        let origin = vertices.iter().sum::<PlanPoint>() / vertices.len().max(1) as f64;
        let scale = vertices
            .iter()
            .map(|vertex| (vertex - origin).norm())
            .fold(0.0, f64::max);
        Self {
            origin,
            scale: if scale > 0.0 { scale } else { 1.0 },
        }
    }

    /// `∫ (1, u′, v′)ᵀ(1, u′, v′) dA` with `(u′, v′) = (r − origin)/scale`, in m².
    fn area_moments(&self, polygon: &ConvexPolygon) -> Matrix3<f64> {
        let mut local = polygon.clone();
        for vertex in &mut local.vertices[..local.count] {
            *vertex = (*vertex - self.origin) / self.scale;
        }
        local.area_moments() * (self.scale * self.scale)
    }

    /// The coefficients `(a′, b′, c′)` of `a + b·u + c·v` written as `a′ + b′·u′ + c′·v′`.
    fn plane_to_local(&self, plane: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(
            plane.x + plane.y * self.origin.x + plane.z * self.origin.y,
            plane.y * self.scale,
            plane.z * self.scale,
        )
    }

    fn plane_to_global(&self, local: &Vector3<f64>) -> Vector3<f64> {
        let (b, c) = (local.y / self.scale, local.z / self.scale);
        Vector3::new(local.x - b * self.origin.x - c * self.origin.y, b, c)
    }

    /// `∫ p·r dA` over a polygon far from the footprint centre: Gauss–Legendre over each
    /// triangle from the polygon's centre, collapsed onto it (Duffy), in local coordinates.
    fn distance_moment_by_quadrature(&self, polygon: &ConvexPolygon, plane: &Vector3<f64>) -> f64 {
        let local_plane = self.plane_to_local(plane);
        let local: Vec<PlanPoint> = polygon
            .vertices()
            .iter()
            .map(|vertex| (vertex - self.origin) / self.scale)
            .collect();
        let mut sum = 0.0;
        for (a, b) in local.iter().zip(local.iter().cycle().skip(1)) {
            // x(ξ, η) = ξ·((1 − η)·a + η·b) from the local origin; dA′ = ξ·(a × b) dξ dη.
            let jacobian = a.x * b.y - a.y * b.x;
            for (xi, weight_xi) in GAUSS_NODES {
                for (eta, weight_eta) in GAUSS_NODES {
                    let point = (a * (1.0 - eta) + b * eta) * xi;
                    let pressure =
                        local_plane.x + local_plane.y * point.x + local_plane.z * point.y;
                    let distance = (self.origin + point * self.scale).norm();
                    sum += weight_xi * weight_eta * xi * jacobian * pressure * distance;
                }
            }
        }
        sum * self.scale * self.scale
    }

    /// `N·(1, e_u′, e_v′)` from `N·(1, e_u, e_v)`.
    fn balance_to_local(&self, balance: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(
            balance.x,
            (balance.y - balance.x * self.origin.x) / self.scale,
            (balance.z - balance.x * self.origin.y) / self.scale,
        )
    }
}

/// A convex polygon in plan of at most five vertices, counterclockwise, in m from the
/// footprint centre: a rectangle, or a rectangle cut by one line.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvexPolygon {
    vertices: [PlanPoint; 5],
    count: usize,
}

impl ConvexPolygon {
    fn rectangle(half: PlanPoint) -> Self {
        let corner = |sx: f64, sy: f64| PlanPoint::new(sx * half.x, sy * half.y);
        Self {
            vertices: [
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
                PlanPoint::zeros(),
            ],
            count: 4,
        }
    }

    fn vertices(&self) -> &[PlanPoint] {
        &self.vertices[..self.count]
    }

    fn edges(&self) -> impl Iterator<Item = (PlanPoint, PlanPoint)> + '_ {
        let vertices = self.vertices();
        vertices
            .iter()
            .zip(vertices.iter().cycle().skip(1))
            .map(|(a, b)| (*a, *b))
    }

    /// Its part where `a + b·u + c·v ≥ 0` (Sutherland–Hodgman with one line).
    fn clipped(&self, plane: &Vector3<f64>) -> Self {
        let value = |point: &PlanPoint| plane.x + plane.y * point.x + plane.z * point.y;
        let mut clipped = Self {
            vertices: [PlanPoint::zeros(); 5],
            count: 0,
        };
        let mut push = |point: PlanPoint| {
            if clipped.count < clipped.vertices.len() {
                clipped.vertices[clipped.count] = point;
                clipped.count += 1;
            }
        };
        for (a, b) in self.edges() {
            let (value_a, value_b) = (value(&a), value(&b));
            if value_a >= 0.0 {
                push(a);
            }
            if (value_a >= 0.0) != (value_b >= 0.0) {
                push(a + (b - a) * (value_a / (value_a - value_b)));
            }
        }
        clipped
    }

    /// The area-moment matrix `∫ (1, u, v)ᵀ(1, u, v) dA`, in m², m³, m⁴.
    fn area_moments(&self) -> Matrix3<f64> {
        let mut sums = [0.0; 6];
        for (a, b) in self.edges() {
            let cross = a.x * b.y - b.x * a.y;
            let terms = [
                1.0 / 2.0,
                (a.x + b.x) / 6.0,
                (a.y + b.y) / 6.0,
                (a.x * a.x + a.x * b.x + b.x * b.x) / 12.0,
                (a.x * b.y + 2.0 * a.x * a.y + 2.0 * b.x * b.y + b.x * a.y) / 24.0,
                (a.y * a.y + a.y * b.y + b.y * b.y) / 12.0,
            ];
            for (sum, term) in sums.iter_mut().zip(terms) {
                *sum += term * cross;
            }
        }
        let [area, u, v, uu, uv, vv] = sums;
        Matrix3::new(area, u, v, u, uu, uv, v, uv, vv)
    }

    /// `∫ (a + b·u + c·v)·r dA` over the polygon, by the closed form of the module docs.
    fn distance_moment(&self, plane: &Vector3<f64>) -> f64 {
        let gradient = PlanPoint::new(plane.y, plane.z);
        self.edges()
            .map(|(a, b)| {
                let cross = a.x * b.y - b.x * a.y;
                let length = (b - a).norm();
                if cross == 0.0 || length == 0.0 {
                    return 0.0;
                }
                // Orient the fan triangle (centre, start, end) counterclockwise, then sign it.
                let (start, end, sign) = if cross > 0.0 {
                    (a, b, 1.0)
                } else {
                    (b, a, -1.0)
                };
                let tangent = (end - start) / length;
                let h = start.x * tangent.y - start.y * tangent.x;
                let normal = PlanPoint::new(tangent.y, -tangent.x);
                let (b_normal, b_tangent) = (gradient.dot(&normal), gradient.dot(&tangent));
                let antiderivative = |tau: f64| {
                    let rho = tau.hypot(h);
                    let asinh = (tau / h).asinh();
                    plane.x / 6.0 * (h * rho * tau + h.powi(3) * asinh)
                        + b_normal / 8.0 * (h * h * rho * tau + h.powi(4) * asinh)
                        + b_tangent * h * rho.powi(3) / 12.0
                };
                sign * (antiderivative(end.dot(&tangent)) - antiderivative(start.dot(&tangent)))
            })
            .sum()
    }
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
        assert_eq!(contact.count, 5);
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

    #[test]
    fn quadrature_and_closed_form_agree_where_the_switch_is_made() {
        // A 0.6 m square pad at (10, 10)…(10.6, 10.6), ratio of size to distance ≈ 0.03, under
        // p = 5 + 2u − v: both ways against a 400 × 400 midpoint sum of p·r over the pad.
        let square = |low: f64, high: f64| ConvexPolygon {
            vertices: [
                PlanPoint::new(low, low),
                PlanPoint::new(high, low),
                PlanPoint::new(high, high),
                PlanPoint::new(low, high),
                PlanPoint::zeros(),
            ],
            count: 4,
        };
        let pad = square(10.0, 10.6);
        let plane = Vector3::new(5.0, 2.0, -1.0);
        let n = 400;
        let step = 0.6 / n as f64;
        let mut reference = 0.0;
        for i in 0..n {
            for j in 0..n {
                let (u, v) = (
                    10.0 + (i as f64 + 0.5) * step,
                    10.0 + (j as f64 + 0.5) * step,
                );
                reference += (5.0 + 2.0 * u - v) * u.hypot(v) * step * step;
            }
        }
        let frame = Frame::around(&pad);
        assert!(frame.scale < SMALL_CONTACT_RATIO * frame.origin.norm());
        assert_relative_eq!(
            frame.distance_moment_by_quadrature(&pad, &plane),
            reference,
            max_relative = 1e-6
        );
        assert_relative_eq!(pad.distance_moment(&plane), reference, max_relative = 1e-6);
    }

    #[test]
    fn no_normal_force_no_pressure() {
        assert_eq!(ContactPressure::balancing(1.0, 1.0, 0.0, (0.0, 0.0)), None);
    }
}
