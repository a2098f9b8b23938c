//! `--format sarif`: a SARIF 2.1.0 log (the OASIS standard that code-scanning services such as
//! GitHub's read). One run: the tool with every rule of the registry, then one result per
//! diagnostic with its place, secondary places (`relatedLocations`) and fix.
//!
//! Columns count Unicode code points (`columnKind: unicodeCodePoints`), as every other foon
//! output does, not SARIF's default of UTF-16 code units; lines and columns are 1-based and
//! `endColumn` is one past the last character.

use super::full_message::full_message;
use super::json_report::applicability;
use super::positions::{Positions, Region};
use super::rule_docs;
use crate::diagnostic::{Diagnostic, Severity};
use crate::lint::registry::{self, RULES, Rule};
use crate::source::SourceDb;
use percent_encoding::{AsciiSet, CONTROLS, utf8_percent_encode};
use serde::Serialize;

/// The schema the log declares (the OASIS errata 01 text of SARIF 2.1.0).
pub const SCHEMA: &str =
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json";

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Log {
    #[serde(rename = "$schema")]
    schema: &'static str,
    version: &'static str,
    runs: Vec<Run>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Run {
    tool: Tool,
    column_kind: &'static str,
    results: Vec<SarifResult>,
}

#[derive(Serialize)]
struct Tool {
    driver: Driver,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Driver {
    name: &'static str,
    version: &'static str,
    rules: Vec<ReportingDescriptor>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ReportingDescriptor {
    id: &'static str,
    name: &'static str,
    short_description: Text,
    full_description: Text,
    help: Help,
    #[serde(skip_serializing_if = "Option::is_none")]
    help_uri: Option<String>,
    default_configuration: Configuration,
}

#[derive(Serialize)]
struct Text {
    text: String,
}

#[derive(Serialize)]
struct Help {
    text: String,
    markdown: String,
}

#[derive(Serialize)]
struct Configuration {
    level: &'static str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct SarifResult {
    rule_id: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    rule_index: Option<usize>,
    level: &'static str,
    message: Text,
    locations: Vec<Location>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    related_locations: Vec<Location>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    fixes: Vec<SarifFix>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Location {
    #[serde(skip_serializing_if = "Option::is_none")]
    id: Option<usize>,
    physical_location: PhysicalLocation,
    #[serde(skip_serializing_if = "Option::is_none")]
    message: Option<Text>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PhysicalLocation {
    artifact_location: ArtifactLocation,
    region: SarifRegion,
}

#[derive(Serialize)]
struct ArtifactLocation {
    uri: String,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct SarifRegion {
    start_line: usize,
    start_column: usize,
    end_line: usize,
    end_column: usize,
}

impl From<Region> for SarifRegion {
    fn from(r: Region) -> SarifRegion {
        SarifRegion {
            start_line: r.line,
            start_column: r.column,
            end_line: r.end_line,
            end_column: r.end_column,
        }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct SarifFix {
    description: Text,
    artifact_changes: Vec<ArtifactChange>,
    /// `applicability`: `safe` or `unsafe`, as in the JSON report (SARIF has no field for it).
    properties: FixProperties,
}

#[derive(Serialize)]
struct FixProperties {
    applicability: &'static str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ArtifactChange {
    artifact_location: ArtifactLocation,
    replacements: Vec<Replacement>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Replacement {
    deleted_region: SarifRegion,
    inserted_content: Text,
}

fn level(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Info => "note",
    }
}

/// What a URI may not hold unescaped (RFC 3986): controls, space, and the delimiters that would
/// end the path or change its meaning. `/` stays: it separates the path's segments.
const PATH: &AsciiSet = &CONTROLS
    .add(b' ')
    .add(b'"')
    .add(b'#')
    .add(b'%')
    .add(b'<')
    .add(b'>')
    .add(b'?')
    .add(b'[')
    .add(b'\\')
    .add(b']')
    .add(b'^')
    .add(b'`')
    .add(b'{')
    .add(b'|')
    .add(b'}')
    .add(0x7f);

/// The URI of a file as it was named: a relative path stays a relative reference (code-scanning
/// services resolve it against the repository root), an absolute one becomes a `file:` URI.
pub fn artifact_uri(name: &str) -> String {
    let encoded = utf8_percent_encode(name, PATH).to_string();
    if name.starts_with('/') {
        format!("file://{encoded}")
    } else {
        encoded
    }
}

fn descriptor(rule: &Rule, docs_url: Option<&str>) -> ReportingDescriptor {
    ReportingDescriptor {
        id: rule.code,
        name: rule.name,
        short_description: Text {
            text: rule.summary.to_string(),
        },
        full_description: Text {
            text: rule.explanation.to_string(),
        },
        help: Help {
            text: format!("{}\n\n{}", rule.summary, rule.explanation),
            markdown: registry::explain(rule),
        },
        help_uri: docs_url.and_then(|base| rule_docs::link(Some(base), rule.code)),
        default_configuration: Configuration {
            level: level(rule.severity),
        },
    }
}

/// The log. `docs_url` is the absolute address of docs/rules.md; the rules get a `helpUri` only
/// with it (SARIF wants an absolute URI there), and carry their whole documentation in `help`
/// in any case.
pub fn log(db: &SourceDb, diagnostics: &[Diagnostic], docs_url: Option<&str>) -> Log {
    let mut positions = Positions::new(db);
    let uri = |file| artifact_uri(&db.get(file).name);
    let results = diagnostics
        .iter()
        .map(|d| {
            let region = positions.primary(d);
            let related_locations = d
                .secondary
                .iter()
                .enumerate()
                .map(|(i, label)| Location {
                    id: Some(i),
                    physical_location: PhysicalLocation {
                        artifact_location: ArtifactLocation {
                            uri: uri(label.file),
                        },
                        region: positions.other(label.file, label.span).into(),
                    },
                    message: Some(Text {
                        text: label.message.clone(),
                    }),
                })
                .collect();
            let fixes = d
                .fix
                .iter()
                .map(|fix| SarifFix {
                    description: Text {
                        text: fix.title.clone(),
                    },
                    artifact_changes: vec![ArtifactChange {
                        artifact_location: ArtifactLocation { uri: uri(d.file) },
                        replacements: fix
                            .edits
                            .iter()
                            .map(|edit| Replacement {
                                deleted_region: positions.other(d.file, edit.span).into(),
                                inserted_content: Text {
                                    text: edit.replacement.clone(),
                                },
                            })
                            .collect(),
                    }],
                    properties: FixProperties {
                        applicability: applicability(fix.applicability),
                    },
                })
                .collect();
            let rule_index = RULES.iter().position(|r| r.code == d.code());
            SarifResult {
                rule_id: rule_index.map_or(d.code(), |i| RULES[i].code),
                rule_index,
                level: level(d.severity),
                message: Text {
                    text: full_message(d),
                },
                locations: vec![Location {
                    id: None,
                    physical_location: PhysicalLocation {
                        artifact_location: ArtifactLocation { uri: uri(d.file) },
                        region: region.into(),
                    },
                    message: None,
                }],
                related_locations,
                fixes,
            }
        })
        .collect();
    Log {
        schema: SCHEMA,
        version: "2.1.0",
        runs: vec![Run {
            tool: Tool {
                driver: Driver {
                    name: "foon",
                    version: env!("CARGO_PKG_VERSION"),
                    rules: RULES.iter().map(|r| descriptor(r, docs_url)).collect(),
                },
            },
            column_kind: "unicodeCodePoints",
            results,
        }],
    }
}

pub fn to_string(db: &SourceDb, diagnostics: &[Diagnostic], docs_url: Option<&str>) -> String {
    serde_json::to_string_pretty(&log(db, diagnostics, docs_url)).expect("plain data serializes")
}

/// [`to_string`] written to `out` as it is made.
pub fn write(
    out: &mut dyn std::io::Write,
    db: &SourceDb,
    diagnostics: &[Diagnostic],
    docs_url: Option<&str>,
) -> std::io::Result<()> {
    serde_json::to_writer_pretty(out, &log(db, diagnostics, docs_url)).map_err(std::io::Error::from)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_become_uri_references() {
        assert_eq!(artifact_uri("dir/a b#1.txt"), "dir/a%20b%231.txt");
        assert_eq!(artifact_uri("/tmp/é.txt"), "file:///tmp/%C3%A9.txt");
        assert_eq!(artifact_uri("<stdin>"), "%3Cstdin%3E");
    }
}
