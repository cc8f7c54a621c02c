//! The presets' materials and the block preset, the `structure.material` key of a model
//! file, and the model files that `scale` and `calibrate` write: numbers as a person
//! writes them (`height = 2.0`, `gravity = 9.81`, never `2e0`), read back to the same model.

mod common;
use common::*;
use std::fs;

/// Table I of Chen, Liao, Lee & Wang (2006): the prototype's concrete (2400 kg/m³,
/// 30.44 GPa, A = 2.7731 m²) and the model's steel (7850 kg/m³, 203 GPa, A = 0.00111 m²,
/// columns of 171.2 N).
const PROTOTYPE_E: f64 = 30.44e9;
const PROTOTYPE_RHO: f64 = 2400.0;

#[test]
fn scale_takes_the_prototypes_material_from_its_preset() {
    let o = rocking_ok(&[
        "scale",
        "--preset",
        "paper-prototype",
        "--length-scale",
        "1/50",
        "--model-material",
        "2.03e11,7850",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // Stress scale E_m/E_p = 203/30.44 (Table I).
    assert!(rel(v["scales"]["stress"].as_f64().unwrap(), 203e9 / PROTOTYPE_E) < 1e-15);
    // The model's columns weigh ρ_m g A_m R_m with A_m = A_p/50² and A_p = k_p R_p/E_p
    // (k_p = 8.4e8 N/m, R_p = √(100² + 10²), R_m = R_p/50): 171.7 N, which Table I rounds
    // to 171.2 N (its A = 0.00111 m² against 2.7731/2500 = 0.0011092 m²): 0.5 %.
    let r_p = (100.0_f64 * 100.0 + 10.0 * 10.0).sqrt();
    let a_m = 8.4e8 * r_p / PROTOTYPE_E / 2500.0;
    let p_m = 7850.0 * 9.81 * a_m * r_p / 50.0;
    let got = v["model"]["column_weight_n"].as_f64().unwrap();
    assert!(rel(got, p_m) < 1e-12, "{got} against ρgAR = {p_m}");
    assert!(rel(got, 171.2) < 5e-3, "{got} against Table I's 171.2 N");
    // The preset's material is Table I's: the same as giving it on the command line.
    let explicit = rocking_ok(&[
        "scale",
        "--preset",
        "paper-prototype",
        "--length-scale",
        "1/50",
        "--model-material",
        "2.03e11,7850",
        "--prototype-material",
        &format!("{PROTOTYPE_E},{PROTOTYPE_RHO}"),
        "--json",
    ]);
    assert_eq!(o.stdout, explicit.stdout);
}

#[test]
fn scale_without_a_prototype_material_says_how_to_give_one() {
    let dir = out_dir("no-material");
    fs::create_dir_all(&dir).unwrap();
    let text = String::from_utf8(rocking_ok(&["preset", "paper-prototype"]).stdout).unwrap();
    let file = dir.join("pier.toml");
    let text: String = text
        .lines()
        .filter(|l| !l.starts_with("material"))
        .map(|l| format!("{l}\n"))
        .collect();
    fs::write(&file, text).unwrap();
    let f = file.to_str().unwrap();
    let o = rocking(&["scale", f, "--length-scale", "1/50", "--model-material", "2.03e11,7850"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("--prototype-material") && e.contains("structure.material") && e.contains(f),
        "{e}"
    );
}

/// A number written with an exponent of zero (`8e0`, `1.5e0`), which no person writes.
fn has_exponent_zero(text: &str) -> bool {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '-'))
        .any(|w| w.len() > 2 && w.ends_with("e0") && w.as_bytes()[0].is_ascii_digit())
}

#[test]
fn written_model_files_read_as_a_person_writes_them() {
    let dir = out_dir("written-models");
    fs::create_dir_all(&dir).unwrap();
    let scaled = dir.join("scaled.toml");
    rocking_ok(&[
        "scale",
        "--preset",
        "paper-prototype",
        "--length-scale",
        "1/50",
        "--model-material",
        "2.03e11,7850",
        "--out",
        scaled.to_str().unwrap(),
    ]);
    let calibrated = dir.join("calibrated.toml");
    rocking_ok(&[
        "calibrate",
        "--preset",
        "paper-model",
        "--frequency",
        "6.39",
        "--damping",
        "0.0196",
        "--out",
        calibrated.to_str().unwrap(),
    ]);
    for (file, height) in [(&scaled, "height = 2.0 "), (&calibrated, "height = 2.0 ")] {
        let text = fs::read_to_string(file).unwrap();
        assert!(!has_exponent_zero(&text), "{text}");
        assert!(text.contains(height), "{text}");
        assert!(text.contains("gravity = 9.81 "), "{text}");
        // The written file runs as it stands.
        rocking_ok(&["info", file.to_str().unwrap()]);
    }
    // The scaled model carries the model's steel, for a further similitude.
    let text = fs::read_to_string(&scaled).unwrap();
    assert!(
        text.contains("material = { youngs_modulus = 2.03e11, density = 7850.0 }"),
        "{text}"
    );
    let text = fs::read_to_string(&calibrated).unwrap();
    assert!(text.contains("damping.sticking_horizontal 0.0 -> 0.0196"), "{text}");
    assert!(text.contains("column_stiffness 1.12e8 -> "), "{text}");
}

#[test]
fn scale_prints_numbers_without_exponent_zero() {
    let o = rocking_ok(&["scale", "--preset", "paper-prototype", "--length-scale", "1/50"]);
    let text = stdout(&o);
    assert!(!has_exponent_zero(&text), "{text}");
    assert!(text.contains("h = 2.0 m"), "{text}");
}

#[test]
fn the_block_preset_is_housners_block() {
    let o = rocking_ok(&["info", "--preset", "block", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // A 2 m × 0.4 m block (b = 0.2 m, h = 1 m, m = 1000 kg): α = atan(b/h), p = √(3g/4R),
    // γ = 1 − 1.5 sin²α (Housner 1963; docs/model.md#block).
    let (b, h, g) = (0.2_f64, 1.0_f64, 9.81);
    let alpha = (b / h).atan();
    let r = (b * b + h * h).sqrt();
    assert!(rel(v["alpha_rad"].as_f64().unwrap(), alpha) < 1e-15);
    assert!(rel(v["p_rad_s"].as_f64().unwrap(), (3.0 * g / (4.0 * r)).sqrt()) < 1e-15);
    let gamma = 1.0 - 1.5 * alpha.sin().powi(2);
    assert!(rel(v["restitution_momentum"].as_f64().unwrap(), gamma) < 1e-15);
    let list = stdout(&rocking_ok(&["preset"]));
    assert!(list.lines().any(|l| l == "block"), "{list}");
    // It runs as the others do: free rocking from 0.5 α comes to rest or ends.
    let dir = out_dir("block-preset");
    rocking_ok(&[
        "simulate",
        "--preset",
        "block",
        "--free",
        "0.5",
        "--duration",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
}

#[test]
fn a_material_in_a_model_file_is_checked_where_it_is_written() {
    let dir = out_dir("material-key");
    fs::create_dir_all(&dir).unwrap();
    let base = String::from_utf8(rocking_ok(&["preset", "paper-model"]).stdout).unwrap();
    let cases = [
        // (the material line, what the message must name)
        (
            "material = { youngs_modulus = 203e9, density = -1.0 }",
            "structure.material.density",
        ),
        ("material = { youngs_modulus = 203e9 }", "has no `density`"),
        (
            "material = { youngs_modulus = 203e9, density = 7850.0, colour = 1 }",
            "structure.material.colour",
        ),
        ("material = 7850.0", "structure.material"),
    ];
    for (i, (line, names)) in cases.iter().enumerate() {
        let text: String = base
            .lines()
            .map(|l| {
                if l.starts_with("material") {
                    line.to_string()
                } else {
                    l.to_string()
                }
            })
            .map(|l| l + "\n")
            .collect();
        let n = text.lines().position(|l| l == *line).unwrap() + 1;
        let file = dir.join(format!("bad{i}.toml"));
        fs::write(&file, &text).unwrap();
        let o = rocking(&["info", file.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{line}");
        let e = stderr(&o);
        let at = format!("{}:{n}", file.display());
        assert!(e.contains(names) && e.contains(&at), "{line}: {e}");
    }
    // A block has no columns.
    let block = String::from_utf8(rocking_ok(&["preset", "block"]).stdout)
        .unwrap()
        .replace(
            "half_height = 1.0",
            "half_height = 1.0\nmaterial = { youngs_modulus = 1e9, density = 2000.0 }",
        );
    let file = dir.join("block.toml");
    fs::write(&file, block).unwrap();
    let o = rocking(&["info", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("structure.material") && stderr(&o).contains("a-frame"),
        "{}",
        stderr(&o)
    );
}
