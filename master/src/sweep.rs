//! Parameter sweeps: the Cartesian grid of `--set component.variable=v1,v2,…`
//! lists, run in parallel by `jobs` workers (each builds its own instances, in
//! its own thread), one row per point in `sweep.csv`, failed points included
//! with their error.

use std::collections::BTreeSet;
use std::io::Write;
use std::path::Path;

use crate::error::MasterError;
use crate::parallel;
use crate::simulation::{self, Assignment, RunOptions};
use crate::ssp::SystemSpec;

/// One swept variable and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Component name.
    pub component: String,
    /// Variable name.
    pub variable: String,
    /// Values, as text.
    pub values: Vec<String>,
}

impl Axis {
    /// Parses `component.variable=v1,v2,…`.
    pub fn parse(s: &str) -> Result<Axis, MasterError> {
        let a = Assignment::parse(s)?;
        let values: Vec<String> = a.value.split(',').map(|v| v.trim().to_owned()).collect();
        if values.iter().any(String::is_empty) {
            return Err(MasterError::system(format!(
                "--set {s}: an empty value in the list"
            )));
        }
        Ok(Axis {
            component: a.component,
            variable: a.variable,
            values,
        })
    }

    fn name(&self) -> String {
        format!("{}.{}", self.component, self.variable)
    }
}

/// The grid's points in order (the last axis varies fastest).
pub fn grid(axes: &[Axis]) -> Vec<Vec<Assignment>> {
    let mut points: Vec<Vec<Assignment>> = vec![Vec::new()];
    for a in axes {
        points = points
            .into_iter()
            .flat_map(|p| {
                a.values.iter().map(move |v| {
                    let mut q = p.clone();
                    q.push(Assignment {
                        component: a.component.clone(),
                        variable: a.variable.clone(),
                        value: v.clone(),
                    });
                    q
                })
            })
            .collect();
    }
    points
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// Runs the grid; every point writes into `out/points/<i>/`. Returns the
/// number of failed points; `sweep.csv` holds every point.
pub fn sweep(
    system: &SystemSpec,
    axes: &[Axis],
    base: &RunOptions,
    jobs: usize,
    out: &Path,
) -> Result<usize, MasterError> {
    let points = grid(axes);
    std::fs::create_dir_all(out)
        .map_err(|e| MasterError::system(format!("{}: {e}", out.display())))?;
    let results = parallel::map(points.len(), jobs, |i| {
        let mut opts = base.clone();
        opts.sets.extend(points[i].iter().cloned());
        opts.out_dir = out.join("points").join(i.to_string());
        opts.instance_suffix = format!("#{i}");
        opts.progress = false;
        simulation::run(system, &opts)
    });
    let signals: BTreeSet<String> = results
        .iter()
        .flat_map(|o| o.summary.signals.keys().cloned())
        .collect();
    let path = out.join("sweep.csv");
    let mut text = String::new();
    let mut header = vec!["point".to_owned()];
    header.extend(axes.iter().map(Axis::name));
    header.extend(["status", "steps", "wall_time_s", "real_time_factor"].map(String::from));
    for s in &signals {
        header.extend([
            format!("{s}:final"),
            format!("{s}:rms"),
            format!("{s}:max_abs"),
        ]);
    }
    header.push("error".into());
    text.push_str(&header.join(","));
    text.push('\n');
    let mut failed = 0;
    for (i, (point, outcome)) in points.iter().zip(&results).enumerate() {
        let o = outcome;
        let mut row = vec![i.to_string()];
        row.extend(point.iter().map(|a| csv_field(&a.value)));
        let status = if o.error.is_some() { "failed" } else { "ok" };
        failed += usize::from(o.error.is_some());
        row.extend([
            status.to_owned(),
            o.summary.steps.to_string(),
            o.summary.wall_time_s.to_string(),
            o.summary.real_time_factor.to_string(),
        ]);
        for s in &signals {
            match o.summary.signals.get(s) {
                Some(st) => row.extend([st.final_value, st.rms, st.max_abs].map(|v| v.to_string())),
                None => row.extend([String::new(), String::new(), String::new()]),
            }
        }
        row.push(csv_field(
            o.error
                .as_ref()
                .map(ToString::to_string)
                .as_deref()
                .unwrap_or(""),
        ));
        text.push_str(&row.join(","));
        text.push('\n');
    }
    let mut f = std::fs::File::create(&path)
        .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
    f.write_all(text.as_bytes())
        .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
    Ok(failed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_the_cartesian_product() {
        let axes = [
            Axis::parse("a.k=1,2,3").unwrap(),
            Axis::parse("b.x=4,5").unwrap(),
        ];
        let g = grid(&axes);
        assert_eq!(g.len(), 6);
        assert_eq!((g[0][0].value.as_str(), g[0][1].value.as_str()), ("1", "4"));
        assert_eq!((g[5][0].value.as_str(), g[5][1].value.as_str()), ("3", "5"));
        assert!(Axis::parse("a.k=1,,2").is_err());
    }

    #[test]
    fn csv_fields_are_quoted() {
        assert_eq!(csv_field("a, \"b\""), "\"a, \"\"b\"\"\"");
        assert_eq!(csv_field("plain"), "plain");
    }
}
