//! Unit rules: no-op units, units that need what they make, repeated units.
//!
//! The repeated-unit rule (F503) spans the whole file, which is linted in parts
//! ([`crate::syntax::split`]): each part gives the fingerprints of its units ([`prints`]) and
//! [`Repeats`] finds the repeats across the parts, in order.

use super::FileInput;
use crate::diagnostic::{Diagnostic, Edit, Fix};
use crate::model::fingerprint::Fingerprinter;
use crate::rule::declare_rule;
use crate::source::{FileId, Span};

/// F501 and F502, unit by unit.
pub fn check(input: &FileInput, out: &mut Vec<Diagnostic>) {
    for unit in input.model_units() {
        let key = unit.key();
        let motion = input.network.symbols.resolve(unit.motion.label);
        if key.inputs == key.outputs {
            out.push(
                input
                    .diagnostic(
                        &F501,
                        unit.motion.span,
                        format!("`{motion}` changes nothing"),
                    )
                    .with_label("the outputs equal the inputs")
                    .with_help(
                        "add the state the motion changes to the outputs, or delete the unit",
                    ),
            );
        } else if unit
            .output_ids()
            .all(|o| key.inputs.binary_search(&o).is_ok())
        {
            out.push(
                input
                    .diagnostic(&F502, unit.motion.span, format!("`{motion}` makes nothing it does not need"))
                    .with_label("every output is also an input")
                    .with_note("a planner can never use this unit: to make its outputs it must already have them")
                    .with_help("give the changed object its new state in the outputs"),
            );
        }
    }
}

/// What [`Repeats`] needs of one unit: its fingerprint, its motion span (where F503 points)
/// and the lines deleting it removes (its first object to its `//`).
#[derive(Debug, Clone, Copy)]
pub struct Print {
    pub print: u128,
    pub motion: Span,
    pub lines: Span,
}

/// Each model unit's [`Print`], in order.
pub fn prints(input: &FileInput, prints: &mut Fingerprinter) -> Vec<Print> {
    let lines = &input.syntax.lines;
    input
        .syntax
        .units
        .iter()
        .zip(input.units)
        .filter_map(|(syntax, model)| {
            let index = (*model)?;
            let unit = &input.network.units[index];
            // Each line's span starts at its first byte: only the end needs its line ending.
            let lines = match syntax.terminator.and_then(|t| lines.get(t)) {
                Some(t) if !t.newline.is_empty() => {
                    Span::new(unit.origin.span.start as usize, t.newline.end as usize)
                }
                Some(t) => input.whole_lines(unit.origin.span.cover(t.span)),
                None => input.whole_lines(unit.origin.span),
            };
            Some(Print {
                print: prints.unit(index),
                motion: unit.motion.span,
                lines,
            })
        })
        .collect()
}

/// F503 over the units of one file, fed part after part.
#[derive(Default)]
pub struct Repeats {
    /// Each distinct unit's first motion span.
    first: super::first_seen::FirstSeen<Span>,
}

impl Repeats {
    /// Reports each unit of the next part that repeats an earlier unit of the file.
    pub fn check(&mut self, file: FileId, prints: &[Print], out: &mut Vec<Diagnostic>) {
        for p in prints {
            match self.first.get(p.print) {
                Some(&first) => out.push(
                    Diagnostic::new(&F503, file, p.motion, "the same unit twice in this file")
                        .with_label("repeated unit")
                        .with_secondary(file, first, "first here")
                        .with_note("units are compared by motion, inputs and outputs; times and moves flags do not count")
                        .with_help("delete one of them")
                        // Unsafe: the copy's times and moves flags may be the ones meant.
                        .with_fix(Fix::unsafe_edit(
                            "delete the repeated unit",
                            vec![Edit::replace(p.lines, "")],
                        )),
                ),
                None => {
                    self.first.insert(p.print, p.motion);
                }
            }
        }
    }
}

// The rules reported here.

declare_rule! {
    F501 {
        name: "no-op-unit",
        family: Units,
        severity: Warning,
        fix: None,
        summary: "A unit's outputs equal its inputs: the motion changes nothing.",
        explanation: "A no-op unit adds nothing to the network and, in a planner, is a self-loop.",
        bad: "O\tpot\t0\nS\tempty\nM\tpick-and-place\nO\tpot\t0\nS\tempty\n//\n",
        good: "O\tpot\t0\nS\tempty\nM\tpick-and-place\nO\tpot\t0\nS\tempty\nS\ton\t[stove]\n//\n",
    }
}

declare_rule! {
    F502 {
        name: "self-dependent-unit",
        family: Units,
        severity: Warning,
        fix: None,
        summary: "Every output of the unit is also one of its inputs: it needs what it makes.",
        explanation: "A unit can only be chosen to make an object it does not already need; this one makes nothing new. Usually an output's new state was forgotten.",
        bad: "O\tbowl\t0\nS\tcontains\t{batter}\nO\twhisk\t1\nM\tmix\nO\tbowl\t0\nS\tcontains\t{batter}\n//\n",
        good: "O\tbowl\t0\nS\tcontains\t{batter}\nO\twhisk\t1\nM\tmix\nO\tbowl\t0\nS\tcontains\t{batter}\nS\tmixed\n//\n",
    }
}

declare_rule! {
    F503 {
        name: "duplicate-unit",
        family: Units,
        severity: Warning,
        fix: Unsafe,
        summary: "The same unit (motion, inputs and outputs, ignoring times and flags) appears twice in one file.",
        explanation: "A repeated unit in one video is usually a copy-and-paste slip; merging keeps only one.",
        bad: "O\tegg\t1\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\nO\tegg\t1\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\n",
        good: "O\tegg\t1\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\n",
    }
}
