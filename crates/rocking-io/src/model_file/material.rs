//! `structure.material = { youngs_modulus, density }`: the columns' material, which the
//! similitude of `rocking scale` needs (the stress scale E_model/E_prototype and the
//! columns' weight ρ g A R); the dynamics do not use it.

use toml_edit::TableLike;

use super::reader::{Entry, Parser};
use super::ModelFileError;

/// The columns' material of an A-frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E \[Pa\], finite, > 0.
    pub youngs_modulus: f64,
    /// Density ρ \[kg/m³\], finite, > 0.
    pub density: f64,
}

/// The keys of the material table.
const MATERIAL_KEYS: [&str; 2] = ["youngs_modulus", "density"];
const EXPECTED: &str = "a table { youngs_modulus = E [Pa], density = rho [kg/m^3] }";

impl<'a> Parser<'a> {
    /// The material table of `e` (inline or `[structure.material]`), both keys required,
    /// each a finite number > 0.
    pub(super) fn material(&mut self, e: &Entry<'a>) -> Result<Material, ModelFileError> {
        let t: &'a dyn TableLike = self.table(e, EXPECTED)?;
        let (mut youngs, mut density) = (None, None);
        for k in self.entries("structure.material", t) {
            let (slot, unit) = match k.name {
                "youngs_modulus" => (&mut youngs, "Pa"),
                "density" => (&mut density, "kg/m^3"),
                _ => return Err(self.unknown(&k, &MATERIAL_KEYS)),
            };
            let expected = format!("a finite number > 0 [{unit}]");
            let v = self.number(&k, &expected)?;
            if !(v.is_finite() && v > 0.0) {
                return Err(self.err_at(&k, format!("{} is out of range: expected {expected}", self.shown(&k))));
            }
            *slot = Some(v);
        }
        let missing = |key: &str, what: &str| {
            self.err_at(
                e,
                format!("structure.material has no `{key}` ({what}): expected {EXPECTED}"),
            )
        };
        Ok(Material {
            youngs_modulus: youngs.ok_or_else(|| missing("youngs_modulus", "Young's modulus E [Pa], > 0"))?,
            density: density.ok_or_else(|| missing("density", "the density rho [kg/m^3], > 0"))?,
        })
    }
}
