//! Objects and states, hash-consed: two objects with the same label and the same set of states
//! get the same [`ObjectId`], whatever order their states were written in.

use super::hash32::{self, spread};
use super::interner::{Interner, Symbol};

/// What a state relates its object to.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Relation {
    /// A plain state such as `chopped`.
    None,
    /// `in [bowl]`, `on [cutting board]`.
    Object(Symbol),
    /// `contains {egg,milk}`: sorted, without repeats.
    Ingredients(Box<[Symbol]>),
}

#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct State {
    pub name: Symbol,
    pub relation: Relation,
}

impl State {
    pub fn plain(name: Symbol) -> State {
        State {
            name,
            relation: Relation::None,
        }
    }

    /// Ingredients are sorted and deduplicated, so `{b,a,a}` equals `{a,b}`.
    pub fn ingredients(name: Symbol, mut items: Vec<Symbol>) -> State {
        items.sort_unstable();
        items.dedup();
        State {
            name,
            relation: Relation::Ingredients(items.into_boxed_slice()),
        }
    }
}

/// An object's identity: its label and its set of states.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Object {
    pub label: Symbol,
    /// Sorted and without repeats: the state set.
    pub states: Box<[State]>,
}

impl Object {
    pub fn new(label: Symbol, mut states: Vec<State>) -> Object {
        states.sort_unstable();
        states.dedup();
        Object {
            label,
            states: states.into_boxed_slice(),
        }
    }

    /// Whether every state of `other` is one of this object's states (same label assumed).
    pub fn has_states_of(&self, other: &Object) -> bool {
        other
            .states
            .iter()
            .all(|s| self.states.binary_search(s).is_ok())
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObjectId(pub u32);

/// The hash-consing table of objects. Lookups hash the label and the sorted states directly,
/// so finding an object that is already there allocates nothing. Each entry keeps 32 bits of
/// its object's hash: growing the table then rehashes without visiting the objects, and a
/// lookup visits an object only when those bits match.
#[derive(Default, Clone)]
pub struct ObjectTable {
    table: hashbrown::HashTable<(ObjectId, u32)>,
    objects: Vec<Object>,
}

impl std::fmt::Debug for ObjectTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ObjectTable")
            .field("objects", &self.objects)
            .finish()
    }
}

/// A 32-bit hash of an object (see [`hash32`]).
fn hash_parts(label: Symbol, states: &[State]) -> u32 {
    use std::hash::{BuildHasher, Hash, Hasher};
    let mut hasher = rustc_hash::FxBuildHasher.build_hasher();
    label.hash(&mut hasher);
    states.hash(&mut hasher);
    hash32::fold(hasher.finish())
}

impl ObjectTable {
    pub fn intern(&mut self, object: Object) -> ObjectId {
        let hash = hash_parts(object.label, &object.states);
        let objects = &self.objects;
        if let Some(&(id, _)) = self.table.find(spread(hash), |&(id, h)| {
            h == hash && objects[id.0 as usize] == object
        }) {
            return id;
        }
        self.insert(hash, object)
    }

    /// Interns the object of `label` and `states`; sorts and deduplicates `states` in place and
    /// moves them out (leaving the buffer empty, its room kept for the next object) only when
    /// the object is new: moved, an ingredient list is not allocated and copied again.
    pub fn intern_parts(&mut self, label: Symbol, states: &mut Vec<State>) -> ObjectId {
        states.sort_unstable();
        states.dedup();
        let hash = hash_parts(label, states);
        let objects = &self.objects;
        if let Some(&(id, _)) = self.table.find(spread(hash), |&(id, h)| {
            let o = &objects[id.0 as usize];
            h == hash && o.label == label && *o.states == **states
        }) {
            return id;
        }
        self.insert(
            hash,
            Object {
                label,
                states: states.drain(..).collect(),
            },
        )
    }

    /// Interns the object of `label` and `states`, which are sorted and without repeats;
    /// `states` becomes the object's when it is new.
    pub fn intern_sorted(&mut self, label: Symbol, states: Box<[State]>) -> ObjectId {
        debug_assert!(states.windows(2).all(|w| w[0] < w[1]));
        let hash = hash_parts(label, &states);
        let objects = &self.objects;
        if let Some(&(id, _)) = self.table.find(spread(hash), |&(id, h)| {
            let o = &objects[id.0 as usize];
            h == hash && o.label == label && o.states == states
        }) {
            return id;
        }
        self.insert(hash, Object { label, states })
    }

    fn insert(&mut self, hash: u32, object: Object) -> ObjectId {
        let id = ObjectId(self.objects.len() as u32);
        self.objects.push(object);
        self.table
            .insert_unique(spread(hash), (id, hash), |&(_, h)| spread(h));
        id
    }

    pub fn reserve(&mut self, additional: usize) {
        self.table.reserve(additional, |&(_, h)| spread(h));
        self.objects.reserve(additional);
    }

    /// The objects, in id order (the table is consumed).
    pub fn into_objects(self) -> Vec<Object> {
        self.objects
    }

    pub fn find(&self, object: &Object) -> Option<ObjectId> {
        let hash = hash_parts(object.label, &object.states);
        self.table
            .find(spread(hash), |&(id, h)| {
                h == hash && self.objects[id.0 as usize] == *object
            })
            .map(|&(id, _)| id)
    }

    pub fn get(&self, id: ObjectId) -> &Object {
        &self.objects[id.0 as usize]
    }

    pub fn len(&self) -> usize {
        self.objects.len()
    }

    pub fn is_empty(&self) -> bool {
        self.objects.is_empty()
    }

    pub fn iter(&self) -> impl Iterator<Item = (ObjectId, &Object)> {
        self.objects
            .iter()
            .enumerate()
            .map(|(i, o)| (ObjectId(i as u32), o))
    }
}

/// Human-readable text of a state: `chopped`, `in [bowl]`, `contains {egg,milk}`.
pub fn describe_state(state: &State, symbols: &Interner) -> String {
    let name = symbols.resolve(state.name);
    match &state.relation {
        Relation::None => name.to_string(),
        Relation::Object(o) => format!("{name} [{}]", symbols.resolve(*o)),
        Relation::Ingredients(items) => {
            let mut names: Vec<&str> = items.iter().map(|s| symbols.resolve(*s)).collect();
            names.sort_unstable();
            format!("{name} {{{}}}", names.join(","))
        }
    }
}

/// `egg (cracked, in [bowl])`, states in alphabetical order.
pub fn describe_object(object: &Object, symbols: &Interner) -> String {
    let label = symbols.resolve(object.label);
    if object.states.is_empty() {
        return label.to_string();
    }
    let mut states: Vec<String> = object
        .states
        .iter()
        .map(|s| describe_state(s, symbols))
        .collect();
    states.sort_unstable();
    format!("{label} ({})", states.join(", "))
}
