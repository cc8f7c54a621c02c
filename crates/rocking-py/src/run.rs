//! Runs: `simulate` (one run, with its history and events), `sweep` (many, in parallel).
//! The runs themselves go without the GIL.

use crate::convert::to_py;
use crate::errors::{bad, failed, sim};
use crate::model::Model;
use crate::motion::{Built, Motion};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rayon::prelude::*;
use rocking::analysis::observer::WithReactions;
use rocking::analysis::timestep::ExcitationScales;
use rocking::analysis::{simulate as run, History, Initial, NoHistory, Observer, Summary};
use rocking::dynamics::{Phase, Sample, Side, System};
use rocking::excitation::Quiet;
use rocking::units::to_g;
use rocking::SimError;
use rocking_io::output::summary_json;
use serde_json::{json, Value};

/// The longest default run of free rocking \[s\] (as the command line's).
const FREE_ROCKING_LIMIT: f64 = 60.0;

/// The most time steps a run takes (as the command line's limit without `--force`).
const MAX_STEPS: f64 = 1e8;

/// The most bytes of history a run keeps in memory \[B\] (the command line's 2 GB).
const MAX_HISTORY_BYTES: f64 = 2e9;

/// Bytes a history row takes in the arrays: 13 f64 columns and a u8 phase \[B\].
const ROW_BYTES: f64 = 105.0;

/// Refuses a run over the size limits: bad input naming what to change.
fn check_size(case: &Case, history: bool) -> PyResult<()> {
    let steps = case.duration / case.sys.analysis().dt;
    if steps > MAX_STEPS {
        return Err(bad(format!(
            "this run would take {steps:.3e} time steps, more than the limit of {MAX_STEPS:.0e}: shorten it (duration=) or use a larger dt"
        )));
    }
    let bytes = steps * ROW_BYTES;
    if history && bytes > MAX_HISTORY_BYTES {
        return Err(bad(format!(
            "this run would keep about {:.1} GB of history in memory, more than the limit of 2 GB: run it with history=False",
            bytes / 1e9
        )));
    }
    Ok(())
}

/// The phases as `history["phase"]` numbers them: code i is `PHASES[i]`.
pub const PHASES: [&str; 5] = ["stick", "rest", "rock+", "rock-", "overturned"];

/// A run ready to go: the system at its step, the motion, the length, and the parts of
/// summary.json that the run does not make.
pub struct Case {
    sys: System,
    built: Built,
    duration: f64,
    step: Value,
}

fn free_rocking(ratio: f64, sys: &System) -> PyResult<Built> {
    let theta0 = ratio * sys.theta_cr();
    let ov = sys.overturn_angle();
    if !(ratio != 0.0 && theta0.abs() < ov) {
        return Err(bad(format!(
            "free {ratio}: θ0 = {:.6} rad is not inside the overturning angle {:.6} rad ({}); expected 0 < |RATIO| < {:.4}",
            theta0.abs(),
            ov,
            sys.analysis().overturn_angle.name(),
            ov / sys.theta_cr()
        )));
    }
    Ok(Built {
        ground: Box::new(Quiet),
        initial: Initial::Free { theta0 },
        default_duration: FREE_ROCKING_LIMIT,
        scales: ExcitationScales::none(),
        details: json!({"type": "free", "theta0_rad": theta0, "theta0_over_theta_cr": ratio}),
    })
}

/// No horizontal ground motion: a vertical motion alone.
fn no_horizontal() -> Built {
    Built {
        ground: Box::new(Quiet),
        initial: Initial::AtRest,
        default_duration: 0.0,
        scales: ExcitationScales::none(),
        details: json!({"type": "none"}),
    }
}

/// The excitation of a run: what it is, and its vertical motion.
pub struct Excitation<'a> {
    /// The horizontal ground motion.
    pub motion: Option<&'a Motion>,
    /// Free rocking from `free`·θcr.
    pub free: Option<f64>,
    /// The vertical ground motion, a_v positive upward.
    pub vertical: Option<&'a Motion>,
}

/// Checks the inputs of a run and resolves its step (with the GIL: no long work here).
pub fn prepare(model: &Model, ex: Excitation, duration: Option<f64>) -> PyResult<Case> {
    let sys = model.system()?;
    let built = match (ex.motion, ex.free, ex.vertical) {
        (Some(m), None, _) => m.build(sys.gravity())?,
        (None, Some(r), _) => free_rocking(r, &sys)?,
        (Some(_), Some(_), _) => return Err(bad("give a motion or free=RATIO, not both")),
        (None, None, Some(_)) => no_horizontal(),
        (None, None, None) => {
            return Err(bad(
                "no excitation given: give a motion, free=RATIO, or a vertical motion alone (vertical=)",
            ))
        }
    };
    let built = crate::vertical::pair(built, ex.vertical, sys.gravity())?;
    let (sys, step) = crate::timestep::resolve(model, &sys, &built.scales)?;
    let duration = duration.unwrap_or(built.default_duration);
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(bad(format!("duration {duration}: expected a finite number >= 0 [s]")));
    }
    Ok(Case {
        sys,
        built,
        duration,
        step,
    })
}

impl Case {
    /// Runs with `obs` (no Python here: callable without the GIL).
    fn run<O: Observer>(&self, obs: &mut O) -> Result<Summary, SimError> {
        run(&self.sys, &*self.built.ground, self.built.initial, self.duration, obs)
    }

    /// summary.json's structure for `s`.
    fn summary(&self, s: &Summary) -> Value {
        let mut v = summary_json(s, &self.sys);
        v["excitation"] = self.built.details.clone();
        v["time_step"] = self.step.clone();
        v
    }
}

/// The result of `simulate`: `summary` (dict), `history` (dict of arrays), `events`.
#[pyclass(module = "rocking", name = "Result", frozen)]
pub struct RunResult {
    #[pyo3(get)]
    summary: PyObject,
    #[pyo3(get)]
    history: PyObject,
    #[pyo3(get)]
    events: PyObject,
}

#[pymethods]
impl RunResult {
    /// The history and the events as pandas DataFrames (pandas must be installed); the
    /// history's phases as their labels.
    fn to_pandas(&self, py: Python<'_>) -> PyResult<(PyObject, PyObject)> {
        if self.history.is_none(py) {
            return Err(bad("no history to convert: run simulate with history=True"));
        }
        let pd = py.import("pandas")?;
        let h = self.history.bind(py).downcast::<PyDict>()?.copy()?;
        if let Some(codes) = h.get_item("phase")? {
            let labels = h.get_item("phase_labels")?.expect("labels beside the phases");
            h.del_item("phase_labels")?;
            let cat = pd.getattr("Categorical")?.call_method1("from_codes", (codes, labels))?;
            h.set_item("phase", cat)?;
        }
        let hist = pd.getattr("DataFrame")?.call1((h,))?;
        let ev = pd.getattr("DataFrame")?.call1((self.events.bind(py),))?;
        Ok((hist.unbind(), ev.unbind()))
    }
}

fn phase_code(p: Phase) -> u8 {
    match p {
        Phase::Stick => 0,
        Phase::Rest => 1,
        Phase::Rock(Side::Plus) => 2,
        Phase::Rock(Side::Minus) => 3,
        Phase::Overturned => 4,
    }
}

type Col = (&'static str, fn(&Sample, f64) -> f64);

/// The numeric columns of history.csv, missing values as NaN; accelerations in g.
const COLUMNS: [Col; 17] = [
    ("t_s", |s, _| s.t),
    ("ground_accel_g", |s, g| to_g(s.ground_accel, g)),
    ("ground_accel_v_g", |s, g| to_g(s.ground_accel_v, g)),
    ("theta_rad", |s, _| s.theta),
    ("theta_dot_rad_s", |s, _| s.theta_dot),
    ("u1_m", |s, _| s.u1),
    ("u2_m", |s, _| s.u2),
    ("v_m", |s, _| s.v.unwrap_or(f64::NAN)),
    ("deck_disp_m", |s, _| s.u1),
    ("deck_accel_g", |s, g| to_g(s.deck_accel, g)),
    ("axial_force_left_n", |s, _| s.axial_force_left.unwrap_or(f64::NAN)),
    ("axial_force_right_n", |s, _| s.axial_force_right.unwrap_or(f64::NAN)),
    ("overturning_moment_n_m", |s, _| s.overturning_moment),
    ("reaction_h_n", |s, _| s.reaction.map_or(f64::NAN, |r| r.h)),
    ("reaction_v_n", |s, _| s.reaction.map_or(f64::NAN, |r| r.v)),
    ("friction_demand", |s, _| {
        s.reaction.and_then(|r| r.friction_demand()).unwrap_or(f64::NAN)
    }),
    ("foot_friction_demand", |s, _| {
        s.reaction.and_then(|r| r.foot_friction_demand()).unwrap_or(f64::NAN)
    }),
];

fn history_dict<'py>(py: Python<'py>, h: &History, g: f64) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (i, (name, f)) in COLUMNS.iter().enumerate() {
        let col: Vec<f64> = h.samples.iter().map(|s| f(s, g)).collect();
        d.set_item(name, col.into_pyarray(py))?;
        // The phase after the ground's two columns, as in history.csv.
        if i == 2 {
            let codes: Vec<u8> = h.samples.iter().map(|s| phase_code(s.phase)).collect();
            d.set_item("phase", codes.into_pyarray(py))?;
        }
    }
    d.set_item("phase_labels", PyList::new(py, PHASES)?)?;
    Ok(d)
}

fn events_list<'py>(py: Python<'py>, h: &History) -> PyResult<Bound<'py, PyList>> {
    let l = PyList::empty(py);
    for e in &h.events {
        let impact = e.kind == rocking::dynamics::EventKind::Impact;
        let v = json!({"t_s": e.t, "event": e.kind.name(), "theta_dot_before_rad_s": e.theta_dot_before,
            "theta_dot_after_rad_s": e.theta_dot_after, "outcome": e.outcome.name(),
            "impulse_h_n_s": e.impulse_h.filter(|_| impact), "impulse_v_n_s": e.impulse_v.filter(|_| impact)});
        l.append(to_py(py, &v)?)?;
    }
    Ok(l)
}

/// One run of `model` under `motion` (or free rocking from `free`·θcr), with the vertical
/// motion `vertical` beside it (or alone).
#[pyfunction]
#[pyo3(signature = (model, motion=None, free=None, duration=None, history=true, vertical=None))]
pub fn simulate(
    py: Python<'_>,
    model: &Model,
    motion: Option<&Motion>,
    free: Option<f64>,
    duration: Option<f64>,
    history: bool,
    vertical: Option<&Motion>,
) -> PyResult<RunResult> {
    let ex = Excitation { motion, free, vertical };
    let case = prepare(model, ex, duration)?;
    check_size(&case, history)?;
    // The reactions whether or not the rows are kept: the summary is the binary's.
    let mut obs = WithReactions(history.then(History::default));
    let s = py.allow_threads(|| case.run(&mut obs)).map_err(sim)?;
    let h = obs.0.unwrap_or_default();
    let g = case.sys.gravity();
    Ok(RunResult {
        summary: to_py(py, &case.summary(&s))?.unbind(),
        history: if history {
            history_dict(py, &h, g)?.into_any().unbind()
        } else {
            py.None()
        },
        events: if history {
            events_list(py, &h)?.into_any().unbind()
        } else {
            py.None()
        },
    })
}

/// The summaries of `cases`, a list of (model, motion) pairs, in their order; run in
/// parallel on `threads` threads (default: one a core) without the GIL.
#[pyfunction]
#[pyo3(signature = (cases, threads=None))]
pub fn sweep<'py>(
    py: Python<'py>,
    cases: Vec<(PyRef<'py, Model>, PyRef<'py, Motion>)>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyList>> {
    let prepared: Vec<Case> = cases
        .iter()
        .enumerate()
        .map(|(i, (m, g))| {
            let ex = Excitation {
                motion: Some(g),
                free: None,
                vertical: None,
            };
            prepare(m, ex, None)
                .and_then(|c| check_size(&c, false).map(|_| c))
                .map_err(|e| PyErr::from_type(e.get_type(py), format!("case {i}: {}", e.value(py))))
        })
        .collect::<PyResult<_>>()?;
    if threads == Some(0) {
        return Err(bad("threads 0: expected a whole number >= 1"));
    }
    let values = py.allow_threads(|| -> Result<Vec<Value>, String> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            .build()
            .map_err(|e| e.to_string())?;
        pool.install(|| {
            prepared
                .par_iter()
                .enumerate()
                .map(|(i, c)| {
                    c.run(&mut WithReactions(NoHistory))
                        .map(|s| c.summary(&s))
                        .map_err(|e| format!("case {i}: {e}"))
                })
                .collect()
        })
    });
    let list = PyList::empty(py);
    for v in values.map_err(failed)? {
        list.append(to_py(py, &v)?)?;
    }
    Ok(list)
}
