//! Example FMUs for doc examples and tests, here and in crates that use this one: the
//! mass-spring-damper of `testdata/oscillator.c` (compiled by the build script) packed with
//! its FMI 2.0 or FMI 3.0 model description.

use crate::FmiVersion;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The FMI 2.0 model description of the oscillator.
pub const OSCILLATOR_FMI2_XML: &str = include_str!("../testdata/modelDescription2.xml");
/// The FMI 3.0 model description of the oscillator.
pub const OSCILLATOR_FMI3_XML: &str = include_str!("../testdata/modelDescription3.xml");

/// The compiled oscillator library.
pub fn oscillator_library() -> PathBuf {
    PathBuf::from(env!("FMI_IMPORT_TEST_FMU_SO"))
}

/// Writes an FMU with `xml` as its model description and `library` as this platform's
/// binary (named `oscillator.so`) to `out`.
pub fn write_fmu(out: &Path, version: FmiVersion, xml: &str, library: &Path) -> std::io::Result<()> {
    let so = std::fs::read(library)?;
    let file = std::fs::File::create(out)?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let platform = match version {
        FmiVersion::V2 => "linux64",
        FmiVersion::V3 => "x86_64-linux",
    };
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(xml.as_bytes())?;
    zip.start_file(format!("binaries/{platform}/oscillator.so"), opts)?;
    zip.write_all(&so)?;
    zip.finish()?;
    Ok(())
}

/// The oscillator FMU of `version`, written once per process to the temporary folder.
///
/// ```
/// let p = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
/// assert!(p.exists());
/// ```
pub fn oscillator_fmu(version: FmiVersion) -> std::io::Result<PathBuf> {
    let lib = oscillator_library();
    if !lib.exists() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            "the build script could not compile testdata/oscillator.c",
        ));
    }
    let v = match version {
        FmiVersion::V2 => 2,
        FmiVersion::V3 => 3,
    };
    let out = std::env::temp_dir().join(format!("fmi-import-oscillator{v}-{}.fmu", std::process::id()));
    if !out.exists() {
        let tmp = out.with_extension(format!("tmp{:?}", std::thread::current().id()).replace(['(', ')'], ""));
        let xml = match version {
            FmiVersion::V2 => OSCILLATOR_FMI2_XML,
            FmiVersion::V3 => OSCILLATOR_FMI3_XML,
        };
        write_fmu(&tmp, version, xml, &lib)?;
        std::fs::rename(&tmp, &out)?;
    }
    Ok(out)
}
