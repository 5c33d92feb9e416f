//! The byte format of serialised FMU states: little-endian, length-prefixed,
//! versioned and check-summed, so that a state written by one process restores in
//! another and a corrupt or foreign buffer is refused with a reason.
//!
//! Layout (format version 1):
//! `"ARMCFMU2"`, u32 format version, GUID (u32 length + UTF-8), u32 model state
//! version, the layer's fields, the model's bytes (u32 length + bytes), and an
//! FNV-1a 64 checksum of everything before it.

use std::fmt;

/// The first eight bytes of every serialised state.
pub const MAGIC: &[u8; 8] = b"ARMCFMU2";
/// The layer's format version.
pub const FORMAT_VERSION: u32 = 1;

/// Why a serialised state could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct StateError(pub String);

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// Appends values to a state buffer.
#[derive(Default, Debug)]
pub struct StateWriter {
    bytes: Vec<u8>,
}

impl StateWriter {
    /// An empty buffer.
    pub fn new() -> StateWriter {
        StateWriter::default()
    }

    /// The bytes written so far.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }

    /// Raw bytes, no length prefix.
    pub fn put_raw(&mut self, bytes: &[u8]) {
        self.bytes.extend_from_slice(bytes);
    }

    /// One byte.
    pub fn put_u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    /// A u32.
    pub fn put_u32(&mut self, v: u32) {
        self.put_raw(&v.to_le_bytes());
    }

    /// A u64.
    pub fn put_u64(&mut self, v: u64) {
        self.put_raw(&v.to_le_bytes());
    }

    /// An i32.
    pub fn put_i32(&mut self, v: i32) {
        self.put_raw(&v.to_le_bytes());
    }

    /// A bool as one byte.
    pub fn put_bool(&mut self, v: bool) {
        self.put_u8(u8::from(v));
    }

    /// An f64, bit for bit.
    pub fn put_f64(&mut self, v: f64) {
        self.put_u64(v.to_bits());
    }

    /// A length (as u32).
    pub fn put_len(&mut self, n: usize) {
        self.put_u32(u32::try_from(n).expect("state sections are far below 4 GiB"));
    }

    /// A length-prefixed slice of f64.
    pub fn put_f64s(&mut self, v: &[f64]) {
        self.put_len(v.len());
        v.iter().for_each(|x| self.put_f64(*x));
    }

    /// A length-prefixed byte string.
    pub fn put_bytes(&mut self, v: &[u8]) {
        self.put_len(v.len());
        self.put_raw(v);
    }

    /// A length-prefixed UTF-8 string.
    pub fn put_str(&mut self, v: &str) {
        self.put_bytes(v.as_bytes());
    }

    /// Appends the FNV-1a 64 checksum of everything written so far.
    pub fn finish_with_checksum(mut self) -> Vec<u8> {
        let sum = fnv1a64(&self.bytes);
        self.put_u64(sum);
        self.bytes
    }
}

/// Reads values back in the order they were written.
#[derive(Debug)]
pub struct StateReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    /// A reader over `bytes`.
    pub fn new(bytes: &'a [u8]) -> StateReader<'a> {
        StateReader { bytes, pos: 0 }
    }

    /// Checks and strips the trailing checksum written by
    /// [`StateWriter::finish_with_checksum`].
    pub fn with_checksum(bytes: &'a [u8]) -> Result<StateReader<'a>, StateError> {
        if bytes.len() < 8 {
            return Err(StateError(format!(
                "serialized FMU state has {} bytes, fewer than its 8-byte checksum",
                bytes.len()
            )));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let stored = u64::from_le_bytes(sum.try_into().expect("8 bytes"));
        let actual = fnv1a64(body);
        if stored != actual {
            return Err(StateError(format!(
                "serialized FMU state is corrupt: checksum {stored:#018x} stored, {actual:#018x} computed"
            )));
        }
        Ok(StateReader::new(body))
    }

    /// Bytes not yet read.
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// `n` raw bytes.
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], StateError> {
        if self.remaining() < n {
            return Err(StateError(format!(
                "serialized FMU state is truncated: {what} needs {n} bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            )));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], StateError> {
        Ok(self.take(N, what)?.try_into().expect("length checked"))
    }

    /// One byte.
    pub fn u8(&mut self, what: &str) -> Result<u8, StateError> {
        Ok(self.array::<1>(what)?[0])
    }

    /// A u32.
    pub fn u32(&mut self, what: &str) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    /// A u64.
    pub fn u64(&mut self, what: &str) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }

    /// An i32.
    pub fn i32(&mut self, what: &str) -> Result<i32, StateError> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }

    /// A bool written as one byte 0 or 1.
    pub fn bool(&mut self, what: &str) -> Result<bool, StateError> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError(format!(
                "serialized FMU state: {what} is {b}, not a boolean"
            ))),
        }
    }

    /// An f64.
    pub fn f64(&mut self, what: &str) -> Result<f64, StateError> {
        Ok(f64::from_bits(self.u64(what)?))
    }

    /// A length written by [`StateWriter::put_len`], checked against `expected`.
    pub fn len_exact(&mut self, expected: usize, what: &str) -> Result<(), StateError> {
        let n = self.u32(what)? as usize;
        if n != expected {
            return Err(StateError(format!(
                "serialized FMU state has {n} {what}, this FMU has {expected}"
            )));
        }
        Ok(())
    }

    /// A length-prefixed slice of f64 of exactly `expected` elements.
    pub fn f64s_exact(&mut self, expected: usize, what: &str) -> Result<Vec<f64>, StateError> {
        self.len_exact(expected, what)?;
        (0..expected).map(|_| self.f64(what)).collect()
    }

    /// A length-prefixed byte string.
    pub fn bytes(&mut self, what: &str) -> Result<&'a [u8], StateError> {
        let n = self.u32(what)? as usize;
        self.take(n, what)
    }

    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, what: &str) -> Result<&'a str, StateError> {
        let b = self.bytes(what)?;
        std::str::from_utf8(b)
            .map_err(|e| StateError(format!("serialized FMU state: {what} is not UTF-8: {e}")))
    }

    /// Fails unless every byte was read.
    pub fn finish(&self, what: &str) -> Result<(), StateError> {
        if self.remaining() != 0 {
            return Err(StateError(format!(
                "serialized FMU state has {} unexpected bytes after {what}",
                self.remaining()
            )));
        }
        Ok(())
    }
}

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_checksum() {
        let mut w = StateWriter::new();
        w.put_f64(-0.0);
        w.put_f64s(&[1.5, f64::MIN_POSITIVE]);
        w.put_str("tau");
        w.put_bool(true);
        let bytes = w.finish_with_checksum();
        let mut r = StateReader::with_checksum(&bytes).unwrap();
        assert_eq!(r.f64("a").unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.f64s_exact(2, "b").unwrap(), vec![1.5, f64::MIN_POSITIVE]);
        assert_eq!(r.str("c").unwrap(), "tau");
        assert!(r.bool("d").unwrap());
        r.finish("all").unwrap();
    }

    #[test]
    fn corruption_and_truncation_are_reported() {
        let mut w = StateWriter::new();
        w.put_u32(7);
        let mut bytes = w.finish_with_checksum();
        bytes[0] ^= 1;
        assert!(
            StateReader::with_checksum(&bytes)
                .unwrap_err()
                .0
                .contains("corrupt")
        );
        let mut r = StateReader::new(&[1, 2]);
        assert!(r.u32("x").unwrap_err().0.contains("truncated"));
    }

    #[test]
    fn fnv_reference_values() {
        // Published FNV-1a 64 test vectors (Fowler/Noll/Vo): "" and "a".
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
    }
}
