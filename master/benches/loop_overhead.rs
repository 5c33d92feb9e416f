//! The master's own cost on a whole system, given as the argument
//! (`cargo bench --bench loop_overhead -- SYSTEM.ssd`; `build-scripts/bench`
//! passes the default run's closed loop), against the plan's FMI calls made
//! in a plain loop; and what recording all of its outputs costs. The four
//! cases run in turn, three rounds; each case's fastest counts. (Its own
//! binary: the six-block chain's bench, a few nanoseconds per call, moves by
//! several per cent with the code around it.)

use std::path::PathBuf;
use std::time::{Duration, Instant};

use armc_master::load;
use armc_master::results::Format;
use fmi::fmi2::instance::Common;

mod timed;

/// 5 s: on the default closed loop long enough to weigh the stepping against
/// loading and initializing, short enough that recording all of its ~1,500
/// outputs as CSV stays near 300 MB. Three rounds.
const LOOP_STOP: f64 = 5.0;
const LOOP_ROUNDS: usize = 3;

/// The system's FMI calls in a plain loop: the master's plan
/// (its order, its batches, the outputs it reads when not recording)
/// executed through the same components, with nothing else: no recording,
/// no progress, no per-step bookkeeping beyond the published values.
/// Loading, parameters and initialization as the master's run does them,
/// and timed likewise.
fn direct_plan(path: &std::path::Path, stop: f64) -> (Duration, u64) {
    use armc_master::component::{Component, load_fmu};
    use armc_master::plan::{Op, Plan, Source};
    use std::rc::Rc;
    let system = load(path).unwrap();
    let start = Instant::now();
    // The FMUs' log goes where the master's goes.
    armc_master::fmu_log::install(true);
    let (t0, h) = (system.start_time, system.step.unwrap());
    let mut comps: Vec<Component> = Vec::new();
    for spec in &system.components {
        assert_eq!(spec.step_factor, 1, "the plain loop is single-rate");
        let fmu = Rc::new(load_fmu(&spec.source, &spec.name).unwrap());
        let mut c =
            Component::new(&spec.name, &format!("direct-{}", spec.name), fmu, 1, false).unwrap();
        c.call("fmi2SetupExperiment", t0, |i| {
            i.setup_experiment(None, t0, Some(stop)).map(drop)
        })
        .unwrap();
        for (name, value) in &spec.parameters {
            let v = c.variable(name).unwrap().clone();
            c.set_text(&v, &value.value, t0).unwrap();
        }
        comps.push(c);
    }
    let mut plan = Plan::new(
        &comps,
        &system.connections,
        &[],
        armc_master::Mode::GaussSeidel,
    )
    .unwrap();
    // As the master not recording: only the outputs that drive inputs.
    plan.read_only(&vec![false; plan.outputs.len()]);
    let mut published = vec![0.0; plan.outputs.len()];
    let mut values = vec![0.0; plan.outputs.len().max(plan.inputs.len())];
    let mut exec = |comps: &mut [Component], op: &Op, t: f64| match op {
        Op::Set {
            comp,
            ty,
            vrs,
            sources,
        } => {
            for (v, s) in values.iter_mut().zip(sources) {
                let Source::Output(o) = s else {
                    unreachable!("no file inputs")
                };
                *v = published[*o];
            }
            comps[*comp]
                .set_values(*ty, vrs, &values[..vrs.len()], t)
                .unwrap();
        }
        Op::Get {
            comp,
            ty,
            vrs,
            slots,
        } => {
            comps[*comp]
                .get_values(*ty, vrs, &mut values[..vrs.len()], t)
                .unwrap();
            for (o, v) in slots.iter().zip(&values) {
                published[*o] = *v;
            }
        }
    };
    for c in comps.iter_mut() {
        c.call("fmi2EnterInitializationMode", t0, |i| {
            Common::enter_initialization_mode(i).map(drop)
        })
        .unwrap();
    }
    for op in &plan.init_ops {
        exec(&mut comps, op, t0);
    }
    for c in comps.iter_mut() {
        c.call("fmi2ExitInitializationMode", t0, |i| {
            Common::exit_initialization_mode(i).map(drop)
        })
        .unwrap();
    }
    for op in plan
        .init_ops
        .iter()
        .filter(|op| matches!(op, Op::Get { .. }))
    {
        exec(&mut comps, op, t0);
    }
    let n_steps = ((stop - t0) / h).round() as u64;
    for n in 0..=n_steps {
        let t = t0 + n as f64 * h;
        for op in &plan.step_ops {
            exec(&mut comps, op, t);
        }
        if n == n_steps {
            break;
        }
        for ci in 0..comps.len() {
            comps[ci].do_step(t, h).unwrap();
            for op in &plan.outputs_of[ci] {
                exec(&mut comps, op, t + h);
            }
        }
    }
    for c in comps.iter_mut() {
        c.terminate(stop).unwrap();
    }
    drop(comps);
    (start.elapsed(), n_steps)
}

/// The master on the system, recording nothing or everything.
fn master_loop(path: &std::path::Path, record: Option<Format>) -> Duration {
    timed::master_run(path, Some(LOOP_STOP), record).0
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    // --test, criterion's flag: one round, to check that the bench runs.
    let test = std::env::args().any(|a| a == "--test");
    // cargo bench adds its own flags (--bench); the system is the other one.
    let Some(path) = std::env::args().skip(1).find(|a| !a.starts_with("--")) else {
        eprintln!(
            "loop_overhead: give the system, e.g. cargo bench --bench loop_overhead -- SYSTEM.ssd"
        );
        std::process::exit(2);
    };
    let path = PathBuf::from(path);
    let mut best = [Duration::MAX; 4];
    let mut steps = 0;
    for _ in 0..if test { 1 } else { LOOP_ROUNDS } {
        let (d, n) = direct_plan(&path, LOOP_STOP);
        steps = n;
        let round = [
            d,
            master_loop(&path, None),
            master_loop(&path, Some(Format::Csv)),
            master_loop(&path, Some(Format::Parquet)),
        ];
        for (b, r) in best.iter_mut().zip(round) {
            *b = (*b).min(r);
        }
    }
    let [d, m0, m1, m2] = best;
    println!(
        "{} ({LOOP_STOP} s, {steps} steps; all outputs when recording):",
        path.display()
    );
    let us = |x: Duration| x.as_secs_f64() * 1e6 / steps as f64;
    println!(
        "  the plan's FMI calls in a plain loop: {:7.2} us per step",
        us(d)
    );
    for (what, m) in [
        ("master, not recording", m0),
        ("master, recording all as CSV", m1),
        ("master, recording all as Parquet", m2),
    ] {
        println!(
            "  {what}: {:7.2} us per step, ratio {:.2}",
            us(m),
            m.as_secs_f64() / d.as_secs_f64()
        );
    }
}
