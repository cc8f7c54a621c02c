//! Evenly spaced values FROM to TO, both included: the ranges of the command line
//! (`FROM:TO:COUNT`) and of sweep specs (`{ from, to, count }`).
//!
//! Value i of n is FROM + i·(TO − FROM)/(n − 1) as the decimal numbers written: when FROM
//! and TO have finite decimal digits (as every number typed has) and the step
//! (TO − FROM)/(n − 1) is itself a decimal of at most [`MAX_DIGITS`] digits after the
//! point, each value is the `f64` nearest to its exact decimal, so that `0.1` to `1` in 10
//! values gives the `f64`s that `0.3` and `0.9` parse to (and print back as), not
//! `0.30000000000000004` and `0.8999999999999999`. Otherwise (a step of 1/3) each value
//! is (FROM·(n − 1 − i) + TO·i)/(n − 1), within an ulp or two of the exact one. Either way
//! the ends are FROM and TO exactly.

/// The most digits after the decimal point of an exact step (10^22 is the largest power
/// of ten an `f64` holds exactly).
pub const MAX_DIGITS: u32 = 22;

/// The largest integer below which every integer is an `f64` exactly, 2^53.
const EXACT_INTEGERS: i128 = 1 << 53;

/// `count` values evenly spaced from `from` to `to`, both included (`count` ≥ 1; one
/// value is `from`). `from` and `to` finite.
pub fn evenly_spaced(from: f64, to: f64, count: usize) -> Vec<f64> {
    if count <= 1 {
        return vec![from; count];
    }
    decimal_values(from, to, count).unwrap_or_else(|| interpolated(from, to, count))
}

/// (FROM·(n − 1 − i) + TO·i)/(n − 1), the ends exact.
fn interpolated(from: f64, to: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| match i {
            0 => from,
            _ if i + 1 == n => to,
            _ => (from * (n - 1 - i) as f64 + to * i as f64) / (n - 1) as f64,
        })
        .collect()
}

/// The values as exact decimals F/10^d + i·K/10^d, each rounded once to the nearest
/// `f64`, when such a d ≤ [`MAX_DIGITS`] exists with every numerator below 2^53.
fn decimal_values(from: f64, to: f64, n: usize) -> Option<Vec<f64>> {
    let (mut f, sf) = decimal(from)?;
    let (mut t, st) = decimal(to)?;
    let mut d = sf.max(st);
    f = f.checked_mul(10i128.checked_pow(d - sf)?)?;
    t = t.checked_mul(10i128.checked_pow(d - st)?)?;
    let gaps = i128::try_from(n - 1).ok()?;
    while d <= MAX_DIGITS {
        if (t - f) % gaps == 0 {
            let k = (t - f) / gaps;
            if f.abs().max(t.abs()) >= EXACT_INTEGERS {
                return None;
            }
            // 10^d exactly (d ≤ 22), so that each value is rounded once.
            let scale: f64 = format!("1e{d}").parse().ok()?;
            return Some((0..gaps + 1).map(|i| (f + i * k) as f64 / scale).collect());
        }
        (f, t, d) = (f.checked_mul(10)?, t.checked_mul(10)?, d + 1);
    }
    None
}

/// The shortest decimal that reads back as `x`: (m, s) with x = m·10^(−s) exactly as
/// decimals, s ≥ 0; `None` past [`MAX_DIGITS`] digits after the point or for a huge x.
fn decimal(x: f64) -> Option<(i128, u32)> {
    // `{:e}` is Rust's shortest round-trip form: `1.25e-1`, `-3e0`, `1e22`.
    let text = format!("{x:e}");
    let (mantissa, exponent) = text.split_once('e')?;
    let exponent: i32 = exponent.parse().ok()?;
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let m: i128 = format!("{int}{frac}").parse().ok()?;
    let s = frac.len() as i32 - exponent;
    if s >= 0 {
        let s = u32::try_from(s).ok().filter(|&s| s <= MAX_DIGITS)?;
        Some((m, s))
    } else {
        Some((m.checked_mul(10i128.checked_pow(u32::try_from(-s).ok()?)?)?, 0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tenths_are_the_decimals_written() {
        // Each value is the f64 that its decimal parses to.
        let v = evenly_spaced(0.1, 1.0, 10);
        let want: Vec<f64> = ["0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"]
            .iter()
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(v, want);
    }

    #[test]
    fn a_step_of_more_digits_than_the_ends() {
        // 0 to 1 in 5: a step of 0.25, two digits where the ends have none.
        assert_eq!(evenly_spaced(0.0, 1.0, 5), [0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(evenly_spaced(-0.3, 0.3, 3), [-0.3, 0.0, 0.3]);
        assert_eq!(evenly_spaced(2.0, 12.0, 21)[1], 2.5);
        assert_eq!(evenly_spaced(1e3, 3e3, 3), [1e3, 2e3, 3e3]);
    }

    #[test]
    fn a_step_without_a_finite_decimal_is_interpolated() {
        let v = evenly_spaced(0.0, 1.0, 4);
        assert_eq!((v[0], v[3]), (0.0, 1.0));
        assert!((v[1] - 1.0 / 3.0).abs() < 1e-16 && (v[2] - 2.0 / 3.0).abs() < 1e-16);
        // An end with more than 22 digits after the point: interpolated, the ends kept.
        let v = evenly_spaced(1e-30, 3e-30, 3);
        assert_eq!((v[0], v[2]), (1e-30, 3e-30));
        assert!((v[1] - 2e-30).abs() < 1e-45);
    }

    #[test]
    fn one_value_and_the_ends() {
        assert_eq!(evenly_spaced(0.7, 0.7, 1), [0.7]);
        let v = evenly_spaced(0.05, 0.5, 10);
        assert_eq!((v[0], v[9], v[3]), (0.05, 0.5, 0.2));
    }
}
