//! The closed loop of plant and sampled controller in plain Rust, with the figures of merit the
//! project reports: at t_k the plant gets the u_k the controller put out at t_k, the controller
//! steps with y_k, the plant steps with u_k held (the controller's outputs depend on no input of
//! the same instant, so the master's order does not matter).

use flexible_joint_controller::{Measurement, SampledController};
use flexible_joint_plant::Plant;

/// Figures of merit of one run (error = θi − θdi of the plant's link angles).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    pub rms_error: [f64; 2],
    /// max |θi − θdi| after `settle_time`.
    pub max_error_after_settle: [f64; 2],
    /// Fraction of samples with |ui| at its limit.
    pub saturated_fraction: [f64; 2],
    /// Mean |u_k − u_(k−1)| per sample.
    pub mean_du: [f64; 2],
    /// Whether the run reached its end with finite states.
    pub finished: bool,
    /// The time the run reached (the end, or the sample that failed).
    pub end_time: f64,
    /// The largest |θi − θdi| over the whole run.
    pub max_error: f64,
}

impl Metrics {
    /// Stopped early, or a link more than one turn (2π rad) from its reference.
    pub fn diverged(&self) -> bool {
        !self.finished || self.max_error > 2.0 * std::f64::consts::PI
    }
}

/// Runs `duration` seconds at the controller's sample period.
pub fn simulate(
    plant: &mut Plant,
    controller: &mut SampledController,
    duration: f64,
    settle_time: f64,
) -> Metrics {
    let ts = controller.params.sample_period;
    let u_max = controller.params.u_max;
    let n = (duration / ts).round() as u64;
    let mut m = Metrics::default();
    let mut sq = [0.0; 2];
    let mut du = [0.0; 2];
    let mut sat = [0u64; 2];
    let mut last_u = [0.0; 2];
    for k in 0..n {
        let t = k as f64 * ts;
        let x = plant.state();
        let y = [x[0], x[1]];
        let meas = Measurement {
            y,
            command: [0.0; 2],
        };
        m.end_time = t;
        // The outputs at t (the u put out at t, θd(t)) depend on no input of t.
        let u = controller.state.output;
        let theta_d = controller.state.theta_d;
        if controller.advance(t, ts, &meas).is_err() {
            return m;
        }
        for i in 0..2 {
            let e = y[i] - theta_d[i];
            sq[i] += e * e;
            m.max_error = m.max_error.max(e.abs());
            if t >= settle_time {
                m.max_error_after_settle[i] = m.max_error_after_settle[i].max(e.abs());
            }
            if k > 0 {
                du[i] += (u[i] - last_u[i]).abs();
            }
            sat[i] += (u[i].abs() >= u_max) as u64;
        }
        last_u = u;
        plant.set_input(u);
        if plant.step(ts).is_err() {
            return m;
        }
    }
    for i in 0..2 {
        m.rms_error[i] = (sq[i] / n as f64).sqrt();
        m.saturated_fraction[i] = sat[i] as f64 / n as f64;
        m.mean_du[i] = du[i] / (n - 1).max(1) as f64;
    }
    m.finished = true;
    m.end_time = duration;
    m
}
