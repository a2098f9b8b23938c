//! Inline suppressions, as ruff's `# noqa`: a comment `# foon: allow F703, multiple-motions`
//! (codes, code prefixes or rule names, separated by commas or spaces) on its own line.
//!
//! - Before the first unit (no `O`, `S`, `M` or `//` line above it): the whole file.
//! - Anywhere else: the line below it (the next line that is not blank or a comment). FOON has
//!   no comments after the fields (F103), so an allow stands above its line.
//!
//! An allow that suppresses nothing, names an unknown rule, or a `# foon:` comment that is not
//! an allow, is itself reported: F001 (unused-allow), as ruff's RUF100. Findings of the run's
//! checks across files (labels, ids) are suppressed as well as a file's own.

use crate::config::Selector;
use crate::diagnostic::{Diagnostic, Edit, Fix};
use crate::rule::declare_rule;
use crate::source::{FileId, Source, Span};
use crate::syntax::SyntaxFile;
use crate::syntax::ast::LineKind;

/// Which findings an allow covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    File,
    /// The findings whose primary span starts on the first line after this offset that is not
    /// blank or a comment.
    LineAfter(u32),
}

/// One rule named by an allow.
#[derive(Debug, Clone)]
pub struct Entry {
    pub span: Span,
    /// The rules, or why the text names none.
    pub selector: Result<Selector, String>,
}

/// One `# foon:` comment.
#[derive(Debug, Clone)]
pub struct Allow {
    /// The comment line, without its line ending.
    pub line: Span,
    /// The same with its line ending (what deleting the comment removes).
    pub whole_line: Span,
    /// The text after `# foon:`.
    pub value: Span,
    pub scope: Scope,
    pub entries: Vec<Entry>,
    /// Set when the comment is not `allow` followed by rules.
    pub problem: Option<String>,
}

/// The `# foon:` comments of a parsed file or part; `after_content` says whether FOON lines
/// come before the tree's first line (a later part of a file cut in parts).
pub fn collect(syntax: &SyntaxFile, source: &Source, after_content: bool) -> Vec<Allow> {
    let mut allows = Vec::new();
    if !syntax.keyed_comments {
        return allows;
    }
    let mut content = after_content;
    for line in &syntax.lines {
        let (key, value) = match line.kind {
            LineKind::Blank => continue,
            LineKind::Comment { key, value } => (key, value),
            _ => {
                content = true;
                continue;
            }
        };
        if key.is_none_or(|k| source.slice(k) != "foon") {
            continue;
        }
        let scope = if content {
            Scope::LineAfter(line.newline.end.max(line.span.end))
        } else {
            Scope::File
        };
        allows.push(parse(
            source,
            line.span,
            line.span.cover(line.newline),
            value,
            scope,
        ));
    }
    allows
}

fn parse(source: &Source, line: Span, whole_line: Span, value: Span, scope: Scope) -> Allow {
    let text = source.slice(value);
    let word_end = text.find(|c: char| c.is_whitespace()).unwrap_or(text.len());
    let mut allow = Allow {
        line,
        whole_line,
        value,
        scope,
        entries: Vec::new(),
        problem: None,
    };
    if &text[..word_end] != "allow" {
        allow.problem = Some(format!(
            "`# foon: {}` is not a directive foon knows: it reads `# foon: allow CODES`",
            text.trim()
        ));
        return allow;
    }
    let mut at = word_end;
    for piece in text[word_end..].split([',', ' ', '\t']) {
        let start = value.start as usize + at + (piece.len() - piece.trim_start().len());
        at += piece.len() + 1;
        let trimmed = piece.trim();
        if trimmed.is_empty() {
            continue;
        }
        allow.entries.push(Entry {
            span: Span::new(start, start + trimmed.len()),
            selector: Selector::parse(trimmed),
        });
    }
    if allow.entries.is_empty() {
        allow.problem = Some("`# foon: allow` names no rule".into());
    }
    allow
}

/// The line an allow of [`Scope::LineAfter`] covers: from its start to its end.
fn covered_line(text: &str, after: usize) -> Option<(u32, u32)> {
    let mut start = after.min(text.len());
    while start < text.len() {
        let end = text[start..].find('\n').map_or(text.len(), |i| start + i);
        let line = text[start..end].trim();
        if !line.is_empty() && !line.starts_with('#') {
            return Some((start as u32, end as u32));
        }
        start = end + 1;
    }
    None
}

/// Removes the findings of `file` that its allows cover from `diagnostics` (one file's, in
/// any order), and adds an F001 for each allow that covered nothing or is malformed.
pub fn apply(source: &Source, file: FileId, allows: &[Allow], diagnostics: &mut Vec<Diagnostic>) {
    if allows.is_empty() {
        return;
    }
    // Per allow: the line it covers (none for the file scope), and per entry whether used.
    let lines: Vec<Option<(u32, u32)>> = allows
        .iter()
        .map(|a| match a.scope {
            Scope::File => None,
            Scope::LineAfter(after) => {
                Some(covered_line(&source.text, after as usize).unwrap_or((u32::MAX, u32::MAX)))
            }
        })
        .collect();
    let file_wide: Vec<usize> = (0..allows.len()).filter(|&i| lines[i].is_none()).collect();
    // The line allows by the start of their line, for a binary search per finding.
    let mut by_line: Vec<(u32, u32, usize)> = (0..allows.len())
        .filter_map(|i| lines[i].map(|(s, e)| (s, e, i)))
        .collect();
    by_line.sort_unstable();
    let mut used: Vec<Vec<bool>> = allows
        .iter()
        .map(|a| vec![false; a.entries.len()])
        .collect();
    let mark = |i: usize, code: &str, used: &mut Vec<Vec<bool>>| {
        let mut hit = false;
        for (e, entry) in allows[i].entries.iter().enumerate() {
            if entry.selector.as_ref().is_ok_and(|s| s.matches(code)) {
                used[i][e] = true;
                hit = true;
            }
        }
        hit
    };
    diagnostics.retain(|d| {
        if d.file != file || d.is(&F001) {
            return true;
        }
        // The allows of the finding's line first; the file's only for what they leave.
        let mut suppressed = false;
        let at = d.span.start;
        let first = by_line.partition_point(|&(s, _, _)| s <= at);
        for &(start, end, i) in by_line[..first].iter().rev() {
            if start != by_line[first - 1].0 {
                break; // only the allows of the line that holds `at`
            }
            if at <= end {
                suppressed |= mark(i, d.code(), &mut used);
            }
        }
        if !suppressed {
            for &i in &file_wide {
                suppressed |= mark(i, d.code(), &mut used);
            }
        }
        !suppressed
    });
    // An allow of F001 itself is never unused: it is there for the findings below.
    let mut found = Vec::new();
    for (i, allow) in allows.iter().enumerate() {
        if let Some(problem) = &allow.problem {
            found.push(
                Diagnostic::new(&F001, file, allow.line, problem.clone())
                    .with_label("this comment suppresses nothing")
                    .with_help("write `# foon: allow F703` (codes, code prefixes or rule names, separated by commas)"),
            );
            continue;
        }
        let unknown: Vec<&Entry> = allow
            .entries
            .iter()
            .filter(|e| e.selector.is_err())
            .collect();
        for entry in &unknown {
            let why = entry.selector.as_ref().err().cloned().unwrap_or_default();
            found.push(
                Diagnostic::new(
                    &F001,
                    file,
                    entry.span,
                    format!("this allow names no rule: {why}"),
                )
                .with_label("not a rule")
                .with_help("`foon explain` lists every code and rule name"),
            );
        }
        let unused: Vec<usize> = (0..allow.entries.len())
            .filter(|&e| {
                !used[i][e]
                    && allow.entries[e]
                        .selector
                        .as_ref()
                        .is_ok_and(|s| !s.matches(F001.code))
            })
            .collect();
        if unused.is_empty() {
            continue;
        }
        let names: Vec<String> = unused
            .iter()
            .map(|&e| format!("`{}`", source.slice(allow.entries[e].span)))
            .collect();
        let place = match allow.scope {
            Scope::File => "in this file",
            Scope::LineAfter(_) => "on the line below",
        };
        let kept: Vec<&str> = (0..allow.entries.len())
            .filter(|e| !unused.contains(e) && allow.entries[*e].selector.is_ok())
            .map(|e| source.slice(allow.entries[e].span))
            .collect();
        let first = allow.entries[unused[0]].span;
        let mut d = Diagnostic::new(
            &F001,
            file,
            first,
            format!("unused allow: no finding of {} {place}", names.join(", ")),
        )
        .with_label("suppresses nothing");
        for &e in &unused[1..] {
            d = d.with_secondary(file, allow.entries[e].span, "suppresses nothing either");
        }
        d = if kept.is_empty() {
            d.with_help("delete the comment").with_fix(Fix::safe(
                "delete the unused allow",
                vec![Edit::replace(allow.whole_line, "")],
            ))
        } else {
            let value = format!("allow {}", kept.join(", "));
            d.with_help(format!("write `# foon: {value}`"))
                .with_fix(Fix::safe(
                    "remove the unused rules from the allow",
                    vec![Edit::replace(allow.value, value)],
                ))
        };
        found.push(d);
    }
    // F001 is allowed like any rule, by an allow of the same scope (the file, or its line).
    let allows_f001 = |d: &Diagnostic| {
        allows.iter().zip(&lines).any(|(a, line)| {
            let names = a
                .entries
                .iter()
                .any(|e| e.selector.as_ref().is_ok_and(|s| s.matches(F001.code)));
            names && line.is_none_or(|(s, e)| s <= d.span.start && d.span.start <= e)
        })
    };
    diagnostics.extend(found.into_iter().filter(|d| !allows_f001(d)));
}

/// [`apply`] for a whole run: `allows` holds each file's allows (by file id, empty for most);
/// `diagnostics` (sorted by file) stay sorted as [`super::lint_with`] sorts them.
pub fn apply_all(
    db: &crate::source::SourceDb,
    allows: &[Vec<Allow>],
    diagnostics: &mut Vec<Diagnostic>,
) {
    if allows.iter().all(Vec::is_empty) {
        return;
    }
    let mut by_file: Vec<Vec<Diagnostic>> = vec![Vec::new(); db.len()];
    let mut elsewhere = Vec::new();
    for d in diagnostics.drain(..) {
        match by_file.get_mut(d.file.0 as usize) {
            Some(list) => list.push(d),
            None => elsewhere.push(d),
        }
    }
    for (index, list) in by_file.iter_mut().enumerate() {
        if let Some(allows) = allows.get(index).filter(|a| !a.is_empty()) {
            let file = FileId(index as u32);
            apply(db.get(file), file, allows, list);
            list.sort_by_key(|d| (d.span.start, d.span.end, d.code()));
        }
    }
    diagnostics.extend(by_file.into_iter().flatten());
    diagnostics.extend(elsewhere);
}

// The rule reported here.

declare_rule! {
    F001 {
        name: "unused-allow",
        family: Suppression,
        severity: Warning,
        fix: Sometimes,
        summary: "A `# foon: allow` comment suppresses nothing, names an unknown rule, or a `# foon:` comment is not an allow.",
        explanation: "An allow that covers no finding is left over from an error since fixed; kept, it would hide the next real finding of that rule on its line or in its file. A `# foon: ignore` or a misspelt code suppresses nothing at all. As ruff's unused-noqa (RUF100), a warning: it fails the run under `--deny warnings`, and its fix deletes the comment or the rules it does not use. An allow before the first unit covers the whole file; anywhere else, the line below it (see docs/configuration.md).",
        bad: "# foon: allow F703   (no upper-case label in the file)\nO\tegg\t1\n",
        good: "# foon: allow F703\nO\tEgg\t1\n",
    }
}
