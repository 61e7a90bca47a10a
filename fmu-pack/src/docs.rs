//! What fmu-pack writes for readers: each FMU's `documentation/index.html`, and the generated
//! parts of the sources (the README's variable tables, docs/units.md, the paper-literal
//! parameter set), which `--write-sources` rewrites and a test keeps current.

use crate::platforms::Platform;
use crate::workspace_root;
use flexible_joint_fmu::description::{BaseType, ModelDescription};
use std::path::PathBuf;

/// Text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The first Markdown table after the heading `heading` of `markdown`, as an HTML table
/// (`code` spans kept, bold dropped).
fn markdown_table(markdown: &str, heading: &str) -> Option<String> {
    let start = markdown.find(heading)?;
    let rows: Vec<&str> = markdown[start..]
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .collect();
    if rows.len() < 2 {
        return None;
    }
    let cells = |line: &str| -> Vec<String> {
        line.trim()
            .trim_matches('|')
            .split('|')
            .map(|c| {
                let mut html = String::new();
                for (i, part) in escape(c.trim()).replace("**", "").split('`').enumerate() {
                    if i % 2 == 1 {
                        html.push_str(&format!("<code>{part}</code>"));
                    } else {
                        html.push_str(part);
                    }
                }
                html
            })
            .collect()
    };
    let mut html = String::from("<table>\n<tr>");
    for c in cells(rows[0]) {
        html.push_str(&format!("<th>{c}</th>"));
    }
    html.push_str("</tr>\n");
    for row in &rows[2..] {
        html.push_str("<tr>");
        for c in cells(row) {
            html.push_str(&format!("<td>{c}</td>"));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</table>\n");
    Some(html)
}

/// `documentation/index.html` of one FMU: its equations, the deviations from the paper, the
/// variable table with units and start values, the citation, and its Fig. 3 run.
/// `platforms`: those whose binaries the FMU carries (the ones its FMI version names are listed).
pub fn documentation(
    model: &ModelDescription,
    version: u8,
    platforms: &[(&Platform, PathBuf)],
) -> Result<String, String> {
    let folders: Vec<&str> = platforms
        .iter()
        .filter_map(|(p, _)| p.folder(version))
        .collect();
    let folders = folders.join(", ");
    let interfaces = if model.model_exchange() {
        "Model Exchange and Co-Simulation"
    } else {
        "Co-Simulation"
    };
    let (standard, identity) = match version {
        3 => (
            format!("FMI 3.0 {interfaces} FMU ({folders})"),
            format!("Instantiation token {}", model.instantiation_token),
        ),
        _ => (
            format!("FMI 2.0 {interfaces} FMU ({folders})"),
            format!("GUID {}", model.guid),
        ),
    };
    let type_name = |b: BaseType| match (version, b) {
        (3, BaseType::Real) => "Float64",
        (3, BaseType::Integer) => "Int32",
        (_, b) => b.name(),
    };
    let root = workspace_root();
    let id = model.model_identifier;
    let read =
        |p: PathBuf| std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()));
    let fragment = read(root.join("fmu-pack/doc").join(format!("{id}.html")))?;
    let notes = read(root.join("docs/paper-notes.md"))?;
    let (title, headings): (&str, &[&str]) = if id == "FlexibleJointPlant" {
        (
            "Readings of the paper",
            &["## Plant (FlexibleJointPlant): readings of the paper"],
        )
    } else {
        (
            "Deviations from the paper, and what each one measured",
            &[
                "### Deviations of the default configuration",
                "Measured, each reverted alone:",
            ],
        )
    };
    let mut tables = String::new();
    for (i, h) in headings.iter().enumerate() {
        if i > 0 {
            tables.push_str(
                "<p>Measured, each deviation reverted alone (Fig. 3 scenario, 40 s). Each cell: RMS e1 / e2 (rad); max abs(e) after 2 s (rad); samples at the limit; mean abs(u_k − u_(k−1)) (N·m).</p>\n",
            );
        }
        tables.push_str(
            &markdown_table(&notes, h)
                .ok_or(format!("docs/paper-notes.md: no table after '{h}'"))?,
        );
    }
    let mut vars = String::from(
        "<table>\n<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n",
    );
    for v in model.variables {
        let start = match (v.start, v.base) {
            (None, _) => String::new(),
            (Some(s), BaseType::Boolean) => (s != 0.0).to_string(),
            (Some(s), _) => s.to_string(),
        };
        vars.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.causality,
            type_name(v.base),
            escape(v.unit),
            start,
            escape(v.description)
        ));
    }
    vars.push_str("</table>\n");
    Ok(format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:1em auto}} table{{border-collapse:collapse;font-size:90%}}
td,th{{border:1px solid #aaa;padding:2px 6px;vertical-align:top}} pre{{background:#f4f4f4;padding:0.5em}}</style></head>
<body>
<h1>{id}</h1>
<p>{standard} of W. Chatlatanagulchai and P. H. Meckl, <i>Backstepping
High-Order Differential Neural Network Control of Flexible-Joint Manipulator</i> (Purdue
University). {identity}.</p>
{fragment}
<h2>{title}</h2>
{tables}
<h2>Variables</h2>
<p>Parameters are fixed: set them before <code>fmi{version}ExitInitializationMode</code>.</p>
{vars}
<h2>The Fig. 3 scenario in closed loop</h2>
<p>Plant FMU and controller FMU co-simulated with fmpy at 1 ms for 40 s (deadzone, backlash,
white noise, payload ×3 windows, the arctan term of d_a1, d_a4 read as ×0.01).</p>
<img src="fig3_headline.png" alt="the twelve panels of Fig. 3" style="max-width:100%">
</body></html>
"#
    ))
}

/// A model's declaration, read from modelDescription/.
fn declaration(model: &str) -> Result<fmu_declaration::Model, String> {
    let path = workspace_root().join(format!("modelDescription/{model}.xml"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    fmu_declaration::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The variable table of `model` in the README's form.
fn variable_table(model: &fmu_declaration::Model) -> String {
    let mut t = String::from(
        "| name | causality | type | unit | start | description |\n|---|---|---|---|---|---|\n",
    );
    for v in &model.variables {
        t.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            v.name,
            v.causality,
            v.base,
            v.unit.as_deref().unwrap_or(""),
            v.start.as_deref().unwrap_or(""),
            v.description
        ));
    }
    t
}

/// README.md with the variable table under `## <model> variables` of each model rewritten.
fn readme(text: &str, models: &[fmu_declaration::Model]) -> Result<String, String> {
    let mut text = text.to_string();
    for m in models {
        let heading = format!("## {} variables", m.name);
        let (head, rest) = text
            .split_once(&heading)
            .ok_or(format!("README.md: no section '{heading}'"))?;
        let (body, tail) = match rest.find("\n## ") {
            Some(i) => rest.split_at(i),
            None => (rest, ""),
        };
        let intro = body.split("| name |").next().unwrap_or(body);
        text = format!("{head}{heading}{intro}{}{tail}", variable_table(m));
    }
    Ok(text)
}

/// docs/units.md: every unit that does not follow plainly, with its derivation.
fn units(models: &[fmu_declaration::Model]) -> String {
    let mut t = String::from(
        "# Units\n\n\
         Every unit of the FMUs' variables follows from the equation the variable appears in. The\n\
         units that do not follow plainly, and where the paper's equations give none that is\n\
         consistent, with the derivation (written by `cargo run -p fmu-pack -- --write-sources`\n\
         from the `unitNote` of each declaration in modelDescription/; the test\n\
         `generated_sources_are_current` keeps it current). Angles are in rad; in a torque the\n\
         radian counts as dimensionless (N.m, and J in kg.m2). A unit named `1` is dimensionless,\n\
         or, where the derivation says so, a number the paper uses in equations of different\n\
         units.\n\n\
         | FMU | variable | unit | derivation |\n|---|---|---|---|\n",
    );
    for m in models {
        // One row per declaration: the elements of an array share its note.
        let mut rows: Vec<(Vec<&str>, Vec<&str>, &str)> = Vec::new();
        for v in &m.variables {
            let (Some(note), Some(unit)) = (&v.unit_note, &v.unit) else {
                continue;
            };
            match rows.last_mut() {
                Some((names, units, n)) if *n == note.as_str() => {
                    names.push(&v.name);
                    if !units.contains(&unit.as_str()) {
                        units.push(unit);
                    }
                }
                _ => rows.push((vec![&v.name], vec![unit], note)),
            }
        }
        for (names, units, note) in rows {
            let name = match names.as_slice() {
                [one] => format!("`{one}`"),
                [first, .., last] => format!("`{first}` … `{last}`"),
                [] => unreachable!(),
            };
            t.push_str(&format!(
                "| {} | {name} | {} | {note} |\n",
                m.name,
                units.join(", ")
            ));
        }
    }
    t
}

/// parameters/controller/paper-literal.ssv: every controller parameter whose Section IV value is not its
/// start value.
fn paper_literal(controller: &fmu_declaration::Model) -> String {
    use fmu_declaration::{ssv, Preset};
    ssv::write(
        "paper-literal",
        "The controller exactly as Section IV prints it: every deviation of docs/paper-notes.md reverted (written by fmu-pack --write-sources from modelDescription/FlexibleJointController.xml)",
        &ssv::preset_values(controller, Preset::Paper),
    )
}

/// The generated sources: (path below the repository, content).
pub fn sources() -> Result<Vec<(PathBuf, String)>, String> {
    let root = workspace_root();
    let models = [
        declaration("FlexibleJointPlant")?,
        declaration("FlexibleJointController")?,
    ];
    let readme_path = root.join("README.md");
    let current = std::fs::read_to_string(&readme_path).map_err(|e| format!("README.md: {e}"))?;
    Ok(vec![
        (readme_path, readme(&current, &models)?),
        (root.join("docs/units.md"), units(&models)),
        (
            root.join("parameters/controller/paper-literal.ssv"),
            paper_literal(&models[1]),
        ),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The backticked names in the parameter column of docs/paper-notes.md's tables: (row
    /// label, names).
    fn paper_notes_parameter_cells(notes: &str) -> Vec<(String, Vec<String>)> {
        let mut rows = Vec::new();
        for line in notes.lines() {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let Some(label) = cells.get(1).filter(|l| {
                let mut chars = l.chars();
                matches!(chars.next(), Some('P' | 'C' | 'D'))
                    && l.len() >= 2
                    && chars.all(|c| c.is_ascii_digit())
            }) else {
                continue;
            };
            // Readings (P, C): | # | paper | reading | parameter | why |;
            // deviations (D): | # | parameter(s): default (paper) | eq. | why |.
            let column = if label.starts_with('D') { 2 } else { 4 };
            let names = cells[column]
                .split('`')
                .skip(1)
                .step_by(2)
                .map(str::to_string)
                .collect();
            rows.push((label.to_string(), names));
        }
        rows
    }

    /// `name` is the variable itself or the array it is an element of.
    fn names_variable(name: &str, variable: &str) -> bool {
        variable == name
            || variable
                .strip_prefix(name)
                .is_some_and(|rest| rest.starts_with('['))
    }

    #[test]
    fn paper_notes_name_declared_variables_and_every_deviation_its_variables() {
        let notes = std::fs::read_to_string(workspace_root().join("docs/paper-notes.md")).unwrap();
        let plant = declaration("FlexibleJointPlant").unwrap();
        let controller = declaration("FlexibleJointController").unwrap();
        let rows = paper_notes_parameter_cells(&notes);
        assert!(rows.iter().filter(|(l, _)| l.starts_with('D')).count() >= 10);
        for (label, names) in &rows {
            let model = if label.starts_with('P') {
                &plant
            } else {
                &controller
            };
            for name in names {
                assert!(
                    model
                        .variables
                        .iter()
                        .any(|v| names_variable(name, &v.name)),
                    "docs/paper-notes.md row {label} names `{name}`, which {} does not declare",
                    model.name
                );
            }
        }
        for model in [&plant, &controller] {
            for v in &model.variables {
                let differs = match (v.paper.as_deref(), v.start.as_deref()) {
                    (Some(p), Some(s)) => match (p.parse::<f64>(), s.parse::<f64>()) {
                        (Ok(p), Ok(s)) => p != s,
                        _ => p != s,
                    },
                    (Some(_), None) => true,
                    _ => false,
                };
                if differs {
                    assert!(
                        v.deviation.is_some(),
                        "{} `{}`: start {:?} is not the paper's {:?} and names no deviation",
                        model.name,
                        v.name,
                        v.start,
                        v.paper
                    );
                }
                let Some(d) = &v.deviation else { continue };
                let row = rows.iter().find(|(l, _)| l == d);
                assert!(
                    row.is_some_and(|(_, names)| names.iter().any(|n| names_variable(n, &v.name))),
                    "`{}` is part of deviation {d}, whose row in docs/paper-notes.md does not name it",
                    v.name
                );
            }
        }
    }

    #[test]
    fn generated_sources_are_current() {
        for (path, expected) in sources().unwrap() {
            let current = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                current == expected,
                "{} is not what the declarations give: run `cargo run -p fmu-pack -- --write-sources`",
                path.display()
            );
        }
    }
}
