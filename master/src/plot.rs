//! `armc plot`: time series of a results.csv as PNG or SVG (plotters). Text
//! needs a TrueType font: `$ARMC_FONT`, or DejaVu Sans (Debian's
//! fonts-dejavu-core).

use std::path::Path;

use plotters::prelude::*;

use crate::error::MasterError;

const FONTS: [&str; 2] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

/// Registers the TrueType font plot text is drawn with (see the module doc).
pub fn register_font() -> Result<(), MasterError> {
    let path = std::env::var("ARMC_FONT")
        .ok()
        .or_else(|| {
            FONTS
                .iter()
                .find(|p| Path::new(p).is_file())
                .map(|p| p.to_string())
        })
        .ok_or_else(|| {
            MasterError::system(
                "no font for plot text: install fonts-dejavu-core or set ARMC_FONT to a .ttf file",
            )
        })?;
    let bytes = std::fs::read(&path).map_err(|e| MasterError::system(format!("{path}: {e}")))?;
    plotters::style::register_font(
        "sans-serif",
        FontStyle::Normal,
        Box::leak(bytes.into_boxed_slice()),
    )
    .map_err(|_| MasterError::system(format!("{path} is not a usable TrueType font")))
}

/// The time column and the named columns of a results file: CSV, or Parquet
/// where the name ends in `.parquet`.
pub fn read_columns(
    path: &Path,
    vars: &[String],
) -> Result<(Vec<f64>, Vec<Vec<f64>>), MasterError> {
    let mut names = vec!["time".to_string()];
    names.extend(vars.iter().cloned());
    let mut cols = read_named(path, &names)?;
    let t = cols.remove(0);
    Ok((t, cols))
}

/// The named columns of a results file (CSV, or Parquet where the name ends
/// in `.parquet`), in the order named.
pub fn read_named(path: &Path, names: &[String]) -> Result<Vec<Vec<f64>>, MasterError> {
    if path.extension().is_some_and(|e| e == "parquet") {
        let fail = |e: String| MasterError::system(format!("{}: {e}", path.display()));
        let (header, columns) = crate::parquet_results::read_all(path).map_err(fail)?;
        return names
            .iter()
            .map(|name| {
                let i = header.iter().position(|n| n == name).ok_or_else(|| {
                    fail(format!(
                        "no column '{name}' (columns: {})",
                        header.join(", ")
                    ))
                })?;
                Ok(columns[i].clone())
            })
            .collect();
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let index = |name: &str| {
        header.iter().position(|h| *h == name).ok_or_else(|| {
            MasterError::system(format!(
                "{}: no column '{name}' (columns: {})",
                path.display(),
                header.join(", ")
            ))
        })
    };
    let cols: Vec<usize> = names.iter().map(|v| index(v)).collect::<Result<_, _>>()?;
    let mut ys = vec![Vec::new(); cols.len()];
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        for (y, &i) in ys.iter_mut().zip(&cols) {
            y.push(
                f.get(i)
                    .and_then(|s| s.parse::<f64>().ok())
                    .ok_or_else(|| {
                        MasterError::system(format!(
                            "{}: line {}: column {} is not a number",
                            path.display(),
                            n + 2,
                            header[i]
                        ))
                    })?,
            );
        }
    }
    Ok(ys)
}

/// What a figure shows, in words. It is drawn into the figure (title above,
/// axis labels, legend, caption below) and written beside it as
/// `<figure>.json` ([`Figure::write_description`]), so that readers and
/// tests find the texts without reading pixels.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Figure {
    /// The title: what is plotted, for which case and seed.
    pub title: String,
    /// The x axis label, with its unit.
    pub x_label: String,
    /// The y axis label, with its unit.
    pub y_label: String,
    /// One entry per line drawn (empty for a figure of one kind of mark).
    pub legend: Vec<String>,
    /// The caption: where the data come from.
    pub caption: String,
}

impl Figure {
    /// The description's path beside the figure `out`: `fig.png` → `fig.json`.
    pub fn description_path(out: &Path) -> std::path::PathBuf {
        out.with_extension("json")
    }

    /// Writes the description beside the figure `out`.
    pub fn write_description(&self, out: &Path) -> Result<(), String> {
        let path = Self::description_path(out);
        let json = serde_json::to_string_pretty(self).map_err(|e| e.to_string())?;
        std::fs::write(&path, json + "\n").map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Draws the title and the caption on `root` and returns the area
    /// between them, for the chart.
    pub fn frame<'a, DB: DrawingBackend + 'a>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<DrawingArea<DB, plotters::coord::Shift>, String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (_, h) = root.dim_in_pixel();
        let (upper, lower) = root.split_vertically(h.saturating_sub(28));
        if !self.caption.is_empty() {
            lower
                .draw(&Text::new(
                    self.caption.as_str(),
                    (15, 6),
                    ("sans-serif", 13).into_font().color(&BLACK.mix(0.75)),
                ))
                .map_err(|e| e.to_string())?;
        }
        let area = upper
            .titled(self.title.as_str(), ("sans-serif", 20))
            .map_err(|e| e.to_string())?;
        Ok(area)
    }
}

/// What `armc plot` draws, beyond the columns: the x column and the texts.
#[derive(Clone, Debug, Default)]
pub struct PlotOptions {
    /// The column on the x axis (default `time`).
    pub x: Option<String>,
    /// The title (default: the columns and the results file).
    pub title: Option<String>,
    /// The x axis label (default `time (s)`, or the x column's name).
    pub x_label: Option<String>,
    /// The y axis label (default: the columns' names).
    pub y_label: Option<String>,
    /// The caption (default: the results file).
    pub caption: Option<String>,
}

/// The units of the signals of `results` that declare one, from the
/// `summary.json` that `armc run` writes beside it (empty without one).
pub fn units_beside(results: &Path) -> std::collections::BTreeMap<String, String> {
    #[derive(serde::Deserialize)]
    struct Units {
        #[serde(default)]
        units: std::collections::BTreeMap<String, String>,
    }
    results
        .parent()
        .map(|d| d.join("summary.json"))
        .and_then(|p| std::fs::read_to_string(p).ok())
        .and_then(|s| serde_json::from_str::<Units>(&s).ok())
        .map(|u| u.units)
        .unwrap_or_default()
}

impl PlotOptions {
    /// The figure these options describe for `vars` of `results`: the
    /// units of `summary.json` beside it, where the run declared them, in
    /// the legend and the y label.
    pub fn figure(&self, results: &Path, vars: &[String]) -> Figure {
        let units = units_beside(results);
        let with_unit = |v: &String| match units.get(v) {
            Some(u) => format!("{v} ({u})"),
            None => v.clone(),
        };
        let x = self.x.clone().unwrap_or_else(|| "time".to_string());
        Figure {
            title: self.title.clone().unwrap_or_else(|| {
                format!(
                    "{} against {x}",
                    if vars.len() == 1 {
                        vars[0].clone()
                    } else {
                        vars.join(", ")
                    }
                )
            }),
            x_label: self.x_label.clone().unwrap_or_else(|| {
                if x == "time" {
                    "time (s)".to_string()
                } else {
                    x.clone()
                }
            }),
            y_label: self
                .y_label
                .clone()
                .unwrap_or_else(|| vars.iter().map(with_unit).collect::<Vec<_>>().join(", ")),
            legend: vars.iter().map(with_unit).collect(),
            caption: self
                .caption
                .clone()
                .unwrap_or_else(|| format!("from {}", results.display())),
        }
    }
}

/// A chart with `f64` axes, as the project's figures draw them.
pub type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    plotters::coord::cartesian::Cartesian2d<
        plotters::coord::types::RangedCoordf64,
        plotters::coord::types::RangedCoordf64,
    >,
>;

/// Draws the mesh of `chart` with the figure's axis labels.
pub fn draw_mesh<DB: DrawingBackend>(chart: &mut Chart<'_, DB>, fig: &Figure) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_mesh()
        .x_desc(fig.x_label.as_str())
        .y_desc(fig.y_label.as_str())
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| e.to_string())
}

/// Draws the legend of the labelled series of `chart` at `at`.
pub fn draw_legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    at: SeriesLabelPosition,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(at)
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| e.to_string())
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    t: &[f64],
    ys: &[Vec<f64>],
    fig: &Figure,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let area = fig.frame(&root)?;
    let (t0, t1) = (
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(1.0),
    );
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in ys.iter().flatten().filter(|v| v.is_finite()) {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    if !lo.is_finite() {
        (lo, hi) = (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t1.max(t0 + f64::EPSILON), (lo - pad)..(hi + pad))
        .map_err(|e| e.to_string())?;
    draw_mesh(&mut chart, fig)?;
    for (k, (y, name)) in ys.iter().zip(&fig.legend).enumerate() {
        let color = Palette99::pick(k).to_rgba();
        chart
            .draw_series(LineSeries::new(
                t.iter().copied().zip(y.iter().copied()),
                color.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label(name.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    draw_legend(&mut chart, SeriesLabelPosition::MiddleRight)?;
    root.present().map_err(|e| e.to_string())
}

/// Plots `vars` of `results` over time into `out` (`.png` or `.svg`), with
/// the default texts of [`PlotOptions`].
pub fn plot(results: &Path, vars: &[String], out: &Path) -> Result<Figure, MasterError> {
    plot_with(results, vars, &PlotOptions::default(), out)
}

/// Plots `vars` of `results` against `opts.x` (default time) into `out`
/// (`.png` or `.svg`) with the texts of `opts`, writes the figure's
/// description beside it ([`Figure`]) and returns it.
pub fn plot_with(
    results: &Path,
    vars: &[String],
    opts: &PlotOptions,
    out: &Path,
) -> Result<Figure, MasterError> {
    if vars.is_empty() {
        return Err(MasterError::system("--vars names no column"));
    }
    let fig = opts.figure(results, vars);
    plot_figure(results, vars, opts.x.as_deref(), &fig, out)?;
    Ok(fig)
}

/// Plots `vars` of `results` against the column `x` (default time) into
/// `out` (`.png` or `.svg`) as `fig` describes (its legend names the lines),
/// and writes the description beside it.
pub fn plot_figure(
    results: &Path,
    vars: &[String],
    x: Option<&str>,
    fig: &Figure,
    out: &Path,
) -> Result<(), MasterError> {
    let (t, ys) = match x {
        None | Some("time") => read_columns(results, vars)?,
        Some(x) => {
            let mut cols = vec![x.to_string()];
            cols.extend(vars.iter().cloned());
            let mut ys = read_named(results, &cols)?;
            let t = ys.remove(0);
            (t, ys)
        }
    };
    register_font()?;
    let size = (1000, 600);
    let r = match out.extension().and_then(|e| e.to_str()) {
        Some("png") => draw(
            BitMapBackend::new(out, size).into_drawing_area(),
            &t,
            &ys,
            fig,
        ),
        Some("svg") => draw(SVGBackend::new(out, size).into_drawing_area(), &t, &ys, fig),
        _ => {
            return Err(MasterError::system(format!(
                "{}: the output must end in .png or .svg",
                out.display()
            )));
        }
    };
    r.and_then(|()| fig.write_description(out))
        .map_err(|e| MasterError::system(format!("{}: {e}", out.display())))
}

/// The histogram of `values` in `bins` equal bins from 0 to their maximum,
/// as a fraction of the samples per bin; `fig.legend` is empty (one kind of bar).
pub fn histogram(out: &Path, fig: &Figure, values: &[f64], bins: usize) -> Result<(), String> {
    register_font().map_err(|e| e.to_string())?;
    let e = |x: &dyn std::fmt::Display| format!("{}: {x}", out.display());
    let hi = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let width = hi / bins as f64;
    let mut counts = vec![0usize; bins];
    for v in values.iter().filter(|v| v.is_finite()) {
        counts[((v / width) as usize).min(bins - 1)] += 1;
    }
    let n = values.len().max(1) as f64;
    let top = counts.iter().copied().max().unwrap_or(0) as f64 / n;
    let root = BitMapBackend::new(out, (900, 520)).into_drawing_area();
    let area = fig.frame(&root).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..hi, 0.0..(top * 1.1).max(f64::MIN_POSITIVE))
        .map_err(|x| e(&x))?;
    draw_mesh(&mut chart, fig).map_err(|x| e(&x))?;
    chart
        .draw_series(counts.iter().enumerate().map(|(i, &c)| {
            let x0 = i as f64 * width;
            Rectangle::new(
                [(x0, 0.0), (x0 + width, c as f64 / n)],
                RGBColor(60, 110, 180).filled(),
            )
        }))
        .map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    fig.write_description(out)
}
