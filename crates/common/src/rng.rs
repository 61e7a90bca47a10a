//! The project's one random generator: SplitMix64 (Steele, Lea, Flood 2014), as a pure
//! function of a counter ([`splitmix64`], for draws that must not depend on the order they are
//! asked for, such as the plant's white noise) and as a stream ([`SplitMix64`], for an offline
//! fit's sample states or a test's random calls).

/// The SplitMix64 output for the state `z`: the state advanced by the golden gamma, then the
/// bijective 64-bit finaliser.
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in (0, 1] from the 53 high bits of `bits`.
pub fn unit_open_closed(bits: u64) -> f64 {
    ((bits >> 11) as f64 + 1.0) * (1.0 / 9_007_199_254_740_992.0)
}

/// SplitMix64 as a sequential generator: each call returns [`splitmix64`] of the state and
/// advances the state by the golden gamma.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        let out = splitmix64(self.state);
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        out
    }

    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        unit_open_closed(self.next_u64())
    }

    /// Uniform in 0..n (n > 0; the bias of the modulo is below n / 2⁶⁴).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stream_is_the_counter_function_of_successive_states() {
        let mut g = SplitMix64::new(42);
        for k in 0..100u64 {
            let state = 42u64.wrapping_add(k.wrapping_mul(0x9E37_79B9_7F4A_7C15));
            assert_eq!(g.next_u64(), splitmix64(state));
        }
    }

    #[test]
    fn known_values_of_splitmix64() {
        // The first outputs of the reference implementation seeded with 0.
        let mut g = SplitMix64::new(0);
        assert_eq!(g.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(g.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn uniform_draws_fill_the_unit_interval_evenly() {
        let mut g = SplitMix64::new(7);
        let mut bins = [0u32; 10];
        for _ in 0..100_000 {
            let u = g.uniform();
            assert!(u > 0.0 && u <= 1.0);
            bins[((u * 10.0).ceil() as usize - 1).min(9)] += 1;
        }
        // 5 standard deviations of a binomial(100000, 0.1) count: 474.
        for b in bins {
            assert!((b as i64 - 10_000).abs() < 474, "{bins:?}");
        }
    }
}
