//! Scale factors, the scaled model and its distortions.
//!
//! Three scales are chosen: length λ_L (model/prototype), acceleration λ_a (1 on a shake
//! table: the model feels the same g) and stress λ_E = E_model/E_prototype (1 without
//! materials). Every other factor follows from [`super::dimensions`]:
//! time √(λ_L/λ_a), force λ_E λ_L², mass λ_E λ_L²/λ_a, stiffness λ_E λ_L, density
//! λ_E/(λ_L λ_a). With λ_L = 1/50 and steel for concrete (λ_E = 203/30.44 = 6.67), the
//! paper's Table I: force 1/375, stiffness 0.133, area 4e-4, time 1/√50.
//!
//! The deck weight is ballast and follows the force scale. The columns' weight is
//! ρ g A R; with a given model material it is what that material gives, and when this
//! differs from what the force scale requires (the paper's columns weigh 1/38,300 of the
//! prototype's, not 1/375), the difference is reported as a distortion, with its effect on
//! f1 (Eq. 2), γ, a_up and θcr: the model as built against the model as similitude requires.

use super::dimensions::{repeating_exponents, Dim};
use crate::error::{positive, ModelError};
use crate::model::{AFrame, Structure};
use std::f64::consts::PI;

/// The chosen scales, model over prototype.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// Length scale λ_L \[-\], finite, > 0.
    pub length: f64,
    /// Acceleration scale λ_a \[-\], finite, > 0 (1: the same g).
    pub acceleration: f64,
    /// Stress scale λ_E \[-\], finite, > 0.
    pub stress: f64,
}

impl Scales {
    /// The factor for a quantity of dimension `d`: λ_L^x₁ λ_a^x₂ λ_E^x₃.
    pub fn factor(&self, d: Dim) -> f64 {
        let x = repeating_exponents(d);
        self.length.powf(x[0]) * self.acceleration.powf(x[1]) * self.stress.powf(x[2])
    }
}

/// The scale factors of the usual quantities, model over prototype \[-\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaleFactors {
    /// Length λ_L = L_m/L_p \[-\], > 0 (e.g. 1/50 for the paper's model).
    pub length: f64,
    /// Time √(λ_L/λ_a) \[-\]: the factor by which a record's time axis is scaled for the model.
    pub time: f64,
    /// Frequency √(λ_a/λ_L) \[-\], the inverse of the time factor.
    pub frequency: f64,
    /// Velocity √(λ_L λ_a) \[-\].
    pub velocity: f64,
    /// Acceleration λ_a \[-\] (1 when gravity is not scaled).
    pub acceleration: f64,
    /// Force λ_E λ_L² \[-\].
    pub force: f64,
    /// Mass λ_E λ_L²/λ_a \[-\] (force over acceleration).
    pub mass: f64,
    /// Stiffness (force per length).
    pub stiffness: f64,
    /// Stress λ_E \[-\]: the ratio of the materials' moduli.
    pub stress: f64,
    /// Area λ_L² \[-\].
    pub area: f64,
    /// Density λ_E/(λ_L λ_a) \[-\] that similitude requires of the model's material.
    pub density: f64,
}

impl ScaleFactors {
    /// The factors that follow from the chosen scales.
    pub fn new(s: &Scales) -> Self {
        ScaleFactors {
            length: s.factor(Dim::LENGTH),
            time: s.factor(Dim::TIME),
            frequency: s.factor(Dim::FREQUENCY),
            velocity: s.factor(Dim::VELOCITY),
            acceleration: s.factor(Dim::ACCELERATION),
            force: s.factor(Dim::FORCE),
            mass: s.factor(Dim::MASS),
            stiffness: s.factor(Dim::STIFFNESS),
            stress: s.factor(Dim::STRESS),
            area: s.factor(Dim::AREA),
            density: s.factor(Dim::DENSITY),
        }
    }
}

/// The columns' materials: Young's modulus \[Pa\] and density \[kg/m³\], each finite, > 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Materials {
    /// The prototype's (E, ρ).
    pub prototype: (f64, f64),
    /// The model's (E, ρ).
    pub model: (f64, f64),
}

/// A quantity that cannot follow its scale.
#[derive(Debug, Clone, PartialEq)]
pub struct Distortion {
    /// What (with its unit).
    pub quantity: String,
    /// The prototype's value.
    pub prototype: f64,
    /// The model's value as built.
    pub model: f64,
    /// The value similitude requires.
    pub required: f64,
    /// What it changes in f1, γ, a_up and θcr.
    pub effect: String,
}

/// The result of scaling a prototype.
#[derive(Debug, Clone, PartialEq)]
pub struct Scaled {
    /// The chosen scales.
    pub scales: Scales,
    /// The scale factors of the usual quantities that follow from `scales`.
    pub factors: ScaleFactors,
    /// The model as built (with the model material's column weight when materials are given).
    pub model: AFrame,
    /// The model as similitude requires (no distortion).
    pub exact: AFrame,
    /// Every distortion; empty when the model is exactly similar.
    pub distortions: Vec<Distortion>,
}

/// Scales `prototype` by `length` and `acceleration` (each finite, > 0), with the stress
/// scale of `materials` (1 without).
pub fn scale_frame(
    prototype: &AFrame,
    length: f64,
    acceleration: f64,
    materials: Option<Materials>,
) -> Result<Scaled, ModelError> {
    positive("length_scale", length, "a finite scale > 0 (model/prototype)")?;
    positive(
        "acceleration_scale",
        acceleration,
        "a finite scale > 0 (model/prototype)",
    )?;
    let stress = match materials {
        Some(m) => check_materials(&m)?.model.0 / m.prototype.0,
        None => 1.0,
    };
    let scales = Scales {
        length,
        acceleration,
        stress,
    };
    let f = ScaleFactors::new(&scales);
    let exact = AFrame {
        height: prototype.height * f.length,
        half_width: prototype.half_width * f.length,
        deck_weight: prototype.deck_weight * f.force,
        column_weight: prototype.column_weight * f.force,
        column_stiffness: prototype.column_stiffness.map(|k| k * f.stiffness),
        column_capacity: prototype.column_capacity.map(|p| p * f.force),
        gravity: prototype.gravity * f.acceleration,
    };
    exact.validate()?;
    let mut model = AFrame {
        gravity: prototype.gravity,
        ..exact.clone()
    };
    if let Some(m) = materials {
        model.column_weight = column_weight(prototype, &model, &m, f.area)?;
    }
    model.validate()?;
    let distortions = distortions(prototype, &model, &exact, materials.map(|m| (m, f.density)));
    Ok(Scaled {
        scales,
        factors: f,
        model,
        exact,
        distortions,
    })
}

fn check_materials(m: &Materials) -> Result<&Materials, ModelError> {
    positive("prototype youngs_modulus", m.prototype.0, "a finite number > 0 [Pa]")?;
    positive("prototype density", m.prototype.1, "a finite number > 0 [kg/m^3]")?;
    positive("model youngs_modulus", m.model.0, "a finite number > 0 [Pa]")?;
    positive("model density", m.model.1, "a finite number > 0 [kg/m^3]")?;
    Ok(m)
}

/// The model columns' weight ρ_m g A_m R_m, with A_m = λ_A A_p and A_p = k_p R_p/E_p.
fn column_weight(p: &AFrame, model: &AFrame, m: &Materials, area_scale: f64) -> Result<f64, ModelError> {
    let k = p.column_stiffness.ok_or_else(|| {
        ModelError::inconsistent(
            "column_stiffness",
            "a model material needs the prototype's column stiffness (its area is k R/E)".into(),
        )
    })?;
    let area_p = k * p.r() / m.prototype.0;
    Ok(m.model.1 * model.gravity * area_p * area_scale * model.r())
}

fn distortions(p: &AFrame, model: &AFrame, exact: &AFrame, materials: Option<(Materials, f64)>) -> Vec<Distortion> {
    let mut out = Vec::new();
    let differs = |a: f64, b: f64| (a - b).abs() > 1e-9 * b.abs();
    if differs(model.gravity, exact.gravity) {
        out.push(Distortion {
            quantity: "gravity [m/s^2]".into(),
            prototype: p.gravity,
            model: model.gravity,
            required: exact.gravity,
            effect: effect(model, exact),
        });
    }
    if let Some((m, density_scale)) = materials {
        if differs(model.column_weight, exact.column_weight) {
            out.push(Distortion {
                quantity: "column weight P [N]".into(),
                prototype: p.column_weight,
                model: model.column_weight,
                required: exact.column_weight,
                effect: effect(model, exact),
            });
            out.push(Distortion {
                quantity: "deck to column weight W/P [-]".into(),
                prototype: p.deck_weight / p.column_weight,
                model: model.deck_weight / model.column_weight,
                required: exact.deck_weight / exact.column_weight,
                effect: "the column weight's distortion (above), as a ratio".into(),
            });
            out.push(Distortion {
                quantity: "column density [kg/m^3]".into(),
                prototype: m.prototype.1,
                model: m.model.1,
                required: m.prototype.1 * density_scale,
                effect: "sets the column weight (above)".into(),
            });
        }
    }
    out
}

/// What the model as built changes against the exact model: f1, γ, a_up, θcr.
pub fn effect(model: &AFrame, exact: &AFrame) -> String {
    let f1 = |f: &AFrame| f.omega1().map(|w| w / (2.0 * PI));
    let gamma = |f: &AFrame| Structure::AFrame(f.clone()).restitution_momentum();
    let pct = |a: f64, b: f64| 100.0 * (a / b - 1.0);
    let mut parts = Vec::new();
    if let (Some(a), Some(b)) = (f1(model), f1(exact)) {
        parts.push(format!("f1 {a:.4} Hz instead of {b:.4} Hz ({:+.1} %)", pct(a, b)));
    }
    let (ga, gb) = (gamma(model), gamma(exact));
    parts.push(format!("γ {ga:.4} instead of {gb:.4}"));
    let (ua, ub) = (model.a_up() / model.gravity, exact.a_up() / exact.gravity);
    parts.push(format!("a_up {ua:.4} g instead of {ub:.4} g"));
    let (ta, tb) = (model.theta_cr(), exact.theta_cr());
    if (ta - tb).abs() > 1e-12 * tb {
        parts.push(format!("θcr {ta:.5} rad instead of {tb:.5} rad"));
    } else {
        parts.push(format!("θcr unchanged ({ta:.5} rad)"));
    }
    parts.join("; ")
}
