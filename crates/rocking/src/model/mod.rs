//! Structures and analysis options: what is analysed and how.

pub mod aframe;
pub mod block;
pub mod names;
pub mod restitution;
pub mod static_load;

pub use aframe::AFrame;
pub use block::Block;
pub(crate) use names::by_name;
pub use names::{ParseRestitutionError, UnknownName};
pub use restitution::Restitution;

use crate::error::{positive, ModelError, Parameter};

/// A structure that can rock.
#[derive(Debug, Clone, PartialEq)]
pub enum Structure {
    /// The A-frame pier of the paper.
    AFrame(AFrame),
    /// The Housner rectangular rigid block.
    Block(Block),
}

impl Structure {
    /// g \[m/s²\].
    pub fn gravity(&self) -> f64 {
        match self {
            Structure::AFrame(f) => f.gravity,
            Structure::Block(b) => b.gravity,
        }
    }
    /// The normalising angle θcr \[rad\]: atan(b/h) of the A-frame, α of the block.
    pub fn theta_cr(&self) -> f64 {
        match self {
            Structure::AFrame(f) => f.theta_cr(),
            Structure::Block(b) => b.alpha(),
        }
    }
    /// The total mass M \[kg\]: (W + 2P)/g of the A-frame, m of the block.
    pub fn total_mass(&self) -> f64 {
        match self {
            Structure::AFrame(f) => f.total_mass(),
            Structure::Block(b) => b.mass,
        }
    }
    /// The static overturning angle α \[rad\] (centre of mass over the pivot).
    pub fn alpha(&self) -> f64 {
        match self {
            Structure::AFrame(f) => f.alpha(),
            Structure::Block(b) => b.alpha(),
        }
    }
    /// Checks every field against its documented range.
    pub fn validate(&self) -> Result<(), ModelError> {
        match self {
            Structure::AFrame(f) => f.validate(),
            Structure::Block(b) => b.validate(),
        }
    }
    /// The momentum-consistent restitution γ = 1 − 2Mb²/I_o \[-\].
    pub fn restitution_momentum(&self) -> f64 {
        match self {
            Structure::AFrame(f) => restitution::momentum(f.total_mass(), f.half_width, f.i_o()),
            Structure::Block(b) => restitution::momentum(b.mass, b.half_width, b.i_o()),
        }
    }
    /// Whether the momentum rule's γ is ≤ 0, so that an impact ends the rocking
    /// (docs/model.md#restitution-nonpositive).
    pub fn momentum_rule_ends_rocking(&self) -> bool {
        restitution::ends_rocking(self.restitution_momentum())
    }
    /// The paper's Eq. (9) as printed \[-\]; `None` for a block.
    pub fn restitution_paper(&self) -> Option<f64> {
        match self {
            Structure::AFrame(f) => Some(restitution::paper_eq9(
                f.deck_weight,
                f.column_weight,
                f.height,
                f.half_width,
            )),
            Structure::Block(_) => None,
        }
    }
}

/// Which model of the pier is analysed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kind {
    /// Elastic sticking (2-DOF, Eq. 2) ↔ rocking θ with the axial DOF v of the supporting
    /// leg (default).
    #[default]
    Flexible,
    /// Rigid frame: at rest ↔ rocking.
    Rigid,
    /// The conventional fixed-base twin: Eq. 2 only; feet never lift.
    Fixed,
}

impl Kind {
    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Flexible => "flexible",
            Kind::Rigid => "rigid",
            Kind::Fixed => "fixed",
        }
    }
}

/// The rocking equation of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Law {
    /// Exact rigid-body rotation, corrected Eq. (4a) (default).
    #[default]
    Nonlinear,
    /// The paper's Eq. (5): constant moments taken at θ = 0.
    Linear,
    /// Housner's first-order linearised law θ̈ = −p²[σ(α − |θ|) + ẍg/g] (blocks only).
    Housner,
}

impl Law {
    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Law::Nonlinear => "nonlinear",
            Law::Linear => "linear",
            Law::Housner => "housner",
        }
    }
}

/// When the structure is taken to have overturned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OverturnAngle {
    /// As the rocking literature defines it (Zhang & Makris 2001; default): the motion goes
    /// on past α with the same equations. Overturned when |θ| reaches π/2, or when the
    /// ground is at rest for good and the exact energy test of the free rotation says it
    /// falls (moving outward with energy at or above the potential at α, or beyond α without
    /// the energy to come back).
    #[default]
    Fall,
    /// α: overturned the moment the centre of mass is over the pivot (conservative).
    Alpha,
    /// The paper's θcr = atan(b/h) (conservative).
    ThetaCr,
}

impl OverturnAngle {
    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            OverturnAngle::Fall => "fall",
            OverturnAngle::Alpha => "alpha",
            OverturnAngle::ThetaCr => "theta-cr",
        }
    }
}

/// Modal damping ratios \[-\], each finite and in [0, 1); default 0 (the paper identified
/// 1.96 % in sticking).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Damping {
    /// ζ1 of the horizontal sticking mode (C_p1 = 2ζ1 Ms ω1).
    pub sticking_horizontal: f64,
    /// ζ2 of the vertical sticking mode (C_p2 = 2ζ2 Ms ω2).
    pub sticking_vertical: f64,
    /// ζv of the axial mode of the rocking phase (C_pr = 2ζv mv ωv).
    pub rocking_axial: f64,
}

impl Damping {
    /// Checks every ratio against [0, 1).
    pub fn validate(&self) -> Result<(), ModelError> {
        for (name, z) in [
            ("damping.sticking_horizontal", self.sticking_horizontal),
            ("damping.sticking_vertical", self.sticking_vertical),
            ("damping.rocking_axial", self.rocking_axial),
        ] {
            if !(z.is_finite() && (0.0..1.0).contains(&z)) {
                return Err(ModelError::out_of_range(
                    Parameter::analysis(name),
                    z,
                    "a damping ratio in [0, 1)",
                ));
            }
        }
        Ok(())
    }
}

/// How the structure is analysed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Analysis {
    /// Model of the pier (default `flexible`).
    pub kind: Kind,
    /// Rocking law (default `nonlinear`).
    pub law: Law,
    /// Coefficient of restitution (default `momentum`).
    pub restitution: Restitution,
    /// Overturning criterion (default `fall`).
    pub overturn_angle: OverturnAngle,
    /// Time step dt \[s\], finite, > 0; default 0.0025 (the paper's), which is not converged
    /// for the elastic kinds: [`crate::analysis::timestep::auto_dt`] chooses one that is.
    pub dt: f64,
    /// Modal damping ratios (default 0).
    pub damping: Damping,
}

impl Default for Analysis {
    fn default() -> Self {
        Analysis {
            kind: Kind::Flexible,
            law: Law::Nonlinear,
            restitution: Restitution::Momentum,
            overturn_angle: OverturnAngle::Fall,
            dt: 0.0025,
            damping: Damping::default(),
        }
    }
}

impl Analysis {
    /// Checks the numeric fields against their ranges.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive(Parameter::analysis("dt"), self.dt, "a finite number > 0 [s]")?;
        if let Restitution::Value(v) = self.restitution {
            Restitution::value(v)?;
        }
        self.damping.validate()
    }
}
