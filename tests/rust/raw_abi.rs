//! PhantomPlant.so through its raw C ABI, for what an importer like the fmi
//! crate never sends: NULL and stale pointers, foreign FMU states, short
//! buffers, the unsupported optional functions, the resource-location forms of
//! NOTES section 2. Every call must return a status (no crash, no abort) and
//! log why.

use std::ffi::{CStr, CString, c_void};
use std::ptr;

use armc_tests::{description, import, log_capture, shared_library, vr};
use fmi::fmi2::binding as b;

const OK: b::fmi2Status = b::fmi2Status_fmi2OK;
const DISCARD: b::fmi2Status = b::fmi2Status_fmi2Discard;
const ERROR: b::fmi2Status = b::fmi2Status_fmi2Error;

struct Raw {
    lib: b::Fmi2Binding,
    guid: CString,
    callbacks: Box<b::fmi2CallbackFunctions>,
    _import: fmi::fmi2::import::Fmi2Import,
}

fn raw() -> Raw {
    log_capture::install();
    let import = import("PhantomPlant");
    let md = description(&import);
    // SAFETY: loading our own FMU's shared library.
    let lib =
        unsafe { b::Fmi2Binding::new(shared_library(&import)) }.expect("load PhantomPlant.so");
    let callbacks = Box::new(b::fmi2CallbackFunctions {
        // fmi-sys's C logger formats the variadic message and forwards it to `log`.
        logger: Some(b::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    });
    Raw {
        lib,
        guid: CString::new(md.guid).unwrap(),
        callbacks,
        _import: import,
    }
}

impl Raw {
    fn instantiate_with(
        &self,
        name: &str,
        kind: b::fmi2Type,
        guid: &CStr,
        resources: Option<&str>,
    ) -> b::fmi2Component {
        let name = CString::new(name).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        // SAFETY: valid C strings and callbacks that outlive the call.
        unsafe {
            self.lib.fmi2Instantiate(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &*self.callbacks,
                0,
                1,
            )
        }
    }

    fn instantiate(&self, name: &str) -> b::fmi2Component {
        let c = self.instantiate_with(
            name,
            b::fmi2Type_fmi2CoSimulation,
            &self.guid,
            Some("file:///tmp"),
        );
        assert!(!c.is_null(), "instantiate {name}");
        c
    }

    /// Instantiated, set up and initialised.
    fn running(&self, name: &str) -> b::fmi2Component {
        let c = self.instantiate(name);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(self.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(self.lib.fmi2EnterInitializationMode(c), OK);
            assert_eq!(self.lib.fmi2ExitInitializationMode(c), OK);
        }
        c
    }
}

#[test]
fn types_platform_and_version() {
    let r = raw();
    // SAFETY: static strings returned by the FMU.
    unsafe {
        assert_eq!(
            CStr::from_ptr(r.lib.fmi2GetTypesPlatform())
                .to_str()
                .unwrap(),
            "default"
        );
        assert_eq!(
            CStr::from_ptr(r.lib.fmi2GetVersion()).to_str().unwrap(),
            "2.0"
        );
    }
}

#[test]
fn instantiate_refuses_wrong_guid_type_name_and_callbacks() {
    let r = raw();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(
        r.instantiate_with("wrong-guid", b::fmi2Type_fmi2CoSimulation, &wrong, None)
            .is_null()
    );
    assert!(log_capture::logged(
        "wrong-guid",
        &["fmi2Instantiate", "does not match"]
    ));
    assert!(
        r.instantiate_with(
            "model-exchange",
            b::fmi2Type_fmi2ModelExchange,
            &r.guid,
            None
        )
        .is_null()
    );
    assert!(log_capture::logged(
        "model-exchange",
        &["fmi2ModelExchange", "only fmi2CoSimulation"]
    ));
    assert!(
        r.instantiate_with("", b::fmi2Type_fmi2CoSimulation, &r.guid, None)
            .is_null()
    );
    // SAFETY: NULL arguments are what is being tested.
    unsafe {
        let c = r.lib.fmi2Instantiate(
            ptr::null(),
            1,
            r.guid.as_ptr(),
            ptr::null(),
            &*r.callbacks,
            0,
            1,
        );
        assert!(c.is_null());
        let name = CString::new("no-callbacks").unwrap();
        let c = r.lib.fmi2Instantiate(
            name.as_ptr(),
            1,
            r.guid.as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            1,
        );
        assert!(c.is_null());
        let c = r.lib.fmi2Instantiate(
            name.as_ptr(),
            1,
            ptr::null(),
            ptr::null(),
            &*r.callbacks,
            0,
            1,
        );
        assert!(c.is_null());
    }
}

#[test]
fn resource_locations_of_every_file_uri_form_are_accepted() {
    let r = raw();
    for (i, uri) in [
        "file:///tmp/a%20b",
        "file:/tmp/x",
        "file://localhost/tmp/x",
        "http://example/x",
    ]
    .iter()
    .enumerate()
    {
        let name = format!("uri-{i}");
        let c = r.instantiate_with(&name, b::fmi2Type_fmi2CoSimulation, &r.guid, Some(uri));
        assert!(!c.is_null(), "{uri}");
        // SAFETY: a live instance.
        unsafe { r.lib.fmi2FreeInstance(c) };
    }
    assert!(!log_capture::logged("uri-0", &["not a local file"]));
    assert!(log_capture::logged(
        "uri-3",
        &["http://example/x", "not a local file: URI"]
    ));
}

#[test]
fn null_freed_and_foreign_component_pointers_get_an_error_not_a_crash() {
    let r = raw();
    let mut v = [0.0];
    let vr0 = [0u32];
    let c = r.instantiate("to-free");
    // SAFETY: NULL, freed and made-up pointers are what is being tested; the FMU
    // must check them against its registry before touching them.
    unsafe {
        assert_eq!(
            r.lib
                .fmi2GetReal(ptr::null_mut(), vr0.as_ptr(), 1, v.as_mut_ptr()),
            ERROR
        );
        r.lib.fmi2FreeInstance(c);
        assert_eq!(r.lib.fmi2DoStep(c, 0.0, 0.0005, 1), ERROR);
        r.lib.fmi2FreeInstance(c); // a second free is refused, not a double free
        let forged = 0x1000 as *mut c_void;
        assert_eq!(r.lib.fmi2EnterInitializationMode(forged), ERROR);
        r.lib.fmi2FreeInstance(ptr::null_mut()); // the standard allows it
    }
}

#[test]
fn null_arrays_and_short_buffers_are_refused() {
    let r = raw();
    let name = "null-args";
    let c = r.running(name);
    let mut v = [0.0; 2];
    let vr2 = [0u32, 1];
    // SAFETY: NULL arrays with non-zero lengths are what is being tested.
    unsafe {
        assert_eq!(r.lib.fmi2GetReal(c, ptr::null(), 2, v.as_mut_ptr()), ERROR);
        assert!(log_capture::logged(
            name,
            &["fmi2GetReal", "argument vr is NULL but its length is 2"]
        ));
        assert_eq!(
            r.lib.fmi2GetReal(c, vr2.as_ptr(), 2, ptr::null_mut()),
            ERROR
        );
        assert!(log_capture::logged(name, &["argument value is NULL"]));
        assert_eq!(r.lib.fmi2SetReal(c, vr2.as_ptr(), 2, ptr::null()), ERROR);
        assert_eq!(
            r.lib.fmi2GetReal(c, ptr::null(), 0, ptr::null_mut()),
            OK,
            "nvr = 0 needs no arrays"
        );
        assert_eq!(r.lib.fmi2SetDebugLogging(c, 1, 1, ptr::null()), ERROR);
        let mut s: b::fmi2FMUstate = ptr::null_mut();
        assert_eq!(r.lib.fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0usize;
        assert_eq!(r.lib.fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut buf = vec![0 as b::fmi2Byte; size];
        assert_eq!(
            r.lib
                .fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size - 1),
            ERROR
        );
        assert!(log_capture::logged(
            name,
            &["fmi2SerializeFMUstate", "smaller than"]
        ));
        assert_eq!(
            r.lib.fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size),
            OK
        );
        assert_eq!(
            r.lib.fmi2SerializedFMUstateSize(c, s, ptr::null_mut()),
            ERROR
        );
        assert_eq!(r.lib.fmi2GetFMUstate(c, ptr::null_mut()), ERROR);
        assert_eq!(r.lib.fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null(), "fmi2FreeFMUstate clears the pointer");
        r.lib.fmi2FreeInstance(c);
    }
}

#[test]
fn fmu_state_pointers_are_checked_against_their_instance() {
    let r = raw();
    let (a, bb) = (r.running("state-a"), r.running("state-b"));
    // SAFETY: stale and foreign FMU-state pointers are what is being tested.
    unsafe {
        let mut s: b::fmi2FMUstate = ptr::null_mut();
        assert_eq!(r.lib.fmi2GetFMUstate(a, &mut s), OK);
        assert_eq!(
            r.lib.fmi2SetFMUstate(bb, s),
            ERROR,
            "a state of another instance"
        );
        assert!(log_capture::logged(
            "state-b",
            &["fmi2SetFMUstate", "not created by this instance"]
        ));
        let stale = s;
        assert_eq!(r.lib.fmi2FreeFMUstate(a, &mut s), OK);
        assert_eq!(r.lib.fmi2SetFMUstate(a, stale), ERROR, "a freed state");
        let mut again = stale;
        assert_eq!(
            r.lib.fmi2FreeFMUstate(a, &mut again),
            ERROR,
            "a double free"
        );
        assert!(log_capture::logged(
            "state-a",
            &["fmi2FreeFMUstate", "already freed"]
        ));
        assert_eq!(r.lib.fmi2SetFMUstate(a, ptr::null_mut()), ERROR);
        r.lib.fmi2FreeInstance(a);
        r.lib.fmi2FreeInstance(bb);
    }
}

#[test]
fn status_queries_and_unsupported_functions() {
    let r = raw();
    let name = "status";
    let c = r.running(name);
    let md = description(&r._import);
    let p1 = [vr(&md, "position1")];
    // SAFETY: a live instance and valid out-pointers, except where NULL is tested.
    unsafe {
        assert_eq!(r.lib.fmi2DoStep(c, 0.0, 0.001, 1), OK);
        let mut t = 0.0;
        assert_eq!(
            r.lib
                .fmi2GetRealStatus(c, b::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t),
            OK
        );
        assert_eq!(t, 0.001);
        let mut terminated = 7;
        assert_eq!(
            r.lib
                .fmi2GetBooleanStatus(c, b::fmi2StatusKind_fmi2Terminated, &mut terminated),
            OK
        );
        assert_eq!(terminated, 0);
        let mut st = 0;
        assert_eq!(
            r.lib
                .fmi2GetStatus(c, b::fmi2StatusKind_fmi2DoStepStatus, &mut st),
            DISCARD
        );
        let mut i = 0;
        assert_eq!(
            r.lib
                .fmi2GetIntegerStatus(c, b::fmi2StatusKind_fmi2DoStepStatus, &mut i),
            DISCARD
        );
        let mut s: b::fmi2String = ptr::null();
        assert_eq!(
            r.lib
                .fmi2GetStringStatus(c, b::fmi2StatusKind_fmi2PendingStatus, &mut s),
            DISCARD
        );
        assert_eq!(
            r.lib
                .fmi2GetRealStatus(c, b::fmi2StatusKind_fmi2LastSuccessfulTime, ptr::null_mut()),
            ERROR
        );

        let (known, mut dv) = ([0u32], [0.0]);
        assert_eq!(
            r.lib.fmi2GetDirectionalDerivative(
                c,
                p1.as_ptr(),
                1,
                known.as_ptr(),
                1,
                [1.0].as_ptr(),
                dv.as_mut_ptr()
            ),
            ERROR
        );
        assert!(log_capture::logged(
            name,
            &[
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative"
            ]
        ));
        assert_eq!(
            r.lib
                .fmi2SetRealInputDerivatives(c, known.as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr()),
            ERROR
        );
        assert!(log_capture::logged(name, &["canInterpolateInputs"]));
        assert_eq!(
            r.lib
                .fmi2GetRealOutputDerivatives(c, p1.as_ptr(), 1, [1].as_ptr(), dv.as_mut_ptr()),
            ERROR
        );
        assert!(log_capture::logged(name, &["maxOutputDerivativeOrder"]));
        r.lib.fmi2FreeInstance(c);
    }
}

#[test]
#[cfg_attr(
    windows,
    ignore = "nm reads ELF; the DLLs' export tables are checked with MinGW's objdump by tests/python/test_win64.py"
)]
fn exactly_the_34_functions_are_exported() {
    // The list of FMI 2.0 Co-Simulation functions (NOTES section 2).
    const FUNCTIONS: [&str; 34] = [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    let import = import("PhantomPlant");
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(shared_library(&import))
        .output()
        .expect("nm (binutils) is installed");
    assert!(out.status.success());
    let mut exported: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_owned))
        .collect();
    exported.sort();
    let mut expected: Vec<String> = FUNCTIONS.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(exported, expected);
}
