//! The binary against hostile targets and input: symlinks, devices, FIFOs, hard links,
//! read-only files, umask, signals during a write, closed pipes and full disks, JSON that tries
//! to inject FOON lines, and very long lines.

mod common;

use std::fs;
use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn foon() -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_foon"));
    cmd.current_dir(common::repo_root())
        .args(["--color", "never"]);
    cmd
}

fn run(cmd: &mut Command) -> (i32, String, String) {
    let Output {
        status,
        stdout,
        stderr,
    } = cmd.output().expect("foon runs");
    (
        status.code().expect("foon exits with a code, not a signal"),
        String::from_utf8_lossy(&stdout).into_owned(),
        String::from_utf8_lossy(&stderr).into_owned(),
    )
}

fn subgraphs() -> PathBuf {
    common::repo_path("subgraphs")
}

fn merged_bundled() -> String {
    let (code, out, err) = run(foon().arg("merge").arg(subgraphs()));
    assert_eq!(code, 0, "{err}");
    out
}

fn is_root() -> bool {
    fs::metadata("/proc/self").is_ok_and(|m| m.uid() == 0)
}

fn temporaries_in(dir: &Path) -> Vec<String> {
    fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".foon-tmp-"))
        .collect()
}

// ---- Writing files ----

#[test]
fn output_onto_a_symlink_replaces_its_target_and_keeps_the_link() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.txt");
    let link = dir.path().join("link.txt");
    fs::write(&target, "old\n").unwrap();
    std::os::unix::fs::symlink("target.txt", &link).unwrap();
    let (code, _, err) = run(foon().arg("merge").arg(subgraphs()).arg("-o").arg(&link));
    assert_eq!(code, 0, "{err}");
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(fs::read_to_string(&target).unwrap(), merged_bundled());
    assert!(temporaries_in(dir.path()).is_empty());
}

#[test]
fn fmt_write_on_a_symlink_rewrites_its_target() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("real.txt");
    let link = dir.path().join("link.txt");
    fs::copy(
        common::repo_path("tests/fixtures/cli/not_canonical.txt"),
        &target,
    )
    .unwrap();
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let (code, _, err) = run(foon().args(["fmt", "--write"]).arg(&link));
    assert_eq!(code, 0, "{err}");
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let (code, _, err) = run(foon().args(["fmt", "--check"]).arg(&target));
    assert_eq!(code, 0, "the target was rewritten: {err}");
}

#[test]
fn output_onto_a_fifo_writes_into_it() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe");
    let status = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(status.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
    };
    let (code, _, err) = run(foon().arg("merge").arg(subgraphs()).arg("-o").arg(&fifo));
    assert_eq!(code, 0, "{err}");
    assert_eq!(reader.join().unwrap(), merged_bundled());
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn output_onto_a_character_device_writes_into_it() {
    if !is_root() {
        eprintln!("output_onto_a_character_device_writes_into_it: not root, no mknod; skipped");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let null = dir.path().join("null");
    // 1:3 is /dev/null's device number on Linux.
    let status = Command::new("mknod")
        .arg(&null)
        .args(["c", "1", "3"])
        .status();
    if !status.is_ok_and(|s| s.success()) {
        eprintln!("output_onto_a_character_device_writes_into_it: mknod refused; skipped");
        return;
    }
    let (code, _, err) = run(foon().arg("merge").arg(subgraphs()).arg("-o").arg(&null));
    assert_eq!(code, 0, "{err}");
    assert!(fs::metadata(&null).unwrap().file_type().is_char_device());
    assert!(temporaries_in(dir.path()).is_empty());
}

#[test]
fn new_files_follow_the_umask() {
    let dir = tempfile::tempdir().unwrap();
    for (umask, mode) in [("022", 0o644), ("027", 0o640), ("000", 0o666)] {
        let out = dir.path().join(format!("net-{umask}.txt"));
        let status = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "umask {umask} && exec \"$0\" merge \"$1\" -o \"$2\" 2>/dev/null"
            ))
            .arg(env!("CARGO_BIN_EXE_foon"))
            .arg(subgraphs())
            .arg(&out)
            .status()
            .unwrap();
        assert!(status.success());
        let got = fs::metadata(&out).unwrap().permissions().mode() & 0o777;
        assert_eq!(got, mode, "umask {umask}: mode {got:o}");
    }
}

#[test]
fn an_existing_file_keeps_its_mode_and_group() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("net.txt");
    fs::write(&out, "old\n").unwrap();
    fs::set_permissions(&out, fs::Permissions::from_mode(0o640)).unwrap();
    // Root can give the file any group; others can only check the mode.
    let group = if is_root() { Some(1) } else { None };
    if let Some(gid) = group {
        std::os::unix::fs::chown(&out, None, Some(gid)).unwrap();
    }
    let (code, _, err) = run(foon().arg("merge").arg(subgraphs()).arg("-o").arg(&out));
    assert_eq!(code, 0, "{err}");
    let metadata = fs::metadata(&out).unwrap();
    assert_eq!(metadata.permissions().mode() & 0o7777, 0o640);
    if let Some(gid) = group {
        assert_eq!(metadata.gid(), gid);
    }
    assert_eq!(fs::read_to_string(&out).unwrap(), merged_bundled());
}

#[test]
fn a_read_only_target_is_refused_unless_forced() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("net.txt");
    fs::write(&out, "old\n").unwrap();
    fs::set_permissions(&out, fs::Permissions::from_mode(0o444)).unwrap();
    let (code, _, err) = run(foon().arg("merge").arg(subgraphs()).arg("-o").arg(&out));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("read-only") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(fs::read_to_string(&out).unwrap(), "old\n");
    let input = common::repo_path("tests/fixtures/cli/canonical.txt");
    let (code, _, err) = run(foon()
        .args(["convert", "--to", "json"])
        .arg(&input)
        .arg("-o")
        .arg(&out));
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = run(foon()
        .arg("merge")
        .arg(subgraphs())
        .arg("-o")
        .arg(&out)
        .arg("--force"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(fs::read_to_string(&out).unwrap(), merged_bundled());
    assert_eq!(
        fs::metadata(&out).unwrap().permissions().mode() & 0o777,
        0o444
    );
}

#[test]
fn hard_links_are_refused_or_kept() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.txt");
    let b = dir.path().join("b.txt");
    fs::write(&a, "old\n").unwrap();
    fs::hard_link(&a, &b).unwrap();
    let (code, _, err) = run(foon().arg("merge").arg(subgraphs()).arg("-o").arg(&a));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("hard links"), "{err}");
    assert_eq!(fs::read_to_string(&b).unwrap(), "old\n");
    let (code, _, err) = run(foon()
        .arg("merge")
        .arg(subgraphs())
        .arg("-o")
        .arg(&a)
        .arg("--force"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(fs::read_to_string(&b).unwrap(), merged_bundled());
    assert_eq!(
        fs::metadata(&a).unwrap().ino(),
        fs::metadata(&b).unwrap().ino()
    );
}

#[test]
fn merge_never_reads_its_own_output_back() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in");
    fs::create_dir(&input).unwrap();
    fs::copy(
        subgraphs().join("01-scrambled_eggs.txt"),
        input.join("a.txt"),
    )
    .unwrap();
    fs::copy(subgraphs().join("02-pancakes.txt"), input.join("b.txt")).unwrap();
    let out = input.join("network.txt");
    let merge = || run(foon().arg("merge").arg(&input).arg("-o").arg(&out));
    let (code, _, err) = merge();
    assert_eq!(code, 0, "{err}");
    // A source deleted since: its units must not live on through the earlier output.
    fs::remove_file(input.join("b.txt")).unwrap();
    let (code, _, err) = merge();
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("is the output, so it is not read"), "{err}");
    let (_, alone, _) = run(foon().arg("merge").arg(input.join("a.txt")));
    assert_eq!(fs::read_to_string(&out).unwrap(), alone);
}

#[test]
fn merge_refuses_to_replace_a_named_input() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.txt");
    fs::copy(subgraphs().join("01-scrambled_eggs.txt"), &a).unwrap();
    let before = fs::read_to_string(&a).unwrap();
    let b = subgraphs().join("02-pancakes.txt");
    let (code, _, err) = run(foon().arg("merge").arg(&a).arg(&b).arg("-o").arg(&a));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("also an input") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(fs::read_to_string(&a).unwrap(), before);
    let (code, _, err) = run(foon()
        .arg("merge")
        .arg(&a)
        .arg(&b)
        .arg("-o")
        .arg(&a)
        .arg("--force"));
    assert_eq!(code, 0, "{err}");
    assert_ne!(fs::read_to_string(&a).unwrap(), before);
}

#[test]
fn merge_without_a_subgraph_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("net.txt");
    fs::write(&out, "precious\n").unwrap();
    let only = dir.path().join("only");
    fs::create_dir(&only).unwrap();
    fs::copy(subgraphs().join("kitchen.json"), only.join("kitchen.json")).unwrap();
    for input in [subgraphs().join("kitchen.json"), only.clone()] {
        let (code, _, err) = run(foon().arg("merge").arg(&input).arg("-o").arg(&out));
        assert_eq!(code, 2, "{}: {err}", input.display());
        assert!(err.contains("no subgraph"), "{err}");
        assert_eq!(fs::read_to_string(&out).unwrap(), "precious\n");
    }
}

/// A network of `units` distinct units, large enough that writing it takes a while.
fn large_network(dir: &Path, units: usize) -> PathBuf {
    use std::fmt::Write;
    let path = dir.join("large.txt");
    let mut text = String::from("//\n");
    for i in 0..units {
        let _ = write!(
            text,
            "O\tpiece {i}\t1\nS\twhole\nM\tcut\nO\tpiece {i}\t1\nS\tchopped\n//\n"
        );
    }
    fs::write(&path, text).unwrap();
    path
}

#[test]
fn signals_during_a_write_leave_the_old_output_and_no_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let input = large_network(dir.path(), 40_000);
    let out_dir = dir.path().join("out");
    fs::create_dir(&out_dir).unwrap();
    let out = out_dir.join("net.txt");
    // BUS: what a mapped input truncated under the run raises (a test of its own below).
    for name in ["TERM", "INT", "HUP", "BUS"] {
        fs::write(&out, "old\n").unwrap();
        let mut child = foon()
            .arg("merge")
            .arg(&input)
            .arg("-o")
            .arg(&out)
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        // Wait for a temporary file (any name: the test must fail on a writer that names them
        // otherwise) to appear, then signal.
        let others = || -> Vec<String> {
            fs::read_dir(&out_dir)
                .unwrap()
                .filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n != "net.txt")
                .collect()
        };
        let started = std::time::Instant::now();
        let mut seen = false;
        while started.elapsed() < std::time::Duration::from_secs(60) {
            if !others().is_empty() {
                seen = true;
                break;
            }
            if child.try_wait().unwrap().is_some() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_micros(200));
        }
        if !seen {
            let _ = child.wait();
            eprintln!("SIG{name}: the write ended before it could be interrupted; not checked");
            continue;
        }
        let status = Command::new("kill")
            .arg(format!("-{name}"))
            .arg(child.id().to_string())
            .status()
            .unwrap();
        assert!(status.success());
        let status = child.wait().unwrap();
        if status.success() {
            eprintln!("SIG{name}: arrived after the rename; not checked");
            continue;
        }
        // Either the old text or the whole new one (the signal came after the rename): never
        // a part of it.
        let now = fs::read_to_string(&out).unwrap();
        assert!(
            now == "old\n" || now.ends_with("O\tpiece 39999\t1\nS\tchopped\n//\n"),
            "SIG{name}: {} bytes of a partial output",
            now.len()
        );
        assert!(others().is_empty(), "SIG{name} left {:?}", others());
        if name == "BUS" {
            assert_eq!(
                status.code(),
                Some(2),
                "SIGBUS ends the run as a read error"
            );
        }
    }
}

/// A large input is mapped; truncating it while it is read is a read error (exit 2 and a
/// message, the old output kept, no temporary file), not a bare "Bus error".
#[test]
fn a_mapped_input_truncated_while_read_is_a_read_error() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("big.txt");
    let unit = "O\tpiece\t1\nS\twhole\nM\tcut\nO\tpiece\t1\nS\tchopped\n//\n";
    let mut text = String::from("//\n");
    let mut i = 0;
    while text.len() < 96 << 20 {
        text += &unit.replace("piece", &format!("piece {i}"));
        i += 1;
    }
    let out = dir.path().join("net.txt");
    for delay_ms in [150, 400, 1000] {
        fs::write(&input, &text).unwrap();
        fs::write(&out, "old\n").unwrap();
        let child = foon()
            .arg("merge")
            .arg(&input)
            .arg("-o")
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(delay_ms));
        fs::OpenOptions::new()
            .write(true)
            .open(&input)
            .unwrap()
            .set_len(1000)
            .unwrap();
        let result = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&result.stderr);
        if result.status.success() {
            eprintln!("after {delay_ms} ms: the merge had read its input; not checked");
            continue;
        }
        assert_eq!(
            result.status.code(),
            Some(2),
            "after {delay_ms} ms: {stderr}"
        );
        assert!(stderr.contains("truncated while foon read it"), "{stderr}");
        assert_eq!(fs::read_to_string(&out).unwrap(), "old\n");
        assert!(temporaries_in(dir.path()).is_empty());
        return;
    }
    eprintln!("every merge read its input before it was truncated; not checked");
}

#[test]
fn temporary_files_have_a_recognisable_name() {
    // A write that fails half way (the folder is full of nothing but we make the output a
    // folder's child that vanishes) is hard to arrange; the name is checked on the library.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("net.txt");
    let seen = std::sync::Mutex::new(Vec::new());
    foon::output::atomic::write_atomically_with(&target, Default::default(), |out| {
        seen.lock().unwrap().extend(temporaries_in(dir.path()));
        out.write_all(b"x")
    })
    .unwrap();
    let seen = seen.into_inner().unwrap();
    assert_eq!(seen.len(), 1);
    assert!(seen[0].starts_with(".net.txt.foon-tmp-"), "{seen:?}");
}

#[test]
fn plan_output_names_are_bounded_and_every_goal_is_planned() {
    let dir = tempfile::tempdir().unwrap();
    // Two goals whose labels pass the 255-byte file-name limit and share their first 300 bytes.
    let long = |end: &str| format!("{}{end}", "cracked egg ".repeat(25));
    let (a, b) = (long("a"), long("b"));
    let network = dir.path().join("net.txt");
    fs::write(
        &network,
        format!(
            "//\nO\tegg\t1\nS\twhole\nM\tcrack\nO\t{a}\t1\nS\tcracked\n//\n\
             O\tegg\t1\nS\twhole\nM\tcrack\nO\t{b}\t1\nS\tcracked\n//\n"
        ),
    )
    .unwrap();
    let kitchen = dir.path().join("kitchen.json");
    fs::write(&kitchen, r#"[{"label": "egg", "states": ["whole"]}]"#).unwrap();
    let goals = dir.path().join("goals.json");
    fs::write(
        &goals,
        serde_json::json!([{"label": a}, {"label": b}, {"label": "egg"}]).to_string(),
    )
    .unwrap();
    let out = dir.path().join("plans");
    let (code, _, err) = run(foon()
        .arg("plan")
        .arg("--network")
        .arg(&network)
        .arg("--kitchen")
        .arg(&kitchen)
        .arg("--goals")
        .arg(&goals)
        .arg("-o")
        .arg(&out));
    assert!(code <= 1, "{code}: {err}");
    let mut names: Vec<String> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names.len(), 2, "both long goals planned: {names:?}\n{err}");
    assert_ne!(names[0], names[1]);
    for name in &names {
        assert!(name.len() <= 120, "{name}");
        assert!(name.starts_with("cracked_egg_cracked_egg_"), "{name}");
    }
}

#[test]
fn an_empty_goal_is_a_usage_error() {
    let (code, _, err) = run(foon().args(["plan", "--goal", ""]));
    assert_eq!(code, 2, "{err}");
}

// ---- Writing to stdout ----

/// Every command that prints to stdout, with arguments that make it print.
fn printing_commands() -> Vec<Vec<String>> {
    let s = |v: &[&str]| v.iter().map(|a| a.to_string()).collect::<Vec<_>>();
    vec![
        s(&["lint", "subgraphs", "tests/fixtures/cli/syntax_error.txt"]),
        s(&["lint", "--format", "json", "subgraphs"]),
        s(&["lint", "--format", "concise", "subgraphs"]),
        s(&[
            "lint",
            "--format",
            "github",
            "tests/fixtures/cli/syntax_error.txt",
        ]),
        s(&["lint", "--format", "sarif", "subgraphs"]),
        s(&[
            "lint",
            "--statistics",
            "tests/fixtures/cli/syntax_error.txt",
        ]),
        s(&["fmt", "subgraphs/01-scrambled_eggs.txt"]),
        s(&["fmt", "--check", "tests/fixtures/cli/not_canonical.txt"]),
        s(&["explain"]),
        s(&["explain", "F101"]),
        s(&["merge", "subgraphs"]),
        s(&["merge", "--format", "json", "subgraphs"]),
        s(&["motions", "subgraphs/motions.tsv", "subgraphs"]),
        s(&["plan", "--goal", "scrambled eggs"]),
        s(&["plan", "--goal", "scrambled eggs", "--algorithm", "all"]),
        s(&["convert", "--to", "json", "subgraphs/01-scrambled_eggs.txt"]),
    ]
}

#[test]
fn a_closed_pipe_ends_every_command_quietly() {
    for args in printing_commands() {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader); // nothing will ever read: the first write fails with EPIPE
        let (code, _, err) = run(foon().args(&args).stdout(writer));
        assert_eq!(code, 0, "foon {}: {err}", args.join(" "));
        assert!(!err.contains("panicked"), "foon {}: {err}", args.join(" "));
        assert!(
            !err.contains("cannot write"),
            "foon {}: {err}",
            args.join(" ")
        );
    }
}

#[test]
fn a_full_disk_on_stdout_is_exit_2_for_every_command() {
    if !Path::new("/dev/full").exists() {
        eprintln!("a_full_disk_on_stdout_is_exit_2_for_every_command: no /dev/full; skipped");
        return;
    }
    for args in printing_commands() {
        let full = fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let (code, _, err) = run(foon().args(&args).stdout(full));
        assert_eq!(code, 2, "foon {}: {err}", args.join(" "));
        assert!(
            err.contains("cannot write to stdout"),
            "foon {}: {err}",
            args.join(" ")
        );
        assert!(!err.contains("panicked"), "foon {}: {err}", args.join(" "));
    }
}

// ---- JSON that FOON text cannot hold ----

fn subgraph_json(units: serde_json::Value) -> String {
    serde_json::json!({"format": "foon-subgraph", "version": 1, "units": units}).to_string()
}

fn unit_json(input: serde_json::Value, motion: &str) -> serde_json::Value {
    serde_json::json!({
        "inputs": [input],
        "motion": {"label": motion},
        "outputs": [{"label": "egg", "moves": true, "states": [{"name": "cracked"}]}],
    })
}

/// Each case: a JSON unit that text would read back as something else.
fn injection_cases() -> Vec<(&'static str, String)> {
    vec![
        (
            "newline and TAB injecting a motion line",
            subgraph_json(serde_json::json!([unit_json(
                serde_json::json!({"label": "egg\nM\tfake", "moves": true}),
                "crack"
            )])),
        ),
        (
            "a comma inside an ingredient",
            subgraph_json(serde_json::json!([unit_json(
                serde_json::json!({"label": "bowl", "moves": false,
                    "states": [{"name": "contains", "ingredients": ["x,y"]}]}),
                "stir"
            )])),
        ),
        (
            "a star ending a motion that is not composite",
            subgraph_json(serde_json::json!([unit_json(
                serde_json::json!({"label": "egg", "moves": true}),
                "stir*"
            )])),
        ),
        (
            "a category without moves",
            subgraph_json(serde_json::json!([unit_json(
                serde_json::json!({"label": "egg", "category": 3}),
                "crack"
            )])),
        ),
        (
            "a bracket in a state",
            subgraph_json(serde_json::json!([unit_json(
                serde_json::json!({"label": "egg", "moves": true,
                    "states": [{"name": "in", "object": "bowl]"}]}),
                "crack"
            )])),
        ),
        (
            "a state name that text reads as a name and a related object",
            subgraph_json(serde_json::json!([unit_json(
                serde_json::json!({"label": "egg", "moves": true,
                    "states": [{"name": "under [pan]"}]}),
                "crack"
            )])),
        ),
        (
            "an escape sequence in a public list label",
            serde_json::json!([{"input_nodes": [{"label": "egg\u{1b}]0;owned\u{7}"}],
                "motion_node": "crack", "output_nodes": [{"label": "egg"}]}])
            .to_string(),
        ),
    ]
}

#[test]
fn json_values_text_cannot_hold_are_lint_errors_and_never_converted() {
    let dir = tempfile::tempdir().unwrap();
    for (what, json) in injection_cases() {
        let path = dir.path().join("case.json");
        fs::write(&path, &json).unwrap();
        let (code, out, err) = run(foon().arg("lint").arg(&path));
        assert_eq!(code, 1, "{what}: lint\n{out}{err}");
        assert!(out.contains("F804"), "{what}: {out}");
        // The report itself shows the value escaped, never the raw control characters.
        assert!(!out.contains('\u{1b}'), "{what}: raw ESC in the output");
        let (code, out, err) = run(foon().args(["convert", "--to", "txt"]).arg(&path));
        assert_eq!(code, 1, "{what}: convert wrote\n{out}{err}");
        assert!(out.is_empty(), "{what}: {out}");
        let target = dir.path().join("net.txt");
        fs::write(&target, "old\n").unwrap();
        let (code, _, err) = run(foon().arg("merge").arg(&path).arg("-o").arg(&target));
        assert_eq!(code, 1, "{what}: merge\n{err}");
        assert_eq!(fs::read_to_string(&target).unwrap(), "old\n", "{what}");
    }
}

#[test]
fn provenance_escapes_file_names() {
    let dir = tempfile::tempdir().unwrap();
    let name = dir.path().join("evil\nM\tinjected\n.txt");
    fs::copy(subgraphs().join("01-scrambled_eggs.txt"), &name).unwrap();
    let (code, out, err) = run(foon().args(["merge", "--provenance"]).arg(&name));
    assert_eq!(code, 0, "{err}");
    assert!(!out.lines().any(|l| l == "M\tinjected"), "{out}");
    let back = dir.path().join("back.txt");
    fs::write(&back, &out).unwrap();
    let (code, again, err) = run(foon().arg("merge").arg(&back));
    assert_eq!(code, 0, "{err}");
    let (_, plain, _) = run(foon().arg("merge").arg(&name));
    assert_eq!(again, plain, "the provenance comments add no unit");
}

#[test]
fn json_with_a_bom_or_bad_bytes_is_read_as_text_is() {
    let dir = tempfile::tempdir().unwrap();
    let bom = dir.path().join("bom.json");
    let kitchen = fs::read(subgraphs().join("kitchen.json")).unwrap();
    fs::write(&bom, [&b"\xef\xbb\xbf"[..], &kitchen].concat()).unwrap();
    let (code, out, err) = run(foon().arg("lint").arg(&bom));
    assert_eq!(code, 0, "{out}{err}");
    let bad = dir.path().join("bad.json");
    fs::write(
        &bad,
        b"[{\"input_nodes\": [{\"label\": \"eg\xffg\"}], \"motion_node\": \"crack\", \"output_nodes\": [{\"label\": \"egg\"}]}]",
    )
    .unwrap();
    let (code, out, _) = run(foon().arg("lint").arg(&bad));
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("F108") && out.contains("invalid UTF-8"),
        "{out}"
    );
}

// ---- Hostile and huge input ----

#[test]
fn output_stays_bounded_on_a_megabyte_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("long.txt");
    let line = format!(
        "O\t{}\u{7}{}\tq\n",
        "x".repeat(500_000),
        "y".repeat(500_000)
    );
    fs::write(&path, line + "M\tcrack\nO\tegg\t1\nS\tcracked\n//\n").unwrap();
    let started = std::time::Instant::now();
    let (code, out, err) = run(foon().arg("lint").arg(&path));
    assert_eq!(code, 1, "{err}");
    assert!(out.len() < 4_000, "{} bytes of output", out.len());
    assert!(out.contains('…'), "{out}");
    assert!(out.contains("long.txt:1:500003"), "real columns: {out}");
    let (code, json, _) = run(foon().args(["lint", "--format", "json"]).arg(&path));
    assert_eq!(code, 1);
    assert!(json.len() < 4_000, "{} bytes of JSON", json.len());
    assert!(started.elapsed() < std::time::Duration::from_secs(20));
}

#[test]
fn thousands_of_findings_of_one_rule_are_summed_up() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("braces.txt");
    let text = format!(
        "O\tegg\t1\nS\tin\t{}\nM\tcrack\nO\tegg\t1\nS\tcracked\n//\n",
        "{".repeat(10_000)
    );
    fs::write(&path, text).unwrap();
    let (code, out, _) = run(foon().arg("lint").arg(&path));
    assert_eq!(code, 1);
    assert!(out.len() < 100_000, "{} bytes of output", out.len());
    assert!(
        out.contains("more in") && out.contains("not shown"),
        "{out}"
    );
    assert!(
        out.contains("10000 errors"),
        "the summary still counts them all"
    );
}

#[test]
fn control_characters_never_reach_the_terminal() {
    let dir = tempfile::tempdir().unwrap();
    // An OSC sequence that would set the terminal's title, in a label and in the file name.
    let path = dir.path().join("title\u{1b}]0;x\u{7}.txt");
    fs::write(
        &path,
        "O\tegg\u{1b}]0;owned\u{7}\t1\nM\tcrack\u{1b}[2J\nO\tegg\t1\nS\tcracked\n//\n\u{202e}x\n",
    )
    .unwrap();
    for format in ["human", "json", "concise", "github", "sarif"] {
        let (code, out, err) = run(foon().args(["lint", "--format", format]).arg(&path));
        assert_eq!(code, 1, "{err}");
        assert!(!out.contains('\u{1b}'), "{format}: ESC in the output");
        assert!(!out.contains('\u{7}'), "{format}: BEL in the output");
        // JSON carries text for programs: serde_json escapes control characters, not bidi marks.
        if !matches!(format, "json" | "sarif") {
            assert!(!out.contains('\u{202e}'), "a bidi override in the output");
        }
    }
}

#[test]
fn control_characters_in_file_names_are_escaped_in_messages() {
    let dir = tempfile::tempdir().unwrap();
    let evil = "k\u{1b}]0;owned\u{7}";
    let missing = dir.path().join(format!("{evil}.txt"));
    let (code, _, err) = run(foon().arg("lint").arg(&missing));
    assert_eq!(code, 2, "{err}");
    assert!(
        !err.contains('\u{1b}') && err.contains('\u{241b}'),
        "{err:?}"
    );
    let folder = dir.path().join("in");
    fs::create_dir(&folder).unwrap();
    fs::copy(
        subgraphs().join("01-scrambled_eggs.txt"),
        folder.join("a.txt"),
    )
    .unwrap();
    fs::copy(
        subgraphs().join("kitchen.json"),
        folder.join(format!("{evil}.json")),
    )
    .unwrap();
    let (code, _, err) = run(foon().arg("merge").arg(&folder));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("skipped:"), "{err}");
    assert!(!err.contains('\u{1b}'), "{err:?}");
}

#[test]
fn empty_and_blank_files_are_f110() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [("empty.txt", ""), ("blank.txt", "  \n\t\n\n")] {
        let path = dir.path().join(name);
        fs::write(&path, text).unwrap();
        let (code, out, _) = run(foon().arg("lint").arg(&path));
        assert_eq!(code, 1, "{name}: {out}");
        assert!(out.contains("F110"), "{name}: {out}");
    }
}

#[test]
fn a_rate_of_minus_zero_is_zero() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rate.txt");
    fs::write(
        &path,
        "//\nO\tegg\t1\nS\twhole\nM\tcrack\t<0:01,0:02>\tRobot\t-0\nO\tegg\t1\nS\tcracked\n//\n",
    )
    .unwrap();
    let (code, out, err) = run(foon().arg("merge").arg(&path));
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\tRobot\t0\n"), "{out}");
    let (code, out, err) = run(foon().args(["merge", "--format", "json"]).arg(&path));
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("-0"), "{out}");
}

#[test]
fn inputs_past_the_size_limit_are_refused_before_reading() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.txt");
    // Sparse: 5 GiB long, no disk used. Read whole it would take seconds and gigabytes.
    fs::File::create(&big).unwrap().set_len(5 << 30).unwrap();
    let started = std::time::Instant::now();
    let (code, _, err) = run(foon().arg("lint").arg(&big));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("larger than") && err.contains("32-bit"),
        "{err}"
    );
    assert!(started.elapsed() < std::time::Duration::from_secs(5));
    // A stream has no length: reading stops at the limit (a small one here).
    let zero = Path::new("/dev/zero");
    if zero.exists() {
        let e = foon::workspace::read_source_limited(zero, 1 << 20, foon::workspace::Reading::Copy)
            .unwrap_err();
        assert!(e.to_string().contains("larger than 1048576 bytes"), "{e}");
    }
}

#[test]
fn symlinks_inside_walked_folders_are_followed_and_loops_named() {
    let dir = tempfile::tempdir().unwrap();
    let walked = dir.path().join("walked");
    fs::create_dir(&walked).unwrap();
    fs::copy(
        subgraphs().join("01-scrambled_eggs.txt"),
        walked.join("a.txt"),
    )
    .unwrap();
    let elsewhere = dir.path().join("elsewhere");
    fs::create_dir(&elsewhere).unwrap();
    fs::copy(
        common::repo_path("tests/fixtures/cli/syntax_error.txt"),
        elsewhere.join("bad.txt"),
    )
    .unwrap();
    std::os::unix::fs::symlink(elsewhere.join("bad.txt"), walked.join("linked.txt")).unwrap();
    std::os::unix::fs::symlink(&elsewhere, walked.join("linked-folder")).unwrap();
    let (code, out, err) = run(foon().arg("lint").arg(&walked));
    assert_eq!(code, 1, "the linked file's errors are found: {out}{err}");
    assert!(out.contains("3 files checked"), "{out}");
    std::os::unix::fs::symlink(&walked, walked.join("loop")).unwrap();
    let (code, _, err) = run(foon().arg("lint").arg(&walked));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("symlink loop") && err.contains("loop"),
        "{err}"
    );
}

#[test]
fn an_unreadable_subfolder_says_permission_denied_once() {
    // Root reads any folder: as root the command runs as `nobody` through setpriv.
    let mut cmd = if is_root() {
        if !Path::new("/usr/bin/setpriv").exists() {
            eprintln!(
                "an_unreadable_subfolder_says_permission_denied_once: root without setpriv; skipped"
            );
            return;
        }
        let mut cmd = Command::new("/usr/bin/setpriv");
        cmd.args(["--reuid=65534", "--regid=65534", "--clear-groups"])
            .arg(env!("CARGO_BIN_EXE_foon"));
        cmd
    } else {
        Command::new(env!("CARGO_BIN_EXE_foon"))
    };
    let dir = tempfile::tempdir().unwrap();
    fs::set_permissions(dir.path(), fs::Permissions::from_mode(0o755)).unwrap();
    fs::copy(
        subgraphs().join("01-scrambled_eggs.txt"),
        dir.path().join("a.txt"),
    )
    .unwrap();
    let locked = dir.path().join("locked");
    fs::create_dir(&locked).unwrap();
    fs::set_permissions(&locked, fs::Permissions::from_mode(0o000)).unwrap();
    let (code, _, err) = run(cmd.arg("lint").arg(dir.path()));
    fs::set_permissions(&locked, fs::Permissions::from_mode(0o755)).unwrap();
    if is_root() && err.contains("setpriv") {
        eprintln!(
            "an_unreadable_subfolder_says_permission_denied_once: setpriv refused ({err}); skipped"
        );
        return;
    }
    assert_eq!(code, 2, "{err}");
    assert_eq!(
        err.to_lowercase().matches("permission denied").count(),
        1,
        "{err}"
    );
    assert!(err.contains("locked"), "{err}");
    assert!(
        !err.contains("IO error for operation"),
        "walkdir's wrapper: {err}"
    );
}

#[test]
fn exit_codes_and_messages_as_documented() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty");
    fs::create_dir(&empty).unwrap();
    for command in ["lint", "fmt", "merge"] {
        let mut cmd = foon();
        cmd.arg(command);
        if command == "fmt" {
            cmd.arg("--check");
        }
        let (code, _, err) = run(cmd.arg(&empty));
        assert_eq!(code, 2, "{command} on an empty folder: {err}");
    }
    let (code, _, err) = run(foon().args(["fmt", "subgraphs/kitchen.json"]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is JSON"), "{err}");
    let (code, _, err) = run(foon().args(["fmt", "subgraphs/motions.tsv"]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("success-rate file"), "{err}");
    // A kitchen that cannot be used: the same code whether it is missing or broken.
    let broken = dir.path().join("kitchen.json");
    fs::write(&broken, "{").unwrap();
    for kitchen in [broken.clone(), dir.path().join("missing.json")] {
        let (code, _, err) = run(foon()
            .args(["plan", "--network", "subgraphs", "--kitchen"])
            .arg(&kitchen)
            .args(["--goal", "egg"]));
        assert_eq!(code, 2, "{}: {err}", kitchen.display());
    }
    // JSON errors in the user's terms, not serde's type names.
    let times = dir.path().join("times.json");
    fs::write(
        &times,
        r#"{"format": "foon-subgraph", "version": 1, "units": [{"inputs": [], "motion": {"label": "x", "times": 5}, "outputs": []}]}"#,
    )
    .unwrap();
    let (code, out, _) = run(foon().arg("lint").arg(&times));
    assert_eq!(code, 1);
    assert!(out.contains("`times` must be"), "{out}");
    assert!(
        !out.contains("untagged") && !out.contains("TimesRecord"),
        "{out}"
    );
}

/// Found by the `convert` fuzz target: text accepts an object label with a comma and a brace,
/// and a state name with brackets but no TAB, so their JSON must convert back to that text.
#[test]
fn what_text_accepts_survives_a_json_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let text = dir.path().join("a.txt");
    fs::write(
        &text,
        "//\nO\tchip,peanut butter}\t1\nS\twhole\nS\tin\u{fffd}[tray]\nM\tscoop\nO\tchip,peanut butter}\t1\nS\tscooped\n//\n",
    )
    .unwrap();
    let json = dir.path().join("a.json");
    let (code, _, err) = run(foon()
        .args(["convert", "--to", "json"])
        .arg(&text)
        .arg("-o")
        .arg(&json));
    assert_eq!(code, 0, "{err}");
    let (code, back, err) = run(foon().args(["convert", "--to", "txt"]).arg(&json));
    assert_eq!(code, 0, "{err}");
    let (_, direct, _) = run(foon().args(["convert", "--to", "txt"]).arg(&text));
    assert_eq!(back, direct);
}
