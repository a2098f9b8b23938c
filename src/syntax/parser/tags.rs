//! Tag dispatch: a line's first field says what the line is (`O`, `S`, `M`, `//`, `#`), and the
//! line's fields are read by the reader of that kind (see [`super::lines`]).

use super::fields::is_tag;
use super::{Parser, truncate};
use crate::diagnostic::{Edit, Fix};
use crate::source::Span;
use crate::syntax::ast::*;
use crate::syntax::rules::{F101, F103};

impl Parser<'_> {
    pub(super) fn comment(&self, span: Span) -> LineKind {
        let text = self.text(span);
        let body = text[1..].trim_start();
        let body_start = span.start as usize + (text.len() - body.len());
        if let Some(colon) = body.find(':') {
            let key = &body[..colon];
            if !key.is_empty()
                && key
                    .chars()
                    .all(|c| c.is_alphanumeric() || c == ' ' || c == '_' || c == '-')
            {
                let value_text = &body[colon + 1..];
                let value_start =
                    body_start + colon + 1 + (value_text.len() - value_text.trim_start().len());
                return LineKind::Comment {
                    key: Some(Span::new(body_start, body_start + colon)),
                    value: Span::new(value_start, span.end as usize),
                };
            }
        }
        LineKind::Comment {
            key: None,
            value: Span::new(body_start, span.end as usize),
        }
    }

    pub(super) fn kind(&mut self, fields: &[Field]) -> LineKind {
        if self.fast
            && let Some(kind) = self.plain_kind(fields)
        {
            return kind;
        }
        let tag_span = fields[0].span;
        let tag_text = self.text(tag_span);
        if tag_span.is_empty() {
            self.leading_tab(fields);
            return LineKind::Unknown;
        }
        let fields = &fields[..self.before_trailing_comment(fields, tag_text == "//")];
        if tag_text == "//" {
            for field in &fields[1..] {
                if !field.span.is_empty() {
                    self.report(&F103, field.span, "unexpected text after `//`")
                        .set_label("a separator line holds only `//`")
                        .set_help("move this to a `#` comment line");
                }
            }
            return LineKind::Separator;
        }
        if let Some(rest) = tag_text.strip_prefix("//") {
            let at = tag_span.sub(2, 2 + rest.len());
            self.report(&F103, at, "unexpected text after `//`")
                .set_label("a separator line holds only `//`")
                .set_help("put `//` on a line of its own");
            return LineKind::Separator;
        }
        let mut chars = tag_text.chars();
        let letter = chars.next().unwrap_or(' ');
        let digits = chars.as_str();
        let tag_like = digits.bytes().all(|b| b.is_ascii_digit());
        if !(tag_like && matches!(letter, 'O' | 'S' | 'M')) {
            let diagnostic = self
                .report(
                    &F101,
                    tag_span,
                    format!("unknown line tag `{}`", truncate(tag_text, 40)),
                )
                .set_label("expected `O`, `S`, `M`, `//` or `#`");
            let fixed = match letter {
                'o' | 's' | 'm' if tag_like => Some(letter.to_ascii_uppercase()),
                '0' if tag_like => Some('O'),
                _ => None,
            };
            if let Some(fixed) = fixed {
                diagnostic.help = Some(if letter == '0' {
                    format!("did you mean `{fixed}{digits}`? (the letter O, not the digit zero)")
                } else {
                    format!("tags are upper-case: `{fixed}{digits}`")
                });
                diagnostic.fix = Some(Fix::safe(
                    format!("write `{fixed}{digits}`"),
                    vec![Edit::replace(tag_span.sub(0, 1), fixed.to_string())],
                ));
            } else {
                diagnostic.notes.push("each line is an object (`O`), a state (`S`), a motion (`M`), a separator (`//`) or a comment (`#`)".into());
            }
            return LineKind::Unknown;
        }
        let number = if digits.is_empty() {
            None
        } else {
            let span = tag_span.sub(1, tag_text.len());
            match digits.parse::<u32>() {
                Ok(n) => {
                    self.numbered = true;
                    Some((n, span))
                }
                Err(_) => {
                    self.report(&F103, span, "identifier is too large")
                        .set_label("does not fit in 32 bits");
                    None
                }
            }
        };
        let tag = Tag {
            span: tag_span,
            number,
        };
        match letter {
            'O' => LineKind::Object(self.object(tag, fields)),
            'S' => LineKind::State(self.state(tag, fields)),
            _ => {
                let motion = self.motion(tag, fields);
                self.motions.push(motion);
                LineKind::Motion(MotionId(self.motions.len() as u32 - 1))
            }
        }
    }

    /// The object and state lines nearly every line is, read without the checks that cannot
    /// fire on them: `O⇥label⇥0|1`, `S⇥name` (no ` [` or ` {` in the name, which would be a
    /// value after a space) and `S⇥name⇥value` (a value not starting with `#`), untagged, no
    /// field empty. The result is what the general readers give; `None` for any other line.
    fn plain_kind(&mut self, fields: &[Field]) -> Option<LineKind> {
        let tag = fields[0].span;
        let label = fields.get(1)?.span;
        if tag.len() != 1 || label.is_empty() {
            return None;
        }
        let tag_text = self.text(tag);
        let tag = Tag {
            span: tag,
            number: None,
        };
        match (tag_text, fields.len()) {
            ("O", 3) => {
                let flag = fields[2].span;
                if !matches!(self.text(flag), "0" | "1") {
                    return None;
                }
                Some(LineKind::Object(ObjectLine {
                    tag,
                    label: Some(label),
                    flag: Some(flag),
                    category: None,
                    goal: None,
                    extra: self.push_spans(&[]),
                }))
            }
            ("S", 2) => {
                // Bytes, not `str::contains`: a substring searcher is built for every call.
                let name = self.text(label).as_bytes();
                if name
                    .windows(2)
                    .any(|w| w[0] == b' ' && matches!(w[1], b'[' | b'{'))
                {
                    return None;
                }
                Some(LineKind::State(StateLine {
                    tag,
                    name: Some(label),
                    value: None,
                    extra: self.push_spans(&[]),
                }))
            }
            ("S", 3) => {
                let value = fields[2].span;
                if value.is_empty() || self.text(value).starts_with('#') {
                    return None;
                }
                // The value's items (if any) come before the (empty) list of extra fields, as
                // the general reader adds them.
                let value = self.state_value(value);
                Some(LineKind::State(StateLine {
                    tag,
                    name: Some(label),
                    value: Some(value),
                    extra: self.push_spans(&[]),
                }))
            }
            _ => None,
        }
    }

    /// A line whose first field is empty: it starts with a TAB (after any spaces).
    fn leading_tab(&mut self, fields: &[Field]) {
        let start = fields[0].raw;
        // The indentation up to and with the first TAB (which ends the empty field).
        let at = Span::new(start.start as usize, start.end as usize + 1);
        let tag = fields
            .iter()
            .map(|f| f.span)
            .find(|f| !f.is_empty())
            .filter(|&f| is_tag(self.text(f)) || self.text(f) == "//");
        let d = self
            .report(&F101, at, "line starts with a TAB")
            .set_label("expected `O`, `S`, `M`, `//` or `#` here, not a TAB");
        if let Some(tag) = tag {
            let indent = Span::new(start.start as usize, tag.start as usize);
            let written = truncate(self.source.slice(tag), 40);
            let d = self.diagnostics.last_mut().expect("just pushed");
            d.help = Some(format!("delete the TAB before `{written}`"));
            d.fix = Some(Fix::safe(
                "delete the indentation",
                vec![Edit::replace(indent, "")],
            ));
        } else {
            d.notes.push("each line is an object (`O`), a state (`S`), a motion (`M`), a separator (`//`) or a comment (`#`)".into());
        }
    }

    /// How many of `fields` come before a `#` comment written after the fields
    /// (`O⇥egg⇥0⇥# cracked`), which is reported; all of them when there is none. A comment is
    /// looked for after the label (after the tag on a `//` line).
    fn before_trailing_comment(&mut self, fields: &[Field], separator: bool) -> usize {
        let first = if separator { 1 } else { 2 };
        let Some(index) =
            (first..fields.len()).find(|&i| self.text(fields[i].span).starts_with('#'))
        else {
            return fields.len();
        };
        let last = fields[fields.len() - 1];
        let comment = Span::new(
            fields[index].span.start as usize,
            fields[index..]
                .iter()
                .rev()
                .find(|f| !f.span.is_empty())
                .map_or(last.span.end, |f| f.span.end) as usize,
        );
        let text = self.text(comment);
        let line_end = &self.source.text[last.raw.end as usize..];
        let newline = if line_end.starts_with("\r\n") {
            "\r\n"
        } else {
            "\n"
        };
        let removed = Span::new(fields[index - 1].raw.end as usize, last.raw.end as usize);
        let d = self
            .report(&F103, comment, "comment after the fields")
            .set_label("a `#` comment takes a line of its own")
            .set_help(format!(
                "move `{}` to a line of its own above this one",
                truncate(text, 40)
            ));
        d.fix = Some(Fix::safe(
            "move the comment to a line of its own",
            vec![
                Edit::insert(fields[0].raw.start, format!("{text}{newline}")),
                Edit::replace(removed, ""),
            ],
        ));
        index
    }
}
