//! Where the time of `foon lint FILE` goes, phase by phase, on the calling thread's clock:
//! reading, the lint run, the report, and freeing what the run holds:
//! `cargo run --release --example lint_phases -- FILE`.

/// The allocator of the `foon` binary, so the numbers are the binary's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::time::{Duration, Instant};

/// What `f` gives, and how long it took.
fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let t = Instant::now();
    let value = f();
    (value, t.elapsed())
}

fn main() {
    let path = std::path::PathBuf::from(std::env::args().nth(1).expect("a file"));
    let (source, read) = timed(|| foon::workspace::read_source(&path).expect("readable"));
    let mut db = foon::SourceDb::new();
    let file = db.add(source);
    let options = foon::lint::LintOptions::default();
    let (parts, split) = timed(|| options.parts(db.get(file)).len());
    let (report, lint) = timed(|| foon::lint::lint_with(&db, &options));
    let (console, render) = timed(|| {
        let mut console = foon::commands::Console::captured();
        console
            .diagnostics(&db, &report.diagnostics)
            .expect("rendered");
        console
    });
    let ((), free) = timed(|| drop((console, report, db)));
    println!(
        "read {read:.2?}  split ({parts} parts) {split:.2?}  lint {lint:.2?}  render {render:.2?}  free {free:.2?}"
    );
}
