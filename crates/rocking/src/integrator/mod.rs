//! Numerical integration, independent of any structure: one Runge-Kutta-Nyström step and
//! the location of events inside a step. Nothing here knows about rocking.

pub mod event;
pub mod rkn;

pub use event::{locate, Located};
pub use rkn::{rkn4_step, rkn4_step_stages, Step};
