//! The sampled controller around a control law: its timing, the reference of Section IV (or an
//! external command through the same prefilter), the input saturation ±u_max of Section IV,
//! and health signals. Plain Rust, no FMI types.
//!
//! Timing (docs/paper-notes.md, D11 and D12): the outputs never depend on the inputs of the same
//! instant. A communication step [t, t + h) ([`SampledController::advance`])
//! 1. corrects the observer with the measurement y(t) if t is a sample instant (the instant the
//!    present u was put out at);
//! 2. predicts x̂ over [t, t + h] with the model and the u actually held over the step;
//! 3. if a sample is due at t + h (t + h ≥ t0 + k·T_s), computes u for t + h from x̂ predicted to
//!    t + h and θd(t + h) ([`OutputTiming::Predicted`]), saturates it and puts it out; it is held
//!    from t + h until the next sample.
//!
//! So a master that sets y before it reads u and one that reads u first give the same loop; a
//! step of n·T_s is one control period of n·T_s (the u the master holds over it is the one the
//! controller assumes); steps shorter than T_s hold u between the sample instants. u(t0) = 0.

use crate::baseline::{PdGains, PdState};
use crate::edge_read::MAX_READ_PERIOD;
use crate::hodnn::{HodnnController, HodnnParams};
use crate::reference::{Prefilter, ReferenceParams, ReferenceSource, TransitionCache};
use crate::supervisor::SupervisorCause;

mod edge;
pub use edge::{set_g2_factor, EdgeParams, EdgeState, TakenStep};

flexible_joint_common::int_enum! {
    /// The control law.
    pub enum ControlLaw {
        /// Section III: HODNN identifier (4)–(5), observer (7), backstepping (8), adaptation (9).
        Hodnn = 0,
        /// The link-angle PD baseline (not in the paper).
        Pd = 1,
    }
}

flexible_joint_common::int_enum! {
    /// Which x̂ and θd the control law at the end of a step uses.
    pub enum OutputTiming {
        /// u for t + h from x̂ predicted to t + h with the u held over the step, and θd(t + h).
        Predicted = 0,
        /// u from the corrected x̂(t) and θd(t), put out at t + h: a plain sample of
        /// computational delay (for comparison).
        Delayed = 1,
    }
}

flexible_joint_common::codec_struct! {
    /// Every parameter of the controller: the sample clock, the saturation, the reference and the
    /// control law's own.
    #[derive(Debug, Clone, PartialEq)]
    pub struct ControllerParams {
        pub law: ControlLaw,
        /// T_s (Section IV: 1 ms): u changes at most once per sample period.
        pub sample_period: f64,
        /// The longest communication step served (s); a longer one is refused.
        pub max_communication_step: f64,
        /// Which x̂ the control law uses.
        pub output_timing: OutputTiming,
        /// ±u_max (Section IV: 15 N·m).
        pub u_max: f64,
        /// The largest change of the torque put out per second (N·m/s; 0 = none, the paper;
        /// docs/paper-notes.md D24): an actuator's slew limit, which the observer is told.
        pub u_slew_rate: f64,
        /// |θi − θdi| above which the tracking alarm is raised (rad).
        pub error_threshold: f64,
        /// θd: the square wave of Section IV or an external command, through the prefilter.
        pub reference: ReferenceParams,
        /// The HODNN law's parameters.
        pub hodnn: HodnnParams,
        /// The link-angle PD law.
        pub pd: PdGains,
        /// The answer to a payload edge (docs/paper-notes.md D26–D28).
        pub edge: EdgeParams,
    }
}

impl ControllerParams {
    /// The values are usable (the FMI layer refuses non-finite numbers); an error names the
    /// field of `ControllerParams` it refuses (`reference.pole`).
    pub fn validate(&self) -> Result<(), (&'static str, f64, &'static str)> {
        if self.sample_period <= 0.0 {
            return Err(("sample_period", self.sample_period, "must be positive"));
        }
        if self.max_communication_step <= 0.0 {
            return Err((
                "max_communication_step",
                self.max_communication_step,
                "must be positive",
            ));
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
        let e = &self.edge;
        for (name, value) in [
            ("edge.fit_payload", e.fit_payload),
            ("edge.hold", e.hold),
            ("edge.threshold", e.threshold),
            ("edge.programme_u_max", e.programme_u_max),
            ("edge.programme_period", e.programme_period),
        ] {
            if value <= 0.0 {
                return Err((name, value, "must be positive"));
            }
        }
        if !(0.0..=MAX_READ_PERIOD).contains(&e.read_period) {
            return Err((
                "edge.read_period",
                e.read_period,
                "must be within 0 and 0.003 s (a window of 30 ms must hold 8 kept samples)",
            ));
        }
        if e.programme_abort < 0.0 {
            return Err((
                "edge.programme_abort",
                e.programme_abort,
                "must not be negative",
            ));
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
    /// Everything that changes from step to step (plain data, no heap: cloning is a copy).
    #[derive(Debug, Clone, PartialEq)]
    pub struct ControllerState {
        /// The HODNN law (observer, identifier, weights).
        pub hodnn: HodnnController,
        /// Index of the next sample instant.
        pub next_sample: u64,
        pub reference: [Prefilter; 2],
        pub pd: PdState,
        /// The u put out at the last sample, held until the next (saturated).
        pub output: [f64; 2],
        /// θd at the present time (the end of the last step).
        pub theta_d: [f64; 2],
        /// y − θd at the last sample instant.
        pub tracking_error: [f64; 2],
        /// Whether the present time is a sample instant whose measurement corrects the observer.
        pub correction_due: bool,
        /// The time since x̂ and ξ were last predicted: they are predicted to the next sample
        /// instant in one go at the end of the step that reaches it, so that a sample's
        /// prediction does not depend on how the master's steps divide the sample period (and
        /// x̂, like every output, is a sample held until the next one).
        pub unpredicted: f64,
        /// The last correction and the last u put out (times).
        pub last_correction: Option<f64>,
        pub last_update: f64,
        /// The measurement of the last sample instant.
        pub y_sampled: [f64; 2],
        /// u computed at the sample instant for the next one ([`OutputTiming::Delayed`]).
        pub pending_u: [f64; 2],
        /// Supervisor actions so far, and the time of the last.
        pub supervisor_actions: u64,
        pub supervisor_last_time: Option<f64>,
        /// The last action of the tracking supervisor.
        pub tracking_reset_time: Option<f64>,
        /// The first time the reference asked for more than `reference.limit`.
        pub reference_clamped_time: Option<f64>,
        pub saturated: bool,
        /// Samples so far, and how many of them had |u| at the limit.
        pub samples: u64,
        pub saturated_samples: u64,
        pub alarm: bool,
        /// The time at which the alarm was first raised (for the warning).
        pub alarm_time: Option<f64>,
    }
}

/// A sample whose control u is not finite (the supervisor off).
#[derive(Debug, Clone, PartialEq)]
pub struct SampleFailure {
    /// The instant u was due at.
    pub time: f64,
    /// What broke: the matrix or state, named.
    pub cause: String,
}

/// What the supervisor did during one step: how many actions, and the first with its time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    pub actions: u32,
    pub first: Option<(f64, SupervisorCause)>,
}

impl StepReport {
    fn add(&mut self, t: f64, cause: SupervisorCause) {
        self.actions += 1;
        if self.first.is_none() {
            self.first = Some((t, cause));
        }
    }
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
    /// The measured inputs, set at the start of a step.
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
    /// The committed state. Boxed, as is `pending`: a step that may fail swaps the two pointers
    /// instead of moving kilobytes of state.
    pub state: Box<ControllerState>,
    /// Where a step is computed before it is committed.
    pending: Box<ControllerState>,
    /// The prefilters' last transition matrix (not state: a function of the pole and step).
    transitions: TransitionCache,
    /// The answer to a payload edge: its state (part of the FMU state) and scratch.
    edge: Box<edge::EdgeRuntime>,
}

impl SampledController {
    pub fn new(params: ControllerParams) -> Self {
        let state = Box::new(Self::initial_state(&params, 0.0));
        let mut c = SampledController {
            pending: state.clone(),
            edge: Box::new(edge::EdgeRuntime::new(&params, &state)),
            state,
            params,
            start_time: 0.0,
            transitions: TransitionCache::default(),
        };
        c.initialize(0.0);
        c
    }

    fn initial_state(p: &ControllerParams, start_time: f64) -> ControllerState {
        ControllerState {
            hodnn: HodnnController::new(p.hodnn.clone(), p.sample_period, p.u_max),
            next_sample: 1,
            reference: [Prefilter::new(p.reference.pole); 2],
            pd: PdState::default(),
            output: [0.0; 2],
            theta_d: [0.0; 2],
            tracking_error: [0.0; 2],
            correction_due: true,
            unpredicted: 0.0,
            last_correction: None,
            last_update: start_time,
            y_sampled: [0.0; 2],
            pending_u: [0.0; 2],
            supervisor_actions: 0,
            supervisor_last_time: None,
            tracking_reset_time: None,
            reference_clamped_time: None,
            saturated: false,
            samples: 0,
            saturated_samples: 0,
            alarm: false,
            alarm_time: None,
        }
    }

    pub fn initialize(&mut self, start_time: f64) {
        self.start_time = start_time;
        *self.state = Self::initial_state(&self.params, start_time);
        self.edge.reset(&self.params, &self.state);
    }

    /// The answer to a payload edge so far: reads, re-runs, programme solves, programmes given
    /// back to (8) early.
    pub fn edge_counts(&self) -> [u64; 4] {
        let e = &self.edge.state;
        [e.reads, e.reruns, e.solves, e.aborts]
    }

    /// The state of the answer to a payload edge.
    pub fn edge_state(&self) -> &EdgeState {
        &self.edge.state
    }

    /// The time of sample instant k.
    pub fn sample_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.params.sample_period
    }

    /// The most internal substeps (of at most a sample period) one step may take.
    pub const MAX_SUBSTEPS_PER_STEP: f64 = 1e5;

    /// The longest step served: `max_communication_step`, and at most
    /// [`Self::MAX_SUBSTEPS_PER_STEP`] sample periods.
    pub fn longest_step(&self) -> f64 {
        let p = &self.params;
        p.max_communication_step
            .min(Self::MAX_SUBSTEPS_PER_STEP * p.sample_period)
    }

    /// Whether a step of `h` is served.
    pub fn step_is_served(&self, h: f64) -> bool {
        h <= self.longest_step() * (1.0 + 1e-9)
    }

    /// Sets the prefilter inputs for time `t`.
    fn set_reference_input(
        p: &ControllerParams,
        start_time: f64,
        filters: &mut [Prefilter; 2],
        t: f64,
        command: &[f64; 2],
    ) {
        for (i, filter) in filters.iter_mut().enumerate() {
            filter.set_input(p.reference.prefilter_input(t - start_time, command[i]));
        }
    }

    /// Advances the prefilters over [t, t + h) with the input of each instant: the command held
    /// over the step, or the square wave split at its edges inside the step, so that θd does
    /// not depend on where the master's communication points fall.
    fn advance_reference(
        p: &ControllerParams,
        start_time: f64,
        filters: &mut [Prefilter; 2],
        cache: &mut TransitionCache,
        t: f64,
        h: f64,
        command: &[f64; 2],
    ) {
        let end = t + h;
        let mut now = t;
        loop {
            Self::set_reference_input(p, start_time, filters, now, command);
            let until = match p.reference.next_change(now - start_time) {
                Some(edge) if start_time + edge < end - 1e-9 => start_time + edge,
                _ => end,
            };
            let dt = if now == t && until == end {
                h
            } else {
                until - now
            };
            for filter in filters.iter_mut() {
                filter.advance_by(cache.transition(filter, dt));
            }
            if until == end {
                return;
            }
            now = until;
        }
    }

    /// The reference at time `t` (the prefilter's state is at t): [θd, θ̇d, θ̈d, θd⁽³⁾] and the
    /// same with θd⁽⁴⁾, the prefilter inputs set for t.
    fn reference_at(
        p: &ControllerParams,
        start_time: f64,
        filters: &mut [Prefilter; 2],
        t: f64,
        command: &[f64; 2],
    ) -> ([[f64; 4]; 2], [[f64; 5]; 2]) {
        Self::set_reference_input(p, start_time, filters, t, command);
        let mut reference = [[0.0; 4]; 2];
        let mut reference5 = [[0.0; 5]; 2];
        for (i, filter) in filters.iter().enumerate() {
            reference[i] = filter.derivatives();
            let [r0, r1, r2, r3] = reference[i];
            reference5[i] = [r0, r1, r2, r3, filter.snap()];
        }
        (reference, reference5)
    }

    /// The control law at the present x̂ for `reference`, over `dt` since the last control, with
    /// the supervisor's fallbacks when its u is not finite (x̂ from y, then the initial weights,
    /// then u = 0).
    #[allow(clippy::too_many_arguments)]
    fn control(
        p: &ControllerParams,
        state: &mut ControllerState,
        reference: &[[f64; 4]; 2],
        reference5: &[[f64; 5]; 2],
        dt: f64,
        t: f64,
        report: &mut StepReport,
    ) -> [f64; 2] {
        let y = state.y_sampled;
        match p.law {
            ControlLaw::Pd => state.pd.control(&p.pd, dt, y, *reference),
            ControlLaw::Hodnn => {
                let h = &mut state.hodnn;
                let mut u = h.control(*reference5, dt);
                if !p.hodnn.supervisor.enabled {
                    return u;
                }
                let finite = |u: &[f64; 2]| u.iter().all(|v| v.is_finite());
                if !finite(&u) {
                    report.add(t, SupervisorCause::Control);
                    h.reinitialize_from(y);
                    u = h.control(*reference5, dt);
                }
                if !finite(&u) {
                    report.add(t, SupervisorCause::Weights);
                    h.reset_weights();
                    h.reinitialize_from(y);
                    u = h.control(*reference5, dt);
                }
                if !finite(&u) {
                    report.add(t, SupervisorCause::ZeroTorque);
                    u = [0.0; 2];
                }
                u
            }
        }
    }

    /// Step 1 of [`SampledController::advance`]: the sample instant t, its correction with
    /// y(t), the health signals and the tracking supervisor.
    fn sample_instant(
        p: &ControllerParams,
        start: f64,
        s: &mut ControllerState,
        t: f64,
        h: f64,
        m: &Measurement,
        report: &mut StepReport,
    ) {
        let ts = p.sample_period;
        if s.last_correction.is_none() && p.reference.init_from_y {
            for (filter, y) in s.reference.iter_mut().zip(m.y) {
                filter.reset_to(y);
            }
        }
        let dt_c = s.last_correction.map_or(ts, |tc| t - tc);
        for i in 0..2 {
            s.tracking_error[i] = m.y[i] - s.reference[i].output();
        }
        if !s.alarm && s.tracking_error.iter().any(|e| e.abs() > p.error_threshold) {
            s.alarm = true;
            s.alarm_time = Some(t);
        }
        s.y_sampled = m.y;
        let sup = p.hodnn.supervisor;
        if p.law == ControlLaw::Hodnn {
            if let Some(c) = s.hodnn.correct(m.y, dt_c) {
                report.add(t, c);
            }
            let err = s.tracking_error[0].abs().max(s.tracking_error[1].abs());
            let ready = s.tracking_reset_time.is_none_or(|t0| t - t0 >= sup.holdoff);
            if sup.enabled && sup.error_limit > 0.0 && err > sup.error_limit && ready {
                report.add(t, SupervisorCause::Tracking(err));
                s.tracking_reset_time = Some(t);
                s.hodnn.reset_weights();
                for (i, filter) in s.reference.iter_mut().enumerate() {
                    filter.reset_to_moving(m.y[i], s.hodnn.x_hat[2 + i]);
                }
            }
        }
        s.last_correction = Some(t);
        s.correction_due = false;
        if s.reference_clamped_time.is_none() && p.reference.passes_limit(&m.command) {
            s.reference_clamped_time = Some(t);
        }
        if p.output_timing == OutputTiming::Delayed {
            let (reference, reference5) =
                Self::reference_at(p, start, &mut s.reference, t, &m.command);
            let dt_u = (t + h - s.last_update).max(ts);
            s.pending_u = Self::control(p, s, &reference, &reference5, dt_u, t, report);
        }
    }

    /// One communication step [t, t + h) with the measurement `m` set at t (see the module
    /// documentation), with the answer to a payload edge when it is on ([`EdgeParams`]). If the
    /// control law yields a non-finite u (the supervisor off), the committed state does not
    /// change and the cause is returned.
    pub fn advance(
        &mut self,
        t: f64,
        h: f64,
        m: &Measurement,
    ) -> Result<StepReport, SampleFailure> {
        if self.edge_active() {
            self.advance_with_edge(t, h, m)
        } else {
            self.advance_core(t, h, m)
        }
    }

    /// [`SampledController::advance`] without the answer to an edge.
    fn advance_core(
        &mut self,
        t: f64,
        h: f64,
        m: &Measurement,
    ) -> Result<StepReport, SampleFailure> {
        let p = &self.params;
        let ts = p.sample_period;
        let start = self.start_time;
        // With the supervisor on, the HODNN law's u is finite whatever happens (its last
        // fallback is u = 0, applied here too): the step cannot fail, and is computed on the
        // committed state itself. Otherwise on a copy, committed only if the step succeeds.
        let infallible = p.law == ControlLaw::Hodnn && p.hodnn.supervisor.enabled;
        let s = if infallible {
            &mut *self.state
        } else {
            self.pending.clone_from(&self.state);
            &mut *self.pending
        };
        let mut report = StepReport::default();
        // 1. The sample instant t.
        if s.correction_due {
            Self::sample_instant(p, start, s, t, h, m, &mut report);
        }
        // 2. The reference over the step; the prediction waits for the sample instant.
        s.unpredicted += h;
        Self::advance_reference(
            p,
            start,
            &mut s.reference,
            &mut self.transitions,
            t,
            h,
            &m.command,
        );
        let end = t + h;
        // 3. A sample due at t + h: x̂ and ξ predicted to it with the u held, and u for t + h.
        if end >= start + s.next_sample as f64 * ts - 1e-6 * ts {
            if p.law == ControlLaw::Hodnn {
                s.hodnn.predict(s.unpredicted, ts);
            }
            s.unpredicted = 0.0;
            let dt_u = end - s.last_update;
            let raw = match p.output_timing {
                OutputTiming::Predicted => {
                    let (reference, reference5) =
                        Self::reference_at(p, start, &mut s.reference, end, &m.command);
                    Self::control(p, s, &reference, &reference5, dt_u, end, &mut report)
                }
                OutputTiming::Delayed => s.pending_u,
            };
            // The torque put out is the law's u over the governor's factor λ (1 unless the
            // governor acts: the law then saturates at ±λ·u_max).
            let previous = s.output;
            let mut saturated = false;
            let slew = if p.u_slew_rate > 0.0 && s.samples > 0 {
                p.u_slew_rate * dt_u
            } else {
                f64::INFINITY
            };
            for (o, raw) in raw.iter().enumerate() {
                let u = (raw / s.hodnn.governor.factor[o]).clamp(-p.u_max, p.u_max);
                let u = u.clamp(previous[o] - slew, previous[o] + slew);
                saturated |= u.abs() >= p.u_max;
                s.output[o] = u;
            }
            if infallible && !s.output.iter().all(|u| u.is_finite()) {
                report.add(end, SupervisorCause::ZeroTorque);
                for (o, u) in s.output.iter_mut().enumerate() {
                    *u = 0.0f64.clamp(previous[o] - slew, previous[o] + slew);
                }
                saturated = false;
            }
            if !s.output.iter().all(|u| u.is_finite()) {
                let cause = match p.law {
                    ControlLaw::Hodnn => s.hodnn.failure_cause(),
                    ControlLaw::Pd => "the PD law".to_string(),
                };
                return Err(SampleFailure { time: end, cause });
            }
            if p.law == ControlLaw::Hodnn {
                s.hodnn.hold(s.output);
                let governor = &p.hodnn.governor;
                if governor.enabled && s.samples > 0 {
                    let error = s.tracking_error[0].abs().max(s.tracking_error[1].abs());
                    let episode = s
                        .hodnn
                        .governor
                        .update(governor, &s.output, &previous, dt_u, error);
                    if let Some((o, level)) = episode {
                        report.add(end, SupervisorCause::Governor(o, level));
                    }
                }
            }
            s.saturated = saturated;
            s.samples += 1;
            s.saturated_samples += saturated as u64;
            s.last_update = end;
            s.next_sample = ((end - start) / ts + 1e-6).floor() as u64 + 1;
            s.correction_due = true;
        }
        for i in 0..2 {
            s.theta_d[i] = s.reference[i].output();
        }
        if report.actions > 0 {
            s.supervisor_actions += report.actions as u64;
            s.supervisor_last_time = report.first.map(|f| f.0);
        }
        if !infallible {
            std::mem::swap(&mut self.state, &mut self.pending);
        }
        Ok(report)
    }

    /// The fraction of samples so far with |u| at the limit.
    pub fn saturation_fraction(&self) -> f64 {
        self.state.saturation_fraction()
    }
}

/// The parameters, the start time and the committed state.
impl flexible_joint_common::codec::Codec for SampledController {
    fn encode(&self, out: &mut Vec<u8>) {
        self.params.encode(out);
        self.start_time.encode(out);
        self.state.encode(out);
        self.edge.state.encode(out);
    }
    fn decode(
        r: &mut flexible_joint_common::codec::Reader,
    ) -> Result<Self, flexible_joint_common::codec::DecodeError> {
        let params = ControllerParams::decode(r)?;
        let start_time = f64::decode(r)?;
        let state = Box::new(ControllerState::decode(r)?);
        let edge = EdgeState::decode(r)?;
        Ok(SampledController {
            edge: Box::new(edge::EdgeRuntime::with_state(&params, edge, &state)),
            pending: state.clone(),
            params,
            start_time,
            state,
            transitions: TransitionCache::default(),
        })
    }
}

#[cfg(test)]
mod tests;
