//! Times `foon::merge::merge` on a folder, files read beforehand:
//! `cargo run --release --example merge_timing -- FOLDER [RUNS]`.

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let folder = std::path::PathBuf::from(std::env::args().nth(1).expect("FOLDER"));
    let runs: usize = std::env::args()
        .nth(2)
        .map_or(10, |r| r.parse().expect("RUNS"));
    let t = std::time::Instant::now();
    let db = foon::workspace::read_sources(&[folder]).expect("reads");
    println!("read {} files in {:?}", db.len(), t.elapsed());
    let options = foon::merge::MergeOptions {
        skip_invalid: true,
        ..Default::default()
    };
    let mut best = std::time::Duration::MAX;
    for _ in 0..runs {
        let t = std::time::Instant::now();
        let merged = foon::merge::merge(&db, &options).expect("merges");
        let elapsed = t.elapsed();
        best = best.min(elapsed);
        std::hint::black_box(merged.network.units.len());
    }
    println!("merge: best of {runs} {best:?}");
    let t = std::time::Instant::now();
    let merged = foon::merge::merge(&db, &options).expect("merges");
    let text = foon::merge::to_text(&merged, &db, false);
    println!("merge + text {:?} ({} bytes)", t.elapsed(), text.len());
}
