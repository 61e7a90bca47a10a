//! The read of a payload edge from the link angles alone (not in the paper;
//! docs/paper-notes.md D28). At the sample instants it keeps (one per `Rule::period`, 2 ms by
//! default, the torque between averaged) the identifier's model (4)–(5) runs open loop from
//! the observer's x̂ at an anchor with the torques put out; each joint's residual
//! y − ŷ over the samples since the anchor is fitted by a cubic drift and, for an onset k0, by a
//! change of ĝ2's factor f from k0 on, taken as a step of the link acceleration by ∂ÿ/∂f at the
//! onset (½ (t − t_k0)² ∂ÿ/∂f). The drift is removed through its normal equations, the onset's
//! change by the Schur complement, so an onset costs sums over the window and no run of the
//! model. An onset is read when its change removes `threshold` times the running level of the
//! residual, changes f by more than `MIN_CHANGE`, and `CONFIRM` tests agree on it.
//!
//! Fixed arrays only: a push neither allocates nor logs.

#![allow(clippy::needless_range_loop)] // the index loops run over the joints o = 1, 2

use crate::hodnn::Vec8;
use crate::identifier::Identifier;
use nalgebra::{Matrix4, Vector2, Vector4};

/// The samples a window holds at most (30 ms at 0.25 ms sample periods).
pub const WINDOW_CAPACITY: usize = 128;
/// The window kept after a re-anchor and the longest before one (s).
const W_MIN: f64 = 0.012;
const W_MAX: f64 = 0.03;
/// The least samples of a test.
const MIN_SAMPLES: usize = 8;
/// The model's longest integration step between two kept samples (s), or the read's period if
/// that is longer.
const SUBSTEP: f64 = 1e-3;
/// The read's period in the default configuration (s; `edge.read_period`).
pub const READ_PERIOD: f64 = 2e-3;
/// The longest read period (s): a window of `W_MAX` must hold `MIN_SAMPLES` kept samples.
pub const MAX_READ_PERIOD: f64 = 3e-3;
const _: () = assert!(W_MAX / MAX_READ_PERIOD >= MIN_SAMPLES as f64);
/// The constants of a read's tests.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rule {
    /// How many times the running level an onset's change must remove.
    pub threshold: f64,
    /// No read before this time (s).
    pub since: f64,
    /// The floor of the residual level (rad).
    pub sigma: f64,
    /// The least relative change of f read.
    pub min_change: f64,
    /// No test within `holdoff` s after a read, none before `warmup` quiet tests.
    pub holdoff: f64,
    pub warmup: u64,
    /// The tests that must agree on a read, and how closely their factors must.
    pub confirm: u32,
    pub agree: f64,
    /// The read keeps the first sample instant at or after each instant of a grid of `period`
    /// s (0: every sample instant), the torque over the samples it passes over averaged into
    /// the sample kept before them; the model runs in steps of that length (or of `SUBSTEP`,
    /// whichever is longer) between kept samples.
    pub period: f64,
}

impl Rule {
    /// The product's rule (D28) with its threshold, start and period.
    pub fn new(threshold: f64, since: f64, period: f64) -> Self {
        Rule {
            threshold,
            since,
            sigma: 1e-7,
            min_change: 0.2,
            holdoff: 0.1,
            warmup: 200,
            confirm: 3,
            agree: 0.35,
            period,
        }
    }
}

/// The time scale of the drift's cubic (s; conditioning only).
const DRIFT_SCALE: f64 = 0.02;

flexible_joint_common::codec_struct! {
    /// What the read needs of each sample instant: its time, y, x̂ predicted to it (before its
    /// correction) and the u held from it on.
    #[derive(Clone, Copy, Debug, PartialEq, Default)]
    pub struct Sample {
        pub t: f64,
        pub y: [f64; 2],
        pub x_hat: Vec8,
        pub u: [f64; 2],
    }
}

flexible_joint_common::codec_struct! {
    /// The tests' memory: the running level of the residual without an edge, the last read and
    /// the candidate onset being confirmed (onset, factor, tests that read it).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Verdict {
        last_read: f64,
        level: f64,
        quiet_tests: u64,
        candidate: Option<(f64, (f64, u32))>,
    }
}

impl Default for Verdict {
    fn default() -> Self {
        Verdict {
            last_read: f64::NEG_INFINITY,
            level: 0.0,
            quiet_tests: 0,
            candidate: None,
        }
    }
}

impl Verdict {
    /// Whether a test at `now` may read (the hold-off after the last read is over).
    pub fn ready(&self, rule: &Rule, now: f64) -> bool {
        now - self.last_read >= rule.holdoff
    }

    /// Still learning the level at `now`: it takes `level` and says so.
    pub fn warming(&mut self, rule: &Rule, now: f64, level: f64) -> bool {
        let warming = self.quiet_tests < rule.warmup || now < rule.since;
        if warming {
            self.quiet(level, f64::NEG_INFINITY);
        }
        warming
    }

    /// The level a change is measured against.
    pub fn floor(&self, rule: &Rule) -> f64 {
        self.level.max(rule.sigma * rule.sigma)
    }

    /// A test that reads nothing: `level` joins the running level; a candidate whose onset left
    /// the window (from `start`) is dropped.
    pub fn quiet(&mut self, level: f64, start: f64) {
        self.level = if self.level > 0.0 {
            0.98 * self.level + 0.02 * level
        } else {
            level
        };
        self.quiet_tests += 1;
        if self.candidate.is_some_and(|c| c.0 < start) {
            self.candidate = None;
        }
    }

    /// The test at `now` (window from `start`, its last step `step`, its level `level`): the
    /// best onset removes `gain` and changes the factor from `f` to `f_star`. Some((onset,
    /// factor)) when that is a confirmed read.
    #[allow(clippy::too_many_arguments)]
    pub fn judge(
        &mut self,
        rule: &Rule,
        now: f64,
        start: f64,
        step: f64,
        level: f64,
        gain: f64,
        onset: f64,
        f: f64,
        f_star: f64,
    ) -> Option<(f64, f64)> {
        let stat = gain / self.floor(rule);
        if stat < rule.threshold || (f_star / f - 1.0).abs() < rule.min_change {
            self.quiet(level, start);
            return None;
        }
        let agrees = |t1: f64, f1: f64| {
            (onset - t1).abs() <= 1.5 * step && (f_star / f1 - 1.0).abs() < rule.agree
        };
        let (t1, f1, count) = match self.candidate {
            Some((t1, (f1, c))) if agrees(t1, f1) => {
                (t1, (f1 * c as f64 + f_star) / (c + 1) as f64, c + 1)
            }
            _ => (onset, f_star, 1),
        };
        if count < rule.confirm {
            self.candidate = Some((t1, (f1, count)));
            return None;
        }
        self.candidate = None;
        self.last_read = now;
        Some((t1, f1))
    }
}

/// One step of the model (classical RK4) with u held.
pub(crate) fn model_step(id: &Identifier, x: &Vec8, u: &Vector2<f64>, h: f64) -> Vec8 {
    let k1 = id.flow(x, u);
    let k2 = id.flow(&(x + k1 * (h / 2.0)), u);
    let k3 = id.flow(&(x + k2 * (h / 2.0)), u);
    let k4 = id.flow(&(x + k3 * h), u);
    x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

flexible_joint_common::codec_struct! {
    /// The read's state: the samples since the anchor, the model's state and ∂ÿ/∂f at each, the
    /// model's flow at the last state with its u (the next step's first stage), the factor the
    /// model was made for and the model at f and 1.1 f; the drift's sums over the first
    /// `summed` samples (the test adds the samples since).
    #[derive(Clone, Debug, PartialEq)]
    pub struct EdgeRead {
        len: u32,
        samples: [Sample; WINDOW_CAPACITY],
        state: [Vec8; WINDOW_CAPACITY],
        sens: [[f64; 2]; WINDOW_CAPACITY],
        k1: Vec8,
        /// Since the last kept sample: the torque's integral, the time, and the last instant
        /// with the torque held from it (the samples a read's period passes over); the grid of
        /// the read's period (its origin and the index of the next instant to keep).
        skipped_u: [f64; 2],
        skipped_t: f64,
        last: (f64, [f64; 2]),
        grid: (f64, u64),
        summed: u32,
        powers: [f64; 7],
        moments: [Vector4<f64>; 2],
        squares: f64,
        model_factor: Option<f64>,
        model: Identifier,
        model_up: Identifier,
        verdict: Verdict,
    }
}

impl EdgeRead {
    pub fn new(id: &Identifier) -> Self {
        EdgeRead {
            len: 0,
            samples: [Sample::default(); WINDOW_CAPACITY],
            state: [Vec8::zeros(); WINDOW_CAPACITY],
            sens: [[0.0; 2]; WINDOW_CAPACITY],
            k1: Vec8::zeros(),
            skipped_u: [0.0; 2],
            skipped_t: 0.0,
            last: (0.0, [0.0; 2]),
            grid: (0.0, 1),
            summed: 0,
            powers: [0.0; 7],
            moments: [Vector4::zeros(); 2],
            squares: 0.0,
            model_factor: None,
            model: id.clone(),
            model_up: id.clone(),
            verdict: Verdict::default(),
        }
    }

    /// Back to the start.
    pub fn reset(&mut self, id: &Identifier) {
        self.clear();
        self.model.clone_from(id);
        self.model_up.clone_from(id);
        self.verdict = Verdict::default();
    }

    /// Forgets the window (after a read); the level and hold-off stay.
    pub fn clear(&mut self) {
        self.len = 0;
        self.summed = 0;
        self.model_factor = None;
    }

    /// ∂ÿ/∂f at x (the models at f and 1.1 f differ only in ĝ2, so the logistic inputs are
    /// shared); the model's flow there is kept as the next step's first stage.
    fn sensitivity(&mut self, x: &Vec8, u: [f64; 2], f: f64) -> [f64; 2] {
        let u = Vector2::new(u[0], u[1]);
        let z = self.model.logistic_inputs(x);
        let a = self.model.flow_at(x, z, &u);
        let b = self.model_up.link_acceleration_at(x, &z);
        self.k1 = a;
        let df = 0.1 * f;
        [(b[0] - a[2]) / df, (b[1] - a[3]) / df]
    }

    /// The model's state at sample j from that at j − 1 (`k1` the flow there): Heun's steps
    /// (trapezoidal, two flows a step, the first kept from the sensitivity). What it gets wrong
    /// against RK4 is smooth over a window, so the drift takes it up: the tuning draws keep the
    /// same count within twice the bars with either (docs/paper-notes.md, D28).
    fn step(&self, x: &Vec8, j: usize, period: f64) -> Vec8 {
        let (a, b) = (&self.samples[j - 1], &self.samples[j]);
        let u = Vector2::new(a.u[0], a.u[1]);
        let h = b.t - a.t;
        let n = (h / SUBSTEP.max(period) * (1.0 - 1e-12)).ceil().max(1.0);
        let h = h / n;
        let mut x = *x;
        for i in 0..n as usize {
            let k1 = if i == 0 {
                self.k1
            } else {
                self.model.flow(&x, &u)
            };
            let k2 = self.model.flow(&(x + k1 * h), &u);
            x += (k1 + k2) * (h / 2.0);
        }
        x
    }

    /// The model run again from the first kept sample's x̂.
    fn rerun(&mut self, f: f64, period: f64) {
        self.summed = 0;
        let mut x = self.samples[0].x_hat;
        for j in 0..self.len as usize {
            if j > 0 {
                x = self.step(&x, j, period);
            }
            self.state[j] = x;
            self.sens[j] = self.sensitivity(&x, self.samples[j].u, f);
        }
    }

    /// Takes the sample `s`, the model being `model(f)` (ĝ2's factor f): Some((time of the
    /// edge, factor read)). `model` fills the identifier with the factor it is given.
    pub fn push(
        &mut self,
        s: Sample,
        f: f64,
        rule: &Rule,
        model: impl Fn(&mut Identifier, f64),
    ) -> Option<(f64, f64)> {
        if !self.keep(&s, rule.period) {
            return None;
        }
        let stale = self.model_factor != Some(f);
        if self.len as usize == WINDOW_CAPACITY {
            // Full (samples closer than W_MIN / WINDOW_CAPACITY): the oldest go first.
            self.drop_before(s.t - W_MIN);
            if self.len as usize == WINDOW_CAPACITY {
                self.drop_first(WINDOW_CAPACITY - MIN_SAMPLES);
            }
        }
        let m = self.len as usize;
        self.samples[m] = s;
        self.len += 1;
        let anchor_old = s.t - self.samples[0].t > W_MAX;
        if stale || anchor_old {
            model(&mut self.model, f);
            model(&mut self.model_up, 1.1 * f);
            self.model_factor = Some(f);
            self.drop_before(s.t - W_MIN);
            self.rerun(f, rule.period);
        } else {
            let x = self.step(&self.state[m - 1], m, rule.period);
            self.state[m] = x;
            self.sens[m] = self.sensitivity(&x, s.u, f);
        }
        self.test(f, rule)
    }

    /// Whether the sample `s` is kept: the first of a window, then the first at or after each
    /// instant of the period's grid from it (one per period at steps that divide it; at
    /// longer or mixed steps one per step that reaches a grid instant). The torque over the
    /// samples passed over is held from the last kept sample at its mean over the interval
    /// (its integral divided by the time), and the flow kept there gains ĝ4 times the change
    /// (the flow is affine in u, ĝ4 constant).
    fn keep(&mut self, s: &Sample, period: f64) -> bool {
        let m = self.len as usize;
        if period <= 0.0 || m == 0 {
            (self.skipped_u, self.skipped_t, self.last) = ([0.0; 2], 0.0, (s.t, s.u));
            self.grid = (s.t, 1);
            return true;
        }
        let dt = s.t - self.last.0;
        for o in 0..2 {
            self.skipped_u[o] += self.last.1[o] * dt;
        }
        self.skipped_t += dt;
        self.last = (s.t, s.u);
        let (origin, next) = self.grid;
        let slack = 1e-6 * period;
        if s.t < origin + next as f64 * period - slack {
            return false;
        }
        // The next grid instant after s.t.
        self.grid.1 = ((s.t - origin + slack) / period).floor() as u64 + 1;
        let held = self.samples[m - 1].u;
        let mean = self.skipped_u.map(|v| v / self.skipped_t);
        self.samples[m - 1].u = mean;
        let g4 = self.model.input_gain();
        let du = Vector2::new(mean[0] - held[0], mean[1] - held[1]);
        let dk = g4 * du;
        self.k1[6] += dk[0];
        self.k1[7] += dk[1];
        (self.skipped_u, self.skipped_t) = ([0.0; 2], 0.0);
        true
    }

    /// Drops the samples before `keep_from`, keeping at least `MIN_SAMPLES`.
    fn drop_before(&mut self, keep_from: f64) {
        let len = self.len as usize;
        let drop = self.samples[..len]
            .iter()
            .position(|x| x.t >= keep_from - 1e-12)
            .unwrap_or(0)
            .min(len.saturating_sub(MIN_SAMPLES));
        self.drop_first(drop);
    }

    /// Drops the first `drop` samples.
    fn drop_first(&mut self, drop: usize) {
        let len = self.len as usize;
        let drop = drop.min(len);
        self.samples.copy_within(drop..len, 0);
        self.state.copy_within(drop..len, 0);
        self.sens.copy_within(drop..len, 0);
        self.len = (len - drop) as u32;
        if drop > 0 {
            self.summed = 0;
        }
    }

    fn test(&mut self, f: f64, rule: &Rule) -> Option<(f64, f64)> {
        let m = self.len as usize;
        let now = self.samples[m - 1].t;
        if m < MIN_SAMPLES || !self.verdict.ready(rule, now) {
            return None;
        }
        let t_a = self.samples[0].t;
        let q = |j: usize| {
            let tau = (self.samples[j].t - t_a) / DRIFT_SCALE;
            Vector4::new(1.0, tau, tau * tau, tau * tau * tau)
        };
        let r = |j: usize, o: usize| self.samples[j].y[o] - self.state[j][o];
        // The drift's normal equations (the same matrix for both joints: Σ qqᵀ from the power
        // sums of τ up to τ⁶); the sums run on from the samples summed at the last test (the
        // same additions in the same order as a sum over the window).
        if self.summed == 0 {
            self.powers = [0.0; 7];
            self.moments = [Vector4::zeros(); 2];
            self.squares = 0.0;
        }
        let (mut powers, mut v, mut rr) = (self.powers, self.moments, self.squares);
        for j in self.summed as usize..m {
            let qj = q(j);
            for (k, p) in powers.iter_mut().enumerate() {
                *p += if k < 4 { qj[k] } else { qj[3] * qj[k - 3] };
            }
            for o in 0..2 {
                let rj = r(j, o);
                v[o] += qj * rj;
                rr += rj * rj;
            }
        }
        (self.powers, self.moments, self.squares, self.summed) = (powers, v, rr, m as u32);
        let a = Matrix4::from_fn(|i, k| powers[i + k]);
        let inv = a.try_inverse()?;
        let av = [inv * v[0], inv * v[1]];
        let sse_drift = (rr - v[0].dot(&av[0]) - v[1].dot(&av[1])).max(0.0);
        let level = sse_drift / (2 * m - 8) as f64;
        if !level.is_finite() {
            return None;
        }
        if self.verdict.warming(rule, now, level) {
            return None;
        }
        // Each onset k0's change enters as d_j = ½ (t_j − t_k0)² g_o for j ≥ k0 (g = ∂ÿ/∂f at
        // k0): its sums against q_j, r_j and itself come from suffix sums of powers of τ_j,
        // (τ_j − s)² and (τ_j − s)⁴ expanded, so every onset costs O(1).
        let half = 0.5 * DRIFT_SCALE * DRIFT_SCALE;
        let (mut sq, mut sr, mut st) = ([Vector4::<f64>::zeros(); 3], [[0.0; 3]; 2], [0.0; 5]);
        let mut best: Option<(f64, usize, f64)> = None;
        for k0 in (1..m).rev() {
            let tau = (self.samples[k0].t - t_a) / DRIFT_SCALE;
            let qj = q(k0);
            let mut power = 1.0;
            for p in 0..5 {
                if p < 3 {
                    sq[p] += qj * power;
                    for o in 0..2 {
                        sr[o][p] += r(k0, o) * power;
                    }
                }
                st[p] += power;
                power *= tau;
            }
            if k0 >= m - 2 {
                continue;
            }
            let s1 = tau;
            let s2 = s1 * s1;
            let g = self.sens[k0];
            let quad_q = sq[2] - sq[1] * (2.0 * s1) + sq[0] * s2;
            let quartic = st[4] - 4.0 * s1 * st[3] + 6.0 * s2 * st[2] - 4.0 * s2 * s1 * st[1]
                + s2 * s2 * st[0];
            // The onset's column of joint o is quad_q g_o (g_o = ½ Δ² ∂ÿo/∂f): its products
            // with the drift's solution and inverse factor into one of quad_q.
            let go = [half * g[0], half * g[1]];
            let mut vf = 0.0;
            for o in 0..2 {
                vf += go[o] * (sr[o][2] - 2.0 * s1 * sr[o][1] + s2 * sr[o][0]);
            }
            let gg = go[0] * go[0] + go[1] * go[1];
            let num = vf - quad_q.dot(&(av[0] * go[0] + av[1] * go[1]));
            let den = gg * (quartic - quad_q.dot(&(inv * quad_q)));
            if den > 0.0 {
                let gain = num * num / den;
                if best.is_none_or(|b| gain >= b.0) {
                    best = Some((gain, k0, f + num / den));
                }
            }
        }
        let (gain, k0, f_star) = best?;
        let step = now - self.samples[m - 2].t;
        let onset = self.samples[k0].t;
        self.verdict
            .judge(rule, now, t_a, step, level, gain, onset, f, f_star)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampled::{set_g2_factor, ControllerParams};
    use flexible_joint_common::math;
    use flexible_joint_common::rng::SplitMix64;

    /// The read's model: `fit` with ĝ2's factor f.
    fn model_of(fit: &Identifier) -> impl Fn(&mut Identifier, f64) + Copy + '_ {
        move |id, f| {
            id.clone_from(fit);
            set_g2_factor(id, fit, f);
        }
    }

    /// A plant that is the identifier's own model with ĝ2's factor 1 until `edge`, `after`
    /// from it, its angles measured with 1 µrad of noise, read at 1 ms samples; the observer is
    /// perfect (x̂ = x). Returns the reads.
    fn reads(edge: f64, after: f64) -> Vec<(f64, f64, f64)> {
        let fit = ControllerParams::default_configuration().hodnn.identifier;
        let mut plant = fit.clone();
        let mut read = EdgeRead::new(&fit);
        let mut noise = SplitMix64::new(3);
        let mut x = Vec8::zeros();
        let mut out = vec![];
        let h = 1e-3;
        for k in 0..4000 {
            let t = k as f64 * h;
            let u = [2.0 * math::sin(3.0 * t), 0.5 * math::cos(5.0 * t)];
            let n = [noise.uniform() - 0.5, noise.uniform() - 0.5].map(|v| 2e-6 * v);
            let s = Sample {
                t,
                y: [x[0] + n[0], x[1] + n[1]],
                x_hat: x,
                u,
            };
            if let Some((onset, f)) =
                read.push(s, 1.0, &Rule::new(300.0, 2.0, READ_PERIOD), model_of(&fit))
            {
                out.push((t, onset, f));
            }
            set_g2_factor(&mut plant, &fit, if t >= edge { after } else { 1.0 });
            x = model_step(&plant, &x, &Vector2::new(u[0], u[1]), h);
        }
        out
    }

    #[test]
    fn an_edge_is_read_at_its_time_and_size_and_nothing_else_is() {
        // A payload of twice the fit's inertia picked up at 3.0 s: ĝ2's factor halves.
        let r = reads(3.0, 0.5);
        assert_eq!(r.len(), 1, "one read: {r:?}");
        let (t, onset, f) = r[0];
        assert!(t > 3.0 && t < 3.03, "read within 30 ms: {t}");
        assert!((onset - 3.0).abs() <= 0.0015, "onset {onset}");
        assert!((f / 0.5 - 1.0).abs() < 0.25, "factor {f}");
        // The same run without the edge reads nothing, nor does it read a change below
        // MIN_CHANGE; a release (the factor up 1.5×) is read as well.
        assert_eq!(reads(10.0, 0.5), vec![]);
        assert_eq!(reads(3.0, 0.9), vec![]);
        let r = reads(3.0, 1.5);
        assert!(r.len() == 1 && (r[0].2 / 1.5 - 1.0).abs() < 0.25, "{r:?}");
    }

    #[test]
    fn the_running_sums_and_the_first_stage_are_those_of_a_fresh_computation() {
        // Pushes samples of a moving arm; at each, the window's drift sums run on from the last
        // test and the next step's first stage is kept: both must equal, bit for bit, a sum
        // over the whole window and the model's flow at the last state.
        let fit = ControllerParams::default_configuration().hodnn.identifier;
        let mut read = EdgeRead::new(&fit);
        let model = model_of(&fit);
        let mut x = Vec8::zeros();
        let mut checked = 0;
        for k in 0..200 {
            let t = 2.0 + k as f64 * 7e-4;
            let u = [math::sin(40.0 * t), math::cos(30.0 * t)];
            let s = Sample {
                t,
                y: [x[0] + 1e-6 * k as f64, x[1]],
                x_hat: x,
                u,
            };
            // Every sample kept (period 0): the kept stage is the flow at the sample's u.
            read.push(s, 1.0, &Rule::new(600.0, 0.0, 0.0), model);
            x = model_step(&fit, &x, &Vector2::new(u[0], u[1]), 7e-4);
            let m = read.len as usize;
            let last = read.state[m - 1];
            let flow = read.model.flow(&last, &Vector2::new(s.u[0], s.u[1]));
            assert_eq!(read.k1.as_slice(), flow.as_slice(), "first stage at {k}");
            if read.summed as usize == m {
                let mut fresh = read.clone();
                fresh.summed = 0;
                let _ = fresh.test(1.0, &Rule::new(600.0, 0.0, 0.0));
                assert_eq!(
                    (fresh.powers, fresh.moments, fresh.squares.to_bits()),
                    (read.powers, read.moments, read.squares.to_bits()),
                    "sums at {k}"
                );
                checked += 1;
            }
        }
        assert!(checked > 150, "{checked} windows checked");
    }

    #[test]
    fn a_period_keeps_a_sample_per_period_with_the_mean_torque_and_its_flow() {
        // Samples every 0.7 ms with a torque that changes at each: the read keeps the first at
        // or after each instant of READ_PERIOD's grid (no re-anchor within the 41 ms, its
        // origin the first sample's time); a kept sample's torque is
        // the mean of the torques held over the interval to the next kept one, and the first
        // stage kept at the last state is the model's flow there with its torque.
        let fit = ControllerParams::default_configuration().hodnn.identifier;
        let mut read = EdgeRead::new(&fit);
        let model = model_of(&fit);
        let rule = Rule::new(300.0, 0.0, READ_PERIOD);
        let mut x = Vec8::zeros();
        let mut held = vec![];
        let step = 7e-4;
        for k in 0..40 {
            let t = 2.0 + k as f64 * step;
            let u = [math::sin(40.0 * t), math::cos(30.0 * t)];
            held.push((t, u));
            let s = Sample {
                t,
                y: [x[0], x[1]],
                x_hat: x,
                u,
            };
            read.push(s, 1.0, &rule, model);
            x = model_step(&fit, &x, &Vector2::new(u[0], u[1]), step);
            let m = read.len as usize;
            let kept = &read.samples[..m];
            for w in kept.windows(2) {
                // w[1] is the first sample at or after an instant of the grid from the first
                // kept sample, none passed between.
                let cell = |t: f64| ((t - 2.0) / READ_PERIOD + 1e-6).floor();
                let gap = w[1].t - w[0].t;
                assert_eq!(
                    cell(w[1].t),
                    cell(w[1].t - step) + 1.0,
                    "kept at {}",
                    w[1].t
                );
                assert_eq!(
                    cell(w[1].t),
                    cell(w[0].t) + 1.0,
                    "one per period at {}",
                    w[1].t
                );
                let over: Vec<_> = held
                    .iter()
                    .filter(|h| h.0 >= w[0].t && h.0 < w[1].t - 1e-12)
                    .collect();
                for o in 0..2 {
                    let mean = over.iter().map(|h| h.1[o] * step).sum::<f64>() / gap;
                    assert!(
                        (w[0].u[o] - mean).abs() < 1e-12,
                        "mean torque at {}",
                        w[0].t
                    );
                }
            }
            let last = read.state[m - 1];
            let u_last = read.samples[m - 1].u;
            let flow = read.model.flow(&last, &Vector2::new(u_last[0], u_last[1]));
            assert!(
                (read.k1 - flow).amax() < 1e-12 * flow.amax().max(1.0),
                "first stage at {k}"
            );
        }
        assert!(read.len > 10, "{} kept", read.len);
        // A period no longer than the samples' keeps every one (12 of them: 22 ms, no re-anchor).
        let mut every = EdgeRead::new(&fit);
        for k in 0..12 {
            let s = Sample {
                t: 2.0 + k as f64 * 2e-3,
                u: [1.0, 0.0],
                ..Sample::default()
            };
            every.push(s, 1.0, &rule, model);
            assert_eq!(every.len as usize, k + 1);
        }
    }

    #[test]
    fn samples_closer_than_the_window_holds_and_non_finite_ones_read_nothing() {
        let fit = ControllerParams::default_configuration().hodnn.identifier;
        let mut read = EdgeRead::new(&fit);
        let model = model_of(&fit);
        for k in 0..3 * WINDOW_CAPACITY {
            let s = Sample {
                t: 2.0 + k as f64 * 1e-6,
                u: [1.0, 0.0],
                ..Sample::default()
            };
            assert_eq!(
                read.push(s, 1.0, &Rule::new(300.0, 0.0, READ_PERIOD), model),
                None
            );
            assert!(read.len as usize <= WINDOW_CAPACITY);
        }
        let s = Sample {
            t: 3.0,
            y: [f64::NAN, 0.0],
            ..Sample::default()
        };
        assert_eq!(
            read.push(s, 1.0, &Rule::new(300.0, 0.0, READ_PERIOD), model),
            None
        );
        assert!(read.verdict.level.is_finite());
    }
}
