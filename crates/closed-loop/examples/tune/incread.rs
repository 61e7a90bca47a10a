//! A cheaper form of `wread::WindowRead` (WREAD_INC=1): the model's open-loop run is kept from
//! an anchor and extended by one step per sample instead of run again over the window at every
//! sample, and a change of ĝ2's factor from an onset is taken as a step of the link acceleration
//! by ∂ÿ/∂f at the onset (½ (t − t_k0)² ∂ÿ/∂f), so every onset costs sums over the window and no
//! run of the model. The drift (a cubic per joint) is removed by its normal equations, the
//! onset's change by the Schur complement. The same tests as `WindowRead` (level, change,
//! confirmation).

use super::wread::{rule_from_knobs, Rule, Sample, Verdict};
use flexible_joint_controller::hodnn::Vec8;
use flexible_joint_controller::identifier::Identifier;
use nalgebra::{Matrix4, Vector2, Vector4};

pub struct IncRead {
    /// The window kept after a re-anchor and the longest before one (s).
    w_min: f64,
    w_max: f64,
    substep: f64,
    /// The samples since the anchor, the model's state at each, and ∂ÿ/∂f there.
    samples: Vec<Sample>,
    state: Vec<Vec8>,
    sens: Vec<[f64; 2]>,
    /// The f the models were made for, the models at f and 1.1 f.
    ids: Option<(f64, Identifier, Identifier)>,
    rule: Rule,
    verdict: Verdict,
}

impl IncRead {
    pub fn from_knobs(number: impl Fn(&str, f64) -> f64) -> Self {
        IncRead {
            w_min: number("WINC_WMIN", 0.012),
            w_max: number("WINC_WMAX", 0.03),
            substep: number("WREAD_SUB", 1e-3),
            samples: vec![],
            state: vec![],
            sens: vec![],
            ids: None,
            rule: rule_from_knobs(&number, 300.0),
            verdict: Verdict::default(),
        }
    }

    pub fn clear(&mut self) {
        self.samples.clear();
        self.state.clear();
        self.sens.clear();
        self.ids = None;
    }

    fn sensitivity(ids: &(f64, Identifier, Identifier), x: &Vec8, u: [f64; 2]) -> [f64; 2] {
        let u = Vector2::new(u[0], u[1]);
        let (a, b) = (ids.1.flow(x, &u), ids.2.flow(x, &u));
        let df = 0.1 * ids.0;
        [(b[2] - a[2]) / df, (b[3] - a[3]) / df]
    }

    /// The model run again from the first kept sample's x̂ over the samples kept.
    fn rerun(&mut self) {
        let ids = self.ids.as_ref().unwrap();
        self.state.clear();
        self.sens.clear();
        let mut x = self.samples[0].x_hat;
        for j in 0..self.samples.len() {
            if j > 0 {
                x = self.step(&ids.1, &x, j);
            }
            self.state.push(x);
            self.sens
                .push(Self::sensitivity(ids, &x, self.samples[j].u));
        }
    }

    /// The model's state at sample j from that at j − 1.
    fn step(&self, id: &Identifier, x: &Vec8, j: usize) -> Vec8 {
        let (a, b) = (&self.samples[j - 1], &self.samples[j]);
        let u = Vector2::new(a.u[0], a.u[1]);
        let h = b.t - a.t;
        let n = (h / self.substep * (1.0 - 1e-12)).ceil().max(1.0);
        let mut x = *x;
        for _ in 0..n as usize {
            x = super::mpc::rk4(id, &x, &u, h / n);
        }
        x
    }

    /// Takes the sample `s` (the model's factor `f`): Some((time of the edge, factor read)).
    pub fn push(
        &mut self,
        s: Sample,
        f: f64,
        model: impl Fn(f64) -> Identifier,
    ) -> Option<(f64, f64)> {
        let stale = self.ids.as_ref().is_none_or(|i| i.0 != f);
        self.samples.push(s);
        let anchor_old = s.t - self.samples[0].t > self.w_max;
        if stale || anchor_old {
            self.ids = Some((f, model(f), model(1.1 * f)));
            let keep_from = s.t - self.w_min;
            let drop = self
                .samples
                .iter()
                .position(|x| x.t >= keep_from - 1e-12)
                .unwrap_or(0);
            let drop = drop.min(self.samples.len().saturating_sub(8));
            self.samples.drain(..drop);
            self.rerun();
        } else {
            let j = self.samples.len() - 1;
            let ids = self.ids.as_ref().unwrap();
            let x = self.step(&ids.1, &self.state[j - 1], j);
            let g = Self::sensitivity(ids, &x, s.u);
            self.state.push(x);
            self.sens.push(g);
        }
        let m = self.samples.len();
        let now = s.t;
        if m < 8 || !self.verdict.ready(&self.rule, now) {
            return None;
        }
        let t_a = self.samples[0].t;
        let q = |j: usize| {
            let tau = (self.samples[j].t - t_a) / 0.02;
            Vector4::new(1.0, tau, tau * tau, tau * tau * tau)
        };
        let r = |j: usize, o: usize| self.samples[j].y[o] - self.state[j][o];
        // The drift's normal equations per joint.
        let mut a = [Matrix4::<f64>::zeros(); 2];
        let mut v = [Vector4::<f64>::zeros(); 2];
        let mut rr = 0.0;
        for j in 0..m {
            let qj = q(j);
            for o in 0..2 {
                a[o] += qj * qj.transpose();
                v[o] += qj * r(j, o);
                rr += r(j, o) * r(j, o);
            }
        }
        let inv = [a[0].try_inverse()?, a[1].try_inverse()?];
        let av = [inv[0] * v[0], inv[1] * v[1]];
        let sse_drift = (rr - v[0].dot(&av[0]) - v[1].dot(&av[1])).max(0.0);
        let level = sse_drift / (2 * m - 8) as f64;
        if self.verdict.warming(&self.rule, now, level) {
            return None;
        }
        let mut best: Option<(f64, usize, f64)> = None;
        for k0 in 1..m - 2 {
            let g = self.sens[k0];
            let tk = self.samples[k0].t;
            let (mut c, mut vf, mut dd) = ([Vector4::<f64>::zeros(); 2], 0.0, 0.0);
            for j in k0..m {
                let tau = self.samples[j].t - tk;
                let qj = q(j);
                for o in 0..2 {
                    let d = 0.5 * tau * tau * g[o];
                    c[o] += qj * d;
                    vf += d * r(j, o);
                    dd += d * d;
                }
            }
            let num = vf - c[0].dot(&av[0]) - c[1].dot(&av[1]);
            let den = dd - c[0].dot(&(inv[0] * c[0])) - c[1].dot(&(inv[1] * c[1]));
            if den > 0.0 {
                let gain = num * num / den;
                if best.is_none_or(|b| gain > b.0) {
                    best = Some((gain, k0, f + num / den));
                }
            }
        }
        let (gain, k0, f_star) = best?;
        let step = now - self.samples[m - 2].t;
        self.verdict.judge(
            &self.rule,
            now,
            t_a,
            step,
            level,
            gain,
            self.samples[k0].t,
            f,
            f_star,
        )
    }
}
