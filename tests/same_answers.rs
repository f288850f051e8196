//! Pins the model's answers while its speed is worked on: every objective output
//! of set0 and of 20 seeded random damper designs per scenario (hopa, wavy), run through the
//! C ABI, must stay within 0.1 % (event-type criteria: see `EVENT_CRITERIA`) of the figures the model gave before the speed work
//! (`tests/data/answers-baseline.csv`). The parameters are set explicitly from
//! `tests/data/frozen-parameters.csv` (the start values of that day), so a later
//! recalibration of the start values does not move the comparison.
//!
//! `ORCA_ANSWERS_WRITE=1 cargo test --release --test same_answers` rewrote both files from
//! the build of that day; it is not meant to be run again.

mod common;

use common::answers::*;
use common::*;
use orca_rally_car::fmi::vars::{BaseType, Causality};
use orca_rally_car::variables::VARIABLES;

fn write_baseline(fmu: &Fmu) {
    let mut frozen = String::from("name,type,value\n");
    for v in VARIABLES {
        if v.causality != Causality::Parameter {
            continue;
        }
        let base = match v.base {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            _ => continue,
        };
        frozen.push_str(&format!("{},{base},{:?}\n", v.name, v.start));
    }
    std::fs::write(data("frozen-parameters.csv"), frozen).unwrap();
    let params = frozen_parameters();
    let mut out = format!("case,{}\n", objective_names().join(","));
    for (label, scenario, d) in cases() {
        let values = run(fmu, &params, scenario, &d, 1.6);
        let cells: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
        out.push_str(&format!("{label},{}\n", cells.join(",")));
    }
    std::fs::write(data("answers-baseline.csv"), out).unwrap();
}

#[test]
fn objectives_stay_within_a_tenth_of_a_percent_of_the_baseline() {
    let fmu = Fmu::load();
    if std::env::var_os("ORCA_ANSWERS_WRITE").is_some() {
        write_baseline(&fmu);
    }
    let text = std::fs::read_to_string(data("answers-baseline.csv")).expect("baseline");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').skip(1).collect();
    assert_eq!(header, objective_names(), "the baseline's columns");
    let params = frozen_parameters();
    let cases = cases();
    // One baseline line per case: a truncated (or longer) baseline is no silent subset.
    assert_eq!(
        lines.clone().count(),
        cases.len(),
        "the baseline's data lines against the cases"
    );
    let mut worst = (0.0f64, String::new());
    // The event-type criteria's largest absolute deviations, printed with the others.
    let mut event_worst: Vec<(String, f64)> = EVENT_CRITERIA
        .iter()
        .map(|(n, _)| (n.to_string(), 0.0))
        .collect();
    let mut failures = Vec::new();
    for ((label, scenario, d), line) in cases.iter().zip(lines) {
        let mut cells = line.split(',');
        assert_eq!(cells.next(), Some(label.as_str()));
        let expect: Vec<f64> = cells.map(|c| c.parse().unwrap()).collect();
        // set0 also with the benchmark's 1 ms communication step.
        let steps: &[f64] = if label.ends_with("set0") {
            &[1.6, 1e-3]
        } else {
            &[1.6]
        };
        for &h in steps {
            let got = run(&fmu, &params, scenario, d, h);
            for ((name, e), g) in header.iter().zip(&expect).zip(&got) {
                let rel = (g - e).abs() / e.abs().max(g.abs()).max(1e-12);
                let ok = match EVENT_CRITERIA.iter().find(|(n, _)| n == name) {
                    None => rel <= REL_TOL,
                    Some((_, None)) => rel <= 5e-3,
                    Some((_, Some(abs))) => (g - e).abs() <= *abs,
                };
                if let Some(w) = event_worst.iter_mut().find(|(n, _)| n == name) {
                    w.1 = w.1.max((g - e).abs());
                }
                if !EVENT_CRITERIA.iter().any(|(n, _)| n == name) && rel > worst.0 {
                    worst = (rel, format!("{label} {name} (h = {h})"));
                }
                if !ok {
                    failures.push(format!(
                        "{label} h = {h}: {name} {g} against {e} ({:+.3} %)",
                        100.0 * (g / e - 1.0)
                    ));
                }
            }
        }
    }
    eprintln!(
        "largest relative difference of the 0.1 % objectives {:.2e} at {}",
        worst.0, worst.1
    );
    eprintln!("largest absolute differences of the event-type criteria: {event_worst:?}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
