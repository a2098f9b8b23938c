//! Lowering: from the syntax tree of one file to model units in a [`Network`].

use super::interner::Symbol;
use super::network::Network;
use super::object::{ObjectId, State};
use super::unit::*;
use crate::source::{FileId, Source, Span};
use crate::syntax::ast::*;

/// Adds the units of a parsed file to `network`. Returns, for each syntax unit, the index of the
/// model unit made from it, or `None` when it lacks a motion, inputs or outputs.
pub fn lower_file(
    file: &SyntaxFile,
    source: &Source,
    file_id: FileId,
    network: &mut Network,
) -> Vec<Option<usize>> {
    let notation = crate::syntax::clock::Notation::of(file);
    lower_file_in(file, source, file_id, network, notation)
}

/// [`lower_file`] with the three-part times read in `notation`: the whole file's reading, for
/// a part of a file ([`crate::syntax::Part::notation`]).
pub fn lower_file_in(
    file: &SyntaxFile,
    source: &Source,
    file_id: FileId,
    network: &mut Network,
    notation: crate::syntax::clock::Notation,
) -> Vec<Option<usize>> {
    lower_file_recording(file, source, file_id, network, notation, None)
}

/// [`lower_file_in`], noting in `written` the symbol of each label it interns where the label
/// is written, for a later pass over the lines that would otherwise hash each label again.
pub fn lower_file_recording(
    file: &SyntaxFile,
    source: &Source,
    file_id: FileId,
    network: &mut Network,
    notation: crate::syntax::clock::Notation,
    written: Option<&mut WrittenSymbols>,
) -> Vec<Option<usize>> {
    let written = written.map(|w| {
        *w = WrittenSymbols {
            line: vec![Symbol::NONE; file.lines.len()],
            inner: vec![Symbol::NONE; file.lines.len()],
            spans: vec![Symbol::NONE; file.spans.len()],
        };
        w
    });
    let mut lowerer = Lowerer {
        file,
        source,
        network,
        states: Vec::new(),
        notation,
        written,
    };
    // Each growth of the list would copy every unit so far.
    lowerer.network.units.reserve(file.units.len());
    file.units
        .iter()
        .map(|unit| {
            let unit = lowerer.unit(unit, file_id)?;
            lowerer.network.units.push(unit);
            Some(lowerer.network.units.len() - 1)
        })
        .collect()
}

/// The symbols lowering interned, by where their labels are written in the tree; a label it
/// did not intern (a line outside every unit that lowers) is [`Symbol::NONE`].
#[derive(Debug, Default, Clone)]
pub struct WrittenSymbols {
    /// By line index: the label of an `O` or `M` line, the state name of an `S` line.
    pub line: Vec<Symbol>,
    /// By line index: the object of an `S` line's `[object]`.
    pub inner: Vec<Symbol>,
    /// By index in [`SyntaxFile::spans`]: the ingredient items of `{..}` values.
    pub spans: Vec<Symbol>,
}

/// Lowers the units of one file.
struct Lowerer<'a> {
    file: &'a SyntaxFile,
    source: &'a Source,
    network: &'a mut Network,
    /// The states of the object being lowered (reused).
    states: Vec<State>,
    /// How this file's three-part times read (`m:ss:cc` or `h:mm:ss`).
    notation: crate::syntax::clock::Notation,
    /// Where to note the symbols interned, when asked ([`lower_file_recording`]).
    written: Option<&'a mut WrittenSymbols>,
}

impl<'a> Lowerer<'a> {
    /// One syntax unit as a model unit, if it has exactly one labelled motion, inputs and
    /// outputs.
    fn unit(&mut self, unit: &UnitSyntax, file_id: FileId) -> Option<FunctionalUnit> {
        let (file, source) = (self.file, self.source);
        let [motion_line] = unit.motions.as_slice() else {
            return None;
        };
        let LineKind::Motion(motion) = file.lines[*motion_line].kind else {
            return None;
        };
        let motion = file.motion(motion);
        let label = motion.label?;
        let inputs: UnitObjects = unit.inputs.iter().filter_map(|o| self.object(o)).collect();
        let outputs: UnitObjects = unit.outputs.iter().filter_map(|o| self.object(o)).collect();
        if inputs.is_empty() || outputs.is_empty() {
            return None;
        }
        let times = match &motion.times {
            Times::None | Times::Malformed { .. } => MotionTimes::None,
            Times::Assumed { .. } => MotionTimes::Assumed,
            Times::Intervals { intervals, .. } => {
                let n = self.notation;
                let read =
                    |(s, e): &(Time, Time)| Some((n.seconds(s, source)?, n.seconds(e, source)?));
                match intervals.iter().map(read).collect::<Option<_>>() {
                    Some(list) => MotionTimes::Intervals(list),
                    None => MotionTimes::None,
                }
            }
        };
        let performer = motion.performer.map(|s| {
            if source.slice(s).eq_ignore_ascii_case("robot") {
                Performer::Robot
            } else {
                Performer::Human
            }
        });
        let rate = motion
            .rate
            .and_then(|s| source.slice(s).parse::<f64>().ok())
            .map(|r| r + 0.0); // `-0` is 0

        let label = self.network.symbols.intern(source.slice(label));
        if let Some(written) = &mut self.written {
            written.line[*motion_line] = label;
        }
        let motion = Motion {
            label,
            composite: motion.composite.is_some(),
            times,
            performer,
            rate,
            span: file.lines[*motion_line].span,
        };
        let first = unit.inputs.first().map_or(*motion_line, |o| o.line);
        let last = unit
            .outputs
            .last()
            .map_or(*motion_line, |o| *o.states.last().unwrap_or(&o.line));
        let span = file.lines[first].span.cover(file.lines[last].span);
        let line = (file.first_line + first) as u32 + 1;
        Some(FunctionalUnit {
            inputs,
            motion,
            outputs,
            origin: Origin {
                file: file_id,
                span,
                line,
            },
        })
    }

    fn object(&mut self, object: &ObjectSyntax) -> Option<UnitObject> {
        let (file, source) = (self.file, self.source);
        let LineKind::Object(line) = &file.lines[object.line].kind else {
            return None;
        };
        let label = line.label?;
        let end = object.states.last().map_or(object.line, |&s| s);
        let id = self.intern_object(label, object);
        let flag = line.flag.map(|s| source.slice(s));
        let moves = match flag {
            Some("1") => Some(true),
            Some("0") => Some(false),
            _ => None,
        };
        let category = line.category.and_then(|s| source.slice(s).parse().ok());
        let span: Span = file.lines[object.line].span.cover(file.lines[end].span);
        Some(UnitObject {
            object: id,
            moves,
            category,
            goal: line.goal.is_some(),
            span,
        })
    }

    fn intern_object(&mut self, label: Span, object: &ObjectSyntax) -> ObjectId {
        let (file, source, network) = (self.file, self.source, &mut *self.network);
        let label = network.symbols.intern(source.slice(label));
        let mut written = self.written.as_deref_mut();
        if let Some(written) = &mut written {
            written.line[object.line] = label;
        }
        let states = &mut self.states;
        states.clear();
        for &index in &object.states {
            let LineKind::State(state) = &file.lines[index].kind else {
                continue;
            };
            let Some(name) = state.name else { continue };
            let name = network.symbols.intern(source.slice(name));
            if let Some(written) = &mut written {
                written.line[index] = name;
            }
            states.push(match &state.value {
                None | Some(StateValue::Malformed { .. }) => State::plain(name),
                Some(StateValue::Object { inner, .. }) => {
                    let inner = network.symbols.intern(source.slice(*inner));
                    if let Some(written) = &mut written {
                        written.inner[index] = inner;
                    }
                    State {
                        name,
                        relation: super::object::Relation::Object(inner),
                    }
                }
                Some(StateValue::Ingredients { items, .. }) => {
                    let items = file
                        .spans(*items)
                        .iter()
                        .enumerate()
                        .map(|(k, s)| {
                            let item = network.symbols.intern(source.slice(*s));
                            if let Some(written) = &mut written {
                                written.spans[items.start as usize + k] = item;
                            }
                            item
                        })
                        .collect();
                    State::ingredients(name, items)
                }
            });
        }
        network.objects.intern_parts(label, states)
    }
}
