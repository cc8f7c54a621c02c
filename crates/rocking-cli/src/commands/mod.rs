//! The commands.

mod calibrate;
mod compare;
mod identify;
mod info;
mod preset;
mod record_info;
mod restitution;
mod scale;
mod simulate;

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
        Command::Identify(a) => identify::run(&a),
        Command::Calibrate(a) => calibrate::run(&a),
        Command::Scale(a) => scale::run(&a),
    }
}
