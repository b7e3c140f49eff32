//! Thick lines that read as smooth curves.
//!
//! plotters strokes a thick line by offsetting every vertex of the path at integer pixels,
//! without joins. A series sampled at 1 ms puts several samples in each pixel column, so the
//! offset directions jump from vertex to vertex and a smooth trace looks jagged, like solver
//! noise. [`smooth_line`] first keeps only the samples the drawing needs (Ramer–Douglas–Peucker
//! on the points in pixels, to [`TOLERANCE_PX`]), so vertices lie pixels apart and the offsets
//! follow the curve, and rounds the sharp turns that remain with a disc at each.

use super::de;
use plotters::coord::ranged1d::Ranged;
use plotters::prelude::*;

/// Largest distance, in pixels, between the drawn line and a sample left out of it.
pub const TOLERANCE_PX: f64 = 0.25;

/// Turns sharper than this (the angle between successive segments, rad) get a round join.
const ROUND_JOIN_RAD: f64 = 0.35;

/// Subpixel steps used to place the points (the axes map to integers).
const SUBPIXEL: i32 = 16;

/// A chart on axes of numbers.
type NumberChart<'a, DB, X, Y> = ChartContext<'a, DB, Cartesian2d<X, Y>>;

/// Draws `points` (data coordinates; non-finite ones are left out) on `chart` as a smooth line
/// of `color` and `width` pixels, with `label` in the legend if given.
pub(crate) fn smooth_line<'a, DB, X, Y>(
    chart: &mut NumberChart<'a, DB, X, Y>,
    points: impl IntoIterator<Item = (f64, f64)>,
    color: RGBColor,
    width: u32,
    label: Option<&str>,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let data: Vec<(f64, f64)> = points
        .into_iter()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let px = to_pixels(chart, &data);
    let keep = simplify(&px, TOLERANCE_PX);
    let path: Vec<(f64, f64)> = keep.iter().map(|&k| data[k]).collect();
    let anno = chart
        .draw_series(std::iter::once(PathElement::new(
            path.clone(),
            color.stroke_width(width),
        )))
        .map_err(de)?;
    if let Some(label) = label {
        anno.label(label).legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(width.max(3)))
        });
    }
    if width > 2 {
        let joins = sharp_turns(&keep.iter().map(|&k| px[k]).collect::<Vec<_>>());
        chart
            .draw_series(
                joins
                    .into_iter()
                    .map(|j| Circle::new(path[j], width / 2, color.filled())),
            )
            .map_err(de)?;
    }
    Ok(())
}

/// The points' positions in pixels, in [`SUBPIXEL`] steps.
fn to_pixels<DB, X, Y>(chart: &NumberChart<'_, DB, X, Y>, data: &[(f64, f64)]) -> Vec<(f64, f64)>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let spec = chart.as_coord_spec();
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let s = f64::from(SUBPIXEL);
    let xl = (xr.start * SUBPIXEL, xr.end * SUBPIXEL);
    let yl = (yr.end * SUBPIXEL, yr.start * SUBPIXEL);
    data.iter()
        .map(|(x, y)| {
            (
                f64::from(spec.x_spec().map(x, xl)) / s,
                f64::from(spec.y_spec().map(y, yl)) / s,
            )
        })
        .collect()
}

/// The indices of `p` that Ramer–Douglas–Peucker keeps at `tolerance`: every left-out point
/// lies within `tolerance` of the segment between the kept points around it. First and last
/// are always kept; the result is in order.
pub(crate) fn simplify(p: &[(f64, f64)], tolerance: f64) -> Vec<usize> {
    if p.len() < 3 {
        return (0..p.len()).collect();
    }
    let mut keep = vec![false; p.len()];
    keep[0] = true;
    keep[p.len() - 1] = true;
    let mut stack = vec![(0, p.len() - 1)];
    while let Some((a, b)) = stack.pop() {
        let far = (a + 1..b)
            .map(|k| (k, distance(p[k], p[a], p[b])))
            .max_by(|u, v| u.1.total_cmp(&v.1));
        if let Some((k, d)) = far {
            if d > tolerance {
                keep[k] = true;
                stack.push((a, k));
                stack.push((k, b));
            }
        }
    }
    (0..p.len()).filter(|&k| keep[k]).collect()
}

/// Distance from `q` to the segment `a`–`b`.
fn distance(q: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((q.0 - a.0) * dx + (q.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((q.0 - a.0 - t * dx).powi(2) + (q.1 - a.1 - t * dy).powi(2)).sqrt()
}

/// The inner vertices of the path `p` where it turns by more than [`ROUND_JOIN_RAD`].
fn sharp_turns(p: &[(f64, f64)]) -> Vec<usize> {
    (1..p.len().saturating_sub(1))
        .filter(|&k| {
            let u = (p[k].0 - p[k - 1].0, p[k].1 - p[k - 1].1);
            let v = (p[k + 1].0 - p[k].0, p[k + 1].1 - p[k].1);
            let turn = (u.0 * v.1 - u.1 * v.0).atan2(u.0 * v.0 + u.1 * v.1);
            turn.abs() > ROUND_JOIN_RAD
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simplify_keeps_corners_and_drops_collinear_points() {
        let line: Vec<(f64, f64)> = (0..=10).map(|k| (k as f64, 0.0)).collect();
        assert_eq!(simplify(&line, 0.25), vec![0, 10]);
        let corner = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (2.0, 2.0)];
        assert_eq!(simplify(&corner, 0.25), vec![0, 2, 4]);
        // A wiggle smaller than the tolerance goes, a larger one stays.
        let wiggle = [(0.0, 0.0), (1.0, 0.2), (2.0, 0.0), (3.0, 1.0), (4.0, 0.0)];
        assert_eq!(simplify(&wiggle, 0.25), vec![0, 2, 3, 4]);
        assert_eq!(sharp_turns(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0)]), vec![1]);
        assert!(sharp_turns(&[(0.0, 0.0), (2.0, 0.0), (4.0, 0.1)]).is_empty());
    }
}
