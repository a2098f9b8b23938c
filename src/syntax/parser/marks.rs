//! The bytes of a part the parser must see before it reads a plain line: TABs, line feeds,
//! carriage returns, and every byte that may begin a character F109 reports (the other C0
//! controls, DEL, and 0xC2, 0xD8 and 0xE2, the first bytes of the C1 and bidirectional
//! controls). A plain line has only TABs and its line feed among them. A line has about three
//! marks, a few bytes apart, so a search per mark (memchr's) spends more on starting each search
//! than on searching. Instead each 64-byte block is compared once, into a bit mask of its
//! marks, and the marks are read off the mask. (The control characters were found by a scan of
//! their own over every part before it was parsed.)

/// An iterator over the offsets of the marks ([`is_mark`]) in a byte string, in increasing
/// order.
pub(super) struct Marks<'a> {
    bytes: &'a [u8],
    /// Offset of the block `mask` describes.
    block: usize,
    /// The marks of the block not yet given, bit `i` for offset `block + i`.
    mask: u64,
}

impl<'a> Marks<'a> {
    pub(super) fn new(bytes: &'a [u8]) -> Marks<'a> {
        Marks {
            bytes,
            block: 0,
            mask: block_mask(bytes),
        }
    }
}

impl Iterator for Marks<'_> {
    type Item = usize;

    #[inline]
    fn next(&mut self) -> Option<usize> {
        while self.mask == 0 {
            self.block += BLOCK;
            if self.block >= self.bytes.len() {
                return None;
            }
            self.mask = block_mask(&self.bytes[self.block..]);
        }
        let at = self.block + self.mask.trailing_zeros() as usize;
        self.mask &= self.mask - 1;
        Some(at)
    }
}

const BLOCK: usize = 64;

/// The marks among the first 64 bytes of `bytes` (or all of them, if fewer).
#[inline]
fn block_mask(bytes: &[u8]) -> u64 {
    match bytes.first_chunk::<BLOCK>() {
        Some(block) => full_block_mask(block),
        None => bytes
            .iter()
            .enumerate()
            .filter(|&(_, &b)| is_mark(b))
            .fold(0, |mask, (i, _)| mask | 1 << i),
    }
}

/// A byte the parser must see: a C0 control (TAB, line feed and `\r` among them), DEL, or the
/// first byte of a C1 control (0xC2), of U+061C (0xD8) or of the other bidirectional controls
/// (0xE2). Other characters with these first bytes (`°`, `–`) are marks too, and only send
/// their line down the parser's general path.
pub(super) fn is_mark(b: u8) -> bool {
    b < 0x20 || matches!(b, 0x7f | 0xc2 | 0xd8 | 0xe2)
}

#[cfg(target_arch = "x86_64")]
#[inline]
fn full_block_mask(block: &[u8; BLOCK]) -> u64 {
    use std::arch::x86_64::*;
    // SAFETY: SSE2 is part of every x86_64 processor; the loads are unaligned loads of
    // 16 bytes each, inside the 64 bytes of `block`.
    unsafe {
        let (c0_end, del, c1, alm, bidi) = (
            _mm_set1_epi8(0x1f),
            _mm_set1_epi8(0x7f),
            _mm_set1_epi8(0xc2_u8 as i8),
            _mm_set1_epi8(0xd8_u8 as i8),
            _mm_set1_epi8(0xe2_u8 as i8),
        );
        let mut mask = 0u64;
        for k in 0..BLOCK / 16 {
            let v = _mm_loadu_si128(block.as_ptr().add(16 * k).cast());
            // `v <= 0x1f` unsigned: the minimum of the two is `v`.
            let c0 = _mm_cmpeq_epi8(_mm_min_epu8(v, c0_end), v);
            let hits = _mm_or_si128(
                _mm_or_si128(c0, _mm_cmpeq_epi8(v, del)),
                _mm_or_si128(
                    _mm_cmpeq_epi8(v, c1),
                    _mm_or_si128(_mm_cmpeq_epi8(v, alm), _mm_cmpeq_epi8(v, bidi)),
                ),
            );
            mask |= u64::from(_mm_movemask_epi8(hits) as u16) << (16 * k);
        }
        mask
    }
}

#[cfg(not(target_arch = "x86_64"))]
#[inline]
fn full_block_mask(block: &[u8; BLOCK]) -> u64 {
    block
        .iter()
        .enumerate()
        .fold(0, |mask, (i, &b)| mask | u64::from(is_mark(b)) << i)
}

#[cfg(test)]
mod tests {
    use super::Marks;
    use proptest::prelude::*;

    /// The marks by a plain scan: the bytes below 0x20, and four others.
    fn expected(bytes: &[u8]) -> Vec<usize> {
        let marks = [0x7f, 0xc2, 0xd8, 0xe2];
        (0..bytes.len())
            .filter(|&i| bytes[i] < 0x20 || marks.contains(&bytes[i]))
            .collect()
    }

    /// Every character F109 reports begins with a mark, so a line with one never reads as
    /// plain; and the marks are exactly the bytes of [`super::is_mark`].
    #[test]
    fn every_reported_character_begins_with_a_mark() {
        use crate::syntax::parser::controls::is_reported_control;
        for code in (0u32..0x3000).chain(0xfff0..0x10000) {
            let Some(c) = char::from_u32(code) else {
                continue;
            };
            if is_reported_control(c) {
                let mut first = [0u8; 4];
                c.encode_utf8(&mut first);
                assert!(super::is_mark(first[0]), "U+{code:04X}");
            }
        }
        for b in 0..=255u8 {
            assert_eq!(super::is_mark(b), expected(&[b]) == [0], "{b:#x}");
        }
    }

    #[test]
    fn every_length_and_place() {
        // Each mark at each offset of strings around the block size, and none at all.
        for len in 0..200 {
            assert_eq!(Marks::new(&vec![b'a'; len]).count(), 0);
            for at in 0..len {
                for mark in [b'\t', b'\n', b'\r', 0x01, 0x1f, 0x7f, 0xc2, 0xd8, 0xe2] {
                    let mut bytes = vec![b'a'; len];
                    bytes[at] = mark;
                    assert_eq!(Marks::new(&bytes).collect::<Vec<_>>(), [at], "{len} {at}");
                }
            }
        }
    }

    proptest! {
        #[test]
        fn the_marks_memchr_finds(bytes in proptest::collection::vec(
            prop_oneof![Just(b'\t'), Just(b'\n'), Just(b'\r'), Just(b'x'), Just(0x89u8), Just(0xc2u8), Just(0x20u8), any::<u8>()],
            0..700,
        )) {
            prop_assert_eq!(Marks::new(&bytes).collect::<Vec<_>>(), expected(&bytes));
        }
    }
}
