//! Unpacks an `.fmu` (a zip archive) into a private temporary folder, refusing entries that
//! would land outside it (absolute paths, `..`), links and special files, duplicate names,
//! and archives over the size, entry-count and compression-ratio limits (checked on the
//! central directory before anything is written, and again on the bytes while writing), and
//! finds the model description and binary. Only what an import needs is extracted.

use crate::{FmiVersion, FmuError};
use std::fs;
use std::io::{self, Read, Seek, SeekFrom};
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

    /// This platform's library: `binaries/linux64/` (FMI 2.0) or `binaries/x86_64-linux/`
    /// (FMI 3.0), `<modelIdentifier>.so`.
    pub fn binary_path(&self, version: FmiVersion, model_identifier: &str) -> PathBuf {
        let platform = match version {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        };
        self.dir
            .join("binaries")
            .join(platform)
            .join(format!("{model_identifier}.so"))
    }

    /// Native path of the resources folder with a trailing separator, as FMI 3.0 passes it
    /// to fmi3Instantiate*.
    pub fn resource_path(&self) -> String {
        format!("{}/", self.dir.join("resources").display())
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

/// Limits on what unpacking an FMU may write.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Total uncompressed bytes extracted.
    pub max_total: u64,
    /// Entries in the archive.
    pub max_entries: usize,
    /// Uncompressed / compressed size of one entry (entries over 64 KiB).
    pub max_ratio: f64,
}

/// The default total limit: 1 GiB.
pub const DEFAULT_MAX_TOTAL: u64 = 1 << 30;

impl Default for Limits {
    /// 1 GiB, 10,000 entries and a ratio of 200.
    ///
    /// ```
    /// let l = fmi_import::Limits::default();
    /// assert_eq!((l.max_total, l.max_entries, l.max_ratio), (1 << 30, 10_000, 200.0));
    /// ```
    fn default() -> Self {
        Limits {
            max_total: DEFAULT_MAX_TOTAL,
            max_entries: 10_000,
            max_ratio: 200.0,
        }
    }
}

impl Limits {
    /// The defaults with the total taken from the environment variable `var` (bytes) when it
    /// holds a number.
    ///
    /// ```
    /// let l = fmi_import::Limits::from_env("FMI_IMPORT_DOC_EXAMPLE_UNSET");
    /// assert_eq!(l, fmi_import::Limits::default());
    /// ```
    pub fn from_env(var: &str) -> Limits {
        let max_total = std::env::var(var)
            .ok()
            .and_then(|v| v.trim().parse::<u64>().ok())
            .unwrap_or(DEFAULT_MAX_TOTAL);
        Limits {
            max_total,
            ..Limits::default()
        }
    }
}

/// Whether an import needs the entry: the model description, the binaries and the
/// resources (documentation, sources and the rest stay in the archive).
fn needed(rel: &Path) -> bool {
    let first = rel
        .components()
        .next()
        .map(|c| c.as_os_str().to_string_lossy().into_owned());
    match first.as_deref() {
        Some("modelDescription.xml") => rel.components().count() == 1,
        Some("binaries") | Some("resources") => true,
        _ => false,
    }
}

/// What unpacking does to the disk, as it does it: for callers that watch it (the tests of
/// the limits observe that a refused archive writes nothing, and that an entry lying about
/// its size stops at the limit).
#[derive(Clone, Debug, PartialEq)]
pub enum UnpackEvent {
    /// The extraction folder was created.
    Folder(PathBuf),
    /// `bytes` of entry `entry` are written so far.
    Wrote { entry: String, bytes: u64 },
}

/// A writer that refuses to go past a byte budget, and reports what it wrote.
struct Budget<'w, W> {
    inner: W,
    left: u64,
    exceeded: bool,
    entry: String,
    written: u64,
    watch: &'w mut dyn FnMut(UnpackEvent),
}

impl<W: io::Write> io::Write for Budget<'_, W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if buf.len() as u64 > self.left {
            self.exceeded = true;
            return Err(io::Error::other("over the unpacked-size limit"));
        }
        let n = self.inner.write(buf)?;
        self.left -= n as u64;
        self.written += n as u64;
        (self.watch)(UnpackEvent::Wrote {
            entry: self.entry.clone(),
            bytes: self.written,
        });
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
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

/// Opens an archive if it is a regular file: without blocking (a FIFO with no writer would
/// hang a plain open), then refused unless the opened file is a regular one.
fn open_regular(path: &Path) -> io::Result<fs::File> {
    let mut o = fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NONBLOCK);
    }
    let file = o.open(path)?;
    let meta = file.metadata()?;
    if meta.is_dir() {
        return Err(io::Error::other("is a folder, not an FMU archive"));
    }
    if !meta.is_file() {
        return Err(io::Error::other(
            "is not a regular file (a device, FIFO or socket), so it is not read",
        ));
    }
    Ok(file)
}

/// The first name a zip archive lists twice with other contents (or too large to compare
/// within `max_bytes`), with the positions (1-based) of its two entries; `None` when every
/// name is listed once or its repeats hold the same bytes as stored. Zip readers keep one
/// entry per name (this one the last), so a second entry would otherwise go unseen. Leaves
/// `file` at its start.
///
/// ```
/// use fmi_import::archive::differing_duplicate;
/// let fmu = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
/// let mut file = std::fs::File::open(fmu).unwrap();
/// assert_eq!(differing_duplicate(&mut file, 1 << 30), None);
/// ```
pub fn differing_duplicate(file: &mut fs::File, max_bytes: u64) -> Option<(String, usize, usize)> {
    let listed = listed_names(file);
    let mut found = None;
    if let Some(listed) = &listed {
        let mut seen: std::collections::HashMap<&[u8], usize> = Default::default();
        for (k, entry) in listed.iter().enumerate() {
            let Some(&first) = seen.get(entry.name.as_slice()) else {
                seen.insert(&entry.name, k);
                continue;
            };
            let a = &listed[first];
            let same = a.stored == entry.stored
                && a.stored.2 as u64 <= max_bytes
                && a.raw(file).is_some_and(|x| entry.raw(file) == Some(x));
            if !same {
                found = Some((
                    String::from_utf8_lossy(&entry.name).into_owned(),
                    first + 1,
                    k + 1,
                ));
                break;
            }
        }
    }
    let _ = file.seek(SeekFrom::Start(0));
    found
}

/// An entry as the central directory lists it: its name and what says where its stored
/// bytes are and what they hold.
struct Listed {
    name: Vec<u8>,
    /// CRC-32, method, compressed and uncompressed size, as the directory gives them.
    stored: (u32, usize, u32, u32),
    /// Where its local header starts.
    offset: u64,
}

impl Listed {
    /// The entry's bytes as stored (compressed), read after its local header.
    fn raw(&self, file: &mut fs::File) -> Option<Vec<u8>> {
        let mut head = [0u8; 30];
        file.seek(SeekFrom::Start(self.offset)).ok()?;
        file.read_exact(&mut head).ok()?;
        if head[..4] != [0x50, 0x4b, 0x03, 0x04] {
            return None;
        }
        let skip = u16::from_le_bytes([head[26], head[27]]) as i64
            + u16::from_le_bytes([head[28], head[29]]) as i64;
        file.seek(SeekFrom::Current(skip)).ok()?;
        let mut bytes = vec![0; self.stored.2 as usize];
        file.read_exact(&mut bytes).ok()?;
        Some(bytes)
    }
}

/// The entry names as the central directory lists them, duplicates included: the zip reader
/// keeps one entry per name (the last), so a second entry of a name would otherwise go
/// unseen. `None` when the directory cannot be read this simply (ZIP64, data before the
/// archive), which leaves names to the reader.
fn listed_names(file: &mut fs::File) -> Option<Vec<Listed>> {
    let u16at = |b: &[u8], i: usize| u16::from_le_bytes([b[i], b[i + 1]]) as usize;
    let u32at = |b: &[u8], i: usize| u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    let len = file.seek(SeekFrom::End(0)).ok()?;
    let tail = len.min(22 + 65_535);
    file.seek(SeekFrom::Start(len - tail)).ok()?;
    let mut buf = vec![0; tail as usize];
    file.read_exact(&mut buf).ok()?;
    let end = (0..=buf.len().checked_sub(22)?)
        .rev()
        .find(|&k| buf[k..k + 4] == [0x50, 0x4b, 0x05, 0x06])?;
    let count = u16at(&buf, end + 10);
    let (size, offset) = (u32at(&buf, end + 12) as u64, u32at(&buf, end + 16) as u64);
    if count == 0xFFFF || offset + size > len || size > MAX_DIRECTORY_BYTES {
        return None;
    }
    file.seek(SeekFrom::Start(offset)).ok()?;
    let mut dir = vec![0; size as usize];
    file.read_exact(&mut dir).ok()?;
    let mut names = Vec::with_capacity(count);
    let mut p = 0;
    for _ in 0..count {
        if dir.get(p..p + 4)? != [0x50, 0x4b, 0x01, 0x02] || p + 46 > dir.len() {
            return None;
        }
        let (n, extra, comment) = (
            u16at(&dir, p + 28),
            u16at(&dir, p + 30),
            u16at(&dir, p + 32),
        );
        names.push(Listed {
            name: dir.get(p + 46..p + 46 + n)?.to_vec(),
            stored: (
                u32at(&dir, p + 16),
                u16at(&dir, p + 10),
                u32at(&dir, p + 20),
                u32at(&dir, p + 24),
            ),
            offset: u32at(&dir, p + 42) as u64,
        });
        p += 46 + n + extra + comment;
    }
    Some(names)
}

/// The largest central directory read for the duplicate-name check [bytes].
const MAX_DIRECTORY_BYTES: u64 = 64 << 20;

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

/// Unpacks `path` into a fresh temporary folder, within the default [`Limits`].
pub fn unpack(path: &Path) -> Result<UnpackedFmu, FmuError> {
    unpack_with(path, &Limits::default())
}

/// Unpacks `path` into a fresh temporary folder within `limits`.
pub fn unpack_with(path: &Path, limits: &Limits) -> Result<UnpackedFmu, FmuError> {
    unpack_watched(path, limits, &mut |_| {})
}

/// [`unpack_with`], telling `watch` each thing it writes as it writes it.
///
/// ```
/// use fmi_import::archive::{unpack_watched, Limits, UnpackEvent};
/// let fmu = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
/// let mut seen = Vec::new();
/// let unpacked = unpack_watched(&fmu, &Limits::default(), &mut |e| seen.push(e)).unwrap();
/// assert!(matches!(&seen[0], UnpackEvent::Folder(_)));
/// assert!(seen.iter().any(|e| matches!(e, UnpackEvent::Wrote { entry, .. } if entry == "modelDescription.xml")));
/// assert!(unpacked.model_description_path().exists());
/// ```
pub fn unpack_watched(
    path: &Path,
    limits: &Limits,
    watch: &mut dyn FnMut(UnpackEvent),
) -> Result<UnpackedFmu, FmuError> {
    let shown = path.display().to_string();
    let mut file = open_regular(path).map_err(|source| FmuError::Io {
        path: shown.clone(),
        source,
    })?;
    if let Some((entry, first, second)) = differing_duplicate(&mut file, limits.max_total) {
        return Err(FmuError::RefusedEntry {
            path: shown,
            entry,
            why: "a second entry of that name".into(),
            detail: format!(
                ": entries {first} and {second} of the archive hold different contents, so which one is meant is unclear"
            ),
        });
    }
    let mut zip = zip::ZipArchive::new(file).map_err(|source| FmuError::NotZip {
        path: shown.clone(),
        source,
    })?;
    // Refuse the whole archive before writing anything.
    let too_large = |what: String| FmuError::TooLarge {
        path: shown.clone(),
        what,
    };
    if zip.len() > limits.max_entries {
        return Err(too_large(format!(
            "{} entries, more than the limit of {}",
            zip.len(),
            limits.max_entries
        )));
    }
    let mut total: u64 = 0;
    let mut names = std::collections::HashSet::new();
    for i in 0..zip.len() {
        let e = zip.by_index_raw(i).map_err(|source| FmuError::NotZip {
            path: shown.clone(),
            source,
        })?;
        let name = entry_name(&e, &shown)?;
        let Some(rel) = safe_relative(&name) else {
            return Err(FmuError::UnsafeEntry {
                path: shown,
                entry: name,
            });
        };
        if !names.insert(rel.clone()) {
            return Err(FmuError::RefusedEntry {
                path: shown,
                entry: name,
                why: "a second entry of that name".into(),
                detail: String::new(),
            });
        }
        let kind = e.unix_mode().map(|m| m & 0o170000);
        if kind.is_some_and(|k| k != 0 && k != 0o100000 && k != 0o040000) || e.is_symlink() {
            return Err(FmuError::RefusedEntry {
                path: shown,
                entry: name,
                why: "a link or special file".into(),
                detail: ", which is not extracted".into(),
            });
        }
        if !needed(&rel) {
            continue;
        }
        let size = e.size();
        let ratio = size as f64 / e.compressed_size().max(1) as f64;
        if size > 64 * 1024 && ratio > limits.max_ratio {
            return Err(too_large(format!(
                "entry {name} expands {ratio:.0}-fold ({size} bytes), more than the limit of {}",
                limits.max_ratio
            )));
        }
        total = total.saturating_add(size);
        if total > limits.max_total {
            return Err(too_large(format!(
                "its entries hold more than {} bytes uncompressed (raise the limit with --max-unpacked)",
                limits.max_total
            )));
        }
    }
    let mut left = limits.max_total;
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
    watch(UnpackEvent::Folder(dir.clone()));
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
        if !needed(&rel) {
            continue;
        }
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
        let out = fs::File::create(&target).map_err(io_err)?;
        // The sizes in the directory may lie: count the bytes really written.
        let mut budget = Budget {
            inner: out,
            left,
            exceeded: false,
            entry: name.clone(),
            written: 0,
            watch: &mut *watch,
        };
        // The zip reader stops at the declared size: an entry with more is refused.
        let declared = e.size();
        match io::copy(&mut (&mut e).take(declared), &mut budget) {
            Ok(n) => {
                left -= n.min(left);
                let mut probe = [0u8; 1];
                let more = match e.read(&mut probe) {
                    Ok(0) => None,
                    Ok(_) => Some("more bytes follow".to_string()),
                    Err(err) => Some(err.to_string()),
                };
                if let Some(why) = more {
                    return Err(too_large(format!(
                        "entry {name} does not end at the {declared} bytes its directory declares ({why})"
                    )));
                }
            }
            Err(_) if budget.exceeded => {
                return Err(too_large(format!(
                    "entry {name} expands past the limit of {} bytes (raise it with --max-unpacked)",
                    limits.max_total
                )));
            }
            Err(source) => {
                return Err(FmuError::Io {
                    path: target.display().to_string(),
                    source,
                })
            }
        }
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
