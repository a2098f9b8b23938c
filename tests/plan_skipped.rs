//! Units skipped for lint errors in a file large enough to be read in parts: each is listed
//! with `--verbose` and named where it would have made a missing object, wherever its part is.

use assert_cmd::Command;

/// A valid unit that makes nothing the goal needs.
fn filler(i: usize) -> String {
    format!("O\tfiller {i}\t1\nS\traw\nM\tcut\nO\tfiller {i}\t0\nS\tcut\n//\n")
}

/// The unit with a lint error (an unclosed bracket) that alone makes toasted bread.
const BROKEN: &str = "O\tbread\t1\nS\tsliced\nO\ttoaster\t0\nS\ton\t[counter\nM\ttoast\nO\tbread\t0\nS\ttoasted\n//\n";

#[test]
fn skipped_units_of_a_file_read_in_parts_are_found_in_their_parts() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    // About 3.5 MB: several parts; the broken unit near the start, past the middle, and last.
    let mut text = String::from("//\n");
    let mut lines = Vec::new();
    let mut i = 0;
    for stop in [100, 60_000, 110_000] {
        while i < stop {
            text.push_str(&filler(i));
            i += 1;
        }
        lines.push(text.lines().count() + 1);
        text.push_str(BROKEN);
    }
    assert!(text.len() > 3_000_000, "{} bytes", text.len());
    std::fs::write(dir.path().join("big.txt"), &text).unwrap();
    std::fs::write(
        dir.path().join("kitchen.json"),
        r#"[{"label": "bread", "states": ["sliced"]}, {"label": "toaster", "states": ["on [counter]"]}]"#,
    )
    .unwrap();
    let out = Command::cargo_bin("foon")
        .expect("the foon binary is built")
        .current_dir(dir.path())
        .args(["--color", "never", "plan", "--network", "big.txt"])
        .args(["--kitchen", "kitchen.json", "--verbose"])
        .args(["--goal", "bread", "--state", "toasted"])
        .output()
        .expect("foon runs");
    let stderr = String::from_utf8(out.stderr).expect("UTF-8");
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    let mut expected =
        vec!["warning: 3 units with lint errors skipped (`foon lint` explains them)".to_string()];
    expected.extend(lines.iter().map(|l| format!("  skipped: big.txt:{l}")));
    expected.push("error: no unit of the network makes `bread (toasted)`".to_string());
    expected.extend(lines.iter().map(|l| {
        format!(
            "  `toast` at big.txt:{l} would make it, but was skipped for lint errors (`foon lint` explains them)"
        )
    }));
    let got: Vec<&str> = stderr.lines().take(expected.len()).collect();
    assert_eq!(got, expected, "{stderr}");
}
