//! Built-in models: the structures of Chen, Liao, Lee & Wang (2006), Table I, and a
//! Housner block.
//!
//! Each preset is defined once, as the text of a commented model file (see
//! [`crate::model_file`]); [`preset`] parses that text, so `preset(name)` and
//! `parse_model(preset_toml(name))` can never disagree.
//!
//! | name | structure |
//! |---|---|
//! | `paper-model` | the scaled model, feet at b = 0.20 m |
//! | `paper-model-wide` | the scaled model on the footing plates of the free-rocking tests, b = 0.32 m |
//! | `paper-prototype` | the prototype pier, h = 100 m |
//! | `block` | a Housner rigid block, 2 m × 0.4 m (h/b = 5) |

use crate::model_file::{parse_model, ModelFile};

const PAPER_MODEL: &str = r#"# paper-model: the scaled model of Chen, Liao, Lee & Wang (2006), Table I.
# SI units. Derived constants: `rocking info --preset paper-model`.

[structure]
type = "a-frame"
height = 2.0                # h [m], apex (deck) above the feet
half_width = 0.2            # b [m], axis to each foot (the rocking centre)
deck_weight = 1.789e4       # W [N], lumped at the apex
column_weight = 171.2       # P [N], one column
column_stiffness = 1.12e8   # k = EA/R [N/m] of one column, as Table I lists it
# Not in the paper: inferred from the conventional columns of Table II
# (P_cr = 3.0-3.4e5 N, about 35 N0; docs/model.md#normalisation).
column_capacity = 3.36e5    # P_cr [N], one column
# The columns' steel (Table I), for `rocking scale`; the dynamics use k alone.
material = { youngs_modulus = 203e9, density = 7850.0 }

[analysis]
gravity = 9.81              # g [m/s^2]
# Defaults: kind = "flexible", law = "nonlinear", restitution = "momentum",
# overturn_angle = "fall",
# damping = { sticking_horizontal = 0.0, sticking_vertical = 0.0, rocking_axial = 0.0 }.
# No dt: each run chooses one from the model's fastest mode and the excitation, so that
# its peaks change by less than 0.5 % when dt is halved, and prints it. A dt given here
# (or with --dt) is used as given, if the integrator is stable with it.
"#;

const PAPER_MODEL_WIDE: &str = r#"# paper-model-wide: the scaled model of Chen, Liao, Lee & Wang (2006), Table I, on the
# footing plates of the free-rocking tests (b = 0.32 m). SI units.

[structure]
type = "a-frame"
height = 2.0                # h [m], apex (deck) above the feet
half_width = 0.32           # b [m], axis to each foot (the rocking centre)
deck_weight = 1.789e4       # W [N], lumped at the apex
column_weight = 171.2       # P [N], one column
column_stiffness = 1.12e8   # k = EA/R [N/m] of one column, as Table I lists it
# Not in the paper: inferred from the conventional columns of Table II
# (P_cr = 3.0-3.4e5 N, about 35 N0; docs/model.md#normalisation).
column_capacity = 3.36e5    # P_cr [N], one column
# The columns' steel (Table I), for `rocking scale`; the dynamics use k alone.
material = { youngs_modulus = 203e9, density = 7850.0 }

[analysis]
gravity = 9.81              # g [m/s^2]
# Defaults: kind = "flexible", law = "nonlinear", restitution = "momentum",
# overturn_angle = "fall",
# damping = { sticking_horizontal = 0.0, sticking_vertical = 0.0, rocking_axial = 0.0 }.
# No dt: each run chooses one from the model's fastest mode and the excitation, so that
# its peaks change by less than 0.5 % when dt is halved, and prints it. A dt given here
# (or with --dt) is used as given, if the integrator is stable with it.
"#;

const PAPER_PROTOTYPE: &str = r#"# paper-prototype: the prototype pier of Chen, Liao, Lee & Wang (2006), Table I.
# SI units. No column capacity is given.

[structure]
type = "a-frame"
height = 100.0              # h [m], apex (deck) above the feet
half_width = 10.0           # b [m], axis to each foot (the rocking centre)
deck_weight = 6.7e6         # W [N], lumped at the apex
column_weight = 6.56e6      # P [N], one column
column_stiffness = 8.4e8    # k = EA/R [N/m] of one column, as Table I lists it
# The columns' concrete (Table I), for `rocking scale`; the dynamics use k alone.
material = { youngs_modulus = 30.44e9, density = 2400.0 }

[analysis]
gravity = 9.81              # g [m/s^2]
# Defaults: kind = "flexible", law = "nonlinear", restitution = "momentum",
# overturn_angle = "fall",
# damping = { sticking_horizontal = 0.0, sticking_vertical = 0.0, rocking_axial = 0.0 }.
# No dt: each run chooses one from the model's fastest mode and the excitation, so that
# its peaks change by less than 0.5 % when dt is halved, and prints it. A dt given here
# (or with --dt) is used as given, if the integrator is stable with it.
"#;

const BLOCK: &str = r#"# block: a free-standing rigid block (Housner 1963), 2 m tall and 0.4 m wide (h/b = 5,
# the slenderness of the paper's Fig. 9), to start a block from. SI units.
# Derived constants (R, alpha, p, a_up = g tan(alpha)): `rocking info --preset block`.

[structure]
type = "block"
mass = 1000.0               # m [kg]
half_width = 0.2            # b [m], centre to each edge (the rocking centre)
half_height = 1.0           # h [m], height of the centre of mass

[analysis]
gravity = 9.81              # g [m/s^2]
# Defaults: kind = "rigid" (a block is rigid), law = "nonlinear" (the exact rotation;
# "linear": the constant restoring moment of Eq. 5; "housner": Housner's first-order law,
# the law of the rocking-spectrum literature), restitution = "momentum" (Housner's
# 1 - (3/2) sin^2(alpha)), overturn_angle = "fall".
# No dt: each run chooses one from the excitation, and prints it.
"#;

const PRESETS: [(&str, &str); 4] = [
    ("paper-model", PAPER_MODEL),
    ("paper-model-wide", PAPER_MODEL_WIDE),
    ("paper-prototype", PAPER_PROTOTYPE),
    ("block", BLOCK),
];

const NAMES: [&str; 4] = [PRESETS[0].0, PRESETS[1].0, PRESETS[2].0, PRESETS[3].0];

/// The names of the presets, in the order they are listed to the user.
pub fn names() -> &'static [&'static str] {
    &NAMES
}

/// The commented TOML model file of the preset `name`, to start a model from; `None` for an
/// unknown name. `parse_model(&preset_toml(n).unwrap(), ..)` equals `preset(n)`.
pub fn preset_toml(name: &str) -> Option<String> {
    PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| (*text).to_string())
}

/// The preset `name`, parsed from [`preset_toml`]; `None` for an unknown name.
pub fn preset(name: &str) -> Option<ModelFile> {
    let text = preset_toml(name)?;
    let model = parse_model(&text, &format!("preset `{name}`"))
        .unwrap_or_else(|e| panic!("the built-in preset does not parse: {e}"));
    Some(model)
}
