"""Every kind of figure the project writes says what it shows (issue 41,
item 1): a title with the case and seed where there is one, axis labels with
units that say what is plotted (the trial number is not time), a legend
where there is more than one line, and a caption saying where the data come
from. The texts are checked in the description each figure's plotting code
writes beside it (`<figure>.json`, the same `Figure` it draws from), and,
for `armc plot`'s SVG, in the drawn figure's own text elements: no OCR."""

import json
import re
import subprocess
from html import unescape

from conftest import ROOT, TARGET

ARMC = TARGET / "release" / "armc"


def description(png):
    d = json.loads(png.with_suffix(".json").read_text())
    assert set(d) == {"title", "x_label", "y_label", "legend", "caption"}, d
    return d


def units(label):
    """The units a label names in parentheses, e.g. (mm), (s)."""
    return re.findall(r"\(([^)]*)\)", label)


def test_armc_plot_draws_and_describes_its_texts(tmp_path):
    out = tmp_path / "run"
    res = subprocess.run([str(ARMC), "run", str(ROOT / "tests" / "systems" / "feedback.ssd"),
                          "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    svg = tmp_path / "fig.svg"
    res = subprocess.run([str(ARMC), "plot", str(out / "results.csv"), "--vars", "int.x,gain.y",
                          "--y-label", "signal (1)", "--out", str(svg)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    d = description(svg)
    assert d["legend"] == ["int.x", "gain.y"]
    assert d["x_label"] == "time (s)" and d["y_label"] == "signal (1)"
    assert "int.x" in d["title"] and "results.csv" in d["caption"]
    drawn = {unescape(t).strip() for t in re.findall(r"<text[^>]*>([^<]*)</text>", svg.read_text())}
    for text in [d["title"], d["x_label"], d["y_label"], d["caption"], *d["legend"]]:
        assert text in drawn, f"{text!r} is not drawn in {svg.name}: {sorted(drawn)[:20]}"


def test_armc_plot_against_another_column(tmp_path):
    csv = tmp_path / "t.csv"
    csv.write_text("trial,objective\n0,3\n1,2\n2,2.5\n")
    png = tmp_path / "o.png"
    res = subprocess.run([str(ARMC), "plot", str(csv), "--vars", "objective", "--x", "trial",
                          "--x-label", "trial number", "--out", str(png)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert png.read_bytes()[1:4] == b"PNG"
    assert description(png)["x_label"] == "trial number"


def test_the_closed_loop_figures_name_case_seed_and_units(tmp_path):
    out = tmp_path / "cl"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "RHMPC, ECG period (4.4)", "--set", "heart.seed=3", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-2000:]
    pngs = sorted((out / "figures").glob("axis*.png"))
    assert len(pngs) == 3
    for png in pngs:
        d = description(png)
        assert "RHMPC, ECG period (4.4)" in d["title"] and "seed 3" in d["title"], d["title"]
        assert d["x_label"] == "time (s)"
        assert {"mm", "N·mm"} <= {u.split("; ")[0] for u in units(d["y_label"])} | set(units(d["y_label"])), d
        assert len(d["legend"]) == 4 and all(units(entry) for entry in d["legend"]), d["legend"]
        assert "warm-up" in d["caption"]


def test_the_tuning_objective_is_against_the_trial_number(tmp_path):
    env_path = f"{TARGET / 'release'}:{__import__('os').environ['PATH']}"
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-m", "armc_dask", "tune",
                          str(ROOT / "tests" / "systems" / "feedback.ssd"), "--param", "gain.k=-150:-50",
                          "--objective", "int.x:rms", "--trials", "3", "--stop-time", "0.2",
                          "--workers", "1", "--out", str(tmp_path / "tune")],
                         capture_output=True, text=True, env={"PATH": env_path})
    assert res.returncode == 0, res.stderr[-2000:]
    png = tmp_path / "tune" / "objective.png"
    assert png.is_file(), res.stderr[-2000:]
    d = description(png)
    assert d["x_label"] == "trial number" and "time" not in d["x_label"]
    assert "int.x:rms" in d["y_label"] and d["legend"] == ["objective", "best so far"]
    assert "trial number" in d["title"] and "3 trials" in d["caption"] and "seed" in d["caption"]


def test_armc_plot_labels_take_the_units_the_run_declared(tmp_path):
    """`armc run` writes each recorded signal's unit (its model description's)
    into summary.json; `armc plot` of those results puts them in the legend
    and the y label. PhantomPlant's position is in mm, the controller's
    torque in N.mm (modeldescriptions/)."""
    out = tmp_path / "loop"
    res = subprocess.run([str(ARMC), "run", str(ROOT / "systems" / "armc_loop.ssd"), "--stop-time", "0.05",
                          "--record", "plant.position1", "--record", "ctrl.torque1", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["units"] == {"plant.position1": "mm", "ctrl.torque1": "N.mm"}
    png = tmp_path / "f.png"
    res = subprocess.run([str(ARMC), "plot", str(out / "results.csv"), "--vars", "plant.position1,ctrl.torque1",
                          "--out", str(png)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    d = description(png)
    assert d["legend"] == ["plant.position1 (mm)", "ctrl.torque1 (N.mm)"]
    assert d["y_label"] == "plant.position1 (mm), ctrl.torque1 (N.mm)"
