//! Mass distributions of a cargo item and their mass moments (`docs/model.md` §4).
//!
//! For an affine field only the mass `M`, the centre of gravity `G` and the central
//! second-moment tensor `S = Σ m·ρρᵀ` (`ρ = r − G`) enter the force and moment sums, so they
//! are computed once per cargo, in closed form:
//!
//! ```text
//! continuum box L×B×H:        S = M·diag(L², B², H²)/12
//! grid of nx×ny×nz cells:     S = M·diag(L²(1 − 1/nx²), B²(1 − 1/ny²), H²(1 − 1/nz²))/12
//! composite:                  S = Σ [S_i + m_i·(G_i − G)(G_i − G)ᵀ]   (parallel axes)
//! ```
//!
//! (n equal cells of width L/n have their centres at (k + ½)·L/n − L/2, and
//! Σ_k ((k + ½)/n − ½)² = n·(1 − 1/n²)/12.)

use crate::quantities::{Dimension, GridCounts, InvalidQuantity, Mass};
use crate::{ShipMatrix, ShipPoint, ShipVector};

/// A uniform box with edges parallel to the ship axes.
#[derive(Debug, Clone, PartialEq)]
pub struct UniformBox {
    mass: Mass,
    center: ShipPoint,
    extents: ShipVector,
}

impl UniformBox {
    /// A box of `mass` (t) centred on `center` (m, also its centre of gravity), `length` along
    /// x, `breadth` along y and `height` along z (m).
    pub fn new(
        mass: Mass,
        center: ShipPoint,
        length: Dimension,
        breadth: Dimension,
        height: Dimension,
    ) -> Self {
        Self {
            mass,
            center,
            extents: ShipVector::new(length.get(), breadth.get(), height.get()),
        }
    }

    /// Its mass, in t.
    pub fn mass(&self) -> f64 {
        self.mass.get()
    }

    /// Its centre (and centre of gravity), in m.
    pub fn center(&self) -> ShipPoint {
        self.center
    }

    /// Its length, breadth and height, in m.
    pub fn extents(&self) -> ShipVector {
        self.extents
    }

    /// The height of its bottom face, in m.
    pub fn bottom_z(&self) -> f64 {
        self.center.z - self.extents.z / 2.0
    }

    fn continuum_moments(&self) -> MassMoments {
        let squares = self.extents.component_mul(&self.extents);
        MassMoments::concentrated(self.mass(), self.center)
            .with_central_second_moment(ShipMatrix::from_diagonal(&(squares * self.mass() / 12.0)))
    }

    fn grid_moments(&self, grid: GridCounts) -> MassMoments {
        let shrink = ShipVector::from(grid.counts().map(|n| 1.0 - 1.0 / f64::from(n).powi(2)));
        let squares = self
            .extents
            .component_mul(&self.extents)
            .component_mul(&shrink);
        MassMoments::concentrated(self.mass(), self.center)
            .with_central_second_moment(ShipMatrix::from_diagonal(&(squares * self.mass() / 12.0)))
    }

    /// The half extents of the box spanned by the centres of the outermost cells of `grid`.
    fn grid_half_extents(&self, grid: GridCounts) -> ShipVector {
        let inner = ShipVector::from(grid.counts().map(|n| 1.0 - 1.0 / f64::from(n)));
        self.extents.component_mul(&inner) / 2.0
    }

    /// The mass points at the cell centres of `grid`, x fastest, then y, then z.
    pub fn cell_centres(&self, grid: GridCounts) -> impl Iterator<Item = MassPoint> + '_ {
        let [nx, ny, nz] = grid.counts();
        let mass = self.mass() / grid.cell_count() as f64;
        let corner = self.center - self.extents / 2.0;
        let step = self.extents.component_div(&ShipVector::new(
            f64::from(nx),
            f64::from(ny),
            f64::from(nz),
        ));
        (0..nz).flat_map(move |k| {
            (0..ny).flat_map(move |j| {
                (0..nx).map(move |i| {
                    let index = ShipVector::new(f64::from(i), f64::from(j), f64::from(k));
                    MassPoint {
                        mass,
                        position: corner + (index + ShipVector::repeat(0.5)).component_mul(&step),
                    }
                })
            })
        })
    }
}

/// A point mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassPoint {
    mass: f64,
    position: ShipPoint,
}

impl MassPoint {
    /// A validated point mass of `mass` at `position`.
    pub fn new(mass: Mass, position: ShipPoint) -> Self {
        Self {
            mass: mass.get(),
            position,
        }
    }

    /// Its mass, in t.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Its position, in m.
    pub fn position(&self) -> ShipPoint {
        self.position
    }
}

/// The mass moments that an affine field's force and moment sums need.
#[derive(Debug, Clone, PartialEq)]
pub struct MassMoments {
    /// Total mass, in t.
    pub mass: f64,
    /// Centre of gravity, in m.
    pub center_of_gravity: ShipPoint,
    /// `Σ m·ρρᵀ` about the centre of gravity, in t·m².
    pub central_second_moment: ShipMatrix,
}

impl MassMoments {
    fn concentrated(mass: f64, at: ShipPoint) -> Self {
        Self {
            mass,
            center_of_gravity: at,
            central_second_moment: ShipMatrix::zeros(),
        }
    }

    fn with_central_second_moment(self, central_second_moment: ShipMatrix) -> Self {
        Self {
            central_second_moment,
            ..self
        }
    }

    /// The moments of several bodies together (parallel-axis theorem).
    fn combine(parts: &[MassMoments]) -> Self {
        let mass: f64 = parts.iter().map(|part| part.mass).sum();
        let weighted: ShipVector = parts
            .iter()
            .map(|part| part.center_of_gravity.coords * part.mass)
            .sum();
        let center_of_gravity = ShipPoint::from(weighted / mass);
        let central_second_moment = parts
            .iter()
            .map(|part| {
                let offset = part.center_of_gravity - center_of_gravity;
                part.central_second_moment + offset * offset.transpose() * part.mass
            })
            .sum();
        Self {
            mass,
            center_of_gravity,
            central_second_moment,
        }
    }
}

/// An axis-aligned box over which a linear function takes its extremes at the corners:
/// the region that holds all of a distribution's mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportBox {
    /// Its centre, in m.
    pub center: ShipPoint,
    /// Half its length, breadth and height, in m.
    pub half_extents: ShipVector,
}

impl SupportBox {
    /// The largest value over the box of the linear function `value_at_center + gradient·(r − c)`.
    pub fn maximum_of_linear(&self, value_at_center: f64, gradient: &ShipVector) -> f64 {
        value_at_center + gradient.abs().dot(&self.half_extents)
    }
}

/// How a cargo item's mass is distributed and integrated; built only by the validating
/// constructors, so it always holds at least one part or point.
#[derive(Debug, Clone, PartialEq)]
pub struct MassDistribution {
    kind: DistributionKind,
}

/// The kinds of mass distribution, for inspection.
#[derive(Debug, Clone, PartialEq)]
pub enum DistributionKind {
    /// Uniform boxes (one for a box, several for a composite), integrated exactly.
    Continuum(Vec<UniformBox>),
    /// Uniform boxes, each divided into the same grid of cell-centre mass points [P7–P9].
    Grid(Vec<UniformBox>, GridCounts),
    /// Explicit mass points.
    Points(Vec<MassPoint>),
}

impl MassDistribution {
    /// Uniform boxes integrated as continua; at least one part.
    pub fn continuum(parts: Vec<UniformBox>) -> Result<Self, InvalidQuantity> {
        non_empty(&parts)?;
        Ok(Self {
            kind: DistributionKind::Continuum(parts),
        })
    }

    /// Uniform boxes, each split into `grid`; at least one part.
    pub fn grid(parts: Vec<UniformBox>, grid: GridCounts) -> Result<Self, InvalidQuantity> {
        non_empty(&parts)?;
        Ok(Self {
            kind: DistributionKind::Grid(parts, grid),
        })
    }

    /// Explicit mass points; at least one.
    pub fn points(points: Vec<MassPoint>) -> Result<Self, InvalidQuantity> {
        non_empty(&points)?;
        Ok(Self {
            kind: DistributionKind::Points(points),
        })
    }

    /// Which kind it is, with its parts or points.
    pub fn kind(&self) -> &DistributionKind {
        &self.kind
    }

    /// The uniform boxes it is made of (none for explicit points).
    pub fn parts(&self) -> &[UniformBox] {
        match &self.kind {
            DistributionKind::Continuum(parts) | DistributionKind::Grid(parts, _) => parts,
            DistributionKind::Points(_) => &[],
        }
    }

    /// Its mass moments.
    pub fn moments(&self) -> MassMoments {
        let parts: Vec<MassMoments> = match &self.kind {
            DistributionKind::Continuum(parts) => {
                parts.iter().map(UniformBox::continuum_moments).collect()
            }
            DistributionKind::Grid(parts, grid) => {
                parts.iter().map(|part| part.grid_moments(*grid)).collect()
            }
            DistributionKind::Points(points) => points
                .iter()
                .map(|point| MassMoments::concentrated(point.mass, point.position))
                .collect(),
        };
        MassMoments::combine(&parts)
    }

    /// Its mass points, or `None` for a continuum.
    pub fn mass_points(&self) -> Option<Box<dyn Iterator<Item = MassPoint> + '_>> {
        match &self.kind {
            DistributionKind::Continuum(_) => None,
            DistributionKind::Grid(parts, grid) => Some(Box::new(
                parts.iter().flat_map(move |part| part.cell_centres(*grid)),
            )),
            DistributionKind::Points(points) => Some(Box::new(points.iter().copied())),
        }
    }

    /// The corners (lowest, highest) of the axis-aligned box that bounds all its parts or
    /// points, in m.
    pub fn bounds(&self) -> (ShipPoint, ShipPoint) {
        let corners: Vec<(ShipPoint, ShipPoint)> = match &self.kind {
            DistributionKind::Continuum(parts) | DistributionKind::Grid(parts, _) => parts
                .iter()
                .map(|part| {
                    (
                        part.center - part.extents / 2.0,
                        part.center + part.extents / 2.0,
                    )
                })
                .collect(),
            DistributionKind::Points(points) => points
                .iter()
                .map(|point| (point.position, point.position))
                .collect(),
        };
        corners
            .into_iter()
            .reduce(|(low, high), (other_low, other_high)| {
                (low.inf(&other_low), high.sup(&other_high))
            })
            .unwrap_or((ShipPoint::origin(), ShipPoint::origin()))
    }

    /// Boxes that together hold every bit of its mass, so that a linear function is known to
    /// be negative on the whole distribution when it is negative at their corners.
    pub fn support(&self) -> Vec<SupportBox> {
        match &self.kind {
            DistributionKind::Continuum(parts) => parts
                .iter()
                .map(|part| SupportBox {
                    center: part.center,
                    half_extents: part.extents / 2.0,
                })
                .collect(),
            DistributionKind::Grid(parts, grid) => parts
                .iter()
                .map(|part| SupportBox {
                    center: part.center,
                    half_extents: part.grid_half_extents(*grid),
                })
                .collect(),
            DistributionKind::Points(points) => points
                .iter()
                .map(|point| (point.position, point.position))
                .reduce(|(low, high), (point, _)| (low.inf(&point), high.sup(&point)))
                .map(|(low, high)| SupportBox {
                    center: nalgebra::center(&low, &high),
                    half_extents: (high - low) / 2.0,
                })
                .into_iter()
                .collect(),
        }
    }
}

fn non_empty<T>(items: &[T]) -> Result<(), InvalidQuantity> {
    if items.is_empty() {
        Err(InvalidQuantity::new("must not be empty"))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::block;
    use approx::assert_relative_eq;

    #[test]
    fn continuum_box_has_the_textbook_second_moments() {
        // The paper's cargo: 300 t, 86 × 22.5 × 4 m ⇒ S = 300·(86², 22.5², 4²)/12
        // = (184 900, 12 656.25, 400) t·m².
        let distribution =
            MassDistribution::continuum(vec![block(300.0, [0.0, 0.0, 35.5], [86.0, 22.5, 4.0])])
                .unwrap();
        let moments = distribution.moments();
        assert_relative_eq!(moments.mass, 300.0);
        assert_relative_eq!(
            moments.central_second_moment,
            ShipMatrix::from_diagonal(&ShipVector::new(184_900.0, 12_656.25, 400.0))
        );
    }

    #[test]
    fn grid_moments_equal_the_sum_over_the_cell_centres() {
        let part = block(12.0, [1.0, -2.0, 3.0], [6.0, 4.0, 2.0]);
        let grid = GridCounts::new(3, 2, 1).unwrap();
        let distribution = MassDistribution::grid(vec![part], grid).unwrap();
        // By hand along x: 3 cells of 2 m, centres at −2, 0, 2 from the centre, 4 t each:
        // Σ m x² = 4·(4 + 0 + 4) = 32 = 12·36·(1 − 1/9)/12 = 32. Along y: 2 cells of 2 m,
        // centres ±1, 6 t each: 12 = 12·16·(1 − 1/4)/12. Along z: one cell: 0.
        let moments = distribution.moments();
        assert_relative_eq!(
            moments.central_second_moment,
            ShipMatrix::from_diagonal(&ShipVector::new(32.0, 12.0, 0.0)),
            epsilon = 1e-12
        );
        let points: Vec<MassPoint> = distribution.mass_points().unwrap().collect();
        assert_eq!(points.len(), 6);
        let summed = MassMoments::combine(
            &points
                .iter()
                .map(|point| MassMoments::concentrated(point.mass, point.position))
                .collect::<Vec<_>>(),
        );
        assert_relative_eq!(
            summed.central_second_moment,
            moments.central_second_moment,
            epsilon = 1e-12
        );
        assert_relative_eq!(summed.center_of_gravity, ShipPoint::new(1.0, -2.0, 3.0));
    }

    #[test]
    fn composite_moments_follow_the_parallel_axis_theorem() {
        // Two 1 t unit cubes at z = 0 and z = 2: G at z = 1; S_zz = 2·(1/12) + 2·1·1² = 2.1667,
        // S_xx = S_yy = 2/12; no products of inertia.
        let distribution = MassDistribution::continuum(vec![
            block(1.0, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]),
            block(1.0, [0.0, 0.0, 2.0], [1.0, 1.0, 1.0]),
        ])
        .unwrap();
        let moments = distribution.moments();
        assert_relative_eq!(moments.center_of_gravity, ShipPoint::new(0.0, 0.0, 1.0));
        assert_relative_eq!(
            moments.central_second_moment,
            ShipMatrix::from_diagonal(&ShipVector::new(2.0 / 12.0, 2.0 / 12.0, 2.0 / 12.0 + 2.0)),
            epsilon = 1e-12
        );
    }

    #[test]
    fn point_support_is_their_bounding_box() {
        let points = MassDistribution::points(vec![
            MassPoint::new(Mass::new(1.0).unwrap(), ShipPoint::new(0.0, 0.0, 0.0)),
            MassPoint::new(Mass::new(1.0).unwrap(), ShipPoint::new(4.0, -2.0, 1.0)),
        ])
        .unwrap();
        let support = points.support();
        assert_eq!(support.len(), 1);
        assert_relative_eq!(support[0].center, ShipPoint::new(2.0, -1.0, 0.5));
        assert_relative_eq!(support[0].half_extents, ShipVector::new(2.0, 1.0, 0.5));
        // The maximum of 1 + 2x − z over that box is at x = +2, z = −0.5: 1 + 4 + 0.5 = 5.5.
        assert_relative_eq!(
            support[0].maximum_of_linear(1.0, &ShipVector::new(2.0, 0.0, -1.0)),
            5.5
        );
    }

    #[test]
    fn empty_distributions_are_rejected() {
        assert!(MassDistribution::continuum(vec![]).is_err());
        assert!(MassDistribution::points(vec![]).is_err());
    }
}
