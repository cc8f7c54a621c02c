//! Whether a channel is vertical, from what its file says of it: a SEED channel code whose
//! third letter is `Z` (`BNZ`, `HNZ`, `HHZ`, `HLZ`; `N`, `E`, `1`, `2` are horizontal), an
//! orientation word (`Up`, `Down`, `Dwn`, `Vert…`, `Z`, `V`) in a channel label or a PEER
//! record's component, or a COSMOS
//! orientation code (400 up, 401 down, 402 vertical, sense not given; 1 to 360 is a
//! horizontal azimuth). A channel is vertical when any of these says so.

/// Whether `code` is a SEED channel code of a vertical component: three letters or digits,
/// the first two letters (band and instrument), the third `Z`.
pub(crate) fn seed_code_is_vertical(code: &str) -> bool {
    let b = code.as_bytes();
    b.len() == 3 && b[0].is_ascii_alphabetic() && b[1].is_ascii_alphabetic() && b[2].eq_ignore_ascii_case(&b'Z')
}

/// What in a channel label says it is vertical: an orientation word (`label CHAN 2: UP`)
/// or a SEED code, alone or after `Chan` (`channel code HNZ` for `ChanHNZ`, `HNZ`).
pub(crate) fn label_vertical(label: &str) -> Option<String> {
    let upper = label.to_ascii_uppercase();
    let words: Vec<&str> = upper
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect();
    for w in &words {
        let code = w.strip_prefix("CHAN").unwrap_or(w);
        if seed_code_is_vertical(code) {
            return Some(format!("channel code {code}"));
        }
    }
    words
        .iter()
        .any(|w| matches!(*w, "UP" | "DOWN" | "DN" | "DWN" | "Z" | "V") || w.starts_with("VERT"))
        .then(|| format!("label `{}`", label.trim()))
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
    fn cosmos_codes() {
        assert_eq!(cosmos_code_vertical(400).as_deref(), Some("orientation code 400 (up)"));
        assert!(cosmos_code_vertical(401).is_some() && cosmos_code_vertical(402).is_some());
        for h in [0, 90, 360, 500, 700, -999] {
            assert_eq!(cosmos_code_vertical(h), None, "{h}");
        }
    }
}
