//! Builds what orca-opt carries: the workspace's own FMU — its shared libraries for FMI 2.0
//! and FMI 3.0 (release builds of the root crate and of fmi3-fmu, made by a nested cargo
//! in a separate target folder), its modelDescription.xml and its documentation — so that
//! `orca-opt export-fmu` and the default study need nothing else on a fresh clone.
//!
//! The generated files are taken from the folder cargo names for the root crate's build
//! script (its `build-script-executed` message), not looked for among earlier builds.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The `out_dir` of package `package`'s build script, from cargo's JSON messages: the
/// folder `build/<package>-<hash>/out` (the package id's spelling varies with the folder the
/// workspace is in; the folder's name does not).
fn build_script_out_dir(messages: &str, package: &str) -> Option<PathBuf> {
    messages.lines().find_map(|line| {
        let m: serde_json::Value = serde_json::from_str(line).ok()?;
        if m["reason"] != "build-script-executed" {
            return None;
        }
        let dir = PathBuf::from(m["out_dir"].as_str()?);
        let unit = dir.parent()?.file_name()?.to_str()?;
        let hash = unit.strip_prefix(package)?.strip_prefix('-')?;
        hash.chars().all(|c| c.is_ascii_hexdigit()).then_some(dir)
    })
}

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let root = manifest.parent().unwrap().to_path_buf();
    for p in [
        "src",
        "build.rs",
        "build",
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
    let mut generated: Option<PathBuf> = None;
    for package in ["orca-rally-car", "orca-rally-car-fmi3"] {
        let mut cmd = Command::new(&cargo);
        cmd.current_dir(&root)
            .args(["build", "--release", "-p", package, "--lib", "--target-dir"])
            .arg(&fmu_target)
            .args(["--message-format", "json-render-diagnostics"])
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .env_remove("RUSTC_WORKSPACE_WRAPPER")
            .env_remove("RUSTC_WRAPPER")
            .env_remove("CARGO_TARGET_DIR")
            .env_remove("CARGO_BUILD_TARGET_DIR")
            .env_remove("CARGO_ENCODED_RUSTFLAGS")
            .env_remove("RUSTFLAGS");
        let run = cmd
            .output()
            .expect("run the nested cargo build of the FMU crate");
        assert!(
            run.status.success(),
            "building the FMU crate ({package}) failed"
        );
        if package == "orca-rally-car" {
            generated =
                build_script_out_dir(&String::from_utf8_lossy(&run.stdout), "orca-rally-car");
        }
    }
    let generated = generated.expect("cargo named the FMU crate's build-script folder");
    let copy = |from: &Path, to: &str| {
        assert!(from.exists(), "{} was not produced", from.display());
        std::fs::copy(from, out.join(to)).unwrap();
    };
    let release = fmu_target.join("release");
    copy(
        &release.join("liborca_rally_car_fmi3.so"),
        "OrcaRallyCar-fmi3.so",
    );
    copy(&release.join("liborca_rally_car.so"), "OrcaRallyCar.so");
    for file in [
        "modelDescription.xml",
        "modelDescription3.xml",
        "index.html",
    ] {
        copy(&generated.join(file), file);
    }
}
