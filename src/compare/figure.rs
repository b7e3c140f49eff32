//! The comparison figure: heave and pitch over time, engine beside the two linear
//! predictions.

use super::Comparison;
use crate::plot::{de, draw_legend, Figure};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The comparison figure: heave and pitch over time, engine beside the two linear
/// predictions, with obstacle contacts (grey) and lift-off intervals (red) shaded.
pub struct CompareFigure<'a> {
    /// The comparison to draw.
    pub comparison: &'a Comparison,
    /// The scene's name, for the title.
    pub title: &'a str,
}

impl Figure for CompareFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let c = self.comparison;
        root.fill(&WHITE).map_err(de)?;
        let root = root
            .titled(self.title, ("sans-serif", 26).into_font())
            .map_err(de)?;
        let panels = root.split_evenly((2, 1));
        let t = &c.engine.t_s;
        let t_end = *t.last().unwrap_or(&1.0);
        let contacts = c.obstacle_contacts();
        let series: [(&str, &str, f64, [&[f64]; 3]); 2] = [
            (
                "heave (m)",
                "heave, m (up)",
                1.0,
                [
                    &c.engine.heave_m,
                    &c.linear.heave_m,
                    &c.linear_measured.heave_m,
                ],
            ),
            (
                "pitch (deg)",
                "pitch, deg (nose up)",
                180.0 / std::f64::consts::PI,
                [
                    &c.engine.pitch_rad,
                    &c.linear.pitch_rad,
                    &c.linear_measured.pitch_rad,
                ],
            ),
        ];
        for (panel, (_, ylabel, scale, data)) in panels.iter().zip(series.iter()) {
            let (lo, hi) = data
                .iter()
                .flat_map(|d| d.iter())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v * scale), hi.max(v * scale))
                });
            let pad = ((hi - lo) * 0.08).max(1e-6);
            let (lo, hi) = (lo - pad, hi + pad);
            let mut chart = ChartBuilder::on(panel)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(70)
                .build_cartesian_2d(0.0..t_end, lo..hi)
                .map_err(de)?;
            chart
                .configure_mesh()
                .x_desc("time, s")
                .y_desc(*ylabel)
                .label_style(("sans-serif", 15))
                .axis_desc_style(("sans-serif", 17))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(de)?;
            for (axle, intervals) in contacts.iter().enumerate() {
                let shade = if axle == 0 {
                    BLACK.mix(0.07)
                } else {
                    BLUE.mix(0.07)
                };
                for &(a, b) in intervals {
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(a, lo), (b, hi)],
                            shade.filled(),
                        )))
                        .map_err(de)?;
                }
            }
            for l in &c.metrics.lift_off {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(l.start_s, lo), (l.end_s, hi)],
                        RED.mix(0.15).filled(),
                    )))
                    .map_err(de)?;
            }
            let styles: [(RGBColor, u32, &str); 3] = [
                (RGBColor(20, 60, 160), 3, "engine (Rapier)"),
                (RGBColor(220, 90, 20), 2, "linear, road envelope"),
                (RGBColor(30, 150, 60), 2, "linear, measured wheel paths"),
            ];
            for (d, (color, width, label)) in data.iter().zip(styles) {
                chart
                    .draw_series(LineSeries::new(
                        t.iter().zip(d.iter()).map(|(&x, &y)| (x, y * scale)),
                        color.stroke_width(width),
                    ))
                    .map_err(de)?
                    .label(label)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                    });
            }
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(0.0, lo), (0.0, lo)],
                    BLACK.mix(0.07).filled(),
                )))
                .map_err(de)?
                .label("wheel on an obstacle (grey: front, blue: rear)")
                .legend(|(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 24, y + 6)], BLACK.mix(0.15).filled())
                });
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(0.0, lo), (0.0, lo)],
                    RED.mix(0.15).filled(),
                )))
                .map_err(de)?
                .label("wheel airborne (engine)")
                .legend(|(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 24, y + 6)], RED.mix(0.3).filled())
                });
            draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 14)?;
        }
        Ok(())
    }
}
