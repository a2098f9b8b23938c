//! Times each stage on one file: `cargo run --release --example timing -- FILE`.
use std::time::Instant;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let path = std::env::args().nth(1).expect("FILE");
    let bytes = std::fs::read(&path).expect("read");
    let mb = bytes.len() as f64 / 1e6;
    let t = Instant::now();
    let source = foon::Source::from_bytes(path.clone(), &bytes);
    let t_source = t.elapsed();
    let t = Instant::now();
    let parsed = foon::parse(&source, foon::FileId(0));
    let t_parse = t.elapsed();
    let t = Instant::now();
    let mut network = foon::model::Network::new();
    let _ = foon::model::lower_file(&parsed.file, &source, foon::FileId(0), &mut network);
    let t_lower = t.elapsed();
    let t = Instant::now();
    let mut network = foon::model::Network::new();
    let (d, _) = foon::lint::lint_text(&source, foon::FileId(0), &mut network);
    let t_lint = t.elapsed();
    let rate = |d: std::time::Duration| mb / d.as_secs_f64();
    println!("{mb:.1} MB, {} lines", parsed.file.lines.len());
    println!(
        "source {:?} parse {:?} ({:.0} MB/s) lower {:?} lint(all) {:?} ({:.0} MB/s), {} diagnostics",
        t_source,
        t_parse,
        rate(t_parse),
        t_lower,
        t_lint,
        rate(t_lint),
        d.len()
    );
}
