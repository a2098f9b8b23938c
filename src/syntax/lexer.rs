//! The lexers. FOON text is line-oriented with TAB-separated fields, so the line lexer only
//! needs newlines, tabs, runs of spaces and runs of anything else; the parser groups them into
//! fields. Field values with inner structure (times, `[object]`, `{a,b}`) have lexers of their
//! own, run on the field's text.

use logos::Logos;

/// Tokens of a whole file.
#[derive(Logos, Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineToken {
    #[regex(r"\r?\n")]
    Newline,
    #[token("\t")]
    Tab,
    #[regex(" +")]
    Spaces,
    /// A carriage return not followed by a newline.
    #[token("\r")]
    CarriageReturn,
    /// A run of text; single spaces inside it (`mixing bowl`) belong to it, so a label is one
    /// token. Runs of two or more spaces, and spaces at either end, are [`LineToken::Spaces`].
    #[regex(r"[^\t\n\r ]+( [^\t\n\r ]+)*")]
    Text,
}

/// Tokens inside a motion's time field (`<0:10,0:15>`, `<1:00-1:05,2:00-2:10>`, `Assumed`).
#[derive(Logos, Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeToken {
    #[token("<")]
    Open,
    #[token(">")]
    Close,
    #[token(",")]
    Comma,
    #[token("-")]
    Dash,
    #[regex(r"[0-9]+(:[0-9]+)*")]
    Clock,
    #[regex(r"[A-Za-z]+")]
    Word,
    #[regex(r"[ \t]+")]
    Space,
}

/// Tokens inside a state's related value (`[mixing bowl]`, `{egg,milk}`).
#[derive(Logos, Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueToken {
    #[token("[")]
    OpenBracket,
    #[token("]")]
    CloseBracket,
    #[token("{")]
    OpenBrace,
    #[token("}")]
    CloseBrace,
    #[token(",")]
    Comma,
    #[regex(r"[^\[\]{},]+")]
    Text,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_tokens_cover_the_input() {
        let text = "O\tmixing bowl\t1\r\nS\tempty\n\r//";
        let tokens: Vec<_> = LineToken::lexer(text)
            .spanned()
            .map(|(t, s)| (t.unwrap(), &text[s]))
            .collect();
        assert_eq!(
            tokens,
            vec![
                (LineToken::Text, "O"),
                (LineToken::Tab, "\t"),
                (LineToken::Text, "mixing bowl"),
                (LineToken::Tab, "\t"),
                (LineToken::Text, "1"),
                (LineToken::Newline, "\r\n"),
                (LineToken::Text, "S"),
                (LineToken::Tab, "\t"),
                (LineToken::Text, "empty"),
                (LineToken::Newline, "\n"),
                (LineToken::CarriageReturn, "\r"),
                (LineToken::Text, "//"),
            ]
        );
    }

    #[test]
    fn time_tokens() {
        let tokens: Vec<_> = TimeToken::lexer("<0:10-1:02:03,Assumed>")
            .map(|t| t.unwrap())
            .collect();
        use TimeToken::*;
        assert_eq!(tokens, vec![Open, Clock, Dash, Clock, Comma, Word, Close]);
    }
}
