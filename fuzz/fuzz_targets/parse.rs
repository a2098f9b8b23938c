//! Any bytes: reading, parsing, linting and formatting never panic, and the lossless printer
//! gives back exactly the text that was read.

#![no_main]

use foon::source::{FileId, Source, SourceDb};
use foon::syntax::print_lossless;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let source = Source::from_bytes("fuzz.txt", data);
    let parsed = foon::parse(&source, FileId(0));
    assert_eq!(
        print_lossless(&parsed.file, &source),
        source.text,
        "lossless round trip"
    );
    for diagnostic in &parsed.diagnostics {
        assert!(
            diagnostic.span.end as usize <= source.text.len(),
            "span past the end: {diagnostic:?}"
        );
        assert!(
            source.text.is_char_boundary(diagnostic.span.start as usize)
                && source.text.is_char_boundary(diagnostic.span.end as usize)
        );
    }
    let _ = foon::format_source(&source, FileId(0));
    let mut db = SourceDb::new();
    db.add(source);
    let report = foon::lint::lint(&db);
    let text = &db.get(FileId(0)).text;
    for diagnostic in &report.diagnostics {
        assert!(
            diagnostic.span.end as usize <= text.len(),
            "span past the end: {diagnostic:?}"
        );
    }
});
