//! The C ABI, FMI 2.0 ([`fmi2`]) and FMI 3.0 ([`fmi3`]) side by side on one [`Slave`]: the
//! only unsafe code of the crate.
//!
//! Each instance export is a few lines made by `fmi_export!`, which turns the instance
//! pointer into a `&mut Slave` (NULL → error) and runs the body under `guarded`: the
//! state-machine check of the export's [`Rule`], `catch_unwind` (a panic becomes the fatal
//! status and a log line), the log line of a failure with the export's name in front, and the
//! state the outcome leads to ([`state::after`], the one status-to-state policy). C arrays
//! become slices through `c_array!` alone. Both versions share all of it: their status codes
//! have the same values and their instance and FMU-state handles are both `void*`.

// Every unsafe block says why it is sound.
#![deny(clippy::undocumented_unsafe_blocks)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::description::GUID;
use super::slave::Slave;
use super::snapshot::{self, Snapshot};
use super::state::{self, MachineState, Rule};
use super::status::{Category, Failure, FmiResult, Status};

/// A status as both C APIs return it: fmi2Status and fmi3Status have the same values.
pub type StatusRaw = c_int;

/// A Rust object the importer holds behind an opaque pointer (in the manner of rustls-ffi's
/// `Castable`): the only conversions between such a pointer and the object.
trait Handle: Sized {
    /// What the pointer is, for the log.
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
    const NAME: &'static str = "the instance";
}

impl Handle for Snapshot {
    const NAME: &'static str = "the FMU state";
}

/// `try_handle!(ptr => Type)`: the object behind an FMU state handle, or an error that names
/// the NULL (rustls-ffi's `try_ref_from_ptr!`).
macro_rules! try_handle {
    ($ptr:expr => $ty:ty) => {
        // SAFETY: the importer passes NULL or a handle this FMU made and has not freed (FMI
        // API contract), and uses it for nothing else during the call.
        unsafe { <$ty as $crate::fmi::ffi::Handle>::from_raw($ptr) }.ok_or_else(|| {
            $crate::fmi::status::Failure::error(format!(
                "{} is NULL",
                <$ty as $crate::fmi::ffi::Handle>::NAME
            ))
        })?
    };
}

/// `c_array!(ptr, n)`: the importer's C array as `&[T]`; `c_array!(mut ptr, n)` as
/// `&mut [T]`. (NULL, 0) is the empty slice; NULL with n > 0 fails the call with an error that
/// names the argument (`c_array!(mut ptr, n, "name")` names it as the C API does).
macro_rules! c_array {
    (mut $ptr:ident, $n:expr, $name:literal) => {
        // SAFETY: as below; `output` refuses NULL with n > 0.
        unsafe { $crate::fmi::ffi::output($ptr, $n, $name) }?
    };
    ($ptr:ident, $n:expr) => {
        // SAFETY: the contract of every export is the FMI C API's: an array argument is NULL
        // or points to as many valid elements as its length argument says, for the whole
        // call, and no other argument aliases a writable one; `input` refuses NULL with n > 0.
        unsafe { $crate::fmi::ffi::input($ptr, $n, stringify!($ptr)) }?
    };
    (mut $ptr:ident, $n:expr) => {
        // SAFETY: as above; `output` refuses NULL with n > 0.
        unsafe { $crate::fmi::ffi::output($ptr, $n, stringify!($ptr)) }?
    };
}

/// A log line with the export's name in front, and its category, as C strings (a NUL in
/// the message becomes a space).
fn log_line(function: &str, category: Category, message: &str) -> (CString, CString) {
    let line = format!("{function}: {message}").replace('\0', " ");
    (
        CString::new(line).unwrap_or_default(),
        CString::new(category.name()).unwrap_or_default(),
    )
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The body of every instance export: see the module documentation. A NULL instance has no
/// logger to tell, so it only returns the error status.
///
/// # Safety
/// `instance` is NULL or a pointer returned by an Instantiate export and not yet freed.
unsafe fn guarded(
    instance: *mut c_void,
    function: &'static str,
    rule: &Rule,
    body: impl FnOnce(&mut Slave) -> FmiResult,
) -> StatusRaw {
    // SAFETY: by the contract above; the importer makes no other call on it meanwhile.
    let Some(slave) = (unsafe { Slave::from_raw_mut(instance) }) else {
        return Status::Error as StatusRaw;
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        slave.begin_call(function);
        let before = slave.state();
        if !before.allows(rule.allowed) {
            // Refused before the function runs: nothing changes, the state included.
            let failure = before.illegal_call();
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
    status as StatusRaw
}

/// A slice from a C array; (NULL, 0) is the empty slice and NULL with n > 0 an error.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid elements for the duration of the call.
unsafe fn input<'a, T>(ptr: *const T, n: usize, what: &str) -> FmiResult<&'a [T]> {
    match (ptr.is_null(), n) {
        (_, 0) => Ok(&[]),
        (true, _) => Err(null_array(what, n)),
        // SAFETY: non-NULL with n elements, by the caller's contract.
        (false, _) => Ok(unsafe { std::slice::from_raw_parts(ptr, n) }),
    }
}

/// # Safety
/// As [`input`], and the elements are writable and not aliased during the call.
unsafe fn output<'a, T>(ptr: *mut T, n: usize, what: &str) -> FmiResult<&'a mut [T]> {
    match (ptr.is_null(), n) {
        (_, 0) => Ok(&mut []),
        (true, _) => Err(null_array(what, n)),
        // SAFETY: non-NULL with n writable elements, by the caller's contract.
        (false, _) => Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) }),
    }
}

fn null_array(what: &str, n: usize) -> Failure {
    Failure::error(format!("{what} is NULL but {n} elements were announced"))
}

/// # Safety
/// A non-NULL `ptr` is a NUL-terminated string valid during the call.
unsafe fn text(ptr: *const c_char) -> Option<String> {
    (!ptr.is_null()).then(|| {
        // SAFETY: non-NULL here, and NUL-terminated by the caller's contract.
        unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned()
    })
}

/// Every string of a C array of strings, each copied; a NULL string is an error.
///
/// # Safety
/// Each string is NULL or NUL-terminated and valid during the call.
unsafe fn texts(strings: &[*const c_char]) -> FmiResult<Vec<String>> {
    strings
        .iter()
        // SAFETY: by the caller's contract.
        .map(|&p| unsafe { text(p) }.ok_or_else(|| Failure::error("a category is NULL")))
        .collect()
}

/// Defines `#[no_mangle] extern "C" fn $name(instance, args…) -> status` whose body runs
/// with `$slave: &mut Slave` under `guarded` and `rules::$name`.
///
/// `fmi_export!($name(args…) under RULE |slave| { … })` takes `rules::RULE` instead, for the
/// exports that share one.
macro_rules! fmi_export {
    ($name:ident($($arg:ident: $ty:ty),* $(,)?) |$slave:ident| $body:block) => {
        fmi_export!($name($($arg: $ty),*) under $name |$slave| $body);
    };
    ($name:ident($($arg:ident: $ty:ty),* $(,)?) under $rule:ident |$slave:ident| $body:block) => {
        /// FMI export; see the standard for the contract on its arguments.
        ///
        /// # Safety
        /// The arguments obey the FMI C API of the function's version.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: *mut std::ffi::c_void,
            $($arg: $ty),*
        ) -> $crate::fmi::ffi::StatusRaw {
            let body = |$slave: &mut $crate::fmi::slave::Slave| -> $crate::fmi::status::FmiResult { $body };
            // SAFETY: `instance` is what the Instantiate export returned, by the API contract.
            unsafe {
                $crate::fmi::ffi::guarded(instance, stringify!($name), &$crate::fmi::state::rules::$rule, body)
            }
        }
    };
}

/// The importer's FMU-state variable, for the functions that fill or free it.
///
/// # Safety
/// NULL or a pointer to the importer's variable, writable during the call.
unsafe fn state_slot<'a>(slot: *mut *mut c_void) -> FmiResult<&'a mut *mut c_void> {
    // SAFETY: by the caller's contract; a one-element array.
    Ok(&mut unsafe { output(slot, 1, "the FMU-state pointer")? }[0])
}

/// Why Instantiate (either standard) refuses its instanceName or its GUID
/// (instantiationToken in FMI 3.0), if it does: FMI 3.0 asks for a name with a
/// non-whitespace character, which FMI 2.0's "non-empty" is taken to mean too.
fn refuse_identity(name: Option<&str>, token: Option<&str>, token_name: &str) -> Option<String> {
    match name {
        None => return Some("instanceName is NULL".into()),
        Some(n) if n.trim().is_empty() => {
            return Some(format!("instanceName {n:?} is empty or only whitespace"))
        }
        Some(_) => {}
    }
    (token != Some(GUID))
        .then(|| format!("{token_name} {token:?} does not match this binary's {GUID}"))
}

/// SetDebugLogging of both standards (each converts its loggingOn).
fn set_debug_logging(
    slave: &mut Slave,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> FmiResult {
    let categories = c_array!(categories, n);
    // SAFETY: the importer's strings are NULL or NUL-terminated and valid during the call.
    let names = unsafe { texts(categories)? };
    slave.set_debug_logging(logging_on, &names)
}

/// GetBoolean of both standards: `[false, true]` in the standard's C type.
fn get_boolean<T: Copy>(
    slave: &mut Slave,
    vrs: &[u32],
    values: &mut [T],
    [no, yes]: [T; 2],
) -> FmiResult {
    for (r, v) in vrs.iter().zip(values.iter_mut()) {
        let mut b = [false];
        slave.get_boolean(std::slice::from_ref(r), &mut b)?;
        *v = if b[0] { yes } else { no };
    }
    Ok(Status::Ok)
}

// The FMU-state functions, the same in both versions but for their names.

fn get_state(slave: &mut Slave, state: *mut *mut c_void) -> FmiResult {
    // SAFETY: the importer's FMU-state variable (FMI API).
    let slot = unsafe { state_slot(state)? };
    // GetFMUState may be given a previous state to retake (the standard's reuse).
    // SAFETY: for GetFMUState the variable holds NULL or a state this FMU made and has not
    // freed (API contract); the importer uses it for nothing else meanwhile.
    match unsafe { Snapshot::from_raw_mut(*slot) } {
        Some(existing) => slave.snapshot_into(existing),
        None => *slot = slave.snapshot().into_raw(),
    }
    Ok(Status::Ok)
}

fn set_state(slave: &mut Slave, state: *mut c_void) -> FmiResult {
    let snapshot = try_handle!(state => Snapshot);
    slave.check_restorable(snapshot)?;
    slave.restore(snapshot)
}

fn free_state(state: *mut *mut c_void) -> FmiResult {
    // A NULL pointer, or one to NULL, frees nothing.
    if !state.is_null() {
        // SAFETY: the importer's FMU-state variable, holding NULL or a state of ours (FMI API).
        let slot = unsafe { state_slot(state)? };
        // SAFETY: NULL or a state this FMU made and has not freed; the variable is cleared.
        unsafe { Snapshot::free(std::mem::replace(slot, std::ptr::null_mut())) };
    }
    Ok(Status::Ok)
}

fn serialized_state_size(state: *mut c_void, size: *mut usize) -> FmiResult {
    let bytes = snapshot::serialize(try_handle!(state => Snapshot));
    c_array!(mut size, 1)[0] = bytes.len();
    Ok(Status::Ok)
}

fn serialize_state(state: *mut c_void, bytes: *mut u8, size: usize) -> FmiResult {
    let serialized = snapshot::serialize(try_handle!(state => Snapshot));
    if size < serialized.len() {
        return Err(Failure::error(format!(
            "buffer of {size} bytes, the state needs {}",
            serialized.len()
        )));
    }
    c_array!(mut bytes, serialized.len()).copy_from_slice(&serialized);
    Ok(Status::Ok)
}

/// Always a new state: the standard offers reuse for GetFMUState only, so the importer's
/// variable is written, never read (it may be uninitialised; a state it held stays the
/// importer's to free).
fn deserialize_state(
    slave: &Slave,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> FmiResult {
    // SAFETY: the importer's FMU-state variable, writable during the call (FMI API).
    let slot = unsafe { state_slot(state)? };
    let snapshot = snapshot::deserialize(c_array!(bytes, size))
        .map_err(|why| Failure::error(format!("rejected: {why}")))?;
    slave.check_restorable(&snapshot)?;
    *slot = snapshot.into_raw();
    Ok(Status::Ok)
}

pub mod fmi2;
pub mod fmi3;

pub use fmi2::*;
pub use fmi3::*;
