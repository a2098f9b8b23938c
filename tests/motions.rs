//! The success-rate file, `foon motions`, and motion checks against the public corpus.

mod common;

use assert_cmd::Command;
use foon::motions::parse_rates;
use foon::{FileId, Source};

fn foon() -> Command {
    let mut cmd = Command::cargo_bin("foon").expect("binary");
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"));
    cmd
}

fn json_report(args: &[&str]) -> (i32, serde_json::Value) {
    let out = foon()
        .arg("motions")
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    (
        out.status.code().unwrap(),
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {text}")),
    )
}

#[test]
fn rate_file_problems_have_exact_positions() {
    let text = "# rates\r\npour\t0.85\r\n\r\nstir 0.5\r\nchop\tfast\r\nmix\t1.5\r\n\t0.3\r\npour\t0.80\r\n";
    let source = Source::new("rates.txt", text);
    let (table, diagnostics) = parse_rates(&source, FileId(0));
    let found: Vec<(&str, usize, usize)> = diagnostics
        .iter()
        .map(|d| {
            let (line, column) = source.line_col(d.span.start as usize);
            (d.code, line, column)
        })
        .collect();
    assert_eq!(
        found,
        vec![
            ("F901", 4, 1),
            ("F902", 5, 6),
            ("F902", 6, 5),
            ("F903", 7, 1),
            ("F904", 8, 1)
        ]
    );
    assert_eq!(diagnostics[0].help.as_deref(), Some("stir⇥0.5"));
    let duplicate = &diagnostics[4];
    let (first_line, _) = source.line_col(duplicate.secondary[0].span.start as usize);
    assert_eq!(first_line, 2, "points at the first listing too");
    assert_eq!(table.rate("pour"), Some(0.85), "the first listing counts");
    assert_eq!(table.entries.len(), 1);
}

#[test]
fn composite_motions_fall_back_to_their_base_rate() {
    let (table, diagnostics) = parse_rates(
        &Source::new("r.txt", "pour\t0.85\nstir*\t0.4\nstir\t0.7\n"),
        FileId(0),
    );
    assert!(diagnostics.is_empty());
    assert_eq!(table.rate("pour*"), Some(0.85));
    assert_eq!(table.rate("stir*"), Some(0.4));
    assert_eq!(table.rate("stir"), Some(0.7));
    assert_eq!(table.rate("chop"), None);
    assert_eq!(table.suggest("stirr"), Some("stir"));
    assert_eq!(table.suggest("wipe"), None, "no far-fetched suggestion");
}

#[test]
fn our_rate_file_covers_our_examples_exactly() {
    let (code, report) = json_report(&["subgraphs/motions.tsv", "subgraphs"]);
    assert_eq!(code, 0);
    assert_eq!(report["missing"], serde_json::json!([]));
    assert_eq!(report["unused"], serde_json::json!([]));
    let motions = report["motions"].as_array().unwrap();
    let counts: Vec<u64> = motions
        .iter()
        .map(|m| m["units"].as_u64().unwrap())
        .collect();
    assert!(
        counts.windows(2).all(|w| w[0] >= w[1]),
        "sorted by use: {counts:?}"
    );
    foon()
        .args(["lint", "--motions", "subgraphs/motions.tsv", "subgraphs"])
        .assert()
        .success();
}

#[test]
fn a_missing_rate_fails_and_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let rates = dir.path().join("rates.tsv");
    std::fs::write(&rates, "crack\t0.3\nstir\t0.7\n").unwrap();
    let net = dir.path().join("net.txt");
    std::fs::write(&net, "O\tegg\t1\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\nO\tegg\t0\nS\tcracked\nM\twhisk*\nO\tegg\t0\nS\tbeaten\n//\n").unwrap();
    let (code, report) = json_report(&[rates.to_str().unwrap(), net.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert_eq!(report["missing"], serde_json::json!(["whisk*"]));
    assert_eq!(report["unused"], serde_json::json!(["stir"]));
    let out = foon()
        .args(["motions", rates.to_str().unwrap(), net.to_str().unwrap()])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("used without a rate (1): whisk*")
            && text.contains("rated but never used (1): stir"),
        "{text}"
    );
}

#[test]
fn course_rates_cover_the_course_network_exactly_and_foon_111_lacks_one() {
    let Some(corpus) = common::corpus("corpus motion coverage") else {
        return;
    };
    let rates = corpus.join("course/motion.txt");
    let (code, report) = json_report(&[
        rates.to_str().unwrap(),
        corpus.join("course/FOON.txt").to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{report}");
    assert_eq!(report["missing"], serde_json::json!([]));
    assert_eq!(report["unused"], serde_json::json!([]));
    assert_eq!(report["motions"].as_array().unwrap().len(), 129);
    let (code, report) = json_report(&[
        rates.to_str().unwrap(),
        corpus.join("foon-111/indexed").to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert_eq!(report["missing"], serde_json::json!(["wipe"]));
}
