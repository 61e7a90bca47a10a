//! A planned answer to a payload edge (not in the paper; docs/paper-notes.md D26): for a while
//! after a read edge ([`crate::edge_read`]) the first move of a short-horizon programme on the
//! identifier's own model replaces (8)'s u. The model is the flow of (4)–(5) from the observer's
//! x̂ with the disturbance estimate ŵ added to u, over `STEPS` steps of `DT` (0.3 s), u held over
//! blocks of `BLOCK` steps; the cost is Σ e² + (τ ė)² (the last step `TERMINAL` times) plus ρ per
//! change of u between blocks, |u| bounded; the programme is linearised once at x̂ (the nominal
//! run along the last plan) and solved by accelerated projected gradient, warm started from the
//! last plan.
//!
//! Fixed arrays only: a solve neither allocates nor logs.

use crate::edge_read::model_step;
use crate::hodnn::{Mat8, Vec8};
use crate::identifier::Identifier;
use nalgebra::{SMatrix, SVector, Vector2};

/// The model's step (s), the steps of the horizon and per block of u, the blocks.
pub const DT: f64 = 0.005;
pub const STEPS: usize = 60;
pub const BLOCK: usize = 2;
pub const BLOCKS: usize = STEPS / BLOCK;
const COLS: usize = 2 * BLOCKS;
/// The weight of the rate error as a time (s), of a change of u between blocks (rad² per
/// (N·m)²), of the last step's errors, and the gradient steps of a solve.
const TAU: f64 = 0.05;
const RHO: f64 = 1e-4;
const TERMINAL: f64 = 10.0;
const ITERATIONS: usize = 200;

type Mat82 = SMatrix<f64, 8, 2>;
type Hessian = SMatrix<f64, COLS, COLS>;
type Plan = SVector<f64, COLS>;

flexible_joint_common::codec_struct! {
    /// The programme's state: the last plan (u per block) and when it was solved.
    #[derive(Clone, Debug, PartialEq)]
    pub struct Programme {
        plan: [[f64; 2]; BLOCKS],
        plan_time: Option<f64>,
    }
}

/// Scratch of a solve (not state: rebuilt at every solve).
#[derive(Clone, Debug)]
pub struct Scratch {
    sens: [Mat82; BLOCKS],
    hessian: Hessian,
}

impl Default for Scratch {
    fn default() -> Self {
        Scratch {
            sens: [Mat82::zeros(); BLOCKS],
            hessian: Hessian::zeros(),
        }
    }
}

impl Default for Programme {
    fn default() -> Self {
        Programme {
            plan: [[0.0; 2]; BLOCKS],
            plan_time: None,
        }
    }
}

impl Programme {
    /// Forgets the plan (the programme ended).
    pub fn reset(&mut self) {
        self.plan_time = None;
    }

    /// The plan's u at `t` when the last solve is less than `period` old.
    pub fn planned(&self, t: f64, period: f64) -> Option<[f64; 2]> {
        let age = t - self.plan_time?;
        if !(0.0..period - 1e-9).contains(&age) {
            return None;
        }
        let j = ((age / (DT * BLOCK as f64)).floor() as usize).min(BLOCKS - 1);
        Some(self.plan[j])
    }

    /// The u to put out at `t` from x̂ = `x0`; `refs[k]` = [θd1, θd2, θ̇d1, θ̇d2] at t + k·DT;
    /// `u_prev` the torque put out last, `w` the disturbance estimate, |u| ≤ `u_max`.
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        scratch: &mut Scratch,
        id: &Identifier,
        t: f64,
        x0: &Vec8,
        u_prev: [f64; 2],
        w: [f64; 2],
        refs: &[[f64; 4]; STEPS + 1],
        u_max: f64,
    ) -> [f64; 2] {
        let bdt = DT * BLOCK as f64;
        // Warm start: the last plan shifted by the time since.
        let mut ubar = [u_prev; BLOCKS];
        if let Some(t0) = self.plan_time {
            let shift = ((t - t0) / bdt).floor().max(0.0) as usize;
            for (j, u) in ubar.iter_mut().enumerate() {
                *u = self.plan[(j + shift).min(BLOCKS - 1)];
            }
        }
        let u_of = |j: usize| Vector2::new(ubar[j][0] + w[0], ubar[j][1] + w[1]);
        // The linearisation at x̂ with the first block's u.
        let u0 = u_of(0);
        let x1 = model_step(id, x0, &u0, DT);
        let mut a = Mat8::zeros();
        for i in 0..8 {
            let eps = 1e-6 * (1.0 + x0[i].abs());
            let mut xp = *x0;
            xp[i] += eps;
            a.set_column(i, &((model_step(id, &xp, &u0, DT) - x1) / eps));
        }
        let mut b = Mat82::zeros();
        for i in 0..2 {
            let eps = 1e-6 * (1.0 + u0[i].abs());
            let mut up = u0;
            up[i] += eps;
            b.set_column(i, &((model_step(id, x0, &up, DT) - x1) / eps));
        }
        // The nominal run along the plan, the residual rows of each step (e1, e2, τė1, τė2,
        // weighted) and their sensitivity to each block's u, summed into the normal equations
        // of J(U) = |e0 + G (U − Ū)|² + ρ Σ |U_j − U_(j−1)|² (U_(−1) = u_prev).
        let hm = &mut scratch.hessian;
        hm.fill(0.0);
        let mut lin = Plan::zeros();
        let ub = Plan::from_fn(|i, _| ubar[i / 2][i % 2]);
        let sens = &mut scratch.sens;
        let mut x = *x0;
        for k in 0..STEPS {
            let jk = k / BLOCK;
            x = if k == 0 {
                x1
            } else {
                model_step(id, &x, &u_of(jk), DT)
            };
            for (j, s) in sens.iter_mut().enumerate().take(jk + 1) {
                *s = if j == jk && k % BLOCK == 0 {
                    b
                } else if j == jk {
                    a * *s + b
                } else {
                    a * *s
                };
            }
            let wk = if k + 1 == STEPS { TERMINAL.sqrt() } else { 1.0 };
            let r = refs[k + 1];
            let e0 = [
                wk * (x[0] - r[0]),
                wk * (x[1] - r[1]),
                wk * TAU * (x[2] - r[2]),
                wk * TAU * (x[3] - r[3]),
            ];
            // The four rows of G at step k, columns of the blocks so far.
            let mut rows = [[0.0; COLS]; 4];
            for (j, s) in sens.iter().enumerate().take(jk + 1) {
                for c in 0..2 {
                    rows[0][2 * j + c] = wk * s[(0, c)];
                    rows[1][2 * j + c] = wk * s[(1, c)];
                    rows[2][2 * j + c] = wk * TAU * s[(2, c)];
                    rows[3][2 * j + c] = wk * TAU * s[(3, c)];
                }
            }
            let used = 2 * (jk + 1);
            for (row, e) in rows.iter().zip(e0) {
                let gu: f64 = (0..used).map(|i| row[i] * ub[i]).sum();
                let res = e - gu;
                for i in 0..used {
                    lin[i] += row[i] * res;
                    for l in 0..used {
                        hm[(i, l)] += row[i] * row[l];
                    }
                }
            }
        }
        for j in 0..BLOCKS {
            for c in 0..2 {
                let i = 2 * j + c;
                hm[(i, i)] += RHO * if j + 1 < BLOCKS { 2.0 } else { 1.0 };
                if j > 0 {
                    hm[(i, i - 2)] -= RHO;
                    hm[(i - 2, i)] -= RHO;
                }
            }
        }
        for (c, u) in u_prev.iter().enumerate() {
            lin[c] -= RHO * u;
        }
        // The largest eigenvalue by power iteration, then accelerated projected gradient (on
        // the Hessian by reference: a copy of it is 29 kB).
        let hm: &Hessian = hm;
        let mut v = Plan::repeat(1.0);
        let mut lmax = 1.0;
        for _ in 0..30 {
            let hv = hm * v;
            lmax = hv.norm() / v.norm();
            v = hv / lmax.max(1e-300);
        }
        let step = 1.0 / (lmax * 1.01);
        let clip = |x: &mut Plan| x.apply(|v| *v = v.clamp(-u_max, u_max));
        let mut xk = ub;
        clip(&mut xk);
        let mut yk = xk;
        let mut tk = 1.0f64;
        for _ in 0..ITERATIONS {
            let grad = hm * yk + lin;
            let mut xn = yk - grad * step;
            clip(&mut xn);
            let tn = (1.0 + (1.0 + 4.0 * tk * tk).sqrt()) / 2.0;
            yk = xn + (xn - xk) * ((tk - 1.0) / tn);
            xk = xn;
            tk = tn;
        }
        for (j, u) in self.plan.iter_mut().enumerate() {
            *u = [xk[2 * j], xk[2 * j + 1]];
        }
        self.plan_time = Some(t);
        self.plan[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampled::ControllerParams;

    #[test]
    fn the_programme_brings_the_model_to_its_reference_within_its_bound() {
        // The identifier's model at rest at 0, asked to hold (0.05, −0.05) rad: solved every
        // 5 ms, its first moves put out and held, as after an edge.
        let id = ControllerParams::default_configuration().hodnn.identifier;
        let mut p = Programme::default();
        let mut scratch = Scratch::default();
        let mut refs = [[0.05, -0.05, 0.0, 0.0]; STEPS + 1];
        let mut x = Vec8::zeros();
        let mut u = [0.0; 2];
        let e0 = 0.05f64;
        for k in 0..80 {
            let t = k as f64 * DT;
            u = p.solve(&mut scratch, &id, t, &x, u, [0.0; 2], &refs, 14.5);
            assert!(u.iter().all(|v| v.abs() <= 14.5), "{u:?}");
            x = model_step(&id, &x, &Vector2::new(u[0], u[1]), DT);
            refs[0] = refs[1];
        }
        let e = (x[0] - 0.05).abs().max((x[1] + 0.05).abs());
        assert!(e < 0.1 * e0, "error after 0.4 s {e} (from {e0})");
        // The plan is reused within a period, and not beyond it.
        assert_eq!(p.planned(79.0 * DT + 0.001, 0.005), Some(p.plan[0]));
        assert_eq!(p.planned(79.0 * DT + 0.005, 0.005), None);
    }
}
