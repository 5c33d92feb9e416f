//! # phantom-device
//!
//! A model of the FMI layer behind the armc device protocol
//! ([`armc_device_protocol`]) on a UDP port: [`ModelDevice`] answers each
//! step request by running the model through the layer's own safe core
//! ([`armc_fmi2::Instance`], the code the FMU's exports call), so a system
//! whose PhantomPlant FMU is replaced by `phantom-device` computes the same
//! bits. A request of step 0 starts a run: a fresh instance, the parameters
//! given on the command line, Initialization mode with the request's inputs,
//! and the initial outputs in the reply.

use std::ffi::CString;
use std::io::ErrorKind;
use std::net::{SocketAddr, UdpSocket};

use armc_device_protocol::{Kind, Packet, decode, encode};
use armc_fmi2::{Instance, Model, Variable};

/// A variable of the model by name: its type and value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Var {
    Real(u32),
    Integer(u32),
    Boolean(u32),
    String(u32),
}

fn by_name<T>(vars: &[Variable<T>], name: &str) -> Option<u32> {
    vars.iter()
        .find(|v| v.name == name)
        .map(|v| v.value_reference)
}

fn find<M: Model>(name: &str) -> Option<Var> {
    let d = M::description();
    by_name(d.reals, name)
        .map(Var::Real)
        .or_else(|| by_name(d.integers, name).map(Var::Integer))
        .or_else(|| by_name(d.booleans, name).map(Var::Boolean))
        .or_else(|| by_name(d.strings, name).map(Var::String))
}

/// The Real variable `name` of `M`, or what is wrong.
fn real<M: Model>(name: &str, what: &str) -> Result<u32, String> {
    match find::<M>(name) {
        Some(Var::Real(vr)) => Ok(vr),
        Some(_) => Err(format!("{what} '{name}' is not a Real")),
        None => Err(format!(
            "{what} '{name}': {} has no such variable",
            M::description().model_name
        )),
    }
}

/// What a device exchanges and how it is set up.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// Parameters set at the start of every run: (name, value as text).
    pub parameters: Vec<(String, String)>,
    /// The Real inputs of a request, in order.
    pub inputs: Vec<String>,
    /// The Real outputs of a reply, in order.
    pub outputs: Vec<String>,
}

/// A model behind the protocol, on one socket.
pub struct ModelDevice<M: Model> {
    socket: UdpSocket,
    parameters: Vec<(Var, String, String)>,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    instance: Option<Instance<M>>,
    /// The last reply sent: to whom and its sequence number; its bytes.
    last: Option<(SocketAddr, u64)>,
    last_bytes: Vec<u8>,
    values: Vec<f64>,
    request: Packet,
}

impl<M: Model> ModelDevice<M> {
    /// Binds `address` (`host:port`; port 0 takes a free one) and checks
    /// every name of `setup` against the model's variables.
    pub fn bind(address: &str, setup: &Setup) -> Result<ModelDevice<M>, String> {
        let socket = UdpSocket::bind(address).map_err(|e| format!("cannot bind {address}: {e}"))?;
        let parameters = setup
            .parameters
            .iter()
            .map(|(n, v)| {
                find::<M>(n)
                    .map(|var| (var, n.clone(), v.clone()))
                    .ok_or_else(|| {
                        format!(
                            "parameter '{n}': {} has no such variable",
                            M::description().model_name
                        )
                    })
            })
            .collect::<Result<_, _>>()?;
        let inputs = setup
            .inputs
            .iter()
            .map(|n| real::<M>(n, "input"))
            .collect::<Result<_, _>>()?;
        let outputs = setup
            .outputs
            .iter()
            .map(|n| real::<M>(n, "output"))
            .collect::<Result<_, _>>()?;
        Ok(ModelDevice {
            socket,
            parameters,
            inputs,
            outputs,
            instance: None,
            last: None,
            last_bytes: Vec::new(),
            values: Vec::new(),
            request: Packet::default(),
        })
    }

    /// Where it listens.
    pub fn local_addr(&self) -> Result<SocketAddr, String> {
        self.socket.local_addr().map_err(|e| e.to_string())
    }

    /// Answers requests; returns after `runs` runs have ended (None: never).
    /// A malformed datagram is dropped (and said on stderr).
    pub fn serve(&mut self, runs: Option<u64>) -> Result<(), String> {
        let mut buf = vec![0u8; 65_536];
        let mut out = Vec::new();
        let mut ended = 0;
        loop {
            if runs.is_some_and(|r| ended >= r) {
                return Ok(());
            }
            let (n, from) = match self.socket.recv_from(&mut buf) {
                Ok(x) => x,
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(e) => return Err(format!("receive: {e}")),
            };
            let mut request = std::mem::take(&mut self.request);
            let reply = match decode(&buf[..n], &mut request) {
                Err(e) => {
                    eprintln!("phantom-device: dropped a datagram from {from}: {e}");
                    false
                }
                Ok(()) => {
                    if request.kind == Some(Kind::End) {
                        ended += 1;
                    }
                    self.answer(&request, from, &mut out)
                }
            };
            self.request = request;
            if reply {
                // A send that fails (the master gone) loses only this reply.
                let _ = self.socket.send_to(&out, from);
            }
        }
    }

    /// Writes the reply to `p` from `from` into `out` (the last reply again
    /// for a repeated request); false for an end or a stray datagram.
    fn answer(&mut self, p: &Packet, from: SocketAddr, out: &mut Vec<u8>) -> bool {
        match p.kind {
            Some(Kind::Step) => {}
            Some(Kind::End) => {
                self.instance = None;
                self.last = None;
                return false;
            }
            _ => return false,
        }
        if self.last == Some((from, p.seq)) {
            out.clone_from(&self.last_bytes);
            return true;
        }
        match self.step(p) {
            Ok(()) => encode(
                out,
                Kind::Reply,
                p.seq,
                p.time + p.step,
                0.0,
                &self.values,
                "",
            ),
            Err(why) => encode(out, Kind::Refused, p.seq, p.time, p.step, &[], &why),
        }
        self.last = Some((from, p.seq));
        self.last_bytes.clone_from(out);
        true
    }

    /// Runs request `p` on the model: a new run for a step of 0.
    fn step(&mut self, p: &Packet) -> Result<(), String> {
        if p.values.len() != self.inputs.len() {
            return Err(format!(
                "{} inputs, this device takes {}",
                p.values.len(),
                self.inputs.len()
            ));
        }
        let say = |e: armc_fmi2::CallError| e.message;
        if p.step == 0.0 {
            let mut i = Instance::<M>::standalone("phantom-device")?;
            for (var, name, value) in &self.parameters {
                set(&mut i, *var, value).map_err(|e| format!("parameter {name} = {value}: {e}"))?;
            }
            i.setup_experiment(p.time, None).map_err(say)?;
            i.enter_initialization_mode().map_err(say)?;
            i.set_real(&self.inputs, &p.values).map_err(say)?;
            i.exit_initialization_mode().map_err(say)?;
            self.instance = Some(i);
        } else {
            let i = self
                .instance
                .as_mut()
                .ok_or("no run started (a run's first request has step 0)")?;
            i.set_real(&self.inputs, &p.values).map_err(say)?;
            i.do_step(p.time, p.step).map_err(say)?;
        }
        let i = self.instance.as_mut().expect("started above");
        self.values.resize(self.outputs.len(), 0.0);
        i.get_real(&self.outputs, &mut self.values).map_err(say)
    }
}

/// Sets `var` of `i` from `text`.
fn set<M: Model>(i: &mut Instance<M>, var: Var, text: &str) -> Result<(), String> {
    let t = text.trim();
    let r = match var {
        Var::Real(vr) => {
            let x: f64 = t.parse().map_err(|_| format!("'{text}' is not a number"))?;
            i.set_real(&[vr], &[x])
        }
        Var::Integer(vr) => {
            let x: i32 = t
                .parse()
                .map_err(|_| format!("'{text}' is not a 32-bit integer"))?;
            i.set_integer(&[vr], &[x])
        }
        Var::Boolean(vr) => {
            let x = match t {
                "true" | "1" => 1,
                "false" | "0" => 0,
                _ => return Err(format!("'{text}' is not true, false, 1 or 0")),
            };
            i.set_boolean(&[vr], &[x])
        }
        Var::String(vr) => {
            let c = CString::new(text).map_err(|_| format!("'{text}' holds a NUL"))?;
            i.set_string(&[vr], &[Some(c.as_c_str())])
        }
    };
    r.map(drop).map_err(|e| e.message)
}

#[cfg(test)]
mod tests {
    use super::*;
    use phantom_plant::fmu::PhantomPlant;
    use std::time::Duration;

    fn setup() -> Setup {
        Setup {
            parameters: vec![("initialPosition1".into(), "2".into())],
            inputs: vec!["torque1".into()],
            outputs: vec!["position1".into(), "velocity1".into()],
        }
    }

    /// A device serving one run on a free port, and a client socket.
    fn serving() -> (UdpSocket, std::thread::JoinHandle<Result<(), String>>) {
        let (tx, rx) = std::sync::mpsc::channel();
        let server = std::thread::spawn(move || {
            let mut d = ModelDevice::<PhantomPlant>::bind("127.0.0.1:0", &setup())?;
            tx.send(d.local_addr()?).unwrap();
            d.serve(Some(1))
        });
        let client = UdpSocket::bind("127.0.0.1:0").unwrap();
        client.connect(rx.recv().unwrap()).unwrap();
        client
            .set_read_timeout(Some(Duration::from_secs(5)))
            .unwrap();
        (client, server)
    }

    fn ask(c: &UdpSocket, seq: u64, t: f64, h: f64, inputs: &[f64]) -> Packet {
        let mut b = Vec::new();
        encode(&mut b, Kind::Step, seq, t, h, inputs, "");
        c.send(&b).unwrap();
        let mut buf = vec![0; 65_536];
        let n = c.recv(&mut buf).unwrap();
        let mut p = Packet::default();
        decode(&buf[..n], &mut p).unwrap();
        p
    }

    #[test]
    fn a_run_starts_at_step_0_and_a_repeated_request_is_answered_again() {
        let (c, server) = serving();
        // No run started: refused, saying so.
        let p = ask(&c, 1, 0.0, 0.0005, &[0.0]);
        assert_eq!(p.kind, Some(Kind::Refused));
        assert!(p.message.contains("no run started"), "{}", p.message);
        // The start: the initial position set on the command line (2 mm).
        let p = ask(&c, 2, 0.0, 0.0, &[0.0]);
        assert_eq!((p.kind, p.seq, p.time), (Some(Kind::Reply), 2, 0.0));
        assert_eq!(p.values[0], 2.0);
        // A step under torque moves it; the same request again gets the same
        // reply, not a second step.
        let a = ask(&c, 3, 0.0, 0.0005, &[50.0]);
        let again = ask(&c, 3, 0.0, 0.0005, &[50.0]);
        assert_eq!(a, again);
        assert_eq!(a.time, 0.0005);
        assert!(a.values[1] != 0.0, "{:?}", a.values);
        let b = ask(&c, 4, 0.0005, 0.0005, &[50.0]);
        assert!(b.values[0] != a.values[0]);
        // The wrong number of inputs, or a time the run is not at: refused.
        let p = ask(&c, 5, 0.001, 0.0005, &[1.0, 2.0]);
        assert!(
            p.message.contains("2 inputs, this device takes 1"),
            "{}",
            p.message
        );
        let p = ask(&c, 6, 0.5, 0.0005, &[1.0]);
        assert!(
            p.message.contains("differs from the instance's time"),
            "{}",
            p.message
        );
        let mut end = Vec::new();
        encode(&mut end, Kind::End, 7, 0.001, 0.0, &[], "");
        c.send(&end).unwrap();
        server.join().unwrap().unwrap();
    }

    #[test]
    fn names_the_model_does_not_have_are_refused_at_bind() {
        let mut s = setup();
        s.outputs.push("altitude".into());
        let e = ModelDevice::<PhantomPlant>::bind("127.0.0.1:0", &s)
            .err()
            .unwrap();
        assert!(
            e.contains("output 'altitude': PhantomPlant has no such variable"),
            "{e}"
        );
        let mut s = setup();
        s.inputs = vec!["model".into()];
        let e = ModelDevice::<PhantomPlant>::bind("127.0.0.1:0", &s)
            .err()
            .unwrap();
        assert!(e.contains("input 'model' is not a Real"), "{e}");
    }
}
