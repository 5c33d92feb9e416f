"""The README and the user guide (doc/src, an mdBook) say what is true now.

- The README is short (at most 200 lines): the guide says things at length.
- Every relative link and image of the README, the changelog and the guide
  resolves, anchors included, and every page of doc/src is in SUMMARY.md.
- The generated pages (each FMU's page, from the function that writes its
  documentation/index.html; the command-line reference, from the clap
  definitions) are what `build-scripts/docs --generate` writes now.
- The equation index names files that exist, symbols that occur in them and
  tests that are defined.
- Every shell block of the README and the guide is run, in a temporary
  directory whose entries link to the checkout's (so `target/release/...`,
  `dist/...` and `../shared/data` resolve and `out/` is the test's own),
  with the substitutions its page states in a `<!-- test: replace "A" "B" -->`
  comment (shorter runs), or is named as covered by the test that runs it
  (`<!-- test: covered-by FILE::TEST -->`), or says why it cannot run here
  (`<!-- test: not-run REASON -->`). Every `bash build-scripts/NAME` and
  `target/release/NAME` written in the prose exists and appears in a block.
- The output a page shows (`<!-- test: output of COMMAND -->`) is what the
  command prints now: the README's first command prints the default run's
  row, and the README's table has its figures.
"""

import os
import re
import shlex
import signal
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from conftest import ROOT, TARGET, DATA as DATA_DIR

PAGES = [ROOT / "README.md", ROOT / "CHANGELOG.md"] + sorted((ROOT / "doc" / "src").rglob("*.md"))
GUIDE = ROOT / "doc" / "src"
FENCE = re.compile(r"^(\s*)```(\w*)")
DIRECTIVE = re.compile(r"^\s*<!-- test: (.*?) -->\s*$")


@dataclass
class Block:
    """A fenced code block of a page and the test directives before it."""
    page: Path
    line: int
    lang: str
    text: str
    directives: list = field(default_factory=list)

    @property
    def where(self):
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def blocks(page):
    lines = page.read_text().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m:
            indent, lang = m.group(1), m.group(2)
            j = i + 1
            while not lines[j].strip().startswith("```"):
                j += 1
            body = "\n".join(l[len(indent):] if l.startswith(indent) else l for l in lines[i + 1:j])
            directives, k = [], i - 1
            while k >= 0 and (DIRECTIVE.match(lines[k]) or not lines[k].strip()):
                if DIRECTIVE.match(lines[k]):
                    directives.insert(0, DIRECTIVE.match(lines[k]).group(1))
                elif directives:
                    break
                k -= 1
            out.append(Block(page, i + 1, lang, body, directives))
            i = j
        i += 1
    return out


ALL_BLOCKS = [b for p in PAGES for b in blocks(p)]
SHELL = [b for b in ALL_BLOCKS if b.lang in ("sh", "bash")]


def test_the_readme_is_short():
    n = len((ROOT / "README.md").read_text().splitlines())
    assert n <= 200, f"README.md has {n} lines; move what a guide page says at length into doc/src"


def slug(heading):
    """The anchor mdBook (and GitHub) give a heading."""
    text = re.sub(r"[`*_]|<[^>]+>", "", heading).strip().lower()
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(page):
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    return {slug(m.group(1)) for m in re.finditer(r"^#+ (.+)$", text, re.M)} \
        | set(re.findall(r'id="([^"]+)"', text))


def links(page):
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    found = re.findall(r"!?\[[^\]]*\]\(([^)\s]+)\)", text)
    found += re.findall(r'(?:href|src)="([^"]+)"', text)
    return [t for t in found if not re.match(r"^[a-z]+:", t)]


def test_every_relative_link_resolves():
    broken = []
    for page in PAGES:
        for target in links(page):
            path, _, frag = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            if not dest.exists():
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such file)")
            elif frag and dest.suffix == ".md" and frag not in anchors(dest):
                broken.append(f"{page.relative_to(ROOT)}: {target} (no heading #{frag} in {dest.name})")
    assert not broken, "\n".join(broken)


def test_every_page_of_the_guide_is_in_its_summary():
    summary = (GUIDE / "SUMMARY.md").read_text()
    listed = {(GUIDE / t).resolve() for t in re.findall(r"\]\(([^)]+\.md)\)", summary)}
    pages = {p.resolve() for p in GUIDE.rglob("*.md")} - {(GUIDE / "SUMMARY.md").resolve()}
    missing = sorted(str(p.relative_to(GUIDE.resolve())) for p in pages - listed)
    assert not missing, f"pages mdBook would not build (not in SUMMARY.md): {missing}"


def test_the_generated_pages_are_current(tmp_path):
    res = subprocess.run(["bash", str(ROOT / "build-scripts" / "docs"), "--generate", str(tmp_path)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    generated = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*.md"))
    assert len(generated) == 7, generated
    stale = [str(g) for g in generated if (tmp_path / g).read_text() != (GUIDE / g).read_text()]
    assert not stale, f"doc/src/{stale} are not what their sources give now: run bash build-scripts/docs --generate"


HELD_OUT = "## The same comparison on other heart seeds"


def test_the_fidelity_page_is_what_build_scripts_fidelity_writes(tmp_path):
    """doc/src/fidelity.md's seed-1 part (the comparison with the thesis, the
    bandwidth runs, seed 1's verdicts) is what the closed-loop runs give now:
    build-scripts/fidelity on seed 1 only (about 45 s; seeds 2-4 take three
    times that and are left to the full run)."""
    doc = tmp_path / "fidelity.md"
    res = subprocess.run(["bash", str(ROOT / "build-scripts" / "fidelity"), "--seeds", "1",
                          "--out", str(tmp_path / "runs"), "--doc", str(doc)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    fresh, page = doc.read_text(), (GUIDE / "fidelity.md").read_text()
    head = lambda t: t.split(HELD_OUT)[0]
    seed1 = lambda t: [line for line in t.split(HELD_OUT)[1].splitlines() if line.startswith("| 1 |")]
    stale = "doc/src/fidelity.md is not what the runs give now: run bash build-scripts/fidelity"
    assert head(fresh) == head(page), stale
    assert seed1(fresh) == seed1(page) and len(seed1(page)) == 1, stale


def equation_rows():
    rows = []
    for line in (GUIDE / "equations.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[2].startswith("`"):
            rows.append(cells)
    return rows


def test_the_equation_index_points_at_what_exists():
    rows = equation_rows()
    assert len(rows) >= 40, f"only {len(rows)} rows in the equation index"
    wrong = []
    for thesis, _, symbol, file, test in rows:
        path = ROOT / file
        if not path.is_file():
            wrong.append(f"{thesis}: {file} does not exist")
            continue
        if symbol.strip("`") not in path.read_text():
            wrong.append(f"{thesis}: {symbol} does not occur in {file}")
        test_file, _, name = test.partition("::")
        tp = ROOT / test_file
        if not tp.is_file() or not re.search(rf"\b(fn|def) {re.escape(name)}\b", tp.read_text()):
            wrong.append(f"{thesis}: no test {name} in {test_file}")
    assert not wrong, "\n".join(wrong)


def test_every_shell_block_has_a_known_directive():
    for b in ALL_BLOCKS:
        for d in b.directives:
            assert re.match(r"^(replace|covered-by|not-run|output of) ", d), f"{b.where}: unknown directive {d!r}"


def covered_targets(directive):
    return directive[len("covered-by "):].split(" (")[0].split()


def test_what_a_block_is_covered_by_exists():
    for b in SHELL + [x for x in ALL_BLOCKS if x.lang == "python"]:
        cover = [d for d in b.directives if d.startswith("covered-by ")]
        if b.lang == "python":
            assert cover or any(d.startswith("not-run ") for d in b.directives), \
                f"{b.where}: a Python block must name the test that runs it"
        for d in cover:
            for t in covered_targets(d):
                f, _, name = t.partition("::")
                assert (ROOT / f).is_file(), f"{b.where}: {f} does not exist"
                if name:
                    assert re.search(rf"\b(def|fn) {re.escape(name)}\b", (ROOT / f).read_text()), \
                        f"{b.where}: no test {name} in {f}"


def workdir(tmp_path):
    """A directory whose entries link to the checkout's, with its own (empty) out/,
    and ../shared/data resolving to the data directory."""
    work = tmp_path / "w"
    work.mkdir()
    for entry in ROOT.iterdir():
        if entry.name not in ("out", ".git"):
            (work / entry.name).symlink_to(entry)
    # out/ exists in a checkout once the set-up command has run
    (work / "out").mkdir()
    if DATA_DIR.is_dir():
        (tmp_path / "shared").mkdir()
        (tmp_path / "shared" / "data").symlink_to(DATA_DIR.resolve())
    return work


def script_of(block):
    text = block.text
    for d in block.directives:
        if d.startswith("replace "):
            a, b = shlex.split(d[len("replace "):])
            assert a in text, f"{block.where}: the replace directive's {a!r} is not in the block"
            text = text.replace(a, b)
    return text


RUN = [b for b in SHELL if not any(d.startswith(("covered-by ", "not-run ")) for d in b.directives)]


@pytest.mark.parametrize("block", RUN, ids=[b.where for b in RUN])
def test_the_command_runs(block, tmp_path):
    script = script_of(block)
    if "../shared/data" in script and not DATA_DIR.is_dir():
        pytest.skip(f"SKIPPED: {block.where} reads ../shared/data, which is absent ({DATA_DIR})")
    work = workdir(tmp_path)
    # The peers' venv (build-scripts/peers) is the checkout's, made once.
    env = dict(os.environ, ARMC_DATA_DIR=str(tmp_path / "shared" / "data"),
               ARMC_PEERS_VENV=str(ROOT / ".venv-peers"))
    log = tmp_path / "output.txt"
    with open(log, "w") as out_file:
        # Output to a file, not a pipe: a block that starts servers in the
        # background (a Dask scheduler and worker) leaves them holding it.
        proc = subprocess.Popen(["bash", "-euo", "pipefail", "-c", script], cwd=work, env=env,
                                stdout=out_file, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            proc.wait(timeout=300)
        except subprocess.TimeoutExpired:
            pass
        finally:
            # ... and in its process group, which ends with the block.
            try:
                os.killpg(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
    out = log.read_text()
    assert proc.returncode == 0, f"{block.where}:\n{script}\n--- exit {proc.returncode}, output:\n{out[-4000:]}"


def commands_in_blocks():
    names = set()
    for b in SHELL + [x for x in ALL_BLOCKS if x.lang == "python"]:
        names |= set(re.findall(r"(?:build-scripts|target/release|bin)/([\w.-]+)", b.text))
    return names


def test_every_command_in_the_prose_exists_and_is_shown_in_a_block():
    shown = commands_in_blocks()
    wrong = []
    for page in PAGES:
        if page.name == "CHANGELOG.md":
            continue  # history, not instructions
        text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
        for span in re.findall(r"`([^`\n]+)`", text):
            # a command as typed: `bash build-scripts/NAME ...` or `target/release/NAME ...`
            m = re.match(r"^(?:bash (build-scripts)|(target/release))/([\w.-]+)", span)
            if not m:
                continue
            kind, name = m.group(1) or m.group(2), m.group(3)
            if kind == "build-scripts" and not (ROOT / "build-scripts" / name).exists():
                wrong.append(f"{page.relative_to(ROOT)}: `{span}`: no build-scripts/{name}")
            elif kind == "target/release" and not (TARGET / "release" / name).exists():
                wrong.append(f"{page.relative_to(ROOT)}: `{span}`: no target/release/{name}")
            elif name not in shown:
                wrong.append(f"{page.relative_to(ROOT)}: `{span}`: {name} is in no command block")
    assert not wrong, "\n".join(wrong)


def shown_output(command):
    for b in ALL_BLOCKS:
        if f"output of {command}" in b.directives:
            return b
    raise AssertionError(f"no block shows the output of {command}")


def test_the_readmes_first_command_prints_the_row_it_shows():
    res = subprocess.run(["bash", "build-scripts/run"], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    block = shown_output("bash build-scripts/run")
    printed = res.stdout.splitlines()
    for line in block.text.strip().splitlines():
        assert line in printed, f"{block.where} shows a line build-scripts/run no longer prints:\n{line}"
    # The README's table: its figures are the printed row's.
    header = [h.strip() for h in block.text.strip().splitlines()[0].strip("|").split("|")]
    row = [v.strip() for v in block.text.strip().splitlines()[2].strip("|").split("|")]
    col = dict(zip(header, row))
    # the thesis's columns follow the figure they stand beside
    thesis = {header[i - 1]: row[i] for i, h in enumerate(header) if h == "thesis"}
    # the thesis's 10 s maximum is in the printed table of every figure beside the thesis's
    thesis_max = re.search(r"^\| 5\.4 \| RHMPC, ECG period \(4\.4\) \| max 10 s \| ([\d.]+) \|",
                           res.stdout, re.M).group(1)
    readme = (ROOT / "README.md").read_text()

    def readme_row(name):
        return re.search(rf"^\| {name} \| (.*) \|$", readme, re.M).group(1).split(" | ")
    assert readme_row("ours, truth") == [col["RMS 10 s"], col["max 10 s"], col["effort 10 s"], col["RMS 56 s"]]
    assert readme_row("ours, vs measured") == [col["RMS 10 s vs measured"], col["max 10 s vs measured"],
                                               col["effort 10 s"], col["RMS 56 s vs measured"]]
    assert readme_row("thesis, Table 5.4") == [thesis["RMS 10 s"], thesis_max, thesis["effort 10 s"],
                                               thesis["RMS 56 s"]]


def test_every_html_entity_of_the_pages_is_defined():
    """An undefined entity (&gcaron; for the ğ of Çavuşoğlu) renders as its
    source text in a browser: each must be one of HTML5's."""
    from html.entities import html5
    wrong = []
    for page in PAGES + sorted(ROOT.glob("fmus/*/doc/model.html")):
        for name in re.findall(r"&([A-Za-z][A-Za-z0-9]*);", page.read_text()):
            if name + ";" not in html5:
                wrong.append(f"{page.relative_to(ROOT)}: &{name};")
    assert not wrong, wrong
