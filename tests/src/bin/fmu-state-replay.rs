//! `fmu-state-replay FMU STATE_FILE K0 N SEED`: loads PhantomPlant, restores the
//! serialised FMU state in STATE_FILE into a fresh instance, steps N times from
//! step K0 with `phantom_run::pattern(SEED)` and prints the outputs as hex bit
//! patterns. The integration tests use it to restore a state in another process.

use std::process::ExitCode;

use armc_tests::phantom_run::{advance, pattern, to_hex_lines};
use fmi::traits::FmiStatus;

fn run(args: &[String]) -> Result<String, String> {
    let [fmu, state, k0, n, seed] = args else {
        return Err("usage: fmu-state-replay FMU STATE_FILE K0 N SEED".into());
    };
    let num = |s: &str, what: &str| s.parse::<f64>().map_err(|e| format!("{what} '{s}': {e}"));
    let (k0, n, seed) = (
        num(k0, "K0")? as usize,
        num(n, "N")? as usize,
        num(seed, "SEED")?,
    );
    let import: fmi::fmi2::import::Fmi2Import =
        fmi::import::from_path(fmu).map_err(|e| format!("{fmu}: {e}"))?;
    let md = armc_tests::description(&import);
    let mut inst = import
        .instantiate_cs("replay", false, true)
        .map_err(|e| format!("fmi2Instantiate: {e}"))?;
    let bytes = std::fs::read(state).map_err(|e| format!("{state}: {e}"))?;
    let s = inst
        .deserialize_fmu_state(&bytes)
        .map_err(|e| format!("fmi2DeSerializeFMUstate: {e}"))?;
    inst.set_fmu_state(&s)
        .ok()
        .map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
    Ok(to_hex_lines(&advance(
        &mut inst,
        &md,
        k0,
        n,
        &pattern(seed),
    )?))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-state-replay: {e}");
            ExitCode::FAILURE
        }
    }
}
