//! Line and column numbers of diagnostics for the machine-readable formats (JSON, SARIF,
//! GitHub, concise): 1-based lines, 1-based columns counted in Unicode scalar values
//! (characters), and an end one past the span's last character.

use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Source, SourceDb, Span};

/// Where a span starts and ends, as line and column numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Region {
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
}

/// Line and column of offsets met mostly in increasing order: a column is counted on from the
/// last one on the same line, so thousands of findings on one long line cost the line's length
/// once, not once each. Offsets met out of order fall back to the line index.
struct Cursor<'a> {
    source: &'a Source,
    offset: usize,
    line: usize,
    column: usize,
}

impl<'a> Cursor<'a> {
    fn at_start(source: &'a Source) -> Cursor<'a> {
        Cursor {
            source,
            offset: 0,
            line: 1,
            column: 1,
        }
    }

    fn line_col(&mut self, offset: usize) -> (usize, usize) {
        let text = &self.source.text;
        let offset = offset.min(text.len());
        if self.offset <= offset
            && text.is_char_boundary(offset)
            && text.is_char_boundary(self.offset)
            && !text.as_bytes()[self.offset..offset].contains(&b'\n')
        {
            self.column += text[self.offset..offset].chars().count();
        } else {
            (self.line, self.column) = self.source.line_col(offset);
        }
        self.offset = offset;
        (self.line, self.column)
    }

    /// The region of `span`, counted on from here; the cursor stays at the span's start, so
    /// the next span (usually later in the text) is counted from there.
    fn region(&mut self, span: Span) -> Region {
        let (line, column) = self.line_col(span.start as usize);
        let mut end = Cursor { ..*self };
        let (end_line, end_column) = end.line_col(span.end as usize);
        Region {
            line,
            column,
            end_line,
            end_column,
        }
    }
}

/// Regions of the spans of many diagnostics, given in file order (as lint sorts them).
pub struct Positions<'a> {
    db: &'a SourceDb,
    primary: Option<(FileId, Cursor<'a>)>,
    /// Up to where the primary file's text was last released.
    released: usize,
}

/// How far the primary spans move on before the text behind them is released, and how much
/// before the last one is kept (the next findings' secondary spans are mostly near).
const RELEASE_EVERY: usize = 4 << 20;
const RELEASE_KEEP: usize = 1 << 20;

impl<'a> Positions<'a> {
    pub fn new(db: &'a SourceDb) -> Positions<'a> {
        Positions {
            db,
            primary: None,
            released: 0,
        }
    }

    fn cursor(&mut self, file: FileId) -> &mut Cursor<'a> {
        if self.primary.as_ref().is_none_or(|(f, _)| *f != file) {
            if let Some((done, _)) = self.primary {
                self.db.get(done).text.release_all();
            }
            self.primary = Some((file, Cursor::at_start(self.db.get(file))));
            self.released = 0;
        }
        &mut self.primary.as_mut().expect("set above").1
    }

    /// The region of the diagnostic's primary span. The text well behind it is released
    /// ([`crate::source::SourceText::release`]): a report of findings all through a large mapped
    /// file then holds a few of its pages at a time, not all of them again.
    pub fn primary(&mut self, d: &Diagnostic) -> Region {
        let region = self.cursor(d.file).region(d.span);
        let start = d.span.start as usize;
        if start >= self.released + RELEASE_EVERY + RELEASE_KEEP {
            self.released = start - RELEASE_KEEP;
            // From the start: pages faulted in again by a span far behind go too.
            self.db.get(d.file).text.release(0..self.released);
        }
        region
    }

    /// The region of another span (a secondary label, a fix edit), counted from the last
    /// primary span when it is in the same file and after it.
    pub fn other(&mut self, file: FileId, span: Span) -> Region {
        match &self.primary {
            Some((f, cursor)) if *f == file => Cursor { ..*cursor }.region(span),
            _ => Cursor::at_start(self.db.get(file)).region(span),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regions agree with `Source::line_col` whatever the order the spans come in.
    #[test]
    fn regions_agree_with_the_line_index() {
        let mut db = SourceDb::new();
        let text = "O\tégg\t0\nS\tin\t[bowl]\n\nM\tmix\n";
        let a = db.add(Source::new("a.txt", text));
        let b = db.add(Source::new("b.txt", "ab\ncd"));
        let source = db.get(a).clone();
        let boundaries: Vec<usize> = (0..=text.len())
            .filter(|&i| text.is_char_boundary(i))
            .collect();
        let mut positions = Positions::new(&db);
        for (k, &start) in boundaries
            .iter()
            .enumerate()
            .rev()
            .chain(boundaries.iter().enumerate())
        {
            let end = boundaries[(k + 3).min(boundaries.len() - 1)];
            let span = Span::new(start, end);
            let expected = {
                let (line, column) = source.line_col(start);
                let (end_line, end_column) = source.line_col(end);
                Region {
                    line,
                    column,
                    end_line,
                    end_column,
                }
            };
            let d = Diagnostic::new(crate::lint::registry::find("F101").unwrap(), a, span, "x");
            assert_eq!(positions.primary(&d), expected, "{start}..{end}");
            assert_eq!(positions.other(a, span), expected, "{start}..{end}");
            assert_eq!(positions.other(b, Span::new(3, 5)).line, 2);
        }
    }
}
