//! Kitchen and goal lists (`[{label, states, ingredients, container}]`) checked like text: the
//! list is written as the FOON text of one unit side (each item an `O` line with its `S` lines),
//! that text goes through the same parser and object rules as a `.txt` file, and every position
//! is mapped back to the exact characters of the JSON string it came from (escapes included).
//! So `"on [stove"` is F104, `"Mug"` F703, `empty` with `ingredients` F403, as in text.
//!
//! Only the rules about one object apply (syntax, states, relations, case): a list is no unit,
//! so unit, structure and cross-object rules do not. Two items that read as the same object
//! (label and states, as `foon plan` reads them) are F405. A value that FOON text cannot hold
//! (a line break, TAB or control character; a bracket, brace or comma in an ingredient or
//! container) is F804: no network written as text can have that object.
//!
//! Linear in the document: one position pass, one rendering pass, the text rules' own cost.

use super::ObjectRecord;
use super::positions::{Positions, locate};
use crate::diagnostic::Diagnostic;
use crate::lint::FileInput;
use crate::lint::{containment, objects, relations, style};
use crate::model::{Network, ObjectId, lower_file};
use crate::rule::Rule;
use crate::source::{FileId, Source, Span};
use crate::syntax::rules as syntax;
use rustc_hash::FxHashMap;

/// The text rules' codes that are about one object, and so apply to a list item.
const OBJECT_RULES: &[&Rule] = &[
    &syntax::F102,
    &syntax::F103,
    &syntax::F104,
    &syntax::F105,
    &syntax::F106,
    &syntax::F107,
    &syntax::F109,
    &objects::F401,
    &objects::F402,
    &objects::F403,
    &objects::F404,
    &containment::F411,
    &relations::F421,
    &relations::F422,
    &relations::F423,
    &relations::F424,
    &style::F703,
    &style::F704,
];

/// The diagnostics of a kitchen or goal list already read as `records` from `source`, whose
/// values are at `positions`.
pub fn check(
    source: &Source,
    file: FileId,
    records: &[ObjectRecord],
    positions: &Positions,
) -> Vec<Diagnostic> {
    let (_, bom) = super::without_bom(&source.text);
    let document = Span::new(bom, (bom + 1).min(source.text.len()));
    let mut writer = Writer {
        positions,
        json: &source.text,
        document,
        text: String::new(),
        starts: Vec::new(),
        ends: Vec::new(),
        lines: Vec::new(),
        file,
        unwritable: Vec::new(),
    };
    for (i, record) in records.iter().enumerate() {
        writer.item(i, record);
    }
    let items_end = writer.text.len();
    // A motion and an output make the items a unit's inputs, which the object rules read.
    writer.synthetic("M\tlist\nO\tlist\n//\n", document);
    let Writer {
        text,
        starts,
        ends,
        lines,
        mut unwritable,
        ..
    } = writer;
    let map = SpanMap {
        starts,
        ends,
        lines,
        fallback: document,
    };
    let synthetic = Source::new(source.name.clone(), text);
    let parsed = crate::syntax::parse(&synthetic, file);
    let mut network = Network::new();
    let units = lower_file(&parsed.file, &synthetic, file, &mut network);
    let mut found = parsed.diagnostics;
    let input = FileInput {
        file,
        source: &synthetic,
        syntax: &parsed.file,
        network: &network,
        units: &units,
        notation: crate::syntax::clock::Notation::of(&parsed.file),
    };
    crate::lint::objects::check(&input, &mut found);
    crate::lint::relations::check(&input, &mut found);
    crate::lint::style::check(&input, &mut found);
    crate::lint::containment::check(&input, &mut found);
    let mut out = Vec::new();
    for mut d in found {
        if !OBJECT_RULES.iter().any(|r| d.is(r)) || d.span.start as usize >= items_end {
            continue;
        }
        d.span = map.map(d.span);
        d.secondary.retain(|l| (l.span.start as usize) < items_end);
        for label in &mut d.secondary {
            label.span = map.map(label.span);
        }
        // Text fixes name text positions; a JSON fix is not written yet.
        d.fix = None;
        d.help = d.help.map(|help| as_json_help(&help));
        out.push(d);
    }
    out.append(&mut unwritable);
    duplicates(records, positions, document, file, &mut out);
    out.sort_by_key(|d| (d.span.start, d.span.end, d.code()));
    out
}

/// A text rule's help as it reads for a JSON state string, where a space separates a state's
/// name and its value: "write `from`, a TAB and `[faucet]`" is "write `from [faucet]`".
fn as_json_help(help: &str) -> String {
    help.replace("`, a TAB and `", " ")
        .replace("after a TAB", "after a space")
        .replace('⇥', " ")
}

/// F405 for each item that reads as the same object as an earlier one of the list.
fn duplicates(
    records: &[ObjectRecord],
    positions: &Positions<'_>,
    document: Span,
    file: FileId,
    out: &mut Vec<Diagnostic>,
) {
    let mut network = Network::new();
    let mut first: FxHashMap<ObjectId, usize> = FxHashMap::default();
    let label = |i: usize| {
        positions
            .first(&[&format!("{i}/label"), &format!("{i}")])
            .unwrap_or(document)
    };
    for (i, record) in records.iter().enumerate() {
        let id = super::object_from_record(record, &mut network);
        match first.get(&id) {
            None => {
                first.insert(id, i);
            }
            Some(&earlier) => out.push(
                Diagnostic::new(
                    &objects::F405,
                    file,
                    label(i),
                    format!("`{}` twice in this list", network.describe(id)),
                )
                .with_label("same label and states")
                .with_secondary(file, label(earlier), "first here")
                .with_help("delete the copy, or give the two the states that tell them apart"),
            ),
        }
    }
}

/// Where each byte of the written text came from in the JSON.
struct SpanMap {
    /// For each byte of the text: the JSON span of the character it stands for (a synthetic
    /// byte stands for the value it belongs to, or a bracket or quote).
    starts: Vec<u32>,
    ends: Vec<u32>,
    /// Each written line (without its newline) and the whole JSON value it stands for.
    lines: Vec<(Span, Span)>,
    fallback: Span,
}

impl SpanMap {
    fn map(&self, span: Span) -> Span {
        let (start, end) = (span.start as usize, span.end as usize);
        // A whole line is its whole JSON value, quotes included.
        let line = self.lines.partition_point(|(l, _)| l.end < span.start);
        if let Some((text, json)) = self.lines.get(line)
            && text.start == span.start
            && text.end <= span.end
            && self
                .lines
                .get(line + 1)
                .is_none_or(|(next, _)| next.start >= span.end)
        {
            return *json;
        }
        let Some(&from) = self.starts.get(start) else {
            return self.fallback;
        };
        if end <= start {
            return Span::new(from as usize, from as usize);
        }
        let to = self.ends.get(end - 1).copied().unwrap_or(from);
        Span::new(from as usize, to.max(from) as usize)
    }
}

/// Writes list items as FOON text, keeping where every byte came from.
struct Writer<'a> {
    positions: &'a Positions<'a>,
    json: &'a str,
    document: Span,
    text: String,
    starts: Vec<u32>,
    ends: Vec<u32>,
    lines: Vec<(Span, Span)>,
    file: FileId,
    /// F804 for the values FOON text cannot hold.
    unwritable: Vec<Diagnostic>,
}

/// Where a value goes in FOON text, for what it may hold.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    /// A label or a state: a whole field.
    Field,
    /// An ingredient or a container: inside `{…}` or `[…]`.
    Inside,
}

impl Writer<'_> {
    fn at(&self, path: &str) -> Option<Span> {
        self.positions.get(path)
    }

    /// Text that stands for the JSON span `at` as a whole.
    fn synthetic(&mut self, text: &str, at: Span) {
        self.text.push_str(text);
        for _ in 0..text.len() {
            self.starts.push(at.start);
            self.ends.push(at.end);
        }
    }

    /// Starts a line standing for the JSON value `value`.
    fn line_start(&self) -> usize {
        self.text.len()
    }

    fn line_end(&mut self, start: usize, value: Span) {
        self.lines.push((Span::new(start, self.text.len()), value));
        self.synthetic("\n", value);
    }

    /// The JSON string at `span`, decoded, trimmed of surrounding spaces (as foon reads it):
    /// each character with the raw span it was written as.
    fn string_at(&self, span: Span) -> Vec<(char, Span)> {
        let raw = self.json.get(span.range()).unwrap_or("");
        let chars = decode(raw, span.start as usize).unwrap_or_default();
        let first = chars.iter().position(|(c, _)| *c != ' ');
        let last = chars.iter().rposition(|(c, _)| *c != ' ');
        match (first, last) {
            (Some(a), Some(b)) => chars[a..=b].to_vec(),
            _ => Vec::new(),
        }
    }

    /// Writes decoded characters, a character FOON text cannot hold as a space (and F804).
    fn chars(&mut self, chars: &[(char, Span)], role: Role, what: &str, value: Span) {
        let mut reported = false;
        for &(c, at) in chars {
            let why = if c == '\n' || c == '\r' {
                Some("a line break")
            } else if c == '\t' {
                Some("a TAB")
            } else if c.is_control() {
                Some("a control character")
            } else if role == Role::Inside && matches!(c, '[' | ']' | '{' | '}') {
                Some("a bracket or brace")
            } else if role == Role::Inside && c == ',' {
                Some("a comma")
            } else {
                None
            };
            let Some(why) = why else {
                let mut buffer = [0u8; 4];
                let bytes = c.encode_utf8(&mut buffer);
                self.text.push_str(bytes);
                for _ in 0..bytes.len() {
                    self.starts.push(at.start);
                    self.ends.push(at.end);
                }
                continue;
            };
            if !reported {
                reported = true;
                let written: String = chars.iter().map(|(c, _)| *c).collect();
                self.unwritable.push(
                    Diagnostic::new(
                        &super::lower::F804,
                        self.file,
                        at,
                        format!(
                            "{what} `{}` cannot be written as FOON text",
                            written.escape_debug()
                        ),
                    )
                    .with_label(format!("{why} here"))
                    .with_secondary(self.file, value, "in this value")
                    .with_note("no network written as FOON text can hold this value, so no unit makes or uses this object")
                    .with_help("write the value without it"),
                );
            }
            self.text.push(' ');
            self.starts.push(at.start);
            self.ends.push(at.end);
        }
    }

    fn item(&mut self, i: usize, record: &ObjectRecord) {
        let record_span = self.at(&format!("{i}")).unwrap_or(self.document);
        // The label.
        let label = self.at(&format!("{i}/label")).unwrap_or(record_span);
        let start = self.line_start();
        self.synthetic("O\t", open_quote(label));
        let chars = self.string_at(label);
        self.chars(&chars, Role::Field, "label", label);
        self.line_end(start, label);
        // Each state, as written: `on [stove]` is the text line `S⇥on⇥[stove]`.
        for j in 0..record.states.len() {
            let Some(value) = self.at(&format!("{i}/states/{j}")) else {
                continue;
            };
            let chars = self.string_at(value);
            let start = self.line_start();
            self.synthetic("S\t", open_quote(value));
            // The space before the first bracket or brace separates the name and its value.
            let split = chars
                .windows(2)
                .position(|w| w[0].0 == ' ' && matches!(w[1].0, '[' | '{'));
            match split {
                Some(k) => {
                    self.chars(&chars[..k], Role::Field, "state", value);
                    self.synthetic("\t", chars[k].1);
                    self.chars(&chars[k + 1..], Role::Field, "state", value);
                }
                None => self.chars(&chars, Role::Field, "state", value),
            }
            self.line_end(start, value);
        }
        // The ingredients: `contains {a,b}`.
        if !record.ingredients.is_empty()
            && let Some(list) = self.at(&format!("{i}/ingredients"))
        {
            let start = self.line_start();
            self.synthetic("S\tcontains\t", open_quote(list));
            self.synthetic("{", open_quote(list));
            let mut previous: Option<Span> = None;
            for j in 0..record.ingredients.len() {
                let Some(item) = self.at(&format!("{i}/ingredients/{j}")) else {
                    continue;
                };
                if let Some(previous) = previous {
                    self.synthetic(",", Span::new(previous.end as usize, item.start as usize));
                }
                let chars = self.string_at(item);
                self.chars(&chars, Role::Inside, "ingredient", item);
                previous = Some(item);
            }
            self.synthetic("}", close_quote(list));
            self.line_end(start, list);
        }
        // The container: `in [cup]`.
        if record.container.is_some()
            && let Some(container) = self.at(&format!("{i}/container"))
        {
            let start = self.line_start();
            self.synthetic("S\tin\t[", open_quote(container));
            let chars = self.string_at(container);
            self.chars(&chars, Role::Inside, "container", container);
            self.synthetic("]", close_quote(container));
            self.line_end(start, container);
        }
    }
}

/// The first character of a JSON value (a string's opening quote).
fn open_quote(value: Span) -> Span {
    Span::new(
        value.start as usize,
        (value.start + 1).min(value.end) as usize,
    )
}

/// The last character of a JSON value (a string's closing quote).
fn close_quote(value: Span) -> Span {
    Span::new(
        value.end.saturating_sub(1).max(value.start) as usize,
        value.end as usize,
    )
}

/// A JSON string literal (with its quotes, at byte `base` of its file) decoded, each character
/// with the bytes it was written as: `\n` is two bytes, `\u00e9` six, a surrogate pair twelve.
/// `None` if it is not a well-formed literal (serde has already read it, so not expected).
pub fn decode(raw: &str, base: usize) -> Option<Vec<(char, Span)>> {
    let inner = raw.strip_prefix('"')?.strip_suffix('"')?;
    let base = base + 1;
    let bytes = inner.as_bytes();
    let mut out = Vec::with_capacity(inner.len());
    let mut i = 0;
    let hex = |at: usize| -> Option<u32> { u32::from_str_radix(inner.get(at..at + 4)?, 16).ok() };
    while i < bytes.len() {
        if bytes[i] != b'\\' {
            let c = inner[i..].chars().next()?;
            out.push((c, Span::new(base + i, base + i + c.len_utf8())));
            i += c.len_utf8();
            continue;
        }
        let escape = *bytes.get(i + 1)?;
        let (c, len) = match escape {
            b'"' => ('"', 2),
            b'\\' => ('\\', 2),
            b'/' => ('/', 2),
            b'b' => ('\u{8}', 2),
            b'f' => ('\u{c}', 2),
            b'n' => ('\n', 2),
            b'r' => ('\r', 2),
            b't' => ('\t', 2),
            b'u' => {
                let high = hex(i + 2)?;
                if (0xD800..0xDC00).contains(&high)
                    && inner.get(i + 6..i + 8) == Some("\\u")
                    && let Some(low) = hex(i + 8)
                    && (0xDC00..0xE000).contains(&low)
                {
                    let code = 0x10000 + ((high - 0xD800) << 10) + (low - 0xDC00);
                    (char::from_u32(code)?, 12)
                } else {
                    (char::from_u32(high).unwrap_or('\u{fffd}'), 6)
                }
            }
            _ => return None,
        };
        out.push((c, Span::new(base + i, base + i + len)));
        i += len;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decoding_keeps_each_character_s_bytes() {
        let raw = r#""a\n\u00e9\ud83c\udf75é\"""#;
        let chars = decode(raw, 10).expect("a literal");
        let text: String = chars.iter().map(|(c, _)| *c).collect();
        assert_eq!(text, serde_json::from_str::<String>(raw).unwrap());
        let spans: Vec<(usize, usize)> = chars
            .iter()
            .map(|(_, s)| (s.start as usize - 10, s.end as usize - 10))
            .collect();
        assert_eq!(
            spans,
            [(1, 2), (2, 4), (4, 10), (10, 22), (22, 24), (24, 26)]
        );
    }

    #[test]
    fn broken_literals_decode_to_none() {
        for raw in ["", "\"", "abc", r#""\x""#, r#""\u12""#] {
            assert_eq!(decode(raw, 0), None, "{raw}");
        }
    }
}

/// A kitchen or goal file as `foon plan` reads it.
#[derive(Debug)]
pub enum ObjectList {
    /// The items, and what the object rules found in them: errors stop a plan, warnings are
    /// shown and planning goes on.
    Read {
        records: Vec<ObjectRecord>,
        diagnostics: Vec<Diagnostic>,
    },
    /// A subgraph, not a list of objects.
    Subgraph,
    /// Not readable as JSON of a shape foon knows.
    Unreadable(Diagnostic),
}

/// Reads and checks a kitchen or goal list, as `foon lint` checks it.
pub fn read_list(source: &Source, file: FileId) -> ObjectList {
    let mut scratch = Network::new();
    match super::read(source, file, &mut scratch) {
        Ok(super::JsonContent::Objects(records)) => {
            let mut diagnostics = super::lower::invalid_utf8(source, file);
            let (body, bom) = super::without_bom(&source.text);
            diagnostics.extend(check(source, file, &records, &locate(body, bom)));
            ObjectList::Read {
                records,
                diagnostics,
            }
        }
        Ok(super::JsonContent::Units(_)) => ObjectList::Subgraph,
        Err(d) => ObjectList::Unreadable(d),
    }
}
