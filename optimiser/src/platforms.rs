//! Libraries built on other systems for a multi-platform FMU: each is read with the `object`
//! crate and must be a shared library of the platform's format and architecture that
//! exports exactly the FMI 2.0 Co-Simulation and Model Exchange functions, before it goes
//! into `binaries/PLATFORM/` of the `.fmu`.

use fmi_import::fmi_sys::fmi2::{
    MODEL_EXCHANGE_ONLY, REQUIRED_BOTH as REQUIRED, REQUIRED_CO_SIMULATION,
};
use object::{Architecture, BinaryFormat, Object, ObjectSymbol};

/// A platform folder of FMI 2.0 (win64, darwin64, linux64, ...) or the FMI 3.0 style name
/// used for ARM (aarch64-linux, aarch64-darwin): file format, architecture, file extension.
pub const PLATFORMS: [(&str, BinaryFormat, Architecture, &str); 7] = [
    ("win64", BinaryFormat::Pe, Architecture::X86_64, "dll"),
    ("win32", BinaryFormat::Pe, Architecture::I386, "dll"),
    ("linux64", BinaryFormat::Elf, Architecture::X86_64, "so"),
    ("linux32", BinaryFormat::Elf, Architecture::I386, "so"),
    (
        "darwin64",
        BinaryFormat::MachO,
        Architecture::X86_64,
        "dylib",
    ),
    (
        "aarch64-linux",
        BinaryFormat::Elf,
        Architecture::Aarch64,
        "so",
    ),
    (
        "aarch64-darwin",
        BinaryFormat::MachO,
        Architecture::Aarch64,
        "dylib",
    ),
];

/// Checks `bytes` as the library of `platform` and returns its file name in the FMU
/// (`binaries/PLATFORM/MODEL.EXT`); the error says what is wrong.
///
/// ```
/// use orca_optimiser::platforms::check_library;
/// let so = orca_optimiser::orca::embedded::SHARED_LIBRARY;
/// assert_eq!(check_library("linux64", so, "OrcaRallyCar").unwrap(),
///            "binaries/linux64/OrcaRallyCar.so");
/// let e = check_library("win64", so, "OrcaRallyCar").unwrap_err();
/// assert!(e.contains("it is an ELF x86_64 library; win64 needs PE x86_64"), "{e}");
/// assert!(check_library("amiga", so, "OrcaRallyCar").unwrap_err().contains("unknown platform"));
/// ```
pub fn check_library(platform: &str, bytes: &[u8], model: &str) -> Result<String, String> {
    let Some(&(_, format, arch, ext)) = PLATFORMS.iter().find(|p| p.0 == platform) else {
        return Err(format!(
            "unknown platform {platform} (one of: {})",
            PLATFORMS.map(|p| p.0).join(", ")
        ));
    };
    // The object parsers read headers in place and need them 8-byte aligned.
    let mut words = vec![0u64; bytes.len().div_ceil(8)];
    // SAFETY: `words` spans at least `bytes.len()` bytes; u64 has no invalid bit patterns.
    let aligned: &mut [u8] =
        unsafe { std::slice::from_raw_parts_mut(words.as_mut_ptr() as *mut u8, bytes.len()) };
    aligned.copy_from_slice(bytes);
    let file = object::File::parse(&*aligned).map_err(|e| format!("not a library object: {e}"))?;
    let name = |f: BinaryFormat| match f {
        BinaryFormat::Pe => "PE",
        BinaryFormat::Elf => "ELF",
        BinaryFormat::MachO => "Mach-O",
        _ => "other",
    };
    let arch_name = |a: Architecture| format!("{a:?}").to_lowercase();
    if file.format() != format || file.architecture() != arch {
        return Err(format!(
            "it is an {} {} library; {platform} needs {} {}",
            name(file.format()),
            arch_name(file.architecture()),
            name(format),
            arch_name(arch)
        ));
    }
    let mut exported: Vec<String> = match file.exports() {
        Ok(e) if !e.is_empty() => e
            .iter()
            .map(|x| String::from_utf8_lossy(x.name()).into_owned())
            .collect(),
        _ => file
            .dynamic_symbols()
            .filter(|s| s.is_global() && !s.is_undefined())
            .filter_map(|s| s.name().ok().map(str::to_string))
            .collect(),
    };
    // Mach-O prefixes C names with an underscore.
    for n in exported.iter_mut() {
        if format == BinaryFormat::MachO {
            if let Some(stripped) = n.strip_prefix('_') {
                *n = stripped.to_string();
            }
        }
    }
    for (list, interface) in [
        (&REQUIRED_CO_SIMULATION[..], "Co-Simulation"),
        (&MODEL_EXCHANGE_ONLY[..], "Model Exchange"),
    ] {
        let missing: Vec<&str> = list
            .iter()
            .copied()
            .filter(|r| !exported.iter().any(|e| e == r))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "it lacks {} of the FMI 2.0 {interface} functions: {}",
                missing.len(),
                missing.join(", ")
            ));
        }
    }
    let extra: Vec<&String> = exported
        .iter()
        .filter(|e| e.starts_with("fmi2") && !REQUIRED.contains(&e.as_str()))
        .collect();
    if !extra.is_empty() {
        return Err(format!(
            "it exports FMI functions this FMU's model description does not declare: {}",
            extra
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    Ok(format!("binaries/{platform}/{model}.{ext}"))
}
