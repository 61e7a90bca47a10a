//! Writes `PlantParams::paper()` from the start values of the declaration
//! modelDescription/FlexibleJointPlant.xml, the one place the plant's numbers are written.

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/FlexibleJointPlant.xml"
    );
    println!("cargo:rerun-if-changed={path}");
    let source = std::fs::read_to_string(path).expect(path);
    let model = fmu_declaration::parse(&source).unwrap_or_else(|e| panic!("{path}: {e}"));
    let out = std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("paper.rs");
    let preset = fmu_declaration::rust::preset(&model, fmu_declaration::Preset::Start);
    std::fs::write(out, preset).unwrap();
}
