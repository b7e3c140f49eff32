//! The line plot of one swept key: the metric against the key, each point marked valid (dot)
//! or not (cross), NaN points as grey crosses along the bottom.

use super::scale::{display_factor, edges, span, Scale};
use super::{label_of, Chart, SweepFigure, LIFT_OFF, NAN_GREY};
use crate::plot::{de, draw_legend, smooth_line, tick};
use plotters::coord::Shift;
use plotters::prelude::*;

impl SweepFigure<'_> {
    /// The line plot of the metric over the one axis.
    pub(super) fn line_plot<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), String> {
        let xa = &self.axes[0];
        let values = self.results.metric(self.metric);
        let valid = self.results.metric("linear_valid");
        let scale = Scale::of(&values);
        let pad = 0.06 * (scale.hi - scale.lo);
        let (lo, hi) = (scale.lo - pad, scale.hi + pad);
        let mut chart = self.line_chart(root, &scale, lo..hi)?;
        let finite: Vec<(f64, f64, bool)> = xa
            .values
            .iter()
            .zip(&values)
            .zip(&valid)
            .filter(|((_, v), _)| v.is_finite())
            .map(|((&x, &v), &ok)| (x, scale.t(v), ok == 1.0))
            .collect();
        let line = RGBColor(20, 60, 160);
        let points = finite.iter().map(|&(x, t, _)| (x, t));
        smooth_line(&mut chart, points, line, 3, None)?;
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

    /// The line plot's chart: the key's cells along x, `y` (plotted coordinates of `scale`)
    /// up, with a mesh.
    fn line_chart<'a, DB: DrawingBackend>(
        &self,
        root: &'a DrawingArea<DB, Shift>,
        scale: &Scale,
        y: std::ops::Range<f64>,
    ) -> Result<Chart<'a, DB>, String> {
        let xa = &self.axes[0];
        let mut chart = ChartBuilder::on(root)
            .margin(15)
            .caption(self.caption(scale), ("sans-serif", 18))
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(span(&edges(&xa.values)), y)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_desc(label_of(&xa.key))
            .y_desc(label_of(self.metric))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|t| tick(scale.value(*t) * display_factor(self.metric)))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(de)?;
        Ok(chart)
    }
}
