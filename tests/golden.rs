//! Snapshots of what users see: the human lint output for files with typical mistakes, and the
//! canonical text `foon fmt` prints for a messy file. Paths are relative to the repository root
//! so the snapshots hold no machine-specific path.

mod common;

use assert_cmd::Command;

fn foon(args: &[&str]) -> (i32, String, String) {
    let output = Command::cargo_bin("foon")
        .expect("the foon binary is built")
        .current_dir(common::repo_root())
        .args(["--color", "never"])
        .args(args)
        .output()
        .expect("foon runs");
    (
        output.status.code().expect("an exit code"),
        String::from_utf8(output.stdout).expect("UTF-8 stdout"),
        String::from_utf8(output.stderr).expect("UTF-8 stderr"),
    )
}

/// `foon lint` of the fixtures, as a snapshot: the exit code, then the report.
fn lint(files: &[&str]) -> String {
    let paths: Vec<String> = files
        .iter()
        .map(|f| format!("tests/fixtures/golden/{f}"))
        .collect();
    let mut args = vec!["lint"];
    args.extend(paths.iter().map(String::as_str));
    let (code, stdout, stderr) = foon(&args);
    assert!(
        stderr.is_empty(),
        "lint writes its report to stdout: {stderr}"
    );
    assert!(!stdout.contains('\u{1b}'), "no colour with --color never");
    format!("exit code: {code}\n{stdout}")
}

#[test]
fn lint_missing_separator() {
    insta::assert_snapshot!("lint_missing_separator", lint(&["missing_separator.txt"]));
}

#[test]
fn lint_unclosed_brackets() {
    insta::assert_snapshot!("lint_unclosed_brackets", lint(&["unclosed_bracket.txt"]));
}

#[test]
fn lint_bad_times() {
    insta::assert_snapshot!("lint_bad_times", lint(&["bad_times.txt"]));
}

#[test]
fn lint_duplicate_unit() {
    insta::assert_snapshot!("lint_duplicate_unit", lint(&["duplicate_unit.txt"]));
}

#[test]
fn lint_id_clash_across_two_files() {
    let output = lint(&["id_clash_a.txt", "id_clash_b.txt"]);
    // Each file alone is consistent; the clash only shows when both are linted together.
    for file in ["id_clash_a.txt", "id_clash_b.txt"] {
        let alone = lint(&[file]);
        assert!(
            !alone.contains("F601") && !alone.contains("F602"),
            "{alone}"
        );
    }
    insta::assert_snapshot!("lint_id_clash_across_two_files", output);
}

#[test]
fn lint_spaces_instead_of_tabs() {
    insta::assert_snapshot!("lint_spaces_instead_of_tabs", lint(&["spaces.txt"]));
}

#[test]
fn fmt_messy_file() {
    let (code, stdout, stderr) = foon(&["fmt", "tests/fixtures/golden/messy.txt"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(!stdout.contains('\r'), "LF line ends");
    // The ids of the indexed dialect are kept.
    assert!(
        stdout.contains("M9\tcrack\t<Assumed>\n") && stdout.contains("M10\twhisk\t<1:10,1:11>\n"),
        "{stdout}"
    );
    let tabs_shown = stdout.replace('\t', "⇥");
    insta::assert_snapshot!("fmt_messy_file", tabs_shown);
}
