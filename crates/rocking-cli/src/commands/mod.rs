//! The commands.

mod compare;
mod fragility;
mod info;
mod merge;
mod preset;
mod record_info;
mod restitution;
mod simulate;
mod spectrum;
mod sweep;
mod sweep_plan;

use crate::args::{Cli, Command};
use anyhow::Result;

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Info(a) => info::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Restitution(a) => restitution::run(&a),
        Command::Preset(a) => preset::run(&a),
        Command::RecordInfo(a) => record_info::run(&a),
        Command::Compare(a) => compare::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Merge(a) => merge::run(&a),
        Command::Spectrum(a) => spectrum::run(&a),
        Command::Fragility(a) => fragility::run(&a),
    }
}
