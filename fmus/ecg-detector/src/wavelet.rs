//! The causal dyadic wavelet transform ("algorithme à trous", Mallat and
//! Zhong 1992) with the quadratic-spline wavelet used by Bahoura et al. (1997)
//! and Martinez et al. (2004):
//!
//! `H(e^{jω}) = e^{jω/2} cos³(ω/2)` → h = [1, 3, 3, 1] / 8,
//! `G(e^{jω}) = 4j e^{jω/2} sin(ω/2)` → g = [2, −2],
//!
//! `W_{2^k} x = g_k * h_{k−1} * … * h_1 * x`, where the filters of level k
//! have 2^{k−1} − 1 zeros between their taps. Run causally (no advance), the
//! output of scale 2^k lags the signal by [`Dyadic::delay`] samples: the
//! half-length of the filter cascade, so a feature of the wavelet transform at
//! sample n belongs to the signal at n − delay(k).

use crate::state::Persist;
use armc_fmi2::{StateError, StateReader, StateWriter};

/// Scales 2^1 … 2^LEVELS.
pub const LEVELS: usize = 5;

const H: [f64; 4] = [0.125, 0.375, 0.375, 0.125];
const G: [f64; 2] = [2.0, -2.0];

/// A streaming transform: push one sample, get W_{2^1} … W_{2^5} for it.
#[derive(Clone, Debug, PartialEq)]
pub struct Dyadic {
    /// Per level, the ring of the approximation entering it (a_{k−1}).
    history: Vec<Vec<f64>>,
    pos: usize,
}

/// The history each level keeps: its filters span 3·2^{k−1} + 1 samples.
fn span(level: usize) -> usize {
    3 * (1 << level) + 1
}

impl Default for Dyadic {
    fn default() -> Dyadic {
        Dyadic::new()
    }
}

impl Dyadic {
    /// The samples pushed so far (modulo the word size).
    pub fn position(&self) -> u64 {
        self.pos as u64
    }

    /// A transform of a signal that was zero before its first sample.
    pub fn new() -> Dyadic {
        Dyadic {
            history: (0..LEVELS)
                .map(|k| vec![0.0; span(k).next_power_of_two()])
                .collect(),
            pos: 0,
        }
    }

    /// The delay (samples) of scale 2^k's output against the signal, k = 1…5:
    /// the centre of g_k * h_{k−1} * … * h_1.
    pub fn delay(k: usize) -> f64 {
        // h_i has 3·2^{i−1} + 1 taps (centre 1.5·2^{i−1}); g_k has 2^{k−1} + 1
        // (centre 0.5·2^{k−1}).
        let h: f64 = (1..k).map(|i| 1.5 * (1u64 << (i - 1)) as f64).sum();
        h + 0.5 * (1u64 << (k - 1)) as f64
    }

    /// Pushes sample `x`; returns W_{2^1} … W_{2^5} at this sample.
    pub fn push(&mut self, x: f64) -> [f64; LEVELS] {
        let mut out = [0.0; LEVELS];
        let mut a = x;
        for (k, ring) in self.history.iter_mut().enumerate() {
            let mask = ring.len() - 1;
            ring[self.pos & mask] = a;
            let step = 1usize << k;
            let at = |i: usize| ring[(self.pos.wrapping_sub(i * step)) & mask];
            out[k] = G[0] * at(0) + G[1] * at(1);
            a = H[0] * at(0) + H[1] * at(1) + H[2] * at(2) + H[3] * at(3);
        }
        self.pos = self.pos.wrapping_add(1);
        out
    }
}

impl Persist for Dyadic {
    fn save(&self, w: &mut StateWriter) {
        w.put_u64(self.pos as u64);
        for ring in &self.history {
            w.put_f64s(ring);
        }
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        // Its position is the count of samples pushed, checked by the
        // detector that owns it (`position`).
        self.pos = r.u64("wavelet position")? as usize;
        for ring in self.history.iter_mut() {
            *ring = r.f64s_exact(ring.len(), "wavelet history")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The direct route: build the filters of each scale by convolution and
    /// convolve the whole signal with them.
    fn direct(x: &[f64]) -> Vec<[f64; LEVELS]> {
        let upsample = |f: &[f64], s: usize| -> Vec<f64> {
            let mut v = vec![0.0; (f.len() - 1) * s + 1];
            for (i, c) in f.iter().enumerate() {
                v[i * s] = *c;
            }
            v
        };
        let conv = |a: &[f64], b: &[f64]| -> Vec<f64> {
            let mut v = vec![0.0; a.len() + b.len() - 1];
            for (i, x) in a.iter().enumerate() {
                for (j, y) in b.iter().enumerate() {
                    v[i + j] += x * y;
                }
            }
            v
        };
        let mut lows = vec![1.0];
        let mut filters = Vec::new();
        for k in 0..LEVELS {
            filters.push(conv(&lows, &upsample(&G, 1 << k)));
            lows = conv(&lows, &upsample(&H, 1 << k));
        }
        (0..x.len())
            .map(|n| {
                let mut w = [0.0; LEVELS];
                for (k, f) in filters.iter().enumerate() {
                    w[k] = f
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| *i <= n)
                        .map(|(i, c)| c * x[n - i])
                        .sum();
                }
                w
            })
            .collect()
    }

    #[test]
    fn streaming_equals_direct_convolution() {
        let x: Vec<f64> = (0..400)
            .map(|n| ((n * 37) % 101) as f64 / 50.0 - 1.0 + (n as f64 / 9.0).sin())
            .collect();
        let mut d = Dyadic::new();
        let got: Vec<[f64; LEVELS]> = x.iter().map(|v| d.push(*v)).collect();
        for (n, (a, b)) in got.iter().zip(direct(&x)).enumerate() {
            for k in 0..LEVELS {
                assert!((a[k] - b[k]).abs() < 1e-12, "n {n} scale 2^{}", k + 1);
            }
        }
    }

    /// Causality: changing samples after n changes no output at or before n.
    #[test]
    fn outputs_depend_on_the_past_only() {
        let x: Vec<f64> = (0..300).map(|n| (n as f64 * 0.3).cos()).collect();
        let mut y = x.clone();
        y[200..].iter_mut().for_each(|v| *v += 5.0);
        let (mut a, mut b) = (Dyadic::new(), Dyadic::new());
        for n in 0..300 {
            let (wa, wb) = (a.push(x[n]), b.push(y[n]));
            if n < 200 {
                assert_eq!(wa, wb, "n {n}");
            }
        }
    }

    /// The quadratic-spline wavelet is the derivative of a smoothing function.
    /// A step gives, at every scale, one extremum at the step plus the scale's
    /// delay, and nothing far from it. A unit ramp gives exactly 2^k at scale
    /// 2^k in steady state: the smoothing filters pass a ramp (shifted) and
    /// g_k differences it over 2^{k−1} samples with gain 2.
    #[test]
    fn ramp_and_step_responses() {
        let mut d = Dyadic::new();
        let mut w = [0.0; LEVELS];
        for n in 0..400 {
            w = d.push(n as f64);
        }
        for (k, wk) in w.iter().enumerate() {
            assert!(
                (wk - (1u64 << (k + 1)) as f64).abs() < 1e-9,
                "scale 2^{}: {wk}",
                k + 1
            );
        }
        let mut d = Dyadic::new();
        let resp: Vec<[f64; LEVELS]> = (0..200)
            .map(|n| d.push(if n >= 100 { 1.0 } else { 0.0 }))
            .collect();
        for k in 0..LEVELS {
            let (arg, _) = resp.iter().enumerate().fold((0, 0.0), |m, (n, w)| {
                if w[k].abs() > m.1 { (n, w[k].abs()) } else { m }
            });
            let expected = 100.0 + Dyadic::delay(k + 1);
            assert!(
                (arg as f64 - expected).abs() <= 1.0,
                "scale 2^{}: extremum at {arg}, expected {expected}",
                k + 1
            );
            assert!(resp[199][k].abs() < 1e-12);
        }
    }
}
