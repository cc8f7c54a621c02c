//! The channel a sweep reads of each record file: the spec's `channels` (and
//! `vertical_channels`) checked against the block's files, the channel taken said on
//! stderr, a vertical channel refused as a horizontal motion unless the spec names it, a
//! horizontal channel read as a vertical motion warned of, and sweep.json's
//! `record_channels`.

use crate::error::bad;
use anyhow::Result;
use rocking_io::records::GroundRecord;
use rocking_io::sweep_spec::{NamedChannel, RecordFile};

/// Which ground motion a record file of a sweep gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Read {
    /// A horizontal motion (`records`, `records_dir`).
    Horizontal,
    /// A vertical motion (`vertical_records`).
    Vertical,
}

impl Read {
    /// The key that names a file's channel.
    fn key(self) -> &'static str {
        match self {
            Read::Horizontal => "channels",
            Read::Vertical => "vertical_channels",
        }
    }

    /// What one of the files is.
    fn file_is(self) -> &'static str {
        match self {
            Read::Horizontal => "a record",
            Read::Vertical => "a vertical record",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Read::Horizontal => "horizontal",
            Read::Vertical => "vertical",
        }
    }
}

/// Refuses a `channels` (or `vertical_channels`) entry that names no file of its block's
/// `records` (or `vertical_records`).
pub fn check_named(source: &str, named: &[NamedChannel], files: &[RecordFile], read: Read) -> Result<()> {
    match named.iter().find(|n| !files.iter().any(|f| f.name == n.file)) {
        Some(n) => Err(bad(format!(
            "{source}:{}: motion.{} names `{}`, which is not {} of this [[motion]] block: expected one of {}",
            n.line,
            read.key(),
            n.file,
            read.file_is(),
            files
                .iter()
                .map(|f| format!("`{}`", f.name))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
        None => Ok(()),
    }
}

/// The channel a sweep reads of a record file of a multi-channel format (COSMOS, CSMIP),
/// or of a file whose orientation is not the one it is read as.
pub struct ChannelTaken {
    /// The file, as results.csv names it.
    pub file: String,
    /// The channel read, numbered from 1.
    pub channel: usize,
    /// The number of acceleration channels in the file.
    pub of: usize,
    /// The channel's label, as the file writes it.
    pub label: String,
    /// What says the channel is vertical, if anything does.
    pub vertical: Option<String>,
    /// What says the channel is horizontal, if anything does.
    pub horizontal: Option<String>,
    /// Whether the spec names the channel (else it is the first).
    pub named: bool,
    /// Which motion it is read as.
    pub read: Read,
}

impl ChannelTaken {
    /// The channel `gr` was read at from file `f` as the motion `read`; `None` for a
    /// format of one channel, unless that channel's orientation is the other one (a PEER
    /// vertical component read as a horizontal motion: channel 1 of 1).
    pub fn of(gr: &GroundRecord, f: &RecordFile, named: bool, read: Read) -> Option<ChannelTaken> {
        let other = match read {
            Read::Horizontal => gr.vertical.as_ref(),
            Read::Vertical => gr.horizontal.as_ref(),
        };
        let channel = gr.channel.or_else(|| other.map(|_| 1))?;
        Some(ChannelTaken {
            file: f.name.clone(),
            channel,
            of: gr.channels.max(1),
            label: gr.channel_labels.get(channel - 1).cloned().unwrap_or_default(),
            vertical: gr.vertical.clone(),
            horizontal: gr.horizontal.clone(),
            named,
            read,
        })
    }

    /// Says on stderr which channel is read; refuses a vertical one read as a horizontal
    /// motion that the spec (`source`, the block at line `line`) does not name; warns of a
    /// horizontal one read as a vertical motion.
    pub fn check(&self, source: &str, line: usize) -> Result<()> {
        let (file, c, label) = (&self.file, self.channel, &self.label);
        let key = self.read.key();
        let how = format!("{key} = {{ \"{file}\" = N }} in the [[motion]] block at {source}:{line}");
        if let (Read::Horizontal, Some(why), false) = (self.read, &self.vertical, self.named) {
            let (of, take) = (self.of, format!("channels = {{ \"{file}\" = {c} }}"));
            let choose = if of > 1 {
                format!("name a horizontal channel (1 to {of}) with {how}, or take this one with {take}")
            } else {
                format!("to take it, name it with {take} in the [[motion]] block at {source}:{line}")
            };
            return Err(bad(format!(
                "{file}: channel {c} of {of} (`{label}`) is vertical ({why}): a sweep takes a vertical channel as the horizontal ground motion only when its spec names it; {choose}"
            )));
        }
        if self.of > 1 {
            let which = if self.named {
                " (named in the spec)".to_string()
            } else {
                format!(" (the first; name another with {how})")
            };
            let role = match self.read {
                Read::Horizontal => "",
                Read::Vertical => ", the vertical record",
            };
            eprintln!(
                "note: sweep: {file}: channel {c} of {}, `{label}`{role}{which}",
                self.of
            );
        }
        match self.read {
            Read::Horizontal => {
                if let Some(why) = &self.vertical {
                    eprintln!("warning: sweep: {file}: channel {c} (`{label}`) is vertical ({why}), named in the spec, used as the horizontal ground motion");
                }
            }
            Read::Vertical => {
                if let Some(why) = &self.horizontal {
                    eprintln!("warning: sweep: {file}: channel {c} (`{label}`) is horizontal ({why}), used as the vertical ground motion");
                }
            }
        }
        Ok(())
    }

    /// The entry of sweep.json's `record_channels`.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "file": self.file,
            "channel": self.channel,
            "channels": self.of,
            "label": self.label,
            "vertical": self.vertical,
            "horizontal": self.horizontal,
            "named_in_spec": self.named,
            "read_as": self.read.name(),
        })
    }
}
