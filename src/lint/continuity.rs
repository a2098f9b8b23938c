//! Rules within one video (one file, read in order): the same action on the same things with
//! two results (F504), and an input that is an earlier step's output with one state dropped
//! (F505).
//!
//! Both read a whole file in order, and a large file is linted in parts
//! ([`crate::syntax::split`]), each part lowered into a network of its own: so objects and
//! steps are compared by their fingerprints ([`Fingerprinter`]), which do not depend on a
//! part's symbol numbering, and the state carried from one part to the next ([`Conflicts`],
//! [`Continuity`]) holds fingerprints and spans only. One pass over the file's units with hash
//! maps: steps by (motion, inputs), objects made so far, and the same objects with each one
//! state left out. Linear in the file's objects and states.

use super::FileInput;
use crate::diagnostic::Diagnostic;
use crate::model::fingerprint::{Fingerprinter, object_print};
use crate::model::{Interner, Object, Relation, State, Symbol};
use crate::rule::declare_rule;
use crate::source::{FileId, Span};
use rustc_hash::{FxHashMap, FxHashSet};

/// Plain states a kitchen item can have before any step of the video: an input with only these
/// (and no relation) may be a fresh item rather than an earlier output.
const KITCHEN_STATES: &[&str] = &[
    "whole", "raw", "empty", "clean", "dry", "fresh", "uncooked", "unopened", "closed", "sealed",
    "off", "cold", "frozen", "solid", "liquid", "powder", "ground", "full", "new",
];

/// Whether the file reads as one video's subgraph, in the order of the video: some motion has
/// times or some object a moves flag. A merged network has neither, and its units come from
/// many videos in no such order. (For a file in parts: whether any part does.)
pub(crate) fn is_one_video(input: &FileInput) -> bool {
    input.model_units().any(|u| {
        u.motion.times != crate::model::MotionTimes::None
            || u.inputs.iter().chain(&u.outputs).any(|o| o.moves.is_some())
    })
}

/// The units of one part as F504 needs them, in order.
#[derive(Debug, Default)]
pub struct Steps {
    /// Per model unit: its step's and its outputs' fingerprints, its motion line, and its
    /// motion's label (an index into `motions`).
    uses: Vec<(u128, u128, Span, u32)>,
    motions: Vec<Box<str>>,
}

/// The steps of a part's model units.
pub fn steps(input: &FileInput, prints: &mut Fingerprinter) -> Steps {
    let mut motions: FxHashMap<Symbol, u32> = FxHashMap::default();
    let mut steps = Steps::default();
    for &index in input.units.iter().flatten() {
        let unit = &input.network.units[index];
        let (step, outputs) = prints.step(index);
        let next = motions.len() as u32;
        let motion = *motions.entry(unit.motion.label).or_insert_with(|| {
            let label = input.network.symbols.resolve(unit.motion.label);
            steps.motions.push(label.into());
            next
        });
        steps.uses.push((step, outputs, unit.motion.span, motion));
    }
    steps
}

/// F504 over the units of one file, fed part after part: (motion, inputs) to the outputs and
/// motion line of the first unit with them.
#[derive(Default)]
pub struct Conflicts {
    /// Each distinct step's first outputs (their fingerprint, as two words) and motion line.
    first: super::first_seen::FirstSeen<([u64; 2], Span)>,
}

impl Conflicts {
    pub fn check(&mut self, file: FileId, steps: &Steps, out: &mut Vec<Diagnostic>) {
        for &(step, outputs, span, motion) in &steps.uses {
            let outputs_words = [outputs as u64, (outputs >> 64) as u64];
            match self.first.get(step) {
                Some(&(first, first_span)) if first != outputs_words => {
                    let motion = &steps.motions[motion as usize];
                    out.push(
                        Diagnostic::new(
                            &F504,
                            file,
                            span,
                            format!("`{motion}` on the same inputs as before, with other outputs"),
                        )
                        .with_label("different outputs here")
                        .with_secondary(file, first_span, "the same motion and inputs here")
                        .with_note("in one video the same step on the same objects has one result: one of the two units is probably wrong")
                        .with_help("compare the outputs of the two units and correct the one that is wrong"),
                    );
                }
                Some(_) => {}
                None => {
                    self.first.insert(step, (outputs_words, span));
                }
            }
        }
    }
}

/// F505 over the units of one file, fed part after part (each with its own network): what the
/// units so far made and used, by fingerprint.
#[derive(Default)]
pub struct Continuity {
    /// Objects made so far.
    made: FxHashSet<u128>,
    /// Inputs seen so far (a kitchen item used twice, or a gap already reported once).
    used: FxHashSet<u128>,
    /// Each object made so far with one state left out (its fingerprint as an object of the
    /// other states) to the first such output and the state left out (by fingerprint).
    minus_one: FxHashMap<u128, (Span, u128)>,
    /// How each state left out above reads, by its fingerprint (states repeat: one text each).
    states: FxHashMap<u128, Box<str>>,
}

impl Continuity {
    /// Reports each input of the part's units that an earlier unit of the file made with one
    /// state more.
    pub fn check(
        &mut self,
        input: &FileInput,
        prints: &mut Fingerprinter,
        out: &mut Vec<Diagnostic>,
    ) {
        let network = input.network;
        let symbols = &network.symbols;
        let kitchen: FxHashSet<Symbol> = KITCHEN_STATES
            .iter()
            .filter_map(|s| symbols.get(s))
            .collect();
        for unit in input.model_units() {
            for o in &unit.inputs {
                let print = prints.object(o.object);
                if self.made.contains(&print) || !self.used.insert(print) {
                    continue;
                }
                let object = network.object(o.object);
                if from_kitchen(object, &kitchen) {
                    continue;
                }
                // An earlier output with one state more: this input lost it. (An input with one
                // state more than an earlier output is not reported: the extra state is often a
                // fact of the kitchen, such as a bowl of sugar measured off camera.)
                if let Some(&(earlier, lost)) = self.minus_one.get(&print) {
                    let label = symbols.resolve(object.label);
                    let lost = self.states.get(&lost).map_or("", |s| &**s);
                    out.push(
                        input
                            .diagnostic(
                                &F505,
                                o.span,
                                format!("`{label}` is used in a state no earlier step left it in"),
                            )
                            .with_label(format!("lost `{lost}`, compared with the earlier output"))
                            .with_secondary(input.file, earlier, format!("`{label}` as an earlier step made it"))
                            .with_note("no earlier unit of this file makes this input as written, and it is not an item fresh from the kitchen")
                            .with_help("give the input the states of the earlier output, or add the step that changes them"),
                    );
                }
            }
            for o in &unit.outputs {
                let print = prints.object(o.object);
                if !self.made.insert(print) {
                    continue;
                }
                let object = network.object(o.object);
                let label = symbols.resolve(object.label);
                let states = prints.states(o.object);
                for (skip, &(state, index)) in states.iter().enumerate() {
                    let rest = states
                        .iter()
                        .enumerate()
                        .filter(|&(k, _)| k != skip)
                        .map(|(_, &(p, _))| p);
                    if let std::collections::hash_map::Entry::Vacant(slot) =
                        self.minus_one.entry(object_print(label, rest))
                    {
                        slot.insert((o.span, state));
                        self.states
                            .entry(state)
                            .or_insert_with(|| describe(symbols, &object.states[index]).into());
                    }
                }
            }
        }
    }
}

/// An input that could be a fresh kitchen item: only plain starting states, no relation.
fn from_kitchen(object: &Object, kitchen: &FxHashSet<Symbol>) -> bool {
    object
        .states
        .iter()
        .all(|s| s.relation == Relation::None && kitchen.contains(&s.name))
}

fn describe(symbols: &Interner, state: &State) -> String {
    let name = symbols.resolve(state.name);
    match &state.relation {
        Relation::None => name.to_string(),
        Relation::Object(o) => format!("{name} [{}]", symbols.resolve(*o)),
        Relation::Ingredients(items) => {
            // By name, not by symbol number (which depends on the other files of the run).
            let mut names: Vec<&str> = items.iter().map(|&i| symbols.resolve(i)).collect();
            names.sort_unstable();
            format!("{name} {{{}}}", names.join(","))
        }
    }
}

// The rules reported here.

declare_rule! {
    F504 {
        name: "conflicting-outputs",
        family: Units,
        severity: Warning,
        fix: None,
        summary: "A unit has the same motion and inputs as an earlier unit of the same file, but different outputs.",
        explanation: "In one video the same action on the same things has one result; one of the two units is probably wrong (a state forgotten or kept from another step). Both are pointed at.",
        bad: "O\tegg\t1\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\nO\tegg\t1\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tchopped\n//\n",
        good: "O\tegg\t1\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\nO\tegg\t0\nS\tcracked\nM\twhisk\nO\tegg\t0\nS\tbeaten\n//\n",
    }
}

declare_rule! {
    F505 {
        name: "continuity-gap",
        family: Units,
        severity: Warning,
        fix: None,
        summary: "An input that no earlier unit of the file made is an object an earlier unit made with one state dropped: `lemon juice` lost `juice`, a `pot` lost `on [stove]`.",
        explanation: "In one video, what a step uses was made by an earlier step or taken from the kitchen. An input that is an earlier output less one state, and never made as written, is usually that output with a state dropped by mistake; the planner cannot connect the two steps. Not reported: inputs that could come from the kitchen as written (no state but plain ones such as `whole`, `empty`, `clean`), inputs with one state more than an earlier output (the extra state is often a kitchen fact, such as a bowl of sugar measured off camera), and merged networks (files with no times and no moves flags), whose units are not in the order of one video.",
        bad: "O\tpot\t1\nS\tempty\nM\tpick-and-place\nO\tpot\t1\nS\tempty\nS\ton\t[stove]\n//\nO\twater\t1\nS\tin\t[cup]\nO\tpot\t0\nS\tempty\nS\ton\t[stove]\nM\tpour\nO\tpot\t0\nS\tcontains\t{water}\nS\ton\t[stove]\n//\nO\tpot\t0\nS\tcontains\t{water}\nM\tboil\nO\tpot\t0\nS\tcontains\t{water}\nS\tboiling\n//\n",
        good: "O\tpot\t1\nS\tempty\nM\tpick-and-place\nO\tpot\t1\nS\tempty\nS\ton\t[stove]\n//\nO\twater\t1\nS\tin\t[cup]\nO\tpot\t0\nS\tempty\nS\ton\t[stove]\nM\tpour\nO\tpot\t0\nS\tcontains\t{water}\nS\ton\t[stove]\n//\nO\tpot\t0\nS\tcontains\t{water}\nS\ton\t[stove]\nM\tboil\nO\tpot\t0\nS\tcontains\t{water}\nS\ton\t[stove]\nS\tboiling\n//\n",
    }
}
