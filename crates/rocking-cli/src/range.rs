//! The ranges of the command line, one syntax for every option that takes one:
//! FROM:TO:COUNT, COUNT values evenly spaced from FROM to TO, both included
//! ([`rocking::analysis::range::evenly_spaced`]: `0.1:1:10` is 0.1, 0.2, ..., 1 as
//! written), the `{ from, to, count }` of sweep specs.
//!
//! `--amplitude` and `--aspect` took FROM:TO:STEP before. A STEP that is not a whole
//! number (`2:12:0.5`) is refused with the COUNT that gives the same values; a whole one
//! that would also have been a step dividing TO − FROM (`2:12:2`) is taken as a COUNT
//! with a note on stderr naming the other reading.

use crate::error::bad;
use anyhow::Result;
use rocking::analysis::range::evenly_spaced;

/// The most values a range gives.
pub const MAX_COUNT: usize = 100_000;

/// The smallest FROM an option takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lowest {
    /// FROM > 0.
    Positive,
    /// FROM ≥ 0.
    NonNegative,
}

/// A range option of the command line.
#[derive(Debug, Clone, Copy)]
pub struct RangeOption {
    /// The option, as typed (`--p`).
    pub name: &'static str,
    /// The smallest FROM.
    pub lowest: Lowest,
    /// Whether the third number was a STEP in earlier versions.
    pub was_step: bool,
}

/// The three numbers of `text` as written, and as numbers.
struct Written<'a> {
    text: [&'a str; 3],
    from: f64,
    to: f64,
    count: f64,
}

fn written<'a>(opt: &RangeOption, s: &'a str) -> Result<Written<'a>> {
    let parts: Vec<&str> = s.split(':').map(str::trim).collect();
    let nums: Vec<Option<f64>> = parts
        .iter()
        .map(|x| x.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    match (parts.as_slice(), nums.as_slice()) {
        ([a, b, c], [Some(from), Some(to), Some(count)]) => Ok(Written {
            text: [a, b, c],
            from: *from,
            to: *to,
            count: *count,
        }),
        _ => Err(bad(format!(
            "{} `{s}`: expected FROM:TO:COUNT, three numbers separated by `:` (COUNT values from FROM to TO, both included)",
            opt.name
        ))),
    }
}

/// The values of the range `s` given to option `opt`.
pub fn values(opt: &RangeOption, s: &str) -> Result<Vec<f64>> {
    let w = written(opt, s)?;
    let name = opt.name;
    if w.from > w.to {
        return Err(bad(format!("{name} `{s}`: expected FROM <= TO")));
    }
    match opt.lowest {
        Lowest::Positive if w.from <= 0.0 => return Err(bad(format!("{name} `{s}`: expected FROM > 0"))),
        Lowest::NonNegative if w.from < 0.0 => return Err(bad(format!("{name} `{s}`: expected FROM >= 0"))),
        _ => {}
    }
    let whole = w.count.fract() == 0.0 && w.count >= 1.0;
    if !whole || (w.count == 1.0 && w.from != w.to) {
        return Err(bad(format!(
            "{name} `{s}`: FROM:TO:COUNT expects a whole number of points >= 2 (1 when FROM = TO){}",
            step_hint(&w)
        )));
    }
    if w.count > MAX_COUNT as f64 {
        return Err(bad(format!("{name} `{s}`: more than {MAX_COUNT} values")));
    }
    if opt.was_step {
        note_other_reading(name, &w);
    }
    Ok(evenly_spaced(w.from, w.to, w.count as usize))
}

/// The number of whole steps of `step` from `from` that stay within `to` (the old
/// FROM:TO:STEP grid had one more value than this).
fn whole_steps(from: f64, to: f64, step: f64) -> f64 {
    ((to - from) / step + 1e-9).floor()
}

/// `; for a step of S write FROM:LAST:N`, the values a FROM:TO:STEP reading of `w` gave.
fn step_hint(w: &Written) -> String {
    if !(w.count > 0.0 && w.from < w.to) {
        return String::new();
    }
    let n = whole_steps(w.from, w.to, w.count);
    let last = w.from + n * w.count;
    let last = if (last - w.to).abs() <= 1e-9 * (w.to - w.from) {
        w.text[1].to_string()
    } else {
        shown(last)
    };
    let last = if n == 0.0 { w.text[0].to_string() } else { last };
    format!(
        "; for a step of {} write {}:{last}:{}",
        w.text[2],
        w.text[0],
        n as u64 + 1
    )
}

/// `x` to 12 significant digits, in its shortest form (`1` for 1.0000000000000002).
fn shown(x: f64) -> String {
    format!("{x:.11e}")
        .parse::<f64>()
        .map_or_else(|_| x.to_string(), |r| r.to_string())
}

/// A whole COUNT that, read as the STEP of earlier versions, also divides TO − FROM into
/// whole steps (`2:12:2`): the values are COUNT points, and a note says how to write the
/// step.
fn note_other_reading(name: &str, w: &Written) {
    if w.from >= w.to {
        return;
    }
    let steps = (w.to - w.from) / w.count;
    if steps >= 1.0 && (steps - steps.round()).abs() <= 1e-9 * steps {
        let [f, t, c] = w.text;
        eprintln!(
            "note: {name} {f}:{t}:{c} is {c} values from {f} to {t} (FROM:TO:COUNT); for a step of {c} write {f}:{t}:{}",
            steps.round() as u64 + 1
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASPECT: RangeOption = RangeOption {
        name: "--aspect",
        lowest: Lowest::Positive,
        was_step: true,
    };

    fn refusal(s: &str) -> String {
        values(&ASPECT, s).unwrap_err().to_string()
    }

    #[test]
    fn a_count_gives_its_values() {
        assert_eq!(values(&ASPECT, "2:12:21").unwrap().len(), 21);
        assert_eq!(values(&ASPECT, "3:3:1").unwrap(), [3.0]);
    }

    #[test]
    fn an_old_step_is_refused_with_its_count() {
        assert_eq!(
            refusal("2:12:0.5"),
            "--aspect `2:12:0.5`: FROM:TO:COUNT expects a whole number of points >= 2 (1 when FROM = TO); for a step of 0.5 write 2:12:21"
        );
        // 0.9 + 22·0.05 = 2 within rounding: the old grid ended at TO.
        assert!(refusal("0.9:2:0.05").ends_with("for a step of 0.05 write 0.9:2:23"));
        // A step that does not divide the span: the old grid stopped short of TO.
        assert!(
            refusal("2:12:0.3").ends_with("for a step of 0.3 write 2:11.9:34"),
            "{}",
            refusal("2:12:0.3")
        );
        assert!(refusal("1:12:1").ends_with("for a step of 1 write 1:12:12"));
    }

    #[test]
    fn other_refusals_name_the_option() {
        for (s, end) in [
            (
                "2:12",
                "expected FROM:TO:COUNT, three numbers separated by `:` (COUNT values from FROM to TO, both included)",
            ),
            ("12:2:5", "expected FROM <= TO"),
            ("0:2:5", "expected FROM > 0"),
            ("1:2:200000", "more than 100000 values"),
            (
                "1:2:0",
                "FROM:TO:COUNT expects a whole number of points >= 2 (1 when FROM = TO)",
            ),
        ] {
            assert_eq!(refusal(s), format!("--aspect `{s}`: {end}"));
        }
    }
}
