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
//! Linear in the document: one serde pass, one position pass, the text rules' own cost.

use super::positions::{Positions, locate};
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
/// when one is given (with JSON positions).
pub fn check_json(
    source: &Source,
    file: FileId,
    network: &mut Network,
    options: &LintOptions,
    vocabulary: Option<&mut Vocabulary>,
) -> JsonLinted {
    let utf8 = invalid_utf8(source, file);
    let mut scratch = Network::new();
    let (shape, content) = match super::read_shape(source, file, &mut scratch) {
        Ok(read) => read,
        Err(d) => {
            return match utf8.into_iter().next() {
                // Bad bytes are the cause of most unreadable JSON: said first, as in text.
                Some(first) => JsonLinted::Unreadable(first),
                None => JsonLinted::Unreadable(d),
            };
        }
    };
    let units = match content {
        JsonContent::Objects(records) => {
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
        JsonContent::Units(units) => units,
    };
    // After the records, not beside them: the two would be alive at once (1.1 GB more for a
    // 1.46 GB document).
    let (body, bom) = super::without_bom(&source.text);
    let positions = locate(body, bom);
    let places = Places {
        shape,
        positions: &positions,
        fallback: Span::new(bom, (bom + 1).min(source.text.len())),
    };
    let mut diagnostics = utf8;
    let mut text = String::new();
    // For each line of `text`, the span in the JSON it stands for.
    let mut line_spans: Vec<Span> = Vec::new();
    let mut rendered: Vec<bool> = Vec::with_capacity(units.len());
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
                write_units(chunk, first, &scratch, &places, file)
            })
            .collect();
        for chunk in written {
            diagnostics.extend(chunk.diagnostics);
            text.push_str(&chunk.text);
            line_spans.extend(chunk.line_spans);
            rendered.extend(chunk.rendered);
        }
    }
    let synthetic = Source::new(source.name.clone(), text);
    let map = |span: Span| -> Span {
        let line = |offset: u32| {
            let index = synthetic.line_index(offset as usize);
            line_spans.get(index).copied().unwrap_or(places.fallback)
        };
        let end = span.end.max(span.start + 1) - 1;
        let (a, b) = (line(span.start), line(end));
        if a == b { a } else { a.cover(b) }
    };
    let mut local = Vocabulary::default();
    let linted = if synthetic.text.is_empty() {
        LintedFile::default()
    } else {
        crate::lint::check_text_in_parts(&synthetic, file, network, options, Some(&mut local))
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
    let mut out_units = Vec::with_capacity(units.len());
    for (i, &was_rendered) in rendered.iter().enumerate() {
        // The whole record: a finding anywhere inside it is the unit's.
        let span = places.at(&[&places.unit_path(i)]);
        let line = source.line_col(span.start as usize).0 as u32;
        let model = if was_rendered {
            text_units.next().and_then(|u| u.model)
        } else {
            None
        };
        if let Some(m) = model
            && let Some(unit) = network.units.get_mut(m)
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

/// Units written as text by one task of [`check_json`].
const WRITE_CHUNK: usize = 4096;

/// The text of a run of units, with what [`check_json`] keeps of each.
struct Written {
    text: String,
    /// For each line of `text`, the span in the JSON it stands for.
    line_spans: Vec<Span>,
    /// For each unit, whether it was written (a unit with a value text cannot hold is not).
    rendered: Vec<bool>,
    diagnostics: Vec<Diagnostic>,
}

/// Writes `units` (the first is unit `first` of the document) as FOON text, each unit's values
/// checked first (F804).
fn write_units(
    units: &[FunctionalUnit],
    first: usize,
    scratch: &Network,
    places: &Places,
    file: FileId,
) -> Written {
    let mut out = Written {
        text: String::new(),
        line_spans: Vec::new(),
        rendered: Vec::with_capacity(units.len()),
        diagnostics: Vec::new(),
    };
    let mut cache = crate::output::text::StateCache::default();
    for (k, unit) in units.iter().enumerate() {
        let i = first + k;
        let before = out.diagnostics.len();
        check_writable(unit, i, scratch, places, file, &mut out.diagnostics);
        if out.diagnostics.len() > before {
            out.rendered.push(false);
            continue;
        }
        out.rendered.push(true);
        let start = out.text.len();
        crate::output::text::write_unit_cached(&mut out.text, unit, scratch, &[], &mut cache);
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
    out
}

/// Paths of the records of one shape.
struct Places<'a> {
    shape: Shape,
    positions: &'a Positions<'a>,
    fallback: Span,
}

impl Places<'_> {
    fn unit_path(&self, i: usize) -> String {
        match self.shape {
            Shape::Subgraph => format!("units/{i}"),
            Shape::PublicList => format!("{i}"),
            Shape::FoonApi => format!("functional_units/{i}"),
            Shape::Objects => String::new(),
        }
    }

    fn at(&self, paths: &[&str]) -> Span {
        self.positions.first(paths).unwrap_or(self.fallback)
    }

    /// The opening `{` of unit `i`'s record.
    fn unit(&self, i: usize) -> Span {
        let s = self.at(&[&self.unit_path(i)]);
        Span::new(s.start as usize, s.start as usize + 1)
    }

    fn object_path(&self, i: usize, input: bool, j: usize) -> String {
        let side = match (self.shape, input) {
            (Shape::Subgraph, true) => "inputs",
            (Shape::Subgraph, false) => "outputs",
            (_, true) => "input_nodes",
            (_, false) => "output_nodes",
        };
        format!("{}/{side}/{j}", self.unit_path(i))
    }

    /// The label of an object record.
    fn object_label(&self, i: usize, input: bool, j: usize) -> Span {
        let object = self.object_path(i, input, j);
        self.at(&[
            &format!("{object}/label"),
            &format!("{object}/object_label"),
            &object,
        ])
    }

    /// The opening `{` of an object record: its states, ingredients and flags.
    fn object(&self, i: usize, input: bool, j: usize) -> Span {
        let s = self.at(&[&self.object_path(i, input, j)]);
        Span::new(s.start as usize, s.start as usize + 1)
    }

    fn motion(&self, i: usize) -> Span {
        let unit = self.unit_path(i);
        self.at(&[
            &format!("{unit}/motion/label"),
            &format!("{unit}/motion_node/motion_label"),
            &format!("{unit}/motion_node"),
            &format!("{unit}/motion"),
            &unit,
        ])
    }

    fn motion_record(&self, i: usize) -> Span {
        let unit = self.unit_path(i);
        self.at(&[
            &format!("{unit}/motion"),
            &format!("{unit}/motion_node"),
            &unit,
        ])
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
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    /// An object or motion label, or a state name: a whole TAB-separated field, brackets and
    /// commas allowed (the text rules judge the rest).
    Label,
    /// A related object or an ingredient: inside `[…]` or `{…}`, where a comma separates.
    Inside,
}

/// Why `text` cannot be written where FOON text puts it, if it cannot.
fn unwritable(text: &str, role: Role) -> Option<&'static str> {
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
