//! `rocking`: nonlinear earthquake response of rocking structures, from the command line.
//!
//! Exit status: 0 on success (overturning is an outcome, so it is a success), 2 on bad
//! input (a one-line error naming what is wrong), 1 when a computation or a write failed.

mod args;
mod commands;
mod error;
mod model_source;
mod motion;
mod timestep;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", error::one_line(&e));
            ExitCode::from(error::exit_code(&e))
        }
    }
}
