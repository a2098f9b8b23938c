//! Output: diagnostics and results as text (human, concise), JSON, SARIF, GitHub annotations and
//! (for plans) DOT; safe file and stdout writing.

pub mod atomic;
pub mod concise;
pub mod diff;
pub mod early_sync;
pub mod file_name;
pub mod full_message;
pub mod github;
pub mod human;
pub mod json_report;
pub mod plural;
pub mod positions;
pub mod report;
pub mod rule_docs;
pub mod sarif;
pub mod statistics;
pub mod stdout;
pub mod text;
