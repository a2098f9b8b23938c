//! What each phase of merge's per-file work costs on one file: parsing, lowering, each rule
//! family, the vocabulary count and freeing the syntax tree, best of 25 runs each:
//! `cargo run --release --example phase_costs -- FILE`.

/// The allocator of the `foon` binary, so the numbers are the binary's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::time::{Duration, Instant};

/// The shortest of `runs` timed calls of `f`.
fn best(runs: usize, mut f: impl FnMut()) -> Duration {
    let mut b = Duration::MAX;
    for _ in 0..runs {
        let t = Instant::now();
        f();
        b = b.min(t.elapsed());
    }
    b
}
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let source = foon::workspace::read_source(std::path::Path::new(&path)).unwrap();
    let id = foon::FileId(0);
    let runs = 25;
    let parse = best(runs, || {
        std::hint::black_box(foon::parse(&source, id));
    });
    let parsed = foon::parse(&source, id);
    let lower = best(runs, || {
        let mut n = foon::model::Network::with_capacity(source.line_count());
        std::hint::black_box(foon::model::lower_file(&parsed.file, &source, id, &mut n));
    });
    let mut network = foon::model::Network::with_capacity(source.line_count());
    let units = foon::model::lower_file(&parsed.file, &source, id, &mut network);
    let input = foon::lint::FileInput {
        file: id,
        source: &source,
        syntax: &parsed.file,
        network: &network,
        units: &units,
        notation: foon::syntax::clock::Notation::of(&parsed.file),
    };
    let structure = best(runs, || {
        let mut d = Vec::new();
        foon::lint::structure::check(&input, &mut d);
        std::hint::black_box(d);
    });
    let values = best(runs, || {
        let mut d = Vec::new();
        foon::lint::values::check(&input, &mut d);
        std::hint::black_box(d);
    });
    let objects = best(runs, || {
        let mut d = Vec::new();
        foon::lint::objects::check(&input, &mut d);
        std::hint::black_box(d);
    });
    let containment = best(runs, || {
        let mut d = Vec::new();
        foon::lint::containment::check(&input, &mut d);
        std::hint::black_box(d);
    });
    let relations = best(runs, || {
        let mut d = Vec::new();
        foon::lint::relations::check(&input, &mut d);
        std::hint::black_box(d);
    });
    let continuity = best(runs, || {
        // What a whole file runs: F504 over its steps, F505 over its units in order.
        use foon::lint::continuity::{Conflicts, Continuity, steps};
        let mut d = Vec::new();
        let mut prints = foon::model::fingerprint::Fingerprinter::new(&network);
        Conflicts::default().check(id, &steps(&input, &mut prints), &mut d);
        Continuity::default().check(&input, &mut prints, &mut d);
        std::hint::black_box(d);
    });
    let ids = best(runs, || {
        let mut d = Vec::new();
        std::hint::black_box(foon::lint::ids::check_file(&input, &mut d));
    });
    let vocab = best(runs, || {
        let mut v = foon::lint::vocabulary::Vocabulary::default();
        v.count_file(&input, None);
        std::hint::black_box(v);
    });
    let mut dropped = Duration::MAX;
    for _ in 0..runs {
        let p = foon::parse(&source, id);
        let t = Instant::now();
        drop(p);
        dropped = dropped.min(t.elapsed());
    }
    println!("drop of the syntax tree {dropped:?}");
    println!(
        "parse {parse:?} lower {lower:?} structure {structure:?} values {values:?} objects {objects:?} ids {ids:?} vocab {vocab:?}"
    );
    println!("containment {containment:?} relations {relations:?} continuity {continuity:?}");
}
