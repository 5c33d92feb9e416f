//! `armc pack SYSTEM --out X.ssp`: a system and every file it references as
//! one self-contained SSP archive, as SSP 1.0 lays it out:
//! `SystemStructure.ssd` at the root and the referenced FMUs and parameter
//! files under `resources/`, the `source` attributes rewritten to those
//! paths (relative to the SSD, so they resolve inside the archive in any
//! tool). Written reproducibly (the packager's zip writer: sorted entries,
//! fixed timestamps), so the same system gives the same bytes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use armc_fmi2_xml::{dom, escape};
use armc_packager::archive::{Entries, zip_bytes};

use crate::error::MasterError;

fn err(path: &Path, m: impl Into<String>) -> MasterError {
    MasterError::system(format!("{}: {}", path.display(), m.into()))
}

/// What [`pack`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct Packed {
    /// The archive.
    pub path: PathBuf,
    /// Its entries, in archive order: the SSD first, then each resource with
    /// the file it came from.
    pub entries: Vec<(String, Option<PathBuf>)>,
}

/// The SSD of `system`: an `.ssd` file or a directory holding
/// `SystemStructure.ssd`.
fn ssd_of(system: &Path) -> Result<PathBuf, MasterError> {
    if system.is_dir() {
        return Ok(system.join("SystemStructure.ssd"));
    }
    match system.extension().and_then(|e| e.to_str()) {
        Some("ssd") => Ok(system.to_owned()),
        Some("ssp") => Err(err(system, "is an .ssp archive already")),
        _ => Err(err(
            system,
            "a system to pack is an .ssd file or a directory holding SystemStructure.ssd",
        )),
    }
}

/// Packs `system` into the `.ssp` archive `out`.
pub fn pack(system: &Path, out: &Path) -> Result<Packed, MasterError> {
    let ssd = ssd_of(system)?;
    let text = std::fs::read_to_string(&ssd).map_err(|e| err(&ssd, e.to_string()))?;
    let doc = dom::parse(&text).map_err(|e| err(&ssd, e))?;
    let base = ssd.parent().unwrap_or(Path::new("."));
    // Each referenced file once: archive name -> file; source as written ->
    // archive name.
    let mut files: BTreeMap<String, PathBuf> = BTreeMap::new();
    let mut renamed: BTreeMap<String, String> = BTreeMap::new();
    // In document order: the first file of a name keeps it.
    let mut stack = vec![doc.root()];
    while let Some(e) = stack.pop() {
        let children: Vec<_> = e.children().collect();
        stack.extend(children.into_iter().rev());
        if !matches!(e.local_name(), "Component" | "ParameterBinding") {
            continue;
        }
        let Some(source) = e.attr("source") else {
            continue;
        };
        // A device's address is no file to pack.
        if renamed.contains_key(source) || source.starts_with("udp://") {
            continue;
        }
        let relative = source.strip_prefix("file:").unwrap_or(source);
        let file = base.join(relative);
        let file = file.canonicalize().map_err(|e2| {
            err(
                &ssd,
                format!(
                    "line {}: <{}> source '{source}' ({}): {e2}",
                    e.line(),
                    e.name(),
                    file.display()
                ),
            )
        })?;
        let stem = file
            .file_name()
            .and_then(|n| n.to_str())
            .ok_or_else(|| err(&file, "the file name is not UTF-8"))?;
        let mut name = format!("resources/{stem}");
        let mut k = 1;
        while files.get(&name).is_some_and(|f| *f != file) {
            k += 1;
            name = format!("resources/{k}-{stem}");
        }
        files.insert(name.clone(), file);
        renamed.insert(source.to_owned(), name);
    }
    // The attributes rewritten where they stand, so the SSD keeps its
    // formatting, annotations and comments.
    let mut packed_text = text.clone();
    for (source, name) in &renamed {
        let old = format!("source=\"{}\"", escape(source));
        if !packed_text.contains(&old) {
            return Err(err(
                &ssd,
                format!("source '{source}' is not written as source=\"…\""),
            ));
        }
        packed_text = packed_text.replace(&old, &format!("source=\"{}\"", escape(name)));
    }
    let mut entries = Entries::new();
    entries.insert(
        "SystemStructure.ssd".to_owned(),
        (packed_text.into_bytes(), false),
    );
    let mut listed = vec![("SystemStructure.ssd".to_owned(), None)];
    for (name, file) in &files {
        let bytes = std::fs::read(file).map_err(|e| err(file, e.to_string()))?;
        entries.insert(name.clone(), (bytes, false));
        listed.push((name.clone(), Some(file.clone())));
    }
    let bytes = zip_bytes(&entries).map_err(|e| err(out, e))?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| err(dir, e.to_string()))?;
    }
    std::fs::write(out, bytes).map_err(|e| err(out, e.to_string()))?;
    Ok(Packed {
        path: out.to_owned(),
        entries: listed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" name="s" version="1.0">
  <ssd:System name="root">
    <ssd:ParameterBindings><ssd:ParameterBinding source="p/values.ssv"/></ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="a" source="fmus/A.fmu"/>
      <ssd:Component name="b" source="fmus/A.fmu"/>
      <ssd:Component name="c" source="other/A.fmu"/>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;

    fn tree() -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        for (f, body) in [
            ("fmus/A.fmu", "one"),
            ("other/A.fmu", "two"),
            ("p/values.ssv", "<ssv/>"),
        ] {
            let p = dir.path().join(f);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, body).unwrap();
        }
        std::fs::write(dir.path().join("sys.ssd"), SSD).unwrap();
        dir
    }

    #[test]
    fn every_referenced_file_goes_under_resources_once_and_the_sources_follow() {
        let dir = tree();
        let out = dir.path().join("out/s.ssp");
        let packed = pack(&dir.path().join("sys.ssd"), &out).unwrap();
        let names: Vec<&str> = packed.entries.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "SystemStructure.ssd",
                "resources/2-A.fmu",
                "resources/A.fmu",
                "resources/values.ssv"
            ]
        );
        let mut z = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let mut text = String::new();
        std::io::Read::read_to_string(&mut z.by_name("SystemStructure.ssd").unwrap(), &mut text)
            .unwrap();
        assert_eq!(text.matches("source=\"resources/A.fmu\"").count(), 2);
        assert_eq!(text.matches("source=\"resources/2-A.fmu\"").count(), 1);
        assert!(text.contains("source=\"resources/values.ssv\""));
        let mut two = String::new();
        std::io::Read::read_to_string(&mut z.by_name("resources/2-A.fmu").unwrap(), &mut two)
            .unwrap();
        assert_eq!(two, "two");
        // Reproducible: the same system, the same bytes.
        let again = dir.path().join("again.ssp");
        pack(&dir.path().join("sys.ssd"), &again).unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&again).unwrap());
    }

    #[test]
    fn a_missing_file_is_named_and_nothing_is_written() {
        let dir = tree();
        std::fs::remove_file(dir.path().join("other/A.fmu")).unwrap();
        let out = dir.path().join("s.ssp");
        let e = pack(&dir.path().join("sys.ssd"), &out)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("source 'other/A.fmu'") && e.contains("line 8"),
            "{e}"
        );
        assert!(!out.exists());
        let e = pack(&out, &dir.path().join("x.ssp"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("is an .ssp archive already"), "{e}");
    }
}
