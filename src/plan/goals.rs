//! Indexes for goal matching, built once per planning graph (on first use) and shared by every
//! goal of a run: the objects of each label, the labels of each lower-case spelling, and a trie
//! of the labels the network makes for the "closest objects" hint. A goal then costs a few
//! lookups and one bounded walk of the trie, not a scan of the network's objects.

use super::Problem;
use crate::model::{ObjectId, Symbol};
use rustc_hash::FxHashMap;
use std::collections::BTreeSet;

/// Every object of each label, in id order: one flat list, cut by label (a counting sort).
#[derive(Debug, Clone)]
pub(crate) struct ObjectsByLabel {
    /// `starts[s]..starts[s + 1]` is the range of label symbol `s` in `objects`.
    starts: Vec<u32>,
    objects: Vec<ObjectId>,
}

impl ObjectsByLabel {
    pub(crate) fn new(problem: &Problem) -> ObjectsByLabel {
        let network = problem.network;
        let symbols = network.symbols.len();
        let mut starts = vec![0u32; symbols + 1];
        for (_, o) in network.objects.iter() {
            starts[o.label.0 as usize + 1] += 1;
        }
        for s in 0..symbols {
            starts[s + 1] += starts[s];
        }
        let mut next = starts.clone();
        let mut objects = vec![ObjectId(0); network.objects.len()];
        for (id, o) in network.objects.iter() {
            let slot = &mut next[o.label.0 as usize];
            objects[*slot as usize] = id;
            *slot += 1;
        }
        ObjectsByLabel { starts, objects }
    }

    /// The objects labelled `label`, in id order.
    pub(crate) fn of(&self, label: Symbol) -> &[ObjectId] {
        let s = label.0 as usize;
        match (self.starts.get(s), self.starts.get(s + 1)) {
            (Some(&a), Some(&b)) => &self.objects[a as usize..b as usize],
            _ => &[],
        }
    }

    /// The labels that some object has.
    fn labels(&self) -> impl Iterator<Item = Symbol> + '_ {
        self.starts
            .windows(2)
            .enumerate()
            .filter(|(_, w)| w[0] < w[1])
            .map(|(s, _)| Symbol(s as u32))
    }
}

/// The labels of the objects, by their lower-case spelling.
#[derive(Debug, Clone)]
pub(crate) struct LabelsByLowercase(FxHashMap<String, Vec<Symbol>>);

impl LabelsByLowercase {
    pub(crate) fn new(problem: &Problem, by_label: &ObjectsByLabel) -> LabelsByLowercase {
        let symbols = &problem.network.symbols;
        let mut map: FxHashMap<String, Vec<Symbol>> = FxHashMap::default();
        for label in by_label.labels() {
            map.entry(symbols.resolve(label).to_lowercase())
                .or_default()
                .push(label);
        }
        LabelsByLowercase(map)
    }

    /// The labels whose lower-case spelling is `lowercase`, in symbol order.
    pub(crate) fn get(&self, lowercase: &str) -> &[Symbol] {
        self.0.get(lowercase).map_or(&[], Vec::as_slice)
    }
}

/// A node of the label trie, in depth-first order: a node's subtree is `index..end`.
#[derive(Debug, Clone)]
struct Node {
    ch: char,
    depth: u32,
    end: u32,
    /// The label that ends here (an index into `LabelTrie::labels`), or `u32::MAX`.
    label: u32,
    /// The shortest and longest label (in characters) of the subtree.
    min_len: u32,
    max_len: u32,
}

/// The distinct labels of the objects some unit makes, in a character trie, each with its made
/// objects: a Levenshtein search walks the trie once, sharing the work of common prefixes, and
/// skips every subtree that cannot hold a label within the current bound.
#[derive(Debug, Clone)]
pub(crate) struct LabelTrie {
    nodes: Vec<Node>,
    /// For each label of the trie, its made objects, in id order.
    labels: Vec<Vec<ObjectId>>,
}

impl LabelTrie {
    pub(crate) fn new(problem: &Problem, by_label: &ObjectsByLabel) -> LabelTrie {
        let symbols = &problem.network.symbols;
        let mut made: Vec<(&str, Vec<ObjectId>)> = by_label
            .labels()
            .filter_map(|label| {
                let objects: Vec<ObjectId> = by_label
                    .of(label)
                    .iter()
                    .copied()
                    .filter(|o| !problem.producers[o.0 as usize].is_empty())
                    .collect();
                (!objects.is_empty()).then(|| (symbols.resolve(label), objects))
            })
            .collect();
        made.sort_unstable_by(|a, b| a.0.cmp(b.0));
        let mut nodes = vec![Node {
            ch: '\0',
            depth: 0,
            end: 0,
            label: u32::MAX,
            min_len: u32::MAX,
            max_len: 0,
        }];
        // The path from the root to the last node made, and the previous label's characters.
        let mut path: Vec<usize> = vec![0];
        let mut previous: Vec<char> = Vec::new();
        let mut labels = Vec::with_capacity(made.len());
        for (index, (text, objects)) in made.into_iter().enumerate() {
            let chars: Vec<char> = text.chars().collect();
            let common = previous
                .iter()
                .zip(&chars)
                .take_while(|(a, b)| a == b)
                .count();
            while path.len() > common + 1 {
                let done = path.pop().expect("the path is longer than the root");
                nodes[done].end = nodes.len() as u32;
            }
            for (depth, &ch) in chars.iter().enumerate().skip(common) {
                path.push(nodes.len());
                nodes.push(Node {
                    ch,
                    depth: depth as u32 + 1,
                    end: 0,
                    label: u32::MAX,
                    min_len: u32::MAX,
                    max_len: 0,
                });
            }
            let last = *path.last().expect("the root is on the path");
            nodes[last].label = index as u32;
            let length = chars.len() as u32;
            for &n in &path {
                nodes[n].min_len = nodes[n].min_len.min(length);
                nodes[n].max_len = nodes[n].max_len.max(length);
            }
            labels.push(objects);
            previous = chars;
        }
        let total = nodes.len() as u32;
        for n in path {
            nodes[n].end = total;
        }
        LabelTrie { nodes, labels }
    }

    /// The made objects nearest to `label` as `(distance, description)`, fewest edits first and
    /// then by description, at most `count`, none farther than `limit` edits: exactly the first
    /// `count` of all made objects so ranked, found without looking at labels that cannot rank.
    pub(crate) fn closest(
        &self,
        problem: &Problem,
        label: &str,
        limit: usize,
        count: usize,
    ) -> Vec<(usize, String)> {
        let query: Vec<char> = label.chars().collect();
        let m = query.len();
        let width = m + 1;
        let max_depth = self.nodes.iter().map(|n| n.depth).max().unwrap_or(0) as usize;
        // Row `d` of the edit-distance table for the node at depth `d` on the current path.
        let mut rows = vec![0u32; (max_depth + 1) * width];
        for (j, cell) in rows[..width].iter_mut().enumerate() {
            *cell = j as u32;
        }
        let mut found: BTreeSet<(usize, String)> = BTreeSet::new();
        let mut bound = limit;
        let mut add = |label: u32, distance: usize, bound: &mut usize| {
            for &o in &self.labels[label as usize] {
                found.insert((distance, problem.network.describe(o)));
            }
            if let Some(&(d, _)) = found.iter().nth(count.saturating_sub(1)) {
                *bound = (*bound).min(d);
            }
        };
        if let Some(root) = self.nodes.first()
            && root.label != u32::MAX
            && m <= bound
        {
            add(root.label, m, &mut bound);
        }
        let m32 = m as u32;
        let mut i = 1;
        while i < self.nodes.len() {
            let node = &self.nodes[i];
            let d = node.depth as usize;
            let (before, after) = rows.split_at_mut(d * width);
            let previous = &before[(d - 1) * width..];
            let row = &mut after[..width];
            // No label below is nearer than the best split of it: this prefix against the
            // query's first `j` characters, then the rest of the label (of a length the subtree
            // has) against the rest of the query, which costs at least the difference in length.
            let (shortest, longest) = (node.min_len - node.depth, node.max_len - node.depth);
            let gap = |rest: u32| {
                rest.saturating_sub(longest)
                    .max(shortest.saturating_sub(rest))
            };
            let mut left = node.depth;
            row[0] = left;
            let mut lower = left + gap(m32);
            for j in 1..width {
                let substitute = previous[j - 1] + u32::from(query[j - 1] != node.ch);
                left = substitute.min(previous[j] + 1).min(left + 1);
                row[j] = left;
                lower = lower.min(left + gap(m32 - j as u32));
            }
            if lower as usize > bound {
                i = node.end as usize;
                continue;
            }
            if node.label != u32::MAX && row[m] as usize <= bound {
                add(node.label, row[m] as usize, &mut bound);
            }
            i += 1;
        }
        found
            .into_iter()
            .filter(|(d, _)| *d <= bound)
            .take(count)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Network;

    /// The hint as it was computed before the index: every made object scored.
    fn scan(problem: &Problem, label: &str, limit: usize) -> Vec<(usize, String)> {
        let network = problem.network;
        let mut scored: Vec<(usize, String)> = network
            .objects
            .iter()
            .filter(|(id, _)| !problem.producers[id.0 as usize].is_empty())
            .map(|(id, o)| {
                (
                    strsim::levenshtein(label, network.symbols.resolve(o.label)),
                    network.describe(id),
                )
            })
            .filter(|(d, _)| *d <= limit)
            .collect();
        scored.sort();
        scored.dedup();
        scored.into_iter().take(5).collect()
    }

    #[test]
    fn the_trie_finds_what_a_scan_of_every_object_finds() {
        // A small xorshift: the test needs no particular generator, only a fixed sequence.
        struct Rng(u64);
        impl Rng {
            fn next_u64(&mut self) -> u64 {
                self.0 ^= self.0 << 13;
                self.0 ^= self.0 >> 7;
                self.0 ^= self.0 << 17;
                self.0
            }
        }
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let letters = ['a', 'b', 'c', 'é', ' ', 'd'];
        let word = |rng: &mut Rng| -> String {
            let len = (rng.next_u64() % 7) as usize;
            (0..len)
                .map(|_| letters[(rng.next_u64() % letters.len() as u64) as usize])
                .collect()
        };
        for round in 0..40 {
            let mut text = String::new();
            for u in 0..(5 + round) {
                let (a, b) = (word(&mut rng), word(&mut rng));
                let state = rng.next_u64() % 3;
                text.push_str(&format!(
                    "//\nO\tin {a}\t1\nS\traw\nM\tcut\t<0,1>\nO\tout {b}\t0\nS\tstate {state}\nO\t{b}\t0\nS\ts{u}\n"
                ));
            }
            text.push_str("//\n");
            let source = crate::Source::new("t.txt", text);
            let parsed = crate::syntax::parse(&source, crate::FileId(0));
            let mut network = Network::new();
            crate::model::lower_file(&parsed.file, &source, crate::FileId(0), &mut network);
            let problem = Problem::new(&network, &[]);
            let by_label = ObjectsByLabel::new(&problem);
            let trie = LabelTrie::new(&problem, &by_label);
            for _ in 0..30 {
                let query = match rng.next_u64() % 3 {
                    0 => word(&mut rng),
                    1 => format!("out {}", word(&mut rng)),
                    _ => format!("{} {}", word(&mut rng), word(&mut rng)),
                };
                let limit = (query.len() / 2).max(2);
                assert_eq!(
                    trie.closest(&problem, &query, limit, 5),
                    scan(&problem, &query, limit),
                    "query {query:?} in\n{}",
                    source.text
                );
            }
        }
    }
}
