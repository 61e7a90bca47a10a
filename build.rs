//! Build script: `modelDescription/*.xml` holds the one declaration of every FMU variable
//! (crates/declaration reads it). For every model this
//! 1. checks the declaration against the rules of FMI 2.0 that it could break;
//! 2. writes the FMI 2.0 and the FMI 3.0 `modelDescription.xml`, derives the GUID and the
//!    instantiation token as SHA-256 fingerprints of them, and stores the final XMLs (GUID and
//!    token filled in) in `OUT_DIR`;
//! 3. writes the module `md::<model>` with the GUID, the token, the XMLs, one value-reference
//!    constant per variable, the variable table of the generic FMI layer, the Rust field of
//!    every parameter, and the macro `<model>_binding!()` with the get/set methods of the FMU
//!    crate.
//!
//! A variable added to or removed from a declaration therefore changes all of them at once, and
//! the GUID or token compiled into a library is always the one in its packed
//! `modelDescription.xml`.

use sha2::{Digest, Sha256};
use std::path::Path;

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

/// FNV-1a of the GUID: the tag of this model's instance and FMU-state handles.
fn handle_tag(guid: &str) -> u64 {
    guid.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn main() {
    let out_dir = std::env::var("OUT_DIR").unwrap();
    let version = std::env::var("CARGO_PKG_VERSION").unwrap();
    println!("cargo:rerun-if-changed=modelDescription");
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
        let source = std::fs::read_to_string(path).unwrap();
        let fail = |e: String| -> ! { panic!("{}: {e}", path.display()) };
        let model = fmu_declaration::parse(&source).unwrap_or_else(|e| fail(e));
        let stem = path.file_stem().unwrap().to_string_lossy();
        if model.name != stem {
            fail(format!(
                "the model's name '{}' must be the file's",
                model.name
            ));
        }
        fmu_declaration::fmi2::check(&model).unwrap_or_else(|e| fail(e));
        let template = fmu_declaration::fmi2::model_description(&model, "@GUID@", &version);
        let guid = guid_of(&template);
        let xml = template.replacen("@GUID@", &guid, 1);
        let file = format!("{}.modelDescription.xml", model.name);
        std::fs::write(Path::new(&out_dir).join(&file), xml).unwrap();
        let template3 = fmu_declaration::fmi3::model_description(&model, "@TOKEN@", &version);
        let token = guid_of(&template3);
        let xml3 = template3.replacen("@TOKEN@", &token, 1);
        let file3 = format!("{}.modelDescription3.xml", model.name);
        std::fs::write(Path::new(&out_dir).join(&file3), xml3).unwrap();
        let ids = fmu_declaration::rust::Identities {
            guid: &guid,
            xml_file: &file,
            token: &token,
            xml3_file: &file3,
        };
        generated.push_str(&fmu_declaration::rust::description_module(
            &model,
            &ids,
            handle_tag(&guid),
        ));
        modules.push(fmu_declaration::rust::module_name(&model.name));
    }
    generated.push_str("/// Every model description of this project.\n");
    generated.push_str("pub static ALL: &[&crate::description::ModelDescription] = &[\n");
    for m in &modules {
        generated.push_str(&format!("    &{m}::DESCRIPTION,\n"));
    }
    generated.push_str("];\n");
    std::fs::write(Path::new(&out_dir).join("model_descriptions.rs"), generated).unwrap();
}
