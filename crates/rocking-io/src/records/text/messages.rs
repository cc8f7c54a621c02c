//! Tokens and numbers shortened for error messages.

use std::borrow::Cow;

/// At most 24 characters of `s`, for messages.
pub(crate) fn shorten(s: &str) -> Cow<'_, str> {
    if s.chars().count() <= 24 {
        Cow::Borrowed(s)
    } else {
        Cow::Owned(s.chars().take(21).chain("...".chars()).collect())
    }
}

/// `x` with at most 10 significant digits and no rounding noise, for messages.
pub(crate) fn short_num(x: f64) -> String {
    let r: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    format!("{r}")
}
