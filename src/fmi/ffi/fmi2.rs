//! The FMI 2.0 exports: the 34 functions of fmi2Functions.h, on the shared guard of
//! [`super`].

use std::ffi::{c_char, c_int, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::{log_line, text, Handle};
use crate::fmi::description::MODEL_IDENTIFIER;
use crate::fmi::slave::{LogSink, Slave};
use crate::fmi::state::Standard;
use crate::fmi::status::{Category, Failure, Status};
use crate::fmi::types::*;

/// The importer's logger, called as `logger(env, name, status, category, "%s", message)`.
struct CallbackSink {
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

impl LogSink for CallbackSink {
    fn emit(&self, function: &str, status: Status, category: Category, message: &str) {
        let (line, category) = log_line(function, category, message);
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
                Standard::Fmi2.instantiate(),
                Status::Error,
                Category::StatusError,
                &why,
            );
            None
        };
        if let Some(why) = super::refuse_identity(name.as_deref(), guid.as_deref(), "GUID") {
            return refuse(why);
        }
        if fmu_type != FMI2_COSIMULATION {
            return refuse(format!(
                "fmuType {fmu_type} requested; {MODEL_IDENTIFIER} is a co-simulation FMU only"
            ));
        }
        Some(Slave::new(
            Box::new(sink),
            logging_on != FMI2_FALSE,
            Standard::Fmi2,
        ))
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
    super::set_debug_logging(slave, logging_on != FMI2_FALSE, n, categories)
});

fmi_export!(fmi2SetupExperiment(_tolerance_defined: fmi2Boolean, _tolerance: fmi2Real, start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real) |slave| {
    slave.setup_experiment(start, (stop_defined != FMI2_FALSE).then_some(stop))
});

fmi_export!(fmi2EnterInitializationMode() | slave | { slave.enter_initialization_mode() });
fmi_export!(fmi2ExitInitializationMode() | slave | { slave.exit_initialization_mode() });
fmi_export!(fmi2Terminate() | slave | { slave.terminate() });
fmi_export!(fmi2Reset() | slave | { slave.reset() });

fmi_export!(fmi2GetReal(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Real) |slave| {
    slave.get_real(c_array!(vr, n), c_array!(mut values, n))
});

fmi_export!(fmi2GetInteger(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Integer) |slave| {
    slave.get_integer(c_array!(vr, n), c_array!(mut values, n))
});

fmi_export!(fmi2GetBoolean(vr: *const fmi2ValueReference, n: usize, values: *mut fmi2Boolean) |slave| {
    super::get_boolean(slave, c_array!(vr, n), c_array!(mut values, n), [FMI2_FALSE, FMI2_TRUE])
});

fmi_export!(fmi2GetString(vr: *const fmi2ValueReference, n: usize, _values: *mut fmi2String) |_slave| {
    match c_array!(vr, n).first() {
        None => Ok(Status::Ok),
        Some(&r) => Err(Failure::no_variables_of("String", r)),
    }
});

fmi_export!(fmi2SetReal(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Real) |slave| {
    slave.set_real(c_array!(vr, n), c_array!(values, n))
});

fmi_export!(fmi2SetInteger(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Integer) |slave| {
    slave.set_integer(c_array!(vr, n), c_array!(values, n))
});

fmi_export!(fmi2SetBoolean(vr: *const fmi2ValueReference, n: usize, values: *const fmi2Boolean) |slave| {
    let values: Vec<bool> = c_array!(values, n).iter().map(|&b| b != FMI2_FALSE).collect();
    slave.set_boolean(c_array!(vr, n), &values)
});

fmi_export!(fmi2SetString(vr: *const fmi2ValueReference, n: usize, _values: *const fmi2String) |_slave| {
    match c_array!(vr, n).first() {
        None => Ok(Status::Ok),
        Some(&r) => Err(Failure::no_variables_of("String", r)),
    }
});

fmi_export!(fmi2GetFMUstate(state: *mut fmi2FMUstate) |slave| { super::get_state(slave, state) });
fmi_export!(fmi2SetFMUstate(state: fmi2FMUstate) |slave| { super::set_state(slave, state) });
fmi_export!(fmi2FreeFMUstate(state: *mut fmi2FMUstate) |_slave| { super::free_state(state) });

fmi_export!(fmi2SerializedFMUstateSize(state: fmi2FMUstate, size: *mut usize) |_slave| {
    super::serialized_state_size(state, size)
});

fmi_export!(fmi2SerializeFMUstate(state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) |_slave| {
    super::serialize_state(state, bytes.cast(), size)
});

fmi_export!(fmi2DeSerializeFMUstate(bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) |slave| {
    super::deserialize_state(slave, bytes.cast(), size, state)
});

fmi_export!(fmi2GetDirectionalDerivative(_unknown: *const fmi2ValueReference, _nu: usize, _known: *const fmi2ValueReference, _nk: usize, _dv_known: *const fmi2Real, _dv_unknown: *mut fmi2Real) |_slave| {
    Err(Failure::unsupported("providesDirectionalDerivative is false"))
});

fmi_export!(fmi2SetRealInputDerivatives(vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, values: *const fmi2Real) |slave| {
    let (vr, order, values) = (c_array!(vr, n), c_array!(order, n), c_array!(values, n));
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
    let value = c_array!(mut value, 1);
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
    let value = c_array!(mut value, 1);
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
