//! Unpacks an `.fmu` (a zip archive) into a private temporary folder, refusing entries that
//! would land outside it (absolute paths, `..`), and finds the model description and binary.

use super::FmuError;
use std::fs;
use std::io;
use std::path::{Component, Path, PathBuf};

/// An FMU unpacked into a folder that is removed when this value is dropped.
#[derive(Debug)]
pub struct UnpackedFmu {
    pub dir: PathBuf,
    pub source: PathBuf,
    remove_on_drop: bool,
}

impl Drop for UnpackedFmu {
    fn drop(&mut self) {
        if self.remove_on_drop {
            let _ = fs::remove_dir_all(&self.dir);
        }
    }
}

impl UnpackedFmu {
    pub fn model_description_path(&self) -> PathBuf {
        self.dir.join("modelDescription.xml")
    }

    pub fn binary_path(&self, model_identifier: &str) -> PathBuf {
        self.dir
            .join("binaries")
            .join("linux64")
            .join(format!("{model_identifier}.so"))
    }

    /// `file:` URI of the resources folder, as importers pass it to fmi2Instantiate.
    pub fn resource_uri(&self) -> String {
        let p = self.dir.join("resources");
        let mut s = String::from("file://");
        for b in p.to_string_lossy().bytes() {
            if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
                s.push(b as char);
            } else {
                s.push_str(&format!("%{b:02X}"));
            }
        }
        s
    }
}

fn unique_dir() -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    std::env::temp_dir().join(format!("orca-fmu-{}-{nanos}-{n}", std::process::id()))
}

/// Checks that an entry name stays inside the extraction folder.
fn safe_relative(name: &str) -> Option<PathBuf> {
    if name.contains('\\') || name.starts_with('/') {
        return None;
    }
    let p = Path::new(name);
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::Normal(x) => out.push(x),
            Component::CurDir => {}
            _ => return None,
        }
    }
    Some(out)
}

/// An entry's name, which must be valid UTF-8.
fn entry_name<R: std::io::Read>(
    e: &zip::read::ZipFile<'_, R>,
    shown: &str,
) -> Result<String, FmuError> {
    e.name()
        .map(|n| n.into_owned())
        .map_err(|source| FmuError::NotZip {
            path: shown.to_string(),
            source,
        })
}

/// Unpacks `path` into a fresh temporary folder.
pub fn unpack(path: &Path) -> Result<UnpackedFmu, FmuError> {
    let shown = path.display().to_string();
    let file = fs::File::open(path).map_err(|source| FmuError::Io {
        path: shown.clone(),
        source,
    })?;
    let mut zip = zip::ZipArchive::new(file).map_err(|source| FmuError::NotZip {
        path: shown.clone(),
        source,
    })?;
    // Refuse the whole archive before writing anything.
    for i in 0..zip.len() {
        let e = zip.by_index_raw(i).map_err(|source| FmuError::NotZip {
            path: shown.clone(),
            source,
        })?;
        let name = entry_name(&e, &shown)?;
        if safe_relative(&name).is_none() {
            return Err(FmuError::UnsafeEntry {
                path: shown,
                entry: name,
            });
        }
    }
    let dir = unique_dir();
    fs::create_dir_all(&dir).map_err(|source| FmuError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let unpacked = UnpackedFmu {
        dir: dir.clone(),
        source: path.to_path_buf(),
        remove_on_drop: true,
    };
    for i in 0..zip.len() {
        let mut e = zip.by_index(i).map_err(|source| FmuError::NotZip {
            path: shown.clone(),
            source,
        })?;
        let name = entry_name(&e, &shown)?;
        let rel = safe_relative(&name).ok_or_else(|| FmuError::UnsafeEntry {
            path: shown.clone(),
            entry: name.clone(),
        })?;
        let target = dir.join(rel);
        let io_err = |source| FmuError::Io {
            path: target.display().to_string(),
            source,
        };
        if e.is_dir() {
            fs::create_dir_all(&target).map_err(io_err)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(|source| FmuError::Io {
                path: parent.display().to_string(),
                source,
            })?;
        }
        let mut out = fs::File::create(&target).map_err(io_err)?;
        io::copy(&mut e, &mut out).map_err(|source| FmuError::Io {
            path: target.display().to_string(),
            source,
        })?;
    }
    if !unpacked.model_description_path().exists() {
        return Err(FmuError::NoModelDescription { path: shown });
    }
    Ok(unpacked)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entry_names_are_confined() {
        assert!(safe_relative("binaries/linux64/A.so").is_some());
        assert!(safe_relative("./modelDescription.xml").is_some());
        assert!(safe_relative("../evil").is_none());
        assert!(safe_relative("a/../../evil").is_none());
        assert!(safe_relative("/etc/passwd").is_none());
        assert!(safe_relative("a\\b").is_none());
    }
}
