//! Compiles the one-line SPIRV-Tools shim and records the versions of the linked libraries
//! (read from Cargo.lock) so `prism --version` can report them.
fn main() {
    cc::Build::new()
        .cpp(true)
        .file("src/spvtools_shim.cpp")
        .flag_if_supported("-std=c++17")
        .compile("prism_spvtools_shim");
    println!("cargo:rerun-if-changed=src/spvtools_shim.cpp");
    println!("cargo:rerun-if-changed=Cargo.lock");
    let lock = std::fs::read_to_string("Cargo.lock").unwrap_or_default();
    for (krate, var) in [
        ("glslang-sys", "PRISM_GLSLANG_VERSION"),
        ("spirv-tools-sys", "PRISM_SPIRV_TOOLS_VERSION"),
        ("spirv-cross-sys", "PRISM_SPIRV_CROSS_VERSION"),
        ("naga", "PRISM_NAGA_VERSION"),
        ("pyo3", "PRISM_PYO3_VERSION"),
    ] {
        let needle = format!("name = \"{krate}\"\nversion = \"");
        let version = lock
            .find(&needle)
            .map(|i| {
                let rest = &lock[i + needle.len()..];
                rest[..rest.find('"').unwrap_or(0)].to_string()
            })
            .unwrap_or_else(|| "unknown".into());
        println!("cargo:rustc-env={var}={version}");
    }
}
