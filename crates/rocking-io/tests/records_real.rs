//! Real accelerograms, read from the folder named by `ROCKING_RECORDS_DIR` (CI sets it to
//! the shared ground-motion folder, whose README gives NPTS, dt and PGA of every file).
//! They are ignored by default (`cargo test` counts them as ignored); run them with
//! `cargo test -- --include-ignored` and the variable set, as CI does.

use std::fs::File;
use std::io::BufReader;
use std::path::PathBuf;

use rocking::units::STANDARD_GRAVITY;
use rocking_io::records::{read_record, Format, GroundRecord, ReadOptions, Units};

fn records_dir() -> PathBuf {
    match std::env::var_os("ROCKING_RECORDS_DIR") {
        Some(d) if !d.is_empty() => PathBuf::from(d),
        _ => panic!("ROCKING_RECORDS_DIR is not set: it names the folder of the recorded ground motions"),
    }
}

/// One channel of a file, as its README table gives it: PGA \[g\] (rounded as printed, so
/// good to 1e-4 g or to the digits shown) and the time of the peak \[s\].
struct Expected {
    file: &'static str,
    format: Format,
    units: Units,
    channel: usize,
    channels: usize,
    npts: usize,
    dt: f64,
    pga_g: f64,
    pga_time: f64,
}

/// A row: the file, its format and units, (channel, channels), (npts, dt) and
/// (PGA in g, its time in s).
const fn e(
    file: &'static str,
    format: Format,
    units: Units,
    (channel, channels): (usize, usize),
    (npts, dt): (usize, f64),
    (pga_g, pga_time): (f64, f64),
) -> Expected {
    Expected {
        file,
        format,
        units,
        channel,
        channels,
        npts,
        dt,
        pga_g,
        pga_time,
    }
}

use Format::{CosmosV2, CsmipV2, PeerAt2, TwoColumn};
use Units::{CentimetersPerSecond2 as Cm, G};

const TABLE: &[Expected] = &[
    e(
        "RSN6_IMPVALL.I_I-ELC180.AT2",
        PeerAt2,
        G,
        (1, 1),
        (5372, 0.01),
        (0.2807955, 2.18),
    ),
    e(
        "RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
        PeerAt2,
        G,
        (1, 1),
        (5346, 0.01),
        (0.2107, 11.51),
    ),
    e("IELC180.AT2", PeerAt2, G, (1, 1), (4000, 0.01), (0.3128806, 2.15)),
    e("elCentro.AT2", PeerAt2, G, (1, 1), (1559, 0.02), (0.31882, 2.02)),
    e("Rinaldi228.AT2", PeerAt2, G, (1, 1), (1991, 0.01), (0.8741, 2.56)),
    e(
        "RSN1084_NORTHR_SCS052.AT2",
        PeerAt2,
        G,
        (1, 1),
        (8773, 0.005),
        (0.6230, 4.71),
    ),
    e(
        "RSN1084_NORTHR_SCS142.AT2",
        PeerAt2,
        G,
        (1, 1),
        (8773, 0.005),
        (0.9234, 7.00),
    ),
    e("TAK000.AT2", PeerAt2, G, (1, 1), (4096, 0.01), (0.6177, 5.82)),
    e(
        "Chi-Chi_1999_TCU068-090.csv",
        TwoColumn,
        G,
        (1, 1),
        (13102, 0.005),
        (0.5660, 13.84),
    ),
    e(
        "RSN753_LOMAP_CLS000-hor1.AT2",
        PeerAt2,
        G,
        (1, 1),
        (7997, 0.005),
        (0.6447, 2.62),
    ),
    e(
        "RSN77_SFERN_PUL164.AT2",
        PeerAt2,
        G,
        (1, 1),
        (4172, 0.01),
        (1.2190, 7.75),
    ),
    e(
        "us1000hyfh_akbmrp_AKBMR--n.1000hyfh.BNZ.--.acc.V2c",
        CosmosV2,
        Cm,
        (1, 1),
        (42000, 0.005),
        (6.851512 / 980.665, 76.215),
    ),
    e(
        "ce36456p_CE36456.V2",
        CsmipV2,
        Cm,
        (1, 3),
        (3251, 0.02),
        (267.957 / 980.665, 10.94),
    ),
    e(
        "ce36456p_CE36456.V2",
        CsmipV2,
        Cm,
        (2, 3),
        (3250, 0.02),
        (0.0967, 11.68),
    ),
    e("ce36456p_CE36456.V2", CsmipV2, Cm, (3, 3), (3250, 0.02), (0.2613, 7.74)),
    e(
        "CE58667.V2",
        CsmipV2,
        Cm,
        (1, 3),
        (7500, 0.01),
        (27.11358 / 980.665, 32.57),
    ),
    e("CE58667.V2", CsmipV2, Cm, (2, 3), (7500, 0.01), (0.01147, 36.70)),
    e("CE58667.V2", CsmipV2, Cm, (3, 3), (7500, 0.01), (0.02693, 30.72)),
];

fn read(dir: &std::path::Path, file: &str, opts: &ReadOptions) -> GroundRecord {
    let path = dir.join(file);
    let f = File::open(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    read_record(BufReader::new(f), file, opts).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn every_file_reads_with_the_readme_npts_dt_and_pga() {
    let dir = records_dir();
    for x in TABLE {
        let opts = ReadOptions {
            channel: Some(x.channel),
            ..ReadOptions::default()
        };
        let r = read(&dir, x.file, &opts);
        let m = r.intensity();
        let pga_g = m.pga / STANDARD_GRAVITY;
        eprintln!(
            "{} ch {}/{}: {} npts={} dt={} PGA={:.6} g at {:.3} s ({}, {})",
            x.file,
            x.channel,
            r.channels,
            r.format,
            r.npts(),
            r.dt,
            pga_g,
            m.pga_time,
            r.units,
            r.title.as_deref().unwrap_or("")
        );
        assert_eq!(r.format, x.format, "{}", x.file);
        assert_eq!(r.units, x.units, "{}", x.file);
        assert!(r.units_stated_in_file, "{}", x.file);
        assert_eq!(r.npts(), x.npts, "{}", x.file);
        assert!((r.dt - x.dt).abs() < 1e-9 * x.dt, "{}: dt {}", x.file, r.dt);
        assert!(
            (pga_g - x.pga_g).abs() <= 1e-4,
            "{}: PGA {pga_g} g, expected {}",
            x.file,
            x.pga_g
        );
        assert!(
            (m.pga_time - x.pga_time).abs() < 0.006,
            "{}: peak at {} s",
            x.file,
            m.pga_time
        );
        assert_eq!(r.channels, x.channels, "{}", x.file);
        if x.format == PeerAt2 || x.format == CosmosV2 || x.format == CsmipV2 {
            assert_eq!(r.npts_declared, Some(x.npts), "{}", x.file);
        }
        assert!(r.to_record().is_ok());
    }
}

#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn every_file_in_the_folder_is_in_the_table() {
    let dir = records_dir();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name == "README.md" {
            continue;
        }
        assert!(
            TABLE.iter().any(|x| x.file == name),
            "{name} is not in the table of this test"
        );
        // And it reads with no options at all (the first channel of a multi-channel file).
        let r = read(&dir, &name, &ReadOptions::default());
        assert!(r.npts() > 0 && r.dt > 0.0);
    }
}

/// The vertical channels of the folder are the README's: the AK network's BNZ channel
/// (by its SEED code, its orientation field being 0 and its text `Other`) and channel 2,
/// `Up`, of both CSMIP files; every other channel says nothing vertical.
#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn vertical_channels_are_told_by_their_code_and_label() {
    let dir = records_dir();
    for x in TABLE {
        let opts = ReadOptions {
            channel: Some(x.channel),
            ..ReadOptions::default()
        };
        let r = read(&dir, x.file, &opts);
        let expected = match (x.file, x.channel) {
            ("us1000hyfh_akbmrp_AKBMR--n.1000hyfh.BNZ.--.acc.V2c", 1) => Some("channel code BNZ"),
            ("ce36456p_CE36456.V2", 2) => Some("label `CHAN 2: UP`"),
            ("CE58667.V2", 2) => Some("label `Chan 2: Up`"),
            _ => None,
        };
        assert_eq!(r.vertical.as_deref(), expected, "{} channel {}", x.file, x.channel);
    }
}

#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn the_three_el_centro_versions_peak_near_two_seconds() {
    let dir = records_dir();
    for file in ["elCentro.AT2", "IELC180.AT2", "RSN6_IMPVALL.I_I-ELC180.AT2"] {
        let r = read(&dir, file, &ReadOptions::default());
        let m = r.intensity();
        assert!((2.0..=2.2).contains(&m.pga_time), "{file}: peak at {} s", m.pga_time);
        let i = (m.pga_time / r.dt).round() as usize;
        assert!(r.accel[i] < 0.0, "{file}: the peak is negative");
    }
}

#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn csmip_lists_its_channels() {
    let dir = records_dir();
    let r = read(&dir, "ce36456p_CE36456.V2", &ReadOptions::default());
    assert_eq!(r.channel_labels, ["CHAN 1: 90 DEG", "CHAN 2: UP", "CHAN 3: 0 DEG"]);
    assert_eq!(r.channel, Some(1));
    let r = read(&dir, "CE58667.V2", &ReadOptions::default());
    assert_eq!(r.channel_labels, ["Chan 1: H1", "Chan 2: Up", "Chan 3: H2"]);
    let err = read_record(
        BufReader::new(File::open(dir.join("CE58667.V2")).unwrap()),
        "CE58667.V2",
        &ReadOptions {
            channel: Some(4),
            ..ReadOptions::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "CE58667.V2: channel 4 does not exist: the file has 3 channels"
    );
}

#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn the_cosmos_time_step_is_real_header_value_62_not_34() {
    let dir = records_dir();
    let r = read(
        &dir,
        "us1000hyfh_akbmrp_AKBMR--n.1000hyfh.BNZ.--.acc.V2c",
        &ReadOptions::default(),
    );
    assert_eq!(r.dt, 0.005);
    assert!((r.duration() - 209.995).abs() < 1e-9);
}

#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn intensity_measures_are_plausible() {
    // The README's PGV (trapezoidal, no baseline correction) is a rough guide: within 10 %.
    let dir = records_dir();
    for (file, pgv_cm) in [
        ("RSN6_IMPVALL.I_I-ELC180.AT2", 30.9),
        ("Rinaldi228.AT2", 148.0),
        ("TAK000.AT2", 121.0),
    ] {
        let r = read(&dir, file, &ReadOptions::default());
        let m = r.intensity();
        assert!(
            (m.pgv * 100.0 - pgv_cm).abs() < 0.1 * pgv_cm,
            "{file}: PGV {} cm/s",
            m.pgv * 100.0
        );
        assert!(m.arias > 0.0 && m.d5_95 > 0.0 && m.d5_95 < m.duration && m.pgd > 0.0);
    }
}
