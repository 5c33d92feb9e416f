//! A heat map of a grid of numbers as PNG (plotters), like Fig 5.1.

use std::path::Path;

use plotters::prelude::*;

/// Draws `z[i][j]` (rows: `ys`, columns: `xs`) with each cell's value written in it.
pub fn draw(
    out: &Path,
    title: &str,
    ys: &[usize],
    xs: &[usize],
    z: &[Vec<f64>],
) -> Result<(), String> {
    armc_master::plot::register_font().map_err(|e| e.to_string())?;
    let finite: Vec<f64> = z
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let root = BitMapBackend::new(out, (900, 640)).into_drawing_area();
    let e = |e: &dyn std::fmt::Display| format!("{}: {e}", out.display());
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0..xs.len(), 0..ys.len())
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("horizon T (samples ahead)")
        .y_desc("order p")
        .x_label_formatter(&|i| xs.get(*i).map_or(String::new(), |v| v.to_string()))
        .y_label_formatter(&|i| ys.get(*i).map_or(String::new(), |v| v.to_string()))
        .x_labels(xs.len() + 1)
        .y_labels(ys.len() + 1)
        .draw()
        .map_err(|x| e(&x))?;
    for (i, row) in z.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            let u = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
            let color = if v.is_finite() {
                HSLColor(0.66 * (1.0 - u), 0.8, 0.55)
            } else {
                HSLColor(0.0, 0.0, 0.8)
            };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(j, i), (j + 1, i + 1)],
                    color.filled(),
                )))
                .map_err(|x| e(&x))?;
            let text = if v.is_finite() {
                format!("{v:.3}")
            } else {
                "-".into()
            };
            chart
                .draw_series(std::iter::once(Text::new(
                    text,
                    (j, i + 1),
                    ("sans-serif", 14),
                )))
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}
