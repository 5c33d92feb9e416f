//! Single-input single-output continuous-time state-space models
//! ẋ = A x + B u, y = C x + D u.

use nalgebra::{DMatrix, DVector, RowDVector};
use num_complex::Complex64 as C;

/// A SISO state-space model.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    /// A (n × n).
    pub a: DMatrix<f64>,
    /// B (n).
    pub b: DVector<f64>,
    /// C (n).
    pub c: RowDVector<f64>,
    /// D.
    pub d: f64,
}

impl StateSpace {
    /// The number of states.
    pub fn order(&self) -> usize {
        self.b.len()
    }

    /// G(s) = C (sI − A)⁻¹ B + D.
    pub fn response(&self, s: C) -> C {
        let n = self.order();
        if n == 0 {
            return C::new(self.d, 0.0);
        }
        let m = DMatrix::from_fn(n, n, |i, j| {
            let d = if i == j { s } else { C::new(0.0, 0.0) };
            d - C::new(self.a[(i, j)], 0.0)
        });
        let rhs = DVector::from_fn(n, |i, _| C::new(self.b[i], 0.0));
        match m.lu().solve(&rhs) {
            Some(x) => (0..n).map(|i| x[i] * self.c[i]).sum::<C>() + self.d,
            None => C::new(f64::INFINITY, 0.0),
        }
    }

    /// The parallel connection: block-diagonal A, stacked B and C, D added.
    pub fn parallel(&self, other: &StateSpace) -> StateSpace {
        let (n, m) = (self.order(), other.order());
        let mut a = DMatrix::zeros(n + m, n + m);
        a.view_mut((0, 0), (n, n)).copy_from(&self.a);
        a.view_mut((n, n), (m, m)).copy_from(&other.a);
        let b = DVector::from_iterator(n + m, self.b.iter().chain(other.b.iter()).copied());
        let c = RowDVector::from_iterator(n + m, self.c.iter().chain(other.c.iter()).copied());
        StateSpace {
            a,
            b,
            c,
            d: self.d + other.d,
        }
    }

    /// The step response y(t) for a unit step at t = 0 (x(0) = 0): the
    /// state after one zero-order-hold step of length t is Γ(t).
    pub fn step_response(&self, t: f64) -> f64 {
        (&self.c * self.discretise(t).gamma)[(0, 0)] + self.d
    }
}

/// A model discretised by zero-order hold at step h:
/// x[k+1] = Φ x[k] + Γ u[k], y[k] = C x[k] + D u[k].
#[derive(Clone, Debug, PartialEq)]
pub struct Discrete {
    /// The step (s).
    pub h: f64,
    /// Φ = e^{A h}.
    pub phi: DMatrix<f64>,
    /// Γ = ∫₀ʰ e^{A σ} dσ B.
    pub gamma: DVector<f64>,
    /// C.
    pub c: RowDVector<f64>,
    /// D.
    pub d: f64,
}

impl StateSpace {
    /// Zero-order-hold discretisation at step `h`: [Φ Γ; 0 1] = exp([A B; 0 0] h)
    /// (Van Loan), exact for inputs held over each step.
    pub fn discretise(&self, h: f64) -> Discrete {
        let n = self.order();
        let mut m = DMatrix::zeros(n + 1, n + 1);
        m.view_mut((0, 0), (n, n)).copy_from(&(&self.a * h));
        for i in 0..n {
            m[(i, n)] = self.b[i] * h;
        }
        let e = m.exp();
        Discrete {
            h,
            phi: e.view((0, 0), (n, n)).into_owned(),
            gamma: e.view((0, n), (n, 1)).column(0).into_owned(),
            c: self.c.clone(),
            d: self.d,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_lag() {
        // 1/(s + 2): G(j2) = 1/(2 + 2j); step response (1 − e^{−2t})/2.
        let g = StateSpace {
            a: DMatrix::from_element(1, 1, -2.0),
            b: DVector::from_element(1, 1.0),
            c: RowDVector::from_element(1, 1.0),
            d: 0.0,
        };
        let h = g.response(C::new(0.0, 2.0));
        assert!((h - C::new(0.25, -0.25)).norm() < 1e-15);
        let y = g.step_response(0.7);
        assert!((y - (1.0 - (-1.4f64).exp()) / 2.0).abs() < 1e-14);
        let p = g.parallel(&g);
        assert!((p.response(C::new(0.0, 2.0)) - 2.0 * h).norm() < 1e-15);
    }

    #[test]
    fn zoh_steps_follow_the_continuous_step_response() {
        // A double integrator with a lag: held unit input, the discrete
        // states at k h equal the continuous step response there.
        let g = StateSpace {
            a: DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -50.0]),
            b: DVector::from_row_slice(&[0.0, 0.0, 50.0]),
            c: RowDVector::from_row_slice(&[1.0, 0.0, 0.0]),
            d: 0.0,
        };
        let dz = g.discretise(0.0005);
        let mut x = DVector::zeros(3);
        for k in 1..=400 {
            x = &dz.phi * &x + &dz.gamma;
            let y = (&dz.c * &x)[(0, 0)];
            let t = k as f64 * 0.0005;
            assert!(
                (y - g.step_response(t)).abs() <= 1e-12 * (1.0 + y.abs()),
                "{k}"
            );
        }
        // y = t²/2 − t/50 + (1 − e^{−50t})/2500 for this model.
        let t: f64 = 0.2;
        let want = t * t / 2.0 - t / 50.0 + (1.0 - (-50.0 * t).exp()) / 2500.0;
        assert!((g.step_response(t) - want).abs() < 1e-14);
    }
}
