//! `rocking info`: every derived constant of a model.

use crate::args::InfoArgs;
use crate::model_source;
use anyhow::Result;
use rocking_io::output::{constants_json, constants_table};

/// Prints the model's derived constants as a table, or as one JSON object with `--json`.
pub fn run(a: &InfoArgs) -> Result<()> {
    let (m, name) = model_source::load(&a.model)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&constants_json(&m.structure))?);
    } else {
        println!("{name}");
        print!("{}", constants_table(&m.structure));
    }
    Ok(())
}
