//! Continuous Lyapunov equations A X + X Aᵀ + M = 0 for small n, solved as
//! the linear system (I ⊗ A + A ⊗ I) vec X = −vec M (n² unknowns: 36 for the
//! 6-state axes), and the Gramians of a stable model.

use nalgebra::DMatrix;

use crate::state_space::StateSpace;

/// The solution X of A X + X Aᵀ + M = 0, symmetrised; `None` when A has
/// eigenvalues λᵢ + λⱼ = 0 (no unique solution).
pub fn solve(a: &DMatrix<f64>, m: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let mut k = DMatrix::zeros(n * n, n * n);
    // vec(A X) = (I ⊗ A) vec X, vec(X Aᵀ) = (A ⊗ I) vec X; column-major vec.
    for j in 0..n {
        for i in 0..n {
            let row = j * n + i;
            for l in 0..n {
                k[(row, j * n + l)] += a[(i, l)];
                k[(row, l * n + i)] += a[(j, l)];
            }
        }
    }
    let rhs = -DMatrix::from_iterator(n * n, 1, m.iter().copied());
    let x = k.lu().solve(&rhs)?;
    let x = DMatrix::from_iterator(n, n, x.iter().copied());
    Some((&x + x.transpose()) * 0.5)
}

/// The controllability and observability Gramians P, Q of a stable model:
/// A P + P Aᵀ + B Bᵀ = 0, Aᵀ Q + Q A + Cᵀ C = 0.
pub fn gramians(g: &StateSpace) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
    let bb = &g.b * g.b.transpose();
    let cc = g.c.transpose() * &g.c;
    Some((solve(&g.a, &bb)?, solve(&g.a.transpose(), &cc)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residual_is_zero_and_a_scalar_case_is_exact() {
        // a x + x a + m = 0 → x = −m / 2a.
        let x = solve(
            &DMatrix::from_element(1, 1, -3.0),
            &DMatrix::from_element(1, 1, 2.0),
        )
        .unwrap();
        assert!((x[(0, 0)] - 1.0 / 3.0).abs() < 1e-15);
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, -2.0, -1.0, 0.5, 0.0, 0.3, -4.0]);
        let m = DMatrix::from_row_slice(3, 3, &[1.0, 0.2, 0.0, 0.2, 2.0, 0.1, 0.0, 0.1, 0.5]);
        let x = solve(&a, &m).unwrap();
        let r = &a * &x + &x * a.transpose() + &m;
        assert!(r.amax() < 1e-13, "{r}");
        // λ = 0 has no unique solution.
        assert!(solve(&DMatrix::zeros(2, 2), &m.view((0, 0), (2, 2)).into_owned()).is_none());
    }
}
