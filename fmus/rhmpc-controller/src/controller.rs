//! The three-axis controller the FMU runs: per axis the reduced model, the
//! prediction observer (A.3) and one of the three control laws, with torque
//! saturation and the safe mode of section 3.2.
//!
//! Timing (one control step per sample k, as in the thesis's 0.5 ms loop):
//! the torque u[k] computed at step k − 1 is applied over step k. Taking the
//! measured position y[k], the observer predicts x̄[k+1] from y[k] and the
//! applied u[k] (A.3); the control law then gives u[k+1] from x̄[k+1] and the
//! reference over k + 1 … k + 1 + T. The observer is fed the saturated
//! torque, so a saturated actuator does not wind its estimate up (the
//! control laws hold no integrator of their own).
//!
//! The reference tracked is r = w (y_est + b) + (1 − w) a: the predicted
//! heartbeat plus the breathing component, blended by the feedforward weight
//! w with the safe mode's anchor a, which the controller then tracks by
//! feedback alone: the measured heart position (`safe_follows_heart`), or
//! the end effector's own measured position, which it then holds. w falls to 0 while the rhythm is flagged irregular or the
//! confidence is below its threshold, and rises back to 1 when it is
//! regular again, each over `fade_time`. While the heart measurement is
//! flagged invalid (`sensor_fault`, e.g. the whisker sensor out of range) w
//! is 0 at once: no prediction from a saturated measurement. The anchor
//! stays as configured: a relative sensor's saturated reading still points
//! toward the heart, so following it brings the heart back into range,
//! where holding still would let the heart's motion keep it out.
//!
//! With compensation on, the torque also carries C(θ, θ̇)θ̇ + N(θ) and the
//! friction of (5.1) for the rigid-body arm ([`Compensation`]); the observer
//! is fed the torque
//! less that part, the part that drives the linear model it was designed on.

use armc_phantom::transfer_function::AXES;
use nalgebra::DVector;

use crate::baselines::{Pd, PolePlacement};
use crate::compensation::{Compensation, CompensationSettings};
use crate::observer::Observer;
use crate::placement::PlacementSpec;
use crate::reduction::ReducedAxis;
use crate::rhmpc::{Rhmpc, Terminal, Weights};
use crate::state_space::Discrete;

/// The control law.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Law {
    /// Receding-horizon MPC (4.53)-(4.59).
    Rhmpc = 0,
    /// PD with the observer's velocity (A.4)-(A.7).
    Pd = 1,
    /// Pole placement with steady-state feedforward (A.8)-(A.19).
    PolePlacement = 2,
}

impl Law {
    /// The law of an FMU parameter value.
    pub fn from_code(c: i32) -> Option<Law> {
        [Law::Rhmpc, Law::Pd, Law::PolePlacement]
            .into_iter()
            .find(|l| *l as i32 == c)
    }
}

/// Per-axis settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisSettings {
    /// RHMPC weights.
    pub weights: Weights,
    /// PD gains (k_p, k_d).
    pub pd: (f64, f64),
    /// Torque limit (N·mm).
    pub torque_limit: f64,
}

/// Everything the controller is configured with.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The control law.
    pub law: Law,
    /// The control rate (Hz).
    pub fs: f64,
    /// The RHMPC horizon T.
    pub horizon: usize,
    /// The RHMPC terminal condition.
    pub terminal: Terminal,
    /// Observer poles.
    pub observer_poles: [f64; 4],
    /// RHMPC: estimate a constant input disturbance with this error pole
    /// and apply u − d̂ ([`Observer::with_disturbance`]); None: (A.3).
    pub disturbance_pole: Option<f64>,
    /// The pole-placement design.
    pub pp: PlacementSpec,
    /// PD placed by its rigid body's natural frequency (Hz) and damping in
    /// place of each axis's `pd` gains, if any.
    pub pd_placement: Option<(f64, f64)>,
    /// Per axis.
    pub axes: [AxisSettings; 3],
    /// Confidence below which the feedforward fades out.
    pub confidence_threshold: f64,
    /// Time to fade fully out or in (s).
    pub fade_time: f64,
    /// What the safe mode tracks by feedback: the measured heart position
    /// (true) or the end effector's own (false: it holds still).
    pub safe_follows_heart: bool,
    /// Add the rigid-body compensation of (5.1) for the rigid-body arm, with
    /// these friction levels and velocity band.
    pub compensation: Option<CompensationSettings>,
}

#[derive(Clone, Debug)]
enum LawState {
    Rhmpc(Box<Rhmpc>),
    Pd(Pd),
    PolePlacement(PolePlacement),
}

#[derive(Clone, Debug)]
struct Axis {
    model: Discrete,
    law: LawState,
    observer: Observer,
    limit: f64,
    /// The torque applied over the current step (saturated).
    torque: f64,
    /// Its feedback and feedforward parts (before saturation).
    parts: (f64, f64),
    /// Its gravity and Coriolis compensation part.
    compensation: f64,
}

/// What one step reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs<'a> {
    /// Measured position per axis (mm).
    pub position: [f64; 3],
    /// Per axis the predicted heartbeat y_est[0..] relative to the input time.
    pub y_est: [&'a [f64]; 3],
    /// Breathing per axis (mm).
    pub breathing: [f64; 3],
    /// The measured heart position per axis (mm), for the safe mode.
    pub heart: [f64; 3],
    /// The rhythm is flagged irregular.
    pub irregular: bool,
    /// The reference's confidence.
    pub confidence: f64,
    /// The heart measurement is invalid (saturated): the safe mode at once.
    pub sensor_fault: bool,
}

/// The reference of axis `i` at sample m after the input time:
/// r = w (y_est[m] + b) + (1 − w) a (the last y_est beyond the inputs), a the
/// safe mode's anchor: the measured heart position, or the end effector's.
fn reference(inp: &Inputs<'_>, i: usize, w: f64, m: usize, follow_heart: bool) -> f64 {
    let yest = inp.y_est[i];
    let v = yest.get(m).or(yest.last()).copied().unwrap_or(0.0);
    blend(inp, i, w, follow_heart)(v)
}

/// r = w (v + b) + (1 − w) a of axis `i` for a heartbeat value v (see
/// [`reference`]).
fn blend(inp: &Inputs<'_>, i: usize, w: f64, follow_heart: bool) -> impl Fn(f64) -> f64 {
    let anchor = if follow_heart {
        inp.heart[i]
    } else {
        inp.position[i]
    };
    let b = inp.breathing[i];
    move |v| w * (v + b) + (1.0 - w) * anchor
}

/// [`reference`] at m = 1, 2, … into `out` (m = k + 1 for `out[k]`), in one
/// pass over the estimate that vectorises: the same values to the bit.
fn fill_reference(out: &mut [f64], inp: &Inputs<'_>, i: usize, w: f64, follow_heart: bool) {
    let yest = inp.y_est[i];
    let last = yest.last().copied().unwrap_or(0.0);
    let blend = blend(inp, i, w, follow_heart);
    let given = yest.get(1..).unwrap_or(&[]);
    let n = given.len().min(out.len());
    for (r, v) in out[..n].iter_mut().zip(given) {
        *r = blend(*v);
    }
    out[n..].fill(blend(last));
}

/// The controller of the three axes.
#[derive(Clone, Debug)]
pub struct Controller {
    s: Settings,
    axes: Vec<Axis>,
    weight: f64,
    reference: Vec<f64>,
    compensation: Option<Compensation>,
}

impl Controller {
    /// Designs every axis; the error names the axis and what failed.
    pub fn new(s: Settings) -> Result<Controller, String> {
        if !(s.fs.is_finite() && s.fs > 0.0) {
            return Err(format!("sampleRate {} Hz must be positive", s.fs));
        }
        let mut axes = Vec::with_capacity(3);
        for (i, (g, a)) in AXES.iter().zip(&s.axes).enumerate() {
            let name = |e: String| format!("axis {}: {e}", i + 1);
            let reduced = ReducedAxis::new(g).map_err(name)?;
            let continuous = reduced.model();
            let model = continuous.discretise(1.0 / s.fs);
            let law = match s.law {
                Law::Rhmpc => {
                    let c = Rhmpc::new(&model, s.horizon, a.weights, s.terminal).map_err(name)?;
                    LawState::Rhmpc(Box::new(c))
                }
                Law::Pd => {
                    let (kp, kd) = match s.pd_placement {
                        Some((f, zeta)) => crate::baselines::pd_gains(reduced.split.c0, f, zeta),
                        None => a.pd,
                    };
                    LawState::Pd(Pd::new(&continuous, kp, kd).map_err(name)?)
                }
                Law::PolePlacement => {
                    let poles = s.pp.poles(reduced.mode_omega(), 1.0 / s.fs).map_err(name)?;
                    LawState::PolePlacement(PolePlacement::new(&model, &poles).map_err(name)?)
                }
            };
            let observer = match (s.law, s.disturbance_pole) {
                (Law::Rhmpc, Some(p)) => Observer::with_disturbance(&model, &s.observer_poles, p),
                _ => Observer::new(&model, &s.observer_poles),
            }
            .map_err(|e| name(format!("observer: {e}")))?;
            if a.torque_limit.is_nan() || a.torque_limit < 0.0 {
                return Err(name(format!(
                    "torque limit {} N·mm must not be negative",
                    a.torque_limit
                )));
            }
            axes.push(Axis {
                model,
                law,
                observer,
                limit: a.torque_limit,
                torque: 0.0,
                compensation: 0.0,
                parts: (0.0, 0.0),
            });
        }
        Ok(Controller {
            reference: vec![0.0; s.horizon + 1],
            axes,
            // Starts in the safe mode: the feedforward fades in once the
            // rhythm is regular and the confidence high.
            weight: 0.0,
            compensation: s.compensation.map(|c| Compensation::new(s.fs, c)),
            s,
        })
    }

    /// Starts the observers at rest at the measured positions.
    pub fn start(&mut self, position: [f64; 3]) {
        for (ax, y) in self.axes.iter_mut().zip(position) {
            // At rest at y: only the rigid-body position state, y = c0 x1.
            let c0 = ax.model.c[0];
            ax.observer.state.fill(0.0);
            ax.observer.state[0] = y / c0;
            ax.observer.disturbance = 0.0;
        }
    }

    /// One control step: takes y[k] and the reference, and sets the torque
    /// for the next step; fails only where the compensation finds no joint
    /// angles for the measured position.
    pub fn step(&mut self, inp: &Inputs<'_>) -> Result<(), String> {
        let h = 1.0 / self.s.fs;
        let target =
            if inp.irregular || inp.sensor_fault || inp.confidence < self.s.confidence_threshold {
                0.0
            } else {
                1.0
            };
        let rate = h / self.s.fade_time;
        self.weight = if inp.sensor_fault {
            // Predictions and anchor come from an invalid measurement: off
            // at once, not faded.
            0.0
        } else if target > self.weight {
            (self.weight + rate).min(1.0)
        } else {
            (self.weight - rate).max(0.0)
        };
        let w = self.weight;
        let follow = self.s.safe_follows_heart;
        let comp = match &mut self.compensation {
            Some(c) => {
                // The intended velocity over the next step, from the reference.
                let r = |i, m| reference(inp, i, w, m, follow);
                let v = [0, 1, 2].map(|i| (r(i, 2) - r(i, 1)) / h);
                c.torque(inp.position, v)?
            }
            None => [0.0; 3],
        };
        for (i, ax) in self.axes.iter_mut().enumerate() {
            let y = inp.position[i];
            // x̄[k+1] from y[k] and the torque applied over step k   (A.3),
            // less what compensated the rigid-body terms
            ax.observer.step(&ax.model, y, ax.torque - ax.compensation);
            let x = &ax.observer.state;
            let ref_at = |m: usize| reference(inp, i, w, m, follow);
            ax.parts = match &mut ax.law {
                LawState::Rhmpc(c) => {
                    // The reference over k + 1 … k + 1 + T: the inputs are
                    // relative to k, one sample earlier.
                    fill_reference(&mut self.reference, inp, i, w, follow);
                    let u = c.control(x, &self.reference);
                    // Less the estimated input disturbance (0 without one).
                    (u.feedback - ax.observer.disturbance, u.feedforward)
                }
                LawState::Pd(pd) => (pd.control(ref_at(1), y, x), 0.0),
                LawState::PolePlacement(pp) => {
                    let ff = pp.n_bar * ref_at(1);
                    (pp.control(ref_at(1), x) - ff, ff)
                }
            };
            let u = ax.parts.0 + ax.parts.1 + comp[i];
            ax.torque = u.clamp(-ax.limit, ax.limit);
            ax.compensation = comp[i];
        }
        Ok(())
    }

    /// The torque applied over the next step, axis `i`.
    pub fn torque(&self, i: usize) -> f64 {
        self.axes[i].torque
    }

    /// Feedback and feedforward parts of it, before saturation.
    pub fn parts(&self, i: usize) -> (f64, f64) {
        self.axes[i].parts
    }

    /// Its gravity and Coriolis compensation part (0 without compensation).
    pub fn compensation(&self, i: usize) -> f64 {
        self.axes[i].compensation
    }

    /// The observer's state of axis `i`.
    pub fn state(&self, i: usize) -> &DVector<f64> {
        &self.axes[i].observer.state
    }

    /// The feedforward weight w.
    pub fn weight(&self) -> f64 {
        self.weight
    }

    /// The settings.
    pub fn settings(&self) -> &Settings {
        &self.s
    }

    /// The numbers that make the state: per axis torque, parts, compensation,
    /// the observer state and its disturbance estimate, then w, then the
    /// compensation's last joint angles (NaN before the first step).
    pub fn state_values(&self) -> Vec<f64> {
        let mut v = Vec::new();
        for ax in &self.axes {
            v.extend([ax.torque, ax.parts.0, ax.parts.1, ax.compensation]);
            v.extend(ax.observer.state.iter());
            v.push(ax.observer.disturbance);
        }
        v.push(self.weight);
        let previous = self.compensation.as_ref().and_then(Compensation::previous);
        v.extend(previous.unwrap_or([f64::NAN; 3]));
        v
    }

    /// Restores what [`Controller::state_values`] gave.
    pub fn restore(&mut self, v: &[f64]) -> Result<(), String> {
        let per = 4 + 4 + 1;
        if v.len() != 3 * per + 4 {
            return Err(format!(
                "{} state values, expected {}",
                v.len(),
                3 * per + 4
            ));
        }
        for (ax, c) in self.axes.iter_mut().zip(v.chunks(per)) {
            ax.torque = c[0];
            ax.parts = (c[1], c[2]);
            ax.compensation = c[3];
            ax.observer.state.copy_from_slice(&c[4..8]);
            ax.observer.disturbance = c[8];
        }
        self.weight = v[3 * per].clamp(0.0, 1.0);
        if let Some(c) = &mut self.compensation {
            let q = [v[3 * per + 1], v[3 * per + 2], v[3 * per + 3]];
            c.set_previous(q.iter().all(|x| x.is_finite()).then_some(q));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference filled in one pass is the reference point by point, to
    /// the bit: beyond the estimate, short estimates, no estimate, both
    /// anchors, weights between.
    #[test]
    fn the_filled_reference_is_the_pointwise_one() {
        for len in [0, 1, 2, 7, 51, 60] {
            let y: Vec<f64> = (0..len).map(|m| (m as f64 * 0.37).sin() * 3.1).collect();
            let inp = Inputs {
                position: [0.3, -1.7, 2.2],
                y_est: [&y, &y[..len / 2], &y[..len.min(1)]],
                breathing: [0.11, 2.5, -0.7],
                heart: [1.9, -0.2, 0.05],
                irregular: false,
                confidence: 1.0,
                sensor_fault: false,
            };
            for (w, follow) in [(1.0, false), (0.0, true), (0.37, false), (0.81, true)] {
                for i in 0..3 {
                    let mut out = vec![f64::NAN; 51];
                    fill_reference(&mut out, &inp, i, w, follow);
                    for (k, r) in out.iter().enumerate() {
                        let expect = reference(&inp, i, w, k + 1, follow);
                        assert_eq!(
                            r.to_bits(),
                            expect.to_bits(),
                            "len {len} axis {i} m {}",
                            k + 1
                        );
                    }
                }
            }
        }
    }

    /// The estimator of horizon T gives y_est[0..=T]; the controller's
    /// reference over k + 1 .. k + 1 + T reads y_est[1..=T + 1], so its last
    /// point holds y_est[T] (plus the breathing), never a 0 the estimator
    /// did not make.
    #[test]
    fn the_reference_beyond_the_estimate_holds_its_last_value() {
        let t = 50;
        let y: Vec<f64> = (0..=t).map(|m| 1.0 + m as f64 * 0.01).collect();
        let inp = Inputs {
            position: [0.0; 3],
            y_est: [&y, &y, &y],
            breathing: [0.25; 3],
            heart: [0.0; 3],
            irregular: false,
            confidence: 1.0,
            sensor_fault: false,
        };
        for i in 0..3 {
            assert_eq!(reference(&inp, i, 1.0, 1, true), y[1] + 0.25);
            assert_eq!(reference(&inp, i, 1.0, t, true), y[t] + 0.25);
            assert_eq!(reference(&inp, i, 1.0, t + 1, true), y[t] + 0.25);
        }
    }
}
