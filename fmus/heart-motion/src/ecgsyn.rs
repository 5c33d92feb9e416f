//! The ECGSYN dynamical model of the ECG (McSharry, Clifford, Tarassenko and
//! Smith 2003; NOTES section 6), driven by the cardiac phase of the beats.
//!
//! The phase θ runs from 0 to 2π between consecutive R peaks; z follows
//! `dz/dt = −Σ_i a_i Δθ_i exp(−Δθ_i² / (2 b_i²)) − (z − z0(t))`, with
//! `z0 = A sin(2π f_resp t)` the respiratory baseline wander and Δθ_i the
//! phase distance to wave i ∈ {P, Q, R, S, T}. The P and Q waves of the second
//! half of a cycle belong to the next beat. A premature ventricular beat has no
//! P wave, a wide QRS and an inverted T wave.

use std::f64::consts::PI;

/// The parameters of the five waves: angle θ_i (rad), amplitude a_i, width b_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waves {
    /// θ_i for P, Q, R, S, T.
    pub theta: [f64; 5],
    /// a_i.
    pub a: [f64; 5],
    /// b_i.
    pub b: [f64; 5],
}

impl Waves {
    /// ECGSYN's defaults (θ = −70°, −15°, 0°, 15°, 100°; a = 1.2, −5, 30, −7.5,
    /// 0.75; b = 0.25, 0.1, 0.1, 0.1, 0.4), with widths scaled by √(HR/60) and
    /// angles by (HR/60)^(1/4) (P, T) or √(HR/60) (Q, S), as ECGSYN does.
    pub fn normal(heart_rate: f64) -> Waves {
        let f1 = (heart_rate / 60.0).sqrt();
        let f2 = f1.sqrt();
        let deg = PI / 180.0;
        Waves {
            theta: [
                -70.0 * deg * f2,
                -15.0 * deg * f1,
                0.0,
                15.0 * deg * f1,
                100.0 * deg * f2,
            ],
            a: [1.2, -5.0, 30.0, -7.5, 0.75],
            b: [0.25 * f1, 0.1 * f1, 0.1 * f1, 0.1 * f1, 0.4 * f1],
        }
    }

    /// A premature ventricular beat: no P wave, QRS 2.5 times wider, inverted T.
    pub fn ventricular(heart_rate: f64) -> Waves {
        let mut w = Waves::normal(heart_rate);
        w.a[0] = 0.0;
        for i in 1..4 {
            w.b[i] *= 2.5;
        }
        w.a[2] *= 0.6;
        w.a[4] = -1.5;
        w
    }

    /// Index of the P wave.
    pub const P: usize = 0;
    /// Index of the T wave.
    pub const T: usize = 4;
}

fn wrap(x: f64) -> f64 {
    const TAU: f64 = 2.0 * PI;
    // into (−π, π]
    let a = x + PI;
    // a.rem_euclid(2π) without the division where a is within a turn of
    // [0, 2π), as it is for a phase less a wave's angle: the same value to
    // the bit (a − 2π is exact for a in [2π, 4π), Sterbenz's lemma; a + 2π
    // is what rem_euclid adds for a in (−2π, 0)).
    let r = if (0.0..TAU).contains(&a) {
        a
    } else if (TAU..2.0 * TAU).contains(&a) {
        a - TAU
    } else if (-TAU..0.0).contains(&a) {
        a + TAU
    } else {
        a.rem_euclid(TAU)
    };
    let y = r - PI;
    if y == -PI { PI } else { y }
}

/// dz/dt at phase `theta` with the current beat's waves (`this`) and the next
/// beat's (`next`, for P and Q late in the cycle).
pub fn dz_dt(theta: f64, z: f64, z0: f64, this: &Waves, next: &Waves) -> f64 {
    -waves(theta, this, next) - (z - z0)
}

/// The waves' part of dz/dt (negated) at phase `theta`: Σᵢ aᵢ Δθᵢ
/// exp(−Δθᵢ² / 2bᵢ²), which does not depend on z.
pub fn waves(theta: f64, this: &Waves, next: &Waves) -> f64 {
    let mut s = 0.0;
    for i in 0..5 {
        let w = if this.theta[i] < 0.0 && theta > PI {
            next
        } else {
            this
        };
        let d = wrap(theta - w.theta[i]);
        s += w.a[i] * d * (-d * d / (2.0 * w.b[i] * w.b[i])).exp();
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_at_60_bpm_are_ecgsyns() {
        let w = Waves::normal(60.0);
        assert!((w.theta[0] + 70.0 * PI / 180.0).abs() < 1e-12);
        assert_eq!(w.b, [0.25, 0.1, 0.1, 0.1, 0.4]);
    }

    #[test]
    fn wrap_is_rem_euclid_to_the_bit() {
        // The definition it shortcuts: (x + π).rem_euclid(2π) − π, with −π
        // taken to π; over several turns either side, and the edges.
        let reference = |x: f64| {
            let y = (x + PI).rem_euclid(2.0 * PI) - PI;
            if y == -PI { PI } else { y }
        };
        let mut xs: Vec<f64> = (-40_000..=40_000).map(|k| k as f64 * 4e-4 + 1e-7).collect();
        xs.extend([-PI, PI, 3.0 * PI, -3.0 * PI, 5.0 * PI, 0.0, -0.0, 1e-300]);
        for x in xs {
            assert_eq!(wrap(x).to_bits(), reference(x).to_bits(), "x = {x}");
        }
    }

    #[test]
    fn z_rises_before_each_positive_wave_and_falls_after() {
        let w = Waves::normal(60.0);
        // Just before R (θ slightly negative) z is driven up, just after down.
        assert!(dz_dt(-0.02, 0.0, 0.0, &w, &w) > 0.0);
        assert!(dz_dt(0.02, 0.0, 0.0, &w, &w) < 0.0);
        assert!(wrap(3.0 * PI) == PI && wrap(-PI) == PI && (wrap(0.5) - 0.5).abs() < 1e-15);
    }
}
