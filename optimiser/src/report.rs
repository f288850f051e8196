//! The files an optimisation or simulation leaves behind: CSV tables, the JSON summary, and
//! the choice of the paper's "set1" and "set2" from a Pareto front.

use crate::pareto::Individual;
use anyhow::{Context, Result};
use std::path::Path;

/// A CSV header from its columns written in one line, separated by commas.
///
/// ```
/// assert_eq!(orca_optimiser::report::columns("a,b c"), ["a", "b c"]);
/// ```
pub fn columns(text: &str) -> Vec<String> {
    text.split(',').map(str::to_string).collect()
}

/// Writes a CSV file with a header row.
pub fn write_csv(path: &Path, header: &[String], rows: &[Vec<String>]) -> Result<()> {
    let mut s = String::new();
    s.push_str(
        &header
            .iter()
            .map(|h| quote(h))
            .collect::<Vec<_>>()
            .join(","),
    );
    s.push('\n');
    for r in rows {
        s.push_str(&r.iter().map(|c| quote(c)).collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    crate::files::write_atomic(path, s.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

/// Writes `units.csv` beside a folder's tables: for every column name, its unit (the
/// FMU's, in which the tables hold the values), the display unit the reports show it in, and
/// the factor and offset between them (display = factor * value + offset). Columns the FMU
/// does not name (w1, ids) are dimensionless. The tables' own headers stay the FMU's
/// variable names, which `--design FILE:ROW` and other tools read.
///
/// ```
/// use orca_optimiser::fmu::ModelDescription;
/// let md = ModelDescription::parse(orca_optimiser::orca::embedded::MODEL_DESCRIPTION).unwrap();
/// let dir = std::env::temp_dir().join(format!("orca-units-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let cols = ["time".to_string(), "body.pitch".to_string(), "w1".to_string()];
/// orca_optimiser::report::write_units(&dir, &md, &cols).unwrap();
/// let text = std::fs::read_to_string(dir.join("units.csv")).unwrap();
/// assert!(text.starts_with("column,unit,display unit,factor,offset\n"));
/// assert!(text.contains("\nbody.pitch,rad,deg,57.29577951308232,0\n"));
/// assert!(text.contains("\ntime,s,s,1,0\n") && text.contains("\nw1,1,1,1,0\n"));
/// ```
pub fn write_units(
    dir: &Path,
    md: &crate::fmu::ModelDescription,
    columns: &[String],
) -> Result<()> {
    let rows: Vec<Vec<String>> = columns
        .iter()
        .map(|c| {
            let (unit, d) = match md.variable(crate::problem::fmu_problem::column_variable(c)) {
                Ok(v) => (v.unit.clone().unwrap_or_else(|| "1".into()), md.display(v)),
                Err(_) if c == "time" => (
                    "s".into(),
                    crate::fmu::Display {
                        unit: "s".into(),
                        factor: 1.0,
                        offset: 0.0,
                    },
                ),
                Err(_) => (
                    "1".into(),
                    crate::fmu::Display {
                        unit: "1".into(),
                        factor: 1.0,
                        offset: 0.0,
                    },
                ),
            };
            let shown = if d.unit.is_empty() {
                unit.clone()
            } else {
                d.unit.clone()
            };
            vec![c.clone(), unit, shown, num(d.factor), num(d.offset)]
        })
        .collect();
    write_csv(
        &dir.join("units.csv"),
        &[
            "column".into(),
            "unit".into(),
            "display unit".into(),
            "factor".into(),
            "offset".into(),
        ],
        &rows,
    )
}

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Shortest text that reads back as the same f64: plain decimals, or an exponent where that
/// is shorter (2.2e-308 rather than 326 digits).
///
/// ```
/// use orca_optimiser::report::num;
/// assert_eq!(num(0.1), "0.1");
/// assert_eq!(num(25000.0), "25000");
/// assert_eq!(num(2.2e-308), "2.2e-308");
/// assert_eq!(num(1e21), "1e21");
/// assert_eq!(num(2.2e-308).parse::<f64>().unwrap(), 2.2e-308);
/// ```
pub fn num(x: f64) -> String {
    let plain = format!("{x}");
    let exp = format!("{x:e}");
    if exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

/// Rows of a Pareto table: design variables, the objectives, then the raw values.
pub fn design_rows(designs: &[Individual]) -> Vec<Vec<String>> {
    designs
        .iter()
        .map(|d| {
            d.x.iter()
                .chain(&d.f)
                .chain(&d.raw)
                .map(|v| num(*v))
                .collect()
        })
        .collect()
}

/// The named setups of a front of N objectives: set_k is the design with the best w_k among
/// those with every other w <= 1 (no worse than the baseline set0, whose w are all 1), as the
/// paper chose set1 and set2 for N = 2; `None` where no design qualifies.
///
/// ```
/// use orca_optimiser::pareto::Individual;
/// use orca_optimiser::report::pick_sets;
/// let ind = |id: u64, f: [f64; 3]| Individual {
///     x: vec![], f: f.to_vec(), raw: vec![], violation: 0.0, failure: None, id,
/// };
/// let front = vec![ind(0, [0.5, 1.2, 0.9]), ind(1, [0.8, 0.9, 1.0]), ind(2, [1.0, 0.7, 0.6])];
/// let sets = pick_sets(&front);
/// assert_eq!(sets.iter().map(|s| s.as_ref().map(|d| d.id)).collect::<Vec<_>>(),
///            [Some(1), Some(2), Some(2)]);
/// ```
pub fn pick_sets(front: &[Individual]) -> Vec<Option<Individual>> {
    let n = front.first().map_or(0, |d| d.f.len());
    (0..n)
        .map(|k| {
            front
                .iter()
                .filter(|d| d.f.len() == n && (0..n).all(|j| j == k || d.f[j] <= 1.0))
                .min_by(|a, b| a.f[k].total_cmp(&b.f[k]).then(a.id.cmp(&b.id)))
                .cloned()
        })
        .collect()
}

/// The knee (best compromise) of a front: with each objective scaled to [0, 1] over the
/// front, the design nearest to the ideal point (0, ..., 0); ties by evaluation order.
///
/// ```
/// use orca_optimiser::pareto::Individual;
/// use orca_optimiser::report::knee;
/// let ind = |id: u64, f: [f64; 2]| Individual {
///     x: vec![], f: f.to_vec(), raw: vec![], violation: 0.0, failure: None, id,
/// };
/// let front = vec![ind(0, [0.0, 1.0]), ind(1, [0.2, 0.3]), ind(2, [1.0, 0.0])];
/// assert_eq!(knee(&front).unwrap().id, 1);
/// ```
pub fn knee(front: &[Individual]) -> Option<Individual> {
    let n = front.first()?.f.len();
    let lo: Vec<f64> = (0..n)
        .map(|k| front.iter().map(|d| d.f[k]).fold(f64::INFINITY, f64::min))
        .collect();
    let hi: Vec<f64> = (0..n)
        .map(|k| {
            front
                .iter()
                .map(|d| d.f[k])
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .collect();
    let dist = |d: &Individual| -> f64 {
        (0..n)
            .map(|k| {
                let span = hi[k] - lo[k];
                if span > 0.0 {
                    ((d.f[k] - lo[k]) / span).powi(2)
                } else {
                    0.0
                }
            })
            .sum()
    };
    front
        .iter()
        .min_by(|a, b| dist(a).total_cmp(&dist(b)).then(a.id.cmp(&b.id)))
        .cloned()
}

/// Colours of series that name no setup, in order.
pub const OTHER_COLOURS: [(u8, u8, u8); 6] = [
    (31, 119, 180),
    (23, 190, 207),
    (188, 189, 34),
    (227, 119, 194),
    (127, 127, 127),
    (140, 86, 75),
];

/// One colour per named setup, the same in every figure (static and interactive): set0
/// black, set1 red, set2 green, set3 purple, set4 brown, the knee orange, the Pareto front
/// blue.
pub const SETUP_COLOURS: [(&str, (u8, u8, u8)); 7] = [
    ("set0", (0, 0, 0)),
    ("set1", (214, 39, 40)),
    ("set2", (34, 139, 34)),
    ("set3", (148, 103, 189)),
    ("set4", (140, 86, 75)),
    ("knee", (255, 127, 14)),
    ("Pareto front", (31, 119, 180)),
];

/// The setup a series label names: the label itself ("set1") or its last parenthesised
/// part ("body.pitch (set1)").
///
/// ```
/// use orca_optimiser::report::setup_of;
/// assert_eq!(setup_of("set1"), Some("set1"));
/// assert_eq!(setup_of("suspension.rear.stroke (knee)"), Some("knee"));
/// assert_eq!(setup_of("row 3"), None);
/// ```
pub fn setup_of(label: &str) -> Option<&'static str> {
    let tail = label
        .strip_suffix(')')
        .and_then(|l| l.rsplit_once(" ("))
        .map_or(label, |(_, t)| t);
    SETUP_COLOURS
        .iter()
        .find(|(n, _)| *n == tail || *n == label)
        .map(|(n, _)| *n)
}

/// The colour of a series: its setup's, else the `k`-th of the others.
///
/// ```
/// use orca_optimiser::report::colour_of;
/// assert_eq!(colour_of("set0", 5), (0, 0, 0));
/// assert_eq!(colour_of("body.pitch (set1)", 0), colour_of("set1", 3));
/// ```
pub fn colour_of(label: &str, k: usize) -> (u8, u8, u8) {
    match setup_of(label) {
        Some(n) => SETUP_COLOURS
            .iter()
            .find(|(m, _)| *m == n)
            .map(|c| c.1)
            .unwrap_or((0, 0, 0)),
        None => OTHER_COLOURS[k % OTHER_COLOURS.len()],
    }
}

/// `colour_of` as CSS `#rrggbb`.
pub fn css_colour(label: &str, k: usize) -> String {
    let (r, g, b) = colour_of(label, k);
    format!("#{r:02x}{g:02x}{b:02x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ind(f: [f64; 2], id: u64) -> Individual {
        Individual {
            x: vec![],
            f: f.to_vec(),
            raw: vec![],
            violation: 0.0,
            failure: None,
            id,
        }
    }

    #[test]
    fn sets_follow_the_paper_rule() {
        let front: Vec<Individual> = [[0.7, 1.3], [0.82, 0.99], [0.95, 0.9], [1.05, 0.85]]
            .into_iter()
            .zip(0..)
            .map(|(f, id)| ind(f, id))
            .collect();
        let sets = pick_sets(&front);
        assert_eq!(sets.len(), 2);
        assert_eq!(sets[0].as_ref().unwrap().id, 1);
        assert_eq!(sets[1].as_ref().unwrap().id, 2);
        // set_k needs every other objective <= 1, whatever w_k itself is.
        let far = pick_sets(&[ind([0.5, 1.1], 0), ind([1.2, 1.3], 1)]);
        assert_eq!(far[0], None);
        assert_eq!(far[1].as_ref().unwrap().id, 0);
        // The knee: the design nearest the ideal point on the [0, 1]-scaled front.
        assert_eq!(knee(&front).unwrap().id, 1);
        assert_eq!(knee(&[]), None);
        assert_eq!(quote("a,b"), "\"a,b\"");
        assert_eq!(num(0.1), "0.1");
    }
}
