//! Click maps: a damper's dyno curves measured at a few settings of its four adjusters
//! (low- and high-speed compression and rebound, in clicks from closed), read from a CSV
//! file, checked (file, line and reason in every refusal), and interpolated to any setting
//! within the measured span, so that the model and the setup pages can work in the clicks a
//! mechanic dials.
//!
//! The interpolation rule (docs/own-car.md, "Click maps"): all curves are evaluated on the
//! union of the map's velocities through their PCHIP interpolants. The force at a setting
//! `c` is the reference curve times, for each adjuster, the ratio of its one-at-a-time
//! curve to the reference curve, interpolated linearly in clicks between the measured
//! positions (each adjuster scales the force by what its own clicks were measured to do);
//! curves that move two or more adjusters then add what that product misses, each weighted by the
//! product of linear hat functions of its moved adjusters on the grid of measured positions
//! (a hierarchical surplus, taken in order of the number of moved adjusters). The result
//! passes through every measured curve at the map's velocities, is piecewise linear (so
//! monotone) in each adjuster between measured positions, and is refused where it would not
//! be a valid damper curve.

use crate::{resolve, DamperCurve, Table, TableError};
use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::path::Path;

/// The four adjusters, in the order of the map's columns and of every `[i32; 4]` setting.
pub const ADJUSTERS: [&str; 4] = ["lsc", "hsc", "lsr", "hsr"];

/// One measured curve of a map: its setting and its points as a table (with file lines).
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredCurve {
    pub setting: [i32; 4],
    pub table: Table,
}

/// A checked click map, ready to give the curve at any setting in its span.
#[derive(Clone, Debug, PartialEq)]
pub struct ClickMap {
    /// Where it was read from, for messages.
    pub source: String,
    /// The adjusters' declared click ranges (`range:` line), inclusive.
    pub declared: [(i32, i32); 4],
    /// The reference setting (`reference:` line): the curve every other is measured against.
    pub reference: [i32; 4],
    /// The measured curves in file order.
    pub curves: Vec<MeasuredCurve>,
    /// The union of the curves' velocities [m/s], increasing, with 0.
    pub velocities: Vec<f64>,
    /// The reference curve at `velocities`.
    base: Vec<f64>,
    /// Per adjuster: measured positions (with the reference) and the change of force there
    /// (the ratio to the reference curve, less one, times the reference curve).
    axes: [Vec<(i32, Vec<f64>)>; 4],
    /// Per adjuster: every position any curve has (the grid of the hat functions).
    grid: [Vec<i32>; 4],
    /// Curves moving two or more adjusters: setting, moved adjusters, surplus at `velocities`.
    surplus: Vec<([i32; 4], Vec<usize>, Vec<f64>)>,
}

fn error(file: &str, line: usize, reason: String) -> TableError {
    TableError {
        file: file.to_string(),
        line,
        reason,
    }
}

/// A `range:` or `reference:` line, which may come once and before the header: `misplaced`
/// says it came again or after the header.
fn once_before_header(
    file: &str,
    line: usize,
    what: &str,
    misplaced: bool,
) -> Result<(), TableError> {
    if misplaced {
        let reason = format!("the {what}: line must come once, before the header");
        return Err(error(file, line, reason));
    }
    Ok(())
}

/// Parses `name=VALUE` pairs of the four adjusters from a `range:` or `reference:` line.
fn adjuster_values<T>(
    file: &str,
    line: usize,
    what: &str,
    text: &str,
    parse: impl Fn(&str) -> Option<T>,
    form: &str,
) -> Result<[T; 4], TableError>
where
    T: Copy + Default,
{
    let mut out = [T::default(); 4];
    let mut seen = [false; 4];
    for item in text.split([' ', ',', ';', '\t']).filter(|s| !s.is_empty()) {
        let (name, value) = item.split_once('=').ok_or_else(|| {
            error(
                file,
                line,
                format!("{what}: \"{item}\" is not NAME={form} (NAME one of lsc, hsc, lsr, hsr)"),
            )
        })?;
        let k = ADJUSTERS
            .iter()
            .position(|a| a.eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| {
                error(
                    file,
                    line,
                    format!("{what}: unknown adjuster \"{name}\" (lsc, hsc, lsr, hsr)"),
                )
            })?;
        out[k] = parse(value.trim()).ok_or_else(|| {
            error(
                file,
                line,
                format!("{what}: \"{value}\" for {} is not {form}", ADJUSTERS[k]),
            )
        })?;
        seen[k] = true;
    }
    if let Some(k) = seen.iter().position(|s| !s) {
        return Err(error(
            file,
            line,
            format!(
                "{what}: {} is missing (give all of lsc, hsc, lsr, hsr)",
                ADJUSTERS[k]
            ),
        ));
    }
    Ok(out)
}

/// The setting as `lsc=.. hsc=.. lsr=.. hsr=..`.
pub fn describe(setting: &[i32; 4]) -> String {
    ADJUSTERS
        .iter()
        .zip(setting)
        .map(|(a, c)| format!("{a}={c}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Linear interpolation of vectors over sorted integer positions.
fn along(points: &[(i32, Vec<f64>)], x: i32, n: usize) -> Vec<f64> {
    let k = points.partition_point(|(p, _)| *p < x);
    if k < points.len() && points[k].0 == x {
        return points[k].1.clone();
    }
    if k == 0 || k == points.len() {
        return vec![0.0; n];
    }
    let ((p0, f0), (p1, f1)) = (&points[k - 1], &points[k]);
    let u = f64::from(x - p0) / f64::from(p1 - p0);
    f0.iter().zip(f1).map(|(a, b)| a + u * (b - a)).collect()
}

/// The linear hat at `p` on the sorted grid, at `x`.
fn hat(grid: &[i32], p: i32, x: i32) -> f64 {
    if x == p {
        return 1.0;
    }
    let k = grid.partition_point(|g| *g < p);
    if x < p {
        match k.checked_sub(1).map(|j| grid[j]) {
            Some(lo) if x > lo => f64::from(x - lo) / f64::from(p - lo),
            _ => 0.0,
        }
    } else {
        match grid.get(k + 1) {
            Some(&hi) if x < hi => f64::from(hi - x) / f64::from(hi - p),
            _ => 0.0,
        }
    }
}

impl ClickMap {
    /// Reads a click map file (relative paths against `resources`, as damper tables).
    pub fn read(path: &str, resources: Option<&Path>) -> Result<ClickMap, TableError> {
        let full = resolve(path, resources);
        let file = full.display().to_string();
        let text = crate::read_file(&full)?;
        ClickMap::parse(&text, &file)
    }

    /// Parses and checks a click map. The file holds, in this order: a `range:` line with
    /// each adjuster's clicks from closed (`lsc=0..24 hsc=0..20 lsr=0..30 hsr=0..20`), a
    /// `reference:` line (`lsc=12 hsc=10 lsr=14 hsr=8`), a header naming the columns `lsc`,
    /// `hsc`, `lsr`, `hsr`, `velocity` and `force` (any order), then one row per measured
    /// point: the four clicks, the stroke velocity [m/s] and the force [N] of the axle's
    /// dampers together (rebound positive), as damper tables. The rows sharing four click
    /// values are one curve; within a curve the velocities increase. Blank lines and lines
    /// starting with `#` are skipped.
    ///
    /// ```
    /// use orca_car_data::clicks::ClickMap;
    /// let mut text = String::from("range: lsc=0..2 hsc=0..0 lsr=0..0 hsr=0..0\n");
    /// text += "reference: lsc=1 hsc=0 lsr=0 hsr=0\nlsc,hsc,lsr,hsr,velocity,force\n";
    /// for (lsc, f) in [(0, 2.0), (1, 1.5), (2, 1.0)] {
    ///     for v in [-1.0, -0.5, -0.1, 0.1, 0.5, 1.0] {
    ///         text += &format!("{lsc},0,0,0,{v},{}\n", 1000.0 * v * if v < 0.0 { f } else { 1.0 });
    ///     }
    /// }
    /// let map = ClickMap::parse(&text, "map.csv").unwrap();
    /// assert_eq!(map.span(0), (0, 2));
    /// // Through every measured curve, and between them linear in clicks.
    /// let f = map.forces(&[2, 0, 0, 0]).unwrap();
    /// let at = |v: f64| map.velocities.iter().position(|x| *x == v).unwrap();
    /// assert!((f[at(-0.5)] + 500.0).abs() < 1e-6);
    /// assert!(map.forces(&[3, 0, 0, 0]).is_err());
    /// ```
    pub fn parse(text: &str, file: &str) -> Result<ClickMap, TableError> {
        let mut range: Option<[(i32, i32); 4]> = None;
        let mut reference: Option<[i32; 4]> = None;
        let mut columns: Option<[usize; 6]> = None;
        // setting -> (velocities, forces, lines)
        let mut curves: BTreeMap<[i32; 4], Table> = BTreeMap::new();
        let mut order: Vec<[i32; 4]> = Vec::new();
        let mut seen: HashSet<([i32; 4], u64)> = HashSet::new();
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut rows = 0usize;
        for (k, raw) in text.lines().enumerate() {
            let line = k + 1;
            let t = raw.trim();
            if t.is_empty() || t.starts_with('#') {
                continue;
            }
            let lower = t.to_ascii_lowercase();
            if let Some(rest) = lower.strip_prefix("range:") {
                once_before_header(file, line, "range", columns.is_some() || range.is_some())?;
                let r = adjuster_values(
                    file,
                    line,
                    "range",
                    rest,
                    |v| {
                        let (a, b) = v.split_once("..")?;
                        let (a, b) = (a.trim().parse().ok()?, b.trim().parse().ok()?);
                        (a >= 0 && b >= a).then_some((a, b))
                    },
                    "LO..HI (clicks from closed, 0 <= LO <= HI)",
                )?;
                range = Some(r);
                continue;
            }
            if let Some(rest) = lower.strip_prefix("reference:") {
                once_before_header(
                    file,
                    line,
                    "reference",
                    columns.is_some() || reference.is_some(),
                )?;
                reference = Some(adjuster_values(
                    file,
                    line,
                    "reference",
                    rest,
                    |v| v.parse().ok(),
                    "a whole number of clicks",
                )?);
                continue;
            }
            let cells: Vec<&str> = t
                .split([',', ';', '\t', ' '])
                .filter(|c| !c.is_empty())
                .collect();
            let Some(cols) = columns else {
                let names = ["lsc", "hsc", "lsr", "hsr", "velocity", "force"];
                let mut cols = [0; 6];
                for (j, n) in names.iter().enumerate() {
                    cols[j] = cells
                        .iter()
                        .position(|c| c.eq_ignore_ascii_case(n))
                        .ok_or_else(|| {
                            error(
                                file,
                                line,
                                format!("the header must name the columns lsc, hsc, lsr, hsr, velocity, force: \"{n}\" is missing"),
                            )
                        })?;
                }
                if cells.len() != 6 {
                    return Err(error(file, line, format!("the header has {} columns; a click map has 6 (lsc, hsc, lsr, hsr, velocity, force)", cells.len())));
                }
                if range.is_none() {
                    return Err(error(file, line, "no range: line before the header (for example range: lsc=0..24 hsc=0..24 lsr=0..24 hsr=0..24)".into()));
                }
                if reference.is_none() {
                    return Err(error(file, line, "no reference: line before the header (for example reference: lsc=12 hsc=12 lsr=12 hsr=12)".into()));
                }
                columns = Some(cols);
                continue;
            };
            if cells.len() != 6 {
                return Err(error(
                    file,
                    line,
                    format!(
                        "expected 6 columns, found {}{}",
                        cells.len(),
                        crate::comma_hint(t)
                    ),
                ));
            }
            rows += 1;
            if rows > crate::MAX_ROWS {
                return Err(error(
                    file,
                    line,
                    format!("more than the limit of {} data rows", crate::MAX_ROWS),
                ));
            }
            let number = |j: usize| -> Result<f64, TableError> {
                let c = cells[cols[j]];
                match c.parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(x),
                    _ => Err(error(
                        file,
                        line,
                        format!("\"{}\" is not a finite number", crate::shown(c)),
                    )),
                }
            };
            let mut setting = [0; 4];
            let declared = range.unwrap_or_default();
            for a in 0..4 {
                let c = cells[cols[a]];
                setting[a] = c.parse::<i32>().map_err(|_| {
                    error(
                        file,
                        line,
                        format!(
                            "{} \"{}\" is not a whole number of clicks",
                            ADJUSTERS[a],
                            crate::shown(c)
                        ),
                    )
                })?;
                let (lo, hi) = declared[a];
                if setting[a] < lo || setting[a] > hi {
                    return Err(error(
                        file,
                        line,
                        format!(
                            "{} = {} clicks lies outside the declared range {lo}..{hi}",
                            ADJUSTERS[a], setting[a]
                        ),
                    ));
                }
            }
            let (v, f) = (number(4)?, number(5)?);
            if !seen.insert((setting, v.to_bits())) {
                return Err(error(
                    file,
                    line,
                    format!(
                        "duplicate point: velocity {v} m/s at {} is given twice",
                        describe(&setting)
                    ),
                ));
            }
            let curve = curves.entry(setting).or_insert_with(|| {
                order.push(setting);
                Table {
                    source: format!("{file} at {}", describe(&setting)),
                    ..Table::default()
                }
            });
            if let Some(&prev) = curve.x.last() {
                if !(v > prev) {
                    return Err(error(
                        file,
                        line,
                        format!("the velocities of the curve at {} must increase ({v} m/s after {prev} m/s)", describe(&setting)),
                    ));
                }
            }
            curve.x.push(v);
            curve.y.push(f);
            curve.lines.push(line);
        }
        let (Some(declared), Some(reference)) = (range, reference) else {
            return Err(error(
                file,
                0,
                "a click map needs a range: line, a reference: line, a header and data rows".into(),
            ));
        };
        if columns.is_none() || curves.is_empty() {
            return Err(error(file, 0, "the map holds no data rows".into()));
        }
        for a in 0..4 {
            let (lo, hi) = declared[a];
            if reference[a] < lo || reference[a] > hi {
                return Err(error(
                    file,
                    0,
                    format!(
                        "the reference {} = {} lies outside the declared range {lo}..{hi}",
                        ADJUSTERS[a], reference[a]
                    ),
                ));
            }
        }
        if !curves.contains_key(&reference) {
            return Err(error(
                file,
                0,
                format!(
                    "no curve at the reference setting {}: every map needs it",
                    describe(&reference)
                ),
            ));
        }
        // Each measured curve must be a valid damper curve on its own.
        let mut fitted = BTreeMap::new();
        for (s, t) in &curves {
            fitted.insert(*s, DamperCurve::new(t)?);
        }
        let mut velocities: Vec<f64> = curves.values().flat_map(|t| t.x.iter().copied()).collect();
        velocities.push(0.0);
        velocities.sort_by(f64::total_cmp);
        velocities.dedup();
        let at = |s: &[i32; 4]| -> Vec<f64> {
            let c = &fitted[s];
            let t = &curves[s];
            velocities
                .iter()
                .map(|&v| match t.x.iter().position(|x| *x == v) {
                    // Measured points exactly as measured.
                    Some(j) if v != 0.0 => t.y[j],
                    _ => c.force(v),
                })
                .collect()
        };
        let base = at(&reference);
        let n = velocities.len();
        let moved =
            |s: &[i32; 4]| -> Vec<usize> { (0..4).filter(|&a| s[a] != reference[a]).collect() };
        let mut axes: [Vec<(i32, Vec<f64>)>; 4] = Default::default();
        let mut grid: [BTreeSet<i32>; 4] = Default::default();
        for a in 0..4 {
            axes[a].push((reference[a], vec![0.0; n]));
        }
        for s in curves.keys() {
            for a in 0..4 {
                grid[a].insert(s[a]);
            }
            if let [a] = moved(s)[..] {
                let f = at(s);
                axes[a].push((s[a], f.iter().zip(&base).map(|(x, b)| x - b).collect()));
            }
        }
        for ax in axes.iter_mut() {
            ax.sort_by_key(|(p, _)| *p);
        }
        let mut map = ClickMap {
            source: file.to_string(),
            declared,
            reference,
            curves: order
                .iter()
                .map(|s| MeasuredCurve {
                    setting: *s,
                    table: curves[s].clone(),
                })
                .collect(),
            velocities: velocities.clone(),
            base,
            axes,
            grid: grid.map(|g| g.into_iter().collect()),
            surplus: Vec::new(),
        };
        let mut multi: Vec<[i32; 4]> = curves
            .keys()
            .copied()
            .filter(|s| moved(s).len() >= 2)
            .collect();
        multi.sort_by_key(|s| moved(s).len());
        for s in multi {
            let measured = at(&s);
            let so_far = map.raw_forces(&s);
            let d = measured.iter().zip(&so_far).map(|(m, f)| m - f).collect();
            map.surplus.push((s, moved(&s), d));
        }
        // Every measured setting's curve must come out as a valid curve of the model.
        for c in &map.curves {
            map.table(&c.setting)?;
        }
        Ok(map)
    }

    /// The measured span of adjuster `a` (0..4 as [`ADJUSTERS`]): the settings it can take.
    pub fn span(&self, a: usize) -> (i32, i32) {
        let ax = &self.axes[a];
        (ax[0].0, ax[ax.len() - 1].0)
    }

    /// Checks a setting against the spans: the adjuster and a message when outside.
    pub fn check(&self, setting: &[i32; 4]) -> Result<(), (usize, String)> {
        for a in 0..4 {
            let (lo, hi) = self.span(a);
            let c = setting[a];
            if c < lo || c > hi {
                let (dlo, dhi) = self.declared[a];
                let extra = if (lo, hi) != (dlo, dhi) {
                    format!(" (the adjuster has {dlo}..{dhi} clicks; the map measures {lo}..{hi})")
                } else {
                    String::new()
                };
                return Err((
                    a,
                    format!(
                        "{c} clicks is outside the range {lo}..{hi} of the click map {}{extra}",
                        self.source
                    ),
                ));
            }
        }
        Ok(())
    }

    fn raw_forces(&self, setting: &[i32; 4]) -> Vec<f64> {
        let n = self.velocities.len();
        let mut f = self.base.clone();
        for a in 0..4 {
            for ((x, d), b) in f
                .iter_mut()
                .zip(along(&self.axes[a], setting[a], n))
                .zip(&self.base)
            {
                if *b != 0.0 {
                    *x *= 1.0 + d / b;
                }
            }
        }
        for (s, moved, d) in &self.surplus {
            let w: f64 = moved
                .iter()
                .map(|&a| hat(&self.grid[a], s[a], setting[a]))
                .product();
            if w != 0.0 {
                for (x, e) in f.iter_mut().zip(d) {
                    *x += w * e;
                }
            }
        }
        f
    }

    /// The forces [N] at [`ClickMap::velocities`] for a setting within the spans.
    pub fn forces(&self, setting: &[i32; 4]) -> Result<Vec<f64>, String> {
        self.check(setting)
            .map_err(|(a, m)| format!("{}: {m}", ADJUSTERS[a]))?;
        Ok(self.raw_forces(setting))
    }

    /// The curve at a setting as a damper table (velocity, force), named after the setting;
    /// refused when the interpolated curve is not a valid damper curve.
    pub fn table(&self, setting: &[i32; 4]) -> Result<Table, TableError> {
        let f = self
            .forces(setting)
            .map_err(|m| error(&self.source, 0, m))?;
        let t = Table {
            source: format!("{} at {}", self.source, describe(setting)),
            x: self.velocities.clone(),
            y: f,
            lines: Vec::new(),
        };
        DamperCurve::new(&t).map_err(|e| {
            error(
                &self.source,
                0,
                format!(
                    "the curve interpolated at {} is not a valid damper curve: {}",
                    describe(setting),
                    e.reason
                ),
            )
        })?;
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A map whose force is v 3000 (1 - 0.05 lsc)(1 - 0.03 hsc) + 20 v lsc hsc in
    /// compression and v 5000 (1 - 0.06 lsr)(1 - 0.03 hsr) in rebound, measured at the
    /// reference, one adjuster at a time, and (with `pair`) at two (lsc, hsc) pairs.
    fn text(pair: bool) -> String {
        let mut t = String::from("# test map\nrange: lsc=0..8 hsc=0..8 lsr=0..8 hsr=0..8\nreference: lsc=4 hsc=4 lsr=4 hsr=4\nvelocity,force,lsc,hsc,lsr,hsr\n");
        let mut settings = vec![[4, 4, 4, 4]];
        for a in 0..4 {
            for p in [0, 2, 6, 8] {
                let mut s = [4; 4];
                s[a] = p;
                settings.push(s);
            }
        }
        if pair {
            settings.push([0, 8, 4, 4]);
            settings.push([8, 8, 4, 4]);
        }
        for s in settings {
            for v in [-2.0, -1.0, -0.3, -0.1, 0.1, 0.3, 1.0, 2.0] {
                t += &format!("{v},{},{},{},{},{}\n", truth(&s, v), s[0], s[1], s[2], s[3]);
            }
        }
        t
    }

    fn truth(s: &[i32; 4], v: f64) -> f64 {
        let c = s.map(f64::from);
        if v < 0.0 {
            v * 3000.0 * (1.0 - 0.05 * c[0]) * (1.0 - 0.03 * c[1]) + 20.0 * v * c[0] * c[1]
        } else {
            v * 5000.0 * (1.0 - 0.06 * c[2]) * (1.0 - 0.03 * c[3])
        }
    }

    #[test]
    fn passes_through_measured_curves_and_interpolates_linearly() {
        let map = ClickMap::parse(&text(true), "m.csv").unwrap();
        for c in &map.curves {
            let f = map.forces(&c.setting).unwrap();
            for (v, y) in c.table.x.iter().zip(&c.table.y) {
                let k = map.velocities.iter().position(|x| x == v).unwrap();
                assert!((f[k] - y).abs() < 1e-9, "{:?} {v}", c.setting);
            }
        }
        // Rebound is a product of factors linear in lsr and hsr clicks: exact everywhere.
        for s in [[3, 5, 1, 7], [4, 4, 5, 3]] {
            let f = map.forces(&s).unwrap();
            let k = map.velocities.iter().position(|x| *x == 1.0).unwrap();
            assert!((f[k] - truth(&s, 1.0)).abs() < 1e-9);
        }
        // Without the pair curves the 20 v lsc hsc term is missed away from the axes;
        // with them it is caught at their positions.
        let k = map.velocities.iter().position(|x| *x == -1.0).unwrap();
        let plain = ClickMap::parse(&text(false), "m.csv").unwrap();
        let s = [8, 8, 4, 4];
        assert!((plain.forces(&s).unwrap()[k] - truth(&s, -1.0)).abs() > 100.0);
        assert!((map.forces(&s).unwrap()[k] - truth(&s, -1.0)).abs() < 1e-9);
    }

    #[test]
    fn monotone_in_each_adjuster_where_the_data_are() {
        let map = ClickMap::parse(&text(true), "m.csv").unwrap();
        let k = map.velocities.iter().position(|x| *x == 1.0).unwrap();
        let mut last = f64::INFINITY;
        for c in 0..=8 {
            let f = map.forces(&[4, 4, c, 4]).unwrap()[k];
            assert!(f < last, "{c}");
            last = f;
        }
    }

    #[test]
    fn refusals_name_the_line_and_reason() {
        let good = text(false);
        // (text, words of the reason, the line: None for any data line)
        let cases: Vec<(String, &str, Option<usize>)> = vec![
            (
                good.replace(
                    "reference: lsc=4 hsc=4 lsr=4 hsr=4",
                    "reference: lsc=4 hsc=4 lsr=4 hsr=5",
                ),
                "no curve at the reference setting",
                Some(0),
            ),
            (
                format!("{good}-5,{},4,4,4,4\n", truth(&[4; 4], -5.0)),
                "must increase",
                None,
            ),
            (
                good.replace("range: lsc=0..8", "range: lsc=1..8"),
                "outside the declared range",
                None,
            ),
            (
                format!("{good}2,{},4,4,4,4\n", truth(&[4; 4], 2.0)),
                "duplicate point",
                None,
            ),
            (
                good.replace("velocity,force,", "speed,force,"),
                "\"velocity\" is missing",
                Some(4),
            ),
            (
                good.replace("range: lsc=0..8 hsc=0..8 lsr=0..8 hsr=0..8\n", ""),
                "no range: line",
                Some(3),
            ),
            (
                good.replace("4,4,4,4\n", "4,4,4,x\n"),
                "not a whole number",
                None,
            ),
        ];
        for (t, want, line) in cases {
            let e = ClickMap::parse(&t, "m.csv").unwrap_err();
            assert!(e.to_string().contains(want), "{want}: {e}");
            assert_eq!(e.file, "m.csv");
            match line {
                Some(l) => assert_eq!(e.line, l, "{e}"),
                None => assert!(e.line > 4, "{e}"),
            }
        }
        let map = ClickMap::parse(&good, "m.csv").unwrap();
        let (a, m) = map.check(&[4, 9, 4, 4]).unwrap_err();
        assert_eq!(a, 1);
        assert!(m.contains("0..8"), "{m}");
    }
}
