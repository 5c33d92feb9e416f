//! One SSP system per closed-loop case: the base system (`armc_loop.ssd` or
//! `armc_loop_whisker.ssd`) with the case's parameters as SSP parameter
//! bindings, FMU sources relative to where the file is written, so that each
//! case also opens in another tool (OMSimulator) with the same values.

use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

use armc_fmi2_xml::{VarType, escape};
use armc_master::SystemSpec;
use armc_master::simulation::Assignment;

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// A file name for a case: lower case, runs of other characters as one `-`.
pub fn slug(name: &str) -> String {
    let mut s = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('-') {
            s.push('-');
        }
    }
    s.trim_matches('-').to_owned()
}

/// `to` relative to directory `from` (both made absolute, `..` resolved).
fn relative(from: &Path, to: &Path) -> Result<PathBuf, String> {
    let parts = |p: &Path| -> Result<Vec<std::ffi::OsString>, String> {
        let abs = std::path::absolute(p).map_err(|e| format!("{}: {e}", p.display()))?;
        let mut v = Vec::new();
        for c in abs.components() {
            match c {
                Component::ParentDir => {
                    v.pop();
                }
                Component::Normal(s) => v.push(s.to_owned()),
                _ => {}
            }
        }
        Ok(v)
    };
    let (f, t) = (parts(from)?, parts(to)?);
    let common = f.iter().zip(&t).take_while(|(a, b)| a == b).count();
    let mut out = PathBuf::new();
    for _ in common..f.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    Ok(out)
}

/// The types of the parameters `sets` name, from the FMUs' descriptions.
pub fn parameter_types(
    system: &SystemSpec,
    sets: &[String],
) -> Result<BTreeMap<(String, String), VarType>, String> {
    let mut types = BTreeMap::new();
    let mut loaded = BTreeMap::new();
    for s in sets {
        let a = Assignment::parse(s).map_err(err)?;
        let comp = system
            .components
            .iter()
            .find(|c| c.name == a.component)
            .ok_or_else(|| format!("{s}: no component '{}' in {}", a.component, system.name))?;
        if !loaded.contains_key(&comp.name) {
            let fmu = armc_master::component::load_fmu(&comp.source, &comp.name).map_err(err)?;
            loaded.insert(comp.name.clone(), fmu.md);
        }
        let md = &loaded[&comp.name];
        let v = md
            .variable(&a.variable)
            .ok_or_else(|| format!("{s}: {} has no variable '{}'", comp.name, a.variable))?;
        types.insert((a.component, a.variable), v.var_type);
    }
    Ok(types)
}

/// One `<ssd:Connection>` of a system: start and end element and connector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Connection<'a> {
    /// `startElement`.
    pub start_element: &'a str,
    /// `startConnector`.
    pub start_connector: &'a str,
    /// `endElement`.
    pub end_element: &'a str,
    /// `endConnector`.
    pub end_connector: &'a str,
}

impl<'a> Connection<'a> {
    /// The connection a line of an SSD holds, if it holds one.
    pub fn parse(line: &'a str) -> Option<Connection<'a>> {
        let at = line.find("<ssd:Connection ")?;
        let element = &line[at..];
        let attr = |name: &str| -> Option<&'a str> {
            let key = format!(" {name}=\"");
            let from = element.find(&key)? + key.len();
            let len = element[from..].find('"')?;
            Some(&element[from..from + len])
        };
        Some(Connection {
            start_element: attr("startElement")?,
            start_connector: attr("startConnector")?,
            end_element: attr("endElement")?,
            end_connector: attr("endConnector")?,
        })
    }
}

/// `text` without the connection lines `keep` refuses (a connection per line,
/// as our systems are written).
pub fn prune_connections(text: &str, keep: impl Fn(&Connection<'_>) -> bool) -> String {
    text.split_inclusive('\n')
        .filter(|line| Connection::parse(line).is_none_or(|c| keep(&c)))
        .collect()
}

/// Writes `dir/<slug>.ssd`: `base` (read from its file) with `sets` bound as
/// parameters, the connections `keep` refuses left out, named and described
/// for the case. Returns the path.
pub fn write(
    base: &SystemSpec,
    case: &str,
    sets: &[String],
    types: &BTreeMap<(String, String), VarType>,
    keep: impl Fn(&Connection<'_>) -> bool,
    dir: &Path,
) -> Result<PathBuf, String> {
    let text =
        std::fs::read_to_string(&base.path).map_err(|e| format!("{}: {e}", base.path.display()))?;
    let mut text = prune_connections(&text, keep);
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    // Sources relative to the new file.
    let base_dir = base.path.parent().unwrap_or(Path::new("."));
    for c in &base.components {
        let old = format!("source=\"{}\"", relative(base_dir, &c.source)?.display());
        let new = format!("source=\"{}\"", relative(dir, &c.source)?.display());
        text = text.replace(&old, &new);
    }
    // The parameters, per component: one binding a variable (SSP does not say
    // which of two wins, so tools may differ), the case's value replacing the
    // base system's.
    let mut per: BTreeMap<String, Vec<(String, String)>> = BTreeMap::new();
    for s in sets {
        let a = Assignment::parse(s).map_err(err)?;
        let ty = types
            .get(&(a.component.clone(), a.variable.clone()))
            .ok_or_else(|| format!("{s}: no type"))?;
        let line = format!(
            "                  <ssv:Parameter name=\"{}\"><ssv:{} value=\"{}\"/></ssv:Parameter>\n",
            escape(&a.variable),
            ty.name(),
            escape(&a.value)
        );
        let bindings = per.entry(a.component.clone()).or_default();
        bindings.retain(|(v, _)| *v != a.variable);
        bindings.push((a.variable, line));
    }
    for (comp, bindings) in per {
        let open = format!("<ssd:Component name=\"{comp}\"");
        let find_component = |text: &str| -> Result<(usize, usize), String> {
            let start = text
                .find(&open)
                .ok_or_else(|| format!("{}: no component {comp}", base.path.display()))?;
            let end = start
                + text[start..].find("</ssd:Component>").ok_or_else(|| {
                    format!("{}: component {comp} not closed", base.path.display())
                })?;
            Ok((start, end))
        };
        let mut lines = String::new();
        for (var, line) in bindings {
            let (start, end) = find_component(&text)?;
            let bound = format!("<ssv:Parameter name=\"{}\">", escape(&var));
            match text[start..end].find(&bound) {
                // The base system binds it: its line is replaced.
                Some(i) => {
                    let at = text[..start + i].rfind('\n').map_or(start + i, |n| n + 1);
                    let to = at + text[at..].find('\n').map_or(text.len() - at, |n| n + 1);
                    text.replace_range(at..to, &line);
                }
                None => lines.push_str(&line),
            }
        }
        if lines.is_empty() {
            continue;
        }
        let (start, end) = find_component(&text)?;
        let element = &text[start..end];
        let (at, insert) = match element.find("</ssv:Parameters>") {
            // At the start of the closing tag's line.
            Some(i) => (
                text[..start + i].rfind('\n').map_or(start + i, |n| n + 1),
                lines,
            ),
            None => (
                end,
                format!(
                    "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              \
                     <ssv:ParameterSet version=\"1.0\" name=\"parameters\">\n                <ssv:Parameters>\n{lines}                \
                     </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          \
                     </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n      "
                ),
            ),
        };
        text.insert_str(at, &insert);
    }
    let slug = slug(case);
    text = text.replacen(
        &format!("name=\"{}\" version=\"1.0\"", base.name),
        &format!("name=\"{}\" version=\"1.0\"", slug.replace('-', "_")),
        1,
    );
    text = text.replacen(
        "description=\"",
        &format!(
            "description=\"Closed-loop case '{}' (armc-experiments closed-loop): ",
            escape(case)
        ),
        1,
    );
    if !text.contains("xmlns:ssv=") {
        text = text.replacen(
            "xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"",
            "xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n  \
             xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"",
            1,
        );
    }
    let path = dir.join(format!("{slug}.ssd"));
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    const LINE: &str = "      <ssd:Connection startElement=\"est\" startConnector=\"estimateX12\" \
                        endElement=\"ctrl\" endConnector=\"yEst1_12\"/>\n";

    #[test]
    fn a_connection_line_parses_into_its_four_names() {
        assert_eq!(
            Connection::parse(LINE),
            Some(Connection {
                start_element: "est",
                start_connector: "estimateX12",
                end_element: "ctrl",
                end_connector: "yEst1_12",
            })
        );
        assert_eq!(Connection::parse("  <ssd:Connector name=\"a\"/>\n"), None);
    }

    /// A parameter the base system binds is bound once, to the case's value
    /// (rhmpc-ecg-period-4-4.ssd bound previewLength 200 and then 0).
    #[test]
    fn a_case_parameter_replaces_the_base_binding_of_the_same_name() {
        let dir = tempfile::tempdir().unwrap();
        let base_path = dir.path().join("base.ssd");
        let base_text = "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
                         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" name=\"base\" version=\"1.0\" description=\"d\">
  <ssd:System name=\"root\">
    <ssd:Elements>
      <ssd:Component name=\"heart\" source=\"H.fmu\">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version=\"1.0\" name=\"parameters\">
                <ssv:Parameters>
                  <ssv:Parameter name=\"previewLength\"><ssv:Integer value=\"200\"/></ssv:Parameter>
                  <ssv:Parameter name=\"seed\"><ssv:Integer value=\"1\"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
";
        std::fs::write(&base_path, base_text).unwrap();
        let base = armc_master::load(&base_path).unwrap();
        let sets = vec![
            "heart.previewLength=0".to_owned(),
            "heart.rate=1.5".to_owned(),
            "heart.rate=2".to_owned(),
        ];
        let mut types = BTreeMap::new();
        types.insert(("heart".into(), "previewLength".into()), VarType::Integer);
        types.insert(("heart".into(), "rate".into()), VarType::Real);
        let out = write(&base, "case", &sets, &types, |_| true, dir.path()).unwrap();
        let text = std::fs::read_to_string(&out).unwrap();
        assert_eq!(text.matches("name=\"previewLength\"").count(), 1, "{text}");
        assert!(text.contains("<ssv:Parameter name=\"previewLength\"><ssv:Integer value=\"0\"/>"));
        assert_eq!(text.matches("name=\"rate\"").count(), 1, "{text}");
        assert!(text.contains("<ssv:Parameter name=\"rate\"><ssv:Real value=\"2\"/>"));
        assert!(text.contains("name=\"seed\"><ssv:Integer value=\"1\"/>"));
        let again = armc_master::load(&out).unwrap();
        let names: Vec<&str> = again.components[0]
            .parameters
            .iter()
            .map(|(n, _)| n.as_str())
            .collect();
        assert_eq!(names, ["previewLength", "seed", "rate"]);
    }

    #[test]
    fn pruning_drops_only_the_refused_connection_lines() {
        let text = format!("<a>\n{LINE}{}</a>\n", LINE.replace("12", "3"));
        let kept = prune_connections(&text, |c| c.start_connector != "estimateX12");
        assert_eq!(kept, format!("<a>\n{}</a>\n", LINE.replace("12", "3")));
        assert_eq!(prune_connections(&text, |_| true), text);
    }
}
