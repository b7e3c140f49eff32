//! The report's figures (besides [`crate::compare::CompareFigure`], which it reuses).

use crate::comfort;
use crate::linear::frf::FrequencyResponse;
use crate::linear::{Mode, ModeKind};
use crate::plot::{de, draw_legend, log_ticks, smooth_line, tick, Figure};
use crate::vehicle::{AxleId, Vehicle};
use plotters::coord::combinators::{LogCoord, WithKeyPoints};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

const BLUE: RGBColor = RGBColor(20, 60, 160);
const ORANGE: RGBColor = RGBColor(220, 90, 20);
const GREEN: RGBColor = RGBColor(30, 150, 60);

/// A chart on x–y axes `X`, `Y`.
type Chart<'a, DB, X, Y> = ChartContext<'a, DB, Cartesian2d<X, Y>>;
/// A chart with linear axes.
type LinearChart<'a, DB> = Chart<'a, DB, RangedCoordf64, RangedCoordf64>;

/// The span of the finite values in `data`, padded by 8 % (−1 to 1 if there are none).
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

/// A log axis from `lo` to `hi` labelled at [`log_ticks`].
fn log_axis(lo: f64, hi: f64) -> WithKeyPoints<LogCoord<f64>> {
    (lo..hi).log_scale().with_key_points(log_ticks(lo, hi))
}

/// Draws the axes of `chart` with their descriptions, labels `label_px` and descriptions
/// `desc_px` high, and no fine grid.
fn mesh<DB, X, Y>(
    chart: &mut Chart<'_, DB, X, Y>,
    (x_desc, y_desc): (&str, &str),
    (label_px, desc_px): (u32, u32),
) -> Result<(), String>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .label_style(("sans-serif", label_px))
        .axis_desc_style(("sans-serif", desc_px))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(de)
}

/// A panel of a stacked figure (frequency response, comfort): the chart over `x` and `y` on
/// `area`, its axes drawn.
fn panel<'a, DB, X, Y>(
    area: &'a DrawingArea<DB, Shift>,
    x: X,
    y: Y,
    desc: (&str, &str),
) -> Result<Chart<'a, DB, X::CoordDescType, Y::CoordDescType>, String>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(area)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(x, y)
        .map_err(de)?;
    mesh(&mut chart, desc, (13, 14))?;
    Ok(chart)
}

/// Thin red vertical lines from `lo` to `hi` at each of `xs`, the first labelled `label`.
fn vertical_marks<'a, DB, X, Y>(
    chart: &mut Chart<'a, DB, X, Y>,
    xs: &[f64],
    (lo, hi): (f64, f64),
    label: &str,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    for (i, &x) in xs.iter().enumerate() {
        let s = chart
            .draw_series(LineSeries::new(
                [(x, lo), (x, hi)],
                RED.mix(0.6).stroke_width(1),
            ))
            .map_err(de)?;
        if i == 0 {
            s.label(label).legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], RED.mix(0.6).stroke_width(2))
            });
        }
    }
    Ok(())
}

/// Each mode's shape: the body line at its two extremes about the static line, the axles and
/// the oscillation centre (node), in the x–y plane (x forward). A car with tyres has four
/// modes, drawn two by two, each with its hubs (wheel centres) at both extremes too.
pub struct ModeShapesFigure<'a> {
    /// The car.
    pub vehicle: &'a Vehicle,
    /// Its undamped modes.
    pub modes: &'a [Mode],
}

impl Figure for ModeShapesFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let n = self.modes.len().max(1);
        let panels = if self.modes.iter().any(|m| m.shape.len() == 4) {
            root.split_evenly((2, n.div_ceil(2)))
        } else {
            root.split_evenly((1, n))
        };
        let axles = (
            self.vehicle.front.cg_distance_m,
            self.vehicle.rear.cg_distance_m,
        );
        for (panel, m) in panels.iter().zip(self.modes) {
            draw_mode(panel, axles, m)?;
        }
        Ok(())
    }
}

/// One mode's panel; `(lf, lr)` are the axles' distances from the CG, m.
fn draw_mode<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    (lf, lr): (f64, f64),
    m: &Mode,
) -> Result<(), String> {
    let (y, theta) = (m.shape[0], m.shape[1]);
    // The hubs' displacements, front and rear (a car with tyres).
    let hubs = (m.shape.len() == 4).then(|| [m.shape[2], m.shape[3]]);
    // Scale so the largest axle (or hub) displacement is 0.25 m on the drawing.
    let disp = |x: f64| y + x * theta;
    let largest = hubs
        .iter()
        .flatten()
        .fold(disp(lf).abs().max(disp(-lr).abs()), |a, h| a.max(h.abs()));
    let scale = 0.25 / largest.max(1e-12);
    let node = m.node_x_m;
    let x_lo = (-lr - 0.3).min(if node.is_finite() { node - 0.3 } else { 0.0 });
    let x_hi = (lf + 0.3).max(if node.is_finite() { node + 0.3 } else { 0.0 });
    let mut chart = ChartBuilder::on(panel)
        .caption(mode_title(m), ("sans-serif", 18))
        .margin(14)
        .x_label_area_size(36)
        .y_label_area_size(50)
        .build_cartesian_2d(x_lo..x_hi, -0.45..0.45)
        .map_err(de)?;
    mesh(
        &mut chart,
        ("x, m (forward of the CG)", "displacement (scaled)"),
        (13, 14),
    )?;
    draw_body(&mut chart, (lf, lr), (x_lo, x_hi), |x| scale * disp(x))?;
    draw_car(&mut chart, (lf, lr), node)?;
    if let Some([front, rear]) = hubs {
        draw_hubs(&mut chart, (lf, lr), [scale * front, scale * rear])?;
    }
    // The legend away from a hopping rear wheel, which rises to the top left.
    let legend_at = if m.kind == ModeKind::RearWheelHop {
        SeriesLabelPosition::UpperRight
    } else {
        SeriesLabelPosition::UpperLeft
    };
    draw_legend(&mut chart, legend_at, 12)
}

/// The hubs at both extremes of a mode: a dot at each axle, `hub` the scaled displacement
/// (front, rear) at the + extreme, joined to the body's end by the suspension.
fn draw_hubs<DB: DrawingBackend>(
    chart: &mut LinearChart<'_, DB>,
    (lf, lr): (f64, f64),
    hub: [f64; 2],
) -> Result<(), String> {
    for (sign, color, label) in [(1.0, BLUE, "hub +"), (-1.0, ORANGE, "hub −")] {
        chart
            .draw_series([(lf, sign * hub[0]), (-lr, sign * hub[1])].map(|p| {
                EmptyElement::at(p)
                    + Circle::new((0, 0), 7, color.filled())
                    + Circle::new((0, 0), 7, BLACK.stroke_width(1))
            }))
            .map_err(de)?
            .label(label)
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, color.filled()));
    }
    Ok(())
}

/// "bounce mode, 2.765 Hz — node 1.234 m ahead of CG"; "front_wheel_hop mode, 15.107 Hz —
/// 99.6 % of its energy in the wheel".
fn mode_title(m: &Mode) -> String {
    let kind = m.kind.name();
    if !m.kind.is_body() {
        let share = match m.kind {
            ModeKind::FrontWheelHop => m.energy_share[1],
            _ => m.energy_share[2],
        };
        return format!(
            "{kind} mode, {:.3} Hz — {:.1} % of its energy in the wheel",
            m.frequency_hz,
            share * 100.0
        );
    }
    let node = m.node_x_m;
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
    format!("{kind} mode, {:.3} Hz — {where_}", m.frequency_hz)
}

/// The body at rest, and at each extreme of `line` (the scaled displacement at x) the body
/// (thick, between the axles) and its extension over the panel (thin, through the node).
fn draw_body<DB: DrawingBackend>(
    chart: &mut LinearChart<'_, DB>,
    (lf, lr): (f64, f64),
    (x_lo, x_hi): (f64, f64),
    line: impl Fn(f64) -> f64,
) -> Result<(), String> {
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
        let f = |x: f64| sign * line(x);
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
    Ok(())
}

/// The axles (triangles under the body ends), the CG, and the node if there is one.
fn draw_car<DB: DrawingBackend>(
    chart: &mut LinearChart<'_, DB>,
    (lf, lr): (f64, f64),
    node: f64,
) -> Result<(), String> {
    let font = ("sans-serif", 13);
    for (x, name) in [(-lr, "rear"), (lf, "front")] {
        chart
            .draw_series(std::iter::once(TriangleMarker::new(
                (x, -0.38),
                8,
                BLACK.filled(),
            )))
            .map_err(de)?;
        chart
            .draw_series(std::iter::once(Text::new(name, (x - 0.06, -0.33), font)))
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
        .draw_series(std::iter::once(Text::new("CG", (0.02, 0.04), font)))
        .map_err(de)?;
    if node.is_finite() {
        chart
            .draw_series(std::iter::once(Circle::new((node, 0.0), 7, RED.filled())))
            .map_err(de)?
            .label("oscillation centre (node)")
            .legend(|(x, y)| Circle::new((x + 10, y), 5, RED.filled()));
    }
    Ok(())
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
        mesh(&mut chart, ("time, s", "wheel-centre input, m"), (14, 16))?;
        for (d, color, label) in [(self.front_m, BLUE, "front"), (self.rear_m, ORANGE, "rear")] {
            let points = self.t_s.iter().copied().zip(d.iter().copied());
            smooth_line(&mut chart, points, color, 2, Some(label))?;
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 14)?;
        Ok(())
    }
}

/// Frequency response gains on a log frequency axis, with the wheelbase notches marked: the
/// body's (heave, pitch, seat acceleration), and for a car with tyres (wheel-hop modes among
/// `modes`) the suspension travel and the dynamic tyre load of each axle too.
pub struct FrfFigure<'a> {
    /// The response.
    pub frf: &'a FrequencyResponse,
    /// Notch frequencies of the heave gain, Hz.
    pub heave_notches_hz: &'a [f64],
    /// Notch frequencies of the pitch gain, Hz.
    pub pitch_notches_hz: &'a [f64],
    /// The modes whose natural frequencies are marked.
    pub modes: &'a [Mode],
    /// Title.
    pub title: &'a str,
}

/// One curve of a gain panel: its gain, colour, and legend label.
type Curve<'a> = (&'a [f64], RGBColor, &'a str);

impl Figure for FrfFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(de)?;
        let root = root
            .titled(self.title, ("sans-serif", 20).into_font())
            .map_err(de)?;
        let f = self.frf.frequencies_hz();
        let tyres = self.modes.iter().any(|m| !m.kind.is_body());
        let panels = root.split_evenly((if tyres { 5 } else { 3 }, 1));
        // Wheel hop's names stand at the top right, where a rigid-wheel car's legend goes.
        let legend_at = || {
            if tyres {
                SeriesLabelPosition::UpperLeft
            } else {
                SeriesLabelPosition::UpperRight
            }
        };
        let label = "gain (wheelbase delay at the scene speed)";
        let (heave, pitch, seat) = (
            self.frf.heave_gain(),
            self.frf.pitch_gain_rad_per_m(),
            self.frf.seat_acceleration_gain_m_s2_per_m(),
        );
        let body: [(&str, Vec<Curve>, &[f64]); 3] = [
            (
                "heave / road, m/m",
                vec![(&heave, BLUE, label)],
                self.heave_notches_hz,
            ),
            (
                "pitch / road, rad/m",
                vec![(&pitch, BLUE, label)],
                self.pitch_notches_hz,
            ),
            (
                "seat accel. / road, (m/s²)/m",
                vec![(&seat, BLUE, label)],
                &[],
            ),
        ];
        let travel = AxleId::BOTH.map(|a| self.frf.travel_gain(a));
        // In kN/m, so the ticks stay short.
        let load = AxleId::BOTH.map(|a| {
            let g = self.frf.tyre_load_gain_n_per_m(a);
            g.into_iter().map(|v| v * 1e-3).collect::<Vec<f64>>()
        });
        let wheels: [(&str, Vec<Curve>, &[f64]); 2] = [
            (
                "suspension travel / road, m/m",
                vec![(&travel[0], BLUE, "front"), (&travel[1], ORANGE, "rear")],
                &[],
            ),
            (
                "dynamic tyre load / road, kN/m",
                vec![(&load[0], BLUE, "front"), (&load[1], ORANGE, "rear")],
                &[],
            ),
        ];
        let rows = body
            .iter()
            .chain(wheels.iter().take(if tyres { 2 } else { 0 }));
        for (panel, (ylabel, curves, notches)) in panels.iter().zip(rows) {
            draw_gain(
                panel,
                (&f, curves),
                ylabel,
                notches,
                self.modes,
                legend_at(),
            )?;
        }
        Ok(())
    }
}

/// Gains over frequency, Hz, with the notches and the modes' natural frequencies marked, the
/// legend at `legend_at`.
fn draw_gain<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (f, curves): (&[f64], &[Curve]),
    ylabel: &str,
    notches: &[f64],
    modes: &[Mode],
    legend_at: SeriesLabelPosition,
) -> Result<(), String> {
    let (f_lo, f_hi) = (
        f.first().copied().unwrap_or(0.1),
        f.last().copied().unwrap_or(10.0),
    );
    let hi = curves
        .iter()
        .flat_map(|c| c.0.iter())
        .fold(0.0f64, |m, v| m.max(*v))
        * 1.08
        + 1e-12;
    let mut chart = panel(
        area,
        log_axis(f_lo, f_hi),
        0.0..hi,
        ("frequency, Hz", ylabel),
    )?;
    for &(gain, color, label) in curves {
        smooth_line(
            &mut chart,
            f.iter().copied().zip(gain.iter().copied()),
            color,
            3,
            Some(label),
        )?;
    }
    vertical_marks(&mut chart, notches, (0.0, hi), "wheelbase notch")?;
    mode_marks(&mut chart, modes, (0.0, hi))?;
    draw_legend(&mut chart, legend_at, 13)
}

/// A dashed grey line at each mode's natural frequency from `lo` to `hi`, named at the top.
fn mode_marks<'a, DB, X, Y>(
    chart: &mut Chart<'a, DB, X, Y>,
    modes: &[Mode],
    (lo, hi): (f64, f64),
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = BLACK.mix(0.55).stroke_width(2);
    for (i, m) in modes.iter().enumerate() {
        let f = m.frequency_hz;
        let s = chart
            .draw_series(DashedLineSeries::new([(f, lo), (f, hi)], 6, 4, style))
            .map_err(de)?;
        if i == 0 {
            s.label("natural frequency of a mode")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
        }
        // Alternate the heights of the names, so two close modes keep both legible.
        let y = hi - (hi - lo) * (0.04 + 0.1 * (i % 2) as f64);
        chart
            .draw_series(std::iter::once(Text::new(
                format!(" {} {:.2} Hz", m.kind.name(), f),
                (f, y),
                ("sans-serif", 13),
            )))
            .map_err(de)?;
    }
    Ok(())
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
        self.draw_road(&panels[0])?;
        self.draw_accelerations(&panels[1])?;
        self.draw_weighting(&panels[2])
    }
}

impl ComfortFigure<'_> {
    /// The road height, cm, along the track.
    fn draw_road<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let s_lo = self.road_s_m.first().copied().unwrap_or(0.0);
        let s_hi = self.road_s_m.last().copied().unwrap_or(1.0);
        let (lo, hi) = range(&[self.road_h_m]);
        let mut chart = panel(
            area,
            s_lo..s_hi,
            lo * 100.0..hi * 100.0,
            ("track position s, m", "road height, cm"),
        )?;
        chart
            .draw_series(LineSeries::new(
                self.road_s_m
                    .iter()
                    .zip(self.road_h_m)
                    .map(|(&s, &h)| (s, h * 100.0)),
                RGBColor(90, 70, 50).stroke_width(1),
            ))
            .map_err(de)?;
        Ok(())
    }

    /// The seat acceleration over time, unweighted and W_k-weighted.
    fn draw_accelerations<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), String> {
        let t_end = self.t_s.last().copied().unwrap_or(1.0);
        let (lo, hi) = range(&[self.seat_m_s2, self.weighted_m_s2]);
        let mut chart = panel(
            area,
            0.0..t_end,
            lo..hi,
            ("time, s", "seat acceleration, m/s²"),
        )?;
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
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 13)
    }

    /// The W_k weighting over frequency with the car's natural frequencies.
    fn draw_weighting<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), String> {
        let mut chart = panel(
            area,
            log_axis(0.1, 200.0),
            log_axis(0.01, 2.0),
            ("frequency, Hz", "|W_k| (ISO 2631-1)"),
        )?;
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
        let style = BLACK.mix(0.55).stroke_width(2);
        for (i, &f) in self.mode_hz.iter().enumerate() {
            let s = chart
                .draw_series(DashedLineSeries::new([(f, 0.01), (f, 2.0)], 6, 4, style))
                .map_err(de)?;
            if i == 0 {
                s.label("natural frequencies of the car")
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
            }
        }
        draw_legend(&mut chart, SeriesLabelPosition::LowerLeft, 13)
    }
}
