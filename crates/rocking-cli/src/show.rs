//! Numbers as the console shows them.

/// `x` in its shortest round-trip digits, in exponent form below 1e-3 and from 1e6 up
/// (`2e-11`, not `0.000000000020000000000000002`).
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-3..1e6).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Whether a channel label names a vertical component (`UP`, `DOWN`, `VERT`, `Z`, or a
/// SEED channel code ending in Z such as `HNZ`).
pub fn is_vertical(label: &str) -> bool {
    let u = label.to_uppercase();
    let words: Vec<&str> = u
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect();
    let named = words
        .iter()
        .any(|w| matches!(*w, "UP" | "DOWN" | "Z" | "V") || w.starts_with("VERT"));
    let seed_code = words
        .last()
        .is_some_and(|w| w.len() >= 3 && w.ends_with('Z') && w.chars().all(|c| c.is_ascii_alphabetic()));
    named || seed_code
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_steps_in_exponent_form() {
        assert_eq!(num(2.0000000000000002e-11), "2.0000000000000002e-11");
        assert_eq!(num(0.0025), "0.0025");
        assert_eq!(num(0.0), "0");
    }

    #[test]
    fn vertical_labels() {
        for v in ["CHAN 2: UP", "ChanHNZ", "Vertical", "HNZ"] {
            assert!(is_vertical(v), "{v}");
        }
        for h in ["CHAN 1: 90 DEG", "ChanHNE", "Chan 1: H1", "360 DEG"] {
            assert!(!is_vertical(h), "{h}");
        }
    }
}
