//! The period N in use by the past-cycle modes (sections 4.1 and 4.4): a
//! constant 0.5 s, or the heart period the ECG detector measures (the mean
//! of its QRS, T and P periods), rounded to whole samples. A period outside
//! the bounds is taken for a detection miss and ignored ("some upper and
//! lower period boundaries were imposed in order to eliminate any misses by
//! the detection algorithm"); while the rhythm is flagged irregular the last
//! good period is held.

/// Period bounds in samples, already clamped to what the buffer holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bounds {
    /// Shortest period accepted.
    pub min: usize,
    /// Longest period accepted.
    pub max: usize,
}

impl Bounds {
    /// Bounds `[min_s, max_s]` seconds at `fs`, clamped to the samples a
    /// buffer of `buffer` samples can serve for a horizon of `horizon` and a
    /// delay compensation of `delay` samples: N ≥ T + 1 + D (the estimate of
    /// sample k + 1 + T reads sample k + 1 + T − N + D, which must be taken)
    /// and N ≤ buffer − 1 (y[k − N] must still be kept).
    pub fn new(
        min_s: f64,
        max_s: f64,
        fs: f64,
        buffer: usize,
        horizon: usize,
        delay: usize,
    ) -> Result<Bounds, String> {
        let floor = horizon + 1 + delay;
        let ceil = buffer.saturating_sub(1);
        if floor > ceil {
            return Err(format!(
                "a buffer of {buffer} samples cannot serve a horizon of {horizon} samples \
                 with a delay compensation of {delay}: it needs at least {} samples",
                floor + 1
            ));
        }
        if !(min_s.is_finite() && max_s.is_finite() && min_s < max_s) {
            return Err(format!(
                "period bounds [{min_s}, {max_s}] s must be finite with min < max"
            ));
        }
        let min = ((min_s * fs).round().max(0.0) as usize).clamp(floor, ceil);
        let max = ((max_s * fs).round().max(0.0) as usize).clamp(floor, ceil);
        if min >= max {
            return Err(format!(
                "period bounds [{min_s}, {max_s}] s are [{min}, {max}] samples once clamped to \
                 what a buffer of {buffer} samples holds ([{floor}, {ceil}]): nothing is left"
            ));
        }
        Ok(Bounds { min, max })
    }

    /// Whether `n` samples lie inside.
    pub fn contains(&self, n: usize) -> bool {
        (self.min..=self.max).contains(&n)
    }
}

/// What the ECG detector says of the rhythm at one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rhythm {
    /// The measured heart period (s); not positive while unknown.
    pub heart_period: f64,
    /// The rhythm is flagged irregular.
    pub irregular: bool,
}

/// Chooses N for the `constant` and `ecg` modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodTracker {
    bounds: Bounds,
    /// N in use (samples).
    n: usize,
    /// Whether a measured period has been taken.
    measured: bool,
}

impl PeriodTracker {
    /// Starts at `initial` samples (the constant period), clamped to the bounds.
    pub fn new(bounds: Bounds, initial: usize) -> PeriodTracker {
        PeriodTracker {
            bounds,
            n: initial.clamp(bounds.min, bounds.max),
            measured: false,
        }
    }

    /// N in use (samples).
    pub fn period(&self) -> usize {
        self.n
    }

    /// Whether N comes from the ECG.
    pub fn measured(&self) -> bool {
        self.measured
    }

    /// The bounds.
    pub fn bounds(&self) -> Bounds {
        self.bounds
    }

    /// Takes up the detector's period (4.4): rounded to samples, held while
    /// irregular, ignored outside the bounds.
    pub fn update(&mut self, rhythm: Rhythm, fs: f64) {
        if rhythm.irregular || !(rhythm.heart_period > 0.0 && rhythm.heart_period.is_finite()) {
            return;
        }
        let n = (rhythm.heart_period * fs).round();
        if n >= 0.0 && self.bounds.contains(n as usize) {
            self.n = n as usize;
            self.measured = true;
        }
    }

    /// Restores a saved period, checked against the bounds.
    pub fn restore(&mut self, n: usize, measured: bool) -> Result<(), String> {
        if !self.bounds.contains(n) {
            return Err(format!(
                "saved period {n} samples is outside the bounds [{}, {}]",
                self.bounds.min, self.bounds.max
            ));
        }
        self.n = n;
        self.measured = measured;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds() -> Bounds {
        Bounds::new(0.3, 0.64, 2000.0, 1300, 50, 0).unwrap()
    }

    #[test]
    fn bounds_are_clamped_to_the_buffer() {
        // 0.7 s at 2 kHz is 1400 samples; a 1300-sample buffer holds N ≤ 1299.
        let b = Bounds::new(0.01, 0.7, 2000.0, 1300, 50, 18).unwrap();
        assert_eq!(b, Bounds { min: 69, max: 1299 });
        let e = Bounds::new(0.3, 0.6, 2000.0, 60, 50, 18).unwrap_err();
        assert!(e.contains("at least 70 samples"), "{e}");
        assert!(Bounds::new(0.7, 0.8, 2000.0, 1300, 50, 0).is_err());
    }

    #[test]
    fn ecg_period_is_rounded_held_while_irregular_and_bounded() {
        let mut p = PeriodTracker::new(bounds(), 1000);
        assert_eq!((p.period(), p.measured()), (1000, false));
        p.update(
            Rhythm {
                heart_period: -1.0,
                irregular: false,
            },
            2000.0,
        );
        assert_eq!(p.period(), 1000);
        p.update(
            Rhythm {
                heart_period: 0.52013,
                irregular: false,
            },
            2000.0,
        );
        assert_eq!((p.period(), p.measured()), (1040, true));
        p.update(
            Rhythm {
                heart_period: 0.45,
                irregular: true,
            },
            2000.0,
        );
        assert_eq!(p.period(), 1040);
        // A missed beat doubles the period: outside the bounds, ignored.
        p.update(
            Rhythm {
                heart_period: 1.04,
                irregular: false,
            },
            2000.0,
        );
        assert_eq!(p.period(), 1040);
        assert!(p.restore(5000, true).is_err());
    }
}
