//! A device in place of an FMU (issue 38, item 2): feedback.ssd with its gain
//! replaced by a device component, answered by a test device on a local UDP
//! port that computes y = k u, or misbehaves as told: answers late, out of
//! order, twice, with garbage, refuses, or not at all. The protocol is
//! armc_device_protocol's; the accounting is the master's summary.json.

mod common;

use std::net::UdpSocket;
use std::path::{Path, PathBuf};

use armc_device_protocol::{Kind, Packet, decode, encode};
use armc_master::{RunOptions, load, run};
use common::{out_dir, root};

/// What the test device does with the requests of given sequence numbers
/// (1 is the run's start, the step from t_n = n h is n + 2).
#[derive(Clone, Default)]
struct Misbehave {
    /// Never answered.
    drop: Vec<u64>,
    /// Answered only after the next request's reply (late and out of order).
    swap: Vec<u64>,
    /// Answered twice.
    twice: Vec<u64>,
    /// Followed by a datagram that is not the protocol's.
    garbage: Vec<u64>,
    /// Refused.
    refuse: Vec<u64>,
}

/// A test device y = k u on a free port, serving one run; its address.
fn device(k: f64, m: Misbehave) -> (String, std::thread::JoinHandle<u64>) {
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    let address = socket.local_addr().unwrap().to_string();
    let handle = std::thread::spawn(move || {
        let (mut buf, mut out, mut p) = (vec![0u8; 65_536], Vec::new(), Packet::default());
        let mut held: Option<Vec<u8>> = None;
        let mut requests = 0;
        loop {
            let (n, from) = socket.recv_from(&mut buf).unwrap();
            decode(&buf[..n], &mut p).unwrap();
            if p.kind == Some(Kind::End) {
                return requests;
            }
            requests += 1;
            if m.refuse.contains(&p.seq) {
                encode(
                    &mut out,
                    Kind::Refused,
                    p.seq,
                    p.time,
                    p.step,
                    &[],
                    "torque limit tripped",
                );
            } else {
                let y = [k * p.values[0]];
                encode(&mut out, Kind::Reply, p.seq, p.time + p.step, 0.0, &y, "");
            }
            if m.drop.contains(&p.seq) {
                continue;
            }
            if m.swap.contains(&p.seq) {
                held = Some(out.clone());
                continue;
            }
            socket.send_to(&out, from).unwrap();
            if let Some(late) = held.take() {
                socket.send_to(&late, from).unwrap();
            }
            if m.twice.contains(&p.seq) {
                socket.send_to(&out, from).unwrap();
            }
            if m.garbage.contains(&p.seq) {
                socket
                    .send_to(b"not a datagram of the protocol", from)
                    .unwrap();
            }
        }
    });
    (address, handle)
}

/// feedback.ssd with the gain a device at `address` (timeout 0.2 s, `on`).
fn device_system(dir: &Path, address: &str, on: &str) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let text = std::fs::read_to_string(root().join("tests/systems/feedback.ssd")).unwrap();
    let fmus = root().join("dist/test-fmus");
    let text = text.replace("../../dist/test-fmus", &fmus.display().to_string());
    let a = text.find("      <ssd:Component name=\"gain\"").unwrap();
    let b = a + text[a..].find("</ssd:Component>").unwrap() + "</ssd:Component>".len();
    let gain = format!(
        "      <ssd:Component name=\"gain\" type=\"application/x-armc-device\" source=\"udp://{address}\">
        <ssd:Connectors>
          <ssd:Connector name=\"u\" kind=\"input\"><ssc:Real/></ssd:Connector>
          <ssd:Connector name=\"y\" kind=\"output\"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:Annotations><ssc:Annotation type=\"org.armc-fmi\"><armc:Device timeout=\"0.2\" onTimeout=\"{on}\"/></ssc:Annotation></ssd:Annotations>
      </ssd:Component>"
    );
    let text = format!("{}{gain}{}", &text[..a], &text[b..]).replacen(
        "name=\"feedback\"",
        "xmlns:armc=\"https://armc-fmi.invalid/ssp\" name=\"feedback\"",
        1,
    );
    let p = dir.join("system.ssd");
    std::fs::write(&p, text).unwrap();
    p
}

/// Runs feedback.ssd with its gain the device at `address` (`on` a timeout)
/// in `dir`, writing into `dir`/out.
fn run_against(dir: &Path, address: &str, on: &str) -> (PathBuf, armc_master::Outcome) {
    let out = dir.join("out");
    let outcome = run(
        &load(&device_system(dir, address, on)).unwrap(),
        &RunOptions::new(&out),
    );
    (out, outcome)
}

fn summary(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

/// The column `name` of results.csv.
fn column(out: &Path, name: &str) -> Vec<f64> {
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let mut lines = text.lines();
    let i = lines
        .next()
        .unwrap()
        .split(',')
        .position(|h| h == name)
        .unwrap();
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
        .collect()
}

/// The device's output comes with the reply, after its step: y published at
/// t[n+1] is k x[n], and the start's reply (inputs at their start values, 0)
/// gives y = 0 at t0. So x[1] = x[0] and x[n+2] = x[n+1] + h k x[n], in the
/// integrator's own arithmetic (x + h u), bit for bit.
#[test]
fn a_device_in_the_loop_answers_each_step_and_is_accounted() {
    let dir = out_dir("loop");
    let (address, dev) = device(-2.0, Misbehave::default());
    let (out, outcome) = run_against(&dir, &address, "stop");
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    assert_eq!(dev.join().unwrap(), 101, "the start and 100 steps");
    let x = column(&out, "int.x");
    let h = 0.01;
    let mut want: Vec<f64> = vec![1.0, 1.0];
    for n in 0..99 {
        let next = want[n + 1] + h * (-2.0 * want[n]);
        want.push(next);
    }
    assert_eq!(x.len(), 101);
    for (n, (a, b)) in x.iter().zip(&want).enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "x[{n}] = {a}, the recurrence gives {b}"
        );
    }
    let d = &summary(&out)["components"][1]["device"];
    assert_eq!(d["address"], address.as_str());
    assert_eq!(
        (d["requests"].as_u64(), d["replies"].as_u64()),
        (Some(101), Some(101))
    );
    for k in [
        "timeouts",
        "held",
        "late",
        "lost",
        "out_of_order",
        "duplicates",
        "foreign",
    ] {
        assert_eq!(d[k], 0, "{k}");
    }
    assert!(d["round_trip_max_s"].as_f64().unwrap() > 0.0);
}

/// onTimeout="hold": each unanswered step keeps the last outputs; a reply
/// that comes after its step's timeout is late (and, here, after a newer
/// one: out of order), one sent twice is a duplicate, one never sent is
/// lost, garbage is foreign. Requests 12 and 42 (the steps from 0.1 and
/// 0.4 s) time out; 12's reply comes after 13's.
#[test]
fn late_lost_out_of_order_duplicate_and_foreign_replies_are_counted() {
    let dir = out_dir("hold");
    let m = Misbehave {
        drop: vec![42],
        swap: vec![12],
        twice: vec![20],
        garbage: vec![30],
        ..Misbehave::default()
    };
    let (address, dev) = device(-2.0, m);
    let (out, outcome) = run_against(&dir, &address, "hold");
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    dev.join().unwrap();
    let d = &summary(&out)["components"][1]["device"];
    let count = |k: &str| d[k].as_u64().unwrap();
    assert_eq!((count("requests"), count("replies")), (101, 99));
    assert_eq!((count("timeouts"), count("held")), (2, 2));
    assert_eq!(
        (count("late"), count("out_of_order"), count("lost")),
        (1, 1, 1)
    );
    assert_eq!((count("duplicates"), count("foreign")), (1, 1));
    assert_eq!(column(&out, "int.x").len(), 101);
}

/// onTimeout="stop" (the default): the run stops at the step whose reply did
/// not come, naming the component, the step and the time; the results up to
/// it are kept and summary.json counts the timeout.
#[test]
fn a_device_that_does_not_answer_stops_the_run_naming_it() {
    let dir = out_dir("stop");
    let (address, _dev) = device(
        -2.0,
        Misbehave {
            drop: vec![32],
            ..Misbehave::default()
        },
    );
    let (out, outcome) = run_against(&dir, &address, "stop");
    let e = outcome
        .error
        .expect("the device does not answer the step from 0.3 s");
    assert_eq!(
        (e.component.as_deref(), e.call.as_deref()),
        (Some("gain"), Some("step"))
    );
    assert_eq!(e.time, Some(0.3));
    assert!(
        e.message
            .contains("no reply to request 32 (the step from t = 0.3 s) within 0.2 s"),
        "{e}"
    );
    assert!(e.message.contains(&format!("udp://{address}")), "{e}");
    assert_eq!(*column(&out, "time").last().unwrap(), 0.3);
    let s = summary(&out);
    assert_eq!(s["components"][1]["device"]["timeouts"], 1);
    assert!(
        s["error"]
            .as_str()
            .unwrap()
            .contains("component 'gain', step at t = 0.3 s")
    );
}

/// A refusal stops the run with the device's reason; a closed port says that
/// nothing listens.
#[test]
fn a_refusal_and_a_closed_port_are_errors_that_say_so() {
    let dir = out_dir("refused");
    let (address, _dev) = device(
        -2.0,
        Misbehave {
            refuse: vec![6],
            ..Misbehave::default()
        },
    );
    let (_, outcome) = run_against(&dir, &address, "stop");
    let e = outcome.error.expect("refused").to_string();
    assert!(
        e.contains("the device refused request 6 (the step from t = 0.04 s by 0.01 s): torque limit tripped"),
        "{e}"
    );

    let dir = out_dir("closed");
    let closed = UdpSocket::bind("127.0.0.1:0").unwrap();
    let address = closed.local_addr().unwrap().to_string();
    drop(closed);
    let (_, outcome) = run_against(&dir, &address, "stop");
    let e = outcome.error.expect("nothing listens").to_string();
    // Linux reports the ICMP port-unreachable of a connected socket.
    assert!(
        e.contains(&format!("nothing listens at udp://{address}")),
        "{e}"
    );
    assert!(
        e.contains("component 'gain', start of the run (step 0) at t = 0 s"),
        "{e}"
    );
}

/// A device's SSD is checked when it is read: transport, connector types
/// and kinds, the timeout, and no parameters.
#[test]
fn a_malformed_device_component_is_refused_when_read() {
    let dir = out_dir("malformed");
    let p = device_system(&dir, "127.0.0.1:1", "stop");
    let text = std::fs::read_to_string(&p).unwrap();
    for (from, to, says) in [
        (
            "source=\"udp://127.0.0.1:1\"",
            "source=\"tcp://127.0.0.1:1\"",
            "is not udp://host:port",
        ),
        (
            "name=\"y\" kind=\"output\"><ssc:Real/>",
            "name=\"y\" kind=\"output\"><ssc:Integer/>",
            "exchanges Reals only",
        ),
        (
            "name=\"y\" kind=\"output\"",
            "name=\"y\" kind=\"parameter\"",
            "input or output",
        ),
        (
            "timeout=\"0.2\"",
            "timeout=\"-1\"",
            "timeout -1 s is not a positive number",
        ),
        (
            "onTimeout=\"stop\"",
            "onTimeout=\"retry\"",
            "onTimeout 'retry' is not stop or hold",
        ),
        (
            "</ssd:Connectors>\n        <ssd:Annotations>",
            "</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters><ssv:Parameter name=\"k\"><ssv:Real value=\"1\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n        <ssd:Annotations>",
            "is a device: it has no parameters here",
        ),
    ] {
        assert!(text.contains(from), "{from}");
        let q = dir.join("edited.ssd");
        std::fs::write(&q, text.replacen(from, to, 1)).unwrap();
        let e = load(&q).expect_err(says).to_string();
        assert!(e.contains(says), "{e}");
    }
}
