//! SSP 1.0 systems: an `.ssp` archive, a directory holding
//! `SystemStructure.ssd`, or a bare `.ssd`, whose components point at `.fmu`
//! files by relative path.
//!
//! Read: components, their connectors, connections, parameter bindings (inline
//! `ParameterValues` and `.ssv` files, on components and on the system),
//! `DefaultExperiment` start/stop, and the fixed step from an annotation:
//! OMSimulator's (`type="org.openmodelica"`, `oms:FixedStepMaster/@stepSize`
//! on the system), libcosim's (`type="com.opensimulationplatform"`,
//! `osp:FixedStepAlgorithm/@baseStepSize` on the DefaultExperiment) or our own
//! (`type="org.armc-fmi"`, `<armc:Master stepSize=…>`); where several are
//! given they must agree. A component communicates every m base steps by our
//! `<armc:Component stepFactor="m"/>` or libcosim's
//! `<osp:StepSizeHint value="m·h"/>` (a whole multiple of the base step h).
//!
//! The systems we write carry the OMSimulator annotation as the system's
//! first (OMSimulator reads only the first), the libcosim one on the
//! DefaultExperiment, and step sizes of components as `osp:StepSizeHint`, so
//! each file opens unchanged in `armc`, OMSimulator and libcosim.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use armc_fmi2_xml::dom::{self, Element};

use crate::error::MasterError;

/// Our annotation type.
pub const ARMC_ANNOTATION: &str = "org.armc-fmi";
/// The SSD component type of a device ([`DeviceSpec`]).
pub const DEVICE_TYPE: &str = "application/x-armc-device";
/// OMSimulator's annotation type.
pub const OMS_ANNOTATION: &str = "org.openmodelica";
/// libcosim's (the Open Simulation Platform's) annotation type.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

/// A parameter value as written, with its SSV type.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterValue {
    /// `Real`, `Integer`, `Boolean`, `String` or `Enumeration`.
    pub kind: String,
    /// The `value` attribute.
    pub value: String,
}

/// What a device does when a step's reply does not come in time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OnTimeout {
    /// Stop the run, naming the component, the step and the time.
    Stop,
    /// Keep its last outputs and go on (counted in the summary).
    Hold,
}

/// A component that is a device, not an FMU: `type="application/x-armc-device"`,
/// `source="udp://host:port"`, its Real connectors in order (the inputs and
/// the outputs of each datagram, [`armc_device_protocol`]) and, optionally,
/// `<armc:Device timeout="s" onTimeout="stop|hold"/>` in an `org.armc-fmi`
/// annotation.
#[derive(Clone, Debug, PartialEq)]
pub struct DeviceSpec {
    /// `host:port`.
    pub address: String,
    /// Input connectors, in document order.
    pub inputs: Vec<String>,
    /// Output connectors, in document order.
    pub outputs: Vec<String>,
    /// How long a step waits for its reply (s).
    pub timeout: f64,
    /// What a step whose reply does not come does.
    pub on_timeout: OnTimeout,
}

/// A device's step timeout when its annotation gives none (s).
pub const DEVICE_TIMEOUT: f64 = 0.1;

/// One `<ssd:Component>`.
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentSpec {
    /// The component (instance) name.
    pub name: String,
    /// The FMU, resolved against the system's directory (a device's
    /// `udp://` source as written).
    pub source: PathBuf,
    /// A device in place of an FMU.
    pub device: Option<DeviceSpec>,
    /// Communicates every `step_factor` base steps.
    pub step_factor: u64,
    /// Parameter bindings, in order: (variable name, value).
    pub parameters: Vec<(String, ParameterValue)>,
}

/// One `<ssd:Connection>` between component connectors.
#[derive(Clone, Debug, PartialEq)]
pub struct ConnectionSpec {
    /// `startElement`
    pub from_component: String,
    /// `startConnector`
    pub from_variable: String,
    /// `endElement`
    pub to_component: String,
    /// `endConnector`
    pub to_variable: String,
}

/// A system read from SSP.
#[derive(Clone, Debug)]
pub struct SystemSpec {
    /// The system's name.
    pub name: String,
    /// Where it was read from.
    pub path: PathBuf,
    /// Components in document order.
    pub components: Vec<ComponentSpec>,
    /// Connections in document order.
    pub connections: Vec<ConnectionSpec>,
    /// `DefaultExperiment/@startTime` (0 if absent).
    pub start_time: f64,
    /// `DefaultExperiment/@stopTime`.
    pub stop_time: Option<f64>,
    /// The fixed base step from an annotation.
    pub step: Option<f64>,
    /// An unpacked `.ssp`, kept as long as the system is.
    _unpacked: Option<Arc<tempfile::TempDir>>,
}

impl SystemSpec {
    /// Points the device component `name` at `address` (`host:port`), in
    /// place of its `source`.
    pub fn set_device_address(&mut self, name: &str, address: &str) -> Result<(), MasterError> {
        let c = self
            .components
            .iter_mut()
            .find(|c| c.name == name)
            .ok_or_else(|| {
                MasterError::system(format!("--device {name}: no component '{name}'"))
            })?;
        let d = c.device.as_mut().ok_or_else(|| {
            MasterError::system(format!(
                "--device {name}: component '{name}' is an FMU, not a device"
            ))
        })?;
        d.address = address.to_owned();
        c.source = PathBuf::from(format!("udp://{address}"));
        Ok(())
    }
}

fn sys_err(path: &Path, message: impl Into<String>) -> MasterError {
    MasterError::system(format!("{}: {}", path.display(), message.into()))
}

/// Reads the system at `path`: `.ssp`, `.ssd`, a directory with
/// `SystemStructure.ssd`, or a bare `.fmu` (see [`single_fmu`]).
pub fn load(path: &Path) -> Result<SystemSpec, MasterError> {
    if path.extension().is_some_and(|e| e == "fmu") {
        return single_fmu(path);
    }
    if path.is_dir() {
        let ssd = path.join("SystemStructure.ssd");
        return read_ssd(&ssd, None);
    }
    match path.extension().and_then(|e| e.to_str()) {
        Some("ssp") => {
            let dir = crate::unpack::extract(path, "armc-ssp-")
                .map_err(|e| sys_err(path, format!("cannot unpack: {e}")))?;
            let ssd = dir.path().join("SystemStructure.ssd");
            if !ssd.is_file() {
                return Err(sys_err(
                    path,
                    "the archive has no SystemStructure.ssd at its root",
                ));
            }
            let mut spec = read_ssd(&ssd, Some(Arc::new(dir)))?;
            spec.path = path.to_owned();
            Ok(spec)
        }
        Some("ssd") => read_ssd(path, None),
        _ => Err(sys_err(
            path,
            "a system is an .ssp archive, an .ssd file or a directory holding SystemStructure.ssd",
        )),
    }
}

/// The model description of the `.fmu` at `path`, read from the archive
/// without unpacking it.
pub fn read_description(path: &Path) -> Result<armc_fmi2_xml::ModelDescription, MasterError> {
    let text = crate::unpack::read_description(path).map_err(|e| sys_err(path, e))?;
    armc_fmi2_xml::ModelDescription::parse_fmi(&text)
        .map_err(|e| sys_err(path, format!("modelDescription.xml: {e}")))
}

/// A bare FMU as a system of one component, named after the model, with no
/// connections, as fmpy and OMSimulator run one: start, stop and step from
/// its `DefaultExperiment` (the step may be missing: give `--step`).
pub fn single_fmu(path: &Path) -> Result<SystemSpec, MasterError> {
    let md = read_description(path)?;
    let de = md.default_experiment.clone().unwrap_or_default();
    Ok(SystemSpec {
        name: md.model_name.clone(),
        path: path.to_owned(),
        components: vec![ComponentSpec {
            name: md.model_name.clone(),
            source: path.to_owned(),
            device: None,
            step_factor: 1,
            parameters: Vec::new(),
        }],
        connections: Vec::new(),
        start_time: de.start_time.unwrap_or(0.0),
        stop_time: de.stop_time,
        step: de.step_size,
        _unpacked: None,
    })
}

fn parse_f64(e: Element, attr: &str, path: &Path) -> Result<Option<f64>, MasterError> {
    e.attr(attr)
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    sys_err(
                        path,
                        format!(
                            "line {}: {}/@{attr} '{s}' is not a finite number",
                            e.line(),
                            e.local_name()
                        ),
                    )
                })
        })
        .transpose()
}

/// Annotation children `<ssc:Annotation type=T>` under `<ssd:Annotations>` of `e`.
fn annotations<'d, 'a>(e: Element<'d, 'a>, kind: &str) -> Vec<Element<'d, 'a>> {
    e.children_local("Annotations")
        .flat_map(|a| a.children_local("Annotation"))
        .filter(|a| a.attr("type") == Some(kind))
        .collect()
}

fn read_ssd(
    ssd: &Path,
    unpacked: Option<Arc<tempfile::TempDir>>,
) -> Result<SystemSpec, MasterError> {
    let text = std::fs::read_to_string(ssd).map_err(|e| sys_err(ssd, e.to_string()))?;
    let doc = dom::parse(&text).map_err(|e| sys_err(ssd, e))?;
    let root = doc.root();
    if root.local_name() != "SystemStructureDescription" {
        return Err(sys_err(
            ssd,
            format!(
                "the root element is <{}>, not <ssd:SystemStructureDescription>",
                root.name()
            ),
        ));
    }
    let base = ssd.parent().unwrap_or(Path::new(".")).to_owned();
    let system = root
        .child_local("System")
        .ok_or_else(|| sys_err(ssd, "no <ssd:System>"))?;

    // The base step, from every annotation that gives one: they must agree.
    let mut steps: Vec<(f64, &str)> = Vec::new();
    for a in annotations(system, ARMC_ANNOTATION) {
        for m in a.descendants_local("Master") {
            steps.extend(parse_f64(m, "stepSize", ssd)?.map(|h| (h, "armc:Master/@stepSize")));
        }
    }
    for a in annotations(system, OMS_ANNOTATION) {
        for m in a.descendants_local("FixedStepMaster") {
            steps.extend(
                parse_f64(m, "stepSize", ssd)?.map(|h| (h, "oms:FixedStepMaster/@stepSize")),
            );
        }
    }
    for de in root.children_local("DefaultExperiment") {
        for a in annotations(de, OSP_ANNOTATION) {
            for m in a.descendants_local("FixedStepAlgorithm") {
                steps.extend(
                    parse_f64(m, "baseStepSize", ssd)?
                        .map(|h| (h, "osp:FixedStepAlgorithm/@baseStepSize")),
                );
            }
        }
    }
    if let Some((h, by)) = steps.first()
        && let Some((other, other_by)) = steps.iter().find(|(g, _)| g != h)
    {
        return Err(sys_err(
            ssd,
            format!(
                "the base step is given twice and differently: {by} {h} s, {other_by} {other} s"
            ),
        ));
    }
    let step = steps.first().map(|(h, _)| *h);

    let mut components = Vec::new();
    if let Some(elements) = system.child_local("Elements") {
        for el in elements.children() {
            match el.local_name() {
                "Component" => components.push(read_component(el, &base, ssd, step)?),
                "System" => {
                    return Err(sys_err(
                        ssd,
                        format!(
                            "line {}: nested systems are not supported; flatten the system",
                            el.line()
                        ),
                    ));
                }
                "SignalDictionaryReference" => {}
                other => {
                    return Err(sys_err(
                        ssd,
                        format!("line {}: element <{other}> is not supported", el.line()),
                    ));
                }
            }
        }
    }
    // System-level bindings name variables as component.variable.
    for binding in system
        .child_local("ParameterBindings")
        .into_iter()
        .flat_map(|b| b.children_local("ParameterBinding"))
    {
        for (name, value) in read_binding(binding, &base, ssd)? {
            let (comp, var) = name.split_once('.').ok_or_else(|| {
                sys_err(ssd, format!("line {}: system parameter '{name}' does not name a component (component.variable)", binding.line()))
            })?;
            let c = components
                .iter_mut()
                .find(|c: &&mut ComponentSpec| c.name == comp)
                .ok_or_else(|| {
                    sys_err(
                        ssd,
                        format!(
                            "line {}: parameter '{name}': no component '{comp}'",
                            binding.line()
                        ),
                    )
                })?;
            c.parameters.push((var.to_owned(), value));
        }
    }

    let mut connections = Vec::new();
    for c in system
        .child_local("Connections")
        .into_iter()
        .flat_map(|c| c.children_local("Connection"))
    {
        let get = |a: &str| {
            c.attr(a).map(str::to_owned).ok_or_else(|| {
                sys_err(
                    ssd,
                    format!("line {}: <ssd:Connection> lacks {a}", c.line()),
                )
            })
        };
        let (from_component, to_component) = match (c.attr("startElement"), c.attr("endElement")) {
            (Some(a), Some(b)) => (a.to_owned(), b.to_owned()),
            _ => {
                return Err(sys_err(
                    ssd,
                    format!(
                        "line {}: connections to the system's own connectors are not supported; connect components directly",
                        c.line()
                    ),
                ));
            }
        };
        connections.push(ConnectionSpec {
            from_component,
            from_variable: get("startConnector")?,
            to_component,
            to_variable: get("endConnector")?,
        });
    }

    let (mut start_time, mut stop_time) = (0.0, None);
    if let Some(de) = root.child_local("DefaultExperiment") {
        start_time = parse_f64(de, "startTime", ssd)?.unwrap_or(0.0);
        stop_time = parse_f64(de, "stopTime", ssd)?;
    }
    Ok(SystemSpec {
        name: root
            .attr("name")
            .or(system.attr("name"))
            .unwrap_or("system")
            .to_owned(),
        path: ssd.to_owned(),
        components,
        connections,
        start_time,
        stop_time,
        step,
        _unpacked: unpacked,
    })
}

fn read_component(
    el: Element,
    base: &Path,
    ssd: &Path,
    step: Option<f64>,
) -> Result<ComponentSpec, MasterError> {
    let name = el
        .attr("name")
        .ok_or_else(|| {
            sys_err(
                ssd,
                format!("line {}: <ssd:Component> lacks a name", el.line()),
            )
        })?
        .to_owned();
    if let Some(t) = el.attr("type")
        && t != "application/x-fmu-sharedlibrary"
        && t != DEVICE_TYPE
    {
        return Err(sys_err(
            ssd,
            format!(
                "line {}: component '{name}' has type '{t}'; only FMUs \
                 (application/x-fmu-sharedlibrary) and devices ({DEVICE_TYPE}) are supported",
                el.line()
            ),
        ));
    }
    let source = el.attr("source").ok_or_else(|| {
        sys_err(
            ssd,
            format!("line {}: component '{name}' lacks a source", el.line()),
        )
    })?;
    let device = if el.attr("type") == Some(DEVICE_TYPE) {
        Some(read_device(el, &name, source, ssd)?)
    } else {
        None
    };
    let source = if device.is_some() {
        PathBuf::from(source)
    } else {
        base.join(source.strip_prefix("file:").unwrap_or(source))
    };
    let mut step_factor = 1;
    for a in annotations(el, ARMC_ANNOTATION) {
        for c in a.descendants_local("Component") {
            if let Some(f) = c.attr("stepFactor") {
                step_factor = f
                    .parse::<u64>()
                    .ok()
                    .filter(|m| *m >= 1)
                    .ok_or_else(|| sys_err(ssd, format!("line {}: component '{name}': stepFactor '{f}' is not a positive integer", c.line())))?;
            }
        }
    }
    for a in annotations(el, OSP_ANNOTATION) {
        for c in a.descendants_local("StepSizeHint") {
            let Some(hint) = parse_f64(c, "value", ssd)? else {
                continue;
            };
            let h = step.ok_or_else(|| {
                sys_err(
                    ssd,
                    format!(
                        "line {}: component '{name}': an osp:StepSizeHint needs the system's base step (an oms:FixedStepMaster or osp:FixedStepAlgorithm annotation)",
                        c.line()
                    ),
                )
            })?;
            let m = (hint / h).round();
            if !(m >= 1.0 && (hint - m * h).abs() <= 1e-9 * hint && m < 1e15) {
                return Err(sys_err(
                    ssd,
                    format!(
                        "line {}: component '{name}': osp:StepSizeHint {hint} s is not a whole multiple of the base step {h} s",
                        c.line()
                    ),
                ));
            }
            step_factor = m as u64;
        }
    }
    let mut parameters = Vec::new();
    for b in el
        .children_local("ParameterBindings")
        .flat_map(|b| b.children_local("ParameterBinding"))
    {
        parameters.extend(read_binding(b, base, ssd)?);
    }
    if device.is_some() && !parameters.is_empty() {
        return Err(sys_err(
            ssd,
            format!(
                "line {}: component '{name}' is a device: it has no parameters here (set them \
                 on the device)",
                el.line()
            ),
        ));
    }
    Ok(ComponentSpec {
        name,
        source,
        device,
        step_factor,
        parameters,
    })
}

/// A device component's address, connectors and timeout.
fn read_device(
    el: Element,
    name: &str,
    source: &str,
    ssd: &Path,
) -> Result<DeviceSpec, MasterError> {
    let at = |line: usize, m: String| sys_err(ssd, format!("line {line}: device '{name}': {m}"));
    let address = source
        .strip_prefix("udp://")
        .filter(|a| !a.is_empty())
        .ok_or_else(|| {
            at(
                el.line(),
                format!("source '{source}' is not udp://host:port (the only transport)"),
            )
        })?
        .to_owned();
    let (mut inputs, mut outputs) = (Vec::new(), Vec::new());
    for c in el
        .children_local("Connectors")
        .flat_map(|c| c.children_local("Connector"))
    {
        let cname = c
            .attr("name")
            .ok_or_else(|| at(c.line(), "a connector lacks a name".into()))?;
        if let Some(t) = c.children().next().map(|t| t.local_name())
            && t != "Real"
        {
            return Err(at(
                c.line(),
                format!("connector '{cname}' is {t}; a device exchanges Reals only"),
            ));
        }
        match c.attr("kind") {
            Some("input") => inputs.push(cname.to_owned()),
            Some("output") => outputs.push(cname.to_owned()),
            other => {
                return Err(at(
                    c.line(),
                    format!(
                        "connector '{cname}' has kind {other:?}; a device's are input or output"
                    ),
                ));
            }
        }
    }
    if inputs.len().max(outputs.len()) > armc_device_protocol::MAX_VALUES {
        return Err(at(
            el.line(),
            format!(
                "{} inputs and {} outputs: one datagram carries at most {}",
                inputs.len(),
                outputs.len(),
                armc_device_protocol::MAX_VALUES
            ),
        ));
    }
    let (mut timeout, mut on_timeout) = (DEVICE_TIMEOUT, OnTimeout::Stop);
    for d in annotations(el, ARMC_ANNOTATION)
        .into_iter()
        .flat_map(|a| a.descendants_local("Device"))
    {
        if let Some(t) = parse_f64(d, "timeout", ssd)? {
            if !(t.is_finite() && t > 0.0) {
                return Err(at(
                    d.line(),
                    format!("timeout {t} s is not a positive number"),
                ));
            }
            timeout = t;
        }
        on_timeout = match d.attr("onTimeout") {
            None | Some("stop") => OnTimeout::Stop,
            Some("hold") => OnTimeout::Hold,
            Some(o) => {
                return Err(at(d.line(), format!("onTimeout '{o}' is not stop or hold")));
            }
        };
    }
    Ok(DeviceSpec {
        address,
        inputs,
        outputs,
        timeout,
        on_timeout,
    })
}

/// The parameters of one `<ssd:ParameterBinding>`: inline `ParameterValues`, or
/// an `.ssv` file named by `source`. A `prefix` is stripped from the names.
fn read_binding(
    b: Element,
    base: &Path,
    ssd: &Path,
) -> Result<Vec<(String, ParameterValue)>, MasterError> {
    let (text, set_doc);
    let (set, origin): (Element, PathBuf) = match b.attr("source") {
        Some(src) => {
            let path = base.join(src);
            text = std::fs::read_to_string(&path).map_err(|e| sys_err(&path, e.to_string()))?;
            set_doc = dom::parse(&text).map_err(|e| sys_err(&path, e))?;
            let set = set_doc.root();
            if set.local_name() != "ParameterSet" {
                return Err(sys_err(
                    &path,
                    format!(
                        "the root element is <{}>, not <ssv:ParameterSet>",
                        set.name()
                    ),
                ));
            }
            (set, path)
        }
        None => {
            let values = b.child_local("ParameterValues").ok_or_else(|| {
                sys_err(
                    ssd,
                    format!(
                        "line {}: <ssd:ParameterBinding> has neither source nor ParameterValues",
                        b.line()
                    ),
                )
            })?;
            let set = values.child_local("ParameterSet").ok_or_else(|| {
                sys_err(
                    ssd,
                    format!(
                        "line {}: <ssd:ParameterValues> holds no <ssv:ParameterSet>",
                        values.line()
                    ),
                )
            })?;
            (set, ssd.to_owned())
        }
    };
    let prefix = b.attr("prefix").unwrap_or("");
    let mut out = Vec::new();
    for p in set
        .children_local("Parameters")
        .flat_map(|p| p.children_local("Parameter"))
    {
        let name = p.attr("name").ok_or_else(|| {
            sys_err(
                &origin,
                format!("line {}: <ssv:Parameter> lacks a name", p.line()),
            )
        })?;
        let typed = p
            .children()
            .find(|c| {
                matches!(
                    c.local_name(),
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                )
            })
            .ok_or_else(|| {
                sys_err(
                    &origin,
                    format!("line {}: parameter '{name}' has no value element", p.line()),
                )
            })?;
        let value = typed.attr("value").ok_or_else(|| {
            sys_err(
                &origin,
                format!("line {}: parameter '{name}' has no value", p.line()),
            )
        })?;
        out.push((
            name.strip_prefix(prefix).unwrap_or(name).to_owned(),
            ParameterValue {
                kind: typed.local_name().to_owned(),
                value: value.to_owned(),
            },
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
  xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
  xmlns:armc="https://armc-fmi.invalid/ssp" name="loop" version="1.0">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="int" type="application/x-fmu-sharedlibrary" source="fmus/TestIntegrator.fmu">
        <ssd:Connectors><ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="x0"><ssv:Real value="1"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
        <ssd:Annotations><ssc:Annotation type="org.armc-fmi"><armc:Component stepFactor="4"/></ssc:Annotation></ssd:Annotations>
      </ssd:Component>
      <ssd:Component name="gain" source="fmus/TestGain.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="int" startConnector="x" endElement="gain" endConnector="u"/>
    </ssd:Connections>
    <ssd:Annotations><ssc:Annotation type="org.openmodelica"><oms:Annotations><oms:SimulationInformation>
      <oms:FixedStepMaster description="oms-ma" stepSize="0.001000"/>
    </oms:SimulationInformation></oms:Annotations></ssc:Annotation></ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="2"/>
</ssd:SystemStructureDescription>"#;

    #[test]
    fn reads_components_bindings_connections_and_the_oms_step() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("loop.ssd");
        std::fs::write(&p, SSD).unwrap();
        let s = load(&p).unwrap();
        assert_eq!(s.components.len(), 2);
        assert_eq!(s.components[0].step_factor, 4);
        assert_eq!(
            s.components[0].source,
            dir.path().join("fmus/TestIntegrator.fmu")
        );
        assert_eq!(s.components[0].parameters[0].0, "x0");
        assert_eq!(s.components[0].parameters[0].1.value, "1");
        assert_eq!(s.connections[0].to_variable, "u");
        assert_eq!(
            (s.start_time, s.stop_time, s.step),
            (0.0, Some(2.0), Some(0.001))
        );
    }

    #[test]
    fn ssv_files_and_system_level_bindings() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("gains.ssv"),
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="gains">
  <ssv:Parameters>
    <ssv:Parameter name="gain.k"><ssv:Real value="-3.5"/></ssv:Parameter>
    <ssv:Parameter name="int.x0"><ssv:Real value="4"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#,
        )
        .unwrap();
        let ssd = SSD.replace(
            "    <ssd:Elements>",
            "    <ssd:ParameterBindings><ssd:ParameterBinding source=\"gains.ssv\"/></ssd:ParameterBindings>\n    <ssd:Elements>",
        );
        let p = dir.path().join("sys.ssd");
        std::fs::write(&p, ssd).unwrap();
        let s = load(&p).unwrap();
        let int = &s.components[0];
        assert_eq!(
            int.parameters.last().unwrap(),
            &(
                "x0".to_owned(),
                ParameterValue {
                    kind: "Real".into(),
                    value: "4".into()
                }
            )
        );
        assert_eq!(s.components[1].parameters[0].0, "k");
        assert_eq!(s.components[1].parameters[0].1.value, "-3.5");
        std::fs::write(dir.path().join("gains.ssv"), "<nope/>").unwrap();
        assert!(
            load(&p)
                .unwrap_err()
                .to_string()
                .contains("not <ssv:ParameterSet>")
        );
    }

    /// libcosim's annotations: the base step on the DefaultExperiment and a
    /// component's step as a StepSizeHint in seconds (0.004 s = 4 x 1 ms).
    #[test]
    fn reads_libcosim_s_step_and_step_size_hint() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("osp.ssd");
        let text = SSD
            .replace(
                r#"<ssc:Annotation type="org.armc-fmi"><armc:Component stepFactor="4"/></ssc:Annotation>"#,
                r#"<ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="0.004"/></ssc:Annotation>"#,
            )
            .replace(
                r#"<ssd:DefaultExperiment startTime="0" stopTime="2"/>"#,
                r#"<ssd:DefaultExperiment startTime="0" stopTime="2"><ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>"#,
            )
            .replace(
                r#"xmlns:armc="https://armc-fmi.invalid/ssp""#,
                r#"xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations""#,
            );
        std::fs::write(&p, &text).unwrap();
        let s = load(&p).unwrap();
        assert_eq!((s.step, s.components[0].step_factor), (Some(0.001), 4));
        // Without the OMSimulator annotation the libcosim one alone gives the step.
        let start = text
            .find("<ssd:Annotations><ssc:Annotation type=\"org.openmodelica\"")
            .unwrap();
        let end =
            text[start..].find("</ssd:Annotations>").unwrap() + start + "</ssd:Annotations>".len();
        std::fs::write(&p, format!("{}{}", &text[..start], &text[end..])).unwrap();
        assert_eq!(load(&p).unwrap().step, Some(0.001));
        // A hint that is no whole multiple of the step is named.
        std::fs::write(&p, text.replace("value=\"0.004\"", "value=\"0.0045\"")).unwrap();
        let e = load(&p).unwrap_err().to_string();
        assert!(
            e.contains("0.0045 s is not a whole multiple of the base step 0.001 s"),
            "{e}"
        );
        // Two annotations that disagree on the step are refused, naming both.
        std::fs::write(
            &p,
            text.replace("baseStepSize=\"0.001\"", "baseStepSize=\"0.002\""),
        )
        .unwrap();
        let e = load(&p).unwrap_err().to_string();
        assert!(
            e.contains("oms:FixedStepMaster/@stepSize 0.001 s")
                && e.contains("osp:FixedStepAlgorithm/@baseStepSize 0.002 s"),
            "{e}"
        );
    }

    #[test]
    fn errors_name_the_file_and_line() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.ssd");
        std::fs::write(&p, SSD.replace("stepFactor=\"4\"", "stepFactor=\"0\"")).unwrap();
        let e = load(&p).unwrap_err().to_string();
        assert!(e.contains("bad.ssd") && e.contains("stepFactor '0'"), "{e}");
        assert!(load(&dir.path().join("missing.ssd")).is_err());
        assert!(
            load(Path::new("x.txt"))
                .unwrap_err()
                .to_string()
                .contains(".ssp archive")
        );
    }
}
