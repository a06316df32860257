//! Fuzz target `calibration_csv`: the calibration tool's CSV reader (xtask/src/measurements.rs)
//! on any text; see `measurements::check_reader` for the invariants.
#![no_main]

#[path = "../../xtask/src/measurements.rs"]
mod measurements;

libfuzzer_sys::fuzz_target!(|data: &[u8]| measurements::check_reader(data));
