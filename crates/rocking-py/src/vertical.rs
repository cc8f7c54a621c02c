//! The vertical ground motion of a run (`vertical=`), a_v positive upward: any motion,
//! built as given (its own `scaled` and `time_scaled`) with the model's g, paired with the
//! horizontal one (`rocking::excitation::WithVertical`). In a comparison a sampled vertical
//! motion (a Record or a Synthetic) is scaled with the horizontal one to each level, so
//! that V/H is kept, and a harmonic or a pulse is played as given at every level (as the
//! command line's `--vertical` and `--vertical-harmonic`).

use crate::motion::{Built, Formula, Motion};
use pyo3::prelude::*;
use rocking::excitation::{GroundMotion, Record, WithVertical};
use rocking::ModelError;
use serde_json::{json, Value};

/// `built` with the vertical motion `vertical` beside it, in a model of gravity `g`
/// \[m/s²\]: its default length covers the later of the two ends, its time scales both, its
/// details `vertical` (null without one).
pub fn pair(built: Built, vertical: Option<&Motion>, g: f64) -> PyResult<Built> {
    let Some(v) = vertical else {
        let mut b = built;
        b.details["vertical"] = Value::Null;
        return Ok(b);
    };
    let v = v.build(g)?;
    let mut details = built.details;
    details["vertical"] = vertical_details(v.details, v.ground.end_time());
    Ok(Built {
        ground: Box::new(WithVertical::new(built.ground, v.ground)),
        initial: built.initial,
        default_duration: built.default_duration.max(v.default_duration),
        scales: built.scales.with_vertical(v.scales),
        details,
    })
}

/// The details of a vertical motion as built (`details`, which end at `end` \[s\]) as
/// summary.json's `excitation.vertical` has them: its `end_s` and its `pga_g` (a harmonic's
/// or a pulse's amplitude), without the tail (the run's, not the vertical motion's).
fn vertical_details(details: Value, end: f64) -> Value {
    let mut d = details;
    if let Some(m) = d.as_object_mut() {
        m.remove("tail_s");
        m.insert("end_s".into(), json!(end));
        if !m.contains_key("pga_g") {
            let amplitude = m.get("amplitude_g").cloned().unwrap_or(Value::Null);
            m.insert("pga_g".into(), amplitude);
        }
    }
    d
}

/// A comparison's vertical motion, ready to be played at each level.
pub enum AtLevels {
    /// A sampled motion as played, with the horizontal base record's PGA \[g\]: at a
    /// level of PGA p it is scaled by p over that.
    Sampled { played: Record, base_pga_g: f64 },
    /// A harmonic or a pulse, played as given.
    Formula(Formula),
}

impl AtLevels {
    /// The vertical motion `v` of a comparison whose horizontal base record has the PGA
    /// `base_pga_g` \[g\], in a model of gravity `g` \[m/s²\].
    pub fn of(v: &Motion, base_pga_g: f64, g: f64) -> PyResult<AtLevels> {
        Ok(match v.formula(g)? {
            Some(f) => AtLevels::Formula(f),
            None => AtLevels::Sampled {
                played: v.played_record(g)?,
                base_pga_g,
            },
        })
    }

    /// a_v \[m/s²\] at the level whose horizontal PGA is `pga_g` \[g\].
    pub fn at(&self, pga_g: f64) -> Result<Box<dyn GroundMotion + Sync + Send>, ModelError> {
        match self {
            AtLevels::Sampled { played, base_pga_g } => Ok(Box::new(played.clone().scaled(pga_g / base_pga_g)?)),
            AtLevels::Formula(f) => Ok(f.ground()),
        }
    }
}
