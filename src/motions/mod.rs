//! The success-rate file (`motion⇥probability`, one a line) and the checks of motions against
//! it.

use crate::diagnostic::{Diagnostic, Edit, Fix};
use crate::rule::declare_rule;
use crate::source::{FileId, Source, Span};
use rustc_hash::FxHashMap;

pub mod nearest;

/// One `motion⇥rate` line.
#[derive(Debug, Clone, PartialEq)]
pub struct RateEntry {
    pub motion: String,
    pub rate: f64,
    /// The motion name's span, and the whole line's.
    pub name_span: Span,
    pub line_span: Span,
}

/// A parsed rate file.
#[derive(Debug, Clone, Default)]
pub struct RateTable {
    pub file: FileId,
    pub entries: Vec<RateEntry>,
    index: FxHashMap<String, usize>,
    /// The entries' motions sorted for "did you mean", built on the first question.
    nearest: std::sync::Arc<std::sync::OnceLock<nearest::NearestNames>>,
    /// Suggestions already made, per name asked: a large network asks for the same unknown
    /// motion on every line that uses it.
    suggested: std::sync::Arc<std::sync::Mutex<FxHashMap<String, Option<u32>>>>,
}

impl RateTable {
    /// The rate of a motion; a composite `pour*` falls back to `pour` unless listed itself.
    pub fn rate(&self, motion: &str) -> Option<f64> {
        self.entry(motion).map(|e| e.rate)
    }

    pub fn entry(&self, motion: &str) -> Option<&RateEntry> {
        let found = self
            .index
            .get(motion)
            .or_else(|| self.index.get(motion.strip_suffix('*')?.trim_end()));
        found.map(|&i| &self.entries[i])
    }

    /// The listed motion closest to `motion` (for "did you mean"), if it is close: within an
    /// optimal-string-alignment distance (a swap of two neighbours is one slip, as an insertion,
    /// deletion or substitution is) of a third of its length (at least 1), the first name in
    /// order of distance then name. The names are searched through a sorted index built on the
    /// first question ([`nearest`]), and a name is looked up once per table.
    pub fn suggest(&self, motion: &str) -> Option<&str> {
        let cached = self
            .suggested
            .lock()
            .ok()
            .and_then(|c| c.get(motion).copied());
        let found = match cached {
            Some(found) => found,
            None => {
                let found = self.closest(motion);
                if let Ok(mut cache) = self.suggested.lock() {
                    cache.insert(motion.to_string(), found);
                }
                found
            }
        };
        found.map(|i| self.entries[i as usize].motion.as_str())
    }

    fn closest(&self, motion: &str) -> Option<u32> {
        let limit = (motion.chars().count() / 3).max(1);
        let name = |i: u32| self.entries[i as usize].motion.as_str();
        self.nearest
            .get_or_init(|| nearest::NearestNames::new(self.entries.len(), name))
            .nearest(name, motion, limit)
    }
}

/// Whether a text looks like a rate file: every line that is not blank or a comment is a label
/// and a number.
pub fn looks_like_rate_file(text: &str) -> bool {
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .peekable();
    lines.peek().is_some() && lines.all(is_rate_line)
}

/// `motion⇥rate` (exactly two TAB-separated fields), or `motion rate` on a line with no TAB; the
/// motion is not a FOON tag, so `O⇥egg⇥1` is not a rate line.
fn is_rate_line(line: &str) -> bool {
    let (name, rate) = if line.contains('\t') {
        match line.split_once('\t') {
            Some((name, rate)) if !rate.contains('\t') => (name.trim(), rate.trim()),
            _ => return false,
        }
    } else {
        match line.rsplit_once(' ') {
            Some((name, rate)) => (name.trim(), rate.trim()),
            None => return false,
        }
    };
    let mut chars = name.split([' ', '\t']).next().unwrap_or("").chars();
    let tag_like =
        matches!(chars.next(), Some('O' | 'S' | 'M')) && chars.all(|c| c.is_ascii_digit());
    !name.is_empty() && !tag_like && !name.starts_with("//") && rate.parse::<f64>().is_ok()
}

/// Parses a rate file. Problems are diagnostics with exact positions; good lines are kept.
pub fn parse_rates(source: &Source, file: FileId) -> (RateTable, Vec<Diagnostic>) {
    let mut table = RateTable {
        file,
        ..RateTable::default()
    };
    let mut diagnostics = Vec::new();
    // Lines that list a motion again: (its entry, the repeat's name span).
    let mut repeats: Vec<(usize, Span)> = Vec::new();
    let mut offset = 0;
    let text = source.text.strip_prefix('\u{feff}').unwrap_or(&source.text);
    let base = source.text.len() - text.len();
    for raw in text.split_inclusive('\n') {
        let start = base + offset;
        offset += raw.len();
        let line = raw.trim_end_matches(['\n', '\r']);
        let line_span = Span::new(start, start + line.len());
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let Some((name, rate)) = line.rsplit_once('\t') else {
            let d = Diagnostic::new(&F901, file, line_span, "rate line without a TAB")
                .with_label("expected `motion⇥rate`");
            diagnostics.push(match line.rsplit_once(' ') {
                Some((name, rate)) if rate.parse::<f64>().is_ok() => {
                    let name = name.trim_end();
                    let gap = Span::new(start + name.len(), start + line.len() - rate.len());
                    d.with_help(format!("put a TAB between `{name}` and `{rate}`"))
                        .with_fix(Fix::safe(
                            "put a TAB before the rate",
                            vec![Edit::replace(gap, "\t")],
                        ))
                }
                _ => d,
            });
            continue;
        };
        let name_trimmed = name.trim();
        let name_start = start + (name.len() - name.trim_start().len());
        let name_span = Span::new(name_start, name_start + name_trimmed.len());
        let rate_text = rate.trim();
        let rate_start = start + name.len() + 1 + (rate.len() - rate.trim_start().len());
        let rate_span = Span::new(rate_start, rate_start + rate_text.len());
        if name_trimmed.is_empty() {
            diagnostics.push(
                Diagnostic::new(&F903, file, line_span, "empty motion name")
                    .with_label("no motion before the TAB"),
            );
            continue;
        }
        let rate = match rate_text.parse::<f64>() {
            // `+ 0.0` turns `-0` into 0: a rate is printed back, and `-0` is no rate.
            Ok(r) if (0.0..=1.0).contains(&r) => r + 0.0,
            Ok(_) => {
                diagnostics.push(
                    Diagnostic::new(
                        &F902,
                        file,
                        rate_span,
                        format!("rate `{rate_text}` is not in [0, 1]"),
                    )
                    .with_label("a success rate is a probability"),
                );
                continue;
            }
            Err(_) => {
                diagnostics.push(
                    Diagnostic::new(
                        &F902,
                        file,
                        rate_span,
                        format!("rate `{rate_text}` is not a number"),
                    )
                    .with_label("expected a number such as 0.85"),
                );
                continue;
            }
        };
        if let Some(&first) = table.index.get(name_trimmed) {
            repeats.push((first, name_span));
            continue;
        }
        table
            .index
            .insert(name_trimmed.to_string(), table.entries.len());
        table.entries.push(RateEntry {
            motion: name_trimmed.to_string(),
            rate,
            name_span,
            line_span,
        });
    }
    if !repeats.is_empty() {
        report_repeats(&table, &repeats, &mut diagnostics);
        // In line order, as the other findings were made.
        diagnostics.sort_by_key(|d| d.span.start);
    }
    (table, diagnostics)
}

/// Repeats of one motion reported one by one; the rest are counted in a note.
const REPEATS_PER_MOTION: usize = 3;
/// Repeats of a file reported one by one (a generated file can repeat a line a million times).
const REPEATS_PER_FILE: usize = 100;

/// F904 for the first repeats of each motion, at most [`REPEATS_PER_FILE`] in all; the last
/// one reported of a motion, and the last of the file, say how many more there are.
fn report_repeats(table: &RateTable, repeats: &[(usize, Span)], out: &mut Vec<Diagnostic>) {
    let mut per_entry = vec![0usize; table.entries.len()];
    for &(entry, _) in repeats {
        per_entry[entry] += 1;
    }
    let mut seen = vec![0usize; table.entries.len()];
    let mut reported = 0;
    for &(entry, span) in repeats {
        seen[entry] += 1;
        if seen[entry] > REPEATS_PER_MOTION || reported == REPEATS_PER_FILE {
            continue;
        }
        reported += 1;
        let first = &table.entries[entry];
        let mut d = Diagnostic::new(
            &F904,
            table.file,
            span,
            format!("motion `{}` listed twice", first.motion),
        )
        .with_label("listed again")
        .with_secondary(table.file, first.line_span, "first listed here")
        .with_help("keep one line per motion");
        let later = per_entry[entry] - seen[entry];
        if seen[entry] == REPEATS_PER_MOTION && later > 0 {
            let times = if later == 1 {
                "once more".to_string()
            } else {
                format!("{later} more times")
            };
            d = d.with_note(format!(
                "`{}` is listed {times} after this line, not reported one by one",
                first.motion
            ));
        }
        out.push(d);
    }
    let unreported = repeats.len() - reported;
    if reported == REPEATS_PER_FILE
        && unreported > 0
        && let Some(last) = out.iter_mut().rev().find(|d| d.is(&F904))
    {
        last.notes.push(format!(
            "in all {} lines of this file list a motion again; the first {reported} are reported",
            repeats.len()
        ));
    }
}

/// One motion of a network with its rate and use count.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MotionUse {
    pub motion: String,
    /// `None` when the rate file lacks it.
    pub rate: Option<f64>,
    /// Distinct units that use it.
    pub units: usize,
}

/// `foon motions`: the network's motions against the rate file.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MotionReport {
    /// Every motion used, most used first (ties alphabetical).
    pub motions: Vec<MotionUse>,
    /// Used but without a rate.
    pub missing: Vec<String>,
    /// In the rate file but used by no unit.
    pub unused: Vec<String>,
}

impl MotionReport {
    pub fn new(rates: &RateTable, network: &crate::model::Network) -> MotionReport {
        let mut counts: FxHashMap<String, usize> = FxHashMap::default();
        for unit in &network.units {
            let label = network.symbols.resolve(unit.motion.label);
            let name = if unit.motion.composite {
                format!("{label}*")
            } else {
                label.to_string()
            };
            *counts.entry(name).or_default() += 1;
        }
        let mut motions: Vec<MotionUse> = counts
            .into_iter()
            .map(|(motion, units)| MotionUse {
                rate: rates.rate(&motion),
                motion,
                units,
            })
            .collect();
        motions.sort_by(|a, b| b.units.cmp(&a.units).then_with(|| a.motion.cmp(&b.motion)));
        let missing = motions
            .iter()
            .filter(|m| m.rate.is_none())
            .map(|m| m.motion.clone())
            .collect();
        let used: rustc_hash::FxHashSet<&str> = motions
            .iter()
            .flat_map(|m| {
                [
                    m.motion.as_str(),
                    m.motion.strip_suffix('*').unwrap_or(&m.motion),
                ]
            })
            .collect();
        let unused = rates
            .entries
            .iter()
            .filter(|e| !used.contains(e.motion.as_str()))
            .map(|e| e.motion.clone())
            .collect();
        MotionReport {
            motions,
            missing,
            unused,
        }
    }

    pub fn to_text(&self) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        let width = self
            .motions
            .iter()
            .map(|m| m.motion.chars().count())
            .max()
            .unwrap_or(6)
            .max(6);
        let _ = writeln!(out, "{:<width$}  {:>6}  {:>5}", "motion", "rate", "units");
        for m in &self.motions {
            let rate = m
                .rate
                .map_or_else(|| "-".to_string(), |r| format!("{r:.2}"));
            let _ = writeln!(out, "{:<width$}  {:>6}  {:>5}", m.motion, rate, m.units);
        }
        let list = |names: &[String]| {
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            }
        };
        let _ = writeln!(
            out,
            "\nused without a rate ({}): {}",
            self.missing.len(),
            list(&self.missing)
        );
        let _ = writeln!(
            out,
            "rated but never used ({}): {}",
            self.unused.len(),
            list(&self.unused)
        );
        out
    }
}

// The rules reported here.

declare_rule! {
    F901 {
        name: "rate-line-without-tab",
        family: Motions,
        severity: Error,
        fix: Safe,
        summary: "A line of a success-rate file has no TAB between the motion and its rate.",
        explanation: "A rate file is `motion⇥probability`, one motion a line; `#` comments and blank lines are allowed.",
        bad: "pour 0.85\n",
        good: "pour\t0.85\n",
    }
}

declare_rule! {
    F902 {
        name: "invalid-rate-value",
        family: Motions,
        severity: Error,
        fix: None,
        summary: "A rate in a success-rate file is not a number in [0, 1].",
        explanation: "Rates are probabilities: planning multiplies them, so a rate above 1 or below 0 breaks every comparison.",
        bad: "pour\t85\n",
        good: "pour\t0.85\n",
    }
}

declare_rule! {
    F903 {
        name: "empty-motion-name",
        family: Motions,
        severity: Error,
        fix: None,
        summary: "A line of a success-rate file has a rate but no motion name.",
        explanation: "The rate belongs to no motion.",
        bad: "\t0.85\n",
        good: "pour\t0.85\n",
    }
}

declare_rule! {
    F904 {
        name: "duplicate-rate",
        family: Motions,
        severity: Error,
        fix: None,
        summary: "A success-rate file lists one motion twice.",
        explanation: "Which of the two rates counts would depend on the reader; the second line is ignored here. The first three repeats of each motion, and at most 100 in a file, are reported one by one; a note counts the rest.",
        bad: "pour\t0.85\npour\t0.80\n",
        good: "pour\t0.85\n",
    }
}
