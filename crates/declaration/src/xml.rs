//! The parts of a `modelDescription.xml` that FMI 2.0 and FMI 3.0 write alike: attribute text,
//! `<UnitDefinitions>`, `<LogCategories>` with `<DefaultExperiment>`, a variable's `initial` and
//! typed attributes, and the outputs with their dependencies.

use crate::parse::{Model, Var};
use crate::units;
use std::fmt::Write as _;

/// Text for an XML attribute value.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The XML declaration, the comment naming the source, and the opening `<fmiModelDescription`
/// with the attributes both versions write (`identity`: the GUID or the instantiation token
/// attribute; `more`: attributes only this version has), closed by `>`.
pub fn opening(
    w: &mut String,
    m: &Model,
    fmi_version: &str,
    identity: &str,
    version: &str,
    more: &str,
) {
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<!-- Written by build.rs from modelDescription/{name}.xml, the declaration of every variable. -->
<fmiModelDescription
  fmiVersion="{fmi_version}"
  modelName="{name}"
  {identity}
  description="{description}"
  author="flexible-joint-fmu developers"
  version="{version}"
  generationTool="flexible-joint-fmu build.rs"
  variableNamingConvention="structured"{more}>"#,
        name = m.name,
        description = escape(&m.description),
    );
}

/// `<UnitDefinitions>` of `units` (each with its base units), nothing when there are none.
pub fn unit_definitions<'a>(w: &mut String, units: impl IntoIterator<Item = &'a str>) {
    let mut body = String::new();
    for u in units {
        let e = units::parse(u).expect("checked");
        let base = units::base_unit_attributes(&e);
        let _ = writeln!(
            body,
            r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
            escape(u)
        );
    }
    if !body.is_empty() {
        let _ = write!(w, "  <UnitDefinitions>\n{body}  </UnitDefinitions>\n");
    }
}

/// `<LogCategories>` and `<DefaultExperiment>` of the model.
pub fn categories_and_experiment(w: &mut String, m: &Model) {
    let _ = writeln!(w, "  <LogCategories>");
    for (name, description) in &m.categories {
        let _ = writeln!(
            w,
            r#"    <Category name="{name}" description="{}"/>"#,
            escape(description)
        );
    }
    let _ = writeln!(w, "  </LogCategories>");
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="0" stopTime="{}" stepSize="{}"/>"#,
        m.stop_time, m.step_size
    );
}

/// ` initial="…"`, or nothing when the declaration leaves it to the standard's default.
pub fn initial(v: &Var) -> String {
    if v.initial.is_empty() {
        String::new()
    } else {
        format!(r#" initial="{}""#, v.initial)
    }
}

/// The typed attributes ` unit="…" min="…" max="…" start="…"` that the variable declares.
pub fn typed_attributes(v: &Var) -> String {
    let mut attributes = String::new();
    for (key, value) in [
        ("unit", &v.unit),
        ("min", &v.min),
        ("max", &v.max),
        ("start", &v.start),
    ] {
        if let Some(value) = value {
            let _ = write!(attributes, r#" {key}="{}""#, escape(value));
        }
    }
    attributes
}

/// The numbers (`number_of`: index or value reference) of the inputs and states `v` depends
/// on, in increasing order and space-separated as `dependencies` wants them.
pub fn dependency_list(v: &Var, number_of: impl Fn(&str) -> usize) -> String {
    let mut numbers: Vec<usize> = v
        .depends_on
        .as_ref()
        .expect("outputs and derivatives have dependencies")
        .iter()
        .map(|d| number_of(d))
        .collect();
    numbers.sort_unstable();
    numbers.dedup();
    let text: Vec<String> = numbers.iter().map(usize::to_string).collect();
    text.join(" ")
}

/// The outputs, each with the numbers (`number_of`: index or value reference) of the inputs
/// and states it depends on, space-separated as `dependencies` wants them.
pub fn outputs_and_dependencies(
    m: &Model,
    number_of: impl Fn(&str) -> usize,
) -> Vec<(&Var, String)> {
    m.variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| (v, dependency_list(v, &number_of)))
        .collect()
}
