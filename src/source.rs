//! Source files and positions: the one module every stage shares for turning byte offsets into
//! lines and columns.

pub(crate) mod text;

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

    /// A source of a mapped file ([`SourceText::mapped_with`]); one that is not UTF-8 is
    /// copied, lossily converted, as [`Source::from_bytes`] does. Its lines are counted a
    /// window at a time as its UTF-8 is checked, each window's pages handed back once both
    /// are done: a gigabyte file is not all in memory before any command has read a line of
    /// it, and its pages are read once before the parts are.
    pub fn from_map(name: impl Into<String>, map: memmap2::Mmap, slot: MapSlot) -> Source {
        let mut lines = LineBlocks::default();
        match SourceText::mapped_with(map, slot, |bytes, window| lines.count(bytes, window)) {
            Ok(text) => Source {
                name: name.into(),
                lines,
                text,
                invalid_utf8: Vec::new(),
            },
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

    /// Whether the text has digits, a colon, digits, a colon and a digit anywhere: a
    /// three-part time (`1:02:03`), or something a line might hold besides. Found as the lines
    /// are counted, so a mapped file's pages are read once for both: whether a cut file's parts
    /// must be parsed once more to decide how its three-part times read
    /// ([`crate::syntax::parser::split`]).
    pub fn may_have_three_part_time(&self) -> bool {
        self.lines.three_part_time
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

// A mapped text's lines are counted a window at a time: a window is whole blocks.
const _: () = assert!(text::CHECK_WINDOW.is_multiple_of(LINE_BLOCK));

/// A text's line index: for each block of [`LINE_BLOCK`] bytes, the newlines before it. One
/// vectorised count per block, independent of the others, so a large text is counted on all
/// cores; 4 bytes a block (a 289 MB file's index is 2.3 MB) whatever the lines' lengths.
#[derive(Debug, Clone)]
struct LineBlocks {
    /// One entry per block, and one for the end of the text.
    newlines_before: Vec<u32>,
    newlines: usize,
    /// See [`Source::may_have_three_part_time`].
    three_part_time: bool,
}

impl Default for LineBlocks {
    fn default() -> LineBlocks {
        LineBlocks {
            newlines_before: vec![0],
            newlines: 0,
            three_part_time: false,
        }
    }
}

impl LineBlocks {
    fn new(bytes: &[u8]) -> LineBlocks {
        let mut lines = LineBlocks::default();
        lines.count(bytes, 0..bytes.len());
        lines
    }

    /// Counts the lines of `text[range]`, the text after what was counted so far (which
    /// ended at a block's end, or is all of the text), and looks at its colons for a
    /// three-part time (the colons' neighbours may be outside the range).
    fn count(&mut self, text: &[u8], range: Range<usize>) {
        use rayon::prelude::*;
        let block = |(index, block): (usize, &[u8])| {
            let start = range.start + index * LINE_BLOCK;
            let three = memchr::memchr_iter(b':', block)
                .any(|colon| three_part_time_at(text, start + colon));
            let newlines = memchr::memchr_iter(b'\n', block).count() as u32;
            (newlines, three)
        };
        let bytes = &text[range.clone()];
        let counts: Vec<(u32, bool)> = if bytes.len() >= PARALLEL_COUNT_BYTES {
            bytes
                .par_chunks(LINE_BLOCK)
                .enumerate()
                .map(block)
                .collect()
        } else {
            bytes.chunks(LINE_BLOCK).enumerate().map(block).collect()
        };
        self.newlines_before.reserve(counts.len());
        for (newlines, three) in counts {
            self.newlines += newlines as usize;
            self.three_part_time |= three;
            // Positions are 32-bit, and so is any count of newlines in them.
            self.newlines_before.push(self.newlines as u32);
        }
    }
}

/// Whether the colon at `colon` is the first of a three-part time: digits, the colon, digits,
/// a colon and a digit (or something a line might hold besides, see
/// [`Source::may_have_three_part_time`]).
fn three_part_time_at(bytes: &[u8], colon: usize) -> bool {
    let digits = bytes[colon + 1..]
        .iter()
        .take_while(|b| b.is_ascii_digit())
        .count();
    let next = colon + 1 + digits;
    colon > 0
        && bytes[colon - 1].is_ascii_digit()
        && digits > 0
        && bytes.get(next) == Some(&b':')
        && bytes.get(next + 1).is_some_and(u8::is_ascii_digit)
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
    use super::{LINE_BLOCK, Source, text::CHECK_WINDOW as RELEASE_WINDOW};

    /// A source of `text` mapped from a temporary file.
    fn mapped_source(text: &str) -> Source {
        let map = crate::source::text::tests::map(text.as_bytes());
        Source::from_map("m", map, crate::source::MapSlot::take().expect("a slot"))
    }

    /// A mapped text's lines are counted a window at a time: the index is the one of the
    /// whole text counted at once.
    #[test]
    fn a_mapped_text_is_indexed_as_a_string() {
        let _mappings = crate::source::text::tests::large_mappings();
        let line = "O\tsome label\t1\n";
        let text = line.repeat(RELEASE_WINDOW / line.len() * 2 + 3) + "end";
        let mapped = mapped_source(&text);
        assert!(mapped.text.is_mapped());
        let string = Source::new("s", text.clone());
        assert_eq!(mapped.line_count(), string.line_count());
        assert_eq!(mapped.lines.newlines_before, string.lines.newlines_before);
        for offset in [0, RELEASE_WINDOW - 1, RELEASE_WINDOW, text.len()] {
            assert_eq!(mapped.line_col(offset), string.line_col(offset));
        }
    }

    /// A three-part time is seen wherever it falls: across a block's end, a window's end, at
    /// the text's ends, in a mapped text and in a string; a two-part time, or digits and
    /// colons that are not one, are not.
    #[test]
    fn three_part_times_are_seen_across_blocks_and_windows() {
        let _mappings = crate::source::text::tests::large_mappings();
        let filler = "O\tsome label\t1\n".repeat(RELEASE_WINDOW / 15 + 40);
        for (time, three) in [
            ("1:02:03", true),
            ("12:3", false),
            (":1:2", false),
            ("1::2", false),
        ] {
            for at in [
                0,
                LINE_BLOCK - 3,
                LINE_BLOCK - 1,
                RELEASE_WINDOW - 2,
                filler.len(),
            ] {
                let mut text = filler.clone();
                text.insert_str(at, &format!(" {time} "));
                let string = Source::new("s", text.clone());
                assert_eq!(string.may_have_three_part_time(), three, "{time} at {at}");
                let mapped = mapped_source(&text);
                assert!(mapped.text.is_mapped());
                assert_eq!(mapped.may_have_three_part_time(), three, "{time} at {at}");
            }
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
