//! The sweep figure: for two swept keys a heat map of one metric with the `linear_valid`
//! boundary on it (the validity map) and the lift-off boundary; for one key a line plot.
//!
//! A metric whose finite values are all positive and span a factor of 100 or more is coloured
//! (or plotted) on a log scale. NaN cells (a diverged engine, an unsettled response) are grey
//! with a cross. The lift-off line is where the largest wheel-to-road gap passes
//! [`LIFT_OFF_GAP_M`].

use super::{Axis, SweepResults};
use crate::plot::{de, draw_legend, Figure};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The sweep figure of a whole sweep's results.
pub struct SweepFigure<'a> {
    /// The scene's name, for the title.
    pub title: &'a str,
    /// The swept axes (one or two), outermost first.
    pub axes: &'a [Axis],
    /// The metric to draw, one of [`super::METRICS`].
    pub metric: &'a str,
    /// The results of every point of the axes, in index order.
    pub results: &'a SweepResults,
}

/// Gap above which the figure draws a wheel as lifted off, m. Finer gaps (contact chatter of
/// a rigid wheel, well under a millimetre for a few milliseconds) still fail the verdict,
/// but a designer looks for the wheel leaving the road.
pub const LIFT_OFF_GAP_M: f64 = 0.001;

const NAN_GREY: RGBColor = RGBColor(190, 190, 190);
const BOUNDARY: RGBColor = RGBColor(0, 0, 0);
const LIFT_OFF: RGBColor = RGBColor(230, 30, 60);

/// The unit of a scene key or a metric, from its name's suffix, for axis labels.
pub fn unit_of(name: &str) -> &'static str {
    let leaf = name.rsplit('.').next().unwrap_or(name);
    const SUFFIXES: &[(&str, &str)] = &[
        ("_kg_m2", "kg·m²"),
        ("_ns_per_m", "N·s/m"),
        ("_n_per_m", "N/m"),
        ("_kmh", "km/h"),
        ("_m_s", "m/s"),
        ("_rad_s", "rad/s"),
        ("_nm", "N·m"),
        ("_hz", "Hz"),
        ("_kg", "kg"),
        ("_us", "µs"),
        ("_deg", "°"),
        ("_rad", "rad"),
        ("_m", "m"),
        ("_s", "s"),
    ];
    if leaf.starts_with("nrmse") {
        return "fraction, 0.05 = 5 %";
    }
    if leaf == "linear_valid" || leaf == "diverged" {
        return "1 yes, 0 no";
    }
    SUFFIXES
        .iter()
        .find(|(s, _)| leaf.ends_with(s))
        .map_or("dimensionless", |(_, u)| u)
}

/// `name (unit)`.
pub fn label_of(name: &str) -> String {
    format!("{name} ({})", unit_of(name))
}

/// Viridis, by linear interpolation between five of its colours; `u` in [0, 1].
fn viridis(u: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let u = if u.is_finite() {
        u.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = u * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// How metric values map to the colour (or the y axis): linear or log10.
#[derive(Clone, Copy)]
struct Scale {
    log: bool,
    lo: f64,
    hi: f64,
}

impl Scale {
    fn of(values: &[f64]) -> Scale {
        let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        let (min, max) = finite
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        if finite.is_empty() {
            return Scale {
                log: false,
                lo: 0.0,
                hi: 1.0,
            };
        }
        let log = min > 0.0 && max / min >= 100.0;
        let (lo, hi) = if log {
            (min.log10(), max.log10())
        } else {
            (min, max)
        };
        if hi > lo {
            Scale { log, lo, hi }
        } else {
            let pad = if lo == 0.0 { 0.5 } else { 0.1 * lo.abs() };
            Scale {
                log,
                lo: lo - pad,
                hi: hi + pad,
            }
        }
    }

    /// The plotted coordinate of a value.
    fn t(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    /// The value of a plotted coordinate.
    fn value(&self, t: f64) -> f64 {
        if self.log {
            10f64.powf(t)
        } else {
            t
        }
    }

    fn unit(&self, v: f64) -> f64 {
        (self.t(v) - self.lo) / (self.hi - self.lo)
    }
}

/// A tick label: three significant digits, no trailing zeros.
fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.2e}");
    }
    let digits = (2 - a.log10().floor() as i32).clamp(0, 6) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Cell edges around sorted-or-not values: midpoints between neighbours, the ends extended
/// by half the neighbouring gap. Returns edges in the values' order (len + 1 of them) and
/// the coordinate range.
fn edges(values: &[f64]) -> Vec<f64> {
    let n = values.len();
    if n == 1 {
        let pad = if values[0] == 0.0 {
            0.5
        } else {
            0.1 * values[0].abs()
        };
        return vec![values[0] - pad, values[0] + pad];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(values[0] - 0.5 * (values[1] - values[0]));
    for w in values.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(values[n - 1] + 0.5 * (values[n - 1] - values[n - 2]));
    e
}

fn span(e: &[f64]) -> std::ops::Range<f64> {
    let (a, b) = (e[0], e[e.len() - 1]);
    if a <= b {
        a..b
    } else {
        b..a
    }
}

impl Figure for SweepFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let points: usize = self.axes.iter().map(|a| a.values.len()).product();
        if self.axes.is_empty() || self.axes.len() > 2 {
            return Err(format!(
                "a sweep figure draws one or two swept keys, not {}",
                self.axes.len()
            ));
        }
        if self.results.rows.len() != points
            || self
                .results
                .rows
                .iter()
                .enumerate()
                .any(|(i, r)| r.index != i)
        {
            return Err("a sweep figure needs the results of every point, in order".into());
        }
        root.fill(&WHITE).map_err(de)?;
        let root = root
            .titled(self.title, ("sans-serif", 26).into_font())
            .map_err(de)?;
        if self.axes.len() == 2 {
            self.heat_map(&root)
        } else {
            self.line_plot(&root)
        }
    }
}

impl SweepFigure<'_> {
    fn caption(&self, scale: &Scale) -> String {
        let log = if scale.log { ", log colour scale" } else { "" };
        format!("{}{log}", label_of(self.metric))
    }

    fn heat_map<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (xa, ya) = (&self.axes[0], &self.axes[1]);
        let (nx, ny) = (xa.values.len(), ya.values.len());
        let values = self.results.metric(self.metric);
        let valid = self.results.metric("linear_valid");
        let gap = self.results.metric("max_lift_off_gap_m");
        let scale = Scale::of(&values);
        let (xe, ye) = (edges(&xa.values), edges(&ya.values));
        let (w, _) = root.dim_in_pixel();
        let (main, side) = root.split_horizontally(w.saturating_sub(260));
        let mut chart = ChartBuilder::on(&main)
            .margin(15)
            .caption(self.caption(&scale), ("sans-serif", 18))
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(span(&xe), span(&ye))
            .map_err(de)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(label_of(&xa.key))
            .y_desc(label_of(&ya.key))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()
            .map_err(de)?;
        let at = |i: usize, j: usize| i * ny + j;
        let cell = |i: usize, j: usize| [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])];
        chart
            .draw_series(
                (0..nx)
                    .flat_map(|i| (0..ny).map(move |j| (i, j)))
                    .map(|(i, j)| {
                        let v = values[at(i, j)];
                        let colour = if v.is_finite() {
                            viridis(scale.unit(v))
                        } else {
                            NAN_GREY
                        };
                        Rectangle::new(cell(i, j), colour.filled())
                    }),
            )
            .map_err(de)?;
        for i in 0..nx {
            for j in 0..ny {
                if !values[at(i, j)].is_finite() {
                    let [(x0, y0), (x1, y1)] = cell(i, j);
                    let style = BLACK.mix(0.5).stroke_width(1);
                    chart
                        .draw_series([
                            PathElement::new(vec![(x0, y0), (x1, y1)], style),
                            PathElement::new(vec![(x0, y1), (x1, y0)], style),
                        ])
                        .map_err(de)?;
                }
            }
        }
        // Boundaries: an edge between two neighbouring cells on different sides.
        let boundary = |flag: &dyn Fn(usize) -> bool| {
            let mut segments = Vec::new();
            for i in 0..nx {
                for j in 0..ny {
                    if i + 1 < nx && flag(at(i, j)) != flag(at(i + 1, j)) {
                        segments.push(vec![(xe[i + 1], ye[j]), (xe[i + 1], ye[j + 1])]);
                    }
                    if j + 1 < ny && flag(at(i, j)) != flag(at(i, j + 1)) {
                        segments.push(vec![(xe[i], ye[j + 1]), (xe[i + 1], ye[j + 1])]);
                    }
                }
            }
            segments
        };
        let lift = boundary(&|k| gap[k] > LIFT_OFF_GAP_M);
        chart
            .draw_series(
                lift.into_iter()
                    .map(|s| PathElement::new(s, LIFT_OFF.stroke_width(3))),
            )
            .map_err(de)?;
        let valid_edge = boundary(&|k| valid[k] == 1.0);
        chart
            .draw_series(
                valid_edge
                    .into_iter()
                    .map(|s| PathElement::new(s, BOUNDARY.stroke_width(4))),
            )
            .map_err(de)?;
        // Valid cells get a dot, so the side of the boundary is plain.
        chart
            .draw_series(
                (0..nx)
                    .flat_map(|i| (0..ny).map(move |j| (i, j)))
                    .filter(|&(i, j)| valid[at(i, j)] == 1.0)
                    .map(|(i, j)| Circle::new((xa.values[i], ya.values[j]), 4, WHITE.filled())),
            )
            .map_err(de)?;
        self.side_panel(&side, &scale)
    }

    fn side_panel<DB: DrawingBackend>(
        &self,
        side: &DrawingArea<DB, Shift>,
        scale: &Scale,
    ) -> Result<(), String> {
        let (_, h) = side.dim_in_pixel();
        let (bar, legend) = side.split_vertically(h * 62 / 100);
        let mut chart = ChartBuilder::on(&bar)
            .margin_top(50)
            .margin_bottom(10)
            .margin_right(150)
            .y_label_area_size(70)
            .build_cartesian_2d(0f64..1f64, scale.lo..scale.hi)
            .map_err(de)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&|t| tick(scale.value(*t)))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(de)?;
        const BANDS: usize = 200;
        let dt = (scale.hi - scale.lo) / BANDS as f64;
        chart
            .draw_series((0..BANDS).map(|k| {
                let t0 = scale.lo + k as f64 * dt;
                Rectangle::new(
                    [(0.0, t0), (1.0, t0 + dt)],
                    viridis((k as f64 + 0.5) / BANDS as f64).filled(),
                )
            }))
            .map_err(de)?;
        bar.draw(&Text::new(
            self.metric.to_string(),
            (10, 20),
            ("sans-serif", 16).into_font(),
        ))
        .map_err(de)?;
        let font = ("sans-serif", 14).into_font();
        let rows: [(&str, u8); 4] = [
            ("linear model valid: boundary", 0),
            ("white dot: linear model valid", 1),
            ("a wheel lifts off > 1 mm", 2),
            ("NaN / diverged", 3),
        ];
        for (k, (text, kind)) in rows.iter().enumerate() {
            let y = 20 + 28 * k as i32;
            match kind {
                0 => legend
                    .draw(&PathElement::new(
                        vec![(10, y), (40, y)],
                        BOUNDARY.stroke_width(4),
                    ))
                    .map_err(de)?,
                1 => legend
                    .draw(&Circle::new((25, y), 4, WHITE.filled()))
                    .and_then(|_| {
                        legend.draw(&Circle::new((25, y), 5, BLACK.mix(0.6).stroke_width(1)))
                    })
                    .map_err(de)?,
                2 => legend
                    .draw(&PathElement::new(
                        vec![(10, y), (40, y)],
                        LIFT_OFF.stroke_width(3),
                    ))
                    .map_err(de)?,
                _ => legend
                    .draw(&Rectangle::new(
                        [(12, y - 8), (38, y + 8)],
                        NAN_GREY.filled(),
                    ))
                    .map_err(de)?,
            }
            legend
                .draw(&Text::new(text.to_string(), (48, y - 8), font.clone()))
                .map_err(de)?;
        }
        Ok(())
    }

    fn line_plot<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let xa = &self.axes[0];
        let values = self.results.metric(self.metric);
        let valid = self.results.metric("linear_valid");
        let scale = Scale::of(&values);
        let pad = 0.06 * (scale.hi - scale.lo);
        let (lo, hi) = (scale.lo - pad, scale.hi + pad);
        let xe = edges(&xa.values);
        let mut chart = ChartBuilder::on(root)
            .margin(15)
            .caption(self.caption(&scale), ("sans-serif", 18))
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(span(&xe), lo..hi)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc(label_of(&xa.key))
            .y_desc(label_of(self.metric))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|t| tick(scale.value(*t)))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        let finite: Vec<(f64, f64, bool)> = xa
            .values
            .iter()
            .zip(&values)
            .zip(&valid)
            .filter(|((_, v), _)| v.is_finite())
            .map(|((&x, &v), &ok)| (x, scale.t(v), ok == 1.0))
            .collect();
        let line = RGBColor(20, 60, 160);
        chart
            .draw_series(LineSeries::new(
                finite.iter().map(|&(x, t, _)| (x, t)),
                line.stroke_width(2),
            ))
            .map_err(de)?;
        let ok = RGBColor(30, 150, 60);
        chart
            .draw_series(
                finite
                    .iter()
                    .filter(|p| p.2)
                    .map(|&(x, t, _)| Circle::new((x, t), 6, ok.filled())),
            )
            .map_err(de)?
            .label("linear model valid")
            .legend(move |(x, y)| Circle::new((x + 12, y), 6, ok.filled()));
        chart
            .draw_series(
                finite
                    .iter()
                    .filter(|p| !p.2)
                    .map(|&(x, t, _)| Cross::new((x, t), 6, LIFT_OFF.stroke_width(3))),
            )
            .map_err(de)?
            .label("linear model not valid")
            .legend(|(x, y)| Cross::new((x + 12, y), 6, LIFT_OFF.stroke_width(3)));
        chart
            .draw_series(
                xa.values
                    .iter()
                    .zip(&values)
                    .filter(|(_, v)| !v.is_finite())
                    .map(|(&x, _)| Cross::new((x, lo + pad * 0.5), 6, NAN_GREY.stroke_width(3))),
            )
            .map_err(de)?
            .label("NaN / diverged")
            .legend(|(x, y)| Cross::new((x + 12, y), 6, NAN_GREY.stroke_width(3)));
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 14)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_from_names() {
        assert_eq!(unit_of("run.speed_kmh"), "km/h");
        assert_eq!(unit_of("obstacle.0.diameter_m"), "m");
        assert_eq!(unit_of("vehicle.front.damping_ns_per_m"), "N·s/m");
        assert_eq!(unit_of("vehicle.front.damping_ratio"), "dimensionless");
        assert_eq!(unit_of("vehicle.pitch_inertia_kg_m2"), "kg·m²");
        assert_eq!(unit_of("lift_off_duration_s"), "s");
        assert_eq!(unit_of("nrmse_pitch"), "fraction, 0.05 = 5 %");
    }

    #[test]
    fn scales_and_edges() {
        let s = Scale::of(&[0.001, 0.5, f64::NAN]);
        assert!(s.log);
        assert!((s.value(s.lo) - 0.001).abs() < 1e-12);
        let s = Scale::of(&[1.0, 2.0]);
        assert!(!s.log && s.unit(1.5) == 0.5);
        assert_eq!(edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
        assert_eq!(tick(0.05), "0.05");
        assert_eq!(tick(20.0), "20");
    }
}
