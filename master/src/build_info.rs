//! Which build made a result: the workspace's version (one version for the
//! crates, the FMUs' `version` attribute and the wheel) and the source
//! revision recorded by `master/build.rs`.

/// The workspace version (`[workspace.package] version` in Cargo.toml).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The git commit the sources were built from (12 hex digits, `-modified`
/// when tracked files differed from it), `ARMC_SOURCE_REVISION` where the
/// build set it, or `unknown`.
pub const SOURCE_REVISION: &str = env!("ARMC_SOURCE_REVISION");

/// `VERSION (source SOURCE_REVISION)`, what `--version` prints after the
/// program's name.
pub const LONG_VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (source ",
    env!("ARMC_SOURCE_REVISION"),
    ")"
);
