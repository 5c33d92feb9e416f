//! Half Wheatstone bridges (Bebek 2008, 6.2, Fig 6.3) and the 12-bit DAQ.

/// A strain gauge in a half bridge, offset-nulled, and its amplifier.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bridge {
    /// Nominal gauge resistance R_G (Ω).
    pub gauge_resistance: f64,
    /// Gauge factor GF.
    pub gauge_factor: f64,
    /// Lead resistance R_L (Ω).
    pub lead_resistance: f64,
    /// Excitation V_ex (V).
    pub excitation: f64,
    /// Amplifier gain (SCXI-1121: 1000 for design 1's foil gauges, 10 for
    /// design 2's semiconductor gauges).
    pub gain: f64,
}

impl Bridge {
    /// k in ε = −k V_O: k = 2 (1 + R_L / R_G) / (GF V_ex)   (6.1); with design
    /// 1's values 0.2905 (6.2), with design 2's 0.0043 (6.3).
    pub fn strain_per_volt(&self) -> f64 {
        2.0 * (1.0 + self.lead_resistance / self.gauge_resistance)
            / (self.gauge_factor * self.excitation)
    }

    /// The bridge output V_O (V) at strain `eps`, the inverse of (6.1).
    pub fn output(&self, eps: f64) -> f64 {
        -eps / self.strain_per_volt()
    }

    /// The strain at bridge output `v` (V)   (6.1)
    pub fn strain(&self, v: f64) -> f64 {
        -self.strain_per_volt() * v
    }
}

/// An analog-to-digital converter with a symmetric input range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Daq {
    /// Resolution (bits).
    pub bits: u32,
    /// Input range ±range (V).
    pub range: f64,
}

impl Daq {
    /// One code step (V).
    pub fn lsb(&self) -> f64 {
        2.0 * self.range / f64::from(1u32 << self.bits)
    }

    /// The converted value of `v` (V) and whether it clipped: the nearest code,
    /// held at the end codes beyond the range.
    pub fn convert(&self, v: f64) -> (f64, bool) {
        let half = f64::from(1u32 << (self.bits - 1));
        let code = (v / self.lsb()).round();
        let clipped = code.clamp(-half, half - 1.0);
        (clipped * self.lsb(), clipped != code)
    }
}
