//! The files an optimisation or simulation leaves behind: CSV tables, the JSON summary, and
//! the choice of the paper's "set1" and "set2" from a Pareto front.

use crate::pareto::Individual;
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::Path;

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
    crate::run::write_atomic(path, s.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Shortest text that reads back as the same f64.
pub fn num(x: f64) -> String {
    format!("{x}")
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

/// set1: best w1 with w2 <= 1; set2: best w2 with w1 <= 1 (the paper's choice).
pub fn pick_sets(front: &[Individual]) -> (Option<Individual>, Option<Individual>) {
    let best = |k: usize, other: usize| {
        front
            .iter()
            .filter(|d| d.f.len() == 2 && d.f[other] <= 1.0)
            .min_by(|a, b| a.f[k].total_cmp(&b.f[k]).then(a.id.cmp(&b.id)))
            .cloned()
    };
    (best(0, 1), best(1, 0))
}

/// A small HTML page showing figures and tables, self-contained (SVGs inlined).
pub struct Html {
    body: String,
    title: String,
}

impl Html {
    pub fn new(title: &str) -> Html {
        Html {
            body: String::new(),
            title: title.to_string(),
        }
    }

    pub fn heading(&mut self, text: &str) {
        let _ = writeln!(self.body, "<h2>{}</h2>", esc(text));
    }

    pub fn paragraph(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", esc(text));
    }

    pub fn table(&mut self, header: &[String], rows: &[Vec<String>]) {
        let _ = write!(self.body, "<table><tr>");
        for h in header {
            let _ = write!(self.body, "<th>{}</th>", esc(h));
        }
        let _ = writeln!(self.body, "</tr>");
        for r in rows {
            let _ = write!(self.body, "<tr>");
            for c in r {
                let _ = write!(self.body, "<td>{}</td>", esc(c));
            }
            let _ = writeln!(self.body, "</tr>");
        }
        let _ = writeln!(self.body, "</table>");
    }

    /// Inlines an SVG file's content.
    pub fn svg(&mut self, path: &Path) {
        if let Ok(svg) = std::fs::read_to_string(path) {
            let start = svg.find("<svg").unwrap_or(0);
            let _ = writeln!(self.body, "<div class=\"fig\">{}</div>", &svg[start..]);
        }
    }

    pub fn write(&self, path: &Path) -> Result<()> {
        let page = format!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{t}</title>\n<style>body{{font-family:sans-serif;max-width:75em;margin:2em auto}}table{{border-collapse:collapse;font-size:.85em}}td,th{{border:1px solid #bbb;padding:2px 6px}}th{{background:#eee}}.fig{{display:inline-block;margin:.5em}}</style></head>\n<body><h1>{t}</h1>\n{b}</body></html>\n",
            t = esc(&self.title),
            b = self.body
        );
        crate::run::write_atomic(path, page.as_bytes())
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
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
        let front = vec![
            ind([0.7, 1.3], 0),
            ind([0.82, 0.99], 1),
            ind([0.95, 0.9], 2),
            ind([1.05, 0.85], 3),
        ];
        let (s1, s2) = pick_sets(&front);
        assert_eq!(s1.unwrap().id, 1);
        assert_eq!(s2.unwrap().id, 2);
        assert_eq!(quote("a,b"), "\"a,b\"");
        assert_eq!(num(0.1), "0.1");
    }
}
