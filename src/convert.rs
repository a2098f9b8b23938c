//! `foon convert`: one subgraph between FOON text and foon's JSON document.

use crate::diagnostic::{Diagnostic, refuse_errors};
use crate::json;
use crate::json::F802;
use crate::model::{Network, lower_file};
use crate::source::{FileId, Source, Span};
use crate::{lint, syntax};

/// Converts `source` to JSON (`to_json`) or to FOON text. Refuses input with lint errors.
pub fn convert(source: &Source, file: FileId, to_json: bool) -> Result<String, Vec<Diagnostic>> {
    let mut network = Network::new();
    let units = if crate::FileKind::of(source) == crate::FileKind::Json {
        // Checked as the text it stands for: what lint refuses is not converted.
        use crate::json::lower::{JsonLinted, check_json};
        let options = lint::LintOptions::default();
        match check_json(source, file, Some(&mut network), &options, None) {
            JsonLinted::Units(linted) => {
                refuse_errors(linted.diagnostics)?;
                std::mem::take(&mut network.units)
            }
            JsonLinted::Objects(_) => {
                let d = Diagnostic::new(
                    &F802,
                    file,
                    Span::new(0, 0),
                    "a kitchen or goal list is not a subgraph",
                )
                .with_note("convert reads subgraphs: FOON text or a subgraph JSON document");
                return Err(vec![d]);
            }
            JsonLinted::Unreadable(d) => return Err(vec![d]),
        }
    } else {
        let (diagnostics, _) = lint::lint_text(source, file, &mut Network::new());
        refuse_errors(diagnostics)?;
        let parsed = syntax::parse(source, file);
        lower_file(&parsed.file, source, file, &mut network);
        std::mem::take(&mut network.units)
    };
    if to_json {
        let lines = units.iter().map(|u| {
            vec![json::SourceRecord {
                file: source.name.clone(),
                line: u.origin.line,
            }]
        });
        let document = json::document_from_units(units.iter().zip(lines), &network);
        Ok(serde_json::to_string_pretty(&document).expect("plain data serializes") + "\n")
    } else {
        Ok(crate::output::text::write_units(
            &[],
            units.iter().map(|u| (u, Vec::new())),
            &network,
        ))
    }
}
