//! Object rules: the states of one object, and repeated objects in one unit.

use super::FileInput;
use crate::diagnostic::{Diagnostic, Edit, Fix};
use crate::rule::declare_rule;
use crate::source::Span;
use crate::syntax::ast::{LineKind, ObjectSyntax, StateLine, StateValue};
use rustc_hash::FxHashMap;

/// Plain states that exclude each other on one object.
const OPPOSITES: &[(&str, &str)] = &[
    ("on", "off"),
    ("raw", "cooked"),
    ("clean", "dirty"),
    ("empty", "full"),
];

pub fn check(input: &FileInput, out: &mut Vec<Diagnostic>) {
    check_with(input, out, true)
}

/// [`check`], with `shortcut` off only in the test that the shortcut changes nothing.
fn check_with(input: &FileInput, out: &mut Vec<Diagnostic>, shortcut: bool) {
    // F404 once per distinct list and file: the list as written, and its finding.
    let mut lists: Lists = FxHashMap::default();
    let mut verdicts = vec![Verdict::Unknown; input.network.objects.len()];
    for (unit, model) in input.syntax.units.iter().zip(input.units) {
        let model = model.map(|i| &input.network.units[i]);
        for (objects, lowered) in [
            (unit.inputs.as_slice(), model.map(|u| &u.inputs)),
            (unit.outputs.as_slice(), model.map(|u| &u.outputs)),
        ] {
            // Lowering skips objects it cannot read; only a full list lines up with the syntax.
            let lowered = lowered.filter(|l| l.len() == objects.len());
            for (k, object) in objects.iter().enumerate() {
                match lowered.map(|l| l[k].object) {
                    Some(id) if shortcut && states_are_sound(input, object, id, &mut verdicts) => {
                        check_ingredient_lists(input, object, &mut lists, out)
                    }
                    _ => check_state_conflicts(input, object, &mut lists, out),
                }
            }
        }
    }
    check_duplicate_objects(input, out);
}

/// What the states of a hash-consed object show, worked out once per object.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Unknown,
    /// No two states conflict (F402) or contradict each other (F403).
    Sound,
    Conflicting,
}

/// Whether [`check_state_conflicts`] would find nothing in this occurrence of object `id`: its state lines
/// are as many as the object's distinct states (so none repeats, F401), and the object's state
/// set has no conflict or contradiction (decided once per object, not once per occurrence).
fn states_are_sound(
    input: &FileInput,
    object: &ObjectSyntax,
    id: crate::model::ObjectId,
    verdicts: &mut [Verdict],
) -> bool {
    let lines = &input.syntax.lines;
    let named = object
        .states
        .iter()
        .filter(|&&i| matches!(&lines[i].kind, LineKind::State(s) if s.name.is_some()))
        .count();
    let model = input.network.object(id);
    if named != model.states.len() {
        return false;
    }
    let Some(verdict) = verdicts.get_mut(id.0 as usize) else {
        return false;
    };
    if *verdict == Verdict::Unknown {
        *verdict = model_verdict(model, &input.network.symbols);
    }
    *verdict == Verdict::Sound
}

/// F402 and F403 on an object's sorted, distinct states.
fn model_verdict(object: &crate::model::Object, symbols: &crate::model::Interner) -> Verdict {
    use crate::model::Relation;
    let states = &object.states;
    // Sorted by name, so two valued states of one name are neighbours.
    let valued_twice = states.windows(2).any(|w| {
        w[0].name == w[1].name && w[0].relation != Relation::None && w[1].relation != Relation::None
    });
    let plain = |name: &str| {
        states
            .iter()
            .any(|s| s.relation == Relation::None && symbols.resolve(s.name) == name)
    };
    let contains = states
        .iter()
        .any(|s| matches!(s.relation, Relation::Ingredients(_)));
    let contradiction =
        (contains && plain("empty")) || OPPOSITES.iter().any(|(a, b)| plain(a) && plain(b));
    if valued_twice || contradiction {
        Verdict::Conflicting
    } else {
        Verdict::Sound
    }
}

/// The ingredient lists of a file that have a repeat, as written, each with the index of its
/// F404 finding.
type Lists<'a> = FxHashMap<&'a str, usize>;

/// F404 on each ingredient list of an object.
fn check_ingredient_lists<'a>(
    input: &FileInput<'a>,
    object: &ObjectSyntax,
    lists: &mut Lists<'a>,
    out: &mut Vec<Diagnostic>,
) {
    for &index in &object.states {
        if let LineKind::State(state) = &input.syntax.lines[index].kind
            && state.name.is_some()
        {
            check_ingredients(input, state, lists, out);
        }
    }
}

/// A state as compared here: its name and its value's canonical text.
struct StateView<'a> {
    span: Span,
    name: &'a str,
    value: Option<Value<'a>>,
}

#[derive(PartialEq, Eq, Hash, Clone)]
enum Value<'a> {
    Object(&'a str),
    Ingredients(Vec<&'a str>),
}

/// Lists up to this long are checked by direct comparison, longer ones through a hash map.
const SMALL: usize = 16;

/// F401–F403 (and F404 on each ingredient list) on one occurrence of an object. Runs only for
/// objects [`states_are_sound`] cannot clear, so nothing else may be checked here: a rule about
/// every object goes in [`check_with`]'s loop (a test compares the result with and without the
/// shortcut, which a rule added here fails).
fn check_state_conflicts<'a>(
    input: &FileInput<'a>,
    object: &ObjectSyntax,
    lists: &mut Lists<'a>,
    out: &mut Vec<Diagnostic>,
) {
    let lines = &input.syntax.lines;
    let mut states: Vec<StateView> = Vec::with_capacity(object.states.len());
    // Index maps for objects with many states, so that even thousands are checked in linear
    // time; a few states are compared directly (cheaper than hashing).
    let indexed = object.states.len() > SMALL;
    let mut seen: FxHashMap<(&str, Option<Value>), usize> = FxHashMap::default();
    let mut with_value: FxHashMap<&str, usize> = FxHashMap::default();
    for &index in &object.states {
        let LineKind::State(state) = &lines[index].kind else {
            continue;
        };
        let Some(name) = state.name else { continue };
        check_ingredients(input, state, lists, out);
        let value = match &state.value {
            Some(StateValue::Object { inner, .. }) => Some(Value::Object(input.text(*inner))),
            Some(StateValue::Ingredients { items, .. }) => {
                let mut names: Vec<&str> = input
                    .syntax
                    .spans(*items)
                    .iter()
                    .map(|s| input.text(*s))
                    .collect();
                names.sort_unstable();
                names.dedup();
                Some(Value::Ingredients(names))
            }
            _ => None,
        };
        let view = StateView {
            span: lines[index].span,
            name: input.text(name),
            value,
        };
        let same = if indexed {
            seen.get(&(view.name, view.value.clone()))
                .map(|&i| &states[i])
        } else {
            states
                .iter()
                .find(|s| s.name == view.name && s.value == view.value)
        };
        if let Some(first) = same {
            out.push(
                input
                    .diagnostic(&F401, view.span, format!("duplicate state `{}`", view.name))
                    .with_label("listed again")
                    .with_secondary(input.file, first.span, "first listed here")
                    .with_help("delete this line")
                    .with_fix(Fix::safe(
                        "delete the repeated state line",
                        vec![Edit::replace(input.whole_lines(view.span), "")],
                    )),
            );
            continue;
        }
        let first_with_value = match (&view.value, indexed) {
            (None, _) => None,
            (Some(_), true) => with_value.get(view.name).map(|&i| &states[i]),
            (Some(_), false) => states
                .iter()
                .find(|s| s.name == view.name && s.value.is_some()),
        };
        if let Some(first) = first_with_value {
            out.push(
                input
                    .diagnostic(
                        &F402,
                        view.span,
                        format!("`{}` twice with different targets", view.name),
                    )
                    .with_label("second target")
                    .with_secondary(input.file, first.span, "first target")
                    .with_note("an object has one value per relation")
                    .with_help("keep the one that is true after this step"),
            );
        }
        if indexed {
            seen.insert((view.name, view.value.clone()), states.len());
            if view.value.is_some() {
                with_value.entry(view.name).or_insert(states.len());
            }
        }
        states.push(view);
    }
    check_contradictions(input, &states, out);
}

fn check_contradictions(input: &FileInput, states: &[StateView], out: &mut Vec<Diagnostic>) {
    // Most objects have none of the states concerned: one pass decides that.
    let concerned =
        |name: &str| name == "empty" || OPPOSITES.iter().any(|(a, b)| *a == name || *b == name);
    if !states
        .iter()
        .any(|s| s.value.is_none() && concerned(s.name))
    {
        return;
    }
    let plain = |name: &str| states.iter().find(|s| s.value.is_none() && s.name == name);
    if let Some(empty) = plain("empty")
        && let Some(contains) = states
            .iter()
            .find(|s| matches!(s.value, Some(Value::Ingredients(_))))
    {
        out.push(
            input
                .diagnostic(&F403, empty.span, "`empty` together with `contains`")
                .with_label("empty")
                .with_secondary(input.file, contains.span, "but contains this")
                .with_help("delete `empty`, or the `contains` line"),
        );
    }
    for (a, b) in OPPOSITES {
        if let (Some(first), Some(second)) = (plain(a), plain(b)) {
            let (first, second) = if first.span < second.span {
                (first, second)
            } else {
                (second, first)
            };
            out.push(
                input
                    .diagnostic(
                        &F403,
                        second.span,
                        format!("`{}` together with `{}`", second.name, first.name),
                    )
                    .with_label("contradicts")
                    .with_secondary(input.file, first.span, "this state")
                    .with_help("keep the state that holds after this step"),
            );
        }
    }
}

/// F404: an ingredient list that names an ingredient twice. Reported once per distinct list and
/// file (a merged network repeats one recipe's list in every unit that uses it): at the first
/// list, with the file's other copies of the same list as secondary labels.
fn check_ingredients<'a>(
    input: &FileInput<'a>,
    state: &StateLine,
    lists: &mut Lists<'a>,
    out: &mut Vec<Diagnostic>,
) {
    let Some(StateValue::Ingredients { items, span }) = &state.value else {
        return;
    };
    let items = input.syntax.spans(*items);
    let mut first_of: FxHashMap<&str, Span> = FxHashMap::default();
    // (repeat, first) of each repeated item.
    let mut repeats: Vec<(Span, Span)> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let name = input.text(*item);
        let first = if items.len() > SMALL {
            first_of.get(name).copied().or_else(|| {
                first_of.insert(name, *item);
                None
            })
        } else {
            // Lengths first: most items differ in length, and then no text is compared.
            items[..i]
                .iter()
                .find(|s| s.len() == item.len() && input.text(**s) == name)
                .copied()
        };
        if let Some(first) = first {
            repeats.push((*item, first));
        }
    }
    let Some(&(repeat, first)) = repeats.first() else {
        return;
    };
    // Each repeat with the comma before it (a repeat is never the first item).
    // `repeats` is in list order: one walk over both.
    let mut edits = Vec::with_capacity(repeats.len());
    let mut next = repeats.iter().map(|(r, _)| r.start).peekable();
    for (i, item) in items.iter().enumerate().skip(1) {
        if next.next_if_eq(&item.start).is_some() {
            edits.push(Edit::replace(
                Span::new(items[i - 1].end as usize, item.end as usize),
                "",
            ));
        }
    }
    let list = input.text(*span);
    if let Some(&index) = lists.get(list) {
        if let Some(d) = out.get_mut(index) {
            d.secondary.push(crate::diagnostic::Label {
                file: input.file,
                span: *span,
                message: "the same list again".into(),
            });
            // One fix for every copy, as one finding stands for them all.
            if let Some(fix) = &mut d.fix {
                fix.edits.extend(edits);
            }
        }
        return;
    }
    let name = input.text(repeat);
    let mut d = input
        .diagnostic(&F404, repeat, format!("ingredient `{name}` listed twice"))
        .with_label("again")
        .with_secondary(input.file, first, "first here");
    if repeats.len() > 1 {
        let names: Vec<String> = repeats
            .iter()
            .map(|(r, _)| format!("`{}`", input.text(*r)))
            .collect();
        d = d.with_note(format!("repeated in this list: {}", names.join(", ")));
    }
    lists.insert(list, out.len());
    let fix = Fix::safe("delete the repeats", edits);
    out.push(d.with_help("delete the repeat").with_fix(fix));
}

fn check_duplicate_objects(input: &FileInput, out: &mut Vec<Diagnostic>) {
    for unit in input.model_units() {
        for list in [&unit.inputs, &unit.outputs] {
            let mut first_of: FxHashMap<crate::model::ObjectId, &crate::model::UnitObject> =
                FxHashMap::default();
            for (i, object) in list.iter().enumerate() {
                let first = if list.len() > SMALL {
                    first_of.get(&object.object).copied().or_else(|| {
                        first_of.insert(object.object, object);
                        None
                    })
                } else {
                    list[..i].iter().find(|o| o.object == object.object)
                };
                if let Some(first) = first {
                    let side = if std::ptr::eq(list, &unit.inputs) {
                        "inputs"
                    } else {
                        "outputs"
                    };
                    out.push(
                        input
                            .diagnostic(
                                &F405,
                                object.span,
                                format!(
                                    "`{}` twice among the {side}",
                                    input.network.describe(object.object)
                                ),
                            )
                            .with_label("same label and states")
                            .with_secondary(input.file, first.span, "first here")
                            .with_help("delete the copy, or annotate how the two differ"),
                    );
                }
            }
        }
    }
}

// The rules reported here.

declare_rule! {
    F401 {
        name: "duplicate-state",
        family: Objects,
        severity: Warning,
        fix: Safe,
        summary: "An object lists the same state twice.",
        explanation: "The state set is the same with one copy; the second is a slip that hides which state was meant.",
        bad: "O\tonion\t1\nS\tchopped\nS\tchopped\n",
        good: "O\tonion\t1\nS\tchopped\n",
    }
}

declare_rule! {
    F402 {
        name: "conflicting-relation",
        family: Objects,
        severity: Error,
        fix: None,
        summary: "An object has the same relation twice with different targets (`in [bowl]` and `in [pot]`).",
        explanation: "An object is in one container at a time; two targets mean one of them is stale.",
        bad: "O\tegg\t0\nS\tin\t[bowl]\nS\tin\t[pan]\n",
        good: "O\tegg\t0\nS\tin\t[pan]\n",
    }
}

declare_rule! {
    F403 {
        name: "contradictory-states",
        family: Objects,
        severity: Error,
        fix: None,
        summary: "An object has states that cannot hold together: `empty` with `contains {..}`, or `on` with `off`.",
        explanation: "Contradictory states make the object unmatchable: no kitchen item and no other unit's output will equal it.",
        bad: "O\tbowl\t0\nS\tempty\nS\tcontains\t{flour}\n",
        good: "O\tbowl\t0\nS\tcontains\t{flour}\n",
    }
}

declare_rule! {
    F404 {
        name: "repeated-ingredient",
        family: Objects,
        severity: Warning,
        fix: Safe,
        summary: "An ingredient list names the same ingredient twice (reported once per distinct list and file).",
        explanation: "Ingredient lists are sets; the repeat is dropped by merging and usually hides a different ingredient that was meant. A list copied into many units (as merged networks do) is reported once per file, at its first copy, with the other copies as secondary labels.",
        bad: "O\tbowl\t0\nS\tcontains\t{egg,milk,egg}\n",
        good: "O\tbowl\t0\nS\tcontains\t{egg,milk}\n",
    }
}

declare_rule! {
    F405 {
        name: "duplicate-object",
        family: Objects,
        severity: Warning,
        fix: None,
        summary: "The same object (label and states) is listed twice among a unit's inputs or outputs, or twice in a kitchen or goal list.",
        explanation: "Usually a copy-and-paste slip; if two such objects are meant, annotate how they differ. In a kitchen or goal list, two items are the same object when `foon plan` reads them so: the same label and the same set of states, with `ingredients` as `contains {…}` and `container` as `in […]`, surrounding spaces and the order of states aside.",
        bad: "O\tegg\t1\nS\twhole\nO\tegg\t1\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\n",
        good: "O\tegg\t1\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\n",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Network, lower_file};
    use crate::source::{FileId, Source};

    /// What `check_with` reports on `text` with and without the sound-object shortcut.
    fn both_ways(text: &str) -> (Vec<Diagnostic>, Vec<Diagnostic>) {
        let source = Source::new("t.txt", text);
        let file = FileId(0);
        let parsed = crate::syntax::parse(&source, file);
        let mut network = Network::new();
        let units = lower_file(&parsed.file, &source, file, &mut network);
        let input = FileInput {
            file,
            source: &source,
            syntax: &parsed.file,
            network: &network,
            units: &units,
            notation: crate::syntax::clock::Notation::of(&parsed.file),
        };
        let (mut fast, mut slow) = (Vec::new(), Vec::new());
        check_with(&input, &mut fast, true);
        check_with(&input, &mut slow, false);
        (fast, slow)
    }

    /// Trap: the shortcut skips [`check_state_conflicts`] for sound objects, so a rule put there
    /// would only run on objects that already have an F401–F403 problem. On every rule example
    /// and on objects that repeat (so the per-object verdict is reused), both ways agree.
    #[test]
    fn the_sound_object_shortcut_changes_no_finding() {
        let unit = "O\tbowl\t1\nS\tclean\nS\tcontains\t{egg,milk,egg}\nO\tegg\t0\nS\tin\t[bowl]\nS\tin\t[bowl]\n\
                    M\tmix\nO\tbowl\t1\nS\tclean\nS\tcontains\t{egg,milk,egg}\nS\tdirty\nS\tclean\n//\n";
        let mut inputs = vec![unit.repeat(3)];
        for rule in crate::lint::registry::RULES {
            inputs.push(rule.bad.to_string());
            inputs.push(rule.good.to_string());
        }
        let mut shortcut_taken = false;
        for text in &inputs {
            let (fast, slow) = both_ways(text);
            assert_eq!(fast, slow, "{text:?}");
            shortcut_taken |= !fast.is_empty();
        }
        assert!(shortcut_taken, "the inputs have object findings");
    }
}
