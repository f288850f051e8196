//! FMUs whose binaries misbehave for some designs (fmi2DoStep returning fmi2Error, NaN
//! outputs with fmi2OK, a process abort, a step that never returns), built here from a tiny
//! C FMU: each bad design is a failed evaluation that the run reports and survives, with
//! worker-process isolation and a per-evaluation timeout where the FMU kills or blocks its
//! process.

use std::path::Path;

mod common;
use common::OutputWithin;

use common::{build, dir, words, PROBLEM};

fn optimise(fmu: &Path, d: &Path, extra: &[&str]) -> (std::process::Output, serde_json::Value) {
    optimise_in(fmu, d, extra, &std::env::temp_dir())
}

/// `optimise` with `tmp` as the temporary folder of orca-opt and its worker processes.
fn optimise_in(
    fmu: &Path,
    d: &Path,
    extra: &[&str],
    tmp: &Path,
) -> (std::process::Output, serde_json::Value) {
    let problem = d.join("tiny.toml");
    std::fs::write(&problem, PROBLEM).unwrap();
    let out = d.join("out");
    let o = common::bin()
        .env("TMPDIR", tmp)
        .args(words(
            "optimise --algorithm nsga2 --fmu {} --problem {} --evals 40 --pop 8 --threads 2 --out {}",
            &[&fmu, &problem, &out],
        ))
        .args(extra)
        .output_within();
    let summary = std::fs::read(out.join("summary.json"))
        .ok()
        .and_then(|b| serde_json::from_slice(&b).ok())
        .unwrap_or(serde_json::Value::Null);
    (o, summary)
}

fn check_survived(mode: u32, extra: &[&str], needle: &str) {
    let d = dir(&format!("{mode}{}", extra.join("")));
    let fmu = build(mode, &d);
    let (o, summary) = optimise(&fmu, &d, extra);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "mode {mode}: {err}");
    let failures = summary["failures"].as_u64().unwrap();
    assert!(
        failures > 0 && failures < 40,
        "mode {mode}: {failures} failures"
    );
    assert_eq!(summary["evaluations"], 40);
    // Exactly the designs with x > 0.7 fail, each for the expected reason: a good design
    // never fails (no timeout trips on a slow machine), a bad one never passes.
    let archive = std::fs::read_to_string(d.join("out/archive.csv")).unwrap();
    let mut failed = 0;
    for line in archive.lines().skip(1) {
        // id,feasible,x,w1,w2,f1,f2,violation,failure
        let cells: Vec<&str> = line.splitn(9, ',').collect();
        let x: f64 = cells[2].parse().unwrap();
        let failure = cells[8];
        if x > 0.7 {
            failed += 1;
            assert!(
                failure.contains(needle),
                "mode {mode}: design {x} failed with {failure:?}, expected {needle:?}"
            );
        } else {
            assert!(
                failure.is_empty(),
                "mode {mode}: good design {x} failed: {failure}"
            );
        }
    }
    assert_eq!(failed, failures, "mode {mode}: failures in archive.csv");
    // The front only holds designs that ran: x <= 0.7.
    let pareto = std::fs::read_to_string(d.join("out/pareto.csv")).unwrap();
    for line in pareto.lines().skip(1) {
        let x: f64 = line.split(',').next().unwrap().parse().unwrap();
        assert!(x <= 0.7, "mode {mode}: failed design {x} on the front");
    }
}

#[test]
fn a_step_error_is_a_failed_evaluation() {
    check_survived(1, &[], "fmi2DoStep returned Error");
    check_survived(1, &["--no-isolate"], "fmi2DoStep returned Error");
}

#[test]
fn nan_outputs_are_a_failed_evaluation() {
    check_survived(2, &[], "is NaN");
    check_survived(2, &["--no-isolate"], "is NaN");
}

#[test]
fn an_aborting_fmu_costs_one_evaluation() {
    check_survived(3, &[], "crashed the worker process");
}

#[test]
fn a_hanging_fmu_costs_one_evaluation() {
    // The only test whose timeout must trip: 2 s per evaluation, which a good design of the
    // tiny FMU (microseconds) stays below by five orders of magnitude; a worker's start (which
    // unpacks the FMU, and can be slow on a loaded machine) is not an evaluation and gets at
    // least isolate::START_ALLOWANCE (60 s).
    check_survived(4, &["--timeout", "2"], "did not finish within 2.0 s");
}

#[test]
fn isolated_runs_leave_no_unpacked_copies_behind() {
    // Worker processes are killed at the end of a run, on a timeout and after a crash, so
    // they cannot remove the FMU they unpacked: the parent does. With a private temporary
    // folder, nothing of orca-opt's or its workers' may remain in it afterwards.
    for (mode, extra) in [(0, &[][..]), (3, &[][..]), (4, &["--timeout", "2"][..])] {
        let d = dir(&format!("clean{mode}"));
        let fmu = build(mode, &d);
        let tmp = d.join("tmp");
        std::fs::create_dir_all(&tmp).unwrap();
        let (o, summary) = optimise_in(&fmu, &d, extra, &tmp);
        assert!(
            o.status.success(),
            "mode {mode}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert_eq!(summary["evaluations"], 40, "mode {mode}");
        let left: Vec<_> = std::fs::read_dir(&tmp)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert!(
            left.is_empty(),
            "mode {mode}: left in the temporary folder: {left:?}"
        );
    }
}

#[test]
fn a_good_tiny_fmu_gives_its_known_front() {
    let d = dir("good");
    let fmu = build(0, &d);
    let (o, summary) = optimise(&fmu, &d, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(summary["failures"], 0);
    // Every x is Pareto-optimal for (x, 1 - sqrt(x)): the front is the curve itself.
    let pareto = std::fs::read_to_string(d.join("out/pareto.csv")).unwrap();
    for line in pareto.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        assert!((v[2] - (1.0 - v[0].sqrt())).abs() < 1e-12 && v[1] == v[0]);
    }
    assert!(pareto.lines().count() > 10);
}

#[repr(C)]
struct RLimit {
    cur: u64,
    max: u64,
}

extern "C" {
    fn setrlimit(resource: i32, rlim: *const RLimit) -> i32;
    fn signal(sig: i32, handler: usize) -> usize;
}

const RLIMIT_FSIZE: i32 = 1;
const SIGXFSZ: i32 = 25;
const SIG_IGN: usize = 1;

#[test]
fn a_full_disk_is_a_clear_error_and_the_last_checkpoint_survives() {
    use std::os::unix::process::CommandExt;
    let d = dir("full");
    let (fmu, problem) = common::tiny(0, &d);
    let args = words(
        "optimise --algorithm nsga2 --fmu {} --problem {} --evals 3000 --pop 30 --threads 1 --seed 5",
        &[&fmu, &problem],
    );
    let run = |extra: &[&str]| common::bin().args(&args).args(extra).output_within();
    let reference = d.join("reference");
    assert!(run(&["--out", reference.to_str().unwrap()])
        .status
        .success());
    let out = d.join("limited");
    let mut cmd = common::bin();
    cmd.args(&args).args(["--out", out.to_str().unwrap()]);
    // Files may not grow beyond 60 kB: the checkpoint outgrows that part-way through the run,
    // exactly as on a full disk (the write fails with EFBIG instead of ENOSPC).
    unsafe {
        cmd.pre_exec(|| {
            signal(SIGXFSZ, SIG_IGN);
            let lim = RLimit {
                cur: 60_000,
                max: 60_000,
            };
            if setrlimit(RLIMIT_FSIZE, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let o = cmd.output_within();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(4), "{err}");
    assert!(
        err.starts_with("error: writing results failed") && err.contains("File too large"),
        "{err}"
    );
    let checkpoint = out.join("checkpoint.bin");
    assert!(checkpoint.exists(), "the last good checkpoint must survive");
    let size = std::fs::metadata(&checkpoint).unwrap().len();
    assert!(
        size > 10_000 && size <= 60_000,
        "checkpoint of {size} bytes"
    );
    let saved = orca_optimiser::run::read_checkpoint(&checkpoint).unwrap();
    assert!(saved.evaluations > 0 && saved.evaluations < 3000);
    let o = run(&["--resume", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    common::assert_resumed(&String::from_utf8_lossy(&o.stderr), &saved, 3000);
    assert_eq!(
        std::fs::read(out.join("pareto.csv")).unwrap(),
        std::fs::read(reference.join("pareto.csv")).unwrap()
    );
}
