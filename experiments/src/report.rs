//! `OUT/index.html`: one self-contained page per experiment run (no network
//! needed to view it: the images are beside it, linked relatively, and the
//! page has no scripts), with the tables, the figures, the system of each
//! case (linked), the versions and the command that made it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use armc_fmi2_xml::escape;

/// One section of the page: a heading, an optional link to the system that
/// ran it, and its figures (paths relative to the page).
pub struct Section {
    /// The heading.
    pub title: String,
    /// The SSP system of the run, relative to the page.
    pub system: Option<String>,
    /// The figures, relative to the page, each with its title as alt text.
    pub figures: Vec<(String, String)>,
}

/// The path of `p` relative to `base` (a directory that contains it).
pub fn relative(p: &Path, base: &Path) -> String {
    p.strip_prefix(base)
        .unwrap_or(p)
        .to_string_lossy()
        .replace('\\', "/")
}

/// The figure's title from its description beside it (`fig.json`), or its
/// file name.
pub fn figure_title(png: &Path) -> String {
    std::fs::read_to_string(armc_master::plot::Figure::description_path(png))
        .ok()
        .and_then(|s| serde_json::from_str::<armc_master::plot::Figure>(&s).ok())
        .map(|f| f.title)
        .unwrap_or_else(|| png.file_name().unwrap_or_default().to_string_lossy().into())
}

/// Inline Markdown of a table cell or paragraph: `code` and **bold**.
fn inline(text: &str) -> String {
    let mut out = String::new();
    for (i, part) in text.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{}</code>", escape(part));
        } else {
            for (j, p) in escape(part).split("**").enumerate() {
                if j % 2 == 1 {
                    let _ = write!(out, "<b>{p}</b>");
                } else {
                    out.push_str(p);
                }
            }
        }
    }
    out
}

/// The Markdown the experiments write (headings, paragraphs, pipe tables)
/// as HTML.
pub fn markdown_html(md: &str) -> String {
    let mut out = String::new();
    let mut table: Vec<Vec<String>> = Vec::new();
    let flush = |table: &mut Vec<Vec<String>>, out: &mut String| {
        if table.is_empty() {
            return;
        }
        out.push_str("<table>\n");
        for (i, row) in table.iter().enumerate() {
            let tag = if i == 0 { "th" } else { "td" };
            out.push_str("<tr>");
            for c in row {
                let _ = write!(out, "<{tag}>{}</{tag}>", inline(c));
            }
            out.push_str("</tr>\n");
        }
        out.push_str("</table>\n");
        table.clear();
    };
    for line in md.lines() {
        let l = line.trim();
        if l.starts_with('|') {
            let cells: Vec<String> = l
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect();
            if !cells
                .iter()
                .all(|c| c.chars().all(|ch| ch == '-' || ch == ':'))
            {
                table.push(cells);
            }
            continue;
        }
        flush(&mut table, &mut out);
        if l.is_empty() {
            continue;
        }
        let level = l.chars().take_while(|c| *c == '#').count();
        if (1..=6).contains(&level) && l[level..].starts_with(' ') {
            let h = (level + 1).min(6);
            let _ = writeln!(out, "<h{h}>{}</h{h}>", inline(l[level..].trim()));
        } else {
            let _ = writeln!(out, "<p>{}</p>", inline(l));
        }
    }
    flush(&mut table, &mut out);
    out
}

/// The page: `title`, the command line and versions, the tables (Markdown),
/// then each section.
pub fn index_html(title: &str, command: &str, tables_md: &str, sections: &[Section]) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n\
<style>body{{font-family:sans-serif;max-width:75em;margin:2em auto;line-height:1.4}}\
table{{border-collapse:collapse;font-size:90%}}td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}\
img{{max-width:100%;border:1px solid #ddd;margin:4px 0}}code{{background:#f4f4f4}}</style>\n</head>\n<body>\n\
<h1>{t}</h1>\n<p>Made by <code>{c}</code> with {v} (source {r}).</p>\n<nav><ul>\n",
        t = escape(title),
        c = escape(command),
        v = escape(&format!("armc {}", armc_master::build_info::VERSION)),
        r = escape(armc_master::build_info::SOURCE_REVISION),
    );
    out.push_str("<li><a href=\"#tables\">Tables</a></li>\n");
    for (i, s) in sections.iter().enumerate() {
        let _ = writeln!(out, "<li><a href=\"#s{i}\">{}</a></li>", escape(&s.title));
    }
    out.push_str("</ul></nav>\n<section id=\"tables\">\n<h2>Tables</h2>\n");
    out.push_str(&markdown_html(tables_md));
    out.push_str("</section>\n");
    for (i, s) in sections.iter().enumerate() {
        let _ = writeln!(out, "<section id=\"s{i}\">\n<h2>{}</h2>", escape(&s.title));
        if let Some(sys) = &s.system {
            let _ = writeln!(out, "<p>System: <a href=\"{0}\">{0}</a></p>", escape(sys));
        }
        for (src, alt) in &s.figures {
            let _ = writeln!(
                out,
                "<figure><img src=\"{}\" alt=\"{}\"></figure>",
                escape(src),
                escape(alt)
            );
        }
        out.push_str("</section>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// Writes `index.html` into `dir` and returns its path.
pub fn write_index(dir: &Path, html: &str) -> Result<PathBuf, String> {
    let path = dir.join("index.html");
    std::fs::write(&path, html).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tables, headings and inline code become their HTML; text is escaped.
    #[test]
    fn markdown_tables_and_headings() {
        let h = markdown_html("# A & B\n\ntext `x<y`\n\n| a | b |\n|---|---|\n| **1** | 2 |\n");
        assert!(h.contains("<h2>A &amp; B</h2>"), "{h}");
        assert!(h.contains("<code>x&lt;y</code>"), "{h}");
        assert!(h.contains("<tr><th>a</th><th>b</th></tr>"), "{h}");
        assert!(h.contains("<td><b>1</b></td>"), "{h}");
        assert!(!h.contains("---"));
    }
}
