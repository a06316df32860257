//! The packaged FMU's shared library, called through its C symbols as an importer does.

mod common;

use common::*;
use std::ffi::{c_int, CStr, CString};
use std::ptr::{null, null_mut};

#[test]
fn exports_the_34_functions_and_nothing_else() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library_path())
        .output()
        .expect("nm");
    let text = String::from_utf8_lossy(&out.stdout);
    let symbols: Vec<&str> = text
        .lines()
        .filter(|l| l.contains(" T "))
        .filter_map(|l| l.split_whitespace().last())
        .collect();
    let fmi: Vec<&&str> = symbols.iter().filter(|s| s.starts_with("fmi2")).collect();
    assert_eq!(fmi.len(), 34, "{fmi:?}");
    let other: Vec<&&str> = symbols.iter().filter(|s| !s.starts_with("fmi2")).collect();
    assert!(other.is_empty(), "unexpected exports: {other:?}");
    // And every one resolves (Api::load looks each up).
    let _ = Api::load();
}

#[test]
fn version_and_platform() {
    let api = Api::load();
    unsafe {
        assert_eq!(
            CStr::from_ptr((api.fmi2GetVersion)()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            CStr::from_ptr((api.fmi2GetTypesPlatform)())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn instantiate_refuses_bad_arguments() {
    let api = Api::load();
    let log = Instance::with_guid(&api, "x", "{00000000-0000-0000-0000-000000000000}")
        .err()
        .expect("wrong GUID → NULL");
    assert!(log.text().contains("GUID"), "{}", log.text());
    let log = Instance::with_guid(&api, "", &guid())
        .err()
        .expect("empty name → NULL");
    assert!(log.text().contains("instanceName"), "{}", log.text());
    let name = CString::new("x").unwrap();
    let g = CString::new(guid()).unwrap();
    unsafe {
        assert!(
            (api.fmi2Instantiate)(name.as_ptr(), 1, g.as_ptr(), null(), null(), 0, 0).is_null(),
            "NULL callbacks"
        );
        assert!((api.fmi2Instantiate)(null(), 1, g.as_ptr(), null(), null(), 0, 0).is_null());
        let callbacks = CallbackFunctions {
            logger: null(),
            allocate_memory: null(),
            free_memory: null(),
            step_finished: null(),
            component_environment: null_mut(),
        };
        assert!(
            (api.fmi2Instantiate)(name.as_ptr(), 1, g.as_ptr(), null(), &callbacks, 0, 0).is_null(),
            "NULL logger"
        );
    }
    let log = Instance::with_type(&api, "me", &guid(), 0)
        .err()
        .expect("model exchange → NULL");
    assert!(
        log.text().contains("co-simulation FMU only"),
        "{}",
        log.text()
    );
}

#[test]
fn null_instance_and_free_are_safe() {
    let api = Api::load();
    unsafe {
        (api.fmi2FreeInstance)(null_mut());
        assert_eq!((api.fmi2EnterInitializationMode)(null_mut()), ERROR);
        assert_eq!((api.fmi2DoStep)(null_mut(), 0.0, 1e-3, 1), ERROR);
        let mut v = 0.0;
        assert_eq!((api.fmi2GetReal)(null_mut(), &30, 1, &mut v), ERROR);
    }
}

#[test]
fn illegal_sequences_return_error_and_name_the_function() {
    let api = Api::load();
    let i = Instance::new(&api, "seq");
    unsafe {
        assert_eq!((api.fmi2DoStep)(i.c, 0.0, 1e-3, 1), ERROR);
        assert!(
            i.log.text().contains("fmi2DoStep: illegal call sequence"),
            "{}",
            i.log.text()
        );
        assert_eq!((api.fmi2ExitInitializationMode)(i.c), ERROR);
        assert_eq!((api.fmi2Terminate)(i.c), ERROR);
        let mut v = 0.0;
        assert_eq!(
            (api.fmi2GetReal)(i.c, &vr("Fx"), 1, &mut v),
            ERROR,
            "no outputs before initialization"
        );
        i.initialize(None);
        assert_eq!((api.fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!((api.fmi2EnterInitializationMode)(i.c), ERROR);
        // The failed calls changed nothing: stepping still works.
        assert_eq!(i.step(0.0, 1e-3), OK);
        assert_eq!((api.fmi2Terminate)(i.c), OK);
        assert_eq!(i.step(1e-3, 1e-3), ERROR);
        assert_eq!((api.fmi2Reset)(i.c), OK);
        i.initialize(None);
        assert_eq!(i.step(0.0, 1e-3), OK);
    }
}

#[test]
fn arrays_null_with_zero_length_are_fine_null_with_length_is_an_error() {
    let api = Api::load();
    let i = Instance::new(&api, "null");
    i.initialize(None);
    unsafe {
        assert_eq!((api.fmi2GetReal)(i.c, null(), 0, null_mut()), OK);
        assert_eq!((api.fmi2SetReal)(i.c, null(), 0, null()), OK);
        assert_eq!((api.fmi2GetInteger)(i.c, null(), 0, null_mut()), OK);
        assert_eq!((api.fmi2GetBoolean)(i.c, null(), 0, null_mut()), OK);
        assert_eq!((api.fmi2GetString)(i.c, null(), 0, null_mut()), OK);
        assert_eq!((api.fmi2SetDebugLogging)(i.c, 1, 0, null()), OK);
        let mut v = 0.0;
        assert_eq!((api.fmi2GetReal)(i.c, null(), 1, &mut v), ERROR);
        assert_eq!((api.fmi2GetReal)(i.c, &vr("Fx"), 1, null_mut()), ERROR);
        assert_eq!((api.fmi2SetReal)(i.c, &vr("Fz"), 1, null()), ERROR);
        assert_eq!((api.fmi2GetRealStatus)(i.c, 2, null_mut()), ERROR);
    }
}

#[test]
fn wrong_value_references_are_errors() {
    let api = Api::load();
    let i = Instance::new(&api, "vr");
    i.initialize(None);
    unsafe {
        let mut v = 0.0;
        assert_eq!((api.fmi2GetReal)(i.c, &9999, 1, &mut v), ERROR);
        assert!(
            i.log.text().contains("9999 is not the value reference"),
            "{}",
            i.log.text()
        );
        assert_eq!((api.fmi2SetReal)(i.c, &9999, 1, &1.0), ERROR);
        let mut n: c_int = 0;
        assert_eq!(
            (api.fmi2GetInteger)(i.c, &vr("Fx"), 1, &mut n),
            ERROR,
            "a Real reference asked as Integer"
        );
        assert_eq!((api.fmi2GetInteger)(i.c, &vr("tread.n"), 1, &mut n), OK);
        assert_eq!(n, 40, "the start value of tread.n");
        let mut s = null();
        assert_eq!((api.fmi2GetString)(i.c, &1, 1, &mut s), ERROR);
        // Outputs cannot be set.
        assert_eq!(i.set(vr("Fx"), 0.0), ERROR);
    }
}

#[test]
fn rejected_values_leave_everything_as_it_was() {
    let api = Api::load();
    let i = Instance::new(&api, "values");
    i.initialize(None);
    let fz = vr("Fz");
    for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e9] {
        i.log.clear();
        assert_eq!(i.set(fz, bad), DISCARD, "a refused value is discarded");
        assert!(
            i.log.text().contains(&format!("Fz = {bad}")),
            "{}",
            i.log.text()
        );
        assert!(
            i.log.text().contains("[-1000000, 1000000]"),
            "{}",
            i.log.text()
        );
        assert_eq!(i.get(fz), 3000.0);
        assert_eq!(i.machine_state(), "StepComplete");
    }
    // A tunable parameter can change after initialization.
    assert_eq!(i.set(vr("friction.scale"), 0.5), OK);
    assert_eq!(i.step(0.0, 1e-3), OK);
    assert!(i.get(vr("mu")) < 0.55);
    // pa + po ≤ 0.
    assert_eq!(i.set(vr("pa"), 0.0), DISCARD);
    assert!(
        i.log.text().contains("pa + tire.po must be > 0"),
        "{}",
        i.log.text()
    );
    assert_eq!(i.get(vr("pa")), 2e5);
    // A fixed parameter cannot change after initialization: a master error, fmi2Error and
    // the error state, with the value as it was.
    let before = i.save();
    assert_eq!(i.set(vr("tire.R0"), 0.3), ERROR);
    assert_eq!(i.get(vr("tire.R0")), 0.2828);
    assert_eq!(i.machine_state(), "Error");
    assert_eq!(i.restore(before), OK);
    assert_eq!(i.step(1e-3, 1e-3), OK);
    i.free_state(before);
}

#[test]
fn the_logger_gets_percent_signs_intact_and_a_category() {
    let api = Api::load();
    let i = Instance::new(&api, "log %s %n %d");
    i.initialize(None);
    i.log.clear();
    assert_eq!(i.set(vr("friction.scale"), 7.0), DISCARD);
    let lines = i.log.lines.lock().unwrap().clone();
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0].0, DISCARD);
    assert_eq!(lines[0].1, "logStatusWarning");
    assert!(lines[0].2.starts_with("fmi2SetReal: "), "{}", lines[0].2);
    // A message with format directives in it arrives as written: the logger gets "%s".
    let directives = CString::new("cat%s%n%d%%").unwrap();
    unsafe {
        assert_eq!(
            (api.fmi2SetDebugLogging)(i.c, 1, 1, &directives.as_ptr()),
            ERROR
        );
    }
    let text = i.log.text();
    assert!(text.contains("\"cat%s%n%d%%\""), "{text}");
    // That fmi2Error left the error state; Reset leaves it.
    unsafe { assert_eq!((api.fmi2Reset)(i.c), OK) };
    i.initialize(None);
    // And every line carries the instance name, percent signs intact.
    let names = i.log.names.lock().unwrap().clone();
    assert!(names.len() >= 2);
    assert!(names.iter().all(|n| n == "log %s %n %d"), "{names:?}");
    // Debug categories follow fmi2SetDebugLogging.
    drop(lines);
    i.log.clear();
    let events = CString::new("logEvents").unwrap();
    unsafe {
        assert_eq!((api.fmi2SetDebugLogging)(i.c, 1, 1, &events.as_ptr()), OK);
        assert_eq!((api.fmi2Terminate)(i.c), OK);
    }
    assert!(
        i.log
            .text()
            .contains("logEvents: fmi2Terminate: terminated"),
        "{}",
        i.log.text()
    );
    let unknown = CString::new("logNothing").unwrap();
    unsafe {
        assert_eq!(
            (api.fmi2SetDebugLogging)(i.c, 1, 1, &unknown.as_ptr()),
            ERROR
        )
    };
}

#[test]
fn do_step_checks_time() {
    let api = Api::load();
    let i = Instance::new(&api, "time");
    i.initialize(Some(0.01));
    let start = i.save();
    for (t, h) in [
        (0.0, 0.0),
        (0.0, -1e-3),
        (0.5, 1e-3),
        (0.0, f64::NAN),
        (0.0, 11.0),
    ] {
        assert_eq!(i.step(t, h), ERROR, "t = {t}, h = {h}");
        assert_eq!(i.machine_state(), "Error");
        assert_eq!(i.restore(start), OK);
    }
    i.free_state(start);
    // Jitter as t0 + n·h produces it.
    let mut t = 0.0;
    for n in 0..9 {
        let jittered = n as f64 * 1e-3 * (1.0 + 1e-13);
        assert_eq!(i.step(jittered, 1e-3), OK, "{}", i.log.text());
        t = jittered + 1e-3;
    }
    let mut last = 0.0;
    unsafe { assert_eq!((api.fmi2GetRealStatus)(i.c, 2, &mut last), OK) };
    assert!((last - 0.009).abs() < 1e-12);
    let mut terminated = 1;
    unsafe {
        assert_eq!((api.fmi2GetBooleanStatus)(i.c, 3, &mut terminated), OK);
        let mut s = 0;
        assert_eq!((api.fmi2GetStatus)(i.c, 0, &mut s), DISCARD);
    }
    assert_eq!(terminated, 0);
    assert_eq!(
        i.machine_state(),
        "StepComplete",
        "a status not provided changes nothing"
    );
    assert_eq!(i.step(t, 0.002), ERROR, "past stopTime");
    assert_eq!(i.machine_state(), "Error");
}

#[test]
fn outputs_are_valid_right_after_initialization() {
    let api = Api::load();
    let i = Instance::new(&api, "init");
    i.initialize(None);
    let fx = i.get(vr("Fx"));
    assert!(
        fx < -2000.0 && fx > -3000.0,
        "steady start at λ0 = 15 %: {fx}"
    );
    assert!((i.get(vr("lambda0")) - 0.15).abs() < 1e-12);
    // init.steady = false starts undeformed.
    let j = Instance::new(&api, "undeformed");
    unsafe { assert_eq!((api.fmi2SetBoolean)(j.c, &vr("init.steady"), 1, &0), OK) };
    j.initialize(None);
    assert_eq!(j.get(vr("Fx")), 0.0);
}

#[test]
fn instances_are_independent() {
    let api = Api::load();
    let a = Instance::new(&api, "a");
    let b = Instance::new(&api, "b");
    a.initialize(None);
    b.initialize(None);
    assert_eq!(b.set(vr("Fz"), 1500.0), OK);
    for n in 0..20 {
        assert_eq!(a.step(n as f64 * 1e-3, 1e-3), OK);
        assert_eq!(b.step(n as f64 * 1e-3, 1e-3), OK);
    }
    let reference = Instance::new(&api, "ref");
    reference.initialize(None);
    for n in 0..20 {
        reference.step(n as f64 * 1e-3, 1e-3);
    }
    assert_eq!(a.get(vr("Fx")), reference.get(vr("Fx")));
    assert!(b.get(vr("Fx")) > a.get(vr("Fx")));
}

#[test]
fn unsupported_capabilities_say_why() {
    let api = Api::load();
    let i = Instance::new(&api, "caps");
    i.initialize(None);
    unsafe {
        assert_eq!((api.fmi2CancelStep)(i.c), ERROR);
        assert_eq!(
            (api.fmi2GetDirectionalDerivative)(i.c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
    }
    assert!(
        i.log
            .text()
            .contains("fmi2CancelStep: illegal call sequence (not allowed in state StepComplete)"),
        "{}",
        i.log.text()
    );
}

#[test]
fn an_existing_fmu_state_is_refilled_in_place() {
    let api = Api::load();
    let i = Instance::new(&api, "state");
    i.initialize(None);
    let mut state = null_mut();
    unsafe {
        assert_eq!((api.fmi2GetFMUstate)(i.c, &mut state), OK);
        let first = state;
        assert_eq!(i.step(0.0, 1e-3), OK);
        let fx = i.get(vr("Fx"));
        assert_eq!((api.fmi2GetFMUstate)(i.c, &mut state), OK);
        assert_eq!(state, first, "the standard's reuse: the same state object");
        assert_eq!(i.step(1e-3, 1e-3), OK);
        assert_eq!((api.fmi2SetFMUstate)(i.c, state), OK);
        assert_eq!(i.get(vr("Fx")), fx);
        let mut time = 0.0;
        assert_eq!((api.fmi2GetRealStatus)(i.c, 2, &mut time), OK);
        assert_eq!(time, 1e-3);
        assert_eq!((api.fmi2FreeFMUstate)(i.c, &mut state), OK);
        assert!(state.is_null());
        assert_eq!(
            (api.fmi2FreeFMUstate)(i.c, &mut state),
            OK,
            "freeing NULL is a no-op"
        );
        assert_eq!((api.fmi2SetFMUstate)(i.c, null_mut()), ERROR);
    }
}

#[test]
fn four_threads_with_four_instances_equal_a_serial_run() {
    let api = Api::load();
    let run = |load: f64| -> Vec<u64> {
        let inst = Instance::new(&api, &format!("wheel{load}"));
        assert_eq!(inst.set(vr("Fz"), load), OK);
        inst.initialize(None);
        (0..400)
            .map(|n| {
                let t = n as f64 * 1e-3;
                assert_eq!(inst.set(vr("Tb"), 300.0 + 200.0 * (30.0 * t).sin()), OK);
                assert_eq!(inst.step(t, 1e-3), OK);
                inst.get(vr("Fx")).to_bits()
            })
            .collect()
    };
    let loads = [4200.0, 4100.0, 2600.0, 2500.0];
    let serial: Vec<Vec<u64>> = loads.iter().map(|&l| run(l)).collect();
    let threaded: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = loads.iter().map(|&l| scope.spawn(move || run(l))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(threaded, serial, "bit for bit");
    assert_ne!(serial[0], serial[3]);
}

#[test]
fn the_library_needs_nothing_newer_than_glibc_2_17() {
    let out = std::process::Command::new("objdump")
        .arg("-T")
        .arg(library_path())
        .output()
        .expect("objdump");
    let text = String::from_utf8_lossy(&out.stdout);
    let newest = text
        .split("GLIBC_")
        .skip(1)
        .filter_map(|rest| {
            let version: String = rest
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let mut parts = version.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
            Some((parts.next()?, parts.next().unwrap_or(0)))
        })
        .max()
        .expect("versioned glibc symbols");
    assert!(
        newest <= (2, 17),
        "the packaged library needs glibc {}.{}",
        newest.0,
        newest.1
    );
    // And only the C runtime: libc, libm, libgcc_s (the unwinder).
    let dynamic = std::process::Command::new("objdump")
        .arg("-p")
        .arg(library_path())
        .output()
        .expect("objdump");
    let needed: Vec<String> = String::from_utf8_lossy(&dynamic.stdout)
        .lines()
        .filter(|l| l.trim_start().starts_with("NEEDED"))
        .filter_map(|l| l.split_whitespace().nth(1).map(String::from))
        .collect();
    for lib in &needed {
        assert!(
            [
                "libc.so.6",
                "libm.so.6",
                "libgcc_s.so.1",
                "ld-linux-x86-64.so.2",
                "libpthread.so.0",
                "libdl.so.2",
                "librt.so.1"
            ]
            .contains(&lib.as_str()),
            "unexpected dependency {lib} in {needed:?}"
        );
    }
}
