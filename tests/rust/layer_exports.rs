//! The FMI layer's exports with a small test model exported in this test
//! binary: the Integer, Boolean and String paths that PhantomPlant lacks,
//! tunable parameters, a panic inside a step, and, at compile time, every
//! export's signature against the FMI 2.0 headers (fmi-sys's bindgen types).
//!
//! The model integrates x[k+1] = x[k] + k·u·h exactly (values chosen as binary
//! fractions, so every expected number is exact).

use std::ffi::{CStr, CString, c_char};
use std::ptr;

use armc_fmi2::ffi::{Fmi2CallbackFunctions, Fmi2Component};
use armc_fmi2::{
    BooleanRef, Capabilities, Causality, Environment, Initial, IntegerRef, Model, ModelDescription,
    Phase, RealRef, StateError, StateReader, StateWriter, StepError, StringRef, Values,
    Variability, Variable,
};
use armc_tests::log_capture;
use fmi::fmi2::binding as b;

const fn var<T: Copy>(
    name: &'static str,
    vr: u32,
    c: Causality,
    v: Variability,
    i: Initial,
    start: Option<T>,
) -> Variable<T> {
    Variable {
        name,
        value_reference: vr,
        causality: c,
        variability: v,
        initial: i,
        start,
        min: None,
        max: None,
        unit: None,
    }
}

const fn ranged<T: Copy>(mut var: Variable<T>, min: T, max: T) -> Variable<T> {
    var.min = Some(min);
    var.max = Some(max);
    var
}

use Causality::*;
use Initial::*;
use Variability::*;

static REALS: [Variable<f64>; 3] = [
    var("x", 0, Output, Continuous, Calculated, None),
    var("u", 1, Input, Continuous, Exact, Some(0.0)),
    ranged(var("k", 2, Parameter, Tunable, Exact, Some(1.0)), 0.0, 10.0),
];
static INTEGERS: [Variable<i32>; 4] = [
    var("count", 0, Output, Discrete, Calculated, None),
    var("panicAt", 1, Parameter, Fixed, Exact, Some(-1)),
    ranged(
        var("limit", 2, Parameter, Tunable, Exact, Some(100)),
        0,
        100,
    ),
    var("discardAt", 3, Parameter, Fixed, Exact, Some(-1)),
];
static BOOLEANS: [Variable<bool>; 1] = [var("frozen", 0, Input, Discrete, Exact, Some(false))];
static STRINGS: [Variable<&'static str>; 2] = [
    var("label", 0, Parameter, Fixed, Exact, Some("none")),
    var("echo", 1, Output, Discrete, Calculated, None),
];

static DESCRIPTION: ModelDescription = ModelDescription {
    model_name: "Counter",
    model_identifier: "Counter",
    guid: "{counter-test}",
    log_categories: &armc_fmi2::logging::REQUIRED_CATEGORIES,
    capabilities: Capabilities {
        can_handle_variable_communication_step_size: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
    },
    reals: &REALS,
    integers: &INTEGERS,
    booleans: &BOOLEANS,
    strings: &STRINGS,
};

const X: RealRef = RealRef(0);
const U: RealRef = RealRef(1);
const K: RealRef = RealRef(2);
const COUNT: IntegerRef = IntegerRef(0);
const PANIC_AT: IntegerRef = IntegerRef(1);
const DISCARD_AT: IntegerRef = IntegerRef(3);
const FROZEN: BooleanRef = BooleanRef(0);
const LABEL: StringRef = StringRef(0);
const ECHO: StringRef = StringRef(1);

#[derive(Clone, Debug, Default)]
struct Counter {
    x: f64,
    count: i32,
    gain: f64,
}

impl Model for Counter {
    const STATE_VERSION: u32 = 1;
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(Counter::default())
    }
    fn configure(&mut self, v: &Values, phase: Phase, _time: f64) -> Result<(), String> {
        if phase == Phase::Initialization {
            self.x = 0.0;
            self.count = 0;
        }
        self.gain = v[K];
        Ok(())
    }
    fn calculate_values(&self, v: &mut Values) {
        v[X] = self.x;
        v[COUNT] = self.count;
        let label = v.string(LABEL).to_owned();
        v.set_string(ECHO, &label);
    }
    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), StepError> {
        self.count += 1;
        if self.count == v[PANIC_AT] {
            panic!("test panic at step {}", self.count);
        }
        if self.count == v[DISCARD_AT] {
            self.count -= 1;
            return Err(StepError::Discarded(format!(
                "step {} discarded",
                self.count + 1
            )));
        }
        if !v[FROZEN] {
            self.x += self.gain * v[U] * h;
        }
        self.calculate_values(v);
        Ok(())
    }
    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.x);
        w.put_i32(self.count);
        w.put_f64(self.gain);
    }
    fn load(&mut self, _v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.x = r.f64("x")?;
        self.count = r.i32("count")?;
        self.gain = r.f64("gain")?;
        Ok(())
    }
}

armc_fmi2::export_fmu!(Counter);

use fmi2_exports::*;

// Every export has exactly the signature of the FMI 2.0 headers. fmi2Instantiate
// takes our own (layout-identical, checked below) callback struct.
const _: () = {
    let _: b::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: b::fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: b::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: b::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: b::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: b::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: b::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: b::fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: b::fmi2ResetTYPE = Some(fmi2Reset);
    let _: b::fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: b::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: b::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: b::fmi2GetStringTYPE = Some(fmi2GetString);
    let _: b::fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: b::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: b::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: b::fmi2SetStringTYPE = Some(fmi2SetString);
    let _: b::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: b::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: b::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: b::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: b::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: b::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: b::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: b::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: b::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: b::fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: b::fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: b::fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: b::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: b::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: b::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: b::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    let _: b::fmi2CallbackLogger = None::<unsafe extern "C" fn(_, _, _, _, _, ...)>;
    assert!(size_of::<Fmi2CallbackFunctions>() == size_of::<b::fmi2CallbackFunctions>());
    assert!(align_of::<Fmi2CallbackFunctions>() == align_of::<b::fmi2CallbackFunctions>());
};

const OK: u32 = 0;
const ERROR: u32 = 3;

fn callbacks() -> Box<Fmi2CallbackFunctions> {
    log_capture::install();
    Box::new(Fmi2CallbackFunctions {
        logger: Some(b::logger::callback_logger_handler),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    })
}

fn instantiate(name: &str, cb: &Fmi2CallbackFunctions) -> Fmi2Component {
    let n = CString::new(name).unwrap();
    let g = CString::new(DESCRIPTION.guid).unwrap();
    // SAFETY: valid strings and callbacks.
    let c = unsafe { fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), ptr::null(), cb, 0, 1) };
    assert!(!c.is_null());
    c
}

fn get_real(c: Fmi2Component, vr: RealRef) -> f64 {
    let mut v = f64::NAN;
    // SAFETY: a live instance and a one-element array.
    assert_eq!(unsafe { fmi2GetReal(c, &vr.0, 1, &mut v) }, OK);
    v
}

fn set_real(c: Fmi2Component, vr: RealRef, v: f64) -> u32 {
    // SAFETY: a live instance and one-element arrays.
    unsafe { fmi2SetReal(c, &vr.0, 1, &v) }
}

fn get_integer(c: Fmi2Component, vr: IntegerRef) -> i32 {
    let mut v = -99;
    // SAFETY: as get_real.
    assert_eq!(unsafe { fmi2GetInteger(c, &vr.0, 1, &mut v) }, OK);
    v
}

fn get_string(c: Fmi2Component, vr: StringRef) -> String {
    let mut p: *const c_char = ptr::null();
    // SAFETY: as get_real; the returned string is valid until the next call.
    unsafe {
        assert_eq!(fmi2GetString(c, &vr.0, 1, &mut p), OK);
        CStr::from_ptr(p).to_str().unwrap().to_owned()
    }
}

fn initialise(c: Fmi2Component) {
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
}

#[test]
fn every_type_round_trips_and_tunable_parameters_act_between_steps() {
    let cb = callbacks();
    let c = instantiate("types", &cb);
    let label = CString::new("LAD point").unwrap();
    // SAFETY: a live instance and valid arrays throughout.
    unsafe {
        assert_eq!(fmi2SetString(c, &LABEL.0, 1, &label.as_ptr()), OK);
        initialise(c);
        assert_eq!(get_string(c, ECHO), "LAD point");
        assert_eq!(set_real(c, U, 2.0), OK);
        for k in 0..4 {
            assert_eq!(fmi2DoStep(c, k as f64 * 0.25, 0.25, 1), OK);
        }
        // x = Σ k·u·h = 4 · 1 · 2 · 0.25
        assert_eq!(get_real(c, X), 2.0);
        assert_eq!(get_integer(c, COUNT), 4);
        // k is tunable: it acts from the next step on, without resetting x.
        assert_eq!(set_real(c, K, 0.5), OK);
        let frozen = 1;
        assert_eq!(fmi2DoStep(c, 1.0, 0.25, 1), OK);
        assert_eq!(get_real(c, X), 2.25);
        assert_eq!(fmi2SetBoolean(c, &FROZEN.0, 1, &frozen), OK);
        assert_eq!(fmi2DoStep(c, 1.25, 0.25, 1), OK);
        assert_eq!(get_real(c, X), 2.25, "frozen");
        let mut fb = 0;
        assert_eq!(fmi2GetBoolean(c, &FROZEN.0, 1, &mut fb), OK);
        assert_eq!(fb, 1);
        fmi2FreeInstance(c);
    }
}

#[test]
fn integer_boolean_and_string_inputs_are_checked() {
    let cb = callbacks();
    let name = "checks";
    let c = instantiate(name, &cb);
    let bad_utf8 = [0xffu8 as c_char, 0xfe_u8 as c_char, 0];
    // SAFETY: a live instance; NULL and invalid bytes are what is being tested.
    unsafe {
        assert_eq!(fmi2SetString(c, &LABEL.0, 1, &ptr::null()), ERROR);
        assert!(log_capture::logged(name, &["'label'", "null pointer"]));
        assert_eq!(fmi2SetString(c, &LABEL.0, 1, &bad_utf8.as_ptr()), ERROR);
        assert!(log_capture::logged(name, &["'label'", "not UTF-8"]));
        let limit = IntegerRef(2);
        assert_eq!(fmi2SetInteger(c, &limit.0, 1, &101), ERROR);
        assert!(log_capture::logged(
            name,
            &["'limit'", "101 is above its maximum 100"]
        ));
        assert_eq!(fmi2SetBoolean(c, &FROZEN.0, 1, &7), ERROR);
        assert!(log_capture::logged(
            name,
            &["'frozen'", "neither fmi2True (1) nor fmi2False (0)"]
        ));
        assert_eq!(set_real(c, K, -1.0), ERROR);
        assert!(log_capture::logged(name, &["'k'", "below its minimum 0"]));
        initialise(c);
        let s = CString::new("late").unwrap();
        assert_eq!(
            fmi2SetString(c, &LABEL.0, 1, &s.as_ptr()),
            ERROR,
            "fixed after initialisation"
        );
        assert!(log_capture::logged(
            name,
            &["'label'", "cannot be set in state StepComplete"]
        ));
        assert_eq!(
            get_string(c, ECHO),
            "none",
            "the start value survives the refused calls"
        );
        fmi2FreeInstance(c);
    }
}

/// A step of 0.5 s from `t` returns `status` with `said` in its log line,
/// and a retry is refused as not allowed in `state`.
///
/// # Safety
/// `c` is a live instance of the Counter.
unsafe fn refused_step(
    c: Fmi2Component,
    name: &str,
    (t, status): (f64, u32),
    said: &[&str],
    state: &str,
) {
    // SAFETY: as the caller promises.
    unsafe {
        assert_eq!(fmi2DoStep(c, t, 0.5, 1), status);
        let mut lines = vec!["fmi2DoStep"];
        lines.extend_from_slice(said);
        assert!(log_capture::logged(name, &lines), "{said:?}");
        assert_eq!(fmi2DoStep(c, t, 0.5, 1), ERROR);
        let not_allowed = format!("not allowed in state {state}");
        assert!(log_capture::logged(name, &["fmi2DoStep", &not_allowed]));
    }
}

#[test]
fn a_panic_in_the_model_becomes_an_error_and_the_error_state() {
    let cb = callbacks();
    let name = "panics";
    let c = instantiate(name, &cb);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetInteger(c, &PANIC_AT.0, 1, &3), OK);
        initialise(c);
        assert_eq!(set_real(c, U, 1.0), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
        assert_eq!(fmi2DoStep(c, 0.5, 0.5, 1), OK);
        // The panic does not cross the C boundary.
        refused_step(
            c,
            name,
            (1.0, ERROR),
            &["internal error: test panic at step 3", "Error state"],
            "Error",
        );
        // Values stay readable for diagnosis; Reset recovers.
        assert_eq!(get_real(c, X), 1.0);
        assert_eq!(fmi2Reset(c), OK);
        initialise(c);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
        fmi2FreeInstance(c);
    }
}

/// A discarded step (FMI 2.0, 4.2.3): fmi2Discard with its log line, the
/// state StepFailed (no further fmi2DoStep; fmi2LastSuccessfulTime is the
/// step's start; fmi2Terminate and fmi2Reset are allowed).
#[test]
fn a_discarded_step_leaves_the_instance_in_step_failed() {
    const DISCARD: u32 = 2;
    let cb = callbacks();
    let name = "discards";
    let c = instantiate(name, &cb);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetInteger(c, &DISCARD_AT.0, 1, &2), OK);
        initialise(c);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
        refused_step(
            c,
            name,
            (0.5, DISCARD),
            &["step 2 discarded", "last successful time 0.5 s"],
            "StepFailed",
        );
        let mut last = f64::NAN;
        assert_eq!(
            fmi2GetRealStatus(c, b::fmi2StatusKind_fmi2LastSuccessfulTime, &mut last),
            OK
        );
        assert_eq!(last, 0.5);
        assert_eq!(get_integer(c, COUNT), 1);
        assert_eq!(fmi2Terminate(c), OK);
        assert_eq!(fmi2Reset(c), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn serialised_state_carries_every_type() {
    let cb = callbacks();
    let c = instantiate("serial", &cb);
    let label = CString::new("saved").unwrap();
    // SAFETY: a live instance and valid buffers.
    unsafe {
        assert_eq!(fmi2SetString(c, &LABEL.0, 1, &label.as_ptr()), OK);
        initialise(c);
        assert_eq!(set_real(c, U, 4.0), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.125, 1), OK);
        let mut s = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut buf = vec![0 as c_char; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), OK);
        assert_eq!(fmi2Reset(c), OK);
        let mut restored = ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut restored),
            OK
        );
        assert_eq!(fmi2SetFMUstate(c, restored), OK);
        assert_eq!(get_real(c, X), 0.5);
        assert_eq!(get_integer(c, COUNT), 1);
        assert_eq!(get_string(c, ECHO), "saved");
        assert_eq!(fmi2DoStep(c, 0.125, 0.125, 1), OK);
        assert_eq!(get_real(c, X), 1.0);
        // An updated-in-place state (non-NULL *FMUstate) keeps its pointer.
        let before = s;
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        assert_eq!(s, before);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut restored), OK);
        fmi2FreeInstance(c);
    }
}

/// The state-machine state of `c`, read from the log of a call that is
/// never allowed (`fmi2CancelStep` names the state it was refused in).
fn probe_state(c: Fmi2Component, name: &str) -> String {
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2CancelStep(c) }, ERROR);
    let lines = log_capture::lines_of(name);
    let line = lines
        .iter()
        .rev()
        .map(|l| l.message.clone())
        .find(|m| m.contains("fmi2CancelStep"))
        .expect("fmi2CancelStep logged why it was refused");
    let from = line.find("in state ").expect("the state is named") + "in state ".len();
    line[from..]
        .split(|ch: char| !ch.is_alphanumeric())
        .next()
        .unwrap()
        .to_owned()
}

/// A fresh instance named `name`, driven into the state-machine state `state`.
fn instance_in(state: &str, name: &str, cb: &Fmi2CallbackFunctions) -> Fmi2Component {
    let c = instantiate(name, cb);
    // SAFETY: a live instance.
    unsafe {
        match state {
            "Instantiated" => {}
            "InitializationMode" => {
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
            }
            "StepComplete" => initialise(c),
            "StepFailed" => {
                assert_eq!(fmi2SetInteger(c, &DISCARD_AT.0, 1, &1), OK);
                initialise(c);
                assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), 2, "fmi2Discard");
            }
            "Terminated" => {
                initialise(c);
                assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
                assert_eq!(fmi2Terminate(c), OK);
            }
            "Error" => {
                assert_eq!(fmi2SetInteger(c, &PANIC_AT.0, 1, &1), OK);
                initialise(c);
                assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), ERROR);
            }
            other => panic!("no such state {other}"),
        }
    }
    assert_eq!(probe_state(c, name), state);
    c
}

const EVERY_STATE: [&str; 6] = [
    "Instantiated",
    "InitializationMode",
    "StepComplete",
    "StepFailed",
    "Terminated",
    "Error",
];

/// FMI 2.0's state table (section 4.2.4) allows fmi2GetFMUstate,
/// fmi2SetFMUstate, fmi2FreeFMUstate, fmi2SerializedFMUstateSize,
/// fmi2SerializeFMUstate and fmi2DeSerializeFMUstate in every state an
/// instance can be in: each function is called in each state, and a state
/// saved in one comes back, values and state-machine state, in another.
#[test]
fn fmu_state_functions_work_in_every_state_fmi_2_allows() {
    let cb = callbacks();
    for state in EVERY_STATE {
        let name = format!("every-{state}");
        let c = instance_in(state, &name, &cb);
        // SAFETY: a live instance and valid buffers.
        unsafe {
            // fmi2GetFMUstate: a new state, then the same one updated.
            let mut s = ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s), OK, "{state}: get");
            let first = s;
            assert_eq!(fmi2GetFMUstate(c, &mut s), OK, "{state}: update");
            assert_eq!(s, first, "{state}: updated in place");
            // fmi2SerializedFMUstateSize, fmi2SerializeFMUstate.
            let mut size = 0;
            assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK, "{state}");
            let mut buf = vec![0 as c_char; size];
            assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), OK);
            // fmi2DeSerializeFMUstate, fmi2SetFMUstate: the state comes back.
            let mut restored = ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut restored),
                OK,
                "{state}: deserialize"
            );
            assert_eq!(fmi2SetFMUstate(c, restored), OK, "{state}: set");
            assert_eq!(probe_state(c, &name), state);
            assert_eq!(fmi2SetFMUstate(c, s), OK, "{state}: set the original");
            assert_eq!(probe_state(c, &name), state);
            // Each saved state also restores into an instance in every other
            // state, which then is in the saved one.
            for other in EVERY_STATE {
                let other_name = format!("every-{state}-into-{other}");
                let d = instance_in(other, &other_name, &cb);
                let mut into = ptr::null_mut();
                assert_eq!(
                    fmi2DeSerializeFMUstate(d, buf.as_ptr(), size, &mut into),
                    OK,
                    "{state} into {other}: deserialize"
                );
                assert_eq!(fmi2SetFMUstate(d, into), OK, "{state} into {other}");
                assert_eq!(probe_state(d, &other_name), state, "{state} into {other}");
                assert_eq!(fmi2FreeFMUstate(d, &mut into), OK);
                assert!(into.is_null());
                fmi2FreeInstance(d);
            }
            // fmi2FreeFMUstate.
            assert_eq!(fmi2FreeFMUstate(c, &mut s), OK, "{state}: free");
            assert_eq!(fmi2FreeFMUstate(c, &mut restored), OK, "{state}: free");
            assert!(s.is_null() && restored.is_null());
            let illegal = log_capture::lines_of(&name)
                .iter()
                .any(|l| l.message.contains("FMUstate") && l.message.contains("not allowed"));
            assert!(!illegal, "{state}: a state function was refused");
            fmi2FreeInstance(c);
        }
    }
}

/// A state saved in Initialization Mode keeps the values set there: with the
/// tunable k = 2 saved and k = 3 set after, restoring gives k = 2 back, the
/// instance still in Initialization Mode, and the run integrates with k = 2
/// (x = k·u·h = 2·1·0.5 = 1 after one step).
#[test]
fn a_state_saved_in_initialization_mode_restores_its_values_and_mode() {
    let cb = callbacks();
    let name = "init-state";
    let c = instance_in("InitializationMode", name, &cb);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(set_real(c, K, 2.0), OK);
        assert_eq!(set_real(c, U, 1.0), OK);
        let mut s = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        assert_eq!(set_real(c, K, 3.0), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
        assert_eq!(get_real(c, X), 1.5);
        assert_eq!(fmi2SetFMUstate(c, s), OK);
        assert_eq!(probe_state(c, name), "InitializationMode");
        assert_eq!(get_real(c, K), 2.0);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
        assert_eq!(get_real(c, X), 1.0);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        fmi2FreeInstance(c);
    }
}
