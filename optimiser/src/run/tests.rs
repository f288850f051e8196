//! The run driver's checkpoint checks, against a test problem.

use super::{
    decode_checkpoint, load_checkpoint, save_checkpoint, Driver, RunSettings, RunState, HEADER,
    MAGIC,
};
use crate::problem::test_problems::{Benchmark, TestProblem};

/// A checkpoint whose CRC is right is still checked after decoding (issue 43: of 60
/// mutated checkpoints with the CRC recomputed, 38 resumed, nine putting designs such as
/// 2.08e303 into archive.csv; trailing bytes were accepted).
#[test]
fn a_decoded_checkpoint_is_checked_against_the_problem() {
    let problem = Benchmark::new(TestProblem::Zdt1);
    let settings = RunSettings {
        algorithm: "nsga2".into(),
        evaluations: 60,
        population: 20,
        seed: 1,
        reference: vec![1.1, 1.1],
        operators: Default::default(),
        partitions: None,
    };
    let d = std::env::temp_dir().join(format!("orca-ckpt-unit-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let path = d.join("checkpoint.bin");
    let done = Driver::new(&problem, settings.clone(), None, 1)
        .unwrap()
        .checkpointed(&path)
        .run(&mut |_| {})
        .unwrap();
    assert!(load_checkpoint(&path, &problem, &settings).is_ok());
    let refused = |state: &RunState| -> String {
        save_checkpoint(&path, state).unwrap();
        format!(
            "{:#}",
            load_checkpoint(&path, &problem, &settings).unwrap_err()
        )
    };
    let mut far = done.state.clone();
    far.history[7].x[0] = 2.08e303;
    let e = refused(&far);
    assert!(
        e.contains("design 7 of its history has x1 = 2.08e303, outside its bounds [0, 1]"),
        "{e}"
    );
    let mut short = done.state.clone();
    short.history[3].x.pop();
    assert!(refused(&short).contains("has 29 values and 2 objectives, the problem 30 and 2"));
    let mut count = done.state.clone();
    count.evaluations += 5;
    assert!(refused(&count).contains("it counts 65 evaluations but holds 60 designs"));
    let mut nan = done.state.clone();
    nan.history[0].f[1] = f64::NAN;
    assert!(refused(&nan).contains("a NaN objective"));
    // Trailing bytes after a valid payload (its CRC recomputed over both).
    save_checkpoint(&path, &done.state).unwrap();
    let mut bytes = std::fs::read(&path).unwrap();
    bytes.extend_from_slice(&[0, 1, 2]);
    let crc = crc32fast::hash(&bytes[HEADER..]);
    bytes[MAGIC.len() + 4..MAGIC.len() + 8].copy_from_slice(&crc.to_le_bytes());
    let e = format!("{:#}", decode_checkpoint(&bytes).unwrap_err());
    assert!(e.contains("3 bytes follow the run state"), "{e}");
    std::fs::remove_dir_all(&d).unwrap();
}
