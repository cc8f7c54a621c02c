//! Numbers as a person writes them in a model file or a message: the shortest digits that
//! read back to the same `f64`, in plain decimals with a decimal point (`8.0`, `9.81`,
//! `0.0025`) from 1e-4 to below 1e5, and in exponent form beyond (`1.12e8`, `5e-6`), never
//! `8e0`.

/// The smallest magnitude written in plain decimals.
const PLAIN_FROM: f64 = 1e-4;
/// The magnitude from which exponent form is used.
const PLAIN_TO: f64 = 1e5;

/// `x` in the shortest digits that read back to it bit for bit (TOML and Rust alike): a
/// float with a decimal point or an exponent, so that TOML reads it as a float. Non-finite
/// values are written `nan`, `inf` and `-inf`, as TOML spells them.
pub fn written(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let a = x.abs();
    if a == 0.0 || (PLAIN_FROM..PLAIN_TO).contains(&a) {
        // Rust's `Display` of an f64 is its shortest round-trip digits, without exponent.
        let s = format!("{x}");
        if s.contains('.') {
            s
        } else {
            s + ".0"
        }
    } else {
        // `LowerExp` without a precision: the shortest round-trip mantissa.
        format!("{x:e}")
    }
}

/// `x` rounded to `digits` significant digits (≥ 1), then [`written`]: `7.071068`,
/// `1.787254e4`, for tables meant to be read rather than read back.
pub fn significant(x: f64, digits: usize) -> String {
    let rounded = format!("{:.*e}", digits.max(1) - 1, x);
    written(rounded.parse().unwrap_or(x))
}

#[cfg(test)]
mod tests {
    use super::written;

    #[test]
    fn numbers_read_as_written() {
        for (x, s) in [
            (8.0, "8.0"),
            (9.81, "9.81"),
            (0.0025, "0.0025"),
            (1.789e4, "17890.0"),
            (3.36e5, "3.36e5"),
            (1.12e8, "1.12e8"),
            (5e-6, "5e-6"),
            (0.0, "0.0"),
            (-2.5, "-2.5"),
            (1.0 / 3.0, "0.3333333333333333"),
        ] {
            assert_eq!(written(x), s);
        }
    }

    #[test]
    fn significant_digits() {
        assert_eq!(super::significant(7.0710678118654755, 7), "7.071068");
        assert_eq!(super::significant(17872.53613666229, 7), "17872.54");
        assert_eq!(super::significant(1.1203679369250984e8, 7), "1.120368e8");
        assert_eq!(super::significant(1.0, 7), "1.0");
    }

    #[test]
    fn every_number_reads_back_bit_for_bit() {
        // Shortest round-trip digits: parsing them gives the same f64 (IEEE 754 round to
        // nearest), over magnitudes from 1e-12 to 1e12 and both sides of each switch.
        let up = |v: f64| f64::from_bits(v.to_bits() + 1);
        let down = |v: f64| f64::from_bits(v.to_bits() - 1);
        let mut x = 1.234_567_890_123e-12_f64;
        while x < 1e12 {
            for v in [x, -x, up(x), 1e-4, down(1e-4), 1e5, down(1e5)] {
                let s = written(v);
                assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
                assert!(s.contains('.') || s.contains('e'), "{s} would read as an integer");
            }
            x *= 3.7;
        }
    }
}
