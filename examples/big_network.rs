//! One big network file against the many-file path: generates the networks of
//! docs/performance.md ("One big file") under a scratch folder, runs the release `foon` binary
//! on each, and prints wall time and peak memory per row next to a floor (read the file, split
//! it into units, hash and deduplicate their lines).
//!
//! ```sh
//! cargo build --release
//! FOON_CORPUS=../shared/corpus cargo run --release --example big_network -- SCRATCH_DIR [ROWS]
//! ```
//!
//! ROWS picks rows by name (`lint,merge,plan,concat,cut,growth,huge,motions,goals,
//! all-algorithms,json`, or `all` for every row; default every row but `huge`, the 1 GB file,
//! `all-algorithms`, `plan --algorithm all` on 1.5M units, and `json`, the network as a 1.5 GB
//! JSON document). The network is `course/FOON.txt` copied 421 times (1,000,717 units,
//! 289 MB), each object label of copy k, in `O` lines and in `[..]` and `{..}` values, followed
//! by ` c{k}`, so the vocabulary grows with the network as real data's does.
//! Each command runs three times (`BIG_NETWORK_RUNS=N` for another count); the figures are
//! the fastest run and its peak memory (in MiB: the kernel counts it in KiB), and the ratios to
//! the floor of wall and of CPU time.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Copies of the course network in the 1M-unit network.
const COPIES: usize = 421;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("floor") {
        floor(Path::new(&args[1]));
        return;
    }
    if args.first().map(String::as_str) == Some("measure") {
        let run = run_once(Path::new(&args[1]), &args[2..]);
        let (wall, cpu) = (run.time.as_nanos(), run.cpu.as_nanos());
        println!("{wall} {cpu} {} {}", run.peak_kb, run.status);
        return;
    }
    let Some(dir) = args.first().map(PathBuf::from) else {
        eprintln!("usage: big_network SCRATCH_DIR [ROWS]");
        std::process::exit(2);
    };
    let rows = args
        .get(1)
        .map_or("lint,merge,plan,concat,cut,growth,motions,goals", |r| r);
    let wants = |row: &str| rows.split(',').any(|r| r == row || r == "all");
    let corpus = PathBuf::from(std::env::var("FOON_CORPUS").expect("FOON_CORPUS"));
    let course = std::fs::read_to_string(corpus.join("course/FOON.txt")).expect("course/FOON.txt");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let foon = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/release/foon");
    assert!(
        foon.exists(),
        "build the binary first: cargo build --release"
    );
    let bench = Bench {
        foon,
        me: std::env::current_exe().expect("own path"),
    };

    let net = dir.join("net.txt");
    write_if_missing(&net, || copies(&course, 0..COPIES));
    let size = std::fs::metadata(&net).expect("net").len();
    println!("network: {} ({:.0} MB)", net.display(), size as f64 / 1e6);
    println!("| what | wall | CPU | peak memory | wall / floor, CPU / floor |");
    println!("| --- | --- | --- | --- | --- |");
    let floor = bench.floor(&net);
    println!(
        "{}",
        floor.row("floor: read, split into units, hash and dedup lines", None)
    );
    let lint = || bench.foon(&["lint", path(&net)]);
    if wants("lint") {
        println!("{}", lint().row("foon lint NET", Some(&floor)));
    }
    let merged = dir.join("merged.txt");
    let merge = || bench.foon(&["merge", "--skip-invalid", path(&net), "-o", path(&merged)]);
    if wants("merge") || wants("plan") || wants("goals") {
        let run = merge();
        if wants("merge") {
            println!("{}", run.row("foon merge NET -o OUT", Some(&floor)));
        }
    }
    if wants("plan") || wants("goals") {
        let kitchen = dir.join("kitchen.json");
        let goals_file = dir.join("goals.json");
        let goals = suffixed_records(&corpus.join("course/goal_nodes.json"), 0);
        std::fs::write(&kitchen, course_kitchen(&corpus, 0)).expect("kitchen");
        std::fs::write(&goals_file, serde_json::to_string(&goals).expect("json")).expect("goals");
        // The first goal alone, as a goals file (its label alone matches several objects).
        let first = dir.join("goal.json");
        std::fs::write(&first, serde_json::to_string(&goals[..1]).expect("json")).expect("goal");
        let label = goals[0]["label"].as_str().expect("goal label").to_string();
        let plan_dir = dir.join("plans");
        let _ = std::fs::remove_dir_all(&plan_dir);
        let one = bench.foon(&[
            "plan",
            "--network",
            path(&merged),
            "--kitchen",
            path(&kitchen),
            "--goals",
            path(&first),
            "-o",
            path(&plan_dir),
        ]);
        let what = format!("foon plan --network OUT, one goal ({label})");
        println!("{}", one.row(&what, Some(&floor)));
        let _ = std::fs::remove_dir_all(&plan_dir);
        let all = bench.foon(&[
            "plan",
            "--network",
            path(&merged),
            "--kitchen",
            path(&kitchen),
            "--goals",
            path(&goals_file),
            "-o",
            path(&plan_dir),
        ]);
        let further = all.time.saturating_sub(one.time) / (goals.len() as u32 - 1).max(1);
        println!(
            "{}",
            all.row(
                &format!("foon plan --goals ({} goals)", goals.len()),
                Some(&floor)
            )
        );
        println!("| each further goal | {} ms | | | |", further.as_millis());
    }
    if wants("concat") {
        // The bundled generator's 1M units in 1,000 files, as a folder and as one file.
        let folder = dir.join("synthetic");
        let one = dir.join("synthetic.txt");
        if !one.exists() {
            std::fs::create_dir_all(&folder).expect("folder");
            let mut all = std::fs::File::create(&one).expect("create");
            for f in 0..1000usize {
                let mut options =
                    foon::synthetic::SyntheticOptions::new(1000, 7 + (f * 7 / 10) as u64);
                options.duplicate_fraction = 0.0;
                let text = foon::synthetic::generate_with(&options);
                std::fs::write(folder.join(format!("{f:05}.txt")), &text).expect("write");
                all.write_all(text.as_bytes()).expect("write");
            }
        }
        let out = dir.join("concat-merged.txt");
        let folder_run = bench.foon(&["merge", "--skip-invalid", path(&folder), "-o", path(&out)]);
        println!(
            "{}",
            folder_run.row("synthetic 1M units, 1,000 files: merge DIR", None)
        );
        let file_run = bench.foon(&["merge", "--skip-invalid", path(&one), "-o", path(&out)]);
        println!(
            "{}",
            file_run.row("the same concatenated (one file): merge FILE", None)
        );
    }
    if wants("cut") || wants("growth") {
        // The network cut into files of 1,000 units, and its 1/16.
        let big = dir.join("cut");
        let small = dir.join("cut-16th");
        if !big.exists() {
            cut(
                &std::fs::read_to_string(&net).expect("net"),
                &big,
                1000,
                usize::MAX,
            );
            cut(
                &std::fs::read_to_string(&net).expect("net"),
                &small,
                1000,
                1000 / 16,
            );
        }
        let out = dir.join("cut-merged.txt");
        let large = bench.foon(&["merge", "--skip-invalid", path(&big), "-o", path(&out)]);
        println!(
            "{}",
            large.row("NET cut in 1,000 files: merge DIR", Some(&floor))
        );
        let small = bench.foon(&["merge", "--skip-invalid", path(&small), "-o", path(&out)]);
        println!(
            "{}",
            small.row("its first 1/16 (62 files): merge DIR", None)
        );
        println!("| 16x the input costs | {} | | | |", large.ratios(&small));
    }
    if wants("growth") {
        let sixteenth = dir.join("net-16th.txt");
        write_if_missing(&sixteenth, || copies(&course, 0..COPIES.div_ceil(16)));
        let large_lint = lint();
        let small_lint = bench.foon(&["lint", path(&sixteenth)]);
        println!("{}", small_lint.row("foon lint NET/16", None));
        println!(
            "| lint: 16x the input costs | {} | | |",
            large_lint.ratios(&small_lint)
        );
        let out = dir.join("growth-merged.txt");
        let large_merge = merge();
        let small_merge = bench.foon(&[
            "merge",
            "--skip-invalid",
            path(&sixteenth),
            "-o",
            path(&out),
        ]);
        println!("{}", small_merge.row("foon merge NET/16", None));
        println!(
            "| merge: 16x the input costs | {} | | |",
            large_merge.ratios(&small_merge)
        );
    }
    if wants("huge") {
        let huge = dir.join("net-1gb.txt");
        write_if_missing(&huge, || copies(&course, 0..COPIES * 7 / 2));
        let size = std::fs::metadata(&huge).expect("huge").len();
        let floor = bench.floor(&huge);
        println!(
            "{}",
            floor.row(&format!("floor, {:.2} GB", size as f64 / 1e9), None)
        );
        let run = bench.foon(&["lint", path(&huge)]);
        println!("{}", run.row("foon lint of the 1 GB file", Some(&floor)));
    }
    if wants("motions") {
        // 2M rate lines (195 of the motions unknown), and 1M repeated rate lines.
        let rates = dir.join("rates-2m.txt");
        write_if_missing(&rates, || {
            let mut text = String::new();
            for i in 0..2_000_000usize {
                text.push_str(&format!("motion number {i}\t0.5\n"));
            }
            text
        });
        let run = bench.foon(&["lint", "--motions", path(&rates), path(&net)]);
        println!(
            "{}",
            run.row("lint --motions (2M rate lines) NET", Some(&floor))
        );
        let repeated = dir.join("rates-repeated.txt");
        write_if_missing(&repeated, || "pour\t0.9\n".repeat(1_000_000));
        let run = bench.foon(&[
            "motions",
            path(&repeated),
            path(&corpus.join("course/FOON.txt")),
        ]);
        println!("{}", run.row("foon motions, 1M repeated rate lines", None));
    }
    if wants("all-algorithms") {
        // `--algorithm all` on 1.5M units (630 copies), for the first goal with a plan, against
        // one algorithm alone: the memory should be about one algorithm's.
        let big = dir.join("net-1.5m.txt");
        write_if_missing(&big, || copies(&course, 0..630));
        let merged_big = dir.join("merged-1.5m.txt");
        let run = bench.foon(&[
            "merge",
            "--skip-invalid",
            path(&big),
            "-o",
            path(&merged_big),
        ]);
        println!("{}", run.row("foon merge, 1.5M units (630 copies)", None));
        let kitchen = dir.join("kitchen.json");
        std::fs::write(&kitchen, course_kitchen(&corpus, 0)).expect("kitchen");
        let goal = dir.join("greek-salad.json");
        let goals = suffixed_records(&corpus.join("course/goal_nodes.json"), 0);
        std::fs::write(&goal, serde_json::to_string(&goals[1..2]).expect("json")).expect("goal");
        let motions = corpus.join("course/motion.txt");
        for algorithm in ["optimal", "all"] {
            let plan_dir = dir.join(format!("plans-{algorithm}"));
            let _ = std::fs::remove_dir_all(&plan_dir);
            let run = bench.foon(&[
                "plan",
                "--network",
                path(&merged_big),
                "--kitchen",
                path(&kitchen),
                "--motions",
                path(&motions),
                "--goals",
                path(&goal),
                "--algorithm",
                algorithm,
                "-o",
                path(&plan_dir),
            ]);
            let what = format!("plan --algorithm {algorithm}, 1.5M units, one goal");
            println!("{}", run.row(&what, None));
        }
    }
    if wants("goals") {
        let kitchen = dir.join("kitchen.json");
        let unknown = dir.join("unknown-goals.json");
        let records: Vec<serde_json::Value> = (0..10_000)
            .map(|i| serde_json::json!({"label": format!("no such thing {i}"), "states": []}))
            .collect();
        std::fs::write(&unknown, serde_json::to_string(&records).expect("json")).expect("write");
        let plan_dir = dir.join("unknown-plans");
        let _ = std::fs::remove_dir_all(&plan_dir);
        let run = bench.foon(&[
            "plan",
            "--network",
            path(&merged),
            "--kitchen",
            path(&kitchen),
            "--goals",
            path(&unknown),
            "-o",
            path(&plan_dir),
        ]);
        println!("{}", run.row("plan --goals, 10,000 unknown goals", None));
    }
    if wants("json") {
        // The same network as foon's JSON document (about 5x the text): written, linted and
        // planned on.
        let json = dir.join("merged.json");
        let run = bench.foon(&["merge", "--skip-invalid", path(&net), "-o", path(&json)]);
        let size = std::fs::metadata(&json).expect("json").len();
        println!(
            "{}",
            run.row(
                &format!("foon merge NET -o OUT.json ({:.2} GB)", size as f64 / 1e9),
                Some(&floor)
            )
        );
        let run = bench.foon(&["lint", path(&json)]);
        println!("{}", run.row("foon lint OUT.json", Some(&floor)));
        let kitchen = dir.join("kitchen.json");
        std::fs::write(&kitchen, course_kitchen(&corpus, 0)).expect("kitchen");
        let goal = dir.join("goal.json");
        let goals = suffixed_records(&corpus.join("course/goal_nodes.json"), 0);
        std::fs::write(&goal, serde_json::to_string(&goals[..1]).expect("json")).expect("goal");
        let plan_dir = dir.join("json-plans");
        let _ = std::fs::remove_dir_all(&plan_dir);
        let run = bench.foon(&[
            "plan",
            "--network",
            path(&json),
            "--kitchen",
            path(&kitchen),
            "--goals",
            path(&goal),
            "-o",
            path(&plan_dir),
        ]);
        println!(
            "{}",
            run.row("foon plan --network OUT.json, one goal", Some(&floor))
        );
    }
}

/// How the example runs commands.
struct Bench {
    foon: PathBuf,
    me: PathBuf,
}

/// One measured command: its best wall time, that run's CPU time (user and system) and peak
/// resident memory.
struct Run {
    time: Duration,
    cpu: Duration,
    peak_kb: i64,
    status: i32,
}

impl Run {
    fn row(&self, what: &str, floor: Option<&Run>) -> String {
        let ratio = floor.map_or(String::new(), |f| {
            format!("{:.1}x / {:.1}x", self.ratio(f), self.cpu_ratio(f))
        });
        format!(
            "| {what} | {:.2} s | {:.2} s | {:.0} MiB | {ratio} | (exit {})",
            self.time.as_secs_f64(),
            self.cpu.as_secs_f64(),
            self.peak_kb as f64 / 1024.0,
            self.status
        )
    }

    fn ratio(&self, other: &Run) -> f64 {
        self.time.as_secs_f64() / other.time.as_secs_f64()
    }

    /// The ratio of CPU times: steadier than wall times on a loaded machine.
    fn cpu_ratio(&self, other: &Run) -> f64 {
        self.cpu.as_secs_f64() / other.cpu.as_secs_f64()
    }

    /// Both ratios, for the growth rows.
    fn ratios(&self, other: &Run) -> String {
        format!(
            "{:.1}x wall, {:.1}x CPU",
            self.ratio(other),
            self.cpu_ratio(other)
        )
    }
}

impl Bench {
    fn foon(&self, args: &[&str]) -> Run {
        best_of(runs(), &self.foon, args)
    }

    fn floor(&self, file: &Path) -> Run {
        best_of(runs(), &self.me, &["floor", path(file)])
    }
}

/// How often each command runs: `BIG_NETWORK_RUNS`, else 3.
fn runs() -> usize {
    std::env::var("BIG_NETWORK_RUNS")
        .ok()
        .and_then(|r| r.parse().ok())
        .filter(|&r| r > 0)
        .unwrap_or(3)
}

/// Runs `program` `runs` times (output discarded) and keeps the fastest run. Each run is
/// measured by a fresh, small copy of this example (`measure`): Linux counts the memory of the
/// process that starts a program into the program's peak, and this one holds whole networks.
fn best_of(runs: usize, program: &Path, args: &[&str]) -> Run {
    let me = std::env::current_exe().expect("own path");
    (0..runs)
        .map(|_| {
            let out = Command::new(&me)
                .arg("measure")
                .arg(program)
                .args(args)
                .output()
                .expect("measure");
            let text = String::from_utf8(out.stdout).expect("UTF-8");
            let numbers: Vec<i64> = text
                .split_whitespace()
                .map(|n| n.parse().expect("number"))
                .collect();
            let [wall, cpu, peak_kb, status] = numbers[..] else {
                panic!("measure printed {text:?}");
            };
            Run {
                time: Duration::from_nanos(wall as u64),
                cpu: Duration::from_nanos(cpu as u64),
                peak_kb,
                status: status as i32,
            }
        })
        .min_by_key(|r| r.time)
        .expect("runs > 0")
}

/// One run, timed, with the child's own peak memory from `wait4`.
#[allow(clippy::zombie_processes)] // reaped by `wait4`, which `Child` does not know
fn run_once(program: &Path, args: &[impl AsRef<std::ffi::OsStr>]) -> Run {
    let start = Instant::now();
    let child = Command::new(program)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let mut status = 0;
    // SAFETY: rusage is plain data, and the pid is our own child, waited for once.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = child.id() as libc::pid_t;
    let waited = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(waited, pid, "wait4");
    let seconds = |t: libc::timeval| Duration::new(t.tv_sec as u64, t.tv_usec as u32 * 1000);
    Run {
        time: start.elapsed(),
        cpu: seconds(usage.ru_utime) + seconds(usage.ru_stime),
        peak_kb: usage.ru_maxrss,
        status: libc::WEXITSTATUS(status),
    }
}

fn path(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

fn write_if_missing(file: &Path, make: impl FnOnce() -> String) {
    if !file.exists() {
        std::fs::write(file, make()).expect("write");
    }
}

/// The course network copied once per `k`, each object label followed by ` c{k}`.
fn copies(course: &str, ks: std::ops::Range<usize>) -> String {
    let mut out = String::with_capacity(course.len() * ks.len() * 11 / 10);
    for k in ks {
        let suffix = format!(" c{k}");
        for line in course.lines() {
            let mut fields: Vec<String> = line.split('\t').map(str::to_string).collect();
            if fields[0].starts_with('O') && fields.len() >= 2 {
                fields[1].push_str(&suffix);
            } else if fields[0].starts_with('S') && fields.len() >= 3 {
                let value = &fields[2];
                let close = match value.chars().next() {
                    Some('[') => Some(']'),
                    Some('{') => Some('}'),
                    _ => None,
                };
                if let Some(close) = close
                    && value.len() >= 2
                    && value.ends_with(close)
                {
                    let items: Vec<String> = value[1..value.len() - 1]
                        .split(',')
                        .map(|i| format!("{i}{suffix}"))
                        .collect();
                    fields[2] = format!("{}{}{close}", &value[..1], items.join(","));
                }
            }
            out.push_str(&fields.join("\t"));
            out.push('\n');
        }
    }
    out
}

/// The course kitchen of copy `k`, corrected as the tests correct it: its one item with a lint
/// error (F403: a cutting board `empty` that contains garlic bread) loses the `empty` state;
/// with it, `foon plan` would stop at the kitchen's error and plan nothing.
fn course_kitchen(corpus: &Path, k: usize) -> String {
    let mut items = suffixed_records(&corpus.join("course/kitchen.json"), k);
    for item in &mut items {
        if item["label"] == format!("cutting board c{k}")
            && item["states"] == serde_json::json!(["empty"])
            && item["ingredients"] == serde_json::json!([format!("garlic bread c{k}")])
        {
            item["states"] = serde_json::json!([]);
        }
    }
    serde_json::to_string(&items).expect("json")
}

/// A kitchen or goal list with ` c{k}` after each label, ingredient and container.
fn suffixed_records(file: &Path, k: usize) -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(file).expect("records");
    let mut records: Vec<serde_json::Value> = serde_json::from_str(&text).expect("JSON list");
    let suffix = |v: &mut serde_json::Value| {
        if let Some(s) = v.as_str() {
            *v = serde_json::Value::String(format!("{s} c{k}"));
        }
    };
    for record in &mut records {
        suffix(&mut record["label"]);
        suffix(&mut record["container"]);
        if let Some(items) = record["ingredients"].as_array_mut() {
            items.iter_mut().for_each(suffix);
        }
    }
    records
}

/// Cuts a network into files of `per_file` units under `dir`, at most `max_files` files.
fn cut(text: &str, dir: &Path, per_file: usize, max_files: usize) {
    std::fs::create_dir_all(dir).expect("folder");
    let mut file = String::new();
    let mut units = 0;
    let mut count = 0;
    for unit in text.split_inclusive("//\n") {
        file.push_str(unit);
        units += 1;
        if units == per_file {
            std::fs::write(dir.join(format!("{count:05}.txt")), &file).expect("write");
            (file, units, count) = (String::new(), 0, count + 1);
            if count == max_files {
                return;
            }
        }
    }
    if !file.is_empty() {
        std::fs::write(dir.join(format!("{count:05}.txt")), &file).expect("write");
    }
}

/// The floor: read the file, split it into units at `//` lines, hash every line of every unit
/// and keep the distinct ones. Any command that reads the file as FOON does at least this.
fn floor(file: &Path) {
    let text = std::fs::read(file).expect("read");
    let text = std::str::from_utf8(&text).expect("UTF-8");
    let mut lines: rustc_hash::FxHashSet<&str> = rustc_hash::FxHashSet::default();
    let mut units = 0usize;
    for unit in text.split_inclusive("//\n") {
        units += 1;
        lines.extend(unit.lines());
    }
    println!("{units} units, {} distinct lines", lines.len());
}
