//! The command line as a new user meets it: flags with impossible values name the flag and
//! the reason, objectives must be results of the simulation, --set respects the variable's
//! range, --problem conflicts with the paper-scenario flags, an earlier result is never
//! overwritten silently, Ctrl-C keeps what was found, and negative baselines normalise by a
//! documented rule.

mod common;
use common::{bin, cli, cli_ok, dir as tmp, err, run, OutputWithin};
use std::path::Path;
use std::process::Output;

fn assert_usage(o: &Output, needles: &[&str]) {
    let e = err(o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.starts_with("error: "), "{e}");
    for n in needles {
        assert!(e.contains(n), "stderr lacks {n:?}: {e}");
    }
    assert!(!e.contains("panicked"));
}

#[test]
fn impossible_values_name_the_flag_and_the_reason() {
    let d = tmp("flags");
    let out = d.to_str().unwrap();
    for (line, needles) in [
        (
            "simulate --step -0.001",
            &["--step", "must be a positive number of seconds, got -0.001"][..],
        ),
        (
            "simulate --stop -1",
            &["--stop", "must be a positive number of seconds, got -1"][..],
        ),
        (
            "optimise --algorithm nsga2 --seed -1",
            &["--seed", "must be a whole number >= 0, got -1"][..],
        ),
        (
            "optimise --algorithm nsga2 --step 0",
            &["--step", "must be a positive number of seconds, got 0"][..],
        ),
        (
            "optimise --algorithm nsga2 --timeout -3",
            &["--timeout", "must be a positive number of seconds"][..],
        ),
    ] {
        assert_usage(&cli(&format!("{line} --out {{}}"), &[&out]), needles);
    }
    // --set outside the variable's declared range: exit 2 with the range.
    assert_usage(
        &cli("simulate --set damper.front.d4=25 --out {}", &[&out]),
        &["--set damper.front.d4=25: outside the variable's range [0.05, 20]"],
    );
    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/two-bumps.toml");
    assert_usage(
        &cli(
            "optimise --algorithm nsga2 --problem {} --scenario wavy --out {}",
            &[&example, &out],
        ),
        &["--problem conflicts with --scenario and --valves"],
    );
    assert_usage(
        &cli("sensitivity --seed x --out {}", &[&out]),
        &["--seed", "must be a whole number >= 0"],
    );
}

fn problem_with(d: &Path, name: &str, objectives: &str) -> String {
    let p = d.join(name);
    std::fs::write(
        &p,
        format!(
            "[[design]]\nname = \"damper.rear.d2\"\nlower = 0.5\nupper = 1.5\nbaseline = 1.0\n[[scenario]]\nname = \"hopa\"\nstop = 1.6\nset = {{ \"road.profile\" = 1 }}\n{objectives}"
        ),
    )
    .unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn objectives_must_be_results_and_distinct() {
    let d = tmp("objectives");
    let out = d.join("o");
    let out = out.to_str().unwrap();
    let obj = |name: &str, output: &str, extra: &str| {
        format!("[[objective]]\nname = \"{name}\"\noutput = \"{output}\"\n{extra}")
    };
    let max_abs = "reduce = \"max_abs\"\n";
    for (file, objectives, needle) in [
        (
            "param.toml",
            obj("a", "damper.rear.d2", "") + &obj("b", "seat.az", max_abs),
            "\"damper.rear.d2\" is a parameter, not a result of the simulation",
        ),
        (
            "input.toml",
            obj("a", "driver.torque_front", "") + &obj("b", "seat.az", max_abs),
            "\"driver.torque_front\" is an input, not a result of the simulation",
        ),
        (
            "twice.toml",
            obj("a", "seat.az", max_abs) + &obj("b", "seat.az", max_abs),
            "objectives \"a\" and \"b\" are the same criterion",
        ),
        (
            "name.toml",
            obj("a", "seat.az", max_abs) + &obj("a", "objective.peak_pitch", ""),
            "two objectives are named \"a\"",
        ),
    ] {
        let p = problem_with(&d, file, &objectives);
        assert_usage(
            &cli(
                "optimise --algorithm nsga2 --problem {} --out {}",
                &[&p, &out],
            ),
            &[needle],
        );
    }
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

#[test]
fn info_describes_the_fmu_as_its_model_description_does() {
    let o = cli_ok("info", &[]);
    let text = String::from_utf8_lossy(&o.stdout);
    let guid = orca_optimiser::orca::embedded::guid().unwrap();
    assert!(text.contains(&format!("GUID             {guid}")), "{text}");
    assert!(text.contains("platforms        linux64"));
    assert!(text.contains("default run      start 0 s, stop 1.6 s, tolerance 1e-6, step 1e-3 s"));
    let line = text
        .lines()
        .find(|l| l.starts_with("damper.front.d4 "))
        .unwrap();
    for field in ["parameter", "fixed", "Real", "1", "0.05", "20"] {
        assert!(line.split_whitespace().any(|w| w == field), "{line}");
    }
    let o = cli("info --json", &[]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // Against the checked-in modelDescription.xml, read here as text.
    let xml = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/modelDescription.xml"),
    )
    .unwrap();
    let vars = doc["variables"].as_array().unwrap();
    assert_eq!(vars.len(), xml.matches("<ScalarVariable ").count());
    let pitch = vars.iter().find(|v| v["name"] == "body.pitch").unwrap();
    assert_eq!(pitch["unit"], "rad");
    assert_eq!(pitch["display_unit"], "deg");
    assert_eq!(pitch["causality"], "output");
    assert_eq!(doc["guid"], guid);
    assert_eq!(doc["fmi_version"], "2.0");
}

#[test]
fn simulate_takes_a_design_from_the_optimiser_and_overlays_set0() {
    let d = tmp("design");
    let out = d.join("opt");
    cli_ok(
        "optimise --algorithm nsga2 --evals 80 --pop 20 --out {}",
        &[&out],
    );
    let s: serde_json::Value = common::json(&out.join("summary.json"));
    let peak = |o: &Output| common::printed(o, "objective.peak_pitch");
    let spec = format!("{}:set1", out.join("summary.json").display());
    let sim = d.join("sim");
    let o = cli_ok("simulate --design {} --out {}", &[&spec, &sim]);
    // The optimiser's raw value of set1 (one communication step) is what a 1 ms simulation
    // of the same parameters reports.
    let expect = s["set1"]["raw"][0].as_f64().unwrap();
    assert!(
        (peak(&o) - expect).abs() <= 1e-9 * expect,
        "{} vs {expect}",
        peak(&o)
    );
    assert!(sim.join("timeseries-set0.csv").exists());
    let svg = std::fs::read_to_string(sim.join("pitch.svg")).unwrap();
    assert!(svg.contains("body.pitch (set1)") && svg.contains("body.pitch (set0)"));
    // A Pareto row by number: its w1 is the simulated peak over set0's.
    let pareto = std::fs::read_to_string(out.join("pareto.csv")).unwrap();
    let row2: Vec<f64> = pareto
        .lines()
        .nth(2)
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    let spec = format!("{}:2", out.join("pareto.csv").display());
    let o = cli_ok("simulate --design {} --out {}", &[&spec, &d.join("row")]);
    let base = s["baseline"]["raw"][0].as_f64().unwrap();
    assert!((peak(&o) / base - row2[8]).abs() < 1e-9, "w1 of row 2");
    assert_usage(
        &cli(
            "simulate --design {} --out {}",
            &[&format!("{}:set7", out.join("summary.json").display()), &d],
        ),
        &["has no design \"set7\" (it has: knee, set0, set1, set2)"],
    );
    assert_usage(
        &cli(
            "simulate --design {} --out {}",
            &[&format!("{}:0", out.join("pareto.csv").display()), &d],
        ),
        &["ROW must be a row number from 1, got 0"],
    );
}

/// Standard output closed by its reader (`orca-opt info | head -2`): the command stops
/// quietly with the status of a tool stopped by SIGPIPE, without a panic message or the
/// "internal error" line (issue 42 item 3: it printed "panicked at ... Broken pipe").
#[test]
fn a_closed_standard_output_ends_the_command_quietly() {
    let d = tmp("closed-pipe");
    let sim = d.join("sim");
    for args in [
        vec!["info".to_string()],
        vec![
            "simulate".into(),
            "--scenario".into(),
            "hopa".into(),
            "--out".into(),
            sim.to_str().unwrap().into(),
        ],
    ] {
        let mut child = bin()
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away before the command prints its first line.
        drop(child.stdout.take());
        let o = common::wait_within(child, std::time::Duration::from_secs(120));
        let e = err(&o);
        assert_eq!(o.status.code(), Some(141), "{args:?}: {e}");
        assert!(
            !e.contains("panicked") && !e.contains("internal error"),
            "{args:?}: {e}"
        );
    }
}

/// Input files are hostile until read (issue 43): a FIFO, /dev/zero and a file over
/// --max-input are refused at once, naming the file and the limit, never read or waited on.
#[test]
fn input_files_that_are_not_regular_or_too_large_are_refused_at_once() {
    let d = tmp("hostile-input");
    let fifo = d.join("log.fifo");
    let set = d.join("set.ssv");
    for f in [&fifo, &set] {
        let c = std::ffi::CString::new(f.to_str().unwrap()).unwrap();
        // SAFETY: mkfifo(3) with a valid path and mode.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    }
    let big = d.join("big.toml");
    std::fs::write(&big, "title = \"x\"\n".repeat(100)).unwrap();
    for (args, needle) in [
        (
            vec!["optimise", "--problem", fifo.to_str().unwrap()],
            "is not a regular file",
        ),
        (
            vec!["optimise", "--problem", "/dev/zero"],
            "is not a regular file",
        ),
        (
            vec![
                "--max-input",
                "100",
                "optimise",
                "--problem",
                big.to_str().unwrap(),
            ],
            "1200 bytes, more than the limit of 100 bytes (raise it with --max-input BYTES)",
        ),
        (
            vec!["simulate", "--design", set.to_str().unwrap()],
            "is not a regular file",
        ),
    ] {
        let mut full = args.clone();
        let out = d.join("o");
        full.extend(["--out", out.to_str().unwrap()]);
        let t0 = std::time::Instant::now();
        let o = run(&full);
        assert_usage(&o, &[needle]);
        assert!(
            t0.elapsed().as_secs() < 20,
            "{args:?} took {:?}",
            t0.elapsed()
        );
    }
}
