//! PhantomPlant.fmu through the `fmi` crate: the normal sequence, illegal
//! sequences, bad inputs, FMU state save/restore/serialise (also across
//! processes), Reset, two instances, two threads.
//!
//! Expected numbers come from the transfer function B.1-B.3 (Bebek 2008,
//! Appendix B) by the final-value theorem, from physics (rest is an equilibrium),
//! or from another run of the same FMU where the claim is "bitwise the same".

use std::process::Command;

use armc_fmi2_xml::ModelDescription;
use armc_tests::phantom_run::{self, Bits, H, pattern};
use armc_tests::{description, import, log_capture, vr, vrs};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;

fn instance(import: &Fmi2Import, name: &str) -> InstanceCS {
    log_capture::install();
    import
        .instantiate_cs(name, false, true)
        .expect("instantiate")
}

fn initialise(inst: &mut InstanceCS, md: &ModelDescription, y0: [f64; 3]) {
    phantom_run::initialise(inst, md, y0).unwrap();
}

fn advance(
    inst: &mut InstanceCS,
    md: &ModelDescription,
    k0: usize,
    n: usize,
    torque: &impl Fn(usize) -> [f64; 3],
) -> Vec<Bits> {
    phantom_run::advance(inst, md, k0, n, torque).unwrap()
}

/// A whole run of a fresh instance: initial positions, `n` steps of `torque`.
fn solo_run(import: &Fmi2Import, name: &str, y0: [f64; 3], seed: f64, n: usize) -> Vec<Bits> {
    let md = description(import);
    let mut inst = instance(import, name);
    initialise(&mut inst, &md, y0);
    advance(&mut inst, &md, 0, n, &pattern(seed))
}

/// Taylor coefficients h0, h1, h2 of N(s)/D4(s) at s = 0, where
/// G(s) = N(s) / (s² D4(s)): a unit torque step gives, once the structural modes
/// have decayed, y(t) = h0 t²/2 + h1 t + h2 (the triple pole of G(s)/s at 0).
fn rigid_body_terms(num: [f64; 3], d4: [f64; 3]) -> [f64; 3] {
    let h0 = num[0] / d4[0];
    let h1 = (num[1] - d4[1] * h0) / d4[0];
    let h2 = (num[2] - d4[1] * h1 - d4[2] * h0) / d4[0];
    [h0, h1, h2]
}

#[test]
fn normal_sequence_follows_the_transfer_function() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let name = "normal";
    let mut inst = instance(&imp, name);
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    inst.set_real(
        &vrs(&md, &["initialPosition1", "initialPosition2"]),
        &[3.0, -1.0],
    )
    .unwrap();
    let mut y = [0.0; 2];
    inst.get_real(&vrs(&md, &["position1", "position2"]), &mut y)
        .unwrap();
    assert_eq!(
        y,
        [3.0, -1.0],
        "initial positions are visible in Initialization mode"
    );
    Common::exit_initialization_mode(&mut inst).unwrap();
    assert!(log_capture::logged(
        name,
        &["fmi2ExitInitializationMode", "initialised at t = 0"]
    ));

    // A unit torque on axis 1 for 4 s. B.1: N(s) = … + 1.154e8 s² + 1.502e9 s +
    // 2.402e12, D4(s) = s^4 + 214 s³ + 3.544e5 s² + 1.036e7 s + 9.179e9. The
    // slowest mode (time constant 0.138 s) has decayed by e^-29 at 4 s.
    inst.set_real(&[vr(&md, "torque1")], &[1.0]).unwrap();
    let n = 8000;
    for k in 0..n {
        inst.do_step(k as f64 * H, H, true).unwrap();
    }
    let t = n as f64 * H;
    let [h0, h1, h2] = rigid_body_terms([2.402e12, 1.502e9, 1.154e8], [9.179e9, 1.036e7, 3.544e5]);
    let expected = 3.0 + h0 * t * t / 2.0 + h1 * t + h2;
    let mut out = [0.0; 4];
    inst.get_real(
        &vrs(&md, &["position1", "velocity1", "position2", "velocity2"]),
        &mut out,
    )
    .unwrap();
    assert!(
        (out[0] / expected - 1.0).abs() < 1e-9,
        "position1 {} vs {expected}",
        out[0]
    );
    assert!(
        (out[1] / (h0 * t + h1) - 1.0).abs() < 1e-9,
        "velocity1 {}",
        out[1]
    );
    // Axis 2 had no torque: it rests where it started (an equilibrium).
    assert!(
        (out[2] + 1.0).abs() < 1e-12 && out[3].abs() < 1e-9,
        "axis 2 moved: {out:?}"
    );
    assert_eq!(inst.last_successful_time().unwrap(), t);
    assert!(!inst.terminated().unwrap());
    Common::terminate(&mut inst).unwrap();
    let mut after = [0.0];
    inst.get_real(&[vr(&md, "position1")], &mut after).unwrap();
    assert_eq!(after[0], out[0], "values stay readable after fmi2Terminate");
}

#[test]
fn illegal_call_sequences_are_refused_and_logged() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let name = "illegal";
    let mut inst = instance(&imp, name);
    assert!(inst.do_step(0.0, H, true).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2DoStep", "illegal call sequence", "state Instantiated"]
    ));
    let mut y = [0.0];
    assert!(inst.get_real(&[vr(&md, "position1")], &mut y).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2GetReal", "not allowed in state Instantiated"]
    ));
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2ExitInitializationMode", "illegal call sequence"]
    ));
    assert!(inst.cancel_step().is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2CancelStep", "never returns fmi2Pending"]
    ));
    assert!(Common::terminate(&mut inst).is_err());

    initialise(&mut inst, &md, [0.0; 3]);
    assert!(inst.setup_experiment(None, 1.0, None).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2SetupExperiment", "StepComplete"]
    ));
    // A fixed parameter cannot change once initialised; an output never can.
    assert!(inst.set_real(&[vr(&md, "internalStep")], &[0.001]).is_err());
    assert!(log_capture::logged(
        name,
        &["'internalStep'", "cannot be set in state StepComplete"]
    ));
    assert!(inst.set_real(&[vr(&md, "position1")], &[1.0]).is_err());
    assert!(log_capture::logged(
        name,
        &["'position1'", "causality Output"]
    ));

    Common::terminate(&mut inst).unwrap();
    assert!(inst.do_step(0.0, H, true).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2DoStep", "state Terminated"]
    ));
    // None of the refused calls broke the instance: Reset and run again.
    Common::reset(&mut inst).unwrap();
    initialise(&mut inst, &md, [0.0; 3]);
    inst.do_step(0.0, H, true).unwrap();
}

#[test]
fn bad_inputs_are_refused_with_variable_value_and_state() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let name = "bad-inputs";
    let mut inst = instance(&imp, name);
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    // internalStep has max 0.01 in the XML.
    assert!(inst.set_real(&[vr(&md, "internalStep")], &[0.5]).is_err());
    assert!(log_capture::logged(
        name,
        &[
            "'internalStep'",
            "0.5",
            "above its maximum 0.01",
            "InitializationMode"
        ]
    ));
    Common::exit_initialization_mode(&mut inst).unwrap();

    let mut y = [0.0];
    assert!(inst.get_real(&[99], &mut y).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2GetReal", "unknown Real value reference 99"]
    ));
    assert!(inst.set_real(&[99], &[1.0]).is_err());
    let mut i = [0];
    assert!(inst.get_integer(&[0], &mut i).is_err());
    assert!(log_capture::logged(
        name,
        &[
            "fmi2GetInteger",
            "unknown Integer value reference 0",
            "has 0 Integer variables"
        ]
    ));

    let t1 = vr(&md, "torque1");
    assert!(inst.set_real(&[t1], &[f64::NAN]).is_err());
    assert!(log_capture::logged(
        name,
        &[
            "fmi2SetReal",
            "'torque1'",
            "NaN is not finite",
            "StepComplete"
        ]
    ));
    assert!(inst.set_real(&[t1], &[f64::INFINITY]).is_err());
    // A call with one bad value changes nothing, not even the good values.
    assert!(
        inst.set_real(&vrs(&md, &["torque1", "torque2"]), &[1.0, f64::NAN])
            .is_err()
    );
    let mut tq = [7.0];
    inst.get_real(&[t1], &mut tq).unwrap();
    assert_eq!(tq[0], 0.0);

    assert!(inst.do_step(0.0, 0.0, true).is_err());
    assert!(log_capture::logged(
        name,
        &[
            "fmi2DoStep",
            "communicationStepSize 0 is not a positive finite number"
        ]
    ));
    assert!(inst.do_step(0.25, H, true).is_err());
    assert!(log_capture::logged(
        name,
        &["currentCommunicationPoint 0.25 differs from the instance's time 0"]
    ));
    assert!(inst.do_step(0.0, -H, true).is_err());
    assert!(inst.do_step(0.0, f64::NAN, true).is_err());

    // The refused steps lost nothing: the run continues as a clean run does.
    let got = advance(&mut inst, &md, 0, 400, &pattern(2.0));
    assert_eq!(
        got,
        solo_run(&imp, "bad-inputs-reference", [0.0; 3], 2.0, 400)
    );
}

#[test]
fn fmu_state_restores_the_run_bitwise_and_survives_serialisation() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let name = "state";
    let torque = pattern(3.0);
    let mut inst = instance(&imp, name);
    initialise(&mut inst, &md, [1.0, 2.0, 3.0]);
    advance(&mut inst, &md, 0, 200, &torque);
    let saved = inst.get_fmu_state().unwrap();
    let first = advance(&mut inst, &md, 200, 300, &torque);

    inst.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(
        advance(&mut inst, &md, 200, 300, &torque),
        first,
        "restore-then-step"
    );

    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(
        advance(&mut inst, &md, 200, 300, &torque),
        first,
        "serialise-restore-step"
    );

    // A new instance restores it too (the state carries the mode and the time).
    let mut other = instance(&imp, "state-other");
    let s = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&s).ok().unwrap();
    assert_eq!(
        advance(&mut other, &md, 200, 300, &torque),
        first,
        "restored in a fresh instance"
    );

    // Damaged bytes are refused with the reason and restore nothing.
    let mut corrupt = bytes.clone();
    corrupt[bytes.len() / 2] ^= 0x40;
    assert!(inst.deserialize_fmu_state(&corrupt).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2DeSerializeFMUstate", "corrupt"]
    ));
    assert!(
        inst.deserialize_fmu_state(&bytes[..bytes.len() - 9])
            .is_err()
    );
    assert!(inst.deserialize_fmu_state(&[]).is_err());
    assert!(log_capture::logged(
        name,
        &["fmi2DeSerializeFMUstate", "fewer than its 8-byte checksum"]
    ));
}

#[test]
fn fmu_state_serialised_here_restores_in_another_process() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let torque = pattern(1.5);
    let mut inst = instance(&imp, "cross-process");
    initialise(&mut inst, &md, [0.5, 0.0, -0.5]);
    advance(&mut inst, &md, 0, 100, &torque);
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let expected = advance(&mut inst, &md, 100, 250, &torque);

    let dir = std::env::temp_dir().join(format!("armc-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let state_file = dir.join("phantom.state");
    std::fs::write(&state_file, &bytes).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fmu-state-replay"))
        .arg(armc_tests::fmu_path("PhantomPlant"))
        .arg(&state_file)
        .args(["100", "250", "1.5"])
        .output()
        .expect("run fmu-state-replay");
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        out.status.success(),
        "child failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let child = phantom_run::from_hex_lines(&String::from_utf8(out.stdout).unwrap()).unwrap();
    assert_eq!(child, expected);
}

#[test]
fn reset_gives_the_run_of_a_fresh_instance() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let mut inst = instance(&imp, "reset");
    initialise(&mut inst, &md, [4.0, 0.0, 0.0]);
    let a = advance(&mut inst, &md, 0, 300, &pattern(5.0));
    Common::reset(&mut inst).unwrap();
    // After Reset the parameters are back at their start values: y0 = 0.
    let mut inst2 = instance(&imp, "reset-fresh");
    initialise(&mut inst, &md, [0.0; 3]);
    initialise(&mut inst2, &md, [0.0; 3]);
    let b = advance(&mut inst, &md, 0, 300, &pattern(5.0));
    let c = advance(&mut inst2, &md, 0, 300, &pattern(5.0));
    assert_eq!(b, c);
    assert_ne!(
        a, b,
        "the initial position of the first run must not leak through Reset"
    );
}

#[test]
fn two_instances_are_independent() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let mut a = instance(&imp, "pair-a");
    let mut b = instance(&imp, "pair-b");
    initialise(&mut a, &md, [1.0, 0.0, 0.0]);
    initialise(&mut b, &md, [0.0, -2.0, 0.0]);
    let (pa, pb) = (pattern(1.0), pattern(-4.0));
    let (mut ra, mut rb) = (Vec::new(), Vec::new());
    for k in (0..400).step_by(10) {
        ra.extend(advance(&mut a, &md, k, 10, &pa));
        rb.extend(advance(&mut b, &md, k, 10, &pb));
    }
    assert_eq!(ra, solo_run(&imp, "pair-a-solo", [1.0, 0.0, 0.0], 1.0, 400));
    assert_eq!(
        rb,
        solo_run(&imp, "pair-b-solo", [0.0, -2.0, 0.0], -4.0, 400)
    );
}

#[test]
fn instances_stepped_in_two_threads_match_single_threaded_runs() {
    let imp = import("PhantomPlant");
    // Both threads instantiate from the same unpacked FMU, hence the same loaded
    // library, each with its own instance (the fmi crate's instances are !Send).
    let (ra, rb) = std::thread::scope(|s| {
        let ta = s.spawn(|| solo_run(&imp, "thread-a", [0.0; 3], 2.0, 3000));
        let tb = s.spawn(|| solo_run(&imp, "thread-b", [1.0; 3], -3.0, 3000));
        (ta.join().unwrap(), tb.join().unwrap())
    });
    assert_eq!(ra, solo_run(&imp, "thread-a-ref", [0.0; 3], 2.0, 3000));
    assert_eq!(rb, solo_run(&imp, "thread-b-ref", [1.0; 3], -3.0, 3000));
}

#[test]
fn debug_logging_follows_the_categories() {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    log_capture::install();
    let quiet = "quiet";
    let mut inst = imp.instantiate_cs(quiet, false, false).unwrap();
    initialise(&mut inst, &md, [0.0; 3]);
    assert!(
        !log_capture::logged(quiet, &["initialised"]),
        "logEvents was off"
    );
    // Errors are reported even with debug logging off: they explain a failed call.
    assert!(inst.do_step(1.0, H, true).is_err());
    assert!(log_capture::logged(quiet, &["fmi2DoStep", "differs"]));
    assert!(inst.set_debug_logging(true, &["logEvents"]).is_ok());
    assert!(inst.set_debug_logging(true, &["logNothing"]).is_err());
    assert!(log_capture::logged(
        quiet,
        &["unknown log category 'logNothing'", "logEvents"]
    ));
    Common::reset(&mut inst).unwrap();
}
