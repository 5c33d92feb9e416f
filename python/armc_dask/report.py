"""`OUT/index.html` of `python -m armc_dask tune`: one self-contained page
(the figure beside it, no scripts) with the objective against the trial
number, the best trial, the parameter importances and every trial, the
versions and the command that made it."""

import html
import subprocess
import sys


def _table(header, rows):
    out = ["<table>", "<tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in header) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def importances(study):
    """Optuna's parameter importances (fANOVA), or None with the reason when
    they cannot be computed (fewer than two finished trials, one value)."""
    import optuna
    try:
        return optuna.importance.get_param_importances(study), None
    except Exception as e:  # too few or identical trials: say so on the page
        return None, str(e)


def write(out, study, objective, names, done, best, command):
    try:
        version = subprocess.run(["armc", "--version"], capture_output=True, text=True).stdout.strip()
    except OSError:
        version = "armc not on the PATH"
    imp, why = importances(study)
    parts = [
        "<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
        "<title>armc_dask tune</title>",
        "<style>body{font-family:sans-serif;max-width:75em;margin:2em auto;line-height:1.4}"
        "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #999;padding:2px 6px}"
        "img{max-width:100%;border:1px solid #ddd}</style>",
        "</head>", "<body>", "<h1>armc_dask tune</h1>",
        f"<p>Made by <code>{html.escape(command)}</code> with {html.escape(version)} and Optuna "
        f"{html.escape(__import__('optuna').__version__)}.</p>",
        f"<h2>The objective against the trial number</h2><p>Objective: <code>{html.escape(objective)}</code>, "
        f"{len(done)} finished trials.</p>",
        '<figure><img src="objective.png" alt="the objective and the best so far against the trial number"></figure>',
        "<h2>The best trial</h2>",
        _table(["trial", *names, objective], [[best.number, *(best.params.get(n, "") for n in names), best.value]])
        if best is not None else "<p>No feasible trial.</p>",
        "<h2>Parameter importances (fANOVA)</h2>",
        _table(["parameter", "importance"], [[k, f"{v:.3f}"] for k, v in imp.items()])
        if imp else f"<p>Not computed: {html.escape(why or 'no trials')}.</p>",
        "<h2>Every trial</h2>",
        _table(["trial", *names, objective, "state"],
               [[t.number, *(t.params.get(n, "") for n in names), t.value, t.state.name] for t in study.trials]),
        "</body>", "</html>", "",
    ]
    path = out / "index.html"
    path.write_text("\n".join(parts))
    return path
