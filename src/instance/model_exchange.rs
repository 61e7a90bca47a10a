//! Model Exchange, for FMI 2.0 and 3.0 alike: the calls of the importer's event handling (enter
//! Event Mode, update the discrete states, enter Continuous-Time Mode) and of its solver (set the
//! time and the states, get the derivatives, the event indicators, the states and their
//! nominals, complete an integrator step), and the directional derivatives. Each checks the
//! state machine of its standard and every argument before anything is changed; the vectors
//! the model computes go through a buffer of this layer, so that no non-finite number reaches
//! the importer. On the success path nothing is allocated, locked or formatted.

use super::{same_time, FmuModel, Instance};
use crate::description::{Causality, Variable};
use crate::logger::Category;
use crate::standard::Standard;
use crate::state::{Call, State};
use crate::status::Status;

/// The most continuous states, and the most event indicators, of a model of this layer (the
/// buffers of [`Instance::get_derivatives`] and [`Instance::get_event_indicators`] are on the
/// stack; a test checks every model description against it).
pub const MAX_VECTOR: usize = 64;

/// What an update of the discrete states tells the importer (fmi2EventInfo, the output
/// arguments of fmi3UpdateDiscreteStates). This layer's models need one update per event and
/// never change the continuous states or their nominals at an event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteUpdate {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    /// The time of the next time event, if one is known.
    pub next_event_time: Option<f64>,
}

/// The vector a call reads or writes, for its messages: the argument names of each version.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Vector {
    States,
    Indicators,
}

impl<M: FmuModel, V: Standard> Instance<M, V> {
    /// The length check of a vector argument.
    fn check_length(&self, function: &str, vector: Vector, n: usize) -> Result<(), Status> {
        let md = self.description();
        let (expected, name, what) = match vector {
            Vector::States => (md.states.len(), V::STATE_COUNT, "continuous states"),
            Vector::Indicators => (
                md.event_indicators.len(),
                V::INDICATOR_COUNT,
                "event indicators",
            ),
        };
        if n == expected {
            return Ok(());
        }
        Err(self.refuse(
            Status::Error,
            function,
            format_args!("{name} = {n}, but this FMU has {expected} {what}"),
        ))
    }

    /// The name of the variable behind value reference `vr` (for messages).
    fn name_of(&self, vr: u32) -> &'static str {
        self.description().variable(vr).map_or("?", |v| v.name)
    }

    /// fmi2EnterEventMode, fmi3EnterEventMode: the time of the event is the present time.
    pub fn enter_event_mode(&mut self) -> Status {
        let f = self.name(Call::EnterEventMode);
        if let Err(s) = self.check(Call::EnterEventMode, f) {
            return s;
        }
        self.event_time = self.time;
        self.set_state(State::EventMode);
        Status::Ok
    }

    /// fmi2NewDiscreteStates, fmi3UpdateDiscreteStates: the model's discrete states at the
    /// present time, and when the next time event is.
    pub fn update_discrete_states(&mut self) -> Result<DiscreteUpdate, Status> {
        let f = self.name(Call::NewDiscreteStates);
        self.check(Call::NewDiscreteStates, f)?;
        let next = self.model.update_discrete_states();
        if self.logger.is_enabled(Category::Events) {
            let text = match next {
                Some(t) => format!(
                    "{f}: event at t = {}; the next time event at t = {t}",
                    self.time
                ),
                None => format!("{f}: event at t = {}; no time event ahead", self.time),
            };
            self.logger.log(Status::Ok, Category::Events, &text);
        }
        Ok(DiscreteUpdate {
            discrete_states_need_update: false,
            terminate_simulation: false,
            nominals_changed: false,
            values_changed: false,
            next_event_time: next.filter(|t| t.is_finite() && *t > self.time),
        })
    }

    /// fmi2EnterContinuousTimeMode, fmi3EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        let f = self.name(Call::EnterContinuousTimeMode);
        if let Err(s) = self.check(Call::EnterContinuousTimeMode, f) {
            return s;
        }
        self.model.enter_continuous_time();
        self.accepted = [self.time; 2];
        self.set_state(State::ContinuousTimeMode);
        Status::Ok
    }

    /// fmi2CompletedIntegratorStep, fmi3CompletedIntegratorStep: whether the model asks for an
    /// event (`enterEventMode`).
    pub fn completed_integrator_step(&mut self) -> Result<bool, Status> {
        let f = self.name(Call::CompletedIntegratorStep);
        self.check(Call::CompletedIntegratorStep, f)?;
        let event = self.model.completed_integrator_step();
        self.accepted = [self.time, self.accepted[0]];
        Ok(event)
    }

    /// fmi2SetTime, fmi3SetTime: a finite time, not before the last event nor before the second
    /// last completed integrator step (FMI 3.0, 3.2.1: "time must be larger or equal to
    /// startTime, the time at the second last call to fmi3CompletedIntegratorStep, the time at
    /// the last call to fmi3EnterEventMode"). A time past the stop time is accepted: a solver
    /// may evaluate the derivatives there before it interpolates back (docs/reliability.md).
    pub fn set_time(&mut self, t: f64) -> Status {
        let f = self.name(Call::SetTime);
        if let Err(s) = self.check(Call::SetTime, f) {
            return s;
        }
        if !t.is_finite() {
            return self.refuse(
                Status::Error,
                f,
                format_args!("time {t} is not finite; the time stays {}", self.time),
            );
        }
        let floor = self.event_time.max(self.accepted[1]);
        if t < floor && !same_time(t, floor) {
            return self.refuse(
                Status::Error,
                f,
                format_args!(
                    "time {t} is before t = {floor}, the last event or the integrator step completed before the last one: the FMU cannot go back over it; the time stays {}",
                    self.time
                ),
            );
        }
        self.time = t;
        self.model.set_time(t);
        Status::Ok
    }

    /// fmi2SetContinuousStates, fmi3SetContinuousStates: every value finite, or none is set.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let f = self.name(Call::SetContinuousStates);
        if let Err(s) = self.check(Call::SetContinuousStates, f) {
            return s;
        }
        if let Err(s) = self.check_length(f, Vector::States, x.len()) {
            return s;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return self.refuse(
                Status::Error,
                f,
                format_args!(
                    "continuous state {i} ('{}') = {} is not finite; no state was set",
                    self.name_of(self.description().states[i]),
                    x[i]
                ),
            );
        }
        self.model.set_continuous_states(x);
        Status::Ok
    }

    /// A vector the model computes into this layer's buffer, handed out if every value is
    /// finite; otherwise Discard naming the first non-finite one (`names`: the value references
    /// of the vector's variables).
    fn hand_out(
        &mut self,
        call: Call,
        vector: Vector,
        out: &mut [f64],
        compute: impl FnOnce(&mut M, &mut [f64]),
        names: &'static [u32],
    ) -> Status {
        let f = self.name(call);
        if let Err(s) = self.check(call, f) {
            return s;
        }
        if let Err(s) = self.check_length(f, vector, out.len()) {
            return s;
        }
        let mut buffer = [0.0; MAX_VECTOR];
        let values = &mut buffer[..out.len()];
        compute(&mut self.model, values);
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return self.refuse(
                Status::Discard,
                f,
                format_args!(
                    "'{}' has the non-finite value {} at t = {} (the states or inputs are too large for eq. (1)); nothing was written",
                    self.name_of(names[i]),
                    values[i],
                    self.time
                ),
            );
        }
        out.copy_from_slice(values);
        Status::Ok
    }

    /// fmi2GetDerivatives, fmi3GetContinuousStateDerivatives.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        let names = self.description().derivatives;
        self.hand_out(
            Call::GetDerivatives,
            Vector::States,
            dx,
            |m, v| m.state_derivatives(v),
            names,
        )
    }

    /// fmi2GetEventIndicators, fmi3GetEventIndicators.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Status {
        let names = self.description().event_indicators;
        self.hand_out(
            Call::GetEventIndicators,
            Vector::Indicators,
            z,
            |m, v| m.event_indicators(v),
            names,
        )
    }

    /// fmi2GetContinuousStates, fmi3GetContinuousStates.
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        let names = self.description().states;
        self.hand_out(
            Call::GetContinuousStates,
            Vector::States,
            x,
            |m, v| m.continuous_states(v),
            names,
        )
    }

    /// fmi2GetNominalsOfContinuousStates, fmi3GetNominalsOfContinuousStates.
    pub fn get_nominals(&mut self, nominals: &mut [f64]) -> Status {
        let names = self.description().states;
        self.hand_out(
            Call::GetNominalsOfContinuousStates,
            Vector::States,
            nominals,
            |m, v| m.nominal_states(v),
            names,
        )
    }

    /// fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators.
    pub fn number_of(&self, call: Call) -> Result<usize, Status> {
        self.check(call, self.name(call))?;
        let md = self.description();
        Ok(match call {
            Call::GetNumberOfEventIndicators => md.event_indicators.len(),
            _ => md.states.len(),
        })
    }

    /// fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative (Model Exchange): `out[i]` =
    /// `Σₖ ∂unknowns[i]/∂knowns[k] · seed[k]`, the unknowns outputs or state derivatives, the
    /// knowns states or inputs (the knowns of `<ModelStructure>` in Event and Continuous-Time
    /// Mode), computed by the model from its equations.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        let f = self.name(Call::GetDirectionalDerivative);
        if let Err(s) = self.check(Call::GetDirectionalDerivative, f) {
            return s;
        }
        let md = self.description();
        for &vr in unknowns {
            let ok =
                |v: &Variable| v.causality == Causality::Output || md.derivatives.contains(&vr);
            if let Err(s) =
                self.derivative_operand(f, "unknown", vr, ok, "an output or a state derivative")
            {
                return s;
            }
        }
        for &vr in knowns {
            let ok = |v: &Variable| v.causality == Causality::Input || md.states.contains(&vr);
            if let Err(s) = self.derivative_operand(f, "known", vr, ok, "a state or an input") {
                return s;
            }
        }
        if let Some(k) = seed.iter().position(|v| !v.is_finite()) {
            return self.refuse(
                Status::Error,
                f,
                format_args!(
                    "seed {k} (of '{}') = {} is not finite",
                    self.name_of(knowns[k]),
                    seed[k]
                ),
            );
        }
        // The model writes every entry; a non-finite one is replaced before it leaves.
        self.model
            .directional_derivative(unknowns, knowns, seed, out);
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            let value = out[i];
            out.fill(0.0);
            return self.refuse(
                Status::Discard,
                f,
                format_args!(
                    "the derivative of '{}' is {value} at t = {}; no value was handed out",
                    self.name_of(unknowns[i]),
                    self.time
                ),
            );
        }
        Status::Ok
    }

    /// One value reference of a directional derivative, checked to be a variable that `ok`
    /// accepts (`what` says which).
    fn derivative_operand(
        &self,
        function: &str,
        role: &str,
        vr: u32,
        ok: impl Fn(&Variable) -> bool,
        what: &str,
    ) -> Result<(), Status> {
        match self.description().variable(vr) {
            Some(v) if ok(v) => Ok(()),
            Some(v) => Err(self.refuse(
                Status::Error,
                function,
                format_args!(
                    "{role} value reference {vr} is variable '{}', not {what}: the directional derivatives of this FMU are those of its outputs and state derivatives with respect to its states and inputs",
                    v.name
                ),
            )),
            None => Err(self.refuse(
                Status::Error,
                function,
                format_args!("unknown {role} value reference {vr}"),
            )),
        }
    }
}
