//! The `adaptive` estimator (ours, beyond the thesis): a beat template
//! aligned on the ECG's R peaks, scaled and offset by a Kalman filter.
//!
//! Per axis the measured position x[k] is modelled as
//!
//! ```text
//! x[k] = a[k] · s(τ[k]) + c[k] + v[k],     τ[k] = k − k_R (wrapped by N_R)
//! ```
//!
//! - s(τ) is the heartbeat's template: the motion as a function of the time
//!   τ since the last R peak k_R. Contraction follows the R wave by the
//!   electromechanical delay (150-200 ms, section 4.2), which is longer than
//!   the detector's typical decision latency, so a beat's alignment is known
//!   before its motion starts. When a beat is complete (the next R peak is
//!   decided) its samples update the template with gain α:
//!   s(τ) ← s(τ) + α ((x − c)/a − s(τ)), skipping samples the filter
//!   rejected as outliers; the template is then made zero-mean over the
//!   beat, so that the level belongs to c. While the detector flags the
//!   rhythm irregular, beats do not update the template.
//! - Past the expected end of a beat (τ ≥ N_R, the last accepted R-R
//!   interval) the template wraps to its start: the next beat is taken to
//!   start on time until its R peak is decided.
//! - θ = [a, c, ċ] (gain, level, level rate, mm/s) follows a random walk on
//!   a and ċ with c integrating ċ: F = [[1,0,0],[0,1,Δ],[0,0,1]],
//!   Q = diag(q_a, q_c, q_ċ). The observation is H = [s(τ), 1, 0], variance
//!   σ_v². The level carries breathing and drift, the gain the heartbeat's
//!   modulation by lung volume. An innovation beyond `gate` standard
//!   deviations is an outlier (the sonomicrometer's 5 mm jumps) and is not
//!   taken, unless more than 20 ms of samples in a row are, which is a real
//!   change and restarts the covariance.
//! - The prediction for sample k + j is
//!   a · s(τ[k] + j) + c + ċ · j Δ + f[j − 1] · ē[k], where ē is the
//!   innovation averaged over the last samples (smoothing λ) and f the
//!   correction weights of (4.2): the recent deviation from the model fades
//!   out over the horizon as in the thesis's estimator.
//!
//! The raw input is used, not the noise filter's output: the template
//! average is the noise filter (α = 0.15 averages about 12 beats), and it
//! adds no delay.

use armc_fmi2::{StateError, StateReader, StateWriter};

use crate::history::History;

/// The adaptive estimator's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveSettings {
    /// Template gain α per beat (0 < α ≤ 1).
    pub template_gain: f64,
    /// Process noise of the level c (mm² per sample).
    pub level_noise: f64,
    /// Process noise of the level rate ċ ((mm/s)² per sample).
    pub rate_noise: f64,
    /// Process noise of the gain a (per sample).
    pub gain_noise: f64,
    /// Measurement noise σ_v (mm).
    pub measurement_noise: f64,
    /// Outlier gate (standard deviations of the innovation).
    pub gate: f64,
    /// Smoothing λ of the innovation average ē (0 ≤ λ < 1).
    pub correction_smoothing: f64,
}

impl Default for AdaptiveSettings {
    fn default() -> AdaptiveSettings {
        AdaptiveSettings {
            template_gain: 0.15,
            level_noise: 1e-8,
            rate_noise: 1e-3,
            gain_noise: 1e-7,
            measurement_noise: 0.3,
            gate: 4.0,
            correction_smoothing: 0.9,
        }
    }
}

impl AdaptiveSettings {
    /// Checks the ranges; the error names the parameter.
    pub fn check(&self) -> Result<(), String> {
        let s = self;
        let bad = |name: &str, v: f64, range: &str| Err(format!("{name} = {v} must be {range}"));
        if !(s.template_gain > 0.0 && s.template_gain <= 1.0) {
            return bad("templateGain", s.template_gain, "in (0, 1]");
        }
        for (name, v) in [
            ("levelNoise", s.level_noise),
            ("rateNoise", s.rate_noise),
            ("gainNoise", s.gain_noise),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return bad(name, v, "finite and not negative");
            }
        }
        if !(s.measurement_noise > 0.0 && s.measurement_noise.is_finite()) {
            return bad("measurementNoise", s.measurement_noise, "positive");
        }
        if s.gate.is_nan() || s.gate <= 0.0 {
            return bad("outlierGate", s.gate, "positive");
        }
        if !(0.0..1.0).contains(&s.correction_smoothing) {
            return bad("correctionSmoothing", s.correction_smoothing, "in [0, 1)");
        }
        Ok(())
    }
}

/// Samples in a row rejected before the covariance restarts (20 ms at 2 kHz).
const MAX_REJECTED_S: f64 = 0.02;

/// The beat alignment shared by the three axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment {
    /// Sample number of the last R peak taken.
    pub r_last: Option<i64>,
    /// The expected R-R interval N_R (samples).
    pub rr: usize,
}

impl Alignment {
    /// τ for sample `j`: samples since the last R peak, wrapped by N_R, at
    /// most `len − 1`.
    #[inline]
    pub fn tau(&self, j: i64, len: usize) -> usize {
        let r = self.r_last.unwrap_or(0);
        let rr = self.rr.max(1) as i64;
        let t = (j - r).max(0) % rr;
        (t as usize).min(len - 1)
    }
}

/// One axis of the adaptive estimator.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisModel {
    /// The template s(τ), τ = 0 .. len − 1.
    template: Vec<f64>,
    ready: bool,
    /// The first sample whose level came from the filter (not the raw sample).
    ready_at: i64,
    /// θ = [a, c, ċ].
    theta: [f64; 3],
    /// Its covariance.
    p: [[f64; 3]; 3],
    /// Raw samples, levels taken, and whether each sample was accepted.
    x: History,
    level: History,
    accepted: History,
    /// The averaged innovation ē.
    e_fast: f64,
    rejected_run: u32,
}

fn initial_covariance() -> [[f64; 3]; 3] {
    [[0.01, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
}

impl AxisModel {
    /// A model with a template of `len` samples and histories of `history`.
    pub fn new(len: usize, history: usize) -> AxisModel {
        AxisModel {
            template: vec![0.0; len.max(1)],
            ready: false,
            ready_at: 0,
            theta: [1.0, 0.0, 0.0],
            p: initial_covariance(),
            x: History::new(history),
            level: History::new(history),
            accepted: History::new(history),
            e_fast: 0.0,
            rejected_run: 0,
        }
    }

    /// Whether a template exists.
    pub fn ready(&self) -> bool {
        self.ready
    }

    /// The template (for tests and documentation).
    pub fn template(&self) -> &[f64] {
        &self.template
    }

    /// θ = [a, c, ċ].
    pub fn theta(&self) -> [f64; 3] {
        self.theta
    }

    /// Takes sample x[k] (k = the number of samples taken before it).
    pub fn push(&mut self, x: f64, al: &Alignment, s: &AdaptiveSettings, fs: f64) {
        let k = self.x.pushed() as i64;
        let dt = 1.0 / fs;
        let mut ok = true;
        if self.ready {
            // Time update: θ ← F θ, P ← F P Fᵀ + Q.
            let [a, c, cd] = self.theta;
            self.theta = [a, c + cd * dt, cd];
            let p = self.p;
            let mut fp = p;
            for j in 0..3 {
                fp[1][j] = p[1][j] + dt * p[2][j];
            }
            let mut q = fp;
            for row in q.iter_mut() {
                row[1] += dt * row[2];
            }
            q[0][0] += s.gain_noise;
            q[1][1] += s.level_noise;
            q[2][2] += s.rate_noise;
            self.p = q;
            // Measurement update with H = [s(τ), 1, 0].
            let st = self.template[al.tau(k, self.template.len())];
            let h = [st, 1.0, 0.0];
            let ph: [f64; 3] = [0, 1, 2].map(|i| self.p[i][0] * h[0] + self.p[i][1]);
            let var = h[0] * ph[0] + ph[1] + s.measurement_noise * s.measurement_noise;
            let innovation = x - (self.theta[0] * st + self.theta[1]);
            let max_run = (MAX_REJECTED_S * fs).ceil() as u32;
            if innovation * innovation <= s.gate * s.gate * var || self.rejected_run >= max_run {
                if self.rejected_run >= max_run {
                    self.p = initial_covariance();
                }
                self.rejected_run = 0;
                let ph: [f64; 3] = [0, 1, 2].map(|i| self.p[i][0] * h[0] + self.p[i][1]);
                let var = h[0] * ph[0] + ph[1] + s.measurement_noise * s.measurement_noise;
                let gain = ph.map(|v| v / var);
                for (t, g) in self.theta.iter_mut().zip(gain) {
                    *t += g * innovation;
                }
                let p = self.p;
                for i in 0..3 {
                    for j in 0..3 {
                        self.p[i][j] = p[i][j] - gain[i] * ph[j];
                    }
                }
                self.e_fast = s.correction_smoothing * self.e_fast
                    + (1.0 - s.correction_smoothing) * innovation;
            } else {
                self.rejected_run += 1;
                ok = false;
            }
        } else {
            // No template yet: the level is the sample.
            self.theta = [1.0, x, 0.0];
        }
        self.x.push(x);
        self.level.push(self.theta[1]);
        self.accepted.push(if ok { 1.0 } else { 0.0 });
    }

    /// A beat from sample `from` to `to` (exclusive) is complete: it updates
    /// the template (or builds the first one); `now` is the current alignment.
    pub fn complete_beat(&mut self, from: i64, to: i64, now: &Alignment, s: &AdaptiveSettings) {
        let len = self.template.len();
        let n = ((to - from).max(0) as usize).min(len);
        if n < 2 {
            return;
        }
        let sample = |h: &History, j: i64| h.at(j);
        if !self.ready {
            let v: Option<Vec<f64>> = (0..n).map(|t| sample(&self.x, from + t as i64)).collect();
            let Some(v) = v else { return };
            let mean = v.iter().sum::<f64>() / n as f64;
            for t in 0..len {
                self.template[t] = v[t.min(n - 1)] - mean;
            }
            self.ready = true;
            let k = self.x.pushed() as i64 - 1;
            self.ready_at = k + 1;
            let last = self.x.at_clamped(k);
            self.theta = [1.0, last - self.template[now.tau(k, len)], 0.0];
            self.p = initial_covariance();
            self.e_fast = 0.0;
            return;
        }
        let a = self.theta[0].max(0.3);
        for t in 0..n {
            let j = from + t as i64;
            if j < self.ready_at {
                continue;
            }
            let (Some(x), Some(c), Some(ok)) = (
                sample(&self.x, j),
                sample(&self.level, j),
                sample(&self.accepted, j),
            ) else {
                continue;
            };
            if ok > 0.5 {
                self.template[t] += s.template_gain * ((x - c) / a - self.template[t]);
            }
        }
        let mean = self.template[..n].iter().sum::<f64>() / n as f64;
        self.template.iter_mut().for_each(|v| *v -= mean);
        // The level takes what the template gave up.
        self.theta[1] += a * mean;
    }

    /// The prediction of sample k + 1 + m (k the last sample taken) with
    /// the weight `f_m` = f[m] of (4.2).
    #[inline]
    pub fn estimate(&self, al: &Alignment, f_m: f64, m: usize, fs: f64) -> f64 {
        let k = self.x.pushed() as i64 - 1;
        let st = self.template[al.tau(k + 1 + m as i64, self.template.len())];
        self.model(st, m, f_m, fs)
    }

    /// a · s + c + ċ (m + 1) Δ + f[m] ē: the estimate m + 1 samples ahead
    /// where the template reads `st`.
    #[inline]
    fn model(&self, st: f64, m: usize, f_m: f64, fs: f64) -> f64 {
        let [a, c, cd] = self.theta;
        a * st + c + cd * (m + 1) as f64 / fs + f_m * self.e_fast
    }

    /// The predictions of samples k + 1 + m, m = 0..T, into `out`, with the
    /// weights `f` of (4.2).
    pub fn predict(&self, al: &Alignment, f: &[f64], fs: f64, out: &mut [f64]) {
        let k = self.x.pushed() as i64 - 1;
        let len = self.template.len();
        let rr = al.rr.max(1);
        // τ of sample k + 1 + m, stepped and wrapped as m grows (as Alignment::tau).
        let mut tau = ((k + 1 - al.r_last.unwrap_or(0)).max(0) % rr as i64) as usize;
        for (m, (o, f)) in out.iter_mut().zip(f).enumerate() {
            *o = self.model(self.template[tau.min(len - 1)], m, *f, fs);
            tau += 1;
            if tau >= rr {
                tau -= rr;
            }
        }
    }

    /// Writes the state.
    pub fn save(&self, w: &mut StateWriter) {
        w.put_f64s(&self.template);
        w.put_bool(self.ready);
        w.put_u64(self.ready_at.max(0) as u64);
        self.theta.iter().for_each(|v| w.put_f64(*v));
        self.p.iter().flatten().for_each(|v| w.put_f64(*v));
        for h in [&self.x, &self.level, &self.accepted] {
            h.save(w);
        }
        w.put_f64(self.e_fast);
        w.put_u32(self.rejected_run);
    }

    /// Reads what [`AxisModel::save`] wrote into a model of the same sizes.
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.template = r.f64s_exact(self.template.len(), "beat template")?;
        self.ready = r.bool("template ready")?;
        self.ready_at = r.u64("template start")?.min(i64::MAX as u64) as i64;
        for v in self.theta.iter_mut() {
            *v = r.f64("Kalman state")?;
        }
        for v in self.p.iter_mut().flatten() {
            *v = r.f64("Kalman covariance")?;
        }
        self.x.load(r, "raw history")?;
        self.level.load(r, "level history")?;
        self.accepted.load(r, "accepted history")?;
        self.e_fast = r.f64("innovation average")?;
        self.rejected_run = r.u32("rejected run")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A beat-shaped periodic signal (period `n` samples) plus a level.
    fn beat(j: i64, n: i64) -> f64 {
        let ph = (j.rem_euclid(n)) as f64 / n as f64;
        let d = ph - 0.3;
        3.0 * (-d * d / (2.0 * 0.05 * 0.05)).exp() - 0.4
    }

    /// R peaks at multiples of `n`, each decided 300 samples later: at
    /// sample `k` a decision completes the last beat and re-anchors.
    fn decide_r_peak(m: &mut AxisModel, al: &mut Alignment, k: i64, n: i64, s: &AdaptiveSettings) {
        if k >= 300 && (k - 300) % n == 0 {
            let r = k - 300;
            if let Some(prev) = al.r_last {
                let now = Alignment {
                    r_last: Some(r),
                    rr: n as usize,
                };
                m.complete_beat(prev, r, &now, s);
            }
            al.r_last = Some(r);
        }
    }

    #[test]
    fn periodic_signal_is_predicted_exactly_once_the_template_exists() {
        // Strictly periodic, R peaks every n samples, decided 300 samples
        // late: with α = 1 the template is the last beat, the filter's level
        // and gain settle on (c, a) = (0, 1) and the prediction is exact.
        for n in [700i64, 1000, 1150] {
            let fs = 2000.0;
            let s = AdaptiveSettings {
                template_gain: 1.0,
                ..AdaptiveSettings::default()
            };
            let mut m = AxisModel::new(1300, 2000);
            let mut al = Alignment {
                r_last: None,
                rr: n as usize,
            };
            for k in 0..(8 * n) {
                decide_r_peak(&mut m, &mut al, k, n, &s);
                m.push(beat(k, n), &al, &s, fs);
            }
            let f = crate::past_cycle::correction_weights(50, 6.0);
            let mut out = vec![0.0; 51];
            m.predict(&al, &f, fs, &mut out);
            let k = 8 * n - 1;
            for (j, o) in out.iter().enumerate() {
                let want = beat(k + 1 + j as i64, n);
                assert!(
                    (o - want).abs() < 1e-6,
                    "n = {n}, m = {j}: {o} against {want}"
                );
            }
        }
    }

    #[test]
    fn the_horizon_equals_the_estimates_one_by_one() {
        let s = AdaptiveSettings::default();
        let mut m = AxisModel::new(1300, 2000);
        let n = 900i64;
        let mut al = Alignment {
            r_last: None,
            rr: n as usize,
        };
        for k in 0..(5 * n) {
            decide_r_peak(&mut m, &mut al, k, n, &s);
            m.push(beat(k, n) + 0.01 * (k as f64).sin(), &al, &s, 2000.0);
        }
        let f = crate::past_cycle::correction_weights(200, 6.0);
        let mut out = vec![0.0; 201];
        m.predict(&al, &f, 2000.0, &mut out);
        for (j, o) in out.iter().enumerate() {
            assert_eq!(*o, m.estimate(&al, f[j], j, 2000.0), "m = {j}");
        }
    }

    #[test]
    fn an_outlier_is_rejected_and_kept_out_of_the_template() {
        let fs = 2000.0;
        let n = 1000i64;
        let s = AdaptiveSettings::default();
        let mut m = AxisModel::new(1300, 2000);
        let mut al = Alignment {
            r_last: None,
            rr: n as usize,
        };
        let spike = 6 * n + 500;
        for k in 0..(9 * n) {
            decide_r_peak(&mut m, &mut al, k, n, &s);
            let x = beat(k, n) + if k == spike { 5.0 } else { 0.0 };
            m.push(x, &al, &s, fs);
            if k == spike {
                assert_eq!(m.accepted.at(k), Some(0.0), "the 5 mm jump is taken");
            }
        }
        let t = (spike % n) as usize;
        assert!((m.template()[t] - (beat(spike, n) - m.theta()[1])).abs() < 0.05);
    }

    #[test]
    fn bad_settings_are_named() {
        let s = AdaptiveSettings {
            template_gain: 0.0,
            ..AdaptiveSettings::default()
        };
        assert!(s.check().unwrap_err().contains("templateGain"));
    }
}
