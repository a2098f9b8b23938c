//! `foon fmt`: the canonical text of a file, refused when the file does not parse cleanly (a
//! formatter must never guess at what a broken line meant).

use crate::diagnostic::{Diagnostic, Severity};
use crate::source::{FileId, Source};
use crate::syntax;

/// The canonical text, or the parse errors that prevent formatting.
pub fn format_source(source: &Source, file: FileId) -> Result<String, Vec<Diagnostic>> {
    let parsed = syntax::parse(source, file);
    let errors: Vec<Diagnostic> = parsed
        .diagnostics
        .into_iter()
        .filter(|d| d.severity == Severity::Error)
        .collect();
    if !errors.is_empty() {
        return Err(errors);
    }
    Ok(syntax::format_canonical(&parsed.file, source))
}
