//! The machine-readable lint report (`--format json`, schema in `schema/lint-report.schema.json`).

use super::positions::{Positions, Region};
use super::rule_docs;
use crate::diagnostic::{Applicability, Diagnostic, Summary};
use crate::source::SourceDb;
use serde::Serialize;

#[derive(Debug, Serialize)]
pub struct Report<'a> {
    pub diagnostics: Vec<DiagnosticRecord<'a>>,
    pub summary: SummaryRecord,
}

#[derive(Debug, Serialize)]
pub struct DiagnosticRecord<'a> {
    pub code: &'a str,
    /// The rule's name (`missing-separator`), as `foon explain` also takes it.
    pub name: &'a str,
    pub severity: &'a str,
    pub message: &'a str,
    pub file: &'a str,
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub help: Option<&'a str>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<&'a str>,
    /// Other places that explain this one ("first defined here").
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub related: Vec<RelatedRecord<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fix: Option<FixRecord<'a>>,
    /// The rule's documentation: docs/rules.md with the rule's anchor.
    pub doc_url: String,
}

#[derive(Debug, Serialize)]
pub struct RelatedRecord<'a> {
    pub file: &'a str,
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
    pub message: &'a str,
}

#[derive(Debug, Serialize)]
pub struct FixRecord<'a> {
    pub title: &'a str,
    /// `safe`: keeps the meaning the author evidently intended; `unsafe`: may change it.
    pub applicability: &'static str,
    pub edits: Vec<EditRecord<'a>>,
}

/// The text from (line, column) up to (end_line, end_column) becomes `replacement`, in the
/// diagnostic's file; an empty range inserts.
#[derive(Debug, Serialize)]
pub struct EditRecord<'a> {
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
    pub replacement: &'a str,
}

#[derive(Debug, Serialize)]
pub struct SummaryRecord {
    pub files: usize,
    pub errors: usize,
    pub warnings: usize,
}

pub fn applicability(applicability: Applicability) -> &'static str {
    match applicability {
        Applicability::Safe => "safe",
        Applicability::Unsafe => "unsafe",
    }
}

/// The report; `docs_url` is the address of docs/rules.md the doc links start from (the
/// page's path in foon's source tree when `None`).
pub fn report<'a>(
    db: &'a SourceDb,
    diagnostics: &'a [Diagnostic],
    summary: Summary,
    docs_url: Option<&str>,
) -> Report<'a> {
    let mut positions = Positions::new(db);
    let diagnostics = diagnostics
        .iter()
        .map(|d| {
            let Region {
                line,
                column,
                end_line,
                end_column,
            } = positions.primary(d);
            let related = d
                .secondary
                .iter()
                .map(|label| {
                    let region = positions.other(label.file, label.span);
                    RelatedRecord {
                        file: &db.get(label.file).name,
                        line: region.line,
                        column: region.column,
                        end_line: region.end_line,
                        end_column: region.end_column,
                        message: &label.message,
                    }
                })
                .collect();
            let fix = d.fix.as_ref().map(|fix| FixRecord {
                title: &fix.title,
                applicability: applicability(fix.applicability),
                edits: fix
                    .edits
                    .iter()
                    .map(|edit| {
                        let region = positions.other(d.file, edit.span);
                        EditRecord {
                            line: region.line,
                            column: region.column,
                            end_line: region.end_line,
                            end_column: region.end_column,
                            replacement: &edit.replacement,
                        }
                    })
                    .collect(),
            });
            DiagnosticRecord {
                code: d.code(),
                name: d.rule.name,
                severity: d.severity.as_str(),
                message: &d.message,
                file: &db.get(d.file).name,
                line,
                column,
                end_line,
                end_column,
                help: d.help.as_deref(),
                notes: d.notes.iter().map(String::as_str).collect(),
                related,
                fix,
                doc_url: rule_docs::link(docs_url, d.code()).unwrap_or_default(),
            }
        })
        .collect();
    let summary = SummaryRecord {
        files: summary.files,
        errors: summary.errors,
        warnings: summary.warnings,
    };
    Report {
        diagnostics,
        summary,
    }
}

pub fn to_string(db: &SourceDb, diagnostics: &[Diagnostic], summary: Summary) -> String {
    to_string_with(db, diagnostics, summary, None)
}

pub fn to_string_with(
    db: &SourceDb,
    diagnostics: &[Diagnostic],
    summary: Summary,
    docs_url: Option<&str>,
) -> String {
    serde_json::to_string_pretty(&report(db, diagnostics, summary, docs_url))
        .expect("plain data serializes")
}

/// [`to_string_with`] written to `out` as it is made, for a report too large to hold twice.
pub fn write_with(
    out: &mut dyn std::io::Write,
    db: &SourceDb,
    diagnostics: &[Diagnostic],
    summary: Summary,
    docs_url: Option<&str>,
) -> std::io::Result<()> {
    serde_json::to_writer_pretty(out, &report(db, diagnostics, summary, docs_url))
        .map_err(std::io::Error::from)
}
