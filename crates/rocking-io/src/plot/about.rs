//! What a spectrum or a fragility table was computed for, as its command wrote it beside
//! the table (`rocking-spectrum.json`, `overturning-spectrum.json`, `fragility.json`), in
//! words for the figure: the pulse or the record, α and p; the intensity measure and its
//! unit. A folder written before these files existed is drawn with the generic words.

use std::path::Path;

use serde_json::Value;

use crate::results::{read_json, ResultsError};

/// The JSON at `path`, `None` when there is no such file.
pub fn read(path: &Path) -> Result<Option<Value>, ResultsError> {
    if path.is_file() {
        read_json(path).map(Some)
    } else {
        Ok(None)
    }
}

/// The name of a pulse shape in words (`sine` is the one-sine pulse).
pub fn pulse_name(shape: &str) -> String {
    match shape {
        "sine" => "one-sine pulse".into(),
        "cosine" => "one-cosine pulse".into(),
        "ricker" => "Ricker pulse".into(),
        other => format!("{other} pulse"),
    }
}

/// A number as short as it reads (`0.3`, `2`, `0.2513`).
fn num(x: f64) -> String {
    let s = format!("{x:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The motion of `about`: `one-sine pulse 0.3 g, T = 0.5 s`, `record el.AT2 at PGA 0.5 g`.
fn motion(m: &Value) -> Option<String> {
    if let Some(p) = m.get("pulse") {
        let mut s = pulse_name(p["shape"].as_str()?);
        if let (Some(a), Some(t)) = (p["amplitude_g"].as_f64(), p["period_s"].as_f64()) {
            s += &format!(" {} g, T = {} s", num(a), num(t));
        }
        return Some(s);
    }
    let path = m["record"].as_str()?;
    let name = Path::new(path)
        .file_name()
        .map_or(path.into(), |n| n.to_string_lossy().into_owned());
    Some(match m["pga_g"].as_f64() {
        Some(g) => format!("record {name} at PGA {} g", num(g)),
        None => format!("record {name}"),
    })
}

/// The spectrum's parameters in words: the motion, α and, for one block, p
/// (`one-cosine pulse, α = 0.2 rad, p = 2 rad/s`); `None` without them.
pub fn spectrum_words(about: Option<&Value>) -> Option<String> {
    let a = about?;
    let mut parts: Vec<String> = motion(&a["motion"]).into_iter().collect();
    if let Some(alpha) = a["alpha_rad"].as_f64() {
        parts.push(format!("α = {} rad", num(alpha)));
    }
    if let Some(p) = a["p_rad_s"].as_f64() {
        parts.push(format!("p = {} rad/s", num(p)));
    }
    if let Some(m) = a["model"].as_str() {
        parts.push(format!("model {m} scaled"));
    }
    (!parts.is_empty()).then(|| parts.join(", "))
}

/// The units of the columns of a sweep's `results.csv`, by the end of their names.
const UNITS: [(&str, &str); 8] = [
    ("_m_s2", "m/s²"),
    ("_rad_s", "rad/s"),
    ("_m_s", "m/s"),
    ("_hz", "Hz"),
    ("_rad", "rad"),
    ("_mm", "mm"),
    ("_g", "g"),
    ("_s", "s"),
];

/// The axis label of an intensity measure named by its column in `results.csv`: its name
/// and unit (`pga_g` gives `PGA [g]`, `period_s` `period [s]`, `scale` `scale [-]`).
pub fn im_label(column: &str) -> String {
    let (name, unit) = UNITS
        .iter()
        .find_map(|(end, unit)| column.strip_suffix(end).filter(|n| !n.is_empty()).map(|n| (n, *unit)))
        .unwrap_or((column, "-"));
    let name = match name {
        "pga" | "pgv" | "pgd" | "sa" => name.to_uppercase(),
        "amplitude" => "pulse amplitude".into(),
        _ => name.replace('_', " "),
    };
    format!("{name} [{unit}]")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn an_intensity_measure_is_named_with_its_unit() {
        assert_eq!(im_label("pga_g"), "PGA [g]");
        assert_eq!(im_label("pgv_m_s"), "PGV [m/s]");
        assert_eq!(im_label("period_s"), "period [s]");
        assert_eq!(im_label("frequency_hz"), "frequency [Hz]");
        assert_eq!(im_label("amplitude_g"), "pulse amplitude [g]");
        assert_eq!(im_label("scale"), "scale [-]");
    }

    #[test]
    fn a_spectrum_is_worded_with_its_pulse_alpha_and_p() {
        let a = json!({"motion": {"pulse": {"shape": "cosine"}}, "alpha_rad": 0.2, "p_rad_s": 2.0});
        assert_eq!(
            spectrum_words(Some(&a)).unwrap(),
            "one-cosine pulse, α = 0.2 rad, p = 2 rad/s"
        );
        let a = json!({"motion": {"pulse": {"shape": "sine", "amplitude_g": 0.3, "period_s": 0.5}}, "alpha_rad": 0.2});
        assert_eq!(
            spectrum_words(Some(&a)).unwrap(),
            "one-sine pulse 0.3 g, T = 0.5 s, α = 0.2 rad"
        );
        assert_eq!(spectrum_words(None), None);
    }
}
