//! Throughput of parsing and linting one large synthetic network (about 20 MB, from
//! `foon::synthetic`). Run with `cargo bench --bench parse`; the numbers are in
//! docs/performance.md.

/// The allocator of the `foon` binary, so the numbers are the binary's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use foon::model::Network;
use foon::synthetic::{self, SyntheticOptions};
use foon::{FileId, Source, SourceDb};
use std::hint::black_box;
use std::time::Duration;

/// About 226 bytes a unit: 90,000 units are about 20 MB.
const UNITS: usize = 90_000;
const SEED: u64 = 1;

fn network() -> Source {
    let text = synthetic::generate_with(&SyntheticOptions::new(UNITS, SEED));
    Source::new("synthetic.txt", text)
}

fn bench(c: &mut Criterion) {
    let source = network();
    let bytes = source.text.len() as u64;
    eprintln!(
        "synthetic network: {UNITS} units, {:.1} MB",
        bytes as f64 / 1e6
    );

    let mut group = c.benchmark_group("synthetic-20MB");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(8));
    group.throughput(Throughput::Bytes(bytes));
    group.bench_function("parse", |b| {
        b.iter(|| black_box(foon::parse(black_box(&source), FileId(0))))
    });
    // The same, with the syntax tree dropped outside the timing: the difference is the cost of
    // freeing the tree (one heap block per line and per list).
    group.bench_function("parse (drop not timed)", |b| {
        b.iter_with_large_drop(|| foon::parse(black_box(&source), FileId(0)))
    });
    // A floor for any parser that looks at every byte: one memchr2 pass over TABs and newlines.
    group.bench_function("baseline: memchr2 tab/newline scan", |b| {
        b.iter(|| {
            black_box(memchr::memchr2_iter(b'\t', b'\n', black_box(source.text.as_bytes())).count())
        })
    });
    group.bench_function("lint_text", |b| {
        b.iter(|| {
            let mut network = Network::new();
            black_box(foon::lint::lint_text(
                black_box(&source),
                FileId(0),
                &mut network,
            ))
        })
    });
    group.bench_function("lint (SourceDb, all rules)", |b| {
        b.iter_batched(
            || {
                let mut db = SourceDb::new();
                db.add(source.clone());
                db
            },
            |db| black_box(foon::lint(&db)),
            BatchSize::PerIteration,
        )
    });
    // The index is built with the source (newlines counted per block, on all cores).
    group.bench_function("source with its line index, and one lookup", |b| {
        b.iter_batched(
            || source.text.to_string(),
            |text| {
                let source = Source::new("synthetic.txt", text);
                black_box(source.line_index(source.text.len()))
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();

    let mut group = c.benchmark_group("generate");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    let small = synthetic::generate(10_000, SEED).len() as u64;
    group.throughput(Throughput::Bytes(small));
    group.bench_function("10k units", |b| {
        b.iter(|| black_box(synthetic::generate(10_000, black_box(SEED))))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
