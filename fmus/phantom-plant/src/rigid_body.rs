//! The rigid-body mode: the arm of (5.1) with the published parameters
//! ([`armc_phantom::rigid_body`]), torque inputs and tip outputs in the linear
//! mode's units, sub-stepped at no more than the internal step.

use armc_phantom::rigid_body::calibration::identified_torque_gains;
use armc_phantom::rigid_body::dynamics::Dynamics;
use armc_phantom::rigid_body::integrator::{ArmState, step};
use armc_phantom::rigid_body::kinematics::{forward, inverse, jacobian};
use armc_phantom::rigid_body::parameters::{LinkParameters, PHANTOM_PREMIUM_15};
use nalgebra::Vector3;

/// The most Runge-Kutta sub-steps one call takes (about 0.6 s of work): a
/// longer step is refused, so that no call blocks its host.
pub const MAX_SUBSTEPS: u64 = 1_000_000;

/// What a torque input of 1 N·mm means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TorqueUnit {
    /// The input of (B.1)-(B.3): κ_i N·mm of joint torque
    /// ([`identified_torque_gains`]), so that both modes agree near the zero
    /// configuration.
    Identified,
    /// 1 N·mm of joint torque.
    Joint,
}

/// The rigid-body mode's physical parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodyConfig {
    /// Point mass at the tip (kg).
    pub payload: f64,
    /// Coulomb friction level per joint (N·mm of joint torque).
    pub friction: [f64; 3],
    /// Gravity (m/s², along −y).
    pub gravity: f64,
    /// What the torque inputs mean.
    pub torque_unit: TorqueUnit,
}

/// The arm, its state and how inputs map onto it.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidBodyPlant {
    params: LinkParameters,
    dynamics: Dynamics,
    state: ArmState,
    /// Joint torque (N·m) per torque input (N·mm).
    input_gain: Vector3<f64>,
    friction: Vector3<f64>,
    max_step: f64,
}

impl RigidBodyPlant {
    /// The arm at rest with its tip at `y0` (mm, the three axes of the zero
    /// configuration), integrated in sub-steps of at most `max_step` seconds.
    pub fn new(config: &RigidBodyConfig, max_step: f64, y0: [f64; 3]) -> Result<Self, String> {
        let params = PHANTOM_PREMIUM_15;
        let tip = Vector3::from(y0) * 1e-3;
        let q0 = inverse(&params, &tip).map_err(|e| format!("initial position: {e}"))?;
        let kappa = match config.torque_unit {
            TorqueUnit::Identified => identified_torque_gains(&params),
            TorqueUnit::Joint => [1.0; 3],
        };
        Ok(RigidBodyPlant {
            params,
            dynamics: Dynamics::new(&params, config.payload, config.gravity),
            state: ArmState::at_rest(q0),
            input_gain: Vector3::from(kappa) * 1e-3,
            friction: Vector3::from(config.friction) * 1e-3,
            max_step,
        })
    }

    /// The number of equal sub-steps a communication step of `h` seconds
    /// takes, or why it would take too many.
    pub fn substeps(&self, h: f64) -> Result<u64, String> {
        // A step a hair over max_step (accumulated clocks) is still one sub-step.
        let n = ((h / self.max_step) * (1.0 - 1e-9)).ceil().max(1.0);
        if n > MAX_SUBSTEPS as f64 {
            return Err(format!(
                "communicationStepSize {h} s would take {n:.3e} Runge-Kutta sub-steps of at most internalStep {} s; \
                 more than {MAX_SUBSTEPS} per call are refused (split the step)",
                self.max_step
            ));
        }
        Ok(n as u64)
    }

    /// Advances by `h` seconds with `torque` (input units) held, or refuses a
    /// step that would take more than [`MAX_SUBSTEPS`] sub-steps (the state is
    /// then unchanged).
    pub fn advance_by(&mut self, torque: [f64; 3], h: f64) -> Result<(), String> {
        let tau = Vector3::from(torque).component_mul(&self.input_gain);
        let n = self.substeps(h)?;
        let dt = h / n as f64;
        for _ in 0..n {
            self.state = step(&self.dynamics, &self.state, &tau, &self.friction, dt);
        }
        Ok(())
    }

    /// Joint angles θ (rad).
    pub fn joint_angles(&self) -> [f64; 3] {
        self.state.q.into()
    }

    /// Tip position (mm) at joint angles `q`.
    pub fn tip(&self, q: &[f64; 3]) -> [f64; 3] {
        (forward(&self.params, &Vector3::from(*q)) * 1e3).into()
    }

    /// Tip velocity J(θ) θ̇ (mm/s).
    pub fn velocities(&self) -> [f64; 3] {
        (jacobian(&self.params, &self.state.q) * self.state.qd * 1e3).into()
    }

    /// The gravity torques N(θ) at the current angles, in input units (what a
    /// controller adds to compensate them).
    pub fn gravity_input(&self) -> [f64; 3] {
        self.dynamics
            .gravity(&self.state.q)
            .component_div(&self.input_gain)
            .into()
    }

    /// The state θ, θ̇.
    pub fn state(&self) -> Vec<f64> {
        self.state
            .q
            .iter()
            .chain(self.state.qd.iter())
            .copied()
            .collect()
    }

    /// Restores a state from [`RigidBodyPlant::state`]'s layout.
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != 6 {
            return Err(format!(
                "rigid-body plant state has {} values, expected 6",
                s.len()
            ));
        }
        self.state = ArmState {
            q: Vector3::from_column_slice(&s[..3]),
            qd: Vector3::from_column_slice(&s[3..]),
        };
        Ok(())
    }

    /// Whether every state is finite.
    pub fn is_finite(&self) -> bool {
        self.state
            .q
            .iter()
            .chain(self.state.qd.iter())
            .all(|v| v.is_finite())
    }
}
