//! Models as Python objects: a preset or a model file, with changed copies.

use crate::errors::{bad, os};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};
use rocking::dynamics::System;
use rocking_io::model_file::{read_model, with_keys, GivenDt, KeyValue, ModelFile};
use rocking_io::output::constants_json;
use rocking_io::presets;
use std::fs::File;
use std::io::BufReader;
use std::path::PathBuf;

/// A structure with its analysis options (SI units), named by its preset or file.
#[pyclass(module = "rocking", name = "Model", frozen)]
#[derive(Debug, Clone)]
pub struct Model {
    pub file: ModelFile,
    pub name: String,
    /// A dt given with `with_(dt=...)` \[s\] (the command line's `--dt`).
    pub dt: Option<f64>,
}

impl Model {
    /// The system to run, checked (`model NAME: ...` as bad input when it is not valid).
    pub fn system(&self) -> PyResult<System> {
        let mut an = self.file.analysis;
        if let Some(dt) = self.dt {
            an.dt = dt;
        }
        System::new(&self.file.structure, &an).map_err(|e| bad(format!("model {}: {e}", self.name)))
    }

    /// The step given with `with_(dt=)`, else in the file, else none (automatic).
    pub fn given_dt(&self) -> Option<GivenDt> {
        self.file.dt.clone()
    }
}

#[pymethods]
impl Model {
    /// A built-in model by name (`rocking preset --list` lists them): "paper-model", ...
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Self> {
        let file = presets::preset(name).ok_or_else(|| {
            bad(format!(
                "unknown preset `{name}`: expected one of {}",
                presets::names().join(", ")
            ))
        })?;
        Ok(Model {
            file,
            name: name.to_string(),
            dt: None,
        })
    }

    /// A model file (TOML, the format of `rocking preset NAME`).
    #[staticmethod]
    fn from_toml(path: PathBuf) -> PyResult<Self> {
        let shown = path.display().to_string();
        let f = File::open(&path).map_err(|e| os(format!("{shown}: cannot open the model file: {e}")))?;
        let file = read_model(BufReader::new(f), &shown).map_err(bad)?;
        Ok(Model {
            file,
            name: shown,
            dt: None,
        })
    }

    /// The preset's name or the file's path.
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }

    /// Every derived constant, the keys of `rocking info --json` (SI units, named in the keys).
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::to_py(py, &constants_json(&self.file.structure))
    }

    /// A changed copy: any key of a model file's `[structure]` or `[analysis]` by name
    /// (`height=3.0`, `column_stiffness=2e8`, `column_capacity=None` to remove it,
    /// `kind="rigid"`, `damping={"sticking_horizontal": 0.05}`, `material={...}`), SI
    /// units, checked as the model file would be; `dt` \[s\] (> 0) as the command line's
    /// `--dt` (else the automatic step).
    #[pyo3(signature = (**changes))]
    fn with_(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut m = self.clone();
        let mut keys = Vec::new();
        for (k, v) in changes.into_iter().flat_map(|d| d.iter()) {
            let key: String = k.extract()?;
            if key == "dt" {
                m.dt = Some(step(&v)?);
                continue;
            }
            let value = key_value(&key, &v)?;
            keys.push((key, value));
        }
        if !keys.is_empty() {
            let source = format!("model {}", m.name);
            m.file = with_keys(&m.file, &source, &keys).map_err(bad)?;
        }
        m.system()?;
        Ok(m)
    }

    /// The analysis kind: "flexible", "rigid" or "fixed".
    #[getter]
    fn kind(&self) -> &'static str {
        self.file.analysis.kind.name()
    }

    fn __repr__(&self) -> String {
        format!("Model({:?}, kind={:?})", self.name, self.kind())
    }
}

/// `dt` of `with_`: a finite number > 0 \[s\].
fn step(v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let dt: f64 = v
        .extract()
        .map_err(|_| bad(format!("dt = {v}: expected a finite number > 0 [s]")))?;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(bad(format!("dt {dt}: expected a finite number > 0 [s]")));
    }
    Ok(dt)
}

/// A Python value for a model-file key: None (removed), a name, a number, or a dict of
/// numbers.
fn key_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<KeyValue> {
    if v.is_none() {
        return Ok(KeyValue::Absent);
    }
    if v.is_instance_of::<PyString>() {
        return Ok(KeyValue::Text(v.extract()?));
    }
    if let Ok(d) = v.downcast::<PyDict>() {
        let mut entries = Vec::new();
        for (k, x) in d.iter() {
            let name: String = k.extract()?;
            let x: f64 = x
                .extract()
                .map_err(|_| bad(format!("{key}[{name:?}] = {x}: expected a number")))?;
            entries.push((name, x));
        }
        return Ok(KeyValue::Table(entries));
    }
    if v.is_instance_of::<PyBool>() {
        return Err(bad(format!(
            "{key} = {v}: expected a number, a name or a dict, not a bool"
        )));
    }
    v.extract::<f64>().map(KeyValue::Number).map_err(|_| {
        bad(format!(
            "{key} = {v}: expected a number, a name, a dict of numbers or None"
        ))
    })
}
