//! Exact zero-order-hold discretisation of one axis.
//!
//! Realisation: controllable canonical form in the time scaled by the internal
//! step `h` (τ = t / h, p = s h). With `ã_k = a_k h^(6-k)` and `b̃_k = b_k h^(6-k)`,
//! `G(s) = Ñ(p) / D̃(p)` exactly, and the scaled coefficients are all of order
//! one or below, where the unscaled companion matrix has entries up to 1e11:
//!
//! `dx/dτ = Ã x + B̃ u`, `Ã` the companion matrix of `D̃`, `B̃ = b̃0 e6`,
//! `y = C̃ x` with `C̃ = [1 b̃1/b̃0 … b̃4/b̃0 0]`, and, since `C̃ B̃ = 0` (relative
//! degree 2), `dy/dt = (1/h) C̃ Ã x = (1/h) [0 1 b̃1/b̃0 … b̃4/b̃0] x`.
//! (The states are those of the plain controllable form scaled by b̃0, so that
//! the first state *is* the rigid-body position and a rest position is exact.)
//!
//! Over one internal step (Δτ = 1), with the input held:
//! `x[k+1] = Φ x[k] + Γ u[k]`, `[Φ Γ; 0 1] = exp([Ã B̃; 0 0])`
//! (Van Loan's augmented matrix exponential; nalgebra's Padé scaling and squaring,
//! Higham 2005).

use nalgebra::{SMatrix, SVector};

use crate::transfer_function::TransferFunction;

/// Number of states per axis.
pub const N: usize = 6;

/// One axis discretised at internal step `h`.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscreteAxis {
    /// The internal step (s).
    pub h: f64,
    /// Φ = e^Ã.
    pub phi: SMatrix<f64, N, N>,
    /// Γ = ∫₀¹ e^{Ãσ} dσ B̃.
    pub gamma: SVector<f64, N>,
    /// Position output row C̃ (mm), `C̃[0] = 1`.
    pub c_position: SVector<f64, N>,
    /// Velocity output row (1/h) C̃ Ã (mm/s).
    pub c_velocity: SVector<f64, N>,
    /// Van Loan's generator `[Ã B̃; 0 0]` in the scaled time τ = t / h.
    generator: SMatrix<f64, 7, 7>,
}

/// The zero-order-hold transition over one interval: `x ← Φ x + Γ u`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hold {
    /// Φ = e^{Ã Δτ}.
    pub phi: SMatrix<f64, N, N>,
    /// Γ = ∫₀^Δτ e^{Ãσ} dσ B̃.
    pub gamma: SVector<f64, N>,
}

impl Hold {
    /// x ← Φ x + Γ u.
    pub fn step(&self, x: &mut SVector<f64, N>, u: f64) {
        *x = self.phi * *x + self.gamma * u;
    }
}

impl DiscreteAxis {
    /// Discretises `g` at internal step `h` (s).
    pub fn new(g: &TransferFunction, h: f64) -> DiscreteAxis {
        // ã_k = a_k h^(6-k), b̃_k = b_k h^(6-k)
        let scaled = |c: f64, k: usize| c * h.powi((N - k) as i32);
        let mut m = SMatrix::<f64, 7, 7>::zeros();
        for k in 0..N - 1 {
            m[(k, k + 1)] = 1.0; // ẋ_k = x_{k+1}
        }
        for k in 0..N {
            m[(N - 1, k)] = -scaled(g.den[k], k); // ẋ_6 = −Σ ã_k x_{k+1} + u
        }
        let b0 = scaled(g.num[0], 0);
        m[(N - 1, N)] = b0; // B̃ = b̃0 e6, in the augmented column
        let generator = m;
        let e = m.exp();
        let phi = e.fixed_view::<N, N>(0, 0).into_owned();
        let gamma = e.fixed_view::<N, 1>(0, N).into_owned();
        let mut c_position = SVector::<f64, N>::zeros();
        let mut c_velocity = SVector::<f64, N>::zeros();
        for k in 0..5 {
            c_position[k] = scaled(g.num[k], k) / b0;
            c_velocity[k + 1] = scaled(g.num[k], k) / b0 / h;
        }
        c_position[0] = 1.0; // b̃0 / b̃0, exactly
        DiscreteAxis {
            h,
            phi,
            gamma,
            c_position,
            c_velocity,
            generator,
        }
    }

    /// The exact zero-order hold over an interval of `dt` seconds in this
    /// axis's state coordinates (those of the internal step `h`):
    /// `[Φ Γ; 0 1] = exp([Ã B̃; 0 0] dt / h)`. Any `dt > 0` works, down to a few
    /// ulps (then Φ = I and Γ ≈ 0 to rounding).
    pub fn hold(&self, dt: f64) -> Hold {
        let e = (self.generator * (dt / self.h)).exp();
        Hold {
            phi: e.fixed_view::<N, N>(0, 0).into_owned(),
            gamma: e.fixed_view::<N, 1>(0, N).into_owned(),
        }
    }

    /// The state at rest at position `y0`: only the deepest integrator is non-zero
    /// (x1 = y0), so the velocity is zero and, with zero torque, stays so.
    pub fn rest_state(&self, y0: f64) -> SVector<f64, N> {
        let mut x = SVector::<f64, N>::zeros();
        x[0] = y0;
        x
    }

    /// One internal step with torque `u` held: x ← Φ x + Γ u.
    pub fn step(&self, x: &mut SVector<f64, N>, u: f64) {
        *x = self.phi * *x + self.gamma * u;
    }

    /// Position (mm) in state `x`.
    pub fn position(&self, x: &SVector<f64, N>) -> f64 {
        self.c_position.dot(x)
    }

    /// Velocity (mm/s) in state `x`.
    pub fn velocity(&self, x: &SVector<f64, N>) -> f64 {
        self.c_velocity.dot(x)
    }
}
