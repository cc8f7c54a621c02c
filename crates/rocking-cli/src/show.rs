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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_steps_in_exponent_form() {
        assert_eq!(num(2.0000000000000002e-11), "2.0000000000000002e-11");
        assert_eq!(num(0.0025), "0.0025");
        assert_eq!(num(0.0), "0");
    }
}
