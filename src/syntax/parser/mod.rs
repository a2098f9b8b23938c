//! The parser: tokens to lines to fields to a [`SyntaxFile`]. It accepts every dialect found in
//! public FOON data and never fails: what it cannot read becomes a diagnostic and a `Malformed`
//! or `Unknown` node, and parsing goes on with the next line.

//!
//! One concept a file: [`fields`] splits a line into fields, [`controls`] reports invalid and
//! control characters, [`tags`] reads the tag and dispatches, [`lines`] reads the fields of an
//! object, state or motion line, [`value`] and [`time`] are the grammars of related values and
//! motion times, [`marks`] finds the bytes that end lines and fields, [`units`] groups lines
//! into units and [`parts`] cuts a large file into parts that parse alone. Each fast path sits beside the slow path it shortcuts, and
//! [`parse_without_fast_paths`] exists so a test can check that both give the same result.

mod controls;
mod fields;
mod lines;
mod marks;
mod parts;
mod tags;
mod time;
mod units;
mod value;

pub use parts::{Part, split};

use super::ast::*;
use super::lexer::LineToken;
use crate::diagnostic::Diagnostic;
use crate::rule::Rule;
use crate::source::{FileId, Source, Span};
use crate::syntax::rules::F108;
use logos::Logos;
use units::UnitGrouper;

/// The result of parsing one file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Parsed {
    pub file: SyntaxFile,
    pub diagnostics: Vec<Diagnostic>,
}

/// Parses FOON text. Never panics; every problem is a diagnostic.
pub fn parse(source: &Source, file_id: FileId) -> Parsed {
    parse_part(source, file_id, &Part::whole(source))
}

/// Parses one [`Part`] of a source: the lines of `part.bytes`, with spans into the whole text
/// and line indices from the part's first line. The parts of [`split`] parse to what the whole
/// file parses to, so a large file is parsed on all cores and never as one tree.
pub fn parse_part(source: &Source, file_id: FileId, part: &Part) -> Parsed {
    parse_with(source, file_id, part, Paths::Fast)
}

/// Parses with every fast path off: each line lexed into tokens, each related value through
/// its grammar, each token checked for control characters. The fast paths must give exactly
/// this tree and these diagnostics; this exists so that a test can check they do.
#[doc(hidden)]
pub fn parse_without_fast_paths(source: &Source, file_id: FileId) -> Parsed {
    parse_with(source, file_id, &Part::whole(source), Paths::Slow)
}

/// Whether the parser may take its shortcuts for plain lines and values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Paths {
    Fast,
    Slow,
}

fn parse_with(source: &Source, file_id: FileId, part: &Part, paths: Paths) -> Parsed {
    let range = part.bytes.clone();
    // About 19 bytes a line in real networks: room enough that the lists seldom grow.
    let lines = if range.len() == source.text.len() {
        source.line_count()
    } else {
        range.len() / 16 + 1
    };
    let mut parser = Parser {
        source,
        file_id,
        diagnostics: Vec::new(),
        fields: Vec::with_capacity(lines * 3),
        // Room for the lists' usual sizes (a related value or list every four lines, a motion
        // every dozen), so that they seldom grow: each growth copies the whole list.
        spans: Vec::with_capacity(lines / 4),
        motions: Vec::with_capacity(lines / 12),
        numbered: false,
        untagged: [(0, Span::default()); 3],
        keyed_comments: false,
        fast: paths == Paths::Fast,
    };
    let bad_bytes = source
        .invalid_utf8
        .iter()
        .filter(|s| range.contains(&(s.start as usize)));
    for &span in bad_bytes {
        parser.diagnostics.push(
            Diagnostic::new(&F108, file_id, span, "invalid UTF-8")
                .with_label("these bytes are not UTF-8")
                .with_note("FOON files are UTF-8 text; the bytes were read as U+FFFD")
                .with_help("re-save the file as UTF-8"),
        );
    }
    let file = parser.file(part, lines);
    Parsed {
        file,
        diagnostics: parser.diagnostics,
    }
}

struct Parser<'a> {
    source: &'a Source,
    file_id: FileId,
    diagnostics: Vec<Diagnostic>,
    /// Every line's fields, in order (becomes [`SyntaxFile::fields`]).
    fields: Vec<Field>,
    /// Becomes [`SyntaxFile::spans`].
    spans: Vec<Span>,
    /// Becomes [`SyntaxFile::motions`].
    motions: Vec<MotionLine>,
    /// Becomes [`SyntaxFile::numbered`].
    numbered: bool,
    /// Becomes [`SyntaxFile::untagged`].
    untagged: [(usize, Span); 3],
    /// Becomes [`SyntaxFile::keyed_comments`].
    keyed_comments: bool,
    /// Whether the fast paths are on ([`parse_without_fast_paths`] turns them off).
    fast: bool,
}

type Tokens = Vec<(LineToken, Span)>;

impl<'a> Parser<'a> {
    fn text(&self, span: Span) -> &'a str {
        self.source.slice(span)
    }

    fn report(
        &mut self,
        rule: &'static Rule,
        span: Span,
        message: impl Into<String>,
    ) -> &mut Diagnostic {
        self.diagnostics
            .push(Diagnostic::new(rule, self.file_id, span, message));
        self.diagnostics.last_mut().expect("just pushed")
    }

    fn file(&mut self, part: &Part, lines: usize) -> SyntaxFile {
        let text = &self.source.text[..part.bytes.end];
        let bytes = text.as_bytes();
        let bom = part.bytes.start == 0 && text.starts_with('\u{feff}');
        let start = part.bytes.start + if bom { '\u{feff}'.len_utf8() } else { 0 };
        let mut lines = Vec::with_capacity(lines);
        let mut grouper = UnitGrouper::default();
        // A unit is rarely under eight lines: enough room that the list seldom grows.
        grouper.units.reserve(lines.capacity() / 8);
        let mut tokens: Tokens = Vec::with_capacity(16);
        // The marks of the whole part (TABs, line ends, `\r`s, control characters), found by
        // one vectorised scan: a plain line is split at its TABs without looking at its other
        // bytes.
        let mut marks = marks::Marks::new(&bytes[start..]).map(|i| i + start);
        // Reused for every line (a plain `Vec`: a small vector's push and reads branch on
        // where its items are, and this is pushed to for every field of every line).
        let mut tabs: Vec<usize> = Vec::with_capacity(16);
        let mut line_start = start;
        while line_start < text.len() {
            tabs.clear();
            // Marks other than TABs and the line feed: `\r`s, control characters, the first
            // bytes of some characters.
            let mut others = 0;
            let newline = loop {
                match marks.next() {
                    Some(i) if bytes[i] == b'\n' => break Some(i),
                    Some(i) if bytes[i] == b'\t' => tabs.push(i),
                    Some(_) => others += 1,
                    None => break None,
                }
            };
            // A line ends at `\n` or `\r\n` (a lone `\r` is a token of the line, reported).
            let (content_end, next, crlf) = match newline {
                Some(newline) => {
                    let crlf = newline > line_start && bytes[newline - 1] == b'\r';
                    (newline - usize::from(crlf), newline + 1, crlf)
                }
                None => (text.len(), text.len(), false),
            };
            let content = Span::new(line_start, content_end);
            let newline = Span::new(content_end, next);
            // Only the `\r` of a `\r\n`, if any.
            let only_tabs = others == usize::from(crlf);
            let line = match self.plain_fields(content, &tabs, only_tabs) {
                Some(fields) => self.fields_line(content, newline, Separator::Tabs, fields),
                None => {
                    tokens.clear();
                    let mut lexer = LineToken::lexer(&text[line_start..content_end]);
                    while let Some(token) = lexer.next() {
                        let range = lexer.span();
                        let span = Span::new(line_start + range.start, line_start + range.end);
                        // `Err` is unreachable with the token set, but never trust that with
                        // input bytes.
                        tokens.push((token.unwrap_or(LineToken::Text), span));
                    }
                    self.line(content, newline, &tokens)
                }
            };
            grouper.push(lines.len(), &line.kind);
            lines.push(line);
            line_start = next;
        }
        let units = grouper.finish(lines.len());
        SyntaxFile {
            bom,
            lines,
            units,
            fields: std::mem::take(&mut self.fields),
            spans: std::mem::take(&mut self.spans),
            motions: std::mem::take(&mut self.motions),
            numbered: self.numbered,
            first_line: part.first_line,
            untagged: self.untagged,
            keyed_comments: self.keyed_comments,
        }
    }
    fn push_fields(&mut self, fields: &[Field]) -> FieldRange {
        let start = self.fields.len() as u32;
        self.fields.extend_from_slice(fields);
        FieldRange {
            start,
            end: self.fields.len() as u32,
        }
    }

    /// Adds a list to [`SyntaxFile::spans`].
    fn push_spans(&mut self, spans: &[Span]) -> SpanList {
        let start = self.spans.len() as u32;
        self.spans.extend_from_slice(spans);
        SpanList {
            start,
            end: self.spans.len() as u32,
        }
    }
}

fn truncate(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_string()
    } else {
        let cut: String = text.chars().take(max).collect();
        format!("{cut}…")
    }
}
