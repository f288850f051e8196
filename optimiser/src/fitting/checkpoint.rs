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

/// `checkpoint.json` as written: the checkpoint with the CRC-32 of its compact JSON, so
/// that a damaged or edited file is refused by its checksum before its values are looked at.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Stored {
    crc32: String,
    checkpoint: Checkpoint,
}

fn crc_of(c: &Checkpoint) -> String {
    // Of the compact JSON with its keys sorted (a JSON value's order), so that another
    // program can recompute it; serde_json writes each f64 in its shortest round-trip form,
    // so a decoded checkpoint encodes to the same text.
    let body = serde_json::to_value(c)
        .and_then(|v| serde_json::to_string(&v))
        .unwrap_or_default();
    format!("{:08x}", crc32fast::hash(body.as_bytes()))
}

impl Checkpoint {
    /// The text of `checkpoint.json`.
    pub(super) fn encode(&self) -> serde_json::Result<String> {
        serde_json::to_string_pretty(&Stored {
            crc32: crc_of(self),
            checkpoint: self.clone(),
        })
    }

    /// A checkpoint from the text of `checkpoint.json`, refused when it is not one or its
    /// checksum does not match.
    pub(super) fn decode(text: &str) -> std::result::Result<Checkpoint, String> {
        let stored: Stored = serde_json::from_str(text)
            .map_err(|e| format!("not a checkpoint of this version of orca-opt ({e})"))?;
        let crc = crc_of(&stored.checkpoint);
        if crc != stored.crc32 {
            return Err(format!(
                "its checksum is {}, its content's {crc}: the file is damaged or was edited",
                stored.crc32
            ));
        }
        Ok(stored.checkpoint)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        Checkpoint {
            fingerprint: "f".into(),
            starts: vec![vec![0.1, 2.0 / 3.0]],
            done: vec![],
            current: None,
            simulations: 3,
        }
    }

    #[test]
    fn a_checkpoint_reads_back_and_an_edited_one_is_refused() {
        let text = sample().encode().unwrap();
        let back = Checkpoint::decode(&text).unwrap();
        assert_eq!(back.starts, sample().starts);
        let edited = text.replace("0.1", "0.2");
        let e = Checkpoint::decode(&edited).unwrap_err();
        assert!(e.contains("damaged or was edited"), "{e}");
        let e = Checkpoint::decode("{\"fingerprint\": \"f\"}").unwrap_err();
        assert!(e.contains("not a checkpoint"), "{e}");
    }
}
