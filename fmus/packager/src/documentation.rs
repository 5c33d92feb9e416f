//! `documentation/index.html`: the model's own page (equations, sources) and the
//! variable table generated from the model description.

use std::fmt::Write;

use armc_fmi2_xml::{ModelDescription, escape};

fn cell(v: &Option<String>) -> String {
    v.as_deref().map(escape).unwrap_or_default()
}

/// The whole page: `model_html` is the model's fragment, inserted as written.
pub fn index_html(md: &ModelDescription, model_html: &str, platforms: &[&str]) -> String {
    let mut out = String::new();
    let name = escape(&md.model_name);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n\
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto;line-height:1.4}}\
table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;text-align:left;vertical-align:top}}\
code,pre{{background:#f4f4f4}}</style>\n</head>\n<body>\n<h1>{name}</h1>\n"
    );
    if let Some(d) = &md.description {
        let _ = writeln!(out, "<p>{}</p>", escape(d));
    }
    let _ = writeln!(
        out,
        "<p>FMI 2.0 Co-Simulation; model identifier <code>{}</code>; GUID <code>{}</code>{}; binaries for {}.</p>",
        escape(&md.model_identifier),
        escape(&md.guid),
        md.version
            .as_deref()
            .map(|v| format!("; version {}", escape(v)))
            .unwrap_or_default(),
        platforms
            .iter()
            .map(|p| format!("<code>{p}</code>"))
            .collect::<Vec<_>>()
            .join(" and ")
    );
    let _ = writeln!(
        out,
        "<p>Licence: MIT OR Apache-2.0 (<a href=\"licenses/LICENSE-MIT\">LICENSE-MIT</a>, \
<a href=\"licenses/LICENSE-APACHE\">LICENSE-APACHE</a>); what its binaries link in and under \
which licences: <a href=\"licenses/THIRD-PARTY-NOTICES.md\">THIRD-PARTY-NOTICES.md</a>.</p>"
    );
    out.push_str(model_html);
    let _ = writeln!(
        out,
        "\n<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th><th>initial</th><th>start</th><th>min</th><th>max</th><th>unit</th><th>meaning</th></tr>"
    );
    for v in &md.variables {
        let _ = writeln!(
            out,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{:?}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            v.value_reference,
            v.var_type.name(),
            v.causality,
            v.variability,
            v.initial,
            cell(&v.start),
            cell(&v.min),
            cell(&v.max),
            cell(&v.unit),
            cell(&v.description)
        );
    }
    let _ = writeln!(out, "</table>\n<h2>Capabilities</h2>\n<table>");
    for (k, v) in &md.co_simulation {
        let _ = writeln!(
            out,
            "<tr><td><code>{}</code></td><td>{}</td></tr>",
            escape(k),
            escape(v)
        );
    }
    let _ = writeln!(out, "</table>");
    if let Some(de) = &md.default_experiment {
        let f = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            out,
            "<h2>Default experiment</h2>\n<p>start {} s, stop {} s, step {} s.</p>",
            f(de.start_time),
            f(de.stop_time),
            f(de.step_size)
        );
    }
    let _ = writeln!(out, "</body>\n</html>");
    out
}
