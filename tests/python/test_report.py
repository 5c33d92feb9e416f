"""The HTML reports (issue 41, items 2-4), opened in a real browser: headless
Chromium (Debian's, installed by build-scripts/setup). Three kinds: a
closed-loop run's, an ecg-bench run's (the tables and the worst records'
ECG with the reference beats and the detections), and a tuning's (the
objective against the trial number, the best trial, the parameter
importances, every trial).

`armc-experiments closed-loop --quick` writes OUT/index.html with the
tables, one comparison chart per table and figure kind (ours beside the
thesis's), and each case's figures (end effector against heart per axis,
the 3-D error over time, its histogram) with its system linked. The page
must be self-contained (no network: nothing it loads is outside OUT, and it
runs no scripts), every image must load in Chromium, the browser console
must stay free of errors, and a screenshot is kept in
out/test-screenshots/ (the test's output)."""

import json
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest

from conftest import ROOT, TARGET, DATA

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SHOTS = ROOT / "out" / "test-screenshots"

# Appended to a copy of the page beside it (the page itself has no scripts):
# on load, the images that did not load are named in the DOM and the console.
CHECK = """<script>
window.addEventListener('load', () => {
  const broken = [...document.images].filter(i => !i.complete || i.naturalWidth === 0)
    .map(i => i.getAttribute('src'));
  document.body.setAttribute('data-images', document.images.length);
  document.body.setAttribute('data-broken', broken.join('|'));
  broken.forEach(s => console.error('image did not load: ' + s));
});
</script>"""


class Refs(HTMLParser):
    """Every URL a page loads or links, and whether it has scripts."""
    def __init__(self):
        super().__init__()
        self.loads, self.links, self.scripts = [], [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "script":
            self.scripts += 1
        if tag in ("img", "script", "iframe") and a.get("src"):
            self.loads.append(a["src"])
        if tag == "link" and a.get("href"):
            self.loads.append(a["href"])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])


def chromium(*args, timeout=120):
    return subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                           "--enable-logging=stderr", "--v=0", *args],
                          capture_output=True, text=True, timeout=timeout)


def open_page(page: Path, shot_name: str):
    """Opens `page` in headless Chromium: returns (images, broken images,
    console messages) and keeps a screenshot."""
    assert CHROMIUM, "no chromium on the PATH: build-scripts/setup installs Debian's chromium"
    check = page.with_name(page.stem + ".check.html")
    check.write_text(page.read_text().replace("</body>", CHECK + "</body>"))
    res = chromium("--virtual-time-budget=20000", "--dump-dom", check.as_uri())
    check.unlink()
    dom = res.stdout
    images = int(re.search(r'data-images="(\d+)"', dom).group(1))
    broken = [b for b in re.search(r'data-broken="([^"]*)"', dom).group(1).split("|") if b]
    console = re.findall(r'CONSOLE:\d+\] "(.*)", source', res.stderr)
    SHOTS.mkdir(parents=True, exist_ok=True)
    shot = SHOTS / shot_name
    res = chromium(f"--screenshot={shot}", "--window-size=1280,3000", page.as_uri())
    assert shot.is_file(), res.stderr[-2000:]
    print(f"screenshot: {shot}")
    return images, broken, console


@pytest.fixture(scope="module")
def closed_loop_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--quick",
                          "--only", "RHMPC", "--only", "PD, exact reference", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-3000:]
    assert f"report: {out / 'index.html'}" in res.stdout
    return out


def self_contained(page):
    """The URLs `page` loads and links, each checked to be a file beside it
    inside its directory; the page runs no scripts."""
    refs = Refs()
    refs.feed(page.read_text())
    assert refs.scripts == 0, "the report runs no scripts"
    for url in refs.loads + [u for u in refs.links if not u.startswith("#")]:
        assert not re.match(r"^[a-z]+:", url), f"{url}: the report loads nothing from elsewhere"
        target = (page.parent / url).resolve()
        assert target.is_file(), f"{url} does not exist beside the report"
        assert page.parent.resolve() in target.parents, f"{url} is outside the run's directory"
    return refs


def test_the_report_is_self_contained(closed_loop_report):
    page = closed_loop_report / "index.html"
    refs = self_contained(page)
    # The tables, a chart per table beside the thesis, each case's figures and system.
    text = page.read_text()
    assert "<table>" in text and "RHMPC, ECG period (4.4)" in text
    assert any("charts/table-5.4-rms-10s.png" in u for u in refs.loads)
    assert any(u.endswith("error-histogram.png") for u in refs.loads)
    assert any(u.endswith("error-3d.png") for u in refs.loads)
    assert any(u.endswith(".ssd") for u in refs.links)
    assert "armc-experiments" in text and "closed-loop --quick" in text
    # Every figure on the page says what it shows: its description beside it
    # (the Figure it was drawn from) has a title naming the heart seed, both
    # axis labels and a caption; a legend wherever it draws more than one line.
    for url in refs.loads:
        d = json.loads((page.parent / url).with_suffix(".json").read_text())
        assert "seed 1" in d["title"], (url, d["title"])
        assert d["x_label"] and d["y_label"] and d["caption"], (url, d)
        assert len(d["legend"]) != 1, (url, d["legend"])


def test_the_report_opens_in_chromium_without_errors(closed_loop_report):
    images, broken, console = open_page(closed_loop_report / "index.html", "closed-loop-index.png")
    assert images >= 20, f"only {images} images on the page"
    assert not broken, f"images that did not load: {broken}"
    assert not console, f"console messages: {console}"


def test_a_missing_image_is_caught(closed_loop_report, tmp_path):
    """The check can fail: the same page with one image removed fails it."""
    copy = tmp_path / "copy"
    shutil.copytree(closed_loop_report, copy)
    (copy / "charts" / "table-5.4-rms-10s.png").unlink()
    _, broken, console = open_page(copy / "index.html", "closed-loop-index-broken.png")
    assert broken == ["charts/table-5.4-rms-10s.png"], broken
    assert any("did not load" in c for c in console), console


@pytest.fixture(scope="module")
def ecg_report(tmp_path_factory):
    if not (DATA / "mitdb-ds1").is_dir():
        pytest.skip(f"SKIPPED: MIT-BIH DS1 is not in {DATA}")
    out = tmp_path_factory.mktemp("ecg")
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "ecg-bench", "--db",
                          str(DATA / "mitdb-ds1"), "--records", "119", "208", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-3000:]
    return out


def test_the_ecg_bench_report_shows_the_worst_records(ecg_report):
    page = ecg_report / "index.html"
    refs = self_contained(page)
    # 208 has false and missed beats (its PVCs): drawn, with the reference
    # beats and the detections named in the figure's legend.
    assert "figures/208.png" in refs.loads
    d = __import__("json").loads((ecg_report / "figures" / "208.json").read_text())
    assert d["legend"] == ["ECG (mV)", "reference beat (annotation)", "our detection (estimated R peak)"]
    assert "record 208" in d["title"] and d["x_label"] == "time (s)"
    images, broken, console = open_page(page, "ecg-bench-index.png")
    assert images >= 1 and not broken and not console, (images, broken, console)


@pytest.fixture(scope="module")
def tune_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("tune")
    env = {"PATH": f"{TARGET / 'release'}:{__import__('os').environ['PATH']}"}
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-m", "armc_dask", "tune",
                          str(ROOT / "tests" / "systems" / "feedback.ssd"), "--param", "gain.k=-150:-50",
                          "--param", "int.x0=0:1", "--objective", "int.x:rms", "--trials", "6",
                          "--stop-time", "0.2", "--workers", "1", "--out", str(out / "t")],
                         capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stderr[-3000:]
    return out / "t"


def test_the_tuning_report_shows_objective_best_and_importances(tune_report):
    page = tune_report / "index.html"
    refs = self_contained(page)
    assert refs.loads == ["objective.png"]
    text = page.read_text()
    for heading in ("The objective against the trial number", "The best trial",
                    "Parameter importances", "Every trial"):
        assert heading in text
    # Optuna's fANOVA importances of the two parameters, summing to 1.
    shares = [float(x) for x in re.findall(r"<td>(?:gain\.k|int\.x0)</td><td>([\d.]+)</td>", text)]
    assert len(shares) == 2 and abs(sum(shares) - 1) < 2e-3, shares
    images, broken, console = open_page(page, "tune-index.png")
    assert images == 1 and not broken and not console, (images, broken, console)


def test_the_sweep_report_shows_the_heat_map(tmp_path):
    """`closed-loop --sweep` (Fig 5.1, 72 runs, about 7 s) writes its page
    with the heat map and the grid; it opens in Chromium without errors."""
    out = tmp_path / "sweep"
    res = subprocess.run([str(TARGET / "release" / "armc-experiments"), "closed-loop", "--sweep",
                          "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-3000:]
    page = out / "index.html"
    refs = self_contained(page)
    assert refs.loads == ["sweep.png"]
    d = json.loads((out / "sweep.json").read_text())
    assert "Fig 5.1" in d["title"] and "horizon T" in d["x_label"] and "order p" in d["y_label"]
    assert "seed 1" in d["caption"]
    assert page.read_text().count("<tr>") == 1 + 72, "the grid's 72 cells and its header"
    images, broken, console = open_page(page, "sweep-index.png")
    assert images == 1 and not broken and not console, (images, broken, console)
