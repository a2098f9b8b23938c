//! The commands of the `foon` binary, as library functions: one module a subcommand, each with
//! its clap `Args` struct and a function that takes it and returns a [`Status`]. `main.rs` only
//! parses the arguments, calls the function and maps the result to an exit code, so a test can
//! run any command without a process (with a [`Console`] that captures what it prints).

/// `eprintln!` through the [`Console`]: a line on stderr (or its capture).
macro_rules! errln {
    ($console:expr, $($arg:tt)*) => {
        $console.err_fmt(format_args!("{}\n", format_args!($($arg)*)))
    };
}

pub mod console;
pub mod convert;
pub mod explain;
pub mod fmt;
pub mod lint;
pub mod merge;
pub mod motions;
pub mod plan;

pub use console::{Color, Console};

use crate::SourceDb;
use crate::output::atomic::{self, WriteOptions};
use crate::output::stdout::StdoutError;
use crate::workspace::InputError;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `--format` of the reports: for people or for programs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Human,
    Json,
}

/// The two FOON dialects a network or subgraph is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Dialect {
    Txt,
    Json,
}

/// How a command ended, as the exit code says it: 0 success, 1 findings or failures the user
/// must fix, 2 usage or IO errors. Ordered, so a run over many inputs keeps the worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Success,
    Findings,
    Usage,
}

impl Status {
    /// The process exit code.
    pub fn code(self) -> u8 {
        match self {
            Status::Success => 0,
            Status::Findings => 1,
            Status::Usage => 2,
        }
    }

    /// `Findings` when `failed`, else `Success`.
    pub fn findings_if(failed: bool) -> Status {
        if failed {
            Status::Findings
        } else {
            Status::Success
        }
    }
}

/// A command that could not run: a usage or IO error (exit 2), or stdout gone (see
/// [`is_closed_pipe`]). The message names the path or argument at fault.
pub type Error = Box<dyn std::error::Error>;

/// What every command returns.
pub type CommandResult = Result<Status, Error>;

/// The reader of stdout went away: the command has done all it usefully can (exit 0).
pub fn is_closed_pipe(error: &Error) -> bool {
    error
        .downcast_ref::<StdoutError>()
        .is_some_and(StdoutError::is_closed_pipe)
}

/// Writes `text` to `path` safely (see [`atomic`]); an error names the path.
pub(crate) fn write_file(path: &Path, text: &str, options: WriteOptions) -> Result<(), InputError> {
    write_file_with(path, options, |out| out.write_all(text.as_bytes()))
}

/// [`write_file`] of what `write` writes.
pub(crate) fn write_file_with(
    path: &Path,
    options: WriteOptions,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), InputError> {
    atomic::write_atomically_with(path, options, write).map_err(|error| InputError {
        path: path.to_path_buf(),
        error,
    })
}

/// Writes what `write` writes to `output` (safely), or to stdout when there is none.
pub(crate) fn emit_with(
    console: &mut Console,
    output: Option<&Path>,
    options: WriteOptions,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Error> {
    match output {
        Some(path) => write_file_with(path, options, write)?,
        None => console.out_with(write)?,
    }
    Ok(())
}

/// The paths of a command line, for a message.
pub(crate) fn join(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// "no .txt or .json files in …": the error of a command whose paths hold no input.
pub(crate) fn no_inputs(paths: &[PathBuf]) -> Error {
    format!("no .txt or .json files in {}", join(paths)).into()
}

/// The files under `paths` less those their nearest foon.toml excludes (the commands other than
/// lint read nothing else of it), and the `motions` file of the first path's foon.toml.
pub(crate) fn configured_inputs(
    paths: &[PathBuf],
) -> Result<(Vec<PathBuf>, Option<PathBuf>), Error> {
    use crate::config::{ConfigChoice, Overrides, Project};
    let mut project = Project::new(ConfigChoice::Discover, Overrides::default(), &[], false)?;
    let files = project.collect_files(paths)?;
    let motions = project.run_settings(paths)?.config.motions.clone();
    Ok((files, motions))
}

/// Reads the success-rate file into `db`; its own diagnostics are returned with the table.
pub(crate) fn read_rates(
    db: &mut SourceDb,
    path: &Path,
) -> Result<(crate::motions::RateTable, Vec<crate::Diagnostic>), InputError> {
    let id = db.add(crate::workspace::read_source(path)?);
    Ok(crate::motions::parse_rates(db.get(id), id))
}

/// Whether any of `diagnostics` is an error.
pub(crate) fn has_errors(diagnostics: &[crate::Diagnostic]) -> bool {
    diagnostics
        .iter()
        .any(|d| d.severity == crate::Severity::Error)
}
