//! The model-description reader (our FMUs' build scripts, the master's
//! import): any text is read or refused with an error, never a panic, a hang
//! or unbounded memory.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = armc_fmi2_xml::ModelDescription::parse(text);
        let _ = armc_fmi2_xml::ModelDescription::parse_fmi(text);
    }
});
