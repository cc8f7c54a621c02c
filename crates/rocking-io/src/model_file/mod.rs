//! Model files: a structure and its analysis options in TOML, SI units.
//!
//! ```toml
//! [structure]
//! type = "a-frame"          # "a-frame" | "block"
//! height = 2.0              # h [m] > 0
//! half_width = 0.2          # b [m] > 0, axis to each foot (rotation centre)
//! deck_weight = 1.789e4     # W [N] > 0
//! column_weight = 171.2     # P [N] >= 0, each column
//! youngs_modulus = 203e9    # E [Pa] > 0 (or column_stiffness = EA/R [N/m] > 0)
//! column_area = 0.00111     # A [m^2] > 0
//! column_capacity = 3.36e5  # P_cr [N] > 0, optional
//! material = { youngs_modulus = 203e9, density = 7850.0 }  # optional, for `rocking scale`
//!
//! [analysis]                # the whole table and each key optional
//! kind = "flexible"
//! law = "nonlinear"
//! restitution = "momentum"
//! overturn_angle = "fall"
//! dt = 6.25e-4            # optional: without it the program chooses one
//! gravity = 9.81
//! damping = { sticking_horizontal = 0.0, sticking_vertical = 0.0, rocking_axial = 0.0 }
//! ```
//!
//! # `[structure]` (required)
//!
//! | key | meaning | unit | range |
//! |---|---|---|---|
//! | `type` | `"a-frame"` (the pier of Chen et al. 2006) or `"block"` (Housner's block) | - | required |
//!
//! An A-frame (`type = "a-frame"`):
//!
//! | key | meaning | unit | range |
//! |---|---|---|---|
//! | `height` | height h of the apex (deck) above the feet | m | finite, > 0, required |
//! | `half_width` | half-width b, from the axis to each foot (the rocking centre) | m | finite, > 0, required |
//! | `deck_weight` | deck weight W, lumped at the apex | N | finite, > 0, required |
//! | `column_weight` | weight P of one column | N | finite, >= 0, required |
//! | `column_stiffness` | axial stiffness k = EA/R of one column | N/m | finite, > 0, optional |
//! | `youngs_modulus` | Young's modulus E of the columns | Pa | finite, > 0, with `column_area` |
//! | `column_area` | cross-section area A of one column | m² (`m^2`) | finite, > 0, with `youngs_modulus` |
//! | `column_capacity` | axial capacity P_cr of one column (P/P_cr and tension of Table II) | N | finite, > 0, optional |
//! | `material` | the columns' material, a table `{ youngs_modulus = E [Pa], density = ρ [kg/m³] }`: what `rocking scale` takes as the prototype's material; the dynamics do not use it | Pa, kg/m³ (`kg/m^3`) | each finite, > 0, optional; a `youngs_modulus` given beside it must equal its own |
//!
//! The column stiffness is given either as `column_stiffness` or as `youngs_modulus` and
//! `column_area` together (then k = EA/R with R = √(h² + b²)), never both ways. Without
//! either, the frame is rigid and only `kind = "rigid"` applies.
//!
//! A block (`type = "block"`):
//!
//! | key | meaning | unit | range |
//! |---|---|---|---|
//! | `mass` | mass m | kg | finite, > 0, required |
//! | `half_width` | half-width b | m | finite, > 0, required |
//! | `half_height` | half-height h (height of the centre of mass) | m | finite, > 0, required |
//!
//! # `[analysis]` (optional, as is each key)
//!
//! | key | meaning | unit | range, default |
//! |---|---|---|---|
//! | `kind` | `"flexible"`, `"rigid"` or `"fixed"` | - | default `"flexible"` for an A-frame with a column stiffness, `"rigid"` for a rigid frame or a block (a block allows `"rigid"` only) |
//! | `law` | rocking law: `"nonlinear"`, `"linear"` or `"housner"` (blocks only) | - | default `"nonlinear"` |
//! | `restitution` | `"momentum"` (γ = 1 − 2Mb²/I_o), `"paper"` (Eq. 9 as printed, A-frame only) or a number | - | number in (0, 1]; default `"momentum"` |
//! | `overturn_angle` | `"fall"` (the motion goes on past α; overturned at π/2, or by the energy test once the ground is at rest), `"alpha"` (overturned when the centre of mass is over the pivot) or `"theta-cr"` (at atan(b/h)) | - | default `"fall"` |
//! | `dt` | time step | s | finite, > 0; default: none, [`ModelFile::dt`] is `None` and the program chooses one from the model and the excitation (`rocking::analysis::timestep`) |
//! | `gravity` | gravitational acceleration g (sets the structure's g) | m/s² (`m/s^2`) | finite, > 0; default 9.81 |
//! | `damping` | table of modal damping ratios `sticking_horizontal` (ζ1), `sticking_vertical` (ζ2), `rocking_axial` (ζv) | - | each in [0, 1); default 0 |
//!
//! `damping` may be an inline table or an `[analysis.damping]` table.
//!
//! # Errors
//!
//! Every error is one line, `FILE:LINE: message` (or `FILE: message` when there is no line,
//! such as for a missing key), naming the key with its table, the value and the valid
//! range with its unit:
//!
//! ```text
//! pier.toml:3: structure.height = -2 is out of range: expected a finite number > 0 [m]
//! ```
//!
//! # Layout
//!
//! - `error`: [`ModelFileError`], the one-line message with its file, line and key;
//! - `schema`: the keys of each table, their units and ranges, and the defaults;
//! - `reader`: the walk over the TOML document, recording each key's line and text,
//!   and the typed reading of one value;
//! - `document`: the top level, its two tables, and the final check by the library;
//! - `structure`: the `[structure]` table;
//! - `material`: the columns' material, `structure.material`;
//! - `analysis`: the `[analysis]` table;
//! - `library_error`: a library error said at its key and line;
//! - `edit`: a model with some keys changed ([`with_keys`]), read again as a file.

mod analysis;
mod document;
mod edit;
mod error;
mod library_error;
mod material;
mod reader;
mod schema;
mod structure;

use std::io::BufRead;

use rocking::model::{Analysis, Structure};
use toml_edit::ImDocument;

pub use edit::{with_keys, KeyValue};
pub use error::ModelFileError;
pub use material::Material;
use reader::{line_of, Parser};

/// A parsed and validated model file: the structure and how it is analysed.
///
/// Every value is within its documented range and `System::new(&structure, &analysis)`
/// succeeds for it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelFile {
    /// The structure, SI units, with `gravity` set from `analysis.gravity`.
    pub structure: Structure,
    /// The analysis options. Without `dt` in the file, `analysis.dt` is
    /// `Analysis::default().dt` until the program resolves it ([`ModelFile::dt`] is `None`).
    pub analysis: Analysis,
    /// The time step the file gives, if it gives one.
    pub dt: Option<GivenDt>,
    /// The columns' material (an A-frame's `structure.material`), if the file gives one.
    pub material: Option<Material>,
}

/// A time step given in a model file, with where it is given.
#[derive(Debug, Clone, PartialEq)]
pub struct GivenDt {
    /// The step \[s\], finite, > 0.
    pub value: f64,
    /// `FILE:LINE` (or `FILE`) where it is given, for messages about it.
    pub location: String,
    /// The value as written in the file.
    pub raw: String,
}

/// Reads a model file from `reader`; `source` is the file name used in messages.
///
/// A read error or text that is not UTF-8 is reported as a [`ModelFileError`] without a line.
pub fn read_model<R: BufRead>(mut reader: R, source: &str) -> Result<ModelFile, ModelFileError> {
    let mut text = String::new();
    reader
        .read_to_string(&mut text)
        .map_err(|e| ModelFileError::new(source, None, None, format!("cannot read: {e}")))?;
    parse_model(&text, source)
}

/// Parses and validates the model file `text`; `source` is the file name used in messages.
pub fn parse_model(text: &str, source: &str) -> Result<ModelFile, ModelFileError> {
    let doc = ImDocument::parse(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        let msg = e.message().trim().replace('\n', "; ");
        ModelFileError::new(source, line, None, format!("TOML syntax error: {msg}"))
    })?;
    Parser::new(text, source).model(doc.as_table())
}
