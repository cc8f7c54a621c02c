//! `rocking fragility SWEEP_DIR --im COLUMN --edp COLUMN --limits LIST`: from a sweep over
//! records and intensity levels, the fraction of analyses exceeding each limit state at
//! each intensity, and the lognormal fragility fitted to it by maximum likelihood (Baker
//! 2015; `rocking::analysis::fragility`).
//!
//! A case exceeds a numeric limit when its demand is at least the limit, or when it
//! overturned (a collapse exceeds every limit state); it exceeds `overturned` when it
//! overturned. Cases with outcome = error are left out and counted on stderr.

use crate::args::FragilityArgs;
use crate::error::bad;
use crate::outdir::{lock, write_atomically};
use anyhow::Result;
use rocking::analysis::fragility::{fit, levels, separation, Fragility, Level};
use rocking_io::sweep_results::read_columns;
use std::fmt::Write as _;
use std::io::Write;

/// A limit state.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Limit {
    /// The demand at least this.
    Value(f64),
    /// Overturned.
    Overturned,
}

impl Limit {
    fn name(&self) -> String {
        match self {
            Limit::Value(v) => v.to_string(),
            Limit::Overturned => "overturned".into(),
        }
    }
}

fn limits(s: &str) -> Result<Vec<Limit>> {
    s.split(',')
        .map(|p| match p.trim() {
            "overturned" => Ok(Limit::Overturned),
            t => t
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .map(Limit::Value)
                .ok_or_else(|| bad(format!("--limits: `{t}` is neither a number nor `overturned`"))),
        })
        .collect()
}

/// One case: intensity, demand (None for an overturned case without one), overturned.
type Obs = (f64, Option<f64>, bool);

fn observations(a: &FragilityArgs) -> Result<Vec<Obs>> {
    let path = a.dir.join("results.csv");
    let name = path.display().to_string();
    let bytes = std::fs::read(&path).map_err(|e| {
        let hint = if a.dir.join("results.csv.partial").exists() {
            " (the sweep is not finished: --resume it)"
        } else {
            ""
        };
        bad(format!("{name}: cannot read: {e}{hint}"))
    })?;
    let rows = read_columns(&bytes, &name, &[&a.im, &a.edp, "outcome"])?;
    let (mut out, mut errors) = (Vec::new(), 0);
    for (i, r) in rows.iter().enumerate() {
        if r[2] == "error" {
            errors += 1;
            continue;
        }
        let num = |s: &str, col: &str| -> Result<f64> {
            s.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(format!("{name}: row {}: {col} = `{s}` is not a number", i + 1)))
        };
        let im = num(&r[0], &a.im)?;
        if im <= 0.0 {
            return Err(bad(format!(
                "{name}: row {}: {} = {im}: an intensity must be > 0",
                i + 1,
                a.im
            )));
        }
        let overturned = r[2] == "overturned";
        let edp = if overturned && r[1].is_empty() {
            None
        } else {
            Some(num(&r[1], &a.edp)?)
        };
        out.push((im, edp, overturned));
    }
    if errors > 0 {
        eprintln!("note: {errors} cases with outcome = error left out");
    }
    Ok(out)
}

fn exceeds(limit: Limit, (_, edp, overturned): &Obs) -> bool {
    match limit {
        Limit::Overturned => *overturned,
        Limit::Value(v) => *overturned || edp.is_some_and(|e| e >= v),
    }
}

/// Reads the sweep's results, counts the exceedances of each limit at each intensity level,
/// fits a lognormal fragility to each limit, prints the fits and writes both tables.
pub fn run(a: &FragilityArgs) -> Result<()> {
    let limits = limits(&a.limits)?;
    let obs = observations(a)?;
    let out = a.out.clone().unwrap_or_else(|| a.dir.clone());
    let _lock = lock(&out, "--out")?;
    let mut table = String::from("limit,im,cases,exceeded,observed_fraction,fitted_probability\n");
    let mut fits = String::from("limit,median,beta,se_ln_median,se_beta,levels,cases,log_likelihood\n");
    println!(
        "{} against {} ({} cases): lognormal fragility, maximum likelihood",
        a.edp,
        a.im,
        obs.len()
    );
    println!(
        "{:>12} {:>10} {:>8} {:>12} {:>8}",
        "limit", "median", "β", "se(ln θ)", "se(β)"
    );
    for limit in limits {
        let pairs: Vec<(f64, bool)> = obs.iter().map(|o| (o.0, exceeds(limit, o))).collect();
        let lv = levels(&pairs);
        let f = fit(&lv);
        write_levels(&mut table, limit, &lv, f.as_ref().ok())?;
        match f {
            Ok(f) => {
                writeln!(
                    fits,
                    "{},{},{},{},{},{},{},{}",
                    limit.name(),
                    f.median,
                    f.beta,
                    f.se_ln_median,
                    f.se_beta,
                    lv.len(),
                    pairs.len(),
                    f.log_likelihood
                )?;
                println!(
                    "{:>12} {:>10.4} {:>8.4} {:>12.4} {:>8.4}",
                    limit.name(),
                    f.median,
                    f.beta,
                    f.se_ln_median,
                    f.se_beta
                );
            }
            Err(e) => {
                writeln!(fits, "{},,,,,{},{},", limit.name(), lv.len(), pairs.len())?;
                // A separation is said with the intensity measure's column.
                let why = separation(&lv).map_or_else(|| e.to_string(), |s| s.describe(&a.im));
                println!("{:>12} no fit: {why}", limit.name());
            }
        }
    }
    write_atomically(&out.join("fragility.csv"), |w| w.write_all(table.as_bytes()))?;
    write_atomically(&out.join("fragility-fit.csv"), |w| w.write_all(fits.as_bytes()))?;
    // What the curves are of, for the figure's axis.
    let about = serde_json::to_string_pretty(&serde_json::json!({"im": a.im, "edp": a.edp}))?;
    write_atomically(&out.join("fragility.json"), |w| writeln!(w, "{about}"))?;
    println!(
        "wrote {}, {}, {}",
        out.join("fragility.csv").display(),
        out.join("fragility-fit.csv").display(),
        out.join("fragility.json").display()
    );
    crate::commands::plot::plot_after_run(&out)
}

fn write_levels(table: &mut String, limit: Limit, lv: &[Level], f: Option<&Fragility>) -> Result<()> {
    for l in lv {
        let fitted = f.map_or(String::new(), |f| f.probability(l.im).to_string());
        writeln!(
            table,
            "{},{},{},{},{},{fitted}",
            limit.name(),
            l.im,
            l.count,
            l.exceeded,
            l.exceeded as f64 / l.count as f64
        )?;
    }
    Ok(())
}
