//! The past-cycle modes on signals with exact answers (issue 10, item 4):
//! the composition the estimator runs, [`PeriodTracker`] choosing N and
//! [`past_cycle::predict`] applying (4.1)-(4.3), on a history of the signal.

use reference_estimator::history::History;
use reference_estimator::past_cycle::{correction_weights, predict};
use reference_estimator::period::{Bounds, PeriodTracker, Rhythm};

const FS: f64 = 2000.0;
const T: usize = 50;

/// A beat-like periodic waveform of unit phase period.
fn wave(phase: f64) -> f64 {
    let p = phase.rem_euclid(1.0);
    (2.0 * std::f64::consts::PI * p).sin() + 0.4 * (4.0 * std::f64::consts::PI * p + 0.7).cos()
}

fn bounds() -> Bounds {
    Bounds::new(0.3, 0.64, FS, 1300, T, 0).unwrap()
}

/// Samples 0..=last of `signal` into a history, the detector reporting
/// `reported(j)` samples as the period after each; returns the history and
/// the ecg mode's period.
fn run_ecg(
    last: i64,
    signal: impl Fn(i64) -> f64,
    reported: impl Fn(i64) -> usize,
) -> (History, usize) {
    let mut tracker = PeriodTracker::new(bounds(), 1000);
    let mut y = History::new(1300);
    for j in 0..=last {
        y.push(signal(j));
        let rhythm = Rhythm {
            heart_period: reported(j) as f64 / FS,
            irregular: false,
        };
        tracker.update(rhythm, FS);
    }
    (y, tracker.period())
}

/// The largest error of the estimates at sample k against `truth`.
fn max_error(y: &History, n: usize, truth: impl Fn(i64) -> f64) -> f64 {
    let f = correction_weights(T, 6.0);
    let mut out = vec![0.0; T + 1];
    predict(y, n, 0, &f, 0.0, &mut out);
    let k = y.pushed() as i64 - 1;
    out.iter()
        .enumerate()
        .map(|(m, o)| (o - truth(k + 1 + m as i64)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn ecg_mode_predicts_a_periodic_signal_exactly_at_any_period_inside_the_bounds() {
    // Periods from the shortest to the longest a 1300-sample buffer serves.
    for n in [bounds().min + 1, 700, 1000, 1177, bounds().max] {
        let s = |j: i64| wave(j as f64 / n as f64);
        let (y, period) = run_ecg(3 * n as i64, s, |_| n);
        assert_eq!(period, n);
        assert!(max_error(&y, period, s) < 1e-12, "n = {n}");
    }
}

/// A signal of period `n1` up to sample `k0`, then of period `n2`, with the
/// phase continuous at `k0`.
fn switched(j: i64, k0: i64, n1: f64, n2: f64) -> f64 {
    if j < k0 {
        wave((j - k0) as f64 / n1)
    } else {
        wave((j - k0) as f64 / n2)
    }
}

#[test]
fn a_step_change_of_period_is_followed_within_one_beat() {
    // The period steps from 1000 to 1100 samples at k0. The detector reports
    // a beat's period when the beat ends, so the new period arrives one beat
    // (1100 samples) after the change; from the next sample on, when
    // y[k − N] is of the new beat too, the ecg mode is exact again, while the
    // constant mode (N = 1000) is not.
    let (k0, n1, n2) = (3000i64, 1000usize, 1100usize);
    let s = |j: i64| switched(j, k0, n1 as f64, n2 as f64);
    let reported = |j: i64| if j >= k0 + n2 as i64 - 1 { n2 } else { n1 };
    let (y, period) = run_ecg(k0 + n2 as i64, s, reported);
    assert_eq!(period, n2);
    assert!(max_error(&y, period, s) < 1e-12);
    let constant = max_error(&y, n1, s);
    // 0.057 here: over 25 ms the offset correction hides most of the phase error.
    assert!(constant > 0.01, "{constant}");
}

#[test]
fn with_the_period_lagging_by_one_beat_the_error_is_bounded_as_computed_by_hand() {
    // The signal runs at period n2 = 1050 while the detector still reports
    // n1 = 1000 (one beat late). Sample j − n1 of a signal of period n2 is
    // the signal at sample j with its phase advanced by δ = 2π (n2 − n1)/n2,
    // so for a signal with amplitude A_h at harmonic h,
    //   |y[j − n1] − y[j]| ≤ Σ_h A_h · 2 |sin(h δ / 2)|  =: e,
    // and (4.3)'s error at m is (y[k+1+m−N] − y[k+1+m]) + f[m] (y[k] − y[k−N]),
    // at most (1 + f[m]) e ≤ 2 e. For wave(): A_1 = 1, A_2 = 0.4.
    let (k0, n1, n2) = (3000i64, 1000usize, 1050usize);
    let s = |j: i64| switched(j, k0, n1 as f64, n2 as f64);
    let delta = 2.0 * std::f64::consts::PI * (n2 - n1) as f64 / n2 as f64;
    let e = 2.0 * (delta / 2.0).sin().abs() + 0.4 * 2.0 * delta.sin().abs();
    let f = correction_weights(T, 6.0);
    let mut y = History::new(1300);
    let mut worst: f64 = 0.0;
    for j in 0..(k0 + 4 * n2 as i64) {
        y.push(s(j));
        if j >= k0 + n1 as i64 {
            let err = max_error(&y, n1, s);
            worst = worst.max(err);
            // The bound at each m, checked on the worst m.
            assert!(
                err <= (1.0 + f[0]) * e + 1e-12,
                "j = {j}: {err} > {}",
                2.0 * e
            );
        }
    }
    // The bound is not loose by orders of magnitude: the error reaches a
    // good part of it.
    assert!(worst > 0.25 * 2.0 * e, "{worst} against {}", 2.0 * e);
}
