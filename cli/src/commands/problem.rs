//! `orca-opt problem`: the built-in paper problem as a commented TOML problem file, the
//! starting point for one's own (`optimise --problem` runs it to the same result).

use super::check_scenario;
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::usage;
use orca_optimiser::orca::paper;
use orca_optimiser::problem::spec::ProblemSpec;
use orca_optimiser::problem::spec::{Aggregate, Reduction, SetValue};

#[derive(Args)]
pub struct ProblemArgs {
    /// Paper scenario: hopa (the jump, 25 m/s) or wavy (waves, 15 m/s).
    #[arg(long, default_value = "hopa")]
    scenario: String,
    /// Valve system: 1, 2, 3 or 4-way adjustable dampers.
    #[arg(long, default_value_t = 4)]
    valves: u8,
}

fn value(v: &SetValue) -> String {
    match v {
        SetValue::Bool(b) => b.to_string(),
        SetValue::Int(i) => i.to_string(),
        SetValue::Real(r) => format!("{r:?}"),
        SetValue::Text(t) => format!("{t:?}"),
    }
}

fn reduction(r: Reduction) -> &'static str {
    match r {
        Reduction::Final => "final",
        Reduction::Max => "max",
        Reduction::Min => "min",
        Reduction::MaxAbs => "max_abs",
        Reduction::Mean => "mean",
        Reduction::Std => "std",
    }
}

/// `spec` as a commented TOML problem file.
pub fn template(spec: &ProblemSpec, scenario: &str, valves: u8) -> String {
    let mut t = String::new();
    let line = |t: &mut String, s: &str| {
        t.push_str(s);
        t.push('\n');
    };
    line(&mut t, &format!("# The paper's {scenario} problem with {valves}-way dampers, as `orca-opt optimise --scenario {scenario} --valves {valves}` runs it."));
    line(
        &mut t,
        "# Run it with `orca-opt optimise --problem THIS.toml`; change it into your own problem.",
    );
    line(
        &mut t,
        "# Names are the FMU's variables (`orca-opt info` lists them with units and ranges).",
    );
    line(
        &mut t,
        &format!("title = {:?}", spec.title.clone().unwrap_or_default()),
    );
    line(&mut t, "# fixed = { \"solver.rtol\" = 1e-6, \"damper.front.table\" = \"front.csv\" }   # set in every scenario; files are read from this file's folder");
    for d in &spec.design {
        line(&mut t, "");
        line(&mut t, "[[design]]                 # a design variable: an FMU parameter searched between lower and upper");
        line(&mut t, &format!("name = {:?}", d.name));
        line(&mut t, &format!("lower = {:?}", d.lower));
        line(&mut t, &format!("upper = {:?}", d.upper));
        if let Some(b) = d.baseline {
            line(&mut t, &format!("baseline = {b:?}             # set0, the reference design the objectives are normalised by"));
        }
    }
    for s in &spec.scenario {
        line(&mut t, "");
        line(&mut t, "[[scenario]]               # one simulation per design; add more for several roads or speeds");
        line(&mut t, &format!("name = {:?}", s.name));
        if s.start != 0.0 {
            line(&mut t, &format!("start = {:?}", s.start));
        }
        line(
            &mut t,
            &format!("stop = {:?}                 # [s]", s.stop),
        );
        match s.step {
            Some(h) => line(&mut t, &format!("step = {h:?}")),
            None => line(&mut t, "# step = 0.001             # communication step [s]; absent: the whole run in one step (the objectives are computed inside the FMU)"),
        }
        let set: Vec<String> = s
            .set
            .iter()
            .map(|(k, v)| format!("{k:?} = {}", value(v)))
            .collect();
        line(&mut t, &format!("set = {{ {} }}", set.join(", ")));
    }
    for o in &spec.objective {
        line(&mut t, "");
        line(&mut t, "[[objective]]              # minimised");
        line(&mut t, &format!("name = {:?}", o.name));
        line(&mut t, &format!("output = {:?}", o.output));
        line(&mut t, &format!("reduce = {:?}           # over the communication grid: final | max | min | max_abs | mean | std", reduction(o.reduce)));
        line(
            &mut t,
            &format!(
                "aggregate = {:?}          # over the scenarios: worst | mean",
                match o.aggregate {
                    Aggregate::Worst => "worst",
                    Aggregate::Mean => "mean",
                }
            ),
        );
        line(
            &mut t,
            &format!(
                "normalise = {}            # divide by set0's value (w = 1 for set0)",
                o.normalise
            ),
        );
        if let Some(list) = &o.scenarios {
            line(&mut t, &format!("scenarios = {list:?}"));
        }
    }
    t.push_str(COMMENTED_OUT);
    t
}

/// The template's closing part: a constraint and a robust problem, commented out.
const COMMENTED_OUT: &str = r#"
# [[constraint]]           # a bound on a result, e.g. the front suspension's travel
# output = "objective.max_compression_front"
# upper = 0.2

# Robust: every design simulated at samples of uncertain settings (docs/robust.md).
# [robust]
# samples = 8              # plan = "latin_hypercube" (default) | "sobol" | "grid"
# [[uncertain]]            # distribution: uniform | normal (mean, sd) | grid (points) | choice (values)
# name = "vehicle.v0"
# distribution = "uniform"
# lower = 20.0
# upper = 30.0
# and in each [[objective]]: over_samples = "mean" (default) | "worst" | "quantile" (q) | "mean_plus_std" (k)
"#;

pub fn problem(a: ProblemArgs) -> Result<()> {
    check_scenario(&a.scenario)?;
    let spec = paper::paper_problem(&a.scenario, a.valves)
        .ok_or_else(|| usage(format!("--valves must be 1, 2, 3 or 4, got {}", a.valves)))?;
    print!("{}", template(&spec, &a.scenario, a.valves));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{paper, template, ProblemSpec};

    #[test]
    fn every_template_reads_back_as_its_problem() {
        for scenario in paper::SCENARIOS {
            for valves in 1..=4 {
                let spec = paper::paper_problem(scenario, valves).unwrap();
                let text = template(&spec, scenario, valves);
                let back: ProblemSpec = toml::from_str(&text).unwrap();
                assert_eq!(back, spec, "{scenario} {valves}-way:\n{text}");
            }
        }
    }
}
