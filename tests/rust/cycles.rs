//! Instance life cycles with resident memory flat (issue 37, item 5): each
//! packaged FMU instantiated, set up, initialised, stepped, its state taken,
//! serialised, restored and freed, and the instance freed, hundreds of times
//! (`fmu-cycles --cycles 10000` is the full count, with its resident memory
//! reported). A leak grows resident memory in proportion to the cycles; the
//! allocator's own settling does not (measured with fmu-cycles:
//! ReferenceEstimator's grows 0.84 MiB from cycle 1,000 to 10,000 and as much
//! from 2,000 to 20,000, then stops).

use armc_tests::cycles::{cycles, resident_kib};
use armc_tests::fuzz::packaged_models;

/// Cycles measured, after as many of warm-up (the allocator's pools, lazy
/// tables).
const CYCLES: u64 = 500;

/// Growth allowed: the allocator's settling (at most 0.93 MiB measured over
/// 1,800 cycles) and half a KiB a cycle: a leak of 2.5 KiB a cycle or more
/// fails.
const ALLOWED_KIB: u64 = 1024 + CYCLES / 2;

#[test]
fn instance_life_cycles_leave_resident_memory_flat() {
    let models = packaged_models();
    assert_eq!(models.len(), 6, "{models:?}");
    for model in models {
        cycles(&model, CYCLES).unwrap();
        let before = resident_kib().expect("/proc/self/status gives VmRSS");
        cycles(&model, CYCLES).unwrap();
        let after = resident_kib().expect("/proc/self/status gives VmRSS");
        assert!(
            after <= before + ALLOWED_KIB,
            "{model}: resident memory grew from {before} to {after} KiB over {CYCLES} cycles"
        );
    }
}
