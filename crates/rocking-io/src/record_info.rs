//! The JSON of `rocking record-info --json`: what a ground-motion record holds and its
//! intensity measures (PGA in multiples of `g` and in m/s², PGV, PGD, Arias intensity,
//! D5-95), with the record's format, units, channels (and what says the channel read is
//! vertical) and title.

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
        "title": rec.title,
        "integration": "trapezoidal, from rest, no baseline correction",
    })
}
