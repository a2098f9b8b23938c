//! The model: interned objects and states, functional units, and networks with their indexes.
//! Equality is canonical: state order, ingredient order and repeats do not matter, and times,
//! moves flags and ids are not part of a unit's identity.

pub mod fingerprint;
pub mod hash32;
pub mod interner;
pub mod lower;
pub mod network;
pub mod object;
pub mod unit;

pub use interner::{Interner, Symbol};
pub use lower::{WrittenSymbols, lower_file, lower_file_in, lower_file_recording};
pub use network::{Network, NetworkIndex};
pub use object::{Object, ObjectId, ObjectTable, Relation, State};
pub use unit::{
    FunctionalUnit, Motion, MotionTimes, Origin, Performer, UnitKey, UnitObject, UnitObjects,
};
