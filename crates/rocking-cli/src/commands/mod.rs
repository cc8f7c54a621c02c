//! The commands.

mod arx_warnings;
mod calibrate;
mod compare;
mod compare_motion;
mod compare_print;
mod demo;
mod demo_vertical;
mod excitation;
mod fragility;
mod identify;
mod identify_restitution;
mod info;
mod merge;
mod plot;
mod preset;
mod record_info;
mod record_spectrum;
mod report;
mod restitution;
mod scale;
mod simulate;
mod spectrum;
mod sweep;
mod sweep_channels;
mod sweep_plan;
mod sweep_vertical;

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
        Command::Plot(a) => plot::run(&a),
        Command::Report(a) => report::run(&a),
        Command::Demo(a) => demo::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Merge(a) => merge::run(&a),
        Command::Spectrum(a) => spectrum::run(&a),
        Command::Fragility(a) => fragility::run(&a),
        Command::Identify(a) => identify::run(&a),
        Command::Calibrate(a) => calibrate::run(&a),
        Command::Scale(a) => scale::run(&a),
    }
}

/// The command line as typed, for the outputs' records (arguments with spaces quoted).
pub fn command_line() -> String {
    std::env::args()
        .map(|a| {
            if a.contains(char::is_whitespace) {
                format!("'{a}'")
            } else {
                a
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}
