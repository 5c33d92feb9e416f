//! What the fuzz targets share: a scratch file for the readers that take a
//! path, and the driver of an FMU's state decoder through the raw C ABI
//! (`fmi2DeSerializeFMUstate`, `fmi2SetFMUstate` and a following
//! `fmi2DoStep`). Built with coverage instrumentation by
//! `build-scripts/fuzz`; every target is a `fuzz_target!` in `fuzz_targets/`.

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::ptr;
use std::sync::OnceLock;

pub use armc_fmi2::ffi::*;
pub use libfuzzer_sys;

/// `fmi2OK` and `fmi2Warning` over the C boundary.
const FMI2_OK: Fmi2Status = Status::Ok as Fmi2Status;
const FMI2_WARNING: Fmi2Status = Status::Warning as Fmi2Status;

/// A directory of this process's scratch files, made once.
fn scratch() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        tempfile::Builder::new()
            .prefix("armc-fuzz-")
            .tempdir()
            .expect("a scratch directory")
    })
    .path()
}

/// The scratch file `name`, holding `data`, for a reader that takes a path.
pub fn file(name: &str, data: &[u8]) -> PathBuf {
    let path = scratch().join(name);
    std::fs::write(&path, data).expect("the scratch file is written");
    path
}

/// `body` with the FNV-1a 64 check sum a serialised state ends with, so that
/// the mutations reach the decoder rather than the check sum's test.
pub fn checksummed(body: &[u8]) -> Vec<u8> {
    let mut w = armc_fmi2::state_bytes::StateWriter::new();
    w.put_raw(body);
    w.finish_with_checksum()
}

/// The FMI 2.0 functions a state target calls, as its FMU crate exports them
/// (one FMU per target binary: [`fmi_api!`] binds them).
#[allow(missing_docs)]
pub struct Api {
    pub instantiate: unsafe extern "C" fn(
        Fmi2String,
        Fmi2Type,
        Fmi2String,
        Fmi2String,
        *const Fmi2CallbackFunctions,
        Fmi2Boolean,
        Fmi2Boolean,
    ) -> Fmi2Component,
    pub setup:
        unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status,
    pub enter_init: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub exit_init: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub do_step: unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status,
    pub get_state: unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status,
    pub set_state: unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2Status,
    pub free_state: unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status,
    pub serialized_size:
        unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2Status,
    pub serialize:
        unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, usize) -> Fmi2Status,
    pub deserialize: unsafe extern "C" fn(
        Fmi2Component,
        *const Fmi2Byte,
        usize,
        *mut Fmi2FmuState,
    ) -> Fmi2Status,
    pub real_status: unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut f64) -> Fmi2Status,
    pub free_instance: unsafe extern "C" fn(Fmi2Component),
}

/// Binds [`Api`] to the FMI 2.0 functions of the FMU crate `$krate`, linked
/// into this target.
#[macro_export]
macro_rules! fmi_api {
    ($krate:ident) => {{
        use $crate::*;
        use $krate as _;
        unsafe extern "C" {
            fn fmi2Instantiate(
                n: Fmi2String,
                t: Fmi2Type,
                g: Fmi2String,
                r: Fmi2String,
                f: *const Fmi2CallbackFunctions,
                v: Fmi2Boolean,
                l: Fmi2Boolean,
            ) -> Fmi2Component;
            fn fmi2SetupExperiment(
                c: Fmi2Component,
                a: Fmi2Boolean,
                b: f64,
                s: f64,
                d: Fmi2Boolean,
                e: f64,
            ) -> Fmi2Status;
            fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status;
            fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status;
            fn fmi2DoStep(c: Fmi2Component, t: f64, h: f64, p: Fmi2Boolean) -> Fmi2Status;
            fn fmi2GetFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status;
            fn fmi2SetFMUstate(c: Fmi2Component, s: Fmi2FmuState) -> Fmi2Status;
            fn fmi2FreeFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status;
            fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                s: Fmi2FmuState,
                n: *mut usize,
            ) -> Fmi2Status;
            fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
                b: *mut Fmi2Byte,
                n: usize,
            ) -> Fmi2Status;
            fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                b: *const Fmi2Byte,
                n: usize,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status;
            fn fmi2GetRealStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut f64) -> Fmi2Status;
            fn fmi2FreeInstance(c: Fmi2Component);
        }
        Api {
            instantiate: fmi2Instantiate,
            setup: fmi2SetupExperiment,
            enter_init: fmi2EnterInitializationMode,
            exit_init: fmi2ExitInitializationMode,
            do_step: fmi2DoStep,
            get_state: fmi2GetFMUstate,
            set_state: fmi2SetFMUstate,
            free_state: fmi2FreeFMUstate,
            serialized_size: fmi2SerializedFMUstateSize,
            serialize: fmi2SerializeFMUstate,
            deserialize: fmi2DeSerializeFMUstate,
            real_status: fmi2GetRealStatus,
            free_instance: fmi2FreeInstance,
        }
    }};
}

/// One FMU's state decoder under fuzzing: a live instance stepped a few
/// times, its state then (the baseline, restored after each input), and the
/// step the model takes by default.
pub struct StateFuzzer {
    api: Api,
    name: CString,
    guid: CString,
    callbacks: Box<Fmi2CallbackFunctions>,
    step: f64,
    c: Fmi2Component,
    baseline: Fmi2FmuState,
    /// The baseline serialised without its check sum: the seed of the corpus.
    pub baseline_body: Vec<u8>,
}

// SAFETY: the instance and its states are used by one thread at a time (the
// fuzz targets keep the fuzzer behind a mutex); the FMU allows any thread.
unsafe impl Send for StateFuzzer {}

/// Steps before the baseline state is taken.
const WARM_STEPS: usize = 10;

impl StateFuzzer {
    /// The FMU `model` (its model description in `modeldescriptions/`) through
    /// `api`, instantiated and stepped [`WARM_STEPS`] default steps.
    pub fn new(api: Api, model_description: &str) -> StateFuzzer {
        let md = armc_fmi2_xml::ModelDescription::parse(model_description)
            .expect("the model description parses");
        let step = md
            .default_experiment
            .as_ref()
            .and_then(|d| d.step_size)
            .unwrap_or(0.0005);
        let mut f = StateFuzzer {
            api,
            name: CString::new(format!("fuzz-{}", md.model_name)).expect("a C string"),
            guid: CString::new(md.guid.clone()).expect("a C string"),
            callbacks: Box::new(Fmi2CallbackFunctions {
                logger: None,
                allocate_memory: None,
                free_memory: None,
                step_finished: None,
                component_environment: ptr::null_mut(),
            }),
            step,
            c: ptr::null_mut(),
            baseline: ptr::null_mut(),
            baseline_body: Vec::new(),
        };
        f.fresh();
        // SAFETY: a live instance and state of this FMU; buffers of the sizes given.
        unsafe {
            let mut size = 0usize;
            assert_eq!((f.api.serialized_size)(f.c, f.baseline, &mut size), FMI2_OK);
            let mut bytes = vec![0u8; size];
            assert_eq!(
                (f.api.serialize)(f.c, f.baseline, bytes.as_mut_ptr().cast(), size),
                FMI2_OK
            );
            bytes.truncate(size.saturating_sub(8));
            f.baseline_body = bytes;
        }
        f
    }

    /// A new instance, initialised and stepped to the baseline, whose state
    /// is taken once.
    fn fresh(&mut self) {
        // SAFETY: C strings and callbacks that outlive the instance.
        unsafe {
            if !self.c.is_null() {
                (self.api.free_instance)(self.c);
            }
            self.c = (self.api.instantiate)(
                self.name.as_ptr(),
                FMI2_CO_SIMULATION,
                self.guid.as_ptr(),
                ptr::null(),
                &*self.callbacks,
                FMI2_FALSE,
                FMI2_FALSE,
            );
            assert!(!self.c.is_null(), "fmi2Instantiate");
            assert_eq!(
                (self.api.setup)(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                FMI2_OK
            );
            assert_eq!((self.api.enter_init)(self.c), FMI2_OK);
            assert_eq!((self.api.exit_init)(self.c), FMI2_OK);
            for k in 0..WARM_STEPS {
                let s = (self.api.do_step)(self.c, k as f64 * self.step, self.step, FMI2_TRUE);
                assert_eq!(s, FMI2_OK, "warm-up step {k}");
            }
            self.baseline = ptr::null_mut();
            assert_eq!((self.api.get_state)(self.c, &mut self.baseline), FMI2_OK);
        }
    }

    /// Restores the state `body` (check sum added) and, if it is accepted,
    /// takes one default step from its time; then back to the baseline (or
    /// a new instance, if the FMU left the instance in its Error state).
    pub fn run(&mut self, body: &[u8]) {
        let bytes = checksummed(body);
        // SAFETY: a live instance; `bytes` is as long as passed.
        unsafe {
            let mut s: Fmi2FmuState = ptr::null_mut();
            if (self.api.deserialize)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) != FMI2_OK
            {
                return;
            }
            let mut ok = (self.api.set_state)(self.c, s) == FMI2_OK;
            if ok {
                let mut t = 0.0;
                ok = (self.api.real_status)(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) == FMI2_OK
                    && (self.api.do_step)(self.c, t, self.step, FMI2_TRUE) <= FMI2_WARNING
                    && (self.api.set_state)(self.c, self.baseline) == FMI2_OK;
            }
            // Freed whatever happened: the layer lets an instance in its Error
            // state free its states.
            let _ = (self.api.free_state)(self.c, &mut s);
            if !ok {
                self.fresh();
            }
        }
    }
}

/// Writes the target's baseline state body to `$ARMC_FUZZ_SEED` and exits,
/// if that is set (how `build-scripts/fuzz` makes the state targets' seeds).
pub fn write_seed_if_asked(f: &StateFuzzer) {
    if let Some(path) = std::env::var_os("ARMC_FUZZ_SEED") {
        std::fs::write(&path, &f.baseline_body).expect("the seed is written");
        std::process::exit(0);
    }
}

/// The fuzz target of the state decoder of FMU crate `$krate`, whose model
/// description is `modeldescriptions/$model.xml`: a [`StateFuzzer`] made at
/// libFuzzer's initialisation (or, with `$ARMC_FUZZ_SEED`, its seed written)
/// runs each input.
#[macro_export]
macro_rules! state_fuzz_target {
    ($krate:ident, $model:literal) => {
        static FUZZER: std::sync::Mutex<Option<$crate::StateFuzzer>> = std::sync::Mutex::new(None);

        $crate::libfuzzer_sys::fuzz_target!(
            init: {
                let f = $crate::StateFuzzer::new(
                    $crate::fmi_api!($krate),
                    include_str!(concat!("../../modeldescriptions/", $model, ".xml")),
                );
                $crate::write_seed_if_asked(&f);
                *FUZZER.lock().unwrap() = Some(f);
            },
            |data: &[u8]| {
                if let Some(f) = FUZZER.lock().unwrap().as_mut() {
                    f.run(data);
                }
            }
        );
    };
}
