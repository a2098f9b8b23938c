//! `foon lint`: check files and report the findings; with `--fix` apply the fixes first, with
//! `--diff` print them instead (see [`crate::lint::fix`]).

use super::{CommandResult, Console, Error, Status};
use crate::Diagnostic;
use crate::config::ConfigArgs;
use crate::lint::fix::{self, FixMode, Fixable};
use crate::lint::{LintOptions, LintReport};
use crate::output::atomic::WriteOptions;
use crate::output::plural::count;
use crate::output::report::{self, MachineFormat, ReportOptions};
use crate::output::{diff, human};
use crate::{FileId, Source, SourceDb, workspace};
use std::path::{Path, PathBuf};

/// The formats of `foon lint`'s report (docs/output.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum LintFormat {
    /// rustc-style messages with the lines they point at.
    Human,
    /// foon's JSON report (schema/lint-report.schema.json).
    Json,
    /// `file:line:col: severity[CODE] message`, one line each.
    Concise,
    /// GitHub Actions annotations (workflow commands).
    Github,
    /// SARIF 2.1.0, for code-scanning services.
    Sarif,
}

impl LintFormat {
    /// The machine-readable format, or `None` for the human one.
    fn machine(self) -> Option<MachineFormat> {
        match self {
            LintFormat::Human => None,
            LintFormat::Json => Some(MachineFormat::Json),
            LintFormat::Concise => Some(MachineFormat::Concise),
            LintFormat::Github => Some(MachineFormat::Github),
            LintFormat::Sarif => Some(MachineFormat::Sarif),
        }
    }
}

/// The options of `foon lint`.
#[derive(Clone, Debug, clap::Args)]
pub struct LintArgs {
    /// Files or folders (folders are searched for .txt and .json files); `-` reads stdin.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    #[arg(long, value_enum, default_value_t = LintFormat::Human)]
    pub format: LintFormat,
    /// Fail (exit 1) on warnings too.
    #[arg(long, value_enum)]
    pub deny: Option<Deny>,
    /// Success-rate file (`motion⇥rate` lines): every motion used must have a rate.
    /// Default: `motions` of foon.toml.
    #[arg(long, value_name = "FILE")]
    pub motions: Option<PathBuf>,
    /// Print how many findings each code has (most first) instead of the findings.
    #[arg(long)]
    pub statistics: bool,
    /// With `-`: the file stdin stands for, as messages name it (`.json` reads it as JSON), and
    /// where its foon.toml is looked for.
    #[arg(long, value_name = "NAME")]
    pub stdin_filename: Option<String>,
    /// The address of docs/rules.md, for the rule links of the JSON and SARIF reports.
    #[arg(long, value_name = "URL")]
    pub docs_url: Option<String>,
    #[command(flatten)]
    pub config: ConfigArgs,
    /// Apply the safe fixes in place (atomically), then report what remains.
    #[arg(long, conflicts_with = "diff")]
    pub fix: bool,
    /// Print a unified diff of what --fix would change and write nothing; exit 1 if any.
    #[arg(long)]
    pub diff: bool,
    /// Also apply (with --fix or --diff) and mark the fixes that may change what a file says.
    #[arg(long)]
    pub unsafe_fixes: bool,
    /// With --fix: replace a read-only file, or write a hard-linked one in place (keeping its
    /// links).
    #[arg(long, requires = "fix")]
    pub force: bool,
}

impl LintArgs {
    /// Lint `paths` with every other option at its default.
    pub fn new(paths: Vec<PathBuf>) -> LintArgs {
        LintArgs {
            paths,
            format: LintFormat::Human,
            deny: None,
            motions: None,
            statistics: false,
            stdin_filename: None,
            docs_url: None,
            config: ConfigArgs::default(),
            fix: false,
            diff: false,
            unsafe_fixes: false,
            force: false,
        }
    }

    /// The fixes `--fix` applies and the human output marks.
    pub fn fix_mode(&self) -> FixMode {
        FixMode {
            unsafe_fixes: self.unsafe_fixes,
        }
    }
}

/// `--deny`: what else fails the run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Deny {
    Warnings,
}

/// The files read and what linting them found.
pub struct LintRun {
    /// Every file read: the linted ones (with the fixes applied, after `--fix` or `--diff`),
    /// then the rate file if one was given.
    pub db: SourceDb,
    pub report: LintReport,
    /// What `--fix` or `--diff` did.
    pub fixes: Option<FixReport>,
}

/// What fixing did to a run.
#[derive(Debug, Clone, Default)]
pub struct FixReport {
    /// Findings fixed, in how many files.
    pub findings: usize,
    pub files: usize,
    /// With `--diff`: the unified diff of every changed file.
    pub diff: String,
    /// False when fixes still applied after [`fix::MAX_ROUNDS`].
    pub converged: bool,
}

/// Reads and lints the files of `args`, without printing: the files found (less the excluded
/// ones), the success-rate file and vocabulary networks of the configuration, the rules, and the
/// configuration's selection and inline allows applied to what they found. With `--fix` the
/// fixes of the selected findings are applied and the changed files written (safely, as
/// `fmt --write` does); with `--diff` they are applied in memory only.
pub fn check(args: &LintArgs) -> Result<LintRun, Error> {
    let mut project = args.config.project()?;
    // From stdin, the file it stands for decides the configuration, as the file itself would.
    let stdin = read_stdin(&args.paths, args.stdin_filename.as_deref())?;
    if stdin.is_some() && args.fix {
        return Err("--fix writes files, and stdin (`-`) is none; `--diff` shows its fixes".into());
    }
    let (files, config_paths) = match &stdin {
        Some(source) => (Vec::new(), vec![PathBuf::from(&source.name)]),
        None => {
            let files = project.collect_files(&args.paths)?;
            if files.is_empty() {
                return Err(super::no_inputs(&args.paths));
            }
            (files, args.paths.clone())
        }
    };
    let settings = project.run_settings(&config_paths)?;
    let motions = args
        .motions
        .clone()
        .or_else(|| settings.config.motions.clone());
    // Vocabulary networks already among the inputs are linted as inputs, once.
    let vocabulary: Vec<PathBuf> = settings
        .config
        .vocabulary
        .iter()
        .filter(|v| {
            !files
                .iter()
                .chain(stdin.is_some().then(|| &config_paths[0]))
                .any(|f| workspace::same_file(f, v))
        })
        .cloned()
        .collect();
    // The path of each source, for `--fix` to write (stdin's is never written: refused above).
    let mut all = match stdin {
        Some(_) => config_paths.clone(),
        None => files,
    };
    let linted = all.len();
    all.extend(vocabulary);
    // `--fix` may write a file in place (`--force` on a hard-linked one): only then is every
    // file copied, not mapped.
    let reading = if args.fix {
        workspace::Reading::Copy
    } else {
        workspace::Reading::Map
    };
    let mut db = match stdin {
        Some(source) => {
            let mut db = SourceDb::new();
            db.add(source);
            for path in &all[1..] {
                db.add(workspace::read_source_as(path, reading)?);
            }
            db
        }
        None => workspace::read_files_as(&all, reading, &|| {})?,
    };
    let mut options = LintOptions::default();
    // Motion typos (F962) are judged against the vocabulary networks' motions when there are
    // any, else against the bundled list.
    if !settings.config.vocabulary.is_empty() {
        let mut known = crate::lint::known_motions::KnownMotions::default();
        for (id, source) in db.iter() {
            let path = &all[id.0 as usize];
            if settings
                .config
                .vocabulary
                .iter()
                .any(|v| workspace::same_file(path, v))
            {
                known.add_source(source);
            }
        }
        options.known_motions = Some(std::sync::Arc::new(known));
    }
    // The rate file is read as a rate file whatever it holds, and linted once: it joins the
    // sources only after the network files are linted.
    let rates = motions.as_deref().map(workspace::read_source).transpose()?;
    let mut rate_diagnostics = Vec::new();
    if let Some(source) = &rates {
        let (table, found) = crate::motions::parse_rates(source, FileId(db.len() as u32));
        options.rates = Some(table);
        rate_diagnostics = found;
    }
    let mut fixes = None;
    // What the run reports, and so what `--fix` may fix: the linted files' findings (not the
    // vocabulary networks'), as the configuration selects them.
    let mut config_error = None;
    let mut keep = |db: &SourceDb, diagnostics: &mut Vec<Diagnostic>| {
        diagnostics.retain(|d| (d.file.0 as usize) < linted);
        if let Err(e) = project.filter(db, diagnostics) {
            config_error.get_or_insert(e);
        }
    };
    let mut report = if args.fix || args.diff {
        let outcome = fix::fix_run_kept(&db, &options, args.fix_mode(), &mut keep);
        let mut diff = String::new();
        for &(id, _) in &outcome.fixed {
            let fixed = &outcome.db.get(id).text;
            if args.diff {
                let name = human::escape(&db.get(id).name);
                diff += &diff::unified(&name, &db.get(id).text, fixed);
            } else {
                let options = WriteOptions { force: args.force };
                super::write_file(&all[id.0 as usize], fixed, options)?;
            }
        }
        fixes = Some(FixReport {
            findings: outcome.applied(),
            files: outcome.fixed.len(),
            diff,
            converged: outcome.converged,
        });
        db = outcome.db;
        outcome.report
    } else {
        let mut report = crate::lint::lint_with(&db, &options);
        keep(&db, &mut report.diagnostics);
        report
    };
    if let Some(e) = config_error {
        return Err(e.into());
    }
    report.files = linted;
    if let Some(source) = rates {
        db.add(source);
        // `--fix` fixes the linted files, not the rate file they are checked against.
        report.diagnostics.extend(
            rate_diagnostics
                .into_iter()
                .map(|d| Diagnostic { fix: None, ..d }),
        );
        report.files += 1;
    }
    // Filtering is per file and idempotent: this pass judges the rate file's findings.
    project.filter(&db, &mut report.diagnostics)?;
    Ok(LintRun { db, report, fixes })
}

/// Stdin as the one source when the only path is `-` (named `stdin_filename`, else
/// [`workspace::STDIN_NAME`]); `None` when the paths are files and folders.
pub fn read_stdin(
    paths: &[PathBuf],
    stdin_filename: Option<&str>,
) -> Result<Option<Source>, Error> {
    if !paths.iter().any(|p| p == Path::new("-")) {
        if stdin_filename.is_some() {
            return Err(
                "--stdin-filename names the input read from stdin; pass `-` as the path".into(),
            );
        }
        return Ok(None);
    }
    if paths.len() > 1 {
        return Err("`-` (stdin) is the only input when given; name files or `-`, not both".into());
    }
    Ok(Some(workspace::read_stdin(stdin_filename)?))
}

/// Prints the findings of `run` in the format of `args` (or, with `--diff`, the diff); the
/// status says whether they fail it.
pub fn print(run: &LintRun, args: &LintArgs, console: &mut Console) -> CommandResult {
    let LintRun { db, report, fixes } = run;
    if let Some(fixes) = fixes
        && !fixes.converged
    {
        errln!(
            console,
            "warning: fixes still applied after {} rounds; run `foon lint --fix` again",
            fix::MAX_ROUNDS
        );
    }
    let fixed = fixes.as_ref().map(|f| {
        format!(
            "{} in {}",
            count(f.findings, "finding", "findings"),
            count(f.files, "file", "files")
        )
    });
    if args.diff {
        let fixes = fixes.as_ref().map_or("", |f| f.diff.as_str());
        console.out(fixes)?;
        errln!(console, "{} would be fixed", fixed.unwrap_or_default());
        return Ok(Status::findings_if(!fixes.is_empty()));
    }
    let summary = report.summary();
    let mode = args.fix_mode();
    let options = ReportOptions {
        docs_url: args.docs_url.as_deref(),
    };
    let machine = args.format.machine();
    if let Some(fixed) = &fixed
        && (machine.is_some() || args.statistics)
    {
        errln!(console, "fixed {fixed}");
    }
    if args.statistics {
        console.out(&report::render_statistics(
            args.format == LintFormat::Json,
            &report.diagnostics,
            &summary,
        ))?;
    } else if let Some(format) = machine {
        console.out_with(|out| {
            let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
            report::write(&mut out, format, db, &report.diagnostics, &summary, options)?;
            std::io::Write::flush(&mut out)
        })?;
    } else {
        console.out_colored(|out| {
            let marked = |d: &Diagnostic| fix::applicable(db, d, mode).is_some();
            human::write_marked_diagnostics(out, db, &report.diagnostics, &marked)?;
            if let Some(fixed) = &fixed {
                writeln!(out, "fixed {fixed}")?;
            }
            writeln!(out, "{}", human::summary_line(&summary))?;
            let fixable = Fixable::count(db, &report.diagnostics, mode);
            if let Some(line) = human::fixable_line(fixable, mode.unsafe_fixes) {
                writeln!(out, "{line}")?;
            }
            if let Some(first) = report.diagnostics.first() {
                writeln!(out, "{}", human::explain_hint(first.code()))?;
            }
            Ok(())
        })?;
    }
    Ok(Status::findings_if(report.fails(args.deny.is_some())))
}

/// `foon lint`: [`check`], then [`print`]; the run is freed off this thread.
pub fn run(args: &LintArgs, console: &mut Console) -> CommandResult {
    let run = check(args)?;
    let status = print(&run, args, console);
    crate::dispose::dispose(run);
    status
}
