//! The sweep figure: for two swept keys a heat map of one metric with the `linear_valid`
//! boundary on it (the validity map) and lift-off hatched; for one key a line plot.
//!
//! A metric whose finite values are all positive and span a factor of 100 or more is coloured
//! (or plotted) on a log scale; the NRMSEs are labelled in percent. NaN cells (an unsettled
//! response) are grey with a cross, diverged points dark with a white cross. A cell is hatched where the largest
//! wheel-to-road gap passes [`LIFT_OFF_GAP_M`].
//!
//! - `scale.rs`: the colour (or y) scale, tick labels, cell edges, units of names;
//! - `heat_map.rs`: the heat map of two keys and its colour bar and legend;
//! - `line.rs`: the line plot of one key.

mod heat_map;
mod line;
mod scale;

pub use scale::{label_of, unit_of};

use super::{Axis, SweepResults};
use crate::plot::{de, Figure};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use scale::Scale;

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
/// A point whose engine diverged: darker than any viridis colour, so it reads apart.
const DIVERGED: RGBColor = RGBColor(40, 40, 48);
const BOUNDARY: RGBColor = RGBColor(0, 0, 0);
const LIFT_OFF: RGBColor = RGBColor(230, 30, 60);

/// A chart with numeric x and y axes.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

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
    /// The chart's caption: the metric with its unit, and the scale when it is log.
    fn caption(&self, scale: &Scale) -> String {
        let log = if scale.log { ", log colour scale" } else { "" };
        format!("{}{log}", label_of(self.metric))
    }
}
