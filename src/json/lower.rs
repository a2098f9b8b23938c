//! JSON subgraphs checked like text. Each unit of a JSON document is written as the FOON text it
//! stands for, that text goes through the same parser and rules as a `.txt` file, and every
//! position is mapped back to the JSON record the line came from. So every unit, object and
//! value rule, including rules added later, runs on JSON too, with no JSON-specific copy.
//!
//! A value that FOON text cannot hold (a newline, TAB or control character; a bracket or brace
//! in a related object or ingredient; a comma inside an ingredient or related object; a
//! `*` ending a motion; a state name without a value that text reads as one with a related
//! value; a category without a moves flag) is an error of its own (F804), and its unit is not written as text: the text
//! would say something else than the JSON does.
//!
//! A subgraph document larger than a part is read in chunks of its unit records on all cores
//! ([`super::layout`] finds them; [`super::unit_places`] finds the places a record's lines stand
//! for); a smaller one, or one that does not read, whole.
//!
//! Linear in the document: one scan for the records, one serde pass and one walk per record,
//! the text rules' own cost.

use super::positions::{Positions, Step, locate};
use super::unit_places::{ObjectPlaces, UnitPlaces};
use super::{JsonContent, Shape};
use crate::diagnostic::Diagnostic;
use crate::lint::vocabulary::Vocabulary;
use crate::lint::{LintOptions, LintedFile, LintedUnit};
use crate::model::{FunctionalUnit, Network, Relation};
use crate::rule::declare_rule;
use crate::source::{FileId, Source, Span};
use crate::syntax::rules::F108;

/// What checking a JSON file gives.
#[derive(Debug)]
pub enum JsonLinted {
    /// A kitchen or goal list (not a subgraph), with its diagnostics.
    Objects(Vec<Diagnostic>),
    /// A subgraph: its units lowered into the caller's network, as a text file's are.
    Units(LintedFile),
    /// Not readable as any shape foon knows.
    Unreadable(Diagnostic),
}

/// Reads, lowers into `network` and checks one JSON file; labels are counted into `vocabulary`
/// when one is given (with JSON positions). Without a `network` only the findings are made.
pub fn check_json(
    source: &Source,
    file: FileId,
    mut network: Option<&mut Network>,
    options: &LintOptions,
    vocabulary: Option<&mut Vocabulary>,
) -> JsonLinted {
    let utf8 = invalid_utf8(source, file);
    // Bad bytes are the cause of most unreadable JSON: said first, as in text.
    let unreadable = |d: Diagnostic, utf8: Vec<Diagnostic>| {
        JsonLinted::Unreadable(utf8.into_iter().next().unwrap_or(d))
    };
    let (_, bom) = super::without_bom(&source.text);
    let fallback = Span::new(bom, (bom + 1).min(source.text.len()));
    let part_bytes = options.part_bytes.unwrap_or(crate::lint::PART_BYTES);
    let written = match read_in_chunks(source, file, part_bytes, fallback) {
        Some(Ok(written)) => written,
        Some(Err(message)) => {
            let d = Diagnostic::new(&super::F803, file, super::first_char(source), message);
            return unreadable(d, utf8);
        }
        None => match read_whole(source, file, fallback) {
            Ok(Read::Units(written)) => written,
            Ok(Read::Objects(records)) => {
                let mut found = utf8;
                let (body, bom) = super::without_bom(&source.text);
                found.extend(super::objects::check(
                    source,
                    file,
                    &records,
                    &locate(body, bom),
                ));
                return JsonLinted::Objects(found);
            }
            Err(d) => return unreadable(d, utf8),
        },
    };
    let Written {
        text,
        line_spans,
        rendered,
        diagnostics: unwritable,
        unit_spans,
        unit_lines,
    } = written;
    let mut diagnostics = utf8;
    diagnostics.extend(unwritable);
    let synthetic = Source::new(source.name.clone(), text);
    let map = |span: Span| -> Span {
        let line = |offset: u32| {
            let index = synthetic.line_index(offset as usize);
            line_spans.get(index).copied().unwrap_or(fallback)
        };
        let end = span.end.max(span.start + 1) - 1;
        let (a, b) = (line(span.start), line(end));
        if a == b { a } else { a.cover(b) }
    };
    let mut local = Vocabulary::default();
    let linted = if synthetic.text.is_empty() {
        LintedFile::default()
    } else {
        crate::lint::check_text_in_parts(
            &synthetic,
            file,
            network.as_deref_mut(),
            options,
            Some(&mut local),
        )
    };
    for mut d in linted.diagnostics {
        if d.file == file {
            d.span = map(d.span);
            // Its edits are in the text the JSON stands for, not in the JSON.
            d.fix = None;
        }
        for label in &mut d.secondary {
            if label.file == file {
                label.span = map(label.span);
            }
        }
        diagnostics.push(d);
    }
    if let Some(vocabulary) = vocabulary {
        local.map_spans(file, &map);
        vocabulary.absorb(local);
    }
    // The model units: positions of their JSON records.
    let mut text_units = linted.units.into_iter();
    let mut out_units = Vec::with_capacity(rendered.len());
    for ((&was_rendered, &span), &line) in rendered.iter().zip(&unit_spans).zip(&unit_lines) {
        // The whole record: a finding anywhere inside it is the unit's.
        let model = if was_rendered {
            text_units.next().and_then(|u| u.model)
        } else {
            None
        };
        if let Some(m) = model
            && let Some(unit) = network.as_deref_mut().and_then(|n| n.units.get_mut(m))
        {
            unit.origin.span = span;
            unit.origin.line = line;
            unit.motion.span = map(unit.motion.span);
            for o in unit.inputs.iter_mut().chain(unit.outputs.iter_mut()) {
                o.span = map(o.span);
            }
        }
        out_units.push(LintedUnit { model, span, line });
    }
    diagnostics.sort_by_key(|d| (d.span.start, d.span.end, d.code()));
    // Read and checked: only a report's excerpts need the document now.
    source.text.release_all();
    JsonLinted::Units(LintedFile {
        diagnostics,
        id_uses: Vec::new(),
        units: out_units,
        allows: Vec::new(),
    })
}

/// What a JSON document read whole holds.
enum Read {
    /// A kitchen or goal list.
    Objects(Vec<super::ObjectRecord>),
    /// Units, written as text.
    Units(Written),
}

/// Reads a JSON document of any shape with one serde pass over all of it, and writes its units
/// as text on all cores.
fn read_whole(source: &Source, file: FileId, fallback: Span) -> Result<Read, Diagnostic> {
    let mut scratch = Network::new();
    let (shape, content) = super::read_shape(source, file, &mut scratch)?;
    let units = match content {
        JsonContent::Objects(records) => return Ok(Read::Objects(records)),
        JsonContent::Units(units) => units,
    };
    // After the records, not beside them: the two would be alive at once (1.1 GB more for a
    // 1.46 GB document).
    let (body, bom) = super::without_bom(&source.text);
    let positions = locate(body, bom);
    let places = Places {
        shape,
        positions: &positions,
        fallback,
        local: false,
        unit: None,
    };
    let mut all = Written::default();
    // Chunks of units written on all cores, a few per core at a time (so that only those are
    // alive beside the text), joined in order.
    let batch = WRITE_CHUNK * 4 * rayon::current_num_threads().max(1);
    for (b, units) in units.chunks(batch).enumerate() {
        use rayon::prelude::*;
        let written: Vec<Written> = units
            .par_chunks(WRITE_CHUNK)
            .enumerate()
            .map(|(c, chunk)| {
                let first = b * batch + c * WRITE_CHUNK;
                let mut out = Written::default();
                let mut cache = crate::output::text::StateCache::default();
                for (k, unit) in chunk.iter().enumerate() {
                    write_unit(
                        &mut out,
                        unit,
                        first + k,
                        &scratch,
                        &places,
                        file,
                        &mut cache,
                    );
                    out.count_line(source);
                }
                out
            })
            .collect();
        for chunk in written {
            all.extend(chunk);
        }
    }
    Ok(Read::Units(all))
}

/// Reads a foon subgraph document larger than `part_bytes` in chunks of its unit records of
/// about that size, each parsed, lowered and written as text on its own, on all cores, and
/// joined in order (see [`super::layout`]). The scan that finds the records runs beside them
/// and hands each chunk over as soon as it is found. `None` when the document is not one that
/// reads (or is small): [`read_whole`] then reads it for the same result or the same error. A
/// record that serde reads but the model cannot hold (a times word other than `assumed`, say)
/// is the error, the first in the document, as when read whole.
fn read_in_chunks(
    source: &Source,
    file: FileId,
    part_bytes: usize,
    fallback: Span,
) -> Option<Result<Written, String>> {
    let (body, bom) = super::without_bom(&source.text);
    if body.len() <= part_bytes {
        return None;
    }
    let mut all = Written::default();
    let mut error = None;
    let mut readable = true;
    // Chunks found but not yet taken: a few per thread, so that the scan, which reads the
    // pages first, is never far ahead of the threads that read them again and hand them back.
    let (found, chunks) = std::sync::mpsc::sync_channel::<Chunk>(
        crate::pipeline::AHEAD_PER_THREAD * rayon::current_num_threads().max(1),
    );
    let skeleton = std::thread::scope(|scope| {
        let scan = scope.spawn(move || {
            let (mut chunk, mut bytes) = (Chunk::default(), 0);
            let skeleton = super::layout::scan(body, &mut |record| {
                bytes += record.len();
                chunk.records.push(record);
                if bytes < part_bytes {
                    return true;
                }
                bytes = 0;
                let next = Chunk {
                    first: chunk.first + chunk.records.len(),
                    records: Vec::new(),
                };
                // Sent to threads that stopped: the document is read whole.
                found.send(std::mem::replace(&mut chunk, next)).is_ok()
            })?;
            if !chunk.records.is_empty() {
                found.send(chunk).ok()?;
            }
            Some(skeleton)
        });
        crate::pipeline::map_stream_in_order_until(
            chunks.into_iter(),
            |chunk| {
                let read = read_chunk(source, &chunk, file, fallback);
                let (first, last) = (&chunk.records[0], &chunk.records[chunk.records.len() - 1]);
                source.text.release(bom + first.start..bom + last.end);
                read
            },
            |chunk| {
                let Some((written, first_error)) = chunk else {
                    readable = false;
                    return std::ops::ControlFlow::Break(());
                };
                if error.is_none() {
                    error = first_error;
                    all.extend(written);
                }
                std::ops::ControlFlow::Continue(())
            },
        );
        // A panic in the scan is a bug: passed on as it is.
        scan.join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    });
    if !readable {
        return None;
    }
    let skeleton: super::SubgraphDocument = serde_json::from_str(&skeleton?).ok()?;
    if skeleton.format != super::SUBGRAPH_FORMAT || skeleton.version != 1 {
        return None;
    }
    Some(match error {
        Some(message) => Err(message),
        None => Ok(all),
    })
}

/// Consecutive records of a document's `units` list: the bytes of each, and the index of the
/// first.
#[derive(Debug, Default)]
struct Chunk {
    first: usize,
    records: Vec<std::ops::Range<usize>>,
}

/// The records of `chunk`, parsed, lowered into a network of their own and written; with the
/// first that the model cannot hold. `None` if serde cannot read one.
fn read_chunk(
    source: &Source,
    chunk: &Chunk,
    file: FileId,
    fallback: Span,
) -> Option<(Written, Option<String>)> {
    let (body, bom) = super::without_bom(&source.text);
    let mut network = Network::new();
    let mut out = Written::default();
    let mut cache = crate::output::text::StateCache::default();
    let mut positions = Positions::default();
    let mut unit_places = UnitPlaces::default();
    let mut error = None;
    for (k, range) in chunk.records.iter().enumerate() {
        let i = chunk.first + k;
        let text = &body[range.clone()];
        let record: super::UnitRecord = serde_json::from_str(text).ok()?;
        if error.is_some() {
            // Only whether the rest reads still matters.
            continue;
        }
        match super::convert::unit_from_record(&record, i, file, &mut network) {
            Ok(unit) => {
                let walked = unit_places.scan(text, bom + range.start);
                if !walked {
                    positions.relocate(text, bom + range.start);
                }
                let places = Places {
                    shape: Shape::Subgraph,
                    positions: &positions,
                    fallback,
                    local: true,
                    unit: walked.then_some(&unit_places),
                };
                write_unit(&mut out, &unit, i, &network, &places, file, &mut cache);
                out.count_line(source);
            }
            Err(message) => error = Some(message),
        }
    }
    Some((out, error))
}

/// Units written as text by one task of [`read_whole`].
const WRITE_CHUNK: usize = 4096;

/// The text of a run of units, with what [`check_json`] keeps of each.
#[derive(Debug, Default, PartialEq)]
struct Written {
    text: String,
    /// For each line of `text`, the span in the JSON it stands for.
    line_spans: Vec<Span>,
    /// For each unit, whether it was written (a unit with a value text cannot hold is not).
    rendered: Vec<bool>,
    /// For each unit, its whole record, and the line (1-based) where it starts.
    unit_spans: Vec<Span>,
    unit_lines: Vec<u32>,
    diagnostics: Vec<Diagnostic>,
}

impl Written {
    /// Counts the line of the last unit's record, while its text is at hand (a mapped
    /// document's pages are handed back chunk by chunk).
    fn count_line(&mut self, source: &Source) {
        if let Some(span) = self.unit_spans.last() {
            self.unit_lines
                .push(source.line_index(span.start as usize) as u32 + 1);
        }
    }

    /// `next` appended: the units after these.
    fn extend(&mut self, next: Written) {
        if self.text.is_empty() {
            self.text = next.text;
        } else {
            self.text.push_str(&next.text);
        }
        self.line_spans.extend(next.line_spans);
        self.rendered.extend(next.rendered);
        self.unit_spans.extend(next.unit_spans);
        self.unit_lines.extend(next.unit_lines);
        self.diagnostics.extend(next.diagnostics);
    }
}

/// Writes `unit` (unit `i` of the document) as FOON text, its values checked first (F804).
fn write_unit(
    out: &mut Written,
    unit: &FunctionalUnit,
    i: usize,
    scratch: &Network,
    places: &Places,
    file: FileId,
    cache: &mut crate::output::text::StateCache,
) {
    out.unit_spans.push(places.record(i));
    let before = out.diagnostics.len();
    check_writable(unit, i, scratch, places, file, &mut out.diagnostics);
    if out.diagnostics.len() > before {
        out.rendered.push(false);
        return;
    }
    out.rendered.push(true);
    let start = out.text.len();
    crate::output::text::write_unit_cached(&mut out.text, unit, scratch, &[], cache);
    let spans = unit_line_spans(unit, i, scratch, places);
    let lines = memchr::memchr_iter(b'\n', &out.text.as_bytes()[start..]).count();
    if lines == spans.len() {
        out.line_spans.extend(spans);
    } else {
        // Not expected (checked values are single-line); the unit's record stands in.
        out.line_spans
            .extend(std::iter::repeat_n(places.unit(i), lines));
    }
}

/// Paths of the records of one shape.
struct Places<'a> {
    shape: Shape,
    positions: &'a Positions<'a>,
    fallback: Span,
    /// Whether `positions` are of one unit record (its root is the record), not of the
    /// whole document.
    local: bool,
    /// The places of that one record, found without a tree (`positions` is then not read).
    unit: Option<&'a UnitPlaces>,
}

/// A path inside a unit's record, as steps (no string is built for a lookup: a million units
/// look up a dozen paths each).
type Steps = smallvec::SmallVec<[Step<'static>; 6]>;

impl Places<'_> {
    /// The steps from the root of `positions` to unit `i`'s record.
    fn unit_steps(&self, i: usize) -> Steps {
        let mut steps = Steps::new();
        if self.local {
            return steps;
        }
        match self.shape {
            Shape::Subgraph => steps.extend([Step::Key("units"), Step::Index(i)]),
            Shape::PublicList => steps.push(Step::Index(i)),
            Shape::FoonApi => steps.extend([Step::Key("functional_units"), Step::Index(i)]),
            Shape::Objects => {}
        }
        steps
    }

    /// The span of the first of `paths` (inside unit `i`'s record) that exists.
    fn find(&self, i: usize, paths: &[&[Step<'static>]]) -> Span {
        let unit = self.unit_steps(i);
        let mut steps = Steps::new();
        for rest in paths {
            steps.clear();
            steps.extend_from_slice(&unit);
            steps.extend_from_slice(rest);
            if let Some(span) = self.positions.find(&steps) {
                return span;
            }
        }
        self.fallback
    }

    /// Unit `i`'s whole record.
    fn record(&self, i: usize) -> Span {
        if let Some(unit) = self.unit {
            return unit.record;
        }
        self.find(i, &[&[]])
    }

    /// The places of object `j` of one side of the record, when they were found by walking it.
    fn walked(&self, input: bool, j: usize) -> Option<Option<&ObjectPlaces>> {
        let unit = self.unit?;
        Some(if input { &unit.inputs } else { &unit.outputs }.get(j))
    }

    /// The opening `{` of unit `i`'s record.
    fn unit(&self, i: usize) -> Span {
        let s = self.record(i);
        Span::new(s.start as usize, s.start as usize + 1)
    }

    fn side(&self, input: bool) -> Step<'static> {
        Step::Key(match (self.shape, input) {
            (Shape::Subgraph, true) => "inputs",
            (Shape::Subgraph, false) => "outputs",
            (_, true) => "input_nodes",
            (_, false) => "output_nodes",
        })
    }

    /// The label of an object record.
    fn object_label(&self, i: usize, input: bool, j: usize) -> Span {
        if let Some(object) = self.walked(input, j) {
            return object.map_or(self.fallback, |o| o.label.unwrap_or(o.record));
        }
        let (side, j) = (self.side(input), Step::Index(j));
        self.find(
            i,
            &[
                &[side, j, Step::Key("label")],
                &[side, j, Step::Key("object_label")],
                &[side, j],
            ],
        )
    }

    /// The opening `{` of an object record: its states, ingredients and flags.
    fn object(&self, i: usize, input: bool, j: usize) -> Span {
        let s = match self.walked(input, j) {
            Some(object) => object.map_or(self.fallback, |o| o.record),
            None => self.find(i, &[&[self.side(input), Step::Index(j)]]),
        };
        Span::new(s.start as usize, s.start as usize + 1)
    }

    fn motion(&self, i: usize) -> Span {
        if let Some(unit) = self.unit {
            return unit.motion_label.or(unit.motion).unwrap_or(unit.record);
        }
        self.find(
            i,
            &[
                &[Step::Key("motion"), Step::Key("label")],
                &[Step::Key("motion_node"), Step::Key("motion_label")],
                &[Step::Key("motion_node")],
                &[Step::Key("motion")],
                &[],
            ],
        )
    }

    fn motion_record(&self, i: usize) -> Span {
        if let Some(unit) = self.unit {
            return unit.motion.unwrap_or(unit.record);
        }
        self.find(
            i,
            &[&[Step::Key("motion")], &[Step::Key("motion_node")], &[]],
        )
    }
}

/// The JSON span of each line [`crate::output::text::write_unit`] writes for `unit`.
fn unit_line_spans(
    unit: &FunctionalUnit,
    i: usize,
    network: &Network,
    places: &Places,
) -> Vec<Span> {
    let mut spans = Vec::new();
    let side = |input: bool, spans: &mut Vec<Span>| {
        let objects = if input { &unit.inputs } else { &unit.outputs };
        for (j, o) in objects.iter().enumerate() {
            spans.push(places.object_label(i, input, j));
            let record = places.object(i, input, j);
            spans.extend(std::iter::repeat_n(
                record,
                network.object(o.object).states.len(),
            ));
        }
    };
    side(true, &mut spans);
    spans.push(places.motion(i));
    side(false, &mut spans);
    spans.push(places.unit(i));
    spans
}

/// What a value is, for what FOON text lets it hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    /// An object or motion label, or a state name: a whole TAB-separated field, brackets and
    /// commas allowed (the text rules judge the rest).
    Label,
    /// A related object or an ingredient: inside `[…]` or `{…}`, where a comma separates.
    Inside,
}

/// Why `text` cannot be written where FOON text puts it, if it cannot.
fn unwritable(text: &str, role: Role) -> Option<&'static str> {
    // Nearly every value: one pass over its bytes finds nothing to say. A control character
    // is below a space, DEL, or (U+0080 to U+009F) starts with the byte 0xC2.
    let plain = |c: u8| c >= b' ' && c != 0x7F && c != 0xC2;
    let clear = match role {
        Role::Label => text.bytes().all(plain),
        Role::Inside => text
            .bytes()
            .all(|c| plain(c) && !matches!(c, b'[' | b']' | b'{' | b'}' | b',')),
    };
    if clear {
        return None;
    }
    if text.contains('\n') || text.contains('\r') {
        return Some("a line break");
    }
    if text.contains('\t') {
        return Some("a TAB");
    }
    if text.chars().any(char::is_control) {
        return Some("a control character");
    }
    if role != Role::Label && text.contains(['[', ']', '{', '}']) {
        return Some("a bracket or brace");
    }
    if role == Role::Inside && text.contains(',') {
        return Some("a comma (it would split the ingredient in two)");
    }
    None
}

/// Whether a state line of `name` alone would read back as a name and a related value: the
/// parser takes `S⇥under [pan]` for `S⇥under⇥[pan]` written with a space (F702), as
/// `syntax::parser` does for a state field with a space before its first ` [` or ` {`.
fn reads_as_related(name: &str) -> bool {
    let name = name.trim();
    let Some(bracket) = [name.find(" ["), name.find(" {")]
        .into_iter()
        .flatten()
        .min()
    else {
        return false;
    };
    !name[..bracket + 1].trim_end().is_empty()
}

/// F804 for every value of `unit` that FOON text cannot hold.
fn check_writable(
    unit: &FunctionalUnit,
    i: usize,
    network: &Network,
    places: &Places,
    file: FileId,
    out: &mut Vec<Diagnostic>,
) {
    let symbols = &network.symbols;
    let from = out.len();
    let mut extra = Vec::new();
    let mut report = |span: Span, what: &str, value: &str, why: &str| {
        out.push(
            Diagnostic::new(
                &F804,
                file,
                span,
                format!("{what} `{}` cannot be written as FOON text", value.escape_debug()),
            )
            .with_label(format!("it holds {why}"))
            .with_note("FOON text is one value per TAB-separated field, one line per object, state or motion; this value would read back as something else")
            .with_help("write the value without it"),
        );
    };
    for (input, objects) in [(true, &unit.inputs), (false, &unit.outputs)] {
        for (j, o) in objects.iter().enumerate() {
            let model = network.object(o.object);
            let label = symbols.resolve(model.label);
            if let Some(why) = unwritable(label, Role::Label) {
                report(places.object_label(i, input, j), "label", label, why);
            }
            if label.is_empty() {
                report(
                    places.object_label(i, input, j),
                    "label",
                    label,
                    "nothing (an object needs a label)",
                );
            }
            let record = places.object(i, input, j);
            for state in model.states.iter() {
                let name = symbols.resolve(state.name);
                if let Some(why) = unwritable(name, Role::Label) {
                    report(record, "state", name, why);
                } else if name.is_empty() {
                    report(record, "state", name, "nothing (a state needs a name)");
                }
                match &state.relation {
                    Relation::None if reads_as_related(name) => report(
                        record,
                        "state",
                        name,
                        "a space before a bracket or brace (FOON text reads `name [object]` as a state with a related object)",
                    ),
                    Relation::None => {}
                    Relation::Object(related) => {
                        let related = symbols.resolve(*related);
                        if let Some(why) = unwritable(related, Role::Inside) {
                            report(record, "related object", related, why);
                        }
                    }
                    Relation::Ingredients(items) => {
                        for item in items.iter() {
                            let item = symbols.resolve(*item);
                            if let Some(why) = unwritable(item, Role::Inside) {
                                report(record, "ingredient", item, why);
                            } else if item.is_empty() {
                                report(record, "ingredient", item, "nothing");
                            }
                        }
                    }
                }
            }
            if o.category.is_some() && o.moves.is_none() {
                extra.push(
                    Diagnostic::new(
                        &F804,
                        file,
                        record,
                        "a category without a moves flag cannot be written as FOON text",
                    )
                    .with_label("`category` without `moves`")
                    .with_note("FOON text writes the category after the moves flag (`O⇥label⇥1⇥3`)")
                    .with_help("add `\"moves\": true` or `false`, or drop `category`"),
                );
            }
        }
    }
    let motion = symbols.resolve(unit.motion.label);
    if let Some(why) = unwritable(motion, Role::Label) {
        report(places.motion(i), "motion", motion, why);
    } else if motion.ends_with('*') {
        report(
            places.motion(i),
            "motion",
            motion,
            "a `*` at its end, which FOON text reads as the composite mark",
        );
    }
    if let Some(rate) = unit.motion.rate
        && !rate.is_finite()
    {
        report(
            places.motion_record(i),
            "rate",
            &rate.to_string(),
            "no number",
        );
    }
    // The model's states are in the order of its symbols, which depends on what was read
    // before: findings at one place are put in an order of their own.
    out[from..].sort_by(|a, b| {
        (a.span.start, a.span.end, &a.message).cmp(&(b.span.start, b.span.end, &b.message))
    });
    out.extend(extra);
}

/// F108 for each run of bytes that was not UTF-8, as the text parser reports them.
pub(crate) fn invalid_utf8(source: &Source, file: FileId) -> Vec<Diagnostic> {
    source
        .invalid_utf8
        .iter()
        .map(|&span| {
            Diagnostic::new(&F108, file, span, "invalid UTF-8")
                .with_label("these bytes are not UTF-8")
                .with_note("JSON is UTF-8 text; the bytes were read as U+FFFD")
                .with_help("re-save the file as UTF-8")
        })
        .collect()
}

// The rules reported here.

declare_rule! {
    F804 {
        name: "json-value-not-writable-as-text",
        family: Json,
        severity: Error,
        fix: None,
        summary: "A value in a JSON subgraph, kitchen or goal list cannot be written as FOON text: a line break, TAB or control character, a bracket or brace in a related object, container or ingredient, a comma in an ingredient, a `*` ending a motion, a state name without a value that reads as one with a related value (`under [pan]`), or a category without a moves flag.",
        explanation: "JSON subgraphs are checked, converted and merged as the FOON text they stand for. A value that text cannot hold would read back as something else (a label holding a newline and `M` injects a motion line; `x,y` becomes two ingredients; `stir*` becomes a composite; a state named `under [pan]` becomes `under` with the related object `pan`), so the unit is refused instead. In a kitchen or goal list such an item can never match an object of a network written as text; the finding points at the character itself (the `\\n` escape).",
        bad: "{\"format\": \"foon-subgraph\", \"version\": 1, \"units\": [{\"inputs\": [{\"label\": \"egg\\nM\\tfake\", \"moves\": true}], \"motion\": {\"label\": \"crack\"}, \"outputs\": [{\"label\": \"egg\", \"states\": [{\"name\": \"cracked\"}]}]}]}\n",
        good: "{\"format\": \"foon-subgraph\", \"version\": 1, \"units\": [{\"inputs\": [{\"label\": \"egg\", \"moves\": true}], \"motion\": {\"label\": \"crack\"}, \"outputs\": [{\"label\": \"egg\", \"states\": [{\"name\": \"cracked\"}]}]}]}\n",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn document(units: usize) -> String {
        let records: Vec<String> = (0..units)
            .map(|i| {
                // States whose symbols are first read in one order and later in the other.
                let (a, b) = if i % 3 == 0 { ("z", "a") } else { ("a", "z") };
                if i % 7 == 5 {
                    // Members in another order, keys with escapes, a nested list in a
                    // member the places skip.
                    return format!(
                        r#"{{"motion": {{"times": [[1, 2]], "l\u0061bel": "cut"}}, "sources": [{{"line": 3, "file": "x{{]\"y"}}], "outputs": [{{"states": [{{"name": "chopped"}}], "label": "thing {i}"}}, {{"moves": false, "l\u0061bel": "board"}}], "\u0069nputs" : [ {{ "states": [], "label" : "thing {i}" }} ]}}"#
                    );
                }
                format!(
                    r#"{{"inputs": [{{"label": "thing {i}", "moves": true, "states": [{{"name": "{a}"}}, {{"name": "{b}"}}, {{"name": "contains", "ingredients": ["{b}", "{a}"]}}]}}], "motion": {{"label": "cut"}}, "outputs": [{{"label": "thing {i}", "states": [{{"name": "chopped"}}]}}]}}"#
                )
            })
            .collect();
        format!(
            "{{\"format\": \"foon-subgraph\", \"version\": 1, \"units\": [\n{}\n]}}\n",
            records.join(", ")
        )
    }

    fn whole(source: &Source) -> Written {
        match read_whole(source, FileId(0), Span::new(0, 1)) {
            Ok(Read::Units(written)) => written,
            _ => panic!("reads"),
        }
    }

    /// The one-pass check of a value says what the full check says.
    #[test]
    fn a_plain_value_is_seen_in_one_pass() {
        let full = |text: &str, role: Role| {
            if text.contains(['\n', '\r']) {
                Some("a line break")
            } else if text.contains('\t') {
                Some("a TAB")
            } else if text.chars().any(char::is_control) {
                Some("a control character")
            } else if role == Role::Inside && text.contains(['[', ']', '{', '}']) {
                Some("a bracket or brace")
            } else if role == Role::Inside && text.contains(',') {
                Some("a comma (it would split the ingredient in two)")
            } else {
                None
            }
        };
        for text in [
            "", "egg", "crème", "¢", "\u{85}", "\u{9f}", "\u{a0}", "a\u{7f}", "a\tb", "a\nb", "\r",
            "\u{1b}", "x,y", "[pan]", "{a}", "a b", "日本", "\u{2028}",
        ] {
            for role in [Role::Label, Role::Inside] {
                assert_eq!(unwritable(text, role), full(text, role), "{text:?}");
            }
        }
    }

    /// The chunked read is taken for a large subgraph and writes what the whole read writes,
    /// in chunks of one record or many.
    #[test]
    fn chunks_write_what_the_whole_document_writes() {
        let json = document(300);
        let source = Source::new("d.json", json.clone());
        let expected = whole(&source);
        assert_eq!(expected.rendered.len(), 300);
        for bytes in [1, 700, 4_096, json.len() - 1] {
            match read_in_chunks(&source, FileId(0), bytes, Span::new(0, 1)) {
                Some(Ok(written)) => assert!(written == expected, "chunks of {bytes}"),
                other => panic!("chunks of {bytes}: {other:?}"),
            }
        }
        // Values text cannot hold, in states read in either order: the same findings, in the
        // same order, at the same places.
        let tabbed = json
            .replace("\"name\": \"a\"", "\"name\": \"a\\tb\"")
            .replace("\"name\": \"z\"", "\"name\": \"z\\ty\"");
        let source = Source::new("d.json", tabbed);
        let expected = whole(&source);
        let plain = (0..300).filter(|i| i % 7 != 5).count();
        assert_eq!(expected.diagnostics.len(), 2 * plain);
        match read_in_chunks(&source, FileId(0), 1, Span::new(0, 1)) {
            Some(Ok(written)) => assert!(written == expected),
            other => panic!("{other:?}"),
        }
        // Small documents, and documents of other shapes or that do not read, are read whole.
        assert!(read_in_chunks(&source, FileId(0), usize::MAX, Span::new(0, 1)).is_none());
        for broken in [
            json.replacen("}, {", "} {", 1),
            json.replacen("\"version\": 1", "\"version\": 2", 1),
            json.replacen("\"foon-subgraph\"", "\"other\"", 1),
            json.replacen("\"motion\"", "\"motions\"", 200),
            json.clone() + "x",
        ] {
            let source = Source::new("d.json", broken);
            assert!(read_in_chunks(&source, FileId(0), 1, Span::new(0, 1)).is_none());
        }
        // A record serde reads and the model cannot hold: the first is the error.
        let motion = |json: &str, n: usize, with: &str| {
            let at = json.match_indices("\"cut\"}").nth(n).expect("a motion").0;
            format!("{}\"cut\", {with}{}", &json[..at], &json[at + 5..])
        };
        let bad = motion(&json, 280, r#""times": "never""#);
        let bad = motion(&bad, 250, r#""performer": "alien""#);
        let source = Source::new("d.json", bad);
        match read_in_chunks(&source, FileId(0), 1, Span::new(0, 1)) {
            Some(Err(message)) => assert!(message.starts_with("unit 251: performer"), "{message}"),
            other => panic!("{other:?}"),
        }
    }
}
