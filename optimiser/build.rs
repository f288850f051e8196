//! Builds what orca-opt carries: the workspace's own FMU — its shared libraries for FMI 2.0
//! and FMI 3.0 (release builds of the root crate and of fmi3-fmu, made by a nested cargo
//! in a separate target folder), its modelDescription.xml and its documentation — so that
//! `orca-opt export-fmu` and the default study need nothing else on a fresh clone.

use std::path::{Path, PathBuf};
use std::process::Command;

fn newest(dir: &Path, file: &str) -> Option<PathBuf> {
    let mut best: Option<(std::time::SystemTime, PathBuf)> = None;
    for e in std::fs::read_dir(dir).ok()?.flatten() {
        let p = e.path().join("out").join(file);
        if let Ok(m) = std::fs::metadata(&p).and_then(|m| m.modified()) {
            if best.as_ref().is_none_or(|(t, _)| m > *t) {
                best = Some((m, p));
            }
        }
    }
    best.map(|(_, p)| p)
}

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let root = manifest.parent().unwrap().to_path_buf();
    for p in [
        "src",
        "build.rs",
        "Cargo.toml",
        "modelDescription",
        "fmi3-fmu",
        "fmi-sys",
        "car-data",
    ] {
        println!("cargo:rerun-if-changed={}", root.join(p).display());
    }
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    // OUT_DIR is <target>/<profile>/build/<pkg>-<hash>/out; build the FMU beside the profiles.
    let target = out.ancestors().nth(4).unwrap().to_path_buf();
    let fmu_target = target.join("embedded-fmu");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    // Two invocations: built together, the FMI 3.0 library would get the FMI 2.0 exports
    // too (cargo unifies the model crate's features).
    for package in ["orca-rally-car", "orca-rally-car-fmi3"] {
        let mut cmd = Command::new(&cargo);
        cmd.current_dir(&root)
            .args(["build", "--release", "-p", package, "--lib", "--target-dir"])
            .arg(&fmu_target)
            .env_remove("RUSTC_WORKSPACE_WRAPPER")
            .env_remove("RUSTC_WRAPPER")
            .env_remove("CARGO_TARGET_DIR")
            .env_remove("CARGO_BUILD_TARGET_DIR")
            .env_remove("CARGO_ENCODED_RUSTFLAGS")
            .env_remove("RUSTFLAGS");
        let status = cmd
            .status()
            .expect("run the nested cargo build of the FMU crate");
        assert!(
            status.success(),
            "building the FMU crate ({package}) failed"
        );
    }
    let so3 = fmu_target.join("release").join("liborca_rally_car_fmi3.so");
    assert!(so3.exists(), "{} was not produced", so3.display());
    std::fs::copy(&so3, out.join("OrcaRallyCar-fmi3.so")).unwrap();
    let so = fmu_target.join("release").join("liborca_rally_car.so");
    assert!(so.exists(), "{} was not produced", so.display());
    std::fs::copy(&so, out.join("OrcaRallyCar.so")).unwrap();
    let build_dir = fmu_target.join("release").join("build");
    let xml = newest(&build_dir, "modelDescription.xml").expect("generated modelDescription.xml");
    let xml3 =
        newest(&build_dir, "modelDescription3.xml").expect("generated modelDescription3.xml");
    std::fs::copy(xml3, out.join("modelDescription3.xml")).unwrap();
    let html = newest(&build_dir, "index.html").expect("generated index.html");
    std::fs::copy(xml, out.join("modelDescription.xml")).unwrap();
    std::fs::copy(html, out.join("index.html")).unwrap();
}
