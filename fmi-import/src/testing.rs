//! Example FMUs for doc examples and tests, here and in crates that use this one: the
//! mass-spring-damper of `testdata/oscillator.c` (compiled by the build script) packed with
//! its FMI 2.0 or FMI 3.0 model description.

use crate::FmiVersion;
use rand_core::{RngCore, SeedableRng};
use rand_xoshiro::SplitMix64;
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
pub fn write_fmu(
    out: &Path,
    version: FmiVersion,
    xml: &str,
    library: &Path,
) -> std::io::Result<()> {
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
    let out = std::env::temp_dir().join(format!(
        "fmi-import-oscillator{v}-{}.fmu",
        std::process::id()
    ));
    if !out.exists() {
        let tmp = out.with_extension(
            format!("tmp{:?}", std::thread::current().id()).replace(['(', ')'], ""),
        );
        let xml = match version {
            FmiVersion::V2 => OSCILLATOR_FMI2_XML,
            FmiVersion::V3 => OSCILLATOR_FMI3_XML,
        };
        write_fmu(&tmp, version, xml, &lib)?;
        std::fs::rename(&tmp, &out)?;
    }
    Ok(out)
}

/// An entry added to an archive by [`with_entries`]: its name, its bytes, and whether it is
/// a symbolic link (whose target the bytes are).
pub type Entry<'a> = (&'a str, Vec<u8>, bool);

/// The archive at `base` with every one of its entries followed by `extra`, as zip bytes:
/// hostile archives (escaping names, links, bombs) for tests of an importer's limits.
///
/// ```
/// let base = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
/// let bytes = fmi_import::testing::with_entries(&base, &[("extra.txt", b"x".to_vec(), false)]).unwrap();
/// let z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
/// assert!(z.file_names().any(|n| n.is_ok_and(|n| n == "extra.txt")) && z.len() == 3);
/// ```
pub fn with_entries(base: &Path, extra: &[Entry]) -> zip::result::ZipResult<Vec<u8>> {
    let mut src = zip::ZipArchive::new(std::fs::File::open(base)?)?;
    let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let o = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for i in 0..src.len() {
        let mut e = src.by_index(i)?;
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut bytes)?;
        z.start_file(e.name()?.to_string(), o)?;
        z.write_all(&bytes)?;
    }
    for (n, bytes, link) in extra {
        if *link {
            z.add_symlink(*n, String::from_utf8_lossy(bytes).into_owned(), o)?;
        } else {
            z.start_file(*n, o)?;
            z.write_all(bytes)?;
        }
    }
    Ok(z.finish()?.into_inner())
}

/// A seeded random-mutation engine for fuzzing importers: one to four random edits per case
/// (flip a bit, insert, delete, duplicate a range, truncate, or splice in an XML fragment).
///
/// ```
/// let mut m = fmi_import::testing::Mutator::new(1);
/// let a = m.mutate(b"<fmiModelDescription/>");
/// let mut again = fmi_import::testing::Mutator::new(1);
/// assert_eq!(a, again.mutate(b"<fmiModelDescription/>"));
/// // SplitMix64's published first output for the state 0.
/// assert_eq!(fmi_import::testing::Mutator::new(0).next_u64(), 0xE220_A839_7B1D_CDAF);
/// ```
pub struct Mutator(SplitMix64);

impl Mutator {
    /// A mutator with its seed (SplitMix64's state).
    pub fn new(seed: u64) -> Mutator {
        Mutator(SplitMix64::from_seed(seed.to_le_bytes()))
    }

    /// The next SplitMix64 number.
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }

    /// `base` with one to four random edits.
    pub fn mutate(&mut self, base: &[u8]) -> Vec<u8> {
        let rng = self;
        const FRAGMENTS: [&[u8]; 9] = [
            b"<",
            b">",
            b"\"",
            b"&amp;",
            b"<ScalarVariable name=\"x\" valueReference=\"0\"><Real/></ScalarVariable>",
            b"<Float64 name=\"x\" valueReference=\"0\"/>",
            b"]]>",
            b"<!--",
            b"\xff\xfe",
        ];
        let mut v = base.to_vec();
        for _ in 0..1 + rng.below(4) {
            let k = rng.below(v.len() + 1);
            match rng.below(6) {
                0 if !v.is_empty() => {
                    let k = k.min(v.len() - 1);
                    v[k] ^= 1 << rng.below(8);
                }
                1 => v.insert(k, rng.next_u64() as u8),
                2 => {
                    let end = (k + rng.below(64)).min(v.len());
                    v.drain(k..end);
                }
                3 => {
                    let end = (k + rng.below(256)).min(v.len());
                    let chunk = v[k..end].to_vec();
                    let at = rng.below(v.len() + 1);
                    v.splice(at..at, chunk);
                }
                4 => v.truncate(k),
                _ => {
                    let f = FRAGMENTS[rng.below(FRAGMENTS.len())];
                    v.splice(k..k, f.iter().copied());
                }
            }
        }
        v
    }
}

/// `n` bytes that deflate cannot shrink (xorshift from `seed`), for archives whose packed
/// size must stay close to their unpacked size.
///
/// ```
/// let a = fmi_import::testing::noise(1000, 1);
/// assert_eq!(a.len(), 1000);
/// assert_eq!(a, fmi_import::testing::noise(1000, 1));
/// assert_ne!(a, fmi_import::testing::noise(1000, 2));
/// ```
pub fn noise(n: usize, seed: u64) -> Vec<u8> {
    let mut x = seed | 1;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 24) as u8
        })
        .collect()
}
