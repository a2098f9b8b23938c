//! Times `foon::merge::merge` on a folder, files read beforehand, and reports the peak resident
//! memory after each phase (on Linux): `cargo run --release --example merge_timing -- FOLDER [RUNS]`.

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// The process's peak resident memory so far, from `/proc/self/status` (empty elsewhere).
fn peak_memory() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM"))
                .map(str::to_owned)
        })
        .map_or_else(String::new, |l| {
            l.split_whitespace().skip(1).collect::<Vec<_>>().join(" ")
        })
}

fn main() {
    let folder = std::path::PathBuf::from(std::env::args().nth(1).expect("FOLDER"));
    let runs: usize = std::env::args()
        .nth(2)
        .map_or(10, |r| r.parse().expect("RUNS"));
    let t = std::time::Instant::now();
    let db = foon::workspace::read_sources(&[folder]).expect("reads");
    println!(
        "read {} files in {:?}; peak memory {}",
        db.len(),
        t.elapsed(),
        peak_memory()
    );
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
    println!(
        "merge: best of {runs} {best:?}; peak memory {}",
        peak_memory()
    );
    let t = std::time::Instant::now();
    let merged = foon::merge::merge(&db, &options).expect("merges");
    let text = foon::merge::to_text(&merged, &db, false);
    println!(
        "merge + text {:?} ({} bytes); peak memory {}",
        t.elapsed(),
        text.len(),
        peak_memory()
    );
}
