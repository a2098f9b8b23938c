//! The one path by which commands write to stdout and stderr. The policy of docs/ lives here
//! once: stdout is buffered and flushed, a closed pipe ends a command quietly (exit 0, see
//! [`super::is_closed_pipe`]) and any other stdout failure is an error (exit 2); stderr is
//! best-effort, as nothing is left to report its failure to. A captured console keeps both
//! streams in memory, so a test runs a command without a process.

use crate::output::human;
use crate::output::stdout::{self, StdoutError};
use crate::{Diagnostic, SourceDb};
use codespan_reporting::term::WriteStyle;
use codespan_reporting::term::termcolor::{BufferedStandardStream, ColorChoice, NoColor};
use std::io::{self, Write};

/// `--color`: when to colour output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Color {
    Auto,
    Always,
    Never,
}

/// Where a command's output goes: the process's streams, or memory.
pub struct Console {
    /// For diagnostics on stderr.
    stderr_color: ColorChoice,
    /// For human lint output on stdout.
    stdout_color: ColorChoice,
    captured: Option<Captured>,
}

/// What a captured console was given.
#[derive(Default, Debug)]
pub struct Captured {
    pub stdout: Vec<u8>,
    pub stderr: Vec<u8>,
}

impl Console {
    /// The process's stdout and stderr; `auto` colours diagnostics only when stderr is a
    /// terminal.
    pub fn new(color: Color) -> Console {
        let choice = match color {
            Color::Auto if io::IsTerminal::is_terminal(&io::stderr()) => ColorChoice::Auto,
            Color::Auto | Color::Never => ColorChoice::Never,
            Color::Always => ColorChoice::Always,
        };
        Console {
            stderr_color: choice,
            stdout_color: choice,
            captured: None,
        }
    }

    /// A console that keeps everything written, without colour.
    pub fn captured() -> Console {
        Console {
            stderr_color: ColorChoice::Never,
            stdout_color: ColorChoice::Never,
            captured: Some(Captured::default()),
        }
    }

    /// What was written, if this console captures.
    pub fn into_captured(self) -> Option<Captured> {
        self.captured
    }

    /// Writes what `write` writes to stdout (buffered) and flushes it.
    pub fn out_with(
        &mut self,
        write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> Result<(), StdoutError> {
        match &mut self.captured {
            Some(captured) => write(&mut captured.stdout).map_err(StdoutError),
            None => stdout::with_stdout(write),
        }
    }

    /// Writes `text` to stdout.
    pub fn out(&mut self, text: &str) -> Result<(), StdoutError> {
        self.out_with(|out| out.write_all(text.as_bytes()))
    }

    /// Writes what `write` writes, in colour when asked, to stdout.
    pub fn out_colored(
        &mut self,
        write: impl FnOnce(&mut dyn WriteStyle) -> io::Result<()>,
    ) -> Result<(), StdoutError> {
        match &mut self.captured {
            Some(captured) => write(&mut NoColor::new(&mut captured.stdout)).map_err(StdoutError),
            None => {
                // Buffered: a report is thousands of small pieces, each a write call unbuffered
                // (stdout is only line-buffered).
                let mut out = BufferedStandardStream::stdout(self.stdout_color);
                write(&mut out)
                    .and_then(|()| out.flush())
                    .map_err(StdoutError)
            }
        }
    }

    /// Writes a message to stderr. Used through the `errln!` macro.
    pub fn err_fmt(&mut self, args: std::fmt::Arguments<'_>) {
        match &mut self.captured {
            Some(captured) => {
                let _ = captured.stderr.write_fmt(args);
            }
            // Best effort: with stderr gone there is nowhere to report that it is.
            None => {
                let _ = io::stderr().lock().write_fmt(args);
            }
        }
    }

    /// Writes `text` to stderr as it is.
    pub fn err(&mut self, text: &str) {
        self.err_fmt(format_args!("{text}"));
    }

    /// Writes diagnostics to stderr as rustc does (see [`human::write_diagnostics`]).
    pub fn diagnostics(&mut self, db: &SourceDb, diagnostics: &[Diagnostic]) -> io::Result<()> {
        match &mut self.captured {
            Some(captured) => {
                human::write_diagnostics(&mut NoColor::new(&mut captured.stderr), db, diagnostics)
            }
            None => {
                // Buffered, and flushed before anything else is written to stderr.
                let mut err = BufferedStandardStream::stderr(self.stderr_color);
                human::write_diagnostics(&mut err, db, diagnostics).and_then(|()| err.flush())
            }
        }
    }
}
