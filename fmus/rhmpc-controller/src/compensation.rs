//! Compensation of the rigid-body terms, as in 5.1: the controller adds
//! `C(θ, θ̇) θ̇ + N(θ)` of (5.1), N with the Coulomb friction it includes, to
//! its torque, so that the remaining plant is the linear one it was designed
//! on.
//!
//! θ comes from the measured tip position by inverse kinematics, θ̇ by the
//! backward difference of successive θ at the control rate. Friction is
//! compensated in the direction the reference moves, smoothed over a velocity
//! band v₀: `F_i tanh(v_des,i / v₀)` (near the zero configuration axis i is
//! joint i, with the same sign). The arm is the
//! bare published one (NOTES §5) under standard gravity: a payload is an
//! unmodelled perturbation, as in Table A.2. Torques are in the identified
//! models' input unit (PhantomPlant's `torqueUnit = identified`), the joint
//! torque divided by κ_i.

use armc_phantom::rigid_body::calibration::identified_torque_gains;
use armc_phantom::rigid_body::dynamics::Dynamics;
use armc_phantom::rigid_body::kinematics::inverse;
use armc_phantom::rigid_body::parameters::{LinkParameters, PHANTOM_PREMIUM_15, STANDARD_GRAVITY};
use nalgebra::Vector3;

/// The friction the compensation assumes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompensationSettings {
    /// Coulomb friction level per joint (N·mm of joint torque).
    pub friction: [f64; 3],
    /// Velocity band v₀ of the friction's sign (mm/s, > 0).
    pub friction_velocity: f64,
}

/// The compensation's model and its memory of the last joint angles.
#[derive(Clone, Debug, PartialEq)]
pub struct Compensation {
    params: LinkParameters,
    dynamics: Dynamics,
    /// Joint torque (N·m) per unit of controller torque (N·mm).
    input_gain: Vector3<f64>,
    /// Friction levels (N·m).
    friction: Vector3<f64>,
    friction_velocity: f64,
    fs: f64,
    previous: Option<Vector3<f64>>,
}

impl Compensation {
    /// For a controller running at `fs` Hz.
    pub fn new(fs: f64, s: CompensationSettings) -> Compensation {
        let params = PHANTOM_PREMIUM_15;
        Compensation {
            params,
            dynamics: Dynamics::new(&params, 0.0, STANDARD_GRAVITY),
            input_gain: Vector3::from(identified_torque_gains(&params)) * 1e-3,
            friction: Vector3::from(s.friction) * 1e-3,
            friction_velocity: s.friction_velocity,
            fs,
            previous: None,
        }
    }

    /// The compensating torque (N·mm, controller units) at the measured tip
    /// position `position` (mm) with the reference moving at `velocity`
    /// (mm/s), or why the position has no joint angles.
    pub fn torque(&mut self, position: [f64; 3], velocity: [f64; 3]) -> Result<[f64; 3], String> {
        let q = inverse(&self.params, &(Vector3::from(position) * 1e-3))
            .map_err(|e| format!("rigid-body compensation: measured {e}"))?;
        let qd = self
            .previous
            .map_or(Vector3::zeros(), |p| (q - p) * self.fs);
        self.previous = Some(q);
        let sign = Vector3::from(velocity).map(|v| (v / self.friction_velocity).tanh());
        // C(θ, θ̇) θ̇ + N(θ), N with the friction   (5.1)
        let tau = self.dynamics.coriolis(&q, &qd)
            + self.dynamics.gravity(&q)
            + self.friction.component_mul(&sign);
        Ok(tau.component_div(&self.input_gain).into())
    }

    /// The remembered joint angles (for the FMU state), if any.
    pub fn previous(&self) -> Option<[f64; 3]> {
        self.previous.map(Into::into)
    }

    /// Restores [`Compensation::previous`].
    pub fn set_previous(&mut self, q: Option<[f64; 3]>) {
        self.previous = q.map(Vector3::from);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the zero configuration the compensation is N(0)/κ: joint 2 carries
    /// the counterweight's g (2 l1 m_a + 2 l5 m_be + l1 m_c)/2 = −16.3 mN·m
    /// (NOTES §5), joints 1 and 3 nothing.
    const SETTINGS: CompensationSettings = CompensationSettings {
        friction: [10.0; 3],
        friction_velocity: 1.0,
    };

    #[test]
    fn zero_configuration_compensates_the_counterweight() {
        let mut c = Compensation::new(2000.0, SETTINGS);
        let u = c.torque([0.0; 3], [0.0; 3]).unwrap();
        let p = PHANTOM_PREMIUM_15;
        let n2 = STANDARD_GRAVITY * (2.0 * p.l1 * p.m_a + 2.0 * p.l5 * p.m_be + p.l1 * p.m_c) / 2.0;
        let k = identified_torque_gains(&p);
        assert_eq!(u[0], 0.0);
        assert!((u[1] - 1e3 * n2 / k[1]).abs() < 1e-12, "{u:?}");
        assert_eq!(u[2], 0.0);
        assert!((n2 + 0.0163).abs() < 1e-4);
    }

    /// Moving well beyond the band, friction is compensated in full, F/κ in
    /// the direction of motion.
    #[test]
    fn friction_is_compensated_in_the_direction_of_motion() {
        let mut c = Compensation::new(2000.0, SETTINGS);
        let still = c.torque([0.0; 3], [0.0; 3]).unwrap();
        let moving = c.torque([0.0; 3], [50.0, -50.0, 0.5]).unwrap();
        let k = identified_torque_gains(&PHANTOM_PREMIUM_15);
        assert!((moving[0] - still[0] - 10.0 / k[0]).abs() < 1e-9);
        assert!((moving[1] - still[1] + 10.0 / k[1]).abs() < 1e-9);
        assert!((moving[2] - still[2] - 10.0 / k[2] * 0.5_f64.tanh()).abs() < 1e-9);
    }

    /// An unreachable measured position is an error that says so.
    #[test]
    fn unreachable_positions_are_reported() {
        let mut c = Compensation::new(2000.0, SETTINGS);
        let e = c.torque([0.0, 0.0, 900.0], [0.0; 3]).unwrap_err();
        assert!(e.contains("rigid-body compensation"), "{e}");
    }
}
