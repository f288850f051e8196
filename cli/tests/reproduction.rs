//! One design, one car: `simulate --design` on the files `optimise` wrote reproduces the
//! stored objectives bit for bit on the run's own car (its run record), for the paper
//! problem, measured dampers, the chassis problem and a third-party FMU; design files without
//! a record, from two runs or for another FMU build are refused; file names resolve against
//! the current folder (`--set`) or the problem file's folder, and are checked up front.

mod common;
use common::OutputWithin;

use common::{csv, dir as tmp, err, json, says, words};
use std::path::{Path, PathBuf};
use std::process::Output;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Runs orca-opt with `args` in the folder `cwd`.
fn run_in(cwd: &Path, args: &[impl AsRef<std::ffi::OsStr>]) -> Output {
    common::bin().args(args).current_dir(cwd).output_within()
}

/// The row of `file` (1 = first data row) as a map of column name to cell text.
fn row(file: &Path, k: usize) -> Vec<(String, String)> {
    let rows = csv(file);
    rows[0]
        .iter()
        .cloned()
        .zip(rows[k].iter().cloned())
        .collect()
}

/// Simulates `designs` of a finished run and checks, independently of the tool's own
/// "equal" column, that every reproduced objective and raw value is the stored text
/// exactly (the files hold shortest round-trip decimals, so equal text is equal bits).
fn assert_reproduced(run: &Path, designs: &[String], extra: &[&str], out: &Path) -> Output {
    let mut args = vec!["simulate".to_string()];
    for d in designs {
        args.push("--design".into());
        args.push(d.clone());
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    args.push("--out".into());
    args.push(out.display().to_string());
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = run_in(&repo(), &refs);
    assert!(o.status.success(), "{}", err(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("every stored objective and raw value is reproduced bit for bit"),
        "{stdout}"
    );
    let table = csv(&out.join("reproduction.csv"));
    assert_eq!(
        table[0],
        ["design", "quantity", "stored", "reproduced", "equal"]
    );
    let summary = json(&run.join("summary.json"));
    let names: Vec<String> = summary["objectives"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .chain(
            summary["baseline"]["raw_names"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_str().unwrap().to_string()),
        )
        .collect();
    let mut checked = 0;
    for d in designs {
        let (file, which) = d.rsplit_once(':').unwrap();
        let stored: Vec<String> = if file.ends_with(".json") {
            let e = &summary[which];
            e["w"]
                .as_array()
                .unwrap()
                .iter()
                .chain(e["raw"].as_array().unwrap())
                .map(|v| v.as_f64().unwrap())
                .map(|x| x.to_string())
                .collect()
        } else {
            let r = row(Path::new(file), which.parse().unwrap());
            names
                .iter()
                .map(|n| r.iter().find(|(h, _)| h == n).unwrap().1.clone())
                .collect()
        };
        let label_rows: Vec<&Vec<String>> =
            table[1..].iter().skip(checked).take(names.len()).collect();
        assert_eq!(
            label_rows.len(),
            names.len(),
            "{d}: rows of reproduction.csv"
        );
        for ((r, n), s) in label_rows.iter().zip(&names).zip(&stored) {
            assert_eq!(&r[1], n, "{d}");
            let (want, got): (f64, f64) = (s.parse().unwrap(), r[3].parse().unwrap());
            assert_eq!(
                want.to_bits(),
                got.to_bits(),
                "{d} {n}: {got} against {want}"
            );
            assert_eq!(r[4], "true", "{d} {n}");
        }
        checked += names.len();
    }
    assert_eq!(
        checked,
        table.len() - 1,
        "every row of reproduction.csv checked"
    );
    o
}

/// Optimises the example problem `name` (optimiser/examples) in `d` with `evals`
/// evaluations of a population of 20; its run folder, `d/run`.
fn optimise_example(d: &Path, name: &str, evals: u32) -> PathBuf {
    let problem = repo().join("optimiser/examples").join(name);
    let line =
        format!("optimise --algorithm nsga2 --problem {{}} --evals {evals} --pop 20 --out run");
    optimise(d, &words(&line, &[&problem]));
    d.join("run")
}

fn optimise(cwd: &Path, args: &[impl AsRef<std::ffi::OsStr>]) {
    let o = run_in(cwd, args);
    assert!(o.status.success(), "{}", err(&o));
}

#[test]
fn the_paper_problem_reproduces_from_every_design_file() {
    let d = tmp("paper");
    let run = d.join("run");
    optimise(
        &d,
        &words(
            "optimise --algorithm nsga2 --evals 100 --pop 20 --out run --threads 2",
            &[],
        ),
    );
    let rec = json(&run.join("run.json"));
    assert_eq!(rec["format"], "orca-opt run record");
    assert_eq!(rec["fmu"]["bundled"], true);
    assert_eq!(rec["problem"]["scenario"][0]["set"]["vehicle.v0"], 25.0);
    let designs = [
        format!("{}:1", run.join("pareto.csv").display()),
        format!("{}:7", run.join("archive.csv").display()),
        format!("{}:set1", run.join("summary.json").display()),
        format!("{}:set0", run.join("summary.json").display()),
    ];
    let out = d.join("sim");
    assert_reproduced(&run, &designs, &[], &out);
    assert!(out.join("timeseries-archive-row-7.csv").exists());
    // The damper shop's targets: one damper's force per setup and axle, the axle's force in
    // setups.csv divided by the stated factor of 4.
    let setups = csv(&run.join("setups.csv"));
    for (setup, axle) in [("set0", "front"), ("set1", "rear"), ("knee", "front")] {
        let text = common::read(&run.join("dyno").join(format!("{setup}-{axle}.csv")));
        assert!(text.starts_with(&format!(
            "# {setup} {axle} damper: the target force of ONE damper"
        )));
        assert!(text.contains("axle force / 4"));
        let at = |v: &str| -> f64 {
            text.lines()
                .find_map(|l| l.strip_prefix(&format!("{v},")))
                .unwrap()
                .parse()
                .unwrap()
        };
        let row = setups.iter().find(|r| r[0] == setup).unwrap();
        for (v, col) in [
            ("1", format!("damper.{axle}.force(1 m/s) [N]")),
            ("-1", format!("damper.{axle}.force(-1 m/s) [N]")),
        ] {
            let k = setups[0].iter().position(|h| *h == col).unwrap();
            let axle_force: f64 = row[k].parse().unwrap();
            assert!(
                (at(v) * 4.0 - axle_force).abs() <= 0.25,
                "{setup} {axle} {v}: {} vs {axle_force}",
                at(v)
            );
        }
    }
    // --scenario must be one of the run's.
    let o = run_in(
        &d,
        &[
            "simulate",
            "--design",
            &designs[0],
            "--scenario",
            "wavy",
            "--out",
            "x",
        ],
    );
    says(&o, 2, &["--scenario wavy: the run's scenarios are hopa"]);
    // --set changes the car: said, and no claim of reproduction.
    let o = run_in(
        &d,
        &[
            "simulate",
            "--design",
            &designs[0],
            "--set",
            "vehicle.v0=22.5",
            "--out",
            "changed",
        ],
    );
    assert!(o.status.success(), "{}", err(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("--set changed the car"), "{stdout}");
    assert!(!stdout.contains("bit for bit"), "{stdout}");
}

#[test]
fn measured_dampers_reproduce_with_their_tables_and_every_scenario() {
    let d = tmp("measured");
    let run = optimise_example(&d, "measured-dampers.toml", 60);
    let rec = json(&run.join("run.json"));
    let table = rec["problem"]["fixed"]["damper.front.table"]
        .as_str()
        .unwrap();
    assert!(
        Path::new(table).is_absolute() && table.ends_with("front-damper.csv"),
        "{table}"
    );
    // The damper shop's figures follow the measured curve: set0 (every d = 1) gives the
    // table itself at its points, one damper being a quarter of the axle's force; set1's
    // rebound is d3 times the table's force up to the knee (0.10 m/s, docs/MODEL.md §14)
    // plus d4 times the table's rise beyond it.
    let curve: Vec<(f64, f64)> = common::read(Path::new(table))
        .lines()
        .filter_map(|l| {
            let (v, f) = l.split_once(',')?;
            Some((v.parse().ok()?, f.parse().ok()?))
        })
        .collect();
    let at = |v: f64| curve.iter().find(|p| p.0 == v).map(|p| p.1);
    let dyno = common::read(&run.join("dyno").join("set0-front.csv"));
    let mut knots = 0;
    for line in dyno.lines().skip(2) {
        let (v, f) = line.split_once(',').unwrap();
        let (v, f): (f64, f64) = (v.parse().unwrap(), f.parse().unwrap());
        if let Some(t) = at(v) {
            assert!(
                (4.0 * f - t).abs() <= 0.2 + 1e-9,
                "set0 at {v}: {f} x 4 against {t}"
            );
            knots += 1;
        }
    }
    assert!(knots >= 8, "{knots} table points among the dyno velocities");
    let setups = common::read(&run.join("setups.csv"));
    let header: Vec<&str> = setups.lines().next().unwrap().split(',').collect();
    let set1: Vec<f64> = setups
        .lines()
        .find(|l| l.starts_with("set1,"))
        .unwrap()
        .split(',')
        .skip(1)
        .map(|c| c.parse().unwrap())
        .collect();
    let col = |n: &str| set1[header.iter().position(|h| *h == n).unwrap() - 1];
    let (d3, d4) = (col("damper.front.d3"), col("damper.front.d4"));
    assert!(
        (d3 - 1.0).abs() > 1e-3 || (d4 - 1.0).abs() > 1e-3,
        "set1 moved the front rebound"
    );
    let knee = at(0.1).unwrap();
    for v in [0.05, 1.0, 2.0, 3.0] {
        let expect = if v <= 0.1 {
            d3 * at(v).unwrap()
        } else {
            d3 * knee + d4 * (at(v).unwrap() - knee)
        };
        let got = col(&format!("damper.front.force({v} m/s) [N]"));
        assert!(
            (got - expect).abs() <= 0.05 + 1e-9,
            "set1 at {v}: {got} against {expect}"
        );
    }
    let page = common::read(&run.join("setup-set1.html"));
    assert!(
        page.contains(">Damper forces</h2>")
            && page.contains("front dampers: force-velocity backbone")
    );
    let out = d.join("sim");
    let designs = [
        format!("{}:2", run.join("pareto.csv").display()),
        format!("{}:knee", run.join("summary.json").display()),
    ];
    assert_reproduced(&run, &designs, &[], &out);
    // Two scenarios: each in its own folder, with set0 overlaid.
    for sub in ["hopa", "ISO-C--20-m-s"] {
        assert!(out.join(sub).join("timeseries-set0.csv").exists(), "{sub}");
        let html = common::read(&out.join(sub).join("report.html"));
        assert!(
            html.contains("damper.front.table"),
            "{sub}: settings listed"
        );
        assert!(
            html.contains("Reproduction of the stored objectives"),
            "{sub}"
        );
    }
    // One scenario picked.
    let one = d.join("one");
    assert_reproduced(&run, &designs[..1], &["--scenario", "hopa"], &one);
    assert!(one.join("timeseries.csv").exists() && !one.join("hopa").exists());
    // Without its run record a design file is refused, never simulated on defaults.
    std::fs::rename(run.join("run.json"), d.join("kept.json")).unwrap();
    let o = run_in(&d, &["simulate", "--design", &designs[0], "--out", "no"]);
    says(&o, 2, &["run.json is missing"]);
    assert!(!d.join("no").exists(), "nothing simulated");
    std::fs::rename(d.join("kept.json"), run.join("run.json")).unwrap();
    // Designs of two runs are not overlaid on one car.
    let other = d.join("other");
    optimise(
        &d,
        &words(
            "optimise --algorithm nsga2 --evals 40 --pop 20 --out other",
            &[],
        ),
    );
    let o = run_in(
        &d,
        &[
            "simulate",
            "--design",
            &designs[0],
            "--design",
            &format!("{}:1", other.join("pareto.csv").display()),
            "--out",
            "mixed",
        ],
    );
    says(&o, 2, &["comes from another run"]);
    // A record for another build of the FMU is refused.
    let path = run.join("run.json");
    let text = common::read(&path);
    let guid = rec["fmu"]["guid"].as_str().unwrap();
    std::fs::write(
        &path,
        text.replace(guid, "{00000000-0000-0000-0000-000000000000}"),
    )
    .unwrap();
    let o = run_in(&d, &["simulate", "--design", &designs[0], "--out", "guid"]);
    says(&o, 2, &["with GUID {00000000-0000-0000-0000-000000000000}"]);
}

#[test]
fn the_chassis_problem_reproduces() {
    let d = tmp("chassis");
    let run = optimise_example(&d, "chassis.toml", 40);
    let designs = [format!("{}:1", run.join("pareto.csv").display())];
    assert_reproduced(&run, &designs, &["--scenario", "wavy"], &d.join("sim"));
}

#[test]
fn a_third_party_fmu_reproduces_with_its_fixed_values() {
    let d = tmp("external");
    let fmu = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
    let problem = d.join("osc.toml");
    std::fs::write(
        &problem,
        format!(
            "{}\n[fixed]\nn_sub = 5\nlabel = \"optimised\"\n",
            common::OSCILLATOR_PROBLEM
        ),
    )
    .unwrap();
    let run = d.join("run");
    optimise(
        &d,
        &words(
            "optimise --algorithm nsga2 --fmu {} --problem {} --evals 80 --pop 20 --out run",
            &[&fmu, &problem],
        ),
    );
    let rec = json(&run.join("run.json"));
    assert_eq!(rec["fmu"]["bundled"], false);
    assert_eq!(rec["problem"]["fixed"]["n_sub"], 5);
    let designs = [
        format!("{}:1", run.join("pareto.csv").display()),
        format!("{}:set0", run.join("summary.json").display()),
    ];
    // The record names the FMU: no --fmu needed.
    assert_reproduced(&run, &designs, &[], &d.join("sim"));
}

#[test]
fn file_names_resolve_where_they_were_written_and_are_checked_first() {
    let d = tmp("paths");
    // --set with a name relative to the current folder (the README's command).
    let o = run_in(
        &repo(),
        &words("simulate --set road.profile=4 --set road.file=optimiser/examples/data/stage-road.csv --out {}", &[&d.join("road")]),
    );
    assert!(o.status.success(), "{}", err(&o));
    // A missing file: exit 2 before any simulation, the name as written.
    let o = run_in(
        &d,
        &words(
            "simulate --set damper.front.table=front.csv --out missing",
            &[],
        ),
    );
    says(
        &o,
        2,
        &["--set damper.front.table=\"front.csv\": no such file"],
    );
    assert!(!d.join("missing").exists());
    // A problem file named without a folder resolves its data files against its own folder.
    let examples = repo().join("optimiser/examples");
    let o = run_in(
        &examples,
        &words(
            "optimise --algorithm nsga2 --problem measured-dampers.toml --evals 20 --pop 20 --out {}",
            &[&d.join("bare")],
        ),
    );
    assert!(o.status.success(), "{}", err(&o));
    let bad = d.join("bad.toml");
    std::fs::write(
        &bad,
        common::read(&examples.join("measured-dampers.toml"))
            .replace(
                "data/front-damper.csv",
                &examples.join("data/front-damper.csv").display().to_string(),
            )
            .replace("data/rear-damper.csv", "data/no-such.csv"),
    )
    .unwrap();
    let o = run_in(
        &d,
        &words(
            "optimise --algorithm nsga2 --problem bad.toml --evals 20 --out bad",
            &[],
        ),
    );
    says(&o, 2, &["problem file bad.toml: fixed value damper.rear.table = \"data/no-such.csv\": no such file"]);
    assert!(!d.join("bad").exists(), "refused before any simulation");
}

#[test]
fn a_rest_point_with_a_residue_force_is_read_as_zero() {
    let d = tmp("residue");
    let table = |rest: &str| {
        format!(
            "velocity,force\n-1,-9000\n-0.5,-5000\n-0.1,-1500\n0,{rest}\n0.1,2000\n0.5,7000\n1,12000\n"
        )
    };
    // A table computed from a formula: 6e-54 N at rest.
    std::fs::write(d.join("formula.csv"), table("6e-54")).unwrap();
    // Dyno friction of 50 N (0.4 % of the largest force).
    std::fs::write(d.join("dyno.csv"), table("50")).unwrap();
    // 1,500 N at rest (12.5 %) is no residue: still the wrong sign.
    std::fs::write(d.join("wrong.csv"), table("1500")).unwrap();
    for (file, ok) in [
        ("formula.csv", true),
        ("dyno.csv", true),
        ("wrong.csv", false),
    ] {
        let o = run_in(
            &d,
            &[
                "simulate",
                "--set",
                &format!("damper.front.table={file}"),
                "--out",
                &format!("out-{file}"),
            ],
        );
        if ok {
            assert!(o.status.success(), "{file}: {}", err(&o));
        } else {
            assert!(!o.status.success(), "{file}");
            assert!(
                err(&o).contains("has the wrong sign"),
                "{file}: {}",
                err(&o)
            );
        }
    }
}

#[test]
fn the_problem_template_runs_to_the_built_in_result() {
    let d = tmp("template");
    for (scenario, valves) in [("hopa", "2"), ("wavy", "4")] {
        let o = run_in(
            &d,
            &words("problem --scenario {} --valves {}", &[&scenario, &valves]),
        );
        assert!(o.status.success(), "{}", err(&o));
        let file = d.join(format!("{scenario}.toml"));
        std::fs::write(&file, &o.stdout).unwrap();
        assert!(String::from_utf8_lossy(&o.stdout).starts_with("# The paper's"));
        let common = words("--evals 60 --pop 20 --seed 5", &[]);
        let built_in = format!("builtin-{scenario}");
        let from_file = format!("file-{scenario}");
        optimise(
            &d,
            &[
                &words(
                    "optimise --algorithm nsga2 --scenario {} --valves {} --out {}",
                    &[&scenario, &valves, &built_in],
                )[..],
                &common[..],
            ]
            .concat(),
        );
        optimise(
            &d,
            &[
                &words(
                    "optimise --algorithm nsga2 --problem {} --out {}",
                    &[&file, &from_file],
                )[..],
                &common[..],
            ]
            .concat(),
        );
        assert_eq!(
            common::read(&d.join(&built_in).join("pareto.csv")),
            common::read(&d.join(&from_file).join("pareto.csv")),
            "{scenario}"
        );
    }
}

#[test]
fn a_run_too_long_to_sample_is_refused_before_it_starts() {
    let d = tmp("huge");
    // 1e8 s in 1 ms steps (as the Roberts Reference FMU's stopTime would ask): refused with
    // the count, never an allocation abort.
    let o = run_in(&d, &words("simulate --stop 1e8 --out huge", &[]));
    says(&o, 2, &["gives 100000000000 samples"]);
    assert!(!d.join("huge").exists());
    // The same in a problem file's scenario.
    let problem = d.join("long.toml");
    std::fs::write(
        &problem,
        common::PROBLEM.replace("stop = 1.0\nstep = 0.25", "stop = 1e8\nstep = 1e-3"),
    )
    .unwrap();
    let o = run_in(
        &d,
        &words(
            "optimise --algorithm nsga2 --problem {} --out long",
            &[&problem],
        ),
    );
    says(
        &o,
        2,
        &["communication points, more than the limit of 10000000"],
    );
}

#[test]
fn a_scenario_value_out_of_range_is_refused_up_front() {
    let d = tmp("range");
    let problem = d.join("iso9.toml");
    std::fs::write(
        &problem,
        common::read(&repo().join("optimiser/examples/chassis.toml"))
            .replace("\"road.iso_class\" = 4", "\"road.iso_class\" = 9"),
    )
    .unwrap();
    let o = run_in(
        &d,
        &words(
            "optimise --algorithm nsga2 --problem {} --out iso9",
            &[&problem],
        ),
    );
    says(
        &o,
        2,
        &["scenario ISO D, 15 m/s: road.iso_class = 9 is outside the variable's range [1, 8]"],
    );
    assert!(!d.join("iso9").join("archive.csv").exists());
}

#[test]
fn a_measured_table_far_from_set0_is_warned_about() {
    let d = tmp("scale");
    let examples = repo().join("optimiser/examples");
    let quarter: String = common::read(&examples.join("data/front-damper.csv"))
        .lines()
        .map(|l| match l.split_once(',') {
            Some((v, f)) if f.trim().parse::<f64>().is_ok() => {
                format!("{v},{}\n", f.trim().parse::<f64>().unwrap() / 4.0)
            }
            _ => format!("{l}\n"),
        })
        .collect();
    std::fs::write(d.join("one-damper.csv"), quarter).unwrap();
    let problem = |front: &str| {
        common::read(&examples.join("measured-dampers.toml"))
            .replace("\"data/front-damper.csv\"", &format!("{front:?}"))
            .replace(
                "\"data/rear-damper.csv\"",
                &format!(
                    "{:?}",
                    examples.join("data/rear-damper.csv").display().to_string()
                ),
            )
    };
    let args = "--evals 20 --pop 20";
    std::fs::write(d.join("quarter.toml"), problem("one-damper.csv")).unwrap();
    let o = run_in(
        &d,
        &words(
            &format!("optimise --algorithm nsga2 --problem quarter.toml --out q {args}"),
            &[],
        ),
    );
    says(
        &o,
        0,
        &[
            "warning: damper.front.table (",
            "about 1/4 of set0's: one damper's dyno forces?",
        ],
    );
    assert!(!err(&o).contains("damper.rear.table ("), "{}", err(&o));
    // The example's own tables are the axle's: no warning.
    let own = examples.join("data/front-damper.csv").display().to_string();
    std::fs::write(d.join("own.toml"), problem(&own)).unwrap();
    let o = run_in(
        &d,
        &words(
            &format!("optimise --algorithm nsga2 --problem own.toml --out o {args}"),
            &[],
        ),
    );
    assert!(o.status.success(), "{}", err(&o));
    assert!(!err(&o).contains("warning: damper."), "{}", err(&o));
}
