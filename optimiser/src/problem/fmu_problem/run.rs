//! Running a design: the settings of each scenario and sample applied to the worker's own
//! instance, one simulation per (scenario, sample) stepped over the communication grid,
//! outputs reduced over the grid and aggregated over scenarios into raw values.

use super::*;

impl FmuProblem {
    pub(super) fn apply(inst: &mut FmuInstance, settings: &[Setting]) -> Result<(), FmuError> {
        for s in settings {
            match s {
                Setting::Number(v, x) => Self::set_values(inst, &[(v.clone(), *x)])?,
                Setting::Text(v, t) => inst.set_string(&[v.vr], &[t.as_str()])?,
            }
        }
        Ok(())
    }

    pub(super) fn set_values(inst: &mut FmuInstance, vals: &[(Var, f64)]) -> Result<(), FmuError> {
        for (v, x) in vals {
            match v.ty {
                VarType::Real => inst.set_real(&[v.vr], &[*x])?,
                VarType::Integer => inst.set_integer(&[v.vr], &[*x as i32])?,
                VarType::Int64 => inst.set_int64(&[v.vr], &[*x as i64])?,
                VarType::Boolean => inst.set_boolean(&[v.vr], &[*x != 0.0])?,
                _ => {}
            }
        }
        Ok(())
    }

    pub(super) fn read(inst: &mut FmuInstance, v: &Var) -> Result<f64, FmuError> {
        match v.ty {
            VarType::Integer => {
                let mut out = [0];
                inst.get_integer(&[v.vr], &mut out)?;
                Ok(f64::from(out[0]))
            }
            VarType::Int64 => {
                let mut out = [0];
                inst.get_int64(&[v.vr], &mut out)?;
                Ok(out[0] as f64)
            }
            _ => {
                let mut out = [0.0];
                inst.get_real(&[v.vr], &mut out)?;
                Ok(out[0])
            }
        }
    }

    /// Runs one scenario; returns the reduced value of each objective and constraint.
    pub(super) fn run_scenario(
        &self,
        inst: &mut FmuInstance,
        sc: &Scenario,
        extra: &[Setting],
        x: &[f64],
    ) -> Result<Vec<f64>, String> {
        let e = |e: FmuError| e.to_string();
        inst.reset().map_err(e)?;
        let s = &sc.spec;
        inst.setup_experiment(None, s.start, Some(s.stop))
            .map_err(e)?;
        Self::apply(inst, &self.fixed).map_err(e)?;
        Self::apply(inst, &sc.settings).map_err(e)?;
        Self::apply(inst, extra).map_err(e)?;
        let design: Vec<(Var, f64)> = self.design.iter().cloned().zip(x.iter().copied()).collect();
        Self::set_values(inst, &design).map_err(e)?;
        inst.enter_initialization_mode().map_err(e)?;
        inst.exit_initialization_mode().map_err(e)?;
        let quantities: Vec<&Quantity> = self
            .objectives
            .iter()
            .chain(self.constraints.iter().map(|c| &c.0))
            .collect();
        let mut series: Vec<Vec<f64>> = vec![Vec::new(); self.watched.len()];
        let mut buf = vec![0.0; self.watched.len()];
        let mut sample =
            |inst: &mut FmuInstance, series: &mut Vec<Vec<f64>>| -> Result<(), String> {
                if !self.watched.is_empty() {
                    inst.get_real(&self.watched, &mut buf)
                        .map_err(|e| e.to_string())?;
                    for (k, v) in buf.iter().enumerate() {
                        series[k].push(*v);
                    }
                }
                Ok(())
            };
        sample(inst, &mut series)?;
        let h = s.step.unwrap_or(s.stop - s.start);
        let mut t = s.start;
        for next in communication_points(s.start, s.stop, h) {
            match inst.do_step(t, next - t) {
                Ok(StepOutcome::Completed) => {}
                Ok(StepOutcome::Terminated(end)) => {
                    return Err(format!(
                        "scenario {}: the FMU ended the simulation itself at t = {end}, before the stop time {}",
                        s.name, s.stop
                    ))
                }
                Err(err) => {
                    let at = inst
                        .last_successful_time()
                        .map(|t| format!(" (last successful time {t})"))
                        .unwrap_or_default();
                    return Err(format!("scenario {}: {err}{at}", s.name));
                }
            }
            t = next;
            sample(inst, &mut series)?;
        }
        let mut out = Vec::with_capacity(quantities.len());
        for q in quantities {
            let v = if q.reduce == Reduction::Final {
                Self::read(inst, &q.var).map_err(e)?
            } else {
                let k = self.watched.binary_search(&q.var.vr).expect("watched");
                reduce(&series[k], q.reduce)
            };
            if !v.is_finite() {
                return Err(format!("scenario {}: output {} is {v}", s.name, q.var.name));
            }
            out.push(v);
        }
        let _ = inst.terminate();
        Ok(out)
    }

    /// Simulates one design in every scenario (at every sample of a robust problem): per
    /// sample, the aggregated raw objective values, then the constraint quantities (what an
    /// isolated worker process sends back).
    pub fn raw_all(&self, w: &mut FmuWorker, x: &[f64]) -> Result<Vec<f64>, String> {
        let n = self.objectives.len() + self.constraints.len();
        let mut out = Vec::with_capacity(n * self.samples.len());
        // The scenarios no sample changes are simulated once.
        let mut once: Vec<Option<Vec<f64>>> = vec![None; self.scenarios.len()];
        for j in 0..self.samples.len() {
            out.extend(self.raw_at(w, x, j, &mut once)?);
        }
        Ok(out)
    }

    /// Simulates one design at sample `j` alone (what [`FmuProblem::raw_all`] gives for
    /// it): the aggregated raw objective values, then the constraint quantities.
    pub fn raw_sample(&self, w: &mut FmuWorker, x: &[f64], j: usize) -> Result<Vec<f64>, String> {
        if j >= self.samples.len() {
            return Err(format!(
                "no sample {} (the problem has {})",
                j + 1,
                self.samples.len()
            ));
        }
        self.raw_at(w, x, j, &mut vec![None; self.scenarios.len()])
    }

    pub(super) fn raw_at(
        &self,
        w: &mut FmuWorker,
        x: &[f64],
        j: usize,
        once: &mut [Option<Vec<f64>>],
    ) -> Result<Vec<f64>, String> {
        let n = self.objectives.len() + self.constraints.len();
        let o = &self.samples[j];
        let mut xs = x.to_vec();
        for &(k, f) in &o.factors {
            xs[k] *= f;
        }
        let mut acc: Vec<Vec<f64>> = vec![Vec::new(); n];
        for (si, sc) in self.scenarios.iter().enumerate() {
            let fixed = !self.sampled[si] && o.factors.is_empty();
            let vals = match &once[si] {
                Some(v) if fixed => v.clone(),
                _ => {
                    let v = self.simulate(w, sc, &o.settings[si], &xs).map_err(|e| {
                        if self.robust.is_some() {
                            format!("sample {}: {e}", j + 1)
                        } else {
                            e
                        }
                    })?;
                    if fixed {
                        once[si] = Some(v.clone());
                    }
                    v
                }
            };
            vals.into_iter()
                .enumerate()
                .filter(|(k, _)| self.applies[*k][si])
                .for_each(|(k, v)| acc[k].push(v));
        }
        Ok(self.over_scenarios(&acc))
    }

    /// Each sample's objective values relative to set0's at the same sample (for a robust
    /// problem normalised per sample; the plain values where an objective is not normalised),
    /// from raw values as [`FmuProblem::raw_all`] gives them.
    pub fn sample_objectives(&self, raw: &[f64]) -> Vec<Vec<f64>> {
        let n_obj = self.objectives.len();
        self.per_sample(raw)
            .iter()
            .enumerate()
            .map(|(j, row)| {
                (0..n_obj)
                    .map(|k| {
                        let i = (j * n_obj + k).min(self.normalisers.len().saturating_sub(1));
                        row[k] / self.normalisers[i] + self.offsets[i]
                    })
                    .collect()
            })
            .collect()
    }

    /// One simulation on the worker's instance (made anew after a failure that may have left
    /// it unusable).
    pub(super) fn simulate(
        &self,
        w: &mut FmuWorker,
        sc: &Scenario,
        extra: &[Setting],
        x: &[f64],
    ) -> Result<Vec<f64>, String> {
        if w.instance.is_none() {
            w.instance = Some(
                self.fmu
                    .instantiate("orca-opt", false)
                    .map_err(|e| e.to_string())?,
            );
        }
        let inst = w.instance.as_mut().expect("instance");
        let r = self.run_scenario(inst, sc, extra, x);
        if r.is_err() && inst.reset().is_err() {
            w.instance = None;
        }
        r
    }

    /// Each objective's and constraint's values over the scenarios it is taken from, summed
    /// up by its aggregate.
    pub(super) fn over_scenarios(&self, acc: &[Vec<f64>]) -> Vec<f64> {
        // "worst" is the largest value of an objective (minimised), and the value of a
        // constraint quantity that violates (or comes closest to violating) its bounds most.
        type Worst = Option<(Option<f64>, Option<f64>)>;
        let quantities: Vec<(Aggregate, Worst)> = self
            .objectives
            .iter()
            .map(|q| (q.aggregate, None))
            .chain(
                self.constraints
                    .iter()
                    .map(|(q, lo, hi)| (q.aggregate, Some((*lo, *hi)))),
            )
            .collect();
        acc.iter()
            .zip(&quantities)
            .map(|(v, a)| match a {
                (Aggregate::Worst, None) => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                (Aggregate::Worst, Some((lo, hi))) => {
                    let g = |x: f64| constraint_value(x, *lo, *hi);
                    v.iter()
                        .copied()
                        .fold(None, |w: Option<f64>, x| match w {
                            Some(w) if g(w) >= g(x) => Some(w),
                            _ => Some(x),
                        })
                        .unwrap_or(f64::NAN)
                }
                (Aggregate::Mean, _) => v.iter().sum::<f64>() / v.len() as f64,
            })
            .collect()
    }
}
