//! `foon fmt` is idempotent and keeps a file clean: formatting the canonical text again changes
//! nothing, and the canonical text of a file that parsed without errors parses without errors.

#![no_main]

use foon::diagnostic::Severity;
use foon::source::{FileId, Source};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let source = Source::from_bytes("fuzz.txt", data);
    let Ok(formatted) = foon::format_source(&source, FileId(0)) else {
        return;
    };
    let again = Source::new("fuzz.txt", formatted.as_str());
    let errors: Vec<_> = foon::parse(&again, FileId(0))
        .diagnostics
        .into_iter()
        .filter(|d| d.severity == Severity::Error)
        .collect();
    assert!(
        errors.is_empty(),
        "the canonical text has parse errors: {errors:?}\n{formatted:?}"
    );
    let twice = foon::format_source(&again, FileId(0)).expect("checked above");
    assert_eq!(twice, formatted, "fmt is not idempotent");
});
