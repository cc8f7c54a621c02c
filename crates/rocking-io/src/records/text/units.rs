//! Units named in a header line: `g`, `gal`, `cm/s/s`, `m/s**2` after `units of`, ` in `,
//! `_` or inside brackets.

use super::super::Units;

/// Units named at the start of `s` (lower case): `g`, `g's`, `gal`, `cm/s/s`, `cm/sec2`,
/// `cm/s^2`, `m/s**2` ... followed by something that is not a letter or digit.
fn unit_at(s: &str) -> Option<Units> {
    const SPELLINGS: &[(&str, Units)] = &[
        ("cm/sec/sec", Units::CentimetersPerSecond2),
        ("cm/s/s", Units::CentimetersPerSecond2),
        ("cm/sec^2", Units::CentimetersPerSecond2),
        ("cm/s^2", Units::CentimetersPerSecond2),
        ("cm/sec2", Units::CentimetersPerSecond2),
        ("cm/s2", Units::CentimetersPerSecond2),
        ("cm/sec\u{b2}", Units::CentimetersPerSecond2),
        ("cm/s\u{b2}", Units::CentimetersPerSecond2),
        ("gal", Units::CentimetersPerSecond2),
        ("m/sec/sec", Units::MetersPerSecond2),
        ("m/s/s", Units::MetersPerSecond2),
        ("m/sec^2", Units::MetersPerSecond2),
        ("m/s^2", Units::MetersPerSecond2),
        ("m/sec2", Units::MetersPerSecond2),
        ("m/s2", Units::MetersPerSecond2),
        ("m/sec\u{b2}", Units::MetersPerSecond2),
        ("m/s\u{b2}", Units::MetersPerSecond2),
        ("g's", Units::G),
        ("gs", Units::G),
        ("g", Units::G),
    ];
    SPELLINGS.iter().find_map(|(sp, u)| {
        let rest = s.strip_prefix(sp)?;
        match rest.chars().next() {
            Some(c) if c.is_alphanumeric() || c == '/' || c == '^' => None,
            _ => Some(*u),
        }
    })
}

/// The units that `text` states, if it states exactly one kind: after `units of`,
/// `units are`, `units:`, `units=`, ` in `, `_`, or inside `(…)`/`[…]`. `None` if it
/// states none or several different ones.
pub(crate) fn units_in(text: &str) -> Option<Units> {
    let s = text.to_lowercase().replace("**", "^");
    let mut found: Option<Units> = None;
    let mut conflict = false;
    let mut note = |u: Option<Units>| {
        if let Some(u) = u {
            match found {
                None => found = Some(u),
                Some(f) if f != u => conflict = true,
                _ => {}
            }
        }
    };
    for key in ["units of", "units are", "units:", "units=", "unit:", "unit=", " in "] {
        for (i, _) in s.match_indices(key) {
            let rest = s[i + key.len()..].trim_start_matches([' ', '(', '[', '"', '\'']);
            note(unit_at(rest));
        }
    }
    for (i, c) in s.char_indices() {
        if c == '(' || c == '[' {
            let rest = s[i + 1..].trim_start();
            if let Some(u) = unit_at(rest) {
                // Only "(g)", "(cm/s2)"...: the bracket closes right after the unit.
                let close = rest.find([')', ']']);
                let head = close.map(|p| rest[..p].trim_end());
                if head.is_some_and(|h| unit_at(h) == Some(u) && !h.contains(' ')) {
                    note(Some(u));
                }
            }
        } else if c == '_' {
            let rest = &s[i + 1..];
            let end = rest.find([' ', ',', '\t', ';']).unwrap_or(rest.len());
            if unit_at(&rest[..end]).is_some() && !rest[..end].contains('_') {
                note(unit_at(&rest[..end]));
            }
        }
    }
    if conflict {
        None
    } else {
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_named_in_headers() {
        assert_eq!(units_in("ACCELERATION TIME SERIES IN UNITS OF G"), Some(Units::G));
        assert_eq!(units_in("The units are (g)"), Some(Units::G));
        assert_eq!(
            units_in("ACCELERATION IN UNITS OF CM/S/S"),
            Some(Units::CentimetersPerSecond2)
        );
        assert_eq!(units_in("in units of cm/sec**2"), Some(Units::CentimetersPerSecond2));
        assert_eq!(units_in("UNITS OF M/S/S"), Some(Units::MetersPerSecond2));
        assert_eq!(units_in("# Time (s),Acceleration (g's)"), Some(Units::G));
        assert_eq!(units_in("time_s,acc_g"), Some(Units::G));
        assert_eq!(units_in("t (s), a (m/s^2)"), Some(Units::MetersPerSecond2));
        assert_eq!(
            units_in("units=cm/sec2(04),Format=(1E15.6)"),
            Some(Units::CentimetersPerSecond2)
        );
        assert_eq!(
            units_in(" 3251 POINTS ... AT  .020 SEC.  (UNITS: CM/SEC/SEC)"),
            Some(Units::CentimetersPerSecond2)
        );
        assert_eq!(
            units_in("spaced at  .010 sec, in cm/sec2. (8f10.6)"),
            Some(Units::CentimetersPerSecond2)
        );
        assert_eq!(units_in("time, accel"), None);
        assert_eq!(units_in("a (g) or (cm/s2)"), None);
        assert_eq!(units_in("in good order"), None);
    }
}
