//! A stacked figure of time histories: one panel per quantity on a shared time axis, every
//! run overlaid; the rocking phases of the first run shaded and its events marked.

use plotters::prelude::*;

use super::quantity::Quantity;
use super::style::{self, Mark, PlotError, FONT, PANEL_HEIGHT};
use crate::results::Run;

/// One run of a stacked figure.
#[derive(Debug, Clone, Copy)]
pub struct Trace<'a> {
    /// The output files of the run drawn.
    pub run: &'a Run,
    /// Its name in the legend.
    pub label: &'a str,
    /// The colour of its lines.
    pub color: RGBColor,
    /// Drawn dashed (a second model over the first).
    pub dashed: bool,
}

/// The height of the title and legend rows \[px\].
const HEADER: u32 = 56;

/// The height of a figure of `n` panels and a header \[px\].
fn height(n: usize) -> u32 {
    HEADER + PANEL_HEIGHT * n as u32 + 18
}

/// The time span of the traces \[s\].
fn time_span(traces: &[Trace]) -> (f64, f64) {
    let end = traces
        .iter()
        .filter_map(|tr| tr.run.history.t.last().copied())
        .fold(0.0_f64, f64::max);
    (0.0, if end > 0.0 { end } else { 1.0 })
}

/// The quantities of `wanted` that at least one trace defines.
pub fn drawable(traces: &[Trace], wanted: &[Quantity]) -> Vec<Quantity> {
    wanted
        .iter()
        .copied()
        .filter(|q| traces.iter().any(|tr| q.applies(tr.run)))
        .collect()
}

/// The SVG of the stacked figure, titled `title`, with a panel for each of `quantities`
/// that a trace defines (an error if none does).
pub fn stacked(title: &str, traces: &[Trace], quantities: &[Quantity]) -> Result<String, PlotError> {
    let qs = drawable(traces, quantities);
    if qs.is_empty() || traces.is_empty() {
        return Err(PlotError::nothing("none of the quantities is defined for these runs"));
    }
    let x = time_span(traces);
    style::svg(height(qs.len()), |root| {
        let (top, body) = root.split_vertically(HEADER);
        let (body, _) = body.split_vertically(PANEL_HEIGHT * qs.len() as u32 + 18);
        top.draw(&Text::new(title, (20, 8), (FONT, 17).into_font()))?;
        let mark = |d: bool| if d { Mark::Dashed } else { Mark::Line };
        let mut entries: Vec<(String, RGBColor, Mark)> = traces
            .iter()
            .map(|t| (t.label.to_string(), t.color, mark(t.dashed)))
            .collect();
        if traces[0].run.kind() != "fixed" {
            entries.push((format!("rocking ({})", traces[0].label), style::BLUE, Mark::Shade));
        }
        style::header_legend(&top, &entries, (24, 40))?;
        let n = qs.len();
        let heights: Vec<u32> = (0..n).map(|k| PANEL_HEIGHT + if k + 1 == n { 18 } else { 0 }).collect();
        let mut rest = body;
        for (k, q) in qs.iter().enumerate() {
            let (area, below) = rest.split_vertically(heights[k]);
            panel(&area, *q, traces, x, k + 1 == n)?;
            rest = below;
        }
        Ok(())
    })
}

/// One panel: the quantity of every trace that defines it.
fn panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    q: Quantity,
    traces: &[Trace],
    x: (f64, f64),
    bottom: bool,
) -> Result<(), PlotError> {
    let mut lines = Vec::new();
    // The ground and the column forces of the first run that has them only: the ground is
    // the same for all, and four force series would hide each other.
    let only_first = matches!(q, Quantity::GroundAccel | Quantity::AxialForces);
    let defined: Vec<&Trace> = traces.iter().filter(|tr| q.applies(tr.run)).collect();
    let shown = if only_first {
        &defined[..defined.len().min(1)]
    } else {
        &defined[..]
    };
    let legend = q == Quantity::AxialForces;
    for tr in shown {
        for (i, (name, y)) in q.series(tr.run).into_iter().enumerate() {
            let label = format!("{name} column");
            // The second series of a run (the right column) in the next colour.
            let color = if i == 0 { tr.color } else { style::series_color(2 + i) };
            lines.push((style::decimate(&tr.run.history.t, &y), y, color, tr.dashed, label));
        }
    }
    let y = style::y_range(lines.iter().map(|l| l.1.as_slice()));
    let mut ch = style::chart(area, None, x, y, (if bottom { "t [s]" } else { "" }, q.label()))?;
    let first = traces[0].run;
    if first.kind() != "fixed" {
        style::shade_rocking(&mut ch, &first.history)?;
        style::mark_events(&mut ch, &first.events)?;
    }
    if y.0 < 0.0 && y.1 > 0.0 {
        ch.draw_series(std::iter::once(PathElement::new(
            vec![(x.0, 0.0), (x.1, 0.0)],
            style::GREY.mix(0.5),
        )))?;
    }
    // The first run on top.
    for (points, _, color, dashed, label) in lines.iter().rev() {
        style::line(&mut ch, points, *color, *dashed, legend.then_some(label.as_str()))?;
    }
    if legend {
        style::legend(&mut ch)?;
    }
    Ok(())
}
