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
