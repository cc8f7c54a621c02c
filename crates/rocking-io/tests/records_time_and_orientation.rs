//! What a file says beyond its values: the unit of a two-column file's time column
//! (`time (ms),acc (g)`) and whether the channel read is vertical (a SEED channel code,
//! a COSMOS orientation code or text, a CSMIP label). The fixtures are hand-made
//! (tests/fixtures/records); their numbers are the expected values.

mod common;

use common::{err, read, read_with};
use rocking_io::records::{Format, ReadOptions, COARSE_DT};

fn channel(c: usize) -> ReadOptions {
    ReadOptions {
        channel: Some(c),
        ..ReadOptions::default()
    }
}

// ---------- the time column's unit ----------

/// two_column_ms.csv: `time (ms),acc (g)`, 9 rows at t = 0, 5, …, 40 ms, so dt = 0.005 s
/// and the duration (9 − 1)·0.005 = 0.04 s.
#[test]
fn a_time_column_in_milliseconds_reads_in_seconds() {
    let r = read("two_column_ms.csv");
    assert_eq!(r.format, Format::TwoColumn);
    assert_eq!(r.npts(), 9);
    assert!((r.dt - 0.005).abs() <= 1e-15, "dt {}", r.dt);
    assert!((r.duration() - 0.04).abs() <= 1e-12, "duration {}", r.duration());
    assert_eq!(r.coarse_dt_warning(), None);
}

/// Seconds stay seconds: the header of two_column_header.csv is `time_s,acc_g`.
#[test]
fn a_time_column_in_seconds_is_unchanged() {
    let r = read("two_column_header.csv");
    assert_eq!((r.dt, r.npts()), (0.01, 4));
}

#[test]
fn a_time_unit_that_is_not_understood_is_refused_at_its_line() {
    let e = err("bad_two_column_time_unit.csv", ReadOptions::default());
    assert_eq!(
        e,
        "bad_two_column_time_unit.csv:2: the time column's unit `min` is not understood: expected s, sec, secs, second, seconds, ms, msec, msecs, millisecond or milliseconds (a header without a unit means seconds)"
    );
}

/// Errors about the time column quote its values in its own unit.
#[test]
fn time_column_errors_are_in_the_column_s_unit() {
    let text = "time (ms),acc (g)\n0,0.1\n5,0.2\n5,0.3\n";
    let e = rocking_io::records::read_record(text.as_bytes(), "t.csv", &ReadOptions::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "t.csv:4:1: row 3: time 5 ms does not increase (the row before, line 3, is at 5 ms)"
    );
}

/// A step above 0.05 s reads, with a warning that names it.
#[test]
fn a_coarse_step_is_warned_of() {
    assert_eq!(COARSE_DT, 0.05);
    let text = "time,acc (g)\n0,0.1\n5,0.2\n10,0.1\n";
    let r = rocking_io::records::read_record(text.as_bytes(), "t.csv", &ReadOptions::default()).unwrap();
    assert_eq!(r.dt, 5.0);
    let w = r.coarse_dt_warning().expect("a warning");
    assert!(
        w.starts_with("sample interval 5 s is coarse for a structure's response: is the time column in seconds?"),
        "{w}"
    );
    let text = "time,acc (g)\n0,0.1\n0.05,0.2\n0.1,0.1\n";
    let r = rocking_io::records::read_record(text.as_bytes(), "t.csv", &ReadOptions::default()).unwrap();
    assert_eq!(r.coarse_dt_warning(), None, "0.05 s itself is not coarse");
}

// ---------- vertical channels ----------

/// A single COSMOS channel whose only sign is its SEED code, BNZ, in its `End-of-data for
/// ChanBNZ` line and its `<SCNL>` comment; integer-header value #54 is 0 and text line 9
/// says `Other`, as in the AK network's files.
#[test]
fn a_single_cosmos_channel_coded_bnz_is_vertical() {
    let r = read("cosmos_v2_vertical_bnz.V2c.txt");
    assert_eq!((r.channel, r.channels), (Some(1), 1));
    assert_eq!(r.vertical.as_deref(), Some("channel code BNZ"));
    assert_eq!(r.dt, 0.01);
}

/// Channel 1: azimuth 360 (horizontal); 2: orientation code 400 (up) with `Other` in
/// text line 9; 3: unknown code (−999) with `Vertical` in text line 9. No label says
/// anything (`Chan  1`).
#[test]
fn cosmos_orientation_fields_mark_vertical_channels() {
    let f = "cosmos_v2_three_orientations.V2c.txt";
    let r = read_with(f, channel(1)).unwrap();
    assert_eq!((r.channels, r.vertical.as_deref()), (3, None));
    let r = read_with(f, channel(2)).unwrap();
    assert_eq!(
        r.vertical.as_deref(),
        Some("orientation code 400 (up) in integer-header value #54")
    );
    let r = read_with(f, channel(3)).unwrap();
    assert_eq!(r.vertical.as_deref(), Some("orientation `Vertical` in text line 9"));
}

/// The channel codes of the end labels (HNE, HNZ) and the CSMIP labels (90 DEG, UP).
#[test]
fn channel_codes_and_labels_mark_vertical_channels() {
    assert_eq!(read("cosmos_v2.V2c").vertical, None);
    let r = read_with("cosmos_v2.V2c", channel(2)).unwrap();
    assert_eq!(r.vertical.as_deref(), Some("channel code HNZ"));
    assert_eq!(read("csmip_v2_1983.V2.txt").vertical, None);
    let r = read_with("csmip_v2_1983.V2.txt", channel(2)).unwrap();
    assert_eq!(r.vertical.as_deref(), Some("label `CHAN 2: UP`"));
    assert_eq!(read("at2_nga_west2.AT2.txt").vertical, None);
}

// ---------- horizontal channels ----------

/// The same fields say horizontal: channel 1 of the three-orientation file has azimuth 360
/// in integer-header value #54 (and `360 deg` in text line 9); its vertical channels 2 and
/// 3 are not horizontal.
#[test]
fn cosmos_orientation_fields_mark_horizontal_channels() {
    let f = "cosmos_v2_three_orientations.V2c.txt";
    let r = read_with(f, channel(1)).unwrap();
    assert_eq!(
        r.horizontal.as_deref(),
        Some("orientation code 360 (azimuth) in integer-header value #54")
    );
    for c in [2, 3] {
        assert_eq!(read_with(f, channel(c)).unwrap().horizontal, None, "channel {c}");
    }
}

/// HNE (COSMOS end label), `CHAN 1: 90 DEG` (CSMIP label), the PEER component `90` (an
/// azimuth); a two-column file says nothing of its orientation.
#[test]
fn channel_codes_azimuths_and_components_mark_horizontal_channels() {
    assert_eq!(read("cosmos_v2.V2c").horizontal.as_deref(), Some("channel code HNE"));
    assert_eq!(read_with("cosmos_v2.V2c", channel(2)).unwrap().horizontal, None);
    assert_eq!(
        read("csmip_v2_1983.V2.txt").horizontal.as_deref(),
        Some("label `CHAN 1: 90 DEG`")
    );
    assert_eq!(
        read("at2_nga_west2.AT2.txt").horizontal.as_deref(),
        Some("component `90` in line 2")
    );
    assert_eq!(read("at2_nga_west2_up.AT2.txt").horizontal, None);
    assert_eq!(read("two_column_header.csv").horizontal, None);
}
