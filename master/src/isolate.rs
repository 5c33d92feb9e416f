//! `armc run --isolate`: each FMU instance hosted in a child process
//! (`armc host-fmu`), its FMI calls forwarded through the child's stdin and
//! stdout. An FMU that segfaults, aborts, calls exit() or hangs (past
//! `--call-time-limit`) takes only its child with it: the master reports the
//! component, the call and the simulation time, keeps the results so far and
//! shuts the other children down.
//!
//! A request is `[op u8][t f64][h f64][count u32]` and its payload (value
//! references as u32, then the values: f64 for Reals, i32 for Integers and
//! Booleans, length-prefixed UTF-8 for Strings); a reply is
//! `[status u8][count u32]`, the values got, and what the FMU logged (a
//! length-prefixed UTF-8 text, lines joined by newlines). Little-endian, in
//! order. A set (`fmi2Set*`) is sent with its op's high bit set, and the
//! master does not wait for its reply (flagged the same way): it reads it
//! before the reply of the next call that waits (a step, a get). A set's
//! failure is reported with the set's own name and time, and a process that
//! dies in a set is known by the set's missing reply. A set thus costs no
//! round trip.

use std::io::{Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::{Duration, Instant};

use fmi::fmi2::Fmi2Error;

/// What a request asks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Op {
    /// `fmi2SetupExperiment`: payload tolerance (NaN: none) and stop time.
    Setup = 1,
    /// `fmi2EnterInitializationMode`.
    EnterInit = 2,
    /// `fmi2ExitInitializationMode`.
    ExitInit = 3,
    /// `fmi2SetReal`.
    SetReal = 4,
    /// `fmi2GetReal`.
    GetReal = 5,
    /// `fmi2SetInteger`.
    SetInteger = 6,
    /// `fmi2GetInteger`.
    GetInteger = 7,
    /// `fmi2SetBoolean`.
    SetBoolean = 8,
    /// `fmi2GetBoolean`.
    GetBoolean = 9,
    /// `fmi2SetString`.
    SetString = 10,
    /// `fmi2DoStep` from `t` by `h`.
    DoStep = 11,
    /// `fmi2Terminate`.
    Terminate = 12,
    /// `fmi2FreeInstance`, then the child exits.
    Free = 13,
}

impl Op {
    /// The FMI function it forwards.
    pub fn function(self) -> &'static str {
        match self {
            Op::Setup => "fmi2SetupExperiment",
            Op::EnterInit => "fmi2EnterInitializationMode",
            Op::ExitInit => "fmi2ExitInitializationMode",
            Op::SetReal => "fmi2SetReal",
            Op::GetReal => "fmi2GetReal",
            Op::SetInteger => "fmi2SetInteger",
            Op::GetInteger => "fmi2GetInteger",
            Op::SetBoolean => "fmi2SetBoolean",
            Op::GetBoolean => "fmi2GetBoolean",
            Op::SetString => "fmi2SetString",
            Op::DoStep => "fmi2DoStep",
            Op::Terminate => "fmi2Terminate",
            Op::Free => "fmi2FreeInstance",
        }
    }

    /// A set: sent without waiting for a reply.
    fn deferred(self) -> bool {
        matches!(
            self,
            Op::SetReal | Op::SetInteger | Op::SetBoolean | Op::SetString
        )
    }

    fn from_u8(b: u8) -> Option<Op> {
        use Op::*;
        [
            Setup, EnterInit, ExitInit, SetReal, GetReal, SetInteger, GetInteger, SetBoolean,
            GetBoolean, SetString, DoStep, Terminate, Free,
        ]
        .into_iter()
        .find(|o| *o as u8 == b)
    }
}

/// A reply's status: fmi2OK, or how the call failed.
const OK: u8 = 0;
const DISCARD: u8 = 1;
const ERROR: u8 = 2;
const FATAL: u8 = 3;
/// On a request: a set that wants no reply; on a reply: the failure of one.
const DEFER: u8 = 0x80;

fn status_of(e: &Fmi2Error) -> u8 {
    match e {
        Fmi2Error::Discard => DISCARD,
        Fmi2Error::Fatal => FATAL,
        _ => ERROR,
    }
}

/// A forwarded call that failed: which (a set's failure surfaces at the next
/// call that waits), at what time, and how.
#[derive(Debug)]
pub struct Fault {
    /// The call.
    pub op: Op,
    /// Its simulation time.
    pub t: f64,
    /// How it failed.
    pub failure: Failure,
}

/// How a forwarded call failed.
#[derive(Debug)]
pub enum Failure {
    /// The FMU returned an error status; what it logged.
    Fmi(Fmi2Error, Vec<String>),
    /// The child process died, or its pipe broke: why, as the system says.
    Died(String),
    /// The call did not return within the limit; the child was killed.
    Hung(Duration),
}

/// The values a call sends or gets.
pub enum Values<'a> {
    /// No values.
    None,
    /// Reals.
    Real(&'a [f64]),
    /// Integers or Booleans.
    Int(&'a [i32]),
    /// Strings.
    Str(&'a [&'a str]),
}

/// One FMU instance in a child process.
pub struct Host {
    child: Child,
    to: ChildStdin,
    from: ChildStdout,
    limit: Option<Duration>,
    buf: Vec<u8>,
    reply: Vec<u8>,
    /// The values of the last get.
    pub reals: Vec<f64>,
    /// The Integers or Booleans of the last get.
    pub ints: Vec<i32>,
    freed: bool,
    /// Sets sent, not yet confirmed by a later reply.
    pending: std::collections::VecDeque<(Op, f64)>,
    /// A set's failure was read: replies of the calls after it are still
    /// on their way, so the child is ended rather than called again.
    broken: bool,
}

impl Host {
    /// Starts `program host-fmu` for the FMU at `fmu`, instance `instance`;
    /// each call waits at most `limit` (None: as long as it takes).
    pub fn start(
        program: &Path,
        fmu: &Path,
        instance: &str,
        limit: Option<Duration>,
    ) -> Result<Host, String> {
        let mut child = Command::new(program)
            .arg("host-fmu")
            .arg(fmu)
            .arg(instance)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("cannot start {} host-fmu: {e}", program.display()))?;
        let to = child.stdin.take().expect("piped");
        let from = child.stdout.take().expect("piped");
        let mut h = Host {
            child,
            to,
            from,
            limit,
            buf: Vec::new(),
            reply: Vec::new(),
            reals: Vec::new(),
            ints: Vec::new(),
            freed: false,
            pending: std::collections::VecDeque::new(),
            broken: false,
        };
        // The child answers once it has instantiated: its first reply.
        match h.receive_reply(0).map(drop) {
            Ok(()) => Ok(h),
            Err(Failure::Fmi(_, said)) => Err(format!(
                "fmi2Instantiate failed in the child process: {}",
                said.join(" | ")
            )),
            Err(Failure::Died(why)) => Err(format!("the child process {why}")),
            Err(Failure::Hung(d)) => Err(format!(
                "the child process did not instantiate within {} s",
                d.as_secs_f64()
            )),
        }
    }

    /// Forwards one call.
    pub fn call(
        &mut self,
        op: Op,
        t: f64,
        h: f64,
        vrs: &[u32],
        values: Values<'_>,
    ) -> Result<(), Fault> {
        let defer = op.deferred();
        let b = &mut self.buf;
        b.clear();
        b.push(op as u8 | if defer { DEFER } else { 0 });
        b.extend_from_slice(&t.to_le_bytes());
        b.extend_from_slice(&h.to_le_bytes());
        b.extend_from_slice(&(vrs.len() as u32).to_le_bytes());
        vrs.iter()
            .for_each(|v| b.extend_from_slice(&v.to_le_bytes()));
        match values {
            Values::None => {}
            Values::Real(x) => x.iter().for_each(|v| b.extend_from_slice(&v.to_le_bytes())),
            Values::Int(x) => x.iter().for_each(|v| b.extend_from_slice(&v.to_le_bytes())),
            Values::Str(x) => x.iter().for_each(|s| {
                b.extend_from_slice(&(s.len() as u32).to_le_bytes());
                b.extend_from_slice(s.as_bytes());
            }),
        }
        let written = self
            .to
            .write_all(&self.buf)
            .and_then(|()| if defer { Ok(()) } else { self.to.flush() });
        if let Err(e) = written {
            let failure = self.died(&e.to_string());
            return Err(Fault { op, t, failure });
        }
        if defer {
            self.pending.push_back((op, t));
            return Ok(());
        }
        let got = match op {
            Op::GetReal => 8,
            Op::GetInteger | Op::GetBoolean => 4,
            _ => 0,
        };
        // The replies of the sets sent before it come first.
        while let Some(&(set, at)) = self.pending.front() {
            match self.receive_reply(0) {
                Ok(Some(None)) => {
                    self.pending.pop_front();
                }
                Ok(Some(Some(failure))) => {
                    self.broken = true;
                    return Err(Fault {
                        op: set,
                        t: at,
                        failure,
                    });
                }
                // A reply that is not a set's: the child is out of step.
                Ok(None) | Err(Failure::Fmi(..)) => {
                    self.broken = true;
                    return Err(Fault {
                        op: set,
                        t: at,
                        failure: Failure::Died("answered out of order".into()),
                    });
                }
                // It died (or hung) in that set.
                Err(failure) => {
                    return Err(Fault {
                        op: set,
                        t: at,
                        failure,
                    });
                }
            }
        }
        match self.receive_reply(got) {
            Ok(None) => {}
            Ok(Some(_)) => {
                self.broken = true;
                return Err(Fault {
                    op,
                    t,
                    failure: Failure::Died("answered out of order".into()),
                });
            }
            Err(failure) => return Err(Fault { op, t, failure }),
        }
        if op == Op::Free {
            self.freed = true;
            let _ = self.child.wait();
        }
        Ok(())
    }

    /// Reads one reply whose values are `width` bytes each: `Ok(None)` for a
    /// waiting call's fmi2OK, `Err` for its failure (or the process's);
    /// `Ok(Some(None))` for a set's fmi2OK, `Ok(Some(Some))` for its failure.
    #[allow(clippy::option_option)]
    fn receive_reply(&mut self, width: usize) -> Result<Option<Option<Failure>>, Failure> {
        let deadline = self.limit.map(|l| (Instant::now() + l, l));
        let mut head = [0u8; 5];
        self.read(&mut head, deadline)?;
        let n = u32::from_le_bytes([head[1], head[2], head[3], head[4]]) as usize;
        let mut values = std::mem::take(&mut self.reply);
        values.resize(n * width, 0);
        self.read(&mut values, deadline)?;
        let mut len = [0u8; 4];
        self.read(&mut len, deadline)?;
        let mut text = vec![0u8; u32::from_le_bytes(len) as usize];
        self.read(&mut text, deadline)?;
        if width == 8 {
            self.reals.clear();
            self.reals.extend(
                values
                    .chunks_exact(8)
                    .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))),
            );
        } else if width == 4 {
            self.ints.clear();
            self.ints.extend(
                values
                    .chunks_exact(4)
                    .map(|c| i32::from_le_bytes(c.try_into().expect("4 bytes"))),
            );
        }
        self.reply = values;
        let said: Vec<String> = String::from_utf8_lossy(&text)
            .lines()
            .map(str::to_owned)
            .collect();
        let set = head[0] & DEFER != 0;
        let failure = match head[0] & !DEFER {
            OK => return Ok(set.then_some(None)),
            DISCARD => Failure::Fmi(Fmi2Error::Discard, said),
            FATAL => Failure::Fmi(Fmi2Error::Fatal, said),
            _ => Failure::Fmi(Fmi2Error::Error, said),
        };
        if set {
            Ok(Some(Some(failure)))
        } else {
            Err(failure)
        }
    }

    /// Fills `buf` from the child, by `deadline` if there is one.
    fn read(
        &mut self,
        buf: &mut [u8],
        deadline: Option<(Instant, Duration)>,
    ) -> Result<(), Failure> {
        let mut at = 0;
        while at < buf.len() {
            if let Some((by, limit)) = deadline
                && !readable(&self.from, by)
            {
                let _ = self.child.kill();
                let _ = self.child.wait();
                return Err(Failure::Hung(limit));
            }
            match self.from.read(&mut buf[at..]) {
                Ok(0) => return Err(self.died("closed its output")),
                Ok(k) => at += k,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(self.died(&e.to_string())),
            }
        }
        Ok(())
    }

    /// What became of the child, after its pipe failed with `what`.
    fn died(&mut self, what: &str) -> Failure {
        // The pipe closes as the process ends: wait for its status.
        let status = self.child.wait();
        self.freed = true;
        Failure::Died(match status {
            Ok(s) => describe(s),
            Err(e) => format!("is gone ({what}; {e})"),
        })
    }
}

impl Host {
    /// Ends the child without another call (after fmi2Fatal: FMI 2.0 allows
    /// no further call, not even fmi2FreeInstance).
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        self.freed = true;
    }
}

impl Drop for Host {
    /// Frees the instance and lets the child exit; one that does not within
    /// a second is killed.
    fn drop(&mut self) {
        if self.freed {
            return;
        }
        if self.broken {
            self.kill();
            return;
        }
        self.limit = Some(Duration::from_secs(1));
        if self.call(Op::Free, 0.0, 0.0, &[], Values::None).is_err() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

/// How a child process ended, in words.
fn describe(s: std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(sig) = s.signal() {
            let name = match sig {
                libc_signals::SEGV => " (SIGSEGV: a segmentation fault)",
                libc_signals::ABRT => " (SIGABRT: abort())",
                libc_signals::KILL => " (SIGKILL)",
                libc_signals::BUS => " (SIGBUS)",
                libc_signals::FPE => " (SIGFPE)",
                libc_signals::ILL => " (SIGILL)",
                _ => "",
            };
            return format!("was killed by signal {sig}{name}");
        }
    }
    match s.code() {
        Some(c) => format!("exited with status {c} (the FMU called exit())"),
        None => format!("ended ({s})"),
    }
}

/// The POSIX signal numbers named in reports (the same on Linux and macOS
/// for these).
#[cfg(unix)]
mod libc_signals {
    pub const ILL: i32 = 4;
    pub const ABRT: i32 = 6;
    pub const BUS: i32 = 7;
    pub const FPE: i32 = 8;
    pub const KILL: i32 = 9;
    pub const SEGV: i32 = 11;
}

/// Whether `from` has something to read before `by`.
#[cfg(target_os = "linux")]
fn readable(from: &ChildStdout, by: Instant) -> bool {
    use std::os::fd::AsRawFd;
    loop {
        let left = by.saturating_duration_since(Instant::now());
        let mut p = libc::pollfd {
            fd: from.as_raw_fd(),
            events: libc::POLLIN,
            revents: 0,
        };
        let ms = left.as_millis().min(i32::MAX as u128) as i32;
        // SAFETY: one pollfd that lives across the call.
        let r = unsafe { libc::poll(&mut p, 1, ms) };
        if r > 0 {
            return true;
        }
        if r == 0 || left.is_zero() {
            return false;
        }
        // EINTR: poll again with what is left.
    }
}

/// Elsewhere the wait is as long as the call takes.
#[cfg(not(target_os = "linux"))]
fn readable(_from: &ChildStdout, _by: Instant) -> bool {
    true
}

/// `armc host-fmu FMU INSTANCE`: the child's side. Instantiates the FMU and
/// answers requests on stdin until `Free` or the end of its input; stdout
/// carries the replies only (what the FMU itself prints goes to stderr).
pub fn serve(fmu: &Path, instance: &str) -> Result<(), String> {
    use crate::component::{Component, load_fmu};
    use fmi::fmi2::instance::{CoSimulation, Common};

    #[cfg(target_os = "linux")]
    let mut out = protocol_stdout()?;
    #[cfg(not(target_os = "linux"))]
    let mut out = std::io::stdout().lock();
    let mut input = std::io::stdin().lock();
    crate::fmu_log::install(false);
    let mut reply = Vec::new();
    let mut send = |status: u8, n: usize, values: &[u8], said: &[String], out: &mut dyn Write| {
        reply.clear();
        reply.push(status);
        reply.extend_from_slice(&(n as u32).to_le_bytes());
        reply.extend_from_slice(values);
        let text = said.join("\n");
        reply.extend_from_slice(&(text.len() as u32).to_le_bytes());
        reply.extend_from_slice(text.as_bytes());
        out.write_all(&reply).and_then(|()| out.flush())
    };
    let started = load_fmu(fmu, instance)
        .and_then(|f| Component::new(instance, instance, std::rc::Rc::new(f), 1, false));
    let mut c = match started {
        Ok(c) => {
            send(OK, 0, &[], &[], &mut out).map_err(|e| e.to_string())?;
            c
        }
        Err(e) => {
            let _ = send(ERROR, 0, &[], &[e.to_string()], &mut out);
            return Err(e.to_string());
        }
    };
    let mut head = [0u8; 21];
    let (mut vrs, mut reals, mut ints, mut got) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    loop {
        if input.read_exact(&mut head).is_err() {
            return Ok(());
        }
        let defer = head[0] & DEFER != 0;
        let op =
            Op::from_u8(head[0] & !DEFER).ok_or_else(|| format!("unknown request {}", head[0]))?;
        let f = |i: usize| f64::from_le_bytes(head[i..i + 8].try_into().expect("8 bytes"));
        let (t, h) = (f(1), f(9));
        let n = u32::from_le_bytes(head[17..21].try_into().expect("4 bytes")) as usize;
        let mut take = |k: usize| -> Result<Vec<u8>, String> {
            let mut b = vec![0u8; k];
            input.read_exact(&mut b).map_err(|e| e.to_string())?;
            Ok(b)
        };
        vrs.clear();
        vrs.extend(
            take(4 * n)?
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes(c.try_into().expect("4 bytes"))),
        );
        let floats = |b: Vec<u8>| -> Vec<f64> {
            b.chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
                .collect()
        };
        let i32s = |b: Vec<u8>| -> Vec<i32> {
            b.chunks_exact(4)
                .map(|c| i32::from_le_bytes(c.try_into().expect("4 bytes")))
                .collect()
        };
        got.clear();
        let i = c.instance();
        let r: Result<(), Fmi2Error> = match op {
            Op::Setup => {
                let p = floats(take(16)?);
                let tol = (!p[0].is_nan()).then_some(p[0]);
                i.setup_experiment(tol, t, Some(p[1])).map(drop)
            }
            Op::EnterInit => Common::enter_initialization_mode(i).map(drop),
            Op::ExitInit => Common::exit_initialization_mode(i).map(drop),
            Op::SetReal => {
                reals = floats(take(8 * n)?);
                i.set_real(&vrs, &reals).map(drop)
            }
            Op::GetReal => {
                reals.resize(n, 0.0);
                let r = i.get_real(&vrs, &mut reals).map(drop);
                reals
                    .iter()
                    .for_each(|v| got.extend_from_slice(&v.to_le_bytes()));
                r
            }
            Op::SetInteger | Op::SetBoolean => {
                ints = i32s(take(4 * n)?);
                if op == Op::SetInteger {
                    i.set_integer(&vrs, &ints).map(drop)
                } else {
                    i.set_boolean(&vrs, &ints).map(drop)
                }
            }
            Op::GetInteger | Op::GetBoolean => {
                ints.resize(n, 0);
                let r = if op == Op::GetInteger {
                    i.get_integer(&vrs, &mut ints).map(drop)
                } else {
                    i.get_boolean(&vrs, &mut ints).map(drop)
                };
                ints.iter()
                    .for_each(|v| got.extend_from_slice(&v.to_le_bytes()));
                r
            }
            Op::SetString => {
                let mut s = Vec::with_capacity(n);
                for _ in 0..n {
                    let len = u32::from_le_bytes(take(4)?.try_into().expect("4 bytes"));
                    let text = String::from_utf8(take(len as usize)?).map_err(|e| e.to_string())?;
                    s.push(std::ffi::CString::new(text).map_err(|e| e.to_string())?);
                }
                i.set_string(&vrs, &s)
            }
            Op::DoStep => i.do_step(t, h, true).map(drop),
            Op::Terminate => Common::terminate(i).map(drop),
            Op::Free => {
                drop(c);
                send(OK, 0, &[], &[], &mut out).map_err(|e| e.to_string())?;
                return Ok(());
            }
        };
        let said = crate::fmu_log::take(instance);
        let gets = matches!(op, Op::GetReal | Op::GetInteger | Op::GetBoolean);
        let (status, count) = match &r {
            Ok(()) => (OK, if gets { n } else { 0 }),
            Err(e) => (status_of(e), 0),
        };
        let status = status | if defer { DEFER } else { 0 };
        let values = if r.is_ok() { &got[..] } else { &[][..] };
        send(status, count, values, &said, &mut out).map_err(|e| e.to_string())?;
    }
}

/// The protocol's own copy of stdout, with fd 1 pointed at stderr: what the
/// FMU prints cannot break a reply. The child also dies with its parent.
#[cfg(target_os = "linux")]
fn protocol_stdout() -> Result<std::fs::File, String> {
    use std::os::fd::FromRawFd;
    // SAFETY: plain system calls on this process's descriptors; the new
    // descriptor is owned by the File from here on.
    unsafe {
        libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
        let fd = libc::dup(1);
        if fd < 0 || libc::dup2(2, 1) < 0 {
            return Err(format!(
                "cannot set up the reply channel: {}",
                std::io::Error::last_os_error()
            ));
        }
        Ok(std::fs::File::from_raw_fd(fd))
    }
}
