//! Where the records of a foon subgraph document's `units` list are, found without parsing
//! them: a merged network of a million units is a gigabyte of JSON, and serde reads one
//! document on one thread. With each record's bytes known, the records are parsed on all cores
//! ([`super::lower`]), each on its own, and the rest of the document (its `format`, its
//! `version`, anything else it holds) is parsed by serde as the same document with an empty
//! list: the skeleton.
//!
//! The scanner only finds boundaries (strings with their escapes, brackets, commas); it does
//! not validate. It is sound because the skeleton and every record are then parsed by serde:
//! if they all parse, the scanner's `[` and `]` are the list's real brackets (the skeleton's
//! prefix up to `[` is valid JSON, tokenised alike by both), and a valid list of valid values
//! put between them makes a valid document whose units are those values. When anything does
//! not parse, the caller reads the whole document as before, for the same error.
//!
//! One pass, no recursion: nesting is a counter.

use std::ops::Range;

/// The `units` list of a subgraph document, cut into its records.
#[derive(Debug)]
pub struct UnitsLayout {
    /// Each record's bytes, from its `{` to its `}`, in the text given to [`layout`].
    pub units: Vec<Range<usize>>,
    /// The document with an empty `units` list.
    pub skeleton: String,
}

/// The layout of `body` (a document without its byte-order mark) when it is an object with one
/// `units` member holding a list; `None` for anything else, or when a key is written with
/// escapes (it might spell `units`). `scanned` is told the ranges of records read, a few
/// megabytes at a time, so that a mapped text's pages can be handed back as the scan goes.
pub fn layout(body: &str, scanned: &mut dyn FnMut(Range<usize>)) -> Option<UnitsLayout> {
    let b = body.as_bytes();
    let mut i = skip_ws(b, 0);
    if b.get(i) != Some(&b'{') {
        return None;
    }
    i += 1;
    // The list's `[` and `]`, and its records.
    let mut list: Option<(usize, usize, Vec<Range<usize>>)> = None;
    loop {
        i = skip_ws(b, i);
        match b.get(i)? {
            b'}' => break,
            b'"' => {}
            _ => return None,
        }
        let key_end = string_end(b, i)?;
        let key = &b[i + 1..key_end - 1];
        if key.contains(&b'\\') {
            return None;
        }
        i = skip_ws(b, key_end);
        if b.get(i) != Some(&b':') {
            return None;
        }
        i = skip_ws(b, i + 1);
        if key == b"units" {
            // A second `units` is serde's to report.
            if list.is_some() || b.get(i) != Some(&b'[') {
                return None;
            }
            let (units, close) = records(b, i + 1, scanned)?;
            list = Some((i, close, units));
            i = close + 1;
        } else {
            i = skip_value(b, i)?;
        }
        i = skip_ws(b, i);
        match b.get(i)? {
            b',' => i += 1,
            b'}' => break,
            _ => return None,
        }
    }
    let (open, close, units) = list?;
    let mut skeleton = String::with_capacity(open + 1 + body.len() - close);
    skeleton.push_str(&body[..=open]);
    skeleton.push_str(&body[close..]);
    Some(UnitsLayout { units, skeleton })
}

/// The values of a list whose `[` is just before `i`, and where its `]` is.
fn records(
    b: &[u8],
    i: usize,
    scanned: &mut dyn FnMut(Range<usize>),
) -> Option<(Vec<Range<usize>>, usize)> {
    let mut units = Vec::new();
    let mut i = skip_ws(b, i);
    if b.get(i) == Some(&b']') {
        return Some((units, i));
    }
    let mut told = 0;
    loop {
        let end = skip_value(b, i)?;
        if end == i {
            return None;
        }
        units.push(i..end);
        if end - told >= SCANNED_BYTES {
            scanned(told..end);
            told = end;
        }
        i = skip_ws(b, end);
        match b.get(i)? {
            b',' => i = skip_ws(b, i + 1),
            b']' => return Some((units, i)),
            _ => return None,
        }
    }
}

/// How many bytes of records [`layout`] reads between two calls of its `scanned`.
const SCANNED_BYTES: usize = 32 << 20;

/// JSON's whitespace: four characters, not every ASCII one.
fn is_ws(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\n' | b'\r')
}

pub(super) fn skip_ws(b: &[u8], mut i: usize) -> usize {
    while b.get(i).copied().is_some_and(is_ws) {
        i += 1;
    }
    i
}

/// The byte after the value that starts at `i`: a string, a container with all it holds, or
/// anything else up to the next comma, bracket or whitespace. `None` when the text ends first.
pub(super) fn skip_value(b: &[u8], i: usize) -> Option<usize> {
    match *b.get(i)? {
        b'"' => string_end(b, i),
        b'{' => skip_container(b, i, b'{', b'}'),
        b'[' => skip_container(b, i, b'[', b']'),
        _ => {
            let mut i = i;
            while b
                .get(i)
                .is_some_and(|&c| !matches!(c, b',' | b']' | b'}') && !is_ws(c))
            {
                i += 1;
            }
            Some(i)
        }
    }
}

/// The byte after the container whose `open` is at `i`, found by a vectorised search for
/// quotes and its own kind of bracket only: the other kind nests inside it in valid JSON, and
/// in anything else serde finds the fault in the record.
fn skip_container(b: &[u8], i: usize, open: u8, close: u8) -> Option<usize> {
    let mut depth = 0usize;
    let mut at = i;
    loop {
        at += memchr::memchr3(b'"', open, close, b.get(at..)?)?;
        match b[at] {
            b'"' => at = string_end(b, at)?,
            c if c == open => {
                depth += 1;
                at += 1;
            }
            _ => {
                depth -= 1;
                at += 1;
                if depth == 0 {
                    return Some(at);
                }
            }
        }
    }
}

/// The byte after the string whose opening quote is at `i`; `None` if it never closes.
pub(super) fn string_end(b: &[u8], i: usize) -> Option<usize> {
    let mut at = i + 1;
    loop {
        at += memchr::memchr2(b'"', b'\\', b.get(at..)?)?;
        if b[at] == b'"' {
            return Some(at + 1);
        }
        at += 2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_each_record_and_the_rest() {
        let body = r#" {"format": "foon-subgraph", "units" : [ {"a": "]\"}", "b": [1, {}]} ,{} ], "version": 1} "#;
        let found = layout(body, &mut |_| {}).expect("a layout");
        let records: Vec<&str> = found.units.iter().map(|r| &body[r.clone()]).collect();
        assert_eq!(records, [r#"{"a": "]\"}", "b": [1, {}]}"#, "{}"]);
        assert_eq!(
            found.skeleton,
            r#" {"format": "foon-subgraph", "units" : [], "version": 1} "#
        );
        let empty = layout(r#"{"units": [ ]}"#, &mut |_| {}).expect("a layout");
        assert!(empty.units.is_empty());
        assert_eq!(empty.skeleton, r#"{"units": []}"#);
    }

    #[test]
    fn anything_else_is_left_to_serde() {
        for body in [
            "",
            "[]",
            r#"{"format": "foon-subgraph"}"#,
            r#"{"units": {}}"#,
            r#"{"units": [], "units": []}"#,
            r#"{"\u0075nits": []}"#,
            r#"{"units": [{}"#,
            r#"{"units": [{} {}]}"#,
            r#"{"units": ["abc]}"#,
            r#"{"units": [,]}"#,
            r#"{"units": [] "x": 1}"#,
            r#"{"format": "a\"b"#,
        ] {
            assert!(layout(body, &mut |_| {}).is_none(), "{body}");
        }
    }

    #[test]
    fn deep_nesting_does_not_recurse() {
        let body = format!(
            r#"{{"units": [{}{}]}}"#,
            "[".repeat(100_000),
            "]".repeat(100_000)
        );
        assert_eq!(layout(&body, &mut |_| {}).expect("a layout").units.len(), 1);
    }
}
