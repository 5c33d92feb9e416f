//! Instance life cycles through the raw C ABI, for leak checks (issue 15,
//! item 5): each cycle instantiates, sets up, initializes, steps, reads every
//! Real, takes, serializes, restores and frees a state, terminates and frees
//! the instance. Under valgrind or LeakSanitizer a leak per cycle shows as
//! bytes lost in proportion to the cycles.

use std::ffi::CString;
use std::ptr;

use fmi::fmi2::binding as b;

use crate::fuzz::Target;

/// This process's resident memory (KiB), from `/proc/self/status` (Linux).
pub fn resident_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))?
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()
}

/// Steps per cycle, of 0.5 ms (the loop's control step).
pub const STEPS: usize = 20;

/// Runs `n` life cycles of `model`; the first call that does not return
/// fmi2OK ends it with its name.
pub fn cycles(model: &str, n: u64) -> Result<(), String> {
    let t = Target::load(model)?;
    let ok = |what: &str, k: u64, s: b::fmi2Status| {
        if s == b::fmi2Status_fmi2OK {
            Ok(())
        } else {
            Err(format!("{model}: cycle {k}: {what} returned {s}"))
        }
    };
    let mut reals = vec![0.0; t.vrs[0].len()];
    let mut bytes = Vec::new();
    for k in 0..n {
        let name = CString::new(format!("cycle-{model}-{k}")).map_err(|e| e.to_string())?;
        // SAFETY: valid C strings and callbacks that outlive the instance;
        // every pointer below is to live buffers of the stated lengths.
        unsafe {
            let c = t.lib.fmi2Instantiate(
                name.as_ptr(),
                b::fmi2Type_fmi2CoSimulation,
                t.guid.as_ptr(),
                t.resources.as_ptr(),
                &*t.callbacks,
                0,
                0,
            );
            if c.is_null() {
                return Err(format!("{model}: cycle {k}: fmi2Instantiate returned NULL"));
            }
            ok(
                "fmi2SetupExperiment",
                k,
                t.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            )?;
            ok(
                "fmi2EnterInitializationMode",
                k,
                t.lib.fmi2EnterInitializationMode(c),
            )?;
            ok(
                "fmi2ExitInitializationMode",
                k,
                t.lib.fmi2ExitInitializationMode(c),
            )?;
            let h = 0.0005;
            for j in 0..STEPS {
                ok("fmi2DoStep", k, t.lib.fmi2DoStep(c, j as f64 * h, h, 1))?;
            }
            ok(
                "fmi2GetReal",
                k,
                t.lib
                    .fmi2GetReal(c, t.vrs[0].as_ptr(), t.vrs[0].len(), reals.as_mut_ptr()),
            )?;
            let mut state: b::fmi2FMUstate = ptr::null_mut();
            ok("fmi2GetFMUstate", k, t.lib.fmi2GetFMUstate(c, &mut state))?;
            let mut size = 0usize;
            ok(
                "fmi2SerializedFMUstateSize",
                k,
                t.lib.fmi2SerializedFMUstateSize(c, state, &mut size),
            )?;
            bytes.resize(size, 0u8);
            ok(
                "fmi2SerializeFMUstate",
                k,
                t.lib
                    .fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size),
            )?;
            let mut restored: b::fmi2FMUstate = ptr::null_mut();
            ok(
                "fmi2DeSerializeFMUstate",
                k,
                t.lib
                    .fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), size, &mut restored),
            )?;
            ok("fmi2SetFMUstate", k, t.lib.fmi2SetFMUstate(c, restored))?;
            ok("fmi2FreeFMUstate", k, t.lib.fmi2FreeFMUstate(c, &mut state))?;
            ok(
                "fmi2FreeFMUstate",
                k,
                t.lib.fmi2FreeFMUstate(c, &mut restored),
            )?;
            ok("fmi2Terminate", k, t.lib.fmi2Terminate(c))?;
            t.lib.fmi2FreeInstance(c);
        }
    }
    Ok(())
}
