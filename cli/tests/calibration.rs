//! `orca-opt study calibrate` end to end with small budgets: the report's figures checked
//! against the FMU's own objectives and the targets' definitions, a short search that
//! resumes after an interruption, and bad candidates refused by name.

mod common;
use common::OutputWithin;

use common::{csv, dir as tmp, json, words};
use std::path::Path;
use std::process::Command;

fn orca() -> Command {
    common::bin()
}

/// The FMU's own objective `name` of `scenario` with the parameters `set`.
fn objective(scenario: &str, set: &[(String, String)], name: &str, out: &Path) -> f64 {
    let mut c = orca();
    c.args(["simulate", "--scenario", scenario, "--out"])
        .arg(out);
    for (k, v) in set {
        c.args(["--set", &format!("{k}={v}")]);
    }
    let o = c.output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .find(|l| l.starts_with(name))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{name} not printed"))
}

#[test]
fn a_verified_candidate_reports_every_target_with_the_fmus_own_figures() {
    let d = tmp("first");
    let o = orca()
        .args(words("study calibrate --candidate first --verify-seeds 1,2 --verify-evals 200 --verify-pop 20 --threads 2 --out", &[]))
        .arg(&d)
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The first calibration changes nothing: every parameter keeps docs/MODEL.md §14's value.
    let params = csv(&d.join("parameters.csv"));
    assert_eq!(params[0], ["parameter", "first_calibration", "calibrated"]);
    let mut touched: Vec<&str> = orca_optimiser::orca::calibrate::KNOBS
        .iter()
        .flat_map(|k| k.parameters.iter().map(|p| p.0))
        .collect();
    touched.sort_unstable();
    touched.dedup();
    let listed: Vec<&str> = params[1..].iter().map(|r| r[0].as_str()).collect();
    assert_eq!(listed, touched);
    for r in &params[1..] {
        assert_eq!(r[1], r[2], "{r:?}");
    }
    let set: Vec<(String, String)> = params[1..]
        .iter()
        .map(|r| (r[0].clone(), r[1].clone()))
        .collect();
    let s = json(&d.join("summary.json"));
    let fig = |name: &str| s["figures"][name].as_f64().unwrap();
    // The set0 figures come from a 1 kHz trace; the FMU samples its objectives on the same
    // grid, so the peaks agree.
    let pitch = objective("hopa", &set, "objective.peak_pitch", &d.join("sim-hopa"));
    assert!(
        (fig("hopa set0 peak pitch [deg]") - pitch.to_degrees()).abs() < 1e-6,
        "{} vs {}",
        fig("hopa set0 peak pitch [deg]"),
        pitch.to_degrees()
    );
    let az = objective("hopa", &set, "objective.peak_az", &d.join("sim-hopa2"));
    let (a1, a2) = (
        fig("hopa set0 first seat a_z peak [g]"),
        fig("hopa set0 second seat a_z peak [g]"),
    );
    assert!((a1.max(a2) - az / 9.81).abs() < 1e-6, "{a1} {a2} {az}");
    // The prototype's figures (docs/MODEL.md §17.2): 11.90 deg at 0.527 s, 3.91 and 3.63 g,
    // RR stroke -0.143 m and -2.99 m/s; on the waves RR unloaded at 0.40 s.
    for (name, expect, tol) in [
        ("hopa set0 peak pitch [deg]", 11.90, 0.12),
        ("hopa set0 time of peak pitch [s]", 0.527, 0.003),
        ("hopa set0 first seat a_z peak [g]", 3.91, 0.04),
        ("hopa set0 second seat a_z peak [g]", 3.63, 0.04),
        ("hopa set0 RR stroke min [m]", -0.143, 0.002),
        ("hopa set0 RR stroke velocity min [m/s]", -2.99, 0.03),
        ("wavy set0 RR min F_z 0.38-0.42 s [N]", 0.0, 1e-9),
    ] {
        assert!((fig(name) - expect).abs() <= tol, "{name}: {}", fig(name));
    }
    // Per seed, set1 is the best w1 with w2 <= 1, so w2 <= 1, and w1 <= 1 (set0 is in
    // the archive); the median of two seeds is their mean.
    let per_seed = s["per_seed"].as_array().unwrap();
    assert_eq!(per_seed.len(), 2);
    let names: Vec<&str> = s["figures"]
        .as_object()
        .unwrap()
        .keys()
        .map(|k| k.as_str())
        .collect();
    assert_eq!(names.len(), 22);
    let targets = csv(&d.join("targets.csv"));
    assert_eq!(targets.len(), 1 + 18);
    for r in &targets[1..] {
        let per: Vec<f64> = r[4].split(' ').map(|v| v.parse().unwrap()).collect();
        assert_eq!(per.len(), 2);
        let ours: f64 = r[3].parse().unwrap();
        assert!(
            (ours - 0.5 * (per[0] + per[1])).abs() < 1e-3 * (1.0 + ours.abs()),
            "{r:?}"
        );
        if r[0].ends_with("set1 w2") || r[0].ends_with("set2 w1") {
            assert!(per.iter().all(|w| *w <= 1.0), "{r:?}");
        }
        // The verdict follows the goal and tolerance.
        let tol: f64 = r[2].parse().unwrap();
        let met = if let Some(b) = r[1].strip_prefix("<= ") {
            ours <= b.parse::<f64>().unwrap()
        } else if let Some(b) = r[1].strip_prefix(">= ") {
            ours >= b.parse::<f64>().unwrap()
        } else {
            (ours - r[1].parse::<f64>().unwrap()).abs() <= tol + 1e-9
        };
        assert_eq!(r[5] == "met", met, "{r:?}");
    }
    assert!(std::fs::read_to_string(d.join("report.md"))
        .unwrap()
        .contains("## Targets"));
    // Passed: nothing to inspect.
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_short_search_resumes_to_the_same_candidates() {
    let d = tmp("search");
    // `stop`: interrupted by SIGINT (as Ctrl-C) after the first generation of 4 candidates.
    let search = |out: &Path, evals: &str, resume: bool, stop: bool| {
        let mut c = orca();
        c.args(words("study calibrate --evals {} --pop 4 --algorithm nsga2 --inner-evals 100 --inner-pop 8 --verify-seeds {} --threads 2 --out", &[&evals, &""]))
        .arg(out);
        if resume {
            c.arg("--resume");
        }
        if stop {
            c.env("ORCA_OPT_TEST_SIGINT_AFTER_GENERATION", "1");
        }
        let o = c.output_within();
        let e = String::from_utf8_lossy(&o.stderr);
        if stop {
            assert_eq!(o.status.code(), Some(130), "{e}");
            assert!(
                e.contains("interrupted after 4 candidates; continue with --resume"),
                "{e}"
            );
        } else {
            assert!(o.status.success(), "{e}");
        }
    };
    search(&d.join("whole"), "8", false, false);
    search(&d.join("parts"), "8", false, true);
    search(&d.join("parts"), "8", true, false);
    let whole = csv(&d.join("whole").join("candidates.csv"));
    let parts = csv(&d.join("parts").join("candidates.csv"));
    assert_eq!(whole.len(), 1 + 8);
    assert_eq!(whole, parts);
    // The first candidate is the first calibration itself: every multiplier 1.
    assert!(whole[1][..orca_optimiser::orca::calibrate::KNOBS.len()]
        .iter()
        .all(|v| v.parse::<f64>().unwrap() == 1.0));
    // Each candidate's misses are the sums of its figures' squared misses in tolerances,
    // recomputed here from the targets' definitions.
    let col = |name: &str| whole[0].iter().position(|h| h == name).unwrap();
    for r in &whole[1..] {
        let f = |name: &str| r[col(name)].parse::<f64>().unwrap();
        let sq = |x: f64| x * x;
        let jump = sq((f("hopa set0 peak pitch [deg]") - 12.0) / 1.0)
            + sq((f("hopa set0 time of peak pitch [s]") - 0.5) / 0.05)
            + sq((f("hopa set0 first seat a_z peak [g]") - 4.0) / 0.4)
            + sq((f("hopa set0 second seat a_z peak [g]") - 3.5) / 0.35)
            + sq((f("hopa set0 RR stroke min [m]") + 0.15) / 0.02)
            + sq((f("hopa set0 RR stroke velocity min [m/s]") + 3.0) / 0.3)
            + sq((f("hopa 4-way set1 w1") - 0.82) / 0.02)
            + sq((f("hopa 4-way set1 w2") - 1.0).max(0.0) / 0.02)
            + sq((f("hopa 4-way set2 w1") - 1.0).max(0.0) / 0.02)
            + sq((f("hopa 4-way set2 w2") - 0.92) / 0.02)
            + sq(f("hopa 1-way gain beyond half the 4-way's").max(0.0) / 0.02);
        assert!(
            (f("jump_miss") - jump).abs() < 1e-6 * (1.0 + jump),
            "{} vs {jump}",
            f("jump_miss")
        );
        // The 1-way figure is the larger excess of the 1-way gains over half the 4-way's.
        let excess = |one: f64, four: f64| (1.0 - one) - 0.5 * (1.0 - four).max(0.0);
        let e = excess(f("wavy 1-way set1 w1"), f("wavy 4-way set1 w1"))
            .max(excess(f("wavy 1-way set2 w2"), f("wavy 4-way set2 w2")));
        assert!((f("wavy 1-way gain beyond half the 4-way's") - e).abs() < 1e-9);
    }
    // Passed: nothing to inspect.
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_candidates_are_refused_by_name() {
    use orca_optimiser::orca::calibrate::KNOBS;
    let d = tmp("bad");
    let n = KNOBS.len();
    let k_h = KNOBS
        .iter()
        .position(|k| k.name == "hysteresis_stiffness")
        .unwrap();
    let with = |k: usize, v: &str| {
        (0..n)
            .map(|j| if j == k { v.to_string() } else { "1".into() })
            .collect::<Vec<_>>()
            .join(",")
    };
    for (cand, says) in [
        ("1,1,1".to_string(), format!("needs {n} multipliers")),
        (with(k_h, "5"), "hysteresis_stiffness = 5 is outside".into()),
        (with(k_h, "x"), "\"x\" is not a number".into()),
    ] {
        let o = orca()
            .args(["study", "calibrate", "--candidate", &cand, "--out"])
            .arg(&d)
            .output_within();
        assert_eq!(o.status.code(), Some(2), "{cand}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(&says), "{cand}: {err}");
    }
    // Passed: nothing to inspect.
    let _ = std::fs::remove_dir_all(&d);
}

/// The calibrated set0 (the FMU's start values since `study calibrate`) and a seeded short
/// study of it, pinned: a later change that moves the reproduction of the paper fails here.
/// The figures are those of `study paper --evals 1500 --pop 40 --seed 1`; docs/paper-study.md gives
/// the paper's settings' (6,000 evaluations, population 100, seeds 1 to 3).
#[test]
fn the_calibrated_set0_and_its_study_are_pinned() {
    let d = tmp("pinned");
    let o = orca()
        .args(words(
            "study paper --algorithm nsga2 --evals 1500 --pop 40 --seed 1 --out",
            &[],
        ))
        .arg(&d)
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let set0 = csv(&d.join("comparison-set0.csv"));
    let pinned_set0 = [
        ("peak pitch [deg]", 11.4519),
        ("time of peak pitch [s]", 0.515),
        ("first seat a_z peak [g]", 4.0884),
        ("second seat a_z peak [g]", 3.8293),
        ("RR stroke min [m]", -0.1394),
        ("RR stroke velocity min [m/s]", -2.9206),
        ("RR min F_z 0.38-0.42 s [N]", 0.0),
        ("FR F_z at 0.40 s [N]", 20450.40),
    ];
    assert_eq!(set0.len(), 1 + pinned_set0.len());
    for (r, (q, v)) in set0[1..].iter().zip(pinned_set0) {
        assert_eq!(r[1], q);
        let ours: f64 = r[3].parse().unwrap();
        assert!(
            (ours - v).abs() <= 1e-3 * v.abs() + 1e-4,
            "{q}: {ours} against {v}"
        );
        // Every set0 figure agrees with the paper's.
        assert_eq!(r[6], "agrees", "{r:?}");
    }
    // set0's objectives (W1 / W2, raw): hopa peak pitch [rad] and peak seat a_z [m/s²],
    // wavy std seat a_z [m/s²] and the larger axle's std F_z [N].
    let table = csv(&d.join("comparison.csv"));
    for (scenario, w1, w2) in [("hopa", 0.1999, 40.1071), ("wavy", 8.1649, 9300.0553)] {
        let r = table.iter().find(|r| r[0] == scenario).unwrap();
        let (a, b) = r[2].split_once(" / ").unwrap();
        let (a, b): (f64, f64) = (a.parse().unwrap(), b.parse().unwrap());
        assert!(
            (a - w1).abs() <= 1e-3 * w1 && (b - w2).abs() <= 1e-3 * w2,
            "{r:?}"
        );
    }
    let numbers = csv(&d.join("comparison-numbers.csv"));
    // Every headline number to ±5e-4, as docs/paper-study.md says. The seeded study is
    // deterministic (one seed, one result, whatever the thread count), so these only move
    // when the model's answers do: the picks from a front follow the search's path, which a
    // change of the model's last bits alters (a rounding-level change once moved hopa set1
    // w2 by 0.012), and such a change must re-measure them here.
    let pinned = [
        ("hopa 4-way", "set1 w1", 0.8373),
        ("hopa 4-way", "set1 w2", 0.9920),
        ("hopa 4-way", "set2 w2", 0.8877),
        ("hopa 4-way", "set2 w1", 0.9608),
        ("hopa 1-way", "set1 gain", 0.0109),
        ("hopa 1-way", "set2 gain", 0.0040),
        ("wavy 4-way", "set1 w1", 0.8587),
        ("wavy 4-way", "set1 w2", 1.0000),
        ("wavy 4-way", "set2 w2", 0.9556),
        ("wavy 4-way", "set2 w1", 0.8813),
        ("wavy 1-way", "set1 gain", 0.0316),
        ("wavy 1-way", "set2 gain", 0.0273),
    ];
    assert_eq!(numbers.len(), 1 + pinned.len());
    for (r, (case, q, v)) in numbers[1..].iter().zip(pinned) {
        assert!(r[0] == case && r[1].starts_with(q), "{r:?}");
        let ours: f64 = r[3].parse().unwrap();
        assert!((ours - v).abs() <= 5e-4, "{case} {q}: {ours} against {v}");
    }
    // Passed: nothing to inspect.
    let _ = std::fs::remove_dir_all(&d);
}
