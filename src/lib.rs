//! foon: a toolkit for FOON (functional object-oriented network) annotations.
//!
//! The pipeline, one module a stage: [`syntax`] (lexer, lossless parser, printer) → [`model`]
//! (interned objects, units, networks) → [`lint`] / [`fmt`] → [`output`]. Every command of the
//! binary is a library function here; `main.rs` only parses arguments and sets exit codes.

// A diagnostic is the error value of the readers; it is returned once per bad file, so its size
// (spans, notes, help) matters less than keeping it whole.
#![allow(clippy::result_large_err)]

pub mod commands;
pub mod config;
pub mod convert;
pub mod diagnostic;
pub mod dispose;
pub mod file_kind;
pub mod fmt;
pub mod json;
pub mod lint;
pub mod lsp;
pub mod merge;
pub mod model;
pub mod motions;
pub mod output;
pub mod pipeline;
pub mod plan;
pub mod rule;
pub mod source;
pub mod syntax;
#[cfg(feature = "synthetic")]
pub mod synthetic;
pub mod workspace;

pub use diagnostic::{Applicability, Diagnostic, Edit, Fix, Severity, Summary};
pub use file_kind::FileKind;
pub use fmt::format_source;
pub use lint::{LintReport, lint};
pub use rule::Rule;
pub use source::{FileId, Source, SourceDb, Span};
pub use syntax::parse;
