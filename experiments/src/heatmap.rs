//! A heat map of a grid of numbers as PNG (plotters), like Fig 5.1.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

pub use armc_master::plot::Figure;

/// The axis value of a cell's centre.
fn label(v: &SegmentValue<usize>, values: &[usize]) -> String {
    match v {
        SegmentValue::CenterOf(i) => values.get(*i).map_or(String::new(), |v| v.to_string()),
        _ => String::new(),
    }
}

/// Draws `z[i][j]` (rows: `ys`, columns: `xs`) with each cell's value written
/// in it, titled, labelled and captioned as `fig` says (its legend is empty:
/// the cells carry their values), and writes `fig` beside it.
pub fn draw(
    out: &Path,
    fig: &Figure,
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
    let area = fig.frame(&root).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(
            // A segmented range a..b has the segments a..=b: one per cell.
            (0..xs.len().saturating_sub(1)).into_segmented(),
            (0..ys.len().saturating_sub(1)).into_segmented(),
        )
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(fig.x_label.as_str())
        .y_desc(fig.y_label.as_str())
        .x_label_formatter(&|v| label(v, xs))
        .y_label_formatter(&|v| label(v, ys))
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
                    [
                        (SegmentValue::Exact(j), SegmentValue::Exact(i)),
                        (SegmentValue::Exact(j + 1), SegmentValue::Exact(i + 1)),
                    ],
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
                    (SegmentValue::CenterOf(j), SegmentValue::CenterOf(i)),
                    ("sans-serif", 14)
                        .into_font()
                        .into_text_style(&root)
                        .pos(Pos::new(HPos::Center, VPos::Center)),
                )))
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))?;
    fig.write_description(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn draws_a_png_with_a_missing_cell() {
        let dir = std::env::temp_dir().join(format!("armc-heatmap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("h.png");
        let z = vec![vec![1.0, 2.0, f64::NAN], vec![0.5, 1.5, 2.5]];
        let fig = super::Figure {
            title: "test".into(),
            x_label: "horizon T (samples ahead)".into(),
            y_label: "order p".into(),
            legend: vec![],
            caption: "a test grid".into(),
        };
        super::draw(&out, &fig, &[2, 3], &[10, 20, 30], &z).unwrap();
        let bytes = std::fs::read(&out).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        std::fs::remove_dir_all(&dir).ok();
    }
}
