//! `rocking record-info --spectrum`: the options of the elastic response spectrum
//! (--damping, --periods), its table on stdout and its files under --out. The numerics
//! are in `rocking::excitation::response_spectrum`.

use crate::error::bad;
use crate::outdir::write_atomically;
use anyhow::{Context, Result};
use rocking::excitation::response_spectrum::{
    default_periods, log_periods, response_spectrum, ResponseSpectrum, DEFAULT_DAMPING,
};
use rocking::excitation::Record;
use rocking::units::to_g;
use rocking_io::record_info::spectrum_csv;
use std::io::Write;
use std::path::Path;

/// The most periods one --periods gives.
const MAX_PERIODS: usize = 100_000;

/// What --periods expects, for its errors.
const PERIODS_EXPECTED: &str = "expected FROM:TO:COUNT (0 < FROM <= TO [s], COUNT periods log-spaced with both ends \
     included, a whole number from 2, or 1 when FROM = TO) or a comma-separated list of periods > 0 [s], e.g. 0.2,0.5,1";

/// ζ from --damping, checked: in [0, 1).
pub fn damping(given: Option<f64>) -> Result<f64> {
    let z = given.unwrap_or(DEFAULT_DAMPING);
    if z.is_finite() && (0.0..1.0).contains(&z) {
        Ok(z)
    } else {
        Err(bad(format!(
            "--damping {z}: expected a damping ratio ζ in [0, 1) (0.05 is 5 % of critical)"
        )))
    }
}

/// The periods \[s\] of --periods (the default set without it), checked.
pub fn periods(given: Option<&str>) -> Result<Vec<f64>> {
    let Some(s) = given else {
        return Ok(default_periods());
    };
    let out = if s.contains(':') { range(s)? } else { list(s)? };
    if out.is_empty() || out.len() > MAX_PERIODS {
        return Err(bad(format!(
            "--periods `{s}`: {} periods: expected 1 to {MAX_PERIODS}",
            out.len()
        )));
    }
    Ok(out)
}

/// FROM:TO:COUNT.
fn range(s: &str) -> Result<Vec<f64>> {
    let v: Vec<Option<f64>> = s
        .split(':')
        .map(|x| x.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    let [Some(from), Some(to), Some(count)] = v.as_slice() else {
        return Err(bad(format!("--periods `{s}`: {PERIODS_EXPECTED}")));
    };
    if count.fract() != 0.0 || *count < 1.0 || *count > MAX_PERIODS as f64 {
        return Err(bad(format!("--periods `{s}`: COUNT {count}: {PERIODS_EXPECTED}")));
    }
    log_periods(*from, *to, *count as usize).map_err(|e| bad(format!("--periods `{s}`: {e}; {PERIODS_EXPECTED}")))
}

/// A comma-separated list, each > 0 and finite.
fn list(s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|x| match x.trim().parse::<f64>() {
            Ok(t) if t.is_finite() && t > 0.0 => Ok(t),
            _ => Err(bad(format!(
                "--periods `{s}`: `{}` is not a period > 0: {PERIODS_EXPECTED}",
                x.trim()
            ))),
        })
        .collect()
}

/// The spectrum of `rec` at `periods` for `zeta`.
pub fn compute(rec: &Record, periods: &[f64], zeta: f64) -> Result<ResponseSpectrum> {
    response_spectrum(rec, periods, zeta).context("the response spectrum")
}

/// `x` with `digits` significant digits, in fixed notation.
fn significant(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let decimals = (digits - 1 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// The table of the spectrum on stdout, PSA in multiples of `g` \[m/s²\].
pub fn print_table(s: &ResponseSpectrum, g: f64) {
    println!();
    println!(
        "elastic response spectrum, ζ = {} (exact for the linear interpolation; peaks between samples)",
        s.damping
    );
    println!("{:>10} {:>10} {:>12} {:>14}", "T (s)", "PSA (g)", "PSV (m/s)", "Sd (m)");
    for i in 0..s.periods.len() {
        println!(
            "{:>10} {:>10} {:>12} {:>14}",
            significant(s.periods[i], 4),
            format!("{:.4}", to_g(s.psa[i], g)),
            significant(s.psv[i], 4),
            significant(s.sd[i], 4)
        );
    }
}

/// Writes `spectrum.csv` into `dir` and draws its figure into `dir/figures/`; returns what
/// was written, to be said once everything is complete.
pub fn write_out(dir: &Path, s: &ResponseSpectrum, g: f64) -> Result<String> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let csv = dir.join("spectrum.csv");
    let text = spectrum_csv(s, g);
    write_atomically(&csv, |w| w.write_all(text.as_bytes()))?;
    let drawn = super::plot::draw_and_write(dir)?;
    super::plot::failures(&drawn)?;
    Ok(format!(
        "wrote {} and {} figure(s) into {}",
        csv.display(),
        drawn.figures.len(),
        dir.join("figures").display()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn periods_parse_as_a_log_range_or_a_list() {
        let r = periods(Some("0.1:10:3")).unwrap();
        assert_eq!(r.len(), 3);
        assert!((r[1] - 1.0).abs() < 1e-15);
        assert_eq!(periods(Some("0.5, 1,2")).unwrap(), vec![0.5, 1.0, 2.0]);
        assert_eq!(periods(None).unwrap().len(), 100);
        for bad in [
            "0:1:5",
            "1:0.5:3",
            "0.1:1:2.5",
            "0.1:1",
            "0.1:1:0",
            "a,1",
            "-1",
            "0.1,,1",
            "nan",
            "1:2:1",
        ] {
            let e = periods(Some(bad)).unwrap_err().to_string();
            assert!(e.contains("--periods") && e.contains("FROM:TO:COUNT"), "{bad}: {e}");
        }
    }

    #[test]
    fn damping_is_checked() {
        assert_eq!(damping(None).unwrap(), 0.05);
        assert_eq!(damping(Some(0.0)).unwrap(), 0.0);
        for z in [1.0, -0.1, f64::NAN] {
            let e = damping(Some(z)).unwrap_err().to_string();
            assert!(e.contains("--damping") && e.contains("[0, 1)"), "{e}");
        }
    }

    #[test]
    fn significant_digits() {
        assert_eq!(significant(0.000_008_662_4, 4), "0.000008662");
        assert_eq!(significant(12.345_6, 4), "12.35");
        assert_eq!(significant(0.0, 4), "0");
    }
}
