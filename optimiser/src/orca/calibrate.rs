//! The paper-fidelity calibration (`orca-opt study calibrate`): which uncertain parameters of
//! the car may move and how far, the paper's targets, and the nested problem in which every
//! candidate parameter set is scored by running the paper's optimisations on it with the
//! project's own optimiser.
//!
//! A candidate is a vector of [`KNOBS`] multipliers of the FMU's start values. Its score has
//! two parts, so that a calibration that cannot meet every target shows the trade-off:
//! the miss of the jump (set0's time response on hopa and the hopa studies) and the miss of
//! the waves (the wavy studies and set0's wavy snapshot). A miss is the sum over its
//! [`TARGETS`] of (deviation / tolerance)², so a target inside its tolerance adds less than 1.

use super::paper;
use crate::algorithm::default_operators;
use crate::fmu::Fmu;
use crate::pareto::Individual;
use crate::problem::fmu_problem::FmuProblem;
use crate::problem::spec::SetValue;
use crate::problem::{Evaluation, Problem};
use crate::report;
use crate::run::{Driver, RunSettings};
use anyhow::{anyhow, Context, Result};
use std::collections::BTreeMap;
use std::sync::Arc;

/// One calibrated quantity: a multiplier `m` of the set0 start values of some FMU
/// parameters, each raised to its exponent (`start × m^e`), within a plausible range.
#[derive(Clone, Copy, Debug)]
pub struct Knob {
    pub name: &'static str,
    /// The parameters it scales and the exponent of each (-1: the reciprocal).
    pub parameters: &'static [(&'static str, f64)],
    pub lower: f64,
    pub upper: f64,
    /// Where the range comes from.
    pub reason: &'static str,
}

const COMPRESSION: &[(&str, f64)] = &[
    ("damper.front.c_ls_comp", 1.0),
    ("damper.front.c_hs_comp", 1.0),
    ("damper.rear.c_ls_comp", 1.0),
    ("damper.rear.c_hs_comp", 1.0),
];
const REBOUND: &[(&str, f64)] = &[
    ("damper.front.c_ls_reb", 1.0),
    ("damper.front.c_hs_reb", 1.0),
    ("damper.rear.c_ls_reb", 1.0),
    ("damper.rear.c_hs_reb", 1.0),
];

/// The uncertain parameters (docs/MODEL.md §14, [A] and [C]) the calibration moves, with
/// their ranges. The damper knobs act on set0's slopes, so the paper's ±50 % adjusters
/// stay relative to the calibrated set0.
///
/// ```
/// use orca_optimiser::orca::calibrate::KNOBS;
/// assert!(KNOBS.iter().all(|k| k.lower < 1.0 && 1.0 < k.upper));
/// assert!(KNOBS.iter().any(|k| k.name == "hysteresis_stiffness"));
/// ```
pub const KNOBS: &[Knob] = &[
    Knob {
        name: "compression",
        parameters: COMPRESSION,
        lower: 0.63,
        upper: 1.45,
        reason: "[C] set0 compression slopes; per-damper compression force at 1 m/s 0.6 to 2 kN (docs/MODEL.md §14: set0 0.96 kN front, 1.35 kN rear)",
    },
    Knob {
        name: "rebound",
        parameters: REBOUND,
        lower: 0.45,
        upper: 1.03,
        reason: "[C] set0 rebound slopes; per-damper rebound force at 1 m/s 1.5 to 4 kN (§14: set0 3.86 kN front, 3.42 kN rear)",
    },
    Knob {
        name: "low_speed",
        parameters: &[
            ("damper.front.c_ls_comp", 1.0),
            ("damper.rear.c_ls_comp", 1.0),
            ("damper.front.c_ls_reb", 1.0),
            ("damper.rear.c_ls_reb", 1.0),
        ],
        lower: 0.6,
        upper: 1.5,
        reason: "[C] low-speed share of the backbone (bleed against valve stack); the 1 m/s forces are held in their ranges by a constraint",
    },
    Knob {
        name: "front_rear",
        parameters: &[
            ("damper.front.c_ls_comp", 1.0),
            ("damper.front.c_hs_comp", 1.0),
            ("damper.front.c_ls_reb", 1.0),
            ("damper.front.c_hs_reb", 1.0),
            ("damper.rear.c_ls_comp", -1.0),
            ("damper.rear.c_hs_comp", -1.0),
            ("damper.rear.c_ls_reb", -1.0),
            ("damper.rear.c_hs_reb", -1.0),
        ],
        lower: 0.6,
        upper: 1.5,
        reason: "[C] front-to-rear damping balance (front × m, rear ÷ m); the 1 m/s forces are held in their ranges by a constraint",
    },
    Knob {
        name: "hysteresis_stiffness",
        parameters: &[("damper.k_h", 1.0)],
        lower: 0.1,
        upper: 2.0,
        reason: "[A] series (oil, mounts) stiffness 0.05 to 1 MN/m per damper around set0's 0.5",
    },
    Knob {
        name: "tyre_damping",
        parameters: &[("tyre.Ct", 1.0)],
        lower: 0.25,
        upper: 4.0,
        reason: "[A] radial tyre damping 250 to 4000 N s/m per axle, inside the 0 to 4000 of the prototype's sensitivity study (§17.4)",
    },
    Knob {
        name: "springs",
        parameters: &[
            ("spring.front.k_main", 1.0),
            ("spring.front.k_tender", 1.0),
            ("spring.rear.k_main", 1.0),
            ("spring.rear.k_tender", 1.0),
        ],
        lower: 0.78,
        upper: 1.55,
        reason: "[C] spring rates; ride frequency 1.1 to 1.7 Hz (§14, §16: set0 1.25 Hz front, 1.36 Hz rear; frequency ∝ √k)",
    },
    Knob {
        name: "bump_stop_damping",
        parameters: &[("stop.bump.c", 1.0)],
        lower: 0.5,
        upper: 2.0,
        reason: "[C] hydraulic bump-stop damping; 5 to 15 kN per unit at high speed (§14)",
    },
    Knob {
        name: "bump_stop_engagement",
        parameters: &[("stop.bump.s", 1.0)],
        lower: 0.85,
        upper: 1.15,
        reason: "[C] bump-stop engagement stroke -0.11 to -0.15 m, inside the 0.17 m bump travel",
    },
    Knob {
        name: "seat_position",
        parameters: &[("seat.x", 1.0)],
        lower: 0.65,
        upper: 1.3,
        reason: "[C] driver seat 0.41 to 0.82 m behind the CG (set0 0.63 m; §16.4: it sets the a_z peaks), between the axles",
    },
];

/// The first calibration (docs/MODEL.md §14, the prototype's set0): the values the knobs
/// multiply, whatever the FMU's start values are now, so the calibration is reproducible
/// after its result has become the FMU's defaults.
///
/// ```
/// use orca_optimiser::orca::calibrate::{first_calibration, KNOBS};
/// assert!(KNOBS.iter().flat_map(|k| k.parameters).all(|(n, _)| first_calibration(n).is_some()));
/// assert_eq!(first_calibration("damper.k_h"), Some(2.0e6));
/// ```
pub fn first_calibration(name: &str) -> Option<f64> {
    first_calibration_values()
        .into_iter()
        .find(|(n, _)| *n == name)
        .map(|(_, v)| v)
}

/// Every (name, value) of the first calibration, in the file's order.
///
/// ```
/// let v = orca_optimiser::orca::calibrate::first_calibration_values();
/// assert!(v.contains(&("seat.x", -0.63)));
/// ```
pub fn first_calibration_values() -> Vec<(&'static str, f64)> {
    FIRST_CALIBRATION
        .lines()
        .skip(1)
        .filter_map(|l| {
            let mut c = l.split(',');
            Some((c.next()?, c.next()?.parse::<f64>().ok()?))
        })
        .collect()
}

/// `modelDescription/first-calibration.csv`: name, value, source.
const FIRST_CALIBRATION: &str = include_str!("../../../modelDescription/first-calibration.csv");

/// Per-damper backbone forces of set0 at 1 m/s (docs/MODEL.md §14's dyno table): front
/// compression, rear compression, front rebound, rear rebound [N].
const SET0_FORCE_1MS: [f64; 4] = [960.0, 1353.0, 3863.0, 3422.0];

/// The plausible per-damper force ranges at 1 m/s (§14): compression, rebound [N].
const FORCE_RANGE: [(f64, f64); 2] = [(600.0, 2000.0), (1500.0, 4000.0)];

/// How a figure is compared with the paper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Goal {
    /// Within `tolerance` of `value`.
    Near(f64),
    /// At most `value` (a miss only above it).
    AtMost(f64),
    /// At least `value`.
    AtLeast(f64),
}

/// Which part of the score a target counts in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    Jump,
    Waves,
}

/// One target of the paper: a figure, its goal and the tolerance a miss is measured in.
#[derive(Clone, Copy, Debug)]
pub struct Target {
    /// The figure it checks (one of [`FIGURES`]).
    pub figure: &'static str,
    pub goal: Goal,
    pub tolerance: f64,
    pub part: Part,
    /// Where the paper says it.
    pub source: &'static str,
}

impl Target {
    /// The miss in tolerances (0 when the goal holds; signed: positive above).
    ///
    /// ```
    /// use orca_optimiser::orca::calibrate::{Goal, Part, Target};
    /// let t = Target { figure: "x", goal: Goal::Near(0.82), tolerance: 0.02, part: Part::Jump, source: "" };
    /// assert!((t.miss(0.86) - 2.0).abs() < 1e-12);
    /// let at_most = Target { goal: Goal::AtMost(1.0), ..t };
    /// assert_eq!(at_most.miss(0.9), 0.0);
    /// ```
    pub fn miss(&self, x: f64) -> f64 {
        if !x.is_finite() {
            return 1e3;
        }
        let d = match self.goal {
            Goal::Near(v) => x - v,
            Goal::AtMost(v) => (x - v).max(0.0),
            Goal::AtLeast(v) => (x - v).min(0.0),
        };
        d / self.tolerance
    }

    /// Whether the figure meets the target: within the tolerance of a `Near` goal; a bound
    /// (`AtMost`, `AtLeast`) holds strictly, its tolerance only scales the miss.
    ///
    /// ```
    /// use orca_optimiser::orca::calibrate::{Goal, Part, Target};
    /// let t = Target { figure: "x", goal: Goal::AtMost(0.0), tolerance: 0.02, part: Part::Waves, source: "" };
    /// assert!(t.met(0.0) && !t.met(0.001));
    /// ```
    pub fn met(&self, x: f64) -> bool {
        match self.goal {
            Goal::Near(_) => self.miss(x).abs() <= 1.0 + 1e-9,
            _ => self.miss(x) == 0.0,
        }
    }
}

/// The figures a candidate is measured by, in [`Figures::values`] order.
///
/// ```
/// assert_eq!(orca_optimiser::orca::calibrate::FIGURES.len(), 22);
/// ```
pub const FIGURES: [&str; 22] = [
    "hopa set0 peak pitch [deg]",
    "hopa set0 time of peak pitch [s]",
    "hopa set0 first seat a_z peak [g]",
    "hopa set0 second seat a_z peak [g]",
    "hopa set0 RR stroke min [m]",
    "hopa set0 RR stroke velocity min [m/s]",
    "wavy set0 RR min F_z 0.38-0.42 s [N]",
    "wavy set0 FR F_z at 0.40 s [N]",
    "hopa 4-way set1 w1",
    "hopa 4-way set1 w2",
    "hopa 4-way set2 w1",
    "hopa 4-way set2 w2",
    "wavy 4-way set1 w1",
    "wavy 4-way set1 w2",
    "wavy 4-way set2 w1",
    "wavy 4-way set2 w2",
    "hopa 1-way set1 w1",
    "hopa 1-way set2 w2",
    "wavy 1-way set1 w1",
    "wavy 1-way set2 w2",
    "hopa 1-way gain beyond half the 4-way's",
    "wavy 1-way gain beyond half the 4-way's",
];

/// The paper's targets (docs/MODEL.md §13, §15, §17).
///
/// ```
/// use orca_optimiser::orca::calibrate::{FIGURES, TARGETS};
/// assert!(TARGETS.iter().all(|t| FIGURES.contains(&t.figure)));
/// ```
pub const TARGETS: &[Target] = &[
    Target {
        figure: "hopa set0 peak pitch [deg]",
        goal: Goal::Near(12.0),
        tolerance: 1.0,
        part: Part::Jump,
        source: "§15: peak body pitch about 12° (nose down) at the front landing",
    },
    Target {
        figure: "hopa set0 time of peak pitch [s]",
        goal: Goal::Near(0.5),
        tolerance: 0.05,
        part: Part::Jump,
        source: "§15: at t about 0.5 s",
    },
    Target {
        figure: "hopa set0 first seat a_z peak [g]",
        goal: Goal::Near(4.0),
        tolerance: 0.4,
        part: Part::Jump,
        source: "§15: driver a_z peaks about 4 g and 3.5 g (±10 %)",
    },
    Target {
        figure: "hopa set0 second seat a_z peak [g]",
        goal: Goal::Near(3.5),
        tolerance: 0.35,
        part: Part::Jump,
        source: "§15: second a_z peak about 3.5 g (±10 %)",
    },
    Target {
        figure: "hopa set0 RR stroke min [m]",
        goal: Goal::Near(-0.15),
        tolerance: 0.02,
        part: Part::Jump,
        source: "§15: RR compression up to about -0.15 m",
    },
    Target {
        figure: "hopa set0 RR stroke velocity min [m/s]",
        goal: Goal::Near(-3.0),
        tolerance: 0.3,
        part: Part::Jump,
        source: "§15: RR stroke velocity up to about -3 m/s",
    },
    Target {
        figure: "wavy set0 RR min F_z 0.38-0.42 s [N]",
        goal: Goal::AtMost(0.0),
        tolerance: 500.0,
        part: Part::Waves,
        source: "§15: wavy, t = 0.40 s, RR fully unloaded",
    },
    Target {
        figure: "wavy set0 FR F_z at 0.40 s [N]",
        goal: Goal::AtLeast(15_000.0),
        tolerance: 3000.0,
        part: Part::Waves,
        source: "§15: wavy, t = 0.40 s, FR strongly compressed (prototype 21 to 31 kN)",
    },
    Target {
        figure: "hopa 4-way set1 w1",
        goal: Goal::Near(0.82),
        tolerance: 0.02,
        part: Part::Jump,
        source: "§13: hopa 4-way set1 pitch -18 %",
    },
    Target {
        figure: "hopa 4-way set1 w2",
        goal: Goal::AtMost(1.0),
        tolerance: 0.02,
        part: Part::Jump,
        source: "set1 is the best w1 with w2 <= 1",
    },
    Target {
        figure: "hopa 4-way set2 w1",
        goal: Goal::AtMost(1.0),
        tolerance: 0.02,
        part: Part::Jump,
        source: "set2 is the best w2 with w1 <= 1",
    },
    Target {
        figure: "hopa 4-way set2 w2",
        goal: Goal::Near(0.92),
        tolerance: 0.02,
        part: Part::Jump,
        source: "§13: hopa 4-way set2 seat a_z -8 %",
    },
    Target {
        figure: "wavy 4-way set1 w1",
        goal: Goal::Near(0.915),
        tolerance: 0.02,
        part: Part::Waves,
        source: "§13: wavy 4-way set1 w1 = 0.91 (target 0.915 ± 0.02)",
    },
    Target {
        figure: "wavy 4-way set1 w2",
        goal: Goal::AtMost(1.0),
        tolerance: 0.02,
        part: Part::Waves,
        source: "set1 is the best w1 with w2 <= 1 (paper 0.99)",
    },
    Target {
        figure: "wavy 4-way set2 w1",
        goal: Goal::AtMost(1.0),
        tolerance: 0.02,
        part: Part::Waves,
        source: "set2 is the best w2 with w1 <= 1 (paper 0.98)",
    },
    Target {
        figure: "wavy 4-way set2 w2",
        goal: Goal::Near(0.95),
        tolerance: 0.02,
        part: Part::Waves,
        source: "§13: wavy 4-way set2 w2 = 0.95",
    },
    Target {
        figure: "hopa 1-way gain beyond half the 4-way's",
        goal: Goal::AtMost(0.0),
        tolerance: 0.02,
        part: Part::Jump,
        source:
            "§13: 1-way valves give only poor improvement (target: at most half the 4-way gain)",
    },
    Target {
        figure: "wavy 1-way gain beyond half the 4-way's",
        goal: Goal::AtMost(0.0),
        tolerance: 0.02,
        part: Part::Waves,
        source: "§13: 1-way valves give only poor improvement, on both roads",
    },
];

/// The figures of one candidate, in [`FIGURES`] order.
#[derive(Clone, Debug, PartialEq)]
pub struct Figures {
    pub values: Vec<f64>,
}

impl Figures {
    /// The value of the figure named `name`.
    pub fn get(&self, name: &str) -> f64 {
        FIGURES
            .iter()
            .position(|f| *f == name)
            .and_then(|k| self.values.get(k).copied())
            .unwrap_or(f64::NAN)
    }

    /// The two misses, jump and waves: Σ (miss / tolerance)² over each part's targets.
    ///
    /// ```
    /// use orca_optimiser::orca::calibrate::{Figures, FIGURES, TARGETS, Goal};
    /// // A candidate exactly on every target misses nothing.
    /// let values = FIGURES.iter().map(|f| {
    ///     TARGETS.iter().find(|t| t.figure == *f).map_or(0.0, |t| match t.goal {
    ///         Goal::Near(v) | Goal::AtMost(v) | Goal::AtLeast(v) => v,
    ///     })
    /// }).collect();
    /// assert_eq!(Figures { values }.misses(), [0.0, 0.0]);
    /// ```
    pub fn misses(&self) -> [f64; 2] {
        let mut m = [0.0; 2];
        for t in TARGETS {
            let k = if t.part == Part::Jump { 0 } else { 1 };
            m[k] += t.miss(self.get(t.figure)).powi(2);
        }
        m
    }
}

/// The inner optimisations' settings: the paper's are 6,000 evaluations, population 100.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inner {
    /// Evaluations of a 4-way study (a 1-way study, two variables, gets a quarter).
    pub evaluations: u64,
    pub population: usize,
    pub seed: u64,
}

/// The FMU parameter values of a candidate: each touched parameter's start value times
/// the product of its knobs' multipliers (raised to their exponents).
///
/// ```
/// use orca_optimiser::orca::calibrate::{parameter_values, KNOBS};
/// let start = |name: &str| if name == "damper.k_h" { Some(2.0e6) } else { Some(1.0) };
/// let mut m = vec![1.0; KNOBS.len()];
/// m[KNOBS.iter().position(|k| k.name == "hysteresis_stiffness").unwrap()] = 0.5;
/// let v = parameter_values(&m, start).unwrap();
/// assert_eq!(v["damper.k_h"], 1.0e6);
/// ```
pub fn parameter_values(
    multipliers: &[f64],
    start: impl Fn(&str) -> Option<f64>,
) -> Result<BTreeMap<String, f64>> {
    if multipliers.len() != KNOBS.len() {
        return Err(anyhow!(
            "{} multipliers for {} knobs",
            multipliers.len(),
            KNOBS.len()
        ));
    }
    let mut out: BTreeMap<String, f64> = BTreeMap::new();
    for (knob, &m) in KNOBS.iter().zip(multipliers) {
        for &(name, e) in knob.parameters {
            let base = match out.get(name) {
                Some(v) => *v,
                None => start(name)
                    .ok_or_else(|| anyhow!("the FMU has no start value for \"{name}\""))?,
            };
            out.insert(name.to_string(), base * m.powf(e));
        }
    }
    Ok(out)
}

/// Per-damper backbone forces at 1 m/s of a candidate (front and rear compression, front
/// and rear rebound), scaled from set0's dyno figures by the change of the knee-linear
/// backbone `c_ls v_k + c_hs (1 - v_k)`.
pub fn forces_at_1ms(
    values: &BTreeMap<String, f64>,
    start: impl Fn(&str) -> Option<f64>,
) -> [f64; 4] {
    let get = |n: &str| {
        values
            .get(n)
            .copied()
            .or_else(|| start(n))
            .unwrap_or(f64::NAN)
    };
    let set0 = |n: &str| start(n).unwrap_or(f64::NAN);
    let mut out = [0.0; 4];
    for (k, (axle, kind, knee)) in [
        ("front", "comp", "damper.v_knee_comp"),
        ("rear", "comp", "damper.v_knee_comp"),
        ("front", "reb", "damper.v_knee_reb"),
        ("rear", "reb", "damper.v_knee_reb"),
    ]
    .into_iter()
    .enumerate()
    {
        let ls = format!("damper.{axle}.c_ls_{kind}");
        let hs = format!("damper.{axle}.c_hs_{kind}");
        let vk = set0(knee);
        let lin = |c: &dyn Fn(&str) -> f64| c(&ls) * vk + c(&hs) * (1.0 - vk);
        out[k] = SET0_FORCE_1MS[k] * lin(&get) / lin(&set0);
    }
    out
}

/// The best w1 with w2 <= 1 (set1) and the best w2 with w1 <= 1 (set2) of one of the
/// paper's problems run on the given parameter values; set0 is in the archive, so both
/// exist.
fn study(
    fmu: &Arc<Fmu>,
    fixed: &BTreeMap<String, SetValue>,
    scenario: &str,
    valves: u8,
    inner: &Inner,
) -> Result<[Individual; 2]> {
    let mut spec = paper::paper_problem(scenario, valves)
        .ok_or_else(|| anyhow!("no paper problem {scenario} {valves}-way"))?;
    spec.fixed = fixed.clone();
    let mut p = FmuProblem::new(fmu.clone(), spec)?;
    p.normalise_by_baseline()
        .with_context(|| format!("{scenario} set0 of the candidate"))?;
    let (evaluations, population) = if valves == 4 {
        (inner.evaluations, inner.population)
    } else {
        (
            (inner.evaluations / 4).max(40),
            (inner.population / 2).max(8),
        )
    };
    let settings = RunSettings {
        algorithm: "nsga2".into(),
        evaluations,
        population,
        seed: inner.seed,
        reference: RunSettings::reference_for(2),
        operators: default_operators("nsga2"),
        partitions: None,
    };
    let state = Driver::new(&p, settings, None, 1)?.run(&mut |_| {})?.state;
    let sets = report::pick_sets(&state.archive.sorted());
    match (
        sets.first().cloned().flatten(),
        sets.get(1).cloned().flatten(),
    ) {
        (Some(a), Some(b)) => Ok([a, b]),
        _ => Err(anyhow!(
            "{scenario} {valves}-way: no design with the other objective <= 1 (set0 failed?)"
        )),
    }
}

/// The set0 time-response figures (the first eight [`FIGURES`]) of the FMU with the
/// parameter values `fixed` set: hopa (pitch peak and its time, the two seat a_z peaks,
/// RR stroke and stroke velocity minima) and wavy (RR and FR loads near 0.40 s).
///
/// ```
/// use orca_optimiser::orca::calibrate::set0_figures;
/// let temp = orca_optimiser::orca::embedded::temporary_fmu().unwrap();
/// let fmu = std::sync::Arc::new(orca_optimiser::fmu::open(temp.path()).unwrap());
/// let f = set0_figures(&fmu, &Default::default()).unwrap();
/// assert!(f[0] > 5.0 && f[0] < 20.0, "peak pitch {} deg", f[0]);
/// ```
pub fn set0_figures(fmu: &Arc<Fmu>, fixed: &BTreeMap<String, SetValue>) -> Result<[f64; 8]> {
    let trace = |scenario: &str, names: &[&str]| -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
        let mut spec = paper::paper_problem(scenario, 4).ok_or_else(|| anyhow!("no {scenario}"))?;
        spec.fixed = fixed.clone();
        let p = FmuProblem::new(fmu.clone(), spec)?;
        let (t, series) = p.trace(&p.baseline_design(), 0, names, 1e-3)?;
        let cols = names
            .iter()
            .map(|n| {
                series
                    .iter()
                    .find(|(m, _)| m == n)
                    .map(|(_, s)| s.clone())
                    .ok_or_else(|| anyhow!("the FMU has no output {n}"))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok((t, cols))
    };
    let (t, h) = trace(
        "hopa",
        &[
            "body.pitch",
            "seat.az",
            "suspension.rear.stroke",
            "suspension.rear.velocity",
        ],
    )?;
    let argmax = |s: &[f64], lo: f64, hi: f64| {
        t.iter()
            .zip(s)
            .filter(|(t, _)| (lo..hi).contains(*t))
            .map(|(t, v)| (*t, v.abs()))
            .fold(
                (f64::NAN, f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { b } else { a },
            )
    };
    let (t_pitch, pitch) = argmax(&h[0], 0.0, 2.0);
    // The first a_z peak is the rear axle on the crest (about 0.22 s), the second the rear
    // landing (about 0.78 s; §15).
    let (_, az1) = argmax(&h[1], 0.0, 0.5);
    let (_, az2) = argmax(&h[1], 0.5, 1.6);
    let min = |s: &[f64]| s.iter().copied().fold(f64::INFINITY, f64::min);
    let (tw, w) = trace("wavy", &["tyre.rear.Fz", "tyre.front.Fz"])?;
    let rr = tw
        .iter()
        .zip(&w[0])
        .filter(|(t, _)| (0.38..=0.42).contains(*t))
        .map(|(_, v)| *v)
        .fold(f64::INFINITY, f64::min);
    let fr = tw
        .iter()
        .zip(&w[1])
        .find(|(t, _)| (**t - 0.40).abs() < 5e-4)
        .map_or(f64::NAN, |(_, v)| *v);
    Ok([
        pitch.to_degrees(),
        t_pitch,
        az1 / 9.81,
        az2 / 9.81,
        min(&h[2]),
        min(&h[3]),
        rr,
        fr,
    ])
}

/// All [`FIGURES`] of a candidate's parameter values.
pub fn figures(fmu: &Arc<Fmu>, values: &BTreeMap<String, f64>, inner: &Inner) -> Result<Figures> {
    let fixed: BTreeMap<String, SetValue> = values
        .iter()
        .map(|(k, v)| (k.clone(), SetValue::Real(*v)))
        .collect();
    let mut out = set0_figures(fmu, &fixed)?.to_vec();
    let mut four = Vec::new();
    for sc in ["hopa", "wavy"] {
        let [s1, s2] = study(fmu, &fixed, sc, 4, inner)?;
        out.extend([s1.f[0], s1.f[1], s2.f[0], s2.f[1]]);
        four.push((s1.f[0], s2.f[1]));
    }
    let mut one = Vec::new();
    for sc in ["hopa", "wavy"] {
        let [s1, s2] = study(fmu, &fixed, sc, 1, inner)?;
        out.extend([s1.f[0], s2.f[1]]);
        one.push((s1.f[0], s2.f[1]));
    }
    // "Poor improvement": each 1-way gain at most half the 4-way gain; the figure is the
    // larger excess of the two objectives.
    for ((a1, a2), (b1, b2)) in one.iter().zip(&four) {
        let excess = |one: f64, four: f64| (1.0 - one) - 0.5 * (1.0 - four).max(0.0);
        out.push(excess(*a1, *b1).max(excess(*a2, *b2)));
    }
    Ok(Figures { values: out })
}

/// The outer problem: [`KNOBS`] multipliers in, the jump and wave misses out, with the
/// per-damper 1 m/s forces held in their plausible ranges as constraints.
pub struct CalibrationProblem {
    pub fmu: Arc<Fmu>,
    pub inner: Inner,
    /// Candidates the search starts from besides the first calibration (for example a
    /// previous search's front).
    pub starts: Vec<Vec<f64>>,
}

impl CalibrationProblem {
    fn start(&self) -> impl Fn(&str) -> Option<f64> {
        first_calibration
    }

    /// The FMU parameter values of multipliers `x`.
    pub fn values(&self, x: &[f64]) -> Result<BTreeMap<String, f64>> {
        parameter_values(x, self.start())
    }

    /// The constraint values (<= 0 when met): per-damper 1 m/s forces within their ranges.
    pub fn constraints(&self, values: &BTreeMap<String, f64>) -> Vec<f64> {
        let f = forces_at_1ms(values, self.start());
        let mut g = Vec::new();
        for (k, v) in f.iter().enumerate() {
            let (lo, hi) = FORCE_RANGE[k / 2];
            g.push((lo - v) / lo);
            g.push((v - hi) / hi);
        }
        g
    }
}

impl Problem for CalibrationProblem {
    type Worker = ();

    fn variable_names(&self) -> Vec<String> {
        KNOBS.iter().map(|k| k.name.to_string()).collect()
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        KNOBS.iter().map(|k| (k.lower, k.upper)).collect()
    }
    fn objective_names(&self) -> Vec<String> {
        vec!["jump_miss".into(), "wave_miss".into()]
    }
    fn raw_names(&self) -> Vec<String> {
        FIGURES.iter().map(|s| s.to_string()).collect()
    }
    fn make_worker(&self) -> Result<()> {
        Ok(())
    }
    fn evaluate(&self, _: &mut (), x: &[f64]) -> Evaluation {
        let run = || -> Result<(Figures, Vec<f64>)> {
            let values = self.values(x)?;
            Ok((
                figures(&self.fmu, &values, &self.inner)?,
                self.constraints(&values),
            ))
        };
        match run() {
            Ok((fig, constraints)) => Evaluation {
                objectives: fig.misses().to_vec(),
                constraints,
                raw: fig.values,
                failure: None,
            },
            Err(e) => Evaluation::failed(2, FIGURES.len(), format!("{e:#}")),
        }
    }
    fn fingerprint_details(&self) -> Vec<(String, String)> {
        vec![(
            "inner".into(),
            format!(
                "nsga2 {} evaluations, population {}, seed {}",
                self.inner.evaluations, self.inner.population, self.inner.seed
            ),
        )]
    }
    fn seed_designs(&self) -> Vec<Vec<f64>> {
        std::iter::once(vec![1.0; KNOBS.len()])
            .chain(self.starts.iter().cloned())
            .collect()
    }
}
