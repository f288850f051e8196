//! The FMU of this workspace, carried inside orca-opt (built by build.rs), and its packaging
//! into `.fmu` archives: for FMI 2.0 modelDescription.xml, binaries/linux64/OrcaRallyCar.so
//! and documentation/index.html (+ licence); for FMI 3.0 the same with its own description
//! and binaries/x86_64-linux/OrcaRallyCar.so.

use crate::error::{usage, OutputError};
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

/// Writes the bundled FMU as `out`: FMI 2.0 (`fmi` "2", with the extra platforms'
/// libraries `add_binaries`, each `PLATFORM=FILE` and checked), FMI 3.0 ("3") or both
/// ("both", the FMI 3.0 archive beside it as `NAME-fmi3.fmu`). A line per archive written.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("car.fmu");
/// let said = orca_optimiser::orca::embedded::export(&out, "both", &[]).unwrap();
/// assert_eq!(said.len(), 2);
/// assert!(out.is_file() && dir.path().join("car-fmi3.fmu").is_file());
/// assert!(orca_optimiser::orca::embedded::export(&out, "3", &["linux64=x.so".into()]).is_err());
/// ```
pub fn export(out: &Path, fmi: &str, add_binaries: &[String]) -> Result<Vec<String>> {
    let mut said = Vec::new();
    if fmi == "3" && !add_binaries.is_empty() {
        return Err(usage(
            "--add-binaries takes FMI 2.0 libraries: use it with --fmi 2 or both".to_string(),
        ));
    }
    let out3 = match fmi {
        "3" => Some(out.to_path_buf()),
        "both" => Some(out.with_file_name(format!(
            "{}-fmi3.fmu",
            out.file_stem().and_then(|s| s.to_str()).unwrap_or("OrcaRallyCar")
        ))),
        _ => None,
    };
    let mut extra: Vec<(String, Vec<u8>)> = Vec::new();
    for item in add_binaries {
        let Some((platform, file)) = item.split_once('=') else {
            return Err(usage(format!(
                "--add-binaries {item}: expected PLATFORM=FILE"
            )));
        };
        let bytes = crate::input::read_bytes(
            std::path::Path::new(file),
            &format!("--add-binaries {item}"),
            crate::input::max_input(),
        )
        .map_err(usage)?;
        let name = crate::platforms::check_library(platform, &bytes, MODEL_IDENTIFIER)
            .map_err(|e| usage(format!("--add-binaries {item}: {file} is refused: {e}")))?;
        if extra.iter().any(|(n, _)| *n == name) {
            return Err(usage(format!("--add-binaries: {platform} is given twice")));
        }
        extra.push((name, bytes));
    }
    if let Some(out3) = &out3 {
        write_fmu3(out3)
            .map_err(|e| e.context(OutputError(format!("cannot write {}", out3.display()))))?;
        said.push(format!(
            "wrote {} (FMI 3.0, instantiation token {}; platform x86_64-linux)",
            out3.display(),
            guid().unwrap_or_default()
        ));
    }
    if fmi == "3" {
        return Ok(said);
    }
    write_fmu_with(out, &extra)
        .map_err(|e| e.context(OutputError(format!("cannot write {}", out.display()))))?;
    let mut platforms = vec!["linux64"];
    platforms.extend(
        extra
            .iter()
            .filter_map(|(n, _)| n.split('/').nth(1))
            .filter(|p| *p != "linux64"),
    );
    said.push(format!(
        "wrote {} (GUID {}; platforms {})",
        out.display(),
        guid().unwrap_or_default(),
        platforms.join(", ")
    ));
    Ok(said)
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
