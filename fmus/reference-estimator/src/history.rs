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

    /// Writes the state.
    pub fn save(&self, w: &mut StateWriter) {
        w.put_u64(self.len);
        w.put_f64s(&self.values);
    }

    /// Reads what [`History::save`] wrote, into a history of the same capacity.
    pub fn load(&mut self, r: &mut StateReader<'_>, what: &str) -> Result<(), StateError> {
        self.len = r.u64(what)?;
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
