//! Fuzz target `state_payload`: see tests/fuzzing/mod.rs for what it does and the invariants it checks.
#![no_main]

#[path = "../../tests/fuzzing/mod.rs"]
mod fuzzing;

libfuzzer_sys::fuzz_target!(|data: &[u8]| fuzzing::state_payload(data));
