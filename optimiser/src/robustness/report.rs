//! The offline report of a robustness study: each objective against the swept settings, the
//! distributions over the Monte Carlo samples, and the summary table.

use super::dim_label;
use crate::problem::spec::{self, ProblemSpec};
use crate::report;
use crate::robust::OverSamples;
use crate::web::Page;
use anyhow::Result;
use serde_json::{json, Value};
use std::path::Path;

#[allow(clippy::too_many_arguments)]
pub(super) fn write_report(
    out: &Path,
    spec: &ProblemSpec,
    dims: &[spec::Dimension],
    n_vary: usize,
    set: &[Vec<f64>],
    designs: &[(String, Vec<f64>)],
    objectives: &[String],
    w_of: &[Vec<Vec<f64>>],
    summary_rows: &[Vec<String>],
) -> Result<()> {
    let title = format!(
        "Robustness: {}",
        spec.title
            .clone()
            .unwrap_or_else(|| "designs off their design point".into())
    );
    let mut page = Page::new(&title);
    let varied: Vec<String> = dims.iter().map(dim_label).collect();
    page.paragraph(&format!(
        "{} design(s) against set0 at {} sample(s) of {}. Every value is relative to set0 at the same sample (1 = as set0, below 1 better). The samples, values and objectives are in robustness.csv.",
        designs.len() - 1,
        set.len(),
        varied.join(", ")
    ));
    page.heading("Summary");
    page.table(
        &[
            "design",
            "objective",
            "mean",
            "10 %",
            "90 %",
            "worst",
            "worst at",
            "<= 1 (as good as set0)",
        ]
        .map(String::from),
        summary_rows,
    );
    let colour = |label: &str, k: usize| report::css_colour(label, k);
    let sweep_only = n_vary > 0 && n_vary == dims.len();
    if n_vary > 0 {
        page.heading(&format!("Against {}", varied[0]));
        if !sweep_only {
            page.paragraph(
                "Each point is the mean over the Monte Carlo samples at that sweep value.",
            );
        }
        // Points of the first swept setting; other sweeps and the Monte Carlo samples are
        // averaged over (a line per design).
        let mut xs: Vec<f64> = set.iter().map(|s| s[0]).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        for (k, name) in objectives.iter().enumerate() {
            let mut traces = Vec::new();
            for (d, (label, _)) in designs.iter().enumerate() {
                let ys: Vec<f64> = xs
                    .iter()
                    .map(|x| {
                        let v: Vec<f64> = set
                            .iter()
                            .zip(&w_of[d])
                            .filter(|(s, _)| s[0] == *x)
                            .map(|(_, w)| w[k])
                            .collect();
                        OverSamples::Mean.apply(&v)
                    })
                    .collect();
                traces.push(json!({
                    "type": "scatter", "mode": "lines+markers", "name": label,
                    "x": xs, "y": ys.iter().map(|y| if y.is_finite() { json!(y) } else { json!(null) }).collect::<Vec<_>>(),
                    "line": { "color": colour(label, d), "dash": if label == "set0" { "dash" } else { "solid" } },
                }));
            }
            page.subheading(&format!("{name} relative to set0"));
            page.figure(
                &json!(traces),
                &json!({
                    "xaxis": { "title": { "text": varied[0] } },
                    "yaxis": { "title": { "text": format!("{name} / set0's") } },
                    "margin": { "t": 30 }, "height": 380,
                }),
            );
        }
    }
    if !sweep_only {
        page.heading("Distributions over the samples");
        for (k, name) in objectives.iter().enumerate() {
            // Each design's finite values of this objective, with its label and colour.
            let per_design: Vec<(&String, Vec<f64>, Value)> = designs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(d, (label, _))| {
                    let values = w_of[d].iter().map(|w| w[k]).filter(|v| v.is_finite());
                    (
                        label,
                        values.collect(),
                        json!({ "color": colour(label, d) }),
                    )
                })
                .collect();
            let boxes: Vec<Value> = per_design
                .iter()
                .map(|(label, y, marker)| {
                    json!({ "type": "box", "name": label, "boxpoints": "all", "jitter": 0.4, "y": y, "marker": marker })
                })
                .collect();
            page.subheading(&format!("{name} relative to set0"));
            // set0's level (1) as a dotted line, where it lies near the values: a line far
            // from them would stretch the axis and squash the boxes into a line.
            let (lo, hi) = per_design
                .iter()
                .flat_map(|(_, y, _)| y.iter().copied())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            let spread = (hi - lo).max(1e-12);
            let near = lo.is_finite() && 1.0 >= lo - spread && 1.0 <= hi + spread;
            let shapes = if near {
                json!([{ "type": "line", "xref": "paper", "x0": 0, "x1": 1, "y0": 1, "y1": 1, "line": { "dash": "dot", "color": "#888" } }])
            } else {
                json!([])
            };
            let axis = if near {
                format!("{name} / set0's")
            } else {
                format!(
                    "{name} / set0's (set0's 1 is {} the values)",
                    if 1.0 > hi { "above" } else { "below" }
                )
            };
            page.figure(
                &json!(boxes),
                &json!({
                    "yaxis": { "title": { "text": axis } },
                    "shapes": shapes,
                    "margin": { "t": 30 }, "height": 360, "showlegend": false,
                }),
            );
            let hists: Vec<Value> = per_design
                .iter()
                .map(|(label, x, marker)| {
                    json!({ "type": "histogram", "name": label, "opacity": 0.6, "x": x, "marker": marker })
                })
                .collect();
            page.figure(
                &json!(hists),
                &json!({
                    "barmode": "overlay",
                    "xaxis": { "title": { "text": format!("{name} / set0's") } },
                    "yaxis": { "title": { "text": "samples" } },
                    "margin": { "t": 30 }, "height": 320,
                }),
            );
        }
    }
    page.write(out, "report.html")
}
