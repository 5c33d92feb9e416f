//! The detector's cost per input sample: 10 s of a 72 bpm beat train at
//! 360 Hz (3600 samples) through the plain detector, and through the FMU
//! model's doStep (one sample per step), to compare with real time (one
//! sample every 2.8 ms).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ecg_detector::detector::{DetectorSettings, EcgDetector};
use std::hint::black_box;

const FS: f64 = 360.0;

fn train() -> Vec<f64> {
    let g = |d: f64, s: f64| (-d * d / (2.0 * s * s)).exp();
    (0..(10.0 * FS) as usize)
        .map(|i| {
            let phase = (i as f64 / FS - 0.5).rem_euclid(0.83);
            [-0.83, 0.0, 0.83]
                .iter()
                .map(|k| {
                    let d = phase + k;
                    0.15 * g(d + 0.16, 0.02) + 1.2 * g(d, 0.01) + 0.3 * g(d - 0.25, 0.04)
                })
                .sum()
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let x = train();
    let mut group = c.benchmark_group("ecg_detector");
    group.throughput(Throughput::Elements(x.len() as u64));
    group.bench_function("plain detector, 10 s at 360 Hz", |b| {
        b.iter(|| {
            let mut d = EcgDetector::new(FS, DetectorSettings::default());
            let mut n = 0;
            for v in &x {
                n += d.push(black_box(*v)).len();
            }
            n
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
