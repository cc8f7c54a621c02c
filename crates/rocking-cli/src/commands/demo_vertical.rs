//! The demo's Table II comparison with a vertical ground motion: the vertical record it
//! plays, made by the project's Clough-Penzien generator (written into the study's folder,
//! so that the comparison reads it as a user's `--vertical FILE`), and the lines that set
//! the comparison beside the one without it.
//!
//! The vertical motion is seed 2 of the generator with the ground filter's frequency
//! doubled, ω_g = 30 rad/s (the firm soil's 15 rad/s; ζ_g = 0.6, the high-pass filter
//! unchanged): richer in high frequencies than the horizontal motion, as vertical motions
//! are. It is generated at 2/3 of the horizontal motion's PGA as generated, so that
//! scaled with the horizontal motion to each level (`--vertical` without
//! `--vertical-scale`) it is 2/3 of every level's PGA.

use crate::error::bad;
use anyhow::{Context, Result};
use rocking::excitation::synthetic::{CloughPenzien, Synthetic};
use rocking::units::{from_g, to_g};
use rocking_io::compare_table::overturn_cell;
use serde_json::Value;
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// The seed of the vertical motion \[-\].
pub const SEED: u64 = 2;
/// Its ground filter's circular frequency ω_g \[rad/s\]: twice the firm soil's.
pub const OMEGA_G: f64 = 2.0 * CloughPenzien::FIRM_SOIL.omega_g;
/// Its PGA against the horizontal motion's \[-\].
pub const V_OVER_H: f64 = 2.0 / 3.0;

/// What the vertical motion is, in the demo's words.
pub fn what() -> String {
    format!(
        "a vertical component at 2/3 of each level's PGA (synthetic, seed {SEED}, ω_g = {OMEGA_G} rad/s, scaled with the horizontal motion)"
    )
}

/// Writes the vertical record `path` (two columns, time \[s\] and a_v \[g\]): the motion of
/// the module's documentation for a horizontal motion generated at `horizontal_pga_g` \[g\]
/// over `duration_s` \[s\], in a model of gravity `g` \[m/s²\].
pub fn write_record(path: &Path, horizontal_pga_g: f64, duration_s: f64, g: f64) -> Result<()> {
    let s = Synthetic {
        filter: CloughPenzien {
            omega_g: OMEGA_G,
            ..CloughPenzien::FIRM_SOIL
        },
        ..Synthetic::new(SEED, from_g(V_OVER_H * horizontal_pga_g, g), duration_s)?
    };
    s.validate()?;
    let rec = s.generate().context("the demo's vertical motion")?;
    let mut text = format!(
        "# vertical ground acceleration, positive upward: Clough-Penzien seed {SEED}, omega_g = {OMEGA_G} rad/s, zeta_g = {}, PGA {} g\ntime_s,acc_g\n",
        s.filter.zeta_g,
        V_OVER_H * horizontal_pga_g
    );
    for (i, a) in rec.samples().enumerate() {
        let _ = writeln!(text, "{},{}", i as f64 * rec.dt(), to_g(a, g));
    }
    crate::outdir::write_atomically(path, |w| w.write_all(text.as_bytes()))
}

/// A peak of a run of `table.json`, 3 decimals, or `—`.
fn peak(run: &Value, key: &str) -> String {
    run[key].as_f64().map_or("—".into(), |x| format!("{x:.3}"))
}

/// One level's line: each quantity conventional → rocking (or the rocking pier's overturn).
fn level_line(l: &Value, label: &str) -> String {
    let (c, r) = (&l["conventional"], &l["rocking"]);
    let mut line = format!("  PGA {} g, {:<18}", l["pga_g"], format!("{label}:"));
    for (name, key) in [
        ("deck accel. [g]", "deck_accel_g"),
        ("OM/OM_cr", "om_over_om_cr"),
        ("(N_max−N0)/P_cr", "p_over_p_cr"),
    ] {
        let rps = match r["overturn_time_s"].as_f64() {
            Some(t) => overturn_cell(t),
            None => peak(r, key),
        };
        let _ = write!(line, " {name} {} → {rps},", peak(c, key));
    }
    line.pop();
    line
}

/// The lines that set the comparison of `with` (its `table.json`) beside that of
/// `without`, level by level: conventional → rocking pier, without and with the vertical
/// motion.
pub fn effect(without: &Path, with: &Path) -> Result<Vec<String>> {
    let read = |d: &Path| rocking_io::results::read_json(&d.join("table.json"));
    let (a, b) = (read(without)?, read(with)?);
    let (a, b) = (
        a.as_array().cloned().unwrap_or_default(),
        b.as_array().cloned().unwrap_or_default(),
    );
    if a.len() != b.len() {
        return Err(bad(
            "the demo's comparisons with and without the vertical motion have other levels",
        ));
    }
    let mut lines = vec!["Table II, conventional → rocking pier, without and with the vertical motion:".to_string()];
    for (x, y) in a.iter().zip(&b) {
        lines.push(level_line(x, "horizontal only"));
        lines.push(level_line(y, "with the vertical"));
    }
    Ok(lines)
}
