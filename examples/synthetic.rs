//! Writes a synthetic network: `cargo run --release --example synthetic -- UNITS SEED [FILES] OUT_DIR`.
//! With FILES > 1 the units are spread over that many files, as a folder of subgraphs.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [units, seed, files, out] = args.as_slice() else {
        eprintln!("usage: synthetic UNITS SEED FILES OUT_DIR");
        std::process::exit(2);
    };
    let (units, seed, files): (usize, u64, usize) = (
        units.parse().expect("UNITS"),
        seed.parse().expect("SEED"),
        files.parse().expect("FILES"),
    );
    std::fs::create_dir_all(out).expect("create OUT_DIR");
    for f in 0..files {
        let share = units / files + usize::from(f < units % files);
        let text = foon::synthetic::generate(share, seed.wrapping_add(f as u64));
        std::fs::write(format!("{out}/{f:05}.txt"), text).expect("write");
    }
}
