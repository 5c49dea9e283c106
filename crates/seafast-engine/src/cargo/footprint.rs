//! The footprint: the rectangle (edges parallel to the ship axes) on which a cargo item stands,
//! and the tipping edges around it (`docs/model.md` §4, §6).
//!
//! Without a given footprint, box parts stand on the bounding rectangle of the bottoms of every
//! part at the lowest level: two skids under a box stand on the rectangle that spans both, not
//! on one skid.

use crate::cargo::distribution::UniformBox;
use crate::cargo::plan_coverage::{PlanRectangle, covers};
use crate::quantities::Dimension;
use crate::{ShipPoint, ShipVector};

/// How far apart two bottoms (or a bottom and the contact plane, or two plan edges) may be and
/// still count as one, in m: the 1 mm a drawing's rounding leaves.
pub const CONTACT_TOLERANCE_M: f64 = 0.001;

/// The height of the lowest bottom of `parts`, in m (+∞ without parts).
fn lowest_bottom(parts: &[UniformBox]) -> f64 {
    parts
        .iter()
        .map(UniformBox::bottom_z)
        .fold(f64::INFINITY, f64::min)
}

/// The parts whose bottoms lie within [`CONTACT_TOLERANCE_M`] above `level`.
fn parts_at(parts: &[UniformBox], level: f64) -> impl Iterator<Item = &UniformBox> {
    parts
        .iter()
        .filter(move |part| part.bottom_z() - level <= CONTACT_TOLERANCE_M)
}

/// The contact rectangle of a cargo item: centre `(x_c, y_c)`, contact plane height `z_b`,
/// length along x and breadth along y.
#[derive(Debug, Clone, PartialEq)]
pub struct Footprint {
    center: ShipPoint,
    length: f64,
    breadth: f64,
}

impl Footprint {
    /// A footprint centred on `center` (whose z is the contact plane), in m.
    pub fn new(center: ShipPoint, length: Dimension, breadth: Dimension) -> Self {
        Self {
            center,
            length: length.get(),
            breadth: breadth.get(),
        }
    }

    /// The bottom face of a box.
    pub fn bottom_of(part: &UniformBox) -> Self {
        let center = part.center();
        Self {
            center: ShipPoint::new(center.x, center.y, part.bottom_z()),
            length: part.extents().x,
            breadth: part.extents().y,
        }
    }

    /// The default footprint of box parts: the bounding rectangle of the bottoms of every part
    /// at the lowest level, in the plane of the lowest bottom; `None` without parts.
    pub fn under(parts: &[UniformBox]) -> Option<Self> {
        let contact_z = lowest_bottom(parts);
        let bounds = parts_at(parts, contact_z)
            .map(PlanRectangle::of)
            .reduce(PlanRectangle::bounding)?;
        let (x, y) = bounds.center();
        Some(Self {
            center: ShipPoint::new(x, y, contact_z),
            length: bounds.length(),
            breadth: bounds.breadth(),
        })
    }

    /// Whether this footprint is the whole bottom face of `parts`: it lies in the plane of
    /// their lowest bottom, every part stands within it in plan, and the bottoms of the parts
    /// at the lowest level cover it, each within [`CONTACT_TOLERANCE_M`] (gaps between those
    /// bottoms up to that wide close). Only then does the
    /// deck press on every bit of the plan under the cargo, as the mass-point sum of the twist
    /// friction assumes (`docs/model.md` §5).
    pub fn is_whole_bottom_face_of(&self, parts: &[UniformBox]) -> bool {
        let level = lowest_bottom(parts);
        let own = self.plan().grown_by(CONTACT_TOLERANCE_M);
        let in_plane = (level - self.contact_z()).abs() <= CONTACT_TOLERANCE_M;
        let within = || {
            parts
                .iter()
                .all(|part| own.contains(&PlanRectangle::of(part)))
        };
        // The coverage sweep only for a footprint that passed the cheap checks.
        let covered = || {
            let bottoms: Vec<PlanRectangle> = parts_at(parts, level)
                .map(|part| PlanRectangle::of(part).grown_by(CONTACT_TOLERANCE_M / 2.0))
                .collect();
            covers(&bottoms, &self.plan())
        };
        in_plane && within() && covered()
    }

    fn plan(&self) -> PlanRectangle {
        PlanRectangle::centred(
            (self.center.x, self.center.y),
            self.length / 2.0,
            self.breadth / 2.0,
        )
    }

    /// The centre `(x_c, y_c, z_b)`, in m.
    pub fn center(&self) -> ShipPoint {
        self.center
    }

    /// The height of the contact plane `z_b`, in m.
    pub fn contact_z(&self) -> f64 {
        self.center.z
    }

    /// Its length along x, in m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Its breadth along y, in m.
    pub fn breadth(&self) -> f64 {
        self.breadth
    }

    /// `y_port = y_c + breadth/2`, in m.
    pub fn port_edge_y(&self) -> f64 {
        self.center.y + self.breadth / 2.0
    }

    /// `y_stbd = y_c − breadth/2`, in m.
    pub fn starboard_edge_y(&self) -> f64 {
        self.center.y - self.breadth / 2.0
    }

    /// `x_fwd = x_c + length/2`, in m.
    pub fn forward_edge_x(&self) -> f64 {
        self.center.x + self.length / 2.0
    }

    /// `x_aft = x_c − length/2`, in m.
    pub fn aft_edge_x(&self) -> f64 {
        self.center.x - self.length / 2.0
    }
}

/// The edges about which a cargo item tips (`docs/model.md` §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TippingEdge {
    /// The port edge `y = y_port` (tipping toward port).
    Port,
    /// The starboard edge `y = y_stbd` (tipping toward starboard).
    Starboard,
    /// The forward edge `x = x_fwd` (tipping forward).
    Forward,
    /// The aft edge `x = x_aft` (tipping aft).
    Aft,
}

impl TippingEdge {
    /// Every edge, in the order of the model's tip trends.
    pub const ALL: [TippingEdge; 4] = [
        TippingEdge::Port,
        TippingEdge::Starboard,
        TippingEdge::Forward,
        TippingEdge::Aft,
    ];

    /// Its place in [`TippingEdge::ALL`].
    pub(crate) fn index(self) -> usize {
        match self {
            TippingEdge::Port => 0,
            TippingEdge::Starboard => 1,
            TippingEdge::Forward => 2,
            TippingEdge::Aft => 3,
        }
    }

    /// The point of the edge line nearest to `point` (same coordinate along the edge), in m.
    pub(crate) fn foot(self, footprint: &Footprint, point: &ShipPoint) -> ShipPoint {
        let z = footprint.contact_z();
        match self {
            TippingEdge::Port => ShipPoint::new(point.x, footprint.port_edge_y(), z),
            TippingEdge::Starboard => ShipPoint::new(point.x, footprint.starboard_edge_y(), z),
            TippingEdge::Forward => ShipPoint::new(footprint.forward_edge_x(), point.y, z),
            TippingEdge::Aft => ShipPoint::new(footprint.aft_edge_x(), point.y, z),
        }
    }

    /// The axis (0 = x, 1 = y) across which the cargo tips over this edge, the sign that turns
    /// the moments about it into the edge's overturning sense, and the edge's coordinate on that
    /// axis, in m.
    pub(crate) fn lever_axis(self, footprint: &Footprint) -> (usize, f64, f64) {
        match self {
            TippingEdge::Port => (1, 1.0, footprint.port_edge_y()),
            TippingEdge::Starboard => (1, -1.0, footprint.starboard_edge_y()),
            TippingEdge::Forward => (0, 1.0, footprint.forward_edge_x()),
            TippingEdge::Aft => (0, -1.0, footprint.aft_edge_x()),
        }
    }

    /// The unit vector along which a moment about this edge restores, i.e. holds the cargo
    /// down on its footprint.
    ///
    /// The weight `F = (0, 0, −W)` of a cargo whose centre of gravity `r` stands inside the
    /// footprint, with `e` on the edge:
    ///
    /// ```text
    /// port:      r − e = (0, y − y_port < 0, z − z_b)   ((r − e) × F)_x = (y − y_port)·(−W) > 0   → +x
    /// starboard: r − e = (0, y − y_stbd > 0, z − z_b)   ((r − e) × F)_x = (y − y_stbd)·(−W) < 0   → −x
    /// forward:   r − e = (x − x_fwd < 0, 0, z − z_b)    ((r − e) × F)_y = −(x − x_fwd)·(−W) < 0   → −y
    /// aft:       r − e = (x − x_aft > 0, 0, z − z_b)    ((r − e) × F)_y = −(x − x_aft)·(−W) > 0   → +y
    /// ```
    ///
    /// (`(a × b)_x = a_y·b_z − a_z·b_y`, `(a × b)_y = a_z·b_x − a_x·b_z`.)
    pub fn restoring_sense(self) -> ShipVector {
        match self {
            TippingEdge::Port => ShipVector::x(),
            TippingEdge::Starboard => -ShipVector::x(),
            TippingEdge::Forward => -ShipVector::y(),
            TippingEdge::Aft => ShipVector::y(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::block;

    #[test]
    fn bottom_face_of_the_paper_cargo() {
        // 86 × 22.5 × 4 m centred at (128, −19.5, 35.5): contact plane z = 33.5, port edge
        // y = −19.5 + 11.25 = −8.25, starboard −30.75, forward x = 171, aft 85.
        let footprint =
            Footprint::bottom_of(&block(300.0, [128.0, -19.5, 35.5], [86.0, 22.5, 4.0]));
        assert_eq!(footprint.contact_z(), 33.5);
        assert_eq!(footprint.port_edge_y(), -8.25);
        assert_eq!(footprint.starboard_edge_y(), -30.75);
        assert_eq!(footprint.forward_edge_x(), 171.0);
        assert_eq!(footprint.aft_edge_x(), 85.0);
    }

    #[test]
    fn whole_bottom_face_needs_full_contact_and_no_overhang() {
        let whole = |parts: &[UniformBox]| {
            Footprint::under(parts)
                .unwrap()
                .is_whole_bottom_face_of(parts)
        };
        // A single box stands on all of its bottom face.
        assert!(whole(&[block(1.0, [0.0, 0.0, 1.0], [2.0, 3.0, 2.0])]));
        // A transformer 6 × 2.5 m on a base 8 × 3 m: the base fills the footprint and the
        // transformer stays inside it.
        assert!(whole(&[
            block(100.0, [0.0, 0.0, 3.0], [6.0, 2.5, 3.0]),
            block(20.0, [0.0, 0.0, 0.25], [8.0, 3.0, 0.5]),
        ]));
        // Two 5 × 4.5 m halves of a base, 0.5 mm apart: a gap within 1 mm closes; 3 mm apart
        // it does not.
        assert!(whole(&[
            block(10.0, [-2.50025, 0.0, 0.25], [5.0, 4.5, 0.5]),
            block(10.0, [2.50025, 0.0, 0.25], [5.0, 4.5, 0.5]),
        ]));
        assert!(!whole(&[
            block(10.0, [-2.5015, 0.0, 0.25], [5.0, 4.5, 0.5]),
            block(10.0, [2.5015, 0.0, 0.25], [5.0, 4.5, 0.5]),
        ]));
        // Two skids leave the middle 3.5 m of the 4.5 m breadth open.
        assert!(!whole(&[
            block(5.0, [0.0, 2.0, 0.25], [10.0, 0.5, 0.5]),
            block(5.0, [0.0, -2.0, 0.25], [10.0, 0.5, 0.5]),
            block(190.0, [0.0, 0.0, 2.5], [10.0, 4.5, 4.0]),
        ]));
        // A 3 × 3 m item on a 0.2 × 0.2 m pedestal overhangs its footprint.
        assert!(!whole(&[
            block(1.0, [0.0, 0.0, 0.1], [0.2, 0.2, 0.2]),
            block(499.0, [0.0, 0.0, 1.7], [3.0, 3.0, 3.0]),
        ]));
        // A footprint given below the bottom (on dunnage, say) or smaller than it is not the
        // bottom face.
        let part = block(1.0, [0.0, 0.0, 1.0], [2.0, 3.0, 2.0]);
        let dimension = |value| Dimension::new(value).unwrap();
        let lower = Footprint::new(
            ShipPoint::new(0.0, 0.0, -0.1),
            dimension(2.0),
            dimension(3.0),
        );
        let smaller = Footprint::new(
            ShipPoint::new(0.0, 0.0, 0.0),
            dimension(1.0),
            dimension(3.0),
        );
        assert!(!lower.is_whole_bottom_face_of(std::slice::from_ref(&part)));
        assert!(!smaller.is_whole_bottom_face_of(std::slice::from_ref(&part)));
        assert!(!Footprint::bottom_of(&part).is_whole_bottom_face_of(&[]));
    }
}
