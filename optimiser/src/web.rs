//! Self-contained HTML report pages that work offline: plotly.js (shipped inside the plotly
//! crate) written once per report folder, figures given to it as JSON (from plotly's Rust
//! types, or as raw traces for what those types lack: `splom`, `parcoords`), data embedded
//! as JSON, and the project's own scripts for tables and linked selection.

use anyhow::{Context, Result};
use serde_json::Value;
use std::fmt::Write as _;
use std::path::Path;
use std::sync::OnceLock;

/// The file name of the plotly.js copy beside every report page.
pub const PLOTLY_FILE: &str = "plotly.min.js";

/// The report script: design table (sort, filter), linked Pareto plot, parallel coordinates
/// and setup panel of the optimise report.
pub const REPORT_JS: &str = include_str!("web/report.js");

const STYLE: &str = include_str!("web/report.css");

/// plotly.js as the plotly crate embeds it (its `offline_js_sources`, without MathJax).
///
/// ```
/// let js = orca_optimiser::web::plotly_js();
/// assert!(js.contains("plotly.js v") && js.len() > 1_000_000);
/// assert!(!js.contains("</script>"));
/// ```
pub fn plotly_js() -> &'static str {
    static JS: OnceLock<String> = OnceLock::new();
    JS.get_or_init(|| {
        let all = plotly::Plot::offline_js_sources();
        let open = "<script type=\"text/javascript\">";
        let start = all.find(open).map_or(0, |k| k + open.len());
        let end = all[start..]
            .find("</script>")
            .map_or(all.len(), |k| start + k);
        all[start..end].to_string()
    })
}

/// Writes `dir/plotly.min.js` unless an identical copy is there.
pub fn write_plotly(dir: &Path) -> Result<()> {
    let path = dir.join(PLOTLY_FILE);
    let js = plotly_js();
    if std::fs::metadata(&path).is_ok_and(|m| m.len() == js.len() as u64) {
        return Ok(());
    }
    crate::files::write_atomic(&path, js.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

/// JSON for a `<script>` element: `</` is written `<\/` so no string closes the element.
///
/// ```
/// use orca_optimiser::web::script_json;
/// assert_eq!(script_json(&serde_json::json!({"a": "</script>"})), r#"{"a":"<\/script>"}"#);
/// ```
pub fn script_json(v: &Value) -> String {
    serde_json::to_string(v)
        .unwrap_or_else(|_| "null".into())
        .replace("</", "<\\/")
}

/// Escapes text for HTML.
///
/// ```
/// assert_eq!(orca_optimiser::web::esc("a < b & \"c\""), "a &lt; b &amp; &quot;c&quot;");
/// ```
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Four significant digits, as the report tables show numbers.
///
/// ```
/// use orca_optimiser::web::sig4;
/// assert_eq!(sig4(0.8190123), "0.8190");
/// assert_eq!(sig4(12345.6), "12350");
/// assert_eq!(sig4(-0.000123456), "-0.0001235");
/// assert_eq!(sig4(0.0), "0");
/// assert_eq!(sig4(f64::NAN), "NaN");
/// ```
pub fn sig4(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    let mag = x.abs().log10().floor() as i32;
    let decimals = (3 - mag).max(0) as usize;
    let scale = 10f64.powi(mag - 3);
    let rounded = (x / scale).round() * scale;
    // Rounding may carry into the next decade (9.9996 -> 10.00): recompute the decimals.
    let mag2 = rounded.abs().log10().floor() as i32;
    let decimals = if mag2 > mag {
        decimals.saturating_sub(1)
    } else {
        decimals
    };
    format!("{rounded:.decimals$}")
}

/// A design variable's value as the pages show it: a variable with discrete values (clicks,
/// `step` given) as the whole number or multiple of its step it is, any other with four
/// significant digits ([`sig4`]).
///
/// ```
/// use orca_optimiser::web::value_text;
/// assert_eq!(value_text(2.0, Some(1.0)), "2");
/// assert_eq!(value_text(24.0, Some(1.0)), "24");
/// assert_eq!(value_text(0.5, Some(0.25)), "0.5");
/// assert_eq!(value_text(1.491523, None), "1.492");
/// assert_eq!(value_text(24.0, None), "24.00");
/// ```
pub fn value_text(x: f64, step: Option<f64>) -> String {
    match step {
        Some(h) if h > 0.0 && x.is_finite() && ((x / h).round() * h - x).abs() <= 1e-9 * h => {
            // The shortest decimal that reads back as the value, never an exponent.
            let text = format!("{x}");
            if text.contains('e') {
                sig4(x)
            } else {
                text
            }
        }
        _ => sig4(x),
    }
}

/// The first clause of a variable's description, as a table's "meaning" column shows it
/// (up to the first comma, semicolon or parenthesis).
///
/// ```
/// use orca_optimiser::web::brief;
/// assert_eq!(brief("Front adjuster d1: low-speed compression multiplier"), "Front adjuster d1: low-speed compression multiplier");
/// assert_eq!(brief("Rear lsc adjuster of the map, clicks from closed (-1: reference)"), "Rear lsc adjuster of the map");
/// ```
pub fn brief(description: &str) -> &str {
    let end = description
        .find([',', ';', '('])
        .unwrap_or(description.len());
    description[..end].trim_end()
}

/// One HTML page of a report: headings, text, tables, static figures and plotly figures.
///
/// ```
/// use orca_optimiser::web::Page;
/// let dir = std::env::temp_dir().join(format!("orca-web-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let mut page = Page::new("demo");
/// page.heading("A figure");
/// page.figure(&serde_json::json!([{"type": "scatter", "x": [0, 1], "y": [1, 0]}]),
///             &serde_json::json!({"title": {"text": "line"}}));
/// page.write(&dir, "demo.html").unwrap();
/// let html = std::fs::read_to_string(dir.join("demo.html")).unwrap();
/// assert!(html.contains("src=\"plotly.min.js\"") && html.contains("Plotly.newPlot"));
/// assert!(!html.contains("http"), "no external address");
/// assert!(dir.join("plotly.min.js").exists());
/// ```
pub struct Page {
    title: String,
    body: String,
    scripts: String,
    figures: usize,
}

impl Page {
    pub fn new(title: &str) -> Page {
        Page {
            title: title.to_string(),
            body: String::new(),
            scripts: String::new(),
            figures: 0,
        }
    }

    /// A section heading with an anchor id.
    pub fn heading(&mut self, text: &str) {
        let id: String = text
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '-'
                }
            })
            .collect();
        let _ = writeln!(self.body, "<h2 id=\"{}\">{}</h2>", esc(&id), esc(text));
    }

    pub fn subheading(&mut self, text: &str) {
        let _ = writeln!(self.body, "<h3>{}</h3>", esc(text));
    }

    pub fn paragraph(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", esc(text));
    }

    /// Markup written as given (the caller escapes what it takes from data).
    pub fn raw(&mut self, html: &str) {
        self.body.push_str(html);
        self.body.push('\n');
    }

    /// A static table; cells are text.
    pub fn table(&mut self, header: &[String], rows: &[Vec<String>]) {
        let _ = write!(self.body, "<div class=\"tablewrap\"><table><thead><tr>");
        for h in header {
            let _ = write!(self.body, "<th>{}</th>", esc(h));
        }
        let _ = writeln!(self.body, "</tr></thead><tbody>");
        for r in rows {
            let _ = write!(self.body, "<tr>");
            for c in r {
                let _ = write!(self.body, "<td>{}</td>", esc(c));
            }
            let _ = writeln!(self.body, "</tr>");
        }
        let _ = writeln!(self.body, "</tbody></table></div>");
    }

    /// Inlines an SVG file's content (the static figures).
    pub fn svg(&mut self, path: &Path) {
        if let Ok(svg) = std::fs::read_to_string(path) {
            let start = svg.find("<svg").unwrap_or(0);
            let _ = writeln!(self.body, "<div class=\"fig\">{}</div>", &svg[start..]);
        }
    }

    /// A plotly figure from traces and a layout; returns its element id.
    pub fn figure(&mut self, data: &Value, layout: &Value) -> String {
        self.figures += 1;
        let id = format!("figure-{}", self.figures);
        let _ = writeln!(self.body, "<div class=\"plot\" id=\"{id}\"></div>");
        let _ = writeln!(
            self.scripts,
            "Plotly.newPlot('{id}', {}, {}, {{responsive: true, displaylogo: false}});",
            script_json(data),
            script_json(layout)
        );
        id
    }

    /// A figure built with plotly's Rust types.
    pub fn plot(&mut self, plot: &plotly::Plot) -> String {
        let v: Value = serde_json::from_str(&plot.to_json()).unwrap_or(Value::Null);
        self.figure(&v["data"], &v["layout"])
    }

    /// Embeds `value` as the global constant `name` for the page's scripts.
    pub fn data(&mut self, name: &str, value: &Value) {
        let _ = writeln!(self.scripts, "const {name} = {};", script_json(value));
    }

    /// Script run after the page's figures and data are in place.
    pub fn script(&mut self, js: &str) {
        self.scripts.push_str(js);
        self.scripts.push('\n');
    }

    /// Writes the page as `dir/file`, and plotly.js beside it when the page draws with it.
    pub fn write(&self, dir: &Path, file: &str) -> Result<()> {
        let plotly = self.figures > 0 || self.scripts.contains("Plotly");
        if plotly {
            write_plotly(dir)?;
        }
        let script = if plotly {
            format!("<script src=\"{PLOTLY_FILE}\"></script>\n")
        } else {
            String::new()
        };
        let page = format!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{t}</title>\n<style>{STYLE}</style>\n{script}</head>\n<body><h1>{t}</h1>\n{b}\n<script>\n{s}document.documentElement.dataset.scripts = \"done\";\n</script>\n</body></html>\n",
            t = esc(&self.title),
            b = self.body,
            s = self.scripts,
        );
        let path = dir.join(file);
        crate::files::write_atomic(&path, page.as_bytes())
            .with_context(|| format!("writing {}", path.display()))
    }
}
