//! Tokens of a line of numbers, with their byte offsets and character columns.

/// 1-based character column of byte offset `off` in `line`.
pub(crate) fn column(line: &str, off: usize) -> usize {
    1 + line.get(..off).map_or(off, |s| s.chars().count())
}

/// Whitespace-, comma- or semicolon-separated tokens of `line` with their byte offsets.
pub(crate) fn tokens(line: &str) -> impl Iterator<Item = (usize, &str)> {
    let is_sep = |c: u8| SEPARATOR[c as usize];
    let bytes = line.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() && is_sep(bytes[i]) {
            i += 1;
        }
        if i >= bytes.len() {
            return None;
        }
        let start = i;
        while i < bytes.len() && !is_sep(bytes[i]) {
            i += 1;
        }
        // Separators are ASCII, so both ends are on character boundaries.
        Some((start, &line[start..i]))
    })
}

/// Field separators: ASCII whitespace, `,` and `;`.
static SEPARATOR: [bool; 256] = {
    let mut t = [false; 256];
    t[b' ' as usize] = true;
    t[b'\t' as usize] = true;
    t[b'\n' as usize] = true;
    t[b'\r' as usize] = true;
    t[0x0B] = true;
    t[0x0C] = true;
    t[b',' as usize] = true;
    t[b';' as usize] = true;
    t
};
