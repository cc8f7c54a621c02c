//! Equations of motion, events and state maps of the rocking pier and the block.
//!
//! [`System`] compiles a structure and its analysis options into the constants the
//! equations need, once; every function of a state is then a pure function of
//! (phase, state, ground acceleration).

pub mod fall;
mod ground;
pub(crate) mod peak_bound;
pub mod phase;
pub mod reaction;
pub mod response;
pub mod rocking;
pub mod sticking;
#[cfg(test)]
pub(crate) mod test_frames;
pub mod transitions;
mod trig;

pub(crate) use trig::TrigCache;

pub use ground::{GroundAccel, Hv};
pub use phase::{Phase, Side, State};
pub use response::Sample;
pub use transitions::EventKind;
pub(crate) use transitions::StepEvent;

use crate::error::{ModelError, Parameter, Shape};
use crate::model::aframe::STIFFNESS_GIVEN_BY;
use crate::model::{AFrame, Analysis, Block, Kind, Law, OverturnAngle, Restitution, Structure};
use rocking::{Axial, Rotation};
use sticking::Sticking;

/// A structure and its analysis options, compiled into the constants of the equations.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    structure: Structure,
    analysis: Analysis,
    /// g \[m/s²\].
    pub(crate) g: f64,
    /// The constants of the rigid rotation under the analysis' law (docs/model.md#rocking).
    pub(crate) rotation: Rotation,
    /// Present for the flexible and fixed kinds.
    pub(crate) sticking: Option<Sticking>,
    /// Present for the flexible kind.
    pub(crate) axial: Option<Axial>,
    /// γ \[-\].
    pub(crate) gamma: f64,
    /// Whether γ ≤ 0, so that every impact ends the rocking with θ̇⁺ = 0: the flexible frame
    /// sticks, a rigid structure comes to rest (docs/model.md#restitution-nonpositive).
    pub(crate) impact_ends_rocking: bool,
    /// Overturning angle θ_ov \[rad\]: α, θcr, or π/2 for the `fall` criterion.
    pub(crate) theta_ov: f64,
    /// α \[rad\].
    pub(crate) alpha: f64,
    /// Whether the `fall` criterion is used (the energy test once the ground is at rest).
    pub(crate) fall: bool,
    /// 1/θ_ov \[1/rad\]: the overturn function's normalisation (docs/model.md#events).
    pub(crate) inv_theta_ov: f64,
    /// The impact function's normalisation \[1/rad\]: 1/θ_ov, or 1/α for the `fall`
    /// criterion (docs/model.md#events).
    pub(crate) inv_theta_impact: f64,
    /// 1/a_up \[s²/m\]: the rigid uplift functions' normalisation (docs/model.md#events).
    pub(crate) inv_a_up: f64,
    /// 1/u_c \[1/m\], 0 for a rigid frame: the elastic uplift functions' normalisation
    /// (docs/model.md#events).
    pub(crate) inv_u_c: f64,
    /// Uplift acceleration of the rigid model from rest a_up \[m/s²\]: g tan α, or g α
    /// (Housner) (docs/model.md#uplift).
    pub(crate) a_up_rigid: f64,
    /// Distance from a foot to the reference point (the output point: the A-frame's apex,
    /// the block's centre of mass) \[m\]: R = √(h² + b²), the column length, or the block's
    /// half-diagonal (docs/model.md#outputs, docs/model.md#block). In rocking the
    /// supporting leg's length is L = R + v.
    pub(crate) ref_point_distance: f64,
    /// Angle from the vertical of the line from a foot to the reference point, at rest
    /// \[rad\]: θcr = atan(b/h) for the A-frame, α for the block; in rocking the angle is
    /// φ = φ0 − σθ (docs/model.md#outputs).
    pub(crate) ref_point_angle: f64,
    /// (sin φ0, cos φ0) \[-\] of φ0, the `ref_point_angle` (docs/model.md#outputs).
    pub(crate) ref_point_angle_sin_cos: (f64, f64),
    /// Height of the reference point above the feet at rest \[m\]: h for the A-frame, the
    /// half-height for the block (docs/model.md#outputs).
    pub(crate) ref_point_height: f64,
    /// Half-width b \[m\]: from the axis to a foot, the rocking centre
    /// (docs/model.md#conventions).
    pub(crate) half_width: f64,
    /// θcr \[rad\] for normalisation.
    pub(crate) theta_cr: f64,
    /// OM_cr \[N·m\]: (W + 2P)b, or m g b for the block (docs/model.md#constants).
    pub(crate) om_cr: f64,
    /// M y_c \[kg·m\]: the total mass times the height of the centre of mass, (W + P)h/g
    /// for the A-frame, m h for the block; the moment at rest is OM = −M y_c ẍg
    /// (docs/model.md#constants, docs/model.md#outputs).
    pub(crate) mass_times_cm_height: f64,
    /// The elastic A-frame's constants (flexible and fixed kinds).
    pub(crate) flex: Option<FlexConstants>,
    /// The constants of the ground's reaction (docs/model.md#reactions).
    pub(crate) reaction: reaction::ReactionConstants,
}

/// Constants of the elastic A-frame (docs/model.md#constants).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FlexConstants {
    /// u_c = N0/k = (W + 2P)/(2kc) \[m\]: the foot-end deformation that empties a column,
    /// the uplift threshold (docs/model.md#uplift).
    pub u_c: f64,
    /// u_s = (W + P)/(2kc) \[m\]: the static shortening of a column at the apex
    /// (docs/model.md#uplift-map).
    pub u_s: f64,
    /// u_s/c \[m\]: the apex's drop at rest, u2's offset while rocking (docs/model.md#outputs).
    pub u_s_over_c: f64,
    /// k = EA/R \[N/m\]: the axial stiffness of one column (docs/model.md#conventions).
    pub k: f64,
    /// N0 = (W + 2P)/(2c) \[N\]: the static axial force of each column at its foot.
    pub n0: f64,
    /// v_land = Pc/(2k) \[m\]: the elongation of a column that has just landed
    /// (docs/model.md#impact-outcome).
    pub v_land: f64,
    /// P \[N\]: the weight of one column (docs/model.md#conventions).
    pub column_weight: f64,
    /// ω1 = √(K1/Ms) \[rad/s\]: the horizontal sticking frequency (0 without it).
    pub omega1: f64,
    /// ω2 = √(K2/Ms) \[rad/s\]: the vertical sticking frequency (0 without it).
    pub omega2: f64,
    /// h \[m\]: the height of the apex above the feet (docs/model.md#conventions).
    pub height: f64,
    /// s = sin θcr = b/R \[-\] (docs/model.md#conventions).
    pub sin_theta_cr: f64,
    /// c = cos θcr = h/R \[-\] (docs/model.md#conventions).
    pub cos_theta_cr: f64,
    /// P_cr \[N\]: the axial capacity of one column, if given (docs/model.md#normalisation).
    pub capacity: Option<f64>,
    /// τ1 = C1/(2ks) \[s\]: the columns' share of the horizontal modal damping force per unit
    /// k, on u̇1; 0 undamped (docs/model.md#outputs).
    pub damping_lag_u1: f64,
    /// τ2 = C2/(2kc) \[s\]: the same for the vertical mode, on u̇2; 0 undamped
    /// (docs/model.md#outputs).
    pub damping_lag_u2: f64,
    /// (u_c − u_s)/g \[s²\]: under a vertical ground acceleration a_v the foot-end
    /// deformation that empties a column is u_c + a_v (u_c − u_s)/g, the columns' own weight
    /// that reaches the feet without straining the Ritz field (docs/model.md#vertical-sticking).
    pub direct_per_av: f64,
}

impl FlexConstants {
    /// The sticking frame's total foot-end deformations (e_L, e_R) \[m\] at (u1, u2) = `q`,
    /// (u̇1, u̇2) = `qd`: `e_L = d_L + τ1 u̇1 + τ2 u̇2`, `e_R = d_R − τ1 u̇1 + τ2 u̇2`, so that the
    /// total column forces, damping included, are `N_j = k(u_c − e_j)` (docs/model.md#outputs),
    /// and a foot lifts when its e_j reaches u_c (docs/model.md#uplift). Undamped, e_j = d_j
    /// to the bit.
    #[inline(always)]
    pub fn foot_deformations(&self, q: &[f64; 2], qd: &[f64; 2]) -> (f64, f64) {
        let (s, c) = (self.sin_theta_cr, self.cos_theta_cr);
        let (x1, x2) = (self.damping_lag_u1 * qd[0], self.damping_lag_u2 * qd[1]);
        (q[0] * s + q[1] * c + x1 + x2, -q[0] * s + q[1] * c - x1 + x2)
    }

    /// The foot-end deformation that empties a column under `ag` \[m\]: u_c, or
    /// u_c + a_v (u_c − u_s)/g with a vertical component (docs/model.md#vertical-sticking).
    #[inline(always)]
    pub fn emptying<A: GroundAccel>(&self, ag: A) -> f64 {
        if A::VERTICAL {
            self.u_c + ag.v() * self.direct_per_av
        } else {
            self.u_c
        }
    }
}

/// The equations of motion of one phase, q̈ = f(ẍg, q, q̇): the simulation loop is
/// compiled once for each, so that the phase is not tested inside the integrator.
pub(crate) trait Rhs {
    /// q̈ for ground acceleration `ag` \[m/s²\].
    fn accel<A: GroundAccel>(&self, ag: A, q: &[f64; 2], qd: &[f64; 2], trig: &TrigCache) -> [f64; 2];
    /// Whether q̈ does not depend on q̇ (no damping in these equations): RKN4 then skips k3.
    fn velocity_free(&self) -> bool;
    /// q̈ at the position `q` of an evaluation that gave `at_q`, with other velocities `qd`
    /// (RKN4's k3 at k2's position): the components that do not depend on q̇ are `at_q`'s.
    #[inline(always)]
    fn accel_again<A: GroundAccel>(
        &self,
        ag: A,
        q: &[f64; 2],
        qd: &[f64; 2],
        _at_q: &[f64; 2],
        trig: &TrigCache,
    ) -> [f64; 2] {
        self.accel(ag, q, qd, trig)
    }
    /// σ = ±1 of the side rocked on, for a rocking phase's equations (None for the others):
    /// the loop compiled for them knows the phase's events without testing the phase.
    #[inline(always)]
    fn rocking_sigma(&self) -> Option<f64> {
        None
    }
}

/// How a loop compiled for one phase computes its output sample (docs/model.md#outputs):
/// by default [`System::sample_cached`], which tests the phase and the structure's parts.
pub(crate) trait Sampler {
    /// The output sample of `state` at t \[s\] under ẍg = `ag` \[m/s²\], with q̈ = `acc`.
    #[inline(always)]
    fn sample<A: GroundAccel>(
        &self,
        sys: &System,
        (t, ag): (f64, A),
        state: &State,
        acc: &[f64; 2],
        trig: &TrigCache,
    ) -> Sample {
        sys.sample_cached(t, ag, state, acc, trig)
    }
    /// σ where this sampler's rows are rigid rocking samples ([`System::rigid_rocking_sample`])
    /// worth bounding ([`peak_bound`]) before they are built, None otherwise.
    #[inline(always)]
    fn rigid_rocking_sigma(&self, _sys: &System) -> Option<f64> {
        None
    }
}

/// Any phase: the sample of [`System::sample_cached`].
pub(crate) struct AnyPhase;

impl Sampler for AnyPhase {}
impl Sampler for StickRhs<'_> {}
impl Sampler for Still {}

impl Sampler for RockRhs<'_> {
    /// A rigid frame or block rocking (no axial DOF, a constant in the rigid kind's loop):
    /// the exact-geometry sample without the terms in v, v̇ and v̈, which are zero there; the
    /// flexible frame's without testing the phase.
    #[inline(always)]
    fn sample<A: GroundAccel>(
        &self,
        sys: &System,
        (t, ag): (f64, A),
        state: &State,
        acc: &[f64; 2],
        trig: &TrigCache,
    ) -> Sample {
        match self.flexible(sys) {
            Some(parts) => sys.flexible_rocking_sample(self.sigma, parts, (t, ag), state, acc, trig),
            None => {
                // Under the linear and Housner laws the equations ask no sine: by libm, so that
                // the row does not depend on which rows were built before (a run that skips
                // rows, `Observer::wants_samples`, gives the same bits).
                let x = self.sigma * state.q[0];
                let sc = if self.law == Law::Nonlinear {
                    trig.sin_cos(x)
                } else {
                    libm::sincos(x)
                };
                sys.rigid_rocking_sample(self.sigma, (t, ag), state, acc, sc)
            }
        }
    }
    /// Under the nonlinear law the row's sin σθ is the equations' own, and the row costs
    /// less than its bound: only the linear and Housner laws' rows are bounded.
    #[inline(always)]
    fn rigid_rocking_sigma(&self, sys: &System) -> Option<f64> {
        (self.flexible(sys).is_none() && self.law != Law::Nonlinear).then_some(self.sigma)
    }
}

impl<'a> RockRhs<'a> {
    /// The flexible frame's axial DOF and elastic constants, where these equations have
    /// both (the flexible kind); None for a rigid frame or block.
    #[inline(always)]
    fn flexible<'s>(&self, sys: &'s System) -> Option<(&'a Axial, &'s FlexConstants)> {
        match (self.axial, &sys.flex) {
            (Some(ax), Some(f)) => Some((ax, f)),
            _ => None,
        }
    }

    /// (sin σθ, cos σθ) for the equations at θ = `theta` \[rad\]: from `trig` under the
    /// nonlinear law, (0, 1) under the linear and Housner laws, which ask for none.
    #[inline(always)]
    fn equations_sin_cos(&self, theta: f64, trig: &TrigCache) -> (f64, f64) {
        if self.law == Law::Nonlinear {
            trig.sin_cos(self.sigma * theta)
        } else {
            (0.0, 1.0)
        }
    }
}

/// Sticking (Eq. 2), or nothing for a rigid structure.
pub(crate) struct StickRhs<'a>(Option<&'a Sticking>);

impl Rhs for StickRhs<'_> {
    #[inline(always)]
    fn accel<A: GroundAccel>(&self, ag: A, q: &[f64; 2], qd: &[f64; 2], _trig: &TrigCache) -> [f64; 2] {
        match self.0 {
            Some(s) => s.accel(ag, q, qd),
            None => [0.0, 0.0],
        }
    }
    #[inline(always)]
    fn velocity_free(&self) -> bool {
        self.0.is_none_or(|s| s.c1 == 0.0 && s.c2 == 0.0)
    }
}

/// Rocking on one side: the rotation and, for the flexible frame, the axial DOF.
pub(crate) struct RockRhs<'a> {
    sigma: f64,
    /// The rotation's law, the same as `rotation.law`: built from a constant in the loop
    /// ([`System::rock_rhs_as`]), so that each law's equations are compiled without a test
    /// of the law, and without trigonometry for the linear and Housner laws.
    law: Law,
    rotation: &'a Rotation,
    axial: Option<&'a Axial>,
}

impl Rhs for RockRhs<'_> {
    #[inline(always)]
    fn accel<A: GroundAccel>(&self, ag: A, q: &[f64; 2], qd: &[f64; 2], trig: &TrigCache) -> [f64; 2] {
        let sigma = self.sigma;
        let sc = self.equations_sin_cos(q[0], trig);
        let th = self.rotation.accel_by(self.law, sigma, q[0], ag, sc);
        let vdd = match self.axial {
            Some(a) => a.accel(sigma, q[1], qd[1], ag, a.phi(sc)),
            None => 0.0,
        };
        [th, vdd]
    }
    /// θ̈ depends on θ alone: k2's is kept, v̈ is evaluated with the new v̇.
    #[inline(always)]
    fn accel_again<A: GroundAccel>(
        &self,
        ag: A,
        q: &[f64; 2],
        qd: &[f64; 2],
        at_q: &[f64; 2],
        trig: &TrigCache,
    ) -> [f64; 2] {
        let vdd = match self.axial {
            Some(a) => a.accel(self.sigma, q[1], qd[1], ag, a.phi(self.equations_sin_cos(q[0], trig))),
            None => 0.0,
        };
        [at_q[0], vdd]
    }
    #[inline(always)]
    fn velocity_free(&self) -> bool {
        self.axial.is_none_or(|a| a.cv == 0.0)
    }
    #[inline(always)]
    fn rocking_sigma(&self) -> Option<f64> {
        Some(self.sigma)
    }
}

/// At rest or overturned: nothing moves.
pub(crate) struct Still;

impl Rhs for Still {
    #[inline(always)]
    fn accel<A: GroundAccel>(&self, _ag: A, _q: &[f64; 2], _qd: &[f64; 2], _trig: &TrigCache) -> [f64; 2] {
        [0.0, 0.0]
    }
    #[inline(always)]
    fn velocity_free(&self) -> bool {
        true
    }
}

/// Threshold on |θ̇⁺| below which a rigid impact ends in rest \[rad/s\] (docs/model.md#rigid-rest).
pub const REST_THETA_DOT: f64 = 1e-9;

/// The rigid body's constants that the rotation, the outputs and the uplift use, named
/// for what they are (each structure has its own constructor).
struct RigidBody {
    /// M b \[kg·m\]: the total mass times the half-width, OM_cr/g, the static moment of the
    /// weights about a foot per unit g (docs/model.md#rocking-nonlinear).
    mass_times_half_width: f64,
    /// M y_c \[kg·m\]: the total mass times the height of the centre of mass, the static
    /// moment of the horizontal inertia about a foot (docs/model.md#rocking-nonlinear).
    mass_times_cm_height: f64,
    /// M R_cm \[kg·m\]: the total mass times the distance from a foot to the centre of mass
    /// (docs/model.md#constants).
    mass_times_cm_distance: f64,
    /// I_o \[kg·m²\]: the moment of inertia about a foot (docs/model.md#constants).
    inertia_about_foot: f64,
    /// Distance from a foot to the reference point (apex, or the block's centre) \[m\]
    /// (docs/model.md#outputs).
    ref_point_distance: f64,
    /// Angle of that point from the vertical at rest \[rad\] (docs/model.md#outputs).
    ref_point_angle: f64,
    /// Height of that point \[m\] (docs/model.md#outputs).
    ref_point_height: f64,
    /// Half-width b \[m\] (docs/model.md#conventions).
    half_width: f64,
    /// OM_cr \[N·m\] (docs/model.md#constants).
    om_cr: f64,
}

impl RigidBody {
    /// The A-frame's: the reference point is the apex (the deck).
    fn of_frame(f: &AFrame) -> Self {
        let g = f.gravity;
        RigidBody {
            mass_times_half_width: f.om_cr() / g,
            mass_times_cm_height: (f.deck_weight + f.column_weight) * f.height / g,
            mass_times_cm_distance: f.total_mass() * f.r_cm(),
            inertia_about_foot: f.i_o(),
            ref_point_distance: f.r(),
            ref_point_angle: f.theta_cr(),
            ref_point_height: f.height,
            half_width: f.half_width,
            om_cr: f.om_cr(),
        }
    }

    /// The block's: the reference point is its centre of mass.
    fn of_block(bl: &Block) -> Self {
        RigidBody {
            mass_times_half_width: bl.mass * bl.half_width,
            mass_times_cm_height: bl.mass * bl.half_height,
            mass_times_cm_distance: bl.mass * bl.r(),
            inertia_about_foot: bl.i_o(),
            ref_point_distance: bl.r(),
            ref_point_angle: bl.alpha(),
            ref_point_height: bl.half_height,
            half_width: bl.half_width,
            om_cr: bl.om_cr(),
        }
    }

    fn of(structure: &Structure) -> Self {
        match structure {
            Structure::AFrame(f) => Self::of_frame(f),
            Structure::Block(bl) => Self::of_block(bl),
        }
    }

    /// The rotation's constants under `law` (docs/model.md#rocking).
    fn rotation(&self, law: Law, alpha: f64, g: f64) -> Rotation {
        Rotation {
            law,
            gravity_cos_coeff: self.mass_times_half_width * g / self.inertia_about_foot,
            gravity_sin_coeff: self.mass_times_cm_height * g / self.inertia_about_foot,
            ground_cos_coeff: self.mass_times_cm_height / self.inertia_about_foot,
            ground_sin_coeff: self.mass_times_half_width / self.inertia_about_foot,
            alpha,
            p2: self.mass_times_cm_distance * g / self.inertia_about_foot,
            inv_g: 1.0 / g,
        }
    }
}

/// The coefficient of restitution γ \[-\] that `restitution` selects for `structure`
/// (docs/model.md#restitution); the paper's Eq. 9 is not defined for a block.
fn restitution_coefficient(structure: &Structure, restitution: Restitution) -> Result<f64, ModelError> {
    Ok(match restitution {
        Restitution::Momentum => structure.restitution_momentum(),
        Restitution::Paper => structure.restitution_paper().ok_or_else(|| ModelError::NotApplicable {
            option: Parameter::analysis("restitution"),
            value: "paper",
            defined_in: Some("Eq. 9"),
            given: Shape::Block,
            instead: "\"momentum\" or a number in (0, 1]",
        })?,
        Restitution::Value(v) => v,
    })
}

impl System {
    /// Compiles `structure` for `analysis`, checking that the options apply.
    pub fn new(structure: &Structure, analysis: &Analysis) -> Result<Self, ModelError> {
        structure.validate()?;
        analysis.validate()?;
        let g = structure.gravity();
        let gamma = restitution_coefficient(structure, analysis.restitution)?;
        let theta_cr = structure.theta_cr();
        let alpha = structure.alpha();
        let theta_ov = match analysis.overturn_angle {
            OverturnAngle::Fall => std::f64::consts::FRAC_PI_2,
            OverturnAngle::Alpha => alpha,
            OverturnAngle::ThetaCr => theta_cr,
        };
        let fall = analysis.overturn_angle == OverturnAngle::Fall;
        let body = RigidBody::of(structure);
        if analysis.law == Law::Housner && !matches!(structure, Structure::Block(_)) {
            return Err(ModelError::NotApplicable {
                option: Parameter::analysis("law"),
                value: "housner",
                defined_in: None,
                given: Shape::AFrame,
                instead: "\"nonlinear\" or \"linear\"",
            });
        }
        let rotation = body.rotation(analysis.law, alpha, g);
        let a_up_rigid = match analysis.law {
            Law::Housner => g * alpha,
            _ => g * body.mass_times_half_width / body.mass_times_cm_height,
        };
        let elastic = elastic_constants(structure, analysis, g)?;
        let reaction = reaction::ReactionConstants {
            mass: structure.total_mass(),
            mass_times_cm_distance: body.mass_times_cm_distance,
            cm_distance: body.mass_times_cm_distance / structure.total_mass(),
            cm_angle_sin_cos: alpha.sin_cos(),
            load_mass: elastic.map_or(0.0, |e| e.sticking.ls),
            axial_load_mass: elastic.and_then(|e| e.axial).map_or(0.0, |a| a.wv_over_g),
            legs: match structure {
                Structure::AFrame(f) => Some((f.sin_cr(), f.cos_cr())),
                Structure::Block(_) => None,
            },
            contact_by_v: analysis.kind == Kind::Rigid,
        };
        let sys = System {
            structure: structure.clone(),
            analysis: *analysis,
            g,
            rotation,
            sticking: elastic.map(|e| e.sticking),
            axial: elastic.and_then(|e| e.axial),
            gamma,
            impact_ends_rocking: crate::model::restitution::ends_rocking(gamma),
            theta_ov,
            alpha,
            fall,
            inv_theta_ov: 1.0 / theta_ov,
            inv_theta_impact: 1.0 / if fall { alpha } else { theta_ov },
            inv_a_up: 1.0 / a_up_rigid,
            inv_u_c: elastic.map_or(0.0, |e| e.inv_u_c),
            a_up_rigid,
            ref_point_distance: body.ref_point_distance,
            ref_point_angle: body.ref_point_angle,
            ref_point_angle_sin_cos: body.ref_point_angle.sin_cos(),
            ref_point_height: body.ref_point_height,
            half_width: body.half_width,
            theta_cr,
            om_cr: body.om_cr,
            mass_times_cm_height: body.mass_times_cm_height,
            flex: elastic.map(|e| e.flex),
            reaction,
        };
        Ok(sys)
    }

    /// The structure analysed.
    pub fn structure(&self) -> &Structure {
        &self.structure
    }
    /// The analysis options.
    pub fn analysis(&self) -> &Analysis {
        &self.analysis
    }
    /// The coefficient of restitution in use γ \[-\]: the rule's value, ≤ 0 where
    /// [`System::impact_ends_rocking`].
    pub fn restitution(&self) -> f64 {
        self.gamma
    }
    /// Whether every impact ends the rocking (θ̇⁺ = 0: the flexible frame sticks, a rigid
    /// structure comes to rest) because the rule's γ is ≤ 0; false for the fixed-base kind,
    /// which never impacts (docs/model.md#restitution-nonpositive).
    pub fn impact_ends_rocking(&self) -> bool {
        self.impact_ends_rocking && self.analysis.kind != Kind::Fixed
    }
    /// The overturning angle θ_ov \[rad\]: the |θ| at which the overturn event fires (α,
    /// θcr, or π/2 for the `fall` criterion).
    pub fn overturn_angle(&self) -> f64 {
        self.theta_ov
    }
    /// The rocking law.
    pub(crate) fn law(&self) -> Law {
        self.rotation.law
    }
    /// α \[rad\], the angle at which the centre of mass is over the pivot.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// The normalising angle θcr \[rad\].
    pub fn theta_cr(&self) -> f64 {
        self.theta_cr
    }
    /// g \[m/s²\].
    pub fn gravity(&self) -> f64 {
        self.g
    }
    /// The uplift acceleration from rest of the rigid model \[m/s²\].
    pub fn a_up_rigid(&self) -> f64 {
        self.a_up_rigid
    }
    /// The highest circular frequency \[rad/s\] that the kind's equations excite: ω1 for the
    /// fixed-base pier, max(ω2, ωv) for the flexible one, the rocking p for a rigid one.
    pub fn fastest_omega(&self) -> f64 {
        match (self.analysis.kind, &self.flex) {
            (Kind::Fixed, Some(f)) => f.omega1,
            (Kind::Flexible, Some(f)) => {
                let wv = self.axial.map(|a| (a.k / a.mv).sqrt()).unwrap_or(0.0);
                f.omega2.max(wv)
            }
            _ => self.rotation.p2.sqrt(),
        }
    }

    /// The accelerations q̈ of the phase at ground acceleration `ag` \[m/s²\]: ẍg as an
    /// `f64`, or ẍg and a_v as an [`Hv`].
    #[inline]
    pub fn accel<A: GroundAccel>(&self, phase: Phase, ag: A, q: &[f64; 2], qd: &[f64; 2]) -> [f64; 2] {
        let trig = TrigCache::default();
        match phase {
            Phase::Stick => self.stick_rhs().accel(ag, q, qd, &trig),
            Phase::Rock(side) => self.rock_rhs(side).accel(ag, q, qd, &trig),
            Phase::Rest | Phase::Overturned => Still.accel(ag, q, qd, &trig),
        }
    }

    /// The equations of the sticking phase (none for a rigid structure: it does not move).
    #[inline(always)]
    pub(crate) fn stick_rhs(&self) -> StickRhs<'_> {
        StickRhs(self.sticking.as_ref())
    }

    /// The equations of rocking on `side`.
    #[inline(always)]
    pub(crate) fn rock_rhs(&self, side: Side) -> RockRhs<'_> {
        self.rock_rhs_as(side, self.rotation.law)
    }

    /// The equations of rocking on `side` with the law given as `law`, which must be the
    /// structure's own (`rotation.law`); the loop passes it as a constant, one per law.
    #[inline(always)]
    pub(crate) fn rock_rhs_as(&self, side: Side, law: Law) -> RockRhs<'_> {
        debug_assert_eq!(law, self.rotation.law);
        RockRhs {
            law,
            sigma: side.sigma(),
            rotation: &self.rotation,
            axial: self.axial.as_ref(),
        }
    }

    /// [`System::rock_rhs_as`] for a structure without the axial DOF (rigid), which must have
    /// none: the loop compiled for it has no test of the axial DOF and no k3 stage.
    #[inline(always)]
    pub(crate) fn rock_rhs_rigid(&self, side: Side, law: Law) -> RockRhs<'_> {
        debug_assert!(self.axial.is_none());
        RockRhs {
            axial: None,
            ..self.rock_rhs_as(side, law)
        }
    }

    /// Whether the rocking phase carries the axial DOF of the supporting leg (flexible).
    pub(crate) fn has_axial(&self) -> bool {
        self.axial.is_some()
    }

    /// The mechanical energy of the rigid rotation per unit I_o \[1/s²\], ½θ̇² + V(|θ|) with V
    /// the potential of the rocking law (zero at θ = 0), for θ \[rad\] and θ̇ \[rad/s\]. Without
    /// ground motion it is constant between impacts and falls by γ² at each.
    pub fn rocking_energy(&self, theta: f64, theta_dot: f64) -> f64 {
        self.rotation.energy(theta, theta_dot)
    }
}

/// The elastic A-frame's compiled constants (flexible and fixed kinds).
#[derive(Debug, Clone, Copy)]
struct Elastic {
    sticking: Sticking,
    /// The supporting leg's axial DOF: the flexible kind only.
    axial: Option<Axial>,
    flex: FlexConstants,
    /// 1/u_c \[1/m\].
    inv_u_c: f64,
}

/// The elastic constants `structure` needs for `analysis.kind`: none for the rigid kind;
/// an A-frame with a column stiffness for the flexible and fixed ones; a block is rigid only.
fn elastic_constants(structure: &Structure, analysis: &Analysis, g: f64) -> Result<Option<Elastic>, ModelError> {
    match (structure, analysis.kind) {
        (_, Kind::Rigid) => Ok(None),
        (Structure::Block(_), k) => Err(ModelError::OnlyValue {
            option: Parameter::analysis("kind"),
            value: k.name(),
            given: Shape::Block,
            only: "\"rigid\"",
        }),
        (Structure::AFrame(f), kind) => {
            let k = f.column_stiffness.ok_or_else(|| ModelError::Needs {
                option: Parameter::analysis("kind"),
                value: kind.name(),
                needs: "the column stiffness",
                give: STIFFNESS_GIVEN_BY,
            })?;
            Ok(Some(Elastic::compile(f, k, kind == Kind::Flexible, analysis, g)))
        }
    }
}

impl Elastic {
    /// The elastic A-frame's constants (sticking, Eq. 2; with `flexible`, the axial DOF of
    /// the supporting leg, Eq. 4b), for a column stiffness `k` \[N/m\].
    fn compile(f: &AFrame, k: f64, flexible: bool, analysis: &Analysis, g: f64) -> Self {
        let ms = f.sticking_mass();
        let (w1, w2) = (f.omega1().unwrap_or(0.0), f.omega2().unwrap_or(0.0));
        let d = analysis.damping;
        let sticking = Sticking {
            ms,
            ls: f.load_mass(),
            k1: f.k1().unwrap_or(0.0),
            k2: f.k2().unwrap_or(0.0),
            c1: 2.0 * d.sticking_horizontal * ms * w1,
            c2: 2.0 * d.sticking_vertical * ms * w2,
            inv_ms: 1.0 / ms,
        };
        let axial = flexible.then(|| {
            let mv = f.axial_mass();
            Axial {
                mv,
                cv: 2.0 * d.rocking_axial * mv * f.omega_v().unwrap_or(0.0),
                k,
                wv: f.axial_weight(),
                sin_theta_cr: f.sin_cr(),
                cos_theta_cr: f.cos_cr(),
                nonlinear: analysis.law == Law::Nonlinear,
                inv_mv: 1.0 / mv,
                wv_over_g: f.axial_weight() / g,
                inv_g: 1.0 / g,
            }
        });
        let flex = FlexConstants {
            u_c: f.u_c().unwrap_or(0.0),
            u_s: f.u_s().unwrap_or(0.0),
            u_s_over_c: f.u_s().unwrap_or(0.0) / f.cos_cr(),
            k,
            n0: f.n0(),
            v_land: f.v_land().unwrap_or(0.0),
            column_weight: f.column_weight,
            omega1: w1,
            omega2: w2,
            height: f.height,
            sin_theta_cr: f.sin_cr(),
            cos_theta_cr: f.cos_cr(),
            capacity: f.column_capacity,
            damping_lag_u1: sticking.c1 / (2.0 * k * f.sin_cr()),
            damping_lag_u2: sticking.c2 / (2.0 * k * f.cos_cr()),
            direct_per_av: (f.u_c().unwrap_or(0.0) - f.u_s().unwrap_or(0.0)) / g,
        };
        Elastic {
            sticking,
            axial,
            flex,
            inv_u_c: 1.0 / f.u_c().unwrap_or(f64::INFINITY),
        }
    }
}
