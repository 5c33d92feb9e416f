//! The device protocol's datagram decoder (what a device, or anything else
//! on the network, sends the master): any bytes are decoded or refused
//! without a panic, and what decodes encodes back to the same bytes.
#![no_main]

use armc_device_protocol::{Kind, Packet, decode, encode};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut p = Packet::default();
    if decode(data, &mut p).is_ok() {
        let kind = p.kind.expect("a decoded datagram has a kind");
        let mut again = Vec::new();
        encode(
            &mut again, kind, p.seq, p.time, p.step, &p.values, &p.message,
        );
        if kind != Kind::Refused || std::str::from_utf8(&data[36..]).is_ok() {
            assert_eq!(again, data, "a decoded datagram encodes back to its bytes");
        }
    }
});
