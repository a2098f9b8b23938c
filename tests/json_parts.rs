//! A JSON subgraph is checked as the FOON text it stands for, and a large one in parts of that
//! text on all cores (`foon::lint::check_text_in_parts`). Cut into parts of any size, it gives
//! what it gives whole: the same diagnostics at the same JSON positions, the same human and
//! JSON reports, the same merged network.

use codespan_reporting::term::termcolor::NoColor;
use foon::lint::{LintOptions, LintReport};
use foon::merge::MergeOptions;
use foon::{FileId, Source, SourceDb};

/// Parts larger than any file: the whole-text run.
const WHOLE: usize = usize::MAX;

fn options(bytes: usize) -> LintOptions {
    LintOptions {
        part_bytes: Some(bytes),
        ..LintOptions::default()
    }
}

fn rendered(db: &SourceDb, report: &LintReport) -> (String, String) {
    let mut human = NoColor::new(Vec::new());
    foon::output::human::write_diagnostics(&mut human, db, &report.diagnostics).unwrap();
    let json = foon::output::json_report::to_string(db, &report.diagnostics, report.summary());
    (String::from_utf8(human.into_inner()).unwrap(), json)
}

fn merged(db: &SourceDb, bytes: usize) -> String {
    let options = MergeOptions {
        skip_invalid: true,
        lint: LintOptions {
            skip_warning_only_rules: true,
            ..options(bytes)
        },
        ..MergeOptions::default()
    };
    let merged = foon::merge::merge(db, &options).expect("merges");
    format!(
        "{}\n{:?}\n{:?}",
        foon::merge::to_text(&merged, db, true),
        merged.stats,
        merged.diagnostics
    )
}

/// The FOON text as foon's JSON subgraph document.
fn as_json(name: &str, text: String) -> SourceDb {
    let json = foon::convert::convert(&Source::new("in.txt", text), FileId(0), true)
        .unwrap_or_else(|d| panic!("converts: {d:?}"));
    let mut db = SourceDb::new();
    db.add(Source::new(name, json));
    db
}

fn assert_same_in_parts(db: &SourceDb, sizes: &[usize]) {
    let whole = foon::lint::lint_with(db, &options(WHOLE));
    let whole_text = rendered(db, &whole);
    let whole_merge = merged(db, WHOLE);
    for &size in sizes {
        let report = foon::lint::lint_with(db, &options(size));
        assert_eq!(
            report.diagnostics, whole.diagnostics,
            "parts of {size} bytes"
        );
        let text = rendered(db, &report);
        assert!(text.0 == whole_text.0, "human report, parts of {size}");
        assert!(text.1 == whole_text.1, "JSON report, parts of {size}");
        assert!(merged(db, size) == whole_merge, "merge, parts of {size}");
    }
}

#[test]
fn a_large_json_subgraph_lints_and_merges_the_same_in_parts() {
    // A synthetic network (its repeats are F503 across parts) with the findings that are
    // joined over a file: the same step with other outputs, a pair inside each other, an
    // upper-case label used again and again, a motion typo used in many parts.
    let mut text = foon::synthetic::generate(2_000, 11);
    let pieces = [
        "O\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n",
        "O\tlid\nS\ton\t[pot]\nO\tpot\nS\tin\t[lid]\nM\tcover\nO\tpot\nS\tcovered\n//\n",
        "O\tBLT sandwich\nM\teat\nO\tBLT sandwich\nS\teaten\n//\n",
        "O\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tbroken\n//\n",
        "O\twater\nS\tin\t[cup]\nM\tpoor\nO\twater\nS\tin\t[pot]\n//\n",
    ];
    for round in 0..12 {
        for (k, piece) in pieces.iter().enumerate() {
            if round == 0 || k != 3 {
                text.push_str(piece);
            }
        }
        text.push_str(&foon::synthetic::generate(20, round));
    }
    let db = as_json("network.json", text);
    let whole = foon::lint::lint_with(&db, &options(WHOLE));
    let count = |code: &str| {
        whole
            .diagnostics
            .iter()
            .filter(|d| d.code() == code)
            .count()
    };
    for code in ["F412", "F504", "F703", "F962"] {
        assert_eq!(count(code), 1, "{code} once in the whole file");
    }
    assert!(count("F503") > 100);
    // Parts of the text the JSON stands for: many of them.
    assert_same_in_parts(&db, &[100, 4_096, 65_536]);
}

#[test]
fn the_public_corpus_json_lints_the_same_in_parts() {
    let Some(root) = std::env::var_os("FOON_CORPUS") else {
        eprintln!("FOON_CORPUS is not set: the corpus JSON part test is skipped");
        return;
    };
    let mut db = SourceDb::new();
    for entry in walkdir::WalkDir::new(root).sort_by_file_name() {
        let entry = entry.unwrap();
        if entry.path().extension().is_some_and(|e| e == "json") {
            let text = std::fs::read_to_string(entry.path()).unwrap();
            db.add(Source::new(entry.path().display().to_string(), text));
        }
    }
    assert!(!db.is_empty(), "the corpus has JSON files");
    let whole = foon::lint::lint_with(&db, &options(WHOLE));
    for size in [100, 4_096] {
        let report = foon::lint::lint_with(&db, &options(size));
        assert_eq!(
            report.diagnostics, whole.diagnostics,
            "parts of {size} bytes"
        );
    }
}

/// A JSON document's units are written as text in chunks on all cores: a finding in any unit,
/// on either side of a chunk's end, points into that unit's record.
#[test]
fn findings_point_into_their_own_records_across_chunks() {
    let unit =
        |i: usize| format!("O\tthing {i}\t1\nS\twhole\nM\tcut\nO\tthing {i}\t1\nS\tchopped\n//\n");
    let mut text = String::new();
    for i in 0..9_000 {
        // Unit 5000 repeats unit 10 (F503, a rule of the text).
        text += &unit(if i == 5_000 { 10 } else { i });
    }
    let db = as_json("network.json", text);
    let mut json = db.get(FileId(0)).text.to_string();
    // Labels JSON can hold and FOON text cannot (F804), at chunk ends.
    for i in [4_095, 4_096, 8_999] {
        json = json.replace(&format!("\"thing {i}\""), &format!("\"thing\\t{i}\""));
    }
    let mut db = SourceDb::new();
    db.add(Source::new("network.json", json.clone()));
    let report = foon::lint::lint(&db);
    let slice = |d: &foon::Diagnostic| &json[d.span.range()];
    let tabbed: Vec<&str> = report
        .diagnostics
        .iter()
        .filter(|d| d.code() == "F804")
        .map(slice)
        .collect();
    assert_eq!(
        tabbed,
        [
            "\"thing\\t4095\"",
            "\"thing\\t4095\"",
            "\"thing\\t4096\"",
            "\"thing\\t4096\"",
            "\"thing\\t8999\"",
            "\"thing\\t8999\""
        ]
    );
    // The repeat's finding is inside unit 5000's record: after unit 4999's labels, before
    // unit 5001's.
    let repeat = report
        .diagnostics
        .iter()
        .find(|d| d.code() == "F503")
        .expect("the repeated unit");
    let after = json.find("\"thing 4999\"").expect("unit 4999");
    let before = json.find("\"thing 5001\"").expect("unit 5001");
    assert!(
        after < repeat.span.start as usize && (repeat.span.end as usize) < before,
        "F503 at {:?}: {}",
        repeat.span,
        slice(repeat)
    );
}

/// A large JSON subgraph is read in chunks of its records on all cores; any document that does
/// not read as one, however nearly, is read whole for its error. Either way a document reports
/// what it reports read whole: the same findings at the same places.
#[test]
fn a_json_document_read_in_chunks_reports_what_it_reports_read_whole() {
    let db = as_json("network.json", foon::synthetic::generate(400, 5));
    let json = db.get(FileId(0)).text.to_string();
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    let compact = serde_json::to_string(&value).unwrap();
    // The `n`th record's opening, for edits late in the document.
    let record = |json: &str, n: usize| json.match_indices("\"inputs\"").nth(n).unwrap().0;
    let edit = |json: &str, n: usize, with: &str| {
        let at = record(json, n);
        format!("{}{with}{}", &json[..at], &json[at..])
    };
    let motion = |json: &str, n: usize, with: &str| {
        let at = json[record(json, n)..].find("\"motion\": {").unwrap() + record(json, n);
        let at = at + "\"motion\": {".len();
        format!("{}{with}, {}", &json[..at], &json[at..])
    };
    let between = |json: &str, n: usize, with: &str| {
        let at = json[..record(json, n)].rfind(',').unwrap();
        format!("{}{with}{}", &json[..at], &json[at + 1..])
    };
    let documents = [
        ("as written", json.clone()),
        ("with a byte-order mark", format!("\u{feff}{json}")),
        ("on one line", compact.clone()),
        ("an unknown field late", edit(&json, 350, "\"extra\": 1, ")),
        ("no comma between two records", between(&json, 350, " ")),
        (
            "a form feed between two records",
            between(&json, 350, ",\u{c}"),
        ),
        (
            "a times word late",
            motion(&json, 350, "\"times\": \"never\""),
        ),
        (
            "a performer late and a times word later",
            motion(
                &motion(&json, 390, "\"times\": \"never\""),
                300,
                "\"performer\": \"alien\"",
            ),
        ),
        (
            "a times word late and an unknown field later",
            edit(
                &motion(&json, 200, "\"times\": \"never\""),
                390,
                "\"x\": 1, ",
            ),
        ),
        (
            "version 2",
            json.replacen("\"version\": 1", "\"version\": 2", 1),
        ),
        (
            "another format",
            json.replacen("\"foon-subgraph\"", "\"foon-other\"", 1),
        ),
        (
            "an extra member",
            json.replacen("\"version\": 1", "\"version\": 1, \"extra\": true", 1),
        ),
        (
            "units twice",
            json.replacen("\"version\": 1", "\"units\": [], \"version\": 1", 1),
        ),
        (
            "an escaped key",
            json.replacen("\"units\"", "\"\\u0075nits\"", 1),
        ),
        ("text after the document", format!("{json} []")),
        (
            "the document cut short",
            json[..json.len() - 40].to_string(),
        ),
        (
            "labels text cannot hold",
            json.replace("\"label\": \"tomato\"", "\"label\": \"to\\tmato\""),
        ),
    ];
    for (what, document) in documents {
        let mut db = SourceDb::new();
        db.add(Source::new("network.json", document));
        let whole = foon::lint::lint_with(&db, &options(WHOLE));
        assert!(
            what == "as written"
                || what == "with a byte-order mark"
                || what == "on one line"
                || what == "an escaped key"
                || whole
                    .diagnostics
                    .iter()
                    .any(|d| d.code().starts_with("F80")),
            "{what}: a JSON finding"
        );
        let whole_text = rendered(&db, &whole);
        for size in [1, 4_096] {
            let report = foon::lint::lint_with(&db, &options(size));
            assert_eq!(
                report.diagnostics, whole.diagnostics,
                "{what}, parts of {size}"
            );
            assert!(
                rendered(&db, &report) == whole_text,
                "{what}, parts of {size}"
            );
        }
    }
}
