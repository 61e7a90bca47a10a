//! The output-feedback backstepping HODNN controller of Chatlatanagulchai & Meckl,
//! "Backstepping High-Order Differential Neural Network Control of Flexible-Joint
//! Manipulator", Section III: the observer (7) on the identifier (4)–(5), the backstepping law
//! (8) and the adaptation laws (9), in the three moves a sample is made of: the model
//! prediction over an interval with the u held ([`HodnnController::predict`]), the correction
//! with a measurement ([`HodnnController::correct`], watched by the supervisor of
//! [`crate::supervisor`]), and the control law with the adaptation
//! ([`HodnnController::control`]). [`crate::sampled`] orders them in time;
//! [`HodnnController::sample`] is the three at one instant, the timing of the paper.
//!
//! Plain Rust and nalgebra, no globals, no heap allocation in a sample. State ordering
//! everywhere: `x = [x11, x12, x21, x22, x31, x32, x41, x42]` (x1 link angles, x2 link rates,
//! x3 motor angles, x4 motor rates). The reference θd and its derivatives, the sample period
//! and the saturation limit come from the caller ([`crate::sampled::SampledController`]).
//!
//! Where the paper's equations are:
//! - (4)–(5), the identifier ξ̇_i = f̂_i + ĝ_i ξ_(i+1): [`crate::identifier`];
//! - (6), the output-derivative map Ĥ and its Jacobian: [`crate::output_derivatives`];
//! - (7), the observer: [`crate::observer`];
//! - (8), backstepping with the smooth VSC terms: [`crate::backstepping`], on the Taylor jets
//!   of [`crate::jet`];
//! - (9), the adaptation laws: [`crate::adaptation`];
//! - the supervisor (not in the paper): [`crate::supervisor`].
//!
//! Written first as a standalone study (docs/controller-study.md), where every deviation from
//! Section IV was measured; the presets ([`crate::presets`]) are the configuration it chose
//! and Section IV as printed.
//!
//! Cost: about 1.3 µs per sample (docs/performance.md); no step of a sample allocates.

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts

use crate::adaptation::AdaptationParams;
use crate::backstepping::BacksteppingParams;
use crate::governor::{GovernorParams, GovernorState};
use crate::identifier::Identifier;
use crate::observer::{extended_chain_gain, observer_chain_gain, LogisticCache, ObserverParams};
use crate::supervisor::SupervisorParams;
use nalgebra::{Matrix2, SMatrix, SVector, Vector2, Vector4};

pub type Vec8 = SVector<f64, 8>;
pub type Mat8 = SMatrix<f64, 8, 8>;

flexible_joint_common::codec_struct! {
    /// Every tunable of the HODNN law, by the part of the paper it belongs to.
    #[derive(Clone, Debug, PartialEq)]
    pub struct HodnnParams {
        /// The identifier (5): constants, initial weights, regressors.
        pub identifier: Identifier,
        /// The observer (7).
        pub observer: ObserverParams,
        /// The backstepping law (8).
        pub backstepping: BacksteppingParams,
        /// The adaptation laws (9).
        pub adaptation: AdaptationParams,
        /// The supervisor (not in the paper).
        pub supervisor: SupervisorParams,
        /// The loop-gain governor (not in the paper), applied by [`crate::sampled`].
        pub governor: GovernorParams,
        /// Time constant (s) of a first-order low-pass on the saturated u; 0 = off (Section IV).
        pub u_filter_tau: f64,
    }
}

flexible_joint_common::codec_struct! {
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
}

flexible_joint_common::codec_struct! {
    /// The controller: call [`HodnnController::sample`] once per sample.
    #[derive(Clone, Debug, PartialEq)]
    pub struct HodnnController {
        pub params: HodnnParams,
        /// The sample period (s) and the saturation limit ±u_max (N·m), from the caller.
        pub(crate) dt: f64,
        pub(crate) u_max: f64,
        /// The loop-gain governor ([`crate::governor`], updated by [`crate::sampled`]): its
        /// factor λ per joint (1 = none) makes the law's u λ times the torque put out, so that
        /// the law saturates at ±λ·u_max.
        pub governor: GovernorState,
        /// The adapted identifier weights, and the initial ones (the leakage target).
        pub identifier: Identifier,
        pub(crate) identifier0: Identifier,
        /// Adaptive VSC gains K_io (5 entries each), i = 1..4.
        pub(crate) k_vsc: [[[f64; 5]; 2]; 4],
        /// Observer state x̂.
        pub x_hat: Vec8,
        /// The identifier's own state ξ of (4)–(5), integrated open loop with the applied u from
        /// ξ(0) = 0; its output is ζ = ξ1. Re-synchronized to x̂ if it ever becomes non-finite.
        pub xi: Vec8,
        /// How many times ξ was re-synchronized to x̂.
        pub xi_resets: u64,
        /// The Jacobian ∂Ĥ/∂x̂ of the last refresh and the samples since (see `jacobian_period`).
        pub(crate) jacobian: Mat8,
        pub(crate) jacobian_age: u64,
        /// (I − ∂Φ/∂u)⁻¹ of the Newton step on u = Φ(u) of the last refresh (`None`: singular)
        /// and the samples since (see `backstepping.newton_period`).
        pub(crate) newton_inverse: Option<Matrix2<f64>>,
        pub(crate) newton_age: u64,
        /// Per joint, [θd, θ̇d, θ̈d, θd⁽³⁾, θd⁽⁴⁾] at the present sample (from the caller).
        pub(crate) reference: [[f64; 5]; 2],
        /// Per joint, the smoothed reference jerk and its derivative (see `reference_jerk_tau`).
        pub(crate) jerk_filter: [[f64; 2]; 2],
        /// Per-joint sampled-observer gain K (ζ coordinates), for the prediction interval
        /// `observer_gain_dt`.
        pub(crate) observer_gain: Vector4<f64>,
        pub(crate) observer_gain_dt: f64,
        /// The extended state's gain (D23; 0 without it).
        pub(crate) observer_gain5: f64,
        /// The extended state ŵ (N·m): the torque the model misses (D23; 0 without it).
        pub w_hat: Vector2<f64>,
        /// Whether the control law has run once (the jerk and u filters start from it).
        pub(crate) controlled: bool,
        /// u applied over the last sample (after saturation and optional filter).
        pub u_applied: Vector2<f64>,
        /// Virtual controls of the previous sample (for the |x_(i+1)d| entries of φ̄).
        pub(crate) xd_prev: [Vector2<f64>; 4],
        pub(crate) y_prev: Vector2<f64>,
        /// The backward difference (y_k − y_(k−1))/Δt of the last two corrections (rad/s; 0
        /// when y moved by more than `supervisor.innovation_limit`), for the re-initialisation.
        pub(crate) y_rate: Vector2<f64>,
        pub(crate) last_t: f64,
        pub started: bool,
        pub diag: Diagnostics,
        pub(crate) logistic_cache: LogisticCache,
    }
}

impl HodnnController {
    /// A controller with the parameters `params`, sampled every `dt` seconds, its output
    /// saturated at ±`u_max`.
    pub fn new(params: HodnnParams, dt: f64, u_max: f64) -> Self {
        let (observer_gain, observer_gain5) = Self::chain_gains(&params, dt);
        HodnnController {
            dt,
            u_max,
            governor: GovernorState::default(),
            identifier0: params.identifier.clone(),
            identifier: params.identifier.clone(),
            k_vsc: [[[0.0; 5]; 2]; 4],
            x_hat: Vec8::zeros(),
            xi: Vec8::zeros(),
            xi_resets: 0,
            jacobian: Mat8::zeros(),
            jacobian_age: 0,
            newton_inverse: None,
            newton_age: 0,
            reference: [[0.0; 5]; 2],
            jerk_filter: [[0.0; 2]; 2],
            observer_gain,
            observer_gain_dt: dt,
            observer_gain5,
            w_hat: Vector2::zeros(),
            controlled: false,
            u_applied: Vector2::zeros(),
            xd_prev: [Vector2::zeros(); 4],
            y_prev: Vector2::zeros(),
            y_rate: Vector2::zeros(),
            last_t: 0.0,
            started: false,
            diag: Diagnostics::default(),
            logistic_cache: LogisticCache::empty(),
            params,
        }
    }

    /// One sample at the paper's timing: the prediction from the last sample, the correction
    /// with y(t), u(t) from the corrected x̂ and the reference of each joint [θd, θ̇d, θ̈d, θd⁽³⁾,
    /// θd⁽⁴⁾], held from t on. The supervisor is not consulted (the parts' tests look at the
    /// failures themselves); [`crate::sampled::SampledController`] runs the law instead.
    pub fn sample(&mut self, t: f64, y: [f64; 2], reference: [[f64; 5]; 2]) -> [f64; 2] {
        let dt = if self.started {
            t - self.last_t
        } else {
            self.dt
        };
        if self.started {
            self.predict(dt, dt);
        }
        let enabled = std::mem::replace(&mut self.params.supervisor.enabled, false);
        self.correct(y, dt);
        self.params.supervisor.enabled = enabled;
        let u = self.control(reference, dt);
        self.hold(u);
        self.last_t = t;
        u
    }

    /// The model prediction of x̂ (and of the identifier's ξ) over `h` with the u held
    /// (`u_applied`), in equal substeps no longer than `max_substep`, each a step of
    /// `observer.predictor` (x̂) and of `identifier.integrator` (ξ).
    pub fn predict(&mut self, h: f64, max_substep: f64) {
        let n = ((h / max_substep) * (1.0 - 1e-12)).ceil().max(1.0);
        let hs = h / n;
        for _ in 0..n as u64 {
            self.observer_predict(hs);
            self.identifier_predict(hs);
        }
    }

    /// Holds u from now on: the u the next prediction and the next chain of (8) use.
    pub fn hold(&mut self, u: [f64; 2]) {
        self.u_applied = Vector2::new(u[0], u[1]);
    }

    /// The control law (8) at the present x̂ (corrected, or predicted to the instant u is put
    /// out at) for the reference of each joint [θd, θ̇d, θ̈d, θd⁽³⁾, θd⁽⁴⁾], and the adaptation
    /// (9) over `dt`, the interval since the last control. Returns the saturated (and, with
    /// `u_filter_tau`, filtered) u; [`HodnnController::hold`] applies it.
    pub fn control(&mut self, reference: [[f64; 5]; 2], dt: f64) -> [f64; 2] {
        self.reference = reference;
        self.filter_reference_jerk(dt, &reference);
        // The logistic inputs at x̂, shared by the control law and the adaptation (and, when x̂
        // is not moved before the next prediction or correction, by their first evaluations).
        let z0 = self.identifier.logistic_inputs(&self.x_hat);
        self.logistic_cache = LogisticCache::new(self.x_hat, z0);
        let (v_raw, chain, u_flow) = self.control_law(&z0);
        // The law's u is the model's input: the torque to put out is that minus ŵ (D23).
        let w = self.w_hat;
        let u_raw = v_raw - w;
        let lim = self.governor.factor.map(|factor| self.u_max * factor);
        let u_sat = Vector2::new(
            u_raw[0].clamp(-lim[0], lim[0]),
            u_raw[1].clamp(-lim[1], lim[1]),
        );
        let u_sat = if u_sat[0].is_finite() && u_sat[1].is_finite() {
            u_sat
        } else {
            Vector2::new(f64::NAN, f64::NAN)
        };
        let u_adapt = if u_sat[0].is_finite() {
            u_sat + w
        } else {
            Vector2::zeros()
        };
        let saturated = u_raw
            .iter()
            .zip(lim)
            .any(|(v, lim)| v.is_nan() || v.abs() >= lim);
        let chain = self.chain_at(&chain, &u_flow, &u_adapt);
        self.adaptation(&u_adapt, &z0, &chain, dt, saturated);
        let u_out = if self.params.u_filter_tau > 0.0 && self.controlled {
            let a = dt / (self.params.u_filter_tau + dt);
            self.u_applied + (u_sat - self.u_applied) * a
        } else {
            u_sat
        };
        self.controlled = true;
        [u_out[0], u_out[1]]
    }

    /// The relative change of the prediction interval that recomputes the observer gain: a
    /// master's equal steps give intervals t_k − t_(k−1) that differ in their last bits, by up to
    /// two ulps of t (5e-12 of 1 ms at t = 40 s, 1.5e-8 at 10⁵ s, 4e-7 at 30 days), which would
    /// recompute it at most samples; a gain for an interval 1e-6 off moves the discrete poles by
    /// as little (1e-9 until this build: beyond t ≈ 8000 s it was recomputed at most samples).
    pub(crate) const OBSERVER_GAIN_DT_TOLERANCE: f64 = 1e-6;

    /// The discrete observer gain for a prediction interval of `dt` (recomputed when it
    /// changes by more than [`Self::OBSERVER_GAIN_DT_TOLERANCE`] of itself).
    pub(crate) fn set_observer_gain(&mut self, dt: f64) {
        let moved = (dt - self.observer_gain_dt).abs() > Self::OBSERVER_GAIN_DT_TOLERANCE * dt;
        if moved && dt > 0.0 {
            (self.observer_gain, self.observer_gain5) = Self::chain_gains(&self.params, dt);
            self.observer_gain_dt = dt;
        }
    }

    /// The observer's chain gains K1..K4 and, with the extended state (D23), K5.
    fn chain_gains(params: &HodnnParams, dt: f64) -> (Vector4<f64>, f64) {
        let o = &params.observer;
        if o.disturbance_pole > 0.0 {
            let k = extended_chain_gain(&o.poles, o.disturbance_pole, dt);
            (Vector4::new(k[0], k[1], k[2], k[3]), k[4])
        } else {
            (observer_chain_gain(&o.poles, dt), 0.0)
        }
    }

    /// Why the control law has no finite value.
    pub fn failure_cause(&self) -> String {
        let k_max = self
            .k_vsc
            .iter()
            .flatten()
            .flatten()
            .fold(0.0f64, |m, k| m.max(k.abs()));
        let site = self.failure_site(k_max);
        if self.params.backstepping.vsc_enabled {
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
        // ĝ1, ĝ3, ĝ4 have constant regressors: a singular one is the cause whatever x̂ became
        // (the paper's θg1(0) = 0 makes the observer's ∂Ĥ/∂x̂ singular as well).
        for i in [0usize, 2, 3] {
            let g = &self.identifier.theta_g[i];
            let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
            if det == 0.0 || !det.is_finite() {
                return format!(
                    "g^{} is singular (det = {det}): x{}d = -g^{}^-1(...) has no value",
                    i + 1,
                    i + 2,
                    i + 1
                );
            }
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
        let weights_finite = self.theta_h().chain(self.theta_g()).all(|w| w.is_finite());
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
        let norm = |w: &mut dyn Iterator<Item = f64>| w.map(|w| w * w).sum::<f64>().sqrt();
        (norm(&mut self.theta_h()), norm(&mut self.theta_g()))
    }

    /// Every θh weight: θh1, θh3, θh2, θh4.
    fn theta_h(&self) -> impl Iterator<Item = f64> + '_ {
        let id = &self.identifier;
        id.theta_h1
            .iter()
            .chain(&id.theta_h3)
            .chain(id.theta_h2.iter().flatten())
            .chain(id.theta_h4.iter().flatten())
            .copied()
    }

    /// Every θg weight.
    fn theta_g(&self) -> impl Iterator<Item = f64> + '_ {
        self.identifier.theta_g.iter().flatten().flatten().copied()
    }

    /// The largest adaptive VSC gain K.
    pub fn vsc_gain_max(&self) -> f64 {
        self.k_vsc
            .iter()
            .flatten()
            .flatten()
            .fold(0.0f64, |m, k| m.max(*k))
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    //! Fixtures shared by the tests of the parts.
    use super::*;
    use flexible_joint_common::math;
    use nalgebra::Vector2;

    /// Every weight of the identifier non-zero (the paper's a_io and ĝ1 included), so each
    /// term of the analytic Jacobian is exercised.
    pub(crate) fn busy_identifier() -> Identifier {
        let mut p = HodnnParams::paper();
        p.identifier.kappa = [2.0, 1.5, 4.0, 3.0];
        p.identifier.theta_g[0] = [[1.1, 0.2], [-0.3, 0.9]];
        p.identifier.theta_g[2] = [[0.8, -0.1], [0.25, 1.2]];
        p.identifier.a[1] = [0.7, 1.3];
        let mut id = p.identifier.clone();
        id.theta_h1 = [0.3, -0.2];
        id.theta_h3 = [-0.4, 0.6];
        for o in 0..2 {
            for k in 0..9 {
                id.theta_h2[o][k] = 0.5 * math::sin((3 * k + 7 * o) as f64) + 0.1;
            }
            for k in 0..4 {
                id.theta_h4[o][k] = 0.7 * math::cos((5 * k + 2 * o) as f64);
            }
        }
        id
    }

    /// [`busy_identifier`] with the spring deflection (D21) and/or the regressors periodic in
    /// θ2 (D22), every weight of those non-zero too.
    pub(crate) fn structured_identifier(spring: bool, periodic: bool) -> Identifier {
        let mut id = busy_identifier();
        id.spring_deflection = spring;
        id.periodic_regressors = periodic;
        id.theta_g2c = [[0.7, -1.1], [0.4, 2.3]];
        id.theta_g2cc = [[-0.3, 0.5], [0.9, -1.4]];
        id.k4 = [4.4, 5.3];
        id.b4 = [0.2, -0.15];
        id.beta2 = [0.04, 0.05];
        id.gamma2 = [0.09, 0.1];
        id.theta_v = [[0.3, -0.6, 0.2], [-0.5, 0.4, 0.8]];
        id
    }

    /// The adaptation (9) of one sample with u held in the model flow.
    pub(crate) fn adapt(c: &mut HodnnController, u: &Vector2<f64>) {
        let z0 = c.identifier.logistic_inputs(&c.x_hat);
        let chain = c.virtual_controls(&z0, u);
        let dt = c.dt;
        c.adaptation(u, &z0, &chain, dt, false);
    }

    /// A model that is (almost exactly) linear: a = 0, θh = 0, ĝ constant; the logistic input
    /// of ĝ2 = θg2·z2 sits at s(0) = 1/2 because κ1 is huge.
    pub(crate) fn linear_params() -> HodnnParams {
        let mut p = HodnnParams::recommended();
        // Section IV's structure: ĝ2 on ξ3 (no deflection), logistic angle inputs.
        p.identifier.spring_deflection = false;
        p.identifier.periodic_regressors = false;
        p.identifier.a = [[0.0; 2]; 4];
        p.identifier.theta_h2 = [[0.0; 9]; 2];
        p.identifier.theta_h4 = [[0.0; 4]; 2];
        p.identifier.kappa = [1e12; 4];
        p.identifier.theta_g[1] = [[4.0, 0.0], [0.0, 6.0]]; // ĝ2 = diag(2, 3)
        p.identifier.theta_g[3] = [[50.0, 0.0], [0.0, 70.0]];
        p.adaptation.gamma_h = 0.0;
        p.adaptation.gamma_g = 0.0;
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_singular_observer_jacobian_is_named_with_the_state_it_happened_at() {
        let mut p = HodnnParams::recommended();
        p.identifier.theta_g[0] = [[1.0, 2.0], [0.5, 1.0]]; // ĝ1 singular: so is the ζ̇ block of ∂Ĥ/∂x̂
        let mut c = HodnnController::new(p, 1e-3, 15.0);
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
        let mut c = HodnnController::new(HodnnParams::paper(), 1e-3, 15.0);
        let u = c.sample(0.0, [0.0, 0.0], [[0.0; 5]; 2]);
        assert!(u.iter().any(|v| !v.is_finite()));
        assert!(
            c.failure_cause().contains("g^1 is singular"),
            "{}",
            c.failure_cause()
        );
    }
}
