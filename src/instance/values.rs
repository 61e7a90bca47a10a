//! fmi2Get/Set of the generic instance: every value reference, type, state and number is
//! checked against the variable table before anything is read or written.

use super::{FmuModel, Instance};
use crate::description::{BaseType, Causality, Initial, Variability, Variable};
use crate::fmi2::Fmi2Status;
use crate::state::{Call, State};

impl<M: FmuModel> Instance<M> {
    /// The variable behind `vr`, checked to exist and to be of `base`.
    fn lookup(
        &self,
        function: &str,
        vr: u32,
        base: BaseType,
    ) -> Result<&'static Variable, Fmi2Status> {
        match self.description().variable(vr) {
            Some(v) if v.base == base => Ok(v),
            Some(v) => Err(self.refuse(
                Fmi2Status::Error,
                function,
                format_args!(
                    "value reference {vr} is variable '{}' of type {}, not {}",
                    v.name,
                    v.base.name(),
                    base.name()
                ),
            )),
            None => Err(self.refuse(
                Fmi2Status::Error,
                function,
                format_args!(
                    "unknown value reference {vr} (this FMU has value references 0 to {})",
                    self.description().variables.len() - 1
                ),
            )),
        }
    }
    /// Whether `var` may be set in the present state (the standard's conditions 1, 3 and 6).
    fn check_settable(&self, function: &str, var: &Variable) -> Result<(), Fmi2Status> {
        let configurable = var.causality == Causality::Input
            || (var.causality == Causality::Parameter && var.initial == Initial::Exact);
        let ok = match self.state {
            State::Instantiated | State::InitializationMode => configurable,
            State::StepComplete => {
                var.causality == Causality::Input
                    || (var.causality == Causality::Parameter
                        && var.variability == Variability::Tunable)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match (var.causality, var.variability) {
            (Causality::Parameter, Variability::Fixed) => {
                "is a fixed parameter: it can only be set before fmi2ExitInitializationMode"
            }
            (Causality::Output, _) => "is an output: it cannot be set",
            _ => "cannot be set in this state",
        };
        Err(self.refuse(
            Fmi2Status::Error,
            function,
            format_args!("variable '{}' (value reference {}) {why}", var.name, var.vr),
        ))
    }
    fn check_range(&self, function: &str, var: &Variable, value: f64) -> Result<(), Fmi2Status> {
        let below = var.min.is_some_and(|lo| value < lo);
        let above = var.max.is_some_and(|hi| value > hi);
        if below || above {
            return Err(self.refuse(
                Fmi2Status::Error,
                function,
                format_args!(
                    "variable '{}' (value reference {}): value {value} is outside [{}, {}]",
                    var.name,
                    var.vr,
                    var.min.map_or("-inf".into(), |x| x.to_string()),
                    var.max.map_or("inf".into(), |x| x.to_string()),
                ),
            ));
        }
        Ok(())
    }
    /// The common part of the fmi2GetXxx functions: state, value references, types, then
    /// each value read and `validate`d.
    fn get_values<T: Copy>(
        &mut self,
        function: &'static str,
        base: BaseType,
        vrs: &[u32],
        values: &mut [T],
        read: impl Fn(&mut M, u32) -> Option<T>,
        validate: impl Fn(&Self, &Variable, T) -> Result<(), Fmi2Status>,
    ) -> Fmi2Status {
        if let Err(s) = self.check(Call::Get, function) {
            return s;
        }
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let var = match self.lookup(function, vr, base) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let Some(x) = read(&mut self.model, vr) else {
                return self.not_implemented(function, var);
            };
            if let Err(s) = validate(self, var, x) {
                return s;
            }
            *out = x;
        }
        Fmi2Status::Ok
    }
    /// The common part of the fmi2SetXxx functions: everything is checked (state, value
    /// reference, type, settable in this state, `validate`) before anything is written, so that
    /// a refused call sets nothing.
    fn set_values<T: Copy>(
        &mut self,
        function: &'static str,
        base: BaseType,
        vrs: &[u32],
        values: &[T],
        write: impl Fn(&mut M, u32, T) -> bool,
        validate: impl Fn(&Self, &Variable, T) -> Result<(), Fmi2Status>,
    ) -> Fmi2Status {
        if let Err(s) = self.check(Call::Set, function) {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let var = match self.lookup(function, vr, base) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(function, var) {
                return s;
            }
            if let Err(s) = validate(self, var, x) {
                return s;
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            if !write(&mut self.model, vr, x) {
                return self.not_implemented(function, &self.description().variables[vr as usize]);
            }
        }
        Fmi2Status::Ok
    }
    fn not_implemented(&self, function: &str, var: &Variable) -> Fmi2Status {
        self.refuse(
            Fmi2Status::Error,
            function,
            format_args!(
                "variable '{}' (value reference {}) is not implemented by the model",
                var.name, var.vr
            ),
        )
    }
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Fmi2Status {
        self.get_values(
            "fmi2GetReal",
            BaseType::Real,
            vrs,
            values,
            M::get_real,
            |me, var, x| {
                if x.is_finite() {
                    return Ok(());
                }
                Err(me.refuse(
                    Fmi2Status::Error,
                    "fmi2GetReal",
                    format_args!(
                        "variable '{}' (value reference {}) has the non-finite value {x} at t = {}",
                        var.name, var.vr, me.time
                    ),
                ))
            },
        )
    }
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Fmi2Status {
        const F: &str = "fmi2SetReal";
        self.set_values(F, BaseType::Real, vrs, values, M::set_real, |me, var, x| {
            if !x.is_finite() {
                return Err(me.refuse(
                    Fmi2Status::Error,
                    F,
                    format_args!(
                        "variable '{}' (value reference {}): value {x} is not finite; the value was not set",
                        var.name, var.vr
                    ),
                ));
            }
            me.check_range(F, var, x)
        })
    }
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Fmi2Status {
        self.get_values(
            "fmi2GetInteger",
            BaseType::Integer,
            vrs,
            values,
            M::get_integer,
            |_, _, _| Ok(()),
        )
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Fmi2Status {
        self.set_values(
            "fmi2SetInteger",
            BaseType::Integer,
            vrs,
            values,
            M::set_integer,
            |me, var, x| me.check_range("fmi2SetInteger", var, x as f64),
        )
    }
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Fmi2Status {
        let read = |m: &mut M, vr| m.get_boolean(vr).map(i32::from);
        self.get_values(
            "fmi2GetBoolean",
            BaseType::Boolean,
            vrs,
            values,
            read,
            |_, _, _| Ok(()),
        )
    }
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Fmi2Status {
        // C truth: any non-zero fmi2Boolean is fmi2True.
        let write = |m: &mut M, vr, x: i32| m.set_boolean(vr, x != 0);
        self.set_values(
            "fmi2SetBoolean",
            BaseType::Boolean,
            vrs,
            values,
            write,
            |_, _, _| Ok(()),
        )
    }
    pub fn string_access(&mut self, function: &str, call: Call, vrs: &[u32]) -> Fmi2Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        match vrs.first() {
            None => Fmi2Status::Ok,
            Some(&vr) => match self.description().variable(vr) {
                Some(v) => self.refuse(
                    Fmi2Status::Error,
                    function,
                    format_args!(
                        "value reference {vr} is variable '{}' of type {}, not String (this FMU has no String variables)",
                        v.name,
                        v.base.name()
                    ),
                ),
                None => self.refuse(
                    Fmi2Status::Error,
                    function,
                    format_args!("unknown value reference {vr} (this FMU has no String variables)"),
                ),
            },
        }
    }
}
