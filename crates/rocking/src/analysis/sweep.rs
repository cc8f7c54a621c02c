//! Grids of runs in parallel. Results come back in the order of the cases, whatever the
//! order in which the threads finish, so a sweep is deterministic.
//!
//! [`sweep`] collects every result; [`sweep_in_order`] hands each one to a sink in case
//! order as soon as it and all the cases before it are done, and keeps only the results
//! that are waiting for an earlier case, so a sweep of any size runs in bounded memory.

use rayon::prelude::*;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

/// Applies `run` to every case, in parallel, and returns the results in case order.
pub fn sweep<T, R, F>(cases: &[T], run: F) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(usize, &T) -> R + Sync,
{
    cases.par_iter().enumerate().map(|(i, c)| run(i, c)).collect()
}

/// Runs `run(k)` for k = 0..count on the threads of `pool` and calls `sink(k, result)` on
/// the calling thread in the order k = 0, 1, 2, ...
///
/// The threads take the cases in order from a shared counter, so the results waiting for
/// an earlier case are only those finished while that case ran. When `sink` returns an
/// error, no new case is started, the running ones finish, and the error is returned;
/// the sink has then seen a prefix 0..k of the cases.
pub fn sweep_in_order<R, E, F, S>(pool: &rayon::ThreadPool, count: usize, run: F, mut sink: S) -> Result<(), E>
where
    R: Send,
    F: Fn(usize) -> R + Sync,
    S: FnMut(usize, R) -> Result<(), E>,
{
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let workers = pool.current_num_threads().max(1);
    let (tx, rx) = mpsc::sync_channel::<(usize, R)>(4 * workers);
    pool.in_place_scope(|scope| {
        for _ in 0..workers {
            let tx = tx.clone();
            let (next, stop, run) = (&next, &stop, &run);
            scope.spawn(move |_| loop {
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= count || tx.send((k, run(k))).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        let result = drain_in_order(&rx, count, &mut sink);
        if result.is_err() {
            stop.store(true, Ordering::Relaxed);
            // Let the workers finish what they hold: nothing more reaches the sink.
            while rx.recv().is_ok() {}
        }
        result
    })
}

/// Receives results in any order and hands them to the sink in case order.
fn drain_in_order<R, E, S>(rx: &mpsc::Receiver<(usize, R)>, count: usize, sink: &mut S) -> Result<(), E>
where
    S: FnMut(usize, R) -> Result<(), E>,
{
    let mut waiting: BTreeMap<usize, R> = BTreeMap::new();
    let mut expected = 0;
    while expected < count {
        let Ok((k, r)) = rx.recv() else { break };
        waiting.insert(k, r);
        while let Some(r) = waiting.remove(&expected) {
            sink(expected, r)?;
            expected += 1;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_are_in_case_order() {
        let cases: Vec<u64> = (0..1000).collect();
        let out = sweep(&cases, |i, c| (i, c * c));
        for (i, (j, sq)) in out.iter().enumerate() {
            assert_eq!(i, *j);
            assert_eq!(*sq, (i * i) as u64);
        }
    }

    #[test]
    fn the_sink_sees_every_case_in_order_on_any_number_of_threads() {
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            let mut seen = Vec::new();
            // Uneven work so that the threads finish out of order.
            let run = |k: usize| (0..(k % 7) * 1000).fold(k as u64, |a, x| a.wrapping_add(x as u64));
            sweep_in_order(&pool, 500, run, |k, r| -> Result<(), ()> {
                seen.push((k, r));
                Ok(())
            })
            .unwrap();
            let expect: Vec<(usize, u64)> = (0..500).map(|k| (k, run(k))).collect();
            assert_eq!(seen, expect, "{threads} threads");
        }
    }

    #[test]
    fn a_sink_error_stops_the_sweep_after_a_prefix() {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let mut seen = Vec::new();
        let r = sweep_in_order(
            &pool,
            10_000,
            |k| k,
            |k, _| {
                seen.push(k);
                if k == 41 {
                    Err("full")
                } else {
                    Ok(())
                }
            },
        );
        assert_eq!(r, Err("full"));
        assert_eq!(seen, (0..42).collect::<Vec<_>>());
    }
}
