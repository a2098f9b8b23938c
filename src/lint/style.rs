//! Style rules: whitespace, case, and spacing in ingredient lists.

use super::FileInput;
use crate::diagnostic::{Diagnostic, Edit, Fix};
use crate::rule::declare_rule;
use crate::source::Span;
use crate::syntax::ast::{Line, LineKind, Separator, StateValue};

/// Checks the lines of a part; returns its upper-case labels for the join over the file's
/// parts: each label's text, its F703 (an index into the part's findings) and how many further
/// uses the part has.
pub fn check(input: &FileInput, out: &mut Vec<Diagnostic>) -> Vec<(Box<str>, usize, usize)> {
    let mut upper_case = UpperCaseLabels::default();
    let fields_may_have_spaces = fields_may_have_spaces(input);
    for line in &input.syntax.lines {
        check_whitespace(input, line, fields_may_have_spaces, out);
        check_case(input, line, &mut upper_case, out);
        if let LineKind::State(state) = &line.kind
            && let Some(StateValue::Ingredients { span, .. }) = &state.value
        {
            let text = input.text(*span);
            if let Some(at) = space_by_comma(text) {
                let tight = text.split(',').map(str::trim).collect::<Vec<_>>().join(",");
                out.push(
                    input
                        .diagnostic(
                            &F704,
                            span.sub(at, at + 2),
                            "space next to a comma in an ingredient list",
                        )
                        .with_label("here")
                        .with_help(format!("write `{tight}` (`foon fmt --write` does)"))
                        .with_fix(Fix::safe(
                            "delete the spaces next to the commas",
                            vec![Edit::replace(*span, tight)],
                        )),
                );
            }
        }
    }
    let mut labels: Vec<(Box<str>, usize, usize)> = upper_case
        .seen
        .into_iter()
        .map(|(text, (index, later))| (text.into(), index, later))
        .collect();
    labels.sort_unstable_by_key(|&(_, index, _)| index);
    labels
}

/// Where the first `, ` of an ingredient list is, else its first ` ,`: found from its commas
/// (a list has few; its labels may have many spaces).
fn space_by_comma(text: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut commas = memchr::memchr_iter(b',', bytes);
    let mut before = None;
    for i in commas.by_ref() {
        if bytes.get(i + 1) == Some(&b' ') {
            return Some(i);
        }
        if before.is_none() && i > 0 && bytes[i - 1] == b' ' {
            before = Some(i - 1);
        }
    }
    before
}

/// Whether some field of the lines may be empty between two TABs or have spaces at an end:
/// only where the text has two TABs in a row, a space beside a TAB, a line that starts with a
/// space or a `\r` (the rest of a line's spaces are inside its fields, or trailing). Nearly
/// every part has none of them, and then no line's fields need to be looked at.
fn fields_may_have_spaces(input: &FileInput) -> bool {
    let lines = &input.syntax.lines;
    let (Some(first), Some(last)) = (lines.first(), lines.last()) else {
        return false;
    };
    let bytes = input.source.text.as_bytes();
    let text = bytes
        .get(first.span.start as usize..last.span.end as usize)
        .unwrap_or(bytes);
    text.first() == Some(&b' ')
        || memchr::memchr(b'\r', text).is_some()
        || ["\t\t", "\t ", " \t", "\n "]
            .iter()
            .any(|pair| memchr::memmem::find(text, pair.as_bytes()).is_some())
}

fn check_whitespace(
    input: &FileInput,
    line: &Line,
    fields_may_have_spaces: bool,
    out: &mut Vec<Diagnostic>,
) {
    let bytes = input
        .source
        .text
        .as_bytes()
        .get(line.span.range())
        .unwrap_or(&[]);
    // Spaces and TABs are ASCII: trimmed byte by byte, only when the last byte is one.
    let trailing = bytes
        .iter()
        .rev()
        .take_while(|&&b| b == b' ' || b == b'\t')
        .count();
    if trailing > 0 {
        let trimmed_len = bytes.len() - trailing;
        let span = line.span.sub(trimmed_len, bytes.len());
        let what = if trimmed_len == 0 {
            "whitespace-only line"
        } else {
            "trailing whitespace"
        };
        out.push(
            input
                .diagnostic(&F701, span, what)
                .with_label("here")
                .with_help("delete it (`foon fmt --write` does)")
                .with_fix(Fix::safe(
                    "delete the trailing whitespace",
                    vec![Edit::replace(span, "")],
                )),
        );
        return;
    }
    if !fields_may_have_spaces
        || line.separator == Separator::Spaces
        || matches!(line.kind, LineKind::Comment { .. } | LineKind::Blank)
    {
        return;
    }
    for field in input.syntax.fields_of(line) {
        if field.span.is_empty() && field.raw.is_empty() && field.raw.start > line.span.start {
            let at = Span::new(field.raw.start as usize - 1, field.raw.start as usize + 1);
            out.push(
                input
                    .diagnostic(&F701, at, "two TABs in a row")
                    .with_label("empty field")
                    .with_help("delete one TAB (`foon fmt --write` does)")
                    .with_fix(Fix::safe(
                        "delete one TAB",
                        vec![Edit::replace(at.sub(0, 1), "")],
                    )),
            );
            return;
        }
        if field.span != field.raw && !field.span.is_empty() {
            let span = if field.raw.start < field.span.start {
                Span::new(field.raw.start as usize, field.span.start as usize)
            } else {
                Span::new(field.span.end as usize, field.raw.end as usize)
            };
            out.push(
                input
                    .diagnostic(&F701, span, "spaces around a field")
                    .with_label("here")
                    .with_help("delete them (`foon fmt --write` does)")
                    .with_fix(Fix::safe(
                        "delete the spaces around the field",
                        vec![Edit::replace(span, "")],
                    )),
            );
            return;
        }
    }
}

/// Whether `bytes` has an ASCII upper-case letter or a non-ASCII byte: eight bytes at a time
/// (`A`..=`Z` found by two carry-free additions per byte, as no byte is 0x80 or more by then).
fn has_upper_or_non_ascii(bytes: &[u8]) -> bool {
    const ONES: u64 = 0x0101_0101_0101_0101;
    const HIGH: u64 = 0x8080_8080_8080_8080;
    let mut chunks = bytes.chunks_exact(8);
    for chunk in &mut chunks {
        let word = u64::from_le_bytes(chunk.try_into().expect("eight bytes"));
        if word & HIGH != 0 {
            return true;
        }
        // The high bit of each byte: set by the first sum from `A` on, by the second past `Z`.
        let from_a = word.wrapping_add(ONES * u64::from(0x80 - b'A'));
        let past_z = word.wrapping_add(ONES * u64::from(0x80 - b'Z' - 1));
        if from_a & !past_z & HIGH != 0 {
            return true;
        }
    }
    chunks
        .remainder()
        .iter()
        .any(|&b| b.is_ascii_uppercase() || !b.is_ascii())
}

/// How many further uses of one upper-case label F703 shows as secondary labels.
pub const F703_PLACES: usize = 8;

/// The note F703 gets when its label has `later` further uses, more than [`F703_PLACES`].
pub fn more_uses_note(later: usize) -> String {
    format!("and {} more uses in this file", later - F703_PLACES)
}

/// The upper-case labels of one file already reported: F703 is one finding per label and
/// file, at its first use, with the later uses as secondary labels.
#[derive(Default)]
struct UpperCaseLabels<'a> {
    /// Label text -> (index of its finding in `out`, uses after the first).
    seen: rustc_hash::FxHashMap<&'a str, (usize, usize)>,
}

fn check_case<'a>(
    input: &'a FileInput,
    line: &Line,
    upper_case: &mut UpperCaseLabels<'a>,
    out: &mut Vec<Diagnostic>,
) {
    // The labels of the line in order, without collecting them (this runs on every line).
    let (first, value): (Option<Span>, &[Span]) = match &line.kind {
        LineKind::Object(o) => (o.label, &[]),
        LineKind::Motion(m) => (input.syntax.motion(*m).label, &[]),
        LineKind::State(s) => match &s.value {
            Some(StateValue::Object { inner, .. }) => (s.name, std::slice::from_ref(inner)),
            Some(StateValue::Ingredients { items, .. }) => (s.name, input.syntax.spans(*items)),
            _ => (s.name, &[]),
        },
        _ => return,
    };
    // Nearly every line has no upper-case or non-ASCII byte from its first label on: one
    // branch-free pass over those bytes spares looking at each label.
    let Some(from) = first.or(value.first().copied()) else {
        return;
    };
    let rest = input
        .source
        .text
        .as_bytes()
        .get(from.start as usize..line.span.end as usize)
        .unwrap_or(&[]);
    if !has_upper_or_non_ascii(rest) {
        return;
    }
    let upper = |span: &Span| {
        let text = input.text(*span);
        // One pass over the bytes: ASCII text (nearly all) needs no decoding; from the first
        // byte of another character on, the characters are decoded.
        let bytes = text.as_bytes();
        match bytes
            .iter()
            .position(|&b| b.is_ascii_uppercase() || !b.is_ascii())
        {
            None => false,
            Some(i) if bytes[i].is_ascii() => true,
            Some(i) => text[i..].chars().any(char::is_uppercase),
        }
    };
    if let Some(span) = first.iter().chain(value).find(|s| upper(s)) {
        let text = input.text(*span);
        if let Some((index, later)) = upper_case.seen.get_mut(text) {
            *later += 1;
            let finding = &mut out[*index];
            if let Some(fix) = &mut finding.fix {
                fix.edits.push(Edit::replace(*span, text.to_lowercase()));
            }
            // The count of the rest is a note added when the whole file is read.
            if *later <= F703_PLACES {
                finding.secondary.push(crate::diagnostic::Label {
                    file: input.file,
                    span: *span,
                    message: "also here".to_string(),
                });
            }
            return;
        }
        upper_case.seen.insert(text, (out.len(), 0));
        out.push(
            input
                .diagnostic(&F703, *span, format!("upper-case letters in `{text}`"))
                .with_label("labels are compared exactly")
                .with_help(format!("write `{}`", text.to_lowercase()))
                .with_fix(Fix::unsafe_edit(
                    format!("write `{}` at every use in this file", text.to_lowercase()),
                    vec![Edit::replace(*span, text.to_lowercase())],
                )),
        );
    }
}

// The rules reported here.

declare_rule! {
    F701 {
        name: "trailing-whitespace",
        family: Style,
        severity: Warning,
        fix: Safe,
        summary: "Spaces or TABs at the end of a line or around a field.",
        explanation: "Invisible whitespace makes labels differ for readers that do not trim, and an empty trailing field for readers that split at TABs.",
        bad: "S\toff\t\n",
        good: "S\toff\n",
    }
}

declare_rule! {
    F703 {
        name: "uppercase-label",
        family: Style,
        severity: Warning,
        fix: Unsafe,
        summary: "A label has upper-case letters.",
        explanation: "Labels are compared exactly, so `Egg` and `egg` are two objects. FOON labels are lower-case. Reported once per label and file, at its first use, with the later uses as secondary labels.",
        bad: "O\tEgg\t1\n",
        good: "O\tegg\t1\n",
    }
}

declare_rule! {
    F704 {
        name: "space-after-comma",
        family: Style,
        severity: Warning,
        fix: Safe,
        summary: "An ingredient list has spaces around a comma.",
        explanation: "Ingredient names are trimmed when read, but readers that split at commas keep the space and see ` milk` as another ingredient.",
        bad: "S\tcontains\t{egg, milk}\n",
        good: "S\tcontains\t{egg,milk}\n",
    }
}

#[cfg(test)]
mod tests {
    use super::space_by_comma;

    /// The word-at-a-time test against the byte test, for every byte at every position of
    /// slices up to 24 bytes.
    #[test]
    fn upper_case_scan_agrees_with_the_byte_test() {
        for len in 0..24 {
            for at in 0..len {
                for b in 0..=255u8 {
                    let mut bytes = vec![b'a'; len];
                    bytes[at] = b;
                    let want = bytes
                        .iter()
                        .any(|&b| b.is_ascii_uppercase() || !b.is_ascii());
                    assert_eq!(super::has_upper_or_non_ascii(&bytes), want, "{bytes:?}");
                }
            }
        }
    }

    /// The F701 findings of one line in a unit, and of the same line in a file whose other
    /// lines give the part-wide test every reason to look (a space beside a TAB elsewhere).
    fn whitespace_findings(line: &str) -> (Vec<crate::Span>, Vec<crate::Span>) {
        let f701 = |text: String| {
            let source = crate::Source::new("t.txt", text);
            let mut network = crate::model::Network::new();
            let (found, _) = crate::lint::lint_text(&source, crate::FileId(0), &mut network);
            found
                .into_iter()
                .filter(|d| d.code() == "F701")
                .map(|d| d.span)
                .collect::<Vec<_>>()
        };
        let unit = format!("{line}\nS\tfull\nM\tpour\nO\tcup\t0\nS\tempty\n//\n");
        let alone = f701(unit.clone());
        // The same spans, moved by the line before them.
        let extra = "# a \tcomment\n";
        let with = f701(format!("{extra}{unit}"))
            .into_iter()
            .filter(|s| s.start as usize >= extra.len())
            .map(|s| crate::Span::new(s.start as usize - extra.len(), s.end as usize - extra.len()))
            .collect();
        (alone, with)
    }

    #[test]
    fn the_part_wide_test_misses_no_field_with_spaces() {
        for line in [
            "O\t cup\t1",
            "O\tcup \t1",
            "O\tcup\t\t1",
            " O\tcup\t1",
            "O\tcup\t1 ",
            "O\tcup\t1\t",
            "\tO\tcup\t1",
            "O\tcup\t1\r",
            "O\tcup white\t1",
            "O\tcup\t1",
        ] {
            let (alone, with) = whitespace_findings(line);
            assert_eq!(alone, with, "{line:?}");
            let spaced = line.contains("\t ")
                || line.contains(" \t")
                || line.contains("\t\t")
                || line.starts_with(' ')
                || line.ends_with([' ', '\t']);
            assert_eq!(!alone.is_empty(), spaced, "{line:?}: {alone:?}");
        }
    }

    #[test]
    fn space_by_comma_is_the_first_comma_space_else_the_first_space_comma() {
        let lists = [
            "",
            "a",
            "a,b",
            "a, b",
            "a ,b",
            "a ,b, c",
            "egg c1,milk c1",
            "x , y",
            ", a",
            "a ,",
            " ,",
            ",",
            "a b,c d ,e, f",
            "é ,é",
        ];
        for text in lists {
            let expected = text.find(", ").or_else(|| text.find(" ,"));
            assert_eq!(space_by_comma(text), expected, "{text:?}");
        }
    }
}
