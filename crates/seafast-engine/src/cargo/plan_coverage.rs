//! Axis-aligned rectangles in plan, and whether a set of them covers another: the test that
//! the bottoms of a composite's lowest parts fill its footprint (`docs/model.md` §4–§5).
//!
//! Coverage is decided by the area of the union, swept along x over a segment tree of the
//! rectangles' y edges: O(n log n) for n rectangles, so a composite of many parts costs no more
//! than reading it.

use crate::cargo::distribution::UniformBox;

/// An axis-aligned rectangle in plan: `x` from `x[0]` to `x[1]`, `y` from `y[0]` to `y[1]`, in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRectangle {
    x: [f64; 2],
    y: [f64; 2],
}

impl PlanRectangle {
    /// The plan of a box part.
    pub fn of(part: &UniformBox) -> Self {
        let (center, half) = (part.center(), part.extents() / 2.0);
        Self::centred((center.x, center.y), half.x, half.y)
    }

    /// The rectangle centred on `(x, y)` with half its length and half its breadth, in m.
    pub fn centred((x, y): (f64, f64), half_length: f64, half_breadth: f64) -> Self {
        Self {
            x: [x - half_length, x + half_length],
            y: [y - half_breadth, y + half_breadth],
        }
    }

    /// The smallest rectangle holding both.
    pub fn bounding(self, other: Self) -> Self {
        Self {
            x: [self.x[0].min(other.x[0]), self.x[1].max(other.x[1])],
            y: [self.y[0].min(other.y[0]), self.y[1].max(other.y[1])],
        }
    }

    /// The same rectangle grown by `margin` on every side, in m.
    pub fn grown_by(self, margin: f64) -> Self {
        Self {
            x: [self.x[0] - margin, self.x[1] + margin],
            y: [self.y[0] - margin, self.y[1] + margin],
        }
    }

    /// Its centre `(x, y)`, in m.
    pub fn center(&self) -> (f64, f64) {
        ((self.x[0] + self.x[1]) / 2.0, (self.y[0] + self.y[1]) / 2.0)
    }

    /// Its extent along x, in m.
    pub fn length(&self) -> f64 {
        self.x[1] - self.x[0]
    }

    /// Its extent along y, in m.
    pub fn breadth(&self) -> f64 {
        self.y[1] - self.y[0]
    }

    /// Whether `other` lies inside it (edges may touch).
    pub fn contains(&self, other: &Self) -> bool {
        self.x[0] <= other.x[0]
            && other.x[1] <= self.x[1]
            && self.y[0] <= other.y[0]
            && other.y[1] <= self.y[1]
    }

    /// Its part inside `bounds`, if any area is left.
    fn clipped_to(&self, bounds: &Self) -> Option<Self> {
        let clipped = Self {
            x: [self.x[0].max(bounds.x[0]), self.x[1].min(bounds.x[1])],
            y: [self.y[0].max(bounds.y[0]), self.y[1].min(bounds.y[1])],
        };
        (clipped.length() > 0.0 && clipped.breadth() > 0.0).then_some(clipped)
    }
}

/// Whether the union of `rectangles` covers all of `target` (to 1e-9 of its area).
pub fn covers(rectangles: &[PlanRectangle], target: &PlanRectangle) -> bool {
    let clipped: Vec<PlanRectangle> = rectangles
        .iter()
        .filter_map(|rectangle| rectangle.clipped_to(target))
        .collect();
    let area = target.length() * target.breadth();
    union_area(&clipped) >= area * (1.0 - 1e-9)
}

/// The area of the union of `rectangles`, in m².
fn union_area(rectangles: &[PlanRectangle]) -> f64 {
    let mut edges: Vec<f64> = rectangles.iter().flat_map(|r| r.y).collect();
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    if edges.len() < 2 {
        return 0.0;
    }
    // Each rectangle enters the sweep at its x[0] and leaves at its x[1].
    let mut events: Vec<(f64, i32, usize, usize)> = Vec::with_capacity(2 * rectangles.len());
    for rectangle in rectangles {
        let index = |y: f64| edges.partition_point(|edge| *edge < y);
        let (low, high) = (index(rectangle.y[0]), index(rectangle.y[1]));
        events.push((rectangle.x[0], 1, low, high));
        events.push((rectangle.x[1], -1, low, high));
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut tree = CoverTree::new(edges);
    let mut area = 0.0;
    let mut previous_x = events[0].0;
    for (x, change, low, high) in events {
        area += tree.covered_length() * (x - previous_x);
        tree.add(low, high, change);
        previous_x = x;
    }
    area
}

/// A segment tree over the intervals between consecutive y edges, holding how many
/// rectangles cover each node whole and the length of y covered below it.
struct CoverTree {
    edges: Vec<f64>,
    count: Vec<i32>,
    covered: Vec<f64>,
}

impl CoverTree {
    fn new(edges: Vec<f64>) -> Self {
        let nodes = 4 * edges.len();
        Self {
            edges,
            count: vec![0; nodes],
            covered: vec![0.0; nodes],
        }
    }

    fn covered_length(&self) -> f64 {
        self.covered[1]
    }

    /// Adds `change` to the cover count of the y range from edge `low` to edge `high`.
    fn add(&mut self, low: usize, high: usize, change: i32) {
        let intervals = self.edges.len() - 1;
        self.update(1, 0, intervals, low, high, change);
    }

    fn update(
        &mut self,
        node: usize,
        from: usize,
        to: usize,
        low: usize,
        high: usize,
        change: i32,
    ) {
        if high <= from || to <= low {
            return;
        }
        if low <= from && to <= high {
            self.count[node] += change;
        } else {
            let middle = (from + to) / 2;
            self.update(2 * node, from, middle, low, high, change);
            self.update(2 * node + 1, middle, to, low, high, change);
        }
        self.covered[node] = if self.count[node] > 0 {
            self.edges[to] - self.edges[from]
        } else if to - from == 1 {
            0.0
        } else {
            self.covered[2 * node] + self.covered[2 * node + 1]
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn rectangle(x: [f64; 2], y: [f64; 2]) -> PlanRectangle {
        PlanRectangle { x, y }
    }

    #[test]
    fn union_area_counts_overlaps_once() {
        // Two 4 × 2 rectangles overlapping in a 2 × 2 square: 8 + 8 − 4 = 12 m²; a third one
        // inside the first adds nothing.
        let rectangles = [
            rectangle([0.0, 4.0], [0.0, 2.0]),
            rectangle([2.0, 6.0], [0.0, 2.0]),
            rectangle([1.0, 2.0], [0.5, 1.5]),
        ];
        assert_relative_eq!(union_area(&rectangles), 12.0, epsilon = 1e-12);
        // An L of a 3 × 1 and a 1 × 3 sharing a unit corner square: 3 + 3 − 1 = 5 m².
        let l_shape = [
            rectangle([0.0, 3.0], [0.0, 1.0]),
            rectangle([0.0, 1.0], [0.0, 3.0]),
        ];
        assert_relative_eq!(union_area(&l_shape), 5.0, epsilon = 1e-12);
    }

    #[test]
    fn tiles_cover_their_rectangle_and_a_gap_does_not() {
        let target = rectangle([0.0, 10.0], [-2.25, 2.25]);
        // Four 2.5 m long tiles in a row fill 10 m.
        let tiles: Vec<PlanRectangle> = (0..4)
            .map(|i| rectangle([2.5 * f64::from(i), 2.5 * f64::from(i + 1)], [-2.25, 2.25]))
            .collect();
        assert!(covers(&tiles, &target));
        // Two skids along the sides leave the middle uncovered.
        let skids = [
            rectangle([0.0, 10.0], [1.75, 2.25]),
            rectangle([0.0, 10.0], [-2.25, -1.75]),
        ];
        assert!(!covers(&skids, &target));
        assert!(!covers(&[], &target));
    }
}
