//! The elastic response spectrum of a record (`rocking record-info --spectrum --out`,
//! `spectrum.csv`): PSA, PSV and Sd in three panels against the period on a log axis.

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::csv_table::Table;
use super::style::{self, PlotError, BLUE, FONT, GREEN, GREY, ORANGE, PANEL_HEIGHT};
use super::Figure;
use crate::results::ResultsError;

/// A response spectrum as `spectrum.csv` holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Damping ratio ζ \[-\] (of the first row; `None` when empty).
    pub damping: Option<f64>,
    /// Periods T \[s\] (> 0).
    pub period: Vec<f64>,
    /// PSA \[g\].
    pub psa_g: Vec<f64>,
    /// PSV \[m/s\].
    pub psv: Vec<f64>,
    /// Sd \[m\].
    pub sd: Vec<f64>,
}

/// Reads `spectrum.csv` (rows with a period ≤ 0, which a log axis cannot show, are left out).
pub fn read(path: &Path) -> Result<Spectrum, ResultsError> {
    let t = Table::read(path, &["period_s", "psa_g", "psv_m_s", "sd_m", "damping"])?;
    let mut s = Spectrum {
        damping: None,
        period: Vec::new(),
        psa_g: Vec::new(),
        psv: Vec::new(),
        sd: Vec::new(),
    };
    for i in 0..t.rows.len() {
        let num = |c: &str| t.num(i, c).map(|v| v.unwrap_or(f64::NAN));
        let period = num("period_s")?;
        s.damping = s.damping.or(t.num(i, "damping")?);
        if period > 0.0 {
            s.period.push(period);
            s.psa_g.push(num("psa_g")?);
            s.psv.push(num("psv_m_s")?);
            s.sd.push(num("sd_m")?);
        }
    }
    Ok(s)
}

/// The height of the title row \[px\].
const HEADER: u32 = 36;

/// The figure of a response spectrum, drawn as `file`.
pub fn figure(file: &str, s: &Spectrum) -> Result<(Figure, String), PlotError> {
    let (lo, hi) = s
        .period
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &t| (a.min(t), b.max(t)));
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(PlotError::nothing("the spectrum has no period > 0"));
    }
    // A little room at both ends, so that a decade at an end is labelled.
    let x = if hi > lo {
        (lo / 1.01, hi * 1.01)
    } else {
        (lo / 1.5, hi * 1.5)
    };
    let damping = s.damping.map_or(String::new(), |z| format!(", ζ = {:.4} %", 100.0 * z));
    let damping = damping.replace(".0000 %", " %");
    let title = format!("Elastic response spectrum{damping}");
    let panels: [(&[f64], &str, RGBColor); 3] = [
        (&s.psa_g, "PSA [g]", BLUE),
        (&s.psv, "PSV [m/s]", ORANGE),
        (&s.sd, "Sd [m]", GREEN),
    ];
    let svg = style::svg(HEADER + 3 * PANEL_HEIGHT + 18, |root| {
        let (top, body) = root.split_vertically(HEADER);
        top.draw(&Text::new(title.as_str(), (20, 8), (FONT, 17).into_font()))?;
        let mut rest = body;
        for (k, (y, label, color)) in panels.iter().enumerate() {
            let bottom = k + 1 == panels.len();
            let (area, below) = rest.split_vertically(PANEL_HEIGHT + if bottom { 18 } else { 0 });
            panel(&area, &s.period, y, x, (label, *color), bottom)?;
            rest = below;
        }
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title: format!("{title} (PSA, PSV and Sd against the period)"),
        paper_figure: None,
        quantities: vec!["psa_g".into(), "psv_m_s".into(), "sd_m".into(), "period_s".into()],
    };
    Ok((fig, svg))
}

/// A tick label of the period axis: as many decimals as its first significant digit needs.
fn period_tick(t: f64) -> String {
    let decimals = (-t.log10().floor()).max(0.0) as usize;
    format!("{t:.decimals$}")
}

/// One panel: `y` against the periods `t`, the period axis logarithmic over `x` \[s\].
fn panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    t: &[f64],
    y: &[f64],
    x: (f64, f64),
    (label, color): (&str, RGBColor),
    bottom: bool,
) -> Result<(), PlotError> {
    let top = y.iter().copied().filter(|v| v.is_finite()).fold(0.0_f64, f64::max);
    let top = if top > 0.0 { top * 1.08 } else { 1.0 };
    let mut b = ChartBuilder::on(area);
    b.margin_left(8).margin_right(16).margin_top(8).margin_bottom(4);
    b.x_label_area_size(if bottom { 40 } else { 22 }).y_label_area_size(72);
    let mut ch = b.build_cartesian_2d((x.0..x.1).log_scale(), 0.0..top)?;
    let ticks = y_decimals(top);
    let fy = move |v: &f64| style::tick(*v, ticks);
    let fx = |v: &f64| period_tick(*v);
    ch.configure_mesh()
        .x_desc(if bottom { "period T [s]" } else { "" })
        .y_desc(label)
        .y_labels(6)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(GREY.mix(0.15))
        .draw()?;
    draw_line(&mut ch, t, y, color)
}

/// The decimals of the tick labels of an axis from 0 to `top` with at most 6 ticks: those
/// of the round step (1, 2 or 5 × 10^k) at least top/6, as plotters picks it.
fn y_decimals(top: f64) -> usize {
    let raw = top / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = mag
        * [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .find(|s| *s >= raw / mag - 1e-9)
            .unwrap_or(10.0);
    (-(step.log10() + 1e-9).floor()).clamp(0.0, 8.0) as usize
}

type LogChart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<plotters::coord::combinators::LogCoord<f64>, RangedCoordf64>>;

/// The spectrum's line, by increasing period (a list may give them in any order), with a
/// dot at every period when there are few.
fn draw_line(ch: &mut LogChart, t: &[f64], y: &[f64], color: RGBColor) -> Result<(), PlotError> {
    let mut points: Vec<(f64, f64)> = t
        .iter()
        .copied()
        .zip(y.iter().copied())
        .filter(|p| p.1.is_finite())
        .collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    ch.draw_series(LineSeries::new(points.clone(), color.stroke_width(1)))?;
    if points.len() <= 30 {
        ch.draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
    }
    Ok(())
}
