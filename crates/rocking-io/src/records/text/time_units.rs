//! The unit of a time column, as a two-column file's header names it: `time (ms)`,
//! `t [s]`, `time_ms`, `Time (seconds)`.

/// Units of a time column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) enum TimeUnit {
    /// Seconds, also what a header that names no unit means.
    #[default]
    Seconds,
    /// Milliseconds.
    Milliseconds,
}

/// The spellings understood, for messages.
pub(crate) const TIME_UNITS_UNDERSTOOD: &str =
    "s, sec, secs, second, seconds, ms, msec, msecs, millisecond or milliseconds";

impl TimeUnit {
    /// How many seconds one unit is: 1 or 0.001.
    pub fn seconds(self) -> f64 {
        match self {
            TimeUnit::Seconds => 1.0,
            TimeUnit::Milliseconds => 1e-3,
        }
    }

    /// The symbol shown in messages: `s` or `ms`.
    pub fn symbol(self) -> &'static str {
        match self {
            TimeUnit::Seconds => "s",
            TimeUnit::Milliseconds => "ms",
        }
    }

    /// The unit spelled `s` (case-insensitive, spaces around ignored), if it is one of
    /// [`TIME_UNITS_UNDERSTOOD`].
    pub fn named(s: &str) -> Option<TimeUnit> {
        match s.trim().to_ascii_lowercase().as_str() {
            "s" | "sec" | "secs" | "second" | "seconds" => Some(TimeUnit::Seconds),
            "ms" | "msec" | "msecs" | "millisecond" | "milliseconds" => Some(TimeUnit::Milliseconds),
            _ => None,
        }
    }
}

/// The name of the first column of a header line: the text before the first `,`, tab or
/// `;`; in a header separated by spaces only, its first word and the bracket that follows
/// it (`time (ms) acc (g)` → `time (ms)`).
fn first_column_name(header: &str) -> &str {
    let h = header.trim_start();
    if let Some(p) = h.find([',', '\t', ';']) {
        return &h[..p];
    }
    let word_end = h.find(char::is_whitespace).unwrap_or(h.len());
    let rest = h[word_end..].trim_start();
    if rest.starts_with(['(', '[']) {
        if let Some(c) = rest.find([')', ']']) {
            return &h[..h.len() - rest.len() + c + 1];
        }
    }
    &h[..word_end]
}

/// The unit a column name states, as written: the text inside its first `(…)` or `[…]`,
/// or a known time unit after its last `_` (`time_ms`). `None` if it states none.
fn stated_unit(name: &str) -> Option<&str> {
    if let Some(o) = name.find(['(', '[']) {
        let rest = &name[o + 1..];
        let c = rest.find([')', ']']).unwrap_or(rest.len());
        let unit = rest[..c].trim();
        return (!unit.is_empty()).then_some(unit);
    }
    let name = name.trim();
    let (_, suffix) = name.rsplit_once('_')?;
    TimeUnit::named(suffix).map(|_| suffix)
}

/// The time unit of a header line's first column: `Ok(None)` when it names none (seconds
/// are meant), `Err(text)` with the unit as written when it names one that is not in
/// [`TIME_UNITS_UNDERSTOOD`].
pub(crate) fn header_time_unit(header: &str) -> Result<Option<TimeUnit>, String> {
    match stated_unit(first_column_name(header)) {
        None => Ok(None),
        Some(u) => TimeUnit::named(u).map(Some).ok_or_else(|| u.to_string()),
    }
}

/// The time unit a comment states for the time column, as in `# time (ms), acc (g)` or
/// `# t [s]`: its first column is named `time` or `t` and carries a known unit. Anything
/// else (`# origin time (UTC)`, `# dt = 0.005 s`) states none.
pub(crate) fn comment_time_unit(comment: &str) -> Option<TimeUnit> {
    let name = first_column_name(comment);
    let word_end = name.find(|c: char| !c.is_alphanumeric()).unwrap_or(name.len());
    let word = name[..word_end].to_ascii_lowercase();
    if word != "time" && word != "t" {
        return None;
    }
    stated_unit(name).and_then(TimeUnit::named)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_units_named_in_headers() {
        let ms = Ok(Some(TimeUnit::Milliseconds));
        let s = Ok(Some(TimeUnit::Seconds));
        assert_eq!(header_time_unit("time (ms),acc (g)"), ms);
        assert_eq!(header_time_unit("Time [msec]\tAcc [g]"), ms);
        assert_eq!(header_time_unit("time (ms) acc (g)"), ms);
        assert_eq!(header_time_unit("t_ms,a_g"), ms);
        assert_eq!(header_time_unit("time_s,acc_g"), s);
        assert_eq!(header_time_unit("# Time (s),Acceleration (g's)"), s);
        assert_eq!(header_time_unit("TIME (Seconds); ACC (cm/s2)"), s);
        assert_eq!(header_time_unit("t, a (g)"), Ok(None));
        assert_eq!(header_time_unit("t acc (g)"), Ok(None));
        assert_eq!(header_time_unit("elapsed_time,acc_g"), Ok(None));
        assert_eq!(header_time_unit("time (min),acc (g)"), Err("min".to_string()));
        assert_eq!(header_time_unit("time [us], acc"), Err("us".to_string()));
    }

    #[test]
    fn time_units_named_in_comments() {
        assert_eq!(comment_time_unit(" time (ms), acc (g)"), Some(TimeUnit::Milliseconds));
        assert_eq!(comment_time_unit(" t [s] a [g]"), Some(TimeUnit::Seconds));
        assert_eq!(comment_time_unit(" origin time (UTC)"), None);
        assert_eq!(comment_time_unit(" time (UTC) of the trigger"), None);
        assert_eq!(comment_time_unit(" dt = 0.005 s"), None);
        assert_eq!(comment_time_unit(" t, a (g)"), None);
    }
}
