//! Unpacking hostile FMUs: a zip bomb, an archive over the total limit, too many entries and
//! a symbolic link are refused with exit 3 and one line naming the cause, before anything is
//! written; `--max-unpacked` raises the total limit; entries an import does not need (such as
//! documentation) are never extracted, so they cannot exhaust the disk.

mod common;

use common::{cli, cli_ok, err};

use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::Instant;

/// The tiny FMU with extra entries: (name, bytes, symlink target).
fn with_entries(d: &Path, name: &str, extra: &[(&str, Vec<u8>, bool)]) -> PathBuf {
    let base = common::build(0, d);
    let path = d.join(name);
    std::fs::write(
        &path,
        fmi_import::testing::with_entries(&base, extra).unwrap(),
    )
    .unwrap();
    path
}

fn refused(o: &Output, needle: &str) {
    let e = err(o);
    assert_eq!(o.status.code(), Some(3), "{e}");
    assert!(e.contains(needle), "{needle:?} missing: {e}");
    assert!(!e.contains("panicked"));
}

/// The temporary folders orca-opt unpacks into, and their total size.
fn unpacked_bytes() -> u64 {
    let mut total = 0;
    for e in std::fs::read_dir(std::env::temp_dir()).unwrap().flatten() {
        if e.file_name().to_string_lossy().starts_with("orca-fmu-") {
            for f in walk(&e.path()) {
                total += std::fs::metadata(f).map(|m| m.len()).unwrap_or(0);
            }
        }
    }
    total
}

fn walk(p: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(p) {
        for e in rd.flatten() {
            let q = e.path();
            if q.is_dir() {
                out.extend(walk(&q));
            } else {
                out.push(q);
            }
        }
    }
    out
}

#[test]
fn hostile_archives_are_refused_before_anything_is_written() {
    let d = common::dir("limits");
    // A zip bomb: 200 MB of zeros in resources/, a few hundred kilobytes packed.
    let bomb = with_entries(
        &d,
        "bomb.fmu",
        &[("resources/zeros.bin", vec![0u8; 200 << 20], false)],
    );
    assert!(std::fs::metadata(&bomb).unwrap().len() < 1 << 20);
    let before = unpacked_bytes();
    let t = Instant::now();
    let o = cli("info --fmu {}", &[&bomb]);
    refused(&o, "entry resources/zeros.bin expands");
    eprintln!("the bomb was refused in {:?}", t.elapsed());
    assert!(
        unpacked_bytes() <= before + (1 << 20),
        "the bomb was written"
    );
    assert_eq!(err(&o).trim().lines().count(), 1, "one line: {}", err(&o));
    // Over the total limit (incompressible entries), then allowed by --max-unpacked.
    let big = with_entries(
        &d,
        "big.fmu",
        &[
            (
                "resources/a.bin",
                fmi_import::testing::noise(600_000, 1),
                false,
            ),
            (
                "resources/b.bin",
                fmi_import::testing::noise(600_000, 2),
                false,
            ),
        ],
    );
    let o = cli("info --max-unpacked 1000000 --fmu {}", &[&big]);
    refused(&o, "more than 1000000 bytes uncompressed");
    cli_ok("info --max-unpacked 5000000 --fmu {}", &[&big]);
    // Too many entries.
    let names: Vec<String> = (0..10_001).map(|k| format!("resources/f{k}.txt")).collect();
    let many_ref: Vec<(&str, Vec<u8>, bool)> = names
        .iter()
        .map(|n| (n.as_str(), b"x".to_vec(), false))
        .collect();
    let crowded = with_entries(&d, "many.fmu", &many_ref);
    refused(
        &cli("info --fmu {}", &[&crowded]),
        "entries, more than the limit of 10000",
    );
    // A symbolic link.
    let link = with_entries(
        &d,
        "link.fmu",
        &[("resources/passwd", b"/etc/passwd".to_vec(), true)],
    );
    refused(&cli("info --fmu {}", &[&link]), "a link or special file");
    // Documentation is not extracted: a bomb there does not matter.
    let docs = with_entries(
        &d,
        "docs.fmu",
        &[("documentation/zeros.txt", vec![b' '; 100 << 20], false)],
    );
    cli_ok("info --fmu {}", &[&docs]);
}
