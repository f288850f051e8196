//! `orca-opt fit` against logs the FMU itself made at known parameter values (2 % Gaussian
//! noise, a 5 ms clock offset, 200 Hz, on the sample stage road): the truth is recovered
//! within the reported intervals and 5 % (0.5 % without noise), the intervals hold the truth
//! in about 95 % of seeded noise draws, a pair that acts only through its product is flagged,
//! an interrupted fit resumes to the same answer, and bad input is refused by name.

mod common;
use common::{cli, cli_ok, dir as tmp, err, json, read, run, says, words};
use rand::{Rng, SeedableRng};
use std::path::{Path, PathBuf};

const TRUE: [(&str, f64, f64, f64, f64); 4] = [
    // name, truth, lower, upper, start (the FMU's own value)
    ("tyre.Ct", 1800.0, 600.0, 2500.0, 1236.45),
    ("tyre.Kt", 430000.0, 300000.0, 700000.0, 480000.0),
    ("spring.front.k_main", 92000.0, 50000.0, 130000.0, 80439.7),
    ("spring.rear.k_main", 76000.0, 50000.0, 130000.0, 86627.4),
];
const SOLVER: &str = r#""solver.rtol" = 1e-9, "solver.atol_position" = 1e-9, "solver.atol_velocity" = 1e-8, "solver.atol_force" = 1e-5"#;
const CHANNELS: [(&str, &str, f64); 3] = [
    ("seat_az", "seat.az", 1.0),
    ("pot_front", "suspension.front.stroke", 1000.0),
    ("pot_rear", "suspension.rear.stroke", 1000.0),
];
const STOP: f64 = 4.0;

fn road() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/data/stage-road.csv")
}

/// The FMU's run at the true values (1 ms), as the logger's source: time and channels in
/// the log's units.
fn truth_run(d: &Path) -> (Vec<f64>, Vec<Vec<f64>>) {
    let out = d.join("truth");
    let mut args: Vec<String> = [
        "simulate",
        "--scenario",
        "hopa",
        "--stop",
        "4.05",
        "--force",
        "--out",
    ]
    .map(String::from)
    .to_vec();
    args.push(out.to_str().unwrap().into());
    let mut sets = vec![
        "road.profile=4".to_string(),
        format!("road.file={}", road().display()),
        "vehicle.v0=20".into(),
        "solver.rtol=1e-9".into(),
        "solver.atol_position=1e-9".into(),
        "solver.atol_velocity=1e-8".into(),
        "solver.atol_force=1e-5".into(),
    ];
    sets.extend(TRUE.iter().map(|(n, v, ..)| format!("{n}={v}")));
    for s in sets {
        args.push("--set".into());
        args.push(s);
    }
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = run(&refs);
    assert!(o.status.success(), "{}", err(&o));
    let rows = common::csv(&out.join("timeseries.csv"));
    let col = |n: &str| rows[0].iter().position(|h| h == n).unwrap();
    let t: Vec<f64> = rows[1..].iter().map(|r| r[0].parse().unwrap()).collect();
    let ch = CHANNELS
        .iter()
        .map(|(_, o, scale)| {
            rows[1..]
                .iter()
                .map(|r| scale * r[col(o)].parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    (t, ch)
}

/// A log of the run: every 5th sample (200 Hz), the value at t + shift_ms, plus Gaussian
/// noise of `noise` times each channel's standard deviation.
fn write_log(path: &Path, t: &[f64], ch: &[Vec<f64>], noise: f64, shift_ms: usize, seed: u64) {
    let n = t.iter().filter(|x| **x <= STOP + 1e-9).count();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut gauss = || {
        // Box-Muller.
        let (u, v): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    };
    let mut text = String::from("time,seat_az,pot_front,pot_rear\n");
    let sd: Vec<f64> = ch
        .iter()
        .map(|y| {
            let m = y[..n].iter().sum::<f64>() / n as f64;
            (y[..n].iter().map(|v| (v - m).powi(2)).sum::<f64>() / n as f64).sqrt()
        })
        .collect();
    for k in (0..n).step_by(5) {
        text += &format!("{:.4}", t[k]);
        for (c, y) in ch.iter().enumerate() {
            text += &format!(",{}", y[k + shift_ms] + noise * sd[c] * gauss());
        }
        text += "\n";
    }
    std::fs::write(path, text).unwrap();
}

/// A fit file of the four parameters on `log`, with a shift interval when given.
/// The truth run in `d`, logged to `d/log.csv` with `noise`, `shift_ms` and `seed` (see
/// [`write_log`]).
fn truth_log(d: &Path, noise: f64, shift_ms: usize, seed: u64) {
    let (t, ch) = truth_run(d);
    write_log(&d.join("log.csv"), &t, &ch, noise, shift_ms, seed);
}

fn fit_file(path: &Path, log: &Path, shift: bool, params: &str) -> PathBuf {
    let mut text = format!("title = \"test fit\"\nfixed = {{ {SOLVER} }}\n{params}");
    text += &format!(
        "[[log]]\nfile = \"{}\"\nstop = {STOP}\nset = {{ \"road.profile\" = 4, \"road.file\" = \"{}\", \"vehicle.v0\" = 20.0 }}\n",
        log.display(),
        road().display()
    );
    if shift {
        text += "shift = [-0.02, 0.02]\n";
    }
    for (c, o, scale) in CHANNELS {
        text += &format!(
            "[[log.channel]]\ncolumn = \"{c}\"\noutput = \"{o}\"\nscale = {}\n",
            1.0 / scale
        );
    }
    std::fs::write(path, text).unwrap();
    path.to_path_buf()
}

fn four() -> String {
    TRUE.iter()
        .map(|(n, _, lo, hi, s)| {
            format!("[[parameter]]\nname = \"{n}\"\nlower = {lo}\nupper = {hi}\nstart = {s}\n")
        })
        .collect()
}

fn fit(problem: &Path, out: &Path, extra: &[&str]) -> serde_json::Value {
    let o = run(&[
        &[
            "fit",
            "--problem",
            problem.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--force",
        ][..],
        extra,
    ]
    .concat());
    assert!(o.status.success(), "{}", err(&o));
    let j = json(&out.join("fit.json"));
    // What it prints: each parameter's estimate, in its unit where it has one, and each
    // estimated time shift in seconds (issue 42 item 8: no units, no shift).
    let said = String::from_utf8_lossy(&o.stdout).to_string();
    for (name, _) in j["parameters"].as_object().unwrap() {
        assert!(
            said.lines().any(|l| l.starts_with(&format!("{name} = "))),
            "{said}"
        );
    }
    // tyre.Ct's unit in the model description is N.s/m.
    if let Some(line) = said.lines().find(|l| l.starts_with("tyre.Ct = ")) {
        assert!(
            line.contains(" N.s/m (95 % ") && line.contains(" N.s/m; start"),
            "{line}"
        );
    }
    let shifts = j["shift"].as_object().map_or(0, |m| m.len());
    assert_eq!(said.matches("time shift of log ").count(), shifts, "{said}");
    if shifts > 0 {
        assert!(said.contains(" s (95 % "), "{said}");
    }
    j
}

#[test]
fn recovers_four_parameters_with_noise_and_a_shift_and_without() {
    let d = tmp("fit-recover");
    let (t, ch) = truth_run(&d);
    let fit_log = |name: &str, (noise, shift): (f64, usize), starts: &str| {
        let log = d.join(format!("{name}.csv"));
        write_log(&log, &t, &ch, noise, shift, 1);
        if name == "clean" {
            // A log whose first sample is at 5 ms, not 0 (a logger clock ahead, an
            // excerpt): the samples inside the run are used (issue 42 item 12).
            let text = common::read(&log);
            let mut lines: Vec<&str> = text.lines().collect();
            let first = lines.iter().position(|l| l.starts_with("0.0000,")).unwrap();
            lines.remove(first);
            assert!(lines[first].starts_with("0.0050,"), "{}", lines[first]);
            std::fs::write(&log, lines.join("\n") + "\n").unwrap();
        }
        let file = fit_file(&d.join(format!("{name}.toml")), &log, shift > 0, &four());
        fit(&file, &d.join(name), &["--starts", starts])
    };
    let j = fit_log("noisy", (0.02, 5), "2");
    for (n, truth, ..) in TRUE {
        let p = &j["parameters"][n];
        let (v, lo, hi) = (
            p["value"].as_f64().unwrap(),
            p["ci95"][0].as_f64().unwrap(),
            p["ci95"][1].as_f64().unwrap(),
        );
        eprintln!("{n}: {v} ({lo} .. {hi}), truth {truth}");
        assert!(
            lo <= truth && truth <= hi,
            "{n}: truth {truth} outside {lo} .. {hi}"
        );
        // docs/fit.md: within 0.2 % (measured: at most 0.056 %, tyre.Kt; issue 42 item 17:
        // this allowed 5 %).
        assert!((v / truth - 1.0).abs() < 0.002, "{n}: {v}");
        assert_eq!(p["determined"], true, "{n}");
    }
    let s = &j["shift"][d.join("noisy.csv").to_str().unwrap()];
    let (lo, hi) = (
        s["ci95"][0].as_f64().unwrap(),
        s["ci95"][1].as_f64().unwrap(),
    );
    assert!(lo <= 0.005 && 0.005 <= hi, "shift {s}");
    for c in j["channels"].as_array().unwrap() {
        // Fitted: the residual is the noise, 2 % of the channel's deviation.
        let (before, after) = (
            c["nrms_start"].as_f64().unwrap(),
            c["nrms_fitted"].as_f64().unwrap(),
        );
        assert!(after < before && (after - 0.02).abs() < 0.003, "{c}");
    }
    // fitted.toml is a problem-file fragment with the fitted values.
    let fragment: toml::Value =
        toml::from_str(&common::read(&d.join("noisy").join("fitted.toml"))).unwrap();
    for (n, ..) in TRUE {
        assert_eq!(
            fragment["fixed"][n].as_float().unwrap(),
            j["parameters"][n]["value"].as_f64().unwrap()
        );
    }
    let rows = common::csv(&d.join("noisy").join("parameters.csv"));
    assert_eq!(rows.len(), 1 + 4 + 1, "four parameters and the shift");
    // Without noise or shift, the log starting at 5 ms: within 0.01 % (measured: at most
    // 7.7e-7 relative, tyre.Ct; it allowed 0.5 %).
    let j = fit_log("clean", (0.0, 0), "0");
    for (n, truth, ..) in TRUE {
        let v = j["parameters"][n]["value"].as_f64().unwrap();
        assert!((v / truth - 1.0).abs() < 1e-4, "{n}: {v} against {truth}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_intervals_hold_the_truth_in_about_95_percent_of_noise_draws() {
    let d = tmp("fit-calibration");
    let (t, ch) = truth_run(&d);
    let draws = 20;
    let mut inside = 0;
    for seed in 0..draws {
        let log = d.join(format!("log{seed}.csv"));
        write_log(&log, &t, &ch, 0.02, 5, 100 + seed);
        let j = fit(
            &fit_file(&d.join(format!("fit{seed}.toml")), &log, true, &four()),
            &d.join(format!("out{seed}")),
            &["--starts", "0"],
        );
        for (n, truth, ..) in TRUE {
            let ci = &j["parameters"][n]["ci95"];
            inside +=
                usize::from(ci[0].as_f64().unwrap() <= truth && truth <= ci[1].as_f64().unwrap());
        }
    }
    eprintln!(
        "the truth lies inside the 95 % interval in {inside} of {} cases",
        draws * 4
    );
    // 95 % of 80 is 76; a binomial count below 69 has a probability under 1 %.
    assert!(inside >= 69, "{inside} of {}", draws * 4);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_pair_that_acts_only_through_its_product_is_flagged() {
    let d = tmp("fit-product");
    truth_log(&d, 0.02, 0, 3);
    // The low-speed compression slope and its multiplier d1 enter the model only as their
    // product; the rear spring is determined.
    let params = "[[parameter]]\nname = \"damper.front.c_ls_comp\"\nlower = 6000.0\nupper = 26000.0\nstart = 12903.7\n\
        [[parameter]]\nname = \"damper.front.d1\"\nlower = 0.5\nupper = 1.5\nstart = 1.0\n\
        [[parameter]]\nname = \"spring.rear.k_main\"\nlower = 50000.0\nupper = 130000.0\nstart = 86627.4\n";
    let mut text = common::read(&fit_file(
        &d.join("fit.toml"),
        &d.join("log.csv"),
        false,
        params,
    ));
    // The other parameters at the truth, so that the spring is fitted to its true value.
    text = text.replace(
        "fixed = { ",
        "fixed = { \"tyre.Ct\" = 1800.0, \"tyre.Kt\" = 430000.0, \"spring.front.k_main\" = 92000.0, ",
    );
    std::fs::write(d.join("fit.toml"), text).unwrap();
    let j = fit(&d.join("fit.toml"), &d.join("out"), &["--starts", "0"]);
    for n in ["damper.front.c_ls_comp", "damper.front.d1"] {
        let p = &j["parameters"][n];
        assert_eq!(p["determined"], false, "{n}: {p}");
        assert!(
            p["why_not"].as_str().unwrap().contains("correlation"),
            "{p}"
        );
    }
    let rear = &j["parameters"]["spring.rear.k_main"];
    assert_eq!(rear["determined"], true, "{rear}");
    assert!(
        (rear["value"].as_f64().unwrap() / 76000.0 - 1.0).abs() < 0.01,
        "{rear}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_interrupted_fit_resumes_to_the_same_answer() {
    let d = tmp("fit-resume");
    truth_log(&d, 0.02, 5, 7);
    let problem = fit_file(&d.join("fit.toml"), &d.join("log.csv"), true, &four());
    let whole = fit(&problem, &d.join("whole"), &["--starts", "1"]);
    let parts = d.join("parts");
    let o = common::bin()
        .args(words(
            "fit --problem {} --out {} --starts 1",
            &[&problem, &parts],
        ))
        .env("ORCA_OPT_TEST_STOP_AFTER_ITERATION", "4")
        .output()
        .unwrap();
    says(&o, 130, &["continue with --resume"]);
    assert!(parts.join("checkpoint.json").exists() && !parts.join("fit.json").exists());
    // An edited checkpoint is refused by what is wrong and left as it is (issue 43: a
    // short point panicked "range end index 4 out of range").
    let original = read(&parts.join("checkpoint.json"));
    let stored: serde_json::Value = serde_json::from_str(&original).unwrap();
    let cp = stored["checkpoint"].clone();
    // The file is {"crc32", "checkpoint"}: the CRC-32 of the checkpoint's compact JSON,
    // keys sorted. An edit with the checksum left is refused by it; edits with the checksum
    // recomputed are refused by what is wrong in them.
    let seal = |c: &serde_json::Value| {
        let crc = format!(
            "{:08x}",
            crc32fast::hash(serde_json::to_string(c).unwrap().as_bytes())
        );
        serde_json::json!({"crc32": crc, "checkpoint": c})
    };
    assert_eq!(
        seal(&cp),
        stored,
        "the checksum is recomputed as documented"
    );
    let mut unsealed = stored.clone();
    unsealed["checkpoint"]["simulations"] = serde_json::json!(1);
    let n = cp["starts"][0].as_array().unwrap().len();
    let mut short = cp.clone();
    short["starts"][0].as_array_mut().unwrap().pop();
    let mut far = cp.clone();
    far["starts"][0][0] = serde_json::json!(1e300);
    let mut nan_lambda = cp.clone();
    nan_lambda["done"] = serde_json::json!([]);
    nan_lambda["current"] = serde_json::json!({"x": cp["starts"][0], "ssr": null, "lambda": -1.0, "iterations": 0, "evaluations": 0, "stopped": null});
    for (edited, needle) in [
        (unsealed, "the file is damaged or was edited".to_string()),
        (
            seal(&short),
            format!("start 1 has {} values, the fit estimates {n}", n - 1),
        ),
        (
            seal(&far),
            "start 1: value 1 is 1e300, outside its bounds".to_string(),
        ),
        (
            seal(&nan_lambda),
            "the search under way: its damping -1 is not a positive number".to_string(),
        ),
    ] {
        let text = serde_json::to_string(&edited).unwrap();
        std::fs::write(parts.join("checkpoint.json"), &text).unwrap();
        let o = cli(
            "fit --problem {} --out {} --starts 1 --resume",
            &[&problem, &parts],
        );
        says(&o, 2, &[&needle, "the checkpoint is left as it is"]);
        assert_eq!(read(&parts.join("checkpoint.json")), text);
    }
    std::fs::write(parts.join("checkpoint.json"), &original).unwrap();
    // Another fit's checkpoint is refused, saying why, and left as it is (issue 42 item 18:
    // this was checked by exit code only, after the checkpoint was gone, so it passed on
    // "no checkpoint").
    let o = cli(
        "fit --problem {} --out {} --starts 2 --resume",
        &[&problem, &parts],
    );
    says(
        &o,
        2,
        &["is of another fit (its fit file, logs, FMU or --starts"],
    );
    assert_eq!(read(&parts.join("checkpoint.json")), original);
    cli_ok(
        "fit --problem {} --out {} --starts 1 --resume",
        &[&problem, &parts],
    );
    let resumed = json(&parts.join("fit.json"));
    assert_eq!(whole["parameters"], resumed["parameters"]);
    assert_eq!(whole["starts"], resumed["starts"]);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_input_is_refused_naming_the_file_column_and_line() {
    let d = tmp("fit-bad");
    let good = "time,seat_az,pot_front,pot_rear\n0,0.1,1,2\n0.5,0.2,1,2\n1.0,0.1,1,3\n1.5,0.3,1,2\n2.0,0.1,2,2\n2.5,0.2,1,2\n3.0,0.1,1,3\n3.5,0.3,1,2\n4.0,0.1,2,2\n4.5,0.1,2,2\n";
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "nocolumn.csv",
            good.replace("pot_rear", "pot_back"),
            "",
            "line 1: no column \"pot_rear\"",
        ),
        (
            "times.csv",
            good.replace("1.5,0.3", "0.9,0.3"),
            "",
            "line 5, column \"time\": times must increase (0.9 after 1)",
        ),
        (
            // With a UTF-8 byte-order mark before the header, as spreadsheet programs
            // write it: the header is still read (issue 43).
            "nan.csv",
            format!("\u{feff}{}", good.replace("2.0,0.1,2,2", "2.0,NaN,2,2")),
            "",
            "line 6, column \"seat_az\": \"NaN\" is not a finite number",
        ),
        // A file that is not a log is described, never echoed (issue 43: the first line of
        // /etc/passwd was printed).
        (
            "passwd.csv",
            "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n"
                .to_string(),
            "",
            "its first line is not a header of column names (1 cell)",
        ),
        (
            "short.csv",
            good.lines().take(6).map(|l| format!("{l}\n")).collect(),
            "",
            // Issue 42 item 12: a log that covers part of the run is used where it covers
            // it; refused when too little is left there.
            "only 5 samples between 0 and 4 s, where the run is compared (the log covers t = 0 .. 2 s; at least 10 are needed)",
        ),
        (
            "output.csv",
            good.to_string(),
            "seat.accz",
            "channel \"seat_az\": output \"seat.accz\" is not a variable of the FMU",
        ),
        // A near miss is answered with the names it may mean (issue 42 item 8).
        (
            "output-near.csv",
            good.to_string(),
            "seat.accz",
            "is not a variable of the FMU; did you mean: seat.az",
        ),
        (
            "start.csv",
            good.to_string(),
            "start",
            "parameter tyre.Ct: start 100 lies outside its bounds [600, 2500]",
        ),
        // Weights positive and bounded; a parameter once (issue 43: weight 0 everywhere
        // gave weight 1's result, 1e308 a loss of inf with exit 0, a duplicate an invalid
        // fitted.toml).
        (
            "weight0.csv",
            good.to_string(),
            "weight = 0",
            "channel \"seat_az\": weight 0 must be a positive number of at most 1e6",
        ),
        (
            "weightbig.csv",
            good.to_string(),
            "weight = 1e308",
            "channel \"seat_az\": weight 1e308 must be a positive number of at most 1e6",
        ),
        (
            "twice.csv",
            good.to_string(),
            "twice",
            "parameter tyre.Ct is given twice",
        ),
    ];
    for (name, log, what, needle) in cases {
        let log_path = d.join(name);
        std::fs::write(&log_path, log).unwrap();
        let problem = fit_file(&d.join(format!("{name}.toml")), &log_path, false, &four());
        let mut text = common::read(&problem);
        if what == "seat.accz" {
            text = text.replace("output = \"seat.az\"", "output = \"seat.accz\"");
        }
        if what == "start" {
            text = text.replace("start = 1236.45", "start = 100.0");
        }
        if let Some(w) = what.strip_prefix("weight = ") {
            text = text.replacen(
                "column = \"seat_az\"\n",
                &format!("column = \"seat_az\"\nweight = {w}\n"),
                1,
            );
        }
        if what == "twice" {
            text = text.replacen(
                "[[log]]",
                "[[parameter]]\nname = \"tyre.Ct\"\nlower = 600.0\nupper = 2500.0\nstart = 1236.45\n[[log]]",
                1,
            );
        }
        std::fs::write(&problem, text).unwrap();
        let o = cli(
            "fit --problem {} --out {} --force",
            &[&problem, &d.join("out")],
        );
        let e = err(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {e}");
        assert!(e.contains(needle), "{name}: {needle:?} missing in {e}");
        if what.is_empty() {
            assert!(e.contains(name), "{name}: the file is not named in {e}");
        }
        assert!(
            !e.contains("root:x"),
            "{name}: the file's content is echoed: {e}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// docs/fit.md: "the same files, seed and options give the same result, whatever
/// `--threads`" (issue 42 item 19: this was never tested). A fit of the example with a
/// space-filling start, on 1 and on 3 threads: every file it writes but the report, byte
/// for byte.
#[test]
fn a_fit_gives_the_same_files_whatever_the_threads() {
    let d = tmp("fit-threads");
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/fit/fit.toml");
    for threads in ["1", "3"] {
        fit(
            &example,
            &d.join(threads),
            &[
                "--starts",
                "1",
                "--max-iterations",
                "3",
                "--threads",
                threads,
            ],
        );
    }
    for file in ["fit.json", "parameters.csv", "jacobian.csv", "fitted.toml"] {
        let (a, b) = (read(&d.join("1").join(file)), read(&d.join("3").join(file)));
        assert!(!a.is_empty(), "{file} is empty");
        assert!(a == b, "{file} differs between 1 and 3 threads");
    }
    let _ = std::fs::remove_dir_all(&d);
}
