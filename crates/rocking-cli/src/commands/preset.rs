//! `rocking preset [NAME]`: a built-in model as a TOML file.

use crate::args::PresetArgs;
use crate::error::bad;
use anyhow::Result;
use rocking_io::presets;

/// Prints the named preset as a model file, or every preset's name when none is given; an
/// unknown name is an error listing the names.
pub fn run(a: &PresetArgs) -> Result<()> {
    match &a.name {
        None => {
            for n in presets::names() {
                println!("{n}");
            }
            Ok(())
        }
        Some(name) => {
            let text = presets::preset_toml(name).ok_or_else(|| {
                bad(format!(
                    "unknown preset `{name}`: expected one of {}",
                    presets::names().join(", ")
                ))
            })?;
            print!("{text}");
            Ok(())
        }
    }
}
