//! A prototype (MPC=1): a short-horizon programme on the identifier's model after a payload
//! edge, in place of (8)'s u for a while. Linearised along the last plan (LTV), condensed on
//! u held per block, box-constrained QP by projected accelerated gradient.

use flexible_joint_controller::hodnn::{Mat8, Vec8};
use flexible_joint_controller::identifier::Identifier;
use nalgebra::{DMatrix, DVector, SMatrix, Vector2};

type Mat82 = SMatrix<f64, 8, 2>;

pub struct EdgeMpc {
    /// Model step (s), steps, steps per block of u.
    pub dt: f64,
    pub n: usize,
    pub block: usize,
    /// Weight of the rate error as a time (s): (tau·ė)².
    pub tau: f64,
    /// Weight of Δu between blocks (rad² per (N·m)²).
    pub rho: f64,
    /// Terminal weight factor on the last step's errors.
    pub terminal: f64,
    /// |u| bound of the programme.
    pub umax: f64,
    pub iters: usize,
    /// The plan: u per block, warm start.
    plan: Vec<[f64; 2]>,
    plan_t: f64,
    pub solves: u64,
    pub nanos: u128,
    /// Linearised once, at x̂ (MPC_LTI=1), not along the plan.
    pub lti: bool,
    /// At most one solve per `every` seconds; the plan's u between (MPC_EVERY).
    pub every: f64,
}

pub fn rk4(id: &Identifier, x: &Vec8, u: &Vector2<f64>, h: f64) -> Vec8 {
    let k1 = id.flow(x, u);
    let k2 = id.flow(&(x + k1 * (h / 2.0)), u);
    let k3 = id.flow(&(x + k2 * (h / 2.0)), u);
    let k4 = id.flow(&(x + k3 * h), u);
    x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

impl EdgeMpc {
    pub fn from_knobs(number: impl Fn(&str, f64) -> f64) -> Self {
        let dt = number("MPC_DT", 0.005);
        let horizon = number("MPC_H", 0.3);
        let block = number("MPC_BLOCK", 2.0) as usize;
        let n = (horizon / dt).round() as usize;
        let n = n.div_ceil(block) * block;
        EdgeMpc {
            dt,
            n,
            block,
            tau: number("MPC_TAU", 0.05),
            rho: number("MPC_RHO", 1e-4),
            terminal: number("MPC_TERM", 10.0),
            umax: number("MPC_UMAX", 14.5),
            iters: number("MPC_ITERS", 200.0) as usize,
            plan: vec![],
            plan_t: f64::NAN,
            solves: 0,
            nanos: 0,
            lti: number("MPC_LTI", 0.0) > 0.0,
            every: number("MPC_EVERY", 0.0),
        }
    }

    /// The plan's u at `t` when the last solve is less than `every` old.
    pub fn planned(&self, t: f64) -> Option<[f64; 2]> {
        let nb = self.n / self.block;
        let age = t - self.plan_t;
        if self.plan.len() != nb || age.is_nan() || age >= self.every - 1e-9 || age < 0.0 {
            return None;
        }
        let j = ((age / (self.dt * self.block as f64)).floor() as usize).min(nb - 1);
        Some(self.plan[j])
    }

    pub fn reset(&mut self) {
        self.plan.clear();
    }

    /// The u to put out at `t` from x̂ = `x0`; `refs[k]` = [θd1, θd2, θ̇d1, θ̇d2] at t + kΔ, k =
    /// 0..=n; `u_prev` the torque put out last.
    pub fn solve(
        &mut self,
        id: &Identifier,
        t: f64,
        x0: &Vec8,
        u_prev: [f64; 2],
        w: [f64; 2],
        refs: &[[f64; 4]],
    ) -> [f64; 2] {
        let nb = self.n / self.block;
        let bdt = self.dt * self.block as f64;
        // Warm start: the last plan shifted by the time since.
        let mut ubar: Vec<[f64; 2]> = if self.plan.len() == nb {
            let shift = ((t - self.plan_t) / bdt).floor().max(0.0) as usize;
            (0..nb)
                .map(|j| self.plan[(j + shift).min(nb - 1)])
                .collect()
        } else {
            vec![u_prev; nb]
        };
        // Nominal trajectory and its linearisation.
        let n = self.n;
        let mut xs = Vec::with_capacity(n + 1);
        xs.push(*x0);
        let mut a_k: Vec<Mat8> = Vec::with_capacity(n);
        let mut b_k: Vec<Mat82> = Vec::with_capacity(n);
        let h = self.dt;
        for k in 0..n {
            let j = k / self.block;
            let u = Vector2::new(ubar[j][0] + w[0], ubar[j][1] + w[1]);
            let x = xs[k];
            let x1 = rk4(id, &x, &u, h);
            if self.lti && k > 0 {
                a_k.push(a_k[0]);
                b_k.push(b_k[0]);
                xs.push(x1);
                continue;
            }
            let mut a = Mat8::zeros();
            for i in 0..8 {
                let eps = 1e-6 * (1.0 + x[i].abs());
                let mut xp = x;
                xp[i] += eps;
                let d = (rk4(id, &xp, &u, h) - x1) / eps;
                a.set_column(i, &d);
            }
            let mut b = Mat82::zeros();
            for i in 0..2 {
                let eps = 1e-6 * (1.0 + u[i].abs());
                let mut up = u;
                up[i] += eps;
                let d = (rk4(id, &x, &up, h) - x1) / eps;
                b.set_column(i, &d);
            }
            a_k.push(a);
            b_k.push(b);
            xs.push(x1);
        }
        // Residuals: per step k = 1..=n, 4 rows (e1, e2, tau ė1, tau ė2), weighted.
        let rows = 4 * n;
        let cols = 2 * nb;
        let mut g = DMatrix::<f64>::zeros(rows, cols);
        let mut e0 = DVector::<f64>::zeros(rows);
        let weight = |k: usize| if k == n { self.terminal.sqrt() } else { 1.0 };
        for k in 1..=n {
            let x = &xs[k];
            let r = refs[k];
            let wk = weight(k);
            e0[4 * (k - 1)] = wk * (x[0] - r[0]);
            e0[4 * (k - 1) + 1] = wk * (x[1] - r[1]);
            e0[4 * (k - 1) + 2] = wk * self.tau * (x[2] - r[2]);
            e0[4 * (k - 1) + 3] = wk * self.tau * (x[3] - r[3]);
        }
        for j in 0..nb {
            let mut s = Mat82::zeros();
            for k in (j * self.block)..n {
                s = a_k[k] * s;
                if k / self.block == j {
                    s += b_k[k];
                }
                let wk = weight(k + 1);
                for c in 0..2 {
                    g[(4 * k, 2 * j + c)] = wk * s[(0, c)];
                    g[(4 * k + 1, 2 * j + c)] = wk * s[(1, c)];
                    g[(4 * k + 2, 2 * j + c)] = wk * self.tau * s[(2, c)];
                    g[(4 * k + 3, 2 * j + c)] = wk * self.tau * s[(3, c)];
                }
            }
        }
        // J(U) = |e0 + G (U − Ū)|² + rho Σ |U_j − U_(j−1)|² (U_(−1) = u_prev).
        let mut hm = g.transpose() * &g;
        let ub = DVector::from_iterator(cols, ubar.iter().flat_map(|u| [u[0], u[1]]));
        let mut lin = g.transpose() * (&e0 - &g * &ub);
        for j in 0..nb {
            for c in 0..2 {
                let i = 2 * j + c;
                hm[(i, i)] += self.rho * if j + 1 < nb { 2.0 } else { 1.0 };
                if j > 0 {
                    hm[(i, i - 2)] -= self.rho;
                    hm[(i - 2, i)] -= self.rho;
                }
            }
        }
        for c in 0..2 {
            lin[c] -= self.rho * u_prev[c];
        }
        // Largest eigenvalue by power iteration.
        let mut v = DVector::from_element(cols, 1.0);
        let mut lmax = 1.0;
        for _ in 0..30 {
            let hv = &hm * &v;
            lmax = hv.norm() / v.norm();
            v = hv / lmax.max(1e-300);
        }
        let step = 1.0 / (lmax * 1.01);
        let clip = |x: &mut DVector<f64>| {
            for v in x.iter_mut() {
                *v = v.clamp(-self.umax, self.umax);
            }
        };
        let mut x = ub.clone();
        clip(&mut x);
        let mut yv = x.clone();
        let mut tk = 1.0f64;
        for _ in 0..self.iters {
            let grad = &hm * &yv + &lin;
            let mut xn = &yv - grad * step;
            clip(&mut xn);
            let tn = (1.0 + (1.0 + 4.0 * tk * tk).sqrt()) / 2.0;
            yv = &xn + (&xn - &x) * ((tk - 1.0) / tn);
            x = xn;
            tk = tn;
        }
        for (j, u) in ubar.iter_mut().enumerate() {
            *u = [x[2 * j], x[2 * j + 1]];
        }
        self.plan = ubar;
        self.plan_t = t;
        self.solves += 1;
        self.plan[0]
    }
}
