//! The machine-readable lint report (`--format json`, schema in `schema/lint-report.schema.json`).

use crate::diagnostic::{Diagnostic, Summary};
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
}

#[derive(Debug, Serialize)]
pub struct SummaryRecord {
    pub files: usize,
    pub errors: usize,
    pub warnings: usize,
}

pub fn report<'a>(db: &'a SourceDb, diagnostics: &'a [Diagnostic], summary: Summary) -> Report<'a> {
    let diagnostics = diagnostics
        .iter()
        .map(|d| {
            let source = db.get(d.file);
            let (line, column) = source.line_col(d.span.start as usize);
            let (end_line, end_column) = source.line_col(d.span.end as usize);
            DiagnosticRecord {
                code: d.code,
                severity: d.severity.as_str(),
                message: &d.message,
                file: &source.name,
                line,
                column,
                end_line,
                end_column,
                help: d.help.as_deref(),
                notes: d.notes.iter().map(String::as_str).collect(),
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
    serde_json::to_string_pretty(&report(db, diagnostics, summary)).expect("plain data serializes")
}
