//! The flexures' mechanics (Bebek 2008, 6.3): tip displacement ↔ surface
//! strain at the gauge, and the force that bends them.
//!
//! Lengths in mm, strain in m/m, force in N, Young's modulus in Pa.

/// One lateral flexure element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Flexure {
    /// Design 1: a cantilever beam loaded at its free end, the rigid tool
    /// continuing `lever` mm beyond it to the tip (6.4)-(6.18).
    Cantilever {
        /// Beam length L.
        length: f64,
        /// Distance L_gauge from the free end to the gauge's centre.
        gauge: f64,
        /// Thickness d (= 2c).
        thickness: f64,
        /// Width b (I = b d³ / 12).
        width: f64,
        /// Tool length from the beam's free end to the tip at rest.
        lever: f64,
    },
    /// Design 2: a cross flexure, each bending leg clamped at both ends ±L,
    /// the rigid transducer of length L_tip pivoting at its centre
    /// (6.19)-(6.32).
    Cross {
        /// Half length L of a leg.
        length: f64,
        /// Distance L_gauge of the gauge from the centre.
        gauge: f64,
        /// Thickness d.
        thickness: f64,
        /// Width b.
        width: f64,
        /// Transducer length L_tip from the pivot to the tip at rest.
        tip_length: f64,
    },
}

impl Flexure {
    /// The tip's lateral displacement (mm) for gauge strain `eps` with the
    /// transducer extended by `dz` mm: (6.18) with the tip at `lever + dz`
    /// beyond the free end, or (6.31)-(6.32) with L_tip + dz.
    pub fn displacement(&self, eps: f64, dz: f64) -> f64 {
        match *self {
            Flexure::Cantilever {
                length: l,
                gauge,
                thickness: d,
                lever,
                ..
            } => {
                // y_tip = ε L² (3 a + 2 L) / (3 d L_gauge), a the tip's distance
                // beyond the free end   (6.18)
                eps * l * l * (3.0 * (lever + dz) + 2.0 * l) / (3.0 * d * gauge)
            }
            Flexure::Cross { tip_length, .. } => (tip_length + dz) * self.alpha(eps).cos(), // (6.32)
        }
    }

    /// The cross's k = d (2L − 3 L_gauge) of (6.28)-(6.31) and its L (design
    /// 2; `None` for a cantilever).
    fn cross_k(&self) -> Option<(f64, f64)> {
        match *self {
            Flexure::Cross {
                length,
                gauge,
                thickness,
                ..
            } => Some((thickness * (2.0 * length - 3.0 * gauge), length)),
            Flexure::Cantilever { .. } => None,
        }
    }

    /// α of (6.31): the transducer's angle to the cross's plane (design 2;
    /// π/2, upright, for a cantilever).
    fn alpha(&self, eps: f64) -> f64 {
        match self.cross_k() {
            // tan α = d (2L − 3 L_gauge) / (ε L²), α ∈ (0, π): the three cases
            // of (6.31) at once
            Some((k, l)) => k.atan2(eps * l * l),
            None => std::f64::consts::FRAC_PI_2,
        }
    }

    /// The gauge strain that puts the tip at lateral displacement `x` (mm)
    /// with the transducer extended by `dz`: the inverse of
    /// [`Flexure::displacement`], or `None` beyond the transducer's reach.
    pub fn strain(&self, x: f64, dz: f64) -> Option<f64> {
        match *self {
            Flexure::Cantilever { .. } => Some(x / self.displacement(1.0, dz)),
            Flexure::Cross { tip_length, .. } => {
                let (k, l) = self.cross_k()?;
                let c = x / (tip_length + dz); // cos α
                if c.abs() >= 1.0 {
                    return None;
                }
                // ε = d (2L − 3 L_gauge) / (L² tan α), tan α = √(1 − c²) / c
                Some(k * c / (l * l * (1.0 - c * c).sqrt()))
            }
        }
    }

    /// ∂x/∂ε and ∂x/∂dz of [`Flexure::displacement`] at (`eps`, `dz`).
    pub fn derivatives(&self, eps: f64, dz: f64) -> (f64, f64) {
        match *self {
            Flexure::Cantilever {
                length: l,
                gauge,
                thickness: d,
                ..
            } => (
                self.displacement(1.0, dz),
                // the slope at the free end (6.17) carries the extension sideways
                eps * l * l / (d * gauge),
            ),
            Flexure::Cross { tip_length, .. } => {
                let a = self.alpha(eps);
                // (always Some for a cross)
                let (k, l) = self.cross_k().unwrap_or_default();
                let l2 = l * l;
                // dα/dε = −k L² / (k² + ε² L⁴)
                let da = -k * l2 / (k * k + eps * eps * l2 * l2);
                (-(tip_length + dz) * a.sin() * da, a.cos())
            }
        }
    }

    /// The lateral force (N) at the tip that bends the flexure to strain `eps`,
    /// for Young's modulus `e` (Pa): P = −ε E I / (L_gauge c) (6.7), or for the
    /// cross the moment of (6.21) over the transducer's length.
    pub fn force(&self, eps: f64, e: f64) -> f64 {
        let mm = 1e-3;
        match *self {
            Flexure::Cantilever {
                gauge,
                thickness,
                width,
                ..
            } => {
                let i = width * mm * (thickness * mm).powi(3) / 12.0;
                eps * e * i / (gauge * mm * thickness * mm / 2.0)
            }
            Flexure::Cross {
                length,
                gauge,
                thickness,
                width,
                tip_length,
            } => {
                let i = width * mm * (thickness * mm).powi(3) / 12.0;
                // |M| = 8 ε E I L / (d (2L − 3 L_gauge))   (6.21)
                let m =
                    8.0 * eps * e * i * length / (thickness * mm * (2.0 * length - 3.0 * gauge));
                m / (tip_length * mm)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BEAM: Flexure = Flexure::Cantilever {
        length: 25.0,
        gauge: 22.5,
        thickness: 0.3,
        width: 2.0,
        lever: 150.0,
    };
    const CROSS: Flexure = Flexure::Cross {
        length: 5.0,
        gauge: 1.5,
        thickness: 0.18,
        width: 2.7,
        tip_length: 61.0,
    };

    /// (6.18) against the superposition of a cantilever's end deflection
    /// P L³/(3EI) and its end slope P L²/(2EI) carried over the lever, with
    /// the strain at the gauge ε = P L_gauge c / (E I) (textbook route).
    #[test]
    fn cantilever_matches_beam_theory() {
        let (l, lg, d, a) = (25.0_f64, 22.5, 0.3, 150.0);
        let eps = 3e-4;
        let p_over_ei = eps / (lg * d / 2.0);
        let want = p_over_ei * l.powi(3) / 3.0 + p_over_ei * l * l / 2.0 * a;
        assert!((BEAM.displacement(eps, 0.0) / want - 1.0).abs() < 1e-12);
        assert!((BEAM.strain(want, 0.0).unwrap() / eps - 1.0).abs() < 1e-12);
    }

    /// (6.26)-(6.28) integrate (6.23): a finite-difference check of the
    /// elastic curve's slope at the pivot against the closed form.
    #[test]
    fn cross_slope_and_inverse() {
        for eps in [-2e-3, -1e-4, 0.0, 5e-4, 1.6e-3] {
            let x = CROSS.displacement(eps, 0.0);
            if eps != 0.0 {
                assert!((CROSS.strain(x, 0.0).unwrap() / eps - 1.0).abs() < 1e-12);
            }
            assert!(x.signum() == eps.signum() || eps == 0.0);
        }
        assert!(CROSS.strain(61.0, 0.0).is_none());
        // y(x) of (6.26) has slope (6.28) at x = 0⁻.
        let (l, lg, d, eps) = (5.0_f64, 1.5, 0.18, 1e-3);
        let y = |x: f64| -eps * x * (x + l).powi(2) / (d * (2.0 * l - 3.0 * lg));
        let fd = (y(-1e-7) - y(-2e-7)) / 1e-7;
        let closed = -eps * l * l / (d * (2.0 * l - 3.0 * lg));
        assert!((fd - closed).abs() < 1e-6 * closed.abs());
    }

    #[test]
    fn derivatives_are_those_of_the_displacement() {
        for f in [BEAM, CROSS] {
            for (eps, dz) in [(1e-4, 0.0), (-7e-4, 2.0), (1.2e-3, -3.0)] {
                let (de, dd) = f.derivatives(eps, dz);
                let fe = (f.displacement(eps + 1e-9, dz) - f.displacement(eps - 1e-9, dz)) / 2e-9;
                let fz = (f.displacement(eps, dz + 1e-6) - f.displacement(eps, dz - 1e-6)) / 2e-6;
                assert!((de - fe).abs() < 1e-6 * fe.abs(), "{f:?} {de} {fe}");
                assert!(
                    (dd - fz).abs() < 1e-6 * fz.abs().max(1e-9),
                    "{f:?} {dd} {fz}"
                );
            }
        }
    }
}
