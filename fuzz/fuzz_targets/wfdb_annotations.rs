//! The WFDB annotation reader (MIT format: the ECG bench's reference beats).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = armc_wfdb::read_annotations(&armc_fuzz::file("r.atr", data));
});
