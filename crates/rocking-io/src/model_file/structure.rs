//! The `[structure]` table: its `type`, the numeric keys of that type (a key of the other
//! type is named as such), the required keys, and the column stiffness given either as
//! `column_stiffness` or as `youngs_modulus` with `column_area`, never both ways.

use std::collections::HashMap;

use rocking::model::{AFrame, Block, Structure};
use rocking::units::DEFAULT_GRAVITY;
use toml_edit::TableLike;

use super::material::Material;
use super::reader::{Entry, Parser};
use super::schema::{NumKey, AFRAME_KEYS, AFRAME_REQUIRED, BLOCK_KEYS};
use super::ModelFileError;

/// The numeric keys given in a `[structure]` table, each with its value and its entry.
struct Values<'e, 'a> {
    /// The keys of the table's type.
    own: &'static [NumKey],
    given: HashMap<&'static str, (f64, &'e Entry<'a>)>,
}

impl<'e, 'a> Values<'e, 'a> {
    /// The value of `name`, if given.
    fn get(&self, name: &str) -> Option<f64> {
        self.given.get(name).map(|(v, _)| *v)
    }

    /// The entry of `name`, if given.
    fn entry(&self, name: &str) -> Option<&'e Entry<'a>> {
        self.given.get(name).map(|(_, e)| *e)
    }

    /// The value of `name`, or the error that it is missing, with what it is.
    fn required(&self, p: &Parser, name: &str) -> Result<f64, ModelFileError> {
        self.get(name).ok_or_else(|| {
            let k = self.own.iter().find(|k| k.name == name).expect("a key of the schema");
            p.missing(&format!("structure.{name}"), &k.described())
        })
    }
}

impl<'a> Parser<'a> {
    /// The structure of the `[structure]` table, gravity still the default, and the
    /// columns' material if the table gives one.
    pub(super) fn structure(
        &mut self,
        table: &'a dyn TableLike,
    ) -> Result<(Structure, Option<Material>), ModelFileError> {
        let entries = self.entries("structure", table);
        let type_entry = entries
            .iter()
            .find(|e| e.name == "type")
            .ok_or_else(|| self.missing("structure.type", "the structure type, \"a-frame\" or \"block\""))?;
        let ty = self.choice(type_entry, &["a-frame", "block"])?;
        let material = match entries.iter().find(|e| e.name == "material") {
            Some(e) if ty == "block" => {
                return Err(self.err_at(
                    e,
                    "key `structure.material` applies to type = \"a-frame\" only (the columns' \
                     material, for `rocking scale`), not to type = \"block\""
                        .into(),
                ))
            }
            Some(e) => Some(self.material(e)?),
            None => None,
        };
        let values = self.structure_values(&entries, ty)?;
        if let Some(m) = material {
            self.same_modulus(&values, &m)?;
        }
        let structure = if ty == "block" {
            self.block(&values)?
        } else {
            self.aframe(&values)?
        };
        Ok((structure, material))
    }

    /// A `youngs_modulus` given for the stiffness is the material's, if both are given.
    fn same_modulus(&self, values: &Values, m: &Material) -> Result<(), ModelFileError> {
        match (values.get("youngs_modulus"), values.entry("youngs_modulus")) {
            (Some(e), Some(entry)) if e != m.youngs_modulus => Err(self.err_at(
                entry,
                format!(
                    "{} differs from structure.material.youngs_modulus = {}: the columns have one \
                     Young's modulus",
                    self.shown(entry),
                    crate::decimal::written(m.youngs_modulus)
                ),
            )),
            _ => Ok(()),
        }
    }

    /// The numeric keys of `entries` (all but `type`), each checked to be a key of `ty`.
    fn structure_values<'e>(&self, entries: &'e [Entry<'a>], ty: &str) -> Result<Values<'e, 'a>, ModelFileError> {
        let (own, other, other_ty): (&'static [NumKey], &[NumKey], &str) = if ty == "a-frame" {
            (&AFRAME_KEYS, &BLOCK_KEYS, "block")
        } else {
            (&BLOCK_KEYS, &AFRAME_KEYS, "a-frame")
        };
        let mut given = HashMap::new();
        for e in entries.iter().filter(|e| e.name != "type" && e.name != "material") {
            match own.iter().find(|k| k.name == e.name) {
                Some(k) => {
                    let v = self.number(e, &k.expected())?;
                    given.insert(k.name, (v, e));
                }
                None if other.iter().any(|k| k.name == e.name) => {
                    return Err(self.err_at(
                        e,
                        format!(
                            "key `{}` applies to type = \"{other_ty}\" only, \
                             not to type = \"{ty}\"",
                            e.full
                        ),
                    ))
                }
                None => {
                    let mut names = vec!["type"];
                    names.extend(own.iter().map(|k| k.name));
                    if ty == "a-frame" {
                        names.push("material");
                    }
                    return Err(self.unknown(e, &names));
                }
            }
        }
        Ok(Values { own, given })
    }

    /// A block of `values`.
    fn block(&self, values: &Values) -> Result<Structure, ModelFileError> {
        let b = Block {
            mass: values.required(self, "mass")?,
            half_width: values.required(self, "half_width")?,
            half_height: values.required(self, "half_height")?,
            gravity: DEFAULT_GRAVITY,
        };
        Ok(Structure::Block(b))
    }

    /// An A-frame of `values`, its stiffness k = EA/R when given by modulus and area.
    fn aframe(&self, values: &Values) -> Result<Structure, ModelFileError> {
        let mut req = [0.0; 4];
        for (slot, name) in req.iter_mut().zip(AFRAME_REQUIRED) {
            *slot = values.required(self, name)?;
        }
        self.stiffness_given_one_way(values)?;
        let mut f = AFrame {
            height: req[0],
            half_width: req[1],
            deck_weight: req[2],
            column_weight: req[3],
            column_stiffness: values.get("column_stiffness"),
            column_capacity: values.get("column_capacity"),
            gravity: DEFAULT_GRAVITY,
        };
        if let (Some(e), Some(a)) = (values.get("youngs_modulus"), values.get("column_area")) {
            f.validate().map_err(|e| self.model_error(e))?;
            f = f.with_modulus_and_area(e, a).map_err(|e| self.model_error(e))?;
        }
        Ok(Structure::AFrame(f))
    }

    /// The column stiffness is given as `column_stiffness`, or as `youngs_modulus` and
    /// `column_area` together, or not at all: not both ways, not one of the pair alone.
    fn stiffness_given_one_way(&self, values: &Values) -> Result<(), ModelFileError> {
        let (k, e_mod, area) = (
            values.entry("column_stiffness"),
            values.entry("youngs_modulus"),
            values.entry("column_area"),
        );
        if let (Some(ke), Some(other)) = (k, e_mod.or(area)) {
            return Err(self.err_at(
                ke,
                format!(
                    "structure.column_stiffness is given together with {}: give either \
                     column_stiffness = EA/R [N/m], or youngs_modulus [Pa] and column_area [m^2], \
                     not both",
                    other.full
                ),
            ));
        }
        let lone = match (e_mod, area) {
            (Some(e), None) => Some((e, "structure.column_area")),
            (None, Some(a)) => Some((a, "structure.youngs_modulus")),
            _ => None,
        };
        match lone {
            Some((e, missing)) => Err(self.err_at(
                e,
                format!(
                    "{} is given without {missing}: \
                     give both (k = EA/R), or column_stiffness [N/m] instead",
                    e.full
                ),
            )),
            None => Ok(()),
        }
    }
}
