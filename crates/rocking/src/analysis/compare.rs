//! The rocking pier against its fixed-base twin: reductions in percent, as in the paper's
//! Table II.

use super::{simulate, sweep, Initial, Observer, Summary};
use crate::dynamics::System;
use crate::error::{ModelError, SimError};
use crate::excitation::GroundMotion;
use crate::model::Kind;

/// Which of the two piers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Twin {
    /// The fixed-base ("conventional") pier.
    Conventional,
    /// The rocking pier (RPS).
    Rocking,
}

impl Twin {
    /// `conventional` or `rocking`.
    pub fn name(self) -> &'static str {
        match self {
            Twin::Conventional => "conventional",
            Twin::Rocking => "rocking",
        }
    }
}

/// One run of a comparison: its summary and its observer.
#[derive(Debug)]
pub struct TwinRun<O> {
    /// What the run found.
    pub summary: Summary,
    /// What it recorded.
    pub observer: O,
}

/// Both piers at one intensity level.
#[derive(Debug)]
pub struct Level<O> {
    /// The level as given (e.g. the PGA in g).
    pub level: f64,
    /// The fixed-base pier.
    pub conventional: TwinRun<O>,
    /// The rocking pier.
    pub rocking: TwinRun<O>,
    /// 100·(1 − rocking/conventional) \[%\]; all `None` when the rocking pier overturned.
    pub reductions: Reductions,
}

/// The fixed-base twin of `rocking`: the same structure and analysis with kind `fixed`.
/// An error for a structure without column stiffness (a rigid frame, a block).
pub fn fixed_twin(rocking: &System) -> Result<System, ModelError> {
    System::new(
        rocking.structure(),
        &crate::model::Analysis {
            kind: Kind::Fixed,
            ..*rocking.analysis()
        },
    )
}

/// Runs the rocking pier `rocking` and its fixed-base twin (the same structure and analysis
/// with kind `fixed`) under `motion(level)` at every level, in parallel, from rest, each for
/// the motion's length plus `tail` \[s\] (finite, ≥ 0). `observer(i, twin)` gives what run
/// (level index i, twin) records; a caller keeps its observers by that pair, not by a position. Results are in the order of `levels`.
pub fn compare<G, M, O, F>(
    rocking: &System,
    levels: &[f64],
    motion: M,
    tail: f64,
    observer: F,
) -> Result<Vec<Level<O>>, SimError>
where
    G: GroundMotion,
    M: Fn(f64) -> Result<G, ModelError> + Sync,
    O: Observer + Send,
    F: Fn(usize, Twin) -> O + Sync,
{
    if !(tail.is_finite() && tail >= 0.0) {
        return Err(ModelError::out_of_range("tail", tail, "a finite number >= 0 [s]").into());
    }
    if rocking.analysis().kind == Kind::Fixed {
        return Err(ModelError::inconsistent(
            "kind",
            "the rocking pier of a comparison needs kind = \"flexible\" or \"rigid\"".into(),
        )
        .into());
    }
    let conventional = fixed_twin(rocking)?;
    let cases: Vec<(usize, Twin)> = (0..levels.len())
        .flat_map(|i| [(i, Twin::Conventional), (i, Twin::Rocking)])
        .collect();
    let runs = sweep(&cases, |_, &(i, twin)| -> Result<TwinRun<O>, SimError> {
        let g = motion(levels[i])?;
        let sys = match twin {
            Twin::Conventional => &conventional,
            Twin::Rocking => rocking,
        };
        let mut obs = observer(i, twin);
        let summary = simulate(sys, &g, Initial::AtRest, g.end_time() + tail, &mut obs)?;
        Ok(TwinRun { summary, observer: obs })
    });
    let mut out = Vec::with_capacity(levels.len());
    let mut runs = runs.into_iter();
    for &level in levels {
        let c = runs.next().expect("two runs a level")?;
        let r = runs.next().expect("two runs a level")?;
        let reductions = reductions(&c.summary, &r.summary);
        out.push(Level {
            level,
            conventional: c,
            rocking: r,
            reductions,
        });
    }
    Ok(out)
}

/// Reductions 100·(1 − rocking/conventional) \[%\] of the Table II rows (any real number;
/// negative where the rocking pier's peak is the larger); `None` where a row is not defined
/// for either run, the conventional value is 0, or the rocking pier overturned (its peaks
/// are those of a collapse, not of a response to compare).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reductions {
    /// Peak deck acceleration.
    pub deck_accel: Option<f64>,
    /// v_p/v_cr.
    pub v_over_v_cr: Option<f64>,
    /// OM/OM_cr.
    pub om_over_om_cr: Option<f64>,
    /// P/P_cr.
    pub p_over_p_cr: Option<f64>,
}

/// 100·(1 − rocking/conventional) \[%\].
pub fn reduction(conventional: f64, rocking: f64) -> Option<f64> {
    (conventional != 0.0 && conventional.is_finite() && rocking.is_finite())
        .then(|| 100.0 * (1.0 - rocking / conventional))
}

fn both(c: Option<f64>, r: Option<f64>) -> Option<f64> {
    reduction(c?, r?)
}

/// The reductions of the rocking run against the conventional one: none at all when the
/// rocking pier overturned.
pub fn reductions(conventional: &Summary, rocking: &Summary) -> Reductions {
    if rocking.outcome.overturn_time().is_some() {
        return Reductions::default();
    }
    let (c, r) = (&conventional.peaks, &rocking.peaks);
    Reductions {
        deck_accel: reduction(c.deck_accel_g, r.deck_accel_g),
        v_over_v_cr: both(c.v_over_v_cr, r.v_over_v_cr),
        om_over_om_cr: reduction(c.om_over_om_cr, r.om_over_om_cr),
        p_over_p_cr: both(c.p_over_p_cr, r.p_over_p_cr),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_ii_reductions() {
        // Table II, 0.5 g: deck acceleration 0.99 g → 0.36 g is a 64 % reduction (63.6).
        assert!((reduction(0.99, 0.36).unwrap() - 63.636363636363).abs() < 1e-9);
        assert_eq!(reduction(0.0, 1.0), None);
    }
}
