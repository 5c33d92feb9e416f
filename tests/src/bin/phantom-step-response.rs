//! `phantom-step-response [--out PATH] [--torque T] [--stop-time S]`: loads
//! dist/fmus/PhantomPlant.fmu through the fmi crate, applies a torque step of T
//! N·mm (default 1) to all three axes at t = 0 and writes time, positions and
//! velocities every 0.5 ms to a CSV (default out/phantom_step_response.csv).
//! The interim default experiment of build-scripts/run, until the master runs
//! the closed loop.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use armc_tests::phantom_run::{H, OUTPUTS, TORQUES, initialise};
use armc_tests::{description, fmu_path, vrs};
use fmi::fmi2::instance::{CoSimulation, Common};

fn run() -> Result<(), String> {
    let mut out = armc_tests::workspace_root()
        .join("out")
        .join("phantom_step_response.csv");
    let (mut torque, mut stop) = (1.0, 0.5);
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--out" => out = PathBuf::from(value()?),
            "--torque" => torque = value()?.parse().map_err(|e| format!("--torque: {e}"))?,
            "--stop-time" => stop = value()?.parse().map_err(|e| format!("--stop-time: {e}"))?,
            other => {
                return Err(format!(
                    "unknown argument {other}; usage: phantom-step-response [--out PATH] [--torque T] [--stop-time S]"
                ));
            }
        }
    }
    if !(stop > 0.0 && f64::is_finite(stop)) {
        return Err(format!("--stop-time {stop} must be positive"));
    }
    let path = fmu_path("PhantomPlant");
    let import: fmi::fmi2::import::Fmi2Import =
        fmi::import::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let md = description(&import);
    let mut inst = import
        .instantiate_cs("step-response", false, false)
        .map_err(|e| format!("fmi2Instantiate: {e}"))?;
    initialise(&mut inst, &md, [0.0; 3])?;
    inst.set_real(&vrs(&md, &TORQUES), &[torque; 3])
        .map_err(|e| format!("fmi2SetReal: {e}"))?;
    let ov = vrs(&md, &OUTPUTS);
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let io = |e: std::io::Error| format!("{}: {e}", out.display());
    writeln!(w, "time,{}", OUTPUTS.join(",")).map_err(io)?;
    let n = (stop / H).round() as usize;
    let mut y = [0.0; 6];
    for k in 0..=n {
        let t = k as f64 * H;
        inst.get_real(&ov, &mut y)
            .map_err(|e| format!("fmi2GetReal at t = {t}: {e}"))?;
        let row: Vec<String> = y.iter().map(|v| format!("{v:.17e}")).collect();
        writeln!(w, "{t},{}", row.join(",")).map_err(io)?;
        if k < n {
            inst.do_step(t, H, true)
                .map_err(|e| format!("fmi2DoStep at t = {t}: {e}"))?;
        }
    }
    w.flush().map_err(io)?;
    Common::terminate(&mut inst).map_err(|e| format!("fmi2Terminate: {e}"))?;
    println!(
        "PhantomPlant step response ({torque} N·mm on each axis, {stop} s): {} (positions at the end: {:.4} {:.4} {:.4} mm)",
        out.display(),
        y[0],
        y[1],
        y[2]
    );
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("phantom-step-response: {e}");
            ExitCode::FAILURE
        }
    }
}
