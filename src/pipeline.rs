//! Work on all cores with results in input order: lint and merge map files and parts of files
//! in parallel, and absorb the results one by one in order, so their output does not depend on
//! threads.

use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Condvar, Mutex, PoisonError, mpsc};

/// Maps `items` on all cores and hands each result to `absorb`, on the calling thread, in the
/// order of `items`. At most a few results per core are mapped ahead of the one being absorbed,
/// so only those are alive at once: a 1 GB file in 1 MB parts never has all its parts' syntax
/// trees and models in memory. A core takes the next item as soon as it is done with one (no
/// batch waits for its slowest item), and the results are absorbed while the next are mapped.
pub fn map_in_order<T, R>(items: &[T], map: impl Fn(&T) -> R + Sync, mut absorb: impl FnMut(R))
where
    T: Sync,
    R: Send,
{
    map_in_order_until(items, map, |r| {
        absorb(r);
        ControlFlow::Continue(())
    });
}

/// [`map_in_order`] until `absorb` breaks: no item after those being mapped then is mapped, and
/// no result after the one that broke is absorbed (a merge whose output failed stops).
///
/// The items are mapped on threads of their own, not on rayon's pool: `absorb` or the caller
/// may be running inside a rayon task, and a pool thread that waits for room in the window
/// would starve the pool. A panic while mapping is passed on as it is, once every thread has
/// stopped.
pub fn map_in_order_until<T, R>(
    items: &[T],
    map: impl Fn(&T) -> R + Sync,
    absorb: impl FnMut(R) -> ControlFlow<()>,
) where
    T: Sync,
    R: Send,
{
    map_stream_in_order_until(items.iter(), map, absorb);
}

/// [`map_in_order_until`] over items that arrive from an iterator, which the mapping threads
/// take turns to advance (it may wait for its next item: JSON's records are cut into chunks by
/// a scan that runs beside the mapping).
pub fn map_stream_in_order_until<I, R>(
    items: I,
    map: impl Fn(I::Item) -> R + Sync,
    mut absorb: impl FnMut(R) -> ControlFlow<()>,
) where
    I: Iterator + Send,
    R: Send,
{
    let threads = rayon::current_num_threads().max(1);
    if items.size_hint().1.is_some_and(|most| most <= 1) || threads == 1 {
        for item in items {
            if absorb(map(item)).is_break() {
                return;
            }
        }
        return;
    }
    let window = ahead(threads);
    let state = Window::default();
    // The items and how many were taken: item `i` is the `i`-th taken.
    let source = Mutex::new((items.fuse(), 0usize));
    let (send, receive) = mpsc::channel::<(usize, std::thread::Result<R>)>();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            let (send, map, state, source) = (send.clone(), &map, &state, &source);
            scope.spawn(move || {
                loop {
                    let (i, item) = {
                        let mut source = source.lock().unwrap_or_else(PoisonError::into_inner);
                        let i = source.1;
                        // Waited for with the items locked: the others would wait for `i + 1`.
                        if !state.wait_for_room(i, window) {
                            return;
                        }
                        let Some(item) = source.0.next() else {
                            return;
                        };
                        source.1 += 1;
                        (i, item)
                    };
                    let result = catch_unwind(AssertUnwindSafe(|| map(item)));
                    let failed = result.is_err();
                    if send.send((i, result)).is_err() || failed {
                        return;
                    }
                }
            });
        }
        drop(send);
        // Stops the threads however this thread leaves the scope (a break, or a panic in
        // `absorb`): otherwise they would wait for room forever, and the scope with them.
        let _stop = StopOnDrop(&state);
        // Result `i` waits in `slots[i % window]`: a thread maps `i` only once `i - window`
        // is absorbed, so the slot is free, and slot `j % window` can only hold result `j`.
        let mut slots: Vec<Option<R>> = (0..window).map(|_| None).collect();
        let mut j = 0;
        loop {
            while let Some(r) = slots[j % window].take() {
                if absorb(r).is_break() {
                    return;
                }
                j += 1;
                state.absorbed(j);
            }
            // Every thread has ended once the items ran out: then every result has come.
            let Ok((i, result)) = receive.recv() else {
                return;
            };
            match result {
                Ok(r) => slots[i % window] = Some(r),
                // A panic while mapping is a bug: passed on as it is.
                Err(panic) => {
                    state.stop();
                    std::panic::resume_unwind(panic)
                }
            }
        }
    });
}

/// How many items may be mapped ahead of the one being absorbed, for `threads` threads: enough
/// that a thread seldom waits for an item that is slow to absorb, few enough that the
/// results alive at once stay a few per thread.
fn ahead(threads: usize) -> usize {
    AHEAD_PER_THREAD * threads
}

/// Items mapped ahead of the one being absorbed, per thread (see [`ahead`]).
pub const AHEAD_PER_THREAD: usize = 4;

/// How far absorbing has come, which bounds how far mapping may go.
#[derive(Default)]
struct Window {
    progress: Mutex<Progress>,
    changed: Condvar,
}

#[derive(Default)]
struct Progress {
    absorbed: usize,
    stopped: bool,
}

impl Window {
    /// Waits until item `i` may be mapped; `false` if the run stopped.
    fn wait_for_room(&self, i: usize, window: usize) -> bool {
        let mut progress = self.lock();
        while !progress.stopped && i >= progress.absorbed + window {
            progress = self
                .changed
                .wait(progress)
                .unwrap_or_else(PoisonError::into_inner);
        }
        !progress.stopped
    }

    fn absorbed(&self, count: usize) {
        self.lock().absorbed = count;
        self.changed.notify_all();
    }

    fn stop(&self) {
        self.lock().stopped = true;
        self.changed.notify_all();
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Progress> {
        // Nothing panics while holding the lock; a poisoned one is still consistent.
        self.progress.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

struct StopOnDrop<'a>(&'a Window);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.stop();
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn results_come_in_input_order() {
        let items: Vec<usize> = (0..1000).collect();
        let mut seen = Vec::new();
        super::map_in_order(&items, |&i| i * 2, |r| seen.push(r));
        assert_eq!(seen, items.iter().map(|i| i * 2).collect::<Vec<_>>());
    }

    #[test]
    fn slow_items_do_not_change_the_order() {
        // Every seventh item is slow: the threads overtake each other, the absorbing does not.
        let items: Vec<u64> = (0..200).collect();
        let mut seen = Vec::new();
        super::map_in_order(
            &items,
            |&i| {
                if i % 7 == 0 {
                    std::thread::sleep(std::time::Duration::from_millis(2));
                }
                i
            },
            |r| seen.push(r),
        );
        assert_eq!(seen, items);
    }

    #[test]
    fn a_panic_while_mapping_is_passed_on() {
        let items: Vec<usize> = (0..100).collect();
        let caught = std::panic::catch_unwind(|| {
            super::map_in_order(
                &items,
                |&i| {
                    assert!(i != 37, "item {i}");
                    i
                },
                |_| {},
            )
        });
        let panic = caught.expect_err("the panic is passed on");
        assert_eq!(
            panic.downcast_ref::<String>().map(String::as_str),
            Some("item 37")
        );
    }

    #[test]
    fn a_panic_while_absorbing_stops_the_threads() {
        // Were the threads left waiting for room, the scope would never end.
        let items: Vec<usize> = (0..1000).collect();
        let caught = std::panic::catch_unwind(|| {
            super::map_in_order(&items, |&i| i, |r| assert!(r != 5, "absorbing 5"))
        });
        assert!(caught.is_err());
    }

    #[test]
    fn nothing_is_absorbed_after_a_break() {
        use std::ops::ControlFlow;
        let items: Vec<usize> = (0..1000).collect();
        let mapped = std::sync::atomic::AtomicUsize::new(0);
        let mut seen = Vec::new();
        super::map_in_order_until(
            &items,
            |&i| {
                mapped.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                i
            },
            |r| {
                seen.push(r);
                if r == 10 {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            },
        );
        assert_eq!(seen, (0..=10).collect::<Vec<_>>());
        // The window ahead of 10 and one item per thread that found no room, at most.
        let threads = rayon::current_num_threads().max(1);
        assert!(mapped.into_inner() <= 11 + super::ahead(threads) + threads);
    }
}
