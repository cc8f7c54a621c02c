//! Small hand-made fixtures (tests/fixtures/records): every dialect reads (the bad inputs
//! and their messages are in records_bad_input.rs).

mod common;

use common::{bytes, read, read_with, units};
use rocking::units::STANDARD_GRAVITY;
use rocking_io::records::{detect_format, read_record, Format, ReadOptions, Units};

fn assert_close(a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{a:?} vs {b:?}");
    }
}

fn g(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| x * STANDARD_GRAVITY).collect()
}

// ---------- every dialect ----------

#[test]
fn peer_nga_west2_with_padded_lines() {
    let r = read("at2_nga_west2.AT2.txt");
    assert_eq!(
        (r.format, r.units, r.units_stated_in_file),
        (Format::PeerAt2, Units::G, true)
    );
    assert_eq!((r.dt, r.npts_declared, r.channels, r.channel), (0.01, Some(7), 1, None));
    assert_close(&r.accel, &g(&[0.001, -0.025, 0.125, -0.006403182, 0.05, -0.001, 0.0]));
    assert_eq!(r.title.as_deref(), Some("Test Event, 1/1/2000, Test Station, 90"));
    assert!(r.channel_labels.is_empty());
}

#[test]
fn peer_nga_west1_with_filter_poles() {
    let r = read("at2_nga_west1_poles.AT2.txt");
    assert_eq!((r.dt, r.npts()), (0.005, 6));
    assert!((r.accel[2] - 0.2 * STANDARD_GRAVITY).abs() < 1e-12);
}

#[test]
fn old_peer_database() {
    let r = read("at2_old_peer.AT2.txt");
    assert_eq!((r.dt, r.npts(), r.units), (0.01, 5, Units::G));
    assert_eq!(r.title.as_deref(), Some("TEST EVENT 1/1/00 0000, TEST STATION, 180"));
    assert!((r.intensity().pga_time - 0.03).abs() < 1e-12);
}

#[test]
fn lower_case_dt_and_the_newer_npts_dt_form() {
    let r = read("at2_lower_dt.AT2.txt");
    assert_eq!((r.dt, r.npts()), (0.02, 5));
    let r = read("at2_newer.AT2.txt");
    assert_eq!((r.dt, r.npts(), r.npts_declared, r.units), (0.01, 5, Some(5), Units::G));
}

#[test]
fn peknold_8f10_without_a_final_newline() {
    let r = read("at2_8f10.AT2.txt");
    assert_eq!(
        (r.format, r.dt, r.npts(), r.units),
        (Format::PeerAt2, 0.02, 9, Units::G)
    );
    assert_close(&r.accel[4..5], &g(&[-0.31882]));
    assert_close(&r.accel[8..], &g(&[-0.00128]));
    assert_eq!(r.title.as_deref(), Some("Data for a test record in the Peknold layout"));
}

#[test]
fn peer_with_crlf() {
    let r = read("at2_crlf.AT2.txt");
    assert_eq!((r.dt, r.npts()), (0.01, 4));
    assert!((r.intensity().pga / STANDARD_GRAVITY - 0.6177).abs() < 1e-12);
}

#[test]
fn peer_units_from_line_3() {
    for (file, u, f) in [
        ("at2_cms2.AT2.txt", Units::CentimetersPerSecond2, 0.01),
        ("at2_cmsec2.AT2.txt", Units::CentimetersPerSecond2, 0.01),
        ("at2_ms2.AT2.txt", Units::MetersPerSecond2, 1.0),
    ] {
        let r = read(file);
        assert_eq!(r.units, u, "{file}");
        let raw = if f == 1.0 {
            [1.0, -2.0, 0.5]
        } else {
            [100.0, -200.0, 50.0]
        };
        assert_close(&r.accel, &raw.map(|x| x * f));
    }
}

#[test]
fn two_column_csv_with_bom_comments_and_trailing_commas() {
    let r = read("two_column.csv");
    assert_eq!(
        (r.format, r.units, r.units_stated_in_file),
        (Format::TwoColumn, Units::G, true)
    );
    assert_eq!((r.dt, r.npts(), r.npts_declared), (0.005, 4, None));
    assert_close(&r.accel, &g(&[-6.67772e-4, -6.16874e-4, 0.25, -5.34739e-4]));
    assert_eq!(r.title.as_deref(), Some("Time Series: hand-made test record"));
}

#[test]
fn two_column_header_line_states_units() {
    let r = read("two_column_header.csv");
    assert_eq!((r.dt, r.npts(), r.units), (0.01, 4, Units::G));
}

#[test]
fn two_column_tabs_need_units() {
    let r = read_with("two_column_tabs.txt", units(Units::MetersPerSecond2)).unwrap();
    assert_eq!((r.dt, r.npts(), r.units_stated_in_file), (0.02, 4, false));
    assert_close(&r.accel, &[0.1, -0.2, 0.3, -0.4]);
}

#[test]
fn two_column_spaces_blank_lines_and_comments() {
    let r = read("two_column_spaces.txt");
    assert_eq!((r.dt, r.npts(), r.units), (0.01, 4, Units::CentimetersPerSecond2));
    assert_close(&r.accel, &[0.125, -0.25, 0.5, -0.125]);
}

#[test]
fn two_column_time_jitter_within_1e_6_is_accepted() {
    let r = read_with("two_column_jitter.txt", units(Units::G)).unwrap();
    assert_eq!((r.dt, r.npts()), (0.01, 4));
}

#[test]
fn values_with_dt_from_the_caller() {
    let opts = ReadOptions {
        format: Some(Format::Values),
        units: Some(Units::G),
        dt: Some(0.01),
        channel: None,
        ..ReadOptions::default()
    };
    let r = read_with("values_one.txt", opts).unwrap();
    assert_eq!(
        (r.format, r.dt, r.npts(), r.units_stated_in_file),
        (Format::Values, 0.01, 5, false)
    );
    assert_close(&r.accel, &g(&[0.01, -0.02, 0.03, -0.04, 0.05]));
    // Rows of different lengths (a wrapped series) are refused: rows of 3, 2 and 2 values.
    let e = read_with("values_multi.txt", opts).unwrap_err().to_string();
    assert!(
        e.contains("values_multi.txt:2:") && e.contains("same number of columns"),
        "{e}"
    );
    // A table of three columns needs --column; its second column is the series.
    let e = read_with("values_table.txt", opts).unwrap_err().to_string();
    assert!(e.contains("give --column N (1 to 3)"), "{e}");
    let r = read_with(
        "values_table.txt",
        ReadOptions {
            column: Some(2),
            ..opts
        },
    )
    .unwrap();
    assert_close(&r.accel, &g(&[0.01, -0.02, 0.03]));
    let e = read_with(
        "values_table.txt",
        ReadOptions {
            column: Some(4),
            ..opts
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("column 4 does not exist"), "{e}");
    // Detected too (numbers only, and not two uniform columns).
    assert_eq!(
        detect_format(std::str::from_utf8(&bytes("values_multi.txt")).unwrap()),
        Some(Format::Values)
    );
}

#[test]
fn cosmos_v2_two_channels() {
    let r = read("cosmos_v2.V2c");
    assert_eq!(
        (r.format, r.units, r.units_stated_in_file),
        (Format::CosmosV2, Units::CentimetersPerSecond2, true)
    );
    // dt is real-header value #62 = 10 ms, not value #34 = 0.02.
    assert_eq!((r.dt, r.npts(), r.npts_declared), (0.01, 10, Some(10)));
    assert_eq!((r.channel, r.channels), (Some(1), 2));
    assert_eq!(r.channel_labels, ["ChanHNE", "ChanHNZ"]);
    assert_close(
        &r.accel,
        &[0.01, -0.02, 0.03, -0.04, 0.05, -0.06, 0.07, -0.08, 0.09, -0.1],
    );
    let r = read_with(
        "cosmos_v2.V2c",
        ReadOptions {
            channel: Some(2),
            ..ReadOptions::default()
        },
    )
    .unwrap();
    assert_eq!((r.channel, r.npts()), (Some(2), 3));
    assert_close(&r.accel, &[3.437285e-6, -0.01, 0.002]);
}

#[test]
fn csmip_v2_1983_two_channels_with_ctrl_z() {
    let r = read("csmip_v2_1983.V2.txt");
    assert_eq!(
        (r.format, r.units, r.dt, r.npts()),
        (Format::CsmipV2, Units::CentimetersPerSecond2, 0.02, 10)
    );
    assert_eq!((r.channel, r.channels), (Some(1), 2));
    assert_eq!(r.channel_labels, ["CHAN 1: 90 DEG", "CHAN 2: UP"]);
    assert_eq!(
        r.title.as_deref(),
        Some("TEST EARTHQUAKE; TEST STATION; CHAN 1: 90 DEG")
    );
    assert!((r.accel[8] + 2.67957).abs() < 1e-12);
    let r = read_with(
        "csmip_v2_1983.V2.txt",
        ReadOptions {
            channel: Some(2),
            ..ReadOptions::default()
        },
    )
    .unwrap();
    assert_close(&r.accel, &[0.01, -0.02, 0.03, -0.948]);
}

#[test]
fn csmip_v2_modern_with_touching_fields() {
    let r = read("csmip_v2_modern.V2.txt");
    assert_eq!((r.dt, r.npts(), r.channels), (0.01, 9, 1));
    assert_close(
        &r.accel,
        &[
            -0.12345678,
            -0.12345678,
            0.01,
            0.02,
            0.2711358,
            -0.01,
            -0.00001239,
            0.00000001,
            0.03,
        ],
    );
}

#[test]
fn detection_from_the_content() {
    for (file, f) in [
        ("at2_nga_west2.AT2.txt", Format::PeerAt2),
        ("at2_8f10.AT2.txt", Format::PeerAt2),
        ("at2_newer.AT2.txt", Format::PeerAt2),
        ("two_column.csv", Format::TwoColumn),
        ("two_column_tabs.txt", Format::TwoColumn),
        ("two_column_spaces.txt", Format::TwoColumn),
        ("values_one.txt", Format::Values),
        ("cosmos_v2.V2c", Format::CosmosV2),
        ("csmip_v2_1983.V2.txt", Format::CsmipV2),
        ("csmip_v2_modern.V2.txt", Format::CsmipV2),
        ("bad_unknown.txt", Format::TwoColumn),
    ] {
        let b = bytes(file);
        let text = String::from_utf8_lossy(&b);
        if file == "bad_unknown.txt" {
            assert_eq!(detect_format(&text), None);
        } else {
            assert_eq!(detect_format(&text), Some(f), "{file}");
        }
    }
}

#[test]
fn names_round_trip() {
    for f in Format::ALL {
        assert_eq!(f.name().parse::<Format>().unwrap(), f);
    }
    for u in [Units::G, Units::MetersPerSecond2, Units::CentimetersPerSecond2] {
        assert_eq!(u.name().parse::<Units>().unwrap(), u);
    }
    assert_eq!(Units::G.to_si(1.0), STANDARD_GRAVITY);
    assert_eq!(Units::CentimetersPerSecond2.to_si(981.0), 9.81);
    assert_eq!(
        "ft/s2".parse::<Units>().unwrap_err().to_string(),
        "unknown units `ft/s2`: expected g, m/s2 or cm/s2"
    );
    assert_eq!(
        "segy".parse::<Format>().unwrap_err().to_string(),
        "unknown format `segy`: expected peer-at2, two-column, values, cosmos-v2 or csmip-v2"
    );
}

#[test]
fn to_record_gives_the_analysis_record() {
    use rocking::excitation::GroundMotion;
    let r = read("at2_old_peer.AT2.txt");
    let rec = r.to_record().unwrap();
    assert_eq!(rec.npts(), 5);
    assert!((rec.accel(0.03) + 0.3129 * STANDARD_GRAVITY).abs() < 1e-12);
}

// ---------- long records ----------

#[test]
fn ten_thousand_points_read_in_every_format() {
    // Every value of a long record is read, in each layout (the speed of reading is
    // measured in benches/records.rs, not here).
    let n = 10_000;
    let mut at2 = String::from(
        "PEER NGA STRONG MOTION DATABASE RECORD\nSpeed, 1/1/2000, Test, 0\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=  10000, DT=   .0100 SEC,\n",
    );
    let mut csv = String::from("time_s,acc_g\n");
    let mut csmip = String::from(
        "CORRECTED ACCELEROGRAM   99999-S0001-00001.01       CHAN  1: 90 DEG    FROM\n10000 points of accel data equally spaced at  .010 sec, in cm/sec2. (8f10.6)\n",
    );
    for i in 0..n {
        let a = 0.3 * ((i as f64) * 0.05).sin();
        at2.push_str(&format!("{:15.7E}", a));
        if i % 5 == 4 {
            at2.push('\n');
        }
        csv.push_str(&format!("{:.2},{:.7e}\n", i as f64 * 0.01, a));
        csmip.push_str(&format!("{:10.6}", a * 100.0));
        if i % 8 == 7 {
            csmip.push('\n');
        }
    }
    for (name, text) in [("speed.AT2", &at2), ("speed.csv", &csv), ("speed.V2", &csmip)] {
        let r = read_record(text.as_bytes(), name, &ReadOptions::default()).unwrap();
        assert_eq!(r.npts(), n, "{name}");
    }
}
