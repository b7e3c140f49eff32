//! The heat map of two swept keys: a cell per point coloured by the metric, grey with a cross
//! where it is NaN, the lift-off and `linear_valid` boundaries, a dot on valid cells, and a
//! side panel with the colour bar and the legend.

use super::scale::{edges, span, viridis, Scale};
use super::{label_of, Chart, SweepFigure, BOUNDARY, LIFT_OFF, LIFT_OFF_GAP_M, NAN_GREY};
use crate::plot::{de, tick};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The cells of the grid: the outer key along x, the inner along y, point `i·ny + j` in
/// cell (i, j).
struct Cells<'a> {
    xs: &'a [f64],
    ys: &'a [f64],
    xe: Vec<f64>,
    ye: Vec<f64>,
}

impl<'a> Cells<'a> {
    fn new(xs: &'a [f64], ys: &'a [f64]) -> Cells<'a> {
        Cells {
            xs,
            ys,
            xe: edges(xs),
            ye: edges(ys),
        }
    }

    /// The point index of cell (i, j).
    fn at(&self, i: usize, j: usize) -> usize {
        i * self.ys.len() + j
    }

    /// The corners of cell (i, j).
    fn rect(&self, i: usize, j: usize) -> [(f64, f64); 2] {
        [(self.xe[i], self.ye[j]), (self.xe[i + 1], self.ye[j + 1])]
    }

    /// Every cell, x outer.
    fn all(&self) -> impl Iterator<Item = (usize, usize)> {
        let ny = self.ys.len();
        (0..self.xs.len()).flat_map(move |i| (0..ny).map(move |j| (i, j)))
    }

    /// The boundary of `flag`: an edge between two neighbouring cells on different sides.
    fn boundary(&self, flag: impl Fn(usize) -> bool) -> Vec<Vec<(f64, f64)>> {
        let (nx, ny) = (self.xs.len(), self.ys.len());
        let (xe, ye) = (&self.xe, &self.ye);
        let mut segments = Vec::new();
        for (i, j) in self.all() {
            if i + 1 < nx && flag(self.at(i, j)) != flag(self.at(i + 1, j)) {
                segments.push(vec![(xe[i + 1], ye[j]), (xe[i + 1], ye[j + 1])]);
            }
            if j + 1 < ny && flag(self.at(i, j)) != flag(self.at(i, j + 1)) {
                segments.push(vec![(xe[i], ye[j + 1]), (xe[i + 1], ye[j + 1])]);
            }
        }
        segments
    }
}

impl SweepFigure<'_> {
    /// The heat map of the metric over the two axes, with its side panel on the right.
    pub(super) fn heat_map<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), String> {
        let cells = Cells::new(&self.axes[0].values, &self.axes[1].values);
        let values = self.results.metric(self.metric);
        let valid = self.results.metric("linear_valid");
        let gap = self.results.metric("max_lift_off_gap_m");
        let scale = Scale::of(&values);
        let (w, _) = root.dim_in_pixel();
        let (main, side) = root.split_horizontally(w.saturating_sub(260));
        let mut chart = self.heat_chart(&main, &cells, &scale)?;
        draw_cells(&mut chart, &cells, &values, &scale)?;
        let lift = cells.boundary(|k| gap[k] > LIFT_OFF_GAP_M);
        chart
            .draw_series(
                lift.into_iter()
                    .map(|s| PathElement::new(s, LIFT_OFF.stroke_width(3))),
            )
            .map_err(de)?;
        let valid_edge = cells.boundary(|k| valid[k] == 1.0);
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
                cells
                    .all()
                    .filter(|&(i, j)| valid[cells.at(i, j)] == 1.0)
                    .map(|(i, j)| Circle::new((cells.xs[i], cells.ys[j]), 4, WHITE.filled())),
            )
            .map_err(de)?;
        self.side_panel(&side, &scale)
    }

    /// The heat map's chart: the cells' span, the keys on the axes, no mesh.
    fn heat_chart<'a, DB: DrawingBackend>(
        &self,
        main: &'a DrawingArea<DB, Shift>,
        cells: &Cells,
        scale: &Scale,
    ) -> Result<Chart<'a, DB>, String> {
        let mut chart = ChartBuilder::on(main)
            .margin(15)
            .caption(self.caption(scale), ("sans-serif", 18))
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(span(&cells.xe), span(&cells.ye))
            .map_err(de)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(label_of(&self.axes[0].key))
            .y_desc(label_of(&self.axes[1].key))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()
            .map_err(de)?;
        Ok(chart)
    }

    /// The side panel: the colour bar above, the legend below.
    fn side_panel<DB: DrawingBackend>(
        &self,
        side: &DrawingArea<DB, Shift>,
        scale: &Scale,
    ) -> Result<(), String> {
        let (_, h) = side.dim_in_pixel();
        let (bar, legend) = side.split_vertically(h * 62 / 100);
        self.colour_bar(&bar, scale)?;
        draw_marks_legend(&legend)
    }

    /// The colour bar of `scale`, ticked in the metric's values, with the metric's name.
    fn colour_bar<DB: DrawingBackend>(
        &self,
        bar: &DrawingArea<DB, Shift>,
        scale: &Scale,
    ) -> Result<(), String> {
        let mut chart = ChartBuilder::on(bar)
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
        Ok(())
    }
}

/// The cells, coloured by value, and a cross over each NaN cell.
fn draw_cells<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    cells: &Cells,
    values: &[f64],
    scale: &Scale,
) -> Result<(), String> {
    chart
        .draw_series(cells.all().map(|(i, j)| {
            let v = values[cells.at(i, j)];
            let colour = if v.is_finite() {
                viridis(scale.unit(v))
            } else {
                NAN_GREY
            };
            Rectangle::new(cells.rect(i, j), colour.filled())
        }))
        .map_err(de)?;
    for (i, j) in cells.all() {
        if !values[cells.at(i, j)].is_finite() {
            let [(x0, y0), (x1, y1)] = cells.rect(i, j);
            let style = BLACK.mix(0.5).stroke_width(1);
            chart
                .draw_series([
                    PathElement::new(vec![(x0, y0), (x1, y1)], style),
                    PathElement::new(vec![(x0, y1), (x1, y0)], style),
                ])
                .map_err(de)?;
        }
    }
    Ok(())
}

/// The legend of the heat map's marks: the validity boundary, the valid dot, the lift-off
/// line and the NaN cell.
fn draw_marks_legend<DB: DrawingBackend>(legend: &DrawingArea<DB, Shift>) -> Result<(), String> {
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
                .and_then(|_| legend.draw(&Circle::new((25, y), 5, BLACK.mix(0.6).stroke_width(1))))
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
