//! The prototypes' static calibration curves (Figs 6.17 and 6.22): what the
//! mathematical model reports, f(x), for a true tip displacement x (mm).
//! The simulated sensor reports f(x) before calibration, as the prototypes
//! did, and the calibration inverts f.

/// `f(x) = c0 + c1 x + c2 x² + c3 x³`, increasing on the interval it is
/// used on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Calibration {
    /// Coefficients, ascending powers.
    pub c: [f64; 4],
}

impl Calibration {
    /// f(x).
    pub fn eval(&self, x: f64) -> f64 {
        self.c.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    /// f′(x).
    pub fn slope(&self, x: f64) -> f64 {
        self.c[1] + 2.0 * self.c[2] * x + 3.0 * self.c[3] * x * x
    }

    /// The interval around 0 on which f increases: between the roots of f′
    /// nearest 0 (unbounded for a linear f).
    pub fn monotone(&self) -> (f64, f64) {
        let (a, b, c) = (3.0 * self.c[3], 2.0 * self.c[2], self.c[1]);
        if a == 0.0 {
            return if b == 0.0 {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else if -c / b > 0.0 {
                (f64::NEG_INFINITY, -c / b)
            } else {
                (-c / b, f64::INFINITY)
            };
        }
        let disc = b * b - 4.0 * a * c;
        if disc <= 0.0 {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let (r1, r2) = (
            (-b - disc.sqrt()) / (2.0 * a),
            (-b + disc.sqrt()) / (2.0 * a),
        );
        (r1.min(r2), r1.max(r2))
    }

    /// x with f(x) = y on the increasing branch, or `None` where f does not
    /// reach y there. Newton from the linear guess, bracketed by bisection.
    pub fn invert(&self, y: f64) -> Option<f64> {
        let (lo, hi) = self.monotone();
        let (mut a, mut b) = (lo.max(-1e3), hi.min(1e3));
        if !(self.eval(a) <= y && y <= self.eval(b)) {
            return None;
        }
        let mut x = ((y - self.c[0]) / self.c[1]).clamp(a, b);
        for _ in 0..200 {
            let fx = self.eval(x) - y;
            if fx == 0.0 {
                return Some(x);
            }
            if fx < 0.0 {
                a = x;
            } else {
                b = x;
            }
            let newton = x - fx / self.slope(x);
            if newton == x {
                return Some(x); // the correction is below one ulp
            }
            x = if newton > a && newton < b {
                newton
            } else {
                0.5 * (a + b)
            };
            if b - a <= 1e-15 * (1.0 + x.abs()) {
                return Some(x);
            }
        }
        Some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fig 6.22's x fit rises between the roots of f′ = −0.0633x² + 0.049x +
    /// 1.3375, −4.23 and 5.00 mm; inverting round-trips there.
    #[test]
    fn cubic_inverts_on_its_rising_branch() {
        let f = Calibration {
            c: [-0.0163, 1.3375, 0.0245, -0.0211],
        };
        let (lo, hi) = f.monotone();
        assert!(
            (lo + 4.226).abs() < 1e-3 && (hi - 5.000).abs() < 1e-3,
            "{lo} {hi}"
        );
        for x in [-4.0, -1.0, 0.0, 0.3, 2.5, 4.9] {
            let back = f.invert(f.eval(x)).unwrap();
            assert!((back - x).abs() < 1e-12, "{x} {back}");
        }
        assert!(f.invert(f.eval(4.999) + 0.1).is_none());
        let lin = Calibration {
            c: [0.0249, 0.8819, 0.0, 0.0],
        };
        assert!((lin.invert(lin.eval(-5.5)).unwrap() + 5.5).abs() < 1e-13);
    }
}
