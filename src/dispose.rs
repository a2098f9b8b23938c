//! Freeing large values off the thread that is done with them: a 289 MB network's findings,
//! text and tables take a tenth of a second to free (and an old 289 MB output file as long to
//! close once it is replaced), which the user would otherwise wait for after the output is
//! complete. When the process ends first, the system takes the memory back at once.

/// Drops `value` on a thread of its own (or here, when no thread can be started: the failed
/// spawn drops the closure that holds it).
pub fn dispose<T: Send + 'static>(value: T) {
    let _ = std::thread::Builder::new()
        .name("foon-free".into())
        .spawn(move || drop(value));
}
