//! The sensor's dynamics: the lateral flexure's resonance (the "start of a
//! resonant peak" of 6.5), the transducer's first-order bandwidth (7 kHz),
//! and an optional rate-independent hysteresis (a play operator).
//!
//! Each is driven by an input held over the communication step and
//! discretised exactly for the step's length (matrix exponential, cached per
//! distinct length).

use nalgebra::{Matrix2, Matrix3, Vector2};

/// x'' = ωn² (u − x) − 2 ζ ωn x': unit static gain, a resonance at ωn.
#[derive(Clone, Debug, PartialEq)]
pub struct Resonance {
    wn: f64,
    zeta: f64,
    /// [x, x'].
    state: Vector2<f64>,
    /// The last step length and its Φ, Γ.
    hold: Option<(f64, Matrix2<f64>, Vector2<f64>)>,
}

impl Resonance {
    /// At rest at `x0`, natural frequency `f_n` (Hz), damping ratio `zeta`.
    pub fn new(f_n: f64, zeta: f64, x0: f64) -> Resonance {
        Resonance {
            wn: 2.0 * std::f64::consts::PI * f_n,
            zeta,
            state: Vector2::new(x0, 0.0),
            hold: None,
        }
    }

    /// Advances by `h` s with input `u` held; returns the output.
    pub fn step(&mut self, u: f64, h: f64) -> f64 {
        let (phi, gamma) = match self.hold {
            Some((hh, phi, gamma)) if hh == h => (phi, gamma),
            _ => {
                let (w, z) = (self.wn, self.zeta);
                // Van Loan: exp([A B; 0 0] h)
                let m = Matrix3::new(0.0, 1.0, 0.0, -w * w, -2.0 * z * w, w * w, 0.0, 0.0, 0.0) * h;
                let e = m.exp();
                let phi = e.fixed_view::<2, 2>(0, 0).into_owned();
                let gamma = e.fixed_view::<2, 1>(0, 2).into_owned();
                self.hold = Some((h, phi, gamma));
                (phi, gamma)
            }
        };
        self.state = phi * self.state + gamma * u;
        self.state[0]
    }

    /// [x, x'].
    pub fn state(&self) -> [f64; 2] {
        [self.state[0], self.state[1]]
    }

    /// Restores [`Resonance::state`].
    pub fn set_state(&mut self, s: [f64; 2]) {
        self.state = Vector2::new(s[0], s[1]);
    }
}

/// τ x' = u − x with τ = 1 / (2π f_c).
#[derive(Clone, Debug, PartialEq)]
pub struct FirstOrder {
    wc: f64,
    /// The output.
    pub x: f64,
}

impl FirstOrder {
    /// At rest at `x0`, bandwidth `f_c` (Hz).
    pub fn new(f_c: f64, x0: f64) -> FirstOrder {
        FirstOrder {
            wc: 2.0 * std::f64::consts::PI * f_c,
            x: x0,
        }
    }

    /// Advances by `h` s with `u` held: x ← u + (x − u) e^{−ωc h}.
    pub fn step(&mut self, u: f64, h: f64) -> f64 {
        self.x = u + (self.x - u) * (-self.wc * h).exp();
        self.x
    }
}

/// The play operator of half width `w`: the output follows the input only
/// once the input is `w` away from it (a loop 2w wide).
pub fn play(previous: f64, input: f64, w: f64) -> f64 {
    previous.clamp(input - w, input + w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Driven by a sine of frequency f, the settled response has the gain and
    /// phase of 1 / (1 − r² + 2jζr), r = f / f_n (the analytic frequency
    /// response), for any step length.
    #[test]
    fn resonance_has_its_analytic_frequency_response() {
        let (fn_, zeta) = (25.0, 0.02);
        for (f, h) in [(1.0, 0.0005), (10.0, 0.0005), (12.0, 0.0003)] {
            let mut r = Resonance::new(fn_, zeta, 0.0);
            let w = 2.0 * std::f64::consts::PI * f;
            let n = (40.0 / h) as usize;
            let (mut s, mut c) = (0.0, 0.0);
            let mut count = 0;
            for k in 0..n {
                let t = k as f64 * h;
                // the held input at mid-step approximates the sine to O(h²)
                let y = r.step((w * (t + h / 2.0)).sin(), h);
                if t > 30.0 {
                    s += y * (w * (t + h)).sin();
                    c += y * (w * (t + h)).cos();
                    count += 1;
                }
            }
            let (s, c) = (2.0 * s / count as f64, 2.0 * c / count as f64);
            let gain = s.hypot(c);
            let phase = c.atan2(s);
            let rr = f / fn_;
            let want_gain = 1.0 / ((1.0 - rr * rr).powi(2) + (2.0 * zeta * rr).powi(2)).sqrt();
            let want_phase = -(2.0 * zeta * rr).atan2(1.0 - rr * rr);
            assert!(
                (gain / want_gain - 1.0).abs() < 5e-3,
                "{f} Hz: {gain} vs {want_gain}"
            );
            assert!(
                (phase - want_phase).abs() < 0.2f64.to_radians(),
                "{f} Hz: {phase} vs {want_phase}"
            );
        }
    }

    /// The default lateral dynamics (25 Hz, ζ = 0.02) against 6.5's
    /// measurements: at most 3° of phase lag over 0.1-12 Hz (design 1) and
    /// 0.1-15 Hz (design 2), at least 1° from 10 Hz, and a gain that has
    /// started to rise by 10 Hz (the "start of a resonant peak") — from the
    /// analytic response 1 / (1 − r² + 2jζr). (A resonance *at* 10 Hz would
    /// lag 90° there: the measured phase rules it out for the sensor itself,
    /// which 6.5 attributes to the test setup.)
    #[test]
    fn default_dynamics_match_the_measured_phase() {
        let (fn_, zeta) = (25.0_f64, 0.02);
        let lag = |f: f64| {
            let r = f / fn_;
            (2.0 * zeta * r).atan2(1.0 - r * r).to_degrees()
        };
        let gain = |f: f64| {
            let r = f / fn_;
            1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt()
        };
        for k in 1..=150 {
            let f = 0.1 * k as f64;
            assert!(lag(f) <= 3.0, "{f} Hz: {}°", lag(f));
        }
        assert!(lag(10.0) >= 1.0 && lag(12.0) >= 1.0);
        assert!(gain(10.0) > 1.1 && gain(10.0) < 1.25, "{}", gain(10.0));
    }

    #[test]
    fn first_order_and_play() {
        let mut f = FirstOrder::new(7000.0, 0.0);
        let tau = 1.0 / (2.0 * std::f64::consts::PI * 7000.0);
        assert!((f.step(1.0, tau) - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
        assert_eq!(play(0.0, 0.3, 0.5), 0.0);
        assert_eq!(play(0.0, 0.8, 0.5), 0.30000000000000004);
        assert_eq!(play(0.3, -0.8, 0.5), -0.30000000000000004);
    }
}
