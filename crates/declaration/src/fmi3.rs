//! The FMI 3.0 `modelDescription.xml` of a declaration (FMI 3.0.2, 2.4 and 4.3): the same
//! variables, names, units, causality, variability, start values and structure as the FMI 2.0
//! one ([`crate::fmi2`], whose checks it relies on), in the types of 3.0 (Float64, Int32,
//! Boolean), with the independent variable `time` that 3.0 requires, last in `<ModelVariables>`
//! with the value reference after the model's variables: every value reference is the
//! variable's 1-based position there, as in FMI 2.0, so that an importer that reads 3.0's
//! `dependencies` (value references) as 2.0's indices names the same variables.

use crate::fmi2::{derivatives, has_model_exchange, initial_unknowns, vr_of};
use crate::parse::Model;
use crate::xml::{
    categories_and_experiment, dependency_list, escape, initial, opening, outputs_and_dependencies,
    typed_attributes, unit_definitions,
};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// The FMI 3.0 element name of a declared base type.
pub fn type_name(base: &str) -> &'static str {
    match base {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        other => panic!("no FMI 3.0 type for {other}"),
    }
}

/// The value reference of the independent variable `time`.
pub fn time_value_reference(m: &Model) -> u32 {
    m.variables.len() as u32 + 1
}

/// The FMI 3.0 modelDescription.xml, with `token` as the instantiation token and the version
/// number `version`.
pub fn model_description(m: &Model, token: &str, version: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    opening(
        w,
        m,
        "3.0",
        &format!(r#"instantiationToken="{token}""#),
        version,
        "",
    );
    if has_model_exchange(m) {
        let _ = writeln!(
            w,
            r#"  <ModelExchange
    modelIdentifier="{name}"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="true"
    providesEvaluateDiscreteStates="false"/>"#,
            name = m.name,
        );
    }
    let _ = writeln!(
        w,
        r#"  <CoSimulation
    modelIdentifier="{name}"
    canHandleVariableCommunicationStepSize="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>"#,
        name = m.name,
    );
    let used: BTreeSet<&str> = m
        .variables
        .iter()
        .filter_map(|v| v.unit.as_deref())
        .chain(["s"])
        .collect();
    unit_definitions(w, used);
    categories_and_experiment(w, m);
    let _ = writeln!(w, "  <ModelVariables>");
    for v in &m.variables {
        let derivative = match &v.derivative_of {
            Some(of) => format!(r#" derivative="{}""#, vr_of(m, of)),
            None => String::new(),
        };
        let _ = writeln!(
            w,
            r#"    <{} name="{}" valueReference="{}" description="{}" causality="{}" variability="{}"{}{}{derivative}/>"#,
            type_name(&v.base),
            escape(&v.name),
            v.vr,
            escape(&v.description),
            v.causality,
            v.variability,
            initial(v),
            typed_attributes(v)
        );
    }
    let time = if has_model_exchange(m) {
        "Simulation time: the communication point the last fmi3DoStep reached (Co-Simulation), the time of the last fmi3SetTime or event (Model Exchange)"
    } else {
        "Simulation time: the communication point the last fmi3DoStep reached"
    };
    let _ = writeln!(
        w,
        r#"    <Float64 name="time" valueReference="{}" causality="independent" variability="continuous" unit="s" description="{time}"/>"#,
        time_value_reference(m)
    );
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let number = |name: &str| vr_of(m, name) as usize;
    let outputs = outputs_and_dependencies(m, number);
    for (v, dependencies) in &outputs {
        let _ = writeln!(
            w,
            r#"    <Output valueReference="{}" dependencies="{dependencies}"/>"#,
            v.vr
        );
    }
    for (v, _) in derivatives(m) {
        let _ = writeln!(
            w,
            r#"    <ContinuousStateDerivative valueReference="{}" dependencies="{}"/>"#,
            v.vr,
            dependency_list(v, number)
        );
    }
    // Outputs with initial="calculated" and the state derivatives (FMI 3.0.2, 2.4.8).
    for v in initial_unknowns(m) {
        let _ = writeln!(w, r#"    <InitialUnknown valueReference="{}"/>"#, v.vr);
    }
    for v in m.variables.iter().filter(|v| v.event_indicator) {
        let _ = writeln!(w, r#"    <EventIndicator valueReference="{}"/>"#, v.vr);
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}
