"""`python -m armc_dask tune`: Optuna search over a system's parameters, the
trials run in parallel on the Dask workers, the study in a database (SQLite
by default) so that a stopped tuning resumes."""

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

from . import csvfmt, expr, runner
from .pack import pack


def parse_param(text):
    """`C.V=LOW:HIGH[:log|:int]`; `C.V+D.W=...` sets several variables to one
    value (e.g. the estimator's and the controller's horizon)."""
    name, sep, rng = text.partition("=")
    parts = rng.split(":")
    if not sep or "." not in name or len(parts) not in (2, 3):
        raise SystemExit(f"--param {text}: not component.variable=LOW:HIGH[:log|:int]")
    try:
        low, high = float(parts[0]), float(parts[1])
    except ValueError:
        raise SystemExit(f"--param {text}: LOW and HIGH must be numbers")
    kind = parts[2] if len(parts) == 3 else "linear"
    if kind not in ("linear", "log", "int") or not low < high or (kind == "log" and low <= 0):
        raise SystemExit(f"--param {text}: need LOW < HIGH (positive for log) and a kind of log or int")
    return name, low, high, kind


def parse_constraint(text):
    """`METRIC<=V`."""
    metric, sep, value = text.partition("<=")
    if not sep:
        raise SystemExit(f"--constraint {text}: not METRIC<=VALUE")
    return metric.strip(), float(value)


def suggest(trial, params):
    values = {}
    for name, low, high, kind in params:
        if kind == "int":
            values[name] = trial.suggest_int(name, int(low), int(high))
        else:
            values[name] = trial.suggest_float(name, low, high, log=kind == "log")
    return values


def run(client, system, a, out):
    import optuna
    from dask.distributed import as_completed

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    params = [parse_param(p) for p in a.param]
    constraints = [parse_constraint(c) for c in a.constraint]
    storage = a.storage or f"sqlite:///{(out / 'study.db').resolve()}"
    name = a.study or Path(system).stem

    def constraints_func(trial):
        return trial.user_attrs.get("constraints", [1.0] * len(constraints))

    cf = constraints_func if constraints else None
    if a.sampler == "tpe":
        sampler = optuna.samplers.TPESampler(seed=a.seed, n_startup_trials=a.startup, constraints_func=cf)
    else:
        sampler = optuna.samplers.CmaEsSampler(seed=a.seed, n_startup_trials=a.startup)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(study_name=name, storage=storage, sampler=sampler, load_if_exists=True,
                                direction="maximize" if a.maximize else "minimize")
    done = sum(1 for t in study.trials if t.state.is_finished())
    todo = max(0, a.trials - done)
    if done:
        print(f"armc_dask: resuming study '{name}' with {done} finished trials", file=sys.stderr)
    # Trials left running by a stopped tuning are failed, not waited for.
    for t in study.trials:
        if t.state == optuna.trial.TrialState.RUNNING:
            study.tell(t.number, state=optuna.trial.TrialState.FAIL)
    ssp = client.scatter(pack(system), broadcast=True)
    slots = max(1, len(client.scheduler_info()["workers"]))
    metrics = [a.objective, *(m for m, _ in constraints)]
    exprs = [m for m in metrics if m.startswith("expr:")]
    window = None
    if a.window:
        t0, _, t1 = a.window.partition(":")
        window = (float(t0), float(t1))
    options = list(a.armc_option)
    # An expression reads its columns from results.csv: record them (only them).
    needed = sorted({c for e in exprs for c in expr.columns(e.removeprefix("expr:"))})
    for c in needed:
        options += ["--record", c]
    running = {}
    asked = 0
    pending = as_completed()

    def launch():
        nonlocal asked
        trial = study.ask()
        values = suggest(trial, params)
        sets = [f"{target}={v!r}" if isinstance(v, float) else f"{target}={v}"
                for k, v in values.items() for target in k.split("+")]
        f = client.submit(runner.run_point, ssp, sets, options, exprs, window, pure=False,
                          key=f"armc-trial-{name}-{trial.number}")
        running[f.key] = trial
        pending.add(f)
        asked += 1

    try:
        while asked < todo and len(running) < slots:
            launch()
        for f in pending:
            trial = running.pop(f.key)
            try:
                result = f.result()
            except Exception as e:
                result = {"summary": None, "stderr": str(e)}
            value = csvfmt.metric(result, a.objective)
            if constraints:
                c = [(csvfmt.metric(result, m) if csvfmt.metric(result, m) is not None else math.inf) - v
                     for m, v in constraints]
                trial.set_user_attr("constraints", c)
            if value is None or math.isnan(value):
                why = ((result.get("summary") or {}).get("error") or result.get("stderr", "")).strip()
                trial.set_user_attr("error", why[:2000])
                study.tell(trial, state=optuna.trial.TrialState.FAIL)
            else:
                study.tell(trial, value)
            print(f"armc_dask: trial {trial.number}: {a.objective} = {value}", file=sys.stderr)
            if asked < todo:
                launch()
    except KeyboardInterrupt:
        client.cancel(list(pending.futures))
        for t in running.values():
            study.tell(t, state=optuna.trial.TrialState.FAIL)
        print("armc_dask: interrupted; the study resumes from its database", file=sys.stderr)
        write(study, params, a, out)
        raise SystemExit(130)
    write(study, params, a, out)


def write(study, params, a, out):
    import optuna

    done = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    names = [p[0] for p in params]
    with open(out / "trials.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial", *names, a.objective, "state", "error"])
        for t in study.trials:
            w.writerow([t.number, *(t.params.get(n, "") for n in names),
                        "" if t.value is None else repr(t.value), t.state.name, t.user_attrs.get("error", "")])
    # The objective against the trial number, and the best so far, by armc plot.
    best, rows = None, ["trial,objective,best so far"]
    for t in done:
        v = t.value
        best = v if best is None else (max(best, v) if a.maximize else min(best, v))
        rows.append(f"{t.number},{v!r},{best!r}")
    (out / "trials_plot.csv").write_text("\n".join(rows) + "\n")
    if done:
        goal = "maximised" if a.maximize else "minimised"
        objective = a.objective if len(a.objective) <= 60 else a.objective[:57] + "..."
        drawn = subprocess.run(["armc", "plot", str(out / "trials_plot.csv"), "--vars", "objective,best so far",
                        "--x", "trial", "--x-label", "trial number",
                        "--y-label", f"objective: {objective}",
                        "--title", f"Optuna tuning of {Path(a.system).name}: the objective against the trial number",
                        "--caption", f"{len(done)} trials, {a.sampler} sampler, seed {a.seed}, {goal}; "
                                     f"study {out / 'study.db'}",
                        "--out", str(out / "objective.png")], check=False, capture_output=True, text=True)
        if drawn.returncode != 0:
            print(f"armc_dask: objective.png not drawn: {drawn.stderr.strip()}", file=sys.stderr)
        feasible = [t for t in done if all(c <= 0 for c in t.user_attrs.get("constraints", []))]
        if feasible:
            b = (max if a.maximize else min)(feasible, key=lambda t: t.value)
            (out / "best.json").write_text(json.dumps({"trial": b.number, "params": b.params,
                                                       a.objective: b.value}, indent=1) + "\n")
            print(json.dumps({"best": b.params, a.objective: b.value}))
        from . import report
        page = report.write(out, study, a.objective, names, done, b if feasible else None,
                            " ".join(["python -m armc_dask", *sys.argv[1:]]))
        print(f"report: {page}")
    print(out / "trials.csv")
