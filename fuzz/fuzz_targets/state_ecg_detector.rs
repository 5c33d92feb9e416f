//! EcgDetector's state decoder: a serialised state (the input, with its check sum
//! added) restored through fmi2DeSerializeFMUstate and fmi2SetFMUstate is
//! refused with fmi2Error, or accepted and stepped once in bounded time.
#![no_main]

armc_fuzz::state_fuzz_target!(ecg_detector, "EcgDetector");
