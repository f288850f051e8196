//! Input files are hostile until read: every file a command reads whole (problem and fit
//! files, logs, parameter sets) is opened once, checked to be a regular file and read
//! through a size cap, so that a FIFO, `/dev/zero` or a file of gigabytes is refused with
//! its name, the limit and the flag that raises it, instead of hanging or exhausting memory.

use std::io::Read;
use std::path::Path;

/// The environment variable carrying `orca-opt --max-input` [bytes] to worker processes.
pub const MAX_INPUT_VAR: &str = "ORCA_MAX_INPUT";

/// The default cap on one input file [bytes]: 256 MiB.
pub const DEFAULT_MAX_INPUT: u64 = 256 << 20;

/// The cap in force: `--max-input`, else [`DEFAULT_MAX_INPUT`].
pub fn max_input() -> u64 {
    std::env::var(MAX_INPUT_VAR)
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(DEFAULT_MAX_INPUT)
}

/// Reads `path` whole as UTF-8 text (a leading byte-order mark removed) within `cap` bytes;
/// `what` names the file in errors ("log run1.csv", "fit file f.toml").
///
/// ```
/// use orca_optimiser::input::read_text;
/// let d = std::env::temp_dir().join(format!("orca-input-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&d).unwrap();
/// let f = d.join("a.csv");
/// std::fs::write(&f, "\u{feff}time,x\n0,1\n").unwrap();
/// assert_eq!(read_text(&f, "log a.csv", 1024).unwrap(), "time,x\n0,1\n");
/// let e = read_text(&f, "log a.csv", 4).unwrap_err();
/// assert!(e.contains("more than the limit of 4 bytes"), "{e}");
/// let e = read_text(&d, "log d", 1024).unwrap_err();
/// assert!(e.contains("is a folder, not a file"), "{e}");
/// std::fs::remove_dir_all(&d).unwrap();
/// ```
pub fn read_text(path: &Path, what: &str, cap: u64) -> Result<String, String> {
    let bytes = read_bytes(path, what, cap)?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{what}: not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// Opens `path` for reading if it is a regular file, without blocking (a FIFO with no
/// writer is refused instead of hanging the open); returns the file and its size. `what`
/// names it in errors.
///
/// ```
/// use orca_optimiser::input::open_regular;
/// let e = open_regular(std::path::Path::new("/dev/zero"), "checkpoint").unwrap_err();
/// assert!(e.contains("not a regular file"), "{e}");
/// let (_, size) = open_regular(std::path::Path::new("Cargo.toml"), "the manifest").unwrap();
/// assert!(size > 0);
/// ```
pub fn open_regular(path: &Path, what: &str) -> Result<(std::fs::File, u64), String> {
    // O_NONBLOCK changes nothing for a regular file's reads.
    let file = {
        use std::os::unix::fs::OpenOptionsExt;
        std::fs::OpenOptions::new()
            .read(true)
            .custom_flags(libc::O_NONBLOCK)
            .open(path)
            .map_err(|e| format!("{what}: {e}"))?
    };
    let meta = file
        .metadata()
        .map_err(|e| format!("{what}: cannot be read: {e}"))?;
    if meta.is_dir() {
        return Err(format!("{what}: is a folder, not a file"));
    }
    if !meta.is_file() {
        return Err(format!(
            "{what}: is not a regular file (a device, FIFO or socket), so it is not read"
        ));
    }
    Ok((file, meta.len()))
}

/// Reads `path` whole as bytes within `cap` bytes, if it is a regular file; `what` names it
/// in errors, which name the limit and the flag that raises it.
///
/// ```
/// use orca_optimiser::input::read_bytes;
/// let e = read_bytes(std::path::Path::new("Cargo.toml"), "checkpoint.bin", 8).unwrap_err();
/// assert!(e.contains("more than the limit of 8 bytes (raise it with --max-input BYTES)"), "{e}");
/// assert!(read_bytes(std::path::Path::new("Cargo.toml"), "the manifest", 1 << 20).is_ok());
/// ```
pub fn read_bytes(path: &Path, what: &str, cap: u64) -> Result<Vec<u8>, String> {
    let (file, len) = open_regular(path, what)?;
    if len > cap {
        return Err(format!(
            "{what}: {len} bytes, more than the limit of {cap} bytes (raise it with --max-input BYTES)"
        ));
    }
    let mut bytes = Vec::with_capacity(len as usize);
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{what}: cannot be read: {e}"))?;
    if bytes.len() as u64 > cap {
        return Err(format!(
            "{what}: grew past the limit of {cap} bytes while it was read (raise it with --max-input BYTES)"
        ));
    }
    Ok(bytes)
}

/// The longest line of a message that quotes a file (a parser's error with its snippet)
/// [characters]; longer ones are cut, so that a hostile file's megabyte line is never echoed
/// (the longest message orca-opt composes itself, a list of missing FMI functions, is
/// under it).
pub const MAX_MESSAGE_LINE: usize = 4000;

/// `message` with every line over [`MAX_MESSAGE_LINE`] characters cut to it, saying how long
/// it was.
///
/// ```
/// use orca_optimiser::input::clip;
/// let long = format!("line 3: {}", "n".repeat(1 << 20));
/// let c = clip(&format!("TOML parse error\n{long}\nexpected `=`"));
/// assert!(c.len() < 4100 && c.contains("(1048584 characters)") && c.ends_with("expected `=`"), "{c}");
/// assert_eq!(clip("short"), "short");
/// ```
pub fn clip(message: &str) -> String {
    message
        .split('\n')
        .map(|line| {
            let n = line.chars().count();
            if n <= MAX_MESSAGE_LINE {
                line.to_string()
            } else {
                format!(
                    "{}... ({n} characters)",
                    line.chars().take(MAX_MESSAGE_LINE - 40).collect::<String>()
                )
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}
