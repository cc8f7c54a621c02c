//! Bytes to text: a BOM and end-of-file padding dropped, binary data refused.

use std::borrow::Cow;

use super::super::error::RecordError;

/// Bytes to text: drops a UTF-8 BOM and trailing Ctrl-Z (0x1A) or NUL padding; rejects
/// binary data (control bytes other than tab, line feed, vertical tab, form feed and
/// carriage return). Bytes that are not UTF-8 (a Latin-1 degree sign in a header, say) are
/// replaced, so that they fail as numbers but pass in free text.
pub(crate) fn decode<'a>(bytes: &'a [u8], file: &str) -> Result<Cow<'a, str>, RecordError> {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(RecordError::at(
            file,
            1,
            1,
            "UTF-16 text is not supported: expected ASCII or UTF-8 text",
        ));
    }
    let mut b = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
    while let [rest @ .., 0x1A | 0x00] = b {
        b = rest;
    }
    if let Some(pos) = b.iter().position(|&c| BINARY[c as usize]) {
        let line = 1 + b[..pos].iter().filter(|&&c| c == b'\n').count();
        let start = b[..pos].iter().rposition(|&c| c == b'\n').map_or(0, |p| p + 1);
        let column = 1 + String::from_utf8_lossy(&b[start..pos]).chars().count();
        return Err(RecordError::at(
            file,
            line,
            column,
            format!("binary data (byte 0x{:02X}): expected a text file", b[pos]),
        ));
    }
    Ok(match std::str::from_utf8(b) {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => String::from_utf8_lossy(b),
    })
}

/// The bytes that make a file binary: control characters other than tab, line feed,
/// vertical tab, form feed and carriage return, and DEL.
static BINARY: [bool; 256] = {
    let mut t = [false; 256];
    let mut c = 0;
    while c < 0x20 {
        t[c] = !matches!(c as u8, b'\t' | b'\n' | 0x0B | 0x0C | b'\r');
        c += 1;
    }
    t[0x7F] = true;
    t
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binary_and_padding() {
        assert!(decode(b"\xEF\xBB\xBF1 2\r\n\x1a\x1a", "f").unwrap() == "1 2\r\n");
        let e = decode(b"1 2\n3 \x004", "f").unwrap_err();
        assert_eq!(e.to_string(), "f:2:3: binary data (byte 0x00): expected a text file");
    }
}
