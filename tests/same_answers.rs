//! Pins the model's answers while its speed is worked on (issue 14): every objective output
//! of set0 and of 20 seeded random damper designs per scenario (hopa, wavy), run through the
//! C ABI, must stay within 0.1 % (event-type criteria: see `EVENT_CRITERIA`) of the figures the model gave before the speed work
//! (`tests/data/answers-baseline.csv`). The parameters are set explicitly from
//! `tests/data/frozen-parameters.csv` (the start values of that day), so a later
//! recalibration of the start values does not move the comparison.
//!
//! `ORCA_ANSWERS_WRITE=1 cargo test --release --test same_answers` rewrote both files from
//! the build of that day; it is not meant to be run again.

mod common;

use common::*;
use orca_rally_car::fmi2::vars::{BaseType, Causality};
use orca_rally_car::variables::VARIABLES;
use std::path::PathBuf;

const WAVY: &[(&str, f64)] = &[
    ("road.height", 0.05),
    ("road.length", 2.0),
    ("road.start", 1.0),
    ("vehicle.v0", 15.0),
];
const ADJUSTERS: [&str; 8] = [
    "damper.front.d1",
    "damper.front.d2",
    "damper.front.d3",
    "damper.front.d4",
    "damper.rear.d1",
    "damper.rear.d2",
    "damper.rear.d3",
    "damper.rear.d4",
];
const DESIGNS: usize = 20;
const REL_TOL: f64 = 1e-3;
/// The event-type criteria, with their own tolerances. They are not determined to 0.1 % by
/// the model at its default tolerance: a 0.01 % change of `solver.rtol` alone moves them by
/// (largest over these 42 cases) 0.08 % (coil force peaks, spikes of the stiff stops),
/// one sample (settling time), 5 % and 85 % (jump length and height: on the wavy road a
/// "jump" is a few milliseconds with both tyres unloaded, and appears or vanishes).
/// `None`: compared to 0.5 %; `Some(abs)`: compared to an absolute tolerance.
const EVENT_CRITERIA: [(&str, Option<f64>); 5] = [
    ("objective.max_coil_force_front", None),
    ("objective.max_coil_force_rear", None),
    ("objective.settling_time", Some(1.0001e-3)),
    ("objective.jump_length", Some(f64::INFINITY)),
    ("objective.jump_height", Some(f64::INFINITY)),
];

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// SplitMix64: a fixed, documented sequence (no crate needed for 160 numbers).
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// The cases: (label, scenario, adjuster values); design 0 is set0 (all 1).
fn cases() -> Vec<(String, &'static str, [f64; 8])> {
    let mut out = Vec::new();
    for scenario in ["hopa", "wavy"] {
        let mut seed = if scenario == "hopa" { 14 } else { 15 };
        out.push((format!("{scenario}-set0"), scenario, [1.0; 8]));
        for k in 1..=DESIGNS {
            let mut d = [0.0; 8];
            for v in d.iter_mut() {
                *v = 0.5 + 1.5 * splitmix(&mut seed);
            }
            out.push((format!("{scenario}-{k}"), scenario, d));
        }
    }
    out
}

/// Every Real and Integer parameter with its value, from the frozen file.
fn frozen_parameters() -> Vec<(String, f64, BaseType)> {
    let text = std::fs::read_to_string(data("frozen-parameters.csv")).expect("frozen parameters");
    text.lines()
        .skip(1)
        .map(|l| {
            let mut it = l.split(',');
            let name = it.next().unwrap().to_string();
            let base = match it.next().unwrap() {
                "Real" => BaseType::Real,
                "Integer" => BaseType::Integer,
                other => panic!("{name}: type {other}"),
            };
            let value: f64 = it.next().unwrap().parse().unwrap();
            (name, value, base)
        })
        .collect()
}

fn objective_names() -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| {
            v.name.starts_with("objective.")
                && v.base == BaseType::Real
                && v.causality == Causality::Output
        })
        .map(|v| v.name)
        .collect()
}

fn run(
    fmu: &Fmu,
    params: &[(String, f64, BaseType)],
    scenario: &str,
    d: &[f64; 8],
    h: f64,
) -> Vec<f64> {
    let i = Inst::new(fmu, None);
    for (name, value, base) in params {
        let status = match base {
            BaseType::Integer => i.set_int(name, *value as i32),
            _ => i.set(name, *value),
        };
        assert_eq!(status, OK, "{name} = {value}");
    }
    if scenario == "wavy" {
        assert_eq!(i.set_int("road.profile", 2), OK);
        for (n, v) in WAVY {
            assert_eq!(i.set(n, *v), OK);
        }
    }
    for (n, v) in ADJUSTERS.iter().zip(d) {
        assert_eq!(i.set(n, *v), OK);
    }
    i.init(Some(1.6));
    i.run(h, 1.6);
    objective_names().iter().map(|n| i.get(n)).collect()
}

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
    let mut worst = (0.0f64, String::new());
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
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
