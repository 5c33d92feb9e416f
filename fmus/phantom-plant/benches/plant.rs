//! The plant's cost per communication step in each mode (plain Rust, no FMI):
//! linear at the internal step, at an odd step (cached hold matrices) and at a
//! new odd step every time (a matrix exponential per call); rigid body at
//! 0.5 ms with and without friction, and a 5 ms step (ten RK4 sub-steps).

use criterion::{Criterion, criterion_group, criterion_main};
use phantom_plant::plant::{ModelKind, Plant, PlantConfig};
use phantom_plant::rigid_body::{RigidBodyConfig, TorqueUnit};
use std::hint::black_box;

fn config(model: ModelKind, friction: f64) -> PlantConfig {
    PlantConfig {
        model,
        internal_step: 0.0005,
        initial_position: [0.0; 3],
        rigid_body: RigidBodyConfig {
            payload: 0.006519,
            friction: [friction; 3],
            gravity: 9.81,
            torque_unit: TorqueUnit::Identified,
        },
        torque_limit: None,
        encoder: false,
    }
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("PhantomPlant model step");
    let cases: [(&str, ModelKind, f64, f64); 6] = [
        ("linear 0.5 ms", ModelKind::Linear, 0.0, 0.0005),
        (
            "linear 0.3 ms (cached hold)",
            ModelKind::Linear,
            0.0,
            0.0003,
        ),
        (
            "linear new odd step each call",
            ModelKind::Linear,
            0.0,
            -1.0,
        ),
        ("rigid body 0.5 ms", ModelKind::RigidBody, 0.0, 0.0005),
        (
            "rigid body 0.5 ms with friction",
            ModelKind::RigidBody,
            10.0,
            0.0005,
        ),
        (
            "rigid body 5 ms (10 sub-steps)",
            ModelKind::RigidBody,
            0.0,
            0.005,
        ),
    ];
    for (label, model, friction, h) in cases {
        let mut p = Plant::new(&config(model, friction)).unwrap();
        let mut k = 0u64;
        g.bench_function(label, |b| {
            b.iter(|| {
                k += 1;
                let t = k as f64 * 1e-3;
                let u = [20.0 * (6.0 * t).sin(), 10.0 * (4.0 * t).cos(), 5.0];
                // A different length every call: 0.3 ms plus k ulps-scale offsets.
                let step = if h > 0.0 {
                    h
                } else {
                    0.0003 + (k % 100_000) as f64 * 1e-12
                };
                p.advance_by(u, black_box(step)).unwrap();
                black_box(p.positions())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
