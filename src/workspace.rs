//! Finding and reading input files: the only place lint, fmt and merge touch the disk for input.

use crate::source::{Source, SourceDb};
use std::path::{Path, PathBuf};
use walkdir::WalkDir;

/// A failure to find or read input (exit code 2).
#[derive(Debug)]
pub struct InputError {
    pub path: PathBuf,
    pub error: std::io::Error,
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.error)
    }
}

impl std::error::Error for InputError {}

/// Extensions read when walking folders. Files named on the command line are read whatever
/// their extension.
pub const EXTENSIONS: &[&str] = &["txt", "json"];

fn has_known_extension(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| EXTENSIONS.iter().any(|k| k.eq_ignore_ascii_case(e)))
}

/// The files under `paths`: files as given, folders walked for `.txt` and `.json` files (hidden
/// entries skipped, symlinks followed; a symlink loop is an error that names it). Sorted and
/// without repeats, so the order of the arguments does not matter.
pub fn collect_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>, InputError> {
    collect_files_excluding(paths, &mut |_, _| false)
}

/// [`collect_files`], less what `excluded` says to leave out. It is asked about each path named
/// (`named` true) and each file and folder met while walking (an excluded folder is not
/// entered), and may skip a named path too (`--force-exclude`).
pub fn collect_files_excluding(
    paths: &[PathBuf],
    excluded: &mut dyn FnMut(&Path, bool) -> bool,
) -> Result<Vec<PathBuf>, InputError> {
    let mut files = Vec::new();
    for path in paths {
        if excluded(path, true) {
            continue;
        }
        let metadata = std::fs::metadata(path).map_err(|error| InputError {
            path: path.clone(),
            error,
        })?;
        if !metadata.is_dir() {
            files.push(path.clone());
            continue;
        }
        // walkdir keeps the chain of folders it is in and reports a link back into it as a
        // loop, so following links cannot walk forever.
        let walker = WalkDir::new(path)
            .follow_links(true)
            .sort_by_file_name()
            .into_iter()
            .filter_entry(|e| {
                e.depth() == 0
                    || !(e.file_name().to_str().is_some_and(|n| n.starts_with('.'))
                        || excluded(e.path(), false))
            });
        for entry in walker {
            let entry = entry.map_err(|e| walk_error(path, e))?;
            if entry.file_type().is_file() && has_known_extension(entry.path()) {
                files.push(entry.into_path());
            }
        }
    }
    files.sort();
    files.dedup();
    Ok(files)
}

/// A walk error in the user's terms: the entry, and "permission denied" or "symlink loop".
fn walk_error(root: &Path, e: walkdir::Error) -> InputError {
    let path = e
        .path()
        .map_or_else(|| root.to_path_buf(), Path::to_path_buf);
    if let Some(ancestor) = e.loop_ancestor() {
        let message = format!(
            "a symlink loop: it leads back to {}, a folder it is in",
            ancestor.display()
        );
        return InputError {
            path,
            error: std::io::Error::other(message),
        };
    }
    let error = e
        .into_io_error()
        .unwrap_or_else(|| std::io::Error::other("cannot be walked"));
    InputError { path, error }
}

/// Where the output file of a command stands among its inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputAmongInputs {
    No,
    /// Named on the command line: replacing it needs the user's say-so.
    Named,
    /// Found by walking a folder (index into the files): an earlier run's output, never read
    /// back, or units of deleted sources would live on.
    Walked(usize),
}

/// Whether `output` (after symlinks) is the same file as one of `files` collected from
/// `paths`. Compared by device and inode, so `./a`, `a` and a link to `a` are one file.
pub fn find_output(paths: &[PathBuf], files: &[PathBuf], output: &Path) -> OutputAmongInputs {
    use std::os::unix::fs::MetadataExt;
    let Ok(out) = std::fs::metadata(output) else {
        return OutputAmongInputs::No; // not there yet: it cannot be an input
    };
    let same =
        |p: &Path| std::fs::metadata(p).is_ok_and(|m| m.dev() == out.dev() && m.ino() == out.ino());
    if paths.iter().any(|p| same(p)) {
        return OutputAmongInputs::Named;
    }
    files
        .iter()
        .position(|f| same(f))
        .map_or(OutputAmongInputs::No, OutputAmongInputs::Walked)
}

/// Whether two paths name one file (by device and inode, so `./a`, `a` and a link to `a` are
/// one file).
pub fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// The largest input read, in bytes: positions are 32-bit. A larger file is refused before it
/// is read; a stream (`/dev/zero`, a pipe) stops being read at the limit.
pub const MAX_INPUT: u64 = u32::MAX as u64;

/// How the text of a large regular file is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reading {
    /// Copied into memory of its own: for a source held while others may change the file (the
    /// language server's, one that is rewritten in place by `--fix --force`).
    Copy,
    /// Mapped from the page cache when it is at least [`MAP_BYTES`] ([`SourceText`]): for a
    /// command that reads its inputs, writes a new file and ends.
    ///
    /// [`SourceText`]: crate::source::SourceText
    Map,
}

/// A regular file at least this large is mapped by [`Reading::Map`] (the system maps 64 KiB
/// of a file at a fault): a folder of a thousand 300 KB files then costs its parts in flight
/// too, not its whole text. Smaller files are copied: typical annotation files, for which a
/// mapping would cost more than the copy.
pub const MAP_BYTES: u64 = 64 << 10;

/// Reads one file as a source named by its path.
pub fn read_source(path: &Path) -> Result<Source, InputError> {
    read_source_limited(path, MAX_INPUT, Reading::Copy)
}

/// [`read_source`], mapping a large regular file when `reading` says so.
pub fn read_source_as(path: &Path, reading: Reading) -> Result<Source, InputError> {
    read_source_limited(path, MAX_INPUT, reading)
}

/// [`read_source_as`] with a smaller limit than [`MAX_INPUT`] (for tests).
pub fn read_source_limited(
    path: &Path,
    limit: u64,
    reading: Reading,
) -> Result<Source, InputError> {
    let fail = |error: std::io::Error| InputError {
        path: path.to_path_buf(),
        error,
    };
    let too_large = || {
        fail(std::io::Error::other(format!(
            "larger than {limit} bytes, the most foon reads (positions are 32-bit)"
        )))
    };
    let file = std::fs::File::open(path).map_err(fail)?;
    let metadata = file.metadata().map_err(fail)?;
    if metadata.is_dir() {
        return Err(fail(std::io::Error::other("is a folder")));
    }
    if metadata.len() > limit {
        return Err(too_large());
    }
    if reading == Reading::Map
        && metadata.is_file()
        && metadata.len() >= MAP_BYTES
        && let Some(source) = map_source(path, &file, metadata.len())
    {
        return Ok(source);
    }
    if metadata.is_file()
        && metadata.len() >= PARALLEL_READ_BYTES
        && let Some(bytes) = read_in_pieces(&file, metadata.len() as usize)
    {
        return source_of(path.display().to_string(), bytes).ok_or_else(too_large);
    }
    read_stream(
        path,
        path.display().to_string(),
        file,
        metadata.len() as usize,
        limit,
    )
}

/// The source of a regular file of `len` bytes, mapped; `None` when it cannot be mapped or is
/// not `len` bytes long any more (the caller then reads it, which reports what is wrong).
fn map_source(path: &Path, file: &std::fs::File, len: u64) -> Option<Source> {
    // SAFETY: the mapping is read-only; what a change of the file while it is mapped does is
    // what `SourceText` documents, and `Reading::Map` is only for runs that never change it.
    let slot = crate::source::MapSlot::take()?;
    let map = unsafe { memmap2::Mmap::map(file) }.ok()?;
    if map.len() as u64 != len {
        return None;
    }
    let source = Source::from_map(path.display().to_string(), map, slot);
    (source.text.len() as u64 <= MAX_INPUT).then_some(source)
}

/// A regular file at least this large is read by several threads at once.
const PARALLEL_READ_BYTES: u64 = 32 << 20;

/// Reads the `len` bytes of a regular file in one piece per core, each thread reading its
/// piece at its offset: the copy from the page cache and the faults of the new pages are
/// shared out. `None` when the file is not `len` bytes long any more (it changed while read)
/// or a read fails: the caller then reads it as a stream, which reports what is wrong.
fn read_in_pieces(file: &std::fs::File, len: usize) -> Option<Vec<u8>> {
    use std::os::unix::fs::FileExt;
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(8);
    // Zeroed: fresh pages from the system, touched first by the reads.
    let mut bytes = vec![0u8; len];
    let piece = len.div_ceil(threads).max(1);
    let all_read = std::thread::scope(|scope| {
        let readers: Vec<_> = bytes
            .chunks_mut(piece)
            .enumerate()
            .map(|(i, chunk)| scope.spawn(move || file.read_exact_at(chunk, (i * piece) as u64)))
            .collect();
        readers
            .into_iter()
            .all(|reader| matches!(reader.join(), Ok(Ok(()))))
    });
    // Nothing past the end: a file that grew is read again as a stream.
    let mut probe = [0u8; 1];
    let at_end = matches!(file.read_at(&mut probe, len as u64), Ok(0));
    (all_read && at_end).then_some(bytes)
}

/// The name a source read from stdin has when `--stdin-filename` gives none.
pub const STDIN_NAME: &str = "<stdin>";

/// Reads stdin (`foon lint -`) as a source called `name`: the file it stands for, which
/// messages show (`--stdin-filename`), or [`STDIN_NAME`].
pub fn read_stdin(name: Option<&str>) -> Result<Source, InputError> {
    let name = name.unwrap_or(STDIN_NAME);
    read_stream(
        Path::new(name),
        name.to_string(),
        std::io::stdin().lock(),
        0,
        MAX_INPUT,
    )
}

/// Reads a stream to its end, at most `limit` bytes, as a source called `name`; errors name
/// `path`.
fn read_stream(
    path: &Path,
    name: String,
    stream: impl std::io::Read,
    size_hint: usize,
    limit: u64,
) -> Result<Source, InputError> {
    use std::io::Read;
    let fail = |error: std::io::Error| InputError {
        path: path.to_path_buf(),
        error,
    };
    let too_large = || {
        fail(std::io::Error::other(format!(
            "larger than {limit} bytes, the most foon reads (positions are 32-bit)"
        )))
    };
    let mut bytes = Vec::with_capacity(size_hint);
    // One byte past the limit tells a stream that goes on from one that ends exactly there.
    stream
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(fail)?;
    if bytes.len() as u64 > limit {
        return Err(too_large());
    }
    source_of(name, bytes).ok_or_else(too_large)
}

/// The source of bytes read whole; `None` when its text is too large for 32-bit positions
/// (each invalid byte becomes a 3-byte U+FFFD, so the text may outgrow the bytes).
fn source_of(name: String, bytes: Vec<u8>) -> Option<Source> {
    let source = Source::from_vec(name, bytes);
    (source.text.len() as u64 <= MAX_INPUT).then_some(source)
}

/// Collects and reads every input file.
pub fn read_sources(paths: &[PathBuf]) -> Result<SourceDb, InputError> {
    read_files(&collect_files(paths)?, &|| {})
}

/// Reads `files` in parallel into a database in the order given, calling `progress` after each
/// file. The first file that cannot be read (in that order) is the error.
pub fn read_files(files: &[PathBuf], progress: &(dyn Fn() + Sync)) -> Result<SourceDb, InputError> {
    read_files_as(files, Reading::Copy, progress)
}

/// [`read_files`], mapping large regular files when `reading` says so.
pub fn read_files_as(
    files: &[PathBuf],
    reading: Reading,
    progress: &(dyn Fn() + Sync),
) -> Result<SourceDb, InputError> {
    use rayon::prelude::*;
    let read: Vec<Result<Source, InputError>> = files
        .par_iter()
        .map(|file| {
            let source = read_source_as(file, reading);
            progress();
            source
        })
        .collect();
    let mut db = SourceDb::new();
    for source in read {
        db.add(source?);
    }
    Ok(db)
}

#[cfg(test)]
mod tests {
    use super::read_in_pieces;
    use std::io::Write;

    /// Pieces read in parallel join to the file's bytes; a file that is not the expected
    /// length (it grew or shrank since its size was read) is left to the stream reader.
    #[test]
    fn a_file_read_in_pieces_is_the_file_or_nothing() {
        let mut file = tempfile::tempfile().expect("temporary file");
        let bytes: Vec<u8> = (0..100_003u32).map(|i| (i % 251) as u8).collect();
        file.write_all(&bytes).expect("written");
        assert_eq!(read_in_pieces(&file, bytes.len()), Some(bytes.clone()));
        assert_eq!(
            read_in_pieces(&file, bytes.len() - 1),
            None,
            "the file grew"
        );
        assert_eq!(
            read_in_pieces(&file, bytes.len() + 1),
            None,
            "the file shrank"
        );
        assert_eq!(read_in_pieces(&file, 1), None);
    }
}
