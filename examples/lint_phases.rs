//! Where the time of `foon lint FILE` goes, phase by phase, on the calling thread's clock:
//! reading, the lint run, the report, and freeing what the run holds:
//! `cargo run --release --example lint_phases -- FILE`.

/// The allocator of the `foon` binary, so the numbers are the binary's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::time::Instant;

fn main() {
    let path = std::path::PathBuf::from(std::env::args().nth(1).expect("a file"));
    let t = Instant::now();
    let source = foon::workspace::read_source(&path).expect("readable");
    let read = t.elapsed();
    let mut db = foon::SourceDb::new();
    db.add(source);
    let t = Instant::now();
    let parts = foon::lint::LintOptions::default()
        .parts(db.get(foon::FileId(0)))
        .len();
    let split = t.elapsed();
    let t = Instant::now();
    let report = foon::lint::lint_with(&db, &foon::lint::LintOptions::default());
    let lint = t.elapsed();
    let t = Instant::now();
    let mut console = foon::commands::Console::captured();
    console
        .diagnostics(&db, &report.diagnostics)
        .expect("rendered");
    let render = t.elapsed();
    let t = Instant::now();
    drop(console);
    drop(report);
    drop(db);
    let free = t.elapsed();
    println!(
        "read {read:.2?}  split ({parts} parts) {split:.2?}  lint {lint:.2?}  render {render:.2?}  free {free:.2?}"
    );
}
