//! # rocking
//!
//! Nonlinear earthquake response of rocking structures: the rocking A-frame pier of Chen,
//! Liao, Lee & Wang (2006) with its elastic sticking phase, uplift, rocking with the axial
//! deformation of the supporting leg, impacts and overturning; its fixed-base
//! ("conventional") twin; and the Housner rigid block.
//!
//! SI units throughout (m, s, kg, N, rad). This crate does no I/O.
//!
//! ```
//! use rocking::prelude::*;
//! // The Table I scaled model, rigid, linear law: free rocking from 0.32 θcr.
//! let frame = AFrame::new(2.0, 0.32, 1.789e4, 171.2).unwrap();
//! let analysis = Analysis { kind: Kind::Rigid, law: Law::Linear, ..Analysis::default() };
//! let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
//! let theta0 = 0.32 * frame.theta_cr();
//! let summary = simulate(&sys, &Quiet, Initial::Free { theta0 }, 60.0, &mut NoHistory).unwrap();
//! // docs/model.md#cf-linear-rocking: it comes to rest at t∞ = 13.968599702621 s.
//! let Outcome::AtRest { t } = summary.outcome else { panic!() };
//! // The 1e-9 rad/s rest threshold cuts the geometric series about 5e-8 s early.
//! assert!((t - 13.968599702621).abs() < 1e-7);
//! ```

pub mod analysis;
pub mod calibrate;
pub mod dynamics;
pub mod error;
pub mod excitation;
pub mod identify;
pub mod integrator;
pub mod model;
pub mod samples;
pub mod similitude;
pub mod units;

pub use error::{ErrorKind, Kinded, ModelError, Parameter, SimError};

/// The names most programs need.
pub mod prelude {
    pub use crate::analysis::{simulate, EventRecord, History, Initial, NoHistory, Observer, Outcome, Summary};
    pub use crate::dynamics::{EventKind, Phase, Sample, Side, System};
    pub use crate::excitation::{GroundMotion, Harmonic, Pulse, PulseShape, Quiet, Record, WithVertical};
    pub use crate::model::{AFrame, Analysis, Block, Damping, Kind, Law, OverturnAngle, Restitution, Structure};
}
