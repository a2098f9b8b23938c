//! Exact deduplication as the units arrive. Each unit's canonical key (motion label, sorted
//! input ids, sorted output ids; objects are hash-consed, so equal objects have equal ids) is
//! looked up in one hash table of the kept units' keys. The keys are stored flat, one after
//! another, so a merge of n units costs n lookups and holds no key for the copies it drops.

use super::Level;
use crate::model::hash32::{self, spread};
use crate::model::{FunctionalUnit, Network, Object, ObjectId, Relation, State};
use hashbrown::HashTable;
use hashbrown::hash_table::Entry;
use std::hash::BuildHasher;

/// The keys of the kept units and a table of them.
pub(super) struct Deduplicator {
    /// For levels 1 and 2: objects mapped to the coarser objects the level compares.
    coarse: Option<Coarsener>,
    /// Slots of the kept units (their index in the merged network) with 32 bits of their key's
    /// hash, so the table grows without visiting the keys.
    table: HashTable<(u32, u32)>,
    /// The kept units' keys, one after another: motion, input count, inputs, outputs.
    words: Vec<u32>,
    /// Where each kept unit's key starts in `words`, and one past the last key.
    starts: Vec<u32>,
    /// The key being looked up.
    scratch: Vec<u32>,
}

fn hash_words(words: &[u32]) -> u32 {
    hash32::fold(rustc_hash::FxBuildHasher.hash_one(words))
}

impl Deduplicator {
    pub(super) fn new(level: Level) -> Deduplicator {
        Deduplicator {
            coarse: (level != Level::Full).then(|| Coarsener::new(level)),
            table: HashTable::new(),
            words: Vec::new(),
            starts: vec![0],
            scratch: Vec::new(),
        }
    }

    /// The slot of the kept copy of `unit` (objects of `network`), or `None` when the unit is
    /// new; it then takes the next slot, which the caller fills.
    pub(super) fn find_or_insert(
        &mut self,
        unit: &FunctionalUnit,
        network: &Network,
    ) -> Option<usize> {
        let scratch = &mut self.scratch;
        scratch.clear();
        scratch.push(unit.motion.label.0);
        scratch.push(unit.inputs.len() as u32);
        let mut map = |id: ObjectId| match &mut self.coarse {
            None => id.0,
            Some(coarse) => coarse.map(id, network).0,
        };
        scratch.extend(unit.inputs.iter().map(|o| map(o.object)));
        scratch.extend(unit.outputs.iter().map(|o| map(o.object)));
        let split = 2 + unit.inputs.len();
        scratch[2..split].sort_unstable();
        scratch[split..].sort_unstable();
        let (words, starts) = (&self.words, &self.starts);
        let key_of =
            |slot: u32| &words[starts[slot as usize] as usize..starts[slot as usize + 1] as usize];
        let hash = hash_words(scratch);
        let entry = self.table.entry(
            spread(hash),
            |&(slot, h)| h == hash && key_of(slot) == scratch.as_slice(),
            |&(_, h)| spread(h),
        );
        match entry {
            Entry::Occupied(kept) => Some(kept.get().0 as usize),
            Entry::Vacant(place) => {
                place.insert(((self.starts.len() - 1) as u32, hash));
                self.words.extend_from_slice(scratch);
                self.starts.push(self.words.len() as u32);
                None
            }
        }
    }
}

/// Maps objects to the coarser objects a lower level compares, memoized per object.
struct Coarsener {
    level: Level,
    memo: Vec<Option<ObjectId>>,
    table: crate::model::ObjectTable,
}

impl Coarsener {
    fn new(level: Level) -> Coarsener {
        Coarsener {
            level,
            memo: Vec::new(),
            table: Default::default(),
        }
    }

    fn map(&mut self, id: ObjectId, network: &Network) -> ObjectId {
        if let Some(Some(mapped)) = self.memo.get(id.0 as usize) {
            return *mapped;
        }
        let object = network.object(id);
        let states = match self.level {
            Level::Labels => Vec::new(),
            Level::States => object
                .states
                .iter()
                .map(|s| match s.relation {
                    Relation::Ingredients(_) => State::plain(s.name),
                    _ => s.clone(),
                })
                .collect(),
            Level::Full => object.states.to_vec(),
        };
        let mapped = self.table.intern(Object::new(object.label, states));
        if self.memo.len() <= id.0 as usize {
            self.memo.resize(id.0 as usize + 1, None);
        }
        self.memo[id.0 as usize] = Some(mapped);
        mapped
    }
}
