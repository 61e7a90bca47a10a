//! The figures of merit of a closed-loop run, accumulated at every communication point with the
//! definitions of `metrics` in python-tests/closed_loop.py (so that both masters report the same
//! numbers for the same run), and the communication-step schedule.

use crate::options::Steps;
use flexible_joint_common::rng::SplitMix64;

/// A tracking error beyond one turn of a link counts as divergence (closed_loop.DIVERGED).
const DIVERGED: f64 = 2.0 * std::f64::consts::PI;
/// Errors after this time count for the "max after settle" figure (s).
const SETTLE: f64 = 2.0;

/// Running sums over the communication points t_0 … t_n.
pub struct Metrics {
    u_max: f64,
    points: u64,
    squared_error: [f64; 2],
    max_after_settle: [f64; 2],
    worst: f64,
    saturated: [u64; 2],
    sum_du: [f64; 2],
    last_u: Option<[f64; 2]>,
    start_time: Option<f64>,
    end_time: f64,
    /// The controller's `supervisor_actions` at the end, if it has that output.
    pub supervisor_actions: Option<i32>,
}

impl Metrics {
    pub fn new(u_max: f64) -> Self {
        Metrics {
            u_max,
            points: 0,
            squared_error: [0.0; 2],
            max_after_settle: [f64::NAN; 2],
            worst: 0.0,
            saturated: [0; 2],
            sum_du: [0.0; 2],
            last_u: None,
            start_time: None,
            end_time: 0.0,
            supervisor_actions: None,
        }
    }

    /// One communication point: the link angles, the controller's u and reference.
    pub fn add(&mut self, t: f64, theta: [f64; 2], u: [f64; 2], theta_d: [f64; 2]) {
        self.points += 1;
        self.start_time.get_or_insert(t);
        self.end_time = t;
        for j in 0..2 {
            let e = theta[j] - theta_d[j];
            self.squared_error[j] += e * e;
            self.worst = self.worst.max(e.abs());
            if t >= SETTLE {
                self.max_after_settle[j] = if self.max_after_settle[j].is_nan() {
                    e.abs()
                } else {
                    self.max_after_settle[j].max(e.abs())
                };
            }
            if u[j].abs() >= self.u_max {
                self.saturated[j] += 1;
            }
            if let Some(last) = self.last_u {
                self.sum_du[j] += (u[j] - last[j]).abs();
            }
        }
        self.last_u = Some(u);
    }

    /// The figures as one JSON object; `status` is "finished" or why the run stopped.
    pub fn json(&self, status: &str) -> String {
        let n = self.points.max(1) as f64;
        let span_ms = (self.end_time - self.start_time.unwrap_or(0.0)) / 1e-3;
        let number = |x: f64| {
            if x.is_finite() {
                format!("{x:e}")
            } else {
                "NaN".into()
            }
        };
        let mut s = format!(
            "{{\"status\": \"{}\", \"end_time\": {}, \"diverged\": {}",
            json_escape(status),
            number(self.end_time),
            status != "finished" || self.worst > DIVERGED
        );
        for j in 0..2 {
            let k = j + 1;
            let du = if self.points > 1 {
                self.sum_du[j] / (self.points - 1) as f64
            } else {
                0.0
            };
            s.push_str(&format!(
                ", \"rms{k}\": {}, \"max_after_settle{k}\": {}, \"saturated{k}\": {}, \"mean_du{k}\": {}, \"du_per_ms{k}\": {}",
                number((self.squared_error[j] / n).sqrt()),
                number(self.max_after_settle[j]),
                number(self.saturated[j] as f64 / n),
                number(du),
                number(if span_ms > 0.0 { self.sum_du[j] / span_ms } else { 0.0 })
            ));
        }
        if let Some(n) = self.supervisor_actions {
            s.push_str(&format!(", \"supervisor_actions\": {n}"));
        }
        s.push('}');
        s
    }
}

fn json_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out
}

/// The communication points and steps of a run up to `stop`.
pub struct Schedule {
    steps: Steps,
    stop: f64,
    k: u64,
    t: f64,
    rng: SplitMix64,
}

impl Schedule {
    pub fn new(steps: Steps, stop: f64) -> Self {
        let seed = match steps {
            Steps::Random { seed, .. } => seed,
            Steps::Fixed(_) => 0,
        };
        Schedule {
            steps,
            stop,
            k: 0,
            t: 0.0,
            rng: SplitMix64::new(seed),
        }
    }

    /// The number of steps of a fixed schedule (for reserving memory; an estimate otherwise).
    pub fn len_hint(&self) -> usize {
        let h = match self.steps {
            Steps::Fixed(h) => h,
            Steps::Random { low, high, .. } => 0.5 * (low + high),
        };
        (self.stop / h).round() as usize
    }

    /// The present communication point.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The step from the present communication point, or None at the stop time; advances.
    pub fn next_step(&mut self) -> Option<f64> {
        let (t, h) = match self.steps {
            Steps::Fixed(h) => {
                if self.k >= self.len_hint() as u64 {
                    return None;
                }
                // t_k = k·h, not a running sum, as python-tests/closed_loop.py.
                (self.k as f64 * h, h)
            }
            Steps::Random { low, high, .. } => {
                let left = self.stop - self.t;
                if left <= 1e-12 * self.stop.max(1.0) {
                    return None;
                }
                let h = low + (high - low) * self.rng.uniform();
                (self.t, h.min(left))
            }
        };
        self.k += 1;
        self.t = match self.steps {
            Steps::Fixed(h) => self.k as f64 * h,
            Steps::Random { .. } => t + h,
        };
        Some(h)
    }
}
