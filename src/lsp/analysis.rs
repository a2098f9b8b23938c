//! The workspace as the server sees it: every file's text (the editor's where open, the disk's
//! elsewhere), its own lint results, and the cross-file checks over all of them.
//!
//! Incremental: an edit re-lints only the edited file (parse, lower, per-file rules, its
//! vocabulary and id uses); the cross-file pass then joins the kept per-file id uses and label
//! counts, linear in the workspace's distinct labels and id uses, and only files whose findings
//! changed are republished. The results equal `foon lint` of the same files (a test holds them
//! to it).

use super::index::FileIndex;
use super::position::LineIndex;
use crate::config::{FileRules, Project};
use crate::diagnostic::Diagnostic;
use crate::lint::{self, LintOptions, ids::IdUse, vocabulary::Vocabulary};
use crate::model::Network;
use crate::motions::RateTable;
use crate::source::{FileId, Source};
use rustc_hash::FxHashMap;
use std::path::{Path, PathBuf};

pub use crate::file_kind::FileKind;

/// One file of the workspace with its own results.
#[derive(Debug, Clone)]
pub struct FileState {
    pub path: PathBuf,
    pub source: Source,
    pub lines: LineIndex,
    pub kind: FileKind,
    /// Whether its diagnostics are published: workspace files and open documents are; a
    /// network or rate file named only for vocabulary is not.
    pub publish: bool,
    /// Findings of the per-file rules (file id = this file's slot).
    local: Vec<Diagnostic>,
    id_uses: Vec<IdUse>,
    vocabulary: Vocabulary,
    pub index: FileIndex,
    /// Its `# foon: allow` comments, applied to its own and the cross-file findings.
    allows: Vec<lint::allow::Allow>,
    /// What its `foon.toml` reports (select, ignore, per-file-ignores).
    rules: FileRules,
}

/// The workspace's files and their findings.
#[derive(Debug, Default)]
pub struct Analysis {
    files: Vec<Option<FileState>>,
    by_path: FxHashMap<PathBuf, usize>,
    options: LintOptions,
    /// Findings of the cross-file pass, per slot.
    cross: Vec<Vec<Diagnostic>>,
    /// The findings last handed out per slot, to republish only what changed.
    published: Vec<Option<Vec<Diagnostic>>>,
    /// Slots whose own findings changed since the last publication.
    dirty: Vec<bool>,
    /// F601/F602 of the last pass, while no file with ids changed.
    id_findings: Option<Vec<Diagnostic>>,
    /// Each file's nearest `foon.toml`, for what to report in it; `None`: everything.
    project: Option<Project>,
    /// Configuration files that could not be read since the last [`Analysis::take_problems`].
    problems: Vec<String>,
}

/// A file's findings to (re)publish; an empty list clears them.
#[derive(Debug, Clone)]
pub struct Publication {
    pub file: FileId,
    pub path: PathBuf,
    pub diagnostics: Vec<Diagnostic>,
}

impl Analysis {
    pub fn new(rates: Option<RateTable>) -> Analysis {
        Analysis {
            options: LintOptions {
                rates,
                ..LintOptions::default()
            },
            ..Analysis::default()
        }
    }

    /// The slot a path has or will have (so a rate table can be given the right file id before
    /// the file is added).
    pub fn slot(&mut self, path: &Path) -> FileId {
        if let Some(&slot) = self.by_path.get(path) {
            return FileId(slot as u32);
        }
        self.files.push(None);
        self.cross.push(Vec::new());
        self.published.push(None);
        self.dirty.push(false);
        let slot = self.files.len() - 1;
        self.by_path.insert(path.to_path_buf(), slot);
        FileId(slot as u32)
    }

    /// Reports in each file what its nearest `foon.toml` selects (files already set keep what
    /// they had until set again).
    pub fn set_project(&mut self, project: Option<Project>) {
        self.project = project;
    }

    /// The configuration problems met since the last call (a file that would not parse).
    pub fn take_problems(&mut self) -> Vec<String> {
        std::mem::take(&mut self.problems)
    }

    /// What the configuration reports in `path` (everything when it cannot be read: the
    /// problem is kept for the user).
    fn rules_for(&mut self, path: &Path) -> FileRules {
        let Some(project) = &mut self.project else {
            return FileRules::default();
        };
        project.file_rules(path).unwrap_or_else(|e| {
            let problem = e.to_string();
            if !self.problems.contains(&problem) {
                self.problems.push(problem);
            }
            FileRules::default()
        })
    }

    pub fn set_rates(&mut self, rates: Option<RateTable>) {
        self.options.rates = rates;
    }

    pub fn rates(&self) -> Option<&RateTable> {
        self.options.rates.as_ref()
    }

    /// Sets a file's text and re-lints it alone. `publish` once set stays set (a workspace file
    /// named as the network too is still published).
    pub fn set_source(&mut self, path: &Path, source: Source, publish: bool) -> FileId {
        let file = self.slot(path);
        let mut state = analyze(path, source, file, &self.options);
        state.rules = self.rules_for(path);
        let slot = file.0 as usize;
        let publish = publish || self.files[slot].as_ref().is_some_and(|f| f.publish);
        self.store(slot, Some(FileState { publish, ..state }));
        file
    }

    /// Sets many files at once, linted in parallel (the first load of a workspace).
    pub fn set_sources(&mut self, texts: Vec<(PathBuf, Source)>, publish: bool) {
        use rayon::prelude::*;
        let slots: Vec<FileId> = texts.iter().map(|(p, _)| self.slot(p)).collect();
        let options = &self.options;
        let states: Vec<FileState> = texts
            .into_par_iter()
            .zip(slots.par_iter())
            .map(|((path, source), &file)| analyze(&path, source, file, options))
            .collect();
        for (mut state, file) in states.into_iter().zip(slots) {
            state.rules = self.rules_for(&state.path);
            let slot = file.0 as usize;
            let publish = publish || self.files[slot].as_ref().is_some_and(|f| f.publish);
            self.store(slot, Some(FileState { publish, ..state }));
        }
    }

    /// Puts a file's new state in its slot. The id checks are kept from the last pass unless
    /// the file had or has id uses (most edits are to files without ids).
    fn store(&mut self, slot: usize, state: Option<FileState>) {
        let had_ids = self.files[slot]
            .as_ref()
            .is_some_and(|f| !f.id_uses.is_empty());
        let has_ids = state.as_ref().is_some_and(|f| !f.id_uses.is_empty());
        if had_ids || has_ids {
            self.id_findings = None;
        }
        self.files[slot] = state;
        self.dirty[slot] = true;
    }

    /// Forgets a file (deleted, or an outside document closed); its findings are cleared at the
    /// next publication.
    pub fn remove(&mut self, path: &Path) {
        if let Some(&slot) = self.by_path.get(path) {
            self.store(slot, None);
        }
    }

    pub fn file(&self, file: FileId) -> Option<&FileState> {
        self.files.get(file.0 as usize)?.as_ref()
    }

    pub fn file_by_path(&self, path: &Path) -> Option<(FileId, &FileState)> {
        let slot = *self.by_path.get(path)?;
        Some((FileId(slot as u32), self.files[slot].as_ref()?))
    }

    /// Every present file, in path order (the order `foon lint` reads them in).
    pub fn files(&self) -> Vec<(FileId, &FileState)> {
        let mut files: Vec<(FileId, &FileState)> = self
            .files
            .iter()
            .enumerate()
            .filter_map(|(i, f)| Some((FileId(i as u32), f.as_ref()?)))
            .collect();
        files.sort_by(|a, b| a.1.path.cmp(&b.1.path));
        files
    }

    /// The current findings of one file: its own and the cross-file ones, in `foon lint`'s
    /// order.
    pub fn diagnostics(&self, file: FileId) -> Vec<Diagnostic> {
        let slot = file.0 as usize;
        let Some(Some(state)) = self.files.get(slot) else {
            return Vec::new();
        };
        let mut all = state.local.clone();
        all.extend(self.cross[slot].iter().cloned());
        lint::one_finding_per_motion_typo(&mut all);
        lint::allow::apply(&state.source, file, &state.allows, &mut all);
        if !state.rules.is_all() {
            all.retain(|d| state.rules.reports(d.code()));
        }
        all.sort_by_key(|d| (d.span.start, d.span.end, d.code()));
        all
    }

    /// Runs the cross-file checks and returns the files whose findings changed since the last
    /// call, and `always` whatever its findings (an editor waits for the file it just sent).
    pub fn publish(&mut self, always: Option<FileId>) -> Vec<Publication> {
        let cross = self.cross_file();
        let mut out = Vec::new();
        for (slot, found) in cross.into_iter().enumerate() {
            let changed = self.cross[slot] != found;
            self.cross[slot] = found;
            let forced = always == Some(FileId(slot as u32));
            if !(changed || forced || self.dirty[slot]) {
                continue;
            }
            self.dirty[slot] = false;
            let file = FileId(slot as u32);
            let (path, diagnostics) = match &self.files[slot] {
                Some(state) if state.publish => (state.path.clone(), self.diagnostics(file)),
                Some(_) => continue,
                None => match self.by_path.iter().find(|(_, s)| **s == slot) {
                    Some((path, _)) => (path.clone(), Vec::new()),
                    None => continue,
                },
            };
            // A file never published needs no empty list; one whose findings are as published
            // needs nothing.
            let same = match &self.published[slot] {
                None => diagnostics.is_empty(),
                Some(before) => *before == diagnostics,
            };
            self.published[slot] = Some(diagnostics.clone());
            if same && !forced {
                continue;
            }
            out.push(Publication {
                file,
                path,
                diagnostics,
            });
        }
        out
    }

    /// F601/F602 and F961 over the kept per-file id uses and label counts, in path order, as
    /// `foon lint` runs them.
    fn cross_file(&mut self) -> Vec<Vec<Diagnostic>> {
        let files = self.files();
        let mut found = match &self.id_findings {
            Some(found) => found.clone(),
            None => {
                let uses: Vec<IdUse> = files
                    .iter()
                    .flat_map(|(_, state)| state.id_uses.iter().cloned())
                    .collect();
                let mut found = Vec::new();
                lint::ids::check_run(&uses, &mut found);
                found
            }
        };
        let mut vocabulary = Vocabulary::default();
        for (_, state) in &files {
            vocabulary.absorb_ref(&state.vocabulary);
        }
        let ids = found.len();
        vocabulary.check(&mut found);
        self.id_findings = Some(found[..ids].to_vec());
        let mut by_file = vec![Vec::new(); self.files.len()];
        for d in found {
            if let Some(list) = by_file.get_mut(d.file.0 as usize) {
                list.push(d);
            }
        }
        by_file
    }
}

/// Lints one file on its own, as `foon lint` lints each file before the cross-file checks.
fn analyze(path: &Path, source: Source, file: FileId, options: &LintOptions) -> FileState {
    let lines = LineIndex::new(&source.text);
    let kind = FileKind::of(&source);
    let mut vocabulary = Vocabulary::default();
    let mut allows = Vec::new();
    let (local, id_uses, index) = match kind {
        FileKind::Json => {
            use crate::json::lower::{JsonLinted, check_json};
            let found = match check_json(&source, file, None, options, Some(&mut vocabulary)) {
                JsonLinted::Objects(found) => found,
                JsonLinted::Units(linted) => linted.diagnostics,
                JsonLinted::Unreadable(d) => vec![d],
            };
            (found, Vec::new(), FileIndex::default())
        }
        FileKind::Rates => (
            crate::motions::parse_rates(&source, file).1,
            Vec::new(),
            FileIndex::default(),
        ),
        FileKind::Text => {
            let mut network = Network::new();
            let linted =
                lint::check_text(&source, file, &mut network, options, Some(&mut vocabulary));
            // The editor's index parses the text again (the lint keeps no tree to share).
            let index = FileIndex::build(&source);
            allows = linted.allows;
            (linted.diagnostics, linted.id_uses, index)
        }
    };
    FileState {
        path: path.to_path_buf(),
        source,
        lines,
        kind,
        publish: false,
        local,
        id_uses,
        vocabulary,
        index,
        allows,
        rules: FileRules::default(),
    }
}
