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
        let lines = if text.is_mapped() {
            // Counted a window at a time, each window's pages handed back once counted: a
            // gigabyte file is not all in memory before any command has read a line of it.
            let mut lines = LineBlocks::default();
            let bytes = text.as_bytes();
            for (w, window) in bytes.chunks(RELEASE_WINDOW).enumerate() {
                lines.count(window);
                text.release(w * RELEASE_WINDOW..w * RELEASE_WINDOW + window.len());
            }
            lines
        } else {
            LineBlocks::new(text.as_bytes())
        };
        Source {
            name,
            lines,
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

/// The bytes of a mapped text whose lines are counted before its pages are handed back (a
/// whole number of blocks).
const RELEASE_WINDOW: usize = 32 << 20;
const _: () = assert!(RELEASE_WINDOW.is_multiple_of(LINE_BLOCK));

/// A text's line index: for each block of [`LINE_BLOCK`] bytes, the newlines before it. One
/// vectorised count per block, independent of the others, so a large text is counted on all
/// cores; 4 bytes a block (a 289 MB file's index is 2.3 MB) whatever the lines' lengths.
#[derive(Debug, Clone)]
struct LineBlocks {
    /// One entry per block, and one for the end of the text.
    newlines_before: Vec<u32>,
    newlines: usize,
}

impl Default for LineBlocks {
    fn default() -> LineBlocks {
        LineBlocks {
            newlines_before: vec![0],
            newlines: 0,
        }
    }
}

impl LineBlocks {
    fn new(bytes: &[u8]) -> LineBlocks {
        let mut lines = LineBlocks::default();
        lines.count(bytes);
        lines
    }

    /// Counts the lines of `bytes`, the text after what was counted so far (which ended at a
    /// block's end, or is all of the text).
    fn count(&mut self, bytes: &[u8]) {
        use rayon::prelude::*;
        let count = |block: &[u8]| memchr::memchr_iter(b'\n', block).count() as u32;
        let counts: Vec<u32> = if bytes.len() >= PARALLEL_COUNT_BYTES {
            bytes.par_chunks(LINE_BLOCK).map(count).collect()
        } else {
            bytes.chunks(LINE_BLOCK).map(count).collect()
        };
        self.newlines_before.reserve(counts.len());
        for c in counts {
            self.newlines += c as usize;
            // Positions are 32-bit, and so is any count of newlines in them.
            self.newlines_before.push(self.newlines as u32);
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
    use super::{LINE_BLOCK, RELEASE_WINDOW, Source};

    /// A mapped text's lines are counted a window at a time: the index is the one of the
    /// whole text counted at once.
    #[test]
    fn a_mapped_text_is_indexed_as_a_string() {
        use std::io::Write;
        let line = "O\tsome label\t1\n";
        let text = line.repeat(RELEASE_WINDOW / line.len() * 2 + 3) + "end";
        let mut file = tempfile::tempfile().expect("temporary file");
        file.write_all(text.as_bytes()).expect("written");
        // SAFETY: a temporary file no one else has.
        let map = unsafe { memmap2::Mmap::map(&file) }.expect("mapped");
        let slot = crate::source::MapSlot::take().expect("a slot");
        let mapped = Source::from_map("m", map, slot);
        assert!(mapped.text.is_mapped());
        let string = Source::new("s", text.clone());
        assert_eq!(mapped.line_count(), string.line_count());
        assert_eq!(mapped.lines.newlines_before, string.lines.newlines_before);
        for offset in [0, RELEASE_WINDOW - 1, RELEASE_WINDOW, text.len()] {
            assert_eq!(mapped.line_col(offset), string.line_col(offset));
        }
    }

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
