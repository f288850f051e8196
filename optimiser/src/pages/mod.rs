//! The interactive report of `optimise` and its setup pages: from a Pareto front to a setup
//! an engineer can put on the car (adjusters, damper forces, curves and time responses
//! against set0, simulated after the run through the same FMU).

use crate::error::out_err;
use crate::fmu::{Causality, ModelDescription};
use crate::orca::setup::{on_bounds, AxleDampers, AXLES, DYNO_VELOCITIES};
use crate::pareto::Individual;
use crate::plot::Series;
use crate::problem::fmu_problem::FmuProblem;
use crate::problem::fmu_problem::{column_variable, Trace};
use crate::problem::spec;
use crate::problem::Problem;
use crate::report::css_colour;
use crate::report::{self, num};
use crate::ssp::archive::build_ssp;
use crate::ssp::sets::file_label;
use crate::web::{esc, sig4, Page, REPORT_JS};
use anyhow::Result;
use plotly::common::{DashType, Line, Mode, Title};
use plotly::layout::{Axis, Layout};
use plotly::{Plot, Scatter};
use serde_json::json;
use std::path::Path;

mod setup;
use setup::*;

mod car;
use car::*;

/// A setup with a name: set0 (the baseline), set1..setN, the knee.
#[derive(Clone, Debug)]
pub struct NamedSetup {
    pub name: String,
    pub x: Vec<f64>,
    pub f: Vec<f64>,
    pub raw: Vec<f64>,
    /// Its row in the sorted front (0-based), when it is on the front.
    pub index: Option<usize>,
}

/// set0, then set_k for every objective that has one, then the knee.
pub fn named_setups(
    problem: &FmuProblem,
    front: &[Individual],
    baseline_raw: &[f64],
) -> Vec<NamedSetup> {
    let set0_w: Vec<f64> = problem
        .spec
        .objective
        .iter()
        .zip(baseline_raw)
        .map(|(o, r)| if o.normalise { 1.0 } else { *r })
        .collect();
    let mut out = vec![NamedSetup {
        name: "set0".into(),
        x: problem.baseline_design(),
        f: set0_w,
        raw: baseline_raw.to_vec(),
        index: None,
    }];
    let row = |d: &Individual| front.iter().position(|e| e.id == d.id);
    let sets = report::pick_sets(front);
    for (k, s) in sets.iter().enumerate() {
        if let Some(d) = s {
            out.push(NamedSetup {
                name: format!("set{}", k + 1),
                x: d.x.clone(),
                f: d.f.clone(),
                raw: d.raw.clone(),
                index: row(d),
            });
        }
    }
    if let Some(d) = report::knee(front) {
        out.push(NamedSetup {
            name: "knee".into(),
            x: d.x.clone(),
            f: d.f.clone(),
            raw: d.raw.clone(),
            index: row(&d),
        });
    }
    out
}

/// Axis labels that say what each objective is: "w1 = objective.peak_pitch / set0".
pub fn objective_labels(problem: &FmuProblem) -> Vec<String> {
    let md = &problem.fmu.description;
    problem
        .spec
        .objective
        .iter()
        .map(|o| {
            if o.normalise {
                format!("{} = {} / set0", o.name, o.output)
            } else {
                let unit = md
                    .variable(&o.output)
                    .ok()
                    .and_then(|v| v.unit.clone())
                    .map(|u| format!(" [{u}]"))
                    .unwrap_or_default();
                format!("{} = {}{unit}", o.name, o.output)
            }
        })
        .collect()
}

fn setup_colour(name: &str) -> String {
    css_colour(name, 0)
}

/// The quantities of the time responses: title, y label, outputs.
const RESPONSES: [(&str, &str, &[&str]); 5] = [
    ("body pitch (positive nose down)", "pitch", &["body.pitch"]),
    (
        "driver seat vertical acceleration",
        "seat a_z",
        &["seat.az"],
    ),
    (
        "suspension strokes (negative in compression)",
        "stroke",
        &["suspension.front.stroke", "suspension.rear.stroke"],
    ),
    (
        "suspension stroke velocities",
        "stroke velocity",
        &["suspension.front.velocity", "suspension.rear.velocity"],
    ),
    (
        "tyre normal loads",
        "F_z",
        &["tyre.front.Fz", "tyre.rear.Fz"],
    ),
];

/// Sampled responses of one design per scenario: (times, [(output, series)]).
type Traces = Vec<Result<Trace, String>>;

/// Outputs sampled besides the responses, for the limits table.
const LIMIT_OUTPUTS: [&str; 4] = [
    "suspension.front.stop_force",
    "suspension.rear.stop_force",
    "suspension.front.spring_force",
    "suspension.rear.spring_force",
];

fn traces(problem: &FmuProblem, x: &[f64]) -> Traces {
    let names: Vec<&str> = RESPONSES
        .iter()
        .flat_map(|r| r.2.iter().copied())
        .chain(LIMIT_OUTPUTS)
        .collect();
    problem
        .spec
        .scenario
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let dt = 2e-3_f64.min((s.stop - s.start) / 100.0);
            problem
                .trace(x, k, &names, dt)
                .map_err(|e| format!("{e:#}"))
        })
        .collect()
}

/// The speeds of the off-design curves: +-20 % of each scenario's speed.
const OFF_DESIGN_POINTS: usize = 9;

/// One scenario's off-design curves: its name, the speeds, and per speed the objectives
/// taken from it (their names first) relative to set0 at the same speed.
type OffDesign = (String, Vec<f64>, Vec<String>, Vec<Vec<f64>>);

/// Design `x` at speeds over +-20 % of each scenario's speed, against set0 at each; empty
/// when the FMU has no settable `vehicle.v0` (another model) or a simulation fails.
fn off_design(problem: &FmuProblem, x: &[f64], set0: &[f64]) -> Vec<OffDesign> {
    use crate::problem::spec::{DistKind, RobustSpec, SampleNormalise, UncertainSpec};
    let settable = problem
        .fmu
        .description
        .variable("vehicle.v0")
        .is_ok_and(|v| matches!(v.causality, Causality::Parameter | Causality::Input));
    if !settable {
        return Vec::new();
    }
    let nominal = spec::without_samples(&problem.spec);
    let mut out = Vec::new();
    for (k, sc) in nominal.scenario.iter().enumerate() {
        let Some(v) = problem
            .parameter_value(x, k, "vehicle.v0")
            .filter(|v| *v > 0.0)
        else {
            continue;
        };
        let speeds: Vec<f64> = (0..OFF_DESIGN_POINTS)
            .map(|i| v * (0.8 + 0.4 * i as f64 / (OFF_DESIGN_POINTS - 1) as f64))
            .collect();
        let mut one = nominal.clone();
        one.scenario = vec![sc.clone()];
        one.objective
            .retain(|o| o.scenarios.as_ref().is_none_or(|l| l.contains(&sc.name)));
        one.constraint.clear();
        for o in &mut one.objective {
            o.scenarios = None;
        }
        if one.objective.len() < 2 {
            continue;
        }
        one.uncertain = vec![UncertainSpec {
            name: "vehicle.v0".into(),
            distribution: DistKind::Choice,
            lower: None,
            upper: None,
            mean: None,
            sd: None,
            points: None,
            values: Some(speeds.clone()),
            relative: false,
            scenarios: None,
        }];
        one.robust = Some(RobustSpec {
            samples: speeds.len(),
            plan: crate::robust::Plan::Grid,
            normalise: SampleNormalise::PerSample,
            seed: None,
            sample_set: Some(speeds.iter().map(|v| vec![*v]).collect()),
        });
        let names = one.objective.iter().map(|o| o.name.clone()).collect();
        let Ok(mut p) = FmuProblem::new(problem.fmu.clone(), one) else {
            continue;
        };
        let Ok(mut w) = p.make_worker() else { continue };
        let (Ok(r0), Ok(r)) = (p.raw_all(&mut w, set0), p.raw_all(&mut w, x)) else {
            continue;
        };
        if p.set_normalisers(&r0).is_err() {
            continue;
        }
        out.push((sc.name.clone(), speeds, names, p.sample_objectives(&r)));
    }
    out
}

/// One line of a figure: label, CSS colour, dashed, points.
pub type LineSeries = (String, String, bool, Vec<(f64, f64)>);

/// A line figure of `(label, colour, dash, points)` series.
pub fn line_plot(title: &str, xlabel: &str, ylabel: &str, series: Vec<LineSeries>) -> Plot {
    figure(title, xlabel, ylabel, series, false)
}

/// A figure of `(label, colour, dash, points)` series: lines, or with `markers` points
/// (a one-point series, such as set0, drawn large so it shows).
fn figure(title: &str, xlabel: &str, ylabel: &str, series: Vec<LineSeries>, markers: bool) -> Plot {
    let mut plot = Plot::new();
    for (label, colour, dash, pts) in series {
        let single = pts.len() == 1;
        let (x, y): (Vec<f64>, Vec<f64>) = pts.into_iter().unzip();
        if markers {
            let size = if single { 12 } else { 6 };
            let marker = plotly::common::Marker::new().color(colour).size(size);
            plot.add_trace(
                Scatter::new(x, y)
                    .name(label)
                    .mode(Mode::Markers)
                    .marker(marker),
            );
            continue;
        }
        let mut line = Line::new().color(colour).width(2.0);
        if dash {
            line = line.dash(DashType::Dash);
        }
        plot.add_trace(Scatter::new(x, y).name(label).mode(Mode::Lines).line(line));
    }
    plot.set_layout(
        Layout::new()
            .title(Title::with_text(title))
            .height(380)
            .x_axis(Axis::new().title(Title::with_text(xlabel)))
            .y_axis(Axis::new().title(Title::with_text(ylabel))),
    );
    plot
}

/// A plotly line figure of plotters-style series, coloured as the static figures are (one
/// colour per named setup; a second series of one setup dashed).
pub fn series_plot(title: &str, xlabel: &str, ylabel: &str, series: &[Series]) -> Plot {
    styled_plot(title, xlabel, ylabel, series, false)
}

/// [`series_plot`] as points (Pareto fronts: a front is a set of designs, not a line).
pub fn scatter_plot(title: &str, xlabel: &str, ylabel: &str, series: &[Series]) -> Plot {
    styled_plot(title, xlabel, ylabel, series, true)
}

fn styled_plot(title: &str, xlabel: &str, ylabel: &str, series: &[Series], markers: bool) -> Plot {
    let mut seen: Vec<&str> = Vec::new();
    let mut unnamed = 0;
    let lines = series
        .iter()
        .map(|s| {
            let setup = crate::report::setup_of(&s.label);
            let colour = css_colour(&s.label, unnamed);
            if setup.is_none() {
                unnamed += 1;
            }
            let dashed = setup.is_some_and(|n| seen.contains(&n));
            seen.extend(setup);
            (s.label.clone(), colour, dashed, s.points.clone())
        })
        .collect();
    figure(title, xlabel, ylabel, lines, markers)
}

/// Time-response figures of `setup` against set0 for one scenario.
fn response_figures(page: &mut Page, md: &ModelDescription, runs: &[(&str, &Trace)]) {
    page.raw("<div class=\"row\">");
    for (title, quantity, outputs) in RESPONSES {
        let mut series = Vec::new();
        let mut unit = String::new();
        for (name, (times, data)) in runs {
            for (j, out) in outputs.iter().enumerate() {
                let Some((_, values)) = data.iter().find(|(n, _)| n == out) else {
                    continue;
                };
                let d = md.display_of(out);
                unit = d.unit.clone();
                let label = if outputs.len() > 1 {
                    format!("{} ({name})", out.split('.').nth(1).unwrap_or(out))
                } else {
                    name.to_string()
                };
                series.push((
                    label,
                    setup_colour(name),
                    j > 0,
                    times
                        .iter()
                        .zip(values)
                        .map(|(t, v)| (*t, d.apply(*v)))
                        .collect(),
                ));
            }
        }
        if series.is_empty() {
            continue;
        }
        page.raw("<div>");
        let ylabel = format!("{quantity} [{unit}]");
        page.plot(&line_plot(title, "time [s]", &ylabel, series));
        page.raw("</div>");
    }
    page.raw("</div>");
}

/// The constraints of the problem for a setup against set0: each quantity's value, its
/// bound and margin (how far inside the bounds, in the quantity's display unit; negative
/// when violated).
fn constraints_table(page: &mut Page, problem: &FmuProblem, name: &str, raw: &[f64], set0: &[f64]) {
    let texts = problem.constraint_texts();
    if texts.is_empty() {
        return;
    }
    let md = &problem.fmu.description;
    let (mine, theirs) = (
        problem.constraint_margins(raw),
        problem.constraint_margins(set0),
    );
    let rows: Vec<Vec<String>> = problem
        .spec
        .constraint
        .iter()
        .zip(&texts)
        .enumerate()
        .map(|(k, (c, text))| {
            let d = md.display_of(&c.output);
            let margin = |m: f64| {
                format!("{} {}", sig4(m * d.factor), d.unit)
                    .trim_end()
                    .to_string()
            };
            vec![
                text.clone(),
                margin(mine[k]),
                margin(theirs[k]),
                if mine[k] >= 0.0 { "met" } else { "violated" }.into(),
            ]
        })
        .collect();
    page.heading("Constraints");
    page.paragraph("Each constraint's margin: how far its quantity stays inside the bound (negative: by how much it violates it); the quantities' values are in the table above.");
    page.table(
        &[
            "constraint".into(),
            format!("{name} margin"),
            "set0 margin".into(),
            name.into(),
        ],
        &rows,
    );
}

/// Writes `setup-NAME.html` for every named setup and returns the page names.
/// Writes `report.html` (interactive) and the setup pages of an optimisation into `out`.
#[allow(clippy::too_many_arguments)]
pub fn write_optimise_report(
    out: &Path,
    problem: &FmuProblem,
    title: &str,
    front: &[Individual],
    baseline_raw: &[f64],
    summary: &str,
    simulate: bool,
    static_figures: &[&str],
    ssp: bool,
) -> Result<()> {
    let md = &problem.fmu.description;
    let setups = named_setups(problem, front, baseline_raw);
    // The named setups as an SSP archive and as .ssv files, for other tools.
    if ssp {
        let sets: Vec<(String, Vec<f64>)> = setups
            .iter()
            .map(|s| (s.name.clone(), s.x.clone()))
            .collect();
        let (ssd, files) = build_ssp(
            &problem.fmu,
            &problem.fmu.unpacked.source,
            &problem.spec,
            &sets,
        )?;
        crate::ssp::write_ssp(&out.join("setups.ssp"), &ssd, &files).map_err(out_err)?;
        let dir = out.join("ssv");
        std::fs::create_dir_all(&dir)?;
        for (name, bytes) in files.iter().filter(|(n, _)| n.ends_with(".ssv")) {
            crate::files::write_atomic(&dir.join(name.trim_start_matches("resources/")), bytes)?;
        }
    }
    let pages = setup_pages(out, problem, title, &setups, simulate)?;
    let labels = objective_labels(problem);
    let bounds = problem.bounds();
    let steps = problem.steps();
    let raw: Vec<serde_json::Value> = problem
        .raw_names()
        .iter()
        .map(|n| {
            let d = md.display_of(column_variable(n));
            json!({"name": n, "unit": d.unit, "factor": d.factor, "offset": d.offset})
        })
        .collect();
    let data = json!({
        "folder": out.display().to_string(),
        "objectives": problem.objective_names().iter().zip(&labels).map(|(n, l)| json!({"name": n, "label": l})).collect::<Vec<_>>(),
        "variables": problem.variable_names().iter().zip(&bounds).enumerate().map(|(k, (n, b))| json!({
            "name": n, "lower": b.0, "upper": b.1,
            // Clicks and other discrete values: the spacing, so that they show as whole numbers.
            "step": steps.get(k).copied().flatten(),
            "description": md.variable(n).map(|v| crate::web::brief(&v.description).to_string()).unwrap_or_default(),
        })).collect::<Vec<_>>(),
        "raw": raw,
        "designs": front.iter().map(|d| json!({"id": d.id, "x": d.x, "f": d.f, "raw": d.raw})).collect::<Vec<_>>(),
        "setups": setups.iter().zip(&pages).map(|(s, p)| json!({
            "name": s.name, "colour": setup_colour(&s.name), "x": s.x, "f": s.f, "raw": s.raw,
            "index": s.index.map_or(-1, |i| i as i64), "page": p,
        })).collect::<Vec<_>>(),
        "front_colour": css_colour("Pareto front", 0),
        "bound_tolerance": crate::orca::setup::BOUND_TOLERANCE,
    });
    let mut page = Page::new(title);
    page.raw(&format!(
        "<nav>{}</nav>",
        pages
            .iter()
            .zip(&setups)
            .map(|(p, s)| format!(
                "<a href=\"{p}\"><span class=\"badge\" style=\"background:{}\">{}</span> setup page</a>",
                setup_colour(&s.name),
                s.name
            ))
            .collect::<String>()
    ));
    page.paragraph(summary);
    page.heading("Named setups: which to choose");
    let mut rows = Vec::new();
    for s in &setups {
        let mut r = vec![
            s.name.clone(),
            describe_setup(&s.name, &labels)
                .split(": ")
                .nth(1)
                .unwrap_or_default()
                .to_string(),
        ];
        r.extend(s.f.iter().map(|v| sig4(*v)));
        // Each constraint's margin, in its quantity's display unit.
        for (c, m) in problem
            .spec
            .constraint
            .iter()
            .zip(problem.constraint_margins(&s.raw))
        {
            r.push(sig4(m * md.display_of(&c.output).factor));
        }
        let flags = on_bounds(&s.x, &bounds);
        r.push(if flags.is_empty() {
            "none".into()
        } else {
            flags
                .iter()
                .map(|(k, b)| format!("{} ({b})", problem.variable_names()[*k]))
                .collect::<Vec<_>>()
                .join(", ")
        });
        rows.push(r);
    }
    let mut header = vec!["setup".to_string(), "what it is".to_string()];
    header.extend(problem.objective_names());
    header.extend(
        problem
            .spec
            .constraint
            .iter()
            .map(|c| format!("margin {}{}", c.output, md.display_of(&c.output).bracket())),
    );
    header.push("adjusters on a bound".into());
    page.table(&header, &rows);
    if !problem.spec.constraint.is_empty() {
        page.paragraph(&format!(
            "Constraints: {}. A margin is how far the quantity stays inside its bound (negative: by how much it violates it).",
            problem.constraint_texts().join("; ")
        ));
    }
    let set0_dampers = dampers(problem, &setups[0].x);
    let click_axles = clicked(&set0_dampers, &set0_dampers);
    if !click_axles.is_empty() {
        page.heading("Clicks to dial");
        let mut header = vec!["setup".to_string()];
        for (axle, ..) in &click_axles {
            header.extend(
                orca_car_data::clicks::ADJUSTERS
                    .iter()
                    .map(|a| format!("{axle} {a}")),
            );
        }
        let rows: Vec<Vec<String>> = setups
            .iter()
            .map(|s| {
                let mine = dampers(problem, &s.x);
                let mut r = vec![s.name.clone()];
                for (_, c, c0, ..) in clicked(&mine, &set0_dampers) {
                    r.extend((0..4).map(|k| format!("{} ({:+})", c[k], c[k] - c0[k])));
                }
                r
            })
            .collect();
        page.table(&header, &rows);
        page.raw("<p>Clicks from closed, with the change against set0 in brackets. <a href=\"setup-sheet.html\">The setup sheet</a> prints one A4 page per setup for the mechanic.</p>");
    }
    if problem_has_ssp(out) {
        page.raw(&format!(
            "<p>For other co-simulation tools: <a href=\"setups.ssp\">setups.ssp</a> (SSP 1.0: the FMU and every named setup as a parameter set, {} the default), and each setup's parameter set: {}.</p>",
            setups[0].name,
            setups.iter().map(|s| format!("<a href=\"ssv/{0}.ssv\">{0}.ssv</a>", file_label(&s.name))).collect::<Vec<_>>().join(", ")
        ));
    }
    page.heading("Pareto front");
    page.raw("<div class=\"row\"><div><div class=\"plot\" id=\"pareto\"></div></div><div id=\"selected\"><p>Click a point or a table row.</p></div></div>");
    page.heading("Parallel coordinates");
    page.raw("<div class=\"plot\" id=\"parallel\"></div>");
    page.heading("Pareto-optimal designs");
    page.raw("<p class=\"note\">Click a heading to sort; type a filter under it (<code>&lt;0.9</code>, <code>&gt;=1.2</code>, <code>0.8..0.9</code>, or a setup name). Row numbers are the rows of pareto.csv. Raw values are in display units.</p><p id=\"count\"></p><div class=\"tablewrap\"><table id=\"designs\"></table></div>");
    page.heading("Static figures");
    for f in static_figures {
        page.svg(&out.join(format!("{f}.svg")));
    }
    page.data("REPORT", &data);
    page.script(REPORT_JS);
    page.write(out, "report.html")?;
    // The named setups as a table with units in the headers.
    let mut header = vec!["setup".to_string()];
    header.extend(problem.variable_names());
    header.extend(problem.objective_names());
    header.extend(
        problem
            .raw_names()
            .iter()
            .chain(&problem.margin_names())
            .map(|n| {
                let unit = md
                    .variable(column_variable(n))
                    .ok()
                    .and_then(|v| v.unit.clone());
                format!("{n}{}", unit.map(|u| format!(" [{u}]")).unwrap_or_default())
            }),
    );
    for (axle, ..) in &click_axles {
        for a in orca_car_data::clicks::ADJUSTERS {
            header.push(format!("damper.{axle}.{a} - set0 [clicks]"));
        }
    }
    for (axle, _) in &set0_dampers {
        for v in DYNO_VELOCITIES {
            header.push(format!("damper.{axle}.force(-{v} m/s) [N]"));
            header.push(format!("damper.{axle}.force({v} m/s) [N]"));
        }
    }
    let rows: Vec<Vec<String>> = setups
        .iter()
        .map(|s| {
            let mut r = vec![s.name.clone()];
            r.extend(s.x.iter().chain(&s.f).chain(&s.raw).map(|v| num(*v)));
            r.extend(problem.constraint_margins(&s.raw).iter().map(|v| num(*v)));
            let mine = dampers(problem, &s.x);
            for (_, c, c0, ..) in clicked(&mine, &set0_dampers) {
                r.extend((0..4).map(|k| (c[k] - c0[k]).to_string()));
            }
            for (_, d) in mine {
                for v in DYNO_VELOCITIES {
                    r.push(format!("{:.1}", d.force(-v)));
                    r.push(format!("{:.1}", d.force(v)));
                }
            }
            r
        })
        .collect();
    report::write_csv(&out.join("setups.csv"), &header, &rows)?;
    write_setup_sheet(out, problem, title, &setups)?;
    // Dyno targets: one damper's force at the dyno velocities, per setup and axle.
    if !set0_dampers.is_empty() {
        let dir = out.join("dyno");
        std::fs::create_dir_all(&dir)?;
        let factor = crate::orca::setup::AXLE_OVER_DAMPER;
        for s in setups {
            for (axle, d) in dampers(problem, &s.x) {
                let mut text = format!(
                    "# {} {axle} damper: the target force of ONE damper on the dyno = the model's axle force / {factor} (the axle's dampers together)\nstroke velocity [m/s],force [N]\n",
                    s.name
                );
                for v in DYNO_VELOCITIES.iter().rev() {
                    text.push_str(&format!("{},{:.1}\n", -v, d.force(-v) / factor));
                }
                text.push_str("0,0\n");
                for v in DYNO_VELOCITIES {
                    text.push_str(&format!("{v},{:.1}\n", d.force(v) / factor));
                }
                crate::files::write_atomic(
                    &dir.join(format!("{}-{axle}.csv", s.name)),
                    text.as_bytes(),
                )?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn velocity_shares_count_each_sample_once_in_its_band() {
        let shares = velocity_shares(&[-3.0, -0.07, 0.0, 0.01, 0.02, 0.3, 5.0, 2.0]);
        assert_eq!(shares.len(), velocity_bin_labels().len());
        assert_eq!(shares.iter().sum::<f64>(), 100.0);
        let at = |label: &str| {
            shares[velocity_bin_labels()
                .iter()
                .position(|l| l == label)
                .unwrap()]
        };
        assert_eq!(at("< -2"), 12.5);
        assert_eq!(at("-0.1..-0.05"), 12.5);
        assert_eq!(at("0..0.05"), 37.5); // 0, 0.01 and 0.02
        assert_eq!(at("0.25..0.5"), 12.5);
        assert_eq!(at("> 2"), 25.0); // 2 and 5
    }

    #[test]
    fn limits_read_strokes_stops_springs_and_unloaded_tyres() {
        let t: Trace = (
            vec![0.0, 0.002, 0.004, 0.006],
            vec![
                (
                    "suspension.front.stroke".into(),
                    vec![0.0, -0.12, 0.03, 0.0],
                ),
                (
                    "suspension.front.stop_force".into(),
                    vec![0.0, 500.0, 0.0, -20.0],
                ),
                (
                    "suspension.front.spring_force".into(),
                    vec![8000.0, 12000.0, 7000.0, 9000.0],
                ),
                ("tyre.front.Fz".into(), vec![9000.0, 0.0, 0.0, 5000.0]),
            ],
        );
        let l = limits(&t);
        let front: Vec<f64> = l.iter().take(5).map(|x| x.2).collect();
        assert_eq!(front, vec![0.12, 0.03, 0.004, 12.0, 0.004]);
        // An axle the trace lacks reads as nothing reached.
        assert!(l.iter().skip(5).all(|x| x.2 == 0.0), "{l:?}");
    }
}
