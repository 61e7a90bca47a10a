//! The observer, eq. (7): x̂̇ = model + [∂Ĥ/∂x̂]⁻¹ ε⁻¹ L (y − x̂1), from the link angles y only.
//! As printed it is continuous ([`ObserverMode::Continuous`]); the default is its sampled form
//! ([`ObserverMode::Sampled`], deviation D5): predict with the identifier model (5) over the
//! sample, then correct at the sample in the output-derivative coordinates ζ = Ĥ(x̂) of (6),
//! Δx̂ = [∂Ĥ/∂x̂]⁻¹ K (y − x̂1), with K placing the discrete poles of the per-joint chain of
//! four integrators.

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts

use crate::hodnn::{HodnnController, Vec8};
use crate::output_derivatives::solve_output_derivative_system;
use flexible_joint_common::math;
use flexible_joint_common::rk4::Stepper;
use nalgebra::{Matrix4, SMatrix, SVector, Vector2, Vector4};

flexible_joint_common::int_enum! {
    /// How the observer (7) is discretised.
    pub enum ObserverMode {
        /// Eq. (7) literally: x̂̇ = model + [∂Ĥ/∂x̂]⁻¹ ε⁻¹ L (y − x̂1), integrated over each
        /// sample in steps of `predictor` (RK4 in the paper-literal preset) with y and u held,
        /// gains l1..l4 and η.
        Continuous = 0,
        /// Predict with the model over the sample (`predictor`, u held), then correct at the sample in
        /// output-derivative coordinates ζ = Ĥ(x̂): Δx̂ = [∂Ĥ/∂x̂]⁻¹ K (y − x̂1), K placing the
        /// discrete poles of the per-joint 4-integrator chain at exp(−p·dt).
        Sampled = 1,
    }
}

flexible_joint_common::codec_struct! {
    /// The parameters of the observer (7).
    #[derive(Clone, Debug, PartialEq)]
    pub struct ObserverParams {
        /// Discretisation (Section IV: continuous, as printed).
        pub mode: ObserverMode,
        /// l1..l4 and η of eq. (7) (Section IV: 113, 3332, 9220, 6000 and 0.1), continuous mode.
        pub l: [f64; 4],
        pub eta: f64,
        /// Continuous poles (1/s) of the per-joint output-derivative chain, sampled mode.
        pub poles: [f64; 4],
        /// Step of central differences for the Jacobian of Ĥ (in each state's unit); 0 = the
        /// analytic Jacobian (default).
        pub jacobian_step: f64,
        /// Recompute the Jacobian ∂Ĥ/∂x̂ every this many samples (1 = every sample, as eq. (7)
        /// says; larger values trade accuracy of the correction for speed).
        pub jacobian_period: u64,
        /// Start the observer and the identifier at x̂1(0) = ξ1(0) = y(0), the first measurement
        /// (Section IV: all initial values zero, x̂(0) = 0; identical when the arm starts at θ = 0).
        pub init_from_y: bool,
        /// The extended state (not in the paper; docs/paper-notes.md D23): a fifth pole (1/s) of
        /// each joint's chain, that of an estimate ŵ of the torque the model misses (a
        /// disturbance, or the share of u an arm of another input gain answers with), held
        /// constant by the prediction, corrected with the innovation and added to u in the
        /// model; the control law then puts out its u minus ŵ. 0 = none (the paper).
        pub disturbance_pole: f64,
        /// How the prediction of x̂ over a substep is integrated (docs/paper-notes.md D30:
        /// Heun's step, its first stage at the last x̂ shared with the control law; classical
        /// RK4 before).
        pub predictor: Stepper,
    }
}

/// The logistic inputs z = s(x̂/κ) at the corrected x̂ of the last sample, which the next
/// observer prediction starts from. Derived data: not part of the FMU state (a restored state
/// starts empty and recomputes the same bits), and not compared.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LogisticCache {
    x: Vec8,
    z: [f64; 8],
}

impl LogisticCache {
    pub(crate) fn empty() -> Self {
        LogisticCache {
            x: Vec8::from_element(f64::NAN),
            z: [0.0; 8],
        }
    }
    pub(crate) fn new(x: Vec8, z: [f64; 8]) -> Self {
        LogisticCache { x, z }
    }
    /// z if it was computed at exactly x.
    pub(crate) fn get(&self, x: &Vec8) -> Option<[f64; 8]> {
        (self.x == *x).then_some(self.z)
    }
}

impl PartialEq for LogisticCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl flexible_joint_common::codec::Codec for LogisticCache {
    fn encode(&self, _: &mut Vec<u8>) {}
    fn decode(
        _: &mut flexible_joint_common::codec::Reader,
    ) -> Result<Self, flexible_joint_common::codec::DecodeError> {
        Ok(LogisticCache::empty())
    }
}

/// Discrete current-estimator gain for the 4-integrator chain: eig((I − K C) Φ) = exp(−p dt).
pub(crate) fn observer_chain_gain(poles: &[f64; 4], dt: f64) -> Vector4<f64> {
    let h = dt;
    #[rustfmt::skip]
    let phi = Matrix4::new(
        1.0, h, h * h / 2.0, h * h * h / 6.0,
        0.0, 1.0, h, h * h / 2.0,
        0.0, 0.0, 1.0, h,
        0.0, 0.0, 0.0, 1.0,
    );
    let mut phid = Matrix4::<f64>::identity();
    for p in poles {
        phid *= phi - Matrix4::identity() * math::exp(-p * dt);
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

/// The discrete current-estimator gain of the chain of four integrators extended by a constant
/// (ζ1..ζ4 and the y⁽⁴⁾ the model misses): eig((I − K C) Φ) = exp(−p dt) for the five poles.
pub(crate) fn extended_chain_gain(poles: &[f64; 4], pole5: f64, dt: f64) -> SVector<f64, 5> {
    let h = dt;
    let mut phi = SMatrix::<f64, 5, 5>::identity();
    for r in 0..5 {
        let mut term = 1.0;
        for c in r + 1..5 {
            term *= h / (c - r) as f64;
            phi[(r, c)] = term;
        }
    }
    let mut phid = SMatrix::<f64, 5, 5>::identity();
    for p in poles.iter().chain(std::iter::once(&pole5)) {
        phid *= phi - SMatrix::<f64, 5, 5>::identity() * math::exp(-p * dt);
    }
    let mut c = nalgebra::RowSVector::<f64, 5>::zeros();
    c[0] = 1.0;
    let mut o = SMatrix::<f64, 5, 5>::zeros();
    let mut cp = c * phi;
    for r in 0..5 {
        o.set_row(r, &cp);
        cp *= phi;
    }
    let oinv = o.try_inverse().expect("observability");
    let mut e = SVector::<f64, 5>::zeros();
    e[4] = 1.0;
    phid * oinv * e
}

impl HodnnController {
    /// The input of the model: the torque put out plus the extended state's ŵ (D23).
    #[inline]
    pub(crate) fn model_input(&self) -> Vector2<f64> {
        self.u_applied + self.w_hat
    }

    /// Observer prediction over one sample with the model (5) and the held u (sampled), or
    /// integration of (7) with y and u held (continuous). RK4.
    pub(crate) fn observer_predict(&mut self, h: f64) {
        let u = self.model_input();
        let id = &self.identifier;
        let p = &self.params.observer;
        let y = self.y_prev;
        // The first stage starts at the x̂ of the last sample, whose logistic inputs it kept.
        let cached = self.logistic_cache.get(&self.x_hat);
        let rhs = |x: &Vec8, z: Option<[f64; 8]>| -> Vec8 {
            let mut d = match z {
                Some(z) => id.flow_at(x, z, &u),
                None => id.flow(x, &u),
            };
            if p.mode == ObserverMode::Continuous {
                let jac = id.observer_jacobian(x, &u, p.jacobian_step);
                let mut v = Vec8::zeros();
                for o in 0..2 {
                    let r = y[o] - x[o];
                    for k in 0..4 {
                        v[4 * o + k] = p.l[k] / p.eta.powi(k as i32 + 1) * r;
                    }
                }
                match solve_output_derivative_system(&jac, &v) {
                    Some(dx) => d += dx,
                    None => d.fill(f64::NAN),
                }
            }
            d
        };
        self.x_hat = p.predictor.step(&self.x_hat, h, |x, stage| {
            rhs(x, if stage == 0 { cached } else { None })
        });
    }

    /// Sampled-observer correction through the inverse Jacobian of Ĥ (eq. (7) type).
    pub(crate) fn observer_correct(&mut self, y: &Vector2<f64>) {
        let p = &self.params.observer;
        if p.mode != ObserverMode::Sampled {
            return;
        }
        if self.jacobian_age == 0 || self.jacobian_age >= p.jacobian_period.max(1) {
            // When the control law ran at this x̂ (predicted to the instant of its u), its
            // logistic inputs are in the cache.
            let cached = self.logistic_cache.get(&self.x_hat);
            self.jacobian = match (p.jacobian_step > 0.0, cached) {
                (false, Some(z)) => self.identifier.output_derivative_jacobian_at(
                    &self.x_hat,
                    z,
                    &self.model_input(),
                ),
                _ => self.identifier.observer_jacobian(
                    &self.x_hat,
                    &self.model_input(),
                    p.jacobian_step,
                ),
            };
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
        if p.disturbance_pole > 0.0 {
            // ŵ: the y⁽⁴⁾ the model misses, K5 (y − x̂1) per joint, through the model's input
            // gain B = ∂y⁽⁴⁾/∂u = ĝ1 ĝ2 ĝ3 ĝ4 (D23).
            let z = self.identifier.logistic_inputs(&self.x_hat);
            let m = self.identifier.terms_at(&self.x_hat, z);
            let b = m.g[0] * m.g[1] * m.g[2] * m.g[3];
            let ds = Vector2::new(y[0] - self.x_hat[0], y[1] - self.x_hat[1]) * self.observer_gain5;
            if let Some(binv) = b.try_inverse() {
                self.w_hat += binv * ds;
            }
        }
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hodnn::test_support::linear_params;
    use crate::hodnn::{HodnnController, HodnnParams};

    #[test]
    fn the_observer_recovers_the_states_of_a_linear_system_from_its_output() {
        // The plant is the linear model itself, driven by a known torque; the observer starts
        // wrong and must converge to the true x (whose derivatives are known).
        // With RK4 the prediction is the true system's step, and the error converges to
        // rounding; Heun's step (D30) misses it by its O(dt³) one-step error, which the
        // correction holds near 1e-5 of the states' scale.
        for (predictor, bound) in [(Stepper::Rk4, 1e-6), (Stepper::Heun, 2e-5)] {
            let mut p = linear_params();
            p.observer.predictor = predictor;
            let err = linear_observer_error(&p);
            assert!(
                err < bound,
                "{predictor:?}: observer error after 0.4 s: {err:e}"
            );
        }
    }

    /// The observer on the linear model itself, driven by a known torque, from a wrong start:
    /// its error after 0.4 s.
    fn linear_observer_error(p: &HodnnParams) -> f64 {
        let mut c = HodnnController::new(p.clone(), 1e-3, 15.0);
        let id = p.identifier.clone();
        let dt = 1e-3;
        let mut x = Vec8::from_column_slice(&[0.2, -0.1, 0.0, 0.3, 0.1, 0.0, 0.0, 0.0]);
        c.x_hat = Vec8::zeros();
        c.started = true;
        for k in 0..400 {
            let u = Vector2::new(0.05 * math::sin(k as f64 * 0.01), -0.02);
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
        (c.x_hat - x).abs().max()
    }

    #[test]
    fn the_observer_gain_follows_the_interval_not_its_last_bits() {
        let p = linear_params();
        let mut c = HodnnController::new(p.clone(), 1e-3, 15.0);
        let k = c.observer_gain;
        // 1 ms steps at 40 s and at 10⁵ s (28 h): t_k − t_(k−1) is 1 ms to within a few ulps
        // of t.
        for t in [40.0, 1e5] {
            let jittered = (t + 1e-3) - t;
            assert_ne!(jittered, 1e-3);
            c.set_observer_gain(jittered);
            assert_eq!(c.observer_gain, k, "at t = {t}");
            assert_eq!(c.observer_gain_dt, 1e-3);
        }
        c.set_observer_gain(2e-3);
        assert_eq!(
            c.observer_gain,
            observer_chain_gain(&p.observer.poles, 2e-3)
        );
        assert_ne!(c.observer_gain, k);
        // Beyond 1e-6 of itself the interval counts as changed; within, not.
        c.set_observer_gain(2e-3 * (1.0 + 2e-6));
        assert_eq!(c.observer_gain_dt, 2e-3 * (1.0 + 2e-6));
        c.set_observer_gain(2e-3 * (1.0 + 2.5e-6));
        assert_eq!(c.observer_gain_dt, 2e-3 * (1.0 + 2e-6));
    }
}
