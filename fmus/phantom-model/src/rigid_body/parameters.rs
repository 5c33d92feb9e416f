//! The published PHANToM Premium 1.5 link parameters (Çavuşoğlu, Feygin and
//! Tendick's model, as collected in NOTES §5) and the drive's constants.

/// Standard gravity (m/s²).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// Capstan (cable) reduction of each joint, motor to joint.
pub const CAPSTAN_RATIOS: [f64; 3] = [13.3, 11.2, 11.2];

/// Encoder counts per motor revolution.
pub const ENCODER_COUNTS_PER_REV: f64 = 4096.0;

/// Geometry, masses and inertias of the arm (SI units: m, kg, kg·m²).
///
/// Inertias are principal moments `[xx, yy, zz]` of each body in its own frame,
/// as the model lists them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkParameters {
    /// Upper arm length l1 (joint 2 to the elbow).
    pub l1: f64,
    /// Forearm length l2 (elbow to the tip).
    pub l2: f64,
    /// Offset l3 of body c.
    pub l3: f64,
    /// Offset l5 of body be's centre of mass (negative: behind joint 2).
    pub l5: f64,
    /// Offset l6 of body df's centre of mass.
    pub l6: f64,
    /// Mass of body a (forearm).
    pub m_a: f64,
    /// Mass of body c.
    pub m_c: f64,
    /// Mass of body be (upper arm with its counterweight).
    pub m_be: f64,
    /// Mass of body df (the forearm drive link with its counterweight).
    pub m_df: f64,
    /// Inertia of body a.
    pub i_a: [f64; 3],
    /// Inertia of body c.
    pub i_c: [f64; 3],
    /// Inertia of body be.
    pub i_be: [f64; 3],
    /// Inertia of body df.
    pub i_df: [f64; 3],
    /// Inertia of the base about its vertical axis, I_base,yy.
    pub i_base_yy: f64,
}

/// The values of NOTES §5 (Çavuşoğlu et al.'s model, from open code).
pub const PHANTOM_PREMIUM_15: LinkParameters = LinkParameters {
    l1: 0.215,
    l2: 0.170,
    l3: 0.0325,
    l5: -0.0368,
    l6: 0.0527,
    m_a: 0.0202,
    m_c: 0.0249,
    m_be: 0.2359,
    m_df: 0.1906,
    i_a: [0.4864e-4, 0.001843e-4, 0.4864e-4],
    i_c: [0.959e-4, 0.959e-4, 0.0051e-4],
    i_be: [11.09e-4, 10.06e-4, 0.591e-4],
    i_df: [7.11e-4, 0.629e-4, 6.246e-4],
    i_base_yy: 11.87e-4,
};

/// The joint angle (rad) of one encoder count on joint `i` (0-based): one motor
/// revolution is [`ENCODER_COUNTS_PER_REV`] counts and `CAPSTAN_RATIOS[i]` motor
/// revolutions turn the joint once.
pub fn encoder_resolution(i: usize) -> f64 {
    2.0 * std::f64::consts::PI / (ENCODER_COUNTS_PER_REV * CAPSTAN_RATIOS[i])
}
