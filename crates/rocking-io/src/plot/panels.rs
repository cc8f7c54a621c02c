//! A stacked figure of time histories: one panel per quantity on a shared time axis, every
//! run overlaid; the rocking phases of the first run shaded and its events marked.

use plotters::prelude::*;

use super::quantity::Quantity;
use super::style::{self, Mark, PlotError, FONT, PANEL_HEIGHT};
use crate::history_columns::Column;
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
/// The height of a line naming what was left out \[px\].
const NOTE_LINE: u32 = 18;
/// The characters of a line of the note (13 px text across the 800 px figure).
const NOTE_CHARS: usize = 105;

/// The last time of a trace \[s\].
fn end(tr: &Trace) -> f64 {
    tr.run.history.t.last().copied().unwrap_or(0.0)
}

/// The time span of the traces \[s\]: from 0 to the end of the longest.
pub fn time_span(traces: &[Trace]) -> (f64, f64) {
    let end = traces.iter().map(end).fold(0.0_f64, f64::max);
    (0.0, if end > 0.0 { end } else { 1.0 })
}

/// The runs whose series a panel of `q` draws: every run that defines it, but the ground
/// (horizontal or vertical) of one only, the longest run's (the first of the longest), so that the ground panel
/// spans the time axis when a run ended early (an overturned pier); and the column forces
/// of the first run only, as four series would hide each other.
pub fn shown<'a, 'b>(q: Quantity, traces: &'b [Trace<'a>]) -> Vec<&'b Trace<'a>> {
    let defined: Vec<&Trace> = traces.iter().filter(|tr| q.applies(tr.run)).collect();
    match q {
        Quantity::GroundAccel | Quantity::GroundAccelV => {
            let longest = defined
                .iter()
                .copied()
                .reduce(|a, b| if end(b) > end(a) { b } else { a });
            longest.into_iter().collect()
        }
        Quantity::AxialForces => defined.into_iter().take(1).collect(),
        _ => defined,
    }
}

/// The quantities of `wanted` that no trace draws because a run's `history.csv` lacks
/// their columns (`--history-columns`).
pub fn left_out(traces: &[Trace], wanted: &[Quantity]) -> Vec<Quantity> {
    let drawn = drawable(traces, wanted);
    wanted
        .iter()
        .copied()
        .filter(|q| !drawn.contains(q) && traces.iter().any(|tr| q.left_out(tr.run)))
        .collect()
}

/// The sentence naming what `history.csv` left out: the quantities `left` and the shading
/// of the rocking phases without `phase`; `None` when nothing was.
pub fn left_out_note(traces: &[Trace], left: &[Quantity]) -> Option<String> {
    let mut parts: Vec<String> = left
        .iter()
        .map(|q| {
            let cols: Vec<&str> = q.columns().iter().map(|c| c.name()).collect();
            format!("{} ({})", q.label().split(" [").next().unwrap_or(""), cols.join(", "))
        })
        .collect();
    let first = traces.first()?.run;
    if first.kind() != "fixed" && !first.history.has(Column::Phase) {
        parts.push("the shading of the rocking phases (phase)".into());
    }
    (!parts.is_empty()).then(|| format!("Left out, their columns not in history.csv: {}", parts.join("; ")))
}

/// `text` broken at spaces into lines of at most `width` characters (a longer word on a
/// line of its own).
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(l) if l.chars().count() + 1 + word.chars().count() <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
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
/// that a trace defines (an error if none does, naming the columns missing), and a line
/// naming those left out for want of their columns in `history.csv`.
pub fn stacked(title: &str, traces: &[Trace], quantities: &[Quantity]) -> Result<String, PlotError> {
    let qs = drawable(traces, quantities);
    let note = left_out_note(traces, &left_out(traces, quantities));
    if qs.is_empty() || traces.is_empty() {
        let why = note.map_or(String::new(), |n| format!(" ({n})"));
        return Err(PlotError::nothing(format!(
            "none of the quantities is defined for these runs{why}"
        )));
    }
    let x = time_span(traces);
    let note = note.map_or_else(Vec::new, |n| wrap(&n, NOTE_CHARS));
    let header = HEADER + NOTE_LINE * note.len() as u32;
    style::svg(header + PANEL_HEIGHT * qs.len() as u32 + 18, |root| {
        let (top, body) = root.split_vertically(header);
        let (body, _) = body.split_vertically(PANEL_HEIGHT * qs.len() as u32 + 18);
        top.draw(&Text::new(title, (20, 8), (FONT, 17).into_font()))?;
        for (k, line) in note.iter().enumerate() {
            let y = (HEADER + NOTE_LINE * k as u32) as i32;
            top.draw(&Text::new(
                line.as_str(),
                (20, y),
                (FONT, 13).into_font().color(&style::GREY),
            ))?;
        }
        let mark = |d: bool| if d { Mark::Dashed } else { Mark::Line };
        let mut entries: Vec<(String, RGBColor, Mark)> = traces
            .iter()
            .map(|t| (t.label.to_string(), t.color, mark(t.dashed)))
            .collect();
        if traces[0].run.kind() != "fixed" && traces[0].run.history.has(Column::Phase) {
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
    let legend = q == Quantity::AxialForces;
    for tr in shown(q, traces) {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::history_columns::ALL;
    use crate::results::History;

    /// A run of `kind` whose history ends at `end` s, with a ground motion.
    fn run(kind: &str, end: f64) -> Run {
        let t: Vec<f64> = (0..=10).map(|k| end * f64::from(k) / 10.0).collect();
        let ones = vec![1.0; t.len()];
        Run {
            dir: "run".into(),
            history: History {
                columns: ALL.to_vec(),
                ground_accel_g: ones.clone(),
                axial_left: ones,
                t,
                ..History::default()
            },
            events: Vec::new(),
            summary: serde_json::json!({"kind": kind, "structure": "a-frame", "excitation": {"type": "synthetic"}}),
        }
    }

    fn trace(run: &Run) -> Trace<'_> {
        Trace {
            run,
            label: "",
            color: style::BLUE,
            dashed: false,
        }
    }

    #[test]
    fn the_ground_is_that_of_the_longest_run_and_spans_the_time_axis() {
        // A rocking pier that overturned at 1.07 s beside its twin that ran 11 s.
        let (rk, cv) = (run("flexible", 1.07), run("fixed", 11.0));
        let traces = [trace(&rk), trace(&cv)];
        let ground = shown(Quantity::GroundAccel, &traces);
        assert_eq!(ground.len(), 1);
        assert_eq!(ground[0].run.kind(), "fixed");
        assert_eq!(time_span(&traces), (0.0, 11.0));
        // Equal lengths: the first run's, as before.
        let (a, b) = (run("flexible", 5.0), run("fixed", 5.0));
        let traces = [trace(&a), trace(&b)];
        assert_eq!(shown(Quantity::GroundAccel, &traces)[0].run.kind(), "flexible");
        // The column forces of the first run only; the deck of both.
        assert_eq!(shown(Quantity::AxialForces, &traces).len(), 1);
        assert_eq!(shown(Quantity::DeckAccel, &traces).len(), 2);
    }

    /// The vertical ground's panel: only for a run whose summary has a vertical motion and
    /// whose column is not all zero; the longest run's, as the horizontal ground's.
    #[test]
    fn the_vertical_ground_is_drawn_for_a_run_with_a_vertical_motion() {
        let (mut rk, mut cv) = (run("flexible", 1.07), run("fixed", 11.0));
        assert!(!Quantity::GroundAccelV.applies(&rk), "no vertical motion");
        for r in [&mut rk, &mut cv] {
            r.history.ground_accel_v_g = vec![0.5; r.history.t.len()];
            r.summary["excitation"]["vertical"] = serde_json::json!({"type": "harmonic"});
        }
        let traces = [trace(&rk), trace(&cv)];
        let v = shown(Quantity::GroundAccelV, &traces);
        assert_eq!((v.len(), v[0].run.kind()), (1, "fixed"));
        rk.history.ground_accel_v_g.iter_mut().for_each(|x| *x = 0.0);
        assert!(!Quantity::GroundAccelV.applies(&rk), "a vertical motion of amplitude 0");
    }

    #[test]
    fn a_long_note_is_wrapped_at_spaces() {
        let lines = wrap("aa bb cc dddd e", 5);
        assert_eq!(lines, ["aa bb", "cc", "dddd", "e"]);
    }
}
