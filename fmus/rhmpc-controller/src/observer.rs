//! The prediction observer of Appendix A.1:
//!
//! ```text
//! x̄[k+1] = Φ x̄[k] + Γ u[k] + L_p (y[k] − H x̄[k])                      (A.3)
//! ```
//!
//! with L_p from Ackermann's formula for the dual system: the observer's
//! error dynamics Φ − L_p H get the characteristic polynomial
//! α(z) = Π (z − pᵢ) with poles pᵢ (the thesis chose them between 0.5 and
//! 0.9), L_p = α(Φ) 𝒪⁻¹ eₙ, 𝒪 = [H; HΦ; …; HΦⁿ⁻¹]. At a 0.5 ms step Φ is
//! close to I and 𝒪 nearly singular, so the formula is evaluated in a
//! basis scaled to balance 𝒪's rows; the poles reached are checked against
//! the ones asked for in the tests.

use nalgebra::{DMatrix, DVector};

use crate::state_space::Discrete;

/// A prediction observer.
#[derive(Clone, Debug, PartialEq)]
pub struct Observer {
    /// The observer gain L_p.
    pub gain: DVector<f64>,
    /// The estimate x̄[k].
    pub state: DVector<f64>,
}

/// L_p placing the eigenvalues of Φ − L_p H at `poles` (real, inside the unit circle).
pub fn ackermann(m: &Discrete, poles: &[f64]) -> Result<DVector<f64>, String> {
    let n = m.phi.nrows();
    if poles.len() != n {
        return Err(format!("{} observer poles for {n} states", poles.len()));
    }
    if let Some(p) = poles.iter().find(|p| p.is_nan() || p.abs() >= 1.0) {
        return Err(format!("observer pole {p} is not inside the unit circle"));
    }
    // Work with Φ − I (Φ = I + O(h)): α(Φ) expanded in powers of (Φ − I),
    // and the observability rows of (Φ − I), which span the same space and
    // are scaled to unit norm.
    let d = &m.phi - DMatrix::identity(n, n);
    // α(z) = Π (z − p) = Π ((z − 1) + (1 − p)): coefficients in powers of w = z − 1.
    let mut coef = vec![1.0];
    for p in poles {
        let mut next = vec![0.0; coef.len() + 1];
        for (i, c) in coef.iter().enumerate() {
            next[i + 1] += c; // w · c wᶦ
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
    // 𝒪_d = [H; H D; …; H Dⁿ⁻¹] with rows scaled: 𝒪_d x = 0 ⇔ 𝒪 x = 0, and
    // Ackermann's eₙ column becomes the last row's: solve 𝒪_d v = eₙ sₙ.
    let mut o = DMatrix::zeros(n, n);
    let mut row = m.c.clone();
    let mut last_norm = 1.0;
    for i in 0..n {
        last_norm = row.norm();
        if last_norm == 0.0 {
            return Err("the model is not observable from its output".into());
        }
        o.set_row(i, &(&row / last_norm));
        row = &row * &d;
    }
    let mut e = DVector::zeros(n);
    e[n - 1] = 1.0 / last_norm;
    let v = o
        .lu()
        .solve(&e)
        .ok_or("the model is not observable from its output")?;
    Ok(alpha * v)
}

impl Observer {
    /// An observer with poles `poles`, starting from x̄ = 0.
    pub fn new(m: &Discrete, poles: &[f64]) -> Result<Observer, String> {
        Ok(Observer {
            gain: ackermann(m, poles)?,
            state: DVector::zeros(m.phi.nrows()),
        })
    }

    /// One step of (A.3) with the measured output `y` and the control `u`
    /// applied over the step.
    pub fn step(&mut self, m: &Discrete, y: f64, u: f64) {
        let innovation = y - (&m.c * &self.state)[(0, 0)];
        let next = &m.phi * &self.state + &m.gamma * u + &self.gain * innovation;
        self.state = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::ReducedAxis;
    use phantom_plant::transfer_function::AXES;

    #[test]
    fn ackermann_places_the_poles() {
        for g in AXES {
            let m = ReducedAxis::new(&g).unwrap().model().discretise(0.0005);
            let poles = [0.5, 0.6, 0.8, 0.9];
            let l = ackermann(&m, &poles).unwrap();
            let cl = &m.phi - &l * &m.c;
            let mut ev: Vec<f64> = cl.complex_eigenvalues().iter().map(|z| z.re).collect();
            ev.sort_by(f64::total_cmp);
            for (got, want) in ev.iter().zip(poles) {
                assert!((got - want).abs() < 1e-6, "{ev:?}");
            }
        }
    }

    #[test]
    fn the_estimate_converges_on_the_model() {
        let m = ReducedAxis::new(&AXES[1])
            .unwrap()
            .model()
            .discretise(0.0005);
        let mut obs = Observer::new(&m, &[0.5, 0.6, 0.7, 0.8]).unwrap();
        let mut x = DVector::from_row_slice(&[0.3, -0.1, 0.02, 0.01]);
        for k in 0..200 {
            let u = (k as f64 * 0.05).sin();
            let y = (&m.c * &x)[(0, 0)];
            obs.step(&m, y, u);
            x = &m.phi * &x + &m.gamma * u;
        }
        assert!(
            (&obs.state - &x).norm() < 1e-9 * x.norm(),
            "{} {}",
            obs.state,
            x
        );
        assert!(
            ackermann(&m, &[0.5, 0.6, 1.2, 0.7])
                .unwrap_err()
                .contains("unit circle")
        );
    }
}
