//! `orca-opt simulate`, `info` and `export-fmu`: the exported FMU imports and simulates;
//! info describes an FMU as its model description does; a design from the optimiser is
//! simulated over set0; a third-party FMU runs on its DefaultExperiment step, gets a plot of
//! every output and refuses the car's scenarios; an FMU that ends the simulation itself
//! (Discard with fmi2Terminated) ends the run with its last sample and exit 0; NaN outputs
//! are reported; several designs overlay in one report; an earlier simulation is never
//! overwritten silently.

mod common;
use common::{
    assert_usage, cli, cli_ok, dir as tmp, err, err as stderr, export, has_all, run, says,
};
use std::path::{Path, PathBuf};
use std::process::Output;

#[test]
fn exported_fmu_imports_and_simulates() {
    let d = tmp("export");
    let fmu_path = export(&d);
    let fmu = orca_optimiser::fmu::Fmu::open(&fmu_path).unwrap();
    assert_eq!(fmu.description.model_identifier, "OrcaRallyCar");
    assert_eq!(
        Some(fmu.description.guid.clone()),
        orca_optimiser::orca::embedded::guid()
    );
    let out = d.join("sim");
    // The prototype's parameters (the first calibration), so that its 11.90 deg holds
    // whatever the start values are.
    let set: Vec<String> = orca_optimiser::orca::calibrate::first_calibration_values()
        .into_iter()
        .flat_map(|(n, v)| ["--set".to_string(), format!("{n}={v}")])
        .collect();
    let mut args = vec![
        "simulate",
        "--fmu",
        fmu_path.to_str().unwrap(),
        "--scenario",
        "hopa",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(set.iter().map(String::as_str));
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert!(header.contains(&"body.pitch") && header.contains(&"seat.az"));
    assert_eq!(csv.lines().count(), 1 + 1601);
    for f in [
        "pitch.svg",
        "pitch.png",
        "seat_acceleration.png",
        "strokes.svg",
        "normal_loads.png",
        "report.html",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let pitch = common::printed(&o, "objective.peak_pitch");
    assert!((pitch.to_degrees() - 11.90).abs() < 0.12, "{pitch}");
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

/// The time column of a timeseries.csv.
fn times(path: &Path) -> Vec<f64> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect()
}

/// A folder `name` with the mock FMU of `mode` at the default step `step`, and the path of
/// the output folder in it.
fn fmu_in(name: &str, mode: u32, step: &str) -> (PathBuf, PathBuf, PathBuf) {
    let d = common::dir(name);
    let fmu = common::build_with(mode, &d, &with_step(step));
    let out = d.join("out");
    (d, fmu, out)
}

fn with_step(step: &str) -> String {
    common::XML.replace(
        "<DefaultExperiment startTime=\"0\" stopTime=\"1\"/>",
        &format!("<DefaultExperiment startTime=\"0\" stopTime=\"1\" stepSize=\"{step}\"/>"),
    )
}

#[test]
fn a_third_party_fmu_runs_on_its_default_experiment() {
    let d = common::dir("sim-default");
    let xml = with_step("0.125");
    assert!(xml.contains("stepSize=\"0.125\""));
    let fmu = common::build_with(0, &d, &xml);
    let out = d.join("out");
    cli_ok("simulate --fmu {} --out {}", &[&fmu, &out]);
    let t = times(&out.join("timeseries.csv"));
    assert_eq!(t, (0..=8).map(|k| k as f64 * 0.125).collect::<Vec<_>>());
    // A plot of every output, static and interactive.
    for f in [
        "f1.svg",
        "f1.png",
        "f2.svg",
        "f2.png",
        "report.html",
        "plotly.min.js",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("Outputs at the stop time") && html.contains("Plotly.newPlot"));
    // --step still overrides; --scenario is the car's and is refused.
    cli_ok(
        "simulate --fmu {} --step 0.5 --out {} --force",
        &[&fmu, &out],
    );
    assert_eq!(times(&out.join("timeseries.csv")), [0.0, 0.5, 1.0]);
    let o = cli("simulate --fmu {} --scenario hopa --out {}", &[&fmu, &out]);
    says(&o, 2, &["--scenario hopa: scenarios set the road and speed of the bundled car model; Tiny has none"]);
}

#[test]
fn an_earlier_simulation_is_never_overwritten_silently() {
    let (d, fmu, out) = fmu_in("sim-keep", 0, "0.125");
    let sim = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "--fmu",
            fmu.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        run(&args)
    };
    assert!(sim(&[]).status.success());
    let first = std::fs::read(out.join("timeseries.csv")).unwrap();
    // A second simulation into the same folder goes to out-2 and says so.
    let o = sim(&["--step", "0.5"]);
    says(
        &o,
        0,
        &["holds an earlier result; writing this run to", "out-2"],
    );
    assert_eq!(std::fs::read(out.join("timeseries.csv")).unwrap(), first);
    assert_eq!(
        times(&d.join("out-2").join("timeseries.csv")),
        [0.0, 0.5, 1.0]
    );
    // A run that fails names no folder it would have written, and writes none (issue 42
    // item 8: it said "writing this run to .../out-3").
    let o = sim(&["--set", "no.such.variable=1"]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert!(!err(&o).contains("writing this run to"), "{}", err(&o));
    assert!(!d.join("out-3").exists());
    // A third goes to out-3; --force overwrites the folder named.
    assert!(sim(&["--step", "0.25"]).status.success());
    assert_eq!(times(&d.join("out-3").join("timeseries.csv")).len(), 5);
    assert!(sim(&["--step", "0.5", "--force"]).status.success());
    assert_eq!(times(&out.join("timeseries.csv")), [0.0, 0.5, 1.0]);
}

#[test]
fn an_fmu_that_ends_the_simulation_keeps_its_last_sample() {
    let (d, fmu, out) = fmu_in("sim-terminated", 5, "0.2");
    let o = cli("simulate --fmu {} --out {}", &[&fmu, &out]);
    says(
        &o,
        0,
        &["the FMU ended the simulation at t = 0.5 (fmi2Terminated)"],
    );
    // 0, 0.2, 0.4, then the step to 0.6 is cut at 0.5 by the FMU: its sample is kept.
    let t = times(&out.join("timeseries.csv"));
    assert_eq!(t.len(), 4, "{t:?}");
    assert!((t[3] - 0.5).abs() < 1e-12, "{t:?}");
    // A plain Discard without fmi2Terminated is still a failure (mode 1 returns Error).
    let bad = common::build_with(1, &d, &with_step("0.2"));
    let o = cli(
        "simulate --fmu {} --set x=0.9 --out {}",
        &[&bad, &d.join("bad")],
    );
    says(&o, 1, &["the simulation stopped at t = 0"]);
    // And a plain Discard (mode 6: fmi2Discard with fmi2Terminated false) is a failure too,
    // not an end of the simulation.
    let discard = common::build_with(6, &d, &with_step("0.2"));
    let o = cli(
        "simulate --fmu {} --set x=0.9 --out {}",
        &[&discard, &d.join("discard")],
    );
    says(&o, 1, &["the simulation stopped at t = 0"]);
    assert!(!err(&o).contains("ended the simulation"), "{}", err(&o));
}

#[test]
fn nan_outputs_are_reported() {
    let (_, fmu, out) = fmu_in("sim-nan", 2, "0.25");
    let o = cli("simulate --fmu {} --set x=0.8 --out {}", &[&fmu, &out]);
    let e = err(&o);
    assert!(e.contains("warning: output f1 is NaN from t = 0.25"), "{e}");
    assert!(e.contains("warning: output f2 is NaN from t = 0.25"), "{e}");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("Warning: output f1 is NaN from t = 0.25."));
}

#[test]
fn several_designs_overlay_with_set0() {
    let d = common::dir("sim-designs");
    let opt = d.join("opt");
    cli_ok(
        "optimise --algorithm nsga2 --evals 120 --pop 20 --out {}",
        &[&opt],
    );
    let summary = opt.join("summary.json");
    let pareto = opt.join("pareto.csv");
    let out = d.join("sim");
    let o = cli_ok(
        "simulate --design {} --design {} --out {}",
        &[
            &format!("{}:set1", summary.display()),
            &format!("{}:3", pareto.display()),
            &out,
        ],
    );
    for f in [
        "timeseries.csv",
        "timeseries-row-3.csv",
        "timeseries-set0.csv",
    ] {
        assert_eq!(times(&out.join(f)).len(), 1601, "{f}");
    }
    // Row 3's parameters give its pareto.csv objectives: w1 = peak pitch / set0's.
    let peak = |f: &str| common::last_value(&out.join(f), "objective.peak_pitch");

    let row3: Vec<f64> = std::fs::read_to_string(&pareto)
        .unwrap()
        .lines()
        .nth(3)
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    let w1 = peak("timeseries-row-3.csv") / peak("timeseries-set0.csv");
    assert!((w1 - row3[8]).abs() < 1e-9, "{w1} vs {}", row3[8]);
    // units.csv names the unit of every column of the time series, as the FMU declares it.
    let units = std::fs::read_to_string(out.join("units.csv")).unwrap();
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let columns: Vec<&str> = series.lines().next().unwrap().split(',').collect();
    let listed: Vec<&str> = units
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(listed, columns);
    has_all(
        &units,
        &[
            "\nbody.pitch,rad,deg,",
            "\nseat.az,m/s2,g,",
            "\ntyre.rear.Fz,N,kN,1e-3,0\n",
            "\nsuspension.rear.stroke,m,m,1,0\n",
        ],
    );
    let svg = std::fs::read_to_string(out.join("pitch.svg")).unwrap();
    has_all(
        &svg,
        &[
            "body.pitch (set1)",
            "body.pitch (row 3)",
            "body.pitch (set0)",
        ],
    );
    // The terminal shows the display unit beside the SI value.
    let stdout = String::from_utf8_lossy(&o.stdout);
    let line = stdout
        .lines()
        .find(|l| l.starts_with("objective.peak_pitch"))
        .unwrap();
    assert!(
        line.contains(" rad  (") && line.ends_with(" deg)"),
        "{line}"
    );
    // The same design twice is refused.
    let o = cli(
        "simulate --design {} --design {} --out {}",
        &[
            &format!("{}:set1", summary.display()),
            &format!("{}:set1", summary.display()),
            &out,
        ],
    );
    says(&o, 2, &["set1 is given twice"]);
}
