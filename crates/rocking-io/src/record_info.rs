//! The JSON of `rocking record-info --json`: what a ground-motion record holds and its
//! intensity measures (PGA in multiples of `g` and in m/s², PGV, PGD, Arias intensity,
//! D5-95), with the record's format, units, channels (and what says the channel read is
//! vertical, or horizontal) and title; with `--spectrum`, its elastic response spectrum (the `spectrum`
//! object and `spectrum.csv`).

use rocking::excitation::response_spectrum::ResponseSpectrum;
use rocking::units::to_g;
use serde_json::{json, Value};

use crate::records::GroundRecord;

/// The description of `rec`, read from `file` (the name to show), with accelerations in g
/// taken as multiples of `g` \[m/s²\] (finite, > 0).
pub fn record_info_json(file: &str, rec: &GroundRecord, g: f64) -> Value {
    let im = rec.intensity();
    json!({
        "file": file,
        "npts": im.npts,
        "dt_s": im.dt,
        "duration_s": im.duration,
        "pga_g": to_g(im.pga, g),
        "g_m_s2": g,
        "pga_m_s2": im.pga,
        "pga_time_s": im.pga_time,
        "pgv_m_s": im.pgv,
        "pgd_m": im.pgd,
        "arias_m_s": im.arias,
        "d5_95_s": im.d5_95,
        "format": rec.format.name(),
        "units": rec.units.name(),
        "units_stated_in_file": rec.units_stated_in_file,
        "channel": rec.channel,
        "channels": rec.channels,
        "channel_labels": rec.channel_labels,
        "vertical": rec.vertical,
        "horizontal": rec.horizontal,
        "title": rec.title,
        "integration": "trapezoidal, from rest, no baseline correction",
    })
}

/// How the spectrum is computed, as the JSON and the CSV's readers are told.
pub const SPECTRUM_METHOD: &str = "exact for the record's linear interpolation (Nigam & Jennings 1969), from rest, over the record; peaks located between samples";

/// The `spectrum` object of `record-info --spectrum --json`: periods \[s\], PSA in multiples
/// of `g` \[m/s²\] (finite, > 0), PSV \[m/s\], Sd \[m\], the damping ratio \[-\].
pub fn spectrum_json(s: &ResponseSpectrum, g: f64) -> Value {
    json!({
        "periods_s": s.periods,
        "psa_g": s.psa.iter().map(|a| to_g(*a, g)).collect::<Vec<f64>>(),
        "psv_m_s": s.psv,
        "sd_m": s.sd,
        "damping": s.damping,
        "period_spacing": spacing(&s.periods),
        "method": SPECTRUM_METHOD,
    })
}

/// `log` when the periods (at least three) are log-spaced to 1e-9, `list` otherwise.
fn spacing(periods: &[f64]) -> &'static str {
    let log: Vec<f64> = periods.iter().map(|t| t.ln()).collect();
    let even = log.len() >= 3
        && log
            .windows(3)
            .all(|w| ((w[2] - w[1]) - (w[1] - w[0])).abs() <= 1e-9 * (w[1] - w[0]).abs());
    if even {
        "log"
    } else {
        "list"
    }
}

/// The header of `spectrum.csv`.
pub const SPECTRUM_CSV_HEADER: &str = "period_s,psa_g,psa_m_s2,psv_m_s,sd_m,damping";

/// `spectrum.csv`: one row a period, PSA in multiples of `g` \[m/s²\] and in m/s², PSV \[m/s\],
/// Sd \[m\] and the damping ratio \[-\] (the same on every row).
pub fn spectrum_csv(s: &ResponseSpectrum, g: f64) -> String {
    let mut out = String::from(SPECTRUM_CSV_HEADER);
    out.push('\n');
    for i in 0..s.periods.len() {
        out.push_str(&format!(
            "{},{},{},{},{},{}\n",
            s.periods[i],
            to_g(s.psa[i], g),
            s.psa[i],
            s.psv[i],
            s.sd[i],
            s.damping
        ));
    }
    out
}
