//! The continuous step response (a test reference) of a transfer function by
//! partial fractions, independent of any state-space realisation.
//!
//! `G(s)/s = N(s) / (s³ D4(s))` with `D(s) = s² D4(s)`. The simple poles p_j of
//! D4 (companion-matrix eigenvalues) contribute `r_j e^{p_j t}` with
//! `r_j = N(p_j) / (p_j³ D4'(p_j))`; the triple pole at 0 contributes
//! `h0 t²/2 + h1 t + h2`, the Taylor coefficients of `N(s)/D4(s)` at 0.

use nalgebra::{Complex, SMatrix};

use crate::transfer_function::TransferFunction;

fn poly(c: &[f64], s: Complex<f64>) -> Complex<f64> {
    c.iter()
        .rev()
        .fold(Complex::new(0.0, 0.0), |acc, a| acc * s + a)
}

struct Fractions {
    poles: Vec<Complex<f64>>,
    residues: Vec<Complex<f64>>,
    taylor: [f64; 3],
}

fn fractions(g: &TransferFunction) -> Fractions {
    // D4 = s^4 + a5 s^3 + a4 s^2 + a3 s + a2, ascending [a2, a3, a4, a5, 1]
    let d4 = [g.den[2], g.den[3], g.den[4], g.den[5], g.den[6]];
    let mut comp = SMatrix::<f64, 4, 4>::zeros();
    for k in 0..3 {
        comp[(k + 1, k)] = 1.0;
    }
    for k in 0..4 {
        comp[(k, 3)] = -d4[k];
    }
    let poles: Vec<Complex<f64>> = comp.complex_eigenvalues().iter().copied().collect();
    let dd4: Vec<f64> = (1..5).map(|k| k as f64 * d4[k]).collect();
    let residues = poles
        .iter()
        .map(|p| poly(&g.num, *p) / (p * p * p * poly(&dd4, *p)))
        .collect();
    // Series division N/D4 = h0 + h1 s + h2 s² + …
    let mut h = [0.0; 3];
    for k in 0..3 {
        let mut acc = g.num[k];
        for j in 1..=k {
            acc -= d4[j] * h[k - j];
        }
        h[k] = acc / d4[0];
    }
    Fractions {
        poles,
        residues,
        taylor: h,
    }
}

/// y(t) for a unit torque step applied at t = 0 from rest.
pub fn step_response(g: &TransferFunction, t: f64) -> f64 {
    let f = fractions(g);
    let modes: Complex<f64> = f
        .poles
        .iter()
        .zip(&f.residues)
        .map(|(p, r)| r * (p * t).exp())
        .sum();
    f.taylor[0] * t * t / 2.0 + f.taylor[1] * t + f.taylor[2] + modes.re
}

/// dy/dt for a unit torque step (the impulse response of G integrated once less).
pub fn step_velocity(g: &TransferFunction, t: f64) -> f64 {
    let f = fractions(g);
    let modes: Complex<f64> = f
        .poles
        .iter()
        .zip(&f.residues)
        .map(|(p, r)| r * p * (p * t).exp())
        .sum();
    f.taylor[0] * t + f.taylor[1] + modes.re
}
