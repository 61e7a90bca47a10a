//! What `math::exp` costs against libm's and the C library's, per call, on this machine (three
//! rounds of the three in turn over the same 1 000 arguments in [−7, 0], the range of the
//! logistic regressors'), and how far it is from libm's on 200 000 pseudo-random arguments in
//! [−700, 700]. With `--dump` it prints those arguments and both results as bits instead, for
//! `tools/exp_table.py --accuracy` (the error against 100-digit decimal arithmetic).
//!
//! cargo run --release -p flexible-joint-common --example exp_cost [-- --dump]

use flexible_joint_common::math;
use flexible_joint_common::rng::SplitMix64;
use std::hint::black_box;
use std::time::Instant;

fn arguments() -> impl Iterator<Item = f64> {
    let mut rng = SplitMix64::new(2026);
    (0..200_000).map(move |_| (rng.uniform() - 0.5) * 1400.0)
}

#[allow(clippy::disallowed_methods)] // std's exp: the C library's, the comparison
fn c_library_exp(x: f64) -> f64 {
    x.exp()
}

fn main() {
    if std::env::args().any(|a| a == "--dump") {
        for x in arguments() {
            let (a, b) = (math::exp(x), libm::exp(x));
            println!(
                "{:016x} {:016x} {:016x}",
                x.to_bits(),
                a.to_bits(),
                b.to_bits()
            );
        }
        return;
    }
    let xs: Vec<f64> = (0..1000).map(|i| -((i as f64 * 0.013) % 7.0)).collect();
    let time = |f: &dyn Fn(f64) -> f64| {
        let start = Instant::now();
        let mut sum = 0.0;
        for _ in 0..2000 {
            for &x in &xs {
                sum += f(black_box(x));
            }
        }
        black_box(sum);
        start.elapsed().as_secs_f64() / (2000.0 * xs.len() as f64) * 1e9
    };
    let names = [
        "math::exp (this crate's)",
        "libm::exp",
        "the C library's exp (std)",
    ];
    let fs: [&dyn Fn(f64) -> f64; 3] = [&math::exp, &libm::exp, &c_library_exp];
    let mut ns = [[0.0; 3]; 3];
    for round in ns.iter_mut() {
        for (k, f) in fs.iter().enumerate() {
            round[k] = time(*f);
        }
    }
    for (k, name) in names.iter().enumerate() {
        let mut v: Vec<f64> = ns.iter().map(|r| r[k]).collect();
        v.sort_by(f64::total_cmp);
        println!(
            "{name:<28} {:.2} ns a call (median of 3 rounds; {:.2} .. {:.2})",
            v[1], v[0], v[2]
        );
    }
    let (mut worst, mut same, mut n) = (0u64, 0u64, 0u64);
    for x in arguments() {
        let (a, b) = (math::exp(x), libm::exp(x));
        worst = worst.max((a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs());
        same += (a == b) as u64;
        n += 1;
    }
    println!("against libm on {n} arguments in [-700, 700]: at most {worst} ulp apart, {:.1} % the same bits", 100.0 * same as f64 / n as f64);
}
