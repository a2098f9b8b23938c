//! A network: the interned vocabulary, the object table and the units read so far.

use super::interner::Interner;
use super::object::{Object, ObjectId, ObjectTable, describe_object};
use super::unit::FunctionalUnit;

#[derive(Debug, Default, Clone)]
pub struct Network {
    pub symbols: Interner,
    pub objects: ObjectTable,
    pub units: Vec<FunctionalUnit>,
}

/// Which units make and which units use each object.
#[derive(Debug, Clone)]
pub struct NetworkIndex {
    pub producers: Vec<Vec<u32>>,
    pub consumers: Vec<Vec<u32>>,
}

impl Network {
    pub fn new() -> Network {
        Network::default()
    }

    /// A network sized for a file of about `lines` lines (fewer rehashes while it fills).
    pub fn with_capacity(lines: usize) -> Network {
        let mut network = Network::default();
        network.symbols.reserve(lines / 16);
        network.objects.reserve(lines / 4);
        network.units.reserve(lines / 12);
        network
    }

    pub fn object(&self, id: ObjectId) -> &Object {
        self.objects.get(id)
    }

    pub fn describe(&self, id: ObjectId) -> String {
        describe_object(self.objects.get(id), &self.symbols)
    }

    pub fn label(&self, id: ObjectId) -> &str {
        self.symbols.resolve(self.objects.get(id).label)
    }

    /// Producer and consumer lists, in unit order. Linear in the size of the network.
    pub fn index(&self) -> NetworkIndex {
        let mut producers = vec![Vec::new(); self.objects.len()];
        let mut consumers = vec![Vec::new(); self.objects.len()];
        for (u, unit) in self.units.iter().enumerate() {
            for id in unit.output_ids() {
                let list: &mut Vec<u32> = &mut producers[id.0 as usize];
                if list.last() != Some(&(u as u32)) {
                    list.push(u as u32);
                }
            }
            for id in unit.input_ids() {
                let list: &mut Vec<u32> = &mut consumers[id.0 as usize];
                if list.last() != Some(&(u as u32)) {
                    list.push(u as u32);
                }
            }
        }
        NetworkIndex {
            producers,
            consumers,
        }
    }
}

impl Network {
    /// Re-interns the symbols and objects of `other` in this network and returns its units with
    /// their ids translated, for the caller to keep or drop (merge drops copies as it goes).
    /// Linear in the size of `other`: each distinct symbol and object of it is looked up once.
    pub fn absorb_objects(&mut self, other: Network) -> Vec<FunctionalUnit> {
        use super::object::{ObjectId, Relation};
        let symbols = self.symbols.absorb(&other.symbols);
        let map = |s: super::Symbol| symbols[s.0 as usize];
        let objects: Vec<ObjectId> = other
            .objects
            .into_objects()
            .into_iter()
            .map(|object| {
                // The map is one to one, so states and items stay distinct: sorted again in
                // place, and the states' box is kept when the object is new here.
                let mut states = object.states;
                for state in states.iter_mut() {
                    state.name = map(state.name);
                    match &mut state.relation {
                        Relation::None => {}
                        Relation::Object(o) => *o = map(*o),
                        Relation::Ingredients(items) => {
                            for i in items.iter_mut() {
                                *i = map(*i);
                            }
                            items.sort_unstable();
                        }
                    }
                }
                states.sort_unstable();
                self.objects.intern_sorted(map(object.label), states)
            })
            .collect();
        let mut units = other.units;
        for unit in &mut units {
            for o in unit.inputs.iter_mut().chain(unit.outputs.iter_mut()) {
                o.object = objects[o.object.0 as usize];
            }
            unit.motion.label = map(unit.motion.label);
        }
        units
    }
}
