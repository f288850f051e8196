//! `orca-opt study paper`: the paper's five optimisations, Figs. 6-11 and the comparison
//! table against the published numbers.

use super::{optimise_with, stop_on_ctrl_c, OptimiseArgs, OptimiseOutcome, SearchArgs};
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::out_err;
use orca_optimiser::files::create_dir;
use orca_optimiser::fmu::VarType;
use orca_optimiser::pages;
use orca_optimiser::pareto::Individual;
use orca_optimiser::plot::{self, Chart, Series};
use orca_optimiser::report::{self, num};
use orca_optimiser::source::{open_fmu, FmuSource};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct StudyArgs {
    /// Worker threads (default: all cores; the result does not depend on them).
    #[arg(long)]
    threads: Option<usize>,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Output folder (a folder per case, comparison.csv, comparison-numbers.csv, report).
    #[arg(long, default_value = "out/study")]
    out: PathBuf,
    /// Continue an interrupted study: a case whose folder holds a checkpoint resumes from it
    /// (a finished one is only reported again), the others run; the settings must match.
    #[arg(long)]
    resume: bool,
}

pub fn study_paper(a: StudyArgs) -> Result<()> {
    // Ctrl-C: the case under way writes its checkpoint and front; `study --resume` goes on.
    stop_on_ctrl_c();
    run_study(a)
}

use orca_optimiser::web::Page;

/// The paper's published numbers for the comparison table.
const PAPER: [(&str, u8, &str); 5] = [
    ("hopa", 1, "poor improvement"),
    ("hopa", 2, "-"),
    ("hopa", 4, "set1: pitch -18 %; set2: seat acceleration -8 %"),
    ("wavy", 1, "poor improvement"),
    (
        "wavy",
        4,
        "set1: w1 0.91 at w2 0.99; set2: w2 0.95 at w1 0.98",
    ),
];

fn run_study(a: StudyArgs) -> Result<()> {
    create_dir(&a.out)?;
    let src = open_fmu(None)?;
    let mut rows = Vec::new();
    let mut html = Page::new("Maniowski 2014 study replicated with orca-opt");
    let mut fronts: Vec<(String, String, Vec<Individual>)> = Vec::new();
    let mut outcomes = Vec::new();
    for (scenario, valves, paper) in PAPER {
        let out = a.out.join(format!("{scenario}-{valves}way"));
        let args = OptimiseArgs {
            no_ssp: true,
            // The paper's studies are documented with NSGA-II (docs/paper-study.md), so
            // that stays their default.
            search: SearchArgs {
                algorithm: Some(a.search.algorithm_or("nsga2")),
                ..a.search.clone()
            },
            fmu: None,
            scenario: Some(scenario.into()),
            valves: Some(valves),
            threads: a.threads,
            batch: None,
            problem: None,
            out: out.clone(),
            resume: a.resume && out.join("checkpoint.bin").exists(),
            // The study owns its folder: a rerun replaces its cases.
            force: !(a.resume && out.join("checkpoint.bin").exists()),
            step: None,
            isolate: false,
            no_isolate: false,
            timeout: 60.0,
            mpi: false,
        };
        eprintln!("study: {scenario}, {valves}-way dampers");
        let o = optimise_with(&args, &src, false, None)?;
        let fmt = |s: &Option<Individual>| {
            s.as_ref()
                .map(|d| format!("{:.3} / {:.3}", d.f[0], d.f[1]))
                .unwrap_or_else(|| "none".into())
        };
        let set0 = o
            .baseline_raw
            .iter()
            .map(|v| format!("{v:.4}"))
            .collect::<Vec<_>>()
            .join(" / ");
        rows.push(vec![
            scenario.to_string(),
            format!("{valves}-way"),
            set0,
            fmt(&o.set1),
            fmt(&o.set2),
            o.front.len().to_string(),
            paper.to_string(),
        ]);
        fronts.push((
            scenario.to_string(),
            format!("{valves}-way"),
            o.front.clone(),
        ));
        outcomes.push((scenario, valves, o.set1.clone(), o.set2.clone()));
        time_responses(&src, scenario, valves, &o, &out)?;
        damper_curves(&src, scenario, valves, &o, &out)?;
    }
    for (scenario, fig) in [("hopa", "Fig. 7"), ("wavy", "Fig. 10")] {
        let series: Vec<Series> = fronts
            .iter()
            .filter(|(s, _, _)| s == scenario)
            .map(|(_, v, f)| Series {
                label: v.clone(),
                points: f.iter().map(|d| (d.f[0], d.f[1])).collect(),
            })
            .chain(std::iter::once(Series {
                label: "set0".into(),
                points: vec![(1.0, 1.0)],
            }))
            .collect();
        let stem = a.out.join(format!("fronts-{scenario}"));
        let title = format!("{scenario}: Pareto fronts ({fig})");
        plot::chart(&stem, Chart::Scatter, (&title, "w1", "w2"), &series).map_err(out_err)?;
        html.svg(&stem.with_extension("svg"));
        // The axes name this scenario's objectives (hopa: peak pitch and seat a_z; wavy:
        // the std of seat a_z and the larger axle's std of F_z).
        let outputs = orca_optimiser::orca::paper::paper_problem(scenario, 4)
            .expect("a paper scenario")
            .objective;
        html.plot(&pages::scatter_plot(
            &format!("{scenario}: Pareto fronts ({fig}), interactive"),
            &format!("w1 = {} / set0", outputs[0].output),
            &format!("w2 = {} / set0", outputs[1].output),
            &series,
        ));
    }
    let header: Vec<String> = report::columns(
        "scenario,valves,set0 W1 / W2 (raw),set1 w1 / w2,set2 w1 / w2,Pareto size,paper",
    );
    report::write_csv(&a.out.join("comparison.csv"), &header, &rows).map_err(out_err)?;
    let numbers = headline(&outcomes);
    let num_header: Vec<String> =
        report::columns("case,quantity,paper,ours,difference,tolerance,verdict");
    let num_rows: Vec<Vec<String>> = numbers
        .iter()
        .map(|h| {
            vec![
                h.case.clone(),
                h.quantity.clone(),
                h.paper.map(num).unwrap_or_default(),
                h.ours.map(num).unwrap_or_default(),
                match (h.paper, h.ours) {
                    (Some(p), Some(o)) => num(((o - p) * 1e4).round() / 1e4),
                    _ => String::new(),
                },
                h.tolerance.clone(),
                h.verdict.clone(),
            ]
        })
        .collect();
    report::write_csv(
        &a.out.join("comparison-numbers.csv"),
        &num_header,
        &num_rows,
    )
    .map_err(out_err)?;
    // set0's own time response against the paper's figures (docs/MODEL.md §15).
    let set0_rows = set0_comparison(&src)?;
    report::write_csv(&a.out.join("comparison-set0.csv"), &num_header, &set0_rows)
        .map_err(out_err)?;
    html.heading("Comparison with the paper");
    html.paragraph("set0's time response against the paper's figures (comparison-set0.csv), then the paper's headline numbers against this run's (w = objective / set0's); differences are ours minus the paper's.");
    let shown: Vec<Vec<String>> = num_rows
        .iter()
        .map(|r| {
            let mut r = r.clone();
            for c in 2..5 {
                if let Ok(v) = r[c].parse::<f64>() {
                    r[c] = if c == 4 {
                        format!("{v:+.3}")
                    } else {
                        format!("{v:.3}")
                    };
                }
            }
            r
        })
        .collect();
    html.table(&num_header, &[set0_rows.clone(), shown.clone()].concat());
    html.paragraph("Where a figure differs: no parameter set inside the plausible ranges meets the jump's and the waves' figures together; `orca-opt study calibrate` searched for one and its trade-off, the chosen compromise (the FMU's start values) and the missed targets are in docs/paper-study.md, \"The calibration against the paper\".");
    html.paragraph("Per case: set0's raw objectives, set1 and set2, and the paper's words.");
    html.table(&header, &rows);
    for (scenario, valves, paper) in PAPER {
        html.heading(&format!("{scenario}, {valves}-way dampers"));
        html.paragraph(&format!("The paper: {paper}."));
        for f in ["responses", "dampers"] {
            html.svg(
                &a.out
                    .join(format!("{scenario}-{valves}way"))
                    .join(format!("{f}.svg")),
            );
        }
    }
    html.write(&a.out, "report.html").map_err(out_err)?;
    // The terminal names the raw objectives' units (the CSV keeps plain numbers).
    let unit_of = |output: &str| {
        src.fmu
            .description
            .variable(output)
            .ok()
            .and_then(|v| v.unit.clone())
            .unwrap_or_else(|| "1".into())
    };
    for r in &rows {
        let outputs = orca_optimiser::orca::paper::paper_problem(&r[0], 4)
            .expect("a paper scenario")
            .objective;
        let set0 = r[2]
            .split(" / ")
            .zip(&outputs)
            .map(|(v, o)| format!("{v} {}", unit_of(&o.output)))
            .collect::<Vec<_>>()
            .join(" / ");
        println!(
            "{:<5} {:<6} set0 {:<28} set1 {:<15} set2 {:<15} | paper: {}",
            r[0], r[1], set0, r[3], r[4], r[6]
        );
    }
    println!("(set0: the raw objectives; set1, set2: w = objective / set0's)");
    println!();
    for r in set0_rows.iter().chain(&shown) {
        println!(
            "{:<11} {:<32} paper {:>6}  ours {:>6}  diff {:>7}  {}",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            if r[5].is_empty() {
                r[6].clone()
            } else {
                format!("{} ({})", r[6], r[5])
            }
        );
    }
    println!("study written to {}", a.out.display());
    Ok(())
}

/// set0's time-response figures (hopa and wavy) against the paper's, one row each, in
/// the columns of `comparison-numbers.csv`; the targets are the calibration's.
fn set0_comparison(src: &FmuSource) -> Result<Vec<Vec<String>>> {
    use orca_optimiser::orca::calibrate::{set0_figures, Goal, FIGURES, TARGETS};
    let f = set0_figures(&src.fmu, &Default::default())?;
    Ok(TARGETS
        .iter()
        .filter(|t| t.figure.contains(" set0 "))
        .filter_map(|t| {
            let k = FIGURES.iter().position(|n| *n == t.figure)?;
            let ours = *f.get(k)?;
            let (paper, bound) = match t.goal {
                Goal::Near(v) => (v, ""),
                Goal::AtMost(v) => (v, "<= "),
                Goal::AtLeast(v) => (v, ">= "),
            };
            let case = t.figure.split(" set0 ").next().unwrap_or("").to_string();
            let quantity = t.figure.split(" set0 ").nth(1).unwrap_or(t.figure);
            Some(vec![
                format!("{case} set0"),
                quantity.to_string(),
                format!("{bound}{}", num(paper)),
                format!("{:.4}", ours),
                if bound.is_empty() {
                    format!("{:+.4}", ours - paper)
                } else {
                    String::new()
                },
                format!("±{}", num(t.tolerance)),
                if t.met(ours) { "agrees" } else { "differs" }.to_string(),
            ])
        })
        .collect())
}

/// One headline number of the paper against ours.
pub(super) struct Headline {
    pub case: String,
    pub quantity: String,
    pub paper: Option<f64>,
    pub ours: Option<f64>,
    pub tolerance: String,
    pub verdict: String,
}

/// The tolerance of a numeric comparison with the paper (its figures are read to two
/// decimals from its text; the calibration's targets set the bands).
const TOLERANCE: f64 = 0.02;

/// The paper's headline numbers (§6, Table 2 and the text on Figs. 7 and 10) against
/// ours: set1/set2 of the 4-way cases, and "poor improvement" of the 1-way dampers read as
/// "at most half the 4-way gain".
pub(super) fn headline(
    outcomes: &[(&str, u8, Option<Individual>, Option<Individual>)],
) -> Vec<Headline> {
    let find = |sc: &str, v: u8| {
        outcomes
            .iter()
            .find(|o| o.0 == sc && o.1 == v)
            .map(|o| (o.2.clone(), o.3.clone()))
    };
    let mut out = Vec::new();
    let close = |case: &str, q: &str, paper: f64, ours: Option<f64>| Headline {
        case: case.into(),
        quantity: q.into(),
        paper: Some(paper),
        ours,
        tolerance: format!("±{TOLERANCE}"),
        verdict: match ours {
            Some(o) if (o - paper).abs() <= TOLERANCE + 1e-12 => "agrees".into(),
            Some(o) => format!("differs by {:+.3}", o - paper),
            None => "no such setup found".into(),
        },
    };
    let at_most_one = |case: &str, q: &str, ours: Option<f64>| Headline {
        case: case.into(),
        quantity: q.into(),
        paper: None,
        ours,
        tolerance: "<= 1".into(),
        verdict: match ours {
            Some(o) if o <= 1.0 => "holds".into(),
            Some(_) => "fails".into(),
            None => "no such setup found".into(),
        },
    };
    // (scenario, set1 w1, set1 w2 (None: "<= 1"), set2 w2, set2 w1)
    type Targets<'a> = (&'a str, f64, Option<f64>, f64, Option<f64>);
    let targets: [Targets; 2] = [
        ("hopa", 0.82, None, 0.92, None),
        ("wavy", 0.91, Some(0.99), 0.95, Some(0.98)),
    ];
    for (sc, s1w1, s1w2, s2w2, s2w1) in targets {
        let Some((set1, set2)) = find(sc, 4) else {
            continue;
        };
        let case = format!("{sc} 4-way");
        // What w1 and w2 are (docs/MODEL.md §13): the jump's peaks, the waves' stds.
        let (q1, q2) = if sc == "hopa" {
            ("peak pitch", "peak seat a_z")
        } else {
            ("std seat a_z", "max std F_z")
        };
        let label = |set: &str, w: &str, q: &str| format!("{set} {w} ({q} / set0)");
        let w = |s: &Option<Individual>, k: usize| s.as_ref().map(|d| d.f[k]);
        out.push(close(&case, &label("set1", "w1", q1), s1w1, w(&set1, 0)));
        out.push(match s1w2 {
            Some(p) => close(&case, &label("set1", "w2", q2), p, w(&set1, 1)),
            None => at_most_one(&case, &label("set1", "w2", q2), w(&set1, 1)),
        });
        out.push(close(&case, &label("set2", "w2", q2), s2w2, w(&set2, 1)));
        out.push(match s2w1 {
            Some(p) => close(&case, &label("set2", "w1", q1), p, w(&set2, 0)),
            None => at_most_one(&case, &label("set2", "w1", q1), w(&set2, 0)),
        });
        if let (Some((o1, o2)), Some(g1), Some(g2)) = (
            find(sc, 1),
            w(&set1, 0).map(|v| 1.0 - v),
            w(&set2, 1).map(|v| 1.0 - v),
        ) {
            for (k, (gain4, s, name)) in
                [(g1, o1, "set1"), (g2, o2, "set2")].into_iter().enumerate()
            {
                let gain = s.as_ref().map_or(0.0, |d| 1.0 - d.f[k]);
                out.push(Headline {
                    case: format!("{sc} 1-way"),
                    quantity: format!("{name} gain 1 - w{} (paper: poor improvement)", k + 1),
                    paper: None,
                    ours: Some(gain),
                    tolerance: format!("<= half the 4-way gain ({:.3})", gain4 / 2.0),
                    verdict: if gain <= gain4 / 2.0 + 1e-12 {
                        "agrees (poor)".into()
                    } else {
                        "differs (not poor)".into()
                    },
                });
            }
        }
    }
    out
}

fn designs(o: &OptimiseOutcome) -> Vec<(String, Vec<(String, f64)>)> {
    let mut v = vec![("set0".to_string(), vec![])];
    for (name, s) in [("set1", &o.set1), ("set2", &o.set2)] {
        if let Some(d) = s {
            v.push((
                name.to_string(),
                o.variable_names
                    .iter()
                    .cloned()
                    .zip(d.x.iter().copied())
                    .collect(),
            ));
        }
    }
    v
}

/// Fig. 6/9: pitch, seat acceleration and strokes of set0, set1 and set2.
fn time_responses(
    src: &FmuSource,
    scenario: &str,
    valves: u8,
    o: &OptimiseOutcome,
    out: &Path,
) -> Result<()> {
    let fmu = &src.fmu;
    let md = &fmu.description;
    let sc = orca_optimiser::orca::paper::paper_scenario(scenario).expect("known");
    let names = [
        "body.pitch",
        "seat.az",
        "suspension.rear.stroke",
        "tyre.front.Fz",
        "tyre.rear.Fz",
    ];
    let vrs: Vec<u32> = names
        .iter()
        .map(|n| md.variable(n).map(|v| v.value_reference))
        .collect::<Result<_, _>>()?;
    let mut per_quantity: Vec<Vec<Series>> = vec![Vec::new(); names.len()];
    for (label, design) in designs(o) {
        let mut inst = fmu.instantiate("study", false)?;
        inst.setup_experiment(None, 0.0, Some(sc.stop))?;
        for (k, v) in sc
            .set
            .iter()
            .map(|(k, v)| (k.clone(), v.as_f64()))
            .chain(design)
        {
            let var = md.variable(&k)?;
            match var.var_type {
                VarType::Integer => inst.set_integer(&[var.value_reference], &[v as i32])?,
                _ => inst.set_real(&[var.value_reference], &[v])?,
            }
        }
        inst.enter_initialization_mode()?;
        inst.exit_initialization_mode()?;
        let mut series: Vec<Vec<(f64, f64)>> = vec![Vec::new(); names.len()];
        let h = 2e-3;
        let n = (sc.stop / h).round() as u64;
        for k in 0..=n {
            let t = k as f64 * h;
            if k > 0 {
                inst.do_step((k - 1) as f64 * h, h)?;
            }
            let mut vals = vec![0.0; vrs.len()];
            inst.get_real(&vrs, &mut vals)?;
            for (q, v) in vals.iter().enumerate() {
                series[q].push((t, *v));
            }
        }
        for (q, s) in series.into_iter().enumerate() {
            per_quantity[q].push(Series {
                label: label.clone(),
                points: s,
            });
        }
    }
    let mut all = Vec::new();
    for (q, (name, scale)) in [
        ("pitch [deg]", 180.0 / std::f64::consts::PI),
        ("seat a_z [g]", 1.0 / 9.81),
        ("rear stroke [m]", 1.0),
        ("front F_z [kN]", 1e-3),
        ("rear F_z [kN]", 1e-3),
    ]
    .iter()
    .enumerate()
    {
        let s: Vec<Series> = per_quantity[q]
            .iter()
            .map(|s| Series {
                label: s.label.clone(),
                points: s.points.iter().map(|(t, v)| (*t, v * scale)).collect(),
            })
            .collect();
        all.push((name.to_string(), s));
    }
    plot::panels(
        &out.join("responses"),
        &format!(
            "{scenario}, {valves}-way: set0, set1, set2 (Fig. {})",
            if scenario == "hopa" { 6 } else { 9 }
        ),
        "time [s]",
        &all,
    )
    .map_err(out_err)
}

/// Fig. 8/11: backbone force-velocity curves of set0, set1 and set2 (per damper).
fn damper_curves(
    src: &FmuSource,
    scenario: &str,
    valves: u8,
    o: &OptimiseOutcome,
    out: &Path,
) -> Result<()> {
    let md = &src.fmu.description;
    let get = |name: &str| {
        md.variable(name)
            .ok()
            .and_then(|v| v.start)
            .unwrap_or(f64::NAN)
    };
    let vk_c = get("damper.v_knee_comp");
    let vk_r = get("damper.v_knee_reb");
    let mut panels = Vec::new();
    for axle in ["front", "rear"] {
        let mut series = Vec::new();
        for (label, design) in designs(o) {
            let d = |k: &str| {
                design
                    .iter()
                    .find(|(n, _)| n == &format!("damper.{axle}.{k}"))
                    .map(|x| x.1)
                    .unwrap_or(1.0)
            };
            let c = |k: &str| get(&format!("damper.{axle}.{k}"));
            let branch = |c_ls: f64, c_hs: f64, vk: f64, v: f64| {
                // Forward backbone F(v) of the inverse form v = F/c_hs + (1/c_ls - 1/c_hs) F / sqrt(1 + (F/F_k)^2).
                let fk = c_ls * vk;
                let g = |f: f64| {
                    f / c_hs + (1.0 / c_ls - 1.0 / c_hs) * f / (1.0 + (f / fk).powi(2)).sqrt()
                };
                let (mut lo, mut hi) = (0.0, c_ls.max(c_hs) * v.abs());
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if g(mid) < v.abs() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                0.5 * (lo + hi) * v.signum()
            };
            let pts: Vec<(f64, f64)> = (-60..=60)
                .map(|k| {
                    let v = k as f64 * 0.05;
                    let f = if v >= 0.0 {
                        branch(c("c_ls_reb") * d("d3"), c("c_hs_reb") * d("d4"), vk_r, v)
                    } else {
                        branch(c("c_ls_comp") * d("d1"), c("c_hs_comp") * d("d2"), vk_c, v)
                    };
                    (v, f / 4.0 / 1000.0)
                })
                .collect();
            series.push(Series { label, points: pts });
        }
        panels.push((format!("{axle} damper force [kN]"), series));
    }
    plot::panels(
        &out.join("dampers"),
        &format!(
            "{scenario}, {valves}-way: damper characteristics per damper (Fig. {})",
            if scenario == "hopa" { 8 } else { 11 }
        ),
        "stroke velocity [m/s]",
        &panels,
    )
    .map_err(out_err)
}
