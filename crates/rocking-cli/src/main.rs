//! `rocking`: nonlinear earthquake response of rocking structures, from the command line.
//!
//! Exit status: 0 on success (overturning is an outcome, so it is a success), 2 on bad
//! input (a one-line error naming what is wrong), 1 when a computation or a write failed.

mod applies;
mod args;
mod budget;
mod commands;
mod error;
mod history;
mod model_source;
mod motion;
mod outdir;
mod progress;
mod range;
mod show;
mod timestep;
mod vertical;

use clap::Parser;
use std::process::ExitCode;

/// A closed stdout (`rocking … | head`) ends the program quietly, as it does other Unix
/// tools (status 141, killed by SIGPIPE), instead of a panic in `println!`. Every file is
/// complete before the commands print to stdout.
fn default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE, before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    default_sigpipe();
    let cli = args::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", error::one_line(&e));
            ExitCode::from(error::exit_code(&e))
        }
    }
}
