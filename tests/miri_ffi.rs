//! The FFI layer under Miri (`cargo xtask miri`): the exports called as Rust functions through
//! a lifecycle, getters and setters with NULL and short arrays, FMU states got, set, freed and
//! serialized, and log messages with `%` in them; the FMI 3.0 exports through a lifecycle with
//! arrays, out-arguments and NULLs. Natively these run in the normal suite too.
//!
//! Under Miri the logger is a real C-variadic function (nightly's `c_variadic`): Miri checks
//! that a variadic call reaches a variadic callee, as an importer's logger is.
#![cfg_attr(miri, feature(c_variadic))]

mod fuzzing;

#[cfg(miri)]
use std::ffi::{c_char, c_void, CStr};
use std::ffi::{c_int, CString};

#[cfg(miri)]
static LOGGED: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

/// The importer's logger, as importers declare it: `(env, name, status, category, format, ...)`.
#[cfg(miri)]
unsafe extern "C" fn variadic_logger(
    _env: *mut c_void,
    name: *const c_char,
    _status: c_int,
    _category: *const c_char,
    format: *const c_char,
    mut args: ...
) {
    unsafe {
        assert_eq!(CStr::from_ptr(format).to_bytes(), b"%s");
        let message: *const c_char = args.next_arg();
        let line = format!(
            "{}: {}",
            CStr::from_ptr(name).to_string_lossy(),
            CStr::from_ptr(message).to_string_lossy()
        );
        LOGGED.lock().unwrap().push(line);
    }
}

fn callbacks() -> fmi2CallbackFunctions {
    #[cfg(miri)]
    {
        fmi2CallbackFunctions {
            logger: Some(variadic_logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        }
    }
    #[cfg(not(miri))]
    fuzzing::callbacks()
}

use brake_contact::fmi::description::REAL_VARIABLES;
use brake_contact::fmi::ffi::*;
use brake_contact::fmi::types::*;

fn vr(name: &str) -> u32 {
    REAL_VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap()
        .value_reference
}

#[test]
fn lifecycle_states_and_bad_arrays() {
    let cb = callbacks();
    let c = fuzzing::instantiate(4 | 8, &cb).unwrap(); // logging on
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        for k in 0..3 {
            assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, 1), 0);
        }
        let refs = [vr("Fx"), vr("mu")];
        let mut out = [0.0; 2];
        assert_eq!(fmi2GetReal(c, refs.as_ptr(), 2, out.as_mut_ptr()), 0);
        assert!(out[0] < 0.0 && out[1] > 0.0);
        // A state to come back to after an fmi2Error (the error state).
        let mut good: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut good), 0);
        // NULL with a length: fmi2Error; NULL with none is fine, and gets work in the error state.
        assert_eq!(fmi2GetReal(c, refs.as_ptr(), 2, std::ptr::null_mut()), 3);
        assert_eq!(fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()), 0);
        assert_eq!(fmi2SetReal(c, std::ptr::null(), 1, out.as_ptr()), 3);
        assert_eq!(fmi2SetFMUstate(c, good), 0);
        // A short array: one value for one reference, though two references exist.
        let fz = [vr("Fz")];
        assert_eq!(fmi2SetReal(c, fz.as_ptr(), 1, [2900.0].as_ptr()), 0);
        // A refused value, logged with its name and value: fmi2Discard, the state stays.
        assert_eq!(fmi2SetReal(c, fz.as_ptr(), 1, [f64::NAN].as_ptr()), 2);
        // States: get, step, set back, serialize, deserialize, free.
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), 0);
        assert_eq!(fmi2DoStep(c, 3e-3, 1e-3, 1), 0);
        assert_eq!(fmi2SetFMUstate(c, state), 0);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), 0);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size), 0);
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size - 1),
            3
        );
        let mut back: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut back),
            0
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size / 2, &mut back),
            3
        );
        assert_eq!(fmi2SetFMUstate(c, back), 0);
        assert_eq!(fmi2FreeFMUstate(c, &mut back), 0);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), 0);
        assert_eq!(fmi2FreeFMUstate(c, &mut good), 0);
        assert!(state.is_null() && good.is_null());
        let mut flag: c_int = 0;
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut flag), 0); // fmi2Terminated
        assert_eq!(fmi2Terminate(c), 0);
        // Log lines with % in what they quote.
        let category = CString::new("%s%n%d").unwrap();
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, &category.as_ptr()), 3);
        assert_eq!(fmi2Reset(c), 0);
        fmi2FreeInstance(c);
    }
    #[cfg(miri)]
    {
        let logged = LOGGED.lock().unwrap();
        assert!(
            logged
                .iter()
                .any(|l| l.starts_with("fuzz %s %n: ") && l.contains("\"%s%n%d\"")),
            "{logged:?}"
        );
    }
}

/// The FMI 3.0 logMessage callback: not variadic, the message as it is.
unsafe extern "C" fn message_logger(
    environment: *mut std::ffi::c_void,
    _status: c_int,
    _category: *const std::ffi::c_char,
    message: *const std::ffi::c_char,
) {
    // SAFETY: the environment is the test's Vec, the message a NUL-terminated string.
    unsafe {
        let lines = &mut *environment.cast::<Vec<String>>();
        lines.push(
            std::ffi::CStr::from_ptr(message)
                .to_string_lossy()
                .into_owned(),
        );
    }
}

#[test]
fn fmi3_lifecycle_arrays_and_out_arguments() {
    use brake_contact::fmi::description::{fmi3, GUID};
    let mut lines: Vec<String> = Vec::new();
    let name = CString::new("fmi3").unwrap();
    let token = CString::new(GUID).unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            1,
            0,
            0,
            std::ptr::null(),
            0,
            (&mut lines as *mut Vec<String>).cast(),
            Some(message_logger),
            std::ptr::null(),
        );
        assert!(!c.is_null());
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0), 0);
        assert_eq!(fmi3ExitInitializationMode(c), 0);
        let (mut event, mut terminate, mut early, mut last) = (1u8, 1u8, 1u8, f64::NAN);
        assert_eq!(
            fmi3DoStep(
                c,
                0.0,
                1e-3,
                1,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last
            ),
            0
        );
        assert_eq!((event, terminate, early, last), (0, 0, 0, 1e-3));
        // A profile array and a scalar in one call: 41 + 1 values.
        let refs = [vr("contact.tau[1]"), vr("Fx")];
        assert!(matches!(
            fmi3::float64_reference(refs[0]),
            Some(fmi3::Float64Reference::Elements { count: 41, .. })
        ));
        let mut values = [f64::NAN; 42];
        assert_eq!(
            fmi3GetFloat64(c, refs.as_ptr(), 2, values.as_mut_ptr(), 42),
            0
        );
        assert!(values.iter().all(|v| v.is_finite()) && values[41] < 0.0);
        // NULL out-arguments and arrays: fmi3Error, before anything is stepped or read.
        let null = std::ptr::null_mut();
        assert_eq!(
            fmi3DoStep(
                c,
                1e-3,
                1e-3,
                1,
                null,
                &mut terminate,
                &mut early,
                &mut last
            ),
            3
        );
        assert_eq!(fmi3Reset(c), 0);
        assert_eq!(
            fmi3SetFloat64(c, std::ptr::null(), 1, values.as_ptr(), 1),
            3
        );
        assert_eq!(fmi3Reset(c), 0);
        // Get is allowed in Instantiated (FMI 3.0); 41 values for 42 is refused.
        assert_eq!(
            fmi3GetFloat64(c, refs.as_ptr(), 2, values.as_mut_ptr(), 41),
            3
        );
        assert_eq!(fmi3GetFloat64(c, std::ptr::null(), 0, null.cast(), 0), 0);
        // States through the shared bodies.
        assert_eq!(fmi3Reset(c), 0);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi3ExitInitializationMode(c), 0);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut state), 0);
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(c, state, &mut size), 0);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size), 0);
        let mut back: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut back),
            0
        );
        assert_eq!(fmi3SetFMUState(c, back), 0);
        assert_eq!(fmi3FreeFMUState(c, &mut back), 0);
        assert_eq!(fmi3FreeFMUState(c, &mut state), 0);
        assert!(state.is_null() && back.is_null());
        // An export for a capability the unit lacks: fmi3Error with the reason.
        assert_eq!(fmi3EnterEventMode(c), 3);
        fmi3FreeInstance(c);
    }
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("fmi3DoStep: eventHandlingNeeded is NULL")),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("fmi3EnterEventMode: not supported by BrakeContact")),
        "{lines:?}"
    );
}
