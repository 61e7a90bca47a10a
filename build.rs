//! Build script: `modelDescription/*.xml` is the single source of truth for the FMU variables.
//!
//! For every model description it
//! 1. parses the XML (quick-xml) and checks it against the rules of the FMI 2.0 standard that a
//!    hand-written description can break (value references, causality/variability/initial,
//!    units, start values, `<ModelStructure>` indices and dependencies, `<InitialUnknowns>`);
//! 2. derives the GUID as a SHA-256 fingerprint of the source XML and writes the final
//!    `modelDescription.xml` (placeholder `@GUID@` replaced) into `OUT_DIR`;
//! 3. generates a Rust module with the GUID, the final XML, one value-reference constant per
//!    variable and the variable table used by the generic FMI layer.
//!
//! A variable added to or removed from the XML therefore changes the Rust constants (the code
//! that binds the model to them fails to compile or a test fails), and the GUID compiled into the
//! library is always the one in the packed `modelDescription.xml`.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use sha2::{Digest, Sha256};
use std::collections::{BTreeSet, HashMap};
use std::fmt::Write as _;
use std::path::Path;

#[derive(Debug, Default, Clone)]
struct Var {
    name: String,
    vr: u32,
    description: String,
    causality: String,
    variability: String,
    initial: String,
    base: String,
    unit: Option<String>,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
    /// 1-based index announced by a `<!-- index N -->` comment, if any.
    announced_index: Option<usize>,
}

#[derive(Debug, Default)]
struct Description {
    model_name: String,
    guid: String,
    model_identifier: String,
    units: BTreeSet<String>,
    categories: Vec<(String, String)>,
    vars: Vec<Var>,
    outputs: Vec<(usize, Option<Vec<usize>>)>,
    initial_unknowns: Vec<(usize, Option<Vec<usize>>)>,
    default_stop_time: Option<f64>,
}

fn attrs(e: &BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.expect("malformed XML attribute");
            (
                String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                a.unescape_value()
                    .expect("bad XML escape in attribute")
                    .into_owned(),
            )
        })
        .collect()
}

fn parse_indices(s: &str) -> Vec<usize> {
    s.split_whitespace()
        .map(|t| {
            t.parse()
                .unwrap_or_else(|_| panic!("bad index '{t}' in dependencies"))
        })
        .collect()
}

fn parse(xml: &str) -> Description {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut d = Description::default();
    let mut path: Vec<String> = Vec::new();
    let mut pending_index: Option<usize> = None;
    loop {
        let ev = reader.read_event().expect("malformed XML");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Comment(c) => {
                let text = String::from_utf8_lossy(c.as_ref()).trim().to_string();
                if let Some(n) = text.strip_prefix("index ") {
                    pending_index = Some(n.trim().parse().expect("bad index comment"));
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let a = attrs(&e);
        let parent = path.last().map(String::as_str).unwrap_or("");
        match name.as_str() {
            "fmiModelDescription" => {
                assert_eq!(a.get("fmiVersion").map(String::as_str), Some("2.0"));
                d.model_name = a["modelName"].clone();
                d.guid = a["guid"].clone();
            }
            "CoSimulation" => d.model_identifier = a["modelIdentifier"].clone(),
            "ModelExchange" => panic!("this project exports Co-Simulation only"),
            "Unit" => {
                d.units.insert(a["name"].clone());
            }
            "Category" => d.categories.push((
                a["name"].clone(),
                a.get("description").cloned().unwrap_or_default(),
            )),
            "DefaultExperiment" => {
                d.default_stop_time = a.get("stopTime").map(|s| s.parse().unwrap());
            }
            "ScalarVariable" => {
                let v = Var {
                    name: a["name"].clone(),
                    vr: a["valueReference"].parse().expect("valueReference"),
                    description: a.get("description").cloned().unwrap_or_default(),
                    causality: a.get("causality").cloned().unwrap_or("local".into()),
                    variability: a.get("variability").cloned().unwrap_or("continuous".into()),
                    initial: a.get("initial").cloned().unwrap_or_default(),
                    announced_index: pending_index.take(),
                    ..Default::default()
                };
                d.vars.push(v);
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                if parent == "ScalarVariable" =>
            {
                let v = d.vars.last_mut().unwrap();
                v.base = name.clone();
                v.unit = a.get("unit").cloned();
                v.start = a.get("start").cloned();
                v.min = a.get("min").cloned();
                v.max = a.get("max").cloned();
            }
            "Unknown" => {
                let idx: usize = a["index"].parse().expect("Unknown index");
                let deps = a.get("dependencies").map(|s| parse_indices(s));
                match parent {
                    "Outputs" => d.outputs.push((idx, deps)),
                    "InitialUnknowns" => d.initial_unknowns.push((idx, deps)),
                    "Derivatives" => panic!("Co-Simulation FMUs here declare no <Derivatives>"),
                    p => panic!("<Unknown> under <{p}>"),
                }
            }
            _ => {}
        }
        if !empty {
            path.push(name);
        }
    }
    d
}

fn check(file: &str, d: &Description) {
    let fail = |msg: String| -> ! { panic!("{file}: {msg}") };
    if d.guid != "@GUID@" {
        fail("guid must be the placeholder \"@GUID@\"; build.rs fills in the fingerprint".into());
    }
    if d.model_identifier != d.model_name {
        fail("modelIdentifier must equal modelName".into());
    }
    if d.categories.is_empty() {
        fail("<LogCategories> must declare the categories the FMU logs with".into());
    }
    let mut names = BTreeSet::new();
    let mut consts = BTreeSet::new();
    for (i, v) in d.vars.iter().enumerate() {
        let at = format!("variable '{}' (index {})", v.name, i + 1);
        if v.vr as usize != i {
            fail(format!(
                "{at}: valueReference must be its 0-based position {i}"
            ));
        }
        if let Some(n) = v.announced_index {
            if n != i + 1 {
                fail(format!("{at}: the comment says index {n}"));
            }
        }
        if !names.insert(v.name.clone()) {
            fail(format!("{at}: duplicate name"));
        }
        if !consts.insert(const_name(&v.name)) {
            fail(format!(
                "{at}: constant name {} collides",
                const_name(&v.name)
            ));
        }
        let ok_name = v
            .name
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic())
            && v.name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok_name {
            fail(format!("{at}: name must be a plain identifier"));
        }
        if v.description.trim().is_empty() {
            fail(format!("{at}: every variable needs a description"));
        }
        match v.base.as_str() {
            "Real" => match &v.unit {
                Some(u) if d.units.contains(u) => {}
                Some(u) => fail(format!("{at}: unit '{u}' is not in <UnitDefinitions>")),
                None => fail(format!("{at}: every Real needs a unit")),
            },
            "Integer" | "Boolean" => {}
            other => fail(format!(
                "{at}: base type '{other}' not supported by the FMI layer"
            )),
        }
        // Causality / variability / initial combinations used by this project (FMI 2.0, 2.2.7).
        let ok = match (
            v.causality.as_str(),
            v.variability.as_str(),
            v.initial.as_str(),
        ) {
            ("parameter", "fixed" | "tunable", "exact") => v.start.is_some(),
            ("input", "continuous" | "discrete", "") => v.start.is_some(),
            ("output", "continuous" | "discrete", "calculated") => v.start.is_none(),
            ("output", "continuous" | "discrete", "exact") => v.start.is_some(),
            ("local", "continuous" | "discrete", "calculated") => v.start.is_none(),
            _ => false,
        };
        if !ok {
            fail(format!(
                "{at}: causality={} variability={} initial={} start={:?} is not a combination this FMI layer supports",
                v.causality, v.variability, v.initial, v.start
            ));
        }
        if v.base == "Real" && v.variability == "discrete" {
            // Allowed by the standard, but the FMI layer treats Reals as continuous or parameters.
            fail(format!("{at}: discrete Reals are not supported"));
        }
        let num = |s: &Option<String>| -> Option<f64> {
            s.as_ref().map(|t| match v.base.as_str() {
                "Boolean" => match t.as_str() {
                    "true" | "1" => 1.0,
                    "false" | "0" => 0.0,
                    _ => fail(format!("{at}: bad Boolean '{t}'")),
                },
                _ => t
                    .parse::<f64>()
                    .unwrap_or_else(|_| fail(format!("{at}: bad number '{t}'"))),
            })
        };
        let (start, min, max) = (num(&v.start), num(&v.min), num(&v.max));
        for x in [start, min, max].into_iter().flatten() {
            if !x.is_finite() {
                fail(format!("{at}: start/min/max must be finite"));
            }
        }
        if v.base == "Integer" {
            for x in [start, min, max].into_iter().flatten() {
                if x.fract() != 0.0 || x.abs() > i32::MAX as f64 {
                    fail(format!(
                        "{at}: Integer attribute {x} is not a 32-bit integer"
                    ));
                }
            }
        }
        if let (Some(s), Some(lo)) = (start, min) {
            if s < lo {
                fail(format!("{at}: start {s} below min {lo}"));
            }
        }
        if let (Some(s), Some(hi)) = (start, max) {
            if s > hi {
                fail(format!("{at}: start {s} above max {hi}"));
            }
        }
    }
    // <Outputs>: exactly the outputs, ascending; dependencies only on inputs.
    let outputs: Vec<usize> = (0..d.vars.len())
        .filter(|&i| d.vars[i].causality == "output")
        .map(|i| i + 1)
        .collect();
    let listed: Vec<usize> = d.outputs.iter().map(|o| o.0).collect();
    if listed != outputs {
        fail(format!(
            "<Outputs> must list exactly the outputs {outputs:?} in order, has {listed:?}"
        ));
    }
    for (idx, deps) in &d.outputs {
        let Some(deps) = deps else {
            fail(format!(
                "output index {idx}: give `dependencies` explicitly (absent means 'all inputs')"
            ));
        };
        for &j in deps {
            let ok = j >= 1 && j <= d.vars.len() && d.vars[j - 1].causality == "input";
            if !ok {
                fail(format!(
                    "output index {idx}: dependency {j} is not an input"
                ));
            }
        }
        if !deps.windows(2).all(|w| w[0] < w[1]) {
            fail(format!(
                "output index {idx}: dependencies must be ascending and unique"
            ));
        }
    }
    // <InitialUnknowns>: exactly outputs with initial approx/calculated and calculated parameters.
    let required: Vec<usize> = (0..d.vars.len())
        .filter(|&i| {
            let v = &d.vars[i];
            (v.causality == "output" && matches!(v.initial.as_str(), "approx" | "calculated"))
                || v.causality == "calculatedParameter"
        })
        .map(|i| i + 1)
        .collect();
    let listed: Vec<usize> = d.initial_unknowns.iter().map(|o| o.0).collect();
    if listed != required {
        fail(format!(
            "<InitialUnknowns> must be exactly {required:?} (FMI 2.0, 2.2.8), has {listed:?}"
        ));
    }
    if d.default_stop_time.is_none() {
        fail("<DefaultExperiment> needs a stopTime".into());
    }
}

fn const_name(name: &str) -> String {
    name.to_ascii_uppercase()
}

fn guid_of(xml: &str) -> String {
    let h = Sha256::digest(xml.as_bytes());
    let x: String = h[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

fn rust_module(d: &Description, guid: &str, final_xml_file: &str) -> String {
    let mut s = String::new();
    let w = &mut s;
    writeln!(
        w,
        "/// Generated by build.rs from modelDescription/{}.xml.",
        d.model_name
    )
    .unwrap();
    writeln!(w, "#[allow(dead_code)]").unwrap();
    writeln!(w, "pub mod {} {{", module_name(&d.model_name)).unwrap();
    writeln!(w, "    use crate::description::*;").unwrap();
    writeln!(
        w,
        "    pub const MODEL_IDENTIFIER: &str = {:?};",
        d.model_identifier
    )
    .unwrap();
    writeln!(w, "    pub const GUID: &str = {guid:?};").unwrap();
    writeln!(
        w,
        "    pub const MODEL_DESCRIPTION_XML: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/{final_xml_file}\"));"
    )
    .unwrap();
    writeln!(
        w,
        "    /// Value references, one per variable (equal to the 0-based index)."
    )
    .unwrap();
    writeln!(w, "    pub mod vr {{").unwrap();
    for v in &d.vars {
        writeln!(w, "        /// `{}`: {}", v.name, v.description).unwrap();
        writeln!(
            w,
            "        pub const {}: u32 = {};",
            const_name(&v.name),
            v.vr
        )
        .unwrap();
    }
    writeln!(w, "    }}").unwrap();
    writeln!(w, "    pub static VARIABLES: &[Variable] = &[").unwrap();
    for v in &d.vars {
        let base = match v.base.as_str() {
            "Real" => "BaseType::Real",
            "Integer" => "BaseType::Integer",
            _ => "BaseType::Boolean",
        };
        let caus = match v.causality.as_str() {
            "parameter" => "Causality::Parameter",
            "input" => "Causality::Input",
            "output" => "Causality::Output",
            _ => "Causality::Local",
        };
        let var = match v.variability.as_str() {
            "fixed" => "Variability::Fixed",
            "tunable" => "Variability::Tunable",
            "discrete" => "Variability::Discrete",
            _ => "Variability::Continuous",
        };
        let init = match v.initial.as_str() {
            "exact" => "Initial::Exact",
            "calculated" => "Initial::Calculated",
            _ => "Initial::None",
        };
        let num = |s: &Option<String>| -> String {
            match s {
                None => "None".into(),
                Some(t) => {
                    let x: f64 = match t.as_str() {
                        "true" => 1.0,
                        "false" => 0.0,
                        t => t.parse().unwrap(),
                    };
                    format!("Some({x:?})")
                }
            }
        };
        writeln!(
            w,
            "        Variable {{ name: {:?}, vr: {}, base: {base}, causality: {caus}, variability: {var}, initial: {init}, unit: {:?}, start: {}, min: {}, max: {}, description: {:?} }},",
            v.name,
            v.vr,
            v.unit.clone().unwrap_or_default(),
            num(&v.start),
            num(&v.min),
            num(&v.max),
            v.description
        )
        .unwrap();
    }
    writeln!(w, "    ];").unwrap();
    writeln!(w, "    pub static LOG_CATEGORIES: &[&str] = &[").unwrap();
    for (c, _) in &d.categories {
        writeln!(w, "        {c:?},").unwrap();
    }
    writeln!(w, "    ];").unwrap();
    writeln!(
        w,
        "    pub static DESCRIPTION: ModelDescription = ModelDescription {{"
    )
    .unwrap();
    writeln!(w, "        model_identifier: MODEL_IDENTIFIER, guid: GUID, xml: MODEL_DESCRIPTION_XML, variables: VARIABLES, log_categories: LOG_CATEGORIES,").unwrap();
    writeln!(
        w,
        "        default_stop_time: {:?},",
        d.default_stop_time.unwrap()
    )
    .unwrap();
    writeln!(w, "        handle_tag: {:#018x},", handle_tag(guid)).unwrap();
    writeln!(w, "    }};").unwrap();
    writeln!(w, "}}").unwrap();
    s
}

/// FNV-1a of the GUID: the tag of this model's instance and FMU-state handles.
fn handle_tag(guid: &str) -> u64 {
    guid.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn module_name(model: &str) -> String {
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

fn main() {
    let out_dir = std::env::var("OUT_DIR").unwrap();
    println!("cargo:rerun-if-changed=modelDescription");
    println!("cargo:rerun-if-changed=build.rs");
    let mut files: Vec<_> = std::fs::read_dir("modelDescription")
        .expect("modelDescription/ folder")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();
    let mut generated = String::new();
    let mut modules = Vec::new();
    for path in &files {
        println!("cargo:rerun-if-changed={}", path.display());
        let xml = std::fs::read_to_string(path).unwrap();
        let file = path.display().to_string();
        let d = parse(&xml);
        let stem = path.file_stem().unwrap().to_string_lossy();
        if d.model_name != stem {
            panic!(
                "{file}: modelName '{}' must equal the file name",
                d.model_name
            );
        }
        check(&file, &d);
        let guid = guid_of(&xml);
        let final_xml = xml.replacen("@GUID@", &guid, 1);
        let final_name = format!("{}.modelDescription.xml", d.model_name);
        std::fs::write(Path::new(&out_dir).join(&final_name), final_xml).unwrap();
        generated.push_str(&rust_module(&d, &guid, &final_name));
        modules.push(module_name(&d.model_name));
    }
    generated.push_str("/// Every model description of this project.\n");
    generated.push_str("pub static ALL: &[&crate::description::ModelDescription] = &[\n");
    for m in &modules {
        generated.push_str(&format!("    &{m}::DESCRIPTION,\n"));
    }
    generated.push_str("];\n");
    std::fs::write(Path::new(&out_dir).join("model_descriptions.rs"), generated).unwrap();
}
