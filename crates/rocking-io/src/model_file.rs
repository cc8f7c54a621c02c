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
//! This file is long (about 740 lines, 80 of them this reference): the reader and every
//! message it gives are kept together. About 90 lines of it restate library rules
//! (`Parser::model_error`, `Parser::combinations`) and go once the library's errors carry
//! a kind with the parameter; split it then.

use std::collections::HashMap;
use std::io::BufRead;
use std::str::FromStr;

use rocking::dynamics::System;
use rocking::error::{alternatives, Shape};
use rocking::model::{AFrame, Analysis, Block, Damping, Kind, Law, OverturnAngle, Restitution, Structure};
use rocking::units::DEFAULT_GRAVITY;
use rocking::{ModelError, Parameter};
use toml_edit::{ImDocument, Item, TableLike, Value};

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

/// What is wrong with a model file: one line, `FILE:LINE: message` or `FILE: message`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: {message}", self.location())]
pub struct ModelFileError {
    file: String,
    line: Option<usize>,
    key: Option<String>,
    message: String,
}

/// A model file that cannot be read or is wrong is bad input.
impl rocking::Kinded for ModelFileError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}

impl ModelFileError {
    fn new(file: &str, line: Option<usize>, key: Option<&str>, message: String) -> Self {
        ModelFileError {
            file: file.to_string(),
            line,
            key: key.map(str::to_string),
            message,
        }
    }
    /// `FILE:LINE`, or `FILE` when the problem is not at one line.
    pub fn location(&self) -> String {
        match self.line {
            Some(l) => format!("{}:{l}", self.file),
            None => self.file.clone(),
        }
    }
    /// The line (1-based) where the problem is, when it is at one place in the file.
    pub fn line(&self) -> Option<usize> {
        self.line
    }
    /// The key concerned, with its table (`structure.height`, `analysis.damping.rocking_axial`),
    /// when there is one.
    pub fn key(&self) -> Option<&str> {
        self.key.as_deref()
    }
    /// The file name given to [`parse_model`] / [`read_model`].
    pub fn file(&self) -> &str {
        &self.file
    }
    /// The message without the `FILE:LINE: ` prefix.
    pub fn message(&self) -> &str {
        &self.message
    }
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
    let mut p = Parser {
        text,
        source,
        lines: HashMap::new(),
        raw: HashMap::new(),
    };
    p.model(doc.as_table())
}

/// 1-based line of the byte offset `pos` in `text`.
fn line_of(text: &str, pos: usize) -> usize {
    let pos = pos.min(text.len());
    text.as_bytes()[..pos].iter().filter(|&&c| c == b'\n').count() + 1
}

/// A numeric key: its name, what it is, its unit and its range.
struct NumKey {
    name: &'static str,
    what: &'static str,
    unit: &'static str,
    range: &'static str,
}

impl NumKey {
    /// As the rocking crate words it: `a finite number > 0 [m]`.
    fn expected(&self) -> String {
        format!("a finite number {} [{}]", self.range, self.unit)
    }
    /// `the deck weight W [N], > 0`.
    fn described(&self) -> String {
        format!("{} [{}], {}", self.what, self.unit, self.range)
    }
}

const fn nk(name: &'static str, what: &'static str, unit: &'static str, range: &'static str) -> NumKey {
    NumKey {
        name,
        what,
        unit,
        range,
    }
}

const AFRAME_KEYS: [NumKey; 8] = [
    nk("height", "the height h of the apex above the feet", "m", "> 0"),
    nk("half_width", "the half-width b, axis to each foot", "m", "> 0"),
    nk("deck_weight", "the deck weight W", "N", "> 0"),
    nk("column_weight", "the weight P of one column", "N", ">= 0"),
    nk("youngs_modulus", "Young's modulus E of the columns", "Pa", "> 0"),
    nk("column_area", "the cross-section area A of one column", "m^2", "> 0"),
    nk(
        "column_stiffness",
        "the axial stiffness k = EA/R of one column",
        "N/m",
        "> 0",
    ),
    nk("column_capacity", "the axial capacity P_cr of one column", "N", "> 0"),
];
const AFRAME_REQUIRED: [&str; 4] = ["height", "half_width", "deck_weight", "column_weight"];

const BLOCK_KEYS: [NumKey; 3] = [
    nk("mass", "the mass m", "kg", "> 0"),
    nk("half_width", "the half-width b", "m", "> 0"),
    nk("half_height", "the half-height h", "m", "> 0"),
];

const DT: NumKey = nk("dt", "the time step", "s", "> 0");
const GRAVITY: NumKey = nk("gravity", "the gravitational acceleration g", "m/s^2", "> 0");
const DAMPING_KEYS: [&str; 3] = ["sticking_horizontal", "sticking_vertical", "rocking_axial"];
const DAMPING_EXPECTED: &str = "a damping ratio in [0, 1)";
const ANALYSIS_KEYS: [&str; 7] = [
    "kind",
    "law",
    "restitution",
    "overturn_angle",
    "dt",
    "gravity",
    "damping",
];
const RESTITUTION_EXPECTED: &str = "\"momentum\", \"paper\" or a number in (0, 1]";

/// One key of a table, as found in the file.
struct Entry<'a> {
    /// Name within its table.
    name: &'a str,
    /// Name with its table: `structure.height`.
    full: String,
    /// 1-based line.
    line: Option<usize>,
    item: &'a Item,
}

struct Parser<'a> {
    text: &'a str,
    source: &'a str,
    /// Line of every key seen, by full name.
    lines: HashMap<String, usize>,
    /// The value of every key seen, as written, by full name.
    raw: HashMap<String, String>,
}

/// Raw analysis options, before defaults that depend on the structure.
struct RawAnalysis {
    kind: Option<Kind>,
    law: Law,
    restitution: Restitution,
    overturn_angle: OverturnAngle,
    /// `None` when the file does not give one.
    dt: Option<f64>,
    gravity: f64,
    damping: Damping,
}

impl Default for RawAnalysis {
    /// The defaults of an `[analysis]` table that is absent or empty.
    fn default() -> Self {
        let d = Analysis::default();
        RawAnalysis {
            kind: None,
            law: d.law,
            restitution: d.restitution,
            overturn_angle: d.overturn_angle,
            dt: None,
            gravity: DEFAULT_GRAVITY,
            damping: d.damping,
        }
    }
}

/// `"a" or "b"`, `"a", "b" or "c"`.
fn choices_text(choices: &[&str]) -> String {
    let quoted: Vec<String> = choices.iter().map(|c| format!("\"{c}\"")).collect();
    match quoted.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

fn type_name(item: &Item) -> &'static str {
    match item {
        Item::None => "nothing",
        Item::Table(_) => "a table",
        Item::ArrayOfTables(_) => "an array of tables",
        Item::Value(v) => match v {
            Value::String(_) => "a string",
            Value::Integer(_) => "an integer",
            Value::Float(_) => "a float",
            Value::Boolean(_) => "a boolean",
            Value::Datetime(_) => "a date-time",
            Value::Array(_) => "an array",
            Value::InlineTable(_) => "an inline table",
        },
    }
}

impl<'a> Parser<'a> {
    fn err(&self, line: Option<usize>, key: Option<&str>, message: String) -> ModelFileError {
        ModelFileError::new(self.source, line, key, message)
    }

    fn err_at(&self, e: &Entry, message: String) -> ModelFileError {
        self.err(e.line, Some(&e.full), message)
    }

    /// The keys of `table` in file order, recording their lines.
    fn entries(&mut self, prefix: &str, table: &'a dyn TableLike) -> Vec<Entry<'a>> {
        let mut out = Vec::new();
        for (name, item) in table.iter() {
            let span = table
                .get_key_value(name)
                .and_then(|(k, _)| k.span())
                .or_else(|| item.span());
            let line = span.map(|s| line_of(self.text, s.start));
            let full = if prefix.is_empty() {
                name.to_string()
            } else {
                format!("{prefix}.{name}")
            };
            if let Some(l) = line {
                self.lines.insert(full.clone(), l);
            }
            if let Some(s) = item.as_value().and_then(Value::span) {
                self.raw.insert(full.clone(), self.text[s].trim().to_string());
            }
            out.push(Entry { name, full, line, item });
        }
        out
    }

    /// `structure.height = "2 m"`, or `structure.height` for a table.
    fn shown(&self, e: &Entry) -> String {
        match e.item {
            Item::Value(v) => match v.span() {
                Some(s) => format!("{} = {}", e.full, self.text[s].trim()),
                None => format!("{} = {}", e.full, v.to_string().trim()),
            },
            _ => e.full.clone(),
        }
    }

    fn wrong_type(&self, e: &Entry, expected: &str) -> ModelFileError {
        self.err_at(
            e,
            format!(
                "{} has the wrong type: expected {expected}, found {}",
                self.shown(e),
                type_name(e.item)
            ),
        )
    }

    fn table(&self, e: &Entry<'a>, expected: &str) -> Result<&'a dyn TableLike, ModelFileError> {
        match e.item {
            Item::Table(t) => Ok(t),
            Item::Value(Value::InlineTable(t)) => Ok(t),
            _ => Err(self.wrong_type(e, expected)),
        }
    }

    fn number(&self, e: &Entry, expected: &str) -> Result<f64, ModelFileError> {
        match e.item {
            Item::Value(Value::Float(f)) => Ok(*f.value()),
            Item::Value(Value::Integer(i)) => Ok(*i.value() as f64),
            _ => Err(self.wrong_type(e, expected)),
        }
    }

    /// An option given by name (`kind = "rigid"`), parsed by the library's `FromStr`; the
    /// error names the key, its line and every name that `all` has.
    fn named<T: FromStr + Copy>(&self, e: &Entry, all: &[T], name: fn(T) -> &'static str) -> Result<T, ModelFileError> {
        let names: Vec<&'static str> = all.iter().map(|v| name(*v)).collect();
        let expected = choices_text(&names);
        match e.item {
            Item::Value(Value::String(s)) => s
                .value()
                .parse::<T>()
                .map_err(|_| self.err_at(e, format!("{}: expected {expected}", self.shown(e)))),
            _ => Err(self.wrong_type(e, &expected)),
        }
    }

    fn choice(&self, e: &Entry, choices: &[&'static str]) -> Result<&'static str, ModelFileError> {
        let expected = choices_text(choices);
        match e.item {
            Item::Value(Value::String(s)) => choices
                .iter()
                .find(|c| **c == s.value().as_str())
                .copied()
                .ok_or_else(|| self.err_at(e, format!("{}: expected {expected}", self.shown(e)))),
            _ => Err(self.wrong_type(e, &expected)),
        }
    }

    fn unknown(&self, e: &Entry, expected: &[&str]) -> ModelFileError {
        self.err_at(
            e,
            format!("unknown key `{}` (expected one of: {})", e.full, expected.join(", ")),
        )
    }

    fn missing(&self, key: &str, description: &str) -> ModelFileError {
        self.err(None, Some(key), format!("missing key `{key}` ({description})"))
    }

    /// An error of the rocking crate, said at its key and line: the parameter carries its
    /// key, the kind's fields give the message.
    fn model_error(&self, e: ModelError) -> ModelFileError {
        let (key, message) = match e {
            ModelError::OutOfRange {
                parameter,
                value,
                expected,
            } => {
                let key = key_of(&parameter);
                let shown = match self.raw.get(&key) {
                    Some(raw) => raw.clone(),
                    None => value.to_string(),
                };
                let message = format!("{key} = {shown} is out of range: expected {expected}");
                (key, message)
            }
            ModelError::NotApplicable {
                option,
                value,
                defined_in,
                given,
                instead,
            } => {
                let key = key_of(&option);
                let defined = defined_in.map(|d| format!(" (the paper's {d})")).unwrap_or_default();
                let (other, given) = (noun(given.other()), noun(given));
                let message =
                    format!("{key} = \"{value}\"{defined} applies to {other} only; use {instead} for {given}");
                (key, message)
            }
            ModelError::OnlyValue {
                option,
                value,
                given,
                only,
            } => {
                let key = key_of(&option);
                let given = noun(given);
                let message = format!(
                    "{key} = \"{value}\" does not apply to {given}: {given} is analysed with {} = {only}",
                    option.name
                );
                (key, message)
            }
            ModelError::Needs {
                option,
                value,
                needs,
                give,
            } => {
                let key = key_of(&option);
                let message = format!("{key} = \"{value}\" needs {needs}: give {}", alternatives(give, key_of));
                (key, message)
            }
            other => return self.err(None, None, other.to_string()),
        };
        self.err(self.lines.get(&key).copied(), Some(&key), message)
    }

    fn model(&mut self, root: &'a dyn TableLike) -> Result<ModelFile, ModelFileError> {
        const TABLES: [&str; 2] = ["structure", "analysis"];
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
        let mut structure = self.structure(structure)?;
        let raw = match analysis {
            Some(t) => self.analysis(t)?,
            None => RawAnalysis::default(),
        };
        match &mut structure {
            Structure::AFrame(f) => f.gravity = raw.gravity,
            Structure::Block(b) => b.gravity = raw.gravity,
        }
        structure.validate().map_err(|e| self.model_error(e))?;
        let stiff = match &structure {
            Structure::AFrame(f) => f.column_stiffness.is_some(),
            Structure::Block(_) => false,
        };
        let kind = raw.kind.unwrap_or(if stiff { Kind::Flexible } else { Kind::Rigid });
        let analysis = Analysis {
            kind,
            law: raw.law,
            restitution: raw.restitution,
            overturn_angle: raw.overturn_angle,
            dt: raw.dt.unwrap_or(Analysis::default().dt),
            damping: raw.damping,
        };
        analysis.validate().map_err(|e| self.model_error(e))?;
        System::new(&structure, &analysis).map_err(|e| self.model_error(e))?;
        let dt = raw.dt.map(|value| GivenDt {
            value,
            location: self
                .err(self.lines.get("analysis.dt").copied(), None, String::new())
                .location(),
            raw: self
                .raw
                .get("analysis.dt")
                .cloned()
                .unwrap_or_else(|| value.to_string()),
        });
        Ok(ModelFile {
            structure,
            analysis,
            dt,
        })
    }

    // About 100 lines: the `[structure]` table's two types share the reading of `type` and
    // the check of every key against the type's list; the rest is one line per key.
    fn structure(&mut self, table: &'a dyn TableLike) -> Result<Structure, ModelFileError> {
        let entries = self.entries("structure", table);
        let type_entry = entries
            .iter()
            .find(|e| e.name == "type")
            .ok_or_else(|| self.missing("structure.type", "the structure type, \"a-frame\" or \"block\""))?;
        let ty = self.choice(type_entry, &["a-frame", "block"])?;
        let (own, other, other_ty): (&[NumKey], &[NumKey], &str) = if ty == "a-frame" {
            (&AFRAME_KEYS, &BLOCK_KEYS, "block")
        } else {
            (&BLOCK_KEYS, &AFRAME_KEYS, "a-frame")
        };
        let mut values: HashMap<&str, (f64, &Entry)> = HashMap::new();
        for e in &entries {
            if e.name == "type" {
                continue;
            }
            match own.iter().find(|k| k.name == e.name) {
                Some(k) => {
                    let v = self.number(e, &k.expected())?;
                    values.insert(k.name, (v, e));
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
                    return Err(self.unknown(e, &names));
                }
            }
        }
        let get = |name: &str| values.get(name).map(|(v, _)| *v);
        let required = |name: &str| -> Result<f64, ModelFileError> {
            get(name).ok_or_else(|| {
                let k = own.iter().find(|k| k.name == name).expect("a key of the schema");
                self.missing(&format!("structure.{name}"), &k.described())
            })
        };
        if ty == "block" {
            let b = Block {
                mass: required("mass")?,
                half_width: required("half_width")?,
                half_height: required("half_height")?,
                gravity: DEFAULT_GRAVITY,
            };
            return Ok(Structure::Block(b));
        }
        let mut req = [0.0; 4];
        for (slot, name) in req.iter_mut().zip(AFRAME_REQUIRED) {
            *slot = required(name)?;
        }
        let entry = |name: &str| values.get(name).map(|(_, e)| *e);
        let (k, e_mod, area) = (entry("column_stiffness"), entry("youngs_modulus"), entry("column_area"));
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
        if let Some((e, missing)) = lone {
            return Err(self.err_at(
                e,
                format!(
                    "{} is given without {missing}: \
                     give both (k = EA/R), or column_stiffness [N/m] instead",
                    e.full
                ),
            ));
        }
        let mut f = AFrame {
            height: req[0],
            half_width: req[1],
            deck_weight: req[2],
            column_weight: req[3],
            column_stiffness: get("column_stiffness"),
            column_capacity: get("column_capacity"),
            gravity: DEFAULT_GRAVITY,
        };
        if let (Some(e), Some(a)) = (get("youngs_modulus"), get("column_area")) {
            f.validate().map_err(|e| self.model_error(e))?;
            f = f.with_modulus_and_area(e, a).map_err(|e| self.model_error(e))?;
        }
        Ok(Structure::AFrame(f))
    }

    fn analysis(&mut self, table: &'a dyn TableLike) -> Result<RawAnalysis, ModelFileError> {
        let mut a = RawAnalysis::default();
        for e in self.entries("analysis", table) {
            match e.name {
                "kind" => a.kind = Some(self.named(&e, &Kind::ALL, Kind::name)?),
                "law" => a.law = self.named(&e, &Law::ALL, Law::name)?,
                "overturn_angle" => a.overturn_angle = self.named(&e, &OverturnAngle::ALL, OverturnAngle::name)?,
                "restitution" => {
                    a.restitution = match e.item {
                        Item::Value(Value::String(s)) => Restitution::named(s.value()).map_err(|_| {
                            self.err_at(&e, format!("{}: expected {RESTITUTION_EXPECTED}", self.shown(&e)))
                        })?,
                        _ => {
                            let v = self.number(&e, RESTITUTION_EXPECTED)?;
                            Restitution::value(v).map_err(|err| self.model_error(err))?
                        }
                    }
                }
                "dt" => a.dt = Some(self.number(&e, &DT.expected())?),
                "gravity" => a.gravity = self.number(&e, &GRAVITY.expected())?,
                "damping" => {
                    let expected = format!("a table of damping ratios {{ {} }}", DAMPING_KEYS.join(", "));
                    let t = self.table(&e, &expected)?;
                    for d in self.entries("analysis.damping", t) {
                        let slot = match d.name {
                            "sticking_horizontal" => &mut a.damping.sticking_horizontal,
                            "sticking_vertical" => &mut a.damping.sticking_vertical,
                            "rocking_axial" => &mut a.damping.rocking_axial,
                            _ => return Err(self.unknown(&d, &DAMPING_KEYS)),
                        };
                        *slot = self.number(&d, DAMPING_EXPECTED)?;
                    }
                }
                _ => return Err(self.unknown(&e, &ANALYSIS_KEYS)),
            }
        }
        Ok(a)
    }
}

/// A parameter's key in the file (`structure.height`), or its name outside the model.
fn key_of(p: &Parameter) -> String {
    p.key().unwrap_or_else(|| p.name.to_string())
}

/// A type of structure as the file names it: `an a-frame`, `a block`.
fn noun(shape: Shape) -> &'static str {
    match shape {
        Shape::AFrame => "an a-frame",
        Shape::Block => "a block",
    }
}
