//! `rocking plot DIR`: every figure the outputs in DIR support, into DIR/figures/, with
//! figures/index.json.

use crate::args::PlotArgs;
use crate::error::bad;
use crate::outdir::{lock_existing, write_atomically};
use anyhow::{Context, Result};
use rocking_io::plot::{index_json, plot_folder, Drawn, Figure};
use std::fs;
use std::io::Write;
use std::path::Path;

/// Draws the figures of `dir` and writes them with index.json into `dir/figures/`. Figures
/// that could not be drawn are listed on stderr and left out; the result says which.
pub fn draw_and_write(dir: &Path) -> Result<Drawn> {
    let drawn = plot_folder(dir)?;
    let out = dir.join("figures");
    fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    for (fig, svg) in &drawn.figures {
        write_atomically(&out.join(&fig.file), |w| w.write_all(svg.as_bytes()))?;
    }
    let figures: Vec<Figure> = drawn.figures.iter().map(|(f, _)| f.clone()).collect();
    let index = serde_json::to_string_pretty(&index_json(&figures))?;
    write_atomically(&out.join("index.json"), |w| writeln!(w, "{index}"))?;
    for (file, note) in &drawn.left_out {
        eprintln!("note: figure {file}: {note}");
    }
    for f in &drawn.failures {
        eprintln!("figure {} not drawn: {}", f.figure, f.error);
    }
    Ok(drawn)
}

/// The error for the figures that failed, if any: bad input (exit 2) when an input file is
/// at fault.
pub fn failures(drawn: &Drawn) -> Result<()> {
    if drawn.failures.is_empty() {
        return Ok(());
    }
    let list: Vec<String> = drawn
        .failures
        .iter()
        .map(|f| format!("{} ({})", f.figure, f.error))
        .collect();
    let msg = format!("{} figure(s) not drawn: {}", drawn.failures.len(), list.join("; "));
    if drawn.failures.iter().any(|f| f.bad_input) {
        Err(bad(msg))
    } else {
        Err(anyhow::anyhow!(msg))
    }
}

/// The line of `--plot` saying what was drawn into `dir/figures/`, then the error for the
/// figures that failed, if any.
pub fn say_drawn(dir: &Path, drawn: &Drawn) -> Result<()> {
    println!(
        "drew {} figure(s) into {}",
        drawn.figures.len(),
        dir.join("figures").display()
    );
    failures(drawn)
}

/// Draws the figures of the folder just written and says so (`spectrum`, `fragility`).
pub fn plot_after_run(dir: &Path) -> Result<()> {
    let drawn = draw_and_write(dir)?;
    say_drawn(dir, &drawn)
}

/// Draws every figure that DIR's outputs support into DIR/figures/ with its index.json; an
/// error if a figure could not be drawn.
pub fn run(a: &PlotArgs) -> Result<()> {
    let _lock = lock_existing(&a.dir, "DIR")?;
    let drawn = draw_and_write(&a.dir)?;
    println!(
        "drew {} figure(s) into {} (listed in index.json)",
        drawn.figures.len(),
        a.dir.join("figures").display()
    );
    failures(&drawn)
}
