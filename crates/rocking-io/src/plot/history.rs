//! The time histories of one run: θ/θcr, θ̇, deck acceleration and displacement, the
//! supporting column's elongation, the column forces, OM/OM_cr and the ground
//! acceleration; rocking phases shaded, events marked, and the fixed-base twin overlaid
//! (dashed) where the folder holds one.

use super::panels::{self, Trace};
use super::quantity::Quantity;
use super::style::{PlotError, BLUE, ORANGE};
use super::Figure;
use crate::results::Run;

/// The runs of the figure: `run`, and `twin` dashed when given.
fn traces<'a>(run: &'a Run, twin: Option<&'a Run>) -> Vec<Trace<'a>> {
    let kind = run.kind();
    let mut traces = vec![Trace {
        run,
        label: match (kind, run.summary["structure"].as_str()) {
            ("fixed", _) => "conventional (fixed base)",
            (_, Some("block")) => "rocking block",
            _ => "rocking pier",
        },
        color: if kind == "fixed" { ORANGE } else { BLUE },
        dashed: false,
    }];
    if let Some(t) = twin {
        traces.push(Trace {
            run: t,
            label: "conventional (fixed base)",
            color: ORANGE,
            dashed: true,
        });
    }
    traces
}

/// What the figure of `run` leaves out for want of columns in `history.csv`, as a
/// sentence; `None` when nothing.
pub fn left_out(run: &Run, twin: Option<&Run>) -> Option<String> {
    let traces = traces(run, twin);
    panels::left_out_note(&traces, &panels::left_out(&traces, &Quantity::ALL))
}

/// The history figure of `run` (named `file`), with `twin` overlaid when given.
pub fn figure(file: &str, name: &str, run: &Run, twin: Option<&Run>) -> Result<(Figure, String), PlotError> {
    let kind = run.kind();
    let traces = traces(run, twin);
    let qs = panels::drawable(&traces, &Quantity::ALL);
    let title = format!("Time histories: {name} ({kind}; rocking shaded, uplifts green, impacts grey)");
    let svg = panels::stacked(&title, &traces, &Quantity::ALL)?;
    let fig = Figure {
        file: file.to_string(),
        title: format!("Time histories of {name}"),
        paper_figure: None,
        quantities: qs.iter().map(|q| q.key().to_string()).collect(),
    };
    Ok((fig, svg))
}
