//! Causal resampling to the detectors' working rate: each working sample is
//! linearly interpolated between the two input samples around it, as soon as
//! the later one arrives.

use crate::qrs::WORKING_RATE;
use crate::state::{Persist, expect_count};
use armc_fmi2::{StateError, StateReader, StateWriter};

/// The resampler's state.
#[derive(Clone, Debug, PartialEq)]
pub struct Resampler {
    fs: f64,
    input_n: u64,
    prev: f64,
    next_work: u64,
}

/// The working samples an input sample makes due (copies, no borrow).
#[derive(Clone, Debug)]
pub struct Due {
    prev: f64,
    x: f64,
    t_in: f64,
    fs: f64,
    first: bool,
    from: u64,
    to: u64,
}

impl Iterator for Due {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        if self.from >= self.to {
            return None;
        }
        let tw = self.from as f64 / WORKING_RATE;
        let u = if self.first {
            1.0
        } else {
            1.0 - (self.t_in - tw) * self.fs
        };
        self.from += 1;
        Some(self.prev + u.clamp(0.0, 1.0) * (self.x - self.prev))
    }
}

impl Resampler {
    /// A resampler from `fs` Hz.
    pub fn new(fs: f64) -> Resampler {
        Resampler {
            fs,
            input_n: 0,
            prev: 0.0,
            next_work: 0,
        }
    }

    /// Pushes input sample `x`; returns its time (s) and the working samples
    /// due now (those at or before it).
    pub fn push(&mut self, x: f64) -> (f64, Due) {
        let t_in = self.input_n as f64 / self.fs;
        let first = self.input_n == 0;
        let from = self.next_work;
        while self.next_work as f64 / WORKING_RATE <= t_in + 1e-12 {
            self.next_work += 1;
        }
        let due = Due {
            prev: if first { x } else { self.prev },
            x,
            t_in,
            fs: self.fs,
            first,
            from,
            to: self.next_work,
        };
        self.prev = x;
        self.input_n += 1;
        (t_in, due)
    }

    /// Working samples made so far.
    pub fn working_samples(&self) -> u64 {
        self.next_work
    }

    /// The working samples made once `inputs` input samples have been pushed:
    /// the least m with m / WORKING_RATE > (inputs − 1) / fs (the condition of
    /// [`Resampler::push`]), found in a few steps from its estimate.
    fn working_after(&self, inputs: u64) -> u64 {
        if inputs == 0 {
            return 0;
        }
        let t_in = (inputs - 1) as f64 / self.fs + 1e-12;
        let mut m = (t_in * WORKING_RATE).floor().max(0.0) as u64;
        while m > 0 && (m - 1) as f64 / WORKING_RATE > t_in {
            m -= 1;
        }
        while m as f64 / WORKING_RATE <= t_in {
            m += 1;
        }
        m
    }

    /// Checks a restored resampler against the `inputs` samples the detector
    /// has taken: its input count must be that, and its working count what
    /// that many inputs make.
    pub fn check_counts(&self, inputs: u64) -> Result<(), StateError> {
        expect_count("resampler input count", self.input_n, inputs)?;
        expect_count(
            "resampler working count",
            self.next_work,
            self.working_after(inputs),
        )
    }
}

impl Persist for Resampler {
    fn save(&self, w: &mut StateWriter) {
        w.put_u64(self.input_n);
        w.put_f64(self.prev);
        w.put_u64(self.next_work);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.input_n = r.u64("resampler input count")?;
        self.prev = r.f64("resampler last input")?;
        self.next_work = r.u64("resampler working count")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ramp_resamples_to_the_ramp() {
        // 360 Hz → 250 Hz: the ramp x = t comes out as x = m / 250 exactly.
        let mut r = Resampler::new(360.0);
        let mut out = Vec::new();
        for i in 0..720 {
            let (_, due) = r.push(i as f64 / 360.0);
            out.extend(due);
        }
        assert_eq!(out.len() as u64, r.working_samples());
        for (m, v) in out.iter().enumerate() {
            assert!((v - m as f64 / 250.0).abs() < 1e-12, "{m}: {v}");
        }
    }
}
