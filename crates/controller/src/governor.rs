//! The loop-gain governor (not in the paper; docs/paper-notes.md, D19): what keeps the loop of
//! backstepping (8) from chattering when the arm answers a torque more strongly than the
//! identifier's input gain ĝ4 of (5) says (a lighter link or rotor than Section IV's, a softer
//! damping). Backstepping divides by ĝ4 (u = ĝ4⁻¹(…)), so an input gain too small by a factor λ
//! is a loop gain too large by λ; sampled at 1 ms with the observer of (7) in the loop, that
//! ends in a limit cycle of u between ±u_max while the link angles still track.
//!
//! Per joint o the governor watches the chatter level q_o, the mean of abs(Δu_o)/Δt over the
//! last `window` seconds (exponentially weighted). While q_o is above `threshold` it raises the
//! input gain that the control law (8) divides by, row o of ĝ4, by a factor λo (d ln λo/dt =
//! `rise`, up to `max_factor`); otherwise ln λo returns to 0 with the time constant `recovery`.
//! So the torque put out is u_o/λo, the law's u saturating at ±λo·u_max so that the arm still
//! gets ±u_max; the observer (7) and the identifier keep ĝ4 and are told the torque put out.
//! While the tracking error is above `error_gate` the loop needs its authority: λ does not rise
//! and returns to 1 faster (`gated_recovery`). With λ = 1 (as on the Fig. 3 run, where q stays
//! far below the threshold) the law is bit for bit the one without the governor.

use flexible_joint_common::math;

flexible_joint_common::codec_struct! {
    /// The governor's switch and constants.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct GovernorParams {
        /// On or off (the paper: none).
        pub enabled: bool,
        /// The chatter level (N·m/s) above which λ rises.
        pub threshold: f64,
        /// The averaging time (s) of the chatter level.
        pub window: f64,
        /// The rate (1/s) at which ln λ rises while the level is above the threshold.
        pub rise: f64,
        /// The time constant (s) with which ln λ returns to 0 otherwise.
        pub recovery: f64,
        /// The largest λ.
        pub max_factor: f64,
        /// The tracking error (rad) above which λ is not raised; 0 = no gate.
        pub error_gate: f64,
        /// The time constant (s) with which ln λ returns to 0 while the error is above the
        /// gate (the loop needs its authority back); 0 = `recovery`.
        pub gated_recovery: f64,
    }
}

flexible_joint_common::codec_struct! {
    /// The governor's state: per joint, the chatter level, the factor λ and whether λ is rising.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct GovernorState {
        /// q_o (N·m/s).
        pub level: [f64; 2],
        /// λo ≥ 1: the factor on row o of ĝ4 in the control law (8).
        pub factor: [f64; 2],
        /// Whether λo rose at the last sample.
        pub raising: [bool; 2],
    }
}

impl Default for GovernorState {
    fn default() -> Self {
        GovernorState {
            level: [0.0; 2],
            factor: [1.0; 2],
            raising: [false; 2],
        }
    }
}

impl GovernorState {
    /// One sample, `dt` (s) after the last: the chatter level from the torque just put out
    /// against the one before, then λ, with `error` the largest abs(y − θd) (rad) at the sample.
    /// Returns the joint and its level when λ of that joint starts to rise (an episode, which
    /// the caller logs).
    pub fn update(
        &mut self,
        p: &GovernorParams,
        output: &[f64; 2],
        previous: &[f64; 2],
        dt: f64,
        error: f64,
    ) -> Option<(usize, f64)> {
        if dt.is_nan() || dt <= 0.0 {
            return None;
        }
        let weight = (dt / p.window.max(dt)).min(1.0);
        // A NaN error gates too.
        let gated = p.error_gate > 0.0 && (error.is_nan() || error > p.error_gate);
        let mut episode = None;
        for o in 0..2 {
            let rate = (output[o] - previous[o]).abs() / dt;
            let rate = if rate.is_finite() { rate } else { 0.0 };
            self.level[o] += weight * (rate - self.level[o]);
            let raising = self.level[o] > p.threshold && !gated;
            let recovery = if gated && p.gated_recovery > 0.0 {
                p.gated_recovery
            } else {
                p.recovery
            };
            let mut ln = math::ln(self.factor[o]);
            if raising {
                ln += p.rise * dt;
            } else if recovery > 0.0 {
                ln -= ln * (dt / recovery).min(1.0);
            }
            self.factor[o] = math::exp(ln).clamp(1.0, p.max_factor.max(1.0));
            if raising && !self.raising[o] && episode.is_none() {
                episode = Some((o, self.level[o]));
            }
            self.raising[o] = raising;
        }
        episode
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> GovernorParams {
        GovernorParams {
            enabled: true,
            threshold: 500.0,
            window: 0.2,
            rise: 2.0,
            recovery: 20.0,
            max_factor: 4.0,
            error_gate: 0.06,
            gated_recovery: 1.0,
        }
    }

    /// u alternating between ±15 N·m every 1 ms: 30 000 N·m/s of chatter.
    fn chatter(g: &mut GovernorState, p: &GovernorParams, samples: usize) -> Vec<(usize, f64)> {
        let mut episodes = vec![];
        for k in 0..samples {
            let (a, b) = if k % 2 == 0 {
                (15.0, -15.0)
            } else {
                (-15.0, 15.0)
            };
            episodes.extend(g.update(p, &[a, a], &[b, b], 1e-3, 0.0));
        }
        episodes
    }

    #[test]
    fn chatter_raises_the_factor_at_the_rise_rate_up_to_its_bound() {
        let p = params();
        let mut g = GovernorState::default();
        let episodes = chatter(&mut g, &p, 300);
        // One episode, when joint 1's level first passes the threshold (both joints pass it at
        // the same sample: the first is reported).
        assert_eq!(episodes.len(), 1);
        assert_eq!(episodes[0].0, 0);
        assert!(episodes[0].1 > p.threshold);
        assert!(g.raising[0] && g.raising[1]);
        // The level passes 500 N·m/s within 4 samples; then ln λ rises by 2/s: λ ≈ e^(2·0.296).
        for o in 0..2 {
            assert!(
                (math::ln(g.factor[o]) - 2.0 * 0.296).abs() < 0.01,
                "{:?}",
                g.factor
            );
        }
        chatter(&mut g, &p, 5000);
        assert_eq!(g.factor, [p.max_factor; 2]);
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn a_steady_torque_lets_the_factor_return_to_one_with_the_recovery_time() {
        let p = params();
        let mut g = GovernorState::default();
        chatter(&mut g, &p, 300);
        let before = g.factor;
        let mut quiet = g;
        quiet.level = [0.0; 2];
        for _ in 0..3000 {
            assert_eq!(quiet.update(&p, &[1.0, 1.0], &[1.0, 1.0], 1e-3, 0.0), None);
        }
        for o in 0..2 {
            let expected = math::ln(before[o]) * (1.0 - 1e-3 / p.recovery).powi(3000);
            assert!((math::ln(quiet.factor[o]) - expected).abs() < 1e-12);
            assert!(!quiet.raising[o]);
        }
    }

    #[test]
    fn a_large_tracking_error_or_a_nan_one_stops_the_rise() {
        let p = params();
        for error in [2.0 * p.error_gate, f64::NAN] {
            let mut g = GovernorState::default();
            let mut episodes = 0;
            for k in 0..300 {
                let (a, b) = if k % 2 == 0 {
                    (15.0, -15.0)
                } else {
                    (-15.0, 15.0)
                };
                episodes += g.update(&p, &[a, a], &[b, b], 1e-3, error).is_some() as u32;
            }
            assert_eq!(episodes, 0);
            assert_eq!(g.factor, [1.0; 2]);
            assert!(g.level[0] > p.threshold, "the level is still measured");
        }
        // A factor already raised returns to 1 with `gated_recovery` while the error is large.
        let mut g = GovernorState::default();
        chatter(&mut g, &p, 300);
        let before = g.factor[0];
        for _ in 0..500 {
            g.update(&p, &[15.0, 15.0], &[-15.0, -15.0], 1e-3, 1.0);
        }
        let expected = math::ln(before) * (1.0 - 1e-3 / p.gated_recovery).powi(500);
        assert!(
            (math::ln(g.factor[0]) - expected).abs() < 1e-12,
            "{:?}",
            g.factor
        );
    }

    #[test]
    fn non_finite_torques_and_steps_leave_the_state_finite() {
        let p = params();
        let mut g = GovernorState::default();
        g.update(&p, &[f64::NAN, f64::INFINITY], &[0.0, 0.0], 1e-3, 0.0);
        assert_eq!(g, GovernorState::default());
        for dt in [0.0, -1e-3, f64::NAN] {
            assert_eq!(g.update(&p, &[15.0, 15.0], &[-15.0, -15.0], dt, 0.0), None);
            assert_eq!(g, GovernorState::default());
        }
    }
}
