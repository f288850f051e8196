//! Smoke tests of `orca-opt study paper` and `orca-opt benchmark` with small budgets: the
//! files they write, read back and checked against each other and against the problems'
//! known properties.

mod common;
use common::OutputWithin;

use common::{csv, dir as tmp, json, words};
use std::path::Path;

fn pair(cell: &str) -> (f64, f64) {
    let (a, b) = cell.split_once(" / ").unwrap_or_else(|| panic!("{cell:?}"));
    (a.parse().unwrap(), b.parse().unwrap())
}

#[test]
fn study_paper_writes_its_table_figures_and_report() {
    let d = tmp("study");
    let o = common::bin()
        .args(words(
            "study paper --algorithm nsga2 --evals 40 --pop 20 --seed 2",
            &[],
        ))
        .args(["--out", d.to_str().unwrap()])
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The terminal gives set0's raw objectives with the model description's units.
    let stdout = String::from_utf8_lossy(&o.stdout);
    let line = |case: &str| {
        stdout
            .lines()
            .find(|l| l.starts_with(case))
            .unwrap_or_else(|| panic!("{case}: {stdout}"))
            .to_string()
    };
    let (hopa, wavy) = (line("hopa  4-way"), line("wavy  4-way"));
    assert!(
        hopa.contains(" rad / ") && hopa.contains(" m/s2 "),
        "{hopa}"
    );
    assert!(wavy.contains(" m/s2 / ") && wavy.contains(" N "), "{wavy}");
    let table = csv(&d.join("comparison.csv"));
    assert_eq!(
        table[0],
        [
            "scenario",
            "valves",
            "set0 W1 / W2 (raw)",
            "set1 w1 / w2",
            "set2 w1 / w2",
            "Pareto size",
            "paper"
        ]
    );
    let cases: Vec<(String, String)> = table[1..]
        .iter()
        .map(|r| (r[0].clone(), r[1].clone()))
        .collect();
    let expect = [
        ("hopa", "1-way"),
        ("hopa", "2-way"),
        ("hopa", "4-way"),
        ("wavy", "1-way"),
        ("wavy", "4-way"),
    ];
    assert_eq!(
        cases,
        expect.map(|(a, b)| (a.to_string(), b.to_string())).to_vec()
    );
    for row in &table[1..] {
        let folder = d.join(format!("{}-{}", row[0], row[1].replace("-way", "way")));
        let s = json(&folder.join("summary.json"));
        assert_eq!(s["evaluations"], 40);
        // set0 is the baseline: w = 1 by definition, its raw values those in the table.
        assert_eq!(s["set0"]["w"], serde_json::json!([1.0, 1.0]));
        let raw: Vec<f64> = common::numbers(&s["set0"]["raw"]);
        let (r1, r2) = pair(&row[2]);
        assert!(
            (r1 - raw[0]).abs() <= 5e-5 && (r2 - raw[1]).abs() <= 5e-5,
            "{row:?}"
        );
        let design = s["set0"]["design"].as_object().unwrap();
        assert!(!design.is_empty() && design.values().all(|v| v == 1.0));
        // set1 and set2 follow the paper's rule, and the table shows them.
        for (col, name, other) in [(3, "set1", 1), (4, "set2", 0)] {
            if row[col] == "none" {
                assert!(s[name].is_null());
                continue;
            }
            let w = s[name]["w"].as_array().unwrap();
            let w: Vec<f64> = w.iter().map(|v| v.as_f64().unwrap()).collect();
            assert!(w[other] <= 1.0, "{name}: {w:?}");
            let (a, b) = pair(&row[col]);
            assert!(
                (a - w[0]).abs() <= 5e-4 && (b - w[1]).abs() <= 5e-4,
                "{row:?}"
            );
        }
        assert!(row[5].parse::<usize>().unwrap() >= 1);
        for f in ["responses.svg", "dampers.svg", "pareto.svg", "pareto.csv"] {
            assert!(folder.join(f).exists(), "{}", folder.join(f).display());
        }
    }
    let html = std::fs::read_to_string(d.join("report.html")).unwrap();
    assert!(html.contains("Comparison with the paper"));
    assert!(html.contains("hopa: Pareto fronts (Fig. 7)"));
    assert!(html.contains("wavy: Pareto fronts (Fig. 10)"));
    // Two front figures and a response and damper figure per case, inline.
    assert!(
        html.matches("<svg").count() >= 12,
        "{}",
        html.matches("<svg").count()
    );
    // A section per case, each with its own, distinct figure titles.
    for (scenario, valves) in expect {
        let v = valves.trim_end_matches("-way");
        assert!(
            html.contains(&format!("{scenario}, {v}-way dampers")),
            "{scenario} {v}"
        );
        assert!(html.contains(&format!("{scenario}, {v}-way: set0, set1, set2")));
        assert!(html.contains(&format!("{scenario}, {v}-way: damper characteristics")));
    }
    assert!(html.contains("rear F_z [kN]"));
    // The report's table is the CSV's, row for row.
    assert!(html.contains("<th>set1 w1 / w2</th>"));
    for row in &table[1..] {
        let cells: String = row.iter().map(|c| format!("<td>{c}</td>")).collect();
        assert!(html.contains(&format!("<tr>{cells}</tr>")), "{cells}");
    }
}

#[test]
fn benchmark_writes_a_front_that_respects_zdt1() {
    let d = tmp("bench");
    let o = common::bin()
        .args(words("benchmark --problem zdt1 --evals 3000 --pop 40", &[]))
        .args(["--seed", "3", "--out", d.to_str().unwrap()])
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows = csv(&d.join("front.csv"));
    assert_eq!(rows[0], ["f1", "f2"]);
    let mut front: Vec<(f64, f64)> = rows[1..]
        .iter()
        .map(|r| (r[0].parse().unwrap(), r[1].parse().unwrap()))
        .collect();
    assert!(front.len() >= 5);
    for &(f1, f2) in &front {
        // ZDT1: f2 = g (1 - sqrt(f1 / g)) with g >= 1, so f2 >= 1 - sqrt(f1).
        assert!((0.0..=1.0).contains(&f1) && f2 >= 1.0 - f1.sqrt() - 1e-12);
    }
    // The reported hypervolume (reference 1.1, 1.1), recomputed here from the front.
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut hv = 0.0;
    let mut last = 1.1;
    for &(f1, f2) in &front {
        if f2 < last && f1 < 1.1 {
            hv += (1.1 - f1) * (last - f2);
            last = f2;
        }
    }
    let s = json(&d.join("summary.json"));
    assert_eq!(s["evaluations"], 3000);
    assert_eq!(s["front_size"], front.len());
    let reported = s["hypervolume"].as_f64().unwrap();
    assert!((reported - hv).abs() < 1e-12, "{reported} vs {hv}");
    // Below the true front's 1.21 - 1/3, above nothing; IGD positive at this budget.
    assert!(hv > 0.0 && hv < 1.21 - 1.0 / 3.0);
    assert!(s["igd"].as_f64().unwrap() > 0.0);
}

/// The paper's headline numbers as numbers: paper, ours, difference and verdict, with ours
/// equal to the case's set1/set2 in its summary.json.
#[test]
fn study_compares_the_headline_numbers_and_resumes_after_a_kill() {
    let d = tmp("resume");
    let study = |out: &Path, resume: bool| {
        let mut c = common::bin();
        c.args(words(
            "study paper --algorithm nsga2 --evals 600 --pop 20 --seed 4",
            &[],
        ))
        .args(["--out", out.to_str().unwrap()]);
        if resume {
            c.arg("--resume");
        }
        c
    };
    let reference = d.join("reference");
    let o = study(&reference, false).output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let numbers = csv(&reference.join("comparison-numbers.csv"));
    assert_eq!(
        numbers[0],
        [
            "case",
            "quantity",
            "paper",
            "ours",
            "difference",
            "tolerance",
            "verdict"
        ]
    );
    assert_eq!(numbers.len(), 1 + 12);
    // The quantities are named as docs/MODEL.md §13 defines them: the jump's w1 and w2
    // are peak pitch and peak seat a_z, the waves' are std seat a_z and the larger axle's
    // std F_z.
    for r in &numbers[1..] {
        let named = |w: &str, q: &str| !r[1].contains(w) || r[1].contains(q);
        match r[0].as_str() {
            "hopa 4-way" => assert!(
                named("w1 (", "peak pitch") && named("w2 (", "peak seat a_z"),
                "{r:?}"
            ),
            "wavy 4-way" => assert!(
                named("w1 (", "std seat a_z") && named("w2 (", "max std F_z"),
                "{r:?}"
            ),
            _ => {}
        }
    }
    for r in &numbers[1..] {
        let folder = reference.join(r[0].replace(' ', "-").replace("-way", "way"));
        let s = json(&folder.join("summary.json"));
        let set = if r[1].starts_with("set1") {
            "set1"
        } else {
            "set2"
        };
        if r[1].contains("gain") {
            // 1-way: the gain 1 - w_k of the case's own set_k, poor if at most half the
            // 4-way one.
            let k = usize::from(set == "set2");
            let gain: f64 = r[3].parse().unwrap();
            assert!((gain - (1.0 - s[set]["w"][k].as_f64().unwrap())).abs() < 1e-12);
            let half: f64 = r[5]
                .trim_start_matches("<= half the 4-way gain (")
                .trim_end_matches(')')
                .parse()
                .unwrap();
            assert_eq!(r[6].starts_with("agrees"), gain <= half + 5e-4, "{r:?}");
            continue;
        }
        let k = if r[1].contains(" w1 ") { 0 } else { 1 };
        let ours: f64 = r[3].parse().unwrap();
        assert_eq!(ours, s[set]["w"][k].as_f64().unwrap(), "{r:?}");
        if let Ok(paper) = r[2].parse::<f64>() {
            let diff: f64 = r[4].parse().unwrap();
            assert!((diff - (ours - paper)).abs() < 1e-4 + 1e-12, "{r:?}");
            assert_eq!(
                r[6] == "agrees",
                (ours - paper).abs() <= 0.02 + 1e-12,
                "{r:?}"
            );
        } else {
            assert_eq!(r[5], "<= 1");
            assert_eq!(r[6] == "holds", ours <= 1.0, "{r:?}");
        }
    }
    let html = std::fs::read_to_string(reference.join("report.html")).unwrap();
    assert!(html.contains("<th>difference</th>") && html.contains("<th>verdict</th>"));
    // Kill the study during its second case, then resume: the same results as uninterrupted.
    let out = d.join("killed");
    // The second case kills the process (SIGKILL) in its generation 4, after its
    // generation 3's checkpoint (a test hook: the moment does not depend on the machine's
    // speed).
    let o = study(&out, false)
        .env("ORCA_OPT_TEST_KILL_IN_GENERATION", "4:2")
        .output_within();
    assert_eq!(
        std::os::unix::process::ExitStatusExt::signal(&o.status),
        Some(9),
        "the study must have been killed"
    );
    let second = out.join("hopa-2way").join("checkpoint.bin");
    let saved = orca_optimiser::run::read_checkpoint(&second).unwrap();
    assert_eq!(saved.generation, 3, "killed mid-case");
    assert!(saved.evaluations < 600, "killed mid-case");
    assert!(!out.join("hopa-4way").join("checkpoint.bin").exists());
    let o = study(&out, true).output_within();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("resuming after 600 evaluations"),
        "the finished case is re-reported: {err}"
    );
    assert!(
        err.contains(&format!(
            "resuming after {} evaluations (generation {}); {} remaining",
            saved.evaluations,
            saved.generation,
            600 - saved.evaluations
        )),
        "{err}"
    );
    for f in ["comparison.csv", "comparison-numbers.csv"] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(reference.join(f)).unwrap(),
            "{f}"
        );
    }
    for case in [
        "hopa-1way",
        "hopa-2way",
        "hopa-4way",
        "wavy-1way",
        "wavy-4way",
    ] {
        assert_eq!(
            std::fs::read(out.join(case).join("pareto.csv")).unwrap(),
            std::fs::read(reference.join(case).join("pareto.csv")).unwrap(),
            "{case}"
        );
    }
}
