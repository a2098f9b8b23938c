//! The text of a [`super::Source`]: a string, or a file's pages mapped from the page cache.
//! A mapped text is never copied into the heap, and the pages of a part already read can be
//! handed back ([`SourceText::release`]): a 289 MB network then costs the process the parts in
//! flight, not 289 MB more for the whole of it. What is released is read again from the page
//! cache if it is needed later (a report's lines), so releasing changes no result.
//!
//! A mapping shows the file as it is, as with any tool that maps its input (ripgrep maps large
//! files too): a file changed while foon reads it reads as what it became (its bytes were checked
//! to be UTF-8 when it was mapped, and are trusted to stay so), and reading past the end of one
//! truncated under it raises SIGBUS, which `output::atomic::remove_temporaries_on_signals` turns
//! into a read error. Which files are mapped is decided in [`crate::workspace`]: regular files
//! of 64 KiB or more, read by a command that does not write them in place.

use std::ops::{Deref, Range};
use std::sync::Arc;

/// A source's text: a `str` wherever it is read.
pub struct SourceText {
    repr: Repr,
    /// Where the text of `repr` is and how long it is. Every rule reads the text through
    /// [`Deref`], many times a line: one `str` built from these two, with no branch on how the
    /// text is held, saves a fiftieth of a lint.
    start: *const u8,
    len: usize,
}

// SAFETY: `start` and `len` only describe the text `repr` owns (a string's heap buffer or a
// mapping, neither of which moves or changes while `repr` lives); `Repr` itself is `Send`
// and `Sync`.
unsafe impl Send for SourceText {}
unsafe impl Sync for SourceText {}

impl Clone for SourceText {
    fn clone(&self) -> SourceText {
        SourceText::of(self.repr.clone())
    }
}

#[derive(Clone)]
enum Repr {
    Owned(String),
    Mapped(Arc<Mapped>),
}

/// A read-only mapping of a whole file whose bytes were checked to be UTF-8.
struct Mapped {
    map: memmap2::Mmap,
    _slot: MapSlot,
}

/// The most files mapped at once. A process has a limited number of mappings (65,530 by
/// default on Linux) and the allocator needs some: a folder of more files copies the rest.
const MAX_MAPPED: usize = 8192;

static MAPPED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// One of the [`MAX_MAPPED`] mappings, given back when dropped.
pub struct MapSlot(());

impl MapSlot {
    /// A slot, or `None` when [`MAX_MAPPED`] files are mapped.
    pub fn take() -> Option<MapSlot> {
        use std::sync::atomic::Ordering;
        MAPPED
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| {
                (n < MAX_MAPPED).then_some(n + 1)
            })
            .ok()
            .map(|_| MapSlot(()))
    }
}

impl Drop for MapSlot {
    fn drop(&mut self) {
        MAPPED.fetch_sub(1, std::sync::atomic::Ordering::AcqRel);
    }
}

impl SourceText {
    /// The mapped file as text; `Err` gives the mapping back when it is not UTF-8 (the caller
    /// then makes an owned, lossily converted text and remembers where).
    #[cfg(test)]
    pub fn mapped(map: memmap2::Mmap, slot: MapSlot) -> Result<SourceText, memmap2::Mmap> {
        SourceText::mapped_with(map, slot, |_, _| {})
    }

    /// [`SourceText::mapped`] that also shows `visit` each window of the file while its
    /// pages are in memory: the whole mapping and the window's range, consecutive ranges of
    /// [`CHECK_WINDOW`] bytes (a multiple of every block size a reader counts in) from the
    /// start. The file is checked and read a window at a time, each window's pages handed back
    /// once both are done, so that a gigabyte file is never all in memory before a command
    /// reads it, and its pages are faulted in once, not once per first reading.
    pub fn mapped_with(
        map: memmap2::Mmap,
        slot: MapSlot,
        mut visit: impl FnMut(&[u8], Range<usize>),
    ) -> Result<SourceText, memmap2::Mmap> {
        let mut start = 0;
        while start < map.len() {
            let stop = map.len().min(start + CHECK_WINDOW);
            // Checked from and to the first character starts at or after the window's ends,
            // so the checked pieces are UTF-8 exactly when the whole is (the first piece from
            // the file's first byte, whatever it is).
            let from = if start == 0 { 0 } else { char_cut(&map, start) };
            if !is_utf8(&map[from..char_cut(&map, stop)]) {
                return Err(map);
            }
            visit(&map, start..stop);
            release_pages(&map, start..stop);
            start = stop;
        }
        Ok(SourceText::of(Repr::Mapped(Arc::new(Mapped {
            map,
            _slot: slot,
        }))))
    }

    fn of(repr: Repr) -> SourceText {
        let text: &str = match &repr {
            Repr::Owned(text) => text,
            Repr::Mapped(mapped) => mapped_str(mapped),
        };
        let (start, len) = (text.as_ptr(), text.len());
        SourceText { repr, start, len }
    }

    pub fn as_str(&self) -> &str {
        self
    }

    /// Whether the text is a mapping of its file (not a string of its own).
    pub fn is_mapped(&self) -> bool {
        matches!(self.repr, Repr::Mapped(_))
    }

    /// Hands back to the system the whole pages of `range` of a mapped text (none of a string):
    /// a hint, for text that is not needed for a while. Reading them later reads them again
    /// from the page cache.
    pub fn release(&self, range: Range<usize>) {
        if let Repr::Mapped(mapped) = &self.repr {
            release_pages(&mapped.map, range);
        }
    }

    /// [`SourceText::release`] of the whole text.
    pub fn release_all(&self) {
        self.release(0..self.len());
    }

    /// The text as a string of its own (a copy when mapped).
    pub fn into_string(self) -> String {
        match self.repr {
            Repr::Owned(text) => text,
            Repr::Mapped(mapped) => mapped_str(&mapped).to_owned(),
        }
    }
}

fn mapped_str(mapped: &Mapped) -> &str {
    // SAFETY: `SourceText::mapped` checked that the bytes are UTF-8; that a file stays as it
    // was while foon reads it is the caveat of the module documentation.
    unsafe { std::str::from_utf8_unchecked(&mapped.map) }
}

/// Hands back the whole pages of `range` of `map` to the system (see [`SourceText::release`]).
fn release_pages(map: &memmap2::Mmap, range: Range<usize>) {
    let len = map.len();
    let page = page_size();
    let start = range.start.min(len).next_multiple_of(page);
    // The last page is whole to the mapping when the range reaches the end of the text.
    let end = if range.end >= len {
        len
    } else {
        range.end - range.end % page
    };
    if start >= end {
        return;
    }
    // SAFETY: the mapping is a read-only shared mapping of a file: dropping its pages only
    // makes the next read fault them in again from the file, and no reference into them
    // is invalidated (the bytes read back are the file's, as the mapping always shows).
    let _ = unsafe {
        map.unchecked_advise_range(memmap2::UncheckedAdvice::DontNeed, start, end - start)
    };
}

/// The system's page size (what `madvise` counts in).
fn page_size() -> usize {
    // SAFETY: sysconf has no preconditions.
    let size = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
    usize::try_from(size).unwrap_or(4096).max(1)
}

/// The bytes of a mapping checked to be UTF-8 (and shown to a reader) before their pages are
/// handed back.
pub const CHECK_WINDOW: usize = 32 << 20;

/// Where to cut `bytes` at or just after `at` (before its end): before the first byte that
/// starts a character, of the next four (at most three continuation bytes follow a
/// character's first byte; past them the bytes are not UTF-8 wherever the cut falls).
fn char_cut(bytes: &[u8], at: usize) -> usize {
    (at..bytes.len().min(at + 4))
        .find(|&i| bytes[i] & 0xC0 != 0x80)
        .unwrap_or(at)
}

/// Whether `bytes` are UTF-8, checked on all cores in pieces cut before a byte that starts a
/// character (a piece then is UTF-8 exactly when its part of the whole is).
fn is_utf8(bytes: &[u8]) -> bool {
    use rayon::prelude::*;
    const PIECE: usize = 4 << 20;
    let mut cuts = vec![0];
    let mut at = PIECE;
    while at < bytes.len() {
        let start = char_cut(bytes, at);
        cuts.push(start);
        at = start + PIECE;
    }
    cuts.push(bytes.len());
    cuts.par_windows(2)
        .all(|w| std::str::from_utf8(&bytes[w[0]..w[1]]).is_ok())
}

impl Deref for SourceText {
    type Target = str;

    fn deref(&self) -> &str {
        // SAFETY: `start` and `len` are those of the UTF-8 text `self.repr` holds, which lives
        // as long as `self` and never changes (see `SourceText::of`).
        unsafe { std::str::from_utf8_unchecked(std::slice::from_raw_parts(self.start, self.len)) }
    }
}

impl AsRef<str> for SourceText {
    fn as_ref(&self) -> &str {
        self
    }
}

impl From<String> for SourceText {
    fn from(text: String) -> SourceText {
        SourceText::of(Repr::Owned(text))
    }
}

impl Default for SourceText {
    fn default() -> SourceText {
        SourceText::from(String::new())
    }
}

impl std::fmt::Debug for SourceText {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.repr {
            Repr::Owned(text) => text.fmt(f),
            Repr::Mapped(mapped) => write!(f, "<{} mapped bytes>", mapped.map.len()),
        }
    }
}

impl std::fmt::Display for SourceText {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self)
    }
}

impl PartialEq for SourceText {
    fn eq(&self, other: &SourceText) -> bool {
        **self == **other
    }
}

impl Eq for SourceText {}

impl PartialEq<str> for SourceText {
    fn eq(&self, other: &str) -> bool {
        &**self == other
    }
}

impl PartialEq<&str> for SourceText {
    fn eq(&self, other: &&str) -> bool {
        &**self == *other
    }
}

impl PartialEq<String> for SourceText {
    fn eq(&self, other: &String) -> bool {
        **self == **other
    }
}

impl PartialEq<SourceText> for String {
    fn eq(&self, other: &SourceText) -> bool {
        **self == **other
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::io::Write;

    /// A mapping of a temporary file holding `bytes`.
    pub(crate) fn map(bytes: &[u8]) -> memmap2::Mmap {
        let mut file = tempfile::tempfile().expect("temporary file");
        file.write_all(bytes).expect("written");
        // SAFETY: a temporary file no one else has.
        unsafe { memmap2::Mmap::map(&file) }.expect("mapped")
    }

    /// Pieces are cut before a character's first byte, so a character across a cut is not
    /// taken for invalid, and an invalid byte anywhere is found.
    #[test]
    fn utf8_is_checked_across_pieces() {
        let mut text = "é".repeat(5 << 20).into_bytes();
        assert!(is_utf8(&text));
        for at in [0, (4 << 20) - 1, 4 << 20, (4 << 20) + 1, text.len() - 1] {
            let keep = text[at];
            text[at] = 0xFF;
            assert!(!is_utf8(&text), "invalid byte at {at}");
            text[at] = keep;
        }
        // A first byte without its continuation at a piece's end.
        let mut cut = "a".repeat((4 << 20) - 1).into_bytes();
        cut.push(0xC3);
        cut.extend(b"bcd");
        assert!(!is_utf8(&cut));
    }

    /// A mapping is checked a window at a time: a character across a window's end is valid,
    /// an invalid byte in any window, or a first byte cut from its continuation at a window's
    /// end, is not.
    #[test]
    fn a_mapping_is_checked_across_windows() {
        let _mappings = large_mappings();
        let mut text = "é".repeat(CHECK_WINDOW / 2 + 7).into_bytes();
        text.insert(0, b'a');
        assert!(SourceText::mapped(map(&text), MapSlot::take().expect("a slot")).is_ok());
        for at in [
            CHECK_WINDOW - 1,
            CHECK_WINDOW,
            CHECK_WINDOW + 1,
            text.len() - 1,
        ] {
            let mut bad = text.clone();
            bad[at] = 0xFF;
            let mapped = SourceText::mapped(map(&bad), MapSlot::take().expect("a slot"));
            assert!(mapped.is_err(), "invalid byte at {at}");
        }
        let mut cut = "a".repeat(CHECK_WINDOW - 1).into_bytes();
        cut.push(0xC3);
        cut.extend(b"bcd");
        assert!(SourceText::mapped(map(&cut), MapSlot::take().expect("a slot")).is_err());
        // A continuation byte first in the file, and first in a window after a character's
        // first byte of the window before.
        for at in [0, CHECK_WINDOW] {
            let mut bad = "a".repeat(CHECK_WINDOW + 9).into_bytes();
            bad[at] = 0x80;
            let mapped = SourceText::mapped(map(&bad), MapSlot::take().expect("a slot"));
            assert!(mapped.is_err(), "continuation byte at {at}");
        }
    }

    /// The windows shown to a reader are consecutive, of [`CHECK_WINDOW`] bytes, and cover the
    /// file, whatever its characters across their ends.
    #[test]
    fn a_reader_sees_every_window_once() {
        let _mappings = large_mappings();
        let mut text = "é".repeat(CHECK_WINDOW + 3).into_bytes();
        text.push(b'z');
        let mut seen = Vec::new();
        let mapped = SourceText::mapped_with(
            map(&text),
            MapSlot::take().expect("a slot"),
            |bytes, range| {
                assert_eq!(bytes.len(), text.len());
                seen.push(range);
            },
        );
        assert!(mapped.is_ok());
        let len = text.len();
        assert_eq!(
            seen,
            vec![
                0..CHECK_WINDOW,
                CHECK_WINDOW..2 * CHECK_WINDOW,
                2 * CHECK_WINDOW..len
            ]
        );
    }

    /// A released mapped text reads the same afterwards, in whole and in part.
    #[test]
    fn released_text_reads_back_the_same() {
        let _mappings = large_mappings();
        let content: String = (0..200_000).map(|i| format!("O\tlabel {i}\t1\n")).collect();
        let text = SourceText::mapped(map(content.as_bytes()), MapSlot::take().expect("a slot"))
            .expect("UTF-8");
        assert!(text.is_mapped());
        assert_eq!(text, content);
        text.release(0..text.len());
        assert_eq!(text, content);
        text.release(5000..123_457);
        text.release(123_457..text.len());
        text.release(text.len()..text.len() + 10);
        assert_eq!(text[100_000..100_100], content[100_000..100_100]);
        assert_eq!(text.clone().into_string(), content);
    }

    /// Held by the tests of this crate that map many MiB: the page test below counts the
    /// whole process's resident file pages, which the others' mappings would change under it.
    pub(crate) static LARGE_MAPPINGS: std::sync::Mutex<()> = std::sync::Mutex::new(());

    /// Takes [`LARGE_MAPPINGS`] (a test that panicked while holding it does not poison the rest).
    pub(crate) fn large_mappings() -> std::sync::MutexGuard<'static, ()> {
        LARGE_MAPPINGS
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// The process's resident pages of mapped files, in KiB (Linux's `RssFile`).
    fn resident_file_kib() -> Option<u64> {
        let status = std::fs::read_to_string("/proc/self/status").ok()?;
        let line = status.lines().find(|l| l.starts_with("RssFile:"))?;
        line.split_whitespace().nth(1)?.parse().ok()
    }

    #[test]
    fn mappings_are_counted() {
        // Other tests of this process may hold a slot or two meanwhile.
        let slots: Vec<MapSlot> = std::iter::from_fn(MapSlot::take)
            .take(MAX_MAPPED + 1)
            .collect();
        assert!(slots.len() <= MAX_MAPPED, "never more than the limit");
        assert!(slots.len() + 8 >= MAX_MAPPED, "{} slots", slots.len());
        drop(slots);
        assert!(MapSlot::take().is_some(), "dropped slots are given back");
    }

    /// Releasing is what makes mapping worth it: the pages read leave the process.
    #[test]
    fn released_pages_leave_the_process() {
        let _mappings = large_mappings();
        let content = "O\tegg\t1\n".repeat(5 << 20);
        let text = SourceText::mapped(map(content.as_bytes()), MapSlot::take().expect("a slot"))
            .expect("UTF-8");
        // Checking the bytes read them all: give them back first.
        text.release(0..text.len());
        let Some(before) = resident_file_kib() else {
            eprintln!("no /proc/self/status here; skipping");
            return;
        };
        let touched: usize = text
            .as_bytes()
            .iter()
            .step_by(4096)
            .map(|&b| b as usize)
            .sum();
        assert!(touched > 0);
        let read = resident_file_kib().expect("read before");
        text.release(0..text.len());
        let released = resident_file_kib().expect("read before");
        let mib = (content.len() >> 20) as u64;
        assert!(
            read >= before + mib * 1024 * 9 / 10,
            "reading the {mib} MiB made them resident: {before} -> {read} KiB"
        );
        assert!(
            released + mib * 1024 * 9 / 10 <= read,
            "releasing them gave them back: {read} -> {released} KiB"
        );
    }

    #[test]
    fn a_mapping_that_is_not_utf8_is_given_back() {
        let back = SourceText::mapped(map(b"O\tbad \xFF\t1\n"), MapSlot::take().expect("a slot"))
            .expect_err("not UTF-8");
        assert_eq!(&back[..], b"O\tbad \xFF\t1\n");
    }
}
