//! The cases of the same-answers test (set0 and 20 seeded random designs per scenario, the
//! parameters frozen on the day before the speed work) and their run through the C ABI,
//! shared by `tests/same_answers.rs` and `benches/answer_resolution.rs`.

use super::*;
use orca_rally_car::fmi::vars::{BaseType, Causality};
use orca_rally_car::variables::VARIABLES;
use std::path::PathBuf;

/// Random designs per scenario, besides set0.
pub const DESIGNS: usize = 20;

/// The relative tolerance of the paper's, comfort and stroke objectives.
pub const REL_TOL: f64 = 1e-3;
/// The event-type criteria, with their own tolerances. They are not determined to 0.1 % by
/// the model at its default tolerance: a 0.01 % change of `solver.rtol` alone moves them by
/// (largest over these 42 cases) 0.08 % (coil force peaks, spikes of the stiff stops),
/// one sample (settling time), 5 % and 85 % (jump length and height: on the wavy road a
/// "jump" is a few milliseconds with both tyres unloaded, and appears or vanishes), so they
/// are compared to absolute tolerances: at the baseline's own tolerances today's model
/// differs from it by at most 6.8e-7 m in jump length and 1.9e-5 m in jump height (printed by
/// `same_answers`), and the bounds are 1e-5 m and 1e-4 m (they were infinite, so the test
/// could not fail on them).
/// `None`: compared to 0.5 %; `Some(abs)`: compared to an absolute tolerance.
pub const EVENT_CRITERIA: [(&str, Option<f64>); 5] = [
    ("objective.max_coil_force_front", None),
    ("objective.max_coil_force_rear", None),
    ("objective.settling_time", Some(1.0001e-3)),
    ("objective.jump_length", Some(1e-5)),
    ("objective.jump_height", Some(1e-4)),
];

pub const WAVY: &[(&str, f64)] = &[
    ("road.height", 0.05),
    ("road.length", 2.0),
    ("road.start", 1.0),
    ("vehicle.v0", 15.0),
];
pub const ADJUSTERS: [&str; 8] = [
    "damper.front.d1",
    "damper.front.d2",
    "damper.front.d3",
    "damper.front.d4",
    "damper.rear.d1",
    "damper.rear.d2",
    "damper.rear.d3",
    "damper.rear.d4",
];
pub fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// SplitMix64 (car-data's generator): a fixed, documented sequence, in [0, 1).
pub fn splitmix(state: &mut u64) -> f64 {
    let mut g = orca_car_data::SplitMix(*state);
    let z = g.next_u64();
    *state = g.0;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// The cases: (label, scenario, adjuster values); design 0 is set0 (all 1).
pub fn cases() -> Vec<(String, &'static str, [f64; 8])> {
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
pub fn frozen_parameters() -> Vec<(String, f64, BaseType)> {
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

pub fn objective_names() -> Vec<&'static str> {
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

/// The objectives of design `d` in `scenario` with the frozen `params`, in steps of `h`.
pub fn run(fmu: &Fmu, params: &[Frozen], scenario: &str, d: &[f64; 8], h: f64) -> Vec<f64> {
    run_with(fmu, params, scenario, d, h, &[]).0
}

/// A frozen parameter: its name, value and type.
pub type Frozen = (String, f64, BaseType);

/// [`run`] with `extra` settings after the frozen parameters (the solver's tolerances, say);
/// also returns the run's right-hand-side evaluation count.
pub fn run_with(
    fmu: &Fmu,
    params: &[Frozen],
    scenario: &str,
    d: &[f64; 8],
    h: f64,
    extra: &[(&str, f64)],
) -> (Vec<f64>, i32) {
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
    for (n, v) in extra {
        assert_eq!(i.set(n, *v), OK, "{n} = {v}");
    }
    i.init(Some(1.6));
    i.run(h, 1.6);
    let values = objective_names().iter().map(|n| i.get(n)).collect();
    (values, i.get_int("solver.rhs_evaluations"))
}
