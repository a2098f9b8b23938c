//! A planning problem: the network's units as an AND/OR graph over objects, the kitchen, and
//! what each unit really needs.
//!
//! A unit's *needs* are its distinct input objects, less the seed's container rule: an input
//! `U contains {x,..}` that comes with, for every listed `x`, an input `x ... in [U]` is one
//! thing with its contents, so only the contents are needed. An object `U contains {x,..}` is
//! also *present in the kitchen* when the kitchen has, for every `x`, an item `x` in `[U]`.

use crate::model::{Network, ObjectId, Relation};
use rustc_hash::{FxHashMap, FxHashSet};

/// One unit as planning sees it.
#[derive(Debug, Clone)]
pub struct Step {
    /// Index into `network.units`.
    pub unit: usize,
    /// Distinct needed objects (container rule applied).
    pub needs: Vec<ObjectId>,
    /// Distinct output objects.
    pub makes: Vec<ObjectId>,
    /// The outputs it can be used to make: `makes` less what it needs itself.
    pub produces: Vec<ObjectId>,
}

#[derive(Debug, Clone)]
pub struct Problem<'n> {
    pub network: &'n Network,
    pub steps: Vec<Step>,
    /// For each object, the steps that make it (network order), excluding steps that also need it.
    pub producers: Vec<Vec<u32>>,
    /// For each object, the steps that need it.
    pub consumers: Vec<Vec<u32>>,
    /// Objects present in the kitchen (container rule included).
    pub kitchen: Vec<bool>,
    /// The kitchen items as given, for explanations ("kitchen has egg (cracked)").
    pub kitchen_items: Vec<ObjectId>,
}

impl<'n> Problem<'n> {
    /// Builds the graph. `kitchen` are object ids in `network.objects` (intern kitchen items
    /// into the network before calling). Linear in the size of the network.
    pub fn new(network: &'n Network, kitchen: &[ObjectId]) -> Problem<'n> {
        let objects = network.objects.len();
        let mut steps = Vec::with_capacity(network.units.len());
        let mut producers = vec![Vec::new(); objects];
        let mut consumers = vec![Vec::new(); objects];
        for (index, unit) in network.units.iter().enumerate() {
            let mut needs: Vec<ObjectId> = unit.input_ids().collect();
            needs.sort_unstable();
            needs.dedup();
            let needs = apply_container_rule(network, needs);
            let mut makes: Vec<ObjectId> = unit.output_ids().collect();
            makes.sort_unstable();
            makes.dedup();
            let step = steps.len() as u32;
            // A unit never counts as a way to make what it needs itself.
            let produces: Vec<ObjectId> = makes
                .iter()
                .copied()
                .filter(|o| needs.binary_search(o).is_err())
                .collect();
            for &o in &produces {
                producers[o.0 as usize].push(step);
            }
            for &o in &needs {
                consumers[o.0 as usize].push(step);
            }
            steps.push(Step {
                unit: index,
                needs,
                makes,
                produces,
            });
        }
        let mut present = vec![false; objects];
        for &k in kitchen {
            present[k.0 as usize] = true;
        }
        // `U contains {x,..}` is present when every x is in the kitchen in [U].
        let mut in_container: FxHashSet<(crate::model::Symbol, crate::model::Symbol)> =
            FxHashSet::default();
        for &k in kitchen {
            let object = network.object(k);
            for state in object.states.iter() {
                if let Relation::Object(container) = state.relation
                    && network.symbols.resolve(state.name) == "in"
                {
                    in_container.insert((object.label, container));
                }
            }
        }
        for (id, object) in network.objects.iter() {
            for state in object.states.iter() {
                if let Relation::Ingredients(items) = &state.relation
                    && !items.is_empty()
                    && items
                        .iter()
                        .all(|x| in_container.contains(&(*x, object.label)))
                {
                    present[id.0 as usize] = true;
                }
            }
        }
        Problem {
            network,
            steps,
            producers,
            consumers,
            kitchen: present,
            kitchen_items: kitchen.to_vec(),
        }
    }

    pub fn in_kitchen(&self, object: ObjectId) -> bool {
        self.kitchen[object.0 as usize]
    }
}

/// Drops from `needs` each container `U contains {x,..}` whose every `x` is also needed as an
/// object labelled `x` in `[U]`.
fn apply_container_rule(network: &Network, needs: Vec<ObjectId>) -> Vec<ObjectId> {
    let inside: FxHashMap<(crate::model::Symbol, crate::model::Symbol), ()> = needs
        .iter()
        .flat_map(|&id| {
            let object = network.object(id);
            object.states.iter().filter_map(move |s| match s.relation {
                Relation::Object(container) if network.symbols.resolve(s.name) == "in" => {
                    Some(((object.label, container), ()))
                }
                _ => None,
            })
        })
        .collect();
    if inside.is_empty() {
        return needs;
    }
    needs
        .into_iter()
        .filter(|&id| {
            let object = network.object(id);
            let contents = object.states.iter().find_map(|s| match &s.relation {
                Relation::Ingredients(items) => Some(items),
                _ => None,
            });
            match contents {
                Some(items) if !items.is_empty() => !items
                    .iter()
                    .all(|x| inside.contains_key(&(*x, object.label))),
                _ => true,
            }
        })
        .collect()
}

/// The forward fixpoint from the kitchen: which objects can be had, and for each its depth
/// (0 in the kitchen; otherwise one more than the deepest need of its shallowest producer).
/// Steps fire when all their needs are had. Linear in the size of the graph.
#[derive(Debug, Clone)]
pub struct Reach {
    /// `u32::MAX` for objects that cannot be had.
    pub object_depth: Vec<u32>,
    /// `u32::MAX` for steps that never fire.
    pub step_depth: Vec<u32>,
}

pub const UNREACHABLE: u32 = u32::MAX;

impl Reach {
    pub fn compute(problem: &Problem) -> Reach {
        let objects = problem.kitchen.len();
        let mut object_depth = vec![UNREACHABLE; objects];
        let mut step_depth = vec![UNREACHABLE; problem.steps.len()];
        let mut missing: Vec<u32> = problem.steps.iter().map(|s| s.needs.len() as u32).collect();
        let mut deepest: Vec<u32> = vec![0; problem.steps.len()];
        // Objects are settled in order of depth (a bucket queue: depths only grow by one).
        let mut frontier: Vec<ObjectId> = Vec::new();
        for (i, &k) in problem.kitchen.iter().enumerate() {
            if k {
                object_depth[i] = 0;
                frontier.push(ObjectId(i as u32));
            }
        }
        // Steps with no needs at all (a lint error, but planning must not break on them).
        let mut ready: Vec<u32> = (0..problem.steps.len() as u32)
            .filter(|&s| missing[s as usize] == 0)
            .collect();
        let mut depth = 0;
        while !frontier.is_empty() || !ready.is_empty() {
            for &o in &frontier {
                for &s in &problem.consumers[o.0 as usize] {
                    let s = s as usize;
                    deepest[s] = deepest[s].max(object_depth[o.0 as usize]);
                    missing[s] -= 1;
                    if missing[s] == 0 {
                        ready.push(s as u32);
                    }
                }
            }
            frontier.clear();
            depth += 1;
            for &s in &ready {
                let s = s as usize;
                step_depth[s] = deepest[s] + 1;
                for &o in &problem.steps[s].produces {
                    let slot = &mut object_depth[o.0 as usize];
                    if *slot == UNREACHABLE {
                        *slot = depth;
                        frontier.push(o);
                    }
                }
            }
            ready.clear();
        }
        Reach {
            object_depth,
            step_depth,
        }
    }

    pub fn reachable(&self, object: ObjectId) -> bool {
        self.object_depth[object.0 as usize] != UNREACHABLE
    }

    /// Whether `step` may be chosen to make an object of depth `depth`: it fires, and all its
    /// needs are strictly shallower. Choosing only such steps makes every search terminate
    /// without cycles and never run into a dead end.
    pub fn eligible(&self, problem: &Problem, step: u32, depth: u32) -> bool {
        self.step_depth[step as usize] != UNREACHABLE
            && problem.steps[step as usize]
                .needs
                .iter()
                .all(|n| self.object_depth[n.0 as usize] < depth)
    }
}
