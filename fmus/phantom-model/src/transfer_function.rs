//! The experimental axis transfer functions of the PHANToM Premium 1.5A,
//! Bebek (2008) Appendix B, from joint torque (N·mm) to axis position (mm).

/// `G(s) = (b4 s^4 + b3 s^3 + b2 s^2 + b1 s + b0) / (s^6 + a5 s^5 + a4 s^4 + a3 s^3 + a2 s^2)`:
/// a rigid-body double integrator (the `s^2` factor) with two lightly damped
/// structural modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransferFunction {
    /// Numerator `[b0, b1, b2, b3, b4]`, ascending powers of s.
    pub num: [f64; 5],
    /// Denominator `[a0, a1, a2, a3, a4, a5, a6]`, ascending powers of s; `a0 = a1 = 0`, `a6 = 1`.
    pub den: [f64; 7],
}

/// Axis 1 (B.1):
/// `G1(s) = (983.6 s^4 + 3.037e4 s^3 + 1.154e8 s^2 + 1.502e9 s + 2.402e12)
///        / (s^6 + 214 s^5 + 3.544e5 s^4 + 1.036e7 s^3 + 9.179e9 s^2)`
pub const G1: TransferFunction = TransferFunction {
    num: [2.402e12, 1.502e9, 1.154e8, 3.037e4, 983.6],
    den: [0.0, 0.0, 9.179e9, 1.036e7, 3.544e5, 214.0, 1.0],
};

/// Axis 2 (B.2):
/// `G2(s) = (2146 s^4 + 2.611e5 s^3 + 3.777e8 s^2 + 9.557e9 s + 9.735e12)
///        / (s^6 + 263.7 s^5 + 6.486e5 s^4 + 1.841e7 s^3 + 2.344e10 s^2)`
pub const G2: TransferFunction = TransferFunction {
    num: [9.735e12, 9.557e9, 3.777e8, 2.611e5, 2146.0],
    den: [0.0, 0.0, 2.344e10, 1.841e7, 6.486e5, 263.7, 1.0],
};

/// Axis 3 (B.3):
/// `G3(s) = (4874 s^4 + 2.265e6 s^3 + 2.862e9 s^2 + 1.455e11 s + 9.968e13)
///        / (s^6 + 465.8 s^5 + 2.136e6 s^4 + 5.575e7 s^3 + 9.542e10 s^2)`
pub const G3: TransferFunction = TransferFunction {
    num: [9.968e13, 1.455e11, 2.862e9, 2.265e6, 4874.0],
    den: [0.0, 0.0, 9.542e10, 5.575e7, 2.136e6, 465.8, 1.0],
};

/// The three axes in order.
pub const AXES: [TransferFunction; 3] = [G1, G2, G3];

impl TransferFunction {
    /// The rigid-body gain `b0 / a2`: for a constant torque τ the position grows
    /// as `(b0 / a2) τ t² / 2` once the modes have settled (mm per N·mm per s²).
    pub fn rigid_body_gain(&self) -> f64 {
        self.num[0] / self.den[2]
    }
}
