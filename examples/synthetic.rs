//! Writes a synthetic network as a folder of subgraphs:
//! `cargo run --release --example synthetic -- UNITS SEED FILES OUT_DIR`.
//!
//! Like real per-video subgraphs, the duplicates are across files: 30% of the files repeat the
//! session of another file (as recipes share steps), and units are not copied within a file.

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
        let mut options =
            foon::synthetic::SyntheticOptions::new(share, seed.wrapping_add((f * 7 / 10) as u64));
        options.duplicate_fraction = 0.0;
        let text = foon::synthetic::generate_with(&options);
        std::fs::write(format!("{out}/{f:05}.txt"), text).expect("write");
    }
}
