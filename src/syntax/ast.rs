//! The syntax tree: every line of the file with the span of every field, and the grouping of
//! lines into functional units. Nothing is thrown away, so the file can be printed back byte for
//! byte and every diagnostic can underline exact columns.

use crate::source::Span;
use smallvec::SmallVec;

/// Small inline vectors: most lines have at most four fields and most objects a few states, so
/// these never touch the allocator in the common case.
pub type Fields = SmallVec<[Field; 4]>;

/// A parsed file. A [`Line`] owns no heap memory: what varies in length (fields, extra fields,
/// ingredient items, motion lines) lives in the file's flat lists and a line names where, so a
/// file of a million lines is a few large buffers, freed without visiting each line.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SyntaxFile {
    /// The file began with a UTF-8 byte order mark (its 3 bytes come before the first line).
    pub bom: bool,
    pub lines: Vec<Line>,
    pub units: Vec<UnitSyntax>,
    /// The fields of every line, line after line; a [`Line`] names its range.
    pub fields: Vec<Field>,
    /// Lists of spans named by a [`SpanList`]: extra fields and ingredient items.
    pub spans: Vec<Span>,
    /// The contents of the motion lines, named by [`LineKind::Motion`].
    pub motions: Vec<MotionLine>,
    /// Whether any `O`, `S` or `M` tag carries an id (`O278`): most files have none, and the
    /// id rules then need not look at a line.
    pub numbered: bool,
    /// The 0-based index, in the whole source, of this tree's first line: not 0 when it is
    /// the tree of one part of a large file ([`crate::syntax::parser::split`]).
    pub first_line: usize,
    /// Whether any comment line has a key (`# foon: allow ...`, `# Source: ...`): most parts of
    /// a large network have none, and the allows need not be looked for line by line.
    pub keyed_comments: bool,
    /// Per kind of tagged line (`O`, `S`, `M`): how many lines carry no id, and the first of
    /// them (counted as lines are made, so the id rules need not walk an unnumbered file).
    pub untagged: [(usize, Span); 3],
}

impl SyntaxFile {
    /// The fields of one line (the first is the tag).
    pub fn fields_of(&self, line: &Line) -> &[Field] {
        self.fields
            .get(line.fields.start as usize..line.fields.end as usize)
            .unwrap_or(&[])
    }

    /// The spans of a list (extra fields, ingredient items).
    pub fn spans(&self, list: SpanList) -> &[Span] {
        self.spans
            .get(list.start as usize..list.end as usize)
            .unwrap_or(&[])
    }

    /// The content of a motion line.
    pub fn motion(&self, id: MotionId) -> &MotionLine {
        &self.motions[id.0 as usize]
    }
}

/// Where a list of spans is in [`SyntaxFile::spans`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SpanList {
    pub start: u32,
    pub end: u32,
}

impl SpanList {
    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }
}

/// A motion line's index in [`SyntaxFile::motions`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MotionId(pub u32);

/// Where a line's fields are in [`SyntaxFile::fields`]. One flat array for the whole file keeps
/// a line small (a large network has millions of them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FieldRange {
    pub start: u32,
    pub end: u32,
}

/// How the fields of a line are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Separator {
    /// Tabs (or a single field, no separator at all).
    #[default]
    Tabs,
    /// Runs of two or more spaces and no tab, as in the seed paper's example.
    Spaces,
}

/// `Copy`, so the compiler holds that a line owns no heap memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Line {
    /// The line's content, without its line ending.
    pub span: Span,
    /// The line ending (`\n` or `\r\n`), empty on a last line without one.
    pub newline: Span,
    pub separator: Separator,
    /// Fields, trimmed of surrounding spaces (see [`SyntaxFile::fields_of`]).
    pub fields: FieldRange,
    pub kind: LineKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// The text without surrounding spaces (empty span at the field's start if blank).
    pub span: Span,
    /// Everything between the separators, spaces included.
    pub raw: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineKind {
    Blank,
    /// `# ...`; `key` is set for `# Key: value` lines such as `# Source:`.
    Comment {
        key: Option<Span>,
        value: Span,
    },
    /// `//`
    Separator,
    Object(ObjectLine),
    State(StateLine),
    /// Motion lines are the largest and the rarest: kept aside (see [`SyntaxFile::motion`]).
    Motion(MotionId),
    /// A line whose tag is not one of `O`, `S`, `M`, `//`, `#`.
    Unknown,
}

/// The tag of an `O`, `S` or `M` line, with its optional number (`O278`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tag {
    pub span: Span,
    pub number: Option<(u32, Span)>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObjectLine {
    pub tag: Tag,
    pub label: Option<Span>,
    /// The moves flag as written (`0`, `1`, or something the linter rejects).
    pub flag: Option<Span>,
    pub category: Option<Span>,
    /// The `!` that marks a goal object.
    pub goal: Option<Span>,
    /// Fields beyond the ones the format knows (see [`SyntaxFile::spans`]).
    pub extra: SpanList,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateLine {
    pub tag: Tag,
    pub name: Option<Span>,
    pub value: Option<StateValue>,
    pub extra: SpanList,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateValue {
    /// `[label]`; `inner` is the label.
    Object { span: Span, inner: Span },
    /// `{a,b}`; items are trimmed, empty items (stray commas) are dropped (see
    /// [`SyntaxFile::spans`]).
    Ingredients { span: Span, items: SpanList },
    /// Anything the parser could not read; a diagnostic says why.
    Malformed { span: Span },
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MotionLine {
    pub tag: Tag,
    pub label: Option<Span>,
    /// The trailing `*` of a composite motion (`pour*`).
    pub composite: Option<Span>,
    pub times: Times,
    /// Weighted FOON's `Robot` or `Human`.
    pub performer: Option<Span>,
    /// Weighted FOON's success rate field.
    pub rate: Option<Span>,
    pub extra: SpanList,
}

/// A point in the video.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Time {
    pub span: Span,
    pub seconds: u32,
    /// Number of `:`-separated parts: 2 for `m:ss`, 3 for `h:mm:ss`.
    pub parts: u8,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeStyle {
    /// `<start,end>` or `<a-b,c-d>`
    Angle,
    /// `start⇥end` (the indexed dialect)
    Fields,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Times {
    /// No time fields (merged networks).
    None,
    /// `<Assumed>` or `Assumed⇥Assumed`; `spans` are the words as written (case is checked).
    Assumed {
        style: TimeStyle,
        spans: SmallVec<[Span; 2]>,
    },
    Intervals {
        style: TimeStyle,
        intervals: SmallVec<[(Time, Time); 1]>,
        span: Span,
    },
    /// Unreadable times; the parser reported why.
    Malformed { span: Span },
}

/// An object line and the state lines that follow it.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ObjectSyntax {
    /// Index of the `O` line in [`SyntaxFile::lines`].
    pub line: usize,
    pub states: SmallVec<[usize; 4]>,
}

/// The lines between two `//` separators.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct UnitSyntax {
    /// First and one-past-last line index of the unit's content (comments inside included).
    pub first_line: usize,
    pub end_line: usize,
    pub inputs: SmallVec<[ObjectSyntax; 3]>,
    /// Line indices of every `M` line; a well-formed unit has exactly one.
    pub motions: SmallVec<[usize; 1]>,
    pub outputs: SmallVec<[ObjectSyntax; 2]>,
    /// State lines with no object before them in the unit.
    pub orphan_states: SmallVec<[usize; 1]>,
    /// Line index of the closing `//`, if any.
    pub terminator: Option<usize>,
    /// Comment lines inside the unit (e.g. `# from:` provenance).
    pub comments: SmallVec<[usize; 1]>,
}

impl UnitSyntax {
    pub fn is_empty(&self) -> bool {
        self.inputs.is_empty()
            && self.motions.is_empty()
            && self.outputs.is_empty()
            && self.orphan_states.is_empty()
    }
}
