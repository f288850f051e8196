//! The FMU of this workspace, carried inside orca-opt (built by build.rs), and its packaging
//! into `.fmu` archives: for FMI 2.0 modelDescription.xml, binaries/linux64/OrcaRallyCar.so
//! and documentation/index.html (+ licence); for FMI 3.0 the same with its own description
//! and binaries/x86_64-linux/OrcaRallyCar.so.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

pub const MODEL_IDENTIFIER: &str = "OrcaRallyCar";
pub static SHARED_LIBRARY: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/OrcaRallyCar.so"));
pub static MODEL_DESCRIPTION: &str =
    include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));
/// The FMI 3.0 library and description of the same model.
pub static SHARED_LIBRARY_FMI3: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/OrcaRallyCar-fmi3.so"));
pub static MODEL_DESCRIPTION_FMI3: &str =
    include_str!(concat!(env!("OUT_DIR"), "/modelDescription3.xml"));
pub static DOCUMENTATION: &str = include_str!(concat!(env!("OUT_DIR"), "/index.html"));
pub static LICENSE: &str = include_str!("../../../LICENSE");

/// The GUID of the embedded FMU.
pub fn guid() -> Option<String> {
    let start = MODEL_DESCRIPTION.find(" guid=\"")? + 7;
    let end = MODEL_DESCRIPTION[start..].find('"')? + start;
    Some(MODEL_DESCRIPTION[start..end].to_string())
}

/// Writes the `.fmu` archive to `path` (atomically: temporary file, then rename).
pub fn write_fmu(path: &Path) -> Result<()> {
    write_fmu_with(path, &[])
}

/// Writes the `.fmu` archive with libraries for other platforms: `(archive name, bytes)`
/// pairs already checked by [`crate::platforms::check_library`].
pub fn write_fmu_with(path: &Path, extra: &[(String, Vec<u8>)]) -> Result<()> {
    write_archive(path, MODEL_DESCRIPTION, "linux64", SHARED_LIBRARY, extra)
}

/// Writes the FMI 3.0 `.fmu` archive (Model Exchange and Co-Simulation) to `path`
/// (atomically).
pub fn write_fmu3(path: &Path) -> Result<()> {
    write_archive(
        path,
        MODEL_DESCRIPTION_FMI3,
        "x86_64-linux",
        SHARED_LIBRARY_FMI3,
        &[],
    )
}

/// An `.fmu` archive (atomically: temporary file, then rename): the description, the own
/// library in `binaries/PLATFORM/`, the extra files, the documentation and the licence.
fn write_archive(
    path: &Path,
    description: &str,
    platform: &str,
    library: &[u8],
    extra: &[(String, Vec<u8>)],
) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let tmp = path.with_extension("fmu.partial");
    {
        let file =
            std::fs::File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        let exe = opts.unix_permissions(0o755);
        let own_dir = format!("binaries/{platform}/");
        for dir in [
            "binaries/",
            own_dir.as_str(),
            "documentation/",
            "documentation/licenses/",
        ] {
            zip.add_directory(dir, opts)?;
        }
        zip.start_file("modelDescription.xml", opts)?;
        zip.write_all(description.as_bytes())?;
        let own = format!("{own_dir}{MODEL_IDENTIFIER}.so");
        if !extra.iter().any(|(n, _)| *n == own) {
            zip.start_file(own, exe)?;
            zip.write_all(library)?;
        }
        let mut folders: Vec<String> = Vec::new();
        for (name, bytes) in extra {
            let folder = name
                .rsplit_once('/')
                .map(|(d, _)| format!("{d}/"))
                .unwrap_or_default();
            if folder != own_dir && !folders.contains(&folder) {
                zip.add_directory(folder.as_str(), opts)?;
                folders.push(folder);
            }
            zip.start_file(name.as_str(), exe)?;
            zip.write_all(bytes)?;
        }
        zip.start_file("documentation/index.html", opts)?;
        zip.write_all(DOCUMENTATION.as_bytes())?;
        zip.start_file("documentation/licenses/license.txt", opts)?;
        zip.write_all(LICENSE.as_bytes())?;
        let file = zip.finish()?;
        file.sync_all()?;
    }
    std::fs::rename(&tmp, path)
        .with_context(|| format!("moving {} to {}", tmp.display(), path.display()))?;
    Ok(())
}

/// Writes the embedded FMU to a private temporary file and returns its path (for runs
/// without `--fmu`).
pub fn temporary_fmu() -> Result<tempfile_path::TempFmu> {
    tempfile_path::TempFmu::new()
}

pub mod tempfile_path {
    //! A temporary copy of the embedded FMU, removed when dropped.
    use anyhow::Result;
    use std::path::{Path, PathBuf};

    /// The folder is private: a random name, created exclusively with mode 0700, so that
    /// another user cannot plant a file or a link where the FMU is written.
    pub struct TempFmu {
        _dir: tempfile::TempDir,
        path: PathBuf,
    }

    impl TempFmu {
        pub fn new() -> Result<TempFmu> {
            let dir = tempfile::Builder::new()
                .prefix("orca-embedded-")
                .tempdir()?;
            let path = dir.path().join(format!("{}.fmu", super::MODEL_IDENTIFIER));
            super::write_fmu(&path)?;
            Ok(TempFmu { _dir: dir, path })
        }

        pub fn path(&self) -> &Path {
            &self.path
        }
    }
}
