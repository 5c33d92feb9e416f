//! The master's CSV input reader (`armc run --input component.variable=FILE:column`).
#![no_main]

use armc_master::file_inputs::{Interpolation, csv_columns, read_csv};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = armc_fuzz::file("input.csv", data);
    if let Ok(columns) = csv_columns(&path) {
        for c in columns.iter().take(4) {
            let _ = read_csv(&path, c, Interpolation::Hold);
            let _ = read_csv(&path, c, Interpolation::Linear);
        }
    }
});
