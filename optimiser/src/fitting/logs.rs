//! Logged runs as `orca-opt fit` reads them: CSV files with a time column and channels
//! (scaled, offset, by name), refused by file and line when malformed, and the cubic
//! Hermite interpolation that puts a log on the model's communication points.

use super::*;

/// Reads a logged run: a header naming the columns, then rows of numbers; the time column
/// increasing, every used cell a finite number.
pub(super) fn read_log(path: &Path, spec: &LogSpec) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let file = path.display().to_string();
    let text = crate::input::read_text(path, &format!("log {file}"), crate::input::max_input())
        .map_err(usage)?;
    let mut header: Option<Vec<String>> = None;
    let mut cols = Vec::new();
    let mut times = Vec::new();
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); spec.channel.len()];
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let t = raw.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = t.split([',', ';', '\t']).map(str::trim).collect();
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
            match c.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(usage(format!(
                    "log {file}, line {line}, column \"{name}\": \"{c}\" is not a finite number"
                ))),
            }
        };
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
