//! The report's figures (besides [`crate::plot::CompareFigure`], which it reuses).

use crate::comfort;
use crate::linear::frf::FrequencyResponse;
use crate::linear::Mode;
use crate::plot::{de, draw_legend, Figure};
use crate::vehicle::Vehicle;
use plotters::coord::Shift;
use plotters::prelude::*;

const BLUE: RGBColor = RGBColor(20, 60, 160);
const ORANGE: RGBColor = RGBColor(220, 90, 20);
const GREEN: RGBColor = RGBColor(30, 150, 60);

fn range(data: &[&[f64]]) -> (f64, f64) {
    let (lo, hi) = data
        .iter()
        .flat_map(|d| d.iter())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(1e-9);
    (lo - pad, hi + pad)
}

/// Each mode's shape: the body line at its two extremes about the static line, the axles and
/// the oscillation centre (node), in the x–y plane (x forward).
pub struct ModeShapesFigure<'a> {
    /// The car.
    pub vehicle: &'a Vehicle,
    /// Its undamped modes.
    pub modes: &'a [Mode],
}

impl Figure for ModeShapesFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let panels = root.split_evenly((1, self.modes.len().max(1)));
        let (lf, lr) = (
            self.vehicle.front.cg_distance_m,
            self.vehicle.rear.cg_distance_m,
        );
        for (panel, m) in panels.iter().zip(self.modes) {
            let (y, theta) = (m.shape[0], m.shape[1]);
            // Scale so the larger axle displacement is 0.25 m on the drawing.
            let disp = |x: f64| y + x * theta;
            let scale = 0.25 / disp(lf).abs().max(disp(-lr).abs()).max(1e-12);
            let node = m.node_x_m;
            let x_lo = (-lr - 0.3).min(if node.is_finite() { node - 0.3 } else { 0.0 });
            let x_hi = (lf + 0.3).max(if node.is_finite() { node + 0.3 } else { 0.0 });
            let kind = m.kind.name();
            let where_ = if node.is_finite() {
                format!(
                    "node {:.3} m {}",
                    node.abs(),
                    if node >= 0.0 {
                        "ahead of CG"
                    } else {
                        "behind CG"
                    }
                )
            } else {
                "pure heave".to_string()
            };
            let mut chart = ChartBuilder::on(panel)
                .caption(
                    format!("{kind} mode, {:.3} Hz — {where_}", m.frequency_hz),
                    ("sans-serif", 18),
                )
                .margin(14)
                .x_label_area_size(36)
                .y_label_area_size(50)
                .build_cartesian_2d(x_lo..x_hi, -0.45..0.45)
                .map_err(de)?;
            chart
                .configure_mesh()
                .x_desc("x, m (forward of the CG)")
                .y_desc("displacement (scaled)")
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(de)?;
            // Static body, and the extended line through the node.
            chart
                .draw_series(LineSeries::new(
                    [(-lr, 0.0), (lf, 0.0)],
                    BLACK.mix(0.5).stroke_width(2),
                ))
                .map_err(de)?
                .label("body at rest")
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.5).stroke_width(2))
                });
            for (sign, color, label) in [(1.0, BLUE, "extreme +"), (-1.0, ORANGE, "extreme −")] {
                let f = |x: f64| sign * scale * disp(x);
                chart
                    .draw_series(LineSeries::new(
                        [(x_lo, f(x_lo)), (x_hi, f(x_hi))],
                        color.mix(0.35).stroke_width(1),
                    ))
                    .map_err(de)?;
                chart
                    .draw_series(LineSeries::new(
                        [(-lr, f(-lr)), (lf, f(lf))],
                        color.stroke_width(4),
                    ))
                    .map_err(de)?
                    .label(label)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(4))
                    });
            }
            // Axles (triangles under the body ends) and the CG.
            for (x, name) in [(-lr, "rear"), (lf, "front")] {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(
                        (x, -0.38),
                        8,
                        BLACK.filled(),
                    )))
                    .map_err(de)?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        name,
                        (x - 0.06, -0.33),
                        ("sans-serif", 13),
                    )))
                    .map_err(de)?;
            }
            chart
                .draw_series(std::iter::once(Cross::new(
                    (0.0, 0.0),
                    6,
                    BLACK.stroke_width(2),
                )))
                .map_err(de)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    "CG",
                    (0.02, 0.04),
                    ("sans-serif", 13),
                )))
                .map_err(de)?;
            if node.is_finite() {
                chart
                    .draw_series(std::iter::once(Circle::new((node, 0.0), 7, RED.filled())))
                    .map_err(de)?
                    .label("oscillation centre (node)")
                    .legend(|(x, y)| Circle::new((x + 10, y), 5, RED.filled()));
            }
            draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 12)?;
        }
        Ok(())
    }
}

/// The road input at the wheel centres over time (the paper's Fig. 4).
pub struct RoadInputFigure<'a> {
    /// Time, s.
    pub t_s: &'a [f64],
    /// Front wheel-centre input, m.
    pub front_m: &'a [f64],
    /// Rear wheel-centre input, m.
    pub rear_m: &'a [f64],
    /// Title.
    pub title: &'a str,
}

impl Figure for RoadInputFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let t_end = self.t_s.last().copied().unwrap_or(1.0);
        let (lo, hi) = range(&[self.front_m, self.rear_m]);
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, ("sans-serif", 20))
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end, lo..hi)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc("time, s")
            .y_desc("wheel-centre input, m")
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        for (d, color, label) in [(self.front_m, BLUE, "front"), (self.rear_m, ORANGE, "rear")] {
            chart
                .draw_series(LineSeries::new(
                    self.t_s.iter().copied().zip(d.iter().copied()),
                    color.stroke_width(2),
                ))
                .map_err(de)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 14)?;
        Ok(())
    }
}

/// Frequency response gains on a log frequency axis, with the wheelbase notches marked.
pub struct FrfFigure<'a> {
    /// The response.
    pub frf: &'a FrequencyResponse,
    /// Notch frequencies of the heave gain, Hz.
    pub heave_notches_hz: &'a [f64],
    /// Notch frequencies of the pitch gain, Hz.
    pub pitch_notches_hz: &'a [f64],
    /// Title.
    pub title: &'a str,
}

impl Figure for FrfFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let root = root
            .titled(self.title, ("sans-serif", 20).into_font())
            .map_err(de)?;
        let f = self.frf.frequencies_hz();
        let (f_lo, f_hi) = (
            f.first().copied().unwrap_or(0.1),
            f.last().copied().unwrap_or(10.0),
        );
        let panels = root.split_evenly((3, 1));
        let series: [(&str, Vec<f64>, &[f64]); 3] = [
            (
                "heave / road, m/m",
                self.frf.heave_gain(),
                self.heave_notches_hz,
            ),
            (
                "pitch / road, rad/m",
                self.frf.pitch_gain_rad_per_m(),
                self.pitch_notches_hz,
            ),
            (
                "seat accel. / road, (m/s²)/m",
                self.frf.seat_acceleration_gain_m_s2_per_m(),
                &[],
            ),
        ];
        for (panel, (ylabel, gain, notches)) in panels.iter().zip(series.iter()) {
            let hi = gain.iter().fold(0.0f64, |m, v| m.max(*v)) * 1.08 + 1e-12;
            let mut chart = ChartBuilder::on(panel)
                .margin(10)
                .x_label_area_size(36)
                .y_label_area_size(70)
                .build_cartesian_2d((f_lo..f_hi).log_scale(), 0.0..hi)
                .map_err(de)?;
            chart
                .configure_mesh()
                .x_desc("frequency, Hz")
                .y_desc(*ylabel)
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(de)?;
            chart
                .draw_series(LineSeries::new(
                    f.iter().copied().zip(gain.iter().copied()),
                    BLUE.stroke_width(2),
                ))
                .map_err(de)?
                .label("gain (wheelbase delay at the scene speed)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLUE.stroke_width(3)));
            for (i, &n) in notches.iter().enumerate() {
                let s = chart
                    .draw_series(LineSeries::new(
                        [(n, 0.0), (n, hi)],
                        RED.mix(0.6).stroke_width(1),
                    ))
                    .map_err(de)?;
                if i == 0 {
                    s.label("wheelbase notch").legend(|(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], RED.mix(0.6).stroke_width(2))
                    });
                }
            }
            draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 13)?;
        }
        Ok(())
    }
}

/// Ride comfort on a random road: the road under the front wheel, the seat acceleration
/// unweighted and W_k-weighted, and the W_k curve with the modes marked.
pub struct ComfortFigure<'a> {
    /// Track position, m, and road height there, m.
    pub road_s_m: &'a [f64],
    /// Road height, m.
    pub road_h_m: &'a [f64],
    /// Time, s.
    pub t_s: &'a [f64],
    /// Seat acceleration, m/s².
    pub seat_m_s2: &'a [f64],
    /// W_k-weighted seat acceleration, m/s².
    pub weighted_m_s2: &'a [f64],
    /// The weighted RMS a_w, m/s².
    pub aw_m_s2: f64,
    /// Natural frequencies to mark, Hz.
    pub mode_hz: &'a [f64],
    /// Title.
    pub title: &'a str,
}

impl Figure for ComfortFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let root = root
            .titled(self.title, ("sans-serif", 20).into_font())
            .map_err(de)?;
        let panels = root.split_evenly((3, 1));
        // Road.
        let s_lo = self.road_s_m.first().copied().unwrap_or(0.0);
        let s_hi = self.road_s_m.last().copied().unwrap_or(1.0);
        let (lo, hi) = range(&[self.road_h_m]);
        let mut chart = ChartBuilder::on(&panels[0])
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(s_lo..s_hi, lo * 100.0..hi * 100.0)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc("track position s, m")
            .y_desc("road height, cm")
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        chart
            .draw_series(LineSeries::new(
                self.road_s_m
                    .iter()
                    .zip(self.road_h_m)
                    .map(|(&s, &h)| (s, h * 100.0)),
                RGBColor(90, 70, 50).stroke_width(1),
            ))
            .map_err(de)?;
        // Accelerations.
        let t_end = self.t_s.last().copied().unwrap_or(1.0);
        let (lo, hi) = range(&[self.seat_m_s2, self.weighted_m_s2]);
        let mut chart = ChartBuilder::on(&panels[1])
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end, lo..hi)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc("time, s")
            .y_desc("seat acceleration, m/s²")
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        let aw = self.aw_m_s2;
        for (d, color, label) in [
            (self.seat_m_s2, BLUE.mix(0.5), "unweighted".to_string()),
            (
                self.weighted_m_s2,
                ORANGE.mix(1.0),
                format!("W_k weighted (a_w = {aw:.3} m/s²)"),
            ),
        ] {
            chart
                .draw_series(LineSeries::new(
                    self.t_s.iter().copied().zip(d.iter().copied()),
                    color.stroke_width(1),
                ))
                .map_err(de)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 13)?;
        // W_k.
        let mut chart = ChartBuilder::on(&panels[2])
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d((0.1f64..200.0).log_scale(), (0.01f64..2.0).log_scale())
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc("frequency, Hz")
            .y_desc("|W_k| (ISO 2631-1)")
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        let curve: Vec<(f64, f64)> = (0..=400)
            .map(|i| {
                let f = 0.1 * 2000f64.powf(i as f64 / 400.0);
                (f, comfort::wk_gain(f))
            })
            .collect();
        chart
            .draw_series(LineSeries::new(curve, GREEN.stroke_width(2)))
            .map_err(de)?
            .label("W_k weighting")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], GREEN.stroke_width(3)));
        for (i, &f) in self.mode_hz.iter().enumerate() {
            let s = chart
                .draw_series(LineSeries::new(
                    [(f, 0.01), (f, 2.0)],
                    RED.mix(0.6).stroke_width(1),
                ))
                .map_err(de)?;
            if i == 0 {
                s.label("natural frequencies of the car").legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], RED.mix(0.6).stroke_width(2))
                });
            }
        }
        draw_legend(&mut chart, SeriesLabelPosition::LowerLeft, 13)?;
        Ok(())
    }
}
