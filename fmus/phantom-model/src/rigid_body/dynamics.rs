//! The joint-space dynamics of the PHANToM's first three joints (Bebek 2008,
//! 5.1; coefficients of NOTES §5):
//!
//! `M(θ) θ̈ + C(θ, θ̇) θ̇ + N(θ) = τ`   (5.1)
//!
//! `M11 = a0 + a1 cos 2q2 + a2 cos 2q3 + a3 cos q2 sin q3`, `M22`, `M33`
//! constant, `M23 = −e sin(q2 − q3)`, `M12 = M13 = 0`;
//! `N2 = g2 cos q2`, `N3 = g3 sin q3` (the potential `V = g2 sin q2 − g3 cos q3`).
//! `C θ̇` follows from `M` by the Christoffel symbols:
//! `(C θ̇)_i = Σ_j Ṁ_ij θ̇_j − ½ θ̇ᵀ (∂M/∂q_i) θ̇`.
//!
//! A point payload `m_p` at the tip adds `m_p Jᵀ J` to `M` and `m_p g ∂y/∂q`
//! to `N`; with the kinematics of [`super::kinematics`] that keeps the same
//! form: `a0 += m_p (l1² + l2²)/2`, `a1 += m_p l1²/2`, `a2 −= m_p l2²/2`,
//! `a3 += 2 m_p l1 l2`, `M22 += m_p l1²`, `M33 += m_p l2²`, `e += m_p l1 l2`,
//! `g2 += m_p g l1`, `g3 += m_p g l2`.

use nalgebra::{Matrix3, Vector3};

use super::parameters::LinkParameters;

/// The coefficients of M(θ) and N(θ) for given parameters, payload and gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dynamics {
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    m22: f64,
    m33: f64,
    e: f64,
    g2: f64,
    g3: f64,
}

impl Dynamics {
    /// The arm of `p` with a point mass `payload` (kg) at the tip, under
    /// gravity `g` (m/s², along −y).
    pub fn new(p: &LinkParameters, payload: f64, g: f64) -> Dynamics {
        let [ia_xx, ia_yy, ia_zz] = p.i_a;
        let [ic_xx, ic_yy, ic_zz] = p.i_c;
        let [ibe_xx, ibe_yy, ibe_zz] = p.i_be;
        let [idf_xx, idf_yy, idf_zz] = p.i_df;
        let (l1, l2, l3) = (p.l1, p.l2, p.l3);
        let (ma, mc, mp) = (p.m_a, p.m_c, payload);
        let l1s = l1 * l1;
        let l2s = l2 * l2;
        let l3s = l3 * l3;
        Dynamics {
            a0: (4.0 * ia_yy
                + 4.0 * ia_zz
                + 8.0 * p.i_base_yy
                + 4.0 * ibe_yy
                + 4.0 * ibe_zz
                + 4.0 * ic_yy
                + 4.0 * ic_zz
                + 4.0 * idf_yy
                + 4.0 * idf_zz
                + 4.0 * l1s * ma
                + l2s * ma
                + l1s * mc
                + 4.0 * l3s * mc)
                / 8.0
                + mp * (l1s + l2s) / 2.0,
            a1: (4.0 * ibe_yy - 4.0 * ibe_zz + 4.0 * ic_yy - 4.0 * ic_zz + l1s * (4.0 * ma + mc))
                / 8.0
                + mp * l1s / 2.0,
            a2: (4.0 * ia_yy - 4.0 * ia_zz + 4.0 * idf_yy
                - 4.0 * idf_zz
                - l2s * ma
                - 4.0 * l3s * mc)
                / 8.0
                - mp * l2s / 2.0,
            a3: l1 * (l2 * ma + l3 * mc) + 2.0 * mp * l1 * l2,
            m22: (4.0 * (ibe_xx + ic_xx + l1s * ma) + l1s * mc) / 4.0 + mp * l1s,
            m33: (4.0 * ia_xx + 4.0 * idf_xx + l2s * ma + 4.0 * l3s * mc) / 4.0 + mp * l2s,
            e: l1 * (l2 * ma + l3 * mc) / 2.0 + mp * l1 * l2,
            g2: g * (2.0 * l1 * ma + 2.0 * p.l5 * p.m_be + l1 * mc) / 2.0 + mp * g * l1,
            g3: g * (l2 * ma + 2.0 * l3 * mc - 2.0 * p.l6 * p.m_df) / 2.0 + mp * g * l2,
        }
    }

    /// The inertia matrix M(θ) (kg·m²).
    pub fn mass_matrix(&self, q: &Vector3<f64>) -> Matrix3<f64> {
        let m11 = self.a0
            + self.a1 * (2.0 * q[1]).cos()
            + self.a2 * (2.0 * q[2]).cos()
            + self.a3 * q[1].cos() * q[2].sin();
        let m23 = -self.e * (q[1] - q[2]).sin();
        Matrix3::new(m11, 0.0, 0.0, 0.0, self.m22, m23, 0.0, m23, self.m33)
    }

    /// ∂M/∂q2 and ∂M/∂q3 (M does not depend on q1).
    fn mass_matrix_partials(&self, q: &Vector3<f64>) -> [Matrix3<f64>; 2] {
        let (s2, c2) = q[1].sin_cos();
        let (s3, c3) = q[2].sin_cos();
        let c23 = (q[1] - q[2]).cos();
        let d2_11 = -2.0 * self.a1 * (2.0 * q[1]).sin() - self.a3 * s2 * s3;
        let d3_11 = -2.0 * self.a2 * (2.0 * q[2]).sin() + self.a3 * c2 * c3;
        let d2_23 = -self.e * c23;
        let d3_23 = self.e * c23;
        [
            Matrix3::new(d2_11, 0.0, 0.0, 0.0, 0.0, d2_23, 0.0, d2_23, 0.0),
            Matrix3::new(d3_11, 0.0, 0.0, 0.0, 0.0, d3_23, 0.0, d3_23, 0.0),
        ]
    }

    /// The Coriolis and centrifugal torques C(θ, θ̇) θ̇ (N·m).
    pub fn coriolis(&self, q: &Vector3<f64>, qd: &Vector3<f64>) -> Vector3<f64> {
        let [d2, d3] = self.mass_matrix_partials(q);
        // Ṁ = ∂M/∂q2 θ̇2 + ∂M/∂q3 θ̇3
        let m_dot = d2 * qd[1] + d3 * qd[2];
        // (C θ̇)_i = (Ṁ θ̇)_i − ½ θ̇ᵀ (∂M/∂q_i) θ̇
        let mut h = m_dot * qd;
        h[1] -= 0.5 * qd.dot(&(d2 * qd));
        h[2] -= 0.5 * qd.dot(&(d3 * qd));
        h
    }

    /// The gravity torques N(θ) (N·m).
    pub fn gravity(&self, q: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(0.0, self.g2 * q[1].cos(), self.g3 * q[2].sin())
    }

    /// The potential energy V(θ) with ∂V/∂θ = N(θ) (J, zero at θ = 0).
    pub fn potential(&self, q: &Vector3<f64>) -> f64 {
        self.g2 * q[1].sin() - self.g3 * (q[2].cos() - 1.0)
    }

    /// The total energy ½ θ̇ᵀ M θ̇ + V (J).
    pub fn energy(&self, q: &Vector3<f64>, qd: &Vector3<f64>) -> f64 {
        0.5 * qd.dot(&(self.mass_matrix(q) * qd)) + self.potential(q)
    }

    /// `M(θ)⁻¹ b`: joint 1 is decoupled (M12 = M13 = 0), joints 2 and 3 a 2×2
    /// block.
    pub fn solve_mass(&self, q: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
        let m = self.mass_matrix(q);
        let det = m[(1, 1)] * m[(2, 2)] - m[(1, 2)] * m[(1, 2)];
        Vector3::new(
            b[0] / m[(0, 0)],
            (m[(2, 2)] * b[1] - m[(1, 2)] * b[2]) / det,
            (m[(1, 1)] * b[2] - m[(1, 2)] * b[1]) / det,
        )
    }

    /// M(θ)⁻¹, by the same block formulas as [`Dynamics::solve_mass`].
    pub fn inverse_mass(&self, q: &Vector3<f64>) -> Matrix3<f64> {
        let m = self.mass_matrix(q);
        let det = m[(1, 1)] * m[(2, 2)] - m[(1, 2)] * m[(1, 2)];
        let off = -m[(1, 2)] / det;
        Matrix3::new(
            1.0 / m[(0, 0)],
            0.0,
            0.0,
            0.0,
            m[(2, 2)] / det,
            off,
            0.0,
            off,
            m[(1, 1)] / det,
        )
    }

    /// The joint accelerations θ̈ = M⁻¹ (τ − C θ̇ − N) under joint torques `tau` (N·m).
    pub fn acceleration(
        &self,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        tau: &Vector3<f64>,
    ) -> Vector3<f64> {
        self.solve_mass(q, &(tau - self.coriolis(q, qd) - self.gravity(q)))
    }
}
