//! `foon lint`: the rules, run over parsed files. Rules see parsed data and return diagnostics;
//! reading files and printing results happen elsewhere.

pub mod allow;
pub mod containment;
pub mod continuity;
mod first_seen;
pub mod fix;
pub mod ids;
pub mod known_motions;
pub mod motion_typos;
pub mod motions;
pub mod objects;
pub mod registry;
pub mod relations;
pub mod structure;
pub mod style;
pub mod units;
pub mod values;
pub mod vocabulary;

use crate::diagnostic::{Diagnostic, Severity, Summary};
use crate::lint::objects::F404;
use crate::model::{FunctionalUnit, Network};
use crate::rule::Rule;
use crate::rule::declare_rule;
use crate::source::{FileId, Source, SourceDb, Span};
use crate::syntax::{self, SyntaxFile};

/// What a per-file rule sees: the source, its syntax tree and its model units.
pub struct FileInput<'a> {
    pub file: FileId,
    pub source: &'a Source,
    pub syntax: &'a SyntaxFile,
    pub network: &'a Network,
    /// For each syntax unit, the index of its model unit in `network`.
    pub units: &'a [Option<usize>],
    /// How the file's three-part times read (the whole file's, for a part of it).
    pub notation: crate::syntax::clock::Notation,
}

impl<'a> FileInput<'a> {
    pub fn diagnostic(
        &self,
        rule: &'static Rule,
        span: Span,
        message: impl Into<String>,
    ) -> Diagnostic {
        Diagnostic::new(rule, self.file, span, message)
    }

    pub fn text(&self, span: Span) -> &'a str {
        self.source.slice(span)
    }

    /// The lines `span` touches, from the first one's start to past the last one's line
    /// ending: what deleting those lines removes.
    pub fn whole_lines(&self, span: Span) -> Span {
        whole_lines(self.source, span)
    }

    pub fn line_number(&self, span: Span) -> usize {
        self.source.line_col(span.start as usize).0
    }

    pub fn model_units(&self) -> impl Iterator<Item = &'a FunctionalUnit> + '_ {
        self.units.iter().flatten().map(|&i| &self.network.units[i])
    }
}

/// [`FileInput::whole_lines`] of a source. Found by looking for the `\n` before the span and
/// the one after it, not through the line index: the repeated-unit rule asks this of every unit
/// while parts are checked on all cores, and the index of a whole large file (built by one
/// thread while the others wait, a word per line) is needed only to print line numbers.
pub fn whole_lines(source: &Source, span: Span) -> Span {
    let text = source.text.as_bytes();
    let start = (span.start as usize).min(text.len());
    let first = memchr::memrchr(b'\n', &text[..start]).map_or(0, |i| i + 1);
    let last = (span.end as usize).max(span.start as usize + 1) - 1;
    let end = text
        .get(last..)
        .and_then(|rest| memchr::memchr(b'\n', rest))
        .map_or(text.len(), |i| last + i + 1);
    Span::new(first, end)
}

/// Everything lint found in one run.
#[derive(Debug, Clone, Default)]
pub struct LintReport {
    pub diagnostics: Vec<Diagnostic>,
    pub files: usize,
}

impl LintReport {
    pub fn summary(&self) -> Summary {
        Summary::count(self.files, &self.diagnostics)
    }

    /// Whether the run fails: any error, or any warning when warnings are denied.
    pub fn fails(&self, deny_warnings: bool) -> bool {
        self.diagnostics.iter().any(|d| {
            d.severity == Severity::Error || (deny_warnings && d.severity == Severity::Warning)
        })
    }
}

/// What a lint run may be given besides the files.
#[derive(Debug, Clone, Default)]
pub struct LintOptions {
    /// The success-rate file (`--motions`): every motion used must have a rate.
    pub rates: Option<crate::motions::RateTable>,
    /// Skip the rule families that only ever warn (style, units): merge needs the errors, not
    /// every warning, and these are a fifth of the linting time.
    pub skip_warning_only_rules: bool,
    /// The size of the parts a large file is linted in ([`PART_BYTES`] when `None`); tests make
    /// it small to cut small files.
    pub part_bytes: Option<usize>,
    /// The motions a label is checked against for typos (F962) when no success-rate file is
    /// given: a configured vocabulary's; the bundled list of cooking verbs when `None`.
    pub known_motions: Option<std::sync::Arc<known_motions::KnownMotions>>,
}

/// A file larger than this is linted in parts of about this size, on all cores (see
/// [`syntax::split`]): large enough that a part's fixed costs do not count, small enough that
/// a few parts per thread are little memory.
pub const PART_BYTES: usize = 1 << 20;

impl LintOptions {
    /// The motions F962 checks against: [`LintOptions::known_motions`] or the bundled list.
    pub fn known_motions(&self) -> std::sync::Arc<known_motions::KnownMotions> {
        self.known_motions
            .clone()
            .unwrap_or_else(known_motions::KnownMotions::shared_bundled)
    }

    /// The parts `source` is linted in ([`syntax::split`]). Cutting reads the whole text: its
    /// pages are handed back here, and come back part by part as [`check_part`] reads them
    /// ([`crate::source::SourceText::release`]).
    pub fn parts(&self, source: &Source) -> Vec<syntax::Part> {
        let parts = syntax::split(source, self.part_bytes.unwrap_or(PART_BYTES));
        source.text.release_all();
        parts
    }
}

/// Lints one FOON text file: parse diagnostics plus every per-file rule.
pub fn lint_text(
    source: &Source,
    file: FileId,
    network: &mut Network,
) -> (Vec<Diagnostic>, Vec<ids::IdUse>) {
    lint_text_with(source, file, network, &LintOptions::default())
}

pub fn lint_text_with(
    source: &Source,
    file: FileId,
    network: &mut Network,
    options: &LintOptions,
) -> (Vec<Diagnostic>, Vec<ids::IdUse>) {
    let mut linted = check_text(source, file, network, options, None);
    if !linted.allows.is_empty() {
        allow::apply(source, file, &linted.allows, &mut linted.diagnostics);
        linted
            .diagnostics
            .sort_by_key(|d| (d.span.start, d.span.end, d.code()));
    }
    (linted.diagnostics, linted.id_uses)
}

/// What linting one text file yields besides its diagnostics.
#[derive(Debug, Default)]
pub struct LintedFile {
    pub diagnostics: Vec<Diagnostic>,
    pub id_uses: Vec<ids::IdUse>,
    /// Each syntax unit, in order.
    pub units: Vec<LintedUnit>,
    /// Its `# foon: allow` comments, not yet applied: the caller applies them once the
    /// findings of the checks across files are in ([`allow::apply`]).
    pub allows: Vec<allow::Allow>,
}

/// One syntax unit of a linted file.
#[derive(Debug, Clone, Copy)]
pub struct LintedUnit {
    /// Its index among the network's units, if it was lowered to one (it has a motion, inputs
    /// and outputs).
    pub model: Option<usize>,
    /// From its first line to its `//`.
    pub span: Span,
    /// Its first line, 1-based.
    pub line: u32,
}

/// Parses, lowers into `network` and checks one FOON text file as a whole; labels are counted
/// into `vocabulary` when one is given. [`lint_with`] lints large files in parts instead, with
/// the same result.
pub fn check_text(
    source: &Source,
    file: FileId,
    network: &mut Network,
    options: &LintOptions,
    vocabulary: Option<&mut vocabulary::Vocabulary>,
) -> LintedFile {
    let whole = syntax::Part::whole(source);
    let mut part = check_part(source, file, &whole, network, options, vocabulary);
    let mut checks = FileChecks::default();
    let mut diagnostics = Vec::new();
    checks.add(file, &mut part, &mut diagnostics);
    let id_uses = checks.finish(file, &mut diagnostics);
    let allows = std::mem::take(&mut part.allows);
    LintedFile {
        diagnostics,
        id_uses,
        units: part.units,
        allows,
    }
}

/// [`check_text`] in parts ([`LintOptions::parts`]) on all cores, with the same result: each
/// part is checked with a network of its own, absorbed into `network` in order, and the rules
/// over the whole file are joined as [`lint_with`] joins them. For a large text that exists only
/// in memory (the FOON text a JSON subgraph stands for), so that no syntax tree of all of it is
/// ever alive. Without a `network` (a lint, which needs only the findings) each part's network
/// is dropped with it, and no unit has a model.
pub fn check_text_in_parts(
    source: &Source,
    file: FileId,
    mut network: Option<&mut Network>,
    options: &LintOptions,
    vocabulary: Option<&mut vocabulary::Vocabulary>,
) -> LintedFile {
    let parts = options.parts(source);
    if parts.len() <= 1 {
        let mut scratch = Network::new();
        let keeps = network.is_some();
        let mut linted = check_text(
            source,
            file,
            network.unwrap_or(&mut scratch),
            options,
            vocabulary,
        );
        if !keeps {
            for unit in &mut linted.units {
                unit.model = None;
            }
        }
        return linted;
    }
    let counting = vocabulary.is_some();
    let check = |part: &syntax::Part| {
        let mut own = Network::new();
        let mut words = vocabulary::Vocabulary::default();
        let counted = counting.then_some(&mut words);
        let checked = check_part(source, file, part, &mut own, options, counted);
        (checked, own, words)
    };
    let mut checks = FileChecks::default();
    let mut diagnostics = Vec::new();
    let mut units = Vec::new();
    let mut allows = Vec::new();
    let mut words = vocabulary::Vocabulary::default();
    crate::pipeline::map_in_order(&parts, check, |(mut part, own, part_words)| {
        match network.as_deref_mut() {
            Some(network) => {
                let offset = network.units.len();
                let arrived = network.absorb_objects(own);
                network.units.extend(arrived);
                units.extend(part.units.drain(..).map(|mut u| {
                    u.model = u.model.map(|m| m + offset);
                    u
                }));
            }
            None => units.extend(part.units.drain(..).map(|mut u| {
                u.model = None;
                u
            })),
        }
        allows.append(&mut part.allows);
        checks.add(file, &mut part, &mut diagnostics);
        words.absorb(part_words);
    });
    if checks.needs_continuity() {
        continuity_in_parts(source, file, options, &mut diagnostics);
    }
    let id_uses = checks.finish(file, &mut diagnostics);
    // A motion typo is one finding per label and file, whichever parts it is used in.
    motion_typos::join_parts(&mut diagnostics);
    if let Some(vocabulary) = vocabulary {
        vocabulary.absorb(words);
    }
    LintedFile {
        diagnostics,
        id_uses,
        units,
        allows,
    }
}

/// What checking one part of a file yields: its diagnostics, its units, and what the rules
/// over the whole file ([`FileChecks`]) need of it.
#[derive(Debug, Default)]
pub struct CheckedPart {
    pub diagnostics: Vec<Diagnostic>,
    /// Each syntax unit of the part, in order (model indices into the part's network).
    pub units: Vec<LintedUnit>,
    pub ids: ids::IdCensus,
    /// Each model unit's fingerprint and motion span, for the repeated-unit rule (empty when
    /// the warning-only rules are skipped).
    pub prints: Vec<units::Print>,
    /// For each F404 of the part (its index in `diagnostics`), the text of its ingredient list
    /// and the list's span: F404 is reported once per distinct list and file.
    pub repeated_lists: Vec<(usize, String, Span)>,
    /// The part's units as F504 compares them across the file.
    pub steps: continuity::Steps,
    /// Mutual containment once per pair and file; F413/F414 for the file's ingredients.
    pub containment: containment::Summary,
    /// F423 findings that the whole file's bracketed relation names decide.
    pub relations: relations::Unsettled,
    /// Each upper-case label of the part (F703 once per label and file): its text, its
    /// finding's index in `diagnostics` and its further uses.
    pub upper_case: Vec<(Box<str>, usize, usize)>,
    /// Whether the part reads as one video's ([`continuity::is_one_video`]): F505 then runs
    /// over the whole file.
    pub video: bool,
    /// The part's `# foon: allow` comments, applied once the run's findings are in.
    pub allows: Vec<allow::Allow>,
}

/// Parses one part of a file ([`syntax::split`]; [`syntax::Part::whole`] for all of it), lowers
/// it into `network` and runs every rule that looks at a line, an object or a unit. Rules that
/// look at the whole file are [`FileChecks`]'; those over the whole run are [`lint_with`]'s.
pub fn check_part(
    source: &Source,
    file: FileId,
    part: &syntax::Part,
    network: &mut Network,
    options: &LintOptions,
    vocabulary: Option<&mut vocabulary::Vocabulary>,
) -> CheckedPart {
    let checked = check_part_text(source, file, part, network, options, vocabulary);
    // Read and checked: only a report's excerpts need its text now.
    source.text.release(part.bytes.clone());
    checked
}

fn check_part_text(
    source: &Source,
    file: FileId,
    part: &syntax::Part,
    network: &mut Network,
    options: &LintOptions,
    vocabulary: Option<&mut vocabulary::Vocabulary>,
) -> CheckedPart {
    let parsed = syntax::parse_part(source, file, part);
    // Every part of a file cut in several has a `//` or an `O` line: only a whole file can
    // have no FOON line.
    let whole_file = part.bytes.len() == source.text.len();
    if whole_file && let Some(not_foon) = not_foon_text(&parsed, source, file) {
        return CheckedPart {
            diagnostics: vec![not_foon],
            // `# foon: allow F110` keeps a file of notes among the inputs.
            allows: allow::collect(&parsed.file, source, false),
            ..CheckedPart::default()
        };
    }
    let notation = part
        .notation
        .unwrap_or_else(|| syntax::clock::Notation::of(&parsed.file));
    let mut written = crate::model::WrittenSymbols::default();
    let units = crate::model::lower_file_recording(
        &parsed.file,
        source,
        file,
        network,
        notation,
        vocabulary.is_some().then_some(&mut written),
    );
    let mut diagnostics = parsed.diagnostics;
    let input = FileInput {
        file,
        source,
        syntax: &parsed.file,
        network,
        units: &units,
        notation,
    };
    structure::check(&input, &mut diagnostics);
    values::check(&input, &mut diagnostics);
    objects::check(&input, &mut diagnostics);
    let mut checked = CheckedPart::default();
    if !options.skip_warning_only_rules {
        let mut fingerprints = crate::model::fingerprint::Fingerprinter::new(network);
        units::check(&input, &mut diagnostics);
        checked.prints = units::prints(&input, &mut fingerprints);
        checked.upper_case = style::check(&input, &mut diagnostics);
        // Kitchen physics and syntax read as something else (all warnings).
        checked.containment = containment::check(&input, &mut diagnostics);
        checked.relations = relations::check(&input, &mut diagnostics);
        checked.steps = continuity::steps(&input, &mut fingerprints);
        checked.video = continuity::is_one_video(&input);
        // F505 reads the whole file in order: here when the part is the whole file, else
        // when all its parts are read (`lint_with`).
        if checked.video && whole_file {
            continuity::Continuity::default().check(&input, &mut fingerprints, &mut diagnostics);
        }
        // With a rate file, a motion it lacks is F905 (with the same did-you-mean).
        if options.rates.is_none() {
            motion_typos::check(&input, &options.known_motions(), &mut diagnostics);
        }
    }
    if let Some(rates) = &options.rates {
        motions::check(&input, rates, &mut diagnostics);
    }
    if let Some(vocabulary) = vocabulary {
        vocabulary.count_file(&input, Some(&written));
    }
    let repeated_lists = repeated_lists(&parsed.file, source, &diagnostics);
    let allows = allow::collect(&parsed.file, source, part.bytes.start != 0);
    let mut census = ids::IdCensus::default();
    census.count(&input);
    let lines = &parsed.file.lines;
    let first_line = parsed.file.first_line;
    let units = parsed
        .file
        .units
        .iter()
        .zip(units)
        .map(|(u, model)| {
            let last = u
                .terminator
                .unwrap_or(u.end_line.saturating_sub(1))
                .min(lines.len().saturating_sub(1));
            let first = u.first_line.min(last);
            LintedUnit {
                model,
                span: lines
                    .get(first)
                    .map_or(Span::default(), |l| l.span.cover(lines[last].span)),
                line: (first_line + first) as u32 + 1,
            }
        })
        .collect();
    CheckedPart {
        diagnostics,
        units,
        ids: census,
        repeated_lists,
        allows,
        ..checked
    }
}

/// The ingredient list of each F404 among `diagnostics`: the list value of the state line that
/// holds its primary span.
fn repeated_lists(
    syntax: &SyntaxFile,
    source: &Source,
    diagnostics: &[Diagnostic],
) -> Vec<(usize, String, Span)> {
    use crate::syntax::ast::{LineKind, StateValue};
    let mut lists = Vec::new();
    for (index, d) in diagnostics.iter().enumerate() {
        if !d.is(&F404) {
            continue;
        }
        let at = d.span.start;
        let line = syntax.lines.partition_point(|l| l.span.end < at);
        if let Some(line) = syntax.lines.get(line)
            && let LineKind::State(state) = &line.kind
            && let Some(StateValue::Ingredients { span, .. }) = &state.value
        {
            lists.push((index, source.slice(*span).to_string(), *span));
        }
    }
    lists
}

/// The rules over a whole file, fed the file's parts in order: repeated units (F503) and
/// steps (F504), ids that are not ids or mixed, one F404 per distinct list, one F412 per pair
/// and one F703 per label, F413/F414 for the file's ingredients, F423 by the file's bracketed
/// relations. A part's findings that join an earlier part's are folded into it.
#[derive(Default)]
pub struct FileChecks {
    ids: ids::IdCensus,
    repeats: units::Repeats,
    conflicts: continuity::Conflicts,
    /// Each distinct repeated-ingredient list of the file so far, and its F404's index in the
    /// run's diagnostics.
    lists: rustc_hash::FxHashMap<String, usize>,
    /// Each pair of labels inside each other so far: its F412's index and its count.
    pairs: rustc_hash::FxHashMap<(u128, u128), (usize, usize)>,
    /// The file's ingredient labels so far, and the F413/F414 findings waiting for them.
    ingredients: rustc_hash::FxHashSet<u128>,
    pending: Vec<(u128, Diagnostic)>,
    /// The relation names the file writes with brackets so far, and the unbracketed names
    /// they decide (with their lines), in the order first seen.
    bracketed: rustc_hash::FxHashSet<Box<str>>,
    unsettled: Vec<(Box<str>, Vec<Span>)>,
    unsettled_at: rustc_hash::FxHashMap<Box<str>, usize>,
    /// Each upper-case label so far: its F703's index and its further uses.
    upper_case: rustc_hash::FxHashMap<Box<str>, (usize, usize)>,
    /// Whether some part reads as one video's, and how many parts were read.
    video: bool,
    parts: usize,
}

impl FileChecks {
    /// Moves the next part's diagnostics to the end of `out` (the run's diagnostics, only ever
    /// appended to while files are read), with the findings over the file so far: its repeated
    /// units and steps, and each F404, F412 or F703 already reported by an earlier part
    /// becoming places (or a count) of that finding.
    pub fn add(&mut self, file: FileId, part: &mut CheckedPart, out: &mut Vec<Diagnostic>) {
        use crate::diagnostic::Label;
        self.ids.absorb(std::mem::take(&mut part.ids));
        self.parts += 1;
        self.video |= part.video;
        let found = std::mem::take(&mut part.diagnostics);
        let mut joined = vec![false; found.len()];
        // Findings of earlier parts that this part's join.
        let lists = std::mem::take(&mut part.repeated_lists);
        for (index, list, span) in &lists {
            if let Some(&first) = self.lists.get(list) {
                joined[*index] = true;
                let mut again = vec![Label {
                    file,
                    span: *span,
                    message: "the same list again".into(),
                }];
                again.extend(
                    found[*index]
                        .secondary
                        .iter()
                        .filter(|l| l.message == "the same list again")
                        .cloned(),
                );
                if let Some(first) = out.get_mut(first) {
                    first.secondary.extend(again);
                    if let (Some(fix), Some(more)) = (&mut first.fix, &found[*index].fix) {
                        fix.edits.extend(more.edits.iter().cloned());
                    }
                }
            }
        }
        let summary = std::mem::take(&mut part.containment);
        for &(pair, index, count) in &summary.pairs {
            if let Some(first) = self.pairs.get_mut(&pair) {
                joined[index] = true;
                first.1 += count;
            }
        }
        let upper_case = std::mem::take(&mut part.upper_case);
        for (text, index, later) in &upper_case {
            if let Some(first) = self.upper_case.get_mut(text) {
                joined[*index] = true;
                let d = &found[*index];
                let places = std::iter::once(d.span).chain(d.secondary.iter().map(|l| l.span));
                let mut shown = 0;
                for span in places {
                    shown += 1;
                    first.1 += 1;
                    if first.1 <= style::F703_PLACES
                        && let Some(finding) = out.get_mut(first.0)
                    {
                        finding.secondary.push(Label {
                            file,
                            span,
                            message: "also here".into(),
                        });
                    }
                }
                first.1 += later + 1 - shown;
                // The fix lowers every use: the part's uses join the first finding's edits.
                if let Some(finding) = out.get_mut(first.0)
                    && let (Some(fix), Some(more)) = (&mut finding.fix, &d.fix)
                {
                    fix.edits.extend(more.edits.iter().cloned());
                }
            }
        }
        // Where each kept finding lands in `out`.
        let mut at = Vec::with_capacity(found.len());
        let mut next = out.len();
        for &j in &joined {
            at.push(next);
            next += usize::from(!j);
        }
        for (index, list, _) in lists {
            if !joined[index] {
                self.lists.insert(list, at[index]);
            }
        }
        for (pair, index, count) in summary.pairs {
            if !joined[index] {
                self.pairs.insert(pair, (at[index], count));
            }
        }
        for (text, index, later) in upper_case {
            if !joined[index] {
                self.upper_case.insert(text, (at[index], later));
            }
        }
        self.ingredients.extend(summary.ingredients);
        self.pending.extend(summary.pending);
        let relations = std::mem::take(&mut part.relations);
        self.bracketed.extend(relations.bracketed);
        for (name, spans) in relations.names {
            match self.unsettled_at.get(&name) {
                Some(&i) => self.unsettled[i].1.extend(spans),
                None => {
                    self.unsettled_at.insert(name.clone(), self.unsettled.len());
                    self.unsettled.push((name, spans));
                }
            }
        }
        out.extend(
            found
                .into_iter()
                .zip(joined)
                .filter(|(_, j)| !j)
                .map(|(d, _)| d),
        );
        self.repeats
            .check(file, &std::mem::take(&mut part.prints), out);
        self.conflicts
            .check(file, &std::mem::take(&mut part.steps), out);
    }

    /// Whether F505 must still run over the file's parts: some part reads as one video's, and
    /// the file was cut (a whole file's part has run it).
    pub fn needs_continuity(&self) -> bool {
        self.video && self.parts > 1
    }

    /// The file's findings that need all of it (ids, the counts of F412 and F703, F413/F414,
    /// F423), and its id uses for the checks across files.
    pub fn finish(self, file: FileId, out: &mut Vec<Diagnostic>) -> Vec<ids::IdUse> {
        for &(index, count) in self.pairs.values() {
            if count > 1
                && let Some(finding) = out.get_mut(index)
            {
                finding
                    .notes
                    .push(containment::repeated_pair_note(count - 1));
            }
        }
        for &(index, later) in self.upper_case.values() {
            if later > style::F703_PLACES
                && let Some(finding) = out.get_mut(index)
            {
                finding.notes.push(style::more_uses_note(later));
            }
        }
        out.extend(
            self.pending
                .into_iter()
                .filter(|(label, _)| self.ingredients.contains(label))
                .map(|(_, d)| d),
        );
        let mut bracketed = relations::known();
        bracketed.extend(self.bracketed.iter().map(|b| &**b));
        for (name, spans) in &self.unsettled {
            relations::check_unsettled(file, name, spans, &bracketed, out);
        }
        self.ids.finish(file, out)
    }
}

/// One F110 for a file with unknown lines and no FOON line at all, instead of one F101 a line.
fn not_foon_text(parsed: &syntax::Parsed, source: &Source, file: FileId) -> Option<Diagnostic> {
    use crate::syntax::ast::LineKind;
    let lines = &parsed.file.lines;
    // A FOON line is nearly always among the first: decided before looking for unknown lines.
    let foon = lines.iter().any(|l| {
        matches!(
            l.kind,
            LineKind::Object(_) | LineKind::State(_) | LineKind::Motion(_) | LineKind::Separator
        )
    });
    if foon {
        return None;
    }
    let Some(first_unknown) = lines.iter().find(|l| matches!(l.kind, LineKind::Unknown)) else {
        // Empty, blank or comments only: a subgraph with nothing in it.
        let what = if source.text.trim().is_empty() {
            "this file is empty"
        } else {
            "this file holds only comments"
        };
        return Some(
            Diagnostic::new(&F110, file, Span::new(0, 0), "not a FOON file")
                .with_label(what)
                .with_note("a subgraph has at least one unit: objects, a motion and `//`")
                .with_help(
                    "lint FOON subgraphs, networks, rate files and JSON; leave other files out (`exclude` in foon.toml)",
                ),
        );
    };
    let unknown = lines
        .iter()
        .filter(|l| matches!(l.kind, LineKind::Unknown))
        .count();
    Some(
        Diagnostic::new(&F110, file, first_unknown.span, "not a FOON file")
            .with_label("no line of this file is an object, state, motion or `//`")
            .with_note(format!("{unknown} lines read, none of them FOON"))
            .with_help("lint FOON subgraphs, networks, rate files and JSON; leave other files out (`exclude` in foon.toml)"),
    )
}

/// Lints every source of a run: `.json` files by shape and schema, success-rate files as such,
/// the rest as FOON text, then the checks that span files. Diagnostics come sorted by file and
/// position.
pub fn lint(db: &SourceDb) -> LintReport {
    lint_with(db, &LintOptions::default())
}

/// One piece of a lint run's work: a whole JSON or rate file, or a part of a text file.
enum Work {
    Json(FileId),
    Rates(FileId),
    Text {
        file: FileId,
        part: syntax::Part,
        /// The file's last part: its file-wide rules run after it.
        last: bool,
    },
}

/// What one piece of work gives.
#[allow(clippy::large_enum_variant)] // a few alive at a time
enum Done {
    Diagnostics(Vec<Diagnostic>),
    /// A JSON subgraph, checked whole as the text it stands for.
    Json {
        diagnostics: Vec<Diagnostic>,
        id_uses: Vec<ids::IdUse>,
        words: vocabulary::Vocabulary,
    },
    Text {
        file: FileId,
        part: CheckedPart,
        words: vocabulary::Vocabulary,
        last: bool,
    },
}

/// [`lint`] with options. Files, and the parts of large files, are checked on all cores and
/// joined in order, so the result is the one of checking each file whole, one after another.
pub fn lint_with(db: &SourceDb, options: &LintOptions) -> LintReport {
    let mut work = Vec::with_capacity(db.len());
    for (file, source) in db.iter() {
        match crate::FileKind::of(source) {
            crate::FileKind::Json => work.push(Work::Json(file)),
            crate::FileKind::Rates => work.push(Work::Rates(file)),
            crate::FileKind::Text => {
                let parts = options.parts(source);
                let count = parts.len();
                work.extend(parts.into_iter().enumerate().map(|(i, part)| Work::Text {
                    file,
                    part,
                    last: i + 1 == count,
                }));
            }
        }
    }
    let check = |work: &Work| match work {
        Work::Json(file) => {
            use crate::json::lower::{JsonLinted, check_json};
            let mut words = vocabulary::Vocabulary::default();
            match check_json(db.get(*file), *file, None, options, Some(&mut words)) {
                JsonLinted::Objects(found) => Done::Diagnostics(found),
                JsonLinted::Units(linted) => Done::Json {
                    diagnostics: linted.diagnostics,
                    id_uses: linted.id_uses,
                    words,
                },
                JsonLinted::Unreadable(d) => Done::Diagnostics(vec![d]),
            }
        }
        Work::Rates(file) => Done::Diagnostics(crate::motions::parse_rates(db.get(*file), *file).1),
        Work::Text { file, part, last } => {
            let source = db.get(*file);
            // A network of the part's own: nothing of it outlives the part.
            let mut network = Network::new();
            let mut words = vocabulary::Vocabulary::default();
            let part = check_part(source, *file, part, &mut network, options, Some(&mut words));
            Done::Text {
                file: *file,
                part,
                words,
                last: *last,
            }
        }
    };
    let mut vocabulary = vocabulary::Vocabulary::default();
    let mut diagnostics = Vec::new();
    let mut id_uses = Vec::new();
    let mut checks = FileChecks::default();
    let mut videos_in_parts = Vec::new();
    let mut allows: Vec<Vec<allow::Allow>> = vec![Vec::new(); db.len()];
    crate::pipeline::map_in_order(&work, check, |done| match done {
        Done::Diagnostics(found) => diagnostics.extend(found),
        Done::Json {
            diagnostics: found,
            id_uses: uses,
            words,
        } => {
            diagnostics.extend(found);
            id_uses.extend(uses);
            vocabulary.absorb(words);
        }
        Done::Text {
            file,
            mut part,
            words,
            last,
        } => {
            allows[file.0 as usize].append(&mut part.allows);
            checks.add(file, &mut part, &mut diagnostics);
            vocabulary.absorb(words);
            if last {
                let checks = std::mem::take(&mut checks);
                if checks.needs_continuity() {
                    videos_in_parts.push(file);
                }
                id_uses.extend(checks.finish(file, &mut diagnostics));
            }
        }
    });
    for file in videos_in_parts {
        continuity_in_parts(db.get(file), file, options, &mut diagnostics);
    }
    ids::check_run(&id_uses, &mut diagnostics);
    vocabulary.check(&mut diagnostics);
    // A network's vocabulary is a table of a million labels: freed while the report is made.
    crate::dispose::dispose(vocabulary);
    motion_typos::join_parts(&mut diagnostics);
    one_finding_per_motion_typo(&mut diagnostics);
    // Stable, on all cores: the order of one sequential stable sort.
    {
        use rayon::prelude::*;
        diagnostics.par_sort_by_key(|d| (d.file, d.span.start, d.span.end, d.code()));
    }
    allow::apply_all(db, &allows, &mut diagnostics);
    LintReport {
        diagnostics,
        files: db.len(),
    }
}

/// F505 over a file linted in parts that reads as one video: its parts parsed and lowered
/// again on all cores (a video this large is rare; keeping every part's objects for it in
/// every large file would cost more), their units read in order.
fn continuity_in_parts(
    source: &Source,
    file: FileId,
    options: &LintOptions,
    out: &mut Vec<Diagnostic>,
) {
    let parts = options.parts(source);
    let mut made_so_far = continuity::Continuity::default();
    let lower = |part: &syntax::Part| {
        let parsed = syntax::parse_part(source, file, part);
        let notation = part
            .notation
            .unwrap_or_else(|| syntax::clock::Notation::of(&parsed.file));
        let mut network = Network::new();
        let units = crate::model::lower_file_in(&parsed.file, source, file, &mut network, notation);
        (parsed.file, network, units, notation)
    };
    crate::pipeline::map_in_order(&parts, lower, |(syntax, network, units, notation)| {
        let input = FileInput {
            file,
            source,
            syntax: &syntax,
            network: &network,
            units: &units,
            notation,
        };
        let mut prints = crate::model::fingerprint::Fingerprinter::new(&network);
        made_so_far.check(&input, &mut prints, out);
    });
}

/// Drops each F961 about a motion label that F962 or F905 already reports at the same place:
/// a motion typo is one finding, with the fix of the rule that knows the vocabulary.
pub fn one_finding_per_motion_typo(diagnostics: &mut Vec<Diagnostic>) {
    let reported: rustc_hash::FxHashSet<(FileId, Span)> = diagnostics
        .iter()
        .filter(|d| d.is(&motion_typos::F962) || d.is(&motions::F905))
        .map(|d| (d.file, d.span))
        .collect();
    if reported.is_empty() {
        return;
    }
    diagnostics.retain(|d| {
        !(d.is(&vocabulary::F961)
            && d.message.starts_with(vocabulary::MOTION_VARIANT_PREFIX)
            && reported.contains(&(d.file, d.span)))
    });
}

// The rules reported here.

declare_rule! {
    F110 {
        name: "not-foon-text",
        family: Syntax,
        severity: Error,
        fix: None,
        summary: "A `.txt` file has no FOON line at all (no `O`, `S`, `M` or `//`).",
        explanation: "A file of another kind (a list of utensils, notes) among the subgraphs. It is reported once, not once per line.",
        bad: "knife\nspoon\ncutting board\n",
        good: "O\tknife\t1\nM\tchop\nO\tonion\t0\nS\tchopped\n//\n",
    }
}

#[cfg(test)]
mod tests {
    use super::whole_lines;
    use crate::source::{Source, Span};

    /// The lines a span touches, as the line index finds them.
    fn by_index(source: &Source, span: Span) -> Span {
        let first = source.line_index(span.start as usize);
        let last = source.line_index((span.end as usize).max(span.start as usize + 1) - 1);
        let end = source.line_start(last + 1).unwrap_or(source.text.len());
        Span::new(source.line_start(first).unwrap_or(0), end)
    }

    #[test]
    fn whole_lines_agree_with_the_line_index() {
        for text in [
            "",
            "\n",
            "a",
            "a\n",
            "ab\n\ncd\nef",
            "O\tx\t0\nM\tcut\n//\n\n",
        ] {
            let source = Source::new("t.txt", text);
            let len = text.len() + 2;
            for start in 0..len {
                for end in 0..len {
                    let span = Span::new(start, end);
                    assert_eq!(
                        whole_lines(&source, span),
                        by_index(&source, span),
                        "{text:?} {start}..{end}"
                    );
                }
            }
        }
    }
}
