//! The setup pages of `optimise`: one page per named setup (adjusters, clicks to dial,
//! damper forces and curves, dyno targets, working ranges, time responses and off-design
//! points against set0) and the printable setup sheet.

use super::*;

pub(super) fn setup_pages(
    out: &Path,
    problem: &FmuProblem,
    title: &str,
    setups: &[NamedSetup],
    simulate: bool,
) -> Result<Vec<String>> {
    let md = &problem.fmu.description;
    let names = problem.variable_names();
    let bounds = problem.bounds();
    let labels = objective_labels(problem);
    let raw_names = problem.raw_names();
    let set0 = &setups[0];
    let set0_dampers = dampers(problem, &set0.x);
    let set0_traces = if simulate {
        traces(problem, &set0.x)
    } else {
        Vec::new()
    };
    let mut pages = Vec::new();
    for s in setups {
        let file = format!("setup-{}.html", s.name);
        let mut page = Page::new(&format!("{title}: setup {}", s.name));
        page.raw(&format!(
            "<nav><a href=\"report.html\">back to the report</a>{}</nav>",
            setups
                .iter()
                .filter(|o| o.name != s.name)
                .map(|o| format!("<a href=\"setup-{0}.html\">{0}</a>", o.name))
                .collect::<String>()
        ));
        page.paragraph(&describe_setup(&s.name, &labels));
        if problem_has_ssp(out) {
            page.raw(&format!(
                "<p>For other tools: <a href=\"ssv/{0}.ssv\">{0}.ssv</a> (an SSP 1.0 parameter set of this setup), and every named setup with the FMU in <a href=\"setups.ssp\">setups.ssp</a>.</p>",
                file_label(&s.name)
            ));
        }
        page.heading("Objectives against set0");
        let mut rows = Vec::new();
        for (k, l) in labels.iter().enumerate() {
            rows.push(vec![
                l.clone(),
                sig4(s.f[k]),
                sig4(set0.f[k]),
                format!("{:+.1} %", (s.f[k] / set0.f[k] - 1.0) * 100.0),
            ]);
        }
        for (k, n) in raw_names.iter().enumerate() {
            let d = md.display_of(column_variable(n));
            rows.push(vec![
                format!("{n}{}", d.bracket()),
                sig4(d.apply(s.raw[k])),
                sig4(d.apply(set0.raw[k])),
                format!("{:+.1} %", (s.raw[k] / set0.raw[k] - 1.0) * 100.0),
            ]);
        }
        page.table(
            &[
                "quantity".into(),
                s.name.clone(),
                "set0".into(),
                "change".into(),
            ],
            &rows,
        );
        constraints_table(&mut page, problem, &s.name, &s.raw, &set0.raw);
        page.heading("Adjusters");
        let flags = on_bounds(&s.x, &bounds);
        let steps = problem.steps();
        let rows: Vec<Vec<String>> = names
            .iter()
            .enumerate()
            .map(|(k, n)| {
                let flag = flags
                    .iter()
                    .find(|(j, _)| *j == k)
                    .map(|(_, b)| format!("on the {b} bound"))
                    .unwrap_or_default();
                // Clicks as whole numbers, every other value to four digits.
                let step = steps.get(k).copied().flatten();
                let shown = |v: f64| crate::web::value_text(v, step);
                let meaning = md
                    .variable(n)
                    .map(|v| crate::web::brief(&v.description).to_string())
                    .unwrap_or_default();
                vec![
                    n.clone(),
                    meaning,
                    shown(s.x[k]),
                    shown(set0.x[k]),
                    format!("{} .. {}", shown(bounds[k].0), shown(bounds[k].1)),
                    flag,
                ]
            })
            .collect();
        page.table(
            &[
                "variable".into(),
                "meaning".into(),
                s.name.clone(),
                "set0".into(),
                "range".into(),
                "bound".into(),
            ],
            &rows,
        );
        if !flags.is_empty() {
            page.paragraph(&format!(
                "{} of {} adjusters sit on a bound of the search: the optimum may lie beyond the range searched.",
                flags.len(),
                names.len()
            ));
        }
        let mine = dampers(problem, &s.x);
        click_tables(&mut page, &s.name, &mine, &set0_dampers);
        for axle in AXLES {
            if let Some(t) = problem
                .text_value(0, &format!("damper.{axle}.table"))
                .filter(|t| !t.is_empty())
            {
                page.paragraph(&format!("The {axle} dampers follow the measured curve {t}, its low-speed part scaled by d1 (compression) and d3 (rebound), its part beyond the knee velocities by d2 and d4, as the model scales it; the forces below are that scaled curve."));
            }
        }
        for (axle, d) in &mine {
            if let AxleDampers::Clicked { setting, .. } = d {
                let map = problem
                    .text_value(0, &format!("damper.{axle}.clicks"))
                    .unwrap_or_default();
                page.paragraph(&format!("The {axle} dampers follow the click map {map} at {}, scaled by d1..d4 as a measured curve is; the forces below are that curve.", orca_car_data::clicks::describe(setting)));
            }
        }
        if !mine.is_empty() && mine.len() == set0_dampers.len() {
            page.heading("Damper forces");
            page.paragraph("Backbone force of each axle's dampers together (the model's per-axle value; divide by the dampers per axle for one damper on the dyno), compression negative, rebound positive.");
            page.raw("<div class=\"row\">");
            for ((axle, d), (_, d0)) in mine.iter().zip(&set0_dampers) {
                let (header, rows) = dyno_rows(&s.name, d, d0, &DYNO_VELOCITIES);
                page.raw("<div>");
                page.subheading(&format!("{axle} axle"));
                page.table(&header, &rows);
                page.raw("</div>");
            }
            page.raw("</div>");
            page.raw("<div class=\"row\">");
            for ((axle, d), (_, d0)) in mine.iter().zip(&set0_dampers) {
                let curve = |d: &AxleDampers| -> Vec<(f64, f64)> {
                    (-60..=60)
                        .map(|k| {
                            let v = f64::from(k) * 0.05;
                            (v, d.force(v) * 1e-3)
                        })
                        .collect()
                };
                let mut series = vec![(s.name.clone(), setup_colour(&s.name), false, curve(d))];
                if s.name != "set0" {
                    series.push(("set0".into(), setup_colour("set0"), true, curve(d0)));
                }
                page.raw("<div>");
                page.plot(&line_plot(
                    &format!("{axle} dampers: force-velocity backbone"),
                    "stroke velocity [m/s] (rebound positive)",
                    "force [kN]",
                    series,
                ));
                page.raw("</div>");
            }
            page.raw("</div>");
        }
        if simulate && s.name != "set0" {
            let curves = off_design(problem, &s.x, &set0.x);
            if !curves.is_empty() {
                page.heading("Off the design point: vehicle speed");
                page.paragraph(&format!("Each objective of {} relative to set0 at the same speed, over +-20 % of the scenario's speed (set0 is 1 at every speed; below 1 is better). orca-opt robustness sweeps any other setting.", s.name));
            }
            page.raw("<div class=\"row\">");
            for (scenario, speeds, names, w) in &curves {
                for (k, name) in names.iter().enumerate() {
                    let pts: Vec<(f64, f64)> =
                        speeds.iter().zip(w).map(|(v, w)| (*v, w[k])).collect();
                    let flat: Vec<(f64, f64)> = speeds.iter().map(|v| (*v, 1.0)).collect();
                    page.raw("<div>");
                    page.plot(&line_plot(
                        &format!("{name} against speed: scenario {scenario}"),
                        "vehicle.v0 [m/s]",
                        &format!("{name} / set0's"),
                        vec![
                            (s.name.clone(), setup_colour(&s.name), false, pts),
                            ("set0".into(), setup_colour("set0"), true, flat),
                        ],
                    ));
                    page.raw("</div>");
                }
            }
            page.raw("</div>");
        }
        if simulate {
            let mine = if s.name == "set0" {
                set0_traces.clone()
            } else {
                traces(problem, &s.x)
            };
            for (k, sc) in problem.spec.scenario.iter().enumerate() {
                page.heading(&format!("Time responses: scenario {}", sc.name));
                match (&mine[k], &set0_traces[k]) {
                    (Ok(a), Ok(b)) => {
                        let mut runs = vec![(s.name.as_str(), a)];
                        if s.name != "set0" {
                            runs.push(("set0", b));
                        }
                        response_figures(&mut page, md, &runs);
                        page.heading(&format!(
                            "Working range and limits: scenario {} (sampled every {} ms)",
                            sc.name,
                            sig4(a.0.get(1).map_or(0.0, |t1| (t1 - a.0[0]) * 1e3))
                        ));
                        working_range(&mut page, &s.name, a, b);
                    }
                    (Err(e), _) | (_, Err(e)) => {
                        page.paragraph(&format!("The time responses could not be simulated: {e}"));
                    }
                }
            }
        } else {
            page.paragraph("Time responses are simulated after the run only when the FMU runs in this process (the bundled FMU, or --no-isolate): a third-party FMU is kept in worker processes. Simulate this setup with orca-opt simulate --design.");
        }
        page.write(out, &file)?;
        pages.push(file);
    }
    Ok(pages)
}

pub(super) fn describe_setup(name: &str, labels: &[String]) -> String {
    match name {
        "set0" => "set0: the baseline setup every objective is normalised by (w = 1).".into(),
        "knee" => "knee: the best compromise, the design nearest the ideal point with each objective scaled to its range over the front.".into(),
        n => {
            let k: usize = n.trim_start_matches("set").parse().unwrap_or(1);
            format!(
                "{n}: the best {} among the designs no worse than set0 in every other objective (each other w <= 1).",
                labels.get(k - 1).cloned().unwrap_or_default()
            )
        }
    }
}

/// Stroke velocities of the click tables and the setup sheet [m/s].
const CLICK_VELOCITIES: [f64; 3] = [0.1, 0.5, 1.0];

/// The adjusters of a click map as the mechanic knows them.
const ADJUSTER_TEXT: [&str; 4] = [
    "LSC (low-speed compression)",
    "HSC (high-speed compression)",
    "LSR (low-speed rebound)",
    "HSR (high-speed rebound)",
];

/// A change of clicks against set0 as the mechanic turns it (clicks count from closed).
pub(super) fn click_change(c: i32, c0: i32) -> String {
    match c - c0 {
        0 => "0 (as set0)".into(),
        d if d > 0 => format!("+{d} (open {d})"),
        d => format!("{d} (close {})", -d),
    }
}

/// One axle with a click map: the axle, its setting, set0's setting, and the dampers of the
/// setup and of set0.
type ClickedAxle<'a> = (
    &'static str,
    [i32; 4],
    [i32; 4],
    &'a AxleDampers,
    &'a AxleDampers,
);

/// The axles whose dampers come from a click map.
pub(super) fn clicked<'a>(
    mine: &'a [(&'static str, AxleDampers)],
    set0: &'a [(&'static str, AxleDampers)],
) -> Vec<ClickedAxle<'a>> {
    mine.iter()
        .zip(set0)
        .filter_map(|((axle, d), (_, d0))| {
            let (s, _) = d.clicks()?;
            let (s0, _) = d0.clicks()?;
            Some((*axle, s, s0, d, d0))
        })
        .collect()
}

/// Per axle with a click map: what to dial against set0, and the forces at
/// [`CLICK_VELOCITIES`] that result.
pub(super) fn click_tables(
    page: &mut Page,
    name: &str,
    mine: &[(&'static str, AxleDampers)],
    set0: &[(&'static str, AxleDampers)],
) {
    let axles = clicked(mine, set0);
    if axles.is_empty() {
        return;
    }
    page.heading("Clicks");
    page.paragraph("Clicks from closed of each adjuster, against set0 (the map's reference setting unless the problem says otherwise), and the force of the axle's dampers together that results, compression negative.");
    page.raw("<div class=\"row\">");
    for (axle, s, s0, d, d0) in axles {
        page.raw("<div>");
        page.subheading(&format!("{axle} axle"));
        let rows: Vec<Vec<String>> = (0..4)
            .map(|k| {
                vec![
                    ADJUSTER_TEXT[k].to_string(),
                    s[k].to_string(),
                    s0[k].to_string(),
                    click_change(s[k], s0[k]),
                ]
            })
            .collect();
        page.table(
            &[
                "adjuster".into(),
                format!("{name} [clicks]"),
                "set0 [clicks]".into(),
                "change".into(),
            ],
            &rows,
        );
        let (header, rows) = dyno_rows(name, d, d0, &CLICK_VELOCITIES);
        page.table(&header, &rows);
        page.raw("</div>");
    }
    page.raw("</div>");
}

/// Whether the run folder holds the named setups' SSP archive (written before the pages).
pub(super) fn problem_has_ssp(out: &Path) -> bool {
    out.join("setups.ssp").is_file()
}

/// `setup-sheet.html`: one printable A4 page per named setup with what to dial per axle,
/// the forces that result and the expected effect against set0.
pub(super) fn write_setup_sheet(
    out: &Path,
    problem: &FmuProblem,
    title: &str,
    setups: &[NamedSetup],
) -> Result<bool> {
    let set0_dampers = dampers(problem, &setups[0].x);
    let labels = objective_labels(problem);
    let mut body = String::new();
    for s in setups {
        let mine = dampers(problem, &s.x);
        let axles = clicked(&mine, &set0_dampers);
        if axles.is_empty() {
            return Ok(false);
        }
        body += &format!(
            "<section class=\"sheet\" data-setup=\"{n}\"><header><h1>Setup {n}</h1><p class=\"what\">{what}</p><p class=\"title\">{t}</p></header>\n",
            n = esc(&s.name),
            what = esc(&describe_setup(&s.name, &labels)),
            t = esc(title)
        );
        body += "<div class=\"axles\">";
        for (axle, c, c0, d, d0) in &axles {
            body += &format!("<div class=\"axle\"><h2>{} axle: dial</h2><table class=\"dial\"><tr><th>adjuster</th><th>clicks from closed</th><th>change against set0</th><th>done</th></tr>", esc(axle));
            for k in 0..4 {
                body += &format!(
                    "<tr><td>{}</td><td class=\"clicks\" data-adjuster=\"{axle}.{}\">{}</td><td>{}</td><td class=\"tick\">&#9744;</td></tr>",
                    ADJUSTER_TEXT[k],
                    orca_car_data::clicks::ADJUSTERS[k],
                    c[k],
                    esc(&click_change(c[k], c0[k]))
                );
            }
            body += "</table><table><tr><th>m/s</th><th>compression [N]</th><th>set0</th><th>rebound [N]</th><th>set0</th></tr>";
            for v in CLICK_VELOCITIES {
                body += &format!(
                    "<tr><td>{v}</td><td>{:.0}</td><td>{:.0}</td><td>{:.0}</td><td>{:.0}</td></tr>",
                    d.force(-v),
                    d0.force(-v),
                    d.force(v),
                    d0.force(v)
                );
            }
            body += "</table></div>";
        }
        body += "</div><h2>Expected effect against set0</h2><table><tr><th>objective</th><th>this setup</th><th>set0</th><th>change</th></tr>";
        for (k, l) in labels.iter().enumerate() {
            let set0 = setups[0].f[k];
            body += &format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:+.1} %</td></tr>",
                esc(l),
                sig4(s.f[k]),
                sig4(set0),
                (s.f[k] / set0 - 1.0) * 100.0
            );
        }
        body += "</table><p class=\"note\">Forces: the axle's dampers together (divide by the dampers per axle for one damper on the dyno). Lower objectives are better. Written by orca-opt optimise.</p></section>\n";
    }
    let html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>{t}: setup sheet</title>\n<style>{SHEET_STYLE}</style></head>\n<body>\n{body}<script>document.documentElement.dataset.scripts = \"done\";</script>\n</body></html>\n",
        t = esc(title)
    );
    crate::files::write_atomic(&out.join("setup-sheet.html"), html.as_bytes())?;
    Ok(true)
}

/// The setup sheet's style: one A4 page per setup when printed.
const SHEET_STYLE: &str = "@page { size: A4; margin: 14mm; }
body { font-family: sans-serif; color: #111; margin: 0; }
.sheet { width: 182mm; min-height: 260mm; margin: 0 auto 10mm; padding: 0; box-sizing: border-box; }
@media screen { .sheet { border: 1px solid #bbb; padding: 8mm; margin-top: 8mm; } }
@media print { .sheet { break-after: page; page-break-after: always; min-height: 0; } .sheet:last-child { break-after: auto; page-break-after: auto; } }
h1 { font-size: 20pt; margin: 0 0 2mm; } h2 { font-size: 13pt; margin: 5mm 0 2mm; }
.what, .title { margin: 0 0 1mm; font-size: 10pt; } .note { font-size: 8.5pt; color: #444; }
.axles { display: flex; gap: 6mm; } .axle { flex: 1; }
table { border-collapse: collapse; margin-bottom: 3mm; font-size: 10pt; width: 100%; }
th, td { border: 1px solid #888; padding: 1.2mm 2mm; text-align: left; }
td.clicks { font-size: 16pt; font-weight: bold; text-align: center; } td.tick { text-align: center; font-size: 14pt; }";
