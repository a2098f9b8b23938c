//! A merged network as FOON text or as foon's JSON document: written whole from a [`Merged`]
//! (with provenance when asked), or a unit at a time as a streaming merge finds its units
//! ([`Stream`], from the text [`Rendered`] while the part was read). Both render each unit the
//! same way, so their bytes are the same.

use super::Merged;
use crate::json;
use crate::model::{FunctionalUnit, Network};
use crate::source::SourceDb;
use rayon::prelude::*;
use std::io::{self, Write};

/// Units are rendered in parts of this many, on all cores.
const PART: usize = 4_096;

/// The formats a merged network is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NetworkFormat {
    /// FOON text, label dialect.
    Text,
    /// foon's JSON subgraph document.
    Json,
}

/// The merged network as FOON text (label dialect), with `# from: FILE:LINE` comments before
/// each unit when `provenance` is set.
pub fn to_text(merged: &Merged, db: &SourceDb, provenance: bool) -> String {
    let mut out = Vec::new();
    write_text(merged, db, provenance, &mut out).expect("writing to memory cannot fail");
    String::from_utf8(out).expect("rendered from UTF-8 text")
}

/// The merged network as foon's JSON document; `sources` per unit when `provenance` is set.
pub fn to_json(merged: &Merged, db: &SourceDb, provenance: bool) -> String {
    let mut out = Vec::new();
    write_json(merged, db, provenance, &mut out).expect("writing to memory cannot fail");
    String::from_utf8(out).expect("serde writes UTF-8")
}

/// Writes [`to_text`] to `out`.
pub fn write_text(
    merged: &Merged,
    db: &SourceDb,
    provenance: bool,
    out: &mut dyn Write,
) -> io::Result<()> {
    out.write_all(TEXT_HEADER)?;
    let network = &merged.network;
    write_in_parts(network.units.len(), out, |units| {
        render_text(
            network,
            units.map(|i| {
                let comments = copies(merged, db, provenance, i)
                    .map(|(file, line)| format!("from: {file}:{line}"))
                    .collect();
                (&network.units[i], comments)
            }),
        )
    })
}

/// Writes [`to_json`] to `out`: exactly what serde_json's pretty printer makes of the whole
/// document, one unit record at a time.
pub fn write_json(
    merged: &Merged,
    db: &SourceDb,
    provenance: bool,
    out: &mut dyn Write,
) -> io::Result<()> {
    let network = &merged.network;
    if network.units.is_empty() {
        return write_empty_json(network, out);
    }
    out.write_all(JSON_HEADER)?;
    write_in_parts(network.units.len(), out, |units| {
        render_json(
            network,
            units.map(|i| {
                let sources = copies(merged, db, provenance, i)
                    .map(|(file, line)| json::SourceRecord {
                        file: file.to_string(),
                        line,
                    })
                    .collect();
                (i, &network.units[i], sources)
            }),
        )
    })?;
    out.write_all(JSON_FOOTER)
}

/// The text of each unit of one part's network, rendered on the thread that read the part:
/// the streaming merge writes the new ones and drops the rest. A unit's text depends only on
/// its labels and states (states in alphabetical order), so it is the same from the part's
/// network as from the merged one.
pub(super) struct Rendered {
    text: Vec<u8>,
    /// Where each unit's text ends in `text`.
    ends: Vec<usize>,
}

impl Rendered {
    /// The units of `network` as text, or as JSON records (without the separator before them,
    /// which depends on their place in the whole document).
    pub(super) fn of(format: NetworkFormat, network: &Network) -> Rendered {
        // About 160 bytes a unit as text and 1,200 as a JSON record: few regrowths.
        let units = network.units.len();
        let (mut text, mut records, mut scratch) = match format {
            NetworkFormat::Text => (String::with_capacity(units * 160), Vec::new(), Vec::new()),
            NetworkFormat::Json => (String::new(), Vec::with_capacity(units * 1_200), Vec::new()),
        };
        let mut ends = Vec::with_capacity(network.units.len());
        let mut cache = crate::output::text::StateCache::default();
        for unit in &network.units {
            match format {
                NetworkFormat::Text => {
                    crate::output::text::write_unit_cached(
                        &mut text,
                        unit,
                        network,
                        &[],
                        &mut cache,
                    );
                    ends.push(text.len());
                }
                NetworkFormat::Json => {
                    let record = json::unit_record(unit, Vec::new(), network);
                    push_record(&mut records, &mut scratch, &record);
                    ends.push(records.len());
                }
            }
        }
        let text = match format {
            NetworkFormat::Text => text.into_bytes(),
            NetworkFormat::Json => records,
        };
        Rendered { text, ends }
    }

    /// The text of unit `index` of the part.
    pub(super) fn unit(&self, index: usize) -> &[u8] {
        let start = index.checked_sub(1).map_or(0, |i| self.ends[i]);
        &self.text[start..self.ends[index]]
    }
}

/// A streaming merge's output: the document's head before the first unit, each unit's text as
/// it is found new, the end. The first failed write is kept, and nothing is written after it.
pub(super) struct Stream<'w> {
    format: NetworkFormat,
    out: &'w mut dyn Write,
    /// Units written so far.
    written: usize,
    failed: Option<io::Error>,
}

impl<'w> Stream<'w> {
    pub(super) fn new(format: NetworkFormat, out: &'w mut dyn Write) -> Stream<'w> {
        Stream {
            format,
            out,
            written: 0,
            failed: None,
        }
    }

    pub(super) fn format(&self) -> NetworkFormat {
        self.format
    }

    /// Writes the next unit's text (from [`Rendered::unit`]).
    pub(super) fn unit(&mut self, text: &[u8]) {
        if self.failed.is_some() {
            return;
        }
        let head: &[&[u8]] = match (self.format, self.written) {
            (NetworkFormat::Text, 0) => &[TEXT_HEADER],
            (NetworkFormat::Text, _) => &[],
            (NetworkFormat::Json, 0) => &[JSON_HEADER, b"    "],
            (NetworkFormat::Json, _) => &[b",\n    "],
        };
        let written = head
            .iter()
            .try_for_each(|head| self.out.write_all(head))
            .and_then(|()| self.out.write_all(text));
        self.written += 1;
        if let Err(error) = written {
            self.failed = Some(error);
        }
    }

    pub(super) fn failed(&self) -> bool {
        self.failed.is_some()
    }

    pub(super) fn take_error(&mut self) -> Option<io::Error> {
        self.failed.take()
    }

    /// Ends the document; an empty network is the whole empty document.
    pub(super) fn finish(&mut self, network: &Network) -> io::Result<()> {
        if let Some(error) = self.failed.take() {
            return Err(error);
        }
        match (self.format, self.written) {
            (NetworkFormat::Text, 0) => self.out.write_all(TEXT_HEADER),
            (NetworkFormat::Text, _) => Ok(()),
            (NetworkFormat::Json, 0) => write_empty_json(network, self.out),
            (NetworkFormat::Json, _) => self.out.write_all(JSON_FOOTER),
        }
    }
}

const TEXT_HEADER: &[u8] = b"//\n";
const JSON_HEADER: &[u8] =
    b"{\n  \"format\": \"foon-subgraph\",\n  \"version\": 1,\n  \"units\": [\n";
const JSON_FOOTER: &[u8] = b"\n  ]\n}\n";

fn write_empty_json(network: &Network, out: &mut dyn Write) -> io::Result<()> {
    let document = json::document_from_units([], network);
    let text = serde_json::to_string_pretty(&document).expect("plain data serializes");
    writeln!(out, "{text}")
}

/// Units as FOON text, each after its comment lines.
fn render_text<'a>(
    network: &Network,
    units: impl Iterator<Item = (&'a FunctionalUnit, Vec<String>)>,
) -> String {
    let (size, _) = units.size_hint();
    let mut text = String::with_capacity(size * 160);
    let mut cache = crate::output::text::StateCache::default();
    for (unit, comments) in units {
        crate::output::text::write_unit_cached(&mut text, unit, network, &comments, &mut cache);
    }
    text
}

/// Units as elements of the document's `units` list (two levels in), each given with its index
/// in the list and its sources.
fn render_json<'a>(
    network: &Network,
    units: impl Iterator<Item = (usize, &'a FunctionalUnit, Vec<json::SourceRecord>)>,
) -> String {
    let (mut text, mut scratch) = (Vec::new(), Vec::new());
    for (i, unit, sources) in units {
        text.extend_from_slice(if i == 0 { b"    " } else { b",\n    " });
        let record = json::unit_record(unit, sources, network);
        push_record(&mut text, &mut scratch, &record);
    }
    String::from_utf8(text).expect("serde writes UTF-8")
}

/// Appends `record` as serde_json's pretty printer writes it, with four more spaces after each
/// line break: an element of the document's `units` list, two levels in. The printer breaks
/// lines only between values (a line break in a label is written escaped, `\n`). `scratch` is
/// a buffer kept across calls.
fn push_record(out: &mut Vec<u8>, scratch: &mut Vec<u8>, record: &json::UnitRecord) {
    scratch.clear();
    serde_json::to_writer_pretty(&mut *scratch, record).expect("plain data serializes");
    let mut from = 0;
    for at in memchr::memchr_iter(b'\n', scratch) {
        out.extend_from_slice(&scratch[from..=at]);
        out.extend_from_slice(b"    ");
        from = at + 1;
    }
    out.extend_from_slice(&scratch[from..]);
}

/// The copies of unit `i` as `(file name, line)`, or none when provenance is not wanted.
fn copies<'a>(
    merged: &'a Merged,
    db: &'a SourceDb,
    provenance: bool,
    i: usize,
) -> impl Iterator<Item = (&'a str, u32)> + 'a {
    let copies = if provenance {
        merged.sources.get(i)
    } else {
        &[]
    };
    copies
        .iter()
        .map(|p| (db.get(p.file).name.as_str(), p.line))
}

/// Renders `0..count` in parts of a few thousand, a batch of parts in parallel, and writes each
/// batch while the next is rendered: a merged network can be a million units, and its output is
/// never whole in memory (two batches at most). A failed write stops the rendering.
fn write_in_parts(
    count: usize,
    out: &mut dyn Write,
    render: impl Fn(std::ops::Range<usize>) -> String + Sync,
) -> io::Result<()> {
    let batch = PART * 4 * rayon::current_num_threads().max(1);
    let render = &render;
    let render_batch = move |start: usize| -> Vec<String> {
        let end = (start + batch).min(count);
        (start..end)
            .step_by(PART)
            .collect::<Vec<usize>>()
            .into_par_iter()
            .map(|from| render(from..(from + PART).min(end)))
            .collect()
    };
    let mut ready: Vec<String> = Vec::new();
    let starts = (0..count).step_by(batch).map(Some).chain([None]);
    for start in starts {
        let (next, written) = std::thread::scope(|scope| {
            let next = scope.spawn(move || start.map_or_else(Vec::new, render_batch));
            let written = ready
                .iter()
                .try_for_each(|part| out.write_all(part.as_bytes()));
            // A panic while rendering is a bug: passed on as it is.
            let next = next
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
            (next, written)
        });
        written?;
        ready = next;
    }
    Ok(())
}
