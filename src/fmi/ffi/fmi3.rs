//! The FMI 3.0 exports: every function of fmi3Functions.h (75), on the shared guard of
//! [`super`] and the same [`Slave`] as FMI 2.0.
//!
//! The unit is a Co-Simulation FMU without events, clocks, intermediate update or
//! derivatives: the functions for those log why and return fmi3Error, and Instantiate for
//! Model Exchange and Scheduled Execution returns NULL. Float64 value references name a
//! scalar, an array (the `contact.*` profiles, [`float64_reference`]) or `time`.

use std::ffi::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::{log_line, text, Handle};
use crate::fmi::description::fmi3::{float64_reference, Float64Reference};
use crate::fmi::description::{boolean_variable, integer_variable, MODEL_IDENTIFIER};
use crate::fmi::slave::{LogSink, Slave};
use crate::fmi::state::Standard;
use crate::fmi::status::{Category, Failure, FmiResult, Status};
use crate::fmi::types::*;

/// The importer's logMessage callback (which FMI 3.0 lets be NULL: then nothing is logged).
struct MessageSink {
    log_message: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
}

impl LogSink for MessageSink {
    fn emit(&self, function: &str, status: Status, category: Category, message: &str) {
        let Some(log_message) = self.log_message else {
            return;
        };
        let (line, category) = log_line(function, category, message);
        // SAFETY: the importer gave this callback with this environment at instantiation and
        // keeps both valid while the instance lives; both strings are NUL-terminated. The
        // message is passed as it is: fmi3LogMessageCallback takes no format string.
        unsafe {
            log_message(
                self.environment,
                status as c_int,
                category.as_ptr(),
                line.as_ptr(),
            )
        }
    }
}

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// The arguments obey the FMI 3.0 C API: strings are NUL-terminated or NULL, the array has
/// `n_required` elements or is NULL, the callback is NULL or valid with `environment`.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // fmi3InstantiateCoSimulationTYPE
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _intermediate_update: fmi3UnusedCallback,
) -> fmi3Instance {
    // resourcePath is not read: the unit needs no files (the presets in resources/ are for
    // the importer to load).
    let _ = resource_path;
    let made = catch_unwind(AssertUnwindSafe(|| -> Option<Slave> {
        // SAFETY: strings valid during the call; each is copied.
        let (name, token) = unsafe { (text(instance_name), text(instantiation_token)) };
        let sink = MessageSink {
            log_message,
            environment: instance_environment,
        };
        let refuse = |why: String| {
            let function = Standard::Fmi3.instantiate();
            sink.emit(function, Status::Error, Category::StatusError, &why);
            None
        };
        if let Some(why) =
            super::refuse_identity(name.as_deref(), token.as_deref(), "instantiationToken")
        {
            return refuse(why);
        }
        if event_mode_used != FMI3_FALSE {
            return refuse(
                "eventModeUsed is true, but the unit has no events (hasEventMode is false)".into(),
            );
        }
        if n_required_intermediate_variables > 0 {
            return refuse(format!(
                "{n_required_intermediate_variables} required intermediate variables, but the unit provides no intermediate update (providesIntermediateUpdate is false)"
            ));
        }
        // earlyReturnAllowed needs nothing: the unit always completes the step.
        let _ = early_return_allowed;
        Some(Slave::new(
            Box::new(sink),
            logging_on != FMI3_FALSE,
            Standard::Fmi3,
        ))
    }));
    match made {
        Ok(Some(slave)) => slave.into_raw(),
        _ => std::ptr::null_mut(),
    }
}

/// Logs, through the callback if there is one, why an interface the unit lacks cannot be
/// instantiated; the caller returns NULL.
fn refuse_interface(
    function: &str,
    log_message: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
    interface: &str,
) -> fmi3Instance {
    let sink = MessageSink {
        log_message,
        environment,
    };
    let why = format!("{MODEL_IDENTIFIER} has no {interface} interface, only Co-Simulation");
    let _ = catch_unwind(AssertUnwindSafe(|| {
        sink.emit(function, Status::Error, Category::StatusError, &why)
    }));
    std::ptr::null_mut()
}

/// # Safety
/// The arguments obey the FMI 3.0 C API; the callback is NULL or valid with `environment`.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateModelExchange",
        log_message,
        instance_environment,
        "Model Exchange",
    )
}

/// # Safety
/// The arguments obey the FMI 3.0 C API; the callback is NULL or valid with `environment`.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // fmi3InstantiateScheduledExecutionTYPE
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _clock_update: fmi3UnusedCallback,
    _lock_preemption: fmi3UnusedCallback,
    _unlock_preemption: fmi3UnusedCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        log_message,
        instance_environment,
        "Scheduled Execution",
    )
}

/// # Safety
/// `instance` is NULL or an instance from [`fmi3InstantiateCoSimulation`], not used again
/// afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: NULL or a live instance of ours, freed exactly once by the API contract.
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe { Slave::free(instance) }));
}

fmi_export!(fmi3SetDebugLogging(logging_on: fmi3Boolean, n: usize, categories: *const fmi3String) |slave| {
    super::set_debug_logging(slave, logging_on != FMI3_FALSE, n, categories)
});

fmi_export!(fmi3EnterInitializationMode(_tolerance_defined: fmi3Boolean, _tolerance: fmi3Float64, start: fmi3Float64, stop_defined: fmi3Boolean, stop: fmi3Float64) |slave| {
    slave.setup_experiment(start, (stop_defined != FMI3_FALSE).then_some(stop))?;
    slave.enter_initialization_mode()
});

fmi_export!(fmi3ExitInitializationMode() | slave | { slave.exit_initialization_mode() });
fmi_export!(fmi3Terminate() | slave | { slave.terminate() });
fmi_export!(fmi3Reset() | slave | { slave.reset() });

/// The values the Float64 value references hold, checked against `nValues`.
fn float64_values(vrs: &[fmi3ValueReference], n_values: usize) -> FmiResult<usize> {
    let mut total = 0;
    for &vr in vrs {
        total += float64_reference(vr)
            .ok_or_else(|| Failure::unknown_reference("Float64", vr))?
            .values();
    }
    if total != n_values {
        return Err(Failure::error(format!(
            "nValues = {n_values}, but the {} value references hold {total} values",
            vrs.len()
        )));
    }
    Ok(total)
}

/// nValues for types without arrays: one value per reference.
fn scalar_values(vrs: &[fmi3ValueReference], n_values: usize) -> FmiResult<()> {
    if vrs.len() != n_values {
        return Err(Failure::error(format!(
            "nValues = {n_values}, but the {} value references are scalars and hold {} values",
            vrs.len(),
            vrs.len()
        )));
    }
    Ok(())
}

/// Every reference one of an Int32 (`integer_variable`) or Boolean variable, named in
/// FMI 3.0's terms before the slave looks the values up.
fn known(
    type_name: &str,
    vrs: &[fmi3ValueReference],
    lookup: impl Fn(u32) -> bool,
) -> FmiResult<()> {
    match vrs.iter().find(|&&r| !lookup(r)) {
        Some(&r) => Err(Failure::unknown_reference(type_name, r)),
        None => Ok(()),
    }
}

fmi_export!(fmi3GetFloat64(vr: *const fmi3ValueReference, n_vr: usize, values: *mut fmi3Float64, n_values: usize) under FMI3_GET |slave| {
    let (vr, values) = (c_array!(vr, n_vr), c_array!(mut values, n_values));
    float64_values(vr, n_values)?;
    let mut rest = values;
    for &r in vr {
        let reference = float64_reference(r).ok_or_else(|| Failure::unknown_reference("Float64", r))?;
        let (head, tail) = rest.split_at_mut(reference.values());
        match reference {
            Float64Reference::Time => head[0] = slave.last_successful_time(),
            Float64Reference::Elements { first, .. } => {
                for (element, value) in (first..).zip(head.iter_mut()) {
                    slave.get_real(&[element], std::slice::from_mut(value))?;
                }
            }
        }
        rest = tail;
    }
    Ok(Status::Ok)
});

fmi_export!(fmi3SetFloat64(vr: *const fmi3ValueReference, n_vr: usize, values: *const fmi3Float64, n_values: usize) under FMI3_SET |slave| {
    let (vr, values) = (c_array!(vr, n_vr), c_array!(values, n_values));
    float64_values(vr, n_values)?;
    // The elements' references, so that the slave checks and commits all values at once.
    let mut elements = Vec::with_capacity(n_values);
    for &r in vr {
        match float64_reference(r).ok_or_else(|| Failure::unknown_reference("Float64", r))? {
            Float64Reference::Time => {
                return Err(Failure::error(format!(
                    "cannot set \"time\" ({r}): it is the independent variable"
                )))
            }
            Float64Reference::Elements { first, count } => {
                elements.extend((first..).take(count));
            }
        }
    }
    slave.set_real(&elements, values)
});

fmi_export!(fmi3GetInt32(vr: *const fmi3ValueReference, n_vr: usize, values: *mut fmi3Int32, n_values: usize) under FMI3_GET |slave| {
    let (vr, values) = (c_array!(vr, n_vr), c_array!(mut values, n_values));
    scalar_values(vr, n_values)?;
    known("Int32", vr, |r| integer_variable(r).is_some())?;
    slave.get_integer(vr, values)
});

fmi_export!(fmi3SetInt32(vr: *const fmi3ValueReference, n_vr: usize, values: *const fmi3Int32, n_values: usize) under FMI3_SET |slave| {
    let (vr, values) = (c_array!(vr, n_vr), c_array!(values, n_values));
    scalar_values(vr, n_values)?;
    known("Int32", vr, |r| integer_variable(r).is_some())?;
    slave.set_integer(vr, values)
});

fmi_export!(fmi3GetBoolean(vr: *const fmi3ValueReference, n_vr: usize, values: *mut fmi3Boolean, n_values: usize) under FMI3_GET |slave| {
    let (vr, values) = (c_array!(vr, n_vr), c_array!(mut values, n_values));
    scalar_values(vr, n_values)?;
    known("Boolean", vr, |r| boolean_variable(r).is_some())?;
    super::get_boolean(slave, vr, values, [FMI3_FALSE, FMI3_TRUE])
});

fmi_export!(fmi3SetBoolean(vr: *const fmi3ValueReference, n_vr: usize, values: *const fmi3Boolean, n_values: usize) under FMI3_SET |slave| {
    let (vr, values) = (c_array!(vr, n_vr), c_array!(values, n_values));
    scalar_values(vr, n_values)?;
    known("Boolean", vr, |r| boolean_variable(r).is_some())?;
    let values: Vec<bool> = values.iter().map(|&b| b != FMI3_FALSE).collect();
    slave.set_boolean(vr, &values)
});

/// Get and Set of a type the unit has no variable of: only the empty call succeeds.
fn none_of(type_name: &str, vrs: &[fmi3ValueReference], n_values: usize) -> FmiResult {
    match vrs.first() {
        None if n_values == 0 => Ok(Status::Ok),
        None => Err(Failure::error(format!(
            "nValues = {n_values}, but no value references were given"
        ))),
        Some(&r) => Err(Failure::no_variables_of(type_name, r)),
    }
}

/// fmi3Get{Type} and fmi3Set{Type} for the types the unit has no variables of.
macro_rules! no_variables {
    ($($get:ident, $set:ident: $ty:ty;)*) => {$(
        fmi_export!($get(vr: *const fmi3ValueReference, n_vr: usize, _values: *mut $ty, n_values: usize) under FMI3_GET |_slave| {
            none_of(&stringify!($ty)[4..], c_array!(vr, n_vr), n_values)
        });
        fmi_export!($set(vr: *const fmi3ValueReference, n_vr: usize, _values: *const $ty, n_values: usize) under FMI3_SET |_slave| {
            none_of(&stringify!($ty)[4..], c_array!(vr, n_vr), n_values)
        });
    )*};
}

no_variables! {
    fmi3GetFloat32, fmi3SetFloat32: fmi3Float32;
    fmi3GetInt8, fmi3SetInt8: fmi3Int8;
    fmi3GetUInt8, fmi3SetUInt8: fmi3UInt8;
    fmi3GetInt16, fmi3SetInt16: fmi3Int16;
    fmi3GetUInt16, fmi3SetUInt16: fmi3UInt16;
    fmi3GetUInt32, fmi3SetUInt32: fmi3UInt32;
    fmi3GetInt64, fmi3SetInt64: fmi3Int64;
    fmi3GetUInt64, fmi3SetUInt64: fmi3UInt64;
    fmi3GetString, fmi3SetString: fmi3String;
}

fmi_export!(fmi3GetBinary(vr: *const fmi3ValueReference, n_vr: usize, _value_sizes: *mut usize, _values: *mut fmi3Binary, n_values: usize) under FMI3_GET |_slave| {
    none_of("Binary", c_array!(vr, n_vr), n_values)
});

fmi_export!(fmi3SetBinary(vr: *const fmi3ValueReference, n_vr: usize, _value_sizes: *const usize, _values: *const fmi3Binary, n_values: usize) under FMI3_SET |_slave| {
    none_of("Binary", c_array!(vr, n_vr), n_values)
});

fmi_export!(fmi3GetFMUState(state: *mut fmi3FMUState) |slave| { super::get_state(slave, state) });
fmi_export!(fmi3SetFMUState(state: fmi3FMUState) |slave| { super::set_state(slave, state) });
fmi_export!(fmi3FreeFMUState(state: *mut fmi3FMUState) |_slave| { super::free_state(state) });

fmi_export!(fmi3SerializedFMUStateSize(state: fmi3FMUState, size: *mut usize) |_slave| {
    super::serialized_state_size(state, size)
});

fmi_export!(fmi3SerializeFMUState(state: fmi3FMUState, bytes: *mut fmi3Byte, size: usize) |_slave| {
    super::serialize_state(state, bytes, size)
});

fmi_export!(fmi3DeserializeFMUState(bytes: *const fmi3Byte, size: usize, state: *mut fmi3FMUState) |slave| {
    super::deserialize_state(slave, bytes, size, state)
});

fmi_export!(fmi3DoStep(current: fmi3Float64, h: fmi3Float64, _no_set_prior: fmi3Boolean, event_handling_needed: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean, early_return: *mut fmi3Boolean, last_successful_time: *mut fmi3Float64) |slave| {
    let event_handling_needed = c_array!(mut event_handling_needed, 1, "eventHandlingNeeded");
    let terminate_simulation = c_array!(mut terminate_simulation, 1, "terminateSimulation");
    let early_return = c_array!(mut early_return, 1, "earlyReturn");
    let last_successful_time = c_array!(mut last_successful_time, 1, "lastSuccessfulTime");
    let outcome = slave.do_step(current, h);
    // No events, no request to stop, no early return: the step is taken whole or, on
    // Discard, not at all, and the time says which.
    event_handling_needed[0] = FMI3_FALSE;
    terminate_simulation[0] = FMI3_FALSE;
    early_return[0] = FMI3_FALSE;
    last_successful_time[0] = slave.last_successful_time();
    outcome
});

/// Exports for capabilities the unit does not have: each logs why and returns fmi3Error.
macro_rules! unsupported {
    ($($name:ident($($arg:ident: $ty:ty),*) => $why:expr;)*) => {$(
        fmi_export!($name($($arg: $ty),*) under UNSUPPORTED |_slave| {
            Err(Failure::unsupported($why))
        });
    )*};
}

const NO_EVENTS: &str = "the unit has no events (hasEventMode is false)";
const NO_CLOCKS: &str = "the unit has no clocks";
const NO_MODEL_EXCHANGE: &str = "the unit has no Model Exchange interface";

unsupported! {
    fmi3EnterEventMode() => NO_EVENTS;
    fmi3EvaluateDiscreteStates() => NO_EVENTS;
    fmi3UpdateDiscreteStates(_discrete_states_need_update: *mut fmi3Boolean, _terminate_simulation: *mut fmi3Boolean, _nominals_changed: *mut fmi3Boolean, _values_changed: *mut fmi3Boolean, _next_event_time_defined: *mut fmi3Boolean, _next_event_time: *mut fmi3Float64) => NO_EVENTS;
    fmi3EnterStepMode() => "Step Mode follows fmi3ExitInitializationMode directly (eventModeUsed is false); fmi3EnterStepMode leaves Event Mode, which the unit has not";
    fmi3GetClock(_vr: *const fmi3ValueReference, _n_vr: usize, _values: *mut fmi3Clock) => NO_CLOCKS;
    fmi3SetClock(_vr: *const fmi3ValueReference, _n_vr: usize, _values: *const fmi3Clock) => NO_CLOCKS;
    fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference, _n_vr: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3EnumRaw) => NO_CLOCKS;
    fmi3GetIntervalFraction(_vr: *const fmi3ValueReference, _n_vr: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3EnumRaw) => NO_CLOCKS;
    fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _n_vr: usize, _shifts: *mut fmi3Float64) => NO_CLOCKS;
    fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _n_vr: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64) => NO_CLOCKS;
    fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _n_vr: usize, _intervals: *const fmi3Float64) => NO_CLOCKS;
    fmi3SetIntervalFraction(_vr: *const fmi3ValueReference, _n_vr: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) => NO_CLOCKS;
    fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _n_vr: usize, _shifts: *const fmi3Float64) => NO_CLOCKS;
    fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _n_vr: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) => NO_CLOCKS;
    fmi3ActivateModelPartition(_clock_reference: fmi3ValueReference, _activation_time: fmi3Float64) => "the unit has no Scheduled Execution interface";
    fmi3EnterConfigurationMode() => "the unit has no structural parameters";
    fmi3ExitConfigurationMode() => "the unit has no structural parameters";
    fmi3GetNumberOfVariableDependencies(_vr: fmi3ValueReference, _n_dependencies: *mut usize) => "the unit declares no dependencies (providesPerElementDependencies is false)";
    fmi3GetVariableDependencies(_dependent: fmi3ValueReference, _element_indices_of_dependent: *mut usize, _independents: *mut fmi3ValueReference, _element_indices_of_independents: *mut usize, _dependency_kinds: *mut fmi3EnumRaw, _n_dependencies: usize) => "the unit declares no dependencies (providesPerElementDependencies is false)";
    fmi3GetDirectionalDerivative(_unknowns: *const fmi3ValueReference, _n_unknowns: usize, _knowns: *const fmi3ValueReference, _n_knowns: usize, _seed: *const fmi3Float64, _n_seed: usize, _sensitivity: *mut fmi3Float64, _n_sensitivity: usize) => "providesDirectionalDerivatives is false";
    fmi3GetAdjointDerivative(_unknowns: *const fmi3ValueReference, _n_unknowns: usize, _knowns: *const fmi3ValueReference, _n_knowns: usize, _seed: *const fmi3Float64, _n_seed: usize, _sensitivity: *mut fmi3Float64, _n_sensitivity: usize) => "providesAdjointDerivatives is false";
    fmi3GetOutputDerivatives(_vr: *const fmi3ValueReference, _n_vr: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _n_values: usize) => "maxOutputDerivativeOrder is 0";
    fmi3EnterContinuousTimeMode() => NO_MODEL_EXCHANGE;
    fmi3CompletedIntegratorStep(_no_set_prior: fmi3Boolean, _enter_event_mode: *mut fmi3Boolean, _terminate_simulation: *mut fmi3Boolean) => NO_MODEL_EXCHANGE;
    fmi3SetTime(_time: fmi3Float64) => NO_MODEL_EXCHANGE;
    fmi3SetContinuousStates(_states: *const fmi3Float64, _n: usize) => NO_MODEL_EXCHANGE;
    fmi3GetContinuousStateDerivatives(_derivatives: *mut fmi3Float64, _n: usize) => NO_MODEL_EXCHANGE;
    fmi3GetEventIndicators(_indicators: *mut fmi3Float64, _n: usize) => NO_MODEL_EXCHANGE;
    fmi3GetContinuousStates(_states: *mut fmi3Float64, _n: usize) => NO_MODEL_EXCHANGE;
    fmi3GetNominalsOfContinuousStates(_nominals: *mut fmi3Float64, _n: usize) => NO_MODEL_EXCHANGE;
    fmi3GetNumberOfEventIndicators(_n: *mut usize) => NO_MODEL_EXCHANGE;
    fmi3GetNumberOfContinuousStates(_n: *mut usize) => NO_MODEL_EXCHANGE;
}
