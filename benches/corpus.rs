//! Linting the whole public corpus at once, as `foon lint $FOON_CORPUS` does: every file read
//! into one `SourceDb` (outside the measurement), then `foon::lint::lint(&db)`. Run with
//! `FOON_CORPUS=../shared/corpus cargo bench --bench corpus`; without the variable (or when it
//! names no folder) the bench says so and measures nothing.

/// The allocator of the `foon` binary, so the numbers are the binary's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use criterion::{Criterion, Throughput};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

fn main() {
    let Some(dir) = std::env::var_os("FOON_CORPUS")
        .map(PathBuf::from)
        .filter(|p| p.is_dir())
    else {
        eprintln!(
            "corpus bench skipped: set FOON_CORPUS to the corpus folder (e.g. ../shared/corpus)"
        );
        return;
    };
    let db = match foon::workspace::read_sources(std::slice::from_ref(&dir)) {
        Ok(db) => db,
        Err(error) => {
            eprintln!("corpus bench skipped: {error}");
            return;
        }
    };
    let bytes: usize = db.iter().map(|(_, s)| s.text.len()).sum();
    let report = foon::lint(&db);
    let summary = report.summary();
    eprintln!(
        "corpus {}: {} files, {:.2} MB, {} errors, {} warnings",
        dir.display(),
        db.len(),
        bytes as f64 / 1e6,
        summary.errors,
        summary.warnings
    );

    let mut criterion = Criterion::default().configure_from_args();
    let mut group = criterion.benchmark_group("corpus");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(5));
    group.throughput(Throughput::Bytes(bytes as u64));
    group.bench_function("lint", |b| {
        b.iter(|| black_box(foon::lint::lint(black_box(&db))))
    });
    group.finish();
    criterion.final_summary();
}
