//! Model reduction of the PHANToM axes (section 5.1: "Reduced realizations
//! were obtained using Schur balanced model reduction").
//!
//! Each axis of Appendix B is G(s) = N(s) / (s² D(s)), deg N = 4, deg D = 4:
//! a rigid-body double integrator and two lightly damped structural modes,
//! each nearly cancelled by a pair of zeros (axis 1: poles near 26.8 Hz
//! against zeros near 26.2 Hz, and so on). The near cancellations make those
//! modes weakly controllable and observable, which is what made the full
//! realisations ill conditioned.
//!
//! Balanced truncation needs a stable system, so the axis is split first,
//! as MATLAB's `balred` and `schurmr` split unstable parts:
//!
//! ```text
//! G(s) = c₀/s² + c₁/s + G_s(s),   c₀ = N(0)/D(0),
//! c₁ = (N'(0) D(0) − N(0) D'(0)) / D(0)²,   G_s = (N − (c₀ + c₁ s) D) / (s² D)
//! ```
//!
//! The rigid-body part is kept exactly (2 states). G_s (4 states, the two
//! modes) is realised in real modal form, one 2 × 2 block
//! [[σ, ω], [−ω, σ]] per mode, and reduced to 2 states by the Schur method
//! of Safonov and Chiang (1989): with the Gramians P, Q, the Hankel singular
//! values σᵢ = √λᵢ(PQ); orthonormal bases V_R, V_L of the right and left
//! invariant subspaces of PQ for the k largest eigenvalues; E = V_Lᵀ V_R =
//! U_E Σ_E V_Eᵀ; S_L = V_L U_E Σ_E^{−1/2}, S_R = V_R V_E Σ_E^{−1/2};
//! A_r = S_Lᵀ A S_R, B_r = S_Lᵀ B, C_r = C S_R. The bases come from the
//! square-root factors (P = L_c L_cᵀ, Q = L_o L_oᵀ, L_oᵀ L_c = U Σ Vᵀ:
//! span L_c V₁ and span L_o U₁ are those invariant subspaces), which spans
//! the same subspaces as the ordered Schur vectors without forming PQ; the
//! reduced model is the same up to a change of state coordinates. The error
//! bound of balanced truncation holds: ‖G_s − G_r‖∞ ≤ 2 Σ_{i>k} σᵢ.

use armc_phantom::transfer_function::TransferFunction;
use nalgebra::{DMatrix, DVector, RowDVector};
use num_complex::Complex64 as C;

use crate::lyapunov;
use crate::state_space::StateSpace;

/// A polynomial's value at s, coefficients in ascending powers.
fn poly(c: &[f64], s: C) -> C {
    c.iter().rev().fold(C::new(0.0, 0.0), |acc, &x| acc * s + x)
}

/// An axis split into its rigid-body and stable parts.
#[derive(Clone, Debug, PartialEq)]
pub struct Split {
    /// c₀ (mm per N·mm per s²): the rigid-body gain.
    pub c0: f64,
    /// c₁ (mm per N·mm per s).
    pub c1: f64,
    /// The stable part G_s in real modal form (4 states, two 2 × 2 blocks).
    pub stable: StateSpace,
    /// The modes' natural frequencies (Hz) and damping ratios, in the order
    /// of the blocks.
    pub modes: Vec<(f64, f64)>,
}

impl Split {
    /// c₀/s² + c₁/s as a 2-state model: ẋ₁ = x₂, ẋ₂ = u, y = c₀ x₁ + c₁ x₂.
    pub fn rigid(&self) -> StateSpace {
        StateSpace {
            a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]),
            b: DVector::from_row_slice(&[0.0, 1.0]),
            c: RowDVector::from_row_slice(&[self.c0, self.c1]),
            d: 0.0,
        }
    }

    /// The whole axis again: rigid body in parallel with the stable part.
    pub fn full(&self) -> StateSpace {
        self.rigid().parallel(&self.stable)
    }
}

/// Splits an Appendix B transfer function (see the module documentation).
pub fn split(g: &TransferFunction) -> Result<Split, String> {
    let n = &g.num; // b0..b4
    let d: [f64; 5] = [g.den[2], g.den[3], g.den[4], g.den[5], g.den[6]]; // D(s)
    if g.den[0] != 0.0 || g.den[1] != 0.0 || d[0] == 0.0 {
        return Err("the transfer function is not N(s) / (s² D(s)) with D(0) ≠ 0".into());
    }
    let c0 = n[0] / d[0];
    let c1 = (n[1] * d[0] - n[0] * d[1]) / (d[0] * d[0]);
    // P = N − (c0 + c1 s) D, whose s⁰ and s¹ coefficients vanish: G_s = (P / s²) / D.
    let mut p = [0.0; 6];
    for i in 0..5 {
        p[i] += n[i] - c0 * d[i];
        p[i + 1] -= c1 * d[i];
    }
    let ns = [p[2], p[3], p[4], p[5]];
    // The poles of D: the eigenvalues of its companion matrix (monic, d[4] = 1).
    let mut comp = DMatrix::zeros(4, 4);
    for i in 0..3 {
        comp[(i + 1, i)] = 1.0;
    }
    for i in 0..4 {
        comp[(i, 3)] = -d[i] / d[4];
    }
    let eig = comp.complex_eigenvalues();
    let mut upper: Vec<C> = eig.iter().copied().filter(|z| z.im > 0.0).collect();
    if upper.len() != 2 {
        return Err(format!(
            "expected two complex pole pairs in D(s), found the poles {:?}",
            eig.as_slice()
        ));
    }
    upper.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    // Partial fractions G_s = Σ (u_i s + v_i) / q_i(s), q_i = s² − 2σ_i s + |p_i|²:
    // Ns = (u1 s + v1) q2 + (u2 s + v2) q1, matched coefficient by coefficient.
    let q: Vec<[f64; 3]> = upper
        .iter()
        .map(|p| [p.norm_sqr(), -2.0 * p.re, 1.0])
        .collect();
    let mut m = DMatrix::zeros(4, 4);
    // unknowns [v1, u1, v2, u2]; (v + u s)(q0 + q1 s + s²)
    for (block, qq) in [(0usize, q[1]), (2, q[0])] {
        for (k, &qk) in qq.iter().enumerate() {
            m[(k, block)] += qk; // v · q_k s^k
            m[(k + 1, block + 1)] += qk; // u s · q_k s^k
        }
    }
    let coef = m
        .lu()
        .solve(&DVector::from_row_slice(&ns))
        .ok_or("the two modes share poles: no partial fractions")?;
    // Each (u s + v) / ((s − σ)² + ω²) as A = [[σ, ω], [−ω, σ]], B = [0, 1]ᵀ,
    // C = [(v + u σ)/ω, u].
    let mut stable: Option<StateSpace> = None;
    let mut modes = Vec::new();
    for (i, pole) in upper.iter().enumerate() {
        let (v, u) = (coef[2 * i], coef[2 * i + 1]);
        let (s, w) = (pole.re, pole.im);
        let block = StateSpace {
            a: DMatrix::from_row_slice(2, 2, &[s, w, -w, s]),
            b: DVector::from_row_slice(&[0.0, 1.0]),
            c: RowDVector::from_row_slice(&[(v + u * s) / w, u]),
            d: 0.0,
        };
        modes.push((pole.norm() / (2.0 * std::f64::consts::PI), -s / pole.norm()));
        stable = Some(match stable {
            None => block,
            Some(g) => g.parallel(&block),
        });
    }
    Ok(Split {
        c0,
        c1,
        stable: stable.expect("two modes"),
        modes,
    })
}

/// The full transfer function's value at s, for checks.
pub fn response(g: &TransferFunction, s: C) -> C {
    poly(&g.num, s) / poly(&g.den, s)
}

/// A reduction of the stable part.
#[derive(Clone, Debug, PartialEq)]
pub struct Reduced {
    /// The Hankel singular values of the stable part, largest first.
    pub hankel: Vec<f64>,
    /// The reduced stable part (k states).
    pub stable: StateSpace,
    /// 2 Σ of the discarded Hankel singular values: the bound on
    /// max_ω |G_s(jω) − G_r(jω)|.
    pub bound: f64,
    /// The Gramians of the stable part.
    pub gramians: (DMatrix<f64>, DMatrix<f64>),
}

fn cholesky_factor(x: &DMatrix<f64>, what: &str) -> Result<DMatrix<f64>, String> {
    x.clone().cholesky().map(|c| c.l()).ok_or_else(|| {
        format!("the {what} Gramian is not positive definite: the model is not minimal")
    })
}

/// Orthonormal basis of the columns of `m` (thin QR).
fn orthonormal(m: DMatrix<f64>) -> DMatrix<f64> {
    m.qr().q()
}

/// Reduces a stable model to `k` states by the Schur method (module
/// documentation).
pub fn schur_balanced_truncation(g: &StateSpace, k: usize) -> Result<Reduced, String> {
    let n = g.order();
    if k == 0 || k > n {
        return Err(format!("cannot reduce {n} states to {k}"));
    }
    let (p, q) = lyapunov::gramians(g).ok_or("the model is not stable: no Gramians")?;
    let lc = cholesky_factor(&p, "controllability")?;
    let lo = cholesky_factor(&q, "observability")?;
    let svd = (lo.transpose() * &lc).svd(true, true);
    let (u, vt) = (svd.u.ok_or("SVD failed")?, svd.v_t.ok_or("SVD failed")?);
    // nalgebra's SVD is not sorted: order by singular value, largest first.
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let hankel: Vec<f64> = idx.iter().map(|&i| svd.singular_values[i]).collect();
    let u1 = DMatrix::from_fn(n, k, |r, c| u[(r, idx[c])]);
    let v1 = DMatrix::from_fn(n, k, |r, c| vt[(idx[c], r)]);
    let vr = orthonormal(&lc * v1);
    let vl = orthonormal(&lo * u1);
    let e = vl.transpose() * &vr;
    let esvd = e.svd(true, true);
    let (ue, vte) = (esvd.u.ok_or("SVD failed")?, esvd.v_t.ok_or("SVD failed")?);
    let inv_sqrt = DMatrix::from_diagonal(&esvd.singular_values.map(|s| 1.0 / s.sqrt()));
    let sl = &vl * &ue * &inv_sqrt;
    let sr = &vr * vte.transpose() * &inv_sqrt;
    let stable = StateSpace {
        a: sl.transpose() * &g.a * &sr,
        b: sl.transpose() * &g.b,
        c: &g.c * &sr,
        d: g.d,
    };
    let bound = 2.0 * hankel[k..].iter().sum::<f64>();
    Ok(Reduced {
        hankel,
        stable,
        bound,
        gramians: (p, q),
    })
}

/// An axis reduced to 4 states: the rigid body kept, the stable part
/// truncated to its dominant mode.
#[derive(Clone, Debug, PartialEq)]
pub struct ReducedAxis {
    /// The split.
    pub split: Split,
    /// The reduction of its stable part.
    pub reduced: Reduced,
}

impl ReducedAxis {
    /// Reduces `g`.
    pub fn new(g: &TransferFunction) -> Result<ReducedAxis, String> {
        let split = split(g)?;
        let reduced = schur_balanced_truncation(&split.stable, 2)?;
        Ok(ReducedAxis { split, reduced })
    }

    /// The 4-state model: rigid body in parallel with the reduced stable part.
    pub fn model(&self) -> StateSpace {
        self.split.rigid().parallel(&self.reduced.stable)
    }

    /// The natural frequency (rad/s) of the resonance the reduction kept:
    /// the magnitude of the reduced stable part's eigenvalues (their
    /// geometric mean, should they be real).
    pub fn mode_omega(&self) -> f64 {
        let eig = self.reduced.stable.a.complex_eigenvalues();
        eig.iter().map(|z| z.norm()).product::<f64>().sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use armc_phantom::transfer_function::AXES;

    fn log_frequencies(n: usize) -> Vec<f64> {
        // 0.1 Hz to 1 kHz (rad/s).
        (0..n)
            .map(|i| 2.0 * std::f64::consts::PI * 0.1 * 1e4f64.powf(i as f64 / (n - 1) as f64))
            .collect()
    }

    #[test]
    fn the_split_reproduces_appendix_b() {
        // Rigid body + modal stable part = (B.1)-(B.3), relative 1e-10 at 200 frequencies.
        for g in AXES {
            let s = split(&g).unwrap();
            assert!((s.c0 - g.rigid_body_gain()).abs() < 1e-15 * s.c0);
            let full = s.full();
            for w in log_frequencies(200) {
                let z = C::new(0.0, w);
                let want = response(&g, z);
                let got = full.response(z);
                assert!(
                    (got - want).norm() <= 1e-10 * want.norm(),
                    "{w}: {got} against {want}"
                );
            }
        }
    }

    #[test]
    fn reduced_error_is_within_twice_the_discarded_hankel_values() {
        for g in AXES {
            let r = ReducedAxis::new(&g).unwrap();
            assert_eq!(r.model().order(), 4);
            let mut worst: f64 = 0.0;
            for w in log_frequencies(200) {
                let z = C::new(0.0, w);
                let e = (r.split.stable.response(z) - r.reduced.stable.response(z)).norm();
                worst = worst.max(e);
                assert!(
                    e <= r.reduced.bound * (1.0 + 1e-9),
                    "{w}: {e} > {}",
                    r.reduced.bound
                );
            }
            // The reduced model is exact at DC in the rigid body and stable.
            let eig = r.reduced.stable.a.complex_eigenvalues();
            assert!(eig.iter().all(|z| z.re < 0.0), "{eig:?}");
            assert!(worst > 0.0);
        }
    }

    #[test]
    fn refuses_what_it_cannot_reduce() {
        let s = split(&AXES[0]).unwrap();
        assert!(schur_balanced_truncation(&s.stable, 0).is_err());
        assert!(
            schur_balanced_truncation(&s.rigid(), 1)
                .unwrap_err()
                .contains("not stable")
        );
    }
}
