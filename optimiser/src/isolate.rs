//! Evaluation in worker processes, so that an FMU that crashes or hangs costs one evaluation
//! and not the run. Each worker thread owns a child process (`orca-opt worker`) that loads
//! the FMU and simulates the designs it is sent; a child that dies or misses the
//! per-evaluation timeout is killed and replaced. The child returns raw values as exact f64
//! bits and the parent normalises them, so results are bit-identical with isolation on or off.

use crate::problem::fmu_problem::FmuProblem;
use crate::problem::{PartResult, Problem, Wraps};
use anyhow::{anyhow, Context, Result};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::time::Duration;

/// Encodes f64 values as their bit patterns in hex (exact, NaN and infinities included).
pub fn encode_values(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{:016x}", x.to_bits()))
        .collect::<Vec<_>>()
        .join(" ")
}

pub fn decode_values(s: &str) -> Result<Vec<f64>, String> {
    s.split_whitespace()
        .map(|h| {
            u64::from_str_radix(h, 16)
                .map(f64::from_bits)
                .map_err(|_| format!("bad value {h:?} from the worker"))
        })
        .collect()
}

/// An FMU problem whose evaluations run in worker processes.
/// A worker process that could not start evaluating: the FMU could not be loaded or
/// instantiated there (orca-opt exits with the FMU code, 3).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct WorkerRefused(pub String);

pub struct IsolatedProblem {
    pub inner: FmuProblem,
    exe: PathBuf,
    fmu_path: PathBuf,
    spec_path: PathBuf,
    timeout: Duration,
}

/// Why a worker could not be started.
enum Spawn {
    /// The worker ran and reported that the FMU cannot be used.
    Refused(String),
    /// The process could not be started or died while starting.
    Failed(String),
}

struct Running {
    child: Child,
    stdin: ChildStdin,
    lines: Receiver<Option<String>>,
    /// The folder the worker unpacked the FMU into (its "ready" line says which). A killed
    /// worker cannot remove it, so the parent does, once the worker is gone.
    unpacked: Option<PathBuf>,
}

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        if let Some(d) = self.unpacked.take() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

/// The unpack folder named on a worker's "ready" line, if it is one: directly in the
/// temporary folder and named as `fmi_import` names its folders (`orca-fmu-...`), so that a
/// garbled line can never make the parent remove anything else.
fn worker_unpack_dir(ready_line: &str) -> Option<PathBuf> {
    let d = PathBuf::from(ready_line.strip_prefix("ready ")?);
    let named = d
        .file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.starts_with("orca-fmu-"));
    (named && d.parent() == Some(std::env::temp_dir().as_path())).then_some(d)
}

/// One worker thread's child process, started when first needed and after a crash.
#[derive(Default)]
pub struct ProcessWorker {
    running: Option<Running>,
}

impl IsolatedProblem {
    /// `exe` is the orca-opt binary; the worker rebuilds the problem from its specification.
    pub fn new(
        inner: FmuProblem,
        exe: PathBuf,
        fmu_path: PathBuf,
        timeout: Duration,
    ) -> Result<IsolatedProblem> {
        let spec_path = std::env::temp_dir().join(format!(
            "orca-worker-spec-{}-{}.json",
            std::process::id(),
            unique()
        ));
        std::fs::write(&spec_path, serde_json::to_vec(&inner.spec)?)
            .with_context(|| format!("writing {}", spec_path.display()))?;
        Ok(IsolatedProblem {
            inner,
            exe,
            fmu_path,
            spec_path,
            timeout,
        })
    }

    /// Simulates the baseline in a worker and normalises by it. A worker that cannot even
    /// start (the FMU cannot be loaded or instantiated) is an error about the FMU.
    pub fn normalise_by_baseline(&mut self) -> Result<Vec<f64>> {
        let mut w = ProcessWorker {
            running: Some(self.spawn().map_err(|e| match e {
                Spawn::Refused(msg) => anyhow::Error::new(WorkerRefused(msg)),
                Spawn::Failed(msg) => anyhow!(msg),
            })?),
        };
        let raw = self
            .raw_in_worker(&mut w, &self.inner.baseline_design())
            .map_err(|e| anyhow!("the baseline design (set0) failed to simulate: {e}"))?;
        self.inner.set_normalisers(&raw)?;
        Ok(self.inner.finish(Ok(raw)).raw)
    }

    fn spawn(&self) -> Result<Running, Spawn> {
        let mut child = Command::new(&self.exe)
            .arg("worker")
            .arg("--fmu")
            .arg(&self.fmu_path)
            .arg("--spec")
            .arg(&self.spec_path)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| Spawn::Failed(format!("cannot start a worker process: {e}")))?;
        let stdin = child
            .stdin
            .take()
            .ok_or(Spawn::Failed("worker stdin".into()))?;
        let stdout = child
            .stdout
            .take()
            .ok_or(Spawn::Failed("worker stdout".into()))?;
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                match line {
                    Ok(l) => {
                        if tx.send(Some(l)).is_err() {
                            return;
                        }
                    }
                    Err(_) => break,
                }
            }
            let _ = tx.send(None);
        });
        let mut running = Running {
            child,
            stdin,
            lines: rx,
            unpacked: None,
        };
        // Loading the FMU (unpacking, the library's start) is no evaluation: it gets at least
        // START_ALLOWANCE, so that a short --timeout never refuses a worker on a busy machine.
        match running
            .lines
            .recv_timeout(self.timeout.max(START_ALLOWANCE))
        {
            Ok(Some(l)) if l == "ready" || l.starts_with("ready ") => {
                running.unpacked = worker_unpack_dir(&l);
                Ok(running)
            }
            Ok(Some(l)) => Err(Spawn::Refused(
                l.strip_prefix("fail ").unwrap_or(&l).to_string(),
            )),
            Ok(None) | Err(RecvTimeoutError::Disconnected) => {
                let status = running
                    .child
                    .wait()
                    .map(|s| s.to_string())
                    .unwrap_or_default();
                Err(Spawn::Failed(format!(
                    "the worker process died while loading the FMU ({status})"
                )))
            }
            Err(RecvTimeoutError::Timeout) => Err(Spawn::Failed(
                "the worker process did not start in time".into(),
            )),
        }
    }

    fn died(w: &mut ProcessWorker) -> String {
        let status = w.running.as_mut().and_then(|r| r.child.wait().ok());
        w.running = None;
        match status {
            Some(s) => format!("the FMU crashed the worker process ({s})"),
            None => "the worker process was lost".into(),
        }
    }

    /// Raw values of one design, computed in the worker.
    pub fn raw_in_worker(&self, w: &mut ProcessWorker, x: &[f64]) -> Result<Vec<f64>, String> {
        self.ask_worker(w, x, None)
    }

    /// Raw values of one design, or of one of its samples ("@J values"), computed in the
    /// worker.
    fn ask_worker(
        &self,
        w: &mut ProcessWorker,
        x: &[f64],
        part: Option<usize>,
    ) -> Result<Vec<f64>, String> {
        if w.running.is_none() {
            w.running = Some(self.spawn().map_err(|e| match e {
                Spawn::Refused(m) | Spawn::Failed(m) => m,
            })?);
        }
        let r = w.running.as_mut().expect("running");
        let part = part.map(|j| format!("@{j} ")).unwrap_or_default();
        if writeln!(r.stdin, "{part}{}", encode_values(x))
            .and_then(|_| r.stdin.flush())
            .is_err()
        {
            return Err(Self::died(w));
        }
        match r.lines.recv_timeout(self.timeout) {
            Ok(Some(line)) => {
                if let Some(v) =
                    line.strip_prefix("ok ")
                        .or(if line == "ok" { Some("") } else { None })
                {
                    decode_values(v)
                } else if let Some(msg) = line.strip_prefix("err ") {
                    Err(msg.to_string())
                } else {
                    w.running = None;
                    Err(format!("unexpected reply from the worker: {line:?}"))
                }
            }
            Ok(None) | Err(RecvTimeoutError::Disconnected) => Err(Self::died(w)),
            Err(RecvTimeoutError::Timeout) => {
                w.running = None; // dropping kills the child
                Err(format!(
                    "the evaluation did not finish within {:.1} s; its worker process was stopped",
                    self.timeout.as_secs_f64()
                ))
            }
        }
    }
}

/// The least time a worker process gets to load the FMU before it is given up.
pub const START_ALLOWANCE: Duration = Duration::from_secs(60);

impl Drop for IsolatedProblem {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.spec_path);
    }
}

fn unique() -> u128 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0)
}

impl Wraps for IsolatedProblem {
    type Inner = FmuProblem;
    type Worker = ProcessWorker;

    fn inner(&self) -> &FmuProblem {
        &self.inner
    }
    fn make_worker(&self) -> Result<ProcessWorker> {
        Ok(ProcessWorker::default())
    }
    fn raw_part(&self, w: &mut ProcessWorker, x: &[f64], part: usize) -> PartResult {
        let part = (self.inner.split_parts() > 1).then_some(part);
        self.ask_worker(w, x, part)
    }
}

/// The worker side: says "ready <unpack folder>" (or "fail <reason>" if the FMU cannot be
/// instantiated), then reads designs from stdin and answers with raw values on stdout.
pub fn serve(problem: &FmuProblem) -> Result<()> {
    let mut out = std::io::stdout().lock();
    let mut worker = match problem.new_worker() {
        Ok(w) => w,
        Err(e) => {
            writeln!(out, "fail {}", format!("{e:#}").replace(['\n', '\r'], " "))?;
            return Ok(());
        }
    };
    // The unpack folder goes with "ready": the parent removes it if it has to kill this
    // process (a timeout, or the end of the run), which leaves no chance to clean up here.
    writeln!(out, "ready {}", problem.fmu.unpacked.dir.display())?;
    out.flush()?;
    let stdin = std::io::stdin();
    for line in stdin.lock().lines() {
        let line = line?;
        // "@J values": sample J of the design alone.
        let (part, values) = match line.strip_prefix('@').map(|l| l.split_once(' ')) {
            Some(Some((j, rest))) => match j.parse::<usize>() {
                Ok(j) => (Some(j), rest),
                Err(_) => (None, "@"),
            },
            Some(None) => (None, "@"),
            None => (None, line.as_str()),
        };
        let reply = match decode_values(values) {
            Ok(x) if x.len() == problem.variable_names().len() => {
                let raw = match part {
                    Some(j) => problem.raw_sample(&mut worker, &x, j),
                    None => problem.raw_all(&mut worker, &x),
                };
                match raw {
                    Ok(v) => format!("ok {}", encode_values(&v)),
                    Err(e) => format!("err {}", e.replace(['\n', '\r'], " ")),
                }
            }
            Ok(x) => format!(
                "err expected {} design values, got {}",
                problem.variable_names().len(),
                x.len()
            ),
            Err(e) => format!("err {e}"),
        };
        writeln!(out, "{reply}")?;
        out.flush()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_an_unpack_folder_in_the_temporary_folder_is_taken_from_a_ready_line() {
        let tmp = std::env::temp_dir();
        let ok = tmp.join("orca-fmu-12-34-0");
        assert_eq!(
            worker_unpack_dir(&format!("ready {}", ok.display())),
            Some(ok)
        );
        assert_eq!(worker_unpack_dir("ready"), None);
        for bad in [
            tmp.join("other").display().to_string(),
            tmp.join("a").join("orca-fmu-1").display().to_string(),
            "/orca-fmu-1".into(),
            "orca-fmu-1".into(),
            tmp.display().to_string(),
        ] {
            assert_eq!(worker_unpack_dir(&format!("ready {bad}")), None, "{bad}");
        }
    }

    #[test]
    fn values_round_trip_exactly() {
        let v = [0.1, -0.0, f64::INFINITY, f64::MIN_POSITIVE, 1e300];
        let d = decode_values(&encode_values(&v)).unwrap();
        assert_eq!(
            v.map(f64::to_bits).to_vec(),
            d.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert!(decode_values(&encode_values(&[f64::NAN])).unwrap()[0].is_nan());
        assert!(decode_values("zz").is_err());
    }
}
