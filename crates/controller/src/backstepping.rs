//! Backstepping with the smooth variable-structure terms, eq. (8): the errors
//! e_i = x̂_i − x_id and the virtual controls x_(i+1)d = −ĝ_i⁻¹(C_(i−1) e_(i−1) + c_i e_i + f̂_i
//! − ẋ_id + K_ioᵀ φ̄_io), i = 1..3, then u = x5d. The derivatives ẋ_id are exact time
//! derivatives along the identifier model's flow, taken on Taylor jets ([`crate::jet`]).

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts i, o, p

use crate::hodnn::HodnnController;
use crate::jet::{
    j2_truncate, j2_value, jm_neg_solve, jm_t_vec, jm_truncate, jm_vec, Jet, JetN, J2, JM,
};
use flexible_joint_common::math;
use nalgebra::{Matrix2, Vector2};

flexible_joint_common::int_enum! {
    /// Cross-coupling term of step i of (8).
    pub enum CrossTerm {
        /// As printed: g_(i−1)U e_(i−1) with the bound matrices g_(i−1)U.
        PaperBound = 0,
        /// Standard backstepping: ĝ_(i−1)ᵀ e_(i−1).
        ModelTranspose = 1,
        /// No cross term: triangular error dynamics ė_i = −c_i e_i + ĝ_i e_(i+1) (poles at −c_i).
        None = 2,
    }
}

flexible_joint_common::int_enum! {
    /// How the virtual-control derivatives ẋ_id of (8) are obtained (the paper does not say).
    pub enum DerivativeMode {
        /// Exact time derivative along the identifier model flow (and the reference filter),
        /// by Taylor-mode differentiation ([`Jet`]); u in the flow = the previous sample's u.
        ModelFlowPrevU = 0,
        /// As above, but the algebraic loop u = Φ(u) (u enters x4d through ∂f̂2/∂x4, relative
        /// degree 3) is solved by one Newton step.
        ModelFlowSolve = 1,
    }
}

flexible_joint_common::codec_struct! {
    /// The parameters of the backstepping law (8).
    #[derive(Clone, Debug, PartialEq)]
    pub struct BacksteppingParams {
        /// Gains c_i (Section IV: 50 each).
        pub c: [f64; 4],
        /// Widths μ_i of the smooth VSC (Section IV: 0.1).
        pub mu: [f64; 4],
        /// The bounds g_1U, g_2U, g_3U of the cross terms (Section IV: I, \[\[4,8\],\[8,30\]\], I).
        pub g_upper: [[[f64; 2]; 2]; 3],
        pub cross_term: CrossTerm,
        pub derivative_mode: DerivativeMode,
        /// With `derivative_mode` = 1: the Jacobian ∂Φ/∂u of the Newton step (two more
        /// evaluations of the chain) recomputed every this many samples, held in between
        /// (1 = every sample).
        pub newton_period: u64,
        /// The smooth VSC terms K_ioᵀ φ̄_io and their adaptation (9) (Section IV: on).
        pub vsc_enabled: bool,
        /// Time constant τj (s) of a critically damped 2nd-order filter applied to the reference
        /// jerk θ⃛d (and hence snap) used in the x4d and u feed-forward; θd, θ̇d, θ̈d stay exact.
        /// 0 = exact jets (the square-wave edges then demand an impulsive motor velocity).
        pub reference_jerk_tau: f64,
        /// Bounds b_i of the feedback terms c_i e_i (deviation D25): (2 b_i/π) atan(π c_i e_i /
        /// (2 b_i)); 0 = linear (the paper).
        pub bound: [f64; 4],
    }
}

/// Backstepping of (8) at one sample: virtual controls x2d, x3d, x4d, u (`xd[0..4]`) and
/// the errors e1..e4 (`e[0..4]`), per joint.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Chain {
    pub(crate) xd: [[f64; 2]; 4],
    pub(crate) e: [[f64; 2]; 4],
    /// ∂x4d/∂u_flow: how x4d moves with the u held in the model flow (see
    /// [`HodnnController::chain_at`]).
    pub(crate) x4d_du: Matrix2<f64>,
}

/// A number the smooth VSC regressor can be formed on: f64 (the adaptation (9)) or a jet (the
/// backstepping (8), which differentiates it in time).
pub(crate) trait Smooth: Copy + std::ops::Mul<f64, Output = Self> {
    fn atan(self) -> Self;
}

impl Smooth for f64 {
    fn atan(self) -> f64 {
        math::atan(self)
    }
}

impl<const N: usize> Smooth for JetN<N> {
    fn atan(self) -> Self {
        JetN::atan(self)
    }
}

/// The regressor φ̄_io of the smooth VSC term u_(i+1)dvsc,o = K_ioᵀ φ̄_io of (8), with
/// s(v) = (2/π) atan v and the scales [1, |a_io|, 1, |x_(i+1)d,1|, |x_(i+1)d,2|]:
/// φ̄_m = scale_m · s(e_io scale_m / μ_i).
pub(crate) fn vsc_regressor<T: Smooth>(e: T, a: f64, xd: [f64; 2], mu: f64) -> [T; 5] {
    let scales = [1.0, a.abs(), 1.0, xd[0].abs(), xd[1].abs()];
    scales.map(|s| (e * (s / mu)).atan() * (std::f64::consts::FRAC_2_PI * s))
}

impl HodnnController {
    /// Advances the filter of the reference jerk (see
    /// [`BacksteppingParams::reference_jerk_tau`]) over the interval `dt` since the last control,
    /// in substeps of at most 0.1 ms (at least 10).
    pub(crate) fn filter_reference_jerk(&mut self, dt: f64, reference: &[[f64; 5]; 2]) {
        if self.params.backstepping.reference_jerk_tau > 0.0 && self.controlled {
            // critically damped 2nd-order filter of the jerk
            let tau = self.params.backstepping.reference_jerk_tau;
            let n = (((dt / 1e-4) * (1.0 - 1e-12)).ceil() as usize).max(10);
            let h = dt / n as f64;
            for (o, filter) in self.jerk_filter.iter_mut().enumerate() {
                let jerk = reference[o][3];
                for _ in 0..n {
                    let [j, dj] = *filter;
                    let ddj = (jerk - j - 2.0 * tau * dj) / (tau * tau);
                    *filter = [j + h * dj, dj + h * ddj];
                }
            }
        }
    }

    /// Taylor jet (orders 0..4) of the reference θd(t) of joint `o`.
    pub(crate) fn reference_jet(&self, o: usize) -> Jet {
        let r = self.reference[o];
        if self.params.backstepping.reference_jerk_tau > 0.0 {
            let f = self.jerk_filter[o];
            return Jet {
                c: [r[0], r[1], r[2] / 2.0, f[0] / 6.0, f[1] / 24.0],
            };
        }
        Jet {
            c: [r[0], r[1], r[2] / 2.0, r[3] / 6.0, r[4] / 24.0],
        }
    }

    /// Smooth VSC term u_(i+1)dvsc,o = K_ioᵀ φ̄_io of (8), on jets.
    pub(crate) fn vsc_jet<const N: usize>(&self, i: usize, e: &J2<N>) -> J2<N> {
        let mut v = [JetN::cst(0.0); 2];
        if !self.params.backstepping.vsc_enabled {
            return v;
        }
        for o in 0..2 {
            let mu = self.params.backstepping.mu[i];
            let xd = self.xd_prev[i];
            let phi = vsc_regressor(e[o], self.identifier.a[i][o], [xd[0], xd[1]], mu);
            for m in 0..5 {
                let k = self.k_vsc[i][o][m];
                if k != 0.0 {
                    v[o] = v[o] + phi[m] * k;
                }
            }
        }
        v
    }

    /// Backstepping (8) on the jets of the model trajectory through x̂ (u held = `u_flow`):
    /// x_(i+1)d = −ĝ_i⁻¹(C_(i−1) e_(i−1) + c_i e_i + f̂_i − ẋ_id + u_vsc), e_i = x̂_i − x_id,
    /// ẋ_id the exact time derivative of the previous virtual control along the model flow.
    ///
    /// u (order 0) needs ẋ4d, so x4d to order 1, x3d to order 2, x2d to order 3 and θd to
    /// order 4: step i works on jets of 4 − i coefficients (the reference on 5), and the
    /// trajectory and model terms on 4. Every coefficient kept is computed exactly as on full
    /// jets (coefficient k depends on coefficients 0..k only).
    /// `z0` = the logistic inputs at x̂.
    pub(crate) fn virtual_controls(&self, z0: &[f64; 8], u_flow: &Vector2<f64>) -> Chain {
        let (xj, f, g) = self
            .identifier
            .trajectory_and_terms(&self.x_hat, z0, u_flow);
        // Step 1 needs f̂1, ĝ1 on 4 coefficients: f̂1 = −a1 x1 + θh1 (as in terms_jet), ĝ1 = θg1.
        let id = &self.identifier;
        let f1: J2<4> = [
            xj[0] * (-id.a[0][0]) + JetN::cst(id.theta_h1[0]),
            xj[1] * (-id.a[0][1]) + JetN::cst(id.theta_h1[1]),
        ];
        let g1: JM<4> = [
            [
                JetN::cst(id.theta_g[0][0][0]),
                JetN::cst(id.theta_g[0][0][1]),
            ],
            [
                JetN::cst(id.theta_g[0][1][0]),
                JetN::cst(id.theta_g[0][1][1]),
            ],
        ];
        let reference = [self.reference_jet(0), self.reference_jet(1)];
        let none = [JetN::<5>::cst(0.0); 2];
        let (x2d, e1) = self.backstep_step::<4, 4, 5>(0, &xj, &f1, &g1, &g1, &reference, &none);
        let (x3d, e2) = self.backstep_step::<3, 3, 4>(1, &xj, &f[1], &g[1], &g[0], &x2d, &e1);
        let (x4d, e3) = self.backstep_step::<2, 3, 3>(2, &xj, &f[2], &g[2], &g[1], &x3d, &e2);
        let (u, e4) = self.backstep_step::<1, 3, 2>(3, &xj, &f[3], &g[3], &g[2], &x4d, &e3);
        // u_flow enters the chain only through ẋ4 = f̂4 + ĝ4 u, whose first consequence is
        // the ∂f̂2/∂x4 ẋ4 in ẋ3d (the motor-rate regressors z7, z8 of f̂2): x4d = −ĝ3⁻¹(… − ẋ3d)
        // with ẋ3d ∋ −ĝ2⁻¹ ∂f̂2/∂x4 ĝ4 u, so ∂x4d/∂u = −ĝ3⁻¹ ĝ2⁻¹ ∂f̂2/∂x4 ĝ4.
        let value =
            |m: &JM<3>| Matrix2::new(m[0][0].c[0], m[0][1].c[0], m[1][0].c[0], m[1][1].c[0]);
        let slope = |j: usize| z0[j] * (1.0 - z0[j]) / id.kappa[3];
        let mut df2_dx4 = Matrix2::new(
            id.theta_h2[0][7] * slope(6),
            id.theta_h2[0][8] * slope(7),
            id.theta_h2[1][7] * slope(6),
            id.theta_h2[1][8] * slope(7),
        );
        if id.spring_deflection {
            // ĝ2 acts on β∘x4 too (D21).
            df2_dx4 +=
                value(&g[1]) * Matrix2::from_diagonal(&Vector2::new(id.beta2[0], id.beta2[1]));
        }
        let x4d_du = match (value(&g[2]).try_inverse(), value(&g[1]).try_inverse()) {
            (Some(g3_inv), Some(g2_inv)) => -(g3_inv * g2_inv * df2_dx4 * value(&g[3])),
            _ => Matrix2::from_element(f64::NAN),
        };
        Chain {
            xd: [j2_value(&x2d), j2_value(&x3d), j2_value(&x4d), j2_value(&u)],
            e: [j2_value(&e1), j2_value(&e2), j2_value(&e3), j2_value(&e4)],
            x4d_du,
        }
    }

    /// The chain of (8) with `u` held in the model flow, from the chain evaluated with `u0`:
    /// only x4d and e4 (and u) depend on the u of the flow, x4d affinely (exact, see
    /// [`HodnnController::virtual_controls`]). Saves the adaptation a second evaluation.
    pub(crate) fn chain_at(&self, chain: &Chain, u0: &Vector2<f64>, u: &Vector2<f64>) -> Chain {
        let x4d = Vector2::new(chain.xd[2][0], chain.xd[2][1]) + chain.x4d_du * (u - u0);
        let mut moved = *chain;
        moved.xd[2] = [x4d[0], x4d[1]];
        moved.e[3] = [self.x_hat[6] - x4d[0], self.x_hat[7] - x4d[1]];
        moved
    }

    /// Step i of (8) on jets of M coefficients, from f̂_i, ĝ_i, ĝ_(i−1) (on K ≥ M), the
    /// previous virtual control x_id and error e_(i−1) on P = M + 1: returns x_(i+1)d and e_i.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn backstep_step<const M: usize, const K: usize, const P: usize>(
        &self,
        i: usize,
        xj: &[JetN<4>; 8],
        fi: &J2<K>,
        gi: &JM<K>,
        g_prev: &JM<K>,
        xd_prev: &J2<P>,
        e_prev: &J2<P>,
    ) -> (J2<M>, J2<M>) {
        debug_assert!(K >= M);
        debug_assert_eq!(P, M + 1);
        let xd_m: J2<M> = j2_truncate(xd_prev);
        let ei: J2<M> = [
            xj[2 * i].truncate::<M>() - xd_m[0],
            xj[2 * i + 1].truncate::<M>() - xd_m[1],
        ];
        let dxd: J2<M> = [xd_prev[0].derivative(), xd_prev[1].derivative()];
        let cross: J2<M> = if i == 0 {
            [JetN::cst(0.0); 2]
        } else {
            let e_prev: J2<M> = j2_truncate(e_prev);
            match self.params.backstepping.cross_term {
                CrossTerm::PaperBound => {
                    let gu = &self.params.backstepping.g_upper[i - 1];
                    let m: JM<M> = [
                        [JetN::cst(gu[0][0]), JetN::cst(gu[0][1])],
                        [JetN::cst(gu[1][0]), JetN::cst(gu[1][1])],
                    ];
                    jm_vec(&m, &e_prev)
                }
                CrossTerm::ModelTranspose => jm_t_vec(&jm_truncate(g_prev), &e_prev),
                CrossTerm::None => [JetN::cst(0.0); 2],
            }
        };
        let vs = self.vsc_jet(i, &ei);
        let c = self.params.backstepping.c[i];
        let b = self.params.backstepping.bound[i];
        let k = std::f64::consts::FRAC_PI_2 * c / b;
        let feedback: J2<M> = if b > 0.0 && k.is_finite() {
            // D25: (2b/π) atan(π c e / (2b)).
            let s = b * std::f64::consts::FRAC_2_PI;
            [(ei[0] * k).atan() * s, (ei[1] * k).atan() * s]
        } else if b > 0.0 {
            // A bound so small that c/b overflows: the term's limit, ±b (0 at e = 0).
            let edge = |e: f64| JetN::cst(if e == 0.0 { 0.0 } else { b.copysign(e) });
            [edge(ei[0].c[0]), edge(ei[1].c[0])]
        } else {
            [ei[0] * c, ei[1] * c]
        };
        let fi: J2<M> = j2_truncate(fi);
        let rhs: J2<M> = [
            cross[0] + feedback[0] + fi[0] - dxd[0] + vs[0],
            cross[1] + feedback[1] + fi[1] - dxd[1] + vs[1],
        ];
        (jm_neg_solve(&jm_truncate(gi), &rhs), ei)
    }

    /// Actual control u of (8), with the chosen treatment of the u-dependence of x4d.
    /// Returns u, the chain of (8) it came from and the u held in that chain's model flow.
    pub(crate) fn control_law(&mut self, z0: &[f64; 8]) -> (Vector2<f64>, Chain, Vector2<f64>) {
        let u0 = self.model_input();
        let u0 = if u0[0].is_finite() && u0[1].is_finite() {
            u0
        } else {
            Vector2::zeros()
        };
        let control = |ch: &Chain| Vector2::new(ch.xd[3][0], ch.xd[3][1]);
        let chain = self.virtual_controls(z0, &u0);
        let phi0 = control(&chain);
        let u = match self.params.backstepping.derivative_mode {
            DerivativeMode::ModelFlowPrevU => phi0,
            DerivativeMode::ModelFlowSolve => {
                let period = self.params.backstepping.newton_period.max(1);
                if self.newton_age == 0 || self.newton_age >= period {
                    let du = 1e-3;
                    let mut d = Matrix2::zeros();
                    for c in 0..2 {
                        let mut up = u0;
                        up[c] += du;
                        let col = (control(&self.virtual_controls(z0, &up)) - phi0) / du;
                        d.set_column(c, &col);
                    }
                    self.newton_inverse = (Matrix2::identity() - d).try_inverse();
                    self.newton_age = 0;
                }
                self.newton_age += 1;
                match self.newton_inverse {
                    Some(m) => u0 + m * (phi0 - u0),
                    None => phi0,
                }
            }
        };
        (u, chain, u0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hodnn::test_support::{busy_identifier, structured_identifier};
    use crate::hodnn::{HodnnParams, Vec8};

    #[test]
    fn the_chain_moves_affinely_with_the_u_of_the_model_flow() {
        // chain_at (x4d + ∂x4d/∂u Δu) against a full evaluation of (8) with the other u, with
        // every regressor weight non-zero, the VSC terms and both cross terms.
        for (cross_term, structured) in [
            (CrossTerm::ModelTranspose, false),
            (CrossTerm::PaperBound, false),
            (CrossTerm::PaperBound, true),
        ] {
            let mut p = HodnnParams::recommended();
            p.backstepping.cross_term = cross_term;
            p.backstepping.vsc_enabled = true;
            let mut c = HodnnController::new(p, 1e-3, 15.0);
            c.identifier = if structured {
                structured_identifier(true, true)
            } else {
                busy_identifier()
            };
            for i in 0..4 {
                c.k_vsc[i] = [[0.3, 0.1, 0.2, 0.05, 0.07]; 2];
            }
            c.xd_prev = [Vector2::new(0.4, -0.2); 4];
            c.x_hat = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]);
            c.reference = [[0.5, 0.3, -0.2, 1.0, -2.0], [-0.4, 0.1, 0.6, -1.5, 3.0]];
            let z0 = c.identifier.logistic_inputs(&c.x_hat);
            let u0 = Vector2::new(1.2, -0.6);
            let u1 = Vector2::new(-7.0, 11.0);
            let full = c.virtual_controls(&z0, &u1);
            let moved = c.chain_at(&c.virtual_controls(&z0, &u0), &u0, &u1);
            assert!(
                full.x4d_du.amax() > 1e-3,
                "u must reach x4d: {}",
                full.x4d_du
            );
            let close = |a: f64, b: f64| (a - b).abs() < 1e-12 * (1.0 + b.abs());
            for o in 0..2 {
                for i in 0..4 {
                    assert!(
                        close(moved.e[i][o], full.e[i][o]),
                        "e{} of joint {o}",
                        i + 1
                    );
                }
                for i in 0..3 {
                    assert!(
                        close(moved.xd[i][o], full.xd[i][o]),
                        "x{}d of joint {o}",
                        i + 2
                    );
                }
            }
        }
    }

    #[test]
    fn a_bounded_feedback_term_keeps_the_slope_at_zero_and_stays_within_its_bound() {
        // D25 on step 3 (x4d): with c3 e3 replaced by (2b/π) atan(π c3 e3 / (2b)), x4d moves from
        // its value without feedback (c3 = 0) by −ĝ3⁻¹ times that term, which never exceeds b and
        // tends to c3 e3 as b grows; b = 0 is the paper's linear term.
        let mut p = HodnnParams::recommended();
        p.backstepping.vsc_enabled = false;
        let mut c = HodnnController::new(p, 1e-3, 15.0);
        c.identifier = structured_identifier(true, true);
        c.x_hat = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 3.9, -2.2, 2.0, -1.5]);
        c.reference = [[0.5, 0.3, -0.2, 1.0, -2.0], [-0.4, 0.1, 0.6, -1.5, 3.0]];
        let z0 = c.identifier.logistic_inputs(&c.x_hat);
        let u0 = Vector2::new(1.2, -0.6);
        let g3 = Matrix2::new(
            c.identifier.theta_g[2][0][0],
            c.identifier.theta_g[2][0][1],
            c.identifier.theta_g[2][1][0],
            c.identifier.theta_g[2][1][1],
        );
        let c3 = c.params.backstepping.c[2];
        let feedback = |c: &mut HodnnController, gain: f64, bound: f64| {
            c.params.backstepping.c[2] = gain;
            c.params.backstepping.bound[2] = bound;
            let ch = c.virtual_controls(&z0, &u0);
            (Vector2::new(ch.xd[2][0], ch.xd[2][1]), ch.e[2])
        };
        let (x4d_free, e3) = feedback(&mut c, 0.0, 0.0);
        let term = |x4d: Vector2<f64>| -(g3 * (x4d - x4d_free));
        let linear = term(feedback(&mut c, c3, 0.0).0);
        for o in 0..2 {
            assert!((linear[o] - c3 * e3[o]).abs() < 1e-9 * (1.0 + linear[o].abs()));
        }
        let largest = e3[0].abs().max(e3[1].abs()) * c3;
        assert!(largest > 1.0, "a large error to bound: {largest}");
        for bound in [1e-310, 0.05 * largest, largest, 1e6 * largest] {
            let bounded = term(feedback(&mut c, c3, bound).0);
            for o in 0..2 {
                let k = std::f64::consts::FRAC_PI_2 * c3 / bound;
                let expected = if k.is_finite() {
                    bound * std::f64::consts::FRAC_2_PI * math::atan(k * e3[o])
                } else {
                    bound.copysign(e3[o])
                };
                assert!(
                    (bounded[o] - expected).abs() < 1e-9 * (1.0 + expected.abs()),
                    "joint {o}, bound {bound}: {} against {expected}",
                    bounded[o]
                );
                assert!(bounded[o].is_finite() && bounded[o].abs() <= bound);
            }
            if bound > largest * 1e5 {
                assert!(
                    (bounded - linear).amax() < 1e-6 * largest,
                    "a wide bound is linear"
                );
            } else if bound < largest * 0.1 {
                assert!(
                    bounded.amax() < 0.2 * largest,
                    "a tight bound holds the term"
                );
            }
        }
    }

    #[test]
    fn the_newton_jacobian_is_held_for_its_period_and_renewed_after_a_reinitialisation() {
        // derivative_mode 1 with newton_period = 3: the Jacobian of u = Φ(u) is computed at the
        // 1st, 4th and 7th control and held in between (x̂ moves every control, so a fresh one
        // would differ); a re-initialisation of the supervisor makes the next control compute it.
        // With newton_period = 1 every control computes it: between the refreshes the u of the
        // held Jacobian differs from the fresh one's.
        let mut p = HodnnParams::recommended();
        assert_eq!(
            p.backstepping.derivative_mode,
            DerivativeMode::ModelFlowSolve
        );
        p.backstepping.newton_period = 3;
        let mut held = HodnnController::new(p.clone(), 1e-3, 15.0);
        p.backstepping.newton_period = 1;
        let mut fresh = HodnnController::new(p, 1e-3, 15.0);
        let mut inverses = vec![];
        for k in 0..7 {
            for c in [&mut held, &mut fresh] {
                c.x_hat = Vec8::from_column_slice(&[
                    0.1 * k as f64,
                    -0.05 * k as f64,
                    0.4,
                    -0.3,
                    0.1 * k as f64 + 0.02,
                    -0.05 * k as f64,
                    0.5 + 0.2 * k as f64,
                    -0.2,
                ]);
                c.reference = [[0.1 * k as f64, 0.4, 0.0, 0.0, 0.0], [0.0; 5]];
                c.u_applied = Vector2::new(0.3 * k as f64, -0.1);
            }
            let z0 = held.identifier.logistic_inputs(&held.x_hat);
            let (u_held, ..) = held.control_law(&z0);
            let (u_fresh, ..) = fresh.control_law(&z0);
            inverses.push(held.newton_inverse.expect("invertible"));
            assert_eq!(fresh.newton_age, 1, "a fresh Jacobian at every control");
            if k % 3 == 0 {
                assert_eq!(u_held, u_fresh, "control {k} computes the Jacobian");
            } else {
                assert_eq!(inverses[k], inverses[k - 1], "control {k} holds it");
                assert_ne!(
                    u_held, u_fresh,
                    "control {k}: the held Jacobian is not the fresh one"
                );
            }
        }
        assert_ne!(inverses[3], inverses[2]);
        assert_ne!(inverses[6], inverses[5]);
        held.reinitialize_from([0.2, -0.1]);
        assert_eq!(held.newton_age, 0);
        let z0 = held.identifier.logistic_inputs(&held.x_hat);
        fresh.x_hat = held.x_hat;
        fresh.reference = held.reference;
        fresh.u_applied = held.u_applied;
        assert_eq!(held.control_law(&z0).0, fresh.control_law(&z0).0);
    }
}
