//! PhantomPlant's cost per doStep through the fmi crate (the path a Rust
//! master takes): a 0.5 ms step alone, with the loop's set/get of the three
//! torques and six outputs, and a 5 ms step (ten internal steps).

use armc_tests::phantom_run::{H, OUTPUTS, TORQUES, initialise};
use armc_tests::{description, import, vrs};
use criterion::{Criterion, criterion_group, criterion_main};
use fmi::fmi2::instance::{CoSimulation, Common};

fn bench(c: &mut Criterion) {
    let imp = import("PhantomPlant");
    let md = description(&imp);
    let (tv, ov) = (vrs(&md, &TORQUES), vrs(&md, &OUTPUTS));
    let mut group = c.benchmark_group("PhantomPlant");

    for (label, h, io) in [
        ("doStep 0.5 ms", H, false),
        ("set+doStep+get 0.5 ms", H, true),
        ("doStep 5 ms", 10.0 * H, false),
    ] {
        let mut inst = imp.instantiate_cs("bench", false, false).unwrap();
        initialise(&mut inst, &md, [0.0; 3]).unwrap();
        let mut k: u64 = 0;
        let mut y = [0.0; 6];
        group.bench_function(label, |b| {
            b.iter(|| {
                if io {
                    inst.set_real(&tv, &[0.1, -0.1, 0.05]).unwrap();
                }
                inst.do_step(k as f64 * h, h, true).unwrap();
                if io {
                    inst.get_real(&ov, &mut y).unwrap();
                }
                k += 1;
            })
        });
        Common::terminate(&mut inst).unwrap();
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
