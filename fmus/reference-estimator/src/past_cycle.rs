//! The past-cycle estimator of sections 4.1 and 4.4: the last heartbeat
//! cycle, N samples back, shifted onto the current position by an offset
//! that fades out over the horizon T:
//!
//! ```text
//! y_err[k]     = y[k] − y[k − N]                          (4.1)
//! f[m]         = 1 − (m / T)^p                            (4.2)
//! y_est[k + m] = y[k + m − N] + f[m] · y_err[k]           (4.3)
//! ```
//!
//! Here k is the last sample taken and the outputs are for the samples after
//! it: output m (m = 0..T) is the estimate of sample k + 1 + m, with weight
//! f[m], so that output 0 is the next sample and output T is T + 1 ahead.
//! With a delay compensation of D samples the past cycle is read D samples
//! later, y[k + 1 + m − N + D]: the signal y is the noise filter's output,
//! which lags the motion by the filter's group delay, and reading ahead in
//! the past cycle by that delay predicts the motion rather than its filtered
//! copy (D = 0 gives the thesis's equations exactly).

use crate::history::History;

/// The correction weights f[m] = 1 − (m/T)^p for m = 0..T (4.2).
pub fn correction_weights(horizon: usize, order: f64) -> Vec<f64> {
    (0..=horizon)
        .map(|m| {
            if horizon == 0 {
                1.0
            } else {
                1.0 - (m as f64 / horizon as f64).powf(order)
            }
        })
        .collect()
}

/// y_err[k] = y[k] − y[k − N]   (4.1), k the last sample taken.
fn offset(y: &History, n: usize) -> f64 {
    let k = y.pushed() as i64 - 1;
    y.at_clamped(k) - y.at_clamped(k - n as i64)
}

/// The estimate of sample k + 1 + m alone, with the weight `f_m` = f[m].
pub fn estimate(y: &History, n: usize, d: usize, f_m: f64, m: usize) -> f64 {
    let k = y.pushed() as i64 - 1;
    y.at_clamped(k + 1 + m as i64 - n as i64 + d as i64) + f_m * offset(y, n)
}

/// Writes the estimates of samples k + 1 .. k + 1 + T into `out` (length
/// T + 1, weights `f` of the same length) from the history `y`, period `n`
/// and delay compensation `d` samples; needs n ≥ T + 1 + d (the caller's
/// period bounds guarantee it).
pub fn predict(y: &History, n: usize, d: usize, f: &[f64], out: &mut [f64]) {
    let k = y.pushed() as i64 - 1;
    let y_err = offset(y, n);
    // y_est[k + 1 + m] = y[k + 1 + m − N + D] + f[m] y_err[k]   (4.3)
    y.copy_clamped(k + 1 - n as i64 + d as i64, out);
    for (o, f) in out.iter_mut().zip(f) {
        *o += f * y_err;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_fall_from_one_to_zero() {
        let f = correction_weights(50, 6.0);
        assert_eq!(f.len(), 51);
        assert_eq!(f[0], 1.0);
        assert_eq!(f[50], 0.0);
        // f[25] = 1 − 0.5⁶ (4.2).
        assert!((f[25] - (1.0 - 0.015625)).abs() < 1e-15);
    }

    #[test]
    fn periodic_signal_is_predicted_exactly_after_one_cycle() {
        // Period 1000 samples (0.5 s at 2 kHz): the past cycle is the future.
        let n = 1000;
        let s = |i: i64| {
            (2.0 * std::f64::consts::PI * i as f64 / n as f64).sin()
                + 0.3 * (4.0 * std::f64::consts::PI * i as f64 / n as f64 + 1.0).cos()
        };
        let mut y = History::new(1300);
        let f = correction_weights(50, 6.0);
        let mut out = vec![0.0; 51];
        for i in 0..2500 {
            y.push(s(i));
        }
        predict(&y, n, 0, &f, &mut out);
        for (m, o) in out.iter().enumerate() {
            assert!((o - s(2500 + m as i64)).abs() < 1e-12, "m = {m}");
        }
    }

    #[test]
    fn an_offset_is_corrected_fully_at_first_and_not_at_the_horizon() {
        // A periodic signal that jumped by 1 since the last cycle: output m
        // carries f[m] of the jump.
        let n = 800;
        let mut y = History::new(1300);
        for i in 0..2000 {
            y.push(if i >= 1500 { 1.0 } else { 0.0 });
        }
        let f = correction_weights(50, 6.0);
        let mut out = vec![0.0; 51];
        predict(&y, n, 0, &f, &mut out);
        for m in 0..=50 {
            assert!((out[m] - f[m]).abs() < 1e-12, "m = {m}");
        }
    }
}
