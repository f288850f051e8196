//! From raw values to an evaluation: objectives normalised by the baseline (per sample or
//! overall in a robust problem), constraint values g <= 0 when satisfied, and the
//! normalisers taken from the baseline's run.

use super::*;

impl FmuProblem {
    /// Turns raw values into an evaluation: objectives normalised by the baseline, constraint
    /// values g <= 0 when satisfied. In a robust problem, each is summed up over the samples
    /// (objectives normalised per sample or overall, as the problem says), and the raw values
    /// reported are the summaries of the raw values.
    pub fn finish(&self, raw: Result<Vec<f64>, String>) -> Evaluation {
        let n_obj = self.objectives.len();
        let n = n_obj + self.constraints.len();
        let want = n * self.samples.len();
        let vals = match raw {
            Ok(v) if v.len() == want => v,
            Ok(v) => {
                return Evaluation::failed(
                    n_obj,
                    n,
                    format!("expected {want} values, got {}", v.len()),
                )
            }
            Err(why) => return Evaluation::failed(n_obj, n, why),
        };
        let Some(r) = &self.robust else {
            let objectives = vals[..n_obj]
                .iter()
                .zip(&self.normalisers)
                .zip(&self.offsets)
                .map(|((v, n), o)| v / n + o)
                .collect();
            let constraints = self
                .constraints
                .iter()
                .zip(&vals[n_obj..])
                .map(|((_, lo, hi), v)| constraint_value(*v, *lo, *hi))
                .collect();
            return Evaluation {
                objectives,
                constraints,
                raw: vals,
                failure: None,
            };
        };
        let rows = self.per_sample(&vals);
        let mut objectives = Vec::with_capacity(n_obj);
        let mut raw_out = Vec::with_capacity(n);
        for (k, over) in r.objectives.iter().enumerate() {
            let v: Vec<f64> = rows.iter().map(|row| row[k]).collect();
            let summary = over.apply(&v);
            objectives.push(match r.normalise {
                SampleNormalise::PerSample => {
                    let w: Vec<f64> = v
                        .iter()
                        .enumerate()
                        .map(|(j, x)| {
                            x / self.normalisers[j * n_obj + k] + self.offsets[j * n_obj + k]
                        })
                        .collect();
                    over.apply(&w)
                }
                SampleNormalise::Overall => summary / self.normalisers[k] + self.offsets[k],
            });
            raw_out.push(summary);
        }
        let mut constraints = Vec::with_capacity(self.constraints.len());
        for (c, ((_, lo, hi), over)) in self.constraints.iter().zip(&r.constraints).enumerate() {
            let v: Vec<f64> = rows.iter().map(|row| row[n_obj + c]).collect();
            let g: Vec<f64> = v.iter().map(|x| constraint_value(*x, *lo, *hi)).collect();
            let summary = over.apply(&g);
            constraints.push(summary);
            // The quantity that gives that constraint value: the worst sample's, or the
            // bound moved by it (constraints with both bounds take the worst only).
            raw_out.push(match (over, lo, hi) {
                (OverSamples::Worst, _, _) => {
                    let j = (0..g.len()).fold(0, |b, j| if g[j] > g[b] { j } else { b });
                    v[j]
                }
                (_, Some(lo), None) => lo - summary,
                (_, None, Some(hi)) => hi + summary,
                _ => f64::NAN,
            });
        }
        Evaluation {
            objectives,
            constraints,
            raw: raw_out,
            failure: None,
        }
    }

    /// The evaluation from the parts' raw values in part order (see [`Problem::parts`]):
    /// the first failure, or their values one after the other, finished.
    pub fn finish_parts(&self, parts: Vec<PartResult>) -> Evaluation {
        let mut all = Vec::new();
        for p in parts {
            match p {
                Ok(v) => all.extend(v),
                Err(e) => return self.finish(Err(e)),
            }
        }
        self.finish(Ok(all))
    }

    /// Uses the given baseline values (as [`FmuProblem::raw_all`] gives them) to normalise
    /// (when the baseline was simulated elsewhere).
    pub fn set_normalisers(&mut self, raw_baseline: &[f64]) -> Result<()> {
        let n_obj = self.objectives.len();
        let n = n_obj + self.constraints.len();
        let s = self.samples.len();
        if raw_baseline.len() != n * s {
            bail!(
                "the baseline gave {} values, not {}",
                raw_baseline.len(),
                n * s
            );
        }
        self.normalisers = vec![1.0; n_obj * s];
        self.offsets = vec![0.0; n_obj * s];
        // Set before the checks below: a failed check leaves the problem not ready.
        self.awaits_baseline = true;
        let overall = matches!(&self.robust, Some(r) if r.normalise == SampleNormalise::Overall);
        for (k, o) in self.spec.objective.iter().enumerate() {
            if !o.normalise {
                continue;
            }
            for j in 0..s {
                let v = if overall {
                    let over = self
                        .robust
                        .as_ref()
                        .map(|r| r.objectives[k])
                        .unwrap_or(OverSamples::Mean);
                    over.apply(&(0..s).map(|i| raw_baseline[i * n + k]).collect::<Vec<_>>())
                } else {
                    raw_baseline[j * n + k]
                };
                if !(v.abs() > 0.0) || !v.is_finite() {
                    bail!(
                        "objective {}: the baseline value {v}{} cannot normalise",
                        o.name,
                        if self.robust.is_some() && !overall {
                            format!(" at sample {}", j + 1)
                        } else {
                            String::new()
                        }
                    );
                }
                self.normalisers[j * n_obj + k] = v.abs();
                self.offsets[j * n_obj + k] = if v < 0.0 { 2.0 } else { 0.0 };
            }
        }
        self.awaits_baseline = false;
        Ok(())
    }
}
