//! The profile's shapes indexed along the track, so that the height at a point costs the
//! shapes near it, not every shape of the road.
//!
//! A shape is non-zero only within its extent, except the two that keep their height after
//! it: a step (from its start on) and a ramp (level at its height after its end). Summing the
//! contributing shapes in the road's order gives what a plain sum over every shape would, to
//! the bit: the others add only +0.0.

use super::Shape;

/// Profile shapes and their extents, sorted for interval queries.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ProfileIndex {
    /// The shapes, in the road's order.
    shapes: Vec<Shape>,
    /// Shape indices sorted by extent start.
    by_start: Vec<usize>,
    /// Each shape's extent (start, end), m, indexed like `shapes`.
    extents: Vec<(f64, f64)>,
    /// The largest extent end among `by_start[..=k]`, m: an interval query scans back from
    /// the last start before its end until no earlier shape can reach it.
    max_end: Vec<f64>,
    /// Shapes that keep a height after their extent (steps, ramps), in the road's order.
    lasting: Vec<usize>,
    /// Each shape's stretches of constant height (runs of equal samples), m, sorted; empty
    /// for the analytic shapes, which vary all over their extent.
    constant_runs: Vec<Vec<(f64, f64)>>,
}

/// Fewest equal samples in a row that [`ProfileIndex`] keeps as a constant run: shorter
/// runs cost the envelope's scan less than their bookkeeping.
const MIN_CONSTANT_RUN: usize = 16;

/// The stretches, m, over which a sampled profile is constant: runs of at least
/// [`MIN_CONSTANT_RUN`] equal samples.
fn constant_runs(shape: &Shape) -> Vec<(f64, f64)> {
    let Shape::Samples {
        start_s_m,
        dx_m,
        ref heights,
    } = *shape
    else {
        return Vec::new();
    };
    let mut runs = Vec::new();
    let mut j = 0;
    while j < heights.len() {
        let k = j + heights[j..]
            .iter()
            .take_while(|&&h| h == heights[j])
            .count()
            - 1;
        if k - j + 1 >= MIN_CONSTANT_RUN {
            runs.push((start_s_m + dx_m * j as f64, start_s_m + dx_m * k as f64));
        }
        j = k + 1;
    }
    runs
}

impl ProfileIndex {
    /// The index of `shapes` (no circles: those are not height profiles).
    pub(crate) fn new(shapes: Vec<Shape>) -> ProfileIndex {
        let extents: Vec<(f64, f64)> = shapes.iter().map(Shape::extent_s_m).collect();
        let mut by_start: Vec<usize> = (0..shapes.len()).collect();
        by_start.sort_by(|&a, &b| extents[a].0.total_cmp(&extents[b].0));
        let mut max_end = Vec::with_capacity(by_start.len());
        for &i in &by_start {
            let prev = max_end.last().copied().unwrap_or(f64::NEG_INFINITY);
            max_end.push(f64::max(prev, extents[i].1));
        }
        let lasting = (0..shapes.len())
            .filter(|&i| matches!(shapes[i], Shape::Step { .. } | Shape::Ramp { .. }))
            .collect();
        let constant_runs = shapes.iter().map(constant_runs).collect();
        ProfileIndex {
            shapes,
            by_start,
            extents,
            max_end,
            lasting,
            constant_runs,
        }
    }

    /// The shapes, in the road's order.
    pub(crate) fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// Indices of the shapes whose extent meets [`lo`, `hi`], in the road's order.
    pub(crate) fn overlapping(&self, lo: f64, hi: f64) -> Vec<usize> {
        let mut k = self.by_start.partition_point(|&i| self.extents[i].0 <= hi);
        let mut out = Vec::new();
        while k > 0 && self.max_end[k - 1] >= lo {
            k -= 1;
            let i = self.by_start[k];
            if self.extents[i].1 >= lo {
                out.push(i);
            }
        }
        out.sort_unstable();
        out
    }

    /// From the first shape's start to the last one's end, m; `None` without shapes.
    pub(crate) fn span_s_m(&self) -> Option<(f64, f64)> {
        let first = self.by_start.first().map(|&i| self.extents[i].0)?;
        Some((first, *self.max_end.last()?))
    }

    /// Whether any shape varies within [`lo`, `hi`] (outside every extent the profile is flat).
    pub(crate) fn varies_within(&self, lo: f64, hi: f64) -> bool {
        let k = self.by_start.partition_point(|&i| self.extents[i].0 <= hi);
        (0..k)
            .rev()
            .take_while(|&j| self.max_end[j] >= lo)
            .any(|j| self.extents[self.by_start[j]].1 >= lo)
    }

    /// If the profile is constant over [`lo`, `hi`] (no shape's extent meets it, or only
    /// within a constant run), where it may next change past `hi`, m: `Some(None)` if it
    /// never does. `None` if it may vary within [`lo`, `hi`].
    pub(crate) fn constant_until(&self, lo: f64, hi: f64) -> Option<Option<f64>> {
        let k = self.by_start.partition_point(|&i| self.extents[i].0 <= hi);
        let mut next = self.by_start.get(k).map(|&i| self.extents[i].0);
        for i in self.overlapping(lo, hi) {
            let runs = &self.constant_runs[i];
            let r = runs.partition_point(|&(a, _)| a <= lo).checked_sub(1)?;
            let end = runs[r].1;
            if end < hi {
                return None;
            }
            next = Some(next.map_or(end, |n| n.min(end)));
        }
        Some(next)
    }

    /// Indices of the shapes that can be non-zero anywhere in [`lo`, `hi`], in the road's
    /// order: those whose extent meets it and the lasting ones that began before it.
    pub(crate) fn contributing(&self, lo: f64, hi: f64) -> Vec<usize> {
        let mut out = self.overlapping(lo, hi);
        let before = self
            .lasting
            .iter()
            .copied()
            .filter(|&i| self.extents[i].1 < lo);
        out.extend(before);
        out.sort_unstable();
        out.dedup();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_index_sums_the_shapes_a_plain_sum_would() {
        let mut shapes = Vec::new();
        for k in 0..200 {
            shapes.push(Shape::Haversine {
                start_s_m: 0.7 * k as f64,
                height_m: 0.01 * (k % 7) as f64,
                length_m: 1.3,
            });
        }
        shapes.push(Shape::Step {
            start_s_m: 20.0,
            height_m: 0.05,
        });
        shapes.push(Shape::Ramp {
            start_s_m: 40.0,
            height_m: -0.03,
            length_m: 4.0,
        });
        shapes.push(Shape::Pothole {
            start_s_m: 60.0,
            depth_m: 0.1,
            length_m: 0.5,
        });
        let index = ProfileIndex::new(shapes.clone());
        for j in 0..20_000 {
            let u = -5.0 + 0.0077 * j as f64;
            let plain: f64 = shapes.iter().map(|s| s.height_m(u)).sum();
            let indexed: f64 = index
                .contributing(u, u)
                .into_iter()
                .map(|i| shapes[i].height_m(u))
                .sum();
            assert_eq!((indexed + 0.0).to_bits(), (plain + 0.0).to_bits(), "at {u}");
        }
        assert!(index.varies_within(59.9, 60.1) && !index.varies_within(-3.0, -1.0));
    }
}
