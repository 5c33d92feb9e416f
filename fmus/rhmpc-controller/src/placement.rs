//! Pole placement by Ackermann's formula (Appendix A.1 and A.3), for the
//! controller and, by duality, the observer.
//!
//! For x[k+1] = Φ x + Γ u with u = −K x, K = eₙᵀ 𝒞⁻¹ α(Φ) gives Φ − Γ K the
//! characteristic polynomial α(z) = Π (z − pᵢ), 𝒞 = [Γ, ΦΓ, …, Φⁿ⁻¹Γ]. At a
//! 0.5 ms step Φ is close to I and 𝒞 nearly singular, so the formula is
//! evaluated with D = Φ − I: 𝒞_D = [Γ, DΓ, …, Dⁿ⁻¹Γ] = 𝒞 T with T upper
//! triangular with unit diagonal, so eₙᵀ 𝒞_D⁻¹ = eₙᵀ 𝒞⁻¹; its columns are
//! scaled to unit norm, and α(Φ) is expanded in powers of D. The observer
//! gain of x̄[k+1] = Φ x̄ + Γ u + L (y − H x̄) is L = K(Φᵀ, Hᵀ)ᵀ.
//!
//! Poles may be complex, in conjugate pairs: a lightly damped mode is kept
//! near its own frequency rather than forced onto the real axis
//! ([`PlacementSpec`]).

use nalgebra::{DMatrix, DVector, RowDVector};
use num_complex::Complex64 as C;

/// K with the eigenvalues of Φ − Γ K at `poles` (inside the unit circle,
/// complex ones in conjugate pairs).
pub fn state_feedback(
    phi: &DMatrix<f64>,
    gamma: &DVector<f64>,
    poles: &[C],
) -> Result<RowDVector<f64>, String> {
    let n = phi.nrows();
    if poles.len() != n {
        return Err(format!("{} poles for {n} states", poles.len()));
    }
    if let Some(p) = poles.iter().find(|p| p.is_nan() || p.norm() >= 1.0) {
        return Err(format!("pole {p} is not inside the unit circle"));
    }
    for p in poles.iter().filter(|p| p.im != 0.0) {
        let paired = poles
            .iter()
            .any(|q| (q - p.conj()).norm() <= 1e-12 * (1.0 + p.norm()));
        if !paired {
            return Err(format!("complex pole {p} has no conjugate"));
        }
    }
    let d = phi - DMatrix::identity(n, n);
    // α(z) = Π ((z − 1) + (1 − p)): coefficients in powers of w = z − 1;
    // real for conjugate pairs (the imaginary parts are rounding).
    let mut cc = vec![C::new(1.0, 0.0)];
    for p in poles {
        let mut next = vec![C::new(0.0, 0.0); cc.len() + 1];
        for (i, c) in cc.iter().enumerate() {
            next[i + 1] += c;
            next[i] += c * (1.0 - p);
        }
        cc = next;
    }
    let coef: Vec<f64> = cc.iter().map(|c| c.re).collect();
    let mut alpha = DMatrix::zeros(n, n);
    let mut power = DMatrix::identity(n, n);
    for c in &coef {
        alpha += &power * *c;
        power = &power * &d;
    }
    let mut ctrb = DMatrix::zeros(n, n);
    let mut col = gamma.clone();
    let mut last_norm = 1.0;
    for i in 0..n {
        last_norm = col.norm();
        if last_norm == 0.0 {
            return Err("the model is not controllable (not observable, for an observer)".into());
        }
        ctrb.set_column(i, &(&col / last_norm));
        col = &d * col;
    }
    // eₙᵀ 𝒞_s⁻¹ / sₙ: solve 𝒞_sᵀ v = eₙ.
    let mut e = DVector::zeros(n);
    e[n - 1] = 1.0 / last_norm;
    let v = ctrb
        .transpose()
        .lu()
        .solve(&e)
        .ok_or("the model is not controllable (not observable, for an observer)")?;
    Ok(v.transpose() * alpha)
}

/// L with the eigenvalues of Φ − L H at the real `poles`.
pub fn observer_gain(
    phi: &DMatrix<f64>,
    h: &RowDVector<f64>,
    poles: &[f64],
) -> Result<DVector<f64>, String> {
    let poles: Vec<C> = poles.iter().map(|&p| C::new(p, 0.0)).collect();
    Ok(state_feedback(&phi.transpose(), &h.transpose(), &poles)?.transpose())
}

/// The pole-placement design per axis, in continuous-time terms mapped by
/// z = e^{s h}: the rigid-body pair at natural frequency `frequency` (Hz)
/// with damping ratio `damping`, and the reduced model's resonance kept at
/// its own natural frequency with damping ratio `mode_damping`. Moving the
/// resonance (or putting it on the real axis) asks the torque to act at its
/// frequency, where the modes the reduction left out live: that is what made
/// real poles unstable on the full plant. `mode_frequency` scales the
/// resonance's natural frequency (1 keeps it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacementSpec {
    /// Natural frequency of the rigid-body pair (Hz).
    pub frequency: f64,
    /// Its damping ratio.
    pub damping: f64,
    /// Damping ratio given to the kept resonance.
    pub mode_damping: f64,
    /// Its closed-loop natural frequency over its open-loop one.
    pub mode_frequency: f64,
}

/// The pair s = −ζω ± iω√(1 − ζ²) (real for ζ ≥ 1) mapped to z = e^{s h}.
fn discrete_pair(omega: f64, zeta: f64, h: f64) -> [C; 2] {
    let (re, disc) = (-zeta * omega, omega * omega * (zeta * zeta - 1.0));
    let (a, b) = if disc >= 0.0 {
        (C::new(re + disc.sqrt(), 0.0), C::new(re - disc.sqrt(), 0.0))
    } else {
        (C::new(re, (-disc).sqrt()), C::new(re, -(-disc).sqrt()))
    };
    [(a * h).exp(), (b * h).exp()]
}

impl PlacementSpec {
    /// The four discrete poles for a model whose resonance has natural
    /// frequency `mode_omega` (rad/s), at step `h` (s).
    pub fn poles(&self, mode_omega: f64, h: f64) -> Result<[C; 4], String> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        let all = [
            self.frequency,
            self.damping,
            self.mode_damping,
            self.mode_frequency,
        ];
        if !all.into_iter().all(ok) {
            return Err(format!(
                "pole placement: ppFrequency {} Hz, ppDamping {}, ppModeDamping {} and ppModeFrequency {} must be positive",
                self.frequency, self.damping, self.mode_damping, self.mode_frequency
            ));
        }
        let w = 2.0 * std::f64::consts::PI * self.frequency;
        let [a, b] = discrete_pair(w, self.damping, h);
        let [c, d] = discrete_pair(self.mode_frequency * mode_omega, self.mode_damping, h);
        Ok([a, b, c, d])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::ReducedAxis;
    use armc_phantom::transfer_function::AXES;

    fn sorted_real_eigenvalues(m: &DMatrix<f64>) -> Vec<f64> {
        let mut ev: Vec<f64> = m.complex_eigenvalues().iter().map(|z| z.re).collect();
        ev.sort_by(f64::total_cmp);
        ev
    }

    #[test]
    fn both_gains_place_the_poles() {
        for g in AXES {
            let m = ReducedAxis::new(&g).unwrap().model().discretise(0.0005);
            let poles = [0.5, 0.6, 0.8, 0.9];
            let cp = poles.map(|p| C::new(p, 0.0));
            let k = state_feedback(&m.phi, &m.gamma, &cp).unwrap();
            let l = observer_gain(&m.phi, &m.c, &poles).unwrap();
            for cl in [&m.phi - &m.gamma * &k, &m.phi - &l * &m.c] {
                for (got, want) in sorted_real_eigenvalues(&cl).iter().zip(poles) {
                    assert!((got - want).abs() < 1e-6, "{got} against {want}");
                }
            }
        }
    }

    #[test]
    fn poles_outside_the_unit_circle_are_refused() {
        let m = ReducedAxis::new(&AXES[0])
            .unwrap()
            .model()
            .discretise(0.0005);
        let r = |v: &[f64]| v.iter().map(|&p| C::new(p, 0.0)).collect::<Vec<_>>();
        let e = state_feedback(&m.phi, &m.gamma, &r(&[0.5, 0.6, 1.2, 0.7])).unwrap_err();
        assert!(e.contains("unit circle"), "{e}");
        assert!(state_feedback(&m.phi, &m.gamma, &r(&[0.5])).is_err());
        let lone = [
            C::new(0.9, 0.1),
            C::new(0.9, 0.2),
            C::new(0.5, 0.0),
            C::new(0.6, 0.0),
        ];
        let e = state_feedback(&m.phi, &m.gamma, &lone).unwrap_err();
        assert!(e.contains("no conjugate"), "{e}");
    }

    #[test]
    fn complex_pairs_are_placed() {
        // The spec's poles are the eigenvalues of Φ − Γ K, and map back to
        // the continuous frequencies and dampings asked for: s = ln(z) / h.
        let h = 0.0005;
        for g in AXES {
            let r = ReducedAxis::new(&g).unwrap();
            let m = r.model().discretise(h);
            let mode = r.mode_omega();
            let spec = PlacementSpec {
                frequency: 12.0,
                damping: 0.7,
                mode_damping: 0.3,
                mode_frequency: 1.0,
            };
            let poles = spec.poles(mode, h).unwrap();
            let k = state_feedback(&m.phi, &m.gamma, &poles).unwrap();
            let mut got = (&m.phi - &m.gamma * &k)
                .complex_eigenvalues()
                .as_slice()
                .to_vec();
            for p in poles {
                let (i, e) = got
                    .iter()
                    .enumerate()
                    .map(|(i, z)| (i, (z - p).norm()))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .unwrap();
                assert!(e < 1e-6, "pole {p}: nearest eigenvalue {e} away");
                got.remove(i);
            }
            let s = poles[0].ln() / h;
            assert!((s.norm() - 2.0 * std::f64::consts::PI * 12.0).abs() < 1e-6);
            assert!((-s.re / s.norm() - 0.7).abs() < 1e-9);
            let s = poles[2].ln() / h;
            assert!((s.norm() - mode).abs() < 1e-6 * mode);
            assert!((-s.re / s.norm() - 0.3).abs() < 1e-9);
        }
    }
}
