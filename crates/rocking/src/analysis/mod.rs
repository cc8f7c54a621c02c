//! Analyses: the shared simulation loop, why a run ended, what it found.

pub mod alpha;
mod bounds;
pub mod compare;
pub mod convergence;
pub mod decimate;
pub mod fragility;
pub mod grid;
pub mod observer;
pub mod outcome;
pub mod range;
pub mod simulate;
pub mod spectrum;
pub mod summary;
pub mod sweep;
pub mod timestep;

pub use alpha::AlphaPassage;
pub use compare::{compare, fixed_twin, reductions, Level, Reductions, Twin, TwinRun};
pub use decimate::EveryNth;
pub use grid::{Grid, Shard};
pub use observer::{EventRecord, History, NoHistory, Observer};
pub use outcome::Outcome;
pub use simulate::{simulate, Initial};
pub use summary::{Peaks, Stats, Summary};
pub use sweep::{sweep, sweep_in_order};
pub use timestep::{auto_dt, AutoStep, ExcitationScales};
