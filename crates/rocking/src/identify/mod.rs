//! System identification from measured signals: single-input single-output ARX models
//! fitted by least squares (their poles as modal frequencies and damping ratios, the order
//! chosen by an information criterion, the estimate over sliding windows), and the
//! coefficient of restitution from a free-rocking record.
//!
//! Everything here works on sampled signals in memory, in SI units; reading the files is
//! `rocking-io`'s work.

pub mod alternation;
pub mod arx;
pub mod chain;
pub mod error;
pub mod halfcycle;
pub mod lsq;
pub mod modes;
pub mod order;
pub mod polyfit;
pub mod prefilter;
pub mod quality;
pub mod restitution;
pub mod rotation;
pub mod signal;
pub mod windows;

pub use arx::{fit_arx, ArxFit, ArxOrder};
pub use error::IdentifyError;
pub use modes::{Mode, ModeFlag};
pub use order::{select_order, Candidate, Criterion, OrderSelection};
pub use restitution::{identify_restitution, Impact, Missed, RestitutionEstimate, Signal};
pub use windows::{sliding_windows, WindowEstimate};
