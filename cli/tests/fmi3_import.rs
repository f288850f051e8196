//! orca-opt on FMI 3.0 Co-Simulation FMUs: `info`, `simulate` and `optimise` on the
//! fmi-import oscillator FMU packed as FMI 3.0, checked against the closed-form step
//! response and against the same library packed as FMI 2.0 (results identical).

mod common;

use common::{cli, cli_ok, dir as tmp, err, run, says, OSCILLATOR_PROBLEM};
use fmi_import::testing::{oscillator_fmu, oscillator_library, write_fmu, OSCILLATOR_FMI3_XML};
use fmi_import::FmiVersion;
use std::path::{Path, PathBuf};

fn fmu(v: FmiVersion) -> String {
    oscillator_fmu(v).unwrap().display().to_string()
}

fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (head, rows)
}

#[test]
fn info_describes_an_fmi3_fmu() {
    let o = cli_ok("info --fmu {} --json", &[&fmu(FmiVersion::V3)]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(doc["fmi_version"], "3.0");
    assert_eq!(doc["guid"], "{8c4e810f-3df3-4a00-8276-176fa3c8a0e0}");
    assert_eq!(doc["platforms"][0], "x86_64-linux");
    let vars = doc["variables"].as_array().unwrap();
    let k = vars.iter().find(|v| v["name"] == "k").unwrap();
    assert_eq!(
        (&k["type"], &k["causality"], &k["unit"]),
        (&"Float64".into(), &"parameter".into(), &"N/m".into())
    );
    let n = vars.iter().find(|v| v["name"] == "n_sub").unwrap();
    assert_eq!(n["type"], "Int32");
    let x = vars.iter().find(|v| v["name"] == "x").unwrap();
    assert_eq!(
        (&x["unit"], &x["display_unit"]),
        (&"m".into(), &"mm".into())
    );
    let text = cli("info --fmu {}", &[&fmu(FmiVersion::V3)]);
    assert!(String::from_utf8_lossy(&text.stdout).contains("FMI version      3.0 (CoSimulation)"));
}

#[test]
fn simulate_matches_the_closed_form_and_the_fmi2_packing() {
    let (k, c) = (9.0f64, 1.2f64);
    let mut results = Vec::new();
    for v in [FmiVersion::V2, FmiVersion::V3] {
        let out = tmp(&format!("sim{v}"));
        let o = cli("simulate --fmu {} --set {} --set {} --set n_sub=20 --set damped=true --set {} --stop 2 --out {}", &[&fmu(v), &format!("k={k}"), &format!("c={c}"), &"label=from orca-opt", &out]);
        assert!(o.status.success(), "{v}: {}", err(&o));
        results.push(csv(&out.join("timeseries.csv")));
    }
    assert_eq!(results[0], results[1], "FMI 2.0 and FMI 3.0 runs differ");
    let (head, rows) = &results[1];
    assert_eq!(head, &["time", "x", "v", "peak", "iae"]);
    assert_eq!(rows.len(), 201, "DefaultExperiment step 0.01 s to 2 s");
    let w = k.sqrt();
    let z = c / (2.0 * w);
    let wd = w * (1.0 - z * z).sqrt();
    for r in rows {
        let t = r[0];
        let exact = 1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
        assert!(
            (r[1] - exact).abs() < 1e-9,
            "t = {t}: {} against {exact}",
            r[1]
        );
    }
}

#[test]
fn an_fmi3_fmu_that_ends_itself_keeps_its_last_sample() {
    let out = tmp("term");
    let o = cli_ok(
        "simulate --fmu {} --set terminate_at=0.5 --out {}",
        &[&fmu(FmiVersion::V3), &out],
    );
    assert!(
        err(&o).contains("the FMU ended the simulation at t = 0.5 (terminateSimulation)"),
        "{}",
        err(&o)
    );
    let (_, rows) = csv(&out.join("timeseries.csv"));
    assert_eq!(rows.last().unwrap()[0], 0.5);
}

/// The oscillator problem with fixed values of an Int32 and a String parameter.
fn oscillator_problem() -> String {
    format!("{OSCILLATOR_PROBLEM}\n[fixed]\nn_sub = 5\nlabel = \"optimised\"\n")
}

#[test]
fn optimise_an_fmi3_fmu_as_its_fmi2_twin() {
    let mut fronts = Vec::new();
    for v in [FmiVersion::V2, FmiVersion::V3] {
        let out = tmp(&format!("opt{v}"));
        let problem = out.join("problem.toml");
        std::fs::write(&problem, oscillator_problem()).unwrap();
        let o = cli(
            "optimise --algorithm nsga2 --fmu {} --problem {} --evals 600 --pop 40 --threads 2 --no-isolate --out {}",
            &[&fmu(v), &problem, &out.join("run")],
        );
        assert!(o.status.success(), "{v}: {}", err(&o));
        fronts.push(std::fs::read_to_string(out.join("run/pareto.csv")).unwrap());
    }
    assert_eq!(
        fronts[0], fronts[1],
        "the same model gives the same front in both standards"
    );
    let (head, rows) = csv_text(&fronts[1]);
    let (ik, ic) = (col(&head, "k"), col(&head, "c"));
    let (io, ie) = (col(&head, "overshoot"), col(&head, "error"));
    assert!(rows.len() >= 10, "{} front points", rows.len());
    // Independent check of every front point: the peak of an underdamped step response is
    // 1 + exp(-z pi / sqrt(1 - z^2)) with z = c / (2 sqrt k), reached at pi / wd; the
    // objective is it divided by set0's (k = 4, c = 0.8). The FMU samples the peak at its
    // RK4 substeps (4 ms), so it may read up to about 1e-3 low.
    let peak = |k: f64, c: f64| {
        let z = c / (2.0 * k.sqrt());
        1.0 + (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp()
    };
    let mut checked = 0;
    for r in &rows {
        let (k, c) = (r[ik], r[ic]);
        let z = c / (2.0 * k.sqrt());
        if z < 0.95 && std::f64::consts::PI / (k.sqrt() * (1.0 - z * z).sqrt()) < 3.9 {
            let expected = peak(k, c) / peak(4.0, 0.8);
            assert!(
                (r[io] - expected).abs() < 1e-3,
                "k {k}, c {c}: {} against {expected}",
                r[io]
            );
            checked += 1;
        } else if z > 1.05 {
            // Overdamped: x rises monotonically, so the peak is x(4 s), with the real roots
            // r1, r2 = -w (z -+ sqrt(z^2 - 1)).
            let w = k.sqrt();
            let (r1, r2) = (
                -w * (z - (z * z - 1.0).sqrt()),
                -w * (z + (z * z - 1.0).sqrt()),
            );
            let x4 = 1.0 - (r2 * (r1 * 4.0).exp() - r1 * (r2 * 4.0).exp()) / (r2 - r1);
            let expected = x4 / peak(4.0, 0.8);
            assert!(
                (r[io] - expected).abs() < 1e-6,
                "k {k}, c {c}: {} against {expected}",
                r[io]
            );
            checked += 1;
        }
    }
    assert!(
        checked * 10 >= rows.len() * 8,
        "{checked} of {} checked",
        rows.len()
    );
    for a in &rows {
        for b in &rows {
            assert!(
                !(b[io] < a[io] && b[ie] < a[ie]),
                "dominated point in the front"
            );
        }
        assert!(a[ic] >= 0.2 && a[ic] <= 6.0);
    }
}

fn csv_text(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    (head, rows)
}

fn col(head: &[String], name: &str) -> usize {
    head.iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("{name} in {head:?}"))
}

#[test]
fn unsupported_fmi3_types_are_refused_by_name() {
    let d = tmp("types");
    let path = d.join("float32.fmu");
    let xml = OSCILLATOR_FMI3_XML.replace(
        r#"<Float64 name="k" valueReference="1""#,
        r#"<Float32 name="k" valueReference="1""#,
    );
    write_fmu(&path, FmiVersion::V3, &xml, &oscillator_library()).unwrap();
    let problem = d.join("problem.toml");
    std::fs::write(&problem, oscillator_problem()).unwrap();
    let o = cli(
        "optimise --algorithm nsga2 --fmu {} --problem {} --evals 100 --out {}",
        &[&path, &problem, &d.join("run")],
    );
    assert!(!o.status.success());
    let e = err(&o);
    assert!(e.contains("variable \"k\" is of type Float32"), "{e}");
    // A library lacking a function: exit 3, one line naming it.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ]
    .into_iter()
    .map(PathBuf::from)
    .find(|p| p.exists())
    .unwrap();
    let lacking = d.join("lacking.fmu");
    write_fmu(&lacking, FmiVersion::V3, OSCILLATOR_FMI3_XML, &libm).unwrap();
    let o = cli("info --fmu {}", &[&lacking]);
    says(&o, 3, &["required function fmi3GetVersion is missing"]);
}

/// The workspace's own car as an FMI 3.0 FMU (`export-fmu --fmi 3`), imported by orca-opt:
/// its objectives are those of the FMI 2.0 FMU, bit for bit, on the jump and the waves.
#[test]
fn the_cars_fmi3_fmu_gives_the_fmi2_objectives() {
    let d = tmp("car3");
    let fmu3 = d.join("OrcaRallyCar-fmi3.fmu");
    let o = cli_ok("export-fmu --fmi 3 --out {}", &[&fmu3]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("FMI 3.0"));
    let o = cli_ok("info --fmu {} --json", &[&fmu3]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(doc["fmi_version"], "3.0");
    assert_eq!(doc["platforms"][0], "x86_64-linux");
    let wavy = [
        "road.profile=2",
        "road.height=0.05",
        "road.length=2",
        "road.start=1",
        "vehicle.v0=15",
    ];
    for (case, sets) in [("hopa", &[][..]), ("wavy", &wavy[..])] {
        let mut objectives = Vec::new();
        for (label, fmu) in [("2", None), ("3", Some(fmu3.to_str().unwrap()))] {
            let out = d.join(format!("{case}-{label}"));
            let mut args = vec!["simulate", "--stop", "1.6", "--out", out.to_str().unwrap()];
            if let Some(f) = fmu {
                args.extend(["--fmu", f]);
            }
            for s in sets {
                args.extend(["--set", s]);
            }
            let o = run(&args);
            assert!(o.status.success(), "{case} FMI {label}: {}", err(&o));
            let (head, rows) = csv(&out.join("timeseries.csv"));
            let last = rows.last().unwrap().clone();
            let picked: Vec<f64> = head
                .iter()
                .zip(&last)
                .filter(|(h, _)| h.starts_with("objective."))
                .map(|(_, v)| *v)
                .collect();
            assert!(picked.len() >= 5, "{case}: objectives in {head:?}");
            objectives.push(picked);
        }
        assert_eq!(
            objectives[0], objectives[1],
            "{case}: FMI 2.0 and FMI 3.0 differ"
        );
    }
}
