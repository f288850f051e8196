//! Bad input and broken things as orca-opt's users meet them: each refusal names the flag,
//! the file or the reason in one line with its documented exit code (2 bad arguments and
//! files, 3 unusable FMUs, 4 unwritable output), inputs that are not regular files or too
//! large are refused at once, a checkpoint of another run is refused with why, and a closed
//! standard output ends a command quietly.

mod common;
use common::{
    assert_usage, bin, cli, dir as tmp, err, err as stderr, export, problem_with, run, words,
    OutputWithin,
};
use std::io::Write;
use std::path::Path;
use std::process::Output;

fn assert_exit(o: &Output, code: i32, needle: &str) {
    let err = stderr(o);
    assert_eq!(
        o.status.code(),
        Some(code),
        "expected exit {code}, stderr: {err}"
    );
    assert!(err.starts_with("error: "), "one-line error first: {err}");
    assert!(err.contains(needle), "stderr lacks {needle:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_arguments_exit_2_with_one_line() {
    let d = tmp("args");
    let out = d.to_str().unwrap();
    for (line, needle) in [
        (
            "optimise --algorithm nsga2 --scenario moon",
            "unknown scenario \"moon\"",
        ),
        (
            "optimise --algorithm nsga2 --evals 0",
            "--evals must be positive",
        ),
        (
            "optimise --algorithm nsga2 --evals -5",
            "--evals must be positive",
        ),
        ("optimise --algorithm nsga2 --valves 7", "--valves"),
        ("optimise --algorithm nsga2 --pop 2", "--pop"),
        (
            "optimise --algorithm nsga2 --problem /nonexistent/p.toml",
            "cannot read problem file",
        ),
        (
            "simulate --set damper.frnt.d4=1.2",
            "did you mean: damper.front.d4",
        ),
        ("simulate --set body.pitch=1", "cannot be set"),
        ("simulate --fmu /nonexistent.fmu", "does not exist"),
    ] {
        let o = cli(&format!("{line} --out {{}}"), &[&out]);
        assert_exit(&o, 2, needle);
    }
    let write = |name: &str, text: &str| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let inverted = write("inverted.toml", "[[design]]\nname = \"damper.rear.d2\"\nlower = 1.5\nupper = 0.5\n[[scenario]]\nname = \"s\"\nstop = 1.0\n[[objective]]\nname = \"a\"\noutput = \"seat.az\"\n[[objective]]\nname = \"b\"\noutput = \"body.pitch\"\n");
    assert_exit(
        &cli(
            "optimise --algorithm nsga2 --problem {} --out {}",
            &[&inverted, &out],
        ),
        2,
        "inverted or empty bounds",
    );
    let unknown = write("unknown.toml", "[[design]]\nname = \"damper.rear.d2\"\nlower = 0.5\nupper = 1.5\n[[scenario]]\nname = \"s\"\nstop = 1.0\n[[objective]]\nname = \"a\"\noutput = \"seat.ax\"\n[[objective]]\nname = \"b\"\noutput = \"body.pitch\"\n");
    assert_exit(
        &cli(
            "optimise --algorithm nsga2 --problem {} --out {}",
            &[&unknown, &out],
        ),
        2,
        "did you mean: seat.az",
    );
    let garbage = write("garbage.toml", "[[design]\nname = ");
    assert_exit(
        &cli(
            "optimise --algorithm nsga2 --problem {} --out {}",
            &[&garbage, &out],
        ),
        2,
        "problem file",
    );
    assert_exit(
        &cli(
            "optimise --algorithm nsga2 --p-mutation 2 --out {}",
            &[&out],
        ),
        2,
        "--p-mutation must lie in [0, 1]",
    );
    assert_exit(
        &cli("benchmark --problem zdt1 --eta-m NaN --out {}", &[&out]),
        2,
        "--eta-m must be a finite number",
    );
    let o = cli("optimise --algorithm nsga2 --bogus", &[]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn unwritable_output_exits_4() {
    let d = tmp("ro");
    let file = d.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let o = cli(
        "optimise --algorithm nsga2 --evals 20 --pop 10 --out {}",
        &[&file.join("sub")],
    );
    assert_exit(&o, 4, "cannot create output folder");
    let o = cli("export-fmu --out {}", &[&file.join("x.fmu")]);
    assert_exit(&o, 4, "cannot write");
}

/// Archive entries: name and content.
type Entries = Vec<(String, Vec<u8>)>;

/// Writes a zip with the given entries.
fn zip_with(path: &Path, entries: &[(&str, &[u8])]) {
    let f = std::fs::File::create(path).unwrap();
    let mut z = zip::ZipWriter::new(f);
    for (name, data) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

#[test]
fn broken_fmus_exit_3_with_the_reason() {
    let d = tmp("broken");
    let good = export(&d);
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&good).unwrap()).unwrap();
    let mut read = |name: &str| {
        let mut e = archive.by_name(name).unwrap();
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut v).unwrap();
        v
    };
    let xml = String::from_utf8(read("modelDescription.xml")).unwrap();
    let so = read("binaries/linux64/OrcaRallyCar.so");
    let cases: Vec<(&str, Entries, &str)> = vec![
        (
            "dotdot",
            vec![
                ("modelDescription.xml".into(), xml.clone().into_bytes()),
                ("../evil.txt".into(), b"x".to_vec()),
            ],
            "outside the target folder",
        ),
        (
            "absolute",
            vec![("/tmp/evil.txt".into(), b"x".to_vec())],
            "outside the target folder",
        ),
        (
            "nodesc",
            vec![("binaries/linux64/OrcaRallyCar.so".into(), so.clone())],
            "no modelDescription.xml",
        ),
        (
            "malformed",
            vec![(
                "modelDescription.xml".into(),
                b"<fmiModelDescription fmiVersion=\"2.0\"".to_vec(),
            )],
            "malformed modelDescription.xml",
        ),
        (
            "schema",
            vec![(
                "modelDescription.xml".into(),
                xml.replace(" guid=\"", " gid=\"").into_bytes(),
            )],
            "malformed modelDescription.xml",
        ),
        (
            "me-only",
            vec![(
                "modelDescription.xml".into(),
                // The FMU offers both interfaces: without its CoSimulation element it is
                // a Model Exchange FMU only.
                {
                    let a = xml.find("<CoSimulation ").unwrap();
                    let b = a + xml[a..].find("/>").unwrap() + 2;
                    format!("{}{}", &xml[..a], &xml[b..])
                }
                .into_bytes(),
            )],
            "not for Co-Simulation",
        ),
        (
            "nobinary",
            vec![("modelDescription.xml".into(), xml.clone().into_bytes())],
            "missing binary",
        ),
        (
            "guid",
            vec![
                (
                    "modelDescription.xml".into(),
                    xml.replacen("guid=\"{", "guid=\"{0", 1).into_bytes(),
                ),
                ("binaries/linux64/OrcaRallyCar.so".into(), so.clone()),
            ],
            "GUID mismatch",
        ),
    ];
    for (name, entries, needle) in cases {
        let path = d.join(format!("{name}.fmu"));
        let refs: Vec<(&str, &[u8])> = entries
            .iter()
            .map(|(n, v)| (n.as_str(), v.as_slice()))
            .collect();
        zip_with(&path, &refs);
        let o = cli(
            "optimise --algorithm nsga2 --fmu {} --evals 10 --out {}",
            &[&path, &d.join("o")],
        );
        assert_exit(&o, 3, needle);
    }
    let not_zip = d.join("plain.fmu");
    std::fs::write(&not_zip, b"this is not a zip").unwrap();
    assert_exit(
        &cli("simulate --fmu {} --out {}", &[&not_zip, &d.join("o")]),
        3,
        "not a zip archive",
    );
    // The cause once, in the cause chain (issue 42 item 8: it was repeated in the message).
    let o = cli("info --fmu {}", &[&not_zip]);
    assert_exit(&o, 3, "not a zip archive");
    assert_eq!(
        stderr(&o).matches("invalid Zip archive").count(),
        1,
        "{}",
        stderr(&o)
    );
    assert!(
        !std::env::temp_dir().join("evil.txt").exists()
            || std::fs::read(std::env::temp_dir().join("evil.txt")).unwrap() != b"x"
    );
    // The absolute entry names /tmp itself, which is not the temporary folder when TMPDIR
    // points elsewhere (as scripts/test.sh does).
    let absolute = Path::new("/tmp/evil.txt");
    assert!(!absolute.exists() || std::fs::read(absolute).unwrap() != b"x");
}

#[test]
fn resume_refuses_checkpoints_that_do_not_belong_and_says_why() {
    let d = tmp("refuse");
    let base = d.join("base");
    let args = [
        "--evals",
        "80",
        "--pop",
        "20",
        "--seed",
        "3",
        "--threads",
        "1",
    ];
    let o = bin()
        .args(words("optimise --algorithm nsga2 --out {}", &[&base]))
        .args(args)
        .output_within();
    assert!(o.status.success(), "{}", stderr(&o));
    let good = std::fs::read(base.join("checkpoint.bin")).unwrap();
    let state = orca_optimiser::run::decode_checkpoint(&good).unwrap();
    assert_eq!(state.evaluations, 80);
    // The header: magic, format version (u32 LE), CRC-32 of the payload.
    assert_eq!(&good[..8], b"ORCACKPT");
    assert_eq!(
        u32::from_le_bytes(good[8..12].try_into().unwrap()),
        orca_optimiser::run::FORMAT
    );
    let resume_with = |name: &str, bytes: &[u8], extra: &[&str]| {
        let out = d.join(name);
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("checkpoint.bin"), bytes).unwrap();
        let mut a = vec![
            "optimise",
            "--algorithm",
            "nsga2",
            "--resume",
            "--out",
            out.to_str().unwrap(),
        ];
        // The run's own arguments, less those that `extra` gives anew.
        for pair in args.chunks(2) {
            if !extra.contains(&pair[0]) {
                a.extend_from_slice(pair);
            }
        }
        a.extend_from_slice(extra);
        let o = run(&a);
        // Nothing is lost: a refused checkpoint stays as it was.
        assert!(
            o.status.success() || std::fs::read(out.join("checkpoint.bin")).unwrap() == bytes,
            "{name}: a refused checkpoint was changed"
        );
        o
    };
    // The same checkpoint resumes (and has nothing left to do).
    let o = resume_with("same", &good, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("resuming after 80 evaluations"));

    let mut version = good.clone();
    version[8..12].copy_from_slice(&7u32.to_le_bytes());
    assert_exit(
        &resume_with("version", &version, &[]),
        2,
        "format version 7; this orca-opt reads version 2",
    );
    let mut old = good[16..].to_vec();
    old[0] = 1; // a headerless version-1 checkpoint starts with its format, 1
    assert_exit(&resume_with("v1", &old, &[]), 2, "format version 1");
    let mut flipped = good.clone();
    let mid = 16 + (good.len() - 16) / 2;
    flipped[mid] ^= 0x10;
    assert_exit(
        &resume_with("flipped", &flipped, &[]),
        2,
        "is corrupt: checksum",
    );
    assert_exit(
        &resume_with("truncated", &good[..12], &[]),
        2,
        "is corrupt: truncated",
    );
    assert_exit(
        &resume_with("junk", b"not a checkpoint at all", &[]),
        2,
        "not an orca-opt checkpoint",
    );
    assert_exit(
        &resume_with("scenario", &good, &["--scenario", "wavy"]),
        2,
        "belongs to a different problem: scenarios: checkpoint",
    );
    assert_exit(
        &resume_with("valves", &good, &["--valves", "2"]),
        2,
        "belongs to a different problem: design variables: checkpoint [damper.front.d1",
    );
    assert_exit(
        &resume_with("seed", &good, &["--seed", "4"]),
        2,
        "other settings: --seed was 3, now 4",
    );
    let o = resume_with("eta", &good, &["--eta-c", "7", "--eta-m", "12"]);
    assert_exit(&o, 2, "--eta-c was 5, now 7; --eta-m was 10, now 12");
    assert_exit(
        &resume_with("lower", &good, &["--evals", "40"]),
        2,
        "already spent 80 evaluations, more than --evals 40",
    );
}

#[test]
fn impossible_values_name_the_flag_and_the_reason() {
    let d = tmp("flags");
    let out = d.to_str().unwrap();
    for (line, needles) in [
        (
            "simulate --step -0.001",
            &["--step", "must be a positive number of seconds, got -0.001"][..],
        ),
        (
            "simulate --stop -1",
            &["--stop", "must be a positive number of seconds, got -1"][..],
        ),
        (
            "optimise --algorithm nsga2 --seed -1",
            &["--seed", "must be a whole number >= 0, got -1"][..],
        ),
        (
            "optimise --algorithm nsga2 --step 0",
            &["--step", "must be a positive number of seconds, got 0"][..],
        ),
        (
            "optimise --algorithm nsga2 --timeout -3",
            &["--timeout", "must be a positive number of seconds"][..],
        ),
    ] {
        assert_usage(&cli(&format!("{line} --out {{}}"), &[&out]), needles);
    }
    // --set outside the variable's declared range: exit 2 with the range.
    assert_usage(
        &cli("simulate --set damper.front.d4=25 --out {}", &[&out]),
        &["--set damper.front.d4=25: outside the variable's range [0.05, 20]"],
    );
    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/two-bumps.toml");
    assert_usage(
        &cli(
            "optimise --algorithm nsga2 --problem {} --scenario wavy --out {}",
            &[&example, &out],
        ),
        &["--problem conflicts with --scenario and --valves"],
    );
    assert_usage(
        &cli("sensitivity --seed x --out {}", &[&out]),
        &["--seed", "must be a whole number >= 0"],
    );
}

#[test]
fn objectives_must_be_results_and_distinct() {
    let d = tmp("objectives");
    let out = d.join("o");
    let out = out.to_str().unwrap();
    let obj = |name: &str, output: &str, extra: &str| {
        format!("[[objective]]\nname = \"{name}\"\noutput = \"{output}\"\n{extra}")
    };
    let max_abs = "reduce = \"max_abs\"\n";
    for (file, objectives, needle) in [
        (
            "param.toml",
            obj("a", "damper.rear.d2", "") + &obj("b", "seat.az", max_abs),
            "\"damper.rear.d2\" is a parameter, not a result of the simulation",
        ),
        (
            "input.toml",
            obj("a", "driver.torque_front", "") + &obj("b", "seat.az", max_abs),
            "\"driver.torque_front\" is an input, not a result of the simulation",
        ),
        (
            "twice.toml",
            obj("a", "seat.az", max_abs) + &obj("b", "seat.az", max_abs),
            "objectives \"a\" and \"b\" are the same criterion",
        ),
        (
            "name.toml",
            obj("a", "seat.az", max_abs) + &obj("a", "objective.peak_pitch", ""),
            "two objectives are named \"a\"",
        ),
    ] {
        let p = problem_with(&d, file, &objectives);
        assert_usage(
            &cli(
                "optimise --algorithm nsga2 --problem {} --out {}",
                &[&p, &out],
            ),
            &[needle],
        );
    }
}

/// Standard output closed by its reader (`orca-opt info | head -2`): the command stops
/// quietly with the status of a tool stopped by SIGPIPE, without a panic message or the
/// "internal error" line (issue 42 item 3: it printed "panicked at ... Broken pipe").
#[test]
fn a_closed_standard_output_ends_the_command_quietly() {
    let d = tmp("closed-pipe");
    let sim = d.join("sim");
    for args in [
        vec!["info".to_string()],
        vec![
            "simulate".into(),
            "--scenario".into(),
            "hopa".into(),
            "--out".into(),
            sim.to_str().unwrap().into(),
        ],
    ] {
        let mut child = bin()
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away before the command prints its first line.
        drop(child.stdout.take());
        let o = common::wait_within(child, std::time::Duration::from_secs(120));
        let e = err(&o);
        assert_eq!(o.status.code(), Some(141), "{args:?}: {e}");
        assert!(
            !e.contains("panicked") && !e.contains("internal error"),
            "{args:?}: {e}"
        );
    }
}

/// Input files are hostile until read (issue 43): a FIFO, /dev/zero and a file over
/// --max-input are refused at once, naming the file and the limit, never read or waited on.
#[test]
fn input_files_that_are_not_regular_or_too_large_are_refused_at_once() {
    let d = tmp("hostile-input");
    let fifo = d.join("log.fifo");
    let set = d.join("set.ssv");
    for f in [&fifo, &set] {
        let c = std::ffi::CString::new(f.to_str().unwrap()).unwrap();
        // SAFETY: mkfifo(3) with a valid path and mode.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    }
    let big = d.join("big.toml");
    std::fs::write(&big, "title = \"x\"\n".repeat(100)).unwrap();
    for (args, needle) in [
        (
            vec!["optimise", "--problem", fifo.to_str().unwrap()],
            "is not a regular file",
        ),
        (
            vec!["optimise", "--problem", "/dev/zero"],
            "is not a regular file",
        ),
        (
            vec![
                "--max-input",
                "100",
                "optimise",
                "--problem",
                big.to_str().unwrap(),
            ],
            "1200 bytes, more than the limit of 100 bytes (raise it with --max-input BYTES)",
        ),
        (
            vec!["simulate", "--design", set.to_str().unwrap()],
            "is not a regular file",
        ),
    ] {
        let mut full = args.clone();
        let out = d.join("o");
        full.extend(["--out", out.to_str().unwrap()]);
        let t0 = std::time::Instant::now();
        let o = run(&full);
        assert_usage(&o, &[needle]);
        assert!(
            t0.elapsed().as_secs() < 20,
            "{args:?} took {:?}",
            t0.elapsed()
        );
    }
}
