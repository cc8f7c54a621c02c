//! `rocking simulate`: one analysis, its history, events and summary.

pub use super::excitation::{excitation, Excitation};
use crate::args::SimulateArgs;
use crate::budget::{self, Estimate};
use crate::error::bad;
use crate::history::HistoryPlan;
use crate::progress::{self, Ticked};
use crate::timestep::{self, Step};
use crate::{model_source, outdir, show};
use anyhow::{Context, Result};
use indicatif::ProgressBar;
use rocking::analysis::convergence::peak_changes;
use rocking::analysis::observer::WithReactions;
use rocking::analysis::timestep::at_dt;
use rocking::analysis::{simulate, NoHistory, Observer, Peaks, Summary};
use rocking::dynamics::System;
use rocking::model::{Kind, Structure};
use rocking_io::output::summary_json;
use serde_json::json;
use std::io::Write;
use std::path::Path;

/// Warns on stderr when dt is coarse for the fastest mode the kind excites under an
/// excitation of `scales` (ω·dt > 0.5; a vertical motion excites the fixed-base pier's f2).
pub fn warn_if_coarse(sys: &System, scales: &rocking::analysis::timestep::ExcitationScales) {
    let dt = sys.analysis().dt;
    let w = rocking::analysis::timestep::fastest_mode_under(sys, scales).omega;
    if w * dt > 0.5 {
        let suggest = 0.5 / w;
        let mag = 10f64.powf(suggest.log10().floor());
        let nice = (suggest / mag * 10.0).floor() / 10.0 * mag;
        eprintln!(
            "warning: dt = {} s is coarse for the fastest mode of the {} model ({:.1} Hz, ω·dt = {:.2} > 0.5); use --dt {nice:.2e} or less to resolve it",
            show::num(dt),
            sys.analysis().kind.name(),
            w / std::f64::consts::TAU,
            w * dt
        );
    }
}

/// Warns on stderr, once, when the restitution rule gives γ ≤ 0, so that every impact ends
/// the rocking (docs/model.md#restitution-nonpositive).
pub fn warn_if_impact_ends_rocking(sys: &System, name: &str) {
    if sys.impact_ends_rocking() {
        eprintln!(
            "warning: {name}: the restitution rule gives γ = {:.6} <= 0 for this structure: every impact ends the rocking \
             (θ̇⁺ = 0: a flexible frame sticks at rest, a rigid one comes to rest)",
            sys.restitution()
        );
    }
}

/// Runs `sys` with `obs`, with a progress bar when one is given.
pub fn simulate_with<O: Observer>(
    sys: &System,
    ex: &Excitation,
    duration: f64,
    obs: O,
    bar: Option<ProgressBar>,
) -> Result<(Summary, O)> {
    match bar {
        None => {
            let mut o = obs;
            let s = simulate(sys, &*ex.ground, ex.initial, duration, &mut o)?;
            Ok((s, o))
        }
        Some(b) => {
            let mut t = Ticked::new(obs, b.clone(), sys.analysis().dt);
            let s = simulate(sys, &*ex.ground, ex.initial, duration, &mut t);
            b.finish_and_clear();
            Ok((s?, t.inner))
        }
    }
}

/// What a run writes, and whether it shows a bar.
pub struct Plan<'a> {
    pub out: Option<&'a Path>,
    /// The time step and why, for summary.json.
    pub step: &'a Step,
    pub history: HistoryPlan,
    pub bar: Option<ProgressBar>,
}

/// Runs `sys` and, with an output folder, writes history.csv, events.csv and summary.json
/// there. The files appear complete or not at all: in an open [`outdir::Replacement`] of
/// the folder, when it is finished.
pub fn run_and_write(sys: &System, ex: &Excitation, duration: f64, plan: Plan) -> Result<Summary> {
    let Some(dir) = plan.out else {
        // The summary of a run with its files: the support's reactions too.
        return Ok(simulate_with(sys, ex, duration, WithReactions(NoHistory), plan.bar)?.0);
    };
    let (hist, events, summary_path) = (
        dir.join("history.csv"),
        dir.join("events.csv"),
        dir.join("summary.json"),
    );
    let result = (|| -> Result<Summary> {
        let obs = plan.history.observer(
            outdir::create_partial(&hist)?,
            outdir::create_partial(&events)?,
            sys.gravity(),
        );
        let (summary, obs) = simulate_with(sys, ex, duration, obs, plan.bar)?;
        let (h, e) = obs.finish().finish().context("cannot write the history")?;
        outdir::close(h)?;
        outdir::close(e)?;
        let mut value = summary_json(&summary, sys);
        value["excitation"] = ex.details.clone();
        value["time_step"] = plan.step.json();
        value["history"] = json!({"every": plan.history.every,
            "columns": plan.history.columns.iter().map(|c| c.name()).collect::<Vec<_>>()});
        value["command_line"] = json!(crate::commands::command_line());
        let json = serde_json::to_string_pretty(&value)?;
        outdir::write_atomically(&summary_path, |w| writeln!(w, "{json}"))?;
        outdir::commit(&hist)?;
        outdir::commit(&events)?;
        Ok(summary)
    })();
    if result.is_err() {
        outdir::discard(&hist);
        outdir::discard(&events);
    }
    result
}

/// Runs one analysis of the model under the excitation and prints its peaks; with `--out`
/// writes history.csv, events.csv and summary.json (and the figures with `--plot`).
pub fn run(a: &SimulateArgs) -> Result<()> {
    let (mut m, name) = model_source::load(&a.model)?;
    model_source::apply(&mut m, &a.analysis)?;
    let sys = System::new(&m.structure, &m.analysis).with_context(|| format!("model {name}"))?;
    let ex = excitation(a, &sys)?;
    let (sys, step) = timestep::resolve(&sys, &ex.scales, a.analysis.dt, m.dt.as_ref())?;
    eprintln!("{}", step.line());
    let duration = a.duration.unwrap_or(ex.default_duration);
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(bad(format!("--duration {duration}: expected a finite number >= 0 [s]")));
    }
    let history = a.history.plan()?;
    if a.out.is_none() {
        for (given, name) in [
            (a.history.history_every.is_some(), "--history-every"),
            (a.history.history_columns.is_some(), "--history-columns"),
        ] {
            if given {
                return Err(bad(format!("{name} applies to the history written with --out DIR")));
            }
        }
    }
    let row_bytes = if a.out.is_some() { history.row_bytes() } else { 0.0 };
    let estimate = Estimate::new(1, duration, sys.analysis().dt, row_bytes, history.every);
    budget::check(&estimate, &a.budget, "this run")?;
    warn_if_coarse(&sys, &ex.scales);
    warn_if_impact_ends_rocking(&sys, &name);
    // The run replaces an earlier one in the folder only once complete.
    let replacement = a.out.as_deref().map(outdir::Replacement::begin).transpose()?;
    let plan = Plan {
        out: a.out.as_deref(),
        step: &step,
        history,
        bar: progress::bar(estimate.steps),
    };
    let summary = run_and_write(&sys, &ex, duration, plan)?;
    // The folder's lock kept until the figures are drawn.
    let _lock = replacement.map(outdir::Replacement::finish).transpose()?;
    // The figures before anything is printed, as printing may meet a closed pipe; their
    // line after the run's summary.
    let drawn = match (&a.out, a.plot) {
        (Some(dir), true) => Some(crate::commands::plot::draw_and_write(dir)?),
        _ => None,
    };
    print_summary(&name, &sys, &ex.description, &summary);
    warn_capacity(&sys, &summary.peaks, "the pier");
    if a.check_convergence {
        let half = at_dt(&sys, step.dt / 2.0)?;
        let fine = simulate(&half, &*ex.ground, ex.initial, duration, &mut NoHistory)?;
        let title = format!("{name}, kind {}", sys.analysis().kind.name());
        let changes = peak_changes(&summary.peaks, &fine.peaks);
        let outcomes = [summary.outcome.name(), fine.outcome.name()];
        timestep::print_convergence(&title, step.dt, &changes, outcomes);
    }
    if let Some(dir) = &a.out {
        println!("wrote {}/{{history.csv, events.csv, summary.json}}", outdir::shown(dir));
        if let Some(d) = &drawn {
            crate::commands::plot::say_drawn(dir, d)?;
        }
    }
    Ok(())
}

/// Warns when the largest column force exceeds the column's capacity P_cr.
pub fn warn_capacity(sys: &System, p: &Peaks, who: &str) {
    let Structure::AFrame(f) = sys.structure() else {
        return;
    };
    if let (Some(cap), Some(n)) = (f.column_capacity, p.axial_force_max_n) {
        if n > cap {
            eprintln!(
                "warning: {who}'s largest column force, {:.1} kN, exceeds the column capacity P_cr = {:.1} kN ({:.2} P_cr): the column would fail, which the model does not follow",
                n / 1e3,
                cap / 1e3,
                n / cap
            );
        }
    }
}

fn print_summary(name: &str, sys: &System, excitation: &str, s: &Summary) {
    let an = sys.analysis();
    // A fixed-base pier never impacts: no γ to show.
    let gamma = if an.kind == Kind::Fixed {
        String::new()
    } else if s.impact_ends_rocking {
        format!(
            ", restitution γ = {:.6} (<= 0: an impact ends the rocking)",
            s.restitution
        )
    } else {
        format!(", restitution γ = {:.6}", s.restitution)
    };
    println!(
        "{name}: kind {}, law {}, dt {} s{gamma}",
        an.kind.name(),
        an.law.name(),
        show::num(an.dt),
    );
    println!("excitation: {excitation}; simulated {:.4} s", s.simulated_time_s);
    println!(
        "outcome: {}",
        s.outcome.describe(s.simulated_time_s, s.excitation_end_s > 0.0)
    );
    if an.kind != Kind::Fixed {
        println!(
            "uplifts {}, impacts {}, rocking {:.1} % of the time",
            s.uplifts,
            s.impacts,
            100.0 * s.rocking_time_fraction
        );
    }
    let p = &s.peaks;
    println!("peak deck acceleration  {:>12.5} g", p.deck_accel_g);
    println!("peak deck displacement  {:>12.5} mm", 1e3 * p.deck_disp_m);
    if an.kind != Kind::Fixed {
        println!(
            "peak θ/θcr              {:>12.5}   (θ = {:.6} rad)",
            p.theta_over_theta_cr, p.theta_rad
        );
        println!("peak θ̇                  {:>12.5} rad/s", p.theta_dot_rad_s);
    }
    println!("peak OM/OM_cr           {:>12.5}", p.om_over_om_cr);
    if let (Some(f), Some(t)) = (p.friction_demand, p.friction_demand_t_s) {
        println!(
            "peak friction |H|/V     {:>12.5}   at t = {} s (whole support)",
            f,
            crate::show::num(t)
        );
    }
    if let Some(f) = p.foot_friction_demand {
        println!("peak foot friction      {:>12.5}   (most demanding foot)", f);
    }
    if let (Some(jh), Some(jv)) = (p.impulse_h_n_s, p.impulse_v_n_s) {
        println!(
            "largest impact impulse  {:>12.5} N·s vertical, {:.5} N·s horizontal",
            jv, jh
        );
    }
    if let Some(v) = p.v_over_v_cr {
        println!("peak v_p/v_cr           {:>12.5}", v);
    }
    if let Some(n) = p.axial_force_max_n {
        println!("peak column force       {:>12.5} kN", n / 1e3);
    }
    if let (Some(pp), Some(t)) = (p.p_over_p_cr, p.tension_over_p_cr) {
        // Changes from the static column force N0, not totals.
        println!("(N_max − N0)/P_cr       {:>12.5}", pp);
        println!("(N0 − N_min)/P_cr       {:>12.5}   (tension: the drop from N0)", t);
    }
    if let Some(t) = s.lift_off_first_s {
        eprintln!(
            "warning: at t = {} s the support would have had to pull (lift-off: the ground's vertical reaction \
             or the supporting column's force below 0); the model keeps the contact, so the response after it \
             is not that of a structure in flight",
            crate::show::num(t)
        );
    }
}
