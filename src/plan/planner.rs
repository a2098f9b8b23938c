//! A planner: a network, its kitchen and rates, owned together so that goals can be interned
//! before the planning graph borrows the network.

use super::{Problem, Reach};
use crate::json::ObjectRecord;
use crate::model::{Network, ObjectId};
use crate::motions::RateTable;
use crate::source::FileId;

pub struct Planner {
    pub network: Network,
    pub kitchen: Vec<ObjectId>,
    pub rates: Option<RateTable>,
    /// File names by [`FileId`], for provenance in explanations and JSON.
    pub names: Vec<String>,
}

impl Planner {
    pub fn new(
        mut network: Network,
        names: Vec<String>,
        kitchen: &[ObjectRecord],
        rates: Option<RateTable>,
    ) -> Planner {
        let kitchen = kitchen
            .iter()
            .map(|k| super::intern_record(&mut network, k))
            .collect();
        Planner {
            network,
            kitchen,
            rates,
            names,
        }
    }

    /// The object of a goal record (interned, so it has an id even if the network lacks it).
    pub fn intern(&mut self, goal: &ObjectRecord) -> ObjectId {
        super::intern_record(&mut self.network, goal)
    }

    pub fn problem(&self) -> Problem<'_> {
        Problem::new(&self.network, &self.kitchen)
    }

    pub fn name(&self, file: FileId) -> String {
        file_name(&self.names, file)
    }

    /// The planning graph and its fixpoint.
    pub fn prepare(&self) -> (Problem<'_>, Reach) {
        let problem = self.problem();
        let reach = Reach::compute(&problem);
        (problem, reach)
    }
}

/// The name of `file` in `names` (by [`FileId`]), or `file N` when it has none.
pub fn file_name(names: &[String], file: FileId) -> String {
    names
        .get(file.0 as usize)
        .cloned()
        .unwrap_or_else(|| format!("file {}", file.0))
}

/// The command line options that select exactly this object as a goal.
pub fn goal_arguments(network: &Network, object: ObjectId) -> String {
    use crate::model::Relation;
    let quote = |s: &str| {
        if s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.,/".contains(c))
        {
            s.to_string()
        } else {
            format!("'{}'", s.replace('\'', "'\\''"))
        }
    };
    let o = network.object(object);
    let symbols = &network.symbols;
    let mut args = format!("--goal {}", quote(symbols.resolve(o.label)));
    for state in o.states.iter() {
        let name = symbols.resolve(state.name);
        match &state.relation {
            Relation::None => args.push_str(&format!(" --state {}", quote(name))),
            Relation::Object(c) if name == "in" => {
                args.push_str(&format!(" --container {}", quote(symbols.resolve(*c))))
            }
            Relation::Object(c) => args.push_str(&format!(
                " --state {}",
                quote(&format!("{name} [{}]", symbols.resolve(*c)))
            )),
            Relation::Ingredients(items) if name == "contains" => {
                let mut names: Vec<&str> = items.iter().map(|i| symbols.resolve(*i)).collect();
                names.sort_unstable();
                for i in names {
                    args.push_str(&format!(" --ingredient {}", quote(i)));
                }
            }
            Relation::Ingredients(items) => {
                let mut names: Vec<&str> = items.iter().map(|i| symbols.resolve(*i)).collect();
                names.sort_unstable();
                args.push_str(&format!(
                    " --state {}",
                    quote(&format!("{name} {{{}}}", names.join(",")))
                ));
            }
        }
    }
    args
}
