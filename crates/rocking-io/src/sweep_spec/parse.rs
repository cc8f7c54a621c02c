//! The parser of sweep specs: TOML with spans, every error at its key's line.

use super::*;
use rocking::excitation::PulseShape;
use rocking::model::Kind;
use std::path::Path;
use toml_edit::{ImDocument, Item, TableLike, Value};

mod vertical;

/// The keys of a block that give its vertical motion, allowed in every kind of block
/// (each checks where it goes: `parse/vertical.rs`).
const VERTICAL_KEYS: [&str; 3] = ["vertical_records", "vertical_channels", "vertical_harmonic"];

/// Parses the sweep spec `text`; `source` names it in messages, `base` is the folder that
/// relative paths in it are relative to.
pub fn parse_spec(text: &str, source: &str, base: &Path) -> Result<SweepSpec, SpecError> {
    let doc = ImDocument::parse(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_of(text, s.start));
        SpecError::Syntax {
            file: source.into(),
            line: Some(line),
            message: e.message().trim().replace('\n', "; "),
        }
    })?;
    let p = P { text, source, base };
    p.spec(doc.as_table())
}

/// 1-based line of the byte offset `pos` in `text`.
fn line_of(text: &str, pos: usize) -> usize {
    let pos = pos.min(text.len());
    text.as_bytes()[..pos].iter().filter(|&&c| c == b'\n').count() + 1
}

/// The parser: the text, for lines and messages.
struct P<'a> {
    text: &'a str,
    source: &'a str,
    base: &'a Path,
}

/// A key of a table: its name with its table, its line, its item.
struct Key<'a> {
    full: String,
    line: usize,
    item: &'a Item,
}

impl<'a> P<'a> {
    fn err(&self, line: usize, msg: String) -> SpecError {
        SpecError::Invalid {
            file: self.source.into(),
            line,
            message: msg,
        }
    }

    fn keys(&self, prefix: &str, t: &'a dyn TableLike, line: usize) -> Vec<Key<'a>> {
        t.iter()
            .map(|(name, item)| {
                let span = t
                    .get_key_value(name)
                    .and_then(|(k, _)| k.span())
                    .or_else(|| item.span());
                Key {
                    full: format!("{prefix}{name}"),
                    line: span.map_or(line, |s| line_of(self.text, s.start)),
                    item,
                }
            })
            .collect()
    }

    fn shown(&self, k: &Key) -> String {
        match k.item.as_value().and_then(Value::span) {
            Some(s) => format!("{} = {}", k.full, self.text[s].trim()),
            None => k.full.clone(),
        }
    }

    fn expected(&self, k: &Key, what: &str) -> SpecError {
        SpecError::Expected {
            file: self.source.into(),
            line: k.line,
            key: self.shown(k),
            expected: what.into(),
        }
    }

    fn unknown(&self, k: &Key, allowed: &[&str]) -> SpecError {
        SpecError::UnknownKey {
            file: self.source.into(),
            line: k.line,
            key: k.full.clone(),
            allowed: allowed.iter().map(|a| (*a).to_string()).collect(),
        }
    }

    fn table(&self, k: &Key<'a>) -> Result<&'a dyn TableLike, SpecError> {
        k.item.as_table_like().ok_or_else(|| self.expected(k, "a table"))
    }

    fn string(&self, k: &Key<'a>) -> Result<&'a str, SpecError> {
        k.item.as_str().ok_or_else(|| self.expected(k, "a string"))
    }

    fn number(&self, k: &Key, what: &str) -> Result<f64, SpecError> {
        let x = match k.item.as_value() {
            Some(Value::Float(f)) => *f.value(),
            Some(Value::Integer(i)) => *i.value() as f64,
            _ => return Err(self.expected(k, what)),
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.expected(k, what))
        }
    }

    fn spec(&self, root: &'a dyn TableLike) -> Result<SweepSpec, SpecError> {
        let mut model = None;
        let mut kinds = Vec::new();
        let mut vary = Vec::new();
        let mut motions = Vec::new();
        for k in self.keys("", root, 1) {
            match k.full.as_str() {
                "model" => (model, kinds) = self.model(&k)?,
                "vary" => vary = self.vary(&k)?,
                "motion" => motions = self.motions(&k)?,
                _ => return Err(self.unknown(&k, &["model", "vary", "motion"])),
            }
        }
        let model = model.ok_or_else(|| {
            self.err(
                1,
                "missing table [model] (preset = \"NAME\" or file = \"pier.toml\")".into(),
            )
        })?;
        if motions.is_empty() {
            return Err(self.err(1, "missing [[motion]]: a sweep needs at least one motion block".into()));
        }
        Ok(SweepSpec {
            source: self.source.to_string(),
            text: self.text.to_string(),
            model,
            kinds,
            vary,
            motions,
        })
    }

    fn model(&self, k: &Key<'a>) -> Result<(Option<ModelSource>, Vec<Kind>), SpecError> {
        let t = self.table(k)?;
        let mut source = None;
        let mut kinds = Vec::new();
        for e in self.keys("model.", t, k.line) {
            let s = match e.full.as_str() {
                "model.preset" => ModelSource::Preset(self.string(&e)?.to_string()),
                "model.file" => {
                    let written = self.string(&e)?.to_string();
                    let path = self.base.join(&written);
                    ModelSource::File { written, path }
                }
                "model.kinds" => {
                    kinds = self.kinds(&e)?;
                    continue;
                }
                _ => return Err(self.unknown(&e, &["preset", "file", "kinds"])),
            };
            if source.replace(s).is_some() {
                return Err(self.err(e.line, "[model]: give either preset or file, not both".into()));
            }
        }
        if source.is_none() {
            return Err(self.err(
                k.line,
                "[model]: missing preset = \"NAME\" or file = \"pier.toml\"".into(),
            ));
        }
        Ok((source, kinds))
    }

    fn kinds(&self, k: &Key) -> Result<Vec<Kind>, SpecError> {
        let names = self.strings(k, &Kind::ALL.map(Kind::name))?;
        // Each name is one of ALL's (checked by `strings`).
        Ok(names.iter().map(|n| n.parse().expect("a kind's name")).collect())
    }

    /// A string of `choices` or a non-empty array of them, without repeats.
    fn strings(&self, k: &Key, choices: &[&'static str]) -> Result<Vec<&'static str>, SpecError> {
        let what = format!("one of {} or an array of them", choices.join(", "));
        let items: Vec<&Value> = match k.item.as_value() {
            Some(Value::Array(a)) => a.iter().collect(),
            Some(v @ Value::String(_)) => vec![v],
            _ => return Err(self.expected(k, &what)),
        };
        let mut out: Vec<&'static str> = Vec::new();
        for v in items {
            let c = v
                .as_str()
                .and_then(|s| choices.iter().find(|c| **c == s))
                .ok_or_else(|| self.expected(k, &what))?;
            if out.contains(c) {
                return Err(self.err(k.line, format!("{}: `{c}` is given twice", self.shown(k))));
            }
            out.push(c);
        }
        if out.is_empty() {
            return Err(self.expected(k, &what));
        }
        Ok(out)
    }

    fn vary(&self, k: &Key<'a>) -> Result<Vec<Vary>, SpecError> {
        let mut out = Vec::new();
        self.vary_keys("", self.table(k)?, k.line, &mut out)?;
        Ok(out)
    }

    /// The keys of `[vary]`, dotted ones (`damping.rocking_axial`) with their tables.
    fn vary_keys(&self, prefix: &str, t: &'a dyn TableLike, line: usize, out: &mut Vec<Vary>) -> Result<(), SpecError> {
        for e in self.keys(prefix, t, line) {
            match e.item.as_table_like() {
                Some(sub) if !sub.contains_key("from") => {
                    self.vary_keys(&format!("{}.", e.full), sub, e.line, out)?;
                }
                _ => {
                    let values = self.list(&e, "numbers")?;
                    out.push(Vary {
                        key: e.full.clone(),
                        line: e.line,
                        values,
                    });
                }
            }
        }
        Ok(())
    }

    /// A non-empty list of finite numbers: an array, one number, or {from, to, count}.
    fn list(&self, k: &Key<'a>, what: &str) -> Result<Vec<f64>, SpecError> {
        let expected = format!("{what}: an array, a number or {{ from = A, to = B, count = N }}");
        if let Some(t) = k.item.as_table_like() {
            return self.range(k, t, &expected);
        }
        let values: Vec<f64> = match k.item.as_value() {
            Some(Value::Array(a)) => a
                .iter()
                .map(|v| match v {
                    Value::Float(f) if f.value().is_finite() => Ok(*f.value()),
                    Value::Integer(i) => Ok(*i.value() as f64),
                    _ => Err(self.expected(k, &expected)),
                })
                .collect::<Result<_, _>>()?,
            _ => vec![self.number(k, &expected)?],
        };
        if values.is_empty() {
            return Err(self.expected(k, &expected));
        }
        Ok(values)
    }

    fn range(&self, k: &Key<'a>, t: &'a dyn TableLike, expected: &str) -> Result<Vec<f64>, SpecError> {
        let (mut from, mut to, mut count) = (None, None, None);
        for e in self.keys(&format!("{}.", k.full), t, k.line) {
            let x = self.number(&e, "a finite number")?;
            match e.full.rsplit('.').next() {
                Some("from") => from = Some(x),
                Some("to") => to = Some(x),
                Some("count") => count = Some((x, e.line)),
                _ => return Err(self.unknown(&e, &["from", "to", "count"])),
            }
        }
        let (Some(from), Some(to), Some((count, line))) = (from, to, count) else {
            return Err(self.expected(k, expected));
        };
        if !(count >= 1.0 && count.fract() == 0.0 && count <= 1e7) || (count == 1.0 && from != to) {
            return Err(self.err(
                line,
                format!(
                    "{}.count = {count}: expected a whole number >= 1 (>= 2 when from != to)",
                    k.full
                ),
            ));
        }
        Ok(rocking::analysis::range::evenly_spaced(from, to, count as usize))
    }

    /// A list of values each checked by `ok` (its range in words: `> 0 [s]`).
    fn checked(&self, k: &Key<'a>, what: &str, ok: fn(f64) -> bool) -> Result<Vec<f64>, SpecError> {
        let v = self.list(k, what)?;
        if let Some(bad) = v.iter().find(|x| !ok(**x)) {
            return Err(self.err(
                k.line,
                format!("{}: {bad} is out of range: expected {what}", self.shown(k)),
            ));
        }
        Ok(v)
    }

    fn seeds(&self, k: &Key<'a>) -> Result<Vec<u64>, SpecError> {
        const WHAT: &str = "seeds: whole numbers >= 0, an array, a number or { from = A, to = B }";
        let whole = |x: f64| x >= 0.0 && x.fract() == 0.0 && x < 9.0e15;
        if let Some(t) = k.item.as_table_like() {
            let (mut from, mut to) = (None, None);
            for e in self.keys(&format!("{}.", k.full), t, k.line) {
                let x = self.number(&e, WHAT)?;
                match e.full.rsplit('.').next() {
                    Some("from") => from = Some(x),
                    Some("to") => to = Some(x),
                    _ => return Err(self.unknown(&e, &["from", "to"])),
                }
            }
            return match (from, to) {
                (Some(a), Some(b)) if whole(a) && whole(b) && a <= b && b - a < 1e7 => {
                    Ok((a as u64..=b as u64).collect())
                }
                _ => Err(self.expected(k, WHAT)),
            };
        }
        let v = self.list(k, WHAT)?;
        if v.iter().any(|x| !whole(*x)) {
            return Err(self.expected(k, WHAT));
        }
        Ok(v.iter().map(|x| *x as u64).collect())
    }

    fn motions(&self, k: &Key<'a>) -> Result<Vec<MotionBlock>, SpecError> {
        let Item::ArrayOfTables(a) = k.item else {
            return Err(self.err(k.line, "`motion` must be written as [[motion]] tables".into()));
        };
        a.iter()
            .map(|t| {
                let line = t.span().map_or(k.line, |s| line_of(self.text, s.start));
                self.motion_block(t, line)
            })
            .collect()
    }

    fn motion_block(&self, t: &'a dyn TableLike, line: usize) -> Result<MotionBlock, SpecError> {
        let keys = self.keys("motion.", t, line);
        let find = |name: &str| keys.iter().find(|k| k.full == format!("motion.{name}"));
        let mut tail_s = 5.0;
        if let Some(k) = find("tail") {
            tail_s = self.number(k, "a finite number >= 0 [s]")?;
            if tail_s < 0.0 {
                return Err(self.expected(k, "a finite number >= 0 [s]"));
            }
        }
        let kinds: Vec<&str> = ["records", "records_dir", "pulse", "harmonic", "synthetic"]
            .into_iter()
            .filter(|n| find(n).is_some())
            .collect();
        if kinds.len() != 1 {
            return Err(self.err(
                line,
                format!(
                    "[[motion]]: expected exactly one of records, records_dir, pulse, harmonic, synthetic; found {}",
                    if kinds.is_empty() {
                        "none".to_string()
                    } else {
                        kinds.join(", ")
                    }
                ),
            ));
        }
        let motions = match kinds[0] {
            "records" | "records_dir" => self.records(&keys)?,
            "pulse" => self.pulse(&keys)?,
            kind => {
                self.only_keys(&keys, &[kind, "tail"])?;
                match kind {
                    "harmonic" => self.harmonic(find("harmonic").expect("found"))?,
                    _ => self.synthetic(find("synthetic").expect("found"))?,
                }
            }
        };
        let vertical = self.vertical(&keys, &motions)?;
        Ok(MotionBlock {
            line,
            motions,
            tail_s,
            vertical,
        })
    }

    /// Refuses a key of a block that is not one of `allowed` or of [`VERTICAL_KEYS`].
    fn only_keys(&self, keys: &[Key<'a>], allowed: &[&str]) -> Result<(), SpecError> {
        let all: Vec<&str> = allowed.iter().chain(&VERTICAL_KEYS).copied().collect();
        match keys
            .iter()
            .find(|k| !all.iter().any(|a| k.full == format!("motion.{a}")))
        {
            Some(k) => Err(self.unknown(k, &all)),
            None => Ok(()),
        }
    }

    fn records(&self, keys: &[Key<'a>]) -> Result<Motions, SpecError> {
        const ALLOWED: [&str; 12] = [
            "records",
            "records_dir",
            "channels",
            "time_scale",
            "pga",
            "scale",
            "format",
            "units",
            "tail",
            "vertical_records",
            "vertical_channels",
            "vertical_harmonic",
        ];
        let (mut files, mut dir, mut time_scale, mut level) = (Vec::new(), None, 1.0, Level::AsRecorded);
        let (mut format, mut units, mut channels) = (None, None, Vec::new());
        for k in keys {
            match k.full.as_str() {
                "motion.records" => files = self.record_files(k)?,
                "motion.channels" => channels = self.channels(k)?,
                "motion.records_dir" => dir = Some(self.base.join(self.string(k)?)),
                "motion.time_scale" => {
                    time_scale = self.number(k, "a finite number > 0")?;
                    if time_scale <= 0.0 {
                        return Err(self.expected(k, "a finite number > 0"));
                    }
                }
                "motion.pga" | "motion.scale" => {
                    if level != Level::AsRecorded {
                        return Err(self.err(k.line, "[[motion]]: give pga or scale, not both".into()));
                    }
                    let v = self.checked(k, "numbers > 0", |x| x > 0.0)?;
                    level = if k.full == "motion.pga" {
                        Level::Pga(v)
                    } else {
                        Level::Scale(v)
                    };
                }
                "motion.format" => {
                    format = Some(
                        self.string(k)?
                            .parse()
                            .map_err(|e| self.err(k.line, format!("{}: {e}", self.shown(k))))?,
                    )
                }
                "motion.units" => {
                    units = Some(
                        self.string(k)?
                            .parse()
                            .map_err(|e| self.err(k.line, format!("{}: {e}", self.shown(k))))?,
                    )
                }
                "motion.tail" | "motion.vertical_records" | "motion.vertical_channels" | "motion.vertical_harmonic" => {
                }
                _ => return Err(self.unknown(k, &ALLOWED)),
            }
        }
        Ok(Motions::Records {
            files,
            dir,
            time_scale,
            level,
            format,
            units,
            channels,
        })
    }

    /// `channels = { "CE58667.V2" = 3 }` (or `vertical_channels`): the channel (1-based)
    /// to read of each file named.
    fn channels(&self, k: &Key<'a>) -> Result<Vec<NamedChannel>, SpecError> {
        let what = "a whole number >= 1 (a channel, numbered from 1)";
        let prefix = &format!("{}.", k.full);
        let mut out = Vec::new();
        for e in self.keys(prefix, self.table(k)?, k.line) {
            let channel = match e.item.as_integer() {
                Some(c) if c >= 1 => c as usize,
                _ => return Err(self.expected(&e, what)),
            };
            out.push(NamedChannel {
                file: e.full[prefix.len()..].to_string(),
                channel,
                line: e.line,
            });
        }
        if out.is_empty() {
            return Err(self.expected(
                k,
                "a table of file names and channels, as channels = { \"CE58667.V2\" = 3 }",
            ));
        }
        Ok(out)
    }

    fn record_files(&self, k: &Key<'a>) -> Result<Vec<RecordFile>, SpecError> {
        let what = "an array of file names (relative to the spec)";
        let Some(Value::Array(a)) = k.item.as_value() else {
            return Err(self.expected(k, what));
        };
        let names: Vec<&str> = a
            .iter()
            .map(|v| v.as_str().ok_or_else(|| self.expected(k, what)))
            .collect::<Result<_, _>>()?;
        if names.is_empty() {
            return Err(self.expected(k, what));
        }
        Ok(names
            .into_iter()
            .map(|n| RecordFile {
                name: n.to_string(),
                path: self.base.join(n),
            })
            .collect())
    }

    fn pulse(&self, keys: &[Key<'a>]) -> Result<Motions, SpecError> {
        let (mut shapes, mut amplitude_g, mut period_s) = (Vec::new(), None, None);
        for k in keys {
            match k.full.as_str() {
                "motion.pulse" => {
                    shapes = self
                        .strings(k, &PulseShape::ALL.map(PulseShape::name))?
                        .into_iter()
                        // Each name is one of ALL's (checked by `strings`).
                        .map(|s| s.parse().expect("a pulse shape's name"))
                        .collect()
                }
                "motion.amplitude" => amplitude_g = Some(self.checked(k, "amplitudes >= 0 [g]", |x| x >= 0.0)?),
                "motion.period" => period_s = Some(self.checked(k, "periods > 0 [s]", |x| x > 0.0)?),
                "motion.tail" | "motion.vertical_harmonic" => {}
                _ => return Err(self.unknown(k, &["pulse", "amplitude", "period", "tail", "vertical_harmonic"])),
            }
        }
        let line = keys.first().map_or(1, |k| k.line);
        Ok(Motions::Pulse {
            shapes,
            amplitude_g: amplitude_g
                .ok_or_else(|| self.err(line, "[[motion]] pulse: missing amplitude = [...] [g]".into()))?,
            period_s: period_s.ok_or_else(|| self.err(line, "[[motion]] pulse: missing period = [...] [s]".into()))?,
        })
    }

    fn harmonic(&self, k: &Key<'a>) -> Result<Motions, SpecError> {
        let t = self.table(k)?;
        let (mut amplitude_g, mut frequency_hz, mut duration_s) = (None, None, None);
        for e in self.keys("motion.harmonic.", t, k.line) {
            match e.full.as_str() {
                "motion.harmonic.amplitude" => {
                    amplitude_g = Some(self.checked(&e, "amplitudes >= 0 [g]", |x| x >= 0.0)?)
                }
                "motion.harmonic.frequency" => {
                    frequency_hz = Some(self.checked(&e, "frequencies > 0 [Hz]", |x| x > 0.0)?)
                }
                "motion.harmonic.duration" => duration_s = Some(self.duration(&e)?),
                _ => return Err(self.unknown(&e, &["amplitude", "frequency", "duration"])),
            }
        }
        let missing = |what: &str| self.err(k.line, format!("motion.harmonic: missing {what}"));
        Ok(Motions::Harmonic {
            amplitude_g: amplitude_g.ok_or_else(|| missing("amplitude = [...] [g]"))?,
            frequency_hz: frequency_hz.ok_or_else(|| missing("frequency = [...] [Hz]"))?,
            duration_s: duration_s.ok_or_else(|| missing("duration = S [s]"))?,
        })
    }

    fn duration(&self, k: &Key) -> Result<f64, SpecError> {
        let d = self.number(k, "a finite number > 0 [s]")?;
        if d > 0.0 {
            Ok(d)
        } else {
            Err(self.expected(k, "a finite number > 0 [s]"))
        }
    }

    fn synthetic(&self, k: &Key<'a>) -> Result<Motions, SpecError> {
        let t = self.table(k)?;
        let (mut seeds, mut pga_g, mut duration_s) = (None, vec![0.3], 20.0);
        for e in self.keys("motion.synthetic.", t, k.line) {
            match e.full.as_str() {
                "motion.synthetic.seeds" => seeds = Some(self.seeds(&e)?),
                "motion.synthetic.pga" => pga_g = self.checked(&e, "PGAs > 0 [g]", |x| x > 0.0)?,
                "motion.synthetic.duration" => duration_s = self.duration(&e)?,
                _ => return Err(self.unknown(&e, &["seeds", "pga", "duration"])),
            }
        }
        Ok(Motions::Synthetic {
            seeds: seeds.ok_or_else(|| {
                self.err(
                    k.line,
                    "motion.synthetic: missing seeds = { from = 1, to = 100 }".into(),
                )
            })?,
            pga_g,
            duration_s,
        })
    }
}
