//! Logged runs as `orca-opt fit` reads them: CSV files with a time column and channels
//! (scaled, offset, by name), refused by file and line when malformed, and the cubic
//! Hermite interpolation that puts a log on the model's communication points.

use super::*;

/// The most data rows a log may hold: a 200 Hz logger for 83 minutes (a fit compares the
/// samples within one simulated run, which is seconds to minutes long).
pub const MAX_LOG_ROWS: usize = 1_000_000;

/// Reads a logged run: a header naming the columns, then rows of numbers, each row as many
/// cells as the header; the time column increasing, every used cell a finite number with a
/// decimal point; at most [`MAX_LOG_ROWS`] rows.
pub(super) fn read_log(path: &Path, spec: &LogSpec) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let file = path.display().to_string();
    let text = crate::input::read_text(path, &format!("log {file}"), crate::input::max_input())
        .map_err(usage)?;
    let mut header: Option<Vec<String>> = None;
    let mut separator: Option<char> = None;
    let mut cols = Vec::new();
    let mut times = Vec::new();
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); spec.channel.len()];
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let t = raw.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        // The separator is the header's: a comma, else a semicolon or a tab, so that in a
        // file separated by semicolons a decimal comma is refused, not split in two.
        let sep = *separator.get_or_insert_with(|| {
            [',', ';', '\t']
                .into_iter()
                .find(|c| t.contains(*c))
                .unwrap_or(',')
        });
        let cells: Vec<&str> = t.split(sep).map(str::trim).collect();
        let Some(h) = &header else {
            let names: Vec<String> = cells
                .iter()
                .map(|c| {
                    c.trim_start_matches('\u{feff}')
                        .trim_matches('"')
                        .to_string()
                })
                .collect();
            let find = |c: &str| -> Result<usize> {
                names.iter().position(|n| n == c).ok_or_else(|| {
                    usage(format!(
                        "log {file}, line {line}: no column \"{c}\" ({})",
                        header_description(&names)
                    ))
                })
            };
            cols.push(find(&spec.time)?);
            for ch in &spec.channel {
                cols.push(find(&ch.column)?);
            }
            header = Some(names);
            continue;
        };
        let value = |j: usize| -> Result<f64> {
            let name = &h[cols[j]];
            let c = cells.get(cols[j]).copied().unwrap_or("");
            let shown: String = c.chars().take(40).collect();
            match c.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Err(_) if c.contains(',') && c.replace(',', ".").parse::<f64>().is_ok() => {
                    Err(usage(format!(
                        "log {file}, line {line}, column \"{name}\": \"{shown}\" has a decimal comma; write numbers with a decimal point"
                    )))
                }
                _ => Err(usage(format!(
                    "log {file}, line {line}, column \"{name}\": \"{shown}\" is not a finite number"
                ))),
            }
        };
        if cells.len() != h.len() {
            return Err(usage(format!(
                "log {file}, line {line}: {} cells where the header has {}{}",
                cells.len(),
                h.len(),
                if sep == ',' && cells.len() > h.len() {
                    " (decimal commas in a file separated by commas?)"
                } else {
                    ""
                }
            )));
        }
        if times.len() == MAX_LOG_ROWS {
            return Err(usage(format!(
                "log {file}: more than the limit of {MAX_LOG_ROWS} data rows; give the fit the part of the log the run covers, or resample it"
            )));
        }
        let time = value(0)?;
        if let Some(&prev) = times.last() {
            if !(time > prev) {
                return Err(usage(format!(
                    "log {file}, line {line}, column \"{}\": times must increase ({time} after {prev})",
                    spec.time
                )));
            }
        }
        times.push(time);
        for (j, d) in data.iter_mut().enumerate() {
            d.push(value(j + 1)?);
        }
    }
    if header.is_none() || times.is_empty() {
        return Err(usage(format!("log {file}: no header and data rows")));
    }
    // The log need not cover the whole run: the samples inside the simulated window are
    // used, and too few of them are refused where they are counted.
    Ok((times, data))
}

/// What a header line holds, for an error: its column names where they look like names,
/// else only how many cells it has, so that a file that is not a log (`/etc/passwd`) is
/// described without its content being echoed.
fn header_description(names: &[String]) -> String {
    let name_like = |n: &String| {
        !n.is_empty()
            && n.len() <= 64
            && n.chars()
                .all(|c| c.is_alphanumeric() || " _.-[]()/%+".contains(c))
    };
    if names.len() <= 200 && names.iter().all(name_like) {
        format!("the columns are {}", names.join(", "))
    } else {
        format!(
            "its first line is not a header of column names ({} cell{})",
            names.len(),
            if names.len() == 1 { "" } else { "s" }
        )
    }
}

/// Cubic Hermite interpolation in a sampled series with Catmull-Rom slopes (central
/// differences; one-sided at the ends), held at the ends: continuous in value and slope, so
/// that the loss is smooth in an estimated time shift.
pub(super) fn interpolate(t: &[f64], y: &[f64], at: f64) -> f64 {
    let n = t.len();
    if at <= t[0] {
        return y[0];
    }
    if at >= t[n - 1] {
        return y[n - 1];
    }
    let k = t.partition_point(|v| *v <= at).clamp(1, n - 1) - 1;
    let h = t[k + 1] - t[k];
    let slope = |i: usize| -> f64 {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        (y[b] - y[a]) / (t[b] - t[a])
    };
    let u = (at - t[k]) / h;
    let (u2, u3) = (u * u, u * u * u);
    (2.0 * u3 - 3.0 * u2 + 1.0) * y[k]
        + (u3 - 2.0 * u2 + u) * h * slope(k)
        + (-2.0 * u3 + 3.0 * u2) * y[k + 1]
        + (u3 - u2) * h * slope(k + 1)
}

/// At most about `max` points of a plotted series: the smallest and the largest value of
/// each of `max / 2` equal runs of samples, in time order, so that a long log's peaks stay
/// in the plot while the page stays small. Shorter series are returned whole.
pub(super) fn decimate(points: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    let buckets = (max / 2).max(1);
    if points.len() <= max {
        return points;
    }
    let size = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(2 * buckets);
    for run in points.chunks(size) {
        let lo = run
            .iter()
            .enumerate()
            .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1));
        let hi = run
            .iter()
            .enumerate()
            .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1));
        if let (Some((i, a)), Some((j, b))) = (lo, hi) {
            match i.cmp(&j) {
                std::cmp::Ordering::Less => out.extend([*a, *b]),
                std::cmp::Ordering::Greater => out.extend([*b, *a]),
                std::cmp::Ordering::Equal => out.push(*a),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::decimate;

    #[test]
    fn decimation_keeps_the_peaks_and_the_order() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                (
                    i as f64,
                    if i == 43_210 {
                        9.0
                    } else if i == 77 {
                        -5.0
                    } else {
                        (i % 7) as f64
                    },
                )
            })
            .collect();
        let d = decimate(pts.clone(), 1000);
        assert!(d.len() <= 1000, "{}", d.len());
        assert!(d.contains(&(43_210.0, 9.0)) && d.contains(&(77.0, -5.0)));
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(decimate(pts[..500].to_vec(), 1000), pts[..500].to_vec());
    }
}
