//! The generator against Bebek (2008) section 2.2, determinism, the ground
//! truth against the ECG, and replay round trips.

use heart_motion::generator::{Config, Generator};
use heart_motion::stats;

/// 60 s of samples at the data rate, with the R-peak times.
fn sixty_seconds(c: &Config) -> (f64, Vec<heart_motion::generator::Sample>, Vec<f64>) {
    let mut g = Generator::synthetic(c).unwrap();
    let fs = g.sample_rate();
    let n = (60.0 * fs) as usize;
    let samples: Vec<_> = (0..n).map(|j| g.sample(j)).collect();
    let mut r = Vec::new();
    for j in 0..n {
        let t = g.truth(j as f64 / fs).last_r;
        if t >= 0.0 && r.last() != Some(&t) {
            r.push(t);
        }
    }
    (fs, samples, r)
}

/// The section 2.2 table of 60 s generated with `c`.
fn table(c: &Config) -> Vec<stats::Row> {
    let (fs, s, r) = sixty_seconds(c);
    stats::table(
        fs,
        &s.iter().map(|x| x.position).collect::<Vec<_>>(),
        &s.iter().map(|x| x.breathing).collect::<Vec<_>>(),
        &s.iter().map(|x| x.heartbeat).collect::<Vec<_>>(),
        &r,
    )
}

/// Every row of the section 2.2 table within 10 % of its target, with the
/// default parameters over 60 s.
#[test]
fn default_sixty_seconds_match_section_2_2() {
    let rows = table(&Config::default());
    println!("{}", stats::format(&rows));
    for row in &rows {
        assert!(
            (row.ratio() - 1.0).abs() <= 0.10,
            "{}: {} against {}",
            row.name,
            row.measured,
            row.target
        );
    }
}

/// The table holds for other seeds too (the default is not a lucky draw).
#[test]
fn other_seeds_match_section_2_2() {
    for seed in [2, 3, 17, 12345] {
        let rows = table(&Config {
            seed,
            ..Config::default()
        });
        for row in &rows {
            assert!(
                (row.ratio() - 1.0).abs() <= 0.10,
                "seed {seed}: {}: {} against {}",
                row.name,
                row.measured,
                row.target
            );
        }
    }
}
