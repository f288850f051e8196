//! Plots as SVG and PNG with plotters. Text is rendered with a font compiled into the
//! binary (Ubuntu Light from epaint_default_fonts), so no system font package is needed.

use crate::report::{colour_of, setup_of};
use anyhow::{anyhow, Result};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

/// One labelled data series.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// The time-response plots of `simulate`: file stem, title, y label, outputs, scale.
pub const TIME_PLOTS: [(&str, &str, &str, &[&str], f64); 5] = [
    (
        "pitch",
        "body pitch (positive nose down)",
        "pitch [deg]",
        &["body.pitch"],
        180.0 / std::f64::consts::PI,
    ),
    (
        "seat_acceleration",
        "driver seat vertical acceleration",
        "a_z [g]",
        &["seat.az"],
        1.0 / 9.81,
    ),
    (
        "strokes",
        "suspension strokes (negative in compression)",
        "stroke [m]",
        &["suspension.front.stroke", "suspension.rear.stroke"],
        1.0,
    ),
    (
        "stroke_velocities",
        "suspension stroke velocities",
        "velocity [m/s]",
        &["suspension.front.velocity", "suspension.rear.velocity"],
        1.0,
    ),
    (
        "normal_loads",
        "tyre normal loads",
        "F_z [kN]",
        &["tyre.front.Fz", "tyre.rear.Fz"],
        1e-3,
    ),
];

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

fn range(series: &[Series], axis: usize) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in series {
        for p in &s.points {
            let v = if axis == 0 { p.0 } else { p.1 };
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
    points: bool,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (x0, x1) = range(series, 0);
    let (y0, y1) = range(series, 1);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| anyhow!("plot: {e}"))?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| anyhow!("plot: {e}"))?;
    let mut unnamed = 0;
    let mut seen: Vec<&str> = Vec::new();
    for s in series {
        let setup = setup_of(&s.label);
        let (r, g, b) = colour_of(&s.label, unnamed);
        if setup.is_none() {
            unnamed += 1;
        }
        let colour = RGBColor(r, g, b);
        // A second series of one setup in a chart (rear after front) is dashed.
        let dashed = setup.is_some_and(|n| seen.contains(&n));
        seen.extend(setup);
        let finite: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let single = finite.len() <= 3;
        let drawn = if points || single {
            let size = if single { 6 } else { 3 };
            chart
                .draw_series(
                    finite
                        .iter()
                        .map(|&p| Circle::new(p, size, colour.filled())),
                )
                .map_err(|e| anyhow!("plot: {e}"))?
        } else {
            if dashed {
                chart
                    .draw_series(DashedLineSeries::new(finite, 8, 5, colour.stroke_width(2)))
                    .map_err(|e| anyhow!("plot: {e}"))?
            } else {
                chart
                    .draw_series(LineSeries::new(finite, colour.stroke_width(2)))
                    .map_err(|e| anyhow!("plot: {e}"))?
            }
        };
        drawn.label(s.label.clone()).legend(legend_box(colour));
    }
    draw_legend(&mut chart)
}

/// A series' legend mark: a filled box of its colour.
fn legend_box(colour: RGBColor) -> impl Fn((i32, i32)) -> Rectangle<(i32, i32)> {
    move |(x, y)| Rectangle::new([(x, y - 4), (x + 14, y + 4)], colour.filled())
}

/// Draws the legend of a chart's labelled series, in one style for every figure.
fn draw_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(|e| anyhow!("plot: {e}"))?;
    Ok(())
}

/// One chart of a figure.
struct Panel<'a> {
    title: &'a str,
    xlabel: &'a str,
    ylabel: &'a str,
    series: &'a [Series],
    points: bool,
}

/// Draws the panels, stacked, on one backend and writes the file.
fn draw_panels<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    panels: &[Panel],
    path: &Path,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("plot: {e}"))?;
    // Scatter matrices go in rows of three; everything else is stacked.
    let cols = if panels.len() > 1 && panels.iter().all(|p| p.points) {
        panels.len().min(3)
    } else {
        1
    };
    let rows = panels.len().div_ceil(cols).max(1);
    let areas = root.split_evenly((rows, cols));
    for (area, p) in areas.iter().zip(panels) {
        draw(area, p.title, p.xlabel, p.ylabel, p.series, p.points)?;
    }
    root.present()
        .map_err(|e| anyhow!("writing {}: {e}", path.display()))
}

/// Writes the figure as `stem`.svg and `stem`.png.
fn render(stem: &Path, size: (u32, u32), panels: &[Panel]) -> Result<()> {
    register_font();
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    draw_panels(
        SVGBackend::new(&svg, size).into_drawing_area(),
        panels,
        &svg,
    )?;
    draw_panels(
        BitMapBackend::new(&png, size).into_drawing_area(),
        panels,
        &png,
    )
}

/// What a one-panel chart draws its series as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Chart {
    /// Lines (time series, convergence).
    Lines,
    /// Points (Pareto fronts).
    Scatter,
}

/// A one-panel chart written to `stem`.svg and `stem`.png.
pub fn chart(
    stem: &Path,
    kind: Chart,
    (title, xlabel, ylabel): (&str, &str, &str),
    series: &[Series],
) -> Result<()> {
    let points = kind == Chart::Scatter;
    let size = if points { (700, 550) } else { (800, 450) };
    let panel = Panel {
        title,
        xlabel,
        ylabel,
        series,
        points,
    };
    render(stem, size, &[panel])
}

/// Stacked line charts sharing the x label; the title goes on the first.
pub fn panels(
    stem: &Path,
    title: &str,
    xlabel: &str,
    panels: &[(String, Vec<Series>)],
) -> Result<()> {
    let list: Vec<Panel> = panels
        .iter()
        .enumerate()
        .map(|(k, (ylabel, series))| Panel {
            title: if k == 0 { title } else { "" },
            xlabel,
            ylabel,
            series,
            points: false,
        })
        .collect();
    render(stem, (800, 300 * panels.len().max(1) as u32), &list)
}

/// Pairwise scatter plots of every two objectives (a scatter matrix's upper triangle), for
/// fronts of more than two objectives: `series` holds labelled sets of objective vectors.
pub fn scatter_matrix(
    stem: &Path,
    title: &str,
    names: &[String],
    series: &[(String, Vec<Vec<f64>>)],
) -> Result<()> {
    let mut pairs = Vec::new();
    for i in 0..names.len() {
        for j in i + 1..names.len() {
            let s: Vec<Series> = series
                .iter()
                .map(|(label, pts)| Series {
                    label: label.clone(),
                    points: pts.iter().map(|p| (p[i], p[j])).collect(),
                })
                .collect();
            pairs.push((i, j, s));
        }
    }
    // Short panel titles (the report's heading carries the problem's title); `title` goes
    // first when it is short enough to fit a panel.
    let titles: Vec<String> = pairs
        .iter()
        .enumerate()
        .map(|(k, (i, j, _))| {
            if k == 0 && title.len() <= 24 {
                format!("{title}: {} vs {}", names[*j], names[*i])
            } else {
                format!("{} vs {}", names[*j], names[*i])
            }
        })
        .collect();
    let list: Vec<Panel> = pairs
        .iter()
        .zip(&titles)
        .map(|((i, j, s), t)| Panel {
            title: t,
            xlabel: &names[*i],
            ylabel: &names[*j],
            series: s,
            points: true,
        })
        .collect();
    let cols = if list.len() >= 3 {
        3
    } else {
        list.len().max(1)
    };
    let rows = list.len().div_ceil(cols).max(1) as u32;
    render(stem, (420 * cols as u32, 380 * rows), &list)
}

/// Parallel coordinates: one polyline per design across `axes`, each axis scaled to the
/// range of its values ([min, max] printed under it); `highlight` designs are drawn thick
/// and labelled.
pub fn parallel(
    stem: &Path,
    title: &str,
    axes: &[String],
    designs: &[Vec<f64>],
    highlight: &[(String, Vec<f64>)],
) -> Result<()> {
    let m = axes.len();
    let all = designs.iter().chain(highlight.iter().map(|(_, v)| v));
    let mut lo = vec![f64::INFINITY; m];
    let mut hi = vec![f64::NEG_INFINITY; m];
    for v in all {
        for k in 0..m {
            if v[k].is_finite() {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
    }
    let scale = |k: usize, v: f64| {
        let span = hi[k] - lo[k];
        if span > 0.0 {
            (v - lo[k]) / span
        } else {
            0.5
        }
    };
    let line =
        |v: &[f64]| -> Vec<(f64, f64)> { (0..m).map(|k| (k as f64, scale(k, v[k]))).collect() };
    let captions: Vec<String> = (0..m)
        .map(|k| format!("{} [{:.3}, {:.3}]", axes[k], lo[k], hi[k]))
        .collect();
    register_font();
    for (path, svg) in [
        (stem.with_extension("svg"), true),
        (stem.with_extension("png"), false),
    ] {
        let size = ((160 * m as u32).max(700), 480);
        if svg {
            let root = SVGBackend::new(&path, size).into_drawing_area();
            draw_parallel(&root, title, &captions, designs, highlight, &line)?;
            root.present()
                .map_err(|e| anyhow!("writing {}: {e}", path.display()))?;
        } else {
            let root = BitMapBackend::new(&path, size).into_drawing_area();
            draw_parallel(&root, title, &captions, designs, highlight, &line)?;
            root.present()
                .map_err(|e| anyhow!("writing {}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// Maps a design's values to the points of its parallel-coordinates line.
type Polyline<'a> = dyn Fn(&[f64]) -> Vec<(f64, f64)> + 'a;

fn draw_parallel<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    captions: &[String],
    designs: &[Vec<f64>],
    highlight: &[(String, Vec<f64>)],
    line: &Polyline,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("plot: {e}"))?;
    let m = captions.len();
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(20)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-0.2..(m as f64 - 0.8), -0.05..1.05)
        .map_err(|e| anyhow!("plot: {e}"))?;
    let labels: Vec<String> = captions.to_vec();
    chart
        .configure_mesh()
        .x_labels(m)
        .x_label_formatter(&|x| {
            let k = x.round();
            if (x - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < labels.len() {
                labels[k as usize].clone()
            } else {
                String::new()
            }
        })
        .y_desc("scaled to each axis' range")
        .label_style(("sans-serif", 13))
        .disable_x_mesh()
        .draw()
        .map_err(|e| anyhow!("plot: {e}"))?;
    let grey = RGBColor(150, 150, 150).mix(0.5);
    for d in designs {
        chart
            .draw_series(LineSeries::new(line(d), grey.stroke_width(1)))
            .map_err(|e| anyhow!("plot: {e}"))?;
    }
    for (k, (label, v)) in highlight.iter().enumerate() {
        let (r, g, b) = colour_of(label, k);
        let colour = RGBColor(r, g, b);
        chart
            .draw_series(LineSeries::new(line(v), colour.stroke_width(3)))
            .map_err(|e| anyhow!("plot: {e}"))?
            .label(label.clone())
            .legend(legend_box(colour));
    }
    if !highlight.is_empty() {
        draw_legend(&mut chart)?;
    }
    Ok(())
}

/// A heatmap of `values[row][col]` over `[lo, hi]` (blue for lo, white in the middle, red for
/// hi; grey for NaN), each cell labelled with its value; written to `stem`.svg and .png.
pub fn heatmap(
    stem: &Path,
    title: &str,
    rows: &[String],
    cols: &[String],
    values: &[Vec<f64>],
    range: (f64, f64),
) -> Result<()> {
    register_font();
    let cell = (90u32, 30u32);
    let left = 260u32;
    let top = 60u32;
    let bottom = 150u32;
    let size = (
        left + cell.0 * cols.len() as u32 + 20,
        top + cell.1 * rows.len() as u32 + bottom,
    );
    let svg = stem.with_extension("svg");
    let root = SVGBackend::new(&svg, size).into_drawing_area();
    draw_heatmap(&root, title, rows, cols, values, range, cell, (left, top))?;
    let png = stem.with_extension("png");
    let root = BitMapBackend::new(&png, size).into_drawing_area();
    draw_heatmap(&root, title, rows, cols, values, range, cell, (left, top))
}

fn heat_colour(v: f64, (lo, hi): (f64, f64)) -> RGBColor {
    if !v.is_finite() {
        return RGBColor(200, 200, 200);
    }
    let t = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
    let mix = |a: f64, b: f64, s: f64| (a + (b - a) * s).round() as u8;
    if t < 0.5 {
        let s = t / 0.5;
        RGBColor(
            mix(33.0, 255.0, s),
            mix(102.0, 255.0, s),
            mix(172.0, 255.0, s),
        )
    } else {
        let s = (t - 0.5) / 0.5;
        RGBColor(
            mix(255.0, 178.0, s),
            mix(255.0, 24.0, s),
            mix(255.0, 43.0, s),
        )
    }
}

#[allow(clippy::too_many_arguments)]
fn draw_heatmap<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    rows: &[String],
    cols: &[String],
    values: &[Vec<f64>],
    range: (f64, f64),
    cell: (u32, u32),
    origin: (u32, u32),
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("plot: {e}");
    root.fill(&WHITE).map_err(err)?;
    let font = ("sans-serif", 14).into_font();
    root.draw(&Text::new(
        title.to_string(),
        (10, 15),
        ("sans-serif", 20).into_font(),
    ))
    .map_err(err)?;
    let (x0, y0) = (origin.0 as i32, origin.1 as i32);
    let (w, h) = (cell.0 as i32, cell.1 as i32);
    for (r, name) in rows.iter().enumerate() {
        root.draw(&Text::new(
            name.clone(),
            (10, y0 + r as i32 * h + h / 3),
            font.clone(),
        ))
        .map_err(err)?;
        for c in 0..cols.len() {
            let v = values[r][c];
            let (x, y) = (x0 + c as i32 * w, y0 + r as i32 * h);
            root.draw(&Rectangle::new(
                [(x, y), (x + w - 1, y + h - 1)],
                heat_colour(v, range).filled(),
            ))
            .map_err(err)?;
            let label = if v.is_finite() {
                format!("{v:.2}")
            } else {
                "-".into()
            };
            root.draw(&Text::new(label, (x + w / 4, y + h / 3), font.clone()))
                .map_err(err)?;
        }
    }
    let bottom = y0 + rows.len() as i32 * h + 8;
    for (c, name) in cols.iter().enumerate() {
        let style = font.clone().transform(FontTransform::Rotate90);
        root.draw(&Text::new(
            name.clone(),
            (x0 + c as i32 * w + w / 2, bottom),
            style,
        ))
        .map_err(err)?;
    }
    root.present().map_err(err)
}
