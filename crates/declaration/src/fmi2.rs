//! The FMI 2.0 `modelDescription.xml` of a declaration, and the rules of the standard
//! (FMI 2.0.4, chapter 2.2) that a declaration could break, checked before anything is written.

use crate::parse::{Model, Var};
use crate::units;
pub use crate::xml::escape;
use crate::xml::{
    categories_and_experiment, initial, opening, outputs_and_dependencies, typed_attributes,
    unit_definitions,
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
/// identifiers, each optionally with an array subscript of positive integers.
pub fn is_structured_name(name: &str) -> bool {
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
        if let Some(deps) = &v.depends_on {
            for d in deps {
                let ok = m
                    .variables
                    .iter()
                    .any(|w| w.name == *d && w.causality == "input");
                if !ok {
                    return Err(at(format!("depends on '{d}', which is not an input")));
                }
            }
        }
    }
    Ok(())
}

/// The 1-based index of variable `name`.
/// The 1-based index of a variable in `<ModelVariables>`: its value reference.
fn index_of(m: &Model, name: &str) -> usize {
    m.variables
        .iter()
        .find(|v| v.name == name)
        .expect("checked")
        .vr as usize
}

/// The FMI 2.0 modelDescription.xml, with `guid` and the version number `version`.
pub fn model_description(m: &Model, guid: &str, version: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    opening(
        w,
        m,
        "2.0",
        &format!(r#"guid="{guid}""#),
        version,
        "\n  numberOfEventIndicators=\"0\"",
    );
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
        let _ = writeln!(w, "      <{}{}/>", v.base, typed_attributes(v));
        let _ = writeln!(w, "    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let outputs = outputs_and_dependencies(m, |d| index_of(m, d));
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
        // Outputs with initial="calculated" (FMI 2.0.4, 2.2.8): all of them.
        let _ = writeln!(w, "    <InitialUnknowns>");
        for (v, _) in &outputs {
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
        for bad in ["c[0]", "c[1", "a..b", "1x", "c[01]", "x y", "a.[1]"] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }
}
