// SPDX-License-Identifier: MIT OR Apache-2.0
//! The solver build's independent pieces of work spread over the machine's
//! cores: paper mode's cells, arm mode's patches and the rows of its
//! direction grid are each fitted on their own, so two or more cores take
//! `Solver::new`'s time down accordingly.
//!
//! Helper threads are joined before the call returns (and when it unwinds)
//! and optional: where one cannot be started (a platform without threads, a
//! sandbox), the calling thread does all the work. The results are the same
//! whichever thread computes what, and come back in order. The helpers are
//! plain spawned threads sharing the work through an `Arc`, not scoped ones:
//! a scope keeps a handle of the calling thread in its thread-local storage
//! for good, which a C host's main thread never frees (valgrind reports it).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;

/// At most this many threads work on one build (the caller's included).
const MAX_THREADS: usize = 4;

/// The threads a build may use here: the machine's parallelism, capped.
pub(crate) fn build_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get().min(MAX_THREADS))
}

/// The value back from an `Arc` the build shared with its helpers, once
/// they are joined (no copy: the last owner takes it); a copy only if it is
/// still shared.
pub(crate) fn unshared<T: Clone>(shared: Arc<T>) -> T {
    Arc::try_unwrap(shared).unwrap_or_else(|shared| (*shared).clone())
}

/// Helpers still to be joined: joined on drop too, so that none outlives
/// the call even when the calling thread's own share panics.
struct Helpers<T>(Vec<JoinHandle<Vec<(usize, T)>>>);

impl<T> Drop for Helpers<T> {
    fn drop(&mut self) {
        for helper in self.0.drain(..) {
            let _ = helper.join();
        }
    }
}

/// `[work(0), work(1), …, work(count − 1)]`, computed by up to `threads`
/// threads (the calling one and helpers), each taking the next index as it
/// finishes one. A panic in any of them is resumed on the calling thread.
pub(crate) fn map_indices<T, W>(count: usize, threads: usize, work: W) -> Vec<T>
where
    T: Send + 'static,
    W: Fn(usize) -> T + Send + Sync + 'static,
{
    let shared = Arc::new((work, AtomicUsize::new(0)));
    let take_turns = move |shared: &(W, AtomicUsize)| {
        let (work, next) = shared;
        let mut done = Vec::new();
        loop {
            let index = next.fetch_add(1, Ordering::Relaxed);
            if index >= count {
                return done;
            }
            done.push((index, work(index)));
        }
    };
    let mut helpers = Helpers(
        (1..threads.min(count))
            .filter_map(|_| {
                let shared = Arc::clone(&shared);
                std::thread::Builder::new()
                    .name("shoulder-ik build".into())
                    .spawn(move || take_turns(&shared))
                    .ok()
            })
            .collect(),
    );
    let mut results = take_turns(&shared);
    for helper in helpers.0.drain(..) {
        match helper.join() {
            Ok(done) => results.extend(done),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    }
    results.sort_by_key(|&(index, _)| index);
    // A new vector of exactly `count` (collecting in place would keep the
    // larger allocation of the pairs, grown by pushes).
    let mut ordered = Vec::with_capacity(count);
    ordered.extend(results.into_iter().map(|(_, result)| result));
    ordered
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_in_order_whatever_the_threads() {
        for threads in [1, 2, 3, 8] {
            let squares = map_indices(100, threads, |i| i * i);
            assert_eq!(squares, (0..100).map(|i| i * i).collect::<Vec<_>>());
            assert_eq!(squares.capacity(), 100, "no memory held beyond the results");
        }
        assert!(map_indices(0, 4, |i| i).is_empty());
        assert!(build_threads() >= 1);
        // What the helpers shared comes back whole once they are joined.
        let shared = Arc::new(vec![1, 2, 3]);
        let held = Arc::clone(&shared);
        let sums = map_indices(4, 2, move |i| held.iter().sum::<i32>() + i as i32);
        assert_eq!(sums, [6, 7, 8, 9]);
        assert_eq!(Arc::strong_count(&shared), 1);
        assert_eq!(unshared(shared), [1, 2, 3]);
    }

    #[test]
    fn a_panic_reaches_the_caller() {
        for threads in [1, 2] {
            let caught = std::panic::catch_unwind(|| {
                map_indices(10, threads, |i| {
                    assert!(i != 7, "work item 7");
                    i
                })
            });
            assert!(caught.is_err());
        }
    }
}
