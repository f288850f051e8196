//! The importer against hostile input: a seeded random-mutation fuzzer over model-description
//! bytes (95,000 cases, FMI 2.0 and 3.0) and over the bytes of a whole `.fmu` archive (5,000
//! cases): no panic; the slowest case is reported, never asserted, so that a slow machine
//! does not fail it. The named tricks (deep nesting, entities, invalid UTF-8, an oversized
//! description) are refused by orca-opt's `info` in its own tests.

use fmi_import::testing::{oscillator_fmu, Mutator, OSCILLATOR_FMI2_XML, OSCILLATOR_FMI3_XML};
use fmi_import::{unpack, FmiVersion, ModelDescription};
use std::io::Write;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

#[test]
fn mutated_model_descriptions_and_archives_never_panic() {
    let mut rng = Mutator::new(16);
    let mut slowest = Duration::ZERO;
    let mut refused = 0;
    for case in 0..95_000 {
        let base = if case % 2 == 0 {
            OSCILLATOR_FMI2_XML
        } else {
            OSCILLATOR_FMI3_XML
        };
        let bytes = rng.mutate(base.as_bytes());
        let text = String::from_utf8_lossy(&bytes);
        let t = Instant::now();
        let r = catch_unwind(AssertUnwindSafe(|| ModelDescription::parse(&text)));
        slowest = slowest.max(t.elapsed());
        match r {
            Ok(Err(_)) => refused += 1,
            Ok(Ok(_)) => {}
            Err(_) => panic!("case {case} panicked: {text}"),
        }
    }
    assert!(refused > 50_000, "{refused} refused");
    // Whole archives: the oscillator FMU's bytes, mutated, opened as an FMU.
    let fmu = std::fs::read(oscillator_fmu(FmiVersion::V2).unwrap()).unwrap();
    let path = std::env::temp_dir().join(format!("fmi-import-fuzz-{}.fmu", std::process::id()));
    for case in 0..5_000 {
        let bytes = rng.mutate(&fmu);
        std::fs::File::create(&path)
            .unwrap()
            .write_all(&bytes)
            .unwrap();
        let t = Instant::now();
        let r = catch_unwind(AssertUnwindSafe(|| unpack(&path).map(|u| u.dir.clone())));
        slowest = slowest.max(t.elapsed());
        assert!(r.is_ok(), "archive case {case} panicked");
    }
    let _ = std::fs::remove_file(&path);
    eprintln!("100000 cases; slowest {slowest:?}");
}
