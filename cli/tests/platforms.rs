//! `export-fmu --add-binaries PLATFORM=FILE`: a library is checked with the `object` crate
//! before it goes into the FMU: one of another format or architecture than the platform's,
//! or one lacking FMI functions, is refused with exit 2 and the reason; a good one is packed
//! under binaries/PLATFORM/.

mod common;

use common::{cli, cli_ok, err};

use std::io::Read;
use std::process::Command;

#[test]
fn foreign_libraries_are_checked_before_packing() {
    let d = common::dir("platforms");
    let own = d.join("OrcaRallyCar.so");
    std::fs::write(&own, orca_optimiser::orca::embedded::SHARED_LIBRARY).unwrap();
    let out = d.join("multi.fmu");
    // Under another platform's name: refused for its format or architecture.
    for (platform, needle) in [
        (
            "win64",
            "it is an ELF x86_64 library; win64 needs PE x86_64",
        ),
        ("darwin64", "darwin64 needs Mach-O x86_64"),
        ("aarch64-linux", "aarch64-linux needs ELF aarch64"),
    ] {
        let o = cli(
            "export-fmu --out {} --add-binaries {}",
            &[&out, &format!("{platform}={}", own.display())],
        );
        assert_eq!(o.status.code(), Some(2), "{platform}: {}", err(&o));
        assert!(err(&o).contains(needle), "{platform}: {}", err(&o));
        assert!(
            !out.exists(),
            "nothing is written when a library is refused"
        );
    }
    // A library lacking FMI functions.
    let c = d.join("partial.c");
    std::fs::write(
        &c,
        "const char *fmi2GetVersion(void) { return \"2.0\"; }\nconst char *fmi2GetTypesPlatform(void) { return \"default\"; }\n",
    )
    .unwrap();
    let so = d.join("partial.so");
    assert!(Command::new("cc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(&so)
        .arg(&c)
        .status()
        .unwrap()
        .success());
    let o = cli(
        "export-fmu --out {} --add-binaries {}",
        &[&out, &format!("linux64={}", so.display())],
    );
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    let e = err(&o);
    assert!(
        e.contains("it lacks 32 of the FMI 2.0 Co-Simulation functions")
            && e.contains("fmi2DoStep"),
        "{e}"
    );
    // A good library for linux64 replaces the built-in one.
    cli_ok(
        "export-fmu --out {} --add-binaries {}",
        &[&out, &format!("linux64={}", own.display())],
    );
    let mut z = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let mut bytes = Vec::new();
    z.by_name("binaries/linux64/OrcaRallyCar.so")
        .unwrap()
        .read_to_end(&mut bytes)
        .unwrap();
    assert_eq!(bytes, orca_optimiser::orca::embedded::SHARED_LIBRARY);
    cli_ok("info --fmu {}", &[&out]);
}
