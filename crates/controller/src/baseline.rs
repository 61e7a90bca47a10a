//! The comparison baseline: a PD law on the measured link angles, with a filtered
//! ("dirty") derivative, u = Kp(θd − y) + Kd(θ̇d − ẏ_f). Not from the paper.

flexible_joint_common::codec_struct! {
    /// Gains of the link-angle PD law. The declared start values are the best gains of the grid
    /// of `cargo run --release --example pd_sweep` on the Fig. 3 scenario with the arctan term
    /// ×0.01: RMS 0.59 / 0.73 rad. Every gain set with Kp1 ≥ 5 N·m/rad diverged (non-collocated
    /// feedback through the joint spring); none tracks.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct PdGains {
        /// Kp per joint (N·m/rad).
        pub kp: [f64; 2],
        /// Kd per joint (N·m·s/rad).
        pub kd: [f64; 2],
        /// Time constant of the first-order filter on the differenced link angle (s).
        pub derivative_time_constant: f64,
    }
}

flexible_joint_common::codec_struct! {
    /// The PD law's memory: the last measurement and the filtered velocity.
    #[derive(Debug, Clone, Copy, PartialEq, Default)]
    pub struct PdState {
        previous: [f64; 2],
        velocity: [f64; 2],
        started: bool,
    }
}

impl PdState {
    /// u (unsaturated) at a sample with period `ts`, measurement `y` and reference
    /// [θd, θ̇d, θ̈d, θd⁽³⁾] per joint.
    pub fn control(
        &mut self,
        gains: &PdGains,
        ts: f64,
        y: [f64; 2],
        reference: [[f64; 4]; 2],
    ) -> [f64; 2] {
        if !self.started {
            self.previous = y;
            self.started = true;
        }
        let alpha = ts / (gains.derivative_time_constant + ts);
        let mut u = [0.0; 2];
        for i in 0..2 {
            let raw = (y[i] - self.previous[i]) / ts;
            self.velocity[i] += alpha * (raw - self.velocity[i]);
            self.previous[i] = y[i];
            u[i] = gains.kp[i] * (reference[i][0] - y[i])
                + gains.kd[i] * (reference[i][1] - self.velocity[i]);
        }
        u
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn proportional_and_derivative_parts() {
        let g = PdGains {
            kp: [2.0, 3.0],
            kd: [0.5, 0.0],
            derivative_time_constant: 0.0,
        };
        let mut s = PdState::default();
        let r = [[1.0, 0.4, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0]];
        // First sample: no velocity yet.
        assert_eq!(s.control(&g, 0.01, [0.0, 0.0], r), [2.0 + 0.2, -3.0]);
        // y1 moved by 0.01 in 0.01 s: velocity 1 (unfiltered with τ = 0).
        let u = s.control(&g, 0.01, [0.01, 0.0], r);
        assert!((u[0] - (2.0 * 0.99 + 0.5 * (0.4 - 1.0))).abs() < 1e-12);
    }

    #[test]
    fn the_derivative_filter_converges_to_the_slope() {
        let g = PdGains {
            kp: [0.0; 2],
            kd: [1.0; 2],
            derivative_time_constant: 0.01,
        };
        let mut s = PdState::default();
        let r = [[0.0; 4]; 2];
        let mut u = [0.0; 2];
        for k in 0..1000 {
            let y = 0.5 * k as f64 * 0.001;
            u = s.control(&g, 0.001, [y, -y], r);
        }
        assert!(
            (u[0] + 0.5).abs() < 1e-9 && (u[1] - 0.5).abs() < 1e-9,
            "{u:?}"
        );
    }
}
