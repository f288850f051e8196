//! The robust part of a problem file: uncertain parameters and their distributions, the
//! sampling plan, how objectives are summarised over samples, the dimensions a sample set
//! spans and its checks.

use super::*;

/// How robust objectives are normalised by set0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SampleNormalise {
    /// Each sample's value by set0's at the same sample, then summed up over the samples
    /// ("no worse than set0 under the same conditions").
    #[default]
    PerSample,
    /// The summary over samples by set0's summary over the same samples.
    Overall,
}

pub(super) fn latin_hypercube() -> Plan {
    Plan::LatinHypercube
}

/// The `[robust]` table of a problem file: how many samples, how they are placed, how
/// objectives are normalised; and, once drawn, the sample set itself.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobustSpec {
    pub samples: usize,
    #[serde(default = "latin_hypercube")]
    pub plan: Plan,
    #[serde(default)]
    pub normalise: SampleNormalise,
    /// The seed the sample set is drawn from; the run's `--seed` when absent.
    pub seed: Option<u64>,
    /// The sample set: one row per sample, one value per uncertain setting (in the order of
    /// [`uncertain_dimensions`]). Drawn when a run starts and kept in its records; given in a
    /// problem file, it is used as it is.
    pub sample_set: Option<Vec<Vec<f64>>>,
}

/// The distributions an uncertain setting can take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DistKind {
    Uniform,
    Normal,
    Grid,
    Choice,
}

/// One `[[uncertain]]` entry: an FMU parameter or input (or, with `relative = true`, a
/// pattern of design variables such as `damper.*`) and how it varies.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertainSpec {
    pub name: String,
    pub distribution: DistKind,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub mean: Option<f64>,
    pub sd: Option<f64>,
    pub points: Option<usize>,
    pub values: Option<Vec<f64>>,
    /// The drawn value is a fraction: the setting becomes its value times (1 + drawn).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub relative: bool,
    /// The scenarios (by name) it applies in; all when absent.
    pub scenarios: Option<Vec<String>>,
}

impl UncertainSpec {
    /// Its distribution, checked; errors name the entry and what is missing or wrong.
    ///
    /// ```
    /// use orca_optimiser::problem::spec::UncertainSpec;
    /// let u: UncertainSpec = toml::from_str("name = \"vehicle.v0\"\ndistribution = \"uniform\"\nlower = 30.0\nupper = 20.0\n").unwrap();
    /// assert!(u.distribution().unwrap_err().starts_with("uncertain vehicle.v0: lower = 30 is above upper = 20"));
    /// ```
    pub fn distribution(&self) -> Result<Distribution, String> {
        let need = |v: Option<f64>, what: &str| {
            v.ok_or_else(|| {
                format!("a {:?} distribution needs {what}", self.distribution).to_lowercase()
            })
        };
        let d = (|| -> Result<Distribution, String> {
            let unused = |names: &[(&str, bool)]| -> Result<(), String> {
                match names.iter().find(|(_, given)| *given) {
                    Some((n, _)) => Err(format!(
                        "{n} does not belong to a {} distribution",
                        format!("{:?}", self.distribution).to_lowercase()
                    )),
                    None => Ok(()),
                }
            };
            Ok(match self.distribution {
                DistKind::Uniform => {
                    unused(&[
                        ("mean", self.mean.is_some()),
                        ("sd", self.sd.is_some()),
                        ("points", self.points.is_some()),
                        ("values", self.values.is_some()),
                    ])?;
                    Distribution::Uniform {
                        lower: need(self.lower, "lower")?,
                        upper: need(self.upper, "upper")?,
                    }
                }
                DistKind::Normal => {
                    unused(&[
                        ("points", self.points.is_some()),
                        ("values", self.values.is_some()),
                    ])?;
                    Distribution::Normal {
                        mean: need(self.mean, "mean")?,
                        sd: need(self.sd, "sd")?,
                        lower: self.lower,
                        upper: self.upper,
                    }
                }
                DistKind::Grid => {
                    unused(&[
                        ("mean", self.mean.is_some()),
                        ("sd", self.sd.is_some()),
                        ("values", self.values.is_some()),
                    ])?;
                    Distribution::Grid {
                        lower: need(self.lower, "lower")?,
                        upper: need(self.upper, "upper")?,
                        points: self.points.ok_or("a grid distribution needs points")?,
                    }
                }
                DistKind::Choice => {
                    unused(&[
                        ("lower", self.lower.is_some()),
                        ("upper", self.upper.is_some()),
                        ("mean", self.mean.is_some()),
                        ("sd", self.sd.is_some()),
                        ("points", self.points.is_some()),
                    ])?;
                    Distribution::Choice {
                        values: self
                            .values
                            .clone()
                            .ok_or("a choice distribution needs values (a list)")?,
                    }
                }
            })
        })()
        .map_err(|e| format!("uncertain {}: {e}", self.name))?;
        d.check()
            .map_err(|e| format!("uncertain {}: {e}", self.name))?;
        Ok(d)
    }
}

/// What one dimension of the sample set varies.
#[derive(Clone, Debug, PartialEq)]
pub struct Dimension {
    /// The `[[uncertain]]` entry it comes from.
    pub entry: usize,
    /// The variable it sets (a design variable's name for a relative pattern).
    pub name: String,
    pub relative: bool,
    pub distribution: Distribution,
}

/// The dimensions of a problem's sample set: one per `[[uncertain]]` entry, or, for a
/// relative pattern, one per design variable it matches (each varies on its own).
pub fn uncertain_dimensions(spec: &ProblemSpec) -> Result<Vec<Dimension>, String> {
    let mut out = Vec::new();
    for (k, u) in spec.uncertain.iter().enumerate() {
        let distribution = u.distribution()?;
        let names: Vec<String> = if u.name.contains('*') {
            if !u.relative {
                return Err(format!("uncertain {}: a pattern (with *) needs relative = true and names design variables", u.name));
            }
            let m: Vec<String> = spec
                .design
                .iter()
                .filter(|d| matches_pattern(&u.name, &d.name))
                .map(|d| d.name.clone())
                .collect();
            if m.is_empty() {
                return Err(format!(
                    "uncertain {}: the pattern matches no design variable",
                    u.name
                ));
            }
            m
        } else {
            vec![u.name.clone()]
        };
        for name in names {
            if let Some(prev) = out.iter().find(|d: &&Dimension| d.name == name) {
                return Err(format!(
                    "uncertain {}: {name} is already uncertain (entry {})",
                    u.name,
                    prev.entry + 1
                ));
            }
            out.push(Dimension {
                entry: k,
                name,
                relative: u.relative,
                distribution: distribution.clone(),
            });
        }
    }
    Ok(out)
}

/// The problem without its robust parts (samples, uncertain settings, summaries over the
/// samples) and title: what a design is evaluated in at one point, off its design point.
///
/// ```
/// use orca_optimiser::orca::paper::paper_problem;
/// use orca_optimiser::problem::spec::without_samples;
/// let p = paper_problem("hopa", 4).unwrap();
/// let mut q = p.clone();
/// q.title = None;
/// assert_eq!(without_samples(&p), q);
/// ```
pub fn without_samples(p: &ProblemSpec) -> ProblemSpec {
    let mut p = p.clone();
    p.title = None;
    p.uncertain.clear();
    p.robust = None;
    for o in &mut p.objective {
        (o.over_samples, o.q, o.k) = (None, None, None);
    }
    for c in &mut p.constraint {
        (c.over_samples, c.q, c.k) = (None, None, None);
    }
    p
}

/// Draws the sample set of a robust problem (once: a set already there is kept) from its
/// `[robust]` seed, else `run_seed`; a problem without `[robust]` is left alone.
pub fn draw_sample_set(spec: &mut ProblemSpec, run_seed: u64) -> Result<(), String> {
    let dims = uncertain_dimensions(spec)?;
    let Some(r) = spec.robust.as_mut() else {
        return Ok(());
    };
    if r.sample_set.is_some() {
        return Ok(());
    }
    let seed = *r.seed.get_or_insert(run_seed);
    let d: Vec<Distribution> = dims.into_iter().map(|d| d.distribution).collect();
    r.sample_set = Some(draw(r.plan, &d, r.samples, seed)?);
    Ok(())
}

/// The checks of a robust problem's parts: `[robust]` and `[[uncertain]]` come together,
/// every distribution and summary is sound, the sample set (if given) fits.
pub(super) fn validate_robust(spec: &ProblemSpec) -> Result<(), String> {
    let robust = spec.robust.as_ref();
    let summaries_given = spec
        .objective
        .iter()
        .any(|o| o.over_samples.is_some() || o.q.is_some() || o.k.is_some())
        || spec
            .constraint
            .iter()
            .any(|c| c.over_samples.is_some() || c.q.is_some() || c.k.is_some());
    match (robust, spec.uncertain.is_empty()) {
        (None, false) => {
            return Err("[[uncertain]] settings need a [robust] table with samples = N".into())
        }
        (Some(_), true) => return Err("[robust] needs at least one [[uncertain]] setting".into()),
        (None, true) if summaries_given => {
            return Err(
                "over_samples, q and k belong to robust problems (with [robust] and [[uncertain]])"
                    .into(),
            )
        }
        (None, true) => return Ok(()),
        _ => {}
    }
    for o in &spec.objective {
        o.over()?;
    }
    for c in &spec.constraint {
        let over = c.over()?;
        if c.lower.is_some() && c.upper.is_some() && over != OverSamples::Worst {
            return Err(format!(
                "constraint on {}: with both bounds, over_samples must be \"worst\"",
                c.output
            ));
        }
    }
    for u in &spec.uncertain {
        if let Some(list) = &u.scenarios {
            for name in list {
                if !spec.scenario.iter().any(|s| &s.name == name) {
                    return Err(format!("uncertain {}: unknown scenario \"{name}\"", u.name));
                }
            }
        }
    }
    let dims = uncertain_dimensions(spec)?;
    if let Some(r) = robust {
        if r.samples == 0 && r.plan != Plan::Grid {
            return Err("[robust] samples = 0: give at least one sample".into());
        }
        if let Some(set) = &r.sample_set {
            if set.is_empty() {
                return Err("[robust] sample_set is empty".into());
            }
            for (j, row) in set.iter().enumerate() {
                if row.len() != dims.len() {
                    return Err(format!("[robust] sample_set: sample {} has {} values, the problem has {} uncertain settings", j + 1, row.len(), dims.len()));
                }
                if let Some(v) = row.iter().find(|v| !v.is_finite()) {
                    return Err(format!(
                        "[robust] sample_set: sample {} has the value {v}",
                        j + 1
                    ));
                }
            }
        }
    }
    Ok(())
}
