//! The seed's backward searches: for each needed object not in the kitchen, choose one unit
//! that makes it and need that unit's needs. The four choices: first candidate (`bfs`),
//! iterative deepening (`ids`), highest motion success rate, fewest input ingredients.
//!
//! Every choice is made among *eligible* steps only (see [`Reach::eligible`]): steps that fire
//! in the kitchen's fixpoint and whose needs are all strictly shallower than the object they
//! make. Depth falls along every chosen edge, so no search can cycle, and every eligible step
//! can be completed, so no search runs into a dead end when a plan exists.

use super::problem::{Problem, Reach};
use crate::model::ObjectId;
use crate::motions::RateTable;
use rustc_hash::FxHashMap;
use std::collections::VecDeque;

/// Which step makes each object the plan needs.
pub type Choices = FxHashMap<ObjectId, u32>;

/// A heuristic: picks one of the eligible candidates (non-empty, in network order).
fn pick(
    candidates: &[u32],
    problem: &Problem,
    heuristic: Heuristic,
    rates: Option<&RateTable>,
) -> u32 {
    match heuristic {
        Heuristic::First => candidates[0],
        Heuristic::SuccessRate => {
            let rate = |s: u32| motion_rate(problem, s, rates).unwrap_or(0.0);
            // Highest rate; ties go to the earlier unit.
            *candidates
                .iter()
                .rev()
                .max_by(|a, b| rate(**a).total_cmp(&rate(**b)))
                .expect("non-empty")
        }
        Heuristic::FewestInputs => *candidates
            .iter()
            .min_by_key(|&&s| (input_ingredients(problem, s), s))
            .expect("non-empty"),
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heuristic {
    First,
    SuccessRate,
    FewestInputs,
}

/// The rate of a step's motion (composite motions fall back to their base motion).
pub fn motion_rate(problem: &Problem, step: u32, rates: Option<&RateTable>) -> Option<f64> {
    let unit = &problem.network.units[problem.steps[step as usize].unit];
    let label = problem.network.symbols.resolve(unit.motion.label);
    let rates = rates?;
    if unit.motion.composite {
        rates.rate(&format!("{label}*"))
    } else {
        rates.rate(label)
    }
}

/// Input ingredients of a step: a container counts as its contents, and an ingredient that
/// also appears on its own counts once.
pub fn input_ingredients(problem: &Problem, step: u32) -> usize {
    let network = problem.network;
    let mut labels: Vec<crate::model::Symbol> = Vec::new();
    for &n in &problem.steps[step as usize].needs {
        let object = network.object(n);
        let contents = object.states.iter().find_map(|s| match &s.relation {
            crate::model::Relation::Ingredients(items) => Some(items),
            _ => None,
        });
        match contents {
            Some(items) => labels.extend(items.iter().copied()),
            None => labels.push(object.label),
        }
    }
    labels.sort_unstable();
    labels.dedup();
    labels.len()
}

/// The breadth-first backward search with a heuristic choice: a queue of needed objects.
pub fn backward(
    problem: &Problem,
    reach: &Reach,
    goal: ObjectId,
    heuristic: Heuristic,
    rates: Option<&RateTable>,
) -> Choices {
    let mut choices = Choices::default();
    let mut queue = VecDeque::from([goal]);
    let mut candidates = Vec::new();
    while let Some(object) = queue.pop_front() {
        if problem.in_kitchen(object) || choices.contains_key(&object) {
            continue;
        }
        let depth = reach.object_depth[object.0 as usize];
        candidates.clear();
        candidates.extend(
            problem.producers[object.0 as usize]
                .iter()
                .copied()
                .filter(|&s| reach.eligible(problem, s, depth)),
        );
        if candidates.is_empty() {
            continue; // unreachable: the caller checked the goal, so this does not happen
        }
        let step = pick(&candidates, problem, heuristic, rates);
        choices.insert(object, step);
        queue.extend(problem.steps[step as usize].needs.iter().copied());
    }
    choices
}

/// Iterative deepening: a depth-limited depth-first search (with an explicit stack of pending
/// needs, memoised per object and remaining depth) for the first candidates, in network order,
/// that fit within the limit; the limit is raised by one until the search completes. Returns
/// the choices and the limit reached.
pub fn iterative_deepening(problem: &Problem, reach: &Reach, goal: ObjectId) -> (Choices, u32) {
    let mut limit = 0;
    loop {
        let mut memo: FxHashMap<(ObjectId, u32), Option<u32>> = FxHashMap::default();
        if solve(problem, reach, goal, limit, &mut memo) {
            let mut choices = Choices::default();
            collect(problem, goal, limit, &memo, &mut choices);
            return (choices, limit);
        }
        limit += 1;
    }
}

/// Whether `object` can be made within `budget` levels of units; fills `memo` with the first
/// fitting step. The eligibility rule bounds the recursion by the object's depth.
fn solve(
    problem: &Problem,
    reach: &Reach,
    object: ObjectId,
    budget: u32,
    memo: &mut FxHashMap<(ObjectId, u32), Option<u32>>,
) -> bool {
    if problem.in_kitchen(object) {
        return true;
    }
    if budget == 0 {
        return false;
    }
    if let Some(found) = memo.get(&(object, budget)) {
        return found.is_some();
    }
    let depth = reach.object_depth[object.0 as usize];
    let mut found = None;
    // An explicit stack of candidates to try, first candidate on top.
    let mut stack: Vec<u32> = problem.producers[object.0 as usize]
        .iter()
        .rev()
        .copied()
        .filter(|&s| reach.eligible(problem, s, depth))
        .collect();
    while let Some(step) = stack.pop() {
        let needs = &problem.steps[step as usize].needs;
        if needs
            .iter()
            .all(|&n| solve(problem, reach, n, budget - 1, memo))
        {
            found = Some(step);
            break;
        }
    }
    memo.insert((object, budget), found);
    found.is_some()
}

fn collect(
    problem: &Problem,
    object: ObjectId,
    budget: u32,
    memo: &FxHashMap<(ObjectId, u32), Option<u32>>,
    choices: &mut Choices,
) {
    if problem.in_kitchen(object) || choices.contains_key(&object) {
        return;
    }
    let Some(Some(step)) = memo.get(&(object, budget)) else {
        return;
    };
    choices.insert(object, *step);
    for &n in &problem.steps[*step as usize].needs {
        collect(problem, n, budget - 1, memo, choices);
    }
}

/// The plan of a set of choices: steps in execution order (every step after the steps that
/// make its needs), each once, and the depth of the tree.
pub fn order(problem: &Problem, goal: ObjectId, choices: &Choices) -> (Vec<u32>, u32) {
    let mut order = Vec::new();
    let mut done = vec![false; problem.steps.len()];
    let mut depth_of: FxHashMap<ObjectId, u32> = FxHashMap::default();
    // Iterative post-order over (object, children visited?) to survive deep plans.
    let mut stack: Vec<(ObjectId, bool)> = vec![(goal, false)];
    while let Some((object, expanded)) = stack.pop() {
        let Some(&step) = choices.get(&object) else {
            depth_of.insert(object, 0);
            continue;
        };
        let needs = &problem.steps[step as usize].needs;
        if !expanded {
            if depth_of.contains_key(&object) {
                continue;
            }
            stack.push((object, true));
            stack.extend(
                needs
                    .iter()
                    .filter(|n| !depth_of.contains_key(n))
                    .map(|&n| (n, false)),
            );
            continue;
        }
        let depth = 1 + needs
            .iter()
            .map(|n| depth_of.get(n).copied().unwrap_or(0))
            .max()
            .unwrap_or(0);
        depth_of.insert(object, depth);
        if !done[step as usize] {
            done[step as usize] = true;
            order.push(step);
        }
    }
    (order, depth_of.get(&goal).copied().unwrap_or(0))
}
