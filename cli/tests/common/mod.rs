//! Test helpers shared by the optimiser's integration tests: a tiny C FMU with misbehaving
//! modes, compiled and packed on the fly, and its problem file.
#![allow(dead_code)]

use std::ffi::{OsStr, OsString};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The longest any child process of a test may run: one that hangs is killed and fails its
/// test with what it printed, instead of hanging the suite.
pub const DEADLINE: Duration = Duration::from_secs(900);

/// Waits for `child` (its stdout and stderr piped) until `deadline`; past it, kills it and
/// fails the test with its output.
pub fn wait_within(mut child: Child, deadline: Duration) -> Output {
    let mut out = child.stdout.take();
    let mut err = child.stderr.take();
    let read_all = |s: Option<&mut dyn Read>| {
        let mut v = Vec::new();
        if let Some(s) = s {
            let _ = s.read_to_end(&mut v);
        }
        v
    };
    let (stdout, stderr, status) = std::thread::scope(|scope| {
        let o = scope.spawn(|| read_all(out.as_mut().map(|s| s as &mut dyn Read)));
        let e = scope.spawn(|| read_all(err.as_mut().map(|s| s as &mut dyn Read)));
        let t0 = Instant::now();
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break Some(s);
            }
            if t0.elapsed() > deadline {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        (o.join().unwrap(), e.join().unwrap(), status)
    });
    match status {
        Some(status) => Output {
            status,
            stdout,
            stderr,
        },
        None => panic!(
            "a child process did not end within {deadline:?} and was killed\nstdout:\n{}\nstderr:\n{}",
            String::from_utf8_lossy(&stdout),
            String::from_utf8_lossy(&stderr)
        ),
    }
}

/// `Command::output` with [`DEADLINE`].
pub trait OutputWithin {
    fn output_within(&mut self) -> Output;
}

impl OutputWithin for Command {
    fn output_within(&mut self) -> Output {
        let child = self
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        wait_within(child, DEADLINE)
    }
}

/// The bundled FMU, written to a temporary file (removed when the first value is dropped)
/// and opened.
pub fn bundled_fmu() -> (
    orca_optimiser::orca::embedded::tempfile_path::TempFmu,
    std::sync::Arc<orca_optimiser::fmu::Fmu>,
) {
    let tmp = orca_optimiser::orca::embedded::temporary_fmu().unwrap();
    let fmu = std::sync::Arc::new(orca_optimiser::fmu::Fmu::open(tmp.path()).unwrap());
    (tmp, fmu)
}

/// orca-opt, to be given its arguments.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_orca-opt"))
}

/// Runs orca-opt with `args`.
pub fn run(args: &[impl AsRef<OsStr>]) -> Output {
    bin().args(args).output_within()
}

/// Runs orca-opt with the words of `line`, each `{}` standing for the next of `values` (a
/// path, say), which goes as one argument whatever it holds:
/// `cli("optimise --problem {} --out {}", &[&problem, &out])`.
pub fn cli(line: &str, values: &[&dyn AsRef<OsStr>]) -> Output {
    bin().args(words(line, values)).output_within()
}

/// [`cli`], which must succeed (else the test fails with what it printed).
pub fn cli_ok(line: &str, values: &[&dyn AsRef<OsStr>]) -> Output {
    let o = cli(line, values);
    assert!(o.status.success(), "{line}: {}", err(&o));
    o
}

/// Runs an `optimise` line that must succeed and writes to `out`; its summary.json.
pub fn optimised(line: &str, values: &[&dyn AsRef<OsStr>], out: &Path) -> serde_json::Value {
    cli_ok(line, values);
    json(&out.join("summary.json"))
}

/// The arguments `line` and `values` stand for (see [`cli`]).
pub fn words(line: &str, values: &[&dyn AsRef<OsStr>]) -> Vec<OsString> {
    let mut values = values.iter();
    let args: Vec<OsString> = line
        .split_whitespace()
        .map(|w| match w {
            "{}" => values
                .next()
                .unwrap_or_else(|| panic!("{line:?}: more {{}} than values"))
                .as_ref()
                .to_os_string(),
            w => w.into(),
        })
        .collect();
    assert!(values.next().is_none(), "{line:?}: more values than {{}}");
    args
}

/// What a run wrote to stderr.
pub fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The paper's jump (hopa at 25 m/s) as a problem file's scenario, for `concat!`.
#[macro_export]
macro_rules! hopa_scenario {
    () => {
        r#"[[scenario]]
name = "hopa"
stop = 1.6
set = { "road.profile" = 1, "road.height" = 0.14, "road.length" = 2.5, "road.start" = 1.5, "vehicle.v0" = 25.0 }
"#
    };
}

/// The paper's two objectives (peak pitch, peak seat acceleration, each relative to set0)
/// as a problem file's entries, for `concat!`.
#[macro_export]
macro_rules! two_objectives {
    () => {
        r#"[[objective]]
name = "w1"
output = "objective.peak_pitch"
[[objective]]
name = "w2"
output = "objective.peak_az"
"#
    };
}

pub const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tiny" guid="{tiny-fmu-0001}">
  <CoSimulation modelIdentifier="Tiny" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="parameter" variability="fixed"><Real start="0.5" min="0" max="1"/></ScalarVariable>
    <ScalarVariable name="f1" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="f2" valueReference="2" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies=""/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>
"#;

pub const PROBLEM: &str = r#"
[[design]]
name = "x"
lower = 0.0
upper = 1.0
baseline = 0.5
[[scenario]]
name = "one"
stop = 1.0
step = 0.25
[[objective]]
name = "w1"
output = "f1"
normalise = false
[[objective]]
name = "w2"
output = "f2"
normalise = false
"#;

/// A problem on fmi-import's oscillator test FMU: the spring and damper rates against the
/// overshoot (the peak of x) and the integral of |x - u| of a 4 s step response.
pub const OSCILLATOR_PROBLEM: &str = r#"
design = [
    { name = "k", lower = 1.0, upper = 20.0, baseline = 4.0 },
    { name = "c", lower = 0.2, upper = 6.0, baseline = 0.8 },
]
scenario = [{ name = "step", stop = 4.0, step = 0.02 }]
objective = [{ name = "overshoot", output = "peak" }, { name = "error", output = "iae" }]
"#;

/// Asserts that `text` (a page, a file, a message) holds every one of `needles`.
pub fn has_all(text: &str, needles: &[&str]) {
    for n in needles {
        assert!(text.contains(n), "{n:?} missing");
    }
}

pub fn says(o: &Output, code: i32, needles: &[&str]) {
    assert_eq!(o.status.code(), Some(code), "{}", err(o));
    for n in needles {
        assert!(err(o).contains(n), "{n:?} missing in {}", err(o));
    }
}

pub fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The value `simulate` printed for output `name` (its line "name value ...").
pub fn printed(o: &Output, name: &str) -> f64 {
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .find(|l| l.split_whitespace().next() == Some(name))
        .unwrap_or_else(|| panic!("no line for {name}"))
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap()
}

/// A JSON array of numbers (a summary's raw values, say) as numbers.
pub fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

/// A JSON file, parsed.
pub fn json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

/// The number in column `column` of the last row of a CSV file (a time series' final value).
pub fn last_value(path: &Path, column: &str) -> f64 {
    let rows = csv(path);
    let k = rows[0]
        .iter()
        .position(|h| h == column)
        .unwrap_or_else(|| panic!("{}: no column {column}", path.display()));
    rows.last().unwrap()[k].parse().unwrap()
}

/// A CSV file whose cells hold no commas (but may be quoted), as rows of cells.
pub fn csv(path: &Path) -> Vec<Vec<String>> {
    read(path)
        .lines()
        .map(|l| {
            l.split(',')
                .map(|c| c.trim_matches('"').to_string())
                .collect()
        })
        .collect()
}

/// A fresh scratch folder `name` for this test binary (its process id in the name), empty.
pub fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("orca-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Compiles the tiny FMU in `mode` and packs it.
/// The tiny FMU of `mode` built in `d` and its problem file written there
/// (`d/tiny.toml`): (the FMU, the problem file).
pub fn tiny(mode: u32, d: &Path) -> (PathBuf, PathBuf) {
    let problem = d.join("tiny.toml");
    std::fs::write(&problem, PROBLEM).unwrap();
    (build(mode, d), problem)
}

pub fn build(mode: u32, d: &Path) -> PathBuf {
    build_with(mode, d, XML)
}

/// Compiles the tiny FMU in `mode` and packs it with the model description `xml`.
pub fn build_with(mode: u32, d: &Path, xml: &str) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/tiny_fmu.c");
    let so = d.join("Tiny.so");
    let st = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", &format!("-DMODE={mode}")])
        .arg(&src)
        .arg("-o")
        .arg(&so)
        .arg("-lm")
        .status()
        .expect("cc");
    assert!(st.success());
    let fmu = d.join(format!("tiny-{mode}.fmu"));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    z.start_file("binaries/linux64/Tiny.so", o).unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    z.finish().unwrap();
    fmu
}

/// Asserts that a `--resume` said it started where the checkpoint `saved` stood, with the
/// rest of `total` evaluations to go (so a resume that restarted would fail).
pub fn assert_resumed(stderr: &str, saved: &orca_optimiser::run::RunState, total: u64) {
    let said = format!(
        "resuming after {} evaluations (generation {}); {} remaining",
        saved.evaluations,
        saved.generation,
        total - saved.evaluations
    );
    assert!(stderr.contains(&said), "expected {said:?}: {stderr}");
}

/// The bundled FMU exported into `dir` by `orca-opt export-fmu`; its path.
pub fn export(dir: &Path) -> PathBuf {
    let fmu = dir.join("OrcaRallyCar.fmu");
    cli_ok("export-fmu --out {}", &[&fmu]);
    fmu
}

/// `o` is a usage error: exit 2, one `error:` message holding every one of `needles`, no
/// panic.
pub fn assert_usage(o: &Output, needles: &[&str]) {
    let e = err(o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.starts_with("error: "), "{e}");
    for n in needles {
        assert!(e.contains(n), "stderr lacks {n:?}: {e}");
    }
    assert!(!e.contains("panicked"));
}

/// A problem file `name` in `d` with one design variable (damper.rear.d2) and the hopa
/// scenario, then the `objectives` text; its path.
pub fn problem_with(d: &Path, name: &str, objectives: &str) -> String {
    let p = d.join(name);
    std::fs::write(
        &p,
        format!(
            "[[design]]\nname = \"damper.rear.d2\"\nlower = 0.5\nupper = 1.5\nbaseline = 1.0\n[[scenario]]\nname = \"hopa\"\nstop = 1.6\nset = {{ \"road.profile\" = 1 }}\n{objectives}"
        ),
    )
    .unwrap();
    p.to_str().unwrap().to_string()
}
