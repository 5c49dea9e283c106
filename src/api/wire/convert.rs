//! Conversions between engine values and wire types.

use super::Coordinates;

impl From<seafast_engine::ShipVector> for Coordinates {
    fn from(vector: seafast_engine::ShipVector) -> Self {
        Self {
            x: vector.x,
            y: vector.y,
            z: vector.z,
        }
    }
}

impl From<seafast_engine::ShipPoint> for Coordinates {
    fn from(point: seafast_engine::ShipPoint) -> Self {
        point.coords.into()
    }
}
