//! Records the source revision that `armc --version` and every summary.json
//! report: `ARMC_SOURCE_REVISION` from the environment if set (a build from a
//! source archive says where it came from), else the git commit the sources
//! were built from (12 hex digits), with `-modified` when tracked files
//! differed from it, else `unknown`.
//!
//! The script reruns when the checkout's HEAD, branches, packed refs or index
//! change. An edit to a tracked file that is not yet staged does not rerun
//! it by itself (cargo cannot watch the whole tree cheaply); the next commit
//! or `git add` does, and `build-scripts/release` checks the revision before
//! it ships a binary.
use std::path::{Path, PathBuf};
use std::process::Command;

fn git(root: &Path, args: &[&str]) -> Option<String> {
    // --no-optional-locks: `status` must not rewrite the index, which would
    // make this script rerun on every build.
    let out = Command::new("git")
        .arg("--no-optional-locks")
        .arg("-C")
        .arg(root)
        .args(args)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    println!("cargo:rerun-if-env-changed=ARMC_SOURCE_REVISION");
    let root =
        PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it")).join("..");
    let revision = match std::env::var("ARMC_SOURCE_REVISION") {
        Ok(r) if !r.trim().is_empty() => r.trim().to_string(),
        _ => from_git(&root).unwrap_or_else(|| "unknown".to_string()),
    };
    println!("cargo:rustc-env=ARMC_SOURCE_REVISION={revision}");
}

fn from_git(root: &Path) -> Option<String> {
    let commit = git(root, &["rev-parse", "--short=12", "HEAD"])?;
    let git_dir = PathBuf::from(git(root, &["rev-parse", "--absolute-git-dir"])?);
    let mut watched: Vec<PathBuf> = ["HEAD", "index", "packed-refs", "refs/heads"]
        .iter()
        .map(|f| git_dir.join(f))
        .collect();
    if let Some(branch) = git(root, &["symbolic-ref", "-q", "HEAD"]) {
        watched.push(git_dir.join(branch));
    }
    // Only files that exist: cargo reruns a script on every build while a
    // file it watches is missing (a checkout without packed-refs, or whose
    // branch is only in packed-refs).
    for file in watched.iter().filter(|f| f.exists()) {
        println!("cargo:rerun-if-changed={}", file.display());
    }
    let status = git(root, &["status", "--porcelain", "--untracked-files=no"])?;
    Some(if status.is_empty() {
        commit
    } else {
        format!("{commit}-modified")
    })
}
