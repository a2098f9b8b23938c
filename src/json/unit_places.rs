//! The few places of a foon subgraph unit record that the lines of its text stand for: each
//! object's `{` and label, the motion's record and label, the record itself. A merged network
//! has a million records, and a tree of every value of each ([`super::positions`]) cost a
//! fifth of reading one; these are found by one walk that skips every other value whole.
//!
//! The walk reads a record serde has already read (valid JSON of the unit schema: each key
//! once), so it finds what the tree finds; when the record is not what it expects it says so,
//! and the caller uses the tree.

use super::layout::{elements, members, skip_value, skip_ws};
use super::positions::key_is;
use crate::source::Span;

/// The places of one unit record, in its source's offsets.
#[derive(Debug, Default)]
pub struct UnitPlaces {
    /// The whole record.
    pub record: Span,
    pub inputs: Vec<ObjectPlaces>,
    pub outputs: Vec<ObjectPlaces>,
    /// The `motion` record, and its `label`.
    pub motion: Option<Span>,
    pub motion_label: Option<Span>,
}

/// An object record's places.
#[derive(Debug, Clone, Copy)]
pub struct ObjectPlaces {
    /// The whole object record.
    pub record: Span,
    /// Its `label` value (quotes included).
    pub label: Option<Span>,
}

impl UnitPlaces {
    /// Finds the places of `text`, one unit record whose first byte is at `base` in its
    /// source; `false` (and places not to be used) when it is not an object of the expected
    /// members.
    pub fn scan(&mut self, text: &str, base: usize) -> bool {
        self.inputs.clear();
        self.outputs.clear();
        self.motion = None;
        self.motion_label = None;
        self.walk(text.as_bytes(), base).is_some()
    }

    fn walk(&mut self, b: &[u8], base: usize) -> Option<()> {
        let span = |start: usize, end: usize| Span::new(base + start, base + end);
        let start = skip_ws(b, 0);
        let end = members(b, start, |b, key, value| {
            let side = if key_is(b, key, "inputs") {
                Some(&mut self.inputs)
            } else if key_is(b, key, "outputs") {
                Some(&mut self.outputs)
            } else {
                None
            };
            if let Some(objects) = side {
                elements(b, value, |b, object| {
                    let (end, label) = labelled(b, object)?;
                    objects.push(ObjectPlaces {
                        record: span(object, end),
                        label: label.map(|(s, e)| span(s, e)),
                    });
                    Some(end)
                })
            } else if key_is(b, key, "motion") {
                let (end, label) = labelled(b, value)?;
                self.motion = Some(span(value, end));
                self.motion_label = label.map(|(s, e)| span(s, e));
                Some(end)
            } else {
                skip_value(b, value)
            }
        })?;
        self.record = span(start, end);
        Some(())
    }
}

/// Walks the record whose `{` is at `at` (an object or the motion): the byte after it, and
/// where its `label` value starts and ends.
fn labelled(b: &[u8], at: usize) -> Option<(usize, Option<(usize, usize)>)> {
    let mut label = None;
    let end = members(b, at, |b, key, value| {
        let end = skip_value(b, value)?;
        if key_is(b, key, "label") {
            label = Some((value, end));
        }
        Some(end)
    })?;
    Some((end, label))
}
