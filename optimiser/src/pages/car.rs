//! What the ORCA car's outputs mean on a setup page: its dampers (backbone or measured
//! table, click maps), where they work (stroke-velocity bands), the limits a setup reaches
//! (strokes, stops, springs, unloaded tyres) and the dyno's target forces. The rest of the
//! report is generic over the problem's objectives and outputs.

use super::*;

/// The damper backbone of each axle the FMU has, for design `x` (scenario 0's settings);
/// none when a measured damper table replaces the parametric backbone (the setup page then
/// points to the table).
pub(super) fn dampers(problem: &FmuProblem, x: &[f64]) -> Vec<(&'static str, AxleDampers)> {
    AXLES
        .iter()
        .filter_map(|a| {
            let table = problem.text_value(0, &format!("damper.{a}.table"));
            let clicks = problem.text_value(0, &format!("damper.{a}.clicks"));
            AxleDampers::with_clicks(
                a,
                |n| problem.parameter_value(x, 0, n),
                table.as_deref(),
                clicks.as_deref(),
            )
            .map(|d| (*a, d))
        })
        .collect()
}

/// Edges of the stroke-velocity histogram's bins [m/s] (compression negative); the outer
/// bins take everything beyond.
pub(super) const VELOCITY_BINS: [f64; 13] = [
    -2.0, -1.0, -0.5, -0.25, -0.1, -0.05, 0.0, 0.05, 0.1, 0.25, 0.5, 1.0, 2.0,
];

/// The share of samples [%] in each velocity bin: below the first edge, between edges,
/// above the last.
pub(super) fn velocity_shares(v: &[f64]) -> Vec<f64> {
    let mut counts = vec![0usize; VELOCITY_BINS.len() + 1];
    for x in v.iter().filter(|x| x.is_finite()) {
        counts[VELOCITY_BINS.partition_point(|e| e <= x)] += 1;
    }
    let n = v.len().max(1) as f64;
    counts.iter().map(|c| 100.0 * *c as f64 / n).collect()
}

/// The labels of the histogram's bins.
pub(super) fn velocity_bin_labels() -> Vec<String> {
    let e = VELOCITY_BINS;
    let mut out = vec![format!("< {}", e[0])];
    out.extend(e.windows(2).map(|w| format!("{}..{}", w[0], w[1])));
    out.push(format!("> {}", e[e.len() - 1]));
    out
}

/// One series of a trace by output name.
pub(super) fn series<'a>(t: &'a Trace, name: &str) -> Option<&'a [f64]> {
    t.1.iter()
        .find(|(n, _)| n == name)
        .map(|(_, v)| v.as_slice())
}

/// The limits a setup reaches in one scenario, per axle: (quantity, unit, value).
pub(super) fn limits(t: &Trace) -> Vec<(String, &'static str, f64)> {
    let dt = if t.0.len() > 1 { t.0[1] - t.0[0] } else { 0.0 };
    let mut out = Vec::new();
    for axle in ["front", "rear"] {
        let get = |what: &str| series(t, what).unwrap_or(&[]);
        let stroke = get(&format!("suspension.{axle}.stroke"));
        let stop = get(&format!("suspension.{axle}.stop_force"));
        let spring = get(&format!("suspension.{axle}.spring_force"));
        let fz = get(&format!("tyre.{axle}.Fz"));
        let min = stroke.iter().copied().fold(f64::INFINITY, f64::min);
        let max = stroke.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        out.push((format!("{axle}: largest compression"), "m", (-min).max(0.0)));
        out.push((format!("{axle}: largest extension"), "m", max.max(0.0)));
        out.push((
            format!("{axle}: time on the bump or rebound stop"),
            "s",
            stop.iter().filter(|f| f.abs() > 0.0).count() as f64 * dt,
        ));
        out.push((
            format!("{axle}: largest coil-spring force"),
            "kN",
            spring.iter().map(|f| f.abs()).fold(0.0, f64::max) * 1e-3,
        ));
        out.push((
            format!("{axle}: time with the tyre unloaded (F_z = 0)"),
            "s",
            fz.iter().filter(|f| **f <= 0.0).count() as f64 * dt,
        ));
    }
    out
}

/// The stroke-velocity histogram and the limits table of one setup against set0 in one
/// scenario.
pub(super) fn working_range(page: &mut Page, name: &str, mine: &Trace, set0: &Trace) {
    page.raw("<div class=\"row\">");
    for axle in ["front", "rear"] {
        let out = format!("suspension.{axle}.velocity");
        let labels = velocity_bin_labels();
        let mut plot = Plot::new();
        let mut runs = vec![(name, mine)];
        if name != "set0" {
            runs.push(("set0", set0));
        }
        for (label, t) in runs {
            let shares = velocity_shares(series(t, &out).unwrap_or(&[]));
            plot.add_trace(
                plotly::Bar::new(labels.clone(), shares)
                    .name(label)
                    .marker(plotly::common::Marker::new().color(setup_colour(label))),
            );
        }
        plot.set_layout(
            Layout::new()
                .title(Title::with_text(format!(
                    "{axle} dampers: where they work (share of time per stroke-velocity band)"
                )))
                .height(380)
                .x_axis(Axis::new().title(Title::with_text(
                    "stroke velocity [m/s] (compression negative)",
                )))
                .y_axis(Axis::new().title(Title::with_text("time [%]"))),
        );
        page.raw("<div>");
        page.plot(&plot);
        page.raw("</div>");
    }
    page.raw("</div>");
    let (a, b) = (limits(mine), limits(set0));
    let rows: Vec<Vec<String>> = a
        .iter()
        .zip(&b)
        .map(|((q, unit, v), (_, _, v0))| {
            vec![
                format!("{q} [{unit}]"),
                sig4(*v),
                sig4(*v0),
                if *v0 != 0.0 {
                    format!("{:+.1} %", 100.0 * (v - v0) / v0.abs())
                } else {
                    "-".into()
                },
            ]
        })
        .collect();
    page.table(
        &[
            "limit".into(),
            name.to_string(),
            "set0".into(),
            "change".into(),
        ],
        &rows,
    );
}

/// One axle's damper force at `velocities`, compression (negative) and rebound, for
/// the setup and set0 [N, axle total].
pub(super) fn dyno_rows(
    name: &str,
    d: &AxleDampers,
    d0: &AxleDampers,
    velocities: &[f64],
) -> (Vec<String>, Vec<Vec<String>>) {
    let header = vec![
        "stroke velocity [m/s]".to_string(),
        format!("compression {name} [N]"),
        "compression set0 [N]".to_string(),
        format!("rebound {name} [N]"),
        "rebound set0 [N]".to_string(),
    ];
    let rows = velocities
        .iter()
        .map(|&v| {
            vec![
                format!("{v}"),
                format!("{:.0}", d.force(-v)),
                format!("{:.0}", d0.force(-v)),
                format!("{:.0}", d.force(v)),
                format!("{:.0}", d0.force(v)),
            ]
        })
        .collect();
    (header, rows)
}
