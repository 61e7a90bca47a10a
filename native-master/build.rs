fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .flag_if_supported("-Wextra")
        .compile("fmu_cosim_logger");
}
