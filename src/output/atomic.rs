//! Writing output files safely, as `sort -o` and editors do.
//!
//! - A regular file is replaced atomically: written to `.NAME.foon-tmp-XXXXXX` beside it, synced,
//!   then renamed over it, so a failure or a kill never leaves a half-written file. The new
//!   file keeps the old one's mode, owner and group; a new file gets `0666 & !umask`.
//! - A symlink is followed (however many hops) and its target is replaced; the link stays.
//! - A character device or FIFO (`/dev/null`, `/dev/stdout`, a named pipe) is written to
//!   directly: replacing it would destroy it.
//! - A read-only file, or one with other hard links (replacing it would split them), is refused
//!   unless [`WriteOptions::force`] is set; then a read-only file is replaced and keeps its
//!   mode, and a hard-linked file is written in place so every link sees the new text.
//! - Temporary files still being written are removed on SIGINT, SIGTERM and SIGHUP (and on the
//!   SIGBUS of a mapped input truncated under it) when the process called
//!   [`remove_temporaries_on_signals`]; a leftover from SIGKILL is recognisable by its
//!   `.foon-tmp-` name.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::os::unix::fs::{FileTypeExt, MetadataExt, OpenOptionsExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// What the caller allows beyond a plain replace.
#[derive(Debug, Clone, Copy, Default)]
pub struct WriteOptions {
    /// Replace read-only targets, and write hard-linked targets in place.
    pub force: bool,
}

/// The infix of every temporary file: `.NAME.foon-tmp-XXXXXX`.
pub const TEMP_INFIX: &str = ".foon-tmp-";

/// Symlink hops followed before giving up (as the kernel's ELOOP limit).
const MAX_LINK_HOPS: usize = 40;

pub fn write_atomically(path: &Path, contents: &[u8]) -> io::Result<()> {
    write_atomically_with(path, WriteOptions::default(), |out| out.write_all(contents))
}

/// Writes what `write` writes (buffered) to `path`, by the rules of this module.
pub fn write_atomically_with(
    path: &Path,
    options: WriteOptions,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let target = resolve_symlinks(path)?;
    let existing = match fs::metadata(&target) {
        Ok(metadata) => Some(metadata),
        Err(e) if e.kind() == io::ErrorKind::NotFound => None,
        Err(e) => return Err(e),
    };
    match way(existing.as_ref(), options) {
        Way::Refuse(why) => Err(refused(&why)),
        Way::Direct => {
            // Written as it is: a device or pipe must not become a regular file.
            let file = OpenOptions::new().write(true).open(&target)?;
            write_to(file, write)
        }
        Way::InPlace => {
            let file = OpenOptions::new()
                .write(true)
                .truncate(true)
                .open(&target)?;
            write_to(file, write)
        }
        Way::Replace => replace(&target, existing.as_ref(), write),
    }
}

/// Whether [`write_atomically_with`] would write `path` to a temporary file renamed over it
/// (a regular file with one link, or a new file): then a write it abandons leaves no trace,
/// and a caller may start writing before it knows the output will be wanted.
pub fn replaces_atomically(path: &Path, options: WriteOptions) -> bool {
    let Ok(target) = resolve_symlinks(path) else {
        return false;
    };
    match fs::metadata(&target) {
        Ok(metadata) => matches!(way(Some(&metadata), options), Way::Replace),
        Err(e) => e.kind() == io::ErrorKind::NotFound,
    }
}

/// How a target is written.
enum Way {
    Refuse(String),
    /// A device or pipe, opened and written.
    Direct,
    /// A hard-linked file with `force`, truncated and written.
    InPlace,
    /// A temporary file renamed over the target.
    Replace,
}

fn way(existing: Option<&fs::Metadata>, options: WriteOptions) -> Way {
    let Some(metadata) = existing else {
        return Way::Replace;
    };
    let kind = metadata.file_type();
    if kind.is_dir() {
        return Way::Refuse("is a folder; give a file name".into());
    }
    if kind.is_char_device() || kind.is_fifo() || kind.is_socket() {
        return Way::Direct;
    }
    if kind.is_block_device() {
        return Way::Refuse("is a block device; foon does not write to disks".into());
    }
    if metadata.permissions().mode() & 0o222 == 0 && !options.force {
        return Way::Refuse("is read-only; pass --force to replace it".into());
    }
    if metadata.nlink() > 1 {
        if !options.force {
            return Way::Refuse(format!(
                "has {} hard links and replacing it would split them; pass --force to write it in place",
                metadata.nlink()
            ));
        }
        return Way::InPlace;
    }
    Way::Replace
}

fn refused(why: &str) -> io::Error {
    io::Error::other(why.to_string())
}

fn write_to(file: File, write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> io::Result<()> {
    let mut out = io::BufWriter::with_capacity(1 << 20, file);
    write(&mut out)?;
    out.flush()
}

/// The file a chain of symlinks ends at (which may not exist yet).
pub fn resolve_symlinks(path: &Path) -> io::Result<PathBuf> {
    let mut current = path.to_path_buf();
    for _ in 0..MAX_LINK_HOPS {
        match fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = fs::read_link(&current)?;
                current = match current.parent() {
                    Some(parent) if link.is_relative() => parent.join(link),
                    _ => link,
                };
            }
            _ => return Ok(current),
        }
    }
    Err(io::Error::other(format!(
        "more than {MAX_LINK_HOPS} symlinks to follow (a loop?)"
    )))
}

/// Temporary files being written now, removed by the signal handler.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn replace(
    target: &Path,
    existing: Option<&fs::Metadata>,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = target
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy());
    let mut builder = tempfile::Builder::new();
    let prefix = format!(".{name}{TEMP_INFIX}");
    builder.prefix(&prefix).rand_bytes(6);
    // Registered before it exists, so a signal at any moment finds it; a name that is taken
    // (another file's) is unregistered at once and never removed.
    let temp = builder.make_in(dir, |path| {
        register(path);
        // Created with 0666: the kernel applies the umask, as for any new file.
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .mode(0o666)
            .open(path);
        if file.is_err() {
            unregister(path);
        }
        file
    })?;
    let registered = temp.path().to_path_buf();
    let result = (|| {
        let file = temp.as_file();
        if let Some(metadata) = existing {
            // Owner and group first: a chown clears the set-id bits the mode then restores.
            // Only root may give a file away; anyone else keeps their own (as editors do).
            let _ = std::os::unix::fs::fchown(file, Some(metadata.uid()), Some(metadata.gid()))
                .or_else(|_| std::os::unix::fs::fchown(file, None, Some(metadata.gid())));
            file.set_permissions(metadata.permissions())?;
        }
        let mut out =
            io::BufWriter::with_capacity(1 << 20, super::early_sync::EarlySync::new(file));
        write(&mut out)?;
        out.flush()?;
        let early = out.into_inner().map_err(|e| e.into_error())?;
        early.finish()?;
        file.sync_all()
    })();
    // The old file's last link goes with the rename, and the kernel frees its pages then: for a
    // large file a tenth of a second or more the caller would wait for. Held open across the
    // rename, it is freed when a helper thread closes it.
    let old = existing
        .filter(|m| m.len() >= FREE_AFTER_BYTES)
        .and_then(|_| File::open(target).ok());
    let result = result.and_then(|()| temp.persist(target).map(drop).map_err(|e| e.error));
    unregister(&registered);
    if let Some(old) = old {
        crate::dispose::dispose(old);
    }
    result
}

/// An old output at least this large is freed off the writing thread.
const FREE_AFTER_BYTES: u64 = 32 << 20;

fn register(path: &Path) {
    if let Ok(mut list) = TEMPORARIES.lock() {
        list.push(path.to_path_buf());
    }
}

fn unregister(path: &Path) {
    if let Ok(mut list) = TEMPORARIES.lock()
        && let Some(i) = list.iter().position(|p| p == path)
    {
        list.swap_remove(i);
    }
}

/// Starts a thread that, on SIGINT, SIGTERM or SIGHUP, removes the temporary files being
/// written and then ends the process as the signal would have. For binaries; call once.
///
/// A SIGBUS too: it means a mapped input ([`crate::source::SourceText`]) was truncated while
/// it was read. The thread that read it waits in `on_bus_error` while this one removes the
/// temporary files and ends the run with a message and exit code 2, not a bare "Bus error".
pub fn remove_temporaries_on_signals() -> io::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
    std::thread::Builder::new()
        .name("foon-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                // Held to the end: no new temporary file is registered (or renamed) after this.
                let list = TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner());
                for path in list.iter() {
                    let _ = fs::remove_file(path);
                }
                if BUS_ERROR.load(std::sync::atomic::Ordering::SeqCst) {
                    let _ = writeln!(
                        io::stderr(),
                        "error: an input file was truncated while foon read it; the run stopped, and an output it had not finished was not written"
                    );
                    std::process::exit(2);
                }
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                std::process::exit(128 + signal);
            }
        })?;
    // Our own handler, not one registered through signal-hook: that one would also call the
    // handler Rust installs for stack overflows, which resets SIGBUS to its default (death).
    // SAFETY: `on_bus_error` only stores an atomic and calls async-signal-safe functions.
    unsafe {
        let mut action: libc::sigaction = std::mem::zeroed();
        action.sa_sigaction = on_bus_error as *const () as usize;
        libc::sigemptyset(&mut action.sa_mask);
        if libc::sigaction(libc::SIGBUS, &action, std::ptr::null_mut()) != 0 {
            return Err(io::Error::last_os_error());
        }
    }
    Ok(())
}

/// Set by [`on_bus_error`]: the SIGTERM it raises is the signal thread's cue to end the run as
/// a read error.
static BUS_ERROR: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The SIGBUS handler: hands the end of the run to the signal thread and never returns (the
/// read that faulted would only fault again).
extern "C" fn on_bus_error(_: libc::c_int) {
    BUS_ERROR.store(true, std::sync::atomic::Ordering::SeqCst);
    // SAFETY: raise and pause are async-signal-safe.
    unsafe {
        libc::raise(libc::SIGTERM);
        loop {
            libc::pause();
        }
    }
}
