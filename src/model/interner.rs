//! String interning: every label, state name and motion is stored once and compared as a number.
//!
//! The strings live one after another in one buffer (no allocation per string), and the table
//! keeps 32 bits of each string's hash beside its symbol: growing the table does not hash the
//! strings again, and [`Interner::absorb`] (merge joining the symbols of many networks into
//! one) looks each string up by the hash its own interner already computed.

use super::hash32::{self, spread};
use hashbrown::HashTable;
use std::hash::BuildHasher;

/// An interned string. Order is interning order, not alphabetical.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Symbol(pub u32);

impl Symbol {
    /// No symbol: a marker in tables indexed by place (never returned by an interner).
    pub const NONE: Symbol = Symbol(u32::MAX);
}

#[derive(Clone)]
pub struct Interner {
    /// Each symbol with 32 bits of its string's hash.
    table: HashTable<(Symbol, u32)>,
    /// The strings, one after another.
    text: String,
    /// Where each symbol's string starts in `text`, and one past the last string: symbol `i`
    /// is `text[bounds[i]..bounds[i + 1]]`.
    bounds: Vec<usize>,
    /// Each symbol's hash, in symbol order (for [`Interner::absorb`]).
    hashes: Vec<u32>,
    /// A direct-mapped cache of short strings (state names, most labels): a string of at most
    /// 16 bytes is its own exact key (its bytes and its length), so a hit needs neither a hash
    /// of the text nor a comparison. Allocated on first use.
    short: Vec<ShortEntry>,
}

/// A short string as its own key: its bytes zero-padded to 16, and its length (which tells
/// `a` from `a\0`).
#[derive(Clone, Copy, PartialEq, Eq)]
struct ShortEntry {
    bytes: u128,
    len: u32,
    symbol: Symbol,
}

/// Entries of [`Interner::short`] (a power of two).
const SHORT_SLOTS: usize = 1024;

/// The key of a string of at most 16 bytes.
#[inline]
fn short_key(text: &str) -> Option<(u128, u32)> {
    let bytes = text.as_bytes();
    if bytes.len() > 16 {
        return None;
    }
    let mut padded = [0u8; 16];
    padded[..bytes.len()].copy_from_slice(bytes);
    Some((u128::from_le_bytes(padded), bytes.len() as u32))
}

#[inline]
fn short_slot(bytes: u128, len: u32) -> usize {
    let mixed = ((bytes as u64) ^ ((bytes >> 64) as u64).rotate_left(29) ^ u64::from(len))
        .wrapping_mul(0x9e37_79b9_7f4a_7c15);
    (mixed >> (64 - SHORT_SLOTS.trailing_zeros())) as usize
}

impl Default for Interner {
    fn default() -> Interner {
        Interner {
            table: HashTable::new(),
            text: String::new(),
            bounds: vec![0],
            hashes: Vec::new(),
            short: Vec::new(),
        }
    }
}

impl std::fmt::Debug for Interner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries((0..self.len()).map(|i| self.resolve(Symbol(i as u32))))
            .finish()
    }
}

/// A 32-bit hash of a string (see [`hash32`]).
fn hash_text(text: &str) -> u32 {
    hash32::fold(rustc_hash::FxBuildHasher.hash_one(text))
}

impl Interner {
    pub fn new() -> Interner {
        Interner::default()
    }

    pub fn reserve(&mut self, additional: usize) {
        self.table.reserve(additional, |&(_, h)| spread(h));
        self.bounds.reserve(additional);
        self.hashes.reserve(additional);
    }

    pub fn intern(&mut self, text: &str) -> Symbol {
        let Some((bytes, len)) = short_key(text) else {
            return self.intern_hashed(text, hash_text(text));
        };
        if self.short.is_empty() {
            let empty = ShortEntry {
                bytes: 0,
                len: u32::MAX,
                symbol: Symbol::NONE,
            };
            self.short = vec![empty; SHORT_SLOTS];
        }
        let slot = short_slot(bytes, len);
        let cached = self.short[slot];
        if cached.bytes == bytes && cached.len == len {
            return cached.symbol;
        }
        let symbol = self.intern_hashed(text, hash_text(text));
        self.short[slot] = ShortEntry { bytes, len, symbol };
        symbol
    }

    /// [`Interner::intern`] with the string's hash already computed.
    fn intern_hashed(&mut self, text: &str, hash: u32) -> Symbol {
        let (table, strings, bounds) = (&mut self.table, &self.text, &self.bounds);
        let entry = table.entry(
            spread(hash),
            |&(symbol, h)| h == hash && slice(strings, bounds, symbol) == text,
            |&(_, h)| spread(h),
        );
        match entry {
            hashbrown::hash_table::Entry::Occupied(found) => found.get().0,
            hashbrown::hash_table::Entry::Vacant(place) => {
                let symbol = Symbol(self.hashes.len() as u32);
                place.insert((symbol, hash));
                self.text.push_str(text);
                self.bounds.push(self.text.len());
                self.hashes.push(hash);
                symbol
            }
        }
    }

    /// Interns every string of `other` and returns their symbols here, indexed by their symbols
    /// there. Linear in `other`; no string is hashed again.
    pub fn absorb(&mut self, other: &Interner) -> Vec<Symbol> {
        (0..other.len())
            .map(|i| {
                let symbol = Symbol(i as u32);
                self.intern_hashed(other.resolve(symbol), other.hashes[i])
            })
            .collect()
    }

    /// The symbol of a string already interned.
    pub fn get(&self, text: &str) -> Option<Symbol> {
        let hash = hash_text(text);
        self.table
            .find(spread(hash), |&(symbol, h)| {
                h == hash && slice(&self.text, &self.bounds, symbol) == text
            })
            .map(|&(symbol, _)| symbol)
    }

    pub fn resolve(&self, symbol: Symbol) -> &str {
        slice(&self.text, &self.bounds, symbol)
    }

    pub fn len(&self) -> usize {
        self.hashes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.hashes.is_empty()
    }
}

/// The string of `symbol`. Panics on a symbol of another interner beyond this one's end, as
/// indexing a list of strings would.
#[inline]
fn slice<'a>(text: &'a str, bounds: &[usize], symbol: Symbol) -> &'a str {
    let i = symbol.0 as usize;
    &text[bounds[i]..bounds[i + 1]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interns_each_string_once() {
        let mut symbols = Interner::new();
        let a = symbols.intern("egg");
        let b = symbols.intern("");
        let c = symbols.intern("eggs");
        assert_eq!(symbols.intern("egg"), a);
        assert_eq!(symbols.intern(""), b);
        assert_eq!(symbols.len(), 3);
        assert_eq!([a, b, c].map(|s| symbols.resolve(s)), ["egg", "", "eggs"]);
        assert_eq!(symbols.get("eggs"), Some(c));
        assert_eq!(symbols.get("egg "), None);
    }

    /// The short-string cache never changes what `intern` returns: checked against a map over
    /// many strings around its 16-byte limit, with NUL bytes and slot collisions (far more
    /// strings than slots).
    #[test]
    fn the_short_string_cache_agrees_with_a_map() {
        let mut symbols = Interner::new();
        let mut oracle: std::collections::HashMap<String, Symbol> = Default::default();
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..50_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let len = (seed % 19) as usize;
            let text: String = (0..len)
                .map(|i| ["a", "b", "\0", "é"][((seed >> (i * 2 + 8)) & 3) as usize])
                .collect();
            let got = symbols.intern(&text);
            let want = *oracle.entry(text.clone()).or_insert(got);
            assert_eq!(got, want, "{text:?}");
            assert_eq!(symbols.resolve(got), text);
        }
        assert_eq!(symbols.len(), oracle.len());
    }

    #[test]
    fn absorbs_another_interner() {
        let mut mine = Interner::new();
        mine.intern("bowl");
        let mut other = Interner::new();
        let words = ["salt", "bowl", "", "pepper"];
        for word in words {
            other.intern(word);
        }
        let map = mine.absorb(&other);
        for (i, word) in words.iter().enumerate() {
            assert_eq!(mine.resolve(map[i]), *word);
        }
        assert_eq!(map[1], Symbol(0));
        assert_eq!(mine.len(), 4);
    }
}
