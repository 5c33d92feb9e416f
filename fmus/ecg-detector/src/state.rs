//! The detector's state as bytes, for the FMU's serialized state: each part
//! writes its fields in order and reads them back into a part built with the
//! same settings (the settings come from the FMU's parameters, which the
//! layer saves). Everything is written bit-exactly, so a restored detector
//! continues exactly as the saved one would have.

use std::collections::VecDeque;

use armc_fmi2::{StateError, StateReader, StateWriter};

/// A part of the detector that can be saved and restored.
pub trait Persist {
    /// Writes the state.
    fn save(&self, w: &mut StateWriter);
    /// Reads what [`Persist::save`] wrote into `self` (built with the same
    /// settings).
    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError>;
}

/// Appends `x` to a history of at most `n` numbers, dropping the oldest.
pub fn push_bounded(q: &mut VecDeque<f64>, x: f64, n: usize) {
    q.push_back(x);
    if q.len() > n {
        q.pop_front();
    }
}

/// Writes a queue of numbers (length first).
pub fn put_deque(w: &mut StateWriter, v: &VecDeque<f64>) {
    w.put_u64(v.len() as u64);
    v.iter().for_each(|x| w.put_f64(*x));
}

/// Reads a queue of at most `max` numbers.
pub fn get_deque(
    r: &mut StateReader<'_>,
    max: usize,
    what: &str,
) -> Result<VecDeque<f64>, StateError> {
    let n = r.u64(what)?;
    if n > max as u64 {
        return Err(StateError(format!(
            "{what}: {n} values, more than the {max} the detector keeps"
        )));
    }
    (0..n).map(|_| r.f64(what)).collect()
}

/// Writes an optional tuple of numbers: a flag, then the values (zeros if absent).
pub fn put_opt<const N: usize>(w: &mut StateWriter, v: Option<[f64; N]>) {
    w.put_bool(v.is_some());
    v.unwrap_or([0.0; N]).iter().for_each(|x| w.put_f64(*x));
}

/// Reads what [`put_opt`] wrote.
pub fn get_opt<const N: usize>(
    r: &mut StateReader<'_>,
    what: &str,
) -> Result<Option<[f64; N]>, StateError> {
    let some = r.bool(what)?;
    let mut v = [0.0; N];
    for x in v.iter_mut() {
        *x = r.f64(what)?;
    }
    Ok(some.then_some(v))
}

/// Checks a counter read from a state against the value the rest of the
/// state implies (a restored count drives the loops of the next step: one
/// that disagrees would make them run for hours, or index past a window).
pub fn expect_count(what: &str, read: u64, implied: u64) -> Result<(), StateError> {
    if read == implied {
        Ok(())
    } else {
        Err(StateError(format!(
            "{what}: {read} in the state, where the rest of the state implies {implied}"
        )))
    }
}

/// Checks that a sample index read from a state is not in the future of the
/// `n` samples made so far.
pub fn expect_at_most(what: &str, index: u64, n: u64) -> Result<(), StateError> {
    if index <= n {
        Ok(())
    } else {
        Err(StateError(format!(
            "{what}: sample {index} in the state, after the {n} samples made so far"
        )))
    }
}

/// A sample counter stored as a number in a tuple of [`put_opt`].
pub fn count_of(x: f64, what: &str) -> Result<u64, StateError> {
    if x >= 0.0 && x.fract() == 0.0 && x < 2f64.powi(53) {
        Ok(x as u64)
    } else {
        Err(StateError(format!("{what}: {x} is not a sample count")))
    }
}
