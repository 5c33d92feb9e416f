//! For models that sample their inputs at a fixed rate: which samples a
//! communication step takes. A step from t to t + h takes the samples n with
//! t ≤ t₀ + n / fs < t + h, the inputs held over the step, so with h = 1/fs
//! every step takes one sample, and any other step (odd, varying, or a
//! last step of 1e-13 s from a master that accumulates time) takes the
//! samples that fall inside it, possibly none.

use crate::model::StepError;

/// A step holds its inputs over at most this many samples (an hour at 2 kHz
/// is 7.2 M): longer steps are refused rather than computed for minutes.
pub const MAX_SAMPLES_PER_STEP: f64 = 1e7;

/// How many samples the step from `t` by `h` takes at rate `fs` (start time
/// `t0`), `taken` samples having been taken before it. Refused when that is
/// more than [`MAX_SAMPLES_PER_STEP`].
pub fn samples_in_step(t: f64, h: f64, t0: f64, fs: f64, taken: u64) -> Result<u64, StepError> {
    // The samples n with t0 + n / fs < t + h (the tolerance absorbs t = n·h rounding).
    let end = (t + h - t0) * fs - 1e-6;
    if end - taken as f64 > MAX_SAMPLES_PER_STEP {
        return Err(StepError::Rejected(format!(
            "a step of {h} s at t = {t} s would take {:.0} input samples at {fs} Hz; \
             the inputs are held over a step, so take steps of at most {} s",
            end - taken as f64,
            MAX_SAMPLES_PER_STEP / fs
        )));
    }
    Ok((end.ceil().max(0.0) as u64).saturating_sub(taken))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_odd_and_tiny_steps() {
        let fs = 2000.0;
        // One sample per step of 1/fs, also far from t0 = 0.
        assert_eq!(samples_in_step(0.0, 0.0005, 0.0, fs, 0).unwrap(), 1);
        assert_eq!(
            samples_in_step(1000.0, 0.0005, 0.0, fs, 2_000_000).unwrap(),
            1
        );
        // 0.3 ms steps take 0 or 1 sample: samples 0 (t = 0) and 1 (t = 0.5 ms)
        // fall in [0, 0.3) and [0.3, 0.6).
        assert_eq!(samples_in_step(0.0, 0.0003, 0.0, fs, 0).unwrap(), 1);
        assert_eq!(samples_in_step(0.0003, 0.0003, 0.0, fs, 1).unwrap(), 1);
        assert_eq!(samples_in_step(0.0006, 0.0003, 0.0, fs, 2).unwrap(), 0);
        // A last step of 1e-13 s takes nothing; a step of 1 ms two.
        assert_eq!(
            samples_in_step(2.0 - 1e-13, 1e-13, 0.0, fs, 4000).unwrap(),
            0
        );
        assert_eq!(samples_in_step(1.0, 0.001, 0.0, fs, 2000).unwrap(), 2);
        // An hour and more in one step is refused.
        let e = samples_in_step(0.0, 1e4, 0.0, fs, 0).unwrap_err();
        assert!(matches!(e, StepError::Rejected(m) if m.contains("at most 5000 s")));
    }
}
