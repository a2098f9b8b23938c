//! Field splitting: a line's content to its fields. The fast path splits a plain line at its
//! TABs; every other line is lexed into tokens and split by [`split_fields`], which also reads
//! the space-separated dialect.

use super::{Parser, Tokens};
use crate::source::{Source, Span};
use crate::syntax::ast::*;
use crate::syntax::lexer::LineToken;
use crate::syntax::rules::F702;

impl Parser<'_> {
    /// The fields of a line in the plain form nearly every line has: fields separated by single
    /// TABs, none with spaces at either end, no `\r` or control character, not a comment. For
    /// it, splitting at the TABs gives what the token-level [`split_fields`] gives, at a
    /// fraction of the cost. `None` for any other line. `tabs` are the line's TABs (offsets in
    /// the text) and `only_tabs` says that its content holds no other mark (`\r`, control
    /// character, see [`super::marks`]): the file reader finds both for all lines in one scan,
    /// so the line's other bytes are never looked at.
    pub(super) fn plain_fields(
        &mut self,
        content: Span,
        tabs: &[usize],
        only_tabs: bool,
    ) -> Option<FieldRange> {
        if !self.fast || !only_tabs {
            return None;
        }
        let text = self.source.text.as_bytes();
        let bytes = &text[content.range()];
        if matches!(bytes.first(), None | Some(b'\t' | b' ' | b'#')) || bytes.last() == Some(&b' ')
        {
            return None;
        }
        // Without a TAB, spaces may separate fields: that is the token-level path's to decide.
        if tabs.is_empty() && memchr::memchr(b' ', bytes).is_some() {
            return None;
        }
        // Written straight into the file's field list, and taken back if the line is not plain.
        let start = self.fields.len();
        let end = content.end as usize;
        let mut field_start = content.start as usize;
        for &tab in tabs {
            // A space beside a TAB is the token-level path's. (The line does not start with a
            // TAB, so one is always before it.)
            if text[tab - 1] == b' ' || (tab + 1 < end && text[tab + 1] == b' ') {
                self.fields.truncate(start);
                return None;
            }
            let raw = Span::new(field_start, tab);
            self.fields.push(Field { span: raw, raw });
            field_start = tab + 1;
        }
        let raw = Span::new(field_start, end);
        self.fields.push(Field { span: raw, raw });
        Some(FieldRange {
            start: start as u32,
            end: self.fields.len() as u32,
        })
    }

    pub(super) fn line(&mut self, span: Span, newline: Span, tokens: &Tokens) -> Line {
        self.check_control_characters(tokens);
        let first_text = tokens
            .iter()
            .find(|(t, _)| !matches!(t, LineToken::Spaces | LineToken::Tab));
        let Some(&(_, first)) = first_text else {
            return Line {
                span,
                newline,
                separator: Separator::Tabs,
                fields: self.push_fields(&[]),
                kind: LineKind::Blank,
            };
        };
        if self.text(first).starts_with('#') {
            let content = Span::new(first.start as usize, trimmed_end(tokens, span));
            let kind = self.comment(content);
            self.keyed_comments |= matches!(kind, LineKind::Comment { key: Some(_), .. });
            return Line {
                span,
                newline,
                separator: Separator::Tabs,
                fields: self.push_fields(&[Field {
                    span: content,
                    raw: span,
                }]),
                kind,
            };
        }
        let (fields, separator) = split_fields(self.source, span, tokens);
        if separator == Separator::Spaces {
            self.report(&F702, span, "fields separated by spaces instead of tabs")
                .set_label("no tab on this line")
                .add_note("FOON separates fields with one TAB; runs of spaces are read as separators here")
                .set_help("replace each run of spaces between fields with a single TAB (`foon fmt --write` does)");
        }
        let fields = self.push_fields(&fields);
        self.fields_line(span, newline, separator, fields)
    }

    /// A line of fields (not blank, not a comment), its fields already at the end of
    /// `self.fields`: the kind is read from them there (the list is lent out, as `kind` does
    /// not touch it).
    pub(super) fn fields_line(
        &mut self,
        span: Span,
        newline: Span,
        separator: Separator,
        fields: FieldRange,
    ) -> Line {
        let all = std::mem::take(&mut self.fields);
        let kind = self.kind(&all[fields.start as usize..fields.end as usize]);
        self.fields = all;
        let tag = match &kind {
            LineKind::Object(o) => Some((0, o.tag)),
            LineKind::State(s) => Some((1, s.tag)),
            LineKind::Motion(m) => Some((2, self.motions[m.0 as usize].tag)),
            _ => None,
        };
        if let Some((kind, Tag { number: None, .. })) = tag {
            let (count, first) = &mut self.untagged[kind];
            if *count == 0 {
                *first = span;
            }
            *count += 1;
        }
        Line {
            span,
            newline,
            separator,
            fields,
            kind,
        }
    }
}

fn trimmed_end(tokens: &Tokens, line: Span) -> usize {
    tokens
        .iter()
        .rev()
        .find(|(t, _)| *t != LineToken::Spaces)
        .map_or(line.end as usize, |(_, s)| s.end as usize)
}

/// Splits a line's tokens into fields: at TABs, or (on a line with no TAB) at runs of two or
/// more spaces and at the space after a tag.
fn split_fields(source: &Source, line: Span, tokens: &Tokens) -> (Fields, Separator) {
    let has_tab = tokens.iter().any(|(t, _)| *t == LineToken::Tab);
    // `O carrot 0` (single spaces, no TAB): the tag is a field of its own.
    if !has_tab
        && let Some(&(LineToken::Text, first)) =
            tokens.iter().find(|(t, _)| *t != LineToken::Spaces)
    {
        let text = source.slice(first);
        if let Some(space) = text.find(' ').filter(|&i| is_tag(&text[..i])) {
            let mut split: Tokens = Vec::with_capacity(tokens.len() + 2);
            for &(token, span) in tokens {
                if span == first {
                    split.push((LineToken::Text, first.sub(0, space)));
                    split.push((LineToken::Spaces, first.sub(space, space + 1)));
                    split.push((LineToken::Text, first.sub(space + 1, text.len())));
                } else {
                    split.push((token, span));
                }
            }
            return split_fields(source, line, &split);
        }
    }
    let mut fields = Fields::new();
    let mut raw_start = line.start as usize;
    let mut text_span: Option<Span> = None;
    let mut used_spaces = false;
    let push = |fields: &mut Fields, raw_start: usize, raw_end: usize, text_span: Option<Span>| {
        let span = text_span.unwrap_or(Span::new(raw_start, raw_start));
        fields.push(Field {
            span,
            raw: Span::new(raw_start, raw_end),
        });
    };
    for (index, &(token, span)) in tokens.iter().enumerate() {
        let is_separator = match token {
            LineToken::Tab => true,
            LineToken::Spaces if !has_tab => {
                let between_text = text_span.is_some() && index + 1 < tokens.len();
                let after_tag =
                    fields.is_empty() && text_span.is_some_and(|s| is_tag(source.slice(s)));
                between_text && (span.len() >= 2 || after_tag)
            }
            _ => false,
        };
        if is_separator {
            if token == LineToken::Spaces {
                used_spaces = true;
            }
            push(&mut fields, raw_start, span.start as usize, text_span);
            raw_start = span.end as usize;
            text_span = None;
        } else if token != LineToken::Spaces {
            text_span = Some(text_span.map_or(span, |s| s.cover(span)));
        }
    }
    push(&mut fields, raw_start, line.end as usize, text_span);
    (
        fields,
        if used_spaces {
            Separator::Spaces
        } else {
            Separator::Tabs
        },
    )
}

pub(super) fn is_tag(text: &str) -> bool {
    let mut chars = text.chars();
    matches!(chars.next(), Some('O' | 'S' | 'M')) && chars.all(|c| c.is_ascii_digit())
}
