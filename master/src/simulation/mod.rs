//! One run of a system: instantiation, initialization, fixed-step multi-rate
//! stepping, recording, summary.
//!
//! Time is `t_n = t0 + n·h`, never accumulated. A component with step factor
//! m communicates at every n divisible by m, with step m·h; its outputs after a
//! step to t_{n+m} are published when the master reaches t_{n+m}, so between
//! its steps consumers see them held.

//! The set-up lives here (loading, instantiation, the plan); the private
//! modules hold the stepping loop (`stepping`), the options (`options`:
//! [`RunOptions`], [`Assignment`]), the summary (`summary`: [`Summary`]) and
//! the progress line (`progress`).

mod options;
mod progress;
mod stepping;
mod summary;

pub use options::{Assignment, RunOptions};
pub use summary::{ComponentSummary, Outcome, Summary};

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::rc::Rc;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::component::{Component, LoadedFmu, load_fmu};
use crate::error::MasterError;
use crate::file_inputs;
use crate::fmu_log;
use crate::pacing::{LATENESS, Pacer, RealTimeReport};
use crate::plan::{FileTarget, Plan};
use crate::results::Recorder;
use crate::ssp::SystemSpec;
use crate::watchdog::Shared;

use stepping::{Run, simulate};
use summary::{base_summary, component_summary, finish};

fn positive(v: f64, what: &str) -> Result<f64, MasterError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(MasterError::system(format!(
            "{what} {v} is not a positive number"
        )))
    }
}

/// The number of base steps of `h` in `span`, which must be a whole number.
fn whole_steps(span: f64, h: f64, what: &str) -> Result<u64, MasterError> {
    let n = (span / h).round();
    if n < 0.0 || (n * h - span).abs() > 1e-9 * span.abs().max(h) {
        return Err(MasterError::system(format!(
            "{what} {span} s is not a whole number of base steps of {h} s"
        )));
    }
    Ok(n as u64)
}

/// Runs `system`, writing `results.csv` and `summary.json` into the output
/// directory. Both are written also when the run fails.
pub fn run(system: &SystemSpec, opts: &RunOptions) -> Outcome {
    match opts.call_time_limit {
        // Isolated instances time their calls in the master's own thread.
        Some(limit) if opts.isolate.is_none() => run_watched(system, opts, limit),
        _ => run_here(system, opts, &Shared::new(false)),
    }
}

/// A run on the calling thread.
fn run_here(system: &SystemSpec, opts: &RunOptions, shared: &Shared) -> Outcome {
    let started = Instant::now();
    let mut summary = base_summary(system, opts);
    let error = run_inner(
        system,
        opts,
        shared,
        &mut summary.components,
        &mut summary.units,
        &mut summary.real_time,
    )
    .err();
    if shared.is_abandoned() {
        // The watcher has reported this run; it ended long after its limit.
        return Outcome { summary, error };
    }
    finish(
        summary,
        error,
        started,
        (shared.close(), shared.steps()),
        opts,
    )
}

/// A run stepping on its own thread, stopped when a call outlasts `limit`.
fn run_watched(system: &SystemSpec, opts: &RunOptions, limit: Duration) -> Outcome {
    let started = Instant::now();
    let shared = Arc::new(Shared::new(true));
    let (sys, o, sh) = (system.clone(), opts.clone(), shared.clone());
    let worker = std::thread::Builder::new()
        .name(format!("armc-run {}", system.name))
        .spawn(move || run_here(&sys, &o, &sh));
    let worker = match worker {
        Ok(w) => w,
        Err(e) => {
            let e = MasterError::system(format!("cannot start the run's thread: {e}"));
            return finish(
                base_summary(system, opts),
                Some(e),
                started,
                (BTreeMap::new(), 0),
                opts,
            );
        }
    };
    let poll = (limit / 20).clamp(Duration::from_millis(1), Duration::from_millis(100));
    let watch = shared.watch.clone().expect("a watched run");
    loop {
        if worker.is_finished() {
            return worker.join().unwrap_or_else(|_| {
                let e = MasterError::system("the run's thread panicked");
                finish(
                    base_summary(system, opts),
                    Some(e),
                    started,
                    (shared.close(), shared.steps()),
                    opts,
                )
            });
        }
        std::thread::sleep(poll);
        if let Some(call) = watch.overdue(limit) {
            // Nothing more is written by the stuck thread; the thread and its
            // instances are left as they are (detached, never freed).
            let name = system
                .components
                .get(call.component)
                .map_or("?", |c| c.name.as_str());
            let e = MasterError::fmi(
                name,
                call.call,
                call.time,
                format!(
                    "did not return within the call time limit of {} s; the run is stopped \
                     and the instance abandoned (not freed)",
                    limit.as_secs_f64()
                ),
            );
            let mut summary = base_summary(system, opts);
            // The instances are abandoned in the watched thread: the
            // descriptions are read again from the FMU files.
            summary.components = system
                .components
                .iter()
                .map(|c| {
                    component_summary(c, crate::ssp::read_description(&c.source).ok().as_ref())
                })
                .collect();
            let results = (shared.abandon(), shared.steps());
            return finish(summary, Some(e), started, results, opts);
        }
    }
}

fn run_inner(
    system: &SystemSpec,
    opts: &RunOptions,
    shared: &Shared,
    components_out: &mut Vec<ComponentSummary>,
    units: &mut std::collections::BTreeMap<String, String>,
    real_time_out: &mut Option<RealTimeReport>,
) -> Result<(), MasterError> {
    fmu_log::install(true);
    std::fs::create_dir_all(&opts.out_dir)
        .map_err(|e| MasterError::system(format!("{}: {e}", opts.out_dir.display())))?;
    let t0 = opts.start_time.unwrap_or(system.start_time);
    if !t0.is_finite() {
        return Err(MasterError::system(format!(
            "start time {t0} s is not a finite number"
        )));
    }
    let h = positive(
        opts.step.or(system.step).ok_or_else(|| {
            MasterError::system(format!(
                "{}: no base step: give --step, an oms:FixedStepMaster or osp:FixedStepAlgorithm annotation (a system), or a DefaultExperiment stepSize (a bare FMU)",
                system.path.display()
            ))
        })?,
        "the base step",
    )?;
    let stop = opts.stop_time.or(system.stop_time).ok_or_else(|| {
        MasterError::system(format!(
            "{}: no stop time: give --stop-time or a DefaultExperiment",
            system.path.display()
        ))
    })?;
    if !(stop.is_finite() && stop >= t0) {
        return Err(MasterError::system(format!(
            "stop time {stop} s is before the start time {t0} s"
        )));
    }
    let n_steps = whole_steps(stop - t0, h, "the simulated span")?;
    let record_every = match opts.output_interval {
        Some(i) => whole_steps(
            positive(i, "the output interval")?,
            h,
            "the output interval",
        )?
        .max(1),
        None => 1,
    };

    // Load each FMU file once; instantiate each component.
    let mut loaded: Vec<(PathBuf, Rc<LoadedFmu>)> = Vec::new();
    let mut components: Vec<Component> = Vec::new();
    for spec in &system.components {
        if let Some(d) = &spec.device {
            let fmu = Rc::new(LoadedFmu::device(&spec.name, d));
            components_out.push(component_summary(spec, Some(&fmu.md)));
            components.push(Component::device(&spec.name, d, fmu, spec.step_factor)?);
            continue;
        }
        let fmu = match loaded.iter().find(|(p, _)| *p == spec.source) {
            Some((_, f)) => f.clone(),
            None => {
                let f = Rc::new(match &opts.isolate {
                    Some(_) => LoadedFmu::described(&spec.source, &spec.name)?,
                    None => load_fmu(&spec.source, &spec.name)?,
                });
                loaded.push((spec.source.clone(), f.clone()));
                f
            }
        };
        components_out.push(component_summary(spec, Some(&fmu.md)));
        let instance_name = format!("{}{}", spec.name, opts.instance_suffix);
        components.push(match &opts.isolate {
            Some(program) => Component::isolated(
                &spec.name,
                &instance_name,
                fmu,
                spec.step_factor,
                program,
                opts.call_time_limit,
            )?,
            None => Component::new(
                &spec.name,
                &instance_name,
                fmu,
                spec.step_factor,
                opts.profile,
            )?,
        });
    }
    let mut files = Vec::new();
    let mut targets = Vec::new();
    for a in &opts.inputs {
        targets.push(FileTarget {
            comp: crate::plan::find(
                &components,
                &a.component,
                &format!("--input {}.{}", a.component, a.variable),
            )?,
            variable: a.variable.clone(),
        });
        files.push(file_inputs::read_spec(&a.value)?);
    }
    let mut plan = Plan::new(&components, &system.connections, &targets, opts.mode)?;

    let recorded: Vec<usize> = match &opts.record {
        None => (0..plan.outputs.len()).collect(),
        Some(names) => names
            .iter()
            .map(|n| {
                plan.outputs.iter().position(|o| o.name == *n).ok_or_else(|| {
                    MasterError::system(format!("--record {n}: not an output of the system (outputs are component.variable)"))
                })
            })
            .collect::<Result<_, _>>()?,
    };
    let mut wanted = vec![false; plan.outputs.len()];
    recorded.iter().for_each(|o| wanted[*o] = true);
    plan.read_only(&wanted);
    let slot = plan.compact();
    let recorded: Vec<usize> = recorded.iter().map(|o| slot[*o]).collect();
    units.extend(recorded.iter().filter_map(|o| {
        let out = &plan.outputs[*o];
        out.var.unit.clone().map(|u| (out.name.clone(), u))
    }));
    shared.set_recorder(Recorder::create_as(
        &opts.out_dir.join(opts.format.file_name()),
        recorded
            .iter()
            .map(|o| plan.outputs[*o].name.clone())
            .collect(),
        opts.format,
    )?);
    if let Some(w) = &shared.watch {
        for (i, c) in components.iter_mut().enumerate() {
            c.set_watch(w.clone(), i);
        }
    }

    let mut pacer = opts
        .real_time
        .map(|rt| Pacer::new(h, rt, n_steps))
        .transpose()
        .map_err(MasterError::system)?;
    let mut run = Run::new(components, plan, files);
    let result = simulate(
        &mut run,
        system,
        opts,
        shared,
        &recorded,
        t0,
        h,
        stop,
        n_steps,
        record_every,
        pacer.as_mut(),
    );
    // A paced run's report, failed or not, and each step's lateness.
    let result = match (&pacer, opts.real_time) {
        (Some(p), Some(rt)) => {
            *real_time_out = Some(p.report(rt));
            result.and(p.write_lateness(&opts.out_dir.join(LATENESS)))
        }
        _ => result,
    };
    for (c, out) in run.components.iter().zip(components_out.iter_mut()) {
        if let Some(p) = c.profile() {
            out.fmi_time_s = Some(p.time.as_secs_f64());
            out.fmi_calls = Some(p.calls);
        }
        out.device = c.device_report();
    }
    // After fmi2Fatal no instance of that FMU may be called, not even freed.
    let fatal: Vec<*const LoadedFmu> = run
        .components
        .iter()
        .filter(|c| c.fatal)
        .map(|c| Rc::as_ptr(&c.fmu))
        .collect();
    for c in std::mem::take(&mut run.components) {
        if fatal.contains(&Rc::as_ptr(&c.fmu)) {
            c.abandon();
        }
    }
    result
}
