//! The HODNN identifier, eqs. (4)–(5): ξ̇_i = f̂_i + ĝ_i ξ_(i+1), ξ5 = u, with
//! f̂_io = −a_io ξ_io + θ_hioᵀ z_hio and ĝ_iop = θ_giopᵀ z_giop, the regressors of Section IV
//! built from the logistic inputs z_j = s(ξ_j / κ_i). The same vector field, evaluated at the
//! observer state x̂, is the model the observer (7) predicts with and the backstepping (8)
//! differentiates along ([`Identifier::trajectory_jets`]).

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts i, o, p, k

use crate::hodnn::{HodnnController, Vec8};
use crate::jet::JetN;
use flexible_joint_common::math;
use flexible_joint_common::rk4::Stepper;
use nalgebra::{Matrix2, Vector2};

flexible_joint_common::codec_struct! {
    /// The HODNN identifier (5): its constants a_io, κ_i, its weights θ_h, θ_g (the initial ones
    /// as parameters, the adapted ones in the controller's state) and its regressor structure.
    #[derive(Clone, Debug, PartialEq)]
    pub struct Identifier {
        /// a_io of (5), rows i = 1..4 (Section IV: 15 for all).
        pub a: [[f64; 2]; 4],
        /// Input scale κ_i of the logistic regressors z = s(ξ_io/κ_i), per subvector i (Section IV:
        /// 1, i.e. none).
        pub kappa: [f64; 4],
        /// θ_h1o, θ_h3o (regressor 1) (Section IV: 0).
        pub theta_h1: [f64; 2],
        /// θ_h2o, regressor z_h2o = \[z1,z2,z3,z4,z3z4,z3²,z4²,z7,z8\] (Section IV: 0).
        pub theta_h2: [[f64; 9]; 2],
        pub theta_h3: [f64; 2],
        /// θ_h4o, regressors z_h41 = \[z1,z3,z5,z7\], z_h42 = \[z2,z4,z6,z8\] (Section IV
        /// "θf4o(0) = 0.5").
        pub theta_h4: [[f64; 4]; 2],
        /// θ_g iop: ĝ1, ĝ3, ĝ4 constant (regressor 1), ĝ2 = θ_g2 · z2 (Section IV: θg1 = θg3 = 0,
        /// θg2 = \[\[6,−5\],\[2,20\]\], θg4 = diag(60, 70)).
        pub theta_g: [[[f64; 2]; 2]; 4],
        /// Keep the motor-rate regressors z7, z8 in f̂2 (Section IV: yes). With `false` their
        /// weights are not adapted (the fit sets them to 0): the model becomes a strict-feedback
        /// chain (relative degree 4), u no longer enters x4d, and the plant's B1(x2 − x4) path is
        /// left to the robustness margin.
        pub f2_motor_rate_terms: bool,
        /// The spring deflection (not in the paper; docs/paper-notes.md D21): ĝ2 acts on
        /// ξ3 − ξ1 (f̂2 gains the term −ĝ2 ξ1), f̂4 gains the motor-side spring k4∘(ξ1 − ξ3), and
        /// the logistic inputs of the motor angles z5, z6 become those of the deflections
        /// s((ξ3o − ξ1o)/κ3). Eq. (1) depends on the angles θ1, θ5 only through θ1 − θ5 and on
        /// θ2 only through cos θ2, sin θ2: with the logistic inputs of the angles (Section IV)
        /// the model cannot follow the arm beyond the envelope it was fitted in.
        pub spring_deflection: bool,
        /// Regressors periodic in θ2 and free of θ1 (not in the paper; D22): the angle inputs
        /// z1, z2 become (1 + cos θ2)/2, (1 + sin θ2)/2, and ĝ2 = θg2 + θg2c cos θ2 +
        /// θg2cc cos² θ2 (Section IV: ĝ2 = θg2·z2).
        pub periodic_regressors: bool,
        /// The weights of cos θ2 and cos² θ2 in ĝ2 (D22).
        pub theta_g2c: [[f64; 2]; 2],
        pub theta_g2cc: [[f64; 2]; 2],
        /// k4o of the motor-side spring k4∘(ξ1 − ξ3) in f̂4 (D21).
        pub k4: [f64; 2],
        /// The link-side damping of the spring, with `spring_deflection` (D21): ĝ2 acts on
        /// (ξ3 − ξ1) + β∘ξ4 − γ∘ξ2, β = B1/K1 (the spring's damping), γ = (B1 + F1)/K1 (with the
        /// link's friction), per joint (s).
        pub beta2: [f64; 2],
        pub gamma2: [f64; 2],
        /// b4o of the link-rate term b4∘ξ2 in f̂4 (D21; eq. (1): B2/J).
        pub b4: [f64; 2],
        /// Weights θv_o of the Coriolis and centrifugal products of eq. (1)'s V(x1, x2)x2 in
        /// f̂2o, [sin ξ12·ξ21², sin ξ12·ξ21ξ22, sin ξ12·ξ22²] (D22, with `periodic_regressors`).
        pub theta_v: [[f64; 3]; 2],
        /// How the open-loop state ξ of (4)–(5) is integrated over a substep (the paper's (4)
        /// is continuous in time; docs/paper-notes.md D29: Heun's step, classical RK4 before).
        /// ξ reaches only the outputs ζ and `identifier_resyncs`: no u depends on it.
        pub integrator: Stepper,
    }
}

/// f̂_i and ĝ_i evaluated at one state, plus the logistic inputs z.
#[derive(Clone, Copy, Debug)]
pub struct ModelTerms {
    pub z: [f64; 8],
    pub f: [Vector2<f64>; 4],
    pub g: [Matrix2<f64>; 4],
}

/// The logistic function s(v) = 1/(1 + e^(−v)) in the two forms that cannot overflow,
/// 1/(1 + e^(−v)) for v ≥ 0 and e^v/(1 + e^v) below, both from e = e^(−|v|).
#[inline]
pub fn logistic(v: f64) -> f64 {
    let e = math::exp(-v.abs());
    let numerator = if v >= 0.0 { 1.0 } else { e };
    numerator / (1.0 + e)
}

#[inline]
fn sub(x: &Vec8, i: usize) -> Vector2<f64> {
    Vector2::new(x[2 * i], x[2 * i + 1])
}

impl Identifier {
    /// The network's inputs z1..z8: z_j = s(ξ_io / κ_i), j = 2i + o (the paper's); with
    /// `spring_deflection` z5, z6 = s((ξ3o − ξ1o)/κ3); with `periodic_regressors` z1 =
    /// (1 + cos ξ12)/2, z2 = (1 + sin ξ12)/2.
    #[inline]
    pub fn logistic_inputs(&self, x: &Vec8) -> [f64; 8] {
        let mut z = [0.0; 8];
        let first = if self.periodic_regressors {
            let (s, c) = math::sin_cos(x[1]);
            z[0] = 0.5 * (1.0 + c);
            z[1] = 0.5 * (1.0 + s);
            2
        } else {
            0
        };
        for j in first..8 {
            z[j] = logistic(self.input_argument(x, j) / self.kappa[j / 2]);
        }
        z
    }
    /// The argument of logistic input j before its scale: ξ_j, or the deflection ξ3o − ξ1o for
    /// z5, z6 with `spring_deflection`.
    #[inline]
    fn input_argument(&self, x: &Vec8, j: usize) -> f64 {
        if self.spring_deflection && (j == 4 || j == 5) {
            x[j] - x[j - 4]
        } else {
            x[j]
        }
    }
    /// The Coriolis regressors [s ω1², s ω1ω2, s ω2²] of f̂2 (D22), s = sin ξ12, ω = ξ2.
    /// Generic over the number type (f64 and jets).
    #[inline]
    pub fn coriolis<T: Copy + std::ops::Mul<Output = T>>(s: T, w1: T, w2: T) -> [T; 3] {
        let sw1 = s * w1;
        [sw1 * w1, sw1 * w2, s * w2 * w2]
    }
    /// ĝ2 at the inputs z: θg2·z2 (Section IV), or θg2 + θg2c c + θg2cc c², c = cos ξ12 = 2 z1 − 1
    /// (`periodic_regressors`).
    #[inline]
    pub fn g2_at(&self, z: &[f64; 8]) -> Matrix2<f64> {
        let t = &self.theta_g[1];
        if self.periodic_regressors {
            let c = 2.0 * z[0] - 1.0;
            let (tc, tcc) = (&self.theta_g2c, &self.theta_g2cc);
            Matrix2::from_fn(|o, p| t[o][p] + c * (tc[o][p] + c * tcc[o][p]))
        } else {
            Matrix2::from_fn(|o, p| t[o][p] * z[1])
        }
    }
    /// z_h2o = [z1, z2, z3, z4, z3 z4, z3², z4², z7, z8] (Section IV).
    /// Generic over the number type so the jet path ([`Identifier::terms_jet`]) builds the
    /// same regressor with the same operations.
    pub fn regressor_h2<T: Copy + std::ops::Mul<Output = T>>(z: &[T; 8]) -> [T; 9] {
        [
            z[0],
            z[1],
            z[2],
            z[3],
            z[2] * z[3],
            z[2] * z[2],
            z[3] * z[3],
            z[6],
            z[7],
        ]
    }
    /// z_h41 = [z1, z3, z5, z7], z_h42 = [z2, z4, z6, z8] (Section IV).
    #[inline]
    pub fn regressor_h4(z: &[f64; 8], o: usize) -> [f64; 4] {
        [z[o], z[2 + o], z[4 + o], z[6 + o]]
    }
    /// Regressor of ĝ_iop: z2 for i = 2, 1 otherwise (Section IV).
    #[inline]
    pub fn regressor_g(z: &[f64; 8], i: usize) -> f64 {
        if i == 1 {
            z[1]
        } else {
            1.0
        }
    }
    pub fn terms(&self, x: &Vec8) -> ModelTerms {
        self.terms_at(x, self.logistic_inputs(x))
    }
    /// [`Identifier::terms`] with the logistic inputs z = s(x/κ) already computed.
    pub(crate) fn terms_at(&self, x: &Vec8, z: [f64; 8]) -> ModelTerms {
        let zh2 = Self::regressor_h2(&z);
        let mut f = [Vector2::zeros(); 4];
        let mut g = [Matrix2::zeros(); 4];
        for o in 0..2 {
            f[0][o] = -self.a[0][o] * x[o] + self.theta_h1[o];
            f[2][o] = -self.a[2][o] * x[4 + o] + self.theta_h3[o];
            let zh4 = Self::regressor_h4(&z, o);
            let mut s4 = 0.0;
            for k in 0..4 {
                s4 += self.theta_h4[o][k] * zh4[k];
            }
            f[3][o] = -self.a[3][o] * x[6 + o] + s4;
        }
        for i in [0, 2, 3] {
            for o in 0..2 {
                for p in 0..2 {
                    g[i][(o, p)] = self.theta_g[i][o][p];
                }
            }
        }
        (f[1], g[1]) = self.link_terms(x, &z, &zh2);
        if self.spring_deflection {
            for o in 0..2 {
                f[3][o] += self.k4[o] * (x[o] - x[4 + o]) + self.b4[o] * x[2 + o];
            }
        }
        ModelTerms { z, f, g }
    }
    /// f̂2 and ĝ2 of [`Identifier::terms_at`] (the link's row of (5)).
    #[inline(always)]
    fn link_terms(&self, x: &Vec8, z: &[f64; 8], zh2: &[f64; 9]) -> (Vector2<f64>, Matrix2<f64>) {
        let mut f1 = Vector2::zeros();
        for o in 0..2 {
            let mut s2 = 0.0;
            for k in 0..9 {
                s2 += self.theta_h2[o][k] * zh2[k];
            }
            f1[o] = -self.a[1][o] * x[2 + o] + s2;
        }
        let g1 = self.g2_at(z);
        if self.periodic_regressors {
            let cor = Self::coriolis(2.0 * z[1] - 1.0, x[2], x[3]);
            for o in 0..2 {
                let v = &self.theta_v[o];
                f1[o] += v[0] * cor[0] + v[1] * cor[1] + v[2] * cor[2];
            }
        }
        if self.spring_deflection {
            let (b, c) = (&self.beta2, &self.gamma2);
            let v = Vector2::new(
                b[0] * x[6] - c[0] * x[2] - x[0],
                b[1] * x[7] - c[1] * x[3] - x[1],
            );
            f1 += g1 * v;
        }
        (f1, g1)
    }
    /// The link accelerations of [`Identifier::flow_at`] alone (its entries 2 and 3, the same
    /// bits), with z = s(x/κ) already computed.
    pub(crate) fn link_acceleration_at(&self, x: &Vec8, z: &[f64; 8]) -> Vector2<f64> {
        let (f1, g1) = self.link_terms(x, z, &Self::regressor_h2(z));
        f1 + g1 * sub(x, 2)
    }
    /// ĝ4, the input gain of (5) (constant: regressor 1): the flow's derivative in u.
    pub(crate) fn input_gain(&self) -> Matrix2<f64> {
        let t = &self.theta_g[3];
        Matrix2::new(t[0][0], t[0][1], t[1][0], t[1][1])
    }
    /// Identifier vector field (5) with the observer state in place of ξ: ẋ̂ = f̂ + ĝ x̂_(i+1).
    pub fn flow(&self, x: &Vec8, u: &Vector2<f64>) -> Vec8 {
        self.flow_at(x, self.logistic_inputs(x), u)
    }
    /// [`Identifier::flow`] with the logistic inputs z = s(x/κ) already computed.
    pub(crate) fn flow_at(&self, x: &Vec8, z: [f64; 8], u: &Vector2<f64>) -> Vec8 {
        let m = self.terms_at(x, z);
        let mut d = Vec8::zeros();
        for i in 0..4 {
            let next = if i < 3 { sub(x, i + 1) } else { *u };
            let v = m.f[i] + m.g[i] * next;
            d[2 * i] = v[0];
            d[2 * i + 1] = v[1];
        }
        d
    }
    /// Identifier terms evaluated on Taylor jets (same formulas as [`Identifier::terms`]);
    /// `z0` = [`Identifier::logistic_inputs`] at the jets' values (`x[j].c[0]`).
    pub fn terms_jet<const N: usize>(
        &self,
        x: &[JetN<N>; 8],
        z0: &[f64; 8],
    ) -> ([[JetN<N>; 2]; 4], [[[JetN<N>; 2]; 2]; 4]) {
        let mut z = [JetN::<N>::cst(0.0); 8];
        let first = if self.periodic_regressors { 2 } else { 0 };
        for j in first..8 {
            let arg = if self.spring_deflection && (j == 4 || j == 5) {
                x[j] - x[j - 4]
            } else {
                x[j]
            };
            z[j] = (arg * (1.0 / self.kappa[j / 2])).logistic_from(z0[j]);
        }
        let mut cos2 = JetN::<N>::cst(0.0);
        let mut cor = [JetN::<N>::cst(0.0); 3];
        if self.periodic_regressors {
            let (s, c) = x[1].sin_cos_from(2.0 * z0[1] - 1.0, 2.0 * z0[0] - 1.0);
            z[0] = (c + JetN::cst(1.0)) * 0.5;
            z[1] = (s + JetN::cst(1.0)) * 0.5;
            cos2 = c;
            cor = Self::coriolis(s, x[2], x[3]);
        }
        let zh2 = Self::regressor_h2(&z);
        let mut f = [[JetN::<N>::cst(0.0); 2]; 4];
        let mut g = [[[JetN::<N>::cst(0.0); 2]; 2]; 4];
        for o in 0..2 {
            f[0][o] = x[o] * (-self.a[0][o]) + JetN::<N>::cst(self.theta_h1[o]);
            let mut s2 = x[2 + o] * (-self.a[1][o]);
            for k in 0..9 {
                s2 = s2 + zh2[k] * self.theta_h2[o][k];
            }
            f[1][o] = s2;
            f[2][o] = x[4 + o] * (-self.a[2][o]) + JetN::<N>::cst(self.theta_h3[o]);
            let zh4 = [z[o], z[2 + o], z[4 + o], z[6 + o]];
            let mut s4 = x[6 + o] * (-self.a[3][o]);
            for k in 0..4 {
                s4 = s4 + zh4[k] * self.theta_h4[o][k];
            }
            f[3][o] = s4;
        }
        for i in 0..4 {
            for o in 0..2 {
                for p in 0..2 {
                    g[i][o][p] = if i != 1 {
                        JetN::<N>::cst(self.theta_g[i][o][p])
                    } else if self.periodic_regressors {
                        (cos2 * self.theta_g2cc[o][p] + JetN::cst(self.theta_g2c[o][p])) * cos2
                            + JetN::cst(self.theta_g[1][o][p])
                    } else {
                        z[1] * self.theta_g[i][o][p]
                    };
                }
            }
        }
        if self.periodic_regressors {
            for o in 0..2 {
                let v = &self.theta_v[o];
                f[1][o] = f[1][o] + cor[0] * v[0] + cor[1] * v[1] + cor[2] * v[2];
            }
        }
        if self.spring_deflection {
            let (b, c) = (&self.beta2, &self.gamma2);
            let v = [
                x[6] * b[0] - x[2] * c[0] - x[0],
                x[7] * b[1] - x[3] * c[1] - x[1],
            ];
            for o in 0..2 {
                f[1][o] = f[1][o] + g[1][o][0] * v[0] + g[1][o][1] * v[1];
                f[3][o] = f[3][o] + (x[o] - x[4 + o]) * self.k4[o] + x[2 + o] * self.b4[o];
            }
        }
        (f, g)
    }
    /// Model vector field on jets.
    fn flow_jet<const N: usize>(
        &self,
        x: &[JetN<N>; 8],
        z0: &[f64; 8],
        u: &Vector2<f64>,
    ) -> [JetN<N>; 8] {
        let (f, g) = self.terms_jet(x, z0);
        Self::flow_of_terms(x, &f, &g, u)
    }
    /// The vector field (5) from its terms f̂, ĝ at x: ẋ_i = f̂_i + ĝ_i x_(i+1), x5 = u.
    fn flow_of_terms<const N: usize>(
        x: &[JetN<N>; 8],
        f: &[[JetN<N>; 2]; 4],
        g: &[[[JetN<N>; 2]; 2]; 4],
        u: &Vector2<f64>,
    ) -> [JetN<N>; 8] {
        let mut d = [JetN::<N>::cst(0.0); 8];
        for i in 0..4 {
            for o in 0..2 {
                let (n0, n1) = if i < 3 {
                    (x[2 * i + 2], x[2 * i + 3])
                } else {
                    (JetN::<N>::cst(u[0]), JetN::<N>::cst(u[1]))
                };
                // ĝ1, ĝ3, ĝ4 are constants (regressor 1, see terms_jet).
                d[2 * i + o] = if i == 1 {
                    f[i][o] + g[i][o][0] * n0 + g[i][o][1] * n1
                } else {
                    debug_assert!(g[i][o].iter().all(JetN::is_constant), "ĝ{} moves", i + 1);
                    f[i][o]
                        + n0.times_constant(g[i][o][0].c[0])
                        + n1.times_constant(g[i][o][1].c[0])
                };
            }
        }
        d
    }
    /// Taylor expansion (orders 0..3) of the model trajectory through x with u held: exact time
    /// derivatives along the identifier flow. `z0` = [`Identifier::logistic_inputs`] at x.
    pub fn trajectory_jets(&self, x: &Vec8, z0: &[f64; 8], u: &Vector2<f64>) -> [JetN<4>; 8] {
        self.trajectory_and_terms(x, z0, u).0
    }
    /// [`Identifier::trajectory_jets`], with the model terms f̂, ĝ on the trajectory's first 3
    /// coefficients, which its last step evaluates anyway: the backstepping (8) needs f̂1 to
    /// order 3 (linear: formed by the caller from the trajectory), and f̂2, ĝ2 to order 2 only
    /// (see `HodnnController::virtual_controls`).
    ///
    /// Coefficient k + 1 of the trajectory is coefficient k of the flow, which only needs the
    /// trajectory's coefficients 0..k: each step evaluates the flow on jets truncated to k + 1
    /// coefficients. Coefficient k of every jet operation depends on coefficients 0..k alone,
    /// computed in the same order, so the result is the same to the last bit as evaluating
    /// every step at the full length, at about a third of the cost.
    #[allow(clippy::type_complexity)]
    pub(crate) fn trajectory_and_terms(
        &self,
        x: &Vec8,
        z0: &[f64; 8],
        u: &Vector2<f64>,
    ) -> ([JetN<4>; 8], [[JetN<3>; 2]; 4], [[[JetN<3>; 2]; 2]; 4]) {
        let mut xj = [JetN::<4>::cst(0.0); 8];
        for i in 0..8 {
            xj[i] = JetN::<4>::cst(x[i]);
        }
        self.taylor_step::<4, 1>(&mut xj, z0, u);
        self.taylor_step::<4, 2>(&mut xj, z0, u);
        let truncated = xj.map(|j| j.truncate::<3>());
        let (f, g) = self.terms_jet(&truncated, z0);
        let d = Self::flow_of_terms(&truncated, &f, &g, u);
        for i in 0..8 {
            xj[i].c[3] = d[i].c[2] / 3.0;
        }
        (xj, f, g)
    }
    /// One step of [`Identifier::trajectory_and_terms`]: coefficient M of the trajectory from the
    /// flow evaluated on its first M coefficients.
    #[inline]
    fn taylor_step<const N: usize, const M: usize>(
        &self,
        xj: &mut [JetN<N>; 8],
        z0: &[f64; 8],
        u: &Vector2<f64>,
    ) {
        let truncated = xj.map(|j| j.truncate::<M>());
        let d = self.flow_jet(&truncated, z0, u);
        for i in 0..8 {
            xj[i].c[M] = d[i].c[M - 1] / M as f64;
        }
    }
}

impl HodnnController {
    /// The identifier (5) over one sample with the held u, open loop (RK4); re-synchronized
    /// to x̂ if ξ leaves every sensible range.
    pub(crate) fn identifier_predict(&mut self, h: f64) {
        let u = self.u_applied;
        let id = &self.identifier;
        self.xi = id.integrator.step(&self.xi, h, |x, _| id.flow(x, &u));
        if !self.xi.iter().all(|v| v.is_finite() && v.abs() < 1e12) {
            self.xi = self.x_hat;
            self.xi_resets += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hodnn::HodnnParams;

    #[test]
    fn regressors_are_those_of_section_iv() {
        let z: [f64; 8] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8];
        let h2 = Identifier::regressor_h2(&z);
        let expected = [
            0.1,
            0.2,
            0.3,
            0.4,
            0.3 * 0.4,
            0.3 * 0.3,
            0.4 * 0.4,
            0.7,
            0.8,
        ];
        for k in 0..9 {
            assert!((h2[k] - expected[k]).abs() < 1e-15, "z_h2 entry {k}");
        }
        assert_eq!(Identifier::regressor_h4(&z, 0), [0.1, 0.3, 0.5, 0.7]);
        assert_eq!(Identifier::regressor_h4(&z, 1), [0.2, 0.4, 0.6, 0.8]);
        assert_eq!(Identifier::regressor_g(&z, 1), 0.2); // z_g2op = z2
        for i in [0, 2, 3] {
            assert_eq!(Identifier::regressor_g(&z, i), 1.0);
        }
        // z_j = s(ξ/κ): s(0) = 1/2, s(κ ln 3) = 3/4, symmetric, no overflow far out (Section
        // IV's structure, the default's scales).
        let mut id = HodnnParams::paper().identifier;
        id.kappa = HodnnParams::recommended().identifier.kappa;
        let mut x = Vec8::zeros();
        x[6] = 4.0 * math::ln(3.0);
        x[7] = -1e6;
        let zs = id.logistic_inputs(&x);
        assert_eq!(zs[0], 0.5);
        assert!((zs[6] - 0.75).abs() < 1e-15);
        assert_eq!(zs[7], 0.0);
        // The jets of the model trajectory through that far-out state stay finite.
        let xj = id.trajectory_jets(&x, &zs, &Vector2::new(15.0, -15.0));
        assert!(xj.iter().all(|j| j.c.iter().all(|c| c.is_finite())));
        let (f, g) = id.terms_jet(&xj, &zs);
        assert!(f
            .iter()
            .flatten()
            .all(|j| j.c.iter().all(|c| c.is_finite())));
        assert!(g
            .iter()
            .flatten()
            .flatten()
            .all(|j| j.c.iter().all(|c| c.is_finite())));
    }
}

#[cfg(test)]
mod structured_tests {
    use super::*;
    use crate::hodnn::HodnnParams;

    #[test]
    fn the_default_model_is_free_of_theta1_periodic_in_theta2_and_acts_on_the_deflection() {
        // D21, D22: shifting θ1 and θ5 together, or θ2 and θ6 by a whole turn, changes nothing
        // in the model's flow; the angle inputs follow cos θ2, sin θ2; the deflection inputs
        // θm − θ.
        let id = HodnnParams::recommended().identifier;
        assert!(id.spring_deflection && id.periodic_regressors);
        let x = Vec8::from_column_slice(&[0.3, -0.8, 1.1, -0.4, 1.0, -0.2, 2.0, -1.5]);
        let u = Vector2::new(0.7, -0.3);
        let f = id.flow(&x, &u);
        let mut turned = x;
        turned[0] += 4.0 * std::f64::consts::PI; // two turns of θ1, and its motor with it
        turned[4] += 4.0 * std::f64::consts::PI;
        turned[1] += 2.0 * std::f64::consts::PI; // one turn of θ2 and its motor
        turned[5] += 2.0 * std::f64::consts::PI;
        let g = id.flow(&turned, &u);
        assert!((f - g).amax() < 1e-9 * f.amax(), "{f} {g}");
        let z = id.logistic_inputs(&x);
        assert!((z[0] - 0.5 * (1.0 + math::cos(-0.8))).abs() < 1e-15);
        assert!((z[1] - 0.5 * (1.0 + math::sin(-0.8))).abs() < 1e-15);
        assert!((z[4] - logistic((1.0 - 0.3) / id.kappa[2])).abs() < 1e-15);
        // The same model with the Section IV structure is not invariant: the test can fail.
        let mut plain = id.clone();
        plain.spring_deflection = false;
        plain.periodic_regressors = false;
        let (f, g) = (plain.flow(&x, &u), plain.flow(&turned, &u));
        assert!((f - g).amax() > 1e-3 * f.amax());
        // The jets of the trajectory agree with the flow at their first coefficient.
        let xj = id.trajectory_jets(&x, &id.logistic_inputs(&x), &u);
        let flow = id.flow(&x, &u);
        for i in 0..8 {
            assert!((xj[i].c[1] - flow[i]).abs() < 1e-12 * (1.0 + flow[i].abs()));
        }
    }
}
