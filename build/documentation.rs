//! The variable table of the FMU's `documentation/index.html`, filled into its template.

use super::*;

pub(crate) fn documentation(template: &str, t: &Table, vars: &[Assigned], guid: &str) -> String {
    let mut rows = String::new();
    for a in vars {
        let v = a.var;
        let val = |x: &Option<toml::Value>| {
            x.as_ref()
                .map(|x| {
                    if v.base == "Real" {
                        real(num(x))
                    } else if v.base == "String" {
                        format!("\"{}\"", text(x))
                    } else {
                        format!("{}", x)
                    }
                })
                .unwrap_or_default()
        };
        writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.base,
            a.vr,
            v.causality,
            v.variability,
            esc(v.unit.as_deref().unwrap_or("")),
            esc(&val(&v.start)),
            esc(&val(&v.min)),
            esc(&val(&v.max)),
            esc(&v.desc),
            esc(v.src.as_deref().unwrap_or(""))
        )
        .unwrap();
    }
    template
        .replace("{{VARIABLE_ROWS}}", &rows)
        .replace("{{GUID}}", guid)
        .replace("{{MODEL_NAME}}", &esc(&t.model.name))
        .replace("{{VERSION}}", &esc(&t.model.version))
}
