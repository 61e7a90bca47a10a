//! The archives: one `.fmu` per model (model description, binary, documentation) and the SSP
//! package of the closed loop.

use crate::docs::documentation;
use crate::platforms::Platform;
use crate::{workspace_root, FMUS};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes a zip archive of `entries` (name, bytes, Unix mode), deflated, next to `path` and
/// renames it into place: a simulation that is reading the previous `.fmu` while the tool runs
/// never sees a half-written one, and a failed write leaves no partial file.
pub fn write_zip(path: &Path, entries: Vec<(String, Vec<u8>, u32)>) -> Result<(), String> {
    let partial = path.with_extension("partial");
    let written = write_zip_to(&partial, path, entries).and_then(|()| {
        std::fs::rename(&partial, path)
            .map_err(|e| format!("cannot move {} into place: {e}", path.display()))
    });
    if written.is_err() {
        let _ = std::fs::remove_file(&partial);
    }
    written
}

/// The archive itself, written to `partial` (`path` names it in error messages).
fn write_zip_to(
    partial: &Path,
    path: &Path,
    entries: Vec<(String, Vec<u8>, u32)>,
) -> Result<(), String> {
    let file = std::fs::File::create(partial)
        .map_err(|e| format!("cannot write {}: {e}", partial.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes, mode) in entries {
        zip.start_file(name.as_str(), options.unix_permissions(mode))
            .map_err(|e| format!("{}: {e}", path.display()))?;
        zip.write_all(&bytes)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

/// Packs every FMU of [`FMUS`] with a binary for each of `platforms` (a platform and the
/// folder of its libraries) that its FMI version names.
pub fn pack(out: &Path, platforms: &[(&Platform, PathBuf)]) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for fmu in &FMUS {
        let model = fmu.description;
        let dir = match (fmu.bench_only, fmu.version) {
            (true, _) => out.join("bench"),
            (false, 3) => out.join("fmi3"),
            (false, _) => out.to_path_buf(),
        };
        let xml = match fmu.version {
            3 => model.xml3,
            _ => model.xml,
        };
        std::fs::create_dir_all(&dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let path = dir.join(format!("{}.fmu", model.model_identifier));
        let mut entries: Vec<(String, Vec<u8>, u32)> = vec![(
            "modelDescription.xml".into(),
            xml.as_bytes().to_vec(),
            0o644,
        )];
        for (platform, libraries) in platforms {
            let Some(folder) = platform.folder(fmu.version) else {
                continue;
            };
            let library = libraries.join(platform.cargo_library(fmu.library));
            let binary = std::fs::read(&library).map_err(|e| {
                format!(
                    "cannot read the library {} (build it first: drop --skip-build): {e}",
                    library.display()
                )
            })?;
            entries.push((
                format!(
                    "binaries/{folder}/{}",
                    platform.fmu_library(model.model_identifier)
                ),
                binary,
                0o755,
            ));
        }
        if !fmu.bench_only {
            let figure = workspace_root().join("docs/figures/fig3_headline.png");
            let png = std::fs::read(&figure).map_err(|e| format!("{}: {e}", figure.display()))?;
            entries.push((
                "documentation/index.html".into(),
                documentation(model, fmu.version, platforms)?.into_bytes(),
                0o644,
            ));
            entries.push(("documentation/fig3_headline.png".into(), png, 0o644));
        }
        write_zip(&path, entries)?;
        written.push(path);
    }
    Ok(written)
}

/// The variants of the SSP: an SSD file, the variant's name (the `name` of its
/// `<ssd:SystemStructureDescription>`: each its own, as importers that read every SSD of the
/// archive as a variant require) and the parameter sets (`parameters/<component>/`) it binds to
/// the plant and to the controller. The first is the default.
pub(crate) const VARIANTS: [(&str, &str, &[&str], &[&str]); 5] = [
    ("SystemStructure.ssd", "headline", &["headline"], &[]),
    (
        "printed-disturbance.ssd",
        "printed-disturbance",
        &["printed-disturbance"],
        &[],
    ),
    (
        "paper-literal.ssd",
        "paper-literal",
        &["headline"],
        &["paper-literal"],
    ),
    (
        "paper-literal-g-identity.ssd",
        "paper-literal-g-identity",
        &["headline"],
        &["paper-literal", "g-identity"],
    ),
    (
        "pd-baseline.ssd",
        "pd-baseline",
        &["headline"],
        &["pd-baseline"],
    ),
];

/// The one parameter set a component of a variant binds: the variant's only set, or, where the
/// variant names several (later ones win), their merge, written into the archive as
/// `resources/<component>/<variant>.ssv` (importers differ in how they apply several bindings:
/// libcosim 0.0.6 applies only one).
fn bound_set(variant: &str, sets: &[&str]) -> Option<String> {
    match sets {
        [] => None,
        [one] => Some(one.to_string()),
        _ => Some(variant.to_string()),
    }
}

/// The merged parameter sets of a variant that names several for one component: (path in the
/// archive, bytes).
fn merged_set(component: &str, variant: &str, sets: &[&str]) -> Result<(String, Vec<u8>), String> {
    let mut values: Vec<fmu_declaration::ssv::Value> = Vec::new();
    for set in sets {
        let path = workspace_root()
            .join("parameters")
            .join(component)
            .join(format!("{set}.ssv"));
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        for v in
            fmu_declaration::ssv::read(&text).map_err(|e| format!("{}: {e}", path.display()))?
        {
            values.retain(|w| w.name != v.name);
            values.push(v);
        }
    }
    let description = format!(
        "The parameter sets {} of parameters/{component}/ merged, later ones winning (written by fmu-pack)",
        sets.join(", ")
    );
    let text = fmu_declaration::ssv::write(variant, &description, &values);
    Ok((
        format!("resources/{component}/{variant}.ssv"),
        text.into_bytes(),
    ))
}

/// The parameter binding of a component (none without a set).
fn bindings(set: Option<String>, component: &str) -> String {
    match set {
        None => String::new(),
        Some(set) => format!(
            "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding source=\"resources/{component}/{set}.ssv\"/>\n        </ssd:ParameterBindings>\n"
        ),
    }
}

/// The SSP 1.0 system: plant and controller connected (theta -> y, u -> u), the parameter sets
/// of one variant bound, the default experiment.
fn system_structure(name: &str, plant_sets: &[&str], controller_sets: &[&str]) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="{name}"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon">
  <ssd:System name="FlexibleJointLoop" description="The flexible-joint manipulator of Chatlatanagulchai and Meckl in closed loop with its output-feedback HODNN controller (the Fig. 3 scenario)">
    <ssd:Elements>
      <ssd:Component name="plant" type="application/x-fmu-sharedlibrary" source="resources/FlexibleJointPlant.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u1" kind="input"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="u2" kind="input"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="theta1" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="theta2" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
        </ssd:Connectors>
{plant}      </ssd:Component>
      <ssd:Component name="controller" type="application/x-fmu-sharedlibrary" source="resources/FlexibleJointController.fmu">
        <ssd:Connectors>
          <ssd:Connector name="y1" kind="input"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="y2" kind="input"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="u1" kind="output"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="u2" kind="output"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="theta_d1" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="theta_d2" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
        </ssd:Connectors>
{controller}      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="plant" startConnector="theta1" endElement="controller" endConnector="y1"/>
      <ssd:Connection startElement="plant" startConnector="theta2" endElement="controller" endConnector="y2"/>
      <ssd:Connection startElement="controller" startConnector="u1" endElement="plant" endConnector="u1"/>
      <ssd:Connection startElement="controller" startConnector="u2" endElement="plant" endConnector="u2"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="rad"><ssc:BaseUnit rad="1"/></ssc:Unit>
    <ssc:Unit name="N.m"><ssc:BaseUnit kg="1" m="2" s="-2"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="40"/>
</ssd:SystemStructureDescription>
"#,
        plant = bindings(bound_set(name, plant_sets), "plant"),
        controller = bindings(bound_set(name, controller_sets), "controller"),
    )
}

/// `DIR/FlexibleJointLoop.ssp`: the closed loop as one SSP 1.0 package, with every parameter
/// set of parameters/ in `resources/` and one SSD per variant.
pub fn pack_ssp(out: &Path) -> Result<PathBuf, String> {
    let path = out.join("FlexibleJointLoop.ssp");
    let mut entries: Vec<(String, Vec<u8>, u32)> = VARIANTS
        .iter()
        .map(|(ssd, name, plant, controller)| {
            let text = system_structure(name, plant, controller);
            (ssd.to_string(), text.into_bytes(), 0o644)
        })
        .collect();
    for (_, name, plant, controller) in VARIANTS {
        for (component, sets) in [("plant", plant), ("controller", controller)] {
            if sets.len() > 1 {
                let (path, bytes) = merged_set(component, name, sets)?;
                entries.push((path, bytes, 0o644));
            }
        }
    }
    for component in ["plant", "controller"] {
        let dir = workspace_root().join("parameters").join(component);
        let mut sets: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "ssv"))
            .collect();
        sets.sort();
        for set in sets {
            let bytes = std::fs::read(&set).map_err(|e| format!("{}: {e}", set.display()))?;
            let name = set.file_name().unwrap_or_default().to_string_lossy();
            entries.push((format!("resources/{component}/{name}"), bytes, 0o644));
        }
    }
    for model in ["FlexibleJointPlant", "FlexibleJointController"] {
        let fmu = out.join(format!("{model}.fmu"));
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        entries.push((format!("resources/{model}.fmu"), bytes, 0o644));
    }
    write_zip(&path, entries)?;
    Ok(path)
}
