//! `foon merge`: subgraphs into one network, without duplicate units.

use super::{CommandResult, Console, Dialect, Status};
use crate::merge::{Level, MergeOptions, MergeRefused, MergeStopped, Merged, NetworkFormat};
use crate::output::atomic::{self, WriteOptions};
use crate::output::human;
use crate::output::plural::count;
use crate::{Diagnostic, Severity, workspace};
use std::path::PathBuf;

/// The options of `foon merge`.
#[derive(Clone, Debug, clap::Args)]
pub struct MergeArgs {
    /// Files or folders, any dialect, .txt and .json mixed; read in sorted path order.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Write the network here (atomically) instead of stdout. Never read as an input.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Replace an input file or a read-only file with the output, or write a hard-linked
    /// one in place (keeping its links).
    #[arg(long)]
    pub force: bool,
    /// The network's format [default: json when -o names a `.json` file, else txt].
    #[arg(long, value_enum)]
    pub format: Option<Dialect>,
    /// 3: labels and states with ingredients; 2: ingredients ignored; 1: labels only.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(1..=3))]
    pub level: u8,
    /// Drop units with lint errors (listed on stderr) instead of refusing the input.
    #[arg(long)]
    pub skip_invalid: bool,
    /// Record where each unit came from: `# from: FILE:LINE` comments, or `sources` in JSON.
    #[arg(long)]
    pub provenance: bool,
    /// Success-rate file: every motion used must have a rate. Default: `motions` of foon.toml.
    #[arg(long, value_name = "FILE")]
    pub motions: Option<PathBuf>,
    /// List every note (info finding) in full; by default each code shows its first one
    /// and a count of the rest.
    #[arg(long)]
    pub verbose: bool,
}

impl MergeArgs {
    /// `--format`, else what the output's name says: a network written to `net.json` is
    /// JSON (writing FOON text there would make a file every reader refuses).
    pub fn dialect(&self) -> Dialect {
        let named_json = self
            .output
            .as_deref()
            .and_then(std::path::Path::extension)
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        self.format.unwrap_or(if named_json {
            Dialect::Json
        } else {
            Dialect::Txt
        })
    }
}

/// Merge's own findings, shown in full; other lint warnings only as a count (that is
/// `foon lint`'s job).
fn is_merges_own(d: &Diagnostic) -> bool {
    crate::merge::is_own_finding(d) || d.severity == Severity::Error
}

/// `foon merge`.
pub fn run(args: &MergeArgs, console: &mut Console) -> CommandResult {
    let paths = &args.paths;
    let (mut files, configured_motions) = super::configured_inputs(paths)?;
    // Inputs are mapped, not copied, unless the output replaces one: written in place (a
    // hard-linked file with --force), it would change under the report's excerpts.
    let mut reading = workspace::Reading::Map;
    if let Some(output) = &args.output {
        match workspace::find_output(paths, &files, output) {
            workspace::OutputAmongInputs::No => {}
            workspace::OutputAmongInputs::Named if !args.force => {
                return Err(format!(
                    "the output {} is also an input; merging would replace it (pass --force to do so)",
                    output.display()
                )
                .into());
            }
            workspace::OutputAmongInputs::Named => reading = workspace::Reading::Copy,
            workspace::OutputAmongInputs::Walked(i) => {
                errln!(
                    console,
                    "note: {} is the output, so it is not read as an input",
                    human::escape(&files[i].display().to_string())
                );
                files.remove(i);
            }
        }
    }
    if files.is_empty() {
        return Err(super::no_inputs(paths));
    }
    // Many files, or few large ones (100 files of 1M units take seconds): worth a bar.
    let bytes: u64 = files
        .iter()
        .filter_map(|f| std::fs::metadata(f).ok())
        .map(|m| m.len())
        .sum();
    let bar = progress_bar(files.len() as u64, bytes, "reading");
    let mut db = workspace::read_files_as(&files, reading, &|| bar.inc(1))?;
    let mut options = MergeOptions {
        level: Level::from_number(args.level)
            .ok_or_else(|| format!("--level {} is not 1, 2 or 3", args.level))?,
        skip_invalid: args.skip_invalid,
        ..Default::default()
    };
    let mut rate_errors = Vec::new();
    if let Some(path) = args.motions.as_ref().or(configured_motions.as_ref()) {
        let (rates, found) = super::read_rates(&mut db, path)?;
        options.lint.rates = Some(rates);
        rate_errors = found;
    }
    if super::has_errors(&rate_errors) {
        bar.finish_and_clear();
        console.diagnostics(&db, &rate_errors)?;
        errln!(console, "the success-rate file has errors; nothing written");
        return Ok(Status::Findings);
    }
    bar.set_position(0);
    bar.set_message("merging");
    let provenance = args.provenance;
    let write_options = WriteOptions { force: args.force };
    // The units are written as the merge finds them, unless they need all their copies first
    // (provenance) or a refused merge could not take back what it wrote (a device, a pipe or a
    // file written in place; stdout, unless nothing can refuse).
    let streamed = !provenance
        && match &args.output {
            Some(path) => atomic::replaces_atomically(path, write_options),
            None => args.skip_invalid,
        };
    let merged = if streamed {
        if args.output.is_none() {
            // The network scrolls past on the same terminal.
            bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
        }
        let result = merge_streamed(args, &db, &options, &bar, console, write_options);
        // Also when the output could not even be opened.
        bar.finish_and_clear();
        match result? {
            Ok(merged) => merged,
            Err(refused) => return report_refused(console, &db, &refused),
        }
    } else {
        // The network is written while the label-variant check runs on another thread.
        let write = |merged: &Merged| {
            bar.finish_and_clear();
            if merged.stats.files == 0 {
                return Ok(());
            }
            super::emit_with(
                console,
                args.output.as_deref(),
                write_options,
                |out| match args.dialect() {
                    Dialect::Txt => crate::merge::write_text(merged, &db, provenance, out),
                    Dialect::Json => crate::merge::write_json(merged, &db, provenance, out),
                },
            )
        };
        let result =
            crate::merge::merge_while(&db, &options, &mut |n| bar.set_position(n as u64), write);
        bar.finish_and_clear();
        match result {
            Ok((merged, written)) => {
                written?;
                merged
            }
            Err(refused) => return report_refused(console, &db, &refused),
        }
    };
    if merged.stats.files == 0 {
        // Writing an empty network would only destroy what the output held.
        return Err(format!(
            "no subgraph among the inputs ({}: kitchen, goal or success-rate files only); nothing written",
            super::join(paths)
        )
        .into());
    }
    let own_findings: Vec<&Diagnostic> = merged
        .diagnostics
        .iter()
        .filter(|d| is_merges_own(d))
        .collect();
    let other = merged.diagnostics.len() - own_findings.len();
    // Notes are summarised unless asked for: the first of each code in full, then a count.
    let mut notes_per_code: std::collections::BTreeMap<&str, usize> = Default::default();
    let shown: Vec<Diagnostic> = own_findings
        .into_iter()
        .filter(|d| {
            if args.verbose || d.severity != Severity::Info {
                return true;
            }
            let seen = notes_per_code.entry(d.code()).or_insert(0);
            *seen += 1;
            *seen == 1
        })
        .cloned()
        .collect();
    console.diagnostics(&db, &shown)?;
    for (code, &n) in &notes_per_code {
        if n > 1 {
            errln!(
                console,
                "note: {} like the {code} above (`--verbose` lists them)",
                count(n - 1, "more note", "more notes")
            );
        }
    }
    for &file in &merged.skipped {
        errln!(
            console,
            "skipped: {} (not a subgraph: a kitchen, goal or success-rate file)",
            human::escape(&db.get(file).name)
        );
    }
    for p in &merged.dropped {
        errln!(
            console,
            "dropped: {}:{}",
            human::escape(&db.get(p.file).name),
            p.line
        );
    }
    let s = merged.stats;
    errln!(
        console,
        "merged {}: {} read, {} distinct, {}, {} dropped",
        count(s.files, "file", "files"),
        count(s.units_read, "unit", "units"),
        s.distinct,
        count(s.duplicates, "duplicate removed", "duplicates removed"),
        s.dropped
    );
    if other > 0 {
        errln!(
            console,
            "({} in the input; `foon lint` lists them, and more)",
            count(other, "other lint warning", "other lint warnings")
        );
    }
    // Freeing millions of units and the input text one by one would only delay the exit (a
    // tenth of a second at 1M units).
    crate::dispose::dispose((merged, db));
    Ok(Status::Success)
}

/// Merges with the units written as they are found ([`crate::merge::merge_streaming`]): the
/// merged network is never whole in memory. A refused merge, or one without a subgraph, gives
/// up the output it began (the temporary file is not renamed into place).
fn merge_streamed(
    args: &MergeArgs,
    db: &crate::SourceDb,
    options: &MergeOptions,
    bar: &indicatif::ProgressBar,
    console: &mut Console,
    write_options: WriteOptions,
) -> Result<Result<Merged, MergeRefused>, super::Error> {
    let format = match args.dialect() {
        Dialect::Txt => NetworkFormat::Text,
        Dialect::Json => NetworkFormat::Json,
    };
    let mut outcome = None;
    let written = super::emit_with(console, args.output.as_deref(), write_options, |out| {
        let result = crate::merge::merge_streaming(
            db,
            options,
            &mut |n| bar.set_position(n as u64),
            format,
            out,
        );
        match result {
            Ok(merged) if merged.stats.files > 0 => {
                outcome = Some(Ok(merged));
                Ok(())
            }
            Ok(merged) => {
                outcome = Some(Ok(merged));
                Err(std::io::Error::other("no subgraph: nothing to write"))
            }
            Err(MergeStopped::Refused(refused)) => {
                outcome = Some(Err(refused));
                Err(std::io::Error::other("refused: nothing to write"))
            }
            Err(MergeStopped::Write(error)) => Err(error),
        }
    });
    match outcome {
        Some(Ok(merged)) if merged.stats.files > 0 => written.map(|()| Ok(merged)),
        // The error is the one the merge gave to drop the output.
        Some(done) => Ok(done),
        None => Err(written.err().unwrap_or_else(|| "the merge stopped".into())),
    }
}

/// The errors that refused a merge, and that nothing was written.
fn report_refused(
    console: &mut Console,
    db: &crate::SourceDb,
    refused: &MergeRefused,
) -> CommandResult {
    console.diagnostics(db, &refused.diagnostics)?;
    errln!(
        console,
        "error: {} in the input; nothing written (fix them, or pass --skip-invalid to drop the units that have them)",
        count(refused.diagnostics.len(), "lint error", "lint errors")
    );
    Ok(Status::Findings)
}

/// A bar of `len` files on stderr, shown only on a terminal and for a run that takes more than
/// a moment: 200 files or more, or 32 MB of input.
fn progress_bar(len: u64, bytes: u64, message: &'static str) -> indicatif::ProgressBar {
    let large = len >= 200 || bytes >= 32 << 20;
    if !large || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len).with_message(message);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{msg:>8} [{bar:40}] {pos}/{len} files")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
