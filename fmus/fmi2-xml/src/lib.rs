//! # armc-fmi2-xml
//!
//! `modeldescriptions/<Model>.xml` is the one source of truth for an FMU's
//! variables. This crate reads such a file, checks it against the FMI 2.0 rules
//! the layer relies on (NOTES section 2), and generates the Rust side from it at
//! build time, so the two cannot drift. The packager uses the same reader to
//! write each FMU's documentation.

pub mod codegen;
pub mod dom;
pub mod model_description;

pub use model_description::{ModelDescription, ScalarVariable, VarType};

use std::path::Path;

/// Reads and checks the model description at `path`.
pub fn read(path: &Path) -> Result<ModelDescription, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    ModelDescription::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Escapes `text` for an XML (or HTML) attribute value or element text.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// For an FMU crate's `build.rs`: generates `$OUT_DIR/model_description.rs`
/// from the XML at `xml` (relative to the crate's manifest directory), for
/// `include!(concat!(env!("OUT_DIR"), "/model_description.rs"))`. A bad XML
/// fails the build with the reason.
pub fn build_script(xml: &str) {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("run by cargo");
    let out_dir = std::env::var("OUT_DIR").expect("run by cargo");
    let path = Path::new(&manifest).join(xml);
    println!("cargo::rerun-if-changed={}", path.display());
    let version = std::env::var("CARGO_PKG_VERSION").expect("run by cargo");
    let result = read(&path)
        .and_then(|md| check_version(&md, &version).map(|()| md))
        .and_then(|md| codegen::generate(&md, xml));
    match result {
        Ok(code) => {
            let target = Path::new(&out_dir).join("model_description.rs");
            std::fs::write(&target, code).unwrap_or_else(|e| panic!("{}: {e}", target.display()));
        }
        Err(e) => panic!("model description check failed: {e}"),
    }
}

/// The FMU's `version` attribute is the workspace's version (one version for
/// the crates, the FMUs and the wheel): `crate_version` is the crate's
/// `CARGO_PKG_VERSION`. `build-scripts/set-version` changes both.
pub fn check_version(md: &ModelDescription, crate_version: &str) -> Result<(), String> {
    match md.version.as_deref() {
        Some(v) if v == crate_version => Ok(()),
        Some(v) => Err(format!(
            "{}: version=\"{v}\" but the workspace's version is {crate_version} \
             (Cargo.toml [workspace.package]); build-scripts/set-version sets both",
            md.model_name
        )),
        None => Err(format!(
            "{}: no version attribute; it must be the workspace's version {crate_version}",
            md.model_name
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn phantom() -> ModelDescription {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modeldescriptions/PhantomPlant.xml");
        read(&path).unwrap()
    }

    #[test]
    fn the_version_must_be_the_workspace_version() {
        let md = phantom();
        // The FMU crates' version is the workspace's, as this crate's is.
        check_version(&md, env!("CARGO_PKG_VERSION")).unwrap();
        let e = check_version(&md, "9.9.9").unwrap_err();
        let ours = format!("version=\"{}\"", env!("CARGO_PKG_VERSION"));
        assert!(e.contains(&ours) && e.contains("9.9.9"), "{e}");
        let mut none = md.clone();
        none.version = None;
        assert!(
            check_version(&none, "9.9.9")
                .unwrap_err()
                .contains("no version")
        );
    }

    #[test]
    fn phantom_plant_description_is_read() {
        let md = phantom();
        assert_eq!(md.model_identifier, "PhantomPlant");
        assert_eq!(md.variables.len(), 28);
        assert!(md.flag("canGetAndSetFMUstate"));
        assert_eq!(md.outputs.len(), 9);
        assert_eq!(md.outputs[0].dependencies, Some(vec![]));
    }

    #[test]
    fn generated_code_names_every_variable() {
        let code = codegen::generate(&phantom(), "PhantomPlant.xml").unwrap();
        assert!(
            code.contains("pub const TORQUE1: ::armc_fmi2::RealRef = ::armc_fmi2::RealRef(0);")
        );
        assert!(code.contains("start: Some(0.0005_f64)"));
    }

    fn with(xml_edit: impl Fn(String) -> String) -> Result<ModelDescription, String> {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modeldescriptions/PhantomPlant.xml");
        ModelDescription::parse(&xml_edit(std::fs::read_to_string(path).unwrap()))
    }

    #[test]
    fn broken_descriptions_are_refused_with_the_reason() {
        let e = with(|s| s.replace("valueReference=\"23\"", "valueReference=\"25\"")).unwrap_err();
        assert!(e.contains("without gaps"), "{e}");
        let e =
            with(|s| s.replacen("<Unknown index=\"9\" dependencies=\"\"/>", "", 1)).unwrap_err();
        assert!(e.contains("Outputs"), "{e}");
        let e = with(|s| s.replace("<Real unit=\"N.mm\" start=\"0\"/>", "<Real unit=\"N.mm\"/>"))
            .unwrap_err();
        assert!(e.contains("needs a start value"), "{e}");
        let e = with(|s| {
            s.replace(
                "start=\"0.0005\" min=\"1e-05\"",
                "start=\"0.5\" min=\"1e-05\"",
            )
        })
        .unwrap_err();
        assert!(e.contains("outside [min, max]"), "{e}");
        let e = with(|s| s.replace("name=\"logAll\"", "name=\"logEverything\"")).unwrap_err();
        assert!(e.contains("logAll"), "{e}");
        let e = with(|s| s.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"")).unwrap_err();
        assert!(e.contains("FMI 2.0"), "{e}");
    }

    #[test]
    fn const_names() {
        assert_eq!(codegen::const_name("torque1"), "TORQUE1");
        assert_eq!(codegen::const_name("a.b[2]"), "A_B_2_");
        assert_eq!(codegen::const_name("3x"), "_3X");
    }
}
