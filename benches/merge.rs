//! Merge speed: FOON-111 (needs FOON_CORPUS), and synthetic networks of 62,500 and (with
//! FOON_BENCH_LARGE=1) 1,000,000 units spread over files as `examples/synthetic.rs` writes them,
//! to see how the time grows with 16x the input. Files are read before timing.
//! Run with `FOON_CORPUS=../shared/corpus cargo bench --bench merge`.

/// The allocator of the `foon` binary, so the numbers are the binary's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use criterion::Criterion;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

/// `units` synthetic units in `files` files; 30% of the files repeat another file's session.
fn synthetic(units: usize, files: usize) -> foon::SourceDb {
    let mut db = foon::SourceDb::new();
    for f in 0..files {
        let share = units / files + usize::from(f < units % files);
        let mut options = foon::synthetic::SyntheticOptions::new(share, 7 + (f * 7 / 10) as u64);
        options.duplicate_fraction = 0.0;
        db.add(foon::Source::new(
            format!("{f:05}.txt"),
            foon::synthetic::generate_with(&options),
        ));
    }
    db
}

fn merge(db: &foon::SourceDb) -> usize {
    let options = foon::merge::MergeOptions {
        skip_invalid: true,
        ..Default::default()
    };
    foon::merge::merge(db, &options)
        .expect("merges")
        .network
        .units
        .len()
}

fn main() {
    let mut criterion = Criterion::default()
        .configure_from_args()
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    match std::env::var_os("FOON_CORPUS")
        .map(PathBuf::from)
        .filter(|p| p.is_dir())
    {
        Some(corpus) => {
            let db =
                foon::workspace::read_sources(&[corpus.join("foon-111/labels")]).expect("reads");
            criterion.bench_function("merge FOON-111 (labels, 111 files)", |b| {
                b.iter(|| black_box(merge(&db)))
            });
        }
        None => eprintln!("FOON-111 merge bench skipped: set FOON_CORPUS to the corpus folder"),
    }
    let small = synthetic(62_500, 7);
    criterion.bench_function("merge synthetic 62,500 units (7 files)", |b| {
        b.iter(|| black_box(merge(&small)))
    });
    if std::env::var_os("FOON_BENCH_LARGE").is_some() {
        let large = synthetic(1_000_000, 100);
        criterion.bench_function("merge synthetic 1,000,000 units (100 files)", |b| {
            b.iter(|| black_box(merge(&large)))
        });
    } else {
        eprintln!("1,000,000-unit merge skipped: set FOON_BENCH_LARGE=1 (about two minutes)");
    }
    criterion.final_summary();
}
