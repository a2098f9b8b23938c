//! The JSON Schemas in `schema/` against the JSON foon reads and writes: every schema is a valid
//! draft 2020-12 schema, the bundled data and foon's own output validate, and (with
//! `FOON_CORPUS` set) so does the public corpus.

use assert_cmd::Command;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

const SCHEMAS: &[&str] = &[
    "kitchen",
    "public-subgraph",
    "foon-api",
    "subgraph",
    "lint-report",
    "motions-report",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn schema(name: &str) -> Value {
    read_json(&root().join("schema").join(format!("{name}.schema.json")))
}

fn validator(name: &str) -> jsonschema::Validator {
    jsonschema::draft202012::new(&schema(name))
        .unwrap_or_else(|e| panic!("{name}.schema.json does not compile: {e}"))
}

/// Panics with every validation error when `instance` does not validate.
fn assert_valid(name: &str, instance: &Value, what: &str) {
    let validator = validator(name);
    let errors: Vec<String> = validator
        .iter_errors(instance)
        .take(10)
        .map(|e| format!("  at {}: {e}", e.instance_path()))
        .collect();
    assert!(
        errors.is_empty(),
        "{what} does not validate against {name}.schema.json:\n{}",
        errors.join("\n")
    );
}

fn assert_invalid(name: &str, instance: &Value, what: &str) {
    assert!(
        !validator(name).is_valid(instance),
        "{what} validates against {name}.schema.json but should not"
    );
}

fn foon() -> Command {
    Command::cargo_bin("foon").expect("the foon binary is built")
}

/// Runs foon in the repository root and returns (exit code, stdout).
fn run(args: &[&str]) -> (i32, String) {
    let output = foon()
        .current_dir(root())
        .args(args)
        .output()
        .expect("foon runs");
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8(output.stdout).expect("stdout is UTF-8"),
    )
}

fn lint_report(args: &[&str]) -> (i32, Value) {
    let (code, stdout) = run(args);
    let report = serde_json::from_str(&stdout)
        .unwrap_or_else(|e| panic!("foon {args:?} printed no JSON ({e}):\n{stdout}"));
    (code, report)
}

#[test]
fn every_schema_is_a_valid_draft_2020_12_schema() {
    let files: Vec<String> = std::fs::read_dir(root().join("schema"))
        .expect("schema/ exists")
        .map(|e| {
            e.expect("readable")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n.ends_with(".json"))
        .collect();
    for name in SCHEMAS {
        assert!(
            files.contains(&format!("{name}.schema.json")),
            "schema/{name}.schema.json is missing"
        );
    }
    for file in &files {
        let value = read_json(&root().join("schema").join(file));
        assert_eq!(
            value["$schema"],
            json!("https://json-schema.org/draft/2020-12/schema"),
            "{file} does not declare draft 2020-12"
        );
        if let Err(e) = jsonschema::meta::validate(&value) {
            panic!(
                "{file} is not a valid schema: {e} (at {})",
                e.instance_path()
            );
        }
        jsonschema::draft202012::new(&value)
            .unwrap_or_else(|e| panic!("{file} does not compile: {e}"));
    }
}

#[test]
fn bundled_kitchen_validates() {
    assert_valid(
        "kitchen",
        &read_json(&root().join("subgraphs/kitchen.json")),
        "subgraphs/kitchen.json",
    );
}

#[test]
fn foon_api_fixture_validates() {
    assert_valid(
        "foon-api",
        &read_json(&root().join("tests/fixtures/json/foon_api.json")),
        "tests/fixtures/json/foon_api.json",
    );
}

#[test]
fn lint_report_on_the_bundled_subgraphs_validates() {
    let (code, report) = lint_report(&["lint", "subgraphs/", "--format", "json"]);
    assert_valid(
        "lint-report",
        &report,
        "`foon lint subgraphs/ --format json`",
    );
    assert_eq!(code, 0, "the bundled subgraphs lint clean: {report:#}");
    assert!(report["summary"]["files"].as_u64().unwrap() >= 12);
}

#[test]
fn lint_report_on_a_bad_file_validates() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.txt");
    // Errors and warnings with notes, help and secondary labels: a missing `//` (F203), an
    // unclosed bracket (F104), a bad moves flag (F301), an upper-case label (F703), an ingredient
    // twice (F404) and no closing `//` (F207).
    std::fs::write(
        &bad,
        "O\tEgg\tyes\nM\tcrack\t<0:01,0:02>\nO\tegg\t0\nS\tin\t[bowl\nM\twhisk\nO\tbowl\t0\nS\tcontains\t{egg,egg}\n",
    )
    .unwrap();
    let kitchen = dir.path().join("kitchen.json");
    std::fs::write(&kitchen, r#"[{"label": "egg", "state": ["whole"]}]"#).unwrap();
    let (code, report) = lint_report(&[
        "lint",
        bad.to_str().unwrap(),
        kitchen.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_valid(
        "lint-report",
        &report,
        "`foon lint bad.txt kitchen.json --format json`",
    );
    assert_eq!(code, 1, "errors exit 1: {report:#}");
    let diagnostics = report["diagnostics"].as_array().unwrap();
    let codes: Vec<&str> = diagnostics
        .iter()
        .map(|d| d["code"].as_str().unwrap())
        .collect();
    for expected in ["F104", "F203", "F301", "F404", "F703", "F803"] {
        assert!(
            codes.contains(&expected),
            "{expected} missing from {codes:?}"
        );
    }
    assert!(
        diagnostics.iter().any(|d| d.get("help").is_some()),
        "some diagnostic has help"
    );
    assert!(
        diagnostics.iter().any(|d| d.get("notes").is_some()),
        "some diagnostic has notes"
    );
    assert!(report["summary"]["errors"].as_u64().unwrap() > 0);
    assert!(report["summary"]["warnings"].as_u64().unwrap() > 0);
}

#[test]
fn converted_subgraph_validates_and_reads_back() {
    let (code, stdout) = run(&["convert", "subgraphs/01-scrambled_eggs.txt", "--to", "json"]);
    assert_eq!(code, 0);
    let document: Value = serde_json::from_str(&stdout).expect("convert prints JSON");
    assert_valid(
        "subgraph",
        &document,
        "`foon convert subgraphs/01-scrambled_eggs.txt --to json`",
    );
    assert_eq!(document["units"].as_array().unwrap().len(), 15);

    // The document foon wrote is one foon reads.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scrambled_eggs.json");
    std::fs::write(&path, &stdout).unwrap();
    let (code, report) = lint_report(&["lint", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, 0, "foon reads its own document: {report:#}");
}

#[test]
fn merged_network_json_validates() {
    let (code, stdout) = run(&["merge", "subgraphs/", "--format", "json", "--provenance"]);
    assert_eq!(code, 0);
    let document: Value = serde_json::from_str(&stdout).expect("merge prints JSON");
    assert_valid(
        "subgraph",
        &document,
        "`foon merge subgraphs/ --format json --provenance`",
    );
    let units = document["units"].as_array().unwrap();
    assert!(
        units
            .iter()
            .all(|u| u["sources"].as_array().is_some_and(|s| !s.is_empty()))
    );
}

#[test]
fn motions_report_validates() {
    let (code, stdout) = run(&[
        "motions",
        "subgraphs/motions.tsv",
        "subgraphs/",
        "--format",
        "json",
    ]);
    let report: Value = serde_json::from_str(&stdout).expect("motions prints JSON");
    assert_valid(
        "motions-report",
        &report,
        "`foon motions subgraphs/motions.tsv subgraphs/ --format json`",
    );
    assert_eq!(
        code, 0,
        "every motion of the bundled subgraphs has a rate: {report:#}"
    );

    // A rate file that lacks a motion: `missing` is filled in, and the report still validates.
    let dir = tempfile::tempdir().unwrap();
    let rates = dir.path().join("rates.txt");
    std::fs::write(&rates, "crack\t0.3\nfly\t0.1\n").unwrap();
    let (code, stdout) = run(&[
        "motions",
        rates.to_str().unwrap(),
        "subgraphs/01-scrambled_eggs.txt",
        "--format",
        "json",
    ]);
    let report: Value = serde_json::from_str(&stdout).expect("motions prints JSON");
    assert_valid(
        "motions-report",
        &report,
        "`foon motions` with missing rates",
    );
    assert_eq!(code, 1);
    assert!(
        report["missing"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m == "whisk")
    );
    assert_eq!(report["unused"], json!(["fly"]));
}

/// Each schema rejects what foon's reader rejects (F803) and accepts what it accepts, on small
/// documents that differ from a good one in one field.
#[test]
fn schemas_agree_with_the_reader() {
    let good_state = json!({"name": "in", "object": "bowl"});
    let subgraph = |state: Value, times: Value| {
        json!({"format": "foon-subgraph", "version": 1, "units": [{
            "inputs": [{"label": "egg", "moves": true, "states": [{"name": "whole"}]}],
            "motion": {"label": "crack", "times": times},
            "outputs": [{"label": "egg", "states": [state]}]
        }]})
    };
    let cases: Vec<(&str, Value, bool)> = vec![
        (
            "kitchen",
            json!([{"label": "egg", "states": ["whole"], "ingredients": [], "container": null}]),
            true,
        ),
        ("kitchen", json!([{"label": "egg"}]), true),
        ("kitchen", json!([]), true),
        (
            "kitchen",
            json!([{"label": "egg", "states": "whole"}]),
            false,
        ),
        (
            "kitchen",
            json!([{"label": "egg", "colour": "white"}]),
            false,
        ),
        ("kitchen", json!([{"label": "egg", "states": null}]), false),
        ("kitchen", json!([{"states": ["whole"]}]), false),
        (
            "public-subgraph",
            json!([{"input_nodes": [{"label": "egg"}], "motion_node": "crack", "output_nodes": []}]),
            true,
        ),
        (
            "public-subgraph",
            json!([{"input_nodes": [], "motion_node": "crack"}]),
            false,
        ),
        (
            "public-subgraph",
            json!([{"input_nodes": [], "motion_node": "crack", "output_nodes": [], "id": 1}]),
            false,
        ),
        (
            "subgraph",
            subgraph(good_state.clone(), json!([[1, 2], [5, 9]])),
            true,
        ),
        (
            "subgraph",
            subgraph(good_state.clone(), json!("assumed")),
            true,
        ),
        ("subgraph", subgraph(good_state.clone(), Value::Null), true),
        (
            "subgraph",
            subgraph(
                json!({"name": "contains", "ingredients": ["egg"], "object": null}),
                Value::Null,
            ),
            true,
        ),
        (
            "subgraph",
            subgraph(good_state.clone(), json!("later")),
            false,
        ),
        (
            "subgraph",
            subgraph(good_state.clone(), json!([[1, 2, 3]])),
            false,
        ),
        (
            "subgraph",
            subgraph(good_state.clone(), json!([[-1, 2]])),
            false,
        ),
        (
            "subgraph",
            subgraph(
                json!({"name": "in", "object": "bowl", "ingredients": ["egg"]}),
                Value::Null,
            ),
            false,
        ),
        (
            "subgraph",
            subgraph(json!({"name": "in", "target": "bowl"}), Value::Null),
            false,
        ),
        (
            "foon-api",
            json!({"functional_units": [{"input_nodes": [{"object_label": "egg", "object_id": "157"}],
            "motion_node": {"motion_label": "crack", "motion_id": 19}, "output_nodes": []}]}),
            true,
        ),
        (
            "foon-api",
            json!({"functional_units": [{"input_nodes": [{"object_label": "egg", "colour": "white"}],
            "motion_node": {"motion_label": "crack"}, "output_nodes": []}]}),
            false,
        ),
        (
            "foon-api",
            json!({"functional_units": [{"input_nodes": [],
            "motion_node": {"motion_label": "crack", "weight_success": "high"}, "output_nodes": []}]}),
            false,
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (index, (name, instance, accepted)) in cases.iter().enumerate() {
        let what = format!("case {index} ({name}): {instance}");
        if *accepted {
            assert_valid(name, instance, &what);
        } else {
            assert_invalid(name, instance, &what);
        }
        let path = dir.path().join(format!("case-{index}.json"));
        std::fs::write(&path, instance.to_string()).unwrap();
        let (code, report) = lint_report(&["lint", path.to_str().unwrap(), "--format", "json"]);
        let codes: Vec<&str> = report["diagnostics"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["code"].as_str().unwrap())
            .collect();
        if *accepted {
            assert_eq!(
                (code, codes.as_slice()),
                (0, &[][..]),
                "foon rejects {what}"
            );
        } else {
            assert_eq!(code, 1, "foon accepts {what}");
            assert!(
                codes.iter().all(|c| c.starts_with("F80")),
                "{what}: {codes:?}"
            );
        }
    }
}

/// The public corpus, when `FOON_CORPUS` names it.
fn corpus() -> Option<PathBuf> {
    let Some(value) = std::env::var_os("FOON_CORPUS") else {
        eprintln!("FOON_CORPUS is not set: skipping the corpus schema checks");
        return None;
    };
    let path = PathBuf::from(value);
    let path = if path.is_relative() {
        root().join(path)
    } else {
        path
    };
    if !path.is_dir() {
        eprintln!(
            "FOON_CORPUS={} is not a folder: skipping the corpus schema checks",
            path.display()
        );
        return None;
    }
    Some(path)
}

#[test]
fn corpus_public_subgraphs_validate() {
    let Some(corpus) = corpus() else { return };
    let folder = corpus.join("foon-111/json");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
        .map(|e| e.expect("readable").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no JSON files in {}", folder.display());
    let validator = validator("public-subgraph");
    let mut failures = Vec::new();
    for file in &files {
        let instance = read_json(file);
        if let Some(e) = validator.iter_errors(&instance).next() {
            failures.push(format!("{}: at {}: {e}", file.display(), e.instance_path()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} files do not validate:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

#[test]
fn corpus_kitchen_and_goals_validate() {
    let Some(corpus) = corpus() else { return };
    for file in ["course/kitchen.json", "course/goal_nodes.json"] {
        assert_valid("kitchen", &read_json(&corpus.join(file)), file);
    }
}
