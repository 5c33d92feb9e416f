//! `fmu-package`: packages one built FMU.
//!
//! ```text
//! fmu-package --root DIR --lib-dir DIR [--win64-lib-dir DIR] --licenses DIR --out-dir DIR MODEL...
//! ```
//!
//! For each MODEL (a model name) it reads `ROOT/modeldescriptions/MODEL.xml`,
//! takes `LIB_DIR/lib<model_identifier in snake case>.so` (the FMU crate's
//! cdylib), `ROOT/fmus/<model in kebab case>/doc/model.html` and, where present,
//! that crate's `resources/` directory, and writes `OUT_DIR/MODEL.fmu` with
//! `modelDescription.xml`, `binaries/linux64/<model_identifier>.so`,
//! `documentation/index.html` and `resources/…`; with `--win64-lib-dir` also
//! `binaries/win64/<model_identifier>.dll` from `WIN64_LIB_DIR/<model
//! identifier in snake case>.dll` (the crate's cdylib built for Windows).
//! `documentation/licenses/` (the FMI convention) carries the licence:
//! `LICENSES/LICENSE-MIT`, `LICENSES/LICENSE-APACHE`, the standard library's
//! `LICENSES/RUST-STANDARD-LIBRARY.html` and `LICENSES/MODEL.md` as
//! `THIRD-PARTY-NOTICES.md` (written by build-scripts/third_party_notices.py
//! from Cargo.lock). `ROOT` is the directory that
//! holds `modeldescriptions/` and `fmus/` (the workspace, or `tests` for the
//! test FMUs).
//!
//! With `--page-dir DIR` (and `--root`) it writes each model's page of the
//! user guide, `DIR/MODEL.md`, instead: the text of `documentation/index.html`
//! without its HTML head and licence links (`bash build-scripts/docs`).

mod documentation;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use armc_packager::archive::{self, Entries};

/// `PhantomPlant` → `phantom_plant` (the cdylib's file stem).
fn snake(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn add_dir(entries: &mut Entries, dir: &Path, prefix: &str) -> Result<(), String> {
    let mut items: Vec<_> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    items.sort_by_key(|e| e.file_name());
    for item in items {
        let name = item.file_name().to_string_lossy().into_owned();
        let path = item.path();
        let entry = format!("{prefix}/{name}");
        if path.is_dir() {
            add_dir(entries, &path, &entry)?;
        } else {
            entries.insert(entry, (read(&path)?, false));
        }
    }
    Ok(())
}

/// Where the built libraries are: linux64 always, win64 where built.
struct LibDirs {
    linux64: PathBuf,
    win64: Option<PathBuf>,
}

/// The files of `documentation/licenses/`: (name in the FMU, name in the
/// licences directory; `None` for the model's own notice, `MODEL.md`).
const LICENCE_FILES: [(&str, Option<&str>); 4] = [
    ("LICENSE-MIT", Some("LICENSE-MIT")),
    ("LICENSE-APACHE", Some("LICENSE-APACHE")),
    (
        "RUST-STANDARD-LIBRARY.html",
        Some("RUST-STANDARD-LIBRARY.html"),
    ),
    ("THIRD-PARTY-NOTICES.md", None),
];

/// A model's description (checked: its name and the workspace's version),
/// its crate directory and its `doc/model.html` fragment.
struct Sources {
    md: armc_fmi2_xml::ModelDescription,
    xml_path: PathBuf,
    crate_dir: PathBuf,
    doc_html: String,
}

fn sources(root: &Path, model: &str) -> Result<Sources, String> {
    let xml_path = root.join("modeldescriptions").join(format!("{model}.xml"));
    let md = armc_fmi2_xml::read(&xml_path)?;
    if md.model_name != model {
        return Err(format!(
            "{}: modelName is '{}', not '{model}'",
            xml_path.display(),
            md.model_name
        ));
    }
    // The FMU's version is the packager's, the workspace's (one version).
    armc_fmi2_xml::check_version(&md, env!("CARGO_PKG_VERSION"))
        .map_err(|e| format!("{}: {e}", xml_path.display()))?;
    let crate_dir = root.join("fmus").join(snake(model).replace('_', "-"));
    let doc = crate_dir.join("doc").join("model.html");
    let doc_html = String::from_utf8(read(&doc)?).map_err(|e| format!("{}: {e}", doc.display()))?;
    Ok(Sources {
        md,
        xml_path,
        crate_dir,
        doc_html,
    })
}

/// The platforms a shipped FMU carries (build-scripts/build-fmus builds both
/// where the machine has the Windows toolchain).
const SHIPPED_PLATFORMS: [&str; 2] = ["linux64", "win64"];

/// Writes the model's page of the user guide, `PAGE_DIR/MODEL.md`.
fn guide_page(root: &Path, page_dir: &Path, model: &str) -> Result<PathBuf, String> {
    let s = sources(root, model)?;
    let page = documentation::guide_page(&s.md, &s.doc_html, &SHIPPED_PLATFORMS);
    std::fs::create_dir_all(page_dir).map_err(|e| format!("{}: {e}", page_dir.display()))?;
    let out = page_dir.join(format!("{model}.md"));
    std::fs::write(&out, page).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(out)
}

fn package(
    root: &Path,
    libs: &LibDirs,
    licences: &Path,
    out_dir: &Path,
    model: &str,
) -> Result<PathBuf, String> {
    let Sources {
        md,
        xml_path,
        crate_dir,
        doc_html,
    } = sources(root, model)?;
    let lib = libs
        .linux64
        .join(format!("lib{}.so", snake(&md.model_identifier)));

    let mut entries = Entries::new();
    entries.insert("modelDescription.xml".into(), (read(&xml_path)?, false));
    entries.insert(
        format!("binaries/linux64/{}.so", md.model_identifier),
        (
            read(&lib).map_err(|e| format!("{e} (build the crate in release mode first)"))?,
            true,
        ),
    );
    if let Some(dir) = &libs.win64 {
        let dll = dir.join(format!("{}.dll", snake(&md.model_identifier)));
        entries.insert(
            format!("binaries/win64/{}.dll", md.model_identifier),
            (
                read(&dll).map_err(|e| format!("{e} (build the crate for win64 first)"))?,
                true,
            ),
        );
    }
    entries.insert(
        "documentation/index.html".into(),
        (
            documentation::index_html(
                &md,
                &doc_html,
                if libs.win64.is_some() {
                    &SHIPPED_PLATFORMS
                } else {
                    &["linux64"]
                },
            )
            .into_bytes(),
            false,
        ),
    );
    for (name, source) in LICENCE_FILES {
        let path = licences.join(source.map_or_else(|| format!("{model}.md"), str::to_owned));
        let bytes = read(&path)
            .map_err(|e| format!("{e} (build-scripts/third_party_notices.py writes it)"))?;
        entries.insert(format!("documentation/licenses/{name}"), (bytes, false));
    }
    let resources = crate_dir.join("resources");
    if resources.is_dir() {
        add_dir(&mut entries, &resources, "resources")?;
    }
    let bytes = archive::zip_bytes(&entries)?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let out = out_dir.join(format!("{model}.fmu"));
    std::fs::write(&out, bytes).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(out)
}

fn run(args: &[String]) -> Result<(), String> {
    let usage = "usage: fmu-package --root DIR --lib-dir DIR [--win64-lib-dir DIR] --licenses DIR --out-dir DIR MODEL...\n       fmu-package --root DIR --page-dir DIR MODEL...";
    let (mut root, mut lib_dir, mut out_dir, mut models) = (None, None, None, Vec::new());
    let mut licences = None;
    let mut win64 = None;
    let mut page_dir = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{a} needs a value; {usage}"))
        };
        match a.as_str() {
            "--root" => root = Some(PathBuf::from(value()?)),
            "--lib-dir" => lib_dir = Some(PathBuf::from(value()?)),
            "--win64-lib-dir" => win64 = Some(PathBuf::from(value()?)),
            "--out-dir" => out_dir = Some(PathBuf::from(value()?)),
            "--licenses" => licences = Some(PathBuf::from(value()?)),
            "--page-dir" => page_dir = Some(PathBuf::from(value()?)),
            s if s.starts_with("--") => return Err(format!("unknown option {s}; {usage}")),
            s => models.push(s.to_owned()),
        }
    }
    if models.is_empty() {
        return Err(format!("no model named; {usage}"));
    }
    if let (Some(root), Some(page_dir)) = (&root, &page_dir) {
        for m in models {
            let out = guide_page(root, page_dir, &m).map_err(|e| format!("{m}: {e}"))?;
            println!("{}", out.display());
        }
        return Ok(());
    }
    let (Some(root), Some(lib_dir), Some(out_dir), Some(licences)) =
        (root, lib_dir, out_dir, licences)
    else {
        return Err(usage.to_owned());
    };
    let libs = LibDirs {
        linux64: lib_dir,
        win64,
    };
    for m in models {
        let out =
            package(&root, &libs, &licences, &out_dir, &m).map_err(|e| format!("{m}: {e}"))?;
        println!("{}", out.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-package: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        assert_eq!(snake("PhantomPlant"), "phantom_plant");
        assert_eq!(snake("EcgDetector"), "ecg_detector");
        assert_eq!(snake("RhmpcController"), "rhmpc_controller");
    }
}
