//! Model units as FOON text, in the label dialect: `O⇥label⇥flag`, `S⇥state`, `M⇥label⇥<s,e>`.
//! States are written in alphabetical order (the model keeps them as a set).

use crate::model::{FunctionalUnit, MotionTimes, Network, Relation, UnitObject};
use crate::syntax::printer::clock;
use std::fmt::Write;

/// Appends one unit, preceded by its comment lines (e.g. `# from: file:line`), closed by `//`.
pub fn write_unit(out: &mut String, unit: &FunctionalUnit, network: &Network, comments: &[String]) {
    write_unit_cached(out, unit, network, comments, &mut StateCache::default());
}

/// The state lines of each object, rendered once: networks repeat objects across many units.
/// A map, not a table of every object: a part of a large network sees few of its objects.
/// The lines live one after another in one buffer: no allocation per object.
#[derive(Default)]
pub struct StateCache {
    /// Object id -> where its lines are in `text`.
    lines: rustc_hash::FxHashMap<u32, (u32, u32)>,
    text: String,
}

/// [`write_unit`] with a cache of rendered state lines shared across calls.
pub fn write_unit_cached(
    out: &mut String,
    unit: &FunctionalUnit,
    network: &Network,
    comments: &[String],
    cache: &mut StateCache,
) {
    for comment in comments {
        write_comment(out, comment);
    }
    for object in &unit.inputs {
        write_object(out, object, network, cache);
    }
    let m = &unit.motion;
    out.push_str("M\t");
    out.push_str(network.symbols.resolve(m.label));
    if m.composite {
        out.push('*');
    }
    match &m.times {
        MotionTimes::None => {}
        MotionTimes::Assumed => out.push_str("\t<Assumed>"),
        MotionTimes::Intervals(list) => {
            out.push_str("\t<");
            if let [(s, e)] = list.as_slice() {
                let _ = write!(out, "{},{}", clock(*s), clock(*e));
            } else {
                for (i, (s, e)) in list.iter().enumerate() {
                    let _ = write!(
                        out,
                        "{}{}-{}",
                        if i == 0 { "" } else { "," },
                        clock(*s),
                        clock(*e)
                    );
                }
            }
            out.push('>');
        }
    }
    if let Some(p) = m.performer {
        out.push_str(match p {
            crate::model::Performer::Robot => "\tRobot",
            crate::model::Performer::Human => "\tHuman",
        });
        if let Some(rate) = m.rate {
            let _ = write!(out, "\t{rate}");
        }
    }
    out.push('\n');
    for object in &unit.outputs {
        write_object(out, object, network, cache);
    }
    out.push_str("//\n");
}

/// `# comment`, with control characters escaped (`\n`, `\u{1b}`): a file name holding a line
/// break must not start a FOON line of its own.
fn write_comment(out: &mut String, comment: &str) {
    out.push_str("# ");
    for c in comment.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out.push('\n');
}

fn write_object(out: &mut String, object: &UnitObject, network: &Network, cache: &mut StateCache) {
    let symbols = &network.symbols;
    let model = network.object(object.object);
    out.push_str("O\t");
    out.push_str(symbols.resolve(model.label));
    if let Some(moves) = object.moves {
        out.push_str(if moves { "\t1" } else { "\t0" });
    }
    if let Some(category) = object.category
        && object.moves.is_some()
    {
        let _ = write!(out, "\t{category}");
    }
    if object.goal {
        out.push_str("\t!");
    }
    out.push('\n');
    if model.states.is_empty() {
        return;
    }
    let StateCache { lines, text } = cache;
    let &mut (start, end) = lines.entry(object.object.0).or_insert_with(|| {
        let start = text.len();
        state_lines(model, network, text);
        // Rendered text past 4 GB is not cached (the cache then holds only what fits).
        match (u32::try_from(start), u32::try_from(text.len())) {
            (Ok(start), Ok(end)) => (start, end),
            _ => (0, 0),
        }
    });
    if start == end {
        // Not cached: rendered again, straight into the output.
        state_lines(model, network, out);
    } else {
        out.push_str(&text[start as usize..end as usize]);
    }
}

/// Appends the `S⇥state` lines of an object, in alphabetical order: written in the model's
/// order straight into `out`, then, only if that is not already the order, sorted as ranges of
/// what was written (a merged network renders millions of objects, most with one state).
fn state_lines(model: &crate::model::Object, network: &Network, out: &mut String) {
    let symbols = &network.symbols;
    let base = out.len();
    // Each line's content (without `S⇥` and the newline), as a range of `out`.
    let mut ranges: smallvec::SmallVec<[(usize, usize); 8]> = smallvec::SmallVec::new();
    for state in model.states.iter() {
        out.push_str("S\t");
        let start = out.len();
        out.push_str(symbols.resolve(state.name));
        match &state.relation {
            Relation::None => {}
            Relation::Object(o) => {
                out.push_str("\t[");
                out.push_str(symbols.resolve(*o));
                out.push(']');
            }
            Relation::Ingredients(items) => {
                let mut names: smallvec::SmallVec<[&str; 8]> =
                    items.iter().map(|i| symbols.resolve(*i)).collect();
                names.sort_unstable();
                out.push_str("\t{");
                for (i, name) in names.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    out.push_str(name);
                }
                out.push('}');
            }
        }
        ranges.push((start, out.len()));
        out.push('\n');
    }
    let text = |&(start, end): &(usize, usize)| &out[start..end];
    if ranges.windows(2).all(|w| text(&w[0]) <= text(&w[1])) {
        return;
    }
    ranges.sort_unstable_by(|a, b| text(a).cmp(text(b)));
    let written = out.split_off(base);
    for (start, end) in ranges {
        out.push_str("S\t");
        out.push_str(&written[start - base..end - base]);
        out.push('\n');
    }
}

/// A whole network or subgraph: header comments, a leading `//`, then the units.
pub fn write_units<'a>(
    header: &[String],
    units: impl IntoIterator<Item = (&'a FunctionalUnit, Vec<String>)>,
    network: &Network,
) -> String {
    let mut out = String::new();
    for line in header {
        write_comment(&mut out, line);
    }
    out.push_str("//\n");
    let mut cache = StateCache::default();
    for (unit, comments) in units {
        write_unit_cached(&mut out, unit, network, &comments, &mut cache);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::{FileId, Source};

    fn rendered(text: &str) -> String {
        let source = Source::new("t.txt", text);
        let parsed = crate::syntax::parse(&source, FileId(0));
        let mut network = Network::default();
        crate::model::lower_file(&parsed.file, &source, FileId(0), &mut network);
        let mut cache = StateCache::default();
        let mut out = String::new();
        for unit in &network.units {
            write_unit_cached(&mut out, unit, &network, &[], &mut cache);
        }
        out
    }

    /// States come out in alphabetical order of their lines, a name before the same name with
    /// a value (`in` < `in⇥[bowl]`, though `⇥` sorts before the newline), items sorted; the
    /// cached rendering of a repeated object is the same text.
    #[test]
    fn states_are_written_in_alphabetical_order() {
        let unit = "O\tegg\t1\nS\twhole\nS\tin\t[bowl]\nS\tin\nS\tcontains\t{b,a}\nM\tcrack\nO\tegg\t1\nS\tcracked\n//\n";
        let twice = format!("{unit}{unit}");
        let expected = "O\tegg\t1\nS\tcontains\t{a,b}\nS\tin\nS\tin\t[bowl]\nS\twhole\nM\tcrack\nO\tegg\t1\nS\tcracked\n//\n";
        assert_eq!(rendered(unit), expected);
        assert_eq!(rendered(&twice), format!("{expected}{expected}"));
    }
}
