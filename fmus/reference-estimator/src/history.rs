//! A bounded history of samples addressed by their absolute sample number:
//! the FIFO buffer of section 4.4 ("past heart position data were stored on
//! the fly into a FIFO buffer which was 1300 elements long").

use armc_fmi2::{StateError, StateReader, StateWriter};

/// The last `capacity` values of a sampled signal.
#[derive(Clone, Debug, PartialEq)]
pub struct History {
    values: Vec<f64>,
    /// Number of samples pushed so far; the newest has number `len − 1`.
    len: u64,
}

impl History {
    /// An empty history keeping `capacity` (≥ 1) samples.
    pub fn new(capacity: usize) -> History {
        History {
            values: vec![0.0; capacity.max(1)],
            len: 0,
        }
    }

    /// How many samples it keeps.
    pub fn capacity(&self) -> usize {
        self.values.len()
    }

    /// How many samples were pushed.
    pub fn pushed(&self) -> u64 {
        self.len
    }

    /// Appends the next sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        let n = self.values.len() as u64;
        self.values[(self.len % n) as usize] = x;
        self.len += 1;
    }

    /// Sample number `i`, if it is still kept. Before the first sample the
    /// oldest kept one stands in (a signal is taken as constant before it starts).
    #[inline]
    pub fn at(&self, i: i64) -> Option<f64> {
        let n = self.values.len() as i64;
        let newest = self.len as i64 - 1;
        if newest < 0 || i > newest || i <= newest - n {
            return None;
        }
        let i = i.max(0);
        Some(self.values[(i % n) as usize])
    }

    /// `at(i)`, or the oldest kept sample for older numbers (the newest for
    /// newer ones); 0 for an empty history.
    #[inline]
    pub fn at_clamped(&self, i: i64) -> f64 {
        let n = self.values.len() as i64;
        let newest = self.len as i64 - 1;
        if newest < 0 {
            return 0.0;
        }
        let i = i.clamp((newest - n + 1).max(0), newest);
        self.values[(i % n) as usize]
    }

    /// `out[i] = at_clamped(start + i)`, copied in at most two runs when the
    /// whole range is kept.
    pub fn copy_clamped(&self, start: i64, out: &mut [f64]) {
        let n = self.values.len() as i64;
        let newest = self.len as i64 - 1;
        let end = start + out.len() as i64 - 1;
        if newest < 0 || start < (newest - n + 1).max(0) || end > newest {
            for (i, o) in out.iter_mut().enumerate() {
                *o = self.at_clamped(start + i as i64);
            }
            return;
        }
        let first = (start % n) as usize;
        let run = out.len().min(self.values.len() - first);
        out[..run].copy_from_slice(&self.values[first..first + run]);
        let rest = out.len() - run;
        out[run..].copy_from_slice(&self.values[..rest]);
    }

    /// Writes the state.
    pub fn save(&self, w: &mut StateWriter) {
        w.put_u64(self.len);
        w.put_f64s(&self.values);
    }

    /// Reads what [`History::save`] wrote, into a history of the same capacity.
    pub fn load(&mut self, r: &mut StateReader<'_>, what: &str) -> Result<(), StateError> {
        let len = r.u64(what)?;
        // 2^53 samples are 142 000 years at 2 kHz: more is a forged state.
        if len > 1 << 53 {
            return Err(StateError(format!(
                "{what}: {len} samples is not a sample count"
            )));
        }
        self.len = len;
        self.values = r.f64s_exact(self.values.len(), what)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_last_capacity_samples() {
        let mut h = History::new(3);
        assert_eq!(h.at(0), None);
        for x in 0..5 {
            h.push(x as f64);
        }
        assert_eq!(h.at(4), Some(4.0));
        assert_eq!(h.at(2), Some(2.0));
        assert_eq!(h.at(1), None);
        assert_eq!(h.at(5), None);
        assert_eq!(h.at_clamped(-10), 2.0);
        assert_eq!(h.at_clamped(10), 4.0);
    }

    #[test]
    fn ranges_are_copied_as_read_one_by_one() {
        let mut h = History::new(7);
        for x in 0..19 {
            h.push(x as f64);
            for start in -3..22 {
                for len in 0..9 {
                    let mut a = vec![0.0; len];
                    h.copy_clamped(start, &mut a);
                    let b: Vec<f64> = (0..len).map(|i| h.at_clamped(start + i as i64)).collect();
                    assert_eq!(a, b, "{x} {start} {len}");
                }
            }
        }
    }

    #[test]
    fn before_the_first_sample_the_first_stands_in() {
        let mut h = History::new(10);
        h.push(7.0);
        h.push(8.0);
        assert_eq!(h.at(-3), Some(7.0));
    }

    #[test]
    fn state_round_trips() {
        let mut h = History::new(4);
        (0..6).for_each(|x| h.push(x as f64 * 0.1));
        let mut w = StateWriter::new();
        h.save(&mut w);
        let bytes = w.into_bytes();
        let mut g = History::new(4);
        g.load(&mut StateReader::new(&bytes), "h").unwrap();
        assert_eq!(g, h);
    }
}
