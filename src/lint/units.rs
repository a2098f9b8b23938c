//! Unit rules: no-op units, units that need what they make, repeated units.

use super::FileInput;
use crate::diagnostic::Diagnostic;
use crate::model::UnitKey;
use rustc_hash::FxHashMap;

pub fn check(input: &FileInput, out: &mut Vec<Diagnostic>) {
    let mut seen: FxHashMap<UnitKey, crate::source::Span> = FxHashMap::default();
    for unit in input.model_units() {
        let key = unit.key();
        let motion = input.network.symbols.resolve(unit.motion.label);
        if key.inputs == key.outputs {
            out.push(
                input
                    .diagnostic(
                        "F501",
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
                    .diagnostic("F502", unit.motion.span, format!("`{motion}` makes nothing it does not need"))
                    .with_label("every output is also an input")
                    .with_note("a planner can never use this unit: to make its outputs it must already have them")
                    .with_help("give the changed object its new state in the outputs"),
            );
        }
        match seen.get(&key) {
            Some(&first) => out.push(
                input
                    .diagnostic("F503", unit.motion.span, "the same unit twice in this file")
                    .with_label("repeated unit")
                    .with_secondary(input.file, first, "first here")
                    .with_note("units are compared by motion, inputs and outputs; times and moves flags do not count")
                    .with_help("delete one of them"),
            ),
            None => {
                seen.insert(key, unit.motion.span);
            }
        }
    }
}
