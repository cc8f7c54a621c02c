//! What every figure shares: the size, the fonts, the colours, the decimation of long
//! series for drawing, the shading of rocking phases and the marks of events.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::results::{Event, History};

/// Width of every figure \[px\]: legible at 800 px.
pub const WIDTH: u32 = 800;
/// Height of one panel of a stacked figure \[px\].
pub const PANEL_HEIGHT: u32 = 190;
/// The font family (SVG text; the viewer's sans-serif font, no font file needed).
pub const FONT: &str = "sans-serif";
/// Points kept per series for drawing: min and max of each of this many time buckets, for
/// series of more than 5000 points (shorter ones are drawn whole).
pub const BUCKETS: usize = 700;

/// The rocking pier (and the first series).
pub const BLUE: RGBColor = RGBColor(31, 119, 180);
/// The conventional (fixed-base) pier (and the second series).
pub const ORANGE: RGBColor = RGBColor(230, 97, 1);
/// A third and fourth series.
pub const GREEN: RGBColor = RGBColor(44, 160, 44);
/// The fourth series.
pub const PURPLE: RGBColor = RGBColor(148, 103, 189);
/// Overturning marks.
pub const RED: RGBColor = RGBColor(214, 39, 40);
/// Grey for impact marks and zero lines.
pub const GREY: RGBColor = RGBColor(120, 120, 120);

/// The colour of series `i`.
pub fn series_color(i: usize) -> RGBColor {
    [BLUE, ORANGE, GREEN, PURPLE, RED, GREY][i % 6]
}

/// A chart of f64 against f64.
pub type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A figure that could not be drawn from outputs that were read. Always a failed
/// computation ([`rocking::ErrorKind::Computation`]): the outputs are the program's own, read
/// without error (an output that cannot be read is a [`crate::results::ResultsError`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// The outputs hold nothing the figure can show (no point, no level, no mode).
    #[error("{reason}")]
    NothingToDraw {
        /// What is missing, as a sentence (`the spectrum has no point`).
        reason: String,
    },
    /// The drawing backend failed.
    #[error("{message}")]
    Drawing {
        /// The backend's message.
        message: String,
    },
}

impl PlotError {
    /// [`PlotError::NothingToDraw`] with `reason`.
    pub fn nothing(reason: impl Into<String>) -> Self {
        PlotError::NothingToDraw { reason: reason.into() }
    }
}

impl rocking::Kinded for PlotError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Computation
    }
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for PlotError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        PlotError::Drawing { message: e.to_string() }
    }
}

/// Draws into an SVG document of `WIDTH` × `height` and returns its text.
pub fn svg(
    height: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)?;
        draw(&root)?;
        root.present()?;
    }
    let dashed = format!("stroke-width=\"{DASHED_WIDTH}\"");
    let text = text.replace(&dashed, &format!("{dashed} stroke-dasharray=\"7 4\""));
    Ok(super::fine_line::expand(&text))
}

/// `(t, y)` pairs of a series reduced to the minimum and the maximum of each of `BUCKETS`
/// time buckets, in time order, so that peaks survive, and the last point; NaN values are
/// left out (a series
/// with gaps is drawn as separate pieces by [`pieces`]).
pub fn decimate(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    if n <= 5000 {
        return (0..n).map(|i| (t[i], y[i])).collect();
    }
    let (t0, t1) = (t[0], t[n - 1]);
    let width = (t1 - t0) / BUCKETS as f64;
    let mut out = Vec::with_capacity(2 * BUCKETS + 2);
    let mut i = 0;
    for b in 0..BUCKETS {
        let end_t = t0 + (b + 1) as f64 * width;
        let (mut lo, mut hi): (Option<usize>, Option<usize>) = (None, None);
        while i < n && (t[i] <= end_t || b == BUCKETS - 1) {
            if y[i].is_finite() {
                if lo.is_none_or(|k| y[i] < y[k]) {
                    lo = Some(i);
                }
                if hi.is_none_or(|k| y[i] > y[k]) {
                    hi = Some(i);
                }
            } else if let Some(k) = hi {
                // Keep a gap as a gap.
                out.push((t[k], y[k]));
                out.push((t[i], f64::NAN));
                lo = None;
                hi = None;
            }
            i += 1;
        }
        if let (Some(a), Some(c)) = (lo, hi) {
            let (a, c) = if a <= c { (a, c) } else { (c, a) };
            out.push((t[a], y[a]));
            if c != a {
                out.push((t[c], y[c]));
            }
        }
    }
    // The last point, so that a line ends where its series does (a flat tail keeps only
    // the first point of each bucket).
    if y[n - 1].is_finite() && out.last().is_none_or(|p| p.0 < t[n - 1]) {
        out.push((t[n - 1], y[n - 1]));
    }
    out
}

/// The runs of finite points of a decimated series.
pub fn pieces(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|p| !p.1.is_finite())
        .filter(|s| !s.is_empty())
        .map(<[_]>::to_vec)
        .collect()
}

/// The smallest and largest finite value of several series, padded by 5 % (a flat series
/// gets ±1, or ±10 % of its value).
pub fn y_range<'a>(series: impl IntoIterator<Item = &'a [f64]>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &y in s.iter().filter(|y| y.is_finite()) {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    if hi - lo <= 1e-12 * hi.abs().max(lo.abs()) {
        let d = if hi == 0.0 { 1.0 } else { 0.1 * hi.abs() };
        return (lo - d, hi + d);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Time intervals of the history spent rocking (`rock+` or `rock-`).
pub fn rocking_intervals(h: &History) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start: Option<f64> = None;
    for (t, p) in h.t.iter().zip(&h.phase) {
        let rocking = p.is_rocking();
        match (rocking, start) {
            (true, None) => start = Some(*t),
            (false, Some(s)) => {
                out.push((s, *t));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(t)) = (start, h.t.last()) {
        out.push((s, *t));
    }
    out
}

/// Shades the rocking intervals of `h` in light blue across the chart's height.
pub fn shade_rocking(chart: &mut Chart, h: &History) -> Result<(), PlotError> {
    let y = chart.y_range();
    let fill = BLUE.mix(0.10).filled();
    chart.draw_series(
        rocking_intervals(h)
            .into_iter()
            .map(|(a, b)| Rectangle::new([(a, y.start), (b, y.end)], fill)),
    )?;
    Ok(())
}

/// Marks events: uplifts as short green ticks at the top, impacts as short grey ticks at
/// the bottom (only when there are fewer than 150), an overturn as a thick red line.
pub fn mark_events(chart: &mut Chart, events: &[Event]) -> Result<(), PlotError> {
    let y = chart.y_range();
    let h = y.end - y.start;
    let impacts = events.iter().filter(|e| e.kind == "impact").count();
    for e in events {
        let (y0, style) = match e.kind.as_str() {
            "impact" if impacts < 150 => (y.start, GREY.mix(0.6).stroke_width(1)),
            "uplift+" | "uplift-" => (y.end - 0.08 * h, GREEN.stroke_width(3)),
            "overturn" => (y.start, RED.stroke_width(3)),
            _ => continue,
        };
        let (a, b) = match e.kind.as_str() {
            "impact" => (y.start, y.start + 0.08 * h),
            _ => (y0, y.end),
        };
        chart.draw_series(std::iter::once(PathElement::new(vec![(e.t, a), (e.t, b)], style)))?;
    }
    Ok(())
}

/// The stroke width that marks a dashed series: plotters has no dash style, so a dashed
/// series is drawn this wide and [`svg`] gives such lines an SVG dash array. Nothing else
/// is drawn with this width.
const DASHED_WIDTH: u32 = 2;

/// A line series at sub-pixel precision ([`super::fine_line`]); `dashed` draws it in
/// dashes (the second model of a pair); `label` is its entry in the chart's legend.
pub fn line(
    chart: &mut Chart,
    points: &[(f64, f64)],
    color: RGBColor,
    dashed: bool,
    label: Option<&str>,
) -> Result<(), PlotError> {
    let width = if dashed { DASHED_WIDTH } else { 1 };
    let style = color.stroke_width(width);
    for piece in pieces(points) {
        super::fine_line::draw(chart, &piece, color, width, dashed)?;
    }
    if let Some(l) = label {
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label(l)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    Ok(())
}

/// The legend box, top right.
pub fn legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>) -> Result<(), PlotError> {
    legend_at(chart, SeriesLabelPosition::UpperRight)
}

/// The legend box at `pos`.
pub fn legend_at<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, pos: SeriesLabelPosition) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .position(pos)
        .background_style(WHITE.mix(0.85))
        .border_style(GREY)
        .label_font((FONT, 13))
        .draw()?;
    Ok(())
}

/// The number of decimals that tick labels need over `range` with at most `n` ticks: those
/// of the round step (1, 2 or 5 × 10^k) at least range/n, as plotters picks it.
fn decimals(range: (f64, f64), n: usize) -> usize {
    let raw = (range.1 - range.0).abs() / n.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return 0;
    }
    let mag = 10f64.powf(raw.log10().floor());
    let m = raw / mag;
    let step = mag
        * [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .find(|s| *s >= m - 1e-9)
            .unwrap_or(10.0);
    (-(step.log10() + 1e-9).floor()).clamp(0.0, 8.0) as usize
}

/// A tick label: as many decimals as the tick step needs, and never `-0`.
pub fn tick(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        "0".into()
    } else {
        s
    }
}

/// A chart with axis descriptions in a panel, with a light grid; an empty x description
/// leaves out the x label area's title.
pub fn chart<'a, 'b>(
    area: &DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    caption: Option<&str>,
    x: (f64, f64),
    y: (f64, f64),
    labels: (&str, &str),
) -> Result<Chart<'a, 'b>, PlotError>
where
    'b: 'a,
{
    let mut b = ChartBuilder::on(area);
    b.margin_left(8).margin_right(16).margin_top(8).margin_bottom(4);
    b.x_label_area_size(if labels.0.is_empty() { 22 } else { 40 })
        .y_label_area_size(72);
    if let Some(c) = caption {
        b.caption(c, (FONT, 16));
    }
    let mut ch = b.build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let (dx, dy) = (decimals(x, 10), decimals(y, 6));
    let fx = move |v: &f64| tick(*v, dx);
    let fy = move |v: &f64| tick(*v, dy);
    ch.configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .x_labels(10)
        .y_labels(6)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(GREY.mix(0.15))
        .draw()?;
    Ok(ch)
}

/// How a legend entry is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// A light box (a shaded interval).
    Shade,
}

/// A legend in a row of the header: a mark in each colour and its label, from `x`.
pub fn header_legend(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    entries: &[(String, RGBColor, Mark)],
    (mut x, y): (i32, i32),
) -> Result<(), PlotError> {
    for (label, color, mark) in entries {
        let style = color.stroke_width(3);
        match mark {
            Mark::Dashed => {
                area.draw(&PathElement::new(vec![(x, y), (x + 8, y)], style))?;
                area.draw(&PathElement::new(vec![(x + 14, y), (x + 22, y)], style))?;
            }
            Mark::Line => area.draw(&PathElement::new(vec![(x, y), (x + 22, y)], style))?,
            Mark::Shade => area.draw(&Rectangle::new([(x, y - 6), (x + 22, y + 6)], color.mix(0.15).filled()))?,
        }
        area.draw(&Text::new(label.clone(), (x + 28, y - 7), (FONT, 13).into_font()))?;
        x += 40 + (7.5 * label.chars().count() as f64) as i32;
    }
    Ok(())
}
