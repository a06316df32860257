//! The FMI 2.0 C ABI: the only unsafe code of the crate.
//!
//! Each export is a few lines made by [`fmi_export!`], which turns the component pointer
//! into a `&mut Slave` (NULL → fmi2Error), checks the call against the state mask of
//! [`super::state::allowed`], runs the body inside `catch_unwind` (a panic becomes
//! fmi2Fatal and a log line) and logs the failure a body returns.
//!
//! The four functions without an instance (fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate,
//! fmi2FreeInstance) are written out below, with the same catch_unwind where they run code.

use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::description::{GUID, MODEL_IDENTIFIER};
use super::slave::{LogSink, Slave};
use super::snapshot::{self, Snapshot};
use super::state::allowed;
use super::status::{Category, Failure, FmiResult, Status};
use super::types::*;

/// The importer's logger, called as `logger(env, name, status, category, "%s", message)`.
struct CallbackSink {
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

impl LogSink for CallbackSink {
    fn emit(&self, status: Status, category: Category, message: &str) {
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let category = match category {
            Category::Events => c"logEvents",
            Category::StatusWarning => c"logStatusWarning",
            Category::StatusError => c"logStatusError",
            Category::StatusFatal => c"logStatusFatal",
            Category::All => c"logAll",
        };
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
                message.as_ptr(),
            )
        }
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The body of every instance export: see the module documentation.
///
/// # Safety
/// `instance` is NULL or a pointer returned by [`fmi2Instantiate`] and not yet freed.
unsafe fn guarded(
    instance: fmi2Component,
    function: &'static str,
    mask: u32,
    body: impl FnOnce(&mut Slave) -> FmiResult,
) -> fmi2StatusRaw {
    // SAFETY: by the contract above, a non-NULL pointer is a live Box<Slave> of ours.
    let Some(slave) = (unsafe { (instance as *mut Slave).as_mut() }) else {
        return Status::Error as fmi2StatusRaw;
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if !slave.state().allows(mask) {
            return Err(Failure::illegal_call(function, slave.state()));
        }
        body(slave)
    }));
    let status = match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            let _ = catch_unwind(AssertUnwindSafe(|| slave.report_failure(&failure)));
            failure.status
        }
        Err(payload) => {
            slave.enter_fatal();
            let message = format!(
                "{function}: internal error ({}); the instance can only be freed",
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
    // SAFETY: by the caller's contract.
    (!ptr.is_null()).then(|| {
        unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned()
    })
}

/// Defines `#[no_mangle] extern "C" fn $name(c: fmi2Component, args…) -> fmi2Status`
/// whose body runs with `$slave: &mut Slave` under [`guarded`] and `allowed::$name`.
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
            unsafe { guarded(c, stringify!($name), allowed::$name, body) }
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
    let made = catch_unwind(AssertUnwindSafe(|| -> Option<Box<Slave>> {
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
                Status::Error,
                Category::StatusError,
                &format!("fmi2Instantiate: {why}"),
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
        Some(Box::new(Slave::new(
            Box::new(sink),
            logging_on != FMI2_FALSE,
        )))
    }));
    match made {
        Ok(Some(slave)) => Box::into_raw(slave) as fmi2Component,
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// `c` is NULL or an instance from [`fmi2Instantiate`], not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        // SAFETY: a live Box<Slave> of ours, freed exactly once by the API contract.
        let _ = catch_unwind(AssertUnwindSafe(|| {
            drop(unsafe { Box::from_raw(c as *mut Slave) })
        }));
    }
}

fmi_export!(fmi2SetDebugLogging(logging_on: fmi2Boolean, n: usize, categories: *const fmi2String) |slave| {
    let names: Vec<String> = unsafe { input(categories, n, "categories")? }
        .iter()
        .map(|&p| unsafe { text(p) }.ok_or_else(|| Failure::error("fmi2SetDebugLogging: a category is NULL")))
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
    slave.get_real(unsafe { input(vr, n, "vr")? }, unsafe { output(values, n, "value")? })
});

fmi_export!(fmi2GetInteger(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Integer) |slave| {
    slave.get_integer(unsafe { input(vr, n, "vr")? }, unsafe { output(values, n, "value")? })
});

fmi_export!(fmi2GetBoolean(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Boolean) |slave| {
    let (vr, values) = unsafe { (input(vr, n, "vr")?, output(values, n, "value")?) };
    for (r, v) in vr.iter().zip(values.iter_mut()) {
        let mut b = [false];
        slave.get_boolean(std::slice::from_ref(r), &mut b)?;
        *v = if b[0] { FMI2_TRUE } else { FMI2_FALSE };
    }
    Ok(Status::Ok)
});

fmi_export!(fmi2GetString(vr: *const fmi2ValueReference, n: usize, _values: *mut fmi2String) |_slave| {
    match unsafe { input(vr, n, "vr")? }.first() {
        None => Ok(Status::Ok),
        Some(r) => Err(Failure::error(format!("fmi2GetString: {r} is not the value reference of a String variable (there are none)"))),
    }
});

fmi_export!(fmi2SetReal(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Real) |slave| {
    slave.set_real(unsafe { input(vr, n, "vr")? }, unsafe { input(values, n, "value")? })
});

fmi_export!(fmi2SetInteger(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Integer) |slave| {
    slave.set_integer(unsafe { input(vr, n, "vr")? }, unsafe { input(values, n, "value")? })
});

fmi_export!(fmi2SetBoolean(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Boolean) |slave| {
    let values: Vec<bool> = unsafe { input(values, n, "value")? }.iter().map(|&b| b != FMI2_FALSE).collect();
    slave.set_boolean(unsafe { input(vr, n, "vr")? }, &values)
});

fmi_export!(fmi2SetString(vr: *const fmi2ValueReference, n: usize, _values: *const fmi2String) |_slave| {
    match unsafe { input(vr, n, "vr")? }.first() {
        None => Ok(Status::Ok),
        Some(r) => Err(Failure::error(format!("fmi2SetString: {r} is not the value reference of a String variable (there are none)"))),
    }
});

fmi_export!(fmi2GetFMUstate(state: *mut fmi2FMUstate) |slave| {
    // SAFETY: a non-NULL pointer to the importer's FMUstate variable.
    let slot = unsafe { state.as_mut() }.ok_or_else(|| Failure::error("fmi2GetFMUstate: FMUstate pointer is NULL"))?;
    // SAFETY: a non-NULL *slot is a state this FMU made (standard: pass a previous state to reuse).
    match unsafe { (*slot as *mut Snapshot).as_mut() } {
        Some(existing) => slave.snapshot_into(existing),
        None => *slot = Box::into_raw(Box::new(slave.snapshot())) as fmi2FMUstate,
    }
    Ok(Status::Ok)
});

fmi_export!(fmi2SetFMUstate(state: fmi2FMUstate) |slave| {
    // SAFETY: NULL or a state this FMU made.
    let snapshot = unsafe { (state as *const Snapshot).as_ref() }.ok_or_else(|| Failure::error("fmi2SetFMUstate: FMUstate is NULL"))?;
    slave.restore(snapshot)
});

fmi_export!(fmi2FreeFMUstate(state: *mut fmi2FMUstate) |_slave| {
    // SAFETY: NULL, or a pointer to NULL or to a state this FMU made and has not freed.
    if let Some(slot) = unsafe { state.as_mut() } {
        if !slot.is_null() {
            drop(unsafe { Box::from_raw(*slot as *mut Snapshot) });
            *slot = std::ptr::null_mut();
        }
    }
    Ok(Status::Ok)
});

/// # Safety
/// NULL or a state this FMU made.
unsafe fn snapshot_ref<'a>(state: fmi2FMUstate, function: &str) -> FmiResult<&'a Snapshot> {
    // SAFETY: by the caller's contract.
    unsafe { (state as *const Snapshot).as_ref() }
        .ok_or_else(|| Failure::error(format!("{function}: FMUstate is NULL")))
}

fmi_export!(fmi2SerializedFMUstateSize(state: fmi2FMUstate, size: *mut usize) |_slave| {
    let bytes = snapshot::serialize(unsafe { snapshot_ref(state, "fmi2SerializedFMUstateSize")? });
    let size = unsafe { output(size, 1, "size")? };
    size[0] = bytes.len();
    Ok(Status::Ok)
});

fmi_export!(fmi2SerializeFMUstate(state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) |_slave| {
    let serialized = snapshot::serialize(unsafe { snapshot_ref(state, "fmi2SerializeFMUstate")? });
    if size < serialized.len() {
        return Err(Failure::error(format!("fmi2SerializeFMUstate: buffer of {size} bytes, the state needs {}", serialized.len())));
    }
    let target = unsafe { output(bytes as *mut u8, serialized.len(), "serializedState")? };
    target.copy_from_slice(&serialized);
    Ok(Status::Ok)
});

fmi_export!(fmi2DeSerializeFMUstate(bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) |_slave| {
    let slot = unsafe { state.as_mut() }.ok_or_else(|| Failure::error("fmi2DeSerializeFMUstate: FMUstate pointer is NULL"))?;
    let buffer = unsafe { input(bytes as *const u8, size, "serializedState")? };
    let snapshot = snapshot::deserialize(buffer).map_err(|why| Failure::error(format!("fmi2DeSerializeFMUstate: rejected: {why}")))?;
    // SAFETY: a non-NULL *slot is a state this FMU made; it is overwritten in place.
    match unsafe { (*slot as *mut Snapshot).as_mut() } {
        Some(existing) => *existing = snapshot,
        None => *slot = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate,
    }
    Ok(Status::Ok)
});

fmi_export!(fmi2GetDirectionalDerivative(_unknown: *const fmi2ValueReference, _nu: usize, _known: *const fmi2ValueReference, _nk: usize, _dv_known: *const fmi2Real, _dv_unknown: *mut fmi2Real) |_slave| {
    Err(Failure::unsupported("fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false"))
});

fmi_export!(fmi2SetRealInputDerivatives(vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, values: *const fmi2Real) |slave| {
    let (vr, order, values) = unsafe { (input(vr, n, "vr")?, input(order, n, "order")?, input(values, n, "value")?) };
    slave.set_input_derivatives(vr, order, values)
});

fmi_export!(fmi2GetRealOutputDerivatives(_vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _values: *mut fmi2Real) |_slave| {
    Err(Failure::unsupported("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0"))
});

fmi_export!(fmi2DoStep(current: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) |slave| {
    slave.do_step(current, h)
});

fmi_export!(
    fmi2CancelStep() | _slave | {
        Err(Failure::unsupported(
            "fmi2CancelStep",
            "fmi2DoStep always completes synchronously",
        ))
    }
);

/// fmi2StatusKind values.
const DO_STEP_STATUS: c_int = 0;
const PENDING_STATUS: c_int = 1;
const LAST_SUCCESSFUL_TIME: c_int = 2;
const TERMINATED: c_int = 3;

fn no_status(function: &str, kind: c_int) -> Failure {
    let why = match kind {
        DO_STEP_STATUS | PENDING_STATUS => "no asynchronous step is ever pending".to_string(),
        _ => format!("status kind {kind} is not provided by this function"),
    };
    Failure::discard(format!("{function}: {why}"))
}

fmi_export!(fmi2GetStatus(kind: c_int, _value: *mut fmi2StatusRaw) |_slave| {
    Err(no_status("fmi2GetStatus", kind))
});

fmi_export!(fmi2GetRealStatus(kind: c_int, value: *mut fmi2Real) |slave| {
    let value = unsafe { output(value, 1, "value")? };
    match kind {
        LAST_SUCCESSFUL_TIME => {
            value[0] = slave.last_successful_time();
            Ok(Status::Ok)
        }
        _ => Err(no_status("fmi2GetRealStatus", kind)),
    }
});

fmi_export!(fmi2GetIntegerStatus(kind: c_int, _value: *mut fmi2Integer) |_slave| {
    Err(no_status("fmi2GetIntegerStatus", kind))
});

fmi_export!(fmi2GetBooleanStatus(kind: c_int, value: *mut fmi2Boolean) |_slave| {
    let value = unsafe { output(value, 1, "value")? };
    match kind {
        TERMINATED => {
            value[0] = FMI2_FALSE;
            Ok(Status::Ok)
        }
        _ => Err(no_status("fmi2GetBooleanStatus", kind)),
    }
});

fmi_export!(fmi2GetStringStatus(kind: c_int, _value: *mut fmi2String) |_slave| {
    Err(no_status("fmi2GetStringStatus", kind))
});
