//! The TABs, line feeds and carriage returns of a part, in order: the only bytes the parser
//! needs to find before it reads a plain line. A line has about three of them, a few bytes
//! apart, so a search per mark (memchr's) spends more on starting each search than on
//! searching. Instead each 64-byte block is compared once, into a bit mask of its marks, and
//! the marks are read off the mask.

/// An iterator over the offsets of `\t`, `\n` and `\r` in a byte string, in increasing order.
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

fn is_mark(b: u8) -> bool {
    matches!(b, b'\t' | b'\n' | b'\r')
}

#[cfg(target_arch = "x86_64")]
#[inline]
fn full_block_mask(block: &[u8; BLOCK]) -> u64 {
    use std::arch::x86_64::*;
    // SAFETY: SSE2 is part of every x86_64 processor; the loads are unaligned loads of
    // 16 bytes each, inside the 64 bytes of `block`.
    unsafe {
        let (tab, lf, cr) = (
            _mm_set1_epi8(b'\t' as i8),
            _mm_set1_epi8(b'\n' as i8),
            _mm_set1_epi8(b'\r' as i8),
        );
        let mut mask = 0u64;
        for k in 0..BLOCK / 16 {
            let v = _mm_loadu_si128(block.as_ptr().add(16 * k).cast());
            let hits = _mm_or_si128(
                _mm_or_si128(_mm_cmpeq_epi8(v, tab), _mm_cmpeq_epi8(v, lf)),
                _mm_cmpeq_epi8(v, cr),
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

    fn expected(bytes: &[u8]) -> Vec<usize> {
        memchr::memchr3_iter(b'\t', b'\n', b'\r', bytes).collect()
    }

    #[test]
    fn every_length_and_place() {
        // Each mark at each offset of strings around the block size, and none at all.
        for len in 0..200 {
            assert_eq!(Marks::new(&vec![b'a'; len]).count(), 0);
            for at in 0..len {
                for mark in [b'\t', b'\n', b'\r'] {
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
            prop_oneof![Just(b'\t'), Just(b'\n'), Just(b'\r'), Just(b'x'), Just(0x89u8), any::<u8>()],
            0..700,
        )) {
            prop_assert_eq!(Marks::new(&bytes).collect::<Vec<_>>(), expected(&bytes));
        }
    }
}
