//! `model-reduction` prints, per PHANToM axis, the split of (B.1)-(B.3), the stable part's
//! modal realisation and Gramians, its Hankel singular values, the reduced
//! 4-state model and its error bound, as JSON (for the scipy comparison in
//! tests/python/test_rhmpc_controller.py); `model-reduction --steps` prints the
//! Markdown table of full and reduced step responses in doc/reduction.md.

use armc_phantom::transfer_function::AXES;
use nalgebra::DMatrix;
use rhmpc_controller::reduction::ReducedAxis;
use rhmpc_controller::state_space::StateSpace;

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

fn model(g: &StateSpace) -> serde_json::Value {
    serde_json::json!({
        "A": rows(&g.a),
        "B": g.b.iter().copied().collect::<Vec<_>>(),
        "C": g.c.iter().copied().collect::<Vec<_>>(),
        "D": g.d,
    })
}

/// Step responses to 1 N·mm, full (B.i) against reduced, in mm.
fn steps(axes: &[ReducedAxis]) {
    let times_ms = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0];
    println!(
        "| t (ms) | axis 1 full | axis 1 reduced | axis 2 full | axis 2 reduced | axis 3 full | axis 3 reduced |"
    );
    println!("|---|---|---|---|---|---|---|");
    for t in times_ms {
        let cells: Vec<String> = axes
            .iter()
            .flat_map(|r| {
                let (f, m) = (r.split.full(), r.model());
                [f.step_response(t * 1e-3), m.step_response(t * 1e-3)]
            })
            .map(|y| format!("{y:.6e}"))
            .collect();
        println!("| {t} | {} |", cells.join(" | "));
    }
}

fn main() {
    let reduced: Vec<ReducedAxis> = AXES
        .iter()
        .enumerate()
        .map(|(i, g)| {
            ReducedAxis::new(g).unwrap_or_else(|e| {
                eprintln!("model-reduction: axis {}: {e}", i + 1);
                std::process::exit(1)
            })
        })
        .collect();
    if std::env::args().nth(1).as_deref() == Some("--steps") {
        steps(&reduced);
        return;
    }
    let mut axes = Vec::new();
    for (i, (g, r)) in AXES.iter().zip(&reduced).enumerate() {
        axes.push(serde_json::json!({
            "axis": i + 1,
            "num": g.num.to_vec(),
            "den": g.den.to_vec(),
            "c0": r.split.c0,
            "c1": r.split.c1,
            "modes_hz_zeta": r.split.modes.iter().map(|(f, z)| vec![*f, *z]).collect::<Vec<_>>(),
            "stable": model(&r.split.stable),
            "P": rows(&r.reduced.gramians.0),
            "Q": rows(&r.reduced.gramians.1),
            "hankel": r.reduced.hankel,
            "bound": r.reduced.bound,
            "reduced_stable": model(&r.reduced.stable),
            "reduced": model(&r.model()),
        }));
    }
    println!("{}", serde_json::Value::Array(axes));
}
