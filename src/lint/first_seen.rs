//! The first occurrence of each fingerprint in a file, for the rules over a whole file that keep
//! one entry per distinct unit (F503 by the unit's fingerprint, F504 by its step's): a million
//! units are a million entries, so they are kept small. The entries live in fixed chunks that
//! never move (no copy of all of them when they grow) and the hash table holds only their 32-bit
//! numbers; a fingerprint is its own hash (XXH3 bits, already mixed).

use hashbrown::HashTable;

/// Entries per chunk.
const CHUNK: usize = 1 << 12;

/// A map from a 128-bit fingerprint to the value its first insertion gave.
pub(crate) struct FirstSeen<V> {
    /// The number of each entry, by its fingerprint's low 64 bits.
    table: HashTable<u32>,
    /// The entries in insertion order, `CHUNK` a chunk: the fingerprint as two words (8-byte
    /// aligned, where a `u128` would pad each entry to 16) and the value.
    chunks: Vec<Vec<([u64; 2], V)>>,
    len: usize,
}

impl<V> Default for FirstSeen<V> {
    fn default() -> Self {
        FirstSeen {
            table: HashTable::new(),
            chunks: Vec::new(),
            len: 0,
        }
    }
}

fn words(print: u128) -> [u64; 2] {
    [print as u64, (print >> 64) as u64]
}

fn entry<V>(chunks: &[Vec<([u64; 2], V)>], number: u32) -> &([u64; 2], V) {
    let number = number as usize;
    &chunks[number / CHUNK][number % CHUNK]
}

impl<V> FirstSeen<V> {
    /// The value of `print`'s first insertion.
    pub(crate) fn get(&self, print: u128) -> Option<&V> {
        let key = words(print);
        self.table
            .find(key[0], |&n| entry(&self.chunks, n).0 == key)
            .map(|&n| &entry(&self.chunks, n).1)
    }

    /// Records `value` for `print`, which [`FirstSeen::get`] has not found. Spans are 32-bit,
    /// so a file has fewer than 2³² units and every number fits.
    pub(crate) fn insert(&mut self, print: u128, value: V) {
        let key = words(print);
        if self.chunks.last().is_none_or(|c| c.len() == CHUNK) {
            self.chunks.push(Vec::with_capacity(CHUNK));
        }
        let number = self.len as u32;
        if let Some(chunk) = self.chunks.last_mut() {
            chunk.push((key, value));
        }
        self.len += 1;
        let chunks = &self.chunks;
        self.table
            .insert_unique(key[0], number, |&n| entry(chunks, n).0[0]);
    }
}

#[cfg(test)]
mod tests {
    use super::FirstSeen;

    #[test]
    fn keeps_the_first_value_of_each_fingerprint() {
        let mut seen = FirstSeen::default();
        for i in 0..10_000u128 {
            // Fingerprints alike in their low bits, to exercise the comparison of the high ones.
            let print = (i << 64) | (i % 7);
            assert!(seen.get(print).is_none());
            seen.insert(print, i as u32);
        }
        for i in 0..10_000u128 {
            assert_eq!(seen.get((i << 64) | (i % 7)), Some(&(i as u32)));
        }
        assert!(seen.get(10_000u128 << 64).is_none());
    }
}
