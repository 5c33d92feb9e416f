"""Runs an SSP system in libcosim (the Open Simulation Platform's
co-simulation engine, through the pinned libcosimpy): the second, foreign
master of the interoperability tests. The system is opened as written
(`CosimExecution.from_ssp_file`, which reads the step from the system's
`com.opensimulationplatform` annotation), stepped to the stop time, and every
output of every component recorded after each base step."""

import time
from xml.etree import ElementTree as ET

import numpy as np

from conftest import SSP_NS as NS

# libcosim's enums (libcosimpy.CosimEnums): causality output, types.
OUTPUT = 2
REAL, INTEGER, BOOLEAN = 0, 1, 2


def base_step(path):
    """The system's base step from its libcosim annotation (s), of an .ssd or
    of the SystemStructure.ssd of an .ssp."""
    if str(path).endswith(".ssp"):
        import zipfile

        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("SystemStructure.ssd"))
    else:
        root = ET.parse(str(path)).getroot()
    a = root.find("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    if a is None:
        raise ValueError(f"{path}: no osp:FixedStepAlgorithm on the DefaultExperiment: libcosim cannot run it unchanged")
    return float(a.get("baseStepSize"))


def run(path, stop):
    """Runs `path` in libcosim to `stop` s. Returns (times, {"comp.var":
    values}, wall seconds) with one row per base step after t = 0."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    start = time.perf_counter()
    ex = CosimExecution.from_ssp_file(str(path))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    readers = []  # (slave index, getter, [(name, vr)])
    for info in ex.slave_infos():
        name = info.name.decode()
        by_type = {REAL: [], INTEGER: [], BOOLEAN: []}
        for v in ex.slave_variables(info.index):
            if v.causality == OUTPUT and v.type in by_type:
                by_type[v.type].append((f"{name}.{v.name.decode()}", v.reference))
        for kind, getter in ((REAL, obs.last_real_values), (INTEGER, obs.last_integer_values),
                             (BOOLEAN, obs.last_boolean_values)):
            if by_type[kind]:
                readers.append((info.index, getter, by_type[kind]))
    rows, times = {name: [] for _, _, vs in readers for name, _ in vs}, []
    end_ns = stop * 1e9
    while not times or times[-1] * 1e9 + 0.5 * (times[0] * 1e9) < end_ns:
        if not ex.step():
            raise RuntimeError(f"{path}: libcosim failed at step {len(times) + 1}")
        times.append(ex.status().current_time * 1e-9)  # libcosim's clock: whole nanoseconds
        for index, getter, vs in readers:
            values = getter(index, [vr for _, vr in vs])
            for (name, _), value in zip(vs, values):
                rows[name].append(float(value))
    times = np.array(times)
    columns = {name: np.array(v) for name, v in rows.items()}
    wall = time.perf_counter() - start
    return times, columns, wall
