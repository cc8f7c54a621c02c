//! Which channel of a record file the binary takes, and vertical channels: a warning in
//! record-info and simulate for any file (one channel or several), and in a sweep the
//! channel of every multi-channel file stated on stderr and in sweep.json, a vertical one
//! refused unless the spec names it.

mod common;

use common::*;
use std::fs;
use std::path::{Path, PathBuf};

const BNZ: &str = "cosmos_v2_vertical_bnz.V2c.txt";

#[test]
fn a_single_vertical_cosmos_channel_is_warned_of() {
    let f = fixture(BNZ);
    let e = stderr(&rocking_ok(&["record-info", &f]));
    assert!(
        e.contains(&format!(
            "warning: {f}: channel 1 (`ChanBNZ`) is vertical (channel code BNZ), used here as the horizontal ground motion"
        )),
        "{e}"
    );
    let o = rocking_ok(&["record-info", &f, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["vertical"], "channel code BNZ");
    let dir = out_dir("channels-simulate-bnz");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--record",
        &f,
        "--tail",
        "0",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(stderr(&o).contains("is vertical (channel code BNZ)"), "{}", stderr(&o));
}

/// Channel 1 is at azimuth 360, channel 2 has orientation code 400, channel 3 says
/// `Vertical` on its text line 9.
#[test]
fn cosmos_orientation_fields_are_warned_of() {
    let f = fixture("cosmos_v2_three_orientations.V2c.txt");
    let e = stderr(&rocking_ok(&["record-info", &f]));
    assert!(e.contains("channel 1 of 3, `Chan 1` (the first;"), "{e}");
    assert!(!e.contains("vertical"), "{e}");
    let e = stderr(&rocking_ok(&["record-info", &f, "--channel", "2"]));
    assert!(
        e.contains("is vertical (orientation code 400 (up) in integer-header value #54)"),
        "{e}"
    );
    let e = stderr(&rocking_ok(&["record-info", &f, "--channel", "3"]));
    assert!(e.contains("is vertical (orientation `Vertical` in text line 9)"), "{e}");
}

/// A folder of records: cosmos_v2.V2c (channel 1 HNE, channel 2 HNZ), the BNZ file and a
/// two-column file; `extra` goes into the [[motion]] block.
fn suite(name: &str, extra: &str) -> (PathBuf, PathBuf) {
    let dir = out_dir(name);
    let recs = dir.join("recs");
    fs::create_dir_all(&recs).unwrap();
    for f in ["cosmos_v2.V2c", BNZ, "two_column_header.csv"] {
        fs::copy(fixture(f), recs.join(f)).unwrap();
    }
    let spec = dir.join("spec.toml");
    fs::write(
        &spec,
        format!(
            "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n\n[[motion]]\nrecords_dir = \"recs\"\ntail = 0.5\n{extra}"
        ),
    )
    .unwrap();
    (spec, dir.join("out"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn a_sweep_refuses_a_vertical_channel_its_spec_does_not_name() {
    let (spec, out) = suite("channels-sweep-refused", "");
    let e = refused(&["sweep", s(&spec), "--out", s(&out)]);
    assert!(
        e.contains(&format!(
            "{BNZ}: channel 1 of 1 (`ChanBNZ`) is vertical (channel code BNZ)"
        )),
        "{e}"
    );
    assert!(e.contains(&format!("channels = {{ \"{BNZ}\" = 1 }}")), "{e}");
    assert!(e.contains(&format!("{}:5", spec.display())), "{e}");
    assert!(!out.exists(), "nothing is run");
    // A `channels` entry that names no record of its block is refused at its line.
    let dir = out_dir("channels-sweep-refused-hnz");
    fs::create_dir_all(&dir).unwrap();
    fs::copy(fixture("cosmos_v2.V2c"), dir.join("cosmos_v2.V2c")).unwrap();
    let spec = dir.join("spec.toml");
    fs::write(
        &spec,
        "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[[motion]]\nrecords = [\"cosmos_v2.V2c\"]\nchannels = { \"elsewhere.V2\" = 2 }\n",
    )
    .unwrap();
    let e = refused(&["sweep", s(&spec), "--list"]);
    assert!(e.contains(":6: motion.channels names `elsewhere.V2`"), "{e}");
}

#[test]
fn a_sweep_states_every_channel_it_takes() {
    let named = format!("channels = {{ \"{BNZ}\" = 1 }}\n");
    let (spec, out) = suite("channels-sweep-named", &named);
    let o = rocking_ok(&["sweep", s(&spec), "--out", s(&out)]);
    let e = stderr(&o);
    assert!(
        e.contains("note: sweep: cosmos_v2.V2c: channel 1 of 2, `ChanHNE` (the first; name another with channels = { \"cosmos_v2.V2c\" = N }"),
        "{e}"
    );
    assert!(
        e.contains(&format!(
            "warning: sweep: {BNZ}: channel 1 (`ChanBNZ`) is vertical (channel code BNZ), named in the spec"
        )),
        "{e}"
    );
    let m = json(&out.join("sweep.json"));
    let c = m["record_channels"].as_array().unwrap();
    assert_eq!(c.len(), 2, "{m}");
    assert_eq!(c[0]["file"], "cosmos_v2.V2c");
    assert_eq!(
        (c[0]["channel"].as_u64(), c[0]["channels"].as_u64()),
        (Some(1), Some(2))
    );
    assert_eq!(c[0]["label"], "ChanHNE");
    assert!(c[0]["vertical"].is_null());
    assert_eq!(c[0]["named_in_spec"], false);
    assert_eq!(c[1]["file"], BNZ);
    assert_eq!(c[1]["vertical"], "channel code BNZ");
    assert_eq!(c[1]["named_in_spec"], true);
    let (_, rows) = csv(&out.join("results.csv"));
    assert_eq!(rows.len(), 3);
}

/// Naming channel 2 of cosmos_v2.V2c (HNZ) takes it, with its warning and in sweep.json.
#[test]
fn a_sweep_takes_the_channel_its_spec_names() {
    let dir = out_dir("channels-sweep-channel-2");
    fs::create_dir_all(&dir).unwrap();
    fs::copy(fixture("cosmos_v2.V2c"), dir.join("cosmos_v2.V2c")).unwrap();
    let spec = dir.join("spec.toml");
    fs::write(
        &spec,
        "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[[motion]]\nrecords = [\"cosmos_v2.V2c\"]\nchannels = { \"cosmos_v2.V2c\" = 2 }\ntail = 0.5\n",
    )
    .unwrap();
    let out = dir.join("out");
    let e = stderr(&rocking_ok(&["sweep", s(&spec), "--out", s(&out)]));
    assert!(e.contains("channel 2 of 2, `ChanHNZ` (named in the spec)"), "{e}");
    assert!(e.contains("is vertical (channel code HNZ)"), "{e}");
    let m = json(&out.join("sweep.json"));
    assert_eq!(m["record_channels"][0]["channel"], 2);
    assert_eq!(m["record_channels"][0]["vertical"], "channel code HNZ");
}

/// Needs ROCKING_RECORDS_DIR: the AK network's BNZ file (one vertical channel) is warned
/// of by record-info and refused by a sweep over the folder.
#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn the_recorded_bnz_channel_is_vertical() {
    let dir = std::env::var("ROCKING_RECORDS_DIR").expect("ROCKING_RECORDS_DIR");
    let name = "us1000hyfh_akbmrp_AKBMR--n.1000hyfh.BNZ.--.acc.V2c";
    let f = Path::new(&dir).join(name);
    let e = stderr(&rocking_ok(&["record-info", s(&f)]));
    assert!(e.contains("(`ChanBNZ`) is vertical (channel code BNZ)"), "{e}");
    let work = out_dir("channels-recorded-suite");
    fs::create_dir_all(&work).unwrap();
    let spec = work.join("suite.toml");
    fs::write(
        &spec,
        format!("[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[[motion]]\nrecords_dir = \"{dir}\"\npga = [1.2]\n"),
    )
    .unwrap();
    let e = refused(&["sweep", s(&spec), "--list"]);
    assert!(
        e.contains(&format!("{name}: channel 1 of 1 (`ChanBNZ`) is vertical")),
        "{e}"
    );
}

/// A PEER record names its component last on its title line (`…, Test Station, UP`; an
/// azimuth such as `90` for a horizontal one, as the NGA-West2 files do): `UP` is vertical,
/// warned of in record-info, and refused by a sweep unless its spec names it.
#[test]
fn a_peer_vertical_component_is_warned_of_and_refused_by_a_sweep() {
    const UP: &str = "at2_nga_west2_up.AT2.txt";
    let f = fixture(UP);
    let e = stderr(&rocking_ok(&["record-info", &f]));
    assert!(e.contains("is vertical (component `UP` in line 2)"), "{e}");
    let v: serde_json::Value = serde_json::from_slice(&rocking_ok(&["record-info", &f, "--json"]).stdout).unwrap();
    assert_eq!(v["vertical"], "component `UP` in line 2");
    // The same file with its azimuth is horizontal.
    let h = fixture("at2_nga_west2.AT2.txt");
    let e = stderr(&rocking_ok(&["record-info", &h]));
    assert!(!e.contains("vertical"), "{e}");
    let dir = out_dir("channels-sweep-peer-up");
    fs::create_dir_all(&dir).unwrap();
    fs::copy(&f, dir.join(UP)).unwrap();
    let spec = dir.join("spec.toml");
    let head = format!("[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[[motion]]\nrecords = [\"{UP}\"]\n");
    fs::write(&spec, &head).unwrap();
    let e = refused(&["sweep", s(&spec), "--list"]);
    assert!(
        e.contains(&format!("{UP}: channel 1 of 1")) && e.contains("component `UP` in line 2"),
        "{e}"
    );
    assert!(e.contains(&format!("channels = {{ \"{UP}\" = 1 }}")), "{e}");
    fs::write(&spec, format!("{head}channels = {{ \"{UP}\" = 1 }}\n")).unwrap();
    let o = rocking_ok(&["sweep", s(&spec), "--list"]);
    assert!(stderr(&o).contains("named in the spec"), "{}", stderr(&o));
}
