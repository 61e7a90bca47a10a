//! Actuator nonlinearities of Section II-B: deadzone (2) and backlash (3).

flexible_joint_common::codec_struct! {
    /// Deadzone of eq. (2): τ = m⁻(u − d⁻) for u ≤ d⁻, 0 inside (d⁻, d⁺), m⁺(u − d⁺) for u ≥ d⁺.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Deadzone {
        /// Whether the deadzone acts (false: τ = u).
        pub enabled: bool,
        /// d⁻ < 0, the left break point (Section IV: −0.1 N·m).
        pub d_minus: f64,
        /// d⁺ > 0, the right break point (Section IV: 0.1 N·m).
        pub d_plus: f64,
        /// m⁻ > 0, the left slope (Section IV: 1).
        pub m_minus: f64,
        /// m⁺ > 0, the right slope (Section IV: 1).
        pub m_plus: f64,
    }
}

impl Deadzone {
    /// τ of eq. (2) for the commanded torque `u` (u itself when the deadzone is off).
    pub fn output(&self, u: f64) -> f64 {
        if !self.enabled {
            u
        } else if u <= self.d_minus {
            self.m_minus * (u - self.d_minus)
        } else if u >= self.d_plus {
            self.m_plus * (u - self.d_plus)
        } else {
            0.0
        }
    }
}

flexible_joint_common::codec_struct! {
    /// Backlash of eq. (3) between the deadzone output τ and the driving torque T.
    ///
    /// Eq. (3) moves T with m·τ̇ only while T sits on one of the lines T = m(τ − d⁺) (pushing up) or
    /// T = m(τ − d⁻) (pushing down), and holds T otherwise. For a piecewise-constant τ (the input is
    /// held over each communication step) this is exactly the play operator
    /// T ← clamp(T, m(τ − d⁺), m(τ − d⁻)), applied whenever τ changes.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Backlash {
        /// Whether the backlash acts (false: T = τ).
        pub enabled: bool,
        /// d⁻ < 0 (Section IV: −0.1 N·m).
        pub d_minus: f64,
        /// d⁺ > 0 (Section IV: 0.1 N·m).
        pub d_plus: f64,
        /// m > 0 (Section IV: 1).
        pub m: f64,
    }
}

impl Backlash {
    /// The output T after the input has moved to `tau`, starting from the output `previous`
    /// (`tau` itself when the backlash is off).
    pub fn output(&self, previous: f64, tau: f64) -> f64 {
        if !self.enabled {
            return tau;
        }
        let lower = self.m * (tau - self.d_plus);
        let upper = self.m * (tau - self.d_minus);
        previous.max(lower).min(upper)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexible_joint_common::math;

    #[test]
    fn deadzone_follows_eq_2() {
        let dz = Deadzone {
            enabled: true,
            d_minus: -0.2,
            d_plus: 0.1,
            m_minus: 2.0,
            m_plus: 0.5,
        };
        assert_eq!(dz.output(0.0), 0.0);
        assert_eq!(dz.output(0.09), 0.0);
        assert_eq!(dz.output(-0.19), 0.0);
        assert_eq!(dz.output(0.1), 0.0);
        assert_eq!(dz.output(-0.2), 0.0);
        assert!((dz.output(1.1) - 0.5).abs() < 1e-15);
        assert!((dz.output(-1.2) + 2.0).abs() < 1e-15);
        assert_eq!(
            Deadzone {
                enabled: false,
                ..dz
            }
            .output(0.05),
            0.05
        );
        // Continuous at the break points, monotone.
        let mut last = f64::NEG_INFINITY;
        for k in -300..=300 {
            let u = k as f64 * 0.01;
            let t = dz.output(u);
            assert!(t >= last);
            last = t;
        }
    }

    #[test]
    fn backlash_is_the_play_operator_of_eq_3() {
        let b = crate::PlantParams::paper().backlash;
        // Inside the gap the output holds.
        let mut t = 0.0;
        for tau in [0.05, -0.05, 0.099, -0.099] {
            t = b.output(t, tau);
            assert_eq!(t, 0.0);
        }
        // Pushing up: T = m(τ − d⁺) once engaged.
        t = b.output(t, 0.5);
        assert!((t - 0.4).abs() < 1e-15);
        t = b.output(t, 0.7);
        assert!((t - 0.6).abs() < 1e-15);
        // Reversing: T holds until τ has crossed the 0.2 wide gap, then follows m(τ − d⁻).
        t = b.output(t, 0.55);
        assert!((t - 0.6).abs() < 1e-15);
        t = b.output(t, 0.5);
        assert!((t - 0.6).abs() < 1e-15);
        t = b.output(t, 0.3);
        assert!((t - 0.4).abs() < 1e-15);
        // Slope m scales both lines.
        let b2 = Backlash { m: 2.0, ..b };
        assert!((b2.output(0.0, 1.0) - 1.8).abs() < 1e-15);
        assert!((b2.output(0.0, -1.0) + 1.8).abs() < 1e-15);
        // Off, it passes the input through.
        let off = Backlash {
            enabled: false,
            ..b
        };
        assert_eq!(off.output(0.3, -0.7), -0.7);
    }

    #[test]
    fn backlash_traces_a_hysteresis_loop_on_a_sine() {
        // For τ = sin(φ), after the first quarter the output peaks at 1 − d⁺ = 0.9, and it crosses
        // τ = 0 at T = −0.1 on the way up and at T = +0.1 on the way down: the loop is d⁺ − d⁻ wide.
        let b = crate::PlantParams::paper().backlash;
        let n = 4000; // samples per half period
        let mut t = 0.0;
        let mut max_t = f64::MIN;
        let mut at = std::collections::HashMap::new();
        for k in 0..=4 * n {
            let tau = math::sin(k as f64 / n as f64 * std::f64::consts::PI);
            t = b.output(t, tau);
            max_t = max_t.max(t);
            at.insert(k, t);
        }
        assert!((max_t - 0.9).abs() < 1e-6);
        assert!(
            (at[&(3 * n)] - 0.1).abs() < 1e-3,
            "falling through 0: {}",
            at[&(3 * n)]
        );
        assert!(
            (at[&(4 * n)] + 0.1).abs() < 1e-3,
            "rising through 0: {}",
            at[&(4 * n)]
        );
    }
}
