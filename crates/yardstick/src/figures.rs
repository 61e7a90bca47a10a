//! The figures of merit of a closed-loop run against the user's reference, accumulated at every
//! communication point, and the bars they are judged by (the README's; python-tests/yardstick.py
//! holds the same numbers, and a test checks that the two agree).

/// A link more than one turn from the user's reference: the run diverged (rad).
pub const DIVERGED: f64 = 2.0 * std::f64::consts::PI;
/// The "max after settle" figure counts the errors from this time on (s).
pub const SETTLE: f64 = 2.0;
/// The controller's own θd more than this from the user's reference (rad) at any communication
/// point but the first: the controller moved the reference (a tracking restart, a clamped
/// command), and the run is outside the bars whatever its figures. (The controller's θd at the
/// start time is its value before its first sample has read y(0); the comparison starts after.)
pub const STRAY_TOLERANCE: f64 = 1e-3;

/// The bars of a run, per joint: RMS error, max error after [`SETTLE`], share of samples at
/// ±u_max, mean abs(du) per millisecond of simulated time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bars {
    pub rms: f64,
    pub max_after_settle: f64,
    pub saturated: f64,
    pub du_per_ms: f64,
}

/// The bars of the README: RMS ≤ 0.005 rad, max ≤ 0.02 rad after 2 s, no sample at ±u_max,
/// mean abs(du) ≤ 0.02 N·m per ms. "Twice the bars" doubles all but the saturation (none).
pub const BARS: Bars = Bars {
    rms: 0.005,
    max_after_settle: 0.02,
    saturated: 0.0,
    du_per_ms: 0.02,
};

/// Running sums over the communication points of a run (from `since` on, but divergence and
/// the reference's stray over the whole run).
#[derive(Debug, Clone, PartialEq)]
pub struct Figures {
    u_max: f64,
    since: f64,
    points: u64,
    squared_error: [f64; 2],
    max_after_settle: [f64; 2],
    saturated: [u64; 2],
    sum_du: [f64; 2],
    last_u: Option<[f64; 2]>,
    first_time: Option<f64>,
    last_time: f64,
    worst: f64,
    stray: [f64; 2],
    seen: u64,
}

/// The figures of a run, judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Judged {
    /// The run reached its stop time.
    pub finished: bool,
    /// The last communication point.
    pub end_time: f64,
    pub rms: [f64; 2],
    /// NaN when no point of the judged span lies after [`SETTLE`].
    pub max_after_settle: [f64; 2],
    pub saturated: [f64; 2],
    /// Mean abs(du) per communication point, and per millisecond of simulated time.
    pub mean_du: [f64; 2],
    pub du_per_ms: [f64; 2],
    /// The largest abs(θd − θref) of the controller's own θd (all points but the first).
    pub stray: [f64; 2],
    /// The largest abs(θ − θref) of the whole run.
    pub worst: f64,
}

impl Figures {
    pub fn new(u_max: f64) -> Self {
        Figures {
            u_max,
            since: f64::NEG_INFINITY,
            points: 0,
            squared_error: [0.0; 2],
            max_after_settle: [f64::NAN; 2],
            saturated: [0; 2],
            sum_du: [0.0; 2],
            last_u: None,
            first_time: None,
            last_time: 0.0,
            worst: 0.0,
            stray: [0.0; 2],
            seen: 0,
        }
    }

    /// Judges the figures over the points from `t` on (the last seconds of a case).
    pub fn since(mut self, t: f64) -> Self {
        self.since = t;
        self
    }

    /// One communication point: the plant's link angles, the controller's u and θd, and the
    /// user's reference.
    pub fn add(
        &mut self,
        t: f64,
        theta: [f64; 2],
        u: [f64; 2],
        theta_d: [f64; 2],
        reference: [f64; 2],
    ) {
        self.seen += 1;
        for j in 0..2 {
            let e = theta[j] - reference[j];
            self.worst = self.worst.max(e.abs());
            if self.seen > 1 {
                self.stray[j] = self.stray[j].max((theta_d[j] - reference[j]).abs());
            }
        }
        if t < self.since {
            return;
        }
        self.points += 1;
        self.first_time.get_or_insert(t);
        self.last_time = t;
        for j in 0..2 {
            let e = theta[j] - reference[j];
            self.squared_error[j] += e * e;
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

    pub fn judged(&self, finished: bool) -> Judged {
        let n = self.points.max(1) as f64;
        let span_ms = (self.last_time - self.first_time.unwrap_or(0.0)) / 1e-3;
        let per = |f: &dyn Fn(usize) -> f64| [f(0), f(1)];
        Judged {
            finished,
            end_time: self.last_time,
            rms: per(&|j| (self.squared_error[j] / n).sqrt()),
            max_after_settle: self.max_after_settle,
            saturated: per(&|j| self.saturated[j] as f64 / n),
            mean_du: per(&|j| {
                if self.points > 1 {
                    self.sum_du[j] / (self.points - 1) as f64
                } else {
                    0.0
                }
            }),
            du_per_ms: per(&|j| {
                if span_ms > 0.0 {
                    self.sum_du[j] / span_ms
                } else {
                    0.0
                }
            }),
            stray: self.stray,
            worst: self.worst,
        }
    }
}

impl Judged {
    /// Stopped early, or a link more than one turn from the user's reference.
    pub fn diverged(&self) -> bool {
        !self.finished || self.worst.is_nan() || self.worst > DIVERGED
    }

    /// The controller's θd left the user's reference: it restarted or clamped it.
    pub fn reference_moved(&self) -> bool {
        self.stray
            .iter()
            .any(|s| s.is_nan() || *s > STRAY_TOLERANCE)
    }

    /// Within `factor` times the bars (the saturation bar stays at none): not diverged, the
    /// reference not moved, and every figure of both joints at or below its bar.
    pub fn within(&self, bars: &Bars, factor: f64) -> bool {
        let le = |x: f64, bar: f64| x <= bar; // false for NaN
        !self.diverged()
            && !self.reference_moved()
            && (0..2).all(|j| {
                le(self.rms[j], factor * bars.rms)
                    && le(self.max_after_settle[j], factor * bars.max_after_settle)
                    && le(self.saturated[j], bars.saturated)
                    && le(self.du_per_ms[j], factor * bars.du_per_ms)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(error: f64, stray: f64) -> Judged {
        let mut f = Figures::new(15.0);
        for k in 0..=4000 {
            let t = k as f64 * 1e-3;
            let r = [1.0, -1.0];
            let d = if k == 3000 { stray } else { 0.0 };
            f.add(t, [r[0] + error, r[1]], [0.1, 0.1], [r[0] + d, r[1]], r);
        }
        f.judged(true)
    }

    #[test]
    fn the_error_is_taken_against_the_users_reference() {
        let m = run(0.004, 0.0);
        assert!((m.rms[0] - 0.004).abs() < 1e-12 && m.rms[1] == 0.0);
        assert!((m.max_after_settle[0] - 0.004).abs() < 1e-12);
        assert!(m.within(&BARS, 1.0));
        assert!(!run(0.006, 0.0).within(&BARS, 1.0));
        assert!(run(0.006, 0.0).within(&BARS, 2.0));
    }

    #[test]
    fn a_moved_reference_is_outside_whatever_the_figures() {
        let m = run(0.0, 0.1);
        assert!(m.reference_moved() && (m.stray[0] - 0.1).abs() < 1e-12);
        assert!(!m.within(&BARS, 2.0));
        assert!(run(0.0, 0.9 * STRAY_TOLERANCE).within(&BARS, 1.0));
    }

    #[test]
    fn the_first_point_does_not_count_for_the_stray() {
        let mut f = Figures::new(15.0);
        f.add(0.0, [0.5; 2], [0.0; 2], [0.0; 2], [0.5; 2]);
        f.add(0.001, [0.5; 2], [0.0; 2], [0.5; 2], [0.5; 2]);
        assert!(!f.judged(true).reference_moved());
    }

    #[test]
    fn saturation_chatter_and_divergence_are_outside() {
        let mut f = Figures::new(15.0);
        for k in 0..1000 {
            let u = if k == 500 { 15.0 } else { 0.0 };
            f.add(k as f64 * 1e-3, [0.0; 2], [u, 0.0], [0.0; 2], [0.0; 2]);
        }
        let m = f.judged(true);
        assert_eq!(m.saturated[0], 1e-3);
        assert!(!m.within(&BARS, 2.0));
        let mut g = Figures::new(15.0).since(0.5);
        g.add(0.0, [7.0, 0.0], [0.0; 2], [0.0; 2], [0.0; 2]);
        g.add(1.0, [0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let m = g.judged(true);
        assert!(m.diverged() && m.rms == [0.0, 0.0]);
        assert!(run(0.0, 0.0).within(&BARS, 1.0));
        assert!(!Figures::new(15.0).judged(false).within(&BARS, 2.0));
    }
}
