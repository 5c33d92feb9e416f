//! The prediction observer of Appendix A.1:
//!
//! ```text
//! x̄[k+1] = Φ x̄[k] + Γ u[k] + L_p (y[k] − H x̄[k])                      (A.3)
//! ```
//!
//! with L_p from Ackermann's formula ([`crate::placement`]): the observer's
//! error dynamics Φ − L_p H get the poles pᵢ (the thesis chose them between
//! 0.5 and 0.9).

use nalgebra::DVector;

use crate::placement::observer_gain;

use crate::state_space::Discrete;

/// A prediction observer.
#[derive(Clone, Debug, PartialEq)]
pub struct Observer {
    /// The observer gain L_p.
    pub gain: DVector<f64>,
    /// The estimate x̄[k].
    pub state: DVector<f64>,
    /// Scratch for the next estimate (a step allocates nothing).
    next: DVector<f64>,
}

impl Observer {
    /// An observer with poles `poles`, starting from x̄ = 0.
    pub fn new(m: &Discrete, poles: &[f64]) -> Result<Observer, String> {
        Ok(Observer {
            gain: observer_gain(&m.phi, &m.c, poles)?,
            state: DVector::zeros(m.phi.nrows()),
            next: DVector::zeros(m.phi.nrows()),
        })
    }

    /// One step of (A.3) with the measured output `y` and the control `u`
    /// applied over the step.
    pub fn step(&mut self, m: &Discrete, y: f64, u: f64) {
        let hx: f64 = m.c.iter().zip(self.state.iter()).map(|(c, x)| c * x).sum();
        let innovation = y - hx;
        self.next.gemv(1.0, &m.phi, &self.state, 0.0);
        self.next.axpy(u, &m.gamma, 1.0);
        self.next.axpy(innovation, &self.gain, 1.0);
        std::mem::swap(&mut self.state, &mut self.next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::ReducedAxis;
    use armc_phantom::transfer_function::AXES;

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
    }
}
