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

use nalgebra::{DMatrix, DVector, RowDVector};

/// K with the eigenvalues of Φ − Γ K at `poles` (real, inside the unit circle).
pub fn state_feedback(
    phi: &DMatrix<f64>,
    gamma: &DVector<f64>,
    poles: &[f64],
) -> Result<RowDVector<f64>, String> {
    let n = phi.nrows();
    if poles.len() != n {
        return Err(format!("{} poles for {n} states", poles.len()));
    }
    if let Some(p) = poles.iter().find(|p| p.is_nan() || p.abs() >= 1.0) {
        return Err(format!("pole {p} is not inside the unit circle"));
    }
    let d = phi - DMatrix::identity(n, n);
    // α(z) = Π ((z − 1) + (1 − p)): coefficients in powers of w = z − 1.
    let mut coef = vec![1.0];
    for p in poles {
        let mut next = vec![0.0; coef.len() + 1];
        for (i, c) in coef.iter().enumerate() {
            next[i + 1] += c;
            next[i] += c * (1.0 - p);
        }
        coef = next;
    }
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

/// L with the eigenvalues of Φ − L H at `poles`.
pub fn observer_gain(
    phi: &DMatrix<f64>,
    h: &RowDVector<f64>,
    poles: &[f64],
) -> Result<DVector<f64>, String> {
    Ok(state_feedback(&phi.transpose(), &h.transpose(), poles)?.transpose())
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
            let k = state_feedback(&m.phi, &m.gamma, &poles).unwrap();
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
        let e = state_feedback(&m.phi, &m.gamma, &[0.5, 0.6, 1.2, 0.7]).unwrap_err();
        assert!(e.contains("unit circle"), "{e}");
        assert!(state_feedback(&m.phi, &m.gamma, &[0.5]).is_err());
    }
}
