//! Robust problems against independent expectations: one nominal sample gives the nominal
//! result bit for bit; the summaries over samples equal the nominal problem simulated at
//! each sample and summed up here; a robust run keeps its samples, reproduces, resumes after
//! SIGKILL and does not depend on the thread count; bad input is refused naming the entry.

mod common;

use common::{bin, cli, cli_ok, dir as tmp, err, json, read, words, OutputWithin};
use orca_optimiser::fmu::Fmu;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::{ProblemSpec, SetValue};
use orca_optimiser::problem::Problem;
use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::Arc;

/// Checks, independently of the tool's own "bit for bit" sentence and "equal" column, that
/// the simulation in `sim` of design `which` of the run in `run` reproduced every stored
/// objective and raw value of summary.json exactly.
fn assert_reproduced_exactly(run: &Path, which: &str, sim: &Path) {
    let summary = json(&run.join("summary.json"));
    let e = &summary[which];
    let stored: Vec<f64> = e["w"]
        .as_array()
        .unwrap()
        .iter()
        .chain(e["raw"].as_array().unwrap())
        .map(|v| v.as_f64().unwrap())
        .collect();
    let table = common::csv(&sim.join("reproduction.csv"));
    assert_eq!(
        table[0],
        ["design", "quantity", "stored", "reproduced", "equal"]
    );
    assert_eq!(
        table.len() - 1,
        stored.len(),
        "{which}: rows of reproduction.csv"
    );
    for (r, want) in table[1..].iter().zip(&stored) {
        let got: f64 = r[3].parse().unwrap();
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "{which} {}: {got} against {want}",
            r[1]
        );
    }
}

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../optimiser/examples")
        .join(name)
}

/// The robust hopa problem with its [robust] table and [[uncertain]] entries replaced by
/// `robust` (TOML text appended to the nominal rest of the file).
fn hopa_with(robust: &str) -> String {
    let text = read(&example("robust-hopa.toml"));
    let start = text.find("[robust]").unwrap();
    let end = text.find("[[design]]").unwrap();
    format!("{}{}\n{}", &text[..start], robust, &text[end..])
}

#[test]
fn one_nominal_sample_gives_the_nominal_result_bit_for_bit() {
    // two-bumps has two scenarios and a constraint (its worst over scenarios, then over the
    // one sample); the sample sets the speed the "small bump" scenario already has.
    let d = tmp("nominal");
    let nominal = read(&example("two-bumps.toml"));
    let robust = format!(
        "{nominal}\n[robust]\nsamples = 1\nplan = \"grid\"\n[[uncertain]]\nname = \"vehicle.v0\"\ndistribution = \"choice\"\nvalues = [25.0]\nscenarios = [\"small bump\"]\n"
    );
    std::fs::write(d.join("robust.toml"), robust).unwrap();
    std::fs::write(d.join("nominal.toml"), &nominal).unwrap();
    for name in ["nominal", "robust"] {
        let o = cli(
            "optimise --algorithm nsga2 --problem {} --evals 240 --pop 24 --seed 4 --out {}",
            &[&d.join(format!("{name}.toml")), &d.join(name)],
        );
        assert!(o.status.success(), "{name}: {}", err(&o));
    }
    for file in ["pareto.csv", "archive.csv"] {
        assert_eq!(
            read(&d.join("nominal").join(file)),
            read(&d.join("robust").join(file)),
            "{file}"
        );
    }
    let s = json(&d.join("robust/summary.json"));
    assert_eq!(s["robust"]["samples"], 1);
    assert_eq!(s["robust"]["simulations_per_design"], 2);
    let simulated = 240 - s["cache_hits"].as_u64().unwrap();
    assert_eq!(s["simulations"].as_u64().unwrap(), 2 * simulated);
    let _ = std::fs::remove_dir_all(&d);
}

/// The nominal hopa problem at speed `v` (the robust file without its robust parts).
fn hopa_at(v: f64) -> ProblemSpec {
    let mut p: ProblemSpec = toml::from_str(&read(&example("robust-hopa.toml"))).unwrap();
    p.uncertain.clear();
    p.robust = None;
    for o in &mut p.objective {
        o.over_samples = None;
    }
    p.scenario[0]
        .set
        .insert("vehicle.v0".into(), SetValue::Real(v));
    p
}

/// Objective values of `x` relative to set0, each problem simulated on its own.
fn ratios(fmu: &Arc<Fmu>, p: ProblemSpec, x: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let base: Vec<f64> = p.design.iter().map(|d| d.baseline.unwrap()).collect();
    let q = FmuProblem::new(fmu.clone(), p).unwrap();
    let mut w = q.make_worker().unwrap();
    let v = q.raw_all(&mut w, x).unwrap();
    let v0 = q.raw_all(&mut w, &base).unwrap();
    (v.iter().zip(&v0).map(|(a, b)| a / b).collect(), v)
}

#[test]
fn summaries_over_samples_equal_the_nominal_problem_at_each_sample() {
    let (_t, fmu) = common::bundled_fmu();
    let speeds = [20.0, 23.5, 25.0, 30.0];
    let x = [1.3, 1.2, 0.6, 0.7, 0.6, 0.9, 0.6, 1.4];
    let per: Vec<(Vec<f64>, Vec<f64>)> = speeds
        .iter()
        .map(|&v| ratios(&fmu, hopa_at(v), &x))
        .collect();
    let set = speeds
        .iter()
        .map(|v| format!("[{v:?}]"))
        .collect::<Vec<_>>()
        .join(", ");
    let n = speeds.len() as f64;
    let col = |k: usize| -> Vec<f64> { per.iter().map(|(r, _)| r[k]).collect() };
    let raw_col = |k: usize| -> Vec<f64> { per.iter().map(|(_, v)| v[k]).collect() };
    let mean = |v: &[f64]| v.iter().sum::<f64>() / n;
    let worst = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max);
    type Expected<'a> = Box<dyn Fn() -> (f64, f64) + 'a>;
    let cases: [(&str, &str, Expected); 4] = [
        (
            "over_samples = \"mean\"",
            "over_samples = \"worst\"",
            Box::new(|| (mean(&col(0)), worst(&col(1)))),
        ),
        (
            "over_samples = \"quantile\"\nq = 0.5",
            "over_samples = \"mean_plus_std\"\nk = 2.0",
            Box::new(|| {
                let mut s = col(0);
                s.sort_by(f64::total_cmp);
                let m = mean(&col(1));
                let sd = (col(1).iter().map(|v| (v - m).powi(2)).sum::<f64>() / n).sqrt();
                ((s[1] + s[2]) / 2.0, m + 2.0 * sd)
            }),
        ),
        (
            "over_samples = \"quantile\"\nq = 0.9",
            "",
            Box::new(|| {
                // numpy's linear quantile: h = q (n - 1) = 2.7 between the 3rd and 4th.
                let mut s = col(0);
                s.sort_by(f64::total_cmp);
                (s[2] + 0.7 * (s[3] - s[2]), mean(&col(1)))
            }),
        ),
        (
            "overall",
            "over_samples = \"worst\"",
            Box::new(|| {
                // set0's summary over the samples divides the design's.
                let (v, v0): (Vec<f64>, Vec<f64>) =
                    per.iter().map(|(r, raw)| (raw[0], raw[0] / r[0])).unzip();
                let (a, b): (Vec<f64>, Vec<f64>) =
                    per.iter().map(|(r, raw)| (raw[1], raw[1] / r[1])).unzip();
                (mean(&v) / mean(&v0), worst(&a) / worst(&b))
            }),
        ),
    ];
    for (o1, o2, expected) in &cases {
        let (normalise, o1) = if *o1 == "overall" {
            ("overall", "")
        } else {
            ("per_sample", *o1)
        };
        let mut text = hopa_with(&format!(
            "[robust]\nsamples = 4\nnormalise = \"{normalise}\"\nsample_set = [{set}]\n[[uncertain]]\nname = \"vehicle.v0\"\ndistribution = \"uniform\"\nlower = 20.0\nupper = 30.0\n"
        ));
        text = text.replacen(
            "over_samples = \"mean\"          # mean (default) | worst | quantile (q) | mean_plus_std (k)",
            o1,
            1,
        );
        text = text.replacen("over_samples = \"worst\"", o2, 1);
        let spec: ProblemSpec = toml::from_str(&text).unwrap();
        let mut p = FmuProblem::new(fmu.clone(), spec).unwrap();
        assert_eq!(p.sample_count(), 4);
        p.normalise_by_baseline().unwrap();
        let mut w = p.make_worker().unwrap();
        let e = p.evaluate(&mut w, &x);
        let (e1, e2) = expected();
        for (got, want, what) in [(e.objectives[0], e1, o1), (e.objectives[1], e2, o2)] {
            assert!(
                (got - want).abs() <= 1e-14 * want.abs(),
                "{normalise} {what}: {got} against {want}"
            );
        }
        // The raw values reported are the same summaries of the raw values.
        if normalise == "per_sample" && o1.contains("mean") {
            assert!((e.raw[0] - mean(&raw_col(0))).abs() < 1e-15);
            assert_eq!(e.raw[1], worst(&raw_col(1)));
        }
        // set0 is 1 in every summary.
        let set0 = p.evaluate(&mut w, &p.baseline_design());
        for v in &set0.objectives {
            assert!((v - 1.0).abs() < 1e-14, "{normalise}: set0 gives {v}");
        }
    }
}

#[test]
fn relative_tolerances_scale_the_design_and_set0_alike() {
    let (_t, fmu) = common::bundled_fmu();
    let x = [1.3, 1.2, 0.6, 0.7, 0.6, 0.9, 0.6, 1.4];
    // damper.front.* at +10 % and -4 %: two of the four front adjusters per sample.
    let text = hopa_with(
        "[robust]\nsamples = 2\nsample_set = [[0.1, 0.0, -0.04, 0.02], [-0.04, 0.05, 0.0, 0.1]]\n[[uncertain]]\nname = \"damper.front.*\"\ndistribution = \"uniform\"\nrelative = true\nlower = -0.1\nupper = 0.1\n",
    );
    let spec: ProblemSpec = toml::from_str(&text).unwrap();
    let mut p = FmuProblem::new(fmu.clone(), spec).unwrap();
    p.normalise_by_baseline().unwrap();
    // A tolerance on the design changes every sample's simulation, though no scenario
    // setting is sampled: two simulations a design (issue 42 item 4: counted as one).
    assert_eq!(p.simulations_per_design(), 2);
    let mut w = p.make_worker().unwrap();
    let e = p.evaluate(&mut w, &x);
    let factors = [[0.1, 0.0, -0.04, 0.02], [-0.04, 0.05, 0.0, 0.1]];
    let mut r = Vec::new();
    for f in factors {
        // The nominal problem, design and set0 both scaled.
        let nominal = hopa_at(25.0);
        let q = FmuProblem::new(fmu.clone(), nominal).unwrap();
        let mut wq = q.make_worker().unwrap();
        let scale = |x: &[f64]| -> Vec<f64> {
            x.iter()
                .enumerate()
                .map(|(i, v)| if i < 4 { v * (1.0 + f[i]) } else { *v })
                .collect()
        };
        let v = q.raw_all(&mut wq, &scale(&x)).unwrap();
        let v0 = q.raw_all(&mut wq, &scale(&[1.0; 8])).unwrap();
        r.push((v[0] / v0[0], v[1] / v0[1]));
    }
    let w1 = (r[0].0 + r[1].0) / 2.0;
    let w2 = r[0].1.max(r[1].1);
    assert!(
        (e.objectives[0] - w1).abs() < 1e-14,
        "{} {w1}",
        e.objectives[0]
    );
    assert!(
        (e.objectives[1] - w2).abs() < 1e-14,
        "{} {w2}",
        e.objectives[1]
    );
}

#[test]
fn a_robust_run_keeps_its_samples_reproduces_and_resumes_after_sigkill() {
    let d = tmp("run");
    let problem = example("robust-hopa.toml");
    let args = words("--problem {} --evals 400 --pop 40 --seed 5", &[&problem]);
    let go = |out: &Path, threads: &str| {
        bin()
            .args(words(
                "optimise --algorithm nsga2 --out {} --threads {}",
                &[&out, &threads],
            ))
            .args(&args)
            .output_within()
    };
    let reference = d.join("reference");
    let o = go(&reference, "1");
    assert!(o.status.success(), "{}", err(&o));
    let expected = read(&reference.join("pareto.csv"));
    // The samples: 8 speeds, one in each 1.25 m/s band, from the run's seed, in the summary
    // and in the run record.
    let s = json(&reference.join("summary.json"));
    // Designs taken from the run-wide cache cost no simulation.
    let simulations = 8 * (400 - s["cache_hits"].as_u64().unwrap());
    assert!(
        err(&o).contains(&format!("({simulations} simulations")),
        "the progress line counts simulations: {}",
        err(&o)
    );
    let set: Vec<f64> = s["robust"]["sample_set"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[0].as_f64().unwrap())
        .collect();
    let mut bands: Vec<usize> = set.iter().map(|v| ((v - 20.0) / 1.25) as usize).collect();
    bands.sort();
    assert_eq!(bands, (0..8).collect::<Vec<_>>());
    assert_eq!(s["robust"]["seed"], 5);
    assert_eq!(s["simulations"], simulations);
    let rec = json(&reference.join("run.json"));
    assert_eq!(
        rec["problem"]["robust"]["sample_set"],
        s["robust"]["sample_set"]
    );
    // Another seed, other samples.
    let other = d.join("seed6");
    cli_ok(
        "optimise --algorithm nsga2 --problem {} --evals 80 --pop 40 --seed 6 --out {}",
        &[&problem, &other],
    );
    assert_ne!(
        json(&other.join("summary.json"))["robust"]["sample_set"],
        s["robust"]["sample_set"]
    );
    // Reproduction of the robust set1 from its record, bit for bit.
    let o = cli_ok(
        "simulate --design {} --out {}",
        &[
            &format!("{}:set1", reference.join("summary.json").display()),
            &d.join("sim"),
        ],
    );
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(said.contains("reproduced bit for bit"), "{said}");
    assert_reproduced_exactly(&reference, "set1", &d.join("sim"));
    // A checkpoint of other samples is not resumed: the speed range changed.
    let narrower = d.join("narrower.toml");
    std::fs::write(
        &narrower,
        read(&problem).replace("upper = 30.0", "upper = 29.0"),
    )
    .unwrap();
    let o = cli(
        "optimise --algorithm nsga2 --resume --problem {} --evals 400 --pop 40 --seed 5 --out {}",
        &[&narrower, &reference],
    );
    assert_refused(&o, "uncertain settings");
    // Two threads: the same front.
    let two = d.join("two");
    let o = go(&two, "2");
    assert!(o.status.success(), "{}", err(&o));
    assert_eq!(read(&two.join("pareto.csv")), expected, "threads");
    // Worker processes (each asked for one sample of a design at a time): the same front.
    let isolated = d.join("isolated");
    let o = bin()
        .args(words(
            "optimise --algorithm nsga2 --out {} --threads 2 --isolate",
            &[&isolated],
        ))
        .args(&args)
        .output_within();
    assert!(o.status.success(), "{}", err(&o));
    assert_eq!(
        read(&isolated.join("pareto.csv")),
        expected,
        "isolated workers"
    );
    // Killed in generation k + 1 (a test hook), then resumed: the same front.
    for k in [2u64, 6] {
        let out = d.join(format!("gen{k}"));
        std::fs::create_dir_all(&out).unwrap();
        let private_tmp = d.join(format!("tmp{k}"));
        std::fs::create_dir_all(&private_tmp).unwrap();
        let o = bin()
            .args(words(
                "optimise --algorithm nsga2 --out {} --threads 1",
                &[&out],
            ))
            .args(&args)
            .env("TMPDIR", &private_tmp)
            .env("ORCA_OPT_TEST_KILL_IN_GENERATION", (k + 1).to_string())
            .output_within();
        assert_eq!(
            std::os::unix::process::ExitStatusExt::signal(&o.status),
            Some(9),
            "{}",
            err(&o)
        );
        let saved = orca_optimiser::run::read_checkpoint(&out.join("checkpoint.bin")).unwrap();
        assert_eq!(saved.evaluations, 40 * k);
        let o = bin()
            .args(words(
                "optimise --algorithm nsga2 --resume --out {} --threads 1",
                &[&out],
            ))
            .args(&args)
            .output_within();
        assert!(o.status.success(), "{}", err(&o));
        common::assert_resumed(&err(&o), &saved, 400);
        assert_eq!(
            read(&out.join("pareto.csv")),
            expected,
            "killed in generation {}",
            k + 1
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

fn assert_refused(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "{needle}: {}", err(o));
    assert!(err(o).contains(needle), "expected {needle:?} in {}", err(o));
}

#[test]
fn bad_robust_input_is_refused_naming_the_entry() {
    let d = tmp("bad");
    let speed = |body: &str| {
        hopa_with(&format!(
            "[robust]\nsamples = 4\n[[uncertain]]\nname = \"vehicle.v0\"\n{body}\n"
        ))
    };
    let cases = [
        (
            speed("distribution = \"uniform\"\nlower = 30.0\nupper = 20.0"),
            "uncertain vehicle.v0: lower = 30 is above upper = 20",
        ),
        (
            speed("distribution = \"normal\"\nmean = 25.0\nsd = 0.0"),
            "uncertain vehicle.v0: sd",
        ),
        (
            speed("distribution = \"normal\"\nmean = 25.0\nsd = -1.0"),
            "uncertain vehicle.v0: sd",
        ),
        (
            speed("distribution = \"uniform\"\nlower = 20.0"),
            "uncertain vehicle.v0: a uniform distribution needs upper",
        ),
        (
            speed("distribution = \"uniform\"\nlower = 20.0\nupper = 30.0").replace(
                "over_samples = \"worst\"",
                "over_samples = \"quantile\"\nq = 1.5",
            ),
            "objective w2: q = 1.5 must lie in (0, 1)",
        ),
        (
            speed("distribution = \"uniform\"\nlower = 20.0\nupper = 30.0")
                .replace("name = \"vehicle.v0\"", "name = \"vehicle.v00\""),
            "vehicle.v00",
        ),
        (
            speed("distribution = \"uniform\"\nlower = 20.0\nupper = 300.0"),
            "uncertain vehicle.v0: sample",
        ),
        (
            speed("distribution = \"uniform\"\nlower = -0.1\nupper = 0.1\nrelative = true")
                .replace("name = \"vehicle.v0\"", "name = \"spring.*\""),
            "uncertain spring.*: the pattern matches no design variable",
        ),
        (
            hopa_with("[robust]\nsamples = 4\n"),
            "[robust] needs at least one [[uncertain]] setting",
        ),
    ];
    for (k, (text, needle)) in cases.iter().enumerate() {
        let f = d.join(format!("bad{k}.toml"));
        std::fs::write(&f, text).unwrap();
        let o = cli(
            "optimise --algorithm nsga2 --problem {} --evals 40 --out {}",
            &[&f, &d.join(format!("out{k}"))],
        );
        assert_refused(&o, needle);
        assert!(
            !d.join(format!("out{k}")).exists(),
            "{needle}: nothing written"
        );
    }
    // robustness: a sweep without points, and nothing to vary.
    let fake = d.join("summary.json");
    for (args, needle) in [
        (
            vec!["--vary", "vehicle.v0=20..30"],
            "--vary vehicle.v0=20..30: no :POINTS",
        ),
        (vec!["--vary", "vehicle.v0=20..30:0"], "POINTS \"0\""),
        (
            vec!["--vary", "vehicle.v0=30..20:5"],
            "lower = 30 is above upper = 20",
        ),
        (vec![], "give --vary"),
        (
            vec!["--tolerance", "damper.*=5"],
            "--tolerance needs --samples",
        ),
    ] {
        let o = bin()
            .args(words(
                "robustness --design {} --out {}",
                &[&format!("{}:set1", fake.display()), &d.join("r")],
            ))
            .args(&args)
            .output_within();
        assert_refused(&o, needle);
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn robustness_sweeps_compare_with_set0_at_each_point() {
    let d = tmp("sweep");
    let run_dir = d.join("nominal");
    cli_ok(
        "optimise --algorithm nsga2 --evals 200 --pop 20 --seed 2 --out {}",
        &[&run_dir],
    );
    let out = d.join("rob");
    cli_ok(
        "robustness --design {} --vary vehicle.v0=22..28:4 --out {}",
        &[
            &format!("{}:knee", run_dir.join("summary.json").display()),
            &out,
        ],
    );
    let rows = common::csv(&out.join("robustness.csv"));
    assert_eq!(
        rows[0][..7],
        [
            "design",
            "sample",
            "vehicle.v0",
            "w1",
            "w2",
            "objective.peak_pitch",
            "objective.peak_az"
        ]
    );
    assert_eq!(rows.len(), 1 + 2 * 4);
    // A tolerance on the dampers: the count printed is the simulations made, one per row
    // of robustness.csv (issue 42 item 4: "2 simulations" for 128 rows).
    let tol = d.join("tol");
    let o = cli_ok(
        "robustness --design {} --samples 6 --tolerance damper.*=5 --out {}",
        &[
            &format!("{}:knee", run_dir.join("summary.json").display()),
            &tol,
        ],
    );
    let tol_rows = common::csv(&tol.join("robustness.csv")).len() - 1;
    assert_eq!(tol_rows, 2 * 6);
    assert!(
        err(&o).contains(&format!(": {tol_rows} simulations on")),
        "{}",
        err(&o)
    );
    let (_t, fmu) = common::bundled_fmu();
    let s = json(&run_dir.join("summary.json"));
    let names: Vec<String> = ["front", "rear"]
        .iter()
        .flat_map(|axle| (1..=4).map(move |k| format!("damper.{axle}.d{k}")))
        .collect();
    let x: Vec<f64> = names
        .iter()
        .map(|n| s["knee"]["design"][n.as_str()].as_f64().unwrap())
        .collect();
    for (j, v) in [22.0, 24.0, 26.0, 28.0].iter().enumerate() {
        // The nominal problem at that speed, simulated on its own.
        let (r, raw) = ratios(&fmu, hopa_at(*v), &x);
        let row = &rows[1 + 4 + j];
        assert_eq!(row[0], "knee");
        assert_eq!(row[2].parse::<f64>().unwrap(), *v);
        for k in 0..2 {
            let w: f64 = row[3 + k].parse().unwrap();
            assert!(
                (w - r[k]).abs() < 1e-14,
                "v0 = {v}: w{} {w} against {}",
                k + 1,
                r[k]
            );
            assert_eq!(row[5 + k].parse::<f64>().unwrap(), raw[k]);
        }
        assert_eq!(rows[1 + j][3], "1");
    }
    assert!(read(&out.join("report.html")).contains("Against vehicle.v0"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn every_algorithm_runs_robust_problems() {
    // NSGA-III, gamultiobj and EGO on the robust hopa problem: each knee is reproduced bit
    // for bit from the run record, so each search saw the robust objectives.
    let d = tmp("algorithms");
    let problem = example("robust-hopa.toml");
    for algorithm in ["nsga3", "gamultiobj", "ego", "auto"] {
        let out = d.join(algorithm);
        let o = cli(
            "optimise --problem {} --algorithm {} --evals 120 --pop 20 --seed 2 --out {}",
            &[&problem, &algorithm, &out],
        );
        assert!(o.status.success(), "{algorithm}: {}", err(&o));
        let s = json(&out.join("summary.json"));
        assert_eq!(s["evaluations"], 120, "{algorithm}");
        assert_eq!(
            s["simulations"].as_u64().unwrap(),
            8 * (120 - s["cache_hits"].as_u64().unwrap()),
            "{algorithm}"
        );
        let o = cli(
            "simulate --design {} --out {}",
            &[
                &format!("{}:knee", out.join("summary.json").display()),
                &d.join(format!("{algorithm}-sim")),
            ],
        );
        assert!(o.status.success(), "{algorithm}: {}", err(&o));
        assert!(
            String::from_utf8_lossy(&o.stdout).contains("reproduced bit for bit"),
            "{algorithm}: {}",
            String::from_utf8_lossy(&o.stdout)
        );
        assert_reproduced_exactly(&out, "knee", &d.join(format!("{algorithm}-sim")));
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// docs/robust.md: designs of several runs on the same car and problem (a robust run's
/// samples aside) are compared in one `robustness`, told apart by their run folders; a run
/// of another problem is refused, naming both (issue 42 item 19: this was never tested).
#[test]
fn designs_of_several_runs_are_compared_side_by_side() {
    let d = tmp("several-runs");
    let (nominal, robust, other) = (d.join("m-nom"), d.join("m-rob"), d.join("m-two"));
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples");
    cli_ok(
        "optimise --algorithm nsga2 --evals 40 --pop 8 --out {}",
        &[&nominal],
    );
    cli_ok(
        "optimise --problem {} --algorithm nsga2 --evals 16 --pop 8 --out {}",
        &[&examples.join("robust-hopa.toml"), &robust],
    );
    cli_ok(
        "optimise --problem {} --algorithm nsga2 --evals 16 --pop 8 --out {}",
        &[&examples.join("two-bumps.toml"), &other],
    );
    let set1 = |run: &Path| format!("{}:set1", run.join("summary.json").display());
    let out = d.join("compared");
    cli_ok(
        "robustness --design {} --design {} --samples 4 --tolerance damper.*=5 --out {}",
        &[&set1(&nominal), &set1(&robust), &out],
    );
    let rows = common::csv(&out.join("robustness.csv"));
    let count = |label: &str| rows.iter().filter(|r| r[0] == label).count();
    assert_eq!(
        (count("set0"), count("m-nom/set1"), count("m-rob/set1")),
        (4, 4, 4),
        "{rows:?}"
    );
    let o = cli(
        "robustness --design {} --design {} --samples 4 --tolerance damper.*=5 --out {}",
        &[&set1(&nominal), &set1(&other), &d.join("refused")],
    );
    common::says(&o, 2, &["comes from another run than --design", "m-two"]);
    let _ = std::fs::remove_dir_all(&d);
}
