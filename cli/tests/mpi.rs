//! Distributed evaluation over MPI (built with `--features mpi`, run under MPICH's
//! `mpiexec.mpich -iface lo`): the results of 3 ranks and of 1 rank are byte-identical to a
//! single-process run; a crashing FMU under isolation costs failed evaluations, not the job;
//! a lost rank aborts the job with MPICH's report, and `--resume` from the last checkpoint
//! finishes with the same front as an uninterrupted run.
#![cfg(feature = "mpi")]

mod common;
use common::{words, OutputWithin};
use std::ffi::{OsStr, OsString};

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn opt() -> &'static str {
    env!("CARGO_BIN_EXE_orca-opt")
}

fn mpiexec(n: u32, args: &[impl AsRef<OsStr>]) -> Output {
    Command::new("mpiexec.mpich")
        .args(["-iface", "lo", "-n", &n.to_string(), opt()])
        .args(args)
        .output_within()
}

fn single(args: &[impl AsRef<OsStr>]) -> Output {
    Command::new(opt()).args(args).output_within()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The single-process run of `args` in `d`/single, which must succeed; its folder.
fn single_run(d: &Path, args: &[OsString]) -> PathBuf {
    let reference = d.join("single");
    assert!(single(&with_out(args, &reference)).status.success());
    reference
}

fn with_out(args: &[OsString], out: &Path) -> Vec<OsString> {
    let mut v = args.to_vec();
    v.extend(["--out".into(), out.into()]);
    v
}

#[test]
fn ranks_give_the_single_process_result() {
    let d = common::dir("mpi-same");
    // NSGA-II, auto with a given cost ratio (the surrogate's iterations among the
    // generations), and the default.
    for (name, line) in [
        (
            "nsga2",
            "optimise --algorithm nsga2 --evals 500 --pop 25 --seed 4 --threads 2",
        ),
        (
            "auto",
            "optimise --evals 200 --pop 20 --seed 4 --threads 2 --cost-ratio 256",
        ),
        // The default search as a user runs it: its cost ratio is the problem's, never
        // timed, so ranks and one process take the same decisions (issue 42 item 1).
        (
            "default",
            "optimise --evals 200 --pop 20 --seed 4 --threads 2",
        ),
    ] {
        let d = d.join(name);
        std::fs::create_dir_all(&d).unwrap();
        let args = words(line, &[]);
        let reference = single_run(&d, &args);
        for n in [3, 1] {
            let out = d.join(format!("ranks{n}"));
            let mut a = with_out(&args, &out);
            a.push("--mpi".into());
            let o = mpiexec(n, &a);
            assert!(
                o.status.success(),
                "{n} ranks: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            assert_eq!(
                read(&out.join("pareto.csv")),
                read(&reference.join("pareto.csv")),
                "{name}, {n} ranks"
            );
            assert_eq!(
                read(&out.join("archive.csv")),
                read(&reference.join("archive.csv")),
                "{name}, {n} ranks"
            );
        }
    }
}

#[test]
fn ranks_share_the_samples_of_a_robust_problem() {
    // 8 speeds per design: the ranks get (design, sample) pairs and give the single-process
    // result, with the design put together from its samples in order.
    let d = common::dir("mpi-robust");
    let problem =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/robust-hopa.toml");
    let args = words(
        "optimise --algorithm nsga2 --problem {} --evals 120 --pop 20 --seed 4 --threads 1",
        &[&problem],
    );
    let reference = single_run(&d, &args);
    let out = d.join("ranks3");
    let mut a = with_out(&args, &out);
    a.push("--mpi".into());
    let o = mpiexec(3, &a);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["pareto.csv", "archive.csv"] {
        assert_eq!(read(&out.join(f)), read(&reference.join(f)), "{f}");
    }
}

#[test]
fn a_crashing_fmu_costs_evaluations_not_the_job() {
    let d = common::dir("mpi-crash");
    let (fmu, problem) = common::tiny(3, &d);
    let out = d.join("out");
    let o = mpiexec(
        3,
        &words(
            "optimise --algorithm nsga2 --mpi --fmu {} --problem {} --evals 40 --pop 8 --threads 1 --out {}",
            &[&fmu, &problem, &out],
        ),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_slice(&read(&out.join("summary.json"))).unwrap();
    let failures = summary["failures"].as_u64().unwrap();
    assert!(failures > 0 && failures < 40, "{failures}");
    assert!(String::from_utf8_lossy(&read(&out.join("archive.csv")))
        .contains("crashed the worker process"));
}

/// PIDs of the processes of rank `rank` of a job writing to `out`.
fn rank_pids(rank: u32, out: &Path) -> Vec<i32> {
    let mut pids = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(pid) = e.file_name().to_string_lossy().parse::<i32>() else {
            continue;
        };
        let cmd = std::fs::read(e.path().join("cmdline")).unwrap_or_default();
        let env = std::fs::read(e.path().join("environ")).unwrap_or_default();
        let has = |hay: &[u8], needle: &[u8]| hay.split(|b| *b == 0).any(|part| part == needle);
        let cmd_s = String::from_utf8_lossy(&cmd);
        if cmd_s.contains("orca-opt")
            && cmd_s.contains(out.to_str().unwrap())
            && has(&env, format!("PMI_RANK={rank}").as_bytes())
        {
            pids.push(pid);
        }
    }
    pids
}

extern "C" {
    fn kill(pid: i32, sig: i32) -> i32;
}

#[test]
fn a_lost_rank_aborts_the_job_and_resume_finishes_it() {
    let d = common::dir("mpi-lost");
    let args = words(
        "optimise --algorithm nsga2 --evals 3000 --pop 40 --seed 6 --threads 1",
        &[],
    );
    let reference = single_run(&d, &args);
    let out: PathBuf = d.join("job");
    let mut a = with_out(&args, &out);
    a.push("--mpi".into());
    // The leader holds the run after generation 3's checkpoint, so the job cannot end
    // before the kill whatever the machine's speed.
    let job = Command::new("mpiexec.mpich")
        .args(["-iface", "lo", "-n", "3", opt()])
        .args(&a)
        .env("ORCA_OPT_TEST_PAUSE_AFTER_GENERATION", "3")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    // Kill when the checkpoint reports generation 3 of 75.
    let checkpoint = out.join("checkpoint.bin");
    while orca_optimiser::run::read_checkpoint(&checkpoint).map_or(0, |s| s.generation) < 3 {
        assert!(
            t0.elapsed().as_secs() < 120,
            "no checkpoint of generation 3"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let victims = rank_pids(1, &out);
    assert!(!victims.is_empty(), "rank 1 not found");
    for p in victims {
        unsafe { kill(p, 9) };
    }
    let o = common::wait_within(job, common::DEADLINE);
    assert!(
        !o.status.success(),
        "the job must abort when a rank is lost"
    );
    let text =
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr);
    assert!(text.contains("BAD TERMINATION"), "{text}");
    let saved = orca_optimiser::run::read_checkpoint(&checkpoint).unwrap();
    assert_eq!(saved.generation, 3);
    assert!(saved.evaluations >= 120 && saved.evaluations < 3000);
    let r = single(&[&args[..], &words("--resume --out {}", &[&out])].concat());
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    common::assert_resumed(&String::from_utf8_lossy(&r.stderr), &saved, 3000);
    assert_eq!(
        read(&out.join("pareto.csv")),
        read(&reference.join("pareto.csv"))
    );
}
