//! Compiles the C shim for FMI 2.0's variadic logger (linked into the crate) and the test
//! FMU's shared library `testdata/oscillator.c` (used by `fmi_import::testing`, the doc
//! examples and the tests of this crate and of orca-opt).

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    println!("cargo:rerun-if-changed=testdata/oscillator.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .warnings(true)
        .compile("fmi_import_logger");

    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    let so = out.join("oscillator.so");
    let compiler = cc::Build::new().get_compiler();
    let status = compiler
        .to_command()
        .args(["-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o"])
        .arg(&so)
        .arg("testdata/oscillator.c")
        .arg("-lm")
        .status();
    match status {
        Ok(s) if s.success() => {}
        other => {
            println!("cargo:warning=the test FMU testdata/oscillator.c did not compile ({other:?}); fmi_import::testing will report it");
        }
    }
    println!("cargo:rustc-env=FMI_IMPORT_TEST_FMU_SO={}", so.display());
}
