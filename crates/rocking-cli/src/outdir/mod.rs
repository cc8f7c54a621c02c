//! Output folders: one run writes into a folder at a time ([`lock`]); every file is
//! written as `NAME.partial` and renamed when complete, the partial files removed when the
//! program is stopped by SIGINT or SIGTERM ([`partial`]); a run of `simulate` or `compare`
//! replaces an earlier run in its folder only once it is complete ([`replace`]).

use std::path::Path;

mod lock;
mod partial;
mod replace;

pub use lock::{lock, lock_existing, FolderLock};
pub use partial::{close, commit, create_partial, discard, partial_name, write_atomically};
pub use replace::Replacement;

/// `dir` for display, without a trailing separator.
pub fn shown(dir: &Path) -> String {
    let s = dir.display().to_string();
    let t = s.trim_end_matches('/');
    if t.is_empty() {
        s
    } else {
        t.to_string()
    }
}
