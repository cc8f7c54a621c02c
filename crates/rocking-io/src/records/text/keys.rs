//! Keys and numbers found in header text: `NPTS= 5372`, the first integer of a line, and
//! case-insensitive search.

/// The first unsigned integer in `s` (ASCII digits), with its byte offset.
pub(crate) fn first_integer(s: &str) -> Option<(usize, usize)> {
    let start = s.find(|c: char| c.is_ascii_digit())?;
    let len = s[start..].bytes().take_while(u8::is_ascii_digit).count();
    s[start..start + len].parse().ok().map(|v| (start, v))
}

/// The number that follows `key` (case-insensitive, `key` starting a word) after optional
/// spaces and one `=` or `:`: the value's byte offset and text.
pub(crate) fn value_after<'a>(line: &'a str, key: &str) -> Option<(usize, &'a str)> {
    let lower = line.to_ascii_lowercase();
    let key = key.to_ascii_lowercase();
    for (i, _) in lower.match_indices(&key) {
        if i > 0 && lower.as_bytes()[i - 1].is_ascii_alphanumeric() {
            continue;
        }
        let after = i + key.len();
        if lower.as_bytes().get(after).is_some_and(|c| c.is_ascii_alphanumeric()) {
            continue;
        }
        let rest = &line[after..];
        let trimmed = rest.trim_start();
        let trimmed = trimmed.strip_prefix(['=', ':']).unwrap_or(trimmed).trim_start();
        let off = line.len() - trimmed.len();
        let len = trimmed
            .find(|c: char| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '+')))
            .unwrap_or(trimmed.len());
        if len > 0 {
            return Some((off, &line[off..off + len]));
        }
    }
    None
}

/// Whether `hay` contains `needle` (ASCII, case-insensitive), without allocating.
pub(crate) fn contains_ci(hay: &str, needle: &str) -> bool {
    let (h, n) = (hay.as_bytes(), needle.as_bytes());
    h.len() >= n.len() && h.windows(n.len()).any(|w| w.eq_ignore_ascii_case(n))
}

/// Byte offset of `needle` in `hay` (ASCII, case-insensitive).
pub(crate) fn find_ci(hay: &str, needle: &str) -> Option<usize> {
    let (h, n) = (hay.as_bytes(), needle.as_bytes());
    if h.len() < n.len() {
        return None;
    }
    h.windows(n.len()).position(|w| w.eq_ignore_ascii_case(n))
}

/// Whether `s`, its leading spaces skipped, starts with `prefix` (ASCII, case-insensitive).
pub(crate) fn starts_with_ci(s: &str, prefix: &str) -> bool {
    let t = s.trim_start().as_bytes();
    t.len() >= prefix.len() && t[..prefix.len()].eq_ignore_ascii_case(prefix.as_bytes())
}

/// `s` trimmed, with runs of spaces made one.
pub(crate) fn collapse(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keyed_values() {
        let l = "NPTS=   5372, DT=   .0100 SEC,";
        assert_eq!(value_after(l, "npts"), Some((8, "5372")));
        assert_eq!(value_after(l, "DT"), Some((20, ".0100")));
        assert_eq!(
            value_after("NPTS=   3970, dt=   .0100 SEC", "DT").map(|v| v.1),
            Some(".0100")
        );
        assert_eq!(value_after("no keys here", "DT"), None);
    }
}
