//! Writes the controller's two presets from the declaration
//! modelDescription/FlexibleJointController.xml, the one place its numbers are written:
//! `default_configuration.rs` from the start values, `paper_literal.rs` from the values of
//! Section IV.

use fmu_declaration::{rust, Preset};

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/FlexibleJointController.xml"
    );
    println!("cargo:rerun-if-changed={path}");
    let source = std::fs::read_to_string(path).expect(path);
    let model = fmu_declaration::parse(&source).unwrap_or_else(|e| panic!("{path}: {e}"));
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    for (file, preset) in [
        ("default_configuration.rs", Preset::Start),
        ("paper_literal.rs", Preset::Paper),
    ] {
        std::fs::write(out.join(file), rust::preset(&model, preset)).unwrap();
    }
}
