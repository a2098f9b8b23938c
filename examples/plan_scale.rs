//! Times planning on a synthetic network (kitchen: every input no earlier unit made): `cargo run --release --example plan_scale -- UNITS`.
use foon::plan::{Algorithm, Cost, Outcome, Problem, Reach};
use std::time::Instant;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let units: usize = std::env::args()
        .nth(1)
        .map_or(1_000_000, |u| u.parse().expect("UNITS"));
    let mut db = foon::SourceDb::new();
    db.add(foon::Source::new(
        "synthetic.txt",
        foon::synthetic::generate(units, 11),
    ));
    let t = Instant::now();
    let network = foon::merge::merge(&db, &Default::default())
        .expect("merges")
        .network;
    println!(
        "load+merge {:?}: {} distinct units",
        t.elapsed(),
        network.units.len()
    );
    let kitchen = foon::synthetic::starting_objects(&network);
    let goal = network.units.last().expect("units").outputs[0].object;
    let t = Instant::now();
    let problem = Problem::new(&network, &kitchen);
    println!("graph {:?}", t.elapsed());
    let t = Instant::now();
    let reach = Reach::compute(&problem);
    println!("fixpoint {:?}", t.elapsed());
    let names = |_| String::new();
    for algorithm in Algorithm::ALL {
        let t = Instant::now();
        let outcome =
            foon::plan::plan(&problem, &reach, goal, algorithm, Cost::Steps, None, &names);
        let size = match &outcome {
            Outcome::Plan(p) => p.steps.len(),
            _ => 0,
        };
        println!("{} {:?}: {size} units", algorithm.name(), t.elapsed());
    }
    // Repeated, for profiling (`FOON_REPEAT=20`).
    let repeat: usize = std::env::var("FOON_REPEAT")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(0);
    for _ in 0..repeat {
        std::hint::black_box(foon::plan::plan(
            &problem,
            &reach,
            goal,
            Algorithm::Optimal,
            Cost::Steps,
            None,
            &names,
        ));
    }
}
