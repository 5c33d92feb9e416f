//! The master's own cost per component step, against the same FMI calls made
//! directly in a hand-written loop, on tests/systems/six_chain.ssd: six
//! trivial test blocks at 2 kHz for 56 s (112,000 steps), the size of the ARMC
//! loop. The four cases run in turn, seven rounds (a virtual machine's noise
//! comes in bursts that would otherwise fall on one case); each case's fastest
//! round counts. Each is timed from loading the FMUs to freeing them and
//! deleting their unpacked files. Run with `build-scripts/bench` (needs
//! dist/test-fmus).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use armc_master::results::Format;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

mod timed;

const H: f64 = 0.0005;
const STEPS: usize = 112_000;
const COMPONENTS: usize = 6;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

const ROUNDS: usize = 7;

/// The master's FMI calls per step, written out by hand: each gain's input set
/// and its feedthrough output read, every block stepped, and the outputs
/// without feedthrough (the sine's, the integrator's) read after the step.
fn direct() -> Duration {
    // Timed from the import, as the master's run is timed from loading the
    // system: both unpack, instantiate (logging on, as the master does) and
    // initialise the six blocks.
    let start = Instant::now();
    let dir = root().join("dist/test-fmus");
    let imp = |m: &str| -> fmi::fmi2::import::Fmi2Import {
        fmi::import::from_path(dir.join(format!("{m}.fmu"))).unwrap()
    };
    let (sine, gain, int) = (imp("TestSine"), imp("TestGain"), imp("TestIntegrator"));
    let mut insts: Vec<InstanceCS> = vec![sine.instantiate_cs("d-sine", false, true).unwrap()];
    for i in 0..4 {
        insts.push(
            gain.instantiate_cs(&format!("d-g{i}"), false, true)
                .unwrap(),
        );
    }
    insts.push(int.instantiate_cs("d-int", false, true).unwrap());
    for i in insts.iter_mut() {
        i.setup_experiment(None, 0.0, Some(56.0)).unwrap();
        Common::enter_initialization_mode(i).unwrap();
        Common::exit_initialization_mode(i).unwrap();
    }
    // value references: sine.y 0; gain u 0, y 1; integrator u 0, x 1
    let mut y = [0.0; COMPONENTS];
    for n in 0..STEPS {
        let t = n as f64 * H;
        for c in 1..COMPONENTS {
            insts[c].set_real(&[0], &[y[c - 1]]).unwrap();
            if c < COMPONENTS - 1 {
                let mut v = [0.0];
                insts[c].get_real(&[1], &mut v).unwrap();
                y[c] = v[0];
            }
        }
        for (c, i) in insts.iter_mut().enumerate() {
            i.do_step(t, H, true).unwrap();
            // The gains' outputs are refreshed at the next point (feedthrough),
            // so the master reads only the sine's and the integrator's here.
            if c == 0 || c == COMPONENTS - 1 {
                let mut v = [0.0];
                i.get_real(&[if c == 0 { 0 } else { 1 }], &mut v).unwrap();
                y[c] = v[0];
            }
        }
    }
    std::hint::black_box(y);
    // Freed and unpacked directories deleted inside the time, as the
    // master's run frees its instances and imports.
    drop(insts);
    drop((sine, gain, int));
    start.elapsed()
}

/// The master recording nothing (`None`) or every output in `format`.
fn master(record: Option<Format>) -> Duration {
    let (t, steps) = timed::master_run(&root().join("tests/systems/six_chain.ssd"), None, record);
    assert_eq!(steps as usize, STEPS);
    t
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        // cargo bench probes with --list; nothing to list for this harness.
        return;
    }
    // --test, criterion's flag: one round, to check that the bench runs.
    let rounds = if std::env::args().any(|a| a == "--test") {
        1
    } else {
        ROUNDS
    };
    let per = |d: Duration| d.as_nanos() as f64 / (STEPS * COMPONENTS) as f64;
    let mut best = [Duration::MAX; 4];
    for _ in 0..rounds {
        let round = [
            direct(),
            master(None),
            master(Some(Format::Csv)),
            master(Some(Format::Parquet)),
        ];
        for (b, r) in best.iter_mut().zip(round) {
            *b = (*b).min(r);
        }
    }
    let [d, m0, m1, m2] = best;
    println!("six_chain: {STEPS} steps x {COMPONENTS} components at 2 kHz, 56 s simulated");
    println!(
        "direct FMI loop:          {:8.1} ns per component step ({:.3} s)",
        per(d),
        d.as_secs_f64()
    );
    println!(
        "master, not recording:    {:8.1} ns per component step ({:.3} s), ratio {:.2}",
        per(m0),
        m0.as_secs_f64(),
        per(m0) / per(d)
    );
    println!(
        "master, recording all as CSV: {:8.1} ns per component step ({:.3} s), ratio {:.2}",
        per(m1),
        m1.as_secs_f64(),
        per(m1) / per(d)
    );
    println!(
        "master, recording all as Parquet: {:.1} ns per component step ({:.3} s), ratio {:.2}",
        per(m2),
        m2.as_secs_f64(),
        per(m2) / per(d)
    );
    println!(
        "master overhead:          {:8.1} ns per component step not recording, {:.1} recording CSV, {:.1} Parquet",
        per(m0) - per(d),
        per(m1) - per(d),
        per(m2) - per(d)
    );
    println!(
        "real-time factor (recording): {:.0}",
        56.0 / m1.as_secs_f64()
    );
}
