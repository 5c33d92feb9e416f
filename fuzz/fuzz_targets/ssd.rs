//! The SSD reader (`armc run SYSTEM.ssd`): any file is read or refused.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = armc_master::ssp::load(&armc_fuzz::file("SystemStructure.ssd", data));
});
