//! Vocabulary rules, over every file of a run at once: a label that differs from a more
//! frequent label of the same kind only by a plural ending, one inserted or deleted character,
//! two neighbours swapped, a doubled letter moved (`cinammon`/`cinnamon`) or, for objects, one
//! vowel for another (`tobasco`/`tabasco`, `raman`/`ramen`) is probably a misspelling of it. It
//! is reported in every file that uses it, at its first use there, with the file's other uses as
//! secondary labels.
//!
//! Linear in the vocabulary (and n log n for sorting its indexes): candidates come from a
//! deletion index (each label and each label with one character deleted; labels with a variant
//! in common are neighbours once it is sorted, so one pass over it pairs them) and a squeeze
//! index (doubled letters made single), never from comparing all pairs. The indexes hold 32-bit
//! hashes of the variants, not the variants: a candidate is always tested exactly. The check
//! runs on all cores and reports in the order of the sorted labels.

use super::FileInput;
use crate::diagnostic::{Diagnostic, Edit, Fix};
use crate::model::{Symbol, WrittenSymbols};
use crate::rule::declare_rule;
use crate::source::{FileId, Span};
use crate::syntax::ast::{LineKind, StateValue};
use rustc_hash::{FxHashMap, FxHashSet};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Object labels, related objects and ingredients.
    Object,
    State,
    Motion,
}

impl Kind {
    fn noun(self) -> &'static str {
        match self {
            Kind::Object => "object",
            Kind::State => "state",
            Kind::Motion => "motion",
        }
    }
}

/// The uses of each label in one file, gathered by symbol ([`Vocabulary::count_file`]).
struct FileCounts<'a> {
    input: &'a FileInput<'a>,
    /// Per kind, by symbol: 1 + the index in `entries` of the symbol's label.
    by_symbol: [Vec<u32>; 3],
    /// Per kind, labels without a symbol (not interned by lowering, nor in the network), by
    /// their text: the index in `entries`.
    by_text: FxHashMap<(Kind, &'a str), u32>,
    /// Each label's uses, in the order the labels were first seen.
    entries: Vec<LabelUses<'a>>,
}

/// One label's uses in one file, as [`FileCounts`] gathers them.
struct LabelUses<'a> {
    kind: Kind,
    label: &'a str,
    count: usize,
    places: smallvec::SmallVec<[Span; PLACES]>,
}

impl<'a> FileCounts<'a> {
    fn new(input: &'a FileInput<'a>) -> FileCounts<'a> {
        let symbols = input.network.symbols.len();
        FileCounts {
            input,
            by_symbol: std::array::from_fn(|_| vec![0; symbols]),
            by_text: FxHashMap::default(),
            entries: Vec::new(),
        }
    }

    /// One use of the label written at `span`, whose symbol is `symbol` when known.
    fn add(&mut self, kind: Kind, symbol: Symbol, span: Span) {
        let symbol = match symbol {
            Symbol::NONE => self.input.network.symbols.get(self.input.text(span)),
            known => Some(known),
        };
        let index = match symbol {
            Some(symbol) => {
                let slot = &mut self.by_symbol[kind as usize][symbol.0 as usize];
                if *slot == 0 {
                    self.entries
                        .push(LabelUses::new(kind, self.input.text(span)));
                    *slot = self.entries.len() as u32;
                }
                *slot as usize - 1
            }
            None => {
                let text = self.input.text(span);
                let next = self.entries.len() as u32;
                let index = *self.by_text.entry((kind, text)).or_insert(next);
                if index == next {
                    self.entries.push(LabelUses::new(kind, text));
                }
                index as usize
            }
        };
        let uses = &mut self.entries[index];
        uses.count += 1;
        if uses.places.len() < PLACES {
            uses.places.push(span);
        }
    }
}

impl<'a> LabelUses<'a> {
    fn new(kind: Kind, label: &'a str) -> LabelUses<'a> {
        LabelUses {
            kind,
            label,
            count: 0,
            places: smallvec::SmallVec::new(),
        }
    }
}

/// How an F961 about a motion label begins (F962 and F905 take precedence over it).
pub const MOTION_VARIANT_PREFIX: &str = "motion `";

/// How many uses of a label are kept per file, to name in a finding.
const PLACES: usize = 8;

/// A label's uses in one file.
#[derive(Debug, Clone)]
struct FileUses {
    file: FileId,
    count: usize,
    /// The first uses, in order (at most [`PLACES`]).
    places: Vec<Span>,
}

#[derive(Debug, Default, Clone)]
struct Entry {
    count: usize,
    /// One record per file that uses the label, in the order the files were counted.
    files: Vec<FileUses>,
}

impl Entry {
    /// Adds one file's uses; the next part of the same file (a large file is counted in parts)
    /// continues that file's record.
    fn add_file(&mut self, uses: FileUses) {
        self.count += uses.count;
        match self.files.last_mut() {
            Some(last) if last.file == uses.file => {
                last.count += uses.count;
                let room = PLACES.saturating_sub(last.places.len());
                last.places.extend(uses.places.into_iter().take(room));
            }
            _ => self.files.push(uses),
        }
    }

    fn first_place(&self) -> Option<(FileId, Span)> {
        let uses = self.files.first()?;
        Some((uses.file, *uses.places.first()?))
    }
}

/// Label counts of one run, per kind.
#[derive(Debug, Default, Clone)]
pub struct Vocabulary {
    labels: [FxHashMap<Box<str>, Entry>; 3],
    /// The files that read as one video's subgraph (see `continuity::is_one_video`): two labels
    /// used in one of them name two things.
    videos: FxHashSet<FileId>,
}

impl Vocabulary {
    /// Moves the places in `file` through `map` (a JSON file's units are checked as text, and
    /// their places mapped back to the JSON).
    pub fn map_spans(&mut self, file: FileId, map: &dyn Fn(Span) -> Span) {
        for entry in self.labels.iter_mut().flat_map(|m| m.values_mut()) {
            for uses in entry.files.iter_mut().filter(|uses| uses.file == file) {
                for span in &mut uses.places {
                    *span = map(*span);
                }
            }
        }
    }

    /// Adds the counts of another run's part (e.g. one file read on another thread).
    pub fn absorb(&mut self, other: Vocabulary) {
        for (kind, map) in other.labels.into_iter().enumerate() {
            let mine = &mut self.labels[kind];
            for (label, entry) in map {
                let slot = mine.entry(label).or_default();
                for uses in entry.files {
                    slot.add_file(uses);
                }
            }
        }
        self.videos.extend(other.videos);
    }

    /// [`Vocabulary::absorb`] without taking `other`: a language server keeps each file's
    /// counts and joins them again after every edit, copying only the labels new to `self`.
    pub fn absorb_ref(&mut self, other: &Vocabulary) {
        for (kind, map) in other.labels.iter().enumerate() {
            let mine = &mut self.labels[kind];
            for (label, entry) in map {
                let slot = match mine.get_mut(label) {
                    Some(slot) => slot,
                    None => mine.entry(label.clone()).or_default(),
                };
                slot.count += entry.count;
                slot.files.extend(entry.files.iter().cloned());
            }
        }
        self.videos.extend(other.videos.iter().copied());
    }

    /// Counts the labels of one file (or part of one). `written` holds the symbols lowering
    /// interned where the labels are written: each use is then counted by its symbol, and
    /// only each distinct label is looked up by its text, once.
    pub fn count_file(&mut self, input: &FileInput, written: Option<&WrittenSymbols>) {
        if super::continuity::is_one_video(input) {
            self.videos.insert(input.file);
        }
        let empty = WrittenSymbols::default();
        let written = written.unwrap_or(&empty);
        let at = |list: &[Symbol], i: usize| list.get(i).copied().unwrap_or(Symbol::NONE);
        let mut counts = FileCounts::new(input);
        for (index, line) in input.syntax.lines.iter().enumerate() {
            match &line.kind {
                LineKind::Object(o) => {
                    if let Some(label) = o.label {
                        counts.add(Kind::Object, at(&written.line, index), label);
                    }
                }
                LineKind::Motion(m) => {
                    if let Some(label) = input.syntax.motion(*m).label {
                        counts.add(Kind::Motion, at(&written.line, index), label);
                    }
                }
                LineKind::State(s) => {
                    if let Some(name) = s.name {
                        counts.add(Kind::State, at(&written.line, index), name);
                    }
                    match &s.value {
                        Some(StateValue::Object { inner, .. }) => {
                            counts.add(Kind::Object, at(&written.inner, index), *inner)
                        }
                        Some(StateValue::Ingredients { items, .. }) => {
                            let spans = input.syntax.spans(*items);
                            for (k, &item) in spans.iter().enumerate() {
                                let symbol = at(&written.spans, items.start as usize + k);
                                counts.add(Kind::Object, symbol, item);
                            }
                        }
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        for uses in counts.entries {
            let file_uses = FileUses {
                file: input.file,
                count: uses.count,
                places: uses.places.into_vec(),
            };
            self.add_uses(uses.kind, uses.label, file_uses);
        }
    }

    /// All the uses of one label in one file.
    fn add_uses(&mut self, kind: Kind, label: &str, uses: FileUses) {
        let map = &mut self.labels[kind as usize];
        let entry = match map.get_mut(label) {
            Some(entry) => entry,
            None => map.entry(label.into()).or_default(),
        };
        entry.add_file(uses);
    }

    /// F961 for each label with a more frequent near-identical label of its kind: one finding
    /// per file that uses it. On all cores: the labels are sorted, indexed and judged in
    /// parallel, and the findings come in the order of the sorted labels, as one pass gives.
    pub fn check(&self, out: &mut Vec<Diagnostic>) {
        use rayon::prelude::*;
        for kind in [Kind::Object, Kind::State, Kind::Motion] {
            let map = &self.labels[kind as usize];
            let mut sorted: Vec<(&str, &Entry)> = map.iter().map(|(l, e)| (&**l, e)).collect();
            // Labels are distinct keys: an unstable sort gives the one order.
            sorted.par_sort_unstable_by(|a, b| a.0.cmp(b.0));
            // The labels copied side by side in their order, where the candidate tests read
            // them (a label's variants are mostly its neighbours), not scattered over the heap.
            let arena: String = sorted.iter().map(|(l, _)| *l).collect();
            let mut at = 0;
            let labels: Vec<(&str, &Entry)> = sorted
                .iter()
                .map(|&(l, e)| {
                    at += l.len();
                    (&arena[at - l.len()..at], e)
                })
                .collect();
            drop(sorted);
            let names: Vec<&str> = labels.iter().map(|(l, _)| *l).collect();
            let mut by_variant = variants(&names);
            by_variant.par_sort_unstable();
            let near = self.near_pairs(kind, &labels, &by_variant);
            drop(by_variant);
            let index = Index {
                labels: &labels,
                near: &near,
                by_squeeze: HashIndex::new(
                    names
                        .par_iter()
                        .enumerate()
                        .filter(|(_, label)| label.len() <= MAX_VARIANT_LENGTH)
                        .map(|(i, label)| (text_hash(&squeeze(label)), i as u32))
                        .collect(),
                ),
            };
            let found: Vec<Diagnostic> = labels
                .par_iter()
                .enumerate()
                .with_min_len(256)
                .flat_map_iter(|(i, &(label, entry))| {
                    let better = self.more_frequent(kind, i as u32, label, entry, &index);
                    better.into_iter().flat_map(move |(better, better_entry)| {
                        entry.files.iter().filter_map(move |uses| {
                            variant_finding(kind, label, entry, uses, better, better_entry)
                        })
                    })
                })
                .collect();
            out.extend(found);
        }
    }

    /// The pairs (label, other) of the sorted `labels` that differ by one character more or
    /// less or by one slip (the tests of [`Vocabulary::more_frequent`]), where `other` is
    /// [`more_used`] (no other is ever suggested), by the labels' numbers, sorted. `variants` is the deletion index sorted by hash: two labels with a
    /// variant in common (or with variants of one hash, which the exact tests turn away) are
    /// neighbours in it, so one pass over its runs of equal hashes finds every pair that
    /// looking up each label's variants would, without a lookup per variant (a cache miss
    /// each, in an index of millions).
    fn near_pairs(
        &self,
        kind: Kind,
        labels: &[(&str, &Entry)],
        variants: &[(u32, u32)],
    ) -> Vec<(u32, u32)> {
        use rayon::prelude::*;
        let lengths: Vec<usize> = labels.par_iter().map(|(l, _)| char_count(l)).collect();
        // Pieces of the sorted index for the threads, each cut where a hash ends (a run of one
        // hash is never split), so that no list of its runs is made.
        let pieces = 64 * rayon::current_num_threads().max(1);
        let mut cuts = vec![0];
        for k in 1..pieces {
            let at = (variants.len() * k / pieces).max(*cuts.last().unwrap_or(&0));
            let hash = variants.get(at).map(|&(h, _)| h);
            let at = at + variants[at..].partition_point(|&(h, _)| Some(h) == hash);
            cuts.push(at);
        }
        cuts.push(variants.len());
        cuts.dedup();
        let lengths = &lengths;
        // Only the labels whose variants a lookup would have asked for (five characters or
        // more, not too long) look through their runs: a run of many short labels (`a1`,
        // `a2`, … all less one character `a`) costs its length, not its square.
        let asks = move |a: u32| {
            lengths[a as usize] >= 5 && labels[a as usize].0.len() <= MAX_VARIANT_LENGTH
        };
        let mut pairs: Vec<(u32, u32)> = cuts
            .par_windows(2)
            .flat_map_iter(|cut| {
                let mut found = Vec::new();
                let piece = &variants[cut[0]..cut[1]];
                let mut start = 0;
                while start < piece.len() {
                    let hash = piece[start].0;
                    let mut end = start + 1;
                    while end < piece.len() && piece[end].0 == hash {
                        end += 1;
                    }
                    let run = &piece[start..end];
                    if run.len() > 1 {
                        for &(_, a) in run.iter().filter(|&&(_, a)| asks(a)) {
                            let used = labels[a as usize].1;
                            for &(_, b) in run {
                                // Only a more used label is ever suggested: the counts first,
                                // and the text tests only for the pairs that pass them.
                                if a != b
                                    && more_used(labels[b as usize].1, used)
                                    && self.near(kind, labels, lengths, a, b)
                                {
                                    found.push((a, b));
                                }
                            }
                        }
                    }
                    start = end;
                }
                found
            })
            .collect();
        pairs.par_sort_unstable();
        pairs.dedup();
        pairs
    }

    /// Whether `other` (by number) is a candidate for `label`: one character more or less, in
    /// labels of six or more; two neighbours swapped, in labels of six or more; or one vowel
    /// for another in object labels of five or more that no one video uses both of.
    fn near(
        &self,
        kind: Kind,
        labels: &[(&str, &Entry)],
        lengths: &[usize],
        label: u32,
        other: u32,
    ) -> bool {
        let ((label, entry), length) = (labels[label as usize], lengths[label as usize]);
        if length < 5 || label.len() > MAX_VARIANT_LENGTH {
            return false;
        }
        let ((other, other_entry), other_length) =
            (labels[other as usize], lengths[other as usize]);
        // One character more or less, in labels of six or more.
        let indel = length >= 6
            && other_length >= 6
            && other_length.abs_diff(length) == 1
            && one_inserted(label, other);
        let slip = other_length == length
            && match one_slip(label, other) {
                Some(Slip::Swap) => length >= 6,
                // Substitutions (`batter`/`butter`) are too often two real words: only a vowel
                // for a vowel in an object label, and only when no one video uses both.
                Some(Slip::Vowel) => kind == Kind::Object && !self.together(entry, other_entry),
                None => false,
            };
        indel || slip
    }

    fn more_frequent<'a>(
        &'a self,
        kind: Kind,
        number: u32,
        label: &str,
        entry: &Entry,
        index: &Index<'a>,
    ) -> Option<(&'a str, &'a Entry)> {
        let map = &self.labels[kind as usize];
        let mut candidates: Vec<(&'a str, &'a Entry)> = plural_forms(label)
            .into_iter()
            .filter_map(|p| map.get_key_value(p.as_str()).map(|(k, e)| (&**k, e)))
            .collect();
        let length = char_count(label);
        // The labels one character or one slip away.
        let near = index.near;
        let from = near.partition_point(|&(a, _)| a < number);
        let to = from + near[from..].partition_point(|&(a, _)| a == number);
        candidates.extend(
            near[from..to]
                .iter()
                .map(|&(_, o)| index.labels[o as usize]),
        );
        if length >= 6 {
            // The same letters with a doubled one moved: `cinammon` for `cinnamon`.
            let squeezed = squeeze(label);
            candidates.extend(index.get(&index.by_squeeze, text_hash(&squeezed)).filter(
                |(o, e)| {
                    more_used(e, entry) && o.chars().count() == length && squeeze(o) == squeezed
                },
            ));
        }
        candidates
            .into_iter()
            .filter(|(c, _)| *c != label)
            .filter(|(_, e)| more_used(e, entry))
            .max_by(|a, b| a.1.count.cmp(&b.1.count).then(b.0.cmp(a.0)))
    }

    /// Whether some one-video file uses both labels.
    fn together(&self, a: &Entry, b: &Entry) -> bool {
        let files: FxHashSet<FileId> = a
            .files
            .iter()
            .map(|u| u.file)
            .filter(|f| self.videos.contains(f))
            .collect();
        b.files.iter().any(|u| files.contains(&u.file))
    }
}

/// Whether `candidate` may be suggested for a label used as `entry` says: more uses, and in at
/// least as many files (a label most files write, `tongs` in 50 files, `tong` 162 times in
/// fewer, is the convention, not a slip).
fn more_used(candidate: &Entry, entry: &Entry) -> bool {
    candidate.count > entry.count && candidate.files.len() >= entry.files.len()
}

/// The F961 of `label` in the file of `uses`, pointing to the more frequent `better`.
fn variant_finding(
    kind: Kind,
    label: &str,
    entry: &Entry,
    uses: &FileUses,
    better: &str,
    better_entry: &Entry,
) -> Option<Diagnostic> {
    let &first = uses.places.first()?;
    let mut d = Diagnostic::new(
        &F961,
        uses.file,
        first,
        format!(
            "{} `{label}` looks like a variant of `{better}`",
            kind.noun()
        ),
    )
    .with_label(format!(
        "{} use{} in this file",
        uses.count,
        if uses.count == 1 { "" } else { "s" }
    ))
    .with_note(format!(
        "`{better}` is used {} times, `{label}` {} time{} in {} file{}",
        better_entry.count,
        entry.count,
        if entry.count == 1 { "" } else { "s" },
        entry.files.len(),
        if entry.files.len() == 1 { "" } else { "s" }
    ))
    .with_help(format!(
        "write `{better}`, unless `{label}` is really another {}",
        kind.noun()
    ))
    // Every use kept (a run of `--fix` takes the rest in its next rounds).
    .with_fix(Fix::unsafe_edit(
        format!("use the network's spelling `{better}`"),
        uses.places
            .iter()
            .map(|&s| Edit::replace(s, better))
            .collect(),
    ));
    for &s in uses.places.iter().skip(1) {
        d = d.with_secondary(uses.file, s, "also here");
    }
    if let Some((f, s)) = better_entry.first_place() {
        d = d.with_secondary(f, s, format!("`{better}` here"));
    }
    Some(d)
}

/// The deletion index's entries of `names`: each label and each label with one character
/// deleted, hashed, with the label's number. Filled on all cores into one array of the exact
/// size (it is the largest thing the check holds: some fifteen million entries for a million
/// labels).
fn variants(names: &[&str]) -> Vec<(u32, u32)> {
    use rayon::prelude::*;
    let count = |label: &str| {
        1 + if label.len() > MAX_VARIANT_LENGTH {
            0
        } else {
            label.chars().count()
        }
    };
    const CHUNK: usize = 4096;
    let sizes: Vec<usize> = names
        .par_chunks(CHUNK)
        .map(|chunk| chunk.iter().map(|l| count(l)).sum())
        .collect();
    let mut entries = vec![(0u32, 0u32); sizes.iter().sum()];
    let mut slices = Vec::with_capacity(sizes.len());
    let mut rest = entries.as_mut_slice();
    for &size in &sizes {
        let (head, tail) = rest.split_at_mut(size);
        slices.push(head);
        rest = tail;
    }
    slices
        .into_par_iter()
        .zip(names.par_chunks(CHUNK))
        .enumerate()
        .for_each(|(c, (slots, chunk))| {
            let mut buffer = String::new();
            let mut slots = slots.iter_mut();
            for (j, label) in chunk.iter().enumerate() {
                let i = (c * CHUNK + j) as u32;
                for_each_deletion(label, &mut buffer, |variant| {
                    if let Some(slot) = slots.next() {
                        *slot = (text_hash(variant), i);
                    }
                });
            }
        });
    entries
}

/// The candidate indexes of one kind.
struct Index<'a> {
    /// The labels and their counts, by the numbers the indexes hold.
    labels: &'a [(&'a str, &'a Entry)],
    /// Each label's candidates one character or one slip away ([`Vocabulary::near_pairs`]).
    near: &'a [(u32, u32)],
    /// Each label with doubled letters made single, to the labels.
    by_squeeze: HashIndex,
}

impl<'a> Index<'a> {
    /// The labels whose text in `index` has this hash.
    fn get<'i>(
        &self,
        index: &'i HashIndex,
        hash: u32,
    ) -> impl Iterator<Item = &'a (&'a str, &'a Entry)> + 'i
    where
        'a: 'i,
    {
        let labels = self.labels;
        index.get(hash).map(move |i| &labels[i as usize])
    }
}

/// A multimap from a text's 32-bit hash to label numbers (the squeezed labels): one sorted
/// array of pairs and the start of each bucket of hashes (by their top bits), so a lookup is
/// one bucket's scan.
struct HashIndex {
    entries: Vec<(u32, u32)>,
    starts: Vec<u32>,
    shift: u32,
}

impl HashIndex {
    fn new(mut entries: Vec<(u32, u32)>) -> HashIndex {
        use rayon::prelude::*;
        entries.par_sort_unstable();
        // About two entries a bucket: the buckets' starts are a quarter of the entries' size.
        let bits = (entries.len().max(1).next_power_of_two().trailing_zeros())
            .saturating_sub(1)
            .clamp(1, 24);
        let shift = 32 - bits;
        let mut starts = vec![0u32; (1 << bits) + 1];
        for &(hash, _) in &entries {
            starts[(hash >> shift) as usize + 1] += 1;
        }
        for i in 1..starts.len() {
            starts[i] += starts[i - 1];
        }
        HashIndex {
            entries,
            starts,
            shift,
        }
    }

    fn get(&self, hash: u32) -> impl Iterator<Item = u32> + '_ {
        let bucket = (hash >> self.shift) as usize;
        let range = self.starts[bucket] as usize..self.starts[bucket + 1] as usize;
        self.entries[range]
            .iter()
            .filter(move |&&(h, _)| h == hash)
            .map(|&(_, i)| i)
    }
}

/// A text's 32-bit hash for [`HashIndex`].
fn text_hash(text: &str) -> u32 {
    use std::hash::{BuildHasher, Hasher};
    let mut hasher = rustc_hash::FxBuildHasher.build_hasher();
    hasher.write(text.as_bytes());
    let h = hasher.finish();
    (h ^ (h >> 32)) as u32
}

/// How two labels of one length differ by one slip.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slip {
    /// Two neighbouring characters swapped.
    Swap,
    /// One vowel written for another.
    Vowel,
}

/// How `a` and `b` differ, if by one slip; compared byte by byte without allocating (the
/// vowels are ASCII, and a swap of two multi-byte characters is not looked for).
fn one_slip(a: &str, b: &str) -> Option<Slip> {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return None;
    }
    let mut differ = [0usize; 2];
    let mut count = 0;
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        if x != y {
            if count == 2 {
                return None;
            }
            differ[count] = i;
            count += 1;
        }
    }
    let vowel = |c: u8| b"aeiou".contains(&c);
    let [i, j] = differ;
    match count {
        1 if vowel(a[i]) && vowel(b[i]) => Some(Slip::Vowel),
        2 if j == i + 1 && a[i] == b[j] && a[j] == b[i] => Some(Slip::Swap),
        _ => None,
    }
}

/// The number of characters, without decoding when the label is ASCII (nearly all are).
fn char_count(label: &str) -> usize {
    if label.is_ascii() {
        label.len()
    } else {
        label.chars().count()
    }
}

/// Whether one of `a` and `b` is the other with one character inserted (their lengths differ by
/// one): a walk over both, without allocating.
fn one_inserted(a: &str, b: &str) -> bool {
    let (short, long) = if char_count(a) < char_count(b) {
        (a, b)
    } else {
        (b, a)
    };
    let mut short = short.chars().peekable();
    let mut skipped = false;
    for c in long.chars() {
        if short.peek() == Some(&c) {
            short.next();
        } else if skipped {
            return false;
        } else {
            skipped = true;
        }
    }
    short.next().is_none()
}

/// The label with each run of one repeated character made single: `cinnamon` and `cinammon`
/// are both `cinamon`.
fn squeeze(label: &str) -> String {
    let mut out = String::with_capacity(label.len());
    let mut last = None;
    for c in label.chars() {
        if last != Some(c) {
            out.push(c);
        }
        last = Some(c);
    }
    out
}

/// Labels longer than this get no one-character variants (no real label is that long, and the
/// variants of a label cost memory quadratic in its length).
const MAX_VARIANT_LENGTH: usize = 64;

/// Calls `each` with the label itself and the label with each single character deleted (built
/// in `buffer`, not allocated one by one).
fn for_each_deletion(label: &str, buffer: &mut String, mut each: impl FnMut(&str)) {
    each(label);
    if label.len() > MAX_VARIANT_LENGTH {
        return;
    }
    for (i, c) in label.char_indices() {
        buffer.clear();
        buffer.push_str(&label[..i]);
        buffer.push_str(&label[i + c.len_utf8()..]);
        each(buffer);
    }
}

/// Singular and plural forms of the last word: `tomato`/`tomatoes`, `berry`/`berries`, `egg`/`eggs`.
fn plural_forms(label: &str) -> Vec<String> {
    let mut forms = vec![format!("{label}s"), format!("{label}es")];
    if let Some(stem) = label.strip_suffix('y') {
        forms.push(format!("{stem}ies"));
    }
    if let Some(stem) = label.strip_suffix("ies") {
        forms.push(format!("{stem}y"));
    }
    if let Some(stem) = label.strip_suffix("es") {
        forms.push(stem.to_string());
    }
    if let Some(stem) = label.strip_suffix('s') {
        forms.push(stem.to_string());
    }
    forms.retain(|f| f.len() >= 3);
    forms
}

// The rules reported here.

declare_rule! {
    F961 {
        name: "label-variant",
        family: Vocabulary,
        severity: Warning,
        fix: Unsafe,
        summary: "A label differs from a more frequent label of the same kind by a plural ending, one inserted or deleted character, two swapped neighbours, a moved doubled letter, or (objects) one vowel for another.",
        explanation: "Labels are compared exactly, so `tomatoes` and `tomato`, or `drinking glas` and `drinking glass`, are different objects: units that should connect do not. Checked over all files of a run (lint and merge), and reported in every file that uses the variant, at its first use there, with the file's other uses as secondary labels. The slips counted: a plural ending; one character more or less, or two neighbours swapped, in labels of six characters or more; a doubled letter moved (`cinammon` for `cinnamon`); and, in object labels of five or more, one vowel for another (`tobasco sauce`, `raman`), unless one video's file uses both labels (`batter` and `butter` are both real, and recipes use both). The other label must be used more often and in at least as many files (`tongs`, written in 50 files, is not a variant of the more frequent `tong`).",
        bad: "O\tdrinking glas\t0   (once; `drinking glass` 40 times)\n",
        good: "O\tdrinking glass\t0\n",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lint::FileInput;
    use crate::model::{Network, lower_file_recording};
    use crate::source::Source;

    /// One label: its kind, text, count, and per file its count and places.
    type Row = (usize, String, usize, Vec<(FileId, usize, Vec<Span>)>);

    /// The oracle: one use counted by its text, as labels were counted before they were
    /// counted by symbol.
    fn add(words: &mut Vocabulary, kind: Kind, label: &str, file: FileId, span: Span) {
        let map = &mut words.labels[kind as usize];
        let entry = match map.get_mut(label) {
            Some(entry) => entry,
            None => map.entry(label.into()).or_default(),
        };
        entry.count += 1;
        match entry.files.last_mut() {
            Some(uses) if uses.file == file => {
                uses.count += 1;
                if uses.places.len() < PLACES {
                    uses.places.push(span);
                }
            }
            _ => entry.files.push(FileUses {
                file,
                count: 1,
                places: vec![span],
            }),
        }
    }

    /// Every label's count and places, in a fixed order.
    fn table(words: &Vocabulary) -> Vec<Row> {
        let mut rows: Vec<_> = words
            .labels
            .iter()
            .enumerate()
            .flat_map(|(kind, map)| {
                map.iter().map(move |(label, entry)| {
                    let files = entry
                        .files
                        .iter()
                        .map(|u| (u.file, u.count, u.places.clone()))
                        .collect();
                    (kind, label.to_string(), entry.count, files)
                })
            })
            .collect();
        rows.sort_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
        rows
    }

    /// F961's suggestions, from the deletion index, its runs and the count filter before the
    /// text tests, against every pair of labels tried one by one with the rule's tests (a
    /// plural ending, `near`, a moved doubled letter; then more uses in as many files): on
    /// random vocabularies of variants of a few words, counts and files, some files videos.
    #[test]
    fn suggestions_agree_with_trying_every_pair() {
        let words = [
            "cinnamon",
            "drinking glass",
            "tomato",
            "butter",
            "raman",
            "ab",
        ];
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = |n: usize| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % n as u64) as usize
        };
        let mut suggested = 0;
        for round in 0..300 {
            let mut vocabulary = Vocabulary::default();
            let mut labels: Vec<String> = Vec::new();
            for _ in 0..12 {
                let mut chars: Vec<char> = words[next(words.len())].chars().collect();
                match next(6) {
                    0 => {
                        let at = next(chars.len() + 1);
                        chars.insert(at, ['a', 'e', 'n', 's'][next(4)]);
                    }
                    1 if chars.len() > 1 => {
                        chars.remove(next(chars.len()));
                    }
                    2 if chars.len() > 1 => {
                        let at = next(chars.len() - 1);
                        chars.swap(at, at + 1);
                    }
                    3 => {
                        let at = next(chars.len());
                        chars[at] = ['a', 'e', 'i', 'o', 'u'][next(5)];
                    }
                    4 => chars.push('s'),
                    _ => {}
                }
                labels.push(chars.into_iter().collect());
            }
            for (i, label) in labels.iter().enumerate() {
                let kind = if i % 5 == 4 {
                    Kind::State
                } else {
                    Kind::Object
                };
                for _ in 0..1 + next(4) {
                    let file = FileId(next(3) as u32);
                    let at = round * 1000 + i * 10;
                    add(
                        &mut vocabulary,
                        kind,
                        label,
                        file,
                        Span::new(at, at + label.len()),
                    );
                }
            }
            if next(2) == 0 {
                vocabulary.videos.insert(FileId(next(3) as u32));
            }
            let mut found: Vec<(String, String, String)> = Vec::new();
            let mut diagnostics = Vec::new();
            vocabulary.check(&mut diagnostics);
            for d in &diagnostics {
                let quoted: Vec<&str> = d.message.split('`').collect();
                let noun = quoted[0].trim().to_string();
                found.push((noun, quoted[1].to_string(), quoted[3].to_string()));
            }
            found.sort();
            found.dedup();
            // Every pair, one by one.
            let mut want: Vec<(String, String, String)> = Vec::new();
            for kind in [Kind::Object, Kind::State, Kind::Motion] {
                let map = &vocabulary.labels[kind as usize];
                let mut sorted: Vec<(&str, &Entry)> = map.iter().map(|(l, e)| (&**l, e)).collect();
                sorted.sort_by(|a, b| a.0.cmp(b.0));
                let lengths: Vec<usize> = sorted.iter().map(|(l, _)| char_count(l)).collect();
                for (a, &(label, entry)) in sorted.iter().enumerate() {
                    let plurals = plural_forms(label);
                    let length = lengths[a];
                    let best = sorted
                        .iter()
                        .enumerate()
                        .filter(|&(b, &(other, _))| {
                            other != label
                                && (plurals.iter().any(|p| p == other)
                                    || vocabulary.near(kind, &sorted, &lengths, a as u32, b as u32)
                                    || (length >= 6
                                        && lengths[b] == length
                                        && squeeze(other) == squeeze(label)))
                        })
                        .map(|(_, &candidate)| candidate)
                        .filter(|(_, e)| more_used(e, entry))
                        .max_by(|x, y| x.1.count.cmp(&y.1.count).then(y.0.cmp(x.0)));
                    if let Some((better, _)) = best {
                        let noun = kind.noun().to_string();
                        want.push((noun, label.to_string(), better.to_string()));
                    }
                }
            }
            want.sort();
            suggested += want.len();
            assert_eq!(found, want, "round {round}");
        }
        assert!(
            suggested > 200,
            "only {suggested} suggestions: the test tests little"
        );
    }

    /// Counting by the symbols lowering noted gives what counting each use by its text gives
    /// (the way it was counted before), also for labels lowering never interned: lines of
    /// units that do not lower (two motions, no outputs), states before any object, empty
    /// items, and a label used more often than a finding names places.
    #[test]
    fn counting_by_symbol_agrees_with_counting_each_use() {
        let text = "S\tstray\t{salt,pepper}\n//\nO\tegg\t1\nS\tin\t[bowl]\nM\tcrack\nM\tbeat\nO\tegg\t1\n//\n\
            O\tonion\t0\nM\tchop\n//\n"
            .to_string()
            + &"O\tegg\t1\nS\tcontains\t{salt,,egg}\nM\tbeat\nO\tbatter\t1\nS\tin\t[bowl]\n//\n"
                .repeat(12);
        let source = Source::new("t.txt", text);
        let parsed = crate::syntax::parse(&source, FileId(3));
        let mut network = Network::new();
        let mut written = WrittenSymbols::default();
        let notation = crate::syntax::clock::Notation::of(&parsed.file);
        let units = lower_file_recording(
            &parsed.file,
            &source,
            FileId(3),
            &mut network,
            notation,
            Some(&mut written),
        );
        let input = FileInput {
            file: FileId(3),
            source: &source,
            syntax: &parsed.file,
            network: &network,
            units: &units,
            notation,
        };
        let mut by_symbol = Vocabulary::default();
        by_symbol.count_file(&input, Some(&written));
        let mut by_text = Vocabulary::default();
        by_text.count_file(&input, None);
        // The oracle: each use added by its text, in line order.
        let mut each_use = Vocabulary::default();
        for line in &parsed.file.lines {
            let file = input.file;
            match &line.kind {
                LineKind::Object(o) => {
                    if let Some(l) = o.label {
                        add(&mut each_use, Kind::Object, input.text(l), file, l);
                    }
                }
                LineKind::Motion(m) => {
                    if let Some(l) = input.syntax.motion(*m).label {
                        add(&mut each_use, Kind::Motion, input.text(l), file, l);
                    }
                }
                LineKind::State(s) => {
                    if let Some(n) = s.name {
                        add(&mut each_use, Kind::State, input.text(n), file, n);
                    }
                    match &s.value {
                        Some(StateValue::Object { inner, .. }) => add(
                            &mut each_use,
                            Kind::Object,
                            input.text(*inner),
                            file,
                            *inner,
                        ),
                        Some(StateValue::Ingredients { items, .. }) => {
                            for &i in input.syntax.spans(*items) {
                                add(&mut each_use, Kind::Object, input.text(i), file, i);
                            }
                        }
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        let want = table(&each_use);
        assert!(
            want.iter().any(|row| row.1 == "stray"),
            "a label lowering never saw"
        );
        assert!(
            want.iter().any(|row| row.2 > PLACES),
            "a label with more uses than places"
        );
        assert_eq!(table(&by_symbol), want);
        assert_eq!(table(&by_text), want);
    }
}
