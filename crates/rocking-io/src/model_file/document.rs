//! The top level of a model file: its two tables, `[structure]` (required) and `[analysis]`
//! (optional), read in turn, then the whole checked by the library (`validate` and
//! `System::new`) so that a [`ModelFile`] is one the program can run.

use rocking::dynamics::System;
use rocking::model::Structure;
use toml_edit::TableLike;

use super::reader::Parser;
use super::schema::RawAnalysis;
use super::{GivenDt, ModelFile, ModelFileError};

/// The tables a model file may have.
const TABLES: [&str; 2] = ["structure", "analysis"];

/// The two tables of the top level, as found.
struct Tables<'a> {
    structure: &'a dyn TableLike,
    analysis: Option<&'a dyn TableLike>,
}

impl<'a> Parser<'a> {
    /// The model file whose top level is `root`.
    pub(super) fn model(&mut self, root: &'a dyn TableLike) -> Result<ModelFile, ModelFileError> {
        let tables = self.tables(root)?;
        let (mut structure, material) = self.structure(tables.structure)?;
        let raw = match tables.analysis {
            Some(t) => self.analysis(t)?,
            None => RawAnalysis::default(),
        };
        match &mut structure {
            Structure::AFrame(f) => f.gravity = raw.gravity,
            Structure::Block(b) => b.gravity = raw.gravity,
        }
        structure.validate().map_err(|e| self.model_error(e))?;
        let analysis = raw.resolve(&structure);
        analysis.validate().map_err(|e| self.model_error(e))?;
        System::new(&structure, &analysis).map_err(|e| self.model_error(e))?;
        let dt = raw.dt.map(|value| self.given_dt(value));
        Ok(ModelFile {
            structure,
            analysis,
            dt,
            material,
        })
    }

    /// The `[structure]` and `[analysis]` tables of `root`; any other key or table is an error.
    fn tables(&mut self, root: &'a dyn TableLike) -> Result<Tables<'a>, ModelFileError> {
        let mut structure = None;
        let mut analysis = None;
        for e in self.entries("", root) {
            match e.name {
                "structure" => structure = Some(self.table(&e, "a table")?),
                "analysis" => analysis = Some(self.table(&e, "a table")?),
                _ if e.item.is_table_like() => {
                    return Err(self.err_at(
                        &e,
                        format!("unknown table `{}` (expected one of: {})", e.full, TABLES.join(", ")),
                    ))
                }
                _ => {
                    return Err(self.err_at(
                        &e,
                        format!(
                            "unknown key `{}` at the top level (keys belong in the tables: {})",
                            e.full,
                            TABLES.join(", ")
                        ),
                    ))
                }
            }
        }
        let structure = structure.ok_or_else(|| {
            self.err(
                None,
                Some("structure"),
                "missing table `[structure]` (the structure: type = \"a-frame\" or \"block\")".into(),
            )
        })?;
        Ok(Tables { structure, analysis })
    }

    /// The file's `analysis.dt = value`, with where it is given and as it is written.
    fn given_dt(&self, value: f64) -> GivenDt {
        GivenDt {
            value,
            location: self
                .err(self.lines.get("analysis.dt").copied(), None, String::new())
                .location(),
            raw: self
                .raw
                .get("analysis.dt")
                .cloned()
                .unwrap_or_else(|| value.to_string()),
        }
    }
}
