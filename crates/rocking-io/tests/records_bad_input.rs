//! Every bad input to the record readers gives its error word for word, one test per
//! family of files (tests/fixtures/records); each message names the file, the line (and
//! column) where it can, and what was expected.

mod common;

use common::{err, read_with, units};
use rocking_io::records::{Format, ReadOptions, Units};

/// Each `(file, options, message)`: the file read with the options is refused with exactly
/// the message; all mismatches are reported together.
fn assert_messages(cases: &[(&str, ReadOptions, &str)]) {
    let mut wrong = Vec::new();
    for (file, opts, expected) in cases {
        let got = err(file, *opts);
        if got != *expected {
            wrong.push(format!("{file}:\n  got      {got}\n  expected {expected}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Empty, blank, binary and UTF-16 files, and content whose format cannot be told.
#[test]
fn bad_files_and_formats_that_cannot_be_told() {
    let d = ReadOptions::default;
    assert_messages(&[
        ("bad_empty.AT2.txt", d(), "bad_empty.AT2.txt: the file is empty"),
        ("bad_blank.txt", d(), "bad_blank.txt: the file is empty"),
        ("bad_binary.bin", d(), "bad_binary.bin:1:1: binary data (byte 0x7F): expected a text file"),
        ("bad_binary_late.txt", d(), "bad_binary_late.txt:3:4: binary data (byte 0x00): expected a text file"),
        (
            "bad_utf16.txt",
            d(),
            "bad_utf16.txt:1:1: UTF-16 text is not supported: expected ASCII or UTF-8 text",
        ),
        (
            "bad_unknown.txt",
            d(),
            "bad_unknown.txt: cannot tell the format from the content: give --format peer-at2|two-column|values|cosmos-v2|csmip-v2",
        ),    ]);
}

/// The caller's units, time step and channel against what the file states, or out of range.
#[test]
fn caller_options_that_contradict_the_file_or_are_out_of_range() {
    let d = ReadOptions::default;
    assert_messages(&[
        (
            "at2_nga_west2.AT2.txt",
            units(Units::CentimetersPerSecond2),
            "at2_nga_west2.AT2.txt:3: the file states its units as g, but cm/s2 was given",
        ),
        (
            "at2_nga_west2.AT2.txt",
            ReadOptions { dt: Some(0.02), ..d() },
            "at2_nga_west2.AT2.txt:4: the file states dt = 0.01 s, but 0.02 s was given",
        ),
        (
            "at2_nga_west2.AT2.txt",
            ReadOptions { dt: Some(-0.01), ..d() },
            "at2_nga_west2.AT2.txt: the time step given, -0.01 s, is not a finite number > 0",
        ),
        (
            "at2_nga_west2.AT2.txt",
            ReadOptions {
                channel: Some(2),
                ..d()
            },
            "at2_nga_west2.AT2.txt: channel 2 does not exist: a peer-at2 file has 1 channel",
        ),
        (
            "at2_nga_west2.AT2.txt",
            ReadOptions {
                channel: Some(0),
                ..d()
            },
            "at2_nga_west2.AT2.txt: channel 0 does not exist: channels are numbered from 1",
        ),
    ]);
}

/// PEER AT2: the header, NPTS, DT and the values.
#[test]
fn bad_peer_at2_messages() {
    let d = ReadOptions::default;
    assert_messages(&[

        (
            "bad_at2_header_only.AT2.txt",
            d(),
            "bad_at2_header_only.AT2.txt:4: no values after the 4-line header",
        ),
        (
            "bad_at2_short_header.AT2.txt",
            ReadOptions {
                format: Some(Format::PeerAt2),
                ..d()
            },
            "bad_at2_short_header.AT2.txt:2: the file ends after line 2: expected the 4-line PEER AT2 header (NPTS and DT on line 4)",
        ),
        ("bad_at2_npts.AT2.txt", d(), "bad_at2_npts.AT2.txt:4:12: NPTS = 7 but 6 values follow the header"),
        (
            "bad_at2_not_a_number.AT2.txt",
            d(),
            "bad_at2_not_a_number.AT2.txt:5:18: expected a number, found `-.25000O0E-01`",
        ),
        ("bad_at2_nan.AT2.txt", d(), "bad_at2_nan.AT2.txt:5:28: `NaN` is not a finite number"),
        ("bad_at2_inf.AT2.txt", d(), "bad_at2_inf.AT2.txt:5:37: `-Infinity` is not a finite number"),
        ("bad_at2_overflow.AT2.txt", d(), "bad_at2_overflow.AT2.txt:5:19: `.1000000E+400` is not a finite number"),
        ("bad_at2_dt_zero.AT2.txt", d(), "bad_at2_dt_zero.AT2.txt:4:21: DT = .0000 s: the time step must be > 0"),
        ("bad_at2_dt_negative.AT2.txt", d(), "bad_at2_dt_negative.AT2.txt:4:20: DT = -.0100 s: the time step must be > 0"),
        (
            "bad_at2_no_npts.AT2.txt",
            ReadOptions {
                format: Some(Format::PeerAt2),
                ..d()
            },
            "bad_at2_no_npts.AT2.txt:4: expected `NPTS= …, DT= … SEC` on line 4 of a PEER AT2 file, found `.1000000E-02   .12500...`",
        ),
        (
            "bad_at2_velocity.AT2.txt",
            d(),
            "bad_at2_velocity.AT2.txt:3: this is a velocity record (line 3 reads `VELOCITY TIME SERIES ...`): expected acceleration",
        ),
        (
            "bad_at2_no_units.AT2.txt",
            d(),
            "bad_at2_no_units.AT2.txt: the file does not state its units: give --units g|m/s2|cm/s2",
        ),    ]);
}

/// Two-column files (time, acceleration) and single-column values files.
#[test]
fn bad_two_column_and_values_messages() {
    let d = ReadOptions::default;
    assert_messages(&[

        (
            "bad_two_column_decreasing.csv",
            d(),
            "bad_two_column_decreasing.csv:4:1: row 3: time 0.01 s does not increase (the row before, line 3, is at 0.01 s)",
        ),
        (
            "bad_two_column_backwards.csv",
            d(),
            "bad_two_column_backwards.csv:6:1: row 5: time 0.01 s does not increase (the row before, line 5, is at 0.03 s)",
        ),
        (
            "bad_two_column_nonuniform.csv",
            d(),
            "bad_two_column_nonuniform.csv:5:1: row 4: time step 0.006 s differs from the first, 0.005 s, by more than 1e-6 relative: expected a uniform time column",
        ),
        (
            "bad_two_column_three.csv",
            d(),
            "bad_two_column_three.csv:3:10: expected 2 columns (time, acceleration), found 3",
        ),
        (
            "bad_two_column_one.csv",
            d(),
            "bad_two_column_one.csv:3:5: expected 2 columns (time, acceleration), found 1",
        ),
        (
            "bad_two_column_header_only.csv",
            ReadOptions {
                format: Some(Format::TwoColumn),
                ..d()
            },
            "bad_two_column_header_only.csv:2: no data rows after the header line",
        ),
        (
            "bad_two_column_single_row.csv",
            d(),
            "bad_two_column_single_row.csv:2: a single data row: two rows are needed to find the time step (or give --dt-record SECONDS)",
        ),
        (
            "bad_two_column_text.csv",
            ReadOptions {
                format: Some(Format::TwoColumn),
                ..d()
            },
            "bad_two_column_text.csv:3:6: expected a number, found `abc`",
        ),
        (
            "bad_two_column_no_units.txt",
            d(),
            "bad_two_column_no_units.txt: the file does not state its units: give --units g|m/s2|cm/s2",
        ),
        (
            "values_one.txt",
            ReadOptions {
                format: Some(Format::Values),
                units: Some(Units::G),
                ..d()
            },
            "values_one.txt: the file does not state its time step: give --dt-record SECONDS",
        ),
        (
            "bad_values_nan.txt",
            ReadOptions {
                format: Some(Format::Values),
                ..d()
            },
            "bad_values_nan.txt:3:1: `nan` is not a finite number",
        ),    ]);
}

/// COSMOS V2: the headers, NPTS, dt, the values and the channel.
#[test]
fn bad_cosmos_v2_messages() {
    let d = ReadOptions::default;
    assert_messages(&[

        (
            "bad_cosmos_npts.V2c",
            d(),
            "bad_cosmos_npts.V2c:22: NPTS = 12 but only 10 values follow (to line 24)",
        ),
        ("bad_cosmos_more.V2c", d(), "bad_cosmos_more.V2c:24: NPTS = 8 (line 22) but more values follow"),
        (
            "bad_cosmos_dt_zero.V2c",
            d(),
            "bad_cosmos_dt_zero.V2c:19:23: real-header value #62 (dt) = 0.000000 ms: the time step must be > 0",
        ),
        (
            "bad_cosmos_header.V2c",
            d(),
            "bad_cosmos_header.V2c:6: expected the `Real-header values follow` line (`… real-header values follow …`), found `65 Real-header number...`",
        ),
        ("bad_cosmos_text.V2c", d(), "bad_cosmos_text.V2c:23:33: expected a number, found `-4.0x000`"),
        (
            "bad_cosmos_no_dt.V2c",
            d(),
            "bad_cosmos_no_dt.V2c: the file does not state its time step: give --dt-record SECONDS",
        ),
        (
            "cosmos_v2.V2c",
            ReadOptions {
                channel: Some(3),
                ..d()
            },
            "cosmos_v2.V2c: channel 3 does not exist: the file has 2 channels",
        ),    ]);
}

/// CSMIP V2: the channel header, NPTS, dt and the fixed-width lines.
#[test]
fn bad_csmip_v2_messages() {
    let d = ReadOptions::default;
    assert_messages(&[

        (
            "bad_csmip_npts.V2.txt",
            d(),
            "bad_csmip_npts.V2.txt:3: NPTS = 12 but only 10 values follow (to line 5)",
        ),
        ("bad_csmip_more.V2.txt", d(), "bad_csmip_more.V2.txt:5:11: NPTS = 9 (line 3) but more values follow"),
        (
            "bad_csmip_short_line.V2.txt",
            d(),
            "bad_csmip_short_line.V2.txt:4:41: expected 8 values of 10 characters on this line (format (8F10.3)), found 4",
        ),
        ("bad_csmip_dt_zero.V2.txt", d(), "bad_csmip_dt_zero.V2.txt:3:47: dt = .000 s: the time step must be > 0"),
        (
            "bad_csmip_header.V2.txt",
            d(),
            "bad_csmip_header.V2.txt:1: expected a CSMIP V2 channel header `CORRECTED ACCELEROGRAM …`, found `UNCORRECTED ACCELEROGRAM`",
        ),    ]);
}

#[test]
fn error_accessors() {
    let e = read_with("bad_at2_not_a_number.AT2.txt", ReadOptions::default()).unwrap_err();
    assert_eq!(
        (e.file(), e.line(), e.column()),
        ("bad_at2_not_a_number.AT2.txt", Some(5), Some(18))
    );
    assert_eq!(e.message(), "expected a number, found `-.25000O0E-01`");
    let e = read_with("bad_empty.AT2.txt", ReadOptions::default()).unwrap_err();
    assert_eq!((e.line(), e.column()), (None, None));
}
