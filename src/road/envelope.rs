//! The wheel-centre envelope: how high the centre of a rigid wheel of radius r stands when it
//! rolls over the road, as a function of where the centre is along the track.
//!
//! This is what the linear model's "road input" is for a geometric obstacle: not the raw
//! surface h(s), but the path of the wheel centre, which the tyre's size filters. A wheel of
//! radius r over a log of radius R rises 2R over a width 4·sqrt(r·R), with a kink where it
//! first touches the log; over a step it rides on the corner.
//!
//! ## Construction (exact, no contact solver)
//!
//! The wheel centre at track position x rests on the highest support of the surface under it:
//!
//! ```text
//! E(x) = max over surface points (u, h) with |x − u| ≤ r of  h − (r − sqrt(r² − (x − u)²))
//! ```
//!
//! (the *rise* of the centre above its flat-ground height r). For the profile part of the
//! road (every shape but the log) the maximum is taken over
//!
//! - the point straight below the centre, u = x (exact on flat parts),
//! - every breakpoint of every shape (a wall's top corner, a ramp's crest, a pothole's rims),
//!   at the *upper* side of any jump, so that a vertical wall is part of the surface and the
//!   wheel rides on its top corner, exactly,
//! - a grid of [`GRID_POINTS`] points over [x − r, x + r], each grid maximum refined by a
//!   golden-section search to ~1e-12 of r (smooth maxima: bumps, ramps, washboard crests).
//!
//! A log is not a height function where a small wheel meets its lower half, so it is handled
//! by its exact circle distance: while the wheel touches it (|x − c| < 2·sqrt(rR), where a
//! wheel on the ground would overlap it) the centre is r + R from the log's centre,
//! E = R + sqrt((r + R)² − (x − c)²) − r, and the road is the higher of the two supports.
//! For r ≥ R this starts from 0 with a kink. A wheel smaller than the log (r < R) meets it
//! below its equator, which is a wall to a wheel moving forward: the rise jumps by 2(R − r)
//! at first touch. (With a log lying on another obstacle the ground clearance rule is the
//! flat-ground one; the higher support is still taken.)
//!
//! The slope dE/dx comes from the same maximizer (envelope theorem): for a support point u,
//! dE/dx = −(x − u)/sqrt(r² − (x − u)²), and for the log −(x − c)/sqrt((r + R)² − (x − c)²).
//! At a kink (first touch) the one-sided value of the support found is returned. Multiplied by
//! the speed it is the input rate the damper sees, consistent with the height.
//!
//! A wall at least r high (a step up ≥ r, or the far wall of a deep pothole) cannot be rolled
//! over: the rise jumps where the wheel meets the wall's face, and the slope there is reported
//! as 0. The linear model has no meaning there anyway; the engine model shows what happens.

use super::index::ProfileIndex;
use super::Shape;

/// Grid points over the wheel's span 2r used to bracket smooth maxima.
pub const GRID_POINTS: usize = 256;

/// An error building an envelope.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvelopeError {
    /// The wheel radius is not a positive finite number.
    #[error("wheel radius {0} m: it must be a positive finite number")]
    BadRadius(f64),
}

/// The envelope of the road under a wheel of one radius.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    /// Wheel radius r, m.
    radius_m: f64,
    /// Profile shapes (everything but circles), indexed along the track.
    profile: ProfileIndex,
    /// Logs: (centre s, radius), m.
    circles: Vec<(f64, f64)>,
    /// Breakpoints of the profile (jumps and kinks), m, sorted.
    breakpoints: Vec<f64>,
}

/// The wheel-centre rise at one position and the support that holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Support {
    /// Rise of the wheel centre above its flat-ground height, m.
    pub rise_m: f64,
    /// dE/ds, the slope of the rise along the track (m/m).
    pub slope: f64,
    /// Track position of the contact point, m (for a log: where the log's surface is touched).
    pub contact_s_m: f64,
}

impl Envelope {
    /// The envelope of `shapes` (a road's shapes, see [`super::Road`]) for a wheel of
    /// `wheel_radius_m`.
    pub fn new(shapes: &[Shape], wheel_radius_m: f64) -> Result<Envelope, EnvelopeError> {
        if !(wheel_radius_m.is_finite() && wheel_radius_m > 0.0) {
            return Err(EnvelopeError::BadRadius(wheel_radius_m));
        }
        let mut profile = Vec::new();
        let mut circles = Vec::new();
        let mut breakpoints = Vec::new();
        for shape in shapes {
            match *shape {
                Shape::Circle {
                    centre_s_m,
                    radius_m,
                } => circles.push((centre_s_m, radius_m)),
                _ => {
                    let (a, b) = shape.extent_s_m();
                    breakpoints.push(a);
                    if b != a {
                        breakpoints.push(b);
                    }
                    profile.push(shape.clone());
                }
            }
        }
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
        Ok(Envelope {
            radius_m: wheel_radius_m,
            profile: ProfileIndex::new(profile),
            circles,
            breakpoints,
        })
    }

    /// The wheel radius, m.
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// Rise of the wheel centre at track position `s_m`, m.
    pub fn rise_m(&self, s_m: f64) -> f64 {
        self.support(s_m).rise_m
    }

    /// Rise, slope and contact point of the wheel centre at track position `s_m`.
    pub fn support(&self, s_m: f64) -> Support {
        let mut best = self.profile_support(s_m);
        for &(c, big_r) in &self.circles {
            let reach = self.radius_m + big_r;
            let dx = s_m - c;
            // The wheel on the ground clears the log while |dx| ≥ 2·sqrt(rR); inside, its
            // centre is on the upper arc of radius r + R (for r < R it jumps there: a wall).
            if dx * dx < 4.0 * self.radius_m * big_r {
                let root = (reach * reach - dx * dx).sqrt();
                let rise = big_r + root - self.radius_m;
                if rise > best.rise_m {
                    best = Support {
                        rise_m: rise,
                        slope: if root > 0.0 { -dx / root } else { 0.0 },
                        contact_s_m: c + dx * big_r / reach,
                    };
                }
            }
        }
        best
    }

    /// Height of the profile (all shapes but logs) at `u`, m, summing the shapes `near` (a
    /// superset of those non-zero at `u`, in the road's order).
    fn profile_height(&self, near: &[usize], u: f64) -> f64 {
        let shapes = self.profile.shapes();
        let h: f64 = near.iter().map(|&i| shapes[i].height_m(u)).sum();
        if h == 0.0 {
            0.0
        } else {
            h
        }
    }

    /// The profile's highest value at `u` counting both sides of any jump there, m (the
    /// shapes `near` as in [`Envelope::profile_height`], for u and its one-sided limits).
    fn profile_upper(&self, near: &[usize], u: f64) -> f64 {
        let eps = 1e-9 * u.abs().max(1.0);
        let mut left = 0.0;
        let mut mid = 0.0;
        let mut right = 0.0;
        for s in near.iter().map(|&i| &self.profile.shapes()[i]) {
            let h = s.height_m(u);
            mid += h;
            match s {
                // Piecewise-constant shapes with vertical walls: one-sided limits.
                Shape::Step { .. } | Shape::Pothole { .. } => {
                    left += s.height_m(u - eps);
                    right += s.height_m(u + eps);
                }
                _ => {
                    left += h;
                    right += h;
                }
            }
        }
        f64::max(mid, f64::max(left, right))
    }

    /// Drop of a wheel's lowest point below its centre's flat-ground height at horizontal
    /// offset `d` from the centre: r − sqrt(r² − d²), stable for small d.
    fn sag(&self, d: f64) -> f64 {
        let r = self.radius_m;
        let root = (r * r - d * d).max(0.0).sqrt();
        d * d / (r + root)
    }

    fn slope_at(&self, x: f64, u: f64) -> f64 {
        let r = self.radius_m;
        let d = x - u;
        let root2 = r * r - d * d;
        if root2 > (1e-12 * r) * (1e-12 * r) && d.abs() < r * (1.0 - 1e-12) {
            -d / root2.sqrt()
        } else {
            0.0
        }
    }

    fn profile_support(&self, x: f64) -> Support {
        let r = self.radius_m;
        let (lo, hi) = (x - r, x + r);
        // Outside every shape's varying part (grown by the wheel) the profile is constant.
        if !self.profile.varies_within(lo, hi) {
            let here = self.profile.contributing(x, x);
            return Support {
                rise_m: self.profile_height(&here, x),
                slope: 0.0,
                contact_s_m: x,
            };
        }
        let eps = 1e-9 * lo.abs().max(hi.abs()).max(1.0);
        let near = self.profile.contributing(lo - eps, hi + eps);
        let g = |u: f64| self.profile_height(&near, u) - self.sag(x - u);
        let mut best = Support {
            rise_m: self.profile_upper(&near, x),
            slope: 0.0,
            contact_s_m: x,
        };
        let consider = |u: f64, value: f64, best: &mut Support| {
            if value > best.rise_m {
                *best = Support {
                    rise_m: value,
                    slope: self.slope_at(x, u),
                    contact_s_m: u,
                };
            }
        };
        let first = self.breakpoints.partition_point(|&b| b < lo);
        for &b in self.breakpoints[first..].iter().take_while(|&&b| b <= hi) {
            consider(b, self.profile_upper(&near, b) - self.sag(x - b), &mut best);
        }
        // Grid, then golden-section refinement of every grid local maximum.
        let n = GRID_POINTS;
        let step = (hi - lo) / n as f64;
        let values: Vec<f64> = (0..=n).map(|i| g(lo + step * i as f64)).collect();
        for i in 0..=n {
            let v = values[i];
            let left = if i > 0 {
                values[i - 1]
            } else {
                f64::NEG_INFINITY
            };
            let right = if i < n {
                values[i + 1]
            } else {
                f64::NEG_INFINITY
            };
            if v >= left && v >= right {
                let a = lo + step * (i.max(1) - 1) as f64;
                let b = lo + step * (i + 1).min(n) as f64;
                let (u, value) = golden_max(&g, a, b, 1e-12 * r);
                let (u, value) = if value >= v {
                    (u, value)
                } else {
                    (lo + step * i as f64, v)
                };
                consider(u, value, &mut best);
            }
        }
        best
    }

    /// The first track position in [`from_s_m`, `to_s_m`] where the rise departs from zero,
    /// to ~1e-12 m, scanning in steps of r/512 and bisecting the first bracket. `None` if it
    /// stays zero there.
    ///
    /// Stretches over which the road is constant within the wheel's reach are skipped (the
    /// rise cannot change there), so obstacles kilometres apart, or a measured profile's
    /// kilometres of zeros, cost a step each, not millions. Every step advances (a tiny
    /// wheel far down the road once stepped by less than the spacing of f64 and never
    /// ended), and where shapes cancel (a rise held at 0 while they vary) the step doubles
    /// after every [`SCAN_STEPS_PER_DOUBLING`] steps, so that the scan stays bounded.
    pub fn first_departure_s_m(&self, from_s_m: f64, to_s_m: f64) -> Option<f64> {
        if self.rise_m(from_s_m) != 0.0 {
            return Some(from_s_m);
        }
        let (first, last) = self.support_span_s_m()?;
        let to_s_m = to_s_m.min(last);
        let fine = self.radius_m / 512.0;
        let mut step = fine;
        // Before the first shape the rise is zero: start the scan a step before it.
        let mut a = from_s_m.max(first - step);
        let mut steps = 0;
        while a < to_s_m {
            if let Some(next) = self.quiet_until(a).filter(|&n| n - fine > a) {
                (a, step, steps) = (next - fine, fine, 0);
                continue;
            }
            // At least one f64 spacing past `a` (ε·|a| is one or two; MSRV 1.85 has no next_up).
            let b = (a + step)
                .min(to_s_m)
                .max(a + f64::EPSILON * a.abs().max(f64::MIN_POSITIVE));
            if self.rise_m(b) != 0.0 {
                let (mut lo, mut hi) = (a, b);
                // Relative to the position, and at most 200 halvings (below f64 spacing).
                for _ in 0..200 {
                    if hi - lo <= 1e-12 * hi.abs().max(1.0) {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    if self.rise_m(mid) != 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                return Some(lo);
            }
            a = b;
            steps += 1;
            if steps % SCAN_STEPS_PER_DOUBLING == 0 {
                step *= 2.0;
            }
        }
        None
    }

    /// Where something next comes within the wheel's reach of a centre at `x`, m, if the
    /// road is constant within reach of `x`: the profile constant over [x − r, x + r] and no
    /// log in reach, so the rise stays what it is at `x` until then. `None` also if nothing
    /// comes at all.
    fn quiet_until(&self, x: f64) -> Option<f64> {
        let r = self.radius_m;
        let mut next = self.profile.constant_until(x - r, x + r)?.map(|s| s - r);
        for &(c, big_r) in &self.circles {
            let (lo, hi) = (c - big_r - r, c + big_r + r);
            if lo <= x && x <= hi {
                return None;
            }
            if lo > x {
                next = Some(next.map_or(lo, |n| n.min(lo)));
            }
        }
        next
    }
}

/// Steps of [`Envelope::first_departure_s_m`]'s scan at one step length while the road
/// varies within reach and the rise stays 0 (10 000 fine steps are 5.7 m for the paper's
/// 0.29 m wheel; a real departure comes within 1024).
pub const SCAN_STEPS_PER_DOUBLING: usize = 10_000;

impl Envelope {
    /// Where the rise can be non-zero, m: from the first shape's start less the wheel's reach
    /// to the last shape's end plus it; `None` for a flat road.
    fn support_span_s_m(&self) -> Option<(f64, f64)> {
        let r = self.radius_m;
        let profile = self.profile.span_s_m().map(|(a, b)| (a - r, b + r));
        let circles = self
            .circles
            .iter()
            .map(|&(c, big_r)| (c - big_r - r, c + big_r + r));
        profile
            .into_iter()
            .chain(circles)
            .reduce(|x, y| (x.0.min(y.0), x.1.max(y.1)))
    }
}

/// Most golden-section steps: each shrinks the bracket by 0.618, so 200 take any bracket
/// below the f64 spacing of its ends.
const MAX_GOLDEN_STEPS: usize = 200;

/// Golden-section search for the maximum of `f` on [a, b], to a bracket of `tol` or of a few
/// f64 spacings of its ends, whichever is larger (far down the road an absolute `tol` can be
/// finer than f64 resolves), and at most [`MAX_GOLDEN_STEPS`] steps.
fn golden_max(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let tol = tol.max(4.0 * f64::EPSILON * a.abs().max(b.abs()));
    let mut c = b - INV_PHI * (b - a);
    let mut d = a + INV_PHI * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..MAX_GOLDEN_STEPS {
        if b - a <= tol {
            break;
        }
        if fc >= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - INV_PHI * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + INV_PHI * (b - a);
            fd = f(d);
        }
    }
    let u = 0.5 * (a + b);
    (u, f(u))
}
