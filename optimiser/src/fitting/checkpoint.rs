//! The fit's checkpoint: the starts, the searches done and the one under way, as
//! `checkpoint.json` holds them, and the checks a decoded one must pass before a resume
//! trusts it.

use crate::fit::LmState;
use crate::report;

impl Checkpoint {
    /// Whether a decoded checkpoint can be what a fit of these `bounds` wrote: every point
    /// of the estimated values' size, finite and within the bounds, every search's state
    /// finite. An edited file is refused by what is wrong, never trusted (a short point
    /// made the fit panic).
    pub(super) fn check(&self, bounds: &[(f64, f64)]) -> std::result::Result<(), String> {
        let point = |what: &str, x: &[f64]| -> std::result::Result<(), String> {
            if x.len() != bounds.len() {
                return Err(format!(
                    "{what} has {} values, the fit estimates {}",
                    x.len(),
                    bounds.len()
                ));
            }
            for (k, (v, (lo, hi))) in x.iter().zip(bounds).enumerate() {
                if !v.is_finite() || v < lo || v > hi {
                    return Err(format!(
                        "{what}: value {} is {}, outside its bounds {} .. {}",
                        k + 1,
                        report::num(*v),
                        report::num(*lo),
                        report::num(*hi)
                    ));
                }
            }
            Ok(())
        };
        if self.starts.is_empty() {
            return Err("it has no starts".into());
        }
        if self.done.len() > self.starts.len() {
            return Err(format!(
                "{} searches done of {} starts",
                self.done.len(),
                self.starts.len()
            ));
        }
        for (k, x) in self.starts.iter().enumerate() {
            point(&format!("start {}", k + 1), x)?;
        }
        let states = self
            .done
            .iter()
            .enumerate()
            .map(|(k, s)| (format!("search {}", k + 1), s))
            .chain(
                self.current
                    .iter()
                    .map(|s| ("the search under way".to_string(), s)),
            );
        for (what, s) in states {
            point(&what, &s.x)?;
            if !(s.lambda.is_finite() && s.lambda > 0.0) {
                return Err(format!(
                    "{what}: its damping {} is not a positive number",
                    s.lambda
                ));
            }
            if s.ssr.is_some_and(|v| !v.is_finite() || v < 0.0) {
                return Err(format!("{what}: its loss is not a finite number >= 0"));
            }
        }
        Ok(())
    }
}

/// The checkpoint: the starts, the searches done and the one under way.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(super) struct Checkpoint {
    pub(super) fingerprint: String,
    pub(super) starts: Vec<Vec<f64>>,
    pub(super) done: Vec<LmState>,
    pub(super) current: Option<LmState>,
    pub(super) simulations: usize,
}
