//! Format detection from the content (never from the file name).

use super::csmip::is_channel_start;
use super::text::contains_ci;
use super::text::{number, tokens};
use super::Format;

/// How many lines detection looks at.
const LOOK: usize = 64;

/// The format of `text`, told from its content, or `None` if it is none of the known ones.
///
/// - `csmip-v2`: the first line starts with `Corrected accelerogram` (any case), or a
///   `points of accel data` line comes early;
/// - `cosmos-v2`: the first line reads `… (Format v… with N text lines)`, or an
///   `Integer-header values follow` line comes early;
/// - `peer-at2`: line 4 names NPTS and DT (`NPTS=  4000, DT= .01000 SEC`,
///   `5372 0.0100 NPTS, DT` …);
/// - `two-column`: after `#` comments, a header line and rows of two numbers, or rows of
///   two numbers whose first column looks like time (from t ≥ 0, rising);
/// - `values`: numbers only.
pub fn detect_format(text: &str) -> Option<Format> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text.lines().take(LOOK).collect();
    let first = lines.iter().find(|l| !l.trim().is_empty())?;
    if is_channel_start(first) {
        return Some(Format::CsmipV2);
    }
    if super::cosmos::is_block_start(first) {
        return Some(Format::CosmosV2);
    }
    if lines.iter().any(|l| contains_ci(l, "points of accel data")) {
        return Some(Format::CsmipV2);
    }
    if lines.iter().any(|l| contains_ci(l, "integer-header values follow")) {
        return Some(Format::CosmosV2);
    }
    if let Some(l4) = lines.get(3) {
        if contains_ci(l4, "npts") && contains_ci(l4, "dt") {
            return Some(Format::PeerAt2);
        }
    }
    plain(&lines)
}

/// Two columns or values, from the first data rows.
fn plain(lines: &[&str]) -> Option<Format> {
    let mut header = false;
    let mut rows = 0usize;
    let mut all_two = true;
    let mut first_two = false;
    let mut times: Vec<f64> = Vec::new();
    for line in lines {
        let content = line.split('#').next().unwrap_or("");
        let mut n = 0;
        let mut bad = false;
        let mut t = None;
        for (_, tok) in tokens(content) {
            match number(tok) {
                Ok(v) if n == 0 => t = Some(v),
                Ok(_) => {}
                Err(_) => bad = true,
            }
            n += 1;
        }
        if n == 0 {
            continue;
        }
        if bad {
            if rows == 0 && !header {
                header = true;
                continue;
            }
            // Text among the data: a two-column file with a bad value, if it started as one.
            break;
        }
        if rows == 0 {
            first_two = n == 2;
        }
        rows += 1;
        if n != 2 {
            all_two = false;
        } else if let Some(t) = t {
            times.push(t);
        }
    }
    if rows == 0 {
        return None;
    }
    if header {
        return first_two.then_some(Format::TwoColumn);
    }
    if all_two && time_like(&times) {
        return Some(Format::TwoColumn);
    }
    Some(Format::Values)
}

/// Whether `t` looks like a time column: it starts at t ≥ 0, ends later than it starts and
/// does not decrease in at least 80 % of its steps (so that a file with one bad time still
/// reads as two columns and gets its precise error). Two values a line of an acceleration
/// history do not look like this.
fn time_like(t: &[f64]) -> bool {
    if t.len() < 2 || t[0] < 0.0 || t[t.len() - 1] <= t[0] {
        return false;
    }
    let steps = t.len() - 1;
    let up = t.windows(2).filter(|w| w[1] >= w[0]).count();
    up * 5 >= steps * 4
}
