//! The hostile-input corpus (issue 43): every door a file comes in by (problem and fit
//! files, logs, SSV and SSP, click maps, damper and road tables, checkpoints, FMUs) tried
//! with malformed and hostile files, each run of orca-opt under a 1 GiB address-space
//! limit, so that an unbounded allocation aborts and fails its case. The small cases are
//! files in `fixtures/hostile/` listed with their expected exit code and message in
//! `fixtures/hostile/cases.toml`; FIFOs, `/dev/zero`, oversized files, zip bombs, archives
//! with duplicate entries and huge plans are generated here.

mod common;

use common::{dir, wait_within};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The address space each case may use [bytes].
const ADDRESS_SPACE: u64 = 1 << 30;

/// The most a case may take before it counts as a hang.
const HANG: Duration = Duration::from_secs(120);

/// The peak resident memory any case may reach [KiB]: issue 43's 500 MB.
const PEAK_KIB: i64 = 500_000;

fn here() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/hostile")
}

/// Runs orca-opt with `args` under the address-space limit; also returns the wall time.
fn limited(args: &[String], env: &[(&str, &str)]) -> (Output, Duration) {
    let mut c = Command::new(env!("CARGO_BIN_EXE_orca-opt"));
    c.args(args).envs(env.iter().copied());
    // SAFETY: setrlimit(2) only, between fork and exec.
    unsafe {
        c.pre_exec(|| {
            let lim = libc::rlimit {
                rlim_cur: ADDRESS_SPACE,
                rlim_max: ADDRESS_SPACE,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let t = Instant::now();
    let child = c
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let o = wait_within(child, HANG);
    (o, t.elapsed())
}

/// The largest resident size of any child waited for so far [KiB].
fn children_peak_kib() -> i64 {
    // SAFETY: getrusage(2) into a zeroed struct.
    unsafe {
        let mut u: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_CHILDREN, &mut u);
        u.ru_maxrss
    }
}

struct Case {
    name: String,
    args: Vec<String>,
    env: Vec<(&'static str, String)>,
    exit: i32,
    says: String,
}

fn case(name: &str, args: &str, exit: i32, says: &str) -> Case {
    Case {
        name: name.into(),
        args: args.split_whitespace().map(String::from).collect(),
        env: vec![],
        exit,
        says: says.into(),
    }
}

/// Runs every case; returns the failures, one line each, and prints the table of cases.
fn run_all(cases: Vec<Case>, out: &Path) -> Vec<String> {
    let mut failures = Vec::new();
    for (k, c) in cases.into_iter().enumerate() {
        let o_dir = out.join(format!("out{k}"));
        let args: Vec<String> = c
            .args
            .iter()
            .map(|a| {
                a.replace("{here}", &here().display().to_string())
                    .replace("{out}", &o_dir.display().to_string())
            })
            .collect();
        let env: Vec<(&str, &str)> = c.env.iter().map(|(k, v)| (*k, v.as_str())).collect();
        let before = children_peak_kib();
        let (o, took) = limited(&args, &env);
        let peak = children_peak_kib();
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        eprintln!(
            "{:<72} exit {:>4} {:>7.2} s  peak so far {:>6} MB",
            c.name,
            o.status.code().map_or("sig".into(), |c| c.to_string()),
            took.as_secs_f64(),
            peak / 1000
        );
        let mut wrong = Vec::new();
        if o.status.code() != Some(c.exit) {
            wrong.push(format!("exit {:?}, expected {}", o.status.code(), c.exit));
        }
        if !e.contains(&c.says) {
            wrong.push(format!("stderr lacks {:?}", c.says));
        }
        if e.contains("panicked") || e.len() > 4000 {
            wrong.push("a panic or an overlong message".into());
        }
        if peak > PEAK_KIB && peak > before {
            wrong.push(format!("peak memory {} MB", peak / 1000));
        }
        if !wrong.is_empty() {
            failures.push(format!(
                "{}: {}; stderr: {}",
                c.name,
                wrong.join(", "),
                &e[..e.len().min(600)]
            ));
        }
    }
    failures
}

/// The cases of `fixtures/hostile/cases.toml`.
fn listed() -> Vec<Case> {
    let text = std::fs::read_to_string(here().join("cases.toml")).unwrap();
    let doc: toml::Table = toml::from_str(&text).unwrap();
    doc["case"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            case(
                c["name"].as_str().unwrap(),
                c["args"].as_str().unwrap(),
                c["exit"].as_integer().unwrap() as i32,
                c["says"].as_str().unwrap(),
            )
        })
        .collect()
}

fn fifo(path: &Path) {
    let c = std::ffi::CString::new(path.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: mkfifo(3) with a NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0, "{path:?}");
}

fn zero(path: &Path) {
    std::os::unix::fs::symlink("/dev/zero", path).unwrap();
}

/// `bytes` with every occurrence of `from` (local header and directory) renamed `to`.
fn renamed(mut bytes: Vec<u8>, from: &str, to: &str) -> Vec<u8> {
    assert_eq!(from.len(), to.len());
    let n = from.len();
    let hits: Vec<usize> = (0..=bytes.len() - n)
        .filter(|&k| &bytes[k..k + n] == from.as_bytes())
        .collect();
    assert_eq!(hits.len(), 2, "{from}");
    for k in hits {
        bytes[k..k + n].copy_from_slice(to.as_bytes());
    }
    bytes
}

/// The generated cases, their files written into `d`.
fn generated(d: &Path) -> Vec<Case> {
    let p = |name: &str| d.join(name).display().to_string();
    let h = here().display().to_string();
    let mut cases = Vec::new();
    // FIFOs and /dev/zero at every door: refused at once, never waited on or read.
    let special = "is not a regular file (a device, FIFO or socket)";
    for (kind, make) in [("FIFO", fifo as fn(&Path)), ("/dev/zero", zero)] {
        let tag = if kind == "FIFO" { "fifo" } else { "zero" };
        for (door, file, args, exit) in [
            (
                "problem file",
                "p.toml",
                "optimise --problem {f} --out {out}",
                2,
            ),
            (
                "--design .ssv",
                "s.ssv",
                "simulate --design {f} --out {out}",
                2,
            ),
            (
                "--design .ssp",
                "s.ssp",
                "simulate --design {f} --out {out}",
                2,
            ),
            (
                "--design pareto.csv",
                "pareto.csv",
                "simulate --design {f}:1 --out {out}",
                2,
            ),
            ("--fmu", "m.fmu", "info --fmu {f}", 3),
            ("fit file", "f.toml", "fit --problem {f} --out {out}", 2),
            (
                "damper table",
                "t.csv",
                "simulate --set damper.front.table={f} --out {out}",
                2,
            ),
            (
                "click map",
                "c.csv",
                "simulate --set damper.rear.clicks={f} --out {out}",
                2,
            ),
            (
                "road file",
                "r.csv",
                "simulate --set road.profile=4 --set road.file={f} --out {out}",
                2,
            ),
        ] {
            let f = d.join(format!("{tag}-{file}"));
            make(&f);
            cases.push(case(
                &format!("{kind} as the {door}"),
                &args.replace("{f}", &f.display().to_string()),
                exit,
                special,
            ));
        }
        // A fit log, through a fit file that names it.
        let log = d.join(format!("{tag}-log.csv"));
        make(&log);
        let fit = std::fs::read_to_string(here().join("fit_bom.toml"))
            .unwrap()
            .replace("log_bom.csv", &log.display().to_string());
        let fit_file = d.join(format!("{tag}-fit.toml"));
        std::fs::write(&fit_file, fit).unwrap();
        cases.push(case(
            &format!("{kind} as a fit log"),
            &format!("fit --problem {} --out {{out}}", fit_file.display()),
            2,
            special,
        ));
        // A checkpoint to resume from.
        let run = d.join(format!("{tag}-run"));
        std::fs::create_dir_all(&run).unwrap();
        make(&run.join("checkpoint.bin"));
        cases.push(case(
            &format!("{kind} as checkpoint.bin"),
            &format!(
                "optimise --resume --evals 40 --pop 8 --out {}",
                run.display()
            ),
            2,
            special,
        ));
    }
    // Files over --max-input: refused by their size, naming the flag.
    let over = "more than the limit of 2000 bytes (raise it with";
    let pad = format!("# {}\n", "x".repeat(3000));
    let problem = format!(
        "{pad}{}",
        std::fs::read_to_string(here().join("problem_nan_bound.toml"))
            .unwrap()
            .replace("nan", "0.5")
    );
    std::fs::write(d.join("big.toml"), &problem).unwrap();
    let ssv = std::fs::read_to_string(here().join("ssv_bom.ssv")).unwrap();
    std::fs::write(
        d.join("big.ssv"),
        ssv.replace(
            "<ssv:Parameters>",
            &format!("<!-- {} --><ssv:Parameters>", "x".repeat(3000)),
        ),
    )
    .unwrap();
    let mut big_log = String::from("time,seat_az\n");
    for k in 0..400 {
        big_log += &format!("{},0.0\n", k as f64 * 0.005);
    }
    std::fs::write(d.join("big-log.csv"), big_log).unwrap();
    let fit = std::fs::read_to_string(here().join("fit_bom.toml"))
        .unwrap()
        .replace("log_bom.csv", &p("big-log.csv"));
    std::fs::write(d.join("big-fit.toml"), fit).unwrap();
    let mut table = String::from("v,F\n");
    for k in -200..=200 {
        table += &format!("{},{}\n", k as f64 / 100.0, k * 10);
    }
    std::fs::write(d.join("big-table.csv"), &table).unwrap();
    for (door, args) in [
        (
            "problem file",
            format!("optimise --problem {} --out {{out}}", p("big.toml")),
        ),
        (
            "--design .ssv",
            format!("simulate --design {} --out {{out}}", p("big.ssv")),
        ),
        (
            "damper table (read by the FMU's own reader)",
            format!(
                "simulate --set damper.front.table={} --out {{out}}",
                p("big-table.csv")
            ),
        ),
        (
            "fit log",
            format!("fit --problem {} --out {{out}}", p("big-fit.toml")),
        ),
    ] {
        cases.push(case(
            &format!("over --max-input 2000: {door}"),
            &format!("--max-input 2000 {args}"),
            2,
            if door == "fit log" {
                "more than the limit of 2000 bytes"
            } else {
                over
            },
        ));
    }
    // Row limits: a table and a log of a million and one rows.
    let mut rows = String::from("v,F\n");
    let mut log = String::from("time,seat_az\n");
    for k in 0..1_000_001u64 {
        rows += &format!("{k},1\n");
        log += &format!("{k},0\n");
    }
    std::fs::write(d.join("rows.csv"), rows).unwrap();
    std::fs::write(d.join("rows-log.csv"), log).unwrap();
    let fit = std::fs::read_to_string(here().join("fit_bom.toml"))
        .unwrap()
        .replace("log_bom.csv", &p("rows-log.csv"));
    std::fs::write(d.join("rows-fit.toml"), fit).unwrap();
    cases.push(case(
        "a damper table of 1,000,001 rows",
        &format!(
            "simulate --set damper.front.table={} --out {{out}}",
            p("rows.csv")
        ),
        2,
        "more than the limit of 1000000 data rows",
    ));
    cases.push(case(
        "a fit log of 1,000,001 rows",
        &format!("fit --problem {} --out {{out}}", p("rows-fit.toml")),
        2,
        "more than the limit of 1000000 data rows",
    ));
    // A parameter name of a megabyte: refused by its length, never echoed.
    let long = ssv.replace("damper.front.d1", &"n".repeat(1 << 20));
    std::fs::write(d.join("long-name.ssv"), long).unwrap();
    cases.push(case(
        "an SSV parameter name of 1 MiB",
        &format!("simulate --design {} --out {{out}}", p("long-name.ssv")),
        2,
        "a Parameter's name has 1048576 characters, more than the limit of 1024",
    ));
    // SSP archives: a bomb, too many entries, two entries of a name with other contents.
    let ssd = "<?xml version=\"1.0\"?><ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"x\"/>";
    orca_optimiser::ssp::write_ssp(
        &d.join("bomb.ssp"),
        ssd,
        &[("resources/zeros.bin".into(), vec![0u8; 300 << 20])],
    )
    .unwrap();
    cases.push(case(
        "an .ssp zip bomb (300 MB of zeros)",
        &format!("simulate --design {} --out {{out}}", p("bomb.ssp")),
        2,
        "archive entry \"resources/zeros.bin\" expands",
    ));
    let many: Vec<(String, Vec<u8>)> = (0..10_001).map(|k| (format!("e/{k}"), vec![])).collect();
    orca_optimiser::ssp::write_ssp(&d.join("many.ssp"), ssd, &many).unwrap();
    cases.push(case(
        "an .ssp of 10,002 entries",
        &format!("simulate --design {} --out {{out}}", p("many.ssp")),
        2,
        "10002 archive entries, more than the limit of 10000",
    ));
    let mut two = Vec::new();
    orca_optimiser::ssp::write_ssp(
        &d.join("two.ssp"),
        ssd,
        &[
            ("resources/a.ssv".into(), ssv.clone().into_bytes()),
            (
                "resources/b.ssv".into(),
                ssv.replace("1.2", "1.9").into_bytes(),
            ),
        ],
    )
    .unwrap();
    two.extend(renamed(
        std::fs::read(d.join("two.ssp")).unwrap(),
        "resources/b.ssv",
        "resources/a.ssv",
    ));
    std::fs::write(d.join("two.ssp"), two).unwrap();
    cases.push(case(
        "an .ssp with two entries of a name, other contents",
        &format!("simulate --design {} --out {{out}}", p("two.ssp")),
        2,
        "archive entry \"resources/a.ssv\" is given twice with different contents",
    ));
    // An FMU with two entries of a name, other contents (identical ones are accepted: the
    // importer's own test).
    let base = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
    let fmu = fmi_import::testing::with_entries(
        &base,
        &[
            ("resources/a.bin", b"one".to_vec(), false),
            ("resources/b.bin", b"two".to_vec(), false),
        ],
    )
    .unwrap();
    std::fs::write(
        d.join("two.fmu"),
        renamed(fmu, "resources/b.bin", "resources/a.bin"),
    )
    .unwrap();
    cases.push(case(
        "an FMU with two entries of a name, other contents",
        &format!("info --fmu {}", p("two.fmu")),
        3,
        "resources/a.bin (a second entry of that name): entries",
    ));
    // Plans and budgets sized before anything is allocated.
    let robust = std::fs::read_to_string(here().join("problem_nan_bound.toml"))
        .unwrap()
        .replace("nan", "0.5")
        + "[robust]\nsamples = 1000000000\n[[uncertain]]\nname = \"vehicle.v0\"\ndistribution = \"uniform\"\nlower = 20.0\nupper = 25.0\n";
    std::fs::write(d.join("robust.toml"), robust).unwrap();
    for (name, args, says) in [
        (
            "a robust plan of 1e9 samples",
            format!("optimise --problem {} --out {{out}}", p("robust.toml")),
            "at most 100000",
        ),
        (
            "sensitivity --samples 1e9",
            "sensitivity --samples 1000000000 --out {out}".to_string(),
            "at most 100000 trajectories",
        ),
        (
            "optimise --pop 1e8",
            "optimise --algorithm nsga2 --pop 100000000 --out {out}".to_string(),
            "--pop and --batch take at most 100000",
        ),
        (
            "optimise --evals 1e11",
            "optimise --evals 100000000000 --out {out}".to_string(),
            "--evals takes at most 10000000",
        ),
        (
            "fit --starts 1e9",
            format!("fit --problem {h}/fit_bom.toml --starts 1000000000 --out {{out}}"),
            "--starts 1000000000: at most 10000 starts",
        ),
    ] {
        cases.push(case(name, &args, 2, says));
    }
    cases
}

#[test]
fn hostile_files_are_refused_quickly_within_memory_and_named() {
    let d = dir("hostile");
    let mut cases = listed();
    let n_listed = cases.len();
    cases.extend(generated(&d));
    assert!(
        n_listed >= 30 && cases.len() >= 70,
        "{n_listed} listed, {} in all",
        cases.len()
    );
    let failures = run_all(cases, &d);
    assert!(
        failures.is_empty(),
        "{} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// A temporary file at a predictable name could be planted as a link by another user: the
/// FMU of an `.ssp` went to `$TMPDIR/orca-ssp-<pid>-<name>` with `std::fs::write`, which
/// follows links. Links are planted at that name for the next few hundred process ids; the
/// file they point at must be untouched after a run whose id fell in that range.
#[test]
fn a_planted_link_at_a_predictable_name_is_not_followed() {
    let d = dir("planted");
    let ssp = d.join("car.ssp");
    let run = d.join("run");
    let o = common::cli(
        "optimise --algorithm nsga2 --evals 8 --pop 4 --out {}",
        &[&run],
    );
    assert!(o.status.success(), "{}", common::err(&o));
    let design = format!("{}:1", run.join("pareto.csv").display());
    let o = common::cli("export-ssp --design {} --out {}", &[&design, &ssp]);
    assert!(o.status.success(), "{}", common::err(&o));
    let victim = d.join("victim.txt");
    let tmp = d.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    let mut covered = false;
    for _attempt in 0..5 {
        std::fs::write(&victim, "untouched").unwrap();
        let last: u32 = std::fs::read_to_string("/proc/sys/kernel/ns_last_pid")
            .ok()
            .and_then(|s| s.trim().parse().ok())
            .unwrap_or(0);
        let range = last + 1..last + 400;
        for pid in range.clone() {
            let _ = std::os::unix::fs::symlink(
                &victim,
                tmp.join(format!("orca-ssp-{pid}-OrcaRallyCar.fmu")),
            );
        }
        let child = Command::new(env!("CARGO_BIN_EXE_orca-opt"))
            .args(["simulate", "--design"])
            .arg(&ssp)
            .arg("--out")
            .arg(d.join("out"))
            .arg("--force")
            .env("TMPDIR", &tmp)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let pid = child.id();
        let o = wait_within(child, HANG);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(
            std::fs::read(&victim).unwrap(),
            b"untouched",
            "the link was followed"
        );
        let left: Vec<_> = std::fs::read_dir(&tmp)
            .unwrap()
            .flatten()
            .filter(|e| !e.file_name().to_string_lossy().starts_with("orca-ssp-"))
            .map(|e| e.file_name())
            .collect();
        assert!(left.is_empty(), "left in the temporary folder: {left:?}");
        if range.contains(&pid) {
            covered = true;
            break;
        }
    }
    assert!(covered, "no run's process id fell among the planted names");
    let _ = std::fs::remove_dir_all(&d);
}

/// Issue 43: temporary folders (the unpacked FMU, 9.5 MB) stayed behind after SIGTERM.
/// Now an optimisation stops at its next generation on SIGTERM (its checkpoint saved, exit
/// 130) and a command without checkpoints exits 130 at once; both leave the temporary
/// folder they were given empty.
#[test]
fn sigterm_leaves_no_temporary_files() {
    let d = dir("sigterm");
    for (what, args, graceful) in [
        (
            "optimise",
            "optimise --algorithm nsga2 --evals 200000 --pop 8 --threads 1 --out {out}",
            true,
        ),
        (
            "sensitivity",
            "sensitivity --samples 20000 --threads 1 --out {out}",
            false,
        ),
    ] {
        let out = d.join(what);
        let tmp = d.join(format!("tmp-{what}"));
        std::fs::create_dir_all(&tmp).unwrap();
        let args: Vec<String> = args
            .replace("{out}", &out.display().to_string())
            .split_whitespace()
            .map(String::from)
            .collect();
        let child = Command::new(env!("CARGO_BIN_EXE_orca-opt"))
            .args(&args)
            .env("TMPDIR", &tmp)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until the run is under way: its checkpoint written, or its FMU unpacked.
        let t = Instant::now();
        let started = |tmp: &Path| {
            if graceful {
                out.join("checkpoint.bin").exists()
            } else {
                walk(tmp)
                    .iter()
                    .any(|p| p.extension().is_some_and(|e| e == "xml"))
            }
        };
        while !started(&tmp) {
            assert!(t.elapsed() < HANG, "{what}: never got under way");
            std::thread::sleep(Duration::from_millis(20));
        }
        assert!(
            !walk(&tmp).is_empty(),
            "{what}: nothing in the temporary folder to clean"
        );
        // SAFETY: kill(2) on the child's process id.
        unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
        let o = wait_within(child, HANG);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(130), "{what}: {e}");
        if graceful {
            assert!(e.contains("continue with --resume"), "{what}: {e}");
        }
        let left = walk(&tmp);
        assert!(left.is_empty(), "{what}: left behind {left:?}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// Every file and folder under `p`.
fn walk(p: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(p) {
        for e in rd.flatten() {
            out.push(e.path());
            if e.path().is_dir() {
                out.extend(walk(&e.path()));
            }
        }
    }
    out
}
