//! The supervisor (not in the paper; docs/paper-notes.md, D15 and D16): what keeps the observer
//! (7), the identifier (4)–(5) and the weights of (9) in bounded sets whatever the controller is
//! asked. At a sample instant it re-initialises x̂ and ξ from the measurement when the observer
//! runs away (x̂ not finite, the innovation abs(y − x̂1) or an estimated rate beyond its limit,
//! ∂Ĥ/∂x̂ singular), re-synchronises the open-loop identifier ξ to x̂ when its output drifts
//! from y, and (in [`crate::sampled`]) falls back when the control law (8) has no finite value
//! and restarts the reference and the weights when the tracking error passes its limit. Each
//! action is returned with its cause, so that the FMU logs it with the time and counts it.

use crate::hodnn::{HodnnController, Vec8};
use crate::observer::LogisticCache;
use nalgebra::Vector2;

flexible_joint_common::codec_struct! {
    /// The supervisor's switch and limits.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct SupervisorParams {
        /// On or off (the paper: off).
        pub enabled: bool,
        /// Largest abs(y − x̂1) (rad) before x̂ is re-initialised from y.
        pub innovation_limit: f64,
        /// Largest estimated link or motor rate abs(x̂2), abs(x̂4) (rad/s) before x̂ is
        /// re-initialised from y.
        pub rate_limit: f64,
        /// Tracking supervisor: abs(y − θd) (rad) above which the weights go back to θ(0) and the
        /// reference restarts from the arm; 0 = off.
        pub error_limit: f64,
        /// The least time (s) between two actions of the tracking supervisor.
        pub holdoff: f64,
        /// A re-initialisation sets the link and motor rates to the backward difference of y
        /// over the last sample (false: to 0).
        pub reinit_rates: bool,
    }
}

/// Why the supervisor acted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SupervisorCause {
    /// x̂ was not finite after the prediction.
    NonFinite,
    /// abs(y − x̂1) (rad) above the limit.
    Innovation(f64),
    /// ∂Ĥ/∂x̂ singular at the predicted x̂: the correction of (7) had no solution.
    SingularJacobian,
    /// An estimated rate (rad/s) above the limit after the correction.
    Rate(f64),
    /// The control law (8) had no finite value at x̂: x̂ re-initialised from y.
    Control,
    /// Still no finite u after that: the weights back to their initial values.
    Weights,
    /// Still none: u = 0 for this sample.
    ZeroTorque,
    /// The tracking error (rad) above the limit: weights back to θ(0), the reference restarted
    /// from the arm.
    Tracking(f64),
    /// The loop-gain governor ([`crate::governor`]): the chatter level (N·m/s) of joint o
    /// (0-based) passed its threshold; the gain the control law of that joint divides by rises while it lasts.
    Governor(usize, f64),
}

impl std::fmt::Display for SupervisorCause {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        const REINIT: &str = "x^ and xi re-initialised from y";
        match self {
            SupervisorCause::NonFinite => {
                write!(f, "the predicted observer state is not finite; {REINIT}")
            }
            SupervisorCause::Innovation(v) => write!(
                f,
                "observer innovation abs(y - x^1) = {v:.3e} rad above supervisor.innovation_limit; {REINIT}"
            ),
            SupervisorCause::SingularJacobian => write!(
                f,
                "dH^/dx^ singular at the predicted observer state; {REINIT}"
            ),
            SupervisorCause::Rate(v) => write!(
                f,
                "estimated rate {v:.3e} rad/s above supervisor.rate_limit; {REINIT}"
            ),
            SupervisorCause::Control => write!(
                f,
                "the control law (8) has no finite value at x^; {REINIT}"
            ),
            SupervisorCause::Weights => write!(
                f,
                "no finite u after re-initialising x^: the weights reset to their initial values"
            ),
            SupervisorCause::ZeroTorque => write!(
                f,
                "no finite u with the initial weights: u = 0 for this sample"
            ),
            SupervisorCause::Tracking(v) => write!(
                f,
                "tracking error {v:.3} rad above supervisor.error_limit: the weights reset to their initial values, the reference restarted from the arm"
            ),
            SupervisorCause::Governor(o, q) => write!(
                f,
                "u{} chatters (mean abs(du)/dt = {q:.0} N.m/s above governor.threshold): the input gain that the control law of joint {} divides by rises while it lasts (input_gain_factor{})",
                o + 1,
                o + 1,
                o + 1
            ),
        }
    }
}

impl HodnnController {
    /// x̂ and ξ re-initialised from the measurement: link angles x̂1 = y, motor angles x̂3 = y
    /// (no spring deflection), link and motor rates x̂2 = x̂4 = the backward difference of y
    /// over the last sample with `supervisor.reinit_rates` (D20), 0 otherwise. (With rates 0
    /// while the arm moves, the first correction after a re-initialisation meets a rate error
    /// the observer's high gains turn into an estimated rate beyond `supervisor.rate_limit`, and
    /// the re-initialisations repeat every sample.)
    pub fn reinitialize_from(&mut self, y: [f64; 2]) {
        let r = if self.params.supervisor.reinit_rates {
            [self.y_rate[0], self.y_rate[1]]
        } else {
            [0.0; 2]
        };
        self.x_hat = Vec8::from_column_slice(&[y[0], y[1], r[0], r[1], y[0], y[1], r[0], r[1]]);
        self.xi = self.x_hat;
        self.w_hat = Vector2::zeros();
        self.jacobian_age = 0;
        self.newton_age = 0;
        self.logistic_cache = LogisticCache::empty();
        self.diag.singular_jacobian_at = None;
    }

    /// The identifier weights and the VSC gains back at their initial values.
    pub fn reset_weights(&mut self) {
        self.identifier = self.identifier0.clone();
        self.k_vsc = [[[0.0; 5]; 2]; 4];
        self.jacobian_age = 0;
        self.newton_age = 0;
    }

    /// The observer correction of (7) at a sample instant with the measurement y, after a model
    /// prediction over `dt` (the discrete gain places the poles at exp(−p·dt) for that interval),
    /// watched by the supervisor if it is on: a runaway re-initialises x̂ and ξ from y, and the
    /// action is returned and counted. The first call starts the observer (x̂1 = ξ1 = y with
    /// `observer.init_from_y`).
    pub fn correct(&mut self, y: [f64; 2], dt: f64) -> Option<SupervisorCause> {
        let yv = Vector2::new(y[0], y[1]);
        if !self.started && self.params.observer.init_from_y {
            for (o, &y) in y.iter().enumerate() {
                self.x_hat[o] = y;
                self.xi[o] = y;
                if self.identifier.spring_deflection {
                    // The motors start aligned with the links (no deflection, D21).
                    self.x_hat[4 + o] = y;
                    self.xi[4 + o] = y;
                }
            }
        }
        // The backward difference of y for a re-initialisation (0 across a jump of y, which is
        // no rate of the arm).
        let step = yv - self.y_prev;
        self.y_rate = if self.started
            && dt > 0.0
            && step
                .iter()
                .all(|d| d.abs() <= self.params.supervisor.innovation_limit)
        {
            step / dt
        } else {
            Vector2::zeros()
        };
        self.started = true;
        self.y_prev = yv;
        let sup = self.params.supervisor;
        let on = sup.enabled;
        let mut cause = None;
        if on {
            let innovation = (y[0] - self.x_hat[0])
                .abs()
                .max((y[1] - self.x_hat[1]).abs());
            if !self.x_hat.iter().all(|v| v.is_finite()) {
                cause = Some(SupervisorCause::NonFinite);
            } else if innovation > sup.innovation_limit {
                cause = Some(SupervisorCause::Innovation(innovation));
            }
        }
        if cause.is_none() {
            self.set_observer_gain(dt);
            self.observer_correct(&yv);
            if on {
                if self.diag.singular_jacobian_at.is_some() {
                    cause = Some(SupervisorCause::SingularJacobian);
                } else {
                    let rate = [2, 3, 6, 7]
                        .iter()
                        .fold(0.0f64, |m, &k| m.max(self.x_hat[k].abs()));
                    if rate.is_nan() || rate > sup.rate_limit {
                        cause = Some(SupervisorCause::Rate(rate));
                    }
                }
            }
        }
        if let Some(c) = cause {
            self.reinitialize_from(y);
            return Some(c);
        }
        // The open-loop identifier (4)–(5) drifts from the arm with any model error: it is
        // re-synchronised to x̂ when its output is farther than the innovation limit from y (a
        // routine step of the identifier, counted in `xi_resets`, not logged).
        if on {
            let drift = (y[0] - self.xi[0]).abs().max((y[1] - self.xi[1]).abs());
            if drift.is_nan() || drift > sup.innovation_limit {
                self.xi = self.x_hat;
                self.xi_resets += 1;
            }
        }
        None
    }
}
