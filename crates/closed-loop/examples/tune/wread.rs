//! A prototype (WREAD=BASE): the payload read from the link angles over a window. At each
//! sample the identifier's model runs open loop from the controller's x̂ at the window's start
//! with the torques it put out. The residual y − ŷ of each joint is fitted by a cubic in time
//! (the model's drift over the window) and, for an onset k0, by the change of ĝ2's factor f
//! from k0 on (least squares about the present f: two runs of the model per onset). A read is
//! an onset whose f removes `k` times the running residual level, that changes f by more than
//! `min_change`, and that `confirm` tests agree on (onset within 1.5 samples, f within `agree`;
//! a test between that reads nothing does not break the count while the onset is in the window).

use flexible_joint_controller::hodnn::Vec8;
use flexible_joint_controller::identifier::Identifier;
use nalgebra::{SMatrix, SVector, Vector2, Vector4};

/// What the window needs of each sample: its time, y, x̂ predicted to it (before its
/// correction) and the u held from it on.
#[derive(Clone, Copy)]
pub struct Sample {
    pub t: f64,
    pub y: [f64; 2],
    pub x_hat: Vec8,
    pub u: [f64; 2],
}

/// The tests both reads share: the running level of the residual without an edge, the
/// threshold and change a read needs, and its confirmation by `confirm` tests that agree on the
/// onset (within 1.5 samples) and the factor (within `agree`); a test between that reads nothing
/// does not break the count while the onset is in the window.
pub struct Verdict {
    /// The floor of the residual level (rad).
    sigma: f64,
    /// How many times the running level an onset's change must remove.
    pub k: f64,
    /// The least relative change of f read.
    min_change: f64,
    /// No test within `holdoff` s after a read, none before `t0` s or `warmup` quiet tests.
    holdoff: f64,
    t0: f64,
    warmup: u64,
    confirm: u32,
    agree: f64,
    debug: bool,
    last_read: f64,
    level: f64,
    quiet_tests: u64,
    /// The onset, f and count of the tests that read it.
    candidate: Option<(f64, f64, u32)>,
}

impl Verdict {
    pub fn from_knobs(number: impl Fn(&str, f64) -> f64, k: f64) -> Self {
        Verdict {
            sigma: number("WREAD_SIG", 1e-7),
            k: number("WREAD_K", k),
            min_change: number("WREAD_MIN", 0.2),
            holdoff: number("WREAD_HOLD", 0.1),
            t0: number("WREAD_T0", 2.0),
            warmup: number("WREAD_WARMUP", 200.0) as u64,
            confirm: number("WREAD_CONFIRM", 3.0) as u32,
            agree: number("WREAD_AGREE", 0.35),
            debug: number("WREAD_DEBUG", 0.0) > 0.0,
            last_read: f64::NEG_INFINITY,
            level: 0.0,
            quiet_tests: 0,
            candidate: None,
        }
    }

    /// Whether a test at `now` may read (the hold-off after the last read is over).
    pub fn ready(&self, now: f64) -> bool {
        now - self.last_read >= self.holdoff
    }

    /// Still learning the level at `now`: it takes `level` and says so.
    pub fn warming(&mut self, now: f64, level: f64) -> bool {
        let warming = self.quiet_tests < self.warmup || now < self.t0;
        if warming {
            self.quiet(level, f64::NEG_INFINITY);
        }
        warming
    }

    /// The level a change is measured against.
    pub fn floor(&self) -> f64 {
        self.level.max(self.sigma * self.sigma)
    }

    /// A test that reads nothing: `level` joins the running level; a candidate whose onset left
    /// the window (it starts at `start`) is dropped.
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

    /// The test at `now` over a window from `start` (its residual level `level`, its last step
    /// `step`): the best onset removes `gain` of the residual and changes the factor from `f` to
    /// `f_star`. Some((onset, factor)) when that is a confirmed read.
    #[allow(clippy::too_many_arguments)]
    pub fn judge(
        &mut self,
        now: f64,
        start: f64,
        step: f64,
        level: f64,
        gain: f64,
        onset: f64,
        f: f64,
        f_star: f64,
    ) -> Option<(f64, f64)> {
        let stat = gain / self.floor();
        if self.debug {
            eprintln!(
                "TEST {now:.4} level {level:.3e} run {:.3e} stat {stat:.1} onset {onset:.4} f {f:.3} f* {f_star:.3}",
                self.level
            );
        }
        if stat < self.k || (f_star / f - 1.0).abs() < self.min_change {
            self.quiet(level, start);
            return None;
        }
        let agrees = |t1: f64, f1: f64| {
            (onset - t1).abs() <= 1.5 * step && (f_star / f1 - 1.0).abs() < self.agree
        };
        let (t1, f1, count) = match self.candidate {
            Some((t1, f1, c)) if agrees(t1, f1) => {
                (t1, (f1 * c as f64 + f_star) / (c + 1) as f64, c + 1)
            }
            _ => (onset, f_star, 1),
        };
        if count < self.confirm {
            self.candidate = Some((t1, f1, count));
            return None;
        }
        self.candidate = None;
        self.last_read = now;
        Some((t1, f1))
    }
}

pub struct WindowRead {
    /// The window (s; at least 8 samples are kept).
    pub window: f64,
    substep: f64,
    /// At most one test per `every` seconds.
    every: f64,
    last_test: f64,
    verdict: Verdict,
}

type Normal = (SMatrix<f64, 9, 9>, SVector<f64, 9>, f64);

impl WindowRead {
    pub fn from_knobs(number: impl Fn(&str, f64) -> f64) -> Self {
        WindowRead {
            window: number("WREAD_W", 0.02),
            substep: number("WREAD_SUB", 1e-3),
            every: number("WREAD_EVERY", 0.0),
            last_test: f64::NEG_INFINITY,
            verdict: Verdict::from_knobs(&number, 300.0),
        }
    }

    /// The model's positions at the samples of `s` from x̂ at the first, `before` until sample
    /// k0 and `after` from it.
    fn predict(
        &self,
        s: &[Sample],
        k0: usize,
        before: &Identifier,
        after: &Identifier,
    ) -> Vec<[f64; 2]> {
        let mut x = s[0].x_hat;
        let mut out = vec![[x[0], x[1]]];
        for j in 0..s.len() - 1 {
            let id = if j >= k0 { after } else { before };
            let u = Vector2::new(s[j].u[0], s[j].u[1]);
            let h = s[j + 1].t - s[j].t;
            let n = (h / self.substep * (1.0 - 1e-12)).ceil().max(1.0);
            for _ in 0..n as usize {
                x = super::mpc::rk4(id, &x, &u, h / n);
            }
            out.push([x[0], x[1]]);
        }
        out
    }

    /// The window `s` (oldest first, the present sample last) with the model's factor `f`:
    /// Some((time of the edge, the factor read)).
    pub fn test(
        &mut self,
        s: &[Sample],
        f: f64,
        model: impl Fn(f64) -> Identifier,
    ) -> Option<(f64, f64)> {
        let m = s.len();
        let now = s.last()?.t;
        if m < 6 || !self.verdict.ready(now) || now - self.last_test < self.every - 1e-9 {
            return None;
        }
        self.last_test = now;
        let (id0, df) = (model(f), 0.1 * f);
        let id1 = model(f + df);
        let p0 = self.predict(s, 0, &id0, &id0);
        // The drift of a joint: a cubic in τ = (t − t0)/20 ms.
        let basis = |j: usize| {
            let tau = (s[j].t - s[0].t) / 0.02;
            Vector4::new(1.0, tau, tau * tau, tau * tau * tau)
        };
        let residual = |j: usize, o: usize| s[j].y[o] - p0[j][o];
        // No edge: the drift alone, per joint.
        let mut sse_drift = 0.0;
        for o in 0..2 {
            let (mut a, mut v, mut rr) = (nalgebra::Matrix4::zeros(), Vector4::zeros(), 0.0);
            for j in 0..m {
                let (q, r) = (basis(j), residual(j, o));
                a += q * q.transpose();
                v += q * r;
                rr += r * r;
            }
            sse_drift += rr - a.lu().solve(&v)?.dot(&v);
        }
        let level = sse_drift.max(0.0) / (2 * m - 8) as f64;
        if self.verdict.warming(now, level) {
            return None;
        }
        // An edge at sample k0: the drift of each joint and the change of f from k0 on.
        let fit = |k0: usize| -> Option<(f64, f64)> {
            let p1 = self.predict(s, k0, &id0, &id1);
            let mut ne: Normal = (SMatrix::zeros(), SVector::zeros(), 0.0);
            for (j, (p0j, p1j)) in p0.iter().zip(&p1).enumerate() {
                let q = basis(j);
                for o in 0..2 {
                    let mut row = SVector::<f64, 9>::zeros();
                    row.fixed_rows_mut::<4>(4 * o).copy_from(&q);
                    row[8] = (p1j[o] - p0j[o]) / df;
                    let r = residual(j, o);
                    ne.0 += row * row.transpose();
                    ne.1 += row * r;
                    ne.2 += r * r;
                }
            }
            let theta = ne.0.lu().solve(&ne.1)?;
            Some((ne.2 - theta.dot(&ne.1), f + theta[8]))
        };
        let floor = self.verdict.floor();
        // A first look with the onset mid-window: most tests end there.
        let mid = fit(m / 2);
        if mid.is_none_or(|(sse, _)| (sse_drift - sse) / floor < 0.1 * self.verdict.k) {
            self.verdict.quiet(level, s[0].t);
            return None;
        }
        let mut best: Option<(f64, usize, f64)> = None;
        for k0 in 1..m - 2 {
            if let Some((sse, f1)) = fit(k0) {
                if best.is_none_or(|b| sse < b.0) {
                    best = Some((sse, k0, f1));
                }
            }
        }
        let (sse, k0, f_star) = best?;
        let step = now - s[m - 2].t;
        self.verdict.judge(
            now,
            s[0].t,
            step,
            level,
            sse_drift - sse,
            s[k0].t,
            f,
            f_star,
        )
    }
}
