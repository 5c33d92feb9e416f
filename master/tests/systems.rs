//! The master on the test systems of tests/systems (FMUs from
//! dist/test-fmus, built by build-scripts/build-fmus), each against its closed
//! form: a discrete feedback loop, feedthrough ordering against the Jacobi lag,
//! multi-rate hold, algebraic-loop detection, failure reporting, parameter
//! overrides, file-driven inputs, .ssp archives and sweeps.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use armc_master::results::Format;
use armc_master::{Assignment, Mode, RunOptions, load, run};
use common::{out_dir, root};

fn system(name: &str) -> PathBuf {
    let fmus = root().join("dist/test-fmus");
    assert!(
        fmus.join("TestGain.fmu").is_file(),
        "{} is empty: run build-scripts/build-fmus first",
        fmus.display()
    );
    root().join("tests/systems").join(name)
}

/// results.csv as (header, rows).
fn results(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[i]).collect()
}

fn run_ok(name: &str, tweak: impl FnOnce(&mut RunOptions)) -> (Vec<String>, Vec<Vec<f64>>) {
    let out = out_dir(name);
    let mut o = RunOptions::new(&out);
    tweak(&mut o);
    let outcome = run(&load(&system(name)).unwrap(), &o);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    results(&out)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

/// x[n+1] = x[n] + h k x[n] with x0 = 1, k = -2, h = 0.01 (Gauss-Seidel: the
/// gain's feedthrough refreshes u at the same t): x[n] = (1 + k h)^n.
#[test]
fn feedback_loop_follows_its_closed_form() {
    let (h, rows) = run_ok("feedback.ssd", |_| {});
    let (t, x, y) = (
        column(&h, &rows, "time"),
        column(&h, &rows, "int.x"),
        column(&h, &rows, "gain.y"),
    );
    assert_eq!(rows.len(), 101);
    for n in 0..=100 {
        // Time is t0 + n·h, never accumulated.
        assert_eq!(t[n].to_bits(), (n as f64 * 0.01).to_bits(), "t[{n}]");
        let want = 0.98f64.powi(n as i32);
        assert!(close(x[n], want, 1e-12), "x[{n}] = {} vs {want}", x[n]);
        assert!(close(y[n], -2.0 * want, 1e-12));
    }
}

/// Jacobi: the gain's output lags one step, so x[n+1] = x[n] + h k x[n-1] with
/// x[-1] = x[0] (the initialization propagates x0): the roots of
/// r² = r + h k give x[n] = A r1^n + B r2^n.
#[test]
fn feedback_loop_in_jacobi_lags_one_step() {
    let (h, rows) = run_ok("feedback.ssd", |o| o.mode = Mode::Jacobi);
    let x = column(&h, &rows, "int.x");
    let (hk, x0) = (0.01 * -2.0, 1.0);
    let d = (1.0f64 + 4.0 * hk).sqrt();
    let (r1, r2) = ((1.0 + d) / 2.0, (1.0 - d) / 2.0);
    let x1 = x0 + hk * x0;
    // A + B = x0, A r1 + B r2 = x1
    let b = (x1 - r1 * x0) / (r2 - r1);
    let a = x0 - b;
    for (n, xn) in x.iter().enumerate() {
        let want = a * r1.powi(n as i32) + b * r2.powi(n as i32);
        assert!(close(*xn, want, 1e-11), "x[{n}] = {xn} vs {want}");
    }
}

/// sine -> gain1 (k = 2) -> gain2 (k = 3), both gains with direct feedthrough:
/// Gauss-Seidel delivers 6 sin(2π t) at the same t; Jacobi two steps later.
#[test]
fn feedthrough_order_against_jacobi_lag() {
    let s = |t: f64| (2.0 * std::f64::consts::PI * t).sin();
    let (h, rows) = run_ok("chain.ssd", |_| {});
    let y = column(&h, &rows, "gain2.y");
    for (n, yn) in y.iter().enumerate() {
        assert!(
            (yn - 6.0 * s(n as f64 * 0.01)).abs() < 1e-12,
            "GS y[{n}] = {yn}"
        );
    }
    let (h, rows) = run_ok("chain.ssd", |o| o.mode = Mode::Jacobi);
    let y = column(&h, &rows, "gain2.y");
    for (n, yn) in y.iter().enumerate().skip(2) {
        assert!(
            (yn - 6.0 * s((n - 2) as f64 * 0.01)).abs() < 1e-12,
            "Jacobi y[{n}] = {yn}"
        );
    }
}

/// A sine communicating every 4 base steps, read by a gain at every step, read
/// by a gain every 5 steps: each sees the slower signal held (zero-order hold).
#[test]
fn slower_components_are_held_between_their_steps() {
    let s = |n: usize| (2.0 * std::f64::consts::PI * 2.0 * n as f64 * 0.01).sin();
    let (h, rows) = run_ok("multirate.ssd", |_| {});
    let (fast, slow) = (column(&h, &rows, "fast.y"), column(&h, &rows, "slow.y"));
    for n in 0..=100 {
        let held4 = s(4 * (n / 4));
        assert!(
            (fast[n] - held4).abs() < 1e-12,
            "fast[{n}] = {} vs {held4}",
            fast[n]
        );
        let held5 = s(4 * ((5 * (n / 5)) / 4));
        assert!(
            (slow[n] - held5).abs() < 1e-12,
            "slow[{n}] = {} vs {held5}",
            slow[n]
        );
    }
}

#[test]
fn an_algebraic_loop_is_an_error_naming_the_cycle() {
    let out = out_dir("loop");
    let outcome = run(&load(&system("loop.ssd")).unwrap(), &RunOptions::new(&out));
    let e = outcome.error.expect("a loop is refused").to_string();
    assert!(
        e.contains("algebraic loop") && e.contains("g1.y -> g2.u -> g2.y -> g1.u -> g1.y"),
        "{e}"
    );
    // Jacobi breaks the loop with its one-step delay.
    let mut o = RunOptions::new(&out);
    o.mode = Mode::Jacobi;
    assert!(run(&load(&system("loop.ssd")).unwrap(), &o).error.is_none());
}

/// The gain fails from t = 0.5 s: the error names the component, the call and
/// the time, carries the FMU's reason, and the rows up to 0.5 s stay on disk.
#[test]
fn a_failing_component_is_reported_and_results_are_kept() {
    let out = out_dir("failing");
    let outcome = run(
        &load(&system("failing.ssd")).unwrap(),
        &RunOptions::new(&out),
    );
    let e = outcome.error.expect("the gain fails");
    assert_eq!(
        (e.component.as_deref(), e.call.as_deref(), e.time),
        (Some("gain"), Some("fmi2DoStep"), Some(0.5))
    );
    assert!(e.message.contains("failAt = 0.5 s reached"), "{e}");
    let (h, rows) = results(&out);
    let t = column(&h, &rows, "time");
    assert_eq!(*t.last().unwrap(), 0.5);
    let x = column(&h, &rows, "int.x");
    assert!(close(x[50], 0.98f64.powi(50), 1e-12));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(
        summary["error"]
            .as_str()
            .unwrap()
            .contains("component 'gain', fmi2DoStep at t = 0.5 s")
    );
    assert_eq!(summary["steps"], 50);
}

/// A set refused in the stepping loop (not a step) is named the same way: on
/// chain.ssd with the sine's amplitude at 1e308, gain1 (k = 2) overflows to
/// infinity once 2e308 sin(2 pi t) exceeds f64::MAX = 1.797e308, that is for
/// t > asin(0.8988) / (2 pi) = 0.1784 s; on the 0.01 s grid first at t = 0.18 s,
/// where gain2's FMU refuses the non-finite input. The rows up to 0.17 s stay.
#[test]
fn a_refused_input_in_the_loop_names_the_set_and_its_time() {
    let out = out_dir("refused-set");
    let mut o = RunOptions::new(&out);
    o.sets
        .push(Assignment::parse("sine.amplitude=1e308").unwrap());
    let outcome = run(&load(&system("chain.ssd")).unwrap(), &o);
    let e = outcome.error.expect("gain2 refuses an infinite input");
    assert_eq!(
        (e.component.as_deref(), e.call.as_deref(), e.time),
        (Some("gain2"), Some("fmi2SetReal"), Some(0.18)),
        "{e}"
    );
    assert!(e.message.contains("not finite"), "{e}");
    let (h, rows) = results(&out);
    let t = column(&h, &rows, "time");
    assert!((t.last().unwrap() - 0.17).abs() < 1e-12, "{t:?}");
}

/// failing.ssd with the gain's failMode set: the run, its error and the rows
/// kept, each row checked to be complete (as many fields as the header).
fn fail_with_mode(
    mode: i32,
    edit: impl FnOnce(&mut RunOptions),
) -> (armc_master::MasterError, Vec<f64>, serde_json::Value) {
    let out = out_dir(&format!("fail-mode-{mode}"));
    let mut o = RunOptions::new(&out);
    o.sets
        .push(Assignment::parse(&format!("gain.failMode={mode}")).unwrap());
    edit(&mut o);
    let outcome = run(&load(&system("failing.ssd")).unwrap(), &o);
    let e = outcome.error.expect("the gain fails");
    // Every failure names the gain's step from t = 0.5 s.
    assert_eq!(
        (e.component.as_deref(), e.call.as_deref(), e.time),
        (Some("gain"), Some("fmi2DoStep"), Some(0.5))
    );
    let (h, rows) = results(&out);
    assert!(rows.iter().all(|r| r.len() == h.len()), "a partial row");
    let summary =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    (e, column(&h, &rows, "int.x"), summary)
}

/// fmi2Discard mid-run (the gain's failMode 1): this fixed-step master cannot
/// retry a step, so the run stops there, as for fmi2Error, and says why.
/// x[n] = 0.98^n up to the 50 steps before t = 0.5 s (as above).
#[test]
fn a_component_that_discards_mid_run_is_reported_and_results_are_kept() {
    let (e, x, summary) = fail_with_mode(1, |_| {});
    assert!(e.message.contains("returned fmi2Discard"), "{e}");
    assert!(e.message.contains("failAt = 0.5 s reached"), "{e}");
    assert_eq!(x.len(), 51);
    assert!(close(x[50], 0.98f64.powi(50), 1e-12));
    assert_eq!(summary["steps"], 50);
}

/// fmi2Fatal mid-run (failMode 2): reported, results kept, and the FMU's
/// instances abandoned rather than freed (FMI 2.0, 2.1.3: no further call to
/// any instance after fmi2Fatal).
#[test]
fn a_component_that_is_fatal_mid_run_is_reported_and_abandoned() {
    let (e, x, summary) = fail_with_mode(2, |_| {});
    assert!(
        e.message.contains("returned fmi2Fatal") && e.message.contains("abandoned"),
        "{e}"
    );
    assert_eq!(x.len(), 51);
    assert!(summary["error"].as_str().unwrap().contains("fmi2Fatal"));
}

/// A component that never returns from fmi2DoStep (failMode 3) under a call
/// time limit of 0.5 s: the run stops with the component, the call and the
/// time, and the rows up to the last finished step (t = 0.5 s, x = 0.98^50)
/// are a valid file. Without the limit this test would never end.
#[test]
fn a_component_that_hangs_is_stopped_by_the_call_time_limit() {
    let (e, x, summary) = fail_with_mode(3, |o| {
        o.call_time_limit = Some(std::time::Duration::from_millis(500));
    });
    assert!(e.message.contains("call time limit of 0.5 s"), "{e}");
    assert_eq!(x.len(), 51);
    assert!(close(x[50], 0.98f64.powi(50), 1e-12));
    assert_eq!(summary["steps"], 50);
    assert!(
        summary["error"]
            .as_str()
            .unwrap()
            .contains("call time limit")
    );
    // A limit the run keeps: the same system without the hang is unchanged.
    let out = out_dir("limit-ok");
    let mut o = RunOptions::new(&out);
    o.call_time_limit = Some(std::time::Duration::from_secs(60));
    o.stop_time = Some(0.4);
    let outcome = run(&load(&system("failing.ssd")).unwrap(), &o);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    let (h, rows) = results(&out);
    assert!(close(
        column(&h, &rows, "int.x")[40],
        0.98f64.powi(40),
        1e-12
    ));
}

/// The command line: `armc run --call-time-limit` on the hung component exits
/// non-zero, naming it, although the hung call's thread is still inside it.
#[test]
fn the_cli_exits_nonzero_on_a_hung_component() {
    let out = out_dir("cli-hang");
    let o = Command::new(env!("CARGO_BIN_EXE_armc"))
        .arg("run")
        .arg(system("failing.ssd"))
        .args([
            "--set",
            "gain.failMode=3",
            "--call-time-limit",
            "0.3",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("component 'gain', fmi2DoStep at t = 0.5 s") && err.contains("0.3 s"),
        "{err}"
    );
    let (_, rows) = results(&out);
    assert_eq!(rows.len(), 51);
}

#[test]
fn set_overrides_the_system_parameters() {
    let (h, rows) = run_ok("feedback.ssd", |o| {
        o.sets.push(Assignment::parse("gain.k=-1").unwrap());
        o.sets.push(Assignment::parse("int.x0=2").unwrap());
        o.stop_time = Some(0.5);
    });
    let x = column(&h, &rows, "int.x");
    assert_eq!(x.len(), 51);
    assert!(close(x[50], 2.0 * 0.99f64.powi(50), 1e-12));
    let out = out_dir("bad-set");
    let mut o = RunOptions::new(&out);
    o.sets.push(Assignment::parse("gain.nope=1").unwrap());
    let e = run(&load(&system("feedback.ssd")).unwrap(), &o)
        .error
        .unwrap()
        .to_string();
    assert!(
        e.contains("no variable 'nope'") && e.contains("component 'gain'"),
        "{e}"
    );
}

/// A CSV column drives the gain's input, linearly interpolated: the samples
/// (0, 0), (0.5, 1), (1, 0) give the triangle 2t, 2 - 2t.
#[test]
fn a_csv_column_drives_an_input() {
    let out = out_dir("csv");
    std::fs::create_dir_all(&out).unwrap();
    let csv = out.join("u.csv");
    std::fs::write(&csv, "time,u\n0,0\n0.5,1\n1,0\n").unwrap();
    let (h, rows) = run_ok("single.ssd", |o| {
        o.inputs
            .push(Assignment::parse(&format!("gain.u={}#u,linear", csv.display())).unwrap());
        o.sets.push(Assignment::parse("gain.k=3").unwrap());
    });
    let y = column(&h, &rows, "gain.y");
    for (n, yn) in y.iter().enumerate() {
        let t = n as f64 * 0.01;
        let tri = if t <= 0.5 { 2.0 * t } else { 2.0 - 2.0 * t };
        assert!((yn - 3.0 * tri).abs() < 1e-12, "y[{n}] = {yn}");
    }
}

/// MIT-BIH record 119, channel 0 (MLII), drives the gain at the record's 360 Hz:
/// the gain's output is the record's physical signal, (adu − 1024) / 200 mV.
#[test]
fn a_wfdb_channel_drives_an_input() {
    let Some(hea) = armc_wfdb::test_data(&root(), "mitdb-ds1/119.hea") else {
        return;
    };
    let (h, rows) = run_ok("single.ssd", |o| {
        o.inputs
            .push(Assignment::parse(&format!("gain.u={}#MLII", hea.display())).unwrap());
        o.step = Some(1.0 / 360.0);
        o.stop_time = Some(2.0);
    });
    let y = column(&h, &rows, "gain.y");
    let record = armc_wfdb::Record::read(&hea).unwrap();
    let want = record.physical(0);
    assert_eq!(y.len(), 721);
    for (n, yn) in y.iter().enumerate() {
        assert_eq!(*yn, want[n], "sample {n}");
    }
}

/// The same system as an .ssp archive (FMUs in resources/) gives the same results.
#[test]
fn an_ssp_archive_runs_like_its_directory() {
    let out = out_dir("ssp");
    std::fs::create_dir_all(&out).unwrap();
    let ssd = std::fs::read_to_string(system("feedback.ssd"))
        .unwrap()
        .replace("../../dist/test-fmus/", "resources/");
    let ssp = out.join("feedback.ssp");
    {
        use std::io::Write;
        let mut z = zip::ZipWriter::new(std::fs::File::create(&ssp).unwrap());
        let opt = zip::write::SimpleFileOptions::default();
        z.start_file("SystemStructure.ssd", opt).unwrap();
        z.write_all(ssd.as_bytes()).unwrap();
        for f in ["TestGain", "TestIntegrator"] {
            z.start_file(format!("resources/{f}.fmu"), opt).unwrap();
            z.write_all(&std::fs::read(root().join(format!("dist/test-fmus/{f}.fmu"))).unwrap())
                .unwrap();
        }
        z.finish().unwrap();
    }
    let dir_results = run_ok("feedback.ssd", |_| {});
    let o = RunOptions::new(out.join("run"));
    assert!(run(&load(&ssp).unwrap(), &o).error.is_none());
    assert_eq!(results(&out.join("run")), dir_results);
}

fn armc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_armc"))
        .args(args)
        .output()
        .expect("run armc")
}

/// `armc sweep` over a 3×3 grid with 2 workers: 9 rows, each with the final
/// value x0 (1 + k h)^100 of the feedback loop.
#[test]
fn sweep_runs_the_grid_in_parallel() {
    let out = out_dir("sweep");
    let sys = system("feedback.ssd");
    let o = armc(&[
        "sweep",
        sys.to_str().unwrap(),
        "--set",
        "gain.k=-1,-2,-3",
        "--set",
        "int.x0=1,2,3",
        "--jobs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 9);
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    for r in &rows {
        let (k, x0): (f64, f64) = (
            r[col("gain.k")].parse().unwrap(),
            r[col("int.x0")].parse().unwrap(),
        );
        assert_eq!(r[col("status")], "ok");
        let fin: f64 = r[col("int.x:final")].parse().unwrap();
        assert!(close(fin, x0 * (1.0 + 0.01 * k).powi(100), 1e-12), "{r:?}");
    }
}

#[test]
fn sweep_keeps_going_past_a_failed_point() {
    let out = out_dir("sweep-fail");
    let sys = system("feedback.ssd");
    let o = armc(&[
        "sweep",
        sys.to_str().unwrap(),
        "--set",
        "gain.failAt=0.3,-1",
        "--jobs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3), "exit code 3: some points failed");
    let text = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows[0].contains("failed") && rows[0].contains("fmi2DoStep at t = 0.3 s"),
        "{}",
        rows[0]
    );
    assert!(rows[1].contains(",ok,"), "{}", rows[1]);
}

#[test]
fn run_info_and_plot_from_the_command_line() {
    let out = out_dir("cli");
    let sys = system("chain.ssd");
    let o = armc(&[
        "run",
        sys.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--profile",
        "--output-interval",
        "0.05",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = results(&out);
    assert_eq!(rows.len(), 21, "every 0.05 s from 0 to 1");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["steps"], 100);
    assert!(summary["components"][0]["fmi_calls"].as_u64().unwrap() > 100);
    assert!(summary["master_time_s"].as_f64().unwrap() >= 0.0);

    let info = armc(&[
        "info",
        root().join("dist/test-fmus/TestGain.fmu").to_str().unwrap(),
    ]);
    let text = String::from_utf8(info.stdout).unwrap();
    assert!(
        text.contains("TestGain") && text.contains("y <- u"),
        "{text}"
    );

    for ext in ["svg", "png"] {
        let fig = out.join(format!("fig.{ext}"));
        let p = armc(&[
            "plot",
            out.join("results.csv").to_str().unwrap(),
            "--vars",
            "gain1.y,gain2.y",
            "--out",
            fig.to_str().unwrap(),
        ]);
        assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
        let bytes = std::fs::read(&fig).unwrap();
        if ext == "png" {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        } else {
            assert!(String::from_utf8_lossy(&bytes).contains("<svg"));
        }
    }
    let bad = armc(&["run", "/nonexistent/system.ssd"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("/nonexistent/system.ssd"));
}

/// feedback.ssd rewritten into `dir` with `edit` applied, its FMU sources
/// made absolute.
fn edited_system(dir: &Path, edit: impl Fn(String) -> String) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let text = std::fs::read_to_string(system("feedback.ssd")).unwrap();
    let fmus = root().join("dist/test-fmus");
    let text = text.replace("../../dist/test-fmus", &fmus.display().to_string());
    let p = dir.join("system.ssd");
    std::fs::write(&p, edit(text)).unwrap();
    p
}

/// The error of loading the system at `p`, or else of running it.
fn load_or_run_error(p: &Path, dir: &Path) -> String {
    match load(p) {
        Err(e) => e.to_string(),
        Ok(spec) => run(&spec, &RunOptions::new(dir.join("out")))
            .error
            .expect("the system cannot run")
            .to_string(),
    }
}

/// A truncated FMU file: the error names the component and the file; no
/// panic, nothing half-written.
#[test]
fn a_truncated_fmu_is_an_error_naming_it() {
    let dir = out_dir("truncated");
    std::fs::create_dir_all(&dir).unwrap();
    let fmu = std::fs::read(root().join("dist/test-fmus/TestGain.fmu")).unwrap();
    let cut = dir.join("TestGain.fmu");
    std::fs::write(&cut, &fmu[..fmu.len() / 2]).unwrap();
    let p = edited_system(&dir, |s| {
        let gain = root().join("dist/test-fmus/TestGain.fmu");
        s.replace(&gain.display().to_string(), &cut.display().to_string())
    });
    let e = load_or_run_error(&p, &dir);
    assert!(e.contains("TestGain.fmu"), "{e}");
}

/// A connection to a connector the FMU does not have: the error names it.
#[test]
fn a_missing_connector_is_an_error_naming_it() {
    let dir = out_dir("missing-connector");
    let p = edited_system(&dir, |s| {
        s.replacen("endConnector=\"u\"", "endConnector=\"noSuchInput\"", 1)
    });
    let e = load_or_run_error(&p, &dir);
    assert!(e.contains("noSuchInput"), "{e}");
}

/// An output nobody records and no connection reads costs no call: in
/// chain.ssd (sine → gain1 → gain2) recording only gain1.y leaves gain2.y
/// unread, so gain2 gets one fmi2GetReal fewer per communication point (the
/// feedthrough read before its step and the read after it), and the values
/// recorded are the same bits.
#[test]
fn outputs_not_recorded_are_not_read() {
    let go = |name: &str, record: Option<Vec<String>>| {
        let out = out_dir(name);
        let mut o = RunOptions::new(&out);
        o.profile = true;
        o.record = record;
        let outcome = run(&load(&system("chain.ssd")).unwrap(), &o);
        assert!(outcome.error.is_none(), "{:?}", outcome.error);
        let calls: Vec<u64> = outcome
            .summary
            .components
            .iter()
            .map(|c| c.fmi_calls.unwrap())
            .collect();
        let (h, rows) = results(&out);
        (calls, column(&h, &rows, "gain1.y"), rows.len())
    };
    let (all, y_all, n) = go("chain-all", None);
    let (one, y_one, _) = go("chain-one", Some(vec!["gain1.y".into()]));
    assert_eq!(
        y_all.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        y_one.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    // Components: sine, gain1, gain2. Only gain2's reads go.
    assert_eq!(all[..2], one[..2]);
    let steps = (n - 1) as u64;
    assert!(
        all[2] - one[2] >= steps,
        "gain2: {} calls recording all, {} recording gain1.y over {steps} steps",
        all[2],
        one[2]
    );
}

/// Parquet results of a run that fails (failing.ssd, the gain's fmi2Error at
/// t = 0.5 s) and of one stopped by the call time limit (failMode 3, a hang):
/// each file is complete (its footer written) and holds the rows up to the
/// last finished step, the same bits as the CSV of the same run.
#[test]
fn a_failed_run_leaves_a_valid_parquet_file() {
    for (mode, limit) in [(0, None), (3, Some(std::time::Duration::from_millis(300)))] {
        let go = |format: Format| {
            let out = out_dir(&format!("fail-parquet-{mode}-{format:?}"));
            let mut o = RunOptions::new(&out);
            o.format = format;
            o.call_time_limit = limit;
            o.sets
                .push(Assignment::parse(&format!("gain.failMode={mode}")).unwrap());
            let outcome = run(&load(&system("failing.ssd")).unwrap(), &o);
            assert!(outcome.error.is_some(), "mode {mode}: the gain fails");
            let p = out.join(format.file_name());
            armc_master::plot::read_columns(&p, &["int.x".to_string()]).unwrap()
        };
        let (t_csv, x_csv) = go(Format::Csv);
        let (t_pq, x_pq) = go(Format::Parquet);
        assert_eq!(*t_pq.last().unwrap(), 0.5, "mode {mode}");
        assert_eq!(t_pq.len(), 51, "mode {mode}");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&t_pq), bits(&t_csv), "mode {mode}");
        assert_eq!(bits(&x_pq[0]), bits(&x_csv[0]), "mode {mode}");
    }
}

/// `--real-time 10`: the feedback loop (100 steps of 0.01 s) paced at ten
/// times real time lasts at least its 0.1 s of wall clock (pacing never runs
/// early), gives bitwise the unpaced run's results, reports its lateness in
/// summary.json and one row per step in lateness.csv, which `armc plot
/// --histogram` draws.
#[test]
fn a_paced_run_keeps_the_clock_and_changes_no_result() {
    use armc_master::pacing::{Overrun, RealTime};
    let (paced, unpaced) = (out_dir("paced"), out_dir("unpaced"));
    let mut o = RunOptions::new(&paced);
    o.real_time = Some(RealTime {
        factor: 10.0,
        overrun: Overrun::Continue,
    });
    let started = std::time::Instant::now();
    let outcome = run(&load(&system("feedback.ssd")).unwrap(), &o);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    assert!(started.elapsed() >= std::time::Duration::from_millis(100));
    assert!(
        run(
            &load(&system("feedback.ssd")).unwrap(),
            &RunOptions::new(&unpaced)
        )
        .error
        .is_none()
    );
    assert_eq!(
        std::fs::read(paced.join("results.csv")).unwrap(),
        std::fs::read(unpaced.join("results.csv")).unwrap()
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(paced.join("summary.json")).unwrap())
            .unwrap();
    let r = &summary["real_time"];
    assert_eq!(
        (r["factor"].as_f64(), r["steps"].as_u64()),
        (Some(10.0), Some(100))
    );
    assert!(
        (r["period_us"].as_f64().unwrap() - 1000.0).abs() < 1e-9,
        "{r}"
    );
    let l = &r["lateness_us"];
    let (p50, max) = (l["p50"].as_f64().unwrap(), l["max"].as_f64().unwrap());
    assert!(0.0 <= p50 && p50 <= l["p99"].as_f64().unwrap() && l["p99_9"].as_f64().unwrap() <= max);
    assert!(
        r["misses"].as_u64().is_some() && r["scheduling"].as_str().is_some(),
        "{r}"
    );
    assert!(
        serde_json::from_str::<serde_json::Value>(
            &std::fs::read_to_string(unpaced.join("summary.json")).unwrap()
        )
        .unwrap()
        .get("real_time")
        .is_none()
    );
    let lateness = std::fs::read_to_string(paced.join("lateness.csv")).unwrap();
    assert_eq!(lateness.lines().next(), Some("step,lateness_us"));
    assert_eq!(lateness.lines().count(), 101);
    let png = paced.join("lateness.png");
    let lateness_csv = paced.join("lateness.csv");
    let out = armc(&[
        "plot",
        lateness_csv.to_str().unwrap(),
        "--vars",
        "lateness_us",
        "--histogram",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
}

/// `--real-time 1e6 --overrun stop`: 10 ns a step, which no machine keeps:
/// the first step misses, the run stops naming its time and the miss, and
/// the row before it is kept; through the CLI the exit status is 1.
#[test]
fn a_missed_deadline_under_overrun_stop_stops_the_run_and_keeps_the_results() {
    let out = out_dir("overrun");
    let ssd = system("feedback.ssd");
    let o = armc(&[
        "run",
        ssd.to_str().unwrap(),
        "--real-time",
        "1e6",
        "--overrun",
        "stop",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("real time: the step from t = 0 s finished")
            && err.contains("after t = 0.01 s was due (--overrun stop)"),
        "{err}"
    );
    let (h, rows) = results(&out);
    assert_eq!(column(&h, &rows, "time"), [0.0]);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["real_time"]["misses"], 1);
    assert_eq!(summary["real_time"]["overrun"], "stop");
}
