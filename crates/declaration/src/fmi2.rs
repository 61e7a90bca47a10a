//! The FMI 2.0 `modelDescription.xml` of a declaration, and the rules of the standard
//! (FMI 2.0.4, chapter 2.2) that a declaration could break, checked before anything is written.

use crate::parse::{Model, Var};
use crate::units;
pub use crate::xml::escape;
use crate::xml::{
    categories_and_experiment, dependency_list, initial, opening, outputs_and_dependencies,
    typed_attributes, unit_definitions,
};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// A start, min or max value as a number (Booleans: 0 or 1).
pub fn number(v: &Var, text: &str) -> Result<f64, String> {
    let x = match (v.base.as_str(), text) {
        ("Boolean", "true") => 1.0,
        ("Boolean", "false") => 0.0,
        ("Boolean", t) => return Err(format!("bad Boolean '{t}'")),
        (_, t) => t.parse::<f64>().map_err(|_| format!("bad number '{t}'"))?,
    };
    if !x.is_finite() {
        return Err(format!("{text} is not finite"));
    }
    if v.base == "Integer" && (x.fract() != 0.0 || x.abs() > i32::MAX as f64) {
        return Err(format!("{text} is not a 32-bit integer"));
    }
    Ok(x)
}

/// Whether `name` follows the structured naming convention (FMI 2.0.4, 2.2.9): dot-separated
/// identifiers, each optionally with an array subscript of positive integers, or `der(name)`, a
/// state derivative.
pub fn is_structured_name(name: &str) -> bool {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        return is_structured_name(inner);
    }
    name.split('.').all(|part| {
        let (ident, subscript) = match part.split_once('[') {
            Some((i, rest)) => (i, Some(rest)),
            None => (part, None),
        };
        let ident_ok = ident
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && ident.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        let subscript_ok = subscript.is_none_or(|s| {
            s.strip_suffix(']').is_some_and(|inner| {
                inner
                    .split(',')
                    .all(|i| i.parse::<u32>().is_ok_and(|i| i > 0) && !i.starts_with('0'))
            })
        });
        ident_ok && subscript_ok
    })
}

/// The checks of FMI 2.0 that a declaration could break.
pub fn check(m: &Model) -> Result<(), String> {
    if m.categories.is_empty() {
        return Err("a model declares the log categories it logs with".into());
    }
    let mut names = BTreeSet::new();
    for v in &m.variables {
        let at = |msg: String| format!("variable '{}': {msg}", v.name);
        if !names.insert(v.name.as_str()) {
            return Err(at("duplicate name".into()));
        }
        if !is_structured_name(&v.name) {
            return Err(at("not a structured name (FMI 2.0.4, 2.2.9)".into()));
        }
        if v.description.trim().is_empty() || v.description.contains('|') {
            return Err(at(
                "a description, without '|' (it splits table rows)".into()
            ));
        }
        if let Some(u) = &v.unit {
            units::parse(u).map_err(at)?;
        }
        let ok = match (v.causality.as_str(), v.variability.as_str()) {
            ("parameter", "fixed" | "tunable") => v.start.is_some(),
            ("input", "continuous" | "discrete") => v.start.is_some(),
            ("output", "continuous" | "discrete") => v.start.is_none(),
            ("local", "continuous") => v.start.is_none(),
            _ => false,
        };
        if !ok || (v.base != "Real" && v.variability == "continuous") {
            return Err(at(format!(
                "causality={} variability={} start={:?} for a {} is not allowed",
                v.causality, v.variability, v.start, v.base
            )));
        }
        let num = |t: &Option<String>| t.as_ref().map(|t| number(v, t)).transpose().map_err(at);
        let (start, min, max, paper) = (num(&v.start)?, num(&v.min)?, num(&v.max)?, num(&v.paper)?);
        for (what, x) in [("start", start), ("Section IV value", paper)] {
            if let (Some(x), Some(lo)) = (x, min) {
                if x < lo {
                    return Err(at(format!("{what} {x} below min {lo}")));
                }
            }
            if let (Some(x), Some(hi)) = (x, max) {
                if x > hi {
                    return Err(at(format!("{what} {x} above max {hi}")));
                }
            }
        }
        if v.state && v.variability != "continuous" {
            return Err(at(
                "a continuous-time state has variability continuous".into()
            ));
        }
        if let Some(deps) = &v.depends_on {
            for d in deps {
                let ok = m
                    .variables
                    .iter()
                    .any(|w| w.name == *d && (w.causality == "input" || w.state));
                if !ok {
                    return Err(at(format!(
                        "depends on '{d}', which is neither an input nor a state"
                    )));
                }
            }
        }
        if let Some(of) = &v.derivative_of {
            if !m.variables.iter().any(|w| w.name == *of && w.state) {
                return Err(at(format!(
                    "the derivative of '{of}', which is not a state"
                )));
            }
        }
    }
    // Every state has exactly one derivative, in the order of the states.
    let states: Vec<&str> = m
        .variables
        .iter()
        .filter(|v| v.state)
        .map(|v| v.name.as_str())
        .collect();
    let derivatives: Vec<&str> = m
        .variables
        .iter()
        .filter_map(|v| v.derivative_of.as_deref())
        .collect();
    if states != derivatives {
        return Err(format!(
            "the state derivatives {derivatives:?} must name the states {states:?} once each, in their order"
        ));
    }
    if states.is_empty() && m.variables.iter().any(|v| v.event_indicator) {
        return Err("event indicators belong to a model with continuous states".into());
    }
    Ok(())
}

/// Whether the declaration has continuous-time states: its FMUs are Model Exchange too.
pub fn has_model_exchange(m: &Model) -> bool {
    m.variables.iter().any(|v| v.state)
}

/// The value reference of a variable, by name (checked to exist).
pub(crate) fn vr_of(m: &Model, name: &str) -> u32 {
    m.variables
        .iter()
        .find(|v| v.name == name)
        .expect("checked")
        .vr
}

/// The state derivatives, each with the value reference of its state.
pub(crate) fn derivatives(m: &Model) -> Vec<(&Var, u32)> {
    m.variables
        .iter()
        .filter_map(|v| v.derivative_of.as_ref().map(|of| (v, vr_of(m, of))))
        .collect()
}

/// The initial unknowns: the outputs and the state derivatives (all `initial="calculated"`;
/// the states are outputs), in the order of their value references.
pub(crate) fn initial_unknowns(m: &Model) -> Vec<&Var> {
    m.variables
        .iter()
        .filter(|v| v.causality == "output" || v.derivative_of.is_some())
        .collect()
}

/// The FMI 2.0 modelDescription.xml, with `guid` and the version number `version`.
pub fn model_description(m: &Model, guid: &str, version: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    let indicators = m.variables.iter().filter(|v| v.event_indicator).count();
    opening(
        w,
        m,
        "2.0",
        &format!(r#"guid="{guid}""#),
        version,
        &format!("\n  numberOfEventIndicators=\"{indicators}\""),
    );
    if has_model_exchange(m) {
        let _ = writeln!(
            w,
            r#"  <ModelExchange
    modelIdentifier="{name}"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>"#,
            name = m.name,
        );
    }
    let _ = writeln!(
        w,
        r#"  <CoSimulation
    modelIdentifier="{name}"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>"#,
        name = m.name,
    );
    let used: BTreeSet<&str> = m
        .variables
        .iter()
        .filter_map(|v| v.unit.as_deref())
        .collect();
    unit_definitions(w, used);
    categories_and_experiment(w, m);
    let _ = writeln!(w, "  <ModelVariables>");
    for v in &m.variables {
        let _ = writeln!(w, "    <!-- index {} -->", v.vr);
        let _ = writeln!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{}" variability="{}"{}>"#,
            escape(&v.name),
            v.vr,
            escape(&v.description),
            v.causality,
            v.variability,
            initial(v)
        );
        let derivative = match &v.derivative_of {
            Some(of) => format!(r#" derivative="{}""#, vr_of(m, of)),
            None => String::new(),
        };
        let _ = writeln!(w, "      <{}{}{derivative}/>", v.base, typed_attributes(v));
        let _ = writeln!(w, "    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let outputs = outputs_and_dependencies(m, |d| vr_of(m, d) as usize);
    if !outputs.is_empty() {
        let _ = writeln!(w, "    <Outputs>");
        for (v, dependencies) in &outputs {
            let _ = writeln!(
                w,
                r#"      <Unknown index="{}" dependencies="{dependencies}"/>"#,
                v.vr
            );
        }
        let _ = writeln!(w, "    </Outputs>");
        let derivatives = derivatives(m);
        if !derivatives.is_empty() {
            let _ = writeln!(w, "    <Derivatives>");
            for (v, _) in &derivatives {
                let _ = writeln!(
                    w,
                    r#"      <Unknown index="{}" dependencies="{}"/>"#,
                    v.vr,
                    dependency_list(v, |d| vr_of(m, d) as usize)
                );
            }
            let _ = writeln!(w, "    </Derivatives>");
        }
        // Outputs with initial="calculated" and the state derivatives (FMI 2.0.4, 2.2.8).
        let _ = writeln!(w, "    <InitialUnknowns>");
        for v in initial_unknowns(m) {
            let _ = writeln!(w, r#"      <Unknown index="{}"/>"#, v.vr);
        }
        let _ = writeln!(w, "    </InitialUnknowns>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        for good in [
            "u1",
            "backstepping.c[1]",
            "identifier.theta_g2[1,2]",
            "M.m11_const",
        ] {
            assert!(is_structured_name(good), "{good}");
        }
        assert!(is_structured_name("der(theta1)"));
        assert!(is_structured_name("der(a.b[2])"));
        for bad in [
            "c[0]", "c[1", "a..b", "1x", "c[01]", "x y", "a.[1]", "der()", "der(x", "der(1x)",
        ] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }
}
