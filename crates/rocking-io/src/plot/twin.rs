//! The rocking pier against its fixed-base twin at one PGA level of a comparison (the
//! paper's Figs. 7 and 16-18): deck acceleration, deck displacement and OM/OM_cr of both,
//! the ground acceleration, and the vertical one when the ground also moved vertically.

use super::panels::{self, Trace};
use super::quantity::Quantity;
use super::style::{PlotError, BLUE, ORANGE};
use super::Figure;
use crate::results::Run;

/// The quantities of the figure.
const QUANTITIES: [Quantity; 5] = [
    Quantity::DeckAccel,
    Quantity::DeckDisp,
    Quantity::OmRatio,
    Quantity::GroundAccel,
    Quantity::GroundAccelV,
];

/// The twin figure of one level (`level` names it, e.g. `PGA = 0.34 g`).
pub fn figure(file: &str, level: &str, rocking: &Run, conventional: &Run) -> Result<(Figure, String), PlotError> {
    let traces = [
        Trace {
            run: rocking,
            label: "rocking pier (RPS)",
            color: BLUE,
            dashed: false,
        },
        Trace {
            run: conventional,
            label: "conventional",
            color: ORANGE,
            dashed: false,
        },
    ];
    let title = format!("Rocking pier against its fixed-base twin, {level}");
    let svg = panels::stacked(&title, &traces, &QUANTITIES)?;
    let fig = Figure {
        file: file.to_string(),
        title,
        paper_figure: Some("Figs. 16-18".into()),
        quantities: panels::drawable(&traces, &QUANTITIES)
            .iter()
            .map(|q| q.key().to_string())
            .collect(),
    };
    Ok((fig, svg))
}
