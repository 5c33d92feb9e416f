"""A short slice of the closed-loop experiments (armc-experiments closed-loop
--quick, the four RHMPC cases of Table 5.4, 10 s after the warm-up): the
dissertation's order holds (Table 5.4: exact < ECG < constant), our adaptive
estimate sits between exact and ECG, the exact reference stays under Table
5.4's 0.276 mm, and the tables and figures are written. ECG/constant is 0.77
in Table 5.4 at 56 s; on our synthetic data, with both estimators
delay-compensated alike, it is 0.86 (issue 14 asks for 0.8 and stays open):
asserted here is that it stays under 0.9."""

import subprocess

from conftest import ROOT, TARGET


def rows_of(tables, keep):
    """The cells of every row of the tables.md text `tables` whose first cell
    `keep` accepts, by that first cell."""
    rows = {}
    for line in tables.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells and keep(cells[0]):
            rows[cells[0]] = cells
    return rows


def table_rows(tables_md, keep):
    """As rows_of, from the file tables_md."""
    return rows_of(tables_md.read_text(), keep)


def quick_cases(out_name, names):
    """Runs the cases `names` exactly (closed-loop --quick) into
    out/<out_name> and returns the text of its tables.md."""
    out = ROOT / "out" / out_name
    only = [a for n in names for a in ("--only", n)]
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick", *only,
                          "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return (out / "tables.md").read_text()


def columns(tables, header_start):
    """Column index by name of the first table whose header line starts with
    `header_start`."""
    header = next(line for line in tables.splitlines() if line.startswith(header_start))
    return {c.strip(): i for i, c in enumerate(header.strip().strip("|").split("|"))}


def rms10(tables, case):
    row = rows_of(tables, lambda c: c == case).get(case)
    if row is None:
        raise AssertionError(f"no row '{case}' in tables.md:\n{tables}")
    return float(row[1])


def test_quick_rhmpc_cases_keep_the_thesis_order():
    out = ROOT / "out" / "test-experiments"
    names = ["RHMPC, exact reference", "RHMPC, constant period (4.1)-(4.3)", "RHMPC, ECG period (4.4)",
             "RHMPC, adaptive template (ours)"]
    only = [a for n in names for a in ("--only", n)]
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          *only, "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    tables = (out / "tables.md").read_text()
    exact = rms10(tables, "RHMPC, exact reference")
    constant = rms10(tables, "RHMPC, constant period (4.1)-(4.3)")
    ecg = rms10(tables, "RHMPC, ECG period (4.4)")
    adaptive = rms10(tables, "RHMPC, adaptive template (ours)")
    assert exact < 0.276, exact
    assert exact < adaptive < ecg < constant, (exact, adaptive, ecg, constant)
    assert ecg / constant <= 0.9, ecg / constant
    for axis in ("1-X", "2-Y", "3-Z"):
        assert (out / "figures" / f"axis{axis}.png").stat().st_size > 10_000


def test_the_loop_closes_on_the_whisker_sensor():
    """Beyond the thesis: the heart position measured by the WhiskerSensor on
    the tool. With flat sensor dynamics the loop tracks within 10 % of the
    same loop given the position (RHMPC-ECG of Table 5.4, run alongside);
    the lightly damped 25 Hz resonance of the sensor's defaults, if it were the
    sensor's own (6.5 attributes it to the test setup), would ring in the loop
    and at least double the error."""
    out = ROOT / "out" / "test-experiments-whisker"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "WhiskerSensor", "--only", "RHMPC, ECG period (4.4)", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    tables = (out / "tables.md").read_text()
    flat = rms10(tables, "RHMPC-ECG, heart measured by the WhiskerSensor, flat dynamics")
    ringing = rms10(tables, "RHMPC-ECG, heart measured by the WhiskerSensor, with the 25 Hz resonance of its defaults")
    given = rms10(tables, "RHMPC, ECG period (4.4)")
    assert flat < 1.1 * given, (flat, given)
    assert ringing > 2 * flat, (ringing, flat)


def test_each_case_is_a_system_that_stands_alone():
    """Every case runs from its own SSP system (its parameters bound in the
    SSD, FMU sources relative): run by plain `armc run`, the exact-reference
    case scores what the experiment's table says (to its 3 decimals)."""
    import numpy as np

    out = ROOT / "out" / "test-experiments-ssd"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "RHMPC, exact reference", "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    table = rms10((out / "tables.md").read_text(), "RHMPC, exact reference")
    ssd = out / "systems" / "rhmpc-exact-reference.ssd"
    text = ssd.read_text()
    assert '<ssv:Parameter name="mode"><ssv:Integer value="3"/>' in text
    assert 'source="../../../dist/fmus/' in text
    rec = []
    for i, a in zip("123", "XYZ"):
        rec += ["--record", f"plant.position{i}", "--record", f"heart.heartbeat{a}", "--record", f"heart.breathing{a}"]
    alone = out / "alone"
    res = subprocess.run([str(TARGET / "release" / "armc"), "run", str(ssd), "--stop-time", "15",
                          "--out", str(alone)] + rec, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    d = np.genfromtxt(alone / "results.csv", delimiter=",", names=True)
    k = (d["time"] >= 5.0) & (d["time"] <= 15.0 + 1e-9)
    e2 = sum((d[f"plantposition{i}"] - d[f"heartheartbeat{a}"] - d[f"heartbreathing{a}"])[k] ** 2
             for i, a in zip("123", "XYZ"))
    assert abs(np.sqrt(np.mean(e2)) - table) < 6e-4, (np.sqrt(np.mean(e2)), table)


def test_committed_case_systems_are_what_the_runner_writes():
    """experiments/systems holds one SSP system per case (those that name no
    file of this machine), for OMSimulator and other tools: they must be what
    `closed-loop --write-systems` writes today, byte for byte (one source:
    systems/armc_loop*.ssd and the cases' parameters). Written at the same
    depth, so the relative FMU paths agree."""
    import shutil

    committed = ROOT / "experiments" / "systems"
    fresh = ROOT / "experiments" / ".systems-check"
    shutil.rmtree(fresh, ignore_errors=True)
    try:
        res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop",
                              "--write-systems", str(fresh)], capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        names = sorted(p.name for p in fresh.iterdir())
        assert names == sorted(p.name for p in committed.iterdir()), \
            "run: target/release/armc-experiments closed-loop --write-systems experiments/systems"
        for n in names:
            assert (fresh / n).read_bytes() == (committed / n).read_bytes(), \
                f"{n} is stale: run target/release/armc-experiments closed-loop --write-systems experiments/systems"
    finally:
        shutil.rmtree(fresh, ignore_errors=True)


def test_the_safety_path_under_injected_faults():
    """Issue 15, item 7: RHMPC-ECG with the ECG lost mid-run (a flat line; or
    only noise), a burst of four ectopic beats, and the WhiskerSensor driven
    out of range by 10 mm jumps (--quick: each fault 3 s into the 10 s
    window). Torque within its limit (the controller's own saturation, Table
    A.2's limits), no divergence (the largest error under 12 mm, the heart's
    peak-to-peak excursion of 6.2), and the safe mode within one beat (0.5 s
    at HeartMotion's 120 bpm) of the flag and of the fault's onset."""
    out = ROOT / "out" / "test-experiments-safety"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "safety", "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    rows = table_rows(out / "tables.md", lambda c: c.startswith("RHMPC-ECG, safety:"))
    assert len(rows) == 4, rows

    def ms(cell):
        assert cell.endswith(" ms"), cell
        return float(cell[:-3]) / 1e3

    for name, c in rows.items():
        rms, max_error, torque = float(c[1]), float(c[2]), float(c[8])
        assert torque < 1.0, (name, torque)
        assert max_error < 12.0 and rms < 3.0, (name, rms, max_error)
        assert ms(c[6]) <= 0.5, (name, c[6])
        if "whisker" not in name:
            assert ms(c[7]) <= 0.5, (name, c[7])


def test_the_tuned_rhmpc_ecg_case_beats_table_5_1s_weights():
    """Issue 17: the weights and horizons armc_dask tuned on seed 1's first
    10 s (TUNED_RHMPC_ECG) against Table 5.1's on the same 10 s: the tuning
    measured 0.353 mm against 0.601, and with the estimator's drift (which
    helps Table 5.1's weights more) the runner measures 0.355 against 0.474;
    asserted, that the case runs the tuned values (its system binds them) and
    stays under 0.4 mm and under 0.8 of Table 5.1's."""
    out = ROOT / "out" / "test-experiments-tuned"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "tuned (armc_dask", "--only", "RHMPC, ECG period (4.4)", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    tables = (out / "tables.md").read_text()
    tuned = rms10(tables, "RHMPC, ECG period (4.4), Q2, R, T and p tuned (armc_dask; tuned on seed 1's first 10 s)")
    table_5_1 = rms10(tables, "RHMPC, ECG period (4.4)")
    assert tuned < 0.4 and tuned < 0.8 * table_5_1, (tuned, table_5_1)
    ssd = next((out / "systems").glob("*tuned-armc-dask*.ssd")).read_text()
    assert '<ssv:Parameter name="horizon"><ssv:Integer value="76"/>' in ssd


def test_the_payload_raises_rhmpc_ecgs_error_less_than_pds():
    """Table A.2's order (the thesis, on the PHANToM: PD +17 %, RHMPC-ECG
    +12 %): the 6.519 g payload on the rigid-body plant, first 10 s. Our
    loop's RHMPC estimates the payload's weight as an input disturbance
    (`disturbanceObserver`, on in systems/armc_loop.ssd); PD has no such
    term and keeps an offset (measured +14 % against -2 %)."""
    out = ROOT / "out" / "test-experiments-payload"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "rigid-body plant", "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    rows = {k: float(c[2]) / float(c[1]) - 1.0
            for k, c in table_rows(out / "tables.md", lambda c: c in ("PD", "RHMPC-ECG")).items()}
    assert set(rows) == {"PD", "RHMPC-ECG"}, rows
    assert rows["RHMPC-ECG"] < rows["PD"], rows
    assert rows["PD"] > 0.05, rows


def test_scored_as_the_thesis_scored_the_exact_reference_leaves_the_measurement_noise():
    """Issue 35. Against the noise-free truth our exact reference leaves 0.044
    mm; against the measured position the loop is given (the thesis's
    scoring: its data were sonomicrometer measurements) it leaves what the
    measurement noise is: HeartMotion's noiseStd 0.17 mm per axis is
    sqrt(3) x 0.17 = 0.29 mm in 3-D, and Table 5.4's simulation figure is
    0.276 mm. The exact reference from the measured data (its future, noise
    and outliers included) follows an outlier of the reference: its maximum
    against the truth is over 1 mm (Table 5.4: 1.267 mm), and on the same
    data without outliers it stays under 0.5 mm."""
    names = ["RHMPC, exact reference", "RHMPC, exact reference from the measured data",
             "RHMPC, exact reference from the measured data, data without outliers"]
    tables = quick_cases("test-experiments-fidelity", names)
    rows = rows_of(tables, lambda c: c in names)
    col = columns(tables, "| case | RMS 10 s")
    exact = rows["RHMPC, exact reference"]
    truth, measured = float(exact[col["RMS 10 s"]]), float(exact[col["RMS 10 s vs measured"]])
    assert truth < 0.1, truth
    assert 0.2 < measured < 0.35 and 1 / 1.5 < measured / 0.276 < 1.5, measured
    from_data = rows["RHMPC, exact reference from the measured data"]
    assert float(from_data[col["max 10 s"]]) > 1.0, from_data
    clean = rows["RHMPC, exact reference from the measured data, data without outliers"]
    assert float(clean[col["max 10 s"]]) < 0.5, clean
    # The comparison with the thesis lists this figure with its ratio.
    line = next(line for line in tables.splitlines()
                if line.startswith("| 5.4 | RHMPC, exact reference | RMS 10 s |"))
    assert abs(float(line.split("|")[7]) - measured / 0.276) < 0.01, line


def test_pds_bandwidth_is_bound_by_the_digital_loops_delay():
    """Issue 35: what keeps PD from the thesis's gains. At 2 kHz PD placed
    at 26 Hz (ours ships 22 Hz) no longer tracks, on the linear plant and on
    the rigid-body one alike, so the structural modes of B.1-B.3 are not what
    bounds it; at 4 kHz, which halves the zero-order hold and the one-sample
    delay of the co-simulated loop, it tracks (measured 0.47 mm). The thesis
    ran its PD in continuous time (Appendix A.2)."""
    names = ["PD at 26 Hz, as shipped", "PD at 26 Hz, rigid-body plant (no structural modes)",
             "PD at 26 Hz, 4 kHz loop (half the hold and the one-sample delay)"]
    tables = quick_cases("test-experiments-bandwidth", names)
    row = rows_of(tables, lambda c: c == "26 Hz")["26 Hz"]
    cell = {name: row[i] for name, i in columns(tables, "| PD |").items()}
    assert cell["as shipped"] == "diverged", cell
    assert cell["rigid-body plant (no structural modes)"] == "diverged", cell
    rms = float(cell["4 kHz loop (half the hold and the one-sample delay)"].split("/")[0])
    assert rms < 0.6, cell
