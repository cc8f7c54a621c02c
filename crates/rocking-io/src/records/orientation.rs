//! Whether a channel is vertical, from what its file says of it: a SEED channel code whose
//! third letter is `Z` (`BNZ`, `HNZ`, `HHZ`, `HLZ`; `N`, `E`, `1`, `2` are horizontal), an
//! orientation word (`Up`, `Down`, `Dwn`, `Vert…`, `Z`, `V`) in a channel label or a PEER
//! record's component, or a COSMOS
//! orientation code (400 up, 401 down, 402 vertical, sense not given; 1 to 360 is a
//! horizontal azimuth). A channel is vertical when any of these says so.
//!
//! The same marks say that a channel is horizontal: a SEED code whose third letter is `N`,
//! `E`, `1` or `2`, an azimuth (`90 DEG`, `360 deg`, or a PEER component that is a number
//! from 0 to 360), a label word `H1`, `H2` or `HORIZ…`, a COSMOS orientation code from 1 to
//! 360 (an azimuth) or from 500 to 701 (horizontal, azimuth not given).

/// Whether `code` is a SEED channel code of a vertical component: three letters or digits,
/// the first two letters (band and instrument), the third `Z`.
pub(crate) fn seed_code_is_vertical(code: &str) -> bool {
    let b = code.as_bytes();
    b.len() == 3 && b[0].is_ascii_alphabetic() && b[1].is_ascii_alphabetic() && b[2].eq_ignore_ascii_case(&b'Z')
}

/// The words of a channel label, in upper case: its runs of letters and digits.
fn label_words(label: &str) -> Vec<String> {
    label
        .to_ascii_uppercase()
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(str::to_string)
        .collect()
}

/// The first word of `words` that is a SEED channel code by `is_code`, alone or after
/// `CHAN`.
fn seed_code(words: &[String], is_code: fn(&str) -> bool) -> Option<&str> {
    words
        .iter()
        .map(|w| w.strip_prefix("CHAN").unwrap_or(w))
        .find(|code| is_code(code))
}

/// What in a channel label says it is vertical: an orientation word (`label CHAN 2: UP`)
/// or a SEED code, alone or after `Chan` (`channel code HNZ` for `ChanHNZ`, `HNZ`).
pub(crate) fn label_vertical(label: &str) -> Option<String> {
    let words = label_words(label);
    if let Some(code) = seed_code(&words, seed_code_is_vertical) {
        return Some(format!("channel code {code}"));
    }
    words
        .iter()
        .any(|w| matches!(w.as_str(), "UP" | "DOWN" | "DN" | "DWN" | "Z" | "V") || w.starts_with("VERT"))
        .then(|| format!("label `{}`", label.trim()))
}

/// Whether `code` is a SEED channel code of a horizontal component: as
/// [`seed_code_is_vertical`], the third letter `N`, `E`, `1` or `2`.
pub(crate) fn seed_code_is_horizontal(code: &str) -> bool {
    let b = code.as_bytes();
    b.len() == 3
        && b[0].is_ascii_alphabetic()
        && b[1].is_ascii_alphabetic()
        && matches!(b[2].to_ascii_uppercase(), b'N' | b'E' | b'1' | b'2')
}

/// Whether `word` is an azimuth in degrees, a whole number from 0 to 360.
fn is_azimuth(word: &str) -> bool {
    !word.is_empty()
        && word.len() <= 3
        && word.bytes().all(|c| c.is_ascii_digit())
        && word.parse::<u32>().is_ok_and(|a| a <= 360)
}

/// What in a channel label says it is horizontal: a SEED code (`channel code HNE`), an
/// azimuth in degrees (``azimuth `90 DEG` ``), a word `H1`, `H2` or `HORIZ…`; `None` when
/// nothing does or the label also says vertical ([`label_vertical`]).
pub(crate) fn label_horizontal(label: &str) -> Option<String> {
    if label_vertical(label).is_some() {
        return None;
    }
    let words = label_words(label);
    if let Some(code) = seed_code(&words, seed_code_is_horizontal) {
        return Some(format!("channel code {code}"));
    }
    let degrees = words
        .windows(2)
        .any(|p| is_azimuth(&p[0]) && (p[1] == "DEG" || p[1].starts_with("DEGREE")));
    let word = words
        .iter()
        .any(|w| matches!(w.as_str(), "H1" | "H2") || w.starts_with("HORIZ"));
    (degrees || word).then(|| format!("label `{}`", label.trim()))
}

/// What a PEER record's component (`180`, `HNE`, `UP`) says, when it says horizontal: an
/// azimuth from 0 to 360 or a label that [`label_horizontal`] reads so.
pub(crate) fn component_horizontal(component: &str) -> Option<String> {
    let c = component.trim();
    (is_azimuth(c) || label_horizontal(c).is_some()).then(|| format!("component `{c}`"))
}

/// What a COSMOS orientation code says, when it says horizontal: `orientation code 360
/// (azimuth)`, `orientation code 500 (horizontal)`.
pub(crate) fn cosmos_code_horizontal(code: i64) -> Option<String> {
    match code {
        1..=360 => Some(format!("orientation code {code} (azimuth)")),
        500..=701 => Some(format!("orientation code {code} (horizontal)")),
        _ => None,
    }
}

/// What a COSMOS orientation code says, when it says vertical: `orientation code 400 (up)`.
pub(crate) fn cosmos_code_vertical(code: i64) -> Option<String> {
    let sense = match code {
        400 => "up",
        401 => "down",
        402 => "vertical, sense not given",
        _ => return None,
    };
    Some(format!("orientation code {code} ({sense})"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_codes() {
        for v in ["BNZ", "HNZ", "HHZ", "HLZ", "hnz"] {
            assert!(seed_code_is_vertical(v), "{v}");
        }
        for h in ["HNE", "HN1", "HN2", "BNN", "Z", "HZ", "HNZZ", "1NZ"] {
            assert!(!seed_code_is_vertical(h), "{h}");
        }
    }

    #[test]
    fn vertical_labels() {
        assert_eq!(label_vertical("ChanBNZ").as_deref(), Some("channel code BNZ"));
        assert_eq!(label_vertical("HNZ").as_deref(), Some("channel code HNZ"));
        assert_eq!(label_vertical("CHAN 2: UP").as_deref(), Some("label `CHAN 2: UP`"));
        assert_eq!(label_vertical("Chan 2: Up").as_deref(), Some("label `Chan 2: Up`"));
        assert_eq!(label_vertical("Vertical").as_deref(), Some("label `Vertical`"));
        for h in ["CHAN 1: 90 DEG", "ChanHNE", "Chan 1: H1", "360 DEG", "channel 2", ""] {
            assert_eq!(label_vertical(h), None, "{h}");
        }
    }

    #[test]
    fn horizontal_marks() {
        for h in ["HNE", "HN1", "HN2", "BNN", "hne"] {
            assert!(seed_code_is_horizontal(h), "{h}");
        }
        for v in ["HNZ", "HN3", "HE", "1NE"] {
            assert!(!seed_code_is_horizontal(v), "{v}");
        }
        assert_eq!(label_horizontal("ChanHNE").as_deref(), Some("channel code HNE"));
        assert_eq!(
            label_horizontal("CHAN 1: 90 DEG").as_deref(),
            Some("label `CHAN 1: 90 DEG`")
        );
        assert_eq!(label_horizontal("Chan 1: H1").as_deref(), Some("label `Chan 1: H1`"));
        assert_eq!(label_horizontal("Horizontal").as_deref(), Some("label `Horizontal`"));
        for n in ["CHAN 2: UP", "ChanHNZ", "channel 2", "", "400 DEG", "Other"] {
            assert_eq!(label_horizontal(n), None, "{n}");
        }
        assert_eq!(component_horizontal(" 180").as_deref(), Some("component `180`"));
        assert_eq!(component_horizontal("0").as_deref(), Some("component `0`"));
        assert_eq!(component_horizontal("HNE").as_deref(), Some("component `HNE`"));
        for n in ["UP", "DWN", "V", "361", "Test Station"] {
            assert_eq!(component_horizontal(n), None, "{n}");
        }
        assert!(cosmos_code_horizontal(360).is_some() && cosmos_code_horizontal(500).is_some());
        for v in [0, 400, 401, 402, 702, -999] {
            assert_eq!(cosmos_code_horizontal(v), None, "{v}");
        }
    }

    #[test]
    fn cosmos_codes() {
        assert_eq!(cosmos_code_vertical(400).as_deref(), Some("orientation code 400 (up)"));
        assert!(cosmos_code_vertical(401).is_some() && cosmos_code_vertical(402).is_some());
        for h in [0, 90, 360, 500, 700, -999] {
            assert_eq!(cosmos_code_vertical(h), None, "{h}");
        }
    }
}
