//! The archive limits watched while they act (`unpack_watched`): an archive refused on its
//! directory (too many entries, a zip bomb, over the total, a link, an unsafe or duplicate
//! name) creates no folder and writes no byte; an entry whose directory understates its
//! size is stopped at its declared size while being written (within the total limit), and
//! its folder is gone afterwards.

use fmi_import::archive::{unpack_watched, Limits, UnpackEvent};
use fmi_import::{FmiVersion, FmuError};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmi-import-watch-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The oscillator FMU's entries followed by `extra` (name, bytes, link), as zip bytes.
fn archive(extra: &[(&str, Vec<u8>, bool)]) -> Vec<u8> {
    let base = fmi_import::testing::oscillator_fmu(FmiVersion::V2).unwrap();
    fmi_import::testing::with_entries(&base, extra).unwrap()
}

/// Every position of `needle` in `bytes`.
fn find_all(bytes: &[u8], needle: &[u8]) -> Vec<usize> {
    (0..=bytes.len().saturating_sub(needle.len()))
        .filter(|&k| &bytes[k..k + needle.len()] == needle)
        .collect()
}

/// Rewrites the uncompressed size of the entry `name` in its local header (offset 22) and
/// in the central directory (offset 24) to `size`: the directory then lies.
fn understate(bytes: &mut [u8], name: &str, size: u32) {
    let mut patched = 0;
    for (sig, off) in [(0x04034b50u32, 22usize), (0x02014b50, 24)] {
        for k in find_all(bytes, &sig.to_le_bytes()) {
            let name_at = if sig == 0x04034b50 { k + 30 } else { k + 46 };
            let len_at = if sig == 0x04034b50 { k + 26 } else { k + 28 };
            let len = u16::from_le_bytes([bytes[len_at], bytes[len_at + 1]]) as usize;
            if bytes.get(name_at..name_at + len) == Some(name.as_bytes()) {
                bytes[k + off..k + off + 4].copy_from_slice(&size.to_le_bytes());
                patched += 1;
            }
        }
    }
    assert_eq!(patched, 2, "{name}: local header and directory entry");
}

/// Renames every occurrence of the entry name `from` to `to` (same length).
fn rename(bytes: &mut [u8], from: &str, to: &str) {
    assert_eq!(from.len(), to.len());
    let hits = find_all(bytes, from.as_bytes());
    assert_eq!(hits.len(), 2, "{from}: local header and directory entry");
    for k in hits {
        bytes[k..k + to.len()].copy_from_slice(to.as_bytes());
    }
}

/// Unpacks `bytes` (written to `d/name`) with `limits`, recording what is written.
fn watch(d: &Path, name: &str, bytes: &[u8], limits: &Limits) -> (FmuError, Vec<UnpackEvent>) {
    let path = d.join(name);
    std::fs::write(&path, bytes).unwrap();
    let mut events = Vec::new();
    let e = unpack_watched(&path, limits, &mut |ev| events.push(ev))
        .err()
        .unwrap_or_else(|| panic!("{name} was accepted"));
    (e, events)
}

#[test]
fn archives_refused_on_their_directory_write_nothing() {
    let d = tmp("directory");
    let many: Vec<(String, Vec<u8>, bool)> = (0..40)
        .map(|k| (format!("resources/f{k}.txt"), b"x".to_vec(), false))
        .collect();
    let many: Vec<(&str, Vec<u8>, bool)> = many
        .iter()
        .map(|(n, b, l)| (n.as_str(), b.clone(), *l))
        .collect();
    let mut duplicate = archive(&[
        ("resources/a.bin", b"first".to_vec(), false),
        ("resources/b.bin", b"second".to_vec(), false),
    ]);
    rename(&mut duplicate, "resources/b.bin", "resources/a.bin");
    let mut escaping = archive(&[("resources/x/../../../evil", b"x".to_vec(), false)]);
    rename(
        &mut escaping,
        "resources/x/../../../evil",
        "../../../../../../../evil",
    );
    let cases: Vec<(&str, Vec<u8>, Limits, &str)> = vec![
        (
            "many.fmu",
            archive(&many),
            Limits {
                max_entries: 20,
                ..Limits::default()
            },
            "entries, more than the limit of 20",
        ),
        (
            "bomb.fmu",
            archive(&[("resources/zeros.bin", vec![0u8; 50 << 20], false)]),
            Limits::default(),
            "entry resources/zeros.bin expands",
        ),
        (
            "total.fmu",
            archive(&[(
                "resources/n.bin",
                fmi_import::testing::noise(300_000, 1),
                false,
            )]),
            Limits {
                max_total: 200_000,
                ..Limits::default()
            },
            "bytes uncompressed (raise the limit with --max-unpacked)",
        ),
        (
            "link.fmu",
            archive(&[("resources/link", b"/etc/passwd".to_vec(), true)]),
            Limits::default(),
            "(a link or special file)",
        ),
        (
            "duplicate.fmu",
            duplicate,
            Limits::default(),
            "resources/a.bin (a second entry of that name)",
        ),
        (
            "escaping.fmu",
            escaping,
            Limits::default(),
            "../../../../../../../evil",
        ),
    ];
    for (name, bytes, limits, says) in cases {
        let (e, events) = watch(&d, name, &bytes, &limits);
        assert!(e.to_string().contains(says), "{name}: {e}");
        assert!(
            events.is_empty(),
            "{name}: refused on its directory, yet it wrote {events:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_entry_that_understates_its_size_stops_at_its_declared_size_while_written() {
    let d = tmp("liar");
    let limit = 1_000_000u64;
    let mut bytes = archive(&[(
        "resources/liar.bin",
        fmi_import::testing::noise(5_000_000, 7),
        false,
    )]);
    // The directory says 1,000 bytes; the entry inflates to 5 MB.
    understate(&mut bytes, "resources/liar.bin", 1_000);
    let limits = Limits {
        max_total: limit,
        ..Limits::default()
    };
    let (e, events) = watch(&d, "liar.fmu", &bytes, &limits);
    assert!(
        e.to_string().contains(
            "entry resources/liar.bin does not end at the 1000 bytes its directory declares"
        ),
        "{e}"
    );
    let folder = match &events[0] {
        UnpackEvent::Folder(p) => p.clone(),
        other => panic!("first event {other:?}"),
    };
    // Observed while it happened: every entry's bytes written, in all, stay within the limit,
    // and the liar's writing had begun (it was stopped, not skipped).
    let mut last = std::collections::BTreeMap::new();
    for ev in &events[1..] {
        if let UnpackEvent::Wrote { entry, bytes } = ev {
            last.insert(entry.clone(), *bytes);
        }
    }
    let total: u64 = last.values().sum();
    assert!(
        total <= limit,
        "{total} bytes written past the limit {limit}"
    );
    assert!(
        last.get("resources/liar.bin")
            .is_some_and(|&b| b > 0 && b <= 1_000),
        "the liar is written up to its declared size and no further: {last:?}"
    );
    // And nothing is left once it is refused.
    assert!(!folder.exists(), "{} left behind", folder.display());
    let _ = std::fs::remove_dir_all(&d);
}

/// Issue 43: the Reference FMUs' CMake build packs `extra/` twice. A name given twice with
/// the same bytes is accepted (and unpacked once); with other bytes it is refused, naming
/// both entries.
#[test]
fn identical_duplicate_entries_are_accepted_and_differing_ones_named() {
    let d = tmp("duplicates");
    let mut same = archive(&[
        ("resources/a.bin", b"same bytes".to_vec(), false),
        ("resources/b.bin", b"same bytes".to_vec(), false),
    ]);
    rename(&mut same, "resources/b.bin", "resources/a.bin");
    let path = d.join("same.fmu");
    std::fs::write(&path, &same).unwrap();
    let unpacked = unpack_watched(&path, &Limits::default(), &mut |_| {})
        .unwrap_or_else(|e| panic!("identical duplicates refused: {e}"));
    assert_eq!(
        std::fs::read(unpacked.dir.join("resources/a.bin")).unwrap(),
        b"same bytes"
    );
    let mut other = archive(&[
        ("resources/a.bin", b"same bytes".to_vec(), false),
        ("resources/b.bin", b"SAME BYTES".to_vec(), false),
    ]);
    rename(&mut other, "resources/b.bin", "resources/a.bin");
    let (e, _) = watch(&d, "other.fmu", &other, &Limits::default());
    let e = e.to_string();
    assert!(
        e.contains("resources/a.bin (a second entry of that name): entries 3 and 4 of the archive hold different contents"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&d);
}
