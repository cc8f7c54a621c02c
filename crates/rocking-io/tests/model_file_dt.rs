//! A model file's time step: given (with its line, for messages) or not given (the program
//! then chooses one).

use rocking_io::model_file::parse_model;

const FRAME: &str = "[structure]\ntype = \"a-frame\"\nheight = 2.0\nhalf_width = 0.2\ndeck_weight = 1.789e4\ncolumn_weight = 171.2\ncolumn_stiffness = 1.12e8\n";

#[test]
fn a_given_step_carries_its_line_and_text() {
    let text = format!("{FRAME}\n[analysis]\nkind = \"rigid\"\ndt = 5e-3\n");
    let m = parse_model(&text, "pier.toml").unwrap();
    let dt = m.dt.expect("dt is given");
    assert_eq!(dt.value, 5e-3);
    // [structure] and its 6 keys, a blank line, [analysis], kind: dt is on line 11.
    assert_eq!(dt.location, "pier.toml:11");
    assert_eq!(dt.raw, "5e-3");
    assert_eq!(m.analysis.dt, 5e-3);
}

#[test]
fn without_a_step_none_is_given() {
    let m = parse_model(FRAME, "pier.toml").unwrap();
    assert!(m.dt.is_none());
    let text = format!("{FRAME}[analysis]\nkind = \"fixed\"\n");
    assert!(parse_model(&text, "pier.toml").unwrap().dt.is_none());
    // No preset fixes a step: each run chooses one.
    for name in rocking_io::presets::names() {
        assert!(rocking_io::presets::preset(name).unwrap().dt.is_none(), "{name}");
    }
}
