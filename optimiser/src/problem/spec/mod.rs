//! Problem specifications: the paper's two scenarios with the 1- to 4-way valve systems
//! (Table 1 of the paper), and TOML problem files that name any FMU parameters as design
//! variables, any outputs as objectives or constraints, and several scenarios per design.

use crate::robust::{draw, Distribution, OverSamples, Plan};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

mod robust;
pub use robust::*;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignVar {
    /// FMU parameter name.
    pub name: String,
    pub lower: f64,
    pub upper: f64,
    /// Value of the reference design ("set0"), used to normalise and to seed the search.
    #[serde(default)]
    pub baseline: Option<f64>,
    /// Whole numbers only (clicks): `lower`, `lower + 1`, ... `upper`. An Integer FMU
    /// variable takes them through the Integer setter.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub integer: bool,
    /// Discrete values only: `lower + k step` (k whole) up to `upper`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
}

impl DesignVar {
    /// The spacing of its values: `step`, or 1 for an integer; None for a continuous one.
    pub fn spacing(&self) -> Option<f64> {
        self.step.or(self.integer.then_some(1.0))
    }
}

/// `x` moved to the nearest value `lower + k step` within `[lower, upper]` (k whole); as it
/// is without a step.
///
/// ```
/// use orca_optimiser::problem::spec::snap;
/// assert_eq!(snap(0.73, 0.5, 1.5, Some(0.1)), 0.7);
/// assert_eq!(snap(7.6, 0.0, 30.0, Some(1.0)), 8.0);
/// assert_eq!(snap(1.5, 0.5, 1.5, Some(0.3)), 1.4);
/// assert_eq!(snap(0.731, 0.5, 1.5, None), 0.731);
/// ```
pub fn snap(x: f64, lower: f64, upper: f64, step: Option<f64>) -> f64 {
    let Some(h) = step else { return x };
    let top = ((upper - lower) / h + 1e-9).floor();
    let k = ((x - lower) / h).round().clamp(0.0, top);
    // Rounded to the step's own decimals, so that 0.5 + 2 * 0.1 is written 0.7.
    let v = lower + k * h;
    let digits = (-(h.abs().log10().floor()) + 12.0).clamp(0.0, 15.0) as i32;
    let scale = 10f64.powi(digits);
    let r = (v * scale).round() / scale;
    if (r - v).abs() <= 1e-9 * h {
        r
    } else {
        v
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reduction {
    /// The value at the stop time.
    Final,
    Max,
    Min,
    MaxAbs,
    Mean,
    Std,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Aggregate {
    /// The largest value over the scenarios (objectives are minimised).
    #[default]
    Worst,
    Mean,
}

fn default_true() -> bool {
    true
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    pub name: String,
    /// FMU output name.
    pub output: String,
    #[serde(default = "final_reduction")]
    pub reduce: Reduction,
    #[serde(default)]
    pub aggregate: Aggregate,
    /// Divide by the baseline design's value (as the paper does).
    #[serde(default = "default_true")]
    pub normalise: bool,
    /// The scenarios (by name) this objective is taken from; all when absent.
    pub scenarios: Option<Vec<String>>,
    /// In a robust problem, how the values over the samples are summed up (default: mean).
    pub over_samples: Option<OverKind>,
    /// The quantile of `over_samples = "quantile"`, in (0, 1).
    pub q: Option<f64>,
    /// The factor of `over_samples = "mean_plus_std"`.
    pub k: Option<f64>,
}

/// How a robust objective or constraint sums up a design's values over the samples, as
/// written in a problem file (`q` and `k` are fields of their own there).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OverKind {
    Mean,
    Worst,
    Quantile,
    MeanPlusStd,
}

/// The summary over samples that `over_samples`, `q` and `k` describe; `default` when
/// `over_samples` is absent. Errors name what is missing or wrong.
///
/// ```
/// use orca_optimiser::problem::spec::{over_samples, OverKind};
/// use orca_optimiser::robust::OverSamples;
/// assert_eq!(over_samples(Some(OverKind::Quantile), Some(0.9), None, OverSamples::Mean), Ok(OverSamples::Quantile { q: 0.9 }));
/// assert_eq!(over_samples(None, None, None, OverSamples::Worst), Ok(OverSamples::Worst));
/// assert!(over_samples(Some(OverKind::Quantile), None, None, OverSamples::Mean).unwrap_err().contains("needs q"));
/// ```
pub fn over_samples(
    kind: Option<OverKind>,
    q: Option<f64>,
    k: Option<f64>,
    default: OverSamples,
) -> Result<OverSamples, String> {
    let o = match kind {
        None => default,
        Some(OverKind::Mean) => OverSamples::Mean,
        Some(OverKind::Worst) => OverSamples::Worst,
        Some(OverKind::Quantile) => OverSamples::Quantile {
            q: q.ok_or("over_samples = \"quantile\" needs q (e.g. q = 0.9)")?,
        },
        Some(OverKind::MeanPlusStd) => OverSamples::MeanPlusStd {
            k: k.ok_or("over_samples = \"mean_plus_std\" needs k (e.g. k = 2.0)")?,
        },
    };
    if q.is_some() && !matches!(o, OverSamples::Quantile { .. }) {
        return Err("q is given, but over_samples is not \"quantile\"".into());
    }
    if k.is_some() && !matches!(o, OverSamples::MeanPlusStd { .. }) {
        return Err("k is given, but over_samples is not \"mean_plus_std\"".into());
    }
    o.check()?;
    Ok(o)
}

impl ObjectiveSpec {
    /// How this objective sums up the samples of a robust problem (mean by default).
    pub fn over(&self) -> Result<OverSamples, String> {
        over_samples(self.over_samples, self.q, self.k, OverSamples::Mean)
            .map_err(|e| format!("objective {}: {e}", self.name))
    }
}

impl ConstraintSpec {
    /// How this constraint sums up the samples of a robust problem (worst by default: the
    /// constraint holds at every sample).
    pub fn over(&self) -> Result<OverSamples, String> {
        over_samples(self.over_samples, self.q, self.k, OverSamples::Worst)
            .map_err(|e| format!("constraint on {}: {e}", self.output))
    }
}

/// Whether `name` matches `pattern`, where `*` stands for any run of characters.
///
/// ```
/// use orca_optimiser::problem::spec::matches_pattern;
/// assert!(matches_pattern("damper.*", "damper.front.d1"));
/// assert!(matches_pattern("damper.*.d2", "damper.rear.d2"));
/// assert!(!matches_pattern("damper.*.d2", "damper.rear.d3"));
/// assert!(matches_pattern("vehicle.v0", "vehicle.v0"));
/// ```
pub fn matches_pattern(pattern: &str, name: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == name;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !name.starts_with(first) || name.len() < first.len() + last.len() || !name.ends_with(last) {
        return false;
    }
    let mut rest = &name[first.len()..name.len() - last.len()];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(i) => rest = &rest[i + p.len()..],
            None => return false,
        }
    }
    true
}

fn final_reduction() -> Reduction {
    Reduction::Final
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintSpec {
    pub output: String,
    #[serde(default = "final_reduction")]
    pub reduce: Reduction,
    #[serde(default)]
    pub aggregate: Aggregate,
    #[serde(default)]
    #[serialize_always]
    pub lower: Option<f64>,
    #[serde(default)]
    #[serialize_always]
    pub upper: Option<f64>,
    /// The scenarios (by name) this constraint applies in; all when absent.
    pub scenarios: Option<Vec<String>>,
    /// In a robust problem, how the constraint values g over the samples are summed up
    /// (default: worst, the constraint holds at every sample).
    pub over_samples: Option<OverKind>,
    pub q: Option<f64>,
    pub k: Option<f64>,
}

/// A value given to an FMU variable before initialisation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum SetValue {
    Bool(bool),
    Int(i64),
    Real(f64),
    /// A String variable's value (a file name, such as a measured damper table).
    Text(String),
}

impl SetValue {
    /// The value of a numeric setting; NaN for text.
    pub fn as_f64(&self) -> f64 {
        match self {
            SetValue::Bool(b) => f64::from(u8::from(*b)),
            SetValue::Int(i) => *i as f64,
            SetValue::Real(r) => *r,
            SetValue::Text(_) => f64::NAN,
        }
    }

    pub fn as_text(&self) -> Option<&str> {
        match self {
            SetValue::Text(t) => Some(t),
            _ => None,
        }
    }
}

/// The folder relative names are resolved against: `folder` itself, or the current folder
/// when it is empty (the parent of a bare file name such as `mycar.toml`).
fn base_folder(folder: &Path) -> PathBuf {
    let folder = if folder.as_os_str().is_empty() {
        Path::new(".")
    } else {
        folder
    };
    std::fs::canonicalize(folder).unwrap_or_else(|_| folder.to_path_buf())
}

/// A file name given to a String variable, resolved: an absolute name as it is, a relative
/// one against `folder` (the current folder for the command line, the problem file's own
/// folder for a problem file) where the file is there. With `must_exist` (the String
/// parameters that name data files, such as the car's tables) a name that is no readable
/// file is refused, naming it as written; otherwise it is left as written (an FMU may resolve
/// it against its resources folder).
///
/// ```
/// use orca_optimiser::problem::spec::resolve_file;
/// let dir = std::env::temp_dir().join(format!("orca-doc-resolve-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// std::fs::write(dir.join("front.csv"), "v,F\n").unwrap();
/// let got = resolve_file("front.csv", &dir, true).unwrap();
/// assert!(std::path::Path::new(&got).is_absolute() && got.ends_with("front.csv"));
/// let e = resolve_file("rear.csv", &dir, true).unwrap_err();
/// assert!(e.starts_with("\"rear.csv\": no such file"), "{e}");
/// assert_eq!(resolve_file("rear.csv", &dir, false).unwrap(), "rear.csv");
/// assert_eq!(resolve_file("", &dir, true).unwrap(), "");
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn resolve_file(name: &str, folder: &Path, must_exist: bool) -> Result<String, String> {
    if name.is_empty() {
        return Ok(String::new());
    }
    let p = Path::new(name);
    let full = if p.is_relative() {
        base_folder(folder).join(p)
    } else {
        p.to_path_buf()
    };
    match std::fs::metadata(&full) {
        Ok(m) if m.is_file() => {
            if let Err(e) = std::fs::File::open(&full) {
                return Err(format!("\"{name}\": cannot be read: {e}"));
            }
            Ok(full.display().to_string())
        }
        Ok(m) if must_exist && m.is_dir() => Err(format!("\"{name}\": is a folder, not a file")),
        Ok(_) if must_exist => Err(format!(
            "\"{name}\": is not a regular file (a device, FIFO or socket), so it is not read"
        )),
        Err(_) if must_exist => Err(format!(
            "\"{name}\": no such file{}",
            if p.is_relative() {
                format!(
                    " (relative names are read from {})",
                    base_folder(folder).display()
                )
            } else {
                String::new()
            }
        )),
        _ => Ok(name.to_string()),
    }
}

/// Resolves the file names of a problem file's String settings against `folder`, the problem
/// file's own folder (see [`resolve_file`]); `must_exist(name)` tells which variables name
/// data files that must be there. Errors name the setting and the file as written.
pub fn resolve_files(
    spec: &mut ProblemSpec,
    folder: &Path,
    must_exist: &dyn Fn(&str) -> bool,
) -> Result<(), String> {
    let fix = |what: &str, name: &str, v: &mut SetValue| -> Result<(), String> {
        if let SetValue::Text(t) = v {
            let must = must_exist(name);
            *t = resolve_file(t, folder, must).map_err(|e| format!("{what} {name} = {e}"))?;
            if must && !t.is_empty() {
                orca_car_data::check_file(name, t).map_err(|e| format!("{what} {name}: {e}"))?;
            }
        }
        Ok(())
    };
    for (name, v) in spec.fixed.iter_mut() {
        fix("fixed value", name, v)?;
    }
    for s in &mut spec.scenario {
        let what = format!("scenario \"{}\":", s.name);
        for (name, v) in s.set.iter_mut() {
            fix(&what, name, v)?;
        }
    }
    Ok(())
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    pub name: String,
    #[serde(default)]
    pub start: f64,
    pub stop: f64,
    /// Communication step; the whole run when absent.
    #[serde(default)]
    pub step: Option<f64>,
    #[serde(default)]
    pub set: BTreeMap<String, SetValue>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProblemSpec {
    #[serde(default)]
    pub title: Option<String>,
    pub design: Vec<DesignVar>,
    pub scenario: Vec<ScenarioSpec>,
    pub objective: Vec<ObjectiveSpec>,
    #[serde(default)]
    pub constraint: Vec<ConstraintSpec>,
    /// Values set in every scenario.
    #[serde(default)]
    pub fixed: BTreeMap<String, SetValue>,
    /// Settings that vary over the samples of a robust problem.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub uncertain: Vec<UncertainSpec>,
    /// The samples of a robust problem (with `uncertain`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust: Option<RobustSpec>,
}

/// A step (of a design variable or of a scenario's output grid), which must be positive
/// and finite; `what` names its owner in the message.
fn positive_step(h: f64, what: impl Fn() -> String) -> Result<(), String> {
    if h > 0.0 && h.is_finite() {
        Ok(())
    } else {
        Err(format!("{}: step must be positive, got {h}", what()))
    }
}

/// Structural checks that need no FMU: bounds, counts, names.
pub fn validate(spec: &ProblemSpec) -> Result<(), String> {
    if spec.design.is_empty() {
        return Err("the problem has no design variables".into());
    }
    for d in &spec.design {
        if !(d.lower.is_finite() && d.upper.is_finite()) {
            return Err(format!("design variable {}: bounds must be finite", d.name));
        }
        if d.lower >= d.upper {
            return Err(format!("design variable {}: lower bound {} is not below upper bound {} (inverted or empty bounds)", d.name, d.lower, d.upper));
        }
        if d.integer && (d.lower.fract() != 0.0 || d.upper.fract() != 0.0) {
            return Err(format!(
                "design variable {}: integer = true needs whole-number bounds, not [{}, {}]",
                d.name, d.lower, d.upper
            ));
        }
        if let Some(h) = d.step {
            positive_step(h, || format!("design variable {}", d.name))?;
            if d.integer && h.fract() != 0.0 {
                return Err(format!("design variable {}: an integer variable's step must be a whole number, got {h}", d.name));
            }
            if h > d.upper - d.lower {
                return Err(format!(
                    "design variable {}: step {h} is larger than the range [{}, {}]",
                    d.name, d.lower, d.upper
                ));
            }
        }
        if let (Some(b), Some(_)) = (d.baseline, d.spacing()) {
            if (snap(b, d.lower, d.upper, d.spacing()) - b).abs() > 1e-9 * (1.0 + b.abs()) {
                return Err(format!("design variable {}: baseline {b} is not one of its discrete values (lower {} + k step {})", d.name, d.lower, d.spacing().unwrap_or(1.0)));
            }
        }
        if let Some(b) = d.baseline {
            if b < d.lower || b > d.upper {
                return Err(format!(
                    "design variable {}: baseline {b} lies outside [{}, {}]",
                    d.name, d.lower, d.upper
                ));
            }
        }
    }
    if spec.objective.len() < 2 {
        return Err(format!(
            "a multi-objective problem needs at least two objectives, {} given",
            spec.objective.len()
        ));
    }
    for (k, o) in spec.objective.iter().enumerate() {
        let same = |p: &&ObjectiveSpec| {
            p.output == o.output
                && p.reduce == o.reduce
                && p.aggregate == o.aggregate
                && p.scenarios == o.scenarios
        };
        if let Some(prev) = spec.objective[..k].iter().find(same) {
            return Err(format!(
                "objectives \"{}\" and \"{}\" are the same criterion (output {}, reduced and aggregated alike)",
                prev.name, o.name, o.output
            ));
        }
        if let Some(prev) = spec.objective[..k].iter().find(|p| p.name == o.name) {
            return Err(format!(
                "two objectives are named \"{}\" (outputs {} and {})",
                o.name, prev.output, o.output
            ));
        }
    }
    if spec.scenario.is_empty() {
        return Err("the problem has no scenario".into());
    }
    let lists = spec
        .objective
        .iter()
        .map(|o| (format!("objective {}", o.name), &o.scenarios))
        .chain(
            spec.constraint
                .iter()
                .map(|c| (format!("constraint on {}", c.output), &c.scenarios)),
        );
    for (what, list) in lists {
        if let Some(list) = list {
            if list.is_empty() {
                return Err(format!("{what}: scenarios = [] names no scenario"));
            }
            for name in list {
                if !spec.scenario.iter().any(|s| &s.name == name) {
                    let known: Vec<&str> = spec.scenario.iter().map(|s| s.name.as_str()).collect();
                    return Err(format!(
                        "{what}: unknown scenario \"{name}\" (the problem has: {})",
                        known.join(", ")
                    ));
                }
            }
        }
    }
    for s in &spec.scenario {
        if !(s.stop > s.start) || !s.stop.is_finite() || !s.start.is_finite() {
            return Err(format!(
                "scenario {}: stop ({}) must be after start ({})",
                s.name, s.stop, s.start
            ));
        }
        if let Some(h) = s.step {
            positive_step(h, || format!("scenario {}", s.name))?;
            let n = super::fmu_problem::point_count(s.start, s.stop, h);
            if n > super::fmu_problem::MAX_COMMUNICATION_POINTS {
                return Err(format!(
                    "scenario {}: {} s in steps of {h} s are {n} communication points, more than the limit of {}: give a larger step",
                    s.name,
                    s.stop - s.start,
                    super::fmu_problem::MAX_COMMUNICATION_POINTS
                ));
            }
        }
    }
    for c in &spec.constraint {
        if c.lower.is_none() && c.upper.is_none() {
            return Err(format!(
                "constraint on {}: give lower and/or upper",
                c.output
            ));
        }
    }
    validate_robust(spec)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_problem_files_parse_and_validate() {
        let text = r#"
            title = "two bumps"
            [[design]]
            name = "damper.rear.d2"
            lower = 0.5
            upper = 1.5
            baseline = 1.0
            [[scenario]]
            name = "small"
            stop = 1.0
            set = { "road.height" = 0.1, "road.profile" = 1, "damper.hysteresis" = true }
            [[objective]]
            name = "w1"
            output = "seat.az"
            reduce = "max_abs"
            [[objective]]
            name = "w2"
            output = "objective.peak_pitch"
            aggregate = "mean"
            [[constraint]]
            output = "suspension.rear.stroke"
            reduce = "min"
            lower = -0.16
        "#;
        let spec: ProblemSpec = toml::from_str(text).unwrap();
        validate(&spec).unwrap();
        assert_eq!(spec.objective[0].reduce, Reduction::MaxAbs);
        assert_eq!(spec.scenario[0].set["road.profile"], SetValue::Int(1));
        let mut bad = spec.clone();
        bad.design[0].lower = 2.0;
        assert!(validate(&bad).unwrap_err().contains("inverted"));
    }
}
