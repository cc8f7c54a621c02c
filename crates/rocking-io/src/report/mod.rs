//! The report of an output folder: one self-contained HTML file (inline SVG figures, CSS and
//! JavaScript; no network request of any kind) with the animated pier, the summaries, the
//! comparisons, the models' inputs and derived constants, every run's inputs and command
//! line, and the program's version.
//!
//! The animation ([`animation`]) shows the middle PGA level of the first comparison, both
//! piers side by side on one clock, or else the first run. The caller writes the text.

pub mod animation;
pub mod tables;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::plot::Drawn;
use crate::results::{find_runs, read_json, ResultsError, Run};
use tables::esc;

/// The style sheet.
const CSS: &str = include_str!("report.css");
/// The animation's player.
const PLAYER: &str = include_str!("player.js");

/// What the report says about how it was made.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Meta {
    /// The command line that made the report.
    pub command_line: String,
}

/// The runs to animate: (label, folder).
fn animated(dir: &Path, drawn: &Drawn, compares: &[PathBuf]) -> Vec<(String, PathBuf)> {
    for c in compares {
        let mut levels: Vec<(f64, PathBuf)> = drawn
            .runs
            .keys()
            .filter(|r| r.file_name().is_some_and(|n| n == "rocking"))
            .filter_map(|r| {
                let level = r.parent()?;
                (level.parent()? == c.as_path() && drawn.runs.contains_key(&level.join("conventional")))
                    .then(|| Some((level.file_name()?.to_str()?.parse().ok()?, level.to_path_buf())))?
            })
            .collect();
        levels.sort_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((g, level)) = levels.get(levels.len() / 2) {
            return vec![
                (format!("rocking pier, PGA {g} g"), level.join("rocking")),
                (format!("conventional, PGA {g} g"), level.join("conventional")),
            ];
        }
    }
    drawn
        .runs
        .keys()
        .next()
        .map(|r| {
            let name = r.strip_prefix(dir).unwrap_or(r).display().to_string();
            let root = dir
                .file_name()
                .map_or("run".into(), |n| n.to_string_lossy().into_owned());
            vec![(if name.is_empty() { root } else { name }, r.clone())]
        })
        .unwrap_or_default()
}

/// The rocking pier's summary.json of every level of the comparison in `dir` whose
/// `table.json` is `table`, with its level \[g\]; a level whose summary cannot be read is
/// left out.
fn level_summaries(dir: &Path, table: &serde_json::Value) -> Vec<(f64, serde_json::Value)> {
    let levels = table.as_array().map(Vec::as_slice).unwrap_or_default();
    levels
        .iter()
        .filter_map(|l| {
            let level = l["pga_g"].as_f64()?;
            let path = dir.join(format!("{level}")).join("rocking").join("summary.json");
            Some((level, crate::results::read_summary(&path).ok()?))
        })
        .collect()
}

/// The animation's section.
fn animation_section(runs: &[(String, &Run)]) -> String {
    let data = animation::animation_json(runs);
    let t_end = data["t_end"].as_f64().unwrap_or(0.0);
    let json = data.to_string().replace("</", "<\\/");
    let slow = t_end < 15.0;
    let speeds = [0.1, 0.25, 0.5, 1.0, 2.0];
    let options: String = speeds
        .iter()
        .map(|s| {
            let sel = if (slow && *s == 0.25) || (!slow && *s == 1.0) {
                " selected"
            } else {
                ""
            };
            format!("<option value=\"{s}\"{sel}>{s}×</option>")
        })
        .collect();
    let names: Vec<String> = runs.iter().map(|(l, _)| esc(l)).collect();
    format!(
        "<section><h2>Animation</h2>\
<p>{} drawn from history.csv resampled at {} frames per simulated second. Rotation drawn ×{}, \
axial and frame deformation ×{}, ground displacement ×{} (integrated from the ground acceleration \
with a {} s moving average taken off, for drawing only). A hollow foot is lifted; a yellow flash marks an impact.</p>\
<div class=\"controls\"><button id=\"anim-play\" type=\"button\">Play</button>\
<input type=\"range\" id=\"anim-scrub\" min=\"0\" max=\"{t_end}\" step=\"0.01\" value=\"0\" aria-label=\"time\">\
<label>speed <select id=\"anim-speed\">{options}</select></label> <span id=\"anim-time\">0.000 s</span></div>\
<canvas id=\"anim-canvas\" width=\"800\" height=\"340\"></canvas>\
<canvas id=\"anim-plot\" width=\"800\" height=\"150\"></canvas>\
<script type=\"application/json\" id=\"anim-data\">{json}</script></section>\n",
        names.join(" and "),
        animation::FRAME_RATE,
        data["rotation"].as_f64().unwrap_or(1.0),
        data["deformation"].as_f64().unwrap_or(1.0),
        data["ground"].as_f64().unwrap_or(1.0),
        animation::HIGH_PASS_WINDOW,
    )
}

/// The most bytes of figures inlined whole; above it, the time histories of runs that are
/// not animated are linked instead.
const INLINE_BUDGET: usize = 3_000_000;

/// The figures, inline, each with its title and the paper's figure; `keep` are the files
/// always inlined.
fn figures_section(drawn: &Drawn, keep: &[String]) -> String {
    let total: usize = drawn.figures.iter().map(|(_, s)| s.len()).sum();
    let linked =
        |f: &crate::plot::Figure| total > INLINE_BUDGET && f.file.ends_with("history.svg") && !keep.contains(&f.file);
    let mut h = String::from("<section><h2>Figures</h2>\n");
    let others: Vec<String> = drawn
        .figures
        .iter()
        .filter(|(f, _)| linked(f))
        .map(|(f, _)| format!("<a href=\"figures/{0}\">{0}</a>", esc(&f.file)))
        .collect();
    if !others.is_empty() {
        let _ = writeln!(
            h,
            "<p>To keep this file small, the time histories of the runs that are not animated are in <code>figures/</code>: {}.</p>",
            others.join(", ")
        );
    }
    for (f, svg) in drawn.figures.iter().filter(|(f, _)| !linked(f)) {
        let paper = f
            .paper_figure
            .as_deref()
            .map(|p| format!(" ({})", esc(p)))
            .unwrap_or_default();
        let left_out = drawn
            .left_out
            .get(&f.file)
            .map(|n| format!(". {}", esc(n)))
            .unwrap_or_default();
        let _ = writeln!(
            h,
            "<figure>{}<figcaption>{}{paper}: <code>figures/{}</code>{left_out}</figcaption></figure>",
            svg.trim_start_matches(r#"<?xml version="1.0" encoding="UTF-8"?>"#),
            esc(&f.title),
            esc(&f.file)
        );
    }
    for f in &drawn.failures {
        let _ = writeln!(
            h,
            "<p class=\"fail\">{} not drawn: {}</p>",
            esc(&f.figure),
            esc(&f.error)
        );
    }
    h + "</section>\n"
}

/// The report of the folder `dir`, from its figures and runs as [`crate::plot::plot_folder`]
/// drew and read them.
pub fn build(dir: &Path, drawn: &Drawn, meta: &Meta) -> Result<String, ResultsError> {
    let found = find_runs(dir)?;
    let anim: Vec<(String, &Run)> = animated(dir, drawn, &found.compares)
        .into_iter()
        .filter_map(|(l, r)| drawn.runs.get(&r).map(|run| (l, run)))
        .collect();
    let title = format!("rocking: {}", dir.display());
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><style>{CSS}</style></head><body>\n\
<h1>{}</h1><p class=\"meta\">rocking {}, report made by <code>{}</code>; {} run(s), {} figure(s).</p>\n",
        esc(&title),
        esc(&title),
        env!("CARGO_PKG_VERSION"),
        esc(&meta.command_line),
        drawn.runs.len(),
        drawn.figures.len()
    );
    if !anim.is_empty() {
        h += &animation_section(&anim);
    }
    for c in &found.compares {
        let table = read_json(&c.join("table.json"))?;
        let vertical = tables::vertical_note(&level_summaries(c, &table)).unwrap_or_default();
        let _ = writeln!(
            h,
            "<section><h2>Comparison {} (Table II layout)</h2>{vertical}{}</section>",
            esc(&c.strip_prefix(dir).unwrap_or(c).display().to_string()),
            tables::comparison(&table)
        );
    }
    let keep: Vec<String> = anim
        .iter()
        .map(|(_, r)| crate::plot::prefix(dir, &r.dir) + "history.svg")
        .collect();
    h += &figures_section(drawn, &keep);
    let _ = writeln!(
        h,
        "<section><h2>Summaries</h2>{}</section>\n<section><h2>Models</h2>{}</section>\n<section><h2>Inputs</h2>{}</section>",
        tables::summaries(dir, &drawn.runs),
        tables::models(dir, &drawn.runs),
        tables::inputs(dir, &drawn.runs)
    );
    if !anim.is_empty() {
        let _ = writeln!(h, "<script>{PLAYER}</script>");
    }
    h += "</body></html>\n";
    Ok(h)
}
