//! # The armc device protocol
//!
//! A device is a component of an SSP system that is not an FMU: a robot, a
//! sensor, a model in another process (`phantom-device`). The master
//! exchanges one UDP datagram with it each way per communication step:
//!
//! a 36-byte header (magic `ARMD`, version, kind, sequence number, time,
//! step, count) and the values as little-endian f64; the layout, field by
//! field, is in the guide's page `doc/src/devices.md` (a test checks it
//! against [`encode`]).
//!
//! Every number is little-endian. A **step** request carries the inputs at
//! `time`; the device advances to `time + step` and sends a **reply** with
//! the same sequence number, the time reached and its outputs in connector
//! order. A request whose step is 0 starts a run: the device returns to its
//! initial state at `time` and replies with its initial outputs. **End**
//! (no payload, no reply) closes a run. A device that cannot take a request
//! answers **refused** with the request's sequence number and why. A device
//! that gets a request it has answered already (the same sequence number as
//! its last reply: the master's datagram was repeated) sends that reply
//! again without stepping.

pub mod process;

/// The first four bytes of every datagram.
pub const MAGIC: [u8; 4] = *b"ARMD";
/// The protocol's version.
pub const VERSION: u16 = 1;
/// Bytes before the payload.
pub const HEADER: usize = 36;
/// The most values one datagram can carry (a UDP payload is at most 65,507
/// bytes over IPv4).
pub const MAX_VALUES: usize = (65_507 - HEADER) / 8;

/// What a datagram is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Master to device: the inputs; advance by `step` (0: start a run).
    Step = 1,
    /// Device to master: the outputs at `time`.
    Reply = 2,
    /// Master to device: the run is over.
    End = 3,
    /// Device to master: the request cannot be taken; the payload says why.
    Refused = 4,
}

impl Kind {
    fn from_u16(k: u16) -> Option<Kind> {
        match k {
            1 => Some(Kind::Step),
            2 => Some(Kind::Reply),
            3 => Some(Kind::End),
            4 => Some(Kind::Refused),
            _ => None,
        }
    }
}

/// One datagram, decoded.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Packet {
    /// What it is (`None` only in a [`Packet::default`] not yet decoded into).
    pub kind: Option<Kind>,
    /// Sequence number.
    pub seq: u64,
    /// Time (s).
    pub time: f64,
    /// Step (s).
    pub step: f64,
    /// The values of a step or a reply.
    pub values: Vec<f64>,
    /// The message of a refusal.
    pub message: String,
}

/// Writes a datagram of `kind` into `out` (cleared first): `values` for a
/// step or a reply, `message` for a refusal.
///
/// # Panics
/// If `values` has more than [`MAX_VALUES`] values (a system with that many
/// connectors on one device is refused when it is read).
pub fn encode(
    out: &mut Vec<u8>,
    kind: Kind,
    seq: u64,
    time: f64,
    step: f64,
    values: &[f64],
    message: &str,
) {
    assert!(values.len() <= MAX_VALUES, "{} values", values.len());
    out.clear();
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(kind as u16).to_le_bytes());
    out.extend_from_slice(&seq.to_le_bytes());
    out.extend_from_slice(&time.to_le_bytes());
    out.extend_from_slice(&step.to_le_bytes());
    if kind == Kind::Refused {
        let m = &message.as_bytes()[..message.len().min(65_507 - HEADER)];
        out.extend_from_slice(&(m.len() as u32).to_le_bytes());
        out.extend_from_slice(m);
    } else {
        out.extend_from_slice(&(values.len() as u32).to_le_bytes());
        for v in values {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
}

fn u16_at(b: &[u8], i: usize) -> u16 {
    u16::from_le_bytes([b[i], b[i + 1]])
}

fn u64_at(b: &[u8], i: usize) -> u64 {
    let mut a = [0; 8];
    a.copy_from_slice(&b[i..i + 8]);
    u64::from_le_bytes(a)
}

/// Reads the datagram `bytes` into `p` (its vectors reused), or says what is
/// wrong with it.
pub fn decode(bytes: &[u8], p: &mut Packet) -> Result<(), String> {
    if bytes.len() < HEADER {
        return Err(format!(
            "{} bytes, shorter than the {HEADER}-byte header",
            bytes.len()
        ));
    }
    if bytes[..4] != MAGIC {
        return Err(format!("magic {:02x?}, not 'ARMD'", &bytes[..4]));
    }
    let version = u16_at(bytes, 4);
    if version != VERSION {
        return Err(format!("version {version}, this side speaks {VERSION}"));
    }
    let kind = Kind::from_u16(u16_at(bytes, 6))
        .ok_or_else(|| format!("kind {}, not 1-4", u16_at(bytes, 6)))?;
    let count = u32::from_le_bytes([bytes[32], bytes[33], bytes[34], bytes[35]]) as usize;
    let payload = &bytes[HEADER..];
    let want = if kind == Kind::Refused {
        count
    } else {
        count.saturating_mul(8)
    };
    if payload.len() != want {
        return Err(format!(
            "a {kind:?} datagram of {} bytes whose count {count} asks for {} bytes",
            bytes.len(),
            HEADER.saturating_add(want)
        ));
    }
    p.kind = Some(kind);
    p.seq = u64_at(bytes, 8);
    p.time = f64::from_bits(u64_at(bytes, 16));
    p.step = f64::from_bits(u64_at(bytes, 24));
    p.values.clear();
    p.message.clear();
    if kind == Kind::Refused {
        p.message.push_str(&String::from_utf8_lossy(payload));
    } else {
        p.values.extend(
            payload
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))),
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_goes_through_bit_for_bit_in_the_documented_layout() {
        let values = [1.5, -0.0, f64::MIN_POSITIVE, 1e300];
        let mut b = Vec::new();
        encode(&mut b, Kind::Step, 7, 0.0005, 0.0005, &values, "");
        assert_eq!(b.len(), HEADER + 32);
        // The layout of the table: magic, version 1, kind 1, seq 7, ...
        assert_eq!(&b[..8], b"ARMD\x01\x00\x01\x00");
        assert_eq!(&b[8..16], &7u64.to_le_bytes());
        assert_eq!(&b[16..24], &0.0005f64.to_le_bytes());
        assert_eq!(&b[32..36], &4u32.to_le_bytes());
        assert_eq!(&b[36..44], &1.5f64.to_le_bytes());
        let mut p = Packet::default();
        decode(&b, &mut p).unwrap();
        assert_eq!(p.kind, Some(Kind::Step));
        assert_eq!((p.seq, p.time, p.step), (7, 0.0005, 0.0005));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&p.values), bits(&values));
    }

    #[test]
    fn the_guides_table_is_the_layout_encode_writes() {
        // doc/src/devices.md's table: each row's byte range holds its field.
        let page =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../doc/src/devices.md");
        let page = std::fs::read_to_string(&page).unwrap();
        let mut b = Vec::new();
        encode(
            &mut b,
            Kind::Reply,
            0x0102_0304_0506_0708,
            1.25,
            0.5,
            &[3.0],
            "",
        );
        let mut rows = 0;
        for line in page.lines() {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let Some((from, to)) = cells.get(1).and_then(|c| c.split_once('-')) else {
                continue;
            };
            let (Ok(from), to) = (from.parse::<usize>(), to.parse::<usize>().ok()) else {
                continue;
            };
            let bytes = &b[from..to.map_or(b.len(), |t| t + 1)];
            let want: Vec<u8> = match cells[2] {
                "magic" => MAGIC.to_vec(),
                "version" => VERSION.to_le_bytes().to_vec(),
                "kind" => (Kind::Reply as u16).to_le_bytes().to_vec(),
                "sequence number" => 0x0102_0304_0506_0708u64.to_le_bytes().to_vec(),
                "time" => 1.25f64.to_le_bytes().to_vec(),
                "step" => 0.5f64.to_le_bytes().to_vec(),
                "count" => 1u32.to_le_bytes().to_vec(),
                "payload" => 3.0f64.to_le_bytes().to_vec(),
                other => panic!("devices.md names a field {other} the protocol has not"),
            };
            assert_eq!(bytes, &want[..], "{line}");
            rows += 1;
        }
        assert_eq!(rows, 8, "the table's eight rows");
        assert_eq!(HEADER, 36);
    }

    #[test]
    fn a_refusal_carries_its_message() {
        let mut b = Vec::new();
        encode(&mut b, Kind::Refused, 3, 1.0, 0.0, &[], "no run started");
        let mut p = Packet::default();
        decode(&b, &mut p).unwrap();
        assert_eq!((p.kind, p.seq), (Some(Kind::Refused), 3));
        assert_eq!(p.message, "no run started");
    }

    #[test]
    fn a_malformed_datagram_is_refused_with_what_is_wrong() {
        let mut b = Vec::new();
        encode(&mut b, Kind::Reply, 1, 0.0, 0.0, &[1.0, 2.0], "");
        let mut p = Packet::default();
        let cases: [(Vec<u8>, &str); 5] = [
            (b[..20].to_vec(), "shorter than the 36-byte header"),
            ([b"XXXX", &b[4..]].concat(), "not 'ARMD'"),
            ([&b[..4], &[2, 0], &b[6..]].concat(), "version 2"),
            ([&b[..6], &[9, 0], &b[8..]].concat(), "kind 9"),
            (b[..b.len() - 1].to_vec(), "count 2 asks for 52 bytes"),
        ];
        for (bytes, says) in cases {
            let e = decode(&bytes, &mut p).unwrap_err();
            assert!(e.contains(says), "{e}");
        }
        // A forged count does not overflow or allocate.
        let mut forged = b.clone();
        forged[32..36].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(decode(&forged, &mut p).is_err());
    }
}
