//! The contact polygon under a footprint and the exact integrals over it
//! (`docs/model.md` §7.3): the footprint clipped by the line p = 0, its area moments, and
//! `∫ p·r dA` by the fan's closed form or, for thin contacts, in strips.

use nalgebra::{Matrix3, Vector2, Vector3};

/// Above this ratio of a contact polygon's reach from the footprint centre to its width across
/// the line p = 0, the fan's closed form of `∫ p·r` loses digits to cancellation (about the
/// square of the ratio times the rounding, so 1e-12 here): a sliver along an edge or a speck in
/// a corner, under a steep pressure. Such a contact is integrated in strips parallel to that
/// line instead.
const THIN_CONTACT_RATIO: f64 = 100.0;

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
pub(crate) type PlanPoint = Vector2<f64>;

/// Plan coordinates shifted to `origin` and divided, axis by axis, by `scale`: the centre and
/// half extents of a contact polygon's bounding box, in which its area moments are well
/// conditioned even when it is a sliver along an edge or a speck in a corner.
pub(crate) struct Frame {
    pub(crate) origin: PlanPoint,
    pub(crate) scale: PlanPoint,
}

impl Frame {
    pub(crate) fn around(polygon: &ConvexPolygon) -> Self {
        let vertices = polygon.vertices();
        let low = vertices
            .iter()
            .fold(PlanPoint::repeat(f64::INFINITY), |low, vertex| {
                low.inf(vertex)
            });
        let high = vertices
            .iter()
            .fold(PlanPoint::repeat(f64::NEG_INFINITY), |high, vertex| {
                high.sup(vertex)
            });
        let half = (high - low) / 2.0;
        Self {
            origin: (low + high) / 2.0,
            scale: half.map(|extent| if extent > 0.0 { extent } else { 1.0 }),
        }
    }

    pub(crate) fn to_local(&self, point: &PlanPoint) -> PlanPoint {
        (point - self.origin).component_div(&self.scale)
    }

    /// `∫ (1, u′, v′)ᵀ(1, u′, v′) dA` in the frame's coordinates, in m².
    pub(crate) fn area_moments(&self, polygon: &ConvexPolygon) -> Matrix3<f64> {
        let mut local = polygon.clone();
        for vertex in &mut local.vertices[..local.count] {
            *vertex = self.to_local(vertex);
        }
        local.area_moments() * (self.scale.x * self.scale.y)
    }

    /// The coefficients `(a′, b′, c′)` of `a + b·u + c·v` written as `a′ + b′·u′ + c′·v′`.
    pub(crate) fn plane_to_local(&self, plane: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(
            plane.x + plane.y * self.origin.x + plane.z * self.origin.y,
            plane.y * self.scale.x,
            plane.z * self.scale.y,
        )
    }

    pub(crate) fn plane_to_global(&self, local: &Vector3<f64>) -> Vector3<f64> {
        let (b, c) = (local.y / self.scale.x, local.z / self.scale.y);
        Vector3::new(local.x - b * self.origin.x - c * self.origin.y, b, c)
    }

    /// `N·(1, e_u′, e_v′)` from `N·(1, e_u, e_v)`.
    pub(crate) fn balance_to_local(&self, balance: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(
            balance.x,
            (balance.y - balance.x * self.origin.x) / self.scale.x,
            (balance.z - balance.x * self.origin.y) / self.scale.y,
        )
    }

    /// `N·(1, e_u, e_v)` from `N·(1, e_u′, e_v′)`.
    pub(crate) fn balance_to_global(&self, local: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(
            local.x,
            local.y * self.scale.x + local.x * self.origin.x,
            local.z * self.scale.y + local.x * self.origin.y,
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
    pub(crate) fn rectangle(half: PlanPoint) -> Self {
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

    pub(crate) fn vertices(&self) -> &[PlanPoint] {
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
    pub(crate) fn clipped(&self, plane: &Vector3<f64>) -> Self {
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
    pub(crate) fn area_moments(&self) -> Matrix3<f64> {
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

    /// `∫ (a + b·u + c·v)·r dA` over the polygon: by the fan's closed form, or in strips where
    /// the polygon is thin across the line p = 0 ([`THIN_CONTACT_RATIO`]).
    pub(crate) fn distance_moment(&self, plane: &Vector3<f64>) -> f64 {
        if let Some(heights) = self.heights_above_zero(plane) {
            let width = heights[..self.count].iter().copied().fold(0.0, f64::max);
            let reach = self
                .vertices()
                .iter()
                .map(|vertex| vertex.norm())
                .fold(0.0, f64::max);
            if reach > THIN_CONTACT_RATIO * width {
                return self.distance_moment_in_strips(plane, &heights);
            }
        }
        self.distance_moment_by_fan(plane)
    }

    /// Each vertex's height `s` above the line p = 0 (`p = |∇p|·s`, clipped at 0), taken in a
    /// frame on the polygon so that a sliver keeps its digits; `None` for a uniform pressure.
    fn heights_above_zero(&self, plane: &Vector3<f64>) -> Option<[f64; 5]> {
        let steepness = PlanPoint::new(plane.y, plane.z).norm();
        if steepness == 0.0 {
            return None;
        }
        let frame = Frame::around(self);
        let local = frame.plane_to_local(plane);
        let mut heights = [0.0; 5];
        for (height, vertex) in heights.iter_mut().zip(self.vertices()) {
            let at = frame.to_local(vertex);
            *height = ((local.x + local.y * at.x + local.z * at.y) / steepness).max(0.0);
        }
        Some(heights)
    }

    /// `∫ (a + b·u + c·v)·r dA` in strips parallel to the line p = 0: with `s` the height
    /// above it (`heights` at the vertices), `p = |∇p|·s`; across each strip
    /// `∫ r dτ = [τ·ρ + σ²·asinh(τ/σ)]/2` exactly (`σ` the strip's distance from the footprint
    /// centre, `ρ = √(τ² + σ²)`), and over `s` a 6-point Gauss rule between consecutive vertex
    /// heights, where the chord's ends move linearly. Every term is positive: nothing cancels.
    fn distance_moment_in_strips(&self, plane: &Vector3<f64>, heights: &[f64; 5]) -> f64 {
        let gradient = PlanPoint::new(plane.y, plane.z);
        let steepness = gradient.norm();
        let normal = gradient / steepness;
        let tangent = PlanPoint::new(-normal.y, normal.x);
        let mut corners = [(0.0, 0.0, 0.0); 5];
        for ((corner, vertex), height) in corners.iter_mut().zip(self.vertices()).zip(heights) {
            *corner = (*height, normal.dot(vertex), tangent.dot(vertex));
        }
        let corners = &corners[..self.count];
        // The footprint centre's height: s − n̂·r is the same at every vertex.
        let center_height = corners
            .iter()
            .map(|(height, across, _)| height - across)
            .sum::<f64>()
            / corners.len() as f64;
        let mut levels: Vec<f64> = corners.iter().map(|corner| corner.0).collect();
        if center_height > 0.0 {
            levels.push(center_height);
        }
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        let chord = |height: f64| {
            let mut ends = (f64::INFINITY, f64::NEG_INFINITY);
            for (a, b) in corners.iter().zip(corners.iter().cycle().skip(1)) {
                if (a.0 - height) * (b.0 - height) <= 0.0 && a.0 != b.0 {
                    let along = a.2 + (b.2 - a.2) * (height - a.0) / (b.0 - a.0);
                    ends = (ends.0.min(along), ends.1.max(along));
                }
            }
            ends
        };
        let mut sum = 0.0;
        for band in levels.windows(2) {
            let (low, span) = (band[0], band[1] - band[0]);
            for (node, weight) in GAUSS_NODES {
                let height = low + node * span;
                let (start, end) = chord(height);
                if start > end {
                    continue;
                }
                let sigma = (height - center_height).abs();
                let across = |tau: f64| {
                    let rho = tau.hypot(sigma);
                    let asinh = if sigma > 0.0 {
                        (tau / sigma).asinh()
                    } else {
                        0.0
                    };
                    (tau * rho + sigma * sigma * asinh) / 2.0
                };
                sum += weight * span * steepness * height * (across(end) - across(start));
            }
        }
        sum
    }

    /// `∫ (a + b·u + c·v)·r dA` over the polygon, by the fan's closed form of the module docs.
    pub(crate) fn distance_moment_by_fan(&self, plane: &Vector3<f64>) -> f64 {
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

    #[test]
    fn strips_and_fan_agree_where_the_switch_is_made() {
        // p = 5·(u − 9.9) on the 0.1 m wide strip u = 9.9 … 10, v = −10 … 10 (its reach,
        // 14.1 m, is 141 widths): both ways against a 200 × 4000 midpoint sum of p·r.
        let strip = ConvexPolygon {
            vertices: [
                PlanPoint::new(9.9, -10.0),
                PlanPoint::new(10.0, -10.0),
                PlanPoint::new(10.0, 10.0),
                PlanPoint::new(9.9, 10.0),
                PlanPoint::zeros(),
            ],
            count: 4,
        };
        let plane = Vector3::new(-49.5, 5.0, 0.0);
        let (nu, nv) = (200, 4000);
        let (du, dv) = (0.1 / nu as f64, 20.0 / nv as f64);
        let mut reference = 0.0;
        for i in 0..nu {
            for j in 0..nv {
                let (u, v) = (9.9 + (i as f64 + 0.5) * du, -10.0 + (j as f64 + 0.5) * dv);
                reference += 5.0 * (u - 9.9) * u.hypot(v) * du * dv;
            }
        }
        let heights = strip.heights_above_zero(&plane).unwrap();
        assert_relative_eq!(
            strip.distance_moment_in_strips(&plane, &heights),
            reference,
            max_relative = 1e-6
        );
        assert_relative_eq!(
            strip.distance_moment_by_fan(&plane),
            reference,
            max_relative = 1e-6
        );
    }
}
