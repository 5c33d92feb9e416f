//! The motion of the point of interest (POI) on the LAD, in the
//! sonomicrometer's base frame (mm): breathing plus a beat-shaped heartbeat.
//!
//! - Breathing (section 2.2: the 0.37 Hz mode): a fixed direction times
//!   sin(ωt) + β sin(2ωt + ψ) (inspiration and expiration unequal), scaled to a
//!   3-D RMS of `breathing_rms` (2.86 mm in section 2.2).
//! - Heartbeat: driven by the mechanical phase φ ∈ [0, 1) of the beat, which
//!   starts an electromechanical delay after the R wave (150-200 ms, section
//!   4.2): a systolic excursion and a smaller diastolic one (two periodic
//!   Gaussian bumps, each along its own direction), so the motion has the
//!   2.0 Hz fundamental and the 4.0 Hz harmonic of Figure 2.2, and a rest
//!   period late in the cycle (coronary rest, 65-112 ms, NOTES section 7). Its
//!   amplitude follows lung volume: 1 + m (v(t) − ½). Scaled to a 3-D RMS of
//!   `heartbeat_rms` (4.18 mm).
//! - A premature ventricular beat contracts weaker (55 %) and more slowly.

use std::f64::consts::PI;

// The three directions spread the motion over the axes so that no axis
// exceeds the 12 mm peak to peak of the thesis's data (6.1, [50]) while the
// 3-D peak from the mean stays at its 12.1 mm (2.2): chosen by a random
// search over unit vectors minimising the largest per-axis range.
/// Systolic bump: centre and width (fractions of the cycle), direction.
const SYSTOLE: (f64, f64, [f64; 3]) = (0.26, 0.07, [-0.71, -0.14, 0.69]);
/// Diastolic bump.
const DIASTOLE: (f64, f64, [f64; 3]) = (0.60, 0.075, [-0.98, -0.18, -0.07]);
/// Breathing direction (unit after normalisation), 2nd-harmonic share and phase.
const BREATHING: ([f64; 3], f64, f64) = ([0.22, 0.96, -0.15], 0.3, 0.8);
/// Weaker, slower contraction of a premature ventricular beat.
const PVC_AMPLITUDE: f64 = 0.55;
const PVC_WIDTH: f64 = 1.3;

/// The motion model.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionModel {
    omega: f64,
    breathing_scale: f64,
    beat_scale: f64,
    modulation: f64,
    /// Electromechanical delay (s).
    pub delay: f64,
    beat_mean: [f64; 3],
}

fn periodic_bump(phi: f64, centre: f64, width: f64) -> f64 {
    let d = (phi - centre + 0.5).rem_euclid(1.0) - 0.5;
    (-d * d / (2.0 * width * width)).exp()
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

fn raw_beat(phi: f64, width_factor: f64) -> [f64; 3] {
    let (c1, w1, d1) = SYSTOLE;
    let (c2, w2, d2) = DIASTOLE;
    let (g1, g2) = (
        periodic_bump(phi, c1, w1 * width_factor),
        0.45 * periodic_bump(phi, c2, w2 * width_factor),
    );
    let (d1, d2) = (unit(d1), unit(d2));
    [0, 1, 2].map(|i| g1 * d1[i] + g2 * d2[i])
}

impl MotionModel {
    /// Breathing at `respiration` Hz with 3-D RMS `breathing_rms` (mm);
    /// heartbeat with 3-D RMS `heartbeat_rms` (mm), amplitude modulation `m`,
    /// electromechanical delay `delay` (s).
    pub fn new(
        respiration: f64,
        breathing_rms: f64,
        heartbeat_rms: f64,
        m: f64,
        delay: f64,
    ) -> MotionModel {
        let (_, beta, _) = BREATHING;
        let breathing_scale = breathing_rms / ((1.0 + beta * beta) / 2.0).sqrt();
        // The beat's cycle mean and RMS, by quadrature over one cycle.
        let n = 4096;
        let mut mean = [0.0; 3];
        for k in 0..n {
            let b = raw_beat(k as f64 / n as f64, 1.0);
            (0..3).for_each(|i| mean[i] += b[i] / n as f64);
        }
        let ms: f64 = (0..n)
            .map(|k| {
                let b = raw_beat(k as f64 / n as f64, 1.0);
                (0..3).map(|i| (b[i] - mean[i]).powi(2)).sum::<f64>()
            })
            .sum::<f64>()
            / n as f64;
        // E[(1 + m (v − ½))²] = 1 + m²/8 for v = ½ (1 + sin ωt).
        let beat_scale = heartbeat_rms / (ms * (1.0 + m * m / 8.0)).sqrt();
        MotionModel {
            omega: 2.0 * PI * respiration,
            breathing_scale,
            beat_scale,
            modulation: m,
            delay,
            beat_mean: mean,
        }
    }

    /// Breathing displacement at `t` (mm).
    pub fn breathing(&self, t: f64) -> [f64; 3] {
        let (dir, beta, psi) = BREATHING;
        let s = (self.omega * t).sin() + beta * (2.0 * self.omega * t + psi).sin();
        unit(dir).map(|d| self.breathing_scale * d * s)
    }

    /// Lung volume, 0 (expired) to 1 (inspired).
    pub fn lung_volume(&self, t: f64) -> f64 {
        0.5 * (1.0 + (self.omega * t).sin())
    }

    /// Heartbeat displacement at mechanical phase `phi` of a beat (mm), at
    /// time `t` (for the lung-volume modulation).
    pub fn heartbeat(&self, phi: f64, ectopic: bool, t: f64) -> [f64; 3] {
        let (width, amp) = if ectopic {
            (PVC_WIDTH, PVC_AMPLITUDE)
        } else {
            (1.0, 1.0)
        };
        let raw = raw_beat(phi, width);
        let a = self.beat_scale * amp * (1.0 + self.modulation * (self.lung_volume(t) - 0.5));
        [0, 1, 2].map(|i| a * (raw[i] - self.beat_mean[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn breathing_has_the_requested_rms_and_frequency() {
        let m = MotionModel::new(0.37, 2.86, 4.18, 0.2, 0.175);
        let n = 100_000;
        let period = 1.0 / 0.37;
        let ms: f64 = (0..n)
            .map(|k| {
                m.breathing(k as f64 * period / n as f64)
                    .iter()
                    .map(|v| v * v)
                    .sum::<f64>()
            })
            .sum::<f64>()
            / n as f64;
        assert!((ms.sqrt() - 2.86).abs() < 1e-6);
        let b0 = m.breathing(0.3);
        let b1 = m.breathing(0.3 + period);
        assert!((0..3).all(|i| (b0[i] - b1[i]).abs() < 1e-12));
    }

    #[test]
    fn heartbeat_is_zero_mean_over_a_cycle() {
        let m = MotionModel::new(0.37, 2.86, 4.18, 0.0, 0.175);
        let n = 4096;
        let mut mean = [0.0; 3];
        let mut ms = 0.0;
        for k in 0..n {
            let h = m.heartbeat(k as f64 / n as f64, false, 0.0);
            (0..3).for_each(|i| mean[i] += h[i] / n as f64);
            ms += h.iter().map(|v| v * v).sum::<f64>() / n as f64;
        }
        assert!(mean.iter().all(|v| v.abs() < 1e-9), "{mean:?}");
        assert!((ms.sqrt() - 4.18).abs() < 1e-9);
    }
}
