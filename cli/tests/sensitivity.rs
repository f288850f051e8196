//! `orca-opt sensitivity` end to end: its tables recomputed here from the sampled designs it
//! writes (the elementary effects from consecutive trajectory points, the correlations from
//! the criteria columns), with the paper's criteria and with a problem file.

mod common;
use common::has_all;
use common::{dir as tmp, words, OutputWithin};
use std::path::Path;

fn table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    (
        header,
        lines
            .map(|l| l.split(',').map(String::from).collect())
            .collect(),
    )
}

#[test]
fn paper_criteria_effects_and_correlations_recompute_from_the_samples() {
    let d = tmp("paper");
    let o = common::bin()
        .args(words(
            "sensitivity --scenario hopa --valves 2 --samples 8",
            &[],
        ))
        .args(["--seed", "3", "--out", d.to_str().unwrap()])
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (sh, samples) = table(&d.join("samples.csv"));
    let k = 4; // 2-way: d2, d4 per axle
    assert_eq!(
        &sh[..k],
        [
            "damper.front.d2",
            "damper.front.d4",
            "damper.rear.d2",
            "damper.rear.d4"
        ]
    );
    let criteria: Vec<String> = sh[k..sh.len() - 1].to_vec();
    // The paper's 13 criteria and, by default since the ISO 2631 outputs exist, the two
    // comfort measures.
    assert_eq!(criteria.len(), 15);
    assert!(criteria.contains(&"objective.jump_length".to_string()));
    assert!(criteria.contains(&"objective.az_wk_rms".to_string()));
    assert!(criteria.contains(&"objective.vdv".to_string()));
    assert_eq!(samples.len(), 8 * (k + 1));
    let num = |s: &str| s.parse::<f64>().unwrap();
    // Elementary effects from consecutive points of each trajectory: one variable moves by
    // 2/3 of its range (0.5 .. 1.5 here, so by 2/3); the effect is the criterion's change
    // per whole range.
    let mut ee = vec![vec![Vec::new(); k]; criteria.len()];
    for t in samples.chunks(k + 1) {
        for w in t.windows(2) {
            let (a, b): (Vec<f64>, Vec<f64>) = (
                w[0][..sh.len() - 1].iter().map(|s| num(s)).collect(),
                w[1][..sh.len() - 1].iter().map(|s| num(s)).collect(),
            );
            let moved: Vec<usize> = (0..k).filter(|&i| a[i] != b[i]).collect();
            assert_eq!(moved.len(), 1, "one variable per step");
            let i = moved[0];
            let step = (b[i] - a[i]) / 1.0; // range 1.0
            assert!((step.abs() - 2.0 / 3.0).abs() < 1e-12);
            for c in 0..criteria.len() {
                ee[c][i].push((b[k + c] - a[k + c]) / step);
            }
        }
    }
    let (h, rows) = table(&d.join("sensitivity.csv"));
    let columns = "criterion variable mu mu_star sigma effects mu_star_per_std";
    assert_eq!(h.join(" "), columns);
    assert_eq!(rows.len(), criteria.len() * k);
    for r in &rows {
        let c = criteria.iter().position(|n| n == &r[0]).unwrap();
        let i = sh.iter().position(|n| n == &r[1]).unwrap();
        let e = &ee[c][i];
        assert_eq!(r[5], e.len().to_string());
        let mu = e.iter().sum::<f64>() / e.len() as f64;
        let mu_star = e.iter().map(|v| v.abs()).sum::<f64>() / e.len() as f64;
        let tol = 1e-9 * mu_star.max(1e-12);
        assert!((num(&r[2]) - mu).abs() <= tol, "{r:?} vs {mu}");
        assert!((num(&r[3]) - mu_star).abs() <= tol, "{r:?} vs {mu_star}");
    }
    // The rear compression damping (d2) moves the rear compression more than the front's.
    let find = |c: &str, v: &str| num(&rows.iter().find(|r| r[0] == c && r[1] == v).unwrap()[3]);
    assert!(
        find("objective.max_compression_rear", "damper.rear.d2")
            > find("objective.max_compression_rear", "damper.front.d2")
    );
    // Correlations recomputed from the criteria columns.
    let (ch, corr) = table(&d.join("correlation.csv"));
    assert_eq!(ch[1..].to_vec(), criteria);
    let col = |c: usize| -> Vec<f64> { samples.iter().map(|r| num(&r[k + c])).collect() };
    for a in 0..criteria.len() {
        for b in 0..criteria.len() {
            let (x, y) = (col(a), col(b));
            let n = x.len() as f64;
            let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
            let sxy: f64 = x.iter().zip(&y).map(|(p, q)| (p - mx) * (q - my)).sum();
            let sxx: f64 = x.iter().map(|p| (p - mx).powi(2)).sum();
            let syy: f64 = y.iter().map(|q| (q - my).powi(2)).sum();
            let got = num(&corr[a][b + 1]);
            if sxx > 0.0 && syy > 0.0 {
                assert!((got - sxy / (sxx * syy).sqrt()).abs() < 1e-9, "{a} {b}");
            } else {
                assert!(got.is_nan());
            }
        }
    }
    let html = std::fs::read_to_string(d.join("report.html")).unwrap();
    has_all(
        &html,
        &[
            "Which variable moves which criterion",
            "Which criteria move together",
            "<svg",
        ],
    );
}

#[test]
fn a_problem_file_supplies_variables_and_criteria() {
    let d = tmp("problem");
    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/two-bumps.toml");
    let o = common::bin()
        .args([
            "sensitivity",
            "--problem",
            example.to_str().unwrap(),
            "--samples",
            "4",
        ])
        .args(["--out", d.to_str().unwrap()])
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = table(&d.join("sensitivity.csv"));
    let names: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(names, ["w1", "w2", "constraint suspension.rear.stroke"]);
    assert!(rows.iter().all(|r| r[1] == "damper.rear.d2" && r[5] == "4"));
    let bad = common::bin()
        .args([
            "sensitivity",
            "--samples",
            "1",
            "--out",
            d.to_str().unwrap(),
        ])
        .output_within();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--samples must be at least 2"));
}

/// The advice for strongly correlated criteria follows the sign of r: every pair with
/// |r| >= 0.9 in correlation.csv gets one line, "move together" only for r > 0 and "trade
/// off" only for r < 0 (issue 42 item 2: r = -0.90 was called redundant).
#[test]
fn strongly_correlated_criteria_get_advice_by_the_sign_of_r() {
    let d = tmp("advice");
    let o = common::bin()
        .args(words(
            "sensitivity --scenario hopa --valves 4 --samples 10 --out {}",
            &[&d],
        ))
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout).to_string();
    let (header, rows) = table(&d.join("correlation.csv"));
    let names = &header[1..];
    let mut strong = 0;
    for (i, row) in rows.iter().enumerate() {
        for j in i + 1..names.len() {
            let r: f64 = row[j + 1].parse().unwrap();
            let together = format!("{} and {} move together", names[i], names[j]);
            let trade = format!("{} and {} trade off against each other", names[i], names[j]);
            if r >= 0.9 {
                strong += 1;
                assert!(
                    out.contains(&together) && !out.contains(&trade),
                    "{r}: {out}"
                );
            } else if r <= -0.9 {
                strong += 1;
                assert!(
                    out.contains(&trade) && !out.contains(&together),
                    "{r}: {out}"
                );
            } else {
                assert!(
                    !out.contains(&trade) && !out.contains(&together),
                    "{r}: {out}"
                );
            }
        }
    }
    // The sample has negatively correlated pairs (peak pitch and rear compression, r about
    // -0.9), so the test sees both kinds of advice.
    assert!(out.contains("trade off against each other"), "{out}");
    assert!(strong >= 2, "{out}");
}

/// The report's effects count is the whole number it is ("10", not "10.00": issue 42
/// item 5), every other number four significant digits.
#[test]
fn the_report_shows_the_effects_count_as_a_whole_number() {
    let d = tmp("counts");
    let o = common::bin()
        .args(words(
            "sensitivity --scenario hopa --valves 1 --samples 3 --out {}",
            &[&d],
        ))
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(d.join("report.html")).unwrap();
    let (header, rows) = table(&d.join("sensitivity.csv"));
    let effects = header.iter().position(|h| h == "effects").unwrap();
    let n = &rows[0][effects];
    assert_eq!(n, "3");
    // The row of the first criterion and variable, as the page shows it.
    let row = format!("<td>{}</td><td>{}</td>", rows[0][0], rows[0][1]);
    let at = html
        .find(&row)
        .unwrap_or_else(|| panic!("{row} not in the page"));
    let cells: Vec<&str> = html[at..]
        .split("</tr>")
        .next()
        .unwrap()
        .split("<td>")
        .skip(1)
        .map(|c| c.trim_end_matches("</td>"))
        .collect();
    assert_eq!(cells[effects], "3", "{cells:?}");
}
