//! The stepping loop: fixed-step multi-rate Gauss-Seidel or Jacobi over the
//! plan's operations, values between FMUs and published signals, outputs held
//! until the master reaches the end of their component's step, rows recorded.

use armc_fmi2_xml::VarType;
use fmi::fmi2::instance::{CoSimulation, Common};

use super::RunOptions;
use super::progress::Progress;
use crate::component::{Component, to_fmi_int};
use crate::error::MasterError;
use crate::file_inputs::FileSignal;
use crate::pacing::Pacer;
use crate::plan::{Op, Plan, Source};
use crate::ssp::SystemSpec;
use crate::watchdog::Shared;

/// Output values of a component not yet visible to the others.
#[derive(Clone, Default)]
struct Pending {
    visible_at: Option<u64>,
    values: Vec<(usize, f64)>,
}

/// An operation of the stepping loop: Real values go straight between the
/// FMU and the published signals; everything else through its [`Op`].
#[derive(Clone)]
struct StepOp {
    /// The component called.
    comp: usize,
    /// The values belong to the end of the step (outputs read after it):
    /// errors name that time.
    after: bool,
    kind: StepKind,
}

#[derive(Clone)]
enum StepKind {
    /// Set one Real input from a published output (most connections).
    SetReal1 { vr: u32, slot: usize },
    /// Get one Real output into its published slot.
    GetReal1 { vr: u32, slot: usize },
    /// Set Real inputs from published outputs.
    SetReal { vrs: Box<[u32]>, from: Slots },
    /// Get Real outputs into their published slots.
    GetReal { vrs: Box<[u32]>, to: Slots },
    /// Set Integer or Boolean inputs from published outputs (converted).
    SetInts {
        ty: VarType,
        vrs: Box<[u32]>,
        from: Slots,
    },
    /// Get Integer or Boolean outputs into their published slots (as f64).
    GetInts {
        ty: VarType,
        vrs: Box<[u32]>,
        to: Slots,
    },
    /// Step the component by `hc` (s).
    DoStep { hc: f64 },
    /// Any other operation (file sources; boxed, so that the kinds above
    /// are told apart by a plain tag).
    Other(Box<Op>),
}

/// Published slots of one operation: a run of consecutive slots (a preview or
/// an estimate over the horizon, connected in order) goes to and from the FMU
/// without a copy; other lists move run by run.
#[derive(Clone)]
enum Slots {
    /// `start..start + len`.
    Run(usize),
    /// Anywhere: the runs of consecutive slots they are made of.
    Scattered(Box<[SlotRun]>),
}

/// Values `at..at + len` of an operation's list are slots `slot..slot + len`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct SlotRun {
    at: usize,
    slot: usize,
    len: usize,
}

impl SlotRun {
    /// Copies `len` values from `from[from_at..]` to `to[to_at..]` (one
    /// assignment for a single value, which is most runs).
    #[inline(always)]
    fn copy(from: &[f64], from_at: usize, to: &mut [f64], to_at: usize, len: usize) {
        if len == 1 {
            to[to_at] = from[from_at];
        } else {
            to[to_at..to_at + len].copy_from_slice(&from[from_at..from_at + len]);
        }
    }

    /// Gathers the published slots of `runs` into an operation's `values`.
    #[inline(always)]
    fn gather(runs: &[SlotRun], published: &[f64], values: &mut [f64]) {
        for r in runs {
            SlotRun::copy(published, r.slot, values, r.at, r.len);
        }
    }

    /// Scatters an operation's `values` into the published slots of `runs`.
    #[inline(always)]
    fn scatter(runs: &[SlotRun], values: &[f64], published: &mut [f64]) {
        for r in runs {
            SlotRun::copy(values, r.at, published, r.slot, r.len);
        }
    }
}

impl Slots {
    fn new(slots: &[usize]) -> Slots {
        match slots.first() {
            Some(&s) if slots.iter().enumerate().all(|(i, o)| *o == s + i) => Slots::Run(s),
            _ => {
                let mut runs: Vec<SlotRun> = Vec::new();
                for (at, &slot) in slots.iter().enumerate() {
                    match runs.last_mut() {
                        Some(r) if r.slot + r.len == slot => r.len += 1,
                        _ => runs.push(SlotRun { at, slot, len: 1 }),
                    }
                }
                Slots::Scattered(runs.into())
            }
        }
    }
}

impl StepOp {
    fn new(op: &Op) -> StepOp {
        let kind = match op {
            Op::Set {
                ty, vrs, sources, ..
            } if *ty != VarType::String
                && sources.iter().all(|s| matches!(s, Source::Output(_))) =>
            {
                let vrs: Box<[u32]> = vrs.as_slice().into();
                let from = Slots::new(
                    &sources
                        .iter()
                        .filter_map(|s| match s {
                            Source::Output(o) => Some(*o),
                            Source::File(_) => None,
                        })
                        .collect::<Vec<_>>(),
                );
                match (ty, &*vrs, &from) {
                    (VarType::Real, &[vr], Slots::Run(slot)) => {
                        StepKind::SetReal1 { vr, slot: *slot }
                    }
                    (VarType::Real, ..) => StepKind::SetReal { vrs, from },
                    (ty, ..) => StepKind::SetInts { ty: *ty, vrs, from },
                }
            }
            Op::Get { ty, vrs, slots, .. } if *ty != VarType::String => {
                let (vrs, to): (Box<[u32]>, _) = (vrs.as_slice().into(), Slots::new(slots));
                match (ty, &*vrs, &to) {
                    (VarType::Real, &[vr], Slots::Run(slot)) => {
                        StepKind::GetReal1 { vr, slot: *slot }
                    }
                    (VarType::Real, ..) => StepKind::GetReal { vrs, to },
                    (ty, ..) => StepKind::GetInts { ty: *ty, vrs, to },
                }
            }
            op => StepKind::Other(Box::new(op.clone())),
        };
        StepOp {
            comp: op.comp(),
            after: false,
            kind,
        }
    }

    /// Values it moves.
    fn len(&self) -> usize {
        match &self.kind {
            StepKind::SetReal { vrs, .. }
            | StepKind::GetReal { vrs, .. }
            | StepKind::SetInts { vrs, .. }
            | StepKind::GetInts { vrs, .. } => vrs.len(),
            StepKind::SetReal1 { .. } | StepKind::GetReal1 { .. } => 1,
            StepKind::DoStep { .. } | StepKind::Other(_) => 0,
        }
    }
}

/// An operation of the single-rate loop when no component is watched or
/// profiled: the FMI call and its status, with a run of published signals
/// (one value, or a preview over the horizon), and nothing else. A failure is
/// named after the loop's list (cold), so that an operation returns no error
/// value of its own. It borrows the value references of its [`StepOp`].
#[derive(Clone, Copy)]
enum Hot<'a> {
    /// Set one Real input from a published output.
    SetReal1 { comp: usize, vr: u32, slot: usize },
    /// Get one Real output into its published slot.
    GetReal1 {
        comp: usize,
        vr: u32,
        slot: usize,
        after: bool,
    },
    /// Set Real inputs from the published outputs `slot..`.
    SetReal {
        comp: usize,
        vrs: &'a [u32],
        slot: usize,
    },
    /// Get Real outputs into the published slots `slot..`; `after`: at the
    /// end of the step (errors name that time).
    GetReal {
        comp: usize,
        vrs: &'a [u32],
        slot: usize,
        after: bool,
    },
    /// Set Real inputs from published outputs anywhere: the runs of
    /// consecutive slots they are made of, gathered into the loop's buffer.
    SetRealRuns {
        comp: usize,
        vrs: &'a [u32],
        runs: &'a [SlotRun],
    },
    /// Get Real outputs into the loop's buffer, then run by run into their
    /// published slots.
    GetRealRuns {
        comp: usize,
        vrs: &'a [u32],
        runs: &'a [SlotRun],
        after: bool,
    },
    /// Set one Integer or Boolean input from a published output.
    SetInt1 {
        comp: usize,
        boolean: bool,
        vr: u32,
        slot: usize,
    },
    /// Get one Integer or Boolean output into its published slot (as f64).
    GetInt1 {
        comp: usize,
        boolean: bool,
        vr: u32,
        slot: usize,
        after: bool,
    },
    /// Step the component by `hc` (s).
    DoStep { comp: usize, hc: f64 },
    /// Any other operation: the `StepOp` at this index of the same list.
    Other(usize),
}

impl Hot<'_> {
    /// The hot form of each operation of `ops`.
    fn compile(ops: &[StepOp]) -> Vec<Hot<'_>> {
        ops.iter()
            .enumerate()
            .map(|(i, op)| {
                let comp = op.comp;
                match &op.kind {
                    StepKind::SetReal1 { vr, slot } => Hot::SetReal1 {
                        comp,
                        vr: *vr,
                        slot: *slot,
                    },
                    StepKind::SetReal {
                        vrs,
                        from: Slots::Run(slot),
                    } => Hot::SetReal {
                        comp,
                        vrs,
                        slot: *slot,
                    },
                    StepKind::GetReal1 { vr, slot } => Hot::GetReal1 {
                        comp,
                        vr: *vr,
                        slot: *slot,
                        after: op.after,
                    },
                    StepKind::GetReal {
                        vrs,
                        to: Slots::Run(slot),
                    } => Hot::GetReal {
                        comp,
                        vrs,
                        slot: *slot,
                        after: op.after,
                    },
                    StepKind::SetReal {
                        vrs,
                        from: Slots::Scattered(runs),
                    } => Hot::SetRealRuns { comp, vrs, runs },
                    StepKind::GetReal {
                        vrs,
                        to: Slots::Scattered(runs),
                    } => Hot::GetRealRuns {
                        comp,
                        vrs,
                        runs,
                        after: op.after,
                    },
                    StepKind::SetInts {
                        ty,
                        vrs,
                        from: Slots::Run(slot),
                    } if vrs.len() == 1 => Hot::SetInt1 {
                        comp,
                        boolean: *ty == VarType::Boolean,
                        vr: vrs[0],
                        slot: *slot,
                    },
                    StepKind::GetInts {
                        ty,
                        vrs,
                        to: Slots::Run(slot),
                    } if vrs.len() == 1 => Hot::GetInt1 {
                        comp,
                        boolean: *ty == VarType::Boolean,
                        vr: vrs[0],
                        slot: *slot,
                        after: op.after,
                    },
                    StepKind::DoStep { hc } => Hot::DoStep { comp, hc: *hc },
                    _ => Hot::Other(i),
                }
            })
            .collect()
    }
}

/// The FMI call that failed in a [`Hot`] list: component, call, time.
type HotFailure = (usize, &'static str, f64, fmi::fmi2::Fmi2Error);

/// Everything a run holds while it runs.
pub(super) struct Run {
    /// The instances, in the system's order.
    pub(super) components: Vec<Component>,
    plan: Plan,
    files: Vec<FileSignal>,
    /// Published value of every output signal.
    published: Vec<f64>,
    /// Per component: values read after its last step and the base step at
    /// which they become visible (buffers reused from step to step).
    pending: Vec<Pending>,
    scratch: Vec<f64>,
}

impl Run {
    /// A run of `components` by `plan`, with the file-driven inputs `files`.
    pub(super) fn new(components: Vec<Component>, plan: Plan, files: Vec<FileSignal>) -> Run {
        Run {
            pending: vec![Pending::default(); components.len()],
            published: vec![0.0; plan.outputs.len()],
            components,
            plan,
            files,
            scratch: Vec::new(),
        }
    }

    fn source(&self, s: Source, t: f64) -> f64 {
        match s {
            Source::Output(o) => self.published[o],
            Source::File(f) => self.files[f].at(t),
        }
    }

    fn execute(&mut self, op: &Op, t: f64) -> Result<(), MasterError> {
        match op {
            Op::Set {
                comp,
                ty,
                vrs,
                sources,
            } => {
                self.scratch.clear();
                for s in sources {
                    let v = self.source(*s, t);
                    self.scratch.push(v);
                }
                let values = std::mem::take(&mut self.scratch);
                let r = self.components[*comp].set_values(*ty, vrs, &values, t);
                self.scratch = values;
                r
            }
            Op::Get {
                comp,
                ty,
                vrs,
                slots,
            } => {
                self.scratch.resize(vrs.len(), 0.0);
                let mut values = std::mem::take(&mut self.scratch);
                let r = self.components[*comp].get_values(*ty, vrs, &mut values, t);
                for (slot, v) in slots.iter().zip(&values) {
                    self.published[*slot] = *v;
                }
                self.scratch = values;
                r
            }
        }
    }

    /// Sets `vrs` of component `comp` from the published slots `from`
    /// (`values` the buffer for a list that is not one run).
    #[inline(always)]
    fn set_from(
        &mut self,
        comp: usize,
        vrs: &[u32],
        from: &Slots,
        values: &mut [f64],
        t: f64,
        set: impl FnOnce(&mut Component, &[u32], &[f64], f64) -> Result<(), MasterError>,
    ) -> Result<(), MasterError> {
        match from {
            Slots::Run(s) => set(
                &mut self.components[comp],
                vrs,
                &self.published[*s..*s + vrs.len()],
                t,
            ),
            Slots::Scattered(from) => {
                SlotRun::gather(from, &self.published, values);
                set(&mut self.components[comp], vrs, &values[..vrs.len()], t)
            }
        }
    }

    /// Gets `vrs` of component `comp` into the published slots `to`.
    #[inline(always)]
    fn get_into(
        &mut self,
        comp: usize,
        vrs: &[u32],
        to: &Slots,
        values: &mut [f64],
        t: f64,
        get: impl FnOnce(&mut Component, &[u32], &mut [f64], f64) -> Result<(), MasterError>,
    ) -> Result<(), MasterError> {
        match to {
            Slots::Run(s) => get(
                &mut self.components[comp],
                vrs,
                &mut self.published[*s..*s + vrs.len()],
                t,
            ),
            Slots::Scattered(to) => {
                get(&mut self.components[comp], vrs, &mut values[..vrs.len()], t)?;
                SlotRun::scatter(to, values, &mut self.published);
                Ok(())
            }
        }
    }

    /// One operation of the communication point `t`, whose step ends at
    /// `t_end`. `values` holds at least [`StepOp::len`] values (sized once:
    /// no capacity checks per call).
    #[inline(always)]
    fn step_op(
        &mut self,
        op: &StepOp,
        values: &mut [f64],
        t: f64,
        t_end: f64,
    ) -> Result<(), MasterError> {
        if let StepKind::DoStep { hc } = op.kind {
            return self.components[op.comp].do_step(t, hc);
        }
        let t = if op.after { t_end } else { t };
        match &op.kind {
            StepKind::SetReal1 { vr, slot } => {
                let v = self.published[*slot];
                self.components[op.comp].set_reals(std::slice::from_ref(vr), &[v], t)
            }
            StepKind::GetReal1 { vr, slot } => {
                let mut v = [0.0];
                self.components[op.comp].get_reals(std::slice::from_ref(vr), &mut v, t)?;
                self.published[*slot] = v[0];
                Ok(())
            }
            StepKind::SetReal { vrs, from } => {
                self.set_from(op.comp, vrs, from, values, t, Component::set_reals)
            }
            StepKind::GetReal { vrs, to } => {
                self.get_into(op.comp, vrs, to, values, t, Component::get_reals)
            }
            StepKind::SetInts { ty, vrs, from } => {
                self.set_from(op.comp, vrs, from, values, t, |c, vrs, v, t| {
                    c.set_values(*ty, vrs, v, t)
                })
            }
            StepKind::GetInts { ty, vrs, to } => {
                self.get_into(op.comp, vrs, to, values, t, |c, vrs, v, t| {
                    c.get_values(*ty, vrs, v, t)
                })
            }
            StepKind::DoStep { .. } => Ok(()),
            StepKind::Other(op) => self.execute(op, t),
        }
    }

    /// The operations `hot` (compiled from `ops`) of the communication point
    /// `t`, whose step ends at `t_end`; every component is plain
    /// ([`Component::is_plain`]).
    #[inline(always)]
    fn hot_ops(
        &mut self,
        hot: &[Hot<'_>],
        ops: &[StepOp],
        values: &mut [f64],
        t: f64,
        t_end: f64,
    ) -> Result<(), MasterError> {
        for op in hot {
            let failure: Option<HotFailure> = match *op {
                Hot::SetReal1 { comp, vr, slot } => {
                    let v = self.published[slot];
                    match self.components[comp].instance().set_real(&[vr], &[v]) {
                        Ok(_) => None,
                        Err(e) => Some((comp, "fmi2SetReal", t, e)),
                    }
                }
                Hot::GetReal1 {
                    comp,
                    vr,
                    slot,
                    after,
                } => {
                    let mut v = [0.0];
                    match self.components[comp].instance().get_real(&[vr], &mut v) {
                        Ok(_) => {
                            self.published[slot] = v[0];
                            None
                        }
                        Err(e) => Some((comp, "fmi2GetReal", if after { t_end } else { t }, e)),
                    }
                }
                Hot::SetReal { comp, vrs, slot } => {
                    let values = &self.published[slot..slot + vrs.len()];
                    match self.components[comp].instance().set_real(vrs, values) {
                        Ok(_) => None,
                        Err(e) => Some((comp, "fmi2SetReal", t, e)),
                    }
                }
                Hot::GetReal {
                    comp,
                    vrs,
                    slot,
                    after,
                } => {
                    let values = &mut self.published[slot..slot + vrs.len()];
                    match self.components[comp].instance().get_real(vrs, values) {
                        Ok(_) => None,
                        Err(e) => Some((comp, "fmi2GetReal", if after { t_end } else { t }, e)),
                    }
                }
                Hot::SetRealRuns { comp, vrs, runs } => {
                    SlotRun::gather(runs, &self.published, values);
                    let values = &values[..vrs.len()];
                    match self.components[comp].instance().set_real(vrs, values) {
                        Ok(_) => None,
                        Err(e) => Some((comp, "fmi2SetReal", t, e)),
                    }
                }
                Hot::GetRealRuns {
                    comp,
                    vrs,
                    runs,
                    after,
                } => {
                    let got = &mut values[..vrs.len()];
                    match self.components[comp].instance().get_real(vrs, got) {
                        Ok(_) => {
                            SlotRun::scatter(runs, values, &mut self.published);
                            None
                        }
                        Err(e) => Some((comp, "fmi2GetReal", if after { t_end } else { t }, e)),
                    }
                }
                Hot::SetInt1 {
                    comp,
                    boolean,
                    vr,
                    slot,
                } => {
                    let i = self.components[comp].instance();
                    let (r, call) = if boolean {
                        let x = to_fmi_int(VarType::Boolean, self.published[slot]);
                        (i.set_boolean(&[vr], &[x]), "fmi2SetBoolean")
                    } else {
                        let x = to_fmi_int(VarType::Integer, self.published[slot]);
                        (i.set_integer(&[vr], &[x]), "fmi2SetInteger")
                    };
                    r.err().map(|e| (comp, call, t, e))
                }
                Hot::GetInt1 {
                    comp,
                    boolean,
                    vr,
                    slot,
                    after,
                } => {
                    let mut x = [0];
                    let i = self.components[comp].instance();
                    let (r, call) = if boolean {
                        (i.get_boolean(&[vr], &mut x), "fmi2GetBoolean")
                    } else {
                        (i.get_integer(&[vr], &mut x), "fmi2GetInteger")
                    };
                    match r {
                        Ok(_) => {
                            self.published[slot] = f64::from(x[0]);
                            None
                        }
                        Err(e) => Some((comp, call, if after { t_end } else { t }, e)),
                    }
                }
                Hot::DoStep { comp, hc } => {
                    match self.components[comp].instance().do_step(t, hc, true) {
                        Ok(_) => None,
                        Err(e) => Some((comp, "fmi2DoStep", t, e)),
                    }
                }
                Hot::Other(i) => {
                    self.step_op(&ops[i], values, t, t_end)?;
                    None
                }
            };
            if let Some(f) = failure {
                return Err(self.hot_failed(f));
            }
        }
        Ok(())
    }

    /// The error of a [`Hot`] operation's failed call.
    #[cold]
    #[inline(never)]
    fn hot_failed(&mut self, (comp, call, t, e): HotFailure) -> MasterError {
        self.components[comp].failed(call, t, e)
    }

    /// Reads the outputs of a component slower than the base step after its
    /// step and holds them until the master reaches `visible_at`. (Those of a
    /// component communicating every base step are published at once: until
    /// the master reaches t_{n+1} nobody reads them.)
    fn hold_after_step(&mut self, comp: usize, visible_at: u64, t: f64) -> Result<(), MasterError> {
        let pending = &mut self.pending[comp];
        pending.values.clear();
        for op in &self.plan.outputs_of[comp] {
            if let Op::Get { ty, vrs, slots, .. } = op {
                self.scratch.resize(vrs.len(), 0.0);
                self.components[comp].get_values(*ty, vrs, &mut self.scratch, t)?;
                pending
                    .values
                    .extend(slots.iter().copied().zip(self.scratch.iter().copied()));
            }
        }
        pending.visible_at = Some(visible_at);
        Ok(())
    }

    fn release(&mut self, n: u64) {
        for p in &mut self.pending {
            if p.visible_at.is_some_and(|at| at <= n) {
                p.visible_at = None;
                for (slot, v) in &p.values {
                    self.published[*slot] = *v;
                }
            }
        }
    }
}

/// When rows are written: every `every` base steps from the first, and at
/// the last step `last`.
struct RowSchedule {
    next: u64,
    every: u64,
    last: u64,
}

impl RowSchedule {
    /// Whether step `n` writes a row (the steps come in order).
    #[inline(always)]
    fn due(&mut self, n: u64) -> bool {
        if n == self.next {
            self.next = n + self.every;
            true
        } else {
            n == self.last
        }
    }
}

/// Steps `run` from `t0` to `stop` (`n_steps` base steps of `h`), recording
/// `recorded` every `record_every` steps and at the last.
#[allow(clippy::too_many_arguments)]
pub(super) fn simulate(
    run: &mut Run,
    system: &SystemSpec,
    opts: &RunOptions,
    shared: &Shared,
    recorded: &[usize],
    t0: f64,
    h: f64,
    stop: f64,
    n_steps: u64,
    record_every: u64,
    mut pacer: Option<&mut Pacer>,
) -> Result<(), MasterError> {
    // Initialization: experiment, parameters and start values, then the
    // connections in dependency order inside Initialization mode.
    for c in &mut run.components {
        c.setup_experiment(opts.tolerance, t0, stop)?;
    }
    for spec in &system.components {
        let ci = run
            .components
            .iter()
            .position(|c| c.name == spec.name)
            .expect("instantiated in order");
        for (name, value) in &spec.parameters {
            let v = run.components[ci].variable(name)?.clone();
            run.components[ci].set_text(&v, &value.value, t0)?;
        }
    }
    for a in &opts.sets {
        let ci = run
            .components
            .iter()
            .position(|c| c.name == a.component)
            .ok_or_else(|| {
                MasterError::system(format!(
                    "--set {}.{}: no component '{}'",
                    a.component, a.variable, a.component
                ))
            })?;
        let v = run.components[ci].variable(&a.variable)?.clone();
        run.components[ci].set_text(&v, &a.value, t0)?;
    }
    for c in &mut run.components {
        c.enter_initialization_mode(t0)?;
    }
    let init_ops = run.plan.init_ops.clone();
    for op in &init_ops {
        run.execute(op, t0)?;
    }
    for c in &mut run.components {
        c.exit_initialization_mode(t0)?;
    }
    for op in init_ops.iter().filter(|op| matches!(op, Op::Get { .. })) {
        run.execute(op, t0)?;
    }

    let step_ops: Vec<StepOp> = run.plan.step_ops.iter().map(StepOp::new).collect();
    let after_step: Vec<Vec<StepOp>> = run
        .plan
        .outputs_of
        .iter()
        .map(|ops| ops.iter().map(StepOp::new).collect())
        .collect();
    let mut values = vec![
        0.0;
        step_ops
            .iter()
            .chain(after_step.iter().flatten())
            .map(StepOp::len)
            .max()
            .unwrap_or(0)
    ];
    let factors: Vec<u64> = run.components.iter().map(|c| c.step_factor).collect();
    let multi_rate = factors.iter().any(|m| *m != 1);
    // Single-rate: every step, each component's step then its outputs.
    let steps: Vec<StepOp> = (0..factors.len())
        .flat_map(|comp| {
            let step = StepOp {
                comp,
                after: false,
                kind: StepKind::DoStep { hc: h },
            };
            let reads = after_step[comp].iter().cloned().map(|mut op| {
                op.after = true;
                op
            });
            std::iter::once(step).chain(reads)
        })
        .collect();
    let mut progress = Progress::new(opts.progress, n_steps);
    // Which components are at a communication point of theirs (n a multiple
    // of their step factor), kept by counters: a u64 division per operation
    // and step cost more than the master's other work on small models.
    let mut next_due = vec![0u64; factors.len()];
    let mut due = vec![true; factors.len()];
    let mut schedule = RowSchedule {
        next: 0,
        every: record_every,
        last: n_steps,
    };
    let mut rows = shared.rows();
    // A paced run's clock starts at its first communication point.
    if let Some(p) = pacer.as_deref_mut() {
        p.restart();
    }
    // Before each point: wait until it is due; after each step: its lateness.
    let wait = |pacer: &Option<&mut Pacer>, n: u64| {
        if let Some(p) = pacer {
            p.wait(n);
        }
    };
    let finished = |pacer: &mut Option<&mut Pacer>, n: u64| match pacer {
        Some(p) => p.finished(n).map_err(|m| m.error(t0, h)),
        None => Ok(()),
    };
    if !multi_rate && run.components.iter().all(Component::is_plain) {
        // Single-rate and plain: the same operations in their hot form.
        let (hot_points, hot_steps) = (Hot::compile(&step_ops), Hot::compile(&steps));
        for n in 0..=n_steps {
            let t = t0 + n as f64 * h;
            wait(&pacer, n);
            run.hot_ops(&hot_points, &step_ops, &mut values, t, t)?;
            if schedule.due(n) {
                rows.row(t, &run.published, recorded)?;
            }
            if n == n_steps {
                break;
            }
            run.hot_ops(&hot_steps, &steps, &mut values, t, t + h)?;
            shared.set_steps(n + 1);
            finished(&mut pacer, n)?;
            progress.tick(n);
        }
    } else if !multi_rate {
        // Single-rate: every operation at every step, no test of which are due.
        for n in 0..=n_steps {
            let t = t0 + n as f64 * h;
            wait(&pacer, n);
            for op in &step_ops {
                run.step_op(op, &mut values, t, t)?;
            }
            if schedule.due(n) {
                rows.row(t, &run.published, recorded)?;
            }
            if n == n_steps {
                break;
            }
            let t_end = t + h;
            for op in &steps {
                run.step_op(op, &mut values, t, t_end)?;
            }
            shared.set_steps(n + 1);
            finished(&mut pacer, n)?;
            progress.tick(n);
        }
    } else {
        for n in 0..=n_steps {
            let t = t0 + n as f64 * h;
            wait(&pacer, n);
            for ((d, next), &m) in due.iter_mut().zip(&mut next_due).zip(&factors) {
                *d = n == *next;
                if *d {
                    *next = n + m;
                }
            }
            run.release(n);
            for op in &step_ops {
                if due[op.comp] {
                    run.step_op(op, &mut values, t, t)?;
                }
            }
            if schedule.due(n) {
                rows.row(t, &run.published, recorded)?;
            }
            if n == n_steps {
                break;
            }
            for (ci, &m) in factors.iter().enumerate() {
                if due[ci] && n + m <= n_steps {
                    let hc = m as f64 * h;
                    run.components[ci].do_step(t, hc)?;
                    if m == 1 {
                        for op in &after_step[ci] {
                            run.step_op(op, &mut values, t + hc, t + hc)?;
                        }
                    } else {
                        run.hold_after_step(ci, n + m, t + hc)?;
                    }
                }
            }
            shared.set_steps(n + 1);
            finished(&mut pacer, n)?;
            progress.tick(n);
        }
    }
    progress.finish();
    for c in &mut run.components {
        c.terminate(stop)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn consecutive_slots_are_a_run_others_are_scattered() {
        assert!(matches!(Slots::new(&[7]), Slots::Run(7)));
        assert!(matches!(Slots::new(&[3, 4, 5, 6]), Slots::Run(3)));
        let run = |at, slot, len| SlotRun { at, slot, len };
        for (slots, runs) in [
            (&[3, 5][..], vec![run(0, 3, 1), run(1, 5, 1)]),
            (&[4, 3], vec![run(0, 4, 1), run(1, 3, 1)]),
            (&[1, 2, 2], vec![run(0, 1, 2), run(2, 2, 1)]),
            (
                &[7, 8, 9, 2, 3, 20],
                vec![run(0, 7, 3), run(3, 2, 2), run(5, 20, 1)],
            ),
        ] {
            match Slots::new(slots) {
                Slots::Scattered(s) => assert_eq!(&*s, &runs[..], "{slots:?}"),
                Slots::Run(_) => panic!("{slots:?} is not a run"),
            }
        }
        assert!(matches!(Slots::new(&[]), Slots::Scattered(s) if s.is_empty()));
    }
}
