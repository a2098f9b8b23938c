//! Work on all cores with results in input order: lint and merge map files and parts of files
//! in parallel, and absorb the results one by one in order, so their output does not depend on
//! threads.

use rayon::prelude::*;
use std::ops::ControlFlow;

/// Maps `items` on all cores, a batch of a few items per thread at a time, and hands each result
/// to `absorb`, on the calling thread, in the order of `items`. A batch is absorbed while the
/// next is mapped, so only two batches of results are alive at once: a 1 GB file in 1 MB parts
/// never has all its parts' syntax trees and models in memory.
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

/// [`map_in_order`] until `absorb` breaks: no item after the batch being mapped then is mapped,
/// and no result after the one that broke is absorbed (a merge whose output failed stops).
pub fn map_in_order_until<T, R>(
    items: &[T],
    map: impl Fn(&T) -> R + Sync,
    mut absorb: impl FnMut(R) -> ControlFlow<()>,
) where
    T: Sync,
    R: Send,
{
    let batch = 4 * rayon::current_num_threads().max(1);
    let mut pending: Vec<R> = Vec::new();
    for part in items.chunks(batch).map(Some).chain(std::iter::once(None)) {
        let ready = std::mem::take(&mut pending);
        let map = &map;
        let (next, flow) = std::thread::scope(|scope| {
            let next = scope.spawn(move || {
                part.map_or_else(Vec::new, |part| part.par_iter().map(map).collect())
            });
            let flow = ready.into_iter().try_for_each(&mut absorb);
            // A panic while mapping is a bug: passed on as it is.
            let next = next
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
            (next, flow)
        });
        if flow.is_break() {
            return;
        }
        pending = next;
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
        // The batch holding 10 and the one mapped meanwhile, at most.
        let batch = 4 * rayon::current_num_threads().max(1);
        assert!(mapped.into_inner() <= (10 / batch + 2) * batch);
    }
}
