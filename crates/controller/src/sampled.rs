//! The sampled controller around a control law: the sample clock, the reference of Section IV
//! (or an external command through the same prefilter), the input saturation ±u_max of
//! Section IV, and health signals. Plain Rust, no FMI types.
//!
//! The control law, the paper's backstepping HODNN output feedback ([`super::hodnn`]) or the
//! link-angle PD baseline, runs once per sample instant t_k = t0 + k·T_s with the measurement
//! y(t_k); its output u_k is held until the next instant.

use crate::baseline::{PdGains, PdState};
use crate::hodnn::{HodnnController, HodnnParams};
use crate::reference::{Prefilter, ReferenceParams, ReferenceSource};

flexible_joint_common::int_enum! {
    /// The control law.
    pub enum ControlLaw {
        /// Section III: HODNN identifier (4)–(5), observer (7), backstepping (8), adaptation (9).
        Hodnn = 0,
        /// The link-angle PD baseline (not in the paper).
        Pd = 1,
    }
}

flexible_joint_common::codec_struct! {
    /// Every parameter of the controller: the sample clock, the saturation, the reference and the
    /// control law's own.
    #[derive(Debug, Clone, PartialEq)]
    pub struct ControllerParams {
        pub law: ControlLaw,
        /// T_s (Section IV: 1 ms).
        pub sample_period: f64,
        /// ±u_max (Section IV: 15 N·m).
        pub u_max: f64,
        /// |θi − θdi| above which the tracking alarm is raised (rad).
        pub error_threshold: f64,
        /// θd: the square wave of Section IV or an external command, through the prefilter.
        pub reference: ReferenceParams,
        /// The HODNN law's parameters.
        pub hodnn: HodnnParams,
        /// The link-angle PD law.
        pub pd: PdGains,
    }
}

impl ControllerParams {
    /// The values are usable (the FMI layer refuses non-finite numbers); an error names the
    /// field of `ControllerParams` it refuses (`reference.pole`).
    pub fn validate(&self) -> Result<(), (&'static str, f64, &'static str)> {
        if self.sample_period <= 0.0 {
            return Err(("sample_period", self.sample_period, "must be positive"));
        }
        if self.u_max <= 0.0 {
            return Err(("u_max", self.u_max, "must be positive"));
        }
        let r = &self.reference;
        if r.pole <= 0.0 {
            return Err(("reference.pole", r.pole, "must be positive"));
        }
        if r.source == ReferenceSource::SquareWave && r.period <= 0.0 {
            return Err(("reference.period", r.period, "must be positive"));
        }
        if self.pd.derivative_time_constant < 0.0 {
            return Err((
                "pd.derivative_time_constant",
                self.pd.derivative_time_constant,
                "must not be negative",
            ));
        }
        Ok(())
    }
}

flexible_joint_common::codec_struct! {
    /// Everything that changes from sample to sample (plain data, no heap: cloning is a copy).
    #[derive(Debug, Clone, PartialEq)]
    pub struct ControllerState {
        /// The HODNN law (observer, identifier, weights).
        pub hodnn: HodnnController,
        /// Index of the next sample instant.
        pub next_sample: u64,
        pub reference: [Prefilter; 2],
        pub pd: PdState,
        /// u_k, held between samples (saturated).
        pub output: [f64; 2],
        /// θd at the last sample.
        pub theta_d: [f64; 2],
        /// y − θd at the last sample.
        pub tracking_error: [f64; 2],
        pub saturated: bool,
        /// Samples so far, and how many of them had |u| at the limit.
        pub samples: u64,
        pub saturated_samples: u64,
        pub alarm: bool,
        /// The time at which the alarm was first raised (for the warning).
        pub alarm_time: Option<f64>,
    }
}

/// A sample whose control u is not finite.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleFailure {
    /// The sample instant.
    pub time: f64,
    /// What broke: the matrix or state, named.
    pub cause: String,
}

impl ControllerState {
    /// The fraction of the samples so far with |u| at the limit.
    pub fn saturation_fraction(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            self.saturated_samples as f64 / self.samples as f64
        }
    }
}

flexible_joint_common::codec_struct! {
    /// The measured inputs of one sample.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Measurement {
        /// y = θ1, θ2 (rad).
        pub y: [f64; 2],
        /// The external command (rad), used when the reference source is external.
        pub command: [f64; 2],
    }
}

#[derive(Debug, Clone)]
pub struct SampledController {
    pub params: ControllerParams,
    start_time: f64,
    /// The committed state. Boxed, as is `pending`: a step swaps the two pointers instead of
    /// moving kilobytes of state.
    pub state: Box<ControllerState>,
    /// Where the samples of a step (or the tentative sample, see
    /// [`SampledController::prepare`]) are computed before they are committed.
    pending: Box<ControllerState>,
    /// Whether `pending` holds the sample due now, made by `prepare`.
    pending_ready: bool,
}

impl SampledController {
    pub fn new(params: ControllerParams) -> Self {
        let state = Box::new(Self::initial_state(&params));
        let mut c = SampledController {
            pending: state.clone(),
            state,
            params,
            start_time: 0.0,
            pending_ready: false,
        };
        c.initialize(0.0);
        c
    }

    fn initial_state(p: &ControllerParams) -> ControllerState {
        ControllerState {
            hodnn: HodnnController::new(p.hodnn.clone(), p.sample_period, p.u_max),
            next_sample: 0,
            reference: [Prefilter::new(p.reference.pole); 2],
            pd: PdState::default(),
            output: [0.0; 2],
            theta_d: [0.0; 2],
            tracking_error: [0.0; 2],
            saturated: false,
            samples: 0,
            saturated_samples: 0,
            alarm: false,
            alarm_time: None,
        }
    }

    pub fn initialize(&mut self, start_time: f64) {
        self.start_time = start_time;
        *self.state = Self::initial_state(&self.params);
        self.pending_ready = false;
    }

    /// The time of sample instant k.
    pub fn sample_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.params.sample_period
    }

    /// Whether the next sample instant is at `t` (within a millionth of a sample period).
    pub fn sample_due_at(&self, t: f64) -> bool {
        (self.sample_time(self.state.next_sample) - t).abs() <= 1e-6 * self.params.sample_period
    }

    /// Runs the sample instant due at t_k on `state` with measurement `m`.
    fn sample(p: &ControllerParams, start_time: f64, state: &mut ControllerState, m: &Measurement) {
        let t = start_time + state.next_sample as f64 * p.sample_period;
        let ts = p.sample_period;
        // The reference at t_k: the prefilter's state (θd and derivatives), driven by the input
        // held from t_k on.
        let mut reference = [[0.0; 4]; 2];
        let mut reference5 = [[0.0; 5]; 2];
        for (i, filter) in state.reference.iter_mut().enumerate() {
            let input = p.reference.prefilter_input(t - start_time, m.command[i]);
            filter.set_input(input);
            reference[i] = filter.derivatives();
            let [r0, r1, r2, r3] = reference[i];
            reference5[i] = [r0, r1, r2, r3, filter.snap()];
        }
        let raw = match p.law {
            ControlLaw::Pd => state
                .pd
                .control(&p.pd, ts, m.y, [reference[0], reference[1]]),
            ControlLaw::Hodnn => state.hodnn.sample(t, m.y, reference5),
        };
        let mut saturated = false;
        for i in 0..2 {
            let u = raw[i].clamp(-p.u_max, p.u_max);
            saturated |= u.abs() >= p.u_max;
            state.output[i] = u;
            state.theta_d[i] = reference[i][0];
            state.tracking_error[i] = m.y[i] - reference[i][0];
        }
        state.saturated = saturated;
        state.samples += 1;
        state.saturated_samples += saturated as u64;
        if !state.alarm
            && state
                .tracking_error
                .iter()
                .any(|e| e.abs() > p.error_threshold)
        {
            state.alarm = true;
            state.alarm_time = Some(t);
        }
        for filter in state.reference.iter_mut() {
            filter.advance(ts);
        }
        state.next_sample += 1;
    }

    /// The state after the sample due now, without changing `self`.
    pub fn tentative(&self, m: &Measurement) -> ControllerState {
        let mut s = (*self.state).clone();
        Self::sample(&self.params, self.start_time, &mut s, m);
        s
    }

    /// Computes the sample due now for `m` without committing it (an output read before the
    /// step: u_k from the present y_k); the next [`SampledController::advance`] with
    /// `prepared` commits it. Returns the tentative state.
    pub fn prepare(&mut self, m: &Measurement) -> &ControllerState {
        self.pending.clone_from(&self.state);
        Self::sample(&self.params, self.start_time, &mut self.pending, m);
        self.pending_ready = true;
        &self.pending
    }

    /// The tentative state made by the last [`SampledController::prepare`], if it is still
    /// to be committed.
    pub fn prepared(&self) -> Option<&ControllerState> {
        self.pending_ready.then_some(&*self.pending)
    }

    /// Drops the tentative state (the measurement or the parameters changed).
    pub fn discard_prepared(&mut self) {
        self.pending_ready = false;
    }

    /// Installs a tentative state (restoring an FMU state).
    pub fn restore_prepared(&mut self, state: Option<ControllerState>) {
        self.pending_ready = state.is_some();
        if let Some(s) = state {
            *self.pending = s;
        }
    }

    /// The most sample instants one call of [`SampledController::advance`] runs.
    pub const MAX_SAMPLES_PER_STEP: f64 = 1e7;

    /// Whether a step of `h` has at most [`Self::MAX_SAMPLES_PER_STEP`] sample instants.
    pub fn step_is_tractable(&self, h: f64) -> bool {
        h / self.params.sample_period <= Self::MAX_SAMPLES_PER_STEP
    }

    /// Runs every sample instant in [t, t + h) with the measurement held, then holds u.
    /// With `prepared`, the first sample is the one [`SampledController::prepare`] made for the
    /// same measurement at t (if it is still there). If a sample yields a non-finite u, the
    /// committed state does not change and the cause is returned.
    pub fn advance(
        &mut self,
        t: f64,
        h: f64,
        m: &Measurement,
        prepared: bool,
    ) -> Result<(), SampleFailure> {
        if !(prepared && self.pending_ready) {
            self.pending.clone_from(&self.state);
        }
        self.pending_ready = false;
        if let Some(f) = self.failure(&self.pending) {
            return Err(f);
        }
        let end = t + h - 1e-6 * self.params.sample_period;
        while self.sample_time(self.pending.next_sample) < end {
            Self::sample(&self.params, self.start_time, &mut self.pending, m);
            if let Some(f) = self.failure(&self.pending) {
                return Err(f);
            }
        }
        std::mem::swap(&mut self.state, &mut self.pending);
        Ok(())
    }

    /// The cause, if the last sample of `state` produced a non-finite u.
    fn failure(&self, state: &ControllerState) -> Option<SampleFailure> {
        if state.output.iter().all(|u| u.is_finite()) {
            return None;
        }
        let cause = match self.params.law {
            ControlLaw::Hodnn => state.hodnn.failure_cause(),
            ControlLaw::Pd => "the PD law".to_string(),
        };
        Some(SampleFailure {
            time: self.sample_time(state.next_sample.saturating_sub(1)),
            cause,
        })
    }

    /// The fraction of samples so far with |u| at the limit.
    pub fn saturation_fraction(&self) -> f64 {
        self.state.saturation_fraction()
    }
}

/// The committed state only: a tentative one is the caller's to keep
/// ([`SampledController::prepared`], [`SampledController::restore_prepared`]).
impl flexible_joint_common::codec::Codec for SampledController {
    fn encode(&self, out: &mut Vec<u8>) {
        self.params.encode(out);
        self.start_time.encode(out);
        self.state.encode(out);
    }
    fn decode(
        r: &mut flexible_joint_common::codec::Reader,
    ) -> Result<Self, flexible_joint_common::codec::DecodeError> {
        let params = ControllerParams::decode(r)?;
        let start_time = f64::decode(r)?;
        let state = Box::new(ControllerState::decode(r)?);
        Ok(SampledController {
            params,
            start_time,
            pending: state.clone(),
            state,
            pending_ready: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn still(y: [f64; 2]) -> Measurement {
        Measurement {
            y,
            command: [0.0; 2],
        }
    }

    #[test]
    fn one_sample_per_period_whatever_the_step() {
        let mut a = SampledController::new(ControllerParams::default_configuration());
        let mut b = a.clone();
        let m = still([0.1, -0.2]);
        for k in 0..100 {
            a.advance(k as f64 * 0.001, 0.001, &m, false).unwrap();
        }
        for k in 0..20 {
            b.advance(k as f64 * 0.005, 0.005, &m, false).unwrap();
        }
        assert_eq!(a.state.samples, 100);
        assert_eq!(a.state, b.state);
    }

    #[test]
    fn a_tentative_sample_equals_the_committed_one() {
        let mut a = SampledController::new(ControllerParams::default_configuration());
        let mut b = a.clone();
        let m = still([0.3, 0.1]);
        let tentative = a.tentative(&m);
        assert_eq!(a.prepare(&m), &tentative);
        a.advance(0.0, 0.001, &m, true).unwrap();
        b.advance(0.0, 0.001, &m, false).unwrap();
        assert_eq!(a.state, b.state);
        assert_eq!(*a.state, tentative);
        assert!(
            a.prepared().is_none(),
            "a commit consumes the tentative sample"
        );
        // A second sample; then a tentative sample that is discarded is not committed.
        let m2 = still([0.2, 0.05]);
        a.prepare(&m2);
        a.advance(0.001, 0.001, &m2, true).unwrap();
        b.advance(0.001, 0.001, &m2, false).unwrap();
        assert_eq!(a.state, b.state);
        a.prepare(&still([5.0, 5.0]));
        a.discard_prepared();
        a.advance(0.002, 0.001, &m2, true).unwrap();
        b.advance(0.002, 0.001, &m2, false).unwrap();
        assert_eq!(a.state, b.state);
    }

    #[test]
    fn output_is_saturated_at_u_max() {
        let mut p = ControllerParams::default_configuration();
        p.u_max = 0.5;
        let mut c = SampledController::new(p);
        c.advance(0.0, 0.001, &still([-5.0, 5.0]), false).unwrap();
        assert_eq!(c.state.output, [0.5, -0.5]);
        assert!(c.state.saturated);
        assert_eq!(c.saturation_fraction(), 1.0);
    }

    #[test]
    fn the_alarm_is_raised_once_with_its_time() {
        let mut p = ControllerParams::default_configuration();
        p.error_threshold = 0.5;
        let mut c = SampledController::new(p);
        c.advance(0.0, 0.003, &still([0.0, 0.0]), false).unwrap();
        assert!(!c.state.alarm);
        c.advance(0.003, 0.002, &still([0.0, 2.0]), false).unwrap();
        assert!(c.state.alarm);
        assert_eq!(c.state.alarm_time, Some(0.003));
    }

    #[test]
    fn external_command_is_tracked_with_unit_gain() {
        let mut p = ControllerParams::default_configuration();
        p.reference.source = ReferenceSource::External;
        let mut c = SampledController::new(p);
        let m = Measurement {
            y: [0.0; 2],
            command: [0.7, -0.2],
        };
        c.advance(0.0, 10.0, &m, false).unwrap();
        assert!((c.state.theta_d[0] - 0.7).abs() < 1e-4);
        assert!((c.state.theta_d[1] + 0.2).abs() < 1e-4);
    }
}
