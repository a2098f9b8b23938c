//! rustc-style diagnostics through codespan-reporting, safe and bounded whatever the input:
//!
//! - each diagnostic shows a window of at most [`WINDOW`] characters of each line it points
//!   into, cut with `…`, so a 1 MB line prints a few hundred bytes, not the megabyte;
//! - control characters (ESC, OSC sequences, lone CR, bidi overrides) are shown as visible
//!   symbols (`␛`), in the excerpts, the messages and the file names, so input cannot drive
//!   the terminal;
//! - after [`SHOWN_PER_RULE`] findings of one rule in one file the rest are summed up in one
//!   line, so output stays linear in the input and readable.
//!
//! Each diagnostic is rendered against a small excerpt of its sources, not the sources
//! themselves; locations (`file:line:column`) are the real ones.

use crate::diagnostic::{Diagnostic, Severity, Summary};
use crate::lint::fix::Fixable;
use crate::source::{FileId, SourceDb};
use codespan_reporting::diagnostic as cs;
use codespan_reporting::files::{Error as FilesError, Location};
use codespan_reporting::term::{self, Config};
use rustc_hash::FxHashMap;
use std::io;
use std::ops::Range;

/// Characters of a line shown around the place a diagnostic points to.
pub const WINDOW: usize = 120;

/// How many lines of a label that spans lines are shown whole.
const MULTI_LINE: usize = 64;

/// Findings of one rule in one file shown in full; the rest are counted.
pub const SHOWN_PER_RULE: usize = 50;

/// `c` as it may be shown on a terminal: control characters and bidi overrides as a visible
/// stand-in of one character (so columns stay put). TAB stays: it separates FOON fields.
pub fn visible(c: char) -> char {
    match c {
        '\t' => '\t',
        '\u{0}'..='\u{1f}' => char::from_u32(0x2400 + c as u32).unwrap_or('\u{fffd}'),
        '\u{7f}' => '\u{2421}',
        '\u{80}'..='\u{9f}'
        | '\u{200e}'
        | '\u{200f}'
        | '\u{202a}'..='\u{202e}'
        | '\u{2066}'..='\u{2069}' => '\u{fffd}',
        c => c,
    }
}

/// `text` with [`visible`] applied to every character (line breaks included).
pub fn escape(text: &str) -> String {
    text.chars().map(visible).collect()
}

/// [`escape`] that keeps line breaks: for whole reports and messages of several lines.
pub fn escape_text(text: &str) -> String {
    text.chars()
        .map(|c| if c == '\n' { c } else { visible(c) })
        .collect()
}

/// Whether `text` has anything [`escape`] would change.
fn needs_escape(text: &str) -> bool {
    text.chars().any(|c| visible(c) != c)
}

fn escaped(text: &str) -> std::borrow::Cow<'_, str> {
    if needs_escape(text) {
        escape(text).into()
    } else {
        text.into()
    }
}

/// The lines of one source a diagnostic points into, each cut to a window and escaped.
struct Excerpt {
    name: String,
    text: String,
    /// Start of each excerpt line in `text`.
    starts: Vec<usize>,
    /// The real 1-based number of each excerpt line.
    numbers: Vec<usize>,
}

/// The excerpts one diagnostic is rendered against, and the real location of each label.
#[derive(Default)]
struct Excerpts {
    files: Vec<Excerpt>,
    locations: FxHashMap<(usize, usize), Location>,
}

impl<'a> codespan_reporting::files::Files<'a> for Excerpts {
    type FileId = usize;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: usize) -> Result<&'a str, FilesError> {
        self.files
            .get(id)
            .map(|e| e.name.as_str())
            .ok_or(FilesError::FileMissing)
    }

    fn source(&'a self, id: usize) -> Result<&'a str, FilesError> {
        self.files
            .get(id)
            .map(|e| e.text.as_str())
            .ok_or(FilesError::FileMissing)
    }

    fn line_index(&'a self, id: usize, byte_index: usize) -> Result<usize, FilesError> {
        let e = self.files.get(id).ok_or(FilesError::FileMissing)?;
        Ok(e.starts
            .partition_point(|&s| s <= byte_index)
            .saturating_sub(1))
    }

    fn line_number(&'a self, id: usize, line_index: usize) -> Result<usize, FilesError> {
        let e = self.files.get(id).ok_or(FilesError::FileMissing)?;
        Ok(e.numbers.get(line_index).copied().unwrap_or(line_index + 1))
    }

    fn line_range(&'a self, id: usize, line_index: usize) -> Result<Range<usize>, FilesError> {
        let e = self.files.get(id).ok_or(FilesError::FileMissing)?;
        let start = *e.starts.get(line_index).ok_or(FilesError::LineTooLarge {
            given: line_index,
            max: e.starts.len().saturating_sub(1),
        })?;
        let end = e
            .starts
            .get(line_index + 1)
            .copied()
            .unwrap_or(e.text.len());
        Ok(start..end)
    }

    fn location(&'a self, id: usize, byte_index: usize) -> Result<Location, FilesError> {
        if let Some(&location) = self.locations.get(&(id, byte_index)) {
            return Ok(location);
        }
        let line_index = self.line_index(id, byte_index)?;
        Ok(Location {
            line_number: self.line_number(id, line_index)?,
            column_number: 1,
        })
    }
}

/// One label before rendering: which source, where.
struct Place {
    file: FileId,
    start: usize,
    end: usize,
}

/// Builds the excerpts of one diagnostic and gives each place its span in them.
fn excerpts(db: &SourceDb, places: &[Place]) -> (Excerpts, Vec<(usize, Range<usize>)>) {
    let mut out = Excerpts::default();
    let mut files: Vec<FileId> = places.iter().map(|p| p.file).collect();
    files.sort_unstable();
    files.dedup();
    // Per source: its lines in the excerpt, with the real byte window each shows.
    let mut windows: Vec<Vec<(usize, usize, usize, usize)>> = Vec::new(); // (line, from, to, excerpt start)
    for &file in &files {
        let source = db.get(file);
        let text = &source.text;
        let mut lines: Vec<usize> = Vec::new();
        for p in places.iter().filter(|p| p.file == file) {
            let first = source.line_index(p.start.min(text.len()));
            let last = source.line_index(p.end.max(p.start + 1).saturating_sub(1).min(text.len()));
            // codespan draws every line of a label that spans lines, so the excerpt holds
            // them all (up to a bound; past it, the gap stands in as below).
            if last - first < MULTI_LINE {
                lines.extend(first..=last);
            } else {
                lines.extend([first, last]);
            }
        }
        lines.sort_unstable();
        lines.dedup();
        // codespan shows the line between two labelled lines one apart, and `·` for a longer
        // gap: the excerpt keeps the first and stands two empty lines in for the second.
        let mut shown: Vec<Option<usize>> = Vec::with_capacity(lines.len() * 2);
        for (i, &line) in lines.iter().enumerate() {
            if i > 0 {
                match line - lines[i - 1] {
                    2 => shown.push(Some(line - 1)),
                    gap if gap > 2 => shown.extend([None, None]),
                    _ => {}
                }
            }
            shown.push(Some(line));
        }
        let mut excerpt = Excerpt {
            name: escape(&source.name),
            text: String::new(),
            starts: Vec::new(),
            numbers: Vec::new(),
        };
        let mut file_windows = Vec::new();
        for line in shown {
            let Some(line) = line else {
                // A stand-in line is never labelled; its number only has to be one codespan
                // can print (it takes the logarithm of it), so it repeats the line before.
                let previous = excerpt.numbers.last().copied().unwrap_or(1).max(1);
                excerpt.starts.push(excerpt.text.len());
                excerpt.numbers.push(previous);
                excerpt.text.push('\n');
                continue;
            };
            let range = source.line_range(line).unwrap_or(text.len()..text.len());
            let (line_start, mut line_end) = (range.start, range.end);
            while line_end > line_start && matches!(text.as_bytes()[line_end - 1], b'\n' | b'\r') {
                line_end -= 1;
            }
            // The window: around the first place on this line.
            let anchor = places
                .iter()
                .filter(|p| p.file == file)
                .map(|p| p.start.clamp(line_start, line_end))
                .find(|&s| source.line_index(s.min(text.len())) == line)
                .unwrap_or(line_start);
            // A line that fits is shown whole; a longer one around the place.
            let (from, to) = if forward_chars(text, line_start, WINDOW) >= line_end {
                (line_start, line_end)
            } else {
                let from = back_chars(text, anchor, WINDOW / 3).max(line_start);
                (from, forward_chars(text, from, WINDOW).min(line_end))
            };
            let from = text.floor_char_boundary(from);
            let to = text.ceil_char_boundary(to).min(line_end).max(from);
            excerpt.starts.push(excerpt.text.len());
            excerpt.numbers.push(line + 1);
            if from > line_start {
                excerpt.text.push('…');
            }
            let start_in_excerpt = excerpt.text.len();
            excerpt.text.push_str(&escaped(&text[from..to]));
            if to < line_end {
                excerpt.text.push('…');
            }
            excerpt.text.push('\n');
            file_windows.push((line, from, to, start_in_excerpt));
        }
        out.files.push(excerpt);
        windows.push(file_windows);
    }
    let spans = places
        .iter()
        .map(|p| {
            let id = files.binary_search(&p.file).unwrap_or(0);
            let source = db.get(p.file);
            let map = |offset: usize| -> usize {
                let offset = offset.min(source.text.len());
                let line = source.line_index(offset);
                let windows = &windows[id];
                let Some(&(_, from, to, at)) = windows.iter().find(|w| w.0 == line) else {
                    return 0;
                };
                let offset = offset.clamp(from, to);
                let offset = source.text.floor_char_boundary(offset);
                // Escaping keeps the number of characters, not bytes.
                at + escaped(&source.text[from..offset]).len()
            };
            let start = map(p.start);
            let end = map(p.end).max(start);
            let (line, column) = source.line_col(p.start);
            out.locations.insert(
                (id, start),
                Location {
                    line_number: line,
                    column_number: column,
                },
            );
            (id, start..end)
        })
        .collect();
    (out, spans)
}

/// The byte offset `n` characters before `at` (or the start).
fn back_chars(text: &str, at: usize, n: usize) -> usize {
    let at = text.floor_char_boundary(at.min(text.len()));
    text[..at]
        .char_indices()
        .rev()
        .nth(n.saturating_sub(1))
        .map_or(0, |(i, _)| i)
}

/// The byte offset `n` characters after `at` (or the end).
fn forward_chars(text: &str, at: usize, n: usize) -> usize {
    let at = text.floor_char_boundary(at.min(text.len()));
    text[at..]
        .char_indices()
        .nth(n)
        .map_or(text.len(), |(i, _)| at + i)
}

fn to_codespan(db: &SourceDb, d: &Diagnostic, fixable: bool) -> (Excerpts, cs::Diagnostic<usize>) {
    let severity = match d.severity {
        Severity::Error => cs::Severity::Error,
        Severity::Warning => cs::Severity::Warning,
        Severity::Info => cs::Severity::Note,
    };
    let mut places = vec![Place {
        file: d.file,
        start: d.span.start as usize,
        end: d.span.end as usize,
    }];
    places.extend(d.secondary.iter().map(|l| Place {
        file: l.file,
        start: l.span.start as usize,
        end: l.span.end as usize,
    }));
    let (excerpts, spans) = excerpts(db, &places);
    let mut spans = spans.into_iter();
    let mut labels = Vec::with_capacity(places.len());
    if let Some((id, range)) = spans.next() {
        labels.push(cs::Label::primary(id, range).with_message(escaped(&d.label)));
    }
    for (l, (id, range)) in d.secondary.iter().zip(spans) {
        labels.push(cs::Label::secondary(id, range).with_message(escaped(&l.message)));
    }
    let mut notes: Vec<String> = d
        .notes
        .iter()
        .map(|n| format!("note: {}", escaped(n)))
        .collect();
    if let Some(help) = &d.help {
        notes.push(format!("help: {}", escaped(help)));
    }
    // ruff's mark for a finding `--fix` corrects.
    let mark = if fixable { "[*] " } else { "" };
    let diagnostic = cs::Diagnostic::new(severity)
        .with_code(d.code())
        .with_message(format!("{mark}{}", escaped(&d.message)))
        .with_labels(labels)
        .with_notes(notes);
    (excerpts, diagnostic)
}

/// Writes diagnostics as rustc does: the code, the message, the line with the columns
/// underlined, the other places, notes and the suggested fix. Past [`SHOWN_PER_RULE`] of one
/// rule in one file, one line says how many more there are.
pub fn write_diagnostics(
    out: &mut dyn term::WriteStyle,
    db: &SourceDb,
    diagnostics: &[Diagnostic],
) -> io::Result<()> {
    write_marked_diagnostics(out, db, diagnostics, &|_| false)
}

/// [`write_diagnostics`] with `[*]` before the message of each finding `fixable` says
/// `foon lint --fix` corrects.
pub fn write_marked_diagnostics(
    out: &mut dyn term::WriteStyle,
    db: &SourceDb,
    diagnostics: &[Diagnostic],
    fixable: &dyn Fn(&Diagnostic) -> bool,
) -> io::Result<()> {
    let config = Config::default();
    let mut seen: FxHashMap<(FileId, &str), usize> = FxHashMap::default();
    let mut hidden: Vec<((FileId, &str), usize)> = Vec::new();
    let mut last_file = None;
    for d in diagnostics {
        let count = seen.entry((d.file, d.code())).or_insert(0);
        *count += 1;
        if *count > SHOWN_PER_RULE {
            continue;
        }
        // The excerpts of a file done with are handed back: a report over a thousand mapped
        // files holds one file's lines at a time ([`crate::source::SourceText::release`]).
        if let Some(done) = last_file.replace(d.file)
            && done != d.file
        {
            db.get(done).text.release_all();
        }
        let (files, diagnostic) = to_codespan(db, d, fixable(d));
        term::emit_to_write_style(out, &config, &files, &diagnostic).map_err(|e| match e {
            // Kept as it is: a closed pipe must stay recognisable to the caller.
            codespan_reporting::files::Error::Io(e) => e,
            e => io::Error::other(e.to_string()),
        })?;
    }
    for (key, count) in seen {
        if count > SHOWN_PER_RULE {
            hidden.push((key, count - SHOWN_PER_RULE));
        }
    }
    hidden.sort_unstable();
    for ((file, code), more) in hidden {
        writeln!(
            out,
            "{code}: {more} more in {} not shown (`foon lint --format json` lists every one)\n",
            escape(&db.get(file).name)
        )?;
    }
    Ok(())
}

/// The line after the summary that says where a finding's code is explained.
pub fn explain_hint(code: &str) -> String {
    format!("hint: `foon explain {code}` says what a code means and how to fix it")
}

/// The line after the summary that says how many findings `--fix` corrects, and how many more
/// `--unsafe-fixes` would; `None` when there are none.
pub fn fixable_line(fixable: Fixable, unsafe_fixes: bool) -> Option<String> {
    let command = if unsafe_fixes {
        "`foon lint --fix --unsafe-fixes`"
    } else {
        "`foon lint --fix`"
    };
    match (fixable.applicable, fixable.unsafe_only) {
        (0, 0) => None,
        (0, more) => Some(format!(
            "{} available with `foon lint --fix --unsafe-fixes` (review them: they may change what the file says)",
            super::plural::count(more, "fix", "fixes")
        )),
        (n, 0) => Some(format!("[*] {n} fixable with {command}")),
        (n, more) => Some(format!(
            "[*] {n} fixable with {command} ({more} more with `--unsafe-fixes`)"
        )),
    }
}

/// The closing line of a lint run.
pub fn summary_line(summary: &Summary) -> String {
    let plural = |n: usize, word: &str| super::plural::count(n, word, &format!("{word}s"));
    let mut line = format!(
        "{} checked: {}, {}",
        plural(summary.files, "file"),
        plural(summary.errors, "error"),
        plural(summary.warnings, "warning")
    );
    if summary.infos > 0 {
        line.push_str(&format!(", {}", plural(summary.infos, "note")));
    }
    line
}
