//! Get and Set of the generic instance, for FMI 2.0 and 3.0 alike: every value reference, type,
//! state and number is checked against the variable table before anything is read or written.

use super::{FmuModel, Instance};
use crate::description::{BaseType, Causality, Initial, Variability, Variable};
use crate::standard::Standard;
use crate::state::{Call, Interface, State};
use crate::status::Status;

impl<M: FmuModel, V: Standard> Instance<M, V> {
    /// The value reference of the independent variable `time`, if the standard declares it.
    pub fn time_value_reference(&self) -> Option<u32> {
        V::INDEPENDENT_TIME.then(|| self.description().variables.len() as u32 + 1)
    }
    /// The variable behind `vr`, checked to exist and to be of `base`.
    fn lookup(&self, function: &str, vr: u32, base: BaseType) -> Result<&'static Variable, Status> {
        match self.description().variable(vr) {
            Some(v) if v.base == base => Ok(v),
            Some(v) => Err(self.refuse(
                Status::Error,
                function,
                format_args!(
                    "value reference {vr} is variable '{}' of type {}, not {}",
                    v.name,
                    V::type_name(v.base),
                    V::type_name(base)
                ),
            )),
            None if Some(vr) == self.time_value_reference() => Err(self.refuse(
                Status::Error,
                function,
                format_args!(
                    "value reference {vr} is the independent variable 'time' of type {}, not {}",
                    V::type_name(BaseType::Real),
                    V::type_name(base)
                ),
            )),
            None => Err(self.refuse(
                Status::Error,
                function,
                format_args!(
                    "unknown value reference {vr} (this FMU has value references 0 to {})",
                    self.description().variables.len() - 1 + V::INDEPENDENT_TIME as usize
                ),
            )),
        }
    }
    /// Whether `var` may be set in the present state (the standard's conditions 1, 3, 4 and 5
    /// of FMI 2.0's tables; FMI 3.0, 2.3 and 3.2).
    fn check_settable(&self, function: &str, var: &Variable) -> Result<(), Status> {
        let configurable = var.causality == Causality::Input
            || (var.causality == Causality::Parameter && var.initial == Initial::Exact);
        let input_or_tunable = var.causality == Causality::Input
            || (var.causality == Causality::Parameter && var.variability == Variability::Tunable);
        // A continuous-time state is a variable of its own only to Model Exchange.
        let state = self.interface() == Interface::ModelExchange
            && self.description().state_index(var.vr).is_some();
        let ok = match self.state() {
            State::Instantiated | State::InitializationMode => configurable,
            State::StepComplete => input_or_tunable,
            State::EventMode => input_or_tunable || (V::STATES_SETTABLE_IN_EVENT_MODE && state),
            State::ContinuousTimeMode => {
                (var.causality == Causality::Input && var.variability == Variability::Continuous)
                    || state
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match (var.causality, var.variability) {
            (Causality::Parameter, Variability::Fixed) => format!(
                "is a fixed parameter: it can only be set before {}",
                self.name(Call::ExitInitializationMode)
            ),
            (Causality::Output, _) if state => format!(
                "is a continuous state: it is set in {} only",
                V::state_name(State::ContinuousTimeMode)
            ),
            (Causality::Output, _) => "is an output: it cannot be set".into(),
            _ => "cannot be set in this state".into(),
        };
        Err(self.refuse(
            Status::Error,
            function,
            format_args!("variable '{}' (value reference {}) {why}", var.name, var.vr),
        ))
    }
    fn check_range(&self, function: &str, var: &Variable, value: f64) -> Result<(), Status> {
        let below = var.min.is_some_and(|lo| value < lo);
        let above = var.max.is_some_and(|hi| value > hi);
        if below || above {
            return Err(self.refuse(
                Status::Error,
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
    /// The common part of the Get functions: state, value references, types, then each value
    /// read and `validate`d; `time` answers the independent variable.
    #[allow(clippy::too_many_arguments)]
    fn get_values<T: Copy>(
        &mut self,
        function: &'static str,
        base: BaseType,
        vrs: &[u32],
        values: &mut [T],
        read: impl Fn(&mut M, u32) -> Option<T>,
        validate: impl Fn(&Self, &Variable, T) -> Result<(), Status>,
        time: impl Fn(f64) -> Option<T>,
    ) -> Status {
        if let Err(s) = self.check(Call::Get, function) {
            return s;
        }
        let time_vr = self.time_value_reference();
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            if Some(vr) == time_vr {
                if let Some(t) = time(self.time) {
                    *out = t;
                    continue;
                }
            }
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
        Status::Ok
    }
    /// The common part of the Set functions: everything is checked (state, value reference,
    /// type, settable in this state, `validate`) before anything is written, so that a refused
    /// call sets nothing.
    #[allow(clippy::too_many_arguments)]
    fn set_values<T: Copy>(
        &mut self,
        function: &'static str,
        call: Call,
        base: BaseType,
        vrs: &[u32],
        values: &[T],
        write: impl Fn(&mut M, u32, T) -> bool,
        validate: impl Fn(&Self, &Variable, T) -> Result<(), Status>,
    ) -> Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        let time_vr = self.time_value_reference();
        for (&vr, &x) in vrs.iter().zip(values) {
            if Some(vr) == time_vr && base == BaseType::Real {
                return self.refuse(
                    Status::Error,
                    function,
                    format_args!(
                        "value reference {vr} is the independent variable 'time': it cannot be set (its value is the communication point)"
                    ),
                );
            }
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
                return match self.description().variable(vr) {
                    Some(var) => self.not_implemented(function, var),
                    None => Status::Error,
                };
            }
        }
        Status::Ok
    }
    fn not_implemented(&self, function: &str, var: &Variable) -> Status {
        self.refuse(
            Status::Error,
            function,
            format_args!(
                "variable '{}' (value reference {}) is not implemented by the model",
                var.name, var.vr
            ),
        )
    }
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let f = self.name(Call::GetReal);
        self.get_values(
            f,
            BaseType::Real,
            vrs,
            values,
            M::get_real,
            move |me, var, x| {
                if x.is_finite() {
                    return Ok(());
                }
                Err(me.refuse(
                    Status::Error,
                    f,
                    format_args!(
                        "variable '{}' (value reference {}) has the non-finite value {x} at t = {}",
                        var.name, var.vr, me.time
                    ),
                ))
            },
            Some,
        )
    }
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let f = self.name(Call::SetReal);
        self.set_values(f, Call::SetReal, BaseType::Real, vrs, values, M::set_real, move |me, var, x| {
            if !x.is_finite() {
                return Err(me.refuse(
                    Status::Error,
                    f,
                    format_args!(
                        "variable '{}' (value reference {}): value {x} is not finite; the value was not set",
                        var.name, var.vr
                    ),
                ));
            }
            me.check_range(f, var, x)
        })
    }
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        let f = self.name(Call::GetInteger);
        self.get_values(
            f,
            BaseType::Integer,
            vrs,
            values,
            M::get_integer,
            |_, _, _| Ok(()),
            |_| None,
        )
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let f = self.name(Call::SetInteger);
        self.set_values(
            f,
            Call::SetInteger,
            BaseType::Integer,
            vrs,
            values,
            M::set_integer,
            move |me, var, x| me.check_range(f, var, x as f64),
        )
    }
    /// Boolean values as C integers: fmi2Boolean is an `int`, fmi3Boolean a one-byte `bool`
    /// that the export layer reads as a byte (any byte but 0 is true).
    pub fn get_boolean<B: From<bool> + Copy>(&mut self, vrs: &[u32], values: &mut [B]) -> Status {
        let f = self.name(Call::GetBoolean);
        let read = |m: &mut M, vr| m.get_boolean(vr).map(B::from);
        self.get_values(
            f,
            BaseType::Boolean,
            vrs,
            values,
            read,
            |_, _, _| Ok(()),
            |_| None,
        )
    }
    pub fn set_boolean<B: Into<i64> + Copy>(&mut self, vrs: &[u32], values: &[B]) -> Status {
        let f = self.name(Call::SetBoolean);
        // C truth: any non-zero value is true.
        let write = |m: &mut M, vr, x: B| m.set_boolean(vr, x.into() != 0);
        self.set_values(
            f,
            Call::SetBoolean,
            BaseType::Boolean,
            vrs,
            values,
            write,
            |_, _, _| Ok(()),
        )
    }
    /// Get or Set of a type this FMU has no variables of: every value reference is refused
    /// with the type of the variable it is (an empty list is OK).
    pub fn no_variables_of_type(
        &mut self,
        function: &str,
        type_name: &str,
        call: Call,
        vrs: &[u32],
    ) -> Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        let Some(&vr) = vrs.first() else {
            return Status::Ok;
        };
        let real = if Some(vr) == self.time_value_reference() {
            Some(("time", V::type_name(BaseType::Real)))
        } else {
            self.description()
                .variable(vr)
                .map(|v| (v.name, V::type_name(v.base)))
        };
        match real {
            Some((name, real_type)) => self.refuse(
                Status::Error,
                function,
                format_args!(
                    "value reference {vr} is variable '{name}' of type {real_type}, not {type_name} (this FMU has no {type_name} variables)"
                ),
            ),
            None => self.refuse(
                Status::Error,
                function,
                format_args!(
                    "unknown value reference {vr} (this FMU has no {type_name} variables)"
                ),
            ),
        }
    }
}
