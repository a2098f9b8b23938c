//! Runs merge's per-file work (parse, lint error rules, lower) on one file many times, for
//! profiling: `cargo run --release --example check_profile -- FILE [RUNS]`.

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let path = std::env::args().nth(1).expect("FILE");
    let runs: usize = std::env::args()
        .nth(2)
        .map_or(10, |r| r.parse().expect("RUNS"));
    let source = foon::workspace::read_source(std::path::Path::new(&path)).expect("reads");
    let options = foon::lint::LintOptions {
        skip_warning_only_rules: true,
        ..Default::default()
    };
    let mut best = std::time::Duration::MAX;
    for _ in 0..runs {
        let t = std::time::Instant::now();
        let mut network = foon::model::Network::with_capacity(source.line_count());
        let mut words = foon::lint::vocabulary::Vocabulary::default();
        let linted = foon::lint::check_text(
            &source,
            foon::FileId(0),
            &mut network,
            &options,
            Some(&mut words),
        );
        std::hint::black_box((linted.units.len(), network.units.len()));
        best = best.min(t.elapsed());
    }
    let per = best;
    println!(
        "best of {runs}: {per:?}, {:.0} MB/s",
        source.text.len() as f64 / 1e6 / per.as_secs_f64()
    );
}
