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

/// Scans `body` (a document without its byte-order mark) for the records of its `units` list,
/// giving each record's bytes (from its `{` to its `}`) to `record` in order, and returns the
/// skeleton: the document with an empty `units` list. `None` when the document is not an
/// object with one `units` member holding a list, when a key is written with escapes (it might
/// spell `units`), or when `record` returns `false` (its reader has stopped): then the records
/// given so far are not a layout.
pub fn scan(body: &str, record: &mut dyn FnMut(Range<usize>) -> bool) -> Option<String> {
    let b = body.as_bytes();
    // The list's `[` and `]`.
    let mut list: Option<(usize, usize)> = None;
    members(b, skip_ws(b, 0), |b, key, value| {
        let key = &b[key + 1..string_end(b, key)? - 1];
        if key.contains(&b'\\') {
            return None;
        }
        if key != b"units" {
            return skip_value(b, value);
        }
        // A second `units` is serde's to report.
        if list.is_some() {
            return None;
        }
        let end = elements(b, value, |b, at| {
            let end = skip_value(b, at)?;
            (end != at && record(at..end)).then_some(end)
        })?;
        list = Some((value, end - 1));
        Some(end)
    })?;
    let (open, close) = list?;
    let mut skeleton = String::with_capacity(open + 1 + body.len() - close);
    skeleton.push_str(&body[..=open]);
    skeleton.push_str(&body[close..]);
    Some(skeleton)
}

/// Walks the object whose `{` is at `i`: `member` is given each member's key (the index of its
/// opening quote) and value (its first byte) and returns the byte after the value. Returns
/// the byte after the object's `}`.
pub(super) fn members(
    b: &[u8],
    i: usize,
    mut member: impl FnMut(&[u8], usize, usize) -> Option<usize>,
) -> Option<usize> {
    if b.get(i) != Some(&b'{') {
        return None;
    }
    let mut i = skip_ws(b, i + 1);
    if b.get(i) == Some(&b'}') {
        return Some(i + 1);
    }
    loop {
        if b.get(i) != Some(&b'"') {
            return None;
        }
        let key = i;
        i = skip_ws(b, string_end(b, i)?);
        if b.get(i) != Some(&b':') {
            return None;
        }
        i = skip_ws(b, member(b, key, skip_ws(b, i + 1))?);
        match b.get(i)? {
            b',' => i = skip_ws(b, i + 1),
            b'}' => return Some(i + 1),
            _ => return None,
        }
    }
}

/// Walks the list whose `[` is at `i`, giving `element` each element's first byte; returns the
/// byte after the `]`.
pub(super) fn elements(
    b: &[u8],
    i: usize,
    mut element: impl FnMut(&[u8], usize) -> Option<usize>,
) -> Option<usize> {
    if b.get(i) != Some(&b'[') {
        return None;
    }
    let mut i = skip_ws(b, i + 1);
    if b.get(i) == Some(&b']') {
        return Some(i + 1);
    }
    loop {
        i = skip_ws(b, element(b, i)?);
        match b.get(i)? {
            b',' => i = skip_ws(b, i + 1),
            b']' => return Some(i + 1),
            _ => return None,
        }
    }
}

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

    /// The records and the skeleton, or `None`.
    fn layout(body: &str) -> Option<(Vec<Range<usize>>, String)> {
        let mut records = Vec::new();
        let skeleton = scan(body, &mut |r| {
            records.push(r);
            true
        })?;
        Some((records, skeleton))
    }

    #[test]
    fn finds_each_record_and_the_rest() {
        let body = r#" {"format": "foon-subgraph", "units" : [ {"a": "]\"}", "b": [1, {}]} ,{} ], "version": 1} "#;
        let (units, skeleton) = layout(body).expect("a layout");
        let records: Vec<&str> = units.iter().map(|r| &body[r.clone()]).collect();
        assert_eq!(records, [r#"{"a": "]\"}", "b": [1, {}]}"#, "{}"]);
        assert_eq!(
            skeleton,
            r#" {"format": "foon-subgraph", "units" : [], "version": 1} "#
        );
        let (units, skeleton) = layout(r#"{"units": [ ]}"#).expect("a layout");
        assert!(units.is_empty());
        assert_eq!(skeleton, r#"{"units": []}"#);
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
            assert!(layout(body).is_none(), "{body}");
        }
    }

    #[test]
    fn deep_nesting_does_not_recurse() {
        let body = format!(
            r#"{{"units": [{}{}]}}"#,
            "[".repeat(100_000),
            "]".repeat(100_000)
        );
        assert_eq!(layout(&body).expect("a layout").0.len(), 1);
    }

    #[test]
    fn a_reader_that_stops_stops_the_scan() {
        let body = r#"{"units": [{}, {}, {}], "format": "foon-subgraph"}"#;
        let mut seen = 0;
        let stopped = scan(body, &mut |_| {
            seen += 1;
            seen < 2
        });
        assert_eq!((stopped, seen), (None, 2));
    }
}
