//! The offline report of `orca-opt fit`: parameters with their intervals and what the logs
//! do not determine, correlations, the residual per channel before and after, and each
//! channel logged against the model at the start values and at the fit.

use super::*;

/// The most points of a plotted series.
const PLOTTED_POINTS: usize = 4000;

#[allow(clippy::too_many_arguments)]
pub(super) fn write_report(
    out: &Path,
    file: &FitFile,
    logs: &[Log],
    names: &[String],
    x: &[f64],
    start: &[f64],
    stats: &fit::FitStatistics,
    flags: &[Option<String>],
    traces: &[Arc<Vec<Trace>>],
    p: usize,
) -> Result<()> {
    let title = file.title.clone().unwrap_or_else(|| "parameter fit".into());
    let mut page = Page::new(&format!("{title}: fit to logged runs"));
    page.paragraph("Each parameter fitted to the logged channels (bounded Levenberg-Marquardt from the start values and space-filling starts), with its approximate 95 % interval from the Jacobian at the optimum and the residual variance. A parameter is flagged when its interval is wider than its bounds or it correlates above 0.95 with another: the logs do not tell it apart.");
    page.heading("Parameters");
    let rows: Vec<Vec<String>> = names
        .iter()
        .enumerate()
        .map(|(k, n)| {
            vec![
                n.clone(),
                sig4(x[k]),
                format!("{} .. {}", sig4(stats.ci95[k].0), sig4(stats.ci95[k].1)),
                sig4(start[k]),
                if k < p {
                    flags[k]
                        .as_ref()
                        .map_or("yes".to_string(), |w| format!("NO: {w}"))
                } else {
                    "(time shift)".into()
                },
            ]
        })
        .collect();
    page.table(
        &[
            "parameter".into(),
            "fitted".into(),
            "95 % interval".into(),
            "start".into(),
            "determined".into(),
        ],
        &rows,
    );
    page.heading("Correlation of the estimates");
    let z: Vec<Vec<f64>> = stats
        .correlation
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| if v.is_finite() { *v } else { 0.0 })
                .collect()
        })
        .collect();
    let mut heat = plotly::Plot::new();
    heat.add_trace(
        plotly::HeatMap::new(names.to_vec(), names.to_vec(), z)
            .zmin(-1.0)
            .zmax(1.0)
            .color_scale(plotly::common::ColorScale::Palette(
                plotly::common::ColorScalePalette::RdBu,
            )),
    );
    heat.set_layout(
        plotly::Layout::new()
            .title(plotly::common::Title::with_text("correlation"))
            .height(420),
    );
    page.plot(&heat);
    let traces_start = Some(traces[0].clone());
    let traces_fit = Some(traces[1].clone());
    for (l, log) in logs.iter().enumerate() {
        page.heading(&format!("Log {}", esc(&log.name)));
        let shift_fit = log.shift.map_or(0.0, |k| x[p + k]);
        let shift_start = log.shift.map_or(0.0, |k| start[p + k]);
        page.raw("<div class=\"row\">");
        for c in &log.channels {
            let logged: Vec<(f64, f64)> = log
                .times
                .iter()
                .zip(&c.values)
                .map(|(t, v)| (*t, *v))
                .collect();
            let mut series: Vec<LineSeries> =
                vec![("logged".into(), "#444444".into(), false, logged.clone())];
            let mut residual = Vec::new();
            for (label, colour, traces, shift) in [
                ("start", "#1f77b4", &traces_start, shift_start),
                ("fitted", "#d62728", &traces_fit, shift_fit),
            ] {
                if let Some(tr) = traces {
                    let (t, s) = &tr[l];
                    if let Some((_, y)) = s.iter().find(|(n, _)| *n == c.spec.output) {
                        let pts: Vec<(f64, f64)> = log
                            .times
                            .iter()
                            .map(|tk| (*tk, interpolate(t, y, tk + shift)))
                            .collect();
                        if label == "fitted" {
                            residual = pts
                                .iter()
                                .zip(&logged)
                                .map(|(a, b)| (a.0, a.1 - b.1))
                                .collect();
                        }
                        series.push((label.into(), colour.into(), label == "start", pts));
                    }
                }
            }
            // A long log is drawn decimated (its peaks kept); the fit used every sample.
            let series = series
                .into_iter()
                .map(|(n, c, d, pts)| (n, c, d, decimate(pts, PLOTTED_POINTS)))
                .collect();
            let residual = decimate(residual, PLOTTED_POINTS);
            page.raw("<div>");
            page.plot(&line_plot(
                &format!("{} ({})", c.spec.column, c.spec.output),
                "log time [s]",
                &c.spec.output,
                series,
            ));
            page.plot(&line_plot(
                &format!("residual {}: fitted - logged", c.spec.column),
                "log time [s]",
                &c.spec.output,
                vec![("residual".into(), "#d62728".into(), false, residual)],
            ));
            page.raw("</div>");
        }
        page.raw("</div>");
    }
    page.write(out, "report.html")
}
