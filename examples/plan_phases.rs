//! Where the time of `foon plan --network NET --kitchen K` goes before and after the search:
//! reading and merging the network, building the planner, the planning graph and its
//! fixpoint, and freeing them: `cargo run --release --example plan_phases -- NET KITCHEN`.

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
    let mut args = std::env::args().skip(1);
    let net = std::path::PathBuf::from(args.next().expect("a network"));
    let kitchen_path = std::path::PathBuf::from(args.next().expect("a kitchen"));
    let (db, read) = timed(|| {
        let mut db = foon::SourceDb::new();
        db.add(foon::workspace::read_source(&net).expect("readable"));
        db
    });
    // As `foon plan` merges its network: invalid units skipped, no label-variant check.
    let options = foon::merge::MergeOptions {
        skip_invalid: true,
        skip_vocabulary: true,
        ..Default::default()
    };
    let (merged, merge) = timed(|| foon::merge::merge(&db, &options).expect("merges"));
    let (network, free_text) = timed(|| {
        drop(db);
        drop((merged.sources, merged.diagnostics));
        merged.network
    });
    let kitchen_source = foon::workspace::read_source(&kitchen_path).expect("kitchen");
    let kitchen = match foon::json::objects::read_list(&kitchen_source, foon::FileId(0)) {
        foon::json::objects::ObjectList::Read { records, .. } => records,
        _ => panic!("not a kitchen"),
    };
    let (planner, new) =
        timed(|| foon::plan::planner::Planner::new(network, vec!["net".into()], &kitchen, None));
    let (problem, graph) = timed(|| planner.problem());
    let (reach, fixpoint) = timed(|| foon::plan::Reach::compute(&problem));
    // Not `timed`: the graph borrows the planner, so the two are dropped one after the other.
    let t = Instant::now();
    drop((reach, problem));
    drop(planner);
    let free = t.elapsed();
    println!(
        "read {read:.2?}  merge {merge:.2?}  free text {free_text:.2?}  planner {new:.2?}  graph {graph:.2?}  fixpoint {fixpoint:.2?}  free {free:.2?}"
    );
}
