//! The size check before a run: how many steps it takes and how much it writes, refused
//! above a limit unless the user asks for it.

use crate::error::bad;
use anyhow::Result;
use clap::Args;

/// The most steps a command takes without `--max-steps` or `--force` (about 25 s of a
/// flexible run on one core).
pub const MAX_STEPS: f64 = 1e8;
/// The most bytes a command writes without `--force` (2 GB).
pub const MAX_BYTES: f64 = 2e9;

/// Options that lift the size check.
#[derive(Debug, Args, Clone, Copy, Default)]
pub struct BudgetArgs {
    /// The most time steps the command may take, all runs together (default 1e8).
    #[arg(long, value_name = "N")]
    pub max_steps: Option<u64>,
    /// Run however many steps it takes and however large the output grows.
    #[arg(long)]
    pub force: bool,
}

/// What a command is about to do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Time steps of all runs together.
    pub steps: f64,
    /// Bytes written (0 without `--out`).
    pub bytes: f64,
    /// The number of runs the command starts (a comparison runs two a level).
    pub runs: usize,
}

impl Estimate {
    /// `runs` runs of `duration` \[s\] at `dt` \[s\], each writing `row_bytes` for every
    /// `every`-th grid row (0 bytes without output).
    pub fn new(runs: usize, duration: f64, dt: f64, row_bytes: f64, every: u64) -> Self {
        let per_run = (duration / dt).ceil();
        let steps = per_run * runs as f64;
        let rows = steps / every.max(1) as f64;
        Estimate {
            steps,
            bytes: rows * row_bytes,
            runs,
        }
    }
}

/// A count: whole below a million, else three decimals and an exponent.
fn count(x: f64) -> String {
    if x < 1e6 {
        format!("{x:.0}")
    } else {
        format!("{x:.3e}")
    }
}

fn human_bytes(b: f64) -> String {
    if b >= 1e9 {
        format!("{:.1} GB", b / 1e9)
    } else {
        format!("{:.0} MB", b / 1e6)
    }
}

/// Refuses the run when it is over the limits and the options do not lift them.
pub fn check(e: &Estimate, a: &BudgetArgs, what: &str) -> Result<()> {
    if a.force {
        return Ok(());
    }
    let limit = a.max_steps.map_or(MAX_STEPS, |n| n as f64);
    let runs = if e.runs > 1 {
        format!(" ({} runs)", e.runs)
    } else {
        String::new()
    };
    if e.steps.is_nan() || e.steps > limit {
        return Err(bad(format!(
            "{what} would take {} time steps{runs}, more than the limit of {}: shorten it, use a larger --dt, or give --max-steps N or --force",
            count(e.steps),
            count(limit)
        )));
    }
    if e.bytes.is_nan() || e.bytes > MAX_BYTES {
        return Err(bad(format!(
            "{what} would write about {} of history, more than the limit of {}: use --history-every N or --history-columns, or give --force",
            human_bytes(e.bytes),
            human_bytes(MAX_BYTES)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_billion_seconds_is_refused_and_force_lifts_it() {
        let e = Estimate::new(1, 1e9, 0.0025, 0.0, 1);
        assert_eq!(e.steps, 4e11);
        assert!(check(&e, &BudgetArgs::default(), "the run").is_err());
        let force = BudgetArgs {
            force: true,
            ..BudgetArgs::default()
        };
        assert!(check(&e, &force, "the run").is_ok());
        let more = BudgetArgs {
            max_steps: Some(400_000_000_000),
            force: false,
        };
        assert!(check(&e, &more, "the run").is_ok());
    }

    #[test]
    fn output_size_counts_every_nth_row() {
        // 1e7 steps × 200 B = 2 GB: at the limit; every 2nd row halves it.
        let e = Estimate::new(1, 2.5e4, 0.0025, 200.0, 1);
        assert!((e.bytes - 2e9).abs() < 1.0);
        assert!(Estimate::new(1, 2.6e4, 0.0025, 200.0, 2).bytes < 2e9);
    }
}
