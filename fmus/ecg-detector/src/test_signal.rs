//! A synthetic test ECG with exactly known waves, for tests and benchmarks:
//! beats every `rr` seconds from t = 1 s, each a P wave (0.15 mV, σ 20 ms)
//! 160 ms before its R, a QRS (1.2 mV, σ 10 ms) and a T wave (0.3 mV,
//! σ 40 ms) 250 ms after it. (HeartMotion's ECGSYN signal is the realistic
//! synthetic ECG; this one has no variability at all.)

/// `seconds` of the train at `fs` Hz with beat interval `rr` (s): the samples
/// and the R-peak times (s).
pub fn beat_train(fs: f64, seconds: f64, rr: f64) -> (Vec<f64>, Vec<f64>) {
    let beats: Vec<f64> = (0..)
        .map(|k| 1.0 + rr * k as f64)
        .take_while(|b| *b < seconds + 1.0)
        .collect();
    (beats_at(fs, seconds, &beats), beats)
}

/// `seconds` of the same beats at `fs` Hz, with R peaks at the times
/// `beats` (s) instead of a fixed interval.
pub fn beats_at(fs: f64, seconds: f64, beats: &[f64]) -> Vec<f64> {
    let g = |d: f64, s: f64| (-d * d / (2.0 * s * s)).exp();
    (0..(seconds * fs) as usize)
        .map(|i| {
            let t = i as f64 / fs;
            beats
                .iter()
                .filter(|b| (t - **b).abs() < 1.0)
                .map(|b| {
                    0.15 * g(t - b + 0.16, 0.02)
                        + 1.2 * g(t - b, 0.01)
                        + 0.3 * g(t - b - 0.25, 0.04)
                })
                .sum()
        })
        .collect()
}
