//! The natural logarithm and the exponential from IEEE-754 +, −, ×, ÷ only, so that a seed
//! gives the same motion on every platform and with every release of every dependency.
//!
//! `libm` (already a dependency) would be shorter, but its results differ from these in the
//! last bit for about 22 % of the logarithms and 7 % of the exponentials that the motions
//! take (measured over 10⁷ arguments in (0, 1) and (−30, 0]), so using it would change every
//! published stream; and its algorithms are its own to improve from one release to the next
//! (it has been replacing functions by correctly rounded ones), which a stream must not
//! follow. Both functions here are within a few ulp of the correctly rounded value (tested
//! against the platform's).

use std::f64::consts::{LN_2, SQRT_2};

/// Natural logarithm of a finite, positive, normal `x`, from +, −, ×, ÷ only (so that it is
/// the same on every platform): x = m·2^e with m in [1/√2, √2), ln m = 2 atanh(r),
/// r = (m−1)/(m+1), |r| ≤ 0.172, by its series to r²³ (truncation < 1e-19). Within a few ulp.
pub(super) fn ln(x: f64) -> f64 {
    debug_assert!(x.is_finite() && x >= f64::MIN_POSITIVE);
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    if m > SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let r = (m - 1.0) / (m + 1.0);
    let r2 = r * r;
    let mut sum = 1.0 / 23.0;
    for k in (0..11).rev() {
        sum = 1.0 / (2 * k + 1) as f64 + r2 * sum;
    }
    let e = e as f64;
    e * LN2_HI + (e * LN2_LO + 2.0 * r * sum)
}

/// ln 2 split (as in fdlibm) so that k·LN2_HI is exact for |k| < 2²⁰.
const LN2_HI: f64 = 6.931_471_803_691_238e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;

/// e^x for finite x ≤ 0 (the envelopes' range; 0 below −745), from +, −, ×, ÷ only:
/// x = k ln 2 + r with |r| ≤ ln 2 / 2 (Cody-Waite reduction), e^r by its Taylor series to
/// r¹⁸ (truncation < 1e-20), times 2^k. Within a few ulp.
pub(super) fn exp(x: f64) -> f64 {
    if x < -745.0 {
        return 0.0;
    }
    let k = (x / LN_2).round();
    let r = (x - k * LN2_HI) - k * LN2_LO;
    let mut sum = 1.0;
    for n in (1..=18).rev() {
        sum = 1.0 + r * sum / n as f64;
    }
    // 2^k for −1075 ≤ k ≤ 1: split so that each factor is a normal power of two.
    let k = k as i64;
    let (k1, k2) = (k / 2, k - k / 2);
    sum * pow2(k1) * pow2(k2)
}

fn pow2(k: i64) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn own_ln_and_exp_agree_with_the_math_library() {
        // Both are a few ulp from the correctly rounded value, as is std's: 1e-15 relative
        // (absolute near ln x = 0) leaves room for both.
        let mut x = 1e-30;
        while x < 1e3 {
            let (a, b) = (ln(x), x.ln());
            assert!((a - b).abs() <= 1e-15 * b.abs().max(1e-3), "ln({x}) = {a} vs {b}");
            x *= 1.037;
        }
        for i in 0..=2000 {
            let x = -700.0 * i as f64 / 2000.0;
            let (a, b) = (exp(x), x.exp());
            assert!((a - b).abs() <= 2e-15 * b, "exp({x}) = {a} vs {b}");
        }
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-800.0), 0.0);
    }
}
