//! Models as Python objects: a preset or a model file, with changed copies.

use crate::errors::{bad, bad_in, os};
use pyo3::prelude::*;
use rocking::dynamics::System;
use rocking::model::{Kind, Structure};
use rocking_io::model_file::{read_model, GivenDt, ModelFile};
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

    /// A changed copy: `half_width` \[m\] (> 0), `kind` ("flexible", "rigid", "fixed"),
    /// `law` ("nonlinear", "linear", "housner"), `dt` \[s\] (> 0; else the automatic step).
    #[pyo3(signature = (*, half_width=None, kind=None, law=None, dt=None))]
    fn with_(&self, half_width: Option<f64>, kind: Option<&str>, law: Option<&str>, dt: Option<f64>) -> PyResult<Self> {
        let mut m = self.clone();
        if let Some(b) = half_width {
            match &mut m.file.structure {
                Structure::AFrame(f) => f.half_width = b,
                Structure::Block(k) => k.half_width = b,
            }
        }
        if let Some(k) = kind {
            m.file.analysis.kind = k.parse::<Kind>().map_err(|e| bad_in("kind", e))?;
        }
        if let Some(l) = law {
            m.file.analysis.law = l.parse().map_err(|e| bad_in("law", e))?;
        }
        if let Some(dt) = dt {
            if !(dt.is_finite() && dt > 0.0) {
                return Err(bad(format!("dt {dt}: expected a finite number > 0 [s]")));
            }
            m.dt = Some(dt);
        }
        m.file
            .structure
            .validate()
            .map_err(|e| bad(format!("model {}: {e}", m.name)))?;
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
