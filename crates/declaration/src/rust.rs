//! The Rust written from a declaration: the model-description module of the FMI layer (value
//! references, variable table, the FMU crate's get/set binding as a macro) and the presets of
//! the model crate.

use crate::fmi2::number;
use crate::parse::{FieldValue, Model, Preset, StructDecl, Var};
use std::fmt::Write as _;

/// The constant of a variable's value reference: `backstepping.c[1]` → `BACKSTEPPING_C_1`.
pub fn const_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_uppercase()
            } else {
                '_'
            }
        })
        .collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    s.trim_matches('_').to_string()
}

/// `FlexibleJointPlant` → `flexible_joint_plant`.
pub fn module_name(model: &str) -> String {
    let mut out = String::new();
    for (i, c) in model.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

fn option_number(v: &Var, t: &Option<String>) -> String {
    match t {
        None => "None".into(),
        Some(t) => format!("Some({:?})", number(v, t).expect("checked")),
    }
}

fn capitalized(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
        .unwrap_or_default()
}

/// What identifies a model description of each version: the FMI 2.0 GUID and the FMI 3.0
/// instantiation token, each with the file in OUT_DIR that holds the final XML.
pub struct Identities<'a> {
    pub guid: &'a str,
    pub xml_file: &'a str,
    pub token: &'a str,
    pub xml3_file: &'a str,
}

/// The module `md::<model>` of the FMI layer: GUID and instantiation token, the final XMLs of
/// both versions, value references, the variable table, and the macro `<model>_binding!()`
/// that writes the six get/set methods of the FMU crate's `FmuModel` implementation.
pub fn description_module(m: &Model, ids: &Identities, handle_tag: u64) -> String {
    let Identities {
        guid,
        xml_file,
        token,
        xml3_file,
    } = ids;
    let module = module_name(&m.name);
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(
        w,
        "/// Written by build.rs from modelDescription/{}.xml.",
        m.name
    );
    let _ = writeln!(w, "#[allow(dead_code)]\npub mod {module} {{");
    let _ = writeln!(w, "    use crate::description::*;");
    let _ = writeln!(w, "    pub const MODEL_IDENTIFIER: &str = {:?};", m.name);
    let _ = writeln!(w, "    pub const GUID: &str = {guid:?};");
    let _ = writeln!(w, "    pub const INSTANTIATION_TOKEN: &str = {token:?};");
    let _ = writeln!(
        w,
        "    pub const MODEL_DESCRIPTION_XML: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/{xml_file}\"));"
    );
    let _ = writeln!(
        w,
        "    pub const MODEL_DESCRIPTION_XML3: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/{xml3_file}\"));"
    );
    let _ = writeln!(
        w,
        "    /// The value reference of the independent variable `time` (FMI 3.0 only)."
    );
    let _ = writeln!(
        w,
        "    pub const TIME: u32 = {};",
        crate::fmi3::time_value_reference(m)
    );
    let _ = writeln!(
        w,
        "    /// Value references, one per variable (its 1-based position in `<ModelVariables>`)."
    );
    let _ = writeln!(w, "    pub mod vr {{");
    for v in &m.variables {
        let _ = writeln!(
            w,
            "        /// `{}`: {}",
            v.name,
            v.description.replace('[', "\\[")
        );
        let _ = writeln!(
            w,
            "        pub const {}: u32 = {};",
            const_name(&v.name),
            v.vr
        );
    }
    let _ = writeln!(w, "    }}");
    let _ = writeln!(w, "    pub static VARIABLES: &[Variable] = &[");
    for v in &m.variables {
        let initial = match v.initial.as_str() {
            "" => "None".to_string(),
            i => capitalized(i),
        };
        let _ = writeln!(
            w,
            "        Variable {{ name: {:?}, vr: {}, base: BaseType::{}, causality: Causality::{}, variability: Variability::{}, initial: Initial::{initial}, unit: {:?}, start: {}, min: {}, max: {}, description: {:?} }},",
            v.name,
            v.vr,
            v.base,
            capitalized(&v.causality),
            capitalized(&v.variability),
            v.unit.clone().unwrap_or_default(),
            option_number(v, &v.start),
            option_number(v, &v.min),
            option_number(v, &v.max),
            v.description
        );
    }
    let _ = writeln!(w, "    ];");
    let _ = writeln!(
        w,
        "    /// The Rust field path of each parameter below the parameter struct, and its name."
    );
    let _ = writeln!(w, "    pub static PARAMETER_FIELDS: &[(&str, &str)] = &[");
    for v in &m.variables {
        if let Some(path) = &v.field_path {
            let _ = writeln!(w, "        ({path:?}, {:?}),", v.name);
        }
    }
    let _ = writeln!(w, "    ];");
    let list = |w: &mut String, name: &str, doc: &str, vrs: Vec<u32>| {
        let items: Vec<String> = vrs.iter().map(u32::to_string).collect();
        let _ = writeln!(w, "    /// {doc}");
        let _ = writeln!(
            w,
            "    pub static {name}: &[u32] = &[{}];",
            items.join(", ")
        );
    };
    list(
        w,
        "STATES",
        "The value references of the continuous-time states, in their order (Model Exchange).",
        m.variables
            .iter()
            .filter(|v| v.state)
            .map(|v| v.vr)
            .collect(),
    );
    list(
        w,
        "DERIVATIVES",
        "The value references of the state derivatives, in the order of the states.",
        crate::fmi2::derivatives(m)
            .iter()
            .map(|(v, _)| v.vr)
            .collect(),
    );
    list(
        w,
        "EVENT_INDICATORS",
        "The value references of the event indicators, in their order.",
        m.variables
            .iter()
            .filter(|v| v.event_indicator)
            .map(|v| v.vr)
            .collect(),
    );
    let _ = writeln!(w, "    pub static LOG_CATEGORIES: &[&str] = &[");
    for (c, _) in &m.categories {
        let _ = writeln!(w, "        {c:?},");
    }
    let _ = writeln!(w, "    ];");
    let _ = writeln!(
        w,
        "    pub static DESCRIPTION: ModelDescription = ModelDescription {{ model_identifier: MODEL_IDENTIFIER, guid: GUID, xml: MODEL_DESCRIPTION_XML, instantiation_token: INSTANTIATION_TOKEN, xml3: MODEL_DESCRIPTION_XML3, variables: VARIABLES, states: STATES, derivatives: DERIVATIVES, event_indicators: EVENT_INDICATORS, log_categories: LOG_CATEGORIES, parameter_fields: PARAMETER_FIELDS, default_stop_time: {:?}, handle_tag: {handle_tag:#018x} }};",
        m.stop_time
    );
    let _ = writeln!(w, "}}");
    let _ = writeln!(w, "{}", binding_macro(m, &module));
    s
}

/// The statements that follow a set of `v`: the parameter hook, or the input hook with
/// `{changed}` filled in.
fn hook(m: &Model, v: &Var) -> String {
    match v.causality.as_str() {
        "parameter" => m.parameter_hook.clone().unwrap_or_default(),
        "input" => m
            .input_hook
            .as_ref()
            .map(|h| h.replace("{changed}", "before != value"))
            .unwrap_or_default(),
        _ => String::new(),
    }
}

/// The macro `<module>_binding!()`, the get/set methods of `FmuModel` for this model.
fn binding_macro(m: &Model, module: &str) -> String {
    let mut get = [String::new(), String::new(), String::new()];
    let mut set = [String::new(), String::new(), String::new()];
    for v in &m.variables {
        let t = match v.base.as_str() {
            "Real" => 0,
            "Integer" => 1,
            _ => 2,
        };
        let read = if t == 1 {
            format!("::core::convert::TryFrom::try_from({}).ok()", v.get)
        } else {
            format!("Some({})", v.get)
        };
        let _ = writeln!(get[t], "                {} => {read}, // {}", v.vr, v.name);
        let Some(place) = &v.set else { continue };
        let hook = hook(m, v);
        let before = if v.causality == "input" && hook.contains("before") {
            format!("let before = {place}; ")
        } else {
            String::new()
        };
        let arm = if t == 1 {
            format!(
                "match ::core::convert::TryFrom::try_from(value) {{ Ok(v) => {{ {place} = v; {hook}; true }} Err(_) => false }}"
            )
        } else {
            format!("{{ {before}{place} = value; {hook}; true }}")
        };
        let _ = writeln!(set[t], "                {} => {arm}, // {}", v.vr, v.name);
    }
    let [gr, gi, gb] = get;
    let [sr, si, sb] = set;
    format!(
        r#"/// The get/set methods of `FmuModel` for {name}, from its declaration: invoke inside the
/// FMU crate's `impl FmuModel` (each arm reads or writes the Rust place the declaration names).
#[macro_export]
macro_rules! {module}_binding {{
    () => {{
        fn get_real(&mut self, vr: u32) -> Option<f64> {{
            match vr {{
{gr}                _ => None,
            }}
        }}
        #[allow(clippy::unit_arg)]
        fn set_real(&mut self, vr: u32, value: f64) -> bool {{
            match vr {{
{sr}                _ => false,
            }}
        }}
        #[allow(clippy::unnecessary_fallible_conversions, clippy::useless_conversion)]
        fn get_integer(&mut self, vr: u32) -> Option<i32> {{
            match vr {{
{gi}                _ => None,
            }}
        }}
        #[allow(clippy::unnecessary_fallible_conversions, clippy::useless_conversion)]
        fn set_integer(&mut self, vr: u32, value: i32) -> bool {{
            match vr {{
{si}                _ => false,
            }}
        }}
        fn get_boolean(&mut self, vr: u32) -> Option<bool> {{
            match vr {{
{gb}                _ => None,
            }}
        }}
        fn set_boolean(&mut self, vr: u32, value: bool) -> bool {{
            match vr {{
{sb}                _ => false,
            }}
        }}
    }};
}}"#,
        name = m.name
    )
}

/// A Rust literal of the value of `v` in `preset`.
fn literal(v: &Var, preset: Preset) -> String {
    let text = match preset {
        Preset::Start => v.start.as_ref(),
        Preset::Paper => v.paper.as_ref().or(v.start.as_ref()),
    }
    .expect("parameters have a start value");
    let x = number(v, text).expect("checked");
    match v.base.as_str() {
        "Real" => format!("{x:?}"),
        "Boolean" => (x != 0.0).to_string(),
        _ => format!(
            "::core::convert::TryFrom::try_from({}i32).expect({:?})",
            x as i32,
            format!("{}: a declared value", v.name)
        ),
    }
}

fn value(m: &Model, f: &FieldValue, preset: Preset, indent: usize) -> String {
    match f {
        FieldValue::Scalar(i) => literal(&m.variables[*i], preset),
        FieldValue::Array(items) => {
            let inner: Vec<String> = items.iter().map(|x| value(m, x, preset, indent)).collect();
            format!("[{}]", inner.join(", "))
        }
        FieldValue::Struct(s) => struct_literal(m, s, preset, indent),
    }
}

fn struct_literal(m: &Model, s: &StructDecl, preset: Preset, indent: usize) -> String {
    let pad = "    ".repeat(indent + 1);
    let mut out = format!("{} {{\n", s.rust_type);
    for (field, f) in &s.fields {
        let _ = writeln!(out, "{pad}{field}: {},", value(m, f, preset, indent + 1));
    }
    out.push_str(&"    ".repeat(indent));
    out.push('}');
    out
}

/// The parameter struct of `m` with every value of `preset`, as a Rust expression (for a
/// model crate's build script): each field of the struct literal is a declared parameter, so
/// a field the declaration misses, or one the struct no longer has, does not compile.
pub fn preset(m: &Model, preset: Preset) -> String {
    let s = m.parameters.as_ref().expect("a model with parameters");
    format!(
        "// Written by build.rs from modelDescription/{}.xml.\n{}\n",
        m.name,
        struct_literal(m, s, preset, 0)
    )
}
