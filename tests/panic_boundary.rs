//! A panic inside an export becomes fmi2Fatal and a log line, not an abort of the host.
//!
//! Runs against a test build with `--features panic-probe` (fmi2SetReal of value reference
//! 0xDEAD panics); `cargo xtask test` builds it and passes its path in
//! BRAKE_CONTACT_PANIC_PROBE_SO. Production builds have no trigger: see the last test.

mod common;

use common::*;

fn probe_library() -> std::path::PathBuf {
    std::env::var_os("BRAKE_CONTACT_PANIC_PROBE_SO")
        .map(Into::into)
        .expect("BRAKE_CONTACT_PANIC_PROBE_SO: run through `cargo xtask test`, which builds the panic-probe library")
}

#[test]
fn a_panic_becomes_fatal_with_a_log_line_and_the_host_lives_on() {
    let api = Api::load_from(&probe_library());
    let inst = Instance::new(&api, "probe");
    inst.initialize(None);
    assert_eq!(inst.step(0.0, 1e-3), OK);
    assert_eq!(inst.set(0xDEAD, 1.0), FATAL);
    let log = inst.log.text();
    assert!(
        log.contains("fmi2SetReal: internal error (panic probe"),
        "{log}"
    );
    assert!(log.contains("logStatusFatal"), "{log}");
    // Fatal ends the instance: everything but FreeInstance is refused, without another panic.
    assert_eq!(inst.step(1e-3, 1e-3), ERROR);
    assert_eq!(inst.machine_state(), "Fatal");
    let mut state = std::ptr::null_mut();
    assert_eq!(unsafe { (api.fmi2GetFMUstate)(inst.c, &mut state) }, ERROR);
    unsafe { assert_eq!((api.fmi2Reset)(inst.c), ERROR) };
    assert_eq!(inst.machine_state(), "Fatal");
    // Other instances in the same process are unaffected.
    let other = Instance::new(&api, "bystander");
    other.initialize(None);
    assert_eq!(other.step(0.0, 1e-3), OK);
    assert!(other.get(vr("Fx")).is_finite());
}

#[test]
fn the_packaged_fmu_has_no_trigger() {
    let api = Api::load();
    let inst = Instance::new(&api, "production");
    inst.initialize(None);
    assert_eq!(
        inst.set(0xDEAD, 1.0),
        ERROR,
        "an unknown value reference, nothing more"
    );
    assert!(
        inst.log.text().contains("57005 is not the value reference"),
        "{}",
        inst.log.text()
    );
}
