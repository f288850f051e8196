//! The paper's optimisation problem as data: its two scenarios (the jump and the waves),
//! the valve systems of its Table 1 and the problem of one scenario with a valve system per
//! axle, objectives normalised by set0.

use crate::problem::spec::{
    Aggregate, DesignVar, ObjectiveSpec, ProblemSpec, Reduction, ScenarioSpec, SetValue,
};
use std::collections::BTreeMap;

/// The paper's two scenarios (docs/MODEL.md §12).
pub const SCENARIOS: [&str; 2] = ["hopa", "wavy"];

pub fn paper_scenario(name: &str) -> Option<ScenarioSpec> {
    let (profile, height, length, start, v0) = match name {
        "hopa" => (1, 0.14, 2.5, 1.5, 25.0),
        "wavy" => (2, 0.05, 2.0, 1.0, 15.0),
        _ => return None,
    };
    let mut set = BTreeMap::new();
    set.insert("road.profile".to_string(), SetValue::Int(profile));
    set.insert("road.height".to_string(), SetValue::Real(height));
    set.insert("road.length".to_string(), SetValue::Real(length));
    set.insert("road.start".to_string(), SetValue::Real(start));
    set.insert("vehicle.v0".to_string(), SetValue::Real(v0));
    Some(ScenarioSpec {
        name: name.to_string(),
        start: 0.0,
        stop: 1.6,
        step: None,
        set,
    })
}

/// Adjusters of each valve system (paper Table 1): d1 low-speed compression, d2 high-speed
/// compression, d3 low-speed rebound, d4 high-speed rebound.
pub fn valve_adjusters(valves: u8) -> Option<&'static [&'static str]> {
    match valves {
        1 => Some(&["d4"]),
        2 => Some(&["d2", "d4"]),
        3 => Some(&["d2", "d3", "d4"]),
        4 => Some(&["d1", "d2", "d3", "d4"]),
        _ => None,
    }
}

/// The paper's problem: one scenario, a valve system per axle bounded to +-50 % of set0,
/// objectives normalised by set0.
pub fn paper_problem(scenario: &str, valves: u8) -> Option<ProblemSpec> {
    let sc = paper_scenario(scenario)?;
    let mut design = Vec::new();
    for axle in ["front", "rear"] {
        for d in valve_adjusters(valves)? {
            design.push(DesignVar {
                name: format!("damper.{axle}.{d}"),
                lower: 0.5,
                upper: 1.5,
                baseline: Some(1.0),
                integer: false,
                step: None,
            });
        }
    }
    let (o1, o2) = match scenario {
        "hopa" => ("objective.peak_pitch", "objective.peak_az"),
        _ => ("objective.std_az", "objective.max_std_Fz"),
    };
    let obj = |name: &str, output: &str| ObjectiveSpec {
        name: name.into(),
        output: output.into(),
        reduce: Reduction::Final,
        aggregate: Aggregate::Worst,
        normalise: true,
        scenarios: None,
        over_samples: None,
        q: None,
        k: None,
    };
    Some(ProblemSpec {
        title: Some(format!("{scenario}, {valves}-way dampers")),
        design,
        scenario: vec![sc],
        objective: vec![obj("w1", o1), obj("w2", o2)],
        constraint: vec![],
        fixed: BTreeMap::new(),
        uncertain: vec![],
        robust: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_valve_systems_follow_table_1() {
        let counts: Vec<usize> = (1..=4)
            .map(|v| paper_problem("hopa", v).unwrap().design.len())
            .collect();
        assert_eq!(counts, vec![2, 4, 6, 8]);
        let one = paper_problem("wavy", 1).unwrap();
        assert_eq!(one.design[0].name, "damper.front.d4");
        assert_eq!(one.design[1].name, "damper.rear.d4");
        assert_eq!(one.objective[1].output, "objective.max_std_Fz");
        assert!(paper_problem("moon", 4).is_none());
        assert!(paper_problem("hopa", 5).is_none());
    }
}
