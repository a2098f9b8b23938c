//! A merge that writes its units as it finds them (`foon::merge::merge_streaming`, what `foon
//! merge -o FILE` does without `--provenance`) writes the bytes the whole merge writes, reports
//! the same findings, gives up its output when refused, and stops when its output fails.

mod common;

use foon::merge::{Level, MergeOptions, MergeStopped, NetworkFormat, merge, merge_streaming};
use foon::{Source, SourceDb};
use std::ffi::OsStr;
use std::path::{Path, PathBuf};

/// Copies that differ in their moves flags (F951) and in the composite marker (F952), twice,
/// so that later copies meet a kept unit written long before.
const CONFLICTS: &str = "//\nO\tknife\t1\nO\tonion\t1\nM\tchop\nO\tonion\t0\nS\tchopped\n//\nO\tegg\t1\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\n";
const CONFLICTS_AGAIN: &str = "//\nO\tknife\t0\nO\tonion\t1\nM\tchop\nO\tonion\t0\nS\tchopped\n//\nO\tegg\t1\nM\tcrack*\nO\tegg\t0\nS\tcracked\n//\n";

/// The example subgraphs, the corpus when there is one, a synthetic network of several batches
/// and files whose copies conflict, one at each end.
fn inputs() -> (SourceDb, foon::FileId) {
    let mut paths = vec![PathBuf::from("subgraphs")];
    paths.extend(common::corpus("streamed_merge"));
    let mut db = foon::workspace::read_sources(&paths).expect("reads");
    db.add(Source::new("a-conflicts.txt", CONFLICTS.to_string()));
    db.add(Source::new(
        "synthetic.txt",
        foon::synthetic::generate(80_000, 11),
    ));
    let last = db.add(Source::new("z-conflicts.txt", CONFLICTS_AGAIN.to_string()));
    (db, last)
}

fn streamed(
    db: &SourceDb,
    options: &MergeOptions,
    format: NetworkFormat,
) -> (Vec<u8>, foon::merge::Merged) {
    let mut out = Vec::new();
    let merged = merge_streaming(db, options, &mut |_| {}, format, &mut out).expect("merges");
    (out, merged)
}

#[test]
fn a_streamed_merge_writes_and_reports_what_the_whole_merge_does() {
    let (db, conflicting) = inputs();
    for level in [Level::Full, Level::States, Level::Labels] {
        // The corpus has units with errors.
        let options = MergeOptions {
            level,
            skip_invalid: true,
            ..Default::default()
        };
        let whole = merge(&db, &options).expect("merges");
        // Several batches of 16,384 units, the last one not full.
        assert!(
            whole.network.units.len() > 2 * 16_384,
            "{level:?}: {} units",
            whole.network.units.len()
        );
        for format in [NetworkFormat::Text, NetworkFormat::Json] {
            let (bytes, merged) = streamed(&db, &options, format);
            let expected = match format {
                NetworkFormat::Text => foon::merge::to_text(&whole, &db, false),
                NetworkFormat::Json => foon::merge::to_json(&whole, &db, false),
            };
            assert!(
                String::from_utf8(bytes).unwrap() == expected,
                "{level:?} {format:?}: the streamed bytes differ"
            );
            assert_eq!(merged.stats, whole.stats, "{level:?}");
            assert_eq!(merged.dropped, whole.dropped, "{level:?}");
            assert_eq!(merged.skipped, whole.skipped, "{level:?}");
            assert_eq!(merged.diagnostics, whole.diagnostics, "{level:?}");
            assert!(merged.network.units.is_empty() && merged.sources.is_empty());
        }
        let codes: Vec<&str> = whole
            .diagnostics
            .iter()
            .filter(|d| d.file == conflicting)
            .map(|d| d.code())
            .collect();
        // Lower levels may merge the copies with still other units.
        for code in ["F951", "F952"] {
            assert!(
                codes.contains(&code),
                "{level:?}: the copies in z-conflicts.txt conflict ({code}): {codes:?}"
            );
        }
    }
}

#[test]
fn an_empty_network_streamed_is_the_empty_document() {
    let mut db = SourceDb::new();
    db.add(Source::new("empty.txt", "//\n".to_string()));
    let whole = merge(&db, &Default::default()).expect("merges");
    for format in [NetworkFormat::Text, NetworkFormat::Json] {
        let (bytes, _) = streamed(&db, &Default::default(), format);
        let expected = match format {
            NetworkFormat::Text => foon::merge::to_text(&whole, &db, false),
            NetworkFormat::Json => foon::merge::to_json(&whole, &db, false),
        };
        assert_eq!(String::from_utf8(bytes).unwrap(), expected, "{format:?}");
    }
}

/// Counts the bytes written; fails once it holds `fail_after` bytes.
struct Counting {
    bytes: usize,
    fail_after: Option<usize>,
}

impl std::io::Write for Counting {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self
            .fail_after
            .is_some_and(|limit| self.bytes + buf.len() > limit)
        {
            return Err(std::io::Error::other("disk full"));
        }
        self.bytes += buf.len();
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// 60,000 synthetic units, then one with an error (F205): a merge refused at its very end.
fn refused_at_the_end() -> String {
    let mut text = foon::synthetic::generate(60_000, 5);
    text.push_str("O\terror quince\t1\nS\twhole\nM\tchop\n//\n");
    text
}

/// `late-error.txt` in `dir`, holding [`refused_at_the_end`], and `net.txt`, an old output.
fn late_error_files(dir: &Path) -> (PathBuf, PathBuf) {
    let input = dir.join("late-error.txt");
    std::fs::write(&input, refused_at_the_end()).unwrap();
    let out = dir.join("net.txt");
    std::fs::write(&out, "previous network\n").unwrap();
    (input, out)
}

/// The binary run with `args`.
fn foon(args: &[&OsStr]) -> std::process::Output {
    assert_cmd::Command::cargo_bin("foon")
        .unwrap()
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn a_merge_refused_late_has_written_units_it_then_disowns() {
    let mut db = SourceDb::new();
    let text = refused_at_the_end();
    db.add(Source::new("late-error.txt", text));
    let mut out = Vec::new();
    let result = merge_streaming(
        &db,
        &Default::default(),
        &mut |_| {},
        NetworkFormat::Text,
        &mut out,
    );
    match result {
        Err(MergeStopped::Refused(refused)) => {
            assert!(refused.diagnostics.iter().any(|d| d.code() == "F205"));
        }
        other => panic!("not refused: {other:?}"),
    }
    // So the refusal really comes after writing began: the caller must throw the output away.
    let text = String::from_utf8(out).unwrap();
    let units = text.matches("\n//\n").count();
    assert!(units > 10_000, "{units} units written");
    assert!(
        !text.contains("error quince"),
        "the unit with the error is not written"
    );
}

#[test]
fn a_failed_write_stops_the_reading() {
    let mut db = SourceDb::new();
    for i in 0..2_000 {
        db.add(Source::new(
            format!("{i:04}.txt"),
            foon::synthetic::generate(100, i),
        ));
    }
    let mut out = Counting {
        bytes: 0,
        fail_after: Some(100_000),
    };
    let mut read = 0;
    let result = merge_streaming(
        &db,
        &Default::default(),
        &mut |n| read = n,
        NetworkFormat::Text,
        &mut out,
    );
    match result {
        Err(MergeStopped::Write(e)) => assert_eq!(e.to_string(), "disk full"),
        other => panic!("not stopped by the write: {other:?}"),
    }
    // 100 kB are about five files' units; the batches of files being read then are read too.
    assert!(
        read < 100,
        "{read} of 2,000 files read after the output failed"
    );
}

/// The binary: a refused merge into an existing file keeps it, and leaves no temporary file,
/// although the streamed units had reached the temporary file.
#[test]
fn the_binary_keeps_the_old_output_of_a_refused_streamed_merge() {
    let dir = tempfile::tempdir().unwrap();
    let (input, out) = late_error_files(dir.path());
    let run = foon(&[
        "merge".as_ref(),
        input.as_ref(),
        "-o".as_ref(),
        out.as_ref(),
    ]);
    assert_eq!(run.status.code(), Some(1));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("F205") && err.contains("nothing written"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous network\n");
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains(".foon-tmp-")), "{names:?}");
    // With --skip-invalid the same merge is written, and equals the merge to stdout.
    let written = foon(&[
        "merge".as_ref(),
        "--skip-invalid".as_ref(),
        input.as_ref(),
        "-o".as_ref(),
        out.as_ref(),
    ]);
    assert_eq!(written.status.code(), Some(0));
    let to_stdout = foon(&[
        "merge".as_ref(),
        "--skip-invalid".as_ref(),
        "--provenance".as_ref(),
        input.as_ref(),
    ]);
    let with_provenance = String::from_utf8(to_stdout.stdout).unwrap();
    let without: String = with_provenance
        .lines()
        .filter(|l| !l.starts_with("# from: "))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(std::fs::read_to_string(&out).unwrap(), without);
}

/// A hard-linked output is written in place with `--force`: a refused merge could not take
/// back what it streamed there, so it is not streamed, and the old text stays.
#[test]
fn a_refused_merge_into_a_hard_linked_output_leaves_it_whole() {
    let dir = tempfile::tempdir().unwrap();
    let (input, out) = late_error_files(dir.path());
    std::fs::hard_link(&out, dir.path().join("link.txt")).unwrap();
    let run = foon(&[
        "merge".as_ref(),
        input.as_ref(),
        "-o".as_ref(),
        out.as_ref(),
        "--force".as_ref(),
    ]);
    assert_eq!(run.status.code(), Some(1));
    for name in ["net.txt", "link.txt"] {
        assert_eq!(
            std::fs::read_to_string(dir.path().join(name)).unwrap(),
            "previous network\n",
            "{name}"
        );
    }
}
