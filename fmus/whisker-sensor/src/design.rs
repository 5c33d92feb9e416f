//! The two whisker sensor designs of Bebek (2008) 6.2, with the geometry this
//! project chose for them.
//!
//! The thesis gives the gauges, the bridge, the amplifier gains, the
//! transducers and the calibration fits, but not the flexures' dimensions or
//! material. Those below were **fitted**: Young's modulus from the FEA of Fig
//! 6.10 (8.84e7 Pa at a strain of 4.58e-4: 193 GPa, stainless steel), lengths
//! chosen to fit the prototypes (a 25 mm beam with the gauge's centre 2.5 mm
//! from the clamp; design 1's tool reaching 150-180 mm beyond the beams, the
//! 132 mm transducer of a 213-239 mm sensor; design 2's 5 mm cross legs behind
//! the 61 mm transducer of a 65 mm sensor), then the thickness set by Table
//! 6.1's model strain at its tip displacement and the width by its model tip
//! force, both rounded. [`TABLE_6_1`] holds the targets; the `whisker-tables`
//! command prints model against target.

use crate::bridge::Bridge;
use crate::calibration::Calibration;
use crate::mechanics::Flexure;

/// One design: its flexures, gauges, transducer, range and calibration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    /// 1 or 2.
    pub number: u8,
    /// The flexures that measure lateral x and y.
    pub flexures: [Flexure; 2],
    /// Young's modulus of the flexures (Pa).
    pub youngs_modulus: f64,
    /// The gauges' bridges and amplifiers (the same for x and y).
    pub bridge: Bridge,
    /// The linear transducer's resolution (mm): 5.7 µm (24 mm DVRT), 4.5 µm
    /// (9 mm DVRT).
    pub transducer_resolution: f64,
    /// Lateral range ± (mm): 12 mm peak to peak, or ±5 mm.
    pub lateral_range: f64,
    /// Normal range ± (mm): half the transducer's stroke.
    pub normal_range: f64,
    /// The static calibration fits of x and y, Fig 6.17 or 6.22.
    pub calibration: [Calibration; 2],
}

/// Design 1: two orthogonal cantilever beams, Kyowa KFG-5 foil gauges, the
/// 24 mm MicroStrain DVRT.
pub const DESIGN_1: Design = Design {
    number: 1,
    flexures: [
        Flexure::Cantilever {
            length: 25.0,
            gauge: 22.5,
            thickness: 0.217,
            width: 3.0,
            lever: 180.0,
        },
        Flexure::Cantilever {
            length: 25.0,
            gauge: 22.5,
            thickness: 0.347,
            width: 1.6,
            lever: 150.0,
        },
    ],
    youngs_modulus: 193e9,
    bridge: Bridge {
        gauge_resistance: 119.6,
        gauge_factor: 2.11,
        // The lead resistance that makes (6.1) give (6.2)'s 0.2905.
        lead_resistance: 2.569,
        excitation: 3.333,
        gain: 1000.0,
    },
    transducer_resolution: 5.7e-3,
    lateral_range: 6.0,
    normal_range: 12.0,
    calibration: [
        // Fig 6.17: f(x) = 0.8819x + 0.0249, f(y) = 1.0433y + 0.0639
        Calibration {
            c: [0.0249, 0.8819, 0.0, 0.0],
        },
        Calibration {
            c: [0.0639, 1.0433, 0.0, 0.0],
        },
    ],
};

/// Design 2: a cross flexure, Micron Instruments semiconductor gauges, the
/// 9 mm MicroStrain DVRT.
pub const DESIGN_2: Design = Design {
    number: 2,
    flexures: [CROSS, CROSS],
    youngs_modulus: 193e9,
    bridge: Bridge {
        gauge_resistance: 540.0,
        gauge_factor: 140.0,
        // The lead resistance that makes (6.1) give (6.3)'s 0.0043.
        lead_resistance: 1.728,
        excitation: 3.333,
        gain: 10.0,
    },
    transducer_resolution: 4.5e-3,
    lateral_range: 5.0,
    normal_range: 4.5,
    calibration: [
        // Fig 6.22
        Calibration {
            c: [-0.0163, 1.3375, 0.0245, -0.0211],
        },
        Calibration {
            c: [0.0388, 1.2622, 0.0188, -0.0197],
        },
    ],
};

const CROSS: Flexure = Flexure::Cross {
    length: 5.0,
    gauge: 1.5,
    thickness: 0.178,
    width: 2.7,
    tip_length: 61.0,
};

/// A row of Table 6.1: the mathematical model's strain and tip force at a tip
/// displacement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Table61Row {
    /// Which design and flexure.
    pub label: &'static str,
    /// Design number.
    pub design: u8,
    /// Flexure index (0 x, 1 y).
    pub flexure: usize,
    /// Tip displacement (mm).
    pub displacement: f64,
    /// Model strain (m/m).
    pub strain: f64,
    /// Model tip force (N).
    pub force: f64,
}

/// Table 6.1's mathematical-model rows, the targets of the fit.
pub const TABLE_6_1: [Table61Row; 3] = [
    Table61Row {
        label: "design 1 X",
        design: 1,
        flexure: 0,
        displacement: 6.0,
        strain: 2.38e-4,
        force: 48.0e-3,
    },
    Table61Row {
        label: "design 1 Y",
        design: 1,
        flexure: 1,
        displacement: 6.0,
        strain: 4.50e-4,
        force: 122.9e-3,
    },
    Table61Row {
        label: "design 2 X/Y",
        design: 2,
        flexure: 0,
        displacement: 2.5,
        strain: 1.60e-3,
        force: 260.1e-3,
    },
];

/// The ideal resolutions of 6.3 (mm): design 1 (10.1, 4.7, 5.7) µm, design 2
/// (0.9, 0.9, 4.5) µm.
pub const RESOLUTION_6_3: [[f64; 3]; 2] = [[10.1e-3, 4.7e-3, 5.7e-3], [0.9e-3, 0.9e-3, 4.5e-3]];

/// The DAQ's input range (± V) that 6.3's lateral resolutions imply for a
/// 12-bit converter: the thesis does not state it. Each figure alone implies a
/// span of 5.65 (design 1 x), 4.97 (design 1 y) and 5.49 V (design 2); ±2.65 V
/// is the value that balances them — fitted to the figures it is then
/// compared with, so the resolution check is in-sample. At this range design
/// 2's converter clips beyond about ±1.3 mm of lateral motion (its model reads
/// 1.34 times the true x, Fig 6.22; 12 bits cannot resolve 0.9 µm over ±5 mm);
/// raise `daqRange` to 7.5 V for its full range at 2.5 µm.
pub const DAQ_RANGE: f64 = 2.65;

/// The design numbered `n`.
pub fn design(n: i32) -> Option<Design> {
    match n {
        1 => Some(DESIGN_1),
        2 => Some(DESIGN_2),
        _ => None,
    }
}

impl Design {
    /// The ideal lateral resolution (mm) of flexure `i` at rest: one DAQ code
    /// through the amplifier, (6.2)/(6.3) and (6.18)/(6.32).
    pub fn lateral_resolution(&self, i: usize, daq_lsb: f64) -> f64 {
        let eps_step = self.bridge.strain_per_volt() * daq_lsb / self.bridge.gain;
        self.flexures[i].derivatives(0.0, 0.0).0 * eps_step
    }
}
