//! `results.csv` of a sweep: its columns, one row per case, reading back what a killed
//! sweep left (for `--resume`), and merging the shards of a sweep.
//!
//! # Columns
//!
//! `case`, `kind`, one column per `[vary]` key (named as in the spec), `motion` (the record
//! file as named in the spec, `sine`/`cosine`/`ricker`, `harmonic` or `synthetic`), `pga_g`
//! (the motion's peak ground acceleration \[g\]), `scale` (a record's factor), `amplitude_g`
//! \[g\], `period_s` \[s\], `frequency_hz` \[Hz\], `seed`, `vertical_motion` (the vertical
//! record as named in the spec, `harmonic`, or empty without a vertical motion),
//! `vertical_pga_g` (its peak as played \[g\]), `dt_s` \[s\], `outcome`
//! (`end_of_excitation`, `duration_reached`, `at_rest`, `overturned`, or `error`), `overturn_time_s` \[s\],
//! `impacts`, then the values of `summary.json` under the same names: `uplifts`,
//! `rest_time_s`, every peak (`deck_accel_g`, ..., `tension_over_p_cr`),
//! `friction_demand`, `foot_friction_demand` (docs/model.md#reactions),
//! `rocking_time_fraction`, `lift_off_first_s`, `restitution`, `simulated_time_s`,
//! `excitation_end_s`, `alpha_passed_first_s`, `alpha_came_back`, `max_theta_over_alpha`,
//! and `message` (why a case failed). A field that does not apply
//! is empty. Numbers are written with the shortest round-trip digits, so the file is
//! the same byte for byte on every run.
//!
//! # Losing no work
//!
//! Rows are appended in case order, each one complete with its newline. A file cut short
//! (a sweep killed) is a header and the rows of a prefix of the cases, perhaps followed by
//! a torn line without its newline; [`read_prefix`] finds how much of it is good.

use crate::output::push_f64;
use crate::sweep_spec::{Case, CaseMotion, SweepSpec, VerticalMotion};
use rocking::analysis::Summary;
use serde_json::{json, Value};
use sha2::{Digest, Sha256};

/// The columns of every `results.csv` before the `[vary]` keys.
const LEADING: [&str; 2] = ["case", "kind"];
/// The columns after them.
const TRAILING: [&str; 38] = [
    "motion",
    "pga_g",
    "scale",
    "amplitude_g",
    "period_s",
    "frequency_hz",
    "seed",
    "vertical_motion",
    "vertical_pga_g",
    "dt_s",
    "outcome",
    "overturn_time_s",
    "impacts",
    "uplifts",
    "rest_time_s",
    "deck_accel_g",
    "deck_disp_m",
    "theta_rad",
    "theta_over_theta_cr",
    "theta_dot_rad_s",
    "v_over_v_cr",
    "v_elongation_over_v_cr",
    "v_shortening_over_v_cr",
    "om_over_om_cr",
    "axial_force_max_n",
    "p_over_p_cr",
    "tension_over_p_cr",
    "friction_demand",
    "foot_friction_demand",
    "rocking_time_fraction",
    "lift_off_first_s",
    "restitution",
    "simulated_time_s",
    "excitation_end_s",
    "alpha_passed_first_s",
    "alpha_came_back",
    "max_theta_over_alpha",
    "message",
];

/// The column names of a sweep's `results.csv`.
pub fn columns(spec: &SweepSpec) -> Vec<String> {
    let mut c: Vec<String> = LEADING.iter().map(|s| s.to_string()).collect();
    c.extend(spec.vary.iter().map(|v| v.key.clone()));
    c.extend(TRAILING.iter().map(|s| s.to_string()));
    c
}

/// The header line, with its newline.
pub fn header(spec: &SweepSpec) -> String {
    format!("{}\n", columns(spec).join(","))
}

/// What a case ran: the values of its motion columns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Played {
    /// The peak ground acceleration of the motion as played \[g\].
    pub pga_g: Option<f64>,
    /// The peak vertical ground acceleration as played \[g\], with a vertical motion.
    pub vertical_pga_g: Option<f64>,
    /// The time step of the analysis \[s\].
    pub dt_s: Option<f64>,
}

fn num(x: Option<f64>) -> String {
    let mut s = String::new();
    if let Some(x) = x {
        push_f64(&mut s, x);
    }
    s
}

/// The motion columns `motion` .. `seed` of a case.
fn motion_fields(spec: &SweepSpec, case: &Case, pga_g: Option<f64>) -> [String; 7] {
    let e = String::new;
    match case.motion {
        CaseMotion::Record { file, scale, .. } => {
            let name = match &spec.motions[case.block].motions {
                crate::sweep_spec::Motions::Records { files, .. } => files[file].name.clone(),
                _ => unreachable!("a record case comes from a records block"),
            };
            [name, num(pga_g), num(scale), e(), e(), e(), e()]
        }
        CaseMotion::Pulse {
            shape,
            amplitude_g,
            period_s,
        } => [
            shape.name().into(),
            num(pga_g),
            e(),
            num(Some(amplitude_g)),
            num(Some(period_s)),
            e(),
            e(),
        ],
        CaseMotion::Harmonic {
            amplitude_g,
            frequency_hz,
            ..
        } => [
            "harmonic".into(),
            num(pga_g),
            e(),
            num(Some(amplitude_g)),
            e(),
            num(Some(frequency_hz)),
            e(),
        ],
        CaseMotion::Synthetic { seed, .. } => ["synthetic".into(), num(pga_g), e(), e(), e(), e(), seed.to_string()],
    }
}

/// The vertical motion columns `vertical_motion`, `vertical_pga_g` of a case.
fn vertical_fields(spec: &SweepSpec, case: &Case, vertical_pga_g: Option<f64>) -> [String; 2] {
    let name = match (&spec.motions[case.block].vertical, case.motion) {
        (Some(VerticalMotion::Records { files, .. }), CaseMotion::Record { file, .. }) => files[file].name.clone(),
        (Some(VerticalMotion::Harmonic { .. }), _) => "harmonic".into(),
        _ => String::new(),
    };
    [name, num(vertical_pga_g)]
}

/// The number of columns from `outcome` to `message`.
const RESULT_FIELDS: usize = 28;

/// The result columns `outcome` .. `message` of a finished or failed case.
fn result_fields(result: Result<&Summary, &str>) -> Vec<String> {
    let s = match result {
        Ok(s) => s,
        Err(msg) => {
            let mut v = vec![String::new(); RESULT_FIELDS];
            v[0] = "error".into();
            v[RESULT_FIELDS - 1] = msg.replace(['\n', '\r'], " ");
            return v;
        }
    };
    let p = &s.peaks;
    let rest = match s.outcome {
        rocking::analysis::Outcome::AtRest { t } => Some(t),
        _ => None,
    };
    vec![
        s.outcome.name().into(),
        num(s.outcome.overturn_time()),
        s.impacts.to_string(),
        s.uplifts.to_string(),
        num(rest),
        num(Some(p.deck_accel_g)),
        num(Some(p.deck_disp_m)),
        num(Some(p.theta_rad)),
        num(Some(p.theta_over_theta_cr)),
        num(Some(p.theta_dot_rad_s)),
        num(p.v_over_v_cr),
        num(p.v_elongation_over_v_cr),
        num(p.v_shortening_over_v_cr),
        num(Some(p.om_over_om_cr)),
        num(p.axial_force_max_n),
        num(p.p_over_p_cr),
        num(p.tension_over_p_cr),
        num(p.friction_demand),
        num(p.foot_friction_demand),
        num(Some(s.rocking_time_fraction)),
        num(s.lift_off_first_s),
        num(Some(s.restitution)),
        num(Some(s.simulated_time_s)),
        num(Some(s.excitation_end_s)),
        num(s.alpha.first_time_s),
        s.alpha.came_back.to_string(),
        num(Some(s.alpha.max_theta_over_alpha)),
        String::new(),
    ]
}

/// The row of `case`, with its newline: what it played and what it found (or why it failed).
pub fn row(spec: &SweepSpec, case: &Case, played: Played, result: Result<&Summary, &str>) -> String {
    let mut fields: Vec<String> = vec![case.number.to_string(), case.kind.name().into()];
    fields.extend(case.vary.iter().map(|&x| num(Some(x))));
    fields.extend(motion_fields(spec, case, played.pga_g));
    fields.extend(vertical_fields(spec, case, played.vertical_pga_g));
    fields.push(num(played.dt_s));
    fields.extend(result_fields(result));
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    w.write_record(&fields).expect("writing to memory");
    String::from_utf8(w.into_inner().expect("writing to memory")).expect("UTF-8 fields")
}

/// What is wrong with a sweep's results file (or the shards to merge), for the user.
/// Always bad input ([`rocking::ErrorKind::Input`]): the files given are not the ones of
/// this sweep, or not results files.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ResultsError {
    /// The file's header is not the one expected.
    #[error("{file}: its header is not the one of {expected}")]
    Header {
        /// The file, as named by the caller.
        file: String,
        /// Whose header was expected (`this sweep's columns`, `this sweep`).
        expected: &'static str,
    },
    /// A complete row that is not the one of the case expected at its place.
    #[error(
        "{file}: row {row} is not the complete row of case {} (the file was changed by hand?)",
        .case.map_or("(none: more rows than cases)".to_string(), |c| c.to_string())
    )]
    UnexpectedRow {
        /// The file, as named by the caller.
        file: String,
        /// The 1-based row, after the header.
        row: usize,
        /// The case expected there; `None` when there are more rows than cases.
        case: Option<usize>,
    },
    /// A shard's row that is torn (no newline) or not a row of this sweep.
    #[error("{file}: a row is torn or not a row of this sweep")]
    Torn {
        /// The shard, as named by the caller.
        file: String,
    },
    /// A case found in two shards.
    #[error("case {case} is in both {first} and {second}")]
    Duplicate {
        /// The case.
        case: usize,
        /// The shard where it was found first.
        first: String,
        /// The shard where it was found again.
        second: String,
    },
    /// Cases that no shard holds.
    #[error("{missing} of {total} cases are missing (the first is case {first}): a shard is missing or incomplete")]
    Missing {
        /// How many cases are missing.
        missing: usize,
        /// The sweep's number of cases.
        total: usize,
        /// The first case missing.
        first: usize,
    },
    /// A header that the CSV reader cannot read.
    #[error("{file}: not a results file: {message}")]
    NotResults {
        /// The file, as named by the caller.
        file: String,
        /// The CSV reader's message.
        message: String,
    },
    /// A column asked for that the header does not have.
    #[error("{file}: no column `{column}` (the columns are: {})", .columns.join(", "))]
    NoColumn {
        /// The file, as named by the caller.
        file: String,
        /// The column asked for.
        column: String,
        /// The columns of the header.
        columns: Vec<String>,
    },
    /// A row that the CSV reader cannot read.
    #[error("{file}: row {row}: {message}")]
    BadRow {
        /// The file, as named by the caller.
        file: String,
        /// The 1-based row, after the header.
        row: usize,
        /// The CSV reader's message.
        message: String,
    },
}

impl rocking::Kinded for ResultsError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}

/// The good part of a results file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Prefix {
    /// The number of complete rows.
    pub rows: usize,
    /// The length in bytes of the header and the complete rows.
    pub len: usize,
    /// Whether a torn last line (no newline) follows them.
    pub torn: bool,
}

/// The case number and field count of one complete line.
fn parse_line(line: &[u8]) -> Option<(usize, usize)> {
    let mut r = csv::ReaderBuilder::new().has_headers(false).from_reader(line);
    let rec = r.byte_records().next()?.ok()?;
    let case = std::str::from_utf8(rec.get(0)?).ok()?.parse().ok()?;
    Some((case, rec.len()))
}

/// Reads what a sweep wrote to `bytes` (named `name`): it must start with `header`, and its
/// complete rows must be the cases `expected` in order (as many as there are rows). A last
/// line without its newline is torn: it is not counted and its case is to be redone.
pub fn read_prefix(
    bytes: &[u8],
    name: &str,
    header: &str,
    mut expected: impl Iterator<Item = usize>,
) -> Result<Prefix, ResultsError> {
    if !bytes.starts_with(header.as_bytes()) {
        if header.as_bytes().starts_with(bytes) {
            return Ok(Prefix {
                rows: 0,
                len: 0,
                torn: !bytes.is_empty(),
            });
        }
        return Err(ResultsError::Header {
            file: name.into(),
            expected: "this sweep's columns",
        });
    }
    let ncols = header.trim_end().split(',').count();
    let mut pos = header.len();
    let mut rows = 0;
    while pos < bytes.len() {
        let Some(nl) = bytes[pos..].iter().position(|&b| b == b'\n') else {
            return Ok(Prefix {
                rows,
                len: pos,
                torn: true,
            });
        };
        let line = &bytes[pos..pos + nl];
        let want = expected.next();
        match parse_line(line) {
            Some((case, n)) if Some(case) == want && n == ncols => {}
            _ => {
                return Err(ResultsError::UnexpectedRow {
                    file: name.into(),
                    row: rows + 1,
                    case: want,
                })
            }
        }
        rows += 1;
        pos += nl + 1;
    }
    Ok(Prefix {
        rows,
        len: pos,
        torn: false,
    })
}

/// Merges the complete results files `shards` (name, bytes) of one sweep of `total` cases
/// with header `header`: every case 0..total exactly once. Returns the merged file, the
/// same bytes as the unsharded sweep's.
pub fn merge(shards: &[(String, Vec<u8>)], header: &str, total: usize) -> Result<Vec<u8>, ResultsError> {
    let mut rows: Vec<Option<(&[u8], &str)>> = vec![None; total];
    for (name, bytes) in shards {
        if !bytes.starts_with(header.as_bytes()) {
            return Err(ResultsError::Header {
                file: name.clone(),
                expected: "this sweep",
            });
        }
        for line in bytes[header.len()..].split_inclusive(|&b| b == b'\n') {
            let case = match (line.last(), parse_line(line)) {
                (Some(b'\n'), Some((c, _))) if c < total => c,
                _ => return Err(ResultsError::Torn { file: name.clone() }),
            };
            if let Some((_, other)) = rows[case].replace((line, name)) {
                return Err(ResultsError::Duplicate {
                    case,
                    first: other.into(),
                    second: name.clone(),
                });
            }
        }
    }
    let missing: Vec<usize> = (0..total).filter(|&c| rows[c].is_none()).collect();
    if let Some(first) = missing.first() {
        return Err(ResultsError::Missing {
            missing: missing.len(),
            total,
            first: *first,
        });
    }
    let mut out = header.as_bytes().to_vec();
    for (line, _) in rows.into_iter().flatten() {
        out.extend_from_slice(line);
    }
    Ok(out)
}

/// The columns `wanted` of the results file `bytes` (named `name`), row by row, as text.
pub fn read_columns(bytes: &[u8], name: &str, wanted: &[&str]) -> Result<Vec<Vec<String>>, ResultsError> {
    let mut r = csv::ReaderBuilder::new().from_reader(bytes);
    let header = r
        .headers()
        .map_err(|e| ResultsError::NotResults {
            file: name.into(),
            message: e.to_string(),
        })?
        .clone();
    let idx: Vec<usize> = wanted
        .iter()
        .map(|w| {
            header
                .iter()
                .position(|h| h == *w)
                .ok_or_else(|| ResultsError::NoColumn {
                    file: name.into(),
                    column: (*w).into(),
                    columns: header.iter().map(str::to_string).collect(),
                })
        })
        .collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| ResultsError::BadRow {
            file: name.into(),
            row: i + 1,
            message: e.to_string(),
        })?;
        rows.push(idx.iter().map(|&k| rec.get(k).unwrap_or("").to_string()).collect());
    }
    Ok(rows)
}

/// SHA-256 of `bytes`, in hexadecimal.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// `sweep.json`: the spec as read, the program's version, the case count, the shard, a
/// SHA-256 of every input (the spec, the model, each record) and of all of them together.
pub fn manifest(spec: &SweepSpec, version: &str, shard: (usize, usize), inputs: &[(String, String)]) -> Value {
    let mut all = String::new();
    for (name, h) in inputs {
        all += &format!("{name}\t{h}\n");
    }
    json!({
        "spec_file": spec.source,
        "spec": spec.text,
        "version": version,
        "cases": spec.count(),
        "shard": format!("{}/{}", shard.0, shard.1),
        "columns": columns(spec),
        "inputs": inputs.iter().map(|(n, h)| json!({"file": n, "sha256": h})).collect::<Vec<_>>(),
        "inputs_sha256": sha256_hex(all.as_bytes()),
    })
}

/// What differs between the manifest `old` (found) and `new` (of this run), in words;
/// `None` when they describe the same sweep. The shard is compared only if `shard`. The
/// specs are compared as parsed ([`SweepSpec::same_sweep`]): a comment or the layout is no
/// change, and the spec's own hash is then not compared either.
pub fn manifest_change(old: &Value, new: &Value, shard: bool) -> Option<String> {
    if old["version"] != new["version"] {
        return Some(format!(
            "it was run by rocking {}, this is rocking {}",
            old["version"], new["version"]
        ));
    }
    if let Some(change) = spec_change(old["spec"].as_str().unwrap_or(""), new["spec"].as_str().unwrap_or("")) {
        return Some(change);
    }
    if shard && old["shard"] != new["shard"] {
        return Some(format!("it was shard {}, this is shard {}", old["shard"], new["shard"]));
    }
    inputs_change(old, new)
}

/// What changed between the spec texts `a` (then) and `b` (now), as parsed.
fn spec_change(a: &str, b: &str) -> Option<String> {
    if a == b {
        return None;
    }
    let parse = |t: &str| crate::sweep_spec::parse_spec(t, "spec", std::path::Path::new("."));
    if let (Ok(x), Ok(y)) = (parse(a), parse(b)) {
        if x.same_sweep(&y) {
            return None;
        }
    }
    let (n, la, lb) = first_difference(a, b);
    Some(format!("the spec changed at line {n}: `{la}` is now `{lb}`"))
}

/// What changed in the inputs' hashes, the spec's own (first, `spec`) left out: the spec
/// was compared as parsed.
fn inputs_change(old: &Value, new: &Value) -> Option<String> {
    let empty = vec![];
    let files = |m: &'_ Value| -> Vec<Value> {
        let all = m["inputs"].as_array().unwrap_or(&empty);
        let skip = usize::from(all.first().is_some_and(|f| f["file"] == "spec"));
        all[skip..].to_vec()
    };
    let (a, b) = (files(old), files(new));
    if a == b {
        return None;
    }
    for (x, y) in a.iter().zip(&b) {
        if x != y {
            return Some(format!("the input {} changed (its SHA-256 differs)", y["file"]));
        }
    }
    Some(format!(
        "the inputs changed: {} files then, {} now",
        a.len() + 1,
        b.len() + 1
    ))
}

/// The line of `text` without its comment, trimmed (a `#` inside quotes is kept).
fn without_comment(line: &str) -> &str {
    let mut quote = None;
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, '#') => return line[..i].trim(),
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            _ => {}
        }
    }
    line.trim()
}

/// The first line that differs between `a` and `b`, comments and blank lines left out:
/// its number in `b` (1-based) and the two lines.
fn first_difference<'a>(a: &'a str, b: &'a str) -> (usize, &'a str, &'a str) {
    let significant = |t: &'a str| {
        t.lines()
            .enumerate()
            .map(|(i, l)| (i + 1, without_comment(l)))
            .filter(|(_, l)| !l.is_empty())
            .collect::<Vec<_>>()
    };
    let (la, lb) = (significant(a), significant(b));
    let end = b.lines().count() + 1;
    for k in 0..la.len().max(lb.len()) {
        match (la.get(k), lb.get(k)) {
            (Some(x), Some(y)) if x.1 == y.1 => {}
            (x, y) => {
                return (
                    y.map_or(end, |y| y.0),
                    x.map_or("(end of file)", |x| x.1),
                    y.map_or("(end of file)", |y| y.1),
                )
            }
        }
    }
    (end, "(end of file)", "(end of file)")
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: &str = "case,kind,x\n";

    #[test]
    fn a_torn_last_line_is_not_counted() {
        let f = b"case,kind,x\n0,rigid,1\n2,rigid,2\n4,rig";
        let p = read_prefix(f, "r.csv", H, [0, 2, 4, 6].into_iter()).unwrap();
        assert_eq!(
            p,
            Prefix {
                rows: 2,
                len: f.len() - 5,
                torn: true
            }
        );
        let p = read_prefix(&f[..f.len() - 5], "r.csv", H, [0, 2, 4].into_iter()).unwrap();
        assert_eq!(
            p,
            Prefix {
                rows: 2,
                len: f.len() - 5,
                torn: false
            }
        );
        // Cut inside the header.
        assert_eq!(read_prefix(b"case,ki", "r.csv", H, 0..3).unwrap().rows, 0);
        // A row out of order or short is refused, not silently redone.
        assert!(read_prefix(b"case,kind,x\n1,rigid,1\n", "r.csv", H, 0..3).is_err());
        assert!(read_prefix(b"case,kind,x\n0,rigid\n", "r.csv", H, 0..3).is_err());
    }

    /// Each refusal names the file, the row and the case it expected there, and is bad input
    /// (exit status 2 in the binary).
    #[test]
    fn a_refused_row_names_its_row_and_case_and_is_bad_input() {
        let e = read_prefix(b"case,kind,x\n0,rigid,1\n2,rigid,1\n", "r.csv", H, 0..3).unwrap_err();
        assert_eq!(
            e,
            ResultsError::UnexpectedRow {
                file: "r.csv".into(),
                row: 2,
                case: Some(1)
            }
        );
        assert_eq!(
            e.to_string(),
            "r.csv: row 2 is not the complete row of case 1 (the file was changed by hand?)"
        );
        assert_eq!(rocking::Kinded::kind(&e), rocking::ErrorKind::Input);
        let e = read_prefix(b"case,kind,x\n0,rigid,1\n", "r.csv", H, 0..0).unwrap_err();
        assert!(e
            .to_string()
            .ends_with("case (none: more rows than cases) (the file was changed by hand?)"));
        let e = read_prefix(b"id,kind,x\n", "r.csv", H, 0..3).unwrap_err();
        assert_eq!(
            e.to_string(),
            "r.csv: its header is not the one of this sweep's columns"
        );
        let e = read_columns(b"case,kind\n0,r\n", "r.csv", &["x"]).unwrap_err();
        assert_eq!(e.to_string(), "r.csv: no column `x` (the columns are: case, kind)");
    }

    #[test]
    fn merging_interleaves_the_shards_and_checks_every_case() {
        let a = ("a".to_string(), b"case,kind,x\n0,r,\"1,5\"\n2,r,3\n".to_vec());
        let b = ("b".to_string(), b"case,kind,x\n1,r,2\n".to_vec());
        let m = merge(&[a.clone(), b.clone()], H, 3).unwrap();
        assert_eq!(m, b"case,kind,x\n0,r,\"1,5\"\n1,r,2\n2,r,3\n");
        assert!(merge(std::slice::from_ref(&a), H, 3)
            .unwrap_err()
            .to_string()
            .contains("1 of 3 cases are missing"));
        assert!(merge(&[a.clone(), b, a], H, 3)
            .unwrap_err()
            .to_string()
            .contains("case 0 is in both a and a"));
    }
}
