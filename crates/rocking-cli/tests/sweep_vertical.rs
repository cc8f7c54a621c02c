//! A sweep with a vertical motion: `vertical_records` paired with `records` and scaled with
//! them, `vertical_harmonic` beside pulses; every case the very numbers of `rocking
//! simulate` of the same case, and the refusal of a vertical list of another length.

mod common;

use common::*;
use std::fs;
use std::path::Path;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The number written for `"key": ` in `text` (the first one), parsed exactly.
fn written(text: &str, key: &str) -> f64 {
    let pat = format!("\"{key}\": ");
    let v = text.split(pat.as_str()).nth(1).unwrap_or_else(|| panic!("no {key}"));
    v.split([',', '\n', '}']).next().unwrap().trim().parse().unwrap()
}

/// The spec of two blocks: a record with its vertical record at 0.3 g, a one-sine pulse
/// with a vertical harmonic; each on the flexible and the rigid pier.
fn spec(dir: &Path, horizontal: &str, vertical: &str) -> std::path::PathBuf {
    fs::create_dir_all(dir).unwrap();
    let text = format!(
        "[model]\npreset = \"paper-model\"\nkinds = [\"flexible\", \"rigid\"]\n\n\
         [[motion]]\nrecords = [\"{horizontal}\"]\nvertical_records = [\"{vertical}\"]\npga = [0.3]\ntail = 1\n\n\
         [[motion]]\npulse = \"sine\"\namplitude = 0.25\nperiod = 0.4\n\
         vertical_harmonic = {{ amplitude = 0.2, frequency = 5, duration = 2, phase = 0.3 }}\ntail = 1\n"
    );
    let p = dir.join("spec.toml");
    fs::write(&p, text).unwrap();
    p
}

/// Each case runs at the step, for the length and under the motions `rocking simulate`
/// takes for the same model and motions: its dt, its peaks, its events and its vertical
/// PGA are the single run's numbers bit for bit, read from both files' text.
#[test]
fn a_sweep_case_with_a_vertical_motion_is_simulate_bit_for_bit() {
    let dir = out_dir("sweep-vertical");
    let (h, v) = (fixture("at2_nga_west2.AT2.txt"), fixture("two_column_vertical.csv"));
    let sp = spec(&dir, &h, &v);
    let out = dir.join("o");
    rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    let (head, rows) = csv(&out.join("results.csv"));
    let col = |name: &str| head.iter().position(|c| c == name).unwrap();
    assert_eq!(rows.len(), 4);
    let record = ["--record", h.as_str(), "--vertical", v.as_str(), "--pga", "0.3"];
    let pulse = ["--pulse", "sine,0.25,0.4", "--vertical-harmonic", "0.2,5,2,0.3"];
    let runs: [(&str, &[&str]); 4] = [
        ("flexible", &record),
        ("rigid", &record),
        ("flexible", &pulse),
        ("rigid", &pulse),
    ];
    for (r, (kind, motion)) in rows.iter().zip(runs) {
        assert_eq!(r[col("kind")], kind);
        let run = dir.join(format!("{kind}{}", r[col("case")]));
        let mut args = vec!["simulate", "--preset", "paper-model", "--kind", kind, "--tail", "1"];
        args.extend_from_slice(motion);
        args.extend_from_slice(&["--out", s(&run)]);
        rocking_ok(&args);
        let text = fs::read_to_string(run.join("summary.json")).unwrap();
        let case = format!("case {} ({kind} {})", r[col("case")], motion[0]);
        let bits = |x: &str| x.parse::<f64>().unwrap().to_bits();
        assert_eq!(bits(&r[col("dt_s")]), written(&text, "dt_s").to_bits(), "{case}");
        assert_eq!(
            bits(&r[col("simulated_time_s")]),
            written(&text, "simulated_time_s").to_bits(),
            "{case}"
        );
        let peaks = text.split("\"peaks\"").nth(1).unwrap();
        for peak in [
            "theta_rad",
            "deck_accel_g",
            "deck_disp_m",
            "om_over_om_cr",
            "v_over_v_cr",
            "p_over_p_cr",
            "friction_demand",
            "foot_friction_demand",
        ] {
            match r[col(peak)].parse::<f64>() {
                Ok(x) => assert_eq!(x.to_bits(), written(peaks, peak).to_bits(), "{case} {peak}"),
                // A rigid pier has no column forces: null in summary.json.
                Err(_) => assert!(peaks.contains(&format!("\"{peak}\": null")), "{case} {peak}"),
            }
        }
        let summary = json(&run.join("summary.json"));
        for n in ["impacts", "uplifts"] {
            assert_eq!(r[col(n)], summary[n].to_string(), "{case} {n}");
        }
        let vertical = text.split("\"vertical\"").nth(1).unwrap();
        assert_eq!(
            bits(&r[col("vertical_pga_g")]),
            written(vertical, "pga_g").to_bits(),
            "{case}"
        );
    }
    // The vertical record as the spec names it, and the harmonic.
    assert_eq!(rows[0][col("vertical_motion")], v);
    assert_eq!(rows[2][col("vertical_motion")], "harmonic");
    // V/H of the files, 0.08 g over 0.125 g, kept at 0.3 g.
    let vpga: f64 = rows[0][col("vertical_pga_g")].parse().unwrap();
    assert!((vpga - 0.3 * 0.08 / 0.125).abs() < 1e-12, "{vpga}");
}

/// `vertical_records` pairs one file with each of `records`: another length is refused,
/// exit status 2, naming the spec, the key's line and both lengths.
#[test]
fn vertical_records_of_another_length_are_refused_at_their_line() {
    let dir = out_dir("sweep-vertical-length");
    let (h, v) = (fixture("at2_nga_west2.AT2.txt"), fixture("two_column_vertical.csv"));
    let sp = spec(&dir, &format!("{h}\", \"{h}"), &v);
    let e = refused(&["sweep", s(&sp), "--list"]);
    let expect = format!(
        "{}:7: motion.vertical_records has 1 file and motion.records 2 files: expected one vertical record for each record",
        sp.display()
    );
    assert!(e.contains(&expect), "{e}");
}

/// A vertical channel of a multi-channel file is named with `vertical_channels`; a
/// horizontal channel read as the vertical motion is warned of once, and sweep.json says
/// which motion each channel was read as.
#[test]
fn vertical_channels_name_the_channel_of_a_vertical_record() {
    let dir = out_dir("sweep-vertical-channels");
    fs::create_dir_all(&dir).unwrap();
    let f = fixture("cosmos_v2_three_orientations.V2c.txt");
    let spec = |channel: usize| {
        format!(
            "[model]\npreset = \"block\"\n[[motion]]\nrecords = [\"{f}\"]\nvertical_records = [\"{f}\"]\n\
             vertical_channels = {{ \"{f}\" = {channel} }}\ntail = 0.5\n"
        )
    };
    let sp = dir.join("spec.toml");
    fs::write(&sp, spec(3)).unwrap();
    let out = dir.join("o3");
    let o = rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    let channels = &json(&out.join("sweep.json"))["record_channels"];
    let read: Vec<(u64, &str)> = channels
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["channel"].as_u64().unwrap(), c["read_as"].as_str().unwrap()))
        .collect();
    assert_eq!(read, [(1, "horizontal"), (3, "vertical")]);
    // Channel 3 in cm/s², its peak 2.5 cm/s² (the file's last value) in the model's g 9.81.
    let (head, rows) = csv(&out.join("results.csv"));
    let vpga: f64 = rows[0][head.iter().position(|c| c == "vertical_pga_g").unwrap()]
        .parse()
        .unwrap();
    assert!((vpga - 2.5 * 0.01 / 9.81).abs() < 1e-15, "{vpga}");

    fs::write(&sp, spec(1)).unwrap();
    let o = rocking_ok(&["sweep", s(&sp), "--out", s(&dir.join("o1"))]);
    let warned = warnings(&o);
    assert_eq!(warned.len(), 1, "{warned:?}");
    assert!(
        warned[0].contains("is horizontal") && warned[0].contains("as the vertical"),
        "{warned:?}"
    );
}
