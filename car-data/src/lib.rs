//! The user's own car data: measured damper curves and road profiles read from CSV files
//! (checked, with the file and line named in every refusal), their interpolants (PCHIP for
//! damper curves, which stays monotone and never overshoots; a natural cubic spline for road
//! profiles, which the contact search needs twice differentiable), and the ISO 8608 random
//! road generated reproducibly from a seed.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub mod clicks;

/// A two-column table read from a CSV file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Where it was read from (as resolved), for messages.
    pub source: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// The file line of each row (1-based), for messages; empty when not from a file.
    pub lines: Vec<usize>,
}

impl Table {
    /// An error at data row `k` (0-based): at its file line, or naming the row when the
    /// lines are unknown (a table restored from a snapshot).
    pub fn row_error(&self, k: usize, reason: String) -> TableError {
        match self.lines.get(k) {
            Some(&line) => TableError {
                file: self.source.clone(),
                line,
                reason,
            },
            None => TableError {
                file: self.source.clone(),
                line: 0,
                reason: format!("data row {}: {reason}", k + 1),
            },
        }
    }
}

/// Why a table cannot be used: the file, the line (1-based; 0 for the file as a whole) and
/// the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct TableError {
    pub file: String,
    pub line: usize,
    pub reason: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file, self.reason)
        } else {
            write!(f, "{}, line {}: {}", self.file, self.line, self.reason)
        }
    }
}

/// The environment variable that raises the cap on one data file [bytes] (orca-opt's
/// `--max-input` sets it for the FMUs it runs).
pub const MAX_INPUT_VAR: &str = "ORCA_MAX_INPUT";

/// The default cap on one data file [bytes]: 256 MiB.
pub const DEFAULT_MAX_INPUT: u64 = 256 << 20;

/// The most data rows a table or click map may hold: a road profile of 10 km at 1 cm.
pub const MAX_ROWS: usize = 1_000_000;

/// A cell of a file as a message shows it: at most 40 characters.
pub fn shown(cell: &str) -> String {
    if cell.chars().count() <= 40 {
        cell.to_string()
    } else {
        format!("{}...", cell.chars().take(40).collect::<String>())
    }
}

/// Reads a data file whole as text, the one way every table, road and click map is read:
/// only a regular file (a FIFO or device is refused without being opened for long, so
/// nothing hangs), within the size cap ([`MAX_INPUT_VAR`], default [`DEFAULT_MAX_INPUT`]),
/// UTF-8, a leading byte-order mark removed. Errors name the file, and the cap's variable.
///
/// ```
/// let e = orca_car_data::read_file(std::path::Path::new("/dev/zero")).unwrap_err();
/// assert!(e.reason.contains("not a regular file"), "{e}");
/// let e = orca_car_data::read_file(std::path::Path::new("/no/such.csv")).unwrap_err();
/// assert!(e.reason.contains("cannot be read"), "{e}");
/// ```
pub fn read_file(full: &Path) -> Result<String, TableError> {
    use std::io::Read;
    let err = |reason: String| TableError {
        file: full.display().to_string(),
        line: 0,
        reason,
    };
    let cap = std::env::var(MAX_INPUT_VAR)
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(DEFAULT_MAX_INPUT);
    let file = {
        let mut o = std::fs::OpenOptions::new();
        o.read(true);
        #[cfg(unix)]
        {
            // Without blocking, so that a FIFO with no writer cannot hang the open.
            use std::os::unix::fs::OpenOptionsExt;
            o.custom_flags(libc::O_NONBLOCK);
        }
        o.open(full)
            .map_err(|e| err(format!("cannot be read: {e}")))?
    };
    let meta = file
        .metadata()
        .map_err(|e| err(format!("cannot be read: {e}")))?;
    if meta.is_dir() {
        return Err(err("is a folder, not a file".into()));
    }
    if !meta.is_file() {
        return Err(err(
            "is not a regular file (a device, FIFO or socket), so it is not read".into(),
        ));
    }
    if meta.len() > cap {
        return Err(err(format!(
            "{} bytes, more than the limit of {cap} bytes (raise it with orca-opt --max-input BYTES, or {MAX_INPUT_VAR})",
            meta.len()
        )));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| err(format!("cannot be read: {e}")))?;
    if bytes.len() as u64 > cap {
        return Err(err(format!(
            "grew past the limit of {cap} bytes while it was read"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        err(format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// Reads the data file `path` as the FMU reads the String parameter `variable` (a click map
/// for `*.clicks`, a two-column table for `*.table` and `road.file`), so that a tool setting
/// it can refuse a bad file before the FMU is started, with the FMU's own message.
///
/// ```
/// let f = std::env::temp_dir().join(format!("orca-check-file-{}.csv", std::process::id()));
/// std::fs::write(&f, "v,F\n").unwrap();
/// let e = orca_car_data::check_file("damper.front.table", f.to_str().unwrap()).unwrap_err();
/// assert!(e.reason.contains("no data rows"), "{e}");
/// assert!(orca_car_data::check_file("vehicle.name", f.to_str().unwrap()).is_ok());
/// std::fs::remove_file(&f).unwrap();
/// ```
pub fn check_file(variable: &str, path: &str) -> Result<(), TableError> {
    if variable.ends_with(".clicks") {
        clicks::ClickMap::read(path, None).map(|_| ())
    } else if variable.ends_with(".table") || variable == "road.file" {
        read_table(path, None).map(|_| ())
    } else {
        Ok(())
    }
}

/// Resolves `path` against the FMU's resources folder when relative.
pub fn resolve(path: &str, resources: Option<&Path>) -> PathBuf {
    let p = Path::new(path);
    match resources {
        Some(r) if p.is_relative() => r.join(p),
        _ => p.to_path_buf(),
    }
}

/// Reads a CSV table: a header line, then rows of two numbers separated by a comma (or a
/// semicolon, or white space); blank lines and lines starting with `#` are skipped.
pub fn read_table(path: &str, resources: Option<&Path>) -> Result<Table, TableError> {
    let full = resolve(path, resources);
    let file = full.display().to_string();
    let err = |line: usize, reason: String| TableError {
        file: file.clone(),
        line,
        reason,
    };
    let text = read_file(&full)?;
    parse_table(&text)
        .map_err(|(line, reason)| err(line, reason))
        .map(|(x, y, lines)| Table {
            source: file.clone(),
            x,
            y,
            lines,
        })
}

/// A hint for a row whose cells do not count up: decimal commas where the row also holds
/// semicolons or spaces.
pub fn comma_hint(line: &str) -> &'static str {
    if line.contains(',') && (line.contains(';') || line.contains('\t') || line.contains(' ')) {
        " (decimal commas? write numbers with a decimal point)"
    } else {
        ""
    }
}

/// The columns of a table and the file line of each row.
pub type Columns = (Vec<f64>, Vec<f64>, Vec<usize>);

/// Parses the text of a CSV table (see [`read_table`]); errors carry the line.
pub fn parse_table(text: &str) -> Result<Columns, (usize, String)> {
    let mut x = Vec::new();
    let mut y = Vec::new();
    let mut lines = Vec::new();
    let mut header = false;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (k, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|c| !c.is_empty())
            .collect();
        if !header {
            header = true;
            if cells.iter().any(|c| c.parse::<f64>().is_err()) {
                continue;
            }
            return Err((
                k + 1,
                "the first line must be a header (column names)".into(),
            ));
        }
        if cells.len() != 2 {
            return Err((
                k + 1,
                format!(
                    "expected 2 columns, found {}{}",
                    cells.len(),
                    comma_hint(line)
                ),
            ));
        }
        if x.len() == MAX_ROWS {
            return Err((
                k + 1,
                format!("more than the limit of {MAX_ROWS} data rows"),
            ));
        }
        let mut v = [0.0; 2];
        for (j, c) in cells.iter().enumerate() {
            v[j] = c
                .parse::<f64>()
                .map_err(|_| (k + 1, format!("\"{}\" is not a number", shown(c))))?;
            if !v[j].is_finite() {
                return Err((k + 1, format!("{c} is not a finite number")));
            }
        }
        x.push(v[0]);
        y.push(v[1]);
        lines.push(k + 1);
    }
    if x.is_empty() {
        return Err((0, "the table holds no data rows".into()));
    }
    Ok((x, y, lines))
}

// ------------------------------------------------------------------------------ PCHIP

/// A monotone piecewise-cubic Hermite interpolant (Fritsch-Carlson slopes, as scipy's
/// `PchipInterpolator`) of increasing data, extrapolated linearly with the end segments'
/// slopes.
#[derive(Clone, Debug, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
}

impl Pchip {
    /// `x` strictly increasing, `y` strictly increasing, at least two points.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Pchip {
        let n = x.len();
        let h: Vec<f64> = (0..n - 1).map(|k| x[k + 1] - x[k]).collect();
        let d: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let mut m = vec![0.0; n];
        if n == 2 {
            m = vec![d[0], d[0]];
        } else {
            for k in 1..n - 1 {
                let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
                m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
            }
            let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
                let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
                if s.signum() != d0.signum() {
                    0.0
                } else if d0.signum() != d1.signum() && s.abs() > 3.0 * d0.abs() {
                    3.0 * d0
                } else {
                    s
                }
            };
            m[0] = end(h[0], h[1], d[0], d[1]);
            m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
        }
        Pchip { x, y, m }
    }

    /// Value and derivative at `t`.
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64) {
        let n = self.x.len();
        if t <= self.x[0] {
            let s = (self.y[1] - self.y[0]) / (self.x[1] - self.x[0]);
            return (self.y[0] + s * (t - self.x[0]), s);
        }
        if t >= self.x[n - 1] {
            let s = (self.y[n - 1] - self.y[n - 2]) / (self.x[n - 1] - self.x[n - 2]);
            return (self.y[n - 1] + s * (t - self.x[n - 1]), s);
        }
        let k = self.x.partition_point(|&v| v <= t).clamp(1, n - 1) - 1;
        let h = self.x[k + 1] - self.x[k];
        let u = (t - self.x[k]) / h;
        let (y0, y1, m0, m1) = (self.y[k], self.y[k + 1], self.m[k] * h, self.m[k + 1] * h);
        let u2 = u * u;
        let u3 = u2 * u;
        let v = (2.0 * u3 - 3.0 * u2 + 1.0) * y0
            + (u3 - 2.0 * u2 + u) * m0
            + (-2.0 * u3 + 3.0 * u2) * y1
            + (u3 - u2) * m1;
        let dv = ((6.0 * u2 - 6.0 * u) * y0
            + (3.0 * u2 - 4.0 * u + 1.0) * m0
            + (-6.0 * u2 + 6.0 * u) * y1
            + (3.0 * u2 - 2.0 * u) * m1)
            / h;
        (v, dv)
    }
}

// ------------------------------------------------------------------------------ damper curve

/// A measured damper curve in the model's inverse form v = g(F): a PCHIP through the
/// table's (F, v) points (with the origin), monotone in both directions.
#[derive(Clone, Debug, PartialEq)]
pub struct DamperCurve {
    pub inverse: Pchip,
    pub source: String,
}

/// A measured table's force at 0 m/s below this fraction of its largest force is read as
/// zero: dyno files carry friction and offset noise there, and tables computed from a
/// formula carry rounding residue (6e-54 N was seen).
pub const ZERO_FORCE_FRACTION: f64 = 0.01;

/// The force a table gives at 0 m/s when it is nonzero but below [`ZERO_FORCE_FRACTION`] of
/// the table's largest force (then read as zero), with the line it is on.
///
/// ```
/// use orca_car_data::{near_zero_rest_force, parse_table, DamperCurve, Table};
/// let text = "v,F\n-1,-900\n-0.5,-400\n-0.1,-50\n0,3.5\n0.1,60\n0.5,500\n1,1000\n";
/// let (x, y, lines) = parse_table(text).unwrap();
/// let t = Table { source: "dyno.csv".into(), x, y, lines };
/// assert_eq!(near_zero_rest_force(&t), Some((3.5, 5)));
/// // Read as zero: the curve is accepted and gives no force at rest.
/// assert_eq!(DamperCurve::new(&t).unwrap().force(0.0), 0.0);
/// ```
pub fn near_zero_rest_force(t: &Table) -> Option<(f64, usize)> {
    let largest = t.y.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
    let k = t.x.iter().position(|&v| v == 0.0)?;
    let f = t.y[k];
    (f != 0.0 && f.abs() <= ZERO_FORCE_FRACTION * largest)
        .then(|| (f, t.lines.get(k).copied().unwrap_or(0)))
}

impl DamperCurve {
    /// Checks a table of stroke velocity [m/s] and force [N] (rebound positive): strictly
    /// increasing in both columns, at least 3 points per branch (v < 0 compression, v > 0
    /// rebound), forces of the velocity's sign, and F = 0 where v = 0 (added when absent).
    pub fn new(t: &Table) -> Result<DamperCurve, TableError> {
        let err = |line: usize, reason: String| TableError {
            file: t.source.clone(),
            line,
            reason,
        };
        let rest = near_zero_rest_force(t).map(|(f, _)| f);
        for k in 0..t.x.len() {
            let (v, mut f) = (t.x[k], t.y[k]);
            if v == 0.0 && rest == Some(f) {
                f = 0.0;
            }
            if v != 0.0 && f.signum() != v.signum() || f != 0.0 && v == 0.0 {
                return Err(t.row_error(k, format!("force {f} N at {v} m/s has the wrong sign (rebound positive, compression negative, zero at rest)")));
            }
            if k > 0 && !(v > t.x[k - 1]) {
                let prev = t.x[k - 1];
                return Err(t.row_error(
                    k,
                    format!("stroke velocities must increase strictly ({v} after {prev})"),
                ));
            }
            if k > 0 && !(f > t.y[k - 1]) {
                let prev = t.y[k - 1];
                return Err(t.row_error(
                    k,
                    format!("the curve is not monotone (force {f} N after {prev} N)"),
                ));
            }
        }
        let comp = t.x.iter().filter(|&&v| v < 0.0).count();
        let reb = t.x.iter().filter(|&&v| v > 0.0).count();
        if comp < 3 || reb < 3 {
            return Err(err(0, format!("each branch needs at least 3 points: {comp} in compression (v < 0), {reb} in rebound (v > 0)")));
        }
        let (mut f, mut v) = (t.y.clone(), t.x.clone());
        if let Some(k) = v.iter().position(|&x| x == 0.0) {
            f[k] = 0.0;
        }
        if !v.contains(&0.0) {
            let k = v.partition_point(|&x| x < 0.0);
            v.insert(k, 0.0);
            f.insert(k, 0.0);
        }
        Ok(DamperCurve {
            inverse: Pchip::new(f, v),
            source: t.source.clone(),
        })
    }

    /// g(F) and dg/dF.
    #[inline]
    pub fn velocity(&self, f: f64) -> (f64, f64) {
        self.inverse.eval(f)
    }

    /// F(v), the root of g(F) = v (bisection on the monotone g).
    pub fn force(&self, v: f64) -> f64 {
        if v == 0.0 {
            return 0.0;
        }
        let (mut lo, mut hi) = (-1.0_f64, 1.0_f64);
        while self.velocity(lo).0 > v {
            lo *= 2.0;
        }
        while self.velocity(hi).0 < v {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.velocity(mid).0 < v {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The force [N] at stroke velocity `v` [m/s] with the four adjusters `d` (d1, d2:
    /// compression low and high speed; d3, d4: rebound) applied around the knee velocities
    /// `v_knee` (compression, rebound) [m/s]: within the knee the table's force times the
    /// low-speed multiplier, beyond it the scaled knee force plus the high-speed multiplier
    /// times the table's force beyond the knee. d = 1 gives the table itself.
    ///
    /// ```
    /// use orca_car_data::{parse_table, DamperCurve, Table};
    /// let (x, y, lines) = parse_table("v,F\n-1,-900\n-0.5,-400\n-0.1,-50\n0.1,60\n0.5,500\n1,1000\n").unwrap();
    /// let c = DamperCurve::new(&Table { source: "dyno.csv".into(), x, y, lines }).unwrap();
    /// let knee = [0.1, 0.1];
    /// assert!((c.scaled_force(0.5, [1.0; 4], knee) - c.force(0.5)).abs() < 1e-9);
    /// // Rebound: d3 = 2 doubles the knee force (60 N), d4 = 0.5 halves what lies beyond it.
    /// let f = c.scaled_force(0.5, [1.0, 1.0, 2.0, 0.5], knee);
    /// assert!((f - (2.0 * 60.0 + 0.5 * (500.0 - 60.0))).abs() < 1e-6);
    /// // Compression within the knee: d1 alone.
    /// assert!((c.scaled_force(-0.05, [3.0, 1.0, 1.0, 1.0], knee) - 3.0 * c.force(-0.05)).abs() < 1e-9);
    /// ```
    pub fn scaled_force(&self, v: f64, d: [f64; 4], v_knee: [f64; 2]) -> f64 {
        let (d_ls, d_hs, vk) = if v >= 0.0 {
            (d[2], d[3], v_knee[1])
        } else {
            (d[0], d[1], -v_knee[0])
        };
        let ft = self.force(v);
        if v.abs() <= vk.abs() {
            d_ls * ft
        } else {
            let fk = self.force(vk);
            d_ls * fk + d_hs * (ft - fk)
        }
    }
}

// ------------------------------------------------------------------------------ road profile

/// A road profile: a natural cubic spline through (X, height) points, flat at the end
/// heights beyond them. `uniform` spacing (the ISO road) finds its segment in O(1).
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    pub x: Vec<f64>,
    /// Per segment: a, b, c, d of a + b u + c u^2 + d u^3, u = X - x[k].
    coef: Vec<[f64; 4]>,
    uniform: Option<f64>,
}

impl Profile {
    /// `x` strictly increasing, at least two points.
    pub fn new(x: Vec<f64>, y: &[f64]) -> Profile {
        let n = x.len();
        let h: Vec<f64> = (0..n - 1).map(|k| x[k + 1] - x[k]).collect();
        // Second derivatives M with M_0 = M_{n-1} = 0 (natural), by the Thomas algorithm.
        let mut m = vec![0.0; n];
        if n > 2 {
            let mut c = vec![0.0; n];
            let mut d = vec![0.0; n];
            for k in 1..n - 1 {
                let a = h[k - 1];
                let b = 2.0 * (h[k - 1] + h[k]);
                let cc = h[k];
                let r = 6.0 * ((y[k + 1] - y[k]) / h[k] - (y[k] - y[k - 1]) / h[k - 1]);
                let denom = b - a * c[k - 1];
                c[k] = cc / denom;
                d[k] = (r - a * d[k - 1]) / denom;
            }
            for k in (1..n - 1).rev() {
                m[k] = d[k] - c[k] * m[k + 1];
            }
        }
        let coef = (0..n - 1)
            .map(|k| {
                let b = (y[k + 1] - y[k]) / h[k] - h[k] * (2.0 * m[k] + m[k + 1]) / 6.0;
                [y[k], b, 0.5 * m[k], (m[k + 1] - m[k]) / (6.0 * h[k])]
            })
            .collect();
        let uniform = {
            let h0 = h[0];
            h.iter()
                .all(|&v| (v - h0).abs() <= 1e-12 * h0)
                .then_some(h0)
        };
        Profile { x, coef, uniform }
    }

    /// Height and its first three derivatives at X.
    #[inline]
    pub fn at(&self, t: f64) -> [f64; 4] {
        let n = self.x.len();
        if t <= self.x[0] {
            return [self.coef[0][0], 0.0, 0.0, 0.0];
        }
        if t >= self.x[n - 1] {
            let [a, b, c, d] = self.coef[n - 2];
            let u = self.x[n - 1] - self.x[n - 2];
            return [a + u * (b + u * (c + u * d)), 0.0, 0.0, 0.0];
        }
        let k = match self.uniform {
            Some(h) => (((t - self.x[0]) / h) as usize).min(n - 2),
            None => self.x.partition_point(|&v| v <= t).clamp(1, n - 1) - 1,
        };
        let [a, b, c, d] = self.coef[k];
        let u = t - self.x[k];
        [
            a + u * (b + u * (c + u * d)),
            b + u * (2.0 * c + 3.0 * u * d),
            2.0 * c + 6.0 * u * d,
            6.0 * d,
        ]
    }

    /// The profile of a measured road: distance [m] from the front wheel centre at t = 0
    /// (strictly increasing, at least 2 points) and height [m].
    pub fn measured(t: &Table) -> Result<Profile, TableError> {
        if t.x.len() < 2 {
            return Err(TableError {
                file: t.source.clone(),
                line: 0,
                reason: "a road profile needs at least 2 points".into(),
            });
        }
        for k in 1..t.x.len() {
            if !(t.x[k] > t.x[k - 1]) {
                return Err(t.row_error(
                    k,
                    format!(
                        "distances must increase strictly ({} after {})",
                        t.x[k],
                        t.x[k - 1]
                    ),
                ));
            }
        }
        Ok(Profile::new(t.x.clone(), &t.y))
    }
}

// ------------------------------------------------------------------------------ ISO 8608

/// Reference spatial frequency of ISO 8608 [cycles/m].
pub const ISO_N0: f64 = 0.1;
/// Lower band limit of the generated road [cycles/m]: the profile is an Ornstein-Uhlenbeck
/// process whose PSD follows G_d(n0) (n/n0)^-2 above it and levels off below (wavelengths
/// over 100 m carry no load changes a car feels).
pub const ISO_N_LOW: f64 = 0.01;
/// Spacing of the generated heights [m]; the spline through them carries wavelengths down to
/// about 0.5 m (n up to 2 cycles/m), shorter ones being enveloped by the tyre.
pub const ISO_SPACING: f64 = 0.1;

/// G_d(n0) of an ISO 8608 class (1 = A .. 8 = H), the class's geometric mean [m^3].
///
/// ```
/// use orca_car_data::iso_gd0;
/// assert_eq!(iso_gd0(1), 16e-6);
/// assert_eq!(iso_gd0(3), 256e-6);
/// assert_eq!(iso_gd0(8), 262144e-6);
/// ```
pub fn iso_gd0(class: i32) -> f64 {
    16e-6 * 4f64.powi(class.clamp(1, 8) - 1)
}

/// SplitMix64: a small, well-studied generator (Steele, Lea & Flood 2014), bit-for-bit
/// reproducible in any process.
///
/// ```
/// use orca_car_data::SplitMix;
/// let (mut a, mut b) = (SplitMix(7), SplitMix(7));
/// assert_eq!(a.next_u64(), b.next_u64());
/// assert!((0.0..=1.0).contains(&a.uniform()));
/// ```
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }
    /// Standard normal (Box-Muller, one of the pair).
    pub fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// The heights of an ISO 8608 road of `class` every [`ISO_SPACING`] over `length` metres,
/// starting level (height 0): the exact discretisation of the Ornstein-Uhlenbeck process
/// dh = -a h dX + s dW with a = 2 pi ISO_N_LOW and s^2 = 2 pi^2 G_d(n0) n0^2, whose one-sided
/// PSD is 2 s^2 / (a^2 + (2 pi n)^2), i.e. G_d(n0) (n0/n)^2 for n >> ISO_N_LOW.
///
/// ```
/// use orca_car_data::iso_heights;
/// let a = iso_heights(3, 7, 100.0);
/// assert_eq!(a.len(), 1001);
/// assert_eq!(a, iso_heights(3, 7, 100.0));
/// assert_ne!(a, iso_heights(3, 8, 100.0));
/// ```
pub fn iso_heights(class: i32, seed: i32, length: f64) -> Vec<f64> {
    let n = (length / ISO_SPACING).ceil().max(1.0) as usize + 1;
    let a = std::f64::consts::TAU * ISO_N_LOW;
    let s2 = 2.0 * std::f64::consts::PI.powi(2) * iso_gd0(class) * ISO_N0 * ISO_N0;
    let phi = (-a * ISO_SPACING).exp();
    let q = (s2 / (2.0 * a) * (1.0 - phi * phi)).sqrt();
    let mut rng = SplitMix(0x4F52_4341_0000_0000 ^ (seed as u64));
    let mut h = Vec::with_capacity(n);
    let mut z = 0.0;
    h.push(z);
    for _ in 1..n {
        z = phi * z + q * rng.normal();
        h.push(z);
    }
    h
}

/// The ISO road as a profile from X = x0 on.
pub fn iso_profile(class: i32, seed: i32, x0: f64, length: f64) -> Profile {
    let h = iso_heights(class, seed, length);
    let x = (0..h.len()).map(|k| x0 + k as f64 * ISO_SPACING).collect();
    Profile::new(x, &h)
}

/// The data a run loads from files at initialisation, kept with the parameters (and in FMU
/// snapshots, so a restore does not read the files again).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Loaded {
    /// Measured damper tables of the front and rear axle.
    pub damper: [Option<Arc<Table>>; 2],
    /// The measured road profile.
    pub road: Option<Arc<Table>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pchip_is_monotone_and_interpolates() {
        let x = vec![-3.0, -1.0, -0.1, 0.0, 0.1, 1.0, 3.0];
        let y = vec![-9.0, -4.0, -1.0, 0.0, 3.0, 8.0, 10.0];
        let p = Pchip::new(x.clone(), y.clone());
        for (a, b) in x.iter().zip(&y) {
            assert!((p.eval(*a).0 - b).abs() < 1e-12);
        }
        let mut last = f64::NEG_INFINITY;
        for k in -400..=400 {
            let (v, d) = p.eval(k as f64 * 0.01);
            assert!(v >= last && d >= 0.0, "{k}");
            // No overshoot: between neighbouring data.
            last = v;
        }
        // Linear extrapolation with the end slopes.
        assert!((p.eval(4.0).0 - (10.0 + 1.0)).abs() < 1e-12);
        assert!((p.eval(-4.0).0 - (-9.0 - 2.5)).abs() < 1e-12);
    }

    #[test]
    fn spline_is_c2_and_interpolates() {
        let x: Vec<f64> = (0..20).map(|k| k as f64 * 0.3).collect();
        let y: Vec<f64> = x.iter().map(|v| (v * 0.7).sin()).collect();
        let p = Profile::new(x.clone(), &y);
        for (a, b) in x.iter().zip(&y) {
            assert!((p.at(*a)[0] - b).abs() < 1e-12);
        }
        for &k in &x[1..19] {
            let (l, r) = (p.at(k - 1e-9), p.at(k + 1e-9));
            assert!((l[1] - r[1]).abs() < 1e-6 && (l[2] - r[2]).abs() < 1e-6);
        }
    }

    #[test]
    fn tables_are_refused_with_the_line() {
        assert_eq!(parse_table("v,F\n0.1,2\nx,3\n").unwrap_err().0, 3);
        assert_eq!(parse_table("0.1,2\n").unwrap_err().0, 1);
        assert_eq!(parse_table("v,F\n1,2,3\n").unwrap_err().0, 2);
        assert!(parse_table("v,F\n1,NaN\n").unwrap_err().1.contains("NaN"));
        let t = |x: &[f64], y: &[f64]| Table {
            source: "t.csv".into(),
            x: x.to_vec(),
            y: y.to_vec(),
            lines: Vec::new(),
        };
        let e = DamperCurve::new(&t(&[-1.0, -0.5, 0.5, 1.0], &[-2.0, -1.0, 1.0, 2.0])).unwrap_err();
        assert!(e.reason.contains("at least 3 points"), "{e}");
        let e = DamperCurve::new(&t(
            &[-1.0, -0.5, -0.1, 0.1, 0.5, 1.0],
            &[-2.0, -1.0, -0.5, 1.0, 0.8, 2.0],
        ))
        .unwrap_err();
        assert!(
            e.reason.contains("not monotone") && e.reason.contains("data row 5"),
            "{e}"
        );
    }

    /// Welch's PSD estimate of the heights at spacing dx (Hann windows of `nseg` samples,
    /// half overlap), one-sided, against frequency in cycles/m.
    fn welch(h: &[f64], dx: f64, nseg: usize) -> Vec<(f64, f64)> {
        let w: Vec<f64> = (0..nseg)
            .map(|k| 0.5 - 0.5 * (std::f64::consts::TAU * k as f64 / nseg as f64).cos())
            .collect();
        let u: f64 = w.iter().map(|v| v * v).sum();
        let twiddle: Vec<(f64, f64)> = (0..nseg)
            .map(|m| (std::f64::consts::TAU * m as f64 / nseg as f64).sin_cos())
            .collect();
        let mut psd = vec![0.0; nseg / 2 + 1];
        let mut count = 0;
        let mut start = 0;
        let mut v = vec![0.0; nseg];
        while start + nseg <= h.len() {
            let seg = &h[start..start + nseg];
            let mean = seg.iter().sum::<f64>() / nseg as f64;
            for k in 0..nseg {
                v[k] = (seg[k] - mean) * w[k];
            }
            for (j, p) in psd.iter_mut().enumerate() {
                let (mut re, mut im) = (0.0, 0.0);
                for k in 0..nseg {
                    let (sin, cos) = twiddle[(j * k) % nseg];
                    re += v[k] * cos;
                    im -= v[k] * sin;
                }
                *p += (re * re + im * im) * 2.0 * dx / u;
            }
            count += 1;
            start += nseg / 2;
        }
        psd.iter()
            .enumerate()
            .map(|(j, p)| (j as f64 / (nseg as f64 * dx), p / count as f64))
            .collect()
    }

    /// Fits log G = log G_d(n0) - w log(n / n0) by least squares over `lo..hi` cycles/m,
    /// on the PSD averaged in log-spaced bins (four per octave), so that every octave of the
    /// band weighs alike; returns (G_d(n0), w).
    fn fit_iso(psd: &[(f64, f64)], lo: f64, hi: f64) -> (f64, f64) {
        let mut pts = Vec::new();
        let mut edge = lo;
        while edge < hi {
            let next = (edge * 2f64.powf(0.25)).min(hi);
            let bin: Vec<&(f64, f64)> = psd
                .iter()
                .filter(|(n, _)| *n >= edge && *n < next)
                .collect();
            if !bin.is_empty() {
                let n = bin.iter().map(|(n, _)| n.ln()).sum::<f64>() / bin.len() as f64;
                let g = bin.iter().map(|(_, g)| g).sum::<f64>() / bin.len() as f64;
                pts.push(((n.exp() / ISO_N0).ln(), g.ln()));
            }
            edge = next;
        }
        let m = pts.len() as f64;
        let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
        let (mx, my) = (sx / m, sy / m);
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
        let slope = sxy / sxx;
        ((my - slope * mx).exp(), -slope)
    }

    /// ISO 8608, as the standard defines a class: G_d(n) = G_d(n0) (n / n0)^-w with w = 2,
    /// a class spanning a factor of two either side of its geometric mean. Over 2 km sampled
    /// every 5 cm, for classes A, C and E and three seeds each, the fit over the band the
    /// docs/own-car.md states (0.02 to 2 cycles/m) gives a waviness w within 2 ± 0.15 and a G_d(n0)
    /// within 25 % of the class's geometric mean (so well inside the class).
    #[test]
    fn iso_roads_have_their_class_psd() {
        let mut seen = Vec::new();
        for class in [1, 3, 5] {
            for seed in [11, 12, 13] {
                let p = iso_profile(class, seed, 0.0, 2000.0);
                let dx = 0.05;
                let h: Vec<f64> = (0..40000).map(|k| p.at(k as f64 * dx)[0]).collect();
                let psd = welch(&h, dx, 2048);
                let (g0, w) = fit_iso(&psd, 0.02, 2.0);
                let ratio = g0 / iso_gd0(class);
                seen.push(format!(
                    "class {class} seed {seed}: w {w:.3}, G0 ratio {ratio:.3}"
                ));
                assert!((1.85..=2.15).contains(&w), "{}", seen.join("; "));
                assert!((0.75..=1.25).contains(&ratio), "{}", seen.join("; "));
            }
        }
        eprintln!("{}", seen.join("\n"));
    }
}
