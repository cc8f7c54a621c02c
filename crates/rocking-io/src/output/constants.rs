//! The derived constants of a structure (docs/model.md#constants): each with its key, value,
//! unit and formula, in the order `rocking info` prints them; as JSON or as an aligned table.

use std::f64::consts::PI;
use std::fmt::Write as _;

use rocking::model::restitution::{ends_rocking, ENDS_ROCKING_NOTE};
use rocking::model::{AFrame, Block, Structure};
use rocking::units::to_g;
use serde_json::{json, Map, Value};

/// A derived constant of a structure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constant {
    /// Machine name, with the unit in it: `f1_hz`, `theta_cr_rad`.
    pub key: &'static str,
    /// The value, in `unit`.
    pub value: f64,
    /// The unit (`Hz`, `rad`, `kg m^2`, `-` for a ratio).
    pub unit: &'static str,
    /// What it is, with its symbol.
    pub description: &'static str,
}

fn c(key: &'static str, value: f64, unit: &'static str, description: &'static str) -> Constant {
    Constant {
        key,
        value,
        unit,
        description,
    }
}

/// The derived constants of `structure` (docs/model.md#constants), in a fixed order.
///
/// A-frame: `gravity_m_s2`, `r_m`, `theta_cr_rad`, `y_c_m`, `r_cm_m`, `alpha_rad`,
/// `total_mass_kg`, `sticking_mass_kg`, `i_o_kg_m2`, `restitution_momentum`,
/// `restitution_paper`, `n0_n`, `om_cr_n_m`, `a_up_m_s2`, `a_up_g`, `p_rad_s`
/// (p = √(M g R_cm/I_o)); with a column stiffness also `column_stiffness_n_m`, `k1_n_m`,
/// `k2_n_m`, `u_c_m`, `u_s_m`, `v_land_m`, `f1_hz`, `f2_hz`, `fv_hz`; with a capacity
/// `column_capacity_n`.
///
/// Block: `gravity_m_s2`, `r_m`, `theta_cr_rad` (= α), `alpha_rad`, `total_mass_kg`,
/// `i_o_kg_m2`, `restitution_momentum`, `om_cr_n_m`, `a_up_m_s2` (g tan α = g b/h, the
/// uplift acceleration of the exact law), `a_up_g`, `p_rad_s`.
pub fn constants(structure: &Structure) -> Vec<Constant> {
    let g = structure.gravity();
    let mut out = vec![c("gravity_m_s2", g, "m/s^2", "gravitational acceleration g")];
    match structure {
        Structure::AFrame(f) => {
            out.extend(aframe_geometry_constants(f, structure));
            out.extend(aframe_rocking_constants(f, g));
            out.extend(aframe_column_constants(f));
        }
        Structure::Block(b) => out.extend(block_constants(b, structure, g)),
    }
    out
}

/// An A-frame's geometry, masses, inertia and restitution, from `r_m` to
/// `restitution_paper` (the last when the paper's Eq. 9 applies).
fn aframe_geometry_constants(f: &AFrame, structure: &Structure) -> Vec<Constant> {
    let mut out = vec![
        c("r_m", f.r(), "m", "column length R = sqrt(h^2 + b^2)"),
        c(
            "theta_cr_rad",
            f.theta_cr(),
            "rad",
            "column inclination theta_cr = atan(b/h)",
        ),
        c("y_c_m", f.y_c(), "m", "height of the centre of mass y_c"),
        c("r_cm_m", f.r_cm(), "m", "foot to centre of mass R_cm"),
        c(
            "alpha_rad",
            f.alpha(),
            "rad",
            "static overturning angle alpha = atan(b/y_c)",
        ),
        c("total_mass_kg", f.total_mass(), "kg", "total mass M = (W + 2P)/g"),
        c(
            "sticking_mass_kg",
            f.sticking_mass(),
            "kg",
            "sticking mass Ms = (W + 2P/3)/g",
        ),
        c("i_o_kg_m2", f.i_o(), "kg m^2", "rotational inertia about a foot I_o"),
        c(
            "restitution_momentum",
            structure.restitution_momentum(),
            "-",
            "restitution, momentum rule gamma = 1 - 2Mb^2/I_o",
        ),
    ];
    if let Some(gp) = structure.restitution_paper() {
        out.push(c(
            "restitution_paper",
            gp,
            "-",
            "restitution, the paper's Eq. 9 as printed",
        ));
    }
    out
}

/// An A-frame's static force, overturning moment, uplift acceleration and rocking
/// frequency parameter, `n0_n` to `p_rad_s`; `g` \[m/s²\] is the structure's.
fn aframe_rocking_constants(f: &AFrame, g: f64) -> [Constant; 5] {
    let a_up = f.a_up();
    [
        c("n0_n", f.n0(), "N", "static column force at the foot N0"),
        c(
            "om_cr_n_m",
            f.om_cr(),
            "N m",
            "critical overturning moment OM_cr = (W + 2P)b",
        ),
        c("a_up_m_s2", a_up, "m/s^2", "uplift acceleration a_up = g tan(alpha)"),
        c("a_up_g", to_g(a_up, g), "g", "uplift acceleration a_up/g"),
        c(
            "p_rad_s",
            f.p(),
            "rad/s",
            "rocking frequency parameter p = sqrt(M g R_cm/I_o)",
        ),
    ]
}

/// An A-frame's column constants, those it has: with a column stiffness,
/// `column_stiffness_n_m` to `fv_hz`; with a capacity, `column_capacity_n`.
fn aframe_column_constants(f: &AFrame) -> Vec<Constant> {
    let hz = |w: Option<f64>| w.map(|w| w / (2.0 * PI));
    let optional = [
        (
            f.column_stiffness,
            "column_stiffness_n_m",
            "N/m",
            "axial stiffness of one column k = EA/R",
        ),
        (f.k1(), "k1_n_m", "N/m", "horizontal sticking stiffness K1 = 2k s^2"),
        (f.k2(), "k2_n_m", "N/m", "vertical sticking stiffness K2 = 2k c^2"),
        (f.u_c(), "u_c_m", "m", "uplift deformation u_c = N0/k"),
        (f.u_s(), "u_s_m", "m", "apex static shortening u_s"),
        (
            f.v_land(),
            "v_land_m",
            "m",
            "elongation of a landed column v_land = Pc/(2k)",
        ),
        (hz(f.omega1()), "f1_hz", "Hz", "horizontal sticking frequency f1"),
        (hz(f.omega2()), "f2_hz", "Hz", "vertical sticking frequency f2"),
        (
            hz(f.omega_v()),
            "fv_hz",
            "Hz",
            "axial frequency of the rocking phase fv",
        ),
        (
            f.column_capacity,
            "column_capacity_n",
            "N",
            "axial capacity of one column P_cr",
        ),
    ];
    optional
        .into_iter()
        .filter_map(|(v, k, u, d)| v.map(|v| c(k, v, u, d)))
        .collect()
}

/// A block's constants, `r_m` to `p_rad_s`; `g` \[m/s²\] is the structure's.
fn block_constants(b: &Block, structure: &Structure, g: f64) -> [Constant; 10] {
    let a_up = b.a_up();
    [
        c("r_m", b.r(), "m", "half-diagonal R = sqrt(b^2 + h^2)"),
        c("theta_cr_rad", b.alpha(), "rad", "normalising angle theta_cr = alpha"),
        c("alpha_rad", b.alpha(), "rad", "slenderness alpha = atan(b/h)"),
        c("total_mass_kg", b.mass, "kg", "mass m"),
        c(
            "i_o_kg_m2",
            b.i_o(),
            "kg m^2",
            "rotational inertia about a corner I_o = (4/3) m R^2",
        ),
        c(
            "restitution_momentum",
            structure.restitution_momentum(),
            "-",
            "restitution, momentum rule gamma = 1 - 1.5 sin^2(alpha)",
        ),
        c("om_cr_n_m", b.om_cr(), "N m", "critical overturning moment m g b"),
        c("a_up_m_s2", a_up, "m/s^2", "uplift acceleration a_up = g tan(alpha)"),
        c("a_up_g", to_g(a_up, g), "g", "uplift acceleration a_up/g"),
        c("p_rad_s", b.p(), "rad/s", "frequency parameter p = sqrt(m g R/I_o)"),
    ]
}

/// The derived constants of `structure` as one flat JSON object `{key: value}` (keys in
/// serde_json's map order, alphabetical), values in the units of [`constants`].
pub fn constants_json(structure: &Structure) -> Value {
    let map: Map<String, Value> = constants(structure)
        .into_iter()
        .map(|k| (k.key.to_string(), json!(k.value)))
        .collect();
    Value::Object(map)
}

/// The note on a structure whose restitution rules give γ ≤ 0 (docs/model.md#restitution-nonpositive):
/// `restitution_momentum = -0.0153846 <= 0: an impact ends the rocking (...)`, naming each
/// rule (`restitution_momentum`, `restitution_paper`) at or below 0; `None` when both are
/// positive.
pub fn restitution_note(structure: &Structure) -> Option<String> {
    let rules = [
        ("restitution_momentum", Some(structure.restitution_momentum())),
        ("restitution_paper", structure.restitution_paper()),
    ];
    let low: Vec<String> = rules
        .iter()
        .filter_map(|(key, v)| {
            v.filter(|g| ends_rocking(*g))
                .map(|g| format!("{key} = {}", six_digits(g)))
        })
        .collect();
    (!low.is_empty()).then(|| {
        let note = ENDS_ROCKING_NOTE.trim_start_matches("gamma <= 0: ");
        format!("{} <= 0: with that rule {note}", low.join(", "))
    })
}

/// `x` with 6 significant digits: fixed notation for 1e-4 <= |x| < 1e6, otherwise
/// scientific (`1.12000e8`).
pub fn six_digits(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let sci = format!("{x:.5e}");
    let exp: i32 = sci.rsplit('e').next().and_then(|e| e.parse().ok()).unwrap_or(0);
    if (-4..6).contains(&exp) {
        format!("{x:.*}", (5 - exp) as usize)
    } else {
        sci
    }
}

/// The derived constants of `structure` as an aligned table, one line each: description,
/// key, value with 6 significant digits, unit.
pub fn constants_table(structure: &Structure) -> String {
    let rows: Vec<(Constant, String)> = constants(structure)
        .into_iter()
        .map(|k| (k, six_digits(k.value)))
        .collect();
    let wd = rows.iter().map(|(k, _)| k.description.len()).max().unwrap_or(0);
    let wk = rows.iter().map(|(k, _)| k.key.len()).max().unwrap_or(0);
    let wv = rows.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    let mut out = String::new();
    for (k, v) in &rows {
        let _ = writeln!(out, "{:<wd$}  {:<wk$}  {:>wv$}  {}", k.description, k.key, v, k.unit);
    }
    out
}
