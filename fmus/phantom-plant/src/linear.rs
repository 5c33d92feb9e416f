//! The linear mode: each axis its transfer function of Appendix B,
//! discretised exactly by zero-order hold, driven by held torques. A
//! communication step that is a whole number of internal steps loops the
//! internal step's matrices; any other step gets the exact hold matrices for
//! its own length, computed once per distinct length and cached.

use nalgebra::SVector;

use crate::discretisation::{DiscreteAxis, Hold, N};
use crate::transfer_function::AXES;

/// Relative tolerance for "the communication step is a whole number of
/// internal steps" (a master's accumulated clock is good to about this).
const MULTIPLE_EPS: f64 = 1e-9;

/// How many distinct odd step lengths keep their hold matrices.
const CACHE_SIZE: usize = 16;

/// Up to this many internal steps a communication step loops the internal
/// step's matrices; a longer one takes the hold of its own length, so that a
/// call costs the same however long the step.
const MAX_LOOPED: u64 = 64;

/// The PHANToM's three decoupled axes.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearPlant {
    axes: [DiscreteAxis; 3],
    x: [SVector<f64, N>; 3],
    /// Hold matrices of odd step lengths (by the bits of the length), oldest first.
    holds: Vec<(u64, [Hold; 3])>,
}

impl LinearPlant {
    /// The plant discretised at internal step `h` (s), at rest at positions `y0` (mm).
    pub fn new(h: f64, y0: [f64; 3]) -> LinearPlant {
        let axes = AXES.map(|g| DiscreteAxis::new(&g, h));
        let x = [0, 1, 2].map(|i| axes[i].rest_state(y0[i]));
        LinearPlant {
            axes,
            x,
            holds: Vec::new(),
        }
    }

    /// The internal step (s).
    pub fn internal_step(&self) -> f64 {
        self.axes[0].h
    }

    /// The number of internal steps in a communication step of `h` seconds, if
    /// it is a whole number of them.
    pub fn steps_for(&self, h: f64) -> Option<u64> {
        let hi = self.internal_step();
        let n = (h / hi).round();
        (n >= 1.0 && (n * hi - h).abs() <= MULTIPLE_EPS * h).then_some(n as u64)
    }

    /// Advances `n` internal steps with `torque` (N·mm) held on each axis.
    pub fn advance(&mut self, torque: [f64; 3], n: u64) {
        for ((axis, x), u) in self.axes.iter().zip(self.x.iter_mut()).zip(torque) {
            for _ in 0..n {
                axis.step(x, u);
            }
        }
    }

    /// Advances by `h` seconds (any h > 0) with `torque` (N·mm) held.
    pub fn advance_by(&mut self, torque: [f64; 3], h: f64) {
        if let Some(n) = self.steps_for(h).filter(|n| *n <= MAX_LOOPED) {
            return self.advance(torque, n);
        }
        let key = h.to_bits();
        let i = match self.holds.iter().position(|(k, _)| *k == key) {
            Some(i) => i,
            None => {
                if self.holds.len() == CACHE_SIZE {
                    self.holds.remove(0);
                }
                let holds = [0, 1, 2].map(|i| self.axes[i].hold(h));
                self.holds.push((key, holds));
                self.holds.len() - 1
            }
        };
        let holds = &self.holds[i].1;
        for ((hold, x), u) in holds.iter().zip(self.x.iter_mut()).zip(torque) {
            hold.step(x, u);
        }
    }

    /// Axis positions (mm).
    pub fn positions(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| self.axes[i].position(&self.x[i]))
    }

    /// Axis velocities (mm/s).
    pub fn velocities(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| self.axes[i].velocity(&self.x[i]))
    }

    /// The state vectors, axis after axis.
    pub fn state(&self) -> Vec<f64> {
        self.x.iter().flat_map(|x| x.iter().copied()).collect()
    }

    /// Restores a state from [`LinearPlant::state`]'s layout.
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != 3 * N {
            return Err(format!(
                "linear plant state has {} values, expected {}",
                s.len(),
                3 * N
            ));
        }
        for (i, x) in self.x.iter_mut().enumerate() {
            *x = SVector::<f64, N>::from_column_slice(&s[i * N..(i + 1) * N]);
        }
        Ok(())
    }

    /// Whether every state is finite.
    pub fn is_finite(&self) -> bool {
        self.x.iter().all(|x| x.iter().all(|v| v.is_finite()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transfer_function::{G1, G2, G3};
    use armc_phantom::continuous::{step_response, step_velocity};

    const H: f64 = 0.0005;

    fn rel_err(got: &[f64], want: &[f64]) -> f64 {
        let scale = want.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        got.iter()
            .zip(want)
            .fold(0.0_f64, |m, (g, w)| m.max((g - w).abs()))
            / scale
    }

    /// Exact ZOH sampling reproduces the continuous step response at the sample
    /// instants: compared with the inverse Laplace transform of G(s)/s computed by
    /// partial fractions (module `continuous`), which shares no code with the
    /// matrix-exponential route.
    #[test]
    fn step_response_matches_continuous_transfer_function() {
        for (i, g) in [G1, G2, G3].iter().enumerate() {
            let mut p = LinearPlant::new(H, [0.0; 3]);
            let mut torque = [0.0; 3];
            torque[i] = 1.0;
            let (mut y, mut v, mut y_ref, mut v_ref) = (vec![], vec![], vec![], vec![]);
            for k in 1..=1000 {
                p.advance(torque, 1);
                let t = k as f64 * H;
                y.push(p.positions()[i]);
                v.push(p.velocities()[i]);
                y_ref.push(step_response(g, t));
                v_ref.push(step_velocity(g, t));
                // The other axes are decoupled and stay at rest.
                assert_eq!(p.positions()[(i + 1) % 3], 0.0);
            }
            let (ey, ev) = (rel_err(&y, &y_ref), rel_err(&v, &v_ref));
            assert!(ey < 1e-9, "axis {}: position error {ey:e}", i + 1);
            assert!(ev < 1e-9, "axis {}: velocity error {ev:e}", i + 1);
        }
    }

    /// A staircase sine (the held input a ZOH plant sees) against the continuous
    /// response built by superposing shifted continuous step responses:
    /// y(t_n) = Σ_k (u_k − u_{k−1}) y_step(t_n − t_k).
    #[test]
    fn sine_response_matches_superposed_continuous_steps() {
        let f = 2.0; // Hz, the heartbeat's fundamental (dissertation 2.2)
        let n = 800;
        let u: Vec<f64> = (0..n)
            .map(|k| 10.0 * (2.0 * std::f64::consts::PI * f * k as f64 * H).sin())
            .collect();
        for (i, g) in [G1, G2, G3].iter().enumerate() {
            let mut p = LinearPlant::new(H, [0.0; 3]);
            let mut got = Vec::with_capacity(n);
            for uk in &u {
                let mut torque = [0.0; 3];
                torque[i] = *uk;
                p.advance(torque, 1);
                got.push(p.positions()[i]);
            }
            let y_step: Vec<f64> = (0..=n).map(|j| step_response(g, j as f64 * H)).collect();
            let want: Vec<f64> = (1..=n)
                .map(|m| {
                    (0..m)
                        .map(|k| {
                            let du = u[k] - if k == 0 { 0.0 } else { u[k - 1] };
                            du * y_step[m - k]
                        })
                        .sum()
                })
                .collect();
            let e = rel_err(&got, &want);
            assert!(e < 1e-8, "axis {}: sine response error {e:e}", i + 1);
        }
    }

    /// At rest at y0 with zero torque the plant stays exactly where it is.
    #[test]
    fn rest_is_an_equilibrium() {
        let mut p = LinearPlant::new(H, [1.5, -2.0, 30.0]);
        p.advance([0.0; 3], 2000);
        for (y, y0) in p.positions().iter().zip([1.5, -2.0, 30.0]) {
            assert!((y - y0).abs() < 1e-12 * y0.abs(), "{y} vs {y0}");
        }
        assert!(p.velocities().iter().all(|v| v.abs() < 1e-9));
    }

    /// One 10 ms step and twenty 0.5 ms steps are the same arithmetic.
    #[test]
    fn communication_step_is_a_loop_of_internal_steps() {
        let mut a = LinearPlant::new(H, [0.0; 3]);
        let mut b = a.clone();
        a.advance([1.0, 2.0, 3.0], a.steps_for(0.01).unwrap());
        for _ in 0..20 {
            b.advance([1.0, 2.0, 3.0], 1);
        }
        assert_eq!(a, b);
    }

    #[test]
    fn whole_numbers_of_internal_steps_are_recognised() {
        let p = LinearPlant::new(H, [0.0; 3]);
        assert_eq!(p.steps_for(0.0015), Some(3));
        assert_eq!(p.steps_for(0.0005), Some(1));
        assert_eq!(p.steps_for(0.0007), None);
        assert_eq!(p.steps_for(0.0001), None);
        assert_eq!(p.steps_for(1.6e-13), None);
    }

    /// Piecewise-constant torque held over steps of any length — 0.3 ms, 1 ms,
    /// a varying step, a last step of 1e-13 s — against the continuous solution
    /// by superposed analytic step responses (module `continuous`, partial
    /// fractions): y(t) = Σ_k (u_k − u_{k−1}) y_step(t − t_k).
    #[test]
    fn any_step_size_matches_the_continuous_solution() {
        let mut steps = vec![0.0003; 40];
        steps.extend([0.001; 10]);
        steps.extend((0..30).map(|k| 0.0001 + 0.00007 * (k % 7) as f64));
        steps.push(1e-13);
        steps.push(0.00123);
        steps.push(4e-16);
        let u_of = |k: usize, i: usize| 5.0 * ((k as f64) * 0.37 + i as f64).sin();
        let mut p = LinearPlant::new(H, [0.0; 3]);
        let mut t = 0.0;
        let mut breaks: Vec<(f64, [f64; 3])> = Vec::new();
        for (k, h) in steps.iter().enumerate() {
            let u = [0, 1, 2].map(|i| u_of(k, i));
            breaks.push((t, u));
            p.advance_by(u, *h);
            t += h;
            let y = p.positions();
            for (i, g) in [G1, G2, G3].iter().enumerate() {
                let mut want = 0.0;
                let mut prev = 0.0;
                for (tk, uk) in &breaks {
                    want += (uk[i] - prev) * step_response(g, t - tk);
                    prev = uk[i];
                }
                let scale = want.abs().max(1e-3);
                assert!(
                    (y[i] - want).abs() < 1e-8 * scale + 1e-12,
                    "axis {} after step {k} (h = {h:e}): {} vs {want}",
                    i + 1,
                    y[i]
                );
            }
        }
    }

    /// A step of 1e6 s costs one matrix exponential, not 2e9 internal steps,
    /// and lands on the continuous solution: from rest under a unit torque
    /// the rigid-body terms h0 t²/2 + h1 t + h2 of the partial fractions.
    #[test]
    fn a_huge_step_is_one_hold() {
        let mut p = LinearPlant::new(H, [0.0; 3]);
        let t = 1e3;
        p.advance_by([1.0, 0.0, 0.0], t);
        let want = step_response(&G1, t);
        assert!(
            (p.positions()[0] / want - 1.0).abs() < 1e-9,
            "{} vs {want}",
            p.positions()[0]
        );
        let mut q = LinearPlant::new(H, [0.0; 3]);
        q.advance_by([1.0, 0.0, 0.0], 1e6);
        assert!(q.is_finite());
    }

    /// A step of a few ulps leaves the state as it was, to rounding.
    #[test]
    fn a_vanishing_step_changes_nothing() {
        let mut p = LinearPlant::new(H, [0.0; 3]);
        p.advance([3.0, -2.0, 1.0], 100);
        let before = p.clone();
        p.advance_by([3.0, -2.0, 1.0], 1e-13);
        for (a, b) in p.state().iter().zip(before.state()) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
        }
        assert!(p.is_finite());
    }

    #[test]
    fn state_round_trip() {
        let mut p = LinearPlant::new(H, [0.0; 3]);
        p.advance([1.0, -1.0, 0.5], 37);
        let mut q = LinearPlant::new(H, [0.0; 3]);
        q.set_state(&p.state()).unwrap();
        assert_eq!(p, q);
        assert!(q.set_state(&[0.0; 5]).is_err());
    }

    /// Long-run check against physics: after the modes settle, a unit torque
    /// accelerates the axis at the rigid-body gain b0/a2 (final-value theorem on
    /// s² G(s)). The slowest mode decays with time constant 0.138 s (poles
    /// −7.26 ± 168.4j of B.1), so 8 s leaves e^-58 of it.
    #[test]
    fn long_run_acceleration_is_rigid_body_gain() {
        let mut p = LinearPlant::new(H, [0.0; 3]);
        let dt = 0.1;
        p.advance([1.0; 3], 16000);
        let v1 = p.velocities();
        p.advance([1.0; 3], (dt / H) as u64);
        let v2 = p.velocities();
        for (i, g) in [G1, G2, G3].iter().enumerate() {
            let a = (v2[i] - v1[i]) / dt;
            assert!(
                (a / g.rigid_body_gain() - 1.0).abs() < 1e-9,
                "axis {}: {a}",
                i + 1
            );
        }
    }
}
