//! Mutated and random inputs to every reader: each returns a record or an error, never
//! panics, and an accepted record has only finite values, dt > 0 and at least one value.
//!
//! The seeds are the fixtures in tests/fixtures/records and, when `ROCKING_RECORDS_DIR` is
//! set, the first 12 KiB of each real file there. The case counts keep the run under about
//! 20 s in a debug build.

use std::path::PathBuf;
use std::sync::OnceLock;

use proptest::prelude::*;
use rocking_io::records::{detect_format, read_record, Format, ReadOptions, Units};

fn load(dir: &std::path::Path, limit: usize) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return out;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.extension().is_some_and(|e| e == "md") {
            continue;
        }
        if let Ok(mut b) = std::fs::read(&p) {
            b.truncate(limit);
            out.push(b);
        }
    }
    out
}

fn fixtures() -> &'static [Vec<u8>] {
    static SEEDS: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    SEEDS.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/records");
        let seeds = load(&dir, usize::MAX);
        assert!(seeds.len() > 10, "fixtures missing");
        seeds
    })
}

fn real() -> &'static [Vec<u8>] {
    static SEEDS: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    SEEDS.get_or_init(|| match std::env::var_os("ROCKING_RECORDS_DIR") {
        Some(d) if !d.is_empty() => load(&PathBuf::from(d), 12 * 1024),
        _ => {
            eprintln!("skipped: ROCKING_RECORDS_DIR is not set");
            Vec::new()
        }
    })
}

#[derive(Debug, Clone)]
enum Mutation {
    Truncate(usize),
    Flip(usize, u8),
    Set(usize, u8),
    Insert(usize, Vec<u8>),
    DuplicateLine(usize),
    RemoveLine(usize),
    SwapLines(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let special = prop::sample::select(vec![
        b'\0', 0x1A, b'\r', b'\n', b'-', b'.', b'E', b'e', b'D', b' ', b',', b'#', b'9', b'0', 0xFF, 0xC3, b'(', b')',
    ]);
    prop_oneof![
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), 1u8..=255).prop_map(|(p, x)| Mutation::Flip(p, x)),
        (any::<usize>(), special.clone()).prop_map(|(p, b)| Mutation::Set(p, b)),
        (any::<usize>(), prop::collection::vec(special, 1..6)).prop_map(|(p, b)| Mutation::Insert(p, b)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        any::<usize>().prop_map(Mutation::RemoveLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

fn apply(mut b: Vec<u8>, muts: &[Mutation]) -> Vec<u8> {
    for m in muts {
        match m {
            Mutation::Truncate(p) => {
                let n = b.len();
                b.truncate(if n == 0 { 0 } else { p % (n + 1) });
            }
            Mutation::Flip(p, x) if !b.is_empty() => {
                let n = b.len();
                b[p % n] ^= x;
            }
            Mutation::Set(p, v) if !b.is_empty() => {
                let n = b.len();
                b[p % n] = *v;
            }
            Mutation::Insert(p, v) => {
                let at = p % (b.len() + 1);
                b.splice(at..at, v.iter().copied());
            }
            Mutation::DuplicateLine(i) | Mutation::RemoveLine(i) | Mutation::SwapLines(i, _) => {
                let mut lines: Vec<Vec<u8>> = b.split_inclusive(|&c| c == b'\n').map(<[u8]>::to_vec).collect();
                if lines.is_empty() {
                    continue;
                }
                let k = i % lines.len();
                match m {
                    Mutation::DuplicateLine(_) => {
                        let l = lines[k].clone();
                        lines.insert(k, l);
                    }
                    Mutation::RemoveLine(_) => {
                        lines.remove(k);
                    }
                    Mutation::SwapLines(_, j) => {
                        let j = j % lines.len();
                        lines.swap(k, j);
                    }
                    _ => unreachable!(),
                }
                b = lines.concat();
            }
            _ => {}
        }
    }
    b
}

/// Every reader, with and without the caller's units and time step.
fn check_all(bytes: &[u8], channel: usize) -> Result<(), TestCaseError> {
    let _ = detect_format(&String::from_utf8_lossy(bytes));
    let formats = [
        None,
        Some(Format::PeerAt2),
        Some(Format::TwoColumn),
        Some(Format::Values),
        Some(Format::CosmosV2),
        Some(Format::CsmipV2),
    ];
    for format in formats {
        for given in [false, true] {
            let opts = ReadOptions {
                format,
                units: given.then_some(Units::G),
                dt: given.then_some(0.01),
                channel: Some(channel),
                ..ReadOptions::default()
            };
            match read_record(bytes, "fuzz", &opts) {
                Ok(r) => {
                    prop_assert!(!r.accel.is_empty());
                    prop_assert!(r.accel.iter().all(|v| v.is_finite()));
                    prop_assert!(r.dt.is_finite() && r.dt > 0.0);
                    prop_assert!(r.channels >= 1);
                    if let Some(n) = r.npts_declared {
                        prop_assert_eq!(n, r.accel.len());
                    }
                    prop_assert!(r.to_record().is_ok());
                    let m = r.intensity();
                    prop_assert!(m.pga.is_finite() && m.d5_95 >= 0.0);
                }
                Err(e) => {
                    let s = e.to_string();
                    prop_assert!(s.starts_with("fuzz"), "{}", s);
                    prop_assert!(!e.message().is_empty());
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8000, ..ProptestConfig::default() })]

    #[test]
    fn mutated_fixtures_never_panic(
        seed in any::<prop::sample::Index>(),
        muts in prop::collection::vec(mutation(), 0..5),
        channel in 1usize..4,
    ) {
        let seeds = fixtures();
        let b = apply(seeds[seed.index(seeds.len())].clone(), &muts);
        check_all(&b, channel)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(b in prop::collection::vec(any::<u8>(), 0..600), channel in 1usize..3) {
        check_all(&b, channel)?;
    }

    #[test]
    fn random_text_never_panics(
        s in "[0-9 .,eE+\\-\\r\\n\t#a-zA-Z=()/|&]{0,400}",
        channel in 1usize..3,
    ) {
        check_all(s.as_bytes(), channel)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_real_files_never_panic(
        seed in any::<prop::sample::Index>(),
        muts in prop::collection::vec(mutation(), 1..5),
        channel in 1usize..4,
    ) {
        let seeds = real();
        if seeds.is_empty() {
            return Ok(());
        }
        let b = apply(seeds[seed.index(seeds.len())].clone(), &muts);
        check_all(&b, channel)?;
    }
}
