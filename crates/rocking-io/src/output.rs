//! Writers of results: the history and event CSV files, streamed as a run goes; the
//! summary as JSON; the derived constants of a structure as JSON or as a table.
//!
//! Numbers are written with the shortest digits that read back to the same `f64` bit for
//! bit (the `zmij` crate; exponent form for very small and very large magnitudes). Accelerations are written in multiples of the
//! model's g; everything else is SI.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::io::{self, Write};

use rocking::analysis::{EventRecord, Observer, Outcome, Peaks, Summary};
use rocking::dynamics::{Sample, System};
use rocking::model::{AFrame, Block, Structure};
use rocking::units::to_g;

use crate::history_columns::{Column, Field, ALL};
use serde_json::{json, Map, Value};

/// The header of `history.csv`.
pub const HISTORY_HEADER: &str = "t_s,ground_accel_g,phase,theta_rad,theta_dot_rad_s,\
    u1_m,u2_m,v_m,deck_disp_m,deck_accel_g,\
    axial_force_left_n,axial_force_right_n,overturning_moment_n_m";

/// The version of the layout of `summary.json` (its key `format_version`); readers refuse
/// another. Bumped whenever a key changes meaning.
pub const SUMMARY_FORMAT_VERSION: u64 = 1;

/// The header of `events.csv`.
pub const EVENTS_HEADER: &str = "t_s,event,theta_dot_before_rad_s,theta_dot_after_rad_s,outcome";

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
/// Columns ([`HISTORY_HEADER`]): time \[s\], ground acceleration \[g\], phase
/// ([`rocking::dynamics::Phase::name`]), θ \[rad\], θ̇ \[rad/s\], u1 \[m\], u2 \[m\], v \[m\], deck
/// displacement (= u1) \[m\], deck absolute acceleration \[g\], foot-end forces of the left
/// and right columns (compression positive) \[N\], base overturning moment \[N·m\]. Fields
/// that are `None` are empty. Wrap a file in a `BufWriter`: each row is one `write_all`.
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
}

/// Streams `events.csv`, one row per [`EventRecord`], to any `W: Write`.
///
/// Columns ([`EVENTS_HEADER`]): time \[s\], event ([`rocking::dynamics::EventKind::name`]),
/// θ̇ just before and just after \[rad/s\], the phase entered
/// ([`rocking::dynamics::Phase::name`]).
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
}

/// The summary of a run of `sys` as JSON (`summary.json`).
///
/// Keys: `outcome` ([`Outcome::name`]), `overturn_time_s` \[s\] (null if it did not overturn),
/// `rest_time_s` \[s\] (null unless at rest), `impacts`, `uplifts`, `peaks` (every field of
/// [`rocking::analysis::Peaks`] under its own name, null where `None`),
/// `rocking_time_fraction` \[-\], `support_tension_flag`, `restitution` \[-\],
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
        "support_tension_flag": summary.support_tension_flag,
        "restitution": summary.restitution,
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

/// A derived constant of a structure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constant {
    /// Machine name, with the unit in it: `f1_hz`, `theta_cr_rad`.
    pub key: &'static str,
    /// The value, in `unit`.
    pub value: f64,
    /// The unit (`Hz`, `rad`, `kg m^2`, `-` for a ratio).
    pub unit: &'static str,
    /// What it is, with its symbol.
    pub description: &'static str,
}

fn c(key: &'static str, value: f64, unit: &'static str, description: &'static str) -> Constant {
    Constant {
        key,
        value,
        unit,
        description,
    }
}

/// The derived constants of `structure` (docs/model.md#constants), in a fixed order.
///
/// A-frame: `gravity_m_s2`, `r_m`, `theta_cr_rad`, `y_c_m`, `r_cm_m`, `alpha_rad`,
/// `total_mass_kg`, `sticking_mass_kg`, `i_o_kg_m2`, `restitution_momentum`,
/// `restitution_paper`, `n0_n`, `om_cr_n_m`, `a_up_m_s2`, `a_up_g`, `p_rad_s`
/// (p = √(M g R_cm/I_o)); with a column stiffness also `column_stiffness_n_m`, `k1_n_m`,
/// `k2_n_m`, `u_c_m`, `u_s_m`, `v_land_m`, `f1_hz`, `f2_hz`, `fv_hz`; with a capacity
/// `column_capacity_n`.
///
/// Block: `gravity_m_s2`, `r_m`, `theta_cr_rad` (= α), `alpha_rad`, `total_mass_kg`,
/// `i_o_kg_m2`, `restitution_momentum`, `om_cr_n_m`, `a_up_m_s2` (g tan α = g b/h, the
/// uplift acceleration of the exact law), `a_up_g`, `p_rad_s`.
pub fn constants(structure: &Structure) -> Vec<Constant> {
    let g = structure.gravity();
    let mut out = vec![c("gravity_m_s2", g, "m/s^2", "gravitational acceleration g")];
    match structure {
        Structure::AFrame(f) => {
            out.extend(aframe_geometry_constants(f, structure));
            out.extend(aframe_rocking_constants(f, g));
            out.extend(aframe_column_constants(f));
        }
        Structure::Block(b) => out.extend(block_constants(b, structure, g)),
    }
    out
}

/// An A-frame's geometry, masses, inertia and restitution, from `r_m` to
/// `restitution_paper` (the last when the paper's Eq. 9 applies).
fn aframe_geometry_constants(f: &AFrame, structure: &Structure) -> Vec<Constant> {
    let mut out = vec![
        c("r_m", f.r(), "m", "column length R = sqrt(h^2 + b^2)"),
        c(
            "theta_cr_rad",
            f.theta_cr(),
            "rad",
            "column inclination theta_cr = atan(b/h)",
        ),
        c("y_c_m", f.y_c(), "m", "height of the centre of mass y_c"),
        c("r_cm_m", f.r_cm(), "m", "foot to centre of mass R_cm"),
        c(
            "alpha_rad",
            f.alpha(),
            "rad",
            "static overturning angle alpha = atan(b/y_c)",
        ),
        c("total_mass_kg", f.total_mass(), "kg", "total mass M = (W + 2P)/g"),
        c(
            "sticking_mass_kg",
            f.sticking_mass(),
            "kg",
            "sticking mass Ms = (W + 2P/3)/g",
        ),
        c("i_o_kg_m2", f.i_o(), "kg m^2", "rotational inertia about a foot I_o"),
        c(
            "restitution_momentum",
            structure.restitution_momentum(),
            "-",
            "restitution, momentum rule gamma = 1 - 2Mb^2/I_o",
        ),
    ];
    if let Some(gp) = structure.restitution_paper() {
        out.push(c(
            "restitution_paper",
            gp,
            "-",
            "restitution, the paper's Eq. 9 as printed",
        ));
    }
    out
}

/// An A-frame's static force, overturning moment, uplift acceleration and rocking
/// frequency parameter, `n0_n` to `p_rad_s`; `g` \[m/s²\] is the structure's.
fn aframe_rocking_constants(f: &AFrame, g: f64) -> [Constant; 5] {
    let a_up = f.a_up();
    [
        c("n0_n", f.n0(), "N", "static column force at the foot N0"),
        c(
            "om_cr_n_m",
            f.om_cr(),
            "N m",
            "critical overturning moment OM_cr = (W + 2P)b",
        ),
        c("a_up_m_s2", a_up, "m/s^2", "uplift acceleration a_up = g tan(alpha)"),
        c("a_up_g", to_g(a_up, g), "g", "uplift acceleration a_up/g"),
        c(
            "p_rad_s",
            f.p(),
            "rad/s",
            "rocking frequency parameter p = sqrt(M g R_cm/I_o)",
        ),
    ]
}

/// An A-frame's column constants, those it has: with a column stiffness,
/// `column_stiffness_n_m` to `fv_hz`; with a capacity, `column_capacity_n`.
fn aframe_column_constants(f: &AFrame) -> Vec<Constant> {
    let hz = |w: Option<f64>| w.map(|w| w / (2.0 * PI));
    let optional = [
        (
            f.column_stiffness,
            "column_stiffness_n_m",
            "N/m",
            "axial stiffness of one column k = EA/R",
        ),
        (f.k1(), "k1_n_m", "N/m", "horizontal sticking stiffness K1 = 2k s^2"),
        (f.k2(), "k2_n_m", "N/m", "vertical sticking stiffness K2 = 2k c^2"),
        (f.u_c(), "u_c_m", "m", "uplift deformation u_c = N0/k"),
        (f.u_s(), "u_s_m", "m", "apex static shortening u_s"),
        (
            f.v_land(),
            "v_land_m",
            "m",
            "elongation of a landed column v_land = Pc/(2k)",
        ),
        (hz(f.omega1()), "f1_hz", "Hz", "horizontal sticking frequency f1"),
        (hz(f.omega2()), "f2_hz", "Hz", "vertical sticking frequency f2"),
        (
            hz(f.omega_v()),
            "fv_hz",
            "Hz",
            "axial frequency of the rocking phase fv",
        ),
        (
            f.column_capacity,
            "column_capacity_n",
            "N",
            "axial capacity of one column P_cr",
        ),
    ];
    optional
        .into_iter()
        .filter_map(|(v, k, u, d)| v.map(|v| c(k, v, u, d)))
        .collect()
}

/// A block's constants, `r_m` to `p_rad_s`; `g` \[m/s²\] is the structure's.
fn block_constants(b: &Block, structure: &Structure, g: f64) -> [Constant; 10] {
    let a_up = b.a_up();
    [
        c("r_m", b.r(), "m", "half-diagonal R = sqrt(b^2 + h^2)"),
        c("theta_cr_rad", b.alpha(), "rad", "normalising angle theta_cr = alpha"),
        c("alpha_rad", b.alpha(), "rad", "slenderness alpha = atan(b/h)"),
        c("total_mass_kg", b.mass, "kg", "mass m"),
        c(
            "i_o_kg_m2",
            b.i_o(),
            "kg m^2",
            "rotational inertia about a corner I_o = (4/3) m R^2",
        ),
        c(
            "restitution_momentum",
            structure.restitution_momentum(),
            "-",
            "restitution, momentum rule gamma = 1 - 1.5 sin^2(alpha)",
        ),
        c("om_cr_n_m", b.om_cr(), "N m", "critical overturning moment m g b"),
        c("a_up_m_s2", a_up, "m/s^2", "uplift acceleration a_up = g tan(alpha)"),
        c("a_up_g", to_g(a_up, g), "g", "uplift acceleration a_up/g"),
        c("p_rad_s", b.p(), "rad/s", "frequency parameter p = sqrt(m g R/I_o)"),
    ]
}

/// The derived constants of `structure` as one flat JSON object `{key: value}` (keys in
/// serde_json's map order, alphabetical), values in the units of [`constants`].
pub fn constants_json(structure: &Structure) -> Value {
    let map: Map<String, Value> = constants(structure)
        .into_iter()
        .map(|k| (k.key.to_string(), json!(k.value)))
        .collect();
    Value::Object(map)
}

/// `x` with 6 significant digits: fixed notation for 1e-4 <= |x| < 1e6, otherwise
/// scientific (`1.12000e8`).
pub fn six_digits(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let sci = format!("{x:.5e}");
    let exp: i32 = sci.rsplit('e').next().and_then(|e| e.parse().ok()).unwrap_or(0);
    if (-4..6).contains(&exp) {
        format!("{x:.*}", (5 - exp) as usize)
    } else {
        sci
    }
}

/// The derived constants of `structure` as an aligned table, one line each: description,
/// key, value with 6 significant digits, unit.
pub fn constants_table(structure: &Structure) -> String {
    let rows: Vec<(Constant, String)> = constants(structure)
        .into_iter()
        .map(|k| (k, six_digits(k.value)))
        .collect();
    let wd = rows.iter().map(|(k, _)| k.description.len()).max().unwrap_or(0);
    let wk = rows.iter().map(|(k, _)| k.key.len()).max().unwrap_or(0);
    let wv = rows.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    let mut out = String::new();
    for (k, v) in &rows {
        let _ = writeln!(out, "{:<wd$}  {:<wk$}  {:>wv$}  {}", k.description, k.key, v, k.unit);
    }
    out
}
