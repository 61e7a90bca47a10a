//! The figures of merit of a closed-loop run as one JSON object (the keys of `metrics` in
//! python-tests/closed_loop.py), judged by the yardstick of `flexible-joint-yardstick` against
//! the user's reference, and the communication-step schedule.

use crate::options::Steps;
use flexible_joint_common::rng::SplitMix64;
use flexible_joint_yardstick::{Judged, BARS};

/// The figures as one JSON object; `status` is "finished" or why the run stopped;
/// `supervisor_actions` the controller's count at the end, and `governor_share` the share of
/// points at which its governor acted, if it has those outputs.
pub fn json(
    m: &Judged,
    status: &str,
    supervisor_actions: Option<i32>,
    governor_share: Option<f64>,
) -> String {
    let number = |x: f64| {
        if x.is_finite() {
            format!("{x:e}")
        } else {
            "NaN".into()
        }
    };
    let mut s = format!(
        "{{\"status\": \"{}\", \"end_time\": {}, \"diverged\": {}, \"reference_moved\": {}, \"within_bars\": {}, \"within_2x_bars\": {}",
        json_escape(status),
        number(m.end_time),
        m.diverged(),
        m.reference_moved(),
        m.within(&BARS, 1.0),
        m.within(&BARS, 2.0)
    );
    for j in 0..2 {
        let k = j + 1;
        s.push_str(&format!(
            ", \"rms{k}\": {}, \"max_after_settle{k}\": {}, \"saturated{k}\": {}, \"mean_du{k}\": {}, \"du_per_ms{k}\": {}, \"reference_stray{k}\": {}",
            number(m.rms[j]),
            number(m.max_after_settle[j]),
            number(m.saturated[j]),
            number(m.mean_du[j]),
            number(m.du_per_ms[j]),
            number(m.stray[j])
        ));
    }
    s.push_str(&format!(", \"worst_error\": {}", number(m.worst)));
    if let Some(n) = supervisor_actions {
        s.push_str(&format!(", \"supervisor_actions\": {n}"));
    }
    if let Some(share) = governor_share {
        s.push_str(&format!(", \"governor_share\": {}", number(share)));
    }
    s.push('}');
    s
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

/// The communication points and steps of a run up to `stop`. Fixed steps: t_k = k·h, and when
/// h does not divide the stop time, one shorter last step that ends at it.
pub struct Schedule {
    steps: Steps,
    stop: f64,
    k: u64,
    t: f64,
    rng: SplitMix64,
}

/// The whole steps of `h` in `stop`, and whether a shorter last step follows (a stop time within
/// 1e-9 relative of n·h is n steps).
pub fn whole_steps(h: f64, stop: f64) -> (u64, bool) {
    let n = (stop / h).round();
    if (n * h - stop).abs() <= 1e-9 * stop.max(h) {
        (n as u64, false)
    } else {
        ((stop / h).floor() as u64, true)
    }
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
        match self.steps {
            Steps::Fixed(h) => {
                let (n, partial) = whole_steps(h, self.stop);
                (n + partial as u64) as usize
            }
            Steps::Random { low, high, .. } => (self.stop / (0.5 * (low + high))).round() as usize,
        }
    }

    /// The present communication point.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The step from the present communication point, or None at the stop time; advances.
    pub fn next_step(&mut self) -> Option<f64> {
        let h = match self.steps {
            Steps::Fixed(h) => {
                let (n, partial) = whole_steps(h, self.stop);
                if self.k < n {
                    // t_k = k·h, not a running sum, as python-tests/closed_loop.py.
                    self.t = (self.k + 1) as f64 * h;
                    h
                } else if partial && self.k == n {
                    let last = self.stop - self.t;
                    self.t = self.stop;
                    last
                } else {
                    return None;
                }
            }
            Steps::Random { low, high, .. } => {
                let left = self.stop - self.t;
                if left <= 1e-12 * self.stop.max(1.0) {
                    return None;
                }
                let h = (low + (high - low) * self.rng.uniform()).min(left);
                self.t += h;
                h
            }
        };
        self.k += 1;
        Some(h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(steps: Steps, stop: f64) -> Vec<(f64, f64)> {
        let mut s = Schedule::new(steps, stop);
        let mut out = Vec::new();
        loop {
            let t = s.time();
            match s.next_step() {
                Some(h) => out.push((t, h)),
                None => return out,
            }
        }
    }

    #[test]
    fn a_step_that_does_not_divide_the_stop_time_ends_with_a_shorter_one_at_it() {
        for h in [0.0015, 0.0007, 0.0035] {
            let p = points(Steps::Fixed(h), 40.0);
            let (t, last) = *p.last().unwrap();
            assert!((t + last - 40.0).abs() < 1e-12, "{h}: ends at {}", t + last);
            assert!(last > 0.0 && last < h, "{h}: last step {last}");
            assert!(p[..p.len() - 1].iter().all(|(_, s)| *s == h));
        }
        let p = points(Steps::Fixed(0.001), 40.0);
        assert_eq!(p.len(), 40_000);
        assert_eq!(p.last().unwrap().0, 39_999.0 * 0.001);
    }
}
