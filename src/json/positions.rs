//! Where each value of a JSON document is: serde_json checks and reads the document but keeps
//! no positions, so this scanner walks the (already valid) text once more and records the byte
//! span of every value, found again by its path (`units/0/inputs/1/label`). One pass with an
//! explicit stack: no recursion, however deep the document nests.
//!
//! The values are a tree of fixed-size nodes (their span, their key's place and their
//! children's range in one shared list), not a map from path strings: a merged network of a
//! million units has tens of millions of values, and a path string for each would cost more
//! memory than the document. A lookup walks the path from the root: an array index is one step,
//! an object key a scan of that object's members.

use crate::source::Span;

/// The values of a document as a tree; see [`Positions::get`].
#[derive(Debug, Default)]
pub struct Positions<'a> {
    /// The document's text, for reading keys.
    text: &'a str,
    /// Where `text` starts in its source.
    base: usize,
    nodes: Vec<Node>,
    /// The children of every container, each container's contiguous.
    children: Vec<u32>,
    /// The scan's own lists, kept for the next [`Positions::relocate`].
    pending: Vec<u32>,
    stack: Vec<Open>,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    /// The value's span in `text` (quotes and brackets included).
    start: u32,
    end: u32,
    /// Where its key's opening quote is in `text`, for a member of an object (else `u32::MAX`).
    key: u32,
    /// Its children: `children[first..first + count]`.
    first: u32,
    count: u32,
}

impl Positions<'_> {
    /// The span of the value at `path` (`/`-joined object keys and array indexes; `""` is the
    /// whole document). Of two members with the same key, the later.
    pub fn get(&self, path: &str) -> Option<Span> {
        let mut node = *self.nodes.first()?;
        if !path.is_empty() {
            for segment in path.split('/') {
                node = self.child(&node, segment)?;
            }
        }
        Some(Span::new(
            self.base + node.start as usize,
            self.base + node.end as usize,
        ))
    }

    /// The span of the value at `steps` from the root: [`Positions::get`] without a path
    /// string to build and split.
    pub fn find(&self, steps: &[Step]) -> Option<Span> {
        let mut node = *self.nodes.first()?;
        let b = self.text.as_bytes();
        for step in steps {
            let children = &self.children[node.first as usize..(node.first + node.count) as usize];
            let array = b.get(node.start as usize) == Some(&b'[');
            node = match *step {
                Step::Index(index) if array => self.nodes[*children.get(index)? as usize],
                Step::Key(key) if !array => children
                    .iter()
                    .rev()
                    .map(|&c| self.nodes[c as usize])
                    .find(|c| c.key != u32::MAX && key_is(b, c.key as usize, key))?,
                _ => return None,
            };
        }
        Some(Span::new(
            self.base + node.start as usize,
            self.base + node.end as usize,
        ))
    }

    /// The span of the first of `paths` that exists.
    pub fn first(&self, paths: &[&str]) -> Option<Span> {
        paths.iter().find_map(|p| self.get(p))
    }

    fn child(&self, node: &Node, segment: &str) -> Option<Node> {
        let children = &self.children[node.first as usize..(node.first + node.count) as usize];
        let b = self.text.as_bytes();
        if b.get(node.start as usize) == Some(&b'[') {
            // Indexes as written by `usize`'s Display only: `01` is no index.
            let index: usize = segment.parse().ok()?;
            if index.to_string() != segment {
                return None;
            }
            return children.get(index).map(|&c| self.nodes[c as usize]);
        }
        children
            .iter()
            .rev()
            .map(|&c| self.nodes[c as usize])
            .find(|c| c.key != u32::MAX && key_is(b, c.key as usize, segment))
    }
}

/// One step of a path into a document: a member of an object by its key, or an element of an
/// array by its index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

/// Whether the JSON string at `at` (its opening quote) decodes to `wanted`.
pub(super) fn key_is(b: &[u8], at: usize, wanted: &str) -> bool {
    // Read up to where the key and `wanted` part: before an escape, the raw bytes are the
    // key's, so only a key that matches up to an escape needs decoding.
    let raw = b.get(at + 1..).unwrap_or_default();
    let w = wanted.as_bytes();
    let same = raw.iter().zip(w).take_while(|(r, c)| r == c).count();
    if !w[..same].contains(&b'\\') {
        match raw.get(same) {
            Some(b'\\') => {}
            Some(b'"') => return same == w.len(),
            _ => return false,
        }
    }
    let end = string_end(b, at);
    let Some(raw) = b.get(at + 1..end.saturating_sub(1)) else {
        return false;
    };
    if !raw.contains(&b'\\') {
        return raw == wanted.as_bytes();
    }
    std::str::from_utf8(&b[at..end])
        .ok()
        .and_then(|r| serde_json::from_str::<String>(r).ok())
        .is_some_and(|key| key == wanted)
}

/// A container being read.
#[derive(Debug)]
struct Open {
    node: u32,
    /// Where its children start in the pending list.
    pending: usize,
}

/// Scans `text` (valid JSON; anything else gives partial positions, never a panic) whose first
/// byte is at `base` in its source.
pub fn locate(text: &str, base: usize) -> Positions<'_> {
    let mut positions = Positions::default();
    positions.relocate(text, base);
    positions
}

impl<'a> Positions<'a> {
    /// [`locate`] into these positions, their lists reused: a million small records are
    /// positioned one after the other without allocating for each.
    pub fn relocate(&mut self, text: &'a str, base: usize) {
        self.text = text;
        self.base = base;
        self.nodes.clear();
        self.children.clear();
        self.pending.clear();
        self.stack.clear();
        scan(
            text.as_bytes(),
            &mut self.nodes,
            &mut self.children,
            &mut self.pending,
            &mut self.stack,
        );
    }
}

/// The scan of [`locate`]. `pending` holds the children of the open containers, innermost
/// last.
fn scan(
    b: &[u8],
    nodes: &mut Vec<Node>,
    children: &mut Vec<u32>,
    pending: &mut Vec<u32>,
    stack: &mut Vec<Open>,
) {
    let mut i = 0;
    // The key of the value about to be read (u32::MAX: none).
    let mut key = u32::MAX;
    let skip_ws = |i: &mut usize| {
        while b.get(*i).is_some_and(|c| c.is_ascii_whitespace()) {
            *i += 1;
        }
    };
    let add = |nodes: &mut Vec<Node>, pending: &mut Vec<u32>, start: usize, end: usize, key| {
        let index = nodes.len() as u32;
        nodes.push(Node {
            start: start as u32,
            end: end as u32,
            key,
            first: 0,
            count: 0,
        });
        pending.push(index);
        index
    };
    'value: loop {
        skip_ws(&mut i);
        let Some(&c) = b.get(i) else { break };
        match c {
            b'{' | b'[' => {
                // The end is set when it closes.
                let node = add(nodes, pending, i, i + 1, key);
                stack.push(Open {
                    node,
                    pending: pending.len(),
                });
                i += 1;
                skip_ws(&mut i);
                if b.get(i) == Some(&if c == b'[' { b']' } else { b'}' }) {
                    // Empty: closed below.
                } else if c == b'[' {
                    key = u32::MAX;
                    continue 'value;
                } else {
                    match read_key(b, &mut i) {
                        Some(at) => {
                            key = at as u32;
                            continue 'value;
                        }
                        None => break,
                    }
                }
            }
            b'"' => {
                let start = i;
                i = string_end(b, i);
                add(nodes, pending, start, i, key);
            }
            _ => {
                let start = i;
                while b
                    .get(i)
                    .is_some_and(|c| !matches!(c, b',' | b']' | b'}') && !c.is_ascii_whitespace())
                {
                    i += 1;
                }
                add(nodes, pending, start, i, key);
            }
        }
        // After a value: the next member, or the end of one or more containers.
        loop {
            skip_ws(&mut i);
            let Some(top) = stack.last() else {
                break 'value;
            };
            let array = b.get(nodes[top.node as usize].start as usize) == Some(&b'[');
            match b.get(i) {
                Some(b',') => {
                    i += 1;
                    if array {
                        key = u32::MAX;
                    } else {
                        skip_ws(&mut i);
                        let Some(at) = read_key(b, &mut i) else {
                            break 'value;
                        };
                        key = at as u32;
                    }
                    continue 'value;
                }
                Some(b']' | b'}') => {
                    i += 1;
                    let Open {
                        node,
                        pending: from,
                    } = stack.pop().expect("a container is open");
                    let first = children.len() as u32;
                    children.extend(pending.drain(from..));
                    let n = &mut nodes[node as usize];
                    n.end = i as u32;
                    n.first = first;
                    n.count = children.len() as u32 - first;
                }
                _ => break 'value,
            }
        }
    }
    // Containers left open (broken text) keep the children read so far.
    while let Some(Open {
        node,
        pending: from,
    }) = stack.pop()
    {
        let first = children.len() as u32;
        children.extend(pending.drain(from..));
        let n = &mut nodes[node as usize];
        n.first = first;
        n.count = children.len() as u32 - first;
    }
}

/// The byte after the string that starts at `i` (the end of the text if it never closes).
fn string_end(b: &[u8], i: usize) -> usize {
    super::layout::string_end(b, i).unwrap_or(b.len())
}

/// Reads `"key"` and the `:` after it, returning where the key's quote is; `i` ends at the
/// value.
fn read_key(b: &[u8], i: &mut usize) -> Option<usize> {
    if b.get(*i) != Some(&b'"') {
        return None;
    }
    let start = *i;
    *i = string_end(b, *i);
    while b.get(*i).is_some_and(|c| c.is_ascii_whitespace()) {
        *i += 1;
    }
    if b.get(*i) != Some(&b':') {
        return None;
    }
    *i += 1;
    Some(start)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nested_values() {
        let text = r#"{"units": [ {"a": "x\"y", "b": [1, {"c": null}]}, {} ], "v": 1}"#;
        let p = locate(text, 10);
        let at = |path: &str| {
            let s = p.get(path).unwrap_or_else(|| panic!("{path}"));
            &text[s.start as usize - 10..s.end as usize - 10]
        };
        assert_eq!(at("units/0/a"), r#""x\"y""#);
        assert_eq!(at("units/0/b/0"), "1");
        assert_eq!(at("units/0/b/1/c"), "null");
        assert_eq!(at("units/0/b/1"), r#"{"c": null}"#);
        assert_eq!(at("units/1"), "{}");
        assert_eq!(at("v"), "1");
        assert_eq!(at(""), text);
    }

    /// A key is compared as it decodes: escapes included, a longer or shorter key not.
    #[test]
    fn keys_are_compared_as_they_decode() {
        let text = r#"{"label": 1, "l\u0061bel": 2, "lab": 3, "labels": 4, "a\"b": 5, "": 6}"#;
        let p = locate(text, 0);
        let at = |key: &str| p.get(key).map(|s| &text[s.range()]);
        assert_eq!(at("label"), Some("2"));
        assert_eq!(at("lab"), Some("3"));
        assert_eq!(at("labels"), Some("4"));
        assert_eq!(at("labe"), None);
        assert_eq!(at("a\"b"), Some("5"));
        assert_eq!(at("a"), None);
        assert_eq!(at("x"), None);
    }

    /// Steps find what the path string finds, and nothing on a value of the other kind.
    #[test]
    fn steps_find_what_paths_find() {
        let text = r#"{"units": [ {"a": "x", "b": [1, {"c": null}], "a": 2}, {} ], "0": 3}"#;
        let p = locate(text, 4);
        let key = Step::Key;
        let index = Step::Index;
        for (steps, path) in [
            (vec![], ""),
            (vec![key("units"), index(0), key("a")], "units/0/a"),
            (
                vec![key("units"), index(0), key("b"), index(1), key("c")],
                "units/0/b/1/c",
            ),
            (vec![key("units"), index(1)], "units/1"),
            (vec![key("0")], "0"),
        ] {
            assert_eq!(p.find(&steps), p.get(path), "{path}");
            assert!(p.find(&steps).is_some(), "{path}");
        }
        assert_eq!(p.find(&[index(0)]), None);
        assert_eq!(p.find(&[key("units"), key("0")]), None);
        assert_eq!(p.find(&[key("units"), index(2)]), None);
    }

    #[test]
    fn deep_nesting_does_not_recurse() {
        let text = "[".repeat(200_000) + &"]".repeat(200_000);
        let p = locate(&text, 0);
        assert!(p.get("").is_some());
    }

    #[test]
    fn broken_text_gives_up_quietly() {
        for text in ["{", "[1,", r#"{"a""#, r#"{"a":"#, "]", r#""abc"#, "[1 2]"] {
            let _ = locate(text, 0);
        }
    }
}
