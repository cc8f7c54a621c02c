//! Helpers shared by the tests of the record fixtures (tests/fixtures/records).
#![allow(dead_code)] // each test binary that shares this module uses some of them

use std::path::PathBuf;

use rocking_io::records::{read_record, GroundRecord, ReadOptions, RecordError, Units};

/// The path of the fixture `name`.
pub fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/records")
        .join(name)
}

/// The bytes of the fixture `name`.
pub fn bytes(name: &str) -> Vec<u8> {
    std::fs::read(path(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The fixture `name` read with `opts`.
pub fn read_with(name: &str, opts: ReadOptions) -> Result<GroundRecord, RecordError> {
    read_record(&bytes(name)[..], name, &opts)
}

/// The fixture `name` read with the default options; it must read.
pub fn read(name: &str) -> GroundRecord {
    read_with(name, ReadOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// The message of the fixture `name` read with `opts`; it must be refused.
pub fn err(name: &str, opts: ReadOptions) -> String {
    match read_with(name, opts) {
        Ok(r) => panic!("{name} was accepted: {} values", r.npts()),
        Err(e) => e.to_string(),
    }
}

/// The default options with `units` given.
pub fn units(u: Units) -> ReadOptions {
    ReadOptions {
        units: Some(u),
        ..ReadOptions::default()
    }
}
