//! 32-bit hashes for the tables that keep each entry's hash beside it (objects, unit keys):
//! 32 bits are enough to tell entries apart before comparing them, and keeping them lets a
//! table grow without visiting its entries again.

/// A 64-bit hash folded to 32 bits.
pub fn fold(hash: u64) -> u32 {
    (hash ^ (hash >> 32)) as u32
}

/// A 32-bit hash spread over the 64 bits a `hashbrown` table takes its bucket (low bits) and
/// tag (high bits) from.
pub fn spread(hash: u32) -> u64 {
    u64::from(hash) | (u64::from(hash) << 32)
}
