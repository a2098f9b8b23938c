//! Characters that do not belong in FOON text: control characters and a lone carriage return.
//! A line with one never reads as plain (the first byte of each is a mark, [`super::marks`]),
//! so only the tokens of lines read token by token are looked at.

use super::{Parser, Tokens};
use crate::diagnostic::{Edit, Fix};
use crate::syntax::lexer::LineToken;
use crate::syntax::rules::F109;

impl Parser<'_> {
    pub(super) fn check_control_characters(&mut self, tokens: &Tokens) {
        for &(token, span) in tokens {
            if token == LineToken::CarriageReturn {
                let d = self
                    .report(&F109, span, "stray carriage return")
                    .set_label("a `\\r` not followed by a newline")
                    .set_help("remove it, or end the line with `\\r\\n` or `\\n`");
                // Unsafe: in a file of old Mac line ends each `\r` was meant as a line end.
                d.fix = Some(Fix::unsafe_edit(
                    "remove the carriage return",
                    vec![Edit::replace(span, "")],
                ));
                continue;
            }
            // Only a line the parser reads token by token gets here, and every line with a
            // control character does (its first byte is a mark, `super::marks`).
            if token != LineToken::Text {
                continue;
            }
            let text = self.text(span);
            for (offset, c) in text.char_indices().filter(|&(_, c)| is_reported_control(c)) {
                let at = span.sub(offset, offset + c.len_utf8());
                let (what, label) = if c.is_control() {
                    ("control character", "not printable")
                } else {
                    (
                        "bidirectional control character",
                        "invisible; reorders how the text after it is shown",
                    )
                };
                let d = self
                    .report(&F109, at, format!("{what} U+{:04X}", c as u32))
                    .set_label(label)
                    .set_help("delete it");
                d.fix = Some(Fix::safe(
                    format!("delete U+{:04X}", c as u32),
                    vec![Edit::replace(at, "")],
                ));
            }
        }
    }
}

/// The characters F109 reports inside a field: the C0 controls (TAB and the line end are
/// separators, never inside a field), DEL, the C1 controls U+0080–U+009F (U+0085 NEL among
/// them), and the bidirectional controls that reorder how a label is shown (U+061C,
/// U+200E–U+200F, U+202A–U+202E, U+2066–U+2069).
pub(super) fn is_reported_control(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061c}' | '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}'
        )
}
