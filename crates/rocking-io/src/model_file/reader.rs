//! The walk over a parsed TOML document: the keys of a table in file order, each with its
//! line and its text as written (kept for messages), and the typed reading of one value
//! (a number, a table, a name from a list) whose errors name the key, its line and what was
//! expected.

use std::collections::HashMap;
use std::str::FromStr;

use toml_edit::{Item, TableLike, Value};

use super::ModelFileError;

/// 1-based line of the byte offset `pos` in `text`.
pub(super) fn line_of(text: &str, pos: usize) -> usize {
    let pos = pos.min(text.len());
    text.as_bytes()[..pos].iter().filter(|&&c| c == b'\n').count() + 1
}

/// One key of a table, as found in the file.
pub(super) struct Entry<'a> {
    /// Name within its table.
    pub(super) name: &'a str,
    /// Name with its table: `structure.height`.
    pub(super) full: String,
    /// 1-based line.
    pub(super) line: Option<usize>,
    pub(super) item: &'a Item,
}

/// The reader of one model file: its text, its name for messages, and what it has seen.
pub(super) struct Parser<'a> {
    text: &'a str,
    source: &'a str,
    /// Line of every key seen, by full name.
    pub(super) lines: HashMap<String, usize>,
    /// The value of every key seen, as written, by full name.
    pub(super) raw: HashMap<String, String>,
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

/// What a TOML item is, for "found ..." in a message: `a string`, `a table`.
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
    /// A reader of `text`, named `source` in messages, that has seen no key yet.
    pub(super) fn new(text: &'a str, source: &'a str) -> Self {
        Parser {
            text,
            source,
            lines: HashMap::new(),
            raw: HashMap::new(),
        }
    }

    pub(super) fn err(&self, line: Option<usize>, key: Option<&str>, message: String) -> ModelFileError {
        ModelFileError::new(self.source, line, key, message)
    }

    pub(super) fn err_at(&self, e: &Entry, message: String) -> ModelFileError {
        self.err(e.line, Some(&e.full), message)
    }

    /// The keys of `table` in file order, recording their lines.
    pub(super) fn entries(&mut self, prefix: &str, table: &'a dyn TableLike) -> Vec<Entry<'a>> {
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
    pub(super) fn shown(&self, e: &Entry) -> String {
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

    pub(super) fn table(&self, e: &Entry<'a>, expected: &str) -> Result<&'a dyn TableLike, ModelFileError> {
        match e.item {
            Item::Table(t) => Ok(t),
            Item::Value(Value::InlineTable(t)) => Ok(t),
            _ => Err(self.wrong_type(e, expected)),
        }
    }

    pub(super) fn number(&self, e: &Entry, expected: &str) -> Result<f64, ModelFileError> {
        match e.item {
            Item::Value(Value::Float(f)) => Ok(*f.value()),
            Item::Value(Value::Integer(i)) => Ok(*i.value() as f64),
            _ => Err(self.wrong_type(e, expected)),
        }
    }

    /// An option given by name (`kind = "rigid"`), parsed by the library's `FromStr`; the
    /// error names the key, its line and every name that `all` has.
    pub(super) fn named<T: FromStr + Copy>(
        &self,
        e: &Entry,
        all: &[T],
        name: fn(T) -> &'static str,
    ) -> Result<T, ModelFileError> {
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

    pub(super) fn choice(&self, e: &Entry, choices: &[&'static str]) -> Result<&'static str, ModelFileError> {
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

    pub(super) fn unknown(&self, e: &Entry, expected: &[&str]) -> ModelFileError {
        self.err_at(
            e,
            format!("unknown key `{}` (expected one of: {})", e.full, expected.join(", ")),
        )
    }

    pub(super) fn missing(&self, key: &str, description: &str) -> ModelFileError {
        self.err(None, Some(key), format!("missing key `{key}` ({description})"))
    }
}
