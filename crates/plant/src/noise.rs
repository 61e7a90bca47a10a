//! Seeded white noise for d_a2 and d_a3 of Section IV (`0.001 randn(2,1)`).
//!
//! The generator is counter based: the draw for sample k and channel j is a pure function of
//! (seed, k, j), built from the SplitMix64 finaliser and the Box–Muller transform. So the noise
//! does not depend on how a master cuts time into communication steps, the same seed always
//! gives the same sequence, and the generator has no state to save or restore.

use flexible_joint_common::math;
use flexible_joint_common::rng::{splitmix64, unit_open_closed};

flexible_joint_common::codec_struct! {
    /// The white noise d_a2 = d_a3 = std·randn(2, 1) of Section IV, drawn once per sample period.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct NoiseParams {
        /// Section IV: 0.001.
        pub std: f64,
        /// The noise is drawn once per period and held (the paper's 1 ms sampling period).
        pub sample_period: f64,
        pub seed: i64,
    }
}

flexible_joint_common::codec_struct! {
    /// Standard normal draws, four per sample index (two channels of d_a2, two of d_a3).
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub struct WhiteNoise {
        key: u64,
    }
}

impl WhiteNoise {
    pub fn new(seed: i64) -> Self {
        WhiteNoise {
            key: splitmix64(seed as u64),
        }
    }

    fn bits(&self, counter: u64) -> u64 {
        splitmix64(self.key ^ splitmix64(counter))
    }

    /// The four standard-normal numbers of sample `k`: [d_a2,1, d_a2,2, d_a3,1, d_a3,2] / σ.
    pub fn sample(&self, k: u64) -> [f64; 4] {
        let mut out = [0.0; 4];
        for pair in 0..2 {
            let base = k.wrapping_mul(4).wrapping_add(2 * pair as u64);
            let u1 = unit_open_closed(self.bits(base));
            let u2 = unit_open_closed(self.bits(base + 1));
            let radius = (-2.0 * math::ln(u1)).sqrt();
            let angle = 2.0 * std::f64::consts::PI * u2;
            out[2 * pair] = radius * math::cos(angle);
            out[2 * pair + 1] = radius * math::sin(angle);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_noise_other_seed_other_noise() {
        let a = WhiteNoise::new(7);
        let b = WhiteNoise::new(7);
        let c = WhiteNoise::new(8);
        for k in 0..100 {
            assert_eq!(a.sample(k), b.sample(k));
            assert_ne!(a.sample(k), c.sample(k));
        }
    }

    #[test]
    fn draws_are_standard_normal_and_uncorrelated() {
        let g = WhiteNoise::new(1);
        let n = 50_000u64;
        let (mut sum, mut sq, mut lag) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        let mut prev = g.sample(0);
        for k in 1..=n {
            let s = g.sample(k);
            for j in 0..4 {
                sum[j] += s[j];
                sq[j] += s[j] * s[j];
                lag[j] += s[j] * prev[j];
            }
            prev = s;
        }
        let nf = n as f64;
        for j in 0..4 {
            let mean = sum[j] / nf;
            let var = sq[j] / nf - mean * mean;
            // 5 standard errors: |mean| < 5/sqrt(n) = 0.022, var within 5*sqrt(2/n) = 0.032.
            assert!(mean.abs() < 0.022, "channel {j} mean {mean}");
            assert!((var - 1.0).abs() < 0.032, "channel {j} variance {var}");
            assert!((lag[j] / nf).abs() < 0.022, "channel {j} lag-1 correlation");
        }
    }
}
