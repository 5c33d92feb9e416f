//! Delivering a sampled series at any time: hold, linear, cubic (Catmull-Rom,
//! the local cubic through four samples), or linear extrapolation from the
//! two latest samples. Hold and extrapolation are causal: the value at t
//! uses no sample after t. Linear reads one sample ahead (up to 1/fs) and
//! cubic two (the curve between samples j and j + 1 needs j + 2).

/// How samples are read between sample instants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// The latest sample at or before t.
    Hold,
    /// Linear between the two samples around t.
    Linear,
    /// Catmull-Rom cubic through the four samples around t.
    Cubic,
    /// The line through the latest two samples at or before t, continued
    /// past the latest (data set (b) of section 5.1: extrapolated online).
    Extrapolate,
}

impl Interpolation {
    /// From the FMU's `interpolation` parameter: 0 hold, 1 linear, 2 cubic,
    /// 3 extrapolate.
    pub fn from_code(code: i32) -> Option<Interpolation> {
        match code {
            0 => Some(Interpolation::Hold),
            1 => Some(Interpolation::Linear),
            2 => Some(Interpolation::Cubic),
            3 => Some(Interpolation::Extrapolate),
            _ => None,
        }
    }

    /// What the FMU's error says about a bad code.
    pub const CODES: &'static str =
        "interpolation must be 0 hold, 1 linear, 2 cubic or 3 extrapolate";

    /// Samples needed after the one at or before t.
    pub fn lookahead(self) -> usize {
        match self {
            Interpolation::Hold | Interpolation::Extrapolate => 0,
            Interpolation::Linear => 1,
            Interpolation::Cubic => 2,
        }
    }
}

/// The value at fractional position `u` ∈ [0, 1) after sample `p1`, given the
/// neighbours `p0, p1, p2, p3`.
pub fn interpolate(kind: Interpolation, p0: f64, p1: f64, p2: f64, p3: f64, u: f64) -> f64 {
    match kind {
        Interpolation::Hold => p1,
        Interpolation::Linear => p1 + u * (p2 - p1),
        Interpolation::Extrapolate => p1 + u * (p1 - p0),
        Interpolation::Cubic => {
            // Catmull-Rom: passes through p1 at u = 0 and p2 at u = 1.
            let (u2, u3) = (u * u, u * u * u);
            0.5 * (2.0 * p1
                + (-p0 + p2) * u
                + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2
                + (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * u3)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_three_kinds() {
        assert_eq!(
            interpolate(Interpolation::Hold, 0.0, 1.0, 3.0, 4.0, 0.5),
            1.0
        );
        assert_eq!(
            interpolate(Interpolation::Linear, 0.0, 1.0, 3.0, 4.0, 0.5),
            2.0
        );
        // Catmull-Rom reproduces any quadratic exactly: samples of t² at -1, 0, 1, 2.
        let v = interpolate(Interpolation::Cubic, 1.0, 0.0, 1.0, 4.0, 0.3);
        assert!((v - 0.09).abs() < 1e-12, "{v}");
        assert_eq!(
            interpolate(Interpolation::Cubic, 1.0, 0.0, 1.0, 4.0, 0.0),
            0.0
        );
        // The line through (−1, 0) and (0, 1) at 0.5, whatever comes after.
        assert_eq!(
            interpolate(Interpolation::Extrapolate, 0.0, 1.0, 30.0, 40.0, 0.5),
            1.5
        );
    }
}
