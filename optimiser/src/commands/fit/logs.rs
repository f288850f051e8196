//! Logged runs as `orca-opt fit` reads them: CSV files with a time column and channels
//! (scaled, offset, by name), refused by file and line when malformed, and the cubic
//! Hermite interpolation that puts a log on the model's communication points.

use super::*;

/// Reads a logged run: a header naming the columns, then rows of numbers; the time column
/// increasing, every used cell a finite number, the log reaching the stop time.
pub(super) fn read_log(path: &Path, spec: &LogSpec) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| usage(format!("log {file}: cannot be read: {e}")))?;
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
                .map(|c| c.trim_matches('"').to_string())
                .collect();
            let find = |c: &str| -> Result<usize> {
                names.iter().position(|n| n == c).ok_or_else(|| {
                    usage(format!(
                        "log {file}, line {line}: no column \"{c}\" (the columns are {})",
                        names.join(", ")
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
    let last = *times.last().unwrap_or(&0.0);
    if last < spec.stop || times[0] > 0.0 {
        return Err(usage(format!(
            "log {file}: it covers t = {} .. {last} s, not the run from 0 to its stop time {} s",
            times[0], spec.stop
        )));
    }
    Ok((times, data))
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
