//! What the `fmi` crate adds per FMI call (issue 18, item 4): one TestGain
//! instance stepped 1,000,000 times (set u, doStep, get y: the master's three
//! calls per component step), once through the crate's `InstanceCS` and once
//! through the FMU's function pointers called directly (resolved once from
//! the same crate's binding). The two alternate five times; the fastest of
//! each counts. Run with `build-scripts/bench` (needs dist/test-fmus).

use std::ffi::CString;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use fmi::fmi2::binding;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

const STEPS: usize = 1_000_000;
const H: f64 = 0.0005;

fn import() -> fmi::fmi2::import::Fmi2Import {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist/test-fmus/TestGain.fmu");
    fmi::import::from_path(p).unwrap()
}

fn through_the_crate() -> Duration {
    let imp = import();
    let mut i = imp.instantiate_cs("crate", false, false).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    Common::exit_initialization_mode(&mut i).unwrap();
    let start = Instant::now();
    let mut y = [0.0];
    for n in 0..STEPS {
        i.set_real(&[0], &[n as f64 * 1e-6]).unwrap();
        i.do_step(n as f64 * H, H, true).unwrap();
        i.get_real(&[1], &mut y).unwrap();
    }
    std::hint::black_box(y);
    start.elapsed()
}

fn direct() -> Duration {
    let imp = import();
    let b = imp.binding("TestGain").unwrap();
    let guid = CString::new(imp.model_description().guid.clone()).unwrap();
    let resources = CString::new(imp.canonical_resource_path_string()).unwrap();
    let name = CString::new("direct").unwrap();
    let callbacks = fmi::fmi2::CallbackFunctions::default();
    let (set, step, get) = (
        *b.fmi2SetReal.as_ref().unwrap(),
        *b.fmi2DoStep.as_ref().unwrap(),
        *b.fmi2GetReal.as_ref().unwrap(),
    );
    // SAFETY: the FMI 2.0 calling sequence on one instance of a loaded FMU;
    // every pointer outlives the calls that take it.
    unsafe {
        let c = b.fmi2Instantiate(
            name.as_ptr(),
            binding::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            resources.as_ptr(),
            &callbacks as *const fmi::fmi2::CallbackFunctions
                as *const binding::fmi2CallbackFunctions,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(b.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(b.fmi2EnterInitializationMode(c), 0);
        assert_eq!(b.fmi2ExitInitializationMode(c), 0);
        let start = Instant::now();
        let mut y = [0.0];
        for n in 0..STEPS {
            let u = [n as f64 * 1e-6];
            assert_eq!(set(c, [0u32].as_ptr(), 1, u.as_ptr()), 0);
            assert_eq!(step(c, n as f64 * H, H, 1), 0);
            assert_eq!(get(c, [1u32].as_ptr(), 1, y.as_mut_ptr()), 0);
        }
        let t = start.elapsed();
        std::hint::black_box(y);
        b.fmi2FreeInstance(c);
        t
    }
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    // --test, criterion's flag: one round, to check that the bench runs.
    let test = std::env::args().any(|a| a == "--test");
    let per = |d: Duration| d.as_nanos() as f64 / (3 * STEPS) as f64;
    // Alternated, best of five each: the order does not favour either.
    let (mut d, mut c) = (Duration::MAX, Duration::MAX);
    for _ in 0..if test { 1 } else { 5 } {
        d = d.min(direct());
        c = c.min(through_the_crate());
    }
    println!("fmi call path: TestGain, {STEPS} x (fmi2SetReal, fmi2DoStep, fmi2GetReal)");
    println!("direct function pointers: {:6.1} ns per call", per(d));
    println!(
        "through the fmi crate:    {:6.1} ns per call, ratio {:.3} ({:+.1} ns per call)",
        per(c),
        per(c) / per(d),
        per(c) - per(d)
    );
}
