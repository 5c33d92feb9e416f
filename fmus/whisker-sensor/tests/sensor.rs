//! The sensor against the dissertation's figures (Table 6.1, the resolutions
//! of 6.3, the R² of Fig 6.21), against itself (round trips, saturation) and
//! against a Monte-Carlo estimate of its covariance.

use whisker_sensor::bridge::Daq;
use whisker_sensor::design::{
    DAQ_RANGE, DESIGN_1, DESIGN_2, Design, RESOLUTION_6_3, TABLE_6_1, design,
};
use whisker_sensor::sensor::{Noise, Sensor, SensorConfig};

const H: f64 = 0.0005;
const DAQ: Daq = Daq {
    bits: 12,
    range: DAQ_RANGE,
};

fn config(d: Design, noise: bool, hysteresis: f64) -> SensorConfig {
    SensorConfig {
        design: d,
        daq: DAQ,
        noise: noise.then_some(Noise {
            daq: 1.0,
            transducer: 0.001,
            seed: 7,
        }),
        resonance: (25.0, 0.02),
        transducer_bandwidth: 7000.0,
        hysteresis,
    }
}

/// Table 6.1's model strains and forces within 5 % (the geometry was fitted
/// to them), (6.1) giving (6.2)'s and (6.3)'s coefficients, and the ideal
/// resolutions of 6.3 within 10 % (the DAQ range was fitted to them: an
/// in-sample check of the chain, not a prediction).
#[test]
fn table_6_1_and_the_resolutions_of_6_3() {
    for row in TABLE_6_1 {
        let d = design(i32::from(row.design)).unwrap();
        let f = d.flexures[row.flexure];
        let eps = f.strain(row.displacement, 0.0).unwrap();
        let force = f.force(eps, d.youngs_modulus);
        assert!(
            (eps / row.strain - 1.0).abs() < 0.05,
            "{}: strain {eps}",
            row.label
        );
        assert!(
            (force / row.force - 1.0).abs() < 0.05,
            "{}: force {force}",
            row.label
        );
    }
    assert!((DESIGN_1.bridge.strain_per_volt() / 0.2905 - 1.0).abs() < 2e-4);
    assert!((DESIGN_2.bridge.strain_per_volt() / 0.0043 - 1.0).abs() < 2e-4);
    for (d, target) in [DESIGN_1, DESIGN_2].iter().zip(RESOLUTION_6_3) {
        for (i, t) in target.iter().enumerate().take(2) {
            let r = d.lateral_resolution(i, DAQ.lsb());
            assert!(
                (r / t - 1.0).abs() < 0.10,
                "design {} axis {i}: {r}",
                d.number
            );
        }
        assert_eq!(d.transducer_resolution, target[2]);
    }
}

/// One code of the converter at the reading, in mm of reported position.
fn local_step(s: &Sensor, i: usize) -> f64 {
    let d = s.config().design;
    let r = s.reading();
    let eps_step = d.bridge.strain_per_volt() * DAQ.lsb() / d.bridge.gain;
    let (de, _) = d.flexures[i].derivatives(r.strain[i], r.transducer);
    (de * eps_step / d.calibration[i].slope(r.position[i])).abs()
}

/// Without noise, position → sensor → position returns within one
/// resolution step everywhere inside the range (design 2: inside the
/// ±1.3 mm its converter covers at the default DAQ range: the prototype's
/// model reads 1.34 times the true x, Fig 6.22, and clips at 1.78 mm; less
/// with the transducer retracted, which shortens the lever).
#[test]
fn round_trips_within_one_resolution_step() {
    for (d, lateral, normal) in [(DESIGN_1, 5.9, 11.9), (DESIGN_2, 1.15, 4.4)] {
        for kx in -4..=4 {
            for ky in -4..=4 {
                for kz in [-2, 0, 1, 2] {
                    let p = [
                        lateral * kx as f64 / 4.0,
                        lateral * ky as f64 / 4.0,
                        normal * kz as f64 / 2.0,
                    ];
                    let s = Sensor::new(config(d, false, 0.0), p).unwrap();
                    let r = s.reading();
                    assert!(!r.out_of_range, "design {} at {p:?}", d.number);
                    for i in 0..2 {
                        let step = local_step(&s, i);
                        assert!(
                            (r.position[i] - p[i]).abs() <= step,
                            "design {} at {p:?}: axis {i} reads {} (step {step})",
                            d.number,
                            r.position[i]
                        );
                    }
                    assert!((r.position[2] - p[2]).abs() <= d.transducer_resolution);
                }
            }
        }
    }
}

/// Beyond the range the flag rises and the reading stays at the range's
/// edge: no wrapping, whichever limit is hit first (design 1: the 6 mm
/// stops and the 12 mm stroke; design 2: its converter near 1.3 mm).
#[test]
fn out_of_range_saturates() {
    for (d, p, edge) in [
        (DESIGN_1, [8.0, -9.0, 0.0], [6.0, -6.0, 0.0]),
        (DESIGN_1, [0.0, 0.0, -15.0], [0.0, 0.0, -12.0]),
        (DESIGN_2, [3.0, -4.0, 0.0], [1.34, -1.53, 0.0]),
    ] {
        let s = Sensor::new(config(d, false, 0.0), p).unwrap();
        let r = s.reading();
        assert!(r.out_of_range, "design {} at {p:?}", d.number);
        for (i, (got, e)) in r.position.iter().zip(edge).enumerate() {
            assert!(
                (got - e).abs() < 0.02 + 0.01 * e.abs(),
                "design {} at {p:?}: axis {i} reads {got}",
                d.number
            );
        }
        // Further out reads the same.
        let far = Sensor::new(config(d, false, 0.0), p.map(|x| 2.0 * x)).unwrap();
        assert_eq!(far.reading().position, r.position);
    }
    let inside = Sensor::new(config(DESIGN_1, false, 0.0), [5.0, -5.0, 10.0]).unwrap();
    assert!(!inside.reading().out_of_range);
}

/// Displacements no tip can have (±1e300 mm, found by the fuzz harness,
/// which overflowed the dynamics to NaN) are held at the flexures' stops: the
/// reading is the saturated one of any displacement beyond the range, finite,
/// flagged out of range, and the sensor recovers once the tip is back.
#[test]
fn absurd_displacements_are_held_at_the_stops() {
    let mut s = Sensor::new(config(DESIGN_1, true, 0.03), [0.0; 3]).unwrap();
    let edge = Sensor::new(config(DESIGN_1, false, 0.0), [60.0, -60.0, 120.0]).unwrap();
    for d in [[1e300, -1e300, 1e300], [f64::MAX, f64::MIN, -f64::MAX]] {
        for _ in 0..100 {
            s.step(d, 0.0005);
        }
        let r = s.reading();
        assert!(r.out_of_range);
        assert!(
            r.position
                .iter()
                .chain(&r.covariance)
                .all(|v| v.is_finite()),
            "{r:?}"
        );
    }
    assert!(edge.reading().out_of_range);
    for _ in 0..4000 {
        s.step([1.0, -1.0, 2.0], 0.0005);
    }
    let r = s.reading();
    assert!(!r.out_of_range);
    assert!(
        (r.position[0] - 1.0).abs() < 0.1 && (r.position[2] - 2.0).abs() < 0.1,
        "{r:?}"
    );
}

/// R² of the reported against the true tip position under settled harmonic
/// motion, least-squares line (as Fig 6.21-A), with noise and the hysteresis
/// the thesis measured (design 1: 3 %, design 2: 5 % of the range), 0.1-10 Hz:
/// above 0.968 and 0.9608, the prototypes' worst values.
#[test]
fn harmonic_motion_is_linear_as_in_fig_6_21() {
    // Design 2 over most of its range: its converter at ±7.5 V.
    for (d, amp, hyst, bound, range) in [
        (DESIGN_1, 5.0, 0.03, 0.968, DAQ_RANGE),
        (DESIGN_2, 4.0, 0.05, 0.9608, 7.5),
    ] {
        for f in [0.1, 1.0, 5.0, 10.0] {
            let mut c = config(d, true, hyst);
            c.daq.range = range;
            let mut s = Sensor::new(c, [0.0; 3]).unwrap();
            let w = 2.0 * std::f64::consts::PI * f;
            // Settled (the resonance's transient decays as e^(−ζωn t), 0.3 s),
            // then three cycles.
            let settle = (2.0 / H) as usize;
            let n = settle + (3.0 / f / H) as usize;
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            for k in 0..n {
                let t = k as f64 * H;
                let x = amp * (w * t).sin();
                s.step([x, 0.6 * x, 0.0], H);
                if k >= settle {
                    xs.push(amp * (w * (t + H)).sin());
                    ys.push(s.reading().position[0]);
                }
            }
            let r2 = r_squared(&xs, &ys);
            eprintln!("design {} at {f} Hz: R² {r2:.4}", d.number);
            assert!(r2 > bound, "design {} at {f} Hz: R² {r2}", d.number);
        }
    }
}

fn r_squared(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let syy: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    sxy * sxy / (sxx * syy)
}

/// The covariance J Q Jᵀ (C.9) against a Monte-Carlo estimate of the
/// reported position's error: 40 000 sensors, each with its own noise seed
/// and the tip placed at random within ±0.05 mm of the point (many
/// quantisation steps, so that the quantisation error is uniform, as Q
/// assumes). Within 10 % on the variances and on the whole matrix.
#[test]
fn covariance_matches_monte_carlo() {
    use armc_fmi2::rng::Rng;
    for (d, p) in [(DESIGN_1, [2.0, -3.0, 5.0]), (DESIGN_2, [1.0, -0.8, 2.0])] {
        let model = Sensor::new(config(d, true, 0.0), p)
            .unwrap()
            .reading()
            .covariance;
        let mut jitter = Rng::new(11);
        let n = 40_000;
        let mut errors = Vec::with_capacity(n);
        for k in 0..n {
            let mut c = config(d, true, 0.0);
            c.noise = Some(Noise {
                daq: 1.0,
                transducer: 0.001,
                seed: 1000 + k as u64,
            });
            let q = p.map(|x| x + 0.1 * (jitter.uniform() - 0.5));
            let r = Sensor::new(c, q).unwrap().reading().position;
            errors.push([r[0] - q[0], r[1] - q[1], r[2] - q[2]]);
        }
        let mean: Vec<f64> = (0..3)
            .map(|i| errors.iter().map(|e| e[i]).sum::<f64>() / n as f64)
            .collect();
        let cov = |i: usize, j: usize| {
            errors
                .iter()
                .map(|e| (e[i] - mean[i]) * (e[j] - mean[j]))
                .sum::<f64>()
                / (n - 1) as f64
        };
        eprintln!(
            "design {}: J Q J^T xx {:.3e} yy {:.3e} zz {:.3e} xz {:.3e} yz {:.3e}; Monte Carlo {:.3e} {:.3e} {:.3e} {:.3e} {:.3e}",
            d.number,
            model[0],
            model[3],
            model[5],
            model[2],
            model[4],
            cov(0, 0),
            cov(1, 1),
            cov(2, 2),
            cov(0, 2),
            cov(1, 2)
        );
        for (k, i) in [(0, 0), (3, 1), (5, 2)] {
            let mc = cov(i, i);
            assert!(
                (model[k] / mc - 1.0).abs() < 0.10,
                "design {} variance {i}: model {} vs Monte Carlo {mc}",
                d.number,
                model[k]
            );
        }
        // The off-diagonal terms are correlations of about 0.002: below the
        // Monte Carlo's standard error sqrt(var_i var_j / n); they must agree
        // within three of those, and the whole matrix within 10 % (Frobenius).
        let mut diff = 0.0;
        let mut norm = 0.0;
        for (k, (i, j)) in [
            (0, (0, 0)),
            (1, (0, 1)),
            (2, (0, 2)),
            (3, (1, 1)),
            (4, (1, 2)),
            (5, (2, 2)),
        ] {
            let mc = cov(i, j);
            let w = if i == j { 1.0 } else { 2.0 };
            diff += w * (model[k] - mc).powi(2);
            norm += w * mc * mc;
            if i != j {
                let se = (cov(i, i) * cov(j, j) / n as f64).sqrt();
                assert!(
                    (model[k] - mc).abs() < 3.0 * se,
                    "design {} ({i}, {j})",
                    d.number
                );
            }
        }
        assert!(
            (diff / norm).sqrt() < 0.10,
            "design {}: {}",
            d.number,
            (diff / norm).sqrt()
        );
    }
}

/// The same seed gives bitwise the same readings; another seed does not.
#[test]
fn seeded_noise_is_reproducible() {
    let run = |seed: u64| {
        let mut c = config(DESIGN_1, true, 0.03);
        c.noise = Some(Noise {
            daq: 1.0,
            transducer: 0.001,
            seed,
        });
        let mut s = Sensor::new(c, [0.0; 3]).unwrap();
        (0..500)
            .map(|k| {
                let t = k as f64 * H;
                s.step([2.0 * (7.0 * t).sin(), (3.0 * t).cos(), 0.5], H);
                s.reading().position.map(f64::to_bits)
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
}

/// A restored state with a value that is not finite or far beyond anything
/// the dynamics reach (the state fuzz target's find: its next step
/// overflowed to a NaN that panicked in the play operator's clamp) is
/// refused, naming the value; the state as saved restores and steps.
#[test]
fn a_forged_state_is_refused_before_it_is_stepped() {
    use whisker_sensor::sensor::STATE_LIMIT;
    let mut s = Sensor::new(config(DESIGN_1, true, 0.03), [0.0; 3]).unwrap();
    for _ in 0..10 {
        s.step([1.0, -1.0, 2.0], H);
    }
    let (state, rng, reading) = (s.state(), s.rng_state(), *s.reading());
    for (i, bad) in [
        (0, f64::NAN),
        (3, f64::INFINITY),
        (6, 1e300),
        (5, -2.0 * STATE_LIMIT),
    ] {
        let mut v = state.clone();
        v[i] = bad;
        let e = s.restore(&v, rng, reading).unwrap_err();
        assert!(e.starts_with(&format!("sensor state value {i} is ")), "{e}");
    }
    s.restore(&state, rng, reading).unwrap();
    s.step([1.0, -1.0, 2.0], H);
    assert!(s.reading().position.iter().all(|p| p.is_finite()));
}
