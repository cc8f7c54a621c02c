//! Writers of results: the history and event CSV files, streamed as a run goes; the
//! summary as JSON; the derived constants of a structure as JSON or as a table (in
//! `output/constants.rs`, re-exported here).
//!
//! Numbers are written with the shortest digits that read back to the same `f64` bit for
//! bit (the `zmij` crate; exponent form for very small and very large magnitudes). Accelerations are written in multiples of the
//! model's g; everything else is SI.

use std::io::{self, Write};

use rocking::analysis::{EventRecord, Observer, Outcome, Peaks, Summary};
use rocking::dynamics::{Sample, System};
use rocking::model::restitution::ENDS_ROCKING_NOTE;
use rocking::model::Structure;
use rocking::units::to_g;

mod constants;

pub use constants::{constants, constants_json, constants_table, restitution_note, six_digits, Constant};

use crate::history_columns::{Column, Field, ALL};
use serde_json::{json, Value};

/// The header of `history.csv`.
pub const HISTORY_HEADER: &str = "t_s,ground_accel_g,ground_accel_v_g,phase,theta_rad,theta_dot_rad_s,\
    u1_m,u2_m,v_m,deck_disp_m,deck_accel_g,\
    axial_force_left_n,axial_force_right_n,overturning_moment_n_m,\
    reaction_h_n,reaction_v_n,friction_demand,foot_friction_demand";

/// The version of the layout of `summary.json` (its key `format_version`); readers refuse
/// another. Bumped whenever a key changes meaning.
pub const SUMMARY_FORMAT_VERSION: u64 = 1;

/// The header of `events.csv`.
pub const EVENTS_HEADER: &str =
    "t_s,event,theta_dot_before_rad_s,theta_dot_after_rad_s,outcome,impulse_h_n_s,impulse_v_n_s";

/// The header of `events.csv` before the impulses were written, still read.
pub const EVENTS_HEADER_WITHOUT_IMPULSES: &str = "t_s,event,theta_dot_before_rad_s,theta_dot_after_rad_s,outcome";

/// A CSV sink that keeps the first I/O error and writes nothing after it.
#[derive(Debug)]
struct Sink<W: Write> {
    out: W,
    error: Option<io::Error>,
    line: String,
}

impl<W: Write> Sink<W> {
    fn new(out: W, header: &str) -> Self {
        let mut s = Sink {
            out,
            error: None,
            line: String::with_capacity(256),
        };
        s.line.push_str(header);
        s.emit();
        s
    }

    /// Writes the buffered line and a newline.
    fn emit(&mut self) {
        self.line.push('\n');
        if self.error.is_none() {
            if let Err(e) = self.out.write_all(self.line.as_bytes()) {
                self.error = Some(e);
            }
        }
        self.line.clear();
    }

    fn finish(mut self) -> io::Result<W> {
        if let Some(e) = self.error {
            return Err(e);
        }
        self.out.flush()?;
        Ok(self.out)
    }
}

/// The peaks of a run as the JSON object of `summary.json`'s `peaks` (null where a peak is
/// not defined).
pub fn peaks_json(p: &Peaks) -> Value {
    json!({
        "deck_accel_g": p.deck_accel_g,
        "deck_disp_m": p.deck_disp_m,
        "theta_rad": p.theta_rad,
        "theta_over_theta_cr": p.theta_over_theta_cr,
        "theta_dot_rad_s": p.theta_dot_rad_s,
        "v_over_v_cr": p.v_over_v_cr,
        "v_elongation_over_v_cr": p.v_elongation_over_v_cr,
        "v_shortening_over_v_cr": p.v_shortening_over_v_cr,
        "om_over_om_cr": p.om_over_om_cr,
        "axial_force_max_n": p.axial_force_max_n,
        "p_over_p_cr": p.p_over_p_cr,
        "tension_over_p_cr": p.tension_over_p_cr,
        "friction_demand": p.friction_demand,
        "friction_demand_t_s": p.friction_demand_t_s,
        "foot_friction_demand": p.foot_friction_demand,
        "impulse_h_n_s": p.impulse_h_n_s,
        "impulse_v_n_s": p.impulse_v_n_s,
    })
}

/// Shortest round-trip digits (the Żmij algorithm of the `zmij` crate: reading the field
/// back gives the same `f64` bit for bit); exponent form (`-9.66e-8`) for small and large
/// magnitudes, as the crate chooses. A non-finite value is written `NaN`, `inf` or `-inf`.
pub(crate) fn push_f64(line: &mut String, x: f64) {
    let mut buf = zmij::Buffer::new();
    line.push_str(buf.format(x));
}

/// Streams `history.csv`, one row per [`Sample`], to any `W: Write` in constant memory.
///
/// Columns ([`HISTORY_HEADER`]): time \[s\], ground acceleration \[g\], vertical ground
/// acceleration a_v/g \[g\] (positive upward, 0 without a vertical motion), phase
/// ([`rocking::dynamics::Phase::name`]), θ \[rad\], θ̇ \[rad/s\], u1 \[m\], u2 \[m\], v \[m\], deck
/// displacement (= u1) \[m\], deck absolute acceleration \[g\], foot-end forces of the left
/// and right columns (compression positive) \[N\], base overturning moment \[N·m\], the
/// ground's total reaction H (towards +x) and V (upward) \[N\], and the friction demands of
/// the whole support |H|/V and of the most demanding foot \[-\] (docs/model.md#reactions).
/// Fields that are `None` are empty. Wrap a file in a `BufWriter`: each row is one `write_all`.
#[derive(Debug)]
pub struct HistoryCsv<W: Write> {
    sink: Sink<W>,
    gravity: f64,
    columns: Vec<Column>,
    /// Whether `columns` is every column in the order of the full header.
    all_columns: bool,
}

impl<W: Write> HistoryCsv<W> {
    /// Writes the header to `out`. Accelerations are divided by `gravity`, the model's g
    /// \[m/s²\] ([`System::gravity`]), finite and > 0.
    pub fn new(out: W, gravity: f64) -> Self {
        Self::with_columns(out, gravity, ALL.to_vec())
    }

    /// As [`HistoryCsv::new`], writing only `columns`, in that order (at least one).
    pub fn with_columns(out: W, gravity: f64, columns: Vec<Column>) -> Self {
        let header: Vec<&str> = columns.iter().map(|c| c.name()).collect();
        HistoryCsv {
            sink: Sink::new(out, &header.join(",")),
            gravity,
            all_columns: columns[..] == ALL[..],
            columns,
        }
    }

    /// Writes one row.
    pub fn write_sample(&mut self, s: &Sample) {
        if self.all_columns {
            self.write_all_columns(s);
            return;
        }
        let l = &mut self.sink.line;
        for (i, c) in self.columns.iter().enumerate() {
            if i > 0 {
                l.push(',');
            }
            match c.field(s, self.gravity) {
                Field::Number(x) => push_f64(l, x),
                Field::Missing => {}
                Field::Text(t) => l.push_str(t),
            }
        }
        self.sink.emit();
    }

    /// Every column, in straight-line code (about 10 % fewer instructions a row than the
    /// loop over the columns).
    fn write_all_columns(&mut self, s: &Sample) {
        let g = self.gravity;
        let l = &mut self.sink.line;
        let opt = |l: &mut String, x: Option<f64>| {
            if let Some(x) = x {
                push_f64(l, x);
            }
        };
        push_f64(l, s.t);
        l.push(',');
        push_f64(l, to_g(s.ground_accel, g));
        l.push(',');
        push_f64(l, to_g(s.ground_accel_v, g));
        l.push(',');
        l.push_str(s.phase.name());
        for x in [s.theta, s.theta_dot, s.u1, s.u2] {
            l.push(',');
            push_f64(l, x);
        }
        l.push(',');
        opt(l, s.v);
        l.push(',');
        push_f64(l, s.u1);
        l.push(',');
        push_f64(l, to_g(s.deck_accel, g));
        l.push(',');
        opt(l, s.axial_force_left);
        l.push(',');
        opt(l, s.axial_force_right);
        l.push(',');
        push_f64(l, s.overturning_moment);
        let r = s.reaction;
        for x in [
            r.map(|r| r.h),
            r.map(|r| r.v),
            r.and_then(|r| r.friction_demand()),
            r.and_then(|r| r.foot_friction_demand()),
        ] {
            l.push(',');
            opt(l, x);
        }
        self.sink.emit();
    }

    /// Flushes and returns the writer, or the first I/O error met.
    pub fn finish(self) -> io::Result<W> {
        self.sink.finish()
    }
}

impl<W: Write> Observer for HistoryCsv<W> {
    fn sample(&mut self, sample: &Sample) {
        self.write_sample(sample);
    }
    fn wants_reactions(&self) -> bool {
        true
    }
}

/// Streams `events.csv`, one row per [`EventRecord`], to any `W: Write`.
///
/// Columns ([`EVENTS_HEADER`]): time \[s\], event ([`rocking::dynamics::EventKind::name`]),
/// θ̇ just before and just after \[rad/s\], the phase entered
/// ([`rocking::dynamics::Phase::name`]), and at an impact the support's impulses J_h
/// (towards +x) and J_v (upward) \[N·s\], the jump of the structure's momentum
/// (docs/model.md#reactions); empty for the other events.
#[derive(Debug)]
pub struct EventsCsv<W: Write> {
    sink: Sink<W>,
}

impl<W: Write> EventsCsv<W> {
    /// Writes the header to `out`.
    pub fn new(out: W) -> Self {
        EventsCsv {
            sink: Sink::new(out, EVENTS_HEADER),
        }
    }

    /// Writes one row.
    pub fn write_event(&mut self, e: &EventRecord) {
        let l = &mut self.sink.line;
        push_f64(l, e.t);
        l.push(',');
        l.push_str(e.kind.name());
        l.push(',');
        push_f64(l, e.theta_dot_before);
        l.push(',');
        push_f64(l, e.theta_dot_after);
        l.push(',');
        l.push_str(e.outcome.name());
        l.push(',');
        match (e.kind, e.impulse_h, e.impulse_v) {
            (rocking::dynamics::EventKind::Impact, Some(jh), Some(jv)) => {
                push_f64(l, jh);
                l.push(',');
                push_f64(l, jv);
            }
            _ => l.push(','),
        }
        self.sink.emit();
    }

    /// Flushes and returns the writer, or the first I/O error met.
    pub fn finish(self) -> io::Result<W> {
        self.sink.finish()
    }
}

impl<W: Write> Observer for EventsCsv<W> {
    fn event(&mut self, event: &EventRecord) {
        self.write_event(event);
    }
}

/// One observer that writes `history.csv` to `H` and `events.csv` to `E` at once.
///
/// Pass `std::io::sink()` for a file that is not wanted.
#[derive(Debug)]
pub struct CsvObserver<H: Write, E: Write> {
    /// Receives every history row (`history.csv`).
    pub history: HistoryCsv<H>,
    /// Receives every event (`events.csv`).
    pub events: EventsCsv<E>,
}

impl<H: Write, E: Write> CsvObserver<H, E> {
    /// Writes both headers; accelerations are divided by `gravity` g \[m/s²\], finite, > 0.
    pub fn new(history: H, events: E, gravity: f64) -> Self {
        CsvObserver {
            history: HistoryCsv::new(history, gravity),
            events: EventsCsv::new(events),
        }
    }

    /// As [`CsvObserver::new`], the history with only `columns`.
    pub fn with_columns(history: H, events: E, gravity: f64, columns: Vec<Column>) -> Self {
        CsvObserver {
            history: HistoryCsv::with_columns(history, gravity, columns),
            events: EventsCsv::new(events),
        }
    }

    /// Flushes both and returns the writers (history, events), or the first I/O error of
    /// the history writer, then of the events writer.
    pub fn finish(self) -> io::Result<(H, E)> {
        let h = self.history.finish();
        let e = self.events.finish();
        Ok((h?, e?))
    }
}

impl<H: Write, E: Write> Observer for CsvObserver<H, E> {
    fn sample(&mut self, sample: &Sample) {
        self.history.write_sample(sample);
    }
    fn event(&mut self, event: &EventRecord) {
        self.events.write_event(event);
    }
    fn wants_reactions(&self) -> bool {
        true
    }
}

/// The summary of a run of `sys` as JSON (`summary.json`).
///
/// Keys: `outcome` ([`Outcome::name`]), `overturn_time_s` \[s\] (null if it did not overturn),
/// `rest_time_s` \[s\] (null unless at rest), `impacts`, `uplifts`, `peaks` (every field of
/// [`rocking::analysis::Peaks`] under its own name, null where `None`),
/// `rocking_time_fraction` \[-\], `lift_off_first_s` \[s\] (the first time the support would
/// have had to pull, docs/model.md#lift-off; null if never), `restitution` \[-\] (the rule's
/// value), `impact_ends_rocking` (γ ≤ 0: every impact ended the rocking,
/// docs/model.md#restitution-nonpositive) with `restitution_note` (its sentence, or null),
/// `simulated_time_s` \[s\], `excitation_end_s` \[s\], `structure` (`a-frame` or `block`),
/// `kind`, `law`, `overturn_angle` (their names), `overturn_angle_rad` \[rad\],
/// `theta_cr_rad` \[rad\], `alpha_rad` \[rad\], `alpha_passed_first_s` \[s\] (the first time |θ|
/// passed α, null if never), `alpha_came_back` (whether |θ| came back below α after it),
/// `max_theta_over_alpha` \[-\], `gravity_m_s2` \[m/s²\], `dt_s` \[s\], and `stats` {`steps`,
/// `rhs_evaluations`, `events_located`}; `format_version` ([`SUMMARY_FORMAT_VERSION`]),
/// `rocking_version` (the program's), `model` ([`model_json`]) and `constants`
/// ([`constants_json`]). Non-finite numbers are written as null.
pub fn summary_json(summary: &Summary, sys: &System) -> Value {
    let a = sys.analysis();
    let rest = match summary.outcome {
        Outcome::AtRest { t } => Some(t),
        _ => None,
    };
    let structure = match sys.structure() {
        Structure::AFrame(_) => "a-frame",
        Structure::Block(_) => "block",
    };
    json!({
        "outcome": summary.outcome.name(),
        "overturn_time_s": summary.outcome.overturn_time(),
        "rest_time_s": rest,
        "impacts": summary.impacts,
        "uplifts": summary.uplifts,
        "peaks": peaks_json(&summary.peaks),
        "rocking_time_fraction": summary.rocking_time_fraction,
        "lift_off_first_s": summary.lift_off_first_s,
        "restitution": summary.restitution,
        "impact_ends_rocking": summary.impact_ends_rocking,
        "restitution_note": summary.impact_ends_rocking.then_some(ENDS_ROCKING_NOTE),
        "simulated_time_s": summary.simulated_time_s,
        "excitation_end_s": summary.excitation_end_s,
        "structure": structure,
        "kind": a.kind.name(),
        "law": a.law.name(),
        "overturn_angle": a.overturn_angle.name(),
        "overturn_angle_rad": sys.overturn_angle(),
        "theta_cr_rad": sys.theta_cr(),
        "alpha_rad": sys.alpha(),
        "alpha_passed_first_s": summary.alpha.first_time_s,
        "alpha_came_back": summary.alpha.came_back,
        "max_theta_over_alpha": summary.alpha.max_theta_over_alpha,
        "gravity_m_s2": sys.gravity(),
        "dt_s": a.dt,
        "stats": {
            "steps": summary.stats.steps,
            "rhs_evaluations": summary.stats.rhs_evaluations,
            "events_located": summary.stats.events_located,
        },
        "format_version": SUMMARY_FORMAT_VERSION,
        "rocking_version": env!("CARGO_PKG_VERSION"),
        "model": model_json(sys.structure()),
        "constants": constants_json(sys.structure()),
    })
}

/// The structure's input parameters as JSON, SI units: `type` (`a-frame`: `height_m`,
/// `half_width_m`, `deck_weight_n`, `column_weight_n`, `column_stiffness_n_m` and
/// `column_capacity_n` or null; `block`: `mass_kg`, `half_width_m`, `half_height_m`) and
/// `gravity_m_s2`.
pub fn model_json(structure: &Structure) -> Value {
    match structure {
        Structure::AFrame(f) => json!({
            "type": "a-frame",
            "height_m": f.height,
            "half_width_m": f.half_width,
            "deck_weight_n": f.deck_weight,
            "column_weight_n": f.column_weight,
            "column_stiffness_n_m": f.column_stiffness,
            "column_capacity_n": f.column_capacity,
            "gravity_m_s2": f.gravity,
        }),
        Structure::Block(b) => json!({
            "type": "block",
            "mass_kg": b.mass,
            "half_width_m": b.half_width,
            "half_height_m": b.half_height,
            "gravity_m_s2": b.gravity,
        }),
    }
}
