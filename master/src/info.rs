//! `armc info FMU`: a model description summary.

use std::fmt::Write;
use std::path::Path;

use armc_fmi2::Causality;

use crate::component::load_fmu;
use crate::error::MasterError;

/// The summary text of the FMU at `path`.
pub fn info(path: &Path) -> Result<String, MasterError> {
    let fmu = load_fmu(path, "info")?;
    let md = &fmu.md;
    let mut s = String::new();
    let _ = writeln!(s, "{} ({})", md.model_name, path.display());
    if let Some(d) = &md.description {
        let _ = writeln!(s, "  {d}");
    }
    let _ = writeln!(
        s,
        "FMI 2.0 Co-Simulation, model identifier {}, GUID {}",
        md.model_identifier, md.guid
    );
    let flags: Vec<String> = md
        .co_simulation
        .iter()
        .filter(|(k, _)| k != "modelIdentifier")
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    let _ = writeln!(s, "capabilities: {}", flags.join(" "));
    if let Some(de) = &md.default_experiment {
        let f = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            s,
            "default experiment: start {} s, stop {} s, step {} s",
            f(de.start_time),
            f(de.stop_time),
            f(de.step_size)
        );
    }
    let _ = writeln!(
        s,
        "\n{:<24} {:>4} {:<8} {:<12} {:<11} {:>10} {:<6}  description",
        "variable", "vr", "type", "causality", "variability", "start", "unit"
    );
    for v in &md.variables {
        let _ = writeln!(
            s,
            "{:<24} {:>4} {:<8} {:<12} {:<11} {:>10} {:<6}  {}",
            v.name,
            v.value_reference,
            v.var_type.name(),
            format!("{:?}", v.causality),
            format!("{:?}", v.variability),
            v.start.as_deref().unwrap_or("-"),
            v.unit.as_deref().unwrap_or(""),
            v.description.as_deref().unwrap_or("")
        );
    }
    let _ = writeln!(s, "\ndirect feedthrough (output <- inputs):");
    for v in md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        let deps = match md.output_dependencies(v) {
            None => "every input (no dependencies declared)".to_owned(),
            Some([]) => "none".to_owned(),
            Some(d) => d
                .iter()
                .filter_map(|i| md.variables.get(i - 1))
                .filter(|x| x.causality == Causality::Input)
                .map(|x| x.name.clone())
                .collect::<Vec<_>>()
                .join(", "),
        };
        let _ = writeln!(
            s,
            "  {} <- {}",
            v.name,
            if deps.is_empty() { "none".into() } else { deps }
        );
    }
    Ok(s)
}
