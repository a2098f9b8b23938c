//! The parser's fast paths (a plain line split at its TABs, a plain `[x]` or `{a,b}` read without
//! a lexer, the file-wide scan that skips per-token control checks) must give exactly the tree
//! and the diagnostics of the token-level paths they shortcut. Checked here over generated
//! hostile lines and over every text file of the corpus, as written and with its lines
//! mangled (CRLF endings, spaces for TABs, stray controls).

mod common;

use common::{corpus, files_with_extension};
use foon::{FileId, Source};
use proptest::prelude::*;

/// Parses `bytes` both ways and fails with the first difference.
fn assert_paths_agree(name: &str, bytes: &[u8]) {
    let source = Source::from_bytes(name.to_string(), bytes);
    let fast = foon::parse(&source, FileId(0));
    let slow = foon::syntax::parse_without_fast_paths(&source, FileId(0));
    assert_eq!(
        fast.diagnostics, slow.diagnostics,
        "{name}: the diagnostics differ"
    );
    assert_eq!(fast.file, slow.file, "{name}: the trees differ");
}

/// A field: the words, ids, times, values and hostile bytes FOON lines are made of.
fn field() -> impl Strategy<Value = Vec<u8>> {
    let piece = prop_oneof![
        Just(&b"egg"[..]),
        Just(&b"frying pan"[..]),
        Just(&b"0"[..]),
        Just(&b"1"[..]),
        Just(&b"!"[..]),
        Just(&b"12"[..]),
        Just(&b"pour*"[..]),
        Just(&b"0:08"[..]),
        Just(&b"1:02:03"[..]),
        Just(&b"<0:08,0:09>"[..]),
        Just(&b"<1:00-1:05,2:00-2:10>"[..]),
        Just(&b"<Assumed>"[..]),
        Just(&b"Assumed"[..]),
        Just(&b"assumd"[..]),
        Just(&b"<0:08"[..]),
        Just(&b"Robot"[..]),
        Just(&b"0.95"[..]),
        Just(&b"[mug]"[..]),
        Just(&b"[ mug ]"[..]),
        Just(&b"{egg,milk}"[..]),
        Just(&b"{egg, milk}"[..]),
        Just(&b"{,egg,,milk,}"[..]),
        // Unicode whitespace at an item's ends: trimmed as `str::trim` trims.
        Just("{\u{a0}egg,milk\u{2003}}".as_bytes()),
        Just("[\u{3000}mug]".as_bytes()),
        Just("{é,\u{a0}}".as_bytes()),
        Just(&b"{mug]"[..]),
        Just(&b"[mug}"[..]),
        Just(&b"[a,b]"[..]),
        Just(&b"[]"[..]),
        Just(&b"{}"[..]),
        Just(&b"(egg)"[..]),
        Just(&b"[[x]]"[..]),
        Just(&b"[x] y"[..]),
        Just(&b"# note"[..]),
        Just(&b" "[..]),
        Just(&b"  "[..]),
        Just(&b"\r"[..]),
        Just(&b"\x07"[..]),
        Just(&b"\x7f"[..]),
        Just("\u{85}".as_bytes()),
        Just("\u{9b}".as_bytes()),
        Just("\u{202e}".as_bytes()),
        Just("\u{2066}".as_bytes()),
        Just("\u{200f}".as_bytes()),
        Just("\u{feff}".as_bytes()),
        Just("é–…".as_bytes()),
        Just(&b"\xff"[..]),
        Just(&b"\xc2"[..]),
        Just(&b"\xe2\x80"[..]),
    ];
    prop::collection::vec(piece, 0..3).prop_map(|pieces| pieces.concat())
}

/// A line: a tag (right, wrong or missing), fields joined by TABs or by spaces, a line end.
fn line() -> impl Strategy<Value = Vec<u8>> {
    let tag = prop_oneof![
        Just(&b"O"[..]),
        Just(&b"S"[..]),
        Just(&b"M"[..]),
        Just(&b"O12"[..]),
        Just(&b"M3"[..]),
        Just(&b"O99999999999"[..]),
        Just(&b"//"[..]),
        Just(&b"//x"[..]),
        Just(&b"#"[..]),
        Just(&b"# Source: x"[..]),
        Just(&b"0"[..]),
        Just(&b"o"[..]),
        Just(&b""[..]),
        Just(&b" O"[..]),
    ];
    let separator = prop_oneof![
        4 => Just(&b"\t"[..]),
        1 => Just(&b" "[..]),
        1 => Just(&b"  "[..]),
        1 => Just(&b"\t\t"[..]),
        1 => Just(&b" \t"[..]),
        1 => Just(&b"\t "[..]),
    ];
    let end = prop_oneof![
        4 => Just(&b"\n"[..]),
        1 => Just(&b"\r\n"[..]),
        1 => Just(&b" \n"[..]),
        1 => Just(&b"\t\n"[..]),
    ];
    (tag, prop::collection::vec((separator, field()), 0..5), end).prop_map(|(tag, fields, end)| {
        let mut line = tag.to_vec();
        for (separator, field) in fields {
            line.extend_from_slice(separator);
            line.extend_from_slice(&field);
        }
        line.extend_from_slice(end);
        line
    })
}

/// A file: mostly plain lines (so the fast paths run), then whatever the generator makes.
fn file() -> impl Strategy<Value = Vec<u8>> {
    let plain = prop_oneof![
        Just(&b"O\tegg\t1\n"[..]),
        Just(&b"S\tin\t[bowl]\n"[..]),
        Just(&b"S\tcontains\t{egg,milk}\n"[..]),
        Just(&b"M\tpour\t<0:08,0:09>\n"[..]),
        Just(&b"//\n"[..]),
    ];
    let line = prop_oneof![
        2 => plain.prop_map(<[u8]>::to_vec),
        3 => line(),
    ];
    (prop::collection::vec(line, 0..12), any::<bool>()).prop_map(|(lines, cut_end)| {
        let mut bytes = lines.concat();
        if cut_end {
            // A last line without its newline.
            bytes.pop();
        }
        bytes
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn fast_and_slow_paths_agree_on_generated_files(bytes in file()) {
        assert_paths_agree("generated.txt", &bytes);
    }
}

/// The corpus lines turned into the forms the fast paths must refuse or get right.
fn mangled(text: &str, how: usize) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    for (i, line) in text.split_inclusive('\n').enumerate() {
        if i % 3 != how % 3 {
            out.push_str(line);
            continue;
        }
        match how {
            0 => out.push_str(&line.replace('\n', "\r\n")),
            1 => out.push_str(&line.replace('\t', "  ")),
            2 => out.push_str(&line.replace('\t', " \t")),
            3 => out.push_str(&line.replacen('\t', "\t\u{85}", 1)),
            4 => out.push_str(&line.replacen('\t', "\t\u{202e}", 1)),
            _ => out.push_str(&line.replacen('\t', "\x07\t", 1)),
        }
    }
    out
}

#[test]
fn fast_and_slow_paths_agree_on_the_corpus() {
    let Some(root) = corpus("fast_and_slow_paths_agree_on_the_corpus") else {
        return;
    };
    let files = files_with_extension(&root, "txt");
    assert!(files.len() >= 227, "{} .txt files", files.len());
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        let name = path.display().to_string();
        assert_paths_agree(&name, &bytes);
        let text = String::from_utf8_lossy(&bytes);
        for how in 0..6 {
            assert_paths_agree(
                &format!("{name} (mangled {how})"),
                mangled(&text, how).as_bytes(),
            );
        }
    }
}
