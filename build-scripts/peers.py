#!/usr/bin/env python3
"""Peer QRS detectors on the same records, scored the same way.

Runs py-ecg-detectors (Pan-Tompkins, Hamilton, Engzee, SWT, two-average) and
neurokit2 on channel 0 of each record, writes their detections in the format of
`armc-experiments ecg-bench` (`<R-peak sample> <decision sample>` per line) and scores them
with `armc-experiments ecg-bench --detections`, the scorer our own detector is scored with
(EC57 / bxb: 150 ms window, one to one, ventricular flutter excluded). Our row
comes from `armc-experiments ecg-bench` running the EcgDetector FMU through the master.

The peers run offline on the whole record and report no decision time, so
their latency is not measured. Several report the position of their feature's
peak rather than the R peak; a second set of columns scores them again with
their median offset (measured on the matched beats) removed, a favour to them.

Writes OUT/comparison.md (and each detector's files and score.json under OUT).
"""

import argparse
import json
import os
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

# (key, label, causal, why)
PEERS = [
    ("pan_tompkins", "Pan-Tompkins 1985 (py-ecg-detectors)", True,
     "causal filters; search-back up to 1.66 RR late"),
    ("hamilton", "Hamilton 2002 (py-ecg-detectors)", True, "causal filters"),
    ("engzee", "Engelse-Zeelenberg 1979 / Lourenco 2012 (py-ecg-detectors)", True, "causal filters"),
    ("swt", "Kalidas-Tamil 2017 SWT (py-ecg-detectors)", False,
     "stationary wavelet transform of the whole record"),
    ("two_average", "Elgendi 2010 two moving averages (py-ecg-detectors)", True, "causal filters"),
    ("neurokit2", "neurokit2 0.2.13 default (ecg_clean + ecg_peaks)", False,
     "zero-phase filtering, centred smoothing"),
]


def read_channel0(db, record):
    import wfdb
    signal, fields = wfdb.rdsamp(str(Path(db) / record), channels=[0])
    return signal[:, 0], float(fields["fs"])


def detect(job):
    key, db, record, out = job
    x, fs = read_channel0(db, record)
    if key == "neurokit2":
        import neurokit2 as nk
        _, info = nk.ecg_peaks(nk.ecg_clean(x, sampling_rate=fs), sampling_rate=fs)
        peaks = np.asarray(info["ECG_R_Peaks"], dtype=np.int64)
    else:
        from ecgdetectors import Detectors
        peaks = np.asarray(getattr(Detectors(fs), key + "_detector")(x), dtype=np.int64)
    peaks = np.unique(peaks[(peaks >= 0) & (peaks < len(x))])
    d = Path(out) / key
    d.mkdir(parents=True, exist_ok=True)
    # No decision time is known: the peak stands in (latency not measured).
    (d / f"{record}.txt").write_text("".join(f"{p} {p}\n" for p in peaks))
    return key, record, fs


def armc(root, args):
    exe = Path(root) / "target" / "release" / "armc-experiments"
    r = subprocess.run([str(exe), "ecg-bench", *args], cwd=root, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"peers: armc-experiments ecg-bench {' '.join(args)} failed:\n{r.stderr}")
    return r.stdout


def score(root, db, records, detections, out):
    armc(root, ["--db", str(db), "--records", *records, "--detections", str(detections),
                "--out", str(out)])
    return json.loads((Path(out) / "score.json").read_text())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--db", required=True)
    ap.add_argument("--records", nargs="*", default=[])
    ap.add_argument("--out", default="out/peers")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--peers", nargs="*", default=[p[0] for p in PEERS])
    a = ap.parse_args()
    root = Path(__file__).resolve().parent.parent
    db = Path(a.db).resolve()
    out = Path(a.out).resolve()
    records = a.records or sorted(
        (p.stem for p in db.glob("*.hea")), key=lambda s: (len(s), s))
    peers = [p for p in PEERS if p[0] in a.peers]

    ours = out / "armc"
    armc(root, ["--db", str(db), "--records", *records, "--out", str(ours),
                "--jobs", str(a.jobs)])
    rows = [("EcgDetector FMU through armc (this project)", "yes", "causal, latency bounded",
             json.loads((ours / "score.json").read_text()), None, None)]

    jobs = [(p[0], str(db), r, str(out)) for p in peers for r in records]
    with ProcessPoolExecutor(max_workers=a.jobs) as ex:
        fs = {}
        for key, record, f in ex.map(detect, jobs):
            fs[record] = f
            print(f"peers: {key} {record}", file=sys.stderr)
    for key, label, causal, why in peers:
        s = score(root, db, records, out / key, out / key)
        offset_ms = s["total_whole"]["error_median_ms"]
        # The same detections moved back by their median offset.
        shifted = out / f"{key}-offset-removed"
        shifted.mkdir(parents=True, exist_ok=True)
        for record in records:
            k = int(round(offset_ms / 1000.0 * fs[record]))
            lines = (out / key / f"{record}.txt").read_text().split()
            peaks = [max(0, int(p) - k) for p in lines[::2]]
            (shifted / f"{record}.txt").write_text("".join(f"{p} {p}\n" for p in peaks))
        s2 = score(root, db, records, shifted, shifted)
        rows.append((label, "yes" if causal else "**no**", why, s, s2, offset_ms))

    beats = rows[0][3]["total_whole"]["beats"]
    md = [f"# QRS detection on {db.name}: {len(records)} records, {beats} beats, whole records",
          "",
          "Scored by `armc-experiments ecg-bench` (EC57 / bxb: 150 ms window, one-to-one matching, "
          "ventricular flutter excluded). Peers run offline on the whole record; "
          "their decision latency is not measured. Generated by `build-scripts/peers`.",
          "",
          "| detector | causal | note | Se % | +P % | DER % | median latency ms "
          "| median R offset ms | Se % (offset removed) | +P % | DER % |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for label, causal, why, s, s2, off in rows:
        t = s["total_whole"]
        lat = f"{t['latency_median_ms']:.0f}" if s2 is None else "n/a"
        off_s = f"{t['error_median_ms']:.1f}" if off is None else f"{off:.1f}"
        if s2 is None:
            rest = "| | |"
        else:
            t2 = s2["total_whole"]
            rest = f"{t2['se_percent']:.2f} | {t2['ppv_percent']:.2f} | {t2['der_percent']:.2f} |"
        md.append(f"| {label} | {causal} | {why} | {t['se_percent']:.2f} | {t['ppv_percent']:.2f} "
                  f"| {t['der_percent']:.2f} | {lat} | {off_s} | {rest}")
    (out / "comparison.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    print(out / "comparison.md")


if __name__ == "__main__":
    main()
