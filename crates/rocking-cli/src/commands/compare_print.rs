//! The printed table of `rocking compare`: a block of three columns a level
//! (conventional, RPS, reduction in percent), one line a quantity of the paper's Table II.
//!
//! At a level where the rocking pier overturned, its column reads `overturned at T s` on
//! every line and every reduction `—`: the peaks of a collapse are no response to compare.

use crate::show;
use rocking::analysis::Level;
use rocking::dynamics::System;
use rocking_io::compare_table::{overturn_cell, overturned_at, rps_outcome, ROWS};

/// The width of the label column (characters).
const LABEL: usize = 22;
/// The widths of the conventional and reduction columns (characters).
const CONV: usize = 8;
const REDUCTION: usize = 12;

/// The width of a level's RPS column: 8 characters, or the overturn's text.
fn rps_width<O>(l: &Level<O>) -> usize {
    overturned_at(l).map_or(CONV, |t| overturn_cell(t).chars().count().max(CONV))
}

/// A number right-aligned in `width` with `digits` decimals, `—` for none.
fn cell(x: Option<f64>, width: usize, digits: usize) -> String {
    match x {
        Some(x) => format!("{x:>width$.digits$}"),
        None => format!("{:>width$}", "—"),
    }
}

/// The title line: the model, the motion and the two piers.
fn title(name: &str, what: &str, time_scale: f64, sys: &System) -> String {
    format!(
        "{name} under {what}{}: fixed-base twin (Conventional) against the rocking pier (RPS, kind {}, law {}, dt {} s)",
        if time_scale != 1.0 { format!(", time scale {time_scale}") } else { String::new() },
        sys.analysis().kind.name(),
        sys.analysis().law.name(),
        show::num(sys.analysis().dt)
    )
}

/// One quantity's line at every level.
fn quantity_line<O>(row: &rocking_io::compare_table::Row, results: &[Level<O>]) -> String {
    let mut line = format!("{:<LABEL$}", row.label);
    for l in results {
        let [c, r, red] = row.cells(l);
        let w = rps_width(l);
        let rps = match overturned_at(l) {
            Some(t) => format!("{:>w$}", overturn_cell(t)),
            None => cell(r, w, 3),
        };
        line += &format!("| {} {rps} {}", cell(c, CONV, 3), cell(red, REDUCTION, 1));
    }
    line
}

/// The lines of the table (title, two header lines, the quantities, the RPS outcome).
pub fn lines<O>(name: &str, what: &str, time_scale: f64, sys: &System, results: &[Level<O>]) -> Vec<String> {
    let mut out = vec![title(name, what, time_scale, sys)];
    let mut head = format!("{:<LABEL$}", "");
    let mut sub = head.clone();
    for l in results {
        let w = rps_width(l);
        let block = CONV + 1 + w + 1 + REDUCTION;
        head += &format!("| {:^block$}", format!("PGA = {} g", l.level));
        sub += &format!("| {:>CONV$} {:>w$} {:>REDUCTION$}", "Conv.", "RPS", "Reduct. (%)");
    }
    out.extend([head, sub]);
    for row in &ROWS {
        if results.iter().all(|l| row.cells(l)[..2].iter().all(Option::is_none)) {
            continue;
        }
        out.push(quantity_line(row, results));
    }
    let mut line = format!("{:<LABEL$}", "RPS outcome");
    for l in results {
        let block = CONV + 1 + rps_width(l) + 1 + REDUCTION;
        let o = rps_outcome(overturned_at(l));
        line += &format!("| {o:^block$}");
    }
    out.push(line);
    out
}
