//! The adaptation laws, eq. (9): θ̇_h = Γ_h (z_h e − σ_h θ_h), θ̇_g = Γ_g (z_g e x_(i+1)d − σ_g θ_g),
//! K̇ = Γ_k (φ̄ e − σ_k K), Euler over one sample, with the project's options (leakage toward
//! the initial weights, projection of ĝ2 and ĝ4, a bound on K, a dead band), each switchable.

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts i, o, p, k

use crate::backstepping::{vsc_regressor, Chain};
use crate::hodnn::HodnnController;
use crate::identifier::Identifier;
use nalgebra::Vector2;

flexible_joint_common::codec_struct! {
    /// The parameters of the adaptation laws (9).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct AdaptationParams {
        /// Γk, σk of the VSC gains K (Section IV: 10, 1).
        pub gamma_k: f64,
        pub sigma_k: f64,
        /// Γh, σh of θ_h (Section IV: 10, 1).
        pub gamma_h: f64,
        pub sigma_h: f64,
        /// Γg, σg of θ_g (Section IV: 0.01, 0).
        pub gamma_g: f64,
        pub sigma_g: f64,
        /// Leakage σ(θ − θ(0)) instead of σθ (Section IV: σθ).
        pub leak_to_initial: bool,
        /// Adapt θ_h1, θ_h3, θ_g1, θ_g3 (Section IV: yes, all weights adapt).
        pub kinematic_rows: bool,
        /// Upper bound on every adaptive VSC gain K; 0 = unbounded (Section IV: unbounded).
        pub vsc_k_max: f64,
        /// Projection of the ĝ2, ĝ4 weights (not in the paper): each entry within
        /// ±fraction·|θ(0)| of θ(0) (entries with θ(0) = 0 within ±fraction·max|θ(0)|), and
        /// det ≥ det_ratio·det(θ(0)).
        pub g_projection: bool,
        pub g_projection_fraction: f64,
        pub g_projection_det_ratio: f64,
        /// Adaptation paused while max|e1| < this (rad); 0 = never paused (Section IV).
        pub deadband: f64,
        /// Projection of every θh weight into θh(0) ± this (not in the paper; 0 = none).
        pub theta_h_bound: f64,
        /// Anti-windup: the adaptation paused at the controls where the unsaturated u is beyond
        /// ±u_max (not in the paper).
        pub pause_saturated: bool,
    }
}

impl HodnnController {
    /// Adaptation laws (9), Euler over the interval `dt` since the last control, with the
    /// optional leakage target, projections, K bound, dead band and pause while `saturated`.
    /// `ch` = the chain of (8) with u (0 if not finite) held in the model flow.
    pub(crate) fn adaptation(
        &mut self,
        u: &Vector2<f64>,
        z0: &[f64; 8],
        ch: &Chain,
        dt: f64,
        saturated: bool,
    ) {
        let mut e = [Vector2::zeros(); 4];
        let mut xd = [Vector2::zeros(); 4];
        for i in 0..4 {
            e[i] = Vector2::new(ch.e[i][0], ch.e[i][1]);
            xd[i] = Vector2::new(ch.xd[i][0], ch.xd[i][1]);
        }
        xd[3] = *u;
        let m = self.identifier.terms_at(&self.x_hat, *z0);
        self.diag.e = [
            [e[0][0], e[0][1]],
            [e[1][0], e[1][1]],
            [e[2][0], e[2][1]],
            [e[3][0], e[3][1]],
        ];
        self.diag.virtual_controls = [
            [xd[0][0], xd[0][1]],
            [xd[1][0], xd[1][1]],
            [xd[2][0], xd[2][1]],
            [xd[3][0], xd[3][1]],
        ];
        self.diag.det_g2 = m.g[1].determinant();
        self.diag.det_g4 = m.g[3].determinant();
        self.diag.f2_hat = [m.f[1][0], m.f[1][1]];
        let p = self.params.adaptation;
        let paused =
            (p.deadband > 0.0 && e[0].amax() < p.deadband) || (p.pause_saturated && saturated);
        if !paused && e.iter().all(|v| v[0].is_finite() && v[1].is_finite()) {
            let z = m.z;
            let x1 = [self.x_hat[0], self.x_hat[1]];
            let id0 = &self.identifier0;
            let id = &mut self.identifier;
            let lt = p.leak_to_initial;
            for o in 0..2 {
                // θ_h
                if p.kinematic_rows {
                    let t0 = if lt { id0.theta_h1[o] } else { 0.0 };
                    id.theta_h1[o] +=
                        dt * p.gamma_h * (e[0][o] - p.sigma_h * (id.theta_h1[o] - t0));
                    let t0 = if lt { id0.theta_h3[o] } else { 0.0 };
                    id.theta_h3[o] +=
                        dt * p.gamma_h * (e[2][o] - p.sigma_h * (id.theta_h3[o] - t0));
                }
                let zh2 = Identifier::regressor_h2(&z);
                for k in 0..9 {
                    if k >= 7 && !id.f2_motor_rate_terms {
                        continue;
                    }
                    let t0 = if lt { id0.theta_h2[o][k] } else { 0.0 };
                    id.theta_h2[o][k] +=
                        dt * p.gamma_h * (zh2[k] * e[1][o] - p.sigma_h * (id.theta_h2[o][k] - t0));
                }
                let zh4 = Identifier::regressor_h4(&z, o);
                for k in 0..4 {
                    let t0 = if lt { id0.theta_h4[o][k] } else { 0.0 };
                    id.theta_h4[o][k] +=
                        dt * p.gamma_h * (zh4[k] * e[3][o] - p.sigma_h * (id.theta_h4[o][k] - t0));
                }
            }
            if p.theta_h_bound > 0.0 {
                let bound = p.theta_h_bound;
                let clamp = |w: &mut f64, w0: f64| *w = w.clamp(w0 - bound, w0 + bound);
                for o in 0..2 {
                    clamp(&mut id.theta_h1[o], id0.theta_h1[o]);
                    clamp(&mut id.theta_h3[o], id0.theta_h3[o]);
                    for k in 0..9 {
                        clamp(&mut id.theta_h2[o][k], id0.theta_h2[o][k]);
                    }
                    for k in 0..4 {
                        clamp(&mut id.theta_h4[o][k], id0.theta_h4[o][k]);
                    }
                }
            }
            // θ_g
            for i in 0..4 {
                if (i == 0 || i == 2) && !p.kinematic_rows {
                    continue;
                }
                if p.gamma_g == 0.0 {
                    continue;
                }
                let old = id.theta_g[i];
                // What ĝ_i multiplies: x_(i+1)d, or the deflection x3d − x̂1 in row 2 (D21).
                let deflection = i == 1 && id.spring_deflection;
                let next = |q: usize| {
                    if deflection {
                        xd[1][q] - x1[q]
                    } else {
                        xd[i][q]
                    }
                };
                let periodic = i == 1 && id.periodic_regressors;
                let zr = if periodic {
                    1.0
                } else {
                    Identifier::regressor_g(&z, i)
                };
                for o in 0..2 {
                    for q in 0..2 {
                        let t0 = if lt { id0.theta_g[i][o][q] } else { 0.0 };
                        id.theta_g[i][o][q] += dt
                            * p.gamma_g
                            * (zr * e[i][o] * next(q) - p.sigma_g * (id.theta_g[i][o][q] - t0));
                    }
                }
                if periodic {
                    // The cos θ2 and cos² θ2 weights of ĝ2 (D22), with their regressors.
                    let c = 2.0 * z[0] - 1.0;
                    for o in 0..2 {
                        for q in 0..2 {
                            let g = e[1][o] * next(q);
                            let (t0c, t0cc) = if lt {
                                (id0.theta_g2c[o][q], id0.theta_g2cc[o][q])
                            } else {
                                (0.0, 0.0)
                            };
                            id.theta_g2c[o][q] +=
                                dt * p.gamma_g * (c * g - p.sigma_g * (id.theta_g2c[o][q] - t0c));
                            id.theta_g2cc[o][q] += dt
                                * p.gamma_g
                                * (c * c * g - p.sigma_g * (id.theta_g2cc[o][q] - t0cc));
                        }
                    }
                }
                if p.g_projection && (i == 1 || i == 3) {
                    let (frac, dr) = (p.g_projection_fraction, p.g_projection_det_ratio);
                    let t0 = id0.theta_g[i];
                    let big = t0.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
                    for o in 0..2 {
                        for q in 0..2 {
                            let r = if t0[o][q] != 0.0 {
                                frac * t0[o][q].abs()
                            } else {
                                frac * big
                            };
                            id.theta_g[i][o][q] =
                                id.theta_g[i][o][q].clamp(t0[o][q] - r, t0[o][q] + r);
                        }
                    }
                    let det = |m: &[[f64; 2]; 2]| m[0][0] * m[1][1] - m[0][1] * m[1][0];
                    if det(&id.theta_g[i]) / det(&t0) < dr {
                        id.theta_g[i] = old;
                    }
                }
            }
            // K (VSC gains)
            if self.params.backstepping.vsc_enabled {
                let k_bound = if p.vsc_k_max > 0.0 {
                    p.vsc_k_max
                } else {
                    f64::INFINITY
                };
                let mut kmax = 0.0f64;
                for i in 0..4 {
                    for o in 0..2 {
                        let mu = self.params.backstepping.mu[i];
                        let xd = [self.xd_prev[i][0], self.xd_prev[i][1]];
                        let ei = e[i][o];
                        let phi = vsc_regressor(ei, id.a[i][o], xd, mu);
                        for mm in 0..5 {
                            let k = &mut self.k_vsc[i][o][mm];
                            *k += dt * p.gamma_k * (phi[mm] * ei - p.sigma_k * *k);
                            *k = k.clamp(0.0, k_bound);
                            kmax = kmax.max(*k);
                        }
                    }
                }
                self.diag.k_max_entry = kmax;
            }
        }
        self.xd_prev = xd;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hodnn::test_support::adapt;
    use crate::hodnn::{HodnnParams, Vec8};

    #[test]
    fn adaptation_moves_the_weights_with_the_sign_of_the_error_and_leaks_to_the_start() {
        let mut p = HodnnParams::recommended();
        p.adaptation.gamma_h = 10.0;
        p.adaptation.sigma_h = 0.0;
        let mut c = HodnnController::new(p.clone(), 1e-3, 15.0);
        // A positive e2 (x̂2 above x2d = 0 with the reference at rest and x̂1 = 0).
        c.x_hat[2] = 0.5;
        let z = c.identifier.logistic_inputs(&c.x_hat);
        let zh2 = Identifier::regressor_h2(&z);
        let before = c.identifier.theta_h2;
        let u = Vector2::zeros();
        adapt(&mut c, &u);
        let e2 = c.diag.e[1][0];
        assert!(e2 > 0.0);
        for k in 0..9 {
            let d = c.identifier.theta_h2[0][k] - before[0][k];
            // θ̇h = Γh z_h e (9): the same sign as z_h·e, the size Γh·dt·z·e.
            assert!(
                (d - p.adaptation.gamma_h * 1e-3 * zh2[k] * e2).abs() < 1e-12,
                "entry {k}"
            );
        }
        // With σ only (e = 0), θh decays toward its start value.
        let mut q = HodnnParams::recommended();
        q.adaptation.gamma_h = 10.0;
        q.adaptation.sigma_h = 1.0;
        q.adaptation.leak_to_initial = true;
        let mut d = HodnnController::new(q, 1e-3, 15.0);
        d.identifier.theta_h2[0][0] = 1.0;
        adapt(&mut d, &u);
        // e2 = 0 here (everything at rest), so θ̇h = −Γh σh (θh − θh(0)) = −10: one step of 1 ms.
        let w = d.identifier.theta_h2[0][0];
        assert!((w - 0.99).abs() < 1e-12, "{w}");
    }

    #[test]
    fn projection_keeps_g2_and_g4_inside_their_box_and_away_from_singular() {
        let mut p = HodnnParams::recommended();
        p.adaptation.gamma_g = 1e3;
        p.adaptation.sigma_g = 0.0;
        p.adaptation.g_projection = true;
        p.adaptation.g_projection_fraction = 0.5;
        p.adaptation.g_projection_det_ratio = 0.25;
        let mut c = HodnnController::new(p.clone(), 1e-3, 15.0);
        let t0 = p.identifier.theta_g;
        // Enormous errors and virtual controls push the adaptation hard, for many samples.
        for _ in 0..200 {
            c.x_hat = Vec8::from_column_slice(&[3.0, -3.0, 5.0, -5.0, 10.0, -10.0, 20.0, -20.0]);
            adapt(&mut c, &Vector2::new(15.0, -15.0));
        }
        let det = |m: &[[f64; 2]; 2]| m[0][0] * m[1][1] - m[0][1] * m[1][0];
        for i in [1usize, 3] {
            let big = t0[i].iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            for o in 0..2 {
                for q in 0..2 {
                    let r = if t0[i][o][q] != 0.0 {
                        0.5 * t0[i][o][q].abs()
                    } else {
                        0.5 * big
                    };
                    let w = c.identifier.theta_g[i][o][q];
                    assert!(
                        (w - t0[i][o][q]).abs() <= r + 1e-12,
                        "theta_g{}{}{} = {w}",
                        i + 1,
                        o + 1,
                        q + 1
                    );
                }
            }
            assert!(det(&c.identifier.theta_g[i]) / det(&t0[i]) >= 0.25 - 1e-12);
        }
        // Without projection the same push leaves the box: the test above measures something.
        let mut free_params = p;
        free_params.adaptation.g_projection = false;
        let mut free = HodnnController::new(free_params, 1e-3, 15.0);
        for _ in 0..200 {
            free.x_hat = Vec8::from_column_slice(&[3.0, -3.0, 5.0, -5.0, 10.0, -10.0, 20.0, -20.0]);
            adapt(&mut free, &Vector2::new(15.0, -15.0));
        }
        let moved = (free.identifier.theta_g[1][0][0] - t0[1][0][0]).abs();
        assert!(
            moved > 0.5 * t0[1][0][0].abs(),
            "unprojected weight moved only {moved}"
        );
    }
}
