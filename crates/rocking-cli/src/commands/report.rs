//! `rocking report DIR`: DIR/index.html, one self-contained file with the figures the folder
//! supports, the summaries and the animated pier.

use crate::args::ReportArgs;
use crate::commands::plot;
use crate::outdir::{lock_existing, write_atomically};
use anyhow::Result;
use rocking_io::plot::Drawn;
use rocking_io::report::{build, Meta};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes `dir/index.html` from the figures and runs of `drawn`; returns its path.
pub fn write(dir: &Path, drawn: &Drawn) -> Result<PathBuf> {
    let meta = Meta {
        command_line: crate::commands::command_line(),
    };
    let html = build(dir, drawn, &meta)?;
    let path = dir.join("index.html");
    write_atomically(&path, |w| w.write_all(html.as_bytes()))?;
    Ok(path)
}

/// Draws DIR's figures and writes DIR/index.html, printing its size; an error if a figure
/// could not be drawn.
pub fn run(a: &ReportArgs) -> Result<()> {
    let _lock = lock_existing(&a.dir, "DIR")?;
    let drawn = plot::draw_and_write(&a.dir)?;
    let path = write(&a.dir, &drawn)?;
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!(
        "wrote {} ({:.2} MB, {} figure(s))",
        path.display(),
        size as f64 / 1e6,
        drawn.figures.len()
    );
    plot::failures(&drawn)
}
