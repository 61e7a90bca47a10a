//! Reading a declaration: `<Model>` with `<LogCategory>`, `<Inputs>`, `<Outputs>` and
//! `<Parameters>` (with nested `<Struct>`s), each variable element expanded into its scalar
//! variables in declaration order (the value reference is the position).

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;

/// One scalar variable, expanded from its declaration.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    pub name: String,
    /// The value reference: the variable's 1-based position in `<ModelVariables>`.
    pub vr: u32,
    /// "Real", "Integer" or "Boolean".
    pub base: String,
    /// "input", "output", "parameter" or "local" (the state derivatives and event indicators).
    pub causality: String,
    pub variability: String,
    /// "exact", "calculated" or "" (inputs).
    pub initial: String,
    pub unit: Option<String>,
    pub start: Option<String>,
    /// The value Section IV gives (parameters; the start value where it says nothing else).
    pub paper: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
    pub description: String,
    /// The Rust expression that reads the variable (inside the FMU model's `impl`).
    pub get: String,
    /// The Rust place written by a set (inputs and parameters).
    pub set: Option<String>,
    /// Outputs and state derivatives: the inputs and states they depend on, by name.
    pub depends_on: Option<Vec<String>>,
    /// A continuous-time state of Model Exchange (an output declared with `state="true"`).
    pub state: bool,
    /// A state derivative (`<Derivatives>`): the name of its state.
    pub derivative_of: Option<String>,
    /// An event indicator (`<EventIndicators>`), in the order of the indicators.
    pub event_indicator: bool,
    /// The deviation of docs/paper-notes.md this value is part of, if any.
    pub deviation: Option<String>,
    /// How the unit follows from the equation the variable appears in, where that is not
    /// plain (docs/units.md is written from these).
    pub unit_note: Option<String>,
    /// Parameters: the Rust field path below the parameter struct (`hodnn.backstepping.c[0]`),
    /// by which a model's validation names what it refuses.
    pub field_path: Option<String>,
}

/// What a struct of parameters is built from: each Rust field of `rust_type`, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct StructDecl {
    pub rust_type: String,
    pub fields: Vec<(String, FieldValue)>,
}

/// The value of one Rust field: one variable, an array of them, or a struct.
#[derive(Debug, Clone, PartialEq)]
pub enum FieldValue {
    /// The index of the variable in [`Model::variables`].
    Scalar(usize),
    Array(Vec<FieldValue>),
    Struct(StructDecl),
}

/// A model's declaration, its variables expanded.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub name: String,
    pub description: String,
    pub stop_time: f64,
    pub step_size: f64,
    pub categories: Vec<(String, String)>,
    pub variables: Vec<Var>,
    /// The parameters' Rust struct, for the presets; None if the model has no parameters.
    pub parameters: Option<StructDecl>,
    /// Statements run after a parameter or an input was set (`{changed}` in the input hook is
    /// whether the value changed).
    pub parameter_hook: Option<String>,
    pub input_hook: Option<String>,
}

/// Which column of the declaration a preset takes its values from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// The start values: the FMU's default configuration.
    Start,
    /// The values of Section IV (`paper`, else the start value).
    Paper,
}

type Attrs = HashMap<String, String>;

fn attrs(e: &BytesStart) -> Result<Attrs, String> {
    let mut out = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("malformed attribute: {e}"))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|e| format!("bad escape in attribute {key}: {e}"))?
            .into_owned();
        out.insert(key, value);
    }
    Ok(out)
}

/// A per-element list (`start="12 6 12 4"`) or one value for every element.
fn per_element(
    value: Option<&String>,
    n: usize,
    what: &str,
) -> Result<Vec<Option<String>>, String> {
    let Some(v) = value else {
        return Ok(vec![None; n]);
    };
    let items: Vec<&str> = v.split_whitespace().collect();
    match items.len() {
        1 => Ok(vec![Some(items[0].to_string()); n]),
        k if k == n => Ok(items.into_iter().map(|s| Some(s.to_string())).collect()),
        k => Err(format!("{what} has {k} values for {n} elements")),
    }
}

/// Element `k` of a per-element list separated by ';' (`dependsOn="a b; c"`), or the whole
/// text for every element when it has no ';'.
fn element_list(text: &str, n: usize, k: usize) -> Result<&str, String> {
    if !text.contains(';') {
        return Ok(text);
    }
    let parts: Vec<&str> = text.split(';').map(str::trim).collect();
    if parts.len() != n {
        return Err(format!(
            "{} ';'-separated lists for {n} elements",
            parts.len()
        ));
    }
    Ok(parts[k])
}

/// The dimensions of `size="4"` or `size="4,2"` (none: a scalar).
fn dims(a: &Attrs) -> Result<Vec<usize>, String> {
    match a.get("size") {
        None => Ok(Vec::new()),
        Some(s) => s
            .split(',')
            .map(|d| {
                d.trim()
                    .parse::<usize>()
                    .ok()
                    .filter(|&d| d > 0)
                    .ok_or_else(|| format!("bad size '{s}'"))
            })
            .collect(),
    }
}

/// The 0-based indices of element `k` of an array of `dims`, row-major.
fn indices(dims: &[usize], mut k: usize) -> Vec<usize> {
    let mut idx = vec![0; dims.len()];
    for d in (0..dims.len()).rev() {
        idx[d] = k % dims[d];
        k /= dims[d];
    }
    idx
}

/// Fills the placeholders of a template for element `k`: {i}, {j} (0-based indices), {I},
/// {J} (1-based), {k}, {K} (flat), {label}, {paper}.
fn fill(template: &str, idx: &[usize], k: usize, label: &str, paper: &str) -> String {
    let mut s = template.to_string();
    for (d, (lower, upper)) in [("{i}", "{I}"), ("{j}", "{J}")].iter().enumerate() {
        if let Some(&i) = idx.get(d) {
            s = s
                .replace(lower, &i.to_string())
                .replace(upper, &(i + 1).to_string());
        }
    }
    s.replace("{k}", &k.to_string())
        .replace("{K}", &(k + 1).to_string())
        .replace("{label}", label)
        .replace("{paper}", paper)
}

/// The Rust field a parameter binds to: `field=`, else the last part of its name
/// (`backstepping.c` → `c`).
fn field_of(a: &Attrs) -> String {
    a.get("field").cloned().unwrap_or_else(|| {
        let name = &a["name"];
        name.rsplit('.').next().unwrap_or(name).to_string()
    })
}

/// The context a variable element is read in.
struct Section<'a> {
    /// "input", "output", "parameter", or "derivative" and "indicator" (both local).
    causality: &'a str,
    /// Defaults of the enclosing `<Inputs>`/`<Outputs>`/`<Parameters>`.
    defaults: &'a Attrs,
    /// The Rust place of the enclosing struct of parameters (`self.controller.params.hodnn`).
    place: &'a str,
    /// The Rust place of the parameter struct itself (`self.controller.params`).
    root: &'a str,
}

/// Expands one variable element into its scalars; returns their indices in `vars`.
fn expand(
    base: &str,
    a: &Attrs,
    section: &Section,
    vars: &mut Vec<Var>,
) -> Result<(Vec<usize>, Vec<usize>), String> {
    let name = a.get("name").ok_or("a variable without a name")?;
    let at = |m: String| format!("variable '{name}': {m}");
    let dims = dims(a).map_err(at)?;
    let n: usize = dims.iter().product();
    let list = |key: &str| per_element(a.get(key), n, key).map_err(at);
    let (starts, papers, units, mins, maxs) = (
        list("start")?,
        list("paper")?,
        list("unit")?,
        list("min")?,
        list("max")?,
    );
    let deviations = list("deviation")?;
    let labels = match a.get("labels") {
        None => vec![String::new(); n],
        Some(l) => {
            // Separated by ';' when a label has spaces, else by white space.
            let l: Vec<String> = if l.contains(';') {
                l.split(';').map(|x| x.trim().to_string()).collect()
            } else {
                l.split_whitespace().map(String::from).collect()
            };
            if l.len() != n {
                return Err(at(format!("{} labels for {n} elements", l.len())));
            }
            l
        }
    };
    let description = a
        .get("description")
        .ok_or_else(|| at("no description".into()))?;
    let default = |key: &str| a.get(key).or(section.defaults.get(key)).cloned();
    let (derivative, indicator) = (
        section.causality == "derivative",
        section.causality == "indicator",
    );
    let causality = if derivative || indicator {
        "local"
    } else {
        section.causality
    };
    let variability = default("variability").unwrap_or_else(|| {
        match causality {
            "parameter" => "fixed",
            _ if base == "Boolean" || base == "Integer" => "discrete",
            _ => "continuous",
        }
        .to_string()
    });
    let initial = match causality {
        "parameter" => "exact",
        "output" | "local" => "calculated",
        _ => "",
    };
    let depends_on = match section.causality {
        "output" | "derivative" => Some(default("dependsOn").ok_or_else(|| {
            at("an output or a state derivative needs dependsOn (\"\" for none)".into())
        })?),
        _ => None,
    };
    let state = a.get("state").is_some_and(|s| s == "true");
    if state && causality != "output" {
        return Err(at("only an output can be a state (state=\"true\")".into()));
    }
    let of = match (derivative, a.get("of")) {
        (true, Some(of)) => Some(of.clone()),
        (true, None) => return Err(at("a state derivative names its state (of=)".into())),
        (false, Some(_)) => return Err(at("of= belongs to a state derivative".into())),
        (false, None) => None,
    };
    let (get_template, set_template) = match section.causality {
        "parameter" => {
            let place = format!("{}.{}", section.place, field_of(a));
            let suffix: String = (0..dims.len()).map(|d| ["[{i}]", "[{j}]"][d]).collect();
            (format!("{place}{suffix}"), Some(format!("{place}{suffix}")))
        }
        "input" => {
            let set = a
                .get("set")
                .ok_or_else(|| at("an input needs set=".into()))?;
            (set.clone(), Some(set.clone()))
        }
        _ => (
            a.get("get")
                .ok_or_else(|| at("an output or a local variable needs get=".into()))?
                .clone(),
            // A state is set by the importer's solver (Model Exchange).
            if state {
                Some(
                    a.get("set")
                        .ok_or_else(|| at("a state needs set= (its solver sets it)".into()))?
                        .clone(),
                )
            } else {
                None
            },
        ),
    };
    if dims.len() > 2 {
        return Err(at("at most two dimensions".into()));
    }
    let templated = name.contains('{');
    let mut made = Vec::new();
    for k in 0..n.max(1) {
        let idx = indices(&dims, k);
        let label = labels.get(k).map(String::as_str).unwrap_or("");
        let paper = papers[k].clone().or_else(|| starts[k].clone());
        let paper_text = paper.clone().unwrap_or_default();
        let full_name = if templated {
            fill(name, &idx, k, label, &paper_text)
        } else if dims.is_empty() {
            name.clone()
        } else {
            let one_based: Vec<String> = idx.iter().map(|i| (i + 1).to_string()).collect();
            format!("{name}[{}]", one_based.join(","))
        };
        let deviation = deviations[k].clone().filter(|d| d != "-");
        let mut text = fill(description, &idx, k, label, &paper_text);
        if section.causality == "parameter" && a.contains_key("paper") {
            let p = match units[k].as_deref() {
                Some(u) if u != "1" => format!("{paper_text} {u}"),
                _ => paper_text.clone(),
            };
            let differs = paper.as_deref().map(str::parse::<f64>)
                != starts[k].as_deref().map(str::parse::<f64>)
                || paper != starts[k] && !matches!(base, "Real" | "Integer");
            text.push_str(&match &deviation {
                Some(d) if differs => format!(" (Section IV: {p}; deviation {d})"),
                Some(d) => format!(" (Section IV: {p}; part of deviation {d})"),
                None => format!(" (Section IV: {p})"),
            });
        }
        vars.push(Var {
            name: full_name,
            // The 1-based position in <ModelVariables>: FMI 2.0's index of the variable, and in
            // FMI 3.0 (where `time` comes last) the same number, so that a reader of 3.0
            // `dependencies` as 2.0 indices names the same variables.
            vr: vars.len() as u32 + 1,
            base: base.to_string(),
            causality: causality.to_string(),
            variability: variability.clone(),
            initial: initial.to_string(),
            unit: units[k]
                .clone()
                .or_else(|| (base == "Real").then(|| "1".to_string())),
            start: starts[k].clone(),
            paper: if section.causality == "parameter" {
                paper
            } else {
                None
            },
            min: mins[k].clone(),
            max: maxs[k].clone(),
            description: text,
            get: fill(&get_template, &idx, k, label, ""),
            set: set_template.as_ref().map(|t| fill(t, &idx, k, label, "")),
            depends_on: match &depends_on {
                None => None,
                Some(d) => Some(
                    fill(
                        element_list(d, n.max(1), k).map_err(at)?,
                        &idx,
                        k,
                        label,
                        "",
                    )
                    .split_whitespace()
                    .map(String::from)
                    .collect(),
                ),
            },
            state,
            derivative_of: of.as_ref().map(|o| fill(o, &idx, k, label, "")),
            event_indicator: indicator,
            deviation,
            unit_note: a.get("unitNote").cloned(),
            field_path: set_template
                .as_ref()
                .filter(|_| section.causality == "parameter")
                .map(|t| {
                    let place = fill(t, &idx, k, label, "");
                    place
                        .strip_prefix(section.root)
                        .and_then(|p| p.strip_prefix('.'))
                        .unwrap_or(&place)
                        .to_string()
                }),
        });
        made.push(vars.len() - 1);
    }
    Ok((dims, made))
}

/// One field of a parameter struct under construction: its declarations by leading index
/// (`field="theta_g[1]"`: 1; `field="c"`: none), each with its array dims and variables, or a
/// nested struct.
enum FieldEntry {
    Parts(Vec<(Option<usize>, Vec<usize>, Vec<usize>)>),
    Struct(StructDecl),
}

/// A struct of parameters being read: its field in the parent, its Rust type, its Rust place
/// and its fields so far.
struct Frame {
    field: String,
    rust_type: String,
    place: String,
    fields: Vec<(String, FieldEntry)>,
}

impl Frame {
    fn finish(self) -> Result<StructDecl, String> {
        let mut fields = Vec::new();
        for (name, entry) in self.fields {
            let value = match entry {
                FieldEntry::Struct(decl) => FieldValue::Struct(decl),
                FieldEntry::Parts(parts) => finish_field(&name, parts)?,
            };
            fields.push((name, value));
        }
        Ok(StructDecl {
            rust_type: self.rust_type,
            fields,
        })
    }
}

/// `theta_g[1]` → ("theta_g", Some(1)); `c` → ("c", None).
fn split_field(field: &str) -> Result<(String, Option<usize>), String> {
    match field.split_once('[') {
        None => Ok((field.to_string(), None)),
        Some((base, rest)) => {
            let i = rest
                .strip_suffix(']')
                .and_then(|i| i.parse().ok())
                .ok_or_else(|| format!("bad field '{field}'"))?;
            Ok((base.to_string(), Some(i)))
        }
    }
}

/// The nested array value of `vars` laid out by `dims`.
fn array_value(dims: &[usize], vars: &[usize]) -> FieldValue {
    if dims.is_empty() {
        return FieldValue::Scalar(vars[0]);
    }
    let inner: usize = dims[1..].iter().product();
    FieldValue::Array(
        (0..dims[0])
            .map(|i| array_value(&dims[1..], &vars[i * inner..(i + 1) * inner]))
            .collect(),
    )
}

fn finish_field(
    name: &str,
    mut p: Vec<(Option<usize>, Vec<usize>, Vec<usize>)>,
) -> Result<FieldValue, String> {
    if p.len() == 1 && p[0].0.is_none() {
        let (_, dims, vars) = p.remove(0);
        return Ok(array_value(&dims, &vars));
    }
    p.sort_by_key(|x| x.0);
    let mut items = Vec::new();
    for (k, (index, dims, vars)) in p.into_iter().enumerate() {
        if index != Some(k) {
            return Err(format!(
                "field '{name}': its parts must be declared for the indices 0, 1, 2 … (found {index:?} at {k})"
            ));
        }
        items.push(array_value(&dims, &vars));
    }
    Ok(FieldValue::Array(items))
}

/// Reads a declaration.
pub fn parse(xml: &str) -> Result<Model, String> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut model: Option<Model> = None;
    let mut vars: Vec<Var> = Vec::new();
    // The open section (causality, its defaults), and the structs of parameters being read.
    let mut section: Option<(String, Attrs)> = None;
    let mut structs: Vec<Frame> = Vec::new();
    let mut parameters: Option<StructDecl> = None;
    let (mut parameter_hook, mut input_hook) = (None, None);
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("malformed XML at byte {}: {e}", reader.buffer_position()))?;
        let e = match &event {
            Event::Start(e) | Event::Empty(e) => e.clone(),
            Event::End(e) => {
                match e.name().as_ref() {
                    b"Inputs" | b"Outputs" | b"Derivatives" | b"EventIndicators" => section = None,
                    b"Parameters" | b"Struct" => {
                        let frame = structs.pop().ok_or("unbalanced </Struct>")?;
                        let field = frame.field.clone();
                        let decl = frame.finish()?;
                        match structs.last_mut() {
                            None => {
                                parameters = Some(decl);
                                section = None;
                            }
                            Some(parent) => parent.fields.push((field, FieldEntry::Struct(decl))),
                        }
                    }
                    _ => {}
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        // An empty <Struct/> or <Parameters/> closes at once.
        let self_closing = matches!(event, Event::Empty(_));
        let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let a = attrs(&e)?;
        let need = |k: &str| a.get(k).cloned().ok_or(format!("<{tag}> needs {k}="));
        match tag.as_str() {
            "Model" => {
                model = Some(Model {
                    name: need("name")?,
                    description: need("description")?,
                    stop_time: need("stopTime")?.parse().map_err(|_| "bad stopTime")?,
                    step_size: need("stepSize")?.parse().map_err(|_| "bad stepSize")?,
                    categories: Vec::new(),
                    variables: Vec::new(),
                    parameters: None,
                    parameter_hook: None,
                    input_hook: None,
                });
            }
            "LogCategory" => model
                .as_mut()
                .ok_or("<LogCategory> outside <Model>")?
                .categories
                .push((need("name")?, need("description")?)),
            "Inputs" | "Outputs" | "Derivatives" | "EventIndicators" => {
                let causality = match tag.as_str() {
                    "Inputs" => "input",
                    "Outputs" => "output",
                    "Derivatives" => "derivative",
                    _ => "indicator",
                };
                if tag == "Inputs" {
                    input_hook = a.get("changed").cloned();
                }
                section = Some((causality.to_string(), a.clone()));
            }
            "Parameters" | "Struct" => {
                if self_closing {
                    return Err(format!("an empty <{tag}>"));
                }
                let (field, place) = if tag == "Parameters" {
                    parameter_hook = a.get("changed").cloned();
                    section = Some(("parameter".into(), a.clone()));
                    (String::new(), need("at")?)
                } else {
                    let parent = structs.last().ok_or("<Struct> outside <Parameters>")?;
                    let field = need("field")?;
                    let place = format!("{}.{field}", parent.place);
                    (field, place)
                };
                structs.push(Frame {
                    field,
                    rust_type: need("type")?,
                    place,
                    fields: Vec::new(),
                });
            }
            "Real" | "Integer" | "Boolean" => {
                let (causality, defaults) = section
                    .as_ref()
                    .ok_or(format!("<{tag}> outside <Inputs>, <Outputs>, <Parameters>"))?;
                let place = structs.last().map(|s| s.place.clone()).unwrap_or_default();
                let root = structs.first().map(|s| s.place.clone()).unwrap_or_default();
                let sec = Section {
                    causality,
                    defaults,
                    place: &place,
                    root: &root,
                };
                let (dims, made) = expand(&tag, &a, &sec, &mut vars)?;
                if let Some(s) = structs.last_mut() {
                    let (base, index) = split_field(&field_of(&a))?;
                    match s.fields.iter_mut().find(|(n, _)| *n == base) {
                        Some((_, FieldEntry::Parts(parts))) => parts.push((index, dims, made)),
                        Some((_, FieldEntry::Struct(_))) => {
                            return Err(format!("field '{base}' is a struct and a variable"))
                        }
                        None => s
                            .fields
                            .push((base, FieldEntry::Parts(vec![(index, dims, made)]))),
                    }
                }
            }
            other => return Err(format!("unknown element <{other}>")),
        }
    }
    let mut model = model.ok_or("no <Model>")?;
    model.variables = vars;
    model.parameters = parameters;
    model.parameter_hook = parameter_hook;
    model.input_hook = input_hook;
    Ok(model)
}
