//! Model files: every kind of bad file gives its one-line message word for word, good files
//! give the structure they describe, and every preset's TOML parses back to the preset.

use std::fs::File;
use std::io::BufReader;
use std::path::PathBuf;

use rocking::model::{AFrame, Analysis, Block, Damping, Kind, Law, OverturnAngle, Restitution, Structure};
use rocking_io::model_file::{parse_model, read_model, ModelFile, ModelFileError};
use rocking_io::presets::{names, preset, preset_toml};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/models")
        .join(name)
}

/// Reads a fixture through `read_model`, with its file name as the source.
fn load(name: &str) -> Result<ModelFile, ModelFileError> {
    let file = File::open(fixture(name)).expect("fixture exists");
    read_model(BufReader::new(file), name)
}

/// The whole message, the line and the key of the error of fixture `name`.
fn check(name: &str, message: &str, line: Option<usize>, key: Option<&str>) {
    let err = load(name).expect_err("the fixture is invalid");
    assert_eq!(err.to_string(), message);
    assert_eq!(err.line(), line, "line of {name}");
    assert_eq!(err.key(), key, "key of {name}");
    assert_eq!(err.file(), name);
    assert!(!err.to_string().contains('\n'), "one line");
}

/// A TOML syntax error gives its line.
#[test]
fn rejects_syntax() {
    check(
        "syntax.toml",
        r#"syntax.toml:3: TOML syntax error: expected newline, `#`"#,
        Some(3),
        None,
    );
}

/// A misspelt structure key.
#[test]
fn rejects_unknown_key() {
    check(
        "unknown_key.toml",
        r#"unknown_key.toml:5: unknown key `structure.hieght` (expected one of: type, height, half_width, deck_weight, column_weight, youngs_modulus, column_area, column_stiffness, column_capacity, material)"#,
        Some(5),
        Some("structure.hieght"),
    );
}

/// An unknown analysis key.
#[test]
fn rejects_unknown_key_analysis() {
    check(
        "unknown_key_analysis.toml",
        r#"unknown_key_analysis.toml:11: unknown key `analysis.time_step` (expected one of: kind, law, restitution, overturn_angle, dt, gravity, damping)"#,
        Some(11),
        Some("analysis.time_step"),
    );
}

/// An unknown key inside the inline damping table.
#[test]
fn rejects_unknown_key_damping() {
    check(
        "unknown_key_damping.toml",
        r#"unknown_key_damping.toml:11: unknown key `analysis.damping.rocking_axail` (expected one of: sticking_horizontal, sticking_vertical, rocking_axial)"#,
        Some(11),
        Some("analysis.damping.rocking_axail"),
    );
}

/// An unknown table.
#[test]
fn rejects_unknown_table() {
    check(
        "unknown_table.toml",
        r#"unknown_table.toml:7: unknown table `solver` (expected one of: structure, analysis)"#,
        Some(7),
        Some("solver"),
    );
}

/// A key outside every table.
#[test]
fn rejects_top_level_key() {
    check(
        "top_level_key.toml",
        r#"top_level_key.toml:1: unknown key `dt` at the top level (keys belong in the tables: structure, analysis)"#,
        Some(1),
        Some("dt"),
    );
}

/// A missing required key has no line.
#[test]
fn rejects_missing_key() {
    check(
        "missing_key.toml",
        r#"missing_key.toml: missing key `structure.deck_weight` (the deck weight W [N], > 0)"#,
        None,
        Some("structure.deck_weight"),
    );
}

/// A missing structure type.
#[test]
fn rejects_missing_type() {
    check(
        "missing_type.toml",
        r#"missing_type.toml: missing key `structure.type` (the structure type, "a-frame" or "block")"#,
        None,
        Some("structure.type"),
    );
}

/// A file without \[structure\].
#[test]
fn rejects_missing_structure() {
    check(
        "missing_structure.toml",
        r#"missing_structure.toml: missing table `[structure]` (the structure: type = "a-frame" or "block")"#,
        None,
        Some("structure"),
    );
}

/// A string where a number is expected.
#[test]
fn rejects_wrong_type_number() {
    check(
        "wrong_type_number.toml",
        r#"wrong_type_number.toml:3: structure.height = "2 m" has the wrong type: expected a finite number > 0 [m], found a string"#,
        Some(3),
        Some("structure.height"),
    );
}

/// A number where a name is expected.
#[test]
fn rejects_wrong_type_choice() {
    check(
        "wrong_type_choice.toml",
        r#"wrong_type_choice.toml:8: analysis.law = 1 has the wrong type: expected "nonlinear", "linear" or "housner", found an integer"#,
        Some(8),
        Some("analysis.law"),
    );
}

/// A number where the damping table is expected.
#[test]
fn rejects_wrong_type_table() {
    check(
        "wrong_type_table.toml",
        r#"wrong_type_table.toml:10: analysis.damping = 0.0196 has the wrong type: expected a table of damping ratios { sticking_horizontal, sticking_vertical, rocking_axial }, found a float"#,
        Some(10),
        Some("analysis.damping"),
    );
}

/// An unknown structure type.
#[test]
fn rejects_bad_type() {
    check(
        "bad_type.toml",
        r#"bad_type.toml:2: structure.type = "tower": expected "a-frame" or "block""#,
        Some(2),
        Some("structure.type"),
    );
}

/// An unknown analysis kind.
#[test]
fn rejects_bad_choice() {
    check(
        "bad_choice.toml",
        r#"bad_choice.toml:10: analysis.kind = "elastic": expected "flexible", "rigid" or "fixed""#,
        Some(10),
        Some("analysis.kind"),
    );
}

/// A negative height, in the words of AFrame::validate.
#[test]
fn rejects_out_of_range() {
    check(
        "out_of_range.toml",
        r#"out_of_range.toml:3: structure.height = -2 is out of range: expected a finite number > 0 [m]"#,
        Some(3),
        Some("structure.height"),
    );
}

/// A negative Young's modulus, in the words of AFrame::with_modulus_and_area.
#[test]
fn rejects_out_of_range_modulus() {
    check(
        "out_of_range_modulus.toml",
        r#"out_of_range_modulus.toml:7: structure.youngs_modulus = -203e9 is out of range: expected a finite number > 0 [Pa]"#,
        Some(7),
        Some("structure.youngs_modulus"),
    );
}

/// A zero time step, in the words of Analysis::validate.
#[test]
fn rejects_out_of_range_dt() {
    check(
        "out_of_range_dt.toml",
        r#"out_of_range_dt.toml:8: analysis.dt = 0 is out of range: expected a finite number > 0 [s]"#,
        Some(8),
        Some("analysis.dt"),
    );
}

/// A negative g, reported at analysis.gravity.
#[test]
fn rejects_out_of_range_gravity() {
    check(
        "out_of_range_gravity.toml",
        r#"out_of_range_gravity.toml:8: analysis.gravity = -9.81 is out of range: expected a finite number > 0 [m/s^2]"#,
        Some(8),
        Some("analysis.gravity"),
    );
}

/// A damping ratio of 1 in an [analysis.damping] table.
#[test]
fn rejects_out_of_range_damping() {
    check(
        "out_of_range_damping.toml",
        r#"out_of_range_damping.toml:11: analysis.damping.sticking_vertical = 1.0 is out of range: expected a damping ratio in [0, 1)"#,
        Some(11),
        Some("analysis.damping.sticking_vertical"),
    );
}

/// A restitution above 1.
#[test]
fn rejects_out_of_range_restitution() {
    check(
        "out_of_range_restitution.toml",
        r#"out_of_range_restitution.toml:8: analysis.restitution = 1.5 is out of range: expected "momentum", "paper" or a number in (0, 1]"#,
        Some(8),
        Some("analysis.restitution"),
    );
}

/// An unknown restitution rule.
#[test]
fn rejects_bad_restitution() {
    check(
        "bad_restitution.toml",
        r#"bad_restitution.toml:8: analysis.restitution = "elastic": expected "momentum", "paper" or a number in (0, 1]"#,
        Some(8),
        Some("analysis.restitution"),
    );
}

/// Column_stiffness and youngs_modulus/column_area together.
#[test]
fn rejects_stiffness_twice() {
    check(
        "stiffness_twice.toml",
        r#"stiffness_twice.toml:9: structure.column_stiffness is given together with structure.youngs_modulus: give either column_stiffness = EA/R [N/m], or youngs_modulus [Pa] and column_area [m^2], not both"#,
        Some(9),
        Some("structure.column_stiffness"),
    );
}

/// Youngs_modulus without column_area.
#[test]
fn rejects_modulus_without_area() {
    check(
        "modulus_without_area.toml",
        r#"modulus_without_area.toml:7: structure.youngs_modulus is given without structure.column_area: give both (k = EA/R), or column_stiffness [N/m] instead"#,
        Some(7),
        Some("structure.youngs_modulus"),
    );
}

/// A block key on an a-frame.
#[test]
fn rejects_block_key_on_aframe() {
    check(
        "block_key_on_aframe.toml",
        r#"block_key_on_aframe.toml:5: key `structure.mass` applies to type = "block" only, not to type = "a-frame""#,
        Some(5),
        Some("structure.mass"),
    );
}

/// An a-frame key on a block.
#[test]
fn rejects_aframe_key_on_block() {
    check(
        "aframe_key_on_block.toml",
        r#"aframe_key_on_block.toml:6: key `structure.column_stiffness` applies to type = "a-frame" only, not to type = "block""#,
        Some(6),
        Some("structure.column_stiffness"),
    );
}

/// The Housner law on an a-frame.
#[test]
fn rejects_housner_on_aframe() {
    check(
        "housner_on_aframe.toml",
        r#"housner_on_aframe.toml:10: analysis.law = "housner" applies to a block only; use "nonlinear" or "linear" for an a-frame"#,
        Some(10),
        Some("analysis.law"),
    );
}

/// A flexible block.
#[test]
fn rejects_block_not_rigid() {
    check(
        "block_not_rigid.toml",
        r#"block_not_rigid.toml:8: analysis.kind = "flexible" does not apply to a block: a block is analysed with kind = "rigid""#,
        Some(8),
        Some("analysis.kind"),
    );
}

/// The paper's Eq. 9 on a block.
#[test]
fn rejects_paper_restitution_on_block() {
    check(
        "paper_restitution_on_block.toml",
        r#"paper_restitution_on_block.toml:8: analysis.restitution = "paper" (the paper's Eq. 9) applies to an a-frame only; use "momentum" or a number in (0, 1] for a block"#,
        Some(8),
        Some("analysis.restitution"),
    );
}

/// An elastic kind for a frame without a column stiffness.
#[test]
fn rejects_rigid_frame_flexible() {
    check(
        "rigid_frame_flexible.toml",
        r#"rigid_frame_flexible.toml:9: analysis.kind = "fixed" needs the column stiffness: give structure.column_stiffness, or structure.youngs_modulus and structure.column_area"#,
        Some(9),
        Some("analysis.kind"),
    );
}
/// Text that is not UTF-8 is an error naming the file.
#[test]
fn rejects_text_that_is_not_utf8() {
    let err = read_model(&b"[structure]\ntype = \"\xff\"\n"[..], "bin.toml").unwrap_err();
    assert!(err.to_string().starts_with("bin.toml: cannot read: "), "{err}");
    assert_eq!(err.line(), None);
}

/// The schema's example of a frame with E and A, with every analysis key given.
#[test]
fn reads_a_frame_given_by_modulus_and_area_with_every_analysis_key() {
    let m = load("valid_modulus_area.toml").unwrap();
    let Structure::AFrame(f) = &m.structure else {
        panic!("an a-frame")
    };
    // The file's values, exactly (an integer height is read as 2.0).
    assert_eq!(f.height, 2.0);
    assert_eq!(f.half_width, 0.2);
    assert_eq!(f.deck_weight, 1.789e4);
    assert_eq!(f.column_weight, 171.2);
    assert_eq!(f.column_capacity, None);
    assert_eq!(f.gravity, 9.80665);
    // k = EA/R with R = √(h² + b²) (docs/model.md#conventions), to round-off.
    let k = f.column_stiffness.unwrap();
    let expected = 203e9 * 0.00111 / (2.0f64 * 2.0 + 0.2 * 0.2).sqrt();
    assert!((k - expected).abs() / expected < 1e-15);
    // docs/model.md#similitude: EA/R reproduces Table I as 1.121e8 N/m (4 digits).
    assert!((k - 1.121e8).abs() < 0.0005e8);
    assert_eq!(
        m.analysis,
        Analysis {
            kind: Kind::Fixed,
            law: Law::Linear,
            restitution: Restitution::Paper,
            overturn_angle: OverturnAngle::ThetaCr,
            dt: 2.5e-4,
            damping: Damping {
                sticking_horizontal: 0.0196,
                sticking_vertical: 0.0,
                rocking_axial: 0.01,
            },
        }
    );
}

/// A block: the kind defaults to rigid, the only one that applies; a numeric restitution.
#[test]
fn reads_a_block() {
    let m = load("valid_block.toml").unwrap();
    assert_eq!(
        m.structure,
        Structure::Block(Block {
            mass: 1000.0,
            half_width: 0.2,
            half_height: 1.0,
            gravity: 9.81,
        })
    );
    assert_eq!(m.analysis.kind, Kind::Rigid);
    assert_eq!(m.analysis.law, Law::Housner);
    assert_eq!(m.analysis.restitution, Restitution::Value(0.9));
    // Analysis::default: dt = 0.0025 s (the paper's).
    assert_eq!(m.analysis.dt, 0.0025);
}

/// A frame without a column stiffness is rigid, and so is its default kind.
#[test]
fn a_frame_without_stiffness_defaults_to_the_rigid_kind() {
    let m = load("valid_rigid_frame.toml").unwrap();
    let Structure::AFrame(f) = &m.structure else {
        panic!("an a-frame")
    };
    assert_eq!(f.column_stiffness, None);
    assert_eq!(f.half_width, 0.32);
    assert_eq!(
        m.analysis,
        Analysis {
            kind: Kind::Rigid,
            ..Analysis::default()
        }
    );
}

/// `structure` and `damping` may be inline tables; `gravity` sets the structure's g.
#[test]
fn inline_tables_and_gravity() {
    let text = "structure = { type = \"block\", mass = 2.0, half_width = 0.1, half_height = 0.5 }\n\
                analysis = { gravity = 9.8, damping = { sticking_horizontal = 0.0 } }\n";
    let m = parse_model(text, "inline.toml").unwrap();
    assert_eq!(m.structure.gravity(), 9.8);
    assert_eq!(m.analysis.damping, Damping::default());
}

/// The key of a range error is the one in the file, however the table was written.
#[test]
fn range_errors_of_inline_damping_give_the_line() {
    let text = "[structure]\ntype = \"block\"\nmass = 2.0\nhalf_width = 0.1\nhalf_height = 0.5\n\
                [analysis]\ndamping = { rocking_axial = -0.5 }\n";
    let err = parse_model(text, "d.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "d.toml:7: analysis.damping.rocking_axial = -0.5 is out of range: expected a damping ratio in [0, 1)"
    );
}

/// Every preset's TOML parses back to the preset itself.
#[test]
fn every_preset_round_trips_through_its_toml() {
    assert_eq!(names(), ["paper-model", "paper-model-wide", "paper-prototype", "block"]);
    for &name in names() {
        let text = preset_toml(name).unwrap();
        let parsed = parse_model(&text, name).unwrap();
        assert_eq!(Some(parsed), preset(name), "{name}");
        assert!(text.contains('#'), "{name} is commented");
    }
    assert_eq!(preset("paper-tower"), None);
    assert_eq!(preset_toml("paper-tower"), None);
}

/// The presets hold the paper's Table I (docs/model.md#values, docs/model.md#closed-forms), with the analysis
/// defaults.
#[test]
fn presets_hold_table_i() {
    let frame = |h: f64, b: f64, w: f64, p: f64, k: f64, cap: Option<f64>| {
        Structure::AFrame(AFrame {
            height: h,
            half_width: b,
            deck_weight: w,
            column_weight: p,
            column_stiffness: Some(k),
            column_capacity: cap,
            gravity: 9.81,
        })
    };
    let cases = [
        ("paper-model", frame(2.0, 0.20, 1.789e4, 171.2, 1.12e8, Some(3.36e5))),
        (
            "paper-model-wide",
            frame(2.0, 0.32, 1.789e4, 171.2, 1.12e8, Some(3.36e5)),
        ),
        ("paper-prototype", frame(100.0, 10.0, 6.7e6, 6.56e6, 8.4e8, None)),
    ];
    for (name, structure) in cases {
        let m = preset(name).unwrap();
        assert_eq!(m.structure, structure, "{name}");
        assert_eq!(m.analysis, Analysis::default(), "{name}");
    }
}

/// The presets and the library's canonical problems (`rocking::samples`, which the physics
/// tests use) hold the same structures, so a test of one is a test of the other.
#[test]
fn presets_are_the_library_samples() {
    use rocking::samples;
    for (name, sample) in [
        ("paper-model", samples::paper_model()),
        ("paper-model-wide", samples::paper_model_wide()),
        ("paper-prototype", samples::paper_prototype()),
    ] {
        let Structure::AFrame(f) = preset(name).unwrap().structure else {
            panic!("{name} is an A-frame");
        };
        // The samples carry no column capacity; everything else is the same.
        assert_eq!(
            f,
            AFrame {
                column_capacity: f.column_capacity,
                ..sample
            },
            "{name}"
        );
    }
}

/// `overturn_angle`: "fall" is the default and may be written; the conservative criteria
/// stay; anything else names the three choices.
#[test]
fn overturn_criteria() {
    let block = "[structure]\ntype = \"block\"\nmass = 2.0\nhalf_width = 0.1\nhalf_height = 0.5\n";
    let m = parse_model(block, "b.toml").unwrap();
    assert_eq!(m.analysis.overturn_angle, OverturnAngle::Fall);
    for (name, want) in [
        ("fall", OverturnAngle::Fall),
        ("alpha", OverturnAngle::Alpha),
        ("theta-cr", OverturnAngle::ThetaCr),
    ] {
        let text = format!("{block}[analysis]\noverturn_angle = \"{name}\"\n");
        assert_eq!(parse_model(&text, "b.toml").unwrap().analysis.overturn_angle, want);
    }
    let text = format!("{block}[analysis]\noverturn_angle = \"topple\"\n");
    let err = parse_model(&text, "b.toml").unwrap_err().to_string();
    assert!(
        err.contains("\"fall\"") && err.contains("\"alpha\"") && err.starts_with("b.toml:7:"),
        "{err}"
    );
}
