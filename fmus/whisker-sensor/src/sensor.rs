//! The whole sensor: relative displacement in, raw sensory data, bridge
//! voltages, the calibrated tip position and its covariance out.
//!
//! Forward: the tip's displacement from rest (heart − tool − rest offset)
//! passes the dynamics (lateral resonance, optional hysteresis; the
//! transducer's 7 kHz bandwidth), stops at the mechanical range, is distorted
//! by the prototype's calibration curve f (what its model would report), bends
//! the flexures (inverse of (6.18) / (6.32), with the transducer's extension
//! in the lever), unbalances the bridges (6.1), is amplified, picks up noise
//! and is converted (12 bits). The transducer reads the normal displacement
//! to its resolution.
//!
//! Reported: code → strain (6.1)-(6.3) → model position (6.18) / (6.29)-(6.32)
//! → f⁻¹, and the covariance J Q Jᵀ (C.9) of that position, Q the variance of
//! θ = [ε_x, ε_y, d_z] from the noise and the quantisation (step²/12).

use armc_fmi2::rng::Rng;

use crate::bridge::Daq;
use crate::design::Design;
use crate::dynamics::{FirstOrder, Resonance, play};

/// Measurement noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Noise {
    /// Standard deviation at the DAQ input, in codes (LSB).
    pub daq: f64,
    /// Standard deviation of the transducer (mm).
    pub transducer: f64,
    /// Seed of the noise.
    pub seed: u64,
}

/// Everything the sensor is built from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorConfig {
    /// The design.
    pub design: Design,
    /// The converter.
    pub daq: Daq,
    /// Noise, if on.
    pub noise: Option<Noise>,
    /// Lateral resonance: natural frequency (Hz) and damping ratio.
    pub resonance: (f64, f64),
    /// The transducer's bandwidth (Hz).
    pub transducer_bandwidth: f64,
    /// Hysteresis loop width as a fraction of the lateral range (0: none).
    pub hysteresis: f64,
}

/// What the sensor reports after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// Measured strains ε_x, ε_y.
    pub strain: [f64; 2],
    /// Measured transducer extension d_z (mm).
    pub transducer: f64,
    /// Measured bridge outputs V_O (V, before amplification).
    pub bridge: [f64; 2],
    /// The calibrated tip position relative to the base (mm).
    pub position: [f64; 3],
    /// Its covariance xx, xy, xz, yy, yz, zz (mm²).
    pub covariance: [f64; 6],
    /// The motion left the range (mechanical, converter or calibration).
    pub out_of_range: bool,
}

/// The sensor and its state.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensor {
    cfg: SensorConfig,
    lateral: [Resonance; 2],
    normal: FirstOrder,
    played: [f64; 2],
    rng: Rng,
    reading: Reading,
}

impl Sensor {
    /// At rest with the tip displaced by `d0` (mm), or why the configuration
    /// is unusable.
    pub fn new(cfg: SensorConfig, d0: [f64; 3]) -> Result<Sensor, String> {
        let (f_n, zeta) = cfg.resonance;
        if !(f_n > 0.0 && zeta > 0.0 && cfg.transducer_bandwidth > 0.0) {
            return Err(format!(
                "resonanceFrequency {f_n} Hz, dampingRatio {zeta} and transducerBandwidth {} Hz must be positive",
                cfg.transducer_bandwidth
            ));
        }
        if !(1..=24).contains(&cfg.daq.bits) || cfg.daq.range.is_nan() || cfg.daq.range <= 0.0 {
            return Err(format!(
                "daqBits {} must be 1 to 24 and daqRange {} V positive",
                cfg.daq.bits, cfg.daq.range
            ));
        }
        let d0 = stops(&cfg, d0);
        let mut s = Sensor {
            cfg,
            lateral: [0, 1].map(|i| Resonance::new(f_n, zeta, d0[i])),
            normal: FirstOrder::new(cfg.transducer_bandwidth, d0[2]),
            played: [d0[0], d0[1]],
            rng: Rng::new(cfg.noise.map_or(0, |n| n.seed)),
            reading: Reading {
                strain: [0.0; 2],
                transducer: 0.0,
                bridge: [0.0; 2],
                position: [0.0; 3],
                covariance: [0.0; 6],
                out_of_range: false,
            },
        };
        s.reading = s.measure([d0[0], d0[1]], d0[2]);
        Ok(s)
    }

    /// Advances by `h` s with the tip displacement `d` (mm) held.
    pub fn step(&mut self, d: [f64; 3], h: f64) {
        let d = stops(&self.cfg, d);
        let w = self.cfg.hysteresis * self.cfg.design.lateral_range;
        let lateral = [0, 1].map(|i| {
            let x = self.lateral[i].step(d[i], h);
            self.played[i] = play(self.played[i], x, w);
            self.played[i]
        });
        let z = self.normal.step(d[2], h);
        self.reading = self.measure(lateral, z);
    }

    /// The last reading.
    pub fn reading(&self) -> &Reading {
        &self.reading
    }

    /// The configuration.
    pub fn config(&self) -> &SensorConfig {
        &self.cfg
    }

    /// The sensory chain on a displacement that has passed the dynamics.
    fn measure(&mut self, lateral: [f64; 2], z: f64) -> Reading {
        let ds = self.cfg.design;
        let daq = self.cfg.daq;
        let gain = ds.bridge.gain;
        let mut out = false;
        // The normal axis: the transducer's stroke, its resolution, its noise.
        let zc = z.clamp(-ds.normal_range, ds.normal_range);
        out |= zc != z;
        let zn = zc
            + self
                .cfg
                .noise
                .map_or(0.0, |n| n.transducer * self.rng.normal());
        let res = ds.transducer_resolution;
        let dz = ((zn / res).round() * res).clamp(-ds.normal_range, ds.normal_range);
        let mut strain = [0.0; 2];
        let mut bridge = [0.0; 2];
        let mut position = [0.0; 3];
        let mut jac = [[0.0; 2]; 2]; // [∂p/∂ε, ∂p/∂dz] per lateral axis
        for i in 0..2 {
            let (flex, cal) = (ds.flexures[i], ds.calibration[i]);
            let (lo, hi) = cal.monotone();
            let lim_lo = (-ds.lateral_range).max(lo * 0.999);
            let lim_hi = ds.lateral_range.min(hi * 0.999);
            let x = lateral[i].clamp(lim_lo, lim_hi);
            out |= x != lateral[i];
            // What the prototype's model reports for x (Figs 6.17, 6.22).
            let xm = cal.eval(x);
            let eps = flex.strain(xm, zc).unwrap_or_else(|| {
                out = true;
                0.0
            });
            let noise = self
                .cfg
                .noise
                .map_or(0.0, |n| n.daq * daq.lsb() * self.rng.normal());
            let (v, clipped) = daq.convert(gain * ds.bridge.output(eps) + noise);
            out |= clipped;
            bridge[i] = v / gain;
            strain[i] = ds.bridge.strain(bridge[i]);
            let xm_meas = flex.displacement(strain[i], dz);
            position[i] = match cal.invert(xm_meas) {
                Some(p) => p,
                None => {
                    out = true;
                    if xm_meas > cal.eval(0.0) {
                        lim_hi
                    } else {
                        lim_lo
                    }
                }
            };
            let (de, dd) = flex.derivatives(strain[i], dz);
            let s = cal.slope(position[i]);
            jac[i] = [de / s, dd / s];
        }
        position[2] = dz;
        // Q: variances of θ = [ε_x, ε_y, d_z]; the quantisation is uniform
        // over one step (step²/12).
        let sigma_v = self.cfg.noise.map_or(0.0, |n| n.daq * daq.lsb());
        let var_v = sigma_v * sigma_v + daq.lsb() * daq.lsb() / 12.0;
        let k = ds.bridge.strain_per_volt() / gain;
        let q_eps = k * k * var_v;
        let sigma_z = self.cfg.noise.map_or(0.0, |n| n.transducer);
        let q_z = sigma_z * sigma_z + res * res / 12.0;
        // J Q Jᵀ (C.9), J = ∂(x, y, z)/∂θ = [[a, 0, b], [0, c, e], [0, 0, 1]]
        let ([a, b], [c, e]) = (jac[0], jac[1]);
        let covariance = [
            a * a * q_eps + b * b * q_z,
            b * e * q_z,
            b * q_z,
            c * c * q_eps + e * e * q_z,
            e * q_z,
            q_z,
        ];
        Reading {
            strain,
            transducer: dz,
            bridge,
            position,
            covariance,
            out_of_range: out,
        }
    }

    /// The dynamic state, for FMU state save: resonances, transducer filter,
    /// play operators.
    pub fn state(&self) -> Vec<f64> {
        let mut v = Vec::new();
        for r in &self.lateral {
            v.extend(r.state());
        }
        v.push(self.normal.x);
        v.extend(self.played);
        v
    }

    /// The generator's state.
    pub fn rng_state(&self) -> [u64; 4] {
        self.rng.state()
    }

    /// Restores [`Sensor::state`], the generator and the last reading.
    pub fn restore(&mut self, v: &[f64], rng: [u64; 4], reading: Reading) -> Result<(), String> {
        if v.len() != 7 {
            return Err(format!("{} sensor state values, expected 7", v.len()));
        }
        // A state the dynamics reached stays within the stops' few mm and
        // their rates; far beyond, or not finite, is a forged state whose
        // next step would overflow to a NaN (found by the state fuzz target).
        if let Some((i, x)) = v
            .iter()
            .enumerate()
            .find(|(_, x)| !x.is_finite() || x.abs() > STATE_LIMIT)
        {
            return Err(format!(
                "sensor state value {i} is {x}, not a finite number within ±{STATE_LIMIT:e}"
            ));
        }
        self.lateral[0].set_state([v[0], v[1]]);
        self.lateral[1].set_state([v[2], v[3]]);
        self.normal.x = v[4];
        self.played = [v[5], v[6]];
        self.rng = Rng::from_state(rng);
        self.reading = reading;
        Ok(())
    }
}

/// The tip displacement the flexures' mechanical stops allow: at most
/// [`STOP_FACTOR`] times the measuring range per axis. Within the range
/// nothing changes; beyond it the reading saturates anyway, and a displacement
/// a master sends of, say, 1e300 mm stays finite through the dynamics (found
/// by the fuzz harness: it overflowed to a NaN that panicked in a clamp).
fn stops(cfg: &SensorConfig, d: [f64; 3]) -> [f64; 3] {
    let ds = &cfg.design;
    let lim = [ds.lateral_range, ds.lateral_range, ds.normal_range].map(|r| STOP_FACTOR * r);
    [0, 1, 2].map(|i| d[i].clamp(-lim[i], lim[i]))
}

/// See [`stops`].
pub const STOP_FACTOR: f64 = 10.0;

/// The largest magnitude of a restored sensor state value (mm, mm/s): a
/// billion times the stops' few mm, so any state the dynamics reach, and
/// far below where a step overflows.
pub const STATE_LIMIT: f64 = 1e9;
