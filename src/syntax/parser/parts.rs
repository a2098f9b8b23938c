//! Cutting a large file into parts that parse (and lint) alone, so a big network is parsed on all
//! cores and never held as one tree.

use crate::source::{FileId, Source};
use crate::syntax::clock::Notation;

/// A run of whole lines of a source: what [`parse_part`] reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Part {
    /// Byte range in the source's text, from a line start to a line start (or the end).
    pub bytes: std::ops::Range<usize>,
    /// The 0-based line index of its first line.
    pub first_line: usize,
    /// How the whole file's three-part times read, when the file is cut and has any: a part
    /// alone may have another majority. `None`: decided by the part itself, which is the
    /// file's reading (the part is the whole file, or the file has no three-part time).
    pub notation: Option<Notation>,
}

impl Part {
    /// The whole text as one part.
    pub fn whole(source: &Source) -> Part {
        Part {
            bytes: 0..source.text.len(),
            first_line: 0,
            notation: None,
        }
    }
}

/// Cuts a source into parts of about `target` bytes that parse and lint as the whole file
/// does. A part ends after a line that is exactly `//` and the next begins with an `O⇥` line,
/// so no unit is cut, the next part starts with a unit that has an object (an empty unit at a
/// part's start would escape the empty-unit rule), and the line grouping state after a `//`
/// is the state at a part's start. One `memmem` pass for the cuts: linear in the text.
///
/// In a file with a three-part time (`a:b:c`) whether it means `h:mm:ss` or `m:ss:cc` is
/// decided by the majority of the whole file's times ([`Notation`]): the parts of such a file
/// are parsed once more, on all cores, to count them, and each part carries the file's reading.
pub fn split(source: &Source, target: usize) -> Vec<Part> {
    let mut parts = cut(source, target);
    if parts.len() > 1 && source.may_have_three_part_time() {
        use rayon::prelude::*;
        let (two, three) = parts
            .par_iter()
            .map(|part| {
                crate::syntax::clock::time_counts(&super::parse_part(source, FileId(0), part).file)
            })
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
        let notation = Notation::from_counts(two, three);
        for part in &mut parts {
            part.notation = Some(notation);
        }
    }
    parts
}

/// The lines after which a part's cut is looked for, if its bytes have not reached the target
/// first: a part's syntax tree and model cost by the line, so a file of short lines (a chain
/// of one-object units, 7 bytes a line) cut by bytes alone would make parts of 150,000 lines a
/// MiB, 50 MB each while in flight (a 62 MB file of them peaked at 1.2 GB). An ordinary network
/// (19 bytes a line) reaches a MiB first.
pub const PART_LINES: usize = 1 << 16;

/// The cuts of [`split`].
fn cut(source: &Source, target: usize) -> Vec<Part> {
    let bytes = source.text.as_bytes();
    let target = target.max(1);
    if bytes.len() <= target {
        return vec![Part::whole(source)];
    }
    let mut parts = Vec::with_capacity(bytes.len() / target + 1);
    let mut start = 0;
    let mut first_line = 0;
    while bytes.len() - start > target {
        // At most `target` bytes or PART_LINES lines before the cut is looked for, whichever
        // comes first.
        let by_lines = source
            .line_start(first_line + PART_LINES)
            .unwrap_or(bytes.len());
        let Some(cut) = next_cut(bytes, (start + target).min(by_lines)) else {
            break;
        };
        parts.push(Part {
            bytes: start..cut,
            first_line,
            notation: None,
        });
        // The source's line index counts the lines before the cut.
        first_line = source.line_index(cut);
        start = cut;
    }
    parts.push(Part {
        bytes: start..bytes.len(),
        first_line,
        notation: None,
    });
    parts
}

/// The first offset after `from` that starts an `O⇥` line right after a `//` line.
fn next_cut(bytes: &[u8], from: usize) -> Option<usize> {
    // The match begins with the newline before `//`, so the `//` starts a line.
    let at = from.saturating_sub(1);
    memchr::memmem::find(&bytes[at..], b"\n//\nO\t").map(|found| at + found + 4)
}
