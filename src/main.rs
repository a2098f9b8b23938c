//! The `foon` command: argument parsing, printing and exit codes. Every command is a library
//! function in `foon::commands`, taking its clap `Args` struct.

use clap::{Parser, Subcommand};
use foon::commands::{self, Color, Console, Status};
use foon::output::human;
use std::process::ExitCode;

/// glibc malloc fragments badly under the many small, short-lived allocations of parsing
/// (a 1M-unit merge spent a fifth of its time in malloc_consolidate); mimalloc does not. It is
/// built without its transparent-huge-page advice (`no_thp`): the kernel zeroes each 2 MiB
/// page on first touch, and a 1M-unit merge spent a fifth of its time doing so.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// mimalloc's `mi_option_purge_delay` (its place in `mi_option_e` of the mimalloc 3 that
/// libmimalloc-sys builds; the crate names no constant for it). A test holds it to its default.
const PURGE_DELAY: libmimalloc_sys::mi_option_t = 15;

/// How long freed memory is kept before it is handed back to the system, in milliseconds.
/// mimalloc keeps it for a second, and the parts a command reads on all cores are freed on the
/// thread that absorbs them, so a second of a large file's freed parts stayed resident: a
/// quarter of a second took 8–12% off the peaks of lint and merge of a 289 MB network
/// (lint 488–533 MiB to 431–463 MiB) for 0.2–0.4 s more of system time. Immediate purging
/// costs seconds of system time. `MIMALLOC_PURGE_DELAY` in the environment still decides.
const PURGE_DELAY_MS: std::ffi::c_long = 250;

/// Sets the allocator's options, unless the environment sets them.
fn configure_allocator() {
    if std::env::var_os("MIMALLOC_PURGE_DELAY").is_none() {
        // SAFETY: the call stores an option's value; mimalloc reads it when it next purges.
        unsafe { libmimalloc_sys::mi_option_set(PURGE_DELAY, PURGE_DELAY_MS) }
    }
}

#[derive(Parser)]
#[command(
    name = "foon",
    version,
    about = "Lint, format, merge and plan with FOON annotations"
)]
struct Cli {
    /// When to colour output.
    #[arg(long, value_enum, default_value_t = Color::Auto, global = true)]
    color: Color,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check FOON files (.txt subgraphs and networks, .json subgraphs, kitchens and goals).
    Lint(commands::lint::LintArgs),
    /// Print files in canonical form, check that they are, or rewrite them.
    Fmt(commands::fmt::FmtArgs),
    /// Serve the Language Server Protocol on stdin/stdout, for editors (see docs/lsp.md).
    Lsp,
    /// Print the documentation of a diagnostic code or rule name, e.g. `foon explain F203` or
    /// `foon explain multiple-motions`.
    Explain(commands::explain::ExplainArgs),
    /// Merge subgraphs into one network, removing duplicate units.
    Merge(commands::merge::MergeArgs),
    /// Report a network's motions against a success-rate file: rates, use counts, gaps.
    Motions(commands::motions::MotionsArgs),
    /// Plan how to make a goal from the kitchen: a task tree a robot can execute.
    Plan(commands::plan::PlanArgs),
    /// Convert one subgraph between FOON text and foon's JSON.
    Convert(commands::convert::ConvertArgs),
}

fn main() -> ExitCode {
    configure_allocator();
    let cli = Cli::parse();
    // Without it an interrupted write leaves its temporary file behind; the write itself is
    // still atomic, so a failure here only loses that clean-up.
    let _ = foon::output::atomic::remove_temporaries_on_signals();
    let mut console = Console::new(cli.color);
    let console = &mut console;
    let result = match &cli.command {
        Command::Lint(args) => commands::lint::run(args, console),
        Command::Fmt(args) => commands::fmt::run(args, console),
        Command::Explain(args) => commands::explain::run(args, console),
        Command::Lsp => foon::lsp::run()
            .map(|code| match code {
                0 => Status::Success,
                1 => Status::Findings,
                _ => Status::Usage,
            })
            .map_err(Into::into),
        Command::Merge(args) => commands::merge::run(args, console),
        Command::Motions(args) => commands::motions::run(args, console),
        Command::Plan(args) => commands::plan::run(args, console),
        Command::Convert(args) => commands::convert::run(args, console),
    };
    match result {
        Ok(status) => ExitCode::from(status.code()),
        // Nothing more can be read: the command has done all it usefully can.
        Err(error) if commands::is_closed_pipe(&error) => ExitCode::SUCCESS,
        Err(error) => {
            // Paths and labels in a message come from the input: escaped like diagnostics.
            console.err(&format!(
                "error: {}\n",
                human::escape_text(&error.to_string())
            ));
            ExitCode::from(Status::Usage.code())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The option set is the purge delay: its default is mimalloc 3's second, and setting it
    /// reads back.
    #[test]
    fn the_purge_delay_is_the_option_set() {
        if std::env::var_os("MIMALLOC_PURGE_DELAY").is_some() {
            eprintln!("MIMALLOC_PURGE_DELAY is set; skipping");
            return;
        }
        // SAFETY: reading and storing an option's value.
        let before = unsafe { libmimalloc_sys::mi_option_get(PURGE_DELAY) };
        assert_eq!(before, 1000, "mi_option_purge_delay's default");
        configure_allocator();
        let after = unsafe { libmimalloc_sys::mi_option_get(PURGE_DELAY) };
        assert_eq!(after, PURGE_DELAY_MS);
    }
}
