//! The lint report in the format asked for: one entry point the CLI calls for every format but
//! the human one (which writes to a coloured terminal stream as it goes).

use super::{concise, github, json_report, sarif, statistics};
use crate::diagnostic::{Diagnostic, Summary};
use crate::source::SourceDb;

/// The machine-readable formats of a lint report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineFormat {
    /// foon's JSON report (`schema/lint-report.schema.json`).
    Json,
    /// `file:line:col: severity[CODE] message`, one line each.
    Concise,
    /// GitHub Actions workflow commands.
    Github,
    /// SARIF 2.1.0.
    Sarif,
}

/// How a report is written, beyond its format.
#[derive(Debug, Clone, Copy, Default)]
pub struct ReportOptions<'a> {
    /// The address of docs/rules.md for the doc links (JSON `doc_url`, SARIF `helpUri`).
    pub docs_url: Option<&'a str>,
}

/// The whole report as the text printed on stdout, ending in a line break.
pub fn render(
    format: MachineFormat,
    db: &SourceDb,
    diagnostics: &[Diagnostic],
    summary: &Summary,
    options: ReportOptions,
) -> String {
    let mut out = Vec::new();
    write(&mut out, format, db, diagnostics, summary, options).expect("a Vec takes every write");
    String::from_utf8(out).expect("reports are UTF-8")
}

/// [`render`] written to `out`: the JSON formats as they are made (the JSON report of a large
/// network's findings is a few hundred MB, not worth holding as one string before it is
/// printed). `out` should be buffered.
pub fn write(
    out: &mut dyn std::io::Write,
    format: MachineFormat,
    db: &SourceDb,
    diagnostics: &[Diagnostic],
    summary: &Summary,
    options: ReportOptions,
) -> std::io::Result<()> {
    match format {
        MachineFormat::Json => {
            json_report::write_with(out, db, diagnostics, *summary, options.docs_url)?;
            out.write_all(b"\n")
        }
        MachineFormat::Concise => {
            out.write_all(concise::to_string(db, diagnostics, summary).as_bytes())
        }
        MachineFormat::Github => out.write_all(github::to_string(db, diagnostics).as_bytes()),
        MachineFormat::Sarif => {
            sarif::write(out, db, diagnostics, options.docs_url)?;
            out.write_all(b"\n")
        }
    }
}

/// `--statistics`: the counts per code, as JSON with `--format json`, else as a table followed
/// by the summary line.
pub fn render_statistics(json: bool, diagnostics: &[Diagnostic], summary: &Summary) -> String {
    let counts = statistics::count(diagnostics);
    if json {
        statistics::to_json(&counts) + "\n"
    } else {
        statistics::to_text(&counts) + &super::human::summary_line(summary) + "\n"
    }
}
