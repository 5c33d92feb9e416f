//! Spectral tools for the statistics of section 2.2: a radix-2 FFT, a
//! periodogram, and an ideal (FFT-domain) low-pass.

use std::f64::consts::PI;

/// In-place radix-2 FFT of (re, im); the length must be a power of two.
pub fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    assert!(n.is_power_of_two() && im.len() == n);
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (wr, wi) = ((ang * k as f64).cos(), (ang * k as f64).sin());
                let (a, b) = (start + k, start + k + len / 2);
                let (xr, xi) = (re[b] * wr - im[b] * wi, re[b] * wi + im[b] * wr);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}

/// The periodogram of `x` (mean removed, zero-padded to a power of two):
/// (frequencies in Hz, power).
pub fn periodogram(x: &[f64], fs: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len().next_power_of_two();
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut re: Vec<f64> = x
        .iter()
        .map(|v| v - mean)
        .chain(std::iter::repeat(0.0))
        .take(n)
        .collect();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    let f = (0..n / 2).map(|k| k as f64 * fs / n as f64).collect();
    let p = (0..n / 2).map(|k| re[k] * re[k] + im[k] * im[k]).collect();
    (f, p)
}

/// The frequency of the largest periodogram value in [lo, hi] Hz.
pub fn peak_in(f: &[f64], p: &[f64], lo: f64, hi: f64) -> f64 {
    f.iter()
        .zip(p)
        .filter(|(fk, _)| (lo..=hi).contains(*fk))
        .fold((f64::NAN, -1.0), |best, (fk, pk)| {
            if *pk > best.1 { (*fk, *pk) } else { best }
        })
        .0
}

/// `x` with every component above `cutoff` Hz removed (zero-phase, via the FFT
/// of `x` mirrored to avoid wrap-around jumps).
pub fn low_pass(x: &[f64], fs: f64, cutoff: f64) -> Vec<f64> {
    let m = x.len();
    let n = (2 * m).next_power_of_two();
    let mut re: Vec<f64> = x
        .iter()
        .copied()
        .chain(x.iter().rev().copied())
        .chain(std::iter::repeat(0.0))
        .take(n)
        .collect();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    for k in 0..n {
        let f = k.min(n - k) as f64 * fs / n as f64;
        if f > cutoff {
            re[k] = 0.0;
            im[k] = 0.0;
        }
    }
    // Inverse FFT by conjugation.
    im.iter_mut().for_each(|v| *v = -*v);
    fft(&mut re, &mut im);
    re.truncate(m);
    re.iter_mut().for_each(|v| *v /= n as f64);
    re
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fft_matches_the_direct_dft() {
        let x: Vec<f64> = (0..16).map(|k| ((k * k) % 7) as f64 - 2.5).collect();
        let (mut re, mut im) = (x.clone(), vec![0.0; 16]);
        fft(&mut re, &mut im);
        for k in 0..16 {
            let (mut r, mut i) = (0.0, 0.0);
            for (j, v) in x.iter().enumerate() {
                let a = -2.0 * PI * (j * k) as f64 / 16.0;
                r += v * a.cos();
                i += v * a.sin();
            }
            assert!((re[k] - r).abs() < 1e-12 && (im[k] - i).abs() < 1e-12);
        }
    }

    #[test]
    fn peaks_and_low_pass() {
        let fs = 256.0;
        let x: Vec<f64> = (0..4096)
            .map(|k| {
                let t = k as f64 / fs;
                (2.0 * PI * 2.0 * t).sin() + 0.1 * (2.0 * PI * 40.0 * t).sin()
            })
            .collect();
        let (f, p) = periodogram(&x, fs);
        assert!((peak_in(&f, &p, 1.0, 3.0) - 2.0).abs() < 0.07);
        let y = low_pass(&x, fs, 26.0);
        // What is left is the 2 Hz sine; the 40 Hz one (RMS 0.0707) is gone.
        let err: f64 =
            (y.iter().zip(&x).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / x.len() as f64).sqrt();
        assert!((err - 0.1 / 2f64.sqrt()).abs() < 0.005, "{err}");
    }
}
