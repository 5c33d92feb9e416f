//! The WFDB header and signal readers (HeartMotion's replay, the ECG bench):
//! the input is a header, a NUL byte and the signal file it names (`r.dat`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (hea, dat) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &[][..]),
    };
    armc_fuzz::file("r.dat", dat);
    let path = armc_fuzz::file("r.hea", hea);
    if let Ok(text) = std::str::from_utf8(hea) {
        let _ = armc_wfdb::Header::parse(text, &path);
    }
    if let Ok(r) = armc_wfdb::Record::read(&path) {
        for i in 0..r.header.signals.len() {
            let _ = r.physical(i);
        }
    }
});
