"""The FMI Cross-Check, both ways.

As an exporter: build-scripts/cross-check publishes the six FMUs (and, here,
the test FMUs) in the cross-check's tree; fmpy's validate_vendor_repo finds
no problem in it, and fmpy's own simulation of each model, with the model's
_in.csv and _ref.opt, passes against our _ref.csv by the cross-check's tube
rule (fmpy.cross_check.validate_result).

As an importer: `armc cross-check` runs that tree as an importing tool does;
every model passes, a copy with a deliberately wrong reference fails, and a
model without its _ref.opt is rejected, each with its reason."""

import shutil
import subprocess

import pytest

from conftest import ROOT, TARGET, cross_check_model

ARMC = TARGET / "release" / "armc"
MODELS = ["EcgDetector", "HeartMotion", "PhantomPlant", "ReferenceEstimator", "RhmpcController",
          "WhiskerSensor"]
TESTS = ["TestGain", "TestIntegrator", "TestSine"]


@pytest.fixture
def tree(cross_check_tree):
    return cross_check_tree


model_dir = cross_check_model


def test_fmpy_finds_no_problem_in_the_published_tree(tree):
    from fmpy.cross_check.validate_vendor_repo import validate_repo

    fmus, results, problems = validate_repo(str(tree))
    assert (fmus, problems) == (len(MODELS) + len(TESTS), [])
    for m in MODELS:
        d = model_dir(tree, m)
        for f in [f"{m}.fmu", f"{m}_ref.csv", f"{m}_ref.opt", f"{m}_cc.sh", f"{m}_cc.csv", f"{m}_cc.log",
                  "ReadMe.md"]:
            assert (d / f).is_file(), f"{m}: no {f}"
        assert (d / f"{m}_in.csv").is_file() == (m != "HeartMotion"), m
        assert (d / f"{m}_ref.csv").read_text().startswith('"time",'), "names quoted (the rules' Appendix B)"


@pytest.mark.parametrize("model", MODELS + TESTS)
def test_fmpy_s_simulation_passes_against_our_reference(tree, model):
    import fmpy
    from fmpy.cross_check import validate_result
    from fmpy.util import read_csv, read_ref_opt_file

    d = model_dir(tree, model)
    opt = read_ref_opt_file(str(d / f"{model}_ref.opt"))
    reference = read_csv(str(d / f"{model}_ref.csv"))
    inp = d / f"{model}_in.csv"
    result = fmpy.simulate_fmu(str(d / f"{model}.fmu"), start_time=opt["StartTime"], stop_time=opt["StopTime"],
                               step_size=opt["StepSize"],
                               output_interval=opt.get("OutputIntervalLength", opt["StepSize"]),
                               input=read_csv(str(inp)) if inp.is_file() else None,
                               output=list(reference.dtype.names[1:]))
    assert validate_result(result, reference, opt["StartTime"], opt["StopTime"]) is None


def test_armc_imports_the_tree_and_names_a_wrong_reference_and_a_missing_file(tree, tmp_path):
    """A copy of TestSine whose reference is negated must fail; a copy of
    TestGain without its _ref.opt is rejected."""
    src = tmp_path / "tree"
    shutil.copytree(tree, src)
    tests = model_dir(src, "TestSine").parent
    wrong = tests / "TestSineWrong"
    shutil.copytree(tests / "TestSine", wrong)
    for f in list(wrong.iterdir()):
        f.rename(wrong / f.name.replace("TestSine", "TestSineWrong"))
    lines = (wrong / "TestSineWrong_ref.csv").read_text().splitlines()
    flipped = [lines[0]] + [",".join([r.split(",")[0], repr(-float(r.split(",")[1]))]) for r in lines[1:]]
    (wrong / "TestSineWrong_ref.csv").write_text("\n".join(flipped) + "\n")
    missing = tests / "TestGainNoOpt"
    shutil.copytree(tests / "TestGain", missing)
    for f in list(missing.iterdir()):
        f.rename(missing / f.name.replace("TestGain", "TestGainNoOpt"))
    (missing / "TestGainNoOpt_ref.opt").unlink()

    out = tmp_path / "results"
    res = subprocess.run([str(ARMC), "cross-check", str(src), "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 3, res.stderr  # not all passed
    summary = (out / "summary.md").read_text()
    assert f"{len(MODELS) + len(TESTS) + 2} models: {len(MODELS) + len(TESTS)} passed, 1 failed, 1 rejected" \
        in summary, summary
    base = out / "results" / "2.0" / "cs" / "linux64" / "armc"
    (version,) = base.iterdir()
    verdicts = {p.parent.name: p.name for p in version.glob("*/*/*/*")
                if p.name in ("passed", "failed", "rejected")}
    assert verdicts == {**{m: "passed" for m in MODELS + TESTS}, "TestSineWrong": "failed",
                        "TestGainNoOpt": "rejected"}, verdicts
    why = next(version.glob("*/*/TestSineWrong/failed")).read_text()
    assert 'outside epsilon band for variable "y"' in why, why
    why = next(version.glob("*/*/TestGainNoOpt/rejected")).read_text()
    assert "TestGainNoOpt_ref.opt" in why, why
    out_csv = next(version.glob("*/*/PhantomPlant/PhantomPlant_out.csv"))
    assert out_csv.read_text().startswith('"time","position1"')


def test_armc_runs_a_bare_fmu_as_fmpy_does(tmp_path):
    """`armc run MODEL.fmu` with --set and the DefaultExperiment gives fmpy's
    result for the same FMU, start value and step. Both step at t0 + n·h;
    fmpy passes each step as the difference of its points, t_{n+1} - t_n,
    where armc passes h itself, so the sine's argument t + h can differ in
    its last bit: agreement to 1e-14 of the unit amplitude."""
    import fmpy
    import numpy as np

    fmu = ROOT / "dist" / "test-fmus" / "TestSine.fmu"
    res = subprocess.run([str(ARMC), "run", str(fmu), "--set", "frequency=3", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    ours = np.genfromtxt(tmp_path / "results.csv", delimiter=",", names=True)
    theirs = fmpy.simulate_fmu(str(fmu), start_values={"frequency": 3.0}, output=["y"], step_size=0.01,
                               output_interval=0.01)
    assert len(ours) == len(theirs) == 101
    assert np.array_equal(ours["time"], theirs["time"])
    assert np.max(np.abs(ours["TestSiney"] - theirs["y"])) < 1e-14
