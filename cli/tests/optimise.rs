//! `orca-opt optimise` as its users run it: results that do not depend on the thread count,
//! a resume after SIGKILL or Ctrl-C that gives the uninterrupted front, problem files with
//! scenarios and constraints, negative baselines that still mean "no worse than set0" at 1,
//! and an earlier result that is never overwritten without --force.

mod common;
use common::{
    bin, cli, cli_ok, dir as tmp, err, err as stderr, problem_with, run, words, OutputWithin,
};
use std::path::Path;
use std::process::Output;

fn optimise(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "optimise",
        "--algorithm",
        "nsga2",
        "--evals",
        "240",
        "--pop",
        "24",
        "--seed",
        "7",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let d = tmp("threads");
    let mut pareto = Vec::new();
    for threads in ["1", "2", "8"] {
        let out = d.join(threads);
        let o = optimise(&out, &["--threads", threads]);
        assert!(o.status.success(), "{}", stderr(&o));
        pareto.push((
            std::fs::read(out.join("pareto.csv")).unwrap(),
            std::fs::read(out.join("archive.csv")).unwrap(),
        ));
    }
    for (name, flags) in [
        ("iso1", ["--isolate", "--threads", "1"]),
        ("iso8", ["--isolate", "--threads", "8"]),
    ] {
        let out = d.join(name);
        let o = optimise(&out, &flags);
        assert!(o.status.success(), "{}", stderr(&o));
        pareto.push((
            std::fs::read(out.join("pareto.csv")).unwrap(),
            std::fs::read(out.join("archive.csv")).unwrap(),
        ));
    }
    for k in 1..pareto.len() {
        assert_eq!(
            pareto[0], pareto[k],
            "run {k} differs (threads 1, 2, 8; isolated 1, 8)"
        );
    }
    let text = String::from_utf8(pareto[0].0.clone()).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "damper.front.d1,damper.front.d2,damper.front.d3,damper.front.d4,damper.rear.d1,damper.rear.d2,damper.rear.d3,damper.rear.d4,w1,w2,objective.peak_pitch,objective.peak_az"
    );
    let summary: serde_json::Value = common::json(&d.join("1").join("summary.json"));
    assert_eq!(summary["evaluations"], 240);
    assert!(summary["hypervolume"].as_f64().unwrap() > 0.0);
    assert!(summary["set1"]["w"][0].as_f64().unwrap() < 1.0);
}

#[test]
fn resume_after_sigkill_gives_the_same_front() {
    let d = tmp("kill");
    let reference = d.join("reference");
    let args = "--evals 1200 --pop 40 --threads 1 --seed 3";
    cli_ok(
        &format!("optimise --algorithm nsga2 --out {{}} {args}"),
        &[&reference],
    );
    let expected = std::fs::read(reference.join("pareto.csv")).unwrap();
    // 1200 evaluations of 40 are 30 generations: the run kills itself with SIGKILL in
    // generation k + 1, once its designs are evaluated and before they are recorded (a test
    // hook: the moment does not depend on the machine's speed), then it is resumed.
    for k in [1u64, 3, 6, 10, 15, 21] {
        let out = d.join(format!("gen{k}"));
        std::fs::create_dir_all(&out).unwrap();
        // The killed run cannot remove its unpacked FMU: it goes in a temporary folder
        // inside this test's, which is removed when the test passes.
        let private_tmp = d.join(format!("tmp{k}"));
        std::fs::create_dir_all(&private_tmp).unwrap();
        let o = bin()
            .args(words(
                &format!("optimise --algorithm nsga2 --out {{}} {args}"),
                &[&out],
            ))
            .env("TMPDIR", &private_tmp)
            .env("ORCA_OPT_TEST_KILL_IN_GENERATION", (k + 1).to_string())
            .output_within();
        let checkpoint = out.join("checkpoint.bin");
        assert_eq!(
            std::os::unix::process::ExitStatusExt::signal(&o.status),
            Some(9),
            "generation {k}: the run must have been killed, not have finished: {}",
            stderr(&o)
        );
        let saved = orca_optimiser::run::read_checkpoint(&checkpoint).unwrap();
        assert_eq!(saved.generation, k);
        assert_eq!(saved.evaluations, 40 * k);
        let resumed = cli(
            &format!("optimise --algorithm nsga2 --resume --out {{}} {args}"),
            &[&out],
        );
        assert!(resumed.status.success(), "{}", stderr(&resumed));
        let said = format!(
            "resuming after {} evaluations (generation {}); {} remaining",
            saved.evaluations,
            saved.generation,
            1200 - saved.evaluations
        );
        assert!(
            stderr(&resumed).contains(&said),
            "generation {k}: expected {said:?} in {}",
            stderr(&resumed)
        );
        let summary: serde_json::Value = common::json(&out.join("summary.json"));
        assert_eq!(summary["evaluations"], 1200);
        assert_eq!(
            std::fs::read(out.join("pareto.csv")).unwrap(),
            expected,
            "killed after generation {k}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// docs/reliability.md: a kill during the checkpoint's write loses nothing (issue 42 item 18:
/// this kill was described, never made). The run kills itself halfway through writing
/// generation 7's checkpoint: the temporary file holds half of it, `checkpoint.bin` is still
/// generation 6's and reads back, and the resumed run ends with the uninterrupted run's
/// front, byte for byte.
#[test]
fn a_kill_during_the_checkpoint_write_loses_nothing() {
    let d = tmp("kill-in-write");
    let args = "--evals 400 --pop 20 --threads 1 --seed 5";
    let reference = d.join("reference");
    cli_ok(
        &format!("optimise --algorithm nsga2 --out {{}} {args}"),
        &[&reference],
    );
    let out = d.join("killed");
    std::fs::create_dir_all(&out).unwrap();
    let private_tmp = d.join("tmp");
    std::fs::create_dir_all(&private_tmp).unwrap();
    let o = bin()
        .args(words(
            &format!("optimise --algorithm nsga2 --out {{}} {args}"),
            &[&out],
        ))
        .env("TMPDIR", &private_tmp)
        .env("ORCA_OPT_TEST_KILL_IN_CHECKPOINT_WRITE", "7")
        .output_within();
    assert_eq!(
        std::os::unix::process::ExitStatusExt::signal(&o.status),
        Some(9),
        "the run must have been killed: {}",
        stderr(&o)
    );
    let partial = out.join(".checkpoint.bin.tmp");
    assert!(partial.exists(), "no half-written checkpoint");
    assert!(
        orca_optimiser::run::read_checkpoint(&partial).is_err(),
        "half a checkpoint reads"
    );
    let saved = orca_optimiser::run::read_checkpoint(&out.join("checkpoint.bin")).unwrap();
    assert_eq!(saved.generation, 6);
    let resumed = cli(
        &format!("optimise --algorithm nsga2 --resume --out {{}} {args}"),
        &[&out],
    );
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    assert_eq!(
        std::fs::read(out.join("pareto.csv")).unwrap(),
        std::fs::read(reference.join("pareto.csv")).unwrap()
    );
    assert!(
        !partial.exists(),
        "the temporary file is left after the resumed run"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn problem_files_with_scenarios_and_constraints_run() {
    let d = tmp("problem");
    let example = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../optimiser/examples")
        .join("two-bumps.toml");
    cli_ok(
        "optimise --algorithm nsga2 --problem {} --evals 60 --pop 12 --out {}",
        &[&example, &d],
    );
    let pareto = std::fs::read_to_string(d.join("pareto.csv")).unwrap();
    // The constraint's quantity and margin follow the raw objectives.
    assert!(
        pareto.starts_with("damper.rear.d2,w1,w2,objective.peak_pitch,seat.az,constraint suspension.rear.stroke,margin suspension.rear.stroke\n"),
        "{pareto}"
    );
    assert!(pareto.lines().count() >= 2);
    // The margin is the rear stroke's minimum above the bound (-0.16 m), and every design on
    // the front meets it; the archive keeps the infeasible ones with negative margins.
    let check = |file: &str, first: usize| {
        let text = std::fs::read_to_string(d.join(file)).unwrap();
        let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
        let (v, m) = (
            col("constraint suspension.rear.stroke"),
            col("margin suspension.rear.stroke"),
        );
        let mut signs = [0, 0];
        for line in text.lines().skip(1) {
            let r: Vec<&str> = line.split(',').collect();
            assert_eq!(r.len(), header.len(), "{file}: {line}");
            let (v, m): (f64, f64) = (r[v].parse().unwrap(), r[m].parse().unwrap());
            assert!((m - (v + 0.16)).abs() <= 1e-12, "{file}: {v} {m}");
            signs[usize::from(m < 0.0)] += 1;
            if first == 0 {
                assert!(m >= 0.0, "{file}: a front design violates: {line}");
            }
        }
        signs
    };
    let front = check("pareto.csv", 0);
    let archive = check("archive.csv", 1);
    assert!(
        front[0] >= 1 && archive[0] >= front[0],
        "{front:?} {archive:?}"
    );
    let setups = std::fs::read_to_string(d.join("setups.csv")).unwrap();
    assert!(
        setups
            .lines()
            .next()
            .unwrap()
            .contains(",constraint suspension.rear.stroke [m],margin suspension.rear.stroke [m],"),
        "{setups}"
    );
    let report = std::fs::read_to_string(d.join("report.html")).unwrap();
    assert!(report.contains("Constraints: min of suspension.rear.stroke &gt;= -0.16"));
    let page = std::fs::read_to_string(d.join("setup-set0.html")).unwrap();
    assert!(
        page.contains(">Constraints</h2>") && page.contains("set0 margin"),
        "setup page"
    );
    cli_ok(
        "optimise --algorithm gamultiobj --valves 2 --evals 200 --pop 20 --out {}",
        &[&d.join("ga")],
    );
}

#[test]
fn a_negative_baseline_still_means_no_worse_than_set0_at_one() {
    // The rear stroke's minimum is negative (compression): w = 1 + (v - v0) / |v0|, so set0
    // has w = 1 and a shallower stroke (larger v) a larger, worse w... minimised, the search
    // looks for deeper strokes, as a plain "minimise the minimum" asks.
    let d = tmp("negative");
    let p = problem_with(
        &d,
        "neg.toml",
        "[[objective]]\nname = \"w1\"\noutput = \"suspension.rear.stroke\"\nreduce = \"min\"\n[[objective]]\nname = \"w2\"\noutput = \"objective.peak_pitch\"\n",
    );
    let out = d.join("o");
    let line = "optimise --algorithm nsga2 --problem {} --evals 36 --pop 12 --out {}";
    let s = common::optimised(line, &[&p, &out], &out);
    let v0 = s["baseline"]["raw"][0].as_f64().unwrap();
    assert!(v0 < 0.0);
    assert_eq!(s["set0"]["w"], serde_json::json!([1.0, 1.0]));
    let archive = std::fs::read_to_string(out.join("archive.csv")).unwrap();
    let mut saw_baseline = false;
    for line in archive.lines().skip(1) {
        let c: Vec<f64> = line
            .split(',')
            .take(7)
            .skip(2)
            .map(|v| v.parse().unwrap())
            .collect();
        // x, w1, w2, raw1, raw2
        let expect = c[3] / v0.abs() + 2.0;
        assert!((c[1] - expect).abs() < 1e-12, "{line}");
        assert!((c[1] - (1.0 + (c[3] - v0) / v0.abs())).abs() < 1e-12);
        saw_baseline |= c[0] == 1.0 && c[1] == 1.0;
    }
    assert!(saw_baseline, "set0 is evaluated with w1 = 1");
}

#[test]
fn an_earlier_result_is_kept_and_force_overwrites() {
    let d = tmp("twice");
    let out = d.join("out");
    let args = "optimise --algorithm nsga2 --evals 40 --pop 20 --out {}";
    assert!(cli(args, &[&out]).status.success());
    let first = std::fs::read(out.join("summary.json")).unwrap();
    let o = cli_ok(&format!("{args} --seed 2"), &[&out]);
    assert!(
        err(&o).contains("holds an earlier result; writing this run to"),
        "{}",
        err(&o)
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("out-2"));
    assert_eq!(
        std::fs::read(out.join("summary.json")).unwrap(),
        first,
        "kept"
    );
    let second: serde_json::Value = common::json(&d.join("out-2").join("summary.json"));
    assert_eq!(second["seed"], 2);
    let o = cli(&format!("{args} --seed 3 --force"), &[&out]);
    assert!(o.status.success());
    let forced: serde_json::Value = common::json(&out.join("summary.json"));
    assert_eq!(forced["seed"], 3);
    assert!(!d.join("out-3").exists());
}

#[test]
fn ctrl_c_keeps_the_front_and_resume_finishes_the_run() {
    let d = tmp("sigint");
    let reference = d.join("reference");
    let common = ["--pop", "40", "--seed", "5", "--threads", "1"];
    let o = run(&[
        &[
            "optimise",
            "--algorithm",
            "nsga2",
            "--evals",
            "1200",
            "--out",
            reference.to_str().unwrap(),
        ][..],
        &common,
    ]
    .concat());
    assert!(o.status.success());
    // SIGINT, as Ctrl-C sends it, once generation 3's checkpoint is written (a test hook:
    // the moment does not depend on the machine's speed).
    let out = d.join("run");
    let o = bin()
        .args([
            "optimise",
            "--algorithm",
            "nsga2",
            "--evals",
            "6000",
            "--out",
            out.to_str().unwrap(),
        ])
        .args(common)
        .env("ORCA_OPT_TEST_SIGINT_AFTER_GENERATION", "3")
        .output_within();
    let checkpoint = out.join("checkpoint.bin");
    assert_eq!(o.status.code(), Some(130), "{}", err(&o));
    let e = err(&o);
    assert!(
        e.contains("interrupted after generation") && e.contains("continue with --resume"),
        "{e}"
    );
    let saved = orca_optimiser::run::read_checkpoint(&checkpoint).unwrap();
    assert!(saved.evaluations < 1200, "stopped early");
    // The front found so far is written, consistent with the checkpoint.
    let s: serde_json::Value = common::json(&out.join("summary.json"));
    assert_eq!(s["evaluations"], saved.evaluations);
    assert!(out.join("pareto.csv").exists() && out.join("report.html").exists());
    // Resume with a smaller budget (still above what was spent): the same front as an
    // uninterrupted 1,200-evaluation run.
    let o = run(&[
        &[
            "optimise",
            "--algorithm",
            "nsga2",
            "--resume",
            "--evals",
            "1200",
            "--out",
            out.to_str().unwrap(),
        ][..],
        &common,
    ]
    .concat());
    assert!(o.status.success(), "{}", err(&o));
    assert!(err(&o).contains(&format!("resuming after {} evaluations", saved.evaluations)));
    assert_eq!(
        std::fs::read(out.join("pareto.csv")).unwrap(),
        std::fs::read(reference.join("pareto.csv")).unwrap()
    );
}
