//! The grammar of a state's related value: `[object]` or `{ingredient,...}`. The fast path reads
//! the plain form without a lexer; anything else goes through the token-level grammar.

use super::{Parser, truncate};
use crate::diagnostic::{Edit, Fix};
use crate::source::Span;
use crate::syntax::ast::*;
use crate::syntax::lexer::ValueToken;
use crate::syntax::rules::{F103, F104, F105, F106};
use logos::Logos;
use smallvec::SmallVec;

impl Parser<'_> {
    /// `[label]` or `{a,b}` as nearly every file writes them: one pair of brackets and nothing
    /// after, no bracket or empty item inside (and no comma in `[..]`). For these the result is
    /// what the token-level path of [`Parser::state_value`] gives, without running its lexer.
    pub(super) fn plain_value(&mut self, span: Span) -> Option<StateValue> {
        let text = self.text(span);
        let bytes = text.as_bytes();
        // Both ends ASCII brackets (so slicing between them is on char boundaries).
        let ends = (bytes.first().copied(), bytes.last().copied());
        if bytes.len() < 3 || !matches!(ends, (Some(b'['), Some(b']')) | (Some(b'{'), Some(b'}'))) {
            return None;
        }
        let inner = &text[1..text.len() - 1];
        // An item's span without the whitespace around it (`None` if it is all whitespace).
        // Most items start and end with a plain ASCII letter: nothing to trim, nothing decoded.
        let trimmed = |start: usize, end: usize| {
            let piece = &inner[start..end];
            let plain = |b: u8| b.is_ascii() && !b.is_ascii_whitespace() && b != 0x0b;
            let bytes = piece.as_bytes();
            let (item, lead) = match (bytes.first(), bytes.last()) {
                (Some(&first), Some(&last)) if plain(first) && plain(last) => (piece, 0),
                _ => (piece.trim(), piece.len() - piece.trim_start().len()),
            };
            (!item.is_empty()).then(|| span.sub(1 + start + lead, 1 + start + lead + item.len()))
        };
        // Whether any byte is one of these: a fold without an early exit, which the compiler
        // vectorises (a byte-at-a-time search with a branch a byte was a tenth of parsing).
        let any = |bytes: &[u8], of: fn(u8) -> bool| bytes.iter().fold(false, |f, &b| f | of(b));
        let is_bracket = |b: u8| matches!(b, b'[' | b']' | b'{' | b'}');
        if bytes[0] == b'[' {
            if any(inner.as_bytes(), |b| {
                matches!(b, b'[' | b']' | b'{' | b'}' | b',')
            }) {
                return None;
            }
            return Some(StateValue::Object {
                span,
                inner: trimmed(0, inner.len())?,
            });
        }
        if any(inner.as_bytes(), is_bracket) {
            return None;
        }
        // Each item pushed as its comma is found, straight into the file's span list (taken
        // back if the value is not plain).
        let first = self.spans.len();
        let mut start = 0;
        for comma in memchr::memchr_iter(b',', inner.as_bytes()).chain([inner.len()]) {
            let Some(item) = trimmed(start, comma) else {
                self.spans.truncate(first);
                return None;
            };
            self.spans.push(item);
            start = comma + 1;
        }
        let items = SpanList {
            start: first as u32,
            end: self.spans.len() as u32,
        };
        Some(StateValue::Ingredients { span, items })
    }

    pub(super) fn state_value(&mut self, span: Span) -> StateValue {
        if self.fast
            && let Some(value) = self.plain_value(span)
        {
            return value;
        }
        let text = self.text(span);
        let mut lexer = ValueToken::lexer(text);
        let open = lexer.next();
        let (close_token, close_char, is_object) = match open {
            Some(Ok(ValueToken::OpenBracket)) => (ValueToken::CloseBracket, ']', true),
            Some(Ok(ValueToken::OpenBrace)) => (ValueToken::CloseBrace, '}', false),
            _ => {
                let bracketed = bracketed(text);
                let d = self
                    .report(&F103, span, "malformed related value")
                    .set_label("expected `[object]` or `{ingredient,...}`");
                if let Some(fixed) = bracketed {
                    d.help = Some(if fixed.chars().count() <= 60 {
                        format!("write `{fixed}`")
                    } else {
                        "put it in brackets".to_string()
                    });
                    // Unsafe: which brackets, and that the text is a value at all, is a guess.
                    d.fix = Some(Fix::unsafe_edit(
                        format!("write `{}`", truncate(&fixed, 40)),
                        vec![Edit::replace(span, fixed)],
                    ));
                } else {
                    d.notes.push(
                        "a related value is one object in `[...]` or ingredients in `{...}`".into(),
                    );
                }
                return StateValue::Malformed { span };
            }
        };
        let (open_char, other_close) = if is_object {
            ('[', ValueToken::CloseBrace)
        } else {
            ('{', ValueToken::CloseBracket)
        };
        let mut items: SmallVec<[Span; 8]> = SmallVec::new();
        let mut comma_expected_item = true; // at start or after a comma: an item should come
        let mut closed_at = None;
        let mut malformed = false;
        while let Some(token) = lexer.next() {
            let r = lexer.span();
            match token {
                Ok(ValueToken::Text) => {
                    let t = &text[r.clone()];
                    let trimmed = t.trim();
                    if !trimmed.is_empty() {
                        let lead = t.len() - t.trim_start().len();
                        items.push(span.sub(r.start + lead, r.start + lead + trimmed.len()));
                        comma_expected_item = false;
                    }
                }
                Ok(ValueToken::Comma) if !is_object => {
                    if comma_expected_item {
                        let label = if items.is_empty() {
                            "comma before the first ingredient"
                        } else {
                            "two commas in a row"
                        };
                        let comma = span.sub(r.start, r.end);
                        self.report(&F106, comma, "stray comma in ingredient list")
                            .set_label(label)
                            .set_help("remove the comma")
                            .fix = Some(remove_comma(comma));
                    }
                    comma_expected_item = true;
                }
                Ok(t) if t == close_token => {
                    closed_at = Some(r.end);
                    break;
                }
                Ok(ValueToken::Comma) => {} // commas inside `[..]` are part of the label
                // `{mug]`: closed at the end, by the other kind of bracket.
                Ok(t) if t == other_close && r.end == text.len() && !malformed => {
                    let at = span.sub(r.start, r.end);
                    let head = &text[..r.start];
                    let d = self
                        .report(
                            &F104,
                            at,
                            format!("`{open_char}` closed by `{}`", &text[r.clone()]),
                        )
                        .set_label(format!("expected `{close_char}`"));
                    d.help = Some(if text.chars().count() <= 60 {
                        format!("write `{head}{close_char}`")
                    } else {
                        format!("write `{close_char}` here")
                    });
                    // Unsafe: the author may have meant the other opening bracket.
                    d.fix = Some(Fix::unsafe_edit(
                        format!("close with `{close_char}`"),
                        vec![Edit::replace(at, close_char.to_string())],
                    ));
                    malformed = true;
                    closed_at = Some(r.end);
                    break;
                }
                _ => {
                    self.report(
                        &F103,
                        span.sub(r.start, r.end),
                        format!("unexpected `{}` in related value", &text[r.clone()]),
                    )
                    .set_label("brackets do not nest");
                    malformed = true;
                }
            }
        }
        let Some(close) = closed_at else {
            let d = self
                .report(&F104, span, format!("unclosed `{open_char}`"))
                .set_label(format!("expected `{close_char}` at the end"));
            // With another error inside, closing the bracket is not enough: no fix then.
            if !malformed {
                d.help = Some(if text.chars().count() <= 60 {
                    format!("write `{text}{close_char}`")
                } else {
                    format!("add `{close_char}` at the end")
                });
                d.fix = Some(Fix::safe(
                    format!("close with `{close_char}`"),
                    vec![Edit::insert(span.end, close_char.to_string())],
                ));
            }
            return self.value_node(span, is_object, items, malformed);
        };
        if close < text.len() {
            self.report(
                &F103,
                span.sub(close, text.len()),
                "text after the closing bracket",
            )
            .set_label("nothing may follow the related value")
            .set_help("remove it, or move it inside the brackets");
        }
        if !is_object && comma_expected_item && !items.is_empty() {
            let comma = text[..close].rfind(',').unwrap_or(0);
            let comma = span.sub(comma, comma + 1);
            self.report(&F106, comma, "stray comma in ingredient list")
                .set_label("comma after the last ingredient")
                .set_help("remove the comma")
                .fix = Some(remove_comma(comma));
        }
        if items.is_empty() {
            self.report(
                &F105,
                span,
                if is_object {
                    "empty `[]`"
                } else {
                    "empty `{}`"
                },
            )
            .set_label(if is_object {
                "no related object"
            } else {
                "no ingredients"
            })
            .set_help("name what goes inside, or delete the value");
            return StateValue::Malformed { span };
        }
        self.value_node(span, is_object, items, malformed)
    }

    pub(super) fn value_node(
        &mut self,
        span: Span,
        is_object: bool,
        items: SmallVec<[Span; 8]>,
        malformed: bool,
    ) -> StateValue {
        if malformed || items.is_empty() {
            return StateValue::Malformed { span };
        }
        if is_object {
            let inner = items[0].cover(*items.last().expect("non-empty"));
            StateValue::Object { span, inner }
        } else {
            let items = self.push_spans(&items);
            StateValue::Ingredients { span, items }
        }
    }
}

fn remove_comma(comma: Span) -> Fix {
    Fix::safe("remove the comma", vec![Edit::replace(comma, "")])
}

/// A value written without its brackets, with the brackets it most likely lacks: `egg` and
/// `(egg)` as `[egg]`, `mug]` as `[mug]`, `egg,milk}` as `{egg,milk}`. `None` when the text
/// has other brackets, so that no guess would still be malformed.
fn bracketed(text: &str) -> Option<String> {
    let brackets = |s: &str| s.contains(['[', ']', '{', '}', '(', ')', '<', '>']);
    let (open, inner, close) = if let Some(inner) = text.strip_suffix(']') {
        ('[', inner, ']')
    } else if let Some(inner) = text.strip_suffix('}') {
        ('{', inner, '}')
    } else if let Some(inner) = text
        .strip_prefix('(')
        .and_then(|t| t.strip_suffix(')'))
        .or_else(|| text.strip_prefix('<').and_then(|t| t.strip_suffix('>')))
    {
        ('[', inner, ']')
    } else {
        ('[', text, ']')
    };
    let inner = inner.trim();
    // Without a bracket to go by, a comma says ingredients.
    let (open, close) =
        if open == '[' && close == ']' && !text.ends_with(']') && inner.contains(',') {
            ('{', '}')
        } else {
            (open, close)
        };
    let empty_item = open == '{' && inner.split(',').any(|item| item.trim().is_empty());
    (!inner.is_empty() && !brackets(inner) && !empty_item).then(|| format!("{open}{inner}{close}"))
}
