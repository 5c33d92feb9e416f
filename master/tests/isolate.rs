//! `armc run --isolate` (issue 37, item 4): each FMU instance in a child
//! process of `armc host-fmu`. On tests/systems/feedback.ssd (the integrator
//! against TestGain, 0.01 s steps), the gain made to segfault, abort, call
//! exit(3) or hang at t = 0.5 s (TestGain's failMode 4, 5, 6, 3): the run
//! reports the component, the call and the time, keeps its results to 0.5 s,
//! and leaves no child behind; unharmed, the isolated run gives the
//! in-process run's results byte for byte, and a set refused by the FMU is
//! named with its call and time as in-process. One test: the children of this
//! process are counted, so nothing else may run beside it.

mod common;

use std::path::{Path, PathBuf};
use std::time::Duration;

use armc_master::{Assignment, RunOptions, load, run};
use common::{out_dir, root};

/// This process's live children (from /proc: each process's parent).
fn children() -> Vec<String> {
    let me = std::process::id().to_string();
    let mut v = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(stat) = std::fs::read_to_string(e.path().join("stat")) else {
            continue;
        };
        // pid (comm) state ppid ...: comm may hold spaces, so split after ')'.
        let Some(rest) = stat.rsplit_once(')').map(|(_, r)| r) else {
            continue;
        };
        let f: Vec<&str> = rest.split_whitespace().collect();
        if f.get(1) == Some(&me.as_str()) {
            v.push(format!("{} ({})", e.file_name().to_string_lossy(), f[0]));
        }
    }
    v
}

fn isolated(out: &Path) -> RunOptions {
    let mut o = RunOptions::new(out);
    o.isolate = Some(PathBuf::from(env!("CARGO_BIN_EXE_armc")));
    o
}

fn last_time(out: &Path) -> f64 {
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    text.lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn isolated_instances_survive_crashes_and_change_no_result() {
    let fmus = root().join("dist/test-fmus");
    assert!(
        fmus.join("TestGain.fmu").is_file(),
        "run build-scripts/build-fmus first"
    );
    let system = load(&root().join("tests/systems/feedback.ssd")).unwrap();

    // Unharmed: the same bytes as in-process.
    let (here, apart) = (out_dir("here"), out_dir("apart"));
    assert!(run(&system, &RunOptions::new(&here)).error.is_none());
    let outcome = run(&system, &isolated(&apart));
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    assert_eq!(
        std::fs::read(here.join("results.csv")).unwrap(),
        std::fs::read(apart.join("results.csv")).unwrap()
    );

    // A set's failure (its reply is read at the next call that waits) is
    // named as in-process: chain.ssd with the sine at 1e308, gain2 refuses
    // its infinite input at t = 0.18 s (see systems.rs).
    let out = out_dir("refused-set");
    let mut o = isolated(&out);
    o.sets
        .push(Assignment::parse("sine.amplitude=1e308").unwrap());
    let e = run(&load(&root().join("tests/systems/chain.ssd")).unwrap(), &o)
        .error
        .expect("gain2 refuses an infinite input");
    assert_eq!(
        (e.component.as_deref(), e.call.as_deref(), e.time),
        (Some("gain2"), Some("fmi2SetReal"), Some(0.18)),
        "{e}"
    );
    assert!(e.message.contains("not finite"), "{e}");
    assert_eq!(children(), Vec::<String>::new(), "after a refused set");

    for (mode, says) in [
        (4, "was killed by signal 11 (SIGSEGV: a segmentation fault)"),
        (5, "was killed by signal 6 (SIGABRT: abort())"),
        (6, "exited with status 3 (the FMU called exit())"),
        (
            3,
            "did not return within 1 s (--call-time-limit); its process was killed",
        ),
    ] {
        let out = out_dir(&format!("mode{mode}"));
        let mut o = isolated(&out);
        o.call_time_limit = Some(Duration::from_secs(1));
        for (v, x) in [("failAt", "0.5"), ("failMode", &mode.to_string())] {
            o.sets
                .push(Assignment::parse(&format!("gain.{v}={x}")).unwrap());
        }
        let e = run(&system, &o).error.expect("the gain's process fails");
        assert_eq!(
            (e.component.as_deref(), e.call.as_deref(), e.time),
            (Some("gain"), Some("fmi2DoStep"), Some(0.5)),
            "{e}"
        );
        assert!(e.message.contains(says), "mode {mode}: {e}");
        assert_eq!(
            last_time(&out),
            0.5,
            "mode {mode}: the results to 0.5 s are kept"
        );
        let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
        assert!(
            summary.contains("component 'gain', fmi2DoStep at t = 0.5 s"),
            "{summary}"
        );
        // The integrator's child was shut down, the gain's is gone.
        assert_eq!(children(), Vec::<String>::new(), "mode {mode}");
    }
}
