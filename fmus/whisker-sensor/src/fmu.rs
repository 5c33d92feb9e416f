//! The FMU declaration: variables come from `modeldescriptions/WhiskerSensor.xml`
//! (generated), the model is [`Sensor`].

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, RealRef, StateError, StateReader, StateWriter,
    StepError, Values,
};

use crate::bridge::{Bridge, Daq};
use crate::design::{Design, design};
use crate::mechanics::Flexure;
use crate::sensor::{Noise, Reading, Sensor, SensorConfig};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The WhiskerSensor FMU model.
#[derive(Clone, Debug, Default)]
pub struct WhiskerSensor {
    sensor: Option<Sensor>,
    rest_offset: [f64; 3],
    /// The tool position the last reading was taken from (held over the step).
    tool: [f64; 3],
}

const HEART: [RealRef; 3] = [vr::HEARTPOSITIONX, vr::HEARTPOSITIONY, vr::HEARTPOSITIONZ];
const TOOL: [RealRef; 3] = [vr::TOOLPOSITIONX, vr::TOOLPOSITIONY, vr::TOOLPOSITIONZ];
const REST: [RealRef; 3] = [vr::RESTOFFSETX, vr::RESTOFFSETY, vr::RESTOFFSETZ];
const POSITION: [RealRef; 3] = [vr::POSITIONX, vr::POSITIONY, vr::POSITIONZ];
const HEART_ESTIMATE: [RealRef; 3] = [vr::HEARTESTIMATEX, vr::HEARTESTIMATEY, vr::HEARTESTIMATEZ];
const COVARIANCE: [RealRef; 6] = [
    vr::COVARIANCEXX,
    vr::COVARIANCEXY,
    vr::COVARIANCEXZ,
    vr::COVARIANCEYY,
    vr::COVARIANCEYZ,
    vr::COVARIANCEZZ,
];
const BEAMS: [[RealRef; 5]; 2] = [
    [
        vr::DESIGN1BEAMXLENGTH,
        vr::DESIGN1BEAMXGAUGE,
        vr::DESIGN1BEAMXTHICKNESS,
        vr::DESIGN1BEAMXWIDTH,
        vr::DESIGN1BEAMXLEVER,
    ],
    [
        vr::DESIGN1BEAMYLENGTH,
        vr::DESIGN1BEAMYGAUGE,
        vr::DESIGN1BEAMYTHICKNESS,
        vr::DESIGN1BEAMYWIDTH,
        vr::DESIGN1BEAMYLEVER,
    ],
];
/// Per design: Young's modulus, R_G, GF, R_L, gain, transducer resolution.
const MATERIAL: [[RealRef; 6]; 2] = [
    [
        vr::DESIGN1YOUNGSMODULUS,
        vr::DESIGN1GAUGERESISTANCE,
        vr::DESIGN1GAUGEFACTOR,
        vr::DESIGN1LEADRESISTANCE,
        vr::DESIGN1GAIN,
        vr::DESIGN1TRANSDUCERRESOLUTION,
    ],
    [
        vr::DESIGN2YOUNGSMODULUS,
        vr::DESIGN2GAUGERESISTANCE,
        vr::DESIGN2GAUGEFACTOR,
        vr::DESIGN2LEADRESISTANCE,
        vr::DESIGN2GAIN,
        vr::DESIGN2TRANSDUCERRESOLUTION,
    ],
];

/// The design the parameters describe, or what is wrong with them.
fn chosen_design(v: &Values) -> Result<Design, String> {
    let n = v[vr::DESIGN];
    let mut d = design(n).ok_or_else(|| format!("design = {n} is neither 1 nor 2"))?;
    let m = MATERIAL[(n - 1) as usize].map(|r| v[r]);
    d.youngs_modulus = m[0];
    d.bridge = Bridge {
        gauge_resistance: m[1],
        gauge_factor: m[2],
        lead_resistance: m[3],
        excitation: v[vr::EXCITATION],
        gain: m[4],
    };
    d.transducer_resolution = m[5];
    d.flexures = if n == 1 {
        BEAMS.map(|b| {
            let [length, gauge, thickness, width, lever] = b.map(|r| v[r]);
            Flexure::Cantilever {
                length,
                gauge,
                thickness,
                width,
                lever,
            }
        })
    } else {
        let (length, gauge) = (v[vr::DESIGN2CROSSLENGTH], v[vr::DESIGN2CROSSGAUGE]);
        if 2.0 * length - 3.0 * gauge <= 0.0 {
            return Err(format!(
                "design2CrossGauge = {gauge} mm: 2 L - 3 L_gauge must be positive (L = {length} mm, eq. 6.20)"
            ));
        }
        let cross = Flexure::Cross {
            length,
            gauge,
            thickness: v[vr::DESIGN2CROSSTHICKNESS],
            width: v[vr::DESIGN2CROSSWIDTH],
            tip_length: v[vr::DESIGN2TIPLENGTH],
        };
        [cross, cross]
    };
    Ok(d)
}

fn config(v: &Values) -> Result<SensorConfig, String> {
    let bits =
        u32::try_from(v[vr::DAQBITS]).map_err(|_| format!("daqBits = {}", v[vr::DAQBITS]))?;
    Ok(SensorConfig {
        design: chosen_design(v)?,
        daq: Daq {
            bits,
            range: v[vr::DAQRANGE],
        },
        noise: v[vr::NOISE].then(|| Noise {
            daq: v[vr::NOISEDAQ],
            transducer: v[vr::NOISETRANSDUCER],
            seed: v[vr::SEED] as u32 as u64,
        }),
        resonance: (v[vr::RESONANCEFREQUENCY], v[vr::DAMPINGRATIO]),
        transducer_bandwidth: v[vr::TRANSDUCERBANDWIDTH],
        hysteresis: v[vr::HYSTERESIS],
    })
}

impl WhiskerSensor {
    fn displacement(&self, v: &Values) -> [f64; 3] {
        [0, 1, 2].map(|i| v[HEART[i]] - v[TOOL[i]] - self.rest_offset[i])
    }
}

impl Model for WhiskerSensor {
    const STATE_VERSION: u32 = 2;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(WhiskerSensor::default())
    }

    fn configure(&mut self, v: &Values, phase: Phase, _time: f64) -> Result<(), String> {
        // All parameters are fixed: they act in Initialization only.
        if phase == Phase::Initialization {
            self.rest_offset = REST.map(|r| v[r]);
            self.tool = TOOL.map(|r| v[r]);
            self.sensor = Some(Sensor::new(config(v)?, self.displacement(v))?);
        }
        Ok(())
    }

    fn calculate_values(&self, v: &mut Values) {
        let Some(s) = &self.sensor else { return };
        let r = s.reading();
        v[vr::STRAINX] = r.strain[0];
        v[vr::STRAINY] = r.strain[1];
        v[vr::TRANSDUCERZ] = r.transducer;
        v[vr::BRIDGEVOLTAGEX] = r.bridge[0];
        v[vr::BRIDGEVOLTAGEY] = r.bridge[1];
        for i in 0..3 {
            v[POSITION[i]] = r.position[i];
            v[HEART_ESTIMATE[i]] = self.tool[i] + self.rest_offset[i] + r.position[i];
        }
        for (rf, c) in COVARIANCE.iter().zip(r.covariance) {
            v[*rf] = c;
        }
        v[vr::OUTOFRANGE] = r.out_of_range;
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), StepError> {
        let d = self.displacement(v);
        self.tool = TOOL.map(|r| v[r]);
        let s = self
            .sensor
            .as_mut()
            .ok_or_else(|| StepError::Failed("the sensor was never initialised".into()))?;
        s.step(d, h);
        self.calculate_values(v);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.put_f64s(&self.tool);
        w.put_bool(self.sensor.is_some());
        if let Some(s) = &self.sensor {
            w.put_f64s(&s.state());
            for x in s.rng_state() {
                w.put_u64(x);
            }
            let r = s.reading();
            let mut nums = vec![
                r.strain[0],
                r.strain[1],
                r.transducer,
                r.bridge[0],
                r.bridge[1],
            ];
            nums.extend(r.position);
            nums.extend(r.covariance);
            w.put_f64s(&nums);
            w.put_bool(r.out_of_range);
        }
    }

    fn load(&mut self, v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.rest_offset = REST.map(|rf| v[rf]);
        let tool = r.f64s_exact(3, "tool position")?;
        self.tool = [tool[0], tool[1], tool[2]];
        self.sensor = if r.bool("sensor initialised")? {
            let mut s = Sensor::new(config(v).map_err(StateError)?, self.displacement(v))
                .map_err(StateError)?;
            let state = r.f64s_exact(7, "sensor state")?;
            let rng = [
                r.u64("generator state 0")?,
                r.u64("generator state 1")?,
                r.u64("generator state 2")?,
                r.u64("generator state 3")?,
            ];
            let n = r.f64s_exact(14, "reading")?;
            let reading = Reading {
                strain: [n[0], n[1]],
                transducer: n[2],
                bridge: [n[3], n[4]],
                position: [n[5], n[6], n[7]],
                covariance: [n[8], n[9], n[10], n[11], n[12], n[13]],
                out_of_range: r.bool("out of range")?,
            };
            s.restore(&state, rng, reading).map_err(StateError)?;
            Some(s)
        } else {
            None
        };
        Ok(())
    }
}

armc_fmi2::export_fmu!(WhiskerSensor);
