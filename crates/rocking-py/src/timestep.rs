//! The time step of a run, resolved as the command line resolves it: a given one (the
//! model's `with_(dt=...)`, else the model file's `analysis.dt`) is checked against the
//! integrator's stability and the excitation's time scales; else the automatic step of
//! `rocking::analysis::timestep`.

use crate::errors::bad;
use crate::model::Model;
use pyo3::prelude::*;
use rocking::analysis::fixed_twin;
use rocking::analysis::timestep::{at_dt, auto_dt, check, ExcitationScales};
use rocking::dynamics::System;
use serde_json::{json, Value};

/// The system at its step, and `{"dt_s", "source", "reason"}` as summary.json has it.
pub fn resolve(model: &Model, sys: &System, scales: &ExcitationScales) -> PyResult<(System, Value)> {
    let given = match (model.dt, model.given_dt()) {
        (Some(dt), _) => Some((dt, "dt", "given with dt".to_string(), format!("dt {dt}"))),
        (None, Some(g)) => Some((
            g.value,
            "model file",
            format!("analysis.dt at {}", g.location),
            format!("{}: analysis.dt = {}", g.location, g.raw),
        )),
        (None, None) => None,
    };
    if let Some((dt, source, reason, what)) = given {
        check(sys, scales, dt).map_err(|r| bad(format!("{what}: {r} (leave dt out for an automatic step)")))?;
        let sys = at_dt(sys, dt).map_err(bad)?;
        return Ok((sys, json!({"dt_s": dt, "source": source, "reason": reason})));
    }
    let auto = auto_dt(sys, scales);
    let sys = at_dt(sys, auto.dt).map_err(bad)?;
    Ok((sys, json!({"dt_s": auto.dt, "source": "auto", "reason": auto.reason()})))
}

/// [`resolve`] for the rocking pier `sys` of a comparison and its fixed-base twin: the
/// step of the faster of the two, a given one checked for both (as the command line).
pub fn resolve_twins(model: &Model, sys: &System, scales: &ExcitationScales) -> PyResult<(System, Value)> {
    let twin = fixed_twin(sys).map_err(|e| {
        bad(format!(
            "model {}: the fixed-base twin needs an elastic A-frame with a column stiffness ({e})",
            model.name
        ))
    })?;
    let (_, fixed) = resolve(model, &twin, scales)?;
    let (sys, step) = resolve(model, sys, scales)?;
    if fixed["dt_s"].as_f64() < step["dt_s"].as_f64() {
        let dt = fixed["dt_s"].as_f64().unwrap_or(f64::NAN);
        Ok((at_dt(&sys, dt).map_err(bad)?, fixed))
    } else {
        Ok((sys, step))
    }
}
