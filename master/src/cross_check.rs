//! The FMI Cross-Check (modelica/fmi-cross-check, rules version 4.1) as an
//! importing tool takes part in it: its option files (`_ref.opt`), its CSV
//! files (`_in.csv`, `_ref.csv`), its comparison (the tube rule fmpy's
//! `fmpy.cross_check.validate_result` implements), and `armc cross-check
//! DIR`, which runs every FMI 2.0 Co-Simulation linux64 model of a
//! cross-check tree and writes the results tree of section 9.2 with a
//! summary table.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::error::MasterError;
use crate::file_inputs;
use crate::simulation::{Assignment, RunOptions};

fn err(path: &Path, m: impl Into<String>) -> MasterError {
    MasterError::system(format!("{}: {}", path.display(), m.into()))
}

/// A `{Model}_ref.opt`: how the reference was computed and how to run.
#[derive(Clone, Debug, PartialEq)]
pub struct RefOptions {
    /// `StartTime` (s).
    pub start_time: f64,
    /// `StopTime` (s).
    pub stop_time: f64,
    /// `StepSize` (s); 0 means a variable-step solver made the reference.
    pub step_size: f64,
    /// `RelTol`.
    pub rel_tol: f64,
    /// `OutputIntervalLength` (s), where given.
    pub output_interval: Option<f64>,
}

/// Reads a `_ref.opt`: `Name, value` lines; StartTime, StopTime, StepSize
/// and RelTol required (the rules' 9.1.4), StartTime < StopTime, 0 <=
/// StepSize <= StopTime - StartTime (as fmpy's `read_ref_opt_file` checks).
pub fn read_ref_opt(path: &Path) -> Result<RefOptions, MasterError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
    let mut found = std::collections::BTreeMap::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split("//").next().unwrap_or("");
        let Some((key, value)) = line.split_once(',') else {
            continue;
        };
        let (key, value) = (key.trim(), value.trim());
        if matches!(
            key,
            "StartTime" | "StopTime" | "StepSize" | "RelTol" | "AbsTol" | "OutputIntervalLength"
        ) {
            let v = value
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    err(
                        path,
                        format!("line {}: {key} '{value}' is not a finite number", n + 1),
                    )
                })?;
            found.insert(key, v);
        }
    }
    let get = |k: &str| {
        found.get(k).copied().ok_or_else(|| {
            err(
                path,
                format!("no {k} (StartTime, StopTime, StepSize and RelTol are required)"),
            )
        })
    };
    let o = RefOptions {
        start_time: get("StartTime")?,
        stop_time: get("StopTime")?,
        step_size: get("StepSize")?,
        rel_tol: get("RelTol")?,
        output_interval: found.get("OutputIntervalLength").copied(),
    };
    if o.start_time >= o.stop_time {
        return Err(err(
            path,
            format!(
                "StartTime {} is not before StopTime {}",
                o.start_time, o.stop_time
            ),
        ));
    }
    if o.step_size < 0.0 || o.step_size > o.stop_time - o.start_time {
        return Err(err(
            path,
            format!(
                "StepSize {} is not within 0 .. StopTime - StartTime",
                o.step_size
            ),
        ));
    }
    Ok(o)
}

impl RefOptions {
    /// The run's start, stop and tolerance, and its step where the file
    /// gives one (a StepSize of 0 leaves the step to the system or `--step`).
    pub fn apply(&self, o: &mut RunOptions) {
        o.start_time = Some(self.start_time);
        o.stop_time = Some(self.stop_time);
        o.tolerance = Some(self.rel_tol);
        if self.step_size > 0.0 {
            o.step = Some(self.step_size);
        }
    }
}

/// A CSV file of the cross-check: a time column first, then one column per
/// variable, all numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The column names after `time`, unquoted.
    pub names: Vec<String>,
    /// The first column.
    pub time: Vec<f64>,
    /// One vector per name.
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// The column named `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

/// Reads a cross-check CSV file (names quoted or not; time non-decreasing).
pub fn read_table(path: &Path) -> Result<Table, MasterError> {
    let names = file_inputs::csv_columns(path)?;
    let mut columns = Vec::new();
    let mut time = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let s = file_inputs::read_csv(path, name, file_inputs::Interpolation::Hold)?;
        if i == 0 {
            time = s.times;
        }
        columns.push(s.values);
    }
    if names.is_empty() {
        return Err(err(path, "no column besides time"));
    }
    Ok(Table {
        names,
        time,
        columns,
    })
}

/// Writes `t` as the rules' Appendix B asks: names quoted, numbers as C
/// floating-point literals (the shortest that reads back to the same bits).
pub fn write_table(path: &Path, t: &Table) -> Result<(), MasterError> {
    let mut s = String::from("\"time\"");
    for n in &t.names {
        let _ = write!(s, ",\"{}\"", n.replace('"', "\"\""));
    }
    s.push('\n');
    for (r, time) in t.time.iter().enumerate() {
        let _ = write!(s, "{time:?}");
        for c in &t.columns {
            let _ = write!(s, ",{:?}", c[r]);
        }
        s.push('\n');
    }
    std::fs::write(path, s).map_err(|e| err(path, e.to_string()))
}

/// `x` sampled at `at` by linear interpolation in (`xp`, `fp`), held
/// constant outside it (numpy's `interp`). `xp` strictly increasing.
fn interp(at: f64, xp: &[f64], fp: &[f64]) -> f64 {
    let k = xp.partition_point(|x| *x <= at);
    if k == 0 {
        return fp[0];
    }
    if k == xp.len() {
        return fp[fp.len() - 1];
    }
    let (x0, x1) = (xp[k - 1], xp[k]);
    fp[k - 1] + (at - x0) / (x1 - x0) * (fp[k] - fp[k - 1])
}

/// scipy.ndimage's `minimum_filter1d` / `maximum_filter1d` of size `size`
/// (odd, centred), `mode='reflect'` (d c b a | a b c d | d c b a).
fn extreme_filter(y: &[f64], size: usize, max: bool) -> Vec<f64> {
    let n = y.len() as isize;
    let half = (size / 2) as isize;
    let at = |i: isize| -> f64 {
        let mut i = i;
        // Reflect about the edges, the edge sample repeated.
        loop {
            if i < 0 {
                i = -i - 1;
            } else if i >= n {
                i = 2 * n - i - 1;
            } else {
                return y[i as usize];
            }
        }
    };
    (0..n)
        .map(|i| {
            let w = (i - half..=i + half).map(at);
            if max {
                w.fold(f64::NEG_INFINITY, f64::max)
            } else {
                w.fold(f64::INFINITY, f64::min)
            }
        })
        .collect()
}

/// The share of `y`'s samples (at `t`) outside the band around the reference
/// (`t_ref`, `y_ref`) between `t_start` and `t_stop`: fmpy's
/// `validate_signal` (1000 band samples, 21 samples wide, 10 % of the
/// reference's range high; half a unit, or 10 % of the value, for a
/// constant one).
pub fn outlier_share(
    t: &[f64],
    y: &[f64],
    t_ref: &[f64],
    y_ref: &[f64],
    t_start: f64,
    t_stop: f64,
) -> f64 {
    const NUM: usize = 1000;
    const DX: usize = 21;
    const DY: f64 = 0.1;
    // The duplicate times of the reference dropped (the first kept).
    let (mut xp, mut fp) = (Vec::new(), Vec::new());
    for (i, (x, f)) in t_ref.iter().zip(y_ref).enumerate() {
        if i == 0 || *x > t_ref[i - 1] {
            xp.push(*x);
            fp.push(*f);
        }
    }
    let t_band: Vec<f64> = (0..NUM)
        .map(|i| t_start + (t_stop - t_start) * i as f64 / (NUM - 1) as f64)
        .collect();
    let y_band: Vec<f64> = t_band.iter().map(|x| interp(*x, &xp, &fp)).collect();
    let lo = y_band.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = y_band.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let w = if lo == hi {
        if lo == 0.0 { 0.5 } else { lo.abs() * DY }
    } else {
        (hi - lo) * DY
    };
    let y_min: Vec<f64> = extreme_filter(&y_band, DX, false)
        .into_iter()
        .map(|v| v - w)
        .collect();
    let y_max: Vec<f64> = extreme_filter(&y_band, DX, true)
        .into_iter()
        .map(|v| v + w)
        .collect();
    let out = t
        .iter()
        .zip(y)
        .filter(|(x, v)| {
            let (a, b) = (interp(**x, &t_band, &y_min), interp(**x, &t_band, &y_max));
            (**v < a || **v > b) && **x >= t_start && **x <= t_stop
        })
        .count();
    out as f64 / t.len() as f64
}

/// fmpy's `fmpy.cross_check.validate_result`: `None` when `result` passes
/// against `reference`, else why not (at least two samples, start and stop
/// covered, every reference signal present, at most 10 % of each signal's
/// samples outside its band).
pub fn validate(result: &Table, reference: &Table, t_start: f64, t_stop: f64) -> Option<String> {
    if result.time.len() < 2 {
        return Some("The result must have at least two samples".into());
    }
    if result.time[0] > t_start {
        return Some(format!(
            "The result starts at {} after the start time ({t_start} s)",
            result.time[0]
        ));
    }
    if result.time[result.time.len() - 1] < t_stop {
        return Some(format!(
            "The result ends at {} s before the stop time ({t_stop} s)",
            result.time[result.time.len() - 1]
        ));
    }
    if let Some(n) = reference.names.iter().find(|n| result.column(n).is_none()) {
        return Some(format!("Variable \"{n}\" is missing"));
    }
    for (name, y) in result.names.iter().zip(&result.columns) {
        let Some(y_ref) = reference.column(name) else {
            continue;
        };
        let share = outlier_share(&result.time, y, &reference.time, y_ref, t_start, t_stop);
        if share > 0.1 {
            return Some(format!(
                "More than 10% of the samples outside epsilon band for variable \"{name}\" ({:.1} %)",
                100.0 * share
            ));
        }
    }
    None
}

/// The verdict on one model, as the rules' 9.2.3 names them.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Ran, and its result lies in the reference's band.
    Passed,
    /// Ran, and its result does not: why.
    Failed(String),
    /// Could not be run: why.
    Rejected(String),
}

impl Verdict {
    /// `passed`, `failed` or `rejected`: the file the rules ask for.
    pub fn name(&self) -> &'static str {
        match self {
            Verdict::Passed => "passed",
            Verdict::Failed(_) => "failed",
            Verdict::Rejected(_) => "rejected",
        }
    }

    /// Why, where not passed.
    pub fn reason(&self) -> &str {
        match self {
            Verdict::Passed => "",
            Verdict::Failed(r) | Verdict::Rejected(r) => r,
        }
    }
}

/// One model of a cross-check tree and what became of it.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelRun {
    /// The exporting tool.
    pub tool: String,
    /// Its version.
    pub tool_version: String,
    /// The model.
    pub model: String,
    /// The verdict.
    pub verdict: Verdict,
    /// Where its results are.
    pub result_dir: PathBuf,
}

fn sorted_dirs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    v.sort();
    v
}

fn name_of(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// This importer's name and version in the results tree.
pub const IMPORTER: &str = "armc";

/// Runs one model directory (`{Model}.fmu`, `_ref.opt`, `_ref.csv`, optional
/// `_in.csv`) into `out`; returns the verdict.
fn run_model(dir: &Path, model: &str, out: &Path) -> Verdict {
    let file = |suffix: &str| dir.join(format!("{model}{suffix}"));
    let fmu = file(".fmu");
    if dir.join("notCompliantWithLatestRules").exists() {
        return Verdict::Rejected("marked notCompliantWithLatestRules by its exporter".into());
    }
    if !fmu.is_file() {
        return Verdict::Rejected(format!("no {model}.fmu"));
    }
    let opts = match read_ref_opt(&file("_ref.opt")) {
        Ok(o) => o,
        Err(e) => return Verdict::Rejected(e.to_string()),
    };
    let reference = match read_table(&file("_ref.csv")) {
        Ok(t) => t,
        Err(e) => return Verdict::Rejected(e.to_string()),
    };
    let system = match crate::ssp::single_fmu(&fmu) {
        Ok(s) => s,
        Err(e) => return Verdict::Rejected(e.to_string()),
    };
    let comp = system.components[0].name.clone();
    let mut run = RunOptions::new(out.join("run"));
    opts.apply(&mut run);
    if run.step.is_none() {
        // A variable-step reference: the FMU's own step, else 1/500 of the span.
        run.step = Some(
            system
                .step
                .unwrap_or((opts.stop_time - opts.start_time) / 500.0),
        );
    }
    let input = file("_in.csv");
    if input.is_file() {
        let names = match file_inputs::csv_columns(&input) {
            Ok(n) => n,
            Err(e) => return Verdict::Rejected(e.to_string()),
        };
        // Continuous signals linearly interpolated (the rules' 9.1.4),
        // others held.
        let md = match crate::ssp::read_description(&fmu) {
            Ok(m) => m,
            Err(e) => return Verdict::Rejected(e.to_string()),
        };
        for n in names {
            let continuous = md.variables.iter().find(|v| v.name == n).is_some_and(|v| {
                v.variability == armc_fmi2::Variability::Continuous
                    && v.var_type == armc_fmi2_xml::VarType::Real
            });
            let how = if continuous { "linear" } else { "hold" };
            run.inputs.push(Assignment {
                component: comp.clone(),
                variable: n.clone(),
                value: format!("{}#{n},{how}", input.display()),
            });
        }
    }
    run.record = Some(
        reference
            .names
            .iter()
            .map(|n| format!("{comp}.{n}"))
            .collect(),
    );
    let outcome = crate::run(&system, &run);
    if let Some(e) = outcome.error {
        return Verdict::Rejected(format!("the run failed: {e}"));
    }
    let ours = match read_table(&out.join("run").join("results.csv")) {
        Ok(t) => t,
        Err(e) => return Verdict::Rejected(e.to_string()),
    };
    let prefix = format!("{comp}.");
    let result = Table {
        names: ours
            .names
            .iter()
            .map(|n| n.strip_prefix(&prefix).unwrap_or(n).to_owned())
            .collect(),
        ..ours
    };
    if let Err(e) = write_table(&out.join(format!("{model}_out.csv")), &result) {
        return Verdict::Rejected(e.to_string());
    }
    let _ = std::fs::remove_dir_all(out.join("run"));
    match validate(&result, &reference, opts.start_time, opts.stop_time) {
        None => Verdict::Passed,
        Some(why) => Verdict::Failed(why),
    }
}

/// Runs every FMI 2.0 CS linux64 model of the cross-check tree `root`
/// (holding `fmus/2.0/cs/linux64/{Tool}/{Version}/{Model}/`, or that `fmus/`
/// itself) and writes, under `out`, the results tree
/// `results/2.0/cs/linux64/armc/{version}/{Tool}/{Version}/{Model}/` (a
/// `passed`, `failed` or `rejected` file with the reason, `{Model}_out.csv`,
/// `README.md`) and `summary.md`.
pub fn run_tree(root: &Path, out: &Path) -> Result<Vec<ModelRun>, MasterError> {
    let fmus = if root.join("fmus").is_dir() {
        root.join("fmus")
    } else {
        root.to_owned()
    };
    let platform = fmus.join("2.0").join("cs").join("linux64");
    if !platform.is_dir() {
        return Err(err(
            root,
            "no fmus/2.0/cs/linux64/ (the FMI 2.0 Co-Simulation linux64 models of a cross-check tree)",
        ));
    }
    let results = out
        .join("results")
        .join("2.0")
        .join("cs")
        .join("linux64")
        .join(IMPORTER)
        .join(env!("CARGO_PKG_VERSION"));
    let mut runs = Vec::new();
    for tool in sorted_dirs(&platform) {
        for version in sorted_dirs(&tool) {
            for model_dir in sorted_dirs(&version) {
                let model = name_of(&model_dir);
                let dir = results
                    .join(name_of(&tool))
                    .join(name_of(&version))
                    .join(&model);
                std::fs::create_dir_all(&dir).map_err(|e| err(&dir, e.to_string()))?;
                for stale in ["passed", "failed", "rejected"] {
                    let _ = std::fs::remove_file(dir.join(stale));
                }
                let verdict = run_model(&model_dir, &model, &dir);
                std::fs::write(dir.join(verdict.name()), format!("{}\n", verdict.reason()))
                    .map_err(|e| err(&dir, e.to_string()))?;
                let readme = format!(
                    "# {model} from {} {}, imported by armc {}\n\nRun as `armc cross-check`: \
                     `armc run {model}.fmu --options {model}_ref.opt{}` recording the reference's \
                     variables, compared with `{model}_ref.csv` by the tube rule of \
                     `fmpy.cross_check.validate_result`.\n\nVerdict: **{}**{}\n",
                    name_of(&tool),
                    name_of(&version),
                    env!("CARGO_PKG_VERSION"),
                    if model_dir.join(format!("{model}_in.csv")).is_file() {
                        format!(" --input {model}_in.csv")
                    } else {
                        String::new()
                    },
                    verdict.name(),
                    if verdict.reason().is_empty() {
                        String::new()
                    } else {
                        format!(": {}", verdict.reason())
                    }
                );
                std::fs::write(dir.join("README.md"), readme)
                    .map_err(|e| err(&dir, e.to_string()))?;
                runs.push(ModelRun {
                    tool: name_of(&tool),
                    tool_version: name_of(&version),
                    model,
                    verdict,
                    result_dir: dir,
                });
            }
        }
    }
    std::fs::write(out.join("summary.md"), summary_table(&runs))
        .map_err(|e| err(out, e.to_string()))?;
    Ok(runs)
}

/// The summary table: one row per model, with the counts.
pub fn summary_table(runs: &[ModelRun]) -> String {
    let count = |v: &str| runs.iter().filter(|r| r.verdict.name() == v).count();
    let mut s = format!(
        "# FMI Cross-Check, imported by armc {}\n\n{} models: {} passed, {} failed, {} rejected\n\n\
         | tool | version | model | verdict | reason |\n|---|---|---|---|---|\n",
        env!("CARGO_PKG_VERSION"),
        runs.len(),
        count("passed"),
        count("failed"),
        count("rejected")
    );
    for r in runs {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} |",
            r.tool,
            r.tool_version,
            r.model,
            r.verdict.name(),
            r.verdict.reason().replace('|', "\\|").replace('\n', " ")
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ref_opt_files_are_read_and_checked() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("m_ref.opt");
        std::fs::write(
            &p,
            "StartTime, 0.0\nStopTime, 2.0\nStepSize, 0.01   // in seconds\nRelTol, 1e-4\n",
        )
        .unwrap();
        let o = read_ref_opt(&p).unwrap();
        assert_eq!(
            (o.start_time, o.stop_time, o.step_size, o.rel_tol),
            (0.0, 2.0, 0.01, 1e-4)
        );
        std::fs::write(&p, "StartTime, 0.0\nStopTime, 2.0\nStepSize, 0.01\n").unwrap();
        assert!(
            read_ref_opt(&p)
                .unwrap_err()
                .to_string()
                .contains("no RelTol")
        );
        std::fs::write(&p, "StartTime, 3\nStopTime, 2\nStepSize, 0\nRelTol, 0\n").unwrap();
        assert!(
            read_ref_opt(&p)
                .unwrap_err()
                .to_string()
                .contains("not before")
        );
        std::fs::write(&p, "StartTime, 0\nStopTime, 2\nStepSize, x\nRelTol, 0\n").unwrap();
        assert!(
            read_ref_opt(&p)
                .unwrap_err()
                .to_string()
                .contains("line 3: StepSize 'x'")
        );
    }

    /// The filters against scipy.ndimage (1.17): minimum_filter1d([3, 1, 4,
    /// 1, 5, 9, 2, 6], size=3) = [1, 1, 1, 1, 1, 2, 2, 2] and
    /// maximum_filter1d(..., size=5) = [4, 4, 5, 9, 9, 9, 9, 9] (mode reflect).
    #[test]
    fn band_filters_match_scipy_reflect_mode() {
        let y = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0];
        assert_eq!(
            extreme_filter(&y, 3, false),
            [1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0]
        );
        assert_eq!(
            extreme_filter(&y, 5, true),
            [4.0, 4.0, 5.0, 9.0, 9.0, 9.0, 9.0, 9.0]
        );
    }

    fn table(time: &[f64], y: &[f64]) -> Table {
        Table {
            names: vec!["y".into()],
            time: time.to_vec(),
            columns: vec![y.to_vec()],
        }
    }

    #[test]
    fn the_tube_rule_passes_a_close_result_and_fails_a_wrong_one() {
        let t: Vec<f64> = (0..=100).map(|i| i as f64 / 100.0).collect();
        let sine: Vec<f64> = t.iter().map(|x| (6.0 * x).sin()).collect();
        let reference = table(&t, &sine);
        let close: Vec<f64> = sine.iter().map(|v| v + 0.01).collect();
        assert_eq!(validate(&table(&t, &close), &reference, 0.0, 1.0), None);
        let wrong: Vec<f64> = sine.iter().map(|v| -v).collect();
        let why = validate(&table(&t, &wrong), &reference, 0.0, 1.0).unwrap();
        assert!(
            why.contains("outside epsilon band for variable \"y\""),
            "{why}"
        );
        let short = validate(&table(&t[..50], &close[..50]), &reference, 0.0, 1.0).unwrap();
        assert!(short.contains("before the stop time"), "{short}");
        let mut other = table(&t, &close);
        other.names = vec!["z".into()];
        assert_eq!(
            validate(&other, &reference, 0.0, 1.0).unwrap(),
            "Variable \"y\" is missing"
        );
    }

    #[test]
    fn tables_round_trip_with_quoted_names() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.csv");
        let t = Table {
            names: vec!["a".into(), "b[1]".into()],
            time: vec![0.0, 0.5, 0.5, 1.0],
            columns: vec![vec![1.0, 2.0, 3.0, 0.1 + 0.2], vec![0.0; 4]],
        };
        write_table(&p, &t).unwrap();
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(
            text.starts_with("\"time\",\"a\",\"b[1]\"\n0.0,1.0,0.0\n"),
            "{text}"
        );
        assert_eq!(read_table(&p).unwrap(), t);
    }
}
