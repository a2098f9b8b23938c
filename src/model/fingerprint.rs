//! A unit's identity as 128 bits that do not depend on the network it was interned in: the
//! parts of one large file are lowered into networks of their own, and a repeated unit must be
//! found across them without keeping every unit's objects.
//!
//! Equal units (same motion label, same input and output objects as multisets, objects equal
//! by label and state set) always get equal fingerprints. Unequal units get equal ones only by
//! a collision of XXH3-128, about n²/2¹²⁹ for n units: 3·10⁻²⁷ for a million (a unit's is taken of
//! its step's and its outputs' fingerprints, so a few times that).

use super::interner::Symbol;
use super::network::Network;
use super::object::{ObjectId, Relation};
use super::unit::FunctionalUnit;
use smallvec::SmallVec;
use xxhash_rust::xxh3::xxh3_128;

/// The bytes one fingerprint is taken of: a few 16-byte prints, on the stack. One call of
/// XXH3 over them costs a fraction of feeding a streaming hasher piece by piece.
type Buffer = SmallVec<[u8; 256]>;

/// Fingerprints the units of one network, each object's and each symbol's fingerprint computed
/// once.
pub struct Fingerprinter<'a> {
    network: &'a Network,
    /// [`Fingerprinter::step`] of each unit, by its index in the network: a part's units are
    /// fingerprinted as steps (F504) and as wholes (F503), the second from the first.
    steps: Vec<Option<(u128, u128)>>,
    objects: Vec<Option<u128>>,
    /// [`label_print`] of each symbol, by symbol.
    symbols: Vec<Option<u128>>,
}

impl<'a> Fingerprinter<'a> {
    pub fn new(network: &'a Network) -> Fingerprinter<'a> {
        Fingerprinter {
            network,
            steps: vec![None; network.units.len()],
            objects: vec![None; network.objects.len()],
            symbols: vec![None; network.symbols.len()],
        }
    }

    /// [`label_print`] of a symbol's text.
    fn symbol(&mut self, symbol: Symbol) -> u128 {
        let slot = &mut self.symbols[symbol.0 as usize];
        *slot.get_or_insert_with(|| label_print(self.network.symbols.resolve(symbol)))
    }

    /// The fingerprint of the key ([`FunctionalUnit::key`]) of the network's unit `index`:
    /// of its step's and its outputs' fingerprints, which together are the key (the motion,
    /// the inputs and the outputs, each side a multiset).
    pub fn unit(&mut self, index: usize) -> u128 {
        let (step, made) = self.step(index);
        let mut bytes = [0u8; 32];
        bytes[..16].copy_from_slice(&step.to_le_bytes());
        bytes[16..].copy_from_slice(&made.to_le_bytes());
        xxh3_128(&bytes)
    }

    /// The fingerprints of the step of the network's unit `index` (its motion and its inputs
    /// as a multiset) and of its outputs (a multiset): two units with the same step and other
    /// outputs conflict (F504). Computed once per unit.
    pub fn step(&mut self, index: usize) -> (u128, u128) {
        if let Some(known) = self.steps[index] {
            return known;
        }
        let unit: &FunctionalUnit = &self.network.units[index];
        let (inputs, outputs) = self.sides(unit);
        let mut step = Buffer::new();
        step.extend_from_slice(&self.symbol(unit.motion.label).to_le_bytes());
        for part in &inputs {
            step.extend_from_slice(&part.to_le_bytes());
        }
        let mut made = Buffer::new();
        for part in &outputs {
            made.extend_from_slice(&part.to_le_bytes());
        }
        let prints = (xxh3_128(&step), xxh3_128(&made));
        self.steps[index] = Some(prints);
        prints
    }

    /// The fingerprints of a unit's inputs and of its outputs, each side sorted (multisets:
    /// sorted by fingerprint, as the key sorts by id).
    fn sides(&mut self, unit: &FunctionalUnit) -> (SmallVec<[u128; 8]>, SmallVec<[u128; 8]>) {
        let mut inputs: SmallVec<[u128; 8]> = unit.input_ids().map(|o| self.object(o)).collect();
        let mut outputs: SmallVec<[u128; 8]> = unit.output_ids().map(|o| self.object(o)).collect();
        inputs.sort_unstable();
        outputs.sort_unstable();
        (inputs, outputs)
    }

    /// An object's fingerprint: its label and its state set (states sorted by fingerprint, so
    /// the symbol order of the network does not count).
    pub fn object(&mut self, id: ObjectId) -> u128 {
        if let Some(known) = self.objects[id.0 as usize] {
            return known;
        }
        let states = self.states(id);
        let label = self.symbol(self.network.object(id).label);
        let print = prints_print(label, states.iter().map(|&(print, _)| print));
        self.objects[id.0 as usize] = Some(print);
        print
    }

    /// The fingerprint of each state of an object with the state's index among its states,
    /// sorted by fingerprint.
    pub fn states(&mut self, id: ObjectId) -> SmallVec<[(u128, usize); 8]> {
        let network = self.network;
        let object = network.object(id);
        let mut states: SmallVec<[(u128, usize); 8]> = SmallVec::new();
        for (index, state) in object.states.iter().enumerate() {
            let mut bytes = Buffer::new();
            bytes.extend_from_slice(&self.symbol(state.name).to_le_bytes());
            match &state.relation {
                Relation::None => bytes.push(0),
                Relation::Object(o) => {
                    bytes.push(1);
                    bytes.extend_from_slice(&self.symbol(*o).to_le_bytes());
                }
                Relation::Ingredients(items) => {
                    bytes.push(2);
                    // A set: sorted by each item's print, not by symbol number.
                    let mut items: SmallVec<[u128; 8]> =
                        items.iter().map(|&i| self.symbol(i)).collect();
                    items.sort_unstable();
                    for item in items {
                        bytes.extend_from_slice(&item.to_le_bytes());
                    }
                }
            }
            states.push((xxh3_128(&bytes), index));
        }
        states.sort_unstable();
        states
    }
}

/// The fingerprint of an object of this label and these state fingerprints (in their sorted
/// order): the one [`Fingerprinter::object`] gives, also for an object that is not interned
/// (an object with one state left out, for F505).
pub fn object_print(label: &str, states: impl Iterator<Item = u128>) -> u128 {
    prints_print(label_print(label), states)
}

/// [`object_print`] from the label's print.
fn prints_print(label: u128, states: impl Iterator<Item = u128>) -> u128 {
    let mut bytes = Buffer::new();
    bytes.extend_from_slice(&label.to_le_bytes());
    for state in states {
        bytes.extend_from_slice(&state.to_le_bytes());
    }
    xxh3_128(&bytes)
}

/// The fingerprint of a label's text: the same label in every part of a file. Every other
/// fingerprint is taken of these (16 bytes each, so `ab`+`c` and `a`+`bc` differ).
pub fn label_print(label: &str) -> u128 {
    xxh3_128(label.as_bytes())
}
