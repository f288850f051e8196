//! orca-opt as its users run it: the exported FMU, simulate, optimise with a problem file,
//! determinism across thread counts, resume after SIGKILL, and the documented errors and
//! exit codes for bad arguments, broken FMUs and unwritable output.

mod common;
use common::{bin, cli, cli_ok, dir as tmp, err as stderr, run, words, OutputWithin};
use std::io::Write;
use std::path::{Path, PathBuf};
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

fn export(dir: &Path) -> PathBuf {
    let fmu = dir.join("OrcaRallyCar.fmu");
    cli_ok("export-fmu --out {}", &[&fmu]);
    fmu
}

#[test]
fn exported_fmu_imports_and_simulates() {
    let d = tmp("export");
    let fmu_path = export(&d);
    let fmu = orca_optimiser::fmu::Fmu::open(&fmu_path).unwrap();
    assert_eq!(fmu.description.model_identifier, "OrcaRallyCar");
    assert_eq!(
        Some(fmu.description.guid.clone()),
        orca_optimiser::orca::embedded::guid()
    );
    let out = d.join("sim");
    // The prototype's parameters (the first calibration), so that its 11.90 deg holds
    // whatever the start values are.
    let set: Vec<String> = orca_optimiser::orca::calibrate::first_calibration_values()
        .into_iter()
        .flat_map(|(n, v)| ["--set".to_string(), format!("{n}={v}")])
        .collect();
    let mut args = vec![
        "simulate",
        "--fmu",
        fmu_path.to_str().unwrap(),
        "--scenario",
        "hopa",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(set.iter().map(String::as_str));
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert!(header.contains(&"body.pitch") && header.contains(&"seat.az"));
    assert_eq!(csv.lines().count(), 1 + 1601);
    for f in [
        "pitch.svg",
        "pitch.png",
        "seat_acceleration.png",
        "strokes.svg",
        "normal_loads.png",
        "report.html",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let pitch = common::printed(&o, "objective.peak_pitch");
    assert!((pitch.to_degrees() - 11.90).abs() < 0.12, "{pitch}");
}

fn optimise(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "optimise",
        "--algorithm",
        "nsga2",
        "--evals",
        "240",
        "--pop",
        "24",
        "--seed",
        "7",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let d = tmp("threads");
    let mut pareto = Vec::new();
    for threads in ["1", "2", "8"] {
        let out = d.join(threads);
        let o = optimise(&out, &["--threads", threads]);
        assert!(o.status.success(), "{}", stderr(&o));
        pareto.push((
            std::fs::read(out.join("pareto.csv")).unwrap(),
            std::fs::read(out.join("archive.csv")).unwrap(),
        ));
    }
    for (name, flags) in [
        ("iso1", ["--isolate", "--threads", "1"]),
        ("iso8", ["--isolate", "--threads", "8"]),
    ] {
        let out = d.join(name);
        let o = optimise(&out, &flags);
        assert!(o.status.success(), "{}", stderr(&o));
        pareto.push((
            std::fs::read(out.join("pareto.csv")).unwrap(),
            std::fs::read(out.join("archive.csv")).unwrap(),
        ));
    }
    for k in 1..pareto.len() {
        assert_eq!(
            pareto[0], pareto[k],
            "run {k} differs (threads 1, 2, 8; isolated 1, 8)"
        );
    }
    let text = String::from_utf8(pareto[0].0.clone()).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "damper.front.d1,damper.front.d2,damper.front.d3,damper.front.d4,damper.rear.d1,damper.rear.d2,damper.rear.d3,damper.rear.d4,w1,w2,objective.peak_pitch,objective.peak_az"
    );
    let summary: serde_json::Value = common::json(&d.join("1").join("summary.json"));
    assert_eq!(summary["evaluations"], 240);
    assert!(summary["hypervolume"].as_f64().unwrap() > 0.0);
    assert!(summary["set1"]["w"][0].as_f64().unwrap() < 1.0);
}

#[test]
fn resume_after_sigkill_gives_the_same_front() {
    let d = tmp("kill");
    let reference = d.join("reference");
    let args = "--evals 1200 --pop 40 --threads 1 --seed 3";
    cli_ok(
        &format!("optimise --algorithm nsga2 --out {{}} {args}"),
        &[&reference],
    );
    let expected = std::fs::read(reference.join("pareto.csv")).unwrap();
    // 1200 evaluations of 40 are 30 generations: the run kills itself with SIGKILL in
    // generation k + 1, once its designs are evaluated and before they are recorded (a test
    // hook: the moment does not depend on the machine's speed), then it is resumed.
    for k in [1u64, 3, 6, 10, 15, 21] {
        let out = d.join(format!("gen{k}"));
        std::fs::create_dir_all(&out).unwrap();
        // The killed run cannot remove its unpacked FMU: it goes in a temporary folder
        // inside this test's, which is removed when the test passes.
        let private_tmp = d.join(format!("tmp{k}"));
        std::fs::create_dir_all(&private_tmp).unwrap();
        let o = bin()
            .args(words(
                &format!("optimise --algorithm nsga2 --out {{}} {args}"),
                &[&out],
            ))
            .env("TMPDIR", &private_tmp)
            .env("ORCA_OPT_TEST_KILL_IN_GENERATION", (k + 1).to_string())
            .output_within();
        let checkpoint = out.join("checkpoint.bin");
        assert_eq!(
            std::os::unix::process::ExitStatusExt::signal(&o.status),
            Some(9),
            "generation {k}: the run must have been killed, not have finished: {}",
            stderr(&o)
        );
        let saved = orca_optimiser::run::read_checkpoint(&checkpoint).unwrap();
        assert_eq!(saved.generation, k);
        assert_eq!(saved.evaluations, 40 * k);
        let resumed = cli(
            &format!("optimise --algorithm nsga2 --resume --out {{}} {args}"),
            &[&out],
        );
        assert!(resumed.status.success(), "{}", stderr(&resumed));
        let said = format!(
            "resuming after {} evaluations (generation {}); {} remaining",
            saved.evaluations,
            saved.generation,
            1200 - saved.evaluations
        );
        assert!(
            stderr(&resumed).contains(&said),
            "generation {k}: expected {said:?} in {}",
            stderr(&resumed)
        );
        let summary: serde_json::Value = common::json(&out.join("summary.json"));
        assert_eq!(summary["evaluations"], 1200);
        assert_eq!(
            std::fs::read(out.join("pareto.csv")).unwrap(),
            expected,
            "killed after generation {k}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn problem_files_with_scenarios_and_constraints_run() {
    let d = tmp("problem");
    let example = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../optimiser/examples")
        .join("two-bumps.toml");
    cli_ok(
        "optimise --algorithm nsga2 --problem {} --evals 60 --pop 12 --out {}",
        &[&example, &d],
    );
    let pareto = std::fs::read_to_string(d.join("pareto.csv")).unwrap();
    // The constraint's quantity and margin follow the raw objectives.
    assert!(
        pareto.starts_with("damper.rear.d2,w1,w2,objective.peak_pitch,seat.az,constraint suspension.rear.stroke,margin suspension.rear.stroke\n"),
        "{pareto}"
    );
    assert!(pareto.lines().count() >= 2);
    // The margin is the rear stroke's minimum above the bound (-0.16 m), and every design on
    // the front meets it; the archive keeps the infeasible ones with negative margins.
    let check = |file: &str, first: usize| {
        let text = std::fs::read_to_string(d.join(file)).unwrap();
        let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
        let (v, m) = (
            col("constraint suspension.rear.stroke"),
            col("margin suspension.rear.stroke"),
        );
        let mut signs = [0, 0];
        for line in text.lines().skip(1) {
            let r: Vec<&str> = line.split(',').collect();
            assert_eq!(r.len(), header.len(), "{file}: {line}");
            let (v, m): (f64, f64) = (r[v].parse().unwrap(), r[m].parse().unwrap());
            assert!((m - (v + 0.16)).abs() <= 1e-12, "{file}: {v} {m}");
            signs[usize::from(m < 0.0)] += 1;
            if first == 0 {
                assert!(m >= 0.0, "{file}: a front design violates: {line}");
            }
        }
        signs
    };
    let front = check("pareto.csv", 0);
    let archive = check("archive.csv", 1);
    assert!(
        front[0] >= 1 && archive[0] >= front[0],
        "{front:?} {archive:?}"
    );
    let setups = std::fs::read_to_string(d.join("setups.csv")).unwrap();
    assert!(
        setups
            .lines()
            .next()
            .unwrap()
            .contains(",constraint suspension.rear.stroke [m],margin suspension.rear.stroke [m],"),
        "{setups}"
    );
    let report = std::fs::read_to_string(d.join("report.html")).unwrap();
    assert!(report.contains("Constraints: min of suspension.rear.stroke &gt;= -0.16"));
    let page = std::fs::read_to_string(d.join("setup-set0.html")).unwrap();
    assert!(
        page.contains(">Constraints</h2>") && page.contains("set0 margin"),
        "setup page"
    );
    cli_ok(
        "optimise --algorithm gamultiobj --valves 2 --evals 200 --pop 20 --out {}",
        &[&d.join("ga")],
    );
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
