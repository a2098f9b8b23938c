//! Output: diagnostics and results as text, JSON and (for plans) DOT.

pub mod atomic;
pub mod human;
pub mod json_report;
pub mod text;
