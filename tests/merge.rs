//! `foon merge`: idempotence, order independence, levels, provenance, refusal, and the distinct
//! unit count of the public corpus checked against an independent count.

mod common;

use assert_cmd::Command;
use std::collections::{BTreeSet, HashSet};
use std::path::{Path, PathBuf};

fn foon() -> Command {
    let mut cmd = Command::cargo_bin("foon").expect("binary");
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"));
    cmd
}

fn merge(args: &[&str]) -> (String, String, i32) {
    let out = foon().arg("merge").args(args).output().expect("runs");
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
        out.status.code().unwrap_or(-1),
    )
}

#[test]
fn merging_the_examples_removes_shared_steps() {
    let (text, stderr, code) = merge(&["subgraphs"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains("11 files"), "{stderr}");
    assert!(
        stderr.contains("skipped: subgraphs/kitchen.json"),
        "{stderr}"
    );
    let units = text.matches("\n//\n").count();
    let read: usize = std::fs::read_dir("subgraphs")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .map(|p| {
            std::fs::read_to_string(p)
                .unwrap()
                .lines()
                .filter(|l| *l == "//")
                .count()
                - 1
        })
        .sum();
    assert!(units < read, "{units} distinct of {read}");
    assert!(
        stderr.contains(&format!("{read} units read, {units} distinct")),
        "{stderr}"
    );
}

#[test]
fn merge_is_idempotent() {
    let dir = tempfile::tempdir().unwrap();
    let once = dir.path().join("once.txt");
    let twice = dir.path().join("twice.txt");
    let (_, err, code) = merge(&["subgraphs", "-o", once.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (_, err, code) = merge(&[once.to_str().unwrap(), "-o", twice.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("0 duplicates removed"), "{err}");
    assert_eq!(
        std::fs::read_to_string(&once).unwrap(),
        std::fs::read_to_string(&twice).unwrap()
    );
}

#[test]
fn merge_does_not_depend_on_argument_order() {
    let mut files: Vec<PathBuf> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("subgraphs"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "txt"))
            .collect();
    files.sort();
    let forward: Vec<&str> = files.iter().map(|p| p.to_str().unwrap()).collect();
    let backward: Vec<&str> = forward.iter().rev().copied().collect();
    assert_eq!(merge(&forward).0, merge(&backward).0);
}

#[test]
fn provenance_names_every_copy_and_survives_fmt() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("net.txt");
    let (_, err, code) = merge(&["subgraphs", "--provenance", "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let first_unit: Vec<&str> = text
        .split("\n//\n")
        .nth(1)
        .unwrap()
        .lines()
        .filter(|l| l.starts_with("# from: "))
        .collect();
    assert!(
        first_unit.len() >= 3,
        "the egg-cracking step is shared: {first_unit:?}"
    );
    assert!(
        first_unit
            .iter()
            .all(|l| l.contains("subgraphs/")
                && l.rsplit(':').next().unwrap().parse::<u32>().is_ok())
    );
    foon()
        .args(["fmt", "--check", out.to_str().unwrap()])
        .assert()
        .success();
    foon()
        .args(["lint", "--deny", "warnings", out.to_str().unwrap()])
        .assert()
        .success();
}

#[test]
fn json_output_carries_sources() {
    let (text, err, code) = merge(&["subgraphs", "--format", "json", "--provenance"]);
    assert_eq!(code, 0, "{err}");
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(value["format"], "foon-subgraph");
    let units = value["units"].as_array().unwrap();
    assert!(
        units
            .iter()
            .all(|u| !u["sources"].as_array().unwrap().is_empty())
    );
    let copies: usize = units
        .iter()
        .map(|u| u["sources"].as_array().unwrap().len())
        .sum();
    assert!(copies > units.len());
}

/// The JSON is written a unit at a time (a merged network can be a million units); it must be
/// exactly what serde_json makes of the whole document, with and without provenance, and for
/// an empty network. Text output in parts must equal the text of the whole.
#[test]
fn streamed_output_equals_the_whole_document() {
    // Enough units for several parts (a few thousand units each).
    let mut db = foon::workspace::read_sources(&[PathBuf::from("subgraphs")]).expect("reads");
    db.add(foon::Source::new(
        "synthetic.txt",
        foon::synthetic::generate(20_000, 3),
    ));
    let merged = foon::merge::merge(&db, &Default::default()).expect("merges");
    assert!(
        merged.network.units.len() > 10_000,
        "{}",
        merged.network.units.len()
    );
    for provenance in [false, true] {
        let units = merged
            .network
            .units
            .iter()
            .zip(&merged.sources)
            .map(|(u, s)| {
                let sources = if provenance {
                    s.iter()
                        .map(|p| foon::json::SourceRecord {
                            file: db.get(p.file).name.clone(),
                            line: p.line,
                        })
                        .collect()
                } else {
                    Vec::new()
                };
                (u, sources)
            });
        let document = foon::json::document_from_units(units, &merged.network);
        let whole = serde_json::to_string_pretty(&document).unwrap() + "\n";
        assert_eq!(foon::merge::to_json(&merged, &db, provenance), whole);
        let mut text = String::from("//\n");
        let mut cache = foon::output::text::StateCache::default();
        for (unit, copies) in merged.network.units.iter().zip(&merged.sources) {
            let comments: Vec<String> = if provenance {
                copies
                    .iter()
                    .map(|p| format!("from: {}:{}", db.get(p.file).name, p.line))
                    .collect()
            } else {
                Vec::new()
            };
            foon::output::text::write_unit_cached(
                &mut text,
                unit,
                &merged.network,
                &comments,
                &mut cache,
            );
        }
        assert_eq!(foon::merge::to_text(&merged, &db, provenance), text);
    }
    let empty = foon::merge::merge(&foon::SourceDb::new(), &Default::default()).expect("merges");
    let document = foon::json::document_from_units([], &empty.network);
    assert_eq!(
        foon::merge::to_json(&empty, &foon::SourceDb::new(), true),
        serde_json::to_string_pretty(&document).unwrap() + "\n"
    );
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

const CRACK: &str = "O\tegg\t1\nS\twhole\nO\tbowl\t0\nS\tempty\nM\tcrack\t<0:01,0:02>\nO\tegg\t0\nS\tcracked\nS\tin\t[bowl]\nO\tbowl\t0\nS\tcontains\t{egg}\n//\n";

#[test]
fn levels_compare_less_and_less() {
    let dir = tempfile::tempdir().unwrap();
    // Same as CRACK but the bowl holds {egg,shell}: equal at level 2 and 1, not at 3.
    let other = CRACK.replace("{egg}", "{egg,shell}");
    // Same labels, other states: equal at level 1 only.
    let states = CRACK.replace("S\twhole", "S\tbrown");
    let a = write(dir.path(), "a.txt", &format!("//\n{CRACK}"));
    let b = write(dir.path(), "b.txt", &format!("//\n{other}"));
    let c = write(dir.path(), "c.txt", &format!("//\n{states}"));
    let distinct = |level: &str| {
        let (_, err, code) = merge(&[&a, &b, &c, "--level", level]);
        assert_eq!(code, 0, "{err}");
        err.split(" distinct")
            .next()
            .unwrap()
            .rsplit(' ')
            .next()
            .unwrap()
            .parse::<usize>()
            .unwrap()
    };
    assert_eq!(distinct("3"), 3);
    assert_eq!(distinct("2"), 2);
    assert_eq!(distinct("1"), 1);
    let (_, err, code) = merge(&[&a, "--level", "4"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn a_load_without_notes_on_copies_merges_the_same_network() {
    // What `foon plan` loads: the same units, sources and counts, without the notes that
    // keep a summary of every unit.
    let reordered = "O\tbowl\t0\nS\tempty\nO\tegg\t0\nS\twhole\nM\tcrack*\t0:10\t0:12\nO\tbowl\t0\nS\tcontains\t{egg,egg}\nO\tegg\t0\nS\tin\t[bowl]\nS\tcracked\n//\n";
    let mut db = foon::SourceDb::new();
    db.add(foon::Source::new("a.txt", format!("//\n{CRACK}")));
    db.add(foon::Source::new("b.txt", format!("//\n{reordered}")));
    let with = foon::merge::merge(&db, &foon::merge::MergeOptions::default()).expect("merges");
    let options = foon::merge::MergeOptions {
        skip_copy_notes: true,
        ..Default::default()
    };
    let without = foon::merge::merge(&db, &options).expect("merges");
    let codes =
        |m: &foon::merge::Merged| -> Vec<&str> { m.diagnostics.iter().map(|d| d.code()).collect() };
    assert!(
        codes(&with).contains(&"F951") && codes(&with).contains(&"F952"),
        "{:?}",
        codes(&with)
    );
    let others: Vec<&str> = codes(&with)
        .into_iter()
        .filter(|c| !matches!(*c, "F951" | "F952"))
        .collect();
    assert_eq!(codes(&without), others);
    assert_eq!(with.stats, without.stats);
    assert_eq!(
        foon::merge::to_text(&with, &db, true),
        foon::merge::to_text(&without, &db, true)
    );
}

#[test]
fn times_flags_and_state_order_do_not_count_but_conflicts_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let reordered = "O\tbowl\t0\nS\tempty\nO\tegg\t0\nS\twhole\nM\tcrack*\t0:10\t0:12\nO\tbowl\t0\nS\tcontains\t{egg,egg}\nO\tegg\t0\nS\tin\t[bowl]\nS\tcracked\n//\n";
    let a = write(dir.path(), "a.txt", &format!("//\n{CRACK}"));
    let b = write(dir.path(), "b.txt", &format!("//\n{reordered}"));
    let (text, err, code) = merge(&[&a, &b]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("2 units read, 1 distinct, 1 duplicate removed"),
        "{err}"
    );
    assert!(
        err.contains("F951") && err.contains("F952"),
        "flag and composite conflicts: {err}"
    );
    assert!(
        text.contains("<0:01,0:02>"),
        "the first copy is kept: {text}"
    );
}

#[test]
fn invalid_input_is_refused_unless_skipped() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("net.txt");
    let bad = write(
        dir.path(),
        "bad.txt",
        &format!("//\n{CRACK}O\tonion\t1\nS\twhole\nM\tchop\n//\n"),
    );
    let good = write(dir.path(), "good.txt", &format!("//\n{CRACK}"));
    let (_, err, code) = merge(&[&bad, &good, "-o", out.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(
        err.contains("F205") && err.contains("nothing written"),
        "{err}"
    );
    assert!(!out.exists(), "no output on refusal");
    let (_, err, code) = merge(&[&bad, &good, "--skip-invalid", "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains(&format!("dropped: {bad}:13")), "{err}");
    assert!(
        err.contains("2 units read, 1 distinct, 1 duplicate removed, 1 dropped"),
        "{err}"
    );
    assert!(out.exists());
}

#[test]
fn a_failed_merge_leaves_an_existing_output_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let out = write(dir.path(), "net.txt", "previous network\n");
    let bad = write(dir.path(), "bad.txt", "O\tonion\t1\nM\tchop\n//\n");
    let (_, _, code) = merge(&[&bad, "-o", &out]);
    assert_eq!(code, 1);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous network\n");
}

#[test]
fn vocabulary_variants_are_reported_with_the_frequent_label() {
    let dir = tempfile::tempdir().unwrap();
    let glass = "O\tdrinking glass\t0\nS\tempty\nO\tmilk\t1\nM\tpour\nO\tdrinking glass\t0\nS\tcontains\t{milk}\n//\n";
    let a = write(dir.path(), "a.txt", &format!("//\n{glass}"));
    let b = write(
        dir.path(),
        "b.txt",
        &format!("//\n{}", glass.replace("milk", "juice")),
    );
    let c = write(
        dir.path(),
        "c.txt",
        &format!("//\n{}", glass.replace("drinking glass", "drinking glas")),
    );
    let (_, err, code) = merge(&[&a, &b, &c]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("F961")
            && err.contains("`drinking glas` looks like a variant of `drinking glass`"),
        "{err}"
    );
    assert!(err.contains("c.txt:2:"), "names the file and line: {err}");
    foon()
        .args(["lint", &a, &b, &c])
        .assert()
        .success()
        .stdout(predicates::str::contains("F961"));
}

/// An independent unit key: motion label and sorted multisets of objects, each object its
/// label and its sorted set of states. Written from the format's definition, not foon's code.
fn independent_keys(text: &str, skip_lines: &HashSet<usize>) -> Vec<String> {
    let mut keys = Vec::new();
    let mut start_line = 1;
    let mut inputs: Vec<(String, BTreeSet<String>)> = Vec::new();
    let mut outputs: Vec<(String, BTreeSet<String>)> = Vec::new();
    let mut motion: Option<String> = None;
    let mut motions = 0;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim_end_matches('\r');
        let number = i + 1;
        let mut fields: Vec<&str> = line.split('\t').map(str::trim).collect();
        // The format allows a space where the TAB before a related value belongs (`under [pan]`).
        if fields.len() == 2
            && fields[0].starts_with('S')
            && let Some(at) = fields[1].find(" [").or_else(|| fields[1].find(" {"))
        {
            let (name, value) = fields[1].split_at(at);
            fields = vec![fields[0], name.trim(), value.trim()];
        }
        let tag = fields[0];
        if tag == "//" {
            if motions == 1
                && !inputs.is_empty()
                && !outputs.is_empty()
                && !skip_lines.contains(&start_line)
            {
                let mut ins: Vec<String> =
                    inputs.iter().map(|(l, s)| format!("{l}{s:?}")).collect();
                let mut outs: Vec<String> =
                    outputs.iter().map(|(l, s)| format!("{l}{s:?}")).collect();
                ins.sort();
                outs.sort();
                keys.push(format!("{}|{ins:?}|{outs:?}", motion.clone().unwrap()));
            }
            inputs.clear();
            outputs.clear();
            motion = None;
            motions = 0;
            start_line = number + 1;
            continue;
        }
        let side = if motions == 0 {
            &mut inputs
        } else {
            &mut outputs
        };
        match tag.chars().next() {
            Some('O') => side.push((fields.get(1).unwrap_or(&"").to_string(), BTreeSet::new())),
            Some('S') => {
                let name = fields.get(1).unwrap_or(&"").to_string();
                let value = match fields.get(2) {
                    Some(v) if v.starts_with('{') => {
                        let items: BTreeSet<&str> = v
                            .trim_matches(['{', '}'])
                            .split(',')
                            .map(str::trim)
                            .filter(|s| !s.is_empty())
                            .collect();
                        format!("{items:?}")
                    }
                    Some(v) => v.trim_matches(['[', ']']).trim().to_string(),
                    None => String::new(),
                };
                if let Some(object) = side.last_mut() {
                    object.1.insert(format!("{name}={value}"));
                }
            }
            Some('M') => {
                motions += 1;
                motion = Some(
                    fields
                        .get(1)
                        .unwrap_or(&"")
                        .trim_end_matches('*')
                        .trim()
                        .to_string(),
                );
            }
            _ => {}
        }
    }
    keys
}

#[test]
fn corpus_distinct_counts_match_an_independent_count() {
    let Some(corpus) = common::corpus("corpus merge counts") else {
        return;
    };
    for dialect in ["labels", "indexed"] {
        let folder = corpus.join("foon-111").join(dialect);
        let (_, err, code) = merge(&[folder.to_str().unwrap(), "--skip-invalid"]);
        assert_eq!(code, 0, "{err}");
        let mut dropped: std::collections::HashMap<String, HashSet<usize>> = Default::default();
        for line in err.lines().filter_map(|l| l.strip_prefix("dropped: ")) {
            let (file, number) = line.rsplit_once(':').unwrap();
            dropped
                .entry(file.to_string())
                .or_default()
                .insert(number.parse().unwrap());
        }
        let total_dropped: usize = dropped.values().map(HashSet::len).sum();
        assert!(total_dropped < 30, "{dialect}: {total_dropped} dropped");
        let mut all = HashSet::new();
        let mut read = 0;
        let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        for file in files {
            let text = String::from_utf8_lossy(&std::fs::read(&file).unwrap()).into_owned();
            let skip = dropped
                .get(file.to_str().unwrap())
                .cloned()
                .unwrap_or_default();
            let keys = independent_keys(&text, &skip);
            read += keys.len();
            all.extend(keys);
        }
        let expected = format!("{read} units read, {} distinct", all.len());
        assert!(
            err.contains(&expected),
            "{dialect}: expected `{expected}` in {err}"
        );
    }
}

/// Merge's notes (info findings) are summarised by default, the first of each code in full and
/// a count of the rest; `--verbose` lists them all. The merged network is the same either way.
#[test]
fn notes_are_summarised_unless_verbose() {
    let dir = tempfile::tempdir().unwrap();
    let unit = |flag: u8, motion: &str| {
        format!(
            "O\tegg\t{flag}\nS\twhole\nM\t{motion}\t<0:01,0:02>\nO\tegg\t{flag}\nS\t{motion}ed\n//\n"
        )
    };
    std::fs::write(
        dir.path().join("a.txt"),
        unit(1, "crack") + &unit(1, "peel") + &unit(1, "wash"),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("b.txt"),
        unit(0, "crack") + &unit(0, "peel") + &unit(0, "wash"),
    )
    .unwrap();
    let run = |verbose: bool| {
        let mut cmd = foon();
        cmd.arg("merge").arg(dir.path());
        if verbose {
            cmd.arg("--verbose");
        }
        let out = cmd.output().unwrap();
        assert_eq!(out.status.code(), Some(0));
        (
            String::from_utf8(out.stdout).unwrap(),
            String::from_utf8(out.stderr).unwrap(),
        )
    };
    let (text, summary) = run(false);
    let (verbose_text, listed) = run(true);
    assert_eq!(text, verbose_text);
    assert_eq!(summary.matches("note[F951]").count(), 1, "{summary}");
    assert!(
        summary.contains("note: 2 more notes like the F951 above (`--verbose` lists them)"),
        "{summary}"
    );
    assert_eq!(listed.matches("note[F951]").count(), 3, "{listed}");
    assert!(!listed.contains("more notes like"), "{listed}");
}

#[test]
fn an_output_named_json_is_json_unless_the_format_says_otherwise() {
    let dir = tempfile::tempdir().unwrap();
    let named = dir.path().join("network.JSON");
    let out = named.to_str().unwrap();
    let (_, stderr, code) = merge(&["subgraphs", "-o", out]);
    assert_eq!(code, 0, "{stderr}");
    let written = std::fs::read_to_string(&named).unwrap();
    let document: serde_json::Value = serde_json::from_str(&written).expect("JSON");
    assert_eq!(document["format"], "foon-subgraph");
    // It reads back as the network it is.
    let lint = foon().args(["lint", out]).output().unwrap();
    assert_eq!(
        lint.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&lint.stdout)
    );
    let (_, stderr, code) = merge(&["subgraphs", "--format", "txt", "-o", out]);
    assert_eq!(code, 0, "{stderr}");
    assert!(std::fs::read_to_string(&named).unwrap().starts_with("//\n"));
    let text = dir.path().join("network.txt");
    merge(&["subgraphs", "-o", text.to_str().unwrap()]);
    assert!(std::fs::read_to_string(&text).unwrap().starts_with("//\n"));
}
