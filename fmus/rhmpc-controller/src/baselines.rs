//! The baseline controllers of Appendix A, on the same reduced model and
//! observer as the RHMPC.
//!
//! - PD (A.4)-(A.7): u = k_p (y_des − y) − k_d ẏ, the velocity from the
//!   observer's state through the continuous model, ẏ = C (A x̄ + B u),
//!   not from differencing. Since C B ≠ 0 for the reduced models, u appears
//!   on both sides and is solved for:
//!   u = (k_p (y_des − y) − k_d C A x̄) / (1 + k_d C B).
//! - Pole placement (A.8)-(A.19): K by Ackermann's formula
//!   ([`crate::placement`]), the steady-state feedforward from
//!   [N; N_f] = [[Φ − I, Γ], [H, 0]]⁻¹ [0; 1] (A.15), and
//!   u = (N_f + K N) y_des − K x̄ (A.19).

use nalgebra::{DMatrix, DVector, RowDVector};
use num_complex::Complex64 as C;

use crate::placement::state_feedback;
use crate::state_space::{Discrete, StateSpace};

/// PD control with the velocity from the model (A.4)-(A.7).
#[derive(Clone, Debug, PartialEq)]
pub struct Pd {
    /// k_p (N·mm per mm).
    pub kp: f64,
    /// k_d (N·mm per mm/s).
    pub kd: f64,
    /// C A (1 × n) and C B of the continuous model.
    ca: RowDVector<f64>,
    cb: f64,
}

impl Pd {
    /// PD gains on the continuous model `g` (whose states the observer estimates).
    pub fn new(g: &StateSpace, kp: f64, kd: f64) -> Result<Pd, String> {
        if !(kp.is_finite() && kd.is_finite() && kp >= 0.0 && kd >= 0.0) {
            return Err(format!(
                "PD gains kp = {kp}, kd = {kd} must be finite and not negative"
            ));
        }
        let cb = (&g.c * &g.b)[(0, 0)];
        if (1.0 + kd * cb).abs() < 1e-12 {
            return Err(format!("kd = {kd} makes 1 + kd·C·B vanish (C·B = {cb})"));
        }
        Ok(Pd {
            kp,
            kd,
            ca: &g.c * &g.a,
            cb,
        })
    }

    /// The torque for the reference `y_des`, the measured position `y` and
    /// the observer's state `x`.
    pub fn control(&self, y_des: f64, y: f64, x: &DVector<f64>) -> f64 {
        let cax: f64 = self.ca.iter().zip(x.iter()).map(|(a, b)| a * b).sum();
        (self.kp * (y_des - y) - self.kd * cax) / (1.0 + self.kd * self.cb)
    }
}

/// PD gains that place the rigid body c0/s² at natural frequency `f` (Hz)
/// with damping `zeta`: s² + k_d c0 s + k_p c0 = s² + 2ζω s + ω²   (A.4)
pub fn pd_gains(c0: f64, f: f64, zeta: f64) -> (f64, f64) {
    let w = 2.0 * std::f64::consts::PI * f;
    (w * w / c0, 2.0 * zeta * w / c0)
}

/// Pole-placement control with steady-state feedforward (A.8)-(A.19).
#[derive(Clone, Debug, PartialEq)]
pub struct PolePlacement {
    /// K (A.19).
    pub k: RowDVector<f64>,
    /// N: the state that outputs y_des = 1 at steady state (A.8), (A.15).
    pub n: DVector<f64>,
    /// N_f: the steady-state torque per unit y_des (A.12), (A.15).
    pub nf: f64,
    /// N̄ = N_f + K N (A.18).
    pub n_bar: f64,
}

impl PolePlacement {
    /// Places the closed-loop poles of `m` at `poles` (complex ones in
    /// conjugate pairs).
    pub fn new(m: &Discrete, poles: &[C]) -> Result<PolePlacement, String> {
        let k = state_feedback(&m.phi, &m.gamma, poles)?;
        let n = m.phi.nrows();
        // [[Φ − I, Γ], [H, 0]] [N; N_f] = [0; 1]   (A.15)
        let mut a = DMatrix::zeros(n + 1, n + 1);
        a.view_mut((0, 0), (n, n))
            .copy_from(&(&m.phi - DMatrix::identity(n, n)));
        a.view_mut((0, n), (n, 1)).copy_from(&m.gamma);
        a.view_mut((n, 0), (1, n)).copy_from(&m.c);
        let mut rhs = DVector::zeros(n + 1);
        rhs[n] = 1.0;
        let sol = a
            .lu()
            .solve(&rhs)
            .ok_or("(A.15) is singular: the model has a zero at z = 1")?;
        let nn = sol.rows(0, n).into_owned();
        let nf = sol[n];
        let n_bar = nf + (&k * &nn)[(0, 0)];
        Ok(PolePlacement {
            k,
            n: nn,
            nf,
            n_bar,
        })
    }

    /// The torque for the reference `y_des` and the observer's state `x` (A.19).
    pub fn control(&self, y_des: f64, x: &DVector<f64>) -> f64 {
        let kx: f64 = self.k.iter().zip(x.iter()).map(|(a, b)| a * b).sum();
        self.n_bar * y_des - kx
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::ReducedAxis;
    use armc_phantom::transfer_function::AXES;

    fn real(p: &[f64]) -> Vec<C> {
        p.iter().map(|&x| C::new(x, 0.0)).collect()
    }

    #[test]
    fn the_steady_state_feedforward_solves_a_15() {
        for g in AXES {
            let m = ReducedAxis::new(&g).unwrap().model().discretise(0.0005);
            let pp = PolePlacement::new(&m, &real(&[0.95, 0.96, 0.97, 0.98])).unwrap();
            // H N = 1 (A.11) and (Φ − I) N + Γ N_f = 0 (A.14).
            assert!(((&m.c * &pp.n)[(0, 0)] - 1.0).abs() < 1e-12);
            let r = (&m.phi - DMatrix::identity(4, 4)) * &pp.n + &m.gamma * pp.nf;
            assert!(r.amax() < 1e-12, "{r}");
        }
    }

    /// A step of 1 mm on the reduced model with the true state: the output
    /// after 1.5 s.
    fn settle(m: &Discrete, mut control: impl FnMut(f64, &DVector<f64>) -> f64) -> f64 {
        let mut x = DVector::zeros(4);
        for _ in 0..3000 {
            let y = (&m.c * &x)[(0, 0)];
            let u = control(y, &x);
            x = &m.phi * &x + &m.gamma * u;
        }
        (&m.c * &x)[(0, 0)]
    }

    #[test]
    fn both_baselines_reach_a_step_without_steady_state_error() {
        // The axes hold a double integrator: a constant reference needs no
        // torque at rest, and both controllers settle on it exactly.
        for (i, g) in AXES.iter().enumerate() {
            let r = ReducedAxis::new(g).unwrap();
            let m = r.model().discretise(0.0005);
            let pp = PolePlacement::new(&m, &real(&[0.97, 0.975, 0.98, 0.985])).unwrap();
            let y = settle(&m, |_, x| pp.control(1.0, x));
            assert!(
                (y - 1.0).abs() < 1e-6,
                "pole placement, axis {}: {y}",
                i + 1
            );
            // k_p, k_d for 5 Hz, ζ = 0.8 on the rigid body c₀/s².
            let (kp, kd) = pd_gains(r.split.c0, 5.0, 0.8);
            let pd = Pd::new(&r.model(), kp, kd).unwrap();
            let y = settle(&m, |y, x| pd.control(1.0, y, x));
            assert!((y - 1.0).abs() < 1e-6, "PD, axis {}: {y}", i + 1);
        }
    }

    #[test]
    fn placed_gains_are_the_fmus_default_gains() {
        // The kp_i, kd_i defaults of modeldescriptions/RhmpcController.xml
        // are this placement at 22 Hz, ζ 0.35 (their descriptions say so),
        // rounded to 5 significant digits.
        let md = &crate::fmu::MODEL_DESCRIPTION;
        let start = |name: &str| {
            md.reals
                .iter()
                .find(|v| v.name == name)
                .and_then(|v| v.start)
                .unwrap()
        };
        for (i, g) in AXES.iter().enumerate() {
            let (kp, kd) = pd_gains(ReducedAxis::new(g).unwrap().split.c0, 22.0, 0.35);
            let (kp0, kd0) = (
                start(&format!("kp_{}", i + 1)),
                start(&format!("kd_{}", i + 1)),
            );
            assert!(
                (kp / kp0 - 1.0).abs() < 1e-4,
                "axis {}: kp {kp} vs {kp0}",
                i + 1
            );
            assert!(
                (kd / kd0 - 1.0).abs() < 1e-4,
                "axis {}: kd {kd} vs {kd0}",
                i + 1
            );
        }
    }

    #[test]
    fn bad_gains_are_refused() {
        let r = ReducedAxis::new(&AXES[0]).unwrap();
        assert!(Pd::new(&r.model(), -1.0, 0.0).is_err());
        let m = r.model().discretise(0.0005);
        assert!(PolePlacement::new(&m, &real(&[0.5, 0.5, 1.0, 0.5])).is_err());
    }
}
