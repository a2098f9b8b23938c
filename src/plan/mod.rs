//! `foon plan`: task trees a robot can execute. Pipeline: [`problem`] (the AND/OR graph, the
//! kitchen and the container rule) → [`problem::Reach`] (the kitchen's fixpoint) → a search
//! ([`search`] for the seed's four, [`optimal`] for the least-cost plan) → an ordered plan, or
//! [`explain`] when none exists.

pub mod chain;
pub mod embedded;
pub mod explain;
mod goals;
pub mod minimal;
pub mod optimal;
pub mod output;
pub mod planner;
pub mod problem;
pub mod search;
pub mod skipped;

pub use optimal::Cost;
pub use problem::{Problem, Reach};

use crate::json::ObjectRecord;
use crate::model::{Network, Object, ObjectId};
use crate::motions::RateTable;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    Bfs,
    Ids,
    SuccessRate,
    FewestInputs,
    Optimal,
    Minimal,
}

impl Algorithm {
    pub const ALL: [Algorithm; 6] = [
        Algorithm::Bfs,
        Algorithm::Ids,
        Algorithm::SuccessRate,
        Algorithm::FewestInputs,
        Algorithm::Optimal,
        Algorithm::Minimal,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Bfs => "bfs",
            Algorithm::Ids => "ids",
            Algorithm::SuccessRate => "success-rate",
            Algorithm::FewestInputs => "fewest-inputs",
            Algorithm::Optimal => "optimal",
            Algorithm::Minimal => "minimal",
        }
    }

    pub fn needs_rates(self, cost: Cost) -> bool {
        self == Algorithm::SuccessRate
            || (matches!(self, Algorithm::Optimal | Algorithm::Minimal) && cost == Cost::Success)
    }
}

/// A plan: steps (indices into [`Problem::steps`]) in execution order.
#[derive(Debug, Clone)]
pub struct Plan {
    pub algorithm: Algorithm,
    pub goal: ObjectId,
    pub steps: Vec<u32>,
    /// Longest chain of units from the kitchen to the goal (for `ids`: the limit reached).
    pub depth: u32,
    /// Tree cost under the requested cost model.
    pub cost: f64,
    /// The sum of the distinct units' weights under the cost model: the number of units, or
    /// −ln of the product of their success rates (what `minimal` minimises).
    pub distinct_cost: f64,
    /// For `minimal`: whether `distinct_cost` is proven least, and the proven lower bound.
    pub optimality: Option<Optimality>,
    /// The cost model `cost` and `distinct_cost` were measured with.
    pub cost_model: Cost,
    /// Distinct kitchen items the plan uses.
    pub kitchen_items: usize,
    /// Product of the success rates of its units; `None` when a motion has no rate.
    pub success: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Optimality {
    /// No plan has a lower `distinct_cost`.
    pub proven: bool,
    /// No plan has a `distinct_cost` below this (equal to it when proven).
    pub lower_bound: f64,
}

/// How to plan: the cost model, the rates, file names for provenance, the time budget of
/// `minimal`, and the units skipped for lint errors (for explanations).
pub struct Settings<'a> {
    pub cost: Cost,
    pub rates: Option<&'a RateTable>,
    pub names: &'a dyn Fn(crate::source::FileId) -> String,
    pub time_limit: Option<std::time::Duration>,
    pub skipped: &'a [explain::SkippedUnit],
}

#[derive(Debug, Clone)]
pub enum Outcome {
    Plan(Plan),
    NoPlan(explain::Explanation),
}

/// Plans `goal` with one algorithm. The goal must be an object of the network (see
/// [`resolve_goal`]).
pub fn plan(
    problem: &Problem,
    reach: &Reach,
    goal: ObjectId,
    algorithm: Algorithm,
    cost: Cost,
    rates: Option<&RateTable>,
    names: &dyn Fn(crate::source::FileId) -> String,
) -> Outcome {
    let settings = Settings {
        cost,
        rates,
        names,
        time_limit: None,
        skipped: &[],
    };
    plan_with(problem, reach, goal, algorithm, &settings)
}

/// The choices of one of the searches (not `minimal`); `None` when `optimal` finds the goal
/// only through unrated units under `--cost success`.
fn search_choices(
    problem: &Problem,
    reach: &Reach,
    goal: ObjectId,
    algorithm: Algorithm,
    cost: Cost,
    rates: Option<&RateTable>,
) -> Option<(search::Choices, Option<u32>)> {
    let heuristic = |h| search::backward(problem, reach, goal, h, rates);
    Some(match algorithm {
        Algorithm::Bfs => (heuristic(search::Heuristic::First), None),
        Algorithm::SuccessRate => (heuristic(search::Heuristic::SuccessRate), None),
        Algorithm::FewestInputs => (heuristic(search::Heuristic::FewestInputs), None),
        Algorithm::Ids => {
            let (choices, limit) = search::iterative_deepening(problem, reach, goal);
            (choices, Some(limit))
        }
        Algorithm::Optimal | Algorithm::Minimal => {
            let solved = optimal::solve_until(problem, cost, rates, Some(goal));
            if !solved.cost[goal.0 as usize].is_finite() {
                return None;
            }
            (solved.choices(problem, goal), None)
        }
    })
}

/// [`plan`] with every setting.
pub fn plan_with(
    problem: &Problem,
    reach: &Reach,
    goal: ObjectId,
    algorithm: Algorithm,
    settings: &Settings,
) -> Outcome {
    let (cost, rates) = (settings.cost, settings.rates);
    if !reach.reachable(goal) {
        return Outcome::NoPlan(explain::explain_with_skipped(
            problem,
            reach,
            goal,
            settings.names,
            settings.skipped,
        ));
    }
    let unrated = || {
        Outcome::NoPlan(explain::Explanation {
            note: Some(
                "the goal can be made, but only through units whose motion has no success rate: \
                 give those motions rates, or plan with `--cost steps`"
                    .into(),
            ),
            ..explain::Explanation::default()
        })
    };
    let mut optimality = None;
    let (choices, ids_depth) = if algorithm == Algorithm::Minimal {
        // The other searches' plans are the first upper bounds.
        let started = std::time::Instant::now();
        let known: Vec<search::Choices> = [
            Algorithm::Bfs,
            Algorithm::FewestInputs,
            Algorithm::SuccessRate,
            Algorithm::Optimal,
        ]
        .into_iter()
        .filter(|a| *a != Algorithm::SuccessRate || rates.is_some())
        .filter_map(|a| search_choices(problem, reach, goal, a, cost, rates))
        .map(|(c, _)| c)
        .collect();
        let deadline = settings.time_limit.map(|limit| started + limit);
        let Some(found) = minimal::solve(problem, reach, goal, cost, rates, &known, deadline)
        else {
            return unrated();
        };
        if !found.cost.is_finite() {
            return unrated();
        }
        optimality = Some(Optimality {
            proven: found.proven,
            lower_bound: found.lower_bound,
        });
        (found.choices, None)
    } else {
        match search_choices(problem, reach, goal, algorithm, cost, rates) {
            Some(found) => found,
            None => return unrated(),
        }
    };
    let (steps, depth) = search::order(problem, goal, &choices);
    let mut used: Vec<ObjectId> = steps
        .iter()
        .flat_map(|&s| problem.steps[s as usize].needs.iter().copied())
        .filter(|&o| problem.in_kitchen(o))
        .collect();
    used.sort_unstable();
    used.dedup();
    let success = steps
        .iter()
        .map(|&s| search::motion_rate(problem, s, rates))
        .product::<Option<f64>>();
    let distinct_cost = steps
        .iter()
        .map(|&s| optimal::weight(problem, s, cost, rates).unwrap_or(f64::INFINITY))
        .fold(0.0, |sum, w| sum + w);
    Outcome::Plan(Plan {
        algorithm,
        goal,
        depth: ids_depth.unwrap_or(depth),
        cost: optimal::tree_cost(problem, goal, &choices, cost, rates),
        distinct_cost,
        optimality,
        cost_model: cost,
        kitchen_items: used.len(),
        success,
        steps,
    })
}

/// How a goal given by the user matched the network.
#[derive(Debug, Clone, PartialEq)]
pub enum GoalMatch {
    Found(ObjectId),
    /// Several objects fit; each is listed with its full description.
    Ambiguous(Vec<ObjectId>),
    /// No object of that label is made by the network; the closest labels that are.
    NotInNetwork(Vec<String>),
}

/// Interns a goal or kitchen record into the network (so ids exist before the problem is built).
pub fn intern_record(network: &mut Network, record: &ObjectRecord) -> ObjectId {
    crate::json::object_from_record(record, network)
}

/// [`resolve_goal`], then, when the network makes nothing of that label, the same with the
/// label compared without case; a match found so comes with a note that says so.
pub fn resolve_goal_noting(problem: &Problem, goal: ObjectId) -> (GoalMatch, Option<String>) {
    let exact = resolve_goal(problem, goal);
    if !matches!(exact, GoalMatch::NotInNetwork(_)) {
        return (exact, None);
    }
    let network = problem.network;
    let own = network.object(goal).label;
    let mut labels: Vec<crate::model::Symbol> = problem
        .labels_by_lowercase()
        .get(&network.label(goal).to_lowercase())
        .iter()
        .copied()
        .filter(|&l| l != own)
        .collect();
    labels.sort_unstable();
    labels.dedup();
    let found = match_label(problem, goal, &labels);
    match found {
        GoalMatch::NotInNetwork(_) => (exact, None),
        found => {
            let names: Vec<&str> = labels.iter().map(|l| network.symbols.resolve(*l)).collect();
            let note = format!(
                "no object is labelled `{}`; matched the label without case: `{}`",
                network.label(goal),
                names.join("`, `")
            );
            (found, Some(note))
        }
    }
}

/// Matches a goal: exactly when the network makes that object; otherwise the objects of that
/// label whose states include the given ones, preferring final products (made, never needed).
pub fn resolve_goal(problem: &Problem, goal: ObjectId) -> GoalMatch {
    let label = problem.network.object(goal).label;
    match_label(problem, goal, &[label])
}

/// [`resolve_goal`] with the candidates' label any of `labels`.
fn match_label(problem: &Problem, goal: ObjectId, labels: &[crate::model::Symbol]) -> GoalMatch {
    let network = problem.network;
    // Made: output by some unit, even one that also needs it (so that the explanation can name
    // such self-loops instead of saying that nothing makes the goal).
    let made = |o: ObjectId| {
        !problem.producers[o.0 as usize].is_empty()
            || problem.consumers[o.0 as usize]
                .iter()
                .any(|&s| problem.steps[s as usize].makes.binary_search(&o).is_ok())
    };
    if labels.contains(&network.object(goal).label) && (made(goal) || problem.in_kitchen(goal)) {
        return GoalMatch::Found(goal);
    }
    let wanted: &Object = network.object(goal);
    // The objects of those labels, in id order (`labels` holds each label once).
    let by_label = problem.objects_by_label();
    let mut of_labels: Vec<ObjectId> = labels
        .iter()
        .flat_map(|&l| by_label.of(l).iter().copied())
        .collect();
    if labels.len() > 1 {
        of_labels.sort_unstable();
    }
    let candidates: Vec<ObjectId> = of_labels
        .into_iter()
        .filter(|&id| made(id) && network.object(id).has_states_of(wanted))
        .collect();
    let finals: Vec<ObjectId> = candidates
        .iter()
        .copied()
        .filter(|o| {
            problem.consumers[o.0 as usize]
                .iter()
                .all(|&s| problem.is_alias(s))
        })
        .collect();
    match (candidates.as_slice(), finals.as_slice()) {
        ([only], _) | (_, [only]) => GoalMatch::Found(*only),
        ([], _) => GoalMatch::NotInNetwork(closest_labels(problem, goal)),
        (all, []) => GoalMatch::Ambiguous(all.to_vec()),
        (_, finals) => GoalMatch::Ambiguous(finals.to_vec()),
    }
}

/// Made objects nearest to a goal that is not: the same label with other states first, then
/// labels a few edits away (at most half the label's length in bytes, at least 2), five at most.
/// One bounded walk of the trie of made labels ([`goals::LabelTrie`]).
fn closest_labels(problem: &Problem, goal: ObjectId) -> Vec<String> {
    let label = problem.network.label(goal);
    let limit = (label.len() / 2).max(2);
    problem
        .label_trie()
        .closest(problem, label, limit, 5)
        .into_iter()
        .map(|(_, s)| s)
        .collect()
}
