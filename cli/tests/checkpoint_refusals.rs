//! Every checkpoint refusal docs/cli.md lists, one change at a time: a checkpoint made for
//! another problem (bounds, objectives, their outputs, scenarios, fixed values, constraints,
//! baseline) or with other settings (`--pop`, `--p-crossover`, `--p-mutation`,
//! `--algorithm`) is refused with exit 2 and a message naming what differs, and is left as
//! it was; the unchanged problem resumes.

#[macro_use]
mod common;
use common::says;

use common::{err, run};
use std::path::Path;

const PROBLEM: &str = concat!(
    r#"
fixed = { "solver.rtol" = 1e-6 }

[[design]]
name = "damper.rear.d2"
lower = 0.5
upper = 1.5
baseline = 1.0

[[design]]
name = "damper.front.d4"
lower = 0.5
upper = 1.5
baseline = 1.0

"#,
    hopa_scenario!(),
    "\n",
    two_objectives!(),
    r#"
[[constraint]]
output = "objective.max_compression_front"
upper = 0.2
"#
);

fn optimise(dir: &Path, problem: &str, extra: &[&str]) -> std::process::Output {
    let file = dir.join("problem.toml");
    std::fs::write(&file, problem).unwrap();
    let out = dir.join("run");
    let mut args = vec![
        "optimise",
        "--algorithm",
        "nsga2",
        "--problem",
        file.to_str().unwrap(),
    ];
    if !extra.contains(&"--pop") {
        args.extend_from_slice(&["--pop", "20"]);
    }
    args.extend_from_slice(&["--seed", "2", "--out", out.to_str().unwrap()]);
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn every_listed_change_is_refused_and_the_checkpoint_kept() {
    let d = common::dir("checkpoint-refusals");
    let o = optimise(&d, PROBLEM, &["--evals", "40"]);
    assert!(o.status.success(), "{}", err(&o));
    let checkpoint = d.join("run").join("checkpoint.bin");
    let saved = std::fs::read(&checkpoint).unwrap();
    let problem_changes: [(&str, String, &str); 7] = [
        (
            "bounds",
            PROBLEM.replacen("lower = 0.5", "lower = 0.6", 1),
            "belongs to a different problem: bounds of damper.rear.d2: checkpoint [0.5, 1.5], now [0.6, 1.5]",
        ),
        (
            "objective names",
            PROBLEM.replace("name = \"w2\"", "name = \"comfort\""),
            "objectives: checkpoint [w1, w2], now [w1, comfort]",
        ),
        (
            "objective outputs",
            PROBLEM.replace("objective.peak_az", "objective.std_az"),
            "objective outputs: checkpoint",
        ),
        (
            "scenarios",
            PROBLEM.replace("\"vehicle.v0\" = 25.0", "\"vehicle.v0\" = 22.5"),
            "scenarios: checkpoint",
        ),
        (
            "fixed values",
            PROBLEM.replace("1e-6", "1e-7"),
            "fixed values: checkpoint",
        ),
        (
            "constraints",
            PROBLEM.replace("upper = 0.2", "upper = 0.25"),
            "constraints: checkpoint",
        ),
        (
            "baseline",
            PROBLEM.replacen("baseline = 1.0", "baseline = 1.1", 1),
            "baseline design: checkpoint",
        ),
    ];
    for (what, changed, says) in problem_changes {
        let o = optimise(&d, &changed, &["--evals", "80", "--resume"]);
        assert_eq!(o.status.code(), Some(2), "{what}: {}", err(&o));
        assert!(
            err(&o).contains(says),
            "{what}: {says:?} not in {}",
            err(&o)
        );
        assert_eq!(std::fs::read(&checkpoint).unwrap(), saved, "{what}: kept");
    }
    let setting_changes: [(&str, &[&str], &str); 4] = [
        (
            "--pop",
            &["--pop", "24"],
            "other settings: --pop was 20, now 24",
        ),
        (
            "--p-crossover",
            &["--p-crossover", "0.8"],
            "other settings: --p-crossover was 0.9, now 0.8",
        ),
        (
            "--p-mutation",
            &["--p-mutation", "0.3"],
            "other settings: --p-mutation was 1/n, now 0.3",
        ),
        (
            "--algorithm",
            &["--algorithm", "gamultiobj"],
            "--algorithm was nsga2, now gamultiobj",
        ),
    ];
    for (what, flags, says) in setting_changes {
        let mut extra = vec!["--evals", "80", "--resume"];
        extra.extend_from_slice(flags);
        let o = optimise(&d, PROBLEM, &extra);
        assert_eq!(o.status.code(), Some(2), "{what}: {}", err(&o));
        assert!(
            err(&o).contains(says),
            "{what}: {says:?} not in {}",
            err(&o)
        );
        assert_eq!(std::fs::read(&checkpoint).unwrap(), saved, "{what}: kept");
    }
    // The unchanged problem and settings resume.
    let o = optimise(&d, PROBLEM, &["--evals", "80", "--resume"]);
    says(
        &o,
        0,
        &["resuming after 40 evaluations (generation 2); 40 remaining"],
    );
    let _ = std::fs::remove_dir_all(&d);
}
