//! The FMI 2.0 C ABI: the only unsafe code of the crate.
//!
//! Each export is a few lines made by [`fmi_export!`], which turns the component pointer
//! into a `&mut Slave` through its [`Handle`] (NULL → fmi2Error), and runs the body under
//! [`guarded`]: the state-machine check of the export's [`Rule`], `catch_unwind` (a panic
//! becomes fmi2Fatal and a log line), the log line of a failure with the export's name in
//! front, and the state the outcome leads to ([`state::after`], the one status-to-state policy).
//!
//! The four functions without an instance (fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate,
//! fmi2FreeInstance) are written out below, with the same catch_unwind where they run code.

// Every unsafe block says why it is sound.
#![deny(clippy::undocumented_unsafe_blocks)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::description::{GUID, MODEL_IDENTIFIER};
use super::slave::{LogSink, Slave};
use super::snapshot::{self, Snapshot};
use super::state::{self, rules, MachineState, Rule};
use super::status::{Category, Failure, FmiResult, Status};
use super::types::*;

/// The importer's logger, called as `logger(env, name, status, category, "%s", message)`.
struct CallbackSink {
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

impl LogSink for CallbackSink {
    fn emit(&self, function: &str, status: Status, category: Category, message: &str) {
        let line = format!("{function}: {message}").replace('\0', " ");
        let line = CString::new(line).unwrap_or_default();
        let category = CString::new(category.name()).unwrap_or_default();
        // SAFETY: the importer gave this logger with this environment at instantiation and
        // keeps both valid while the instance lives; every string is NUL-terminated and the
        // "%s" format makes the message pass through vsnprintf untouched.
        unsafe {
            (self.logger)(
                self.environment,
                self.instance_name.as_ptr(),
                status as fmi2StatusRaw,
                category.as_ptr(),
                c"%s".as_ptr(),
                line.as_ptr(),
            )
        }
    }
}

/// A Rust object the importer holds behind an opaque pointer (in the manner of rustls-ffi's
/// `Castable`): the only conversions between such a pointer and the object.
trait Handle: Sized {
    /// The C API's name for the pointer, for the log.
    const NAME: &'static str;

    fn into_raw(self) -> *mut c_void {
        Box::into_raw(Box::new(self)).cast()
    }

    /// # Safety
    /// `ptr` is NULL or came from [`Handle::into_raw`] of this type and is not freed, and
    /// nothing else uses the object while the reference lives.
    unsafe fn from_raw_mut<'a>(ptr: *mut c_void) -> Option<&'a mut Self> {
        // SAFETY: by the caller's contract, a non-NULL pointer is a live Box<Self>.
        unsafe { ptr.cast::<Self>().as_mut() }
    }

    /// # Safety
    /// As [`Handle::from_raw_mut`], with no writer while the reference lives.
    unsafe fn from_raw<'a>(ptr: *const c_void) -> Option<&'a Self> {
        // SAFETY: by the caller's contract, a non-NULL pointer is a live Box<Self>.
        unsafe { ptr.cast::<Self>().as_ref() }
    }

    /// # Safety
    /// As [`Handle::from_raw_mut`], and the pointer is not used again.
    unsafe fn free(ptr: *mut c_void) {
        if !ptr.is_null() {
            // SAFETY: a live Box<Self>, given up by the caller.
            drop(unsafe { Box::from_raw(ptr.cast::<Self>()) })
        }
    }
}

impl Handle for Slave {
    const NAME: &'static str = "fmi2Component";
}

impl Handle for Snapshot {
    const NAME: &'static str = "fmi2FMUstate";
}

/// `try_handle!(ptr => Type)`: the object behind an FMU state handle, or an fmi2Error that
/// names the NULL (rustls-ffi's `try_ref_from_ptr!`).
macro_rules! try_handle {
    ($ptr:expr => $ty:ty) => {
        // SAFETY: the importer passes NULL or a handle this FMU made and has not freed (FMI
        // 2.0 API contract), and uses it for nothing else during the call.
        unsafe { <$ty as Handle>::from_raw($ptr) }
            .ok_or_else(|| Failure::error(format!("{} is NULL", <$ty as Handle>::NAME)))?
    };
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The body of every instance export: see the module documentation. A NULL instance has no
/// logger to tell, so it only returns fmi2Error.
///
/// # Safety
/// `instance` is NULL or a pointer returned by [`fmi2Instantiate`] and not yet freed.
unsafe fn guarded(
    instance: fmi2Component,
    function: &'static str,
    rule: &Rule,
    body: impl FnOnce(&mut Slave) -> FmiResult,
) -> fmi2StatusRaw {
    // SAFETY: by the contract above; the importer makes no other call on it meanwhile.
    let Some(slave) = (unsafe { Slave::from_raw_mut(instance) }) else {
        return Status::Error as fmi2StatusRaw;
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        slave.begin_call(function);
        let before = slave.state();
        if !before.allows(rule.allowed) {
            // Refused before the function runs: nothing changes, the state included.
            let failure = Failure::illegal_call(before);
            slave.report_failure(&failure);
            return failure.status;
        }
        let status = match body(slave) {
            Ok(status) => status,
            Err(failure) => {
                slave.report_failure(&failure);
                failure.status
            }
        };
        slave.set_state(state::after(rule, slave.state(), status));
        status
    }));
    let status = match outcome {
        Ok(status) => status,
        Err(payload) => {
            slave.set_state(MachineState::Fatal);
            let message = format!(
                "internal error ({}); the instance can only be freed",
                panic_text(&*payload)
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                slave.log(Status::Fatal, Category::StatusFatal, &message)
            }));
            Status::Fatal
        }
    };
    status as fmi2StatusRaw
}

/// A slice from a C array; (NULL, 0) is the empty slice and NULL with n > 0 an error.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid elements for the duration of the call.
unsafe fn input<'a, T>(ptr: *const T, n: usize, what: &str) -> FmiResult<&'a [T]> {
    match (ptr.is_null(), n) {
        (_, 0) => Ok(&[]),
        (true, _) => Err(Failure::error(format!(
            "{what} is NULL but {n} elements were announced"
        ))),
        // SAFETY: non-NULL with n elements, by the caller's contract.
        (false, _) => Ok(unsafe { std::slice::from_raw_parts(ptr, n) }),
    }
}

/// # Safety
/// As [`input`], and the elements are writable and not aliased during the call.
unsafe fn output<'a, T>(ptr: *mut T, n: usize, what: &str) -> FmiResult<&'a mut [T]> {
    match (ptr.is_null(), n) {
        (_, 0) => Ok(&mut []),
        (true, _) => Err(Failure::error(format!(
            "{what} is NULL but {n} elements were announced"
        ))),
        // SAFETY: non-NULL with n writable elements, by the caller's contract.
        (false, _) => Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) }),
    }
}

/// # Safety
/// A non-NULL `ptr` is a NUL-terminated string valid during the call.
unsafe fn text(ptr: fmi2String) -> Option<String> {
    (!ptr.is_null()).then(|| {
        // SAFETY: non-NULL here, and NUL-terminated by the caller's contract.
        unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned()
    })
}

/// Defines `#[no_mangle] extern "C" fn $name(c: fmi2Component, args…) -> fmi2Status`
/// whose body runs with `$slave: &mut Slave` under [`guarded`] and `rules::$name`.
macro_rules! fmi_export {
    ($name:ident($($arg:ident: $ty:ty),* $(,)?) |$slave:ident| $body:block) => {
        /// FMI 2.0 export; see the standard for the contract on its arguments.
        ///
        /// # Safety
        /// The arguments obey the FMI 2.0 C API.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($arg: $ty),*) -> fmi2StatusRaw {
            let body = |$slave: &mut Slave| -> FmiResult { $body };
            // SAFETY: `c` is what fmi2Instantiate returned, by the API contract.
            unsafe { guarded(c, stringify!($name), &rules::$name, body) }
        }
    };
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// The arguments obey the FMI 2.0 C API: strings are NUL-terminated or NULL, `functions`
/// points to a callback struct or is NULL.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let _ = fmu_resource_location;
    let made = catch_unwind(AssertUnwindSafe(|| -> Option<Slave> {
        // SAFETY: NULL or a valid struct, by the API contract; it is copied.
        let callbacks = unsafe { functions.as_ref() }.copied()?;
        let logger = callbacks.logger?;
        // SAFETY: strings valid during the call; each is copied.
        // fmuResourceLocation is not read: the unit needs no files (the presets in resources/
        // are for the master to load).
        let (name, guid) = unsafe { (text(instance_name), text(fmu_guid)) };
        let sink = CallbackSink {
            logger,
            environment: callbacks.component_environment,
            instance_name: CString::new(name.clone().unwrap_or_default().replace('\0', " "))
                .unwrap_or_default(),
        };
        let refuse = |why: String| {
            sink.emit(
                "fmi2Instantiate",
                Status::Error,
                Category::StatusError,
                &why,
            );
            None
        };
        if name.as_deref().is_none_or(str::is_empty) {
            return refuse("instanceName is NULL or empty".into());
        }
        if fmu_type != FMI2_COSIMULATION {
            return refuse(format!(
                "fmuType {fmu_type} requested; {MODEL_IDENTIFIER} is a co-simulation FMU only"
            ));
        }
        match guid {
            Some(g) if g == GUID => {}
            other => {
                return refuse(format!(
                    "GUID {other:?} does not match this binary's {GUID}"
                ))
            }
        }
        Some(Slave::new(Box::new(sink), logging_on != FMI2_FALSE))
    }));
    match made {
        Ok(Some(slave)) => slave.into_raw(),
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// `c` is NULL or an instance from [`fmi2Instantiate`], not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: NULL or a live instance of ours, freed exactly once by the API contract.
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe { Slave::free(c) }));
}

fmi_export!(fmi2SetDebugLogging(logging_on: fmi2Boolean, n: usize, categories: *const fmi2String) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let names: Vec<String> = unsafe { input(categories, n, "categories")? }
        .iter()
        // SAFETY: strings from the importer are NULL or NUL-terminated and valid during the call (FMI 2.0).
        .map(|&p| unsafe { text(p) }.ok_or_else(|| Failure::error("a category is NULL")))
        .collect::<FmiResult<_>>()?;
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    slave.set_debug_logging(logging_on != FMI2_FALSE, &names)
});

fmi_export!(fmi2SetupExperiment(_tolerance_defined: fmi2Boolean, _tolerance: fmi2Real, start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real) |slave| {
    slave.setup_experiment(start, (stop_defined != FMI2_FALSE).then_some(stop))
});

fmi_export!(fmi2EnterInitializationMode() | slave | { slave.enter_initialization_mode() });
fmi_export!(fmi2ExitInitializationMode() | slave | { slave.exit_initialization_mode() });
fmi_export!(fmi2Terminate() | slave | { slave.terminate() });
fmi_export!(fmi2Reset() | slave | { slave.reset() });

fmi_export!(fmi2GetReal(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Real) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    slave.get_real(unsafe { input(vr, n, "vr")? }, unsafe { output(values, n, "value")? })
});

fmi_export!(fmi2GetInteger(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Integer) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    slave.get_integer(unsafe { input(vr, n, "vr")? }, unsafe { output(values, n, "value")? })
});

fmi_export!(fmi2GetBoolean(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Boolean) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let (vr, values) = unsafe { (input(vr, n, "vr")?, output(values, n, "value")?) };
    for (r, v) in vr.iter().zip(values.iter_mut()) {
        let mut b = [false];
        slave.get_boolean(std::slice::from_ref(r), &mut b)?;
        *v = if b[0] { FMI2_TRUE } else { FMI2_FALSE };
    }
    Ok(Status::Ok)
});

fmi_export!(fmi2GetString(vr: *const fmi2ValueReference, n: usize, _values: *mut fmi2String) |_slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    match unsafe { input(vr, n, "vr")? }.first() {
        None => Ok(Status::Ok),
        Some(r) => Err(Failure::error(format!("{r} is not the value reference of a String variable (there are none)"))),
    }
});

fmi_export!(fmi2SetReal(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Real) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    slave.set_real(unsafe { input(vr, n, "vr")? }, unsafe { input(values, n, "value")? })
});

fmi_export!(fmi2SetInteger(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Integer) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    slave.set_integer(unsafe { input(vr, n, "vr")? }, unsafe { input(values, n, "value")? })
});

fmi_export!(fmi2SetBoolean(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Boolean) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let values: Vec<bool> = unsafe { input(values, n, "value")? }.iter().map(|&b| b != FMI2_FALSE).collect();
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    slave.set_boolean(unsafe { input(vr, n, "vr")? }, &values)
});

fmi_export!(fmi2SetString(vr: *const fmi2ValueReference, n: usize, _values: *const fmi2String) |_slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    match unsafe { input(vr, n, "vr")? }.first() {
        None => Ok(Status::Ok),
        Some(r) => Err(Failure::error(format!("{r} is not the value reference of a String variable (there are none)"))),
    }
});

/// The importer's FMUstate variable, for the functions that fill or free it.
///
/// # Safety
/// NULL or a pointer to the importer's variable, writable during the call.
unsafe fn state_slot<'a>(slot: *mut fmi2FMUstate) -> FmiResult<&'a mut fmi2FMUstate> {
    // SAFETY: by the caller's contract; a one-element array.
    Ok(&mut unsafe { output(slot, 1, "the FMUstate pointer")? }[0])
}

/// Puts a state into the importer's variable: into the state it holds, if any (the standard
/// lets the importer pass a previous state to be reused), or as a new one.
///
/// # Safety
/// `*slot` is NULL or a state this FMU made and has not freed.
unsafe fn store_state(
    slot: &mut fmi2FMUstate,
    fill: impl FnOnce(Option<&mut Snapshot>) -> Option<Snapshot>,
) {
    // SAFETY: by the caller's contract; the importer uses the state for nothing else meanwhile.
    if let Some(new) = fill(unsafe { Snapshot::from_raw_mut(*slot) }) {
        *slot = new.into_raw();
    }
}

fmi_export!(fmi2GetFMUstate(state: *mut fmi2FMUstate) |slave| {
    // SAFETY: the importer's FMUstate variable, holding NULL or a state of ours (FMI 2.0).
    let slot = unsafe { state_slot(state)? };
    // SAFETY: the importer's variable holds NULL or one of our states (API contract).
    unsafe {
        store_state(slot, |existing| match existing {
            Some(existing) => {
                slave.snapshot_into(existing);
                None
            }
            None => Some(slave.snapshot()),
        })
    };
    Ok(Status::Ok)
});

fmi_export!(fmi2SetFMUstate(state: fmi2FMUstate) |slave| {
    slave.restore(try_handle!(state => Snapshot))
});

fmi_export!(fmi2FreeFMUstate(state: *mut fmi2FMUstate) |_slave| {
    // A NULL pointer, or one to NULL, frees nothing (FMI 2.0).
    if !state.is_null() {
        // SAFETY: the importer's FMUstate variable, holding NULL or a state of ours (FMI 2.0).
        let slot = unsafe { state_slot(state)? };
        // SAFETY: NULL or a state this FMU made and has not freed; the variable is cleared.
        unsafe { Snapshot::free(std::mem::replace(slot, std::ptr::null_mut())) };
    }
    Ok(Status::Ok)
});

fmi_export!(fmi2SerializedFMUstateSize(state: fmi2FMUstate, size: *mut usize) |_slave| {
    let bytes = snapshot::serialize(try_handle!(state => Snapshot));
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let size = unsafe { output(size, 1, "size")? };
    size[0] = bytes.len();
    Ok(Status::Ok)
});

fmi_export!(fmi2SerializeFMUstate(state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) |_slave| {
    let serialized = snapshot::serialize(try_handle!(state => Snapshot));
    if size < serialized.len() {
        return Err(Failure::error(format!("buffer of {size} bytes, the state needs {}", serialized.len())));
    }
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let target = unsafe { output(bytes.cast::<u8>(), serialized.len(), "serializedState")? };
    target.copy_from_slice(&serialized);
    Ok(Status::Ok)
});

fmi_export!(fmi2DeSerializeFMUstate(bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) |_slave| {
    // SAFETY: the importer's FMUstate variable, holding NULL or a state of ours (FMI 2.0).
    let slot = unsafe { state_slot(state)? };
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let buffer = unsafe { input(bytes.cast::<u8>(), size, "serializedState")? };
    let snapshot = snapshot::deserialize(buffer).map_err(|why| Failure::error(format!("rejected: {why}")))?;
    // SAFETY: the importer's variable holds NULL or one of our states (API contract).
    unsafe {
        store_state(slot, |existing| match existing {
            Some(existing) => {
                *existing = snapshot;
                None
            }
            None => Some(snapshot),
        })
    };
    Ok(Status::Ok)
});

fmi_export!(fmi2GetDirectionalDerivative(_unknown: *const fmi2ValueReference, _nu: usize, _known: *const fmi2ValueReference, _nk: usize, _dv_known: *const fmi2Real, _dv_unknown: *mut fmi2Real) |_slave| {
    Err(Failure::unsupported("providesDirectionalDerivative is false"))
});

fmi_export!(fmi2SetRealInputDerivatives(vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, values: *const fmi2Real) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let (vr, order, values) = unsafe { (input(vr, n, "vr")?, input(order, n, "order")?, input(values, n, "value")?) };
    slave.set_input_derivatives(vr, order, values)
});

fmi_export!(fmi2GetRealOutputDerivatives(_vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _values: *mut fmi2Real) |_slave| {
    Err(Failure::unsupported("maxOutputDerivativeOrder is 0"))
});

fmi_export!(fmi2DoStep(current: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) |slave| {
    slave.do_step(current, h)
});

// Its rule allows it in no state (no step is ever pending): the guard refuses it first.
fmi_export!(
    fmi2CancelStep() | _slave | {
        Err(Failure::unsupported(
            "fmi2DoStep always completes synchronously",
        ))
    }
);

/// fmi2StatusKind values.
const DO_STEP_STATUS: c_int = 0;
const PENDING_STATUS: c_int = 1;
const LAST_SUCCESSFUL_TIME: c_int = 2;
const TERMINATED: c_int = 3;

fn no_status(kind: c_int) -> Failure {
    let why = match kind {
        DO_STEP_STATUS | PENDING_STATUS => "no asynchronous step is ever pending".to_string(),
        _ => format!("status kind {kind} is not provided by this function"),
    };
    Failure::discard(why)
}

fmi_export!(fmi2GetStatus(kind: c_int, _value: *mut fmi2StatusRaw) |_slave| {
    Err(no_status(kind))
});

fmi_export!(fmi2GetRealStatus(kind: c_int, value: *mut fmi2Real) |slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let value = unsafe { output(value, 1, "value")? };
    match kind {
        LAST_SUCCESSFUL_TIME => {
            value[0] = slave.last_successful_time();
            Ok(Status::Ok)
        }
        _ => Err(no_status(kind)),
    }
});

fmi_export!(fmi2GetIntegerStatus(kind: c_int, _value: *mut fmi2Integer) |_slave| {
    Err(no_status(kind))
});

fmi_export!(fmi2GetBooleanStatus(kind: c_int, value: *mut fmi2Boolean) |_slave| {
    // SAFETY: arrays of the announced length from the importer, valid during the call (FMI 2.0).
    let value = unsafe { output(value, 1, "value")? };
    match kind {
        TERMINATED => {
            value[0] = FMI2_FALSE;
            Ok(Status::Ok)
        }
        _ => Err(no_status(kind)),
    }
});

fmi_export!(fmi2GetStringStatus(kind: c_int, _value: *mut fmi2String) |_slave| {
    Err(no_status(kind))
});
