//! Copies of one unit that differ in what the unit's identity leaves out: the moves flags
//! (F951) and the composite marker (F952). Merge keeps the first copy and reports the others.
//!
//! A later copy is compared with a summary of the kept one, not with the kept unit itself: a
//! merge that writes its units as it finds them (see [`super::merge_streaming`]) no longer has
//! them when a copy arrives.

use crate::diagnostic::Diagnostic;
use crate::model::{FunctionalUnit, Network};
use crate::rule::declare_rule;
use crate::source::{FileId, Span};
use xxhash_rust::xxh3::xxh3_64;

/// What the conflict checks need of a kept unit: 24 bytes, against the unit's 240.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct KeptUnit {
    /// A fingerprint of the unit's moves flags (see [`flags_fingerprint`]).
    flags: u64,
    file: FileId,
    motion_span: Span,
    composite: bool,
}

impl KeptUnit {
    pub(super) fn of(unit: &FunctionalUnit) -> KeptUnit {
        KeptUnit {
            flags: flags_fingerprint(unit),
            file: unit.origin.file,
            motion_span: unit.motion.span,
            composite: unit.motion.composite,
        }
    }
}

/// XXH3-64 of the unit's `(object, moves flag, input or output)` triples in sorted order: two
/// copies of one unit (the same objects on each side) have equal fingerprints exactly when
/// they have the same flags, but for a collision, of probability about 2⁻⁶⁴ per copy (a
/// note missed once in 10¹⁹ copies that differ; the merged network is the same either way).
fn flags_fingerprint(unit: &FunctionalUnit) -> u64 {
    let moves = |m: Option<bool>| match m {
        None => 0u64,
        Some(false) => 1,
        Some(true) => 2,
    };
    let mut triples: smallvec::SmallVec<[u64; 16]> = unit
        .inputs
        .iter()
        .map(|o| (u64::from(o.object.0) << 3) | (moves(o.moves) << 1) | 1)
        .chain(
            unit.outputs
                .iter()
                .map(|o| (u64::from(o.object.0) << 3) | (moves(o.moves) << 1)),
        )
        .collect();
    triples.sort_unstable();
    let bytes: smallvec::SmallVec<[u8; 128]> =
        triples.iter().flat_map(|t| t.to_le_bytes()).collect();
    xxh3_64(&bytes)
}

/// Reports what differs between the kept copy of a unit and a later copy (as info: the kept
/// copy's values are written).
pub(super) fn report_conflicts(
    kept: &KeptUnit,
    copy: &FunctionalUnit,
    network: &Network,
    out: &mut Vec<Diagnostic>,
) {
    let motion = network.symbols.resolve(copy.motion.label);
    if flags_fingerprint(copy) != kept.flags {
        out.push(
            Diagnostic::new(
                &F951,
                copy.origin.file,
                copy.motion.span,
                format!("a copy of this `{motion}` unit has other moves flags"),
            )
            .with_label("this copy is merged into the first")
            .with_secondary(kept.file, kept.motion_span, "the copy kept")
            .with_note("the kept copy's flags are written"),
        );
    }
    if kept.composite != copy.motion.composite {
        out.push(
            Diagnostic::new(
                &F952,
                copy.origin.file,
                copy.motion.span,
                format!("composite marker differs between copies of this `{motion}` unit"),
            )
            .with_label(if copy.motion.composite {
                "composite here"
            } else {
                "not composite here"
            })
            .with_secondary(kept.file, kept.motion_span, "the copy kept"),
        );
    }
}

// The rules reported here.

declare_rule! {
    F951 {
        name: "merge-flag-conflict",
        family: Merge,
        severity: Info,
        fix: None,
        summary: "Two copies of one unit differ in their moves flags.",
        explanation: "Merging keeps the first copy; the other copy's flags are lost. Usually one annotator marked a utensil as moving and another did not.",
        bad: "O\tknife\t1 ... (a.txt)   O\tknife\t0 ... (b.txt), otherwise the same unit",
        good: "the same flags in both files",
    }
}

declare_rule! {
    F952 {
        name: "merge-composite-conflict",
        family: Merge,
        severity: Info,
        fix: None,
        summary: "One copy of a unit marks its motion composite (`*`) and another does not.",
        explanation: "Merging keeps the first copy's marker.",
        bad: "M\tpour*  (a.txt)   M\tpour  (b.txt)",
        good: "the same marker in both files",
    }
}
