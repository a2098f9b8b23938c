//! The units `foon plan` skipped for lint errors, read again on their own, so that an
//! explanation can say which of them would have made a missing object.

use super::explain::{Maker, SkippedUnit};
use crate::merge::Provenance;
use crate::source::{FileId, SourceDb};

/// The skipped units that still read as units (a motion, inputs and outputs), with their
/// outputs described, in file order. Only FOON text is read again, and of a file only the parts
/// (as merge cuts a large file) that hold a skipped unit, in parallel: this costs at most what
/// reading those files cost, and nothing when no unit was skipped.
pub fn skipped_units(
    db: &SourceDb,
    dropped: &[Provenance],
    names: &(dyn Fn(FileId) -> String + Sync),
) -> Vec<SkippedUnit> {
    use rayon::prelude::*;
    // (file, line) of every skipped unit, sorted: a unit is looked up, not compared with each.
    let mut wanted: Vec<(FileId, u32)> = dropped.iter().map(|p| (p.file, p.line)).collect();
    wanted.sort_unstable();
    wanted.dedup();
    let mut files: Vec<FileId> = wanted.iter().map(|&(f, _)| f).collect();
    files.dedup();
    let mut pieces: Vec<(FileId, crate::syntax::Part)> = Vec::new();
    for file in files {
        let source = db.get(file);
        if source.name.ends_with(".json") {
            continue;
        }
        let lines = &wanted[wanted.partition_point(|&(f, _)| f < file)
            ..wanted.partition_point(|&(f, _)| f <= file)];
        let parts = crate::lint::LintOptions::default().parts(source);
        // Part `i` holds the units whose first line (1-based) is in `starts[i]..starts[i + 1]`.
        let starts: Vec<u64> = parts.iter().map(|p| p.first_line as u64 + 1).collect();
        for (i, part) in parts.into_iter().enumerate() {
            let end = starts.get(i + 1).copied().unwrap_or(u64::MAX);
            let at = lines.partition_point(|&(_, line)| u64::from(line) < starts[i]);
            if lines
                .get(at)
                .is_some_and(|&(_, line)| u64::from(line) < end)
            {
                pieces.push((file, part));
            }
        }
    }
    let found: Vec<Vec<SkippedUnit>> = pieces
        .par_iter()
        .map(|(file, part)| units_of(db, *file, part, &wanted, names))
        .collect();
    found.into_iter().flatten().collect()
}

/// The skipped units of one part of a file.
fn units_of(
    db: &SourceDb,
    file: FileId,
    part: &crate::syntax::Part,
    wanted: &[(FileId, u32)],
    names: &(dyn Fn(FileId) -> String + Sync),
) -> Vec<SkippedUnit> {
    let source = db.get(file);
    let parsed = crate::syntax::parse_part(source, file, part);
    let notation = part
        .notation
        .unwrap_or_else(|| crate::syntax::clock::Notation::of(&parsed.file));
    let mut network = crate::model::Network::new();
    let lowered = crate::model::lower_file_in(&parsed.file, source, file, &mut network, notation);
    let mut found = Vec::new();
    for index in lowered.into_iter().flatten() {
        let unit = &network.units[index];
        if wanted.binary_search(&(file, unit.origin.line)).is_err() {
            continue;
        }
        found.push(SkippedUnit {
            maker: Maker {
                motion: network.symbols.resolve(unit.motion.label).to_string(),
                file: names(file),
                line: unit.origin.line,
            },
            outputs: unit.output_ids().map(|o| network.describe(o)).collect(),
        });
    }
    found
}
