//! A prototype (WREAD=BASE): the payload read from the link angles over a window. At each
//! sample the identifier's model runs open loop from the controller's x̂ at the window's start
//! with the torques it put out. The residual y − ŷ of each joint is fitted by a cubic in time
//! (the model's drift over the window) and, for an onset k0, by the change of ĝ2's factor f
//! from k0 on (least squares about the present f: two runs of the model per onset). A read is
//! an onset whose f removes `k` times the running residual level, that changes f by more than
//! `min_change`, and that `confirm` tests agree on (onset within 1.5 samples, f within `agree`;
//! a test between that reads nothing does not break the count while the onset is in the window).

use flexible_joint_controller::identifier::Identifier;
use nalgebra::{SMatrix, SVector, Vector2, Vector4};

pub use flexible_joint_controller::edge_read::{Rule, Sample, Verdict};

/// The product's rule of a read (docs/paper-notes.md D28) with the knobs' overrides, the
/// threshold `k` unless WREAD_K says otherwise.
pub fn rule_from_knobs(number: impl Fn(&str, f64) -> f64, k: f64) -> Rule {
    // The prototype keeps every sample (its own windows and substeps).
    let mut r = Rule::new(number("WREAD_K", k), number("WREAD_T0", 2.0), 0.0);
    r.sigma = number("WREAD_SIG", r.sigma);
    r.min_change = number("WREAD_MIN", r.min_change);
    r.holdoff = number("WREAD_HOLD", r.holdoff);
    r.warmup = number("WREAD_WARMUP", r.warmup as f64) as u64;
    r.confirm = number("WREAD_CONFIRM", r.confirm as f64) as u32;
    r.agree = number("WREAD_AGREE", r.agree);
    r
}

pub struct WindowRead {
    /// The window (s; at least 8 samples are kept).
    pub window: f64,
    substep: f64,
    /// At most one test per `every` seconds.
    every: f64,
    last_test: f64,
    rule: Rule,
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
            rule: rule_from_knobs(&number, 300.0),
            verdict: Verdict::default(),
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
        if m < 6 || !self.verdict.ready(&self.rule, now) || now - self.last_test < self.every - 1e-9
        {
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
        if self.verdict.warming(&self.rule, now, level) {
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
        let floor = self.verdict.floor(&self.rule);
        // A first look with the onset mid-window: most tests end there.
        let mid = fit(m / 2);
        if mid.is_none_or(|(sse, _)| (sse_drift - sse) / floor < 0.1 * self.rule.threshold) {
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
            &self.rule,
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
