//! The FMU unpacker and the reader of a bare FMU's description (and, through
//! the same code, an SSP's): any archive is unpacked within the limits or
//! refused.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = armc_fuzz::file("m.fmu", data);
    let _ = armc_master::unpack::unpack(&path);
    let _ = armc_master::ssp::read_description(&path);
});
