//! A component: an FMU unpacked ([`crate::unpack`]) and imported by the fmi
//! crate, and one Co-Simulation instance of it, or a device in its place
//! ([`crate::device`]). Every FMI call goes through [`Component::call`],
//! which names the component, the call and the simulation time when it
//! fails, adds what the FMU logged, and, when profiling, times it.

use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;
use std::time::{Duration, Instant};

use armc_fmi2_xml::{ModelDescription, ScalarVariable, VarType};
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;

use crate::device::{Device, DeviceReport};
use crate::error::MasterError;
use crate::fmu_log;
use crate::isolate::{Failure, Fault, Host, Op, Values};
use crate::ssp::DeviceSpec;
use crate::watchdog::Watch;

/// An unpacked FMU and its model description (or a device's connectors as
/// one, [`crate::device::description`]).
#[derive(Debug)]
pub struct LoadedFmu {
    /// The fmi crate's import; it owns the unpacked directory, so it must
    /// outlive every instance (NOTES section 3). Its model description holds
    /// only what it instantiates from (see `import_header`): read `md`.
    /// None for a device.
    pub import: Option<Fmi2Import>,
    /// The description, read without our layer's conventions.
    pub md: ModelDescription,
    /// The `.fmu` file.
    pub path: PathBuf,
    /// Indices of `md.variables`, sorted by name (a search by name is a
    /// binary search: a system looks up hundreds among thousands).
    by_name: Vec<usize>,
}

impl LoadedFmu {
    /// An FMU's description only (its instances are hosted apart,
    /// [`crate::isolate`]).
    pub fn described(path: &Path, component: &str) -> Result<LoadedFmu, MasterError> {
        let md = crate::ssp::read_description(path)
            .map_err(|e| MasterError::component(component, e.message))?;
        Ok(LoadedFmu::of(None, md, path.to_owned()))
    }

    /// A device's connectors, as the variables of a description.
    pub fn device(name: &str, spec: &DeviceSpec) -> LoadedFmu {
        LoadedFmu::of(
            None,
            crate::device::description(name, spec),
            format!("udp://{}", spec.address).into(),
        )
    }

    fn of(import: Option<Fmi2Import>, md: ModelDescription, path: PathBuf) -> LoadedFmu {
        let mut by_name: Vec<usize> = (0..md.variables.len()).collect();
        by_name.sort_by(|a, b| md.variables[*a].name.cmp(&md.variables[*b].name));
        LoadedFmu {
            import,
            md,
            path,
            by_name,
        }
    }

    /// The variable named `name` (the first in document order, as
    /// [`ModelDescription::variable`]: the sort is stable).
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        let k = self
            .by_name
            .partition_point(|&i| self.md.variables[i].name.as_str() < name);
        self.by_name
            .get(k)
            .map(|&i| &self.md.variables[i])
            .filter(|v| v.name == name)
    }
}

/// Unpacks and reads the FMU at `path`.
pub fn load_fmu(path: &Path, component: &str) -> Result<LoadedFmu, MasterError> {
    if !path.is_file() {
        return Err(MasterError::component(
            component,
            format!("FMU {} does not exist", path.display()),
        ));
    }
    let fail =
        |e: String| MasterError::component(component, format!("FMU {}: {e}", path.display()));
    let unpacked = crate::unpack::unpack(path).map_err(|e| fail(format!("cannot unpack: {e}")))?;
    let md = ModelDescription::parse_fmi(&unpacked.model_description)
        .map_err(|e| fail(format!("modelDescription.xml: {e}")))?;
    let import = Fmi2Import::new(unpacked.dir, &import_header(&md))
        .map_err(|e| fail(format!("cannot load: {e}")))?;
    Ok(LoadedFmu::of(Some(import), md, path.to_owned()))
}

/// The part of a description the fmi crate's import reads: it instantiates
/// from the GUID and the Co-Simulation model identifier alone (its instance
/// reads nothing else), so it is given those, and the variables are parsed
/// once, by [`ModelDescription::parse_fmi`] (the crate's own parse of the
/// default run's five descriptions cost as much as ours).
fn import_header(md: &ModelDescription) -> String {
    use armc_fmi2_xml::escape;
    format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\">\
         <CoSimulation modelIdentifier=\"{}\"/></fmiModelDescription>",
        escape(&md.model_name),
        escape(&md.guid),
        escape(&md.model_identifier)
    )
}

/// Time spent inside one component's FMI calls.
#[derive(Clone, Copy, Debug, Default)]
pub struct Profile {
    /// Total time in FMI calls.
    pub time: Duration,
    /// Number of FMI calls.
    pub calls: u64,
}

/// One instance in a system.
pub struct Component {
    /// The component name of the system.
    pub name: String,
    /// The instance name given to the FMU (unique in the process).
    pub instance_name: String,
    // Declared before `fmu`: fields drop in order, so the instance is freed
    // before the import deletes its unpacked directory.
    inst: Inner,
    /// The FMU.
    pub fmu: Rc<LoadedFmu>,
    /// Communicates every `step_factor` base steps.
    pub step_factor: u64,
    /// Time in FMI calls, when profiling ([`Component::profile`]).
    profile: Option<Profile>,
    /// The FMU returned fmi2Fatal: FMI 2.0 allows no further call to any of
    /// its instances, `fmi2FreeInstance` included (see [`Component::abandon`]).
    pub fatal: bool,
    /// Marks each call for a per-call time limit, with the component's index.
    watch: Option<(Arc<Watch>, usize)>,
    /// Integer and Boolean values on their way (no allocation per call).
    ints: Vec<i32>,
    /// Neither watched nor profiled: a call is the call and its status (one
    /// flag for the stepping loop to test instead of two options).
    plain: bool,
}

/// What a component runs: an FMU's instance or a device. The instance stays
/// inline (the stepping loop calls it with no pointer to follow; there is
/// one per component), the device is boxed.
#[allow(clippy::large_enum_variant)]
enum Inner {
    Fmu(InstanceCS),
    Device(Box<Device>),
    Isolated(Box<Host>),
}

impl Component {
    /// Connects the device of `spec` as component `name`.
    pub fn device(
        name: &str,
        spec: &DeviceSpec,
        fmu: Rc<LoadedFmu>,
        step_factor: u64,
    ) -> Result<Component, MasterError> {
        let d = Device::connect(spec).map_err(|e| MasterError::component(name, e))?;
        Ok(Component::apart(
            name,
            name,
            Inner::Device(Box::new(d)),
            fmu,
            step_factor,
        ))
    }

    /// A component that is not an FMU's instance in this process: neither
    /// plain, watched nor profiled.
    fn apart(
        name: &str,
        instance_name: &str,
        inst: Inner,
        fmu: Rc<LoadedFmu>,
        step_factor: u64,
    ) -> Component {
        Component {
            name: name.to_owned(),
            instance_name: instance_name.to_owned(),
            inst,
            fmu,
            step_factor,
            profile: None,
            fatal: false,
            watch: None,
            ints: Vec::new(),
            plain: false,
        }
    }

    /// Hosts an instance of `fmu` in a child process of `program` (`armc
    /// host-fmu`), each call waiting at most `limit`.
    pub fn isolated(
        name: &str,
        instance_name: &str,
        fmu: Rc<LoadedFmu>,
        step_factor: u64,
        program: &Path,
        limit: Option<Duration>,
    ) -> Result<Component, MasterError> {
        let host = Host::start(program, &fmu.path, instance_name, limit)
            .map_err(|e| MasterError::fmi(name, "fmi2Instantiate", 0.0, e))?;
        Ok(Component::apart(
            name,
            instance_name,
            Inner::Isolated(Box::new(host)),
            fmu,
            step_factor,
        ))
    }

    /// A device's exchanges so far (None for an FMU).
    pub fn device_report(&self) -> Option<DeviceReport> {
        match &self.inst {
            Inner::Device(d) => Some(d.report()),
            _ => None,
        }
    }

    /// Forwards `op` to an isolated instance; None if the instance is not
    /// isolated.
    fn forward(
        &mut self,
        op: Op,
        t: f64,
        h: f64,
        vrs: &[u32],
        values: Values<'_>,
    ) -> Option<Result<(), MasterError>> {
        let Inner::Isolated(host) = &mut self.inst else {
            return None;
        };
        let r = host.call(op, t, h, vrs, values);
        Some(r.map_err(|f| self.isolated_failed(f)))
    }

    /// The error of an isolated instance's failed call.
    #[cold]
    fn isolated_failed(&mut self, f: Fault) -> MasterError {
        let (call, t) = (f.op.function(), f.t);
        match f.failure {
            Failure::Fmi(e, said) => self.failed_said(call, t, e, &said),
            Failure::Died(why) => MasterError::fmi(
                &self.name,
                call,
                t,
                format!(
                    "the FMU's process {why} (hosted apart by --isolate: the master and the \
                     other components are unharmed)"
                ),
            ),
            Failure::Hung(d) => MasterError::fmi(
                &self.name,
                call,
                t,
                format!(
                    "did not return within {} s (--call-time-limit); its process was killed",
                    d.as_secs_f64()
                ),
            ),
        }
    }

    /// Instantiates `fmu` as component `name`.
    pub fn new(
        name: &str,
        instance_name: &str,
        fmu: Rc<LoadedFmu>,
        step_factor: u64,
        profile: bool,
    ) -> Result<Component, MasterError> {
        let import = fmu.import.as_ref().ok_or_else(|| {
            MasterError::component(name, "a device is connected, not instantiated")
        })?;
        let inst = import
            .instantiate_cs(instance_name, false, true)
            .map_err(|e| {
                let said = fmu_log::take(instance_name);
                MasterError::fmi(
                    name,
                    "fmi2Instantiate",
                    0.0,
                    with_log(&e.to_string(), &said),
                )
            })?;
        Ok(Component {
            name: name.to_owned(),
            instance_name: instance_name.to_owned(),
            inst: Inner::Fmu(inst),
            fmu,
            step_factor,
            profile: profile.then(Profile::default),
            fatal: false,
            watch: None,
            ints: Vec::new(),
            plain: !profile,
        })
    }

    /// Time in FMI calls so far, when profiling.
    pub fn profile(&self) -> Option<Profile> {
        self.profile
    }

    /// Marks every call of this component, the `index`-th of its system, on
    /// `watch` (a device and an isolated instance have their own timeouts).
    pub fn set_watch(&mut self, watch: Arc<Watch>, index: usize) {
        if matches!(self.inst, Inner::Fmu(_)) {
            self.watch = Some((watch, index));
            self.plain = false;
        }
    }

    /// Drops the component without calling its FMU again: the instance is not
    /// freed and the unpacked FMU stays loaded (after fmi2Fatal, or a call
    /// that never returned).
    pub fn abandon(mut self) {
        // A hosted instance's process is ended instead.
        if let Inner::Isolated(h) = &mut self.inst {
            h.kill();
        }
        std::mem::forget(self);
    }

    /// Runs one FMI call; a failure names the component, `call` and `t`.
    #[inline(always)]
    pub fn call<T>(
        &mut self,
        call: &'static str,
        t: f64,
        f: impl FnOnce(&mut InstanceCS) -> Result<T, Fmi2Error>,
    ) -> Result<T, MasterError> {
        let Inner::Fmu(inst) = &mut self.inst else {
            return Err(MasterError::fmi(
                &self.name,
                call,
                t,
                "a device or an isolated instance takes no direct FMI call",
            ));
        };
        if self.plain {
            // The stepping loop's path: the call and its status, nothing else.
            return match f(inst) {
                Ok(v) => Ok(v),
                Err(e) => Err(self.failed(call, t, e)),
            };
        }
        if let Some((w, i)) = &self.watch {
            w.enter(*i, call, t);
        }
        let start = self.profile.map(|_| Instant::now());
        let r = f(inst);
        if let (Some(p), Some(s)) = (self.profile.as_mut(), start) {
            p.time += s.elapsed();
            p.calls += 1;
        }
        if let Some((w, _)) = &self.watch {
            w.leave();
        }
        r.map_err(|e| self.failed(call, t, e))
    }

    /// An FMU neither watched nor profiled: the stepping loop may call
    /// [`Component::instance`] directly.
    pub(crate) fn is_plain(&self) -> bool {
        self.plain
    }

    /// The instance, for the stepping loop's plain path (see
    /// [`Component::is_plain`]); it names a failure with [`Component::failed`].
    #[inline(always)]
    pub(crate) fn instance(&mut self) -> &mut InstanceCS {
        match &mut self.inst {
            Inner::Fmu(i) => i,
            _ => unreachable!("only an FMU's instance is plain"),
        }
    }

    /// A device's failure in `call` at `t`.
    fn device_failed(&self, call: &str, t: f64, e: String) -> MasterError {
        MasterError::fmi(
            &self.name,
            call,
            t,
            format!("device {}: {e}", self.fmu.path.display()),
        )
    }

    /// `fmi2SetupExperiment` (nothing for a device).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        t0: f64,
        stop: f64,
    ) -> Result<(), MasterError> {
        if matches!(self.inst, Inner::Device(_)) {
            return Ok(());
        }
        let p = [tolerance.unwrap_or(f64::NAN), stop];
        if let Some(r) = self.forward(Op::Setup, t0, 0.0, &[], Values::Real(&p)) {
            return r;
        }
        self.call("fmi2SetupExperiment", t0, |i| {
            i.setup_experiment(tolerance, t0, Some(stop)).map(drop)
        })
    }

    /// `fmi2EnterInitializationMode`; a device starts its run here (a step
    /// of 0 at `t0`, which returns its initial outputs).
    pub fn enter_initialization_mode(&mut self, t0: f64) -> Result<(), MasterError> {
        if let Inner::Device(d) = &mut self.inst {
            return d
                .exchange(t0, 0.0)
                .map_err(|e| self.device_failed("start of the run (step 0)", t0, e));
        }
        self.bare(Op::EnterInit, t0, |i| {
            Common::enter_initialization_mode(i).map(drop)
        })
    }

    /// A call without arguments but the time: forwarded to an isolated
    /// instance as `op`, else `f` on the instance.
    fn bare(
        &mut self,
        op: Op,
        t: f64,
        f: impl FnOnce(&mut InstanceCS) -> Result<(), Fmi2Error>,
    ) -> Result<(), MasterError> {
        if let Some(r) = self.forward(op, t, 0.0, &[], Values::None) {
            return r;
        }
        self.call(op.function(), t, f)
    }

    /// `fmi2ExitInitializationMode` (nothing for a device).
    pub fn exit_initialization_mode(&mut self, t0: f64) -> Result<(), MasterError> {
        if matches!(self.inst, Inner::Device(_)) {
            return Ok(());
        }
        self.bare(Op::ExitInit, t0, |i| {
            Common::exit_initialization_mode(i).map(drop)
        })
    }

    /// The error of a failed `call` at `t`, with what the FMU logged.
    #[cold]
    #[inline(never)]
    pub(crate) fn failed(&mut self, call: &'static str, t: f64, e: Fmi2Error) -> MasterError {
        let said = fmu_log::take(&self.instance_name);
        self.failed_said(call, t, e, &said)
    }

    /// The error of a failed `call` at `t`, with what the FMU logged (`said`).
    fn failed_said(
        &mut self,
        call: &'static str,
        t: f64,
        e: Fmi2Error,
        said: &[String],
    ) -> MasterError {
        let status = match e {
            Fmi2Error::Discard => {
                "returned fmi2Discard (this master takes fixed steps and cannot retry one)"
                    .to_owned()
            }
            Fmi2Error::Error => "returned fmi2Error".to_owned(),
            Fmi2Error::Fatal => {
                self.fatal = true;
                "returned fmi2Fatal (FMI 2.0 allows no further call to any instance of \
                 this FMU: they are abandoned, not freed)"
                    .to_owned()
            }
            other => format!("returned {other}"),
        };
        MasterError::fmi(&self.name, call, t, with_log(&status, said))
    }

    /// The variable `name`, or an error listing what there is.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, MasterError> {
        self.fmu.variable(name).ok_or_else(|| {
            let mut names: Vec<&str> = self
                .fmu
                .md
                .variables
                .iter()
                .map(|v| v.name.as_str())
                .collect();
            names.truncate(40);
            MasterError::component(
                &self.name,
                format!(
                    "FMU {} has no variable '{name}' (it has: {})",
                    self.fmu.md.model_name,
                    names.join(", ")
                ),
            )
        })
    }

    /// Sets variable `v` from `text`, parsed as its type.
    pub fn set_text(&mut self, v: &ScalarVariable, text: &str, t: f64) -> Result<(), MasterError> {
        let bad = |what: &str| {
            MasterError::component(
                &self.name,
                format!(
                    "value '{text}' for {} '{}' is not {what}",
                    v.var_type.name(),
                    v.name
                ),
            )
        };
        let vr = [v.value_reference];
        match v.var_type {
            VarType::Real => {
                let x: f64 = text.trim().parse().map_err(|_| bad("a number"))?;
                self.set_reals(&vr, &[x], t)
            }
            VarType::Integer => {
                let x: i32 = text.trim().parse().map_err(|_| bad("a 32-bit integer"))?;
                self.set_values(VarType::Integer, &vr, &[f64::from(x)], t)
            }
            VarType::Boolean => {
                let x = match text.trim() {
                    "true" | "1" => 1.0,
                    "false" | "0" => 0.0,
                    _ => return Err(bad("true, false, 1 or 0")),
                };
                self.set_values(VarType::Boolean, &vr, &[x], t)
            }
            VarType::String => {
                let s = std::ffi::CString::new(text).map_err(|_| bad("a string without NUL"))?;
                if let Some(r) = self.forward(Op::SetString, t, 0.0, &vr, Values::Str(&[text])) {
                    return r;
                }
                self.call("fmi2SetString", t, |i| i.set_string(&vr, &[s]))
            }
        }
    }

    /// Sets Real inputs (the stepping loop's most frequent call). Unwatched
    /// and unprofiled, the FMU is called with no closure in between.
    #[inline(always)]
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64], t: f64) -> Result<(), MasterError> {
        if let Inner::Device(d) = &mut self.inst {
            return d
                .set(vrs, values)
                .map_err(|e| self.device_failed("set inputs", t, e));
        }
        if let Some(r) = self.forward(Op::SetReal, t, 0.0, vrs, Values::Real(values)) {
            return r;
        }
        if !self.plain {
            return self.call("fmi2SetReal", t, |i| i.set_real(vrs, values).map(drop));
        }
        match self.instance().set_real(vrs, values) {
            Ok(_) => Ok(()),
            Err(e) => Err(self.failed("fmi2SetReal", t, e)),
        }
    }

    /// Gets Real outputs into `out` (same length as `vrs`).
    #[inline(always)]
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64], t: f64) -> Result<(), MasterError> {
        if let Inner::Device(d) = &self.inst {
            return d
                .get(vrs, out)
                .map_err(|e| self.device_failed("get outputs", t, e));
        }
        if let Some(r) = self.forward(Op::GetReal, t, 0.0, vrs, Values::None) {
            if let Inner::Isolated(h) = &self.inst
                && r.is_ok()
            {
                out.copy_from_slice(&h.reals);
            }
            return r;
        }
        if !self.plain {
            return self.call("fmi2GetReal", t, |i| i.get_real(vrs, out).map(drop));
        }
        match self.instance().get_real(vrs, out) {
            Ok(_) => Ok(()),
            Err(e) => Err(self.failed("fmi2GetReal", t, e)),
        }
    }

    /// Steps from `t` by `h`.
    #[inline(always)]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), MasterError> {
        if let Inner::Device(d) = &mut self.inst {
            return d
                .exchange(t, h)
                .map_err(|e| self.device_failed("step", t, e));
        }
        if let Some(r) = self.forward(Op::DoStep, t, h, &[], Values::None) {
            return r;
        }
        if !self.plain {
            return self.call("fmi2DoStep", t, |i| i.do_step(t, h, true).map(drop));
        }
        match self.instance().do_step(t, h, true) {
            Ok(_) => Ok(()),
            Err(e) => Err(self.failed("fmi2DoStep", t, e)),
        }
    }

    /// Sets values of one type, converting from the master's f64 signals.
    pub fn set_values(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        values: &[f64],
        t: f64,
    ) -> Result<(), MasterError> {
        match ty {
            VarType::Real => self.set_reals(vrs, values, t),
            VarType::Integer | VarType::Boolean => {
                let mut v = std::mem::take(&mut self.ints);
                v.clear();
                v.extend(values.iter().map(|x| to_fmi_int(ty, *x)));
                let op = if ty == VarType::Integer {
                    Op::SetInteger
                } else {
                    Op::SetBoolean
                };
                if let Some(r) = self.forward(op, t, 0.0, vrs, Values::Int(&v)) {
                    self.ints = v;
                    return r;
                }
                let r = if ty == VarType::Integer {
                    self.call("fmi2SetInteger", t, |i| i.set_integer(vrs, &v).map(drop))
                } else {
                    self.call("fmi2SetBoolean", t, |i| i.set_boolean(vrs, &v).map(drop))
                };
                self.ints = v;
                r
            }
            VarType::String => Err(MasterError::component(
                &self.name,
                "String signals cannot be connected",
            )),
        }
    }

    /// Gets values of one type as f64 into `out` (same length as `vrs`).
    pub fn get_values(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        out: &mut [f64],
        t: f64,
    ) -> Result<(), MasterError> {
        match ty {
            VarType::Real => self.get_reals(vrs, out, t),
            VarType::Integer | VarType::Boolean => {
                let mut v = std::mem::take(&mut self.ints);
                v.clear();
                v.resize(vrs.len(), 0);
                let op = if ty == VarType::Integer {
                    Op::GetInteger
                } else {
                    Op::GetBoolean
                };
                if let Some(r) = self.forward(op, t, 0.0, vrs, Values::None) {
                    if let Inner::Isolated(h) = &self.inst
                        && r.is_ok()
                    {
                        v.copy_from_slice(&h.ints);
                    }
                    out.iter_mut().zip(&v).for_each(|(o, x)| *o = f64::from(*x));
                    self.ints = v;
                    return r;
                }
                let r = if ty == VarType::Integer {
                    self.call("fmi2GetInteger", t, |i| {
                        i.get_integer(vrs, &mut v).map(drop)
                    })
                } else {
                    self.call("fmi2GetBoolean", t, |i| {
                        i.get_boolean(vrs, &mut v).map(drop)
                    })
                };
                out.iter_mut().zip(&v).for_each(|(o, x)| *o = f64::from(*x));
                self.ints = v;
                r
            }
            VarType::String => Err(MasterError::component(
                &self.name,
                "String signals cannot be recorded",
            )),
        }
    }

    /// Terminates the instance (at the end of a run).
    pub fn terminate(&mut self, t: f64) -> Result<(), MasterError> {
        if let Inner::Device(d) = &mut self.inst {
            d.end(t);
            return Ok(());
        }
        self.bare(Op::Terminate, t, |i| Common::terminate(i).map(drop))
    }
}

/// A master signal (f64) as an FMI Integer (truncated) or Boolean (nonzero
/// is true).
#[inline(always)]
pub(crate) fn to_fmi_int(ty: VarType, v: f64) -> i32 {
    if ty == VarType::Integer {
        v as i32
    } else {
        i32::from(v != 0.0)
    }
}

fn with_log(status: &str, said: &[String]) -> String {
    if said.is_empty() {
        status.to_owned()
    } else {
        format!("{status}; the FMU said: {}", said.join(" | "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_import_header_gives_the_fmi_crate_what_it_instantiates_from() {
        // A description whose names need escaping: the fmi crate's schema
        // parse of the header gives back exactly the GUID and identifier.
        let md = ModelDescription::parse_fmi(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="a &amp; &lt;b&gt;" guid="{&quot;x&quot;}">
                 <CoSimulation modelIdentifier="M_1" canHandleVariableCommunicationStepSize="true"/>
                 <ModelVariables>
                   <ScalarVariable name="y" valueReference="0" causality="output"><Real/></ScalarVariable>
                 </ModelVariables>
                 <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
               </fmiModelDescription>"#,
        )
        .unwrap();
        let header = import_header(&md);
        let schema: fmi::schema::fmi2::Fmi2ModelDescription = header.parse().unwrap();
        assert_eq!(schema.guid, "{\"x\"}");
        assert_eq!(schema.model_name, "a & <b>");
        assert_eq!(
            schema.co_simulation.map(|c| c.model_identifier).as_deref(),
            Some("M_1")
        );
    }
}
