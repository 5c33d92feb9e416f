//! Prints the Table 6.1 and resolution comparisons (target, model, ratio) for
//! both designs with the fitted geometry (`whisker_sensor::design`).

use whisker_sensor::bridge::Daq;
use whisker_sensor::design::{DAQ_RANGE, RESOLUTION_6_3, TABLE_6_1, design};

fn main() {
    println!("Table 6.1, mathematical model (geometry fitted to it):");
    println!(
        "{:<14} {:>8} {:>12} {:>12} {:>7} {:>10} {:>10} {:>7}",
        "flexure", "tip mm", "strain tgt", "strain mdl", "ratio", "force tgt", "force mdl", "ratio"
    );
    for row in TABLE_6_1 {
        let d = design(i32::from(row.design)).expect("design");
        let f = d.flexures[row.flexure];
        let eps = f.strain(row.displacement, 0.0).expect("in reach");
        let force = f.force(eps, d.youngs_modulus);
        println!(
            "{:<14} {:>8.1} {:>12.3e} {:>12.3e} {:>7.3} {:>8.1}mN {:>8.1}mN {:>7.3}",
            row.label,
            row.displacement,
            row.strain,
            eps,
            eps / row.strain,
            row.force * 1e3,
            force * 1e3,
            force / row.force
        );
    }
    let daq = Daq {
        bits: 12,
        range: DAQ_RANGE,
    };
    println!(
        "\nIdeal resolution (6.3), 12-bit DAQ at ±{DAQ_RANGE} V (the range the figures imply: in-sample):"
    );
    println!(
        "{:<10} {:>5} {:>10} {:>10} {:>7}",
        "design", "axis", "target um", "model um", "ratio"
    );
    for n in [1, 2] {
        let d = design(n).expect("design");
        for (axis, target) in ["x", "y", "z"].iter().zip(RESOLUTION_6_3[(n - 1) as usize]) {
            let model = match *axis {
                "x" => d.lateral_resolution(0, daq.lsb()),
                "y" => d.lateral_resolution(1, daq.lsb()),
                _ => d.transducer_resolution,
            };
            println!(
                "{:<10} {:>5} {:>10.2} {:>10.2} {:>7.3}",
                n,
                axis,
                target * 1e3,
                model * 1e3,
                model / target
            );
        }
    }
}
