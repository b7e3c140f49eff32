//! The comparison figure: heave and pitch over time, engine beside the two linear
//! predictions; the engine's error against each in millimetres and degrees; and a strip per
//! wheel under them that shows when it is over an obstacle and when it is airborne.

use super::Comparison;
use crate::linear::response::LinearResponse;
use crate::plot::{de, draw_legend, smooth_line, tick, Figure};
use crate::scene::{Obstacle, Scene};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

const ENGINE: RGBColor = RGBColor(20, 60, 160);
const LINEAR: RGBColor = RGBColor(220, 90, 20);
const MEASURED: RGBColor = RGBColor(30, 150, 60);
/// A wheel over an obstacle: the linear model's input is not zero.
const OBSTACLE: RGBColor = RGBColor(150, 150, 150);
/// A wheel airborne in the engine.
const AIRBORNE: RGBColor = RGBColor(200, 30, 45);

/// Width of every panel's y-label area, px, so the time axes line up.
const Y_LABELS_PX: u32 = 80;

/// The comparison figure: heave and pitch over time, engine beside the two linear
/// predictions, the engine's error against each, and per wheel when it is over an obstacle
/// (grey) and airborne (red).
pub struct CompareFigure<'a> {
    /// The comparison to draw.
    pub comparison: &'a Comparison,
    /// The scene's name, for the title.
    pub title: &'a str,
    /// What drives the first linear prediction, for the legend ([`linear_input_name`]).
    pub linear_input: &'a str,
}

/// What drives the linear model's prediction of `scene` (its first prediction, beside the
/// one fed the engine's wheel paths), in words: "prescribed pulse" for the paper's input,
/// "road envelope" for geometric obstacles, "free vibration" on a flat road.
pub fn linear_input_name(scene: &Scene) -> &'static str {
    linear_input(scene).0
}

/// [`linear_input_name`] as a table column's heading: "linear (pulse)", "linear (env.)".
pub fn linear_input_column(scene: &Scene) -> &'static str {
    linear_input(scene).1
}

/// The name and the column heading of what drives the linear model of `scene`.
fn linear_input(scene: &Scene) -> (&'static str, &'static str) {
    let pulses = scene
        .obstacles
        .iter()
        .filter(|o| matches!(o, Obstacle::Pulse { .. }))
        .count();
    match (pulses, scene.obstacles.len() - pulses) {
        (0, 0) => ("free vibration", "linear (free)"),
        (0, _) => ("road envelope", "linear (env.)"),
        (_, 0) => ("prescribed pulse", "linear (pulse)"),
        _ => ("pulse and road envelope", "linear (input)"),
    }
}

/// Heave or pitch: how to read, scale and name it.
#[derive(Clone, Copy)]
enum Quantity {
    Heave,
    Pitch,
}

impl Quantity {
    /// The quantity in a response, SI units.
    fn of(self, r: &LinearResponse) -> &[f64] {
        match self {
            Quantity::Heave => &r.heave_m,
            Quantity::Pitch => &r.pitch_rad,
        }
    }

    /// The engine's series, SI units.
    fn engine(self, c: &Comparison) -> &[f64] {
        match self {
            Quantity::Heave => &c.engine.heave_m,
            Quantity::Pitch => &c.engine.pitch_rad,
        }
    }

    /// The trace's axis label and its factor from SI units.
    fn trace_axis(self) -> (&'static str, f64) {
        match self {
            Quantity::Heave => ("heave, m (up)", 1.0),
            Quantity::Pitch => ("pitch, deg (nose up)", 180.0 / std::f64::consts::PI),
        }
    }

    /// The error's axis label and its factor from SI units.
    fn error_axis(self) -> (&'static str, f64) {
        match self {
            Quantity::Heave => ("heave error, mm", 1000.0),
            Quantity::Pitch => ("pitch error, deg", 180.0 / std::f64::consts::PI),
        }
    }
}

impl Figure for CompareFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let root = root
            .titled(self.title, ("sans-serif", 26).into_font())
            .map_err(de)?;
        let (_, h) = root.dim_in_pixel();
        // Traces 28 % each, errors 14 % each, the wheels' strip the rest.
        let at = |percent: u32| h * percent / 100;
        let areas = root.split_by_breakpoints([] as [u32; 0], [at(28), at(56), at(70), at(84)]);
        self.draw_traces(&areas[0], Quantity::Heave, true)?;
        self.draw_traces(&areas[1], Quantity::Pitch, false)?;
        self.draw_errors(&areas[2], Quantity::Heave, true)?;
        self.draw_errors(&areas[3], Quantity::Pitch, false)?;
        self.draw_wheels(&areas[4])
    }
}

/// A chart with linear axes.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The span of `data` times `scale`, padded by 8 % (a small span around 0 if it is flat).
fn padded_range(data: &[&[f64]], scale: f64) -> (f64, f64) {
    let (lo, hi) = data
        .iter()
        .flat_map(|d| d.iter())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v * scale), hi.max(v * scale))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(1e-6);
    (lo - pad, hi + pad)
}

impl CompareFigure<'_> {
    fn t_end(&self) -> f64 {
        *self.comparison.engine.t_s.last().unwrap_or(&1.0)
    }

    /// A panel's chart over the run's time and `y`, its axes drawn, `y_desc` on the y axis and
    /// "time, s" under the x axis if `time_desc`.
    fn chart<'a, DB: DrawingBackend>(
        &self,
        area: &'a DrawingArea<DB, Shift>,
        (lo, hi): (f64, f64),
        (y_desc, y_labels): (&str, usize),
        time_desc: bool,
    ) -> Result<Chart<'a, DB>, String> {
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(20)
            .x_label_area_size(if time_desc { 44 } else { 26 })
            .y_label_area_size(Y_LABELS_PX)
            .build_cartesian_2d(0.0..self.t_end(), lo..hi)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc(if time_desc { "time, s" } else { "" })
            .y_desc(y_desc)
            .y_labels(y_labels)
            .y_label_formatter(&|v| tick(*v))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        Ok(chart)
    }

    /// One quantity of the engine and both linear predictions, with the legend if `legend`.
    fn draw_traces<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        q: Quantity,
        legend: bool,
    ) -> Result<(), String> {
        let c = self.comparison;
        let (y_desc, scale) = q.trace_axis();
        let data = [q.engine(c), q.of(&c.linear), q.of(&c.linear_measured)];
        let mut chart = self.chart(area, padded_range(&data, scale), (y_desc, 6), false)?;
        let input = format!("linear, {}", self.linear_input);
        let styles = [
            (ENGINE, 3, "engine (Rapier)"),
            (LINEAR, 2, input.as_str()),
            (MEASURED, 2, "linear, measured wheel paths"),
        ];
        for (d, (color, width, label)) in data.iter().zip(styles) {
            let points = c
                .engine
                .t_s
                .iter()
                .zip(d.iter())
                .map(|(&t, &v)| (t, v * scale));
            smooth_line(&mut chart, points, color, width, legend.then_some(label))?;
        }
        if legend {
            draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 14)?;
        }
        Ok(())
    }

    /// The engine minus each linear prediction; the first panel (`caption`) says which is
    /// which, with the NRMSEs.
    fn draw_errors<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        q: Quantity,
        caption: bool,
    ) -> Result<(), String> {
        let c = self.comparison;
        let area = if caption {
            let m = &c.metrics;
            let text = format!(
                "engine − linear: orange {} (NRMSE heave {:.2} %, pitch {:.2} %), green measured wheel paths ({:.2} %, {:.2} %)",
                self.linear_input,
                m.nrmse_heave * 100.0,
                m.nrmse_pitch * 100.0,
                m.nrmse_heave_measured * 100.0,
                m.nrmse_pitch_measured * 100.0
            );
            area.titled(&text, ("sans-serif", 14)).map_err(de)?
        } else {
            area.clone()
        };
        let (y_desc, scale) = q.error_axis();
        let engine = q.engine(c);
        let minus = |r: &LinearResponse| -> Vec<f64> {
            engine.iter().zip(q.of(r)).map(|(e, l)| e - l).collect()
        };
        let errors = [minus(&c.linear), minus(&c.linear_measured)];
        let (lo, hi) = padded_range(&[&errors[0], &errors[1], &[0.0]], scale);
        let mut chart = self.chart(&area, (lo, hi), (y_desc, 4), false)?;
        chart
            .draw_series(LineSeries::new(
                [(0.0, 0.0), (self.t_end(), 0.0)],
                BLACK.mix(0.5).stroke_width(1),
            ))
            .map_err(de)?;
        for (e, color) in errors.iter().zip([LINEAR, MEASURED]) {
            let points = c.engine.t_s.iter().zip(e).map(|(&t, &v)| (t, v * scale));
            smooth_line(&mut chart, points, color, 2, None)?;
        }
        Ok(())
    }

    /// A row per wheel: grey above while it is over an obstacle, red below while it is
    /// airborne in the engine, so neither hides the other.
    fn draw_wheels<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let c = self.comparison;
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(20)
            .caption(
                "grey: wheel over an obstacle (the linear input is not 0); red: wheel airborne (engine)",
                ("sans-serif", 14),
            )
            .x_label_area_size(44)
            .y_label_area_size(Y_LABELS_PX)
            .build_cartesian_2d(0.0..self.t_end(), 0.0..2.0)
            .map_err(de)?;
        // Ticks at 0, 0.5, …, 2: the rows' middles carry the wheels' names, the rest nothing.
        let row_name = |y: &f64| match (y * 2.0).round() as i32 {
            1 => "rear",
            3 => "front",
            _ => "",
        };
        chart
            .configure_mesh()
            .x_desc("time, s")
            .y_labels(5)
            .y_label_formatter(&|y| row_name(y).to_string())
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .disable_y_mesh()
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        let contacts = c.obstacle_contacts();
        // Row of the front wheel: 1–2, rear 0–1; obstacles in the upper half, flight lower.
        let base = |wheel: &str| if wheel == "front" { 1.0 } else { 0.0 };
        let bars = contacts
            .iter()
            .zip([1.0, 0.0])
            .flat_map(|(spans, y)| {
                spans.iter().map(move |&(a, b)| {
                    Rectangle::new([(a, y + 0.55), (b, y + 0.9)], OBSTACLE.filled())
                })
            })
            .chain(c.metrics.lift_off.iter().map(|l| {
                let y = base(l.wheel);
                Rectangle::new(
                    [(l.start_s, y + 0.1), (l.end_s, y + 0.45)],
                    AIRBORNE.filled(),
                )
            }));
        chart.draw_series(bars).map_err(de)?;
        chart
            .draw_series(LineSeries::new(
                [(0.0, 1.0), (self.t_end(), 1.0)],
                BLACK.mix(0.3).stroke_width(1),
            ))
            .map_err(de)?;
        Ok(())
    }
}
