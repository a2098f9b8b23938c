//! JSON: the shapes foon reads (its own subgraph document, the public subgraph list, foon_api's
//! `functional_units`, kitchen and goal lists) and the subgraph document it writes.

pub mod convert;
mod layout;
pub mod lower;
pub mod objects;
pub mod positions;
mod probe;
pub mod records;
mod unit_places;

pub use convert::{document_from_units, object_from_record, unit_record, units_from_document};
pub use records::*;

use crate::diagnostic::Diagnostic;
use crate::model::{FunctionalUnit, Network};
use crate::rule::{Rule, declare_rule};
use crate::source::{FileId, Source, Span};
use serde::de::DeserializeOwned;
use serde_json::Value;

/// The JSON shapes foon knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// `{"format": "foon-subgraph", "version": 1, "units": [...]}`
    Subgraph,
    /// `[{"input_nodes": [...], "motion_node": "...", "output_nodes": [...]}]`
    PublicList,
    /// `{"functional_units": [...]}`
    FoonApi,
    /// `[{"label", "states", "ingredients", "container"}]`: a kitchen or a goal list.
    Objects,
}

pub const EXPECTED_SHAPES: &str = "a foon subgraph `{\"format\": \"foon-subgraph\", \"units\": [...]}`, \
a public subgraph list `[{\"input_nodes\", \"motion_node\", \"output_nodes\"}]`, \
a foon_api document `{\"functional_units\": [...]}`, \
or a kitchen/goal list `[{\"label\", \"states\", \"ingredients\", \"container\"}]`";

/// What a JSON file held.
#[derive(Debug, Clone)]
pub enum JsonContent {
    Units(Vec<FunctionalUnit>),
    Objects(Vec<ObjectRecord>),
}

/// Which shape a parsed value has, judged by its keys.
pub fn detect(value: &Value) -> Option<Shape> {
    match value {
        Value::Object(map)
            if map.get("format").and_then(Value::as_str) == Some(SUBGRAPH_FORMAT) =>
        {
            Some(Shape::Subgraph)
        }
        Value::Object(map) if map.contains_key("functional_units") => Some(Shape::FoonApi),
        Value::Array(items) => match items.first() {
            None => Some(Shape::Objects),
            Some(Value::Object(first))
                if first.contains_key("input_nodes") || first.contains_key("motion_node") =>
            {
                Some(Shape::PublicList)
            }
            Some(Value::Object(first)) if first.contains_key("label") => Some(Shape::Objects),
            _ => None,
        },
        _ => None,
    }
}

/// The document's first character (after a byte-order mark), for findings about all of it.
fn first_char(source: &Source) -> Span {
    let (_, bom) = without_bom(&source.text);
    let end = source
        .text
        .ceil_char_boundary((bom + 1).min(source.text.len()));
    Span::new(bom.min(end), end)
}

/// The text after a byte-order mark, and the mark's length (0 without one).
pub fn without_bom(text: &str) -> (&str, usize) {
    match text.strip_prefix('\u{feff}') {
        Some(rest) => (rest, text.len() - rest.len()),
        None => (text, 0),
    }
}

/// Reads a JSON source of any known shape. Units are added to `network`.
pub fn read(
    source: &Source,
    file: FileId,
    network: &mut Network,
) -> Result<JsonContent, Diagnostic> {
    read_shape(source, file, network).map(|(_, content)| content)
}

/// [`read`], also telling the shape.
pub fn read_shape(
    source: &Source,
    file: FileId,
    network: &mut Network,
) -> Result<(Shape, JsonContent), Diagnostic> {
    let (text, _) = without_bom(&source.text);
    // A document that opens as an object is most likely foon's own subgraph, and a merged
    // network in it can be a gigabyte: read as one first, it is parsed once, not twice. When
    // that fails the document is probed as any other, so every error is the one it would be.
    if text.trim_start().starts_with('{')
        && let Ok(document) = serde_json::from_str::<SubgraphDocument>(text)
        && document.format == SUBGRAPH_FORMAT
    {
        return subgraph(document, source, file, network).map(|c| (Shape::Subgraph, c));
    }
    read_probed(source, file, network)
}

/// [`read_shape`] by the shape the whole document is probed to have.
fn read_probed(
    source: &Source,
    file: FileId,
    network: &mut Network,
) -> Result<(Shape, JsonContent), Diagnostic> {
    let (text, _) = without_bom(&source.text);
    let probe: probe::Probe =
        serde_json::from_str(text).map_err(|e| error(&F801, source, file, &e, "invalid JSON"))?;
    let Some(shape) = probe.0 else {
        let span = first_char(source);
        return Err(
            Diagnostic::new(&F802, file, span, "JSON of no shape foon reads")
                .with_label("this document")
                .with_note(format!("expected {EXPECTED_SHAPES}")),
        );
    };
    let content = match shape {
        Shape::Objects => JsonContent::Objects(typed(source, file, "kitchen/goal list")?),
        Shape::PublicList => {
            let units: Vec<PublicUnit> = typed(source, file, "public subgraph list")?;
            JsonContent::Units(convert::units_from_public(&units, file, network))
        }
        Shape::Subgraph => {
            let document: SubgraphDocument = typed(source, file, "foon subgraph")?;
            subgraph(document, source, file, network)?
        }
        Shape::FoonApi => {
            let document: FoonApiDocument = typed(source, file, "foon_api document")?;
            JsonContent::Units(convert::units_from_foon_api(&document, file, network))
        }
    };
    Ok((shape, content))
}

/// The units of a subgraph document that matched its schema.
fn subgraph(
    document: SubgraphDocument,
    source: &Source,
    file: FileId,
    network: &mut Network,
) -> Result<JsonContent, Diagnostic> {
    if document.version != 1 {
        return Err(Diagnostic::new(
            &F803,
            file,
            first_char(source),
            format!("subgraph version {} is not supported", document.version),
        )
        .with_note("this foon reads version 1"));
    }
    convert::units_from_document(&document, file, network)
        .map(JsonContent::Units)
        .map_err(|message| Diagnostic::new(&F803, file, first_char(source), message))
}

/// The diagnostics of a JSON file: syntax, shape, schema, and for subgraphs every rule text
/// gets (see [`lower`]).
pub fn lint(source: &Source, file: FileId) -> Vec<Diagnostic> {
    match lower::check_json(
        source,
        file,
        None,
        &crate::lint::LintOptions::default(),
        None,
    ) {
        lower::JsonLinted::Objects(d) => d,
        lower::JsonLinted::Units(linted) => linted.diagnostics,
        lower::JsonLinted::Unreadable(d) => vec![d],
    }
}

fn typed<T: DeserializeOwned>(source: &Source, file: FileId, shape: &str) -> Result<T, Diagnostic> {
    serde_json::from_str(without_bom(&source.text).0).map_err(|e| {
        error(
            &F803,
            source,
            file,
            &e,
            &format!("does not match the {shape} schema"),
        )
        .with_note(format!("read as a {shape}: see schema/ for its fields"))
    })
}

fn error(
    rule: &'static Rule,
    source: &Source,
    file: FileId,
    e: &serde_json::Error,
    what: &str,
) -> Diagnostic {
    // serde_json's column is 1-based and names the character where it stopped; a byte-order
    // mark it never saw is one more character on the first line.
    let bom = usize::from(without_bom(&source.text).1 > 0 && e.line() == 1);
    let start = source
        .offset_of(e.line(), e.column().max(1) + bom)
        .min(source.text.len());
    let end = (start + 1).min(source.text.len()).max(start);
    let span = Span::new(
        source.text.floor_char_boundary(start),
        source.text.ceil_char_boundary(end),
    );
    let message = e.to_string();
    let detail = message
        .split(" at line ")
        .next()
        .unwrap_or(&message)
        .to_string();
    Diagnostic::new(rule, file, span, format!("{what}: {detail}")).with_label(detail)
}

// The rules reported here.

declare_rule! {
    F801 {
        name: "json-syntax",
        family: Json,
        severity: Error,
        fix: None,
        summary: "A `.json` file is not valid JSON.",
        explanation: "The position given is where the JSON parser stopped.",
        bad: "[{\"label\": \"egg\",}]\n",
        good: "[{\"label\": \"egg\"}]\n",
    }
}

declare_rule! {
    F802 {
        name: "json-unknown-shape",
        family: Json,
        severity: Error,
        fix: None,
        summary: "A `.json` file is valid JSON but of no shape foon reads.",
        explanation: "foon reads: its own subgraph shape (`{\"format\": \"foon-subgraph\", \"units\": [...]}`), the public subgraph list (`[{\"input_nodes\", \"motion_node\", \"output_nodes\"}]`), foon_api's `{\"functional_units\": [...]}`, and kitchen or goal lists (`[{\"label\", \"states\", \"ingredients\", \"container\"}]`).",
        bad: "{\"recipe\": \"pancakes\"}\n",
        good: "[{\"label\": \"egg\", \"states\": [\"whole\"], \"ingredients\": [], \"container\": null}]\n",
    }
}

declare_rule! {
    F803 {
        name: "json-schema",
        family: Json,
        severity: Error,
        fix: None,
        summary: "A `.json` file of a known shape breaks its schema: a missing field, a wrong type, an unknown field.",
        explanation: "The schemas are in `schema/`. The position given is where the value that breaks it ends.",
        bad: "[{\"label\": \"egg\", \"states\": \"whole\"}]\n",
        good: "[{\"label\": \"egg\", \"states\": [\"whole\"], \"ingredients\": [], \"container\": null}]\n",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reading a document as a subgraph first gives what probing it first gives, on documents
    /// that are subgraphs, nearly subgraphs or other shapes that open as an object.
    #[test]
    fn the_subgraph_first_read_agrees_with_the_probed_one() {
        let unit = r#"{"inputs": [{"label": "egg", "moves": true, "states": [{"name": "whole"}]}], "motion": {"label": "crack"}, "outputs": [{"label": "egg", "states": [{"name": "cracked"}]}]}"#;
        let documents = [
            format!(r#"{{"format": "foon-subgraph", "version": 1, "units": [{unit}]}}"#),
            format!(
                "\u{feff}  \n{}",
                format_args!(r#"{{"format": "foon-subgraph", "version": 1, "units": [{unit}]}}"#)
            ),
            format!(r#"{{"format": "foon-subgraph", "version": 2, "units": [{unit}]}}"#),
            format!(
                r#"{{"format": "foon-subgraph", "version": 1, "units": [{unit}], "extra": 1}}"#
            ),
            format!(r#"{{"format": "other", "version": 1, "units": [{unit}]}}"#),
            format!(
                r#"{{"format": "other", "format": "foon-subgraph", "version": 1, "units": [{unit}]}}"#
            ),
            format!(
                r#"{{"format": "foon-subgraph", "format": "other", "version": 1, "units": [{unit}]}}"#
            ),
            format!(
                r#"{{"format": "foon-subgraph", "version": 1, "units": [{unit}, {{"inputs": 3}}]}}"#
            ),
            format!(r#"{{"format": "foon-subgraph", "version": 1, "units": [{unit}]"#),
            format!(r#"{{"format": "foon-subgraph", "version": 1, "units": [{unit}]}} x"#),
            r#"{"functional_units": []}"#.to_string(),
            r#"{"recipe": "pancakes"}"#.to_string(),
            r#"{"format": "foon-subgraph", "version": 1, "units": []}"#.to_string(),
        ];
        for text in &documents {
            let source = Source::new("d.json", text.clone());
            let read = |first: bool| {
                let mut network = Network::new();
                let result = if first {
                    read_shape(&source, FileId(0), &mut network)
                } else {
                    read_probed(&source, FileId(0), &mut network)
                };
                format!("{result:?} {:?}", network.units)
            };
            assert_eq!(read(true), read(false), "{text}");
        }
        // The fast path is taken: the valid documents are read.
        for text in [&documents[0], &documents[1]] {
            let source = Source::new("d.json", text.clone());
            let mut network = Network::new();
            let read = read_shape(&source, FileId(0), &mut network);
            assert!(
                matches!(read, Ok((Shape::Subgraph, JsonContent::Units(ref u))) if u.len() == 1),
                "{read:?}"
            );
        }
    }
}
