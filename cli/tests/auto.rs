//! `--algorithm auto`, the default of `optimise`, end to end: its decisions follow the cost
//! ratio (all evolution where an evaluation is as cheap as a prediction, mostly the
//! surrogate where it costs a million), a run is the same whatever the threads for a given
//! ratio, a measured ratio is recorded, and a resumed run equals one uninterrupted.

mod common;

use common::{bin, cli_ok, dir, err, json, read, says, words, OutputWithin};
use std::path::Path;

/// `optimise` on hopa with `extra`, into `d/out` (no --algorithm: the default).
fn optimise(d: &Path, out: &str, extra: &str) -> serde_json::Value {
    let out = d.join(out);
    cli_ok(
        &format!("optimise --evals 240 --pop 20 --seed 3 --out {{}} {extra}"),
        &[&out],
    );
    json(&out.join("summary.json"))
}

fn number(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The default search as a user runs it (no --cost-ratio) takes its cost ratio from the
/// problem, never from a clock: one thread on an idle machine, eight threads on two cores
/// kept busy and worker processes (`--isolate`) give the same bytes (issue 42 item 1: the timed ratio was 512 with one
/// thread and 4096 with eight, and moved with the machine's load).
#[test]
fn the_default_search_gives_one_result_whatever_the_threads_and_the_load() {
    let d = dir("auto-default");
    let idle = optimise(&d, "idle", "--threads 1");
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let busy: Vec<_> = (0..4)
        .map(|_| {
            let stop = stop.clone();
            std::thread::spawn(move || {
                let mut x = 0u64;
                while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
                }
                x
            })
        })
        .collect();
    let loaded = optimise(&d, "loaded", "--threads 8");
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    for b in busy {
        b.join().unwrap();
    }
    // And with each evaluation in a worker process.
    let isolated = optimise(&d, "isolated", "--threads 2 --isolate");
    for other in ["loaded", "isolated"] {
        for f in ["archive.csv", "pareto.csv"] {
            assert_eq!(
                read(&d.join("idle").join(f)),
                read(&d.join(other).join(f)),
                "{other}: {f}"
            );
        }
    }
    assert_eq!(idle["portfolio"], loaded["portfolio"]);
    assert_eq!(idle["portfolio"], isolated["portfolio"]);
    let p = &idle["portfolio"];
    // 512 model predictions per simulation of the bundled car, one simulation a design.
    assert_eq!(p["cost_ratio"], 512.0, "{p}");
    assert!(p["evaluation_seconds"].is_null() && p["prediction_seconds"].is_null());
    assert!(number(&p["surrogate_designs"]) > 0.0, "{p}");
}

#[test]
fn auto_is_the_default_and_its_result_does_not_depend_on_the_threads() {
    let d = dir("auto-threads");
    let one = optimise(&d, "one", "--threads 1 --cost-ratio 256");
    let two = optimise(&d, "two", "--threads 2 --cost-ratio 256");
    assert_eq!(one["algorithm"], "auto");
    assert_eq!(
        read(&d.join("one/archive.csv")),
        read(&d.join("two/archive.csv"))
    );
    assert_eq!(one["portfolio"], two["portfolio"]);
    let p = &one["portfolio"];
    assert_eq!(p["cost_ratio"], 256.0);
    // Given, not measured.
    assert!(p["evaluation_seconds"].is_null() && p["prediction_seconds"].is_null());
    assert_eq!(p["surrogate_allowed"], true);
    // 10 generations of the acquisition search, plus one per 64 of the ratio.
    assert_eq!(p["search_generations"], 14);
    let (ev, su) = (
        p["evolution_designs"].as_u64().unwrap(),
        p["surrogate_designs"].as_u64().unwrap(),
    );
    // The initial design is EGO's Latin hypercube of --pop (at most 10 per variable).
    assert_eq!(ev + su + 20, 240, "{p}");
    assert!(ev > 0 && su > 0, "both searches tried: {p}");
    // The rounds: the surrogate leads from the start, and the first generation is a trial
    // after six generations' worth of its cost (6 x 20 x 256 predictions); every round's
    // evaluations follow from the one before.
    let rounds = p["rounds"].as_array().unwrap();
    assert_eq!(rounds[0]["arm"], "surrogate");
    assert_eq!(rounds[0]["evaluations"], 20);
    assert_eq!(rounds[0]["probe"], false);
    let trial = rounds.iter().position(|r| r["arm"] == "evolution").unwrap();
    assert_eq!(rounds[trial]["probe"], true);
    assert_eq!(rounds[trial]["designs"], 20);
    let before: f64 = rounds[..trial].iter().map(|r| number(&r["cost"])).sum();
    let last = number(&rounds[trial - 1]["cost"]);
    assert!(
        before >= 6.0 * 20.0 * 256.0 && before - last < 6.0 * 20.0 * 256.0,
        "{before} {last}"
    );
    for w in rounds.windows(2) {
        assert_eq!(
            w[1]["evaluations"].as_u64().unwrap(),
            w[0]["evaluations"].as_u64().unwrap() + w[0]["designs"].as_u64().unwrap()
        );
    }
    // A surrogate round costs at least a generation (20 x 256 predictions) or is one
    // iteration; each iteration at least its 4 evaluations.
    for r in rounds.iter().filter(|r| r["arm"] == "surrogate") {
        let designs = r["designs"].as_u64().unwrap() as f64;
        assert!(number(&r["cost"]) >= designs * 256.0, "{r}");
    }
    for r in rounds.iter().filter(|r| r["arm"] == "evolution") {
        assert_eq!(number(&r["cost"]), number(&r["designs"]) * 256.0, "{r}");
    }
    // The models' cost is reported as EGO's, one record per surrogate iteration.
    let per = one["surrogate"]["per_iteration"].as_array().unwrap();
    assert_eq!(per.len() as u64 * 4, su);
    for r in per {
        assert_eq!(r["predictions"], 4 * (48 * 15 + 1), "{r}");
    }
}

#[test]
fn the_share_follows_the_cost_ratio() {
    let d = dir("auto-ratio");
    // As cheap as a prediction: the models never run.
    let cheap = optimise(&d, "cheap", "--cost-ratio 1");
    let p = &cheap["portfolio"];
    assert_eq!(p["surrogate_allowed"], false);
    assert_eq!(p["surrogate_designs"], 0);
    assert_eq!(p["evolution_designs"], 220);
    assert_eq!(cheap["surrogate"]["iterations"], 0);
    // A million predictions per evaluation: the surrogate leads, and the generations come
    // only as trials, each after six generations' worth of the surrogate's cost.
    let dear = optimise(&d, "dear", "--cost-ratio 1048576");
    let p = &dear["portfolio"];
    let (ev, su) = (
        p["evolution_designs"].as_u64().unwrap(),
        p["surrogate_designs"].as_u64().unwrap(),
    );
    assert!(su >= 3 * ev, "{p}");
    let rounds = p["rounds"].as_array().unwrap();
    assert!(
        rounds
            .iter()
            .all(|r| r["arm"] == "surrogate" || r["probe"] == true),
        "{p}"
    );
    assert_eq!(p["search_generations"], 30);
}

#[test]
fn a_measured_ratio_is_recorded_and_a_resumed_run_equals_an_uninterrupted_one() {
    let d = dir("auto-resume");
    let measured = optimise(&d, "measured", "--threads 1 --cost-ratio measure");
    let p = &measured["portfolio"];
    let (e, r) = (number(&p["evaluation_seconds"]), number(&p["cost_ratio"]));
    assert!(e > 0.0 && e < 1.0, "{p}");
    assert_eq!(r, 2f64.powi(r.log2().round() as i32), "a power of two: {p}");
    if let Some(s) = p["prediction_seconds"].as_f64() {
        let exact = e / s;
        assert!(r / exact <= 2f64.sqrt() * 1.000001 && exact / r <= 2f64.sqrt() * 1.000001);
    }
    // Killed in generation k + 1 and resumed: the same archive as the run never stopped.
    let whole = optimise(&d, "whole", "--threads 1 --cost-ratio 512");
    for k in [3u64, 12, 25] {
        let out = d.join(format!("gen{k}"));
        let line = "optimise --evals 240 --pop 20 --seed 3 --threads 1 --cost-ratio 512 --out {}";
        let o = bin()
            .args(words(line, &[&out]))
            .env("ORCA_OPT_TEST_KILL_IN_GENERATION", (k + 1).to_string())
            .output_within();
        assert_eq!(
            std::os::unix::process::ExitStatusExt::signal(&o.status),
            Some(9),
            "{}",
            err(&o)
        );
        let saved = orca_optimiser::run::read_checkpoint(&out.join("checkpoint.bin")).unwrap();
        assert_eq!(saved.generation, k);
        let resumed = bin()
            .args(words(
                &format!("{} --resume", line.replace(" --cost-ratio 512", "")),
                &[&out],
            ))
            .output_within();
        assert!(resumed.status.success(), "{}", err(&resumed));
        common::assert_resumed(&err(&resumed), &saved, 240);
        assert_eq!(
            read(&d.join("whole/archive.csv")),
            read(&out.join("archive.csv")),
            "killed in generation {}",
            k + 1
        );
        let again = json(&out.join("summary.json"));
        assert_eq!(again["portfolio"], whole["portfolio"]);
    }
    // Another ratio on resume is refused, naming both, before anything is written; the
    // kept one (as given, or a number that rounds to it) is taken.
    let line = "optimise --evals 260 --pop 20 --seed 3 --threads 1 --out {} --resume";
    let whole_dir = d.join("whole");
    let before = read(&whole_dir.join("archive.csv"));
    let o = bin()
        .args(words(&format!("{line} --cost-ratio 4096"), &[&whole_dir]))
        .output_within();
    says(&o, 2, &["--cost-ratio: checkpoint 512, now 4096"]);
    assert_eq!(read(&whole_dir.join("archive.csv")), before);
    let o = bin()
        .args(words(&format!("{line} --cost-ratio 500"), &[&whole_dir]))
        .output_within();
    assert!(o.status.success(), "{}", err(&o));
    // And a ratio for an algorithm without a cost model is refused.
    let o = bin()
        .args(words(
            "benchmark --problem zdt1 --algorithm nsga2 --cost-ratio 8 --evals 200 --out {}",
            &[&d.join("nsga2")],
        ))
        .output_within();
    says(&o, 2, &["--cost-ratio applies to --algorithm auto only"]);
}

#[test]
fn a_cheap_test_problem_is_left_to_the_evolutionary_search() {
    let d = dir("auto-cheap");
    let out = d.join("zdt1");
    cli_ok(
        "benchmark --problem zdt1 --algorithm auto --evals 2000 --pop 50 --out {}",
        &[&out],
    );
    let s = json(&out.join("summary.json"));
    let p = &s["portfolio"];
    // A test problem's modelled cost is that of a prediction: the models are never timed
    // (issue 42 item 16: this asserted the first batch's wall time, clock-dependent).
    assert_eq!(p["cost_ratio"], 1.0, "{p}");
    assert!(p["evaluation_seconds"].is_null() && p["prediction_seconds"].is_null());
    assert_eq!(p["surrogate_allowed"], false);
    assert_eq!(p["surrogate_designs"], 0);
    // And it converges as NSGA-II does: within 10 % of its hypervolume beside it.
    let nsga2 = d.join("nsga2");
    cli_ok(
        "benchmark --problem zdt1 --algorithm nsga2 --evals 2000 --pop 50 --out {}",
        &[&nsga2],
    );
    let reference = number(&json(&nsga2.join("summary.json"))["hypervolume"]);
    let hv = number(&s["hypervolume"]);
    assert!(
        (hv - reference).abs() <= 0.1 * reference,
        "{hv} against {reference}"
    );
    let trace = s["trace"].as_array().unwrap();
    assert_eq!(trace.last().unwrap()["evaluations"], 2000);
}
