//! A large output starts reaching the disk while it is still being written: every
//! [`EARLY_SYNC_BYTES`], a helper thread flushes what is written so far (`fdatasync`), so the
//! `fsync` before the rename that replaces the old file waits for the last piece, not for all
//! of it (a 289 MB merge waited 0.4 s for it, one core idle).

use std::fs::File;
use std::io::{self, Write};
use std::sync::mpsc::{SyncSender, sync_channel};
use std::thread::JoinHandle;

/// Bytes written between two early flushes.
pub const EARLY_SYNC_BYTES: u64 = 32 << 20;

/// Writes to a file, flushing it to disk on a helper thread as it grows. The helper starts
/// with the first flush, so a small output never has one.
pub struct EarlySync<'f> {
    file: &'f File,
    written: u64,
    next_flush: u64,
    helper: Option<(SyncSender<()>, JoinHandle<io::Result<()>>)>,
}

impl<'f> EarlySync<'f> {
    pub fn new(file: &'f File) -> EarlySync<'f> {
        EarlySync {
            file,
            written: 0,
            next_flush: EARLY_SYNC_BYTES,
            helper: None,
        }
    }

    /// Asks for a flush of what is written so far; skipped while one is still running.
    fn flush_early(&mut self) -> io::Result<()> {
        if self.helper.is_none() {
            // The same open file (a duplicated descriptor): its writeback errors are the ones
            // the caller's final sync would see, so the helper hands each one back.
            let file = self.file.try_clone()?;
            let (asks, asked) = sync_channel::<()>(1);
            let helper = std::thread::Builder::new()
                .name("foon-sync".into())
                .spawn(move || {
                    for () in asked {
                        file.sync_data()?;
                    }
                    Ok(())
                })?;
            self.helper = Some((asks, helper));
        }
        if let Some((asks, _)) = &self.helper {
            // Full: a flush is still running. Disconnected: the helper stopped at an error,
            // which `finish` reports.
            let _ = asks.try_send(());
        }
        Ok(())
    }

    /// Waits for the helper and returns the first error a flush met: a failed writeback is
    /// reported once per open file, so one the helper met would otherwise be lost.
    pub fn finish(mut self) -> io::Result<()> {
        match self.helper.take() {
            None => Ok(()),
            Some((asks, helper)) => {
                drop(asks);
                helper
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
            }
        }
    }
}

impl Write for EarlySync<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = (&*self.file).write(buf)?;
        self.written += n as u64;
        if self.written >= self.next_flush {
            self.next_flush = self.written + EARLY_SYNC_BYTES;
            self.flush_early()?;
        }
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        (&*self.file).flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What is written arrives whole, with early flushes on the way, and a small output
    /// starts no helper.
    #[test]
    fn writes_everything_and_flushes_early() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("out");
        let file = File::create(&path).expect("created");
        let mut small = EarlySync::new(&file);
        small.write_all(b"small").expect("written");
        assert!(small.helper.is_none());
        small.finish().expect("no helper");
        let piece: Vec<u8> = (0..=255u8).cycle().take(1 << 20).collect();
        let mut large = EarlySync::new(&file);
        let pieces = (2 * EARLY_SYNC_BYTES as usize) / piece.len() + 1;
        for _ in 0..pieces {
            large.write_all(&piece).expect("written");
        }
        assert!(large.helper.is_some());
        large.finish().expect("flushed");
        let read = std::fs::read(&path).expect("read");
        assert_eq!(read.len(), 5 + pieces * piece.len());
        assert_eq!(&read[..5], b"small");
        assert!(read[5..].chunks(piece.len()).all(|c| c == piece.as_slice()));
    }
}
