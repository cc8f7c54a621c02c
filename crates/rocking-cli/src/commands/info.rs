//! `rocking info`: every derived constant of a model.

use crate::args::InfoArgs;
use crate::model_source;
use anyhow::Result;
use rocking_io::output::{constants_json, constants_table, restitution_note};

/// Prints the model's derived constants as a table, or as one JSON object with `--json`;
/// a restitution rule that gives γ ≤ 0 is noted after the table, or as `restitution_note`
/// (docs/model.md#restitution-nonpositive).
pub fn run(a: &InfoArgs) -> Result<()> {
    let (m, name) = model_source::load(&a.model)?;
    let note = restitution_note(&m.structure);
    if a.json {
        let mut v = constants_json(&m.structure);
        if let Some(n) = note {
            v["restitution_note"] = n.into();
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("{name}");
        print!("{}", constants_table(&m.structure));
        if let Some(n) = note {
            println!("note: {n}");
        }
    }
    Ok(())
}
