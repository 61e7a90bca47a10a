//! What the benchmarks share: batches of timed calls and their statistics.
#![allow(dead_code)] // each benchmark uses a part

use std::time::Instant;

pub const BATCHES: usize = 40;
pub const PER_BATCH: usize = 500;

/// Runs `f` in batches after a warm-up and prints the statistics of the time per call.
pub fn measure(name: &str, mut f: impl FnMut()) {
    for _ in 0..PER_BATCH {
        f();
    }
    let per_call: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..PER_BATCH {
                f();
            }
            start.elapsed().as_secs_f64() / PER_BATCH as f64 * 1e6
        })
        .collect();
    report(name, per_call);
}

/// Prints the median, the interquartile range and the extremes of per-call times (µs).
pub fn report(name: &str, mut per_call: Vec<f64>) {
    per_call.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| per_call[((per_call.len() - 1) as f64 * p).round() as usize];
    println!(
        "{name:<52} median {:>8.3} us   IQR {:>7.3} .. {:>7.3}   min {:>7.3}   max {:>7.3}",
        q(0.5),
        q(0.25),
        q(0.75),
        per_call[0],
        per_call[per_call.len() - 1]
    );
}

/// Times two timed calls (each returns the seconds of the part it times) in alternating batches
/// after a warm-up, so that the host's load falls on both alike; returns the time per call of
/// each batch (µs), first and second.
pub fn alternate(
    mut first: impl FnMut() -> f64,
    mut second: impl FnMut() -> f64,
) -> (Vec<f64>, Vec<f64>) {
    for _ in 0..PER_BATCH {
        first();
        second();
    }
    let (mut a, mut b) = (Vec::with_capacity(BATCHES), Vec::with_capacity(BATCHES));
    for _ in 0..BATCHES {
        let total: f64 = (0..PER_BATCH).map(|_| first()).sum();
        a.push(total / PER_BATCH as f64 * 1e6);
        let total: f64 = (0..PER_BATCH).map(|_| second()).sum();
        b.push(total / PER_BATCH as f64 * 1e6);
    }
    (a, b)
}
