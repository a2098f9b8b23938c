//! Conversions between the JSON records and the model. Labels, states and ingredients are
//! trimmed of surrounding spaces, as the text reader trims its fields, so a JSON file and its
//! text form read as the same model.

use super::records::*;
use crate::model::*;
use crate::source::{FileId, Span};

/// The model object of a `{label, states, ingredients, container}` record: `container: X` is the
/// state `in [X]` and `ingredients: [..]` the state `contains {..}`.
pub fn object_from_record(record: &ObjectRecord, network: &mut Network) -> ObjectId {
    let symbols = &mut network.symbols;
    let label = symbols.intern(record.label.trim());
    let mut states: Vec<State> = record
        .states
        .iter()
        .map(|s| state_from_text(s, symbols))
        .collect();
    if !record.ingredients.is_empty() {
        let items = record
            .ingredients
            .iter()
            .map(|i| symbols.intern(i.trim()))
            .collect();
        states.push(State::ingredients(symbols.intern("contains"), items));
    }
    if let Some(container) = &record.container {
        states.push(State {
            name: symbols.intern("in"),
            relation: Relation::Object(symbols.intern(container.trim())),
        });
    }
    network.objects.intern(Object::new(label, states))
}

/// A state written as text: `chopped`, `on [cutting board]` or `contains {egg,milk}`.
pub fn state_from_text(text: &str, symbols: &mut Interner) -> State {
    let text = text.trim();
    if let Some((name, rest)) = text.split_once(" [")
        && let Some(object) = rest.strip_suffix(']')
    {
        return State {
            name: symbols.intern(name.trim()),
            relation: Relation::Object(symbols.intern(object.trim())),
        };
    }
    if let Some((name, rest)) = text.split_once(" {")
        && let Some(items) = rest.strip_suffix('}')
    {
        let items = items
            .split(',')
            .map(str::trim)
            .filter(|i| !i.is_empty())
            .map(|i| symbols.intern(i))
            .collect();
        return State::ingredients(symbols.intern(name.trim()), items);
    }
    State::plain(symbols.intern(text))
}

fn origin(file: FileId) -> Origin {
    Origin {
        file,
        span: Span::default(),
        line: 1,
    }
}

fn unit_object(object: ObjectId, moves: Option<bool>) -> UnitObject {
    UnitObject {
        object,
        moves,
        category: None,
        goal: false,
        span: Span::default(),
    }
}

fn plain_motion(label: &str, network: &mut Network) -> Motion {
    let label = label.trim();
    let (label, composite) = match label.strip_suffix('*') {
        Some(base) => (base.trim_end(), true),
        None => (label, false),
    };
    Motion {
        label: network.symbols.intern(label),
        composite,
        times: MotionTimes::None,
        performer: None,
        rate: None,
        span: Span::default(),
    }
}

pub fn units_from_public(
    units: &[PublicUnit],
    file: FileId,
    network: &mut Network,
) -> Vec<FunctionalUnit> {
    units
        .iter()
        .map(|u| {
            let inputs = u
                .input_nodes
                .iter()
                .map(|o| unit_object(object_from_record(o, network), None))
                .collect();
            let outputs = u
                .output_nodes
                .iter()
                .map(|o| unit_object(object_from_record(o, network), None))
                .collect();
            FunctionalUnit {
                inputs,
                motion: plain_motion(&u.motion_node, network),
                outputs,
                origin: origin(file),
            }
        })
        .collect()
}

fn object_from_unit_record(
    record: &UnitObjectRecord,
    network: &mut Network,
) -> Result<UnitObject, String> {
    let symbols = &mut network.symbols;
    let label = symbols.intern(record.label.trim());
    let mut states = Vec::with_capacity(record.states.len());
    for state in &record.states {
        let name = symbols.intern(state.name.trim());
        states.push(match (&state.object, &state.ingredients) {
            (None, None) => State::plain(name),
            (Some(o), None) => State {
                name,
                relation: Relation::Object(symbols.intern(o.trim())),
            },
            (None, Some(items)) => State::ingredients(
                name,
                items.iter().map(|i| symbols.intern(i.trim())).collect(),
            ),
            (Some(_), Some(_)) => {
                return Err(format!(
                    "state `{}` of `{}` has both `object` and `ingredients`",
                    state.name, record.label
                ));
            }
        });
    }
    let object = network.objects.intern(Object::new(label, states));
    Ok(UnitObject {
        object,
        moves: record.moves,
        category: record.category,
        goal: record.goal,
        span: Span::default(),
    })
}

/// Model units from foon's own document.
pub fn units_from_document(
    document: &SubgraphDocument,
    file: FileId,
    network: &mut Network,
) -> Result<Vec<FunctionalUnit>, String> {
    document
        .units
        .iter()
        .enumerate()
        .map(|(index, record)| unit_from_record(record, index, file, network))
        .collect()
}

/// Record `index` (0-based) of a subgraph document as a unit of `network`, or why it is none.
pub fn unit_from_record(
    record: &UnitRecord,
    index: usize,
    file: FileId,
    network: &mut Network,
) -> Result<FunctionalUnit, String> {
    let inputs = record
        .inputs
        .iter()
        .map(|o| object_from_unit_record(o, network))
        .collect::<Result<Vec<_>, _>>()?;
    let outputs = record
        .outputs
        .iter()
        .map(|o| object_from_unit_record(o, network))
        .collect::<Result<Vec<_>, _>>()?;
    let m = &record.motion;
    let times = match &m.times {
        None => MotionTimes::None,
        Some(TimesRecord::Word(w)) if w.eq_ignore_ascii_case("assumed") => MotionTimes::Assumed,
        Some(TimesRecord::Word(w)) => {
            return Err(format!(
                "unit {}: times `{w}` is neither `assumed` nor a list of intervals",
                index + 1
            ));
        }
        Some(TimesRecord::Intervals(list)) => {
            MotionTimes::Intervals(list.iter().map(|[s, e]| (*s, *e)).collect())
        }
    };
    let performer = match m.performer.as_deref() {
        None => None,
        Some(p) if p.eq_ignore_ascii_case("robot") => Some(Performer::Robot),
        Some(p) if p.eq_ignore_ascii_case("human") => Some(Performer::Human),
        Some(p) => {
            return Err(format!(
                "unit {}: performer `{p}` is neither `robot` nor `human`",
                index + 1
            ));
        }
    };
    let motion = Motion {
        label: network.symbols.intern(m.label.trim()),
        composite: m.composite,
        times,
        performer,
        rate: m.rate.map(|r| r + 0.0), // `-0` is 0
        span: Span::default(),
    };
    let line = record.sources.first().map_or(1, |s| s.line);
    Ok(FunctionalUnit {
        inputs: inputs.into(),
        motion,
        outputs: outputs.into(),
        origin: Origin {
            file,
            span: Span::default(),
            line,
        },
    })
}

fn record_from_object(object: &UnitObject, network: &Network) -> UnitObjectRecord {
    let symbols = &network.symbols;
    let model = network.object(object.object);
    let mut states: Vec<StateRecord> = model
        .states
        .iter()
        .map(|s| {
            let name = symbols.resolve(s.name).to_string();
            match &s.relation {
                Relation::None => StateRecord {
                    name,
                    object: None,
                    ingredients: None,
                },
                Relation::Object(o) => StateRecord {
                    name,
                    object: Some(symbols.resolve(*o).to_string()),
                    ingredients: None,
                },
                Relation::Ingredients(items) => {
                    let mut names: Vec<String> = items
                        .iter()
                        .map(|i| symbols.resolve(*i).to_string())
                        .collect();
                    names.sort_unstable();
                    StateRecord {
                        name,
                        object: None,
                        ingredients: Some(names),
                    }
                }
            }
        })
        .collect();
    states.sort_by(|a, b| {
        (&a.name, &a.object, &a.ingredients).cmp(&(&b.name, &b.object, &b.ingredients))
    });
    UnitObjectRecord {
        label: symbols.resolve(model.label).to_string(),
        moves: object.moves,
        states,
        category: object.category,
        goal: object.goal,
    }
}

/// foon's subgraph document of `units`, each with the copies it was read from.
pub fn document_from_units<'a>(
    units: impl IntoIterator<Item = (&'a FunctionalUnit, Vec<SourceRecord>)>,
    network: &Network,
) -> SubgraphDocument {
    SubgraphDocument {
        format: SUBGRAPH_FORMAT.to_string(),
        version: 1,
        units: units
            .into_iter()
            .map(|(unit, sources)| unit_record(unit, sources, network))
            .collect(),
    }
}

/// One unit of foon's subgraph document.
pub fn unit_record(
    unit: &FunctionalUnit,
    sources: Vec<SourceRecord>,
    network: &Network,
) -> UnitRecord {
    let m = &unit.motion;
    let times = match &m.times {
        MotionTimes::None => None,
        MotionTimes::Assumed => Some(TimesRecord::Word("assumed".into())),
        MotionTimes::Intervals(list) => Some(TimesRecord::Intervals(
            list.iter().map(|&(s, e)| [s, e]).collect(),
        )),
    };
    UnitRecord {
        inputs: unit
            .inputs
            .iter()
            .map(|o| record_from_object(o, network))
            .collect(),
        motion: MotionRecord {
            label: network.symbols.resolve(m.label).to_string(),
            composite: m.composite,
            times,
            performer: m.performer.map(|p| match p {
                Performer::Robot => "robot".to_string(),
                Performer::Human => "human".to_string(),
            }),
            rate: m.rate,
        },
        outputs: unit
            .outputs
            .iter()
            .map(|o| record_from_object(o, network))
            .collect(),
        sources,
    }
}

fn foon_api_object(record: &FoonApiObject, network: &mut Network) -> UnitObject {
    let symbols = &mut network.symbols;
    let label = symbols.intern(record.object_label.trim());
    let mut states = Vec::with_capacity(record.object_states.len() + 1);
    let mut ingredients_placed = record.ingredients.is_empty();
    for state in &record.object_states {
        let name = symbols.intern(state.state_label.trim());
        let relation = match &state.relative_object {
            Some(o) => Relation::Object(symbols.intern(o.trim())),
            // foon_api moves `{a,b}` onto the object; give it back to its `contains` state.
            None if !ingredients_placed && state.state_label == "contains" => {
                ingredients_placed = true;
                let items = record
                    .ingredients
                    .iter()
                    .map(|i| symbols.intern(i.trim()))
                    .collect();
                states.push(State::ingredients(name, items));
                continue;
            }
            None => Relation::None,
        };
        states.push(State { name, relation });
    }
    if !ingredients_placed {
        let items = record
            .ingredients
            .iter()
            .map(|i| symbols.intern(i.trim()))
            .collect();
        states.push(State::ingredients(symbols.intern("contains"), items));
    }
    let moves = match &record.object_in_motion {
        Some(FoonApiId::Number(n)) => Some(*n != 0),
        Some(FoonApiId::Text(t)) if t == "1" => Some(true),
        Some(FoonApiId::Text(t)) if t == "0" => Some(false),
        _ => None,
    };
    unit_object(network.objects.intern(Object::new(label, states)), moves)
}

/// `m:ss` or `h:mm:ss` in seconds.
fn seconds(text: &str) -> Option<u32> {
    let parts: Vec<u32> = text
        .split(':')
        .map(|p| p.trim().parse().ok())
        .collect::<Option<_>>()?;
    (2..=3)
        .contains(&parts.len())
        .then(|| parts.iter().fold(0, |acc, p| acc * 60 + p))
}

pub fn units_from_foon_api(
    document: &FoonApiDocument,
    file: FileId,
    network: &mut Network,
) -> Vec<FunctionalUnit> {
    document
        .functional_units
        .iter()
        .map(|u| {
            let inputs = u
                .input_nodes
                .iter()
                .map(|o| foon_api_object(o, network))
                .collect();
            let outputs = u
                .output_nodes
                .iter()
                .map(|o| foon_api_object(o, network))
                .collect();
            let m = &u.motion_node;
            let mut motion = plain_motion(&m.motion_label, network);
            motion.times = match (m.start_time.as_deref(), m.end_time.as_deref()) {
                (Some(s), Some(e))
                    if s.eq_ignore_ascii_case("assumed") && e.eq_ignore_ascii_case("assumed") =>
                {
                    MotionTimes::Assumed
                }
                (Some(s), Some(e)) => match (seconds(s), seconds(e)) {
                    (Some(s), Some(e)) => MotionTimes::Intervals(smallvec::smallvec![(s, e)]),
                    _ => MotionTimes::None,
                },
                _ => MotionTimes::None,
            };
            motion.performer =
                m.robot_type
                    .as_deref()
                    .and_then(|r| match r.to_ascii_lowercase().as_str() {
                        "robot" => Some(Performer::Robot),
                        "human" => Some(Performer::Human),
                        _ => None,
                    });
            motion.rate = m.weight_success.map(|r| r + 0.0);
            FunctionalUnit {
                inputs,
                motion,
                outputs,
                origin: origin(file),
            }
        })
        .collect()
}
