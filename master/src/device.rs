//! A device in place of an FMU ([`crate::ssp::DeviceSpec`]): its inputs and
//! outputs exchanged over UDP once per communication step, in the datagrams
//! of [`armc_device_protocol`], with a per-step timeout and every lost,
//! late, out-of-order or foreign reply counted ([`DeviceReport`], in
//! summary.json).

use std::collections::BTreeSet;
use std::io::ErrorKind;
use std::net::{ToSocketAddrs, UdpSocket};
use std::time::{Duration, Instant};

use armc_device_protocol::{Kind, Packet, decode, encode};
use armc_fmi2::{Causality, Initial, Variability};
use armc_fmi2_xml::model_description::Unknown;
use armc_fmi2_xml::{ModelDescription, ScalarVariable, VarType};
use serde::Serialize;

use crate::ssp::{DeviceSpec, OnTimeout};

/// Timed-out requests remembered for a late reply (older ones count as lost).
const REMEMBERED: usize = 4096;

/// What a device's exchanges were, for summary.json.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct DeviceReport {
    /// `host:port`.
    pub address: String,
    /// Requests sent (a run's first, of step 0, included).
    pub requests: u64,
    /// Replies taken in time.
    pub replies: u64,
    /// Requests whose reply did not come within the timeout.
    pub timeouts: u64,
    /// Steps that kept the last outputs after a timeout (`onTimeout="hold"`).
    pub held: u64,
    /// Replies that came after their step's timeout (discarded).
    pub late: u64,
    /// Timed-out requests never answered.
    pub lost: u64,
    /// Replies older than one already received.
    pub out_of_order: u64,
    /// Replies to a request answered already (discarded).
    pub duplicates: u64,
    /// Datagrams that were not a reply to a request of this run (malformed,
    /// another protocol, a sequence number not sent yet).
    pub foreign: u64,
    /// The longest round trip of a reply taken (s).
    pub round_trip_max_s: f64,
    /// The mean round trip of the replies taken (s).
    pub round_trip_mean_s: f64,
}

/// One device of a system, connected.
#[derive(Debug)]
pub struct Device {
    socket: UdpSocket,
    timeout: Duration,
    on_timeout: OnTimeout,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    seq: u64,
    /// The highest sequence number of any reply received.
    newest: u64,
    /// Timed-out requests not answered yet.
    waiting: BTreeSet<u64>,
    send: Vec<u8>,
    receive: Vec<u8>,
    reply: Packet,
    round_trips: f64,
    report: DeviceReport,
}

/// A device's description: its connectors as Real variables, the inputs
/// first (value references 0, 1, ...), then the outputs, which depend on no
/// input (a reply comes after the step).
pub fn description(name: &str, spec: &DeviceSpec) -> ModelDescription {
    let var = |i: usize, name: &str, causality| ScalarVariable {
        name: name.to_owned(),
        value_reference: i as u32,
        description: None,
        causality,
        variability: Variability::Continuous,
        initial: if causality == Causality::Input {
            Initial::Exact
        } else {
            Initial::Calculated
        },
        var_type: VarType::Real,
        start: (causality == Causality::Input).then(|| "0".to_owned()),
        min: None,
        max: None,
        unit: None,
        index: i + 1,
    };
    let n_in = spec.inputs.len();
    let variables: Vec<ScalarVariable> = spec
        .inputs
        .iter()
        .enumerate()
        .map(|(i, n)| var(i, n, Causality::Input))
        .chain(
            spec.outputs
                .iter()
                .enumerate()
                .map(|(i, n)| var(n_in + i, n, Causality::Output)),
        )
        .collect();
    let unknowns = (n_in..variables.len())
        .map(|i| Unknown {
            index: i + 1,
            dependencies: Some(Vec::new()),
        })
        .collect::<Vec<_>>();
    ModelDescription {
        model_name: format!("device {name}"),
        guid: format!("udp://{}", spec.address),
        description: Some(format!("a device at udp://{}", spec.address)),
        version: None,
        model_identifier: String::new(),
        co_simulation: Vec::new(),
        units: Vec::new(),
        log_categories: Vec::new(),
        default_experiment: None,
        variables,
        outputs: unknowns.clone(),
        initial_unknowns: unknowns,
    }
}

impl Device {
    /// Opens a socket to the device of `spec`.
    pub fn connect(spec: &DeviceSpec) -> Result<Device, String> {
        let to = spec
            .address
            .to_socket_addrs()
            .map_err(|e| format!("address '{}': {e}", spec.address))?
            .next()
            .ok_or_else(|| format!("address '{}' resolves to nothing", spec.address))?;
        let local = if to.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" };
        let socket =
            UdpSocket::bind(local).map_err(|e| format!("cannot open a UDP socket: {e}"))?;
        socket
            .connect(to)
            .map_err(|e| format!("cannot address udp://{to}: {e}"))?;
        Ok(Device {
            socket,
            timeout: Duration::from_secs_f64(spec.timeout),
            on_timeout: spec.on_timeout,
            inputs: vec![0.0; spec.inputs.len()],
            outputs: vec![0.0; spec.outputs.len()],
            seq: 0,
            newest: 0,
            waiting: BTreeSet::new(),
            send: Vec::new(),
            receive: vec![0; 65_536],
            reply: Packet::default(),
            round_trips: 0.0,
            report: DeviceReport {
                address: spec.address.clone(),
                ..DeviceReport::default()
            },
        })
    }

    /// Sets inputs by value reference (0.. in connector order).
    pub fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        for (vr, v) in vrs.iter().zip(values) {
            let slot = self
                .inputs
                .get_mut(*vr as usize)
                .ok_or_else(|| format!("value reference {vr} is not an input of the device"))?;
            *slot = *v;
        }
        Ok(())
    }

    /// Gets outputs by value reference (after the inputs').
    pub fn get(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        let n_in = self.inputs.len();
        for (vr, o) in vrs.iter().zip(out) {
            *o = *(*vr as usize)
                .checked_sub(n_in)
                .and_then(|i| self.outputs.get(i))
                .ok_or_else(|| format!("value reference {vr} is not an output of the device"))?;
        }
        Ok(())
    }

    /// Sends the inputs for the step from `t` by `h` (0: start the run) and
    /// takes the reply's outputs; a timeout holds the last outputs or fails
    /// as the system says.
    pub fn exchange(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.seq += 1;
        let seq = self.seq;
        encode(&mut self.send, Kind::Step, seq, t, h, &self.inputs, "");
        self.report.requests += 1;
        let sent = Instant::now();
        if let Err(e) = self.socket.send(&self.send) {
            return Err(self.unreachable(&e));
        }
        let deadline = sent + self.timeout;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return self.timed_out(seq, t);
            }
            self.socket
                .set_read_timeout(Some(left))
                .map_err(|e| format!("cannot wait for the reply: {e}"))?;
            let n = match self.socket.recv(&mut self.receive) {
                Ok(n) => n,
                Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {
                    return self.timed_out(seq, t);
                }
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(e) => return Err(self.unreachable(&e)),
            };
            if decode(&self.receive[..n], &mut self.reply).is_err() {
                self.report.foreign += 1;
                continue;
            }
            let p = &self.reply;
            if p.seq > seq || !matches!(p.kind, Some(Kind::Reply | Kind::Refused)) {
                self.report.foreign += 1;
                continue;
            }
            if p.seq < self.newest {
                self.report.out_of_order += 1;
            }
            self.newest = self.newest.max(p.seq);
            if p.seq < seq {
                if self.waiting.remove(&p.seq) {
                    self.report.late += 1;
                } else {
                    self.report.duplicates += 1;
                }
                continue;
            }
            if p.kind == Some(Kind::Refused) {
                return Err(format!(
                    "the device refused request {seq} (the step from t = {t} s by {h} s): {}",
                    p.message
                ));
            }
            if p.values.len() != self.outputs.len() {
                return Err(format!(
                    "the device replied to request {seq} with {} values; the system's \
                     connectors are {} inputs and {} outputs",
                    p.values.len(),
                    self.inputs.len(),
                    self.outputs.len()
                ));
            }
            self.outputs.copy_from_slice(&p.values);
            let rt = sent.elapsed().as_secs_f64();
            self.report.replies += 1;
            self.round_trips += rt;
            self.report.round_trip_max_s = self.report.round_trip_max_s.max(rt);
            return Ok(());
        }
    }

    fn timed_out(&mut self, seq: u64, t: f64) -> Result<(), String> {
        self.report.timeouts += 1;
        self.waiting.insert(seq);
        if self.waiting.len() > REMEMBERED {
            self.waiting.pop_first();
            self.report.lost += 1;
        }
        match self.on_timeout {
            OnTimeout::Hold => {
                self.report.held += 1;
                Ok(())
            }
            OnTimeout::Stop => Err(format!(
                "no reply to request {seq} (the step from t = {t} s) within {} s \
                 (onTimeout=\"hold\" keeps the last outputs instead)",
                self.timeout.as_secs_f64()
            )),
        }
    }

    fn unreachable(&self, e: &std::io::Error) -> String {
        if e.kind() == ErrorKind::ConnectionRefused {
            format!(
                "nothing listens at udp://{} (the port is closed)",
                self.report.address
            )
        } else {
            format!("udp://{}: {e}", self.report.address)
        }
    }

    /// Tells the device the run is over (no reply is awaited).
    pub fn end(&mut self, t: f64) {
        self.seq += 1;
        encode(&mut self.send, Kind::End, self.seq, t, 0.0, &[], "");
        let _ = self.socket.send(&self.send);
    }

    /// The exchanges so far.
    pub fn report(&self) -> DeviceReport {
        let mut r = self.report.clone();
        r.lost += self.waiting.len() as u64;
        if r.replies > 0 {
            r.round_trip_mean_s = self.round_trips / r.replies as f64;
        }
        r
    }
}
