//! Output-feedback backstepping HODNN controller of Chatlatanagulchai & Meckl,
//! "Backstepping High-Order Differential Neural Network Control of Flexible-Joint
//! Manipulator": identifier (4)-(5), observer (7), backstepping (8), adaptation (9).
//!
//! Plain Rust and nalgebra, no globals, no heap allocation in [`HodnnController::sample`].
//! State ordering everywhere: `x = [x11, x12, x21, x22, x31, x32, x41, x42]` (x1 link angles,
//! x2 link rates, x3 motor angles, x4 motor rates). The reference θd and its derivatives come
//! from the caller ([`super::controller::SampledController`] generates them); the saturation
//! limit is the caller's too.
//!
//! Written first as a standalone study (docs/controller-study.md), where every deviation from
//! Section IV was measured; `HodnnParams::recommended()` is the configuration it chose and
//! `HodnnParams::paper()` is Section IV as printed.
//!
//! Map of the paper's symbols:
//! - ξ̇_i = f̂_i + ĝ_i ξ_(i+1), f̂_io = −a_io ξ_io + θ_hioᵀ z_hio, ĝ_iop = θ_giopᵀ z_giop (eq. 5):
//!   [`Identifier::terms`], weights in [`Identifier`], regressors `regressor_h2/h4/g`.
//! - Ĥ (eq. 6), [∂Ĥ/∂x̂] and the observer (7): [`Identifier::output_derivative_map`],
//!   [`Identifier::output_derivative_jacobian`] (analytic; block solve in
//!   `solve_output_derivative_system`), `HodnnController::observer_predict`/`observer_correct`.
//! - e_i = x̂_i − x_id, x_(i+1)d and u of (8): `HodnnController::virtual_controls`, `control_law`.
//! - Smooth VSC u_(i+1)dvsc = K_ioᵀ φ̄_io (8): `HodnnController::vsc_jet`.
//! - Adaptation laws (9) for K, θ_h, θ_g: `HodnnController::adaptation`.
//! - ẋ_id (derivatives of the virtual controls) are exact time derivatives along the identifier
//!   flow, computed with truncated Taylor series ([`JetN`]), each quantity on as many
//!   coefficients as u needs of it.
//!
//! Cost: about 1.3 µs per sample (docs/performance.md); no step of a sample allocates.

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts i, o, p, k

use nalgebra::{Matrix2, Matrix4, SMatrix, SVector, Vector2, Vector4};

pub type Vec8 = SVector<f64, 8>;
pub type Mat8 = SMatrix<f64, 8, 8>;

/// How the observer (7) is discretised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObserverMode {
    /// Paper eq. (7) literally: x̂̇ = model + [∂Ĥ/∂x̂]⁻¹ ε⁻¹ L (y − x̂1), integrated with RK4
    /// over each sample with y and u held, gains from `observer_l`, `observer_eta`.
    Continuous,
    /// Predict with the model over the sample (RK4, u held), then correct at the sample in
    /// output-derivative coordinates ζ = Ĥ(x̂): Δx̂ = [∂Ĥ/∂x̂]⁻¹ K (y − x̂1), K placing the
    /// discrete poles of the per-joint 4-integrator chain at exp(−p·dt), p = `observer_poles`.
    Sampled,
}

/// Cross-coupling term of step i of (8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CrossTerm {
    /// Paper: g_(i−1)U e_(i−1) with the bound matrices `g_upper`.
    PaperBound,
    /// Standard backstepping: ĝ_(i−1)ᵀ e_(i−1).
    ModelTranspose,
    /// No cross term: triangular error dynamics ė_i = −c_i e_i + ĝ_i e_(i+1) (poles at −c_i).
    None,
}

/// How the virtual-control derivatives ẋ_(i)d of (8) are obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DerivativeMode {
    /// Exact time derivative along the identifier model flow (and the reference filter),
    /// by Taylor-mode differentiation ([`Jet`]); u in the flow = previous sample's u.
    ModelFlowPrevU,
    /// As above, but the algebraic loop u = Φ(u) (u enters x4d through ∂f̂2/∂x4, relative
    /// degree 3) is solved by one Newton step.
    ModelFlowSolve,
}

/// Every tunable of the controller. `HodnnParams::paper()` is Section IV literally.
#[derive(Clone, Debug, PartialEq)]
pub struct HodnnParams {
    /// Sampling period (paper: 1 ms).
    pub dt: f64,
    /// a_io of (5), rows i = 1..4 (paper: 15 for all).
    pub a: [[f64; 2]; 4],
    /// Input scale κ_i of the logistic regressors z = s(ξ_io/κ_i), per subvector i (paper: 1).
    pub logistic_scale: [f64; 4],
    /// θ_h1o, θ_h3o (regressor 1) (paper 0).
    pub theta_h1: [f64; 2],
    pub theta_h3: [f64; 2],
    /// θ_h2o, regressor z_h2o = \[z1,z2,z3,z4,z3z4,z3²,z4²,z7,z8\] (paper 0).
    pub theta_h2: [[f64; 9]; 2],
    /// θ_h4o, regressors z_h41 = \[z1,z3,z5,z7\], z_h42 = \[z2,z4,z6,z8\] (paper "θf4o(0) = 0.5").
    pub theta_h4: [[f64; 4]; 2],
    /// θ_g iop: ĝ1, ĝ3, ĝ4 constant (regressor 1), ĝ2 = θ_g2 · z2 (paper: θg1 = θg3 = 0,
    /// θg2 = \[\[6,−5\],\[2,20\]\], θg4 = diag(60, 70)).
    pub theta_g: [[[f64; 2]; 2]; 4],
    /// Keep the motor-rate regressors z7, z8 in f̂2 (paper: yes). With `false` their weights
    /// are held at 0: the model becomes a strict-feedback chain (relative degree 4), u no
    /// longer enters x4d, and the plant's B1(x2 − x4) path is left to the robustness margin.
    pub f2_motor_rate_terms: bool,
    /// Adapt θ_h1, θ_h3, θ_g1, θ_g3 (paper: yes, all weights adapt).
    pub adapt_kinematic_rows: bool,
    /// Observer discretisation and gains (paper: Continuous, l = (113,3332,9220,6000), η = 0.1).
    pub observer_mode: ObserverMode,
    pub observer_l: [f64; 4],
    pub observer_eta: f64,
    /// Continuous poles (rad/s) of the per-joint output-derivative chain, Sampled mode.
    pub observer_poles: [f64; 4],
    /// Backstepping gains c_i of (8) (paper 50 each) and VSC widths μ_i (paper 0.1).
    pub c: [f64; 4],
    pub mu: [f64; 4],
    /// g_(i)U bounds used in the cross term (paper: g1U = g3U = I, g2U = \[\[4,8\],\[8,30\]\]).
    pub g_upper: [[[f64; 2]; 2]; 3],
    pub cross_term: CrossTerm,
    pub derivative_mode: DerivativeMode,
    /// Step of central differences for the Ĥ Jacobian (state units); 0 = the analytic
    /// Jacobian (default).
    pub jac_step: f64,
    /// Smooth VSC of (8) on/off, and an upper bound on every adaptive K entry (paper: on, ∞).
    pub vsc_enabled: bool,
    pub k_max: f64,
    /// Adaptation laws (9): Γ and σ (paper Γk = 10, σk = 1, Γh = 10, σh = 1, Γg = 0.01, σg = 0).
    pub gamma_k: f64,
    pub sigma_k: f64,
    pub gamma_h: f64,
    pub sigma_h: f64,
    pub gamma_g: f64,
    pub sigma_g: f64,
    /// Leakage σ(θ − θ(0)) instead of σθ (paper: σθ).
    pub leak_to_initial: bool,
    /// Projection of ĝ2, ĝ4 weights: each entry within ±frac·|θ(0)| of θ(0) (entries with
    /// θ(0) = 0 within ±frac·max|θ(0)|), and det ≥ det_ratio·det(θ(0)). None = paper (none).
    pub g_projection: Option<(f64, f64)>,
    /// Adaptation paused while max|e1| < this (rad); 0 = never paused (paper).
    pub adapt_deadband: f64,
    /// Time constant τj (s) of a critically damped 2nd-order filter applied to the reference
    /// jerk θ⃛d (and hence snap) used in the x4d and u feed-forward; θd, θ̇d, θ̈d stay exact.
    /// 0 = exact jets (the square-wave edges then demand an impulsive motor velocity).
    pub ref_jerk_tau: f64,
    /// Time constant (s) of a first-order low-pass on the saturated u; 0 = off (paper).
    pub u_filter_tau: f64,
    /// Saturation limit (paper ±15).
    pub u_max: f64,
    /// Start the observer and the identifier at x̂1(0) = ξ1(0) = y(0), the first measurement
    /// (paper: all initial values zero, x̂(0) = 0; identical when the arm starts at θ = 0).
    pub observer_init_from_y: bool,
    /// Recompute the observer's Jacobian ∂Ĥ/∂x̂ every this many samples (1 = every sample, as
    /// eq. (7) says; larger values trade accuracy of the correction for speed).
    pub jacobian_period: u64,
}

impl HodnnParams {
    /// Section IV exactly (derivatives of the virtual controls: exact along the model flow,
    /// the paper does not say how they are formed).
    pub fn paper() -> Self {
        HodnnParams {
            dt: 1e-3,
            a: [[15.0; 2]; 4],
            logistic_scale: [1.0; 4],
            theta_h1: [0.0; 2],
            theta_h3: [0.0; 2],
            theta_h2: [[0.0; 9]; 2],
            theta_h4: [[0.5; 4]; 2],
            theta_g: [
                [[0.0, 0.0], [0.0, 0.0]],
                [[6.0, -5.0], [2.0, 20.0]],
                [[0.0, 0.0], [0.0, 0.0]],
                [[60.0, 0.0], [0.0, 70.0]],
            ],
            f2_motor_rate_terms: true,
            adapt_kinematic_rows: true,
            observer_mode: ObserverMode::Continuous,
            observer_l: [113.0, 3332.0, 9220.0, 6000.0],
            observer_eta: 0.1,
            observer_poles: [100.0; 4],
            c: [50.0; 4],
            mu: [0.1; 4],
            g_upper: [
                [[1.0, 0.0], [0.0, 1.0]],
                [[4.0, 8.0], [8.0, 30.0]],
                [[1.0, 0.0], [0.0, 1.0]],
            ],
            cross_term: CrossTerm::PaperBound,
            derivative_mode: DerivativeMode::ModelFlowPrevU,
            jac_step: 0.0,
            vsc_enabled: true,
            k_max: f64::INFINITY,
            gamma_k: 10.0,
            sigma_k: 1.0,
            gamma_h: 10.0,
            sigma_h: 1.0,
            gamma_g: 0.01,
            sigma_g: 0.0,
            leak_to_initial: false,
            g_projection: None,
            adapt_deadband: 0.0,
            u_filter_tau: 0.0,
            ref_jerk_tau: 0.0,
            u_max: 15.0,
            observer_init_from_y: false,
            jacobian_period: 1,
        }
    }
}

impl HodnnParams {
    /// The configuration recommended by this study (REPORT.md): Section IV values except the
    /// named deviations, each marked `DEV` below. The identifier numbers come from
    /// `fit::fit_identifier_opts(p, 4000, 7, 1.3, false)` (least squares on the nominal plant
    /// with M, V scaled by 1.3; θh(0) left at the paper's 0).
    pub fn recommended() -> Self {
        let mut p = HodnnParams::paper();
        // DEV kinematic rows: the plant has ẋ1 = x2, ẋ3 = x4 exactly.
        p.a[0] = [0.0; 2];
        p.a[2] = [0.0; 2];
        p.theta_g[0] = [[1.0, 0.0], [0.0, 1.0]];
        p.theta_g[2] = [[1.0, 0.0], [0.0, 1.0]];
        p.adapt_kinematic_rows = false;
        // DEV a_io of rows 2, 4 and θg2(0), θg4(0) fitted (paper: 15; [[6,−5],[2,20]]; diag(60,70)).
        p.a[1] = [0.2093469148119581, 1.4348993723301808];
        p.a[3] = [3.452623238694103, 4.286702584535317];
        p.theta_g[1] = [
            [3.1920168970337897, -5.3750290658283335],
            [-5.482289863578892, 28.095748300213284],
        ];
        p.theta_g[3] = [[58.8235294117647, 0.0], [0.0, 71.42857142857143]];
        p.theta_h4 = [[0.0; 4]; 2];
        // DEV logistic input scale (paper 1).
        p.logistic_scale = [2.0, 2.0, 4.0, 4.0];
        // DEV sampled observer with pole placement of the output-derivative chain.
        p.observer_mode = ObserverMode::Sampled;
        p.observer_poles = [150.0, 180.0, 210.0, 240.0];
        // DEV backstepping gains per step (paper 50 each).
        p.c = [12.0, 6.0, 12.0, 4.0];
        // DEV smooth VSC off (paper on, K unbounded).
        p.vsc_enabled = false;
        // DEV σg from the paper's own rule σ ≥ min(2c_i)/Γ = 8/0.01, leaking toward θ(0).
        p.sigma_g = 800.0;
        p.leak_to_initial = true;
        // DEV reference jerk feed-forward smoothed (paper: not specified).
        p.ref_jerk_tau = 0.02;
        // DEV the observer starts at the first measurement (paper: x̂(0) = 0).
        p.observer_init_from_y = true;
        p
    }
}

/// HODNN identifier (5): weights and evaluation of f̂_i, ĝ_i.
#[derive(Clone, Debug, PartialEq)]
pub struct Identifier {
    pub a: [[f64; 2]; 4],
    pub kappa: [f64; 4],
    pub theta_h1: [f64; 2],
    pub theta_h2: [[f64; 9]; 2],
    pub theta_h3: [f64; 2],
    pub theta_h4: [[f64; 4]; 2],
    pub theta_g: [[[f64; 2]; 2]; 4],
}

/// f̂_i and ĝ_i evaluated at one state, plus the logistic inputs z.
#[derive(Clone, Copy, Debug)]
pub struct ModelTerms {
    pub z: [f64; 8],
    pub f: [Vector2<f64>; 4],
    pub g: [Matrix2<f64>; 4],
}

/// The logistic function s(v) = 1/(1 + e^(−v)) in the two forms that cannot overflow.
#[inline]
pub fn logistic(v: f64) -> f64 {
    if v >= 0.0 {
        1.0 / (1.0 + (-v).exp())
    } else {
        let e = v.exp();
        e / (1.0 + e)
    }
}

#[inline]
fn sub(x: &Vec8, i: usize) -> Vector2<f64> {
    Vector2::new(x[2 * i], x[2 * i + 1])
}

impl Identifier {
    pub fn from_params(p: &HodnnParams) -> Self {
        Identifier {
            a: p.a,
            kappa: p.logistic_scale,
            theta_h1: p.theta_h1,
            theta_h2: p.theta_h2,
            theta_h3: p.theta_h3,
            theta_h4: p.theta_h4,
            theta_g: p.theta_g,
        }
    }
    /// z_j = s(ξ_io / κ_i), j = 2i + o (the paper's z1..z8).
    #[inline]
    pub fn logistic_inputs(&self, x: &Vec8) -> [f64; 8] {
        let mut z = [0.0; 8];
        for j in 0..8 {
            z[j] = logistic(x[j] / self.kappa[j / 2]);
        }
        z
    }
    /// z_h2o = [z1, z2, z3, z4, z3 z4, z3², z4², z7, z8] (Section IV).
    #[inline]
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
    fn terms_at(&self, x: &Vec8, z: [f64; 8]) -> ModelTerms {
        let zh2 = Self::regressor_h2(&z);
        let mut f = [Vector2::zeros(); 4];
        let mut g = [Matrix2::zeros(); 4];
        for o in 0..2 {
            f[0][o] = -self.a[0][o] * x[o] + self.theta_h1[o];
            let mut s2 = 0.0;
            for k in 0..9 {
                s2 += self.theta_h2[o][k] * zh2[k];
            }
            f[1][o] = -self.a[1][o] * x[2 + o] + s2;
            f[2][o] = -self.a[2][o] * x[4 + o] + self.theta_h3[o];
            let zh4 = Self::regressor_h4(&z, o);
            let mut s4 = 0.0;
            for k in 0..4 {
                s4 += self.theta_h4[o][k] * zh4[k];
            }
            f[3][o] = -self.a[3][o] * x[6 + o] + s4;
        }
        for i in 0..4 {
            let r = Self::regressor_g(&z, i);
            for o in 0..2 {
                for p in 0..2 {
                    g[i][(o, p)] = self.theta_g[i][o][p] * r;
                }
            }
        }
        ModelTerms { z, f, g }
    }
    /// Identifier vector field (5) with the observer state in place of ξ: ẋ̂ = f̂ + ĝ x̂_(i+1).
    pub fn flow(&self, x: &Vec8, u: &Vector2<f64>) -> Vec8 {
        self.flow_at(x, self.logistic_inputs(x), u)
    }
    /// [`Identifier::flow`] with the logistic inputs z = s(x/κ) already computed.
    fn flow_at(&self, x: &Vec8, z: [f64; 8], u: &Vector2<f64>) -> Vec8 {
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
        for j in 0..8 {
            z[j] = (x[j] * (1.0 / self.kappa[j / 2])).logistic_from(z0[j]);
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
                    g[i][o][p] = if i == 1 {
                        z[1] * self.theta_g[i][o][p]
                    } else {
                        JetN::<N>::cst(self.theta_g[i][o][p])
                    };
                }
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
                d[2 * i + o] = f[i][o] + g[i][o][0] * n0 + g[i][o][1] * n1;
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
    /// (see [`HodnnController::virtual_controls`]).
    ///
    /// Coefficient k + 1 of the trajectory is coefficient k of the flow, which only needs the
    /// trajectory's coefficients 0..k: each step evaluates the flow on jets truncated to k + 1
    /// coefficients. Coefficient k of every jet operation depends on coefficients 0..k alone,
    /// computed in the same order, so the result is the same to the last bit as evaluating
    /// every step at the full length, at about a third of the cost.
    #[allow(clippy::type_complexity)]
    fn trajectory_and_terms(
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
    /// Output-derivative map Ĥ of (6): per joint [ζ, ζ̇, ζ̈, ζ⃛] for fixed u, ordered
    /// [ζ1, ζ̇1, ζ̈1, ζ⃛1, ζ2, ζ̇2, ζ̈2, ζ⃛2] (exact, from the trajectory jets).
    pub fn output_derivative_map(&self, x: &Vec8, u: &Vector2<f64>) -> Vec8 {
        // Orders 0..3 are all Ĥ needs: jets of 4 coefficients (cheaper than the 5 of the
        // virtual controls).
        let xj = self.trajectory_jets(x, &self.logistic_inputs(x), u);
        let mut z = Vec8::zeros();
        for o in 0..2 {
            z[4 * o] = xj[o].c[0];
            z[4 * o + 1] = xj[o].c[1];
            z[4 * o + 2] = 2.0 * xj[o].c[2];
            z[4 * o + 3] = 6.0 * xj[o].c[3];
        }
        z
    }
    /// Jacobian ∂Ĥ/∂x̂ of the observer (7): analytic ([`Identifier::output_derivative_jacobian`])
    /// when `step` is 0, central differences of the exact map with that step otherwise.
    pub fn observer_jacobian(&self, x: &Vec8, u: &Vector2<f64>, step: f64) -> Mat8 {
        if step > 0.0 {
            self.output_derivative_jacobian_fd(x, u, step)
        } else {
            self.output_derivative_jacobian(x, u)
        }
    }
    /// Jacobian ∂Ĥ/∂x̂ of the output-derivative map (6), analytic, for any weights.
    ///
    /// With F the model flow (5) (u held), per joint o: ζ = x1o, ζ̇ = F1o,
    /// ζ̈ = −a1o ζ̇ + Σp θg1op F2p and ζ⃛ = −a1o ζ̈ + Σp θg1op Ḟ2p, Ḟ2p = ∇F2p·F (ĝ1 and ĝ3
    /// are constant, f̂1 and f̂3 linear, so the kinematic rows are exact). The rows then need
    /// the flow's Jacobian A = ∂F/∂x and ∂Ḟ2p/∂x = (∇²F2p) F + Aᵀ ∇F2p, whose Hessian has the
    /// few entries of the Section IV regressor z_h2 and of ĝ2 = θg2·z2, with z_j = s(x_j/κ):
    /// z' = s(1 − s)/κ, z'' = s(1 − s)(1 − 2s)/κ².
    pub fn output_derivative_jacobian(&self, x: &Vec8, u: &Vector2<f64>) -> Mat8 {
        let z = self.logistic_inputs(x);
        let mut dz = [0.0; 8];
        let mut ddz = [0.0; 8];
        for j in 0..8 {
            let inv = 1.0 / self.kappa[j / 2];
            let slope = z[j] * (1.0 - z[j]);
            dz[j] = slope * inv;
            ddz[j] = slope * (1.0 - 2.0 * z[j]) * inv * inv;
        }
        let flow = self.flow_at(x, z, u);
        // A = ∂F/∂x.
        let mut a = Mat8::zeros();
        for o in 0..2 {
            a[(o, o)] = -self.a[0][o];
            a[(4 + o, 4 + o)] = -self.a[2][o];
            for p in 0..2 {
                a[(o, 2 + p)] = self.theta_g[0][o][p];
                a[(4 + o, 6 + p)] = self.theta_g[2][o][p];
            }
            // F4o = −a4o x4o + θh4oᵀ [z_o, z_(2+o), z_(4+o), z_(6+o)] + θg4 u
            a[(6 + o, 6 + o)] = -self.a[3][o];
            for k in 0..4 {
                let j = 2 * k + o;
                a[(6 + o, j)] += self.theta_h4[o][k] * dz[j];
            }
            // F2o = −a2o x2o + θh2oᵀ [z1, z2, z3, z4, z3z4, z3², z4², z7, z8] + z2 θg2o x3
            let w = &self.theta_h2[o];
            let tg = self.theta_g[1][o];
            let g_x3 = tg[0] * x[4] + tg[1] * x[5];
            a[(2 + o, 0)] = w[0] * dz[0];
            a[(2 + o, 1)] = (w[1] + g_x3) * dz[1];
            a[(2 + o, 2)] = (w[2] + w[4] * z[3] + 2.0 * w[5] * z[2]) * dz[2];
            a[(2 + o, 3)] = (w[3] + w[4] * z[2] + 2.0 * w[6] * z[3]) * dz[3];
            a[(2 + o, 2 + o)] -= self.a[1][o];
            a[(2 + o, 4)] = z[1] * tg[0];
            a[(2 + o, 5)] = z[1] * tg[1];
            a[(2 + o, 6)] = w[7] * dz[6];
            a[(2 + o, 7)] = w[8] * dz[7];
        }
        // ∂Ḟ2p/∂x = (∇²F2p) F + Aᵀ ∇F2p.
        let mut d_f2_dot = [Vec8::zeros(); 2];
        for p in 0..2 {
            let w = &self.theta_h2[p];
            let tg = self.theta_g[1][p];
            let g_x3 = tg[0] * x[4] + tg[1] * x[5];
            let mut hess = Mat8::zeros();
            hess[(0, 0)] = w[0] * ddz[0];
            hess[(1, 1)] = (w[1] + g_x3) * ddz[1];
            hess[(1, 4)] = dz[1] * tg[0];
            hess[(1, 5)] = dz[1] * tg[1];
            hess[(4, 1)] = hess[(1, 4)];
            hess[(5, 1)] = hess[(1, 5)];
            hess[(2, 2)] =
                (w[2] + w[4] * z[3] + 2.0 * w[5] * z[2]) * ddz[2] + 2.0 * w[5] * dz[2] * dz[2];
            hess[(3, 3)] =
                (w[3] + w[4] * z[2] + 2.0 * w[6] * z[3]) * ddz[3] + 2.0 * w[6] * dz[3] * dz[3];
            hess[(2, 3)] = w[4] * dz[2] * dz[3];
            hess[(3, 2)] = hess[(2, 3)];
            hess[(6, 6)] = w[7] * ddz[6];
            hess[(7, 7)] = w[8] * ddz[7];
            d_f2_dot[p] = hess * flow + a.tr_mul(&a.row(2 + p).transpose());
        }
        let mut j = Mat8::zeros();
        for o in 0..2 {
            let a1 = self.a[0][o];
            let g1 = self.theta_g[0][o];
            let r1 = a.row(o).transpose();
            let r2 = r1 * -a1 + a.row(2).transpose() * g1[0] + a.row(3).transpose() * g1[1];
            let r3 = r2 * -a1 + d_f2_dot[0] * g1[0] + d_f2_dot[1] * g1[1];
            j[(4 * o, o)] = 1.0;
            j.set_row(4 * o + 1, &r1.transpose());
            j.set_row(4 * o + 2, &r2.transpose());
            j.set_row(4 * o + 3, &r3.transpose());
        }
        j
    }
    /// Jacobian ∂Ĥ/∂x̂ by central differences of the exact map, step hj (the cross-check of
    /// the analytic [`Identifier::output_derivative_jacobian`]).
    pub fn output_derivative_jacobian_fd(&self, x: &Vec8, u: &Vector2<f64>, hj: f64) -> Mat8 {
        let mut j = Mat8::zeros();
        for c in 0..8 {
            let mut xp = *x;
            let mut xm = *x;
            xp[c] += hj;
            xm[c] -= hj;
            let col = (self.output_derivative_map(&xp, u) - self.output_derivative_map(&xm, u))
                / (2.0 * hj);
            j.set_column(c, &col);
        }
        j
    }
}

/// Number of Taylor coefficients carried by a [`Jet`].
pub const JN: usize = 5;

/// The reference jet θd … θd⁽⁴⁾ (orders 0..4), the longest the backstepping of (8) needs: the
/// virtual controls then work on 4, 3, 2 and 1 coefficients.
pub type Jet = JetN<JN>;

/// Truncated Taylor series in time, c_k = f^(k)(t)/k!, k = 0..N−1. Used to take the exact
/// derivatives ẋ_id of the virtual controls along the model flow (no finite differences).
#[derive(Clone, Copy, Debug)]
pub struct JetN<const N: usize> {
    pub c: [f64; N],
}

impl<const N: usize> JetN<N> {
    pub fn cst(v: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = v;
        JetN { c }
    }
    /// The first M coefficients (M ≤ N; a longer jet is padded with zeros).
    #[inline]
    pub fn truncate<const M: usize>(self) -> JetN<M> {
        let mut c = [0.0; M];
        let n = M.min(N);
        c[..n].copy_from_slice(&self.c[..n]);
        JetN { c }
    }
    /// The time derivative, truncated to the M (< N) coefficients it holds exactly.
    #[inline]
    pub fn derivative<const M: usize>(self) -> JetN<M> {
        debug_assert!(
            M < N,
            "a derivative of {N} coefficients holds {} exactly",
            N - 1
        );
        let mut c = [0.0; M];
        for k in 0..M.min(N - 1) {
            c[k] = (k + 1) as f64 * self.c[k + 1];
        }
        JetN { c }
    }
    /// The logistic s(v) of this jet v, given its value s(`v.c[0]`) (no exponential): from
    /// s' = w v', w = s(1 − s), coefficient k ≥ 1 is (1/k) Σ_(j=1..k) j v_j w_(k−j), and
    /// w_k = s_k − Σ_(i=0..k) s_i s_(k−i).
    #[inline]
    pub fn logistic_from(self, value: f64) -> Self {
        let mut s = [0.0; N];
        let mut w = [0.0; N];
        s[0] = value;
        w[0] = value * (1.0 - value);
        for k in 1..N {
            let mut acc = 0.0;
            for j in 1..=k {
                acc += j as f64 * self.c[j] * w[k - j];
            }
            s[k] = acc / k as f64;
            let mut square = 0.0;
            for i in 0..=k {
                square += s[i] * s[k - i];
            }
            w[k] = s[k] - square;
        }
        JetN { c: s }
    }
    pub fn atan(self) -> Self {
        let w = Self::cst(1.0) / (Self::cst(1.0) + self * self);
        let mut d = [0.0; N];
        d[0] = self.c[0].atan();
        for k in 1..N {
            let mut s = 0.0;
            for j in 1..=k {
                s += j as f64 * self.c[j] * w.c[k - j];
            }
            d[k] = s / k as f64;
        }
        JetN { c: d }
    }
}

impl<const N: usize> std::ops::Add for JetN<N> {
    type Output = JetN<N>;
    fn add(self, o: JetN<N>) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] += o.c[k];
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Sub for JetN<N> {
    type Output = JetN<N>;
    fn sub(self, o: JetN<N>) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] -= o.c[k];
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Neg for JetN<N> {
    type Output = JetN<N>;
    fn neg(self) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] = -c[k];
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Mul<f64> for JetN<N> {
    type Output = JetN<N>;
    fn mul(self, s: f64) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] *= s;
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Mul for JetN<N> {
    type Output = JetN<N>;
    fn mul(self, o: JetN<N>) -> JetN<N> {
        let mut c = [0.0; N];
        for k in 0..N {
            for i in 0..=k {
                c[k] += self.c[i] * o.c[k - i];
            }
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Div for JetN<N> {
    type Output = JetN<N>;
    fn div(self, b: JetN<N>) -> JetN<N> {
        let mut q = [0.0; N];
        for k in 0..N {
            let mut s = self.c[k];
            for i in 1..=k {
                s -= b.c[i] * q[k - i];
            }
            q[k] = s / b.c[0];
        }
        JetN { c: q }
    }
}

/// 2-vector of jets.
type J2<const N: usize> = [JetN<N>; 2];
/// 2×2 matrix of jets, row-major.
type JM<const N: usize> = [[JetN<N>; 2]; 2];

fn jm_vec<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    [
        m[0][0] * v[0] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][1] * v[1],
    ]
}
fn jm_t_vec<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    [
        m[0][0] * v[0] + m[1][0] * v[1],
        m[0][1] * v[0] + m[1][1] * v[1],
    ]
}
/// −m⁻¹ v (NaN if m is singular at order 0).
fn jm_neg_solve<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if det.c[0] == 0.0 || !det.c[0].is_finite() {
        return [JetN::cst(f64::NAN); 2];
    }
    let a = (m[1][1] * v[0] - m[0][1] * v[1]) / det;
    let b = (m[0][0] * v[1] - m[1][0] * v[0]) / det;
    [-a, -b]
}
fn j2_truncate<const N: usize, const M: usize>(v: &J2<N>) -> J2<M> {
    [v[0].truncate(), v[1].truncate()]
}
/// The values (order 0) of a 2-vector of jets.
fn j2_value<const N: usize>(v: &J2<N>) -> [f64; 2] {
    [v[0].c[0], v[1].c[0]]
}
fn jm_truncate<const N: usize, const M: usize>(m: &JM<N>) -> JM<M> {
    [j2_truncate(&m[0]), j2_truncate(&m[1])]
}

/// Backstepping of (8) at one sample: virtual controls x2d, x3d, x4d, u (`xd[0..4]`) and
/// the errors e1..e4 (`e[0..4]`), per joint.
#[derive(Clone, Copy, Debug)]
struct Chain {
    xd: [[f64; 2]; 4],
    e: [[f64; 2]; 4],
    /// ∂x4d/∂u_flow: how x4d moves with the u held in the model flow (see
    /// [`HodnnController::chain_at`]).
    x4d_du: Matrix2<f64>,
}

/// Diagnostics of the last sample (for studies; not needed by a caller).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diagnostics {
    /// e_i = x̂_i − x_id, i = 1..4.
    pub e: [[f64; 2]; 4],
    /// x2d, x3d, x4d, u (unsaturated).
    pub virtual_controls: [[f64; 2]; 4],
    pub det_g2: f64,
    pub det_g4: f64,
    pub k_max_entry: f64,
    pub f2_hat: [f64; 2],
    /// The predicted x̂ at which the correction of (7) had no solution ([∂Ĥ/∂x̂] singular),
    /// if it had none at this sample (x̂ is then NaN).
    pub singular_jacobian_at: Option<[f64; 8]>,
}

/// The controller: call [`HodnnController::sample`] once per sample.
#[derive(Clone, Debug, PartialEq)]
pub struct HodnnController {
    pub params: HodnnParams,
    pub identifier: Identifier,
    identifier0: Identifier,
    /// Adaptive VSC gains K_io (5 entries each), i = 1..4.
    k_vsc: [[[f64; 5]; 2]; 4],
    /// Observer state x̂.
    pub x_hat: Vec8,
    /// The identifier's own state ξ of (4)–(5), integrated open loop with the applied u from
    /// ξ(0) = 0; its output is ζ = ξ1. Re-synchronized to x̂ if it ever becomes non-finite.
    pub xi: Vec8,
    /// How many times ξ was re-synchronized to x̂.
    pub xi_resets: u64,
    /// The Jacobian ∂Ĥ/∂x̂ of the last refresh and the samples since (see `jacobian_period`).
    jacobian: Mat8,
    jacobian_age: u64,
    /// Per joint, [θd, θ̇d, θ̈d, θd⁽³⁾, θd⁽⁴⁾] at the present sample (from the caller).
    reference: [[f64; 5]; 2],
    /// Per joint, the smoothed reference jerk and its derivative (see `ref_jerk_tau`).
    jerk_filter: [[f64; 2]; 2],
    /// Per-joint sampled-observer gain K (ζ coordinates).
    observer_gain: Vector4<f64>,
    /// u applied over the last sample (after saturation and optional filter).
    pub u_applied: Vector2<f64>,
    /// Virtual controls of the previous sample (for the |x_(i+1)d| entries of φ̄).
    xd_prev: [Vector2<f64>; 4],
    y_prev: Vector2<f64>,
    last_t: f64,
    pub started: bool,
    pub diag: Diagnostics,
    logistic_cache: LogisticCache,
}

/// The logistic inputs z = s(x̂/κ) at the corrected x̂ of the last sample, which the next
/// observer prediction starts from. Derived data: not part of the FMU state (a restored state
/// starts empty and recomputes the same bits), and not compared.
#[derive(Clone, Copy, Debug)]
struct LogisticCache {
    x: Vec8,
    z: [f64; 8],
}

impl LogisticCache {
    fn empty() -> Self {
        LogisticCache {
            x: Vec8::from_element(f64::NAN),
            z: [0.0; 8],
        }
    }
    /// z if it was computed at exactly x.
    fn get(&self, x: &Vec8) -> Option<[f64; 8]> {
        (self.x == *x).then_some(self.z)
    }
}

impl PartialEq for LogisticCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl crate::codec::Codec for LogisticCache {
    fn encode(&self, _: &mut Vec<u8>) {}
    fn decode(_: &mut crate::codec::Reader) -> Result<Self, crate::codec::DecodeError> {
        Ok(LogisticCache::empty())
    }
}

/// Discrete current-estimator gain for the 4-integrator chain: eig((I − K C) Φ) = exp(−p dt).
fn observer_chain_gain(poles: &[f64; 4], dt: f64) -> Vector4<f64> {
    let h = dt;
    let phi = Matrix4::new(
        1.0,
        h,
        h * h / 2.0,
        h * h * h / 6.0,
        0.0,
        1.0,
        h,
        h * h / 2.0,
        0.0,
        0.0,
        1.0,
        h,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    let mut phid = Matrix4::<f64>::identity();
    for p in poles {
        phid *= phi - Matrix4::identity() * (-p * dt).exp();
    }
    let c = nalgebra::RowVector4::new(1.0, 0.0, 0.0, 0.0);
    let mut o = Matrix4::zeros();
    let mut cp = c * phi;
    for r in 0..4 {
        o.set_row(r, &cp);
        cp *= phi;
    }
    let oinv = o.try_inverse().expect("observability");
    phid * oinv * Vector4::new(0.0, 0.0, 0.0, 1.0)
}

/// Whether the rows of ζ are exactly unit rows and those of ζ̇ exactly free of x3, x4.
fn is_block_triangular(j: &Mat8) -> bool {
    (0..2).all(|o| {
        (0..8).all(|c| j[(4 * o, c)] == if c == o { 1.0 } else { 0.0 })
            && (4..8).all(|c| j[(4 * o + 1, c)] == 0.0)
    })
}

/// Solves [∂Ĥ/∂x̂] Δx = Δζ. The analytic Jacobian is block triangular: the rows of ζ are unit
/// rows (Δx1 = Δζ), the rows of ζ̇ involve x1, x2 only, leaving a 2×2 system for Δx2 and a
/// 4×4 one for Δx3, Δx4 (det J = det of the two blocks). Any other matrix (central
/// differences) goes through a full LU. None if singular.
fn solve_output_derivative_system(j: &Mat8, dz: &Vec8) -> Option<Vec8> {
    if !is_block_triangular(j) {
        return j.lu().solve(dz);
    }
    let mut dx = Vec8::zeros();
    dx[0] = dz[0];
    dx[1] = dz[4];
    let rate_rows = [1, 5];
    let m2 = Matrix2::from_fn(|r, c| j[(rate_rows[r], 2 + c)]);
    let rhs2 = Vector2::from_fn(|r, _| {
        let row = rate_rows[r];
        dz[row] - j[(row, 0)] * dx[0] - j[(row, 1)] * dx[1]
    });
    let dx2 = m2.try_inverse()? * rhs2;
    dx[2] = dx2[0];
    dx[3] = dx2[1];
    let upper_rows = [2, 3, 6, 7];
    let m4 = Matrix4::from_fn(|r, c| j[(upper_rows[r], 4 + c)]);
    let rhs4 = Vector4::from_fn(|r, _| {
        let row = upper_rows[r];
        dz[row] - (0..4).map(|c| j[(row, c)] * dx[c]).sum::<f64>()
    });
    let dx34 = m4.lu().solve(&rhs4)?;
    for k in 0..4 {
        dx[4 + k] = dx34[k];
    }
    Some(dx)
}

#[inline]
fn atan_sat(v: f64) -> f64 {
    std::f64::consts::FRAC_2_PI * v.atan()
}

impl HodnnController {
    pub fn new(params: HodnnParams) -> Self {
        let id = Identifier::from_params(&params);
        let observer_gain = observer_chain_gain(&params.observer_poles, params.dt);
        HodnnController {
            identifier0: id.clone(),
            identifier: id,
            k_vsc: [[[0.0; 5]; 2]; 4],
            x_hat: Vec8::zeros(),
            xi: Vec8::zeros(),
            xi_resets: 0,
            jacobian: Mat8::zeros(),
            jacobian_age: 0,
            reference: [[0.0; 5]; 2],
            jerk_filter: [[0.0; 2]; 2],
            observer_gain,
            u_applied: Vector2::zeros(),
            xd_prev: [Vector2::zeros(); 4],
            y_prev: Vector2::zeros(),
            last_t: 0.0,
            started: false,
            diag: Diagnostics::default(),
            logistic_cache: LogisticCache::empty(),
            params,
        }
    }

    /// One controller sample: measured link angles y(t) and the reference of each joint,
    /// [θd, θ̇d, θ̈d, θd⁽³⁾, θd⁽⁴⁾], → saturated torque command u(t).
    pub fn sample(&mut self, t: f64, y: [f64; 2], reference: [[f64; 5]; 2]) -> [f64; 2] {
        let yv = Vector2::new(y[0], y[1]);
        if !self.started && self.params.observer_init_from_y {
            for o in 0..2 {
                self.x_hat[o] = y[o];
                self.xi[o] = y[o];
            }
        }
        if self.started {
            let h = t - self.last_t;
            self.observer_predict(h);
            self.identifier_predict(h);
        }
        self.reference = reference;
        self.observer_correct(&yv);
        if self.params.ref_jerk_tau > 0.0 && self.started {
            // critically damped 2nd-order filter of the jerk, advanced over the last sample
            let tau = self.params.ref_jerk_tau;
            let n = 10;
            let h = (t - self.last_t) / n as f64;
            for (o, filter) in self.jerk_filter.iter_mut().enumerate() {
                let jerk = reference[o][3];
                for _ in 0..n {
                    let [j, dj] = *filter;
                    let ddj = (jerk - j - 2.0 * tau * dj) / (tau * tau);
                    *filter = [j + h * dj, dj + h * ddj];
                }
            }
        }
        // The logistic inputs at the corrected x̂, shared by the control law and adaptation.
        let z0 = self.identifier.logistic_inputs(&self.x_hat);
        self.logistic_cache = LogisticCache {
            x: self.x_hat,
            z: z0,
        };
        let (u_raw, chain, u_flow) = self.control_law(&z0);
        let lim = self.params.u_max;
        let u_sat = Vector2::new(u_raw[0].clamp(-lim, lim), u_raw[1].clamp(-lim, lim));
        let u_sat = if u_sat[0].is_finite() && u_sat[1].is_finite() {
            u_sat
        } else {
            Vector2::new(f64::NAN, f64::NAN)
        };
        let u_adapt = if u_sat[0].is_finite() {
            u_sat
        } else {
            Vector2::zeros()
        };
        let chain = self.chain_at(&chain, &u_flow, &u_adapt);
        self.adaptation(&u_sat, &z0, &chain);
        let u_out = if self.params.u_filter_tau > 0.0 && self.started {
            let a = self.params.dt / (self.params.u_filter_tau + self.params.dt);
            self.u_applied + (u_sat - self.u_applied) * a
        } else {
            u_sat
        };
        self.u_applied = u_out;
        self.y_prev = yv;
        self.last_t = t;
        self.started = true;
        [u_out[0], u_out[1]]
    }

    /// Observer prediction over one sample with the model (5) and the held u (Sampled), or
    /// integration of (7) with y and u held (Continuous). RK4.
    fn observer_predict(&mut self, h: f64) {
        let u = self.u_applied;
        let id = &self.identifier;
        let p = &self.params;
        let y = self.y_prev;
        // The first stage starts at the x̂ of the last sample, whose logistic inputs it kept.
        let cached = self.logistic_cache.get(&self.x_hat);
        let rhs = |x: &Vec8, z: Option<[f64; 8]>| -> Vec8 {
            let mut d = match z {
                Some(z) => id.flow_at(x, z, &u),
                None => id.flow(x, &u),
            };
            if p.observer_mode == ObserverMode::Continuous {
                let jac = id.observer_jacobian(x, &u, p.jac_step);
                let mut v = Vec8::zeros();
                for o in 0..2 {
                    let r = y[o] - x[o];
                    for k in 0..4 {
                        v[4 * o + k] = p.observer_l[k] / p.observer_eta.powi(k as i32 + 1) * r;
                    }
                }
                match solve_output_derivative_system(&jac, &v) {
                    Some(dx) => d += dx,
                    None => d.fill(f64::NAN),
                }
            }
            d
        };
        let x0 = self.x_hat;
        let k1 = rhs(&x0, cached);
        let k2 = rhs(&(x0 + k1 * (h / 2.0)), None);
        let k3 = rhs(&(x0 + k2 * (h / 2.0)), None);
        let k4 = rhs(&(x0 + k3 * h), None);
        self.x_hat = x0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }

    /// What made the last sample's u non-finite: the first of the observer state, a singular
    /// ĝ_i at the observer state, the VSC gains K or the weights that is not finite, with its
    /// value.
    pub fn failure_cause(&self) -> String {
        let k_max = self
            .k_vsc
            .iter()
            .flatten()
            .flatten()
            .fold(0.0f64, |m, k| m.max(k.abs()));
        let site = self.failure_site(k_max);
        if self.params.vsc_enabled {
            format!("{site} (largest adaptive VSC gain K = {k_max:.3e})")
        } else {
            site
        }
    }

    fn failure_site(&self, k_max: f64) -> String {
        const STATES: [&str; 8] = [
            "x^11", "x^12", "x^21", "x^22", "x^31", "x^32", "x^41", "x^42",
        ];
        if let Some(at) = self.diag.singular_jacobian_at {
            let values: Vec<String> = at.iter().map(|v| format!("{v:.3e}")).collect();
            return format!(
                "the observer correction of eq. (7) has no solution: dH^/dx^ is singular at the predicted observer state [{}] ({})",
                values.join(", "),
                STATES.join(", ")
            );
        }
        if let Some(k) = self.x_hat.iter().position(|v| !v.is_finite()) {
            return format!("the observer state {} is {}", STATES[k], self.x_hat[k]);
        }
        let terms = self.identifier.terms(&self.x_hat);
        for (i, g) in terms.g.iter().enumerate() {
            let det = g.determinant();
            if det == 0.0 || !det.is_finite() {
                return format!(
                    "g^{} is singular at the observer state (det = {det}): x{}d = -g^{}^-1(...) has no value",
                    i + 1,
                    i + 2,
                    i + 1
                );
            }
        }
        if !k_max.is_finite() {
            return "the adaptive VSC gains K of eq. (9) are not finite".into();
        }
        let id = &self.identifier;
        let weights_finite = id
            .theta_h1
            .iter()
            .chain(&id.theta_h3)
            .chain(id.theta_h2.iter().flatten())
            .chain(id.theta_h4.iter().flatten())
            .chain(id.theta_g.iter().flatten().flatten())
            .all(|w| w.is_finite());
        if !weights_finite {
            return "the identifier weights theta_h, theta_g of eq. (9) are not finite".into();
        }
        let v = self.diag.virtual_controls;
        format!(
            "the virtual controls of eq. (8) overflowed (x2d = {:?}, x3d = {:?}, x4d = {:?})",
            v[0], v[1], v[2]
        )
    }

    /// Euclidean norms of the θh and θg weights (health outputs).
    pub fn weight_norms(&self) -> (f64, f64) {
        let id = &self.identifier;
        let h: f64 = id
            .theta_h1
            .iter()
            .chain(&id.theta_h3)
            .chain(id.theta_h2.iter().flatten())
            .chain(id.theta_h4.iter().flatten())
            .map(|w| w * w)
            .sum();
        let g: f64 = id.theta_g.iter().flatten().flatten().map(|w| w * w).sum();
        (h.sqrt(), g.sqrt())
    }

    /// The largest adaptive VSC gain K.
    pub fn vsc_gain_max(&self) -> f64 {
        self.k_vsc
            .iter()
            .flatten()
            .flatten()
            .fold(0.0f64, |m, k| m.max(*k))
    }

    /// The identifier (5) over one sample with the held u, open loop (RK4).
    fn identifier_predict(&mut self, h: f64) {
        let u = self.u_applied;
        let id = &self.identifier;
        let x0 = self.xi;
        let k1 = id.flow(&x0, &u);
        let k2 = id.flow(&(x0 + k1 * (h / 2.0)), &u);
        let k3 = id.flow(&(x0 + k2 * (h / 2.0)), &u);
        let k4 = id.flow(&(x0 + k3 * h), &u);
        self.xi = x0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        if !self.xi.iter().all(|v| v.is_finite() && v.abs() < 1e12) {
            self.xi = self.x_hat;
            self.xi_resets += 1;
        }
    }

    /// Sampled-observer correction through the inverse Jacobian of Ĥ (eq. (7) type).
    fn observer_correct(&mut self, y: &Vector2<f64>) {
        if self.params.observer_mode != ObserverMode::Sampled {
            return;
        }
        let p = &self.params;
        if self.jacobian_age == 0 || self.jacobian_age >= p.jacobian_period.max(1) {
            self.jacobian =
                self.identifier
                    .observer_jacobian(&self.x_hat, &self.u_applied, p.jac_step);
            self.jacobian_age = 0;
        }
        self.jacobian_age += 1;
        let jac = self.jacobian;
        let mut dz = Vec8::zeros();
        for o in 0..2 {
            let r = y[o] - self.x_hat[o];
            for k in 0..4 {
                dz[4 * o + k] = self.observer_gain[k] * r;
            }
        }
        self.diag.singular_jacobian_at = None;
        match solve_output_derivative_system(&jac, &dz) {
            Some(dx) => self.x_hat += dx,
            None => {
                let mut at = [0.0; 8];
                at.copy_from_slice(self.x_hat.as_slice());
                self.diag.singular_jacobian_at = Some(at);
                self.x_hat.fill(f64::NAN);
            }
        }
    }

    /// Taylor jet (orders 0..4) of the reference θd(t) of joint `o`.
    fn reference_jet(&self, o: usize) -> Jet {
        let r = self.reference[o];
        if self.params.ref_jerk_tau > 0.0 {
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
    fn vsc_jet<const N: usize>(&self, i: usize, e: &J2<N>) -> J2<N> {
        let mut v = [JetN::cst(0.0); 2];
        if !self.params.vsc_enabled {
            return v;
        }
        for o in 0..2 {
            let mu = self.params.mu[i];
            let a = self.identifier.a[i][o].abs();
            let xd = self.xd_prev[i];
            let scales = [1.0, a, 1.0, xd[0].abs(), xd[1].abs()];
            let amp = [1.0, a, 1.0, xd[0].abs(), xd[1].abs()];
            for m in 0..5 {
                let k = self.k_vsc[i][o][m];
                if k != 0.0 {
                    let phi =
                        (e[o] * (scales[m] / mu)).atan() * (std::f64::consts::FRAC_2_PI * amp[m]);
                    v[o] = v[o] + phi * k;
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
    fn virtual_controls(&self, z0: &[f64; 8], u_flow: &Vector2<f64>) -> Chain {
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
        let df2_dx4 = Matrix2::new(
            id.theta_h2[0][7] * slope(6),
            id.theta_h2[0][8] * slope(7),
            id.theta_h2[1][7] * slope(6),
            id.theta_h2[1][8] * slope(7),
        );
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
    fn chain_at(&self, chain: &Chain, u0: &Vector2<f64>, u: &Vector2<f64>) -> Chain {
        let x4d = Vector2::new(chain.xd[2][0], chain.xd[2][1]) + chain.x4d_du * (u - u0);
        let mut moved = *chain;
        moved.xd[2] = [x4d[0], x4d[1]];
        moved.e[3] = [self.x_hat[6] - x4d[0], self.x_hat[7] - x4d[1]];
        moved
    }

    /// Step i of (8) on jets of M coefficients, from f̂_i, ĝ_i, ĝ_(i−1) (on K ≥ M), the
    /// previous virtual control x_id and error e_(i−1) on P = M + 1: returns x_(i+1)d and e_i.
    #[allow(clippy::too_many_arguments)]
    fn backstep_step<const M: usize, const K: usize, const P: usize>(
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
            match self.params.cross_term {
                CrossTerm::PaperBound => {
                    let gu = &self.params.g_upper[i - 1];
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
        let c = self.params.c[i];
        let fi: J2<M> = j2_truncate(fi);
        let rhs: J2<M> = [
            cross[0] + ei[0] * c + fi[0] - dxd[0] + vs[0],
            cross[1] + ei[1] * c + fi[1] - dxd[1] + vs[1],
        ];
        (jm_neg_solve(&jm_truncate(gi), &rhs), ei)
    }

    /// Actual control u of (8), with the chosen treatment of the u-dependence of x4d.
    /// Returns u, the chain of (8) it came from and the u held in that chain's model flow.
    fn control_law(&self, z0: &[f64; 8]) -> (Vector2<f64>, Chain, Vector2<f64>) {
        let u0 = if self.u_applied[0].is_finite() {
            self.u_applied
        } else {
            Vector2::zeros()
        };
        let control = |ch: &Chain| Vector2::new(ch.xd[3][0], ch.xd[3][1]);
        let chain = self.virtual_controls(z0, &u0);
        let phi0 = control(&chain);
        let u = match self.params.derivative_mode {
            DerivativeMode::ModelFlowPrevU => phi0,
            DerivativeMode::ModelFlowSolve => {
                let du = 1e-3;
                let mut d = Matrix2::zeros();
                for c in 0..2 {
                    let mut up = u0;
                    up[c] += du;
                    let col = (control(&self.virtual_controls(z0, &up)) - phi0) / du;
                    d.set_column(c, &col);
                }
                match (Matrix2::identity() - d).try_inverse() {
                    Some(m) => u0 + m * (phi0 - u0),
                    None => phi0,
                }
            }
        };
        (u, chain, u0)
    }

    /// Adaptation laws (9), Euler over one sample, with the optional leakage target,
    /// projection, K bound and dead band.
    /// `ch` = the chain of (8) with u (0 if not finite) held in the model flow.
    fn adaptation(&mut self, u: &Vector2<f64>, z0: &[f64; 8], ch: &Chain) {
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
        let p = self.params.clone_scalars();
        let dt = self.params.dt;
        let paused = self.params.adapt_deadband > 0.0 && e[0].amax() < self.params.adapt_deadband;
        if !paused && e.iter().all(|v| v[0].is_finite() && v[1].is_finite()) {
            let z = m.z;
            let id0 = &self.identifier0;
            let id = &mut self.identifier;
            let lt = self.params.leak_to_initial;
            for o in 0..2 {
                // θ_h
                if self.params.adapt_kinematic_rows {
                    let t0 = if lt { id0.theta_h1[o] } else { 0.0 };
                    id.theta_h1[o] +=
                        dt * p.gamma_h * (e[0][o] - p.sigma_h * (id.theta_h1[o] - t0));
                    let t0 = if lt { id0.theta_h3[o] } else { 0.0 };
                    id.theta_h3[o] +=
                        dt * p.gamma_h * (e[2][o] - p.sigma_h * (id.theta_h3[o] - t0));
                }
                let zh2 = Identifier::regressor_h2(&z);
                for k in 0..9 {
                    if k >= 7 && !self.params.f2_motor_rate_terms {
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
            // θ_g
            for i in 0..4 {
                if (i == 0 || i == 2) && !self.params.adapt_kinematic_rows {
                    continue;
                }
                if p.gamma_g == 0.0 {
                    continue;
                }
                let old = id.theta_g[i];
                let zr = Identifier::regressor_g(&z, i);
                for o in 0..2 {
                    for q in 0..2 {
                        let t0 = if lt { id0.theta_g[i][o][q] } else { 0.0 };
                        id.theta_g[i][o][q] += dt
                            * p.gamma_g
                            * (zr * e[i][o] * xd[i][q] - p.sigma_g * (id.theta_g[i][o][q] - t0));
                    }
                }
                if let (Some((frac, dr)), true) = (self.params.g_projection, i == 1 || i == 3) {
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
            if self.params.vsc_enabled {
                let mut kmax = 0.0f64;
                for i in 0..4 {
                    for o in 0..2 {
                        let mu = self.params.mu[i];
                        let aa = id.a[i][o].abs();
                        let x1 = self.xd_prev[i][0].abs();
                        let x2 = self.xd_prev[i][1].abs();
                        let ei = e[i][o];
                        let phi = [
                            atan_sat(ei / mu),
                            aa * atan_sat(ei * aa / mu),
                            atan_sat(ei / mu),
                            x1 * atan_sat(ei * x1 / mu),
                            x2 * atan_sat(ei * x2 / mu),
                        ];
                        for mm in 0..5 {
                            let k = &mut self.k_vsc[i][o][mm];
                            *k += dt * p.gamma_k * (phi[mm] * ei - p.sigma_k * *k);
                            *k = k.clamp(0.0, self.params.k_max);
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

/// Scalar gains copied out so the adaptation can borrow the identifier mutably.
#[derive(Clone, Copy)]
struct AdaptGains {
    gamma_h: f64,
    sigma_h: f64,
    gamma_g: f64,
    sigma_g: f64,
    gamma_k: f64,
    sigma_k: f64,
}

impl HodnnParams {
    fn clone_scalars(&self) -> AdaptGains {
        AdaptGains {
            gamma_h: self.gamma_h,
            sigma_h: self.sigma_h,
            gamma_g: self.gamma_g,
            sigma_g: self.sigma_g,
            gamma_k: self.gamma_k,
            sigma_k: self.sigma_k,
        }
    }
}

macro_rules! enum_codec {
    ($name:ident { $($variant:ident = $value:literal),* }) => {
        impl crate::codec::Codec for $name {
            fn encode(&self, out: &mut Vec<u8>) {
                let v: u32 = match self { $($name::$variant => $value),* };
                crate::codec::Codec::encode(&v, out);
            }
            fn decode(r: &mut crate::codec::Reader) -> Result<Self, crate::codec::DecodeError> {
                match <u32 as crate::codec::Codec>::decode(r)? {
                    $($value => Ok($name::$variant),)*
                    v => Err(crate::codec::DecodeError(format!("bad {} {v}", stringify!($name)))),
                }
            }
        }
    };
}
enum_codec!(ObserverMode { Continuous = 0, Sampled = 1 });
enum_codec!(CrossTerm { PaperBound = 0, ModelTranspose = 1, None = 2 });
enum_codec!(DerivativeMode { ModelFlowPrevU = 0, ModelFlowSolve = 1 });
crate::impl_codec!(HodnnParams {
    dt,
    a,
    logistic_scale,
    theta_h1,
    theta_h3,
    theta_h2,
    theta_h4,
    theta_g,
    f2_motor_rate_terms,
    adapt_kinematic_rows,
    observer_mode,
    observer_l,
    observer_eta,
    observer_poles,
    c,
    mu,
    g_upper,
    cross_term,
    derivative_mode,
    jac_step,
    vsc_enabled,
    k_max,
    gamma_k,
    sigma_k,
    gamma_h,
    sigma_h,
    gamma_g,
    sigma_g,
    leak_to_initial,
    g_projection,
    adapt_deadband,
    ref_jerk_tau,
    u_filter_tau,
    u_max,
    observer_init_from_y,
    jacobian_period
});
crate::impl_codec!(Identifier {
    a,
    kappa,
    theta_h1,
    theta_h2,
    theta_h3,
    theta_h4,
    theta_g
});
crate::impl_codec!(Diagnostics {
    e,
    virtual_controls,
    det_g2,
    det_g4,
    k_max_entry,
    f2_hat,
    singular_jacobian_at
});
crate::impl_codec!(HodnnController {
    params,
    identifier,
    identifier0,
    k_vsc,
    x_hat,
    xi,
    xi_resets,
    jacobian,
    jacobian_age,
    reference,
    jerk_filter,
    observer_gain,
    u_applied,
    xd_prev,
    y_prev,
    last_t,
    started,
    diag,
    logistic_cache
});

#[cfg(test)]
mod tests {
    use super::*;

    /// Every weight of the identifier non-zero (the paper's a_io and ĝ1 included), so each
    /// term of the analytic Jacobian is exercised.
    pub(super) fn busy_identifier() -> Identifier {
        let mut p = HodnnParams::paper();
        p.logistic_scale = [2.0, 1.5, 4.0, 3.0];
        p.theta_g[0] = [[1.1, 0.2], [-0.3, 0.9]];
        p.theta_g[2] = [[0.8, -0.1], [0.25, 1.2]];
        p.a[1] = [0.7, 1.3];
        let mut id = Identifier::from_params(&p);
        id.theta_h1 = [0.3, -0.2];
        id.theta_h3 = [-0.4, 0.6];
        for o in 0..2 {
            for k in 0..9 {
                id.theta_h2[o][k] = 0.5 * ((3 * k + 7 * o) as f64).sin() + 0.1;
            }
            for k in 0..4 {
                id.theta_h4[o][k] = 0.7 * ((5 * k + 2 * o) as f64).cos();
            }
        }
        id
    }

    /// The adaptation (9) of one sample with u held in the model flow.
    fn adapt(c: &mut HodnnController, u: &Vector2<f64>) {
        let z0 = c.identifier.logistic_inputs(&c.x_hat);
        let chain = c.virtual_controls(&z0, u);
        c.adaptation(u, &z0, &chain);
    }

    #[test]
    fn the_chain_moves_affinely_with_the_u_of_the_model_flow() {
        // chain_at (x4d + ∂x4d/∂u Δu) against a full evaluation of (8) with the other u, with
        // every regressor weight non-zero, the VSC terms and both cross terms.
        for cross_term in [CrossTerm::ModelTranspose, CrossTerm::PaperBound] {
            let mut p = HodnnParams::recommended();
            p.cross_term = cross_term;
            p.vsc_enabled = true;
            let mut c = HodnnController::new(p);
            c.identifier = busy_identifier();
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

    /// A model that is (almost exactly) linear: a = 0, θh = 0, ĝ constant; the logistic input
    /// of ĝ2 = θg2·z2 sits at s(0) = 1/2 because κ1 is huge.
    fn linear_params() -> HodnnParams {
        let mut p = HodnnParams::recommended();
        p.a = [[0.0; 2]; 4];
        p.theta_h2 = [[0.0; 9]; 2];
        p.theta_h4 = [[0.0; 4]; 2];
        p.logistic_scale = [1e12; 4];
        p.theta_g[1] = [[4.0, 0.0], [0.0, 6.0]]; // ĝ2 = diag(2, 3)
        p.theta_g[3] = [[50.0, 0.0], [0.0, 70.0]];
        p.gamma_h = 0.0;
        p.gamma_g = 0.0;
        p
    }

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
        // z_j = s(ξ/κ): s(0) = 1/2, s(κ ln 3) = 3/4, symmetric, no overflow far out.
        let id = Identifier::from_params(&HodnnParams::recommended());
        let mut x = Vec8::zeros();
        x[6] = 4.0 * 3f64.ln();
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

    #[test]
    fn output_derivative_map_of_a_linear_chain() {
        // y = x1, ẏ = x2, ÿ = ĝ2 x3, y⃛ = ĝ2 x4 for the linear model.
        let id = Identifier::from_params(&linear_params());
        let x = Vec8::from_column_slice(&[0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7, -0.8]);
        let h = id.output_derivative_map(&x, &Vector2::new(0.3, -0.1));
        let expected = [
            0.1,
            0.3,
            2.0 * -0.5,
            2.0 * 0.7,
            -0.2,
            0.4,
            3.0 * 0.6,
            3.0 * -0.8,
        ];
        for k in 0..8 {
            assert!(
                (h[k] - expected[k]).abs() < 1e-9,
                "entry {k}: {} vs {}",
                h[k],
                expected[k]
            );
        }
    }

    #[test]
    fn the_observer_recovers_the_states_of_a_linear_system_from_its_output() {
        // The plant is the linear model itself, driven by a known torque; the observer starts
        // wrong and must converge to the true x (whose derivatives are known).
        let p = linear_params();
        let mut c = HodnnController::new(p.clone());
        let id = Identifier::from_params(&p);
        let dt = p.dt;
        let mut x = Vec8::from_column_slice(&[0.2, -0.1, 0.0, 0.3, 0.1, 0.0, 0.0, 0.0]);
        c.x_hat = Vec8::zeros();
        c.started = true;
        for k in 0..400 {
            let u = Vector2::new(0.05 * (k as f64 * 0.01).sin(), -0.02);
            c.u_applied = u;
            // True system over one sample (RK4), then the observer's predict + correct.
            let f = |x: &Vec8| id.flow(x, &u);
            let k1 = f(&x);
            let k2 = f(&(x + k1 * (dt / 2.0)));
            let k3 = f(&(x + k2 * (dt / 2.0)));
            let k4 = f(&(x + k3 * dt));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            c.observer_predict(dt);
            c.observer_correct(&Vector2::new(x[0], x[1]));
        }
        let err = (c.x_hat - x).abs().max();
        assert!(err < 1e-6, "observer error after 0.4 s: {err:e}");
    }

    #[test]
    fn adaptation_moves_the_weights_with_the_sign_of_the_error_and_leaks_to_the_start() {
        let mut p = HodnnParams::recommended();
        p.gamma_h = 10.0;
        p.sigma_h = 0.0;
        let mut c = HodnnController::new(p.clone());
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
                (d - p.gamma_h * p.dt * zh2[k] * e2).abs() < 1e-12,
                "entry {k}"
            );
        }
        // With σ only (e = 0), θh decays toward its start value.
        let mut q = HodnnParams::recommended();
        q.gamma_h = 10.0;
        q.sigma_h = 1.0;
        q.leak_to_initial = true;
        let mut d = HodnnController::new(q);
        d.identifier.theta_h2[0][0] = 1.0;
        adapt(&mut d, &u);
        // e2 = 0 here (everything at rest), so θ̇h = −Γh σh (θh − θh(0)) = −10: one step of 1 ms.
        let w = d.identifier.theta_h2[0][0];
        assert!((w - 0.99).abs() < 1e-12, "{w}");
    }

    #[test]
    fn projection_keeps_g2_and_g4_inside_their_box_and_away_from_singular() {
        let mut p = HodnnParams::recommended();
        p.gamma_g = 1e3;
        p.sigma_g = 0.0;
        p.g_projection = Some((0.5, 0.25));
        let mut c = HodnnController::new(p.clone());
        let t0 = p.theta_g;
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
        let mut free = HodnnController::new(HodnnParams {
            g_projection: None,
            ..p
        });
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

    #[test]
    fn a_singular_observer_jacobian_is_named_with_the_state_it_happened_at() {
        let mut p = HodnnParams::recommended();
        p.theta_g[0] = [[1.0, 2.0], [0.5, 1.0]]; // ĝ1 singular: so is the ζ̇ block of ∂Ĥ/∂x̂
        let mut c = HodnnController::new(p);
        let u = c.sample(0.0, [0.1, -0.2], [[0.0; 5]; 2]);
        assert!(u.iter().any(|v| !v.is_finite()));
        let cause = c.failure_cause();
        assert!(
            cause.contains("eq. (7) has no solution") && cause.contains("[1.000e-1, -2.000e-1"),
            "{cause}"
        );
        assert!(!cause.contains("VSC"), "the VSC is off: {cause}");
    }

    #[test]
    fn the_paper_literal_law_fails_at_the_first_sample_with_a_singular_g1() {
        let mut c = HodnnController::new(HodnnParams::paper());
        let u = c.sample(0.0, [0.0, 0.0], [[0.0; 5]; 2]);
        assert!(u.iter().any(|v| !v.is_finite()));
        assert!(
            c.failure_cause().contains("g^1 is singular"),
            "{}",
            c.failure_cause()
        );
    }
}

#[cfg(test)]
mod jacobian_tests {
    use super::tests::busy_identifier;
    use super::*;

    #[test]
    fn the_finite_difference_jacobian_of_h_is_accurate() {
        // Central differences of the exact (jet) map with step 1e-6, against a Richardson
        // extrapolation of steps 1e-3 and 5e-4 (error O(h^4) ~ 1e-12).
        let p = HodnnParams::recommended();
        let id = Identifier::from_params(&p);
        let x = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]);
        let u = Vector2::new(1.2, -0.6);
        let jac = id.output_derivative_jacobian_fd(&x, &u, 1e-6);
        let j1 = id.output_derivative_jacobian_fd(&x, &u, 1e-3);
        let j2 = id.output_derivative_jacobian_fd(&x, &u, 5e-4);
        let reference = (j2 * 4.0 - j1) / 3.0;
        let scale = reference.abs().max();
        let err = (jac - reference).abs().max() / scale;
        println!("relative error of the Jacobian of H^: {err:e}");
        assert!(err < 1e-8, "{err:e}");
        assert!(jac.determinant().abs() > 0.0);
    }

    #[test]
    fn the_block_solve_of_the_observer_correction_matches_a_full_lu() {
        let x = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]);
        let u = Vector2::new(1.2, -0.6);
        let dz = Vec8::from_column_slice(&[1.0, -2.0, 3.0, 0.5, -0.25, 4.0, -1.0, 2.0]);
        for id in [
            busy_identifier(),
            Identifier::from_params(&HodnnParams::recommended()),
        ] {
            let analytic = id.output_derivative_jacobian(&x, &u);
            let differences = id.output_derivative_jacobian_fd(&x, &u, 1e-5);
            assert!(is_block_triangular(&analytic));
            assert!(!is_block_triangular(&differences));
            for jac in [analytic, differences] {
                let ours = solve_output_derivative_system(&jac, &dz).expect("regular");
                let lu = jac.lu().solve(&dz).expect("regular");
                let err = (ours - lu).amax() / lu.amax();
                assert!(err < 1e-12, "{err:e}");
            }
        }
        // A singular block is refused, as the full matrix is singular.
        let mut singular = Identifier::from_params(&HodnnParams::paper());
        singular.theta_g[0] = [[1.0, 2.0], [0.5, 1.0]];
        let jac = singular.output_derivative_jacobian(&x, &u);
        assert!(solve_output_derivative_system(&jac, &dz).is_none());
    }

    #[test]
    fn the_analytic_jacobian_of_h_agrees_with_differences_of_the_jet_map() {
        // Richardson-extrapolated central differences of the exact jet map (error ~1e-12)
        // against the analytic Jacobian, at states on both sides of the logistic centres.
        let cases = [
            (Identifier::from_params(&HodnnParams::recommended()), 1.0),
            (busy_identifier(), 1.0),
            (busy_identifier(), -1.7),
        ];
        for (id, sign) in cases {
            let x = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]) * sign;
            let u = Vector2::new(1.2, -0.6);
            let analytic = id.output_derivative_jacobian(&x, &u);
            let j1 = id.output_derivative_jacobian_fd(&x, &u, 1e-3);
            let j2 = id.output_derivative_jacobian_fd(&x, &u, 5e-4);
            let reference = (j2 * 4.0 - j1) / 3.0;
            let err = (analytic - reference).abs().max() / reference.abs().max();
            println!("analytic vs differences, relative: {err:e}");
            assert!(err < 1e-9, "{err:e}\n{analytic}\n{reference}");
            // The step switch selects the method.
            assert_eq!(id.observer_jacobian(&x, &u, 0.0), analytic);
            assert_eq!(
                id.observer_jacobian(&x, &u, 1e-3),
                id.output_derivative_jacobian_fd(&x, &u, 1e-3)
            );
        }
    }
}
