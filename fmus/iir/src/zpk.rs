//! Filters as zeros, poles and gain: the analog Chebyshev type II prototype,
//! low-pass frequency scaling, the bilinear transform, and the pairing into
//! second-order sections. Each step is the one `scipy.signal` takes
//! (`cheb2ap`, `lp2lp_zpk`, `bilinear_zpk`, `zpk2sos` with `pairing='nearest'`),
//! so that a design here has the same sections as scipy's, in the same order.

use num_complex::Complex64 as C;

use crate::sos::Section;

/// A transfer function k·Π(s − zᵢ)/Π(s − pᵢ) (or in z).
#[derive(Clone, Debug, PartialEq)]
pub struct Zpk {
    /// Zeros.
    pub z: Vec<C>,
    /// Poles.
    pub p: Vec<C>,
    /// Gain.
    pub k: f64,
}

impl Zpk {
    /// The analog Chebyshev type II low-pass prototype of order `n` with
    /// stop-band attenuation `rs` dB, stop-band edge at 1 rad/s (`cheb2ap`).
    pub fn cheb2ap(n: usize, rs: f64) -> Zpk {
        if n == 0 {
            return Zpk {
                z: vec![],
                p: vec![],
                k: 1.0,
            };
        }
        let nf = n as f64;
        // Ripple factor ε and μ = asinh(1/ε)/N.
        let de = 1.0 / (10f64.powf(0.1 * rs) - 1.0).sqrt();
        let mu = (1.0 / de).asinh() / nf;
        // Zeros on the imaginary axis at j/sin(mπ/2N), m odd (even N) or even ≠ 0 (odd N).
        let m: Vec<i64> = if n % 2 == 1 {
            (-(n as i64) + 1..0)
                .step_by(2)
                .chain((2..n as i64).step_by(2))
                .collect()
        } else {
            (-(n as i64) + 1..n as i64).step_by(2).collect()
        };
        let z: Vec<C> = m
            .iter()
            .map(|&m| {
                let s = (m as f64 * std::f64::consts::PI / (2.0 * nf)).sin();
                // −conj(j / sin) = j / sin
                -(C::new(0.0, 1.0) / s).conj()
            })
            .collect();
        // Butterworth poles, warped into Chebyshev II and inverted.
        let p: Vec<C> = (-(n as i64) + 1..n as i64)
            .step_by(2)
            .map(|i| {
                let b = -(C::new(0.0, std::f64::consts::PI * i as f64 / (2.0 * nf))).exp();
                let w = C::new(mu.sinh() * b.re, mu.cosh() * b.im);
                1.0 / w
            })
            .collect();
        let num: C = p.iter().map(|p| -p).product();
        let den: C = z.iter().map(|z| -z).product();
        let k = (num / den).re;
        Zpk { z, p, k }
    }

    /// Scales a low-pass with its edge at 1 rad/s to `wo` rad/s (`lp2lp_zpk`).
    pub fn lp2lp(&self, wo: f64) -> Zpk {
        let degree = self.p.len() as i32 - self.z.len() as i32;
        Zpk {
            z: self.z.iter().map(|z| z * wo).collect(),
            p: self.p.iter().map(|p| p * wo).collect(),
            k: self.k * wo.powi(degree),
        }
    }

    /// The bilinear transform s = 2 fs (z − 1)/(z + 1) (`bilinear_zpk`); the
    /// zeros at infinity map to z = −1.
    pub fn bilinear(&self, fs: f64) -> Zpk {
        let degree = self.p.len().saturating_sub(self.z.len());
        let fs2 = 2.0 * fs;
        let map = |s: &C| (fs2 + s) / (fs2 - s);
        let mut z: Vec<C> = self.z.iter().map(map).collect();
        z.extend(std::iter::repeat_n(C::new(-1.0, 0.0), degree));
        let num: C = self.z.iter().map(|z| fs2 - z).product();
        let den: C = self.p.iter().map(|p| fs2 - p).product();
        Zpk {
            z,
            p: self.p.iter().map(map).collect(),
            k: self.k * (num / den).re,
        }
    }

    /// Second-order sections, paired as `zpk2sos(z, p, k, pairing='nearest')`:
    /// the pole nearest the unit circle goes with the zero nearest to it, into
    /// the last section; the gain goes into the first.
    pub fn to_sos(&self) -> Vec<Section> {
        let (mut z, mut p) = (self.z.clone(), self.p.clone());
        if z.is_empty() && p.is_empty() {
            return vec![Section::new([self.k, 0.0, 0.0], [1.0, 0.0, 0.0])];
        }
        // The same number of poles and zeros, padded at the origin, and even.
        while p.len() < z.len() {
            p.push(C::new(0.0, 0.0));
        }
        while z.len() < p.len() {
            z.push(C::new(0.0, 0.0));
        }
        let n_sections = p.len().div_ceil(2);
        if p.len() % 2 == 1 {
            p.push(C::new(0.0, 0.0));
            z.push(C::new(0.0, 0.0));
        }
        let mut z = cplxreal(&z);
        let mut p = cplxreal(&p);
        let mut sos = vec![Section::new([0.0; 3], [0.0; 3]); n_sections];
        for si in (0..n_sections).rev() {
            // The "worst" pole: the one nearest the unit circle.
            let p1_idx = argmin(p.iter().map(|p| (1.0 - p.norm()).abs()));
            let p1 = p.remove(p1_idx);
            let reals_left = p.iter().filter(|p| is_real(p)).count();
            if is_real(&p1) && reals_left == 0 {
                // The last real pole: with the nearest real zero.
                let z1 = z.remove(nearest(&z, p1, Which::Real));
                sos[si] = single(&[z1, C::new(0.0, 0.0)], &[p1, C::new(0.0, 0.0)]);
            } else if p.len() + 1 == z.len()
                && !is_real(&p1)
                && reals_left == 1
                && z.iter().filter(|z| is_real(z)).count() == 1
            {
                // One real pole and one real zero left: pair with a complex zero.
                let z1 = z.remove(nearest(&z, p1, Which::Complex));
                sos[si] = single(&[z1, z1.conj()], &[p1, p1.conj()]);
            } else {
                let p2 = if is_real(&p1) {
                    let idx = argmin(p.iter().map(|p| {
                        if is_real(p) {
                            (p.norm() - 1.0).abs()
                        } else {
                            f64::INFINITY
                        }
                    }));
                    p.remove(idx)
                } else {
                    p1.conj()
                };
                if z.is_empty() {
                    sos[si] = single(&[], &[p1, p2]);
                } else {
                    let z1 = z.remove(nearest(&z, p1, Which::Any));
                    if !is_real(&z1) {
                        sos[si] = single(&[z1, z1.conj()], &[p1, p2]);
                    } else if z.is_empty() {
                        sos[si] = single(&[z1], &[p1, p2]);
                    } else {
                        let z2 = z.remove(nearest(&z, p1, Which::Real));
                        sos[si] = single(&[z1, z2], &[p1, p2]);
                    }
                }
            }
        }
        for b in sos[0].b.iter_mut() {
            *b *= self.k;
        }
        sos
    }
}

fn is_real(x: &C) -> bool {
    x.im == 0.0
}

/// The first index of the smallest value (numpy's `argmin`).
fn argmin(values: impl Iterator<Item = f64>) -> usize {
    let mut best = (0, f64::INFINITY);
    for (i, v) in values.enumerate() {
        if v < best.1 {
            best = (i, v);
        }
    }
    best.0
}

#[derive(Clone, Copy, PartialEq)]
enum Which {
    Any,
    Real,
    Complex,
}

/// The index of the value of `from` nearest to `to` among those of the kind asked.
fn nearest(from: &[C], to: C, which: Which) -> usize {
    let mut order: Vec<usize> = (0..from.len()).collect();
    order.sort_by(|&a, &b| (from[a] - to).norm().total_cmp(&(from[b] - to).norm()));
    order
        .into_iter()
        .find(|&i| match which {
            Which::Any => true,
            Which::Real => is_real(&from[i]),
            Which::Complex => !is_real(&from[i]),
        })
        .unwrap_or(0)
}

/// One section from at most two zeros and two poles: k·poly(z), poly(p),
/// right-aligned (`_single_zpksos`).
fn single(z: &[C], p: &[C]) -> Section {
    let poly = |r: &[C]| -> Vec<f64> {
        let mut c = vec![C::new(1.0, 0.0)];
        for root in r {
            let mut next = vec![C::new(0.0, 0.0); c.len() + 1];
            for (i, ci) in c.iter().enumerate() {
                next[i] += ci;
                next[i + 1] -= ci * root;
            }
            c = next;
        }
        c.iter().map(|c| c.re).collect()
    };
    let (b, a) = (poly(z), poly(p));
    let mut bs = [0.0; 3];
    let mut as_ = [0.0; 3];
    bs[3 - b.len()..].copy_from_slice(&b);
    as_[3 - a.len()..].copy_from_slice(&a);
    Section::new(bs, as_)
}

/// Complex values as their positive-imaginary halves (conjugate pairs
/// averaged), then the real ones, each sorted as `_cplxreal` sorts them.
fn cplxreal(z: &[C]) -> Vec<C> {
    let tol = 100.0 * f64::EPSILON;
    let mut z = z.to_vec();
    z.sort_by(|a, b| {
        a.re.total_cmp(&b.re)
            .then(a.im.abs().total_cmp(&b.im.abs()))
    });
    let (reals, complex): (Vec<C>, Vec<C>) = z.iter().partition(|z| z.im.abs() <= tol * z.norm());
    let mut zp: Vec<C> = complex.iter().copied().filter(|z| z.im > 0.0).collect();
    let mut zn: Vec<C> = complex.iter().copied().filter(|z| z.im < 0.0).collect();
    // Runs of (nearly) the same real part are sorted by |imaginary part|.
    let sort_runs = |v: &mut Vec<C>| {
        let mut start = 0;
        while start < v.len() {
            let mut stop = start + 1;
            while stop < v.len() && v[stop].re - v[stop - 1].re <= tol * v[stop - 1].norm() {
                stop += 1;
            }
            v[start..stop].sort_by(|a, b| a.im.abs().total_cmp(&b.im.abs()));
            start = stop;
        }
    };
    sort_runs(&mut zp);
    sort_runs(&mut zn);
    let mut out: Vec<C> = zp
        .iter()
        .zip(&zn)
        .map(|(p, n)| (p + n.conj()) / 2.0)
        .collect();
    out.extend(reals.iter().map(|r| C::new(r.re, 0.0)));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prototype_has_its_stop_band_edge_at_one_rad_per_second() {
        // |H(j·1)| = 10^(−rs/20) at the stop-band edge of the prototype.
        for (n, rs) in [(2, 20.0), (5, 40.0), (10, 40.0)] {
            let f = Zpk::cheb2ap(n, rs);
            let s = C::new(0.0, 1.0);
            let h = f.k * f.z.iter().map(|z| s - z).product::<C>()
                / f.p.iter().map(|p| s - p).product::<C>();
            let want = 10f64.powf(-rs / 20.0);
            assert!(
                (h.norm() - want).abs() < 1e-12 * want.max(1.0),
                "{n} {rs}: {}",
                h.norm()
            );
            // DC gain 1 (type II: flat pass band).
            let h0 =
                f.k * f.z.iter().map(|z| -z).product::<C>() / f.p.iter().map(|p| -p).product::<C>();
            assert!((h0.re - 1.0).abs() < 1e-12 && h0.im.abs() < 1e-12);
        }
    }

    #[test]
    fn conjugate_pairs_are_halved_and_reals_kept() {
        let v = cplxreal(&[
            C::new(1.0, -2.0),
            C::new(0.5, 0.0),
            C::new(1.0, 2.0),
            C::new(-1.0, 0.0),
        ]);
        assert_eq!(
            v,
            vec![C::new(1.0, 2.0), C::new(-1.0, 0.0), C::new(0.5, 0.0)]
        );
    }
}
