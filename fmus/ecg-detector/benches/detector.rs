//! The detector's cost per input sample: 10 s of the 72 bpm test beat train
//! at 360 Hz (3600 samples) through the plain detector, to compare with real
//! time (one sample every 2.8 ms).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ecg_detector::detector::{DetectorSettings, EcgDetector};
use ecg_detector::test_signal::beat_train;
use std::hint::black_box;

const FS: f64 = 360.0;

fn bench(c: &mut Criterion) {
    let (x, _) = beat_train(FS, 10.0, 0.83);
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
