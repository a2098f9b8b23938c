//! Writing output files atomically: to a temporary file beside the target, then a rename, so a
//! failure or a kill never leaves a half-written file.

use std::io::{self, Write};
use std::path::Path;

pub fn write_atomically(path: &Path, contents: &[u8]) -> io::Result<()> {
    write_parts_atomically(path, &[contents])
}

/// [`write_atomically`] of contents given in parts, written one after another.
pub fn write_parts_atomically(path: &Path, parts: &[impl AsRef<[u8]>]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut file = tempfile::NamedTempFile::new_in(dir)?;
    for part in parts {
        file.write_all(part.as_ref())?;
    }
    file.as_file().sync_all()?;
    if let Ok(metadata) = std::fs::metadata(path) {
        let _ = std::fs::set_permissions(file.path(), metadata.permissions());
    }
    file.persist(path).map_err(|e| e.error)?;
    Ok(())
}
