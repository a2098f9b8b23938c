//! A planning problem: the network's units as an AND/OR graph over objects, the kitchen, and
//! what each unit really needs.
//!
//! One definition of *had* serves every part of `foon plan` (docs/planning.md, "Had and
//! needs"): an object is had when the identical object (label and every state) is in the
//! kitchen or made by an earlier unit, and `U (contains {x})`, with no other state, is also had
//! when some had object `x (…, in [U])` is (the same fact said from the container's side). That
//! second case is a [`Step`] of its own, an *alias* without a unit, so that every search sees it
//! as one more way to make the container. A unit's input `U (contains {x1,…,xn})` with no
//! other state, next to an input `xi (…, in [U])` for every `xi`, is described by its contents
//! and is not a need of its own. Labels are compared only to pair a container with its contents;
//! everything else must match exactly.

use crate::model::{FunctionalUnit, Network, Object, ObjectId, Relation, Symbol};
use std::sync::OnceLock;

/// One way to make objects: a unit, or an alias (`U (contains {x})` is had when `x (…, in [U])`
/// is).
#[derive(Debug, Clone)]
pub struct Step {
    /// Index into `network.units`; `None` for an alias, which is no unit and costs nothing.
    pub unit: Option<usize>,
    /// Distinct needed objects (container rule applied); an alias needs its one content.
    pub needs: Objects,
    /// Distinct output objects.
    pub makes: Objects,
    /// The outputs it can be used to make: `makes` less what it needs itself.
    pub produces: Objects,
}

/// A step's objects: up to four (most units' sides, every alias's) in the 24 bytes a `Vec`
/// takes, so most of a million steps' lists are no allocation of their own.
pub type Objects = smallvec::SmallVec<[ObjectId; 4]>;

impl Step {
    pub fn is_alias(&self) -> bool {
        self.unit.is_none()
    }
}

#[derive(Debug, Clone)]
pub struct Problem<'n> {
    pub network: &'n Network,
    /// The units in network order, then the aliases.
    pub steps: Vec<Step>,
    /// For each object, the steps that make it (units in network order, then aliases),
    /// excluding steps that also need it.
    pub producers: Lists,
    /// For each object, the steps that need it.
    pub consumers: Lists,
    /// Objects had from the kitchen: the items themselves, and `U (contains {x})` for an item
    /// `x (…, in [U])`.
    pub kitchen: Vec<bool>,
    /// The kitchen items as given, for explanations ("kitchen has egg (cracked)").
    pub kitchen_items: Vec<ObjectId>,
    /// The indexes of goal matching, each built on first use.
    objects_by_label: OnceLock<super::goals::ObjectsByLabel>,
    labels_by_lowercase: OnceLock<super::goals::LabelsByLowercase>,
    label_trie: OnceLock<super::goals::LabelTrie>,
}

/// A list of step indices for each object, all in one array: `lists[o]` is a slice.
#[derive(Debug, Clone, Default)]
pub struct Lists {
    /// `starts[o]..starts[o + 1]` is the range of object `o` in `items`.
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Lists {
    /// For each of `count` objects, the steps whose `side` (what they produce, or need) holds
    /// it, in step order.
    fn build(count: usize, steps: &[Step], side: impl Fn(&Step) -> &[ObjectId]) -> Lists {
        let mut starts = vec![0u32; count + 1];
        for step in steps {
            for &o in side(step) {
                starts[o.0 as usize + 1] += 1;
            }
        }
        for o in 0..count {
            starts[o + 1] += starts[o];
        }
        let mut next = starts[..count].to_vec();
        let mut items = vec![0u32; starts[count] as usize];
        for (index, step) in steps.iter().enumerate() {
            for &o in side(step) {
                let o = o.0 as usize;
                items[next[o] as usize] = index as u32;
                next[o] += 1;
            }
        }
        Lists { starts, items }
    }

    /// The number of lists (of objects).
    pub fn len(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl std::ops::Index<usize> for Lists {
    type Output = [u32];

    fn index(&self, object: usize) -> &[u32] {
        &self.items[self.starts[object] as usize..self.starts[object + 1] as usize]
    }
}

/// The one content `x` of `U (contains {x})` when that is the object's only state.
pub fn single_content(network: &Network, object: &Object) -> Option<Symbol> {
    match only_contents(network, object)? {
        [x] => Some(*x),
        _ => None,
    }
}

/// The contents of an object whose only state is a non-empty `contains {…}`.
pub fn only_contents<'o>(network: &Network, object: &'o Object) -> Option<&'o [Symbol]> {
    match &*object.states {
        [state] => match &state.relation {
            Relation::Ingredients(items)
                if !items.is_empty() && network.symbols.resolve(state.name) == "contains" =>
            {
                Some(items)
            }
            _ => None,
        },
        _ => None,
    }
}

/// The symbols of `contains` and `in` in a network, so that the graph is built comparing
/// symbols, not strings.
#[derive(Clone, Copy)]
struct Words {
    contains: Option<Symbol>,
    inside: Option<Symbol>,
}

impl Words {
    fn of(network: &Network) -> Words {
        Words {
            contains: network.symbols.get("contains"),
            inside: network.symbols.get("in"),
        }
    }

    /// [`only_contents`].
    fn only_contents(self, object: &Object) -> Option<&[Symbol]> {
        match &*object.states {
            [state] => match &state.relation {
                Relation::Ingredients(items)
                    if !items.is_empty() && Some(state.name) == self.contains =>
                {
                    Some(items)
                }
                _ => None,
            },
            _ => None,
        }
    }

    /// [`single_content`].
    fn single_content(self, object: &Object) -> Option<Symbol> {
        match self.only_contents(object)? {
            [x] => Some(*x),
            _ => None,
        }
    }

    /// The containers `U` of an object's `in [U]` states.
    fn containers(self, object: &Object) -> impl Iterator<Item = Symbol> + '_ {
        object.states.iter().filter_map(move |s| match s.relation {
            Relation::Object(container) if Some(s.name) == self.inside => Some(container),
            _ => None,
        })
    }
}

impl<'n> Problem<'n> {
    /// Builds the graph. `kitchen` are object ids in `network.objects` (intern kitchen items
    /// into the network before calling). Linear in the size of the network; the units' steps
    /// are built on all cores (each from its unit alone), in network order.
    pub fn new(network: &'n Network, kitchen: &[ObjectId]) -> Problem<'n> {
        use rayon::prelude::*;
        let objects = network.objects.len();
        let words = Words::of(network);
        let mut steps: Vec<Step> = network
            .units
            .par_iter()
            .enumerate()
            .with_min_len(4_096)
            .map(|(index, unit)| {
                let mut needs: Objects = unit.input_ids().collect();
                needs.sort_unstable();
                needs.dedup();
                let needs = apply_container_rule(network, words, needs);
                let mut makes: Objects = unit.output_ids().collect();
                makes.sort_unstable();
                makes.dedup();
                // A unit never counts as a way to make what it needs itself.
                let produces = makes
                    .iter()
                    .copied()
                    .filter(|o| needs.binary_search(o).is_err())
                    .collect();
                Step {
                    unit: Some(index),
                    needs,
                    makes,
                    produces,
                }
            })
            .collect();
        // Aliases: every `x (…, in [U])` of the network makes `U (contains {x})`. The objects
        // in a container, as (label, container, object) sorted, for a binary search each: built
        // and read on all cores, where a map of lists would be filled on one.
        let ids = || (0..objects as u32).into_par_iter().map(ObjectId);
        let mut inside: Vec<(Symbol, Symbol, ObjectId)> = ids()
            .with_min_len(4_096)
            .flat_map_iter(|id| {
                let object = network.object(id);
                words
                    .containers(object)
                    .map(move |container| (object.label, container, id))
            })
            .collect();
        inside.par_sort_unstable();
        let inside = &inside;
        // Each alias (the object it makes, its content), in the order of the objects made and
        // then of the contents: the order one pass over the objects gives.
        let aliases: Vec<(ObjectId, ObjectId)> = ids()
            .with_min_len(4_096)
            .flat_map_iter(|id| {
                let object = network.object(id);
                let found = words.single_content(object).map_or(&[][..], |x| {
                    let key = (x, object.label);
                    let from = inside.partition_point(|&(l, c, _)| (l, c) < key);
                    let to = from + inside[from..].partition_point(|&(l, c, _)| (l, c) == key);
                    &inside[from..to]
                });
                found.iter().map(move |&(_, _, content)| (id, content))
            })
            .collect();
        let mut present = vec![false; objects];
        for &k in kitchen {
            present[k.0 as usize] = true;
        }
        // An alias of an item the kitchen has is had too (after all are known: the kitchen as
        // given decides, not the aliases found so far).
        let from_kitchen: Vec<ObjectId> = aliases
            .iter()
            .filter(|&&(_, content)| present[content.0 as usize])
            .map(|&(id, _)| id)
            .collect();
        // An alias needs its content, never what it makes (the two differ in label or states):
        // it produces what it makes.
        steps.par_extend(aliases.par_iter().map(|&(id, content)| Step {
            unit: None,
            needs: smallvec::smallvec![content],
            makes: smallvec::smallvec![id],
            produces: if content == id {
                Objects::new()
            } else {
                smallvec::smallvec![id]
            },
        }));
        for id in from_kitchen {
            present[id.0 as usize] = true;
        }
        let (producers, consumers) = rayon::join(
            || Lists::build(objects, &steps, |step| &step.produces),
            || Lists::build(objects, &steps, |step| &step.needs),
        );
        Problem {
            network,
            steps,
            producers,
            consumers,
            kitchen: present,
            kitchen_items: kitchen.to_vec(),
            objects_by_label: OnceLock::new(),
            labels_by_lowercase: OnceLock::new(),
            label_trie: OnceLock::new(),
        }
    }

    /// Every object of each label (built on first use).
    pub(crate) fn objects_by_label(&self) -> &super::goals::ObjectsByLabel {
        self.objects_by_label
            .get_or_init(|| super::goals::ObjectsByLabel::new(self))
    }

    /// The labels of each lower-case spelling (built on first use).
    pub(crate) fn labels_by_lowercase(&self) -> &super::goals::LabelsByLowercase {
        self.labels_by_lowercase
            .get_or_init(|| super::goals::LabelsByLowercase::new(self, self.objects_by_label()))
    }

    /// The trie of the labels of made objects (built on first use).
    pub(crate) fn label_trie(&self) -> &super::goals::LabelTrie {
        self.label_trie
            .get_or_init(|| super::goals::LabelTrie::new(self, self.objects_by_label()))
    }

    pub fn in_kitchen(&self, object: ObjectId) -> bool {
        self.kitchen[object.0 as usize]
    }

    /// The unit of a step (`None` for an alias).
    pub fn unit(&self, step: u32) -> Option<&'n FunctionalUnit> {
        let network: &'n Network = self.network;
        self.steps[step as usize].unit.map(|u| &network.units[u])
    }

    pub fn is_alias(&self, step: u32) -> bool {
        self.steps[step as usize].is_alias()
    }
}

/// Drops from `needs` each container `U (contains {x1,…,xn})` with no other state whose every
/// `xi` is also needed as an object labelled `xi` in `[U]`: the unit describes it by its
/// contents.
fn apply_container_rule(network: &Network, words: Words, needs: Objects) -> Objects {
    // Nothing to drop unless some need is a container of contents only.
    if !needs
        .iter()
        .any(|&id| words.only_contents(network.object(id)).is_some())
    {
        return needs;
    }
    // (label, container) of every `label (…, in [container])` need, sorted for lookups.
    let mut inside: Vec<(Symbol, Symbol)> = needs
        .iter()
        .flat_map(|&id| {
            let object = network.object(id);
            words.containers(object).map(move |c| (object.label, c))
        })
        .collect();
    if inside.is_empty() {
        return needs;
    }
    inside.sort_unstable();
    needs
        .into_iter()
        .filter(|&id| {
            let object = network.object(id);
            match words.only_contents(object) {
                Some(items) => !items
                    .iter()
                    .all(|x| inside.binary_search(&(*x, object.label)).is_ok()),
                None => true,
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
            // An alias fires in the round of its one need: the container is had as soon as
            // its contents are. So the frontier grows while it is read.
            let mut next = 0;
            while let Some(&o) = frontier.get(next) {
                next += 1;
                for &s in &problem.consumers[o.0 as usize] {
                    let s = s as usize;
                    deepest[s] = deepest[s].max(object_depth[o.0 as usize]);
                    missing[s] -= 1;
                    if missing[s] != 0 {
                        continue;
                    }
                    if problem.steps[s].is_alias() {
                        step_depth[s] = deepest[s];
                        for &made in &problem.steps[s].produces {
                            let slot = &mut object_depth[made.0 as usize];
                            if *slot == UNREACHABLE {
                                *slot = depth;
                                frontier.push(made);
                            }
                        }
                    } else {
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
    ///
    /// An alias may make an object of its own need's depth (the two are one fact): the need of
    /// an alias is never made by an alias, so depth still falls at least every second edge.
    pub fn eligible(&self, problem: &Problem, step: u32, depth: u32) -> bool {
        let step_ref = &problem.steps[step as usize];
        let alias = step_ref.is_alias();
        self.step_depth[step as usize] != UNREACHABLE
            && step_ref.needs.iter().all(|n| {
                let d = self.object_depth[n.0 as usize];
                d < depth || (alias && d == depth)
            })
    }
}
