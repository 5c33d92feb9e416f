"""Writes doc/src/fidelity.md from the closed-loop runs of build-scripts/fidelity:
the comparison with the thesis and the bandwidth runs of seed 1 (the
tables' seed), and, held out, the same comparison's verdicts on seeds 2-4.

Usage: python build-scripts/fidelity.py OUT_DIR DOC [SEED...]  (OUT_DIR/seed<N>/tables.md;
every seed there unless SEEDs are given)
"""

import re
import sys
from pathlib import Path


def section(text, heading):
    """The body of the '## heading...' section of a tables.md."""
    for part in re.split(r"^## ", text, flags=re.M):
        if part.startswith(heading):
            return "## " + part.strip() + "\n"
    raise SystemExit(f"no section '{heading}' in the tables")


def verdicts(text):
    """(figure key, ratio, verdict) of every row of the comparison."""
    rows = []
    for line in section(text, "Against the thesis").splitlines():
        c = [x.strip() for x in line.strip().strip("|").split("|")]
        if len(c) == 8 and c[0] in ("5.2", "5.3", "5.4", "A.1"):
            v = re.match(r"(within|explained|unexplained)", c[7])
            v = {"within": "within 1.5×"}.get(v.group(1), v.group(1)) if v else "unexplained"
            rows.append(((c[0], c[1], c[2]), float(c[6]), v))
    return rows


def main():
    out, doc = Path(sys.argv[1]), Path(sys.argv[2])
    if len(sys.argv) > 3:
        seeds = sorted(int(s) for s in sys.argv[3:])
        missing = [s for s in seeds if not (out / f"seed{s}" / "tables.md").exists()]
        if missing:
            raise SystemExit(f"no tables of seeds {missing} in {out}: run build-scripts/fidelity")
    else:
        seeds = sorted(int(p.name[4:]) for p in out.glob("seed*") if (p / "tables.md").exists())
    if 1 not in seeds:
        raise SystemExit(f"{out}/seed1/tables.md is missing: run build-scripts/fidelity")
    text = {s: (out / f"seed{s}" / "tables.md").read_text() for s in seeds}
    lines = [
        "# Fidelity: our closed loop beside the thesis's simulations",
        "",
        "Written by `build-scripts/fidelity` (`armc-experiments closed-loop` on synthetic heart",
        "seeds 1-4, 56 s each, then `build-scripts/fidelity.py`); do not edit by hand. Seed 1 is",
        "the tables' seed; the parameters of the loop were chosen on seed 2 (PD, pole placement,",
        "the estimator's drift) or seed 1 (the adaptive template, the tuned weights), so seeds 3",
        "and 4 are held out for all of them. How each figure is scored:",
        "[Closed-loop experiments](closed-loop.md#scored-as-the-thesis-scored-and-every-figure-beside-the-thesiss).",
        "",
        section(text[1], "Against the thesis"),
        section(text[1], "What keeps PD and pole placement"),
        "## The same comparison on other heart seeds",
        "",
        "Per seed: of the thesis's figures, how many of ours (as the thesis scored) are within",
        "1.5× of them, how many are outside with a run that explains them, how many unexplained.",
        "",
        "| seed | figures | within 1.5× | explained | unexplained | unexplained figures |",
        "|---|---|---|---|---|---|",
    ]
    for s in seeds:
        v = verdicts(text[s])
        count = {k: sum(1 for _, _, x in v if x == k) for k in ("within 1.5×", "explained", "unexplained")}
        names = "; ".join(f"{t} {case} {fig} ({r:.2}×)" for (t, case, fig), r, x in v if x == "unexplained")
        lines.append(f"| {s} | {len(v)} | {count['within 1.5×']} | {count['explained']} | "
                     f"{count['unexplained']} | {names} |")
    doc.write_text("\n".join(lines) + "\n")
    print(doc)


if __name__ == "__main__":
    main()
