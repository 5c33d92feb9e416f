//! Bar charts (plotters): a histogram of a sample, and groups of bars (ours
//! beside the thesis's figures). Each is titled, labelled and captioned as its
//! [`Figure`] says, and the figure's description is written beside it.

use std::path::Path;

use plotters::prelude::*;

pub use armc_master::plot::{Figure, histogram};
use armc_master::plot::{draw_legend, draw_mesh};

fn fail(out: &Path) -> impl Fn(&dyn std::fmt::Display) -> String + '_ {
    move |e| format!("{}: {e}", out.display())
}

/// Groups of bars: one group per `groups` label, one bar per `fig.legend`
/// entry, `values[g][b]` tall (`None`: no bar, the figure is unknown).
pub fn grouped_bars(
    out: &Path,
    fig: &Figure,
    groups: &[String],
    values: &[Vec<Option<f64>>],
) -> Result<(), String> {
    armc_master::plot::register_font().map_err(|e| e.to_string())?;
    let e = fail(out);
    let bars = fig.legend.len().max(1);
    let top = values
        .iter()
        .flatten()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let height = 420 + 26 * groups.len() as u32;
    let root = BitMapBackend::new(out, (1100, height)).into_drawing_area();
    let area = fig.frame(&root).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(420)
        // Room on the right for the legend.
        .build_cartesian_2d(0.0..top * 1.6, 0.0..groups.len() as f64)
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(groups.len() * 2 + 1)
        .y_label_formatter(&|y| {
            let i = y.floor() as usize;
            if (y - i as f64 - 0.5).abs() < 1e-9 {
                groups
                    .get(groups.len() - 1 - i)
                    .cloned()
                    .unwrap_or_default()
            } else {
                String::new()
            }
        })
        .x_desc(fig.x_label.as_str())
        .y_desc(fig.y_label.as_str())
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(|x| e(&x))?;
    let h = 0.8 / bars as f64;
    for (b, name) in fig.legend.iter().enumerate() {
        let color = Palette99::pick(b).to_rgba();
        chart
            .draw_series(values.iter().enumerate().filter_map(|(g, row)| {
                let v = row.get(b).copied().flatten()?;
                let y0 = (groups.len() - 1 - g) as f64 + 0.1 + b as f64 * h;
                Some(Rectangle::new([(0.0, y0), (v, y0 + h)], color.filled()))
            }))
            .map_err(|x| e(&x))?
            .label(name.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], color.filled()));
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperRight).map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    fig.write_description(out)
}

/// A signal (`fig.legend[0]`) with sets of marks on it (`fig.legend[1..]`:
/// circles, then crosses), e.g. an ECG with the reference beats and the
/// detections.
pub fn signal_with_marks(
    out: &Path,
    fig: &Figure,
    line: &[(f64, f64)],
    marks: &[Vec<(f64, f64)>],
) -> Result<(), String> {
    armc_master::plot::register_font().map_err(|e| e.to_string())?;
    let e = fail(out);
    let (x0, x1) = (
        line.first().map_or(0.0, |p| p.0),
        line.last().map_or(1.0, |p| p.0),
    );
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, y) in line.iter().filter(|p| p.1.is_finite()) {
        lo = lo.min(*y);
        hi = hi.max(*y);
    }
    if !lo.is_finite() || hi <= lo {
        (lo, hi) = (-1.0, 1.0);
    }
    let pad = 0.1 * (hi - lo);
    let root = BitMapBackend::new(out, (1100, 480)).into_drawing_area();
    let area = fig.frame(&root).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1.max(x0 + f64::EPSILON), (lo - pad)..(hi + 4.0 * pad))
        .map_err(|x| e(&x))?;
    draw_mesh(&mut chart, fig).map_err(|x| e(&x))?;
    let name = |i: usize| fig.legend.get(i).cloned().unwrap_or_default();
    let grey = RGBColor(90, 90, 90);
    chart
        .draw_series(LineSeries::new(line.iter().copied(), grey.stroke_width(1)))
        .map_err(|x| e(&x))?
        .label(name(0))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(2)));
    for (k, m) in marks.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let series = chart.draw_series(m.iter().map(|&(x, y)| -> DynElement<_, _> {
            if k == 0 {
                Circle::new((x, y), 7, color.stroke_width(2)).into_dyn()
            } else {
                Cross::new((x, y + pad), 6, color.stroke_width(2)).into_dyn()
            }
        }));
        series
            .map_err(|x| e(&x))?
            .label(name(k + 1))
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, color.filled()));
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperRight).map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    fig.write_description(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig(legend: &[&str]) -> Figure {
        Figure {
            title: "t".into(),
            x_label: "x (mm)".into(),
            y_label: "y".into(),
            legend: legend.iter().map(|s| s.to_string()).collect(),
            caption: "c".into(),
        }
    }

    /// Both draw a PNG and write their description beside it, also with a
    /// missing bar and values at the edge of the last bin.
    #[test]
    fn draws_with_missing_values_and_edges() {
        let dir = std::env::temp_dir().join(format!("armc-charts-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let h = dir.join("h.png");
        histogram(&h, &fig(&[]), &[0.0, 0.5, 1.0, 1.0, f64::NAN], 4).unwrap();
        let b = dir.join("b.png");
        let values = vec![vec![Some(1.0), None], vec![Some(0.5), Some(2.0)]];
        grouped_bars(
            &b,
            &fig(&["ours", "thesis"]),
            &["a".into(), "b".into()],
            &values,
        )
        .unwrap();
        for p in [&h, &b] {
            assert_eq!(&std::fs::read(p).unwrap()[1..4], b"PNG");
            assert!(Figure::description_path(p).is_file());
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
