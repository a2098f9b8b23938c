//! Parse throughput on one file, ten times: `cargo run --release --example parseonly -- FILE`.

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    sizes();
    let path = std::env::args().nth(1).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let source = foon::Source::from_bytes(path.clone(), &bytes);
    let t = std::time::Instant::now();
    let mut n = 0;
    for _ in 0..10 {
        let p = foon::parse(&source, foon::FileId(0));
        n += p.file.lines.len();
    }
    let dt = t.elapsed().as_secs_f64();
    println!("{:.0} MB/s ({n})", bytes.len() as f64 * 10.0 / 1e6 / dt);
}

#[allow(dead_code)]
fn sizes() {
    use foon::syntax::ast::*;
    eprintln!(
        "Line {} LineKind {} Object {} State {} Motion {} Fields {} Times {} Unit {}",
        std::mem::size_of::<Line>(),
        std::mem::size_of::<LineKind>(),
        std::mem::size_of::<ObjectLine>(),
        std::mem::size_of::<StateLine>(),
        std::mem::size_of::<MotionLine>(),
        std::mem::size_of::<Fields>(),
        std::mem::size_of::<Times>(),
        std::mem::size_of::<UnitSyntax>()
    );
}
