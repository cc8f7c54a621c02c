//! Fortran edit descriptors for a line of numbers: `(8f10.6)`, `(1P8E10.3)`, `(10I8)`.

/// A Fortran edit descriptor for a line of numbers, as in `(8f10.6)`, `(1E15.6)`,
/// `(10I8)`, `(5F15.6)` or `(1P8E10.3)`: `count` fields of `width` characters each, with
/// `decimals` implied digits for fields written without a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct FortranFormat {
    pub letter: char,
    pub count: usize,
    pub width: usize,
    pub decimals: u32,
}

impl FortranFormat {
    /// Parses the descriptor inside the first parentheses of `s` that hold one (the
    /// parentheses may be missing). `None` if there is none or it is not of this simple kind.
    pub fn find(s: &str) -> Option<FortranFormat> {
        let mut rest = s;
        loop {
            let open = rest.find('(');
            let inner = match open {
                Some(o) => {
                    let close = rest[o + 1..].find(')')? + o + 1;
                    let inner = &rest[o + 1..close];
                    rest = &rest[close + 1..];
                    inner
                }
                None => std::mem::take(&mut rest),
            };
            if let Some(f) = FortranFormat::parse(inner) {
                return Some(f);
            }
            if rest.is_empty() || open.is_none() {
                return None;
            }
        }
    }

    /// Parses `8f10.6`, `1E15.6`, `10I8`, `1P8E10.3` (case-insensitive, spaces allowed).
    pub fn parse(s: &str) -> Option<FortranFormat> {
        let s: String = s
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect::<String>()
            .to_ascii_uppercase();
        let mut b = s.as_str();
        // An optional scale factor such as `1P` or `1P,` (it does not change the layout).
        if let Some(p) = b.find('P') {
            if b[..p].bytes().all(|c| c.is_ascii_digit() || c == b'-') && p > 0 {
                b = b[p + 1..].trim_start_matches(',');
            }
        }
        let digits = b.bytes().take_while(u8::is_ascii_digit).count();
        let count: usize = if digits == 0 { 1 } else { b[..digits].parse().ok()? };
        b = &b[digits..];
        let letter = b.bytes().next()?;
        if !matches!(letter, b'F' | b'E' | b'D' | b'G' | b'I') {
            return None;
        }
        b = &b[1..];
        let (w, d) = match b.split_once('.') {
            Some((w, d)) => (w, d),
            None => (b, "0"),
        };
        // `E15.6E2` (exponent width) is allowed.
        let d = d.split('E').next()?;
        let width: usize = w.parse().ok()?;
        let decimals: u32 = d.parse().ok()?;
        if count == 0 || count > 1000 || width == 0 || width > 100 || decimals > 30 {
            return None;
        }
        Some(FortranFormat {
            letter: letter as char,
            count,
            width,
            decimals,
        })
    }
}

impl std::fmt::Display for FortranFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "({}{}{}", self.count, self.letter, self.width)?;
        if self.letter != 'I' {
            write!(f, ".{}", self.decimals)?;
        }
        f.write_str(")")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_formats() {
        let f = |s| FortranFormat::find(s).map(|f| (f.count, f.width, f.decimals));
        assert_eq!(f("(8f10.6)"), Some((8, 10, 6)));
        assert_eq!(f("Format=(1E15.6)"), Some((1, 15, 6)));
        assert_eq!(f("(10F8.5)"), Some((10, 8, 5)));
        assert_eq!(f("(10I8)"), Some((10, 8, 0)));
        assert_eq!(f("(1P8E10.3)"), Some((8, 10, 3)));
        assert_eq!(f("units=cm/sec2(04),Format=(5E15.7)"), Some((5, 15, 7)));
        assert_eq!(f("(UNITS: CM/SEC/SEC)"), None);
    }
}
