//! Functional units: input objects, one motion, output objects.

use super::interner::Symbol;
use super::object::ObjectId;
use crate::source::{FileId, Span};

/// When a motion happens in the video. Not part of a unit's identity.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum MotionTimes {
    #[default]
    None,
    Assumed,
    /// `(start, end)` in seconds; nearly always one, kept inline.
    Intervals(smallvec::SmallVec<[(u32, u32); 1]>),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Performer {
    Robot,
    Human,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// The label without the composite `*`.
    pub label: Symbol,
    /// Written with a trailing `*`: the unit stands for several steps.
    pub composite: bool,
    pub times: MotionTimes,
    pub performer: Option<Performer>,
    /// Weighted FOON's success rate on the motion line.
    pub rate: Option<f64>,
    pub span: Span,
}

/// An object as it takes part in one unit.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitObject {
    pub object: ObjectId,
    /// The moves flag (`1`: the object is manipulated); merged networks omit it.
    pub moves: Option<bool>,
    pub category: Option<u32>,
    /// Marked `!` as a goal.
    pub goal: bool,
    /// The `O` line and its states.
    pub span: Span,
}

/// Where a unit was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Origin {
    pub file: FileId,
    /// From the unit's first line to its last (the `//` excluded).
    pub span: Span,
    /// 1-based line of the unit's first object.
    pub line: u32,
}

/// A unit's inputs or outputs: a few objects, kept inline (a merge makes a million units, and
/// two heap buffers each were a tenth of its allocations).
pub type UnitObjects = smallvec::SmallVec<[UnitObject; 3]>;

#[derive(Debug, Clone, PartialEq)]
pub struct FunctionalUnit {
    pub inputs: UnitObjects,
    pub motion: Motion,
    pub outputs: UnitObjects,
    pub origin: Origin,
}

/// A unit's identity: its motion label and its input and output objects as multisets.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct UnitKey {
    pub motion: Symbol,
    pub inputs: Box<[ObjectId]>,
    pub outputs: Box<[ObjectId]>,
}

impl FunctionalUnit {
    pub fn key(&self) -> UnitKey {
        self.key_with(|id| id)
    }

    /// The key after mapping each object, e.g. to a coarser object for a lower merge level.
    pub fn key_with(&self, mut map: impl FnMut(ObjectId) -> ObjectId) -> UnitKey {
        let mut inputs: Vec<ObjectId> = self.inputs.iter().map(|o| map(o.object)).collect();
        let mut outputs: Vec<ObjectId> = self.outputs.iter().map(|o| map(o.object)).collect();
        inputs.sort_unstable();
        outputs.sort_unstable();
        UnitKey {
            motion: self.motion.label,
            inputs: inputs.into(),
            outputs: outputs.into(),
        }
    }

    pub fn input_ids(&self) -> impl Iterator<Item = ObjectId> + '_ {
        self.inputs.iter().map(|o| o.object)
    }

    pub fn output_ids(&self) -> impl Iterator<Item = ObjectId> + '_ {
        self.outputs.iter().map(|o| o.object)
    }
}
