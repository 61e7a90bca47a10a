//! The answer to a payload edge around the sampled controller (not in the paper;
//! docs/paper-notes.md D26–D28): the edge read from y ([`crate::edge_read`], D28) sets ĝ2's
//! factor for `hold` s; the controller is put back to its state before the edge and re-run over
//! the samples since with the factor read, the torques it put out kept (D27: the observer's misread
//! of the first milliseconds after the edge does not stay in x̂); for the same `hold` s the
//! programme ([`crate::programme`], D26) puts out u in place of (8)'s. Then ĝ2 is the fit's again.
//!
//! Fixed arrays only: a step allocates nothing and logs nothing.

use super::{ControllerParams, ControllerState, Measurement, SampledController};
use crate::edge_read::{EdgeRead, Rule, Sample};
use crate::identifier::Identifier;
use crate::programme::{self, Programme};
use crate::reference::TransitionCache;

/// The communication steps kept for a re-run, the snapshots of the state and their spacing
/// (s): 16 × 5 ms, the oldest edge a re-run reaches is 75 ms back.
pub const RING: usize = 1024;
pub const SNAPSHOTS: usize = 16;
const SNAPSHOT_SPACING: f64 = 0.005;
/// No read before this time after the start (s): the observer and the level settle.
const READ_FROM: f64 = 2.0;
/// A read is a ratio of inertias across the edge within these bounds.
const RATIO_BOUNDS: (f64, f64) = (0.2, 5.0);

flexible_joint_common::codec_struct! {
    /// The switches and constants of the answer to an edge.
    #[derive(Debug, Clone, PartialEq)]
    pub struct EdgeParams {
        /// Read the payload's edges from y (D28); the two below act only on a read.
        pub read: bool,
        /// Re-run the controller from the edge with the factor read (D27).
        pub rerun: bool,
        /// The programme in place of (8)'s u for `hold` s after a read (D26).
        pub programme: bool,
        /// The payload factor the identifier was fitted with (D2: 1.49): a read ratio r > 1 is
        /// a payload r picked up onto the bare arm (ĝ2's factor fit_payload / r), r < 1 its
        /// release (the factor fit_payload).
        pub fit_payload: f64,
        /// How long a read holds (s), then ĝ2 is the fit's again.
        pub hold: f64,
        /// How many times the residual's running level a read must remove.
        pub threshold: f64,
        /// The read keeps one sample instant per `read_period` s (the first at or after each
        /// instant of that grid), with the mean torque over the samples it passes over, and
        /// runs the model in steps of that length (0: every sample instant).
        pub read_period: f64,
        /// The programme's bound on |u| (N·m), its period of solves (s; the plan's u between)
        /// and the tracking error at which it gives the arm back to (8) (rad; 0 = never).
        pub programme_u_max: f64,
        pub programme_period: f64,
        pub programme_abort: f64,
    }
}

flexible_joint_common::codec_struct! {
    /// One communication step as it was taken: for a re-run.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct TakenStep {
        pub t: f64,
        pub h: f64,
        pub m: Measurement,
        /// The u put out at its end (the programme's, when it acted).
        pub output: [f64; 2],
        /// ĝ2's factor over it.
        pub factor: f64,
    }
}

flexible_joint_common::codec_struct! {
    /// What the answer to an edge carries from step to step (part of the FMU state).
    #[derive(Debug, Clone, PartialEq)]
    pub struct EdgeState {
        /// The payload the last read stands for (fit_payload: none, the fit's ĝ2).
        pub payload: f64,
        /// The time of the read whose `hold` is running.
        pub read_time: Option<f64>,
        /// The programme gave that read's arm back to (8).
        pub aborted: bool,
        pub read: EdgeRead,
        pub programme: Programme,
        /// Steps taken so far; step q is at ring[q % RING].
        pub steps: u64,
        pub ring: Box<[TakenStep; RING]>,
        /// The state before step snapshot_step[i], taken at snapshot_time[i].
        pub snapshots: Box<[ControllerState; SNAPSHOTS]>,
        pub snapshot_step: [u64; SNAPSHOTS],
        pub snapshot_time: [f64; SNAPSHOTS],
        pub snapshots_taken: u64,
        /// Reads, re-runs, programme solves and abandoned programmes so far.
        pub reads: u64,
        pub reruns: u64,
        pub solves: u64,
        pub aborts: u64,
    }
}

/// `n` copies of `x` in one heap allocation (a large array is never built on the stack: an
/// importer's thread may have a small one).
fn boxed<T: Clone, const N: usize>(x: &T) -> Box<[T; N]> {
    vec![x.clone(); N]
        .into_boxed_slice()
        .try_into()
        .unwrap_or_else(|_| unreachable!("N items"))
}

impl EdgeState {
    /// Becomes a copy of `other` without allocating (the arrays copied in place).
    pub fn copy_from(&mut self, other: &EdgeState) {
        self.payload = other.payload;
        self.read_time = other.read_time;
        self.aborted = other.aborted;
        self.read.clone_from(&other.read);
        self.programme.clone_from(&other.programme);
        self.steps = other.steps;
        self.ring.copy_from_slice(&other.ring[..]);
        for (a, b) in self.snapshots.iter_mut().zip(other.snapshots.iter()) {
            a.clone_from(b);
        }
        self.snapshot_step = other.snapshot_step;
        self.snapshot_time = other.snapshot_time;
        self.snapshots_taken = other.snapshots_taken;
        self.reads = other.reads;
        self.reruns = other.reruns;
        self.solves = other.solves;
        self.aborts = other.aborts;
    }
}

/// The answer's state and its scratch (not state: rebuilt when used).
#[derive(Debug, Clone)]
pub struct EdgeRuntime {
    pub state: EdgeState,
    /// The state before a re-run (restored if a step of it fails).
    backup: ControllerState,
    /// The edge's and the controller's state before a step that may fail (the supervisor off):
    /// a failed step changes neither.
    undo: Box<(EdgeState, ControllerState)>,
    scratch: programme::Scratch,
    cache: TransitionCache,
    refs: [[f64; 4]; programme::STEPS + 1],
}

impl EdgeRuntime {
    pub fn new(p: &ControllerParams, initial: &ControllerState) -> Self {
        let state = EdgeState {
            payload: p.edge.fit_payload,
            read_time: None,
            aborted: false,
            read: EdgeRead::new(&p.hodnn.identifier),
            programme: Programme::default(),
            steps: 0,
            ring: boxed(&TakenStep {
                t: 0.0,
                h: 0.0,
                m: Measurement {
                    y: [0.0; 2],
                    command: [0.0; 2],
                },
                output: [0.0; 2],
                factor: 1.0,
            }),
            snapshots: boxed(initial),
            snapshot_step: [0; SNAPSHOTS],
            snapshot_time: [f64::NEG_INFINITY; SNAPSHOTS],
            snapshots_taken: 0,
            reads: 0,
            reruns: 0,
            solves: 0,
            aborts: 0,
        };
        EdgeRuntime {
            undo: Box::new((state.clone(), initial.clone())),
            state,
            backup: initial.clone(),
            scratch: programme::Scratch::default(),
            cache: TransitionCache::default(),
            refs: [[0.0; 4]; programme::STEPS + 1],
        }
    }

    /// Back to the start (in place: the arrays are not built again).
    pub fn reset(&mut self, p: &ControllerParams, initial: &ControllerState) {
        let s = &mut self.state;
        s.payload = p.edge.fit_payload;
        s.read_time = None;
        s.aborted = false;
        s.read.reset(&p.hodnn.identifier);
        s.programme = Programme::default();
        s.steps = 0;
        s.snapshots_taken = 0;
        s.snapshot_time = [f64::NEG_INFINITY; SNAPSHOTS];
        s.snapshot_step = [0; SNAPSHOTS];
        for snapshot in s.snapshots.iter_mut() {
            snapshot.clone_from(initial);
        }
        s.reads = 0;
        s.reruns = 0;
        s.solves = 0;
        s.aborts = 0;
    }

    pub fn with_state(p: &ControllerParams, state: EdgeState, initial: &ControllerState) -> Self {
        let mut r = Self::new(p, initial);
        r.state = state;
        r
    }
}

/// ĝ2's weights (and its periodic weights) those of `fit` times `f`.
pub fn set_g2_factor(id: &mut Identifier, fit: &Identifier, f: f64) {
    id.theta_g[1] = fit.theta_g[1].map(|r| r.map(|v| v * f));
    id.theta_g2c = fit.theta_g2c.map(|r| r.map(|v| v * f));
    id.theta_g2cc = fit.theta_g2cc.map(|r| r.map(|v| v * f));
}

impl SampledController {
    /// Whether the answer to an edge acts.
    pub(super) fn edge_active(&self) -> bool {
        self.params.edge.read && self.params.law == super::ControlLaw::Hodnn
    }

    /// [`SampledController::advance`] with the answer to an edge.
    pub(super) fn advance_with_edge(
        &mut self,
        t: f64,
        h: f64,
        m: &Measurement,
    ) -> Result<super::StepReport, super::SampleFailure> {
        let e = self.params.edge.clone();
        let base = e.fit_payload;
        // With the supervisor off a step may fail; it then changes nothing (as without D26–D28).
        let fallible = !self.params.hodnn.supervisor.enabled;
        if fallible {
            let undo = &mut *self.edge.undo;
            undo.0.copy_from(&self.edge.state);
            undo.1.clone_from(&self.state);
        }
        if self.state.correction_due {
            let es = &mut self.edge.state;
            let f_now = base / es.payload;
            let sample = Sample {
                t,
                y: m.y,
                x_hat: self.state.hodnn.x_hat,
                u: self.state.output,
            };
            let current = &self.state.hodnn.identifier;
            let fit = &self.params.hodnn.identifier;
            let rule = Rule::new(e.threshold, self.start_time + READ_FROM, e.read_period);
            let read = es.read.push(sample, f_now, &rule, |id, f| {
                id.clone_from(current);
                set_g2_factor(id, fit, f);
            });
            if let Some((onset, f_read)) = read {
                let ratio = f_now / f_read;
                if ratio > RATIO_BOUNDS.0 && ratio < RATIO_BOUNDS.1 {
                    let payload = ratio.max(1.0);
                    let es = &mut self.edge.state;
                    es.payload = payload;
                    es.read_time = Some(t);
                    es.aborted = false;
                    es.reads += 1;
                    es.read.clear();
                    if e.rerun {
                        self.rerun(onset, base / payload);
                    }
                }
            }
            let es = &mut self.edge.state;
            if es.read_time.is_some_and(|t0| t - t0 >= e.hold) {
                es.payload = base;
                es.read_time = None;
            }
            let f = base / es.payload;
            set_g2_factor(
                &mut self.state.hodnn.identifier,
                &self.params.hodnn.identifier,
                f,
            );
        }
        // The step as taken, and a snapshot before it every SNAPSHOT_SPACING.
        let es = &mut self.edge.state;
        let q = es.steps;
        let last = es
            .snapshots_taken
            .checked_sub(1)
            .map(|i| i as usize % SNAPSHOTS);
        if last.is_none_or(|i| t - es.snapshot_time[i] >= SNAPSHOT_SPACING - 1e-9) {
            let i = es.snapshots_taken as usize % SNAPSHOTS;
            es.snapshots[i].clone_from(&self.state);
            es.snapshot_step[i] = q;
            es.snapshot_time[i] = t;
            es.snapshots_taken += 1;
        }
        es.ring[q as usize % RING] = TakenStep {
            t,
            h,
            m: *m,
            output: [0.0; 2],
            factor: base / es.payload,
        };
        es.steps += 1;
        let sampled_before = self.state.next_sample;
        let u_before = self.state.output;
        let report = match self.advance_core(t, h, m) {
            Ok(report) => report,
            Err(failure) => {
                if fallible {
                    let undo = &*self.edge.undo;
                    self.edge.state.copy_from(&undo.0);
                    (*self.state).clone_from(&undo.1);
                }
                return Err(failure);
            }
        };
        if self.state.next_sample != sampled_before && e.programme {
            self.programme_move(t + h, u_before, m);
        }
        let es = &mut self.edge.state;
        es.ring[q as usize % RING].output = self.state.output;
        Ok(report)
    }

    /// The programme's u for the sample at `t1` (it replaces (8)'s) while a read's `hold` runs.
    fn programme_move(&mut self, t1: f64, u_before: [f64; 2], m: &Measurement) {
        let p = &self.params;
        let e = &p.edge;
        let es = &mut self.edge.state;
        if es.read_time.is_none_or(|t0| t1 - t0 >= e.hold || t1 < t0) {
            es.programme.reset();
            return;
        }
        if es.aborted {
            return;
        }
        let s = &mut *self.state;
        let err = s.tracking_error[0].abs().max(s.tracking_error[1].abs());
        if e.programme_abort > 0.0 && err > e.programme_abort {
            es.aborted = true;
            es.aborts += 1;
            es.programme.reset();
            return;
        }
        let u = match es.programme.planned(t1, e.programme_period) {
            Some(u) => u,
            None => {
                let mut filters = s.reference;
                let start = self.start_time;
                for k in 0..=programme::STEPS {
                    let tk = t1 + k as f64 * programme::DT;
                    let (r, _) = Self::reference_at(p, start, &mut filters, tk, &m.command);
                    self.edge.refs[k] = [r[0][0], r[1][0], r[0][1], r[1][1]];
                    Self::advance_reference(
                        p,
                        start,
                        &mut filters,
                        &mut self.edge.cache,
                        tk,
                        programme::DT,
                        &m.command,
                    );
                }
                es.solves += 1;
                let hs = &s.hodnn;
                es.programme.solve(
                    &mut self.edge.scratch,
                    &hs.identifier,
                    t1,
                    &hs.x_hat,
                    u_before,
                    [hs.w_hat[0], hs.w_hat[1]],
                    &self.edge.refs,
                    e.programme_u_max,
                )
            }
        };
        if !u.iter().all(|v| v.is_finite()) {
            es.aborted = true;
            es.aborts += 1;
            return;
        }
        let u = u.map(|v| v.clamp(-p.u_max, p.u_max));
        if s.saturated {
            s.saturated_samples -= 1;
        }
        s.saturated = u.iter().any(|v| v.abs() >= p.u_max);
        s.saturated_samples += s.saturated as u64;
        s.output = u;
        s.hodnn.hold(u);
    }

    /// Puts the controller back to its state before the edge at `onset` and re-runs the steps
    /// since, ĝ2's factor `f` from the onset on, the torques put out kept. No re-run when the
    /// steps since the newest snapshot before the onset are no longer kept.
    pub(super) fn rerun(&mut self, onset: f64, f: f64) {
        let es = &self.edge.state;
        let oldest = es.steps.saturating_sub(RING as u64);
        let newest = es.snapshots_taken;
        let first = newest.saturating_sub(SNAPSHOTS as u64);
        let Some(i) = (first..newest)
            .rev()
            .map(|n| n as usize % SNAPSHOTS)
            .find(|&i| es.snapshot_time[i] <= onset + 1e-12 && es.snapshot_step[i] >= oldest)
        else {
            return;
        };
        let from = es.snapshot_step[i];
        let to = es.steps;
        self.edge.backup.clone_from(&self.state);
        (*self.state).clone_from(&self.edge.state.snapshots[i]);
        for q in from..to {
            // The snapshots of the steps re-run are those of the re-run.
            let es = &mut self.edge.state;
            for j in 0..SNAPSHOTS {
                if es.snapshot_step[j] == q && j != i {
                    es.snapshots[j].clone_from(&self.state);
                }
            }
            let step = &mut es.ring[q as usize % RING];
            if step.t >= onset - 1e-12 {
                step.factor = f;
            }
            let step = *step;
            set_g2_factor(
                &mut self.state.hodnn.identifier,
                &self.params.hodnn.identifier,
                step.factor,
            );
            if self.advance_core(step.t, step.h, &step.m).is_err() {
                (*self.state).clone_from(&self.edge.backup);
                return;
            }
            self.state.output = step.output;
            self.state.hodnn.hold(step.output);
        }
        self.edge.state.reruns += 1;
    }
}
