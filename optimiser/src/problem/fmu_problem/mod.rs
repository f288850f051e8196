//! A problem evaluated on an FMU: each design is simulated in every scenario on the worker's
//! own instance (reused through fmi2Reset), the outputs reduced over the communication grid,
//! aggregated over scenarios and normalised by the baseline design.

use super::spec::{Aggregate, ProblemSpec, Reduction, SampleNormalise, ScenarioSpec, SetValue};
use super::{Evaluation, PartResult, Problem};
use crate::fmu::{
    Causality, FmiVersion, Fmu, FmuError, FmuInstance, ScalarVariable, StepOutcome, VarType,
};
use crate::robust::OverSamples;
use anyhow::{anyhow, bail, Result};
use std::sync::Arc;

mod evaluation;
mod run;

#[derive(Clone, Debug)]
struct Var {
    name: String,
    vr: u32,
    ty: VarType,
}

#[derive(Clone, Debug)]
struct Quantity {
    var: Var,
    reduce: Reduction,
    aggregate: Aggregate,
}

/// One value set before initialisation.
#[derive(Clone, Debug)]
enum Setting {
    Number(Var, f64),
    Text(Var, String),
}

#[derive(Clone, Debug)]
struct Scenario {
    spec: ScenarioSpec,
    settings: Vec<Setting>,
}

/// What one sample of a robust problem changes: per scenario, the settings it makes (after
/// the scenario's own), and the factors on design variables (relative tolerances).
#[derive(Clone, Debug, Default)]
struct Overlay {
    settings: Vec<Vec<Setting>>,
    factors: Vec<(usize, f64)>,
}

/// How a robust problem sums up its samples.
#[derive(Clone, Debug)]
struct RobustParts {
    objectives: Vec<OverSamples>,
    constraints: Vec<OverSamples>,
    normalise: SampleNormalise,
}

/// The communication points after `start` up to `stop` in steps of `h` (start + k h, the
/// last one exactly `stop`).
///
/// ```
/// use orca_optimiser::problem::fmu_problem::communication_points;
/// assert_eq!(communication_points(0.0, 1.0, 0.4), [0.4, 0.8, 1.0]);
/// assert_eq!(communication_points(0.0, 1.6, 1.6), [1.6]);
/// ```
pub fn communication_points(start: f64, stop: f64, h: f64) -> Vec<f64> {
    let n = ((stop - start) / h - 1e-9).ceil().max(1.0) as u64;
    (1..=n)
        .map(|k| if k == n { stop } else { start + k as f64 * h })
        .collect()
}

/// The most communication points one simulation may have (a run sampled beyond it is refused
/// before it starts, never left to exhaust the memory).
/// A simulation's modelled cost in model predictions, `--algorithm auto`'s cost ratio per
/// simulation unless `--cost-ratio` says otherwise: the bundled car's hopa and wavy runs,
/// timed on the first batch, come to this power of two (docs/auto.md). A fixed figure
/// rather than a clock's, so that a seed gives one result on any machine and at any load;
/// an FMU much dearer or cheaper than the car is given its own with `--cost-ratio R`, or
/// `--cost-ratio measure`.
pub const SIMULATION_COST_RATIO: f64 = 512.0;
pub const MAX_COMMUNICATION_POINTS: u64 = 10_000_000;

/// How many communication points `communication_points(start, stop, h)` gives, without
/// making them (so that a huge count can be refused first).
///
/// ```
/// use orca_optimiser::problem::fmu_problem::{communication_points, point_count};
/// assert_eq!(point_count(0.0, 1.6, 1e-3), communication_points(0.0, 1.6, 1e-3).len() as u64);
/// assert_eq!(point_count(0.0, 1e8, 1e-3), 100_000_000_000);
/// ```
pub fn point_count(start: f64, stop: f64, h: f64) -> u64 {
    ((stop - start) / h - 1e-9).ceil().max(1.0) as u64
}

/// Sampled outputs of one simulation: the sample times and, per output, its name and series.
pub type Trace = (Vec<f64>, Vec<(String, Vec<f64>)>);

pub struct FmuProblem {
    pub fmu: Arc<Fmu>,
    pub spec: ProblemSpec,
    design: Vec<Var>,
    fixed: Vec<Setting>,
    scenarios: Vec<Scenario>,
    objectives: Vec<Quantity>,
    constraints: Vec<(Quantity, Option<f64>, Option<f64>)>,
    /// Baseline values of the objectives (raw, absolute), once computed.
    normalisers: Vec<f64>,
    /// Added after dividing: 0, or 2 where the baseline value is negative, so that
    /// w = 1 + (v - v0) / |v0| and set0 keeps w = 1 with smaller still better.
    offsets: Vec<f64>,
    /// Whether an objective is relative to set0 whose values are not yet known: the
    /// problem is not [`Problem::ready`] until they are.
    awaits_baseline: bool,
    /// Output value references read at every communication point.
    watched: Vec<u32>,
    /// Per objective then constraint, per scenario: whether the scenario counts for it.
    applies: Vec<Vec<bool>>,
    /// One overlay per sample (a single empty one for a nominal problem).
    samples: Vec<Overlay>,
    /// Per scenario: whether any sample changes it (unchanged ones are simulated once).
    sampled: Vec<bool>,
    robust: Option<RobustParts>,
}

/// Refuses the variables orca-opt cannot set or read: arrays, and FMI 3.0's Float32,
/// 8/16-bit and unsigned integers, binaries and clocks.
pub fn supported(v: &ScalarVariable) -> Result<(), FmuError> {
    let why = "orca-opt sets and reads Float64 (Real), Int32, Int64, Boolean and String scalars";
    if v.dimensions > 0 {
        return Err(FmuError::Unsupported {
            name: v.name.clone(),
            what: format!("an array ({} dimensions)", v.dimensions),
            why,
        });
    }
    match v.var_type {
        VarType::Real | VarType::Integer | VarType::Int64 | VarType::Boolean | VarType::String => {
            Ok(())
        }
        other => Err(FmuError::Unsupported {
            name: v.name.clone(),
            what: format!("of type {}", other.name(FmiVersion::V3)),
            why,
        }),
    }
}

/// One FMU instance per worker thread.
pub struct FmuWorker {
    instance: Option<FmuInstance>,
}

fn settable(fmu: &Fmu, name: &str) -> Result<Var, FmuError> {
    let v = fmu.description.variable(name)?;
    supported(v)?;
    Ok(Var {
        name: v.name.clone(),
        vr: v.value_reference,
        ty: v.var_type,
    })
}

impl FmuProblem {
    /// The problem `spec` on `fmu`. A robust problem whose sample set is not drawn yet draws
    /// it from its `[robust]` seed, else from seed 1 (`orca-opt optimise` draws it from
    /// `--seed` first); the set is then in `spec.robust`.
    pub fn new(fmu: Arc<Fmu>, spec: ProblemSpec) -> Result<FmuProblem> {
        super::spec::validate(&spec).map_err(|e| anyhow!(e))?;
        let mut spec = spec;
        super::spec::draw_sample_set(&mut spec, 1).map_err(|e| anyhow!(e))?;
        let md = &fmu.description;
        let param = |name: &str| -> Result<Var> {
            let v = settable(&fmu, name)?;
            let sv = md.variable(name)?;
            if !matches!(sv.causality, Causality::Parameter | Causality::Input) {
                bail!("variable \"{name}\" has causality {} and cannot be set; choose a parameter or input", sv.causality);
            }
            Ok(v)
        };
        // A value of the variable's kind: text for String variables, numbers for the others.
        let setting = |name: &str, val: &SetValue| -> Result<Setting> {
            let v = param(name)?;
            match (v.ty, val) {
                (VarType::String, SetValue::Text(t)) => Ok(Setting::Text(v, t.clone())),
                (VarType::String, _) => {
                    bail!("variable \"{name}\" is a String: give it a quoted text (a file name)")
                }
                (_, SetValue::Text(t)) => {
                    bail!("variable \"{name}\" is numeric, not a String: \"{t}\" is not a number")
                }
                (_, x) => {
                    let x = x.as_f64();
                    let sv = md.variable(name)?;
                    let (lo, hi) = (
                        sv.min.unwrap_or(f64::NEG_INFINITY),
                        sv.max.unwrap_or(f64::INFINITY),
                    );
                    if !x.is_finite() || x < lo || x > hi {
                        bail!(
                            "{name} = {} is outside the variable's range [{}, {}]{}",
                            crate::report::num(x),
                            crate::report::num(lo),
                            crate::report::num(hi),
                            sv.unit
                                .as_ref()
                                .map(|u| format!(" {u}"))
                                .unwrap_or_default()
                        );
                    }
                    Ok(Setting::Number(v, x))
                }
            }
        };
        let output = |name: &str| -> Result<Var> {
            let v = settable(&fmu, name)?;
            if !matches!(v.ty, VarType::Real | VarType::Integer | VarType::Int64) {
                bail!("output \"{name}\" is not numeric");
            }
            let sv = md.variable(name)?;
            if matches!(
                sv.causality,
                Causality::Parameter | Causality::Input | Causality::Independent
            ) {
                bail!("\"{name}\" is {} {}, not a result of the simulation: objectives and constraints must name outputs (or local or calculated variables)", if sv.causality == Causality::Input { "an" } else { "a" }, sv.causality);
            }
            Ok(v)
        };
        let mut design = Vec::new();
        for d in &spec.design {
            let v = param(&d.name)?;
            let whole = matches!(v.ty, VarType::Integer | VarType::Int64);
            if v.ty != VarType::Real && !(whole && d.integer) {
                if whole {
                    bail!(
                        "design variable \"{}\" is an Integer variable: give it integer = true",
                        d.name
                    );
                }
                bail!(
                    "design variable \"{}\" must be Real (or Integer with integer = true)",
                    d.name
                );
            }
            let sv = md.variable(&d.name)?;
            if let (Some(mn), true) = (sv.min, d.lower < sv.min.unwrap_or(f64::NEG_INFINITY)) {
                bail!(
                    "design variable \"{}\": lower bound {} is below the FMU's minimum {mn}",
                    d.name,
                    d.lower
                );
            }
            if let (Some(mx), true) = (sv.max, d.upper > sv.max.unwrap_or(f64::INFINITY)) {
                bail!(
                    "design variable \"{}\": upper bound {} is above the FMU's maximum {mx}",
                    d.name,
                    d.upper
                );
            }
            design.push(v);
        }
        let mut fixed = Vec::new();
        for (k, val) in &spec.fixed {
            fixed.push(setting(k, val)?);
        }
        let mut scenarios = Vec::new();
        for s in &spec.scenario {
            let mut settings = Vec::new();
            for (k, val) in &s.set {
                settings.push(setting(k, val).map_err(|e| anyhow!("scenario {}: {e}", s.name))?);
            }
            scenarios.push(Scenario {
                spec: s.clone(),
                settings,
            });
        }
        let objectives = spec
            .objective
            .iter()
            .map(|o| {
                Ok(Quantity {
                    var: output(&o.output)?,
                    reduce: o.reduce,
                    aggregate: o.aggregate,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let constraints = spec
            .constraint
            .iter()
            .map(|c| {
                Ok((
                    Quantity {
                        var: output(&c.output)?,
                        reduce: c.reduce,
                        aggregate: c.aggregate,
                    },
                    c.lower,
                    c.upper,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        // Which scenarios each objective, then each constraint, is taken from.
        let applies: Vec<Vec<bool>> = spec
            .objective
            .iter()
            .map(|o| &o.scenarios)
            .chain(spec.constraint.iter().map(|c| &c.scenarios))
            .map(|list| {
                spec.scenario
                    .iter()
                    .map(|s| list.as_ref().is_none_or(|l| l.contains(&s.name)))
                    .collect()
            })
            .collect();
        let mut watched: Vec<u32> = objectives
            .iter()
            .chain(constraints.iter().map(|c| &c.0))
            .filter(|q| q.reduce != Reduction::Final && q.var.ty == VarType::Real)
            .map(|q| q.var.vr)
            .collect();
        watched.sort_unstable();
        watched.dedup();
        let n = objectives.len();
        // The samples: what each changes in each scenario.
        let dims = super::spec::uncertain_dimensions(&spec).map_err(|e| anyhow!(e))?;
        let mut samples = vec![Overlay {
            settings: vec![Vec::new(); scenarios.len()],
            factors: Vec::new(),
        }];
        let mut sampled = vec![false; scenarios.len()];
        let mut robust = None;
        if let Some(r) = &spec.robust {
            let set = r.sample_set.clone().unwrap_or_default();
            samples = Vec::with_capacity(set.len());
            for (j, row) in set.iter().enumerate() {
                let mut o = Overlay {
                    settings: vec![Vec::new(); scenarios.len()],
                    factors: Vec::new(),
                };
                for (d, &u) in dims.iter().zip(row) {
                    let entry = &spec.uncertain[d.entry];
                    let what =
                        |e: anyhow::Error| anyhow!("uncertain {}: sample {}: {e:#}", d.name, j + 1);
                    if let Some(k) = spec.design.iter().position(|v| v.name == d.name) {
                        if !d.relative {
                            bail!("uncertain {}: it is a design variable; give relative = true (a tolerance on the design's value)", d.name);
                        }
                        o.factors.push((k, 1.0 + u));
                        continue;
                    }
                    let sv = md
                        .variable(&d.name)
                        .map_err(|e| anyhow!("uncertain {}: {e}", d.name))?;
                    for (si, sc) in spec.scenario.iter().enumerate() {
                        if !entry
                            .scenarios
                            .as_ref()
                            .is_none_or(|l| l.contains(&sc.name))
                        {
                            continue;
                        }
                        let value = if d.relative {
                            let base = sc
                                .set
                                .get(&d.name)
                                .or_else(|| spec.fixed.get(&d.name))
                                .map(SetValue::as_f64)
                                .or(sv.start)
                                .ok_or_else(|| anyhow!("uncertain {}: relative = true, but it has no value to be relative to (no start value, setting or fixed value)", d.name))?;
                            base * (1.0 + u)
                        } else {
                            u
                        };
                        let val = match sv.var_type {
                            VarType::Real => SetValue::Real(value),
                            _ => SetValue::Int(value.round() as i64),
                        };
                        o.settings[si].push(setting(&d.name, &val).map_err(what)?);
                        sampled[si] = true;
                    }
                }
                samples.push(o);
            }
            let objectives = spec.objective.iter().map(|o| o.over());
            let constraints = spec.constraint.iter().map(|c| c.over());
            robust = Some(RobustParts {
                objectives: objectives
                    .collect::<Result<_, _>>()
                    .map_err(|e| anyhow!(e))?,
                constraints: constraints
                    .collect::<Result<_, _>>()
                    .map_err(|e| anyhow!(e))?,
                normalise: r.normalise,
            });
        }
        let awaits_baseline = spec.objective.iter().any(|o| o.normalise);
        Ok(FmuProblem {
            fmu,
            applies,
            samples,
            sampled,
            robust,
            spec,
            design,
            fixed,
            scenarios,
            objectives,
            constraints,
            normalisers: vec![1.0; n],
            offsets: vec![0.0; n],
            awaits_baseline,
            watched,
        })
    }

    /// Whether the problem is robust (has a sample set).
    pub fn is_robust(&self) -> bool {
        self.robust.is_some()
    }

    /// Into how many parts an evaluation splits: the samples, when every sample simulates
    /// every scenario anew (a scenario no sample changes is simulated once per design, so
    /// such a problem is evaluated whole).
    pub fn split_parts(&self) -> usize {
        let anew =
            self.sampled.iter().all(|&s| s) || self.samples.iter().all(|o| !o.factors.is_empty());
        if self.robust.is_some() && anew {
            self.samples.len()
        } else {
            1
        }
    }

    /// How many scenarios a design is simulated in.
    pub fn scenario_count(&self) -> usize {
        self.scenarios.len()
    }

    /// How many samples each design is simulated at (1 for a nominal problem).
    pub fn sample_count(&self) -> usize {
        self.samples.len()
    }

    /// How many simulations one design costs: every sampled scenario at every sample, the
    /// others once.
    ///
    /// A scenario no sample's settings change is simulated anew at every sample that scales
    /// a design variable (a tolerance on the design), and once for all the samples that do
    /// not, as the evaluation does (`raw_at` in `run.rs`).
    pub fn simulations_per_design(&self) -> usize {
        let n = self.samples.len();
        let scaling = self
            .samples
            .iter()
            .filter(|o| !o.factors.is_empty())
            .count();
        let unsampled = scaling + usize::from(scaling < n);
        self.sampled
            .iter()
            .map(|&s| if s { n } else { unsampled })
            .sum()
    }

    /// The per-sample values within raw values of [`FmuProblem::raw_all`]: one row per
    /// sample, each with the objectives then the constraint quantities.
    pub fn per_sample<'a>(&self, raw: &'a [f64]) -> Vec<&'a [f64]> {
        let n = self.objectives.len() + self.constraints.len();
        raw.chunks(n.max(1)).collect()
    }

    /// The baseline design (set0): each variable's baseline, or the middle of its bounds.
    pub fn baseline_design(&self) -> Vec<f64> {
        self.spec
            .design
            .iter()
            .map(|d| d.baseline.unwrap_or(0.5 * (d.lower + d.upper)))
            .collect()
    }

    /// The value parameter `name` takes in scenario `scenario` for design `x`: the design
    /// variable's value, else the scenario's setting, else the problem's fixed value, else the
    /// FMU's start value; `None` when the FMU has no such variable or no start value.
    pub fn parameter_value(&self, x: &[f64], scenario: usize, name: &str) -> Option<f64> {
        if let Some(k) = self.spec.design.iter().position(|d| d.name == name) {
            return x.get(k).copied();
        }
        if let Some(v) = self
            .spec
            .scenario
            .get(scenario)
            .and_then(|s| s.set.get(name))
        {
            return Some(v.as_f64());
        }
        if let Some(v) = self.spec.fixed.get(name) {
            return Some(v.as_f64());
        }
        self.fmu.description.variable(name).ok()?.start
    }

    /// The text a String parameter takes in scenario `scenario` (its setting there, else the
    /// problem's fixed value); `None` when neither sets it.
    pub fn text_value(&self, scenario: usize, name: &str) -> Option<String> {
        self.spec
            .scenario
            .get(scenario)
            .and_then(|s| s.set.get(name))
            .or_else(|| self.spec.fixed.get(name))
            .and_then(|v| v.as_text())
            .map(str::to_string)
    }

    /// Simulates design `x` in scenario `scenario` and samples the Real or Integer outputs
    /// `names` every `dt` seconds (the FMU must accept that communication step): the sample
    /// times and, per name, its series. What the FMU lacks among `names` is skipped; the
    /// names kept are returned with their series.
    pub fn trace(&self, x: &[f64], scenario: usize, names: &[&str], dt: f64) -> Result<Trace> {
        let sc = self
            .scenarios
            .get(scenario)
            .ok_or_else(|| anyhow!("no scenario {scenario}"))?;
        let md = &self.fmu.description;
        let kept: Vec<&ScalarVariable> = names
            .iter()
            .filter_map(|n| md.variable(n).ok())
            .filter(|v| matches!(v.var_type, VarType::Real | VarType::Integer))
            .collect();
        let mut inst = self.fmu.instantiate("orca-opt trace", false)?;
        let s = &sc.spec;
        inst.setup_experiment(None, s.start, Some(s.stop))?;
        Self::apply(&mut inst, &self.fixed)?;
        Self::apply(&mut inst, &sc.settings)?;
        let design: Vec<(Var, f64)> = self.design.iter().cloned().zip(x.iter().copied()).collect();
        Self::set_values(&mut inst, &design)?;
        inst.enter_initialization_mode()?;
        inst.exit_initialization_mode()?;
        let vars: Vec<Var> = kept
            .iter()
            .map(|v| Var {
                name: v.name.clone(),
                vr: v.value_reference,
                ty: v.var_type,
            })
            .collect();
        let mut times = vec![s.start];
        let mut series: Vec<Vec<f64>> = vars
            .iter()
            .map(|v| Self::read(&mut inst, v).map(|x| vec![x]))
            .collect::<Result<_, _>>()?;
        let mut t = s.start;
        for next in communication_points(s.start, s.stop, dt) {
            let outcome = inst
                .do_step(t, next - t)
                .map_err(|e| anyhow!("scenario {} at t = {t}: {e}", s.name))?;
            if let StepOutcome::Terminated(end) = outcome {
                bail!("scenario {}: the FMU ended the simulation itself at t = {end}, before the stop time {}", s.name, s.stop);
            }
            t = next;
            times.push(t);
            for (v, out) in vars.iter().zip(series.iter_mut()) {
                out.push(Self::read(&mut inst, v)?);
            }
        }
        let _ = inst.terminate();
        Ok((
            times,
            vars.into_iter().map(|v| v.name).zip(series).collect(),
        ))
    }

    /// A worker of its own: an instance of the FMU. It gives raw values whether or not the
    /// problem is normalised yet (worker processes and MPI ranks compute only those).
    pub fn new_worker(&self) -> Result<FmuWorker> {
        Ok(FmuWorker {
            instance: Some(self.fmu.instantiate("orca-opt", false)?),
        })
    }

    /// Simulates the baseline and uses its objective values to normalise (paper eq. 5, 6);
    /// returns its raw values (objectives, then constraint quantities).
    pub fn normalise_by_baseline(&mut self) -> Result<Vec<f64>> {
        let mut w = self.new_worker()?;
        let raw = self
            .raw_all(&mut w, &self.baseline_design())
            .map_err(|e| anyhow!("the baseline design (set0) failed to simulate: {e}"))?;
        self.set_normalisers(&raw)?;
        Ok(self.finish(Ok(raw)).raw)
    }

    /// The margin of each constraint in raw values `raw` (objectives, then constraint
    /// quantities, as `raw_names`): how far the quantity stays inside its bounds, in its own
    /// unit; negative by how much it violates them.
    pub fn constraint_margins(&self, raw: &[f64]) -> Vec<f64> {
        let n_obj = self.objectives.len();
        self.constraints
            .iter()
            .enumerate()
            .map(|(k, (_, lo, hi))| {
                raw.get(n_obj + k)
                    .map_or(f64::NAN, |v| -constraint_value(*v, *lo, *hi))
            })
            .collect()
    }

    /// Column names of the margins of `constraint_margins`.
    pub fn margin_names(&self) -> Vec<String> {
        self.spec
            .constraint
            .iter()
            .map(|c| format!("margin {}", c.output))
            .collect()
    }

    /// Each constraint in words: its quantity and bounds, e.g. "min of
    /// suspension.rear.stroke >= -0.16".
    pub fn constraint_texts(&self) -> Vec<String> {
        self.spec
            .constraint
            .iter()
            .map(|c| {
                let mut b = Vec::new();
                if let Some(lo) = c.lower {
                    b.push(format!(">= {lo}"));
                }
                if let Some(hi) = c.upper {
                    b.push(format!("<= {hi}"));
                }
                format!(
                    "{} of {} {}",
                    serde_json::to_value(c.reduce)
                        .ok()
                        .and_then(|v| v.as_str().map(str::to_string))
                        .unwrap_or_default(),
                    c.output,
                    b.join(" and ")
                )
            })
            .collect()
    }
}

/// The FMU variable a raw-value or margin column is of ("constraint X" and "margin X" are
/// of X), for its unit.
///
/// ```
/// use orca_optimiser::problem::fmu_problem::column_variable;
/// assert_eq!(column_variable("constraint suspension.rear.stroke"), "suspension.rear.stroke");
/// assert_eq!(column_variable("margin seat.az"), "seat.az");
/// assert_eq!(column_variable("seat.az"), "seat.az");
/// ```
pub fn column_variable(name: &str) -> &str {
    name.strip_prefix("constraint ")
        .or_else(|| name.strip_prefix("margin "))
        .unwrap_or(name)
}

/// g(v) of a bounded quantity: positive by how much `v` violates its bounds, negative by how
/// far it stays inside them.
fn constraint_value(v: f64, lo: Option<f64>, hi: Option<f64>) -> f64 {
    let mut g = f64::NEG_INFINITY;
    if let Some(lo) = lo {
        g = g.max(lo - v);
    }
    if let Some(hi) = hi {
        g = g.max(v - hi);
    }
    g
}

fn reduce(v: &[f64], r: Reduction) -> f64 {
    let n = v.len() as f64;
    match r {
        Reduction::Final => *v.last().unwrap_or(&f64::NAN),
        Reduction::Max => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        Reduction::Min => v.iter().copied().fold(f64::INFINITY, f64::min),
        Reduction::MaxAbs => v.iter().map(|x| x.abs()).fold(0.0, f64::max),
        Reduction::Mean => v.iter().sum::<f64>() / n,
        Reduction::Std => {
            let m = v.iter().sum::<f64>() / n;
            (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n).sqrt()
        }
    }
}

impl Problem for FmuProblem {
    type Worker = FmuWorker;

    fn variable_names(&self) -> Vec<String> {
        self.design.iter().map(|d| d.name.clone()).collect()
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.spec
            .design
            .iter()
            .map(|d| (d.lower, d.upper))
            .collect()
    }
    fn objective_names(&self) -> Vec<String> {
        self.spec.objective.iter().map(|o| o.name.clone()).collect()
    }
    /// The objectives' outputs, then "constraint OUTPUT" per constraint (its quantity).
    fn raw_names(&self) -> Vec<String> {
        self.spec
            .objective
            .iter()
            .map(|o| o.output.clone())
            .chain(
                self.spec
                    .constraint
                    .iter()
                    .map(|c| format!("constraint {}", c.output)),
            )
            .collect()
    }
    fn fingerprint_details(&self) -> Vec<(String, String)> {
        let json = |v: serde_json::Result<String>| v.unwrap_or_default();
        let baselines: Vec<Option<f64>> = self.spec.design.iter().map(|d| d.baseline).collect();
        let mut out = vec![
            (
                "scenarios".into(),
                json(serde_json::to_string(&self.spec.scenario)),
            ),
            (
                "fixed values".into(),
                json(serde_json::to_string(&self.spec.fixed)),
            ),
            (
                "objective outputs".into(),
                json(serde_json::to_string(&self.spec.objective)),
            ),
            (
                "constraints".into(),
                json(serde_json::to_string(&self.spec.constraint)),
            ),
            (
                "baseline design".into(),
                json(serde_json::to_string(&baselines)),
            ),
        ];
        // Only robust problems name their samples, so older checkpoints still resume.
        if self.spec.robust.is_some() {
            out.push((
                "uncertain settings".into(),
                json(serde_json::to_string(&self.spec.uncertain)),
            ));
            out.push((
                "robust samples".into(),
                json(serde_json::to_string(&self.spec.robust)),
            ));
        }
        out
    }
    fn simulations_per_evaluation(&self) -> usize {
        self.simulations_per_design()
    }
    fn cost_ratio(&self) -> f64 {
        SIMULATION_COST_RATIO * self.simulations_per_design() as f64
    }
    fn steps(&self) -> Vec<Option<f64>> {
        if self.spec.design.iter().all(|d| d.spacing().is_none()) {
            return Vec::new();
        }
        self.spec.design.iter().map(|d| d.spacing()).collect()
    }
    fn parts(&self) -> usize {
        self.split_parts()
    }
    fn evaluate_part(&self, w: &mut FmuWorker, x: &[f64], part: usize) -> PartResult {
        if self.split_parts() == 1 && part == 0 {
            self.raw_all(w, x)
        } else {
            self.raw_sample(w, x, part)
        }
    }
    fn combine(&self, parts: Vec<PartResult>) -> Evaluation {
        self.finish_parts(parts)
    }
    fn make_worker(&self) -> Result<FmuWorker> {
        self.new_worker()
    }
    fn ready(&self) -> Result<()> {
        if self.awaits_baseline {
            anyhow::bail!(
                "the objectives are relative to set0, which has not been simulated: normalise the problem by its baseline before evaluating it"
            );
        }
        Ok(())
    }
    fn evaluate(&self, w: &mut FmuWorker, x: &[f64]) -> Evaluation {
        self.finish(self.raw_all(w, x))
    }
    fn seed_designs(&self) -> Vec<Vec<f64>> {
        if self.spec.design.iter().all(|d| d.baseline.is_some()) {
            vec![self.baseline_design()]
        } else {
            Vec::new()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reductions() {
        let v = [1.0, -3.0, 2.0];
        assert_eq!(reduce(&v, Reduction::MaxAbs), 3.0);
        assert_eq!(reduce(&v, Reduction::Min), -3.0);
        assert_eq!(reduce(&v, Reduction::Final), 2.0);
        assert!((reduce(&v, Reduction::Std) - (14.0f64 / 3.0 - 0.0).sqrt()).abs() < 1e-12);
        assert_eq!(reduce(&v, Reduction::Max), 2.0);
        assert_eq!(reduce(&v, Reduction::Mean), 0.0);
        let w = [0.5, 4.0, -1.5, 3.0];
        assert_eq!(reduce(&w, Reduction::Mean), 1.5);
        assert_eq!(reduce(&w, Reduction::Max), 4.0);
        assert_eq!(reduce(&[-2.0, -0.5], Reduction::Max), -0.5);
    }

    #[test]
    fn constraint_values_measure_the_violation() {
        assert_eq!(constraint_value(-0.2, Some(-0.16), None), -0.16 + 0.2);
        assert_eq!(constraint_value(-0.1, Some(-0.16), None), -0.16 + 0.1);
        assert_eq!(constraint_value(3.0, None, Some(2.0)), 1.0);
        assert_eq!(constraint_value(1.5, Some(1.0), Some(2.0)), -0.5);
        assert_eq!(constraint_value(0.0, Some(1.0), Some(2.0)), 1.0);
    }
}
