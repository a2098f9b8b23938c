//! A file of at least `workspace::MAP_BYTES` is mapped, not copied, by `lint`, `merge` and
//! `plan`, and a large one's pages are handed back part by part (`foon::source::SourceText`). What they
//! print must be what the copied text gives: checked against the same bytes read from stdin
//! (never mapped) and against the library on a copied source.

use assert_cmd::Command;
use foon::workspace::{MAP_BYTES, Reading};
use std::path::Path;

/// A network of 34 parts, with findings all through it (so the
/// reports read back released pages) and an error near the end (so merge refuses it).
fn large_network() -> String {
    let mut text = String::new();
    let mut seed = 0;
    while text.len() < 34 << 20 {
        text += &foon::synthetic::generate(20_000, seed);
        // A unit without outputs (F205), and an object inside itself (F411), per piece.
        text += "O\tbowl\t0\nS\tcontains\t{bowl,egg}\nM\tmix\t<0:01,0:02>\n//\n";
        text += "O\tegg\t1\nM\tcrack\t<0:03,0:04>\n//\n";
        seed += 1;
    }
    text
}

fn foon() -> Command {
    Command::cargo_bin("foon").expect("the foon binary")
}

fn lint(args: &[&str], path: &Path) -> (Vec<u8>, Vec<u8>, Option<i32>) {
    let out = foon().args(args).arg(path).output().expect("runs");
    (out.stdout, out.stderr, out.status.code())
}

fn lint_stdin(args: &[&str], path: &Path) -> (Vec<u8>, Vec<u8>, Option<i32>) {
    let out = foon()
        .args(args)
        .arg("--stdin-filename")
        .arg(path)
        .arg("-")
        .write_stdin(std::fs::read(path).expect("readable"))
        .output()
        .expect("runs");
    (out.stdout, out.stderr, out.status.code())
}

#[test]
fn a_mapped_file_reads_and_reports_as_its_copy() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let path = dir.path().join("network.txt");
    let text = large_network();
    std::fs::write(&path, &text).expect("written");

    let mapped = foon::workspace::read_source_as(&path, Reading::Map).expect("read");
    assert!(text.len() as u64 >= MAP_BYTES);
    assert!(mapped.text.is_mapped(), "a file this large is mapped");
    assert_eq!(mapped.text, text);
    let copied = foon::workspace::read_source(&path).expect("read");
    assert!(!copied.text.is_mapped(), "read_source copies");

    for format in ["human", "json", "sarif", "concise", "github"] {
        let args = ["lint", "--color", "never", "--format", format];
        let from_file = lint(&args, &path);
        assert_eq!(from_file.2, Some(1), "{format}: findings");
        assert!(from_file.0.len() > 1000, "{format}: a report");
        assert_eq!(from_file, lint_stdin(&args, &path), "{format}");
    }
    let statistics = ["lint", "--statistics"];
    assert_eq!(lint(&statistics, &path), lint_stdin(&statistics, &path));
}

#[test]
fn a_mapped_file_merges_as_its_copy() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let path = dir.path().join("network.txt");
    std::fs::write(&path, large_network()).expect("written");
    let out = dir.path().join("merged.txt");
    let run = foon()
        .args(["merge", "--skip-invalid", "-o"])
        .arg(&out)
        .arg(&path)
        .output()
        .expect("runs");
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );

    let mut db = foon::SourceDb::new();
    db.add(foon::workspace::read_source(&path).expect("read"));
    let options = foon::merge::MergeOptions {
        skip_invalid: true,
        ..Default::default()
    };
    let merged = foon::merge::merge(&db, &options).expect("merges");
    assert!(!merged.dropped.is_empty(), "the F205 units are dropped");
    assert_eq!(
        std::fs::read_to_string(&out).expect("written"),
        foon::merge::to_text(&merged, &db, false)
    );

    // Without --skip-invalid the error refuses the input, as the copy's does.
    let refused = foon()
        .args(["merge", "-o"])
        .arg(dir.path().join("refused.txt"))
        .arg(&path)
        .output()
        .expect("runs");
    assert_eq!(refused.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("F205"));
    assert!(!dir.path().join("refused.txt").exists());
}

/// `merge A -o A --force` on a hard-linked A writes it in place: A must not be mapped then, or
/// the report's excerpts of A, printed after the write, would read the new, shorter text (or
/// past its end). Many copies of one unit merge into one, and the dropped unit is at the end.
#[test]
fn an_input_written_in_place_is_copied() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let path = dir.path().join("network.txt");
    let mut text =
        "O\tegg\t1\nS\twhole\nM\tcrack\t<0:01,0:02>\nO\tegg\t1\nS\tcracked\n//\n".repeat(4000);
    text += "O\tpan\t0\nM\theat\t<0:03,0:04>\n//\n";
    assert!(text.len() as u64 >= MAP_BYTES);
    std::fs::write(&path, &text).expect("written");
    std::fs::hard_link(&path, dir.path().join("link.txt")).expect("linked");
    let run = foon()
        .args(["merge", "--skip-invalid", "--force", "-o"])
        .arg(&path)
        .arg(&path)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("24002 │ M   heat"),
        "the excerpt of the dropped unit: {stderr}"
    );
    let merged = std::fs::read_to_string(dir.path().join("link.txt")).expect("read");
    assert!(
        merged.len() < 200,
        "written in place, through the link: {merged:?}"
    );
}
