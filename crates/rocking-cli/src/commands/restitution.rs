//! `rocking restitution`: γ against the aspect ratio h/b for several W/P (the paper's Fig. 4).

use crate::args::RestitutionArgs;
use crate::error::bad;
use crate::range::{self, Lowest, RangeOption};
use anyhow::{Context, Result};
use rocking::model::restitution::{ends_rocking, ENDS_ROCKING_NOTE};
use rocking::model::{AFrame, Restitution, Structure};
use std::io::Write;

/// `--aspect` (FROM:TO:STEP before).
const ASPECT_RANGE: RangeOption = RangeOption {
    name: "--aspect",
    lowest: Lowest::Positive,
    was_step: true,
};

fn ratios(list: &str) -> Result<Vec<f64>> {
    list.split(',')
        .map(|p| {
            p.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x > 0.0)
                .ok_or_else(|| {
                    bad(format!(
                        "--weight-ratio: `{}` is not a number > 0 (W/P, comma-separated)",
                        p.trim()
                    ))
                })
        })
        .collect()
}

/// Prints γ for every h/b of `--aspect` (rows) and W/P of `--weight-ratio` (columns) by the
/// chosen formula; with `--out`, also writes the table as CSV.
pub fn run(a: &RestitutionArgs) -> Result<()> {
    let aspects = range::values(&ASPECT_RANGE, &a.aspect)?;
    let ratios = ratios(&a.weight_ratio)?;
    // γ depends on h/b and W/P only: take b = 1 m, P = 1 N.
    let gamma = |hb: f64, wp: f64| -> Result<f64> {
        let s = Structure::AFrame(AFrame::new(hb, 1.0, wp, 1.0).context("restitution")?);
        Ok(match a.formula {
            Restitution::Momentum => s.restitution_momentum(),
            Restitution::Paper => s.restitution_paper().expect("an A-frame has Eq. 9"),
            // `--formula` takes the named rules only; a value is γ itself.
            Restitution::Value(v) => v,
        })
    };
    let mut header = vec!["h_over_b".to_string()];
    header.extend(ratios.iter().map(|r| format!("w_over_p_{r}")));
    let mut rows = Vec::with_capacity(aspects.len());
    for &hb in &aspects {
        let mut row = vec![hb];
        for &wp in &ratios {
            row.push(gamma(hb, wp)?);
        }
        rows.push(row);
    }
    // The file first: printing may meet a closed pipe, which ends the program.
    if let Some(path) = &a.out {
        let mut text = header.join(",") + "\n";
        for row in &rows {
            text += &row.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
            text.push('\n');
        }
        crate::outdir::write_atomically(path, |w| w.write_all(text.as_bytes()))?;
    }
    let formula = match a.formula {
        Restitution::Momentum => "γ = 1 − 2Mb²/I_o (angular momentum)",
        Restitution::Paper => "γ by the paper's Eq. 9 as printed",
        Restitution::Value(_) => "γ as given",
    };
    println!("{formula}");
    println!(
        "{:>9} {}",
        "h/b",
        ratios
            .iter()
            .map(|r| format!("{:>10}", format!("W/P={r}")))
            .collect::<String>()
    );
    // γ ≤ 0 (docs/model.md#restitution-nonpositive): marked `*`, with a note.
    let mark = |g: f64| if ends_rocking(g) { "*" } else { " " };
    for row in &rows {
        println!(
            "{:>9.4} {}",
            row[0],
            row[1..]
                .iter()
                .map(|g| format!("{g:>10.6}{}", mark(*g)))
                .collect::<String>()
        );
    }
    if rows.iter().any(|r| r[1..].iter().any(|g| ends_rocking(*g))) {
        println!("* {ENDS_ROCKING_NOTE}");
    }
    Ok(())
}
