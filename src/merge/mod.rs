//! `foon merge`: one network from many subgraphs, deduplicated exactly, with provenance.
//!
//! Files are read in parallel, each into a network of its own, and absorbed in path order into
//! one network; each unit is deduplicated as it arrives (see [`dedup`]), so the merge is linear
//! in the input and the result does not depend on threads. A streaming merge
//! ([`merge_streaming`]) writes each new unit as it is found instead of keeping it.

use crate::diagnostic::{Diagnostic, Severity};
use crate::json;
use crate::lint::{self, LintOptions, vocabulary::Vocabulary};
use crate::model::Network;
use crate::source::{FileId, SourceDb};
use conflicts::{KeptUnit, report_conflicts};
use dedup::Deduplicator;
use std::ops::ControlFlow;

mod conflicts;
mod dedup;
mod write;

pub use conflicts::{F951, F952};
pub use write::{NetworkFormat, to_json, to_text, write_json, write_text};

/// Whether merge shows `d` in full whatever its severity: the findings about the merged
/// network itself (ids across files, copies that differ, label variants). Other warnings are
/// `foon lint`'s to show; merge only counts them.
pub fn is_own_finding(d: &Diagnostic) -> bool {
    use crate::lint::{ids, vocabulary};
    [&ids::F601, &ids::F602, &F951, &F952, &vocabulary::F961]
        .iter()
        .any(|rule| d.is(rule))
}

/// How much of an object counts for deduplication.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Level {
    /// Object labels only.
    Labels,
    /// Labels and states, ingredient lists ignored.
    States,
    /// Labels and full states, ingredients included.
    #[default]
    Full,
}

impl Level {
    pub fn from_number(n: u8) -> Option<Level> {
        match n {
            1 => Some(Level::Labels),
            2 => Some(Level::States),
            3 => Some(Level::Full),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, Default)]
pub struct MergeOptions {
    pub level: Level,
    /// Drop units with lint errors (and list them) instead of refusing the input.
    pub skip_invalid: bool,
    pub lint: LintOptions,
    /// Skip the label-variant check (F961) over the input: a network loaded only to plan or
    /// count motions never shows its warnings, and on a large vocabulary the check is a tenth
    /// of the load.
    pub skip_vocabulary: bool,
    /// Skip the notes on copies of a unit that differ from its first copy in their moves flags
    /// or composite mark (F951, F952: info): a network loaded only to plan never shows them,
    /// and their summary of every unit is kept for the whole load.
    pub skip_copy_notes: bool,
}

/// Where one copy of a unit was read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Provenance {
    pub file: FileId,
    pub line: u32,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MergeStats {
    pub files: usize,
    pub units_read: usize,
    pub distinct: usize,
    pub duplicates: usize,
    pub dropped: usize,
}

/// For each unit of a merged network, where its copies were read, first one first: one flat
/// list (a million units would otherwise be a million small lists).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Sources {
    /// Where each unit's copies start in `copies`, and one past the last unit's.
    starts: Vec<usize>,
    copies: Vec<Provenance>,
}

impl Sources {
    /// The copies of unit `unit`, first one first.
    pub fn get(&self, unit: usize) -> &[Provenance] {
        &self.copies[self.starts[unit]..self.starts[unit + 1]]
    }

    /// The number of units.
    pub fn len(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Each unit's copies, in unit order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[Provenance]> + '_ {
        (0..self.len()).map(|unit| self.get(unit))
    }

    /// The lists of `first` (each unit's first copy) and `more` (later copies, `(unit, copy)`
    /// in the order they were read), in one pass over each (a counting sort).
    fn gather(first: Vec<Provenance>, more: Vec<(u32, Provenance)>) -> Sources {
        let mut starts = vec![0usize; first.len() + 1];
        for &(unit, _) in &more {
            starts[unit as usize + 1] += 1;
        }
        for unit in 0..first.len() {
            starts[unit + 1] += starts[unit] + 1;
        }
        let mut copies = vec![
            Provenance {
                file: FileId(0),
                line: 0
            };
            first.len() + more.len()
        ];
        // The next free place of each unit's list.
        let mut next: Vec<usize> = starts[..first.len()].to_vec();
        for (unit, copy) in first.into_iter().enumerate() {
            copies[next[unit]] = copy;
            next[unit] += 1;
        }
        for (unit, copy) in more {
            copies[next[unit as usize]] = copy;
            next[unit as usize] += 1;
        }
        Sources { starts, copies }
    }
}

impl std::ops::Index<usize> for Sources {
    type Output = [Provenance];

    fn index(&self, unit: usize) -> &[Provenance] {
        self.get(unit)
    }
}

impl<'a> IntoIterator for &'a Sources {
    type Item = &'a [Provenance];
    type IntoIter = Box<dyn ExactSizeIterator<Item = &'a [Provenance]> + 'a>;

    fn into_iter(self) -> Self::IntoIter {
        Box::new(self.iter())
    }
}

/// A merged network: the distinct units in first-seen order, each with every copy's origin.
#[derive(Debug, Clone)]
pub struct Merged {
    /// The merged network; empty when its units were streamed ([`merge_streaming`]).
    pub network: Network,
    /// For each unit of `network.units`, the copies merged into it, first one first (none
    /// when the units were streamed).
    pub sources: Sources,
    pub stats: MergeStats,
    /// Units dropped with `skip_invalid`.
    pub dropped: Vec<Provenance>,
    /// Files of other kinds (kitchen and goal lists, success-rate files), not merged.
    pub skipped: Vec<FileId>,
    /// Warnings and infos (vocabulary, copy conflicts); errors too when the merge was refused.
    pub diagnostics: Vec<Diagnostic>,
}

/// Why a merge wrote nothing.
#[derive(Debug, Clone)]
pub struct MergeRefused {
    pub diagnostics: Vec<Diagnostic>,
}

/// Merges every source of `db` (in its order, which callers make the sorted path order).
pub fn merge(db: &SourceDb, options: &MergeOptions) -> Result<Merged, MergeRefused> {
    merge_with_progress(db, options, &mut |_| {})
}

/// [`merge`], calling `progress` with the number of files read so far (for a progress bar).
pub fn merge_with_progress(
    db: &SourceDb,
    options: &MergeOptions,
    progress: &mut dyn FnMut(usize),
) -> Result<Merged, MergeRefused> {
    merge_while(db, options, progress, |_| ()).map(|(merged, ())| merged)
}

/// [`merge_with_progress`], calling `meanwhile` (on the calling thread) with the merged network
/// while the label-variant check (F961) over the whole input runs on another thread: a command
/// writes the network in that time. `meanwhile` sees every diagnostic but the label variants,
/// unsorted; the returned [`Merged`] has them all, sorted as [`merge`] sorts them. A refused
/// merge calls nothing and skips the check (it keeps only errors, and F961 is a warning).
pub fn merge_while<R>(
    db: &SourceDb,
    options: &MergeOptions,
    progress: &mut dyn FnMut(usize),
    meanwhile: impl FnOnce(&Merged) -> R,
) -> Result<(Merged, R), MergeRefused> {
    let (mut merged, vocabulary) = match absorb_all(db, options, progress, None) {
        Ok(absorbed) => absorbed,
        Err(MergeStopped::Refused(refused)) => return Err(refused),
        Err(MergeStopped::Write(_)) => unreachable!("a merge that keeps its units writes nothing"),
    };
    let (variants, result) = std::thread::scope(|scope| {
        let check = scope.spawn(move || {
            let mut found = Vec::new();
            vocabulary.check(&mut found);
            crate::dispose::dispose(vocabulary);
            found
        });
        let result = meanwhile(&merged);
        // A panic in the check is a bug: passed on as it is.
        let found = check
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        (found, result)
    });
    add_variants(&mut merged, variants);
    Ok((merged, result))
}

/// Why a streaming merge stopped.
#[derive(Debug)]
pub enum MergeStopped {
    /// As [`merge`] refuses: whatever was written must be thrown away.
    Refused(MergeRefused),
    /// The output failed; no part after the one being merged then was merged.
    Write(std::io::Error),
}

/// [`merge_with_progress`] that writes each distinct unit to `out`, as `format` says, as soon
/// as it is known to be new, instead of keeping it: a million-unit merge then holds its objects
/// and a 24-byte summary of each unit, not the units. A unit's text is rendered from the part
/// it was read in, on the reading threads, so writing it costs the merging thread one copy.
/// Copies of a unit need nothing of the kept unit but that summary. There is no provenance: a
/// unit is written before its later copies are read. The bytes are those of [`write_text`] or
/// [`write_json`] without provenance; nothing is written before the first unit, and nothing
/// at all for input without a subgraph.
///
/// The returned [`Merged`] has an empty network and no sources: its units were written, and
/// its objects are freed as soon as the document is complete, before the label-variant check,
/// the last and largest step, runs. Everything else is as [`merge`] returns it.
///
/// A refused merge may have written units already; the caller discards them (an output
/// replaced atomically is simply not renamed into place).
pub fn merge_streaming(
    db: &SourceDb,
    options: &MergeOptions,
    progress: &mut dyn FnMut(usize),
    format: NetworkFormat,
    out: &mut dyn std::io::Write,
) -> Result<Merged, MergeStopped> {
    let mut stream = write::Stream::new(format, out);
    let (mut merged, vocabulary) = absorb_all(db, options, progress, Some(&mut stream))?;
    if merged.stats.files > 0 {
        stream
            .finish(&merged.network)
            .map_err(MergeStopped::Write)?;
    }
    drop(std::mem::take(&mut merged.network));
    let mut variants = Vec::new();
    vocabulary.check(&mut variants);
    crate::dispose::dispose(vocabulary);
    add_variants(&mut merged, variants);
    Ok(merged)
}

/// Adds the label variants to `merged`'s findings and sorts them all.
fn add_variants(merged: &mut Merged, variants: Vec<Diagnostic>) {
    // A stable sort: the order of one sort of all the findings (the key's code tells an F961
    // from every other finding, and the F961s keep their order).
    merged.diagnostics.extend(variants);
    merged
        .diagnostics
        .sort_by_key(|d| (d.file, d.span.start, d.code()));
}

/// Reads and absorbs every source of `db`: the merged network (its units written to `stream`
/// when there is one) without the label-variant findings, and the vocabulary to find them in.
fn absorb_all(
    db: &SourceDb,
    options: &MergeOptions,
    progress: &mut dyn FnMut(usize),
    stream: Option<&mut write::Stream<'_>>,
) -> Result<(Merged, Vocabulary), MergeStopped> {
    // Files, and the parts of large files, are read, linted and lowered in parallel, each into a
    // network of its own; they are then absorbed into one network in order, so the result does
    // not depend on threads. A few pieces per thread at a time, so that only a few pieces' own
    // networks are alive at once besides the merged one; one batch is absorbed while the next
    // is read.
    let lint_options = LintOptions {
        skip_warning_only_rules: true,
        ..options.lint.clone()
    };
    let mut pieces = Vec::with_capacity(db.len());
    for (file, source) in db.iter() {
        let parts = if crate::FileKind::of(source) == crate::FileKind::Text {
            lint_options.parts(source)
        } else {
            vec![crate::syntax::Part::whole(source)]
        };
        let count = parts.len();
        pieces.extend(parts.into_iter().enumerate().map(|(i, part)| Piece {
            file,
            part,
            last: i + 1 == count,
        }));
    }
    let render = stream.as_ref().map(|s| s.format());
    let mut state = Absorbed::new(options.level, stream, !options.skip_copy_notes);
    // A unit takes a dozen lines or more: room for all, so the list of a large merge is not
    // copied as it grows (untouched room costs no memory).
    let lines: usize = db.iter().map(|(_, s)| s.line_count()).sum();
    if render.is_none() {
        state.reader.units.reserve(lines / 12);
        state.first.reserve(lines / 12);
    }
    if state.notes_on_copies {
        state.kept.reserve(lines / 12);
    }
    let mut absorbed = 0;
    crate::pipeline::map_in_order_until(
        &pieces,
        |piece| {
            read_piece(
                piece,
                db.get(piece.file),
                &lint_options,
                options.skip_vocabulary,
                render,
            )
        },
        |(file, last, file_read)| {
            state.absorb(file, file_read, options.skip_invalid);
            if last {
                state.finish_file(file);
                absorbed += 1;
                progress(absorbed);
            }
            if state.stream.as_ref().is_some_and(|s| s.failed()) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        },
    );
    let Absorbed {
        reader,
        first,
        more,
        kept: _,
        notes_on_copies: _,
        distinct,
        stream,
        mut diagnostics,
        id_uses,
        vocabulary,
        units_read,
        dropped,
        refused,
        skipped,
        dedup,
        file_checks,
    } = state;
    if let Some(error) = stream.and_then(|s| s.take_error()) {
        return Err(MergeStopped::Write(error));
    }
    // Not needed any more: freed before the output is written.
    drop((dedup, file_checks));
    lint::ids::check_run(&id_uses, &mut diagnostics);
    if refused {
        diagnostics.retain(|d| d.severity == Severity::Error);
        diagnostics.sort_by_key(|d| (d.file, d.span.start, d.code()));
        return Err(MergeStopped::Refused(MergeRefused { diagnostics }));
    }
    diagnostics.retain(|d| d.severity != Severity::Error || options.skip_invalid);
    let merged = Merged {
        network: reader,
        sources: Sources::gather(first, more),
        stats: MergeStats {
            files: db.len() - skipped.len(),
            units_read,
            distinct,
            duplicates: units_read - distinct,
            dropped: dropped.len(),
        },
        dropped,
        skipped,
        diagnostics,
    };
    Ok((merged, vocabulary))
}

/// What merge has gathered from the files absorbed so far.
struct Absorbed<'s, 'w> {
    /// The distinct units so far, in first-seen order (none when they are streamed).
    reader: Network,
    /// A summary of each distinct unit, for the copies that come later.
    kept: Vec<KeptUnit>,
    /// Whether copies of a unit are checked against `kept` (else `kept` stays empty).
    notes_on_copies: bool,
    /// The distinct units so far.
    distinct: usize,
    /// Where new units are written instead of kept in `reader`, when they are streamed.
    stream: Option<&'s mut write::Stream<'w>>,
    /// For each unit of `reader`, where its first copy was read.
    first: Vec<Provenance>,
    /// The later copies of kept units: `(unit, where)`, in the order they were read.
    more: Vec<(u32, Provenance)>,
    dedup: Deduplicator,
    /// The file-wide rules of the file being absorbed, fed its parts.
    file_checks: lint::FileChecks,
    diagnostics: Vec<Diagnostic>,
    id_uses: Vec<lint::ids::IdUse>,
    vocabulary: Vocabulary,
    units_read: usize,
    dropped: Vec<Provenance>,
    refused: bool,
    skipped: Vec<FileId>,
}

impl<'s, 'w> Absorbed<'s, 'w> {
    fn new(
        level: Level,
        stream: Option<&'s mut write::Stream<'w>>,
        notes_on_copies: bool,
    ) -> Absorbed<'s, 'w> {
        Absorbed {
            reader: Network::default(),
            kept: Vec::new(),
            notes_on_copies,
            distinct: 0,
            stream,
            first: Vec::new(),
            more: Vec::new(),
            dedup: Deduplicator::new(level),
            file_checks: lint::FileChecks::default(),
            diagnostics: Vec::new(),
            id_uses: Vec::new(),
            vocabulary: Vocabulary::default(),
            units_read: 0,
            dropped: Vec::new(),
            refused: false,
            skipped: Vec::new(),
        }
    }

    /// The last part of `file` was absorbed: its file-wide rules run.
    fn finish_file(&mut self, file: FileId) {
        let checks = std::mem::take(&mut self.file_checks);
        let uses = checks.finish(file, &mut self.diagnostics);
        self.id_uses.extend(uses);
    }

    fn absorb(&mut self, file: FileId, file_read: FileRead, skip_invalid: bool) {
        match file_read {
            FileRead::Skipped => self.skipped.push(file),
            FileRead::Refused(d) => {
                self.refused |= !skip_invalid;
                self.diagnostics.push(*d);
            }
            FileRead::Units {
                network,
                rendered,
                units,
                mut part,
                id_uses,
                words,
                error_outside,
            } => {
                self.refused |= error_outside && !skip_invalid;
                let mut wanted = vec![false; network.units.len()];
                for unit in units {
                    let here = Provenance {
                        file,
                        line: unit.line,
                    };
                    match (unit.model, unit.has_error) {
                        (Some(i), false) => wanted[i] = true,
                        (_, true) if skip_invalid => self.dropped.push(here),
                        (_, true) => self.refused = true,
                        (None, false) => {} // an empty unit: nothing to merge
                    }
                }
                // A refused merge writes nothing: only its diagnostics are still gathered.
                if !self.refused {
                    self.deduplicate(file, network, rendered.as_ref(), &wanted);
                }
                self.file_checks.add(file, &mut part, &mut self.diagnostics);
                self.id_uses.extend(id_uses);
                self.vocabulary.absorb(words);
            }
        }
    }

    /// Keeps the first copy of each unit, in order; later copies add to its provenance.
    /// When the units are streamed, `rendered` is their text, read from the part, and a new
    /// unit's text is written instead of the unit kept.
    fn deduplicate(
        &mut self,
        file: FileId,
        network: Network,
        rendered: Option<&write::Rendered>,
        wanted: &[bool],
    ) {
        let arrived = self.reader.absorb_objects(network);
        let arrived = arrived.into_iter().enumerate().zip(wanted);
        for ((index, unit), _) in arrived.filter(|(_, w)| **w) {
            self.units_read += 1;
            let provenance = Provenance {
                file,
                line: unit.origin.line,
            };
            match self.dedup.find_or_insert(&unit, &self.reader) {
                Some(slot) => {
                    if let Some(kept) = self.kept.get(slot) {
                        report_conflicts(kept, &unit, &self.reader, &mut self.diagnostics);
                    }
                    if self.stream.is_none() {
                        self.more.push((slot as u32, provenance));
                    }
                }
                None => {
                    if self.notes_on_copies {
                        self.kept.push(KeptUnit::of(&unit));
                    }
                    self.distinct += 1;
                    match (&mut self.stream, rendered) {
                        (Some(stream), Some(rendered)) => stream.unit(rendered.unit(index)),
                        _ => {
                            self.reader.units.push(unit);
                            self.first.push(provenance);
                        }
                    }
                }
            }
        }
    }
}

/// One syntax unit of a file as merge sees it.
struct UnitRead {
    model: Option<usize>,
    has_error: bool,
    line: u32,
}

/// What reading one file gives merge.
#[allow(clippy::large_enum_variant)] // one per file, short-lived
enum FileRead {
    /// A kitchen or goal list, or a success-rate file.
    Skipped,
    /// JSON that could not be read.
    Refused(Box<Diagnostic>),
    Units {
        network: Network,
        /// The text of the network's units, when they are streamed.
        rendered: Option<write::Rendered>,
        units: Vec<UnitRead>,
        /// The part's diagnostics and what the file-wide rules need of it.
        part: lint::CheckedPart,
        /// The id uses of a file checked whole (JSON).
        id_uses: Vec<lint::ids::IdUse>,
        words: Vocabulary,
        /// An error outside every unit (e.g. invalid UTF-8 in a comment).
        error_outside: bool,
    },
}

/// A file, or one part of a large text file.
struct Piece {
    file: FileId,
    part: crate::syntax::Part,
    /// The file's last piece.
    last: bool,
}

/// A piece read: its file, whether it is the file's last piece, and what it holds.
fn read_piece(
    piece: &Piece,
    source: &crate::source::Source,
    options: &LintOptions,
    skip_vocabulary: bool,
    render: Option<NetworkFormat>,
) -> (FileId, bool, FileRead) {
    let mut read = read_file(piece.file, source, &piece.part, options, skip_vocabulary);
    if let (
        Some(format),
        FileRead::Units {
            network, rendered, ..
        },
    ) = (render, &mut read)
    {
        *rendered = Some(write::Rendered::of(format, network));
    }
    (piece.file, piece.last, read)
}

fn read_file(
    file: FileId,
    source: &crate::source::Source,
    part: &crate::syntax::Part,
    options: &LintOptions,
    skip_vocabulary: bool,
) -> FileRead {
    let whole = part.bytes.len() == source.text.len();
    // About 19 bytes a line in real networks.
    let lines = if whole {
        source.line_count()
    } else {
        part.bytes.len() / 16
    };
    let mut network = Network::with_capacity(lines);
    let mut words = Vocabulary::default();
    let counted = (!skip_vocabulary).then_some(&mut words);
    let (mut linted, id_uses) = match crate::FileKind::of(source) {
        crate::FileKind::Json => {
            // Checked as the text it stands for, with JSON positions.
            use json::lower::{JsonLinted, check_json};
            match check_json(source, file, Some(&mut network), options, counted) {
                JsonLinted::Objects(_) => return FileRead::Skipped,
                JsonLinted::Unreadable(d) => return FileRead::Refused(Box::new(d)),
                JsonLinted::Units(linted) => (
                    lint::CheckedPart {
                        diagnostics: linted.diagnostics,
                        units: linted.units,
                        ..lint::CheckedPart::default()
                    },
                    linted.id_uses,
                ),
            }
        }
        crate::FileKind::Rates => return FileRead::Skipped,
        crate::FileKind::Text => {
            let part = lint::check_part(source, file, part, &mut network, options, counted);
            (part, Vec::new())
        }
    };
    let mut units: Vec<UnitRead> = linted
        .units
        .iter()
        .map(|u| UnitRead {
            model: u.model,
            has_error: false,
            line: u.line,
        })
        .collect();
    let mut error_outside = false;
    for d in linted
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
    {
        // Unit spans are in order: the unit holding an error is found by binary search.
        let at = d.span.start;
        let i = linted.units.partition_point(|u| u.span.end < at);
        match linted.units.get(i) {
            Some(u) if u.span.start <= at => units[i].has_error = true,
            _ => error_outside = true,
        }
    }
    linted.units = Vec::new();
    FileRead::Units {
        network,
        rendered: None,
        units,
        part: linted,
        id_uses,
        words,
        error_outside,
    }
}
