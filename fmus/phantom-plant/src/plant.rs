//! The plant in either mode, with what stands between it and the controller:
//! the torque limits of the motors and the encoders' quantisation.

use armc_phantom::rigid_body::kinematics::jacobian;
use armc_phantom::rigid_body::parameters::{PHANTOM_PREMIUM_15, encoder_resolution};
use nalgebra::Vector3;

use crate::linear::LinearPlant;
use crate::rigid_body::{RigidBodyConfig, RigidBodyPlant};

/// Which model maps torques to motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    /// The identified transfer functions (B.1)-(B.3), decoupled axes.
    Linear,
    /// The rigid-body arm of (5.1).
    RigidBody,
}

/// Everything the plant is built from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantConfig {
    /// The model.
    pub model: ModelKind,
    /// The linear mode's discretisation step, the rigid-body mode's largest
    /// sub-step (s).
    pub internal_step: f64,
    /// Tip position at rest at the start (mm).
    pub initial_position: [f64; 3],
    /// The rigid-body mode's physical parameters.
    pub rigid_body: RigidBodyConfig,
    /// Torque limits (input units, N·mm), if the inputs saturate.
    pub torque_limit: Option<[f64; 3]>,
    /// Whether measured positions and angles are quantised to encoder counts.
    pub encoder: bool,
}

#[derive(Clone, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "one plant per instance, held in place: the size costs nothing"
)]
enum Model {
    Linear(LinearPlant),
    RigidBody(RigidBodyPlant),
}

/// The plant: a model and its actuator and sensor limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Plant {
    model: Model,
    torque_limit: Option<[f64; 3]>,
    encoder: bool,
    /// Tip displacement per joint angle at the zero configuration (m/rad):
    /// J(0) = diag(l1, l1, l2).
    lever: [f64; 3],
}

impl Plant {
    /// Builds the plant at rest, or says why it cannot be.
    pub fn new(c: &PlantConfig) -> Result<Plant, String> {
        let model = match c.model {
            ModelKind::Linear => {
                Model::Linear(LinearPlant::new(c.internal_step, c.initial_position))
            }
            ModelKind::RigidBody => Model::RigidBody(RigidBodyPlant::new(
                &c.rigid_body,
                c.internal_step,
                c.initial_position,
            )?),
        };
        let j0 = jacobian(&PHANTOM_PREMIUM_15, &Vector3::zeros());
        Ok(Plant {
            model,
            torque_limit: c.torque_limit,
            encoder: c.encoder,
            lever: [0, 1, 2].map(|i| j0[(i, i)]),
        })
    }

    /// Which model this is.
    pub fn kind(&self) -> ModelKind {
        match self.model {
            Model::Linear(_) => ModelKind::Linear,
            Model::RigidBody(_) => ModelKind::RigidBody,
        }
    }

    /// The torque the motors deliver for a commanded `torque`: clipped to the
    /// limits where the inputs saturate.
    pub fn applied_torque(&self, torque: [f64; 3]) -> [f64; 3] {
        match self.torque_limit {
            Some(l) => [0, 1, 2].map(|i| torque[i].clamp(-l[i], l[i])),
            None => torque,
        }
    }

    /// Advances by `h` seconds (any h > 0) with `torque` (N·mm) commanded and
    /// held, or says why the step is refused (the state is then unchanged).
    pub fn advance_by(&mut self, torque: [f64; 3], h: f64) -> Result<(), String> {
        let u = self.applied_torque(torque);
        match &mut self.model {
            Model::Linear(p) => {
                p.advance_by(u, h);
                Ok(())
            }
            Model::RigidBody(p) => p.advance_by(u, h),
        }
    }

    /// A joint angle as its encoder reads it: to the nearest count if the
    /// encoders quantise.
    fn measured_angle(&self, i: usize, q: f64) -> f64 {
        if self.encoder {
            let r = encoder_resolution(i);
            (q / r).round() * r
        } else {
            q
        }
    }

    /// The measured joint angles (rad). In the linear mode, the angle each axis
    /// position implies at the zero configuration, y_i / J_ii(0).
    pub fn joint_angles(&self) -> [f64; 3] {
        let q = match &self.model {
            Model::Linear(p) => {
                let y = p.positions();
                [0, 1, 2].map(|i| y[i] * 1e-3 / self.lever[i])
            }
            Model::RigidBody(p) => p.joint_angles(),
        };
        [0, 1, 2].map(|i| self.measured_angle(i, q[i]))
    }

    /// The measured tip position (mm): from the measured joint angles.
    pub fn positions(&self) -> [f64; 3] {
        match &self.model {
            Model::Linear(p) if !self.encoder => p.positions(),
            Model::Linear(_) => {
                let q = self.joint_angles();
                [0, 1, 2].map(|i| q[i] * self.lever[i] * 1e3)
            }
            Model::RigidBody(p) => p.tip(&self.joint_angles()),
        }
    }

    /// The tip velocity (mm/s), unquantised.
    pub fn velocities(&self) -> [f64; 3] {
        match &self.model {
            Model::Linear(p) => p.velocities(),
            Model::RigidBody(p) => p.velocities(),
        }
    }

    /// The rigid-body model, in that mode.
    pub fn rigid_body(&self) -> Option<&RigidBodyPlant> {
        match &self.model {
            Model::RigidBody(p) => Some(p),
            Model::Linear(_) => None,
        }
    }

    /// The model's state.
    pub fn state(&self) -> Vec<f64> {
        match &self.model {
            Model::Linear(p) => p.state(),
            Model::RigidBody(p) => p.state(),
        }
    }

    /// Restores [`Plant::state`].
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), String> {
        match &mut self.model {
            Model::Linear(p) => p.set_state(s),
            Model::RigidBody(p) => p.set_state(s),
        }
    }

    /// Whether every state is finite.
    pub fn is_finite(&self) -> bool {
        match &self.model {
            Model::Linear(p) => p.is_finite(),
            Model::RigidBody(p) => p.is_finite(),
        }
    }
}
