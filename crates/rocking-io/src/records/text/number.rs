//! Numbers as records write them (Fortran spellings included), parsed without allocating,
//! and the errors that name the token.

use super::super::error::RecordError;
use super::column;
use super::messages::shorten;

/// Why a token is not a usable value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum NumError {
    /// Not a number at all.
    NotANumber,
    /// NaN or infinite (or too large for f64).
    NotFinite,
}

/// A decimal number as Fortran and C write it: `-.6403182E-02`, `5.`, `1.5D+03`, `+2`.
/// NaN, infinities and overflow are [`NumError::NotFinite`].
#[inline]
pub(crate) fn number(tok: &str) -> Result<f64, NumError> {
    if let Some(v) = fast_decimal(tok.as_bytes()) {
        return Ok(v);
    }
    let v = match tok.parse::<f64>() {
        Ok(v) => v,
        Err(_) => fortran_d(tok)?,
    };
    if v.is_finite() {
        Ok(v)
    } else {
        Err(NumError::NotFinite)
    }
}

/// Exact powers of ten representable in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
    1e21, 1e22,
];

/// The common short decimals (`-.6403182E-02`, `0.00630`, `12.5`) without the general
/// algorithm: with at most 19 digits, a mantissa m ≤ 2^53 and a power of ten 10^k with
/// |k| ≤ 22, both are exact in f64 and one multiplication or division rounds correctly
/// (Clinger 1990, the "fast path"), so the result is the same as `str::parse`. `None` for
/// anything else, which then goes the general way.
#[inline]
fn fast_decimal(b: &[u8]) -> Option<f64> {
    let (neg, mut i) = match b.first()? {
        b'-' => (true, 1),
        b'+' => (false, 1),
        _ => (false, 0),
    };
    let mut m: u64 = 0;
    let mut digits = 0u32;
    let mut exp: i32 = 0;
    while let Some(&c) = b.get(i).filter(|c| c.is_ascii_digit()) {
        m = m.wrapping_mul(10).wrapping_add(u64::from(c - b'0'));
        digits += 1;
        i += 1;
    }
    if b.get(i) == Some(&b'.') {
        i += 1;
        while let Some(&c) = b.get(i).filter(|c| c.is_ascii_digit()) {
            m = m.wrapping_mul(10).wrapping_add(u64::from(c - b'0'));
            digits += 1;
            exp -= 1;
            i += 1;
        }
    }
    if digits == 0 || digits > 19 {
        return None;
    }
    if let Some(&c) = b.get(i) {
        if c != b'e' && c != b'E' {
            return None;
        }
        i += 1;
        let eneg = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let start = i;
        let mut e: i32 = 0;
        while let Some(&c) = b.get(i).filter(|c| c.is_ascii_digit()) {
            if i - start >= 4 {
                return None;
            }
            e = e * 10 + i32::from(c - b'0');
            i += 1;
        }
        if i == start || i != b.len() {
            return None;
        }
        exp += if eneg { -e } else { e };
    }
    if m > 1 << 53 {
        return None;
    }
    let v = m as f64;
    let r = match exp {
        0 => v,
        1..=22 => v * POW10[exp as usize],
        -22..=-1 => v / POW10[(-exp) as usize],
        _ => return None,
    };
    Some(if neg { -r } else { r })
}

/// `1.5D+03` (Fortran double-precision exponent), parsed without allocating.
fn fortran_d(tok: &str) -> Result<f64, NumError> {
    let b = tok.as_bytes();
    let Some(p) = b.iter().position(|&c| c == b'D' || c == b'd') else {
        return Err(NumError::NotANumber);
    };
    if b.len() > 64 {
        return Err(NumError::NotANumber);
    }
    let mut buf = [0u8; 64];
    buf[..b.len()].copy_from_slice(b);
    buf[p] = b'E';
    std::str::from_utf8(&buf[..b.len()])
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .ok_or(NumError::NotANumber)
}

/// The error for a token that is not a usable value.
pub(crate) fn number_error(file: &str, lineno: usize, line: &str, off: usize, tok: &str, e: NumError) -> RecordError {
    let col = column(line, off);
    match e {
        NumError::NotANumber => RecordError::at(
            file,
            lineno,
            col,
            format!("expected a number, found `{}`", shorten(tok)),
        ),
        NumError::NotFinite => RecordError::at(file, lineno, col, format!("`{}` is not a finite number", shorten(tok))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_fortran_spellings() {
        assert_eq!(number("-.6403182E-02"), Ok(-0.006403182));
        assert_eq!(number("5."), Ok(5.0));
        assert_eq!(number("1.5D+03"), Ok(1500.0));
        assert_eq!(number("+2"), Ok(2.0));
        assert_eq!(number("NaN"), Err(NumError::NotFinite));
        assert_eq!(number("-inf"), Err(NumError::NotFinite));
        assert_eq!(number("1e400"), Err(NumError::NotFinite));
        assert_eq!(number("1.2.3"), Err(NumError::NotANumber));
        assert_eq!(number("abc"), Err(NumError::NotANumber));
    }

    proptest::proptest! {
        /// The fast path gives exactly what the standard library's correctly rounded parser
        /// gives, over the spellings records use (leading-dot, E exponents, plain decimals).
        #[test]
        fn the_fast_path_is_correctly_rounded(m in 0u64..100_000_000_000u64, point in 0usize..12, e in -40i32..40, neg: bool, style in 0u8..3) {
            let digits = m.to_string();
            let p = point.min(digits.len());
            let body = match style {
                0 => format!("{}.{}", &digits[..p], &digits[p..]),
                1 => format!("{}.{}E{e:+03}", &digits[..p], &digits[p..]),
                _ => format!(".{digits}e{e}"),
            };
            let s = if neg { format!("-{body}") } else { body };
            let expect: f64 = s.parse().unwrap();
            if expect.is_finite() {
                proptest::prop_assert_eq!(number(&s).map(f64::to_bits), Ok(expect.to_bits()), "{}", s);
            }
        }
    }

    #[test]
    fn the_fast_path_agrees_with_the_standard_parser() {
        let samples = [
            "-.6403182E-02",
            "0.00630",
            "12.5",
            "-0",
            "+.5",
            "5.",
            "1e22",
            "1e-22",
            "9007199254740993",
            "123456789012345678",
            "1234567890123456789",
            "0.1",
            "3.437285e-04",
            "-267.957",
            "1E+0",
            "7e-0023",
            ".1000000E+400",
            "1e",
            "1e+",
            "--1",
            "1.2.3",
            ".",
            "e5",
            "1x",
        ];
        for s in samples {
            if let Some(v) = fast_decimal(s.as_bytes()) {
                assert_eq!(v.to_bits(), s.parse::<f64>().unwrap().to_bits(), "{s}");
            }
            assert_eq!(
                number(s).ok().map(f64::to_bits),
                s.parse::<f64>().ok().filter(|v| v.is_finite()).map(f64::to_bits),
                "{s}"
            );
        }
        // A deterministic sweep of random decimals.
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let m = x % 100_000_000_000;
            let e = (x >> 40) as i32 % 30 - 15;
            let s = format!("{}.{:07}E{:+03}", m / 10_000_000, m % 10_000_000, e);
            let want = s.parse::<f64>().unwrap();
            assert_eq!(number(&s).unwrap().to_bits(), want.to_bits(), "{s}");
        }
    }
}
