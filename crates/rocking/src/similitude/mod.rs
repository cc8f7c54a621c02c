//! Similitude between a prototype and its scale model (Buckingham's Π theorem): the
//! dimensional matrix of the pier's variables, its null space (the Π groups), the scale
//! factors that follow from a chosen length, acceleration and stress scale, the scaled
//! model, and the distortions where a quantity cannot follow its scale.

pub mod dimensions;
pub mod scale;

pub use dimensions::{pi_groups, Dim, PiGroup, Variable, VARIABLES};
pub use scale::{scale_frame, Distortion, Materials, ScaleFactors, Scaled, Scales};
