//! Python bindings of `rocking`: the native module `rocking._rocking`, wrapped by the
//! Python package `rocking` (python/rocking). Models, motions (parameters in g), `simulate`
//! (with a vertical motion, `vertical=`) with its summary (the structure of summary.json),
//! history (numpy arrays) and events,
//! and `sweep` in parallel. Runs release the GIL. Bad input raises `ValueError`, a file
//! that cannot be opened `OSError`, a failed computation `RuntimeError`, with the
//! messages of the command line.

mod compare;
mod convert;
mod errors;
mod model;
mod motion;
mod run;
mod timestep;
mod vertical;

use pyo3::prelude::*;

#[pymodule]
#[pyo3(name = "_rocking")]
fn rocking_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<model::Model>()?;
    m.add_class::<motion::Motion>()?;
    m.add_class::<run::RunResult>()?;
    m.add_function(wrap_pyfunction!(motion::harmonic, m)?)?;
    m.add_function(wrap_pyfunction!(motion::pulse, m)?)?;
    m.add_function(wrap_pyfunction!(motion::synthetic, m)?)?;
    m.add_function(wrap_pyfunction!(motion::record, m)?)?;
    m.add_function(wrap_pyfunction!(motion::read_file, m)?)?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(run::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    Ok(())
}
