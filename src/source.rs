//! Source files and positions: the one module every stage shares for turning byte offsets into
//! lines and columns.

mod text;

use std::ops::Range;
pub use text::{MapSlot, SourceText};

/// A byte range in one source text. Half-open, like `Range<usize>`, but `Copy` and small.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, PartialOrd, Ord)]
pub struct Span {
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Span {
        Span {
            start: start as u32,
            end: end as u32,
        }
    }

    pub fn range(self) -> Range<usize> {
        self.start as usize..self.end as usize
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }

    /// The smallest span that covers both.
    pub fn cover(self, other: Span) -> Span {
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    /// A sub-span given relative offsets into this one.
    pub fn sub(self, start: usize, end: usize) -> Span {
        Span::new(self.start as usize + start, self.start as usize + end)
    }
}

/// Index of a source in a [`SourceDb`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct FileId(pub u32);

/// One input text with its name and line index.
///
/// Text that was not valid UTF-8 is stored lossily converted (each bad sequence becomes U+FFFD)
/// and the positions of the bad sequences are kept, so the linter can report them.
#[derive(Debug, Clone)]
pub struct Source {
    pub name: String,
    pub text: SourceText,
    /// The lines of the text, by blocks of bytes ([`LineBlocks`]): counted once, on all cores
    /// for a large text, as the text arrives.
    lines: LineBlocks,
    /// Byte offsets (in `text`) where invalid UTF-8 was replaced.
    pub invalid_utf8: Vec<Span>,
}

impl Source {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Source {
        Source::of_text(name.into(), SourceText::from(text.into()))
    }

    fn of_text(name: String, text: SourceText) -> Source {
        Source {
            name,
            lines: LineBlocks::new(text.as_bytes()),
            text,
            invalid_utf8: Vec::new(),
        }
    }

    /// A source of a mapped file ([`SourceText::mapped`]); one that is not UTF-8 is copied,
    /// lossily converted, as [`Source::from_bytes`] does.
    pub fn from_map(name: impl Into<String>, map: memmap2::Mmap, slot: MapSlot) -> Source {
        match SourceText::mapped(map, slot) {
            Ok(text) => Source::of_text(name.into(), text),
            Err(map) => Source::from_invalid(name.into(), &map),
        }
    }

    /// Builds a source from raw bytes, replacing invalid UTF-8 and remembering where.
    pub fn from_bytes(name: impl Into<String>, bytes: &[u8]) -> Source {
        match std::str::from_utf8(bytes) {
            Ok(text) => Source::new(name, text),
            Err(_) => Source::from_invalid(name.into(), bytes),
        }
    }

    /// [`Source::from_bytes`] that takes the buffer, so valid UTF-8 (nearly every file) is
    /// never copied.
    pub fn from_vec(name: impl Into<String>, bytes: Vec<u8>) -> Source {
        match String::from_utf8(bytes) {
            Ok(text) => Source::new(name, text),
            Err(error) => Source::from_invalid(name.into(), error.as_bytes()),
        }
    }

    fn from_invalid(name: String, bytes: &[u8]) -> Source {
        let mut text = String::with_capacity(bytes.len() + 16);
        let mut invalid = Vec::new();
        for chunk in bytes.utf8_chunks() {
            text.push_str(chunk.valid());
            if !chunk.invalid().is_empty() {
                let start = text.len();
                text.push(char::REPLACEMENT_CHARACTER);
                invalid.push(Span::new(start, text.len()));
            }
        }
        let mut source = Source::new(name, text);
        source.invalid_utf8 = invalid;
        source
    }

    /// The byte offset where the 0-based `line` starts; `None` past the last line.
    pub fn line_start(&self, line: usize) -> Option<usize> {
        if line >= self.line_count() {
            return None;
        }
        if line == 0 {
            return Some(0);
        }
        // The line starts after newline number `line - 1` (0-based): in the last block whose
        // newlines before it are at most that many.
        let newline = line - 1;
        let before = &self.lines.newlines_before;
        let block = before.partition_point(|&b| b as usize <= newline) - 1;
        let from = block * LINE_BLOCK;
        let bytes = self.text.as_bytes();
        let to = (from + LINE_BLOCK).min(bytes.len());
        memchr::memchr_iter(b'\n', &bytes[from..to])
            .nth(newline - before[block] as usize)
            .map(|at| from + at + 1)
    }

    /// The byte range of the 0-based `line` with its line ending; `None` past the last line.
    pub fn line_range(&self, line: usize) -> Option<std::ops::Range<usize>> {
        let start = self.line_start(line)?;
        let end = memchr::memchr(b'\n', &self.text.as_bytes()[start..])
            .map_or(self.text.len(), |newline| start + newline + 1);
        Some(start..end)
    }

    /// The number of lines (a text without a newline is one line).
    pub fn line_count(&self) -> usize {
        self.lines.newlines + 1
    }

    /// 0-based line index of a byte offset (the last line for an offset past the end).
    pub fn line_index(&self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        // The newlines before the offset's block, then those in the block before it.
        let block = offset / LINE_BLOCK;
        let from = block * LINE_BLOCK;
        self.lines.newlines_before[block] as usize
            + memchr::memchr_iter(b'\n', &self.text.as_bytes()[from..offset]).count()
    }

    /// 1-based line and 1-based column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_index(offset);
        let start = self.line_start(line).unwrap_or(0);
        let column = self
            .text
            .get(start..offset)
            .map_or(offset - start, |s| s.chars().count());
        (line + 1, column + 1)
    }

    /// Byte offset of a 1-based line and column (in characters); clamps to the text.
    pub fn offset_of(&self, line: usize, column: usize) -> usize {
        let Some(range) = self.line_range(line.saturating_sub(1)) else {
            return self.text.len();
        };
        let start = range.start;
        let text = &self.text[range];
        let line = text.strip_suffix('\n').unwrap_or(text);
        line.char_indices()
            .nth(column.saturating_sub(1))
            .map_or(start + line.len(), |(i, _)| start + i)
    }

    pub fn slice(&self, span: Span) -> &str {
        self.text.get(span.range()).unwrap_or("")
    }
}

/// The bytes of a block of a [`Source`]'s line index: a line is found from its block's count
/// by a vectorised scan of at most this many bytes.
pub const LINE_BLOCK: usize = 512;

/// Texts at least this large are counted on all cores.
const PARALLEL_COUNT_BYTES: usize = 4 << 20;

/// A text's line index: for each block of [`LINE_BLOCK`] bytes, the newlines before it. One
/// vectorised count per block, independent of the others, so a large text is counted on all
/// cores; 4 bytes a block (a 289 MB file's index is 2.3 MB) whatever the lines' lengths.
#[derive(Debug, Clone)]
struct LineBlocks {
    /// One entry per block, and one for the end of the text.
    newlines_before: Vec<u32>,
    newlines: usize,
}

impl LineBlocks {
    fn new(bytes: &[u8]) -> LineBlocks {
        use rayon::prelude::*;
        let count = |block: &[u8]| memchr::memchr_iter(b'\n', block).count() as u32;
        let counts: Vec<u32> = if bytes.len() >= PARALLEL_COUNT_BYTES {
            bytes.par_chunks(LINE_BLOCK).map(count).collect()
        } else {
            bytes.chunks(LINE_BLOCK).map(count).collect()
        };
        let mut newlines_before = Vec::with_capacity(counts.len() + 1);
        let mut newlines = 0usize;
        newlines_before.push(0);
        for c in counts {
            newlines += c as usize;
            // Positions are 32-bit, and so is any count of newlines in them.
            newlines_before.push(newlines as u32);
        }
        LineBlocks {
            newlines_before,
            newlines,
        }
    }
}

/// All sources of one run, addressed by [`FileId`]; diagnostics point into it.
#[derive(Debug, Default, Clone)]
pub struct SourceDb {
    sources: Vec<Source>,
}

impl SourceDb {
    pub fn new() -> SourceDb {
        SourceDb::default()
    }

    pub fn add(&mut self, source: Source) -> FileId {
        self.sources.push(source);
        FileId(self.sources.len() as u32 - 1)
    }

    pub fn get(&self, id: FileId) -> &Source {
        &self.sources[id.0 as usize]
    }

    /// Puts `source` in place of the source `id`, keeping its id (a fixed file's new text).
    pub fn replace(&mut self, id: FileId, source: Source) {
        self.sources[id.0 as usize] = source;
    }

    pub fn len(&self) -> usize {
        self.sources.len()
    }

    pub fn is_empty(&self) -> bool {
        self.sources.is_empty()
    }

    pub fn iter(&self) -> impl Iterator<Item = (FileId, &Source)> {
        self.sources
            .iter()
            .enumerate()
            .map(|(i, s)| (FileId(i as u32), s))
    }
}

impl<'a> codespan_reporting::files::Files<'a> for SourceDb {
    type FileId = FileId;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: FileId) -> Result<&'a str, codespan_reporting::files::Error> {
        self.sources
            .get(id.0 as usize)
            .map(|s| s.name.as_str())
            .ok_or(codespan_reporting::files::Error::FileMissing)
    }

    fn source(&'a self, id: FileId) -> Result<&'a str, codespan_reporting::files::Error> {
        self.sources
            .get(id.0 as usize)
            .map(|s| s.text.as_str())
            .ok_or(codespan_reporting::files::Error::FileMissing)
    }

    fn line_index(
        &'a self,
        id: FileId,
        byte_index: usize,
    ) -> Result<usize, codespan_reporting::files::Error> {
        let source = self
            .sources
            .get(id.0 as usize)
            .ok_or(codespan_reporting::files::Error::FileMissing)?;
        Ok(source.line_index(byte_index))
    }

    fn line_range(
        &'a self,
        id: FileId,
        line_index: usize,
    ) -> Result<Range<usize>, codespan_reporting::files::Error> {
        let source = self
            .sources
            .get(id.0 as usize)
            .ok_or(codespan_reporting::files::Error::FileMissing)?;
        source
            .line_range(line_index)
            .ok_or(codespan_reporting::files::Error::LineTooLarge {
                given: line_index,
                max: source.line_count() - 1,
            })
    }
}

#[cfg(test)]
mod line_index_tests {
    use super::{LINE_BLOCK, Source};

    /// Every offset's line and every line's range, against a plain scan, for texts of a few
    /// blocks with and without a last newline, empty lines, CRLF, and lines longer than a
    /// block (blocks without a newline).
    #[test]
    fn the_block_index_agrees_with_a_scan() {
        for lines in [0, 1, 31, 32, 33, 200, 701] {
            for last_newline in [false, true] {
                let mut text = String::new();
                for i in 0..lines {
                    text.push_str(&"é".repeat(i % 3));
                    if i % 97 == 3 {
                        text.push_str(&"x".repeat(LINE_BLOCK * (1 + i % 3) + i % 7));
                    }
                    text.push_str(if i % 5 == 0 { "\r\n" } else { "\n" });
                }
                if !last_newline {
                    text.push_str("end");
                }
                let source = Source::new("t", text.clone());
                let starts: Vec<usize> = std::iter::once(0)
                    .chain(text.match_indices('\n').map(|(i, _)| i + 1))
                    .collect();
                assert_eq!(source.line_count(), starts.len());
                for offset in 0..=text.len() + 2 {
                    let line = starts.partition_point(|&s| s <= offset.min(text.len())) - 1;
                    assert_eq!(source.line_index(offset), line, "offset {offset}");
                }
                for (line, &start) in starts.iter().enumerate() {
                    let end = starts.get(line + 1).copied().unwrap_or(text.len());
                    assert_eq!(source.line_start(line), Some(start));
                    assert_eq!(source.line_range(line), Some(start..end));
                }
                assert_eq!(source.line_start(starts.len()), None);
            }
        }
    }
}
