//! The bodies of the 34 FMI 2.0 Co-Simulation functions, generic over the model.
//! [`export_fmu!`](crate::export_fmu) emits the `#[no_mangle]` symbols that call
//! them. Every body:
//! - catches panics, so none crosses the C boundary;
//! - checks the component pointer against the registry of live instances before
//!   touching it, so a NULL, freed or foreign pointer gets `fmi2Error`, not a crash;
//! - takes the instance (a busy flag), so two threads calling one instance get `fmi2Error`
//!   instead of a data race;
//! - checks every pointer and length before reading or writing through it.

use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

use crate::exclusive::{Exclusive, Take};
use crate::ffi::*;
use crate::instance::{CallError, CallResult, Instance};
use crate::logging::Logger;
use crate::model::Model;
use crate::registry::Registry;
use crate::state_machine::Function;

/// Addresses of the live instances of this shared library.
static LIVE: Registry = Registry::new();

/// What an `fmi2Component` points at.
struct Component<M: Model> {
    instance: Exclusive<Instance<M>>,
}

/// Runs `f`, turning a panic into `fallback`.
fn guard<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// A message for the only channel left when there is no instance to log through.
fn report_without_instance<M: Model>(function: &str, why: &str) {
    eprintln!("{}: {function}: {why}", M::description().model_identifier);
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_owned())
}

/// Runs `body` on the instance behind `c`, logging any failure through the
/// instance's logger, and returns the status for the importer.
///
/// # Safety
/// `c` is either a pointer returned by [`instantiate`] for model `M` and not yet
/// freed, or any other value (which is refused without being dereferenced).
unsafe fn with_instance<M: Model>(
    c: Fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Fmi2Status {
    guard(Status::Error.raw(), || {
        if c.is_null() {
            report_without_instance::<M>(f.name(), "the fmi2Component is NULL");
            return Status::Error.raw();
        }
        if !LIVE.contains(c as usize) {
            report_without_instance::<M>(
                f.name(),
                &format!(
                    "{c:p} is not a live instance of this FMU (never instantiated, or already freed)"
                ),
            );
            return Status::Error.raw();
        }
        // SAFETY: the registry holds exactly the addresses of live boxed components.
        let component = unsafe { &*(c as *const Component<M>) };
        let mut instance = match component.instance.take() {
            Some((g, Take::Clean)) => g,
            Some((mut g, Take::AfterPanic)) => {
                g.enter_error_state();
                g
            }
            None => {
                report_without_instance::<M>(
                    f.name(),
                    "the instance is busy in another call (concurrent or re-entrant use of one instance)",
                );
                return Status::Error.raw();
            }
        };
        match catch_unwind(AssertUnwindSafe(|| body(&mut instance))) {
            Ok(Ok(())) => Status::Ok.raw(),
            Ok(Err(e)) => {
                instance.log_error(f, &e);
                e.status.raw()
            }
            Err(payload) => {
                instance.enter_error_state();
                let e = CallError {
                    status: Status::Error,
                    message: format!(
                        "internal error: {}; the instance is now in the Error state (fmi2Reset or fmi2FreeInstance)",
                        panic_text(payload.as_ref())
                    ),
                };
                instance.log_error(f, &e);
                Status::Error.raw()
            }
        }
    })
}

fn null_error(what: &str) -> CallError {
    CallError {
        status: Status::Error,
        message: format!("argument {what} is NULL"),
    }
}

/// A slice of `n` elements at `p`; NULL is allowed only for `n == 0`.
///
/// # Safety
/// Where `p` is not NULL it points at `n` readable elements, as the standard requires.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(CallError {
            status: Status::Error,
            message: format!("argument {what} is NULL but its length is {n}"),
        });
    }
    if n > isize::MAX as usize / size_of::<T>().max(1) {
        return Err(CallError {
            status: Status::Error,
            message: format!("length {n} of {what} is impossibly large"),
        });
    }
    // SAFETY: non-null, length bounded, validity promised by the caller.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice of `n` elements at `p`.
///
/// # Safety
/// As [`slice`], writable.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    // SAFETY: the same checks as `slice`; the caller promises writability.
    unsafe { slice(p as *const T, n, what) }?;
    if n == 0 {
        return Ok(&mut []);
    }
    // SAFETY: checked above.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// An optional UTF-8 string argument.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn opt_str<'a>(p: *const c_char, what: &str) -> CallResult<Option<&'a str>> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: non-null and NUL-terminated by the standard's contract.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str().map(Some).map_err(|e| CallError {
        status: Status::Error,
        message: format!("argument {what} is not UTF-8 ({e})"),
    })
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    VERSION.as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Arguments as the standard defines them; NULL pointers are refused.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    guard(ptr::null_mut(), || {
        // SAFETY: NULL or a pointer to the importer's callback struct.
        let Some(functions) = (unsafe { functions.as_ref() }).copied() else {
            report_without_instance::<M>(
                "fmi2Instantiate",
                "the fmi2CallbackFunctions pointer is NULL",
            );
            return ptr::null_mut();
        };
        // SAFETY: NULL or NUL-terminated.
        let name = unsafe { opt_str(instance_name, "instanceName") }
            .ok()
            .flatten();
        let logger = Logger::new(
            functions.logger,
            functions.component_environment,
            name.unwrap_or("(unnamed)"),
            M::description().log_categories,
            logging_on != FMI2_FALSE,
        );
        let fail = |why: &str| {
            logger.log(Status::Error, &format!("fmi2Instantiate: {why}"));
            ptr::null_mut()
        };
        let Some(name) = name else {
            return fail("instanceName is NULL or not UTF-8");
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(&format!(
                "fmuType is {fmu_type} (fmi2ModelExchange is 0); this FMU implements only fmi2CoSimulation (1)"
            ));
        }
        // SAFETY: NULL or NUL-terminated.
        let guid = match unsafe { opt_str(guid, "fmuGUID") } {
            Ok(Some(g)) => g,
            Ok(None) => return fail("fmuGUID is NULL"),
            Err(e) => return fail(&e.message),
        };
        // SAFETY: NULL or NUL-terminated.
        let resources = match unsafe { opt_str(resource_location, "fmuResourceLocation") } {
            Ok(r) => r,
            Err(e) => return fail(&e.message),
        };
        match Instance::<M>::new(name, guid, resources, logger) {
            Ok(instance) => {
                let component = Box::new(Component {
                    instance: Exclusive::new(instance),
                });
                let p = Box::into_raw(component);
                LIVE.insert(p as usize);
                p.cast()
            }
            Err(_) => ptr::null_mut(),
        }
    })
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// As `with_instance`.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    guard((), || {
        if c.is_null() {
            // The standard allows freeing NULL as a no-op.
            return;
        }
        if !LIVE.contains(c as usize) {
            report_without_instance::<M>(
                "fmi2FreeInstance",
                &format!("{c:p} is not a live instance of this FMU (already freed?)"),
            );
            return;
        }
        // SAFETY: registered, hence a live boxed component.
        let component = unsafe { &*(c as *const Component<M>) };
        if component.instance.is_taken() {
            report_without_instance::<M>(
                "fmi2FreeInstance",
                "the instance is busy in another call and was not freed",
            );
            return;
        }
        if !LIVE.remove(c as usize) {
            // A concurrent fmi2FreeInstance of the same component won.
            report_without_instance::<M>(
                "fmi2FreeInstance",
                &format!("{c:p} is not a live instance of this FMU (already freed?)"),
            );
            return;
        }
        // SAFETY: removed from the registry (by this call alone), so no later
        // call can reach it.
        drop(unsafe { Box::from_raw(c as *mut Component<M>) });
    })
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// As `with_instance`; `categories` holds `n` strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::SetDebugLogging, |inst| {
            let ptrs = slice(categories, n, "categories")?;
            let mut names = Vec::with_capacity(n);
            for (i, p) in ptrs.iter().enumerate() {
                match opt_str(*p, "category")? {
                    Some(s) => names.push(s),
                    None => return Err(null_error(&format!("categories[{i}]"))),
                }
            }
            inst.set_debug_logging(logging_on != FMI2_FALSE, &names)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// As `with_instance`.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetupExperiment, |inst| {
            inst.setup_experiment(
                start_time,
                (stop_time_defined != FMI2_FALSE).then_some(stop_time),
            )
        })
    }
}

macro_rules! simple {
    ($(#[$doc:meta] $fn_name:ident => $function:ident, $method:ident;)*) => {$(
        #[$doc]
        ///
        /// # Safety
        /// As `with_instance`.
        pub unsafe fn $fn_name<M: Model>(c: Fmi2Component) -> Fmi2Status {
            // SAFETY: forwarded contract.
            unsafe { with_instance::<M>(c, Function::$function, |inst| inst.$method()) }
        }
    )*};
}

simple! {
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode => EnterInitializationMode, enter_initialization_mode;
    /// `fmi2ExitInitializationMode`.
    exit_initialization_mode => ExitInitializationMode, exit_initialization_mode;
    /// `fmi2Terminate`.
    terminate => Terminate, terminate;
    /// `fmi2Reset`.
    reset => Reset, reset;
}

macro_rules! get_set {
    ($($get:ident, $set:ident, $get_fn:ident, $set_fn:ident, $get_m:ident, $set_m:ident, $t:ty;)*) => {$(
        #[doc = concat!("`", stringify!($get_fn), "`.")]
        ///
        /// # Safety
        /// As `with_instance`; `vr` and `value` hold `nvr` elements.
        pub unsafe fn $get<M: Model>(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *mut $t) -> Fmi2Status {
            // SAFETY: forwarded contracts.
            unsafe {
                with_instance::<M>(c, Function::$get_fn, |inst| {
                    inst.require(Function::$get_fn)?;
                    let vrs = slice(vr, nvr, "vr")?;
                    let out = slice_mut(value, nvr, "value")?;
                    inst.$get_m(vrs, out)
                })
            }
        }

        #[doc = concat!("`", stringify!($set_fn), "`.")]
        ///
        /// # Safety
        /// As `with_instance`; `vr` and `value` hold `nvr` elements.
        pub unsafe fn $set<M: Model>(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *const $t) -> Fmi2Status {
            // SAFETY: forwarded contracts.
            unsafe {
                with_instance::<M>(c, Function::$set_fn, |inst| {
                    inst.require(Function::$set_fn)?;
                    let vrs = slice(vr, nvr, "vr")?;
                    let values = slice(value, nvr, "value")?;
                    inst.$set_m(vrs, values)
                })
            }
        }
    )*};
}

get_set! {
    get_real, set_real, GetReal, SetReal, get_real, set_real, f64;
    get_integer, set_integer, GetInteger, SetInteger, get_integer, set_integer, Fmi2Integer;
    get_boolean, set_boolean, GetBoolean, SetBoolean, get_boolean, set_boolean, Fmi2Boolean;
}

/// `fmi2GetString`.
///
/// # Safety
/// As `with_instance`; `vr` and `value` hold `nvr` elements.
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::GetString, |inst| {
            inst.require(Function::GetString)?;
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            inst.get_string(vrs, out)
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// As `with_instance`; `vr` and `value` hold `nvr` elements, each string NULL
/// or NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::SetString, |inst| {
            inst.require(Function::SetString)?;
            let vrs = slice(vr, nvr, "vr")?;
            let ptrs = slice(value, nvr, "value")?;
            let strings: Vec<Option<&CStr>> = ptrs
                .iter()
                .map(|p| (!p.is_null()).then(|| CStr::from_ptr(*p)))
                .collect();
            inst.set_string(vrs, &strings)
        })
    }
}

/// `fmi2GetFMUstate`.
///
/// # Safety
/// As `with_instance`; `state` points at a writable `fmi2FMUstate`.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::GetFmuState, |inst| {
            inst.require(Function::GetFmuState)?;
            if state.is_null() {
                return Err(null_error("FMUstate"));
            }
            let existing = (!(*state).is_null()).then(|| *state as usize);
            let handle = inst.get_fmu_state(existing)?;
            *state = handle as Fmi2FmuState;
            Ok(())
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// As `with_instance`.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract; the state pointer is only compared, never read.
    unsafe {
        with_instance::<M>(c, Function::SetFmuState, |inst| {
            inst.require(Function::SetFmuState)?;
            if state.is_null() {
                return Err(null_error("FMUstate"));
            }
            inst.set_fmu_state(state as usize)
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// As `with_instance`; `state` points at a writable `fmi2FMUstate`.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::FreeFmuState, |inst| {
            inst.require(Function::FreeFmuState)?;
            if state.is_null() {
                return Err(null_error("FMUstate"));
            }
            if (*state).is_null() {
                return Ok(());
            }
            inst.free_fmu_state(*state as usize)?;
            *state = ptr::null_mut();
            Ok(())
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// As `with_instance`; `size` is writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::SerializedFmuStateSize, |inst| {
            if size.is_null() {
                return Err(null_error("size"));
            }
            let bytes =
                inst.serialize_fmu_state(Function::SerializedFmuStateSize, state as usize)?;
            *size = bytes.len();
            Ok(())
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// As `with_instance`; `buffer` holds `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    buffer: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::SerializeFmuState, |inst| {
            let bytes = inst.serialize_fmu_state(Function::SerializeFmuState, state as usize)?;
            if size < bytes.len() {
                return Err(CallError {
                    status: Status::Error,
                    message: format!(
                        "buffer of {size} bytes is smaller than the {} bytes fmi2SerializedFMUstateSize reports",
                        bytes.len()
                    ),
                });
            }
            let out = slice_mut(buffer as *mut u8, bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(())
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// As `with_instance`; `buffer` holds `size` readable bytes; `state` is writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    buffer: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, Function::DeSerializeFmuState, |inst| {
            inst.require(Function::DeSerializeFmuState)?;
            if state.is_null() {
                return Err(null_error("FMUstate"));
            }
            let bytes = slice(buffer as *const u8, size, "serializedState")?;
            let existing = (!(*state).is_null()).then(|| *state as usize);
            let handle = inst.deserialize_fmu_state(bytes, existing)?;
            *state = handle as Fmi2FmuState;
            Ok(())
        })
    }
}

fn unsupported(inst: &Instance<impl Model>, f: Function, why: &str) -> CallResult {
    inst.require(f)?;
    Err(CallError {
        status: Status::Error,
        message: format!("not supported: {why}"),
    })
}

/// `fmi2GetDirectionalDerivative`: not provided.
///
/// # Safety
/// As `with_instance`; no other pointer is read.
pub unsafe fn get_directional_derivative<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetDirectionalDerivative, |inst| {
            unsupported(
                inst,
                Function::GetDirectionalDerivative,
                "this FMU declares providesDirectionalDerivative=\"false\"",
            )
        })
    }
}

/// `fmi2SetRealInputDerivatives`: inputs are held over a step, not interpolated.
///
/// # Safety
/// As `with_instance`; no other pointer is read.
pub unsafe fn set_real_input_derivatives<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetRealInputDerivatives, |inst| {
            unsupported(
                inst,
                Function::SetRealInputDerivatives,
                "this FMU declares canInterpolateInputs=\"false\"",
            )
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not provided.
///
/// # Safety
/// As `with_instance`; no other pointer is read.
pub unsafe fn get_real_output_derivatives<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetRealOutputDerivatives, |inst| {
            unsupported(
                inst,
                Function::GetRealOutputDerivatives,
                "this FMU declares maxOutputDerivativeOrder=\"0\"",
            )
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// As `with_instance`.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(c, Function::DoStep, |inst| inst.do_step(t, h)) }
}

/// `fmi2CancelStep`: never allowed, since no step is ever pending.
///
/// # Safety
/// As `with_instance`.
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::CancelStep, |inst| {
            inst.require(Function::CancelStep)
        })
    }
}

fn status_kind_name(kind: Fmi2StatusKind) -> String {
    match kind {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus".to_owned(),
        FMI2_PENDING_STATUS => "fmi2PendingStatus".to_owned(),
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime".to_owned(),
        FMI2_TERMINATED => "fmi2Terminated".to_owned(),
        other => format!("{other} (no such fmi2StatusKind)"),
    }
}

/// Shared body of the five `fmi2Get*Status` functions: `answer` gives the value
/// for the kinds this function serves, `None` for the others.
///
/// # Safety
/// As `with_instance`; `value` is writable.
unsafe fn status_query<M: Model, T>(
    c: Fmi2Component,
    f: Function,
    kind: Fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, Fmi2StatusKind) -> Option<CallResult<T>>,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        with_instance::<M>(c, f, |inst| {
            inst.require(f)?;
            if value.is_null() {
                return Err(null_error("value"));
            }
            match answer(inst, kind) {
                Some(v) => {
                    *value = v?;
                    Ok(())
                }
                None => inst.get_status(f, &status_kind_name(kind)),
            }
        })
    }
}

/// `fmi2GetStatus`.
///
/// # Safety
/// As `status_query`.
pub unsafe fn get_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe { status_query::<M, Fmi2Status>(c, Function::GetStatus, kind, value, |_, _| None) }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// As `status_query`.
pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        status_query::<M, f64>(c, Function::GetRealStatus, kind, value, |inst, k| {
            (k == FMI2_LAST_SUCCESSFUL_TIME).then(|| inst.last_successful_time())
        })
    }
}

/// `fmi2GetIntegerStatus`: no integer status kind exists in FMI 2.0.
///
/// # Safety
/// As `status_query`.
pub unsafe fn get_integer_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        status_query::<M, Fmi2Integer>(c, Function::GetIntegerStatus, kind, value, |_, _| None)
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
///
/// # Safety
/// As `status_query`.
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe {
        status_query::<M, Fmi2Boolean>(c, Function::GetBooleanStatus, kind, value, |inst, k| {
            (k == FMI2_TERMINATED).then(|| {
                inst.terminated_status()
                    .map(|t| if t { FMI2_TRUE } else { FMI2_FALSE })
            })
        })
    }
}

/// `fmi2GetStringStatus`: no step is ever pending, so no pending status exists.
///
/// # Safety
/// As `status_query`.
pub unsafe fn get_string_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contracts.
    unsafe { status_query::<M, Fmi2String>(c, Function::GetStringStatus, kind, value, |_, _| None) }
}

/// Emits the 34 FMI 2.0 Co-Simulation functions of model `$model` as unmangled
/// C symbols. Invoke once, in the FMU crate's root. The functions exist only
/// with the invoking crate's feature `fmi-exports` (on by default in every
/// FMU crate), so that another FMU crate can link this one's model as a
/// library (`default-features = false`) without two sets of FMI symbols.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[cfg(feature = "fmi-exports")]
        #[allow(missing_docs, non_snake_case, clippy::missing_safety_doc)]
        mod fmi2_exports {
            #[allow(unused_imports)]
            use super::*;
            use $crate::exports as x;
            use $crate::ffi::*;
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> Fmi2String {
                x::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> Fmi2String {
                x::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                on: Fmi2Boolean,
                n: usize,
                cats: *const Fmi2String,
            ) -> Fmi2Status {
                unsafe { x::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: Fmi2String,
                t: Fmi2Type,
                guid: Fmi2String,
                res: Fmi2String,
                f: *const Fmi2CallbackFunctions,
                visible: Fmi2Boolean,
                on: Fmi2Boolean,
            ) -> Fmi2Component {
                unsafe { x::instantiate::<M>(name, t, guid, res, f, visible, on) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                unsafe { x::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                tol_def: Fmi2Boolean,
                tol: f64,
                start: f64,
                stop_def: Fmi2Boolean,
                stop: f64,
            ) -> Fmi2Status {
                unsafe { x::setup_experiment::<M>(c, tol_def, tol, start, stop_def, stop) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { x::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { x::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                unsafe { x::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                unsafe { x::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut f64,
            ) -> Fmi2Status {
                unsafe { x::get_real::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { x::get_integer::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { x::get_boolean::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2String,
            ) -> Fmi2Status {
                unsafe { x::get_string::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const f64,
            ) -> Fmi2Status {
                unsafe { x::set_real::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { x::set_integer::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { x::set_boolean::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2String,
            ) -> Fmi2Status {
                unsafe { x::set_string::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { x::get_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { x::set_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { x::free_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                s: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                unsafe { x::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
                b: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                unsafe { x::serialize_fmu_state::<M>(c, s, b, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                b: *const Fmi2Byte,
                size: usize,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { x::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                _u: *const Fmi2ValueReference,
                _nu: usize,
                _k: *const Fmi2ValueReference,
                _nk: usize,
                _dk: *const f64,
                _du: *mut f64,
            ) -> Fmi2Status {
                unsafe { x::get_directional_derivative::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _n: usize,
                _order: *const Fmi2Integer,
                _v: *const f64,
            ) -> Fmi2Status {
                unsafe { x::set_real_input_derivatives::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _n: usize,
                _order: *const Fmi2Integer,
                _v: *mut f64,
            ) -> Fmi2Status {
                unsafe { x::get_real_output_derivatives::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                t: f64,
                h: f64,
                no_set_prior: Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { x::do_step::<M>(c, t, h, no_set_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                unsafe { x::cancel_step::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut Fmi2Status,
            ) -> Fmi2Status {
                unsafe { x::get_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut f64,
            ) -> Fmi2Status {
                unsafe { x::get_real_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { x::get_integer_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { x::get_boolean_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut Fmi2String,
            ) -> Fmi2Status {
                unsafe { x::get_string_status::<M>(c, k, v) }
            }
        }
    };
}
