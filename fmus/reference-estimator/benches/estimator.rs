//! The estimator's cost per control step (one sample taken and the horizon
//! predicted on three axes) at T = 50 and T = 200, per mode.

use criterion::{Criterion, criterion_group, criterion_main};
use reference_estimator::estimator::{EcgInputs, Estimator, Mode, Settings};
use reference_estimator::period::Rhythm;

fn bench(c: &mut Criterion) {
    let fs = 2000.0;
    for mode in [Mode::Constant, Mode::Ecg, Mode::Adaptive] {
        for horizon in [50usize, 200] {
            let mut s = Settings::new(mode, fs);
            s.horizon = horizon;
            let mut e = Estimator::new(s, None).unwrap();
            // Warm up on 4 s of a 2 Hz beat with R peaks every 0.5 s.
            let mut k = 0u64;
            let mut qrs = 0;
            let mut step = |e: &mut Estimator, k: &mut u64| {
                let t = *k as f64 / fs;
                if *k >= 300 && (*k - 300).is_multiple_of(1000) {
                    qrs += 1;
                }
                let ecg = EcgInputs {
                    rhythm: Rhythm {
                        heart_period: 0.5,
                        irregular: false,
                    },
                    confidence: 1.0,
                    qrs_count: qrs,
                    r_peak_time: if qrs > 0 {
                        (qrs - 1) as f64 * 0.5
                    } else {
                        -1.0
                    },
                };
                let x = (2.0 * std::f64::consts::PI * 2.0 * t).sin();
                e.push([x, 0.5 * x, -x], &ecg);
                *k += 1;
            };
            for _ in 0..8000 {
                step(&mut e, &mut k);
            }
            let mut out = vec![0.0; horizon + 1];
            c.bench_function(&format!("reference_estimator/{mode:?} T={horizon}"), |b| {
                b.iter(|| {
                    step(&mut e, &mut k);
                    for i in 0..3 {
                        e.predict_axis(i, None, &mut out);
                    }
                    std::hint::black_box(&out);
                })
            });
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
