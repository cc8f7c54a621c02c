//! The report's HTML tables: the runs' summaries, the comparisons (Table II), the models'
//! inputs and derived constants, every run's inputs and command line.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rocking::analysis::Outcome;
use serde_json::Value;

use crate::compare_table::{overturn_cell, rps_outcome};
use crate::results::Run;

/// `s` with `&`, `<`, `>`, `"` escaped for HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number of a JSON value with 4 significant digits, or `—`.
fn cell(v: &Value) -> String {
    if v.is_u64() || v.is_i64() {
        return v.to_string();
    }
    match v.as_f64() {
        Some(0.0) => "0".into(),
        Some(x) if x.abs() >= 1e-3 && x.abs() < 1e5 => {
            let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
            format!("{x:.digits$}")
        }
        Some(x) => format!("{x:.3e}"),
        None => match v {
            Value::String(s) => esc(s),
            Value::Bool(b) => b.to_string(),
            _ => "—".into(),
        },
    }
}

fn rel(root: &Path, dir: &Path) -> String {
    let r = dir.strip_prefix(root).unwrap_or(dir).display().to_string();
    if r.is_empty() {
        ".".into()
    } else {
        r
    }
}

/// A field of a summary.
type Field = fn(&Value) -> &Value;

/// How the run of `summary` ended, in the words of `rocking simulate`'s `outcome:` line
/// ([`Outcome::describe`]); the name as written when it is not one.
pub fn outcome_words(summary: &Value) -> String {
    let name = summary["outcome"].as_str().unwrap_or("");
    let t = summary["rest_time_s"].as_f64().or(summary["overturn_time_s"].as_f64());
    let end = summary["simulated_time_s"].as_f64().unwrap_or(f64::NAN);
    let excited = summary["excitation_end_s"].as_f64().is_some_and(|e| e > 0.0);
    Outcome::from_name(name, t).map_or_else(|| name.to_string(), |o| o.describe(end, excited))
}

/// The rocking pier's outcome in a comparison, in the words of `rocking compare`'s table.
fn compare_outcome(rocking: &Value) -> String {
    let t = rocking["overturn_time_s"].as_f64();
    rps_outcome(t.filter(|_| rocking["outcome"].as_str() == Some("overturned")))
}

/// One row per run: kind, outcome, events, peaks.
pub fn summaries(root: &Path, runs: &BTreeMap<PathBuf, Run>) -> String {
    let cols: [(&str, Field); 12] = [
        ("kind", |s| &s["kind"]),
        ("outcome", |s| &s["outcome"]),
        ("t end [s]", |s| &s["simulated_time_s"]),
        ("uplifts", |s| &s["uplifts"]),
        ("impacts", |s| &s["impacts"]),
        ("deck accel. [g]", |s| &s["peaks"]["deck_accel_g"]),
        ("deck displ. [m]", |s| &s["peaks"]["deck_disp_m"]),
        ("θ/θcr", |s| &s["peaks"]["theta_over_theta_cr"]),
        ("OM/OM_cr", |s| &s["peaks"]["om_over_om_cr"]),
        ("v_p/v_cr", |s| &s["peaks"]["v_over_v_cr"]),
        // The column forces as changes from the static force N0, as the console shows them.
        ("(N_max−N0)/P_cr", |s| &s["peaks"]["p_over_p_cr"]),
        ("(N0−N_min)/P_cr", |s| &s["peaks"]["tension_over_p_cr"]),
    ];
    let mut h = String::from("<table><tr><th>run</th>");
    for (name, _) in &cols {
        let _ = write!(h, "<th>{}</th>", esc(name));
    }
    h += "</tr>\n";
    for (dir, run) in runs {
        let _ = write!(h, "<tr><td>{}</td>", esc(&rel(root, dir)));
        for (name, f) in &cols {
            let text = if *name == "outcome" {
                esc(&outcome_words(&run.summary))
            } else {
                cell(f(&run.summary))
            };
            let _ = write!(h, "<td>{text}</td>");
        }
        h += "</tr>\n";
    }
    h + "</table>\n"
}

/// A comparison's `table.json` in the layout of the paper's Table II (at a level where the
/// rocking pier overturned, its column reads `overturned at T s`).
pub fn comparison(table: &Value) -> String {
    // (label, key, whether the conventional pier has it, key of its reduction); the column
    // forces as changes from the static force N0, as the console table shows them.
    let rows: [(&str, &str, bool, Option<&str>); 6] = [
        ("deck acceleration (g)", "deck_accel_g", true, Some("deck_accel")),
        ("v_p/v_cr", "v_over_v_cr", true, Some("v_over_v_cr")),
        ("OM/OM_cr", "om_over_om_cr", true, Some("om_over_om_cr")),
        ("θ/θcr", "theta_over_theta_cr", false, None),
        ("(N_max−N0)/P_cr", "p_over_p_cr", true, Some("p_over_p_cr")),
        ("(N0−N_min)/P_cr", "tension_over_p_cr", true, None),
    ];
    let levels = table.as_array().cloned().unwrap_or_default();
    let mut h = String::from("<table><tr><th></th>");
    for l in &levels {
        let _ = write!(h, "<th colspan=\"3\">PGA = {} g</th>", cell(&l["pga_g"]));
    }
    h += "</tr><tr><th></th>";
    for _ in &levels {
        h += "<th>Conv.</th><th>RPS</th><th>Red. %</th>";
    }
    h += "</tr>\n";
    for (label, key, has_conv, red) in rows {
        let _ = write!(h, "<tr><td>{}</td>", esc(label));
        for l in &levels {
            let conv = if has_conv {
                cell(&l["conventional"][key])
            } else {
                "—".into()
            };
            let r = red.map_or("—".into(), |k| cell(&l["reduction_percent"][k]));
            // An overturned pier's peaks are those of its collapse, as the console says.
            let rps = match l["rocking"]["overturn_time_s"].as_f64() {
                Some(t) => overturn_cell(t),
                None => cell(&l["rocking"][key]),
            };
            let _ = write!(h, "<td>{conv}</td><td>{rps}</td><td>{r}</td>");
        }
        h += "</tr>\n";
    }
    h += "<tr><td>RPS outcome</td>";
    for l in &levels {
        let _ = write!(h, "<td colspan=\"3\">{}</td>", esc(&compare_outcome(&l["rocking"])));
    }
    h + "</tr></table>\n"
}

/// A JSON object as a two-column table (nested objects inline as JSON).
fn object(v: &Value) -> String {
    let mut h = String::from("<table class=\"kv\">");
    if let Some(m) = v.as_object() {
        for (k, x) in m {
            let shown = match x {
                Value::Object(_) | Value::Array(_) => esc(&x.to_string()),
                _ => cell(x),
            };
            let _ = write!(h, "<tr><td>{}</td><td>{shown}</td></tr>", esc(k));
        }
    }
    h + "</table>"
}

/// Every distinct model: its inputs and its derived constants, and the runs that use it.
pub fn models(root: &Path, runs: &BTreeMap<PathBuf, Run>) -> String {
    let mut seen: Vec<(Value, Vec<String>)> = Vec::new();
    for (dir, run) in runs {
        let key = serde_json::json!({"model": run.summary["model"], "constants": run.summary["constants"]});
        match seen.iter_mut().find(|(k, _)| *k == key) {
            Some((_, names)) => names.push(rel(root, dir)),
            None => seen.push((key, vec![rel(root, dir)])),
        }
    }
    let mut h = String::new();
    for (i, (m, names)) in seen.iter().enumerate() {
        let _ = writeln!(
            h,
            "<details{}><summary>model {} (runs: {})</summary><div class=\"cols\"><div><h4>inputs (SI)</h4>{}</div><div><h4>derived constants (unit in the name)</h4>{}</div></div></details>",
            if i == 0 { " open" } else { "" },
            i + 1,
            esc(&names.join(", ")),
            object(&m["model"]),
            object(&m["constants"])
        );
    }
    h
}

/// Every run's analysis, excitation (its vertical motion beside it, when it has one) and
/// command line.
pub fn inputs(root: &Path, runs: &BTreeMap<PathBuf, Run>) -> String {
    let mut h = String::new();
    for (dir, run) in runs {
        let s = &run.summary;
        let analysis = serde_json::json!({
            "kind": s["kind"], "law": s["law"], "overturn_angle": s["overturn_angle"],
            "dt_s": s["dt_s"], "restitution": s["restitution"], "gravity_m_s2": s["gravity_m_s2"],
        });
        let mut excitation = s["excitation"].clone();
        let vertical = excitation.as_object_mut().and_then(|e| e.remove("vertical"));
        let vertical = match vertical {
            Some(v @ Value::Object(_)) => format!("<div><h4>vertical excitation</h4>{}</div>", object(&v)),
            _ => String::new(),
        };
        let _ = writeln!(
            h,
            "<details><summary>{}</summary><p>command line: <code>{}</code>; written by rocking {}</p><div class=\"cols\"><div><h4>analysis</h4>{}</div><div><h4>excitation</h4>{}</div>{vertical}</div></details>",
            esc(&rel(root, dir)),
            esc(s["command_line"].as_str().unwrap_or("(not recorded)")),
            esc(s["rocking_version"].as_str().unwrap_or("?")),
            object(&analysis),
            object(&excitation)
        );
    }
    h
}

/// The vertical ground motion of a comparison, from the rocking runs' summaries of its
/// levels (`summaries`: (level \[g\], summary.json)), as a sentence: what it is and its
/// PGA at each level; `None` when the comparison has none.
pub fn vertical_note(summaries: &[(f64, Value)]) -> Option<String> {
    let first = summaries
        .iter()
        .map(|(_, s)| &s["excitation"]["vertical"])
        .find(|v| v.is_object())?;
    let what = match first["type"].as_str() {
        Some("record") => {
            let scaled = if first["scale_with_horizontal"] == Value::Bool(true) {
                "scaled with the horizontal motion".to_string()
            } else {
                format!("×{}", cell(&first["scale"]))
            };
            format!(
                "the record <code>{}</code>, {scaled}",
                esc(first["file"].as_str().unwrap_or("?"))
            )
        }
        _ => format!(
            "a harmonic of {} g at {} Hz for {} s",
            cell(&first["amplitude_g"]),
            cell(&first["frequency_hz"]),
            cell(&first["duration_s"])
        ),
    };
    let at: Vec<String> = summaries
        .iter()
        .map(|(level, s)| {
            format!(
                "{} g at PGA {} g",
                cell(&s["excitation"]["vertical"]["pga_g"]),
                cell(&serde_json::json!(level))
            )
        })
        .collect();
    Some(format!(
        "<p>Both piers also under a vertical ground motion (positive upward): {what}; its PGA {}.</p>",
        at.join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// The sentence of a comparison with a vertical record scaled with the horizontal
    /// motion: the file and its PGA at each level, as the summaries give them; none
    /// without a vertical motion.
    #[test]
    fn a_comparison_with_a_vertical_motion_says_what_it_is_at_each_level() {
        let at = |level: f64, pga: f64| {
            let v = json!({"type": "record", "file": "up.csv", "scale_with_horizontal": true, "pga_g": pga});
            (level, json!({"excitation": {"type": "synthetic", "vertical": v}}))
        };
        let note = vertical_note(&[at(0.2, 0.1333), at(0.5, 0.3333)]).unwrap();
        assert_eq!(
            note,
            "<p>Both piers also under a vertical ground motion (positive upward): the record <code>up.csv</code>, \
             scaled with the horizontal motion; its PGA 0.1333 g at PGA 0.2000 g, 0.3333 g at PGA 0.5000 g.</p>"
        );
        let none = (0.2, json!({"excitation": {"type": "synthetic", "vertical": null}}));
        assert_eq!(vertical_note(&[none]), None);
    }
}
