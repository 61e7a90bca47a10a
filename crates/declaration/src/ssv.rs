//! SSP 1.0 parameter sets (`.ssv`, SystemStructureParameterValues) of one FMU: each name is
//! one of its variables, so that the set binds to the FMU's component in an SSP (or applies to
//! the FMU alone in any tool).

use crate::fmi2::{escape, number};
use crate::parse::{Model, Preset, Var};
use quick_xml::events::Event;
use quick_xml::Reader;
use std::fmt::Write as _;

/// One parameter value: the variable's name, its type ("Real", "Integer", "Boolean") and its
/// value as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    pub name: String,
    pub base: String,
    pub value: String,
}

/// The parameters of `model` whose value in `preset` differs from the start value.
pub fn preset_values(model: &Model, preset: Preset) -> Vec<Value> {
    let value_of = |v: &Var| match preset {
        Preset::Start => v.start.clone(),
        Preset::Paper => v.paper.clone().or_else(|| v.start.clone()),
    };
    model
        .variables
        .iter()
        .filter(|v| v.causality == "parameter")
        .filter_map(|v| {
            let value = value_of(v)?;
            let start = v.start.as_deref().map(|s| number(v, s));
            (Some(number(v, &value)) != start).then(|| Value {
                name: v.name.clone(),
                base: v.base.clone(),
                value,
            })
        })
        .collect()
}

/// The text of a parameter set.
pub fn write(name: &str, description: &str, values: &[Value]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<ssv:ParameterSet version="1.0" name="{}" description="{}" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">"#,
        escape(name),
        escape(description)
    );
    let _ = writeln!(s, "  <ssv:Parameters>");
    for v in values {
        let _ = writeln!(
            s,
            r#"    <ssv:Parameter name="{}"><ssv:{} value="{}"/></ssv:Parameter>"#,
            escape(&v.name),
            v.base,
            escape(&v.value)
        );
    }
    let _ = writeln!(s, "  </ssv:Parameters>");
    let _ = writeln!(s, "</ssv:ParameterSet>");
    s
}

/// The values of a parameter set, in order.
pub fn read(xml: &str) -> Result<Vec<Value>, String> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut values = Vec::new();
    let mut current: Option<String> = None;
    let mut seen_set = false;
    loop {
        match reader
            .read_event()
            .map_err(|e| format!("malformed XML: {e}"))?
        {
            Event::Start(e) | Event::Empty(e) => {
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                let attr = |key: &str| -> Option<String> {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key.as_bytes())
                        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
                };
                match tag.as_str() {
                    "ssv:ParameterSet" => seen_set = true,
                    "ssv:Parameter" => current = attr("name"),
                    "ssv:Real" | "ssv:Integer" | "ssv:Boolean" => {
                        let name = current
                            .take()
                            .ok_or(format!("<{tag}> outside a parameter"))?;
                        let value = attr("value").ok_or(format!("{name}: no value"))?;
                        values.push(Value {
                            name,
                            base: tag["ssv:".len()..].to_string(),
                            value,
                        });
                    }
                    "ssv:Parameters" => {}
                    other if other.starts_with("ssv:") => {
                        return Err(format!("<{other}> is not supported"))
                    }
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !seen_set {
        return Err("not an ssv:ParameterSet".into());
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_reads_back_what_was_written() {
        let values = vec![
            Value {
                name: "disturbance.atan_gain".into(),
                base: "Real".into(),
                value: "0.01".into(),
            },
            Value {
                name: "backstepping.vsc_enabled".into(),
                base: "Boolean".into(),
                value: "true".into(),
            },
        ];
        let text = write("headline", "a \"set\" & more", &values);
        assert_eq!(read(&text), Ok(values));
        assert!(read("<x/>").is_err());
    }
}
