//! `compare`: the fixed-base twin against the rocking pier at PGA levels, the structure of
//! `table.json` (the paper's Table II), run without the GIL.

use crate::convert::to_py;
use crate::errors::{bad, sim};
use crate::model::Model;
use crate::motion::Motion;
use crate::vertical::AtLevels;
use pyo3::prelude::*;
use rocking::analysis::observer::WithReactions;
use rocking::analysis::timestep::ExcitationScales;
use rocking::analysis::{compare as run_compare, NoHistory};
use rocking::excitation::{GroundMotion, WithVertical};
use rocking::model::Kind;
use rocking::units::{from_g, to_g};
use rocking::ModelError;
use rocking_io::compare_table::table_value;

/// The table of `rocking compare` for `model` (flexible or rigid) under `motion` (a Record
/// or Synthetic) scaled to each PGA in `pga` \[g\] (finite, > 0), followed by `tail` \[s\] at rest;
/// at a level where the rocking pier overturned every reduction is None. Both piers get the
/// vertical motion `vertical` if given: a Record or a Synthetic scaled with the horizontal
/// motion to each level, a Harmonic or a Pulse as given.
#[pyfunction]
#[pyo3(signature = (model, motion, pga, tail=crate::motion::DEFAULT_TAIL, vertical=None))]
pub fn compare<'py>(
    py: Python<'py>,
    model: &Model,
    motion: &Motion,
    pga: Vec<f64>,
    tail: f64,
    vertical: Option<&Motion>,
) -> PyResult<Bound<'py, PyAny>> {
    if model.file.analysis.kind == Kind::Fixed {
        return Err(bad(
            "kind fixed: the rocking pier of a comparison is flexible or rigid; its fixed-base twin is always run",
        ));
    }
    if pga.is_empty() {
        return Err(bad("pga: expected at least one PGA level [g]"));
    }
    if let Some(p) = pga.iter().find(|p| !(p.is_finite() && **p > 0.0)) {
        return Err(bad(format!("pga {p}: expected finite numbers > 0 [g]")));
    }
    let sys = model.system()?;
    let g = sys.gravity();
    let base = motion.base_record(g)?;
    let (vertical, v_scales) = match vertical {
        Some(v) => (Some(AtLevels::of(v, to_g(base.pga(), g), g)?), Some(v.build(g)?.scales)),
        None => (None, None),
    };
    let mut scales = ExcitationScales::sampled(base.dt());
    if let Some(v) = v_scales {
        scales = scales.with_vertical(v);
    }
    let (sys, _) = crate::timestep::resolve_twins(model, &sys, &scales)?;
    let value = py.allow_threads(|| {
        let motion_at = |pga_g: f64| -> Result<Box<dyn GroundMotion + Sync + Send>, ModelError> {
            let h = Box::new(base.clone().scaled_to_pga(from_g(pga_g, g))?);
            Ok(match &vertical {
                Some(v) => Box::new(WithVertical::new(h, v.at(pga_g)?)),
                None => h,
            })
        };
        run_compare(&sys, &pga, motion_at, tail, |_, _| WithReactions(NoHistory)).map(|levels| table_value(&levels))
    });
    to_py(py, &value.map_err(sim)?)
}
