//! The footprint: the rectangle (edges parallel to the ship axes) on which a cargo item stands,
//! and the tipping edges around it (`docs/model.md` §4, §6).

use super::ShipPoint;
use super::distribution::UniformBox;
use super::quantities::Dimension;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::distribution::tests::block;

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
}
