//! The time step of a run: `--dt`, else the model file's `dt`, else an automatic one
//! (`rocking::analysis::timestep`); a given one is refused when the integrator is unstable
//! with it or it cannot resolve the excitation. And `--check-convergence`'s report.

use crate::error::bad;
use anyhow::Result;
use rocking::analysis::convergence::{largest_change, PeakChange};
use rocking::analysis::fixed_twin;
use rocking::analysis::timestep::{at_dt, auto_dt, check, AutoStep, ExcitationScales};
use rocking::dynamics::System;
use rocking_io::model_file::GivenDt;
use serde_json::{json, Value};

/// A peak change above this is warned about by `--check-convergence` \[-\].
pub const CONVERGENCE_WARNING: f64 = 0.01;

/// Where the time step of a run comes from.
#[derive(Debug, Clone)]
pub enum Source {
    /// `--dt`.
    CommandLine,
    /// The model file's `analysis.dt` at `FILE:LINE`.
    File(String),
    /// Chosen from the model and the excitation.
    Auto(AutoStep),
}

/// The time step of a run and where it comes from.
#[derive(Debug, Clone)]
pub struct Step {
    /// dt \[s\].
    pub dt: f64,
    pub source: Source,
}

impl Step {
    /// `dt = 6.25e-4 s (auto: f2 = 55.3 Hz; ...)`.
    pub fn line(&self) -> String {
        let why = match &self.source {
            Source::CommandLine => "--dt".to_string(),
            Source::File(at) => format!("analysis.dt at {at}"),
            Source::Auto(a) => format!("auto: {}", a.reason()),
        };
        format!("dt = {} s ({why})", short(self.dt))
    }

    /// `{"dt_s", "source": "auto" | "--dt" | "model file", "reason"}` for summary.json.
    pub fn json(&self) -> Value {
        let (source, reason) = match &self.source {
            Source::CommandLine => ("--dt", "given with --dt".to_string()),
            Source::File(at) => ("model file", format!("analysis.dt at {at}")),
            Source::Auto(a) => ("auto", a.reason()),
        };
        json!({"dt_s": self.dt, "source": source, "reason": reason})
    }
}

/// dt as `6.25e-4` or `0.0025`.
pub fn short(x: f64) -> String {
    if (1e-3..1e3).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A time step given on the command line or in a model file, and how to name it.
#[derive(Debug, Clone)]
pub struct Given {
    /// The step and where it comes from.
    pub step: Step,
    /// `--dt 0.001` or `FILE:LINE: analysis.dt = 0.001`, for messages about it.
    pub what: String,
}

/// `--dt` (`cli_dt`), else the file's (`file`), if either is given.
pub fn given(cli_dt: Option<f64>, file: Option<&GivenDt>) -> Option<Given> {
    let (dt, source, what) = match (cli_dt, file) {
        (Some(dt), _) => (dt, Source::CommandLine, format!("--dt {dt}")),
        (None, Some(g)) => (
            g.value,
            Source::File(g.location.clone()),
            format!("{}: analysis.dt = {}", g.location, g.raw),
        ),
        (None, None) => return None,
    };
    Some(Given {
        step: Step { dt, source },
        what,
    })
}

/// Refuses a given step that is unstable for `sys` or cannot resolve the excitation: bad
/// input naming where it is given.
pub fn check_given(sys: &System, scales: &ExcitationScales, g: &Given) -> Result<()> {
    check(sys, scales, g.step.dt)
        .map_err(|refusal| bad(format!("{}: {refusal} (leave dt out for an automatic step)", g.what)))
}

/// The warning for a given step coarser than the motion's sample interval, if it is.
pub fn skips_samples(scales: &ExcitationScales, g: &Given) -> Option<String> {
    scales
        .sample_interval
        .filter(|d| g.step.dt > *d * (1.0 + 1e-9))
        .map(|d| {
            format!(
                "warning: {} is coarser than the motion's sample interval {} s: samples between grid points are skipped",
                g.what,
                short(d)
            )
        })
}

/// `sys` at the automatic step for `scales`.
pub fn automatic(sys: &System, scales: &ExcitationScales) -> Result<(System, Step)> {
    let auto = auto_dt(sys, scales);
    let sys = at_dt(sys, auto.dt)?;
    Ok((
        sys,
        Step {
            dt: auto.dt,
            source: Source::Auto(auto),
        },
    ))
}

/// The system at its time step: `--dt` (`cli_dt`, already in `sys`), else the file's
/// (`file`, already in `sys`), else automatic for `scales`. A given step that is unstable
/// or cannot resolve the excitation is bad input naming `--dt` or the file's line.
pub fn resolve(
    sys: &System,
    scales: &ExcitationScales,
    cli_dt: Option<f64>,
    file: Option<&GivenDt>,
) -> Result<(System, Step)> {
    let Some(g) = given(cli_dt, file) else {
        return automatic(sys, scales);
    };
    check_given(sys, scales, &g)?;
    if let Some(w) = skips_samples(scales, &g) {
        eprintln!("{w}");
    }
    Ok((sys.clone(), g.step))
}

/// [`resolve`] for the rocking pier `sys` of a comparison and its fixed-base twin: the step
/// of the faster of the two (the flexible pier's modes include the fixed-base pier's; the
/// rigid pier's do not), a given one checked for both.
pub fn resolve_twins(
    sys: &System,
    scales: &ExcitationScales,
    cli_dt: Option<f64>,
    file: Option<&GivenDt>,
) -> Result<(System, Step)> {
    let (_, fixed) = resolve(&fixed_twin(sys)?, scales, cli_dt, file)?;
    let (sys, step) = resolve(sys, scales, cli_dt, file)?;
    if fixed.dt < step.dt {
        Ok((at_dt(&sys, fixed.dt)?, fixed))
    } else {
        Ok((sys, step))
    }
}

/// Prints `changes` between dt and dt/2 under `title` on stdout, and a warning on stderr
/// when one exceeds [`CONVERGENCE_WARNING`] or the `outcomes` (at dt, at dt/2) differ.
/// Returns the largest change.
pub fn print_convergence(title: &str, dt: f64, changes: &[PeakChange], outcomes: [&str; 2]) -> f64 {
    println!(
        "convergence, {title}: peaks at dt = {} s and dt/2 = {} s, relative change",
        short(dt),
        short(dt / 2.0)
    );
    if outcomes[0] != outcomes[1] {
        eprintln!(
            "warning: {title}: the outcome is {} at dt and {} at dt/2",
            outcomes[0], outcomes[1]
        );
    }
    // Peaks that are 0 in both runs (θ of a fixed-base pier) say nothing.
    for c in changes.iter().filter(|c| c.coarse != 0.0 || c.fine != 0.0) {
        println!(
            "  {:<24} {:>12.6} {:>12.6} {:>9.3} %",
            c.label,
            c.coarse,
            c.fine,
            100.0 * c.relative
        );
    }
    let worst = largest_change(changes);
    if worst > CONVERGENCE_WARNING {
        let w = changes
            .iter()
            .max_by(|a, b| a.relative.total_cmp(&b.relative))
            .map_or("", |c| c.label);
        eprintln!(
            "warning: {title}: {w} changes by {:.2} % when dt is halved (more than {} %); use a smaller --dt and check again",
            100.0 * worst,
            100.0 * CONVERGENCE_WARNING
        );
    }
    worst
}
