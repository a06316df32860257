//! The FFI layer under Miri (`cargo xtask miri`): the exports called as Rust functions through
//! a lifecycle, getters and setters with NULL and short arrays, FMU states got, set, freed and
//! serialized, and log messages with `%` in them. Natively these run in the normal suite too.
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
